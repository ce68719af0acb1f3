#!/usr/bin/env bash
# The engine's modules include only modules below them (tools/check_layers.py),
# and the check fails where they do not: a module including one above it, a
# cycle, window code in engine/, a module missing from the layer list, and a
# module's private header (engine/<module>/internal/) included from outside it
# (by another module or a program; the tests may), and a public header that
# nothing outside its module needs.
set -euo pipefail
# Usage: module_layers.sh [GRAPH.dot]   (the module graph, for graphviz's dot)
check="$(dirname "$0")/../../tools/check_layers.py"
python3 "$check" ${1:+--dot "$1"}
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fails() {  # a tree in $work/engine must be refused with this message
  if out=$(python3 "$check" --engine "$work/engine" 2>&1); then
    echo "FAIL: accepted a tree with $1"; echo "$out"; exit 1
  fi
  grep -q "$2" <<< "$out" || { echo "FAIL: no '$2' for $1:"; echo "$out"; exit 1; }
  echo "refused, as it must be: $1"
}
reset() {
  rm -rf "$work/engine" "$work/tests" "$work/tools"; mkdir -p "$work/engine/core" "$work/engine/image" "$work/engine/gpu"
  printf '# lowest first\ncore  errors\nimage files\ngpu   Vulkan\n' > "$work/engine/layers.txt"
}
reset
echo '#include "core/error.h"' > "$work/engine/image/a.h"
echo '#include "image/a.h"' > "$work/engine/gpu/g.cpp"
python3 "$check" --engine "$work/engine" > /dev/null || { echo "FAIL: a well-layered tree was refused"; exit 1; }
rm "$work/engine/gpu/g.cpp"
fails "a public header nothing else includes" "image/a.h: public, but no other module or program includes it"
mkdir -p "$work/tools"
echo '#include "image/a.h"' > "$work/tools/main.cpp"
python3 "$check" --engine "$work/engine" > /dev/null || { echo "FAIL: a header a program includes was refused"; exit 1; }
echo '#include "image/image.h"' > "$work/engine/core/b.cpp"
fails "core including image (a cycle with image -> core)" "core/b.cpp:1: core includes image, a module above it"
reset
printf '// x\n#include <GLFW/glfw3.h>\n' > "$work/engine/gpu/window.cpp"
fails "GLFW in engine/" "gpu/window.cpp:2: window-system code"
reset
mkdir -p "$work/engine/core/internal"
echo '#include "core/internal/detail.h"' > "$work/engine/core/c.cpp"
python3 "$check" --engine "$work/engine" > /dev/null || { echo "FAIL: a module's own private header was refused"; exit 1; }
echo '#include "core/internal/detail.h"' > "$work/engine/gpu/d.cpp"
fails "gpu including core's private header" "gpu/d.cpp:1: gpu includes a private header of core"
reset
mkdir -p "$work/tests" "$work/tools"
echo '#include "image/internal/codec.h"' > "$work/tests/t.cpp"
python3 "$check" --engine "$work/engine" > /dev/null || { echo "FAIL: a test including a private header was refused"; exit 1; }
echo '#include "image/internal/codec.h"' > "$work/tools/t.cpp"
fails "a tool including image's private header" "tools/t.cpp:1: a private header of image"
reset
mkdir -p "$work/engine/telepathy"
fails "a module with no layer" "modules not in engine/layers.txt: telepathy"
reset
rm -r "$work/engine/gpu"
fails "a layer with no module" "engine/layers.txt lists modules with no folder: gpu"
