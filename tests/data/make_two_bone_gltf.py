#!/usr/bin/env python3
"""Writes two_bone.gltf: the guide's worked example, a strip skinned to two bones.

Nodes: Upper (T(0,1,0)) -> Lower (T(0,1,0)); Strip, the skinned mesh. Bind pose = rest pose:
Upper's absolute bind transform is T(0,1,0), Lower's T(0,2,0), so the inverse bind matrices are
T(0,-1,0) and T(0,-2,0). The strip runs from y = 1 to y = 3, 0.5 wide; the vertices at y = 2 are
shared by both bones (vertex 3, at (0.25, 2, 0), is 0.4 Upper and 0.6 Lower). One clip, "Bend",
one second long: Upper turns LINEAR from identity to 30 degrees about +Z, Lower from identity to 60
degrees. Run it from this folder to regenerate the file.
"""
import base64
import json
import math
import struct

blob = bytearray()
views = []
accessors = []


def add(fmt, values, component_type, type_name, count, extra=None):
    while len(blob) % 4:
        blob.append(0)
    offset = len(blob)
    blob.extend(struct.pack("<" + fmt * len(values), *values))
    views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(blob) - offset})
    accessor = {"bufferView": len(views) - 1, "componentType": component_type, "count": count, "type": type_name}
    accessor.update(extra or {})
    accessors.append(accessor)
    return len(accessors) - 1


def rz(degrees):
    half = math.radians(degrees) / 2
    return [0, 0, math.sin(half), math.cos(half)]


FLOAT, U16 = 5126, 5123
positions = [-0.25, 1, 0, 0.25, 1, 0, -0.25, 2, 0, 0.25, 2, 0, -0.25, 3, 0, 0.25, 3, 0]
pos = add("f", positions, FLOAT, "VEC3", 6, {"min": [-0.25, 1, 0], "max": [0.25, 3, 0]})
normals = add("f", [0, 0, 1] * 6, FLOAT, "VEC3", 6)
joints = add("H", [0, 1, 0, 0] * 6, U16, "VEC4", 6)
weights = add("f", [1, 0, 0, 0, 1, 0, 0, 0, 0.6, 0.4, 0, 0, 0.4, 0.6, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0],
              FLOAT, "VEC4", 6)
indices = add("H", [0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4], U16, "SCALAR", 12)
inverse_bind = add("f", [
    1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1,   # Upper: T(0,-1,0)
    1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -2, 0, 1,   # Lower: T(0,-2,0)
], FLOAT, "MAT4", 2)
times = add("f", [0, 1], FLOAT, "SCALAR", 2, {"min": [0], "max": [1]})
upper = add("f", rz(0) + rz(30), FLOAT, "VEC4", 2)
lower = add("f", rz(0) + rz(60), FLOAT, "VEC4", 2)

doc = {
    "asset": {"version": "2.0", "generator": "make_two_bone_gltf.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 2]}],
    "nodes": [
        {"name": "Upper", "translation": [0, 1, 0], "children": [1]},
        {"name": "Lower", "translation": [0, 1, 0]},
        {"name": "Strip", "mesh": 0, "skin": 0},
    ],
    "meshes": [{"name": "Strip", "primitives": [{
        "attributes": {"POSITION": pos, "NORMAL": normals, "JOINTS_0": joints, "WEIGHTS_0": weights},
        "indices": indices, "material": 0}]}],
    "materials": [{"name": "Skin", "pbrMetallicRoughness": {
        "baseColorFactor": [0.8, 0.6, 0.4, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5}}],
    "skins": [{"name": "StripSkin", "joints": [0, 1], "inverseBindMatrices": inverse_bind}],
    "animations": [{"name": "Bend", "samplers": [
        {"input": times, "output": upper, "interpolation": "LINEAR"},
        {"input": times, "output": lower, "interpolation": "LINEAR"}],
        "channels": [
            {"sampler": 0, "target": {"node": 0, "path": "rotation"}},
            {"sampler": 1, "target": {"node": 1, "path": "rotation"}}]}],
    "accessors": accessors,
    "bufferViews": views,
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
}
with open("two_bone.gltf", "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
