#!/usr/bin/env bash
# End-to-end `kestrel report`: flies NASA case 1 (well under a second), perturbs one column of a copy
# with awk, writes the report of the run against the copy, checks that the page holds every plot
# element and no "http", then renders it in headless Chromium and checks that each plot's box in the
# screenshot holds drawn pixels: curves in both series colours, axes and labels.
# usage: report_screenshot.sh KESTREL_CLI SOURCE_DIR
set -euo pipefail
cli=$1 src=$2
missing() {
    if [ "${CI:-}" = true ]; then
        echo "error: $1 not installed, and CI=true asks for every test to run (tools/bootstrap --test-tools installs it)"
        exit 1
    fi
    echo "KESTREL-SKIP: $1 not installed (tools/bootstrap --test-tools installs it)"
    exit 0
}
command -v python3 >/dev/null || missing python3
chrome=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chrome" ] || missing chromium

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$cli" run "$src/scripts/nasa/atmos_01.xml" --out "$out" >/dev/null
awk -F, 'BEGIN { OFS = "," }
         NR == 1 { for (i = 1; i <= NF; i++) if ($i == "altitudeMsl_ft") c = i; print; next }
         { if (NR > 150) $c = $c + 2; print }' "$out/atmos_01.csv" > "$out/perturbed.csv"
signals=altitudeMsl_ft,eulerAngle_deg_Pitch,localGravity_ft_s2
"$cli" report "$out/atmos_01.csv" "$out/perturbed.csv" --signals "$signals" --abs 'altitudeMsl_ft=0.1' \
    --title "NASA case 1 against a perturbed copy" -o "$out/report.html" | tee "$out/said.txt"
grep -q "report: FAIL" "$out/said.txt"
[ ! -e "$out/report.html.partial" ]

# The page: every part of each plot is there.
python3 - "$out/report.html" <<'PY'
import re, sys
html = open(sys.argv[1], encoding="utf-8").read()
assert "http" not in html.lower(), "the report holds the string http"
assert "<script" not in html
assert 'class="verdict overall fail">FAIL' in html, "no overall FAIL"
plots = re.findall(r'<svg class="plot".*?</svg>', html, re.S)
assert len(plots) == 3, f"{len(plots)} plots, expected 3"
for p, unit in zip(plots, ["[ft]", "[deg]", "[ft/s2]"]):
    for part in ['class="axis x-axis"', 'class="axis y-axis"', 'class="tick"', 'class="tick-label"',
                 'class="axis-title x-title"', 'class="axis-title y-title"', 'class="legend-entry"',
                 ">atmos_01.csv</text>", ">perturbed.csv</text>", unit + "</text>"]:
        assert part in p, f"a plot lacks {part}"
    assert p.count('<path class="series"') == 2, "a plot without its two series"
print("page: 3 plots, each with axes, ticks, labels, units, legend and two series")
PY

# Where each plot is: a copy of the page (for this test only) writes the boxes into its title.
profile="$out/profile"
run_chrome() { timeout 60 "$chrome" --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$profile" \
                   --force-device-scale-factor=1 "$@" 2>/dev/null; }
sed 's|</body>|<script>document.title = JSON.stringify({height: document.documentElement.scrollHeight, boxes: Array.from(document.querySelectorAll("svg.plot"), e => { const r = e.getBoundingClientRect(); return [r.left, r.top + window.scrollY, r.width, r.height]; })});</script></body>|' \
    "$out/report.html" > "$out/probe.html"
run_chrome --window-size=1200,900 --dump-dom "file://$out/probe.html" > "$out/dom.html"
layout=$(python3 -c 'import re, sys, html; print(html.unescape(re.search(r"<title>(.*?)</title>", open(sys.argv[1]).read()).group(1)))' "$out/dom.html")
height=$(python3 -c 'import json, sys; print(int(json.loads(sys.argv[1])["height"]) + 10)' "$layout")
run_chrome --window-size=1200,"$height" --screenshot="$out/shot.png" "file://$out/report.html" >/dev/null
[ -s "$out/shot.png" ]

python3 - "$out/shot.png" "$layout" <<'PY'
import json, struct, sys, zlib

def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, "only 8-bit RGB/RGBA, not interlaced"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    bpp = 3 if colour == 2 else 4
    raw, stride = zlib.decompress(idat), width * bpp
    rows, prev, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if kind == 1: line[i] = (line[i] + a) & 255
            elif kind == 2: line[i] = (line[i] + b) & 255
            elif kind == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(width)])
        prev = line
    return width, height, rows

width, height, rows = read_png(sys.argv[1])
layout = json.loads(sys.argv[2])
run_colour, ref_colour = (0x1f, 0x5f, 0xb4), (0xe0, 0x60, 0x0b)
near = lambda p, q: sum(abs(a - b) for a, b in zip(p, q)) < 60
assert len(layout["boxes"]) == 3, layout
for n, (left, top, w, h) in enumerate(layout["boxes"]):
    x0, y0, x1, y1 = int(left), int(top), int(left + w), int(top + h)
    assert x1 <= width and y1 <= height, f"plot {n} at {(x0, y0, x1, y1)} is outside the {width}x{height} screenshot"
    drawn, colours, run_px, ref_px = 0, set(), 0, 0
    for y in range(y0 + 2, y1 - 2):
        for x in range(x0 + 2, x1 - 2):
            p = rows[y][x]
            if min(p) < 235:
                drawn += 1
                colours.add(tuple(v // 32 for v in p))
                run_px += near(p, run_colour)
                ref_px += near(p, ref_colour)
    print(f"plot {n}: box {x1 - x0}x{y1 - y0}, {drawn} drawn pixels, {len(colours)} colours, "
          f"{run_px} in the run's colour, {ref_px} in the reference's")
    assert drawn > 2000, f"plot {n}: only {drawn} drawn pixels"
    assert len(colours) >= 2, f"plot {n}: fewer than two colours"
    assert run_px > 50 and ref_px > 50, f"plot {n}: a series is not drawn"
print("screenshot: every plot box holds axes, labels and both curves")
PY
