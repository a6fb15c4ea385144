#!/usr/bin/env bash
# Seeds the fuzz corpora: make_corpus.sh OUT_DIR fills OUT_DIR/fuzz_classic, fuzz_xml, fuzz_bvh,
# fuzz_roundtrip (classic and XML together), fuzz_keys (key files), fuzz_gltf and fuzz_x3d_json
# with every model, conformance file and earlier crash input. Files are sorted by content, not
# name (gzip is unpacked first; `#` → classic, `<` → XML, HIERARCHY → BVH), and named by hash,
# so running it again adds only what is new.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: make_corpus.sh OUT_DIR}"
shared="${HANIM_SHARED_DIR:-$root/../shared}"
[ -d "$shared" ] || shared=/work/shared
mkdir -p "$out"/fuzz_classic "$out"/fuzz_xml "$out"/fuzz_bvh "$out"/fuzz_roundtrip "$out"/fuzz_keys \
  "$out"/fuzz_gltf "$out"/fuzz_x3d_json
tmp="$(mktemp)"
trap 'rm -f "$tmp"' EXIT

target_of() {  # prints the fuzz target for the text in $1, or nothing
  local head
  head="$(head -c 512 "$1" | tr -d '\000' | sed -e 's/^\xEF\xBB\xBF//' | tr -s ' \t\r\n' ' ' |
          sed -e 's/^ //' | head -c 16)"
  case "$head" in
    \#*) echo fuzz_classic ;;
    \<*) echo fuzz_xml ;;
    [Hh][Ii][Ee][Rr][Aa][Rr][Cc][Hh][Yy]*) echo fuzz_bvh ;;
  esac
}

added=0
add() {  # add FILE [TARGET]
  local f="$1" t="${2:-}"
  if gzip -t "$f" 2>/dev/null; then gzip -dc "$f" >"$tmp"; else cp "$f" "$tmp"; fi
  [ -n "$t" ] || t="$(target_of "$tmp")"
  [ -n "$t" ] || return 0
  local dest="$out/$t/$(sha1sum "$tmp" | cut -c1-40)"
  if [ ! -e "$dest" ]; then
    cp "$tmp" "$dest"
    added=$((added + 1))
  fi
  # The round-trip target reads both scene encodings.
  case "$t" in
    fuzz_classic | fuzz_xml) cp -n "$tmp" "$out/fuzz_roundtrip/$(basename "$dest")" ;;
  esac
}

while IFS= read -r -d '' f; do
  add "$f"
done < <(find "$root/models" "$shared/models/external" "$shared/conformance" \
              "$root/fuzz/seeds" -type f \
              \( -name '*.wrl' -o -name '*.wrz' -o -name '*.x3dv' -o -name '*.x3dvz' \
                 -o -name '*.x3d' -o -name '*.x3dz' -o -name '*.xml' -o -name '*.bvh' \
                 -o -name '*.gz' \) -print0 2>/dev/null)
# X3D JSON: the conformance files and fuzz/seeds/fuzz_x3d_json (our JSON of small models).
while IFS= read -r -d '' f; do
  add "$f" fuzz_x3d_json
done < <(find "$shared/conformance" "$root/fuzz/seeds/fuzz_x3d_json" -type f -name '*.x3dj' \
              -print0 2>/dev/null)
# Key files: the bundled examples and fuzz/seeds/fuzz_keys (JSON is not sorted by content).
while IFS= read -r -d '' f; do
  add "$f" fuzz_keys
done < <(find "$root/models" "$root/fuzz/seeds/fuzz_keys" -type f -name '*.json' -print0 2>/dev/null)
# glTF / GLB / VRM: the glTF corpus and fuzz/seeds/fuzz_gltf.
while IFS= read -r -d '' f; do
  add "$f" fuzz_gltf
done < <(find "$shared/models/external-gltf" "$root/fuzz/seeds/fuzz_gltf" -type f \
              \( -name '*.gltf' -o -name '*.glb' -o -name '*.vrm' -o -name '*.vrma' \) -print0 \
              2>/dev/null)
# Earlier crash inputs go back to their own target, whatever they look like.
for t in fuzz_classic fuzz_xml fuzz_bvh fuzz_roundtrip fuzz_keys fuzz_gltf; do
  if [ -d "$root/fuzz/regressions/$t" ]; then
    while IFS= read -r -d '' f; do add "$f" "$t"; done \
      < <(find "$root/fuzz/regressions/$t" -type f ! -name '*.md' -print0)
  fi
done
for t in fuzz_classic fuzz_xml fuzz_bvh fuzz_roundtrip fuzz_keys fuzz_gltf; do
  echo "$t: $(find "$out/$t" -type f | wc -l) seeds"
done
echo "($added new)"
