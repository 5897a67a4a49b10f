#!/usr/bin/env python3
"""Reference skinning of the bundled human body, in numpy, independent of the Rust side.

Reads assets/human/makehuman_cmu_mb.bin itself (layout in assets/human/SOURCE.md), shapes the
body (base + weighted morph-target deltas, MakeHuman's piecewise-linear macro weights), runs
forward kinematics of the body's rig for one BVH-style frame row per case (root
`Xposition Yposition Zposition Zrotation Yrotation Xrotation`, other joints
`Zrotation Yrotation Xrotation`, degrees, R = Rz Ry Rx, metres, +Z up) and linear blend
skinning, and writes for each case:

    corpus/human/NAME.json   shape, frame row, the posed joints, the output file, counts
    corpus/human/NAME.f64    posed skin vertices, raw little-endian f64, x y z per vertex

    reference/.venv/bin/python reference/human_lbs.py [--out DIR]   (generate.py runs it too)

tests/human_body_lbs.rs checks that the Rust skinning matches within 1e-9 m. Deterministic:
fixed seeds (numpy PCG64), floats written with repr().
"""

from __future__ import annotations

import argparse
import json
import struct
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ASSET = HERE.parent / "assets" / "human" / "makehuman_cmu_mb.bin"
DEFAULT_OUT = HERE / "corpus" / "human"


class Reader:
    def __init__(self, data: bytes):
        self.data, self.at = data, 0

    def unpack(self, fmt: str):
        out = struct.unpack_from("<" + fmt, self.data, self.at)
        self.at += struct.calcsize("<" + fmt)
        return out

    def array(self, dtype: str, count: int) -> np.ndarray:
        a = np.frombuffer(self.data, dtype=np.dtype(dtype).newbyteorder("<"), count=count,
                          offset=self.at)
        self.at += a.nbytes
        return a

    def name(self) -> str:
        (n,) = self.unpack("B")
        s = self.data[self.at:self.at + n].decode()
        self.at += n
        return s


def read_asset(path: Path) -> dict:
    r = Reader(path.read_bytes())
    assert r.data[:8] == b"MOSCHUM\0"
    r.at = 8
    version, n, t, j, f, k, d = r.unpack("7I")
    assert version == 1
    unit, delta_unit = r.unpack("2d")
    base = r.array("i4", n * 3).reshape(n, 3).astype(np.float64) * unit
    r.array("u2", t * 3)  # triangles: not needed for skinning
    joints = []
    for _ in range(j):
        name = r.name()
        parent, end = r.unpack("iB")
        joints.append((name, parent, bool(end)))
    joint_rest = r.array("f8", j * 3).reshape(j, 3).copy()
    skin_joints = r.array("u1", n * 4).reshape(n, 4).astype(np.int64)
    skin_weights = r.array("f4", n * 4).reshape(n, 4).astype(np.float64)
    skin_weights /= skin_weights.sum(axis=1, keepdims=True)
    features = []
    for _ in range(f):
        name = r.name()
        default, a = r.unpack("dB")
        features.append((name, np.array(r.unpack(f"{a}d"))))
    targets = []
    for _ in range(k):
        row = r.unpack(f"{f}BdI")
        targets.append((row[:f], row[f], row[f + 1]))
    blocks = []
    for _ in range(d):
        (count,) = r.unpack("I")
        jd = r.array("f8", j * 3).reshape(j, 3).copy()
        verts = r.array("u2", count).astype(np.int64)
        deltas = r.array("i2", count * 3).reshape(count, 3).astype(np.float64) * delta_unit
        blocks.append((jd, verts, deltas))
    assert r.data[r.at:] == b"END\0"
    return dict(base=base, joints=joints, joint_rest=joint_rest, skin_joints=skin_joints,
                skin_weights=skin_weights, features=features, targets=targets, blocks=blocks)


def anchor_weight(value: float, anchors: np.ndarray, i: int) -> float:
    """numpy's piecewise-linear interpolation of the indicator of anchor i."""
    indicator = np.zeros(len(anchors))
    indicator[i] = 1.0
    return float(np.interp(value, anchors, indicator))


def shaped(asset: dict, shape: list[float]):
    verts = asset["base"].copy()
    joints = asset["joint_rest"].copy()
    for code, factor, block in asset["targets"]:
        w = factor
        for (name, anchors), c, v in zip(asset["features"], code, shape):
            if c != 255:
                w *= anchor_weight(v, anchors, c)
        if w == 0.0:
            continue
        jd, idx, deltas = asset["blocks"][block]
        np.add.at(verts, idx, w * deltas)
        joints += w * jd
    return verts, joints


def rot(axis: str, degrees: float) -> np.ndarray:
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return {
        "x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
        "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    }[axis]


def forward_kinematics(asset: dict, rest_joints: np.ndarray, row: list[float]):
    """World rotation and position of every joint for one frame row."""
    joints = asset["joints"]
    R = np.zeros((len(joints), 3, 3))
    P = np.zeros((len(joints), 3))
    at = 0
    for i, (name, parent, end) in enumerate(joints):
        if parent < 0:
            P[i] = rest_joints[i] + np.array(row[0:3])
            angles, at = row[3:6], 6
            R[i] = rot("z", angles[0]) @ rot("y", angles[1]) @ rot("x", angles[2])
            continue
        offset = rest_joints[i] - rest_joints[parent]
        P[i] = P[parent] + R[parent] @ offset
        local = np.eye(3)
        if not end:
            a = row[at:at + 3]
            at += 3
            local = rot("z", a[0]) @ rot("y", a[1]) @ rot("x", a[2])
        R[i] = R[parent] @ local
    assert at == len(row)
    return R, P


def skin(asset: dict, verts: np.ndarray, rest_joints: np.ndarray, R, P) -> np.ndarray:
    out = np.zeros_like(verts)
    for k in range(4):
        j = asset["skin_joints"][:, k]
        w = asset["skin_weights"][:, k]
        local = verts - rest_joints[j]
        moved = np.einsum("nab,nb->na", R[j], local) + P[j]
        out += w[:, None] * moved
    return out


def channel_count(asset: dict) -> int:
    return sum(6 if p < 0 else (0 if end else 3) for _, p, end in asset["joints"])


def cases(asset: dict):
    n = channel_count(asset)
    rng = np.random.default_rng(21)
    rest = [0.0] * n
    bend = [float(x) for x in rng.uniform(-40.0, 40.0, n)]
    bend[0:3] = [0.1, -0.2, 0.05]
    wild = [float(x) for x in rng.uniform(-120.0, 120.0, n)]
    wild[0:3] = [-0.7, 1.3, 0.4]
    return [
        ("lbs_average_rest", "average shape, rest pose", [0.5] * 5, rest),
        ("lbs_average_bent", "average shape, every joint bent by up to 40 degrees", [0.5] * 5,
         bend),
        ("lbs_tall_male_wild", "tall heavy male, joints turned by up to 120 degrees, moved",
         [1.0, 0.2, 0.8, 0.9, 0.1], wild),
        ("lbs_small_female_bent", "short slim female, the bent pose",
         [0.0, 0.7, 0.15, 0.2, 0.6], bend),
    ]


def write_cases(out: Path) -> None:
    """Writes every case into `out` (generate.py calls this for corpus/human)."""
    out.mkdir(parents=True, exist_ok=True)
    asset = read_asset(ASSET)
    for name, description, shape, row in cases(asset):
        verts, joints = shaped(asset, shape)
        R, P = forward_kinematics(asset, joints, row)
        posed = skin(asset, verts, joints, R, P)
        (out / f"{name}.f64").write_bytes(posed.astype("<f8").tobytes())
        case = {
            "description": description,
            "asset": "assets/human/makehuman_cmu_mb.bin",
            "shape": shape,
            "row": row,
            "posed_joints": P.tolist(),
            "vertices_file": f"{name}.f64",
            "vertex_count": len(posed),
            "numpy": np.__version__,
        }
        (out / f"{name}.json").write_text(json.dumps(case, indent=1) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    write_cases(ap.parse_args().out)


if __name__ == "__main__":
    main()
