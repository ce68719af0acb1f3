// The frame rate of a `facestyler web` page in headless Chromium at 1280x720
// (software WebGL: SwiftShader) while the avatar says its line: frames drawn
// over the line, three runs, median. usage: node web_page_fps.js NODE_MODULES PAGE_DIR (tools/bench/web_page.sh runs it)
'use strict';
const path = require('path');
const puppeteer = require(path.resolve(process.argv[2], 'puppeteer-core'));
const { serve, chromiumArgs } = require('./web_static_server.js');

(async () => {
  const { server, url } = await serve(process.argv[3]);
  const rates = [];
  for (let run = 0; run < 3; ++run) {
    const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs, headless: true });
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 720 });
    await page.goto(url, { waitUntil: 'load', timeout: 120000 });
    await page.waitForFunction(() => window.avatar && (window.avatar.ready || window.avatar.error), { timeout: 180000 });
    const error = await page.evaluate(() => window.avatar.error);
    if (error) throw new Error(error);
    await page.evaluate(() => window.avatar.play());
    await page.waitForFunction(() => window.avatar.playing && window.avatar.time > 0.2, { timeout: 10000 });
    const a = await page.evaluate(() => ({ frames: window.avatar.frames, now: performance.now() }));
    await page.waitForFunction(() => !window.avatar.playing, { timeout: 120000, polling: 200 });
    const b = await page.evaluate(() => ({ frames: window.avatar.frames, now: performance.now() }));
    rates.push((b.frames - a.frames) / ((b.now - a.now) / 1000));
    console.log(`run ${run + 1}: ${rates[run].toFixed(1)} fps over ${((b.now - a.now) / 1000).toFixed(1)} s`);
    await browser.close();
  }
  rates.sort((x, y) => x - y);
  console.log(`web page at 1280x720 in headless Chromium (SwiftShader WebGL 2): median ${rates[1].toFixed(1)} fps`);
  server.close();
})().catch((e) => { console.log('page_fps: ' + (e.stack || e)); process.exit(1); });
