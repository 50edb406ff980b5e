#!/usr/bin/python3
"""Speed-accuracy chart of the Laessig DM2 cases (issue 6 item 5): wall time
against the error against experiment, one point per resolution.

Cases (issue 6): DM2 on 15 mm HB26 at 3100 m/s, error of `v_res_mps` against
the experiment's residual velocity, and at 6591 m/s, error of `v_front_mps`
against the experiment's debris-cloud velocity (the experiment could not
tell impactor and target fragments apart there), both from
../shared/data/lassig2014_hb26_experiments.csv. Each run is

    lassig --model DM2 --velocity V --h H --radius R --pair-loop P --json --quiet

to its stopping criterion or --end-time (default 40 us here, to keep the
sweep under half an hour; the CSV says which runs were stationary). Error = |hvi - experiment| /
experiment. A run that does not perforate has v_res = 0: error 100% at
3100 m/s, where the experiment perforated.

    /usr/bin/python3 bench/speed_accuracy_lassig.py [--exe build/examples/lassig]
        [--h 0.5 0.35 0.25] [--radius 20] [--end-time 40] [--out bench/speed_accuracy_lassig]
    /usr/bin/python3 bench/speed_accuracy_lassig.py --from-csv   # redraw only
    /usr/bin/python3 bench/speed_accuracy_lassig.py --from-csv --import-json RUN.json ...
        # add runs made elsewhere (lassig --json output, or a run record of
        # tests/validation/lassig_report.py with the output under "result"),
        # e.g. the h = 0.15 mm runs that take an hour each

--extra-arg=ARG (repeatable) passes ARG to every lassig run; the CSV's
`lassig_flags` column records the flags beyond those above, so points made
with different numerics (for example the erosion threshold --dt-min) are told
apart in the chart's labels.

writes OUT.csv (case, v0_mps, h_mm, radius_mm, particles, steps, wall_s,
measured_mps, experiment_mps, error, perforated, ...) and OUT.png. lassig's
DM2 default, h = 0.15 mm (the thesis' resolution), is marked when it is in
the sweep; the default sweep stops at 0.25 mm (an h = 0.15 mm run to 100 us
takes hours on 2 cores). Wall times are of one run each: quote ratios from
one sweep.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
EXPERIMENTS = os.path.join(HERE, "..", "..", "shared", "data", "lassig2014_hb26_experiments.csv")
CASES = ((3100.0, "v_res_mps"), (6591.0, "v_front_mps"))


def experiments(path):
    with open(path) as f:
        rows = [l for l in f if not l.startswith("#")]
    return {float(r["v0_mps"]): float(r["v_res_mps"]) for r in csv.DictReader(rows)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default="build/examples/lassig")
    ap.add_argument("--h", type=float, nargs="+", default=[0.5, 0.35, 0.25])
    ap.add_argument("--radius", type=float, default=20.0)
    ap.add_argument("--end-time", type=float, default=40.0, help="latest end of a run [us] (lassig's default is 100)")
    ap.add_argument("--default-h", type=float, default=0.15)
    ap.add_argument("--pair-loop", default="symmetric", choices=["gather", "symmetric"],
                    help="lassig --pair-loop (default symmetric: 1.6x faster, the same results to 1e-10 on 2 threads)")
    ap.add_argument("--experiments", default=EXPERIMENTS)
    ap.add_argument("--out", default="bench/speed_accuracy_lassig")
    ap.add_argument("--from-csv", action="store_true", help="redraw OUT.png from OUT.csv without running")
    ap.add_argument("--extra-arg", action="append", default=[], help="pass this argument to every lassig run")
    ap.add_argument("--import-json", nargs="+", default=[], help="add the rows of these lassig JSON outputs")
    ap.add_argument("--import-threads", type=int, default=1, help="OpenMP threads the imported runs used")
    ap.add_argument("--import-flags", default="", help="lassig flags of imported plain JSON outputs (for the labels)")
    a = ap.parse_args()
    exp = experiments(a.experiments)
    rows = []
    if a.from_csv:
        with open(a.out + ".csv") as f:
            rows = list(csv.DictReader(f))
        for r in rows:
            for k, dflt in (("lassig_flags", ""), ("threads", "2")):  # columns added 2026-12-22
                if r.get(k) is None:
                    r[k] = dflt
    for path in a.import_json:
        with open(path) as f:
            d = json.load(f)
        flags = a.import_flags
        if "result" in d:  # a run record of tests/validation/lassig_report.py
            cmd = d.get("command", [])
            flags = " ".join(x for x in cmd if x.startswith("--dt-min") or x.startswith("--freeze") or
                             x.startswith("--cfl") or x.startswith("--integrator"))
            d = d["result"]
        flags = d.get("lassig_flags", flags)
        if "--dt-min" not in flags and d.get("dt_min_s") is not None:  # lassig's own default, which it reports
            flags = (flags + " --dt-min=%.3g" % d["dt_min_s"] +
                     (" --freeze-below-dt-min" if d.get("freeze_below_dt_min") else "")).strip()
        for v0, key in CASES:
            if abs(float(d["velocity_mps"]) - v0) < 1e-9 and d.get("model") == "DM2":
                rows = [r for r in rows if not (abs(float(r["v0_mps"]) - v0) < 1e-9 and
                                                abs(float(r["h_mm"]) - float(d["h_mm"])) < 1e-9 and
                                                r.get("lassig_flags", "") == flags)]
                rows.append(row(d, v0, key, exp[v0], float(d.get("radius_mm", a.radius)), float("nan"), flags,
                                a.import_threads))
    if a.from_csv or a.import_json:
        if a.import_json:
            write(rows, a.out + ".csv")
        draw(rows, a)
        return
    flags = " ".join(a.extra_arg)
    threads = int(os.environ.get("OMP_NUM_THREADS", os.cpu_count() or 1))
    for v0, key in CASES:
        for h in sorted(a.h, reverse=True):
            cmd = [a.exe, "--model", "DM2", "--velocity", str(v0), "--h", str(h), "--radius", str(a.radius),
                   "--end-time", str(a.end_time), "--pair-loop", a.pair_loop, "--json", "--quiet"] + a.extra_arg
            print("running", " ".join(cmd), file=sys.stderr, flush=True)
            d = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
            rows.append(row(d, v0, key, exp[v0], a.radius, a.end_time, flags, threads))
            print("  %s = %.0f m/s (experiment %.0f), %d particles, %d steps, %.1f s" %
                  (key, d[key], exp[v0], d["particles"], d["steps"], d["wall_s"]), file=sys.stderr, flush=True)
            write(rows, a.out + ".csv")
    draw(rows, a)


def row(d, v0, key, ref, radius, end_time, flags, threads):
    """One CSV row from a lassig JSON output `d` (a null measure counts as 0)."""
    m = d[key] if d[key] is not None else 0.0
    return dict(case=key, v0_mps=v0, h_mm=d["h_mm"], radius_mm=radius, end_time_us=end_time, time_us=d["time_us"],
                stationary=str(d["stationary"]).lower(), particles=d["particles"], steps=d["steps"],
                wall_s=d["wall_s"], measured_mps=m, experiment_mps=ref, error=abs(m - ref) / ref,
                perforated=str(d["perforated"]).lower(), capped_kinetic_energy_J=d["capped_kinetic_energy_J"],
                lassig_flags=flags, threads=threads)


def write(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def draw(rows, a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for v0, key in CASES:
        pts = sorted((float(r["wall_s"]), float(r["error"]), float(r["h_mm"]), r.get("lassig_flags") or "",
                      int(r.get("threads") or 2), float(r["radius_mm"])) for r in rows if float(r["v0_mps"]) == v0)
        if not pts:
            continue
        ax.plot([p[0] for p in pts], [100 * p[1] for p in pts], "o-", label="DM2 %.0f m/s: %s" % (v0, key))
        for w, e, h, fl, th, rad in pts:
            dtm = [x.split("=", 1)[1] for x in fl.split() if x.startswith("--dt-min=")]
            label = ("h=%g" % h + (" R=%g" % rad if abs(rad - a.radius) > 1e-9 else "") +
                     (" dt_min %s" % dtm[0] if dtm else "") + (" (%d thread%s)" % (th, "s" * (th > 1)) if th != 2 else ""))
            ax.annotate(label, (w, 100 * e), textcoords="offset points", xytext=(4, 4), fontsize=8)
            if abs(h - a.default_h) < 1e-9:
                ax.plot([w], [100 * e], "s", ms=12, mfc="none", mec="k")
    ax.set_xscale("log")
    ax.set_xlabel("wall time of the run [s] (one run each; 2 threads unless labelled)")
    ax.set_ylabel("error against experiment [%]")
    have_default = any(abs(float(r["h_mm"]) - a.default_h) < 1e-9 for r in rows)
    note = ("square: h = %g mm, lassig's DM2 default (the thesis' resolution)" % a.default_h if have_default else
            "lassig's DM2 default h = %g mm (the thesis' resolution) is not in this sweep" % a.default_h)
    ax.set_title("Laessig HB26 15 mm, DM2: speed against accuracy\n(%s)" % note, fontsize=10)
    ax.axhline(10, color="grey", ls=":", lw=1)
    ax.text(ax.get_xlim()[0], 10.5, " issue 5 target: 10%", fontsize=8, color="grey")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out + ".png", dpi=120)
    print("wrote", a.out + ".png", file=sys.stderr)


if __name__ == "__main__":
    main()
