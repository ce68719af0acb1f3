#!/usr/bin/env bash
# Runs a command on a virtual X display of its own, like `xvfb-run -a`, but
# without its race: Xvfb picks a free display number itself (-displayfd) and
# says which, so any number of tests may start windows at once.
#
#   xvfb_run.sh [-s "SERVER ARGS"] COMMAND [ARGS...]    e.g. -s "-screen 0 1400x860x24"
# The command's exit status is this script's; the server goes with it.
set -u
server_args="-screen 0 1280x1024x24"
if [ "${1:-}" = -s ]; then server_args="$2"; shift 2; fi
[ $# -gt 0 ] || { echo "usage: xvfb_run.sh [-s SERVER_ARGS] COMMAND [ARGS...]" >&2; exit 2; }
dir=$(mktemp -d)
mkfifo "$dir/display"
# shellcheck disable=SC2086  # the server's arguments are words
Xvfb -displayfd 3 -nolisten tcp $server_args 3> "$dir/display" 2> "$dir/xvfb.log" &
server=$!
trap 'kill $server 2> /dev/null; wait $server 2> /dev/null; rm -rf "$dir"' EXIT
read -r -t 30 number < "$dir/display" ||
  { echo "xvfb_run.sh: Xvfb did not start: $(tail -3 "$dir/xvfb.log")" >&2; exit 1; }
DISPLAY=":$number" "$@"
