"""compare_dem.py and speed_error.py on synthetic runs made from the theory (no solver needed)."""
import contextlib
import io
import json
import os
import tempfile
import unittest

import numpy as np

import _paths  # noqa: F401
import compare_dem as cd
import speed_error as se

FLOATING_HEADER = ("time,cx,cy,cz,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz,rotx,roty,rotz,fluid_fx,fluid_fy,"
                   "fluid_fz,fluid_tx,fluid_ty,fluid_tz,normal_fx,normal_fy,normal_fz,normal_tx,"
                   "normal_ty,normal_tz,friction_fx,friction_fy,friction_fz,friction_tx,"
                   "friction_ty,friction_tz,contacts,static_contacts")
THEORY_DT = 1e-4  # s: fast and converged for these checks


def write_run(folder, th, mk=1, shift=(0.0, 0.0, 0.0, 0.0), every=1, until=None,
              wall_time=1.0, exit_status=None):
    """A blocksph-like output folder: floatings/Floating_mk<mk>.csv with the solver's header
    (theory + shift in cx, cz, vx, vz) and Run.csv."""
    os.makedirs(os.path.join(folder, "floatings"), exist_ok=True)
    names = FLOATING_HEADER.split(",")
    keep = np.arange(0, len(th["time"]), every)
    if until is not None:
        keep = keep[th["time"][keep] <= until]
    table = np.zeros((len(keep), len(names)))
    table[:, 0] = th["time"][keep]
    for k, name in enumerate(("cx", "cz", "vx", "vz")):
        table[:, names.index(name)] = th[name][keep] + shift[k]
    if "roty" in th:  # the solver's rotation is counted from the start
        table[:, names.index("roty")] = th["roty"][keep] - th["roty"][0]
    np.savetxt(os.path.join(folder, "floatings", "Floating_mk%d.csv" % mk), table,
               delimiter=",", header=FLOATING_HEADER, comments="", fmt="%.12g")
    with open(os.path.join(folder, "Run.csv"), "w") as f:
        if exit_status is None:
            f.write("case,model,particles,bodies,steps,physical_time_s,wall_time_s\n")
            f.write("X,modified,1630,1,12345,2.0,%g\n" % wall_time)
        else:
            f.write("case,model,particles,bodies,steps,physical_time_s,wall_time_s,exit_status\n")
            f.write("X,modified,1630,1,12345,2.0,%g,%s\n" % (wall_time, exit_status))


class CompareDemTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.th = {c: cd.theory(c, THEORY_DT) for c in cd.CASES}
        cls.tmp = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def folder(self, name):
        return os.path.join(self.tmp.name, name)

    def test_exact_copy_has_zero_error(self):
        for case in cd.CASES:
            write_run(self.folder(case + "_exact"), self.th[case])
            r = cd.compare(case, {"modified": self.folder(case + "_exact")}, self.th[case])
            self.assertAlmostEqual(r["runs"]["modified"]["error_percent"], 0.0, delta=1e-8)
            self.assertAlmostEqual(r["runs"]["modified"]["coverage"], 1.0)

    def test_shifted_ball_gives_the_shift_in_percent_of_r(self):
        th = self.th["BallBowl2D"]
        write_run(self.folder("ball_shift"), th, shift=(0.03, -0.04, 0.0, 0.0))
        r = cd.compare("BallBowl2D", {"original": self.folder("ball_shift")}, th)
        self.assertAlmostEqual(r["runs"]["original"]["error_percent"], 100 * 0.05 / 2.0,
                               delta=1e-9)
        self.assertIn("% of R", r["metric"])

    def test_shifted_box_velocity_gives_the_shift_in_percent_of_peak(self):
        for case in ("BoxTopple2D", "BoxWall2D"):
            th = self.th[case]
            inside = th["time"] <= th["t_compare"]
            peak = np.max(np.hypot(th["vx"][inside], th["vz"][inside]))
            write_run(self.folder(case + "_shift"), th, shift=(0.0, 0.0, 0.06, 0.08))
            r = cd.compare(case, {"modified": self.folder(case + "_shift")}, th)
            self.assertAlmostEqual(r["runs"]["modified"]["error_percent"], 100 * 0.1 / peak,
                                   delta=1e-9)

    def test_coarser_output_and_early_end(self):
        th = self.th["BallBowl2D"]
        # Sampled every 5 ms, linear interpolation: small but non-zero error.
        write_run(self.folder("ball_coarse"), th, every=5)
        r = cd.compare("BallBowl2D", {"m": self.folder("ball_coarse")}, th)
        self.assertGreater(r["runs"]["m"]["error_percent"], 0.0)
        self.assertLess(r["runs"]["m"]["error_percent"], 0.1)
        write_run(self.folder("ball_half"), th, until=0.9)
        r = cd.compare("BallBowl2D", {"m": self.folder("ball_half")}, th)
        self.assertAlmostEqual(r["runs"]["m"]["coverage"], 901 / 1801, delta=1e-12)

    def landed_run(self, case, lead, rattle_at=None):
        """The theory copied up to lead seconds before its landing, where the box lands: its
        velocity drops to zero within one 1 ms row and it lies at the landing rotation; with
        rattle_at, a velocity spike of 0.5 m/s over one row at that time as well."""
        th = self.th[case]
        run = {k: np.array(th[k]) for k in ("time", "cx", "cz", "vx", "vz", "roty")}
        landed = run["time"] > th["t_landing"] - lead
        for k in ("vx", "vz"):
            run[k][landed] = 0.0
        run["roty"][landed] = th["roty"][-1]
        if rattle_at is not None:
            i = int(np.searchsorted(run["time"], rattle_at))
            run["vx"][i] += 0.5
        return run

    def test_box_compared_to_the_first_landing_and_landing_time_reported(self):
        for case in ("BoxTopple2D", "BoxWall2D"):
            th = self.th[case]
            early = self.landed_run(case, lead=0.005)
            r = cd.case_error(case, early, th)
            # Up to its landing the run is the theory: no velocity error, landing 5 ms early
            # (to one 1 ms row of the theory grid: the landing is the last row before the jump).
            self.assertAlmostEqual(r["error_percent"], 0.0, delta=1e-9)
            self.assertTrue(-6.0 - 1e-9 <= r["landing_error_ms"] <= -5.0, r["landing_error_ms"])
            self.assertAlmostEqual(r["landing_error_percent"],
                                   100 * r["landing_error_ms"] * 1e-3 / th["t_landing"])
            self.assertAlmostEqual(r["compared_to_s"], r["landing_s"])
            # The theory lands first (a run that is late): compared to the theory's landing.
            late = {k: np.array(v) for k, v in early.items()}
            late["vx"], late["vz"] = np.array(th["vx"]), np.array(th["vz"])
            late["roty"] = np.array(th["roty"])
            r = cd.case_error(case, late, th)
            self.assertIsNone(r["landing_s"])
            self.assertEqual(r["compared_to_s"], th["t_compare"])

    def test_a_rattle_far_from_the_landing_rotation_is_no_landing(self):
        th = self.th["BoxTopple2D"]
        run = self.landed_run("BoxTopple2D", lead=0.005, rattle_at=0.05)
        r = cd.case_error("BoxTopple2D", run, th)
        self.assertTrue(-6.0 - 1e-9 <= r["landing_error_ms"] <= -5.0, r["landing_error_ms"])
        self.assertGreater(r["error_percent"], 0.0)  # the spike itself is compared
        # The same spike with the box already turned to the landing rotation is a landing.
        run["roty"][1:] = th["roty"][-1]
        self.assertAlmostEqual(cd.case_error("BoxTopple2D", run, th)["landing_s"], 0.05,
                               delta=1.1e-3)

    def test_smooth_motion_in_coarse_rows_is_no_landing(self):
        for case in ("BoxTopple2D", "BoxWall2D"):
            th = self.th[case]
            folder = self.folder(case + "_coarse")
            write_run(folder, th, every=5)  # 5 ms rows (the theory grid is 1 ms)
            r = cd.compare(case, {"m": folder}, th)["runs"]["m"]
            self.assertIsNone(r["landing_s"])
            self.assertLess(r["error_percent"], 0.5)
            self.assertNotIn("warning", r)
            # 10 ms rows: too coarse to see a landing for sure, and said so.
            write_run(folder, th, every=10)
            r = cd.compare(case, {"m": folder}, th)["runs"]["m"]
            self.assertIn("TimeOutExtra", r["warning"])

    def test_cli_png_json_and_theory_csv(self):
        th = self.th["BoxTopple2D"]
        write_run(self.folder("top_orig"), th, shift=(0, 0, 0.1, 0))
        write_run(self.folder("top_mod"), th)
        theory_csv = self.folder("top_theory.csv")
        with open(theory_csv, "w") as f:
            f.write("time,cx,cz,vx,vz\n")
            for row in zip(th["time"], th["cx"], th["cz"], th["vx"], th["vz"]):
                f.write(",".join("%.15g" % v for v in row) + "\n")
        png, js = self.folder("top.png"), self.folder("top.json")
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            rc = cd.main(["BoxTopple2D", "--runs", "original=" + self.folder("top_orig"),
                          "modified=" + self.folder("top_mod"), "--theory", theory_csv,
                          "--png", png, "--json", js])
        self.assertEqual(rc, 0)
        self.assertGreater(os.path.getsize(png), 1000)
        with open(js) as f:
            r = json.load(f)
        self.assertAlmostEqual(r["runs"]["modified"]["error_percent"], 0.0, delta=1e-8)
        self.assertGreater(r["runs"]["original"]["error_percent"], 1.0)
        self.assertIn("original", out.getvalue())

    def test_corner_radius_reference_is_computed_in_process(self):
        # A run made from the rounded-corner reference (r = 5 mm) matches --corner-radius 0.005
        # exactly and differs from the sharp reference (0.5 % in BoxWall2D over the rounded interval).
        for case in ("BoxTopple2D", "BoxWall2D"):
            rounded = cd.theory(case, THEORY_DT, corner_radius=0.005)
            self.assertLess(rounded["t_compare"], self.th[case]["t_compare"])
            folder = self.folder(case + "_rounded")
            write_run(folder, rounded)
            js = self.folder(case + "_rounded.json")
            with contextlib.redirect_stdout(io.StringIO()):
                rc = cd.main([case, "--runs", "modified=" + folder, "--corner-radius", "0.005",
                              "--theory-dt", str(THEORY_DT), "--png",
                              self.folder(case + "_rounded.png"), "--json", js])
            self.assertEqual(rc, 0)
            with open(js) as f:
                r = json.load(f)
            self.assertAlmostEqual(r["runs"]["modified"]["error_percent"], 0.0, delta=1e-8)
            self.assertEqual(r["corner_radius_m"], 0.005)
            sharp = cd.compare(case, {"m": folder}, self.th[case])
            self.assertGreater(sharp["runs"]["m"]["error_percent"], 0.1)

    def test_corner_radius_refused_with_a_theory_csv_or_for_the_ball(self):
        for args in (["BoxWall2D", "--theory", "x.csv", "--corner-radius", "0.005"],
                     ["BallBowl2D", "--corner-radius", "0.005"],
                     ["BoxWall2D", "--corner-radius", "-1"]):
            err = io.StringIO()
            with contextlib.redirect_stderr(err):
                rc = cd.main(args + ["--runs", "m=" + self.folder("none"), "--theory-dt", "1e-4",
                                     "--png", self.folder("refused.png")])
            self.assertEqual(rc, 2, args)
            self.assertIn("corner", err.getvalue())
            self.assertFalse(os.path.exists(self.folder("refused.png")))

    def test_ball_plot(self):
        write_run(self.folder("ball_plot"), self.th["BallBowl2D"])
        cd.plot("BallBowl2D", {"modified": self.folder("ball_plot")}, self.th["BallBowl2D"],
                self.folder("ball.png"))
        self.assertGreater(os.path.getsize(self.folder("ball.png")), 1000)

    def test_missing_run_is_an_error_exit(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            rc = cd.main(["BallBowl2D", "--runs", "modified=" + self.folder("nothing"),
                          "--theory", "auto", "--theory-dt", "1e-4", "--png",
                          self.folder("x.png")])
        self.assertEqual(rc, 2)
        self.assertIn("Floating_mk", err.getvalue())
        self.assertFalse(os.path.exists(self.folder("x.png")))

    def test_speed_error_table_and_plot_from_finished_runs(self):
        work = self.folder("sweep")
        th = self.th["BoxWall2D"]
        shifts = {0.02: 0.4, 0.01: 0.2}  # velocity shifts: error = 100 shift / peak
        for dp, dv in shifts.items():
            write_run(se.run_dir(work, "BoxWall2D", dp, "modified"), th,
                      shift=(0, 0, dv, 0), wall_time=1.0 / dp)
        rows = se.collect(["BoxWall2D"], [0.02, 0.01, 0.005], ["modified"], work,
                          theories={"BoxWall2D": th})
        inside = th["time"] <= th["t_compare"]
        peak = np.max(np.hypot(th["vx"][inside], th["vz"][inside]))
        self.assertEqual([r["status"] for r in rows], ["ok", "ok", "missing"])
        for r in rows[:2]:
            self.assertAlmostEqual(r["error_percent"], 100 * shifts[r["dp"]] / peak, delta=1e-9)
            self.assertAlmostEqual(r["wall_time_s"], 1.0 / r["dp"])
            self.assertEqual(r["particles"], 1630)
        table = se.markdown(rows)
        self.assertEqual(len(table.strip().splitlines()), 5)
        self.assertIn("| BoxWall2D | modified | 0.005 | - | - | - | - | missing | - |", table)
        self.assertIn("| no landing |", table)
        # wall / simulated time: Run.csv's physical_time_s is 2.0 s
        self.assertIn("| BoxWall2D | modified | 0.02 | 1630 | 12345 | 50 | 25 |", table)
        # A run that went unstable is marked with the time it stopped at.
        write_run(se.run_dir(work, "BoxWall2D", 0.005, "modified"), th, exit_status="unstable")
        rows = se.collect(["BoxWall2D"], [0.005], ["modified"], work, theories={"BoxWall2D": th})
        self.assertIn("(unstable at t = 2 s)", se.markdown(rows))
        se.plot(rows, self.folder("sweep.png"))
        self.assertGreater(os.path.getsize(self.folder("sweep.png")), 1000)


if __name__ == "__main__":
    unittest.main()
