// Decodes a whole LAZ file with npm laz-perf (the LASzip reference codec compiled to WebAssembly)
// and writes its point records, raw as in an uncompressed LAS file, to OUT_FILE.
// Prints {"points": N, "format": F, "record_length": L}.
// Usage: node tests/js/decode_laz.mjs LAZ_FILE OUT_FILE
import fs from 'node:fs';
import { createLazPerf } from 'laz-perf';

async function main() {
  const [file, out] = process.argv.slice(2);
  if (!file || !out) throw new Error('usage: decode_laz.mjs LAZ_FILE OUT_FILE');
  const bytes = new Uint8Array(fs.readFileSync(file));
  const lazPerf = await createLazPerf();
  const filePointer = lazPerf._malloc(bytes.length);
  lazPerf.HEAPU8.set(bytes, filePointer);
  const laszip = new lazPerf.LASZip();
  laszip.open(filePointer, bytes.length);
  const count = laszip.getCount();
  const length = laszip.getPointLength();
  const pointPointer = lazPerf._malloc(length);
  const records = new Uint8Array(count * length);
  for (let i = 0; i < count; ++i) {
    laszip.getPoint(pointPointer);
    records.set(lazPerf.HEAPU8.subarray(pointPointer, pointPointer + length), i * length);
  }
  fs.writeFileSync(out, records);
  const format = laszip.getPointFormat();
  laszip.delete();
  lazPerf._free(pointPointer);
  lazPerf._free(filePointer);
  console.log(JSON.stringify({ points: count, format, record_length: length }));
}

main().catch((error) => {
  console.error(error.message || String(error));
  process.exit(1);
});
