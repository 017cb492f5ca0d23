"""Planar rigid box with corner contacts on a floor (z = 0) and a wall (x = 0): the common
mechanics of the theory references box_topple.py and box_wall.py.

State y = [cx, cz, vx, vz, phi, omega]: centroid, its velocity, the rotation phi about +y
(positive phi turns +z towards +x, as roty in the floating CSV) and its rate. A body point b
(body coordinates, centroid origin, axes x and z of the upright box) is at c + d with
d = R(phi) b = (b_x cos phi + b_z sin phi, -b_x sin phi + b_z cos phi); hence
d' = omega (d_z, -d_x) and d'' = alpha (d_z, -d_x) - omega^2 d. A force f at that point gives the
torque tau_y = d_z f_x - d_x f_z.

Corners may be rounded to a radius r (Box.corner_radius; 0: sharp): the contact surface of a
multi-sphere box, whose outer spheres are discs of radius dp/2 with centres dp/2 inside the
nominal box, is the nominal box with its corners rounded to r = dp/2. A rounded corner is then
a disc of radius r whose centre (the "corner" below, dp/2 inside the nominal corner) stays r
above the floor (r right of the wall); the contact point is r below (left of) it, so forces act
at p = d + (0, -r) on the floor and p = e + (-r, 0) on the wall, and a stuck corner rolls: its
centre moves by r dphi along the floor. With r = 0 every formula below is the sharp corner.

Contact phases (Coulomb friction with mu_s = mu_k = mu):
  * stick:  one corner on the floor, its contact point not moving (a rounded corner rolls);
            unknowns alpha, H (friction), N (normal);
  * slip:   one corner on the floor, sliding in direction s = +-1; H = -mu s N;
  * two:    one corner sliding on the floor (s_f) and one on the wall (s_w, vertical);
  * flight: no contact.
Each phase solves its constraint equations for the accelerations and contact forces, and checks
them with events: N >= 0, |H| <= mu N (stick), the slip velocity keeping its sign (slip), and the
first contact of another corner (landing), which ends the reference.
"""
import math

import ode

FLOOR, WALL = "floor", "wall"

# Corner names and body coordinates in units of (w/2, h/2); "front" is +x of the upright box.
CORNERS = {
    "front_bottom": (1.0, -1.0),
    "front_top": (1.0, 1.0),
    "back_top": (-1.0, 1.0),
    "back_bottom": (-1.0, -1.0),
}

# Relative size of a contact force below which a sign change is taken as rounding noise.
FORCE_NOISE = 1e-9


class UnmodelledMotion(RuntimeError):
    """The motion left the phases this reference models (e.g. the box re-hits the wall)."""


class Box:
    def __init__(self, width, height, mass, mu, gravity, inertia=None, corner_radius=0.0):
        self.w, self.h, self.m, self.mu, self.g = width, height, mass, mu, gravity
        # Uniform rectangle about its centroid (per metre in 2D): I = m (w^2 + h^2) / 12.
        self.inertia = inertia if inertia is not None else mass * (width**2 + height**2) / 12.0
        if not 0.0 <= corner_radius < 0.5 * min(width, height):
            raise ValueError("corner radius %g outside [0, min(w, h)/2)" % corner_radius)
        self.r = corner_radius

    def offset(self, corner, phi):
        """d = R(phi) b: centroid to the corner (to the centre of its rounding when r > 0)."""
        fx, fz = CORNERS[corner]
        bx, bz = (0.5 * self.w - self.r) * fx, (0.5 * self.h - self.r) * fz
        c, s = math.cos(phi), math.sin(phi)
        return bx * c + bz * s, -bx * s + bz * c

    def corner_state(self, corner, y):
        """Position and velocity of a corner (of the centre of its rounding when r > 0)."""
        dx, dz = self.offset(corner, y[4])
        om = y[5]
        return (y[0] + dx, y[1] + dz), (y[2] + om * dz, y[3] - om * dx)

    def contact_state(self, corner, y, surface):
        """Position of the corner's point nearest the floor (surface FLOOR) or the wall (WALL),
        and the velocity of the body point there (zero for a stuck, rolling corner)."""
        dx, dz = self.offset(corner, y[4])
        if surface == FLOOR:
            dz -= self.r
        else:
            dx -= self.r
        om = y[5]
        return (y[0] + dx, y[1] + dz), (y[2] + om * dz, y[3] - om * dx)

    def energy(self, y, t=None):
        """Kinetic + potential energy per metre, J/m."""
        return (0.5 * self.m * (y[2]**2 + y[3]**2) + 0.5 * self.inertia * y[5]**2 +
                self.m * self.g * y[1])


def _solve3(a, b):
    """Gaussian elimination with partial pivoting for a 3x3 system (pure Python: fast here)."""
    a = [row[:] + [b[i]] for i, row in enumerate(a)]
    for col in range(3):
        piv = max(range(col, 3), key=lambda r: abs(a[r][col]))
        a[col], a[piv] = a[piv], a[col]
        for r in range(col + 1, 3):
            f = a[r][col] / a[col][col]
            for k in range(col, 4):
                a[r][k] -= f * a[col][k]
    x = [0.0, 0.0, 0.0]
    for r in (2, 1, 0):
        x[r] = (a[r][3] - sum(a[r][k] * x[k] for k in range(r + 1, 3))) / a[r][r]
    return x


class Phase:
    """One contact configuration. accel(t, y) -> (ax, az, alpha, forces dict)."""

    def __init__(self, kind, box, force, floor_corner=None, slip_sign=0, wall_corner=None,
                 wall_sign=0):
        self.kind, self.box, self.force = kind, box, force
        self.floor_corner, self.s = floor_corner, slip_sign
        self.wall_corner, self.s_w = wall_corner, wall_sign

    def label(self):
        if self.kind == "stick":
            return "stick on %s" % self.floor_corner
        if self.kind == "slip":
            return "slip of %s (%+d)" % (self.floor_corner, self.s)
        if self.kind == "two":
            return "%s on floor (%+d), %s on wall (%+d)" % (self.floor_corner, self.s,
                                                            self.wall_corner, self.s_w)
        return "flight"

    def contact_corners(self):
        return [c for c in (self.floor_corner, self.wall_corner) if c is not None]

    def accel(self, t, y):
        b = self.box
        m, inertia, g, mu = b.m, b.inertia, b.g, b.mu
        fx_ext = self.force(t)
        om2 = y[5] * y[5]
        if self.kind == "flight":
            return fx_ext / m, -g, 0.0, {}
        dx, dz = b.offset(self.floor_corner, y[4])
        r = b.r
        if self.kind == "stick":
            # The corner centre C = c + d rolls: C'' = (r alpha, 0), with
            # d'' = alpha (d_z, -d_x) - omega^2 d, so a = ((r - d_z) alpha + omega^2 d_x,
            # d_x alpha + omega^2 d_z); with m a = (F + H, N - m g) and
            # I alpha = (d_z - r) H - d_x N (forces at p = d + (0, -r)):
            # alpha (I + m ((r - d_z)^2 + d_x^2)) = (r - d_z) F - m g d_x - m r d_x omega^2.
            # r = 0: the sharp corner, a = -alpha (d_z, -d_x) + omega^2 d.
            lever = r - dz
            alpha = (lever * fx_ext - m * g * dx - m * r * dx * om2) / (
                inertia + m * (lever * lever + dx * dx))
            ax = lever * alpha + om2 * dx
            az = alpha * dx + om2 * dz
            return ax, az, alpha, {"H": m * ax - fx_ext, "N": m * az + m * g}
        if self.kind == "slip":
            # Corner centre stays at z = r: a_z = alpha d_x + omega^2 d_z, N = m (g + a_z),
            # H = -mu s N, I alpha = (d_z - r) H - d_x N = N k with k = -(mu s (d_z - r) + d_x).
            k = -(mu * self.s * (dz - r) + dx)
            alpha = m * (g + om2 * dz) * k / (inertia - m * dx * k)
            az = alpha * dx + om2 * dz
            n = m * (g + az)
            h = -mu * self.s * n
            return (fx_ext + h) / m, az, alpha, {"H": h, "N": n}
        # Two contacts: floor corner (z'' = 0) sliding s, wall corner (x'' = 0) sliding s_w.
        ex, ez = b.offset(self.wall_corner, y[4])
        # Unknowns (alpha, N_f, N_w); a_x = -alpha e_z + omega^2 e_x, a_z = alpha d_x + omega^2 d_z.
        # m a_x = F + N_w - mu s N_f;  m a_z = N_f - mu s_w N_w - m g;
        # I alpha = (d_z - r) (-mu s N_f) - d_x N_f + e_z N_w - (e_x - r) (-mu s_w N_w)
        # (floor force at d + (0, -r), wall force at e + (-r, 0)).
        a = [[-m * ez, mu * self.s, -1.0],
             [m * dx, -1.0, mu * self.s_w],
             [inertia, mu * self.s * (dz - r) + dx, -(ez + mu * self.s_w * (ex - r))]]
        rhs = [fx_ext - m * om2 * ex, -m * g - m * om2 * dz, 0.0]
        alpha, nf, nw = _solve3(a, rhs)
        ax = -alpha * ez + om2 * ex
        az = alpha * dx + om2 * dz
        return ax, az, alpha, {"N": nf, "H": -mu * self.s * nf, "N_wall": nw,
                               "H_wall": -mu * self.s_w * nw}

    def rhs(self, t, y):
        ax, az, alpha, _ = self.accel(t, y)
        return [y[2], y[3], ax, az, y[5], alpha]


class BoxPhaseSegment:
    """A phase's RK4 samples, sampled as cx, cz, vx, vz, roty (degrees)."""

    def __init__(self, segment):
        self.segment = segment
        self.t_start, self.t_end = segment.t_start, segment.t_end

    def sample(self, t):
        s = self.segment.sample(t)
        out = s[:, [0, 1, 2, 3, 4]].copy()
        out[:, 4] = s[:, 4] * 180.0 / math.pi
        return out


def simulate(box, y0, phase, t_end, dt, breakpoints=(), wall=False, stop_on_omega_zero=False):
    """Runs the phase machine from (t = 0, y0) in `phase` until the landing (first contact of a
    corner that was not in contact) or t_end. Integration steps end on the force table's
    breakpoints (its kinks). Returns (trajectory, log) where log lists (time, what happened)."""
    traj = ode.Trajectory(["cx", "cz", "vx", "vz", "roty"])
    log = [(0.0, "start: " + phase.label())]
    t, y = 0.0, list(y0)
    stops = sorted(b for b in breakpoints if 0.0 < b < t_end) + [t_end]
    force_scale = box.m * box.g

    while t < t_end:
        phase, t, y = _enter(box, phase, t, y, log)
        events = _events(box, phase, wall, force_scale, stop_on_omega_zero)
        t_stop = next(s for s in stops if s > t + 1e-15)
        seg, name, t, y = ode.integrate(phase.rhs, t, y, dt, t_stop, events)
        traj.add(phase.label(), BoxPhaseSegment(seg))
        if name is None:
            continue
        log.append((t, name))
        if name.startswith("landing") or name == "omega_zero":
            break
        if name == "wall_contact":
            raise UnmodelledMotion("t = %.6f s: a corner reaches the wall" % t)
        if name == "lift_off":
            phase = Phase("flight", box, phase.force)
        elif name == "cone":  # static friction exceeded: slip against the needed friction
            h = phase.accel(t, y)[3]["H"]
            phase = Phase("slip", box, phase.force, phase.floor_corner, -1 if h > 0 else 1)
        elif name == "slip_stops":
            phase = Phase("stick", box, phase.force, phase.floor_corner)
        elif name == "wall_separation":
            vx = box.contact_state(phase.floor_corner, y, FLOOR)[1][0]
            phase = Phase("slip", box, phase.force, phase.floor_corner, 1 if vx >= 0 else -1)
        elif name in ("floor_separation", "wall_slip_reverses"):
            raise UnmodelledMotion("t = %.6f s: %s in the two-contact phase" % (t, name))
    return traj, log


def _enter(box, phase, t, y, log):
    """Checks a phase on entry (a stick that cannot hold becomes a slip) and returns it."""
    if phase.kind == "stick":
        f = phase.accel(t, y)[3]
        if abs(f["H"]) > box.mu * f["N"]:
            phase = Phase("slip", box, phase.force, phase.floor_corner, -1 if f["H"] > 0 else 1)
            log.append((t, "static friction cannot hold: " + phase.label()))
    return phase, t, y


def _events(box, phase, wall, force_scale, stop_on_omega_zero):
    events = []
    touching = set(phase.contact_corners())
    free = [c for c in CORNERS if c not in touching]

    def lowest_free_corner(t, y):
        return min(box.contact_state(c, y, FLOOR)[0][1] for c in free)

    events.append(ode.Event("landing", lowest_free_corner, -1))
    if wall:
        wall_free = [c for c in CORNERS if c != phase.wall_corner]

        def leftmost(t, y):
            return min(box.contact_state(c, y, WALL)[0][0] for c in wall_free)

        events.append(ode.Event("wall_contact", leftmost, -1))
    noise = FORCE_NOISE * force_scale
    if phase.kind in ("stick", "slip", "two"):
        events.append(ode.Event("lift_off" if phase.kind != "two" else "floor_separation",
                                lambda t, y: phase.accel(t, y)[3]["N"] + noise, -1))
    if phase.kind == "stick":
        events.append(ode.Event(
            "cone", lambda t, y: _cone_excess(box, phase, t, y) - noise, +1))
    if phase.kind == "slip":
        corner, s = phase.floor_corner, phase.s
        events.append(ode.Event(
            "slip_stops", lambda t, y: s * box.contact_state(corner, y, FLOOR)[1][0], -1))
    if phase.kind == "two":
        events.append(ode.Event("wall_separation",
                                lambda t, y: phase.accel(t, y)[3]["N_wall"], -1))
        wc, sw = phase.wall_corner, phase.s_w
        events.append(ode.Event("wall_slip_reverses",
                                lambda t, y: sw * box.contact_state(wc, y, WALL)[1][1], -1))
    if stop_on_omega_zero:
        events.append(ode.Event("omega_zero", lambda t, y: y[5], 0))
    return events


def _cone_excess(box, phase, t, y):
    f = phase.accel(t, y)[3]
    return abs(f["H"]) - box.mu * f["N"]


def parse_force_table(text):
    """Rows (time, value) from "t0:f0,t1:f1,..." (the --force-table option of box_cases.py and
    box_topple.py)."""
    rows = []
    for item in text.split(","):
        t, sep, f = item.partition(":")
        if not sep:
            raise ValueError("force rows are TIME:FORCE, got '%s'" % item)
        rows.append((float(t), float(f)))
    return rows


def piecewise_linear(table):
    """F(t) from rows (time, value): linear between rows, constant outside (the <linearforce>
    rule of doc/user-guide.md)."""
    times = [r[0] for r in table]
    values = [r[1] for r in table]

    def f(t):
        if t <= times[0]:
            return values[0]
        for i in range(1, len(times)):
            if t <= times[i]:
                s = (t - times[i - 1]) / (times[i] - times[i - 1])
                return values[i - 1] + s * (values[i] - values[i - 1])
        return values[-1]

    return f
