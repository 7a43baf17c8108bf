#!/usr/bin/python3
"""Figures of the walking module (issue 6), drawn from `throwkit walk` runs.

Usage (Debian's matplotlib lives in /usr/bin/python3):
    /usr/bin/python3 results/walking/plot_walking.py [--throwkit build/throwkit] [--out results/walking]

Every figure is regenerated from the CLI (no stored data):
  fourier_com_zmp.png   x(t), y(t) of CoM and ZMP for the natural-ZMP Fourier references without sigma
                        (Erbatur & Kurt Figs. 4-5) and with the Lanczos sigma d = 10 (Figs. 6-7), exact forms dashed
  lipm_straight_t.png   x(t), y(t) of CoM, ZMP and DCM of a Kajita 3D-LIPM straight walk (eq. 42 placement)
  lipm_straight_top.png top view of that walk: footprints, CoM and ZMP paths
  circle_top.png        the circle walk (20 steps of pi/10, Kajita Fig. 7), from rest to rest
  throw_step.png        the throwing step (left foot 10 cm forward, footholds kept): top view and x(t), y(t)
  swing_foot.png        swing-foot height against its forward travel (apex 0.02 m, zero speed at both ends)
"""

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def walk(throwkit, args, workdir, name):
    """Run `throwkit walk ARGS -o CSV --json`; return (summary dict, columns dict)."""
    path = os.path.join(workdir, name + ".csv")
    cmd = [throwkit, "walk"] + args + ["-o", path, "--json"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode not in (0, 1):
        sys.exit("failed: %s\n%s" % (" ".join(cmd), run.stderr))
    summary = json.loads(run.stdout)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for key in rows[0]:
        if key == "phase":
            cols[key] = np.array([r[key] for r in rows])
        else:
            cols[key] = np.array([float(r[key]) for r in rows])
    return summary, cols


def shade_phases(ax, summary):
    for p in summary["phases"]:
        if p["phase"] == "double":
            ax.axvspan(p["begin"], p["end"], color="0.92", lw=0)


def footprint(ax, x, y, yaw, foot, color, alpha=0.35):
    c, s = np.cos(yaw), np.sin(yaw)
    hl, hw = 0.5 * foot["length"], 0.5 * foot["width"]
    corners = [(-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw)]
    pts = [(x + c * a - s * b, y + s * a + c * b) for a, b in corners]
    ax.add_patch(Polygon(pts, closed=True, facecolor=color, edgecolor=color, alpha=alpha, lw=0.8))


def draw_feet(ax, summary):
    foot = summary["foot"]
    colors = {"left": "tab:blue", "right": "tab:red"}
    for side in ("left", "right"):
        f = summary["stance"][side]
        footprint(ax, f["x"], f["y"], f["yaw"], foot, colors[side], alpha=0.15)
    for f in summary["footsteps"]:
        footprint(ax, f["x"], f["y"], f["yaw"], foot, colors[f["side"]])


def top_view(ax, summary, cols, title):
    draw_feet(ax, summary)
    ax.plot(cols["zmp_x"], cols["zmp_y"], color="tab:green", lw=1.0, label="ZMP")
    ax.plot(cols["com_x"], cols["com_y"], color="k", lw=1.4, label="CoM")
    ax.plot(cols["dcm_x"], cols["dcm_y"], color="tab:orange", lw=0.8, ls=":", label="DCM")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title, fontsize=10)
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, lw=0.3)


def fourier_figure(throwkit, workdir, out):
    common = ["--generator", "fourier", "--steps", "4", "--rate", "500"]
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5), sharex=True)
    cases = [
        ("none", ["--sigma", "none", "--terms", "51"], "no sigma, N = 51 (Figs. 4-5)"),
        ("fixed", ["--sigma", "fixed", "--sigma-d", "10", "--terms", "101"],
         "Lanczos sigma d = 10, N = 101 (Figs. 6-7): double support 2T0/d = 0.3 s"),
    ]
    for row, (name, extra, label) in enumerate(cases):
        s, c = walk(throwkit, common + extra, workdir, "fourier_" + name)
        _, e = walk(throwkit, common + extra + ["--exact"], workdir, "fourier_exact_" + name)
        for col, axis in enumerate("xy"):
            ax = axes[row][col]
            shade_phases(ax, s)
            ax.plot(c["t"], c["zmp_" + axis], color="tab:green", lw=1.0, label="ZMP (series)")
            ax.plot(c["t"], c["com_" + axis], color="k", lw=1.4, label="CoM (series)")
            ax.plot(e["t"], e["zmp_" + axis], color="tab:green", lw=0.8, ls="--", alpha=0.7,
                    label="ZMP (exact%s)" % (", box-filtered" if name == "fixed" else ""))
            ax.plot(e["t"], e["com_" + axis], color="0.4", lw=0.8, ls="--", label="CoM (exact periodic)")
            ax.set_ylabel("%s [m]" % axis)
            ax.set_title("%s(t): %s" % (axis, label), fontsize=9)
            ax.grid(True, lw=0.3)
            if row == 1:
                ax.set_xlabel("t [s]")
            if row == 0 and col == 0:
                ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("Erbatur & Kurt natural ZMP references: T0 = 1.5 s, B = 0.105 m, b = 0.03 m, A = 0.05 m, "
                 "z_c = 0.7 m (grey = double support)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fourier_com_zmp.png"), dpi=90)
    plt.close(fig)


def lipm_straight(throwkit, workdir, out):
    s, c = walk(throwkit, ["--steps", "8"], workdir, "lipm_straight")
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for ax, axis in zip(axes, "xy"):
        shade_phases(ax, s)
        ax.plot(c["t"], c["zmp_" + axis], color="tab:green", lw=1.0, label="ZMP")
        ax.plot(c["t"], c["com_" + axis], color="k", lw=1.4, label="CoM")
        ax.plot(c["t"], c["dcm_" + axis], color="tab:orange", lw=0.8, ls=":", label="DCM")
        ax.set_ylabel("%s [m]" % axis)
        ax.grid(True, lw=0.3)
    axes[0].legend(fontsize=8, loc="upper left")
    axes[1].set_xlabel("t [s]")
    axes[0].set_title("Kajita 3D-LIPM, eq. 42 foot placement (a = 10, b = 1): z_c = 0.542 m, T_s = 0.4 s, "
                      "T_dbl = 0.1 s, s = 0.15 m\nstart and stop at rest (grey = double support; the ZMP jumps "
                      "in Kajita's constant-speed double support)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "lipm_straight_t.png"), dpi=90)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(10, 3.2))
    top_view(ax, s, c, "straight walk, top view (blue = left, red = right; pale = initial stance)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "lipm_straight_top.png"), dpi=90)
    plt.close(fig)


def circle(throwkit, workdir, out):
    s, c = walk(throwkit, ["--steps", "20", "--turn-deg", "18"], workdir, "circle")
    fig, ax = plt.subplots(figsize=(7, 7))
    top_view(ax, s, c, "circle walk: 20 steps of pi/10 (Kajita Fig. 7), from rest to rest\n"
                       "last landing vs initial right foot: %.1f mm (eq. 42 start transient)"
             % (1000.0 * s["closure"]["position_error"]))
    for k, f in enumerate(s["footsteps"]):
        if k % 4 == 3:
            ax.annotate(str(k + 1), (f["x"], f["y"]), fontsize=7, ha="center", va="center")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "circle_top.png"), dpi=90)
    plt.close(fig)


def throw_step(throwkit, workdir, out):
    s, c = walk(throwkit, ["--plan", os.path.join(ROOT, "tests", "data", "walking", "throw_step.json")],
                workdir, "throw_step")
    fig = plt.figure(figsize=(11, 4.2))
    ax = fig.add_subplot(1, 2, 1)
    top_view(ax, s, c, "throwing step: left foot 10 cm forward (footholds kept)")
    ax2 = fig.add_subplot(1, 2, 2)
    shade_phases(ax2, s)
    for axis, style in (("x", "-"), ("y", "--")):
        ax2.plot(c["t"], c["com_" + axis], color="k", ls=style, lw=1.4, label="CoM " + axis)
        ax2.plot(c["t"], c["zmp_" + axis], color="tab:green", ls=style, lw=1.0, label="ZMP " + axis)
    ax2.plot(c["t"], c["lfoot_x"], color="tab:blue", lw=1.0, label="left foot x")
    ax2.plot(c["t"], 5 * c["lfoot_z"], color="tab:blue", lw=0.8, ls=":", label="left foot z (x5)")
    ax2.set_xlabel("t [s]")
    ax2.set_ylabel("[m]")
    ax2.grid(True, lw=0.3)
    ax2.legend(fontsize=7, loc="upper left")
    ax2.set_title("weight shift, right single support, settle (grey = double support)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "throw_step.png"), dpi=90)
    plt.close(fig)


def swing(throwkit, workdir, out):
    _, c = walk(throwkit, ["--steps", "3", "--rate", "1000"], workdir, "swing")
    fig, ax = plt.subplots(figsize=(7, 2.8))
    ax.plot(c["lfoot_x"], 1000.0 * c["lfoot_z"], color="tab:blue", label="left foot")
    ax.plot(c["rfoot_x"], 1000.0 * c["rfoot_z"], color="tab:red", label="right foot")
    ax.set_xlabel("foot x [m]")
    ax.set_ylabel("foot z [mm]")
    ax.set_title("swing feet: z = 64 h u^3 (1-u)^3, h = 20 mm; minimum-jerk forward travel", fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "swing_foot.png"), dpi=90)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--throwkit", default=os.path.join(ROOT, "build", "throwkit"), help="the CLI binary")
    parser.add_argument("--out", default=HERE, help="folder for the PNGs")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as workdir:
        fourier_figure(args.throwkit, workdir, args.out)
        lipm_straight(args.throwkit, workdir, args.out)
        circle(args.throwkit, workdir, args.out)
        throw_step(args.throwkit, workdir, args.out)
        swing(args.throwkit, workdir, args.out)
    print("figures written to", args.out)


if __name__ == "__main__":
    main()
