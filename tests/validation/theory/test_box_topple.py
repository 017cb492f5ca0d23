"""Checks of tools/theory/box_topple.py (run with /usr/bin/python3)."""
import contextlib
import io
import math
import os
import tempfile
import unittest
import xml.etree.ElementTree as ET

import numpy as np

import _paths
import box_topple as bt
import planar_box as pb

DT = 1e-4  # s: RK4 is converged far below the tolerances here (see the convergence test)


def phase_states(traj, label_start):
    """RK4 states [cx, cz, vx, vz, phi, omega] of the phases whose label starts with label_start."""
    out = []
    for label, ph in traj.phases:
        if label.startswith(label_start):
            seg = getattr(ph, "phase", ph).segment
            out.append((seg.ts, seg.ys))
    return out


class BoxToppleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.traj, cls.log = bt.solve(dt=DT)

    def box(self, mu=bt.FRICTION):
        return pb.Box(bt.WIDTH, bt.HEIGHT, bt.MASS, mu, bt.GRAVITY)

    def test_tipping_threshold(self):
        f_tip = bt.MASS * bt.GRAVITY * bt.WIDTH / bt.HEIGHT  # F h/2 = m g w/2
        self.assertAlmostEqual(bt.tipping_force(), f_tip, delta=1e-12)
        self.assertAlmostEqual(f_tip, 196.2, delta=1e-9)
        with self.assertRaises(ValueError):  # 1 % below: never tips
            bt.solve(dt=DT, force_table=[(0.0, 0.99 * f_tip)], t_end=0.5)
        traj, log = bt.solve(dt=DT, force_table=[(0.0, 1.01 * f_tip)], t_end=0.5)
        self.assertTrue(log[0][1].startswith("start: stick"))
        self.assertGreater(traj.sample([0.5])[0, 4], 0.0)  # turning forward about the corner

    def test_start_of_tipping_on_a_ramp(self):
        # F ramps 0 -> 400 N over [0.2, 0.4] s: tipping starts where F = m g w / h.
        traj, log = bt.solve(dt=DT, force_table=[(0.0, 0.0), (0.2, 0.0), (0.4, 400.0)],
                             t_end=0.6)
        t_tip = 0.2 + 0.2 * bt.tipping_force() / 400.0
        self.assertAlmostEqual(log[1][0], t_tip, delta=1e-12)
        s = traj.sample([0.0, t_tip - 1e-6])
        np.testing.assert_allclose(s[:, 4], 0.0, atol=1e-12)

    def test_initial_angular_acceleration_about_the_pivot(self):
        # Textbook: I_P alpha = F h/2 - m g w/2, I_P = I_c + m (w^2 + h^2)/4 = m (w^2 + h^2)/3.
        box = self.box()
        y0 = [bt.WIDTH / 2, bt.HEIGHT / 2, 0, 0, 0, 0]
        phase = pb.Phase("stick", box, lambda t: 400.0, "front_bottom")
        i_p = bt.MASS * (bt.WIDTH**2 + bt.HEIGHT**2) / 3.0
        expected = (400.0 * bt.HEIGHT / 2 - bt.MASS * bt.GRAVITY * bt.WIDTH / 2) / i_p
        self.assertAlmostEqual(phase.accel(0.0, y0)[2], expected, delta=1e-12)

    def test_stuck_pivot_conserves_energy_and_respects_the_cone(self):
        traj, log = bt.solve(dt=DT, mu=10.0, force_table=[(0.0, 0.0)], start_angle_deg=10.0)
        box = self.box(mu=10.0)
        ts, ys = phase_states(traj, "stick")[0]
        energy = [box.energy(y) for y in ys]
        self.assertLess(np.ptp(energy) / (box.m * box.g * box.h), 1e-9)
        phase = pb.Phase("stick", box, lambda t: 0.0, "front_bottom")
        for t, y in zip(ts, ys):
            f = phase.accel(t, y)[3]
            self.assertGreaterEqual(f["N"], 0.0)
            # The cone event fires at an excess of FORCE_NOISE m g (2e-6 N), located to 1e-12 s.
            self.assertLessEqual(abs(f["H"]), box.mu * f["N"] + 2 * pb.FORCE_NOISE * box.m * box.g)
            (px, pz), _ = box.corner_state("front_bottom", y)
            self.assertAlmostEqual(px, bt.WIDTH, delta=1e-9)
            self.assertAlmostEqual(pz, 0.0, delta=1e-9)

    def test_frictionless_fall_keeps_the_centroid_x(self):
        # mu = 0: no horizontal force, so the centroid falls straight down and energy is
        # conserved while the corner slides.
        traj, log = bt.solve(dt=DT, mu=0.0, force_table=[(0.0, 0.0)], start_angle_deg=10.0)
        self.assertIn("static friction cannot hold", log[1][1])
        t = np.linspace(0.0, traj.t_end, 400)
        s = traj.sample(t)
        np.testing.assert_allclose(s[:, 0], s[0, 0], atol=1e-9)
        np.testing.assert_allclose(s[:, 2], 0.0, atol=1e-9)
        box = self.box(mu=0.0)
        energy = [box.energy(y) for _, ys in phase_states(traj, "slip") for y in ys]
        self.assertLess(np.ptp(energy) / (box.m * box.g * box.h), 1e-9)

    def test_reference_case_tips_slips_and_lands_on_its_front_face(self):
        names = [what.split(":")[0] for _, what in self.log]
        self.assertEqual(names, ["start", "cone", "landing"])
        t_land = bt.landing_time(self.log)
        s = self.traj.sample([t_land])[0]
        self.assertAlmostEqual(s[4], 90.0, delta=1e-6)
        box = self.box()
        y = [s[0], s[1], s[2], s[3], math.radians(s[4]), 0.0]
        self.assertAlmostEqual(box.corner_state("front_top", y)[0][1], 0.0, delta=1e-9)
        # The slipping corner keeps to the floor and slides forward (kinetic friction backward).
        for ts, ys in phase_states(self.traj, "slip"):
            for y in ys:
                (px, pz), (vx, _) = box.corner_state("front_bottom", y)
                self.assertAlmostEqual(pz, 0.0, delta=1e-9)
                self.assertGreaterEqual(vx, -1e-12)

    def test_energy_balance_with_friction_work(self):
        # After the force stops (t > 0.301 s) energy only decreases (friction in the slip).
        t = np.linspace(0.31, bt.landing_time(self.log), 300)
        s = self.traj.sample(t)
        box = self.box()
        # omega from roty by differences is enough for monotonicity at this resolution.
        phi = np.radians(s[:, 4])
        om = np.gradient(phi, t)
        e = 0.5 * box.m * (s[:, 2]**2 + s[:, 3]**2) + 0.5 * box.inertia * om**2 + \
            box.m * box.g * s[:, 1]
        self.assertTrue(np.all(np.diff(e) < 1e-3 * box.m * box.g * box.h))
        self.assertLess(e[-1], e[0])

    def test_converged_in_dt(self):
        _, log_fine = bt.solve(dt=DT / 2)
        self.assertAlmostEqual(bt.landing_time(log_fine), bt.landing_time(self.log), delta=1e-8)

    def test_xml_case_matches_the_theory(self):
        path = os.path.join(_paths.ROOT, "xml_cases", "BoxTopple2D", "BoxTopple2D_Def.xml")
        root = ET.parse(path).getroot()
        fl = root.find("./casedef/floatings/floating")
        self.assertAlmostEqual(float(fl.find("massbody").get("value")), bt.MASS)
        self.assertAlmostEqual(float(fl.find("inertia").get("y")),
                               bt.MASS * (bt.WIDTH**2 + bt.HEIGHT**2) / 12, delta=1e-6)
        rows = [(float(v.get("time")), float(v.get("x"))) for v in fl.find("linearforce")]
        self.assertEqual(rows, bt.FORCE_TABLE)
        prop = root.find("./casedef/properties/property")
        self.assertAlmostEqual(float(prop.find("Kfric").get("value")), bt.FRICTION)
        self.assertAlmostEqual(float(prop.find("Sfric").get("value")), bt.FRICTION)


class CommandLineTest(unittest.TestCase):
    def test_force_table_option_gives_the_same_reference_as_solve(self):
        table = [(0.0, 400.0), (2.0, 400.0)]  # a constant push: tips, slips, lands
        _, log = bt.solve(dt=1e-4, force_table=table)
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "t.csv")
            printed = io.StringIO()
            with contextlib.redirect_stdout(printed):
                rc = bt.main(["--out", out, "--dt", "1e-4", "--force-table", "0:400,2:400"])
            self.assertEqual(rc, 0)
            last = np.loadtxt(out, delimiter=",", skiprows=1)[-1]
            self.assertAlmostEqual(last[0], bt.landing_time(log), delta=1e-9)
            self.assertIn("%.9f s: landing" % bt.landing_time(log), printed.getvalue())
            with contextlib.redirect_stderr(io.StringIO()):
                self.assertEqual(bt.main(["--out", out, "--force-table", "0:100"]), 2)


class RoundedCornerTest(unittest.TestCase):
    """Corners rounded to r (the multi-sphere box's contact surface, planar_box.py)."""

    R = 0.005  # dp/2 at the case's dp = 0.01

    def box(self, mu=bt.FRICTION, r=R):
        return pb.Box(bt.WIDTH, bt.HEIGHT, bt.MASS, mu, bt.GRAVITY, corner_radius=r)

    def test_tipping_threshold_uses_the_disc_contact_point(self):
        # At rest the box stands on the disc's lowest point, w/2 - r from the centroid:
        # F h/2 = m g (w/2 - r).
        f_tip = bt.MASS * bt.GRAVITY * (bt.WIDTH / 2 - self.R) / (bt.HEIGHT / 2)
        self.assertAlmostEqual(bt.tipping_force(corner_radius=self.R), f_tip, delta=1e-12)
        with self.assertRaises(ValueError):
            bt.solve(dt=DT, force_table=[(0.0, 0.99 * f_tip)], t_end=0.5, corner_radius=self.R)
        traj, _ = bt.solve(dt=DT, force_table=[(0.0, 1.01 * f_tip)], t_end=0.5,
                           corner_radius=self.R)
        self.assertGreater(traj.sample([0.5])[0, 4], 0.0)

    def test_initial_angular_acceleration_about_the_contact_point(self):
        # At rest the body point at the contact P is the instantaneous centre: I_P alpha =
        # F h/2 - m g (w/2 - r), I_P = I_c + m ((w/2 - r)^2 + (h/2)^2).
        box = self.box()
        y0 = [bt.WIDTH / 2, bt.HEIGHT / 2, 0, 0, 0, 0]
        phase = pb.Phase("stick", box, lambda t: 400.0, "front_bottom")
        arm_x, arm_z = bt.WIDTH / 2 - self.R, bt.HEIGHT / 2
        i_p = box.inertia + bt.MASS * (arm_x**2 + arm_z**2)
        expected = (400.0 * arm_z - bt.MASS * bt.GRAVITY * arm_x) / i_p
        self.assertAlmostEqual(phase.accel(0.0, y0)[2], expected, delta=1e-12)

    def test_stuck_corner_rolls_without_slip_and_conserves_energy(self):
        # A large radius (5 cm) so that rolling is visible: the disc centre stays r above the
        # floor and advances by r (phi - phi0); the contact point does not move.
        r = 0.04
        traj, log = bt.solve(dt=DT, mu=10.0, force_table=[(0.0, 0.0)], start_angle_deg=10.0,
                             corner_radius=r)
        self.assertTrue(log[-1][1].startswith("landing"))
        box = self.box(mu=10.0, r=r)
        (ts, ys), = phase_states(traj, "stick")
        phi0 = math.radians(10.0)
        x0 = box.corner_state("front_bottom", ys[0])[0][0]
        self.assertAlmostEqual(x0, bt.WIDTH - r + r * phi0, delta=1e-12)
        energy = [box.energy(y) for y in ys]
        self.assertLess(np.ptp(energy) / (box.m * box.g * box.h), 1e-9)
        for y in ys[:: max(1, len(ys) // 100)]:
            (cx, cz), _ = box.corner_state("front_bottom", y)
            self.assertAlmostEqual(cz, r, delta=1e-9)
            self.assertAlmostEqual(cx, x0 + r * (y[4] - phi0), delta=1e-9)
            _, (vx, vz) = box.contact_state("front_bottom", y, pb.FLOOR)
            self.assertAlmostEqual(vx, 0.0, delta=1e-9)
            self.assertAlmostEqual(vz, 0.0, delta=1e-9)

    def test_lands_on_its_front_face_with_the_top_disc_on_the_floor(self):
        traj, log = bt.solve(dt=DT, corner_radius=self.R)
        names = [what.split(":")[0] for _, what in log]
        self.assertEqual(names, ["start", "cone", "landing"])
        s = traj.sample([bt.landing_time(log)])[0]
        self.assertAlmostEqual(s[4], 90.0, delta=1e-6)
        y = [s[0], s[1], s[2], s[3], math.radians(s[4]), 0.0]
        box = self.box()
        self.assertAlmostEqual(box.contact_state("front_top", y, pb.FLOOR)[0][1], 0.0, delta=1e-9)
        # Lying on its front face, the centroid is w/2 above the floor.
        self.assertAlmostEqual(s[1], bt.WIDTH / 2, delta=1e-9)

    def test_radius_zero_is_the_sharp_box_and_small_radii_tend_to_it(self):
        _, log0 = bt.solve(dt=DT)
        _, log_r0 = bt.solve(dt=DT, corner_radius=0.0)
        self.assertEqual(bt.landing_time(log0), bt.landing_time(log_r0))
        # The landing moves by O(r): halving r halves the shift (to 5 %).
        shifts = [bt.landing_time(bt.solve(dt=DT, corner_radius=r)[1]) - bt.landing_time(log0)
                  for r in (0.004, 0.002)]
        self.assertLess(shifts[0], 0.0)
        self.assertAlmostEqual(shifts[1] / shifts[0], 0.5, delta=0.05)

    def test_radius_outside_the_box_is_refused(self):
        with self.assertRaises(ValueError):
            self.box(r=bt.WIDTH / 2)
        with self.assertRaises(ValueError):
            self.box(r=-1e-3)


if __name__ == "__main__":
    unittest.main()
