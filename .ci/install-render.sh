#!/usr/bin/env bash
# Installs what the renderer's tests need on a machine without a GPU or display: Mesa's
# software Vulkan driver (lavapipe) and the EGL/GL software stack (llvmpipe). Idempotent.
set -euo pipefail
bash "$(dirname "${BASH_SOURCE[0]}")/apt-install.sh" mesa-vulkan-drivers libvulkan1 libegl-mesa0 libgl1-mesa-dri
ls /usr/share/vulkan/icd.d/lvp_icd.*.json >/dev/null
