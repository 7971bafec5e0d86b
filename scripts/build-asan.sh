#!/usr/bin/env bash
# Configures and builds the checked tree, build-asan/: clang-14 with AddressSanitizer,
# UndefinedBehaviorSanitizer and libFuzzer's coverage, holding both the test suite and the fuzz
# targets, so that CI compiles illum twice (here and build/), not three times.
# -O1 and line tables only: the sanitizers' usual settings, quicker to compile than -O2 -g, and
# enough for a report's stack to name file and line.
#   scripts/build-asan.sh [TARGET...]      (default: everything)
set -euo pipefail
cd "$(dirname "$0")/.."
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DILLUM_SANITIZE=ON -DILLUM_FUZZ=ON -DILLUM_BENCH=OFF > /dev/null
cmake --build build-asan -j "$(nproc)" "${targets[@]}"
