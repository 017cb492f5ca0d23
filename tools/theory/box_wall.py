#!/usr/bin/python3
"""Theory reference for paper Fig. 5, second box: a uniform 2D box (w x h, mass m per metre)
leaning against a vertical wall (x = 0) on a floor (z = 0), released at rest under gravity: the
falling ladder with a thick box.

The box stands on the +x side of the wall, turned by theta0 from the vertical towards the wall
(roty = -theta0): its back bottom corner (the one nearest the wall, at (h sin theta0, 0)) is on
the floor and its back top corner is on the wall at (0, h cos theta0). Phases (planar_box.py):
  * two contacts, 1 DOF: the floor corner slides away from the wall, the wall corner slides
    down; Coulomb friction mu at both; the normal forces come from the two constraint
    equations and are checked >= 0 at every step;
  * wall separation when the wall's normal force reaches 0; then one contact: the floor corner
    slides on the floor (stick / reversal / lift-off handled);
  * landing: the first contact of another corner (the box lying on its former wall face).
Released from rest, the box moves only if the full friction cannot hold it (checked).

Corner geometry (corner_radius, planar_box.py): 0 is the sharp rigid box, the paper's
"theoretical solution"; dp/2 is the contact surface of the multi-sphere box at spacing dp (corner
discs of radius dp/2 touching floor and wall).
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ode  # noqa: E402
import planar_box  # noqa: E402

GRAVITY = 9.81  # m/s^2
WIDTH = 0.1  # w, m
HEIGHT = 1.0  # h, m
MASS = 200.0  # kg per metre
FRICTION = 0.1  # mu at floor and wall (choice, doc/validation.md): 57 % of the frictionless
# start acceleration; static friction would hold the box from mu = 0.22 at 30 deg
THETA0_DEG = 30.0  # initial angle from the vertical (choice)
T_END = 2.0  # s
DT = 1e-5  # s

FLOOR_CORNER, WALL_CORNER = "back_bottom", "back_top"


def initial_state(theta0_deg=THETA0_DEG, width=WIDTH, height=HEIGHT, corner_radius=0.0):
    """Centroid at rest with the floor corner on z = 0 and the wall corner on x = 0:
    c = (h/2 sin theta0 + w/2 cos theta0, h/2 cos theta0 + w/2 sin theta0) for sharp corners.
    Rounded to r, a corner disc's centre sits at (r, +-r) from the nominal corner in the box
    frame, so at the sharp position its lowest (leftmost) point is (cos theta0 + sin theta0 - 1) r
    above the floor (right of the wall): the box is moved by that much down and left."""
    th = math.radians(theta0_deg)
    shift = (math.cos(th) + math.sin(th) - 1.0) * corner_radius
    return [0.5 * height * math.sin(th) + 0.5 * width * math.cos(th) - shift,
            0.5 * height * math.cos(th) + 0.5 * width * math.sin(th) - shift, 0.0, 0.0, -th, 0.0]


def solve(width=WIDTH, height=HEIGHT, mass=MASS, mu=FRICTION, theta0_deg=THETA0_DEG,
          t_end=T_END, dt=DT, gravity=GRAVITY, corner_radius=0.0):
    """Returns (trajectory, log): trajectory.sample(t) -> cx, cz, vx, vz, roty (deg).
    corner_radius: 0 for the sharp box, dp/2 for the multi-sphere box (module docstring)."""
    box = planar_box.Box(width, height, mass, mu, gravity, corner_radius=corner_radius)
    y0 = initial_state(theta0_deg, width, height, corner_radius)
    phase = planar_box.Phase("two", box, lambda t: 0.0, FLOOR_CORNER, +1, WALL_CORNER, -1)
    # Leaving rest needs the box to turn away from the wall (omega = -theta' < 0) even against
    # the full friction; otherwise static friction holds it.
    if phase.accel(0.0, y0)[2] >= 0.0:
        raise ValueError("the box stays at rest: friction mu = %g holds it at %g deg" %
                         (mu, theta0_deg))
    return planar_box.simulate(box, y0, phase, t_end, dt, wall=True)


def separation_time(log):
    for t, what in log:
        if what == "wall_separation":
            return t
    return None


def landing_time(log):
    for t, what in log:
        if what.startswith("landing"):
            return t
    return None


def thin_ladder_separation_angle(theta0_deg):
    """Frictionless thin ladder released from rest at theta0 from the vertical: energy gives
    theta'^2 = (3 g / L)(cos theta0 - cos theta) and the wall force, m times the horizontal
    centroid acceleration d2/dt2 (L/2 sin theta), vanishes when cos theta = (2/3) cos theta0."""
    return math.degrees(math.acos(2.0 / 3.0 * math.cos(math.radians(theta0_deg))))


def main(argv=None):
    p = argparse.ArgumentParser(description="Theory of a 2D box leaning on a wall, falling "
                                "(paper Fig. 5); writes time,cx,cz,vx,vz,roty")
    p.add_argument("--out", required=True)
    p.add_argument("--dt", type=float, default=DT, help="RK4 step, s")
    p.add_argument("--dt-out", type=float, default=1e-3, help="output interval, s")
    p.add_argument("--mu", type=float, default=FRICTION)
    p.add_argument("--theta0", type=float, default=THETA0_DEG, help="degrees from vertical")
    p.add_argument("--corner-radius", type=float, default=0.0,
                   help="corner rounding r, m: 0 (default) the sharp box, dp/2 the multi-sphere box")
    a = p.parse_args(argv)
    try:
        traj, log = solve(mu=a.mu, theta0_deg=a.theta0, dt=a.dt, corner_radius=a.corner_radius)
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
