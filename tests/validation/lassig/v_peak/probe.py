#!/usr/bin/env python3
"""Why hvi's v_peak overshoots the experiment's debris-cloud front (issue 5): one-factor probes.

Runs `lassig --json --csv` for a base case and one change at a time among the issue's candidate
causes (velocity cap, artificial viscosity, failure model, resolution; the tensile instability is read
from the fastest particles themselves: whether they are single particles or part of a fragment) and
writes, per run, the measures and the fast tail of the debris, from the final particle state:

  - fast_mass_g: mass behind the target's rear face moving faster than the experiment's front velocity
    (1730 m/s at 5370, 2457 at 6591), impactor and target, and its target share;
  - n_fast: how many particles that is; fast_single: how many of them have no neighbour within 1.5 h
    (a lone particle: SPH's own fragment size, where a tensile instability would show);
  - v_p99_9: the 99.9th mass percentile of the debris' axial velocity, beside v_peak (one particle).

  OMP_NUM_THREADS=2 /usr/bin/python3 tests/validation/lassig/v_peak/probe.py --lassig build/examples/lassig \
      --velocities 5370 6591 --h 0.5 --out tests/validation/lassig/v_peak

Writes OUT/results.csv, OUT/runs/*.json and *.log, and prints a markdown table. Particle CSVs are
deleted after reading (OUT/keep-csv keeps them). Pure Python, no numpy.
"""
import argparse
import collections
import csv
import json
import math
import os
import subprocess
import sys

EXPERIMENT_FRONT = {5370: 1730.0, 6591: 2457.0}  # ../shared/data/lassig2014_hb26_experiments.csv

# (name, extra lassig arguments): one factor at a time.
VARIANTS = [
    ("base", []),
    ("cap 1.0 v0", ["--max-velocity-factor", "1.0"]),
    ("cap 3 v0", ["--max-velocity-factor", "3"]),
    ("alpha 0.5", ["--av-alpha", "0.5"]),
    ("alpha 2", ["--av-alpha", "2"]),
    ("beta 1", ["--av-beta", "1"]),
    ("beta 4", ["--av-beta", "4"]),
    ("artificial stress 0.3", ["--artificial-stress", "0.3"]),
    ("tensile_11 x0.5", ["--set", "tensile_11_Pa=@0.5"]),
    ("tensile_11 x2", ["--set", "tensile_11_Pa=@2"]),
    ("tensile_22,33 x0.75", ["--set", "tensile_22_Pa=@0.75", "--set", "tensile_33_Pa=@0.75"]),
    ("tensile_22,33 x1.25", ["--set", "tensile_22_Pa=@1.25", "--set", "tensile_33_Pa=@1.25"]),
]


def card_constants(lassig, model):
    """The card's constants as material_cards (beside lassig) prints them."""
    exe = os.path.join(os.path.dirname(lassig), "material_cards")
    return json.loads(subprocess.run([exe, "--json"], capture_output=True, text=True, check=True).stdout)[model]


def resolve(args, card):
    """Replaces NAME=@f by NAME=f x the card's value."""
    res = []
    for a in args:
        if "=@" in a:
            k, f = a.split("=@")
            a = "%s=%.17g" % (k, float(f) * float(card[k]))
        res.append(a)
    return res


def tail(path, T, v_exp, h):
    """The fast tail of the final state (see the module comment)."""
    pts = []
    with open(path) as f:
        for d in csv.DictReader(f):
            pts.append((int(d["body"]), float(d["x_m"]), float(d["y_m"]), float(d["vx_mps"]), float(d["m_kg"])))
    link = 1.5 * h
    cells = collections.defaultdict(list)
    for i, p in enumerate(pts):
        cells[(int(p[1] // link), int(p[2] // link))].append(i)

    def lonely(i):
        _, x, y, _, _ = pts[i]
        cx, cy = int(x // link), int(y // link)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in cells.get((cx + dx, cy + dy), ()):
                    if j != i and (pts[j][1] - x) ** 2 + (pts[j][2] - y) ** 2 <= link * link:
                        return False
        return True

    deb = [(v, m, b, i) for i, (b, x, _, v, m) in enumerate(pts) if x > T and v > 0]
    fast = [d for d in deb if d[0] > v_exp]
    deb.sort()
    total = sum(m for _, m, _, _ in deb)
    acc, p999 = 0.0, float("nan")
    for v, m, _, _ in deb:
        acc += m
        if acc >= 0.999 * total:
            p999 = v
            break
    return {
        "fast_mass_g": 1e3 * sum(m for _, m, _, _ in fast),
        "fast_target_g": 1e3 * sum(m for _, m, b, _ in fast if b == 1),
        "n_fast": len(fast),
        "fast_single": sum(1 for d in fast if lonely(d[3])),
        "debris_g": 1e3 * total,
        "v_p99_9": p999,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lassig", default="build/examples/lassig")
    ap.add_argument("--model", default="DM2")
    ap.add_argument("--velocities", type=int, nargs="+", default=[5370, 6591])
    ap.add_argument("--h", type=float, default=0.5)
    ap.add_argument("--variants", nargs="*", help="names from VARIANTS (default: all)")
    ap.add_argument("--extra", nargs=argparse.REMAINDER, default=[], help="arguments for every run (after all others)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(os.path.join(a.out, "runs"), exist_ok=True)
    card = card_constants(a.lassig, a.model)
    rows = []
    chosen = [v for v in VARIANTS if not a.variants or v[0] in a.variants]
    for v0 in a.velocities:
        for name, extra in chosen:
            tag = "%s_v%d_h%g_%s" % (a.model, v0, a.h, name.replace(" ", "_").replace(",", ""))
            js, lg, cs, tj = (os.path.join(a.out, "runs", tag + e) for e in (".json", ".log", ".csv", "_tail.json"))
            cmd = [a.lassig, "--model", a.model, "--velocity", str(v0), "--h", str(a.h), "--json", "--csv", cs]
            cmd += resolve(extra, card) + a.extra
            if not os.path.exists(js):
                with open(js, "w") as o, open(lg, "w") as e:
                    rc = subprocess.run(cmd, stdout=o, stderr=e).returncode
                if rc != 0:
                    print("%s: exit %d (%s)" % (tag, rc, lg), file=sys.stderr)
                    os.remove(js)
                    continue
            d = json.load(open(js))
            row = {"model": a.model, "v0": v0, "h_mm": a.h, "variant": name, "command": " ".join(cmd)}
            for k in ("v_peak_mps", "v_peak_body", "v_peak_r_mm", "v_front_mps", "v_res_mps",
                      "capped_kinetic_energy_J", "time_us", "wall_s"):
                row[k] = d.get(k)
            if os.path.exists(cs):
                with open(tj, "w") as f:
                    json.dump(tail(cs, d["thickness_mm"] * 1e-3, EXPERIMENT_FRONT[v0], a.h * 1e-3), f)
                if not os.path.exists(os.path.join(a.out, "keep-csv")):
                    os.remove(cs)
            if os.path.exists(tj):
                row.update(json.load(open(tj)))
            rows.append(row)
            print("%s: v_peak %.0f (%s, r %.2f mm), p99.9 %.0f, v_front %.0f, fast %.3f g (%d particles, %d single)"
                  % (tag, row["v_peak_mps"], row["v_peak_body"], row["v_peak_r_mm"], row.get("v_p99_9", math.nan),
                     row["v_front_mps"], row.get("fast_mass_g", math.nan), row.get("n_fast", -1),
                     row.get("fast_single", -1)), file=sys.stderr)
    keys = list(rows[0].keys()) if rows else []
    path = os.path.join(a.out, "results.csv")
    old = []
    if os.path.exists(path):
        with open(path) as f:
            old = [r for r in csv.DictReader(f)
                   if not any(str(r["v0"]) == str(n["v0"]) and r["variant"] == n["variant"] and float(r["h_mm"]) == n["h_mm"]
                           for n in rows)]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys + [k for k in (old[0].keys() if old else []) if k not in keys])
        w.writeheader()
        for r in old + rows:
            w.writerow(r)
    print("| v0 | variant | v_peak | fastest | p99.9 | v_front | fast mass [g] (target) | fast particles (single) | capped [J] | t [us] |")
    print("|---:|---|---:|---|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print("| %d | %s | %.0f | %s r %.2f mm | %.0f | %.0f | %.3f (%.3f) | %d (%d) | %.3g | %.1f |" % (
            r["v0"], r["variant"], r["v_peak_mps"], r["v_peak_body"], r["v_peak_r_mm"], r.get("v_p99_9", math.nan),
            r["v_front_mps"], r.get("fast_mass_g", math.nan), r.get("fast_target_g", math.nan), r.get("n_fast", -1),
            r.get("fast_single", -1), r["capped_kinetic_energy_J"], r["time_us"]))


if __name__ == "__main__":
    main()
