"""Bad URDF files: one error line naming the file, the link or joint and the fix; exit 2;
nothing written. Each case edits the differential-drive base of derive/models/urdf/ into a
bad file and runs ``python -m derive --models DIR`` on a model file that imports it."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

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


# (id, edit of the base file's text, options of from_urdf, what the one line must contain)
CASES = [
    ("missing mass", lambda t: t.replace('      <mass value="20.0"/>\n', ""), WHEELS,
     ["link 'chassis'", "no <mass>", "add <mass"]),
    ("negative mass", lambda t: t.replace('<mass value="20.0"/>', '<mass value="-2"/>'),
     WHEELS, ["link 'chassis'", "mass -2 kg is not positive", "give the link's mass"]),
    ("zero mass with inertia", lambda t: t.replace('<mass value="20.0"/>',
                                                   '<mass value="0"/>'),
     WHEELS, ["link 'chassis'", "not positive"]),
    ("inertia not positive definite",
     lambda t: t.replace('ixx="0.304166666667"', 'ixx="-0.3"'), WHEELS,
     ["link 'chassis'", "not positive definite", "fix ixx..iyz"]),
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
    ("unknown wheel", lambda t: t, "wheels=('left_wheel_joint', 'front_wheel_joint')",
     ["wheels", "'front_wheel_joint' is not a joint of the file", "fix the name"]),
    ("unknown locked joint", lambda t: t, WHEELS + ", locked={'caster_joint': 0.0}",
     ["locked", "'caster_joint' is not a joint of the file", "caster_swivel_joint"]),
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
    ("mesh-only link", lambda t: re.sub(
        r'<link name="left_wheel">.*?</link>',
        '<link name="left_wheel">\n    <visual><geometry><mesh filename="wheel.stl"/>'
        '</geometry></visual>\n  </link>', t, count=1, flags=re.S),
     "wheels={'left_wheel_joint': 0.1, 'right_wheel_joint': 0.1}, "
     "massless=('caster_swivel_joint',)",
     ["link 'left_wheel'", "geometry but no <inertial>", "add <inertial>"]),
    ("mimic joint", lambda t: t.replace(
        '<axis xyz="0 1 0"/>\n  </joint>\n  <link name="right_wheel">',
        '<axis xyz="0 1 0"/>\n    <mimic joint="left_wheel_joint"/>\n  </joint>\n'
        '  <link name="right_wheel">'), WHEELS,
     ["joint 'right_wheel_joint'", "mimic joints are not supported", "lock it"]),
]


@pytest.mark.parametrize(("edit", "options", "expected"), [c[1:] for c in CASES],
                         ids=[c[0] for c in CASES])
def test_bad_file_one_line_exit_2_nothing_written(tmp_path, edit, options, expected):
    models = tmp_path / "models"
    models.mkdir()
    text = edit(BASE.read_text())
    assert text != BASE.read_text() or "is not a joint" in expected[1]
    (models / "robot.urdf").write_text(text)
    (models / "bad.py").write_text(
        "from pathlib import Path\n"
        "from derive.urdf import from_urdf\n"
        f"MODEL = from_urdf(Path(__file__).parent / 'robot.urdf', name='bad', {options})\n")
    out = tmp_path / "out"
    # through the CLI in its own process (a forked pool worker of pytest's process died here)
    res = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out",
                          str(out)], cwd=ROOT, capture_output=True, text=True, timeout=300)
    status, err = res.returncode, res.stderr.strip()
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
