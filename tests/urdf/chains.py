"""Serial chains as URDF text for the tests and the bench: n links, joints turning about
alternating axes (z, y, x) with a prismatic joint along x every fourth, origins offset by
random translations, links with random masses, centres of mass and full inertia tensors
(principal moments meeting the triangle inequality, turned by a random rotation)."""

from __future__ import annotations

import numpy as np

KINDS = (("revolute", "0 0 1"), ("revolute", "0 1 0"), ("prismatic", "1 0 0"),
         ("revolute", "1 0 0"))


def chain_urdf(n: int, seed: int = 0) -> str:
    """The URDF text of the chain of ``n`` joints (module docstring)."""
    rng = np.random.default_rng(seed)

    def f(v) -> str:
        return " ".join(f"{x:.4f}" for x in v)

    out = [f'<robot name="chain{n}">', '<link name="link0"/>']
    for k in range(1, n + 1):
        kind, axis = KINDS[(k - 1) % len(KINDS)]
        a, b = rng.uniform(0.01, 0.1, 2)
        c = rng.uniform(abs(a - b) + 0.005, a + b - 0.005)
        out.append(f'<link name="link{k}"><inertial><origin xyz="{f(rng.uniform(-.1, .1, 3))}" '
                   f'rpy="{f(rng.uniform(-1, 1, 3))}"/><mass value="{rng.uniform(.5, 3):.4f}"/>'
                   f'<inertia ixx="{a:.5f}" iyy="{b:.5f}" izz="{c:.5f}" ixy="0" ixz="0" '
                   'iyz="0"/></inertial></link>')
        out.append(f'<joint name="j{k}" type="{kind}"><parent link="link{k - 1}"/>'
                   f'<child link="link{k}"/><origin xyz="{f(rng.uniform(-.2, .2, 3))}" '
                   f'rpy="0 0 0"/><axis xyz="{axis}"/><limit lower="-1" upper="1" '
                   'effort="10" velocity="1"/></joint>')
    out.append("</robot>")
    return "\n".join(out)
