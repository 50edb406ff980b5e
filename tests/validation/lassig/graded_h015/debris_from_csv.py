#!/usr/bin/env python3
"""Where the Lässig debris is, from a final state written by `lassig --csv FILE`.

Recomputes lassig's debris (impactor material and target material detached from the plate, behind the
rear face, moving forward) with either linking rule of the target's friends-of-friends, and prints the
detached target mass by radius and by axial velocity, and the 95th mass percentile of the debris
velocity (lassig's v_front):

  python3 debris_from_csv.py --link h0 --h0 0.15 FILE.csv   # 1.5 x h0 for all (lassig before 2026-12-23)
  python3 debris_from_csv.py --link h FILE.csv              # 1.5 x each particle's current h (since)

(With --link h0 a graded lattice's coarse particles, beyond --fine-radius, link at 1.5 x min(h, 4 h0):
their own spacing, which the CSV does not hold, within the intact plate.) Pure Python, no numpy:
a grid of cells one linking length wide.
"""
import argparse
import collections
import csv


def load(path):
    with open(path) as f:
        return [(int(d["body"]), float(d["x_m"]), float(d["y_m"]), float(d["vx_mps"]), float(d["m_kg"]),
                 float(d["h_m"])) for d in csv.DictReader(f)]


def fof(pts, link):
    """Union-find over pairs within max(link_i, link_j); returns a root per point."""
    size = max(link)
    cells = collections.defaultdict(list)
    for i, (x, r) in enumerate(pts):
        cells[(int(x // size), int(r // size))].append(i)
    parent = list(range(len(pts)))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for (cx, cr), idx in cells.items():
        for dx in (-1, 0, 1):
            for dr in (-1, 0, 1):
                other = cells.get((cx + dx, cr + dr))
                if not other:
                    continue
                for i in idx:
                    xi, ri = pts[i]
                    for j in other:
                        if j <= i:
                            continue
                        l = max(link[i], link[j])
                        if (xi - pts[j][0]) ** 2 + (ri - pts[j][1]) ** 2 <= l * l:
                            a, b = find(i), find(j)
                            if a != b:
                                parent[max(a, b)] = min(a, b)
    return [find(i) for i in range(len(pts))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--link", choices=["h0", "h"], default="h")
    ap.add_argument("--h0", type=float, default=0.15, help="fine spacing [mm] (--link h0)")
    ap.add_argument("--fine-radius", type=float, default=1e9, help="graded lattice: end of the fine zone [mm]")
    ap.add_argument("--thickness", type=float, default=15.0, help="target thickness [mm]")
    a = ap.parse_args()
    T, h0, rf = a.thickness * 1e-3, a.h0 * 1e-3, a.fine_radius * 1e-3
    for path in a.csv:
        rows = load(path)
        tgt = [r for r in rows if r[0] == 1]
        if a.link == "h":
            link = [1.5 * r[5] for r in tgt]
        else:
            link = [1.5 * (h0 if r[2] < rf else min(r[5], 4 * h0)) for r in tgt]
        lab = fof([(r[1], r[2]) for r in tgt], link)
        mass = collections.Counter()
        for r, l in zip(tgt, lab):
            mass[l] += r[4]
        plate = mass.most_common(1)[0][0]
        debris, by_r, by_v = [], collections.Counter(), collections.Counter()
        for r, l in zip(tgt, lab):
            if r[1] > T and r[3] > 0 and l != plate:
                debris.append((r[3], r[4]))
                by_r[int(r[2] * 1e3 // 5) * 5] += r[4]
                by_v[int(r[3] // 250) * 250] += r[4]
        imp = [(r[3], r[4]) for r in rows if r[0] == 0 and r[1] > T and r[3] > 0]
        alld = sorted(debris + imp)
        total, acc, v95 = sum(m for _, m in alld), 0.0, float("nan")
        for v, m in alld:
            acc += m
            if acc >= 0.95 * total:
                v95 = v
                break
        print(f"{path} (--link {a.link}): detached target {sum(m for _, m in debris) * 1e3:.2f} g, "
              f"impactor behind the rear face {sum(m for _, m in imp) * 1e3:.3f} g, v_front {v95:.0f} m/s")
        print("  detached target mass [g] by radius [mm, 5 mm bins]:",
              {k: round(v * 1e3, 2) for k, v in sorted(by_r.items())})
        print("  detached target mass [g] by axial velocity [m/s, 250 m/s bins]:",
              {k: round(v * 1e3, 2) for k, v in sorted(by_v.items()) if v > 0})


if __name__ == "__main__":
    main()
