"""The tanh rule over its whole stated domain: its reference (a smoothed five-term erf fit)
against quadrature of E[tanh X], X ~ N(x, w²), for x ∈ [−1e4, 1e4] and w ∈ [0, 1e3]
(`test_rules_reference.py` covers x ∈ [−20, 20], w ∈ [1e-3, 10] like every other rule)."""

from __future__ import annotations

import numpy as np
from scipy import special

from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite.rules import rule

GH_NODES, GH_WEIGHTS = np.polynomial.hermite_e.hermegauss(150)
GH_WEIGHTS = GH_WEIGHTS / np.sqrt(2.0 * np.pi)
L = 20.0  # tanh(±20) is ±1 to 1e-17: beyond, the integrand is the Gaussian's tail mass
_T, _TW = np.polynomial.legendre.leggauss(16)
_EDGES = np.linspace(-L, L, 801)
_A, _B = _EDGES[:-1, None], _EDGES[1:, None]
Y = (0.5 * (_B - _A) * _T + 0.5 * (_A + _B)).ravel()
YW = (0.5 * (_B - _A) * _TW).ravel()


def expected_tanh(x: float, w: float) -> float:
    """E[tanh X] by quadrature: Gauss–Hermite for narrow kernels, else Gauss–Legendre in y on
    [−L, L] (pieces of 0.05, where tanh turns) plus the exact tails P(X > L) − P(X < −L)."""
    if w == 0.0:
        return float(np.tanh(x))
    if w < 0.05:
        return float(np.sum(GH_WEIGHTS * np.tanh(x + w * GH_NODES)))
    inside = np.sum(YW * np.tanh(Y) * np.exp(-0.5 * ((Y - x) / w) ** 2)) / (w * np.sqrt(2.0 * np.pi))
    return float(inside + special.ndtr((x - L) / w) - special.ndtr((-L - x) / w))


def test_tanh_matches_quadrature_on_its_whole_domain() -> None:
    xs = np.concatenate([np.linspace(-30.0, 30.0, 241), np.geomspace(30.0, 1e4, 20),
                         -np.geomspace(30.0, 1e4, 20)])
    worst = 0.0
    for w in np.concatenate([[0.0], np.geomspace(1e-4, 1e3, 15)]):
        quad = np.array([expected_tanh(float(x), float(w)) for x in xs])
        worst = max(worst, float(np.abs(cf.tanh(xs, w) - quad).max()))
    assert worst <= rule("tanh").tolerance
    assert worst > 1e-7  # an approximation, as the record says (not exact)
    assert not rule("tanh").exact


def test_tanh_fit_is_a_probability_mixture() -> None:
    """Positive weights summing to 1: the helper is an average of erfs, so it stays in (−1, 1)
    (the record's `self_bounded`) and tends to ±1 as the original does."""
    assert all(a > 0.0 for a in cf.TANH_A) and abs(sum(cf.TANH_A) - 1.0) < 1e-12
    assert rule("tanh").self_bounded
    x = np.array([-1e4, -3.0, 0.0, 3.0, 1e4])
    for w in (0.0, 1e-3, 1.0, 1e3):
        assert np.all(np.abs(cf.tanh(x, w)) <= 1.0)
    assert abs(cf.tanh(np.array([1e4]), 0.0)[0] - 1.0) < 1e-12
