"""Checks of tools/theory/box_cases.py (the box cases at another dp; run with /usr/bin/python3)."""
import math
import os
import tempfile
import unittest
import xml.etree.ElementTree as ET

import _paths
import box_cases as bc
import box_topple as bt
import box_wall as bw


def case_path(case):
    return os.path.join(_paths.ROOT, "xml_cases", case, case + "_Def.xml")


def floats(elem, *names):
    return [float(elem.get(n)) for n in names]


def boxes(root):
    """(point, size) in x, z of every drawbox, in order."""
    out = []
    for d in root.findall("./casedef/geometry/commands/mainlist/drawbox"):
        out.append((floats(d.find("point"), "x", "z"), floats(d.find("size"), "x", "z")))
    return out


class BoxCasesTest(unittest.TestCase):
    def assertListAlmostEqual(self, a, b, delta):
        self.assertEqual(len(a), len(b))
        for x, y in zip(a, b):
            self.assertAlmostEqual(x, y, delta=delta)

    def test_checked_in_cases_are_what_the_tool_writes_at_their_dp(self):
        # The tool reproduces every dp-dependent coordinate of the checked-in cases: they follow
        # the same rules (doc/validation.md "DEM validation cases: choices").
        for case, make in (("BoxTopple2D", bc.topple_case), ("BoxWall2D", bc.wall_case)):
            src = ET.parse(case_path(case)).getroot()
            dp = float(src.find("./casedef/geometry/definition").get("dp"))
            out = make(case_path(case), dp)
            for (p0, s0), (p1, s1) in zip(boxes(src), boxes(out)):
                self.assertListAlmostEqual(p0 + s0, p1 + s1, 1e-9)
            ref = "./casedef/geometry/definition/pointref"
            self.assertListAlmostEqual(floats(src.find(ref), "x", "z"),
                                       floats(out.find(ref), "x", "z"), 1e-12)
            c = "./casedef/floatings/floating/center"
            self.assertListAlmostEqual(floats(src.find(c), "x", "z"),
                                       floats(out.find(c), "x", "z"), 1e-6)
            if case == "BoxWall2D":
                m = "./casedef/geometry/commands/mainlist/move"
                self.assertListAlmostEqual(floats(src.find(m), "x", "z"),
                                           floats(out.find(m), "x", "z"), 1e-9)

    def test_topple_case_at_dp_002(self):
        dp = 0.02
        root = bc.topple_case(case_path("BoxTopple2D"), dp)
        self.assertEqual(float(root.find("./casedef/geometry/definition").get("dp")), dp)
        (floor_p, floor_s), (box_p, box_s) = boxes(root)
        # Box of the particle centres: the nominal box shrunk by dp/2 on every side.
        self.assertListAlmostEqual(box_p, [dp / 2, dp / 2], 1e-12)
        self.assertListAlmostEqual(box_s, [bt.WIDTH - dp, bt.HEIGHT - dp], 1e-12)
        # Floor: three layers whose contact surface (dp/2 above the top layer) is z = 0.
        self.assertAlmostEqual(floor_p[1] + floor_s[1], -dp / 2, delta=1e-12)
        self.assertAlmostEqual(floor_s[1], 2 * dp, delta=1e-12)
        # Every box corner on the lattice (odd multiples of dp/2).
        for v in box_p + [box_p[0] + box_s[0], box_p[1] + box_s[1], floor_p[0], floor_p[1]]:
            k = v / (dp / 2)
            self.assertAlmostEqual(k, round(k), delta=1e-9)
            self.assertEqual(int(round(k)) % 2, 1)

    def test_wall_case_at_dp_002_touches_with_its_corner_discs(self):
        dp = 0.02
        root = bc.wall_case(case_path("BoxWall2D"), dp)
        move = floats(root.find("./casedef/geometry/commands/mainlist/move"), "x", "z")
        th = math.radians(bw.THETA0_DEG)
        shift = (math.cos(th) + math.sin(th) - 1) * dp / 2
        self.assertListAlmostEqual(move, [bw.HEIGHT * math.sin(th) - shift, -shift], 1e-9)
        centre = floats(root.find("./casedef/floatings/floating/center"), "x", "z")
        self.assertListAlmostEqual(centre, bw.initial_state(corner_radius=dp / 2)[:2], 1e-9)

    def test_force_table_and_command_line(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "case_Def.xml")
            rc = bc.main(["BoxTopple2D", "0.02", out, "--force-table", "0:0,0.2:0,0.201:400"])
            self.assertEqual(rc, 0)
            lf = ET.parse(out).getroot().find("./casedef/floatings/floating/linearforce")
            rows = [(float(v.get("time")), float(v.get("x"))) for v in lf.findall("value")]
            self.assertEqual(rows, [(0.0, 0.0), (0.2, 0.0), (0.201, 400.0)])
            self.assertEqual(bc.main(["BoxTopple2D", "0", out]), 2)
            self.assertEqual(bc.main(["BoxTopple2D", "0.02", out, "--force-table", "1,2"]), 2)

    def test_young_modulus_option_sets_every_property(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "case_Def.xml")
            for case in bc.CASES:
                self.assertEqual(bc.main([case, "0.02", out, "--young-modulus", "3e13"]), 0)
                props = ET.parse(out).getroot().findall("./casedef/properties/property")
                self.assertTrue(props)
                for p in props:
                    self.assertEqual(float(p.find("Young_Modulus").get("value")), 3e13)
                self.assertEqual(bc.main([case, "0.02", out, "--young-modulus", "0"]), 2)


if __name__ == "__main__":
    unittest.main()
