// Runs the Khronos glTF validator (pinned in package-lock.json) on every .glb and .gltf file in the
// folders or files given, and fails unless each has zero errors, zero warnings and zero hints, and its
// only infos are the two EXT_mesh_gpu_instancing causes: UNSUPPORTED_EXTENSION for that extension
// (the validator does not check it) and UNUSED_OBJECT for accessors that extension references.
//
// Usage: node validate.mjs [--expect-invalid] PATH...
//   --expect-invalid  the opposite check, for a deliberately broken file: every file must have errors.
// Exit 0 when every file passes, 1 otherwise (also when no file was found).
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { basename, join } from 'node:path';
import { validateBytes } from 'gltf-validator';

const kInstancing = 'EXT_mesh_gpu_instancing';
const kSeverity = ['error', 'warning', 'info', 'hint'];

function filesIn(paths) {
  const files = [];
  for (const p of paths) {
    if (statSync(p).isDirectory()) {
      for (const name of readdirSync(p).sort()) {
        const full = join(p, name);
        if (statSync(full).isFile() && /\.(glb|gltf)$/.test(name)) files.push(full);
      }
    } else {
      files.push(p);
    }
  }
  return files;
}

// The JSON document of a .gltf or the JSON chunk of a .glb.
function gltfJson(bytes, file) {
  if (file.endsWith('.glb')) {
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const length = view.getUint32(12, true);
    if (view.getUint32(16, true) !== 0x4e4f534a) throw new Error('first GLB chunk is not JSON');
    return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
  }
  return JSON.parse(new TextDecoder().decode(bytes));
}

function instancingAccessors(json) {
  const used = new Set();
  for (const node of json.nodes ?? []) {
    const attributes = node.extensions?.[kInstancing]?.attributes ?? {};
    for (const index of Object.values(attributes)) used.add(`/accessors/${index}`);
  }
  return used;
}

function allowed(message, instanced) {
  if (message.severity !== 2) return false;
  if (message.code === 'UNSUPPORTED_EXTENSION') return message.message.includes(kInstancing);
  if (message.code === 'UNUSED_OBJECT') return instanced.has(message.pointer);
  return false;
}

async function main() {
  const args = process.argv.slice(2);
  const expectInvalid = args[0] === '--expect-invalid';
  const paths = expectInvalid ? args.slice(1) : args;
  const files = filesIn(paths);
  if (files.length === 0) {
    console.log(`FAIL: no .glb or .gltf files in ${paths.join(' ')}`);
    return 1;
  }
  let failures = 0;
  for (const file of files) {
    const bytes = new Uint8Array(readFileSync(file));
    const report = await validateBytes(bytes, {
      uri: basename(file),
      maxIssues: 0,
      externalResourceFunction: (uri) => Promise.reject(new Error(`unexpected external resource ${uri}`)),
    });
    const issues = report.issues;
    const counts = `${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ` +
                   `${issues.numHints} hints`;
    if (expectInvalid) {
      if (issues.numErrors > 0) {
        console.log(`ok   ${file}: rejected as expected (${counts}; first error: ${issues.messages.find((m) => m.severity === 0).code})`);
      } else {
        console.log(`FAIL ${file}: a broken file passed the validator (${counts})`);
        failures++;
      }
      continue;
    }
    const instanced = instancingAccessors(gltfJson(bytes, file));
    const bad = issues.messages.filter((m) => !allowed(m, instanced));
    const infos = {};
    for (const m of issues.messages) if (m.severity === 2) infos[m.code] = (infos[m.code] ?? 0) + 1;
    const infoText = Object.entries(infos).map(([code, n]) => `${code} x${n}`).join(', ');
    if (bad.length === 0) {
      console.log(`ok   ${file}: ${counts}${infoText ? ` (${infoText})` : ''}`);
    } else {
      failures++;
      console.log(`FAIL ${file}: ${counts}`);
      for (const m of bad.slice(0, 20))
        console.log(`  ${kSeverity[m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
      if (bad.length > 20) console.log(`  ... and ${bad.length - 20} more`);
    }
  }
  console.log(`${files.length - failures}/${files.length} files passed`);
  return failures === 0 ? 0 : 1;
}

main().then((code) => process.exit(code), (error) => {
  console.log(`FAIL: ${error.stack ?? error}`);
  process.exit(1);
});
