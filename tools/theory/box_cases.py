#!/usr/bin/python3
"""Writes the box validation cases (paper Fig. 5: xml_cases/BoxTopple2D, xml_cases/BoxWall2D) at
another particle spacing dp, for convergence runs.

`gencase --dp` alone cannot do it: the cases place their particles on odd multiples of dp/2
(pointref (dp/2, 0, dp/2)) and draw each box as the box of the particle centres, dp/2 inside the
nominal surface (doc/validation.md, "DEM validation cases: choices"), so every dp-dependent
coordinate has to move with dp. This tool reads the checked-in case and rewrites those
coordinates (the lattice reference, the floor, the wall, the box, and for BoxWall2D the
placement that makes the corner discs of radius dp/2 touch floor and wall: box_wall.py
initial_state); everything else (mass, inertia, force rows, materials, parameters) is kept.

    box_cases.py CASE DP OUT_Def.xml [--force-table t0:f0,t1:f1,...] [--young-modulus E]

CASE is BoxTopple2D or BoxWall2D. --force-table replaces BoxTopple2D's <linearforce> rows
(x component, N per metre) and --young-modulus every property's Young_Modulus (Pa), for
experiments (the contact-stiffness series of doc/validation.md).
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import box_topple  # noqa: E402
import planar_box  # noqa: E402
import box_wall  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
CASES = ("BoxTopple2D", "BoxWall2D")
# Extents of floor and wall (m), as in the checked-in cases: the floor's particle centres span
# FLOOR_X (shrunk by dp/2 at each end), the wall's particle centres rise to WALL_TOP - dp/2.
TOPPLE_FLOOR_X = (-0.3, 1.8)
WALL_FLOOR_X_END = 1.8
WALL_TOP = 1.1
SOLID_LAYERS = 3  # floor and wall thickness in particles (>= the kernel support is not needed:
# the DEM cases have no fluid)


def _fmt(v):
    return "%.10g" % v


def _set(elem, **values):
    for k, v in values.items():
        elem.set(k, _fmt(v))


def _draw_boxes(root):
    return root.findall("./casedef/geometry/commands/mainlist/drawbox")


def _lattice(root, dp):
    d = root.find("./casedef/geometry/definition")
    d.set("dp", _fmt(dp))
    _set(d.find("pointref"), x=0.5 * dp, y=0.0, z=0.5 * dp)


def _box_of_centres(drawbox, dp, width, height):
    """The nominal box [0, w] x [0, h] (in its frame) as the box of its particle centres."""
    _set(drawbox.find("point"), x=0.5 * dp, y=-1.0, z=0.5 * dp)
    _set(drawbox.find("size"), x=width - dp, y=2.0, z=height - dp)


def topple_case(template, dp, force_table=None):
    root = ET.parse(template, ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))).getroot()
    _lattice(root, dp)
    floor, box = _draw_boxes(root)
    layers = SOLID_LAYERS * dp
    x0, x1 = TOPPLE_FLOOR_X
    _set(floor.find("point"), x=x0 + 0.5 * dp, y=-1.0, z=-layers + 0.5 * dp)
    _set(floor.find("size"), x=x1 - x0 - dp, y=2.0, z=layers - dp)
    _box_of_centres(box, dp, box_topple.WIDTH, box_topple.HEIGHT)
    if force_table is not None:
        lf = root.find("./casedef/floatings/floating/linearforce")
        for v in list(lf):
            if v.tag == "value":
                lf.remove(v)
        for t, f in force_table:
            ET.SubElement(lf, "value", {"time": _fmt(t), "x": _fmt(f), "y": "0", "z": "0"})
    return root


def wall_case(template, dp):
    root = ET.parse(template, ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))).getroot()
    _lattice(root, dp)
    floor, wall, box = _draw_boxes(root)
    layers = SOLID_LAYERS * dp
    _set(floor.find("point"), x=-layers + 0.5 * dp, y=-1.0, z=-layers + 0.5 * dp)
    _set(floor.find("size"), x=WALL_FLOOR_X_END + layers - dp, y=2.0, z=layers - dp)
    _set(wall.find("point"), x=-layers + 0.5 * dp, y=-1.0, z=0.5 * dp)
    _set(wall.find("size"), x=layers - dp, y=2.0, z=WALL_TOP - dp)
    _box_of_centres(box, dp, box_wall.WIDTH, box_wall.HEIGHT)
    r = 0.5 * dp
    th = math.radians(box_wall.THETA0_DEG)
    shift = (math.cos(th) + math.sin(th) - 1.0) * r  # box_wall.initial_state
    move = root.find("./casedef/geometry/commands/mainlist/move")
    _set(move, x=box_wall.HEIGHT * math.sin(th) - shift, y=0.0, z=-shift)
    cx, cz = box_wall.initial_state(corner_radius=r)[:2]
    _set(root.find("./casedef/floatings/floating/center"), x=cx, y=0.0, z=cz)
    return root


def set_young_modulus(root, young_modulus):
    """Every <property>'s Young_Modulus set to young_modulus (Pa)."""
    if not (young_modulus > 0 and math.isfinite(young_modulus)):
        raise ValueError("Young's modulus must be > 0 (Pa), got %g" % young_modulus)
    found = root.findall("./casedef/properties/property/Young_Modulus")
    if not found:
        raise ValueError("the case has no <property> with a Young_Modulus")
    for e in found:
        e.set("value", _fmt(young_modulus))


def main(argv=None):
    p = argparse.ArgumentParser(description="Write a box validation case at another dp")
    p.add_argument("case", choices=CASES)
    p.add_argument("dp", type=float)
    p.add_argument("out")
    p.add_argument("--force-table", default=None, help="BoxTopple2D: t0:f0,t1:f1,... (N/m)")
    p.add_argument("--young-modulus", type=float, default=None,
                   help="Pa, for every property (default: the case's)")
    a = p.parse_args(argv)
    template = os.path.join(ROOT, "xml_cases", a.case, a.case + "_Def.xml")
    try:
        if not a.dp > 0:
            raise ValueError("dp must be > 0")
        if a.case == "BoxTopple2D":
            ft = planar_box.parse_force_table(a.force_table) if a.force_table else None
            root = topple_case(template, a.dp, ft)
        else:
            root = wall_case(template, a.dp)
        if a.young_modulus is not None:
            set_young_modulus(root, a.young_modulus)
    except (ValueError, OSError, ET.ParseError) as e:
        print("box_cases: error: %s" % e, file=sys.stderr)
        return 2
    ET.ElementTree(root).write(a.out, encoding="UTF-8", xml_declaration=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
