#!/usr/bin/env python3
"""Checks that reference/generate.py reproduces the committed corpus.

    reference/.venv/bin/python reference/compare.py                 # regenerate into a temp
                                                                    # folder, then compare
    reference/.venv/bin/python reference/compare.py --fresh DIR     # compare DIR instead

Compares every case JSON field by field with the tolerances below, and the input files
(OBJ, raw f64 grids, STL, 3MF) by their numbers. Prints each difference and exits 1 if there
is any, 0 if there is none.
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import re
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent

# (pattern over "case/path.json:field.path", rel, abs, why). The first match wins; list
# indices in the field path are written as [*] here. Floats that match nothing get DEFAULT.
DEFAULT = (1e-9, 1e-12,
           "pinned versions regenerate bit-identical on one machine; on another CPU numpy's "
           "SIMD loops (sqrt, sin, sums) may differ in the last bits, amplified a little by "
           "sums and iterations")
RULES = [
    ("swept/*:*_volume_dense", 1e-6, 0.0,
     "contouring a sampled distance field: a grid value within rounding of zero can change "
     "a cube's case (seen: 3e-8 relative after reordering the distance formula)"),
    ("swept/*:libigl_*", 1e-6, 0.0, "libigl contours a sampled field too (as above)"),
    ("swept/*:dense_relative_error_vs_analytic", 0.0, 1e-6, "follows the dense volume"),
    ("swept/*:continuous_signed_distance[*]", 0.0, 1e-9,
     "bounded scalar minimisation stopped at xatol=1e-12 in time"),
    ("grids/*:skimage.*", 1e-6, 1e-9, "scikit-image computes in float32"),
    ("*:samples.winding_number[*]", 0.0, 1e-10,
     "a sum of solid angles with atan2: absolute, since 0 is a common value"),
    ("*:samples.*", 1e-9, 1e-12, "point queries on fixed points"),
    ("smoothing/*:positions*", 1e-9, 1e-12, "sparse products in a fixed order"),
]


def rule_for(key: str):
    # write list indices as [*] so the patterns can name them
    generic = re.sub(r"\[\d+\]", "[*]", key)
    for pat, rel, ab, why in RULES:
        if fnmatch.fnmatchcase(generic, pat) or fnmatch.fnmatchcase(generic, pat + "[*]") \
                or fnmatch.fnmatchcase(generic, pat + "[*][*]"):
            return rel, ab, why
    return DEFAULT


def compare_values(case: str, path: str, a, b, diffs: list) -> None:
    key = f"{case}:{path}"
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            sub = f"{path}.{k}" if path else k
            if k not in a or k not in b:
                diffs.append(f"{case}:{sub}: present in only one of the two")
                continue
            compare_values(case, sub, a[k], b[k], diffs)
        return
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diffs.append(f"{key}: length {len(a)} != {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b)):
            compare_values(case, f"{path}[{i}]", x, y, diffs)
        return
    both_num = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (a, b))
    if both_num and (isinstance(a, float) or isinstance(b, float)):
        rel, ab, why = rule_for(key)
        tol = ab + rel * max(abs(a), abs(b))
        if abs(a - b) > tol:
            diffs.append(f"{key}: {a!r} != {b!r} (|diff| {abs(a - b):.3g} > {tol:.3g}: {why})")
        return
    if type(a) is not type(b) or a != b:
        diffs.append(f"{key}: {a!r} != {b!r} (exact)")


def read_obj_numbers(path: Path):
    V, F = [], []
    for line in path.read_text(encoding="utf-8").splitlines():
        p = line.split()
        if p and p[0] == "v":
            V.append([float(x) for x in p[1:4]])
        elif p and p[0] == "f":
            F.append([int(x.split("/")[0]) for x in p[1:]])
    return np.array(V, dtype=np.float64), F


def compare_inputs(rel: str, a: Path, b: Path, diffs: list) -> None:
    suffix = a.suffix.lower()
    if suffix == ".obj":
        Va, Fa = read_obj_numbers(a)
        Vb, Fb = read_obj_numbers(b)
        if Fa != Fb or Va.shape != Vb.shape:
            diffs.append(f"{rel}: faces or vertex count differ")
        elif not np.allclose(Va, Vb, rtol=1e-12, atol=1e-15):
            diffs.append(f"{rel}: vertices differ by {np.abs(Va - Vb).max():.3g}")
    elif suffix == ".f64":
        xa = np.frombuffer(a.read_bytes(), dtype="<f8")
        xb = np.frombuffer(b.read_bytes(), dtype="<f8")
        if xa.shape != xb.shape or not np.allclose(xa, xb, rtol=1e-12, atol=1e-15):
            diffs.append(f"{rel}: grid values differ")
    elif suffix == ".stl":
        ra, rb = a.read_bytes(), b.read_bytes()
        if len(ra) != len(rb):
            diffs.append(f"{rel}: sizes differ")
        else:
            dt = [("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")]
            sa = np.frombuffer(ra[84:], dtype=dt)["v"]
            sb = np.frombuffer(rb[84:], dtype=dt)["v"]
            # float32 of float64 closed forms: one float32 ulp apart at most
            if not np.allclose(sa, sb, rtol=2**-22, atol=1e-30):
                diffs.append(f"{rel}: STL vertices differ")
    elif suffix == ".3mf":
        with zipfile.ZipFile(a) as za, zipfile.ZipFile(b) as zb:
            if sorted(za.namelist()) != sorted(zb.namelist()):
                diffs.append(f"{rel}: 3MF parts differ")
                return
            for n in za.namelist():
                if za.read(n) != zb.read(n):
                    diffs.append(f"{rel}: 3MF part {n} differs")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--committed", type=Path, default=HERE / "corpus")
    ap.add_argument("--fresh", type=Path, default=None,
                    help="a corpus written by generate.py --out; default: generate one now")
    args = ap.parse_args(argv)
    tmp = None
    fresh = args.fresh
    if fresh is None:
        tmp = tempfile.TemporaryDirectory(prefix="mosculp-reference-")
        fresh = Path(tmp.name) / "corpus"
        subprocess.run([sys.executable, str(HERE / "generate.py"), "--out", str(fresh)],
                       check=True)
    committed = args.committed
    diffs: list[str] = []
    files_c = {p.relative_to(committed).as_posix() for p in committed.rglob("*") if p.is_file()}
    files_f = {p.relative_to(fresh).as_posix() for p in fresh.rglob("*") if p.is_file()}
    for only, where in ((files_c - files_f, "committed"), (files_f - files_c, "fresh")):
        for rel in sorted(only):
            diffs.append(f"{rel}: only in the {where} corpus")
    n_cases = 0
    for rel in sorted(files_c & files_f):
        a, b = committed / rel, fresh / rel
        if rel.endswith(".json"):
            ja = json.loads(a.read_text(encoding="utf-8"))
            jb = json.loads(b.read_text(encoding="utf-8"))
            compare_values(rel, "", ja, jb, diffs)
            n_cases += rel != "index.json"
        else:
            compare_inputs(rel, a, b, diffs)
    for d in diffs:
        print(d)
    print(f"compare: {n_cases} cases, {len(files_c & files_f)} files, {len(diffs)} differences")
    if tmp is not None:
        tmp.cleanup()
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
