#!/usr/bin/env bash
# Lists the tests that did not really run in a ctest run, one per line, and exits 1 when there are
# any (0 when none). Reads ctest's console output and its Testing/Temporary/LastTest.log, so it
# catches ctest's own skips (SKIP_RETURN_CODE, SKIP_REGULAR_EXPRESSION), tests that were not run or
# disabled, and GoogleTest cases that called GTEST_SKIP inside a test ctest counted as passed.
# Usage: .ci/skipped-tests.sh CTEST_OUTPUT LAST_TEST_LOG
set -euo pipefail
output=$1
last_test_log=$2
[[ -f "$output" ]] || { echo "skipped-tests: no ctest output at $output" >&2; exit 2; }
[[ -f "$last_test_log" ]] || { echo "skipped-tests: no ctest log at $last_test_log" >&2; exit 2; }
grep -q 'tests passed, [0-9]* tests\{0,1\} failed out of' "$output" ||
  { echo "skipped-tests: $output holds no ctest summary line" >&2; exit 2; }

ctest_skips() {
  { grep -E '\*\*\*(Skipped|Not Run|Disabled)' "$output" || true; } |
    sed -E 's/^ *[0-9]+\/[0-9]+ Test +#[0-9]+: ([^ ]+).*/\1 (ctest)/'
}
gtest_skips() {
  { grep -E '^\[  SKIPPED \] [A-Za-z_].* \([0-9]+ ms\)$' "$last_test_log" || true; } |
    sed -E 's/^\[  SKIPPED \] (.*) \([0-9]+ ms\)$/\1 (GTEST_SKIP)/'
}
found=$({ ctest_skips; gtest_skips; } | sort -u)
[[ -z "$found" ]] && exit 0
printf '%s\n' "$found"
exit 1
