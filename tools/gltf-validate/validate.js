// SPDX-License-Identifier: MIT
// Runs the Khronos glTF validator on every .glb in a folder. Exit 0 when all have 0 errors,
// 1 on any error, 77 (ctest "skipped") when the validator is not installed.
const fs = require('fs');
const path = require('path');
let validator;
try { validator = require('gltf-validator'); } catch (e) {
  console.log('gltf-validator not installed (run tools/install-deps.sh)'); process.exit(77);
}
const dir = process.argv[2];
const files = fs.readdirSync(dir).filter((f) => f.endsWith('.glb')).sort();
if (files.length === 0) { console.error(`no .glb files in ${dir}`); process.exit(1); }
(async () => {
  let bad = 0;
  for (const f of files) {
    const data = new Uint8Array(fs.readFileSync(path.join(dir, f)));
    const report = await validator.validateBytes(data, { uri: f, maxIssues: 50 });
    const n = report.issues.numErrors;
    if (n > 0) {
      bad++;
      console.error(`${f}: ${n} error(s)`);
      for (const m of report.issues.messages.filter((x) => x.severity === 0)) console.error(`  ${m.code}: ${m.message} ${m.pointer || ''}`);
    }
  }
  console.log(`${files.length - bad} passed, ${bad} failed`);
  process.exit(bad ? 1 : 0);
})();
