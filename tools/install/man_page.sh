#!/usr/bin/env bash
# A man page from a program's --help and --version (help2man); facestyler's
# also carries every subcommand's --help, one section each.
# Usage: man_page.sh HELP2MAN PROGRAM OUT.1
set -euo pipefail
help2man=$1 program=$2 out=$3
name=$(basename "$program")
include=$(mktemp)
trap 'rm -f "$include"' EXIT
case "$name" in
  facestyler) summary="photographs to an animatable MPEG-4 talking head" ;;
  facestyler-viewer) summary="plays MPEG-4 FAP animation on a baked head in a window" ;;
  facestyler-editor) summary="edits a Face Styler project's views, feature points and hair" ;;
  *) summary="part of Face Styler" ;;
esac
{
  echo "[SEE ALSO]"
  echo "facestyler(1), facestyler-viewer(1), facestyler-editor(1); /usr/share/doc/facestyler/README.md"
} > "$include"
if [ "$name" = facestyler ]; then
  # The subcommands, as the top-level help lists them (the words under SUBCOMMANDS).
  subs=$("$program" --help | awk '/^(SUBCOMMANDS|Subcommands):/ {on = 1; next} /^[A-Za-z][A-Za-z ]*:/ {on = 0} on && /^  [a-z]/ {print $1}')
  {
    echo "[SUBCOMMANDS]"
    for s in $subs; do
      echo ".SS $s"
      echo ".nf"
      "$program" "$s" --help | sed -e 's/\\/\\e/g' -e 's/^\./\\\&./'
      echo ".fi"
    done
  } >> "$include"
fi
"$help2man" --no-info --no-discard-stderr -n "$summary" --include "$include" \
  -o "$out.tmp" "$program"
mv "$out.tmp" "$out"
