"""Checks of tools/theory/ball_bowl.py against analytic values (run with /usr/bin/python3)."""
import math
import os
import tempfile
import unittest

import numpy as np

import _paths  # noqa: F401
import ball_bowl as bb


class BallBowlTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.traj, cls.impacts = bb.solve()
        cls.rho = bb.BOWL_RADIUS - bb.BALL_RADIUS

    def test_first_impact_is_the_vertical_drop(self):
        # Released at rest: free fall straight down to the circle rho = R - r.
        x0, z0 = bb.initial_centre()
        z_hit = -math.sqrt(self.rho**2 - x0**2)
        t_hit = math.sqrt(2.0 * (z0 - z_hit) / bb.GRAVITY)
        self.assertAlmostEqual(self.impacts[0]["time"], t_hit, delta=1e-12)
        self.assertAlmostEqual(self.impacts[0]["normal_speed_before"],
                               bb.GRAVITY * t_hit * (-z_hit / self.rho), delta=1e-9)

    def test_impacts_lie_on_the_contact_circle(self):
        for imp in self.impacts:
            self.assertAlmostEqual(np.linalg.norm(imp["position"]), self.rho, delta=1e-12)

    def test_event_location_converged(self):
        # Just before each located impact the centre is inside the circle, just after outside
        # (flight extrapolated): the root is bracketed within 2e-12 s.
        g = np.array([0.0, -bb.GRAVITY])
        for k, (label, phase) in enumerate(self.traj.phases):
            if label != "flight" or k + 1 >= len(self.traj.phases):
                continue
            c0, v0 = phase.c0, phase.v0
            tau = phase.t_end - phase.t_start
            for dt, sign in ((-2e-12, -1), (2e-12, 1)):
                c = c0 + v0 * (tau + dt) + 0.5 * g * (tau + dt)**2
                self.assertEqual(np.sign(c.dot(c) - self.rho**2), sign)

    def test_energy_bookkeeping(self):
        # Each impact removes (1 - e^2) of the normal kinetic energy; flights conserve energy.
        e = bb.RESTITUTION
        for imp in self.impacts:
            lost = imp["energy_before"] - imp["energy_after"]
            self.assertAlmostEqual(lost, (1 - e**2) * 0.5 * imp["normal_speed_before"]**2,
                                   delta=1e-9)
        for before, after in zip(self.impacts[:-1], self.impacts[1:]):
            self.assertAlmostEqual(before["energy_after"], after["energy_before"], delta=1e-9)

    def test_elastic_bounces_conserve_energy(self):
        _, impacts = bb.solve(restitution=1.0, t_end=1.0)
        e0 = bb.GRAVITY * bb.initial_centre()[1]
        self.assertGreater(len(impacts), 1)
        for imp in impacts:
            self.assertAlmostEqual(imp["energy_after"], e0, delta=1e-9)

    def test_bounces_accumulate_into_sliding_on_the_circle(self):
        labels = [label for label, _ in self.traj.phases]
        self.assertEqual(labels[-1], "slide")
        last = self.impacts[-1]
        self.assertLess(bb.RESTITUTION * last["normal_speed_before"], bb.SLIDE_SPEED)
        slide = self.traj.phases[-1][1]
        t = np.linspace(slide.t_start, slide.t_end, 200)
        s = self.traj.sample(t)
        np.testing.assert_allclose(np.hypot(s[:, 0], s[:, 1]), self.rho, atol=1e-12)
        energy = 0.5 * (s[:, 2]**2 + s[:, 3]**2) + bb.GRAVITY * s[:, 1]
        self.assertLess(np.ptp(energy), 1e-8)  # RK4 at 1e-5 s on a pendulum
        self.assertAlmostEqual(energy[0], last["energy_after"], delta=0.5 * bb.SLIDE_SPEED**2)
        # Velocity tangent to the circle while sliding.
        np.testing.assert_allclose(s[:, 0] * s[:, 2] + s[:, 1] * s[:, 3], 0.0, atol=1e-9)

    def test_trajectory_stays_inside_the_bowl(self):
        t = np.linspace(0.0, bb.T_END, 5001)
        s = self.traj.sample(t)
        self.assertFalse(np.any(np.isnan(s)))
        self.assertTrue(np.all(np.hypot(s[:, 0], s[:, 1]) <= self.rho + 1e-9))

    def test_cli_writes_the_grid(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "ball.csv")
            bb.main(["--out", path, "--dt-out", "0.01"])
            with open(path) as f:
                self.assertEqual(f.readline().strip(), "time,cx,cz,vx,vz")
            data = np.loadtxt(path, delimiter=",", skiprows=1)
            self.assertEqual(data.shape, (181, 5))
            self.assertAlmostEqual(data[-1, 0], 1.8, delta=1e-12)
            np.testing.assert_allclose(data[0, 1:3], bb.initial_centre(), atol=1e-12)


if __name__ == "__main__":
    unittest.main()
