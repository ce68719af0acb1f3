#!/usr/bin/env bash
# A fixed point for a change that must not change the outputs: four bakes
# (Grace Hopper, the astronaut, a front with a side view, an unmasked front),
# every output file hashed. Run it with the build before and after, and diff.
#   tools/fixed_point.sh BUILD/tools/facestyler OUTDIR   -> OUTDIR/hashes.txt
set -eu
tool="$1"; O="$2"; rm -rf "$O"; mkdir -p "$O"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
grace=/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg
astro=/usr/lib/python3/dist-packages/skimage/data/astronaut.png
"$tool" init "$grace" -o "$O/g/g.fsp" >/dev/null
"$tool" bake "$O/g/g.fsp" -o "$O/g_out" >/dev/null
"$tool" init "$astro" -o "$O/a/a.fsp" >/dev/null
"$tool" bake "$O/a/a.fsp" -o "$O/a_out" --size 1024 >/dev/null
fap="$(cd "$(dirname "$0")/.." && pwd)/tests/data/shared/data/fap/xface/joy.fap"
"$tool" play "$fap" --head "$O/g_out" --yaw 90 --frames 1 --width 600 --height 800 -o "$O/profile" >/dev/null
"$tool" init "$grace" --left "$O/profile/frame_00000.png" -o "$O/s/s.fsp" >/dev/null 2>&1
"$tool" bake "$O/s/s.fsp" -o "$O/s_out" --size 1024 >/dev/null
for d in g a s g_out a_out s_out; do (cd "$O/$d" && find -L . -maxdepth 1 -type f -name "*.*" ! -name ".lock" | sort | xargs md5sum | sed "s|  ./|  $d/|"); done > "$O/hashes.txt"
"$tool" init "$grace" --no-mask -o "$O/n/n.fsp" >/dev/null
(cd "$O/n" && md5sum n.fsp n.fdp) >> "$O/hashes.txt"
"$tool" bake "$O/n/n.fsp" -o "$O/n_out" --size 512 --hair-size 256 >/dev/null
(cd "$O/n_out" && find -L . -maxdepth 1 -type f -name "*.*" ! -name ".lock" | sort | xargs md5sum | sed "s|  ./|  n_out/|") >> "$O/hashes.txt"
# The head animated (the rig's influences): frames of a FAP file, and the glTF
# with its FAP and ARKit morph targets.
"$tool" play "$fap" --head "$O/g_out" --frames 40 --width 160 --height 200 -o "$O/joy" >/dev/null
"$tool" export "$O/g_out" -o "$O/head.glb" >/dev/null
"$tool" export "$O/g_out" -o "$O/body.gltf" --body --morphs mpeg4 --fap "$fap" >/dev/null
(cd "$O" && md5sum joy/frame_000[0-3]9.png head.glb body.gltf body.bin) >> "$O/hashes.txt"
