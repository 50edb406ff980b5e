#!/usr/bin/env python3
"""When and where the Lässig target's fastest particle gets its speed (the v_peak study, issue 5).

Runs `lassig --run-to-end --end-time T --csv` for each time T and prints, for the target material within
--r-max of the axis: the fastest particle (vx, x, r), the largest vx in each 1.5 mm slab through the
thickness (the shock's particle velocity as it crosses the plate, and the rear face after breakout),
and the largest pressure.

  OMP_NUM_THREADS=2 /usr/bin/python3 tests/validation/lassig/v_peak/breakout.py --lassig build/examples/lassig \
      --velocity 5370 --h 0.5 --times 1.2 1.6 2.0 2.4 3.0 4.0

Needs numpy (/usr/bin/python3 on Debian with python3-numpy).
"""
import argparse
import os
import subprocess
import tempfile

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lassig", default="build/examples/lassig")
    ap.add_argument("--model", default="DM2")
    ap.add_argument("--velocity", type=float, default=5370)
    ap.add_argument("--h", type=float, default=0.5)
    ap.add_argument("--thickness", type=float, default=15.0)
    ap.add_argument("--times", type=float, nargs="+", required=True, help="[us]")
    ap.add_argument("--r-max", type=float, default=1.5, help="[mm]")
    ap.add_argument("--slab", type=float, default=1.5, help="[mm]")
    a = ap.parse_args()
    edges = np.arange(0.0, a.thickness + 6 * a.slab, a.slab)
    print("slabs [mm]: " + " ".join("%g" % e for e in edges[:-1]))
    with tempfile.TemporaryDirectory() as tmp:
        for t in a.times:
            path = os.path.join(tmp, "s.csv")
            subprocess.run([a.lassig, "--model", a.model, "--velocity", str(a.velocity), "--h", str(a.h),
                            "--thickness", str(a.thickness), "--end-time", str(t), "--run-to-end", "--csv", path,
                            "--quiet"], check=True, stdout=subprocess.DEVNULL)
            d = np.genfromtxt(path, delimiter=",", names=True)
            tg = d[(d["body"] == 1) & (d["y_m"] < a.r_max * 1e-3)]
            i = int(np.argmax(tg["vx_mps"]))
            x = tg["x_m"] * 1e3
            prof = []
            for lo, hi in zip(edges[:-1], edges[1:]):
                s = (x >= lo) & (x < hi)
                prof.append("%5.0f" % tg["vx_mps"][s].max() if s.any() else "    -")
            print("t %5.2f us: fastest vx %5.0f m/s at x %6.2f mm, r %5.2f mm; max p %5.1f GPa; slab max vx: %s"
                  % (t, tg["vx_mps"][i], x[i], tg["y_m"][i] * 1e3, tg["p_Pa"].max() / 1e9, " ".join(prof)))


if __name__ == "__main__":
    main()
