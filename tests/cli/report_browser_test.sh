#!/usr/bin/env bash
# `tillsim report` in a real browser: headless Chromium renders the page of the paper's default
# scenario to a PNG and dumps the DOM it built. Skipped (exit 77) without chromium.
# Usage: report_browser_test.sh TILLSIM SOURCE_DIR WORK_DIR
set -euo pipefail
tillsim=$1 src=$2 work=$3
browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z $browser ]]; then
  echo "SKIP: chromium is not installed (Debian package chromium)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$tillsim" report "$src/scenarios/paper/default.yaml" --out "$work/report.html" -j 2 >/dev/null
# A profile of its own per run, so that a browser already open does not take the job.
chrome() {
  timeout 180 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run \
    --user-data-dir="$work/profile" "$@" 2>>"$work/chromium.log"
}
chrome --window-size=1200,2000 --screenshot="$work/report.png" "file://$work/report.html" >/dev/null
chrome --dump-dom "file://$work/report.html" >"$work/dom.html"
python3 - "$work/report.png" "$work/dom.html" <<'PY'
import re, struct, sys, zlib

png, dom = sys.argv[1], open(sys.argv[2], encoding="utf-8").read()
data = open(png, "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
assert (width, height) == (1200, 2000), f"screenshot is {width}x{height}, not 1200x2000"
# A blank 1200x2000 page compresses to about 11 KB; this page with its charts and map to about
# 310 KB (both measured with Chromium 156): a page that did not render stays far below 60 KB.
assert len(data) > 60_000, f"screenshot of {len(data)} bytes looks blank"
# The pixels themselves: the PNG unfiltered (RGB or RGBA, 8 bits), the colours counted.
assert depth == 8 and colour in (2, 6), f"unexpected PNG type {depth}/{colour}"
bpp = 3 if colour == 2 else 4
raw, pos = b"", 8
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    if kind == b"IDAT":
        raw += data[pos + 8:pos + 8 + n]
    pos += 12 + n
raw = zlib.decompress(raw)
stride = width * bpp
prev = bytearray(stride)
colours = set()
for y in range(height):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    if f == 1:
        for i in range(bpp, stride): line[i] = (line[i] + line[i - bpp]) & 255
    elif f == 2:
        line = bytearray((a + b) & 255 for a, b in zip(line, prev))
    elif f == 3:
        for i in range(stride): line[i] = (line[i] + ((line[i - bpp] if i >= bpp else 0) + prev[i]) // 2) & 255
    elif f == 4:
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    if y % 10 == 0:
        colours.update(bytes(line[i:i + 3]) for i in range(0, stride, bpp * 4))
    prev = line
assert len(colours) > 50, f"only {len(colours)} colours: the page did not render"
# The DOM Chromium built: the map and both charts are inline SVG, the tables are there.
assert len(re.findall(r"<svg", dom)) >= 3, "fewer than three inline SVGs in the DOM"
assert 'class="op"' in dom, "the field map's operations are not in the DOM"
assert 'class="methods"' in dom, "the methods table is not in the DOM"
print(f"ok: {len(data)} bytes, {len(colours)} colours sampled, {len(re.findall(r'<svg', dom))} SVGs")
PY
