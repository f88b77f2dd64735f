// Validates a CityJSON file against a JSON Schema (the official CityJSON 2.0 schema in
// ../shared/schemas/cityjson/) with npm ajv v8 + ajv-formats, as the schema's README prescribes
// (strict: false). Prints {"valid": bool, "errors": [...]} as JSON; exit code 0 when valid, 1 when
// not, 2 on a usage or read error.
// Usage: node tests/js/validate_cityjson.mjs SCHEMA FILE
import fs from 'node:fs';
import Ajv from 'ajv';
import addFormats from 'ajv-formats';

function main() {
  const [schemaPath, filePath] = process.argv.slice(2);
  if (!schemaPath || !filePath) throw new Error('usage: validate_cityjson.mjs SCHEMA FILE');
  const schema = JSON.parse(fs.readFileSync(schemaPath, 'utf8'));
  const document = JSON.parse(fs.readFileSync(filePath, 'utf8'));
  // validateSchema and code optimisation off: they cost seconds on this schema and change no result.
  const ajv = new Ajv({ strict: false, allErrors: true, validateSchema: false, code: { optimize: false } });
  addFormats(ajv);
  const validate = ajv.compile(schema);
  const valid = validate(document);
  const errors = (validate.errors || []).slice(0, 20).map((e) => `${e.instancePath} ${e.message}`);
  process.stdout.write(JSON.stringify({ valid, errors }) + '\n');
  process.exitCode = valid ? 0 : 1;
}

try {
  main();
} catch (error) {
  process.stderr.write(`${error.message}\n`);
  process.exitCode = 2;
}
