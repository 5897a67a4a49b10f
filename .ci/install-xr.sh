#!/usr/bin/env bash
# Installs what the OpenXR viewer (xr/) needs to build and test on a fresh Debian 12: cmake
# and g++ for the Khronos loader that the `openxr` crate builds (feature `static`), the
# Vulkan headers, and the Khronos core validation layer (XR_APILAYER_LUNARG_core_validation,
# manifest in /usr/share/openxr/1/api_layers/explicit.d) that the tests run with. Idempotent.
set -euo pipefail
pkgs=(cmake g++ libvulkan-dev openxr-layer-corevalidation)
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
