#!/usr/bin/env bash
# Installs what the OpenXR viewer's tests (xr/) need on a fresh Debian 12: the Khronos loader
# (libopenxr_loader.so.1, which mosculp-xr opens at run time) and the Khronos core validation
# layer (XR_APILAYER_LUNARG_core_validation, manifest in
# /usr/share/openxr/1/api_layers/explicit.d) that the tests run with. Idempotent.
set -euo pipefail
bash "$(dirname "${BASH_SOURCE[0]}")/apt-install.sh" libopenxr-loader1 openxr-layer-corevalidation
ls /usr/share/openxr/1/api_layers/explicit.d/XrApiLayer_core_validation*.json >/dev/null
