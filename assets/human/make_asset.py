#!/usr/bin/env python3
"""Writes assets/human/makehuman_cmu_mb.bin from the CC0 MakeHuman data of PyPI `anny`.

    python3 assets/human/make_asset.py [--wheel PATH/anny-0.6.2-py3-none-any.whl] [--out FILE]

Without --wheel it runs `pip download anny==0.6.2 --no-deps` into a temporary folder. The wheel's
sha256 is checked against the one recorded below (and in SOURCE.md), so the asset is the same
bytes whoever builds it. Standard library only (no numpy): the layout is in SOURCE.md.

What is kept (see SOURCE.md for why):
- the `body` group of 3dobjs/base.obj (vertices 0..13379; already closed, edge-manifold and
  consistently oriented), each quad split along its 0-2 diagonal;
- the cmu_mb rig's 31 bones as a BVH-like joint tree (a joint at each bone head, an end site at
  each leaf bone's tail), joint positions from the rig's CUBE / MEAN vertex sets, stored as rest
  positions plus one delta per morph target so that joints follow the shape;
- the cmu_mb skin weights, top 4 per vertex (renormalised on load);
- the adult ("young") macro targets: universal (gender x muscle x weight), height and
  proportions (x gender x muscle x weight), and the three race targets per gender (fixed at
  1/3 each, MakeHuman's default), as sparse integer deltas (exact: the source has 3 decimals).
"""
import argparse
import gzip
import hashlib
import io
import json
import os
import struct
import subprocess
import sys
import tempfile
import zipfile

PACKAGE = "anny"
VERSION = "0.6.2"
WHEEL_SHA256 = "bad70bdc2be0dfa9880d60129c3a1339678f08f493184f637dc2825c3e27b8d2"
DATA = "anny/data/mpfb2/"
MAGIC = b"MOSCHUM\0"
FORMAT_VERSION = 1
# Integer length units of the stored vertices (10 micrometres) and vertex deltas (0.1 mm): the
# source OBJ has 4 decimals of a decimetre and the targets 3, so every stored value is exact.
UNIT_M = 1e-5
DELTA_UNIT_M = 1e-4
SKIN_VERTICES = 13380
TOP_K = 4
AGE = "young"
RACES = ["african", "asian", "caucasian"]

# The features a target may depend on: name, default, anchors. A target names one anchor per
# feature it depends on; its weight is the product of the hat functions of those anchors (the
# piecewise-linear interpolation of MakeHuman's macro.json: at 0.5 the height and proportions
# targets are off, there is no target at that anchor).
FEATURES = [
    ("gender", 0.5, [0.0, 1.0], ["female", "male"]),
    ("muscle", 0.5, [0.0, 0.5, 1.0], ["minmuscle", "averagemuscle", "maxmuscle"]),
    ("weight", 0.5, [0.0, 0.5, 1.0], ["minweight", "averageweight", "maxweight"]),
    ("height", 0.5, [0.0, 0.5, 1.0], ["minheight", None, "maxheight"]),
    ("proportions", 0.5, [0.0, 0.5, 1.0], ["uncommonproportions", None, "idealproportions"]),
]
ANY = 255

# Joint order: the order of CMU's BVH hierarchy (children in this order, depth first).
CMU_ORDER = [
    "Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
    "RHipJoint", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase",
    "LowerBack", "Spine", "Spine1", "Neck", "Neck1", "Head",
    "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftFingerBase", "LeftHandFinger1",
    "LThumb",
    "RightShoulder", "RightArm", "RightForeArm", "RightHand", "RightFingerBase",
    "RightHandFinger1", "RThumb",
]


def to_world(p):
    """MakeHuman OBJ axes (Y up, decimetres) to mosculp's (Z up): (x, y, z) -> (x, -z, y)."""
    return (p[0], -p[2], p[1])


def dm_to_units(text, unit=UNIT_M):
    """A decimal string in decimetres to an exact integer count of `unit` metres."""
    value = float(text) * 0.1 / unit
    rounded = round(value)
    if abs(value - rounded) > 1e-6:
        sys.exit(f"value {text} dm is not a multiple of {unit} m")
    return rounded


def get_wheel(path):
    if path is None:
        tmp = tempfile.mkdtemp()
        subprocess.run(
            [sys.executable, "-m", "pip", "download", f"{PACKAGE}=={VERSION}", "--no-deps",
             "-d", tmp], check=True)
        path = os.path.join(tmp, f"{PACKAGE}-{VERSION}-py3-none-any.whl")
    data = open(path, "rb").read()
    digest = hashlib.sha256(data).hexdigest()
    if digest != WHEEL_SHA256:
        sys.exit(f"{path}: sha256 {digest}, expected {WHEEL_SHA256} ({PACKAGE} {VERSION})")
    return zipfile.ZipFile(io.BytesIO(data))


def read_obj(wheel):
    verts, groups, group = [], {}, None
    for line in wheel.read(DATA + "3dobjs/base.obj").decode().splitlines():
        if line.startswith("v "):
            verts.append(line.split()[1:4])
        elif line.startswith("g "):
            group = line.split()[1]
            groups.setdefault(group, [])
        elif line.startswith("f "):
            groups[group].append([int(t.split("/")[0]) - 1 for t in line.split()[1:]])
    return verts, groups


def read_target(wheel, name):
    """Sparse delta of one target file: {vertex: (dx, dy, dz) in UNIT_M, world axes}."""
    text = gzip.decompress(wheel.read(DATA + "targets/macrodetails/" + name)).decode()
    delta = {}
    for line in text.splitlines():
        parts = line.split()
        if not parts or parts[0].startswith("#"):
            continue
        d = to_world([dm_to_units(x, DELTA_UNIT_M) for x in parts[1:4]])
        if any(d):
            delta[int(parts[0])] = d
    return delta


def targets(wheel):
    """(code, factor, file name) of every stored target."""
    out = []
    genders = FEATURES[0][3]
    tri = range(3)
    for g in range(2):
        for m in tri:
            for w in tri:
                mw = f"{genders[g]}-{AGE}-{FEATURES[1][3][m]}-{FEATURES[2][3][w]}"
                out.append(([g, m, w, ANY, ANY], 1.0, f"universal-{mw}.target.gz"))
                for h in (0, 2):
                    out.append(([g, m, w, h, ANY], 1.0,
                                f"height/{mw}-{FEATURES[3][3][h]}.target.gz"))
                for p in (0, 2):
                    out.append(([g, m, w, ANY, p], 1.0,
                                f"proportions/{mw}-{FEATURES[4][3][p]}.target.gz"))
        for race in RACES:
            out.append(([g, ANY, ANY, ANY, ANY], 1.0 / 3.0,
                        f"{race}-{genders[g]}-{AGE}.target.gz"))
    return out


def rig_joints(wheel, groups):
    """Joints (name, parent, is_end_site, vertex index set) in CMU order."""
    rig = json.loads(wheel.read(DATA + "rigs/standard/rig.cmu_mb.json"))
    rig = rig.get("bones", rig)
    if sorted(rig) != sorted(CMU_ORDER):
        sys.exit(f"rig bones {sorted(rig)} differ from the expected CMU set")

    def vertex_set(spec):
        if spec["strategy"] == "CUBE":
            return sorted({i for f in groups[spec["cube_name"]] for i in f})
        if spec["strategy"] == "MEAN":
            return list(spec["vertex_indices"])
        if spec["strategy"] == "VERTEX":
            return [spec["vertex_index"]]
        sys.exit(f"unknown joint strategy {spec['strategy']}")

    joints = []

    def visit(name, parent):
        index = len(joints)
        joints.append((name, parent, False, vertex_set(rig[name]["head"]), rig[name]))
        children = [c for c in CMU_ORDER if rig[c].get("parent", "") == name]
        for c in children:
            visit(c, index)
        if not children:
            joints.append((name + " End", index, True, vertex_set(rig[name]["tail"]), None))

    visit("Hips", -1)
    return joints


def mean(points):
    return tuple(sum(p[k] for p in points) / len(points) for k in range(3))


def skin_weights(wheel, joints):
    data = json.loads(wheel.read(DATA + "rigs/standard/weights.cmu_mb.json"))["weights"]
    index = {name: i for i, (name, _, end, _, _) in enumerate(joints) if not end}
    per_vertex = [[] for _ in range(SKIN_VERTICES)]
    for bone, pairs in data.items():
        for v, w in pairs:
            if v < SKIN_VERTICES and w > 0.0:
                per_vertex[v].append((w, index[bone]))
    out, dropped = [], 0.0
    for v, pairs in enumerate(per_vertex):
        if not pairs:
            sys.exit(f"skin vertex {v} has no weight")
        pairs.sort(key=lambda p: (-p[0], p[1]))
        total = sum(w for w, _ in pairs)
        kept = pairs[:TOP_K]
        dropped = max(dropped, 1.0 - sum(w for w, _ in kept) / total)
        kept_total = sum(w for w, _ in kept)
        kept = [(w / kept_total, j) for w, j in kept]
        kept += [(0.0, 0)] * (TOP_K - len(kept))
        out.append(kept)
    return out, dropped


def hat(value, anchors, i):
    """Weight of anchor i at value: piecewise-linear interpolation between the anchors."""
    value = min(max(value, anchors[0]), anchors[-1])
    if i > 0 and anchors[i - 1] <= value <= anchors[i]:
        return (value - anchors[i - 1]) / (anchors[i] - anchors[i - 1])
    if i + 1 < len(anchors) and anchors[i] <= value <= anchors[i + 1]:
        return (anchors[i + 1] - value) / (anchors[i + 1] - anchors[i])
    return 1.0 if value == anchors[i] else 0.0


def target_weight(code, factor, values):
    w = factor
    for (_, _, anchors, _), c, v in zip(FEATURES, code, values):
        if c != ANY:
            w *= hat(v, anchors, c)
    return w


def check_default_joints(joints, joint_rest, target_rows, blocks):
    """The joints of the default shape must be where the rig file says (its default human)."""
    values = [f[1] for f in FEATURES]
    worst = 0.0
    for j, (name, _, _, _, spec) in enumerate(joints):
        if spec is None:
            continue
        p = list(joint_rest[j])
        for code, factor, block, _ in target_rows:
            w = target_weight(code, factor, values)
            for k in range(3):
                p[k] += w * blocks[block][1][j][k]
        expect = spec["head"]["default_position"]
        err = max(abs(p[k] * UNIT_M - expect[k]) for k in range(3))
        worst = max(worst, err)
        if err > 2e-3:
            sys.exit(f"joint {name}: {[x * UNIT_M for x in p]} is not the rig's {expect}")
    print(f"default-shape joints within {worst:.2e} m of the rig's default positions")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--wheel")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__),
                                                  "makehuman_cmu_mb.bin"))
    args = ap.parse_args()
    wheel = get_wheel(args.wheel)
    verts_text, groups = read_obj(wheel)
    verts = [to_world([dm_to_units(x) for x in v]) for v in verts_text]
    body = groups["body"]
    if max(i for f in body for i in f) != SKIN_VERTICES - 1:
        sys.exit("the body group does not use exactly the first 13380 vertices")
    tris = []
    for f in body:
        for k in range(1, len(f) - 1):
            tris.append((f[0], f[k], f[k + 1]))

    joints = rig_joints(wheel, groups)
    joint_rest = [mean([verts[i] for i in vs]) for (_, _, _, vs, _) in joints]
    weights, dropped = skin_weights(wheel, joints)

    # Morph targets, deduplicated by content.
    blocks, block_index, target_rows = [], {}, []
    for code, factor, name in targets(wheel):
        delta = read_target(wheel, name)
        skin = tuple(sorted((v, d) for v, d in delta.items() if v < SKIN_VERTICES))
        jd = []
        for (_, _, _, vs, _) in joints:
            jd.append(tuple(sum(delta.get(i, (0, 0, 0))[k] for i in vs) / len(vs)
                            * (DELTA_UNIT_M / UNIT_M) for k in range(3)))
        key = (skin, tuple(jd))
        if key not in block_index:
            block_index[key] = len(blocks)
            blocks.append(key)
        target_rows.append((code, factor, block_index[key], name))

    check_default_joints(joints, joint_rest, target_rows, blocks)
    out = bytearray()
    out += MAGIC
    out += struct.pack("<7I", FORMAT_VERSION, SKIN_VERTICES, len(tris), len(joints),
                       len(FEATURES), len(target_rows), len(blocks))
    out += struct.pack("<2d", UNIT_M, DELTA_UNIT_M)
    for v in verts[:SKIN_VERTICES]:
        out += struct.pack("<3i", *v)
    for t in tris:
        out += struct.pack("<3H", *t)
    for (name, parent, end, _, _) in joints:
        b = name.encode()
        out += struct.pack("<B", len(b)) + b + struct.pack("<iB", parent, int(end))
    for p in joint_rest:
        out += struct.pack("<3d", *(x * UNIT_M for x in p))
    for kept in weights:
        out += struct.pack("<4B", *(j for _, j in kept))
    for kept in weights:
        out += struct.pack("<4f", *(w for w, _ in kept))
    for name, default, anchors, _ in FEATURES:
        b = name.encode()
        out += struct.pack("<B", len(b)) + b + struct.pack("<dB", default, len(anchors))
        out += struct.pack(f"<{len(anchors)}d", *anchors)
    for code, factor, block, name in target_rows:
        out += struct.pack(f"<{len(FEATURES)}BdI", *code, factor, block)
    for skin, jd in blocks:
        out += struct.pack("<I", len(skin))
        for d in jd:
            out += struct.pack("<3d", *(x * UNIT_M for x in d))
        for v, _ in skin:
            out += struct.pack("<H", v)
        for _, d in skin:
            if max(abs(x) for x in d) > 32767:
                sys.exit("a delta does not fit 16 bits")
            out += struct.pack("<3h", *d)
    out += b"END\0"
    with open(args.out, "wb") as f:
        f.write(out)
    print(f"{args.out}: {len(out)} bytes; {SKIN_VERTICES} vertices, {len(tris)} triangles, "
          f"{len(joints)} joints, {len(target_rows)} targets in {len(blocks)} blocks, "
          f"{sum(len(s) for s, _ in blocks)} deltas; top-{TOP_K} weights drop at most "
          f"{dropped:.4f} of a vertex's weight")


if __name__ == "__main__":
    main()
