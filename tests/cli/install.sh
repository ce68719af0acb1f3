#!/usr/bin/env bash
# Installed like a Debian tool: cmake --install into a temporary prefix (then
# moved elsewhere), the demo run from there with the source and build trees out
# of reach, a C program built against the installed API with pkg-config and
# with find_package, a relocated install without its image module, and the .deb.
# Usage: install.sh SOURCE_DIR BUILD_DIR VERSION
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd) version=$3
tmp=$(mktemp -d /tmp/facestyler-install.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$tmp/stage" --strip > "$tmp/install.log"
mv "$tmp/stage" "$tmp/prefix"  # the prefix moves: nothing may point back at where it was installed
P=$tmp/prefix
for f in bin/facestyler bin/facestyler-viewer bin/facestyler-editor lib/libfacestyler.so \
         lib/libfacestyler.so.${version%%.*} lib/facestyler/libfacestyler_oiio.so include/facestyler/fae_api.h \
         lib/pkgconfig/facestyler.pc lib/cmake/FaceStyler/FaceStylerConfig.cmake \
         lib/cmake/FaceStyler/FaceStylerConfigVersion.cmake share/man/man1/facestyler.1 \
         share/man/man1/facestyler-viewer.1 share/man/man1/facestyler-editor.1 \
         share/bash-completion/completions/facestyler share/facestyler/control_client.py \
         share/doc/facestyler/README.md; do
  [ -e "$P/$f" ] || fail "the install lacks $f"
done
echo "installed: $(find "$P" -type f | wc -l) files, $(du -sh "$P" | cut -f1)"

# --version is the project's, in every program; the man pages are real pages with the subcommands.
for p in facestyler facestyler-viewer facestyler-editor; do
  v=$("$P/bin/$p" --version)
  [ "$v" = "$p $version" ] || fail "$p --version printed '$v', not '$p $version'"
done
# (the roff source itself, its dashes unescaped: man-db need not be installed)
sed 's/\\-/-/g' "$P/share/man/man1/facestyler.1" > "$tmp/man.txt"
grep -q '^\.TH FACESTYLER "1"' "$tmp/man.txt" || fail "facestyler.1 is not a man page: $(head -3 "$tmp/man.txt")"
for w in SUBCOMMANDS make bake say track --version; do
  grep -q -- "$w" "$tmp/man.txt" || fail "facestyler.1 does not mention $w"
done
# The exported C API is FS_FAE_* and nothing else.
others=$(nm -D --defined-only "$P/lib/libfacestyler.so" | awk '$2 ~ /^[TDBR]$/ && $3 !~ /^FS_FAE_/ {print $3}')
[ -z "$others" ] || fail "libfacestyler.so exports more than FS_FAE_*: $(head -3 <<<"$others")"
# The completion offers the subcommands and a subcommand's options.
comp=$(bash -c "source '$P/share/bash-completion/completions/facestyler'; PATH='$P/bin':\$PATH
  COMP_WORDS=(facestyler ma); COMP_CWORD=1; _facestyler; echo \${COMPREPLY[*]}
  COMP_WORDS=(facestyler make --no-p); COMP_CWORD=2; _facestyler; echo \${COMPREPLY[*]}")
grep -q '^make$' <<<"$(head -1 <<<"$comp")" || fail "completion of 'ma' gave '$(head -1 <<<"$comp")'"
grep -q -- '--no-preview' <<<"$(tail -1 <<<"$comp")" || fail "completion of 'make --no-p' gave '$(tail -1 <<<"$comp")'"

# The demo, and a BMP environment (through the OpenImageIO module), from the moved
# prefix with the source and build trees hidden (a private mount namespace).
hide="mount -t tmpfs none '$src'"
case "$build/" in "$src"/*) ;; *) hide="$hide && mount -t tmpfs none '$build'" ;; esac
run_hidden() {
  if unshare -m true 2>/dev/null; then
    unshare -m bash -c "$hide && cd /tmp && $*"
  elif unshare -rm true 2>/dev/null; then
    unshare -rm bash -c "$hide && cd /tmp && $*"
  else
    echo "note: no mount namespace here; the trees stay visible (the runs still start outside them)"
    (cd /tmp && bash -c "$*")
  fi
}
visible_ok=false
unshare -m true 2>/dev/null || unshare -rm true 2>/dev/null || visible_ok=true
run_hidden "if [ -e '$src/CMakeLists.txt' ] || [ -e '$build/CMakeCache.txt' ]; then echo 'the trees are visible'; $visible_ok; fi &&
  '$P/bin/facestyler' --validate demo -o '$tmp/demo' > '$tmp/demo.log' 2>&1" \
  || { cat "$tmp/demo.log"; fail "the installed demo failed"; }
grep -q "demo head:" "$tmp/demo.log" || { cat "$tmp/demo.log"; fail "the installed demo made no head"; }
echo "demo from the install: $(grep 'demo head:' "$tmp/demo.log")"
# A BMP: a format only the OpenImageIO module reads.
python3 -c "
import struct
w = h = 32
row = bytes([90, 120, 160]) * w
pixels = row * h
header = b'BM' + struct.pack('<IHHI', 54 + len(pixels), 0, 0, 54)
info = struct.pack('<IiiHHIIiiII', 40, w, h, 1, 24, 0, len(pixels), 2835, 2835, 0, 0)
open('$tmp/studio.bmp', 'wb').write(header + info + pixels)"
fap=$tmp/still.fap
"$P/bin/facestyler" say "Hi." --fap "$fap" > /dev/null
run_hidden "'$P/bin/facestyler' --validate play '$fap' --head '$tmp/demo/head' --environment '$tmp/studio.bmp' \
  --frames 2 --width 64 --height 64 -o '$tmp/frames'" > "$tmp/play.log" 2>&1 \
  || { cat "$tmp/play.log"; fail "play with a BMP environment (the OpenImageIO module) failed from the install"; }

# Without its module, the relocated install says which file it looked for, and where.
mv "$P/lib/facestyler/libfacestyler_oiio.so" "$tmp/oiio.so"
if run_hidden "'$P/bin/facestyler' play '$fap' --head '$tmp/demo/head' --environment '$tmp/studio.bmp' \
     --frames 1 --width 64 --height 64" > "$tmp/missing.log" 2>&1; then
  fail "play read a BMP with no image module installed"
fi
grep -q "libfacestyler_oiio.so" "$tmp/missing.log" && grep -q "$P/lib/facestyler/libfacestyler_oiio.so" "$tmp/missing.log" \
  || { cat "$tmp/missing.log"; fail "the error does not name the module and where it was looked for"; }
grep -q "studio.bmp" "$tmp/missing.log" || fail "the error does not name the image"
echo "without the module: $(head -1 "$tmp/missing.log")"
mv "$tmp/oiio.so" "$P/lib/facestyler/libfacestyler_oiio.so"

# A C program against the installed API: pkg-config, then find_package.
export PKG_CONFIG_PATH=$P/lib/pkgconfig
[ "$(pkg-config --modversion facestyler)" = "$version" ] || fail "pkg-config reports $(pkg-config --modversion facestyler)"
# shellcheck disable=SC2046
cc -std=c11 -Wall -Werror -o "$tmp/host_pc" "$src/tests/install/fae_host.c" $(pkg-config --cflags --libs facestyler) \
  -Wl,-rpath,"$(pkg-config --variable=libdir facestyler)"
run_hidden "'$tmp/host_pc' '$tmp/demo/head' '$tmp/host_pc.ppm'" || fail "the pkg-config host did not draw the head"
cmake -S "$src/tests/install" -B "$tmp/host_cmake" -G Ninja -DCMAKE_PREFIX_PATH="$P" > "$tmp/host_cmake.log" \
  || { cat "$tmp/host_cmake.log"; fail "find_package(FaceStyler) failed"; }
cmake --build "$tmp/host_cmake" > "$tmp/host_build.log" || { cat "$tmp/host_build.log"; fail "the find_package host did not build"; }
run_hidden "'$tmp/host_cmake/fae_host' '$tmp/demo/head' '$tmp/host_cmake.ppm'" || fail "the find_package host did not draw the head"

# The .deb: built by CPack, its dependencies listed and resolvable by apt.
(cd "$tmp" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/deb" > "$tmp/cpack.log" 2>&1) \
  || { tail -20 "$tmp/cpack.log"; fail "cpack -G DEB failed"; }
deb=$(ls "$tmp"/deb/*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "$(basename "$deb"): $(du -h "$deb" | cut -f1); Depends: $depends"
for d in libvulkan1 libdlib-data assimp-testmodels pocketsphinx-en-us espeak-ng-data; do
  grep -q "$d" <<<"$depends" || fail "the .deb does not depend on $d"
done
dpkg-deb -c "$deb" > "$tmp/deb.txt"
for f in ./usr/bin/facestyler ./usr/bin/facestyler-viewer ./usr/lib/facestyler/libfacestyler_oiio.so \
         ./usr/include/facestyler/fae_api.h ./usr/share/man/man1/facestyler.1; do
  grep -q " $f\( \|$\)" "$tmp/deb.txt" || fail "the .deb has no $f"
done
apt-get install -s "$deb" > "$tmp/apt.log" 2>&1 || { cat "$tmp/apt.log"; fail "apt cannot resolve the .deb's dependencies"; }
echo ok
