#!/usr/bin/python3
"""Draws a path.geojson of `tillsim run --out` as an SVG, to look at without a GIS.

  tools/geojson/preview.py DIR/path.geojson OUT.svg     (then, for a PNG: rsvg-convert OUT.svg -o OUT.png)

The boundary is filled, each operation is a line coloured by its kind. Longitude/latitude is drawn
as it comes (x = longitude): at field scale that stretches east-west by 1/cos(latitude), which the
title says. Standard library only.
"""

import json
import math
import sys

COLOURS = {"work": "#1b9e77", "turn": "#d95f02", "corner": "#7570b3", "transfer": "#e7298a",
           "arc": "#66a61e", "reverse": "#a6761d"}


def main(src, dst, size_px=700):
    doc = json.load(open(src))
    feats = doc["features"]
    lines = [f["geometry"]["coordinates"][0] if f["geometry"]["type"] == "Polygon" else f["geometry"]["coordinates"] for f in feats]
    xs = [p[0] for line in lines for p in line]
    ys = [p[1] for line in lines for p in line]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    lonlat = doc.get("coordinates_are", "").startswith("WGS 84")
    # Longitude degrees are shorter than latitude degrees by cos(latitude): scale x so the field keeps its shape.
    kx = math.cos(math.radians((y0 + y1) / 2)) if lonlat else 1.0
    scale = size_px / max((x1 - x0) * kx, y1 - y0)
    w, h = max(520, 40 + (x1 - x0) * kx * scale), 60 + (y1 - y0) * scale  # wide enough for the title

    def pt(p):
        return "%.2f,%.2f" % (20 + (p[0] - x0) * kx * scale, 40 + (y1 - p[1]) * scale)

    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%.0f" height="%.0f">' % (w, h),
           '<rect width="100%" height="100%" fill="white"/>']
    for f, line in zip(feats, lines):
        kind = f["properties"].get("kind")
        if f["geometry"]["type"] == "Polygon":
            out.append('<polygon points="%s" fill="#f4f1e0" stroke="black" stroke-width="2"/>' % " ".join(map(pt, line)))
        else:
            out.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="1"/>'
                       % (" ".join(map(pt, line)), COLOURS.get(kind, "gray")))
    out.append('<text x="20" y="16" font-family="sans-serif" font-size="12">%s%s</text>'
               % (doc.get("coordinates_are", ""), " (x scaled by cos latitude)" if lonlat else ""))
    for i, (kind, colour) in enumerate(COLOURS.items()):  # the legend: each kind in its colour
        out.append('<text x="%d" y="32" font-family="sans-serif" font-size="11" fill="%s">%s</text>' % (20 + 70 * i, colour, kind))
    out.append("</svg>")
    with open(dst, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
