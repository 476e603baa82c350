#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan + coverage) in build-fuzz/ and runs
# each for FUZZ_SECONDS (default 60) from its seeds: the committed corpus (tests/fuzz/corpus/), or
# for fuzz_assimp_import seeds written at run time by make_assimp_seeds.py from Debian's
# assimp-testmodels, with each format's dictionary (tests/fuzz/dict/). New inputs go to a scratch
# corpus under build-fuzz/, never into the repository. Exits non-zero on any crash, leak, timeout
# or out-of-memory; the failing input is kept as build-fuzz/artifacts/<target>-*.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${FUZZ_SECONDS:-60}"
targets=(fuzz_model_reader fuzz_gltf_import fuzz_assimp_import)
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DWALKER_FUZZ=ON -DWALKER_BUILD_TESTS=OFF -DWALKER_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j"${JOBS:-$(nproc)}" --target "${targets[@]}"
mkdir -p build-fuzz/artifacts
python3 tests/fuzz/make_assimp_seeds.py /usr/share/assimp/models build-fuzz/seeds/fuzz_assimp_import
status=0
for target in "${targets[@]}"; do
  work="build-fuzz/corpus/$target"
  mkdir -p "$work"
  seeds="tests/fuzz/corpus/$target"
  extra=()
  case "$target" in
    fuzz_assimp_import) seeds="build-fuzz/seeds/$target" ;;
  esac
  # Deep and long structures need room: 256 KiB inputs for the importers.
  case "$target" in
    fuzz_gltf_import | fuzz_assimp_import)
      extra=(-max_len=262144 -dict="tests/fuzz/dict/$target.dict") ;;
  esac
  echo "== $target for ${seconds}s"
  # Leaks inside Assimp itself (its parsers' partial scenes) are suppressed as in the CI's run.
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp" \
    "build-fuzz/bin/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    "${extra[@]}" -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$target-" \
    "$work" "$seeds" 2>"build-fuzz/$target.log"; then
    status=1
    tail -n 60 "build-fuzz/$target.log"
  fi
  # libFuzzer's final stats: executions run, speed, peak memory.
  grep -E '^(stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb|#[0-9]+\s+DONE)' \
    "build-fuzz/$target.log" || true
done
exit "$status"
