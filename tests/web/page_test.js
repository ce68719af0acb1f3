// `facestyler web`'s page in headless Chromium (Debian's, driven by
// puppeteer-core), served from 127.0.0.1. Checks: no console error; the
// avatar appears (a screenshot for the golden check); at the line's phonemes
// the mouth region differs and within a pause it is still; while the line
// plays, the morph weights the page shows match our track within one frame
// and the audio's clock moves; the frame rate at 1280x720; typed text does not
// break the page; without WebGL the page says so.
// usage: node page_test.js VENDOR_NODE_MODULES PAGE_DIR OUT_DIR
'use strict';
const fs = require('fs');
const path = require('path');
const puppeteer = require(path.resolve(process.argv[2], 'puppeteer-core'));
const pageDir = process.argv[3], outDir = process.argv[4];
const { serve, chromiumArgs } = require(path.join(__dirname, '..', '..', 'tools', 'bench', 'web_static_server.js'));
const track = JSON.parse(fs.readFileSync(path.join(pageDir, 'line.json'), 'utf8'));

function fail(message) {
  console.log('FAIL: ' + message);
  process.exit(1);
}

async function open(browser, url, errors) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 720 });
  page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
  page.on('pageerror', (e) => errors.push('page: ' + e.message));
  page.on("response", (r) => { if (r.status() >= 400) errors.push("response " + r.status() + ": " + r.url()); });
  page.on("requestfailed", (r) => errors.push('request: ' + r.url() + ' ' + (r.failure() || {}).errorText));
  await page.goto(url, { waitUntil: 'load', timeout: 120000 });
  return page;
}

// The mouth region's pixels (RGB) at track time t, the head held still.
async function mouthAt(page, rect, t) {
  return page.evaluate((t, r) => {
    window.avatar.seek(t, { head: false });
    const src = document.getElementById('view');
    const c = document.createElement('canvas');
    c.width = Math.round(r.width); c.height = Math.round(r.height);
    const g = c.getContext('2d');
    const s = src.width / src.clientWidth;
    g.drawImage(src, r.x * s, r.y * s, r.width * s, r.height * s, 0, 0, c.width, c.height);
    return Array.from(g.getImageData(0, 0, c.width, c.height).data);
  }, t, rect);
}

function difference(a, b) {
  let sum = 0, n = 0;
  for (let i = 0; i < a.length; i += 4) { for (let k = 0; k < 3; ++k) sum += Math.abs(a[i + k] - b[i + k]); n += 3; }
  return sum / n;
}

(async () => {
  const { server, url } = await serve(pageDir);
  const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs, headless: true });
  try {
    const errors = [];
    const page = await open(browser, url, errors);
    await page.waitForFunction(() => window.avatar && (window.avatar.ready || window.avatar.error), { timeout: 180000 });
    const error = await page.evaluate(() => window.avatar.error);
    if (error) fail('the page: ' + error);

    // The frame rate while it plays, then the weights against the track.
    await page.evaluate(() => window.avatar.play());
    await page.waitForFunction(() => window.avatar.playing, { timeout: 10000 });
    const samples = [];
    const f0 = await page.evaluate(() => ({ frames: window.avatar.frames, now: performance.now() }));
    for (let i = 0; i < 16; ++i) {
      await new Promise((r) => setTimeout(r, 180));
      samples.push(await page.evaluate(() => ({ time: window.avatar.time, weights: window.avatar.weights, playing: window.avatar.playing })));
    }
    const f1 = await page.evaluate(() => ({ frames: window.avatar.frames, now: performance.now() }));
    const fps = (f1.frames - f0.frames) / ((f1.now - f0.now) / 1000);
    const played = samples.filter((s) => s.playing && s.time > 0);
    if (played.length < 5) fail(`the line did not play: ${JSON.stringify(samples.map((s) => s.time))}`);
    if (played[played.length - 1].time - played[0].time < 1.0) fail('the audio clock hardly moved');
    let checked = 0;
    for (const s of played) {
      const f = s.time * track.fps, lo = Math.max(Math.floor(f) - 1, 0), hi = Math.min(Math.ceil(f) + 1, track.frames.length - 1);
      track.names.forEach((name, k) => {
        let min = Infinity, max = -Infinity;
        for (let i = lo; i <= hi; ++i) { min = Math.min(min, track.frames[i][k]); max = Math.max(max, track.frames[i][k]); }
        const v = s.weights[name];
        if (v === undefined || v < min - 1e-3 || v > max + 1e-3)
          fail(`at ${s.time.toFixed(3)} s ${name} is ${v}, the track's frames ${lo}..${hi} hold ${min}..${max}`);
        ++checked;
      });
    }
    await page.evaluate(() => { window.avatar.stop(); window.avatar.pause(); });
    await page.waitForFunction(() => !window.avatar.playing, { timeout: 10000 });
    await new Promise((r) => setTimeout(r, 200));

    // The golden: the avatar at rest (the line's first pause, or its start).
    const idx = (name) => track.names.indexOf(name);
    const sil = track.frames.map((w) => w[idx('viseme_sil')]);
    await page.evaluate(() => window.avatar.seek(0, { head: false, line: false }));
    // The golden holds the 3D view alone: the page's text (fonts differ between
    // machines) is hidden for it, and checked as text instead.
    const shown = await page.evaluate(() => ({ line: document.getElementById('line').textContent,
                                               play: document.getElementById('play').textContent }));
    if (shown.line !== track.text || shown.play !== 'Play') fail('the page shows ' + JSON.stringify(shown));
    await page.evaluate(() => {
      for (const id of ['line', 'bar']) document.getElementById(id).style.visibility = 'hidden';
      window.avatar.seek(0, { head: false, line: false });
    });
    fs.writeFileSync(path.join(outDir, 'page.png'), await page.screenshot({ type: 'png' }));
    await page.evaluate(() => { for (const id of ['line', 'bar']) document.getElementById(id).style.visibility = ''; });

    // Phonemes differ, pauses are still, in the mouth's region.
    const rect = await page.evaluate(() => window.avatar.mouthRect());
    const pad = 0.15;
    const r = { x: rect.x - rect.width * pad, y: rect.y - rect.height * pad, width: rect.width * (1 + 2 * pad), height: rect.height * (1 + 2 * pad) };
    if (!(r.width > 10 && r.height > 10 && r.x > 0 && r.y > 0 && r.x + r.width < 1280 && r.y + r.height < 720))
      fail('the mouth is not on the screen: ' + JSON.stringify(r));
    const pauses = [];
    for (let i = 0, start = -1; i <= sil.length; ++i) {
      if (i < sil.length && sil[i] > 0.999) { if (start < 0) start = i; }
      else if (start >= 0) { if (i - start >= 6) pauses.push([start, i - 1]); start = -1; }
    }
    if (!pauses.length) fail('the line has no pause of 6 frames');
    const [p0, p1] = pauses[0];
    const still = difference(await mouthAt(page, r, (p0 + 2) / track.fps), await mouthAt(page, r, (p1 - 2) / track.fps));
    const clear = ['viseme_aa', 'viseme_O', 'viseme_PP', 'viseme_FF', 'viseme_E'].map((name) => {
      let best = -1;
      track.frames.forEach((w, i) => { if (best < 0 || w[idx(name)] > track.frames[best][idx(name)]) best = i; });
      return { name, frame: best, weight: track.frames[best][idx(name)] };
    }).filter((v) => v.weight > 0.7);
    if (clear.length < 3) fail("the line has fewer than three clear visemes: " + JSON.stringify(clear));
    const crops = [];
    for (const v of clear) crops.push(await mouthAt(page, r, v.frame / track.fps));
    let least = Infinity;
    for (let i = 0; i < crops.length; ++i) for (let j = i + 1; j < crops.length; ++j) least = Math.min(least, difference(crops[i], crops[j]));
    const pause = await mouthAt(page, r, (p0 + 2) / track.fps);
    // The open ones (not PP, closed as at rest) differ from the pause.
    const fromPause = Math.min(...crops.filter((c, i) => clear[i].name !== 'viseme_PP').map((c) => difference(c, pause)));
    console.log(`page: mouth region ${Math.round(r.width)}x${Math.round(r.height)} px: within a pause (frames ${p0 + 2} and ${p1 - 2}) ` +
                `${still.toFixed(3)}, between visemes ${clear.map((v) => v.name).join(' ')} at least ${least.toFixed(2)}, ` +
                `from the pause at least ${fromPause.toFixed(2)} (mean RGB difference)`);
    if (still > 0.05) fail('the mouth moves within a pause');
    if (least < 1.0) fail('two visemes look alike in the mouth region');
    if (fromPause < 1.0) fail('a viseme looks like the pause');

    // Typed text: spoken by the browser where it can, and no error either way.
    await page.type('#text', 'Hello there');
    await page.click('#say');
    await new Promise((r) => setTimeout(r, 500));
    console.log('page: typed text: ' + await page.evaluate(() => document.getElementById('line').textContent));
    if (errors.length) fail('console errors:\n' + errors.join('\n'));
    console.log(`page: ${checked} weights of ${played.length} frames matched the track within one frame`);
    const renderer = await page.evaluate(() => window.avatar.renderer);
    if (!/SwiftShader/.test(renderer)) fail('not the software WebGL the test expects: ' + renderer);
    console.log(`page: ${fps.toFixed(1)} fps at 1280x720 while speaking (headless Chromium, ${renderer})`);
    await page.close();
  } finally {
    await browser.close();
  }

  // Without WebGL: a message, not a blank canvas.
  const plain = await puppeteer.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs.concat(['--disable-webgl', '--disable-3d-apis']), headless: true });
  try {
    const errors = [];
    const page = await open(plain, url, errors);
    await page.waitForFunction(() => window.avatar && window.avatar.error, { timeout: 60000 });
    const shown = await page.evaluate(() => {
      const m = document.getElementById('message');
      return { text: m.textContent, visible: getComputedStyle(m).display !== 'none' };
    });
    if (!shown.visible || !/no WebGL 2/.test(shown.text)) fail('without WebGL: ' + JSON.stringify(shown));
    console.log('page without WebGL: "' + shown.text.slice(0, 60) + '…"');
  } finally {
    await plain.close();
  }
  server.close();
  console.log('web page: all checks passed');
})().catch((e) => fail(e.stack || String(e)));
