#!/usr/bin/python3
"""Cross-section of a sparse reachable map around the right shoulder (the x-z slice of Lofaro et al. 2012).

Input is `throwkit srm export --csv` output (x,y,z,qw,qx,qy,qz,<joints>,sample; root-link frame) and the
shoulder position from `throwkit fk --json`. Points whose y lies in the slab [y_shoulder - slab/2,
y_shoulder + slab/2] are drawn in x-z relative to the shoulder; the paper showed X, Z in [-0.4, 0.4] m; the default window is +-0.6 m so the outer reach shows.
make_figure.sh beside this script runs the whole chain.

usage: cross_section.py --csv MAP.csv --fk FK.json --link Body_RSP [--info INFO.json] [--slab 0.02] -o OUT.png
"""
import argparse
import csv
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", required=True, help="throwkit srm export --csv output")
    ap.add_argument("--fk", required=True, help="throwkit fk --json output holding the shoulder link")
    ap.add_argument("--link", default="Body_RSP", help="shoulder link in the fk output (default Body_RSP)")
    ap.add_argument("--info", help="throwkit srm info --json output (for the caption)")
    ap.add_argument("--slab", type=float, default=0.02, help="slab thickness in y [m] (default 0.02)")
    ap.add_argument("--window", type=float, default=0.6, help="half-width of the x-z window [m] (default 0.6; the paper showed 0.4)")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()

    with open(a.fk) as f:
        shoulder = json.load(f)["links"][a.link]["position"]
    xs, zs, all_x, all_z = [], [], [], []
    with open(a.csv) as f:
        for row in csv.DictReader(f):
            x, y, z = float(row["x"]), float(row["y"]), float(row["z"])
            dx, dz = x - shoulder[0], z - shoulder[2]
            if abs(dx) <= a.window and abs(dz) <= a.window:
                all_x.append(dx)
                all_z.append(dz)
                if abs(y - shoulder[1]) <= a.slab / 2:
                    xs.append(dx)
                    zs.append(dz)

    fig, ax = plt.subplots(figsize=(6.4, 6.4))
    ax.scatter(all_x, all_z, s=0.3, c="0.85", lw=0, label="all stored points (projected)")
    ax.scatter(xs, zs, s=2.0, c="tab:blue", lw=0, label=f"|y - y_shoulder| <= {a.slab / 2:.3f} m")
    ax.plot([0], [0], "r+", ms=12, mew=2, label=f"shoulder ({a.link})")
    ax.set_xlim(-a.window, a.window)
    ax.set_ylim(-a.window, a.window)
    ax.set_aspect("equal")
    ax.set_xlabel("x - x_shoulder [m] (forward)")
    ax.set_ylabel("z - z_shoulder [m] (up)")
    title = "SRM cross-section about the right shoulder"
    if a.info:
        with open(a.info) as f:
            info = json.load(f)
        title += (f"\n{info['robot']} {info['group']}, ee {info['ee']}: {info['samples']:,} samples, "
                  f"{info['kept']:,} kept, d = {info['resolution']} m, K = {info['per_cell']}")
    ax.set_title(title, fontsize=10)
    ax.legend(loc="lower left", fontsize=8, markerscale=4)
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(a.output, dpi=150)
    print(f"{a.output}: {len(xs)} points in the slab, {len(all_x)} in the window")


if __name__ == "__main__":
    main()
