#!/usr/bin/env python3
"""The engine's modules (engine/<module>/) and the includes between them.

Each module may include only modules below it in engine/layers.txt (lowest
first; the build makes each module a library from the same list), so
the graph has no cycle and every new feature has one place to plug in. Also:
engine/ has no window-system code (GLFW, a swapchain, a surface), and viewer/,
tools/ and tests/ include the engine only through its module paths; and a
module's private headers (engine/<module>/internal/) are included by that
module and the tests alone, never by another module or a program (the tests
check a module's parts one by one, so a part need not be public for them);
and private is the default: a public header (engine/<module>/X.h) that no
other module or program needs, directly or through another public header of
its module, belongs in internal/ (PUBLIC_ALONE: the few kept, with why).

  tools/check_layers.py              check; print each offending include
  tools/check_layers.py --dot F      also write the module graph (graphviz) to F
  tools/check_layers.py --engine D   check another tree (the test's broken copies)
"""
import argparse
import os
import re
import sys

ENGINE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "engine")


def read_layers(engine):
    """engine/layers.txt: the modules, lowest first (the build reads it too)."""
    path = os.path.join(engine, "layers.txt")
    with open(path) as f:
        return [line.split()[0] for line in f if line[:1].isalpha()]


WINDOW_CODE = re.compile(r'#include\s*[<"](GLFW/|vulkan/vulkan_(xlib|xcb|wayland|win32))|vkCreate\w*SurfaceKHR|VkSwapchainKHR')
INCLUDE = re.compile(r'^\s*#\s*include\s*"([a-z_0-9]+)/[^"]+"')
HEADER = re.compile(r'^\s*#\s*include\s*"([a-z_0-9]+)/([a-z_0-9]+\.h)"')
INTERNAL = re.compile(r'^\s*#\s*include\s*"([a-z_0-9]+)/internal/[^"]+"')
PROGRAMS = ("viewer", "editor", "tools")  # beside engine/: they see only public headers (tests/ sees all)
# Public headers nothing else in the tree includes, and why they stay public.
PUBLIC_ALONE = {
    "embed/fae_api.h": "the C API: installed as include/facestyler/fae_api.h, for host programs",
}


def unneeded_public_headers(engine, root, modules):
    """Public headers no other module or program needs, directly or through
    another public header of their module: each belongs in internal/."""
    public = {}
    for m in modules:
        folder = os.path.join(engine, m)
        for f in sorted(os.listdir(folder)):
            if f.endswith(".h") and os.path.isfile(os.path.join(folder, f)):
                public[f"{m}/{f}"] = m

    def includes(path):
        with open(path, errors="replace") as f:
            return [f"{hit.group(1)}/{hit.group(2)}" for hit in map(HEADER.match, f) if hit]

    needed = set()
    users = [(m, p) for m in modules for p in sources(os.path.join(engine, m))]
    users += [(folder, p) for folder in PROGRAMS for p in sources(os.path.join(root, folder))]
    for owner, path in users:
        needed.update(h for h in includes(path) if public.get(h, owner) != owner)
    grown = True
    while grown:  # what a needed header includes of its own module is needed too
        grown = False
        for h in list(needed):
            for i in includes(os.path.join(engine, h)):
                if public.get(i) == public[h] and i not in needed:
                    needed.add(i)
                    grown = True
    return sorted(h for h in public if h not in needed and h not in PUBLIC_ALONE)


def sources(folder):
    for dirpath, _, files in os.walk(folder):
        for f in sorted(files):
            if f.endswith((".h", ".hpp", ".cpp")):
                yield os.path.join(dirpath, f)


def main():
    parser = argparse.ArgumentParser(description="Check the engine's module layers.")
    parser.add_argument("--dot", help="write the module graph (graphviz) here")
    parser.add_argument("--engine", default=ENGINE, help="the engine folder (default: this tree's)")
    args = parser.parse_args()
    engine, dot = args.engine, args.dot
    root = os.path.dirname(os.path.abspath(engine))
    modules = sorted(d for d in os.listdir(engine) if os.path.isdir(os.path.join(engine, d)))
    problems = []
    layers = read_layers(engine)
    unknown = [m for m in modules if m not in layers]
    if unknown:
        problems.append(f"modules not in engine/layers.txt: {', '.join(unknown)}")
    missing = [m for m in layers if m not in modules]
    if missing:
        problems.append(f"engine/layers.txt lists modules with no folder: {', '.join(missing)}")
    rank = {m: i for i, m in enumerate(layers)}
    edges = {}
    for m in modules:
        for path in sources(os.path.join(engine, m)):
            rel = os.path.relpath(path, root)
            with open(path, errors="replace") as f:
                for n, line in enumerate(f, 1):
                    if WINDOW_CODE.search(line):
                        problems.append(f"{rel}:{n}: window-system code in engine/: {line.strip()}")
                    hit = INCLUDE.match(line)
                    if not hit or hit.group(1) == m or hit.group(1) not in modules:
                        continue
                    if INTERNAL.match(line):
                        problems.append(f"{rel}:{n}: {m} includes a private header of {hit.group(1)}: {line.strip()}")
                    to = hit.group(1)
                    edges.setdefault((m, to), []).append(f"{rel}:{n}")
                    if m in rank and to in rank and rank[to] > rank[m]:
                        problems.append(f"{rel}:{n}: {m} includes {to}, a module above it: {line.strip()}")
    for folder in PROGRAMS:
        for path in sources(os.path.join(root, folder)):
            rel = os.path.relpath(path, root)
            with open(path, errors="replace") as f:
                for n, line in enumerate(f, 1):
                    hit = INTERNAL.match(line)
                    if hit and hit.group(1) in modules:
                        problems.append(f"{rel}:{n}: a private header of {hit.group(1)}: {line.strip()}")
    for h in unneeded_public_headers(engine, root, modules):
        problems.append(f"engine/{h}: public, but no other module or program includes it: "
                        f"move it to {h.split('/')[0]}/internal/")
    for p in problems:
        print(p)
    if dot:
        with open(dot, "w") as f:
            f.write("digraph engine {\n  rankdir=BT;\n  node [shape=box];\n")
            for (a, b), where in sorted(edges.items()):
                f.write(f'  "{a}" -> "{b}" [tooltip="{len(where)} includes"];\n')
            f.write("}\n")
    print(f"check_layers: {len(modules)} modules, {len(edges)} module dependencies, "
          f"{len(problems)} problem{'s' if len(problems) != 1 else ''}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
