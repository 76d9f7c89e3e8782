#!/usr/bin/env bash
# `kestrel plot ... -o x.png` writes a PNG through rsvg-convert, and `-o x.svg` a standalone SVG.
# usage: plot_png.sh KESTREL_CLI
set -euo pipefail
cli=$1
if ! command -v rsvg-convert >/dev/null; then
    if [ "${CI:-}" = true ]; then
        echo "error: rsvg-convert not installed, and CI=true asks for every test to run (tools/bootstrap --test-tools installs it)"
        exit 1
    fi
    echo "KESTREL-SKIP: rsvg-convert not installed (tools/bootstrap --test-tools installs it)"
    exit 0
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
awk 'BEGIN { print "time [s],height [ft],speed [kt]"; for (i = 0; i <= 200; i++) printf "%g,%g,%g\n", i * 0.1, 100 + i, 50 + sin(i / 10) }' \
    > "$out/run.csv"
"$cli" plot "$out/run.csv" --y height -o "$out/x.png"
[ "$(head -c 8 "$out/x.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
[ ! -e "$out/x.png.partial" ] && [ ! -e "$out/x.png.partial.svg" ]
"$cli" plot "$out/run.csv" --y height,speed -o "$out/x.svg"
grep -q '<svg class="plot" xmlns="http://www.w3.org/2000/svg"' "$out/x.svg"
[ "$(grep -c '<path class="series"' "$out/x.svg")" = 2 ]
# A column the file lacks is a usage error that lists the columns it has, and writes nothing.
set +e
"$cli" plot "$out/run.csv" --y altitude -o "$out/y.png" 2> "$out/err.txt"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "no column 'altitude'; its columns: time \[s\], height \[ft\], speed \[kt\]" "$out/err.txt"
[ ! -e "$out/y.png" ] && [ ! -e "$out/y.png.partial" ]
echo "kestrel plot wrote a PNG and an SVG"
