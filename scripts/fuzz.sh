#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-asan/ and runs each for SECONDS
# (default 15: CI's smoke run), two at a time, from the seed corpora. Fails if any target finds
# a crash; the crashing input is then in build-asan/artifacts/TARGET/ (docs/robustness.md says
# how to keep it as a regression input).
#   scripts/fuzz.sh [SECONDS] [TARGET...]      TARGET: scene obj mtl render ply image gltf (default: all)
#   FUZZ_FLAGS="-runs=1000000" scripts/fuzz.sh 1800   more libFuzzer flags (here: stop at 1M)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-15}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene obj mtl render ply image gltf)

scripts/deps.sh
scripts/build-asan.sh "${targets[@]/%/_fuzz}"

# Seeds by kind: assimp's OBJ folder mixes OBJ, MTL and JPEG files, so each target gets a copy
# of the ones it reads; its invalid/ folder is broken models of many formats, all fair as OBJ.
assimp=/usr/share/assimp/models
mkdir -p build-asan/seeds/obj build-asan/seeds/mtl build-asan/seeds/ply build-asan/seeds/gltf
cp -f "$assimp"/OBJ/*.obj "$assimp"/invalid/* scenes/models/*.obj build-asan/seeds/obj/
cp -f "$assimp"/OBJ/*.mtl fuzz/seeds/mtl/*.mtl build-asan/seeds/mtl/
# PLY: assimp's models but the two large ones (0.9 and 2 MB, beyond -max_len), and illum's own.
find "$assimp"/PLY -name '*.ply' -size -128k -exec cp -f {} build-asan/seeds/ply/ \;
cp -f "$assimp"/invalid/empty.ply fuzz/seeds/ply/*.ply build-asan/seeds/ply/
# Images: assimp's small PNG and JPEG textures.
mkdir -p build-asan/seeds/image
find "$assimp" \( -iname '*.png' -o -iname '*.jpg' \) -size -128k -exec cp -f {} build-asan/seeds/image/ \;
# glTF: assimp's glTF 2.0 files under 128 KiB (those with external buffers parse and then miss
# them, which is a path worth fuzzing too), and illum's own.
find "$assimp"/glTF2 \( -name '*.gltf' -o -name '*.glb' \) -size -128k |
    while read -r f; do cp -f "$f" "build-asan/seeds/gltf/$(echo "${f#"$assimp"/glTF2/}" | tr / _)"; done
cp -f fuzz/seeds/gltf/* build-asan/seeds/gltf/
seeds_for() {
    case $1 in
    scene | render)
        echo scenes bench/scenes tests/fuzz_regressions/scene tests/fuzz_regressions/render ;;
    obj) echo build-asan/seeds/obj tests/fuzz_regressions/obj ;;
    mtl) echo build-asan/seeds/mtl tests/fuzz_regressions/mtl ;;
    ply) echo build-asan/seeds/ply tests/fuzz_regressions/ply ;;
    image) echo build-asan/seeds/image fuzz/seeds/image tests/fuzz_regressions/image ;;
    gltf) echo build-asan/seeds/gltf tests/fuzz_regressions/gltf ;;
    esac
}

# The targets write their small files (the MTL under test, a mesh to name) in a private folder
# under TMPDIR; in memory that costs no disk traffic per execution.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then
    export TMPDIR=/dev/shm
fi

run() {
    local target=$1 corpus=build-asan/corpus/$1 artifacts=build-asan/artifacts/$1/
    mkdir -p "$corpus" "$artifacts"
    local seeds=()
    for d in $(seeds_for "$target"); do [ -d "$d" ] && seeds+=("$d"); done
    # New inputs go to the first folder only, so the seeds in the tree stay as they are.
    build-asan/fuzz/"$target"_fuzz "$corpus" "${seeds[@]}" -max_total_time="$seconds" \
        -timeout=10 -rss_limit_mb=2048 -max_len=131072 -print_final_stats=1 \
        -artifact_prefix="$artifacts" ${FUZZ_FLAGS:-} > "build-asan/$target.log" 2>&1
}

status=0
pids=()
names=()
for target in "${targets[@]}"; do
    run "$target" &
    pids+=($!)
    names+=("$target")
    if [ ${#pids[@]} -eq 2 ]; then
        for i in "${!pids[@]}"; do
            wait "${pids[$i]}" || { echo "fuzz: ${names[$i]} failed (build-asan/${names[$i]}.log)"; status=1; }
        done
        pids=()
        names=()
    fi
done
for i in "${!pids[@]}"; do
    wait "${pids[$i]}" || { echo "fuzz: ${names[$i]} failed (build-asan/${names[$i]}.log)"; status=1; }
done
for target in "${targets[@]}"; do
    grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "build-asan/$target.log" |
        sed "s/^/$target: /" || true
done
if [ $status -ne 0 ]; then
    tail -n 40 build-asan/*.log
fi
exit $status
