// swarm_view's page: draws the server's scene items as view/canvas.cc does
// (same transform, same paint order, the colours the items carry), so the
// page and the headless render agree by construction. It keeps only the
// latest frame and the latest series, so a page left open for days stays
// small. The protocol: docs/view.md, "The page's protocol".
'use strict';

(() => {
  const kMargin = 8;              // view/transform.h's default margin, px
  const kBackground = '#fafaf6';  // view/colour.h kBackground
  const kDash = [4, 3], kSolid = [];
  const kPickSlackPx = 4;         // a click just off a small disc still picks it
  const kRetryMs = 2000;
  const kPendingMs = 1500;        // how long a control the user set wins over older frames
  const kFpsRing = 512;           // paint times kept for fps; above any display's rate

  const $ = (id) => document.getElementById(id);
  const list = (x) => (Array.isArray(x) ? x : []);
  const arena = $('arena'), chart = $('chart');
  // Opaque: the page clears to the background each paint anyway, and
  // compositing an opaque canvas is cheaper.
  const ctx = arena.getContext('2d', { alpha: false });
  const chartCtx = chart.getContext('2d');
  const el = {};  // by id, camel-cased: el.stepBack is #step-back
  for (const id of ['status', 'source', 'mode', 'tick', 'season', 'index', 'behind', 'fps', 'legend', 'caption', 'play',
    'pause', 'step-back', 'step', 'speed', 'timeline', 'jump', 'jump-go', 'colour', 'trail', 'gossip']) {
    el[id.replace(/-(.)/g, (_, c) => c.toUpperCase())] = $(id);
  }

  let ws = null, frame = null, series = null;  // the latest frame and series messages' contents, as sent
  const radius = new Map();  // robot id -> its disc's radius in the latest frame, for picking
  const shown = {};  // what the panel shows, as JSON: rebuilt when it changes, not with every frame
  let chartDirty = true, scrubbing = false;  // scrubbing: the user holds the timeline's thumb
  const paintTimes = new Float64Array(kFpsRing).fill(-Infinity);
  let paintHead = 0;

  const view = {
    connected: false, mode: null, status: { state: 'connecting', text: 'connecting to swarm_view' },
    hello: null, tick: null, season: null, index: null, playing: false, speed: null, colourBy: null,
    selected: -1, trail: null, gossip: true, behindMs: null, robots: [], legend: null, caption: [], items: 0,
    frame: null, series: null, framesReceived: 0, paints: 0, fps: 0, toPixel, send,
  };
  window.swarmView = view;

  // ---- the transform: view/transform.cc over the canvas's CSS box ----

  function transform() {
    const h = view.hello;
    const w = arena.clientWidth, ht = arena.clientHeight;
    if (!h || !(h.width > 0) || !(h.height > 0) || w <= 0 || ht <= 0) return null;
    const roomX = Math.max(1, w - 2 * kMargin), roomY = Math.max(1, ht - 2 * kMargin);
    const scale = Math.min(roomX / h.width, roomY / h.height);
    return { scale, ox: (w - h.width * scale) / 2, oy: (ht + h.height * scale) / 2 };
  }

  // CSS pixels of the arena canvas (its backing store is devicePixelRatio times finer).
  function toPixel(x, y) {
    const t = transform();
    return t ? [t.ox + x * t.scale, t.oy - y * t.scale] : null;
  }

  // Sizes a canvas's backing store to its box; true when it changed.
  function fit(canvas) {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * dpr)), h = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width === w && canvas.height === h) return false;
    canvas.width = w;
    canvas.height = h;
    return true;
  }

  // ---- painting ----

  function drawItem(it, t, state) {
    const xy = it.xy;
    if (!xy || xy.length < 2) return;
    ctx.beginPath();
    switch (it.k) {
      case 'rect': {
        if (xy.length < 4) return;
        const ax = t.ox + xy[0] * t.scale, ay = t.oy - xy[1] * t.scale;
        const bx = t.ox + xy[2] * t.scale, by = t.oy - xy[3] * t.scale;
        ctx.rect(Math.min(ax, bx), Math.min(ay, by), Math.abs(bx - ax), Math.abs(by - ay));
        break;
      }
      case 'line':
      case 'path':
        for (let i = 0; i + 1 < xy.length; i += 2) {
          const px = t.ox + xy[i] * t.scale, py = t.oy - xy[i + 1] * t.scale;
          if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
        }
        break;
      case 'disc':
        ctx.arc(t.ox + xy[0] * t.scale, t.oy - xy[1] * t.scale, Math.max(1, (it.r || 0) * t.scale), 0, 2 * Math.PI);
        break;
      default:
        return;  // a kind this page does not know: skipped, not guessed at
    }
    ctx.globalAlpha = it.a === undefined ? 1 : it.a;
    if (it.f) { ctx.fillStyle = it.f; ctx.fill(); }
    if (it.s) {
      ctx.strokeStyle = it.s;
      ctx.lineWidth = it.w === undefined ? 1 : it.w;
      if (!!it.d !== state.dashed) {  // setLineDash costs: only when it changes
        state.dashed = !!it.d;
        ctx.setLineDash(state.dashed ? kDash : kSolid);
      }
      ctx.stroke();
    }
  }

  // Every animation frame, changed or not: fps then measures what painting
  // the scene really costs on this machine.
  function paint(now) {
    requestAnimationFrame(paint);
    fit(arena);
    const dpr = arena.width / Math.max(1, arena.clientWidth);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = 1;
    ctx.setLineDash(kSolid);
    ctx.fillStyle = kBackground;
    ctx.fillRect(0, 0, arena.width, arena.height);
    const t = transform();
    if (t && frame && Array.isArray(frame.items)) {
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.lineJoin = 'round';
      ctx.lineCap = 'round';
      const state = { dashed: false };
      for (const it of frame.items) drawItem(it, t, state);
      ctx.globalAlpha = 1;
    }
    if (fit(chart)) chartDirty = true;
    if (chartDirty) drawChart();
    countPaint(now);
  }

  function countPaint(now) {
    paintTimes[paintHead] = now;
    paintHead = (paintHead + 1) % kFpsRing;
    view.paints++;
    let n = 0;
    for (let i = 0; i < kFpsRing; ++i) if (paintTimes[i] > now - 1000 && paintTimes[i] <= now) ++n;
    if (n !== view.fps) el.fps.textContent = (view.fps = n) + ' fps';
  }

  // ---- the chart: F and F_W over the window above, mean tau below ----

  function compact(v) {
    if (!Number.isFinite(v)) return '–';
    const a = Math.abs(v);
    if (a >= 1e6) return +(v / 1e6).toPrecision(3) + 'M';
    if (a >= 1e4) return +(v / 1e3).toPrecision(3) + 'k';
    return String(+v.toPrecision(3));
  }

  function range(points, cols) {
    let lo = Infinity, hi = -Infinity;
    for (const p of points) for (const c of cols) if (Number.isFinite(p[c])) [lo, hi] = [Math.min(lo, p[c]), Math.max(hi, p[c])];
    if (!Number.isFinite(lo)) return [0, 1];
    if (lo === hi) return [Math.max(0, lo - 1), hi + 1];
    const pad = (hi - lo) * 0.05;
    // Fitness and tau are never negative: an axis below 0 would suggest they are.
    return [lo >= 0 ? Math.max(0, lo - pad) : lo - pad, hi + pad];
  }

  function text(c, s, x, y, align, baseline, colour = '#444') {
    c.fillStyle = colour;
    c.textAlign = align;
    c.textBaseline = baseline;
    c.fillText(s, x, y);
  }

  function panel(c, box, x0, x1, cols, colours, names, title) {
    const [y0, y1] = range(series, cols);
    const X = (x) => box.x + (x - x0) / (x1 - x0) * box.w, Y = (y) => box.y + box.h - (y - y0) / (y1 - y0) * box.h;
    c.strokeStyle = '#bbb';
    c.lineWidth = 1;
    c.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
    for (const v of [y0, (y0 + y1) / 2, y1]) text(c, compact(v), box.x - 4, Y(v), 'right', 'middle');
    c.save();
    c.translate(10, box.y + box.h / 2);
    c.rotate(-Math.PI / 2);
    text(c, title, 0, 0, 'center', 'middle');
    c.restore();
    c.save();
    c.beginPath();
    c.rect(box.x, box.y, box.w, box.h);
    c.clip();
    c.lineWidth = 1.5;
    c.lineJoin = 'round';
    cols.forEach((col, k) => {
      c.strokeStyle = colours[k];
      c.beginPath();
      let pen = false;  // a value that is not a number breaks the line
      for (const p of series) {
        const ok = Number.isFinite(p[col]) && Number.isFinite(p[0]);
        if (ok && pen) c.lineTo(X(p[0]), Y(p[col])); else if (ok) c.moveTo(X(p[0]), Y(p[col]));
        pen = ok;
      }
      c.stroke();
    });
    c.restore();
    let lx = box.x + 6;
    names.forEach((name, k) => {
      c.fillStyle = 'rgba(255, 255, 255, 0.85)';  // the names stay legible over the lines
      c.fillRect(lx - 3, box.y + 2, 21 + c.measureText(name).width, 13);
      c.fillStyle = colours[k];
      c.fillRect(lx, box.y + 8, 12, 2);
      text(c, name, lx + 15, box.y + 3, 'left', 'top', '#333');
      lx += 22 + c.measureText(name).width;
    });
  }

  function drawChart() {
    chartDirty = false;
    const dpr = chart.width / Math.max(1, chart.clientWidth);
    const w = chart.clientWidth, h = chart.clientHeight, c = chartCtx;
    c.setTransform(1, 0, 0, 1, 0, 0);
    c.clearRect(0, 0, chart.width, chart.height);
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    c.font = '11px system-ui, "DejaVu Sans", sans-serif';
    if (!series || series.length === 0) return text(c, 'no series yet', w / 2, h / 2, 'center', 'middle', '#888');
    let x0 = Infinity, x1 = -Infinity;
    for (const p of series) if (Number.isFinite(p[0])) { x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]); }
    if (!Number.isFinite(x0)) { x0 = 0; x1 = 1; }
    if (x0 === x1) x1 = x0 + 1;
    const left = 50, right = 8, top = 8, gap = 14, bottom = 30, room = h - top - gap - bottom;
    const upper = { x: left, y: top, w: w - left - right, h: Math.round(room * 0.6) };
    const lower = { x: left, y: top + upper.h + gap, w: upper.w, h: room - upper.h };
    panel(c, upper, x0, x1, [1, 2], ['#c0392b', '#2a6fd6'], ['F', 'F_W'], 'fitness');
    panel(c, lower, x0, x1, [3], ['#7b3fa0'], ['mean tau'], 'tau');
    const ay = lower.y + lower.h + 3;
    text(c, compact(x0), lower.x, ay, 'left', 'top');
    text(c, compact((x0 + x1) / 2), lower.x + lower.w / 2, ay, 'center', 'top');
    text(c, compact(x1), lower.x + lower.w, ay, 'right', 'top');
    text(c, 'tick', lower.x + lower.w / 2, ay + 13, 'center', 'top');
  }

  // ---- the panel ----

  function showStatus(state, text) {
    state = String(state || 'unknown');
    view.status = { state, text: String(text || '') };
    el.status.textContent = view.status.text || state;
    el.status.className = 'status state-' + state.replace(/[^a-z0-9_-]/gi, '');
  }

  function node(tag, cls, text) {
    const n = document.createElement(tag);
    if (cls) n.className = cls;
    if (text !== undefined) n.textContent = text;
    return n;
  }

  function changed(name, value) {
    const key = JSON.stringify(value ?? null);
    return shown[name] !== key && (shown[name] = key, true);
  }

  function showLegend(legend) {
    if (!changed('legend', legend)) return;
    el.legend.replaceChildren();
    if (!legend) return;
    el.legend.append(node('div', 'legend-title', legend.title || ''));
    const entries = Array.isArray(legend.entries) ? legend.entries : [];
    if (legend.continuous && entries.length > 0) {
      // The entries are stops of a ramp, lo first, evenly spaced (view/colour.cc).
      const bar = node('div', 'ramp');
      const stops = entries.map((e) => e.colour);
      if (stops.length === 1) stops.push(stops[0]);
      bar.style.background = 'linear-gradient(to right, ' + stops.join(', ') + ')';
      const labels = node('div', 'ramp-labels');
      labels.append(...entries.map((e) => node('span', '', e.label)));
      el.legend.append(bar, labels);
      return;
    }
    const list = node('div', 'legend-entries');
    for (const e of entries) {
      const item = node('span', 'legend-entry'), sw = node('span', 'swatch');
      sw.style.background = e.colour;
      item.append(sw, node('span', '', e.label));
      list.append(item);
    }
    el.legend.append(list);
  }

  function showCaption(lines) {
    if (changed('caption', lines)) el.caption.replaceChildren(...lines.map((l) => node('div', '', l)));
  }

  // A control the user just set keeps its value until a frame agrees or
  // kPendingMs pass: frames sent before the server saw the command would
  // otherwise flip it back.
  const pending = new Map();
  function userSet(name, value) { pending.set(name, { value: String(value), until: performance.now() + kPendingMs }); }
  function serverSet(control, name, value) {
    if (value === undefined || value === null) return;
    const v = String(value);
    const p = pending.get(name);
    if (p && p.value !== v && performance.now() < p.until) return;
    pending.delete(name);
    if (control.type === 'number' && document.activeElement === control) return;  // not while typing
    if (control.type === 'checkbox') control.checked = !!value;
    else if (control.value !== v) control.value = v;
  }

  function setText(node, text) { if (node.textContent !== text) node.textContent = text; }

  function onHello(m) {
    view.hello = m;
    view.mode = m.mode || null;
    setText(el.mode, String(m.mode || '–'));
    setText(el.source, m.source ? String(m.source) : '');
    const speeds = Array.isArray(m.speeds) ? m.speeds : [];
    el.speed.replaceChildren(...speeds.map((s) => new Option(s + '×', String(s))));
    const stepTicks = (m.every || 0) * (m.stride || 1);
    for (const c of [el.timeline, el.jump]) {
      c.min = String(m.first_tick || 0);
      c.max = String(m.last_tick || 0);
      c.step = String(stepTicks > 0 ? stepTicks : 1);
    }
    // Disabled until a replay says hello, and in live mode, which ignores them.
    const replay = m.mode === 'replay';
    for (const c of [el.play, el.pause, el.stepBack, el.step, el.speed, el.timeline, el.jump, el.jumpGo]) c.disabled = !replay;
    serverSet(el.colour, 'colour', m.colour_by);
    serverSet(el.trail, 'trail', m.trail);
    serverSet(el.speed, 'speed', view.speed);
  }

  function onFrame(m) {
    frame = m;
    Object.assign(view, {
      frame: m, framesReceived: view.framesReceived + 1, tick: m.tick ?? null, season: m.season ?? null,
      index: m.index ?? null, playing: !!m.playing, speed: m.speed ?? null, colourBy: m.colour_by ?? null,
      trail: m.trail ?? null, selected: m.selected ?? -1, behindMs: typeof m.behind_ms === 'number' ? m.behind_ms : null,
      robots: list(m.robots), legend: m.legend || null, caption: list(m.caption), items: list(m.items).length,
    });
    if (typeof m.gossip === 'boolean') view.gossip = m.gossip;
    radius.clear();
    for (const it of list(m.items)) {
      // The robot's own disc is the filled one; the selection ring is not.
      if (it.k === 'disc' && it.f && it.robot >= 0 && !radius.has(it.robot)) radius.set(it.robot, it.r || 0);
    }
    for (const k of ['tick', 'season']) setText(el[k], view[k] === null ? '–' : String(view[k]));
    const frames = view.hello && view.hello.frames;
    setText(el.index, view.index === null || view.index < 0 ? '–' : (view.index + 1) + (frames ? ' / ' + frames : ''));
    setText(el.behind, view.behindMs === null ? '–' : Math.round(view.behindMs) + ' ms');
    el.play.classList.toggle('on', view.playing);
    showLegend(view.legend);
    showCaption(view.caption);
    serverSet(el.speed, 'speed', view.speed);
    serverSet(el.colour, 'colour', view.colourBy);
    serverSet(el.trail, 'trail', view.trail);
    serverSet(el.gossip, 'gossip', view.gossip);
    if (!scrubbing) serverSet(el.timeline, 'seek', view.tick);
  }

  function onMessage(ev) {
    let m = null;
    try { m = JSON.parse(ev.data); } catch (e) { /* not JSON: nothing this page can show */ }
    if (!m || typeof m !== 'object') return;
    switch (m.kind) {
      case 'hello': onHello(m); break;
      case 'frame': onFrame(m); break;
      case 'series': view.series = series = list(m.points); chartDirty = true; break;
      case 'status': showStatus(m.state, m.text); break;
    }
  }

  // ---- the connection ----

  // False when not connected: a command then is dropped, not queued (the server's state may have moved on).
  function send(obj) {
    if (!ws || ws.readyState !== WebSocket.OPEN) return false;
    ws.send(JSON.stringify(obj));
    return true;
  }

  function connect() {
    const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws';
    const sock = new WebSocket(url);
    ws = sock;
    sock.onopen = () => { view.connected = true; showStatus('connected', 'connected to swarm_view'); };
    sock.onmessage = onMessage;
    sock.onclose = () => {
      if (ws !== sock) return;
      ws = null;
      view.connected = false;
      // The last frame stays drawn: what was seen is still worth seeing.
      showStatus('disconnected', 'disconnected from swarm_view (retrying every ' + kRetryMs / 1000 + ' s)');
      setTimeout(connect, kRetryMs);
    };
  }

  // ---- the controls ----

  function seek(tick) {
    if (!Number.isFinite(tick)) return;
    userSet('seek', tick);
    send({ cmd: 'seek', tick });
  }

  el.play.addEventListener('click', () => send({ cmd: 'play' }));
  el.pause.addEventListener('click', () => send({ cmd: 'pause' }));
  el.step.addEventListener('click', () => send({ cmd: 'step', frames: 1 }));
  el.stepBack.addEventListener('click', () => send({ cmd: 'step', frames: -1 }));
  // A control the user changed: its command, and its value held (see serverSet).
  function onChange(control, name, command) {
    control.addEventListener('change', () => {
      const cmd = command();
      if (!cmd) return;
      userSet(name, control.type === 'checkbox' ? control.checked : control.value);
      send(cmd);
    });
  }
  onChange(el.speed, 'speed', () => ({ cmd: 'speed', value: Number(el.speed.value) }));
  onChange(el.colour, 'colour', () => ({ cmd: 'colour', by: el.colour.value }));
  onChange(el.trail, 'trail', () => {
    const ticks = el.trail.value === '' ? NaN : Math.round(Number(el.trail.value));
    return ticks >= 0 ? { cmd: 'trail', ticks } : null;
  });
  onChange(el.gossip, 'gossip', () => ({ cmd: 'gossip', on: (view.gossip = el.gossip.checked) }));
  // The thumb follows the frames except while the user holds it.
  el.timeline.addEventListener('pointerdown', () => { scrubbing = true; });
  window.addEventListener('pointerup', () => { scrubbing = false; });
  el.timeline.addEventListener('input', () => seek(Number(el.timeline.value)));
  el.timeline.addEventListener('change', () => {
    scrubbing = false;
    seek(Number(el.timeline.value));
  });
  const jump = () => { if (el.jump.value !== '') seek(Math.round(Number(el.jump.value))); };
  el.jumpGo.addEventListener('click', jump);
  el.jump.addEventListener('keydown', (e) => { if (e.key === 'Enter') jump(); });

  // The nearest robot whose disc (plus a few px) holds the click; elsewhere: none.
  arena.addEventListener('click', (e) => {
    const t = transform();
    if (!t) return;
    const wx = (e.offsetX - t.ox) / t.scale, wy = (t.oy - e.offsetY) / t.scale;
    let best = -1, bestD = Infinity;
    for (const r of view.robots) {
      const d = Math.hypot(r.x - wx, r.y - wy);
      if (d <= (radius.get(r.id) || 0) + kPickSlackPx / t.scale && d < bestD) [best, bestD] = [r.id, d];
    }
    send({ cmd: 'select', robot: best });
  });

  connect();
  requestAnimationFrame(paint);
})();
