"""codegen.verify.error_ratio, the criterion behind every comparison of generated code with the reference.

The criterion: |got - ref| <= RTOL * max(|ref|, FLOOR * scale), scale = max |ref| over the whole set.
The cases below are computed by hand; the edge cases put an output one unit in the last place
inside and one outside the tolerance, in each precision.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from marine_ph.codegen.verify import FLOOR, RTOL, error_ratio, output_scale


def test_the_constants_are_the_documented_ones():
    assert RTOL == {"double": 1e-12, "float": 1e-5}
    assert FLOOR == {"double": 1e-2, "float": 0.2}


def test_exact_result_has_ratio_zero():
    ref = np.array([[1.0, -2.5, 0.0], [3.0, 0.0, 1e-30]])
    assert error_ratio(ref.copy(), ref, "double") == 0.0
    assert error_ratio(ref.copy(), ref, "float") == 0.0


@pytest.mark.parametrize(
    ("got", "ref", "precision", "expected"),
    [
        # |ref| = 2 is the scale: tolerance 2e-12; an error of 5e-13 is a quarter of it
        ([2.0 + 5e-13], [2.0], "double", 0.25),
        # a relative error: ref = -4, tolerance 4e-5, error 1e-5
        ([-4.0 + 1e-5], [-4.0], "float", 0.25),
        # the entry 0 next to an entry 10: tolerance 1e-12 * 1e-2 * 10 = 1e-13; error 3e-13
        ([10.0, 3e-13], [10.0, 0.0], "double", 3.0),
        # float floor: tolerance 1e-5 * 0.2 * 10 = 2e-5 for the entry 0.5 (below 0.2 * 10); error 1e-5
        ([10.0, 0.5 + 1e-5], [10.0, 0.5], "float", 0.5),
        # an entry above the floor is relative: ref 5 of scale 10, tolerance 5e-12; error 1e-12
        ([10.0, 5.0 - 1e-12], [10.0, 5.0], "double", 0.2),
        # the worst entry over every point decides; the scale is over every point (10, from the second):
        # 0.05 is below the floor 1e-2 * 10, tolerance 1e-13, error 2e-13
        ([[0.05 + 2e-13, 0.0], [10.0, 1e-13]], [[0.05, 0.0], [10.0, 0.0]], "double", 2.0),
    ],
)
def test_hand_computed_ratios(got, ref, precision, expected):
    assert error_ratio(np.array(got), np.array(ref), precision) == pytest.approx(expected, rel=1e-3)


def test_the_scale_is_over_the_whole_set_not_per_point():
    """The entry 0.01 at point 0 is small next to the 100 of point 1: its tolerance is absolute, 1e-12 * 1e-2 * 100."""
    ref = np.array([[0.01], [100.0]])
    got = ref + np.array([[5e-13], [0.0]])
    assert output_scale(ref) == 100.0
    assert error_ratio(got, ref, "double") == pytest.approx(0.5, rel=1e-3)
    # alone, the same point is judged relatively (tolerance 1e-14): 50 times the tolerance
    assert error_ratio(got[:1], ref[:1], "double") == pytest.approx(50.0, rel=1e-3)


def test_an_explicit_scale_replaces_the_set_maximum():
    ref = np.array([0.0, 1.0])
    got = np.array([1e-13, 1.0])
    assert error_ratio(got, ref, "double") == pytest.approx(10.0, rel=1e-3)  # scale 1: tolerance 1e-14
    assert error_ratio(got, ref, "double", scale=1000.0) == pytest.approx(0.01, rel=1e-3)  # tolerance 1e-11


def _ulps_within(ref: float, tol: float, dtype: type) -> tuple[np.ndarray, np.ndarray]:
    """The last value of dtype above ref with got - ref <= tol, and the next one (one ulp beyond)."""
    inside = dtype(ref)
    while True:
        nxt = np.nextafter(inside, dtype(np.inf))
        if float(nxt) - ref > tol:
            return inside, nxt
        inside = nxt


@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("where", ["relative", "floor"])
def test_one_ulp_inside_passes_and_one_ulp_beyond_fails(precision, where):
    """A result off by exactly the largest representable amount the criterion allows passes; one ulp more fails."""
    dtype = np.float64 if precision == "double" else np.float32
    big = 1.0
    # relative: the entry 1 itself (tolerance RTOL); floor: an entry of 1/128 (below FLOOR), tolerance RTOL * FLOOR
    value = big if where == "relative" else 1.0 / 128
    tol = RTOL[precision] * (value if where == "relative" else FLOOR[precision] * big)
    assert (value >= FLOOR[precision] * big) == (where == "relative")
    inside, beyond = _ulps_within(value, tol, dtype)
    steps = round((float(beyond) - value) / (float(beyond) - float(inside)))
    assert steps > 10, "the tolerance must be many ulps wide for this test to mean anything"
    ref = np.array([big, value]) if where == "floor" else np.array([value])
    good = ref.copy()
    good[-1] = float(inside)
    bad = ref.copy()
    bad[-1] = float(beyond)
    assert error_ratio(good, ref, precision) <= 1.0
    assert error_ratio(bad, ref, precision) > 1.0
    # and the same below the reference
    assert error_ratio(2 * ref - good, ref, precision) <= 1.0
    assert error_ratio(2 * ref - bad, ref, precision) > 1.0


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_non_finite_result_is_infinitely_wrong(bad):
    ref = np.array([[1.0, 2.0], [3.0, 4.0]])
    got = ref.copy()
    got[1, 0] = bad
    assert error_ratio(got, ref, "double") == math.inf
    assert error_ratio(got, ref, "float") == math.inf


def test_an_all_zero_reference_allows_only_zero():
    ref = np.zeros((3, 2))
    assert error_ratio(np.zeros((3, 2)), ref, "double") == 0.0
    got = np.zeros((3, 2))
    got[2, 1] = 1e-300
    assert error_ratio(got, ref, "double") == math.inf


def test_shapes_must_match_and_an_empty_set_passes():
    with pytest.raises(ValueError, match="shape"):
        error_ratio(np.zeros((2, 3)), np.zeros((3, 2)), "double")
    with pytest.raises(ValueError, match="shape"):
        error_ratio(np.zeros(4), np.zeros((1, 4)), "double")
    assert error_ratio(np.zeros((0, 3)), np.zeros((0, 3)), "float") == 0.0
