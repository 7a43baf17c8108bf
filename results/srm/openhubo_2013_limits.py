#!/usr/bin/env python3
"""Write a copy of the shipped Hubo KHR-4 model with the later OpenHUBO joint speed limits.

The shipped model uses the OpenHUBO maxvel set of 2012-10-18 (commit ff3b08c, robots/hubo_khr4/README.md V5).
OpenHUBO's HEAD (commit 8476148, 2013-04-15, "Tweaked Hubo+ gains to better match experimental data") raised
them to about twice that; ../shared/docs/hubo-facts.md §2.4 and §5 give both sets. Only the velocity attributes
change: geometry, masses, position and torque limits stay as shipped.

    /usr/bin/python3 results/srm/openhubo_2013_limits.py OUT_DIR
writes OUT_DIR/hubo_khr4_v2013.urdf and its SRDF beside it (the groups are unchanged). Used by speed_4_9.md.
"""
import os
import re
import shutil
import sys

# rad/s, OpenHUBO HEAD huboplus.kinbody.xml maxvel (hubo-facts §2.4): waist and hip yaw 7.2, HR 3.56, HP/KP 9.0,
# AP 18, AR 5.7, SP 12.38, SR/SY/WY/WP/neck 18, EP 15. WR has no Hubo+ joint: the WY/WP value, as in V5.
MAXVEL_2013 = {"WST": 7.20, "NKY": 18.0, "NK1": 18.0, "NK2": 18.0, "SP": 12.38, "SR": 18.0, "SY": 18.0,
               "EB": 15.0, "WY": 18.0, "WR": 18.0, "WP": 18.0, "HY": 7.20, "HR": 3.56, "HP": 9.0, "KN": 9.0,
               "AP": 18.0, "AR": 5.7}


def limit_key(joint):
    if joint in MAXVEL_2013:
        return joint
    if joint[:1] in ("L", "R") and joint[1:] in MAXVEL_2013:
        return joint[1:]
    return None  # fingers keep their HuboCan limit


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: openhubo_2013_limits.py OUT_DIR")
    here = os.path.dirname(os.path.abspath(__file__))
    model = os.path.join(here, "..", "..", "robots", "hubo_khr4")
    text = open(os.path.join(model, "hubo_khr4.urdf")).read()
    out, joint, changed = [], None, 0
    for line in text.splitlines(True):
        m = re.search(r'<joint name="([^"]+)"', line)
        if m:
            joint = limit_key(m.group(1))
        if joint and "velocity=" in line:
            line = re.sub(r'velocity="[^"]+"', 'velocity="%g"' % MAXVEL_2013[joint], line)
            changed += 1
        out.append(line)
    if changed != 30:
        sys.exit("expected 30 body joints with a velocity limit, changed %d" % changed)
    os.makedirs(sys.argv[1], exist_ok=True)
    target = os.path.join(sys.argv[1], "hubo_khr4_v2013.urdf")
    with open(target + ".tmp", "w") as f:
        f.write("".join(out))
    os.replace(target + ".tmp", target)
    shutil.copyfile(os.path.join(model, "hubo_khr4.srdf"), os.path.join(sys.argv[1], "hubo_khr4_v2013.srdf"))
    print(target)


if __name__ == "__main__":
    main()
