#!/usr/bin/python3
"""Plots a BlockSPH particle file: particles in the x-z plane coloured by type, with the
geometric surface normals of boundary particles as arrows (and the estimated ones with --estimated).

usage: /usr/bin/python3 tools/plot_particles.py CASE.bsp OUT.png [--estimated] [--max-arrows N]
                                                [--zoom XMIN XMAX ZMIN ZMAX]
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blocksph_files import TYPE_NAMES, read_bsp  # noqa: E402

COLOURS = {0: "0.45", 1: "tab:orange", 2: "tab:red", 3: "tab:blue"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("particles")
    ap.add_argument("png")
    ap.add_argument("--estimated", action="store_true", help="draw the estimated normals too")
    ap.add_argument("--max-arrows", type=int, default=400)
    ap.add_argument("--zoom", type=float, nargs=4, metavar=("XMIN", "XMAX", "ZMIN", "ZMAX"))
    a = ap.parse_args()

    p = read_bsp(a.particles)
    pos, typ = p["pos"], p["type"]
    n = len(typ)
    fig, ax = plt.subplots(figsize=(10, 7))
    size = max(0.2, min(8.0, 4.0e4 / max(n, 1)))
    for t, name in TYPE_NAMES.items():
        sel = typ == t
        if sel.any():
            ax.scatter(pos[sel, 0], pos[sel, 2], s=size, c=COLOURS[t], label=f"{name} ({sel.sum()})",
                       linewidths=0)
    inside = np.ones(n, dtype=bool)
    if a.zoom:
        x0, x1, z0, z1 = a.zoom
        inside = (pos[:, 0] >= x0) & (pos[:, 0] <= x1) & (pos[:, 2] >= z0) & (pos[:, 2] <= z1)
    # Arrows only where a surface normal is defined, subsampled to stay readable.
    bound = np.flatnonzero((typ != 3) & inside & (np.abs(p["normal"]).sum(axis=1) > 0))
    if bound.size:
        step = max(1, bound.size // a.max_arrows)
        b = bound[::step]
        view = pos[inside][:, [0, 2]]
        span = np.ptp(view, axis=0).max() if len(view) else 1.0
        scale = 1.0 / (0.04 * span) if span > 0 else 1.0
        ax.quiver(pos[b, 0], pos[b, 2], p["normal"][b, 0], p["normal"][b, 2], color="k",
                  angles="xy", scale_units="xy", scale=scale, width=0.0015, label="normal (geometric)")
        if a.estimated:
            ax.quiver(pos[b, 0], pos[b, 2], p["normalest"][b, 0], p["normalest"][b, 2],
                      color="tab:green", angles="xy", scale_units="xy", scale=scale, width=0.0015,
                      label="normal (estimated)")
    if a.zoom:
        ax.set_xlim(a.zoom[0], a.zoom[1])
        ax.set_ylim(a.zoom[2], a.zoom[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title(f"{os.path.basename(a.particles)}: {n} particles")
    ax.legend(loc="upper right", fontsize=8, markerscale=4)
    fig.tight_layout()
    fig.savefig(a.png, dpi=130)
    print(f"wrote {a.png}")


if __name__ == "__main__":
    main()
