"""Prints trimesh's facts of a mesh file as JSON: an independent reader for the tests.

Indexed formats (GLB, 3MF, OBJ) load with process=False, since trimesh's vertex merging can
change a manifold mesh's topology; STL is a triangle soup, so there vertices are merged to
see any topology at all. Usage: mesh_facts.py FILE | --probe
"""
import json
import sys

if sys.argv[1:] == ["--probe"]:
    import trimesh  # noqa: F401
    sys.exit(0)

import numpy as np
import trimesh

path = sys.argv[1]
is_stl = path.lower().endswith(".stl")
loaded = trimesh.load(path, process=is_stl, force=None)
meshes = list(loaded.geometry.values()) if isinstance(loaded, trimesh.Scene) else [loaded]
if isinstance(loaded, trimesh.Scene):
    dumped = loaded.dump(concatenate=False) if hasattr(loaded, "dump") else meshes
    meshes = list(dumped)
facts = []
for m in meshes:
    bodies = m.split(only_watertight=False)
    facts.append({
        "vertices": int(len(m.vertices)),
        "triangles": int(len(m.faces)),
        "watertight": bool(m.is_watertight),
        "winding_consistent": bool(m.is_winding_consistent),
        "volume": float(m.volume) if m.is_watertight else None,
        "bodies": int(len(bodies)),
        "bounds": np.asarray(m.bounds).tolist(),
    })
allm = trimesh.util.concatenate(meshes) if len(meshes) > 1 else meshes[0]
print(json.dumps({"meshes": facts, "bounds": np.asarray(allm.bounds).tolist()}))
