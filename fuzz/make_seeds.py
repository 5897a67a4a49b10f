#!/usr/bin/env python3
"""Writes the hand-made seeds of fuzz/seeds/TARGET/ (standard library only): small files that
reach the parts of the readers real files seldom do (3MF colours, components and transforms,
a stored zip whose XML the mutator can reach, glTF with data URIs, colours and node
transforms). Run once; the output is committed. Usage: python3 fuzz/make_seeds.py"""

import base64
import json
import os
import struct
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))

MODEL = """<?xml version="1.0" encoding="UTF-8"?>
<model unit="centimeter" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"
       xmlns:mm="http://schemas.microsoft.com/3dmanufacturing/material/2015/02">
 <metadata name="Title">seed</metadata>
 <resources>
  <mm:colorgroup id="5"><mm:color color="#FF0000"/><mm:color color="#0000FFFF"/></mm:colorgroup>
  <basematerials id="6"><base name="white" displaycolor="#FFFFFF"/></basematerials>
  <object id="1" type="model" pid="5" pindex="1">
   <mesh>
    <vertices>
     <vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/>
     <vertex x="0" y="1" z="0"/><vertex x="0" y="0" z="1"/>
    </vertices>
    <triangles>
     <triangle v1="0" v2="2" v3="1" p1="0"/>
     <triangle v1="0" v2="1" v3="3"/>
     <triangle v1="1" v2="2" v3="3" pid="6" p1="0"/>
     <triangle v1="0" v2="3" v3="2" p1="0" p2="1" p3="1"/>
    </triangles>
   </mesh>
  </object>
  <object id="2" type="support"><mesh><vertices/><triangles/></mesh></object>
  <object id="3"><components><component objectid="1" transform="-1 0 0 0 1 0 0 0 1 10 0 0"/><component objectid="2"/></components></object>
 </resources>
 <build><item objectid="1"/><item objectid="3" transform="1 0 0 0 1 0 0 0 1 0 0 5"/></build>
</model>
"""

PLAIN = """<?xml version="1.0"?>
<model unit="millimeter" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">
 <resources><object id="1" type="model"><mesh>
  <vertices><vertex x="0" y="0" z="0"/><vertex x="10" y="0" z="0"/><vertex x="0" y="10" z="0"/><vertex x="0" y="0" z="10"/></vertices>
  <triangles><triangle v1="0" v2="2" v3="1"/><triangle v1="0" v2="1" v3="3"/><triangle v1="1" v2="2" v3="3"/><triangle v1="0" v2="3" v3="2"/></triangles>
 </mesh></object></resources>
 <build><item objectid="1" transform="1 0 0 0 1 0 0 0 1 5 5 0"/></build>
</model>
"""

CONTENT_TYPES = """<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
 <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
 <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
</Types>
"""

RELS = """<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
 <Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
</Relationships>
"""


def write(target, name, data):
    folder = os.path.join(HERE, "seeds", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def package(path, model, compression, rels=True):
    with zipfile.ZipFile(path, "w", compression) as z:
        z.writestr("[Content_Types].xml", CONTENT_TYPES)
        if rels:
            z.writestr("_rels/.rels", RELS)
        z.writestr("3D/3dmodel.model", model)


def threemf():
    folder = os.path.join(HERE, "seeds", "threemf")
    os.makedirs(folder, exist_ok=True)
    package(os.path.join(folder, "colours_stored.3mf"), MODEL, zipfile.ZIP_STORED)
    package(os.path.join(folder, "colours_deflated.3mf"), MODEL, zipfile.ZIP_DEFLATED)
    package(os.path.join(folder, "plain_no_rels.3mf"), PLAIN, zipfile.ZIP_STORED, rels=False)
    write("threemf_model", "colours.model", MODEL)
    write("threemf_model", "plain.model", PLAIN)


def tetra_buffers():
    """Positions (f32), u8 RGBA colours (normalised) and u16 indices of a tetrahedron."""
    pos = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    col = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 255, 255)]
    idx = [0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2]
    p = b"".join(struct.pack("<3f", *v) for v in pos)
    c = b"".join(struct.pack("<4B", *v) for v in col)
    i = struct.pack("<12H", *idx)
    return p, c, i


def gltf_doc(buffer_uri, blen, plen, clen, ilen):
    buf = {"byteLength": blen}
    if buffer_uri is not None:
        buf["uri"] = buffer_uri
    return {
        "asset": {"version": "2.0", "generator": "mosculp fuzz seeds"},
        "scene": 0,
        "scenes": [{"name": "seed", "nodes": [0], "extras": {"mosculp": {"title": "seed"}}}],
        "nodes": [
            {"name": "root", "children": [1], "translation": [0, 0, 1]},
            {"name": "part", "mesh": 0, "scale": [-1, 1, 1],
             "extras": {"mosculp": {"role": "sculpture"}}},
        ],
        "meshes": [{"name": "tetra", "primitives": [
            {"attributes": {"POSITION": 0, "COLOR_0": 1}, "indices": 2, "material": 0, "mode": 4},
            {"attributes": {"POSITION": 0}, "indices": 2, "material": 1},
        ]}],
        "materials": [
            {"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1]}},
            {"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 1]},
             "extras": {"partColor": [0.2, 0.4, 0.6, 1]}},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 1]},
            {"bufferView": 1, "componentType": 5121, "normalized": True, "count": 4,
             "type": "VEC4"},
            {"bufferView": 2, "componentType": 5123, "count": 12, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": plen},
            {"buffer": 0, "byteOffset": plen, "byteLength": clen},
            {"buffer": 0, "byteOffset": plen + clen, "byteLength": ilen},
        ],
        "buffers": [buf],
    }


def gltf():
    p, c, i = tetra_buffers()
    data = p + c + i
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    doc = gltf_doc(uri, len(data), len(p), len(c), len(i))
    write("gltf", "tetra_data_uri.gltf", json.dumps(doc, indent=1))
    # GLB: the same document with its buffer in the BIN chunk (each chunk padded to 4 bytes).
    doc = gltf_doc(None, len(data), len(p), len(c), len(i))
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    binary = data + b"\0" * (-len(data) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(binary), 0x004E4942) + binary
    write("glb", "tetra.glb", struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


if __name__ == "__main__":
    threemf()
    gltf()
