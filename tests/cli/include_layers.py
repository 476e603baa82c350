#!/usr/bin/env python3
"""Checks every #include in engine/, tools/ and game/ against the libraries' CMake links.

The build writes module_layers.json (cmake/ModuleLayers.cmake): the engine's module order, which
target builds each folder, and each target's PUBLIC and PRIVATE links. A file may include its own
target's headers and those of a target its target links, directly or through PUBLIC links; a header
of a library only what the library links PUBLIC, since its users see it. Engine modules may link
only modules earlier in the order, no target may reach itself through links, and the pipeline must
not reach GL.

  include_layers.py --layers build/module_layers.json --root SOURCE_DIR [--inject FILE:HEADER]...

--inject adds an include to a file before checking, so a test can show a forbidden edge is caught.
Exit status 0 when every edge is allowed, 1 with one line per problem otherwise.
"""

import argparse
import json
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SCANNED = ("engine", "tools", "game")
# Reaching any of these means the target needs a GL context or a window.
GL_LIBRARIES = {"walker_graphics", "walker_app", "walker_input", "glfw", "OpenGL::EGL", "OpenGL::GL"}


def owner(path, folders):
    """The target that builds `path` (relative, '/'-separated): the longest matching folder."""
    best = None
    for folder in folders:
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return folders[best] if best else None


def closure(start, targets, public_only):
    """Targets reachable from `start`'s links: its own (PUBLIC only when public_only), then PUBLIC."""
    first = list(targets[start]["public"])
    if not public_only:
        first += targets[start]["private"]
    reached, pending = set(), first
    while pending:
        name = pending.pop()
        if name in reached:
            continue
        reached.add(name)
        if name in targets:
            pending.extend(targets[name]["public"])
    return reached


def all_links(start, targets):
    """Everything `start` ends up linked with, PUBLIC and PRIVATE, recursively."""
    reached, pending = set(), [start]
    while pending:
        name = pending.pop()
        if name not in targets:
            continue
        for lib in targets[name]["public"] + targets[name]["private"]:
            if lib not in reached:
                reached.add(lib)
                pending.append(lib)
    return reached


def find_cycle(targets):
    state = {}

    def visit(name, path):
        state[name] = "open"
        for lib in targets[name]["public"] + targets[name]["private"]:
            if lib not in targets:
                continue
            if state.get(lib) == "open":
                return path + [name, lib]
            if lib not in state:
                found = visit(lib, path + [name])
                if found:
                    return found
        state[name] = "done"
        return None

    for name in targets:
        if name not in state:
            found = visit(name, [])
            if found:
                return found
    return None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--layers", required=True)
    parser.add_argument("--root", required=True)
    parser.add_argument("--inject", action="append", default=[])
    args = parser.parse_args()

    with open(args.layers) as f:
        layers = json.load(f)
    order, folders, targets = layers["order"], layers["folders"], layers["targets"]
    problems = []

    module_rank = {"walker_" + name: i for i, name in enumerate(order)}
    for target, rank in module_rank.items():
        if target not in targets:
            problems.append(f"{target}: in the module order but not a target")
            continue
        for lib in targets[target]["public"] + targets[target]["private"]:
            if lib in targets and lib not in module_rank:
                problems.append(f"{target} links {lib}, which is not an engine module")
            elif lib in module_rank and module_rank[lib] >= rank:
                problems.append(f"{target} links {lib}, which is not earlier in {order}")
    cycle = find_cycle(targets)
    if cycle:
        problems.append("link cycle: " + " -> ".join(cycle))
    if "pipeline" in targets:
        gl = sorted(all_links("pipeline", targets) & GL_LIBRARIES)
        if gl:
            problems.append(f"pipeline links {', '.join(gl)}: it must build without GL")

    injected = {}
    for item in args.inject:
        file, header = item.split(":", 1)
        injected.setdefault(file, []).append(header)

    checked = 0
    for top in SCANNED:
        for directory, _, names in os.walk(os.path.join(args.root, top)):
            for name in sorted(names):
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.relpath(os.path.join(directory, name), args.root).replace(os.sep, "/")
                target = owner(path, folders)
                if target is None or target not in targets:
                    problems.append(f"{path}: no target builds this folder (add it to module_layers)")
                    continue
                is_header = name.endswith(".h") and targets[target]["type"] != "EXECUTABLE"
                allowed = closure(target, targets, public_only=is_header) | {target}
                with open(os.path.join(args.root, path), encoding="utf-8") as f:
                    lines = f.read().splitlines()
                lines += ['#include "%s"' % h for h in injected.get(path, [])]
                for number, line in enumerate(lines, 1):
                    match = INCLUDE.match(line)
                    if not match:
                        continue
                    included = match.group(1)
                    if not included.startswith(tuple(top_ + "/" for top_ in SCANNED)):
                        continue  # a sibling file, a test-support header or a system library
                    checked += 1
                    other = owner(included, folders)
                    if other is None:
                        problems.append(f"{path}:{number}: {included} is in no known folder")
                    elif other not in allowed:
                        kind = "PUBLIC " if is_header else ""
                        problems.append(
                            f"{path}:{number}: includes {included} ({other}), but {target} does "
                            f"not link {other} {kind}(order: {' < '.join(order)})")
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} layering problem(s)")
        return 1
    print(f"{checked} project includes checked against {len(targets)} targets: all follow the links")
    return 0


if __name__ == "__main__":
    sys.exit(main())
