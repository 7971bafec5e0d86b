#!/usr/bin/env bash
# Renders every OBJ, PLY and glTF file of Debian's assimp-testmodels with the illum binary and
# prints a Markdown table of what each gave: rendered (triangles), or the error's line. A crash,
# a hang (--timeout) or any exit status but 0 and 2 is a failure, and the script exits 1.
#   tools/assimp-models.sh [ILLUM] > table.md      ILLUM: the binary (default build/illum)
set -uo pipefail
cd "$(dirname "$0")/.."
illum=${1:-build/illum}
models=/usr/share/assimp/models
[ -d "$models" ] || { echo "needs assimp-testmodels (scripts/deps.sh)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
echo "| file | outcome |"
echo "|---|---|"
find "$models" -type f \( -iname '*.obj' -o -iname '*.ply' -o -iname '*.gltf' -o -iname '*.glb' \) |
    LC_ALL=C sort | while read -r file; do
    cat > "$work/scene.json" <<JSON
{ "image": {"width": 64, "height": 48}, "camera": {"eye": [3, 2, 4], "target": [0, 0, 0]},
  "lights": [{"type": "ambient", "color": [0.2, 0.2, 0.2]}, {"type": "directional", "direction": [-1, -2, -1]}],
  "objects": [{"mesh": "$file"}] }
JSON
    out=$("$illum" render "$work/scene.json" -o "$work/out.png" --allow-path "$models" --timeout 60 \
          --stats 2>"$work/err")
    rc=$?
    name=${file#"$models"/}
    error=$(grep -m1 '^illum: error: ' "$work/err" | sed "s|^illum: error: ||; s|$work/scene.json:[0-9:]*||; s|$models/||g; s| (objects\[0\].mesh)||; s/|/\\\\|/g")
    warnings=$(grep -c '^illum: warning: ' "$work/err")
    triangles=$(echo "$out" | awk '/triangles in/ {print $3}')
    case $rc in
    0) echo "| \`$name\` | rendered, $triangles triangles$([ "$warnings" -gt 0 ] && echo ", $warnings warning(s)") |" ;;
    2) echo "| \`$name\` | error: ${error# } |" ;;
    *) echo "| \`$name\` | **FAILED: exit $rc** $(head -c 200 "$work/err" | tr '\n' ' ') |"; status=1 ;;
    esac
done
exit $status
