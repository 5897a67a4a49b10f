#!/usr/bin/env python3
"""Union the same meshes as `cargo bench --bench fab` with Python manifold3d, for the ratio.

The bench writes its input (one OBJ object per sphere, `o` lines between them) to
`target/fab-bench/spheres200.obj` and prints its own time; this script reads that file,
unions the objects with `manifold3d.Manifold.batch_boolean` (the C++ Manifold's n-ary
union), and prints the time (median of runs), volume and triangle count so both can be
compared on the same machine.

    pip install manifold3d numpy
    python3 benches/compare_union.py [target/fab-bench/spheres200.obj] [runs]
"""
import sys
import time

import numpy as np
import manifold3d as m3d


def read_objects(path):
    """Returns a list of (vertices Nx3 float64, triangles Mx3 uint32), one per `o` object."""
    objects, verts, faces, base = [], [], [], 0
    def flush():
        nonlocal verts, faces, base
        if faces:
            v = np.array(verts, dtype=np.float64)
            f = np.array(faces, dtype=np.int64) - 1 - base
            objects.append((v, f.astype(np.uint32)))
        base += len(verts)
        verts, faces = [], []
    with open(path) as fh:
        for line in fh:
            if line.startswith("o "):
                flush()
            elif line.startswith("v "):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                faces.append([int(x.split("/")[0]) for x in line.split()[1:4]])
    flush()
    return objects


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "target/fab-bench/spheres200.obj"
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    objects = read_objects(path)
    solids = [m3d.Manifold(m3d.Mesh(vert_properties=v, tri_verts=f)) for v, f in objects]
    for s in solids:
        if s.status() != m3d.Error.NoError:
            raise SystemExit(f"{path}: an input object is not manifold: {s.status()}")
    times = []
    result = None
    for _ in range(runs):
        t0 = time.perf_counter()
        result = m3d.Manifold.batch_boolean(solids, m3d.OpType.Add)
        mesh = result.to_mesh()  # forces evaluation of the lazy CSG tree
        times.append(time.perf_counter() - t0)
    times.sort()
    print(f"manifold3d batch union of {len(solids)} objects: median {times[len(times) // 2]:.3f} s, "
          f"min {times[0]:.3f} s, volume {result.volume():.6f}, triangles {len(mesh.tri_verts)}, "
          f"genus {result.genus()}")


if __name__ == "__main__":
    main()
