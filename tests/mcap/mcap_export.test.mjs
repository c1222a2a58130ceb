// `vsss export --mcap` read back by an independent reader: @mcap/core (the MCAP project's own
// TypeScript library, the one Foxglove's and Lichtblick's players are built on), zstd decoded by
// fzstd, the JSON schemas compared with @foxglove/schemas. Run by CTest as
//   node --test tests/mcap/mcap_export.test.mjs   with VSSS=<the vsss binary>, from the source root.
// It plays its own short match (vsss simulate --duration 20) in a temporary directory, exports it
// and checks: the data, summary and chunk CRCs; the indexes; each channel's schema name and
// encoding as docs/export.md lists them; one message per frame on every per-frame channel; log
// times that never go back (and strictly increase per channel); an indexed read of a 10 s window
// that returns exactly that window's messages; a SceneUpdate that holds the robots and the ball of
// the log's frame (vsss replay inspect --json) where the frame has them.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { crc32 } from "node:zlib";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";
import { createRequire } from "node:module";

// @foxglove/schemas has no ESM entry for its JSON schemas: loaded as CommonJS.
const foxglove = createRequire(import.meta.url)("@foxglove/schemas/jsonschema");

const vsss = process.env.VSSS;
assert.ok(vsss, "set VSSS to the vsss binary");

const dir = mkdtempSync(join(tmpdir(), "vsss-mcap-"));
process.on("exit", () => rmSync(dir, { recursive: true, force: true }));
const log = join(dir, "match.vsslog");
const out = join(dir, "match.mcap");
const run = (...args) => execFileSync(vsss, args, { encoding: "utf8", maxBuffer: 1 << 28 });
run("simulate", "--seed", "7", "--duration", "20", "--yellow", "vsss", "--blue", "vsss", "--out", log);
run("export", log, "--mcap", out);
const bytes = new Uint8Array(readFileSync(out));
const info = JSON.parse(run("replay", "info", log, "--json"));

const decompressHandlers = {
  zstd: (buffer, size) => {
    const plain = decompress(buffer, new Uint8Array(Number(size)));
    assert.equal(plain.length, Number(size));
    return plain;
  },
};
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
const decoder = new TextDecoder();
const json = (message) => JSON.parse(decoder.decode(message.data));

// Every record of the file in order, by the streaming reader (which checks each chunk's CRC and
// that a channel is defined before its messages).
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
const records = [];
for (let r; (r = stream.nextRecord()); ) records.push(r);
assert.ok(stream.done(), "the stream reader reached the end of the file");

// The channels docs/export.md documents: topic -> schema. Per robot: /<team>/robot<id>/behaviour.
// The field and the triangulation's edges do not change from frame to frame: written at the
// first frame, then each second and when the sides change.
const everySecond = { "/field": "foxglove.SceneUpdate", "/triangulation": "foxglove.SceneUpdate" };
const perFrame = {
  "/robots": "foxglove.SceneUpdate",
  "/plans": "foxglove.SceneUpdate",
  "/referee": "vsss.RefereeCommand",
  "/yellow/roles": "vsss.TeamRoles",
  "/yellow/timing": "vsss.TickTiming",
  "/blue/roles": "vsss.TeamRoles",
  "/blue/timing": "vsss.TickTiming",
};
const behaviourTopic = /^\/(yellow|blue)\/robot\d+\/behaviour$/;
const frames = info.frames;

test("the file's CRCs validate", () => {
  const dataEnd = Number(reader.dataEndOffset);
  assert.equal(reader.dataSectionCrc, crc32(bytes.subarray(0, dataEnd)), "data section CRC");
  assert.ok(reader.footer.summaryCrc !== 0, "the footer has a summary CRC (checked by Initialize)");
  const footerAt = bytes.length - 8 - (1 + 8 + 20);
  const summaryStart = Number(reader.footer.summaryStart);
  assert.equal(reader.footer.summaryCrc, crc32(bytes.subarray(summaryStart, footerAt + 9 + 16)));
  assert.equal(records.at(-1).type, "Footer");
});

test("the indexes validate: chunk indexes, message indexes and statistics agree", async () => {
  assert.ok(reader.chunkIndexes.length > 0);
  let previousEnd = 0n;
  for (const c of reader.chunkIndexes) {
    assert.equal(c.compression, "zstd");
    assert.ok(c.uncompressedSize <= 4n * 1024n * 1024n, "a chunk at most 4 MiB");
    assert.ok(c.messageStartTime <= c.messageEndTime);
    assert.ok(c.messageStartTime >= previousEnd, "chunks in time order");
    previousEnd = c.messageEndTime;
    // The chunk record is where the index says, with the sizes it says.
    const view = new DataView(bytes.buffer, bytes.byteOffset + Number(c.chunkStartOffset));
    assert.equal(view.getUint8(0), 0x06);
    assert.equal(BigInt(9) + view.getBigUint64(1, true), c.chunkLength);
  }
  const streamed = records.filter((r) => r.type === "Message");
  assert.equal(BigInt(streamed.length), reader.statistics.messageCount);
  let indexed = 0;
  const counts = new Map();
  for await (const m of reader.readMessages()) {
    ++indexed;
    counts.set(m.channelId, (counts.get(m.channelId) ?? 0n) + 1n);
  }
  assert.equal(indexed, streamed.length, "the indexed read returns every message");
  assert.deepEqual(counts, new Map(reader.statistics.channelMessageCounts));
  assert.equal(BigInt(reader.channelsById.size), BigInt(reader.statistics.channelCount));
});

test("every channel's schema name and encoding are as documented", () => {
  const topics = new Map([...reader.channelsById.values()].map((c) => [c.topic, c]));
  for (const [topic, schema] of Object.entries({ ...perFrame, ...everySecond })) {
    const channel = topics.get(topic);
    assert.ok(channel, `channel ${topic}`);
    assert.equal(reader.schemasById.get(channel.schemaId).name, schema, topic);
  }
  assert.ok(topics.has("/events"));
  assert.equal(reader.schemasById.get(topics.get("/events").schemaId).name, "foxglove.Log");
  const behaviours = [...topics.keys()].filter((t) => behaviourTopic.test(t));
  assert.equal(behaviours.length, 6, "one behaviour channel per robot of the two teams");
  for (const t of behaviours)
    assert.equal(reader.schemasById.get(topics.get(t).schemaId).name, "vsss.RobotBehaviour");
  for (const c of reader.channelsById.values()) {
    assert.equal(c.messageEncoding, "json", c.topic);
    const schema = reader.schemasById.get(c.schemaId);
    assert.equal(schema.encoding, "jsonschema", c.topic);
    const text = JSON.parse(decoder.decode(schema.data));
    assert.equal(text.title, schema.name);
    // Foxglove's schemas exactly as @foxglove/schemas publishes them.
    if (schema.name.startsWith("foxglove."))
      assert.deepEqual(text, foxglove[schema.name.slice("foxglove.".length)], schema.name);
  }
});

test("message counts: one message per frame on every per-frame channel", () => {
  const counts = new Map(reader.statistics.channelMessageCounts);
  for (const c of reader.channelsById.values()) {
    if (c.topic === "/events" || c.topic in everySecond) continue;
    assert.equal(counts.get(c.id), BigInt(frames), `${c.topic}: one message per frame`);
  }
  // The static channels: one message a second of match, the first at the first frame.
  for (const topic of Object.keys(everySecond)) {
    const c = [...reader.channelsById.values()].find((ch) => ch.topic === topic);
    const times = records.filter((r) => r.type === "Message" && r.channelId === c.id)
      .map((r) => Number(r.logTime) / 1e9);
    assert.equal(times[0], 0, `${topic} from the first frame`);
    for (let i = 1; i < times.length; ++i) {
      const gap = times[i] - times[i - 1];
      assert.ok(gap <= 1.0 + 1 / 60 + 1e-9, `${topic}: ${gap} s between two messages`);
    }
    assert.ok(Math.abs(times.length - Math.ceil(info.duration_s)) <= 2, `${topic}: ${times.length}`);
  }
  // The events channel: every event of the log and every role switch.
  const events = counts.get([...reader.channelsById.values()].find((c) => c.topic === "/events").id);
  const switches = Object.values(info.holds.role_switches).reduce((a, b) => a + b, 0);
  assert.equal(events, BigInt(info.holds.events + switches));
  let staticCount = 0n;
  for (const c of reader.channelsById.values())
    if (c.topic in everySecond) staticCount += counts.get(c.id);
  assert.equal(reader.statistics.messageCount,
               BigInt(frames * (reader.channelsById.size - 3)) + events + staticCount);
});

test("log times never go back, and increase on every per-frame channel", () => {
  let previous = -1n;
  const last = new Map();
  for (const r of records) {
    if (r.type !== "Message") continue;
    assert.ok(r.logTime >= previous, "log times in file order never go back");
    previous = r.logTime;
    const topic = reader.channelsById.get(r.channelId).topic;
    if (topic !== "/events" && last.has(r.channelId))
      assert.ok(r.logTime > last.get(r.channelId), `${topic} increases`);
    last.set(r.channelId, r.logTime);
  }
  // Log time is match time: the first frame at 0 s, the last at the match's duration.
  assert.equal(reader.statistics.messageStartTime, 0n);
  assert.ok(Math.abs(Number(reader.statistics.messageEndTime) / 1e9 - info.duration_s) < 0.05);
});

test("an indexed read of a 10 s window returns exactly that window's messages", async () => {
  const start = 5_000_000_000n, end = 15_000_000_000n;
  const expected = records
    .filter((r) => r.type === "Message" && r.logTime >= start && r.logTime <= end)
    .map((r) => `${r.channelId}/${r.sequence}`);
  const got = [];
  for await (const m of reader.readMessages({ startTime: start, endTime: end }))
    got.push(`${m.channelId}/${m.sequence}`);
  assert.ok(expected.length > 0);
  assert.deepEqual(got.sort(), expected.sort());
  // About 600 frames of every per-frame channel.
  const robots = [...reader.channelsById.values()].find((c) => c.topic === "/robots").id;
  const n = got.filter((k) => k.startsWith(`${robots}/`)).length;
  assert.ok(Math.abs(n - 601) <= 2, `${n} /robots messages in 10 s`);
});

test("a SceneUpdate decodes to the robots and the ball of the log's frame", async () => {
  for (const frame of [0, 600, 1100]) {
    const inspected = JSON.parse(run("replay", "inspect", log, "--frame", String(frame), "--json"));
    const t = BigInt(Math.round(inspected.time_s * 1e9));
    let scene;
    for await (const m of reader.readMessages({ topics: ["/robots"], startTime: t, endTime: t }))
      scene = json(m);
    assert.ok(scene, `a /robots message at frame ${frame}`);
    const byId = new Map(scene.entities.map((e) => [e.id, e]));
    for (const team of ["yellow", "blue"]) {
      assert.ok(inspected.observed[team].length > 0);
      for (const r of inspected.observed[team]) {
        const e = byId.get(`${team}/${r.robot}`);
        assert.ok(e, `${team} robot ${r.robot} at frame ${frame}`);
        const p = e.cubes[0].pose.position;
        assert.ok(Math.abs(p.x - r.position_m[0]) <= 1e-4 && Math.abs(p.y - r.position_m[1]) <= 1e-4,
                  `${team} ${r.robot}: ${p.x},${p.y} vs ${r.position_m}`);
        const yaw = 2 * Math.atan2(e.cubes[0].pose.orientation.z, e.cubes[0].pose.orientation.w);
        const d = Math.atan2(Math.sin(yaw - r.heading_rad), Math.cos(yaw - r.heading_rad));
        assert.ok(Math.abs(d) < 1e-3, `${team} ${r.robot} heading`);
      }
    }
    const robotsSeen = inspected.observed.yellow.length + inspected.observed.blue.length;
    if (inspected.ball) {
      const b = byId.get("ball").spheres[0].pose.position;
      assert.ok(Math.abs(b.x - inspected.ball.position_m[0]) <= 1e-4);
      assert.ok(Math.abs(b.y - inspected.ball.position_m[1]) <= 1e-4);
      assert.equal(scene.entities.length, robotsSeen + 1);
    } else {
      assert.equal(scene.entities.length, robotsSeen);
    }
  }
});
