// Runs the Khronos glTF-Validator (npm package gltf-validator) over .gltf/.glb files; prints one line per
// file (errors, warnings) and the first messages of any file with errors; exits 1 if any file has errors.
//   node scripts/validate-gltf.mjs MODULE_DIR FILE...
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [moduleDir, ...files] = process.argv.slice(2);
const validator = (await import(pathToFileURL(path.join(moduleDir, 'gltf-validator', 'index.js')).href)).default;
let failed = 0;
for (const file of files) {
    const bytes = new Uint8Array(await readFile(file));
    const report = await validator.validateBytes(bytes, {
        uri: path.basename(file),
        externalResourceFunction: (uri) =>
            readFile(path.join(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
    const { numErrors, numWarnings } = report.issues;
    console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings`);
    if (numErrors > 0) {
        failed++;
        for (const m of report.issues.messages.filter((m) => m.severity === 0).slice(0, 5))
            console.log(`  ${m.code} ${m.pointer ?? ''}: ${m.message}`);
    }
}
process.exit(failed > 0 ? 1 : 0);
