#!/usr/bin/env python3
"""Plot the columns of a drillcosim results CSV (header `time [s]`, `instance.variable [unit]`)
as time series, one panel per column, into a PNG.

    .venv/bin/python scripts/plot_csv.py results/seed002_rss_chain.csv --out results/seed002_rss_chain.png
    .venv/bin/python scripts/plot_csv.py results/x.csv --columns chain.omega bit.T_bit
"""
import argparse
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        data = np.array([[float(x) for x in r] for r in rows if r])
    return header, data.reshape(-1, len(header))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", type=pathlib.Path)
    ap.add_argument("--out", type=pathlib.Path, help="PNG file (default: next to the CSV)")
    ap.add_argument("--columns", nargs="*", help="instance.variable names to plot (default: all)")
    ap.add_argument("--title", default=None)
    args = ap.parse_args()
    if not args.csv.is_file():
        print(f"{args.csv}: no such results file", file=sys.stderr)
        return 2
    header, data = read(args.csv)
    names = [h.rsplit(" [", 1)[0] for h in header]
    cols = list(range(1, len(header)))
    if args.columns:
        missing = [c for c in args.columns if c not in names]
        if missing:
            print(f"{args.csv}: no columns {missing}; it has {names[1:]}", file=sys.stderr)
            return 2
        cols = [names.index(c) for c in args.columns]
    ncol = 3 if len(cols) > 4 else 1 if len(cols) == 1 else 2
    nrow = (len(cols) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.4 * ncol, 2.1 * nrow + 0.6), sharex=True, squeeze=False)
    for ax, c in zip(axes.flat, cols):
        ax.plot(data[:, 0], data[:, c], lw=0.7)
        ax.set_title(names[c], fontsize=9)
        ax.set_ylabel(header[c].rsplit(" [", 1)[-1].rstrip("]"), fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(cols):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]", fontsize=8)
    fig.suptitle(args.title or args.csv.stem)
    fig.tight_layout()
    out = args.out or args.csv.with_suffix(".png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
