#!/usr/bin/env bash
# Fails unless the ```cpp block after the line "<!-- MARKER -->" in PAGE is FILE, byte for byte (or,
# with --line, unless that block's one line is a line of FILE): a page's code is the code that builds.
set -euo pipefail
mode=file
[ "$1" = "--line" ] && { mode=line; shift; }
page=$1 marker=$2 file=$3
block=$(awk -v m="<!-- $marker -->" '$0==m{f=1;next} f&&/^```cpp/{next} f&&/^```/{exit} f' "$page"; echo x)
block=${block%x}
[ -n "$block" ] || { echo "$page has no block after <!-- $marker -->" >&2; exit 1; }
if [ "$mode" = line ]; then
    grep -Fxq -- "${block%$'\n'}" "$file" || { echo "$file has no line '${block%$'\n'}'" >&2; exit 1; }
else
    diff <(printf '%s' "$block") "$file"
fi
