#!/usr/bin/python3
"""Theory reference for paper Fig. 4: a frictionless disc (radius r) bouncing and sliding inside
a circular bowl (radius R, centre at the origin, lower half), released at rest.

Event-driven model of the disc centre c, which moves on or inside the circle of radius
rho = R - r (the contact surfaces are the bowl circle R and the disc circle r):
  * flight: c(t) = c0 + v0 t + g t^2 / 2 (exact) until |c| = rho; the first root of the quartic
    |c(t)|^2 - rho^2 is taken from numpy.roots and polished by bisection to 1e-12 s;
  * impact: with n = c/|c| and v_n = v.n > 0, v+ = v - (1 + e) v_n n (normal part reversed and
    scaled by e, tangential part kept: smooth contact, no spin coupling); the kinetic energy
    after is the energy before minus (1 - e^2) m v_n^2 / 2;
  * accumulation of bounces: when the rebound speed e v_n falls below `slide_speed` (or the
    flight would be shorter than `min_flight_time`), the normal velocity is dropped and the disc
    slides along the circle: theta'' = -(g/rho) sin(theta), theta measured from the downward
    vertical, with the normal force N = m (rho theta'^2 + g cos(theta)); the disc leaves the
    surface (a new flight) if N would become negative.
Everything is per metre of width (2D) and the motion lies in the x-z plane.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ode  # noqa: E402

GRAVITY = 9.81  # m/s^2, as the case's <gravity z="-9.81"/>

# Paper Fig. 4 / xml_cases/BallBowl2D.
BALL_RADIUS = 0.1  # r, m
BALL_MASS = 62.83  # kg per metre
BOWL_RADIUS = 2.0  # R, m
RESTITUTION = 0.7  # e
T_END = 1.8  # s, the interval of Fig. 4(b)

SLIDE_SPEED = 1e-3  # m/s: rebound normal speed below which bouncing has accumulated into sliding
MIN_FLIGHT_TIME = 1e-7  # s: a flight shorter than this also counts as accumulated
SLIDE_DT = 1e-5  # s, RK4 step of the sliding phase
MAX_IMPACTS = 100000  # guards against a model error; the physical sequence accumulates far earlier


def initial_centre(bowl_radius=BOWL_RADIUS):
    """Paper: (x0, z0) = (-sqrt(2) R / 2, R/4 - 3 sqrt(2) R / 8)."""
    root2 = math.sqrt(2.0)
    return (-root2 * bowl_radius / 2.0, bowl_radius / 4.0 - 3.0 * root2 * bowl_radius / 8.0)


class FlightPhase:
    """Ballistic flight (exact) between t_start and t_end."""

    def __init__(self, t_start, t_end, c0, v0, g):
        self.t_start, self.t_end = t_start, t_end
        self.c0, self.v0, self.g = np.array(c0), np.array(v0), np.array(g)

    def sample(self, t):
        tau = (np.atleast_1d(t) - self.t_start)[:, None]
        pos = self.c0 + self.v0 * tau + 0.5 * self.g * tau**2
        vel = self.v0 + self.g * tau
        return np.hstack([pos, vel])

    def state(self, t):
        s = self.sample(np.array([t]))[0]
        return s[:2], s[2:]


class SlidePhase:
    """Sliding on the circle rho, integrated in theta; sampled as x, z, vx, vz."""

    def __init__(self, segment, rho):
        self.segment, self.rho = segment, rho
        self.t_start, self.t_end = segment.t_start, segment.t_end

    def sample(self, t):
        th, om = self.segment.sample(t).T
        r = self.rho
        return np.column_stack([r * np.sin(th), -r * np.cos(th), r * om * np.cos(th),
                                r * om * np.sin(th)])


def first_contact_time(c0, v0, g, rho, t_max, tol=ode.DEFAULT_EVENT_TOL_S):
    """First tau in (0, t_max] where |c0 + v0 tau + g tau^2/2| reaches rho from inside, or None.

    q(tau) = |c|^2 - rho^2 = a4 tau^4 + a3 tau^3 + a2 tau^2 + a1 tau + a0."""
    c0, v0, g = np.asarray(c0), np.asarray(v0), np.asarray(g)
    a4 = 0.25 * g.dot(g)
    a3 = v0.dot(g)
    a2 = v0.dot(v0) + c0.dot(g)
    a1 = 2.0 * c0.dot(v0)
    a0 = c0.dot(c0) - rho * rho

    def q(tau):
        return (((a4 * tau + a3) * tau + a2) * tau + a1) * tau + a0

    on_wall = abs(a0) <= 1e-12 * rho * rho
    coeffs = [a4, a3, a2, a1] if on_wall else [a4, a3, a2, a1, a0]
    roots = np.roots(coeffs)
    candidates = sorted(z.real for z in roots
                        if abs(z.imag) <= 1e-7 * max(1.0, abs(z.real)) and z.real > 0.0)
    for tau in candidates:
        if tau > t_max * (1.0 + 1e-9):
            break
        lo, hi = tau * (1.0 - 1e-6), tau * (1.0 + 1e-6)
        if on_wall:
            lo = max(lo, 0.5 * tau)
        if not (q(lo) < 0.0 <= q(hi)):
            continue  # a tangency or a root where the disc leaves the circle
        while hi - lo > tol:
            mid = 0.5 * (lo + hi)
            if q(mid) < 0.0:
                lo = mid
            else:
                hi = mid
        return hi
    return None


def solve(ball_radius=BALL_RADIUS, bowl_radius=BOWL_RADIUS, restitution=RESTITUTION,
          t_end=T_END, start=None, gravity=GRAVITY, slide_speed=SLIDE_SPEED,
          min_flight_time=MIN_FLIGHT_TIME, slide_dt=SLIDE_DT):
    """Returns (trajectory, impacts). trajectory.sample(t) -> columns cx, cz, vx, vz; impacts is
    a list of dicts (time, position, normal_speed_before, tangential_speed, energy_before,
    energy_after) with energies per unit mass (J/kg): kinetic + potential g z."""
    rho = bowl_radius - ball_radius
    g = np.array([0.0, -gravity])
    c = np.array(start if start is not None else initial_centre(bowl_radius), dtype=float)
    v = np.zeros(2)
    if c.dot(c) >= rho * rho:
        raise ValueError("the disc must start inside the bowl (|c| < R - r)")
    traj = ode.Trajectory(["cx", "cz", "vx", "vz"])
    impacts = []
    t = 0.0
    mode = "flight"
    theta = omega = 0.0

    def energy(pos, vel):
        return 0.5 * vel.dot(vel) + gravity * pos[1]

    while t < t_end:
        if len(impacts) > MAX_IMPACTS:
            raise RuntimeError("too many impacts: the accumulation criterion did not trigger")
        if mode == "flight":
            tau = first_contact_time(c, v, g, rho, t_end - t)
            if tau is not None and tau < min_flight_time and impacts:
                mode = "slide_entry"
            else:
                t_hit = t_end if tau is None else t + tau
                phase = FlightPhase(t, t_hit, c, v, g)
                traj.add("flight", phase)
                if tau is None:
                    break
                c_hit, v_hit = phase.state(t_hit)
                n = c_hit / np.linalg.norm(c_hit)
                c_hit = rho * n  # on the circle to rounding: the next flight starts on the wall
                vn = v_hit.dot(n)
                e_before = energy(c_hit, v_hit)
                v_after = v_hit - (1.0 + restitution) * vn * n
                impacts.append({
                    "time": t_hit, "position": c_hit.copy(), "normal_speed_before": vn,
                    "tangential_speed": float(np.linalg.norm(v_hit - vn * n)),
                    "energy_before": e_before, "energy_after": energy(c_hit, v_after)})
                t, c, v = t_hit, c_hit, v_after
                if restitution * vn < slide_speed:
                    mode = "slide_entry"
                continue
        if mode == "slide_entry":
            # Drop the remaining normal velocity: the bounces have accumulated.
            n = c / np.linalg.norm(c)
            c = rho * n
            v = v - v.dot(n) * n
            theta = math.atan2(c[0], -c[1])
            omega = (v[0] * math.cos(theta) + v[1] * math.sin(theta)) / rho
            mode = "slide"
        if mode == "slide":
            def rhs(_t, y):
                return [y[1], -(gravity / rho) * math.sin(y[0])]

            def normal_force_per_mass(_t, y):
                return rho * y[1] ** 2 + gravity * math.cos(y[0])

            seg, event, t_stop, y = ode.integrate(
                rhs, t, [theta, omega], slide_dt, t_end,
                [ode.Event("lift_off", normal_force_per_mass, -1)])
            traj.add("slide", SlidePhase(seg, rho))
            if event is None:
                break
            theta, omega = y
            c = rho * np.array([math.sin(theta), -math.cos(theta)])
            v = rho * omega * np.array([math.cos(theta), math.sin(theta)])
            t = t_stop
            mode = "flight"
    return traj, impacts


def main(argv=None):
    p = argparse.ArgumentParser(description="Theory trajectory of a smooth ball in a circular "
                                "bowl (paper Fig. 4); writes time,cx,cz,vx,vz")
    p.add_argument("--out", required=True, help="CSV file to write")
    p.add_argument("--t-end", type=float, default=T_END)
    p.add_argument("--dt-out", type=float, default=1e-3, help="output interval, s")
    p.add_argument("--ball-radius", type=float, default=BALL_RADIUS)
    p.add_argument("--bowl-radius", type=float, default=BOWL_RADIUS)
    p.add_argument("--restitution", type=float, default=RESTITUTION)
    a = p.parse_args(argv)
    traj, impacts = solve(a.ball_radius, a.bowl_radius, a.restitution, a.t_end)
    t = ode.time_grid(a.t_end, a.dt_out)
    ode.write_csv(a.out, traj.names, t, traj.sample(t))
    for imp in impacts[:10]:
        print("impact t=%.9f s  v_n=%.6f m/s  v_t=%.6f m/s" %
              (imp["time"], imp["normal_speed_before"], imp["tangential_speed"]))
    print("%d impacts; phases: %s" % (len(impacts), ", ".join(
        "%s %.6f-%.6f" % p for p in traj.phase_times()[:12])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
