#!/usr/bin/env python3
"""An independent glTF evaluator for `contentc pose`: reads a .glb or a .gltf, poses one clip at the times of a
pose report (linear: lerp/slerp, step, cubic Hermite), and checks the report's joint matrices and
skinned vertex positions against its own, in the source file's vertex order. Pure Python on purpose:
it shares no code with the engine. Usage: pose_reference.py FILE.glb|FILE.gltf REPORT.json"""
import base64
import json
import math
import os
import struct
import sys


def read_glb(path):
    data = open(path, "rb").read()
    magic, _, length = struct.unpack_from("<III", data, 0)
    assert magic == 0x46546C67, "not a .glb"
    offset, doc, binary = 12, None, b""
    while offset < length:
        size, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8 : offset + 8 + size]
        if kind == 0x4E4F534A:
            doc = json.loads(chunk)
        elif kind == 0x004E4942:
            binary = chunk
        offset += 8 + size
    return doc, binary


def read_gltf(path):
    """A .gltf with one buffer, embedded as a data URI or in a file beside it."""
    doc = json.load(open(path))
    uri = doc["buffers"][0]["uri"]
    if uri.startswith("data:"):
        return doc, base64.b64decode(uri.split(",", 1)[1])
    return doc, open(os.path.join(os.path.dirname(path), uri), "rb").read()


COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
FORMATS = {5126: ("f", 4), 5125: ("I", 4), 5123: ("H", 2), 5121: ("B", 1), 5122: ("h", 2), 5120: ("b", 1)}
NORMALISE = {5121: 255.0, 5123: 65535.0, 5120: 127.0, 5122: 32767.0}


def accessor(doc, binary, index):
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    code, size = FORMATS[acc["componentType"]]
    count, width = acc["count"], COMPONENTS[acc["type"]]
    stride = view.get("byteStride", size * width)
    base = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    out = []
    for i in range(count):
        values = list(struct.unpack_from("<" + code * width, binary, base + i * stride))
        if acc.get("normalized") and acc["componentType"] in NORMALISE:
            values = [v / NORMALISE[acc["componentType"]] for v in values]
        out.append(values)
    return out


def mat_mul(a, b):  # column-major 4x4 as flat lists of 16
    return [sum(a[k * 4 + r] * b[c * 4 + k] for k in range(4)) for c in range(4) for r in range(4)]


def trs(t, q, s):
    x, y, z, w = q
    r = [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
         2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
         2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)]
    return [r[0] * s[0], r[1] * s[0], r[2] * s[0], 0, r[3] * s[1], r[4] * s[1], r[5] * s[1], 0,
            r[6] * s[2], r[7] * s[2], r[8] * s[2], 0, t[0], t[1], t[2], 1]


def slerp(a, b, u):
    d = sum(x * y for x, y in zip(a, b))
    if d < 0:
        b, d = [-v for v in b], -d
    if d > 0.9995:
        q = [x + (y - x) * u for x, y in zip(a, b)]
    else:
        angle = math.acos(d)
        wa, wb = math.sin((1 - u) * angle) / math.sin(angle), math.sin(u * angle) / math.sin(angle)
        q = [wa * x + wb * y for x, y in zip(a, b)]
    n = math.sqrt(sum(v * v for v in q))
    return [v / n for v in q]


def sample(times, values, interpolation, path, t):
    cubic = interpolation == "CUBICSPLINE"
    value = (lambda k: values[3 * k + 1]) if cubic else (lambda k: values[k])
    if t <= times[0]:
        return value(0)
    if t >= times[-1]:
        return value(len(times) - 1)
    k = max(i for i in range(len(times)) if times[i] <= t)
    if interpolation == "STEP" or k + 1 >= len(times):
        return value(k)
    dt = times[k + 1] - times[k]
    u = (t - times[k]) / dt
    if cubic:
        h = [2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2]
        # Per key: in-tangent, value, out-tangent. From key k's value and out-tangent to key k+1's
        # value and in-tangent.
        p0, m0, p1, m1 = values[3 * k + 1], values[3 * k + 2], values[3 * k + 4], values[3 * k + 3]
        v = [h[0] * a + h[1] * dt * b + h[2] * c + h[3] * dt * d for a, b, c, d in zip(p0, m0, p1, m1)]
        if path == "rotation":
            n = math.sqrt(sum(x * x for x in v))
            v = [x / n for x in v]
        return v
    a, b = value(k), value(k + 1)
    if path == "rotation":
        return slerp(a, b, u)
    return [x + (y - x) * u for x, y in zip(a, b)]


def main():
    doc, binary = read_gltf(sys.argv[1]) if sys.argv[1].endswith(".gltf") else read_glb(sys.argv[1])
    report = json.load(open(sys.argv[2]))
    animations = doc.get("animations", [])
    named = [a for a in animations if a.get("name", "") == report["clip"]]
    # An unnamed clip gets a made-up name from the pipeline; a file with one clip has no doubt.
    clip = named[0] if named else animations[0] if len(animations) == 1 else None
    if clip is None:
        sys.exit(f"clip {report['clip']!r} is not in {sys.argv[1]}")
    channels = []
    for ch in clip["channels"]:
        sampler = clip["samplers"][ch["sampler"]]
        channels.append((ch["target"]["node"], ch["target"]["path"],
                         [v[0] for v in accessor(doc, binary, sampler["input"])],
                         accessor(doc, binary, sampler["output"]), sampler.get("interpolation", "LINEAR")))
    nodes = doc["nodes"]
    scene = doc["scenes"][doc.get("scene", 0)]
    failures = 0
    for pose in report["poses"]:
        t = min(max(pose["time"], 0.0), report["duration"])
        local = {}
        for i, n in enumerate(nodes):
            local[i] = [n.get("translation", [0, 0, 0]), n.get("rotation", [0, 0, 0, 1]), n.get("scale", [1, 1, 1])]
        for node, path, times, values, interpolation in channels:
            if path in ("translation", "rotation", "scale"):
                local[node][{"translation": 0, "rotation": 1, "scale": 2}[path]] = sample(times, values, interpolation, path, t)
        world, order = {}, []

        def visit(i, parent):
            n = nodes[i]
            m = n["matrix"] if "matrix" in n else trs(*local[i])
            world[i] = mat_mul(parent, m)
            order.append(i)
            for c in n.get("children", []):
                visit(c, world[i])

        identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
        for root in scene["nodes"]:
            visit(root, identity)
        extent = 1e-9
        for skin in doc.get("skins", []):
            for j in skin["joints"]:
                extent = max(extent, max(abs(v) for v in world[j][12:15]))
        # Slerp-matched rotations and key reduction (2e-5 of the model's size) leave a few 1e-5
        # units; a plain nlerp between sparse keys is off by 3e-4 to 6e-3 and fails.
        tolerance = 1e-4 * max(1.0, extent)
        worst_joint = 0.0
        for skin in doc.get("skins", []):
            for j in skin["joints"]:
                name = nodes[j].get("name", "")
                got = pose["joints"].get(name)
                if got is None:
                    print(f"t={t}: joint {name} missing from the report"); failures += 1; continue
                worst = max(abs(a - b) for a, b in zip(got, world[j]))
                worst_joint = max(worst_joint, worst)
                if worst > tolerance:
                    print(f"t={t}: joint {name} differs by {worst}"); failures += 1
        expected = []
        for i in order:
            n = nodes[i]
            if "mesh" not in n:
                continue
            skin = doc["skins"][n["skin"]] if "skin" in n else None
            palette = None
            if skin:
                ibm = accessor(doc, binary, skin["inverseBindMatrices"]) if "inverseBindMatrices" in skin else [identity] * len(skin["joints"])
                palette = [mat_mul(world[j], ibm[k]) for k, j in enumerate(skin["joints"])]
            for prim in doc["meshes"][n["mesh"]]["primitives"]:
                positions = accessor(doc, binary, prim["attributes"]["POSITION"])
                if palette and "JOINTS_0" in prim["attributes"]:
                    joints = accessor(doc, binary, prim["attributes"]["JOINTS_0"])
                    weights = accessor(doc, binary, prim["attributes"]["WEIGHTS_0"])
                else:
                    joints = weights = None
                for v, p in enumerate(positions):
                    if joints:
                        # Weights that do not sum to 1 are scaled to, as three.js's loader does
                        # (normalizeSkinWeights); the pipeline normalises them too.
                        total = sum(weights[v][:4])
                        scale = 1.0 / total if total > 0 else 1.0
                        m = [0.0] * 16
                        for k in range(4):
                            if weights[v][k]:
                                w = weights[v][k] * scale
                                m = [a + w * b for a, b in zip(m, palette[joints[v][k]])]
                    else:
                        m = world[i]
                    expected.append([sum(m[c * 4 + r] * (p + [1])[c] for c in range(4)) for r in range(3)])
        got = pose["vertices"]
        if len(got) != len(expected):
            print(f"t={t}: {len(got)} vertices reported, {len(expected)} in the file"); failures += 1
            continue
        worst = max(max(abs(a - b) for a, b in zip(g, e)) for g, e in zip(got, expected))
        if worst > tolerance:
            print(f"t={t}: a skinned vertex differs by {worst}"); failures += 1
        print(f"t={t}: {len(pose['joints'])} joints, {len(got)} vertices, worst joint error "
              f"{worst_joint:.2e}, worst vertex error {worst:.2e} ({worst / extent:.2e} of the joints' "
              f"extent {extent:.3g})")
    sys.exit(1 if failures else 0)


main()
