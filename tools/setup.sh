#!/usr/bin/env bash
# Installs Face Styler's Debian 12 packages (when missing) and builds it into build/.
# Usage: bash tools/setup.sh            what building and running need; builds the programs (as root, or with sudo)
#        bash tools/setup.sh --tests    also what the tests need (Blender, Chromium, Slurm, clang, npm's oracles);
#                                       builds everything, tests included (the README's test command)
#        bash tools/setup.sh --web      also the web page's JavaScript from npm (facestyler web)
#        bash tools/setup.sh --bench    also the benchmarks' own oracles (face-api for tools/bench/track.sh)
# Environment: BUILD_DIR (default build), CI=true turns warnings into errors.
set -euo pipefail
cd "$(dirname "$0")/.."

# What building and running need (the first README command: the programs and the demo).
PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-tools vulkan-validationlayers  # the layers: --validate
  glslang-tools spirv-tools
  libglfw3-dev libglm-dev libopenimageio-dev libpng-dev libexif-dev libwebp-dev  # libwebp: animated WebP (play --video X.webp)
  libcli11-dev nlohmann-json3-dev libeigen3-dev
  libassimp-dev assimp-testmodels                        # MakeHuman's head, the generic head
  libdlib-dev libdlib-data libblas-dev liblapack-dev libjpeg-dev
  libopencv-dev libtinygltf-dev
  libespeak-ng-dev espeak-ng-data                        # text to speech (facestyler say, viewer --say)
  flite1-dev                                             # the second speech engine: CMU Flite's voices (say --voice flite:slt)
  libpocketsphinx-dev pocketsphinx-en-us                 # phoneme recognition: lip sync to a recording without its transcript
  libavformat-dev libavcodec-dev libavdevice-dev libswscale-dev libswresample-dev libavutil-dev  # MP4: H.264 + AAC; video and webcams in (track)
  libsdl2-dev                                            # the viewer's sound
  libimgui-dev                                           # the editor's panels (Dear ImGui)
  libssl-dev                                             # SHA-256 of a batch job's inputs (facestyler batch)
  python-matplotlib-data                                 # the demo's photograph (Grace Hopper)
  help2man                                               # the man pages
  file                                                   # CPack's dpkg-shlibdeps step (the .deb)
)
# What the tests add (--tests: the README's test command).
TEST_PACKAGES=(
  libgtest-dev
  sox                                                    # a test oracle for the WAV files
  slurm-wlm munge python3-yaml                           # batch --slurm on a one-node cluster (tools/slurm_local.sh)
  python3-skimage python3-matplotlib                     # the astronaut photo; docs/results.md's charts (tools/bench/plots.py)
  xvfb xauth view3dscene
  clang libclang-rt-14-dev  # libFuzzer and the sanitizer runtimes for tools/fuzz.sh
  clang-format clang-tidy   # tools/check_format.sh and tools/tidy.sh
  blender chromium nodejs   # test oracles: Blender imports the avatar; headless Chromium plays its web page
)

TESTS=false BENCH=false WEB=false
for arg in "$@"; do
  case "$arg" in
    --tests) TESTS=true WEB=true ;;
    --bench) BENCH=true WEB=true ;;
    --web) WEB=true ;;
    *) echo "setup: unknown option $arg (--tests, --web or --bench)" >&2; exit 2 ;;
  esac
done
$TESTS && PACKAGES+=("${TEST_PACKAGES[@]}")
# npm (the web page's JavaScript, the glTF validator); a Node.js that bundles its own npm needs no package.
if $WEB; then
  PACKAGES+=(nodejs)
  command -v npm > /dev/null || PACKAGES+=(npm)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing ${missing[*]}"
  apt_start=$SECONDS
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
  echo "setup: apt-get took $((SECONDS - apt_start)) s"
fi

BUILD_DIR="${BUILD_DIR:-build}"

# The Khronos glTF-Validator (a test oracle for `facestyler export`), pinned, into the build folder.
VALIDATOR_VERSION=2.0.0-dev.3.10
if $TESTS && [ "$(cat "$BUILD_DIR/gltf-validator/version" 2>/dev/null)" != "$VALIDATOR_VERSION" ]; then
  echo "setup: installing gltf-validator $VALIDATOR_VERSION from npm"
  mkdir -p "$BUILD_DIR/gltf-validator"
  npm install --no-audit --no-fund --silent --prefix "$BUILD_DIR/gltf-validator" "gltf-validator@$VALIDATOR_VERSION"
  echo "$VALIDATOR_VERSION" > "$BUILD_DIR/gltf-validator/version"
fi

# The web page's JavaScript (facestyler web embeds it; pinned) and the browser
# driver its test uses, from npm into the build folder: nothing is fetched when
# a page is written or viewed.
WEB_PACKAGES="three@0.187.0 @met4citizen/talkinghead@1.7.0 puppeteer-core@24.43.1"
if $WEB && [ "$(cat "$BUILD_DIR/web-vendor/version" 2>/dev/null)" != "$WEB_PACKAGES" ]; then
  echo "setup: installing $WEB_PACKAGES from npm"
  mkdir -p "$BUILD_DIR/web-vendor"
  # shellcheck disable=SC2086
  npm install --no-audit --no-fund --silent --prefix "$BUILD_DIR/web-vendor" $WEB_PACKAGES
  echo "$WEB_PACKAGES" > "$BUILD_DIR/web-vendor/version"
fi

# The likeness and landmark scorer of the self-reenactment benchmark (tools/bench/track.sh):
# @vladmandic/face-api with its bundled models on tfjs's wasm backend, pinned; only with --bench
# (330 MB the tests do not need).
if $BENCH; then
  FACEAPI_PACKAGES="@vladmandic/face-api@1.7.15 @tensorflow/tfjs@4.22.0 @tensorflow/tfjs-backend-wasm@4.22.0 pngjs@7.0.0"
  if [ "$(cat "$BUILD_DIR/faceapi/version" 2>/dev/null)" != "$FACEAPI_PACKAGES" ]; then
    echo "setup: installing $FACEAPI_PACKAGES from npm"
    mkdir -p "$BUILD_DIR/faceapi"
    # shellcheck disable=SC2086
    npm install --no-audit --no-fund --silent --prefix "$BUILD_DIR/faceapi" $FACEAPI_PACKAGES
    echo "$FACEAPI_PACKAGES" > "$BUILD_DIR/faceapi/version"
  fi
fi

WERROR=OFF
[ "${CI:-}" = "true" ] && WERROR=ON
build_start=$SECONDS
if $TESTS; then
  # Everything: the tests, the fuzz-free tree the README's test command runs.
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACESTYLER_WERROR="$WERROR" \
    -DFACESTYLER_BUILD_TESTS=ON
  cmake --build "$BUILD_DIR" -j "$(nproc)"
else
  # The programs and their man pages only (a build folder that has the tests keeps them).
  tests=OFF
  grep -q '^FACESTYLER_BUILD_TESTS:BOOL=ON' "$BUILD_DIR/CMakeCache.txt" 2>/dev/null && tests=ON
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACESTYLER_WERROR="$WERROR" \
    -DFACESTYLER_BUILD_TESTS="$tests"
  cmake --build "$BUILD_DIR" -j "$(nproc)" --target facestyler_programs
fi
echo "setup: the build took $((SECONDS - build_start)) s"
