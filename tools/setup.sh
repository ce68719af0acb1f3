#!/usr/bin/env bash
# Installs Face Styler's Debian 12 packages (when missing) and builds it into build/.
# Usage: bash tools/setup.sh            (as root, or with sudo available)
#        bash tools/setup.sh --bench    also the benchmarks' own oracles (face-api for tools/bench/track.sh)
# Environment: BUILD_DIR (default build), CI=true turns warnings into errors.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev vulkan-validationlayers mesa-vulkan-drivers vulkan-tools
  glslang-tools spirv-tools
  libglfw3-dev libglm-dev libopenimageio-dev libpng-dev libexif-dev
  libgtest-dev libcli11-dev nlohmann-json3-dev libeigen3-dev
  libassimp-dev assimp-testmodels
  libdlib-dev libdlib-data libblas-dev liblapack-dev libjpeg-dev
  libopencv-dev libtinygltf-dev nodejs
  libespeak-ng-dev espeak-ng-data                        # text to speech (facestyler say, viewer --say)
  flite1-dev                                             # the second speech engine: CMU Flite's voices (say --voice flite:slt)
  libpocketsphinx-dev pocketsphinx-en-us                 # phoneme recognition: lip sync to a recording without its transcript
  libavformat-dev libavcodec-dev libavdevice-dev libswscale-dev libswresample-dev libavutil-dev  # MP4: H.264 + AAC; video and webcams in (track)
  libsdl2-dev                                            # the viewer's sound
  libimgui-dev                                           # the editor's panels (Dear ImGui)
  sox                                                    # a test oracle for the WAV files
  libssl-dev                                             # SHA-256 of a batch job's inputs (facestyler batch)
  slurm-wlm munge python3-yaml                           # batch --slurm on a one-node cluster (tools/slurm_local.sh)
  python-matplotlib-data python3-skimage
  xvfb xauth view3dscene
  clang libclang-rt-14-dev  # libFuzzer and the sanitizer runtimes for tools/fuzz.sh
  clang-format clang-tidy   # tools/check_format.sh and tools/tidy.sh
  blender chromium          # test oracles: Blender imports the avatar; headless Chromium plays its web page
)

# npm drives the glTF validator the tests run; a Node.js that bundles its own npm needs no package.
command -v npm > /dev/null || PACKAGES+=(npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

BUILD_DIR="${BUILD_DIR:-build}"

# The Khronos glTF-Validator (a test oracle for `facestyler export`), pinned, into the build folder.
VALIDATOR_VERSION=2.0.0-dev.3.10
if [ "$(cat "$BUILD_DIR/gltf-validator/version" 2>/dev/null)" != "$VALIDATOR_VERSION" ]; then
  echo "setup: installing gltf-validator $VALIDATOR_VERSION from npm"
  mkdir -p "$BUILD_DIR/gltf-validator"
  npm install --no-audit --no-fund --silent --prefix "$BUILD_DIR/gltf-validator" "gltf-validator@$VALIDATOR_VERSION"
  echo "$VALIDATOR_VERSION" > "$BUILD_DIR/gltf-validator/version"
fi

# The web page's JavaScript (facestyler web embeds it; pinned) and the browser
# driver its test uses, from npm into the build folder: nothing is fetched when
# a page is written or viewed.
WEB_PACKAGES="three@0.187.0 @met4citizen/talkinghead@1.7.0 puppeteer-core@24.43.1"
if [ "$(cat "$BUILD_DIR/web-vendor/version" 2>/dev/null)" != "$WEB_PACKAGES" ]; then
  echo "setup: installing $WEB_PACKAGES from npm"
  mkdir -p "$BUILD_DIR/web-vendor"
  # shellcheck disable=SC2086
  npm install --no-audit --no-fund --silent --prefix "$BUILD_DIR/web-vendor" $WEB_PACKAGES
  echo "$WEB_PACKAGES" > "$BUILD_DIR/web-vendor/version"
fi

# The likeness and landmark scorer of the self-reenactment benchmark (tools/bench/track.sh):
# @vladmandic/face-api with its bundled models on tfjs's wasm backend, pinned; only with --bench
# (330 MB the tests do not need).
if [ "${1:-}" = "--bench" ]; then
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
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACESTYLER_WERROR="$WERROR"
cmake --build "$BUILD_DIR" -j "$(nproc)"
