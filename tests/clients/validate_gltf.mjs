// Runs the Khronos glTF validator (npm gltf-validator) on a .glb and prints its report's summary as JSON:
// {"errors": N, "warnings": N, "infos": N, "messages": ["code: message (pointer)", ...]}.
//   node validate_gltf.mjs NODE_MODULES FILE.glb
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

const [modules, file] = process.argv.slice(2);
if (!modules || !file) {
  console.error('usage: node validate_gltf.mjs NODE_MODULES FILE.glb');
  process.exit(2);
}
const validator = createRequire(import.meta.url)(path.join(modules, 'gltf-validator'));
const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), { maxIssues: 200 });
const issues = report.issues;
console.log(JSON.stringify({
  errors: issues.numErrors,
  warnings: issues.numWarnings,
  infos: issues.numInfos,
  messages: issues.messages.map((m) => `${m.code}: ${m.message} (${m.pointer ?? ''})`),
}));
