#!/usr/bin/python3
"""ctest: scripts/table1.py's numbers equal what the plans it ran report.

usage: test_table1.py THROWKIT SRM_CACHE_DIR WORK_DIR
Runs the table on 2 seeds (3.0 m/s for the arm and waist, the script's default whole-body speeds), then recomputes every number
of table1.json from the plan.json / skeleton.csv files it kept and checks the Markdown shows them.
"""
import csv
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def main(tk, cache, work):
    shutil.rmtree(work, ignore_errors=True)
    runs, out = os.path.join(work, "runs"), os.path.join(work, "table1.md")
    r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "table1.py"), "--throwkit", tk,
                        "--plans", "2", "--speed", "3.0", "--also-speed", "0", "--cache-dir", cache, "--runs", runs, "-o", out],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail("table1.py exited %d: %s" % (r.returncode, r.stderr))
    md = open(out).read()
    data = json.load(open(os.path.join(work, "table1.json")))["rows"]
    checked = 0
    for key, row in data.items():
        if not row["available"]:
            if "not available" not in md or row["reason"] not in md:
                fail("%s: not available, but the table does not say why" % key)
            if row["stats"] is not None:
                fail("%s: numbers for a row that is not available" % key)
            continue
        st = row["stats"]
        plans = [json.load(open(os.path.join(runs, p["folder"], "plan.json"))) for p in row["plans"]]
        if st["found"] != len(plans) or st["runs"] != len(plans) + len(row["not_found"]):
            fail("%s: run counts differ from the plans kept" % key)
        boosted = key == "keyframe_wrist"
        speeds = [sum(x * x for x in p["release"]["velocity_with_wrist_boost"]) ** 0.5 if boosted
                  else p["release"]["speed"] for p in plans]
        if plans:
            mean = sum(speeds) / len(speeds)
            if abs(mean - st["eef_velocity"]) > 1e-12:
                fail("%s: EEF velocity %r != mean of the plans %r" % (key, st["eef_velocity"], mean))
            cell = "%.2f (%.2f-%.2f)" % (mean, min(speeds), max(speeds))
            if cell not in md:
                fail("%s: the table lacks the cell %s" % (key, cell))
        fails = sum(1 for p in plans if p["checks"]["max_velocity_ratio"] > 1 or p["checks"]["max_torque_ratio"] > 1)
        if fails != st["joint_failures"] or abs(st["joint_failure_pct"] - 100.0 * fails / st["runs"]) > 1e-12:
            fail("%s: joint failures differ from the plans" % key)
        stable = all(p["checks"]["zmp_min_margin"] >= 0 and p["checks"]["com_min_margin"] >= 0 for p in plans)
        if plans and st["stable"] != ("y" if stable else "n"):
            fail("%s: stable column differs from the plans" % key)
        over = True
        for p in row["plans"]:
            rows = list(csv.reader(open(os.path.join(runs, p["folder"], "skeleton.csv"))))
            plan = json.load(open(os.path.join(runs, p["folder"], "plan.json")))
            line = rows[1 + plan["release"]["sample"]]
            over &= float(line[rows[0].index("ball_z")]) > float(line[rows[0].index("Body_RSP_z")])
        if plans and st["overhand"] != ("y" if over else "n"):
            fail("%s: overhand column differs from the plans" % key)
        checked += 1
    if checked < 2:
        fail("fewer than two rows had plans to check")
    # The shipped key-frame throw: its row is the plan throw keyframe reports.
    # The shipped key-frame throw, alone and with the step: each row is the plan `throw keyframe` reports.
    for key, extra in (("keyframe", []), ("keyframe_step", ["--step"])):
        direct = subprocess.run([tk, "throw", "keyframe", os.path.join(ROOT, "robots", "hubo_khr4",
                                                                         "overhand_keyframes.json"), "--json"] + extra,
                                capture_output=True, text=True, env=dict(os.environ, THROWKIT_NO_FIGURES="1"))
        st = data[key]["stats"]
        if direct.returncode != 0 or st is None or \
                abs(json.loads(direct.stdout)["release"]["speed"] - st["eef_velocity"]) > 1e-12:
            fail("the %s row differs from a direct `throw keyframe %s` run" % (key, " ".join(extra)))
    shutil.rmtree(work, ignore_errors=True)
    print("table1.py: %d rows checked against their plans" % checked)


if __name__ == "__main__":
    main(*sys.argv[1:4])
