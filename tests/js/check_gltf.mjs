// Checks a binary glTF file with the Khronos glTF validator (npm gltf-validator) and reads it back
// with @loaders.gl/gltf; prints {errors, warnings, messages, nodes: [names of the meshes' nodes],
// scene_extras, metadata_rows} as JSON.
// Usage: node tests/js/check_gltf.mjs FILE.glb
import fs from 'node:fs';
import validator from 'gltf-validator';
import { load } from '@loaders.gl/core';
import { GLTFLoader } from '@loaders.gl/gltf';

async function main() {
  const [file] = process.argv.slice(2);
  if (!file) throw new Error('usage: check_gltf.mjs FILE.glb');
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes);
  const gltf = await load(bytes.buffer, GLTFLoader, { gltf: { postProcess: false } });
  const metadata = gltf.json.extensions && gltf.json.extensions.EXT_structural_metadata;
  process.stdout.write(JSON.stringify({
    errors: report.issues.numErrors,
    warnings: report.issues.numWarnings,
    messages: report.issues.messages.filter((m) => m.severity <= 1).slice(0, 10).map((m) => `${m.code} ${m.pointer} ${m.message}`),
    nodes: gltf.json.nodes.filter((n) => n.mesh !== undefined).map((n) => n.name),
    scene_extras: gltf.json.scenes[gltf.json.scene || 0].extras || null,
    metadata_rows: metadata ? metadata.propertyTables.reduce((sum, t) => sum + t.count, 0) : 0,
  }) + '\n');
}

main().catch((error) => {
  process.stderr.write(`${error.stack || error.message}\n`);
  process.exitCode = 2;
});
