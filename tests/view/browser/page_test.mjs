// Drives swarm_view's page (view/page) in Debian's headless Chromium through
// playwright-core, for tests/view/browser/browser_test.sh (docs/view.md, "Tests").
//   node page_test.mjs --url URL --check replay|colour|live|status|soak [options]
// Exit 0: pass; 1: fail (the assertion and the page's state are printed);
// 77: skipped, no Chromium at /usr/bin/chromium or $CHROMIUM.
// Options: --timeout-s S (each wait, default 20), --screenshot FILE (at the end, pass or fail);
//   replay: --seek T, --jump T (frame ticks; default: the middle and a quarter of the replay);
//   colour: --expect-colour NAME; live: --robots N, --dump FILE, --poses FILE;
//   status: --expect-state STATE, --expect-text TEXT; soak: --minutes M.
// --poses FILE (optional) holds poses the world published, as JSON: {tick, robots:[{id,x,y,heading}]},
// an array of them, or one per line; the driver waits until the page shows one of those ticks and
// compares every robot to within 0.01 units and radians.
// Conditions are polled on window.swarmView (docs/view.md); the only fixed wait is the 2 s over
// which fps is measured.
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';

let opt;
try {
  opt = parseArgs({ options: Object.fromEntries(['url', 'check', 'timeout-s', 'screenshot', 'seek', 'jump', 'expect-colour',
    'robots', 'dump', 'poses', 'expect-state', 'expect-text', 'minutes'].map((k) => [k, { type: 'string' }])) }).values;
} catch (e) {
  console.error(`FAIL: ${e.message}`);
  process.exit(1);
}
const exe = process.env.CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(exe)) {
  console.log(`SKIP: no Chromium at ${exe} (install Debian's chromium or set $CHROMIUM)`);
  process.exit(77);
}
if (!opt.url || !opt.check) {
  console.error('usage: node page_test.mjs --url URL --check replay|colour|live|status|soak [options]');
  process.exit(1);
}
// playwright-core from beside this file, else from the working directory or $NODE_PATH (ESM ignores
// NODE_PATH): the test may run `npm ci` into a build folder and this script from the source tree.
let chromium;
for (const dir of [null, process.cwd(), ...(process.env.NODE_PATH || '').split(path.delimiter).filter(Boolean)]) {
  try {
    const where = dir === null ? 'playwright-core' : pathToFileURL(createRequire(path.join(dir, 'x.js')).resolve('playwright-core')).href;
    const m = await import(where);
    chromium = m.chromium ?? m.default?.chromium;  // by path, the CommonJS entry: its exports are on default
    if (chromium) break;
  } catch { /* try the next place */ }
}
if (!chromium) {
  console.error('FAIL: playwright-core not found beside page_test.mjs, in the working directory or $NODE_PATH (npm ci first)');
  process.exit(1);
}

const timeout = 1000 * Number(opt['timeout-s'] || 20);
class Failure extends Error {}
function expect(ok, what) { if (!ok) throw new Failure(what); }
const near = (got, want, tol) => got.every((v, i) => Math.abs(v - want[i]) <= tol);
const hex = (s) => [1, 3, 5].map((i) => parseInt(s.slice(i, i + 2), 16));

let page;
async function waitFor(what, fn, arg) {
  try {
    await page.waitForFunction(fn, arg, { timeout, polling: 50 });
  } catch (e) {
    if (e.name !== 'TimeoutError') throw e;
    throw new Failure(`timed out after ${timeout / 1000} s waiting for ${what}`);
  }
}
const sv = (fn, arg) => page.evaluate(fn, arg);
const state = () => sv(() => {
  const v = window.swarmView;
  if (!v) return 'no window.swarmView';
  const out = {};
  for (const [k, x] of Object.entries(v)) {
    if (typeof x === 'function' || k === 'frame') continue;
    out[k] = k === 'robots' || k === 'series' ? (x ? `${x.length} entries` : x) : x;
  }
  out.dom = Object.fromEntries(['status', 'legend', 'mode', 'tick'].map((id) => [id, document.getElementById(id)?.textContent]));
  return out;
});

// Runs inside the page, in an animation frame after the page's own paint of it, so that the
// pixels read and the frame's robots and items are of one and the same frame.
function sampleInPage() {
  return new Promise((resolve) => requestAnimationFrame(() => {
    const v = window.swarmView, items = (v.frame && v.frame.items) || [], robots = v.robots || [];
    const canvas = document.getElementById('arena'), ctx = canvas.getContext('2d');
    const dpr = canvas.width / canvas.clientWidth;
    const P = (x, y) => v.toPixel(x, y);
    const scale = P(1, 0)[0] - P(0, 0)[0];
    const seg = (p, a, b) => {
      const dx = b[0] - a[0], dy = b[1] - a[1], l = dx * dx + dy * dy;
      const t = l > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l)) : 0;
      return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
    };
    // How near (px) to p the items painted after item `from` come, leaving out those of robot `own`.
    const clearance = (p, from, own) => {
      let d = Infinity;
      for (let j = from + 1; j < items.length; ++j) {
        const it = items[j], xy = it.xy, w = it.s ? (it.w ?? 1) / 2 : 0;
        if (own !== undefined && it.robot === own) continue;
        if (it.k === 'disc') {
          const c = P(xy[0], xy[1]), r = Math.max(1, it.r * scale), dc = Math.hypot(p[0] - c[0], p[1] - c[1]);
          d = Math.min(d, it.f ? Math.max(0, dc - r - w) : Math.abs(dc - r) - w);
        } else {
          const pts = [];
          if (it.k === 'rect') {
            const a = P(xy[0], xy[1]), b = P(xy[2], xy[3]);
            pts.push(a, [b[0], a[1]], b, [a[0], b[1]], a);
            const inside = (p[0] - a[0]) * (p[0] - b[0]) <= 0 && (p[1] - a[1]) * (p[1] - b[1]) <= 0;
            if (it.f && inside) d = 0;
          } else for (let i = 0; i + 1 < xy.length; i += 2) pts.push(P(xy[i], xy[i + 1]));
          if (it.s) for (let i = 0; i + 1 < pts.length; ++i) d = Math.min(d, seg(p, pts[i], pts[i + 1]) - w);
        }
      }
      return d;
    };
    const read = (p) => Array.from(ctx.getImageData(Math.floor(p[0] * dpr), Math.floor(p[1] * dpr), 1, 1).data.slice(0, 3));
    const samples = [];
    const robotAt = (r) => {
      const i = items.findIndex((it) => it.k === 'disc' && it.f && it.robot === r.id);
      if (i < 0) return null;
      const c = P(r.x, r.y), off = 0.45 * items[i].r * scale, a = r.heading + Math.PI / 2;
      const p = [c[0] + off * Math.cos(a), c[1] - off * Math.sin(a)];  // y down in pixels
      return clearance(p, i, r.id) >= 1.5 ? { what: `robot ${r.id}`, at: p, want: r.colour, got: read(p) } : null;
    };
    // robots[0] and robots[last], or the nearest ones inward that nothing is painted over.
    for (let i = 0; i < robots.length; ++i) { const s = robotAt(robots[i]); if (s) { samples.push(s); break; } }
    for (let i = robots.length - 1; i > 0; --i) {
      const s = robotAt(robots[i]);
      if (s) { if (s.what !== samples[0]?.what) samples.push(s); break; }
    }
    // A plant: a filled, opaque disc of no robot, of the commonest such radius.
    const count = new Map();
    const isPlant = (it) => it.k === 'disc' && it.f && (it.robot ?? -1) < 0 && (it.a ?? 1) === 1;
    for (const it of items) if (isPlant(it)) count.set(it.r, (count.get(it.r) || 0) + 1);
    const plantR = [...count].sort((a, b) => b[1] - a[1])[0]?.[0];
    for (let i = 0; i < items.length; ++i) {
      const it = items[i];
      if (!isPlant(it) || it.r !== plantR) continue;
      const p = P(it.xy[0], it.xy[1]);
      if (clearance(p, i) < 2) continue;
      samples.push({ what: `plant at ${it.xy.map((x) => x.toFixed(1))}`, at: p, want: it.f, got: read(p) });
      break;
    }
    resolve({ tick: v.tick, scale, dpr, robots: robots.map(({ id, x, y, heading, colour }) => ({ id, x, y, heading, colour })), samples, plantR });
  }));
}

async function checkPixels(wantPlant) {
  const s = await sv(sampleInPage), robots = s.samples.filter((x) => x.what.startsWith('robot'));
  expect(robots.length === 2, `two robots with a clear pixel to sample (found ${robots.length} of ${s.robots.length})`);
  if (wantPlant) expect(s.samples.length === 3, `a plant disc (radius ${s.plantR}) that nothing is painted over`);
  for (const x of s.samples) {
    expect(near(x.got, hex(x.want), 40), `${x.what}: pixel (${x.at.map((v) => v.toFixed(1))}) is rgb(${x.got}), not within 40 of ${x.want}`);
  }
  return s;
}

async function replay() {
  await waitFor('mode replay and a frame', () => window.swarmView?.mode === 'replay' && window.swarmView.framesReceived > 0 && !!window.swarmView.hello);
  const hello = await sv(() => window.swarmView.hello);
  const step = hello.every * (hello.stride || 1);
  const at = (k) => hello.first_tick + Math.min(hello.frames - 1, k) * step;
  const seekT = Number(opt.seek ?? at(Math.floor(hello.frames / 2))), jumpT = Number(opt.jump ?? at(Math.floor(hello.frames / 4)));
  if (!(await sv(() => window.swarmView.playing))) {
    await page.click('#play');
    await waitFor('playing after #play', () => window.swarmView.playing === true);
  }
  const a = await sv(() => ({ paints: swarmView.paints, frames: swarmView.framesReceived, t: performance.now() }));
  await new Promise((r) => setTimeout(r, 2000));
  const b = await sv(() => ({ paints: swarmView.paints, frames: swarmView.framesReceived, t: performance.now(), fps: swarmView.fps }));
  const fps = (b.paints - a.paints) / ((b.t - a.t) / 1000);
  console.log(`fps ${fps.toFixed(1)} over ${((b.t - a.t) / 1000).toFixed(2)} s (page says ${b.fps}), ${b.frames - a.frames} frames received`);
  expect(fps >= 30, `fps ${fps.toFixed(1)} >= 30 while playing`);
  expect(b.frames > a.frames, 'frames arrive while playing');

  await page.click('#pause');
  await waitFor('playing false after #pause', () => window.swarmView.playing === false);
  let s0 = await sv(() => ({ tick: swarmView.tick, index: swarmView.index }));
  if (s0.index >= hello.frames - 1) {  // at the end: make room for a step forward
    await page.click('#step-back');
    await waitFor('a step back from the last frame', (i) => window.swarmView.index === i - 1, s0.index);
    s0 = await sv(() => ({ tick: swarmView.tick, index: swarmView.index }));
  }
  await page.click('#step');
  await waitFor('the index to change after #step', (i) => window.swarmView.index !== i, s0.index);
  const s1 = await sv(() => ({ tick: swarmView.tick, index: swarmView.index, playing: swarmView.playing }));
  expect(s1.index === s0.index + 1, `#step: index ${s1.index} == ${s0.index} + 1`);
  expect(s1.tick === s0.tick + step, `#step: tick ${s1.tick} == ${s0.tick} + every*stride (${step})`);
  expect(s1.playing === false, '#step leaves the replay paused');
  await page.click('#step-back');
  await waitFor('the index to change after #step-back', (i) => window.swarmView.index !== i, s1.index);
  const s2 = await sv(() => ({ tick: swarmView.tick, index: swarmView.index }));
  expect(s2.index === s0.index && s2.tick === s0.tick, `#step-back: back at index ${s0.index} tick ${s0.tick} (is ${s2.index}, ${s2.tick})`);

  // Scrubbing, as a user's drag ends: the value moves, then input and change fire.
  const value = await sv((t) => {
    const el = document.getElementById('timeline');
    el.value = String(t);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
    return Number(el.value);
  }, seekT);
  expect(value === seekT, `the timeline takes tick ${seekT} (it snapped to ${value}: not a frame's tick?)`);
  await waitFor(`tick ${seekT} after scrubbing the timeline`, (t) => window.swarmView.tick === t, seekT);
  await page.fill('#jump', String(jumpT));
  await page.click('#jump-go');
  await waitFor(`tick ${jumpT} after #jump + #jump-go`, (t) => window.swarmView.tick === t, jumpT);
  const px = await checkPixels(true);
  console.log(JSON.stringify({ check: 'replay', fps: +fps.toFixed(1), page_fps: b.fps, ticks: { before_step: s0.tick, step: s1.tick, back: s2.tick, seek: seekT, jump: jumpT }, samples: px.samples }));
}

async function colour() {
  const want = opt['expect-colour'] || 'tau', other = want === 'fitness' ? 'tau' : 'fitness';
  const has = (w) => window.swarmView?.legend?.title?.includes(w) && document.getElementById('legend').textContent.includes(w);
  await waitFor(`the legend titled "${want}" (swarmView.legend and #legend)`, has, want);
  await page.selectOption('#colour', other);
  await waitFor(`the legend titled "${other}" after choosing it in #colour`, has, other);
  console.log(JSON.stringify({ check: 'colour', from: want, to: other, legend: await sv(() => swarmView.legend) }));
}

function readPoses(file) {
  let text;
  try { text = fs.readFileSync(file, 'utf8').trim(); } catch { return []; }
  try {
    const j = JSON.parse(text);
    return Array.isArray(j) ? j : [j];
  } catch {
    return text.split('\n').filter(Boolean).flatMap((l) => { try { return [JSON.parse(l)]; } catch { return []; } });
  }
}

async function live() {
  const n = opt.robots === undefined ? -1 : Number(opt.robots);
  await waitFor(`mode live, state live and a frame of ${n < 0 ? 'any' : n} robots`, (k) => {
    const v = window.swarmView;
    return v?.mode === 'live' && v.status.state === 'live' && v.framesReceived > 0 && (k < 0 ? v.robots.length > 0 : v.robots.length === k);
  }, n);
  await waitFor('behind_ms a number', () => typeof window.swarmView.behindMs === 'number' && Number.isFinite(window.swarmView.behindMs));
  const behind = await sv(() => swarmView.behindMs);
  let s = await checkPixels(false);
  if (opt.poses) {
    // The world publishes each pose before the page shows it: wait for the page's tick to be in the file.
    const deadline = Date.now() + timeout;
    let match;
    while (!(match = readPoses(opt.poses).find((p) => p.tick === s.tick))) {
      expect(Date.now() < deadline, `the page's tick ${s.tick} among the poses in ${opt.poses}`);
      await new Promise((r) => setTimeout(r, 100));
      s = await checkPixels(false);
    }
    const byId = new Map(match.robots.map((r) => [r.id, r]));
    expect(byId.size === s.robots.length, `${s.robots.length} robots on the page, ${byId.size} published at tick ${s.tick}`);
    for (const r of s.robots) {
      const w = byId.get(r.id);
      expect(w && near([r.x, r.y, r.heading], [w.x, w.y, w.heading], 0.01), `robot ${r.id} at tick ${s.tick}: page ${JSON.stringify(r)}, published ${JSON.stringify(w)}`);
    }
  }
  if (opt.dump) fs.writeFileSync(opt.dump, JSON.stringify({ tick: s.tick, robots: s.robots }) + '\n');
  console.log(JSON.stringify({ check: 'live', tick: s.tick, robots: s.robots.length, behind_ms: behind, samples: s.samples }));
}

async function status() {
  const want = { state: opt['expect-state'], text: opt['expect-text'] || '' };
  expect(want.state, '--expect-state given');
  await waitFor(`status ${want.state} with #status containing "${want.text}"`, (w) =>
    window.swarmView?.status?.state === w.state && document.getElementById('status').textContent.includes(w.text), want);
  console.log(JSON.stringify({ check: 'status', status: await sv(() => swarmView.status) }));
}

// A long watch (bench/view/page_soak.sh): every 30 s a line with the page's JS heap (Chromium's
// own count, by CDP), its painting rate and the frames received; --minutes M long.
async function soak() {
  await waitFor('a frame', () => window.swarmView?.framesReceived > 0);
  const cdp = await page.context().newCDPSession(page);
  const t0 = Date.now(), end = t0 + 60000 * Number(opt.minutes || 10);
  for (;;) {
    const heap = await cdp.send('Runtime.getHeapUsage');
    const v = await sv(() => ({ fps: swarmView.fps, frames: swarmView.framesReceived, tick: swarmView.tick }));
    console.log(JSON.stringify({ check: 'soak', s: Math.round((Date.now() - t0) / 1000), heap_mb: +(heap.usedSize / 2 ** 20).toFixed(2), ...v }));
    if (Date.now() >= end) break;
    await new Promise((r) => setTimeout(r, Math.min(30000, end - Date.now())));
  }
}

const checks = { replay, colour, live, status, soak };
if (!checks[opt.check]) {
  console.error(`FAIL: no check "${opt.check}" (${Object.keys(checks).join(', ')})`);
  process.exit(1);
}
const browser = await chromium.launch({
  executablePath: exe,
  args: ['--no-sandbox', '--headless', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
});
let code = 0;
const pageErrors = [];
try {
  page = await (await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 })).newPage();
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(opt.url, { timeout });
  await checks[opt.check]();
  expect(pageErrors.length === 0, `no script errors in the page (${pageErrors.join('; ')})`);
  console.log(`PASS ${opt.check}`);
} catch (e) {
  code = 1;
  console.log(`FAIL ${opt.check}: ${e instanceof Failure ? e.message : e.stack}`);
  if (pageErrors.length) console.log(`page errors: ${pageErrors.join('; ')}`);
  if (page) console.log(`page state: ${JSON.stringify(await state().catch((x) => `unreadable: ${x.message}`))}`);
} finally {
  if (opt.screenshot && page) await page.screenshot({ path: opt.screenshot }).catch((e) => console.log(`screenshot: ${e.message}`));
  await browser.close();
}
process.exit(code);
