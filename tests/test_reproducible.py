"""derivations.reproducible: the arithmetic behind every printed number, against mpmath and NumPy, and the
printer and namespace that route the catalog's evaluation through it."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import sympy as sp
from marine_ph.derivations import reproducible as rp
from marine_ph.derivations.numeric import lambdified, lambdify_printer, reproducible_lambdify
from marine_ph.derivations.reference_model import schur_stable, stability_limit, step_matrix

RNG = np.random.default_rng(20261224)


def _ulps(values: np.ndarray, exact: list[mpmath.mpf]) -> float:
    """Largest error of ``values`` in units of the last place of the exact results."""
    worst = 0.0
    with mpmath.workprec(200):
        for v, e in zip(values, exact):
            ulp = float(np.spacing(abs(float(e)))) if e != 0 else float(np.finfo(float).tiny)
            worst = max(worst, float(abs(mpmath.mpf(float(v)) - e) / ulp))
    return worst


ARGUMENTS = np.concatenate([RNG.uniform(-7.0, 7.0, 3000), RNG.uniform(-2e5, 2e5, 500), RNG.uniform(-1e7, 1e7, 20), [0.0, np.pi / 4, -np.pi / 2, 2e4]])


@pytest.mark.parametrize("name", ["sin", "cos"])
def test_sine_and_cosine_within_two_ulps_of_the_true_value(name: str) -> None:
    fn, exact = getattr(rp, name), getattr(mpmath, name)
    with mpmath.workprec(200):
        truth = [exact(mpmath.mpf(float(x))) for x in ARGUMENTS]
    assert _ulps(fn(ARGUMENTS), truth) <= 2.0
    # planted defect: a reduction with the two-part pi/2 (no p3) is off by far more near the zeros
    k = np.rint(ARGUMENTS * rp._TWO_OVER_PI)
    r = (ARGUMENTS - k * rp._P1) - k * rp._P2
    sloppy = np.where(np.mod(k, 2) == 0, np.sin(r), np.cos(r)) * np.where(np.mod(k, 4) >= 2, -1, 1)
    if name == "sin":
        assert _ulps(sloppy, truth) > 2.0


def test_scalars_and_shapes_pass_through() -> None:
    assert isinstance(rp.sin(0.5), float) and rp.sin(0.5) == float(mpmath.sin(0.5))
    x = RNG.uniform(-3, 3, (4, 5, 2))
    assert rp.cos(x).shape == x.shape
    assert rp.tan(np.array([0.25]))[0] == pytest.approx(np.tan(0.25), rel=4e-16)


def test_integer_powers_and_the_exact_decades() -> None:
    x = RNG.uniform(-5, 5, 1000)
    for k in (2, 3, 4, 7, -1, -2, -3):
        with mpmath.workprec(200):
            truth = [mpmath.mpf(float(v)) ** k for v in x]
        assert _ulps(rp.ipow(x, k), truth) <= abs(k) + 1
    assert rp.ipow(3.0, 0) == 1.0 and rp.ipow(2.0, 10) == 1024.0
    grid = rp.decades(-12, 0, 20)
    with mpmath.workprec(200):
        assert all(float(g) == float(mpmath.power(10, mpmath.mpf(-12) + mpmath.mpf(i) / 20)) for i, g in enumerate(grid))
    assert grid[0] == 1e-12 and grid[-1] == 1.0 and len(grid) == 241


def test_products_and_sums_equal_numpy_to_rounding() -> None:
    a, b = RNG.normal(size=(30, 6, 6)), RNG.normal(size=(30, 6, 4))
    x = RNG.normal(size=(30, 6))
    assert np.allclose(rp.matmul(a, b), a @ b, rtol=0, atol=1e-13)
    assert np.allclose(rp.matmul(x, a[0]), x @ a[0], rtol=0, atol=1e-13)
    assert np.allclose(rp.matmul(a[0], x[0]), a[0] @ x[0], rtol=0, atol=1e-13)
    for spec, ops in [("nij,nj->ni", (a, x)), ("nji,nj->ni", (a, x)), ("ni,nij,nj->n", (x, a, x)), ("nii->ni", (a,)), ("ni,nij,jk,nk->n", (x, a, a[1], x))]:
        assert np.allclose(rp.einsum(spec, *ops), np.einsum(spec, *ops), rtol=0, atol=1e-12), spec
    assert np.array_equal(rp.norm(x), np.sqrt(np.sum(x * x, axis=-1))) or np.allclose(rp.norm(x), np.linalg.norm(x, axis=-1), rtol=1e-15)
    # planted defect: a product that drops the last inner index is caught by the same comparison
    wrong = rp.matmul(a[..., :, :5], b[..., :5, :])
    assert not np.allclose(wrong, a @ b, rtol=0, atol=1e-13)


def test_solve_inverse_cholesky_and_eigenvalues() -> None:
    for n in (3, 6, 12):
        a = RNG.normal(size=(40, n, n))
        s = a + np.swapaxes(a, 1, 2)
        spd = rp.matmul(a, np.swapaxes(a, 1, 2)) + n * np.eye(n)
        rhs = RNG.normal(size=(40, n))
        x = rp.solve(a, rhs)
        assert np.abs(np.einsum("nij,nj->ni", a, x) - rhs).max() < 1e-11
        assert np.abs(np.einsum("nij,njk->nik", a, rp.inv(a)) - np.eye(n)).max() < 1e-10
        L = rp.cholesky(spd)
        assert np.abs(np.einsum("nij,nkj->nik", L, L) - spd).max() < 1e-12 * np.abs(spd).max()
        assert np.allclose(np.triu(L, 1), 0.0)
        lam = rp.eigvalsh(s)
        ref = np.linalg.eigvalsh(s)
        assert np.abs(lam - ref).max() <= 50 * n * np.finfo(float).eps * np.abs(ref).max()
        assert np.all(np.diff(lam, axis=-1) >= 0)
        gen = rp.gen_eigvalsh(s, spd)
        Lc = np.linalg.cholesky(spd)
        Li = np.linalg.inv(Lc)
        assert np.allclose(gen, np.linalg.eigvalsh(Li @ s @ np.swapaxes(Li, 1, 2)), rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match="not positive definite"):
        rp.cholesky(-np.eye(3))
    # only the lower triangle is read, as np.linalg.eigvalsh does
    m = np.array([[2.0, 100.0], [1.0, 2.0]])
    assert np.allclose(rp.eigvalsh(m), [1.0, 3.0])
    # planted defect: one Jacobi sweep is not enough for a 12 x 12 matrix
    saved = rp.MAX_SWEEPS
    try:
        rp.MAX_SWEEPS = 1
        assert np.abs(rp.eigvalsh(s) - ref).max() > 1e-8
    finally:
        rp.MAX_SWEEPS = saved


def test_the_numpy_printer_sends_powers_to_the_reproducible_functions() -> None:
    x, y = sp.symbols("x y")
    printer = lambdify_printer("reproducible")
    assert printer.doprint(x**3) == "ipow(x, 3)"
    assert printer.doprint(1 / x**2) == "ipow(x, -2)"
    assert printer.doprint(x ** sp.Rational(3, 2)) == "ipow(sqrt(x), 3)"
    assert printer.doprint(x**2.5) == "rpower(x, 2.5)"
    fn = lambdified([x, y], [sp.sin(x) * y**3 + sp.cos(y) ** -2], "reproducible")
    xs, ys = RNG.uniform(-3, 3, 50), RNG.uniform(-3, 3, 50)
    expected = rp.sin(xs) * rp.ipow(ys, 3) + rp.ipow(rp.cos(ys), -2)
    assert np.array_equal(fn(xs, ys)[0], expected)
    g = reproducible_lambdify([x], sp.tan(x) + x**3)
    assert np.array_equal(g(xs), rp.tan(xs) + rp.ipow(xs, 3))


def test_the_stability_limit_is_jurys_test_in_rationals() -> None:
    """schur_stable agrees with the spectral radius of step_matrix away from the boundary, and the limit it gives is
    a point where the radius crosses 1."""
    for _ in range(400):
        z, h, w = float(RNG.uniform(0.3, 2.0)), float(RNG.uniform(0.0, 3.0)), float(RNG.uniform(0.01, 5.0))
        radius = max(abs(np.linalg.eigvals(step_matrix(w, z, h / w))))
        if abs(radius - 1) > 1e-9:
            assert schur_stable(w, z, h / w) == (radius < 1)
    for zeta in (0.7, 1.0, 1.5):
        h = stability_limit(zeta)
        assert max(abs(np.linalg.eigvals(step_matrix(1.0, zeta, h * (1 - 1e-9))))) < 1
        assert max(abs(np.linalg.eigvals(step_matrix(1.0, zeta, h * (1 + 1e-9))))) > 1
