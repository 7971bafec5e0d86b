#!/usr/bin/env bash
# The README's second command: install what is missing, build, run the whole test suite (CTest);
# then the same suite under AddressSanitizer + UndefinedBehaviorSanitizer, and a short run of
# each fuzz target from the same tree (build-asan/, clang: scripts/build-asan.sh).
#   ILLUM_QUICK=1 scripts/test.sh    only the first part: the Release build and its tests
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure --no-tests=error -j "$(nproc)"
[ -z "${ILLUM_QUICK:-}" ] || exit 0

# The sanitizers make a bug that would only sometimes crash fail every time: out-of-bounds
# access, use after free, leaks, signed overflow, a NaN cast to an integer. The suite runs as one
# process per core, each a shard of the tests: a process per test, as ctest runs them, costs a
# fifth of a second of sanitizer start-up each, over a minute in all. Suites named *Statistics
# (Monte Carlo estimates that need many samples to be judged) run in Release only: each code
# path they take is also taken by a cheap test that runs here.
scripts/build-asan.sh
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1
shards="$(nproc)"
pids=()
for ((i = 0; i < shards; ++i)); do
    (cd build-asan/tests && GTEST_TOTAL_SHARDS="$shards" GTEST_SHARD_INDEX="$i" \
        timeout 1500 ./illum_tests --gtest_brief=1 --gtest_filter='-*Statistics.*' \
        > "shard-$i.log" 2>&1) &
    pids+=("$!")
done
failed=0
for ((i = 0; i < shards; ++i)); do
    wait "${pids[$i]}" || { failed=1; cat "build-asan/tests/shard-$i.log"; }
done
tail -n 1 build-asan/tests/shard-*.log
((failed == 0)) || { echo "the sanitizer suite failed"; exit 1; }
ctest --test-dir build-asan --output-on-failure --no-tests=error -j "$(nproc)" -R '^(FuzzRegressions|IsaSymbols)[.]'

scripts/fuzz.sh "${ILLUM_FUZZ_SECONDS:-15}"
