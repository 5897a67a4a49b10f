#!/usr/bin/env bash
# Sets up the video path (cargo feature `video`, `mosculp track`) on Debian 12 as root:
# - Debian packages: OpenCV 4.6 (libopencv-dev; the opencv crate generates its bindings with
#   clang/libclang at build time) and opencv-doc (its vtest.avi is the tests' real footage);
# - reference/.venv-video with reference/video/requirements.txt (ai-edge-litert, onnx,
#   onnxruntime, ...);
# - MediaPipe's BlazePose models, taken from the pinned mediapipe==0.10.21 wheel (it bundles
#   pose_detection.tflite and pose_landmark_full.tflite, no lite or heavy landmark model),
#   checked by SHA-256 and converted to ONNX by reference/video/tflite_to_onnx.py into
#   reference/video/models/, with ONNX Runtime's shared library linked beside them.
# Idempotent (quick once done). Prints the variables that point `mosculp track` at them.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/.ci/apt-install.sh" libopencv-dev clang libclang-dev opencv-doc python3-venv

venv="$root/reference/.venv-video"
req="$root/reference/video/requirements.txt"
models="$root/reference/video/models"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
# the venv holds exactly the pinned wheels? then there is nothing to install
if ! diff -q <("$venv/bin/python" -m pip freeze --disable-pip-version-check | tr A-Z a-z | sort) \
        <(grep -v '^#' "$req" | grep . | tr A-Z a-z | sort) > /dev/null; then
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
        --only-binary=:all: -r "$req"
fi

# name sha256 of the models in the mediapipe wheel
tflite_sums="9ba9dd3d42efaaba86b4ff0122b06f29c4122e756b329d89dca1e297fd8f866c  pose_detection.tflite
e9a5c5cb17f736fafd4c2ec1da3b3d331d6edbe8a0d32395855aeb2cdfd64b9f  pose_landmark_full.tflite"
mkdir -p "$models"
if ! (cd "$models" && echo "$tflite_sums" | sha256sum --check --status 2>/dev/null); then
    wheel_dir="$(mktemp -d)"
    "$venv/bin/python" -m pip download --quiet --disable-pip-version-check --no-deps \
        --only-binary=:all: -d "$wheel_dir" mediapipe==0.10.21
    "$venv/bin/python" - "$wheel_dir"/mediapipe-*.whl "$models" <<'PY'
import sys, zipfile
with zipfile.ZipFile(sys.argv[1]) as z:
    for name in ("pose_detection/pose_detection.tflite", "pose_landmark/pose_landmark_full.tflite"):
        with open(f"{sys.argv[2]}/{name.split('/')[1]}", "wb") as f:
            f.write(z.read(f"mediapipe/modules/{name}"))
PY
    rm -rf "$wheel_dir"
    (cd "$models" && echo "$tflite_sums" | sha256sum --check --quiet)
fi
for m in pose_detection pose_landmark_full; do
    if [ ! -s "$models/$m.onnx" ] || [ "$models/$m.onnx" -ot "$root/reference/video/tflite_to_onnx.py" ]; then
        "$venv/bin/python" "$root/reference/video/tflite_to_onnx.py" \
            "$models/$m.tflite" "$models/$m.onnx.tmp" 2> /dev/null
        mv "$models/$m.onnx.tmp" "$models/$m.onnx"
    fi
done
lib="$(ls "$venv"/lib/python3*/site-packages/onnxruntime/capi/libonnxruntime.so.* | head -1)"
ln -sf "$lib" "$models/libonnxruntime.so"
echo "video ready: export MOSCULP_VIDEO_MODELS=$models (ONNX Runtime: $models/libonnxruntime.so)"
