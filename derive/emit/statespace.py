"""The reduced dynamics, its state-space form and the linearizing feedback, as one description.

    M' eta' + V' + G' = S^T E tau                      (G' only where there is gravity)
    x = [q; eta],  x' = f(x) + g(x) tau,  f = [S eta; -M'^-1 (V' + G')],  g = [0; M'^-1 S^T E]
    tau = (S^T E)^-1 (M' u + V' + G')  gives  eta' = u

Each symbol names the kernel that computes it (``Term.kernel``), so the printed form can be
evaluated with the generated kernels (tests/report/test_statespace.py compares it with
``forward_dynamics`` and ``linearizing_torque`` at random states); the report prints these
strings and nothing else for the equations of motion (derive/emit/templates/equations.tex.jinja).
"""

from __future__ import annotations

from dataclasses import dataclass

from derive.derivation import Derivation


@dataclass(frozen=True)
class Term:
    """A symbol of the printed equations and the kernel that returns its value."""

    tex: str
    kernel: str


@dataclass(frozen=True)
class Dynamics:
    """M' eta' + sum(bias) = S^T E tau (and the unreduced M q'' + V + G = E tau - A^T lambda)."""

    bias: tuple[Term, ...]  # V', then G' where there is gravity
    full_bias: tuple[str, ...]  # V, then G
    constrained: bool  # A has rows (the multipliers enter the unreduced equation)

    @property
    def bias_sum(self) -> str:
        return " + ".join(t.tex for t in self.bias)

    @property
    def reduced(self) -> str:
        return rf"M'\dot\eta + {self.bias_sum} = S^{{T}} E\,\tau"

    @property
    def full(self) -> str:
        lam = r" - A^{T}(q)\lambda" if self.constrained else ""
        bias = " + ".join(r"V(q,\dot q)" if b == "V" else f"{b}(q)" for b in self.full_bias)
        return rf"M(q)\ddot q + {bias} = E(q)\tau{lam}"

    @property
    def drift(self) -> str:
        """The lower block of f(x)."""
        inner = self.bias_sum if len(self.bias) == 1 else f"({self.bias_sum})"
        return rf"-M'^{{-1}} {inner}"

    @property
    def state_space(self) -> str:
        return (r"f(x) = \begin{bmatrix} S\eta \\ " + self.drift + r" \end{bmatrix}, \qquad"
                r" g(x) = \begin{bmatrix} 0 \\ M'^{-1} S^{T} E \end{bmatrix}")

    @property
    def feedback(self) -> str:
        return rf"\tau = (S^{{T}} E)^{{-1}}(M' u + {self.bias_sum})"


def dynamics(dv: Derivation) -> Dynamics:
    """The description of ``dv``'s reduced dynamics (gravity where the model declares it)."""
    bias = [Term("V'", "reduced_bias")]
    full = ["V"]
    if dv.G is not None:
        bias.append(Term("G'", "reduced_gravity"))
        full.append("G")
    return Dynamics(tuple(bias), tuple(full), dv.A.rows > 0)


def evaluate(form: Dynamics, kernels, q, eta, tau, u, p) -> dict:
    """The printed state-space form and feedback law evaluated with the kernels' values of
    each printed symbol (NumPy, one state): {"xdot": f + g tau, "tau": the feedback at u}."""
    import numpy as np

    S = np.asarray(kernels.null_space(q, p))
    E = np.asarray(kernels.input_matrix(q, p))
    Mr = np.asarray(kernels.reduced_mass_matrix(q, p))
    args = {"reduced_bias": (q, eta, p), "reduced_gravity": (q, p)}
    bias = sum(np.asarray(getattr(kernels, t.kernel)(*args[t.kernel])) for t in form.bias)
    SE = S.T @ E
    xdot = np.concatenate([S @ eta, np.linalg.solve(Mr, -bias) + np.linalg.solve(Mr, SE @ tau)])
    return {"xdot": xdot, "tau": np.linalg.solve(SE, Mr @ u + bias)}
