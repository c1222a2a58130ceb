// vsss view: the page. Plain JS, no build step. Everything it shows comes from the JSON API
// (docs/viewer.md); it keeps only a cache of frames. window.vsssViewer exposes the state and a
// few functions to the browser tests (tests/viewer).
'use strict';

(() => {
  const COLORS = { yellow: 'rgb(245,208,0)', blue: 'rgb(40,100,255)' };
  const BALL = 'rgb(255,128,0)';
  const ROLE_LETTER = { goalkeeper: 'G', main: 'M', assistant: 'A' };
  const TRAIL_FRAMES = 120;       // 2 s of positions behind the robots and the ball
  const CACHE_LIMIT = 4000;       // frames kept in memory
  const PREFETCH = 60;            // frames fetched at once while playing at 1x (0.8 MB of JSON)

  const $ = (id) => document.getElementById(id);
  const state = {
    match: null, timeline: null, timing: null, trees: {}, positioning: {},
    frame: -1, team: null, playing: false, speed: 1, playPos: 0, playPull: 0, lastTick: 0,
    cache: new Map(), rrt: new Map(), pending: new Map(), seekToken: 0, wanted: null, overviewVersion: 0,
    drawn: { frame: -1, count: 0 }, lastSeekMs: null, zoom: null, follow: false, live: false,
  };

  // ---- data ---------------------------------------------------------------------------------

  async function api(path) {
    const res = await fetch(path, { cache: 'no-store' });
    const body = await res.json();
    if (!res.ok) throw new Error(body.error || `HTTP ${res.status}`);
    return body;
  }

  function remember(frame, data) {
    state.cache.set(frame, data);
    if (state.cache.size > CACHE_LIMIT) state.cache.delete(state.cache.keys().next().value);
  }

  // One frame, from the cache or the API; concurrent asks for the same frame share one request.
  function frameData(n) {
    if (state.cache.has(n)) return Promise.resolve(state.cache.get(n));
    if (state.pending.has(n)) return state.pending.get(n);
    const p = api(`/api/frame?frame=${n}`).then((d) => {
      remember(n, d);
      state.pending.delete(n);
      return d;
    }, (e) => { state.pending.delete(n); throw e; });
    state.pending.set(n, p);
    return p;
  }

  // Frames first .. first + count - 1 into the cache, in one request, from the first of them not
  // there yet (so that a window asked for again is not fetched again).
  let prefetching = false;
  async function prefetch(first, count) {
    const m = state.match;
    first = Math.max(m.first_frame, first);
    count = Math.min(count, m.last_frame - first + 1);
    while (count > 0 && state.cache.has(first)) { ++first; --count; }
    count = Math.min(count, 240);
    if (prefetching || count < 1) return;
    prefetching = true;
    try {
      const d = await api(`/api/frames?first=${first}&count=${count}`);
      for (const f of d.frames) remember(f.inspection.frame, f);
    } catch (e) { showError(e); }
    prefetching = false;
  }

  function rrtData(n) {
    if (state.rrt.has(n)) return Promise.resolve(state.rrt.get(n));
    return api(`/api/rrt?frame=${n}`).then((d) => {
      state.rrt.set(n, d);
      if (state.rrt.size > 200) state.rrt.delete(state.rrt.keys().next().value);
      return d;
    });
  }

  // ---- moving -------------------------------------------------------------------------------

  function clampFrame(n) {
    const m = state.match;
    return Math.max(m.first_frame, Math.min(m.last_frame, Math.round(n)));
  }

  // A frame lost to damage (a gap of the timeline) is stepped over, in the direction of travel.
  function skipGap(n, dir) {
    for (const [a, b] of tl().gaps) {
      if (n < a || n > b) continue;
      const out = dir > 0 && b < state.match.last_frame ? b + 1 : a > state.match.first_frame ? a - 1 : b + 1;
      return clampFrame(out);
    }
    return n;
  }

  // Shows frame n: resolves once the field, the trees and the reason are drawn. A later seek
  // overtakes an earlier one still loading, which then draws nothing.
  async function seek(n, opts = {}) {
    if (!state.match || state.match.last_frame < state.match.first_frame) return;
    n = skipGap(clampFrame(n), n >= state.frame ? 1 : -1);
    // A move of the user's leaves live at once, not when its frame arrives: otherwise a live
    // update started meanwhile takes the newer seek token and the user's move is dropped.
    if (!opts.keepLive) state.live = false;
    state.wanted = n;  // what the newest seek asked for: drawn.frame reaches it when it is shown
    const token = ++state.seekToken;
    const t0 = performance.now();
    try {
      const wantRrt = $('show-rrt').checked;
      const [data, rrt] = await Promise.all([frameData(n), wantRrt ? rrtData(n) : null]);
      if (token !== state.seekToken) return;
      state.frame = n;
      render(data, rrt);
      state.lastSeekMs = performance.now() - t0;
      if ($('show-trail').checked) ensureTrail(n);
    } catch (e) {
      if (token === state.seekToken) showError(e);
    }
  }

  function ensureTrail(n) {
    const first = Math.max(state.match.first_frame, n - TRAIL_FRAMES);
    if (!state.cache.has(first) || !state.cache.has(Math.max(first, n - 1)))
      prefetch(first, n - first).then(() => { if (state.frame === n) redraw(); });
  }

  function redraw() {
    const d = state.cache.get(state.frame);
    if (d) render(d, $('show-rrt').checked ? state.rrt.get(state.frame) : null);
  }

  // The first frame after (dir > 0) or before (dir < 0) the shown one in the sorted list.
  function nextIn(frames, dir) {
    if (dir > 0) { for (const f of frames) if (f > state.frame) return f; }
    else { for (let i = frames.length - 1; i >= 0; --i) if (frames[i] < state.frame) return frames[i]; }
    return null;
  }
  const sortedUnique = (a) => [...new Set(a)].sort((x, y) => x - y);
  // Until the timeline has arrived (it is built while the first frames are served) there is
  // nowhere to jump to.
  const noTimeline = { switches: {}, events: [], over_budget: {}, referee: [], gaps: [] };
  const tl = () => state.timeline || noTimeline;
  const switchFrames = () => sortedUnique(Object.values(tl().switches).flat().map((s) => s.frame));
  const eventFrames = () => sortedUnique(tl().events.filter((e) => e.kind === 'goal' || e.kind === 'foul').map((e) => e.frame));
  const overFrames = () => sortedUnique(Object.values(tl().over_budget).flat());

  function jump(frames, dir) {
    const f = nextIn(frames, dir);
    if (f !== null) { pause(); seek(f); }
  }

  // ---- playback -----------------------------------------------------------------------------

  function play() {
    if (state.frame >= state.match.last_frame && !state.follow) seek(state.match.first_frame);
    state.playing = true;
    state.playPos = state.frame + 0.5;  // the middle of the frame shown (tick)
    state.playPull = 0;
    state.lastTick = performance.now();
    $('play').innerHTML = '&#10074;&#10074;';
    requestAnimationFrame(tick);
  }
  function pause() {
    state.playing = false;
    $('play').innerHTML = '&#9654;';
  }

  // At each animation frame the match time moves on by the wall time times the speed; the frame
  // for that time is drawn when loaded, so a slow answer skips frames instead of lagging behind.
  function tick(now) {
    if (!state.playing) return;
    const dt = Math.min(0.25, (now - state.lastTick) / 1000);
    state.lastTick = now;
    state.playPos += dt * state.match.frame_rate_hz * state.speed;
    if (state.playPos >= state.match.last_frame) {
      state.playPos = state.match.last_frame;
      if (!state.follow) pause();
    }
    // At 1x and slower a frame not loaded yet is waited for, as a video player buffers (at the
    // start, or behind a slow answer): the time holds at the frame shown instead of skipping.
    if (state.speed <= 1 && !state.cache.has(Math.min(state.frame + 1, state.match.last_frame)))
      state.playPos = Math.min(state.playPos, state.frame + 0.5);
    const target = Math.floor(state.playPos);
    // At 1x and slower the match and the screen both tick at 60 Hz: an animation frame a little
    // early or late would put two frames in one screen frame and none in the next (one skipped,
    // one shown twice). The match time is pulled a little toward the middle of the frame it is
    // in, so that jitter never crosses a frame's edge; the pull is kept within half a frame of
    // the wall clock all told, so a screen that is really slower (or an animation frame really
    // missed) still skips a frame rather than lag.
    if (state.speed <= 1) {
      const pull = 0.25 * (target + 0.5 - state.playPos);
      if (Math.abs(state.playPull + pull) <= 0.5) {
        state.playPos += pull;
        state.playPull += pull;
      }
    }
    // The next window is asked for once less than half of one is loaded ahead: a request every
    // second or so at 1x, not one per frame played (each of them tens of frames to parse).
    const batch = Math.max(PREFETCH, Math.ceil(state.speed * 60));
    if (!state.cache.has(Math.min(target + Math.floor(batch / 2), state.match.last_frame)))
      prefetch(target, batch);
    if (target !== state.frame && state.cache.has(target)) {
      state.frame = target;
      render(state.cache.get(target), null);
    }
    if (state.playing) requestAnimationFrame(tick);
  }

  // ---- the field ----------------------------------------------------------------------------

  const view = { scale: 1, cx: 0, cy: 0 };

  // Field metres to CSS pixels of the field canvas.
  function toPixel(x, y) { return [view.cx + x * view.scale, view.cy - y * view.scale]; }
  function toField(px, py) { return [(px - view.cx) / view.scale, (view.cy - py) / view.scale]; }

  function fitField(canvas) {
    const f = state.match.field;
    const w = canvas.clientWidth, h = canvas.clientHeight, dpr = window.devicePixelRatio || 1;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    const spanX = f.length_m + 2 * (f.goal_depth_m + f.wall_thickness_m) + 0.04;
    const spanY = f.width_m + 2 * f.wall_thickness_m + 0.04;
    view.scale = Math.min(w / spanX, h / spanY);
    view.cx = w / 2;
    view.cy = h / 2;
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return ctx;
  }

  function path(ctx, points, close) {
    ctx.beginPath();
    points.forEach(([x, y], i) => { const [px, py] = toPixel(x, y); i ? ctx.lineTo(px, py) : ctx.moveTo(px, py); });
    if (close) ctx.closePath();
  }

  function drawPitch(ctx) {
    const f = state.match.field, L = f.length_m / 2, W = f.width_m / 2, c = f.corner_triangle_m;
    const gw = f.goal_width_m / 2, gd = f.goal_depth_m, t = f.wall_thickness_m;
    ctx.fillStyle = '#1d1f21';
    ctx.fillRect(0, 0, ctx.canvas.clientWidth, ctx.canvas.clientHeight);
    // The walls, then the playing surface inside them with the corner triangles cut off.
    path(ctx, [[-L - gd - t, -W - t], [L + gd + t, -W - t], [L + gd + t, W + t], [-L - gd - t, W + t]], true);
    ctx.fillStyle = '#555'; ctx.fill();
    path(ctx, [[-L + c, -W], [L - c, -W], [L, -W + c], [L, -gw], [L + gd, -gw], [L + gd, gw], [L, gw],
      [L, W - c], [L - c, W], [-L + c, W], [-L, W - c], [-L, gw], [-L - gd, gw], [-L - gd, -gw], [-L, -gw], [-L, -W + c]], true);
    ctx.fillStyle = '#0d0d0d'; ctx.fill();
    ctx.strokeStyle = '#bbb'; ctx.lineWidth = 1;
    path(ctx, [[0, -W], [0, W]]); ctx.stroke();
    const [cx, cy] = toPixel(0, 0);
    ctx.beginPath(); ctx.arc(cx, cy, f.centre_radius_m * view.scale, 0, 2 * Math.PI); ctx.stroke();
    const ad = f.goal_area_depth_m, aw = f.goal_area_width_m / 2;
    for (const s of [-1, 1]) {
      path(ctx, [[s * L, -aw], [s * (L - ad), -aw], [s * (L - ad), aw], [s * L, aw]]); ctx.stroke();
      path(ctx, [[s * L, -gw], [s * L, gw]]); ctx.strokeStyle = '#888'; ctx.stroke(); ctx.strokeStyle = '#bbb';
    }
  }

  // The team's frame (it attacks +x) to the field's: rotated by pi when it defends +x.
  const fromTeam = (team, data, [x, y]) => (data.defends_positive_x[team] ? [-x, -y] : [x, y]);

  function drawDelaunay(ctx, data) {
    const team = state.team, p = state.positioning[team];
    if (!p || !p.assistant) return;
    const pts = p.assistant.ball_m;
    const topHalf = pts.every(([, y]) => y >= 0);
    ctx.lineWidth = 1;
    for (const mirrorY of topHalf ? [1, -1] : [1]) {
      ctx.strokeStyle = mirrorY > 0 ? 'rgba(120,220,120,0.6)' : 'rgba(120,220,120,0.3)';
      for (const tri of p.assistant.triangles) {
        path(ctx, tri.map((i) => fromTeam(team, data, [pts[i][0], mirrorY * pts[i][1]])), true);
        ctx.stroke();
      }
    }
  }

  function drawRrt(ctx, rrt) {
    ctx.lineWidth = 0.6;
    for (const t of rrt.inspection.teams) {
      ctx.strokeStyle = t.color === 'yellow' ? 'rgba(245,208,0,0.35)' : 'rgba(80,140,255,0.4)';
      for (const r of t.robots) for (const c of r.rrt_calls) {
        const g = c.regenerated_tree;
        if (!g) continue;
        ctx.beginPath();
        for (const [a, b] of g.edge) {
          const [ax, ay] = toPixel(...g.vertex_m[a]), [bx, by] = toPixel(...g.vertex_m[b]);
          ctx.moveTo(ax, ay); ctx.lineTo(bx, by);
        }
        ctx.stroke();
      }
    }
  }

  function drawTrail(ctx, n) {
    const lines = new Map();
    for (let k = n - TRAIL_FRAMES; k <= n; ++k) {
      const d = state.cache.get(k);
      if (!d) continue;
      const i = d.inspection;
      if (i.ball) (lines.get('ball') || lines.set('ball', []).get('ball')).push(i.ball.position_m);
      for (const team of ['yellow', 'blue']) for (const r of i.observed[team] || []) {
        const key = `${team}${r.robot}`;
        (lines.get(key) || lines.set(key, []).get(key)).push(r.position_m);
      }
    }
    ctx.lineWidth = 1.5;
    for (const [key, pts] of lines) {
      ctx.strokeStyle = key === 'ball' ? 'rgba(255,128,0,0.5)' : key.startsWith('yellow') ? 'rgba(245,208,0,0.4)' : 'rgba(40,100,255,0.5)';
      path(ctx, pts); ctx.stroke();
    }
  }

  function drawRobot(ctx, team, r, role) {
    const s = state.match.field.robot_size_m * view.scale, [px, py] = toPixel(...r.position_m);
    ctx.save();
    ctx.translate(px, py);
    ctx.rotate(-r.heading_rad);
    ctx.fillStyle = COLORS[team];
    ctx.fillRect(-s / 2, -s / 2, s, s);
    // The heading: a dark wedge at the front edge, away from the centre pixel.
    ctx.fillStyle = '#000';
    ctx.beginPath(); ctx.moveTo(s / 2, 0); ctx.lineTo(s / 4, -s / 5); ctx.lineTo(s / 4, s / 5); ctx.closePath(); ctx.fill();
    ctx.restore();
    ctx.fillStyle = '#fff';
    ctx.font = `${Math.max(10, Math.round(s * 0.45))}px sans-serif`;
    ctx.fillText(`${r.robot}${role ? ' ' + ROLE_LETTER[role] : ''}`, px + s * 0.6, py - s * 0.6);
  }

  function render(data, rrt) {
    const canvas = $('field'), ctx = fitField(canvas), i = data.inspection;
    drawPitch(ctx);
    if ($('show-delaunay').checked) drawDelaunay(ctx, data);
    if (rrt) drawRrt(ctx, rrt);
    if ($('show-trail').checked) drawTrail(ctx, i.frame);
    for (const t of i.teams) for (const r of t.robots) {
      // The chosen paths (each RRT call's), then the target control drove to.
      ctx.strokeStyle = t.color === 'yellow' ? 'rgba(255,235,120,0.9)' : 'rgba(130,170,255,0.9)';
      ctx.lineWidth = 1.5;
      for (const c of r.rrt_calls) if (c.path_m.length > 1) { path(ctx, c.path_m); ctx.stroke(); }
      if (r.present) {
        const [tx, ty] = toPixel(...r.target_m);
        ctx.beginPath(); ctx.moveTo(tx - 4, ty - 4); ctx.lineTo(tx + 4, ty + 4); ctx.moveTo(tx + 4, ty - 4); ctx.lineTo(tx - 4, ty + 4); ctx.stroke();
      }
    }
    if (data.ball_prediction_m.length > 1) {
      ctx.setLineDash([4, 4]); ctx.strokeStyle = 'rgba(255,160,60,0.8)'; ctx.lineWidth = 1;
      path(ctx, data.ball_prediction_m); ctx.stroke(); ctx.setLineDash([]);
    }
    for (const team of ['yellow', 'blue']) {
      const t = i.teams.find((x) => x.color === team);
      for (const r of i.observed[team] || []) {
        const role = t && (t.roles.find((x) => x.robot === r.robot) || {}).role;
        drawRobot(ctx, team, r, role);
      }
    }
    if (i.ball) {
      const [bx, by] = toPixel(...i.ball.position_m);
      ctx.fillStyle = BALL;
      ctx.beginPath(); ctx.arc(bx, by, Math.max(3, state.match.field.ball_radius_m * view.scale), 0, 2 * Math.PI); ctx.fill();
    }
    // The canvases first: their sizes are read before the panels' text changes, which would
    // otherwise force a layout of the whole page in the middle of the frame (4 ms a frame).
    renderTimeline();
    renderTiming();
    renderHeader(i);
    renderTrees(i);
    renderWhy(i);
    // `at`: the wall time (ms since the epoch) it was drawn, for the measurements of docs/viewer.md.
    state.drawn = { frame: i.frame, count: state.drawn.count + 1, at: performance.timeOrigin + performance.now() };
    const hash = `#frame=${i.frame}&team=${state.team || ''}`;
    if (location.hash !== hash && !state.playing) history.replaceState(null, '', hash);
  }

  function renderHeader(i) {
    const r = i.referee;
    $('clock').textContent = `${i.time_s.toFixed(2)} s`;
    $('referee').textContent = `${r.foul}${r.team !== 'none' ? ' ' + r.team : ''} · ${r.half}`;
    $('frame-label').textContent = `frame ${i.frame} / ${state.match.last_frame}` +
      (state.lastSeekMs !== null ? ` · ${state.lastSeekMs.toFixed(0)} ms` : '');
    $('live').textContent = state.follow ? (state.live ? 'LIVE' : 'recording (paused view)') : '';
    $('live').className = state.live ? 'on' : '';
  }

  // ---- trees --------------------------------------------------------------------------------

  // Each robot's column keeps its tree's elements while its role stays; a frame only changes
  // the classes.
  const columns = new Map();

  function buildTree(col, def) {
    col.body.textContent = '';
    col.nodes = new Map();
    const depth = (n) => (n.parent < 0 ? 0 : 1 + depth(def.nodes[n.parent]));
    for (const n of def.nodes) {
      const el = document.createElement('div');
      el.className = 'node';
      el.dataset.id = n.id;
      el.style.paddingLeft = `${3 + depth(n) * 10}px`;
      el.innerHTML = `${escapeHtml(n.name)} <span class="kind">${n.type === n.name ? '' : escapeHtml(n.type)}</span>`;
      col.body.appendChild(el);
      col.nodes.set(n.id, { el, def: n });
    }
  }

  function renderTrees(i) {
    const box = $('trees');
    const t = i.teams.find((x) => x.color === state.team);
    const trees = state.trees[state.team];
    if (!t || !trees) {
      box.textContent = state.team ? `no trace of ${state.team} at this frame` : 'no team with behaviour trees';
      columns.clear();
      return;
    }
    if (columns.size && ![...columns.keys()].every((k) => k.startsWith(state.team + ':'))) { box.textContent = ''; columns.clear(); }
    for (const r of t.robots) {
      const key = `${state.team}:${r.robot}`;
      let col = columns.get(key);
      if (!col) {
        const el = document.createElement('div');
        el.className = 'robot-tree';
        el.dataset.robot = r.robot;
        const h = document.createElement('h3'), body = document.createElement('div');
        el.append(h, body);
        box.appendChild(el);
        col = { el, h, body, role: null, nodes: new Map() };
        columns.set(key, col);
      }
      if (col.role !== r.role) {
        col.role = r.role;
        col.el.dataset.role = r.role;
        if (trees.roles[r.role]) buildTree(col, trees.roles[r.role]); else col.body.textContent = 'no tree';
      }
      const w = r.command;
      col.h.textContent = `${r.robot} · ${r.role} · ${r.root_status}` + (r.present ? '' : ' (lost)');
      col.el.dataset.switched = t.switches.some((x) => x.robot === r.robot) ? 'true' : 'false';
      col.h.title = `leaf: ${r.executing_leaf || '-'}\nwheels ${w.left_radps.toFixed(1)} / ${w.right_radps.toFixed(1)} rad/s\ntree ${r.timing_ms.tree.toFixed(3)} ms`;
      const ticked = new Map(r.nodes.map((n) => [n.id, n]));
      // The trace's halted ids are of the tree that was running: the role's own, unless the robot
      // switched role at this frame, when they are its previous role's (core/team/team.cpp).
      const sw = t.switches.find((x) => x.robot === r.robot);
      const halted = new Set(sw ? [] : r.halted);
      if (sw && r.halted.length && trees.roles[sw.from]) {
        const names = r.halted.map((id) => (trees.roles[sw.from].nodes[id] || { name: `#${id}` }).name);
        col.h.textContent += ` · halted in its ${sw.from} tree: ${names.join(', ')}`;
      }
      for (const [id, { el, def }] of col.nodes) {
        const n = ticked.get(id), status = n ? n.status : 'none';
        el.className = `node st-${status}` + (halted.has(id) ? ' halted' : '') + (id === r.executing_leaf_id ? ' executing' : '');
        el.dataset.status = status;
        el.title = `${def.path}\n${n ? `${status}, ${(n.duration_ns / 1000).toFixed(1)} µs` : 'not ticked'}${halted.has(id) ? ', halted' : ''}`;
      }
    }
  }

  // ---- why ----------------------------------------------------------------------------------

  function renderWhy(i) {
    const box = $('why');
    const parts = [];
    for (const t of i.teams) for (const s of t.switches) {
      const rows = s.costs.map((c) => `<tr><td>${c.robot}</td><td>${c.to_ball_s.toFixed(2)}</td><td>${c.to_own_goal_m.toFixed(2)}</td></tr>`).join('');
      parts.push(`<div class="switch" data-team="${t.color}" data-robot="${s.robot}"><b>${t.color} ${s.robot}: ${s.from} &rarr; ${s.to}</b><div class="reason">${escapeHtml(s.reason)}</div>` +
        `<table><tr><th>robot</th><th>to ball s</th><th>to own goal m</th></tr>${rows}</table></div>`);
    }
    if (!parts.length && state.team && tl().switches[state.team]) {
      const list = tl().switches[state.team];
      let last = null;
      for (const s of list) { if (s.frame > i.frame) break; last = s; }
      parts.push(last ? `<div class="last-switch">last switch of ${state.team}: frame ${last.frame}, robot ${last.robot} ${last.from} &rarr; ${last.to}: ${escapeHtml(last.reason)}</div>` :
        `<div class="last-switch">no role switch of ${state.team} yet</div>`);
    }
    box.innerHTML = parts.join('');
  }

  // ---- timeline and tick times --------------------------------------------------------------

  function fitCanvas(c) {
    const dpr = window.devicePixelRatio || 1, w = c.clientWidth, h = c.clientHeight;
    if (c.width !== Math.round(w * dpr)) c.width = Math.round(w * dpr);
    if (c.height !== Math.round(h * dpr)) c.height = Math.round(h * dpr);
    const ctx = c.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return [ctx, w, h];
  }

  // The timeline's markers, each with the row it is drawn in and the frame it jumps to.
  function markers() {
    const t = tl(), out = [];
    for (const r of t.referee) out.push({ frame: r.frame, row: 0, color: '#999' });
    for (const e of t.events) {
      if (e.kind === 'goal') out.push({ frame: e.frame, row: -1, color: '#3f3' });
      else if (e.kind === 'foul') out.push({ frame: e.frame, row: 1, color: '#f55' });
    }
    const teams = Object.keys(t.switches);
    teams.forEach((team, k) => { for (const s of t.switches[team]) out.push({ frame: s.frame, row: 2 + k, color: COLORS[team] }); });
    for (const team of Object.keys(t.over_budget)) for (const f of t.over_budget[team]) out.push({ frame: f, row: 4, color: '#f0f' });
    return out;
  }

  const frameX = (f, w) => { const m = state.match, span = Math.max(1, m.last_frame - m.first_frame); return ((f - m.first_frame) / span) * (w - 8) + 4; };
  const xFrame = (x, w) => { const m = state.match; return m.first_frame + ((x - 4) / (w - 8)) * Math.max(1, m.last_frame - m.first_frame); };

  // The timeline and the tick-time strip without their cursor, kept while what they show stays
  // the same: a match's markers and its 36,000 ticks are drawn again only when the data, the
  // canvas's size, the team or the zoom changed, or a followed log grew by a pixel's worth of
  // frames; a frame played or followed only copies them and draws the cursor (at 60 frames a
  // second, drawing them whole each time made the page fall behind).
  const backdrops = {};
  function withBackdrop(canvas, key, draw) {
    const [ctx, w, h] = fitCanvas(canvas);
    const full = `${key}|${canvas.width}x${canvas.height}`;
    let b = backdrops[canvas.id];
    if (!b || b.key !== full) {
      const c = document.createElement('canvas');
      c.width = canvas.width; c.height = canvas.height;
      const bctx = c.getContext('2d');
      bctx.setTransform(canvas.width / w, 0, 0, canvas.height / h, 0, 0);
      draw(bctx, w, h);
      b = backdrops[canvas.id] = { key: full, canvas: c };
    }
    ctx.save(); ctx.setTransform(1, 0, 0, 1, 0, 0); ctx.drawImage(b.canvas, 0, 0); ctx.restore();
    return [ctx, w, h];
  }

  function renderTimeline() {
    const m = state.match, canvas = $('timeline');
    // Frames per pixel: the markers move by less than a pixel until the log grows by that much.
    const perPx = Math.max(1, Math.floor((m.last_frame - m.first_frame) / Math.max(1, canvas.clientWidth)));
    const key = `${state.overviewVersion}|${m.first_frame}|${Math.floor(m.last_frame / perPx)}`;
    const [ctx, w, h] = withBackdrop(canvas, key, (ctx, w, h) => {
      ctx.fillStyle = '#111'; ctx.fillRect(0, 0, w, h);
      const rowH = (h - 6) / 5;
      for (const [a, b] of tl().gaps) {
        ctx.fillStyle = '#402020';
        ctx.fillRect(frameX(a, w), 0, Math.max(1, frameX(b, w) - frameX(a, w)), h);
      }
      for (const mk of markers()) {
        const x = Math.round(frameX(mk.frame, w)) + 0.5;
        ctx.strokeStyle = mk.color;
        ctx.beginPath();
        if (mk.row < 0) { ctx.moveTo(x, 0); ctx.lineTo(x, h); } else { ctx.moveTo(x, 3 + mk.row * rowH); ctx.lineTo(x, 3 + (mk.row + 1) * rowH - 1); }
        ctx.stroke();
      }
    });
    const x = frameX(state.frame, w);
    ctx.fillStyle = '#fff'; ctx.fillRect(x - 1, 0, 2, h);
  }

  function timingTeam() {
    const t = state.timing;
    return t && (state.team && t.tick_us[state.team] ? state.team : Object.keys(t.tick_us)[0]);
  }

  function renderTiming() {
    const t = state.timing, team = timingTeam();
    const z = t ? state.zoom || [t.first_frame, t.last_frame] : [0, 0];
    const [ctx, w, h] = withBackdrop($('timing'), `${state.overviewVersion}|${team}|${z[0]}|${z[1]}`, (ctx, w, h) => {
      ctx.fillStyle = '#111'; ctx.fillRect(0, 0, w, h);
      if (!team) return;
      const ticks = t.tick_us[team], span = Math.max(1, z[1] - z[0]);
      let top = t.budget_us * 1.5;
      const cols = [];
      for (let px = 0; px < w; ++px) {
        const a = Math.floor(z[0] + (px / w) * span), b = Math.max(a, Math.floor(z[0] + ((px + 1) / w) * span) - 1);
        let mx = -1;
        for (let f = a; f <= b; ++f) { const v = ticks[f - t.first_frame]; if (v !== undefined && v > mx) mx = v; }
        cols.push(mx);
        if (mx > top) top = Math.min(mx, t.budget_us * 5);
      }
      cols.forEach((v, px) => {
        if (v < 0) return;
        const bh = Math.min(h, (v / top) * h);
        ctx.fillStyle = v > t.budget_us ? '#f0f' : '#4a8';
        ctx.fillRect(px, h - bh, 1, bh);
      });
      const by = h - (t.budget_us / top) * h;
      ctx.strokeStyle = '#f44'; ctx.setLineDash([5, 3]);
      ctx.beginPath(); ctx.moveTo(0, by); ctx.lineTo(w, by); ctx.stroke(); ctx.setLineDash([]);
      ctx.fillStyle = '#f88'; ctx.fillText(`${(t.budget_us / 1000).toFixed(0)} ms budget · ${team}`, 4, Math.max(10, by - 2));
    });
    if (team && state.frame >= z[0] && state.frame <= z[1]) {
      ctx.fillStyle = '#fff'; ctx.fillRect(((state.frame - z[0]) / Math.max(1, z[1] - z[0])) * w - 1, 0, 2, h);
    }
  }

  // ---- input --------------------------------------------------------------------------------

  function onTimelinePointer(ev, click) {
    const c = $('timeline'), rect = c.getBoundingClientRect(), x = ev.clientX - rect.left;
    if (click) {
      let best = null;
      for (const mk of markers()) {
        const d = Math.abs(frameX(mk.frame, rect.width) - x);
        if (d <= 3 && (!best || d < best.d)) best = { d, frame: mk.frame };
      }
      if (best) { pause(); seek(best.frame); return; }
    }
    pause();
    seek(xFrame(x, rect.width));
  }

  function onKey(ev) {
    if (!state.match || ev.target.tagName === 'SELECT' || ev.ctrlKey || ev.metaKey || ev.altKey) return;
    const step = ev.shiftKey ? Math.round(state.match.frame_rate_hz) : 1;
    switch (ev.key) {
      case ' ': state.playing ? pause() : play(); break;
      case 'ArrowRight': pause(); seek(state.frame + step); break;
      case 'ArrowLeft': pause(); seek(state.frame - step); break;
      case 's': jump(switchFrames(), 1); break;
      case 'S': jump(switchFrames(), -1); break;
      case 'e': jump(eventFrames(), 1); break;
      case 'b': jump(overFrames(), 1); break;
      default: return;
    }
    ev.preventDefault();
  }

  function onHover(ev) {
    const box = $('hover'), d = state.cache.get(state.frame);
    if (!d) return;
    const rect = $('field').getBoundingClientRect();
    const [x, y] = toField(ev.clientX - rect.left, ev.clientY - rect.top);
    const size = state.match.field.robot_size_m;
    let text = null;
    for (const team of ['yellow', 'blue']) for (const r of d.inspection.observed[team] || []) {
      if (Math.hypot(r.position_m[0] - x, r.position_m[1] - y) > size * 0.75) continue;
      const t = d.inspection.teams.find((q) => q.color === team);
      const rt = t && t.robots.find((q) => q.robot === r.robot);
      text = `${team} ${r.robot}` + (rt ? ` · ${rt.role}\nleaf: ${rt.executing_leaf || '-'}\nwheels: ${rt.command.left_radps.toFixed(1)} / ${rt.command.right_radps.toFixed(1)} rad/s` : '');
    }
    box.hidden = !text;
    if (text) { box.textContent = text; box.style.left = `${ev.clientX - rect.left + 12}px`; box.style.top = `${ev.clientY - rect.top + 12}px`; }
  }

  function parseHash() {
    const p = new URLSearchParams(location.hash.slice(1));
    const frame = p.has('frame') ? Number(p.get('frame')) : null;
    return { frame: Number.isFinite(frame) ? frame : null, team: p.get('team') };
  }

  function setTeam(team) {
    if (!state.trees[team]) return;
    state.team = team;
    for (const b of $('team-tabs').children) b.className = b.dataset.team === team ? 'shown' : '';
    columns.clear();
    $('trees').textContent = '';
    if ($('show-delaunay').checked) loadPositioning(team);
    redraw();
  }

  async function loadPositioning(team) {
    if (state.positioning[team] !== undefined) return;
    state.positioning[team] = null;
    try { state.positioning[team] = await api(`/api/positioning?team=${team}`); } catch (e) { showError(e); }
    redraw();
  }

  function showError(e) {
    const box = $('error');
    box.textContent = String(e.message || e);
    box.hidden = false;
    setTimeout(() => { box.hidden = true; }, 4000);
  }
  function escapeHtml(s) { return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c])); }

  // ---- start --------------------------------------------------------------------------------

  // The timeline and the tick times come when the server has built them; the first frame is
  // drawn without waiting for them.
  async function loadTimeline() {
    const [timeline, timing] = await Promise.all([api('/api/timeline'), api('/api/timing')]);
    state.timeline = timeline; state.timing = timing; ++state.overviewVersion;
    renderTimeline(); renderTiming();
    const d = state.cache.get(state.frame);
    if (d) renderWhy(d.inspection);
  }

  // --follow: a long poll answers as soon as a frame after the newest known one is committed;
  // while live the page shows it at once. The timeline and tick times, which are longer, are
  // fetched again at most every 2 s.
  const TIMELINE_REFRESH_MS = 2000;
  async function follow() {
    let lastTimeline = performance.now();
    for (;;) {
      try {
        const w = await api(`/api/wait?after=${state.match.last_frame}&timeout_ms=10000&frame=${state.live ? 1 : 0}`);
        if (w.last_frame <= state.match.last_frame) continue;
        if (w.newest) remember(w.last_frame, w.newest);
        Object.assign(state.match, { first_frame: w.first_frame, last_frame: w.last_frame, frames: w.frames, duration_s: w.duration_s });
        showTitle();
        if (state.live) await seek(state.match.last_frame, { keepLive: true });
        if (performance.now() - lastTimeline > TIMELINE_REFRESH_MS) {
          lastTimeline = performance.now();
          loadTimeline().catch(showError);  // not waited for: the next frame may come first
        }
        else if (!state.live) { renderTimeline(); renderTiming(); renderHeader((state.cache.get(state.frame) || {}).inspection || { time_s: 0, frame: state.frame, referee: { foul: '', team: 'none', half: '' } }); }
      } catch (e) {
        showError(e);
        await new Promise((r) => setTimeout(r, 1000));
      }
    }
  }

  function showTitle() {
    const m = state.match;
    $('title').textContent = m.teams.map((t) => `${t.color}: ${t.name}`).join(' vs ') + ` · ${m.duration_s.toFixed(1)} s`;
  }

  function goLive() {
    state.live = true;
    pause();
    seek(state.match.last_frame, { keepLive: true });
  }

  // Resolves once everything is loaded; frame 0 (or the URL's) is drawn before the timeline
  // has arrived.
  async function start() {
    state.match = await api('/api/match');
    state.follow = state.match.follow;
    const m = state.match;
    showTitle();
    const h = parseHash();
    if (state.follow) state.live = h.frame === null;
    const first = clampFrame(h.frame !== null ? h.frame : state.live ? m.last_frame : m.first_frame);
    const timeline = loadTimeline();
    const strategy = m.teams.filter((x) => x.runs_strategy && x.traced);
    const [trees] = await Promise.all([
      Promise.all(strategy.map((t) => api(`/api/trees?team=${t.color}`).catch(() => null))),
      frameData(first).catch(() => null),
    ]);
    strategy.forEach((t, k) => {
      if (!trees[k]) return;
      state.trees[t.color] = trees[k];
      const b = document.createElement('button');
      b.textContent = `${t.color} trees`;
      b.dataset.team = t.color;
      b.onclick = () => setTeam(t.color);
      $('team-tabs').appendChild(b);
    });
    state.team = h.team && state.trees[h.team] ? h.team : Object.keys(state.trees)[0] || null;
    for (const b of $('team-tabs').children) b.className = b.dataset.team === state.team ? 'shown' : '';
    $('play').onclick = () => (state.playing ? pause() : play());
    $('speed').onchange = (e) => { state.speed = Number(e.target.value); };
    $('prev-switch').onclick = () => jump(switchFrames(), -1);
    $('next-switch').onclick = () => jump(switchFrames(), 1);
    $('next-event').onclick = () => jump(eventFrames(), 1);
    $('next-over').onclick = () => jump(overFrames(), 1);
    for (const id of ['show-rrt', 'show-trail']) $(id).onchange = () => seek(state.frame);
    $('show-delaunay').onchange = () => { if ($('show-delaunay').checked && state.team) loadPositioning(state.team); redraw(); };
    let dragging = false;
    $('timeline').addEventListener('mousedown', (e) => { dragging = true; onTimelinePointer(e, true); });
    window.addEventListener('mousemove', (e) => { if (dragging) onTimelinePointer(e, false); });
    window.addEventListener('mouseup', () => { dragging = false; });
    $('timing').addEventListener('wheel', (e) => {
      e.preventDefault();
      const t = state.timing;
      if (!t) return;
      const z = state.zoom || [t.first_frame, t.last_frame], rect = $('timing').getBoundingClientRect();
      const at = z[0] + ((e.clientX - rect.left) / rect.width) * (z[1] - z[0]);
      const k = e.deltaY < 0 ? 0.7 : 1 / 0.7, a = at - (at - z[0]) * k, b = at + (z[1] - at) * k;
      state.zoom = b - a >= t.last_frame - t.first_frame ? null : [Math.max(t.first_frame, Math.round(a)), Math.min(t.last_frame, Math.round(b))];
      renderTiming();
    }, { passive: false });
    $('timing').addEventListener('dblclick', () => { state.zoom = null; renderTiming(); });
    $('timing').addEventListener('click', (e) => {
      const t = state.timing;
      if (!t) return;
      const z = state.zoom || [t.first_frame, t.last_frame], rect = $('timing').getBoundingClientRect();
      pause(); seek(z[0] + ((e.clientX - rect.left) / rect.width) * (z[1] - z[0]));
    });
    $('field').addEventListener('mousemove', onHover);
    $('field').addEventListener('mouseleave', () => { $('hover').hidden = true; });
    document.addEventListener('keydown', onKey);
    window.addEventListener('resize', redraw);
    window.addEventListener('hashchange', () => {
      const p = parseHash();
      if (p.team && p.team !== state.team && state.trees[p.team]) setTeam(p.team);
      if (p.frame !== null && p.frame !== state.frame) { pause(); seek(p.frame); }
    });
    if (state.follow) {
      $('go-live').hidden = false;
      $('go-live').onclick = goLive;
    }
    await seek(first, { keepLive: state.live });
    await timeline;
    if (state.follow) follow();
  }

  window.vsssViewer = {
    state, seek, toPixel, play, pause,
    ready: start().catch((e) => { showError(e); throw e; }),
  };
})();
