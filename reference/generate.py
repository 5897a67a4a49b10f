#!/usr/bin/env python3
"""Reference results for mosculp's geometry, computed with independent libraries.

Writes a corpus of inputs (OBJ/STL/3MF meshes, raw f64 grids) and, beside each input, a JSON
file with what trimesh, libigl, manifold3d, scipy (qhull), scikit-image and lib3mf compute for
it. The Rust tests (tests/reference_*.rs) read the committed corpus, so they need no Python.

    reference/.venv/bin/python reference/generate.py            # rewrite reference/corpus
    reference/.venv/bin/python reference/generate.py --out DIR  # write a fresh copy to DIR

Everything is deterministic: meshes are built from closed forms with Python's float64 math,
random numbers come from numpy's PCG64 with fixed seeds, and floats are written with repr()
(shortest round-trip form), so Rust reads exactly the numbers the references were computed
from. reference/compare.py checks that a fresh run reproduces the committed JSON.

Layout of the corpus (paths in a case's JSON are relative to that JSON's folder):
    meshes/NAME.obj + NAME.json     analytic and awkward meshes: metrics, hull, samples
    stl/NAME.stl + NAME.json        binary STL triangle soups: metrics after merging vertices
    booleans/NAME.json              manifold3d union/intersection/difference of two meshes
    grids/NAME.f64 + NAME.json      scalar grids (raw little-endian f64, x fastest) and their
                                    marching cubes (libigl, scikit-image)
    smoothing/NAME.json             uniform Laplacian and Taubin smoothing of a mesh
    swept/NAME.json                 swept volume of a moving capsule
    threemf/NAME.3mf + NAME.json    lib3mf-written 3MF files and lib3mf's reading of them
    rust/NAME.{obj,stl,3mf} + .json meshes written by the Rust side (hook: whatever is there)
    human/NAME.f64 + NAME.json      numpy skinning of the bundled human body (human_lbs.py)
    index.json                      the list of cases and the library versions
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import sys
import time
import zlib
from importlib import metadata
from pathlib import Path

import numpy as np

import human_lbs  # reference/human_lbs.py: numpy skinning of the bundled human body

HERE = Path(__file__).resolve().parent
DEFAULT_OUT = HERE / "corpus"
SCHEMA = 1
LIBRARIES = ["trimesh", "manifold3d", "libigl", "lib3mf", "numpy", "scipy", "scikit-image"]


# --------------------------------------------------------------------------------------------
# Small utilities
# --------------------------------------------------------------------------------------------


def seed_for(name: str) -> int:
    """A fixed seed per case name (crc32 is stable across platforms and runs)."""
    return zlib.crc32(name.encode("utf-8"))


def to_json(x):
    """Converts numpy values to plain Python for json (floats stay exact through repr)."""
    if isinstance(x, dict):
        return {str(k): to_json(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [to_json(v) for v in x]
    if isinstance(x, np.ndarray):
        return to_json(x.tolist())
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        f = float(x)
        if not math.isfinite(f):
            raise ValueError(f"non-finite float in reference output: {f}")
        return f
    return x


def write_json(path: Path, obj) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(to_json(obj), indent=1, sort_keys=True)
    path.write_text(text + "\n", encoding="utf-8")


def write_obj(path: Path, V: np.ndarray, F: np.ndarray, comment: str) -> None:
    """OBJ with only `v` and `f` lines; coordinates as repr floats (exact round trip)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = [f"# mosculp reference corpus: {comment}"]
    for x, y, z in V.tolist():
        lines.append(f"v {float(x)!r} {float(y)!r} {float(z)!r}")
    for a, b, c in F.tolist():
        lines.append(f"f {a + 1} {b + 1} {c + 1}")
    path.write_text("\n".join(lines) + "\n", encoding="ascii")


def read_obj(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Reads an OBJ the way the Rust side must: positions and triangles, in file order.

    trimesh is used (process=False keeps the vertices as they are: its merging would break
    manifold meshes); the result is checked against a plain parse so the arrays are exactly
    the file's numbers.
    """
    import trimesh

    V_plain, F_plain = [], []
    for line in path.read_text(encoding="utf-8").splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            V_plain.append([float(p) for p in parts[1:4]])
        elif parts[0] == "f":
            idx = [int(p.split("/")[0]) for p in parts[1:]]
            for k in range(1, len(idx) - 1):
                F_plain.append([idx[0] - 1, idx[k] - 1, idx[k + 1] - 1])
    V_plain = np.array(V_plain, dtype=np.float64).reshape(-1, 3)
    F_plain = np.array(F_plain, dtype=np.int64).reshape(-1, 3)
    tm = trimesh.load(str(path), process=False, force="mesh")
    V = np.asarray(tm.vertices, dtype=np.float64)
    F = np.asarray(tm.faces, dtype=np.int64)
    if V.shape == V_plain.shape and np.array_equal(V, V_plain) and np.array_equal(F, F_plain):
        return V, F
    # trimesh drops unreferenced vertices; the plain parse is then the file's truth.
    return V_plain, F_plain


def trimesh_of(V, F):
    import trimesh

    return trimesh.Trimesh(vertices=V, faces=F, process=False, validate=False)


# --------------------------------------------------------------------------------------------
# Mesh builders (closed forms, float64, deterministic)
# --------------------------------------------------------------------------------------------


def orient_outward(V: np.ndarray, F: np.ndarray, outward) -> np.ndarray:
    """Flips each triangle whose normal points against outward(centroid)."""
    F = F.copy()
    tri = V[F]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    c = tri.mean(axis=1)
    o = np.array([outward(p) for p in c])
    flip = np.einsum("ij,ij->i", n, o) < 0
    F[flip] = F[flip][:, ::-1]
    return F


def orient_closed(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Orients a closed mesh consistently (libigl's BFS), then outward (positive volume) per
    component."""
    import igl

    FF, C = igl.bfs_orient(np.ascontiguousarray(F, dtype=np.int64))
    FF = FF.copy()
    tri = V[FF]
    vol6 = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))
    for c in np.unique(C):
        if vol6[C == c].sum() < 0:
            FF[C == c] = FF[C == c][:, ::-1]
    return FF


def box(lo, hi):
    """Axis-aligned box, 8 vertices (index = x + 2y + 4z bits), 12 outward triangles."""
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    V = np.array(
        [[(hi if (i >> k) & 1 else lo)[k] for k in range(3)] for i in range(8)], dtype=np.float64
    )
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    F = []
    for a, b, c, d in quads:
        F += [[a, b, c], [a, c, d]]
    F = np.array(F, dtype=np.int64)
    centre = (lo + hi) / 2
    return V, orient_outward(V, F, lambda p: p - centre)


def icosphere(radius: float, subdivisions: int, centre=(0.0, 0.0, 0.0)):
    """Subdivided icosahedron projected onto a sphere."""
    phi = (1.0 + math.sqrt(5.0)) / 2.0
    base = []
    for a in (-1.0, 1.0):
        for b in (-phi, phi):
            base += [(0.0, a, b), (a, b, 0.0), (b, 0.0, a)]
    verts = [np.array(p) / math.sqrt(sum(q * q for q in p)) for p in base]
    # faces: all triples of mutually adjacent vertices (edge length 2 before normalising)
    P = np.array(base)
    faces = []
    n = len(P)
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                if all(
                    abs(np.linalg.norm(P[x] - P[y]) - 2.0) < 1e-9 for x, y in ((i, j), (j, k), (i, k))
                ):
                    faces.append([i, j, k])
    V = np.array(verts)
    F = np.array(faces, dtype=np.int64)
    F = orient_outward(V, F, lambda p: p)
    for _ in range(subdivisions):
        cache = {}
        vl = [v for v in V]

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = (vl[a] + vl[b]) / 2.0
                vl.append(m / math.sqrt(float(m @ m)))
                cache[key] = len(vl) - 1
            return cache[key]

        nf = []
        for a, b, c in F.tolist():
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        V = np.array(vl)
        F = np.array(nf, dtype=np.int64)
    return V * radius + np.asarray(centre), F


def torus(R: float, r: float, nu: int, nv: int, centre=(0.0, 0.0, 0.0), axis="z"):
    """Torus around the z (or x) axis: nu segments around the ring, nv around the tube."""
    V = []
    for i in range(nu):
        u = 2.0 * math.pi * i / nu
        for j in range(nv):
            v = 2.0 * math.pi * j / nv
            ring = R + r * math.cos(v)
            V.append([ring * math.cos(u), ring * math.sin(u), r * math.sin(v)])
    V = np.array(V)
    F = []
    for i in range(nu):
        for j in range(nv):
            a = i * nv + j
            b = ((i + 1) % nu) * nv + j
            c = ((i + 1) % nu) * nv + (j + 1) % nv
            d = i * nv + (j + 1) % nv
            F += [[a, b, c], [a, c, d]]
    F = np.array(F, dtype=np.int64)

    def outward(p):
        q = np.array([p[0], p[1], 0.0])
        q = q / np.linalg.norm(q) * R
        return p - q

    F = orient_outward(V, F, outward)
    if axis == "x":  # (x, y, z) -> (z, x, y): ring around the x axis
        V = V[:, [2, 0, 1]]
    return V + np.asarray(centre), F


def capsule(radius: float, length: float, n_around: int, n_rings: int):
    """Capsule around the z axis: segment from (0,0,-length/2) to (0,0,length/2)."""
    h = length / 2.0
    V = [[0.0, 0.0, -h - radius]]
    rings = []
    for k in range(1, n_rings + 1):  # lower hemisphere, from the pole up to the equator
        rings.append((-h, -math.pi / 2 + (math.pi / 2) * k / n_rings))
    for k in range(0, n_rings):  # upper hemisphere, equator up to (not including) the pole
        rings.append((h, (math.pi / 2) * k / n_rings))
    for zc, lat in rings:
        for i in range(n_around):
            t = 2.0 * math.pi * i / n_around
            V.append([radius * math.cos(lat) * math.cos(t), radius * math.cos(lat) * math.sin(t),
                      zc + radius * math.sin(lat)])
    V.append([0.0, 0.0, h + radius])
    V = np.array(V)
    nr = len(rings)
    F = []
    for i in range(n_around):
        F.append([0, 1 + (i + 1) % n_around, 1 + i])
    for k in range(nr - 1):
        for i in range(n_around):
            a = 1 + k * n_around + i
            b = 1 + k * n_around + (i + 1) % n_around
            c = 1 + (k + 1) * n_around + (i + 1) % n_around
            d = 1 + (k + 1) * n_around + i
            F += [[a, b, c], [a, c, d]]
    top = len(V) - 1
    last = 1 + (nr - 1) * n_around
    for i in range(n_around):
        F.append([top, last + i, last + (i + 1) % n_around])
    F = np.array(F, dtype=np.int64)

    def outward(p):
        z = min(max(p[2], -h), h)
        return p - np.array([0.0, 0.0, z])

    return V, orient_outward(V, F, outward)


def cylinder(radius: float, height: float, n: int):
    """Closed cylinder around z from z=0 to z=height, with centre vertices on the caps."""
    V = [[0.0, 0.0, 0.0], [0.0, 0.0, height]]
    for z in (0.0, height):
        for i in range(n):
            t = 2.0 * math.pi * i / n
            V.append([radius * math.cos(t), radius * math.sin(t), z])
    V = np.array(V)
    F = []
    for i in range(n):
        j = (i + 1) % n
        F += [[0, 2 + i, 2 + j], [1, 2 + n + i, 2 + n + j]]
        F += [[2 + i, 2 + j, 2 + n + j], [2 + i, 2 + n + j, 2 + n + i]]
    F = np.array(F, dtype=np.int64)

    def outward(p):
        if p[2] < 1e-12:
            return np.array([0.0, 0.0, -1.0])
        if p[2] > height - 1e-12:
            return np.array([0.0, 0.0, 1.0])
        return np.array([p[0], p[1], 0.0])

    return V, orient_outward(V, F, outward)


def square_frame(outer: float, inner: float, thickness: float):
    """A square picture frame (genus 1) from 16 vertices: outer/inner squares at two heights."""
    V = []
    for z in (0.0, thickness):
        for s in (outer, inner):
            V += [[-s, -s, z], [s, -s, z], [s, s, z], [-s, s, z]]
    V = np.array(V, dtype=np.float64)
    # index: layer*8 + (0 outer | 4 inner) + corner
    def idx(layer, ring, c):
        return layer * 8 + ring * 4 + (c % 4)

    F = []
    for c in range(4):
        # bottom annulus (z=0), top annulus, outer wall, inner wall
        for layer in (0, 1):
            a, b = idx(layer, 0, c), idx(layer, 0, c + 1)
            d, e = idx(layer, 1, c), idx(layer, 1, c + 1)
            F += [[a, b, e], [a, e, d]]
        for ring in (0, 1):
            a, b = idx(0, ring, c), idx(0, ring, c + 1)
            d, e = idx(1, ring, c), idx(1, ring, c + 1)
            F += [[a, b, e], [a, e, d]]
    F = np.array(F, dtype=np.int64)
    return V, orient_closed(V, F)


def concat(*meshes):
    Vs, Fs, off = [], [], 0
    for V, F in meshes:
        Vs.append(V)
        Fs.append(F + off)
        off += len(V)
    return np.vstack(Vs), np.vstack(Fs)


# --------------------------------------------------------------------------------------------
# Mesh facts (trimesh, libigl, manifold3d, scipy)
# --------------------------------------------------------------------------------------------


def det_volume(V, F):
    """Signed volume about the origin: sum of det(v0, v1, v2) / 6 (for open meshes too)."""
    tri = V[F]
    return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6)


def undirected_edges(F):
    e = np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    e = np.sort(e, axis=1)
    u, counts = np.unique(e, axis=0, return_counts=True)
    return u, counts


def components(F, n_vertices, by="vertex"):
    """Connected components of the triangles: sharing a vertex, or sharing an edge."""
    import scipy.sparse as sps
    from scipy.sparse.csgraph import connected_components

    if len(F) == 0:
        return 0
    m = len(F)
    if by == "vertex":
        rows = np.repeat(np.arange(m), 3)
        cols = F.ravel() + m  # bipartite graph triangle <-> vertex
        n = m + n_vertices
    else:
        e = np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
        _, inv = np.unique(e, axis=0, return_inverse=True)
        rows = np.tile(np.arange(m), 3)
        cols = inv.ravel() + m
        n = m + int(inv.max()) + 1
    A = sps.coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    _, labels = connected_components(A, directed=False)
    return int(len(np.unique(labels[:m])))


def manifold_of(V, F):
    import manifold3d as m3

    mesh = m3.Mesh64(vert_properties=np.ascontiguousarray(V, dtype=np.float64),
                     tri_verts=np.ascontiguousarray(F, dtype=np.uint64))
    return m3.Manifold(mesh)


def weld_exact(V, F):
    """Merges vertices with bit-identical positions; new indices in first-occurrence order.
    (Keeps every triangle and vertex: see weld_clean for the full weld.)"""
    _, first, inv = np.unique(V, axis=0, return_index=True, return_inverse=True)
    inv = inv.ravel()
    order = np.argsort(first, kind="stable")  # unique rows sorted by first occurrence
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    newV = V[np.sort(first)]
    newF = rank[inv][F]
    return newV, newF


def weld_clean(V, F):
    """The full weld: merge exact duplicates (first occurrence kept), drop the triangles that
    collapse (a repeated index), then drop unreferenced vertices keeping their order."""
    import trimesh

    Vw, Fw = weld_exact(V, F)
    keep = (Fw[:, 0] != Fw[:, 1]) & (Fw[:, 1] != Fw[:, 2]) & (Fw[:, 0] != Fw[:, 2])
    t = trimesh_of(Vw, Fw[keep])
    t.remove_unreferenced_vertices()
    return np.asarray(t.vertices, dtype=np.float64), np.asarray(t.faces, dtype=np.int64)


def sample_points(name, V, F, count=48):
    """Fixed query points around a mesh: seeded uniform in the padded bounding box, plus the
    box centre; points within 1e-3 of the diagonal from the surface are dropped (the sign and
    the winding number jump there, so a reference would test rounding, not geometry)."""
    import igl

    rng = np.random.default_rng(seed_for(name))
    lo, hi = V.min(axis=0), V.max(axis=0)
    diag = float(np.linalg.norm(hi - lo))
    pad = 0.25 * (hi - lo) + 0.05 * diag
    cand = rng.uniform(lo - pad, hi + pad, size=(4 * count, 3))
    cand = np.vstack([(lo + hi) / 2, cand])
    d2, _, _ = igl.point_mesh_squared_distance(cand, V, F)
    keep = np.sqrt(d2) > 1e-3 * diag
    return cand[keep][:count]


def distance_samples(name, V, F):
    """Unsigned distance (libigl), generalised winding number (libigl, exact), and the signed
    distance that mosculp uses: unsigned distance, negative where the winding number > 0.5."""
    import igl

    P = sample_points(name, V, F)
    ud, _, _, _ = igl.signed_distance(P, V, F, sign_type=igl.SIGNED_DISTANCE_TYPE_UNSIGNED)
    # libigl's closest points are not kept: where the nearest point is not unique (the centre
    # of a sphere, sample 0) which one it returns depends on its tree's traversal, so a fresh
    # run on another machine need not give the same one, and no test reads them.
    d2, _, _ = igl.point_mesh_squared_distance(P, V, F)
    assert np.allclose(ud, np.sqrt(d2), rtol=1e-12, atol=1e-15)
    w = igl.winding_number(V, F, P)
    sd = np.where(w > 0.5, -ud, ud)
    out = {
        "points": P,
        "unsigned_distance": ud,
        "winding_number": w,
        "signed_distance": sd,
    }
    return out


def mesh_facts(name, V, F, with_samples=True):
    """Every metric the Rust mesh module reports, from the libraries (cross-checked)."""
    import igl
    from scipy.spatial import ConvexHull

    tm = trimesh_of(V, F)
    u, counts = undirected_edges(F)
    referenced = np.unique(F.ravel())
    tri = V[F]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    zero_area = int(np.sum(np.all(cross == 0.0, axis=1)))

    # signed volume about the origin (divergence theorem): sum of det(v0, v1, v2) / 6; for an
    # open mesh it depends on the origin, and that is what it is defined as here
    volume = det_volume(V, F)
    if tm.is_watertight and tm.is_winding_consistent:  # trimesh (its own integral) agrees
        scale = float(np.abs(V).max()) ** 3 + 1e-300
        assert abs(volume - float(tm.volume)) <= 1e-12 * scale, (name, volume, tm.volume)
    area = float(tm.area)
    assert abs(area - float(igl.doublearea(V, F).sum() / 2)) <= 1e-12 * max(area, 1e-300)

    # Euler characteristic over the referenced vertices (trimesh's and libigl's definition)
    euler = int(tm.euler_number)
    n_edges = len(u)
    assert euler == len(referenced) - n_edges + len(F), (name, euler)
    if len(referenced) == len(V):  # libigl counts vertices 0..max index, referenced or not
        assert euler == int(igl.euler_characteristic(F)), (name, euler)
    c_vertex = components(F, len(V), "vertex")
    c_edge = components(F, len(V), "edge")
    assert c_vertex == int(tm.body_count) or len(referenced) != len(V), (name, c_vertex, tm.body_count)

    facts = {
        "vertex_count": len(V),
        "triangle_count": len(F),
        "referenced_vertex_count": len(referenced),
        "edge_count": n_edges,
        "boundary_edge_count": int(np.sum(counts == 1)),
        "nonmanifold_edge_count": int(np.sum(counts > 2)),
        "zero_area_triangle_count": zero_area,
        "signed_volume": volume,
        "area": area,
        "euler_characteristic": euler,
        "components_by_vertex": c_vertex,
        "components_by_edge": c_edge,
        "is_watertight": bool(tm.is_watertight),
        "is_winding_consistent": bool(tm.is_winding_consistent),
        # no edge has more than two triangles (the usual meaning; libigl's is_edge_manifold
        # also asks the two to be oppositely oriented, so it is stored apart)
        "is_edge_manifold": bool(np.all(counts <= 2)),
        "libigl_is_edge_manifold": bool(igl.is_edge_manifold(F)[0]),
        "is_vertex_manifold": bool(np.all(igl.is_vertex_manifold(F)[referenced])),
        "bbox_min": V[referenced].min(axis=0),
        "bbox_max": V[referenced].max(axis=0),
        "convex_hull_volume": float(ConvexHull(V[referenced]).volume),
    }

    man = manifold_of(V, F)
    status = str(man.status()).split(".")[-1]
    facts["manifold3d_status"] = status
    two_manifold = (facts["is_watertight"] and facts["is_winding_consistent"]
                    and facts["libigl_is_edge_manifold"] and facts["is_vertex_manifold"])
    # manifold3d also accepts meshes with non-manifold edges or vertices (it splits them), so
    # its genus is that of another surface there: record it for closed 2-manifolds only
    if two_manifold and status == "NoError" and not man.is_empty():
        facts["genus"] = int(man.genus())
        facts["manifold3d_volume"] = float(man.volume())
        facts["manifold3d_area"] = float(man.surface_area())
        # manifold3d's genus is 1 - chi/2 for the whole mesh (so -1 for two spheres); the sum
        # of the components' genera is C - chi/2 (closed orientable components)
        assert facts["genus"] == 1 - euler // 2, (name, facts["genus"], euler)
        facts["genus_sum_of_components"] = c_edge - euler // 2
        assert abs(man.volume() - volume) <= 1e-9 * abs(volume), (name, man.volume(), volume)
    else:
        facts["genus"] = None
        facts["genus_sum_of_components"] = None

    Vw, Fw = weld_clean(V, F)
    if len(Vw) != len(V) or len(Fw) != len(F):
        tw = trimesh_of(Vw, Fw)
        facts["welded"] = {
            "what": "exact duplicates merged, collapsed triangles and unused vertices dropped",
            "vertex_count": len(Vw),
            "triangle_count": len(Fw),
            "euler_characteristic": int(tw.euler_number),
            "components_by_vertex": components(Fw, len(Vw), "vertex"),
            "components_by_edge": components(Fw, len(Vw), "edge"),
            "is_watertight": bool(tw.is_watertight),
            "is_winding_consistent": bool(tw.is_winding_consistent),
            "is_edge_manifold": bool(np.all(undirected_edges(Fw)[1] <= 2)),
        }
    if with_samples:
        facts["samples"] = distance_samples(name, V, F)
    return facts


# --------------------------------------------------------------------------------------------
# The corpus
# --------------------------------------------------------------------------------------------


class Corpus:
    def __init__(self, out: Path):
        self.out = out
        self.cases = []

    def add(self, rel_json: str, kind: str, description: str, inputs: dict, expected: dict):
        path = self.out / rel_json
        write_json(
            path,
            {
                "schema": SCHEMA,
                "case": Path(rel_json).stem,
                "kind": kind,
                "description": description,
                "input": inputs,
                "expected": expected,
            },
        )
        self.cases.append({"json": rel_json, "kind": kind})


def build_meshes():
    """name -> (V, F, description). Analytic shapes first, then awkward ones."""
    M = {}
    M["cube_unit"] = (*box([0, 0, 0], [1, 1, 1]), "unit cube [0,1]^3, 12 triangles")
    M["cube_offset"] = (*box([0.5, 0.5, 0.5], [1.5, 1.5, 1.5]), "unit cube moved by (0.5,0.5,0.5)")
    M["box_touch_a"] = (*box([0, 0, 0], [1, 1, 1]), "box A of a touching pair")
    M["box_touch_b"] = (*box([1, 0.25, 0.25], [2, 0.75, 0.75]), "box B, touching A on the face x=1")
    M["two_touching_boxes"] = (
        *concat(M["box_touch_a"][:2], M["box_touch_b"][:2]),
        "boxes A and B in one mesh, own vertices (not welded), touching on x=1",
    )
    M["thin_sheet"] = (*box([0, 0, 0], [1, 0.5, 1e-3]), "closed sheet 1 x 0.5 x 0.001")
    M["sphere_ico1"] = (*icosphere(1.0, 1), "icosphere r=1, 1 subdivision (80 triangles)")
    M["sphere_ico3"] = (*icosphere(1.0, 3), "icosphere r=1, 3 subdivisions (1280 triangles)")
    M["sphere_small"] = (*icosphere(0.6, 2, centre=(0.1, -0.05, 0.2)), "icosphere r=0.6 off centre")
    M["torus"] = (*torus(1.0, 0.3, 32, 16), "torus R=1 r=0.3, 32x16 quads (genus 1)")
    M["torus_a"] = (*torus(1.0, 0.35, 24, 12), "torus in the xy plane, linked with torus_b")
    M["torus_b"] = (*torus(1.0, 0.35, 24, 12, centre=(1.0, 0.0, 0.0), axis="x"),
                    "torus in the yz plane through torus_a's hole")
    M["capsule"] = (*capsule(0.25, 1.0, 24, 6), "capsule r=0.25 segment 1.0 along z")
    M["cube_big"] = (*box([-1.2, -1.2, -1.2], [1.2, 1.2, 1.2]), "cube of side 2.4 at the origin")
    M["cylinder"] = (*cylinder(0.6, 1.0, 32), "closed cylinder r=0.6 h=1, 32 sides")
    M["square_frame"] = (*square_frame(1.0, 0.5, 0.25), "square frame, 16 vertices, genus 1")
    # noisy sphere: input of the smoothing cases
    V, F = icosphere(1.0, 2)
    rng = np.random.default_rng(seed_for("sphere_noisy"))
    V = V * (1.0 + 0.05 * rng.uniform(-1.0, 1.0, size=(len(V), 1)))
    M["sphere_noisy"] = (V, F, "icosphere r=1 (2 subdivisions) with 5% radial noise, seeded")

    # awkward meshes
    V, F = box([0, 0, 0], [1, 1, 1])
    top = np.all(V[F][:, :, 2] == 1.0, axis=1)
    M["open_box"] = (V, F[~top], "unit cube without its top face (open, 4 boundary edges)")
    V, F = icosphere(1.0, 2)
    cap = V[F][:, :, 2].min(axis=1) > 0.7
    M["open_sphere"] = (V, F[~cap], "icosphere with the cap z>0.7 removed (one boundary loop)")
    # two tetrahedra sharing one edge (welded): that edge has 4 triangles
    Vt = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0.2], [0.5, 0.3, 1], [0.5, -1, 0.2],
                   [0.5, -0.3, -1]], dtype=np.float64)
    t1 = orient_outward(Vt, np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]),
                        lambda p, c=Vt[[0, 1, 2, 3]].mean(0): p - c)
    t2 = orient_outward(Vt, np.array([[0, 1, 4], [0, 1, 5], [0, 4, 5], [1, 4, 5]]),
                        lambda p, c=Vt[[0, 1, 4, 5]].mean(0): p - c)
    M["nonmanifold_edge"] = (Vt, np.vstack([t1, t2]), "two tetrahedra sharing edge 0-1 (4 faces)")
    # two cubes sharing one vertex (a bowtie in 3D)
    Va, Fa = box([0, 0, 0], [1, 1, 1])
    Vb, Fb = box([1, 1, 1], [2, 2, 2])
    V = np.vstack([Va, Vb[1:]])  # b's corner 0 is (1,1,1), a's vertex 7
    remap = np.array([7] + list(range(8, 15)))
    M["nonmanifold_vertex"] = (V, np.vstack([Fa, remap[Fb]]),
                               "two unit cubes sharing the vertex (1,1,1)")
    V, F = concat(box([0, 0, 0], [1, 1, 1]), box([0.5, 0.25, 0.25], [1.5, 0.75, 0.75]))
    M["self_intersecting"] = (V, F, "two overlapping closed boxes in one mesh (not a union)")
    V, F = box([0, 0, 0], [1, 1, 1])
    V = V.copy()
    V[7] = [0.2, 0.3, -0.4]  # the corner (1,1,1) pushed through the bottom face
    M["self_intersecting_folded"] = (V, F, "unit cube with corner (1,1,1) pushed to (0.2,0.3,-0.4)")
    V, F = icosphere(1.0, 2)
    M["inverted_sphere"] = (V, F[:, ::-1].copy(), "icosphere with every triangle reversed")
    V, F = box([0, 0, 0], [1, 1, 1])
    F = F.copy()
    F[3] = F[3][::-1]
    M["inconsistent_cube"] = (V, F, "unit cube with one triangle reversed")
    V, F = box([0, 0, 0], [1, 1, 1])
    M["duplicate_vertices"] = (V[F].reshape(-1, 3), np.arange(36).reshape(12, 3),
                               "unit cube as a soup: 36 vertices, 3 per triangle")
    V, F = icosphere(1.0, 1)
    V2 = np.vstack([V, V[:10]])  # ten exact duplicates, used by half the triangles
    F2 = F.copy()
    for k in range(0, len(F2), 2):
        F2[k] = [i + len(V) if i < 10 else i for i in F2[k]]
    M["duplicate_vertices_sphere"] = (V2, F2, "icosphere whose first 10 vertices are duplicated")
    # closed cube with a T-junction filled by a zero-area triangle
    V, F = box([0, 0, 0], [1, 1, 1])
    edges = {}
    for fi, (a, b, c) in enumerate(F.tolist()):
        for x, y in ((a, b), (b, c), (c, a)):
            edges[(x, y)] = fi
    a, b = 0, 1  # an edge of the bottom face
    if (a, b) not in edges:
        a, b = b, a
    f1 = edges[(a, b)]
    x, y, z = F[f1].tolist()
    while (x, y) != (a, b):
        x, y, z = y, z, x
    c = z
    V = np.vstack([V, (V[a] + V[b]) / 2])
    m = len(V) - 1
    F = F.tolist()
    F[f1] = [a, m, c]
    F += [[m, b, c], [b, m, a]]
    M["degenerate_triangle"] = (V, np.array(F, dtype=np.int64),
                                "closed unit cube, one edge split, zero-area triangle fills it")
    V, F = icosphere(1.0, 1)
    V = np.vstack([V, [[0.0, 0.0, 0.0]] * 3])
    F = np.vstack([F, [[len(V) - 3, len(V) - 2, len(V) - 1]]])
    M["degenerate_isolated"] = (V, F, "icosphere plus a separate triangle of 3 coincident points")
    return M


def gen_meshes(corpus: Corpus, meshes):
    for name, (V, F, desc) in meshes.items():
        path = corpus.out / "meshes" / f"{name}.obj"
        write_obj(path, V, F, f"{name}: {desc}")
        Vr, Fr = read_obj(path)
        assert np.array_equal(Vr, V) and np.array_equal(Fr, F), name
        corpus.add(f"meshes/{name}.json", "mesh", desc, {"mesh": f"{name}.obj"},
                   mesh_facts(name, Vr, Fr))


def write_binary_stl(path: Path, V, F):
    tri = V[F].astype("<f4")
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]).astype("<f4")
    rec = np.zeros(len(F), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    rec["n"] = n
    rec["v"] = tri
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:
        f.write(b"mosculp reference corpus".ljust(80, b" "))
        f.write(np.uint32(len(F)).astype("<u4").tobytes())
        f.write(rec.tobytes())


def stl_facts(name: str, path: Path):
    """The facts of a binary STL (a float32 soup): trimesh must merge vertices
    (process=True) to see any topology; the facts are those of the exact weld of the soup,
    checked to have trimesh's counts (float32 values: an exact merge works)."""
    import trimesh

    tm = trimesh.load(str(path), process=True, force="mesh")
    Vm, Fm = np.asarray(tm.vertices, dtype=np.float64), np.asarray(tm.faces, dtype=np.int64)
    soup = np.fromfile(path, dtype=np.uint8)[84:].view(
        [("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    Vs = soup["v"].reshape(-1, 3).astype(np.float64)
    Vw, Fw = weld_exact(Vs, np.arange(len(Vs)).reshape(-1, 3))
    assert len(Vw) == len(Vm) and len(Fw) == len(Fm), (name, len(Vw), len(Vm))
    facts = mesh_facts(name, Vw, Fw, with_samples=False)
    facts["soup_vertex_count"] = len(Vs)
    return facts


def gen_stl(corpus: Corpus, meshes):
    """Binary STL soups of corpus meshes, and their facts after merging (stl_facts)."""
    for src in ["torus", "sphere_ico3", "two_touching_boxes", "open_box"]:
        V, F, desc = meshes[src]
        name = f"{src}_stl"
        path = corpus.out / "stl" / f"{name}.stl"
        write_binary_stl(path, V, F)
        corpus.add(f"stl/{name}.json", "stl",
                   f"binary STL (float32) of {src}; facts after exact vertex merging",
                   {"stl": f"{name}.stl"}, stl_facts(name, path))


def gen_booleans(corpus: Corpus, meshes):
    pairs = [
        ("cube_cube_offset", "cube_unit", "cube_offset", "cubes overlapping in a 0.5^3 corner"),
        ("touching_boxes", "box_touch_a", "box_touch_b", "boxes sharing part of the face x=1"),
        ("sphere_cube", "sphere_small", "cube_unit", "off-centre sphere and unit cube"),
        ("torus_linked", "torus_a", "torus_b", "two linked tori that intersect"),
        ("capsule_torus", "capsule", "torus", "capsule through the torus hole, disjoint"),
        ("cube_sphere_corner", "cube_offset", "sphere_ico1", "cube corner inside sphere r=1"),
        ("cube_contains_sphere", "cube_big", "sphere_ico1", "sphere strictly inside the cube"),
        ("frame_cylinder", "square_frame", "cylinder", "frame and cylinder through its hole"),
    ]
    for name, a, b, desc in pairs:
        A = manifold_of(meshes[a][0], meshes[a][1])
        B = manifold_of(meshes[b][0], meshes[b][1])
        exp = {}
        for op, res in (("union", A + B), ("intersection", A ^ B), ("difference", A - B)):
            exp[op] = {
                "volume": float(res.volume()),
                "area": float(res.surface_area()),
                "genus": int(res.genus()),
                "components": len(res.decompose()),
                "vertex_count": int(res.num_vert()),
                "triangle_count": int(res.num_tri()),
                "is_empty": bool(res.is_empty()),
            }
        # inclusion-exclusion holds for any pair: |A u B| = |A| + |B| - |A n B|
        va, vb = A.volume(), B.volume()
        u, i, d = (exp[k]["volume"] for k in ("union", "intersection", "difference"))
        assert abs(u - (va + vb - i)) <= 1e-9 * (va + vb), name
        assert abs(d - (va - i)) <= 1e-9 * (va + vb), name
        exp["volume_a"] = float(va)
        exp["volume_b"] = float(vb)
        corpus.add(f"booleans/{name}.json", "boolean", desc,
                   {"a": f"../meshes/{a}.obj", "b": f"../meshes/{b}.obj"}, exp)


# ---------------------------------------------------------------------------- grids


def grid_points(origin, spacing, dims):
    nx, ny, nz = dims
    xs = origin[0] + spacing[0] * np.arange(nx)
    ys = origin[1] + spacing[1] * np.arange(ny)
    zs = origin[2] + spacing[2] * np.arange(nz)
    Z, Y, X = np.meshgrid(zs, ys, xs, indexing="ij")  # arrays indexed [z, y, x]
    return X, Y, Z


def build_grids():
    """name -> (origin, spacing, dims, values[z, y, x], iso, description, analytic volume)."""
    G = {}

    def add(name, origin, spacing, dims, f, iso, desc, analytic=None):
        X, Y, Z = grid_points(origin, spacing, dims)
        G[name] = (origin, spacing, dims, f(X, Y, Z), iso, desc, analytic)

    r = 0.8
    add("sphere_sdf", [-1.1, -1.1, -1.1], [2.2 / 15] * 3, [16, 16, 16],
        lambda x, y, z: np.sqrt(x * x + y * y + z * z) - r, 0.0,
        "distance to a sphere r=0.8, 16^3 samples", 4.0 / 3.0 * math.pi * r**3)
    add("sphere_sdf_fine", [-1.0, -1.0, -1.0], [2.0 / 31] * 3, [32, 32, 32],
        lambda x, y, z: np.sqrt(x * x + y * y + z * z) - 0.7, 0.0,
        "distance to a sphere r=0.7, 32^3 samples", 4.0 / 3.0 * math.pi * 0.7**3)
    R, rt = 0.7, 0.25
    add("torus_sdf", [-1.04, -1.06, -0.41], [0.075] * 3, [29, 29, 12],
        lambda x, y, z: np.sqrt((np.sqrt(x * x + y * y) - R) ** 2 + z * z) - rt, 0.0,
        "distance to a torus R=0.7 r=0.25", 2 * math.pi**2 * R * rt**2)
    add("ellipsoid_offset_iso", [0.3, -0.2, 1.0], [0.07] * 3, [16, 12, 10],
        lambda x, y, z: ((x - 0.8251) / 0.5) ** 2 + ((y - 0.1853) / 0.35) ** 2
        + ((z - 1.3149) / 0.25) ** 2, 0.9,
        "ellipsoid implicit (quadratic, not a distance), iso 0.9, origin off zero",
        4.0 / 3.0 * math.pi * 0.5 * 0.35 * 0.25 * 0.9**1.5)
    add("two_blobs", [-1.5, -1.0, -1.0], [0.1, 0.1, 0.1], [31, 21, 21],
        lambda x, y, z: -(np.exp(-((x + 0.5) ** 2 + y * y + z * z) / 0.15)
                          + np.exp(-((x - 0.55) ** 2 + y * y + z * z) / 0.1)), -0.2,
        "sum of two Gaussians, iso -0.2: two blobs joined by a neck")
    add("single_vertex", [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [3, 3, 3],
        lambda x, y, z: np.where((x == 1) & (y == 1) & (z == 1), -1.0, 1.0), 0.0,
        "3^3 grid, only the centre inside: an octahedron with vertices at 1/2 spacing",
        1.0 / 6.0)
    rng = np.random.default_rng(seed_for("noise"))
    noise = rng.uniform(-1.0, 1.0, size=(8, 8, 8))
    noise[[0, -1], :, :] = 1.0
    noise[:, [0, -1], :] = 1.0
    noise[:, :, [0, -1]] = 1.0
    add("noise_ambiguous", [0.0, 0.0, 0.0], [0.125, 0.125, 0.125], [8, 8, 8],
        lambda x, y, z: noise, 0.0,
        "seeded uniform noise (boundary outside): many ambiguous cubes; only the vertex set "
        "and what depends on it is implementation-independent")
    add("slab", [0.0, 0.0, 0.0], [0.2, 0.2, 0.2], [6, 6, 6],
        lambda x, y, z: np.abs(z - 0.5) - 0.23 + 0.0 * x + np.where(
            (x > 0.1) & (x < 0.9) & (y > 0.1) & (y < 0.9), 0.0, 1.0), 0.0,
        "a thin slab |z-0.5|<0.23 inside a 6^3 grid, closed by the outside boundary")
    return G


def gen_grids(corpus: Corpus):
    import igl
    import skimage.measure as skm
    import trimesh

    for name, (origin, spacing, dims, vals, iso, desc, analytic) in build_grids().items():
        nx, ny, nz = dims
        assert vals.shape == (nz, ny, nx)
        assert spacing[0] == spacing[1] == spacing[2], "mosculp's ScalarGrid is isotropic"
        assert not np.any(vals == iso), f"{name}: a sample equals the iso value"
        flat = np.ascontiguousarray(vals, dtype="<f8").ravel()  # index x + nx*(y + ny*z)
        path = corpus.out / "grids" / f"{name}.f64"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(flat.tobytes())
        back = np.frombuffer(path.read_bytes(), dtype="<f8")
        assert np.array_equal(back, flat)
        X, Y, Z = grid_points(origin, spacing, dims)
        GV = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
        # the corpus grids are outside (> iso) on their whole boundary, so "cells outside the
        # grid count as outside" changes nothing and both libraries see closed surfaces
        assert np.all(vals[[0, -1], :, :] > iso) and np.all(vals[:, [0, -1], :] > iso) \
            and np.all(vals[:, :, [0, -1]] > iso), name
        V, F, E2V = igl.marching_cubes(flat.astype(np.float64), GV, nx, ny, nz, iso)
        tm = trimesh_of(V, F)
        # libigl's edge map: key = i | j << 32 for the grid samples i, j of a vertex's edge
        by_edge = sorted((min(k & 0xFFFFFFFF, k >> 32), max(k & 0xFFFFFFFF, k >> 32), v)
                         for k, v in E2V.items())
        assert len(by_edge) == len(V)
        edge_vertices = [[a, b, *V[v].tolist()] for a, b, v in by_edge]
        # libigl orients the surface of {value < iso} outward (positive volume)
        vs, fs, _, _ = skm.marching_cubes(vals.transpose(2, 1, 0).astype(np.float64), iso,
                                          spacing=tuple(spacing), method="lewiner")
        vs = vs.astype(np.float64) + np.asarray(origin)
        ts = trimesh_of(vs, fs)
        # scikit-image works in float32, so its vertices agree with libigl's to ~1e-7 only
        from scipy.spatial import cKDTree

        # one vertex per grid edge whose ends are on opposite sides: the implementation-
        # independent part of marching cubes
        inside = vals < iso
        crossings = int(np.sum(inside[:, :, 1:] != inside[:, :, :-1])
                        + np.sum(inside[:, 1:, :] != inside[:, :-1, :])
                        + np.sum(inside[1:] != inside[:-1]))
        assert len(V) == crossings, (name, len(V), crossings)
        dist, _ = cKDTree(vs).query(V)
        h = max(spacing)
        assert dist.max() < 1e-5 * h, (name, dist.max())
        # Lewiner's method adds a vertex inside some ambiguous cubes; elsewhere the sets agree
        if len(vs) == len(V):
            back, _ = cKDTree(V).query(vs)
            assert back.max() < 1e-5 * h, (name, back.max())
        exp = {
            "libigl": {
                "vertex_count": len(V),
                "crossing_edge_count": crossings,
                "triangle_count": len(F),
                "volume": float(tm.volume),
                "area": float(tm.area),
                "euler_characteristic": int(tm.euler_number),
                "is_watertight": bool(tm.is_watertight),
                "is_winding_consistent": bool(tm.is_winding_consistent),
                "components_by_edge": components(F, len(V), "edge"),
                "edge_vertices": edge_vertices,
            },
            "skimage": {
                "vertex_count": len(vs),
                "triangle_count": len(fs),
                "volume": abs(float(ts.volume)),
                "area": float(ts.area),
                "max_vertex_distance_to_libigl": float(dist.max()),
            },
        }
        if analytic is not None:
            exp["analytic_volume"] = analytic
        corpus.add(f"grids/{name}.json", "grid", desc,
                   {"values": f"{name}.f64", "dims": dims, "origin": origin,
                    "spacing": spacing, "iso": iso, "layout": "f64 LE, index x + nx*(y + ny*z)"},
                   exp)


# ---------------------------------------------------------------------------- smoothing


def umbrella_operator(F, n):
    """Uniform ("umbrella") Laplacian weights from libigl's symmetric adjacency matrix:
    row i averages the vertices that share an edge with i; isolated vertices stay put."""
    import igl
    import scipy.sparse as sps

    A = sps.csr_matrix(igl.adjacency_matrix(F), dtype=np.float64)
    if A.shape[0] < n:
        A.resize((n, n))
    deg = np.asarray(A.sum(axis=1)).ravel()
    inv = np.where(deg > 0, 1.0 / np.maximum(deg, 1), 0.0)
    W = sps.diags(inv) @ A
    return W, deg


def laplacian(V, F, iterations, lam):
    """v <- v + lam * (mean of neighbours - v), all vertices at once, `iterations` times."""
    W, deg = umbrella_operator(F, len(V))
    V = V.copy()
    for _ in range(iterations):
        D = W @ V - V
        D[deg == 0] = 0.0
        V = V + lam * D
    return V


def taubin(V, F, iterations, lam, mu):
    """Each iteration: a shrink step with lam > 0, then an inflate step with mu < 0."""
    W, deg = umbrella_operator(F, len(V))
    V = V.copy()
    for _ in range(iterations):
        for s in (lam, mu):
            D = W @ V - V
            D[deg == 0] = 0.0
            V = V + s * D
    return V


def gen_smoothing(corpus: Corpus, meshes):
    import trimesh

    cases = [
        ("laplacian_noisy_sphere", "sphere_noisy", "laplacian", 10, 0.5, None),
        ("laplacian_cube", "cube_unit", "laplacian", 3, 0.3, None),
        ("laplacian_open_box", "open_box", "laplacian", 5, 0.5, None),
        ("laplacian_torus_one_step", "torus", "laplacian", 1, 1.0, None),
        ("taubin_noisy_sphere", "sphere_noisy", "taubin", 10, 0.5, -0.53),
        ("taubin_capsule", "capsule", "taubin", 5, 0.33, -0.34),
    ]
    for name, src, op, iters, lam, mu in cases:
        V, F, _ = meshes[src]
        if op == "laplacian":
            out = laplacian(V, F, iters, lam)
        else:
            out = taubin(V, F, iters, lam, mu)
        tm = trimesh_of(V, F)
        if tm.is_watertight:
            # trimesh agrees on closed meshes (on open ones its operator drops one direction
            # of each boundary edge, so libigl's adjacency is the reference)
            t2 = trimesh_of(V, F)
            if op == "laplacian":
                trimesh.smoothing.filter_laplacian(t2, lamb=lam, iterations=iters,
                                                   implicit_time_integration=False,
                                                   volume_constraint=False)
            else:
                trimesh.smoothing.filter_taubin(t2, lamb=lam, nu=-mu, iterations=2 * iters)
            assert np.allclose(np.asarray(t2.vertices), out, rtol=0, atol=1e-12), name
        to = trimesh_of(out, F)
        params = {"mesh": f"../meshes/{src}.obj", "operator": op, "iterations": iters,
                  "lambda": lam}
        if mu is not None:
            params["mu"] = mu
        corpus.add(f"smoothing/{name}.json", "smoothing",
                   f"{op} smoothing of {src}: uniform umbrella weights (libigl adjacency)",
                   params,
                   {"positions": out, "signed_volume": det_volume(out, F), "area": float(to.area)})


# ---------------------------------------------------------------------------- swept capsules


def seg_dist(P, a, b):
    """Distance from points P (n,3) to segment a-b."""
    ab = b - a
    t = np.clip(((P - a) @ ab) / float(ab @ ab), 0.0, 1.0)
    q = P - a - t[:, None] * ab
    return np.sqrt(np.einsum("ij,ij->i", q, q))


def segs_dist(p, A, B):
    """Distance from one point p (3,) to each segment A[k]-B[k]."""
    AB = B - A
    t = np.clip(np.einsum("ij,ij->i", p - A, AB) / np.einsum("ij,ij->i", AB, AB), 0.0, 1.0)
    q = p - A - t[:, None] * AB
    return np.sqrt(np.einsum("ij,ij->i", q, q))


def rot_z(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_x(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def build_sweeps():
    """name -> (radius, a0, b0, motion(t) -> (R, c), frames, description, analytic volume)."""
    S = {}
    r = 0.1
    # translation: the swept segment is a parallelogram K; for planar convex K the sweep of
    # the ball is K (+) B_r with volume 2 A r + (pi/2) P r^2 + (4/3) pi r^3 (Steiner)
    u = np.array([0.0, 0.4, 0.0])
    d = np.array([0.5, 0.0, 0.1])
    A = float(np.linalg.norm(np.cross(u, d)))
    P = 2 * (float(np.linalg.norm(u)) + float(np.linalg.norm(d)))
    S["capsule_translate"] = (
        r, np.zeros(3), u, lambda t: (np.eye(3), t * d), 41,
        "capsule r=0.1 on segment (0,0,0)-(0,0.4,0), translated by t*(0.5,0,0.1), t in [0,1]",
        2 * A * r + math.pi / 2 * P * r * r + 4 / 3 * math.pi * r**3)
    # rotation about the endpoint a by up to 2pi/3: the swept segment is a circular sector
    L, Th = 0.4, 2 * math.pi / 3
    A = Th * L * L / 2
    P = 2 * L + Th * L
    S["capsule_rotate"] = (
        r, np.zeros(3), np.array([L, 0.0, 0.0]), lambda t: (rot_z(Th * t), np.zeros(3)), 61,
        "capsule r=0.1 on (0,0,0)-(0.4,0,0) rotated about z through the origin by t*2pi/3",
        2 * A * r + math.pi / 2 * P * r * r + 4 / 3 * math.pi * r**3)
    # a limb-like motion: swing, twist and travel (not convex, no closed form)
    S["capsule_swing"] = (
        0.08, np.zeros(3), np.array([0.0, 0.0, -0.45]),
        lambda t: (rot_x(1.2 * math.sin(math.pi * t)) @ rot_z(0.8 * t),
                   np.array([0.6 * t, 0.1 * math.sin(2 * math.pi * t), 0.0])), 61,
        "capsule r=0.08 of length 0.45 hanging from a moving hip: swings 1.2 rad, twists, "
        "travels 0.6", None)
    return S


def union_distance(P, frames, r):
    A = np.array([a for a, _ in frames])
    B = np.array([b for _, b in frames])
    return np.array([segs_dist(p, A, B).min() for p in P]) - r


def union_distance_grid(lo, h, dims, frames, r):
    """Distance to the union of capsules at the grid points (values x fastest), exact where
    it is below 2h and clamped to 3h elsewhere (marching cubes only reads the values at the
    ends of edges that cross zero, and those are within h of the surface: d is 1-Lipschitz).
    Each frame updates only the block of points within r + 2h of its segment's bounding box."""
    nx, ny, nz = (int(d) for d in dims)
    S = np.full((nz, ny, nx), 3.0 * h)
    for a, b in frames:
        bl = np.minimum(a, b) - (r + 2 * h)
        bh = np.maximum(a, b) + (r + 2 * h)
        i0 = np.clip(np.floor((bl - lo) / h).astype(int), 0, [nx, ny, nz])
        i1 = np.clip(np.ceil((bh - lo) / h).astype(int) + 1, 0, [nx, ny, nz])
        xs = lo[0] + h * np.arange(i0[0], i1[0])
        ys = lo[1] + h * np.arange(i0[1], i1[1])
        zs = lo[2] + h * np.arange(i0[2], i1[2])
        Z, Y, X = np.meshgrid(zs, ys, xs, indexing="ij")
        P = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
        d = (seg_dist(P, a, b) - r).reshape(Z.shape)
        blk = S[i0[2]:i1[2], i0[1]:i1[1], i0[0]:i1[0]]
        np.minimum(blk, d, out=blk)
    return np.minimum(S, 3.0 * h).ravel()


def dense_volume(frames, r, lo, hi):
    """Volume of the union of capsules (segments `frames`, radius r) in the box lo..hi."""
    import igl

    vols = {}
    for k in (4, 6):
        h = r / k
        dims = np.ceil((hi - lo) / h).astype(int) + 1
        X, Y, Z = grid_points(lo, [h] * 3, dims)
        GV = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
        S = union_distance_grid(lo, h, dims, frames, r)
        V, F, _ = igl.marching_cubes(S, GV, int(dims[0]), int(dims[1]), int(dims[2]), 0.0)
        vols[k] = float(trimesh_of(V, F).volume)
    h4, h6 = (r / 4) ** 2, (r / 6) ** 2
    return (vols[6] * h4 - vols[4] * h6) / (h4 - h6)


def gen_swept(corpus: Corpus):
    import igl
    from scipy.optimize import minimize_scalar

    for name, (r, a0, b0, motion, nframes, desc, analytic) in build_sweeps().items():
        ts = np.linspace(0.0, 1.0, nframes)
        frames = []
        for t in ts:
            R, c = motion(float(t))
            frames.append((R @ a0 + c, R @ b0 + c))
        # continuous sweep: dense time samples, then a bounded refinement around the best
        fine = np.linspace(0.0, 1.0, 2001)
        fine_frames = []
        for t in fine:
            R, c = motion(float(t))
            fine_frames.append((R @ a0 + c, R @ b0 + c))
        allp = np.array([p for f in fine_frames for p in f])
        lo, hi = allp.min(0) - r * 1.5, allp.max(0) + r * 1.5
        rng = np.random.default_rng(seed_for(name))
        Pq = rng.uniform(lo, hi, size=(40, 3))

        FA = np.array([a for a, _ in fine_frames])
        FB = np.array([b for _, b in fine_frames])

        def cont_dist(p):
            dd = segs_dist(p, FA, FB)
            k = int(np.argmin(dd))
            t0, t1 = fine[max(k - 1, 0)], fine[min(k + 1, len(fine) - 1)]

            def f(t):
                R, c = motion(float(t))
                return seg_dist(p[None], R @ a0 + c, R @ b0 + c)[0]

            res = minimize_scalar(f, bounds=(t0, t1), method="bounded",
                                  options={"xatol": 1e-12})
            return min(res.fun, dd[k]) - r

        cont = np.array([cont_dist(p) for p in Pq])
        disc = union_distance(Pq, frames, r)
        # dense-sampling volume: exact distance of the union of capsules on a grid, libigl's
        # marching cubes of it (error c h^2 + o(h^2)), at spacings r/4 and r/6, Richardson-
        # extrapolated to h = 0; on the two analytic cases this is within 1e-4 of the closed
        # form (the error is stored beside it)
        cont_frames = []  # the continuous sweep: 961 time samples, scallops ~1e-6 r deep
        for t in np.linspace(0.0, 1.0, 961):
            R, c = motion(float(t))
            cont_frames.append((R @ a0 + c, R @ b0 + c))
        dense_frames = dense_volume(frames, r, lo, hi)
        dense_cont = dense_volume(cont_frames, r, lo, hi)
        # libigl's swept volume of a tessellated capsule under the frames' rigid motions
        CV, CF = capsule(r, float(np.linalg.norm(b0 - a0)), 24, 8)
        # capsule() lies along z centred at 0; move it onto the reference segment a0-b0
        axis = (b0 - a0) / np.linalg.norm(b0 - a0)
        zax = np.array([0.0, 0.0, 1.0])
        v = np.cross(zax, axis)
        s, c = np.linalg.norm(v), float(zax @ axis)
        if s < 1e-12:
            R0 = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
        else:
            vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
            R0 = np.eye(3) + vx + vx @ vx * ((1 - c) / (s * s))
        CV = CV @ R0.T + (a0 + b0) / 2
        transforms = []
        for t in ts:
            R, cc = motion(float(t))
            M = np.eye(4)
            M[:3, :3] = R
            M[:3, 3] = cc
            transforms.append(M)
        grid_res = 60
        SV, SF = igl.swept_volume(CV, CF.astype(np.int64), transforms, grid_res=grid_res)
        igl_vol = float(abs(trimesh_of(SV, SF).volume))
        exp = {
            "union_of_frames_signed_distance": disc,
            "continuous_signed_distance": cont,
            "union_of_frames_volume_dense": dense_frames,
            "continuous_volume_dense": dense_cont,
            "libigl_swept_volume": igl_vol,
            "libigl_grid_res": grid_res,
            "libigl_capsule_mesh_volume": float(trimesh_of(CV, CF).volume),
        }
        if analytic is not None:
            exp["continuous_volume_analytic"] = analytic
            exp["dense_relative_error_vs_analytic"] = abs(dense_cont - analytic) / analytic
            exp["libigl_relative_error_vs_analytic"] = abs(igl_vol - analytic) / analytic
            assert exp["dense_relative_error_vs_analytic"] < 1e-4, (name, exp)
        corpus.add(
            f"swept/{name}.json", "swept", desc,
            {"radius": r, "segment_a": a0, "segment_b": b0, "times": ts,
             "frames": [{"a": a, "b": b} for a, b in frames], "sample_points": Pq,
             "note": "frames[i] is the segment at times[i]; the continuous sweep moves "
                     "rigidly between them (see description)"},
            exp)


# ---------------------------------------------------------------------------- 3MF (lib3mf)


def lib3mf_wrapper():
    import lib3mf

    return lib3mf.Wrapper()


TRIANGLE_PROPERTIES_LISTED = 2000


def read_3mf_facts(path: Path):
    """What lib3mf reads from a 3MF: objects, counts, volumes, colours, warnings."""
    import lib3mf

    w = lib3mf_wrapper()
    model = w.CreateModel()
    reader = model.QueryReader("3mf")
    reader.SetStrictModeActive(False)
    reader.ReadFromFile(str(path))
    warnings = []
    for i in range(reader.GetWarningCount()):
        msg, code = reader.GetWarning(i)
        warnings.append({"code": int(code), "message": msg})
    unit = str(lib3mf.ModelUnit(model.GetUnit()).name)
    # lib3mf reports unique resource ids (its own); the ids in the file are model resource ids
    model_id = {}

    def mid(unique):
        if unique not in model_id:
            model_id[unique] = int(model.GetResourceByID(unique).GetModelResourceID())
        return model_id[unique]

    colours = {}
    it = model.GetColorGroups()
    while it.MoveNext():
        cg = it.GetCurrentColorGroup()
        rid = mid(cg.GetResourceID())
        ids = cg.GetAllPropertyIDs()
        cols = []
        for pid in ids:
            col = cg.GetColor(pid)
            cols.append([col.Red, col.Green, col.Blue, col.Alpha])
        colours[int(rid)] = {"property_ids": list(ids), "rgba8": cols}
    objects = []
    it = model.GetMeshObjects()
    while it.MoveNext():
        mo = it.GetCurrentMeshObject()
        verts = mo.GetVertices()
        V = np.array([[p.Coordinates[0], p.Coordinates[1], p.Coordinates[2]] for p in verts],
                     dtype=np.float64)
        tris = mo.GetTriangleIndices()
        F = np.array([[t.Indices[0], t.Indices[1], t.Indices[2]] for t in tris], dtype=np.int64)
        props = mo.GetAllTriangleProperties()
        tri_props = [[mid(int(p.ResourceID)) if p.ResourceID else 0, int(p.PropertyIDs[0]), int(p.PropertyIDs[1]),
                      int(p.PropertyIDs[2])] for p in props]
        tm = trimesh_of(V, F)
        objects.append({
            "resource_id": mid(int(mo.GetResourceID())),
            "name": mo.GetName(),
            "vertex_count": len(V),
            "triangle_count": len(F),
            "volume": float(tm.volume),
            "area": float(tm.area),
            "is_manifold_and_oriented": bool(mo.IsManifoldAndOriented()),
            "bbox_min": V.min(0) if len(V) else [0, 0, 0],
            "bbox_max": V.max(0) if len(V) else [0, 0, 0],
            # every triangle's (colour group, p1, p2, p3) for small objects; for large ones
            # (prints: tens of thousands) a summary keeps the JSON small
            **({"triangle_properties": tri_props} if len(tri_props) <= TRIANGLE_PROPERTIES_LISTED
               else {"triangle_properties_summary": {
                   "count": len(tri_props),
                   "groups": sorted({p[0] for p in tri_props}),
                   "distinct_property_ids": len({i for p in tri_props for i in p[1:]}),
                   "first": tri_props[:8],
               }}),
        })
    builds = []
    it = model.GetBuildItems()
    while it.MoveNext():
        bi = it.GetCurrent()
        tr = bi.GetObjectTransform()
        builds.append({"object_resource_id": mid(int(bi.GetObjectResourceID())),
                       "transform": [[tr.Fields[i][j] for j in range(3)] for i in range(4)]})
    return {"unit": unit, "warnings": warnings, "colour_groups": colours, "objects": objects,
            "build_items": builds}


def write_3mf_lib3mf(path: Path, parts):
    """parts: list of (name, V, F, per-triangle rgba8 or None). Units: millimetres."""
    import lib3mf

    import uuid

    def fixed_uuid(tag):  # lib3mf's default UUIDs are random; fix them so files reproduce
        return str(uuid.uuid5(uuid.NAMESPACE_URL, f"mosculp-reference/{path.name}/{tag}"))

    w = lib3mf_wrapper()
    model = w.CreateModel()
    model.SetUnit(lib3mf.ModelUnit.MilliMeter)
    model.SetBuildUUID(fixed_uuid("build"))
    for name, V, F, cols in parts:
        mo = model.AddMeshObject()
        mo.SetName(name)
        mo.SetUUID(fixed_uuid(f"object/{name}"))
        verts = [lib3mf.Position((ctypes_floats(p))) for p in V.tolist()]
        tris = [lib3mf.Triangle((ctypes_uints(t))) for t in F.tolist()]
        mo.SetGeometry(verts, tris)
        if cols is not None:
            cg = model.AddColorGroup()
            pids = {}
            for c in sorted(set(map(tuple, cols))):
                pids[c] = cg.AddColor(w.RGBAToColor(*c))
            rid = cg.GetResourceID()
            for i, c in enumerate(map(tuple, cols)):
                p = pids[c]
                mo.SetTriangleProperties(i, lib3mf.TriangleProperties(rid, ctypes_uints([p, p, p])))
            first = pids[tuple(cols[0])]
            mo.SetObjectLevelProperty(rid, first)
        item = model.AddBuildItem(mo, w.GetIdentityTransform())
        item.SetUUID(fixed_uuid(f"item/{name}"))
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = model.QueryWriter("3mf")
    writer.WriteToFile(str(path))


def ctypes_floats(p):
    import ctypes

    return (ctypes.c_float * 3)(*p)


def ctypes_uints(p):
    import ctypes

    return (ctypes.c_uint32 * 3)(*p)


def gen_threemf(corpus: Corpus, meshes):
    V, F, _ = meshes["cube_unit"]
    Vmm = V * 10.0
    palette = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 255, 255),
               (20, 40, 60, 255), (200, 120, 10, 255)]
    cols = [palette[i // 2] for i in range(len(F))]
    files = {
        "lib3mf_colour_cube": ([("cube", Vmm, F, cols)],
                               "10 mm cube written by lib3mf, one colour per face pair"),
        "lib3mf_two_objects": ([("sphere", *meshes["sphere_ico1"][:2], None),
                                ("torus", meshes["torus"][0] * 20.0, meshes["torus"][1], None)],
                               "two uncoloured objects (sphere r=1, torus R=20 r=6) in mm"),
    }
    for name, (parts, desc) in files.items():
        path = corpus.out / "threemf" / f"{name}.3mf"
        write_3mf_lib3mf(path, parts)
        corpus.add(f"threemf/{name}.json", "threemf", desc, {"3mf": f"{name}.3mf"},
                   read_3mf_facts(path))


# What examples/write_reference_corpus.rs writes (a name not listed gets a generic line).
RUST_DESCRIPTIONS = {
    "jump_sculpture": "swept sculpture of the bundled CMU jump (assets/01_01_jump.bvh), voxel 6 cm, metres",
    "cmu_01_01_sculpture": "swept sculpture of CMU 01_01 (first 240 frames), voxel 8 cm, metres",
    "cmu_01_03_sculpture": "swept sculpture of CMU 01_03 (first 240 frames), voxel 8 cm, metres",
    "jump_union_with_figures": "fab::union_parts of the jump's sweep and three keyframe figures, metres",
    "jump_union_with_figures_soup": "the same union as a binary STL written by mosculp (merged by trimesh)",
    "jump_print_j750": "fab::prepare_with of the jump sweep for the J750, 150 mm tall, read by lib3mf",
}


def gen_rust_hook(corpus: Corpus, src_dir: Path):
    """Meshes written by the Rust side (examples/write_reference_corpus.rs): whatever is in
    reference/corpus/rust is read with the independent readers."""
    rust = src_dir / "rust"
    if not rust.is_dir():
        return
    out = corpus.out / "rust"
    for path in sorted(rust.iterdir()):
        suffix = path.suffix.lower()
        if suffix not in (".obj", ".stl", ".3mf"):
            continue
        if out.resolve() != rust.resolve():
            out.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, out / path.name)
        name = path.stem
        if suffix == ".obj":
            V, F = read_obj(path)
            corpus.add(f"rust/{name}.json", "mesh", RUST_DESCRIPTIONS.get(name, "mesh written by mosculp"),
                       {"mesh": path.name}, mesh_facts(name, V, F))
        elif suffix == ".stl":
            facts = stl_facts(name, path)
            corpus.add(f"rust/{name}.json", "stl",
                       RUST_DESCRIPTIONS.get(name, "STL written by mosculp (merged by trimesh)"),
                       {"stl": path.name}, facts)
        else:
            corpus.add(f"rust/{name}.json", "threemf",
                       RUST_DESCRIPTIONS.get(name, "3MF written by mosculp, read by lib3mf"),
                       {"3mf": path.name}, read_3mf_facts(path))


# --------------------------------------------------------------------------------------------


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT,
                    help="corpus folder to write (default: reference/corpus)")
    args = ap.parse_args(argv)
    out = args.out.resolve()
    # the Rust-written inputs live in the committed corpus; keep them, rewrite the rest
    if out.exists():
        for sub in ("meshes", "stl", "booleans", "grids", "smoothing", "swept", "threemf", "human"):
            shutil.rmtree(out / sub, ignore_errors=True)
        for stale in (out / "rust").glob("*.json") if (out / "rust").is_dir() else []:
            stale.unlink()
    out.mkdir(parents=True, exist_ok=True)
    corpus = Corpus(out)
    timings = {}
    meshes = build_meshes()
    steps = [
        ("meshes", lambda: gen_meshes(corpus, meshes)),
        ("stl", lambda: gen_stl(corpus, meshes)),
        ("booleans", lambda: gen_booleans(corpus, meshes)),
        ("grids", lambda: gen_grids(corpus)),
        ("smoothing", lambda: gen_smoothing(corpus, meshes)),
        ("swept", lambda: gen_swept(corpus)),
        ("threemf", lambda: gen_threemf(corpus, meshes)),
        ("rust", lambda: gen_rust_hook(corpus, DEFAULT_OUT)),
        ("human", lambda: human_lbs.write_cases(out / "human")),
    ]
    t_all = time.perf_counter()
    for label, step in steps:
        t0 = time.perf_counter()
        step()
        timings[label] = time.perf_counter() - t0
        print(f"{label:10s} {timings[label]:7.2f} s", file=sys.stderr)
    versions = {lib: metadata.version(lib) for lib in LIBRARIES}
    write_json(out / "index.json", {
        "schema": SCHEMA,
        "generator": "reference/generate.py",
        "versions": versions,
        "cases": corpus.cases,
    })
    print(f"{len(corpus.cases)} cases in {time.perf_counter() - t_all:.1f} s -> {out}",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
