// Reads a LAS file with the npm package `copc` (an independent LAS 1.2/1.4 parser) and prints, as
// JSON on stdout, what it finds: header, VLRs, WKT, Classification Lookup, Extra Bytes descriptors,
// per-dimension statistics over all points and the values of the first points.
// Usage: node tests/js/check_las_copc.mjs FILE [MAX_POINTS]   (MAX_POINTS default 1000)
import fs from 'node:fs';
import copc from 'copc';

const { Las } = copc;

function text(bytes) {
  const end = bytes.indexOf(0);
  return Buffer.from(end < 0 ? bytes : bytes.subarray(0, end)).toString('latin1');
}

async function main() {
  const [file, maxArgument] = process.argv.slice(2);
  if (!file) throw new Error('usage: check_las_copc.mjs FILE [MAX_POINTS]');
  const maxPoints = maxArgument === undefined ? 1000 : Number(maxArgument);
  const bytes = new Uint8Array(fs.readFileSync(file));
  const get = async (begin, end) => bytes.subarray(begin, end);

  const header = Las.Header.parse(bytes.subarray(0, 375));
  const vlrs = await Las.Vlr.walk(get, header);
  const payload = async (vlr) => (vlr ? await Las.Vlr.fetch(get, vlr) : undefined);

  const wkt = await payload(Las.Vlr.find(vlrs, 'LASF_Projection', 2112));
  const lookup = await payload(Las.Vlr.find(vlrs, 'LASF_Spec', 0));
  const classificationLookup = [];
  if (lookup) {
    for (let at = 0; at + 16 <= lookup.length; at += 16) {
      const description = text(lookup.subarray(at + 1, at + 16));
      if (description) classificationLookup.push({ code: lookup[at], description });
    }
  }
  const extraBytesVlr = await payload(Las.Vlr.find(vlrs, 'LASF_Spec', 4));
  const extraBytes = extraBytesVlr ? Las.ExtraBytes.parse(extraBytesVlr) : [];

  const start = header.pointDataOffset;
  const end = start + header.pointCount * header.pointDataRecordLength;
  const view = Las.View.create(bytes.subarray(start, end), header, extraBytes);
  const dimensions = Object.keys(view.dimensions);
  const getters = Object.fromEntries(dimensions.map((name) => [name, view.getter(name)]));
  const stats = {};
  const points = {};
  for (const name of dimensions) {
    let min = Infinity;
    let max = -Infinity;
    const get = getters[name];
    const first = [];
    for (let i = 0; i < view.pointCount; ++i) {
      const value = get(i);
      if (value < min) min = value;
      if (value > max) max = value;
      if (i < maxPoints) first.push(value);
    }
    stats[name] = { min, max };
    points[name] = first;
  }
  const classCounts = {};
  if (getters.Classification) {
    for (let i = 0; i < view.pointCount; ++i) {
      const code = getters.Classification(i);
      classCounts[code] = (classCounts[code] ?? 0) + 1;
    }
  }

  const result = {
    header,
    vlrs: vlrs.map(({ userId, recordId, description, contentLength, isExtended }) => ({
      userId, recordId, description, contentLength, isExtended,
    })),
    wkt: wkt ? text(wkt) : null,
    classificationLookup,
    extraBytes,
    pointCount: view.pointCount,
    dimensions,
    stats,
    classCounts,
    points,
  };
  process.stdout.write(JSON.stringify(result) + '\n');
}

main().catch((error) => {
  process.stderr.write(`check_las_copc: ${error.message}\n`);
  process.exit(1);
});
