#!/usr/bin/python3
"""Theory reference for paper Fig. 5, first box: a uniform 2D box (w x h, mass m per metre)
standing on a rough floor and pushed at its centroid by a horizontal force history F(t).

Phases (planar_box.py): rest while F h/2 <= m g w/2 (the tipping condition about the front
bottom corner; the force history must not slide the box upright: F <= mu m g is checked);
rotation about the front bottom corner with the pivot stuck (|H| <= mu N and N >= 0 checked at
every step by events); a slipping pivot (kinetic friction, the corner kept on the floor, N from
the constraint) if the cone is violated; flight if N would become negative; the reference stops
at the landing, the first contact of another corner (the front face reaching the floor).
RK4 with a small step (1e-5 s) and event location by bisection to 1e-12 s.

Corner geometry (corner_radius, planar_box.py): 0 is the sharp rigid box, the paper's
"theoretical solution" (Fig. 5(b)); dp/2 is the contact surface of the multi-sphere box at
particle spacing dp (corner discs of radius dp/2, centres dp/2 inside the nominal corners), which
tips about a corner that rolls and whose gravity lever arm is w/2 - dp/2 instead of w/2.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ode  # noqa: E402
import planar_box  # noqa: E402

GRAVITY = 9.81  # m/s^2
WIDTH = 0.1  # w, m (paper: a 0.1 x 1.0 m box)
HEIGHT = 1.0  # h, m
MASS = 200.0  # kg per metre (paper)
FRICTION = 0.6  # mu_s = mu_k at the floor (choice: the paper gives none; doc/validation.md)
# Force history at the centroid (choice: the paper gives none): 400 N, about twice the tipping
# force m g w / h = 196 N and a third of the sliding force mu m g = 1177 N, for 0.3 s, then off
# within 1 ms. The same rows are in xml_cases/BoxTopple2D/BoxTopple2D_Def.xml.
FORCE_TABLE = [(0.0, 400.0), (0.3, 400.0), (0.301, 0.0)]
T_END = 2.0  # s, the case's TimeMax: the landing is well before
DT = 1e-5  # s


def tipping_force(width=WIDTH, height=HEIGHT, mass=MASS, gravity=GRAVITY, corner_radius=0.0):
    """Smallest centroid force that tips the box about its front corner: F h/2 = m g w/2; with
    corners rounded to r the box rests on the disc's lowest point, w/2 - r from the centroid:
    F h/2 = m g (w/2 - r)."""
    return mass * gravity * (width - 2.0 * corner_radius) / height


def solve(width=WIDTH, height=HEIGHT, mass=MASS, mu=FRICTION, force_table=FORCE_TABLE,
          t_end=T_END, dt=DT, gravity=GRAVITY, start_angle_deg=0.0, corner_radius=0.0):
    """Returns (trajectory, log). trajectory.sample(t) -> cx, cz, vx, vz, roty (deg) of the
    centroid; log lists (time, event). start_angle_deg > 0 starts the box already tilted about
    its front corner, at rest (used by the tests). corner_radius: 0 for the sharp box, dp/2 for
    the multi-sphere box's contact surface (module docstring)."""
    box = planar_box.Box(width, height, mass, mu, gravity, corner_radius=corner_radius)
    force = planar_box.piecewise_linear(force_table)
    breakpoints = [r[0] for r in force_table]
    phi0 = math.radians(start_angle_deg)
    # The box stands on [0, w] x [0, h]: the front bottom corner (its rounding centre) at
    # (w - r, r) upright; tilted by phi0 it has rolled forward by r phi0.
    r = corner_radius
    dx, dz = box.offset("front_bottom", phi0)
    y0 = [width - r + r * phi0 - dx, r - dz, 0.0, 0.0, phi0, 0.0]
    t_rest = 0.0
    if start_angle_deg == 0.0:
        t_rest = _tipping_start(box, force_table, force, t_end)
        if t_rest is None:
            raise ValueError("the force never tips the box (F h/2 <= m g w/2 throughout)")
    stick = planar_box.Phase("stick", box, force, "front_bottom")
    if t_rest > 0.0:
        shifted = planar_box.Phase("stick", box, lambda t: force(t + t_rest), "front_bottom")
        traj, log = planar_box.simulate(box, y0, shifted, t_end - t_rest, dt,
                                        [b - t_rest for b in breakpoints])
        return _shift(traj, log, t_rest, y0), log
    return planar_box.simulate(box, y0, stick, t_end, dt, breakpoints)


def _tipping_start(box, table, force, t_end):
    """First time F(t) exceeds the tipping force (exact on the piecewise linear table). The box
    must tip before it can slide (F_tip < mu m g, i.e. mu > w/h) and must not be pushed
    backwards while at rest: neither motion is modelled."""
    f_tip = tipping_force(box.w, box.h, box.m, box.g, box.r)
    if f_tip >= box.mu * box.m * box.g:
        raise ValueError("mu <= w/h: the force slides the box before it tips (not modelled)")
    knots = [0.0] + [r[0] for r in table if 0.0 < r[0] < t_end] + [t_end]
    for t0, t1 in zip(knots[:-1], knots[1:]):
        f0, f1 = force(t0), force(t1)
        if f0 > f_tip:
            return t0
        if f1 > f_tip:  # crossing inside the interval, F linear there
            return t0 + (f_tip - f0) / (f1 - f0) * (t1 - t0)
        if min(f0, f1) < 0.0:
            raise ValueError("the force pushes the box backwards (not modelled)")
    return None


class _RestPhase:
    def __init__(self, t_end, y0):
        self.t_start, self.t_end, self.y0 = 0.0, t_end, y0

    def sample(self, t):
        import numpy as np
        row = [self.y0[0], self.y0[1], 0.0, 0.0, math.degrees(self.y0[4])]
        return np.tile(row, (len(np.atleast_1d(t)), 1))


class _ShiftedPhase:
    def __init__(self, phase, dt):
        self.phase, self.dt = phase, dt
        self.t_start, self.t_end = phase.t_start + dt, phase.t_end + dt

    def sample(self, t):
        return self.phase.sample(t - self.dt)


def _shift(traj, log, t_rest, y0):
    out = ode.Trajectory(traj.names)
    out.add("rest", _RestPhase(t_rest, y0))
    for label, phase in traj.phases:
        out.add(label, _ShiftedPhase(phase, t_rest))
    log[:] = [(0.0, "rest")] + [(t + t_rest, what) for t, what in log]
    return out


def landing_time(log):
    """Time of the landing event, or None."""
    for t, what in log:
        if what.startswith("landing"):
            return t
    return None


def main(argv=None):
    p = argparse.ArgumentParser(description="Theory of a 2D box toppled by a force on a rough "
                                "floor (paper Fig. 5); writes time,cx,cz,vx,vz,roty")
    p.add_argument("--out", required=True)
    p.add_argument("--dt", type=float, default=DT, help="RK4 step, s")
    p.add_argument("--dt-out", type=float, default=1e-3, help="output interval, s")
    p.add_argument("--mu", type=float, default=FRICTION)
    p.add_argument("--corner-radius", type=float, default=0.0,
                   help="corner rounding r, m: 0 (default) the sharp box, dp/2 the multi-sphere box")
    p.add_argument("--force-table", default=None,
                   help="t0:f0,t1:f1,... (N/m at the centroid, linear between rows) instead of the "
                   "case's rows; the same syntax as box_cases.py --force-table")
    a = p.parse_args(argv)
    try:
        table = planar_box.parse_force_table(a.force_table) if a.force_table else FORCE_TABLE
        traj, log = solve(mu=a.mu, dt=a.dt, corner_radius=a.corner_radius, force_table=table)
    except (ValueError, planar_box.UnmodelledMotion) as e:
        print("%s: error: %s" % (os.path.basename(__file__), e), file=sys.stderr)
        return 2
    t = ode.time_grid(traj.t_end, a.dt_out)
    ode.write_csv(a.out, traj.names, t, traj.sample(t))
    for time, what in log:
        print("t = %.9f s: %s" % (time, what))
    return 0


if __name__ == "__main__":
    sys.exit(main())
