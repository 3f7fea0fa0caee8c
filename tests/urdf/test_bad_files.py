"""Bad URDF files: one error line naming the file, the link or joint and the fix; exit 2;
nothing written. Each case edits the differential-drive base of derive/models/urdf/ into a
bad file and runs ``python -m derive --models DIR`` on a model file that imports it."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from derive.errors import ModelError

ROOT = Path(__file__).resolve().parents[2]
BASE = ROOT / "derive" / "models" / "urdf" / "diff_drive_base.urdf"
WHEELS = "wheels=('left_wheel_joint', 'right_wheel_joint'), massless=('caster_swivel_joint',)"
LEFT_WHEEL_INERTIAL = """    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="1.0"/>"""
FLOATING_ARM = """  <joint name="arm_joint" type="floating">
    <parent link="arm_mount"/>
    <child link="arm"/>
  </joint>
  <link name="arm"><inertial><mass value="1"/>
    <inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>"""


def line_of(text: str, needle: str) -> int:
    return text[:text.index(needle)].count("\n") + 1


def arm(*joints: tuple[str, str, str]) -> str:
    """URDF text of links on arm_mount: (joint name, joint type, link name) each, 1 kg."""
    parts = []
    for joint, kind, link in joints:
        parts.append(f"""  <joint name="{joint}" type="{kind}">
    <parent link="arm_mount"/><child link="{link}"/><axis xyz="0 0 1"/>
  </joint>
  <link name="{link}"><inertial><origin xyz="0.1 0 0"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>""")
    return "\n".join(parts) + "\n</robot>"


def SAME(text: str) -> str:  # noqa: N802 - a case that changes only the options
    return text


def chassis_mass(value: str):
    return lambda t: t.replace('<mass value="20.0"/>', f'<mass value="{value}"/>')


XACRO = """<?xml version="1.0"?>
<robot name="base" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="r" value="0.1"/>
  <link name="chassis"/>
</robot>"""
MIMIC = ('<axis xyz="0 1 0"/>\n  </joint>\n  <link name="right_wheel">',
         '<axis xyz="0 1 0"/>\n    <mimic joint="{leader}"/>\n  </joint>\n'
         '  <link name="right_wheel">')

ARM_LAMBDA = arm(("lambda_joint", "revolute", "l1"))

# (id, edit of the base file's text, options of from_urdf, what the one line must contain)
CASES = [
    ("missing mass", lambda t: t.replace('      <mass value="20.0"/>\n', ""), WHEELS,
     ["link 'chassis'", "no <mass>", "add <mass"]),
    ("negative mass", chassis_mass("-2"),
     WHEELS, ["link 'chassis'", "mass -2 kg is negative", "give the link's mass"]),
    ("zero mass with inertia", chassis_mass("0"),
     WHEELS, ["link 'chassis'", "mass 0 kg with a non-zero inertia tensor"]),
    ("infinite mass", chassis_mass("inf"), WHEELS,
     ["robot.urdf:10: link 'chassis'", '<mass value="inf">', "not finite"]),
    ("mass not a number", chassis_mass("heavy"), WHEELS,
     ["robot.urdf:10: link 'chassis'", '<mass value="heavy">', "not a number",
      "give one number in kg"]),
    ("huge mass", chassis_mass("1e15"), WHEELS,
     ["robot.urdf:10: link 'chassis'", "1e+15 kg is larger than 1e+12"]),
    ("origin not a number", lambda t: t.replace('<origin xyz="0 0.23 0" rpy="0 0 0"/>',
                                                '<origin xyz="0 0.23" rpy="0 0 0"/>'), WHEELS,
     ["joint 'left_wheel_joint'", '<origin xyz="0 0.23">: 2 numbers, not 3']),
    ("inertia not positive definite",
     lambda t: t.replace('ixx="0.304166666667"', 'ixx="-0.3"'), WHEELS,
     ["link 'chassis'", "not positive semi-definite", "tolerance", "fix ixx..iyz"]),
    ("triangle inequality",  # Ixx = Iyy = 0.001, Izz = 1: no mass distribution has them
     lambda t: t.replace('ixx="0.304166666667" iyy="0.6375" izz="0.866666666667"',
                         'ixx="0.001" iyy="0.001" izz="1"'), WHEELS,
     ["link 'chassis'", "triangle inequality", "fix ixx..iyz"]),
    ("wheel joint prismatic",
     lambda t: t.replace('name="left_wheel_joint" type="continuous"',
                         'name="left_wheel_joint" type="prismatic"'), WHEELS,
     ["joint 'left_wheel_joint'", "continuous or revolute, not prismatic"]),
    ("wheel axis vertical",
     lambda t: t.replace('<child link="left_wheel"/>\n    <origin xyz="0 0.23 0" rpy="0 0 0"/>\n'
                         '    <axis xyz="0 1 0"/>',
                         '<child link="left_wheel"/>\n    <origin xyz="0 0.23 0" rpy="0 0 0"/>\n'
                         '    <axis xyz="0 0 1"/>'), WHEELS,
     ["joint 'left_wheel_joint'", "not horizontal in the base frame", "fix <axis>"]),
    ("wheel axis tilted by the origin",
     lambda t: t.replace('<origin xyz="0 0.23 0" rpy="0 0 0"/>',
                         '<origin xyz="0 0.23 0" rpy="0.3 0 0"/>'), WHEELS,
     ["joint 'left_wheel_joint'", "not horizontal"]),
    ("wheel radius zero", SAME, "wheels={'left_wheel_joint': 0, 'right_wheel_joint': "
     "0.1}, massless=('caster_swivel_joint',)",
     ["joint 'left_wheel_joint'", "wheel radius 0 m is not positive", "wheels={'left_wheel_"]),
    ("wheel radius negative in the file", lambda t: t.replace(
        '<cylinder radius="0.1" length="0.04"/>', '<cylinder radius="-0.1" length="0.04"/>', 1),
     WHEELS, ["joint 'left_wheel_joint'", "wheel radius -0.1 m is not positive",
              "geometry of link 'left_wheel'"]),
    ("wheels one string", SAME, "wheels='left_wheel_joint'",
     ["wheels", "is one name, not a tuple", "wheels=('left_wheel_joint',)"]),
    ("locked value a word", SAME, WHEELS.replace(
        "massless=('caster_swivel_joint',)", "locked={'caster_swivel_joint': 'straight', "
        "'caster_wheel_joint': 0}"),
     ["locked", "'straight' of joint 'caster_swivel_joint' is not a number",
      "locked={'caster_swivel_joint': 0.0}"]),
    ("unknown wheel", SAME, "wheels=('left_wheel_joint', 'front_wheel_joint')",
     ["wheels", "'front_wheel_joint' is not a joint of the file", "fix the name"]),
    ("unknown locked joint", SAME, WHEELS + ", locked={'caster_joint': 0.0}",
     ["locked", "'caster_joint' is not a joint of the file", "caster_swivel_joint"]),
    ("locked fixed joint", SAME, WHEELS + ", locked={'arm_mount_joint': 0.3}",
     ["locked", "'arm_mount_joint' is a fixed joint: it has no coordinate to lock",
      "remove it from locked"]),
    ("floating joint", lambda t: t.replace("</robot>", FLOATING_ARM), WHEELS,
     ["joint 'arm_joint'", "floating joint inside the tree", "remove the joint"]),
    ("planar joint", lambda t: t.replace("</robot>", FLOATING_ARM.replace("floating",
                                                                         "planar")),
     WHEELS, ["joint 'arm_joint'", "planar joint"]),
    ("closed loop", lambda t: t.replace("</robot>", """  <joint name="loop_joint" type="fixed">
    <parent link="left_wheel"/>
    <child link="right_wheel"/>
  </joint>
</robot>"""), WHEELS, ["joint 'loop_joint'", "closed loop", "remove one of the two joints"]),
    ("does not parse", lambda t: t.replace('<link name="caster_fork">', '<link name="caster_fork"'),
     WHEELS, ["not well-formed XML", "fix the file at that line"]),
    ("xacro source", lambda t: XACRO, "base='fixed'",
     ["robot.urdf", "xacro", "`xacro robot.urdf > robot_expanded.urdf`"]),
    ("mesh-only link", lambda t: re.sub(
        r'<link name="left_wheel">.*?</link>',
        '<link name="left_wheel">\n    <visual><geometry><mesh filename="wheel.stl"/>'
        '</geometry></visual>\n  </link>', t, count=1, flags=re.S),
     "wheels={'left_wheel_joint': 0.1, 'right_wheel_joint': 0.1}, "
     "massless=('caster_swivel_joint',)",
     ["link 'left_wheel'", "geometry but no <inertial>", "add <inertial>"]),
    ("mimic of an unknown joint", lambda t: t.replace(MIMIC[0], MIMIC[1].format(leader="axle")),
     WHEELS.replace("wheels=('left_wheel_joint', 'right_wheel_joint')",
                    "wheels=('left_wheel_joint',)"),
     ["joint 'right_wheel_joint'", "mimics joint 'axle', which is not a joint of the file"]),
    ("mimic joint as a wheel", lambda t: t.replace(MIMIC[0],
                                                   MIMIC[1].format(leader="left_wheel_joint")),
     WHEELS, ["joint 'right_wheel_joint'", "listed in wheels but a mimic joint"]),
    # names that are one symbol after sanitizing: refused naming both, with the fix
    ("links one symbol", lambda t: t.replace("</robot>", arm(("j1", "fixed", "l-1"),
                                                             ("j2", "fixed", "l_1"))), WHEELS,
     ["link 'l_1'", "link 'l-1' (line", "both 'l_1' as a symbol name", "rename one"]),
    ("joints one symbol", lambda t: t.replace("</robot>", arm(("a-b", "revolute", "l1"),
                                                              ("a_b", "revolute", "l2"))),
     WHEELS, ["joint 'a_b'", "also the coordinate of joint 'a-b'", "names={'a_b': 'a_b_q'}"]),
    ("joints one symbol, kept symbolic", lambda t: t.replace("</robot>", arm(
        ("a-b", "revolute", "l1"), ("a_b", "revolute", "l2"))),
     WHEELS + ", names={'a-b': 'ab1', 'a_b': 'ab2'}, symbolic=('x_a_b',)",
     ["joint 'a_b'", "its parameter x_a_b (symbolic=) is also that of robot.urdf:", "joint 'a-b'"]),
    ("joint named like the base's x", lambda t: t.replace("</robot>", arm(
        ("x_joint", "revolute", "l1"))), WHEELS,
     ["joint 'x_joint'", "also the base's coordinate 'x'", "names={'x_joint': 'x_q'}"]),
    ("joint named a keyword", lambda t: t.replace("</robot>", arm(
        ("lambda_joint", "revolute", "l1"))), WHEELS,
     ["joint 'lambda_joint'", "coordinate name 'lambda'", "keyword",
      "names={'lambda_joint': 'lambda_q'}"]),
    ("accented names one symbol", lambda t: t.replace("</robot>", arm(
        ("épaule", "revolute", "l1"), ("epaule", "revolute", "l2"))), WHEELS,
     ["joint 'epaule'", "also the coordinate of joint 'épaule'"]),
    ("names= gives a clash", lambda t: t.replace("</robot>", arm(("j1", "revolute", "l1"))),
     WHEELS + ", names={'j1': 'left_wheel'}",
     ["joint 'j1'", "'left_wheel' is also the coordinate of joint 'left_wheel_joint'"]),
]


@pytest.mark.parametrize(("edit", "options", "expected"), [c[1:] for c in CASES],
                         ids=[c[0] for c in CASES])
def test_bad_file_one_line_exit_2_nothing_written(tmp_path, edit, options, expected):
    models = tmp_path / "models"
    models.mkdir()
    text = edit(BASE.read_text())
    assert (text != BASE.read_text()) == (edit is not SAME)
    (models / "robot.urdf").write_text(text)
    (models / "bad.py").write_text(
        "from pathlib import Path\n"
        "from derive.urdf import from_urdf\n"
        f"MODEL = from_urdf(Path(__file__).parent / 'robot.urdf', name='bad', {options})\n")
    out = tmp_path / "out"
    # through the CLI in its own process (a forked pool worker of pytest's process died here)
    res = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out",
                          str(out)], cwd=ROOT, capture_output=True, text=True, timeout=300)
    status = res.returncode
    err = "\n".join(ln for ln in res.stderr.strip().splitlines()
                    if not ln.startswith("derive: "))  # derive's progress lines aside
    assert status == 2
    assert len(err.splitlines()) == 1, err
    assert err.startswith("error: model 'bad': robot.urdf"), err
    for piece in expected:
        assert piece in err, err
    assert not out.exists()


def test_error_names_the_line(tmp_path):
    """The line in the message is the line of the bad link in the file."""
    from derive.errors import ModelError
    from derive.urdf import from_urdf

    text = BASE.read_text().replace('ixx="0.304166666667"', 'ixx="-0.3"')
    path = tmp_path / "robot.urdf"
    path.write_text(text)
    with pytest.raises(ModelError) as info:
        from_urdf(path, name="bad", wheels=("left_wheel_joint", "right_wheel_joint"))
    line = line_of(text, '<link name="chassis">')
    assert f"robot.urdf:{line}: link 'chassis'" in str(info.value)
    broken = text.replace('<link name="caster_fork">', '<link name="caster_fork"')
    path.write_text(broken)
    line = line_of(broken, '<link name="caster_fork"') + 1  # where the tag should have closed
    with pytest.raises(ModelError, match=rf"robot.urdf:{line}: not well-formed XML"):
        from_urdf(path, name="bad")


def derive_cli(tmp_path, files: dict[str, str]):
    """``python -m derive --models DIR --out OUT`` on the files: (exit status, stderr lines,
    OUT)."""
    models = tmp_path / "models"
    models.mkdir()
    for name, text in files.items():
        (models / name).write_text(text)
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out",
                          str(out)], cwd=ROOT, capture_output=True, text=True, timeout=300)
    return res.returncode, [ln for ln in res.stderr.strip().splitlines()
                            if not ln.startswith("derive: ")], out  # progress lines aside


def test_four_defects_four_lines_in_one_run(tmp_path):
    """A negative mass, an indefinite tensor beyond the tolerance, a wheel with a vertical axis
    and an unknown joint in locked: all four reported by one run, one line each, exit 2,
    nothing written."""
    text = BASE.read_text().replace('<mass value="20.0"/>', '<mass value="-20"/>')
    text = text.replace('<inertia ixx="0.00014" iyy="0.00014" izz="0.00025"',
                        '<inertia ixx="0.00014" iyy="-0.00014" izz="0.00025"')  # caster wheel
    text = text.replace('<origin xyz="0 -0.23 0" rpy="0 0 0"/>\n    <axis xyz="0 1 0"/>',
                        '<origin xyz="0 -0.23 0" rpy="0 0 0"/>\n    <axis xyz="0 0 1"/>')
    status, err, out = derive_cli(tmp_path, {"robot.urdf": text, "bad.py": (
        "from derive.urdf import from_urdf\n"
        "MODEL = from_urdf('robot.urdf', name='bad', wheels=('left_wheel_joint', "
        "'right_wheel_joint'), locked={'caster_swivel_joint': 0.0, 'caster_joint': 0.0})\n")})
    assert status == 2
    assert len(err) == 4, err
    assert all(line.startswith("error: model 'bad': robot.urdf") for line in err), err
    def at(tag: str) -> str:
        return f"robot.urdf:{line_of(text, tag)}"

    expected = [
        (f"{at('<link name=' + chr(34) + 'chassis')}: link 'chassis'", "mass -20 kg is negative"),
        (f"{at('<link name=' + chr(34) + 'caster_wheel')}: link 'caster_wheel'",
         "not positive semi-definite"),
        ("robot.urdf: locked", "'caster_joint' is not a joint of the file"),
        (f"{at('<joint name=' + chr(34) + 'right_wheel_joint')}: joint 'right_wheel_joint'",
         "not horizontal"),
    ]
    for (where, problem), line in zip(expected, err, strict=True):
        assert where in line and problem in line, (where, problem, line)
    assert not out.exists()


def test_massless_names_and_locked_apply_before_the_checks():
    """What massless= removes is not checked (a bad caster below the massless swivel); names=
    renames before the name checks (a joint named lambda_joint); locked= fixes a joint before
    the mass check of what it moves."""
    from derive.urdf import urdf_robot

    text = BASE.read_text().replace('<inertia ixx="0.0001" iyy="0.0001" izz="0.00005"',
                                    '<inertia ixx="-1" iyy="0.0001" izz="0.00005"')
    text = text.replace("</robot>", ARM_LAMBDA)
    wheels = ("left_wheel_joint", "right_wheel_joint")
    with pytest.raises(ModelError) as info:
        urdf_robot("robot.urdf", name="m", text=text, wheels=wheels)
    assert [line.split(": ")[2] for line in info.value.lines] == [
        "link 'caster_fork'", "joint 'lambda_joint'"]
    robot = urdf_robot("robot.urdf", name="m", text=text, wheels=wheels,
                       massless=("caster_swivel_joint",), names={"lambda_joint": "lam"})
    assert "lam" in [v.name for v in robot.coordinates]
    locked = urdf_robot("robot.urdf", name="m", text=text.replace(
        '<link name="l1"><inertial><origin xyz="0.1 0 0"/><mass value="1"/>',
        '<link name="l1"><inertial><origin xyz="0.1 0 0"/><mass value="0"/>').replace(
        '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>',
        '<inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>'),
        wheels=wheels, massless=("caster_swivel_joint",), locked={"lambda_joint": 0.5})
    assert "lambda" not in [v.name for v in locked.coordinates]


def test_mount_by_a_massless_frame_is_refused(tmp_path):
    """mount(..., arm_root="base") on the UR5: its link 'base' is a massless frame with nothing
    below it, so the arm would be empty (a base with no arm and no warning): refused."""
    status, err, out = derive_cli(tmp_path, {"bad.py": (
        "from derive.urdf import from_urdf, packaged\n"
        "from derive.urdf.assemble import mount\n"
        f"TEXT = mount({str(BASE)!r}, packaged('ur_description/urdf/ur5_robot.urdf'), "
        "at='arm_mount', arm_root='base', name='bad')\n"
        "MODEL = from_urdf('bad.urdf', name='bad', text=TEXT, wheels=('left_wheel_joint', "
        "'right_wheel_joint'), massless=('caster_swivel_joint',))\n")})
    assert status == 2
    assert err == ["error: model 'bad': ur5_robot.urdf: arm_root 'base': carries no mass and "
                   "nothing below it does: the mounted arm would be empty; mount by a link at "
                   "or above its links with mass (base_link, shoulder_link, upper_arm_link, "
                   "forearm_link, wrist_1_link, wrist_2_link, wrist_3_link), e.g. "
                   "arm_root='base_link'"], err
    assert not out.exists()


def test_a_bad_number_does_not_hide_the_other_problems():
    """A number yourdfpy cannot read is reported with the file's other problems: each gets
    its line (the element's), in file order."""
    from derive.urdf import urdf_robot

    text = BASE.read_text().replace('<mass value="20.0"/>', '<mass value="heavy"/>')
    text = text.replace('<mass value="0.3"/>', '<mass value="-1"/>')
    text = text.replace('<origin xyz="0 0.23 0" rpy="0 0 0"/>', '<origin xyz="0 inf 0"/>')
    with pytest.raises(ModelError) as info:
        urdf_robot("robot.urdf", name="m", text=text,
                   wheels=("left_wheel_joint", "right_wheel_joint"))
    assert [line.split(": ", 3)[1:3] for line in info.value.lines] == [
        [f"robot.urdf:{line_of(text, 'heavy')}", "link 'chassis'"],
        [f"robot.urdf:{line_of(text, '0 inf 0')}", "joint 'left_wheel_joint'"],
        [f"robot.urdf:{line_of(text, '<link name=' + chr(34) + 'caster_fork')}",
         "link 'caster_fork'"]]
