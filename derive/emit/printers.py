"""Language printers for kernel expressions (SymPy printer subclasses, one per language)."""

from __future__ import annotations

import functools

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import PRECEDENCE


class NumpyKernelPrinter(NumPyPrinter):
    """NumPy code with the ``np.`` alias, integer powers kept exact and floats round-trippable."""

    ONE = "1"  # the numerator of a reciprocal

    def _module_format(self, fqn, register=True):
        name = super()._module_format(fqn, register)
        return "np." + name[len("numpy."):] if name.startswith("numpy.") else name

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.as_base_exp()
        if exp == sp.Rational(1, 2):
            return f"np.sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"{self.ONE}/np.sqrt({self._print(base)})"
        if exp.is_Integer and exp < 0:
            # 1/x**2, 1/(x + y)**2, 1/(x + y): the denominator binds tighter than '/'.
            return (f"{self.ONE}/"
                    f"{self.parenthesize(base ** -exp, PRECEDENCE['Mul'], strict=False)}")
        if exp.is_Integer:
            return f"{self.parenthesize(base, PRECEDENCE['Pow'], strict=False)}**{int(exp)}"
        return super()._print_Pow(expr, rational)

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_Rational(self, expr):
        return f"{expr.p}/{expr.q}"


class MathKernelPrinter(NumpyKernelPrinter):
    """Plain Python floats and the math module: the single-state fast path of kernels.py.

    Integers other than 0 are float literals (``2.0*x``, ``1.0/x``): the same value, and
    CPython's arithmetic specialized for two floats runs (an int operand takes the generic
    path, about 12 ns more an operation on 3.11). A 0 stays ``0``, the zero entry of
    derive/emit/pybody.py.
    """

    ONE = "1.0"

    NAMES = {"np.arctan2": "math.atan2", "np.arcsin": "math.asin", "np.arccos": "math.acos",
             "np.arctan": "math.atan"}

    def doprint(self, expr, assign_to=None):
        code = super().doprint(expr, assign_to)
        for old, new in self.NAMES.items():
            code = code.replace(old + "(", new + "(")
        return code.replace("np.", "math.")

    def _print_Pow(self, expr, rational=False):
        # a square of a name as one product, in parentheses as the C kernels print it: a float
        # ** is a libm pow call, several times a multiplication, and x*x is what NumPy's
        # x**2 (np.square) and the C kernels' (x*x) compute
        base, exp = expr.as_base_exp()
        if base.is_Symbol and exp in (2, -2):
            x = self._print(base)
            return f"({x}*{x})" if exp > 0 else f"1.0/({x}*{x})"
        return super()._print_Pow(expr, rational)

    def _print_Integer(self, expr):
        return "0" if expr == 0 else repr(float(expr))

    def _print_sign(self, expr):
        return f"_sign({self._print(expr.args[0])})"

    def _print_Abs(self, expr):
        return f"abs({self._print(expr.args[0])})"


class CKernelPrinter(C99CodePrinter):
    """C99 code for the generated kernels.

    Small integer and half-integer powers become products and ``sqrt`` (no ``pow`` call,
    so loops over states vectorize);
    floats are printed round-trippably (``repr``, always with a '.' or an exponent so they
    are double literals), and so are integers past 2^53;
    ``sin``/``cos`` go through ``nhgen_sin``/``nhgen_cos``, the branch-free, vectorizable
    implementations defined at the top of every ``kernels.c`` (``c_macros.jinja``), so a
    single call and a batched call give the same bits.
    """

    MAX_PRODUCT_POWER = 8

    def __init__(self, settings=None):
        super().__init__(settings or {})
        self.known_functions = dict(self.known_functions, sin="nhgen_sin", cos="nhgen_cos")

    def _product(self, base, n: int) -> str:
        b = self.parenthesize(base, PRECEDENCE["Atom"], strict=True)
        return "*".join([b] * n)

    def _print_Pow(self, expr):
        base, exp = expr.as_base_exp()
        if exp.is_Integer and 1 < abs(int(exp)) <= self.MAX_PRODUCT_POWER:
            prod = self._product(base, abs(int(exp)))
            return f"({prod})" if exp > 0 else f"(1.0/({prod}))"
        if exp == -1:
            return f"(1.0/{self.parenthesize(base, PRECEDENCE['Atom'], strict=True)})"
        if exp == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1.0/sqrt({self._print(base)}))"
        if exp.is_Rational and exp.q == 2 and abs(exp.p) <= 2 * self.MAX_PRODUCT_POWER + 1:
            # x^(k/2) = x^((k-1)/2) sqrt(x): no pow call (pow does not vectorize)
            n = (abs(int(exp.p)) - 1) // 2
            root = f"sqrt({self._print(base)})"
            prod = f"{self._product(base, n)}*{root}" if n else root
            return f"({prod})" if exp > 0 else f"(1.0/({prod}))"
        return super()._print_Pow(expr)

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_Integer(self, expr):
        # beyond 2^53 a double literal (as NumPy converts a Python int): a C integer literal
        # past 2^63 does not exist (exact URDF decimals give such coefficients)
        return repr(float(expr)) if abs(int(expr)) > 2**53 else super()._print_Integer(expr)


@functools.lru_cache(maxsize=1 << 16)
def numpy_code(expr: sp.Expr) -> str:
    """NumPy code of ``expr`` (memoized: kernels of the same blocks print the same
    temporaries; SymPy's equality is structural, so 2 and 2.0 are told apart)."""
    return NumpyKernelPrinter({"fully_qualified_modules": True}).doprint(expr)


@functools.lru_cache(maxsize=1 << 16)
def math_code(expr: sp.Expr) -> str:
    return MathKernelPrinter({"fully_qualified_modules": True}).doprint(expr)


@functools.lru_cache(maxsize=1 << 16)
def c_code(expr: sp.Expr) -> str:
    return CKernelPrinter().doprint(expr)


#: The printers' setting that prints a sum's terms and a product's factors in the order SymPy
#: stores them (deterministic: SymPy sorts them as it builds each sum and product) instead of
#: sorting them again for display, which is most of the printers' time
STORED = {"order": "none"}


@functools.lru_cache(maxsize=1 << 16)
def numpy_code_stored(expr: sp.Expr) -> str:
    """:func:`numpy_code` in SymPy's stored order (:data:`STORED`): the kernels of a tree's
    recursions (thousands of short named values)."""
    return NumpyKernelPrinter({"fully_qualified_modules": True, **STORED}).doprint(expr)


@functools.lru_cache(maxsize=1 << 16)
def math_code_stored(expr: sp.Expr) -> str:
    return MathKernelPrinter({"fully_qualified_modules": True, **STORED}).doprint(expr)


@functools.lru_cache(maxsize=1 << 16)
def c_code_stored(expr: sp.Expr) -> str:
    return CKernelPrinter(dict(STORED)).doprint(expr)
