// A static file server for a `facestyler web` folder on 127.0.0.1 (a free
// port), for the page's test and its frame-rate bench. Follows the folder's
// links (the output set's current/), refuses paths outside it.
'use strict';
const http = require('http');
const fs = require('fs');
const path = require('path');

const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
                '.glb': 'model/gltf-binary', '.wav': 'audio/wav' };

async function serve(dir) {
  const root = path.resolve(dir);
  const server = http.createServer((req, res) => {
    const file = path.join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname));
    if (!file.startsWith(root)) { res.writeHead(403); res.end(); return; }
    fs.readFile(file.endsWith('/') ? file + 'index.html' : file, (err, data) => {
      if (err) { res.writeHead(404); res.end(); return; }
      res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
      res.end(data);
    });
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  return { server, url: `http://127.0.0.1:${server.address().port}/index.html` };
}

// Headless Chromium as the tests run it: SwiftShader's WebGL 2, audio allowed
// without a gesture (and muted), 1280x720.
const chromiumArgs = ['--no-sandbox', '--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
                      '--autoplay-policy=no-user-gesture-required', '--mute-audio', '--window-size=1280,720',
                      '--disable-dev-shm-usage'];  // containers' /dev/shm is small

module.exports = { serve, chromiumArgs };
