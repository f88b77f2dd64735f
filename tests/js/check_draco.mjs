// Decodes a Draco file with the npm package `draco3d` (Google's own decoder compiled to WASM,
// independent of the Debian libdraco that aerial_lift encodes with) and prints, as JSON on stdout,
// what it finds: geometry type, point and face counts, the geometry metadata, every attribute
// (type, data type, components, unique id, its metadata, its values for the first points) and,
// for a mesh, every face. Metadata entries carry no type in Draco, so each is printed read as an
// int, a double and a string (a read of the wrong size gives 0; bytes that are no text, null).
// Usage: node tests/js/check_draco.mjs FILE [MAX_POINTS]   (MAX_POINTS default: all)
import fs from 'node:fs';
import draco3d from 'draco3d';

const ATTRIBUTE_TYPES = ['POSITION', 'NORMAL', 'COLOR', 'TEX_COORD', 'GENERIC'];
const DATA_TYPES = ['DT_INT8', 'DT_UINT8', 'DT_INT16', 'DT_UINT16', 'DT_INT32', 'DT_UINT32',
  'DT_INT64', 'DT_UINT64', 'DT_FLOAT32', 'DT_FLOAT64', 'DT_BOOL'];

function metadataEntries(module, querier, metadata) {
  const entries = {};
  if (!metadata || metadata.ptr === 0) return entries;
  const count = querier.NumEntries(metadata);
  for (let i = 0; i < count; ++i) {
    const name = querier.GetEntryName(metadata, i);
    const text = querier.GetStringEntry(metadata, name);
    entries[name] = {
      int: querier.GetIntEntry(metadata, name),
      double: querier.GetDoubleEntry(metadata, name),
      string: text.isWellFormed() ? text : null,
    };
  }
  return entries;
}

// The attribute's values (float32 or uint32) for the first `shownPoints` points.
function attributeValues(module, decoder, geometry, attribute, shownPoints) {
  const components = attribute.num_components();
  const numValues = geometry.num_points() * components;
  const isFloat = [module.DT_FLOAT32, module.DT_FLOAT64].includes(attribute.data_type());
  const byteLength = numValues * 4;
  const pointer = module._malloc(byteLength);
  const ok = decoder.GetAttributeDataArrayForAllPoints(geometry, attribute,
    isFloat ? module.DT_FLOAT32 : module.DT_UINT32, byteLength, pointer);
  const heap = isFloat ? module.HEAPF32 : module.HEAPU32;
  const first = pointer / 4;
  const values = ok ? Array.from(heap.subarray(first, first + shownPoints * components)) : null;
  module._free(pointer);
  if (!values) throw new Error(`cannot read the values of attribute ${attribute.unique_id()}`);
  const points = [];
  for (let p = 0; p < shownPoints; ++p) {
    points.push(values.slice(p * components, (p + 1) * components));
  }
  return points;
}

async function main() {
  const [file, maxArgument] = process.argv.slice(2);
  if (!file) throw new Error('usage: check_draco.mjs FILE [MAX_POINTS]');
  const module = await draco3d.createDecoderModule({});
  const bytes = new Int8Array(fs.readFileSync(file));
  const buffer = new module.DecoderBuffer();
  buffer.Init(bytes, bytes.length);
  const decoder = new module.Decoder();
  const type = decoder.GetEncodedGeometryType(buffer);
  let geometry;
  let status;
  if (type === module.TRIANGULAR_MESH) {
    geometry = new module.Mesh();
    status = decoder.DecodeBufferToMesh(buffer, geometry);
  } else if (type === module.POINT_CLOUD) {
    geometry = new module.PointCloud();
    status = decoder.DecodeBufferToPointCloud(buffer, geometry);
  } else {
    throw new Error(`${file}: not a Draco point cloud or mesh`);
  }
  if (!status.ok()) throw new Error(`${file}: ${status.error_msg()}`);

  const numPoints = geometry.num_points();
  const shownPoints =
    maxArgument === undefined ? numPoints : Math.min(numPoints, Number(maxArgument));
  const querier = new module.MetadataQuerier();
  const attributes = [];
  for (let id = 0; id < geometry.num_attributes(); ++id) {
    const attribute = decoder.GetAttribute(geometry, id);
    attributes.push({
      id,
      uniqueId: attribute.unique_id(),
      type: ATTRIBUTE_TYPES[attribute.attribute_type()] ?? String(attribute.attribute_type()),
      dataType: DATA_TYPES[attribute.data_type() - 1] ?? String(attribute.data_type()),
      numComponents: attribute.num_components(),
      normalized: attribute.normalized(),
      metadata: metadataEntries(module, querier, decoder.GetAttributeMetadata(geometry, id)),
      values: attributeValues(module, decoder, geometry, attribute, shownPoints),
    });
  }
  const result = {
    geometryType: type === module.TRIANGULAR_MESH ? 'mesh' : 'point_cloud',
    numPoints,
    numFaces: type === module.TRIANGULAR_MESH ? geometry.num_faces() : 0,
    metadata: metadataEntries(module, querier, decoder.GetMetadata(geometry)),
    attributes,
    faces: [],
  };
  if (type === module.TRIANGULAR_MESH) {
    const face = new module.DracoInt32Array();
    for (let f = 0; f < geometry.num_faces(); ++f) {
      decoder.GetFaceFromMesh(geometry, f, face);
      result.faces.push([face.GetValue(0), face.GetValue(1), face.GetValue(2)]);
    }
    module.destroy(face);
  }
  process.stdout.write(JSON.stringify(result) + '\n');
}

main().catch((error) => {
  process.stderr.write(`check_draco: ${error.message}\n`);
  process.exit(1);
});
