// Validates glTF files with the Khronos glTF-Validator and prints one JSON line per file:
// {"file", "errors", "warnings", "infos", "hints", "messages": [{"code", "severity", "message", "pointer"}]}.
// Usage: node validate.mjs FILE.glb|FILE.gltf...   (a .gltf's side buffers are read relative to it)
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const severities = ['error', 'warning', 'info', 'hint'];
for (const file of process.argv.slice(2)) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) => readFile(path.join(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const issues = report.issues;
  console.log(JSON.stringify({
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages: issues.messages.map((m) => ({ code: m.code, severity: severities[m.severity] ?? m.severity, message: m.message, pointer: m.pointer ?? null })),
  }));
}
