#!/usr/bin/env bash
# .ci/skipped-tests.sh, which fails the fresh-machine check when a test is skipped, on real ctest
# runs: one where everything runs, then one with each kind of skip it must report.
set -euo pipefail
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }
detect() { bash "$SRC/.ci/skipped-tests.sh" "$1/out.txt" "$1/Testing/Temporary/LastTest.log"; }

mkdir -p "$WORK/clean" "$WORK/skips"
cat >"$WORK/clean/CTestTestfile.cmake" <<'CT'
add_test(runs_fine "true")
add_test(prints_passed "bash" "-c" "echo '[  PASSED  ] 1 test.'")
CT
cat >"$WORK/skips/CTestTestfile.cmake" <<'CT'
add_test(runs_fine "true")
add_test(exit_77 "bash" "-c" "exit 77")
set_tests_properties(exit_77 PROPERTIES SKIP_RETURN_CODE 77)
add_test(gtest_counted_as_skip "bash" "-c" "echo '[  SKIPPED ] Suite.CountedCase (0 ms)'")
set_tests_properties(gtest_counted_as_skip PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
add_test(gtest_counted_as_pass "bash" "-c" "echo '[  SKIPPED ] Suite.HiddenCase (3 ms)'")
add_test(disabled_one "true")
set_tests_properties(disabled_one PROPERTIES DISABLED TRUE)
CT
for dir in clean skips; do (cd "$WORK/$dir" && ctest >out.txt 2>&1 || true); done

listed=$(detect "$WORK/clean") || fail "a run with no skips was reported: $listed"
[[ -z "$listed" ]] || fail "a run with no skips printed: $listed"

if listed=$(detect "$WORK/skips"); then fail "a run with skips passed the check"; fi
for name in "exit_77 (ctest)" "gtest_counted_as_skip (ctest)" "Suite.CountedCase (GTEST_SKIP)" \
  "Suite.HiddenCase (GTEST_SKIP)" "disabled_one (ctest)"; do
  grep -qxF "$name" <<<"$listed" || fail "'$name' was not reported; got: $listed"
done
grep -q runs_fine <<<"$listed" && fail "a test that ran was reported as skipped"

# Missing or truncated input is an error (exit 2), never a silent pass.
set +e
bash "$SRC/.ci/skipped-tests.sh" "$WORK/none.txt" "$WORK/none.log" 2>/dev/null
[[ $? -eq 2 ]] || fail "missing logs did not give exit code 2"
: >"$WORK/empty.txt"
bash "$SRC/.ci/skipped-tests.sh" "$WORK/empty.txt" "$WORK/clean/Testing/Temporary/LastTest.log" 2>/dev/null
[[ $? -eq 2 ]] || fail "ctest output without a summary did not give exit code 2"
set -e
echo "skip detection: 5 kinds reported, clean run passes"
