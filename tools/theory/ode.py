"""Small ODE toolkit for the theory references: fixed-step classic RK4 with event location by
bisection, and piecewise trajectories sampled by cubic Hermite interpolation.

No scipy on purpose (Debian /usr/bin/python3 with numpy only). The step map of RK4 is a smooth
function of the step length, so an event inside a step is located by bisecting the length of a
single RK4 step taken from the last accepted state: the located time is the root of the event
function along the numerical solution, to `event_tol` seconds.
"""
import math

import numpy as np

DEFAULT_EVENT_TOL_S = 1e-12  # event times to 1e-12 s (brief: "converged event location")


def rk4_step(f, t, y, h, k1=None):
    """One classic fourth-order Runge-Kutta step of y' = f(t, y); y is a list of floats."""
    if k1 is None:
        k1 = f(t, y)
    n = len(y)
    y2 = [y[i] + 0.5 * h * k1[i] for i in range(n)]
    k2 = f(t + 0.5 * h, y2)
    y3 = [y[i] + 0.5 * h * k2[i] for i in range(n)]
    k3 = f(t + 0.5 * h, y3)
    y4 = [y[i] + h * k3[i] for i in range(n)]
    k4 = f(t + h, y4)
    return [y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) for i in range(n)]


class Event:
    """g(t, y) crossing zero. direction +1: from negative to >= 0; -1: from positive to <= 0;
    0: either way. The state where the integration starts never triggers it."""

    def __init__(self, name, g, direction=0):
        self.name = name
        self.g = g
        self.direction = direction

    def crossed(self, g_old, g_new):
        if self.direction >= 0 and g_old < 0.0 <= g_new:
            return True
        if self.direction <= 0 and g_old > 0.0 >= g_new:
            return True
        return False


class Segment:
    """Samples of one smooth phase: times, states and their derivatives (for Hermite cubics)."""

    def __init__(self, ts, ys, dys):
        self.ts = np.asarray(ts, dtype=float)
        self.ys = np.asarray(ys, dtype=float)
        self.dys = np.asarray(dys, dtype=float)

    @property
    def t_start(self):
        return float(self.ts[0])

    @property
    def t_end(self):
        return float(self.ts[-1])

    def sample(self, t):
        """States at times t (array, inside [t_start, t_end]) by cubic Hermite interpolation:
        O(dt^4), the same order as RK4 itself."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        if len(self.ts) == 1:
            return np.repeat(self.ys[:1], len(t), axis=0)
        i = np.clip(np.searchsorted(self.ts, t, side="right") - 1, 0, len(self.ts) - 2)
        t0, t1 = self.ts[i], self.ts[i + 1]
        h = (t1 - t0)[:, None]
        s = ((t - t0) / (t1 - t0))[:, None]
        h00 = 2 * s**3 - 3 * s**2 + 1
        h10 = s**3 - 2 * s**2 + s
        h01 = -2 * s**3 + 3 * s**2
        h11 = s**3 - s**2
        return (h00 * self.ys[i] + h10 * h * self.dys[i] + h01 * self.ys[i + 1] +
                h11 * h * self.dys[i + 1])


def integrate(f, t0, y0, dt, t_end, events=(), event_tol=DEFAULT_EVENT_TOL_S):
    """RK4 with fixed step dt from (t0, y0) until t_end or the first event.

    Returns (segment, event_name or None, t_final, y_final). The final step is shortened to end
    exactly at t_end or at the located event time.
    """
    t = float(t0)
    y = [float(v) for v in y0]
    k = f(t, y)
    ts, ys, dys = [t], [list(y)], [list(k)]
    g_old = [ev.g(t, y) for ev in events]
    while t < t_end:
        h = min(dt, t_end - t)
        if h <= 0.0:
            break
        y_new = rk4_step(f, t, y, h, k)
        g_new = [ev.g(t + h, y_new) for ev in events]
        hits = [i for i, ev in enumerate(events) if ev.crossed(g_old[i], g_new[i])]
        if hits:
            # Earliest event inside the step: bisect on the length of the single step.
            best_h, best_i, best_y = None, None, None
            for i in hits:
                lo, hi = 0.0, h
                while hi - lo > event_tol:
                    mid = 0.5 * (lo + hi)
                    if events[i].crossed(g_old[i], events[i].g(t + mid, rk4_step(f, t, y, mid, k))):
                        hi = mid
                    else:
                        lo = mid
                if best_h is None or hi < best_h:
                    best_h, best_i = hi, i
            best_y = rk4_step(f, t, y, best_h, k)
            t_ev = t + best_h
            ts.append(t_ev)
            ys.append(best_y)
            dys.append(f(t_ev, best_y))
            return Segment(ts, ys, dys), events[best_i].name, t_ev, best_y
        t += h
        if t_end - t < 1e-15:  # guards against a last step of rounding size
            t = t_end
        y = y_new
        k = f(t, y)
        g_old = g_new
        ts.append(t)
        ys.append(list(y))
        dys.append(list(k))
    return Segment(ts, ys, dys), None, t, y


class Trajectory:
    """Phases one after the other. Each phase has sample(t) -> (n, d) states and t_start/t_end;
    `names` labels the columns of the sampled output."""

    def __init__(self, names):
        self.names = list(names)
        self.phases = []  # (label, phase)

    def add(self, label, phase):
        self.phases.append((label, phase))

    @property
    def t_end(self):
        return self.phases[-1][1].t_end

    def sample(self, t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        out = np.full((len(t), len(self.names)), np.nan)
        for idx, (_, phase) in enumerate(self.phases):
            last = idx == len(self.phases) - 1
            mask = (t >= phase.t_start) & ((t < phase.t_end) | (last & (t <= phase.t_end)))
            if np.any(mask):
                out[mask] = phase.sample(t[mask])
        return out

    def phase_times(self):
        return [(label, phase.t_start, phase.t_end) for label, phase in self.phases]


def time_grid(t_end, dt_out):
    """0, dt_out, ... up to t_end inclusive (t_end appended when not a multiple)."""
    n = int(math.floor(t_end / dt_out + 1e-9))
    grid = np.arange(n + 1) * dt_out
    if t_end - grid[-1] > 1e-12:
        grid = np.append(grid, t_end)
    return grid


def write_csv(path, names, t, values):
    """CSV with header time,<names>; 12 significant digits."""
    with open(path, "w") as f:
        f.write(",".join(["time"] + list(names)) + "\n")
        for ti, row in zip(t, values):
            f.write(",".join(["%.12g" % ti] + ["%.12g" % v for v in row]) + "\n")
