#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets.

glTF seeds (fuzz_gltf_import), from tests/data/three_joint.gltf: the valid file (text and .glb),
then one file per malformed case the pipeline tests pin down (each a small edit of the valid
one), so the fuzzer starts next to every error path, and a textured variant with an embedded
PNG. Model seeds (fuzz_model_reader), from .model files compiled by contentc: the valid file plus
the container cases of the reader tests (truncations, bad magic, version, byte order, section
count, checksum), and, from the textured one, the texture section's cases (wrong size, unknown
encoding, damaged PNG).
Usage: make_corpus.py SOURCE_DIR GLTF_OUT_DIR [MODEL_FILE MODEL_OUT_DIR [TEXTURED_MODEL_FILE]]
where the model files are `contentc build` of GLTF_OUT_DIR/valid.gltf and textured.gltf.
"""
import base64
import copy
import json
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
    }
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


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


if __name__ == "__main__":
    main()
    if len(sys.argv) > 4:
        model_seeds(sys.argv[3], sys.argv[4])
    if len(sys.argv) > 5:
        texture_seeds(sys.argv[5], sys.argv[4])
