#!/usr/bin/env python3
"""Simulate an FMU's default experiment with fmpy (Co-Simulation), write a CSV with units in
the header and a PNG plot of its outputs.

    .venv/bin/python scripts/simulate_default.py dist/fmi2/TwoMassTool.fmu --out results
"""
import argparse
import csv
import pathlib
import sys

import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fmu", type=pathlib.Path)
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("results"))
    ap.add_argument("--fmi-type", default="CoSimulation", choices=["CoSimulation", "ModelExchange"])
    ap.add_argument("--stop-time", type=float, default=None)
    args = ap.parse_args()
    if not args.fmu.is_file():
        print(f"{args.fmu}: no such FMU (build it with scripts/build_fmus.sh)", file=sys.stderr)
        return 2
    md = fmpy.read_model_description(str(args.fmu))
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    exp = md.defaultExperiment
    result = fmpy.simulate_fmu(
        str(args.fmu),
        fmi_type=args.fmi_type,
        stop_time=args.stop_time,
        output=[v.name for v in outputs],
        output_interval=float(exp.stepSize) if exp and exp.stepSize else None,
    )
    args.out.mkdir(parents=True, exist_ok=True)
    name = md.modelName
    csv_path = args.out / f"{name}.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time [s]"] + [f"{v.name} [{v.unit or '1'}]" for v in outputs])
        for row in result:
            w.writerow([repr(float(x)) for x in row])
    n = len(outputs)
    cols = 3
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 2.2 * rows), sharex=True, squeeze=False)
    for ax, v in zip(axes.flat, outputs):
        ax.plot(result["time"], result[v.name], lw=0.8)
        ax.set_title(v.name, fontsize=9)
        ax.set_ylabel(v.unit or "1", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]", fontsize=8)
    fig.suptitle(f"{name}: default experiment ({args.fmi_type}, fmpy)")
    fig.tight_layout()
    png = args.out / f"{name}.png"
    fig.savefig(png, dpi=110)
    print(f"wrote {csv_path} ({len(result)} rows) and {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
