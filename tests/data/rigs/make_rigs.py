#!/usr/bin/env python3
"""Writes the rig fixtures of tests/skeleton_rigs.rs: one BVH per rig convention, each a
hierarchy in its own naming, units and axes, and 48 frames (1.6 s at 30 fps) of the same walk:
the legs step, the knees bend, the arms swing against the legs, the spine turns a little.

The skeletons are built in one canonical frame (metres, +Y up, facing +Z, the performer's
left at +X) and turned into the file's axes by a proper rotation, so that left and right stay
what the names (or, for unnamed rigs, the rest pose) say. Run from anywhere:
    python3 tests/data/rigs/make_rigs.py
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
FRAMES = 48
FPS = 30.0

# canonical axis -> (file axis index, sign); det +1 for every mapping
Y_UP = {"x": (0, 1), "y": (1, 1), "z": (2, 1)}            # facing +Z, left +X
Y_UP_BACK = {"x": (0, -1), "y": (1, 1), "z": (2, -1)}     # facing -Z, left -X (Kinect)
Z_UP = {"x": (0, 1), "y": (2, 1), "z": (1, -1)}           # facing -Y, left +X (3ds Max)
Z_UP_FWD = {"x": (0, -1), "y": (2, 1), "z": (1, 1)}       # facing +Y, left -X (Unreal)
AXES = "XYZ"


def node(name, offset, role=None, children=()):
    return {"name": name, "offset": offset, "role": role, "children": list(children)}


def end(offset):
    return {"name": None, "offset": offset, "role": None, "children": []}


def arm(s, collar, upper, fore, hand, fingers=(), twists=(), prop=None, hand_end=True):
    """An arm of side s (+1 left, -1 right) hanging off the chest. `fingers` are chains of
    names; `twists` (name, parent-key) leaves."""
    hand_children = []
    for k, chain in enumerate(fingers):
        spread = (k - (len(fingers) - 1) / 2) * 0.02
        kids = [end((s * 0.025, 0, 0))]
        for name in reversed(chain[1:]):
            kids = [node(name, (s * 0.03, 0, 0), None, kids)]
        hand_children.append(node(chain[0], (s * 0.08, 0, spread), None, kids))
    if prop:
        hand_children.append(node(prop, (s * 0.05, -0.03, 0.04), None, [end((0, -0.08, 0))]))
    if hand is None:
        fore_kids = [end((s * 0.25, 0, 0))]
    else:
        if not hand_children:
            hand_children = [end((s * 0.18, 0, 0))]
        fore_kids = [node(hand, (s * 0.25, 0, 0), "hand", hand_children)]
    tw = dict(twists)
    fore_kids += [node(n, (s * 0.12, 0, 0), None, [end((s * 0.05, 0, 0))])
                  for n, p in twists if p == "fore"]
    upper_kids = [node(fore, (s * 0.27, 0, 0), "elbow", fore_kids)]
    upper_kids += [node(n, (s * 0.1, 0, 0), None, [end((s * 0.05, 0, 0))])
                   for n, p in twists if p == "upper"]
    upper_node = node(upper, (s * 0.15, 0, 0) if collar else (s * 0.18, 0.05, 0),
                      "shoulder", upper_kids)
    del tw
    if collar is None:
        return upper_node
    return node(collar, (s * 0.03, 0.05, 0), None, [upper_node])


def leg(s, hipjoint, thigh, shin, foot, toe, twists=()):
    toe_kids = [end((0, 0, 0.05))]
    foot_kids = [node(toe, (0, -0.05, 0.14), None, toe_kids)] if toe else [end((0, -0.05, 0.18))]
    shin_kids = [node(foot, (0, -0.44, 0), "ankle", foot_kids)]
    shin_kids += [node(n, (0, -0.2, 0), None, [end((0, -0.05, 0))])
                  for n, p in twists if p == "shin"]
    thigh_kids = [node(shin, (0, -0.43, 0), "knee", shin_kids)]
    thigh_kids += [node(n, (0, -0.2, 0), None, [end((0, -0.05, 0))])
                   for n, p in twists if p == "thigh"]
    if hipjoint:
        return node(hipjoint, (0, 0, 0), None,
                    [node(thigh, (s * 0.1, -0.05, 0), "hip", thigh_kids)])
    return node(thigh, (s * 0.1, -0.05, 0), "hip", thigh_kids)


def chain(names, step, last_children, first_role=None, roles=None):
    """Joints `names` one above the other, `step` apart; the last gets `last_children`."""
    kids = last_children
    for k in reversed(range(len(names))):
        role = (roles or {}).get(names[k]) or (first_role if k == 0 else None)
        kids = [node(names[k], step if k else step, role, kids)]
    return kids[0]


def with_side(fmt, s):
    return None if fmt is None else fmt.replace("{S}", "Left" if s > 0 else "Right") \
        .replace("{s}", "l" if s > 0 else "r").replace("{X}", "L" if s > 0 else "R")


def side_names(items, s):
    return [with_side(n, s) if isinstance(n, str) or n is None else n for n in items]


# ---------------------------------------------------------------- the rigs

def cmu():
    p = ""
    arms = [arm(s, *side_names(["{S}Shoulder", "{S}Arm", "{S}ForeArm", "{S}Hand"], s),
                fingers=[[with_side("{S}FingerBase", s), "L" + "Fingers" if s > 0 else "RFingers"],
                         ["LThumb" if s > 0 else "RThumb"]]) for s in (1, -1)]
    neck = chain(["Neck", "Neck1", "Head"], (0, 0.06, 0), [end((0, 0.17, 0))])
    spine = chain(["LowerBack", "Spine", "Spine1"], (0, 0.4 / 3, 0), [neck] + arms,
                  first_role="spine")
    legs = [leg(s, with_side("{X}HipJoint", s), with_side("{S}UpLeg", s), with_side("{S}Leg", s),
                with_side("{S}Foot", s), with_side("{S}ToeBase", s)) for s in (1, -1)]
    del p
    return node("Hips", (0, 1.0, 0), "root", legs + [spine])


def mixamo():
    m = "mixamorig:"
    def fingers(s):
        S = "Left" if s > 0 else "Right"
        return [[f"{m}{S}Hand{f}{k}" for k in (1, 2, 3)] for f in ("Thumb", "Index", "Middle")]
    arms = [arm(s, f"{m}{with_side('{S}', s)}Shoulder", f"{m}{with_side('{S}', s)}Arm",
                f"{m}{with_side('{S}', s)}ForeArm", f"{m}{with_side('{S}', s)}Hand",
                fingers=fingers(s)) for s in (1, -1)]
    head = node(m + "Head", (0, 0.1, 0), None, [node(m + "HeadTop_End", (0, 0.17, 0), None,
                                                       [end((0, 0.02, 0))])])
    neck = node(m + "Neck", (0, 0.05, 0), None, [head])
    spine = chain([m + "Spine", m + "Spine1", m + "Spine2"], (0, 0.4 / 3, 0), [neck] + arms,
                  first_role="spine")
    legs = [leg(s, None, f"{m}{with_side('{S}', s)}UpLeg", f"{m}{with_side('{S}', s)}Leg",
                f"{m}{with_side('{S}', s)}Foot", f"{m}{with_side('{S}', s)}ToeBase")
            for s in (1, -1)]
    return node(m + "Hips", (0, 1.0, 0), "root", legs + [spine])


def rigify():
    def side(n, s):
        return n.replace(".X", ".L" if s > 0 else ".R")
    arms = []
    for s in (1, -1):
        upper = node(side("DEF-upper_arm.X", s), (s * 0.15, 0, 0), "shoulder", [
            node(side("DEF-upper_arm.X.001", s), (s * 0.135, 0, 0), None, [
                node(side("DEF-forearm.X", s), (s * 0.135, 0, 0), "elbow", [
                    node(side("DEF-forearm.X.001", s), (s * 0.125, 0, 0), None, [
                        node(side("DEF-hand.X", s), (s * 0.125, 0, 0), "hand", [
                            node(side("DEF-f_index.01.X", s), (s * 0.08, 0, 0.01), None, [
                                node(side("DEF-f_index.02.X", s), (s * 0.04, 0, 0), None,
                                     [end((s * 0.03, 0, 0))])]),
                            node(side("DEF-thumb.01.X", s), (s * 0.03, 0, 0.03), None,
                                 [end((s * 0.04, 0, 0.02))]),
                            node(side("ORG-palm.01.X", s), (s * 0.01, 0, 0), None,
                                 [end((s * 0.05, 0, 0))])])])])])])
        arms.append(node(side("DEF-shoulder.X", s), (s * 0.03, 0.05, 0), None, [upper]))
    head = chain(["DEF-spine.004", "DEF-spine.005", "DEF-spine.006"], (0, 0.06, 0),
                 [end((0, 0.17, 0))])
    spine = chain(["DEF-spine.001", "DEF-spine.002", "DEF-spine.003"], (0, 0.4 / 3, 0),
                  [head] + arms + [node("DEF-breast.L", (0.1, -0.1, 0.08), None, [end((0, 0, 0.05))]),
                                   node("DEF-breast.R", (-0.1, -0.1, 0.08), None, [end((0, 0, 0.05))])],
                  first_role="spine")
    legs = []
    for s in (1, -1):
        legs.append(node(side("DEF-thigh.X", s), (s * 0.1, -0.05, 0), "hip", [
            node(side("DEF-thigh.X.001", s), (0, -0.215, 0), None, [
                node(side("DEF-shin.X", s), (0, -0.215, 0), "knee", [
                    node(side("DEF-shin.X.001", s), (0, -0.22, 0), None, [
                        node(side("DEF-foot.X", s), (0, -0.22, 0), "ankle", [
                            node(side("DEF-toe.X", s), (0, -0.05, 0.14), None,
                                 [end((0, 0, 0.05))])])])])])]))
        legs.append(node(side("DEF-pelvis.X", s), (0, 0, 0), None, [end((s * 0.12, 0.05, 0.05))]))
    return node("DEF-spine", (0, 1.0, 0), "root", legs + [spine])


def biped():
    b = "Bip01 "
    arms = [arm(s, f"{b}{with_side('{X}', s)} Clavicle", f"{b}{with_side('{X}', s)} UpperArm",
                f"{b}{with_side('{X}', s)} Forearm", f"{b}{with_side('{X}', s)} Hand",
                fingers=[[f"{b}{with_side('{X}', s)} Finger0", f"{b}{with_side('{X}', s)} Finger01"],
                         [f"{b}{with_side('{X}', s)} Finger1", f"{b}{with_side('{X}', s)} Finger11"]],
                twists=[(f"{b}{with_side('{X}', s)} ForeTwist", "fore")]) for s in (1, -1)]
    # Biped hangs the clavicles and the head off the neck, the thighs off the first spine
    neck = node(b + "Neck", (0, 0.0, 0), None,
                [node(b + "Head", (0, 0.12, 0), None, [node(b + "HeadNub", (0, 0.17, 0), None,
                                                              [end((0, 0.01, 0))])])] + arms)
    legs = [leg(s, None, f"{b}{with_side('{X}', s)} Thigh", f"{b}{with_side('{X}', s)} Calf",
                f"{b}{with_side('{X}', s)} Foot", f"{b}{with_side('{X}', s)} Toe0")
            for s in (1, -1)]
    spine2 = chain([b + "Spine1", b + "Spine2"], (0, 0.15, 0), [neck])
    spine = node(b + "Spine", (0, 0.1, 0), "spine", legs_shift(legs, -0.1) + [spine2])
    pelvis = node(b + "Pelvis", (0, 0, 0), None, [spine])
    return node("Bip01", (0, 1.0, 0), "root", [pelvis])


def legs_shift(legs, dy):
    for lg in legs:
        x, y, z = lg["offset"]
        lg["offset"] = (x, y + dy, z)
    return legs


def unreal():
    def sd(n, s):
        return n.replace("_X", "_l" if s > 0 else "_r")
    arms = [arm(s, sd("clavicle_X", s), sd("upperarm_X", s), sd("lowerarm_X", s), sd("hand_X", s),
                fingers=[[sd("thumb_01_X", s), sd("thumb_02_X", s)],
                         [sd("index_01_X", s), sd("index_02_X", s), sd("index_03_X", s)],
                         [sd("middle_01_X", s), sd("middle_02_X", s)]],
                twists=[(sd("upperarm_twist_01_X", s), "upper"),
                        (sd("lowerarm_twist_01_X", s), "fore")]) for s in (1, -1)]
    head = node("neck_01", (0, 0.06, 0), None,
                [node("head", (0, 0.06, 0), None, [end((0, 0.17, 0))])])
    spine = chain(["spine_01", "spine_02", "spine_03"], (0, 0.4 / 3, 0), [head] + arms,
                  first_role="spine")
    legs = [leg(s, None, sd("thigh_X", s), sd("calf_X", s), sd("foot_X", s), sd("ball_X", s),
                twists=[(sd("thigh_twist_01_X", s), "thigh"), (sd("calf_twist_01_X", s), "shin")])
            for s in (1, -1)]
    pelvis = node("pelvis", (0, 1.0, 0), "root_child", legs + [spine])
    ik = node("ik_foot_root", (0, 0, 0), None,
              [node("ik_foot_l", (0.1, 0.08, 0.0), None, [end((0, 0, 0.05))]),
               node("ik_foot_r", (-0.1, 0.08, 0.0), None, [end((0, 0, 0.05))])])
    return node("root", (0, 0, 0), "root", [pelvis, ik])


def kinect():
    arms = []
    for s in (1, -1):
        S = "Left" if s > 0 else "Right"
        hand = node(f"Hand{S}", (s * 0.07, 0, 0), None,
                    [node(f"HandTip{S}", (s * 0.08, 0, 0), None, [end((s * 0.01, 0, 0))]),
                     node(f"Thumb{S}", (s * 0.02, 0, 0.05), None, [end((s * 0.01, 0, 0.01))])])
        arms.append(node(f"Shoulder{S}", (s * 0.18, 0, 0), "shoulder",
                         [node(f"Elbow{S}", (s * 0.27, 0, 0), "elbow",
                               [node(f"Wrist{S}", (s * 0.25, 0, 0), "hand", [hand])])]))
    head = node("Neck", (0, 0.08, 0), None, [node("Head", (0, 0.1, 0), None, [end((0, 0.12, 0))])])
    spine = node("SpineMid", (0, 0.25, 0), "spine",
                 [node("SpineShoulder", (0, 0.2, 0), None, [head] + arms)])
    legs = []
    for s in (1, -1):
        S = "Left" if s > 0 else "Right"
        legs.append(node(f"Hip{S}", (s * 0.1, -0.05, 0), "hip",
                         [node(f"Knee{S}", (0, -0.43, 0), "knee",
                               [node(f"Ankle{S}", (0, -0.44, 0), "ankle",
                                     [node(f"Foot{S}", (0, -0.05, 0.12), None,
                                           [end((0, 0, 0.05))])])])]))
    return node("SpineBase", (0, 1.0, 0), "root", legs + [spine])


def neuron():
    def fingers(S):
        return [[f"{S}HandThumb1", f"{S}HandThumb2", f"{S}HandThumb3"],
                [f"{S}InHandIndex", f"{S}HandIndex1", f"{S}HandIndex2"],
                [f"{S}InHandMiddle", f"{S}HandMiddle1", f"{S}HandMiddle2"]]
    arms = [arm(s, f"{S}Shoulder", f"{S}Arm", f"{S}ForeArm", f"{S}Hand", fingers=fingers(S),
                prop=("RightHandProp" if s < 0 else None))
            for s, S in ((-1, "Right"), (1, "Left"))]
    head = chain(["Neck", "Neck1", "Head"], (0, 0.06, 0), [end((0, 0.17, 0))])
    spine = chain(["Spine", "Spine1", "Spine2", "Spine3"], (0, 0.1, 0), [head] + arms,
                  first_role="spine")
    legs = [leg(s, None, f"{S}UpLeg", f"{S}Leg", f"{S}Foot", None)
            for s, S in ((-1, "Right"), (1, "Left"))]
    return node("Hips", (0, 1.0, 0), "root", legs + [spine])


def minimal():
    arms = [arm(s, with_side("{S}Collar", s), with_side("{S}UpperArm", s),
                with_side("{S}LowerArm", s), None) for s in (1, -1)]
    neck = node("Neck", (0, 0.1, 0), None, [end((0, 0.25, 0))])
    chest = node("Chest", (0, 0.2, 0), None, [neck] + arms)
    spine = node("Spine", (0, 0.2, 0), "spine", [chest])
    legs = [node(with_side("{S}UpperLeg", s), (s * 0.1, -0.05, 0), "hip",
                 [node(with_side("{S}LowerLeg", s), (0, -0.43, 0), "knee",
                       [node(with_side("{S}Foot", s), (0, -0.44, 0), "ankle",
                             [end((0, -0.05, 0.18))])])]) for s in (1, -1)]
    return node("Hips", (0, 1.0, 0), "root", legs + [spine])


def unnamed(right_first):
    """A CMU-like skeleton whose joints are called joint0, joint1, ...: the sides can only
    come from the rest pose."""
    sides = (-1, 1) if right_first else (1, -1)
    arms = [arm(s, "c", "u", "f", "h", fingers=[["a", "b"], ["t"]]) for s in sides]
    neck = chain(["n", "n1", "hd"], (0, 0.06, 0), [end((0, 0.17, 0))])
    spine = chain(["s0", "s1", "s2"], (0, 0.4 / 3, 0), [neck] + arms, first_role="spine")
    legs = [leg(s, None, "th", "sh", "ft", "to") for s in sides]
    root = node("hips", (0, 1.0, 0), "root", legs + [spine])
    counter = [0]
    def rename(n):
        if n["name"] is not None:
            n["name"] = f"joint{counter[0]}"
            counter[0] += 1
        for c in n["children"]:
            rename(c)
    rename(root)
    return root


def quadruped():
    def leg4(name, x, z):
        return node(name + "Upper", (x, -0.05, z), "hip",
                    [node(name + "Lower", (0, -0.28, 0), "knee",
                          [node(name + "Paw", (0, -0.27, 0), "ankle", [end((0, -0.02, 0.06))])])])
    front = [leg4("FrontLeft", 0.12, 0.0), leg4("FrontRight", -0.12, 0.0)]
    head = node("Neck", (0, 0.05, 0.1), None,
                [node("Head", (0, 0.2, 0.15), None, [end((0, 0.02, 0.2))])])
    chest = node("Chest", (0, 0, 0.4), None, [head] + front)
    spine = node("Spine", (0, 0, 0.4), "spine", [chest])
    tail = chain(["Tail1", "Tail2", "Tail3"], (0, 0.02, -0.15), [end((0, 0, -0.1))])
    back = [leg4("HindLeft", 0.12, 0.0), leg4("HindRight", -0.12, 0.0)]
    return node("Hips", (0, 0.6, 0), "root", back + [spine, tail])


# ---------------------------------------------------------------- motion and writing

def angles(role, s, t):
    """Canonical (Z, X, Y) rotation angles in degrees of a joint with `role` on side s."""
    w = 2 * math.pi / 1.6
    sw = math.sin(w * t)
    if role == "hip":
        return (0.0, -25 * s * sw, 0.0)
    if role == "knee":
        return (0.0, 15 + 15 * math.sin(w * t + 1 + (0 if s > 0 else math.pi)), 0.0)
    if role == "shoulder":
        return (-65 * s, 0.0, 25 * sw)
    if role == "elbow":
        return (0.0, 0.0, -s * (15 + 10 * sw))
    if role == "spine":
        return (0.0, 0.0, 4 * sw)
    if role == "root":
        return (0.0, 0.0, 5 * sw)
    return (0.0, 0.0, 0.0)


def flatten(root):
    """Joints in file order as (node, side sign, depth)."""
    out = []
    def walk(n, depth, x):
        side = 1 if x > 1e-9 else (-1 if x < -1e-9 else 0)
        out.append((n, side, depth))
        for c in n["children"]:
            walk(c, depth + 1, x + c["offset"][0])
    walk(root, 0, root["offset"][0])
    return out


def to_file(v, axes, scale):
    out = [0.0, 0.0, 0.0]
    for k, a in enumerate("xyz"):
        i, sign = axes[a]
        out[i] += sign * v[k] / scale
    return out


def rot_channels(axes):
    """File channel names and signs for the canonical Z, X, Y rotations."""
    return [(AXES[axes[a][0]] + "rotation", axes[a][1]) for a in "zxy"]


def write(path, root, axes, scale, quadruped_walk=False):
    rc = rot_channels(axes)
    fmt = lambda v: " ".join(f"{c:.6f}" for c in v)
    lines = ["HIERARCHY"]
    def emit(n, depth, is_root):
        ind = "\t" * depth
        off = to_file(n["offset"], axes, scale)
        if n["name"] is None:
            lines.extend([f"{ind}End Site", f"{ind}{{", f"{ind}\tOFFSET {fmt(off)}", f"{ind}}}"])
            return
        lines.append(f"{ind}{'ROOT' if is_root else 'JOINT'} {n['name']}")
        lines.append(f"{ind}{{")
        lines.append(f"{ind}\tOFFSET {fmt(off)}")
        rots = " ".join(c for c, _ in rc)
        if is_root:
            pos = " ".join(AXES[i] + "position" for i in range(3))
            lines.append(f"{ind}\tCHANNELS 6 {pos} {rots}")
        else:
            lines.append(f"{ind}\tCHANNELS 3 {rots}")
        for c in n["children"]:
            emit(c, depth + 1, False)
        lines.append(f"{ind}}}")
    emit(root, 0, True)
    joints = [(n, s) for n, s, _ in flatten(root) if n["name"] is not None]
    lines += ["MOTION", f"Frames: {FRAMES}", f"Frame Time: {1 / FPS:.6f}"]
    base = root["offset"]
    for f in range(FRAMES):
        t = f / FPS
        row = []
        for n, s in joints:
            if n is root:
                p = (base[0], base[1] + 0.02 * math.sin(4 * math.pi * t / 1.6),
                     base[2] + (0.0 if quadruped_walk else 0.6 * t))
                row += to_file(p, axes, scale)
            role = n["role"]
            if quadruped_walk and role in ("shoulder", "elbow"):
                role = None
            a = angles(role, s, t)
            if quadruped_walk and n["role"] == "hip":
                a = (0.0, 20 * math.sin(2 * math.pi * t / 1.6 + (0 if s > 0 else math.pi)
                                       + (math.pi / 2 if "Front" in n["name"] else 0)), 0.0)
            row += [sign * v for (_, sign), v in zip(rc, a)]
        lines.append(" ".join(f"{v:.4f}" for v in row))
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")


CMU_UNIT = 0.0254 / 0.45
RIGS = [
    ("cmu.bvh", cmu, Y_UP, CMU_UNIT),
    ("mixamo.bvh", mixamo, Y_UP, 0.01),
    ("rigify.bvh", rigify, Y_UP, 1.0),
    ("biped.bvh", biped, Z_UP, 0.0254),
    ("unreal.bvh", unreal, Z_UP_FWD, 0.01),
    ("kinect_v2.bvh", kinect, Y_UP_BACK, 1.0),
    ("neuron.bvh", neuron, Y_UP, 0.01),
    ("minimal_16.bvh", minimal, Y_UP, 0.01),
    ("unnamed_y_up.bvh", lambda: unnamed(False), Y_UP, 0.01),
    ("unnamed_facing_back.bvh", lambda: unnamed(True), Y_UP_BACK, 0.01),
    ("unnamed_z_up.bvh", lambda: unnamed(True), Z_UP_FWD, 0.01),
    ("quadruped.bvh", quadruped, Y_UP, 0.01),
]

if __name__ == "__main__":
    for name, build, axes, scale in RIGS:
        write(os.path.join(HERE, name), build(), axes, scale, quadruped_walk=(build is quadruped))
        print(name)
