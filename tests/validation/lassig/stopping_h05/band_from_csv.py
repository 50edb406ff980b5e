#!/usr/bin/env python3
"""The thesis' residual-velocity band, from a state written by `lassig --csv FILE`.

Prints the large impactor fragments (>= 1% of the impactor's mass; friends-of-friends at 1.5 h, as lassig),
front first, and what lies in the 15 mm band ahead of the front one (moving forward, within 15 mm of the
axis), by body; its mass-weighted velocity is lassig's v_res:

  python3 band_from_csv.py --h 0.5 s3100_30.csv s3100_58.csv

Pure Python; the loader and the friends-of-friends are ../graded_h015/debris_from_csv.py's.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "graded_h015"))
from debris_from_csv import fof, load  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--h", type=float, required=True, help="lassig's --h [mm] (the impactor's linking is 1.5 h)")
    ap.add_argument("csv", nargs="+")
    a = ap.parse_args()
    for path in a.csv:
        rows = load(path)  # (body, x, r, vx, m, h)
        imp = [p for p in rows if p[0] == 0]
        root = fof([(p[1], p[2]) for p in imp], [1.5 * a.h * 1e-3] * len(imp))
        m_imp = sum(p[4] for p in imp)
        frags = {}
        for p, k in zip(imp, root):
            f = frags.setdefault(k, [0.0, 0.0, 0.0, 0])
            f[0] += p[4]
            f[1] += p[4] * p[1]
            f[2] += p[4] * p[3]
            f[3] += 1
        large = sorted(((f[1] / f[0], f[0] / m_imp, f[2] / f[0], f[3]) for f in frags.values() if f[0] >= 0.01 * m_imp),
                       reverse=True)
        print(path)
        for x, share, v, n in large[:6]:
            print(f"  fragment at x {x * 1e3:.1f} mm: {share:.3f} of the impactor, {v:.0f} m/s, {n} particles")
        xf = large[0][0]
        band = [p for p in rows if p[3] > 0 and xf <= p[1] <= xf + 15e-3 and p[2] <= 15e-3]
        for body, name in ((0, "impactor"), (1, "target")):
            b = [p for p in band if p[0] == body]
            if b:
                m = sum(p[4] for p in b)
                print(f"  band, {name}: {m * 1e3:.3g} g at {sum(p[4] * p[3] for p in b) / m:.0f} m/s "
                      f"({min(p[3] for p in b):.0f}-{max(p[3] for p in b):.0f})")
        m = sum(p[4] for p in band)
        print(f"  v_res {sum(p[4] * p[3] for p in band) / m:.0f} m/s" if m > 0 else "  v_res: band empty")


if __name__ == "__main__":
    main()
