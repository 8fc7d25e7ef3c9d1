#!/usr/bin/env python3
"""Checks a pattern DXF (AAMA / ASTM D6673) with an independent reader, ezdxf.

usage: dxf_check.py FILE.dxf EXPECTED.json
       dxf_check.py --write-foreign FILE.dxf   (a piece as ezdxf itself writes R12, to be read)

EXPECTED.json, written by the test from the pattern itself, lists each block's piece, size,
quantity, category, number of corners, seam-line area, cutting-line vertex count, entity
counts by layer and type, and the grade rule numbers with their corners. Prints one line per
block and exits 1 on the first block that differs.
"""
import json
import re
import sys

import ezdxf


def fail(message):
    print("dxf_check: FAIL: " + message)
    sys.exit(1)


def decoded(text):
    """AutoCAD's \\U+XXXX escapes, in case the reader left them."""
    return re.sub(r"\\U\+([0-9A-Fa-f]{4})", lambda m: chr(int(m.group(1), 16)), text)


def shoelace(points):
    area = 0.0
    for i, (x0, y0) in enumerate(points):
        x1, y1 = points[(i + 1) % len(points)]
        area += x0 * y1 - x1 * y0
    return area / 2.0


def near(p, q, tol=1e-6):
    return abs(p[0] - q[0]) <= tol and abs(p[1] - q[1]) <= tol


def main():
    path, expected_path = sys.argv[1], sys.argv[2]
    expected = json.load(open(expected_path))
    doc = ezdxf.readfile(path)
    if doc.dxfversion != "AC1009":
        fail("DXF version %s, expected AC1009 (R12)" % doc.dxfversion)
    pieces = [b for b in doc.blocks if not b.name.startswith("*")]
    if len(pieces) != len(expected["blocks"]):
        fail("%d piece blocks, expected %d (one per piece%s)" %
             (len(pieces), len(expected["blocks"]), " and size" if expected["flavour"] == "astm" else ""))

    msp = doc.modelspace()
    inserts = [e.dxf.name for e in msp if e.dxftype() == "INSERT"]
    if sorted(inserts) != sorted(b.name for b in pieces):
        fail("INSERTs %s do not name each block once" % inserts)
    style = [decoded(e.dxf.text) for e in msp if e.dxftype() == "TEXT" and e.dxf.layer == "1"]
    for want in ("Units: METRIC", "Sample Size: " + expected["sample_size"]):
        if want not in style:
            fail("style text '%s' missing (found %s)" % (want, style))

    for block in pieces:
        entities = list(block)
        system = {}
        rules = []
        for e in entities:
            if e.dxftype() == "TEXT" and e.dxf.layer == "1":
                text = decoded(e.dxf.text)
                if text.startswith("# "):
                    rules.append((int(text[2:]), (e.dxf.insert.x, e.dxf.insert.y)))
                elif ":" in text:
                    key, value = text.split(":", 1)
                    system[key.strip()] = value.strip()
        piece, size = system.get("Piece Name"), system.get("Size")
        match = [b for b in expected["blocks"] if b["piece"] == piece and b["size"] == size]
        if len(match) != 1:
            fail("block %s: piece '%s' size '%s' is not expected" % (block.name, piece, size))
        want = match[0]
        where = "block %s (piece %s, size %s)" % (block.name, piece, size)
        if system.get("Quantity") != str(want["quantity"]):
            fail("%s: Quantity %s, expected %d" % (where, system.get("Quantity"), want["quantity"]))
        if want["category"] and system.get("Category") != want["category"]:
            fail("%s: Category %r, expected %r" % (where, system.get("Category"), want["category"]))

        counts = {}
        for e in entities:
            key = (e.dxf.layer, e.dxftype())
            counts[key] = counts.get(key, 0) + 1
        for layer, types in want["layers"].items():
            for kind, n in types.items():
                if counts.get((layer, kind), 0) != n:
                    fail("%s: layer %s has %d %s, expected %d" % (where, layer, counts.get((layer, kind), 0), kind, n))

        def polylines(layer):
            return [e for e in entities if e.dxftype() == "POLYLINE" and e.dxf.layer == layer]

        cut, sew = polylines("1"), polylines("14")
        if len(cut) != 1 or len(sew) != 1 or not cut[0].is_closed or not sew[0].is_closed:
            fail("%s: expected one closed boundary (layer 1) and one closed sew line (layer 14)" % where)
        cut_points = [(v.dxf.location.x, v.dxf.location.y) for v in cut[0].vertices]
        sew_points = [(v.dxf.location.x, v.dxf.location.y) for v in sew[0].vertices]
        if len(cut_points) != want["cut_vertices"]:
            fail("%s: boundary has %d vertices, expected %d" % (where, len(cut_points), want["cut_vertices"]))
        area = shoelace(sew_points)
        if abs(area - want["area"]) > 1e-3 * want["area"]:
            fail("%s: sew line area %.3f mm2, the piece's is %.3f" % (where, area, want["area"]))
        if shoelace(cut_points) <= area:
            fail("%s: the boundary does not enclose the sew line" % where)

        turn = [(e.dxf.location.x, e.dxf.location.y) for e in entities if e.dxftype() == "POINT" and e.dxf.layer == "2"]
        curve = [(e.dxf.location.x, e.dxf.location.y) for e in entities if e.dxftype() == "POINT" and e.dxf.layer == "3"]
        if len(turn) + len(curve) != len(cut_points) + len(sew_points):
            fail("%s: %d turn and curve points for %d vertices" % (where, len(turn) + len(curve), len(cut_points) + len(sew_points)))
        vertices = cut_points + sew_points
        for p in turn + curve:
            if not any(near(p, v) for v in vertices):
                fail("%s: point %s is on no vertex" % (where, p))
        sew_turns = sum(1 for v in sew_points if any(near(v, p) for p in turn))
        if sew_turns != want["corners"]:
            fail("%s: %d turn points on the sew line, expected %d corners" % (where, sew_turns, want["corners"]))

        if len(rules) != len(want["rules"]):
            fail("%s: %d grade rule numbers, expected %d" % (where, len(rules), len(want["rules"])))
        for rule in want["rules"]:
            found = [p for n, p in rules if n == rule["rule"]]
            if len(found) != 1 or not near(found[0], (rule["x"], rule["y"]), 1e-4):
                fail("%s: grade rule # %d at %s, expected at (%.4f, %.4f)" % (where, rule["rule"], found, rule["x"], rule["y"]))

        print("dxf_check: %s: %d entities; boundary %d vertices, sew line %d vertices (area %.1f mm2), %d corners with "
              "rules, notches %d + T %d, drill holes %d: ok" %
              (where, len(entities), len(cut_points), len(sew_points), area, sew_turns, counts.get(("4", "LINE"), 0),
               counts.get(("80", "LINE"), 0), counts.get(("13", "POINT"), 0)))
    print("dxf_check: %s (%s, ezdxf %s): %d blocks ok" % (path, expected["flavour"], ezdxf.__version__, len(pieces)))


def write_foreign(path):
    """A sleeve as another program writes an AAMA piece: ezdxf's own R12 file, with its full
    header and tables, a closed 2D polyline boundary in inches with turn points, a notch,
    a grain line and the piece system text."""
    doc = ezdxf.new("R12")
    block = doc.blocks.new(name="SLEEVE")
    corners = [(0, 0), (14, 0), (12, 20), (2, 20)]
    block.add_polyline2d(corners, close=True, dxfattribs={"layer": "1"})
    for p in corners:
        block.add_point(p, dxfattribs={"layer": "2"})
    block.add_line((7, 0), (7, 0.25), dxfattribs={"layer": "4"})
    block.add_line((7, 2), (7, 18), dxfattribs={"layer": "7"})
    block.add_text("Piece Name: SLEEVE", dxfattribs={"layer": "1", "height": 0.2, "insert": (3, 10)})
    block.add_text("Size: M", dxfattribs={"layer": "1", "height": 0.2, "insert": (3, 9)})
    block.add_text("Quantity: 2", dxfattribs={"layer": "1", "height": 0.2, "insert": (3, 8)})
    msp = doc.modelspace()
    msp.add_text("Units: ENGLISH", dxfattribs={"layer": "1", "height": 0.2, "insert": (0, -1)})
    msp.add_blockref("SLEEVE", (0, 0))
    doc.saveas(path)
    print("dxf_check: wrote %s with ezdxf %s" % (path, ezdxf.__version__))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--write-foreign":
        write_foreign(sys.argv[2])
    else:
        main()
