#!/usr/bin/env python3
"""Tabulate lassig probe pairs at 5370 and 6591 m/s: does a variant change how the result scales with v0?

Usage: /usr/bin/python3 scaling_table.py DIR

DIR holds lassig --json outputs named NAME_V.json (V the impact speed). For every NAME with both 5370 and
6591 it prints v_front and v_res at the two speeds, their ratios 6591/5370 (the impact speeds' ratio is 1.227;
the experiment's front ratio 2457/1730 = 1.420), the impactor's momentum as a share of m v0 at each speed,
and the run's end time. Every other NAME_V.json is listed below with v_res / v0 and px / m v0.
"""
import glob
import json
import os
import sys


def load(path):
    d = json.load(open(path))
    return d.get("result", d)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    runs = {}
    for path in glob.glob(os.path.join(sys.argv[1], "*_*.json")):
        name, v = os.path.basename(path)[:-5].rsplit("_", 1)
        runs.setdefault(name, {})[int(v)] = load(path)
    print("| variant | v_front 5370 | v_front 6591 | ratio | v_res 5370 | v_res 6591 | ratio | px/mv0 5370 | "
          "px/mv0 6591 | end [us] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    rest = []
    for name in sorted(runs):
        r = runs[name]
        if 5370 in r and 6591 in r:
            a, b = r[5370], r[6591]
            f = lambda d: d["v_front_mps"] or 0.0
            pm = lambda d, v: d["px_impactor_kgms"] / (d["impactor_mass_kg"] * v)
            print(f"| {name} | {f(a):.0f} | {f(b):.0f} | {f(b) / f(a):.3f} | {a['v_res_mps']:.0f} | "
                  f"{b['v_res_mps']:.0f} | {b['v_res_mps'] / a['v_res_mps']:.3f} | {pm(a, 5370):.3f} | "
                  f"{pm(b, 6591):.3f} | {a['time_us']:.1f}, {b['time_us']:.1f} |")
        rest += [(name, v, d) for v, d in r.items() if v not in (5370, 6591)]
    if rest:
        print("\n| run | v0 | perforated | v_res | v_res / v0 | px / m v0 | end [us] |")
        print("|---|---:|---|---:|---:|---:|---:|")
        for name, v, d in sorted(rest, key=lambda t: (t[0], t[1])):
            print(f"| {name} | {v} | {'yes' if d['perforated'] else 'no'} | {d['v_res_mps']:.0f} | "
                  f"{d['v_res_mps'] / v:.3f} | {d['px_impactor_kgms'] / (d['impactor_mass_kg'] * v):.3f} | "
                  f"{d['time_us']:.1f} |")


if __name__ == "__main__":
    main()
