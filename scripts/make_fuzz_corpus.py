#!/usr/bin/env python3
"""Write the fuzz seed corpora and the malformed-input corpora under tests/fuzz/corpus/<target>/.

  corpus/<target>/seed-*          real (valid) inputs in the fuzz target's format
  corpus/<target>/regression-*    inputs the fuzzers found (kept, not written here)
  corpus/<target>/malformed/*     broken inputs; tests/fuzz/test_malformed_cli.cpp runs the CLI on each one and
                                  expects exit 2 with a message naming the file or flag

Usage: scripts/make_fuzz_corpus.py BUILD/throwkit   (the CLI builds the small SRM seeds). Deterministic: the
random byte flips take fixed seeds. The output is committed; rerun only to change the corpus.
"""
import json
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "fuzz", "corpus")
HUBO_URDF = os.path.join(ROOT, "robots", "hubo_khr4", "hubo_khr4.urdf")
HUBO_SRDF = os.path.join(ROOT, "robots", "hubo_khr4", "hubo_khr4.srdf")
TWO_LINK = os.path.join(ROOT, "tests", "data", "two_link.urdf")


def write(target, name, data, malformed=True):
    folder = os.path.join(OUT, target, "malformed" if malformed else "")
    os.makedirs(folder, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(folder, name), mode) as f:
        f.write(data)


def read(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


# ------------------------------------------------------------------------------------------------ URDF/SRDF
ARM = read(TWO_LINK)
LINK = '<link name="%s"/>'
REV = ('<joint name="%s" type="revolute"><parent link="%s"/><child link="%s"/><axis xyz="0 0 1"/>'
       '<limit lower="-1" upper="1" velocity="2" effort="5"/></joint>')


def robot(body, name="r"):
    return '<?xml version="1.0"?>\n<robot name="%s">\n%s\n</robot>\n' % (name, body)


def arm_replace(old, new):
    assert old in ARM, old
    return ARM.replace(old, new, 1)


def urdf_cases():
    c = {}
    c["empty"] = ""
    c["not_xml"] = "hello, I am not a robot\n"
    c["binary"] = bytes(random.Random(9).randrange(256) for _ in range(600))
    c["utf16_bom"] = "\ufeff".encode("utf-16") + ARM.encode("utf-16")[2:]
    for k, frac in enumerate((0.1, 0.3, 0.5, 0.7, 0.9, 0.98)):
        c["truncated_%d" % k] = ARM[: int(len(ARM) * frac)]
    c["wrong_root"] = '<?xml version="1.0"?>\n<robit name="x"><link name="a"/></robit>\n'
    c["no_robot_name"] = '<?xml version="1.0"?>\n<robot><link name="a"/></robot>\n'
    c["no_links"] = robot("")
    c["two_roots"] = robot(LINK % "a" + LINK % "b")
    c["joint_no_parent"] = robot(LINK % "a" + LINK % "b" + '<joint name="j" type="fixed"><child link="b"/></joint>')
    c["joint_no_child"] = robot(LINK % "a" + LINK % "b" + '<joint name="j" type="fixed"><parent link="a"/></joint>')
    c["joint_unknown_link"] = robot(LINK % "a" + REV % ("j", "a", "ghost"))
    c["duplicate_link"] = robot(LINK % "a" + LINK % "a")
    c["duplicate_joint"] = robot(LINK % "a" + LINK % "b" + LINK % "c" + REV % ("j", "a", "b") + REV % ("j", "b", "c"))
    c["two_parents"] = robot(LINK % "a" + LINK % "b" + LINK % "c" + REV % ("j1", "a", "c") + REV % ("j2", "b", "c"))
    c["loop"] = robot(LINK % "a" + LINK % "b" + REV % ("j1", "a", "b") + REV % ("j2", "b", "a"))
    c["cycle_beside_root"] = robot(LINK % "a" + LINK % "b" + LINK % "c" + REV % ("j1", "b", "c") + REV % ("j2", "c", "b"))
    c["child_is_parent"] = robot(LINK % "a" + REV % ("j", "a", "a"))
    c["revolute_no_limit"] = arm_replace('<limit lower="-3.14159" upper="3.14159" velocity="2" effort="5"/>', "")
    c["limit_lower_above_upper"] = arm_replace('lower="-3.14159" upper="3.14159"', 'lower="2" upper="-2"')
    c["limit_nan"] = arm_replace('lower="-3.14159"', 'lower="nan"')
    c["limit_inf"] = arm_replace('upper="3.14159"', 'upper="inf"')
    c["limit_text"] = arm_replace('lower="-3.14159"', 'lower="minus one"')
    c["velocity_negative"] = arm_replace('velocity="2"', 'velocity="-2"')
    c["effort_text"] = arm_replace('effort="5"', 'effort="five"')
    c["axis_zero"] = arm_replace('<axis xyz="0 0 1"/>', '<axis xyz="0 0 0"/>')
    c["axis_text"] = arm_replace('<axis xyz="0 0 1"/>', '<axis xyz="0 zero 1"/>')
    c["axis_two_numbers"] = arm_replace('<axis xyz="0 0 1"/>', '<axis xyz="0 1"/>')
    c["origin_text"] = arm_replace('<origin xyz="0.5 0 0"/>', '<origin xyz="0.5 half 0"/>')
    c["origin_two_numbers"] = arm_replace('<origin xyz="0.5 0 0"/>', '<origin xyz="0.5 0"/>')
    c["origin_huge"] = arm_replace('<origin xyz="0.5 0 0"/>', '<origin xyz="1e400 0 0"/>')
    c["rpy_text"] = arm_replace('<origin xyz="0.5 0 0"/>', '<origin xyz="0.5 0 0" rpy="a b c"/>')
    c["joint_type_unknown"] = arm_replace('name="elbow" type="revolute"', 'name="elbow" type="spinny"')
    c["joint_no_type"] = arm_replace('name="elbow" type="revolute"', 'name="elbow"')
    c["joint_no_name"] = arm_replace('name="elbow" type="revolute"', 'type="revolute"')
    c["link_empty_name"] = arm_replace('<link name="hand"/>', '<link name=""/>')
    c["mass_negative"] = arm_replace('<mass value="2"/>', '<mass value="-2"/>')
    c["mass_nan"] = arm_replace('<mass value="2"/>', '<mass value="nan"/>')
    c["mass_text"] = arm_replace('<mass value="2"/>', '<mass value="heavy"/>')
    c["inertia_text"] = arm_replace('ixx="0.01" ixy="0"', 'ixx="lots" ixy="0"')
    c["mimic_unknown_joint"] = arm_replace('<axis xyz="0 0 1"/>\n    <limit lower="-3.14159" upper="3.14159" velocity="2" effort="5"/></joint>\n  <joint name="wrist"',
                                           '<axis xyz="0 0 1"/>\n    <limit lower="-3.14159" upper="3.14159" velocity="2" effort="5"/><mimic joint="ghost"/></joint>\n  <joint name="wrist"')
    c["mimic_itself"] = arm_replace('<axis xyz="0 0 1"/>\n    <limit lower="-3.14159" upper="3.14159" velocity="2" effort="5"/></joint>\n  <joint name="wrist"',
                                    '<axis xyz="0 0 1"/>\n    <limit lower="-3.14159" upper="3.14159" velocity="2" effort="5"/><mimic joint="elbow"/></joint>\n  <joint name="wrist"')
    geo = '<link name="hand"><collision><geometry>%s</geometry></collision></link>'
    c["mesh_no_filename"] = arm_replace('<link name="hand"/>', geo % "<mesh/>")
    c["box_negative"] = arm_replace('<link name="hand"/>', geo % '<box size="0.1 -0.1 0.1"/>')
    c["box_two_numbers"] = arm_replace('<link name="hand"/>', geo % '<box size="0.1 0.1"/>')
    c["cylinder_no_radius"] = arm_replace('<link name="hand"/>', geo % '<cylinder length="0.1"/>')
    c["sphere_negative"] = arm_replace('<link name="hand"/>', geo % '<sphere radius="-1"/>')
    c["collision_no_geometry"] = arm_replace('<link name="hand"/>', '<link name="hand"><collision/></link>')
    c["collision_geometry_empty"] = arm_replace('<link name="hand"/>', geo % "")
    c["collision_capsule"] = arm_replace('<link name="hand"/>', geo % '<capsule radius="0.1" length="0.3"/>')
    c["collision_two_shapes"] = arm_replace('<link name="hand"/>', geo % '<box size="1 1 1"/><sphere radius="1"/>')
    c["mesh_empty_filename"] = arm_replace('<link name="hand"/>', geo % '<mesh filename=""/>')
    c["inertial_no_mass"] = arm_replace('<mass value="2"/>', "")
    c["inertia_missing_izz"] = arm_replace('iyz="0" izz="0.01"/></inertial>\n  </link>\n  <link name="fore">',
                                           'iyz="0"/></inertial>\n  </link>\n  <link name="fore">')
    c["inertia_negative_moment"] = arm_replace('ixx="0.01" ixy="0"', 'ixx="-0.01" ixy="0"')
    c["inertia_not_psd"] = arm_replace('ixx="0.01" ixy="0"', 'ixx="0.01" ixy="0.05"')
    c["inertia_triangle"] = arm_replace('iyz="0" izz="0.01"', 'iyz="0" izz="0.05"')
    c["unclosed_comment"] = ARM.replace("<!--", "<!-- never closed", 1).replace("-->", "", 1)
    c["unquoted_attribute"] = arm_replace('<link name="base"/>', "<link name=base/>")
    c["mismatched_tags"] = arm_replace('<link name="base"/>', '<link name="base"></joint>')
    c["deep_nesting"] = robot("<a>" * 2000 + "</a>" * 2000 + LINK % "a")
    c["entity_bomb"] = ('<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;'
                        '&a;&a;&a;&a;&a;"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">]>\n<robot name="&c;">'
                        '<link name="a"/><link name="b"/></robot>\n')
    return c


def srdf_cases():
    h = '<?xml version="1.0"?>\n<robot name="hubo_khr4">\n%s\n</robot>\n'
    c = {}
    c["srdf_not_xml"] = "groups: right_arm\n"
    c["srdf_truncated"] = read(HUBO_SRDF)[:3000]
    c["srdf_wrong_root"] = '<?xml version="1.0"?>\n<robit name="hubo_khr4"/>\n'
    c["srdf_group_unknown_joint"] = h % '<group name="g"><joint name="GHOST"/></group>'
    c["srdf_group_unknown_link"] = h % '<group name="g"><link name="Body_GHOST"/></group>'
    c["srdf_group_no_name"] = h % '<group><joint name="RSP"/></group>'
    c["srdf_group_twice"] = h % '<group name="g"><joint name="RSP"/></group><group name="g"><joint name="LSP"/></group>'
    c["srdf_chain_unknown_tip"] = h % '<group name="g"><chain base_link="Body_Torso" tip_link="Body_GHOST"/></group>'
    c["srdf_chain_not_a_chain"] = h % '<group name="g"><chain base_link="Body_RWP" tip_link="Body_LWP"/></group>'
    c["srdf_subgroup_unknown"] = h % '<group name="g"><group name="nothing"/></group>'
    c["srdf_subgroup_cycle"] = h % '<group name="a"><group name="b"/></group><group name="b"><group name="a"/></group>'
    c["srdf_state_unknown_joint"] = h % ('<group name="g"><joint name="RSP"/></group><group_state name="home" group="g">'
                                         '<joint name="GHOST" value="0"/></group_state>')
    c["srdf_state_value_text"] = h % ('<group name="g"><joint name="RSP"/></group><group_state name="home" group="g">'
                                      '<joint name="RSP" value="zero"/></group_state>')
    c["srdf_state_value_nan"] = h % ('<group name="g"><joint name="RSP"/></group><group_state name="home" group="g">'
                                     '<joint name="RSP" value="nan"/></group_state>')
    c["srdf_state_no_value"] = h % ('<group name="g"><joint name="RSP"/></group><group_state name="home" group="g">'
                                    '<joint name="RSP"/></group_state>')
    c["srdf_disable_unknown_link"] = h % '<disable_collisions link1="Body_RSP" link2="Body_GHOST" reason="Never"/>'
    c["srdf_disable_no_link2"] = h % '<disable_collisions link1="Body_RSP" reason="Never"/>'
    c["srdf_deep_nesting"] = h % ("<g>" * 2000 + "</g>" * 2000)
    c["srdf_other_robot"] = h.replace("hubo_khr4", "hubo_plus") % '<group name="g"><joint name="RSP"/></group>'
    c["srdf_no_robot_name"] = '<?xml version="1.0"?>\n<robot>\n<group name="g"><joint name="RSP"/></group>\n</robot>\n'
    c["srdf_state_unknown_group"] = h % ('<group name="g"><joint name="RSP"/></group><group_state name="home" group="arms">'
                                         '<joint name="RSP" value="0"/></group_state>')
    c["srdf_state_no_group"] = h % ('<group name="g"><joint name="RSP"/></group><group_state name="home">'
                                    '<joint name="RSP" value="0"/></group_state>')
    c["srdf_state_unknown_group_defined_nowhere"] = h % ('<group_state name="home" group="whole_body">'
                                                         '<joint name="RSP" value="0"/></group_state>')
    return c


def make_urdf():
    for name, text in urdf_cases().items():
        write("urdf", name + ".urdf", text)
    for name, text in srdf_cases().items():
        write("urdf", name + ".srdf", text)
    # Seeds in the fuzz target's format: URDF, then NUL and the SRDF.
    write("urdf", "seed-two_link.urdf", ARM, malformed=False)
    write("urdf", "seed-two_link_srdf", ARM + "\0" + robot('<group name="arm"><joint name="shoulder"/><joint name="elbow"/></group>'
                                                           '<group_state name="home" group="arm"><joint name="elbow" value="0.3"/></group_state>'
                                                           '<disable_collisions link1="base" link2="upper" reason="Adjacent"/>', "two_link"),
          malformed=False)
    write("urdf", "seed-hubo", read(HUBO_URDF) + "\0" + read(HUBO_SRDF), malformed=False)


# ------------------------------------------------------------------------------------------------ joints
def make_joints():
    strings = [
        "RSP", "RSP=", "=0.3", "=", ",", ",,", "RSP=0.1,,LSP=0.2", " , ", "RSP=abc", "RSP=0.3rad", "RSP=1e999",
        "RSP=-1e999", "RSP=nan", "RSP=NaN", "RSP=inf", "RSP=-infinity", "GHOST=0.1", "rsp=0.1", "RSP=0.1,RSP=0.2",
        "RSP==0.1", "RSP=0.1=0.2", "RSP 0.1", "RSP:0.1", "RSP=0.1;LSP=0.2", "RSP=1 2", "RSP=--1", "RSP=0x",
        "left_palm_joint=0", "LF1_medial=0.2", "ball_joint=1", "RSP=0.1,GHOST=1", "Body_RSP=0.1", "RSP=\t",
        "\u00e9=1", "RSP=\u0661", "RSP=1.2.3", "RSP=.", "RSP=+", "RSP=e5", "RSP=1e", "RSP=0.1 LSP=0.2",
        "RSP=0,LSP=0,RSP=0", "WST=0.1,WST=0.1", "NKY=0.1,GHOST=", "x" * 5000 + "=1", "RSP=" + "9" * 400,
        "RSP='0.1'", "\"RSP\"=0.1", "RSP=0.1\nLSP=0.2", "RSP=0.1,", "RSP=0.1,LSP=0.2,", "RSP=0.1,,",
    ]
    for k, s in enumerate(strings):
        write("joints", "%02d.joints" % k, s)
    files = {
        "empty": "", "not_json": "RSP=0.1", "array": "[0.1, 0.2]", "number": "0.3", "string": '"RSP=0.1"',
        "null": "null", "value_string": '{"RSP": "0.1"}', "value_null": '{"RSP": null}', "value_bool": '{"RSP": true}',
        "value_array": '{"RSP": [0.1]}', "value_object": '{"RSP": {"value": 0.1}}', "unknown": '{"GHOST": 0.1}',
        "fixed": '{"ball_joint": 0.1}', "mimic": '{"LF1_medial": 0.1}', "huge": '{"RSP": 1e999}', "truncated": '{"RSP": 0.1, "LSP"', "trailing_comma": '{"RSP": 0.1,}',
        "comment": '{"RSP": 0.1 /* rad */}', "nan": '{"RSP": NaN}', "comma_in_key": '{"RSP=0.1,LSP": 0.2}',
        "deep": "[" * 5000 + "]" * 5000, "bad_utf8": b'{"RSP\xff\xfe": 0.1}',
    }
    for name, text in files.items():
        write("joints", name + ".json", text)
    write("joints", "seed-joints", "RSP=0.3,REB=-0.8, WST=0.1", malformed=False)
    write("joints", "seed-joints-file", json.dumps({"RSP": -0.3, "RSR": -0.2, "REB": -1.2, "WST": 0.25}), malformed=False)


# ------------------------------------------------------------------------------------------------ collision
def make_collision_cases():
    ok_case = {"name": "home", "joints": {}, "collision": False}
    def doc(cases, robot=None):
        return json.dumps({"robot": robot, "cases": cases})
    c = {
        "empty": "", "not_json": "cases: []", "array": "[]", "null": "null", "no_cases": '{"robot": null}',
        "cases_object": '{"cases": {"name": "x"}}', "cases_string": '{"cases": "all"}',
        "truncated": doc([ok_case])[:25], "trailing_comma": '{"cases": [],}',
        "robot_number": doc([ok_case], 3), "robot_empty": doc([ok_case], ""), "robot_array": doc([ok_case], ["a"]),
        "robot_missing_file": doc([ok_case], "/nonexistent/robot.urdf"),
        "robot_not_urdf": doc([ok_case], "../../../../data/walking/throw_step.json"),
        "case_number": doc([3]), "case_no_name": doc([{"collision": False}]), "case_name_number": doc([{"name": 1, "collision": False}]),
        "case_name_twice": doc([ok_case, ok_case]), "case_no_collision": doc([{"name": "a"}]),
        "collision_string": doc([{"name": "a", "collision": "no"}]), "collision_number": doc([{"name": "a", "collision": 0}]),
        "padding_string": doc([dict(ok_case, padding="1cm")]), "padding_negative": doc([dict(ok_case, padding=-0.01)]),
        "padding_huge": '{"cases": [{"name": "a", "collision": false, "padding": 1e999}]}',
        "ground_string": doc([dict(ok_case, ground="yes")]), "joints_array": doc([dict(ok_case, joints=[0.1])]),
        "joints_string": doc([dict(ok_case, joints="RSP=0.1")]), "joint_value_string": doc([dict(ok_case, joints={"RSP": "0.1"})]),
        "joint_value_null": doc([dict(ok_case, joints={"RSP": None})]), "joint_unknown": doc([dict(ok_case, joints={"GHOST": 0.1})]),
        "joint_fixed": doc([dict(ok_case, joints={"ball_joint": 0.1})]), "joint_mimic": doc([dict(ok_case, joints={"LF1_medial": 0.1})]),
        "joint_comma_key": doc([dict(ok_case, joints={"RSP=0.1,LSP": 0.2})]),
        "joint_huge": '{"cases": [{"name": "a", "collision": false, "joints": {"RSP": -1e999}}]}',
        "pairs_object": doc([dict(ok_case, pairs={"a": "b"})]), "pairs_string": doc([dict(ok_case, pairs="Body_RSP,Body_LSP")]),
        "pair_one_name": doc([dict(ok_case, pairs=[["Body_RSP"]])]), "pair_three_names": doc([dict(ok_case, pairs=[["a", "b", "c"]])]),
        "pair_numbers": doc([dict(ok_case, pairs=[[1, 2]])]), "pair_unknown_link": doc([dict(ok_case, pairs=[["Body_RSP", "Body_GHOST"]])]),
        "pair_ground_off": doc([dict(ok_case, ground=False, pairs=[["Body_RAR", "ground"]])]),
        "pair_flat": doc([dict(ok_case, pairs=["Body_RSP", "Body_LSP"])]),
        "second_case_bad": doc([ok_case, {"name": "b", "collision": None}]),
        "deep": '{"cases": ' + "[" * 5000 + "]" * 5000 + "}", "bad_utf8": b'{"cases": [{"name": "\xff", "collision": false}]}',
        "comment": '{"cases": [] // none\n}', "nan": '{"cases": [{"name": "a", "collision": NaN}]}',
        "single_quotes": "{'cases': []}", "bom_twice": "\ufeff\ufeff{\"cases\": []}",
        "cases_null": '{"cases": null}', "robot_object": doc([ok_case], {"path": "x.urdf"}),
        "name_twice_late": doc([ok_case, dict(ok_case, name="x"), dict(ok_case, name="x")]),
    }
    for name, text in c.items():
        write("collision_cases", name + ".json", text)
    write("collision_cases", "seed-cases.json", read(os.path.join(ROOT, "tests", "data", "collision_cases.json")), malformed=False)
    write("collision_cases", "seed-small.json", doc([dict(ok_case, padding=0.01, ground=False, pairs=[]),
                                                      {"name": "elbow", "joints": {"REB": -2.0, "RSP": 0.5}, "collision": True,
                                                       "pairs": [["Body_RSP", "Body_REB"]]}]), malformed=False)


# ------------------------------------------------------------------------------------------------ walking
def make_walk_plans():
    step = {"x": 0.1, "y": 0.06, "yaw": 0.0, "side": "left"}
    stance = {"left": {"x": 0, "y": 0.06}, "right": {"x": 0, "y": -0.06}}
    def plan(steps, st=stance):
        return json.dumps({"stance": st, "steps": steps})
    c = {
        "empty": "", "not_json": "steps: 1", "null": "null", "number": "1", "string": '"left"', "truncated": plan([step])[:40],
        "no_steps": json.dumps({"stance": stance}), "steps_object": json.dumps({"steps": step}), "steps_string": '{"steps": "left"}',
        "steps_null": '{"steps": null}', "step_number": plan([1]), "step_array": plan([[0.1, 0.06]]),
        "step_no_x": plan([{"y": 0.06, "side": "left"}]), "step_no_y": plan([{"x": 0.1, "side": "left"}]),
        "step_x_string": plan([dict(step, x="0.1")]), "step_y_null": plan([dict(step, y=None)]),
        "step_yaw_string": plan([dict(step, yaw="0")]), "step_yaw_deg_bool": plan([dict(step, yaw_deg=True)]),
        "step_x_huge": '{"steps": [{"x": 1e999, "y": 0.06, "side": "left"}]}',
        "step_no_side": plan([{"x": 0.1, "y": 0.06}]), "step_side_number": plan([dict(step, side=1)]),
        "step_side_word": plan([dict(step, side="middle")]), "step_side_upper": plan([dict(step, side="LEFT")]),
        "stance_array": plan([step], [0, 0]), "stance_string": plan([step], "feet together"),
        "stance_no_left": plan([step], {"right": stance["right"]}), "stance_no_right": plan([step], {"left": stance["left"]}),
        "stance_left_number": plan([step], {"left": 0, "right": stance["right"]}),
        "stance_left_no_x": plan([step], {"left": {"y": 0.06}, "right": stance["right"]}),
        "stance_side_contradicts": plan([step], {"left": {"x": 0, "y": 0.06, "side": "right"}, "right": stance["right"]}),
        "stance_y_string": plan([step], {"left": {"x": 0, "y": "0.06"}, "right": stance["right"]}),
        "second_step_bad": plan([step, {"x": 0.2}]), "last_of_many_bad": plan([step] * 20 + [{"x": "far"}]),
        "same_side_twice": plan([step, dict(step, x=0.2)]),
        "step_too_far": plan([dict(step, x=3.0)]), "step_crosses_feet": plan([dict(step, y=-0.3)]),
        "deep": "[" * 5000 + "]" * 5000, "bad_utf8": b'{"steps": [{"x": 0.1, "y": 0.06, "side": "\xff"}]}',
        "nul": b'{"steps": []}\x00', "comment": '{"steps": [] /* none */}', "nan": '{"steps": [{"x": NaN, "y": 0, "side": "left"}]}',
        "trailing_comma": '{"steps": [],}', "single_quotes": "{'steps': []}", "array_of_null": "[null]",
        "step_empty_object": plan([{}]), "stance_null": plan([step], None), "yaw_deg_null": plan([dict(step, yaw_deg=None)]),
        "side_null": plan([dict(step, side=None)]), "steps_number": '{"steps": 3}', "side_empty": plan([dict(step, side="")]),
        "y_bool": plan([dict(step, y=False)]), "x_object": plan([dict(step, x={"value": 0.1})]),
    }
    for name, text in c.items():
        write("walk_plan", name + ".json", text)
    for f in ("throw_step.json", "turn_left.json"):
        write("walk_plan", "seed-" + f, read(os.path.join(ROOT, "tests", "data", "walking", f)), malformed=False)


# ------------------------------------------------------------------------------------------------ SRM
def xxh64(data, seed=0):
    P1, P2, P3, P4, P5 = (11400714785074694791, 14029467366897019727, 1609587929392839161, 9650029242287828579,
                          2870177450012600261)
    M = (1 << 64) - 1
    rotl = lambda x, r: ((x << r) | (x >> (64 - r))) & M
    def rnd(acc, lane):
        return (rotl((acc + lane * P2) & M, 31) * P1) & M
    def merge(acc, v):
        return (((acc ^ rnd(0, v)) * P1) + P4) & M
    n, i = len(data), 0
    if n >= 32:
        v = [(seed + P1 + P2) & M, (seed + P2) & M, seed, (seed - P1) & M]
        while i + 32 <= n:
            for k in range(4):
                v[k] = rnd(v[k], struct.unpack_from("<Q", data, i + 8 * k)[0])
            i += 32
        h = (rotl(v[0], 1) + rotl(v[1], 7) + rotl(v[2], 12) + rotl(v[3], 18)) & M
        for k in range(4):
            h = merge(h, v[k])
    else:
        h = (seed + P5) & M
    h = (h + n) & M
    while i + 8 <= n:
        h = (rotl(h ^ rnd(0, struct.unpack_from("<Q", data, i)[0]), 27) * P1 + P4) & M
        i += 8
    if i + 4 <= n:
        h = (rotl(h ^ (struct.unpack_from("<I", data, i)[0] * P1 & M), 23) * P2 + P3) & M
        i += 4
    while i < n:
        h = (rotl(h ^ (data[i] * P5 & M), 11) * P1) & M
        i += 1
    h ^= h >> 33
    h = (h * P2) & M
    h ^= h >> 29
    h = (h * P3) & M
    h ^= h >> 32
    return h


def resum(b):
    b = bytearray(b)
    struct.pack_into("<Q", b, len(b) - 8, xxh64(bytes(b[:-8])))
    return bytes(b)


def make_srm(cli):
    tmp = tempfile.mkdtemp()
    try:
        path = os.path.join(tmp, "small.srm")
        subprocess.run([cli, "srm", "build", "--group", "right_arm", "--ee", "Body_RWP", "--samples", "60",
                        "--resolution", "0.05", "--seed", "3", "--threads", "1", "-o", path], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        good = read(path, "rb")
        subprocess.run([cli, "srm", "build", "--robot", TWO_LINK, "--no-srdf", "--group", "all", "--ee", "hand",
                        "--samples", "200", "--resolution", "0.1", "-o", path], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        two = read(path, "rb") if os.path.exists(path) and read(path, "rb") != good else None
    finally:
        shutil.rmtree(tmp)
    assert resum(good) == good, "xxh64 of this script disagrees with the library"
    write("srm", "seed-hubo_right_arm.srm", good, malformed=False)
    if two:
        write("srm", "seed-two_link.srm", two, malformed=False)
    hlen = struct.unpack_from("<Q", good, 16)[0]
    header = good[64:64 + hlen]
    c = {"empty": b"", "one_byte": good[:1], "magic_only": good[:8], "bad_magic": b"XKSRM" + good[5:],
         "text": b"TKSRM is a map\n", "gzip": b"\x1f\x8b\x08\x00" + good[4:200]}
    for k, n in enumerate((11, 12, 40, 63, 64, 71, 72, 200, len(good) // 2, len(good) - 9, len(good) - 1)):
        c["truncated_%d" % k] = good[:n]
    c["extra_byte"] = good + b"\0"
    c["extra_byte_resummed"] = resum(good + b"\0" * 8)
    c["doubled"] = good + good
    for v in (0, 2, 0xffffffff):
        b = bytearray(good); struct.pack_into("<I", b, 8, v); c["version_%d" % v] = bytes(b)
    for off, name, val in ((12, "joints", 65535), (16, "header_bytes", 1 << 39), (24, "cells", 1 << 39),
                           (32, "poses", 3), (40, "slots", 7), (40, "slots_zero", 0), (48, "reserved", 1)):
        b = bytearray(good); struct.pack_into("<I" if off in (12,) else "<Q", b, off, val)
        c["count_%s" % name] = bytes(b)
        c["count_%s_resummed" % name] = resum(bytes(b))
    rng = random.Random(42)
    for k in range(8):
        b = bytearray(good)
        i = rng.randrange(64, len(b) - 8)
        b[i] ^= 1 << rng.randrange(8)
        c["bitflip_%d" % k] = bytes(b)
    # Damage behind a valid checksum: header JSON, counts, index.
    def with_header(text):
        text = text.ljust(hlen)[:hlen]
        return resum(good[:64] + text.encode() + good[64 + hlen:])
    h = json.loads(header)
    c["header_not_json"] = with_header("{not json")
    c["header_array"] = with_header("[]")
    for key in ("build", "kept", "cells", "sample_range", "shard", "format", "version", "tool_version", "bounds"):
        d = dict(h); del d[key]; c["header_no_%s" % key] = with_header(json.dumps(d))
    for key, val in (("kept", 1), ("cells", -1), ("sample_range", [5, 1]), ("shard", [2, 1]), ("shard", [0, 0]),
                     ("format", "other"), ("version", 2), ("kept", "many")):
        d = dict(h); d[key] = val; c["header_%s_%s" % (key, json.dumps(val).replace('"', "").replace(" ", ""))] = with_header(json.dumps(d))
    for key, val in (("resolution", 0), ("resolution", -0.05), ("per_cell", 0), ("samples", 1), ("joints", []), ("group", 7)):
        d = json.loads(header); d["build"][key] = val
        c["header_build_%s_%s" % (key, json.dumps(val).replace(" ", "").replace("-", "m").replace(".", "_"))] = with_header(json.dumps(d))
    cells_off = (64 + hlen + 63) & ~63
    b = bytearray(good); struct.pack_into("<I", b, cells_off + 12, 1000); c["index_count_huge"] = resum(bytes(b))
    b = bytearray(good); struct.pack_into("<I", b, cells_off + 8, 7); c["index_first_wrong"] = resum(bytes(b))
    b = bytearray(good); struct.pack_into("<Q", b, cells_off, 1 << 63); c["index_key_out_of_range"] = resum(bytes(b))
    ncells = struct.unpack_from("<Q", good, 24)[0]
    slots_off = (cells_off + 16 * ncells + 63) & ~63
    b = bytearray(good); nslots = struct.unpack_from("<Q", good, 40)[0]
    for s in range(nslots):
        struct.pack_into("<I", b, slots_off + 4 * s, 0)
    c["hash_all_slots_cell0"] = resum(bytes(b))
    b = bytearray(good)
    for s in range(nslots):
        struct.pack_into("<I", b, slots_off + 4 * s, 0xffffffff)
    c["hash_all_empty"] = resum(bytes(b))
    b = bytearray(good); struct.pack_into("<I", b, slots_off, 0x7fffffff); c["hash_slot_out_of_range"] = resum(bytes(b))
    for name, data in c.items():
        write("srm", name + ".srm", data)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    # Rewrite what this script owns; keep the fuzzers' findings (regression-*).
    for t in ("urdf", "joints", "collision_cases", "walk_plan", "srm"):
        shutil.rmtree(os.path.join(OUT, t, "malformed"), ignore_errors=True)
        if os.path.isdir(os.path.join(OUT, t)):
            for f in os.listdir(os.path.join(OUT, t)):
                if f.startswith("seed-"):
                    os.remove(os.path.join(OUT, t, f))
    make_urdf()
    make_joints()
    make_collision_cases()
    make_walk_plans()
    make_srm(os.path.abspath(sys.argv[1]))
    for t in sorted(os.listdir(OUT)):
        m = os.path.join(OUT, t, "malformed")
        print("%-16s %3d seeds and findings, %3d malformed" % (t, len(os.listdir(os.path.join(OUT, t))) - 1,
                                                              len(os.listdir(m))))


if __name__ == "__main__":
    main()
