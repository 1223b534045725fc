#!/usr/bin/env node
// Validates .glb/.gltf files with the Khronos glTF Validator (the npm package pinned in package.json).
//
//   node tools/gltf-validator/validate.js FILE_OR_DIR...
//
// A directory stands for every .glb/.gltf directly in it. Exits 1 when any file has an error or a
// warning, or when no file was given; 2 when a file cannot be read or parsed. Infos and hints are
// listed but do not fail: they describe what the validator could not check (a vendor extension),
// not a defect of the file.
'use strict';

const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('gltf-validator is not installed: run tools/setup-debian.sh (npm ci in tools/gltf-validator)');
  process.exit(2);
}

function collect(args) {
  const files = [];
  for (const a of args) {
    let st;
    try {
      st = fs.statSync(a);
    } catch (e) {
      console.error(`${a}: cannot read (${e.code})`);
      process.exit(2);
    }
    if (st.isDirectory()) {
      for (const f of fs.readdirSync(a).sort()) {
        if (/\.(glb|gltf)$/.test(f)) files.push(path.join(a, f));
      }
    } else {
      files.push(a);
    }
  }
  return files;
}

const kSeverity = ['error', 'warning', 'info', 'hint'];

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const dir = path.dirname(file);
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // 0: no limit
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(dir, decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const issues = report.issues;
  const failing = issues.numErrors + issues.numWarnings;
  console.log(`${failing === 0 ? 'ok  ' : 'FAIL'} ${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const m of issues.messages) {
    console.log(`     ${kSeverity[m.severity] || m.severity} ${m.code} at ${m.pointer || '(file)'}: ${m.message}`);
  }
  return failing === 0;
}

async function main() {
  const files = collect(process.argv.slice(2));
  if (files.length === 0) {
    console.error('no .glb or .gltf file to validate');
    process.exit(1);
  }
  let ok = true;
  for (const f of files) {
    try {
      ok = (await validate(f)) && ok;
    } catch (e) {
      console.error(`${f}: the validator could not read it: ${e}`);
      process.exit(2);
    }
  }
  process.exit(ok ? 0 : 1);
}

main();
