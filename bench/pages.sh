#!/usr/bin/env bash
# bench/pages.sh: what `git meshlog --html` makes of the demo history and of every shared history
# — versions, the distinct triangles stored (of those in the distinct part surfaces), the page's
# size, the time to make it (best of 3) — and the same for --png (pictures, their total size).
#
#   bench/pages.sh [<histories-dir>]
#
# <histories-dir>: folder of *.bundle histories; default: shared/data/histories beside the
# checkout; skipped when absent. Runs scripts/demo.sh first (it builds and makes build/demo-repo);
# clones each bundle into a temporary folder removed at exit. Prints one Markdown table row per
# history, paths relative to nothing of this machine.
set -euo pipefail
cd "$(dirname "$0")/.."
histories=${1:-../shared/data/histories}
scripts/demo.sh --oneline >/dev/null
meshlog=$PWD/build/git-meshlog
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export GIT_CONFIG_NOSYSTEM=1 HOME=$tmp

now_ms() { echo $(( $(date +%s%N) / 1000000 )); }

# measure <name> <repository> <path>
measure() {
  local name=$1 repo=$2 path=$3 best=999999999 t0 t
  for _ in 1 2 3; do
    t0=$(now_ms)
    (cd "$repo" && "$meshlog" -q --html="$tmp/page.html" -- "$path" >/dev/null)
    t=$(( $(now_ms) - t0 ))
    (( t < best )) && best=$t
  done
  local size triangles source versions png_ms png_bytes png_count
  size=$(stat -c %s "$tmp/page.html")
  triangles=$(grep -o '"triangles": [0-9]*' "$tmp/page.html" | head -1 | cut -d' ' -f2)
  source=$(grep -o '"source_triangles": [0-9]*' "$tmp/page.html" | head -1 | cut -d' ' -f2)
  versions=$(git -C "$repo" log --oneline -- "$path" | wc -l)
  rm -rf "$tmp/png"
  t0=$(now_ms)
  (cd "$repo" && "$meshlog" -q --png="$tmp/png" -- "$path" >/dev/null)
  png_ms=$(( $(now_ms) - t0 ))
  png_count=$(find "$tmp/png" -name '*.png' | wc -l)
  png_bytes=$(cat "$tmp/png"/*.png 2>/dev/null | wc -c)
  printf '| %s | %d | %s of %s | %s KB | %d ms | %d, %s KB | %d ms |\n' "$name" "$versions" \
    "$triangles" "$source" "$(( (size + 512) / 1024 ))" "$best" "$png_count" \
    "$(( (png_bytes + 512) / 1024 ))" "$png_ms"
}

echo '| history | versions | distinct triangles stored | page | page time | PNGs | PNG time |'
echo '|---|---:|---:|---:|---:|---:|---:|'
measure "demo (scripts/demo.sh)" build/demo-repo model.obj
shopt -s nullglob
for bundle in "$histories"/*.bundle; do
  name=$(basename "$bundle" .bundle)
  git clone -q "$bundle" "$tmp/$name"
  path=$(git -C "$tmp/$name" ls-files | grep -iE '\.(stl|obj|ply|off|3mf|gltf|glb)$' | head -1)
  [ -n "$path" ] && measure "$name" "$tmp/$name" "$path"
  rm -rf "${tmp:?}/$name"
done
