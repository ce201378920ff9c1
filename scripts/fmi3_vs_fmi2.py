#!/usr/bin/env python3
"""Measured FMI 3.0 vs FMI 2.0 differences under fmpy (default experiment, CS and ME with CVode):
every output and every array element against the FMI 2.0 scalar it is. Run from the repo root
after scripts/build_fmus.sh: .venv/bin/python scripts/fmi3_vs_fmi2.py"""
import sys, pathlib
sys.path.insert(0, "tests/python")
import fmpy, numpy as np
from test_fmpy3 import arrays, fmi2_name, outputs
for f3 in sorted(pathlib.Path("dist/fmi3").glob("*.fmu")):
    f2 = pathlib.Path("dist/fmi2") / f3.name
    md = fmpy.read_model_description(str(f3))
    names2 = {v.name for v in fmpy.read_model_description(str(f2)).modelVariables}
    shaped = {v.name for v in md.modelVariables if v.shape}
    sc = [n for n in outputs(md) if n not in shaped]
    arrs = arrays(md)
    for kind in ("CoSimulation", "ModelExchange"):
        r3 = fmpy.simulate_fmu(str(f3), fmi_type=kind, output=sc + [a.name for a in arrs])
        pairs = [(r3[n], n) for n in sc] + [(r3[a.name][:, k], fmi2_name(a.name, k + 1, names2)) for a in arrs for k in range(a.shape[0])]
        r2 = fmpy.simulate_fmu(str(f2), fmi_type=kind, output=[n for _, n in pairs])
        ad = max(float(np.max(np.abs(x - r2[n]))) for x, n in pairs)
        rd = max(float(np.max(np.abs(x - r2[n]))) / max(float(np.max(np.abs(r2[n]))), 1e-300) for x, n in pairs)
        neq = sum(int(np.sum(x != r2[n])) for x, n in pairs)
        print(f"{f3.stem:18s} {kind:14s} {len(pairs):3d} signals x {len(r3)} rows: max |diff| {ad:.3g}, max |diff|/max|x| {rd:.3g}, unequal values {neq}")
