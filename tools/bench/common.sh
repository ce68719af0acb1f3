# Sourced by the benches in tools/bench/: the programs (FACESTYLER,
# FACESTYLER_VIEWER, FACESTYLER_EDITOR override them), the shared FAP file, a
# scratch folder $T removed on exit (after the commands in bench_on_exit), a
# private XDG_RUNTIME_DIR, and `bench_display [WxHxD]`, which sets display=()
# to run a window program here, or under Xvfb when there is no display.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tool="${FACESTYLER:-$here/build/tools/facestyler}"
viewer="${FACESTYLER_VIEWER:-$here/build/viewer/facestyler-viewer}"
editor="${FACESTYLER_EDITOR:-$here/build/editor/facestyler-editor}"
fap="$here/../shared/data/fap/xface/joy.fap"
[ -f "$fap" ] || fap="$here/tests/data/shared/data/fap/xface/joy.fap"  # the copy in the tree
T=$(mktemp -d)
bench_on_exit=()
bench_exit() {
  local c
  for c in "${bench_on_exit[@]}"; do eval "$c" || true; done
  rm -rf "$T"
}
trap bench_exit EXIT
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$T/xdg}"
mkdir -p "$XDG_RUNTIME_DIR"
bench_display() {
  display=()
  [ -n "${DISPLAY:-}" ] && return
  display=(xvfb-run -a)
  [ -z "${1:-}" ] || display+=(-s "-screen 0 $1")
}
