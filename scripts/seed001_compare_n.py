#!/usr/bin/env python3
"""Truncation sensitivity of the seed-001 diagram: the verdicts `drillcosim analyze bifurcation`
printed for the N = 2 and the N = 4 continuation sweeps (same ω grid, up and down), side by
side; a Markdown summary on stdout.

    seed001_compare_n.py toolkit_omega_FluidPipe.txt toolkit_omega_FluidPipe_N4.txt
"""
import re
import sys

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


def main():
    a, b = read(sys.argv[1]), read(sys.argv[2])
    keys = sorted(set(a) & set(b))
    if not keys:
        sys.exit("no common points")
    same = sum(a[k] == b[k] for k in keys)
    same_coarse = sum(coarse(a[k]) == coarse(b[k]) for k in keys)
    print(f"{len(keys)} (ω, branch) points in both sweeps: the same verdict at {same} "
          f"({100 * same / len(keys):.0f} %), the same class (periodic / quasi-periodic / "
          f"chaotic) at {same_coarse} ({100 * same_coarse / len(keys):.0f} %).")
    print()
    print("| ω (grid point nearest the seed's) | seed | N = 2 up | N = 2 down | N = 4 up | N = 4 down |")
    print("|---|---|---|---|---|---|")
    omegas = sorted({k[0] for k in keys})
    for w, want in NAMED:
        near = min(omegas, key=lambda o: abs(o - w))
        cells = [a.get((near, br, 0), "–") for br in ("up", "down")]
        cells += [b.get((near, br, 0), "–") for br in ("up", "down")]
        print(f"| {near:g} ({w:g}) | {want} | " + " | ".join(cells) + " |")
    print()
    # Where the two differ in class: intervals.
    diff = [k for k in keys if coarse(a[k]) != coarse(b[k])]
    if diff:
        print("Points where the class differs (ω, branch: N = 2 → N = 4): " + ", ".join(
            f"{k[0]:g} {k[1]}: {a[k]} → {b[k]}" for k in diff[:40])
            + (" …" if len(diff) > 40 else ""))


if __name__ == "__main__":
    main()
