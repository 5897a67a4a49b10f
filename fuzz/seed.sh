#!/usr/bin/env bash
# Lays the seed corpus of every fuzz target in fuzz/corpus/TARGET/ from real files: the
# project's test data and assets, assimp's test models (Debian's assimp-testmodels, under
# /usr/share/assimp/models), PrusaSlicer's shapes and vendor profiles, and the small
# hand-made files in fuzz/seeds/TARGET/ (made by make_seeds.py: a stored-zip 3MF with
# colours and components, a glTF with data URIs, ...). Files missing on this machine are
# skipped. Seeds over 512 KiB are left out (the mutation speed drops with the input size);
# long BVH takes are cut to their first 30 frames instead. Idempotent: files are named by
# their content's hash.
set -euo pipefail
cd "$(dirname "$0")"
repo=..
assimp=/usr/share/assimp/models
prusa=/usr/share/PrusaSlicer

add() { # TARGET FILE...
    local t=$1 f sum
    shift
    mkdir -p "corpus/$t"
    for f in "$@"; do
        [[ -f $f ]] || continue
        [[ $(stat -c %s "$f") -le 524288 ]] || continue
        sum=$(sha1sum "$f" | cut -c1-40)
        cp "$f" "corpus/$t/$sum"
    done
}

# BVH: cut takes to their first 30 frames (the hierarchy stays whole).
cut_bvh() { # FILE -> stdout
    awk 'BEGIN { n = -1 }
         /^[ \t]*Frames:/ { print "Frames: 30"; next }
         /^[ \t]*Frame Time:/ { print; n = 0; next }
         n >= 0 { if (n++ >= 30) exit }
         { print }' "$1"
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for f in "$assimp"/BVH/*.bvh "$repo"/assets/*.bvh; do
    [[ -f $f ]] && cut_bvh "$f" > "$tmp/$(basename "$f")"
done
add bvh "$repo"/tests/data/bvh/*.bvh "$repo"/tests/data/rigs/*.bvh "$tmp"/*.bvh

add stl "$assimp"/STL/* "$assimp"/STL/formatDetection/* "$prusa"/shapes/*.stl
add obj "$assimp"/OBJ/*.obj
add threemf "$assimp"/3MF/*.3mf seeds/threemf/*
add threemf_model seeds/threemf_model/*
add glb $(find "$assimp"/glTF2 -name '*.glb' 2>/dev/null) seeds/glb/*
add gltf $(find "$assimp"/glTF2 -name '*.gltf' 2>/dev/null) seeds/gltf/*
add profile "$repo"/printer_profiles/*.toml seeds/profile/* "$prusa"/profiles/*.ini
for t in bvh stl obj threemf threemf_model glb gltf profile; do
    echo "seeds: $t $(find "corpus/$t" -type f | wc -l) files" >&2
done
