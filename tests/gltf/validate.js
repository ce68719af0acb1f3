// Runs the Khronos glTF-Validator (npm gltf-validator) on a .glb/.gltf and
// prints its messages; exits 1 on any error or warning (infos and hints pass).
// usage: node validate.js VALIDATOR_PREFIX FILE
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.resolve(process.argv[2], 'node_modules', 'gltf-validator'));
const file = process.argv[3];
const dir = path.dirname(file);
validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
  uri: path.basename(file),
  maxIssues: 1000,
  externalResourceFunction: (uri) =>
    new Promise((resolve, reject) => {
      fs.readFile(path.join(dir, decodeURIComponent(uri)), (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
    }),
}).then((report) => {
  const i = report.issues;
  for (const m of i.messages) console.log(`${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code} ${m.pointer || ''}: ${m.message}`);
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
  process.exit(i.numErrors + i.numWarnings > 0 ? 1 : 0);
}, (error) => {
  console.log(`${file}: the validator failed: ${error}`);
  process.exit(1);
});
