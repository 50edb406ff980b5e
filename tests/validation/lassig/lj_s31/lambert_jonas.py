#!/usr/bin/env python3
"""Fit the Lambert-Jonas (Recht-Ipson, p = 2) ballistic curve to residual velocities and compare its extrapolation.

Usage:
  /usr/bin/python3 lambert_jonas.py [--hvi LABEL=FILE[,FILE...]] ... [--measure compared|v_res] [--min-v0 V]
                                    [--fit-below V] [--png OUT]

The curve is v_r = a * sqrt(v0^2 - v_bl^2) for v0 > v_bl, else 0 (Recht & Ipson 1963; Lambert & Jonas 1976
with p = 2). Its two constants have a reading: a is the share of the impactor's speed left after it has shared
its momentum with the plug it pushes out (a = m_p / (m_p + m_plug) in the plug model), v_bl the ballistic limit.
Fitted by least squares in v_r: for each v_bl on a 1 m/s grid, a is the linear least-squares value; the pair
with the smallest residual wins. v_bl is confined to the bracket the data give: at or above the highest speed
that did not perforate (below the lowest fitted speed) and below the lowest fitted speed; a fit whose v_bl sits
on the lower end says so ("at its bound"): without the bound it would go lower. The fitted v_bl is the curve's,
not necessarily the data set's ballistic limit: a set that perforates below --min-v0 has its lower speeds
listed against the curves, not fitted.

Data sets:
  - the experiment, from the project's data directory (../shared/data beside the repository, else
    tests/validation/data/): lassig2014_hb26_experiments.csv, its v_res_mps as tabulated (the peak debris
    velocity at 5370 and 6591 m/s);
  - the thesis' Autodyn DM2 (h = 0.15 mm) and DM1 (h = 0.10 mm), thesis_autodyn_residual_velocity.csv's
    v_res_mps as tabulated;
  - each --hvi LABEL=FILE,...: lassig --json outputs (or a lassig_report.py results.csv; globs allowed), with
    `perforated`. --measure compared (default) takes the report's compared measure, v_res below 5000 m/s and
    v_front above; --measure v_res takes v_res at every speed.

--min-v0 (default 3100): fit only speeds from here up (the experiment perforated from 3100 m/s).
--fit-below V (default 6000): also fit each set on its points below V only and print what that curve predicts
  at the points above: how far a point lies off the curve the lower speeds give.
"""
import argparse
import glob
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(os.path.dirname(HERE)))
import lassig_report as lr  # noqa: E402  (the data files, their readers and the compared-measure rule)


def experiment():
    pts, stopped = [], []
    for v0, (vr, perf) in sorted(lr.load_experiments(lr.EXPERIMENTS).items()):
        (pts if perf else stopped).append((v0, vr))
    return pts, [v for v, _ in stopped]


def thesis(model, h):
    """The thesis' Autodyn runs of one card at one h; a zero v_res counts as not perforated."""
    pts, stopped = [], []
    by_h = lr.load_thesis(lr.THESIS).get(model, {})
    for v0, (vr, _) in sorted(next((d for k, d in by_h.items() if abs(k - h) < 1e-9), {}).items()):
        (pts if vr > 0 else stopped).append((v0, vr))
    return pts, [v for v, _ in stopped]


def fail(msg):
    sys.exit(f"lambert_jonas.py: {msg}")


def hvi(label, files, measure):
    pts, stopped = [], []
    for pattern in files:
        paths = sorted(glob.glob(pattern))
        if not paths:
            fail(f"--hvi {label}: no file matches {pattern!r}")
        for path in paths:
            try:
                if path.endswith(".csv"):
                    recs = lr.read_commented_csv(path, f"--hvi {label}")
                else:
                    with open(path) as f:
                        j = json.load(f)
                    recs = [j.get("result", j)]
            except (OSError, ValueError, lr.BadInput) as e:
                fail(f"--hvi {label}: cannot read {path}: {e}")
            for r in recs:
                try:
                    v0 = float(r["velocity_mps"])
                    perf = str(r["perforated"]).lower() == "true"
                    key = lr.measure_key(v0) if measure == "compared" else "v_res_mps"
                    raw = r[key]
                except (KeyError, TypeError, ValueError) as e:
                    fail(f"--hvi {label}: {path} is not a lassig result ({e})")
                if perf and raw in (None, ""):
                    fail(f"--hvi {label}: {path} at {v0:g} m/s is perforated but has no {key}")
                (pts if perf else stopped).append((v0, float(raw or 0.0)))
    return sorted(pts), stopped


def fit(pts, lo):
    """Least-squares (a, v_bl, rms) with v_bl in [lo, min v0)."""
    hi = min(v for v, _ in pts)
    best = None
    vbl = lo
    while vbl < hi:
        f = [math.sqrt(v * v - vbl * vbl) for v, _ in pts]
        a = sum(fi * r for fi, (_, r) in zip(f, pts)) / sum(fi * fi for fi in f)
        rms = math.sqrt(sum((a * fi - r) ** 2 for fi, (_, r) in zip(f, pts)) / len(pts))
        if best is None or rms < best[2]:
            best = (a, vbl, rms)
        vbl += 1.0
    return best


def curve(a, vbl, v):
    return a * math.sqrt(v * v - vbl * vbl) if v > vbl else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hvi", action="append", default=[], metavar="LABEL=FILE[,FILE...]")
    ap.add_argument("--measure", choices=["compared", "v_res"], default="compared")
    ap.add_argument("--min-v0", type=float, default=3100.0)
    ap.add_argument("--fit-below", type=float, default=6000.0)
    ap.add_argument("--png")
    a = ap.parse_args()
    try:
        sets = [("experiment", *experiment()), ("thesis Autodyn DM2 h0.15", *thesis("DM2", 0.15)),
                ("thesis Autodyn DM1 h0.10", *thesis("DM1", 0.10))]
    except lr.BadInput as e:
        fail(str(e))
    for spec in a.hvi:
        if "=" not in spec:
            sys.exit(f"lambert_jonas.py: --hvi {spec!r}: expected LABEL=FILE[,FILE...]")
        label, files = spec.split("=", 1)
        sets.append((label, *hvi(label, files.split(","), a.measure)))
    rule = (f"v_res below {lr.FRONT_MEASURE_FROM_MPS:g} m/s, v_front above" if a.measure == "compared"
            else "v_res at every speed")
    fits, tails, lines = [], [], []
    for label, pts, stopped in sets:
        tails += [(label, v, r, True) for v, r in pts if v < a.min_v0]
        tails += [(label, v, 0.0, False) for v in stopped if v < a.min_v0]
        pts = [p for p in pts if p[0] >= a.min_v0]
        if not pts:
            fail(f"{label}: no perforated point at or above --min-v0 {a.min_v0:g} m/s to fit")
        lo = max([v for v in stopped if v < min(v for v, _ in pts)], default=0.0)
        aa, vbl, rms = fit(pts, lo)
        low = [p for p in pts if p[0] < a.fit_below]
        high = [p for p in pts if p[0] >= a.fit_below]
        extra = "—"
        pred = "—"
        low_fit = None
        if len(low) >= 2 and high:
            la, lv, _ = fit(low, lo)
            low_fit = (la, lv)
            extra = f"{la:.3f}, {lv:.0f}" + (" (v_bl at its bound)" if lv == lo else "")
            pred = "; ".join(f"{v:.0f}: {curve(la, lv, v):.0f} / {r:.0f} ({(r / curve(la, lv, v) - 1) * 100:+.1f}%)"
                             for v, r in high)
        bound = " (at its bound)" if vbl == lo else ""
        lines.append(f"| {label} | {len(pts)} | {aa:.3f} | {vbl:.0f}{bound} | {rms:.0f} | {extra} | {pred} |")
        fits.append((label, pts, aa, vbl, low_fit))
    print(f"Recht-Ipson / Lambert-Jonas p = 2 fits, speeds >= {a.min_v0:g} m/s (hvi: {rule}; experiment and "
          "thesis: their tables' v_res)\n")
    print("| data | points | a | v_bl [m/s] | rms [m/s] | fitted below "
          f"{a.fit_below:g} m/s: a, v_bl | that curve at the points above: predicted / measured |")
    print("|---|---:|---:|---:|---:|---|---|")
    print("\n".join(lines))
    if tails:
        print(f"\nBelow {a.min_v0:g} m/s (not fitted) against each set's two curves:\n")
        print(f"| data | v0 [m/s] | perforated | measured [m/s] | curve of all points [m/s] | "
              f"curve below {a.fit_below:g} m/s [m/s] |")
        print("|---|---:|---|---:|---:|---:|")
        by = {f[0]: f for f in fits}
        for label, v, r, perf in sorted(tails, key=lambda t: (t[0], t[1])):
            _, _, aa, vbl, low_fit = by[label]
            low = f"{curve(*low_fit, v):.0f}" if low_fit else "—"
            print(f"| {label} | {v:.0f} | {'yes' if perf else 'no'} | {r:.0f} | {curve(aa, vbl, v):.0f} | {low} |")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for i, (label, pts, aa, vbl, low_fit) in enumerate(fits):
            c = f"C{i}"
            ax.plot([v for v, _ in pts], [r for _, r in pts], "o", color=c, label=label)
            tail = [(v, r) for lab, v, r, _ in tails if lab == label]
            if tail:
                ax.plot([v for v, _ in tail], [r for _, r in tail], "o", mfc="none", color=c)
            la, lv = low_fit or (aa, vbl)
            xs = [lv + k * (8200 - lv) / 200 for k in range(201)]
            ax.plot(xs, [curve(la, lv, x) for x in xs], "--" if low_fit else "-", color=c, lw=0.8)
        ax.set_xlabel("impact velocity v0 [m/s]")
        ax.set_ylabel("residual velocity [m/s]" + (f" (hvi: v_front above {lr.FRONT_MEASURE_FROM_MPS:g} m/s)"
                                                  if a.measure == "compared" else ""))
        ax.set_title(f"15 mm HB26, 6 mm Al sphere: Recht-Ipson curves (p = 2) fitted {a.min_v0:g}-{a.fit_below:g} m/s",
                     fontsize=9)
        ax.text(0.99, 0.02, f"dashed: the fit below {a.fit_below:g} m/s, extended; open: below {a.min_v0:g} m/s, "
                "not fitted", transform=ax.transAxes, ha="right", fontsize=7)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.png, dpi=120)
        print(f"\nchart: {a.png}")


if __name__ == "__main__":
    main()
