#!/usr/bin/env python3
"""How spread out the impactor leaves: mass-weighted percentiles of its axial velocity, from one lassig run.

Usage: /usr/bin/python3 impactor_spread.py RUN.csv RUN.json [RUN.csv RUN.json ...]

RUN.csv is `lassig ... --csv RUN.csv` (body 0 = impactor), RUN.json its `--json` output. For each run it prints
v0, the impactor's 5th/25th/50th/75th/95th mass percentiles of axial velocity (the percentile as
hvi::measure::weighted_percentile defines it: the smallest v whose cumulative mass reaches q), the median and
95th percentile as shares of v0, the share of the impactor's mass behind the rear face (x > thickness), and
the run's v_res.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "dm2_h010_s30"))
from front_composition import percentile  # noqa: E402  (lassig's v_front percentile, session 30)


def main():
    args = sys.argv[1:]
    if not args or len(args) % 2:
        sys.exit(__doc__)
    print("| run | v0 | p5 | p25 | p50 | p75 | p95 | p50 / v0 | p95 / v0 | mass behind the rear face | v_res |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for csv_path, json_path in zip(args[::2], args[1::2]):
        try:
            d = np.genfromtxt(csv_path, delimiter=",", names=True)
            with open(json_path) as f:
                j = json.load(f)
        except (OSError, ValueError) as e:
            sys.exit(f"impactor_spread.py: cannot read {csv_path} / {json_path}: {e}")
        j = j.get("result", j)
        imp = d[d["body"] == 0]
        if len(imp) == 0:
            sys.exit(f"impactor_spread.py: {csv_path} has no impactor rows (body 0)")
        v, w = imp["vx_mps"], imp["m_kg"]
        v0 = j["velocity_mps"]
        p = [percentile(v, w, q) for q in (0.05, 0.25, 0.5, 0.75, 0.95)]
        behind = w[imp["x_m"] > j["thickness_mm"] * 1e-3].sum() / w.sum()
        print(f"| {json_path} | {v0:g} | " + " | ".join(f"{x:.0f}" for x in p) +
              f" | {p[2] / v0:.3f} | {p[4] / v0:.3f} | {behind:.2f} | {j['v_res_mps']:.0f} |")


if __name__ == "__main__":
    main()
