#!/usr/bin/env bash
# Installs the outside programs the tests check mosculp's files with, on Debian 12 as root
# (apt-get update first): the full CMU clips (assimp-testmodels), admesh, PrusaSlicer, rsvg-convert (librsvg2-bin, for the cue SVGs), the
# Python references (reference/.venv: trimesh, lib3mf, manifold3d, libigl, ...) and the
# Khronos glTF-Validator (npm, into .ci/node). Idempotent. Prints the variables to export.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export DEBIAN_FRONTEND=noninteractive
if [ "$(id -u)" = 0 ]; then
    apt-get update -qq
    pkgs="assimp-testmodels admesh prusa-slicer python3-venv librsvg2-bin"
    command -v node > /dev/null || pkgs="$pkgs nodejs npm"
    apt-get install -y -qq --no-install-recommends $pkgs > /dev/null
fi
bash "$root/.ci/install-python.sh"
bash "$root/.ci/install-video.sh"
if [ ! -f "$root/.ci/node/node_modules/gltf-validator/package.json" ]; then
    npm install --silent --no-audit --no-fund --prefix "$root/.ci/node" gltf-validator@2.0.0-dev.3.10 > /dev/null
fi
echo "clients ready"
