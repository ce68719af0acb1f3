#!/usr/bin/env bash
# facestyler web as a user runs it, and its page in a real browser: bad input
# is one line naming the problem and leaves nothing; the page passes
# tests/web/page_test.js in headless Chromium, and its screenshot matches the
# golden (web_page.png).
set -u
tool="$1"; head="$2"; vendor="$3"; golden_check="$4"; here="$(dirname "$0")"
T=$(mktemp -d)
trap 'chmod -R u+w "$T"; rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ -d "$vendor/node_modules/puppeteer-core" ] || fail "puppeteer-core is not installed in $vendor (tools/setup.sh installs it)"
[ -x /usr/bin/chromium ] || fail "chromium is not installed (tools/setup.sh installs it)"

refused() {  # EXPECTED-TEXT, then the command's arguments after "web"
  want="$1"; shift
  err=$("$tool" web "$@" 2>&1) && fail "accepted: web $*"
  grep -qF -- "$want" <<<"$err" || fail "web $*: unexpected error: $err"
  [ "$(wc -l <<<"$err")" -eq 1 ] || fail "not a one-line error: $err"
}
refused 'the line to say (--say) is empty' "$head" -o "$T/p" --say "  "
refused 'a page says at most 1000' "$head" -o "$T/p" --say "$(head -c 1200 /dev/zero | tr '\0' 'a')"
printf 'hello' > "$T/line.txt"
refused 'give --say or --text-file, not both' "$head" -o "$T/p" --say hi --text-file "$T/line.txt"
refused 'nothing/p: its folder does not exist' "$head" -o "$T/nothing/p" --say hi
refused 'line.txt: is a file, not a folder' "$head" -o "$T/line.txt" --say hi
refused 'nohead: no baked head here' "$T/nohead" -o "$T/p" --say hi
if [ "$(id -u)" -ne 0 ]; then
  mkdir -p "$T/ro" && chmod 500 "$T/ro"
  err=$("$tool" web "$head" -o "$T/ro/p" --say hi 2>&1) && fail "wrote into a read-only folder"
  grep -q "ro/p" <<<"$err" || fail "unexpected error: $err"
fi
[ ! -e "$T/p" ] || fail "a refused page left $T/p"

"$tool" web "$head" -o "$T/page" --say "Hello! I am a talking head, made from one photograph. Nice to meet you." ||
  fail "facestyler web"
for f in index.html player.js avatar.glb line.json line.wav vendor/three/three.module.js vendor/three/addons/loaders/GLTFLoader.js vendor/talkinghead/lipsync-en.mjs; do
  [ -s "$T/page/$f" ] || fail "the page has no $f"
done
! grep -qE 'https?://' "$T/page/index.html" "$T/page/player.js" || fail "the page fetches from the network"
mkdir -p "$T/out"
node "$here/../web/page_test.js" "$vendor/node_modules" "$T/page" "$T/out" || fail "the page in Chromium"
"$golden_check" "$T/out/page.png" web_page || fail "the page's screenshot differs from its golden"
echo "web page: all checks passed"
