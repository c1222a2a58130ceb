// vsss view's page in a real browser: Debian's chromium, headless, driven by puppeteer-core. Run
// by CTest as   node --test tests/viewer/viewer_page.test.mjs   with VSSS=<the vsss binary> and
// SCREENSHOTS=<a folder of the build>, from the source root. It plays its own 30 s match (both
// teams the strategy, traced) and checks the page against the command line's own answers:
// robots and ball drawn at the pixels their positions map to; keys and a timeline click reach
// the frames `vsss replay step` reaches (next switch, next goal or foul, next tick over the
// budget, one frame, one second); the tree panel shows exactly the status `vsss replay inspect
// --json` gives every node; the coach's reason at a switch; a #frame= URL opens there; --follow
// shows frames appended while the page is open. Screenshots are kept in SCREENSHOTS.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawn } from "node:child_process";
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import puppeteer from "puppeteer-core";

const vsss = process.env.VSSS;
assert.ok(vsss, "set VSSS to the vsss binary");
const pacedRecord = process.env.PACED_RECORD;
assert.ok(pacedRecord, "set PACED_RECORD to tests/viewer's viewer_paced_record");
const shots = process.env.SCREENSHOTS || join(tmpdir(), "vsss-viewer-screenshots");
mkdirSync(shots, { recursive: true });
const dir = mkdtempSync(join(tmpdir(), "vsss-viewer-"));
const log = join(dir, "match.vsslog");
// A budget under a few of the ticks' real times, so that the match has ticks over it to jump to,
// but not so many that the timeline is all markers: the 99.5th percentile of the recorded tick
// times (set in before(); a sanitizer build ticks several times slower).
let BUDGET_MS = "0.1";
const COLORS = { yellow: [245, 208, 0], blue: [40, 100, 255], ball: [255, 128, 0] };

let browser, viewer, url;
const children = [];

// Starts `vsss view ARGS` and resolves with its URL once printed.
function startView(args) {
  const child = spawn(vsss, ["view", ...args], { stdio: ["ignore", "pipe", "pipe"] });
  children.push(child);
  let out = "", err = "";
  child.stderr.on("data", (d) => { err += d; });
  return new Promise((resolve, reject) => {
    child.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/^(http:\/\/127\.0\.0\.1:\d+\/)$/m);
      if (m) resolve({ child, url: m[1] });
    });
    child.on("exit", (code) => reject(new Error(`vsss view exited ${code}: ${err}`)));
  });
}

function inspect(frame, team) {
  const args = ["replay", "inspect", log, "--frame", String(frame), "--json"];
  if (team) args.push("--team", team);
  return JSON.parse(execFileSync(vsss, args, { encoding: "utf8" }));
}

// The frames `vsss replay step` lands on for the commands, one a line.
function step(commands) {
  const out = execFileSync(vsss, ["replay", "step", log, "--budget-ms", BUDGET_MS],
    { input: commands.join("\n") + "\nq\n", encoding: "utf8" });
  return [...out.matchAll(/^frame (\d+) /gm)].map((m) => Number(m[1])).slice(1);
}

async function openPage(hash = "") {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 900, deviceScaleFactor: 1 });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e));
  await page.goto(url + hash);
  await page.evaluate(() => window.vsssViewer.ready);
  page.errors = errors;
  return page;
}

const shownFrame = (page) => page.evaluate(() => window.vsssViewer.state.drawn.frame);
async function waitForFrame(page, frame) {
  await page.waitForFunction((f) => window.vsssViewer.state.drawn.frame === f, { timeout: 5000 }, frame)
    .catch(async () => assert.fail(`the page shows frame ${await shownFrame(page)}, not ${frame}`));
}
async function press(page, key, shift = false) {
  if (shift) await page.keyboard.down("Shift");
  await page.keyboard.press(key);
  if (shift) await page.keyboard.up("Shift");
}

before(async () => {
  execFileSync(vsss, ["simulate", "--seed", "5", "--duration", "30", "--yellow", "vsss",
    "--blue", "vsss", "--out", log], { stdio: "ignore" });
  const first = await startView([log]);
  const timing = await (await fetch(first.url + "api/timing")).json();
  const ticks = Object.values(timing.tick_us).flat().filter((t) => t >= 0).sort((a, b) => a - b);
  BUDGET_MS = String(ticks[Math.floor(ticks.length * 0.995)] / 1000);
  first.child.kill("SIGTERM");
  ({ url } = await startView([log, "--budget-ms", BUDGET_MS]));
  browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu"],
  });
});

after(async () => {
  if (browser) await browser.close();
  for (const c of children) c.kill("SIGTERM");
  rmSync(dir, { recursive: true, force: true });
});

test("the robots and the ball are drawn at the pixels their positions map to", async () => {
  const page = await openPage();
  await waitForFrame(page, 0);
  const shown = await page.evaluate(() => {
    const c = document.getElementById("field");
    return { w: c.clientWidth, h: c.clientHeight, field: window.vsssViewer.state.match.field };
  });
  // The field centred and scaled to fit the canvas, walls and goals included, +y up.
  const f = shown.field;
  const scale = Math.min(shown.w / (f.length_m + 2 * (f.goal_depth_m + f.wall_thickness_m) + 0.04),
    shown.h / (f.width_m + 2 * f.wall_thickness_m + 0.04));
  const toPixel = ([x, y]) => [shown.w / 2 + x * scale, shown.h / 2 - y * scale];
  const pixel = (p) => page.evaluate(([x, y]) => [...document.getElementById("field").getContext("2d")
    .getImageData(Math.round(x), Math.round(y), 1, 1).data].slice(0, 3), p);
  const near = (got, want, what) => assert.ok(got.every((v, i) => Math.abs(v - want[i]) <= 12),
    `${what}: pixel ${got}, not ${want}`);

  for (const frame of [0, 900]) {
    if (frame) { await page.evaluate((n) => window.vsssViewer.seek(n), frame); await waitForFrame(page, frame); }
    const i = inspect(frame);
    let robots = 0;
    for (const team of ["yellow", "blue"]) for (const r of i.observed[team]) {
      const p = toPixel(r.position_m);
      const mapped = await page.evaluate((q) => window.vsssViewer.toPixel(...q), r.position_m);
      assert.ok(Math.hypot(mapped[0] - p[0], mapped[1] - p[1]) < 0.5, `robot ${team} ${r.robot} mapped to ${mapped}, not ${p}`);
      // Another robot or the ball may cover a robot's centre: only uncovered ones are checked.
      const others = [...i.observed.yellow, ...i.observed.blue].filter((o) => o !== r).map((o) => o.position_m);
      if (i.ball) others.push(i.ball.position_m);
      if (others.some((o) => Math.hypot(o[0] - r.position_m[0], o[1] - r.position_m[1]) < f.robot_size_m)) continue;
      near(await pixel(p), COLORS[team], `frame ${frame}, ${team} robot ${r.robot}`);
      ++robots;
    }
    assert.ok(robots >= 4, `only ${robots} robots checked at frame ${frame}`);
    assert.ok(i.ball, `no ball at frame ${frame}`);
    near(await pixel(toPixel(i.ball.position_m)), COLORS.ball, `frame ${frame}, ball`);
    await page.screenshot({ path: join(shots, `field-frame-${frame}.png`) });
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});

test("keys and clicks reach the frames replay step reaches", async () => {
  const page = await openPage();
  await waitForFrame(page, 0);
  await page.click("#field");
  await press(page, "ArrowRight"); await waitForFrame(page, 1);
  await press(page, "ArrowRight", true); await waitForFrame(page, 61);
  await press(page, "ArrowLeft"); await waitForFrame(page, 60);
  await press(page, "ArrowLeft", true); await waitForFrame(page, 0);
  await press(page, "ArrowLeft"); await waitForFrame(page, 0);

  const switches = step(["s", "s", "s"]);
  assert.equal(switches.length, 3, "the match has three role switches");
  for (const f of switches) { await press(page, "s"); await waitForFrame(page, f); }
  await press(page, "S"); await waitForFrame(page, switches[1]);
  await page.screenshot({ path: join(shots, "at-a-switch.png") });

  await page.evaluate(() => window.vsssViewer.seek(0)); await waitForFrame(page, 0);
  const [event] = step(["e"]);
  assert.ok(event > 0, "the match has a goal or a foul");
  await press(page, "e"); await waitForFrame(page, event);

  await page.evaluate(() => window.vsssViewer.seek(0)); await waitForFrame(page, 0);
  const over = step(["b", "b"]);
  assert.equal(over.length, 2, "the match has ticks over the budget");
  for (const f of over) { await press(page, "b"); await waitForFrame(page, f); }

  // A click on the event's marker in the timeline jumps to it; a click elsewhere moves there.
  const box = await page.$eval("#timeline", (c) => { const r = c.getBoundingClientRect(); return { x: r.left, y: r.top, w: r.width, h: r.height }; });
  const m = await page.evaluate(() => window.vsssViewer.state.match);
  const x = (f) => box.x + ((f - m.first_frame) / (m.last_frame - m.first_frame)) * (box.w - 8) + 4;
  await page.evaluate(() => window.vsssViewer.seek(0)); await waitForFrame(page, 0);
  await page.mouse.click(x(event) + 1, box.y + box.h / 2);
  await waitForFrame(page, event);
  // Anywhere with no marker within 6 px: the frame under the pointer.
  const tl = await (await fetch(url + "api/timeline")).json();
  const marked = [...tl.referee, ...tl.events, ...Object.values(tl.switches).flat()].map((e) => e.frame)
    .concat(Object.values(tl.over_budget).flat());
  let free = Math.round((m.first_frame + m.last_frame) / 2);
  while (free <= m.last_frame && marked.some((f) => Math.abs(x(f) - x(free)) < 6)) free += 10;
  assert.ok(free <= m.last_frame, "the second half of the timeline has a place without markers");
  await page.mouse.click(x(free), box.y + box.h / 2);
  await page.waitForFunction((e) => window.vsssViewer.state.drawn.frame !== e, {}, event);
  const got = await shownFrame(page);
  assert.ok(Math.abs(got - free) <= 2, `a click at frame ${free}'s x showed frame ${got}`);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test("the tree panel shows the status inspect --json gives every node, and the coach's reason", async () => {
  const [frame] = step(["s", "s"]).slice(1);
  for (const team of ["yellow", "blue"]) {
    const page = await openPage(`#frame=${frame}&team=${team}`);
    await waitForFrame(page, frame);
    const i = inspect(frame, team);
    const t = i.teams[0];
    const shown = await page.evaluate(() => [...document.querySelectorAll(".robot-tree")].map((col) => ({
      robot: Number(col.dataset.robot), role: col.dataset.role,
      nodes: [...col.querySelectorAll(".node")].map((n) => ({ id: Number(n.dataset.id), status: n.dataset.status,
        halted: n.classList.contains("halted"), executing: n.classList.contains("executing") })),
    })));
    assert.equal(shown.length, t.robots.length, `${team}: one column per robot`);
    for (const r of t.robots) {
      const col = shown.find((c) => c.robot === r.robot);
      assert.ok(col, `${team}: robot ${r.robot} has a column`);
      assert.equal(col.role, r.role);
      const want = new Map(r.nodes.map((n) => [n.id, n.status]));
      for (const id of r.not_ticked) want.set(id, "none");
      assert.equal(col.nodes.length, want.size, `${team} ${r.robot}: every node of the tree`);
      for (const n of col.nodes) {
        assert.equal(n.status, want.get(n.id), `${team} ${r.robot} node ${n.id}`);
        // A robot that switched role at the frame halted its previous role's tree, not this one.
        const switched = t.switches.some((s) => s.robot === r.robot);
        assert.equal(n.halted, !switched && r.halted.includes(n.id), `${team} ${r.robot} node ${n.id} halted`);
        assert.equal(n.executing, n.id === r.executing_leaf_id, `${team} ${r.robot} node ${n.id} executing`);
      }
    }
    // The coach's reason, for every switch of any team at this frame.
    const why = await page.$eval("#why", (e) => e.textContent);
    const reasons = i.teams.flatMap((x) => x.switches.map((s) => s.reason));
    if (team === "yellow") {
      const all = inspect(frame).teams.flatMap((x) => x.switches.map((s) => s.reason));
      assert.ok(all.length > 0, `frame ${frame} has a switch`);
      for (const r of all) assert.ok(why.includes(r), `the reason "${r}" is shown: ${why}`);
    }
    for (const r of reasons) assert.ok(why.includes(r));
    await page.screenshot({ path: join(shots, `trees-${team}-frame-${frame}.png`) });
    assert.deepEqual(page.errors, []);
    await page.close();
  }
});

test("a #frame= URL opens at that frame and team, and follows the frame shown", async () => {
  const page = await openPage("#frame=777&team=blue");
  await waitForFrame(page, 777);
  assert.equal(await page.evaluate(() => window.vsssViewer.state.team), "blue");
  assert.equal(await page.$eval("#team-tabs .shown", (b) => b.dataset.team), "blue");
  await page.click("#field");
  await press(page, "ArrowRight");
  await waitForFrame(page, 778);
  assert.equal(await page.evaluate(() => location.hash), "#frame=778&team=blue");
  await page.evaluate(() => { location.hash = "#frame=1500&team=yellow"; });
  await waitForFrame(page, 1500);
  assert.equal(await page.evaluate(() => window.vsssViewer.state.team), "yellow");
  assert.deepEqual(page.errors, []);
  await page.close();
});

test("--follow shows the frames appended while the page is open, and scrubbing back pauses it", async () => {
  // The match log recorded again at the pace of live play (60 frames a second, whatever the
  // machine's speed: a simulation grows its log as fast as the machine plays, and on a fast one
  // the match was over before the page had watched it grow), its first second at once.
  const growing = join(dir, "growing.vsslog");
  const recorder = spawn(pacedRecord, [log, growing, "28", "60"], { stdio: "ignore" });
  children.push(recorder);
  for (let i = 0; i < 200; ++i) {
    try { if (readFileSync(growing).length > 0) break; } catch { /* not there yet */ }
    await new Promise((r) => setTimeout(r, 25));
  }
  await new Promise((r) => setTimeout(r, 300));  // a first commit
  const live = await startView([growing, "--follow"]);
  const saved = url;
  url = live.url;
  try {
    const page = await openPage();
    const first = await shownFrame(page);
    assert.ok(await page.evaluate(() => window.vsssViewer.state.live), "a followed log opens live");
    // Live: the page shows newer frames as they are committed.
    await page.waitForFunction((f) => window.vsssViewer.state.drawn.frame > f + 120, { timeout: 10000 }, first)
      .catch(async () => assert.fail(`still at frame ${await shownFrame(page)} (opened at ${first})`));
    await page.screenshot({ path: join(shots, "follow-live.png") });
    // One frame back: the view stays there while the recording goes on.
    await page.click("#field");
    await press(page, "ArrowLeft");
    // The page leaves live at once; the frame one back is drawn when it arrives.
    await page.waitForFunction(() => {
      const s = window.vsssViewer.state;
      return !s.live && s.drawn.frame === s.wanted;
    });
    const held = await shownFrame(page);
    const known = await page.evaluate(() => window.vsssViewer.state.match.last_frame);
    await page.waitForFunction((k) => window.vsssViewer.state.match.last_frame > k + 120, { timeout: 10000 }, known);
    assert.equal(await shownFrame(page), held);
    // Back to live.
    await page.click("#go-live");
    const newest = await page.evaluate(() => window.vsssViewer.state.match.last_frame);
    await page.waitForFunction((n) => window.vsssViewer.state.drawn.frame >= n, { timeout: 5000 }, newest);
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    url = saved;
    recorder.kill("SIGTERM");
    live.child.kill("SIGTERM");
  }
});
