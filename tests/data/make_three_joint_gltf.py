#!/usr/bin/env python3
"""Writes three_joint.gltf: a hand-built 3-joint skin whose matrices are worked out by hand.

Nodes: Rig (not a joint, T(1,0,0)) -> Hip (T(0,1,0)) -> Knee (T(0,1,0), 90 degrees about +Z)
-> Ankle (T(0,1,0)); and Body, the skinned mesh node, with a translation of (5,5,5) that the
glTF spec says to ignore. Absolute bind transforms: Hip T(1,1,0); Knee T(1,2,0)*Rz(90);
Ankle T(0,2,0)*Rz(90). The inverse bind matrices below are their inverses. One clip, "Bend":
Knee rotation LINEAR from Rz(90) at t=0 to identity at t=1, and Hip translation STEP
(0,1,0) at t=0, (0,2,0) at t=0.5. Run it from this folder to regenerate the file.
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


FLOAT, U16 = 5126, 5123
positions = [1, 1, 0, 1, 2, 0, 0, 2, 0, 1.5, 1, 0]
pos = add("f", positions, FLOAT, "VEC3", 4, {"min": [0, 1, 0], "max": [1.5, 2, 0]})
joints = add("H", [0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0], U16, "VEC4", 4)
# The second vertex's weights sum to 0.5 on purpose: the processor must renormalise them.
weights = add("f", [1, 0, 0, 0, 0.25, 0.25, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0], FLOAT, "VEC4", 4)
indices = add("H", [0, 3, 1, 1, 3, 2], U16, "SCALAR", 6)
inverse_bind = add("f", [
    1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -1, 0, 1,   # Hip:   T(-1,-1,0)
    0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, -2, 1, 0, 1,   # Knee:  Rz(-90) * T(-1,-2,0)
    0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, -2, 0, 0, 1,   # Ankle: Rz(-90) * T(0,-2,0)
], FLOAT, "MAT4", 3)
s = math.sqrt(0.5)
bend_times = add("f", [0, 1], FLOAT, "SCALAR", 2, {"min": [0], "max": [1]})
bend_values = add("f", [0, 0, s, s, 0, 0, 0, 1], FLOAT, "VEC4", 2)
step_times = add("f", [0, 0.5], FLOAT, "SCALAR", 2, {"min": [0], "max": [0.5]})
step_values = add("f", [0, 1, 0, 0, 2, 0], FLOAT, "VEC3", 2)

doc = {
    "asset": {"version": "2.0", "generator": "make_three_joint_gltf.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 4]}],
    "nodes": [
        {"name": "Rig", "translation": [1, 0, 0], "children": [1]},
        {"name": "Hip", "translation": [0, 1, 0], "children": [2]},
        {"name": "Knee", "translation": [0, 1, 0], "rotation": [0, 0, s, s], "children": [3]},
        {"name": "Ankle", "translation": [0, 1, 0]},
        {"name": "Body", "mesh": 0, "skin": 0, "translation": [5, 5, 5]},
    ],
    "meshes": [{"name": "Leg", "primitives": [{
        "attributes": {"POSITION": pos, "JOINTS_0": joints, "WEIGHTS_0": weights},
        "indices": indices, "material": 0}]}],
    "materials": [{"name": "Skin", "pbrMetallicRoughness": {
        "baseColorFactor": [0.8, 0.6, 0.4, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5}}],
    "skins": [{"name": "LegSkin", "joints": [1, 2, 3], "inverseBindMatrices": inverse_bind}],
    "animations": [{"name": "Bend", "samplers": [
        {"input": bend_times, "output": bend_values, "interpolation": "LINEAR"},
        {"input": step_times, "output": step_values, "interpolation": "STEP"}],
        "channels": [
            {"sampler": 0, "target": {"node": 2, "path": "rotation"}},
            {"sampler": 1, "target": {"node": 1, "path": "translation"}}]}],
    "accessors": accessors,
    "bufferViews": views,
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
}
with open("three_joint.gltf", "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
