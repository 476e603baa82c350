#!/usr/bin/env bash
# Installs the Khronos glTF validator (npm package gltf-validator) into BUILD/tools-node, where
# tests/cli/herogen_validate.sh looks for it. Optional: without node/npm the check is skipped.
# Usage: tools/herogen/install-validator.sh [BUILD_DIR]   (default: build)
set -euo pipefail

build_dir=${1:-build}
prefix="$build_dir/tools-node"

if ! command -v npm >/dev/null 2>&1; then
  echo "install-validator: npm not found; the glTF validation test will be skipped" >&2
  exit 1
fi
if [[ -f "$prefix/node_modules/gltf-validator/package.json" ]]; then
  exit 0
fi
mkdir -p "$prefix"
npm install --prefix "$prefix" --no-audit --no-fund --silent gltf-validator
