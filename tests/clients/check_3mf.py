#!/usr/bin/env python3
"""Read a 3MF file with the official lib3mf (PyPI `lib3mf`) and report what it sees.

Usage: check_3mf.py FILE.3mf

Prints one JSON object: lib3mf's warnings (count and texts), unit, language, metadata,
build item count, and per mesh object its vertex and triangle counts, signed volume (in the
model unit, from lib3mf's vertices) and the sRGB colours of the first triangle's corners; per
colour group its size and colours. Exit status: 0 when lib3mf read the file with no warning,
1 when it warned, 2 when it could not read the file.

Used by tests/export_clients.rs as an independent reader of mosculp's 3MF output.
"""
import json
import sys

import lib3mf


def hex_color(c):
    s = "#%02X%02X%02X" % (c.Red, c.Green, c.Blue)
    return s if c.Alpha == 255 else s + "%02X" % c.Alpha


def signed_volume(vertices, triangles):
    total = 0.0
    for t in triangles:
        a, b, c = (vertices[i].Coordinates for i in t.Indices)
        cross = (
            b[1] * c[2] - b[2] * c[1],
            b[2] * c[0] - b[0] * c[2],
            b[0] * c[1] - b[1] * c[0],
        )
        total += a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]
    return total / 6.0


def main(path):
    wrapper = lib3mf.get_wrapper()
    model = wrapper.CreateModel()
    reader = model.QueryReader("3mf")
    try:
        reader.ReadFromFile(path)
    except Exception as e:  # lib3mf raises ELib3MFException
        print(json.dumps({"file": path, "error": str(e)}))
        return 2
    warnings = []
    for i in range(reader.GetWarningCount()):
        code, text = reader.GetWarning(i)
        warnings.append({"code": code, "text": text})

    metadata = {}
    group = model.GetMetaDataGroup()
    for i in range(group.GetMetaDataCount()):
        m = group.GetMetaData(i)
        key = (m.GetNameSpace() + ":" if m.GetNameSpace() else "") + m.GetName()
        metadata[key] = m.GetValue()

    color_groups = []
    it = model.GetColorGroups()
    while it.MoveNext():
        g = it.GetCurrentColorGroup()
        ids = g.GetAllPropertyIDs()
        color_groups.append({
            "id": g.GetModelResourceID(),
            "size": g.GetCount(),
            "colors": [hex_color(g.GetColor(p)) for p in ids],
        })

    objects = []
    it = model.GetMeshObjects()
    while it.MoveNext():
        o = it.GetCurrentMeshObject()
        vertices = o.GetVertices()
        triangles = o.GetTriangleIndices()
        first = []
        if o.GetTriangleCount() > 0:
            props = o.GetTriangleProperties(0)
            if props.ResourceID != 0:
                cg = model.GetColorGroupByID(props.ResourceID)
                first = [hex_color(cg.GetColor(p)) for p in props.PropertyIDs]
        objects.append({
            "id": o.GetModelResourceID(),
            "name": o.GetName(),
            "vertices": o.GetVertexCount(),
            "triangles": o.GetTriangleCount(),
            "volume": signed_volume(vertices, triangles),
            "first_triangle_colors": first,
        })

    items = 0
    it = model.GetBuildItems()
    while it.MoveNext():
        items += 1

    print(json.dumps({
        "file": path,
        "warnings": len(warnings),
        "warning_texts": warnings,
        "unit": model.GetUnit().name if hasattr(model.GetUnit(), "name") else int(model.GetUnit()),
        "language": model.GetLanguage(),
        "metadata": metadata,
        "build_items": items,
        "objects": objects,
        "triangles": sum(o["triangles"] for o in objects),
        "color_groups": len(color_groups),
        "color_group_sizes": [g["size"] for g in color_groups],
        "color_group_list": color_groups,
    }))
    return 1 if warnings else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
