// Validate a glTF / GLB file with the Khronos glTF-Validator (npm `gltf-validator`).
//
// Usage: node validate_gltf.mjs FILE.glb   (or --probe: exit 0 if the validator loads)
// The module is found through NODE_PATH-style resolution from GLTF_VALIDATOR_DIR (the
// folder that holds node_modules/, e.g. the --prefix given to npm install) when set,
// else from the usual node resolution.
//
// Prints the validator's report as JSON. Exit status: 0 with no errors, 1 with errors
// (warnings are counted in the report, issues.numWarnings, and judged by the caller),
// 2 when the file could not be read or validated at all.
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";

const file = process.argv[2];
if (!file) {
  console.error("usage: node validate_gltf.mjs FILE.glb");
  process.exit(2);
}
const base = process.env.GLTF_VALIDATOR_DIR
  ? path.join(path.resolve(process.env.GLTF_VALIDATOR_DIR), "package.json")
  : import.meta.url;
const require = createRequire(base);
let validator;
try {
  validator = require("gltf-validator");
} catch (e) {
  console.error(`cannot load gltf-validator: ${e.message}`);
  process.exit(2);
}

if (file === "--probe") process.exit(0);

try {
  const full = path.resolve(file);
  const data = new Uint8Array(fs.readFileSync(full));
  const report = await validator.validateBytes(data, {
    uri: path.basename(full),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(path.dirname(full), decodeURIComponent(uri)), (err, d) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(d)));
      }),
  });
  console.log(JSON.stringify(report, null, 1));
  process.exit(report.issues.numErrors > 0 ? 1 : 0);
} catch (e) {
  console.error(`validation failed: ${e}`);
  process.exit(2);
}
