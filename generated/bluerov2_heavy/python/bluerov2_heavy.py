"""bluerov2_heavy: port-Hamiltonian model and v-dPBC tracking controllers, 6 DOF (NumPy).

GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).

Vessel: bluerov2_heavy - BlueROV2 Heavy (8 thrusters), von Benzon et al. 2022 benchmark model, Fossen 6-DOF, NED/FRD body frame
Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
Method: Reyes-Baez, Donaire, van der Schaft, Jayawardhana, Perez, "Tracking Control of Marine Craft
in the port-Hamiltonian Framework: A Virtual Differential Passivity Approach" (deviations from the
print: docs/errata.md).
Reference:
    von Benzon M., Sorensen F.F., Uth E., Jouffroy J., Liniger J., Pedersen S. (2022), An
    Open-Source Benchmark Simulator: Control of a BlueROV2 Underwater Robot, J. Mar. Sci. Eng.
    10(12):1898, doi:10.3390/jmse10121898, Appendix Table A1.
Vessel file: vessels/bluerov2_heavy.yaml (the full source notes: conversions, cross-checks).

Conventions: SNAME notation, SI units; {n} North-East-Down, {b} x forward, y starboard, z down.
eta = [x, y, z, phi, theta, psi] (zyx Euler angles), nu = [u, v, w, p, q, r].

Every function takes one point (vectors of shape (6,), gains (6, 6)) or a
batch (vectors (N, 6), gains (6, 6) shared or (N, 6, 6)); arguments given as one
point are shared by the whole batch. The result has the batch axis first when any argument is a
batch. A batch runs vectorised over the batch (no Python loop per point). When every argument is
one point, the function runs a scalar path instead: the same expressions on Python floats with
the math module, the result built by one np.array call; both paths meet the same accuracy
criterion (docs/codegen.md). The gains Lambda, Pi, Kd (and Ki of the laws with integral action) may be
omitted or None: DEFAULT_GAINS. The laws with integral action return a tuple (tau, z_dot); the caller
integrates z (z_(k+1) = z_k + dt z_dot_k from z_0 = 0; docs/integral-action.md).
Raises ValueError for a wrong shape,
a NaN or infinite input, |cos theta| < SINGULAR_COS_THRESHOLD (functions that use J, J^-1 or T),
or a result element that is not finite (overflow for huge finite inputs; the C code's ERR_RANGE),
the same on both paths. Depends on numpy only.
"""

import math
from typing import NamedTuple

import numpy as np

VESSEL = "bluerov2_heavy"
DOF = 6
GENERATOR = "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"
SINGULAR_COS_THRESHOLD = 1e-06
#: Default gains of the vessel file (row-major 6 x 6).
DEFAULT_GAINS = {
    "Lambda": np.array([0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5]).reshape(6, 6),
    "Pi": np.array([0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5]).reshape(6, 6),
    "Kd": np.array([20.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 21.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 32.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.45, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.37, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.6]).reshape(6, 6),
    "Ki": np.array([10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 10.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 16.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.225, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.185, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3]).reshape(6, 6),
}

#: Reference filter parameters of the vessel file (section reference, or its defaults), per DOF in the
#: order of eta: natural frequency [rad/s], damping ratio, velocity limit [m/s, rad/s], acceleration limit
#: [m/s^2, rad/s^2]; the largest accepted step [s].
REFERENCE_OMEGA = (0.25, 0.25, 0.25, 0.25, 0.25, 0.25)
REFERENCE_ZETA = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
REFERENCE_VELOCITY_LIMIT = (5.0, 5.0, 5.0, 2.0, 2.0, 2.0)
REFERENCE_ACCELERATION_LIMIT = (1.25, 1.25, 1.25, 0.5, 0.5, 0.5)
REFERENCE_DT_MAX = 1.350435823863351
_REFERENCE_ANGULAR = (False, False, False, True, True, True)

__all__ = [
    "J",
    "J_inv",
    "mass_matrix",
    "coriolis",
    "damping",
    "restoring",
    "potential",
    "M_eta",
    "M_eta_dot",
    "C_eta",
    "D_eta",
    "g_eta",
    "S_L_christoffel",
    "S_L_alt",
    "L",
    "E",
    "S_H",
    "D_H",
    "H_body",
    "H_inertial",
    "f_body",
    "f_inertial",
    "tau_body",
    "tau_inertial",
    "tau_body_integral",
    "tau_inertial_integral",
    "ReferenceState",
    "reference_init",
    "reference_step",
    "ALLOCATION",
    "allocate",
    "thrust_configuration",
]


def _prepare(fn, vectors, gains):
    """Arrays (rows, size) with rows 1 or N, the batch size N and whether the result is batched."""
    arrays = []
    sizes = set()
    for name, value, size in vectors:
        a = np.asarray(value, dtype=np.float64)
        if a.ndim == 1 and a.shape[0] == size:
            a = a[np.newaxis, :]
        elif a.ndim == 2 and a.shape[1] == size:
            sizes.add(a.shape[0])
        else:
            raise ValueError(f"{fn}: {name} must have shape ({size},) or (N, {size}), not {a.shape}")
        arrays.append((name, a))
    for name, value in gains:
        a = np.asarray(value, dtype=np.float64)
        if a.shape == (DOF, DOF):
            a = a.reshape(1, DOF * DOF)
        elif a.ndim == 3 and a.shape[1:] == (DOF, DOF):
            sizes.add(a.shape[0])
            a = a.reshape(a.shape[0], DOF * DOF)
        else:
            raise ValueError(f"{fn}: {name} must have shape ({DOF}, {DOF}) or (N, {DOF}, {DOF}), not {a.shape}")
        arrays.append((name, a))
    if len(sizes) > 1:
        raise ValueError(f"{fn}: batched arguments have different lengths {sorted(sizes)}")
    for name, a in arrays:
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{fn}: {name} has NaN or infinite elements")
    batched = bool(sizes)
    return [a for _, a in arrays], (sizes.pop() if sizes else 1), batched


def _point(vectors, gains):
    """Every argument as one flat list of floats when each is one point with finite elements, else None."""
    values = []
    for value, size in vectors:
        a = np.asarray(value, dtype=np.float64)
        if a.shape != (size,):
            return None
        values += a.tolist()
    for value in gains:
        a = np.asarray(value, dtype=np.float64)
        if a.shape != (DOF, DOF):
            return None
        values += a.ravel().tolist()
    return values if _finite(values) else None


def _finite(values):
    """Whether every float of ``values`` is finite (a finite sum proves it; an overflowing one asks each)."""
    return math.isfinite(sum(values)) or all(map(math.isfinite, values))


def _floor(x):
    return float(math.floor(x))


def _check_pitch_point(fn, cth):
    if not abs(cth) >= SINGULAR_COS_THRESHOLD:
        raise ValueError(f"{fn}: singular pitch, |cos theta| < {SINGULAR_COS_THRESHOLD}")


def _check_pitch(fn, cth):
    if not np.all(np.abs(cth) >= SINGULAR_COS_THRESHOLD):
        raise ValueError(f"{fn}: singular pitch, |cos theta| < {SINGULAR_COS_THRESHOLD}")


def _check_result(fn, out):
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{fn}: a result element is not finite (overflow for huge finite inputs)")


# ------------------------------------------------------------------ double-word arithmetic
# docs/codegen.md, "Extended precision": the functions of (eta, p) and (eta, p_b) evaluate p_b = J^T p and
# nu = M^-1 p_b on pairs (hi, lo) of floats, about twice the precision, and round both once. Sums by Knuth's
# TwoSum, products by Dekker's TwoProduct with Veltkamp's split (Python and NumPy never fuse a multiply-add).
# The same code runs on floats (one point, ``lib`` = math) and on float64 arrays (a batch, ``lib`` = np).

_DW_SIN = (
    (1.0, 0.0),
    (-0.16666666666666666, -9.25185853854297e-18),
    (0.008333333333333333, 1.1564823173178714e-19),
    (-0.0001984126984126984, -1.7209558293420705e-22),
    (2.7557319223985893e-06, -1.858393274046472e-22),
    (-2.505210838544172e-08, 1.448814070935912e-24),
    (1.6059043836821613e-10, 1.2585294588752098e-26),
    (-7.647163731819816e-13, -7.03872877733453e-30),
    (2.8114572543455206e-15, 1.6508842730861433e-31),
    (-8.22063524662433e-18, -2.2141894119604265e-34),
    (1.9572941063391263e-20, -1.3643503830087908e-36),
    (-3.868170170630684e-23, 8.843177655482344e-40),
    (6.446950284384474e-26, -1.9330404233703465e-42),
    (-9.183689863795546e-29, -1.4303150396787322e-45),
)
_DW_COS = (
    (1.0, 0.0),
    (-0.5, 0.0),
    (0.041666666666666664, 2.3129646346357427e-18),
    (-0.001388888888888889, 5.300543954373577e-20),
    (2.48015873015873e-05, 2.1511947866775882e-23),
    (-2.755731922398589e-07, -2.3767714622250297e-23),
    (2.08767569878681e-09, -1.20734505911326e-25),
    (-1.1470745597729725e-11, -2.0655512752830745e-28),
    (4.779477332387385e-14, 4.399205485834081e-31),
    (-1.5619206968586225e-16, -1.1910679660273754e-32),
    (4.110317623312165e-19, 1.4412973378659527e-36),
    (-8.896791392450574e-22, 7.911402614872376e-38),
    (1.6117375710961184e-24, -3.6846573564509766e-41),
    (-2.4795962632247976e-27, 1.2953730964765229e-43),
)
#: M^-1 row-major: hi, lo, and hi split into halves m1 + m2 (at generation time)
_DW_MINV = (
    (
        (0.050352467270896276, -1.6910496724527182e-18, 0.050352467224001884, 4.689439114802241e-11),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
    ),
    (
        (0.0, 0.0, 0.0, 0.0),
        (0.04849660523763336, 3.1026480016500798e-18, 0.04849660489708185, 3.40551510602527e-10),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
    ),
    (
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.031075201988812928, -2.9972226620357513e-19, 0.03107520192861557, 6.019735751539024e-11),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
    ),
    (
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (2.2271714922048997, 3.8573450298780493e-17, 2.22717148065567, 1.1549229572693775e-08),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
    ),
    (
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (2.73972602739726, 1.5208534583906253e-16, 2.7397260069847107, 2.0412549428527882e-08),
        (0.0, 0.0, 0.0, 0.0),
    ),
    (
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
        (1.6891891891891893, -6.601326092365796e-17, 1.6891891658306122, 2.3358577072585263e-08),
    ),
)
_DW_MINV_ARRAYS = tuple(np.array([[m[k] for m in row] for row in _DW_MINV]) for k in range(4))  # hi, lo, m1, m2


def _dw_split(a):
    t = 134217729.0 * a
    h = t - (t - a)
    return h, a - h


def _dw_two_sum(a, b):
    s = a + b
    z = s - a
    return s, (a - (s - z)) + (b - z)


def _dw_fast(a, b):
    s = a + b
    return s, b - (s - a)


def _dw_two_prod(a, b):
    a1, a2 = _dw_split(a)
    b1, b2 = _dw_split(b)
    p = a * b
    return p, (((a1 * b1 - p) + a1 * b2) + a2 * b1) + a2 * b2


def _dw_add(a, b):
    s, e = _dw_two_sum(a[0], b[0])
    return _dw_fast(s, e + (a[1] + b[1]))


def _dw_mul(a, b):
    p, e = _dw_two_prod(a[0], b[0])
    return _dw_fast(p, e + (a[0] * b[1] + a[1] * b[0]))


def _dw_neg(a):
    return -a[0], -a[1]


def _dw_div(a, b):
    q1 = a[0] / b[0]
    r = _dw_add(a, _dw_neg(_dw_mul((q1, 0.0 * q1), b)))
    return _dw_fast(q1, r[0] / b[0])


def _dw_series(c, z):
    acc = c[-1]
    for k in range(len(c) - 2, -1, -1):
        acc = _dw_add(_dw_mul(acc, z), c[k])
    return acc


def _dw_sincos(x, lib):
    """sin x and cos x as pairs (hi, lo), as templates/c/double_word.c.j2: x = k pi/2 + r, the Taylor series of
    sin r / r and cos r in r^2, the quadrant of k; above |x| = 1647097.0 the float64 values. The quadrant and
    the fallback are selected by products with exact 0 and 1, so that floats and arrays take the same path."""
    big = 1.0 * (abs(x) > 1647097.0)
    xr = x * (1.0 - big)
    k = 1.0 * lib.floor(xr * 0.6366197723675814 + 0.5)
    r = _dw_add((xr - k * 1.5707963267341256, 0.0 * xr), _dw_mul((-k, 0.0 * xr), (6.077100506506192e-11, 3.5215598651832e-27)))
    z = _dw_mul(r, r)
    sr = _dw_mul(r, _dw_series(_DW_SIN, z))
    cr = _dw_series(_DW_COS, z)
    q = k - 4.0 * lib.floor(0.25 * k)
    b = 1.0 * lib.floor(0.5 * q)  # q is 2 or 3
    a = q - 2.0 * b  # q is odd
    s_sign = (1.0 - 2.0 * b) * (1.0 - big)
    c_sign = (1.0 - 2.0 * (a + b - 2.0 * a * b)) * (1.0 - big)  # q is 1 or 2
    s = tuple(s_sign * ((1.0 - a) * sv + a * cv) for sv, cv in zip(sr, cr))
    c = tuple(c_sign * ((1.0 - a) * cv + a * sv) for sv, cv in zip(sr, cr))
    return (s[0] + big * lib.sin(x), s[1]), (c[0] + big * lib.cos(x), c[1])


def _dw_rotate(c, s, sign, a, b):
    """(c a + sign s b, c b - sign s a)"""
    sa = _dw_mul(s, a)
    sb = _dw_mul(s, b)
    sa = (-sign * sa[0], -sign * sa[1])
    sb = (sign * sb[0], sign * sb[1])
    return _dw_add(_dw_mul(c, a), sb), _dw_add(_dw_mul(c, b), sa)


def _dw_jt(angles, pb, lib):
    """p_b = J^T p in place on the pairs ``pb`` (codegen/extended.py jt_p)."""
    phi, theta, psi = angles
    s, c = _dw_sincos(psi, lib)
    pb[0], pb[1] = _dw_rotate(c, s, 1.0, pb[0], pb[1])
    s, c = _dw_sincos(theta, lib)
    pb[0], pb[2] = _dw_rotate(c, s, -1.0, pb[0], pb[2])
    pb[5] = _dw_div(_dw_add(_dw_mul(s, pb[3]), pb[5]), c)
    s, c = _dw_sincos(phi, lib)
    pb[1], pb[2] = _dw_rotate(c, s, 1.0, pb[1], pb[2])
    pb[5], pb[4] = _dw_rotate(c, s, -1.0, pb[5], pb[4])


def _dw_dot2_step(s, e, m, x, xl, x1, x2):
    """One term of Dot2 for nu = M^-1 p_b: the sum s + e plus the entry m = (hi, lo, m1, m2) times p_b = x + xl,
    x split into x1 + x2 (floats, or arrays that broadcast)."""
    hi, lo, m1, m2 = m
    p_ = hi * x
    s, t = _dw_two_sum(s, p_)
    return s, e + (t + (((((m1 * x1 - p_) + m1 * x2) + m2 * x1) + m2 * x2) + (lo * x + hi * xl)))


def _dw_block_point(angles, p):
    """p_b = J^T p (p_b = p when ``angles`` is None) and nu = M^-1 p_b at one point: (p_b, nu) rounded, lists of
    floats. The product with M^-1 is Ogita, Rump and Oishi's Dot2 (its entries split at generation time)."""
    pb = [(q, 0.0) for q in p]
    if angles is not None:
        _dw_jt(angles, pb, math)
    xs = [_dw_split(h) for h, _ in pb]
    nu = []
    for row in _DW_MINV:
        s = e = 0.0
        for m, (x, xl), (x1, x2) in zip(row, pb, xs):
            s, e = _dw_dot2_step(s, e, m, x, xl, x1, x2)
        nu.append(s + e)
    return [h for h, _ in pb], nu


#: rows of a batch per pass of :func:`_dw_block`: its temporaries stay in the cache
_DW_CHUNK = 8192
#: the columns of _DW_MINV as (hi, lo, m1, m2) column vectors, for the batch
_DW_COLUMNS = tuple(tuple(a[:, j : j + 1] for a in _DW_MINV_ARRAYS) for j in range(DOF))


def _dw_block(angles, p):
    """:func:`_dw_block_point` on a batch: ``angles`` and ``p`` lists of float64 arrays (N,); the same operations
    on arrays (DOF, rows), a chunk of rows at a time."""
    rows = len(p[0])
    pb_out = np.empty((DOF, rows))
    nu_out = np.empty((DOF, rows))
    for start in range(0, rows, _DW_CHUNK):
        part = slice(start, start + _DW_CHUNK)
        pb = [(q[part], 0.0 * q[part]) for q in p]
        if angles is not None:
            _dw_jt([a[part] for a in angles], pb, np)
        X = np.stack([h for h, _ in pb])
        XL = np.stack([lo for _, lo in pb])
        X1, X2 = _dw_split(X)
        s = e = 0.0 * X
        for j, m in enumerate(_DW_COLUMNS):
            s, e = _dw_dot2_step(s, e, m, X[j], XL[j], X1[j], X2[j])
        pb_out[:, part] = X
        nu_out[:, part] = s + e
    return list(pb_out), list(nu_out)


def J(eta):
    """kinematic transformation J(eta), eta_dot = J nu.

    Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); maps {b} velocities to {n} rates; dimensionless.

    Cost after CSE: 4 add/sub, 17 mul, 1 div, 6 calls.
    """
    point = _point(
        [(eta, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi,) = point
            cth = math.cos(theta)
            _check_pitch_point("J", cth)
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            t2 = math.cos(phi)
            t3 = math.sin(theta)
            t4 = math.sin(phi)
            t5 = t0*t4
            t6 = t1*t4
            t7 = t0*t2
            t8 = 1.0/cth
            t9 = t4*t8
            t10 = t2*t8
            values = [
                cth*t0,
                t3*t5 - t1*t2,
                t6 + t3*t7,
                0.0,
                0.0,
                0.0,
                cth*t1,
                t7 + t3*t6,
                -t5 + t1*t2*t3,
                0.0,
                0.0,
                0.0,
                -t3,
                cth*t4,
                cth*t2,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                1.0,
                t3*t9,
                t10*t3,
                0.0,
                0.0,
                0.0,
                0.0,
                t2,
                -t4,
                0.0,
                0.0,
                0.0,
                0.0,
                t9,
                t10,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("J", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta,), n, batched = _prepare(
        "J",
        [("eta", eta, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    cth = np.cos(theta)
    _check_pitch("J", cth)
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    t2 = np.cos(phi)
    t3 = np.sin(theta)
    t4 = np.sin(phi)
    t5 = t0*t4
    t6 = t1*t4
    t7 = t0*t2
    t8 = 1.0/cth
    t9 = t4*t8
    t10 = t2*t8
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = cth*t0
    out[:, 0, 1] = t3*t5 - t1*t2
    out[:, 0, 2] = t6 + t3*t7
    out[:, 1, 0] = cth*t1
    out[:, 1, 1] = t7 + t3*t6
    out[:, 1, 2] = -t5 + t1*t2*t3
    out[:, 2, 0] = -t3
    out[:, 2, 1] = cth*t4
    out[:, 2, 2] = cth*t2
    out[:, 3, 3] = 1.0
    out[:, 3, 4] = t3*t9
    out[:, 3, 5] = t10*t3
    out[:, 4, 4] = t2
    out[:, 4, 5] = -t4
    out[:, 5, 4] = t9
    out[:, 5, 5] = t10
    _check_result("J", out)
    return out if batched else out[0]


def J_inv(eta):
    """closed-form inverse J^-1(eta), nu = J^-1 eta_dot.

    Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); maps {n} rates to {b} velocities; dimensionless.

    Cost after CSE: 4 add/sub, 13 mul, 0 div, 6 calls.
    """
    point = _point(
        [(eta, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi,) = point
            cth = math.cos(theta)
            _check_pitch_point("J_inv", cth)
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            t2 = math.sin(theta)
            t3 = -t2
            t4 = math.cos(phi)
            t5 = math.sin(phi)
            t6 = t0*t5
            t7 = t0*t4
            t8 = t1*t5
            t9 = cth*t5
            t10 = cth*t4
            values = [
                cth*t0,
                cth*t1,
                t3,
                0.0,
                0.0,
                0.0,
                t2*t6 - t1*t4,
                t7 + t2*t8,
                t9,
                0.0,
                0.0,
                0.0,
                t8 + t2*t7,
                -t6 + t1*t2*t4,
                t10,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                1.0,
                0.0,
                t3,
                0.0,
                0.0,
                0.0,
                0.0,
                t4,
                t9,
                0.0,
                0.0,
                0.0,
                0.0,
                -t5,
                t10,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("J_inv", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta,), n, batched = _prepare(
        "J_inv",
        [("eta", eta, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    cth = np.cos(theta)
    _check_pitch("J_inv", cth)
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    t2 = np.sin(theta)
    t3 = -t2
    t4 = np.cos(phi)
    t5 = np.sin(phi)
    t6 = t0*t5
    t7 = t0*t4
    t8 = t1*t5
    t9 = cth*t5
    t10 = cth*t4
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = cth*t0
    out[:, 0, 1] = cth*t1
    out[:, 0, 2] = t3
    out[:, 1, 0] = t2*t6 - t1*t4
    out[:, 1, 1] = t7 + t2*t8
    out[:, 1, 2] = t9
    out[:, 2, 0] = t8 + t2*t7
    out[:, 2, 1] = -t6 + t1*t2*t4
    out[:, 2, 2] = t10
    out[:, 3, 3] = 1.0
    out[:, 3, 5] = t3
    out[:, 4, 4] = t4
    out[:, 4, 5] = t9
    out[:, 5, 4] = -t5
    out[:, 5, 5] = t10
    _check_result("J_inv", out)
    return out if batched else out[0]


def mass_matrix():
    """total inertia M = M_RB + M_A (a constant).

    Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.

    Returns:
        array of shape (6, 6); {b}; kg, kg m, kg m^2.

    Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 calls.
    """
    return np.array([19.86, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 20.62, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 32.18, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.449, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.365, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.592]).reshape(6, 6)


def coriolis(nu):
    """Coriolis-centripetal matrix C(nu), skew-symmetric.

    Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.

    Args:
        nu: body velocity nu in {b} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {b}; C nu is in N and N m.

    Cost after CSE: 0 add/sub, 6 mul, 0 div, 0 calls.
    """
    point = _point(
        [(nu, 6)],
        [],
    )
    if point is not None:
        try:
            (u, v, w, p, q, r,) = point
            t0 = 32.18*w
            t1 = 20.62*v
            t2 = -t1
            t3 = -t0
            t4 = 19.86*u
            t5 = -t4
            t6 = 0.592*r
            t7 = 0.365*q
            t8 = 0.449*p
            values = [
                0.0,
                0.0,
                0.0,
                0.0,
                t0,
                t2,
                0.0,
                0.0,
                0.0,
                t3,
                0.0,
                t4,
                0.0,
                0.0,
                0.0,
                t1,
                t5,
                0.0,
                0.0,
                t0,
                t2,
                0.0,
                t6,
                -t7,
                t3,
                0.0,
                t4,
                -t6,
                0.0,
                t8,
                t1,
                t5,
                0.0,
                t7,
                -t8,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("coriolis", np.array(values))
            return np.array(values).reshape(6, 6)
    (nu,), n, batched = _prepare(
        "coriolis",
        [("nu", nu, 6)],
        [],
    )
    u = nu[:, 0]
    v = nu[:, 1]
    w = nu[:, 2]
    p = nu[:, 3]
    q = nu[:, 4]
    r = nu[:, 5]
    t0 = 32.18*w
    t1 = 20.62*v
    t2 = -t1
    t3 = -t0
    t4 = 19.86*u
    t5 = -t4
    t6 = 0.592*r
    t7 = 0.365*q
    t8 = 0.449*p
    out = np.zeros((n, 6, 6))
    out[:, 0, 4] = t0
    out[:, 0, 5] = t2
    out[:, 1, 3] = t3
    out[:, 1, 5] = t4
    out[:, 2, 3] = t1
    out[:, 2, 4] = t5
    out[:, 3, 1] = t0
    out[:, 3, 2] = t2
    out[:, 3, 4] = t6
    out[:, 3, 5] = -t7
    out[:, 4, 0] = t3
    out[:, 4, 2] = t4
    out[:, 4, 3] = -t6
    out[:, 4, 5] = t8
    out[:, 5, 0] = t1
    out[:, 5, 1] = t5
    out[:, 5, 3] = t7
    out[:, 5, 4] = -t8
    _check_result("coriolis", out)
    return out if batched else out[0]


def damping(nu):
    """hydrodynamic damping matrix D(nu).

    Paper: eq:FossenmodelLagrange. Hydrodynamic damping matrix D(nu).

    Args:
        nu: body velocity nu in {b} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {b}; D nu is in N and N m.

    Cost after CSE: 3 add/sub, 6 mul, 0 div, 6 calls.
    """
    point = _point(
        [(nu, 6)],
        [],
    )
    if point is not None:
        try:
            (u, v, w, p, q, r,) = point
            values = [
                141.0*abs(u) + 13.7,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                217.0*abs(v),
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                190.0*abs(w) + 33.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                1.19*abs(p),
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.47*abs(q) + 0.8,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                1.5*abs(r),
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("damping", np.array(values))
            return np.array(values).reshape(6, 6)
    (nu,), n, batched = _prepare(
        "damping",
        [("nu", nu, 6)],
        [],
    )
    u = nu[:, 0]
    v = nu[:, 1]
    w = nu[:, 2]
    p = nu[:, 3]
    q = nu[:, 4]
    r = nu[:, 5]
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = 141.0*np.abs(u) + 13.7
    out[:, 1, 1] = 217.0*np.abs(v)
    out[:, 2, 2] = 190.0*np.abs(w) + 33.0
    out[:, 3, 3] = 1.19*np.abs(p)
    out[:, 4, 4] = 0.47*np.abs(q) + 0.8
    out[:, 5, 5] = 1.5*np.abs(r)
    _check_result("damping", out)
    return out if batched else out[0]


def restoring(eta):
    """restoring forces and moments g(eta).

    Paper: eq:FossenmodelLagrange. Restoring forces and moments g(eta), body frame.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.

    Returns:
        array of shape (6,) (batch axis first for a batch); {b}; N and N m.

    Cost after CSE: 0 add/sub, 7 mul, 0 div, 4 calls.
    """
    point = _point(
        [(eta, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, _,) = point
            t0 = math.sin(theta)
            t1 = math.sin(phi)
            t2 = math.cos(theta)
            t3 = 0.982*t2
            values = [
                0.982*t0,
                -t1*t3,
                -t3*math.cos(phi),
                1.31588*t1*t2,
                1.31588*t0,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("restoring", np.array(values))
            return np.array(values)
    (eta,), n, batched = _prepare(
        "restoring",
        [("eta", eta, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    t0 = np.sin(theta)
    t1 = np.sin(phi)
    t2 = np.cos(theta)
    t3 = 0.982*t2
    out = np.zeros((n, 6))
    out[:, 0] = 0.982*t0
    out[:, 1] = -t1*t3
    out[:, 2] = -t3*np.cos(phi)
    out[:, 3] = 1.31588*t1*t2
    out[:, 4] = 1.31588*t0
    _check_result("restoring", out)
    return out if batched else out[0]


def potential(eta):
    """potential energy P(eta) of gravity and buoyancy.

    Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.

    Returns:
        float (batch axis first for a batch); J (joule).

    Cost after CSE: 1 add/sub, 3 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, z, phi, theta, _,) = point
            values = [
                -0.982*z - 1.31588*math.cos(phi)*math.cos(theta),
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("potential", np.array(values))
            return np.float64(values[0])
    (eta,), n, batched = _prepare(
        "potential",
        [("eta", eta, 6)],
        [],
    )
    z = eta[:, 2]
    phi = eta[:, 3]
    theta = eta[:, 4]
    out = np.zeros((n))
    out[:] = -0.982*z - 1.31588*np.cos(phi)*np.cos(theta)
    _check_result("potential", out)
    return out if batched else out[0]


def M_eta(eta):
    """inertial-frame inertia M_eta = J^-T M J^-1.

    Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 29 add/sub, 67 mul, 0 div, 6 calls.
    """
    point = _point(
        [(eta, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi,) = point
            cth = math.cos(theta)
            _check_pitch_point("M_eta", cth)
            t0 = math.cos(psi)
            t1 = cth*cth
            t2 = 19.86*t1
            t3 = math.sin(phi)
            t4 = math.sin(psi)
            t5 = t3*t4
            t6 = math.sin(theta)
            t7 = math.cos(phi)
            t8 = t0*t7
            t9 = t6*t8
            t10 = t5 + t9
            t11 = 32.18*t5 + 32.18*t9
            t12 = t4*t7
            t13 = t0*t3
            t14 = t13*t6
            t15 = t14 - t12
            t16 = -20.62*t12 + 20.62*t14
            t17 = t0*t2*t4
            t18 = t5*t6
            t19 = t18 + t8
            t20 = -t13 + t4*t6*t7
            t21 = 19.86*cth*t6
            t22 = -t0*t21
            t23 = cth*t7
            t24 = cth*t3
            t25 = -32.18*t13 + 32.18*t4*t6*t7
            t26 = 20.62*t18 + 20.62*t8
            t27 = -t21*t4
            t28 = 32.18*t23
            t29 = 20.62*t24
            t30 = t6*t6
            t31 = t3*t3
            t32 = t1*t31
            t33 = t7*t7
            t34 = t1*t33
            t35 = -0.449*t6
            t36 = -0.227*t24*t7
            values = [
                t10*t11 + t15*t16 + t2*t0*t0,
                t17 + t11*t20 + t16*t19,
                t22 + t11*t23 + t16*t24,
                0.0,
                0.0,
                0.0,
                t17 + t10*t25 + t15*t26,
                t19*t26 + t2*t4*t4 + t20*t25,
                t27 + t23*t25 + t24*t26,
                0.0,
                0.0,
                0.0,
                t22 + t10*t28 + t15*t29,
                t27 + t19*t29 + t20*t28,
                19.86*t30 + 20.62*t32 + 32.18*t34,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.449,
                0.0,
                t35,
                0.0,
                0.0,
                0.0,
                0.0,
                0.365*t33 + 0.592*t31,
                t36,
                0.0,
                0.0,
                0.0,
                t35,
                t36,
                0.365*t32 + 0.592*t34 + 0.449*t30,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("M_eta", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta,), n, batched = _prepare(
        "M_eta",
        [("eta", eta, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    cth = np.cos(theta)
    _check_pitch("M_eta", cth)
    t0 = np.cos(psi)
    t1 = cth*cth
    t2 = 19.86*t1
    t3 = np.sin(phi)
    t4 = np.sin(psi)
    t5 = t3*t4
    t6 = np.sin(theta)
    t7 = np.cos(phi)
    t8 = t0*t7
    t9 = t6*t8
    t10 = t5 + t9
    t11 = 32.18*t5 + 32.18*t9
    t12 = t4*t7
    t13 = t0*t3
    t14 = t13*t6
    t15 = t14 - t12
    t16 = -20.62*t12 + 20.62*t14
    t17 = t0*t2*t4
    t18 = t5*t6
    t19 = t18 + t8
    t20 = -t13 + t4*t6*t7
    t21 = 19.86*cth*t6
    t22 = -t0*t21
    t23 = cth*t7
    t24 = cth*t3
    t25 = -32.18*t13 + 32.18*t4*t6*t7
    t26 = 20.62*t18 + 20.62*t8
    t27 = -t21*t4
    t28 = 32.18*t23
    t29 = 20.62*t24
    t30 = t6*t6
    t31 = t3*t3
    t32 = t1*t31
    t33 = t7*t7
    t34 = t1*t33
    t35 = -0.449*t6
    t36 = -0.227*t24*t7
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t10*t11 + t15*t16 + t2*t0*t0
    out[:, 0, 1] = t17 + t11*t20 + t16*t19
    out[:, 0, 2] = t22 + t11*t23 + t16*t24
    out[:, 1, 0] = t17 + t10*t25 + t15*t26
    out[:, 1, 1] = t19*t26 + t2*t4*t4 + t20*t25
    out[:, 1, 2] = t27 + t23*t25 + t24*t26
    out[:, 2, 0] = t22 + t10*t28 + t15*t29
    out[:, 2, 1] = t27 + t19*t29 + t20*t28
    out[:, 2, 2] = 19.86*t30 + 20.62*t32 + 32.18*t34
    out[:, 3, 3] = 0.449
    out[:, 3, 5] = t35
    out[:, 4, 4] = 0.365*t33 + 0.592*t31
    out[:, 4, 5] = t36
    out[:, 5, 3] = t35
    out[:, 5, 4] = t36
    out[:, 5, 5] = 0.365*t32 + 0.592*t34 + 0.449*t30
    _check_result("M_eta", out)
    return out if batched else out[0]


def M_eta_dot(eta, eta_dot):
    """time derivative of M_eta along eta_dot.

    Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 58 add/sub, 139 mul, 1 div, 6 calls.
    """
    point = _point(
        [(eta, 6), (eta_dot, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, _, _, _, phi_dot, theta_dot, psi_dot,) = point
            cth = math.cos(theta)
            _check_pitch_point("M_eta_dot", cth)
            t0 = math.sin(theta)
            t1 = math.cos(psi)
            t2 = cth*t1
            t3 = math.sin(psi)
            t4 = cth*t3
            t5 = math.sin(phi)
            t6 = math.cos(phi)
            t7 = t1*t6
            t8 = t3*t5
            t9 = t7 + t0*t8
            t10 = t1*t5
            t11 = t0*t10 - t3*t6
            t12 = t8 + t0*t7
            t13 = t10 - t0*t3*t6
            t14 = -t13
            p = phi_dot - psi_dot*t0
            t15 = cth*psi_dot
            q = t15*t5 + t6*theta_dot
            r = t15*t6 - t5*theta_dot
            t16 = 12.32*q
            t17 = -t11
            t18 = 11.56*p
            t19 = t16*t2 + t17*t18
            t20 = 0.76*r
            t21 = -t12
            t22 = -t2*t20 + 11.56*p*t21
            t23 = -t16*t21 + 0.76*r*t17
            t24 = cth*t6
            t25 = cth*t5
            t26 = -t9
            t27 = t16*t4 + t18*t26
            t28 = -t20*t4 + 11.56*p*t13
            t29 = -t13*t16 + 0.76*r*t26
            t30 = t16*t24 - t20*t25
            t31 = -t0*t16 - t18*t25
            t32 = -t18*t24 + 0.76*r*t0
            t33 = t6*t6
            t34 = 0.449*q
            t35 = t33*t34 - 0.449*r*t5*t6
            t36 = -t35
            t37 = t5*t5
            t38 = -0.449*r*t37 + t34*t5*t6
            t39 = -t38
            t40 = t35*t5 - t38*t6
            t41 = t0/cth
            t42 = 1.184*t41
            t43 = q*t42*t6*t6*t6 - r*t33*t42*t5
            t44 = 0.227*t41
            t45 = q*t5
            t46 = r*t6
            t47 = 0.957*t41
            t48 = 0.227*p + t44*t45 + t44*t46 + t33*t45*t47 - t37*t46*t47
            t49 = t48*t6
            t50 = -t49 + t43*t5
            t51 = 0.73*t41
            t52 = -r*t51*t5*t5*t5 + q*t37*t51*t6
            t53 = t48*t5 - t52*t6
            t54 = -t24*t35 - t25*t38
            t55 = t0*t35 - t24*t43 - cth*t48*t5
            t56 = t0*t38 - cth*t49 - t25*t52
            values = [
                t11*t22 + t12*t19 + t2*t23,
                t14*t19 + t22*t9 + t23*t4,
                t19*t24 + t22*t25 - t0*t23,
                0.0,
                0.0,
                0.0,
                t11*t28 + t12*t27 + t2*t29,
                t14*t27 + t28*t9 + t29*t4,
                t24*t27 + t25*t28 - t0*t29,
                0.0,
                0.0,
                0.0,
                t11*t32 + t12*t31 + t2*t30,
                t14*t31 + t30*t4 + t32*t9,
                t24*t31 + t25*t32 - t0*t30,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                t39*t6 - t36*t5,
                t24*t36 + t25*t39,
                0.0,
                0.0,
                0.0,
                t40,
                t53*t6 - t5*t50,
                t24*t50 + t25*t53 - t0*t40,
                0.0,
                0.0,
                0.0,
                t54,
                t56*t6 - t5*t55,
                t24*t55 + t25*t56 - t0*t54,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("M_eta_dot", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, eta_dot,), n, batched = _prepare(
        "M_eta_dot",
        [("eta", eta, 6), ("eta_dot", eta_dot, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    phi_dot = eta_dot[:, 3]
    theta_dot = eta_dot[:, 4]
    psi_dot = eta_dot[:, 5]
    cth = np.cos(theta)
    _check_pitch("M_eta_dot", cth)
    t0 = np.sin(theta)
    t1 = np.cos(psi)
    t2 = cth*t1
    t3 = np.sin(psi)
    t4 = cth*t3
    t5 = np.sin(phi)
    t6 = np.cos(phi)
    t7 = t1*t6
    t8 = t3*t5
    t9 = t7 + t0*t8
    t10 = t1*t5
    t11 = t0*t10 - t3*t6
    t12 = t8 + t0*t7
    t13 = t10 - t0*t3*t6
    t14 = -t13
    p = phi_dot - psi_dot*t0
    t15 = cth*psi_dot
    q = t15*t5 + t6*theta_dot
    r = t15*t6 - t5*theta_dot
    t16 = 12.32*q
    t17 = -t11
    t18 = 11.56*p
    t19 = t16*t2 + t17*t18
    t20 = 0.76*r
    t21 = -t12
    t22 = -t2*t20 + 11.56*p*t21
    t23 = -t16*t21 + 0.76*r*t17
    t24 = cth*t6
    t25 = cth*t5
    t26 = -t9
    t27 = t16*t4 + t18*t26
    t28 = -t20*t4 + 11.56*p*t13
    t29 = -t13*t16 + 0.76*r*t26
    t30 = t16*t24 - t20*t25
    t31 = -t0*t16 - t18*t25
    t32 = -t18*t24 + 0.76*r*t0
    t33 = t6*t6
    t34 = 0.449*q
    t35 = t33*t34 - 0.449*r*t5*t6
    t36 = -t35
    t37 = t5*t5
    t38 = -0.449*r*t37 + t34*t5*t6
    t39 = -t38
    t40 = t35*t5 - t38*t6
    t41 = t0/cth
    t42 = 1.184*t41
    t43 = q*t42*t6*t6*t6 - r*t33*t42*t5
    t44 = 0.227*t41
    t45 = q*t5
    t46 = r*t6
    t47 = 0.957*t41
    t48 = 0.227*p + t44*t45 + t44*t46 + t33*t45*t47 - t37*t46*t47
    t49 = t48*t6
    t50 = -t49 + t43*t5
    t51 = 0.73*t41
    t52 = -r*t51*t5*t5*t5 + q*t37*t51*t6
    t53 = t48*t5 - t52*t6
    t54 = -t24*t35 - t25*t38
    t55 = t0*t35 - t24*t43 - cth*t48*t5
    t56 = t0*t38 - cth*t49 - t25*t52
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t11*t22 + t12*t19 + t2*t23
    out[:, 0, 1] = t14*t19 + t22*t9 + t23*t4
    out[:, 0, 2] = t19*t24 + t22*t25 - t0*t23
    out[:, 1, 0] = t11*t28 + t12*t27 + t2*t29
    out[:, 1, 1] = t14*t27 + t28*t9 + t29*t4
    out[:, 1, 2] = t24*t27 + t25*t28 - t0*t29
    out[:, 2, 0] = t11*t32 + t12*t31 + t2*t30
    out[:, 2, 1] = t14*t31 + t30*t4 + t32*t9
    out[:, 2, 2] = t24*t31 + t25*t32 - t0*t30
    out[:, 3, 4] = t39*t6 - t36*t5
    out[:, 3, 5] = t24*t36 + t25*t39
    out[:, 4, 3] = t40
    out[:, 4, 4] = t53*t6 - t5*t50
    out[:, 4, 5] = t24*t50 + t25*t53 - t0*t40
    out[:, 5, 3] = t54
    out[:, 5, 4] = t56*t6 - t5*t55
    out[:, 5, 5] = t24*t55 + t25*t56 - t0*t54
    _check_result("M_eta_dot", out)
    return out if batched else out[0]


def C_eta(eta, eta_dot):
    """Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).

    Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 99 add/sub, 221 mul, 1 div, 6 calls.
    """
    point = _point(
        [(eta, 6), (eta_dot, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, x_dot, y_dot, z_dot, phi_dot, theta_dot, psi_dot,) = point
            cth = math.cos(theta)
            _check_pitch_point("C_eta", cth)
            t0 = math.sin(theta)
            t1 = math.cos(psi)
            t2 = cth*t1
            t3 = math.sin(psi)
            t4 = cth*t3
            u = t2*x_dot + t4*y_dot - t0*z_dot
            t5 = math.sin(phi)
            t6 = cth*z_dot
            t7 = math.cos(phi)
            t8 = t1*t7
            t9 = t3*t5
            t10 = t8 + t0*t9
            t11 = t1*t5
            t12 = t0*t11 - t3*t7
            v = t10*y_dot + t12*x_dot + t5*t6
            t13 = t9 + t0*t8
            t14 = -t11 + t0*t3*t7
            w = t13*x_dot + t14*y_dot + t6*t7
            p = phi_dot - psi_dot*t0
            t15 = cth*psi_dot
            q = t15*t5 + t7*theta_dot
            r = t15*t7 - t5*theta_dot
            t16 = 19.86*t2
            t17 = -q*t16 + 20.62*p*t12
            t18 = 32.18*t13
            t19 = r*t16 - p*t18
            t20 = q*t18 - 20.62*r*t12
            t21 = cth*t5
            t22 = cth*t7
            t23 = 20.62*v
            t24 = 32.18*w
            t25 = t13*t23 - t12*t24
            t26 = -t2*t23 + 19.86*t12*u
            t27 = 19.86*u
            t28 = t13*t27
            t29 = -t28 + t2*t24
            t30 = 19.86*t4
            t31 = -q*t30 + 20.62*p*t10
            t32 = 32.18*t14
            t33 = q*t32 - 20.62*r*t10
            t34 = r*t30 - p*t32
            t35 = t14*t23 - t10*t24
            t36 = -t23*t4 + 19.86*t10*u
            t37 = t14*t27
            t38 = -t37 + t24*t4
            t39 = 32.18*t22
            t40 = 20.62*t21
            t41 = q*t39 - r*t40
            t42 = 19.86*t0
            t43 = p*t40 + q*t42
            t44 = -p*t39 - r*t42
            t45 = t22*t23 - t21*t24
            t46 = t0*t23 + t21*t27
            t47 = -t0*t24 - t22*t27
            t48 = t21*t47 + t22*t46 - t0*t45
            t49 = 0.365*q
            t50 = t7*t7
            t51 = 0.449*q
            t52 = -t49 - t50*t51 + 0.449*r*t5*t7
            t53 = 0.592*r
            t54 = t5*t5
            t55 = t53 + 0.449*r*t54 - t5*t51*t7
            t56 = -t23*t5 - t24*t7
            t57 = cth*t27
            t58 = t49*t5
            t59 = t53*t7
            t60 = -t58 - t59
            t61 = 1.0/cth
            t62 = t0*t61
            t63 = 0.592*q
            t64 = -t62*t63*t7*t7*t7 + 0.592*r*t0*t5*t50*t61
            t65 = t58*t62
            t66 = 0.365*r*t62*t7
            t67 = t65 + t66 + 0.814*p + t54*t66 - t50*t65
            t68 = t67*t7 - t5*t64
            t69 = -t49*t54*t62*t7 + 0.365*r*t0*t61*t5*t5*t5
            t70 = t5*t62*t63
            t71 = -t70 - 1.041*p - t50*t70 - t59*t62 + 0.592*r*t0*t54*t61*t7
            t72 = t69*t7 - t5*t71
            t73 = t22*t49 - t21*t53
            t74 = t21*t67 + t22*t64 - t0*t52
            t75 = t21*t69 + t22*t71 - t0*t55
            values = [
                t12*t19 + t13*t17 + t2*t20,
                t10*t19 + t14*t17 + t20*t4,
                t17*t22 + t19*t21 - t0*t20,
                t25,
                t29*t7 - t26*t5,
                t21*t29 + t22*t26 - t0*t25,
                t12*t34 + t13*t31 + t2*t33,
                t10*t34 + t14*t31 + t33*t4,
                t21*t34 + t22*t31 - t0*t33,
                t35,
                t38*t7 - t36*t5,
                t21*t38 + t22*t36 - t0*t35,
                t12*t44 + t13*t43 + t2*t41,
                t10*t44 + t14*t43 + t4*t41,
                t21*t44 + t22*t43 - t0*t41,
                t45,
                t47*t7 - t46*t5,
                t48,
                -t25,
                -t35,
                -t45,
                0.0,
                t55*t7 - t5*t52,
                t21*t55 + t22*t52,
                t2*t56 + t28*t7 + t12*t27*t5,
                t37*t7 + t4*t56 + t10*t27*t5,
                t50*t57 + t54*t57 - t0*t56,
                t60,
                t7*t72 - t5*t68,
                t21*t72 + t22*t68 - t0*t60,
                t12*t47 + t13*t46 + t2*t45,
                t10*t47 + t14*t46 + t4*t45,
                t48,
                t73,
                t7*t75 - t5*t74,
                t21*t75 + t22*t74 - t0*t73,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("C_eta", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, eta_dot,), n, batched = _prepare(
        "C_eta",
        [("eta", eta, 6), ("eta_dot", eta_dot, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    x_dot = eta_dot[:, 0]
    y_dot = eta_dot[:, 1]
    z_dot = eta_dot[:, 2]
    phi_dot = eta_dot[:, 3]
    theta_dot = eta_dot[:, 4]
    psi_dot = eta_dot[:, 5]
    cth = np.cos(theta)
    _check_pitch("C_eta", cth)
    t0 = np.sin(theta)
    t1 = np.cos(psi)
    t2 = cth*t1
    t3 = np.sin(psi)
    t4 = cth*t3
    u = t2*x_dot + t4*y_dot - t0*z_dot
    t5 = np.sin(phi)
    t6 = cth*z_dot
    t7 = np.cos(phi)
    t8 = t1*t7
    t9 = t3*t5
    t10 = t8 + t0*t9
    t11 = t1*t5
    t12 = t0*t11 - t3*t7
    v = t10*y_dot + t12*x_dot + t5*t6
    t13 = t9 + t0*t8
    t14 = -t11 + t0*t3*t7
    w = t13*x_dot + t14*y_dot + t6*t7
    p = phi_dot - psi_dot*t0
    t15 = cth*psi_dot
    q = t15*t5 + t7*theta_dot
    r = t15*t7 - t5*theta_dot
    t16 = 19.86*t2
    t17 = -q*t16 + 20.62*p*t12
    t18 = 32.18*t13
    t19 = r*t16 - p*t18
    t20 = q*t18 - 20.62*r*t12
    t21 = cth*t5
    t22 = cth*t7
    t23 = 20.62*v
    t24 = 32.18*w
    t25 = t13*t23 - t12*t24
    t26 = -t2*t23 + 19.86*t12*u
    t27 = 19.86*u
    t28 = t13*t27
    t29 = -t28 + t2*t24
    t30 = 19.86*t4
    t31 = -q*t30 + 20.62*p*t10
    t32 = 32.18*t14
    t33 = q*t32 - 20.62*r*t10
    t34 = r*t30 - p*t32
    t35 = t14*t23 - t10*t24
    t36 = -t23*t4 + 19.86*t10*u
    t37 = t14*t27
    t38 = -t37 + t24*t4
    t39 = 32.18*t22
    t40 = 20.62*t21
    t41 = q*t39 - r*t40
    t42 = 19.86*t0
    t43 = p*t40 + q*t42
    t44 = -p*t39 - r*t42
    t45 = t22*t23 - t21*t24
    t46 = t0*t23 + t21*t27
    t47 = -t0*t24 - t22*t27
    t48 = t21*t47 + t22*t46 - t0*t45
    t49 = 0.365*q
    t50 = t7*t7
    t51 = 0.449*q
    t52 = -t49 - t50*t51 + 0.449*r*t5*t7
    t53 = 0.592*r
    t54 = t5*t5
    t55 = t53 + 0.449*r*t54 - t5*t51*t7
    t56 = -t23*t5 - t24*t7
    t57 = cth*t27
    t58 = t49*t5
    t59 = t53*t7
    t60 = -t58 - t59
    t61 = 1.0/cth
    t62 = t0*t61
    t63 = 0.592*q
    t64 = -t62*t63*t7*t7*t7 + 0.592*r*t0*t5*t50*t61
    t65 = t58*t62
    t66 = 0.365*r*t62*t7
    t67 = t65 + t66 + 0.814*p + t54*t66 - t50*t65
    t68 = t67*t7 - t5*t64
    t69 = -t49*t54*t62*t7 + 0.365*r*t0*t61*t5*t5*t5
    t70 = t5*t62*t63
    t71 = -t70 - 1.041*p - t50*t70 - t59*t62 + 0.592*r*t0*t54*t61*t7
    t72 = t69*t7 - t5*t71
    t73 = t22*t49 - t21*t53
    t74 = t21*t67 + t22*t64 - t0*t52
    t75 = t21*t69 + t22*t71 - t0*t55
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t12*t19 + t13*t17 + t2*t20
    out[:, 0, 1] = t10*t19 + t14*t17 + t20*t4
    out[:, 0, 2] = t17*t22 + t19*t21 - t0*t20
    out[:, 0, 3] = t25
    out[:, 0, 4] = t29*t7 - t26*t5
    out[:, 0, 5] = t21*t29 + t22*t26 - t0*t25
    out[:, 1, 0] = t12*t34 + t13*t31 + t2*t33
    out[:, 1, 1] = t10*t34 + t14*t31 + t33*t4
    out[:, 1, 2] = t21*t34 + t22*t31 - t0*t33
    out[:, 1, 3] = t35
    out[:, 1, 4] = t38*t7 - t36*t5
    out[:, 1, 5] = t21*t38 + t22*t36 - t0*t35
    out[:, 2, 0] = t12*t44 + t13*t43 + t2*t41
    out[:, 2, 1] = t10*t44 + t14*t43 + t4*t41
    out[:, 2, 2] = t21*t44 + t22*t43 - t0*t41
    out[:, 2, 3] = t45
    out[:, 2, 4] = t47*t7 - t46*t5
    out[:, 2, 5] = t48
    out[:, 3, 0] = -t25
    out[:, 3, 1] = -t35
    out[:, 3, 2] = -t45
    out[:, 3, 4] = t55*t7 - t5*t52
    out[:, 3, 5] = t21*t55 + t22*t52
    out[:, 4, 0] = t2*t56 + t28*t7 + t12*t27*t5
    out[:, 4, 1] = t37*t7 + t4*t56 + t10*t27*t5
    out[:, 4, 2] = t50*t57 + t54*t57 - t0*t56
    out[:, 4, 3] = t60
    out[:, 4, 4] = t7*t72 - t5*t68
    out[:, 4, 5] = t21*t72 + t22*t68 - t0*t60
    out[:, 5, 0] = t12*t47 + t13*t46 + t2*t45
    out[:, 5, 1] = t10*t47 + t14*t46 + t4*t45
    out[:, 5, 2] = t48
    out[:, 5, 3] = t73
    out[:, 5, 4] = t7*t75 - t5*t74
    out[:, 5, 5] = t21*t75 + t22*t74 - t0*t73
    _check_result("C_eta", out)
    return out if batched else out[0]


def D_eta(eta, eta_dot):
    """inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.

    Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 32 add/sub, 81 mul, 0 div, 12 calls.
    """
    point = _point(
        [(eta, 6), (eta_dot, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, x_dot, y_dot, z_dot, phi_dot, theta_dot, psi_dot,) = point
            cth = math.cos(theta)
            _check_pitch_point("D_eta", cth)
            t0 = math.sin(theta)
            t1 = math.cos(psi)
            t2 = cth*t1
            t3 = math.sin(psi)
            t4 = cth*t3
            u = t2*x_dot + t4*y_dot - t0*z_dot
            t5 = math.sin(phi)
            t6 = cth*z_dot
            t7 = math.cos(phi)
            t8 = t1*t7
            t9 = t3*t5
            t10 = t8 + t0*t9
            t11 = t1*t5
            t12 = t0*t11 - t3*t7
            v = t10*y_dot + t12*x_dot + t5*t6
            t13 = t9 + t0*t8
            t14 = -t11 + t0*t3*t7
            w = t13*x_dot + t14*y_dot + t6*t7
            p = phi_dot - psi_dot*t0
            t15 = cth*psi_dot
            q = t15*t5 + t7*theta_dot
            r = t15*t7 - t5*theta_dot
            t16 = 141.0*abs(u) + 13.7
            t17 = cth*cth
            t18 = t16*t17
            t19 = 217.0*abs(v)
            t20 = 190.0*abs(w) + 33.0
            t21 = t12*t19
            t22 = t13*t20
            t23 = t10*t21 + t14*t22 + t1*t18*t3
            t24 = t0*t16
            t25 = cth*t5
            t26 = cth*t7
            t27 = t21*t25 + t22*t26 - t2*t24
            t28 = -t24*t4 + t10*t19*t25 + t14*t20*t26
            t29 = t0*t0
            t30 = t5*t5
            t31 = t17*t30
            t32 = t7*t7
            t33 = t17*t32
            t34 = 1.19*abs(p)
            t35 = -t0*t34
            t36 = 1.5*abs(r)
            t37 = 0.47*abs(q) + 0.8
            t38 = t26*t5
            t39 = t37*t38 - t36*t38
            values = [
                t18*t1*t1 + t19*t12*t12 + t20*t13*t13,
                t23,
                t27,
                0.0,
                0.0,
                0.0,
                t23,
                t18*t3*t3 + t19*t10*t10 + t20*t14*t14,
                t28,
                0.0,
                0.0,
                0.0,
                t27,
                t28,
                t16*t29 + t19*t31 + t20*t33,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                t34,
                0.0,
                t35,
                0.0,
                0.0,
                0.0,
                0.0,
                t30*t36 + t32*t37,
                t39,
                0.0,
                0.0,
                0.0,
                t35,
                t39,
                t29*t34 + t31*t37 + t33*t36,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("D_eta", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, eta_dot,), n, batched = _prepare(
        "D_eta",
        [("eta", eta, 6), ("eta_dot", eta_dot, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    x_dot = eta_dot[:, 0]
    y_dot = eta_dot[:, 1]
    z_dot = eta_dot[:, 2]
    phi_dot = eta_dot[:, 3]
    theta_dot = eta_dot[:, 4]
    psi_dot = eta_dot[:, 5]
    cth = np.cos(theta)
    _check_pitch("D_eta", cth)
    t0 = np.sin(theta)
    t1 = np.cos(psi)
    t2 = cth*t1
    t3 = np.sin(psi)
    t4 = cth*t3
    u = t2*x_dot + t4*y_dot - t0*z_dot
    t5 = np.sin(phi)
    t6 = cth*z_dot
    t7 = np.cos(phi)
    t8 = t1*t7
    t9 = t3*t5
    t10 = t8 + t0*t9
    t11 = t1*t5
    t12 = t0*t11 - t3*t7
    v = t10*y_dot + t12*x_dot + t5*t6
    t13 = t9 + t0*t8
    t14 = -t11 + t0*t3*t7
    w = t13*x_dot + t14*y_dot + t6*t7
    p = phi_dot - psi_dot*t0
    t15 = cth*psi_dot
    q = t15*t5 + t7*theta_dot
    r = t15*t7 - t5*theta_dot
    t16 = 141.0*np.abs(u) + 13.7
    t17 = cth*cth
    t18 = t16*t17
    t19 = 217.0*np.abs(v)
    t20 = 190.0*np.abs(w) + 33.0
    t21 = t12*t19
    t22 = t13*t20
    t23 = t10*t21 + t14*t22 + t1*t18*t3
    t24 = t0*t16
    t25 = cth*t5
    t26 = cth*t7
    t27 = t21*t25 + t22*t26 - t2*t24
    t28 = -t24*t4 + t10*t19*t25 + t14*t20*t26
    t29 = t0*t0
    t30 = t5*t5
    t31 = t17*t30
    t32 = t7*t7
    t33 = t17*t32
    t34 = 1.19*np.abs(p)
    t35 = -t0*t34
    t36 = 1.5*np.abs(r)
    t37 = 0.47*np.abs(q) + 0.8
    t38 = t26*t5
    t39 = t37*t38 - t36*t38
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t18*t1*t1 + t19*t12*t12 + t20*t13*t13
    out[:, 0, 1] = t23
    out[:, 0, 2] = t27
    out[:, 1, 0] = t23
    out[:, 1, 1] = t18*t3*t3 + t19*t10*t10 + t20*t14*t14
    out[:, 1, 2] = t28
    out[:, 2, 0] = t27
    out[:, 2, 1] = t28
    out[:, 2, 2] = t16*t29 + t19*t31 + t20*t33
    out[:, 3, 3] = t34
    out[:, 3, 5] = t35
    out[:, 4, 4] = t30*t36 + t32*t37
    out[:, 4, 5] = t39
    out[:, 5, 3] = t35
    out[:, 5, 4] = t39
    out[:, 5, 5] = t29*t34 + t31*t37 + t33*t36
    _check_result("D_eta", out)
    return out if batched else out[0]


def g_eta(eta):
    """inertial restoring vector J^-T g = dP/deta.

    Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.

    Returns:
        array of shape (6,) (batch axis first for a batch); {n} coordinates eta; N and N m per rad.

    Cost after CSE: 10 add/sub, 34 mul, 0 div, 6 calls.
    """
    point = _point(
        [(eta, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi,) = point
            cth = math.cos(theta)
            _check_pitch_point("g_eta", cth)
            t0 = math.sin(theta)
            t1 = math.cos(psi)
            t2 = math.sin(phi)
            t3 = math.sin(psi)
            t4 = t2*t3
            t5 = math.cos(phi)
            t6 = t1*t5
            t7 = 0.982*cth*t5
            t8 = t1*t2
            t9 = cth*t2
            t10 = 0.982*t9
            t11 = 0.982*cth*cth
            values = [
                -t10*(t0*t8 - t3*t5) - t7*(t4 + t0*t6) + 0.982*cth*t0*t1,
                -t10*(t6 + t0*t4) - t7*(-t8 + t0*t3*t5) + 0.982*cth*t0*t3,
                -0.982*t0*t0 - t11*t2*t2 - t11*t5*t5,
                1.31588*t9,
                1.31588*t0*t5,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("g_eta", np.array(values))
            return np.array(values)
    (eta,), n, batched = _prepare(
        "g_eta",
        [("eta", eta, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    cth = np.cos(theta)
    _check_pitch("g_eta", cth)
    t0 = np.sin(theta)
    t1 = np.cos(psi)
    t2 = np.sin(phi)
    t3 = np.sin(psi)
    t4 = t2*t3
    t5 = np.cos(phi)
    t6 = t1*t5
    t7 = 0.982*cth*t5
    t8 = t1*t2
    t9 = cth*t2
    t10 = 0.982*t9
    t11 = 0.982*cth*cth
    out = np.zeros((n, 6))
    out[:, 0] = -t10*(t0*t8 - t3*t5) - t7*(t4 + t0*t6) + 0.982*cth*t0*t1
    out[:, 1] = -t10*(t6 + t0*t4) - t7*(-t8 + t0*t3*t5) + 0.982*cth*t0*t3
    out[:, 2] = -0.982*t0*t0 - t11*t2*t2 - t11*t5*t5
    out[:, 3] = 1.31588*t9
    out[:, 4] = 1.31588*t0*t5
    _check_result("g_eta", out)
    return out if batched else out[0]


def S_L_christoffel(eta, eta_dot):
    """skew matrix from the Christoffel symbols of M_eta.

    Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 41 add/sub, 112 mul, 1 div, 6 calls.
    """
    point = _point(
        [(eta, 6), (eta_dot, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, x_dot, y_dot, z_dot, phi_dot, theta_dot, psi_dot,) = point
            cth = math.cos(theta)
            _check_pitch_point("S_L_christoffel", cth)
            t0 = math.sin(theta)
            t1 = math.cos(psi)
            t2 = cth*t1
            t3 = math.sin(psi)
            t4 = cth*t3
            u = t2*x_dot + t4*y_dot - t0*z_dot
            t5 = math.sin(phi)
            t6 = cth*z_dot
            t7 = math.cos(phi)
            t8 = t1*t7
            t9 = t3*t5
            t10 = t8 + t0*t9
            t11 = t1*t5
            t12 = t0*t11 - t3*t7
            v = t10*y_dot + t12*x_dot + t5*t6
            t13 = t9 + t0*t8
            t14 = t11 - t0*t3*t7
            w = t13*x_dot + t6*t7 - t14*y_dot
            p = phi_dot - psi_dot*t0
            t15 = cth*psi_dot
            q = t15*t5 + t7*theta_dot
            r = t15*t7 - t5*theta_dot
            t16 = -t12
            t17 = 5.78*w
            t18 = -t13
            t19 = 5.78*v
            t20 = t16*t17 + t18*t19
            t21 = 0.76*v
            t22 = 12.32*w
            t23 = -t21*t5 - t22*t7
            t24 = 0.5*t2
            t25 = t5*u
            t26 = 0.38*t25
            t27 = t7*u
            t28 = 6.16*t27
            t29 = t16*t26 + t18*t28 + t23*t24
            t30 = cth*t7
            t31 = cth*t5
            t32 = t21*t30 - t22*t31
            t33 = 11.56*t0
            t34 = -0.5*t33*w + 0.38*cth*t27
            t35 = -6.16*cth*t25 - 0.5*t33*v
            t36 = t16*t34 + t18*t35 - t24*t32
            t37 = -t10
            t38 = t14*t19 + t17*t37
            t39 = 0.5*t4
            t40 = t14*t28 + t23*t39 + t26*t37
            t41 = t14*t35 + t34*t37 - t32*t39
            t42 = t17*t31 + t19*t30
            t43 = t5*t5
            t44 = cth*u
            t45 = t7*t7
            t46 = 0.5*t0
            t47 = t23*t46 + 0.38*t43*t44 + 6.16*t44*t45
            t48 = t30*t35 + t31*t34 - 0.5*t0*t32
            t49 = q*t5
            t50 = r*t7
            t51 = 0.111*t50 + 0.338*t49
            t52 = 0.1135*q*t30 + 0.1135*r*t31
            t53 = 0.449*p
            t54 = t0/cth
            t55 = 0.957*t54
            t56 = 0.5*t30*(t53*t7 + t49*t55*t7 + 1.184*r*t45*t54) + 0.5*t31*(t5*t53 + t5*t50*t55 + 0.73*q*t43*t54) - t46*(0.449*t49 + 0.449*t50)
            values = [
                0.0,
                0.0,
                0.0,
                t20,
                -t29,
                t36,
                0.0,
                0.0,
                0.0,
                t38,
                -t40,
                t41,
                0.0,
                0.0,
                0.0,
                -t42,
                t47,
                -t48,
                -t20,
                -t38,
                t42,
                0.0,
                -t51,
                t52,
                t29,
                t40,
                -t47,
                t51,
                0.0,
                t56,
                -t36,
                -t41,
                t48,
                -t52,
                -t56,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("S_L_christoffel", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, eta_dot,), n, batched = _prepare(
        "S_L_christoffel",
        [("eta", eta, 6), ("eta_dot", eta_dot, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    x_dot = eta_dot[:, 0]
    y_dot = eta_dot[:, 1]
    z_dot = eta_dot[:, 2]
    phi_dot = eta_dot[:, 3]
    theta_dot = eta_dot[:, 4]
    psi_dot = eta_dot[:, 5]
    cth = np.cos(theta)
    _check_pitch("S_L_christoffel", cth)
    t0 = np.sin(theta)
    t1 = np.cos(psi)
    t2 = cth*t1
    t3 = np.sin(psi)
    t4 = cth*t3
    u = t2*x_dot + t4*y_dot - t0*z_dot
    t5 = np.sin(phi)
    t6 = cth*z_dot
    t7 = np.cos(phi)
    t8 = t1*t7
    t9 = t3*t5
    t10 = t8 + t0*t9
    t11 = t1*t5
    t12 = t0*t11 - t3*t7
    v = t10*y_dot + t12*x_dot + t5*t6
    t13 = t9 + t0*t8
    t14 = t11 - t0*t3*t7
    w = t13*x_dot + t6*t7 - t14*y_dot
    p = phi_dot - psi_dot*t0
    t15 = cth*psi_dot
    q = t15*t5 + t7*theta_dot
    r = t15*t7 - t5*theta_dot
    t16 = -t12
    t17 = 5.78*w
    t18 = -t13
    t19 = 5.78*v
    t20 = t16*t17 + t18*t19
    t21 = 0.76*v
    t22 = 12.32*w
    t23 = -t21*t5 - t22*t7
    t24 = 0.5*t2
    t25 = t5*u
    t26 = 0.38*t25
    t27 = t7*u
    t28 = 6.16*t27
    t29 = t16*t26 + t18*t28 + t23*t24
    t30 = cth*t7
    t31 = cth*t5
    t32 = t21*t30 - t22*t31
    t33 = 11.56*t0
    t34 = -0.5*t33*w + 0.38*cth*t27
    t35 = -6.16*cth*t25 - 0.5*t33*v
    t36 = t16*t34 + t18*t35 - t24*t32
    t37 = -t10
    t38 = t14*t19 + t17*t37
    t39 = 0.5*t4
    t40 = t14*t28 + t23*t39 + t26*t37
    t41 = t14*t35 + t34*t37 - t32*t39
    t42 = t17*t31 + t19*t30
    t43 = t5*t5
    t44 = cth*u
    t45 = t7*t7
    t46 = 0.5*t0
    t47 = t23*t46 + 0.38*t43*t44 + 6.16*t44*t45
    t48 = t30*t35 + t31*t34 - 0.5*t0*t32
    t49 = q*t5
    t50 = r*t7
    t51 = 0.111*t50 + 0.338*t49
    t52 = 0.1135*q*t30 + 0.1135*r*t31
    t53 = 0.449*p
    t54 = t0/cth
    t55 = 0.957*t54
    t56 = 0.5*t30*(t53*t7 + t49*t55*t7 + 1.184*r*t45*t54) + 0.5*t31*(t5*t53 + t5*t50*t55 + 0.73*q*t43*t54) - t46*(0.449*t49 + 0.449*t50)
    out = np.zeros((n, 6, 6))
    out[:, 0, 3] = t20
    out[:, 0, 4] = -t29
    out[:, 0, 5] = t36
    out[:, 1, 3] = t38
    out[:, 1, 4] = -t40
    out[:, 1, 5] = t41
    out[:, 2, 3] = -t42
    out[:, 2, 4] = t47
    out[:, 2, 5] = -t48
    out[:, 3, 0] = -t20
    out[:, 3, 1] = -t38
    out[:, 3, 2] = t42
    out[:, 3, 4] = -t51
    out[:, 3, 5] = t52
    out[:, 4, 0] = t29
    out[:, 4, 1] = t40
    out[:, 4, 2] = -t47
    out[:, 4, 3] = t51
    out[:, 4, 5] = t56
    out[:, 5, 0] = -t36
    out[:, 5, 1] = -t41
    out[:, 5, 2] = t48
    out[:, 5, 3] = -t52
    out[:, 5, 4] = -t56
    _check_result("S_L_christoffel", out)
    return out if batched else out[0]


def S_L_alt(eta, eta_dot):
    """alternative skew matrix printed after eq:SlLagrangian.

    Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 95 add/sub, 204 mul, 1 div, 6 calls.
    """
    point = _point(
        [(eta, 6), (eta_dot, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, x_dot, y_dot, z_dot, phi_dot, theta_dot, psi_dot,) = point
            cth = math.cos(theta)
            _check_pitch_point("S_L_alt", cth)
            t0 = math.sin(theta)
            t1 = math.cos(psi)
            t2 = cth*t1
            t3 = math.sin(psi)
            t4 = cth*t3
            u = t2*x_dot + t4*y_dot - t0*z_dot
            t5 = math.sin(phi)
            t6 = cth*z_dot
            t7 = math.cos(phi)
            t8 = t1*t7
            t9 = t3*t5
            t10 = t0*t9
            t11 = t10 + t8
            t12 = t3*t7
            t13 = t1*t5
            t14 = t0*t13
            t15 = t14 - t12
            v = t11*y_dot + t15*x_dot + t5*t6
            t16 = t0*t8
            t17 = t16 + t9
            t18 = -t13 + t0*t3*t7
            w = t17*x_dot + t18*y_dot + t6*t7
            p = phi_dot - psi_dot*t0
            t19 = cth*psi_dot
            q = t19*t5 + t7*theta_dot
            r = t19*t7 - t5*theta_dot
            t20 = r*t15 - q*t17
            t21 = 9.93*t4
            t22 = r*t11 - q*t18
            t23 = 32.18*t16 + 32.18*t9
            t24 = q*t4 - p*t11
            t25 = p*t17 - r*t2
            t26 = 10.31*t10 + 10.31*t8
            t27 = q*t2 - p*t15
            t28 = -16.09*t13 + 16.09*t0*t3*t7
            t29 = -20.62*t12 + 20.62*t14
            t30 = p*t18 - r*t4
            t31 = t20*t21 + t25*t26 + t27*t28 - 0.5*t23*t24 - 0.5*t29*t30 - 9.93*cth*t1*t22
            t32 = q*t7
            t33 = cth*t32
            t34 = -t33 + cth*r*t5
            t35 = r*t0
            t36 = cth*p
            t37 = t36*t7
            t38 = t35 + t37
            t39 = cth*t5
            t40 = 10.31*t39
            t41 = cth*t7
            t42 = 16.09*t41
            t43 = q*t0
            t44 = t36*t5
            t45 = -t43 - t44
            t46 = 9.93*t0
            t47 = t20*t46 + 0.5*t23*t45 + 0.5*t29*t38 - t25*t40 - t27*t42 + 9.93*t2*t34
            t48 = 20.62*v
            t49 = 32.18*w
            t50 = t17*t48 - t15*t49
            t51 = -t2*t48 + 19.86*t15*u
            t52 = 19.86*u
            t53 = t17*t52
            t54 = -t53 + t2*t49
            t55 = t21*t34 + t22*t46 + t26*t38 + t28*t45 - t24*t42 - t30*t40
            t56 = t18*t48 - t11*t49
            t57 = -t4*t48 + 19.86*t11*u
            t58 = t18*t52
            t59 = -t58 + t4*t49
            t60 = t41*t48 - t39*t49
            t61 = t0*t48 + t39*t52
            t62 = -t0*t49 - t41*t52
            t63 = t39*t62 + t41*t61 - t0*t60
            t64 = q*t5
            t65 = r*t7
            t66 = 0.365*t64 + 0.592*t65
            t67 = t7*t7
            t68 = cth*t67
            t69 = r*t5
            t70 = t32 - t69
            t71 = 0.2245*t70
            t72 = t5*t5
            t73 = cth*t72
            t74 = 0.365*t33 - 0.592*cth*t69
            t75 = t74 + t68*t71 + t71*t73
            t76 = -t48*t5 - t49*t7
            t77 = -t66
            t78 = t0*t70
            t79 = t0/cth
            t80 = t7*t70*t79
            t81 = t5*t80
            t82 = p + t79*(t64 + t65)
            t83 = t82 - t81
            t84 = -t81 - t82
            t85 = -0.1825*t7*(t41*t83 - t78*t5*t5*t5) + 0.296*t41*(t7*t84 + t5*t67*t70*t79) + 0.296*t5*(t39*t84 - t78*t7*t7*t7) + 0.1825*t39*(-t5*t83 - t72*t80)
            t86 = -0.449*t37 - 0.592*t35
            t87 = 0.365*t43 + 0.449*t44
            values = [
                0.0,
                -t31,
                t47,
                t50,
                t54*t7 - t5*t51,
                t39*t54 + t41*t51 - t0*t50,
                t31,
                0.0,
                t55,
                t56,
                t59*t7 - t5*t57,
                t39*t59 + t41*t57 - t0*t56,
                -t47,
                -t55,
                0.0,
                t60,
                t62*t7 - t5*t61,
                t63,
                -t50,
                -t56,
                -t60,
                0.0,
                t66,
                -t75,
                t2*t76 + t53*t7 + t15*t5*t52,
                t4*t76 + t58*t7 + t11*t5*t52,
                t52*t68 + t52*t73 - t0*t76,
                t77,
                0.0,
                -t85 - t0*t77 + 0.449*cth*p*t67 + 0.449*cth*p*t72,
                t15*t62 + t17*t61 + t2*t60,
                t11*t62 + t18*t61 + t4*t60,
                t63,
                t75,
                t85 + t7*t86 - t5*t87,
                t39*t86 + t41*t87 - t0*t74,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("S_L_alt", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, eta_dot,), n, batched = _prepare(
        "S_L_alt",
        [("eta", eta, 6), ("eta_dot", eta_dot, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    x_dot = eta_dot[:, 0]
    y_dot = eta_dot[:, 1]
    z_dot = eta_dot[:, 2]
    phi_dot = eta_dot[:, 3]
    theta_dot = eta_dot[:, 4]
    psi_dot = eta_dot[:, 5]
    cth = np.cos(theta)
    _check_pitch("S_L_alt", cth)
    t0 = np.sin(theta)
    t1 = np.cos(psi)
    t2 = cth*t1
    t3 = np.sin(psi)
    t4 = cth*t3
    u = t2*x_dot + t4*y_dot - t0*z_dot
    t5 = np.sin(phi)
    t6 = cth*z_dot
    t7 = np.cos(phi)
    t8 = t1*t7
    t9 = t3*t5
    t10 = t0*t9
    t11 = t10 + t8
    t12 = t3*t7
    t13 = t1*t5
    t14 = t0*t13
    t15 = t14 - t12
    v = t11*y_dot + t15*x_dot + t5*t6
    t16 = t0*t8
    t17 = t16 + t9
    t18 = -t13 + t0*t3*t7
    w = t17*x_dot + t18*y_dot + t6*t7
    p = phi_dot - psi_dot*t0
    t19 = cth*psi_dot
    q = t19*t5 + t7*theta_dot
    r = t19*t7 - t5*theta_dot
    t20 = r*t15 - q*t17
    t21 = 9.93*t4
    t22 = r*t11 - q*t18
    t23 = 32.18*t16 + 32.18*t9
    t24 = q*t4 - p*t11
    t25 = p*t17 - r*t2
    t26 = 10.31*t10 + 10.31*t8
    t27 = q*t2 - p*t15
    t28 = -16.09*t13 + 16.09*t0*t3*t7
    t29 = -20.62*t12 + 20.62*t14
    t30 = p*t18 - r*t4
    t31 = t20*t21 + t25*t26 + t27*t28 - 0.5*t23*t24 - 0.5*t29*t30 - 9.93*cth*t1*t22
    t32 = q*t7
    t33 = cth*t32
    t34 = -t33 + cth*r*t5
    t35 = r*t0
    t36 = cth*p
    t37 = t36*t7
    t38 = t35 + t37
    t39 = cth*t5
    t40 = 10.31*t39
    t41 = cth*t7
    t42 = 16.09*t41
    t43 = q*t0
    t44 = t36*t5
    t45 = -t43 - t44
    t46 = 9.93*t0
    t47 = t20*t46 + 0.5*t23*t45 + 0.5*t29*t38 - t25*t40 - t27*t42 + 9.93*t2*t34
    t48 = 20.62*v
    t49 = 32.18*w
    t50 = t17*t48 - t15*t49
    t51 = -t2*t48 + 19.86*t15*u
    t52 = 19.86*u
    t53 = t17*t52
    t54 = -t53 + t2*t49
    t55 = t21*t34 + t22*t46 + t26*t38 + t28*t45 - t24*t42 - t30*t40
    t56 = t18*t48 - t11*t49
    t57 = -t4*t48 + 19.86*t11*u
    t58 = t18*t52
    t59 = -t58 + t4*t49
    t60 = t41*t48 - t39*t49
    t61 = t0*t48 + t39*t52
    t62 = -t0*t49 - t41*t52
    t63 = t39*t62 + t41*t61 - t0*t60
    t64 = q*t5
    t65 = r*t7
    t66 = 0.365*t64 + 0.592*t65
    t67 = t7*t7
    t68 = cth*t67
    t69 = r*t5
    t70 = t32 - t69
    t71 = 0.2245*t70
    t72 = t5*t5
    t73 = cth*t72
    t74 = 0.365*t33 - 0.592*cth*t69
    t75 = t74 + t68*t71 + t71*t73
    t76 = -t48*t5 - t49*t7
    t77 = -t66
    t78 = t0*t70
    t79 = t0/cth
    t80 = t7*t70*t79
    t81 = t5*t80
    t82 = p + t79*(t64 + t65)
    t83 = t82 - t81
    t84 = -t81 - t82
    t85 = -0.1825*t7*(t41*t83 - t78*t5*t5*t5) + 0.296*t41*(t7*t84 + t5*t67*t70*t79) + 0.296*t5*(t39*t84 - t78*t7*t7*t7) + 0.1825*t39*(-t5*t83 - t72*t80)
    t86 = -0.449*t37 - 0.592*t35
    t87 = 0.365*t43 + 0.449*t44
    out = np.zeros((n, 6, 6))
    out[:, 0, 1] = -t31
    out[:, 0, 2] = t47
    out[:, 0, 3] = t50
    out[:, 0, 4] = t54*t7 - t5*t51
    out[:, 0, 5] = t39*t54 + t41*t51 - t0*t50
    out[:, 1, 0] = t31
    out[:, 1, 2] = t55
    out[:, 1, 3] = t56
    out[:, 1, 4] = t59*t7 - t5*t57
    out[:, 1, 5] = t39*t59 + t41*t57 - t0*t56
    out[:, 2, 0] = -t47
    out[:, 2, 1] = -t55
    out[:, 2, 3] = t60
    out[:, 2, 4] = t62*t7 - t5*t61
    out[:, 2, 5] = t63
    out[:, 3, 0] = -t50
    out[:, 3, 1] = -t56
    out[:, 3, 2] = -t60
    out[:, 3, 4] = t66
    out[:, 3, 5] = -t75
    out[:, 4, 0] = t2*t76 + t53*t7 + t15*t5*t52
    out[:, 4, 1] = t4*t76 + t58*t7 + t11*t5*t52
    out[:, 4, 2] = t52*t68 + t52*t73 - t0*t76
    out[:, 4, 3] = t77
    out[:, 4, 5] = -t85 - t0*t77 + 0.449*cth*p*t67 + 0.449*cth*p*t72
    out[:, 5, 0] = t15*t62 + t17*t61 + t2*t60
    out[:, 5, 1] = t11*t62 + t18*t61 + t4*t60
    out[:, 5, 2] = t63
    out[:, 5, 3] = t75
    out[:, 5, 4] = t85 + t7*t86 - t5*t87
    out[:, 5, 5] = t39*t86 + t41*t87 - t0*t74
    _check_result("S_L_alt", out)
    return out if batched else out[0]


def L(eta, p):
    """interconnection-dissipation block L(eta, p) of the inertial pH model.

    Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 2436 add/sub, 1085 mul, 3 div, 30 calls.
    """
    point = _point(
        [(eta, 6), (p, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, p_n1, p_n2, p_n3, p_n4, p_n5, p_n6,) = point
            cth = math.cos(theta)
            _check_pitch_point("L", cth)
            (_, _, _, _, _, _,), (u, v, w, p_, q, r,) = _dw_block_point([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
            t0 = math.cos(psi)
            t1 = cth*u
            t2 = math.sin(phi)
            t3 = math.sin(psi)
            t4 = t2*t3
            t5 = math.sin(theta)
            t6 = math.cos(phi)
            t7 = t0*t6
            t8 = t4 + t5*t7
            t9 = t3*t6
            t10 = t0*t2
            t11 = -t9 + t10*t5
            t12 = t7 + t4*t5
            t13 = t10 - t3*t5*t6
            t14 = -t13
            t15 = cth*t2
            t16 = cth*t6
            t17 = 1.0/cth
            t18 = t17*t2
            t19 = t17*t6
            t20 = q*t6
            t21 = r*t2
            t22 = 141.0*abs(u) + 13.7
            t23 = cth*cth
            t24 = t22*t23
            t25 = 217.0*abs(v)
            t26 = 190.0*abs(w) + 33.0
            t27 = t11*t25
            t28 = t26*t8
            t29 = t12*t27 + t14*t28 + t0*t24*t3
            t30 = cth*t0
            t31 = t22*t5
            t32 = t15*t27 + t16*t28 - t30*t31
            t33 = 32.18*w
            t34 = t11*t33
            t35 = p_n1*t11 + p_n2*t12 + p_n3*t15
            t36 = p_n1*t8 + p_n2*t14 + p_n3*t16
            t37 = t34 + t35*t8 - t11*t36 - 20.62*t8*v
            t38 = 20.62*v
            t39 = -t30*t38 + 19.86*t11*u
            t40 = 19.86*u
            t41 = t40*t8
            t42 = -t41 + t30*t33
            t43 = cth*t3
            t44 = p_n1*t30 + p_n2*t43 - p_n3*t5
            t45 = t44*t5
            t46 = cth*t36
            t47 = cth*t35
            t48 = t10*t47 + t46*t7 - t0*t45
            t49 = cth*t44
            t50 = t3*t49
            t51 = t13*t36
            t52 = -t12
            t53 = t35*t52
            t54 = -t31*t43 + t12*t15*t25 + t14*t16*t26
            t55 = t12*t33
            t56 = t55 + t14*t35 + t36*t52 - 20.62*t14*v
            t57 = -t38*t43 + 19.86*t12*u
            t58 = t14*t40
            t59 = -t58 + t33*t43
            t60 = t4*t47 + t46*t9 - t3*t45
            t61 = t0*t49 + t11*t35 + t36*t8
            t62 = t2*t2
            t63 = t6*t6
            t64 = t16*t38 - t15*t33
            t65 = t64 + t15*t36 - t16*t35
            t66 = 19.86*t1
            t67 = -t33*t5 - t6*t66
            t68 = t2*t66 + t38*t5
            t69 = t49 + t2*t35*t5 + t36*t5*t6
            t70 = t15*t67 + t16*t68 - t5*t64
            t71 = 1.19*abs(p_)
            t72 = p_n4*t5
            t73 = p_n5*t6 + p_n6*t18 + t18*t72
            t74 = t2*t73
            t75 = p_n6*t19 + t19*t72 - p_n5*t2
            t76 = t6*t75
            t77 = 0.365*q
            t78 = 0.592*r
            t79 = t2*t77 + t6*t78
            t80 = t79 - t74 - t76
            t81 = t5*t71
            t82 = 0.365*cth*t20
            t83 = 0.592*cth*t21
            t84 = t15*t75
            t85 = t16*t73
            t86 = -t2*t38 - t33*t6
            t87 = 0.449*p_
            t88 = 1.5*abs(r)
            t89 = t6*t87 - t2*t88
            t90 = 0.47*abs(q) + 0.8
            t91 = t2*t87 + t6*t90
            t92 = cth*p_n4 + t5*t74 + t5*t76
            t93 = t81 + t83 - t82
            t94 = -t16*t87 - t5*t78 + cth*t2*t90
            t95 = t15*t87 + t16*t88 + t5*t77
            values = [
                t24*t0*t0 + t25*t11*t11 + t26*t8*t8,
                t29,
                t32,
                -t37,
                -t48 + t42*t6 - t2*t39,
                t50 - t51 - t53 + t15*t42 + t16*t39 - t5*(-t34 + t38*t8),
                t29,
                t24*t3*t3 + t25*t12*t12 + t26*t14*t14,
                t54,
                -t56,
                -t60 + t59*t6 - t2*t57,
                -t61 - t5*(-t55 + t14*t38) + cth*t2*t59 + cth*t57*t6,
                t32,
                t54,
                t22*t5*t5 + t23*t25*t62 + t23*t26*t63,
                t65,
                t69 + t6*t67 - t2*t68,
                t70,
                t37,
                t56,
                -t65,
                t71,
                t80,
                t83 + t85 - t81 - t82 - t84,
                t48 + t30*t86 + t41*t6 + t11*t2*t40,
                t60 + t43*t86 + t58*t6 + t12*t2*t40,
                -t69 - t5*t86 + 19.86*cth*t62*u + 19.86*cth*t63*u,
                -t80,
                t6*t91 - t2*t89,
                -t92 + t5*t79 + cth*t2*t91 + cth*t6*t89,
                t51 + t53 - t50 + t11*t67 + t30*t64 + t68*t8,
                t61 + t12*t67 + t14*t68 + t43*t64,
                t70,
                t84 - t85 - t93,
                t92 + t6*t94 - t2*t95,
                t15*t94 + t16*t95 + t5*t93,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("L", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, p,), n, batched = _prepare(
        "L",
        [("eta", eta, 6), ("p", p, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    p_n4 = p[:, 3]
    p_n5 = p[:, 4]
    p_n6 = p[:, 5]
    cth = np.cos(theta)
    _check_pitch("L", cth)
    (_, _, _, _, _, _,), (u, v, w, p_, q, r,) = _dw_block([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
    t0 = np.cos(psi)
    t1 = cth*u
    t2 = np.sin(phi)
    t3 = np.sin(psi)
    t4 = t2*t3
    t5 = np.sin(theta)
    t6 = np.cos(phi)
    t7 = t0*t6
    t8 = t4 + t5*t7
    t9 = t3*t6
    t10 = t0*t2
    t11 = -t9 + t10*t5
    t12 = t7 + t4*t5
    t13 = t10 - t3*t5*t6
    t14 = -t13
    t15 = cth*t2
    t16 = cth*t6
    t17 = 1.0/cth
    t18 = t17*t2
    t19 = t17*t6
    t20 = q*t6
    t21 = r*t2
    t22 = 141.0*np.abs(u) + 13.7
    t23 = cth*cth
    t24 = t22*t23
    t25 = 217.0*np.abs(v)
    t26 = 190.0*np.abs(w) + 33.0
    t27 = t11*t25
    t28 = t26*t8
    t29 = t12*t27 + t14*t28 + t0*t24*t3
    t30 = cth*t0
    t31 = t22*t5
    t32 = t15*t27 + t16*t28 - t30*t31
    t33 = 32.18*w
    t34 = t11*t33
    t35 = p_n1*t11 + p_n2*t12 + p_n3*t15
    t36 = p_n1*t8 + p_n2*t14 + p_n3*t16
    t37 = t34 + t35*t8 - t11*t36 - 20.62*t8*v
    t38 = 20.62*v
    t39 = -t30*t38 + 19.86*t11*u
    t40 = 19.86*u
    t41 = t40*t8
    t42 = -t41 + t30*t33
    t43 = cth*t3
    t44 = p_n1*t30 + p_n2*t43 - p_n3*t5
    t45 = t44*t5
    t46 = cth*t36
    t47 = cth*t35
    t48 = t10*t47 + t46*t7 - t0*t45
    t49 = cth*t44
    t50 = t3*t49
    t51 = t13*t36
    t52 = -t12
    t53 = t35*t52
    t54 = -t31*t43 + t12*t15*t25 + t14*t16*t26
    t55 = t12*t33
    t56 = t55 + t14*t35 + t36*t52 - 20.62*t14*v
    t57 = -t38*t43 + 19.86*t12*u
    t58 = t14*t40
    t59 = -t58 + t33*t43
    t60 = t4*t47 + t46*t9 - t3*t45
    t61 = t0*t49 + t11*t35 + t36*t8
    t62 = t2*t2
    t63 = t6*t6
    t64 = t16*t38 - t15*t33
    t65 = t64 + t15*t36 - t16*t35
    t66 = 19.86*t1
    t67 = -t33*t5 - t6*t66
    t68 = t2*t66 + t38*t5
    t69 = t49 + t2*t35*t5 + t36*t5*t6
    t70 = t15*t67 + t16*t68 - t5*t64
    t71 = 1.19*np.abs(p_)
    t72 = p_n4*t5
    t73 = p_n5*t6 + p_n6*t18 + t18*t72
    t74 = t2*t73
    t75 = p_n6*t19 + t19*t72 - p_n5*t2
    t76 = t6*t75
    t77 = 0.365*q
    t78 = 0.592*r
    t79 = t2*t77 + t6*t78
    t80 = t79 - t74 - t76
    t81 = t5*t71
    t82 = 0.365*cth*t20
    t83 = 0.592*cth*t21
    t84 = t15*t75
    t85 = t16*t73
    t86 = -t2*t38 - t33*t6
    t87 = 0.449*p_
    t88 = 1.5*np.abs(r)
    t89 = t6*t87 - t2*t88
    t90 = 0.47*np.abs(q) + 0.8
    t91 = t2*t87 + t6*t90
    t92 = cth*p_n4 + t5*t74 + t5*t76
    t93 = t81 + t83 - t82
    t94 = -t16*t87 - t5*t78 + cth*t2*t90
    t95 = t15*t87 + t16*t88 + t5*t77
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t24*t0*t0 + t25*t11*t11 + t26*t8*t8
    out[:, 0, 1] = t29
    out[:, 0, 2] = t32
    out[:, 0, 3] = -t37
    out[:, 0, 4] = -t48 + t42*t6 - t2*t39
    out[:, 0, 5] = t50 - t51 - t53 + t15*t42 + t16*t39 - t5*(-t34 + t38*t8)
    out[:, 1, 0] = t29
    out[:, 1, 1] = t24*t3*t3 + t25*t12*t12 + t26*t14*t14
    out[:, 1, 2] = t54
    out[:, 1, 3] = -t56
    out[:, 1, 4] = -t60 + t59*t6 - t2*t57
    out[:, 1, 5] = -t61 - t5*(-t55 + t14*t38) + cth*t2*t59 + cth*t57*t6
    out[:, 2, 0] = t32
    out[:, 2, 1] = t54
    out[:, 2, 2] = t22*t5*t5 + t23*t25*t62 + t23*t26*t63
    out[:, 2, 3] = t65
    out[:, 2, 4] = t69 + t6*t67 - t2*t68
    out[:, 2, 5] = t70
    out[:, 3, 0] = t37
    out[:, 3, 1] = t56
    out[:, 3, 2] = -t65
    out[:, 3, 3] = t71
    out[:, 3, 4] = t80
    out[:, 3, 5] = t83 + t85 - t81 - t82 - t84
    out[:, 4, 0] = t48 + t30*t86 + t41*t6 + t11*t2*t40
    out[:, 4, 1] = t60 + t43*t86 + t58*t6 + t12*t2*t40
    out[:, 4, 2] = -t69 - t5*t86 + 19.86*cth*t62*u + 19.86*cth*t63*u
    out[:, 4, 3] = -t80
    out[:, 4, 4] = t6*t91 - t2*t89
    out[:, 4, 5] = -t92 + t5*t79 + cth*t2*t91 + cth*t6*t89
    out[:, 5, 0] = t51 + t53 - t50 + t11*t67 + t30*t64 + t68*t8
    out[:, 5, 1] = t61 + t12*t67 + t14*t68 + t43*t64
    out[:, 5, 2] = t70
    out[:, 5, 3] = t84 - t85 - t93
    out[:, 5, 4] = t92 + t6*t94 - t2*t95
    out[:, 5, 5] = t15*t94 + t16*t95 + t5*t93
    _check_result("L", out)
    return out if batched else out[0]


def E(eta, p):
    """E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).

    Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 2413 add/sub, 1073 mul, 3 div, 24 calls.
    """
    point = _point(
        [(eta, 6), (p, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, p_n1, p_n2, p_n3, p_n4, p_n5, p_n6,) = point
            cth = math.cos(theta)
            _check_pitch_point("E", cth)
            (p_b1, p_b2, p_b3, p_b4, p_b5, p_b6,), (_, _, _, p_, q, r,) = _dw_block_point([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
            t0 = math.cos(psi)
            t1 = math.sin(phi)
            t2 = math.sin(psi)
            t3 = t1*t2
            t4 = math.sin(theta)
            t5 = math.cos(phi)
            t6 = t0*t5
            t7 = t3 + t4*t6
            t8 = t0*t1
            t9 = t4*t8 - t2*t5
            t10 = t6 + t3*t4
            t11 = -t8 + t2*t4*t5
            t12 = cth*t1
            t13 = cth*t5
            t14 = 1.0/cth
            t15 = q*t14
            t16 = t1*t15
            t17 = t16*t4
            t18 = r*t14
            t19 = t18*t5
            t20 = t19*t4
            t21 = q*t5
            t22 = r*t1
            t23 = cth*t0
            t24 = 32.18*q
            t25 = -t23*t24 + 32.18*p_*t9
            t26 = 20.62*r
            t27 = 20.62*p_
            t28 = t23*t26 - t27*t7
            t29 = 19.86*q
            t30 = 19.86*r
            t31 = t29*t7 - t30*t9
            t32 = cth*t31
            t33 = p_b2*t7 - p_b3*t9
            t34 = p_b1*t9 - p_b2*t23
            t35 = p_b1*t7
            t36 = -t35 + p_b3*t23
            t37 = cth*t2
            t38 = -t24*t37 + 32.18*p_*t10
            t39 = t11*t29 - t10*t30
            t40 = t26*t37 - t11*t27
            t41 = p_b2*t11 - p_b3*t10
            t42 = p_b1*t10 - p_b2*t37
            t43 = p_b1*t11
            t44 = -t43 + p_b3*t37
            t45 = 19.86*cth
            t46 = t21*t45 - t22*t45
            t47 = t24*t4 + 32.18*p_*t12
            t48 = -t13*t27 - t26*t4
            t49 = p_b2*t13 - p_b3*t12
            t50 = p_b1*t12 + p_b2*t4
            t51 = -p_b1*t13 - p_b3*t4
            t52 = t12*t51 + t13*t50 - t4*t49
            t53 = -p_b2*t1 - p_b3*t5
            t54 = t1*t1
            t55 = cth*p_b1
            t56 = t5*t5
            t57 = p_b5 - 0.449*t22*t5 + 0.449*q*t56
            t58 = -p_b6 - 0.449*r*t54 + 0.449*q*t1*t5
            t59 = t5*t58 - t1*t57
            t60 = 0.592*t4
            t61 = t15*t60*t5*t5*t5 - t14*t22*t56*t60
            t62 = 0.592*t17
            t63 = 0.592*t20
            t64 = p_b4 + t62 + t63 + 0.592*p_ + t56*t62 - t54*t63
            t65 = t5*t64 - t1*t61
            t66 = 0.365*t4
            t67 = -t18*t66*t1*t1*t1 + t14*t21*t54*t66
            t68 = 0.365*t20
            t69 = -p_b4 - t68 - 0.365*p_ - 0.365*t17 - t54*t68 + 0.365*q*t1*t14*t4*t56
            t70 = t5*t67 - t1*t69
            t71 = t12*t58 + t13*t57
            t72 = p_b5*t4 + t12*t64 + t13*t61
            t73 = t12*t67 + t13*t69 - p_b6*t4
            values = [
                t0*t32 + t25*t7 + t28*t9,
                t10*t28 + t11*t25 + t2*t32,
                t12*t28 + t13*t25 - t31*t4,
                t33,
                t36*t5 - t1*t34,
                t12*t36 + t13*t34 - t33*t4,
                t23*t39 + t38*t7 + t40*t9,
                t10*t40 + t11*t38 + t37*t39,
                t12*t40 + t13*t38 - t39*t4,
                t41,
                t44*t5 - t1*t42,
                t12*t44 + t13*t42 - t4*t41,
                t23*t46 + t47*t7 + t48*t9,
                t10*t48 + t11*t47 + t37*t46,
                t12*t48 + t13*t47 - t4*t46,
                t49,
                t5*t51 - t1*t50,
                t52,
                -t33,
                -t41,
                -t49,
                0.0,
                p_b5*t1 + p_b6*t5,
                -p_b5*t13 + cth*p_b6*t1,
                t23*t53 + t35*t5 + p_b1*t1*t9,
                t37*t53 + t43*t5 + p_b1*t1*t10,
                t54*t55 + t55*t56 - t4*t53,
                t59,
                t5*t70 - t1*t65,
                t12*t70 + t13*t65 - t4*t59,
                t23*t49 + t50*t7 + t51*t9,
                t10*t51 + t11*t50 + t37*t49,
                t52,
                t71,
                t5*t73 - t1*t72,
                t12*t73 + t13*t72 - t4*t71,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("E", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, p,), n, batched = _prepare(
        "E",
        [("eta", eta, 6), ("p", p, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    p_n4 = p[:, 3]
    p_n5 = p[:, 4]
    p_n6 = p[:, 5]
    cth = np.cos(theta)
    _check_pitch("E", cth)
    (p_b1, p_b2, p_b3, p_b4, p_b5, p_b6,), (_, _, _, p_, q, r,) = _dw_block([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
    t0 = np.cos(psi)
    t1 = np.sin(phi)
    t2 = np.sin(psi)
    t3 = t1*t2
    t4 = np.sin(theta)
    t5 = np.cos(phi)
    t6 = t0*t5
    t7 = t3 + t4*t6
    t8 = t0*t1
    t9 = t4*t8 - t2*t5
    t10 = t6 + t3*t4
    t11 = -t8 + t2*t4*t5
    t12 = cth*t1
    t13 = cth*t5
    t14 = 1.0/cth
    t15 = q*t14
    t16 = t1*t15
    t17 = t16*t4
    t18 = r*t14
    t19 = t18*t5
    t20 = t19*t4
    t21 = q*t5
    t22 = r*t1
    t23 = cth*t0
    t24 = 32.18*q
    t25 = -t23*t24 + 32.18*p_*t9
    t26 = 20.62*r
    t27 = 20.62*p_
    t28 = t23*t26 - t27*t7
    t29 = 19.86*q
    t30 = 19.86*r
    t31 = t29*t7 - t30*t9
    t32 = cth*t31
    t33 = p_b2*t7 - p_b3*t9
    t34 = p_b1*t9 - p_b2*t23
    t35 = p_b1*t7
    t36 = -t35 + p_b3*t23
    t37 = cth*t2
    t38 = -t24*t37 + 32.18*p_*t10
    t39 = t11*t29 - t10*t30
    t40 = t26*t37 - t11*t27
    t41 = p_b2*t11 - p_b3*t10
    t42 = p_b1*t10 - p_b2*t37
    t43 = p_b1*t11
    t44 = -t43 + p_b3*t37
    t45 = 19.86*cth
    t46 = t21*t45 - t22*t45
    t47 = t24*t4 + 32.18*p_*t12
    t48 = -t13*t27 - t26*t4
    t49 = p_b2*t13 - p_b3*t12
    t50 = p_b1*t12 + p_b2*t4
    t51 = -p_b1*t13 - p_b3*t4
    t52 = t12*t51 + t13*t50 - t4*t49
    t53 = -p_b2*t1 - p_b3*t5
    t54 = t1*t1
    t55 = cth*p_b1
    t56 = t5*t5
    t57 = p_b5 - 0.449*t22*t5 + 0.449*q*t56
    t58 = -p_b6 - 0.449*r*t54 + 0.449*q*t1*t5
    t59 = t5*t58 - t1*t57
    t60 = 0.592*t4
    t61 = t15*t60*t5*t5*t5 - t14*t22*t56*t60
    t62 = 0.592*t17
    t63 = 0.592*t20
    t64 = p_b4 + t62 + t63 + 0.592*p_ + t56*t62 - t54*t63
    t65 = t5*t64 - t1*t61
    t66 = 0.365*t4
    t67 = -t18*t66*t1*t1*t1 + t14*t21*t54*t66
    t68 = 0.365*t20
    t69 = -p_b4 - t68 - 0.365*p_ - 0.365*t17 - t54*t68 + 0.365*q*t1*t14*t4*t56
    t70 = t5*t67 - t1*t69
    t71 = t12*t58 + t13*t57
    t72 = p_b5*t4 + t12*t64 + t13*t61
    t73 = t12*t67 + t13*t69 - p_b6*t4
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t0*t32 + t25*t7 + t28*t9
    out[:, 0, 1] = t10*t28 + t11*t25 + t2*t32
    out[:, 0, 2] = t12*t28 + t13*t25 - t31*t4
    out[:, 0, 3] = t33
    out[:, 0, 4] = t36*t5 - t1*t34
    out[:, 0, 5] = t12*t36 + t13*t34 - t33*t4
    out[:, 1, 0] = t23*t39 + t38*t7 + t40*t9
    out[:, 1, 1] = t10*t40 + t11*t38 + t37*t39
    out[:, 1, 2] = t12*t40 + t13*t38 - t39*t4
    out[:, 1, 3] = t41
    out[:, 1, 4] = t44*t5 - t1*t42
    out[:, 1, 5] = t12*t44 + t13*t42 - t4*t41
    out[:, 2, 0] = t23*t46 + t47*t7 + t48*t9
    out[:, 2, 1] = t10*t48 + t11*t47 + t37*t46
    out[:, 2, 2] = t12*t48 + t13*t47 - t4*t46
    out[:, 2, 3] = t49
    out[:, 2, 4] = t5*t51 - t1*t50
    out[:, 2, 5] = t52
    out[:, 3, 0] = -t33
    out[:, 3, 1] = -t41
    out[:, 3, 2] = -t49
    out[:, 3, 4] = p_b5*t1 + p_b6*t5
    out[:, 3, 5] = -p_b5*t13 + cth*p_b6*t1
    out[:, 4, 0] = t23*t53 + t35*t5 + p_b1*t1*t9
    out[:, 4, 1] = t37*t53 + t43*t5 + p_b1*t1*t10
    out[:, 4, 2] = t54*t55 + t55*t56 - t4*t53
    out[:, 4, 3] = t59
    out[:, 4, 4] = t5*t70 - t1*t65
    out[:, 4, 5] = t12*t70 + t13*t65 - t4*t59
    out[:, 5, 0] = t23*t49 + t50*t7 + t51*t9
    out[:, 5, 1] = t10*t51 + t11*t50 + t37*t49
    out[:, 5, 2] = t52
    out[:, 5, 3] = t71
    out[:, 5, 4] = t5*t73 - t1*t72
    out[:, 5, 5] = t12*t73 + t13*t72 - t4*t71
    _check_result("E", out)
    return out if batched else out[0]


def S_H(eta, p):
    """skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).

    Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 2402 add/sub, 1044 mul, 3 div, 24 calls.
    """
    point = _point(
        [(eta, 6), (p, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, p_n1, p_n2, p_n3, p_n4, p_n5, p_n6,) = point
            cth = math.cos(theta)
            _check_pitch_point("S_H", cth)
            (p_b1, p_b2, p_b3, p_b4, p_b5, p_b6,), (_, _, _, p_, q, r,) = _dw_block_point([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
            t0 = math.cos(psi)
            t1 = math.sin(phi)
            t2 = math.sin(psi)
            t3 = t1*t2
            t4 = math.sin(theta)
            t5 = math.cos(phi)
            t6 = t0*t5
            t7 = t3 + t4*t6
            t8 = t0*t1
            t9 = t4*t8 - t2*t5
            t10 = t6 + t3*t4
            t11 = -t8 + t2*t4*t5
            t12 = cth*t1
            t13 = cth*t5
            t14 = 1.0/cth
            t15 = q*t1*t14
            t16 = t15*t4
            t17 = r*t14*t5
            t18 = t17*t4
            t19 = q*t5
            t20 = r*t1
            t21 = 26.02*q
            t22 = cth*t0
            t23 = -t21*t22 + 26.4*p_*t9
            t24 = 20.24*r
            t25 = 26.4*p_
            t26 = t22*t24 - t25*t7
            t27 = t21*t7 - t24*t9
            t28 = cth*t27
            t29 = p_b2*t7 - p_b3*t9
            t30 = p_b1*t9 - p_b2*t22
            t31 = p_b1*t7
            t32 = -t31 + p_b3*t22
            t33 = cth*t2
            t34 = -t21*t33 + 26.4*p_*t10
            t35 = t11*t21 - t10*t24
            t36 = t24*t33 - t11*t25
            t37 = p_b2*t11 - p_b3*t10
            t38 = p_b1*t10 - p_b2*t33
            t39 = p_b1*t11
            t40 = -t39 + p_b3*t33
            t41 = -20.24*cth*t20 + 26.02*cth*t19
            t42 = t12*t25 + t21*t4
            t43 = -t13*t25 - t24*t4
            t44 = p_b2*t13 - p_b3*t12
            t45 = p_b1*t12 + p_b2*t4
            t46 = -p_b1*t13 - p_b3*t4
            t47 = t12*t46 + t13*t45 - t4*t44
            t48 = t1*t1
            t49 = p_b6 - 0.2245*t1*t19 + 0.2245*r*t48
            t50 = t5*t5
            t51 = p_b5 + 0.2245*q*t50 - 0.2245*r*t1*t5
            t52 = -t51
            t53 = -p_b2*t1 - p_b3*t5
            t54 = cth*p_b1
            t55 = -t49
            t56 = t5*t55 - t1*t51
            t57 = p_b4 + 0.4785*p_ + 0.4785*t16 + 0.4785*t18 - 0.1135*t18*t48 + 0.1135*t16*t50
            t58 = t1*t5
            t59 = -t57
            t60 = t12*t55 + t13*t51
            t61 = t13*t59 - t4*t49
            t62 = t12*t57 - t4*t52
            values = [
                t0*t28 + t23*t7 + t26*t9,
                t10*t26 + t11*t23 + t2*t28,
                t12*t26 + t13*t23 - t27*t4,
                t29,
                t32*t5 - t1*t30,
                t12*t32 + t13*t30 - t29*t4,
                t22*t35 + t34*t7 + t36*t9,
                t10*t36 + t11*t34 + t33*t35,
                t12*t36 + t13*t34 - t35*t4,
                t37,
                t40*t5 - t1*t38,
                t12*t40 + t13*t38 - t37*t4,
                t22*t41 + t42*t7 + t43*t9,
                t10*t43 + t11*t42 + t33*t41,
                t12*t43 + t13*t42 - t4*t41,
                t44,
                t46*t5 - t1*t45,
                t47,
                -t29,
                -t37,
                -t44,
                0.0,
                t49*t5 - t1*t52,
                t12*t49 + t13*t52,
                t22*t53 + t31*t5 + p_b1*t1*t9,
                t33*t53 + t39*t5 + p_b1*t1*t10,
                t48*t54 + t50*t54 - t4*t53,
                t56,
                -t57*t58 - t58*t59,
                -t4*t56 + cth*t50*t57 - cth*t48*t59,
                t22*t44 + t45*t7 + t46*t9,
                t10*t46 + t11*t45 + t33*t44,
                t47,
                t60,
                t5*t61 - t1*t62,
                t12*t61 + t13*t62 - t4*t60,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("S_H", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, p,), n, batched = _prepare(
        "S_H",
        [("eta", eta, 6), ("p", p, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    p_n4 = p[:, 3]
    p_n5 = p[:, 4]
    p_n6 = p[:, 5]
    cth = np.cos(theta)
    _check_pitch("S_H", cth)
    (p_b1, p_b2, p_b3, p_b4, p_b5, p_b6,), (_, _, _, p_, q, r,) = _dw_block([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
    t0 = np.cos(psi)
    t1 = np.sin(phi)
    t2 = np.sin(psi)
    t3 = t1*t2
    t4 = np.sin(theta)
    t5 = np.cos(phi)
    t6 = t0*t5
    t7 = t3 + t4*t6
    t8 = t0*t1
    t9 = t4*t8 - t2*t5
    t10 = t6 + t3*t4
    t11 = -t8 + t2*t4*t5
    t12 = cth*t1
    t13 = cth*t5
    t14 = 1.0/cth
    t15 = q*t1*t14
    t16 = t15*t4
    t17 = r*t14*t5
    t18 = t17*t4
    t19 = q*t5
    t20 = r*t1
    t21 = 26.02*q
    t22 = cth*t0
    t23 = -t21*t22 + 26.4*p_*t9
    t24 = 20.24*r
    t25 = 26.4*p_
    t26 = t22*t24 - t25*t7
    t27 = t21*t7 - t24*t9
    t28 = cth*t27
    t29 = p_b2*t7 - p_b3*t9
    t30 = p_b1*t9 - p_b2*t22
    t31 = p_b1*t7
    t32 = -t31 + p_b3*t22
    t33 = cth*t2
    t34 = -t21*t33 + 26.4*p_*t10
    t35 = t11*t21 - t10*t24
    t36 = t24*t33 - t11*t25
    t37 = p_b2*t11 - p_b3*t10
    t38 = p_b1*t10 - p_b2*t33
    t39 = p_b1*t11
    t40 = -t39 + p_b3*t33
    t41 = -20.24*cth*t20 + 26.02*cth*t19
    t42 = t12*t25 + t21*t4
    t43 = -t13*t25 - t24*t4
    t44 = p_b2*t13 - p_b3*t12
    t45 = p_b1*t12 + p_b2*t4
    t46 = -p_b1*t13 - p_b3*t4
    t47 = t12*t46 + t13*t45 - t4*t44
    t48 = t1*t1
    t49 = p_b6 - 0.2245*t1*t19 + 0.2245*r*t48
    t50 = t5*t5
    t51 = p_b5 + 0.2245*q*t50 - 0.2245*r*t1*t5
    t52 = -t51
    t53 = -p_b2*t1 - p_b3*t5
    t54 = cth*p_b1
    t55 = -t49
    t56 = t5*t55 - t1*t51
    t57 = p_b4 + 0.4785*p_ + 0.4785*t16 + 0.4785*t18 - 0.1135*t18*t48 + 0.1135*t16*t50
    t58 = t1*t5
    t59 = -t57
    t60 = t12*t55 + t13*t51
    t61 = t13*t59 - t4*t49
    t62 = t12*t57 - t4*t52
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t0*t28 + t23*t7 + t26*t9
    out[:, 0, 1] = t10*t26 + t11*t23 + t2*t28
    out[:, 0, 2] = t12*t26 + t13*t23 - t27*t4
    out[:, 0, 3] = t29
    out[:, 0, 4] = t32*t5 - t1*t30
    out[:, 0, 5] = t12*t32 + t13*t30 - t29*t4
    out[:, 1, 0] = t22*t35 + t34*t7 + t36*t9
    out[:, 1, 1] = t10*t36 + t11*t34 + t33*t35
    out[:, 1, 2] = t12*t36 + t13*t34 - t35*t4
    out[:, 1, 3] = t37
    out[:, 1, 4] = t40*t5 - t1*t38
    out[:, 1, 5] = t12*t40 + t13*t38 - t37*t4
    out[:, 2, 0] = t22*t41 + t42*t7 + t43*t9
    out[:, 2, 1] = t10*t43 + t11*t42 + t33*t41
    out[:, 2, 2] = t12*t43 + t13*t42 - t4*t41
    out[:, 2, 3] = t44
    out[:, 2, 4] = t46*t5 - t1*t45
    out[:, 2, 5] = t47
    out[:, 3, 0] = -t29
    out[:, 3, 1] = -t37
    out[:, 3, 2] = -t44
    out[:, 3, 4] = t49*t5 - t1*t52
    out[:, 3, 5] = t12*t49 + t13*t52
    out[:, 4, 0] = t22*t53 + t31*t5 + p_b1*t1*t9
    out[:, 4, 1] = t33*t53 + t39*t5 + p_b1*t1*t10
    out[:, 4, 2] = t48*t54 + t50*t54 - t4*t53
    out[:, 4, 3] = t56
    out[:, 4, 4] = -t57*t58 - t58*t59
    out[:, 4, 5] = -t4*t56 + cth*t50*t57 - cth*t48*t59
    out[:, 5, 0] = t22*t44 + t45*t7 + t46*t9
    out[:, 5, 1] = t10*t46 + t11*t45 + t33*t44
    out[:, 5, 2] = t47
    out[:, 5, 3] = t60
    out[:, 5, 4] = t5*t61 - t1*t62
    out[:, 5, 5] = t12*t61 + t13*t62 - t4*t60
    _check_result("S_H", out)
    return out if batched else out[0]


def D_H(eta, p):
    """D^H = D_eta(eta, M_eta^-1 p).

    Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 2344 add/sub, 938 mul, 2 div, 30 calls.
    """
    point = _point(
        [(eta, 6), (p, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, p_n1, p_n2, p_n3, p_n4, p_n5, p_n6,) = point
            cth = math.cos(theta)
            _check_pitch_point("D_H", cth)
            (_, _, _, _, _, _,), (u, v, w, p_, q, r,) = _dw_block_point([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
            t0 = math.cos(psi)
            t1 = math.sin(phi)
            t2 = math.sin(psi)
            t3 = t1*t2
            t4 = math.sin(theta)
            t5 = math.cos(phi)
            t6 = t0*t5
            t7 = t3 + t4*t6
            t8 = t0*t1
            t9 = t4*t8 - t2*t5
            t10 = t6 + t3*t4
            t11 = -t8 + t2*t4*t5
            t12 = cth*t1
            t13 = cth*t5
            t14 = 141.0*abs(u) + 13.7
            t15 = cth*cth
            t16 = t14*t15
            t17 = 217.0*abs(v)
            t18 = 190.0*abs(w) + 33.0
            t19 = t17*t9
            t20 = t18*t7
            t21 = t10*t19 + t11*t20 + t0*t16*t2
            t22 = cth*t14*t4
            t23 = t12*t19 + t13*t20 - t0*t22
            t24 = -t2*t22 + t10*t12*t17 + t11*t13*t18
            t25 = t4*t4
            t26 = t1*t1
            t27 = t15*t26
            t28 = t5*t5
            t29 = t15*t28
            t30 = 1.19*abs(p_)
            t31 = -t30*t4
            t32 = 1.5*abs(r)
            t33 = 0.47*abs(q) + 0.8
            t34 = t12*t5
            t35 = t33*t34 - t32*t34
            values = [
                t16*t0*t0 + t17*t9*t9 + t18*t7*t7,
                t21,
                t23,
                0.0,
                0.0,
                0.0,
                t21,
                t16*t2*t2 + t17*t10*t10 + t18*t11*t11,
                t24,
                0.0,
                0.0,
                0.0,
                t23,
                t24,
                t14*t25 + t17*t27 + t18*t29,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                t30,
                0.0,
                t31,
                0.0,
                0.0,
                0.0,
                0.0,
                t26*t32 + t28*t33,
                t35,
                0.0,
                0.0,
                0.0,
                t31,
                t35,
                t25*t30 + t27*t33 + t29*t32,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("D_H", np.array(values))
            return np.array(values).reshape(6, 6)
    (eta, p,), n, batched = _prepare(
        "D_H",
        [("eta", eta, 6), ("p", p, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    p_n4 = p[:, 3]
    p_n5 = p[:, 4]
    p_n6 = p[:, 5]
    cth = np.cos(theta)
    _check_pitch("D_H", cth)
    (_, _, _, _, _, _,), (u, v, w, p_, q, r,) = _dw_block([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
    t0 = np.cos(psi)
    t1 = np.sin(phi)
    t2 = np.sin(psi)
    t3 = t1*t2
    t4 = np.sin(theta)
    t5 = np.cos(phi)
    t6 = t0*t5
    t7 = t3 + t4*t6
    t8 = t0*t1
    t9 = t4*t8 - t2*t5
    t10 = t6 + t3*t4
    t11 = -t8 + t2*t4*t5
    t12 = cth*t1
    t13 = cth*t5
    t14 = 141.0*np.abs(u) + 13.7
    t15 = cth*cth
    t16 = t14*t15
    t17 = 217.0*np.abs(v)
    t18 = 190.0*np.abs(w) + 33.0
    t19 = t17*t9
    t20 = t18*t7
    t21 = t10*t19 + t11*t20 + t0*t16*t2
    t22 = cth*t14*t4
    t23 = t12*t19 + t13*t20 - t0*t22
    t24 = -t2*t22 + t10*t12*t17 + t11*t13*t18
    t25 = t4*t4
    t26 = t1*t1
    t27 = t15*t26
    t28 = t5*t5
    t29 = t15*t28
    t30 = 1.19*np.abs(p_)
    t31 = -t30*t4
    t32 = 1.5*np.abs(r)
    t33 = 0.47*np.abs(q) + 0.8
    t34 = t12*t5
    t35 = t33*t34 - t32*t34
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t16*t0*t0 + t17*t9*t9 + t18*t7*t7
    out[:, 0, 1] = t21
    out[:, 0, 2] = t23
    out[:, 1, 0] = t21
    out[:, 1, 1] = t16*t2*t2 + t17*t10*t10 + t18*t11*t11
    out[:, 1, 2] = t24
    out[:, 2, 0] = t23
    out[:, 2, 1] = t24
    out[:, 2, 2] = t14*t25 + t17*t27 + t18*t29
    out[:, 3, 3] = t30
    out[:, 3, 5] = t31
    out[:, 4, 4] = t26*t32 + t28*t33
    out[:, 4, 5] = t35
    out[:, 5, 3] = t31
    out[:, 5, 4] = t35
    out[:, 5, 5] = t25*t30 + t27*t33 + t29*t32
    _check_result("D_H", out)
    return out if batched else out[0]


def H_body(eta, p_b):
    """Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).

    Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        p_b: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]; shape (6,) or with a batch axis first.

    Returns:
        float (batch axis first for a batch); J (joule).

    Cost after CSE: 103 add/sub, 57 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 6), (p_b, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, z, phi, theta, _, p_b1, p_b2, p_b3, p_b4, p_b5, p_b6,) = point
            (_, _, _, _, _, _,), (u, v, w, p, q, r,) = _dw_block_point(None, [p_b1, p_b2, p_b3, p_b4, p_b5, p_b6])
            values = [
                -0.982*z + 0.5*p*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 1.31588*math.cos(phi)*math.cos(theta),
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("H_body", np.array(values))
            return np.float64(values[0])
    (eta, p_b,), n, batched = _prepare(
        "H_body",
        [("eta", eta, 6), ("p_b", p_b, 6)],
        [],
    )
    z = eta[:, 2]
    phi = eta[:, 3]
    theta = eta[:, 4]
    p_b1 = p_b[:, 0]
    p_b2 = p_b[:, 1]
    p_b3 = p_b[:, 2]
    p_b4 = p_b[:, 3]
    p_b5 = p_b[:, 4]
    p_b6 = p_b[:, 5]
    (_, _, _, _, _, _,), (u, v, w, p, q, r,) = _dw_block(None, [p_b1, p_b2, p_b3, p_b4, p_b5, p_b6])
    out = np.zeros((n))
    out[:] = -0.982*z + 0.5*p*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 1.31588*np.cos(phi)*np.cos(theta)
    _check_result("H_body", out)
    return out if batched else out[0]


def H_inertial(eta, p):
    """Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).

    Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]; shape (6,) or with a batch axis first.

    Returns:
        float (batch axis first for a batch); J (joule).

    Cost after CSE: 2328 add/sub, 889 mul, 2 div, 20 calls.
    """
    point = _point(
        [(eta, 6), (p, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, z, phi, theta, psi, p_n1, p_n2, p_n3, p_n4, p_n5, p_n6,) = point
            cth = math.cos(theta)
            _check_pitch_point("H_inertial", cth)
            (p_b1, p_b2, p_b3, p_b4, p_b5, p_b6,), (u, v, w, p_, q, r,) = _dw_block_point([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
            values = [
                -0.982*z + 0.5*p_*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 1.31588*cth*math.cos(phi),
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("H_inertial", np.array(values))
            return np.float64(values[0])
    (eta, p,), n, batched = _prepare(
        "H_inertial",
        [("eta", eta, 6), ("p", p, 6)],
        [],
    )
    z = eta[:, 2]
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    p_n4 = p[:, 3]
    p_n5 = p[:, 4]
    p_n6 = p[:, 5]
    cth = np.cos(theta)
    _check_pitch("H_inertial", cth)
    (p_b1, p_b2, p_b3, p_b4, p_b5, p_b6,), (u, v, w, p_, q, r,) = _dw_block([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
    out = np.zeros((n))
    out[:] = -0.982*z + 0.5*p_*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 1.31588*cth*np.cos(phi)
    _check_result("H_inertial", out)
    return out if batched else out[0]


def f_body(eta, p_b, tau):
    """vector field [eta_dot; p_b_dot] of the body pH model.

    Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        p_b: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]; shape (6,) or with a batch axis first.
        tau: force and moment tau in {b} [N x3, N m x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (12,) (batch axis first for a batch); eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m).

    Cost after CSE: 143 add/sub, 110 mul, 1 div, 12 calls.
    """
    point = _point(
        [(eta, 6), (p_b, 6), (tau, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, p_b1, p_b2, p_b3, p_b4, p_b5, p_b6, tau1, tau2, tau3, tau4, tau5, tau6,) = point
            cth = math.cos(theta)
            _check_pitch_point("f_body", cth)
            (_, _, _, _, _, _,), (u, v, w, p, q, r,) = _dw_block_point(None, [p_b1, p_b2, p_b3, p_b4, p_b5, p_b6])
            t0 = math.cos(psi)
            t1 = cth*u
            t2 = math.sin(phi)
            t3 = math.sin(psi)
            t4 = t2*t3
            t5 = math.sin(theta)
            t6 = math.cos(phi)
            t7 = t0*t6
            t8 = t0*t2
            t9 = cth*t2
            t10 = cth*t6
            t11 = 1.0/cth
            t12 = q*t11*t2
            t13 = r*t11*t6
            t14 = 1.31588*t5
            values = [
                t0*t1 + v*(t5*t8 - t3*t6) + w*(t4 + t5*t7),
                t1*t3 + v*(t7 + t4*t5) + w*(-t8 + t3*t5*t6),
                t10*w + t9*v - t5*u,
                p + t12*t5 + t13*t5,
                q*t6 - r*t2,
                t12 + t13,
                tau1 - 0.982*t5 + p_b2*r - p_b3*q - u*(141.0*abs(u) + 13.7),
                tau2 + 0.982*t9 + p*p_b3 - p_b1*r - 217.0*v*abs(v),
                tau3 + 0.982*t10 + p_b1*q - p*p_b2 - w*(190.0*abs(w) + 33.0),
                tau4 - 1.31588*t9 + p_b2*w + p_b5*r - p_b3*v - p_b6*q - 1.19*p*abs(p),
                tau5 + p*p_b6 + p_b3*u - p_b1*w - p_b4*r - q*(0.47*abs(q) + 0.8) - t14*t2*t2 - t14*t6*t6,
                tau6 + p_b1*v + p_b4*q - p*p_b5 - p_b2*u - 1.5*r*abs(r),
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("f_body", np.array(values))
            return np.array(values)
    (eta, p_b, tau,), n, batched = _prepare(
        "f_body",
        [("eta", eta, 6), ("p_b", p_b, 6), ("tau", tau, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    p_b1 = p_b[:, 0]
    p_b2 = p_b[:, 1]
    p_b3 = p_b[:, 2]
    p_b4 = p_b[:, 3]
    p_b5 = p_b[:, 4]
    p_b6 = p_b[:, 5]
    tau1 = tau[:, 0]
    tau2 = tau[:, 1]
    tau3 = tau[:, 2]
    tau4 = tau[:, 3]
    tau5 = tau[:, 4]
    tau6 = tau[:, 5]
    cth = np.cos(theta)
    _check_pitch("f_body", cth)
    (_, _, _, _, _, _,), (u, v, w, p, q, r,) = _dw_block(None, [p_b1, p_b2, p_b3, p_b4, p_b5, p_b6])
    t0 = np.cos(psi)
    t1 = cth*u
    t2 = np.sin(phi)
    t3 = np.sin(psi)
    t4 = t2*t3
    t5 = np.sin(theta)
    t6 = np.cos(phi)
    t7 = t0*t6
    t8 = t0*t2
    t9 = cth*t2
    t10 = cth*t6
    t11 = 1.0/cth
    t12 = q*t11*t2
    t13 = r*t11*t6
    t14 = 1.31588*t5
    out = np.zeros((n, 12))
    out[:, 0] = t0*t1 + v*(t5*t8 - t3*t6) + w*(t4 + t5*t7)
    out[:, 1] = t1*t3 + v*(t7 + t4*t5) + w*(-t8 + t3*t5*t6)
    out[:, 2] = t10*w + t9*v - t5*u
    out[:, 3] = p + t12*t5 + t13*t5
    out[:, 4] = q*t6 - r*t2
    out[:, 5] = t12 + t13
    out[:, 6] = tau1 - 0.982*t5 + p_b2*r - p_b3*q - u*(141.0*np.abs(u) + 13.7)
    out[:, 7] = tau2 + 0.982*t9 + p*p_b3 - p_b1*r - 217.0*v*np.abs(v)
    out[:, 8] = tau3 + 0.982*t10 + p_b1*q - p*p_b2 - w*(190.0*np.abs(w) + 33.0)
    out[:, 9] = tau4 - 1.31588*t9 + p_b2*w + p_b5*r - p_b3*v - p_b6*q - 1.19*p*np.abs(p)
    out[:, 10] = tau5 + p*p_b6 + p_b3*u - p_b1*w - p_b4*r - q*(0.47*np.abs(q) + 0.8) - t14*t2*t2 - t14*t6*t6
    out[:, 11] = tau6 + p_b1*v + p_b4*q - p*p_b5 - p_b2*u - 1.5*r*np.abs(r)
    _check_result("f_body", out)
    return out if batched else out[0]


def f_inertial(eta, p, tau):
    """vector field [eta_dot; p_dot] of the inertial pH model.

    Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]; shape (6,) or with a batch axis first.
        tau: force and moment tau in {b} [N x3, N m x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (12,) (batch axis first for a batch); eta_dot and p_dot in {n} coordinates.

    Cost after CSE: 2520 add/sub, 1197 mul, 4 div, 30 calls.
    """
    point = _point(
        [(eta, 6), (p, 6), (tau, 6)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, phi, theta, psi, p_n1, p_n2, p_n3, p_n4, p_n5, p_n6, tau1, tau2, tau3, tau4, tau5, tau6,) = point
            cth = math.cos(theta)
            _check_pitch_point("f_inertial", cth)
            (_, _, _, _, _, _,), (u, v, w, p_, q, r,) = _dw_block_point([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
            t0 = math.cos(psi)
            t1 = cth*u
            t2 = math.sin(phi)
            t3 = math.sin(psi)
            t4 = t2*t3
            t5 = math.sin(theta)
            t6 = math.cos(phi)
            t7 = t0*t6
            t8 = t4 + t5*t7
            t9 = t3*t6
            t10 = t0*t2
            t11 = -t9 + t10*t5
            x_dot = t0*t1 + t11*v + t8*w
            t12 = t7 + t4*t5
            t13 = t10 - t3*t5*t6
            t14 = -t13
            y_dot = t1*t3 + t12*v + t14*w
            t15 = cth*t2
            t16 = cth*t6
            z_dot = t15*v + t16*w - t5*u
            t17 = 1.0/cth
            t18 = t17*t2
            t19 = q*t18
            t20 = t17*t6
            t21 = r*t20
            phi_dot = p_ + t19*t5 + t21*t5
            t22 = q*t6
            t23 = r*t2
            theta_dot = t22 - t23
            psi_dot = t19 + t21
            t24 = 141.0*abs(u) + 13.7
            t25 = cth*cth
            t26 = t24*t25
            t27 = 217.0*abs(v)
            t28 = 190.0*abs(w) + 33.0
            t29 = cth*t0
            t30 = t24*t5
            t31 = t11*t27
            t32 = t28*t8
            t33 = t15*t31 + t16*t32 - t29*t30
            t34 = t12*t31 + t14*t32 + t0*t26*t3
            t35 = 32.18*w
            t36 = t11*t35
            t37 = cth*p_n3
            t38 = t2*t37
            t39 = t38 + p_n1*t11 + p_n2*t12
            t40 = -t11
            t41 = p_n1*t8 + p_n2*t14 + t37*t6
            t42 = t36 + t39*t8 + t40*t41 - 20.62*t8*v
            t43 = 20.62*v
            t44 = -t29*t43 + 19.86*t11*u
            t45 = 19.86*u
            t46 = t45*t8
            t47 = -t46 + t29*t35
            t48 = p_n3*t5
            t49 = cth*t3
            t50 = -t48 + p_n1*t29 + p_n2*t49
            t51 = t5*t50
            t52 = cth*t41
            t53 = cth*t39
            t54 = t10*t53 + t52*t7 - t0*t51
            t55 = cth*t50
            t56 = t3*t55
            t57 = t13*t41
            t58 = -t12
            t59 = t39*t58
            t60 = -t30*t49 + t12*t15*t27 + t14*t16*t28
            t61 = t12*t35
            t62 = t61 + t14*t39 + t41*t58 - 20.62*t14*v
            t63 = -t43*t49 + 19.86*t12*u
            t64 = t14*t45
            t65 = -t64 + t35*t49
            t66 = t4*t53 + t52*t9 - t3*t51
            t67 = t0*t55 + t11*t39 + t41*t8
            t68 = t5*t5
            t69 = t2*t2
            t70 = t6*t6
            t71 = 19.86*t1
            t72 = t2*t71 + t43*t5
            t73 = -t35*t5 - t6*t71
            t74 = t16*t43 - t15*t35
            t75 = t15*t73 + t16*t72 - t5*t74
            t76 = t74 + t15*t41 - t16*t39
            t77 = t5*t6
            t78 = t2*t5
            t79 = t55 + t39*t78 + t41*t77
            t80 = 1.19*abs(p_)
            t81 = p_n4*t5
            t82 = p_n6*t20 + t20*t81 - p_n5*t2
            t83 = p_n5*t6 + p_n6*t18 + t18*t81
            t84 = t2*t83
            t85 = t6*t82
            t86 = 0.365*q
            t87 = 0.592*r
            t88 = t2*t86 + t6*t87
            t89 = t88 - t84 - t85
            t90 = t5*t80
            t91 = 0.365*cth*t22
            t92 = 0.592*cth*t23
            t93 = t15*t82
            t94 = t16*t83
            t95 = cth*p_n1
            t96 = cth*p_n2
            t97 = 1.0/t25
            t98 = p_n6*t97
            t99 = p_n4*(t68*t97 + 1.0)
            t100 = 0.449*p_
            t101 = 1.5*abs(r)
            t102 = t100*t6 - t101*t2
            t103 = 0.47*abs(q) + 0.8
            t104 = t100*t2 + t103*t6
            t105 = cth*p_n4 + t5*t84 + t5*t85
            t106 = -t2*t43 - t35*t6
            t107 = t90 + t92 - t91
            t108 = t100*t15 + t101*t16 + t5*t86
            t109 = -t100*t16 - t5*t87 + cth*t103*t2
            values = [
                x_dot,
                y_dot,
                z_dot,
                phi_dot,
                theta_dot,
                psi_dot,
                phi_dot*t42 + t11*tau2 + t8*tau3 - psi_dot*(t56 - t57 - t59 + t15*t47 + t16*t44 - t5*(-t36 + t43*t8)) - t33*z_dot - t34*y_dot - theta_dot*(-t54 + t47*t6 - t2*t44) - x_dot*(t26*t0*t0 + t27*t11*t11 + t28*t8*t8) + cth*t0*tau1,
                phi_dot*t62 + t12*tau2 + t14*tau3 - psi_dot*(-t67 - t5*(-t61 + t14*t43) + cth*t2*t65 + cth*t6*t63) - t34*x_dot - t60*z_dot - theta_dot*(-t66 + t6*t65 - t2*t63) - y_dot*(t26*t3*t3 + t27*t12*t12 + t28*t14*t14) + cth*t3*tau1,
                -phi_dot*t76 - psi_dot*t75 - t33*x_dot - t5*tau1 - t60*y_dot - theta_dot*(t79 + t6*t73 - t2*t72) - z_dot*(t24*t68 + t25*t27*t69 + t25*t28*t70) + cth*t2*tau2 + cth*t6*tau3 + 0.982,
                tau4 - 1.31588*t15 + r*t83 + t76*z_dot - phi_dot*t80 - psi_dot*(t92 + t94 - t90 - t91 - t93) - q*t82 - t41*v - t42*x_dot - t62*y_dot - t89*theta_dot - w*(-t38 + p_n1*t40 + p_n2*t58),
                -1.31588*t77 + phi_dot*t89 + t6*tau5 - psi_dot*(-t105 + t5*t88 + cth*t102*t6 + cth*t104*t2) - q*(t2*t99 + t78*t98) - r*(t6*t99 + t77*t98) - t2*tau6 - theta_dot*(t104*t6 - t102*t2) - u*(-t37 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t95 + t4*t96 - t2*t48) - w*(t7*t95 + t9*t96 - t48*t6) - x_dot*(t54 + t106*t29 + t46*t6 + t11*t2*t45) - y_dot*(t66 + t106*t49 + t6*t64 + t12*t2*t45) - z_dot*(-t79 - t106*t5 + 19.86*cth*t69*u + 19.86*cth*t70*u),
                -phi_dot*(t93 - t107 - t94) - psi_dot*(t107*t5 + t108*t16 + t109*t15) - t5*tau4 - t75*z_dot - theta_dot*(t105 + t109*t6 - t108*t2) - u*(-p_n1*t49 + cth*p_n2*t0) - v*(p_n1*t58 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t57 + t59 - t56 + t11*t73 + t29*t74 + t72*t8) - y_dot*(t67 + t12*t73 + t14*t72 + t49*t74) + cth*t2*tau5 + cth*t6*tau6,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("f_inertial", np.array(values))
            return np.array(values)
    (eta, p, tau,), n, batched = _prepare(
        "f_inertial",
        [("eta", eta, 6), ("p", p, 6), ("tau", tau, 6)],
        [],
    )
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    p_n4 = p[:, 3]
    p_n5 = p[:, 4]
    p_n6 = p[:, 5]
    tau1 = tau[:, 0]
    tau2 = tau[:, 1]
    tau3 = tau[:, 2]
    tau4 = tau[:, 3]
    tau5 = tau[:, 4]
    tau6 = tau[:, 5]
    cth = np.cos(theta)
    _check_pitch("f_inertial", cth)
    (_, _, _, _, _, _,), (u, v, w, p_, q, r,) = _dw_block([phi, theta, psi], [p_n1, p_n2, p_n3, p_n4, p_n5, p_n6])
    t0 = np.cos(psi)
    t1 = cth*u
    t2 = np.sin(phi)
    t3 = np.sin(psi)
    t4 = t2*t3
    t5 = np.sin(theta)
    t6 = np.cos(phi)
    t7 = t0*t6
    t8 = t4 + t5*t7
    t9 = t3*t6
    t10 = t0*t2
    t11 = -t9 + t10*t5
    x_dot = t0*t1 + t11*v + t8*w
    t12 = t7 + t4*t5
    t13 = t10 - t3*t5*t6
    t14 = -t13
    y_dot = t1*t3 + t12*v + t14*w
    t15 = cth*t2
    t16 = cth*t6
    z_dot = t15*v + t16*w - t5*u
    t17 = 1.0/cth
    t18 = t17*t2
    t19 = q*t18
    t20 = t17*t6
    t21 = r*t20
    phi_dot = p_ + t19*t5 + t21*t5
    t22 = q*t6
    t23 = r*t2
    theta_dot = t22 - t23
    psi_dot = t19 + t21
    t24 = 141.0*np.abs(u) + 13.7
    t25 = cth*cth
    t26 = t24*t25
    t27 = 217.0*np.abs(v)
    t28 = 190.0*np.abs(w) + 33.0
    t29 = cth*t0
    t30 = t24*t5
    t31 = t11*t27
    t32 = t28*t8
    t33 = t15*t31 + t16*t32 - t29*t30
    t34 = t12*t31 + t14*t32 + t0*t26*t3
    t35 = 32.18*w
    t36 = t11*t35
    t37 = cth*p_n3
    t38 = t2*t37
    t39 = t38 + p_n1*t11 + p_n2*t12
    t40 = -t11
    t41 = p_n1*t8 + p_n2*t14 + t37*t6
    t42 = t36 + t39*t8 + t40*t41 - 20.62*t8*v
    t43 = 20.62*v
    t44 = -t29*t43 + 19.86*t11*u
    t45 = 19.86*u
    t46 = t45*t8
    t47 = -t46 + t29*t35
    t48 = p_n3*t5
    t49 = cth*t3
    t50 = -t48 + p_n1*t29 + p_n2*t49
    t51 = t5*t50
    t52 = cth*t41
    t53 = cth*t39
    t54 = t10*t53 + t52*t7 - t0*t51
    t55 = cth*t50
    t56 = t3*t55
    t57 = t13*t41
    t58 = -t12
    t59 = t39*t58
    t60 = -t30*t49 + t12*t15*t27 + t14*t16*t28
    t61 = t12*t35
    t62 = t61 + t14*t39 + t41*t58 - 20.62*t14*v
    t63 = -t43*t49 + 19.86*t12*u
    t64 = t14*t45
    t65 = -t64 + t35*t49
    t66 = t4*t53 + t52*t9 - t3*t51
    t67 = t0*t55 + t11*t39 + t41*t8
    t68 = t5*t5
    t69 = t2*t2
    t70 = t6*t6
    t71 = 19.86*t1
    t72 = t2*t71 + t43*t5
    t73 = -t35*t5 - t6*t71
    t74 = t16*t43 - t15*t35
    t75 = t15*t73 + t16*t72 - t5*t74
    t76 = t74 + t15*t41 - t16*t39
    t77 = t5*t6
    t78 = t2*t5
    t79 = t55 + t39*t78 + t41*t77
    t80 = 1.19*np.abs(p_)
    t81 = p_n4*t5
    t82 = p_n6*t20 + t20*t81 - p_n5*t2
    t83 = p_n5*t6 + p_n6*t18 + t18*t81
    t84 = t2*t83
    t85 = t6*t82
    t86 = 0.365*q
    t87 = 0.592*r
    t88 = t2*t86 + t6*t87
    t89 = t88 - t84 - t85
    t90 = t5*t80
    t91 = 0.365*cth*t22
    t92 = 0.592*cth*t23
    t93 = t15*t82
    t94 = t16*t83
    t95 = cth*p_n1
    t96 = cth*p_n2
    t97 = 1.0/t25
    t98 = p_n6*t97
    t99 = p_n4*(t68*t97 + 1.0)
    t100 = 0.449*p_
    t101 = 1.5*np.abs(r)
    t102 = t100*t6 - t101*t2
    t103 = 0.47*np.abs(q) + 0.8
    t104 = t100*t2 + t103*t6
    t105 = cth*p_n4 + t5*t84 + t5*t85
    t106 = -t2*t43 - t35*t6
    t107 = t90 + t92 - t91
    t108 = t100*t15 + t101*t16 + t5*t86
    t109 = -t100*t16 - t5*t87 + cth*t103*t2
    out = np.zeros((n, 12))
    out[:, 0] = x_dot
    out[:, 1] = y_dot
    out[:, 2] = z_dot
    out[:, 3] = phi_dot
    out[:, 4] = theta_dot
    out[:, 5] = psi_dot
    out[:, 6] = phi_dot*t42 + t11*tau2 + t8*tau3 - psi_dot*(t56 - t57 - t59 + t15*t47 + t16*t44 - t5*(-t36 + t43*t8)) - t33*z_dot - t34*y_dot - theta_dot*(-t54 + t47*t6 - t2*t44) - x_dot*(t26*t0*t0 + t27*t11*t11 + t28*t8*t8) + cth*t0*tau1
    out[:, 7] = phi_dot*t62 + t12*tau2 + t14*tau3 - psi_dot*(-t67 - t5*(-t61 + t14*t43) + cth*t2*t65 + cth*t6*t63) - t34*x_dot - t60*z_dot - theta_dot*(-t66 + t6*t65 - t2*t63) - y_dot*(t26*t3*t3 + t27*t12*t12 + t28*t14*t14) + cth*t3*tau1
    out[:, 8] = -phi_dot*t76 - psi_dot*t75 - t33*x_dot - t5*tau1 - t60*y_dot - theta_dot*(t79 + t6*t73 - t2*t72) - z_dot*(t24*t68 + t25*t27*t69 + t25*t28*t70) + cth*t2*tau2 + cth*t6*tau3 + 0.982
    out[:, 9] = tau4 - 1.31588*t15 + r*t83 + t76*z_dot - phi_dot*t80 - psi_dot*(t92 + t94 - t90 - t91 - t93) - q*t82 - t41*v - t42*x_dot - t62*y_dot - t89*theta_dot - w*(-t38 + p_n1*t40 + p_n2*t58)
    out[:, 10] = -1.31588*t77 + phi_dot*t89 + t6*tau5 - psi_dot*(-t105 + t5*t88 + cth*t102*t6 + cth*t104*t2) - q*(t2*t99 + t78*t98) - r*(t6*t99 + t77*t98) - t2*tau6 - theta_dot*(t104*t6 - t102*t2) - u*(-t37 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t95 + t4*t96 - t2*t48) - w*(t7*t95 + t9*t96 - t48*t6) - x_dot*(t54 + t106*t29 + t46*t6 + t11*t2*t45) - y_dot*(t66 + t106*t49 + t6*t64 + t12*t2*t45) - z_dot*(-t79 - t106*t5 + 19.86*cth*t69*u + 19.86*cth*t70*u)
    out[:, 11] = -phi_dot*(t93 - t107 - t94) - psi_dot*(t107*t5 + t108*t16 + t109*t15) - t5*tau4 - t75*z_dot - theta_dot*(t105 + t109*t6 - t108*t2) - u*(-p_n1*t49 + cth*p_n2*t0) - v*(p_n1*t58 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t57 + t59 - t56 + t11*t73 + t29*t74 + t72*t8) - y_dot*(t67 + t12*t73 + t14*t72 + t49*t74) + cth*t2*tau5 + cth*t6*tau6
    _check_result("f_inertial", out)
    return out if batched else out[0]


def tau_body(eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda=None, Pi=None, Kd=None):
    """body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).

    Paper: eq:controlaw1. Body-frame v-dPBC tracking law (Proposition 3, Corollary 1), corrected: body-frame force tau.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        nu: body velocity nu in {b} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.
        eta_d: desired pose, same units and frame as eta (angles need not be wrapped); shape (6,) or with a batch axis first.
        eta_d_dot: desired velocity d eta_d/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.
        eta_d_ddot: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]; shape (6,) or with a batch axis first.
        Lambda: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Lambda"].
        Pi: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Pi"].
        Kd: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Kd"].

    Returns:
        array of shape (6,) (batch axis first for a batch); body-frame force and moment tau in {b}; N and N m.

    Cost after CSE: 252 add/sub, 283 mul, 1 div, 15 calls.
    """
    if Lambda is None:
        Lambda = DEFAULT_GAINS["Lambda"]
    if Pi is None:
        Pi = DEFAULT_GAINS["Pi"]
    if Kd is None:
        Kd = DEFAULT_GAINS["Kd"]
    point = _point(
        [(eta, 6), (nu, 6), (eta_d, 6), (eta_d_dot, 6), (eta_d_ddot, 6)],
        [Lambda, Pi, Kd],
    )
    if point is not None:
        try:
            (x, y, z, phi, theta, psi, u, v, w, p, q, r, eta_d1, eta_d2, eta_d3, eta_d4, eta_d5, eta_d6, eta_d_dot1, eta_d_dot2, eta_d_dot3, eta_d_dot4, eta_d_dot5, eta_d_dot6, eta_d_ddot1, eta_d_ddot2, eta_d_ddot3, eta_d_ddot4, eta_d_ddot5, eta_d_ddot6, Lambda_11, Lambda_12, Lambda_13, Lambda_14, Lambda_15, Lambda_16, Lambda_21, Lambda_22, Lambda_23, Lambda_24, Lambda_25, Lambda_26, Lambda_31, Lambda_32, Lambda_33, Lambda_34, Lambda_35, Lambda_36, Lambda_41, Lambda_42, Lambda_43, Lambda_44, Lambda_45, Lambda_46, Lambda_51, Lambda_52, Lambda_53, Lambda_54, Lambda_55, Lambda_56, Lambda_61, Lambda_62, Lambda_63, Lambda_64, Lambda_65, Lambda_66, Pi_11, Pi_12, Pi_13, Pi_14, Pi_15, Pi_16, Pi_21, Pi_22, Pi_23, Pi_24, Pi_25, Pi_26, Pi_31, Pi_32, Pi_33, Pi_34, Pi_35, Pi_36, Pi_41, Pi_42, Pi_43, Pi_44, Pi_45, Pi_46, Pi_51, Pi_52, Pi_53, Pi_54, Pi_55, Pi_56, Pi_61, Pi_62, Pi_63, Pi_64, Pi_65, Pi_66, Kd_11, Kd_12, Kd_13, Kd_14, Kd_15, Kd_16, Kd_21, Kd_22, Kd_23, Kd_24, Kd_25, Kd_26, Kd_31, Kd_32, Kd_33, Kd_34, Kd_35, Kd_36, Kd_41, Kd_42, Kd_43, Kd_44, Kd_45, Kd_46, Kd_51, Kd_52, Kd_53, Kd_54, Kd_55, Kd_56, Kd_61, Kd_62, Kd_63, Kd_64, Kd_65, Kd_66,) = point
            cth = math.cos(theta)
            _check_pitch_point("tau_body", cth)
            e1 = x - eta_d1
            e2 = y - eta_d2
            e3 = z - eta_d3
            t0 = 0.15915494309189535
            t1 = 6.283185307179586
            e4 = phi - eta_d4 - t1*_floor(t0*(phi - eta_d4 + 3.141592653589793))
            e5 = theta - eta_d5 - t1*_floor(t0*(theta - eta_d5 + 3.141592653589793))
            e6 = psi - eta_d6 - t1*_floor(t0*(psi - eta_d6 + 3.141592653589793))
            v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6
            v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6
            v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6
            v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6
            v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6
            v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6
            t2 = math.sin(theta)
            t3 = math.cos(psi)
            t4 = cth*t3
            t5 = math.sin(psi)
            t6 = cth*t5
            nu_r1 = t4*v_ref1 + t6*v_ref2 - t2*v_ref3
            t7 = math.sin(phi)
            t8 = cth*v_ref3
            t9 = math.cos(phi)
            t10 = t3*t9
            t11 = t5*t7
            t12 = t10 + t11*t2
            t13 = t3*t7
            t14 = t13*t2 - t5*t9
            nu_r2 = t12*v_ref2 + t14*v_ref1 + t7*t8
            t15 = t11 + t10*t2
            t16 = -t13 + t2*t5*t9
            nu_r3 = t15*v_ref1 + t16*v_ref2 + t8*t9
            t17 = t2*v_ref6
            nu_r4 = v_ref4 - t17
            t18 = cth*v_ref6
            nu_r5 = t18*t7 + t9*v_ref5
            nu_r6 = t18*t9 - t7*v_ref5
            eta_dot_m1 = t14*v + t15*w + t4*u
            eta_dot_m2 = t12*v + t16*w + t6*u
            t19 = cth*t7
            t20 = cth*t9
            eta_dot_m3 = t19*v + t20*w - t2*u
            t21 = 1.0/cth
            t22 = t21*(q*t7 + r*t9)
            eta_dot_m4 = p + t2*t22
            eta_dot_m5 = q*t9 - r*t7
            e_dot1 = eta_dot_m1 - eta_d_dot1
            e_dot2 = eta_dot_m2 - eta_d_dot2
            e_dot3 = eta_dot_m3 - eta_d_dot3
            e_dot4 = eta_dot_m4 - eta_d_dot4
            e_dot5 = eta_dot_m5 - eta_d_dot5
            e_dot6 = t22 - eta_d_dot6
            t23 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6
            t24 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6
            t25 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6
            nu_r_dot1 = nu_r2*r + t24*t4 + t25*t6 - nu_r3*q - t2*t23
            nu_r_dot2 = nu_r3*p + t12*t25 + t14*t24 + t19*t23 - nu_r1*r
            nu_r_dot3 = nu_r1*q + t15*t24 + t16*t25 + t20*t23 - nu_r2*p
            t26 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6
            nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - eta_dot_m5*t18 - t2*t26
            t27 = eta_dot_m5*t17
            t28 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6
            nu_r_dot5 = eta_dot_m4*nu_r6 + t19*t26 + t28*t9 - t27*t7
            nu_r_dot6 = -eta_dot_m4*nu_r5 - t27*t9 - t28*t7 + cth*t26*t9
            p_m1 = 19.86*u
            p_m2 = 20.62*v
            p_m3 = 32.18*w
            p_m4 = 0.449*p
            p_m5 = 0.365*q
            p_m6 = 0.592*r
            w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
            w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
            w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 - 0.982
            w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 1.31588*cth*t7
            w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 1.31588*t2*t9
            w_fb6 = -Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6
            tau_fb1 = t4*w_fb1 + t6*w_fb2 - t2*w_fb3
            tau_fb2 = t12*w_fb2 + t14*w_fb1 + t19*w_fb3
            tau_fb3 = t15*w_fb1 + t16*w_fb2 + t20*w_fb3
            t29 = w_fb6 + t2*w_fb4
            tau_fb5 = t9*w_fb5 + t21*t29*t7
            tau_fb6 = -t7*w_fb5 + t21*t29*t9
            t30 = u - nu_r1
            t31 = v - nu_r2
            t32 = w - nu_r3
            t33 = p - nu_r4
            t34 = q - nu_r5
            t35 = r - nu_r6
            values = [
                tau_fb1 + 19.86*nu_r_dot1 + nu_r1*(141.0*abs(u) + 13.7) + nu_r5*p_m3 - Kd_11*t30 - Kd_12*t31 - Kd_13*t32 - Kd_14*t33 - Kd_15*t34 - Kd_16*t35 - nu_r6*p_m2,
                tau_fb2 + 20.62*nu_r_dot2 + nu_r6*p_m1 - Kd_21*t30 - Kd_22*t31 - Kd_23*t32 - Kd_24*t33 - Kd_25*t34 - Kd_26*t35 - nu_r4*p_m3 + 217.0*nu_r2*abs(v),
                tau_fb3 + 32.18*nu_r_dot3 + nu_r3*(190.0*abs(w) + 33.0) + nu_r4*p_m2 - Kd_31*t30 - Kd_32*t31 - Kd_33*t32 - Kd_34*t33 - Kd_35*t34 - Kd_36*t35 - nu_r5*p_m1,
                w_fb4 + 0.449*nu_r_dot4 + nu_r2*p_m3 + nu_r5*p_m6 - Kd_41*t30 - Kd_42*t31 - Kd_43*t32 - Kd_44*t33 - Kd_45*t34 - Kd_46*t35 - nu_r3*p_m2 - nu_r6*p_m5 + 1.19*nu_r4*abs(p),
                tau_fb5 + 0.365*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(0.47*abs(q) + 0.8) + nu_r6*p_m4 - Kd_51*t30 - Kd_52*t31 - Kd_53*t32 - Kd_54*t33 - Kd_55*t34 - Kd_56*t35 - nu_r1*p_m3 - nu_r4*p_m6,
                tau_fb6 + 0.592*nu_r_dot6 + nu_r1*p_m2 + nu_r4*p_m5 - Kd_61*t30 - Kd_62*t31 - Kd_63*t32 - Kd_64*t33 - Kd_65*t34 - Kd_66*t35 - nu_r2*p_m1 - nu_r5*p_m4 + 1.5*nu_r6*abs(r),
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("tau_body", np.array(values))
            return np.array(values)
    (eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd,), n, batched = _prepare(
        "tau_body",
        [("eta", eta, 6), ("nu", nu, 6), ("eta_d", eta_d, 6), ("eta_d_dot", eta_d_dot, 6), ("eta_d_ddot", eta_d_ddot, 6)],
        [("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd)],
    )
    x = eta[:, 0]
    y = eta[:, 1]
    z = eta[:, 2]
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    u = nu[:, 0]
    v = nu[:, 1]
    w = nu[:, 2]
    p = nu[:, 3]
    q = nu[:, 4]
    r = nu[:, 5]
    eta_d1 = eta_d[:, 0]
    eta_d2 = eta_d[:, 1]
    eta_d3 = eta_d[:, 2]
    eta_d4 = eta_d[:, 3]
    eta_d5 = eta_d[:, 4]
    eta_d6 = eta_d[:, 5]
    eta_d_dot1 = eta_d_dot[:, 0]
    eta_d_dot2 = eta_d_dot[:, 1]
    eta_d_dot3 = eta_d_dot[:, 2]
    eta_d_dot4 = eta_d_dot[:, 3]
    eta_d_dot5 = eta_d_dot[:, 4]
    eta_d_dot6 = eta_d_dot[:, 5]
    eta_d_ddot1 = eta_d_ddot[:, 0]
    eta_d_ddot2 = eta_d_ddot[:, 1]
    eta_d_ddot3 = eta_d_ddot[:, 2]
    eta_d_ddot4 = eta_d_ddot[:, 3]
    eta_d_ddot5 = eta_d_ddot[:, 4]
    eta_d_ddot6 = eta_d_ddot[:, 5]
    Lambda_11 = Lambda[:, 0]
    Lambda_12 = Lambda[:, 1]
    Lambda_13 = Lambda[:, 2]
    Lambda_14 = Lambda[:, 3]
    Lambda_15 = Lambda[:, 4]
    Lambda_16 = Lambda[:, 5]
    Lambda_21 = Lambda[:, 6]
    Lambda_22 = Lambda[:, 7]
    Lambda_23 = Lambda[:, 8]
    Lambda_24 = Lambda[:, 9]
    Lambda_25 = Lambda[:, 10]
    Lambda_26 = Lambda[:, 11]
    Lambda_31 = Lambda[:, 12]
    Lambda_32 = Lambda[:, 13]
    Lambda_33 = Lambda[:, 14]
    Lambda_34 = Lambda[:, 15]
    Lambda_35 = Lambda[:, 16]
    Lambda_36 = Lambda[:, 17]
    Lambda_41 = Lambda[:, 18]
    Lambda_42 = Lambda[:, 19]
    Lambda_43 = Lambda[:, 20]
    Lambda_44 = Lambda[:, 21]
    Lambda_45 = Lambda[:, 22]
    Lambda_46 = Lambda[:, 23]
    Lambda_51 = Lambda[:, 24]
    Lambda_52 = Lambda[:, 25]
    Lambda_53 = Lambda[:, 26]
    Lambda_54 = Lambda[:, 27]
    Lambda_55 = Lambda[:, 28]
    Lambda_56 = Lambda[:, 29]
    Lambda_61 = Lambda[:, 30]
    Lambda_62 = Lambda[:, 31]
    Lambda_63 = Lambda[:, 32]
    Lambda_64 = Lambda[:, 33]
    Lambda_65 = Lambda[:, 34]
    Lambda_66 = Lambda[:, 35]
    Pi_11 = Pi[:, 0]
    Pi_12 = Pi[:, 1]
    Pi_13 = Pi[:, 2]
    Pi_14 = Pi[:, 3]
    Pi_15 = Pi[:, 4]
    Pi_16 = Pi[:, 5]
    Pi_21 = Pi[:, 6]
    Pi_22 = Pi[:, 7]
    Pi_23 = Pi[:, 8]
    Pi_24 = Pi[:, 9]
    Pi_25 = Pi[:, 10]
    Pi_26 = Pi[:, 11]
    Pi_31 = Pi[:, 12]
    Pi_32 = Pi[:, 13]
    Pi_33 = Pi[:, 14]
    Pi_34 = Pi[:, 15]
    Pi_35 = Pi[:, 16]
    Pi_36 = Pi[:, 17]
    Pi_41 = Pi[:, 18]
    Pi_42 = Pi[:, 19]
    Pi_43 = Pi[:, 20]
    Pi_44 = Pi[:, 21]
    Pi_45 = Pi[:, 22]
    Pi_46 = Pi[:, 23]
    Pi_51 = Pi[:, 24]
    Pi_52 = Pi[:, 25]
    Pi_53 = Pi[:, 26]
    Pi_54 = Pi[:, 27]
    Pi_55 = Pi[:, 28]
    Pi_56 = Pi[:, 29]
    Pi_61 = Pi[:, 30]
    Pi_62 = Pi[:, 31]
    Pi_63 = Pi[:, 32]
    Pi_64 = Pi[:, 33]
    Pi_65 = Pi[:, 34]
    Pi_66 = Pi[:, 35]
    Kd_11 = Kd[:, 0]
    Kd_12 = Kd[:, 1]
    Kd_13 = Kd[:, 2]
    Kd_14 = Kd[:, 3]
    Kd_15 = Kd[:, 4]
    Kd_16 = Kd[:, 5]
    Kd_21 = Kd[:, 6]
    Kd_22 = Kd[:, 7]
    Kd_23 = Kd[:, 8]
    Kd_24 = Kd[:, 9]
    Kd_25 = Kd[:, 10]
    Kd_26 = Kd[:, 11]
    Kd_31 = Kd[:, 12]
    Kd_32 = Kd[:, 13]
    Kd_33 = Kd[:, 14]
    Kd_34 = Kd[:, 15]
    Kd_35 = Kd[:, 16]
    Kd_36 = Kd[:, 17]
    Kd_41 = Kd[:, 18]
    Kd_42 = Kd[:, 19]
    Kd_43 = Kd[:, 20]
    Kd_44 = Kd[:, 21]
    Kd_45 = Kd[:, 22]
    Kd_46 = Kd[:, 23]
    Kd_51 = Kd[:, 24]
    Kd_52 = Kd[:, 25]
    Kd_53 = Kd[:, 26]
    Kd_54 = Kd[:, 27]
    Kd_55 = Kd[:, 28]
    Kd_56 = Kd[:, 29]
    Kd_61 = Kd[:, 30]
    Kd_62 = Kd[:, 31]
    Kd_63 = Kd[:, 32]
    Kd_64 = Kd[:, 33]
    Kd_65 = Kd[:, 34]
    Kd_66 = Kd[:, 35]
    cth = np.cos(theta)
    _check_pitch("tau_body", cth)
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = z - eta_d3
    t0 = 0.15915494309189535
    t1 = 6.283185307179586
    e4 = phi - eta_d4 - t1*np.floor(t0*(phi - eta_d4 + 3.141592653589793))
    e5 = theta - eta_d5 - t1*np.floor(t0*(theta - eta_d5 + 3.141592653589793))
    e6 = psi - eta_d6 - t1*np.floor(t0*(psi - eta_d6 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6
    v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6
    v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6
    v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6
    t2 = np.sin(theta)
    t3 = np.cos(psi)
    t4 = cth*t3
    t5 = np.sin(psi)
    t6 = cth*t5
    nu_r1 = t4*v_ref1 + t6*v_ref2 - t2*v_ref3
    t7 = np.sin(phi)
    t8 = cth*v_ref3
    t9 = np.cos(phi)
    t10 = t3*t9
    t11 = t5*t7
    t12 = t10 + t11*t2
    t13 = t3*t7
    t14 = t13*t2 - t5*t9
    nu_r2 = t12*v_ref2 + t14*v_ref1 + t7*t8
    t15 = t11 + t10*t2
    t16 = -t13 + t2*t5*t9
    nu_r3 = t15*v_ref1 + t16*v_ref2 + t8*t9
    t17 = t2*v_ref6
    nu_r4 = v_ref4 - t17
    t18 = cth*v_ref6
    nu_r5 = t18*t7 + t9*v_ref5
    nu_r6 = t18*t9 - t7*v_ref5
    eta_dot_m1 = t14*v + t15*w + t4*u
    eta_dot_m2 = t12*v + t16*w + t6*u
    t19 = cth*t7
    t20 = cth*t9
    eta_dot_m3 = t19*v + t20*w - t2*u
    t21 = 1.0/cth
    t22 = t21*(q*t7 + r*t9)
    eta_dot_m4 = p + t2*t22
    eta_dot_m5 = q*t9 - r*t7
    e_dot1 = eta_dot_m1 - eta_d_dot1
    e_dot2 = eta_dot_m2 - eta_d_dot2
    e_dot3 = eta_dot_m3 - eta_d_dot3
    e_dot4 = eta_dot_m4 - eta_d_dot4
    e_dot5 = eta_dot_m5 - eta_d_dot5
    e_dot6 = t22 - eta_d_dot6
    t23 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6
    t24 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6
    t25 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6
    nu_r_dot1 = nu_r2*r + t24*t4 + t25*t6 - nu_r3*q - t2*t23
    nu_r_dot2 = nu_r3*p + t12*t25 + t14*t24 + t19*t23 - nu_r1*r
    nu_r_dot3 = nu_r1*q + t15*t24 + t16*t25 + t20*t23 - nu_r2*p
    t26 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6
    nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - eta_dot_m5*t18 - t2*t26
    t27 = eta_dot_m5*t17
    t28 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6
    nu_r_dot5 = eta_dot_m4*nu_r6 + t19*t26 + t28*t9 - t27*t7
    nu_r_dot6 = -eta_dot_m4*nu_r5 - t27*t9 - t28*t7 + cth*t26*t9
    p_m1 = 19.86*u
    p_m2 = 20.62*v
    p_m3 = 32.18*w
    p_m4 = 0.449*p
    p_m5 = 0.365*q
    p_m6 = 0.592*r
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 - 0.982
    w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 1.31588*cth*t7
    w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 1.31588*t2*t9
    w_fb6 = -Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6
    tau_fb1 = t4*w_fb1 + t6*w_fb2 - t2*w_fb3
    tau_fb2 = t12*w_fb2 + t14*w_fb1 + t19*w_fb3
    tau_fb3 = t15*w_fb1 + t16*w_fb2 + t20*w_fb3
    t29 = w_fb6 + t2*w_fb4
    tau_fb5 = t9*w_fb5 + t21*t29*t7
    tau_fb6 = -t7*w_fb5 + t21*t29*t9
    t30 = u - nu_r1
    t31 = v - nu_r2
    t32 = w - nu_r3
    t33 = p - nu_r4
    t34 = q - nu_r5
    t35 = r - nu_r6
    out = np.zeros((n, 6))
    out[:, 0] = tau_fb1 + 19.86*nu_r_dot1 + nu_r1*(141.0*np.abs(u) + 13.7) + nu_r5*p_m3 - Kd_11*t30 - Kd_12*t31 - Kd_13*t32 - Kd_14*t33 - Kd_15*t34 - Kd_16*t35 - nu_r6*p_m2
    out[:, 1] = tau_fb2 + 20.62*nu_r_dot2 + nu_r6*p_m1 - Kd_21*t30 - Kd_22*t31 - Kd_23*t32 - Kd_24*t33 - Kd_25*t34 - Kd_26*t35 - nu_r4*p_m3 + 217.0*nu_r2*np.abs(v)
    out[:, 2] = tau_fb3 + 32.18*nu_r_dot3 + nu_r3*(190.0*np.abs(w) + 33.0) + nu_r4*p_m2 - Kd_31*t30 - Kd_32*t31 - Kd_33*t32 - Kd_34*t33 - Kd_35*t34 - Kd_36*t35 - nu_r5*p_m1
    out[:, 3] = w_fb4 + 0.449*nu_r_dot4 + nu_r2*p_m3 + nu_r5*p_m6 - Kd_41*t30 - Kd_42*t31 - Kd_43*t32 - Kd_44*t33 - Kd_45*t34 - Kd_46*t35 - nu_r3*p_m2 - nu_r6*p_m5 + 1.19*nu_r4*np.abs(p)
    out[:, 4] = tau_fb5 + 0.365*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(0.47*np.abs(q) + 0.8) + nu_r6*p_m4 - Kd_51*t30 - Kd_52*t31 - Kd_53*t32 - Kd_54*t33 - Kd_55*t34 - Kd_56*t35 - nu_r1*p_m3 - nu_r4*p_m6
    out[:, 5] = tau_fb6 + 0.592*nu_r_dot6 + nu_r1*p_m2 + nu_r4*p_m5 - Kd_61*t30 - Kd_62*t31 - Kd_63*t32 - Kd_64*t33 - Kd_65*t34 - Kd_66*t35 - nu_r2*p_m1 - nu_r5*p_m4 + 1.5*nu_r6*np.abs(r)
    _check_result("tau_body", out)
    return out if batched else out[0]


def tau_inertial(eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda=None, Pi=None, Kd=None):
    """inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.

    Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC tracking law (Proposition 4, Corollary 2), corrected: body-frame force tau = J^T tau_eta.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        nu: body velocity nu in {b} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.
        eta_d: desired pose, same units and frame as eta (angles need not be wrapped); shape (6,) or with a batch axis first.
        eta_d_dot: desired velocity d eta_d/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.
        eta_d_ddot: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]; shape (6,) or with a batch axis first.
        Lambda: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Lambda"].
        Pi: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Pi"].
        Kd: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Kd"].

    Returns:
        array of shape (6,) (batch axis first for a batch); body-frame force and moment tau in {b}; N and N m.

    Cost after CSE: 252 add/sub, 284 mul, 1 div, 15 calls.
    """
    if Lambda is None:
        Lambda = DEFAULT_GAINS["Lambda"]
    if Pi is None:
        Pi = DEFAULT_GAINS["Pi"]
    if Kd is None:
        Kd = DEFAULT_GAINS["Kd"]
    point = _point(
        [(eta, 6), (nu, 6), (eta_d, 6), (eta_d_dot, 6), (eta_d_ddot, 6)],
        [Lambda, Pi, Kd],
    )
    if point is not None:
        try:
            (x, y, z, phi, theta, psi, u, v, w, p, q, r, eta_d1, eta_d2, eta_d3, eta_d4, eta_d5, eta_d6, eta_d_dot1, eta_d_dot2, eta_d_dot3, eta_d_dot4, eta_d_dot5, eta_d_dot6, eta_d_ddot1, eta_d_ddot2, eta_d_ddot3, eta_d_ddot4, eta_d_ddot5, eta_d_ddot6, Lambda_11, Lambda_12, Lambda_13, Lambda_14, Lambda_15, Lambda_16, Lambda_21, Lambda_22, Lambda_23, Lambda_24, Lambda_25, Lambda_26, Lambda_31, Lambda_32, Lambda_33, Lambda_34, Lambda_35, Lambda_36, Lambda_41, Lambda_42, Lambda_43, Lambda_44, Lambda_45, Lambda_46, Lambda_51, Lambda_52, Lambda_53, Lambda_54, Lambda_55, Lambda_56, Lambda_61, Lambda_62, Lambda_63, Lambda_64, Lambda_65, Lambda_66, Pi_11, Pi_12, Pi_13, Pi_14, Pi_15, Pi_16, Pi_21, Pi_22, Pi_23, Pi_24, Pi_25, Pi_26, Pi_31, Pi_32, Pi_33, Pi_34, Pi_35, Pi_36, Pi_41, Pi_42, Pi_43, Pi_44, Pi_45, Pi_46, Pi_51, Pi_52, Pi_53, Pi_54, Pi_55, Pi_56, Pi_61, Pi_62, Pi_63, Pi_64, Pi_65, Pi_66, Kd_11, Kd_12, Kd_13, Kd_14, Kd_15, Kd_16, Kd_21, Kd_22, Kd_23, Kd_24, Kd_25, Kd_26, Kd_31, Kd_32, Kd_33, Kd_34, Kd_35, Kd_36, Kd_41, Kd_42, Kd_43, Kd_44, Kd_45, Kd_46, Kd_51, Kd_52, Kd_53, Kd_54, Kd_55, Kd_56, Kd_61, Kd_62, Kd_63, Kd_64, Kd_65, Kd_66,) = point
            cth = math.cos(theta)
            _check_pitch_point("tau_inertial", cth)
            e1 = x - eta_d1
            e2 = y - eta_d2
            e3 = z - eta_d3
            t0 = 0.15915494309189535
            t1 = 6.283185307179586
            e4 = phi - eta_d4 - t1*_floor(t0*(phi - eta_d4 + 3.141592653589793))
            e5 = theta - eta_d5 - t1*_floor(t0*(theta - eta_d5 + 3.141592653589793))
            e6 = psi - eta_d6 - t1*_floor(t0*(psi - eta_d6 + 3.141592653589793))
            v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6
            v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6
            v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6
            v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6
            v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6
            v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6
            t2 = math.cos(psi)
            t3 = cth*u
            t4 = math.sin(phi)
            t5 = math.sin(psi)
            t6 = t4*t5
            t7 = math.sin(theta)
            t8 = math.cos(phi)
            t9 = t2*t8
            t10 = t6 + t7*t9
            t11 = t2*t4
            t12 = t11*t7 - t5*t8
            x_dot = t10*w + t12*v + t2*t3
            t13 = t9 + t6*t7
            t14 = -t11 + t5*t7*t8
            y_dot = t13*v + t14*w + t3*t5
            t15 = cth*t4
            t16 = cth*t8
            z_dot = t15*v + t16*w - t7*u
            t17 = 1.0/cth
            t18 = t17*(q*t4 + r*t8)
            phi_dot = p + t18*t7
            theta_dot = q*t8 - r*t4
            t19 = -x_dot
            e_dot1 = -eta_d_dot1 - t19
            t20 = -y_dot
            e_dot2 = -eta_d_dot2 - t20
            t21 = -z_dot
            e_dot3 = -eta_d_dot3 - t21
            e_dot4 = phi_dot - eta_d_dot4
            e_dot5 = theta_dot - eta_d_dot5
            e_dot6 = t18 - eta_d_dot6
            t22 = cth*t2
            t23 = cth*t5
            nu_r1 = t22*v_ref1 + t23*v_ref2 - t7*v_ref3
            nu_r2 = t12*v_ref1 + t13*v_ref2 + t15*v_ref3
            nu_r3 = t10*v_ref1 + t14*v_ref2 + t16*v_ref3
            t24 = t7*v_ref6
            nu_r4 = v_ref4 - t24
            nu_r5 = t15*v_ref6 + t8*v_ref5
            nu_r6 = t16*v_ref6 - t4*v_ref5
            t25 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6
            t26 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6
            t27 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6
            nu_r_dot1 = nu_r2*r + t22*t26 + t23*t27 - nu_r3*q - t25*t7
            nu_r_dot2 = nu_r3*p + t12*t26 + t13*t27 + t15*t25 - nu_r1*r
            nu_r_dot3 = nu_r1*q + t10*t26 + t14*t27 + t16*t25 - nu_r2*p
            t28 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6
            nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - t28*t7 - cth*theta_dot*v_ref6
            t29 = t24*theta_dot
            t30 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6
            nu_r_dot5 = nu_r6*phi_dot + t15*t28 + t30*t8 - t29*t4
            nu_r_dot6 = -nu_r5*phi_dot - t29*t8 - t30*t4 + cth*t28*t8
            t31 = 32.18*w
            t32 = 20.62*v
            t33 = -t19 - v_ref1
            t34 = -t20 - v_ref2
            t35 = -t21 - v_ref3
            t36 = phi_dot - v_ref4
            t37 = theta_dot - v_ref5
            t38 = t18 - v_ref6
            t39 = -Kd_11*t33 - Kd_12*t34 - Kd_13*t35 - Kd_14*t36 - Kd_15*t37 - Kd_16*t38 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
            t40 = -Kd_21*t33 - Kd_22*t34 - Kd_23*t35 - Kd_24*t36 - Kd_25*t37 - Kd_26*t38 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
            t41 = -Kd_31*t33 - Kd_32*t34 - Kd_33*t35 - Kd_34*t36 - Kd_35*t37 - Kd_36*t38 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 - 0.982
            t42 = 19.86*u
            t43 = 0.365*q
            t44 = Kd_41*t33 + Kd_42*t34 + Kd_43*t35 + Kd_44*t36 + Kd_45*t37 + Kd_46*t38 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 1.31588*cth*t4
            t45 = 0.449*p
            t46 = -Kd_51*t33 - Kd_52*t34 - Kd_53*t35 - Kd_54*t36 - Kd_55*t37 - Kd_56*t38 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 1.31588*t7*t8
            t47 = t17*(-Kd_61*t33 - Kd_62*t34 - Kd_63*t35 - Kd_64*t36 - Kd_65*t37 - Kd_66*t38 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t44*t7)
            values = [
                19.86*nu_r_dot1 + nu_r1*(141.0*abs(u) + 13.7) + nu_r5*t31 + t22*t39 + t23*t40 - nu_r6*t32 - t41*t7,
                20.62*nu_r_dot2 + nu_r6*t42 + t12*t39 + t13*t40 + t15*t41 - nu_r4*t31 + 217.0*nu_r2*abs(v),
                32.18*nu_r_dot3 + nu_r3*(190.0*abs(w) + 33.0) + nu_r4*t32 + t10*t39 + t14*t40 + t16*t41 - nu_r5*t42,
                -t44 + 0.449*nu_r_dot4 - nu_r3*t32 - nu_r6*t43 + 0.592*nu_r5*r + 1.19*nu_r4*abs(p) + 32.18*nu_r2*w,
                0.365*nu_r_dot5 + nu_r3*t42 + nu_r5*(0.47*abs(q) + 0.8) + nu_r6*t45 + t4*t47 + t46*t8 - nu_r1*t31 - 0.592*nu_r4*r,
                0.592*nu_r_dot6 + nu_r1*t32 + nu_r4*t43 + t47*t8 - nu_r2*t42 - nu_r5*t45 - t4*t46 + 1.5*nu_r6*abs(r),
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("tau_inertial", np.array(values))
            return np.array(values)
    (eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd,), n, batched = _prepare(
        "tau_inertial",
        [("eta", eta, 6), ("nu", nu, 6), ("eta_d", eta_d, 6), ("eta_d_dot", eta_d_dot, 6), ("eta_d_ddot", eta_d_ddot, 6)],
        [("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd)],
    )
    x = eta[:, 0]
    y = eta[:, 1]
    z = eta[:, 2]
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    u = nu[:, 0]
    v = nu[:, 1]
    w = nu[:, 2]
    p = nu[:, 3]
    q = nu[:, 4]
    r = nu[:, 5]
    eta_d1 = eta_d[:, 0]
    eta_d2 = eta_d[:, 1]
    eta_d3 = eta_d[:, 2]
    eta_d4 = eta_d[:, 3]
    eta_d5 = eta_d[:, 4]
    eta_d6 = eta_d[:, 5]
    eta_d_dot1 = eta_d_dot[:, 0]
    eta_d_dot2 = eta_d_dot[:, 1]
    eta_d_dot3 = eta_d_dot[:, 2]
    eta_d_dot4 = eta_d_dot[:, 3]
    eta_d_dot5 = eta_d_dot[:, 4]
    eta_d_dot6 = eta_d_dot[:, 5]
    eta_d_ddot1 = eta_d_ddot[:, 0]
    eta_d_ddot2 = eta_d_ddot[:, 1]
    eta_d_ddot3 = eta_d_ddot[:, 2]
    eta_d_ddot4 = eta_d_ddot[:, 3]
    eta_d_ddot5 = eta_d_ddot[:, 4]
    eta_d_ddot6 = eta_d_ddot[:, 5]
    Lambda_11 = Lambda[:, 0]
    Lambda_12 = Lambda[:, 1]
    Lambda_13 = Lambda[:, 2]
    Lambda_14 = Lambda[:, 3]
    Lambda_15 = Lambda[:, 4]
    Lambda_16 = Lambda[:, 5]
    Lambda_21 = Lambda[:, 6]
    Lambda_22 = Lambda[:, 7]
    Lambda_23 = Lambda[:, 8]
    Lambda_24 = Lambda[:, 9]
    Lambda_25 = Lambda[:, 10]
    Lambda_26 = Lambda[:, 11]
    Lambda_31 = Lambda[:, 12]
    Lambda_32 = Lambda[:, 13]
    Lambda_33 = Lambda[:, 14]
    Lambda_34 = Lambda[:, 15]
    Lambda_35 = Lambda[:, 16]
    Lambda_36 = Lambda[:, 17]
    Lambda_41 = Lambda[:, 18]
    Lambda_42 = Lambda[:, 19]
    Lambda_43 = Lambda[:, 20]
    Lambda_44 = Lambda[:, 21]
    Lambda_45 = Lambda[:, 22]
    Lambda_46 = Lambda[:, 23]
    Lambda_51 = Lambda[:, 24]
    Lambda_52 = Lambda[:, 25]
    Lambda_53 = Lambda[:, 26]
    Lambda_54 = Lambda[:, 27]
    Lambda_55 = Lambda[:, 28]
    Lambda_56 = Lambda[:, 29]
    Lambda_61 = Lambda[:, 30]
    Lambda_62 = Lambda[:, 31]
    Lambda_63 = Lambda[:, 32]
    Lambda_64 = Lambda[:, 33]
    Lambda_65 = Lambda[:, 34]
    Lambda_66 = Lambda[:, 35]
    Pi_11 = Pi[:, 0]
    Pi_12 = Pi[:, 1]
    Pi_13 = Pi[:, 2]
    Pi_14 = Pi[:, 3]
    Pi_15 = Pi[:, 4]
    Pi_16 = Pi[:, 5]
    Pi_21 = Pi[:, 6]
    Pi_22 = Pi[:, 7]
    Pi_23 = Pi[:, 8]
    Pi_24 = Pi[:, 9]
    Pi_25 = Pi[:, 10]
    Pi_26 = Pi[:, 11]
    Pi_31 = Pi[:, 12]
    Pi_32 = Pi[:, 13]
    Pi_33 = Pi[:, 14]
    Pi_34 = Pi[:, 15]
    Pi_35 = Pi[:, 16]
    Pi_36 = Pi[:, 17]
    Pi_41 = Pi[:, 18]
    Pi_42 = Pi[:, 19]
    Pi_43 = Pi[:, 20]
    Pi_44 = Pi[:, 21]
    Pi_45 = Pi[:, 22]
    Pi_46 = Pi[:, 23]
    Pi_51 = Pi[:, 24]
    Pi_52 = Pi[:, 25]
    Pi_53 = Pi[:, 26]
    Pi_54 = Pi[:, 27]
    Pi_55 = Pi[:, 28]
    Pi_56 = Pi[:, 29]
    Pi_61 = Pi[:, 30]
    Pi_62 = Pi[:, 31]
    Pi_63 = Pi[:, 32]
    Pi_64 = Pi[:, 33]
    Pi_65 = Pi[:, 34]
    Pi_66 = Pi[:, 35]
    Kd_11 = Kd[:, 0]
    Kd_12 = Kd[:, 1]
    Kd_13 = Kd[:, 2]
    Kd_14 = Kd[:, 3]
    Kd_15 = Kd[:, 4]
    Kd_16 = Kd[:, 5]
    Kd_21 = Kd[:, 6]
    Kd_22 = Kd[:, 7]
    Kd_23 = Kd[:, 8]
    Kd_24 = Kd[:, 9]
    Kd_25 = Kd[:, 10]
    Kd_26 = Kd[:, 11]
    Kd_31 = Kd[:, 12]
    Kd_32 = Kd[:, 13]
    Kd_33 = Kd[:, 14]
    Kd_34 = Kd[:, 15]
    Kd_35 = Kd[:, 16]
    Kd_36 = Kd[:, 17]
    Kd_41 = Kd[:, 18]
    Kd_42 = Kd[:, 19]
    Kd_43 = Kd[:, 20]
    Kd_44 = Kd[:, 21]
    Kd_45 = Kd[:, 22]
    Kd_46 = Kd[:, 23]
    Kd_51 = Kd[:, 24]
    Kd_52 = Kd[:, 25]
    Kd_53 = Kd[:, 26]
    Kd_54 = Kd[:, 27]
    Kd_55 = Kd[:, 28]
    Kd_56 = Kd[:, 29]
    Kd_61 = Kd[:, 30]
    Kd_62 = Kd[:, 31]
    Kd_63 = Kd[:, 32]
    Kd_64 = Kd[:, 33]
    Kd_65 = Kd[:, 34]
    Kd_66 = Kd[:, 35]
    cth = np.cos(theta)
    _check_pitch("tau_inertial", cth)
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = z - eta_d3
    t0 = 0.15915494309189535
    t1 = 6.283185307179586
    e4 = phi - eta_d4 - t1*np.floor(t0*(phi - eta_d4 + 3.141592653589793))
    e5 = theta - eta_d5 - t1*np.floor(t0*(theta - eta_d5 + 3.141592653589793))
    e6 = psi - eta_d6 - t1*np.floor(t0*(psi - eta_d6 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6
    v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6
    v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6
    v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6
    t2 = np.cos(psi)
    t3 = cth*u
    t4 = np.sin(phi)
    t5 = np.sin(psi)
    t6 = t4*t5
    t7 = np.sin(theta)
    t8 = np.cos(phi)
    t9 = t2*t8
    t10 = t6 + t7*t9
    t11 = t2*t4
    t12 = t11*t7 - t5*t8
    x_dot = t10*w + t12*v + t2*t3
    t13 = t9 + t6*t7
    t14 = -t11 + t5*t7*t8
    y_dot = t13*v + t14*w + t3*t5
    t15 = cth*t4
    t16 = cth*t8
    z_dot = t15*v + t16*w - t7*u
    t17 = 1.0/cth
    t18 = t17*(q*t4 + r*t8)
    phi_dot = p + t18*t7
    theta_dot = q*t8 - r*t4
    t19 = -x_dot
    e_dot1 = -eta_d_dot1 - t19
    t20 = -y_dot
    e_dot2 = -eta_d_dot2 - t20
    t21 = -z_dot
    e_dot3 = -eta_d_dot3 - t21
    e_dot4 = phi_dot - eta_d_dot4
    e_dot5 = theta_dot - eta_d_dot5
    e_dot6 = t18 - eta_d_dot6
    t22 = cth*t2
    t23 = cth*t5
    nu_r1 = t22*v_ref1 + t23*v_ref2 - t7*v_ref3
    nu_r2 = t12*v_ref1 + t13*v_ref2 + t15*v_ref3
    nu_r3 = t10*v_ref1 + t14*v_ref2 + t16*v_ref3
    t24 = t7*v_ref6
    nu_r4 = v_ref4 - t24
    nu_r5 = t15*v_ref6 + t8*v_ref5
    nu_r6 = t16*v_ref6 - t4*v_ref5
    t25 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6
    t26 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6
    t27 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6
    nu_r_dot1 = nu_r2*r + t22*t26 + t23*t27 - nu_r3*q - t25*t7
    nu_r_dot2 = nu_r3*p + t12*t26 + t13*t27 + t15*t25 - nu_r1*r
    nu_r_dot3 = nu_r1*q + t10*t26 + t14*t27 + t16*t25 - nu_r2*p
    t28 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6
    nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - t28*t7 - cth*theta_dot*v_ref6
    t29 = t24*theta_dot
    t30 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6
    nu_r_dot5 = nu_r6*phi_dot + t15*t28 + t30*t8 - t29*t4
    nu_r_dot6 = -nu_r5*phi_dot - t29*t8 - t30*t4 + cth*t28*t8
    t31 = 32.18*w
    t32 = 20.62*v
    t33 = -t19 - v_ref1
    t34 = -t20 - v_ref2
    t35 = -t21 - v_ref3
    t36 = phi_dot - v_ref4
    t37 = theta_dot - v_ref5
    t38 = t18 - v_ref6
    t39 = -Kd_11*t33 - Kd_12*t34 - Kd_13*t35 - Kd_14*t36 - Kd_15*t37 - Kd_16*t38 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
    t40 = -Kd_21*t33 - Kd_22*t34 - Kd_23*t35 - Kd_24*t36 - Kd_25*t37 - Kd_26*t38 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
    t41 = -Kd_31*t33 - Kd_32*t34 - Kd_33*t35 - Kd_34*t36 - Kd_35*t37 - Kd_36*t38 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 - 0.982
    t42 = 19.86*u
    t43 = 0.365*q
    t44 = Kd_41*t33 + Kd_42*t34 + Kd_43*t35 + Kd_44*t36 + Kd_45*t37 + Kd_46*t38 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 1.31588*cth*t4
    t45 = 0.449*p
    t46 = -Kd_51*t33 - Kd_52*t34 - Kd_53*t35 - Kd_54*t36 - Kd_55*t37 - Kd_56*t38 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 1.31588*t7*t8
    t47 = t17*(-Kd_61*t33 - Kd_62*t34 - Kd_63*t35 - Kd_64*t36 - Kd_65*t37 - Kd_66*t38 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t44*t7)
    out = np.zeros((n, 6))
    out[:, 0] = 19.86*nu_r_dot1 + nu_r1*(141.0*np.abs(u) + 13.7) + nu_r5*t31 + t22*t39 + t23*t40 - nu_r6*t32 - t41*t7
    out[:, 1] = 20.62*nu_r_dot2 + nu_r6*t42 + t12*t39 + t13*t40 + t15*t41 - nu_r4*t31 + 217.0*nu_r2*np.abs(v)
    out[:, 2] = 32.18*nu_r_dot3 + nu_r3*(190.0*np.abs(w) + 33.0) + nu_r4*t32 + t10*t39 + t14*t40 + t16*t41 - nu_r5*t42
    out[:, 3] = -t44 + 0.449*nu_r_dot4 - nu_r3*t32 - nu_r6*t43 + 0.592*nu_r5*r + 1.19*nu_r4*np.abs(p) + 32.18*nu_r2*w
    out[:, 4] = 0.365*nu_r_dot5 + nu_r3*t42 + nu_r5*(0.47*np.abs(q) + 0.8) + nu_r6*t45 + t4*t47 + t46*t8 - nu_r1*t31 - 0.592*nu_r4*r
    out[:, 5] = 0.592*nu_r_dot6 + nu_r1*t32 + nu_r4*t43 + t47*t8 - nu_r2*t42 - nu_r5*t45 - t4*t46 + 1.5*nu_r6*np.abs(r)
    _check_result("tau_inertial", out)
    return out if batched else out[0]


def tau_body_integral(eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda=None, Pi=None, Kd=None, Ki=None):
    """body-frame tracking law with integral action, tau = tau_body - J^T Ki z, and the integrator rate (docs/integral-action.md).

    Paper: eq:controlaw1. Body-frame v-dPBC law with integral action (extends eq. controlaw1): [tau; z_dot].

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        nu: body velocity nu in {b} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.
        eta_d: desired pose, same units and frame as eta (angles need not be wrapped); shape (6,) or with a batch axis first.
        eta_d_dot: desired velocity d eta_d/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.
        eta_d_ddot: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]; shape (6,) or with a batch axis first.
        z: integrator state z in {n} [m x3, rad x3], owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md); shape (6,) or with a batch axis first.
        Lambda: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Lambda"].
        Pi: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Pi"].
        Kd: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Kd"].
        Ki: integral gain Ki (symmetric positive definite); Ki z is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Ki"].

    Returns:
        (tau, z_dot), each an array of shape (6,) (batch axis first for a batch):
        tau: body-frame force and moment tau in {b}; N and N m.
        z_dot: integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s.

    Cost after CSE: 308 add/sub, 343 mul, 1 div, 15 calls.
    """
    if Lambda is None:
        Lambda = DEFAULT_GAINS["Lambda"]
    if Pi is None:
        Pi = DEFAULT_GAINS["Pi"]
    if Kd is None:
        Kd = DEFAULT_GAINS["Kd"]
    if Ki is None:
        Ki = DEFAULT_GAINS["Ki"]
    point = _point(
        [(eta, 6), (nu, 6), (eta_d, 6), (eta_d_dot, 6), (eta_d_ddot, 6), (z, 6)],
        [Lambda, Pi, Kd, Ki],
    )
    if point is not None:
        try:
            (x, y, z_, phi, theta, psi, u, v, w, p, q, r, eta_d1, eta_d2, eta_d3, eta_d4, eta_d5, eta_d6, eta_d_dot1, eta_d_dot2, eta_d_dot3, eta_d_dot4, eta_d_dot5, eta_d_dot6, eta_d_ddot1, eta_d_ddot2, eta_d_ddot3, eta_d_ddot4, eta_d_ddot5, eta_d_ddot6, z1, z2, z3, z4, z5, z6, Lambda_11, Lambda_12, Lambda_13, Lambda_14, Lambda_15, Lambda_16, Lambda_21, Lambda_22, Lambda_23, Lambda_24, Lambda_25, Lambda_26, Lambda_31, Lambda_32, Lambda_33, Lambda_34, Lambda_35, Lambda_36, Lambda_41, Lambda_42, Lambda_43, Lambda_44, Lambda_45, Lambda_46, Lambda_51, Lambda_52, Lambda_53, Lambda_54, Lambda_55, Lambda_56, Lambda_61, Lambda_62, Lambda_63, Lambda_64, Lambda_65, Lambda_66, Pi_11, Pi_12, Pi_13, Pi_14, Pi_15, Pi_16, Pi_21, Pi_22, Pi_23, Pi_24, Pi_25, Pi_26, Pi_31, Pi_32, Pi_33, Pi_34, Pi_35, Pi_36, Pi_41, Pi_42, Pi_43, Pi_44, Pi_45, Pi_46, Pi_51, Pi_52, Pi_53, Pi_54, Pi_55, Pi_56, Pi_61, Pi_62, Pi_63, Pi_64, Pi_65, Pi_66, Kd_11, Kd_12, Kd_13, Kd_14, Kd_15, Kd_16, Kd_21, Kd_22, Kd_23, Kd_24, Kd_25, Kd_26, Kd_31, Kd_32, Kd_33, Kd_34, Kd_35, Kd_36, Kd_41, Kd_42, Kd_43, Kd_44, Kd_45, Kd_46, Kd_51, Kd_52, Kd_53, Kd_54, Kd_55, Kd_56, Kd_61, Kd_62, Kd_63, Kd_64, Kd_65, Kd_66, Ki_11, Ki_12, Ki_13, Ki_14, Ki_15, Ki_16, Ki_21, Ki_22, Ki_23, Ki_24, Ki_25, Ki_26, Ki_31, Ki_32, Ki_33, Ki_34, Ki_35, Ki_36, Ki_41, Ki_42, Ki_43, Ki_44, Ki_45, Ki_46, Ki_51, Ki_52, Ki_53, Ki_54, Ki_55, Ki_56, Ki_61, Ki_62, Ki_63, Ki_64, Ki_65, Ki_66,) = point
            cth = math.cos(theta)
            _check_pitch_point("tau_body_integral", cth)
            e1 = x - eta_d1
            e2 = y - eta_d2
            e3 = z_ - eta_d3
            t0 = 0.15915494309189535
            t1 = 6.283185307179586
            e4 = phi - eta_d4 - t1*_floor(t0*(phi - eta_d4 + 3.141592653589793))
            e5 = theta - eta_d5 - t1*_floor(t0*(theta - eta_d5 + 3.141592653589793))
            e6 = psi - eta_d6 - t1*_floor(t0*(psi - eta_d6 + 3.141592653589793))
            v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6
            v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6
            v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6
            v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6
            v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6
            v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6
            t2 = math.sin(theta)
            t3 = math.cos(psi)
            t4 = cth*t3
            t5 = math.sin(psi)
            t6 = cth*t5
            nu_r1 = t4*v_ref1 + t6*v_ref2 - t2*v_ref3
            t7 = math.sin(phi)
            t8 = cth*v_ref3
            t9 = math.cos(phi)
            t10 = t3*t9
            t11 = t5*t7
            t12 = t10 + t11*t2
            t13 = t3*t7
            t14 = t13*t2 - t5*t9
            nu_r2 = t12*v_ref2 + t14*v_ref1 + t7*t8
            t15 = t11 + t10*t2
            t16 = -t13 + t2*t5*t9
            nu_r3 = t15*v_ref1 + t16*v_ref2 + t8*t9
            t17 = t2*v_ref6
            nu_r4 = v_ref4 - t17
            t18 = cth*v_ref6
            nu_r5 = t18*t7 + t9*v_ref5
            nu_r6 = t18*t9 - t7*v_ref5
            t19 = t14*v + t15*w + t4*u
            t20 = t12*v + t16*w + t6*u
            t21 = cth*t7
            t22 = cth*t9
            t23 = t21*v + t22*w - t2*u
            t24 = 1.0/cth
            t25 = q*t7
            t26 = r*t9
            t27 = t24*(t25 + t26)
            eta_dot_m4 = p + t2*t27
            t28 = r*t7
            eta_dot_m5 = -t28 + q*t9
            e_dot1 = t19 - eta_d_dot1
            e_dot2 = t20 - eta_d_dot2
            e_dot3 = t23 - eta_d_dot3
            e_dot4 = eta_dot_m4 - eta_d_dot4
            e_dot5 = eta_dot_m5 - eta_d_dot5
            e_dot6 = t27 - eta_d_dot6
            t29 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6
            t30 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6
            t31 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6
            nu_r_dot1 = nu_r2*r + t30*t4 + t31*t6 - nu_r3*q - t2*t29
            nu_r_dot2 = nu_r3*p + t12*t31 + t14*t30 + t21*t29 - nu_r1*r
            nu_r_dot3 = nu_r1*q + t15*t30 + t16*t31 + t22*t29 - nu_r2*p
            t32 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6
            nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - eta_dot_m5*t18 - t2*t32
            t33 = eta_dot_m5*t17
            t34 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6
            nu_r_dot5 = eta_dot_m4*nu_r6 + t21*t32 + t34*t9 - t33*t7
            nu_r_dot6 = -eta_dot_m4*nu_r5 - t33*t9 - t34*t7 + cth*t32*t9
            p_m1 = 19.86*u
            p_m2 = 20.62*v
            p_m3 = 32.18*w
            p_m4 = 0.449*p
            p_m5 = 0.365*q
            p_m6 = 0.592*r
            w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
            w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
            w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 - 0.982
            w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 1.31588*cth*t7
            w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 1.31588*t2*t9
            w_fb6 = -Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6
            tau_fb1 = t4*w_fb1 + t6*w_fb2 - t2*w_fb3
            tau_fb2 = t12*w_fb2 + t14*w_fb1 + t21*w_fb3
            tau_fb3 = t15*w_fb1 + t16*w_fb2 + t22*w_fb3
            t35 = w_fb6 + t2*w_fb4
            tau_fb5 = t9*w_fb5 + t24*t35*t7
            tau_fb6 = -t7*w_fb5 + t24*t35*t9
            t36 = u - nu_r1
            t37 = v - nu_r2
            t38 = w - nu_r3
            t39 = p - nu_r4
            t40 = q - nu_r5
            t41 = r - nu_r6
            t42 = Ki_31*z1 + Ki_32*z2 + Ki_33*z3 + Ki_34*z4 + Ki_35*z5 + Ki_36*z6
            t43 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3 + Ki_14*z4 + Ki_15*z5 + Ki_16*z6
            t44 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3 + Ki_24*z4 + Ki_25*z5 + Ki_26*z6
            t45 = Ki_41*z1 + Ki_42*z2 + Ki_43*z3 + Ki_44*z4 + Ki_45*z5 + Ki_46*z6
            t46 = Ki_51*z1 + Ki_52*z2 + Ki_53*z3 + Ki_54*z4 + Ki_55*z5 + Ki_56*z6
            t47 = t24*(Ki_61*z1 + Ki_62*z2 + Ki_63*z3 + Ki_64*z4 + Ki_65*z5 + Ki_66*z6)
            t48 = t24*t45
            t49 = t24*t25
            t50 = t24*t26
            values = [
                tau_fb1 + 19.86*nu_r_dot1 + nu_r1*(141.0*abs(u) + 13.7) + nu_r5*p_m3 + t2*t42 - Kd_11*t36 - Kd_12*t37 - Kd_13*t38 - Kd_14*t39 - Kd_15*t40 - Kd_16*t41 - nu_r6*p_m2 - t4*t43 - t44*t6,
                tau_fb2 + 20.62*nu_r_dot2 + nu_r6*p_m1 - Kd_21*t36 - Kd_22*t37 - Kd_23*t38 - Kd_24*t39 - Kd_25*t40 - Kd_26*t41 - nu_r4*p_m3 - t12*t44 - t14*t43 - t21*t42 + 217.0*nu_r2*abs(v),
                tau_fb3 + 32.18*nu_r_dot3 + nu_r3*(190.0*abs(w) + 33.0) + nu_r4*p_m2 - Kd_31*t36 - Kd_32*t37 - Kd_33*t38 - Kd_34*t39 - Kd_35*t40 - Kd_36*t41 - nu_r5*p_m1 - t15*t43 - t16*t44 - t22*t42,
                w_fb4 - t45 + 0.449*nu_r_dot4 + nu_r2*p_m3 + nu_r5*p_m6 - Kd_41*t36 - Kd_42*t37 - Kd_43*t38 - Kd_44*t39 - Kd_45*t40 - Kd_46*t41 - nu_r3*p_m2 - nu_r6*p_m5 + 1.19*nu_r4*abs(p),
                tau_fb5 + 0.365*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(0.47*abs(q) + 0.8) + nu_r6*p_m4 - Kd_51*t36 - Kd_52*t37 - Kd_53*t38 - Kd_54*t39 - Kd_55*t40 - Kd_56*t41 - nu_r1*p_m3 - nu_r4*p_m6 - t46*t9 - t47*t7 - t2*t48*t7,
                tau_fb6 + 0.592*nu_r_dot6 + nu_r1*p_m2 + nu_r4*p_m5 + t46*t7 - Kd_61*t36 - Kd_62*t37 - Kd_63*t38 - Kd_64*t39 - Kd_65*t40 - Kd_66*t41 - nu_r2*p_m1 - nu_r5*p_m4 - t47*t9 + 1.5*nu_r6*abs(r) - t2*t48*t9,
                t19 - v_ref1,
                t20 - v_ref2,
                t23 - v_ref3,
                p - v_ref4 + t2*t49 + t2*t50,
                -t28 - v_ref5 + q*t9,
                t49 + t50 - v_ref6,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("tau_body_integral", np.array(values))
            return (np.array(values[0:6]), np.array(values[6:12]))
    (eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda, Pi, Kd, Ki,), n, batched = _prepare(
        "tau_body_integral",
        [("eta", eta, 6), ("nu", nu, 6), ("eta_d", eta_d, 6), ("eta_d_dot", eta_d_dot, 6), ("eta_d_ddot", eta_d_ddot, 6), ("z", z, 6)],
        [("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd), ("Ki", Ki)],
    )
    x = eta[:, 0]
    y = eta[:, 1]
    z_ = eta[:, 2]
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    u = nu[:, 0]
    v = nu[:, 1]
    w = nu[:, 2]
    p = nu[:, 3]
    q = nu[:, 4]
    r = nu[:, 5]
    eta_d1 = eta_d[:, 0]
    eta_d2 = eta_d[:, 1]
    eta_d3 = eta_d[:, 2]
    eta_d4 = eta_d[:, 3]
    eta_d5 = eta_d[:, 4]
    eta_d6 = eta_d[:, 5]
    eta_d_dot1 = eta_d_dot[:, 0]
    eta_d_dot2 = eta_d_dot[:, 1]
    eta_d_dot3 = eta_d_dot[:, 2]
    eta_d_dot4 = eta_d_dot[:, 3]
    eta_d_dot5 = eta_d_dot[:, 4]
    eta_d_dot6 = eta_d_dot[:, 5]
    eta_d_ddot1 = eta_d_ddot[:, 0]
    eta_d_ddot2 = eta_d_ddot[:, 1]
    eta_d_ddot3 = eta_d_ddot[:, 2]
    eta_d_ddot4 = eta_d_ddot[:, 3]
    eta_d_ddot5 = eta_d_ddot[:, 4]
    eta_d_ddot6 = eta_d_ddot[:, 5]
    z1 = z[:, 0]
    z2 = z[:, 1]
    z3 = z[:, 2]
    z4 = z[:, 3]
    z5 = z[:, 4]
    z6 = z[:, 5]
    Lambda_11 = Lambda[:, 0]
    Lambda_12 = Lambda[:, 1]
    Lambda_13 = Lambda[:, 2]
    Lambda_14 = Lambda[:, 3]
    Lambda_15 = Lambda[:, 4]
    Lambda_16 = Lambda[:, 5]
    Lambda_21 = Lambda[:, 6]
    Lambda_22 = Lambda[:, 7]
    Lambda_23 = Lambda[:, 8]
    Lambda_24 = Lambda[:, 9]
    Lambda_25 = Lambda[:, 10]
    Lambda_26 = Lambda[:, 11]
    Lambda_31 = Lambda[:, 12]
    Lambda_32 = Lambda[:, 13]
    Lambda_33 = Lambda[:, 14]
    Lambda_34 = Lambda[:, 15]
    Lambda_35 = Lambda[:, 16]
    Lambda_36 = Lambda[:, 17]
    Lambda_41 = Lambda[:, 18]
    Lambda_42 = Lambda[:, 19]
    Lambda_43 = Lambda[:, 20]
    Lambda_44 = Lambda[:, 21]
    Lambda_45 = Lambda[:, 22]
    Lambda_46 = Lambda[:, 23]
    Lambda_51 = Lambda[:, 24]
    Lambda_52 = Lambda[:, 25]
    Lambda_53 = Lambda[:, 26]
    Lambda_54 = Lambda[:, 27]
    Lambda_55 = Lambda[:, 28]
    Lambda_56 = Lambda[:, 29]
    Lambda_61 = Lambda[:, 30]
    Lambda_62 = Lambda[:, 31]
    Lambda_63 = Lambda[:, 32]
    Lambda_64 = Lambda[:, 33]
    Lambda_65 = Lambda[:, 34]
    Lambda_66 = Lambda[:, 35]
    Pi_11 = Pi[:, 0]
    Pi_12 = Pi[:, 1]
    Pi_13 = Pi[:, 2]
    Pi_14 = Pi[:, 3]
    Pi_15 = Pi[:, 4]
    Pi_16 = Pi[:, 5]
    Pi_21 = Pi[:, 6]
    Pi_22 = Pi[:, 7]
    Pi_23 = Pi[:, 8]
    Pi_24 = Pi[:, 9]
    Pi_25 = Pi[:, 10]
    Pi_26 = Pi[:, 11]
    Pi_31 = Pi[:, 12]
    Pi_32 = Pi[:, 13]
    Pi_33 = Pi[:, 14]
    Pi_34 = Pi[:, 15]
    Pi_35 = Pi[:, 16]
    Pi_36 = Pi[:, 17]
    Pi_41 = Pi[:, 18]
    Pi_42 = Pi[:, 19]
    Pi_43 = Pi[:, 20]
    Pi_44 = Pi[:, 21]
    Pi_45 = Pi[:, 22]
    Pi_46 = Pi[:, 23]
    Pi_51 = Pi[:, 24]
    Pi_52 = Pi[:, 25]
    Pi_53 = Pi[:, 26]
    Pi_54 = Pi[:, 27]
    Pi_55 = Pi[:, 28]
    Pi_56 = Pi[:, 29]
    Pi_61 = Pi[:, 30]
    Pi_62 = Pi[:, 31]
    Pi_63 = Pi[:, 32]
    Pi_64 = Pi[:, 33]
    Pi_65 = Pi[:, 34]
    Pi_66 = Pi[:, 35]
    Kd_11 = Kd[:, 0]
    Kd_12 = Kd[:, 1]
    Kd_13 = Kd[:, 2]
    Kd_14 = Kd[:, 3]
    Kd_15 = Kd[:, 4]
    Kd_16 = Kd[:, 5]
    Kd_21 = Kd[:, 6]
    Kd_22 = Kd[:, 7]
    Kd_23 = Kd[:, 8]
    Kd_24 = Kd[:, 9]
    Kd_25 = Kd[:, 10]
    Kd_26 = Kd[:, 11]
    Kd_31 = Kd[:, 12]
    Kd_32 = Kd[:, 13]
    Kd_33 = Kd[:, 14]
    Kd_34 = Kd[:, 15]
    Kd_35 = Kd[:, 16]
    Kd_36 = Kd[:, 17]
    Kd_41 = Kd[:, 18]
    Kd_42 = Kd[:, 19]
    Kd_43 = Kd[:, 20]
    Kd_44 = Kd[:, 21]
    Kd_45 = Kd[:, 22]
    Kd_46 = Kd[:, 23]
    Kd_51 = Kd[:, 24]
    Kd_52 = Kd[:, 25]
    Kd_53 = Kd[:, 26]
    Kd_54 = Kd[:, 27]
    Kd_55 = Kd[:, 28]
    Kd_56 = Kd[:, 29]
    Kd_61 = Kd[:, 30]
    Kd_62 = Kd[:, 31]
    Kd_63 = Kd[:, 32]
    Kd_64 = Kd[:, 33]
    Kd_65 = Kd[:, 34]
    Kd_66 = Kd[:, 35]
    Ki_11 = Ki[:, 0]
    Ki_12 = Ki[:, 1]
    Ki_13 = Ki[:, 2]
    Ki_14 = Ki[:, 3]
    Ki_15 = Ki[:, 4]
    Ki_16 = Ki[:, 5]
    Ki_21 = Ki[:, 6]
    Ki_22 = Ki[:, 7]
    Ki_23 = Ki[:, 8]
    Ki_24 = Ki[:, 9]
    Ki_25 = Ki[:, 10]
    Ki_26 = Ki[:, 11]
    Ki_31 = Ki[:, 12]
    Ki_32 = Ki[:, 13]
    Ki_33 = Ki[:, 14]
    Ki_34 = Ki[:, 15]
    Ki_35 = Ki[:, 16]
    Ki_36 = Ki[:, 17]
    Ki_41 = Ki[:, 18]
    Ki_42 = Ki[:, 19]
    Ki_43 = Ki[:, 20]
    Ki_44 = Ki[:, 21]
    Ki_45 = Ki[:, 22]
    Ki_46 = Ki[:, 23]
    Ki_51 = Ki[:, 24]
    Ki_52 = Ki[:, 25]
    Ki_53 = Ki[:, 26]
    Ki_54 = Ki[:, 27]
    Ki_55 = Ki[:, 28]
    Ki_56 = Ki[:, 29]
    Ki_61 = Ki[:, 30]
    Ki_62 = Ki[:, 31]
    Ki_63 = Ki[:, 32]
    Ki_64 = Ki[:, 33]
    Ki_65 = Ki[:, 34]
    Ki_66 = Ki[:, 35]
    cth = np.cos(theta)
    _check_pitch("tau_body_integral", cth)
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = z_ - eta_d3
    t0 = 0.15915494309189535
    t1 = 6.283185307179586
    e4 = phi - eta_d4 - t1*np.floor(t0*(phi - eta_d4 + 3.141592653589793))
    e5 = theta - eta_d5 - t1*np.floor(t0*(theta - eta_d5 + 3.141592653589793))
    e6 = psi - eta_d6 - t1*np.floor(t0*(psi - eta_d6 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6
    v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6
    v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6
    v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6
    t2 = np.sin(theta)
    t3 = np.cos(psi)
    t4 = cth*t3
    t5 = np.sin(psi)
    t6 = cth*t5
    nu_r1 = t4*v_ref1 + t6*v_ref2 - t2*v_ref3
    t7 = np.sin(phi)
    t8 = cth*v_ref3
    t9 = np.cos(phi)
    t10 = t3*t9
    t11 = t5*t7
    t12 = t10 + t11*t2
    t13 = t3*t7
    t14 = t13*t2 - t5*t9
    nu_r2 = t12*v_ref2 + t14*v_ref1 + t7*t8
    t15 = t11 + t10*t2
    t16 = -t13 + t2*t5*t9
    nu_r3 = t15*v_ref1 + t16*v_ref2 + t8*t9
    t17 = t2*v_ref6
    nu_r4 = v_ref4 - t17
    t18 = cth*v_ref6
    nu_r5 = t18*t7 + t9*v_ref5
    nu_r6 = t18*t9 - t7*v_ref5
    t19 = t14*v + t15*w + t4*u
    t20 = t12*v + t16*w + t6*u
    t21 = cth*t7
    t22 = cth*t9
    t23 = t21*v + t22*w - t2*u
    t24 = 1.0/cth
    t25 = q*t7
    t26 = r*t9
    t27 = t24*(t25 + t26)
    eta_dot_m4 = p + t2*t27
    t28 = r*t7
    eta_dot_m5 = -t28 + q*t9
    e_dot1 = t19 - eta_d_dot1
    e_dot2 = t20 - eta_d_dot2
    e_dot3 = t23 - eta_d_dot3
    e_dot4 = eta_dot_m4 - eta_d_dot4
    e_dot5 = eta_dot_m5 - eta_d_dot5
    e_dot6 = t27 - eta_d_dot6
    t29 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6
    t30 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6
    t31 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6
    nu_r_dot1 = nu_r2*r + t30*t4 + t31*t6 - nu_r3*q - t2*t29
    nu_r_dot2 = nu_r3*p + t12*t31 + t14*t30 + t21*t29 - nu_r1*r
    nu_r_dot3 = nu_r1*q + t15*t30 + t16*t31 + t22*t29 - nu_r2*p
    t32 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6
    nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - eta_dot_m5*t18 - t2*t32
    t33 = eta_dot_m5*t17
    t34 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6
    nu_r_dot5 = eta_dot_m4*nu_r6 + t21*t32 + t34*t9 - t33*t7
    nu_r_dot6 = -eta_dot_m4*nu_r5 - t33*t9 - t34*t7 + cth*t32*t9
    p_m1 = 19.86*u
    p_m2 = 20.62*v
    p_m3 = 32.18*w
    p_m4 = 0.449*p
    p_m5 = 0.365*q
    p_m6 = 0.592*r
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 - 0.982
    w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 1.31588*cth*t7
    w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 1.31588*t2*t9
    w_fb6 = -Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6
    tau_fb1 = t4*w_fb1 + t6*w_fb2 - t2*w_fb3
    tau_fb2 = t12*w_fb2 + t14*w_fb1 + t21*w_fb3
    tau_fb3 = t15*w_fb1 + t16*w_fb2 + t22*w_fb3
    t35 = w_fb6 + t2*w_fb4
    tau_fb5 = t9*w_fb5 + t24*t35*t7
    tau_fb6 = -t7*w_fb5 + t24*t35*t9
    t36 = u - nu_r1
    t37 = v - nu_r2
    t38 = w - nu_r3
    t39 = p - nu_r4
    t40 = q - nu_r5
    t41 = r - nu_r6
    t42 = Ki_31*z1 + Ki_32*z2 + Ki_33*z3 + Ki_34*z4 + Ki_35*z5 + Ki_36*z6
    t43 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3 + Ki_14*z4 + Ki_15*z5 + Ki_16*z6
    t44 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3 + Ki_24*z4 + Ki_25*z5 + Ki_26*z6
    t45 = Ki_41*z1 + Ki_42*z2 + Ki_43*z3 + Ki_44*z4 + Ki_45*z5 + Ki_46*z6
    t46 = Ki_51*z1 + Ki_52*z2 + Ki_53*z3 + Ki_54*z4 + Ki_55*z5 + Ki_56*z6
    t47 = t24*(Ki_61*z1 + Ki_62*z2 + Ki_63*z3 + Ki_64*z4 + Ki_65*z5 + Ki_66*z6)
    t48 = t24*t45
    t49 = t24*t25
    t50 = t24*t26
    out = np.zeros((2, n, 6))
    out[0, :, 0] = tau_fb1 + 19.86*nu_r_dot1 + nu_r1*(141.0*np.abs(u) + 13.7) + nu_r5*p_m3 + t2*t42 - Kd_11*t36 - Kd_12*t37 - Kd_13*t38 - Kd_14*t39 - Kd_15*t40 - Kd_16*t41 - nu_r6*p_m2 - t4*t43 - t44*t6
    out[0, :, 1] = tau_fb2 + 20.62*nu_r_dot2 + nu_r6*p_m1 - Kd_21*t36 - Kd_22*t37 - Kd_23*t38 - Kd_24*t39 - Kd_25*t40 - Kd_26*t41 - nu_r4*p_m3 - t12*t44 - t14*t43 - t21*t42 + 217.0*nu_r2*np.abs(v)
    out[0, :, 2] = tau_fb3 + 32.18*nu_r_dot3 + nu_r3*(190.0*np.abs(w) + 33.0) + nu_r4*p_m2 - Kd_31*t36 - Kd_32*t37 - Kd_33*t38 - Kd_34*t39 - Kd_35*t40 - Kd_36*t41 - nu_r5*p_m1 - t15*t43 - t16*t44 - t22*t42
    out[0, :, 3] = w_fb4 - t45 + 0.449*nu_r_dot4 + nu_r2*p_m3 + nu_r5*p_m6 - Kd_41*t36 - Kd_42*t37 - Kd_43*t38 - Kd_44*t39 - Kd_45*t40 - Kd_46*t41 - nu_r3*p_m2 - nu_r6*p_m5 + 1.19*nu_r4*np.abs(p)
    out[0, :, 4] = tau_fb5 + 0.365*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(0.47*np.abs(q) + 0.8) + nu_r6*p_m4 - Kd_51*t36 - Kd_52*t37 - Kd_53*t38 - Kd_54*t39 - Kd_55*t40 - Kd_56*t41 - nu_r1*p_m3 - nu_r4*p_m6 - t46*t9 - t47*t7 - t2*t48*t7
    out[0, :, 5] = tau_fb6 + 0.592*nu_r_dot6 + nu_r1*p_m2 + nu_r4*p_m5 + t46*t7 - Kd_61*t36 - Kd_62*t37 - Kd_63*t38 - Kd_64*t39 - Kd_65*t40 - Kd_66*t41 - nu_r2*p_m1 - nu_r5*p_m4 - t47*t9 + 1.5*nu_r6*np.abs(r) - t2*t48*t9
    out[1, :, 0] = t19 - v_ref1
    out[1, :, 1] = t20 - v_ref2
    out[1, :, 2] = t23 - v_ref3
    out[1, :, 3] = p - v_ref4 + t2*t49 + t2*t50
    out[1, :, 4] = -t28 - v_ref5 + q*t9
    out[1, :, 5] = t49 + t50 - v_ref6
    _check_result("tau_body_integral", out)
    return (out[0], out[1]) if batched else (out[0, 0], out[1, 0])


def tau_inertial_integral(eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda=None, Pi=None, Kd=None, Ki=None):
    """inertial-frame tracking law with integral action, tau = J^T (tau_eta - Ki z), and the integrator rate (docs/integral-action.md).

    Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC law with integral action (extends eq. controlaw1-inertial): [tau; z_dot].

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.
        nu: body velocity nu in {b} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.
        eta_d: desired pose, same units and frame as eta (angles need not be wrapped); shape (6,) or with a batch axis first.
        eta_d_dot: desired velocity d eta_d/dt in {n} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.
        eta_d_ddot: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]; shape (6,) or with a batch axis first.
        z: integrator state z in {n} [m x3, rad x3], owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md); shape (6,) or with a batch axis first.
        Lambda: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Lambda"].
        Pi: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Pi"].
        Kd: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Kd"].
        Ki: integral gain Ki (symmetric positive definite); Ki z is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (6, 6) or with a batch axis first; None: DEFAULT_GAINS["Ki"].

    Returns:
        (tau, z_dot), each an array of shape (6,) (batch axis first for a batch):
        tau: body-frame force and moment tau in {b}; N and N m.
        z_dot: integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s.

    Cost after CSE: 308 add/sub, 344 mul, 1 div, 15 calls.
    """
    if Lambda is None:
        Lambda = DEFAULT_GAINS["Lambda"]
    if Pi is None:
        Pi = DEFAULT_GAINS["Pi"]
    if Kd is None:
        Kd = DEFAULT_GAINS["Kd"]
    if Ki is None:
        Ki = DEFAULT_GAINS["Ki"]
    point = _point(
        [(eta, 6), (nu, 6), (eta_d, 6), (eta_d_dot, 6), (eta_d_ddot, 6), (z, 6)],
        [Lambda, Pi, Kd, Ki],
    )
    if point is not None:
        try:
            (x, y, z_, phi, theta, psi, u, v, w, p, q, r, eta_d1, eta_d2, eta_d3, eta_d4, eta_d5, eta_d6, eta_d_dot1, eta_d_dot2, eta_d_dot3, eta_d_dot4, eta_d_dot5, eta_d_dot6, eta_d_ddot1, eta_d_ddot2, eta_d_ddot3, eta_d_ddot4, eta_d_ddot5, eta_d_ddot6, z1, z2, z3, z4, z5, z6, Lambda_11, Lambda_12, Lambda_13, Lambda_14, Lambda_15, Lambda_16, Lambda_21, Lambda_22, Lambda_23, Lambda_24, Lambda_25, Lambda_26, Lambda_31, Lambda_32, Lambda_33, Lambda_34, Lambda_35, Lambda_36, Lambda_41, Lambda_42, Lambda_43, Lambda_44, Lambda_45, Lambda_46, Lambda_51, Lambda_52, Lambda_53, Lambda_54, Lambda_55, Lambda_56, Lambda_61, Lambda_62, Lambda_63, Lambda_64, Lambda_65, Lambda_66, Pi_11, Pi_12, Pi_13, Pi_14, Pi_15, Pi_16, Pi_21, Pi_22, Pi_23, Pi_24, Pi_25, Pi_26, Pi_31, Pi_32, Pi_33, Pi_34, Pi_35, Pi_36, Pi_41, Pi_42, Pi_43, Pi_44, Pi_45, Pi_46, Pi_51, Pi_52, Pi_53, Pi_54, Pi_55, Pi_56, Pi_61, Pi_62, Pi_63, Pi_64, Pi_65, Pi_66, Kd_11, Kd_12, Kd_13, Kd_14, Kd_15, Kd_16, Kd_21, Kd_22, Kd_23, Kd_24, Kd_25, Kd_26, Kd_31, Kd_32, Kd_33, Kd_34, Kd_35, Kd_36, Kd_41, Kd_42, Kd_43, Kd_44, Kd_45, Kd_46, Kd_51, Kd_52, Kd_53, Kd_54, Kd_55, Kd_56, Kd_61, Kd_62, Kd_63, Kd_64, Kd_65, Kd_66, Ki_11, Ki_12, Ki_13, Ki_14, Ki_15, Ki_16, Ki_21, Ki_22, Ki_23, Ki_24, Ki_25, Ki_26, Ki_31, Ki_32, Ki_33, Ki_34, Ki_35, Ki_36, Ki_41, Ki_42, Ki_43, Ki_44, Ki_45, Ki_46, Ki_51, Ki_52, Ki_53, Ki_54, Ki_55, Ki_56, Ki_61, Ki_62, Ki_63, Ki_64, Ki_65, Ki_66,) = point
            cth = math.cos(theta)
            _check_pitch_point("tau_inertial_integral", cth)
            e1 = x - eta_d1
            e2 = y - eta_d2
            e3 = z_ - eta_d3
            t0 = 0.15915494309189535
            t1 = 6.283185307179586
            e4 = phi - eta_d4 - t1*_floor(t0*(phi - eta_d4 + 3.141592653589793))
            e5 = theta - eta_d5 - t1*_floor(t0*(theta - eta_d5 + 3.141592653589793))
            e6 = psi - eta_d6 - t1*_floor(t0*(psi - eta_d6 + 3.141592653589793))
            v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6
            v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6
            v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6
            v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6
            v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6
            v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6
            t2 = math.cos(psi)
            t3 = cth*u
            t4 = math.sin(phi)
            t5 = math.sin(psi)
            t6 = t4*t5
            t7 = math.sin(theta)
            t8 = math.cos(phi)
            t9 = t2*t8
            t10 = t6 + t7*t9
            t11 = t2*t4
            t12 = t11*t7 - t5*t8
            t13 = t10*w + t12*v + t2*t3
            t14 = t9 + t6*t7
            t15 = -t11 + t5*t7*t8
            t16 = t14*v + t15*w + t3*t5
            t17 = cth*t4
            t18 = cth*t8
            t19 = t17*v + t18*w - t7*u
            t20 = 1.0/cth
            t21 = q*t4
            t22 = r*t8
            t23 = t20*(t21 + t22)
            phi_dot = p + t23*t7
            t24 = r*t4
            theta_dot = -t24 + q*t8
            t25 = -t13
            e_dot1 = -eta_d_dot1 - t25
            t26 = -t16
            e_dot2 = -eta_d_dot2 - t26
            t27 = -t19
            e_dot3 = -eta_d_dot3 - t27
            e_dot4 = phi_dot - eta_d_dot4
            e_dot5 = theta_dot - eta_d_dot5
            e_dot6 = t23 - eta_d_dot6
            t28 = cth*t2
            t29 = cth*t5
            nu_r1 = t28*v_ref1 + t29*v_ref2 - t7*v_ref3
            nu_r2 = t12*v_ref1 + t14*v_ref2 + t17*v_ref3
            nu_r3 = t10*v_ref1 + t15*v_ref2 + t18*v_ref3
            t30 = t7*v_ref6
            nu_r4 = v_ref4 - t30
            nu_r5 = t17*v_ref6 + t8*v_ref5
            nu_r6 = t18*v_ref6 - t4*v_ref5
            t31 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6
            t32 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6
            t33 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6
            nu_r_dot1 = nu_r2*r + t28*t32 + t29*t33 - nu_r3*q - t31*t7
            nu_r_dot2 = nu_r3*p + t12*t32 + t14*t33 + t17*t31 - nu_r1*r
            nu_r_dot3 = nu_r1*q + t10*t32 + t15*t33 + t18*t31 - nu_r2*p
            t34 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6
            nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - t34*t7 - cth*theta_dot*v_ref6
            t35 = t30*theta_dot
            t36 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6
            nu_r_dot5 = nu_r6*phi_dot + t17*t34 + t36*t8 - t35*t4
            nu_r_dot6 = -nu_r5*phi_dot - t35*t8 - t36*t4 + cth*t34*t8
            t37 = 32.18*w
            t38 = 20.62*v
            t39 = Ki_31*z1 + Ki_32*z2 + Ki_33*z3 + Ki_34*z4 + Ki_35*z5 + Ki_36*z6
            t40 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3 + Ki_14*z4 + Ki_15*z5 + Ki_16*z6
            t41 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3 + Ki_24*z4 + Ki_25*z5 + Ki_26*z6
            t42 = -t25 - v_ref1
            t43 = -t26 - v_ref2
            t44 = -t27 - v_ref3
            t45 = -v_ref4
            t46 = phi_dot + t45
            t47 = theta_dot - v_ref5
            t48 = -v_ref6
            t49 = t23 + t48
            t50 = -Kd_11*t42 - Kd_12*t43 - Kd_13*t44 - Kd_14*t46 - Kd_15*t47 - Kd_16*t49 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
            t51 = -Kd_21*t42 - Kd_22*t43 - Kd_23*t44 - Kd_24*t46 - Kd_25*t47 - Kd_26*t49 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
            t52 = -Kd_31*t42 - Kd_32*t43 - Kd_33*t44 - Kd_34*t46 - Kd_35*t47 - Kd_36*t49 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 - 0.982
            t53 = 19.86*u
            t54 = 0.365*q
            t55 = Ki_41*z1 + Ki_42*z2 + Ki_43*z3 + Ki_44*z4 + Ki_45*z5 + Ki_46*z6
            t56 = Kd_41*t42 + Kd_42*t43 + Kd_43*t44 + Kd_44*t46 + Kd_45*t47 + Kd_46*t49 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 1.31588*cth*t4
            t57 = 0.449*p
            t58 = Ki_51*z1 + Ki_52*z2 + Ki_53*z3 + Ki_54*z4 + Ki_55*z5 + Ki_56*z6
            t59 = Ki_61*z1 + Ki_62*z2 + Ki_63*z3 + Ki_64*z4 + Ki_65*z5 + Ki_66*z6
            t60 = t20*t4
            t61 = -Kd_51*t42 - Kd_52*t43 - Kd_53*t44 - Kd_54*t46 - Kd_55*t47 - Kd_56*t49 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 1.31588*t7*t8
            t62 = -Kd_61*t42 - Kd_62*t43 - Kd_63*t44 - Kd_64*t46 - Kd_65*t47 - Kd_66*t49 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t56*t7
            t63 = t20*t8
            t64 = t20*t21
            t65 = t20*t22
            values = [
                19.86*nu_r_dot1 + nu_r1*(141.0*abs(u) + 13.7) + nu_r5*t37 + t28*t50 + t29*t51 + t39*t7 - nu_r6*t38 - t28*t40 - t29*t41 - t52*t7,
                20.62*nu_r_dot2 + nu_r6*t53 + t12*t50 + t14*t51 + t17*t52 - nu_r4*t37 - t12*t40 - t14*t41 - t17*t39 + 217.0*nu_r2*abs(v),
                32.18*nu_r_dot3 + nu_r3*(190.0*abs(w) + 33.0) + nu_r4*t38 + t10*t50 + t15*t51 + t18*t52 - nu_r5*t53 - t10*t40 - t15*t41 - t18*t39,
                -t55 - t56 + 0.449*nu_r_dot4 - nu_r3*t38 - nu_r6*t54 + 0.592*nu_r5*r + 1.19*nu_r4*abs(p) + 32.18*nu_r2*w,
                0.365*nu_r_dot5 + nu_r3*t53 + nu_r5*(0.47*abs(q) + 0.8) + nu_r6*t57 + t60*t62 + t61*t8 - nu_r1*t37 - t58*t8 - t59*t60 - 0.592*nu_r4*r - t55*t60*t7,
                0.592*nu_r_dot6 + nu_r1*t38 + nu_r4*t54 + t4*t58 + t62*t63 - nu_r2*t53 - nu_r5*t57 - t4*t61 - t59*t63 + 1.5*nu_r6*abs(r) - t20*t55*t7*t8,
                t13 - v_ref1,
                t16 - v_ref2,
                t19 - v_ref3,
                p + t45 + t64*t7 + t65*t7,
                -t24 - v_ref5 + q*t8,
                t48 + t64 + t65,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("tau_inertial_integral", np.array(values))
            return (np.array(values[0:6]), np.array(values[6:12]))
    (eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda, Pi, Kd, Ki,), n, batched = _prepare(
        "tau_inertial_integral",
        [("eta", eta, 6), ("nu", nu, 6), ("eta_d", eta_d, 6), ("eta_d_dot", eta_d_dot, 6), ("eta_d_ddot", eta_d_ddot, 6), ("z", z, 6)],
        [("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd), ("Ki", Ki)],
    )
    x = eta[:, 0]
    y = eta[:, 1]
    z_ = eta[:, 2]
    phi = eta[:, 3]
    theta = eta[:, 4]
    psi = eta[:, 5]
    u = nu[:, 0]
    v = nu[:, 1]
    w = nu[:, 2]
    p = nu[:, 3]
    q = nu[:, 4]
    r = nu[:, 5]
    eta_d1 = eta_d[:, 0]
    eta_d2 = eta_d[:, 1]
    eta_d3 = eta_d[:, 2]
    eta_d4 = eta_d[:, 3]
    eta_d5 = eta_d[:, 4]
    eta_d6 = eta_d[:, 5]
    eta_d_dot1 = eta_d_dot[:, 0]
    eta_d_dot2 = eta_d_dot[:, 1]
    eta_d_dot3 = eta_d_dot[:, 2]
    eta_d_dot4 = eta_d_dot[:, 3]
    eta_d_dot5 = eta_d_dot[:, 4]
    eta_d_dot6 = eta_d_dot[:, 5]
    eta_d_ddot1 = eta_d_ddot[:, 0]
    eta_d_ddot2 = eta_d_ddot[:, 1]
    eta_d_ddot3 = eta_d_ddot[:, 2]
    eta_d_ddot4 = eta_d_ddot[:, 3]
    eta_d_ddot5 = eta_d_ddot[:, 4]
    eta_d_ddot6 = eta_d_ddot[:, 5]
    z1 = z[:, 0]
    z2 = z[:, 1]
    z3 = z[:, 2]
    z4 = z[:, 3]
    z5 = z[:, 4]
    z6 = z[:, 5]
    Lambda_11 = Lambda[:, 0]
    Lambda_12 = Lambda[:, 1]
    Lambda_13 = Lambda[:, 2]
    Lambda_14 = Lambda[:, 3]
    Lambda_15 = Lambda[:, 4]
    Lambda_16 = Lambda[:, 5]
    Lambda_21 = Lambda[:, 6]
    Lambda_22 = Lambda[:, 7]
    Lambda_23 = Lambda[:, 8]
    Lambda_24 = Lambda[:, 9]
    Lambda_25 = Lambda[:, 10]
    Lambda_26 = Lambda[:, 11]
    Lambda_31 = Lambda[:, 12]
    Lambda_32 = Lambda[:, 13]
    Lambda_33 = Lambda[:, 14]
    Lambda_34 = Lambda[:, 15]
    Lambda_35 = Lambda[:, 16]
    Lambda_36 = Lambda[:, 17]
    Lambda_41 = Lambda[:, 18]
    Lambda_42 = Lambda[:, 19]
    Lambda_43 = Lambda[:, 20]
    Lambda_44 = Lambda[:, 21]
    Lambda_45 = Lambda[:, 22]
    Lambda_46 = Lambda[:, 23]
    Lambda_51 = Lambda[:, 24]
    Lambda_52 = Lambda[:, 25]
    Lambda_53 = Lambda[:, 26]
    Lambda_54 = Lambda[:, 27]
    Lambda_55 = Lambda[:, 28]
    Lambda_56 = Lambda[:, 29]
    Lambda_61 = Lambda[:, 30]
    Lambda_62 = Lambda[:, 31]
    Lambda_63 = Lambda[:, 32]
    Lambda_64 = Lambda[:, 33]
    Lambda_65 = Lambda[:, 34]
    Lambda_66 = Lambda[:, 35]
    Pi_11 = Pi[:, 0]
    Pi_12 = Pi[:, 1]
    Pi_13 = Pi[:, 2]
    Pi_14 = Pi[:, 3]
    Pi_15 = Pi[:, 4]
    Pi_16 = Pi[:, 5]
    Pi_21 = Pi[:, 6]
    Pi_22 = Pi[:, 7]
    Pi_23 = Pi[:, 8]
    Pi_24 = Pi[:, 9]
    Pi_25 = Pi[:, 10]
    Pi_26 = Pi[:, 11]
    Pi_31 = Pi[:, 12]
    Pi_32 = Pi[:, 13]
    Pi_33 = Pi[:, 14]
    Pi_34 = Pi[:, 15]
    Pi_35 = Pi[:, 16]
    Pi_36 = Pi[:, 17]
    Pi_41 = Pi[:, 18]
    Pi_42 = Pi[:, 19]
    Pi_43 = Pi[:, 20]
    Pi_44 = Pi[:, 21]
    Pi_45 = Pi[:, 22]
    Pi_46 = Pi[:, 23]
    Pi_51 = Pi[:, 24]
    Pi_52 = Pi[:, 25]
    Pi_53 = Pi[:, 26]
    Pi_54 = Pi[:, 27]
    Pi_55 = Pi[:, 28]
    Pi_56 = Pi[:, 29]
    Pi_61 = Pi[:, 30]
    Pi_62 = Pi[:, 31]
    Pi_63 = Pi[:, 32]
    Pi_64 = Pi[:, 33]
    Pi_65 = Pi[:, 34]
    Pi_66 = Pi[:, 35]
    Kd_11 = Kd[:, 0]
    Kd_12 = Kd[:, 1]
    Kd_13 = Kd[:, 2]
    Kd_14 = Kd[:, 3]
    Kd_15 = Kd[:, 4]
    Kd_16 = Kd[:, 5]
    Kd_21 = Kd[:, 6]
    Kd_22 = Kd[:, 7]
    Kd_23 = Kd[:, 8]
    Kd_24 = Kd[:, 9]
    Kd_25 = Kd[:, 10]
    Kd_26 = Kd[:, 11]
    Kd_31 = Kd[:, 12]
    Kd_32 = Kd[:, 13]
    Kd_33 = Kd[:, 14]
    Kd_34 = Kd[:, 15]
    Kd_35 = Kd[:, 16]
    Kd_36 = Kd[:, 17]
    Kd_41 = Kd[:, 18]
    Kd_42 = Kd[:, 19]
    Kd_43 = Kd[:, 20]
    Kd_44 = Kd[:, 21]
    Kd_45 = Kd[:, 22]
    Kd_46 = Kd[:, 23]
    Kd_51 = Kd[:, 24]
    Kd_52 = Kd[:, 25]
    Kd_53 = Kd[:, 26]
    Kd_54 = Kd[:, 27]
    Kd_55 = Kd[:, 28]
    Kd_56 = Kd[:, 29]
    Kd_61 = Kd[:, 30]
    Kd_62 = Kd[:, 31]
    Kd_63 = Kd[:, 32]
    Kd_64 = Kd[:, 33]
    Kd_65 = Kd[:, 34]
    Kd_66 = Kd[:, 35]
    Ki_11 = Ki[:, 0]
    Ki_12 = Ki[:, 1]
    Ki_13 = Ki[:, 2]
    Ki_14 = Ki[:, 3]
    Ki_15 = Ki[:, 4]
    Ki_16 = Ki[:, 5]
    Ki_21 = Ki[:, 6]
    Ki_22 = Ki[:, 7]
    Ki_23 = Ki[:, 8]
    Ki_24 = Ki[:, 9]
    Ki_25 = Ki[:, 10]
    Ki_26 = Ki[:, 11]
    Ki_31 = Ki[:, 12]
    Ki_32 = Ki[:, 13]
    Ki_33 = Ki[:, 14]
    Ki_34 = Ki[:, 15]
    Ki_35 = Ki[:, 16]
    Ki_36 = Ki[:, 17]
    Ki_41 = Ki[:, 18]
    Ki_42 = Ki[:, 19]
    Ki_43 = Ki[:, 20]
    Ki_44 = Ki[:, 21]
    Ki_45 = Ki[:, 22]
    Ki_46 = Ki[:, 23]
    Ki_51 = Ki[:, 24]
    Ki_52 = Ki[:, 25]
    Ki_53 = Ki[:, 26]
    Ki_54 = Ki[:, 27]
    Ki_55 = Ki[:, 28]
    Ki_56 = Ki[:, 29]
    Ki_61 = Ki[:, 30]
    Ki_62 = Ki[:, 31]
    Ki_63 = Ki[:, 32]
    Ki_64 = Ki[:, 33]
    Ki_65 = Ki[:, 34]
    Ki_66 = Ki[:, 35]
    cth = np.cos(theta)
    _check_pitch("tau_inertial_integral", cth)
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = z_ - eta_d3
    t0 = 0.15915494309189535
    t1 = 6.283185307179586
    e4 = phi - eta_d4 - t1*np.floor(t0*(phi - eta_d4 + 3.141592653589793))
    e5 = theta - eta_d5 - t1*np.floor(t0*(theta - eta_d5 + 3.141592653589793))
    e6 = psi - eta_d6 - t1*np.floor(t0*(psi - eta_d6 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6
    v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6
    v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6
    v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6
    t2 = np.cos(psi)
    t3 = cth*u
    t4 = np.sin(phi)
    t5 = np.sin(psi)
    t6 = t4*t5
    t7 = np.sin(theta)
    t8 = np.cos(phi)
    t9 = t2*t8
    t10 = t6 + t7*t9
    t11 = t2*t4
    t12 = t11*t7 - t5*t8
    t13 = t10*w + t12*v + t2*t3
    t14 = t9 + t6*t7
    t15 = -t11 + t5*t7*t8
    t16 = t14*v + t15*w + t3*t5
    t17 = cth*t4
    t18 = cth*t8
    t19 = t17*v + t18*w - t7*u
    t20 = 1.0/cth
    t21 = q*t4
    t22 = r*t8
    t23 = t20*(t21 + t22)
    phi_dot = p + t23*t7
    t24 = r*t4
    theta_dot = -t24 + q*t8
    t25 = -t13
    e_dot1 = -eta_d_dot1 - t25
    t26 = -t16
    e_dot2 = -eta_d_dot2 - t26
    t27 = -t19
    e_dot3 = -eta_d_dot3 - t27
    e_dot4 = phi_dot - eta_d_dot4
    e_dot5 = theta_dot - eta_d_dot5
    e_dot6 = t23 - eta_d_dot6
    t28 = cth*t2
    t29 = cth*t5
    nu_r1 = t28*v_ref1 + t29*v_ref2 - t7*v_ref3
    nu_r2 = t12*v_ref1 + t14*v_ref2 + t17*v_ref3
    nu_r3 = t10*v_ref1 + t15*v_ref2 + t18*v_ref3
    t30 = t7*v_ref6
    nu_r4 = v_ref4 - t30
    nu_r5 = t17*v_ref6 + t8*v_ref5
    nu_r6 = t18*v_ref6 - t4*v_ref5
    t31 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6
    t32 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6
    t33 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6
    nu_r_dot1 = nu_r2*r + t28*t32 + t29*t33 - nu_r3*q - t31*t7
    nu_r_dot2 = nu_r3*p + t12*t32 + t14*t33 + t17*t31 - nu_r1*r
    nu_r_dot3 = nu_r1*q + t10*t32 + t15*t33 + t18*t31 - nu_r2*p
    t34 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6
    nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - t34*t7 - cth*theta_dot*v_ref6
    t35 = t30*theta_dot
    t36 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6
    nu_r_dot5 = nu_r6*phi_dot + t17*t34 + t36*t8 - t35*t4
    nu_r_dot6 = -nu_r5*phi_dot - t35*t8 - t36*t4 + cth*t34*t8
    t37 = 32.18*w
    t38 = 20.62*v
    t39 = Ki_31*z1 + Ki_32*z2 + Ki_33*z3 + Ki_34*z4 + Ki_35*z5 + Ki_36*z6
    t40 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3 + Ki_14*z4 + Ki_15*z5 + Ki_16*z6
    t41 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3 + Ki_24*z4 + Ki_25*z5 + Ki_26*z6
    t42 = -t25 - v_ref1
    t43 = -t26 - v_ref2
    t44 = -t27 - v_ref3
    t45 = -v_ref4
    t46 = phi_dot + t45
    t47 = theta_dot - v_ref5
    t48 = -v_ref6
    t49 = t23 + t48
    t50 = -Kd_11*t42 - Kd_12*t43 - Kd_13*t44 - Kd_14*t46 - Kd_15*t47 - Kd_16*t49 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
    t51 = -Kd_21*t42 - Kd_22*t43 - Kd_23*t44 - Kd_24*t46 - Kd_25*t47 - Kd_26*t49 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
    t52 = -Kd_31*t42 - Kd_32*t43 - Kd_33*t44 - Kd_34*t46 - Kd_35*t47 - Kd_36*t49 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 - 0.982
    t53 = 19.86*u
    t54 = 0.365*q
    t55 = Ki_41*z1 + Ki_42*z2 + Ki_43*z3 + Ki_44*z4 + Ki_45*z5 + Ki_46*z6
    t56 = Kd_41*t42 + Kd_42*t43 + Kd_43*t44 + Kd_44*t46 + Kd_45*t47 + Kd_46*t49 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 1.31588*cth*t4
    t57 = 0.449*p
    t58 = Ki_51*z1 + Ki_52*z2 + Ki_53*z3 + Ki_54*z4 + Ki_55*z5 + Ki_56*z6
    t59 = Ki_61*z1 + Ki_62*z2 + Ki_63*z3 + Ki_64*z4 + Ki_65*z5 + Ki_66*z6
    t60 = t20*t4
    t61 = -Kd_51*t42 - Kd_52*t43 - Kd_53*t44 - Kd_54*t46 - Kd_55*t47 - Kd_56*t49 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 1.31588*t7*t8
    t62 = -Kd_61*t42 - Kd_62*t43 - Kd_63*t44 - Kd_64*t46 - Kd_65*t47 - Kd_66*t49 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t56*t7
    t63 = t20*t8
    t64 = t20*t21
    t65 = t20*t22
    out = np.zeros((2, n, 6))
    out[0, :, 0] = 19.86*nu_r_dot1 + nu_r1*(141.0*np.abs(u) + 13.7) + nu_r5*t37 + t28*t50 + t29*t51 + t39*t7 - nu_r6*t38 - t28*t40 - t29*t41 - t52*t7
    out[0, :, 1] = 20.62*nu_r_dot2 + nu_r6*t53 + t12*t50 + t14*t51 + t17*t52 - nu_r4*t37 - t12*t40 - t14*t41 - t17*t39 + 217.0*nu_r2*np.abs(v)
    out[0, :, 2] = 32.18*nu_r_dot3 + nu_r3*(190.0*np.abs(w) + 33.0) + nu_r4*t38 + t10*t50 + t15*t51 + t18*t52 - nu_r5*t53 - t10*t40 - t15*t41 - t18*t39
    out[0, :, 3] = -t55 - t56 + 0.449*nu_r_dot4 - nu_r3*t38 - nu_r6*t54 + 0.592*nu_r5*r + 1.19*nu_r4*np.abs(p) + 32.18*nu_r2*w
    out[0, :, 4] = 0.365*nu_r_dot5 + nu_r3*t53 + nu_r5*(0.47*np.abs(q) + 0.8) + nu_r6*t57 + t60*t62 + t61*t8 - nu_r1*t37 - t58*t8 - t59*t60 - 0.592*nu_r4*r - t55*t60*t7
    out[0, :, 5] = 0.592*nu_r_dot6 + nu_r1*t38 + nu_r4*t54 + t4*t58 + t62*t63 - nu_r2*t53 - nu_r5*t57 - t4*t61 - t59*t63 + 1.5*nu_r6*np.abs(r) - t20*t55*t7*t8
    out[1, :, 0] = t13 - v_ref1
    out[1, :, 1] = t16 - v_ref2
    out[1, :, 2] = t19 - v_ref3
    out[1, :, 3] = p + t45 + t64*t7 + t65*t7
    out[1, :, 4] = -t24 - v_ref5 + q*t8
    out[1, :, 5] = t48 + t64 + t65
    _check_result("tau_inertial_integral", out)
    return (out[0], out[1]) if batched else (out[0, 0], out[1, 0])


class ReferenceState(NamedTuple):
    """State of the reference filter: three arrays of shape (6,) in {n}, in the order of eta.

    eta_d: desired pose [m, rad], angles wrapped to [-pi, pi); eta_d_dot: d eta_d/dt [m/s, rad/s];
    eta_d_ddot: d^2 eta_d/dt^2 [m/s^2, rad/s^2].
    """

    eta_d: np.ndarray
    eta_d_dot: np.ndarray
    eta_d_ddot: np.ndarray


def _reference_vector(fn, name, value):
    a = np.asarray(value, dtype=np.float64)
    if a.shape != (6,):
        raise ValueError(f"{fn}: {name} must have shape (6,), not {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{fn}: {name} has NaN or infinite elements")
    return a.tolist()


def _wrap(x):
    """ssa(x) = x - 2 pi k, k = floor((x + pi) / (2 pi)): the angle x wrapped to [-pi, pi) (docs/codegen.md)."""
    return x - 6.283185307179586 * _floor((x + 3.141592653589793) * 0.15915494309189535)


def reference_init(eta):
    """The reference filter state of a craft at rest at eta (eta_d = eta with its angles wrapped to [-pi, pi),
    eta_d_dot = eta_d_ddot = 0).

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,).

    Returns:
        ReferenceState. Raises ValueError for a wrong shape or a NaN or infinite element.
    """
    x = _reference_vector("reference_init", "eta", eta)
    x = [_wrap(t) if angular else t for t, angular in zip(x, _REFERENCE_ANGULAR)]
    return ReferenceState(np.array(x), np.zeros(6), np.zeros(6))


def reference_step(state, setpoint, dt):
    """Advance the reference filter by dt towards setpoint.

    Fossen (2021), Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., ch. 12 (MSS
    refModel): per DOF d^3 eta_d/dt^3 + (2 zeta + 1) omega d^2 eta_d/dt^2 + (2 zeta + 1) omega^2 d eta_d/dt
    + omega^3 eta_d = omega^3 r, the jerk held over the step and clamped so that the acceleration and
    velocity limits hold at its end, the chain integrated exactly for that jerk (docs/codegen.md,
    "Reference filter"). The error of an angle is wrapped with ssa (the short way round), and so is the new
    angle of eta_d (the state keeps its angles in [-pi, pi)). Same arithmetic, in the same order, as the C
    function bluerov2_heavy_reference_step.

    Args:
        state: ReferenceState (from reference_init or the previous step; angles in any turn); not modified.
        setpoint: commanded pose r in {n} [m, rad]; shape (6,).
        dt: step [s], 0 < dt <= REFERENCE_DT_MAX.

    Returns:
        (state, eta_d, eta_d_dot, eta_d_ddot): the new ReferenceState and its three arrays.
        Raises ValueError for a wrong shape, a NaN or infinite element of state, setpoint or dt, dt
        outside (0, REFERENCE_DT_MAX], or a new state element that is not finite (overflow).
    """
    fn = "reference_step"
    if not isinstance(state, tuple) or len(state) != 3:
        raise ValueError(f"{fn}: state must be a ReferenceState (eta_d, eta_d_dot, eta_d_ddot)")
    x = _reference_vector(fn, "state.eta_d", state[0])
    v = _reference_vector(fn, "state.eta_d_dot", state[1])
    a = _reference_vector(fn, "state.eta_d_ddot", state[2])
    r = _reference_vector(fn, "setpoint", setpoint)
    dt = float(dt)
    if not math.isfinite(dt):
        raise ValueError(f"{fn}: dt is NaN or infinite")
    if not (dt > 0.0 and dt <= REFERENCE_DT_MAX):
        raise ValueError(f"{fn}: dt must be in (0, {REFERENCE_DT_MAX}], got {dt}")
    xs, vs, as_ = [], [], []
    try:
        for i in range(6):
            w = REFERENCE_OMEGA[i]
            k = 2.0 * REFERENCE_ZETA[i] + 1.0
            vmax = REFERENCE_VELOCITY_LIMIT[i]
            amax = REFERENCE_ACCELERATION_LIMIT[i]
            e = r[i] - x[i]
            if _REFERENCE_ANGULAR[i]:
                e = (r[i] - 6.283185307179586 * _floor((e + 3.141592653589793) * 0.15915494309189535)) - x[i]
            jerk = w * w * w * e - k * w * w * v[i] - k * w * a[i]
            a1 = a[i] + jerk * dt
            lo = max(-amax, -(vmax + v[i]) / dt - a[i] / 2.0)
            hi = min(amax, (vmax - v[i]) / dt - a[i] / 2.0)
            a1 = min(max(a1, lo), hi)
            jerk = (a1 - a[i]) / dt
            x1 = x[i] + (v[i] + (a[i] / 2.0 + jerk * dt / 6.0) * dt) * dt
            xs.append(_wrap(x1) if _REFERENCE_ANGULAR[i] else x1)
            vs.append(v[i] + (a[i] + jerk * dt / 2.0) * dt)
            as_.append(a1)
    except (ArithmeticError, ValueError):
        xs = [math.inf]
    if not _finite(xs + vs + as_):
        raise ValueError(f"{fn}: a new state element is not finite (overflow for huge finite inputs)")
    new = ReferenceState(np.array(xs), np.array(vs), np.array(as_))
    return new, new.eta_d.copy(), new.eta_d_dot.copy(), new.eta_d_ddot.copy()


# Control allocation (docs/allocation.md): thrusts u of the 8 fixed thrusters of vessels/bluerov2_heavy.yaml for a
# generalized force tau in {b} (FRD) [N, N m], tau = B u (Fossen 2021, Handbook of Marine Craft Hydrodynamics and
# Motion Control, 2nd ed., ch. 11). The same algorithm, constants and order of operations as the C function
# bluerov2_heavy_allocate (in double).

#: Thrust configuration matrix B (6 x 8), columns in the order of ALLOCATION["names"].
_THRUST_CONFIGURATION = (
    (-0.7071067811865476, -0.7071067811865476, 0.7071067811865476, 0.7071067811865476, 0.0, 0.0, 0.0, 0.0,),
    (0.7071067811865476, -0.7071067811865476, 0.7071067811865476, -0.7071067811865476, 0.0, 0.0, 0.0, 0.0,),
    (0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0,),
    (-0.06010407640085655, 0.06010407640085655, -0.06010407640085655, 0.06010407640085655, 0.218, -0.218, 0.218, -0.218,),
    (-0.06010407640085655, -0.06010407640085655, 0.06010407640085655, 0.06010407640085655, -0.12, -0.12, 0.12, 0.12,),
    (0.18879751057680821, -0.18879751057680821, -0.18879751057680821, 0.18879751057680821, 0.0, 0.0, 0.0, 0.0,),
)

#: The allocation's parameters: weights Q (6 x 6, stage 1: force error) and W (8 x 8, stage 2: effort),
#: thrust limits u_min, u_max [N], thruster names (the order of u), the stage-1 margin (stage 1 works on
#: (1 - margin) times the attainable set) and the step bound of each stage.
ALLOCATION = {
    "Q": np.diag([1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
    "W": np.diag([1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
    "u_min": np.array([-39.91, -39.91, -39.91, -39.91, -39.91, -39.91, -39.91, -39.91]),
    "u_max": np.array([51.44, 51.44, 51.44, 51.44, 51.44, 51.44, 51.44, 51.44]),
    "names": ("t1", "t2", "t3", "t4", "t5", "t6", "t7", "t8", ),
    "margin": 9.313225746154785e-10,
    "max_iterations": (120, 96),
}

_A_K = 6
_A_R = 8
_A_NORMALS = (
    (-0.07419637199900918, -0.04084203963248212, 0.0, -0.4804945839115543, 0.8728984941059904, 0.0,),
    (-0.07419637199900918, 0.04084203963248212, 0.0, 0.4804945839115543, 0.8728984941059904, 0.0,),
    (-0.08409557991135118, 0.0, -0.11872317163955462, 0.0, 0.9893597636629551, 0.0,),
    (-0.08409557991135118, 0.0, 0.11872317163955462, 0.0, 0.9893597636629551, 0.0,),
    (-0.2579633086395625, -2.2824560349206303e-52, 0.0, 0.0, 0.0, -0.9661547140058521,),
    (-0.2579633086395625, 2.2824560349206303e-52, 0.0, 0.0, 0.0, 0.9661547140058521,),
    (-0.7071067811865476, -0.7071067811865476, 0.0, 0.0, 0.0, 0.0,),
    (-0.7071067811865476, 0.7071067811865476, 0.0, 0.0, 0.0, 0.0,),
    (-2.2824560349206303e-52, -0.2579633086395625, 0.0, 0.0, 0.0, 0.9661547140058521,),
    (-2.2824560349206303e-52, 0.2579633086395625, 0.0, 0.0, 0.0, 0.9661547140058521,),
    (0.0, -0.0827645512339294, -0.2122667313999601, -0.9737006027521106, 0.0, 0.0,),
    (0.0, -0.0827645512339294, 0.2122667313999601, -0.9737006027521106, 0.0, 0.0,),
    (0.0, 0.0827645512339294, -0.2122667313999601, 0.9737006027521106, 0.0, 0.0,),
    (0.0, 0.0827645512339294, 0.2122667313999601, 0.9737006027521106, 0.0, 0.0,),
    (0.07419637199900918, -0.04084203963248212, 0.0, -0.4804945839115543, -0.8728984941059904, 0.0,),
    (0.07419637199900918, 0.04084203963248212, 0.0, 0.4804945839115543, -0.8728984941059904, 0.0,),
    (0.08409557991135118, 0.0, -0.11872317163955462, 0.0, -0.9893597636629551, 0.0,),
    (0.08409557991135118, 0.0, 0.11872317163955462, 0.0, -0.9893597636629551, 0.0,),
    (0.2579633086395625, -2.2824560349206303e-52, 0.0, 0.0, 0.0, -0.9661547140058521,),
    (0.2579633086395625, 2.2824560349206303e-52, 0.0, 0.0, 0.0, 0.9661547140058521,),
    (0.7071067811865476, -0.7071067811865476, 0.0, 0.0, 0.0, 0.0,),
    (0.7071067811865476, 0.7071067811865476, 0.0, 0.0, 0.0, 0.0,),
    (2.2824560349206303e-52, -0.2579633086395625, 0.0, 0.0, 0.0, -0.9661547140058521,),
    (2.2824560349206303e-52, 0.2579633086395625, 0.0, 0.0, 0.0, -0.9661547140058521,),
)
_A_OFFSETS = (19.137426566956616, 19.137426566956616, 18.952967102887172, 24.428479773803964, 33.325869372564554, 33.325869372564554, 91.34999991492369, 91.34999991492369, 33.325869372564554, 33.325869372564554, 33.88626096913059, 43.676002612179346, 33.88626096913059, 43.676002612179346, 19.137426566956616, 19.137426566956616, 18.952967102887172, 24.428479773803964, 33.325869372564554, 33.325869372564554, 91.34999991492369, 91.34999991492369, 33.325869372564554, 33.325869372564554,)
_A_PQ = (
    (1.0, 0.0, 0.0, 0.0, 0.0, 0.0,),
    (0.0, 1.0, 0.0, 0.0, 0.0, 0.0,),
    (0.0, 0.0, 1.0, 0.0, 0.0, 0.0,),
    (0.0, 0.0, 0.0, 1.0, 0.0, 0.0,),
    (0.0, 0.0, 0.0, 0.0, 1.0, 0.0,),
    (0.0, 0.0, 0.0, 0.0, 0.0, 1.0,),
)
_A_P = (
    (1.0, 0.0, 0.0, 0.0, 0.0, 0.0,),
    (0.0, 1.0, 0.0, 0.0, 0.0, 0.0,),
    (0.0, 0.0, 1.0, 0.0, 0.0, 0.0,),
    (0.0, 0.0, 0.0, 1.0, 0.0, 0.0,),
    (0.0, 0.0, 0.0, 0.0, 1.0, 0.0,),
    (0.0, 0.0, 0.0, 0.0, 0.0, 1.0,),
)
_A_J1 = (
    (1.0, 0.0, 0.0, 0.0, 0.0, 0.0,),
    (0.0, 1.0, 0.0, 0.0, 0.0, 0.0,),
    (0.0, 0.0, 1.0, 0.0, 0.0, 0.0,),
    (0.0, 0.0, 0.0, 1.0, 0.0, 0.0,),
    (0.0, 0.0, 0.0, 0.0, 1.0, 0.0,),
    (0.0, 0.0, 0.0, 0.0, 0.0, 1.0,),
)
_A_EQ = (
    (-0.7071067811865476, -0.7071067811865476, 0.7071067811865476, 0.7071067811865476, 0.0, 0.0, 0.0, 0.0,),
    (0.7071067811865476, -0.7071067811865476, 0.7071067811865476, -0.7071067811865476, 0.0, 0.0, 0.0, 0.0,),
    (0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0,),
    (-0.06010407640085655, 0.06010407640085655, -0.06010407640085655, 0.06010407640085655, 0.218, -0.218, 0.218, -0.218,),
    (-0.06010407640085655, -0.06010407640085655, 0.06010407640085655, 0.06010407640085655, -0.12, -0.12, 0.12, 0.12,),
    (0.18879751057680821, -0.18879751057680821, -0.18879751057680821, 0.18879751057680821, 0.0, 0.0, 0.0, 0.0,),
)
_A_W_ISQRT = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,)
_A_UMIN = (-39.91, -39.91, -39.91, -39.91, -39.91, -39.91, -39.91, -39.91,)
_A_UMAX = (51.44, 51.44, 51.44, 51.44, 51.44, 51.44, 51.44, 51.44,)
_A_TOL = (1.329317456111312e-09, 7.485505193471908e-10)
_A_DEPENDENCE = 8.271806125530277e-25
_A_OUT_OF_RANGE = 9.094947017729282e-13
_QP_SOLVED, _QP_INFEASIBLE, _QP_DEPENDENT, _QP_ITERATIONS, _QP_RANGE = range(5)


def thrust_configuration():
    """The thrust configuration matrix B, shape (6, 8): tau = B u, columns in the order of ALLOCATION["names"].

    Rows X, Y, Z, K, M, N (force [N] and moment [N m] about the origin of {b} per N of thrust), in {b} (FRD).
    """
    return np.array(_THRUST_CONFIGURATION)


def _qp_row(stage, i):
    """Constraint i of a stage as a . x >= b: (a, b). Stage 1: facet i of (1 - margin) Z; stage 2: the bounds."""
    if stage == 1:
        return [-x for x in _A_NORMALS[i]], -_A_OFFSETS[i]
    a = [0.0] * _A_R
    if i < _A_R:
        a[i] = 1.0
        return a, _A_UMIN[i]
    a[i - _A_R] = -1.0
    return a, -_A_UMAX[i - _A_R]


def _qp(stage, nv, beq, nin, max_steps, tol, J, x):
    """Goldfarb & Idnani (1983), Math. Programming 27:1-33: the dual active-set method, as in the C code.

    Minimises 1/2 x^T G x + g^T x from J = L^-T (G = L L^T) and x = -G^-1 g (both updated in place), subject to
    the equalities (stage 2: (P^T B) x = beq) and the stage's inequalities. Returns (status, active inequalities,
    steps)."""
    R = [[0.0] * nv for _ in range(nv)]
    u = [0.0] * nv
    active = []

    def directions(a, iq):
        d = [sum(J[k][j] * a[k] for k in range(nv)) for j in range(nv)]
        z = [sum(J[k][j] * d[j] for j in range(iq, nv)) for k in range(nv)]
        r = [0.0] * iq
        for i in range(iq - 1, -1, -1):
            acc = d[i]
            for j in range(i + 1, iq):
                acc -= R[i][j] * r[j]
            r[i] = acc / R[i][i]
        zn = sum(d[j] * d[j] for j in range(iq, nv))
        dn = sum(dj * dj for dj in d)
        return d, z, r, zn, dn

    def rotate(c, cc, ss):
        for k in range(nv):
            t1, t2 = J[k][c], J[k][c + 1]
            J[k][c] = cc * t1 + ss * t2
            J[k][c + 1] = cc * t2 - ss * t1

    def add(d, iq):
        for j in range(nv - 1, iq, -1):
            p, q = d[j - 1], d[j]
            if not abs(q) > 0.0:
                continue
            hyp = math.sqrt(p * p + q * q)
            rotate(j - 1, p / hyp, q / hyp)
            d[j - 1], d[j] = hyp, 0.0
        for i in range(iq + 1):
            R[i][iq] = d[i]

    def drop(pos):
        iq = len(active)
        for i in range(pos, iq - 1):
            active[i] = active[i + 1]
            u[i] = u[i + 1]
            for j in range(nv):
                R[j][i] = R[j][i + 1]
        active.pop()
        u[iq - 1] = 0.0
        for j in range(nv):
            R[j][iq - 1] = 0.0
        for j in range(pos, iq - 1):
            p, q = R[j][j], R[j + 1][j]
            if not abs(q) > 0.0:
                continue
            hyp = math.sqrt(p * p + q * q)
            cc, ss = p / hyp, q / hyp
            for c in range(j, iq - 1):
                t1, t2 = R[j][c], R[j + 1][c]
                R[j][c] = cc * t1 + ss * t2
                R[j + 1][c] = cc * t2 - ss * t1
            R[j + 1][j] = 0.0
            rotate(j, cc, ss)

    def dot(a):
        acc = 0.0
        for j in range(nv):
            acc += a[j] * x[j]
        return acc

    for e in range(len(beq)):
        a = list(_A_EQ[e])
        iq = len(active)
        d, z, r, zn, dn = directions(a, iq)
        if not zn > _A_DEPENDENCE * dn:
            return _QP_DEPENDENT, 0, 0
        t = (beq[e] - dot(a)) / zn
        for j in range(nv):
            x[j] += t * z[j]
        for i in range(iq):
            u[i] -= t * r[i]
        u[iq] = t
        add(d, iq)
        active.append(nin + e)
    neq = len(active)
    steps = 0
    while True:
        worst, p = -tol, nin
        for i in range(nin):
            if i in active:
                continue
            a, b = _qp_row(stage, i)
            slack = dot(a) - b
            if not math.isfinite(slack):
                return _QP_RANGE, 0, steps
            if slack < worst:
                worst, p = slack, i
        if p == nin:
            return _QP_SOLVED, len(active) - neq, steps
        na, b = _qp_row(stage, p)
        slack = dot(na) - b
        up = 0.0
        while True:
            if steps >= max_steps:
                return _QP_ITERATIONS, len(active) - neq, steps
            steps += 1
            iq = len(active)
            d, z, r, zn, dn = directions(na, iq)
            t1, pos = 0.0, iq
            for i in range(neq, iq):
                if r[i] > 0.0:
                    ratio = u[i] / r[i]
                    if pos == iq or ratio < t1:
                        t1, pos = ratio, i
            full = zn > _A_DEPENDENCE * dn
            if not full and pos == iq:
                return _QP_INFEASIBLE, len(active) - neq, steps
            t2 = -slack / zn if full else 0.0
            if full and (pos == iq or t2 <= t1):
                for j in range(nv):
                    x[j] += t2 * z[j]
                for i in range(iq):
                    u[i] -= t2 * r[i]
                u[iq] = up + t2
                add(d, iq)
                active.append(p)
                break
            if full:
                for j in range(nv):
                    x[j] += t1 * z[j]
            for i in range(iq):
                u[i] -= t1 * r[i]
            up += t1
            drop(pos)
            slack = dot(na) - b
            if not math.isfinite(slack):
                return _QP_RANGE, 0, steps


def _allocate_point(tau):
    """One point: (u, tau_achieved, saturated, (steps of stage 1, of stage 2)) as lists; raises like allocate."""
    fn = "allocate"
    t = [float(v) for v in tau]
    J = [list(row) for row in _A_J1]
    out_of_range = False
    try:
        beta = list(t)
    except (ArithmeticError, ValueError):
        beta = [math.inf]
    if not _finite(beta):
        raise ValueError(f"{fn}: an intermediate value is not finite (overflow for huge finite inputs)")
    st1, active1, steps1 = _qp(1, _A_K, (), len(_A_OFFSETS), ALLOCATION["max_iterations"][0], _A_TOL[0], J, beta)
    x = [0.0] * _A_R
    st2, steps2 = _QP_SOLVED, 0
    if st1 in (_QP_SOLVED, _QP_INFEASIBLE):
        J = [[_A_W_ISQRT[i] if i == j else 0.0 for j in range(_A_R)] for i in range(_A_R)]
        st2, _, steps2 = _qp(2, _A_R, beta, 2 * _A_R, ALLOCATION["max_iterations"][1], _A_TOL[1], J, x)
    for st in (st1, st2):
        if st == _QP_ITERATIONS:
            raise RuntimeError(f"{fn}: a stage reached its step bound {ALLOCATION['max_iterations']} (the C code's ERR_ITERATIONS)")
        if st == _QP_RANGE:
            raise ValueError(f"{fn}: an intermediate value is not finite (overflow for huge finite inputs)")
        if st == _QP_DEPENDENT:
            raise ValueError(f"{fn}: the equality constraints of stage 2 are dependent (the C code's ERR_SINGULAR)")
    u = [min(max(v, lo), hi) for v, lo, hi in zip(x, _A_UMIN, _A_UMAX)]
    achieved = []
    for row in _THRUST_CONFIGURATION:
        acc = 0.0
        for j in range(_A_R):
            acc += row[j] * u[j]
        achieved.append(acc)
    if not _finite(u + achieved):
        raise ValueError(f"{fn}: a result element is not finite (overflow for huge finite inputs)")
    saturated = active1 > 0 or out_of_range or _QP_INFEASIBLE in (st1, st2)
    return u, achieved, saturated, (steps1, steps2)


def allocate(tau):
    """Thrusts for the generalized force tau: the two-stage allocation of docs/allocation.md.

    Stage 1: the force b* closest to tau in the Q-norm within (1 - margin) times the attainable set
    {B u : u_min <= u <= u_max}; stage 2: the thrusts of least effort u^T W u with B u = b* within the limits. Both
    are solved exactly by the dual active-set method of Goldfarb & Idnani (1983), Math. Programming 27:1-33.

    Args:
        tau: generalized force in {b} [N, N m] (X, Y, Z, K, M, N); shape (6,) or (N, 6).

    Returns:
        (u, tau_achieved, saturated): thrusts [N] of shape (8,) (or (N, 8)), within the limits, in the order of
        ALLOCATION["names"]; B u [N, N m] of shape (6,) (or (N, 6)); saturated, a bool (or a bool array of shape (N,)):
        True when the limits keep tau from being met (tau_achieved != tau beyond rounding; the
        C code's SATURATED), False when tau_achieved = tau to rounding. A batch is allocated point by point (an
        active-set method takes its own path at each point). Raises ValueError for a wrong shape, a NaN or infinite
        element, or an overflow (the C code's ERR_RANGE); RuntimeError if a stage reaches its step bound
        ALLOCATION["max_iterations"] (the C code's ERR_ITERATIONS).
    """
    a = np.asarray(tau, dtype=np.float64)
    if a.ndim == 1 and a.shape[0] == 6:
        batched = False
        a = a[np.newaxis, :]
    elif a.ndim == 2 and a.shape[1] == 6:
        batched = True
    else:
        raise ValueError(f"allocate: tau must have shape (6,) or (N, 6), not {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("allocate: tau has NaN or infinite elements")
    u = np.zeros((a.shape[0], 8))
    achieved = np.zeros((a.shape[0], 6))
    saturated = np.zeros(a.shape[0], dtype=bool)
    for i, point in enumerate(a.tolist()):
        ui, ti, si, _ = _allocate_point(point)
        u[i], achieved[i], saturated[i] = ui, ti, si
    if batched:
        return u, achieved, saturated
    return u[0], achieved[0], bool(saturated[0])
