// Runs the Khronos glTF validator on one file and prints its issue counts as JSON:
//   node validate_gltf.mjs FILE  ->  {"errors":0,"warnings":0,"infos":N,"hints":N,"messages":[...]}
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(import.meta.url);
const validatorPath = process.env.GLTF_VALIDATOR || 'gltf-validator';
const validator = require(validatorPath);

const file = process.argv[2];
const bytes = new Uint8Array(await readFile(file));
const report = await validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 50,
  externalResourceFunction: () => Promise.reject(new Error('no external resources')),
});
const issues = report.issues;
console.log(JSON.stringify({
  errors: issues.numErrors,
  warnings: issues.numWarnings,
  infos: issues.numInfos,
  hints: issues.numHints,
  messages: issues.messages.map((m) => `${m.severity} ${m.code} ${m.pointer || ''}: ${m.message}`),
}));
