#!/usr/bin/env python3
"""The layering rule of src/ (docs/architecture.md), checked on every #include of the sources.

    tools/check_layers.py [SRC_DIR]      exit 0 when the rule holds, 1 with one line per include that breaks it

Data flows one way: app -> solver -> parallel -> backends -> {case, neighbours, measure, output} -> model -> include/shoal.
A file may include its own folder, anything below its layer, and the system and third-party headers. Within
the layer of case, neighbours, measure and output, a folder may include another only if that one does not
include it back (no two folders of a layer depend on each other).
"""
import collections
import os
import re
import sys

LAYERS = {"app": 0, "solver": 1, "parallel": 1.5, "backends": 2, "case": 3, "neighbours": 3, "measure": 3, "output": 3, "model": 4,
          "shoal": 5}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(path):
    """The top folder under src/ (or 'shoal' for include/shoal) that a path or include names."""
    return path.split("/")[0]


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src")
    src = os.path.normpath(src)
    broken, edges = [], collections.defaultdict(set)
    for root, _, names in os.walk(src):
        for name in sorted(names):
            if not name.endswith((".hpp", ".cpp", ".cu", ".cuh")):
                continue
            path = os.path.join(root, name)
            rel = os.path.relpath(path, src)
            mine = folder_of(rel)
            if mine not in LAYERS:
                broken.append(f"{rel}: folder '{mine}' has no layer (add it to tools/check_layers.py and docs)")
                continue
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    theirs = folder_of(m.group(1))
                    if theirs not in LAYERS or theirs == mine:
                        continue  # generated files, third-party headers, the own folder
                    if LAYERS[theirs] < LAYERS[mine]:
                        broken.append(f"{rel}:{number}: includes \"{m.group(1)}\": {mine} is below {theirs}")
                    elif LAYERS[theirs] == LAYERS[mine]:
                        edges[mine].add((theirs, f"{rel}:{number}"))
    for a, targets in edges.items():
        for b, where in targets:
            back = [w for t, w in edges.get(b, ()) if t == a]
            if back and a < b:
                broken.append(f"{where}: {a} includes {b} and {back[0]}: {b} includes {a}")
    for line in broken:
        print(line)
    if broken:
        print(f"check_layers: {len(broken)} include(s) against the rule (docs/architecture.md, 'Layers')")
        return 1
    print("check_layers: every include of src/ follows app -> solver -> parallel -> backends -> "
          "{case, neighbours, measure, output} -> model -> include/shoal")
    return 0


if __name__ == "__main__":
    sys.exit(main())
