#!/usr/bin/env bash
# Benchmark of `facestyler web`'s page: its frame rate in headless Chromium at
# 1280x720 (software WebGL 2: SwiftShader) while the full-body avatar says a
# line, three runs, median (tools/bench/web_page_fps.js).
# Usage: tools/bench/web_page.sh [HEAD_DIR] (default: the demo head)
set -eu
source "$(dirname "$0")/common.sh"
head="${1:-facestyler-demo/head}"
vendor="${FACESTYLER_WEB_VENDOR:-$here/build/web-vendor}"
"$tool" web "$head" -o "$T/page" --say "Hello! I am a talking head, made from one photograph. Nice to meet you."
node "$here/tools/bench/web_page_fps.js" "$vendor/node_modules" "$T/page"
