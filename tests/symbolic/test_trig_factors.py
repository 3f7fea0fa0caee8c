"""derive/mechanics/trig_factors.py: the sine and cosine factors of a canonical trigonometric
polynomial that sympy.factor_list cannot see, checked by multiplying the pieces back."""

import sympy as sp

from derive.mechanics.planar import canon
from derive.mechanics.trig_factors import factored, split

th1, th2, th3, phi, l1, l2, x0, y0, xf, yf = sp.symbols(
    "th1 th2 th3 phi l1 l2 x0 y0 xf yf", real=True)


def _product_is(pieces, f):
    return sp.expand(canon(sp.Mul(*pieces)) - canon(f)) == 0


def test_yaw_pitch_pitch_det_splits_into_stretched_and_over_the_shoulder():
    """2 sin(th3) (l1 cos th2 + l2 cos(th2 + th3)) in canonical (Fourier) form is one
    factor to factor_list; split gives back the two singular sets."""
    f = canon(2 * sp.sin(th3) * (l1 * sp.cos(th2) + l2 * sp.cos(th2 + th3)))
    assert len(sp.factor_list(f)[1]) == 1  # what factor_list sees
    pieces = split(f)
    assert pieces[0] == sp.sin(th3)
    assert sp.expand(canon(pieces[1] - (l1 * sp.cos(th2) + l2 * sp.cos(th2 + th3)))) == 0
    assert _product_is([2, *pieces], f)


def test_cosine_factors_and_multiplicity():
    f = canon(sp.cos(th1) * sp.sin(th3) ** 2 * (l1 + l2 * sp.cos(th3)))
    pieces = split(f)
    assert pieces[:3] == [sp.cos(th1), sp.sin(th3), sp.sin(th3)]
    assert _product_is(pieces, f)


def test_a_factor_without_sine_or_cosine_factors_is_kept_as_it_is():
    for f in (sp.sin(th2),                                       # ddmm's det J factor
              (y0 - yf) * sp.cos(phi) - (x0 - xf) * sp.sin(phi),  # wmr's circle heading
              canon(l1 * sp.cos(th2) + l2 * sp.cos(th2 + th3)),
              sp.sqrt(x0**2 + sp.sin(phi) ** 2), x0 + y0):
        assert split(f) == [f]


def test_factored_det_prints_as_the_product_of_its_singular_sets():
    l, r, b = sp.symbols("l r b", real=True)  # noqa: E741
    det = sp.factor(canon(-l * l1 * l2 * r**2 / b * sp.sin(th3)
                          * (l1 * sp.cos(th2) + l2 * sp.cos(th2 + th3))))
    out = factored(det)
    assert out.has(sp.sin(th3)) and sp.expand(canon(out - det)) == 0
    assert factored(l * sp.sin(th2) / b) == l * sp.sin(th2) / b  # nothing to split: as is
