"""How the canonical trigonometric form (derive/mechanics/planar.py) grows with the number of
angles in a rotation chain, and what the two routes to a body's angular velocity cost.

For a chain of k elementary rotations about alternating axes (z, y, x, z, ...) by k
independent angles: the number of Fourier terms of the canonical form of R[0, 0] (the
product of k factors, each cos or sin of one angle, expands into up to 2^(k-1) terms
cos(+-a1 +- a2 ...)), and the CPU seconds of the body-frame angular velocity Jacobian by
vee(R^T dR/dq) (derive/mechanics/spatial.py: angular_jacobian, the route of a rotation
matrix) and factor by factor (chain_jacobians, the route of a chain), each in a fresh memo.

    python -m bench.trig_form        (also part of `make bench`)
"""

from __future__ import annotations

import time

import sympy as sp


def measure(max_angles: int = 5) -> list[dict]:
    from derive.mechanics import planar
    from derive.mechanics.spatial import angular_jacobian, chain_jacobians
    from derive.spec import Model, Var, chain_matrix

    rows = []
    for k in range(1, max_angles + 1):
        names = [f"a{i}" for i in range(k)]
        model = Model(name="chain", title="", source="", coordinates=tuple(
            Var(n, "rad", "") for n in names), speeds=(), inputs=(), params=(), bodies=(),
            constraints=(), actuated_rates=())
        chain = tuple(("zyx"[i % 3], s) for i, s in enumerate(model.q))
        R = chain_matrix(chain)
        planar._MEMO.clear()
        terms = len(sp.Add.make_args(planar.canon(sp.expand(R[0, 0]))))
        planar._MEMO.clear()
        c0 = time.process_time()
        Jm = angular_jacobian(model, R)
        matrix_s = time.process_time() - c0
        planar._MEMO.clear()
        c0 = time.process_time()
        Jc, _ = chain_jacobians(model, chain)
        chain_s = time.process_time() - c0
        size = lambda J: sum(sp.count_ops(e) for e in J)  # noqa: E731
        rows.append({"angles": k, "fourier_terms_R00": terms, "matrix_route_s": matrix_s,
                     "chain_route_s": chain_s, "ops_matrix_route": int(size(Jm)),
                     "ops_chain_route": int(size(Jc))})
    return rows


def markdown(rows: list[dict]) -> list[str]:
    out = ["## Canonical trig form against the number of angles (bench/trig_form.py)", "",
           "| angles | Fourier terms of R[0,0] | J_w via R^T dR [s CPU] | J_w by factors [s CPU] "
           "| ops (R^T dR) | ops (factors) |", "|---|---|---|---|---|---|"]
    out += [f"| {r['angles']} | {r['fourier_terms_R00']} | {r['matrix_route_s']:.2f} | "
            f"{r['chain_route_s']:.2f} | {r['ops_matrix_route']} | {r['ops_chain_route']} |"
            for r in rows]
    return out + [""]


if __name__ == "__main__":
    print("\n".join(markdown(measure())))
