#!/usr/bin/env bash
# README command 2: install what is missing, build everything, and run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
# The Khronos glTF validator checks the generated hero; without npm that one test is skipped.
bash tools/herogen/install-validator.sh build || echo "test: glTF validator unavailable; its test will be skipped"
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
