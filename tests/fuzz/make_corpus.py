#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets.

glTF seeds (fuzz_gltf_import), from tests/data/three_joint.gltf: the valid file (text and .glb),
then one file per malformed case the pipeline tests pin down (each a small edit of the valid
one), so the fuzzer starts next to every error path. Model seeds (fuzz_model_reader), from a
.model compiled by contentc: the valid file plus the container cases of the reader tests
(truncations, bad magic, version, byte order, section count, checksum).
Usage: make_corpus.py SOURCE_DIR GLTF_OUT_DIR [MODEL_FILE MODEL_OUT_DIR]
"""
import base64
import copy
import json
import os
import struct
import sys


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
