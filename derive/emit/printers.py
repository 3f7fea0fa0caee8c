"""Language printers for kernel expressions (SymPy printer subclasses, one per language)."""

from __future__ import annotations

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter


class NumpyKernelPrinter(NumPyPrinter):
    """NumPy code with the ``np.`` alias, integer powers kept exact and floats round-trippable."""

    def _module_format(self, fqn, register=True):
        name = super()._module_format(fqn, register)
        return "np." + name[len("numpy."):] if name.startswith("numpy.") else name

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.as_base_exp()
        if exp == sp.Rational(1, 2):
            return f"np.sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"1/np.sqrt({self._print(base)})"
        if exp.is_Integer and exp < 0:
            return f"1/{self.parenthesize(base ** -exp, 3)}"
        if exp.is_Integer:
            return f"{self.parenthesize(base, 4)}**{int(exp)}"
        return super()._print_Pow(expr, rational)

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_Rational(self, expr):
        return f"{expr.p}/{expr.q}"


class CKernelPrinter(C99CodePrinter):
    """C99 code: small integer powers as products, floats with 17 significant digits."""

    def _print_Pow(self, expr):
        base, exp = expr.as_base_exp()
        if exp.is_Integer and 1 < abs(int(exp)) <= 4:
            b = self.parenthesize(base, 100)
            prod = "*".join([b] * abs(int(exp)))
            return f"({prod})" if exp > 0 else f"(1.0/({prod}))"
        if exp == -1:
            return f"(1.0/{self.parenthesize(base, 100)})"
        if exp == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1.0/sqrt({self._print(base)}))"
        return super()._print_Pow(expr)

    def _print_Float(self, expr):
        return f"{float(expr):.17g}"


def numpy_code(expr: sp.Expr) -> str:
    return NumpyKernelPrinter({"fully_qualified_modules": True}).doprint(expr)


def c_code(expr: sp.Expr) -> str:
    return CKernelPrinter().doprint(expr)
