#!/usr/bin/env python3
"""Truncation sensitivity of the seed-001 diagram: the verdicts `drillcosim analyze bifurcation`
printed for the N = 2 and the N = 4 continuation sweeps (same ω grid, up and down), side by
side; a Markdown summary on stdout. With --sweeps and --png also the sensitivity figure: the
stroboscopic points of every run of both sweeps (one colour per branch and ensemble member)
above a strip of the verdicts per ω, branch and member, the seed's named ω marked.

    seed001_compare_n.py toolkit_omega_FluidPipe.txt toolkit_omega_FluidPipe_N4.txt \
        [--sweeps SWEEP_N2 SWEEP_N4 --png n2_vs_n4.png] [--omega-scale S] [--recorded 100]

--omega-scale: the model ω of the seed's ω (scripts/seed001_identify.py's omega_scale).
"""
import argparse
import csv
import re
import sys
from pathlib import Path

LINE = re.compile(r"^\s*pipe\.omega = (\S+)\s+(up|down|fixed) \(member (\d+)\)\s+(.*)$")
NAMED = [(8, "chaotic"), (21, "period-2"), (29.9, "quasi-periodic"), (35, "chaotic"),
         (46.35, "period-8"), (47.5, "period-4"), (59.5, "chaotic"), (89.5, "quasi-periodic"),
         (110, "chaotic"), (119, "period-2")]


def kind(verdict):
    v = verdict.split(";")[0].strip()
    if v.startswith("period-"):
        return v.split()[0]
    if v.startswith("quasi"):
        return "quasi-periodic"
    if v.startswith("chaotic"):
        return "chaotic"
    return "non-periodic"


def read(path):
    out = {}
    for line in open(path):
        m = LINE.match(line)
        if m:
            out[(float(m.group(1)), m.group(2), int(m.group(3)))] = kind(m.group(4))
    return out


def coarse(k):
    return "periodic" if k.startswith("period-") else k


CLASS_COLOUR = {"periodic": "#2b83ba", "quasi-periodic": "#fdae61", "chaotic": "#d7191c",
                "non-periodic": "#999999"}


def sweep_points(folder, recorded):
    """{(branch, member): (ω list, η list)} from the last `recorded` rows of every run."""
    folder = Path(folder)
    out = {}
    with open(folder / "index.csv") as f:
        for row in csv.DictReader(f):
            if row.get("error"):
                continue
            key = (row["branch"], int(row["member"]))
            w = float(row["pipe.omega"])
            with open(folder / row["file"]) as g:
                lines = g.read().splitlines()[1:]
            xs, ys = out.setdefault(key, ([], []))
            for line in lines[-recorded:]:
                xs.append(w)
                ys.append(float(line.split(",")[1]))
    return out


def figure(png, sweeps, verdicts, labels, scale, recorded):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = sorted({k for v in verdicts for k in ((b, m) for _, b, m in v)})
    fig, axes = plt.subplots(3, 1, figsize=(12, 11), sharex=True,
                             gridspec_kw=dict(height_ratios=[3, 3, 0.35 * 2 * len(keys) + 0.6]))
    cmap = plt.get_cmap("tab10")
    colour = {k: cmap(i % 10) for i, k in enumerate(keys)}
    for ax, folder, label in zip(axes[:2], sweeps, labels):
        pts = sweep_points(folder, recorded)
        for k in keys:
            if k in pts:
                ax.scatter(*pts[k], s=0.6, color=colour[k], label=f"{k[0]}, member {k[1]}",
                           rasterized=True)
        ax.set_ylabel("η(0.5) at the forcing phase 0")
        ax.set_title(f"{label}: continuation up and down, every attractor by branch and member",
                     pad=22)
        ax.legend(markerscale=10, fontsize=7, loc="upper left", ncol=2)
    ax = axes[2]
    rows = []
    for v, label in zip(verdicts, labels):
        present = {(b, m) for _, b, m in v}
        for k in (k for k in keys if k in present):
            rows.append((f"{label.split(' (')[0]} {k[0]} m{k[1]}", v, k))
    for y, (name, v, k) in enumerate(rows):
        for (w, b, m), kind in v.items():
            if (b, m) == k:
                ax.add_patch(plt.Rectangle((w - 0.25, y - 0.4), 0.5, 0.8,
                                           color=CLASS_COLOUR[coarse(kind)], lw=0))
    ax.set_yticks(range(len(rows)), [r[0] for r in rows], fontsize=7)
    ax.set_ylim(-0.6, len(rows) - 0.4)
    ax.set_xlabel("ω (model)")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in CLASS_COLOUR.values()]
    ax.legend(handles, list(CLASS_COLOUR), fontsize=7, ncol=4, loc="upper left",
              bbox_to_anchor=(0, -0.35))
    for a in axes:
        for w, want in NAMED:
            a.axvline(w * scale, color="k", lw=0.4, ls=":")
    for w, want in NAMED:
        axes[0].annotate(f"{w:g}\n{want}", (w * scale, 1.0), xycoords=("data", "axes fraction"),
                         fontsize=6, ha="center", va="bottom")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("n2")
    ap.add_argument("n4")
    ap.add_argument("--sweeps", nargs=2)
    ap.add_argument("--png")
    ap.add_argument("--omega-scale", type=float, default=1.0)
    ap.add_argument("--recorded", type=int, default=100)
    args = ap.parse_args()
    a, b = read(args.n2), read(args.n4)
    keys = sorted(set(a) & set(b))
    if not keys:
        sys.exit("no common points")
    same = sum(a[k] == b[k] for k in keys)
    same_coarse = sum(coarse(a[k]) == coarse(b[k]) for k in keys)
    print(f"{len(keys)} (ω, branch, member) runs in both sweeps: the same verdict at {same} "
          f"({100 * same / len(keys):.0f} %), the same class (periodic / quasi-periodic / "
          f"chaotic) at {same_coarse} ({100 * same_coarse / len(keys):.0f} %).")
    print()
    print("| model ω on the grid nearest the seed's (seed's ω) | seed | N = 2: every branch "
          "and member | N = 4: every branch and member |")
    print("|---|---|---|---|")
    omegas = sorted({k[0] for k in keys})
    members = sorted({(k[1], k[2]) for k in keys})

    def cell(v, w):
        found = [f"{br[0]}{m}: {v[(w, br, m)]}" for br, m in members if (w, br, m) in v]
        return "; ".join(found) or "–"
    for w, want in NAMED:
        near = min(omegas, key=lambda o: abs(o - w * args.omega_scale))
        print(f"| {near:g} ({w:g}) | {want} | {cell(a, near)} | {cell(b, near)} |")
    print()
    print("(u = up, d = down branch; the digit is the ensemble member.)")
    print()
    # Where the two differ in class: intervals.
    diff = [k for k in keys if coarse(a[k]) != coarse(b[k])]
    if diff:
        print("Points where the class differs (ω, branch, member: N = 2 → N = 4): " + ", ".join(
            f"{k[0]:g} {k[1]} m{k[2]}: {a[k]} → {b[k]}" for k in diff[:40])
            + (" …" if len(diff) > 40 else ""))
    if args.png:
        if not args.sweeps:
            sys.exit("--png needs --sweeps")
        figure(args.png, args.sweeps, [a, b], ["N = 2 (FluidPipe)", "N = 4 (FluidPipe_N4)"],
               args.omega_scale, args.recorded)


if __name__ == "__main__":
    main()
