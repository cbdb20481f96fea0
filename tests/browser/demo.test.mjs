// The browser demo, for real: Debian's Chromium (headless, SwiftShader's WebGPU) loads
// web/ from a server on 127.0.0.1, the test waits until the page says frames were drawn,
// screenshots the image on the canvas and compares it with `sgltc render` of the same view.
// Any console error fails the test. Needs: bash scripts/build_web.sh (web/pkg/), the native
// release binary (cargo build --release), chromium (bash scripts/setup.sh installs both).
// SGLTC_UPDATE_DOCS=1 also copies the screenshots into docs/web/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve, WEB_ROOT } from './serve.mjs';
import { decodePng, compare } from './png.mjs';

const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const TARGET = path.resolve(REPO, process.env.CARGO_TARGET_DIR ?? 'target');
const SGLTC = path.join(TARGET, 'release', 'sgltc');
const CHROMIUM = process.env.SGLTC_CHROMIUM ?? '/usr/bin/chromium';
const OUT = path.join(TARGET, 'browser-test');
const [W, H] = [160, 120];
// The first frame compiles its pipelines in SwiftShader: 82 s on the 2-core machine once the
// receiver and reference pipelines were built on first use (137 s when all were built at
// start; 8-25 s when the README's figure was taken, before the reference's ray casts).
const FRAME_TIMEOUT_MS = 360_000;

// The tolerance against the native lavapipe render, in 8-bit sRGB steps: the mean |difference|
// over all channels at most 0.5, and at most 1% of pixels off by more than 3 in any channel.
// SwiftShader and lavapipe round floats differently (a step here and there) and decide edge
// pixels of triangles and shadow maps differently (those few may differ by anything); a
// wrong colour space, exposure, camera or scene would move most pixels by far more.
const TOLERANCE = { mean: 0.5, over: 3, fractionOver: 0.01 };

/**
 * The flags of docs/toolchain.md (WebGPU on SwiftShader, canvas screenshots work), but for
 * --user-data-dir=<fresh dir>: Playwright refuses it in `args` and passes the fresh directory
 * given to launchPersistentContext as exactly that flag.
 */
function flags(webgpu = true) {
  const f = [
    '--headless=new', '--no-sandbox', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--no-first-run',
  ];
  if (webgpu) f.push('--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader');
  return f;
}

let server, baseUrl;
const dirs = [];

before(async () => {
  const missing = [];
  if (!fs.existsSync(CHROMIUM)) missing.push(`${CHROMIUM} (apt-get install -y chromium, or bash scripts/setup.sh)`);
  if (!fs.existsSync(path.join(WEB_ROOT, 'pkg', 'sgltc_bg.wasm'))) missing.push('web/pkg/sgltc_bg.wasm (bash scripts/build_web.sh)');
  if (!fs.existsSync(SGLTC)) missing.push(`${SGLTC} (cargo build --release)`);
  if (missing.length) throw new Error(`the browser test needs: ${missing.join('; ')}`);
  fs.mkdirSync(OUT, { recursive: true });
  ({ server, url: baseUrl } = await serve(WEB_ROOT, 0));
});

after(async () => {
  server?.close();
  for (const d of dirs) fs.rmSync(d, { recursive: true, force: true });
});

async function launch(webgpu = true) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sgltc-chromium-'));
  dirs.push(dir);
  const context = await chromium.launchPersistentContext(dir, {
    executablePath: CHROMIUM,
    headless: false, // so Playwright adds no headless flag of its own: --headless=new is in flags()
    args: flags(webgpu),
    viewport: { width: 1024, height: 720 },
    deviceScaleFactor: 1,
  });
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`page error: ${e}`));
  return { context, page, errors };
}

/** Waits until the page has drawn at least `n` frames (or reported a fatal error). */
async function waitFrames(page, n) {
  await page.waitForFunction(
    (n) => Number(document.body.dataset.frames ?? 0) >= n || document.body.dataset.fatal,
    n,
    { timeout: FRAME_TIMEOUT_MS, polling: 100 },
  );
  const fatal = await page.evaluate(() => document.body.dataset.fatal);
  assert.equal(fatal, undefined, `the page reported: ${fatal}`);
  // Two animation frames, so the composited canvas holds the finished image.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** The image on the canvas, as a PNG buffer (the page publishes its rectangle in CSS px). */
async function imageShot(page) {
  const [x, y, w, h] = (await page.evaluate(() => document.body.dataset.image)).split(' ').map(Number);
  const box = await page.locator('#app').boundingBox();
  return page.screenshot({ clip: { x: box.x + x, y: box.y + y, width: w, height: h } });
}

test('the demo draws the default scene as the native renderer does', async () => {
  const nativePng = path.join(OUT, 'native.png');
  const r = spawnSync(SGLTC, ['render', '--size', `${W}x${H}`, '--mode', 'taylor', '--out', nativePng], {
    encoding: 'utf8',
  });
  assert.equal(r.status, 0, `sgltc render failed: ${r.stderr}`);

  const { context, page, errors } = await launch();
  try {
    const t0 = Date.now();
    await page.goto(`${baseUrl}?width=${W}&height=${H}&mode=taylor&output=full&exposure=1`);
    await waitFrames(page, 1);
    const seconds = (Date.now() - t0) / 1000;
    const adapter = await page.evaluate(() => document.body.dataset.adapter);
    const shot = await imageShot(page);
    fs.writeFileSync(path.join(OUT, 'demo.png'), shot);
    fs.writeFileSync(path.join(OUT, 'demo_page.png'), await page.screenshot());
    const d = compare(decodePng(shot), decodePng(fs.readFileSync(nativePng)), { over: TOLERANCE.over });
    console.log(`browser: adapter ${adapter}; first frame after ${seconds.toFixed(1)} s; vs native: ` +
      `mean ${d.mean.toFixed(3)}, max ${d.max}, ${(100 * d.fractionOver).toFixed(2)}% of pixels > ${d.over} steps`);
    if (process.env.SGLTC_UPDATE_DOCS === '1') {
      // The README's pictures: the demo's image beside the native one, and the whole page.
      const docs = path.join(REPO, 'docs', 'web');
      fs.mkdirSync(docs, { recursive: true });
      fs.copyFileSync(path.join(OUT, 'demo.png'), path.join(docs, 'demo_chromium.png'));
      fs.copyFileSync(nativePng, path.join(docs, 'native_lavapipe.png'));
      fs.copyFileSync(path.join(OUT, 'demo_page.png'), path.join(docs, 'demo_page.png'));
    }
    assert.ok(d.mean <= TOLERANCE.mean, `mean difference ${d.mean} > ${TOLERANCE.mean}`);
    assert.ok(d.fractionOver <= TOLERANCE.fractionOver, `${d.fractionOver} of pixels differ by more than ${d.over}`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('an OBJ dropped on the page becomes the scene; a bad one is a message', async () => {
  const obj = 'mtllib box.mtl\no wall\nusemtl reflector_red\nv -1 0 -1\nv 1 0 -1\nv 1 2 -1\nv -1 2 -1\nf 1 2 3 4\n' +
    'o floor\nusemtl white\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 8 7 6 5\n';
  const mtl = 'newmtl reflector_red\nKd 0.6 0.1 0.1\nKs 0.5 0.5 0.5\nPr 0.2\nnewmtl white\nKd 0.8 0.8 0.8\n';
  const { context, page, errors } = await launch();
  try {
    await page.goto(`${baseUrl}?width=${W}&height=${H}`);
    await waitFrames(page, 1);
    const drop = (files) => page.evaluate((files) => {
      const dt = new DataTransfer();
      for (const [name, text] of files) dt.items.add(new File([text], name, { type: 'text/plain' }));
      const canvas = document.getElementById('app');
      canvas.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
      canvas.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, files);

    await drop([['bad.obj', 'v 0 0 0\nv 1 x 0\nf 1 2 3\n']]);
    await page.waitForFunction(() => (document.body.dataset.message ?? '').includes('malformed OBJ'), null, { timeout: 30_000 });

    const before = Number(await page.evaluate(() => document.body.dataset.frames));
    await drop([['box.obj', obj], ['box.mtl', mtl]]);
    await page.waitForFunction(() => document.body.dataset.scene === 'box.obj', null, { timeout: 30_000 });
    await waitFrames(page, before + 1);
    const shot = await imageShot(page);
    fs.writeFileSync(path.join(OUT, 'dropped.png'), shot);
    const img = decodePng(shot);
    const lit = img.rgb.filter((v) => v > 40).length / img.rgb.length;
    assert.ok(lit > 0.1, `the dropped scene is dark: ${lit} of the channels above 40`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('without WebGPU the page says so', async () => {
  const { context, page, errors } = await launch(false);
  try {
    await page.goto(baseUrl);
    await page.waitForFunction(() => document.body.dataset.fatal, null, { timeout: 30_000 });
    const text = await page.locator('#notice').innerText();
    assert.match(text, /WebGPU/);
    assert.ok(await page.locator('#notice').isVisible());
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a bad option in the URL is refused on the page, by name', async () => {
  const { context, page } = await launch();
  try {
    for (const [query, name] of [['indirect_scale=0.3', 'indirect_scale'], ['cull=abc', 'cull']]) {
      await page.goto(`${baseUrl}?${query}`);
      await page.waitForFunction(() => document.body.dataset.fatal, null, { timeout: 60_000 });
      const text = await page.locator('#notice').innerText();
      assert.ok(text.includes(name), `?${query}: the notice should name ${name}: ${text}`);
    }
  } finally {
    await context.close();
  }
});
