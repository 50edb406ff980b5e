#!/usr/bin/env python3
"""The scatter of the Lässig measures over perturbed runs (issue 5, item 2).

Near the ballistic limit one `lassig` run's v_res moves by tens of per cent
when h or the time step changes by a little (tests/data/composite_design.md,
session 14). This script runs an ensemble per impact speed -- every
combination of h x (1 + f) for the --h-factors f and of the CFL factors
--cfl -- and reports, per speed, the mean, the standard deviation and the
standard error of the mean of v_res, v_front and the impactor momentum, how
many runs perforated, and the mean's error against Lässig's experiment (the
measure lassig_report.py uses: v_res below 5000 m/s, v_front from there).

  /usr/bin/python3 tests/validation/lassig_ensemble.py --velocities 3100 3532 \\
      --h 0.5 --out /tmp/ens [--h-factors -0.02 0 0.02] [--cfl 0.3 0.25]

Each run's `lassig --json` output is kept in --out (one file per run, named
by its parameters, beside the exact command); a run whose file holds the same
command is not run again. The summary goes to stdout as Markdown, progress to
stderr. Exit status 0, 1 for bad input, 2 when a run failed.
"""

import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import lassig_report as lr  # noqa: E402  (shared helpers: experiments, measures, the binary)


def stats(xs):
    """(mean, sample standard deviation, standard error) of a list; NaN where undefined."""
    n = len(xs)
    if n == 0:
        return math.nan, math.nan, math.nan
    m = sum(xs) / n
    if n < 2:
        return m, math.nan, math.nan
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, sd, sd / math.sqrt(n)


def run_one(exe, a, v0, h, cfl):
    name = f"{a.model}_v{lr.num(v0)}_h{h:.4f}_cfl{cfl:g}"
    path = os.path.join(a.out, name + ".json")
    cmd = [exe, "--model", a.model, "--velocity", lr.num(v0), "--h", f"{h:.4f}", "--cfl", f"{cfl:g}",
           "--radius", lr.num(a.radius), "--end-time", lr.num(a.end_time), "--pair-loop", a.pair_loop,
           *a.extra_arg, "--json"]
    if os.path.exists(path):
        with open(path) as f:
            rec = json.load(f)
        if rec.get("command") == cmd[1:]:
            return rec["result"]
    print(f"running {' '.join(cmd)}", file=sys.stderr)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{name}: lassig exited {p.returncode}: {p.stderr.strip().splitlines()[-1:]}")
    result = json.loads(p.stdout)
    lr.write_atomic(path, json.dumps({"command": cmd[1:], "result": result}, indent=1) + "\n")
    return result


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="DM2")
    ap.add_argument("--velocities", nargs="+", type=float, required=True, metavar="M_PER_S")
    ap.add_argument("--h", type=float, default=0.5, help="base smoothing length [mm] (default 0.5)")
    ap.add_argument("--h-factors", nargs="+", type=float, default=[-0.02, 0.0, 0.02], metavar="F",
                    help="relative changes of h (default -0.02 0 0.02)")
    ap.add_argument("--cfl", nargs="+", type=float, default=[0.3, 0.25], help="CFL factors (default 0.3 0.25)")
    ap.add_argument("--radius", type=float, default=20.0)
    ap.add_argument("--end-time", type=float, default=40.0)
    ap.add_argument("--pair-loop", default="symmetric")
    ap.add_argument("--extra-arg", action="append", default=["--dt-min=1e-10", "--freeze-below-dt-min"],
                    help="more lassig arguments (default: --dt-min=1e-10 --freeze-below-dt-min)")
    ap.add_argument("--build-dir", default=os.path.join(lr.REPO, "build"))
    ap.add_argument("--out", required=True, help="directory for the runs' JSON")
    try:
        a = ap.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 1
    try:
        exe = lr.lassig_path(a.build_dir)
        exp = lr.load_experiments(lr.EXPERIMENTS)
    except lr.BadInput as e:
        print(f"lassig_ensemble: {e}", file=sys.stderr)
        return 1
    if not (0 < a.h <= 1.0) or any(not (-0.5 < f < 0.5) for f in a.h_factors) or any(not (1e-3 <= c <= 1) for c in a.cfl):
        print("lassig_ensemble: --h must be in (0, 1] mm, --h-factors in (-0.5, 0.5), --cfl in [0.001, 1]", file=sys.stderr)
        return 1
    os.makedirs(a.out, exist_ok=True)
    print(f"# Lässig {a.model}: scatter over h = {a.h} mm x (1 + f), f in {a.h_factors}, and CFL in {a.cfl}\n")
    print(f"radius {lr.num(a.radius)} mm, end {lr.num(a.end_time)} us, pair loop {a.pair_loop}, "
          f"extra arguments {' '.join(a.extra_arg)}; lassig SHA-256 {lr.sha256(exe)[:16]}\n")
    print("| v0 [m/s] | runs | perforated | v_res mean +- sd (se) [m/s] | v_front mean +- sd (se) [m/s] "
          "| px_impactor mean +- sd [kg m/s] | experiment | error of the mean | runs' v_res [m/s] |")
    print("|---:|---:|---:|---|---|---|---|---:|---|")
    for v0 in a.velocities:
        res = []
        for f in a.h_factors:
            for c in a.cfl:
                try:
                    res.append(run_one(exe, a, v0, a.h * (1.0 + f), c))
                except RuntimeError as e:
                    print(f"lassig_ensemble: {e}", file=sys.stderr)
                    return 2
        vr = stats([r["v_res_mps"] for r in res])
        vf = stats([r["v_front_mps"] for r in res])
        px = stats([r["px_impactor_kgms"] for r in res])
        perf = sum(1 for r in res if r["perforated"])
        e = lr.near(exp, v0)
        key = lr.measure_key(v0)
        if e is None:
            ex, err = "-", "-"
        elif e[1]:
            mean = vr[0] if key == "v_res_mps" else vf[0]
            ex = f"{lr.num(e[0])} ({key})"
            err = f"{100.0 * (mean - e[0]) / e[0]:+.1f}%"
        else:
            ex, err = "not perforated", f"{perf} of {len(res)} perforated"
        each = ", ".join("%.0f" % r["v_res_mps"] for r in res)
        print(f"| {lr.num(v0)} | {len(res)} | {perf} | {vr[0]:.0f} +- {vr[1]:.0f} ({vr[2]:.0f}) "
              f"| {vf[0]:.0f} +- {vf[1]:.0f} ({vf[2]:.0f}) | {px[0]:.4f} +- {px[1]:.4f} | {ex} | {err} | {each} |")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
