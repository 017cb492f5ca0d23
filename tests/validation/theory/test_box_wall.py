"""Checks of tools/theory/box_wall.py (run with /usr/bin/python3)."""
import math
import os
import unittest
import xml.etree.ElementTree as ET

import numpy as np

import _paths
import box_wall as bw
import planar_box as pb

DT = 1e-4  # s


def states(traj, label_start):
    out = []
    for label, ph in traj.phases:
        if label.startswith(label_start):
            out.append((ph.segment.ts, ph.segment.ys))
    return out


class BoxWallTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.traj, cls.log = bw.solve(dt=DT)

    def box(self, mu=bw.FRICTION, width=bw.WIDTH):
        return pb.Box(width, bw.HEIGHT, bw.MASS, mu, bw.GRAVITY)

    def test_initial_corners_touch_floor_and_wall(self):
        box = self.box()
        y0 = bw.initial_state()
        th = math.radians(bw.THETA0_DEG)
        (bx, bz), _ = box.corner_state(bw.FLOOR_CORNER, y0)
        (tx, tz), _ = box.corner_state(bw.WALL_CORNER, y0)
        self.assertAlmostEqual(bx, bw.HEIGHT * math.sin(th), delta=1e-12)
        self.assertAlmostEqual(bz, 0.0, delta=1e-12)
        self.assertAlmostEqual(tx, 0.0, delta=1e-12)
        self.assertAlmostEqual(tz, bw.HEIGHT * math.cos(th), delta=1e-12)
        for c in pb.CORNERS:  # every corner on the free side of floor and wall
            (x, z), _ = box.corner_state(c, y0)
            self.assertGreaterEqual(x, -1e-12)
            self.assertGreaterEqual(z, -1e-12)

    def test_thin_frictionless_ladder_leaves_the_wall_at_the_known_angle(self):
        # h >> w: cos(theta) = (2/3) cos(theta0) (derivation in thin_ladder_separation_angle).
        for theta0 in (20.0, 30.0):
            traj, log = bw.solve(width=1e-5, mu=0.0, theta0_deg=theta0, dt=DT)
            t_sep = bw.separation_time(log)
            theta = -traj.sample([t_sep])[0, 4]
            self.assertAlmostEqual(theta, bw.thin_ladder_separation_angle(theta0), delta=2e-3)
        self.assertAlmostEqual(bw.thin_ladder_separation_angle(30.0),
                               math.degrees(math.acos(math.sqrt(3) / 3)), delta=1e-12)

    def test_frictionless_box_conserves_energy_and_then_horizontal_momentum(self):
        traj, log = bw.solve(mu=0.0, dt=DT)
        box = self.box(mu=0.0)
        e = [box.energy(y) for _, ys in states(traj, "") for y in ys]
        self.assertLess(np.ptp(e) / (box.m * box.g * box.h), 1e-9)
        (ts, ys), = states(traj, "slip")  # after the wall: no horizontal force at mu = 0
        vx = [y[2] for y in ys]
        self.assertLess(np.ptp(vx), 1e-9)

    def test_contact_forces_are_compressive_until_the_wall_lets_go(self):
        box = self.box()
        phase = pb.Phase("two", box, lambda t: 0.0, bw.FLOOR_CORNER, +1, bw.WALL_CORNER, -1)
        (ts, ys), = states(self.traj, bw.FLOOR_CORNER + " on floor")
        noise = pb.FORCE_NOISE * box.m * box.g
        for t, y in zip(ts, ys):
            f = phase.accel(t, y)[3]
            self.assertGreater(f["N"], 0.0)
            self.assertGreaterEqual(f["N_wall"], -noise)
            self.assertAlmostEqual(f["H"], -box.mu * f["N"], delta=1e-9)
            self.assertAlmostEqual(f["H_wall"], box.mu * f["N_wall"], delta=1e-9)
            # Constraints: floor corner at z = 0, wall corner at x = 0.
            self.assertAlmostEqual(box.corner_state(bw.FLOOR_CORNER, y)[0][1], 0.0, delta=1e-9)
            self.assertAlmostEqual(box.corner_state(bw.WALL_CORNER, y)[0][0], 0.0, delta=1e-9)
        self.assertAlmostEqual(phase.accel(ts[-1], ys[-1])[3]["N_wall"], 0.0, delta=1e-6)

    def test_two_contact_dynamics_against_lagrange(self):
        # mu = 0: energy gives theta'(theta) in closed form for the thick box,
        # m (cx'^2 + cz'^2)/2 + I theta'^2 / 2 = m g (cz0 - cz), with
        # cx = h/2 sin + w/2 cos, cz = h/2 cos + w/2 sin.
        traj, log = bw.solve(mu=0.0, dt=DT)
        (ts, ys), = states(traj, bw.FLOOR_CORNER + " on floor")
        w, h, m = bw.WIDTH, bw.HEIGHT, bw.MASS
        inertia = m * (w * w + h * h) / 12
        th0 = math.radians(bw.THETA0_DEG)
        for y in ys[:: max(1, len(ys) // 50)]:
            th = -y[4]
            cz = h / 2 * math.cos(th) + w / 2 * math.sin(th)
            cz0 = h / 2 * math.cos(th0) + w / 2 * math.sin(th0)
            dcx = h / 2 * math.cos(th) - w / 2 * math.sin(th)
            dcz = -h / 2 * math.sin(th) + w / 2 * math.cos(th)
            om2 = 2 * m * bw.GRAVITY * (cz0 - cz) / (m * (dcx**2 + dcz**2) + inertia)
            self.assertAlmostEqual(y[5]**2, om2, delta=1e-8)

    def test_friction_only_dissipates(self):
        box = self.box()
        e = [box.energy(y) for _, ys in states(self.traj, "") for y in ys]
        self.assertTrue(np.all(np.diff(e) <= 1e-9 * box.m * box.g * box.h))
        self.assertLess(e[-1], e[0])

    def test_reference_case_sequence_and_landing(self):
        names = [what.split(":")[0] for _, what in self.log]
        self.assertEqual(names, ["start", "wall_separation", "landing"])
        s = self.traj.sample([bw.landing_time(self.log)])[0]
        self.assertAlmostEqual(s[4], -90.0, delta=1e-6)  # lying on its former wall face

    def test_static_friction_holds_a_rough_box(self):
        with self.assertRaises(ValueError):
            bw.solve(mu=0.3, dt=DT)

    def test_converged_in_dt(self):
        _, fine = bw.solve(dt=DT / 2)
        self.assertAlmostEqual(bw.separation_time(fine), bw.separation_time(self.log), delta=1e-8)
        self.assertAlmostEqual(bw.landing_time(fine), bw.landing_time(self.log), delta=1e-8)

    def test_xml_case_matches_the_theory(self):
        # The case places the multi-sphere box with its corner discs (radius dp/2) touching
        # floor and wall: the rounded-corner initial state, the sharp one moved by
        # (cos theta0 + sin theta0 - 1) dp/2 down and left.
        path = os.path.join(_paths.ROOT, "xml_cases", "BoxWall2D", "BoxWall2D_Def.xml")
        root = ET.parse(path).getroot()
        dp = float(root.find("./casedef/geometry/definition").get("dp"))
        fl = root.find("./casedef/floatings/floating")
        y0 = bw.initial_state(corner_radius=dp / 2)
        centre = fl.find("center")
        self.assertAlmostEqual(float(centre.get("x")), y0[0], delta=1e-6)
        self.assertAlmostEqual(float(centre.get("z")), y0[1], delta=1e-6)
        self.assertAlmostEqual(float(fl.find("massbody").get("value")), bw.MASS)
        main = root.find("./casedef/geometry/commands/mainlist")
        rot = main.find("rotate")
        self.assertAlmostEqual(float(rot.get("ang")) * float(rot.get("y")), -bw.THETA0_DEG)
        move = main.find("move")
        th = math.radians(bw.THETA0_DEG)
        shift = (math.cos(th) + math.sin(th) - 1) * dp / 2
        self.assertAlmostEqual(float(move.get("x")), bw.HEIGHT * math.sin(th) - shift, delta=1e-9)
        self.assertAlmostEqual(float(move.get("z")), -shift, delta=1e-9)
        prop = root.find("./casedef/properties/property")
        self.assertAlmostEqual(float(prop.find("Kfric").get("value")), bw.FRICTION)


class RoundedCornerWallTest(unittest.TestCase):
    """Corners rounded to r (the multi-sphere box's contact surface, planar_box.py)."""

    R = 0.005  # dp/2 at the case's dp = 0.01

    def box(self, mu=bw.FRICTION, r=R):
        return pb.Box(bw.WIDTH, bw.HEIGHT, bw.MASS, mu, bw.GRAVITY, corner_radius=r)

    def test_initial_discs_touch_floor_and_wall(self):
        box = self.box()
        y0 = bw.initial_state(corner_radius=self.R)
        self.assertAlmostEqual(box.contact_state(bw.FLOOR_CORNER, y0, pb.FLOOR)[0][1], 0.0,
                               delta=1e-12)
        self.assertAlmostEqual(box.contact_state(bw.WALL_CORNER, y0, pb.WALL)[0][0], 0.0,
                               delta=1e-12)
        for c in pb.CORNERS:  # every disc on the free side of floor and wall
            self.assertGreaterEqual(box.contact_state(c, y0, pb.FLOOR)[0][1], -1e-12)
            self.assertGreaterEqual(box.contact_state(c, y0, pb.WALL)[0][0], -1e-12)
        # Independent check of the placement: the nominal (sharp) corners of that box lie
        # (cos + sin - 1) r inside floor and wall.
        sharp = pb.Box(bw.WIDTH, bw.HEIGHT, bw.MASS, bw.FRICTION, bw.GRAVITY)
        th = math.radians(bw.THETA0_DEG)
        inside = (math.cos(th) + math.sin(th) - 1) * self.R
        self.assertAlmostEqual(sharp.corner_state(bw.FLOOR_CORNER, y0)[0][1], -inside, delta=1e-12)
        self.assertAlmostEqual(sharp.corner_state(bw.WALL_CORNER, y0)[0][0], -inside, delta=1e-12)

    def test_frictionless_rounded_box_keeps_its_discs_on_floor_and_wall_and_energy(self):
        r = 0.03  # large, so that the disc offsets matter
        traj, log = bw.solve(mu=0.0, dt=DT, corner_radius=r)
        box = self.box(mu=0.0, r=r)
        (ts, ys), = states(traj, bw.FLOOR_CORNER + " on floor")
        e = [box.energy(y) for _, yy in states(traj, "") for y in yy]
        self.assertLess(np.ptp(e) / (box.m * box.g * box.h), 1e-9)
        phase = pb.Phase("two", box, lambda t: 0.0, bw.FLOOR_CORNER, +1, bw.WALL_CORNER, -1)
        for t, y in zip(ts[::20], ys[::20]):
            self.assertAlmostEqual(box.corner_state(bw.FLOOR_CORNER, y)[0][1], r, delta=1e-9)
            self.assertAlmostEqual(box.corner_state(bw.WALL_CORNER, y)[0][0], r, delta=1e-9)
            f = phase.accel(t, y)[3]
            self.assertGreater(f["N"], 0.0)
            self.assertGreaterEqual(f["N_wall"], -pb.FORCE_NOISE * box.m * box.g)

    def test_rounded_case_sequence_and_landing(self):
        traj, log = bw.solve(dt=DT, corner_radius=self.R)
        names = [what.split(":")[0] for _, what in log]
        self.assertEqual(names, ["start", "wall_separation", "landing"])
        s = traj.sample([bw.landing_time(log)])[0]
        self.assertAlmostEqual(s[4], -90.0, delta=1e-6)
        self.assertAlmostEqual(s[1], bw.WIDTH / 2, delta=1e-9)  # lying on its former wall face
        _, sharp = bw.solve(dt=DT)
        self.assertLess(bw.landing_time(log), bw.landing_time(sharp))


if __name__ == "__main__":
    unittest.main()
