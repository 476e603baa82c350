#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets.

glTF seeds (fuzz_gltf_import), from tests/data/three_joint.gltf: the valid file (text and .glb),
then one file per malformed case the pipeline tests pin down (each a small edit of the valid
one), so the fuzzer starts next to every error path, a textured variant with an embedded PNG,
a dense variant (a strip of 288 triangles) for the mesh codecs, a clip too long for key reduction
to check, and a scale that carries the bind pose past a float. Model seeds (fuzz_model_reader),
from .model files compiled by contentc: the valid file plus the container cases of the reader
tests (truncations, bad magic, version, byte order, section count, checksum), the quantised keys'
cases when the model has quantised tracks (unknown key encoding, a range that is not finite, a
negative step, a rotation range outside [-1, 1], a bad smallest-three index; valid.gltf's clip is
too short to be quantised, so none today), from the textured one, the texture section's cases
(wrong size, unknown encoding, damaged PNG, a PNG chunk past the end), and, from the dense one built with the mesh codecs,
their decode paths (damaged codec headers, cut streams, a flipped byte).
Usage: make_corpus.py SOURCE_DIR GLTF_OUT_DIR [MODEL_FILE MODEL_OUT_DIR [TEXTURED_MODEL_FILE
[KEYED_MODEL_FILE [CODECS_MODEL_FILE]]]] where the model files are `contentc build` of
GLTF_OUT_DIR/valid.gltf, textured.gltf and keyed.gltf (whose clip has enough keys to be
quantised), and `contentc build --mesh-codecs` of GLTF_OUT_DIR/dense.gltf.
"""
import base64
import copy
import json
import math
import os
import struct
import sys
import zlib


def glb(doc):
    """Packs a document with one data-URI buffer into a binary .glb (JSON chunk + BIN chunk)."""
    doc = copy.deepcopy(doc)
    uri = doc["buffers"][0].pop("uri")
    blob = base64.b64decode(uri.split(",", 1)[1])
    blob += b"\0" * (-len(blob) % 4)
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    body += struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def tiny_png(width, height):
    """An RGBA8 PNG of a colour ramp, written by hand so the seeds need nothing but Python."""
    rows = b"".join(
        b"\0" + b"".join(bytes((x * 60 % 256, y * 60 % 256, 128, 255)) for x in range(width))
        for y in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def keyed(doc, seconds_per_key=0.1):
    """Bend's rotation keyed 12 times and its translation made linear with 12 keys, in a second
    buffer, so the compiled file quantises both tracks (short tracks stay floats). With keys
    hundreds of seconds apart, the clip is too long for key reduction to check."""
    keys = 12
    times = [k * seconds_per_key for k in range(keys)]
    rotations = []
    translations = []
    for k in range(keys):
        half = 0.2 * math.sin(0.9 * k)  # a swing, so key reduction keeps the keys
        rotations += [0.0, 0.0, math.sin(half), math.cos(half)]
        translations += [0.05 * math.sin(k), 0.0, 0.003 * k * k]
    blob = (struct.pack("<%df" % keys, *times) + struct.pack("<%df" % len(rotations), *rotations) +
            struct.pack("<%df" % len(translations), *translations))
    buffer = len(doc["buffers"])
    doc["buffers"].append({"byteLength": len(blob), "uri": "data:application/octet-stream;base64," +
                           base64.b64encode(blob).decode()})
    view = len(doc["bufferViews"])
    doc["bufferViews"] += [
        {"buffer": buffer, "byteOffset": 0, "byteLength": 4 * keys},
        {"buffer": buffer, "byteOffset": 4 * keys, "byteLength": 16 * keys},
        {"buffer": buffer, "byteOffset": 20 * keys, "byteLength": 12 * keys}]
    accessor = len(doc["accessors"])
    doc["accessors"] += [
        {"bufferView": view, "componentType": 5126, "count": keys, "type": "SCALAR",
         "min": [times[0]], "max": [times[-1]]},
        {"bufferView": view + 1, "componentType": 5126, "count": keys, "type": "VEC4"},
        {"bufferView": view + 2, "componentType": 5126, "count": keys, "type": "VEC3"}]
    rotation, translation = doc["animations"][0]["samplers"]
    rotation.update(input=accessor, output=accessor + 1)
    translation.update(input=accessor, output=accessor + 2, interpolation="LINEAR")


def dense(doc):
    """The leg's mesh replaced by a strip of 6 x 24 quads up the three joints, in a second buffer:
    enough vertices and triangles that meshoptimizer's codecs make both mesh streams smaller."""
    columns, rows = 6, 24
    positions, joints, weights, indices = [], [], [], []
    for y in range(rows + 1):
        height = 2.0 * y / rows              # the joints sit at heights 2, 1 and 0
        for x in range(columns + 1):
            positions += [0.25 * x / columns - 0.125, 2.0 - height, 0.02 * math.sin(x + y)]
            lower = min(int(height), 1)
            blend = height - lower
            joints += [lower, lower + 1, 0, 0]
            weights += [1.0 - blend, blend, 0.0, 0.0]
    for y in range(rows):
        for x in range(columns):
            a = y * (columns + 1) + x
            b = a + columns + 1
            indices += [a, a + 1, b, a + 1, b + 1, b]
    count = len(positions) // 3
    parts = [struct.pack("<%df" % len(positions), *positions),
             struct.pack("<%dH" % len(joints), *joints),
             struct.pack("<%df" % len(weights), *weights),
             struct.pack("<%dH" % len(indices), *indices)]
    buffer = len(doc["buffers"])
    blob = b"".join(parts)
    doc["buffers"].append({"byteLength": len(blob), "uri": "data:application/octet-stream;base64," +
                           base64.b64encode(blob).decode()})
    view, accessor, offset = len(doc["bufferViews"]), len(doc["accessors"]), 0
    for part in parts:
        doc["bufferViews"].append({"buffer": buffer, "byteOffset": offset, "byteLength": len(part)})
        offset += len(part)
    doc["accessors"] += [
        {"bufferView": view, "componentType": 5126, "count": count, "type": "VEC3",
         "min": [min(positions[i::3]) for i in range(3)],
         "max": [max(positions[i::3]) for i in range(3)]},
        {"bufferView": view + 1, "componentType": 5123, "count": count, "type": "VEC4"},
        {"bufferView": view + 2, "componentType": 5126, "count": count, "type": "VEC4"},
        {"bufferView": view + 3, "componentType": 5123, "count": len(indices), "type": "SCALAR"}]
    doc["meshes"][0]["primitives"][0].update(
        attributes={"POSITION": accessor, "JOINTS_0": accessor + 1, "WEIGHTS_0": accessor + 2},
        indices=accessor + 3)


def main():
    source, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(source, "tests/data/three_joint.gltf")) as f:
        good = json.load(f)

    cases = {}
    cases["valid.gltf"] = good

    def edit(name, change):
        doc = copy.deepcopy(good)
        change(doc)
        cases[name] = doc

    edit("accessor_past_view.gltf", lambda d: d["accessors"][0].update(count=400))
    edit("view_past_buffer.gltf", lambda d: d["bufferViews"][0].update(byteOffset=4000))
    edit("index_past_vertices.gltf", lambda d: d["accessors"][3].update(
        type="SCALAR", componentType=5125, count=1, byteOffset=0))
    edit("node_cycle.gltf", lambda d: d["nodes"][3].update(children=[1]))
    edit("bad_child.gltf", lambda d: d["nodes"][3].update(children=[99]))
    edit("output_count.gltf", lambda d: d["accessors"][d["animations"][0]["samplers"][0]["output"]]
         .update(count=1))
    edit("joint_not_in_scene.gltf", lambda d: (d["nodes"].append({"name": "Stray"}),
                                               d["skins"][0]["joints"].append(len(d["nodes"]) - 1)))
    edit("bad_joint.gltf", lambda d: d["skins"][0]["joints"].append(77))
    edit("huge_count.gltf", lambda d: (d["accessors"][0].pop("bufferView"),
                                       d["accessors"][0].update(count=1 << 30)))
    edit("inf_transform.gltf", lambda d: d["nodes"][0].update(translation=[0, 1e39, 0]))
    edit("zero_length_clip.gltf", lambda d: [d["accessors"][s["input"]].update(count=1)
                                             for s in d["animations"][0]["samplers"]])
    edit("missing_texture.gltf", lambda d: (
        d.update(images=[{"uri": "lost.png"}], textures=[{"source": 0}]),
        d["materials"][0]["pbrMetallicRoughness"].update(baseColorTexture={"index": 0})))
    edit("textured.gltf", lambda d: (
        d.update(images=[{"name": "ramp", "uri": "data:image/png;base64," +
                          base64.b64encode(tiny_png(4, 2)).decode()}], textures=[{"source": 0}]),
        d["materials"][0]["pbrMetallicRoughness"].update(baseColorTexture={"index": 0})))
    edit("keyed.gltf", keyed)
    edit("long_clip.gltf", lambda d: keyed(d, 1000.0))
    edit("huge_scale.gltf", lambda d: d["nodes"][0].update(scale=[3e38, 3e38, 3e38]))
    edit("dense.gltf", dense)
    edit("bad_sampler.gltf", lambda d: d["animations"][0]["channels"][0].update(sampler=9))
    edit("sparse.gltf", lambda d: d["accessors"][0].update(
        sparse={"count": 1, "indices": {"bufferView": 0, "componentType": 5125},
                "values": {"bufferView": 0}}))

    for name, doc in cases.items():
        with open(os.path.join(out, name), "w") as f:
            json.dump(doc, f, separators=(",", ":"))
    binary = glb(good)
    with open(os.path.join(out, "valid.glb"), "wb") as f:
        f.write(binary)
    with open(os.path.join(out, "truncated.glb"), "wb") as f:
        f.write(binary[: len(binary) // 2])
    for name, text in {"empty.gltf": b"", "brace.gltf": b"{", "junk.gltf": b"not json at all",
                       "bad_glb_header.glb": b"glTF\x02\0\0\0garbage"}.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(text)


def reseal(data):
    """Recomputes every section checksum, so that an edited payload reaches the type readers."""
    data = bytearray(data)
    count = struct.unpack_from("<H", data, 14)[0]
    at = 16
    for _ in range(count):
        length = struct.unpack_from("<I", data, at + 8)[0]
        struct.pack_into("<I", data, at + 12, zlib.crc32(data[at + 16:at + 16 + length]))
        at += 16 + length
    return bytes(data)


def texture_seeds(model_path, out):
    """The texture section's error cases, from a model with one PNG texture."""
    with open(model_path, "rb") as f:
        good = f.read()
    at = good.index(b"TEXR") + 16          # the section payload
    name_length = struct.unpack_from("<I", good, at + 4)[0]
    width_at = at + 8 + name_length         # width, height, encoding, byte count, image
    image_at = width_at + 16
    image_bytes = struct.unpack_from("<I", good, width_at + 12)[0]

    def patched(offset, data):
        return reseal(good[:offset] + data + good[offset + len(data):])

    seeds = {
        "textured.model": good,
        "texture_wrong_size.model": patched(width_at, struct.pack("<I", 5)),
        "texture_huge_size.model": patched(width_at, struct.pack("<II", 16384, 16384)),
        "texture_unknown_encoding.model": patched(width_at + 8, b"DDS "),
        "texture_jpeg_header.model": patched(width_at + 8, b"JPEG"),
        "texture_damaged_png.model": patched(image_at + 33, b"\xff\xff"),
        "texture_short_png.model": patched(width_at + 12, struct.pack("<I", 20)),
        # The PNG's last chunk (IEND) claims 2 GiB: refused before stb_image grows a buffer to it.
        "texture_chunk_past_end.model": patched(image_at + image_bytes - 12,
                                                struct.pack(">I", 0x7FFFFF00)),
    }
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


def quantised_tracks(data):
    """(record offset, target, interpolation, keys) of each quantised track in the ANIM section."""
    at = data.index(b"ANIM") + 16
    found = []
    clips, = struct.unpack_from("<I", data, at)
    at += 4
    for _ in range(clips):
        name_length, = struct.unpack_from("<I", data, at)
        at += 4 + name_length + 4
        runs, = struct.unpack_from("<I", data, at)
        at += 4
        run_keys = []
        for _ in range(runs):
            keys, = struct.unpack_from("<I", data, at)
            run_keys.append(keys)
            at += 4 + 4 * keys
        tracks, = struct.unpack_from("<I", data, at)
        at += 4
        for _ in range(tracks):
            _, target, interpolation, encoding, _, run = struct.unpack_from("<IBBBBI", data, at)
            components = 4 if target == 1 else 3
            cubic = interpolation == 2
            keys = run_keys[run]
            if encoding == 1:
                found.append((at, target, interpolation, keys))
                ranges = 2 * components * (2 if cubic else 1)
                size = 4 * ranges + 2 * keys * (3 + (2 * components if cubic else 0))
            else:
                size = 4 * keys * (3 if cubic else 1) * components
            at += 12 + size
    return found


def model_seeds(model_path, out):
    with open(model_path, "rb") as f:
        good = f.read()
    os.makedirs(out, exist_ok=True)

    def patched(at, data):
        return good[:at] + data + good[at + len(data):]

    seeds = {
        "valid.model": good,
        "header_only.model": good[:16],
        "half.model": good[: len(good) // 2],
        "one_short.model": good[:-1],
        "trailing.model": good + b"\0",
        "bad_magic.model": patched(0, b"XKCF"),
        "bad_version.model": patched(4, struct.pack("<H", 99)),
        "swapped_bom.model": patched(6, struct.pack("<H", 0xFFFE)),
        "many_sections.model": patched(14, struct.pack("<H", 0xFFFF)),
        "huge_section.model": patched(24, struct.pack("<I", 0xFFFFFFF0)),
        "bad_crc.model": patched(28, b"\xde\xad\xbe\xef"),
    }
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


def key_seeds(model_path, out):
    """The quantised keys' error cases, from a model whose clip has quantised tracks."""
    with open(model_path, "rb") as f:
        good = f.read()

    def patched(at, data):
        return good[:at] + data + good[at + len(data):]

    seeds = {"keyed.model": good}
    tracks = quantised_tracks(good)
    rotations = [t for t in tracks if t[1] == 1 and t[2] != 2]
    if tracks:
        first = tracks[0][0]
        seeds["keys_unknown_encoding.model"] = reseal(patched(first + 6, b"\x02"))
        seeds["keys_nan_range.model"] = reseal(patched(first + 12, struct.pack("<f", float("nan"))))
    if rotations:
        ranges = rotations[0][0] + 12  # 4 minima, 4 steps, then 3 words per key
        words = ranges + 32
        seeds["keys_negative_step.model"] = reseal(patched(ranges + 16, struct.pack("<f", -1e-3)))
        seeds["keys_rotation_range.model"] = reseal(patched(ranges, struct.pack("<f", -2.0)))
        # Key 0 made to drop x while w is kept at 0.9 (its minimum, with no step): x, rebuilt, is
        # then smaller than w, which the reader refuses as a bad smallest-three index.
        word2, = struct.unpack_from("<H", good, words + 4)
        bad = patched(ranges + 12, struct.pack("<f", 0.9))
        bad = bad[:ranges + 28] + struct.pack("<f", 0.0) + bad[ranges + 32:]
        bad = bad[:words + 4] + struct.pack("<H", word2 & ~0x6000) + bad[words + 6:]
        seeds["keys_bad_index.model"] = reseal(bad)
    if not rotations:
        sys.exit("%s has no quantised rotation track" % model_path)
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


def section_at(data, tag):
    """Offset of the payload of the section named `tag`, walking the section table."""
    count = struct.unpack_from("<H", data, 14)[0]
    at = 16
    for _ in range(count):
        length = struct.unpack_from("<I", data, at + 8)[0]
        if data[at:at + 4] == tag:
            return at + 16
        at += 16 + length
    sys.exit("no %r section" % tag)


def codec_seeds(model_path, out):
    """The mesh codecs' decode paths, from a model built with `contentc build --mesh-codecs`: the
    valid file, then each stream's codec header byte damaged and each stream cut short (lengths and
    checksums made to agree, so the reader reaches the codec)."""
    with open(model_path, "rb") as f:
        good = f.read()
    section = section_at(good, b"MESH")
    header = section - 16
    vertex_encoding = good[section + 30]
    vertex_length, = struct.unpack_from("<I", good, section + 72)
    vertex_stream = section + 76
    index_at = vertex_stream + vertex_length       # index count, encoding, 3 zero bytes, length
    index_encoding = good[index_at + 4]
    index_length, = struct.unpack_from("<I", good, index_at + 8)
    index_stream = index_at + 12
    if vertex_encoding != 1 or index_encoding != 2:
        sys.exit("%s: the mesh streams are not codec-encoded (vertex %d, index %d); build it with "
                 "--mesh-codecs" % (model_path, vertex_encoding, index_encoding))

    def patched(offset, data):
        return reseal(good[:offset] + data + good[offset + len(data):])

    def cut(stream, length_at, length, by):
        data = bytearray(good[:stream + length - by] + good[stream + length:])
        struct.pack_into("<I", data, length_at, length - by)
        section_length, = struct.unpack_from("<I", data, header + 8)
        struct.pack_into("<I", data, header + 8, section_length - by)
        return reseal(data)

    seeds = {
        "codecs.model": good,
        "codecs_vertex_header.model": patched(vertex_stream, b"\x00"),
        "codecs_index_header.model": patched(index_stream, b"\x00"),
        "codecs_vertex_cut.model": cut(vertex_stream, section + 72, vertex_length, 5),
        "codecs_index_cut.model": cut(index_stream, index_at + 8, index_length, 3),
        "codecs_vertex_flipped.model": patched(vertex_stream + vertex_length // 2,
                                               bytes([good[vertex_stream + vertex_length // 2] ^ 0xA5])),
    }
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
    if len(sys.argv) > 4:
        model_seeds(sys.argv[3], sys.argv[4])
    if len(sys.argv) > 5:
        texture_seeds(sys.argv[5], sys.argv[4])
    if len(sys.argv) > 6:
        key_seeds(sys.argv[6], sys.argv[4])
    if len(sys.argv) > 7:
        codec_seeds(sys.argv[7], sys.argv[4])
