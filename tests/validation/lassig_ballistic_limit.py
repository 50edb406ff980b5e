#!/usr/bin/python3
"""Ballistic limit of a Lässig target by bisection over the impact speed.

Runs `lassig` (6 mm Al 1100-O sphere, 2D axisymmetric) for one card and
target thickness, first at --low (must not perforate) and --high (must
perforate), then halves the bracket until it is at most --tolerance wide
(default 50 m/s), deciding each run by `perforated` in lassig's JSON
(defined in the header of examples/lassig.cpp: a large impactor fragment is
behind the target's rear face and moves forward). Runs are sequential (lassig
uses every core through OpenMP). Run from the repository root:

    /usr/bin/python3 tests/validation/lassig_ballistic_limit.py --model DM2 \\
        --low 2000 --high 3200 --json

quick check (seconds; coarse, the numbers mean nothing):

    /usr/bin/python3 tests/validation/lassig_ballistic_limit.py --model DM2 \\
        --low 2000 --high 6000 --h 1.0 --radius 10 --end-time 5 --tolerance 500

--h, --radius, --end-time, --pair-loop and repeated --set NAME=VALUE are
passed to lassig (default: lassig's own, the thesis' resolution, which takes
hours per run on 2 cores); --extra-arg ARG passes anything else. Progress
goes to stderr. With --json, stdout gets one JSON object on one line:
model, thickness_mm, v_no_perforation_mps, v_perforation_mps (the final
bracket), tolerance_mps, h_mm, radius_mm, runs (list of {velocity_mps,
perforated, v_res_mps, wall_s, time_us, impactor_in_flight}, in the order
run) and wall_s (of the whole search). Without --json a one-line summary.

The bisection assumes perforation is monotonic in the speed; a run that ends
not perforated while a large impactor fragment still moves forward inside
the target (impactor_in_flight) is reported on stderr: its end time may be too
short to decide.

Exit status: 0 bracket found, 1 bad input (also: --low perforates or --high
does not, a missing lassig binary, an input lassig rejects), 2 a lassig run
failed (its message on stderr), 130 interrupted.
"""
import argparse
import json
import math
import os
import shlex
import sys
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lassig_report as lr  # noqa: E402


class RunFailed(Exception):
    pass


def parse_args(argv):
    ap = lr.Parser(prog="lassig_ballistic_limit.py", description=__doc__,
                   formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="DM2", help="target card (default DM2)")
    ap.add_argument("--thickness", type=float, default=15.0, help="target thickness [mm] (default 15)")
    ap.add_argument("--low", type=float, required=True, help="a speed that does not perforate [m/s]")
    ap.add_argument("--high", type=float, required=True, help="a speed that perforates [m/s]")
    ap.add_argument("--tolerance", type=float, default=50.0, help="final bracket width [m/s] (default 50)")
    ap.add_argument("--h", type=float, help="lassig --h [mm] (default: lassig's)")
    ap.add_argument("--radius", type=float, help="lassig --radius [mm] (default: lassig's)")
    ap.add_argument("--end-time", type=float, help="lassig --end-time [us] (default: lassig's)")
    ap.add_argument("--pair-loop", help="lassig --pair-loop (default: lassig's)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="lassig --set (repeatable)")
    ap.add_argument("--extra-arg", action="append", default=[], metavar="ARG",
                    help="any other lassig argument, e.g. --extra-arg=--impactor-strength-scale=2")
    ap.add_argument("--build-dir", default=os.path.join(lr.REPO, "build"), help="CMake build directory (default: build)")
    ap.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    ap.add_argument("--progress-every", type=float, default=30.0, metavar="S",
                    help="forward lassig's progress line at most every S seconds (negative: never; default 30)")
    a = ap.parse_args(argv)
    if not a.model.replace("_", "").isalnum():
        ap.error(f"--model: {a.model!r} is not a card name")
    for opt in ("thickness", "low", "high", "tolerance", "h", "radius", "end_time"):
        v = getattr(a, opt)
        if v is not None and not (math.isfinite(v) and v > 0):
            ap.error(f"--{opt.replace('_', '-')}: {v} must be positive")
    if a.high <= a.low:
        ap.error(f"--high ({lr.num(a.high)}) must be above --low ({lr.num(a.low)})")
    try:
        lr.check_sets(a.set)
        lr.check_extra_args(a.extra_arg)
    except lr.BadInput as e:
        ap.error(str(e))
    return a


def main(argv):
    a = parse_args(argv)
    lr.interrupt_on_sigterm()
    t0 = time.monotonic()
    runs = []
    info = {}
    mapping = {"model": "--model", "velocity": "--low/--high", "thickness": "--thickness", "h": "--h",
               "radius": "--radius", "end-time": "--end-time", "pair-loop": "--pair-loop"}

    def run(v):
        cmd = ([exe, "--model", a.model, "--velocity", lr.num(v), "--thickness", lr.num(a.thickness)] +
               lr.pass_through(a) + ["--json"])
        label = f"{a.model} {lr.num(v)} m/s"
        print(f"[run {len(runs) + 1}] {label}: {shlex.join(cmd)}", file=sys.stderr, flush=True)
        rc, out, last, wall = lr.run_lassig(cmd, label, None, a.progress_every)
        if rc == 1:
            opt = lr.lassig_message_to_option(last, mapping)
            if opt is None and f"{a.model}." in last:
                opt = "--set"
            raise lr.BadInput((f"{opt}: " if opt else "") + f"lassig rejected the input: {last}")
        if rc != 0:
            raise RunFailed(f"lassig run at {lr.num(v)} m/s failed ({lr.describe_exit(rc)}): {last}")
        try:
            r = json.loads(out.strip().splitlines()[-1])
        except (ValueError, IndexError):
            raise RunFailed(f"lassig run at {lr.num(v)} m/s: exit 0 but no JSON object on stdout")
        info.setdefault("h_mm", r.get("h_mm"))
        info.setdefault("radius_mm", r.get("radius_mm"))
        perf = bool(r.get("perforated"))
        runs.append({"velocity_mps": v, "perforated": perf, "v_res_mps": r.get("v_res_mps"),
                     "wall_s": r.get("wall_s"), "time_us": r.get("time_us"),
                     "impactor_in_flight": r.get("impactor_in_flight")})
        print(f"[run {len(runs)}] {label}: perforated {lr.yes_no(perf)}, v_res {lr.fmt(r.get('v_res_mps'))} m/s, "
              f"t = {lr.fmt(r.get('time_us'), 1)} us, wall {wall:.1f} s", file=sys.stderr, flush=True)
        if lr.inconclusive(r):
            print(f"  warning: at {lr.num(v)} m/s a large impactor fragment still moves forward inside the target "
                  f"at the end ({lr.fmt(r.get('time_us'), 1)} us): raise --end-time to decide", file=sys.stderr)
        return perf

    try:
        exe = lr.lassig_path(a.build_dir)
        low, high = a.low, a.high
        if run(low):
            raise lr.BadInput(f"--low: {lr.num(low)} m/s already perforates; choose a lower --low")
        if not run(high):
            raise lr.BadInput(f"--high: {lr.num(high)} m/s does not perforate; choose a higher --high")
        while high - low > a.tolerance:
            mid = 0.5 * (low + high)
            if a.tolerance >= 2.0:
                mid = float(round(mid))
            if not (low < mid < high):
                break
            if run(mid):
                high = mid
            else:
                low = mid
            print(f"  bracket: {lr.num(low)} (no) - {lr.num(high)} (yes) m/s", file=sys.stderr, flush=True)
    except lr.BadInput as e:
        print(f"lassig_ballistic_limit.py: bad input: {e}", file=sys.stderr)
        return 1
    except RunFailed as e:
        print(f"lassig_ballistic_limit.py: run failed: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("lassig_ballistic_limit.py: interrupted", file=sys.stderr)
        return 130
    wall = time.monotonic() - t0
    # Non-monotonic results: a perforating run below a non-perforating one.
    if any(r["perforated"] and any(not q["perforated"] and q["velocity_mps"] > r["velocity_mps"] for q in runs)
           for r in runs):
        print("  warning: perforation is not monotonic in the speed over these runs", file=sys.stderr)
    res = {"model": a.model, "thickness_mm": a.thickness, "v_no_perforation_mps": low, "v_perforation_mps": high,
           "tolerance_mps": a.tolerance, "h_mm": info.get("h_mm"), "radius_mm": info.get("radius_mm"), "runs": runs,
           "wall_s": wall}
    summary = (f"{a.model} {lr.num(a.thickness)} mm: ballistic limit between {lr.num(low)} m/s (not perforated) and "
               f"{lr.num(high)} m/s (perforated), {len(runs)} runs, {wall:.1f} s")
    print(summary, file=sys.stderr)
    if a.json:
        print(json.dumps(res, separators=(",", ":")))
    else:
        print(summary)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
