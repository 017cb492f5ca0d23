#!/usr/bin/python3
"""Speed versus error of the DEM validation cases: each case at several dp with both DEM models.

    speed_error.py --work DIR [--run] [--cases ...] [--dps 0.02 0.01 0.005]
                   [--models original modified] --md OUT.md --png OUT.png [--json OUT.json]

Layout under DIR: CASE/dp<DP>/gencase/CASE.* (gencase output) and CASE/dp<DP>/<MODEL>/ (the
blocksph output folder: Run.csv, floatings/). With --run the missing runs are made with
    build/bin/gencase xml_cases/CASE/CASE_Def.xml DIR/CASE/dp<DP>/gencase/CASE --dp DP --no-vtk
    build/bin/blocksph DIR/CASE/dp<DP>/gencase/CASE DIR/CASE/dp<DP>/<MODEL> --dem MODEL --no-vtk
        --threads 1
(--force remakes them all); without it the finished runs are read and the missing ones listed.
The box cases place their particles on odd multiples of dp/2, so their case at DP is first
written by tools/theory/box_cases.py (DIR/CASE/dp<DP>/CASE_Def.xml, gencase then without --dp),
and they run to the end of the compared interval plus a margin (--tmax, BOX_TMAX below).
The error is compare_dem's figure for the case: for the box cases against the reference with the
corners rounded to dp/2 (the multi-sphere box's contact surface; --corner-radius sharp uses the
sharp box instead); the cost is Run.csv's wall_time_s, also as a ratio to the simulated time.
Writes a Markdown table and a log-log plot of error against wall time.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_dem  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_DPS = (0.02, 0.01, 0.005)
DEFAULT_MODELS = ("original", "modified")
CASE_COLORS = {"BallBowl2D": "tab:green", "BoxTopple2D": "tab:orange", "BoxWall2D": "tab:purple"}
MODEL_MARKERS = {"original": "s", "modified": "o"}
BOX_CASES = ("BoxTopple2D", "BoxWall2D")
# s: the box runs stop a little after the theory's landing (1.09 s / 0.58 s with rounded
# corners, 1.14 / 0.58 sharp): nothing after it is compared.
BOX_TMAX = {"BoxTopple2D": 1.25, "BoxWall2D": 0.7}


def run_dir(work, case, dp, model):
    return os.path.join(work, case, "dp%g" % dp, model)


def read_run_summary(folder):
    """Run.csv (a header and one line) as a dict; numbers converted where they parse."""
    with open(os.path.join(folder, "Run.csv")) as f:
        lines = [ln.strip() for ln in f if ln.strip()]
    if len(lines) < 2:
        raise ValueError("%s/Run.csv: expected a header and a line" % folder)
    out = {}
    for key, value in zip(lines[0].split(","), lines[1].split(",")):
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    return out


def make_run(case, dp, model, work, gencase, blocksph, threads=1):
    """gencase + blocksph for one point; raises CalledProcessError on failure."""
    gen_prefix = os.path.join(work, case, "dp%g" % dp, "gencase", case)
    os.makedirs(os.path.dirname(gen_prefix), exist_ok=True)
    extra = []
    if case in BOX_CASES:
        case_xml = os.path.join(work, case, "dp%g" % dp, case + "_Def.xml")
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools", "theory", "box_cases.py"),
                        case, "%g" % dp, case_xml], check=True)
        subprocess.run([gencase, case_xml, gen_prefix, "--no-vtk"], check=True,
                       stdout=subprocess.DEVNULL)
        extra = ["--tmax", "%g" % BOX_TMAX[case]]
    else:
        case_xml = os.path.join(ROOT, "xml_cases", case, case + "_Def.xml")
        subprocess.run([gencase, case_xml, gen_prefix, "--dp", "%g" % dp, "--no-vtk"],
                       check=True, stdout=subprocess.DEVNULL)
    # rc 3 (unstable) still leaves the history up to the last good state: compared, with its
    # coverage.
    rc = subprocess.run([blocksph, gen_prefix, run_dir(work, case, dp, model), "--dem", model,
                         "--no-vtk", "--threads", str(threads)] + extra,
                        stdout=subprocess.DEVNULL).returncode
    if rc not in (0, 3):
        raise subprocess.CalledProcessError(rc, blocksph)


def corner_radius(case, dp, sharp=False):
    """The reference's corner rounding for a run at dp: dp/2 for the boxes (0 with sharp)."""
    return 0.5 * dp if case in BOX_CASES and not sharp else 0.0


def collect(cases, dps, models, work, theories=None, mk=None, sharp=False):
    """One row per (case, model, dp): dict with wall_time_s, steps, particles, physical_time_s,
    error_percent, coverage, or status 'missing' / an error message. theories: {case: theory}
    used for every dp (tests); else each box dp gets its rounded-corner reference."""
    rows = []
    cache = {}

    def reference(case, dp):
        if theories and case in theories:
            return theories[case]
        key = (case, corner_radius(case, dp, sharp))
        if key not in cache:
            cache[key] = compare_dem.theory(case, corner_radius=key[1])
        return cache[key]

    for case in cases:
        for model in models:
            for dp in dps:
                folder = run_dir(work, case, dp, model)
                row = {"case": case, "model": model, "dp": dp, "status": "ok",
                       "corner_radius_m": None if theories and case in theories
                       else corner_radius(case, dp, sharp)}
                if not os.path.isfile(os.path.join(folder, "Run.csv")):
                    row["status"] = "missing"
                    rows.append(row)
                    continue
                try:
                    summary = read_run_summary(folder)
                    for key in ("wall_time_s", "steps", "particles", "physical_time_s",
                                "exit_status"):
                        row[key] = summary.get(key)
                    th = reference(case, dp)
                    csv = compare_dem.floating_csv(folder, mk)
                    figures = compare_dem.case_error(case, compare_dem.read_csv(csv), th)
                    row["error_percent"], row["coverage"] = (figures["error_percent"],
                                                             figures["coverage"])
                    row["landing_error_ms"] = figures.get("landing_error_ms")
                except (ValueError, OSError) as e:
                    row["status"] = "error: %s" % e
                rows.append(row)
    return rows


def markdown(rows):
    lines = ["| case | model | dp (m) | particles | steps | wall time (s) | wall / simulated "
             "time | error (%) | landing error (ms) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["status"] != "ok":
            lines.append("| %s | %s | %g | - | - | - | - | %s | - |" % (
                r["case"], r["model"], r["dp"], r["status"]))
            continue
        landing = r.get("landing_error_ms")
        landing = "%+.1f" % landing if landing is not None else (
            "no landing" if r["case"] in BOX_CASES else "-")
        cov = "" if r["coverage"] > 0.999 else " (covers %.0f %%)" % (100 * r["coverage"])
        if r.get("exit_status") not in (None, "success"):
            cov += " (%s at t = %.4g s)" % (r["exit_status"], r["physical_time_s"])
        simulated = r.get("physical_time_s")
        ratio = ("%.3g" % (r["wall_time_s"] / simulated)
                 if isinstance(simulated, float) and simulated > 0 else "-")
        lines.append("| %s | %s | %g | %d | %d | %.3g | %s | %.3g%s | %s |" % (
            r["case"], r["model"], r["dp"], r["particles"], r["steps"], r["wall_time_s"], ratio,
            r["error_percent"], cov, landing))
    return "\n".join(lines) + "\n"


def plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    groups = {}
    for r in rows:
        if r["status"] == "ok":
            groups.setdefault((r["case"], r["model"]), []).append(r)
    for (case, model), rs in sorted(groups.items()):
        rs = sorted(rs, key=lambda r: r["wall_time_s"])
        ax.loglog([max(r["wall_time_s"], 1e-6) for r in rs],
                  [max(r["error_percent"], 1e-6) for r in rs],
                  color=CASE_COLORS.get(case), marker=MODEL_MARKERS.get(model, "^"),
                  ls="-" if model == "modified" else "--", label="%s %s" % (case, model))
        for r in rs:
            ax.annotate("%g" % r["dp"], (max(r["wall_time_s"], 1e-6), max(r["error_percent"],
                                                                          1e-6)),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("error (%)")
    ax.set_title("DEM cases: error against CPU time (labels: dp, m)")
    ax.grid(True, which="both", alpha=0.3)
    if groups:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description="Error against CPU time of the DEM cases")
    p.add_argument("--work", required=True, help="folder of the runs")
    p.add_argument("--cases", nargs="+", default=list(compare_dem.CASES),
                   choices=compare_dem.CASES)
    p.add_argument("--dps", nargs="+", type=float, default=list(DEFAULT_DPS))
    p.add_argument("--models", nargs="+", default=list(DEFAULT_MODELS),
                   choices=DEFAULT_MODELS)
    p.add_argument("--run", action="store_true", help="make the missing runs")
    p.add_argument("--force", action="store_true", help="with --run: remake every run")
    p.add_argument("--gencase", default=os.path.join(ROOT, "build", "bin", "gencase"))
    p.add_argument("--blocksph", default=os.path.join(ROOT, "build", "bin", "blocksph"))
    p.add_argument("--mk", type=int, default=None)
    p.add_argument("--threads", type=int, default=1,
                   help="blocksph --threads (default 1: these small scenes gain nothing from more)")
    p.add_argument("--corner-radius", choices=("rounded", "sharp"), default="rounded",
                   help="box references: corners rounded to dp/2 (default) or sharp")
    p.add_argument("--md", required=True)
    p.add_argument("--png", required=True)
    p.add_argument("--json", default=None)
    a = p.parse_args(argv)
    if a.run:
        for case in a.cases:
            for dp in a.dps:
                for model in a.models:
                    done = os.path.isfile(os.path.join(run_dir(a.work, case, dp, model),
                                                       "Run.csv"))
                    if done and not a.force:
                        continue
                    print("running %s dp=%g %s" % (case, dp, model), flush=True)
                    try:
                        make_run(case, dp, model, a.work, a.gencase, a.blocksph, a.threads)
                    except (subprocess.CalledProcessError, OSError) as e:
                        print("  failed: %s" % e, file=sys.stderr)
    rows = collect(a.cases, a.dps, a.models, a.work, mk=a.mk, sharp=a.corner_radius == "sharp")
    table = markdown(rows)
    with open(a.md, "w") as f:
        f.write(table)
    plot(rows, a.png)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=2)
    sys.stdout.write(table)
    return 0 if all(r["status"] == "ok" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
