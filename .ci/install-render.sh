#!/usr/bin/env bash
# Installs what the renderer's tests need on a machine without a GPU or display: Mesa's
# software Vulkan driver (lavapipe) and the EGL/GL software stack (llvmpipe). Idempotent.
set -euo pipefail
pkgs=(mesa-vulkan-drivers libvulkan1 libegl-mesa0 libgl1-mesa-dri)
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
ls /usr/share/vulkan/icd.d/lvp_icd.*.json >/dev/null
