#!/usr/bin/env bash
# Validates the generated hero with the Khronos glTF validator (npm package gltf-validator).
# Skips (77) when the validator is not installed: tools/herogen/install-validator.sh BUILD_DIR
# puts it under BUILD_DIR/tools-node. Fails on any validator error; prints warnings and infos.
set -euo pipefail

build_dir=$(dirname "$BIN")
validator="$build_dir/tools-node/node_modules/gltf-validator"
if ! command -v node >/dev/null 2>&1; then
  echo "skipped: node is not installed"
  exit 77
fi
if [[ ! -f "$validator/package.json" ]]; then
  echo "skipped: gltf-validator not found in $build_dir/tools-node (run tools/herogen/install-validator.sh $build_dir)"
  exit 77
fi

rm -rf "$WORK" && mkdir -p "$WORK"
"$BIN/herogen" -o "$WORK/hero.glb"

VALIDATOR="$validator" node - "$WORK/hero.glb" <<'JS'
const fs = require('fs');
const validator = require(process.env.VALIDATOR);
const file = process.argv[2];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {maxIssues: 1000})
  .then((report) => {
    const issues = report.issues;
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
                `${issues.numInfos} infos, ${issues.numHints} hints`);
    for (const m of issues.messages) {
      if (m.severity <= 2) console.log(`  [${m.severity}] ${m.code} ${m.pointer || ''}: ${m.message}`);
    }
    process.exit(issues.numErrors === 0 ? 0 : 1);
  })
  .catch((e) => { console.error(`${file}: validator failed: ${e}`); process.exit(1); });
JS
