#!/usr/bin/python3
"""Table I of Lofaro et al. 2012 (seed 002), reproduced from runs of our planners.

usage: table1.py [--throwkit build/throwkit] [--plans 100] [--speed 4.9] [--also-speed 3.0]
                 [--whole-body-speed 3.5] [--step-speed 3.5] [--elevation-deg 45]
                 [--keyframes robots/hubo_khr4/overhand_keyframes.json] [--wrist-boost 3.0]
                 [--cache-dir DIR] [--runs DIR] [-o results/table1.md]

Runs, for every row, the throwkit command that plans it, keeps each plan.json (and the skeleton it needs) under
--runs, and writes the table (Markdown) with the paper's own rows beside ours, plus table1.json with the
numbers and the plans they came from. Columns, as in the paper's Table I:

  EEF velocity   mean release speed of the ball frame over the plans found [m/s] (joints only; the wrist
                 row adds the boost, as plan.json's velocity_with_wrist_boost)
  joint failure  share of the seeded plans whose max_velocity_ratio or max_torque_ratio exceeds 1 (the paper:
                 share of trials where a joint over-torqued); seeds with no plan found are counted apart
  overhand       y when the ball is above the throwing shoulder (Body_RSP) at release in every plan found
  stable         y when every plan found keeps the ZMP and the CoM inside the support polygon (margins >= 0),
                 the static ZMP criterion the paper checked

SRM rows use seeds 1..N (`throw plan --seed s`): the arm-and-waist rows at the paper's speed (--speed) and at
--also-speed, the whole-body rows (`throw plan --whole-body`, `throw plan --step`) at --whole-body-speed and
--step-speed, speeds the planners reach at 45 degrees (`throw max-speed --mode whole_body [--no-step]`: 3.51 and
3.56 m/s with seed 1). The key-frame rows (`throw keyframe`, with `--step`, and with the step and the wrist
boost) have no random choice: one plan stands for all. Rows whose planner this build lacks are probed and marked
"not available" with the reason the CLI gave; no number is written for them.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# The paper's Table I and §V (seed 002; docs/srm-paper-and-peers.md): EEF velocity, joint failure %, overhand,
# stable. None = not reported.
PAPER = {
    "mocap": ("MoCap (human-robot joint mapping)", 4.0, 0, "n", "y"),
    "srm": ("SRM", 4.9, 10, "y", "y"),
    "keyframe": ("Key-frame", 4.8, 0, "y", "y"),
    "keyframe_step": ("Key-frame + step (§V)", 7.1, None, "y", "y (hook-and-loop on the foot)"),
    "wrist": ("Key-frame + step + spring-loaded wrist (§V, +3.0 m/s)", 10.0, None, "y", "y"),
}


def run(cmd, env=None):
    e = dict(os.environ)
    e["THROWKIT_NO_FIGURES"] = "1"
    if env:
        e.update(env)
    r = subprocess.run(cmd, capture_output=True, text=True, env=e)
    return r.returncode, r.stdout, r.stderr


def last_line(text):
    lines = [ln for ln in text.strip().splitlines() if ln.strip()]
    line = lines[-1] if lines else ""
    for prefix in ("error: ", "infeasible: "):
        if line.startswith(prefix):
            line = line[len(prefix):]
    return line


def shown(cmd):
    """A command as the table shows it: paths inside the checkout relative to it."""
    return " ".join(os.path.relpath(c, ROOT) if os.path.isabs(c) and c.startswith(ROOT + os.sep) else c
                    for c in cmd)


def shoulder_height_at_release(folder, plan):
    """World z of Body_RSP and of the ball at the release sample, from skeleton.csv."""
    path = os.path.join(folder, "skeleton.csv")
    with open(path) as f:
        rows = list(csv.reader(f))
    h = rows[0]
    i = plan["release"].get("sample")
    if i is None:
        t = [float(r[0]) for r in rows[1:]]
        i = min(range(len(t)), key=lambda k: abs(t[k] - plan["release"]["time"]))
    row = rows[1 + i]
    return float(row[h.index("Body_RSP_z")]), float(row[h.index("ball_z")])


class Row:
    def __init__(self, key, label, paper):
        self.key, self.label, self.paper = key, label, paper
        self.available, self.reason = True, ""
        self.plans = []      # (seed, folder, plan.json dict)
        self.not_found = []  # (seed, reason)
        self.command = ""
        self.boosted = False

    def stats(self):
        if not self.available:
            return None
        n = len(self.plans) + len(self.not_found)
        speeds = []
        failures = 0
        overhand = True
        stable = True
        for _, folder, p in self.plans:
            rel = p["release"]
            if self.boosted:
                v = rel["velocity_with_wrist_boost"]
                speeds.append(sum(x * x for x in v) ** 0.5)
            else:
                speeds.append(rel["speed"])
            c = p["checks"]
            if c["max_velocity_ratio"] > 1 or c["max_torque_ratio"] > 1:
                failures += 1
            zs, zb = shoulder_height_at_release(folder, p)
            overhand &= zb > zs
            zm, cm = c["zmp_min_margin"], c["com_min_margin"]
            stable &= zm is not None and cm is not None and zm >= 0 and cm >= 0
        found = len(self.plans)
        return {
            "runs": n,
            "found": found,
            "not_found": len(self.not_found),
            "eef_velocity": sum(speeds) / found if found else None,
            "eef_velocity_min": min(speeds) if found else None,
            "eef_velocity_max": max(speeds) if found else None,
            "joint_failures": failures,
            "joint_failure_pct": 100.0 * failures / n if n else None,
            "not_found_pct": 100.0 * len(self.not_found) / n if n else None,
            "overhand": ("y" if overhand else "n") if found else None,
            "stable": ("y" if stable else "n") if found else None,
        }


def plan_row(row, args, base_cmd, seeds, runs):
    row.command = shown(base_cmd + (["--seed", "S"] if seeds else []))
    for s in (seeds or [None]):
        folder = os.path.join(runs, row.key, "seed_%03d" % s if s is not None else "plan")
        os.makedirs(folder, exist_ok=True)
        cmd = base_cmd + (["--seed", str(s)] if s is not None else []) + ["-o", folder]
        rc, out, err = run(cmd)
        if rc == 0:
            with open(os.path.join(folder, "plan.json")) as f:
                row.plans.append((s, folder, json.load(f)))
        elif rc == 1:
            row.not_found.append((s, last_line(err)))
        else:
            # Bad input: the planner is missing from this build (or the flag is unknown). Stop the row.
            row.available, row.reason = False, last_line(err)
            row.plans, row.not_found = [], []
            return


def with_speed(cmd, v):
    cmd = list(cmd)
    cmd[cmd.index("--speed") + 1] = str(v)
    return cmd


def probe_whole_body(tk):
    """The whole-body planner (issue 7) ships `throw max-speed` with a whole_body mode (docs/interfaces.md)."""
    rc, out, err = run([tk, "throw", "max-speed", "--help"])
    if rc != 0 or "whole_body" not in out:
        return False, "this build has no whole-body planner (`throw max-speed --mode whole_body` is missing)"
    return True, ""


def fmt(v, spec):
    return "-" if v is None else spec % v


def markdown(rows, args):
    out = []
    out.append("# Table I, reproduced\n")
    out.append("Generated by `scripts/table1.py` (%s); every number of ours comes from the plan.json files of the "
               "runs listed below. The paper's rows (Lofaro et al. 2012, Table I and §V) stand beside ours.\n" %
               " ".join(["--plans", str(args.plans), "--speed", str(args.speed), "--also-speed",
                         ",".join("%g" % v for v in (args.also_speed if args.also_speed is not None else [3.0])),
                         "--whole-body-speed", "%g" % args.whole_body_speed, "--step-speed", "%g" % args.step_speed,
                         "--elevation-deg", str(args.elevation_deg), "--wrist-boost", str(args.wrist_boost)]))
    out.append("Columns: EEF velocity = mean release speed of the plans found [m/s] (min-max); joint failure = share "
               "of the runs whose peak joint velocity or torque exceeds its URDF limit; no plan = share of the runs "
               "where the planner found no throw within the limits (exit 1); overhand = ball above the right "
               "shoulder at release; stable = ZMP and CoM inside the support polygon throughout.\n")
    out.append("| method | source | EEF velocity (m/s) | joint failure (%) | no plan (%) | overhand (y/n) | "
               "stable (y/n) | runs |")
    out.append("|---|---|---|---|---|---|---|---|")
    mocap = PAPER["mocap"]
    out.append("| %s | paper | %.1f | %d | - | %s | %s | - |" % (mocap[0], mocap[1], mocap[2], mocap[3], mocap[4]))
    out.append("| MoCap | throwkit | not available: throwkit has no motion-capture mapping | | | | | |")
    for row in rows:
        if row.paper:
            name, v, f, o, s = PAPER[row.paper]
            out.append("| %s | paper | %.1f | %s | - | %s | %s | - |" % (name, v, "-" if f is None else "%d" % f, o, s))
        st = row.stats()
        if st is None:
            out.append("| %s | throwkit | not available: %s | | | | | |" % (row.label, row.reason.replace("|", "/")))
            continue
        vel = "-" if st["eef_velocity"] is None else "%.2f (%.2f-%.2f)" % (
            st["eef_velocity"], st["eef_velocity_min"], st["eef_velocity_max"])
        out.append("| %s | throwkit | %s | %s | %s | %s | %s | %d |" % (
            row.label, vel, fmt(st["joint_failure_pct"], "%.0f"), fmt(st["not_found_pct"], "%.0f"),
            st["overhand"] or "-", st["stable"] or "-", st["runs"]))
    out.append("")
    out.append("Notes:\n")
    out.append("- Speeds: the SRM row at the paper's %.1f m/s is kept to show that our planners find no plan there "
               "(the reasons are listed below); the other SRM rows run at speeds our planners reach at %.0f degrees "
               "(`throw max-speed --elevation-deg %.0f`), so the methods compare on plans that exist." %
               (args.speed, args.elevation_deg, args.elevation_deg))
    out.append("- SRM, whole body = `throw plan --whole-body` (the arm-and-waist SRM plan carried by the pelvis, the "
               "legs solved by the stance, every check on the floating base: leg torques under the contact split, the "
               "multibody ZMP), not `--group whole_body` (an SRDF group planned with the pelvis fixed). With the step "
               "= `throw plan --step` (the walking module's 0.10 m step of the left foot, seed 002 Fig. 12). A whole-body "
               "seed whose plan fails replans with the next seeds (`replans = 2`), so neighbouring seeds can report "
               "the same plan; plan.json `seed` says which seed planned it.")
    out.append("- Key-frame rows play the shipped key frames (seed 002 §III-D); with `--step` the same upper-body "
               "motion plays over the stepping stance, the legs solved every sample, the release timed by the search "
               "of `throw keyframe --step` (the fastest release that passes every check). The key-frame throw has no "
               "random choice, so one run stands for all; its joint failure is 0 or 100.")
    out.append("- The wrist row adds the boost along the release (plan.json `release.velocity_with_wrist_boost`), "
               "as the paper's spring-loaded wrist, on top of the key-frame throw with the step like the paper's row.\n")
    out.append("Commands (S = seed 1..%d; each run also gets `-o DIR`):\n" % args.plans)
    for row in rows:
        out.append("- %s: `%s`" % (row.label, row.command or "(not run)"))
    reasons = [(row.label, s, r) for row in rows for s, r in row.not_found]
    if reasons:
        out.append("\nWhy plans were not found (first of each row):\n")
        seen = set()
        for label, s, r in reasons:
            if label in seen:
                continue
            seen.add(label)
            out.append("- %s, seed %s: %s" % (label, s, r))
    return "\n".join(out) + "\n"


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--throwkit", default=os.path.join(ROOT, "build", "throwkit"))
    ap.add_argument("--plans", type=int, default=100, help="seeded SRM plans per row (default 100)")
    ap.add_argument("--speed", type=float, default=4.9, help="SRM release speed [m/s] (default: the paper's 4.9)")
    ap.add_argument("--also-speed", type=float, action="append", default=None,
                    help="more SRM arm-and-waist rows at these speeds (default 3.0; 0 = none)")
    ap.add_argument("--whole-body-speed", type=float, default=3.5,
                    help="the `throw plan --whole-body` row's speed [m/s] (default 3.5; 0 = no row)")
    ap.add_argument("--step-speed", type=float, default=3.5,
                    help="the `throw plan --step` row's speed [m/s] (default 3.5; 0 = no row)")
    ap.add_argument("--elevation-deg", type=float, default=45.0)
    ap.add_argument("--keyframes", default=os.path.join(ROOT, "robots", "hubo_khr4", "overhand_keyframes.json"))
    ap.add_argument("--wrist-boost", type=float, default=3.0, help="the spring-loaded wrist row's boost (paper: 3.0)")
    ap.add_argument("--cache-dir", default=None, help="SRM cache folder passed to throw plan")
    ap.add_argument("--runs", default=os.path.join(ROOT, "build", "table1-runs"), help="where the plans are kept")
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "results", "table1.md"))
    args = ap.parse_args(argv)
    tk = args.throwkit
    seeds = list(range(1, args.plans + 1))
    srm = [tk, "throw", "plan", "--speed", str(args.speed), "--elevation-deg", str(args.elevation_deg)]
    if args.cache_dir:
        srm += ["--cache-dir", args.cache_dir]
    kf = [tk, "throw", "keyframe", args.keyframes]

    rows = []
    r = Row("srm_arm", "SRM, arm and waist (right_arm_waist), %.1f m/s" % args.speed, "srm")
    plan_row(r, args, srm, seeds, args.runs)
    rows.append(r)
    for v in [v for v in (args.also_speed if args.also_speed is not None else [3.0]) if v > 0]:
        r = Row("srm_arm_%g" % v, "SRM, arm and waist (right_arm_waist), %.1f m/s" % v, None)
        plan_row(r, args, with_speed(srm, v), seeds, args.runs)
        rows.append(r)

    # Whole body: `throw plan --whole-body` (the arm-and-waist SRM plan carried by the pelvis, legs solved by the
    # stance, checks on the floating base), not `--group whole_body` (an SRDF group whose pelvis stays fixed).
    ok, why = probe_whole_body(tk)
    for key, label, flag, v in (("srm_whole_body", "SRM, whole body (--whole-body), %.1f m/s", "--whole-body",
                                 args.whole_body_speed),
                                ("srm_step", "SRM, whole body with the step (--step), %.1f m/s", "--step",
                                 args.step_speed)):
        if v <= 0:
            continue
        r = Row(key, label % v, None)
        cmd = with_speed(srm, v) + [flag]
        if ok:
            plan_row(r, args, cmd, seeds, args.runs)
        else:
            r.available, r.reason, r.command = False, why, shown(cmd)
        rows.append(r)

    r = Row("keyframe", "Key-frame (overhand_keyframes.json)", "keyframe")
    plan_row(r, args, kf, None, args.runs)
    rows.append(r)

    r = Row("keyframe_step", "Key-frame with the step (--step)", "keyframe_step")
    plan_row(r, args, kf + ["--step"], None, args.runs)
    rows.append(r)

    r = Row("keyframe_wrist", "Key-frame with the step + spring-loaded wrist (%.1f m/s)" % args.wrist_boost, "wrist")
    r.boosted = True
    plan_row(r, args, kf + ["--step", "--wrist-boost", str(args.wrist_boost)], None, args.runs)
    rows.append(r)

    md = markdown(rows, args)
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    tmp = args.output + ".tmp"
    with open(tmp, "w") as f:
        f.write(md)
    os.replace(tmp, args.output)
    data = {row.key: {"label": row.label, "available": row.available, "reason": row.reason, "command": row.command,
                      "stats": row.stats(),
                      "plans": [{"seed": s, "folder": os.path.relpath(fd, args.runs)} for s, fd, _ in row.plans],
                      "not_found": [{"seed": s, "reason": why} for s, why in row.not_found]}
            for row in rows}
    jpath = os.path.splitext(args.output)[0] + ".json"
    with open(jpath + ".tmp", "w") as f:
        json.dump({"runs": shown([os.path.abspath(args.runs)]), "rows": data}, f, indent=2)
    os.replace(jpath + ".tmp", jpath)
    print("wrote %s and %s (plans under %s)" % (args.output, jpath, args.runs), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
