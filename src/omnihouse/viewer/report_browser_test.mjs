// SPDX-License-Identifier: MIT
// report.html in a real browser (issue 6 §4): Debian's headless Chromium, driven by playwright-core
// from the build's node_modules, opens the page from file:// with the network cut off, waits for
// the model and checks the 3-D viewer: the scene's walls, doors and windows against the page's own
// layout.json, a perspective and a top screenshot that are not blank and differ, the ceiling
// toggle, the walk-around staying inside the room, a click on a wall showing its measured length,
// no console errors, no request off the page.
//   node report_browser_test.mjs <report.html> <viewer build dir (its node_modules)> <screenshot dir>
// Prints one line per check and "N passed, N failed"; exits 1 on any failure.
import { existsSync, mkdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [reportPath, viewerDir, shotDir] = process.argv.slice(2);
if (!shotDir) {
  console.error('usage: node report_browser_test.mjs <report.html> <viewer build dir> <screenshot dir>');
  process.exit(2);
}
const { chromium } = createRequire(join(resolve(viewerDir), 'package.json'))('playwright-core');
const executablePath = process.env.OMNIHOUSE_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(executablePath)) {
  console.log(`FAIL no Chromium at ${executablePath}: run scripts/bootstrap (as root), or set OMNIHOUSE_CHROMIUM`);
  console.log('0 passed, 1 failed');
  process.exit(1);
}
mkdirSync(shotDir, { recursive: true });

let passed = 0;
let failed = 0;
function check(what, ok, detail = '') {
  if (ok) ++passed; else ++failed;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${!ok && detail ? `: ${detail}` : ''}`);
  return ok;
}

// A grey thumbnail of the WebGL canvas (it keeps its drawing buffer), to measure without PNG decoding.
async function thumbnail(page) {
  return page.evaluate(() => {
    const source = document.querySelector('#view3d canvas');
    const w = 160;
    const h = Math.max(1, Math.round((w * source.height) / source.width));
    const canvas = document.createElement('canvas');
    canvas.width = w;
    canvas.height = h;
    const g = canvas.getContext('2d', { willReadFrequently: true });
    g.drawImage(source, 0, 0, w, h);
    const rgba = g.getImageData(0, 0, w, h).data;
    const grey = [];
    for (let i = 0; i < rgba.length; i += 4) grey.push(0.299 * rgba[i] + 0.587 * rgba[i + 1] + 0.114 * rgba[i + 2]);
    return grey;
  });
}
function stddev(v) {
  const mean = v.reduce((a, b) => a + b, 0) / v.length;
  return Math.sqrt(v.reduce((a, b) => a + (b - mean) ** 2, 0) / v.length);
}
// The share of pixels that differ by more than 8 grey levels.
function changed(a, b) {
  let n = 0;
  for (let i = 0; i < a.length; ++i) if (Math.abs(a[i] - b[i]) > 8) ++n;
  return n / a.length;
}
// Two frames, so that a view change is on the canvas.
const frames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

const browser = await chromium.launch({
  executablePath,
  // WebGL without a GPU: ANGLE on SwiftShader, which Chromium allows only when asked explicitly.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const context = await browser.newContext({ viewport: { width: 1000, height: 900 }, offline: true });
  const page = await context.newPage();
  const consoleErrors = [];
  const offPage = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(`uncaught: ${e.message}`));
  page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) offPage.push(r.url()); });
  // Nothing may leave the page: such requests are recorded above and never sent.
  await context.route(/^(?!file:|data:|blob:)/, (route) => route.abort());

  await page.goto(pathToFileURL(resolve(reportPath)).href);
  await page.waitForFunction(() => window.omnihouseViewer, null, { timeout: 30000 });
  await page.evaluate(() => window.omnihouseViewer.ready.then(() => true));
  await frames(page);
  check('the viewer loaded the model', true);

  // The page's own layout.json: what the scene must show.
  const layout = await page.evaluate(() => JSON.parse(document.getElementById('omnihouse-layout').textContent));
  const counts = await page.evaluate(() => window.omnihouseViewer.counts());
  const of = (type) => layout.openings.filter((o) => o.type === type).length;
  const expected = { wall: layout.walls.length, door: of('door'), window: of('window') };
  console.log(`     layout.json: ${expected.wall} walls, ${expected.door} doors, ${expected.window} windows; ` +
              `scene: ${JSON.stringify(counts)}`);
  for (const kind of ['wall', 'door', 'window']) {
    check(`the scene has one ${kind} mesh per ${kind} of layout.json (${expected[kind]})`,
          counts[kind] === expected[kind], `${counts[kind]} meshes`);
  }
  check('the scene has a floor and a ceiling', counts.floor === 1 && counts.ceiling === 1, JSON.stringify(counts));

  // Views: perspective (as loaded), then top, then walking round.
  const views = {};
  for (const [view, button] of [['perspective', '#btn-perspective'], ['top', '#btn-top'], ['walk', '#btn-walk']]) {
    await page.click(button);
    await frames(page);
    await page.locator('#view3d').screenshot({ path: join(shotDir, `${view}.png`) });
    views[view] = await thumbnail(page);
    const sd = stddev(views[view]);
    check(`the ${view} view is not blank (grey-level sd ${sd.toFixed(1)} > 10)`, sd > 10);
  }
  // The walk-around view (still on after its button): its loop and the camera stay inside the room,
  // clear of every wall, and the camera moves. Checked with the test's own geometry on layout.json.
  const corners = layout.corners;
  const wallDistance = (p) => Math.min(...corners.map((a, k) => {
    const b = corners[(k + 1) % corners.length];
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)));
    return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
  }));
  const inside = (p) => {  // even-odd rule
    let odd = false;
    for (let k = 0, j = corners.length - 1; k < corners.length; j = k++) {
      const a = corners[k], b = corners[j];
      if ((a[1] > p[1]) !== (b[1] > p[1]) && p[0] < a[0] + ((p[1] - a[1]) * (b[0] - a[0])) / (b[1] - a[1])) odd = !odd;
    }
    return odd;
  };
  const walk = await page.evaluate(() => window.omnihouseViewer.walkLoop());
  if (check('the walk-around loop exists and keeps at least 30 cm from the walls', walk && walk.inset >= 30, JSON.stringify(walk))) {
    // Every loop point (its corners and 20 points along each side) inside the room and clear of the walls.
    const along = walk.loop.flatMap((p, k) => {
      const q = walk.loop[(k + 1) % walk.loop.length];
      return Array.from({ length: 20 }, (_, i) => [p[0] + (i / 20) * (q[0] - p[0]), p[1] + (i / 20) * (q[1] - p[1])]);
    });
    const clearance = Math.min(...along.map(wallDistance));
    check(`the walk-around loop lies inside the room, ${walk.inset} cm from the walls (nearest ${clearance.toFixed(1)} cm)`,
          along.every(inside) && clearance >= walk.inset - 1);
    const seen = [];
    for (let i = 0; i < 5; ++i) {
      seen.push(await page.evaluate(() => window.omnihouseViewer.cameraPosition()));
      await page.waitForTimeout(500);
    }
    const moved = Math.hypot(seen[4][0] - seen[0][0], seen[4][1] - seen[0][1]);
    check(`walking, the camera stays inside the room at eye height and moves (${moved.toFixed(0)} cm in 2 s)`,
          seen.every((p) => inside(p) && wallDistance(p) >= walk.inset - 1 && Math.abs(p[2] - 160) < 1) && moved > 10,
          JSON.stringify(seen.map((p) => p.map((x) => Math.round(x)))));
    await page.locator('#view3d').screenshot({ path: join(shotDir, 'walk-later.png') });
    // A click (to read a part's dimensions) leaves the walk on; a drag takes over from it.
    const box = await page.locator('#view3d canvas').boundingBox();
    const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
    await page.mouse.click(cx, cy);
    const afterClick = await page.evaluate(() => window.omnihouseViewer.walking());
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 60, cy + 10, { steps: 5 });
    await page.mouse.up();
    const afterDrag = await page.evaluate(() => window.omnihouseViewer.walking());
    check('a click leaves the walk-around on, a drag ends it', afterClick === true && afterDrag === false,
          `after the click ${afterClick}, after the drag ${afterDrag}`);
  }

  const differ = changed(views.perspective, views.top);
  check(`the top view differs from the perspective view (${(100 * differ).toFixed(0)} % of pixels > 10 %)`, differ > 0.1);

  // The ceiling toggle (the walk showed the ceiling; the button hides it, then brings it back).
  const before = await page.evaluate(() => window.omnihouseViewer.ceilingVisible());
  await page.click('#btn-ceiling');
  const after = await page.evaluate(() => window.omnihouseViewer.ceilingVisible());
  check('#btn-ceiling toggles the ceiling', before !== null && after === !before, `${before} -> ${after}`);
  await page.click('#btn-ceiling');

  // A click on a wall describes it with its measured length. In perspective, walls are clicked at
  // their centres; a nearer part may be in front, so one wall's own description is enough.
  await page.click('#btn-perspective');
  await frames(page);
  const initial = await page.textContent('#view3d-info');
  let wallHit = null;
  const described = [];
  for (let k = 0; k < layout.walls.length && !wallHit; ++k) {
    const at = await page.evaluate((k) => window.omnihouseViewer.screenPoint(`wall_${k}`), k);
    if (!at) continue;
    await page.mouse.click(at.x, at.y);
    const text = (await page.textContent('#view3d-info')).trim();
    described.push(text);
    if (text.startsWith(`Wall ${k + 1}:`) && text.includes(layout.walls[k].length.toFixed(1))) wallHit = text;
  }
  check('clicks on parts change #view3d-info', described.length > 0 && described.every((t) => t && t !== initial.trim()),
        JSON.stringify(described));
  check('a click on a wall shows "Wall N: length ..." with its length from layout.json', wallHit !== null,
        JSON.stringify(described));
  if (wallHit) console.log(`     ${wallHit}`);
  // And a click on a door or window (from the top view, where none hides behind a wall) describes
  // it with its width from layout.json.
  if (layout.openings.length > 0) {
    await page.click('#btn-top');
    await frames(page);
    let openingHit = null;
    const seen = [];
    for (let i = 0; i < layout.openings.length && !openingHit; ++i) {
      const o = layout.openings[i];
      const at = await page.evaluate((name) => window.omnihouseViewer.screenPoint(name), `${o.type}_${i}`);
      if (!at) continue;
      await page.mouse.click(at.x, at.y);
      const text = (await page.textContent('#view3d-info')).trim();
      seen.push(text);
      const kind = o.type === 'door' ? 'Door' : 'Window';
      if (text.startsWith(`${kind} on wall ${o.wall + 1}:`) && text.includes(`width ${o.width.toFixed(1)}`)) openingHit = text;
    }
    check('a click on a door or window shows "Door/Window on wall N: ... width ..." from layout.json', openingHit !== null,
          JSON.stringify(seen));
    if (openingHit) console.log(`     ${openingHit}`);
  }

  // The plan and the tables show the measured numbers (one decimal, as the report prints them).
  const text = await page.evaluate(() => document.body.innerText);
  const numbers = [...layout.walls.map((w) => w.length),
                   ...layout.openings.flatMap((o) => [o.offset, o.width, o.top]),
                   ...(layout.ceiling_height === null ? [] : [layout.ceiling_height])];
  const missing = numbers.map((x) => x.toFixed(1)).filter((s) => !text.includes(s));
  check('the report shows every wall length, opening offset, width and top, and the ceiling of layout.json',
        missing.length === 0, `missing ${missing.join(', ')}`);

  // The files section links what lies beside the page, by relative path.
  const hrefs = await page.$$eval('#files a', (as) => as.map((a) => a.getAttribute('href')));
  const absent = hrefs.filter((h) => !existsSync(join(dirname(resolve(reportPath)), h)));
  check(`the page links the files beside it (${hrefs.join(', ')})`,
        ['layout.json', 'floorplan.svg', 'house.glb', 'house.obj',
         ...(existsSync(join(dirname(resolve(reportPath)), 'session')) ? ['session/'] : [])].every((f) => hrefs.includes(f)) &&
          absent.length === 0,
        `missing on disk: ${absent.join(', ')}`);

  check('no console errors', consoleErrors.length === 0, consoleErrors.join(' | '));
  check('no request leaves the page', offPage.length === 0, offPage.join(' '));
  console.log(`     screenshots: ${resolve(shotDir)}/{perspective,top,walk,walk-later}.png`);
} catch (e) {
  check('the browser test ran to the end', false, e.stack || String(e));
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
