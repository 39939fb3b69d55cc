// Validates a .glb or .gltf with the Khronos glTF validator (an independent reader).
//   node validate_gltf.mjs FILE  -> prints the report summary; exit 0 when it has no errors
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate_gltf.mjs FILE.glb');
  process.exit(2);
}
const bytes = new Uint8Array(readFileSync(file));
const report = await validator.validateBytes(bytes);
const issues = report.issues;
console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
            `${issues.numInfos} infos; ${report.info.drawCallCount} draw calls, ` +
            `${report.info.totalVertexCount} vertices, ${report.info.totalTriangleCount} triangles`);
for (const m of issues.messages.filter((m) => m.severity === 0)) {
  console.log(`  error ${m.code}: ${m.message} (${m.pointer ?? ''})`);
}
process.exit(issues.numErrors === 0 && report.info.totalTriangleCount > 0 ? 0 : 1);
