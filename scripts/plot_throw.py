#!/usr/bin/python3
"""Figures of a planned throw (run with Debian's /usr/bin/python3 and matplotlib).

usage: plot_throw.py DIR

DIR holds what `throwkit throw plan -o DIR` and `throwkit throw keyframe FILE.json -o DIR` write: plan.json,
trajectory.csv, samples.csv (per-sample joint velocities and torques, CoM, ZMP, support polygon, as the checks
computed them), skeleton.csv (world positions of the stick-figure links) and flight.csv (the ball's flight
from the exported release state). Writes into DIR:

  ball_speed.png        ball-frame speed vs time, release (and hold) marked, like Fig. 11 of Lofaro et al. 2012
  joint_velocities.png  |qdot| / URDF velocity limit of the moving joints
  joint_torques.png     |tau| / URDF effort limit of the torque-checked moving joints
  balance.png           CoM ground projection and ZMP with the support polygon; their margins vs time
  filmstrip.png         the robot every 0.15 s, side and front view (like Fig. 8/9 of the paper)
  flight.png            the ball's flight from the release to the plate distance and the ground

Files missing from DIR (an older output) only skip the figures that need them.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FILM_PERIOD = 0.15  # s between filmstrip frames, as in the paper's Fig. 8/9 ("a delta t of 0.15 s")
FILM_MAX_FRAMES = 16
STRIKE_ZONE = (0.46, 1.07)  # m, an adult's strike zone (knee to mid-chest), only drawn for orientation
PLATE_HEIGHT = 0.8  # m, the first pitch's target height (run.sh, planners/throw_planner.hpp kPlateDistance)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def column(header, rows, name, cast=float):
    k = header.index(name)
    return [cast(r[k]) for r in rows]


def throw_window(t, plan):
    thr = plan["trajectory"]["phases"]["throw"]
    return t[max(0, thr[0] - 40)], t[min(len(t) - 1, thr[1] + 40)]


def title_of(plan):
    req = plan["request"]
    if req.get("method") == "keyframe":
        return "key-frame %s%s" % (os.path.basename(req.get("file", "")),
                                   ", with a %.2f m step" % req.get("step_length", 0) if req.get("step") else "")
    return "SRM %s, seed %d" % (req.get("group", "?"), plan.get("seed", 0))


def release_line(ax, plan, label=True):
    rel = plan["release"]
    ax.axvline(rel["time"], color="tab:red", ls="--", lw=1,
               label=("release %.2f m/s" % rel["speed"]) if label else None)


def plot_ball_speed(folder, plan, t):
    traj = plan["trajectory"]
    speed = traj["ball_speed"]
    rel = plan["release"]
    hold = traj["phases"]["hold"]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, speed, color="tab:blue", label="ball frame speed (FK of the exported samples)")
    if hold[1] > hold[0]:
        ax.axvspan(t[hold[0]], t[hold[1]], color="tab:orange", alpha=0.2, label="hold")
    release_line(ax, plan)
    req_v = rel.get("requested_velocity") or [0, 0, 0]
    req_speed = math.sqrt(sum(v * v for v in req_v))
    if req_speed > 0:
        ax.axhline(req_speed, color="gray", ls=":", label="requested %.2f m/s" % req_speed)
    boost = plan["request"].get("wrist_boost", 0) or 0
    if boost > 0:
        bv = rel["velocity_with_wrist_boost"]
        ax.plot([rel["time"]], [math.sqrt(sum(v * v for v in bv))], "r^",
                label="with the %.1f m/s wrist boost" % boost)
    ax.set_xlim(*throw_window(t, plan))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("speed [m/s]")
    ax.set_title("Ball speed, %s" % title_of(plan))
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "ball_speed.png"), dpi=110)
    plt.close(fig)


def moving_joints(plan):
    return plan["trajectory"]["group_joints"]


def plot_ratio(folder, plan, t, values, limits, joints, fname, ylabel, title):
    fig, ax = plt.subplots(figsize=(8, 4))
    for name in joints:
        lim = limits[name]
        if lim <= 0:
            continue
        ax.plot(t, [abs(v) / lim for v in values[name]], label=name, lw=1)
    ax.axhline(1.0, color="k", ls="--", lw=1, label="URDF limit")
    release_line(ax, plan)
    ax.set_xlim(*throw_window(t, plan))
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(ncol=3, fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, fname), dpi=110)
    plt.close(fig)


def plot_joints(folder, plan, sh, sr):
    traj = plan["trajectory"]
    t = column(sh, sr, "t")
    names = traj["joints"]
    vlim = dict(zip(names, traj["velocity_limits"]))
    joints = moving_joints(plan)
    vel = {n: column(sh, sr, "v_" + n) for n in joints}
    c = plan["checks"]
    plot_ratio(folder, plan, t, vel, vlim, joints, "joint_velocities.png", "|joint velocity| / limit",
               "Joint velocities against their limits (peak %.2f, %s)" % (c["max_velocity_ratio"],
                                                                         c["max_velocity_joint"]))
    elim = dict(zip(names, plan["exports"]["effort_limits"]))
    checked = [n for n in joints if n in c.get("torque_checked_joints", joints)]
    tau = {n: column(sh, sr, "tau_" + n) for n in checked}
    plot_ratio(folder, plan, t, tau, elim, checked, "joint_torques.png", "|joint torque| / limit",
               "Joint torques against their limits (peak %.2f, %s; ball carried until release)" %
               (c["max_torque_ratio"], c["max_torque_joint"]))


def parse_polygon(text):
    pts = []
    for p in text.split(";"):
        if p.strip():
            x, y = p.split()
            pts.append((float(x), float(y)))
    return pts


def plot_balance(folder, plan, sh, sr):
    t = column(sh, sr, "t")
    polys = column(sh, sr, "support", str)
    cx, cy = column(sh, sr, "com_x"), column(sh, sr, "com_y")
    zx, zy = column(sh, sr, "zmp_x"), column(sh, sr, "zmp_y")
    zm, cm = column(sh, sr, "zmp_margin"), column(sh, sr, "com_margin")
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.5), gridspec_kw={"width_ratios": [1, 1.4]})
    seen = []
    for text in polys:
        if text and text not in seen:
            seen.append(text)
    for i, text in enumerate(seen):
        pts = parse_polygon(text)
        if pts:
            xs = [p[0] for p in pts] + [pts[0][0]]
            ys = [p[1] for p in pts] + [pts[0][1]]
            ax.fill(xs, ys, color="tab:green", alpha=0.12 if len(seen) > 1 else 0.2,
                    label="support polygon" if i == 0 else None)
            ax.plot(xs, ys, color="tab:green", lw=1)
    ax.plot(cx, cy, color="tab:blue", lw=1.2, label="CoM (ground projection)")
    ax.plot(zx, zy, color="tab:red", lw=0.8, label="ZMP")
    r = plan["release"]["sample"] if "sample" in plan["release"] else None
    if r is None:
        r = min(range(len(t)), key=lambda i: abs(t[i] - plan["release"]["time"]))
    ax.plot([zx[r]], [zy[r]], "rx", label="ZMP at release")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m] (forward)")
    ax.set_ylabel("y [m] (left)")
    ax.set_title("CoM and ZMP on the ground")
    ax.legend(fontsize=7, loc="best")
    bx.plot(t, [m * 1000 for m in zm], color="tab:red", lw=1, label="ZMP margin")
    bx.plot(t, [m * 1000 for m in cm], color="tab:blue", lw=1, label="CoM margin")
    bx.axhline(0, color="k", lw=1, ls="--", label="polygon edge")
    release_line(bx, plan)
    bx.set_xlabel("time [s]")
    bx.set_ylabel("distance inside the support polygon [mm]")
    c = plan["checks"]
    bx.set_title("Balance margins (min ZMP %.0f mm, CoM %.0f mm)" %
                 (1000 * (c["zmp_min_margin"] or float("nan")), 1000 * (c["com_min_margin"] or float("nan"))))
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "balance.png"), dpi=110)
    plt.close(fig)


def plot_filmstrip(folder, plan, kh, kr):
    t = column(kh, kr, "t")
    links = plan["exports"]["skeleton_links"]
    bones = plan["exports"]["skeleton_bones"]
    pos = {n: (column(kh, kr, n + "_x"), column(kh, kr, n + "_y"), column(kh, kr, n + "_z")) for n in links}
    t_rel = plan["release"]["time"]
    dur = t[-1]
    if dur <= FILM_PERIOD * (FILM_MAX_FRAMES - 1):
        times = [k * FILM_PERIOD for k in range(int(dur / FILM_PERIOD + 1e-9) + 1)]
    else:
        before = int(t_rel / FILM_PERIOD + 1e-9)
        first = max(0, before - 10)
        times = [t_rel - (before - first) * FILM_PERIOD + k * FILM_PERIOD for k in range(FILM_MAX_FRAMES)]
        times = [x for x in times if x <= dur + 1e-9]
    idx = [min(range(len(t)), key=lambda i: abs(t[i] - x)) for x in times]
    rel_idx = min(range(len(t)), key=lambda i: abs(t[i] - t_rel))
    n = len(idx)
    fig, axes = plt.subplots(2, n, figsize=(1.15 * n + 0.5, 5.2), squeeze=False)
    allx = [v for n_ in links for v in pos[n_][0]]
    ally = [v for n_ in links for v in pos[n_][1]]
    allz = [v for n_ in links for v in pos[n_][2]]
    for col, i in enumerate(idx):
        for row, (h, lim) in enumerate([(0, (min(allx), max(allx))), (1, (min(ally), max(ally)))]):
            ax = axes[row][col]
            for a, b in bones:
                ax.plot([pos[a][h][i], pos[b][h][i]], [pos[a][2][i], pos[b][2][i]], color="0.2", lw=1.4)
            if "ball" in pos:
                ax.plot([pos["ball"][h][i]], [pos["ball"][2][i]], "o",
                        color="tab:red" if i <= rel_idx else "0.6", ms=4)
            ax.axhline(0, color="tab:brown", lw=0.8)
            ax.set_xlim(lim[0] - 0.1, lim[1] + 0.1)
            ax.set_ylim(min(0.0, min(allz)) - 0.05, max(allz) + 0.1)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            if row == 0:
                mark = " (release)" if abs(t[i] - t_rel) < FILM_PERIOD / 2 else ""
                ax.set_title("%.2f s%s" % (t[i], mark), fontsize=7)
        axes[0][0].set_ylabel("side (x-z)", fontsize=8)
        axes[1][0].set_ylabel("front (y-z)", fontsize=8)
    fig.suptitle("Filmstrip every %.2f s, %s (red ball: still in the hand)" % (FILM_PERIOD, title_of(plan)),
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "filmstrip.png"), dpi=110)
    plt.close(fig)


def plot_flight(folder, plan, fh, fr):
    x, y, z = column(fh, fr, "x"), column(fh, fr, "y"), column(fh, fr, "z")
    rel = plan["release"]
    p0 = rel["position"]
    az = math.radians(rel["azimuth_deg"])
    bv = rel.get("velocity_with_wrist_boost") or rel["velocity"]
    if math.hypot(bv[0], bv[1]) > 1e-9:
        az = math.atan2(bv[1], bv[0])
    s = [(xi - p0[0]) * math.cos(az) + (yi - p0[1]) * math.sin(az) for xi, yi in zip(x, y)]
    dist = plan["ball"]["plate_distance"]
    fig, ax = plt.subplots(figsize=(9, 3.8))
    ax.plot(s, z, color="tab:blue", label="ball (drag %s)" % ("on" if plan["ball"].get("drag") else "off"))
    ax.axvline(dist, color="k", lw=1.5, label="home plate (%.2f m)" % dist)
    ax.fill_between([dist - 0.2, dist + 0.2], STRIKE_ZONE[0], STRIKE_ZONE[1], color="tab:green", alpha=0.2,
                    label="strike zone (orientation only)")
    ax.plot([dist], [PLATE_HEIGHT], "g+", ms=10)
    ax.axhline(0, color="tab:brown", lw=1)
    ax.plot([0], [p0[2]], "ro", ms=4, label="release %.2f m/s at %.0f deg" %
            (math.sqrt(sum(v * v for v in bv)), rel["elevation_deg"]))
    ax.set_xlim(-0.3, max(dist, max(s)) + 0.5)
    ax.set_ylim(0, max(max(z), STRIKE_ZONE[1]) + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("distance along the throw [m]")
    ax.set_ylabel("height [m]")
    verdict = "crosses the plate" if plan["ball"]["crosses_plate"] else (
        "lands %.2f m short of the plate" % (dist - max(s)) if max(s) < dist else "misses the plate")
    ax.set_title("Flight of the ball from the exported release state: %s" % verdict)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "flight.png"), dpi=110)
    plt.close(fig)


def main(folder):
    with open(os.path.join(folder, "plan.json")) as f:
        plan = json.load(f)
    th, tr = read_csv(os.path.join(folder, "trajectory.csv"))
    t = column(th, tr, "t")
    written = []
    plot_ball_speed(folder, plan, t)
    written.append("ball_speed.png")
    exists = lambda n: os.path.exists(os.path.join(folder, n))  # noqa: E731
    if exists("samples.csv") and "exports" in plan:
        sh, sr = read_csv(os.path.join(folder, "samples.csv"))
        plot_joints(folder, plan, sh, sr)
        plot_balance(folder, plan, sh, sr)
        written += ["joint_velocities.png", "joint_torques.png", "balance.png"]
    if exists("skeleton.csv") and "exports" in plan:
        kh, kr = read_csv(os.path.join(folder, "skeleton.csv"))
        plot_filmstrip(folder, plan, kh, kr)
        written.append("filmstrip.png")
    if exists("flight.csv"):
        fh, fr = read_csv(os.path.join(folder, "flight.csv"))
        if fr:
            plot_flight(folder, plan, fh, fr)
            written.append("flight.png")
    print("figures: " + ", ".join(os.path.join(folder, w) for w in written), file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1])
