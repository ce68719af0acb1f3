#!/usr/bin/env python3
"""The engine's layers, as the build enforces them.

Each engine module is a library (facestyler_<module>, engine/CMakeLists.txt)
that links only the modules below it in engine/layers.txt and sees only their
headers. This checks, against a build folder:

  1. the graph CMake builds (`cmake --graphviz`, configured afresh in a
     scratch folder) is the include graph of the sources (tools/check_layers.py):
     every module links exactly the modules it includes, all below it;
  2. a module's compile command cannot include a header of any module above
     it ("No such file"), and can include one of each module it links;
  3. the module figure in ARCHITECTURE.md is the one this graph draws.

  module_targets.py BUILD_DIR            check
  module_targets.py BUILD_DIR --write    rewrite ARCHITECTURE.md's figure
"""
import argparse
import functools
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ENGINE = os.path.join(ROOT, "engine")
ARCHITECTURE = os.path.join(ROOT, "ARCHITECTURE.md")
BEGIN = "<!-- module graph: tests/cli/module_targets.py writes it from the CMake graph; ctest checks it -->"
END = "<!-- end of module graph -->"
GRAPHVIZ_OPTIONS = """set(GRAPHVIZ_EXECUTABLES FALSE)
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
"""
EDGE = re.compile(r"//\s*facestyler_([a-z_0-9]+)\s*->\s*facestyler_([a-z_0-9]+)\s*$")
DOT_EDGE = re.compile(r'^\s*"([a-z_0-9]+)"\s*->\s*"([a-z_0-9]+)"')


def read_layers():
    with open(os.path.join(ENGINE, "layers.txt")) as f:
        return [line.split()[0] for line in f if line[:1].isalpha()]


def include_graph(work):
    dot = os.path.join(work, "includes.dot")
    out = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "check_layers.py"), "--dot", dot],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"FAIL: tools/check_layers.py:\n{out.stdout}{out.stderr}")
    edges = set()
    with open(dot) as f:
        for line in f:
            hit = DOT_EDGE.match(line)
            if hit:
                edges.add((hit.group(1), hit.group(2)))
    return edges


def cmake_graph(build, work, layers):
    """The links between module libraries, from `cmake --graphviz` in a fresh configure."""
    cache = {}
    with open(os.path.join(build, "CMakeCache.txt")) as f:
        for line in f:
            hit = re.match(r"^(CMAKE_CXX_COMPILER|CMAKE_GENERATOR):[A-Z]+=(.*)$", line.strip())
            if hit:
                cache[hit.group(1)] = hit.group(2)
    cfg = os.path.join(work, "configure")
    os.makedirs(cfg)
    with open(os.path.join(cfg, "CMakeGraphVizOptions.cmake"), "w") as f:
        f.write(GRAPHVIZ_OPTIONS)
    dot = os.path.join(work, "cmake.dot")
    cmd = ["cmake", "-S", ROOT, "-B", cfg, f"--graphviz={dot}", "-DFACESTYLER_BUILD_TESTS=OFF",
           "-DFACESTYLER_BUILD_VIEWER=OFF"]
    if "CMAKE_GENERATOR" in cache:
        cmd += ["-G", cache["CMAKE_GENERATOR"]]
    if "CMAKE_CXX_COMPILER" in cache:
        cmd += [f"-DCMAKE_CXX_COMPILER={cache['CMAKE_CXX_COMPILER']}"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"FAIL: configuring for the graph: {' '.join(cmd)}\n{out.stdout}{out.stderr}")
    edges, libraries = set(), set()
    with open(dot) as f:
        for line in f:
            hit = EDGE.search(line)
            if hit and hit.group(1) in layers:
                libraries.add(hit.group(1))
                if hit.group(2) in layers:
                    edges.add((hit.group(1), hit.group(2)))
            label = re.search(r'label = "facestyler_([a-z_0-9]+)", shape = (\w+)', line)
            if label and label.group(1) in layers:
                libraries.add(label.group(1))
                if label.group(2) != "octagon":
                    sys.exit(f"FAIL: facestyler_{label.group(1)} is a {label.group(2)} in the CMake graph, not a static library")
    return edges, libraries


def closure(module, edges):
    """Every module below this one through its links."""
    seen, todo = set(), [module]
    while todo:
        here = todo.pop()
        for a, b in edges:
            if a == here and b not in seen:
                seen.add(b)
                todo.append(b)
    return seen


def reduction(edges):
    """Edges not implied through another module: what the figure draws."""
    return {(a, b) for a, b in edges
            if not any(b in closure(c, edges) for x, c in edges if x == a and c != b)}


def figure(edges, layers):
    lines = [BEGIN, "```mermaid", "graph BT"]
    for a, b in sorted(reduction(edges), key=lambda e: (layers.index(e[0]), layers.index(e[1]))):
        lines.append(f"  {a} --> {b}")
    lines += ["```", END]
    return "\n".join(lines)


def first_header(module):
    folder = os.path.join(ENGINE, module)
    headers = sorted(f for f in os.listdir(folder) if f.endswith(".h"))
    if not headers:
        sys.exit(f"FAIL: engine/{module} has no header to include")
    return f"{module}/{headers[0]}"


@functools.lru_cache(maxsize=None)
def compile_commands(build):
    with open(os.path.join(build, "compile_commands.json")) as f:
        return json.load(f)


@functools.lru_cache(maxsize=None)
def preprocess_command(build, module):
    """The compile command of one of the module's own sources, as a tuple (read once per module)."""
    commands = compile_commands(build)
    prefix = os.path.join(ENGINE, module) + os.sep
    for entry in commands:
        if entry["file"].startswith(prefix) and f"facestyler_{module}.dir" in entry.get("output", entry["command"]):
            args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
            kept, skip = [], False
            for a in args:
                if skip:
                    skip = False
                elif a in ("-o", "-c", "-MF", "-MT", "-MQ"):
                    skip = True
                elif a in ("-MD", "-MMD"):
                    pass
                else:
                    kept.append(a)
            return tuple(kept), entry["directory"]
    sys.exit(f"FAIL: no compile command for a source of facestyler_{module} in {build}/compile_commands.json")


def preprocess(build, module, includes, work):
    args, directory = preprocess_command(build, module)
    probe = os.path.join(work, f"probe_{module}.cpp")
    with open(probe, "w") as f:
        f.writelines(f'#include "{h}"\n' for h in includes)
    return subprocess.run([*args, "-E", probe, "-o", os.devnull], cwd=directory, capture_output=True, text=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build")
    parser.add_argument("--write", action="store_true", help="rewrite the figure in ARCHITECTURE.md")
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    layers = read_layers()
    problems = []
    with tempfile.TemporaryDirectory() as work:
        includes = include_graph(work)
        links, libraries = cmake_graph(build, work, layers)
        for m in layers:
            if m not in libraries:
                problems.append(f"engine/{m}: no library facestyler_{m} in the CMake graph")
        for a, b in sorted(links - includes):
            problems.append(f"facestyler_{a} links facestyler_{b}, but engine/{a} includes nothing of {b}")
        for a, b in sorted(includes - links):
            problems.append(f"engine/{a} includes {b}, but facestyler_{a} does not link facestyler_{b}")
        for a, b in sorted(links):
            if layers.index(b) >= layers.index(a):
                problems.append(f"facestyler_{a} links facestyler_{b}, which is not below it in engine/layers.txt")

        # What a module's own compile command can and cannot include.
        refused = 0
        for i, m in enumerate(layers):
            below = closure(m, links)
            allowed = [first_header(d) for d in sorted(below | {m})]
            out = preprocess(build, m, allowed, work)
            if out.returncode != 0:
                problems.append(f"engine/{m} cannot include the modules it links: {out.stderr.strip()[:400]}")
            for higher in layers[i + 1:]:
                header = first_header(higher)
                out = preprocess(build, m, [header], work)
                if out.returncode == 0 or "No such file" not in out.stderr:
                    problems.append(f"engine/{m} can include {header}, a module above it")
                else:
                    refused += 1

        drawn = figure(links, layers)
        with open(ARCHITECTURE) as f:
            text = f.read()
        if BEGIN not in text or END not in text:
            problems.append("ARCHITECTURE.md has no module graph between the markers")
        else:
            current = text[text.index(BEGIN):text.index(END) + len(END)]
            if current != drawn:
                if args.write:
                    with open(ARCHITECTURE, "w") as f:
                        f.write(text.replace(current, drawn))
                    print("module_targets: ARCHITECTURE.md's module graph rewritten")
                else:
                    problems.append("ARCHITECTURE.md's module graph is not the build's: "
                                    "tests/cli/module_targets.py BUILD --write redraws it")
    for p in problems:
        print(p)
    print(f"module_targets: {len(layers)} module libraries, {len(links)} links = the includes, "
          f"{refused} includes of a higher module refused at compile time, "
          f"{len(reduction(links))} edges in the figure; {len(problems)} problem{'s' if len(problems) != 1 else ''}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
