#!/usr/bin/env bash
# Issue 11's before/after table: bench/peers of two checkouts, one after the other, every scene
# and thread count twice, so that a change is read against its base in the same minute.
# usage: scripts/peers-pairs.sh BEFORE_CHECKOUT AFTER_CHECKOUT OUT
# Each checkout needs build/bench/peers/illum_peers (cmake --build build --target illum_peers),
# and runs its own bench/scenes (illum_peers reads only scenes under its checkout).
set -euo pipefail
before="$1" after="$2" out="$3"
mkdir -p "$out"
for scene in bunny sphere-1k sphere-100k sphere-1m; do
    for threads in 1 2; do
        for run in 1 2; do
            for side in before after; do
                dir=$([[ $side == before ]] && echo "$before" || echo "$after")
                file="$out/$scene.t$threads.$side.$run.txt"
                uptime > "$file"
                (cd "$dir" && ./build/bench/peers/illum_peers "bench/scenes/peers-$scene.json" \
                    --threads "$threads" --frames 5 --warmup 2) >> "$file" 2>&1
            done
        done
    done
done
grep -H "illum/peer" "$out"/*.txt | sed 's/  */ /g'
