// Decodes one LAZ chunk (as a LAZ file stores it, without the file around it) with npm laz-perf's
// ChunkDecoder (the LASzip codec compiled to WebAssembly) and writes the decoded point records,
// raw as in an uncompressed LAS file, to OUT_FILE. Prints {"points": N}.
// Usage: node tests/js/decode_laz_chunk.mjs FORMAT RECORD_LENGTH COUNT CHUNK_FILE OUT_FILE
import fs from 'node:fs';
import { createLazPerf } from 'laz-perf';

async function main() {
  const [format, recordLength, count, file, out] = process.argv.slice(2);
  if (!out) {
    throw new Error('usage: decode_laz_chunk.mjs FORMAT RECORD_LENGTH COUNT CHUNK_FILE OUT_FILE');
  }
  const length = Number(recordLength);
  const points = Number(count);
  const chunk = new Uint8Array(fs.readFileSync(file));
  const lazPerf = await createLazPerf();
  // laz-perf reads the chunk without bounds: give it slack of zeros past the end.
  const chunkPointer = lazPerf._malloc(chunk.length + 64);
  lazPerf.HEAPU8.fill(0, chunkPointer, chunkPointer + chunk.length + 64);
  lazPerf.HEAPU8.set(chunk, chunkPointer);
  const pointPointer = lazPerf._malloc(length);
  const decoder = new lazPerf.ChunkDecoder();
  const records = new Uint8Array(points * length);
  try {
    decoder.open(Number(format), length, chunkPointer);
    for (let i = 0; i < points; ++i) {
      decoder.getPoint(pointPointer);
      records.set(lazPerf.HEAPU8.subarray(pointPointer, pointPointer + length), i * length);
    }
  } finally {
    decoder.delete();
    lazPerf._free(pointPointer);
    lazPerf._free(chunkPointer);
  }
  fs.writeFileSync(out, records);
  console.log(JSON.stringify({ points }));
}

main().catch((error) => {
  console.error(error.message);
  process.exit(1);
});
