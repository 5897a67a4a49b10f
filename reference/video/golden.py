"""Golden outputs of MediaPipe's original BlazePose .tflite models, for tests/track_models.rs.

Usage: reference/.venv-video/bin/python reference/video/golden.py MODELS_DIR OUT.json

Runs pose_detection.tflite and pose_landmark_full.tflite (from the mediapipe==0.10.21 wheel,
see .ci/install-video.sh) in their reference runtime, ai-edge-litert's interpreter with its
built-in kernels (no delegate), on one fixed input each, and writes every `stride`-th value
of each output (flattened, row-major). The input is a formula that the Rust test evaluates
too, so no picture is stored:

    t(y, x, c) = 0.5 + 0.45 * sin(0.11 x + 0.07 (c + 1) y + 1.3 c) * cos(0.05 y - 0.03 x)

in float64, then rounded to float32; the detector takes 2 t - 1 (its input is in [-1, 1]),
the landmark model t (its input is in [0, 1]).
"""

import json
import sys

import numpy as np
from ai_edge_litert.interpreter import Interpreter, OpResolverType

MODELS = {"pose_detection": (224, True), "pose_landmark_full": (256, False)}
SAMPLES = 1500


def pattern(size, signed):
    y, x, c = np.meshgrid(np.arange(size), np.arange(size), np.arange(3), indexing="ij")
    t = 0.5 + 0.45 * np.sin(0.11 * x + 0.07 * (c + 1) * y + 1.3 * c) * np.cos(0.05 * y - 0.03 * x)
    return (2 * t - 1 if signed else t).astype(np.float32)[None]


def main():
    models_dir, out = sys.argv[1], sys.argv[2]
    golden = {"runtime": "ai-edge-litert 2.3.0, built-in kernels", "models": {}}
    for name, (size, signed) in MODELS.items():
        it = Interpreter(
            model_path=f"{models_dir}/{name}.tflite",
            experimental_op_resolver_type=OpResolverType.BUILTIN_WITHOUT_DEFAULT_DELEGATES,
        )
        it.allocate_tensors()
        it.set_tensor(it.get_input_details()[0]["index"], pattern(size, signed))
        it.invoke()
        outputs = {}
        for d in it.get_output_details():
            v = it.get_tensor(d["index"]).reshape(-1)
            stride = max(1, -(-v.size // SAMPLES))
            outputs[d["name"]] = {
                "shape": [int(s) for s in d["shape"]],
                "stride": stride,
                "values": [float(f"{x:.7g}") for x in v[::stride]],
            }
        golden["models"][name] = {"input": [1, size, size, 3], "signed": signed, "outputs": outputs}
    with open(out, "w") as f:
        json.dump(golden, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
