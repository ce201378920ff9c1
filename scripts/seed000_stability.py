#!/usr/bin/env python3
"""Plot and tabulate the seed-000 stability map written by `seed000_stability` (called by
scripts/seed000_stability.sh): DIR/map.csv (the linearised verdict on a grid of spindle speed x
feed) and DIR/points.csv (co-simulations at chosen points) -> DIR/map.png and DIR/map.md.

    .venv/bin/python scripts/seed000_stability.py results/seed000_stability
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
import numpy as np  # noqa: E402

REGIMES = ["stable cutting", "torsional (stick-slip)", "axial chatter"]
COLORS = ["#8fd18f", "#f4b183", "#9dc3e6"]
MARK = {"stable cutting": "o", "torsional (stick-slip)": "s", "axial chatter": "^"}


def rows(path):
    lines = path.read_text().strip().splitlines()
    head = lines[0].split(",")
    return head, [ln.split(",") for ln in lines[1:]]


def main():
    d = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "results/seed000_stability")
    _, m = rows(d / "map.csv")
    w = np.array([float(r[0]) for r in m])
    v = np.array([float(r[1]) for r in m])
    re = np.array([float(r[2]) for r in m])
    reg = np.array([REGIMES.index(r[4]) for r in m])
    ws, vs = np.unique(w), np.unique(v)
    grid = np.full((len(vs), len(ws)), np.nan)
    regrid = np.full((len(vs), len(ws)), np.nan)
    for wi, vi, g, r in zip(w, v, reg, re):
        grid[np.searchsorted(vs, vi), np.searchsorted(ws, wi)] = g
        regrid[np.searchsorted(vs, vi), np.searchsorted(ws, wi)] = r
    fig, ax = plt.subplots(figsize=(8, 5.5))
    ax.pcolormesh(ws * 60 / (2 * np.pi), vs, grid, cmap=ListedColormap(COLORS), vmin=-0.5,
                  vmax=2.5, shading="nearest")
    cs = ax.contour(ws * 60 / (2 * np.pi), vs, regrid, levels=[-5, -1, 0, 1, 5], colors="k",
                    linewidths=0.6)
    ax.clabel(cs, fmt="Re s = %g", fontsize=7)
    pts = []
    if (d / "points.csv").exists():
        _, pts = rows(d / "points.csv")
        for r in pts:
            wp, vp, got = float(r[0]), float(r[1]), r[8]
            ax.scatter(wp * 60 / (2 * np.pi), vp, marker=MARK.get(got, "x"), s=70,
                       facecolor="white", edgecolor="k", zorder=3)
    for name, c in zip(REGIMES, COLORS):
        ax.scatter([], [], marker="s", color=c, s=80, label=f"map: {name}")
    for name, mk in MARK.items():
        ax.scatter([], [], marker=mk, facecolor="white", edgecolor="k", label=f"co-sim: {name}")
    ax.set_xlabel("spindle speed [rpm]")
    ax.set_ylabel("feed v3 [m/h]")
    ax.set_title("Seed-000 tool + bit: linear stability of steady cutting (rightmost root)")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(d / "map.png", dpi=120)
    lines = ["# Seed-000 stability map\n",
             "Rightmost characteristic root s of the linearised tool + bit with the "
             "state-dependent regenerative delay (`seed000_reference::stability`), on a grid "
             "of spindle speed x feed; the regime is the rightmost root's sign and mode shape. "
             "Co-simulated points: the scenario at that spindle speed and feed, from rest, "
             "judged over its last seconds (scripts/seed000_stability.sh). ![map](map.png)\n"]
    counts = {n: int((reg == i).sum()) for i, n in enumerate(REGIMES)}
    lines.append("Grid: " + ", ".join(f"{n}: {c} points" for n, c in counts.items()) + "\n")
    if pts:
        lines.append("| w3 [rad/s] | v3 [m/h] | map | Re s [1/s] | Im s/2π [Hz] | std w1/w3 | "
                     "std v1/v3 | min w1 [rad/s] | w1 freq [Hz] | co-simulation | agree |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
        for r in pts:
            lines.append(f"| {float(r[0]):.3f} | {float(r[1]):g} | {r[2]} | {float(r[3]):.3g} | "
                         f"{float(r[4]) / (2 * np.pi):.3g} | {float(r[5]):.3g} | "
                         f"{float(r[6]):.3g} | {float(r[7]):.3g} | {float(r[9]):.3g} | {r[8]} | "
                         f"{'yes' if r[2] == r[8] else 'NO'} |")
    (d / "map.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {d / 'map.png'} and {d / 'map.md'}")


if __name__ == "__main__":
    main()
