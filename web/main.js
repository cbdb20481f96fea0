// Starts the sgltc viewer (wasm) on the page's canvas once WebGPU is known to work, and
// otherwise says clearly why it cannot run. Options come from the query string, e.g.
// ?width=160&height=120&mode=taylor&output=full&exposure=1
import init, { start } from './pkg/sgltc.js';

const notice = document.getElementById('notice');

function fail(title, text) {
  notice.querySelector('h1').textContent = title;
  notice.querySelector('p').textContent = text;
  notice.style.display = 'block';
  document.body.dataset.fatal = `${title} ${text}`;
}

// The viewer reports its own fatal errors (e.g. no renderer) as data-fatal.
new MutationObserver(() => {
  const f = document.body.dataset.fatal;
  if (f && notice.style.display !== 'block') fail('The viewer stopped.', f);
}).observe(document.body, { attributes: true, attributeFilter: ['data-fatal'] });

function options() {
  const params = new URLSearchParams(location.search);
  const o = {};
  // A value that is not a number goes as text, so that the viewer refuses it by name
  // rather than JSON turning it into null (the default).
  for (const k of ['width', 'height', 'exposure', 'cull', 'indirect_scale']) {
    if (!params.has(k)) continue;
    const v = Number(params.get(k));
    o[k] = Number.isFinite(v) ? v : params.get(k);
  }
  for (const k of ['mode', 'output', 'reference', 'animate', 'visibility']) if (params.has(k)) o[k] = params.get(k);
  return JSON.stringify(o);
}

async function main() {
  const howTo = 'Use a browser with WebGPU: a recent Chrome or Edge, Firefox 141+ or Safari 26; ' +
    'Chromium on Linux needs --enable-unsafe-webgpu --enable-features=Vulkan. ' +
    'WebGPU also needs a secure context (https:// or http://127.0.0.1). ' +
    'sgltc has no WebGL2 fallback: every mode needs compute passes and storage buffers.';
  if (!('gpu' in navigator)) {
    fail('This browser has no WebGPU (navigator.gpu is missing).', howTo);
    return;
  }
  let adapter = null;
  try {
    adapter = await navigator.gpu.requestAdapter();
  } catch (e) {
    adapter = null;
  }
  if (!adapter) {
    fail('WebGPU is present, but no GPU adapter is available.', howTo);
    return;
  }
  document.body.dataset.webgpu = 'yes';
  await init();
  try {
    await start(document.getElementById('app'), options());
  } catch (e) {
    fail('The viewer could not start.', String(e));
  }
}

main();
