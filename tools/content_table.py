#!/usr/bin/env python3
"""Prints the size and load-time table of docs/content-pipeline.md.

For every shared asset (../shared/assets/*.glb) and the generated hero (BUILD/content/src/hero.glb)
it compiles the source with BUILD/bin/contentc, compares the sizes, then runs
BUILD/bin/bench_content_load (ContentManager load against tinygltf's LoadBinaryFromFile, which also
decodes the images) and reports the fastest of the repetitions.
Usage: tools/content_table.py [BUILD_DIR] [REPETITIONS]   (defaults: build, 5)
"""
import json
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build"))
repetitions = sys.argv[2] if len(sys.argv) > 2 else "5"
assets = os.path.normpath(os.path.join(root, "..", "shared", "assets"))

sources = {}
if os.path.isdir(assets):
    for name in sorted(os.listdir(assets)):
        if name.endswith(".glb"):
            sources[name[:-4]] = os.path.join(assets, name)
hero = os.path.join(build, "content", "src", "hero.glb")
if os.path.exists(hero):
    sources["hero"] = hero
if not sources:
    sys.exit("content_table: no sources found (../shared/assets, or build the hero first)")

sizes = {}
with tempfile.TemporaryDirectory() as out:
    for name, source in sources.items():
        compiled = os.path.join(out, name + ".model")
        subprocess.run([os.path.join(build, "bin", "contentc"), "build", source, "-o", compiled],
                       check=True, stderr=subprocess.DEVNULL)
        sizes[name] = (os.path.getsize(source), os.path.getsize(compiled))

with tempfile.TemporaryDirectory() as out:
    results = os.path.join(out, "bench.json")
    subprocess.run(
        [os.path.join(build, "bin", "bench_content_load"),
         "--benchmark_filter=BM_(ContentManagerLoad|TinyGltfLoadBinary)/",
         "--benchmark_repetitions=" + repetitions, "--benchmark_out=" + results,
         "--benchmark_out_format=json"],
        check=True, stdout=subprocess.DEVNULL)
    with open(results) as f:
        bench = json.load(f)
best = {}
for run in bench["benchmarks"]:
    if run.get("run_type") != "iteration" or run.get("error_occurred"):
        continue
    name = run["run_name"]
    best[name] = min(best.get(name, float("inf")), run["real_time"])  # milliseconds


def ms(value):
    return "-" if value is None else "%.3f ms" % value


print("| model | source .glb | .model | ratio | ContentManager load | tinygltf LoadBinaryFromFile "
      "| speed-up |")
print("|---|---|---|---|---|---|---|")
for name, (source, compiled) in sizes.items():
    load = best.get("BM_ContentManagerLoad/" + name)
    gltf = best.get("BM_TinyGltfLoadBinary/" + name)
    speed = "-" if not load or not gltf else "%.1fx" % (gltf / load)
    print("| %s | %.1f KB | %.1f KB | %.2fx | %s | %s | %s |" % (
        name, source / 1000, compiled / 1000, compiled / source, ms(load), ms(gltf), speed))
