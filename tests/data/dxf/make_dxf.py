#!/usr/bin/env python3
"""Writes the small ASCII DXF drawings used by tests/core/gcode/test_dxf.cpp and
the CLI golden tests. Run it in this folder; the expected values in the tests
are worked out by hand from the geometry written here."""


def groups(pairs):
    return "".join(f"{code}\n{value}\n" for code, value in pairs)


def drawing(insunits, entities, eof=True):
    out = []
    if insunits is not None:
        out += [(0, "SECTION"), (2, "HEADER"), (9, "$INSUNITS"), (70, insunits), (0, "ENDSEC")]
    out += [(0, "SECTION"), (2, "ENTITIES")]
    for e in entities:
        out += e
    out += [(0, "ENDSEC")]
    if eof:
        out += [(0, "EOF")]
    return groups(out)


def line(layer, a, b):
    return [(0, "LINE"), (8, layer), (10, a[0]), (20, a[1]), (30, 0.0), (11, b[0]), (21, b[1]), (31, 0.0)]


def arc(layer, c, r, a0, a1, ext=None):
    e = [(0, "ARC"), (8, layer), (10, c[0]), (20, c[1]), (30, 0.0), (40, r)]
    if ext:
        e += [(210, ext[0]), (220, ext[1]), (230, ext[2])]
    return e + [(50, a0), (51, a1)]


def write(name, text):
    with open(name, "w", newline="\n") as f:
        f.write(text)


# A 10 x 10 square on layer CUT, lines out of order and one reversed, plus a
# stray line and a text on layer NOTES.
write("square.dxf", drawing(4, [
    line("CUT", (0, 0), (10, 0)),
    line("CUT", (10, 10), (0, 10)),
    line("NOTES", (50, 50), (60, 50)),
    line("CUT", (10, 10), (10, 0)),        # reversed
    [(0, "TEXT"), (8, "NOTES"), (10, 1.0), (20, 1.0), (30, 0.0), (40, 2.5), (1, "hello")],
    line("CUT", (0, 10), (0, 0)),
]))

# A slot in inches: two lines and two half circles.
write("slot_inch.dxf", drawing(1, [
    line("0", (0, 0), (2, 0)),
    arc("0", (2, 0.5), 0.5, 270, 90),
    line("0", (2, 1), (0, 1)),
    arc("0", (0, 0.5), 0.5, 90, 270),
]))

# A closed LWPOLYLINE: (0,0) -> (10,0) -> half circle (bulge 1) -> (10,10) -> (0,10) -> back.
write("bulge.dxf", drawing(4, [[
    (0, "LWPOLYLINE"), (8, "0"), (90, 4), (70, 1),
    (10, 0.0), (20, 0.0),
    (10, 10.0), (20, 0.0), (42, 1.0),
    (10, 10.0), (20, 10.0),
    (10, 0.0), (20, 10.0),
]]))

# A circle, a full ellipse and an arc drawn with extrusion (0, 0, -1).
write("conics.dxf", drawing(4, [
    [(0, "CIRCLE"), (8, "0"), (10, 0.0), (20, 0.0), (30, 0.0), (40, 5.0)],
    [(0, "ELLIPSE"), (8, "0"), (10, 20.0), (20, 0.0), (30, 0.0), (11, 4.0), (21, 0.0), (31, 0.0),
     (210, 0.0), (220, 0.0), (230, 1.0), (40, 0.5), (41, 0.0), (42, 6.283185307179586)],
    arc("0", (3, 0), 1.0, 0, 90, ext=(0.0, 0.0, -1.0)),
]))

# A cubic spline by control points (a Bezier) and one by fit points only.
write("splines.dxf", drawing(4, [
    [(0, "SPLINE"), (8, "0"), (70, 8), (71, 3), (72, 8), (73, 4), (74, 0),
     (40, 0.0), (40, 0.0), (40, 0.0), (40, 0.0), (40, 1.0), (40, 1.0), (40, 1.0), (40, 1.0),
     (10, 0.0), (20, 0.0), (30, 0.0), (10, 1.0), (20, 2.0), (30, 0.0),
     (10, 3.0), (20, 2.0), (30, 0.0), (10, 4.0), (20, 0.0), (30, 0.0)],
    [(0, "SPLINE"), (8, "0"), (70, 8), (71, 3), (72, 0), (73, 0), (74, 4),
     (11, 10.0), (21, 0.0), (31, 0.0), (11, 11.0), (21, 1.0), (31, 0.0),
     (11, 12.0), (21, 0.0), (31, 0.0), (11, 13.0), (21, 1.0), (31, 0.0)],
]))

write("truncated.dxf", drawing(4, [line("0", (0, 0), (1, 0))], eof=False))
write("bad_number.dxf", drawing(4, [[(0, "LINE"), (8, "0"), (10, "1.2.3"), (20, 0.0), (11, 1.0), (21, 0.0)]]))
write("not_a_dxf.dxf", "hello world\nthis is text\n")
with open("binary.dxf", "wb") as f:
    f.write(b"AutoCAD Binary DXF\r\n\x1a\x00\x00\x01\x02")
