// node same_poses.cjs PAGE.json PUBLISHED.jsonl: whether the robots the page
// drew (page_test.mjs --dump: {tick, robots: [{id, x, y, heading}]}) are
// where the world published them at that tick (swarm_inspect echo
// swarm_view --json). Exit 0 the same, 1 not, 2 the tick is not in the file
// (a best-effort reader may miss a sample: ask again).
const fs = require('fs');
const page = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
// The view is the object holding "tick" and "bodies", wherever echo nests it.
function find(j) {
  if (!j || typeof j !== 'object') return null;
  if ('tick' in j && Array.isArray(j.bodies)) return j;
  for (const v of Object.values(j)) {
    const f = find(v);
    if (f) return f;
  }
  return null;
}
let view = null;
for (const line of fs.readFileSync(process.argv[3], 'utf8').split('\n')) {
  if (!line.trim()) continue;
  let j;
  try { j = JSON.parse(line); } catch { continue; }  // the last line may be cut by the kill
  const v = find(j);
  if (v && v.tick === page.tick) view = v;
}
if (!view) {
  console.log(`tick ${page.tick} is not among the published views`);
  process.exit(2);
}
if (view.bodies.length !== page.robots.length) {
  console.log(`the page drew ${page.robots.length} robots, the world published ${view.bodies.length}`);
  process.exit(1);
}
// The page's numbers are rounded to 0.01 units and 1e-4 radians.
for (const r of page.robots) {
  const b = view.bodies[r.id];
  const off = Math.max(Math.abs(b.x - r.x), Math.abs(b.y - r.y));
  if (off > 0.006 || Math.abs(b.heading - r.heading) > 1e-3) {
    console.log(`robot ${r.id} at tick ${page.tick}: page ${JSON.stringify(r)}, world ${JSON.stringify(b)}`);
    process.exit(1);
  }
}
console.log(`the ${page.robots.length} robots of tick ${page.tick} are where the world put them`);
