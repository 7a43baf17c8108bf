#!/usr/bin/python3
"""Figures of a planned throw (run with Debian's /usr/bin/python3 and matplotlib).

usage: plot_throw.py DIR   (DIR holds plan.json and trajectory.csv from `throwkit throw plan -o DIR`)
Writes DIR/ball_speed.png (ball-frame speed vs time with the release and the hold marked, like Fig. 11 of
Lofaro et al. 2012) and DIR/joint_velocities.png (|qdot| / URDF limit of the planning group's joints).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(folder):
    plan = json.load(open(os.path.join(folder, "plan.json")))
    rows = list(csv.reader(open(os.path.join(folder, "trajectory.csv"))))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    t = [r[0] for r in data]
    traj = plan["trajectory"]
    speed = traj["ball_speed"]
    rel = plan["release"]
    hold = traj["phases"]["hold"]
    thr = traj["phases"]["throw"]

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, speed, color="tab:blue", label="ball frame speed (FK of the exported samples)")
    ax.axvspan(t[hold[0]], t[hold[1]], color="tab:orange", alpha=0.2, label="hold")
    ax.axvline(rel["time"], color="tab:red", ls="--", label="release %.2f m/s" % rel["speed"])
    ax.axhline(plan["release"]["requested_velocity"] and
               (sum(v * v for v in plan["release"]["requested_velocity"]) ** 0.5), color="gray", ls=":",
               label="requested")
    ax.set_xlim(t[max(0, thr[0] - 40)], t[min(len(t) - 1, thr[1] + 40)])
    ax.set_xlabel("time [s]")
    ax.set_ylabel("speed [m/s]")
    ax.set_title("Ball speed, %s (seed %d)" % (plan["request"]["group"], plan["seed"]))
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "ball_speed.png"), dpi=110)
    plt.close(fig)

    names = traj["joints"]
    limits = traj["velocity_limits"]
    fig, ax = plt.subplots(figsize=(8, 4))
    for name in traj["group_joints"]:
        k = names.index(name)
        col = header.index(name)
        q = [r[col] for r in data]
        ratio = [0.0] * len(q)
        for i in range(len(q)):
            a, b = max(0, i - 1), min(len(q) - 1, i + 1)
            ratio[i] = abs(q[b] - q[a]) / (t[b] - t[a]) / limits[k] if limits[k] > 0 else 0.0
        ax.plot(t, ratio, label=name, lw=1)
    ax.axhline(1.0, color="k", ls="--", lw=1, label="URDF limit")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("|joint velocity| / limit")
    ax.set_title("Joint velocities against their limits (peak %.2f, %s)" %
                 (plan["checks"]["max_velocity_ratio"], plan["checks"]["max_velocity_joint"]))
    ax.legend(ncol=3, fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "joint_velocities.png"), dpi=110)
    plt.close(fig)
    print("figures: %s/ball_speed.png, %s/joint_velocities.png" % (folder, folder), file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1])
