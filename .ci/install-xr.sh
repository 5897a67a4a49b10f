#!/usr/bin/env bash
# Installs what the OpenXR viewer's tests (xr/) need on a fresh Debian 12: the Khronos loader
# (libopenxr_loader.so.1, which mosculp-xr opens at run time) and the Khronos core validation
# layer (XR_APILAYER_LUNARG_core_validation, manifest in
# /usr/share/openxr/1/api_layers/explicit.d) that the tests run with. Idempotent.
set -euo pipefail
pkgs=(libopenxr-loader1 openxr-layer-corevalidation)
missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
    if [ "$(id -u)" -eq 0 ]; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
    else
        sudo apt-get update -qq
        sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
    fi
fi
ls /usr/share/openxr/1/api_layers/explicit.d/XrApiLayer_core_validation*.json >/dev/null
