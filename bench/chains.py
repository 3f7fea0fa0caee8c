"""Serial chains written as URDF (the bench's scaling case, issue 28): ``n`` links in a row on
a fixed base, joint k revolute about z, y, x in turn, every link a uniform box 0.3 m long
along its parent's x axis with its own mass and inertia (no symmetry for the engine to use).

    python -m bench.chains 8 DIR     writes DIR/chain8.urdf and DIR/chain8.py (a model file)

so that ``python -m derive --models DIR --out OUT`` derives it like any outside model.
"""

from __future__ import annotations

import sys
from pathlib import Path

AXES = ("0 0 1", "0 1 0", "1 0 0")


def chain_urdf(n: int, name: str | None = None) -> str:
    """The URDF text of an ``n``-joint serial chain (module docstring)."""
    name = name or f"chain{n}"
    links, joints = [], []
    for k in range(n + 1):
        mass = 1.0 + 0.1 * k
        ixx, iyy, izz = 0.01 + 0.001 * k, 0.02 + 0.001 * k, 0.025 + 0.002 * k
        links.append(
            f'  <link name="link{k}">\n'
            f'    <inertial><origin xyz="0.15 0.01 0.02" rpy="0 0 0"/><mass value="{mass:g}"/>\n'
            f'      <inertia ixx="{ixx:g}" ixy="0.001" ixz="0" iyy="{iyy:g}" iyz="0" '
            f'izz="{izz:g}"/></inertial>\n'
            f"  </link>")
    for k in range(n):
        joints.append(
            f'  <joint name="joint{k + 1}" type="revolute">\n'
            f'    <parent link="link{k}"/><child link="link{k + 1}"/>\n'
            f'    <origin xyz="{0.3 if k else 0.1} 0 0" rpy="0 0 0"/>'
            f'<axis xyz="{AXES[k % 3]}"/>\n'
            f'    <limit lower="-3" upper="3" effort="10" velocity="1"/>\n'
            f"  </joint>")
    return (f'<?xml version="1.0"?>\n<robot name="{name}">\n' + "\n".join(links) + "\n"
            + "\n".join(joints) + "\n</robot>\n")


def write_chain(n: int, folder: Path) -> Path:
    """``folder/chain<n>.urdf`` and the model file ``folder/chain<n>.py`` importing it; the
    model file's path is returned."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    name = f"chain{n}"
    (folder / f"{name}.urdf").write_text(chain_urdf(n, name))
    model = folder / f"{name}.py"
    model.write_text(
        f'"""A {n}-joint serial chain (bench/chains.py)."""\n'
        "from pathlib import Path\n\n"
        "from derive.urdf import from_urdf\n\n"
        f'MODEL = from_urdf(Path(__file__).with_name("{name}.urdf"), name="{name}", '
        f'base="fixed", title="{n}-joint serial chain")\n')
    return model


if __name__ == "__main__":
    print(write_chain(int(sys.argv[1]), Path(sys.argv[2])))
