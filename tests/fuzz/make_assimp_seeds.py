#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_assimp_import at run time (nothing of it is committed).

Each seed is one byte naming the format (0 .x, 1 .dae, 2 .fbx, as the target reads it) followed
by the file. Two kinds:
  - real files: the small (<= 64 KiB) .x, .dae and .fbx files of Debian's assimp-testmodels
    (X/, Collada/, FBX/ and FBX/embedded_ascii/), text and binary alike;
  - structure-aware seeds, written here for each format: nesting just under and over the guard's
    limit and far past it, counts at their limits (0, 2^31-1, 2^32-1), names of 64 KiB, and numbers
    at the edges of float and double (1e308, 3.5e38, denormals, -0, nan, inf).
Usage: make_assimp_seeds.py ASSIMP_MODELS_DIR OUT_DIR
"""
import os
import sys

FORMATS = {".x": 0, ".dae": 1, ".fbx": 2}
LIMIT = 512  # pipeline::kMaxNestingDepth
EXTREMES = ["1e308", "-1e308", "3.5e38", "1e-320", "-0", "nan", "inf", "-inf", "4294967296"]
COUNTS = ["0", "2147483647", "4294967295"]
LONG = "n" * 65536


def x_file(depth=1, name="f", count="3", number="1.0"):
    frames = "".join("Frame %s%d {\n" % (name, i) for i in range(depth))
    mesh = ("Mesh {\n%s;\n0.0;0.0;0.0;,\n%s;0.0;0.0;,\n0.0;1.0;0.0;;\n1;\n3;0,1,2;;\n"
            "MeshNormals { 1; 0.0;0.0;1.0;; 1; 3;0,0,0;; }\n}\n") % (count, number)
    anim = ("AnimationSet a { Animation { {%s0} AnimationKey { 2; 2; 0;3;%s,0.0,0.0;;, "
            "10;3;0.0,%s,0.0;;; } } }\n") % (name, number, number)
    return "xof 0303txt 0032\n" + frames + mesh + "}\n" * depth + anim


def dae_file(depth=1, name="n", count="9", number="1"):
    nodes = "".join('<node id="%s%d" name="%s%d" type="JOINT"><matrix>1 0 0 %s 0 1 0 0 0 0 1 0 '
                    '0 0 0 1</matrix>' % (name, i, name, i, number) for i in range(depth))
    return ('<?xml version="1.0"?>\n<COLLADA xmlns="http://www.collada.org/2005/11/'
            'COLLADASchema" version="1.4.1"><library_geometries><geometry id="g"><mesh>'
            '<source id="p"><float_array id="pa" count="%s">0 0 0 %s 0 0 0 1 0</float_array>'
            '<technique_common><accessor source="#pa" count="3" stride="3"><param name="X" '
            'type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>'
            '</accessor></technique_common></source><vertices id="v"><input semantic="POSITION" '
            'source="#p"/></vertices><triangles count="1"><input semantic="VERTEX" source="#v" '
            'offset="0"/><p>0 1 2</p></triangles></mesh></geometry></library_geometries>'
            '<library_visual_scenes><visual_scene id="s">%s<instance_geometry url="#g"/>%s'
            '</visual_scene></library_visual_scenes><scene><instance_visual_scene url="#s"/>'
            '</scene></COLLADA>\n') % (count, number, nodes, "</node>" * depth)


def fbx_file(depth=1, name="m", count="9", number="1"):
    nest = "".join("Model: %d, \"Model::%s%d\", \"Null\" {\n" % (i + 2, name, i)
                   for i in range(depth))
    return ("; FBX 7.4.0 project file\nFBXHeaderExtension: { FBXHeaderVersion: 1003 "
            "FBXVersion: 7400 }\nObjects: {\nGeometry: 1, \"Geometry::g\", \"Mesh\" {\n"
            "Vertices: *%s { a: 0,0,0,%s,0,0,0,1,0 }\nPolygonVertexIndex: *3 { a: 0,1,-3 }\n}\n"
            "%s%s}\nConnections: { C: \"OO\",1,0 }\n") % (count, number, nest, "}\n" * depth)


def main():
    models, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    seeds = {}
    for folder in ["X", "Collada", "FBX", "FBX/embedded_ascii"]:
        path = os.path.join(models, folder)
        if not os.path.isdir(path):
            continue
        for name in sorted(os.listdir(path)):
            full = os.path.join(path, name)
            ext = os.path.splitext(name)[1].lower()
            if ext in FORMATS and os.path.isfile(full) and os.path.getsize(full) <= 65536:
                with open(full, "rb") as f:
                    seeds["real_" + folder.replace("/", "_") + "_" + name] = (ext, f.read())
    for ext, make in [(".x", x_file), (".dae", dae_file), (".fbx", fbx_file)]:
        tag = ext[1:]
        seeds[tag + "_valid"] = (ext, make())
        for depth in (LIMIT - 4, LIMIT + 1, 5000):
            seeds["%s_depth_%d" % (tag, depth)] = (ext, make(depth=depth))
        for count in COUNTS:
            seeds["%s_count_%s" % (tag, count)] = (ext, make(count=count))
        seeds[tag + "_long_name"] = (ext, make(depth=2, name=LONG))
        for i, number in enumerate(EXTREMES):
            seeds["%s_number_%d" % (tag, i)] = (ext, make(number=number))
    for name, (ext, data) in seeds.items():
        if isinstance(data, str):
            data = data.encode()
        with open(os.path.join(out, name), "wb") as f:
            f.write(bytes([FORMATS[ext]]) + data)
    print("%d seeds in %s" % (len(seeds), out))


if __name__ == "__main__":
    main()
