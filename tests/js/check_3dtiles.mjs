// Checks a 3D Tiles 1.1 tileset with independent readers and prints what it found as JSON:
//  - schema: tileset.json against the official 3D Tiles 1.1 JSON Schemas (ajv's 2020 build, every
//    schema of the folder registered under its relative path, as ../shared/schemas/3dtiles/README.md says);
//  - gltf: every content .glb through the Khronos glTF validator (npm gltf-validator);
//  - loaded: the tileset through @loaders.gl/3d-tiles (Tiles3DLoader) and every content through
//    @loaders.gl/gltf, with the EXT_structural_metadata rows it finds;
//  - placement: each GeoJSON footprint vertex against the tile vertices of its building mapped to
//    WGS 84 (glTF y-up -> z-up, node translation, root transform, ECEF -> geodetic by @math.gl/geospatial):
//    the horizontal distance in metres to the nearest one, and whether the footprint's centroid
//    lies in the root's region; its height and roof type as the tile's property table decodes them
//    (@loaders.gl/gltf) beside the GeoJSON's.
// Usage: node tests/js/check_3dtiles.mjs SCHEMA_DIR TILESET_DIR GEOJSON
import fs from 'node:fs';
import path from 'node:path';
import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';
import validator from 'gltf-validator';
import { load, parse } from '@loaders.gl/core';
import { Tiles3DLoader } from '@loaders.gl/3d-tiles';
import { GLTFLoader } from '@loaders.gl/gltf';
import { Ellipsoid } from '@math.gl/geospatial';
import { Matrix4, Vector3 } from '@math.gl/core';

function schemaErrors(schemaDir, tileset) {
  const ajv = new Ajv2020({ strict: false, allErrors: true });
  addFormats(ajv);
  ajv.addFormat('iri-reference', true);  // ajv-formats has no IRI formats; the URI ones would refuse IRIs
  const walk = (dir) => fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? walk(path.join(dir, e.name)) : e.name.endsWith('.json') ? [path.join(dir, e.name)] : []);
  for (const file of walk(schemaDir)) {
    const schema = JSON.parse(fs.readFileSync(file, 'utf8'));
    delete schema.$id;
    ajv.addSchema(schema, path.relative(schemaDir, file).split(path.sep).join('/'));
  }
  const validate = ajv.getSchema('tileset.schema.json');
  const valid = validate(tileset);
  return valid ? [] : validate.errors.slice(0, 20).map((e) => `${e.instancePath} ${e.message}`);
}

function contents(tile, transform, out) {
  const own = tile.transform ? transform.clone().multiplyRight(tile.transform) : transform;
  if (tile.content) out.push({ uri: tile.content.uri, transform: own, region: tile.boundingVolume.region });
  for (const child of tile.children || []) contents(child, own, out);
  return out;
}

// The world (ECEF) position of every vertex of each building node of a glTF JSON + binary chunk.
function buildingVertices(gltf, transform) {
  const yUpToZUp = new Matrix4([1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1]);
  const bin = gltf.buffers[0];
  const accessor = (index) => {
    const a = gltf.json.accessors[index];
    const view = gltf.json.bufferViews[a.bufferView];
    const start = bin.byteOffset + (view.byteOffset || 0) + (a.byteOffset || 0);
    return new Float32Array(bin.arrayBuffer.slice(start, start + a.count * 12));
  };
  const byBuilding = new Map();
  const visit = (nodeIndex, parent) => {
    const node = gltf.json.nodes[nodeIndex];
    let local = parent.clone();
    if (node.translation) local = local.multiplyRight(new Matrix4().translate(node.translation));
    if (node.mesh !== undefined) {
      const id = Number(/^building_(\d+)$/.exec(node.name)[1]);
      const list = byBuilding.get(id) || [];
      for (const primitive of gltf.json.meshes[node.mesh].primitives) {
        const p = accessor(primitive.attributes.POSITION);
        for (let i = 0; i < p.length; i += 3) list.push(local.transform([p[i], p[i + 1], p[i + 2]]));
      }
      byBuilding.set(id, list);
    }
    for (const child of node.children || []) visit(child, local);
  };
  const root = transform.clone().multiplyRight(yUpToZUp);
  for (const n of gltf.json.scenes[gltf.json.scene || 0].nodes) visit(n, root);
  return byBuilding;
}

function metresBetween(a, b) {
  const rad = Math.PI / 180, r = 6371008.8;
  const x = (b[0] - a[0]) * rad * Math.cos(((a[1] + b[1]) / 2) * rad), y = (b[1] - a[1]) * rad;
  return Math.hypot(x, y) * r;
}

async function main() {
  const [schemaDir, tilesetDir, geojsonPath] = process.argv.slice(2);
  if (!schemaDir || !tilesetDir || !geojsonPath) throw new Error('usage: check_3dtiles.mjs SCHEMA_DIR TILESET_DIR GEOJSON');
  const tilesetPath = path.join(tilesetDir, 'tileset.json');
  const tileset = JSON.parse(fs.readFileSync(tilesetPath, 'utf8'));
  const result = { schema_errors: schemaErrors(schemaDir, tileset), gltf: [], loaded: {}, placement: [] };

  const bytes = fs.readFileSync(tilesetPath);
  const loaded = await parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length), Tiles3DLoader,
                             { '3d-tiles': { loadGLTF: false } }, { url: 'file://' + path.resolve(tilesetPath) });
  result.loaded.tileset_type = loaded.type;
  result.loaded.root_refine = loaded.root.refine;
  result.loaded.root_children = (loaded.root.children || []).length;

  const list = contents(tileset.root, new Matrix4(), []);
  const vertices = new Map();
  const rows = new Map();  // "<content uri>#<building id>" -> decoded EXT_structural_metadata values
  result.loaded.contents = 0;
  result.loaded.property_rows = 0;
  for (const c of list) {
    const file = path.join(tilesetDir, c.uri);
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes);
    result.gltf.push({ uri: c.uri, errors: report.issues.numErrors, warnings: report.issues.numWarnings,
                       messages: report.issues.messages.filter((m) => m.severity === 0).slice(0, 5).map((m) => `${m.code} ${m.pointer} ${m.message}`) });
    const gltf = await load(bytes.buffer, GLTFLoader, { gltf: { postProcess: false } });
    result.loaded.contents += 1;
    const tables = gltf.json.extensions && gltf.json.extensions.EXT_structural_metadata
      ? gltf.json.extensions.EXT_structural_metadata.propertyTables : [];
    result.loaded.property_rows += tables.reduce((sum, t) => sum + t.count, 0);
    for (const table of tables) {
      const p = table.properties;
      for (let row = 0; row < table.count; ++row)
        rows.set(`${c.uri}#${Number(p.building_id.data[row])}`, { height: p.height.data[row], roof_type: p.roof_type.data[row] });
    }
    if (c.uri.endsWith('_lod12.glb'))
      for (const [id, list2] of buildingVertices(gltf, c.transform)) vertices.set(id, list2.map((v) => {
        const g = Ellipsoid.WGS84.cartesianToCartographic(v, new Vector3());
        return [g[0], g[1], g[2]];
      }));
  }

  const region = tileset.root.boundingVolume.region;
  const geojson = JSON.parse(fs.readFileSync(geojsonPath, 'utf8'));
  for (const feature of geojson.features) {
    const id = feature.properties.building_id;
    const polygons = feature.geometry.type === 'Polygon' ? [feature.geometry.coordinates] : feature.geometry.coordinates;
    const mine = vertices.get(id) || [];
    let worst = 0;
    for (const polygon of polygons) for (const ring of polygon) for (const p of ring) {
      let nearest = Infinity;
      for (const v of mine) nearest = Math.min(nearest, metresBetween(p, v));
      worst = Math.max(worst, nearest);
    }
    const lat = feature.properties.centroid_lat * Math.PI / 180, lon = feature.properties.centroid_lon * Math.PI / 180;
    const lod12 = list.find((c) => c.uri.endsWith('_lod12.glb') && rows.has(`${c.uri}#${id}`));
    const row = lod12 ? rows.get(`${lod12.uri}#${id}`) : null;
    result.placement.push({ building_id: id, vertices: mine.length, worst_footprint_vertex_m: worst,
                            metadata_height: row ? row.height : null, geojson_height: feature.properties.height,
                            metadata_roof_type: row ? row.roof_type : null, geojson_roof_type: feature.properties.roof_type,
                            centroid_in_root_region: lon >= region[0] && lon <= region[2] && lat >= region[1] && lat <= region[3] });
  }
  process.stdout.write(JSON.stringify(result) + '\n');
}

main().catch((error) => {
  process.stderr.write(`${error.stack || error.message}\n`);
  process.exitCode = 2;
});
