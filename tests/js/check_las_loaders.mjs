// Reads a LAS file with @loaders.gl/las (its LAZRsLoader, which reads point formats 0-10) and prints,
// as JSON on stdout, the point count, header figures, bounds and the first points.
// Usage: node tests/js/check_las_loaders.mjs FILE [MAX_POINTS]   (MAX_POINTS default 1000)
//
// Under Node the loader cannot fetch its WASM module from a file: URL, so this script loads the
// module that the package ships (dist/libs/laz-rs-wasm/laz_rs_wasm_bg.wasm) with wasm-bindgen's
// initSync() on the very module instance the loader imports; the loader's own init then finds it
// initialised.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import { parse } from '@loaders.gl/core';
import { LAZRsLoader } from '@loaders.gl/las';

async function initLazRsWasm() {
  const require = createRequire(import.meta.url);
  const dist = path.dirname(require.resolve('@loaders.gl/las'));
  const folder = path.join(dist, 'libs', 'laz-rs-wasm');
  const bindings = await import(pathToFileURL(path.join(folder, 'laz_rs_wasm.js')).href);
  bindings.initSync({ module: fs.readFileSync(path.join(folder, 'laz_rs_wasm_bg.wasm')) });
}

async function main() {
  const [file, maxArgument] = process.argv.slice(2);
  if (!file) throw new Error('usage: check_las_loaders.mjs FILE [MAX_POINTS]');
  const maxPoints = maxArgument === undefined ? 1000 : Number(maxArgument);
  await initLazRsWasm();
  const bytes = fs.readFileSync(file);
  const arrayBuffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const mesh = await parse(arrayBuffer, LAZRsLoader, {
    worker: false,
    las: { fp64: true, colorDepth: 16, skip: 1 },
  });
  const positions = mesh.attributes.POSITION.value;
  const classification = mesh.attributes.classification.value;
  const intensity = mesh.attributes.intensity.value;
  const colors = mesh.attributes.COLOR_0 ? mesh.attributes.COLOR_0.value : null;
  const count = mesh.header.vertexCount;
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < count; ++i) {
    for (let a = 0; a < 3; ++a) {
      const v = positions[3 * i + a];
      if (v < min[a]) min[a] = v;
      if (v > max[a]) max[a] = v;
    }
  }
  const first = Math.min(count, maxPoints);
  const points = [];
  for (let i = 0; i < first; ++i) {
    const point = {
      position: [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]],
      classification: classification[i],
      intensity: intensity[i],
    };
    if (colors) point.color = [colors[4 * i], colors[4 * i + 1], colors[4 * i + 2]];
    points.push(point);
  }
  const { pointsCount, pointsFormatId, pointsStructSize, versionAsString, scale, offset, mins, maxs } =
    mesh.loaderData;
  const result = {
    count,
    header: { pointsCount, pointsFormatId, pointsStructSize, versionAsString, scale, offset, mins, maxs },
    bounds: { min, max },
    points,
  };
  process.stdout.write(JSON.stringify(result) + '\n');
}

main().catch((error) => {
  process.stderr.write(`check_las_loaders: ${error.message}\n`);
  process.exit(1);
});
