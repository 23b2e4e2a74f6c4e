"""open_frame_uuv: port-Hamiltonian model and v-dPBC tracking controllers, 3 DOF (NumPy).

GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).

Vessel: open_frame_uuv - Open-frame underwater vehicle, 140 kg dry mass, surge-sway-yaw (the paper's example)
Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
Method: Reyes-Baez, Donaire, van der Schaft, Jayawardhana, Perez, "Tracking Control of Marine Craft
in the port-Hamiltonian Framework: A Virtual Differential Passivity Approach" (deviations from the
print: docs/errata.md).
Reference:
    R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
    of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
    Approach", section V [...]
Vessel file: vessels/open_frame_uuv.yaml (the full source notes: conversions, cross-checks).

Conventions: SNAME notation, SI units; {n} North-East-Down, {b} x forward, y starboard, z down.
eta = [x, y, psi], nu = [u, v, r].

Every function takes one point (vectors of shape (3,), gains (3, 3)) or a
batch (vectors (N, 3), gains (3, 3) shared or (N, 3, 3)); arguments given as one
point are shared by the whole batch. The result has the batch axis first when any argument is a
batch. A batch runs vectorised over the batch (no Python loop per point). When every argument is
one point, the function runs a scalar path instead: the same expressions on Python floats with
the math module, the result built by one np.array call; both paths meet the same accuracy
criterion (docs/codegen.md). The gains Lambda, Pi, Kd (and Ki of the laws with integral action) may be
omitted or None: DEFAULT_GAINS. The laws with integral action return a tuple (tau, z_dot); the caller
integrates z (z_(k+1) = z_k + dt z_dot_k from z_0 = 0; docs/integral-action.md).
Raises ValueError for a wrong shape,
a NaN or infinite input,
or a result element that is not finite (overflow for huge finite inputs; the C code's ERR_RANGE),
the same on both paths. Depends on numpy only.
"""

import math
from typing import NamedTuple

import numpy as np

VESSEL = "open_frame_uuv"
DOF = 3
GENERATOR = "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"
SINGULAR_COS_THRESHOLD = 1e-06
#: Default gains of the vessel file (row-major 3 x 3).
DEFAULT_GAINS = {
    "Lambda": np.array([0.6, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.2]).reshape(3, 3),
    "Pi": np.array([0.6, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.2]).reshape(3, 3),
    "Kd": np.array([300.0, 0.0, 0.0, 0.0, 100.0, 0.0, 0.0, 0.0, 200.0]).reshape(3, 3),
    "Ki": np.array([60.0, 0.0, 0.0, 0.0, 20.0, 0.0, 0.0, 0.0, 40.0]).reshape(3, 3),
}

#: Reference filter parameters of the vessel file (section reference, or its defaults), per DOF in the
#: order of eta: natural frequency [rad/s], damping ratio, velocity limit [m/s, rad/s], acceleration limit
#: [m/s^2, rad/s^2]; the largest accepted step [s].
REFERENCE_OMEGA = (0.3, 0.4, 0.1)
REFERENCE_ZETA = (1.0, 1.0, 1.0)
REFERENCE_VELOCITY_LIMIT = (5.0, 5.0, 2.0)
REFERENCE_ACCELERATION_LIMIT = (1.5, 2.0, 0.2)
REFERENCE_DT_MAX = 0.8440223899145943
_REFERENCE_ANGULAR = (False, False, True)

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
        (0.0034482758620689655, 4.7854440716601574e-20, 0.003448275849223137, 1.284582856753147e-11),
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.0),
    ),
    (
        (0.0, 0.0, 0.0, 0.0),
        (0.002596993782954277, 1.0583492364452819e-19, 0.0025969937560148537, 2.6939423348332214e-11),
        (-0.0009837097662705595, -1.380529719903633e-20, -0.0009837097604759037, -5.794655770843815e-12),
    ),
    (
        (0.0, 0.0, 0.0, 0.0),
        (-0.0009837097662705595, -1.380529719903633e-20, -0.0009837097604759037, -5.794655770843815e-12),
        (0.00794837491146612, 3.3706085324519846e-19, 0.007948374841362238, 7.010388276829094e-11),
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
    s, c = _dw_sincos(angles[0], lib)
    pb[0], pb[1] = _dw_rotate(c, s, 1.0, pb[0], pb[1])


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
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); maps {b} velocities to {n} rates; dimensionless.

    Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi,) = point
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            values = [
                t0,
                -t1,
                0.0,
                t1,
                t0,
                0.0,
                0.0,
                0.0,
                1.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("J", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta,), n, batched = _prepare(
        "J",
        [("eta", eta, 3)],
        [],
    )
    psi = eta[:, 2]
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = t0
    out[:, 0, 1] = -t1
    out[:, 1, 0] = t1
    out[:, 1, 1] = t0
    out[:, 2, 2] = 1.0
    _check_result("J", out)
    return out if batched else out[0]


def J_inv(eta):
    """closed-form inverse J^-1(eta), nu = J^-1 eta_dot.

    Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); maps {n} rates to {b} velocities; dimensionless.

    Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi,) = point
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            values = [
                t0,
                t1,
                0.0,
                -t1,
                t0,
                0.0,
                0.0,
                0.0,
                1.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("J_inv", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta,), n, batched = _prepare(
        "J_inv",
        [("eta", eta, 3)],
        [],
    )
    psi = eta[:, 2]
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = t0
    out[:, 0, 1] = t1
    out[:, 1, 0] = -t1
    out[:, 1, 1] = t0
    out[:, 2, 2] = 1.0
    _check_result("J_inv", out)
    return out if batched else out[0]


def mass_matrix():
    """total inertia M = M_RB + M_A (a constant).

    Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.

    Returns:
        array of shape (3, 3); {b}; kg, kg m, kg m^2.

    Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 calls.
    """
    return np.array([290.0, 0.0, 0.0, 0.0, 404.0, 50.0, 0.0, 50.0, 132.0]).reshape(3, 3)


def coriolis(nu):
    """Coriolis-centripetal matrix C(nu), skew-symmetric.

    Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.

    Args:
        nu: body velocity nu in {b} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {b}; C nu is in N and N m.

    Cost after CSE: 1 add/sub, 3 mul, 0 div, 0 calls.
    """
    point = _point(
        [(nu, 3)],
        [],
    )
    if point is not None:
        try:
            (u, v, r,) = point
            t0 = 50.0*r + 404.0*v
            t1 = 290.0*u
            values = [
                0.0,
                0.0,
                -t0,
                0.0,
                0.0,
                t1,
                t0,
                -t1,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("coriolis", np.array(values))
            return np.array(values).reshape(3, 3)
    (nu,), n, batched = _prepare(
        "coriolis",
        [("nu", nu, 3)],
        [],
    )
    u = nu[:, 0]
    v = nu[:, 1]
    r = nu[:, 2]
    t0 = 50.0*r + 404.0*v
    t1 = 290.0*u
    out = np.zeros((n, 3, 3))
    out[:, 0, 2] = -t0
    out[:, 1, 2] = t1
    out[:, 2, 0] = t0
    out[:, 2, 1] = -t1
    _check_result("coriolis", out)
    return out if batched else out[0]


def damping(nu):
    """hydrodynamic damping matrix D(nu).

    Paper: eq:FossenmodelLagrange. Hydrodynamic damping matrix D(nu).

    Args:
        nu: body velocity nu in {b} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {b}; D nu is in N and N m.

    Cost after CSE: 2 add/sub, 2 mul, 0 div, 2 calls.
    """
    point = _point(
        [(nu, 3)],
        [],
    )
    if point is not None:
        try:
            (u, v, _,) = point
            values = [
                268.0*abs(v) + 95.0,
                0.0,
                0.0,
                0.0,
                164.0*abs(u) + 613.0,
                0.0,
                0.0,
                0.0,
                105.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("damping", np.array(values))
            return np.array(values).reshape(3, 3)
    (nu,), n, batched = _prepare(
        "damping",
        [("nu", nu, 3)],
        [],
    )
    u = nu[:, 0]
    v = nu[:, 1]
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = 268.0*np.abs(v) + 95.0
    out[:, 1, 1] = 164.0*np.abs(u) + 613.0
    out[:, 2, 2] = 105.0
    _check_result("damping", out)
    return out if batched else out[0]


def restoring(eta):
    """restoring forces and moments g(eta).

    Paper: eq:FossenmodelLagrange. Restoring forces and moments g(eta), body frame.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.

    Returns:
        array of shape (3,) (batch axis first for a batch); {b}; N and N m.

    Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 calls.
    """
    point = _point(
        [(eta, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, _,) = point
            values = [
                0.0,
                0.0,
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
        [("eta", eta, 3)],
        [],
    )
    out = np.zeros((n, 3))
    _check_result("restoring", out)
    return out if batched else out[0]


def potential(eta):
    """potential energy P(eta) of gravity and buoyancy.

    Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.

    Returns:
        float (batch axis first for a batch); J (joule).

    Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 calls.
    """
    point = _point(
        [(eta, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, _,) = point
            values = [
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("potential", np.array(values))
            return np.float64(values[0])
    (eta,), n, batched = _prepare(
        "potential",
        [("eta", eta, 3)],
        [],
    )
    out = np.zeros((n))
    _check_result("potential", out)
    return out if batched else out[0]


def M_eta(eta):
    """inertial-frame inertia M_eta = J^-T M J^-1.

    Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 2 add/sub, 10 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi,) = point
            t0 = math.sin(psi)
            t1 = t0*t0
            t2 = math.cos(psi)
            t3 = t2*t2
            t4 = -114.0*t0*t2
            t5 = -50.0*t0
            t6 = 50.0*t2
            values = [
                290.0*t3 + 404.0*t1,
                t4,
                t5,
                t4,
                290.0*t1 + 404.0*t3,
                t6,
                t5,
                t6,
                132.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("M_eta", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta,), n, batched = _prepare(
        "M_eta",
        [("eta", eta, 3)],
        [],
    )
    psi = eta[:, 2]
    t0 = np.sin(psi)
    t1 = t0*t0
    t2 = np.cos(psi)
    t3 = t2*t2
    t4 = -114.0*t0*t2
    t5 = -50.0*t0
    t6 = 50.0*t2
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = 290.0*t3 + 404.0*t1
    out[:, 0, 1] = t4
    out[:, 0, 2] = t5
    out[:, 1, 0] = t4
    out[:, 1, 1] = 290.0*t1 + 404.0*t3
    out[:, 1, 2] = t6
    out[:, 2, 0] = t5
    out[:, 2, 1] = t6
    out[:, 2, 2] = 132.0
    _check_result("M_eta", out)
    return out if batched else out[0]


def M_eta_dot(eta, eta_dot):
    """time derivative of M_eta along eta_dot.

    Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 1 add/sub, 11 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 3), (eta_dot, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, _, _, psi_dot,) = point
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            t2 = 228.0*psi_dot*t0*t1
            t3 = 114.0*psi_dot
            t4 = t3*t1*t1 - t3*t0*t0
            t5 = 50.0*psi_dot
            t6 = -t0*t5
            t7 = -t1*t5
            values = [
                t2,
                t4,
                t6,
                t4,
                -t2,
                t7,
                t6,
                t7,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("M_eta_dot", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, eta_dot,), n, batched = _prepare(
        "M_eta_dot",
        [("eta", eta, 3), ("eta_dot", eta_dot, 3)],
        [],
    )
    psi = eta[:, 2]
    psi_dot = eta_dot[:, 2]
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    t2 = 228.0*psi_dot*t0*t1
    t3 = 114.0*psi_dot
    t4 = t3*t1*t1 - t3*t0*t0
    t5 = 50.0*psi_dot
    t6 = -t0*t5
    t7 = -t1*t5
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = t2
    out[:, 0, 1] = t4
    out[:, 0, 2] = t6
    out[:, 1, 0] = t4
    out[:, 1, 1] = -t2
    out[:, 1, 2] = t7
    out[:, 2, 0] = t6
    out[:, 2, 1] = t7
    _check_result("M_eta_dot", out)
    return out if batched else out[0]


def C_eta(eta, eta_dot):
    """Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).

    Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 9 add/sub, 25 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 3), (eta_dot, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, x_dot, y_dot, psi_dot,) = point
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            u = t0*x_dot + t1*y_dot
            v = t0*y_dot - t1*x_dot
            t2 = 114.0*psi_dot*t0*t1
            t3 = psi_dot*t1*t1
            t4 = psi_dot*t0*t0
            t5 = 290.0*u
            t6 = t1*t5
            t7 = 404.0*v
            t8 = -t7 - 50.0*psi_dot
            t9 = t0*t5
            values = [
                t2,
                290.0*t4 + 404.0*t3,
                -t6 + t0*t8,
                -404.0*t4 - 290.0*t3,
                -t2,
                t9 + t1*t8,
                t6 + t0*t7,
                -t9 + 404.0*t1*v,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("C_eta", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, eta_dot,), n, batched = _prepare(
        "C_eta",
        [("eta", eta, 3), ("eta_dot", eta_dot, 3)],
        [],
    )
    psi = eta[:, 2]
    x_dot = eta_dot[:, 0]
    y_dot = eta_dot[:, 1]
    psi_dot = eta_dot[:, 2]
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    u = t0*x_dot + t1*y_dot
    v = t0*y_dot - t1*x_dot
    t2 = 114.0*psi_dot*t0*t1
    t3 = psi_dot*t1*t1
    t4 = psi_dot*t0*t0
    t5 = 290.0*u
    t6 = t1*t5
    t7 = 404.0*v
    t8 = -t7 - 50.0*psi_dot
    t9 = t0*t5
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = t2
    out[:, 0, 1] = 290.0*t4 + 404.0*t3
    out[:, 0, 2] = -t6 + t0*t8
    out[:, 1, 0] = -404.0*t4 - 290.0*t3
    out[:, 1, 1] = -t2
    out[:, 1, 2] = t9 + t1*t8
    out[:, 2, 0] = t6 + t0*t7
    out[:, 2, 1] = -t9 + 404.0*t1*v
    _check_result("C_eta", out)
    return out if batched else out[0]


def D_eta(eta, eta_dot):
    """inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.

    Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 7 add/sub, 16 mul, 0 div, 4 calls.
    """
    point = _point(
        [(eta, 3), (eta_dot, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, x_dot, y_dot, _,) = point
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            u = t0*x_dot + t1*y_dot
            v = t0*y_dot - t1*x_dot
            t2 = t1*t1
            t3 = 164.0*abs(u) + 613.0
            t4 = t0*t0
            t5 = 268.0*abs(v) + 95.0
            t6 = t0*t1*t5 - t0*t1*t3
            values = [
                t2*t3 + t4*t5,
                t6,
                0.0,
                t6,
                t2*t5 + t3*t4,
                0.0,
                0.0,
                0.0,
                105.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("D_eta", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, eta_dot,), n, batched = _prepare(
        "D_eta",
        [("eta", eta, 3), ("eta_dot", eta_dot, 3)],
        [],
    )
    psi = eta[:, 2]
    x_dot = eta_dot[:, 0]
    y_dot = eta_dot[:, 1]
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    u = t0*x_dot + t1*y_dot
    v = t0*y_dot - t1*x_dot
    t2 = t1*t1
    t3 = 164.0*np.abs(u) + 613.0
    t4 = t0*t0
    t5 = 268.0*np.abs(v) + 95.0
    t6 = t0*t1*t5 - t0*t1*t3
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = t2*t3 + t4*t5
    out[:, 0, 1] = t6
    out[:, 1, 0] = t6
    out[:, 1, 1] = t2*t5 + t3*t4
    out[:, 2, 2] = 105.0
    _check_result("D_eta", out)
    return out if batched else out[0]


def g_eta(eta):
    """inertial restoring vector J^-T g = dP/deta.

    Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.

    Returns:
        array of shape (3,) (batch axis first for a batch); {n} coordinates eta; N and N m per rad.

    Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 calls.
    """
    point = _point(
        [(eta, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, _,) = point
            values = [
                0.0,
                0.0,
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
        [("eta", eta, 3)],
        [],
    )
    out = np.zeros((n, 3))
    _check_result("g_eta", out)
    return out if batched else out[0]


def S_L_christoffel(eta, eta_dot):
    """skew matrix from the Christoffel symbols of M_eta.

    Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 5 add/sub, 11 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 3), (eta_dot, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, x_dot, y_dot, psi_dot,) = point
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            u = t0*x_dot + t1*y_dot
            v = t0*y_dot - t1*x_dot
            t2 = 57.0*u
            t3 = 25.0*psi_dot + 57.0*v
            t4 = t1*t2 - t0*t3
            t5 = t0*t2 + t1*t3
            values = [
                0.0,
                0.0,
                t4,
                0.0,
                0.0,
                -t5,
                -t4,
                t5,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("S_L_christoffel", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, eta_dot,), n, batched = _prepare(
        "S_L_christoffel",
        [("eta", eta, 3), ("eta_dot", eta_dot, 3)],
        [],
    )
    psi = eta[:, 2]
    x_dot = eta_dot[:, 0]
    y_dot = eta_dot[:, 1]
    psi_dot = eta_dot[:, 2]
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    u = t0*x_dot + t1*y_dot
    v = t0*y_dot - t1*x_dot
    t2 = 57.0*u
    t3 = 25.0*psi_dot + 57.0*v
    t4 = t1*t2 - t0*t3
    t5 = t0*t2 + t1*t3
    out = np.zeros((n, 3, 3))
    out[:, 0, 2] = t4
    out[:, 1, 2] = -t5
    out[:, 2, 0] = -t4
    out[:, 2, 1] = t5
    _check_result("S_L_christoffel", out)
    return out if batched else out[0]


def S_L_alt(eta, eta_dot):
    """alternative skew matrix printed after eq:SlLagrangian.

    Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        eta_dot: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 11 add/sub, 21 mul, 0 div, 2 calls.
    """
    point = _point(
        [(eta, 3), (eta_dot, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, x_dot, y_dot, psi_dot,) = point
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            u = t0*x_dot + t1*y_dot
            v = t0*y_dot - t1*x_dot
            t2 = 347.0*psi_dot
            t3 = t2*t0*t0 + t2*t1*t1
            t4 = 25.0*psi_dot
            t5 = t0*t4
            t6 = 290.0*u
            t7 = t1*t6
            t8 = 50.0*psi_dot + 404.0*v
            t9 = -t8
            t10 = t0*t6 + t1*t4
            values = [
                0.0,
                t3,
                t5 - t7 + t0*t9,
                -t3,
                0.0,
                t10 + t1*t9,
                t7 - t5 + t0*t8,
                -t10 + t1*t8,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("S_L_alt", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, eta_dot,), n, batched = _prepare(
        "S_L_alt",
        [("eta", eta, 3), ("eta_dot", eta_dot, 3)],
        [],
    )
    psi = eta[:, 2]
    x_dot = eta_dot[:, 0]
    y_dot = eta_dot[:, 1]
    psi_dot = eta_dot[:, 2]
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    u = t0*x_dot + t1*y_dot
    v = t0*y_dot - t1*x_dot
    t2 = 347.0*psi_dot
    t3 = t2*t0*t0 + t2*t1*t1
    t4 = 25.0*psi_dot
    t5 = t0*t4
    t6 = 290.0*u
    t7 = t1*t6
    t8 = 50.0*psi_dot + 404.0*v
    t9 = -t8
    t10 = t0*t6 + t1*t4
    out = np.zeros((n, 3, 3))
    out[:, 0, 1] = t3
    out[:, 0, 2] = t5 - t7 + t0*t9
    out[:, 1, 0] = -t3
    out[:, 1, 2] = t10 + t1*t9
    out[:, 2, 0] = t7 - t5 + t0*t8
    out[:, 2, 1] = -t10 + t1*t8
    _check_result("S_L_alt", out)
    return out if batched else out[0]


def L(eta, p):
    """interconnection-dissipation block L(eta, p) of the inertial pH model.

    Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 798 add/sub, 327 mul, 0 div, 10 calls.
    """
    point = _point(
        [(eta, 3), (p, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, p_n1, p_n2, p_n3,) = point
            (_, _, _,), (u, v, r,) = _dw_block_point([psi], [p_n1, p_n2, p_n3])
            t0 = math.cos(psi)
            t1 = t0*u
            t2 = math.sin(psi)
            t3 = t2*u
            t4 = t2*t2
            t5 = 164.0*abs(u) + 613.0
            t6 = t0*t0
            t7 = 268.0*abs(v) + 95.0
            t8 = t0*t2*t7 - t0*t2*t5
            t9 = 290.0*t3
            t10 = 50.0*r + 404.0*v
            t11 = -t10
            t12 = p_n1*t0 + p_n2*t2
            t13 = t12*t2
            t14 = p_n2*t0 - p_n1*t2
            t15 = t0*t14
            t16 = 290.0*t1 + t14*t2 - t0*t12
            values = [
                t4*t5 + t6*t7,
                t8,
                t13 + t15 - t9 + t0*t11,
                t8,
                t4*t7 + t5*t6,
                t16 + t11*t2,
                t9 - t13 - t15 + t0*t10,
                -t16 + t10*t2,
                105.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("L", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, p,), n, batched = _prepare(
        "L",
        [("eta", eta, 3), ("p", p, 3)],
        [],
    )
    psi = eta[:, 2]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    (_, _, _,), (u, v, r,) = _dw_block([psi], [p_n1, p_n2, p_n3])
    t0 = np.cos(psi)
    t1 = t0*u
    t2 = np.sin(psi)
    t3 = t2*u
    t4 = t2*t2
    t5 = 164.0*np.abs(u) + 613.0
    t6 = t0*t0
    t7 = 268.0*np.abs(v) + 95.0
    t8 = t0*t2*t7 - t0*t2*t5
    t9 = 290.0*t3
    t10 = 50.0*r + 404.0*v
    t11 = -t10
    t12 = p_n1*t0 + p_n2*t2
    t13 = t12*t2
    t14 = p_n2*t0 - p_n1*t2
    t15 = t0*t14
    t16 = 290.0*t1 + t14*t2 - t0*t12
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = t4*t5 + t6*t7
    out[:, 0, 1] = t8
    out[:, 0, 2] = t13 + t15 - t9 + t0*t11
    out[:, 1, 0] = t8
    out[:, 1, 1] = t4*t7 + t5*t6
    out[:, 1, 2] = t16 + t11*t2
    out[:, 2, 0] = t9 - t13 - t15 + t0*t10
    out[:, 2, 1] = -t16 + t10*t2
    out[:, 2, 2] = 105.0
    _check_result("L", out)
    return out if batched else out[0]


def E(eta, p):
    """E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).

    Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 787 add/sub, 315 mul, 0 div, 8 calls.
    """
    point = _point(
        [(eta, 3), (p, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, p_n1, p_n2, p_n3,) = point
            (p_b1, p_b2, _,), (_, _, r,) = _dw_block_point([psi], [p_n1, p_n2, p_n3])
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            t2 = 114.0*r*t0*t1
            t3 = r*t1*t1
            t4 = r*t0*t0
            t5 = p_b1*t1
            t6 = -p_b2 + 50.0*r
            t7 = p_b1*t0
            values = [
                -t2,
                290.0*t3 + 404.0*t4,
                -t5 + t0*t6,
                -404.0*t3 - 290.0*t4,
                t2,
                t7 + t1*t6,
                t5 + p_b2*t0,
                -t7 + p_b2*t1,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("E", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, p,), n, batched = _prepare(
        "E",
        [("eta", eta, 3), ("p", p, 3)],
        [],
    )
    psi = eta[:, 2]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    (p_b1, p_b2, _,), (_, _, r,) = _dw_block([psi], [p_n1, p_n2, p_n3])
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    t2 = 114.0*r*t0*t1
    t3 = r*t1*t1
    t4 = r*t0*t0
    t5 = p_b1*t1
    t6 = -p_b2 + 50.0*r
    t7 = p_b1*t0
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = -t2
    out[:, 0, 1] = 290.0*t3 + 404.0*t4
    out[:, 0, 2] = -t5 + t0*t6
    out[:, 1, 0] = -404.0*t3 - 290.0*t4
    out[:, 1, 1] = t2
    out[:, 1, 2] = t7 + t1*t6
    out[:, 2, 0] = t5 + p_b2*t0
    out[:, 2, 1] = -t7 + p_b2*t1
    _check_result("E", out)
    return out if batched else out[0]


def S_H(eta, p):
    """skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).

    Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 786 add/sub, 309 mul, 0 div, 8 calls.
    """
    point = _point(
        [(eta, 3), (p, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, p_n1, p_n2, p_n3,) = point
            (p_b1, p_b2, _,), (_, _, r,) = _dw_block_point([psi], [p_n1, p_n2, p_n3])
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            t2 = 347.0*r
            t3 = t2*t0*t0 + t2*t1*t1
            t4 = p_b1*t1
            t5 = p_b2 - 25.0*r
            t6 = -t5
            t7 = p_b1*t0
            values = [
                0.0,
                t3,
                -t4 + t0*t6,
                -t3,
                0.0,
                t7 + t1*t6,
                t4 + t0*t5,
                -t7 + t1*t5,
                0.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("S_H", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, p,), n, batched = _prepare(
        "S_H",
        [("eta", eta, 3), ("p", p, 3)],
        [],
    )
    psi = eta[:, 2]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    (p_b1, p_b2, _,), (_, _, r,) = _dw_block([psi], [p_n1, p_n2, p_n3])
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    t2 = 347.0*r
    t3 = t2*t0*t0 + t2*t1*t1
    t4 = p_b1*t1
    t5 = p_b2 - 25.0*r
    t6 = -t5
    t7 = p_b1*t0
    out = np.zeros((n, 3, 3))
    out[:, 0, 1] = t3
    out[:, 0, 2] = -t4 + t0*t6
    out[:, 1, 0] = -t3
    out[:, 1, 2] = t7 + t1*t6
    out[:, 2, 0] = t4 + t0*t5
    out[:, 2, 1] = -t7 + t1*t5
    _check_result("S_H", out)
    return out if batched else out[0]


def D_H(eta, p):
    """D^H = D_eta(eta, M_eta^-1 p).

    Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (3, 3) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 785 add/sub, 309 mul, 0 div, 10 calls.
    """
    point = _point(
        [(eta, 3), (p, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, p_n1, p_n2, p_n3,) = point
            (_, _, _,), (u, v, _,) = _dw_block_point([psi], [p_n1, p_n2, p_n3])
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            t2 = t1*t1
            t3 = 164.0*abs(u) + 613.0
            t4 = t0*t0
            t5 = 268.0*abs(v) + 95.0
            t6 = t0*t1*t5 - t0*t1*t3
            values = [
                t2*t3 + t4*t5,
                t6,
                0.0,
                t6,
                t2*t5 + t3*t4,
                0.0,
                0.0,
                0.0,
                105.0,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("D_H", np.array(values))
            return np.array(values).reshape(3, 3)
    (eta, p,), n, batched = _prepare(
        "D_H",
        [("eta", eta, 3), ("p", p, 3)],
        [],
    )
    psi = eta[:, 2]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    (_, _, _,), (u, v, _,) = _dw_block([psi], [p_n1, p_n2, p_n3])
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    t2 = t1*t1
    t3 = 164.0*np.abs(u) + 613.0
    t4 = t0*t0
    t5 = 268.0*np.abs(v) + 95.0
    t6 = t0*t1*t5 - t0*t1*t3
    out = np.zeros((n, 3, 3))
    out[:, 0, 0] = t2*t3 + t4*t5
    out[:, 0, 1] = t6
    out[:, 1, 0] = t6
    out[:, 1, 1] = t2*t5 + t3*t4
    out[:, 2, 2] = 105.0
    _check_result("D_H", out)
    return out if batched else out[0]


def H_body(eta, p_b):
    """Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).

    Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        p_b: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]; shape (3,) or with a batch axis first.

    Returns:
        float (batch axis first for a batch); J (joule).

    Cost after CSE: 78 add/sub, 41 mul, 0 div, 0 calls.
    """
    point = _point(
        [(eta, 3), (p_b, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, _, p_b1, p_b2, p_b3,) = point
            (_, _, _,), (u, v, r,) = _dw_block_point(None, [p_b1, p_b2, p_b3])
            values = [
                0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("H_body", np.array(values))
            return np.float64(values[0])
    (eta, p_b,), n, batched = _prepare(
        "H_body",
        [("eta", eta, 3), ("p_b", p_b, 3)],
        [],
    )
    p_b1 = p_b[:, 0]
    p_b2 = p_b[:, 1]
    p_b3 = p_b[:, 2]
    (_, _, _,), (u, v, r,) = _dw_block(None, [p_b1, p_b2, p_b3])
    out = np.zeros((n))
    out[:] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r
    _check_result("H_body", out)
    return out if batched else out[0]


def H_inertial(eta, p):
    """Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).

    Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]; shape (3,) or with a batch axis first.

    Returns:
        float (batch axis first for a batch); J (joule).

    Cost after CSE: 782 add/sub, 303 mul, 0 div, 6 calls.
    """
    point = _point(
        [(eta, 3), (p, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, p_n1, p_n2, p_n3,) = point
            (p_b1, p_b2, p_b3,), (u, v, r,) = _dw_block_point([psi], [p_n1, p_n2, p_n3])
            values = [
                0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("H_inertial", np.array(values))
            return np.float64(values[0])
    (eta, p,), n, batched = _prepare(
        "H_inertial",
        [("eta", eta, 3), ("p", p, 3)],
        [],
    )
    psi = eta[:, 2]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    (p_b1, p_b2, p_b3,), (u, v, r,) = _dw_block([psi], [p_n1, p_n2, p_n3])
    out = np.zeros((n))
    out[:] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r
    _check_result("H_inertial", out)
    return out if batched else out[0]


def f_body(eta, p_b, tau):
    """vector field [eta_dot; p_b_dot] of the body pH model.

    Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        p_b: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]; shape (3,) or with a batch axis first.
        tau: force and moment tau in {b} [N, N, N m]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (6,) (batch axis first for a batch); eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m).

    Cost after CSE: 87 add/sub, 48 mul, 0 div, 4 calls.
    """
    point = _point(
        [(eta, 3), (p_b, 3), (tau, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, p_b1, p_b2, p_b3, tau1, tau2, tau3,) = point
            (_, _, _,), (u, v, r,) = _dw_block_point(None, [p_b1, p_b2, p_b3])
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            values = [
                t0*u - t1*v,
                t0*v + t1*u,
                r,
                tau1 + p_b2*r - u*(268.0*abs(v) + 95.0),
                tau2 - p_b1*r - v*(164.0*abs(u) + 613.0),
                tau3 - 105.0*r + p_b1*v - p_b2*u,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("f_body", np.array(values))
            return np.array(values)
    (eta, p_b, tau,), n, batched = _prepare(
        "f_body",
        [("eta", eta, 3), ("p_b", p_b, 3), ("tau", tau, 3)],
        [],
    )
    psi = eta[:, 2]
    p_b1 = p_b[:, 0]
    p_b2 = p_b[:, 1]
    p_b3 = p_b[:, 2]
    tau1 = tau[:, 0]
    tau2 = tau[:, 1]
    tau3 = tau[:, 2]
    (_, _, _,), (u, v, r,) = _dw_block(None, [p_b1, p_b2, p_b3])
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    out = np.zeros((n, 6))
    out[:, 0] = t0*u - t1*v
    out[:, 1] = t0*v + t1*u
    out[:, 2] = r
    out[:, 3] = tau1 + p_b2*r - u*(268.0*np.abs(v) + 95.0)
    out[:, 4] = tau2 - p_b1*r - v*(164.0*np.abs(u) + 613.0)
    out[:, 5] = tau3 - 105.0*r + p_b1*v - p_b2*u
    _check_result("f_body", out)
    return out if batched else out[0]


def f_inertial(eta, p, tau):
    """vector field [eta_dot; p_dot] of the inertial pH model.

    Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        p: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]; shape (3,) or with a batch axis first.
        tau: force and moment tau in {b} [N, N, N m]; shape (3,) or with a batch axis first.

    Returns:
        array of shape (6,) (batch axis first for a batch); eta_dot and p_dot in {n} coordinates.

    Cost after CSE: 813 add/sub, 344 mul, 0 div, 10 calls.
    """
    point = _point(
        [(eta, 3), (p, 3), (tau, 3)],
        [],
    )
    if point is not None:
        try:
            (_, _, psi, p_n1, p_n2, p_n3, tau1, tau2, tau3,) = point
            (_, _, _,), (u, v, r,) = _dw_block_point([psi], [p_n1, p_n2, p_n3])
            t0 = math.cos(psi)
            t1 = t0*u
            t2 = math.sin(psi)
            x_dot = t1 - t2*v
            t3 = t2*u
            y_dot = t3 + t0*v
            t4 = t2*t2
            t5 = 164.0*abs(u) + 613.0
            t6 = t0*t0
            t7 = 268.0*abs(v) + 95.0
            t8 = t0*t2*t7 - t0*t2*t5
            t9 = 290.0*t3
            t10 = 50.0*r + 404.0*v
            t11 = -t10
            t12 = p_n1*t0 + p_n2*t2
            t13 = t12*t2
            t14 = p_n2*t0 - p_n1*t2
            t15 = t0*t14
            t16 = 290.0*t1 + t14*t2 - t0*t12
            values = [
                x_dot,
                y_dot,
                r,
                t0*tau1 - r*(t13 + t15 - t9 + t0*t11) - t2*tau2 - t8*y_dot - x_dot*(t4*t5 + t6*t7),
                t0*tau2 + t2*tau1 - r*(t16 + t11*t2) - t8*x_dot - y_dot*(t4*t7 + t5*t6),
                tau3 - 105.0*r + t12*v - t14*u - x_dot*(t9 - t13 - t15 + t0*t10) - y_dot*(-t16 + t10*t2),
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("f_inertial", np.array(values))
            return np.array(values)
    (eta, p, tau,), n, batched = _prepare(
        "f_inertial",
        [("eta", eta, 3), ("p", p, 3), ("tau", tau, 3)],
        [],
    )
    psi = eta[:, 2]
    p_n1 = p[:, 0]
    p_n2 = p[:, 1]
    p_n3 = p[:, 2]
    tau1 = tau[:, 0]
    tau2 = tau[:, 1]
    tau3 = tau[:, 2]
    (_, _, _,), (u, v, r,) = _dw_block([psi], [p_n1, p_n2, p_n3])
    t0 = np.cos(psi)
    t1 = t0*u
    t2 = np.sin(psi)
    x_dot = t1 - t2*v
    t3 = t2*u
    y_dot = t3 + t0*v
    t4 = t2*t2
    t5 = 164.0*np.abs(u) + 613.0
    t6 = t0*t0
    t7 = 268.0*np.abs(v) + 95.0
    t8 = t0*t2*t7 - t0*t2*t5
    t9 = 290.0*t3
    t10 = 50.0*r + 404.0*v
    t11 = -t10
    t12 = p_n1*t0 + p_n2*t2
    t13 = t12*t2
    t14 = p_n2*t0 - p_n1*t2
    t15 = t0*t14
    t16 = 290.0*t1 + t14*t2 - t0*t12
    out = np.zeros((n, 6))
    out[:, 0] = x_dot
    out[:, 1] = y_dot
    out[:, 2] = r
    out[:, 3] = t0*tau1 - r*(t13 + t15 - t9 + t0*t11) - t2*tau2 - t8*y_dot - x_dot*(t4*t5 + t6*t7)
    out[:, 4] = t0*tau2 + t2*tau1 - r*(t16 + t11*t2) - t8*x_dot - y_dot*(t4*t7 + t5*t6)
    out[:, 5] = tau3 - 105.0*r + t12*v - t14*u - x_dot*(t9 - t13 - t15 + t0*t10) - y_dot*(-t16 + t10*t2)
    _check_result("f_inertial", out)
    return out if batched else out[0]


def tau_body(eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda=None, Pi=None, Kd=None):
    """body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).

    Paper: eq:controlaw1. Body-frame v-dPBC tracking law (Proposition 3, Corollary 1), corrected: body-frame force tau.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        nu: body velocity nu in {b} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.
        eta_d: desired pose, same units and frame as eta (angles need not be wrapped); shape (3,) or with a batch axis first.
        eta_d_dot: desired velocity d eta_d/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.
        eta_d_ddot: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]; shape (3,) or with a batch axis first.
        Lambda: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Lambda"].
        Pi: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Pi"].
        Kd: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Kd"].

    Returns:
        array of shape (3,) (batch axis first for a batch); body-frame force and moment tau in {b}; N and N m.

    Cost after CSE: 70 add/sub, 73 mul, 0 div, 5 calls.
    """
    if Lambda is None:
        Lambda = DEFAULT_GAINS["Lambda"]
    if Pi is None:
        Pi = DEFAULT_GAINS["Pi"]
    if Kd is None:
        Kd = DEFAULT_GAINS["Kd"]
    point = _point(
        [(eta, 3), (nu, 3), (eta_d, 3), (eta_d_dot, 3), (eta_d_ddot, 3)],
        [Lambda, Pi, Kd],
    )
    if point is not None:
        try:
            (x, y, psi, u, v, r, eta_d1, eta_d2, eta_d3, eta_d_dot1, eta_d_dot2, eta_d_dot3, eta_d_ddot1, eta_d_ddot2, eta_d_ddot3, Lambda_11, Lambda_12, Lambda_13, Lambda_21, Lambda_22, Lambda_23, Lambda_31, Lambda_32, Lambda_33, Pi_11, Pi_12, Pi_13, Pi_21, Pi_22, Pi_23, Pi_31, Pi_32, Pi_33, Kd_11, Kd_12, Kd_13, Kd_21, Kd_22, Kd_23, Kd_31, Kd_32, Kd_33,) = point
            e1 = x - eta_d1
            e2 = y - eta_d2
            e3 = psi - eta_d3 - 6.283185307179586*_floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
            v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
            v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
            v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            nu_r1 = t0*v_ref1 + t1*v_ref2
            nu_r2 = t0*v_ref2 - t1*v_ref1
            eta_dot_m1 = t0*u - t1*v
            eta_dot_m2 = t0*v + t1*u
            e_dot1 = eta_dot_m1 - eta_d_dot1
            e_dot2 = eta_dot_m2 - eta_d_dot2
            e_dot3 = r - eta_d_dot3
            t2 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
            t3 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
            nu_r_dot1 = nu_r2*r + t0*t2 + t1*t3
            nu_r_dot2 = t0*t3 - nu_r1*r - t1*t2
            nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
            p_m1 = 290.0*u
            p_m2 = 50.0*r + 404.0*v
            w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3
            w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3
            w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3
            tau_fb1 = t0*w_fb1 + t1*w_fb2
            tau_fb2 = t0*w_fb2 - t1*w_fb1
            t4 = u - nu_r1
            t5 = v - nu_r2
            t6 = r - v_ref3
            values = [
                tau_fb1 + 290.0*nu_r_dot1 + nu_r1*(268.0*abs(v) + 95.0) - Kd_11*t4 - Kd_12*t5 - Kd_13*t6 - p_m2*v_ref3,
                tau_fb2 + 50.0*nu_r_dot3 + 404.0*nu_r_dot2 + nu_r2*(164.0*abs(u) + 613.0) + p_m1*v_ref3 - Kd_21*t4 - Kd_22*t5 - Kd_23*t6,
                w_fb3 + 50.0*nu_r_dot2 + 105.0*v_ref3 + 132.0*nu_r_dot3 + nu_r1*p_m2 - Kd_31*t4 - Kd_32*t5 - Kd_33*t6 - nu_r2*p_m1,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("tau_body", np.array(values))
            return np.array(values)
    (eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd,), n, batched = _prepare(
        "tau_body",
        [("eta", eta, 3), ("nu", nu, 3), ("eta_d", eta_d, 3), ("eta_d_dot", eta_d_dot, 3), ("eta_d_ddot", eta_d_ddot, 3)],
        [("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd)],
    )
    x = eta[:, 0]
    y = eta[:, 1]
    psi = eta[:, 2]
    u = nu[:, 0]
    v = nu[:, 1]
    r = nu[:, 2]
    eta_d1 = eta_d[:, 0]
    eta_d2 = eta_d[:, 1]
    eta_d3 = eta_d[:, 2]
    eta_d_dot1 = eta_d_dot[:, 0]
    eta_d_dot2 = eta_d_dot[:, 1]
    eta_d_dot3 = eta_d_dot[:, 2]
    eta_d_ddot1 = eta_d_ddot[:, 0]
    eta_d_ddot2 = eta_d_ddot[:, 1]
    eta_d_ddot3 = eta_d_ddot[:, 2]
    Lambda_11 = Lambda[:, 0]
    Lambda_12 = Lambda[:, 1]
    Lambda_13 = Lambda[:, 2]
    Lambda_21 = Lambda[:, 3]
    Lambda_22 = Lambda[:, 4]
    Lambda_23 = Lambda[:, 5]
    Lambda_31 = Lambda[:, 6]
    Lambda_32 = Lambda[:, 7]
    Lambda_33 = Lambda[:, 8]
    Pi_11 = Pi[:, 0]
    Pi_12 = Pi[:, 1]
    Pi_13 = Pi[:, 2]
    Pi_21 = Pi[:, 3]
    Pi_22 = Pi[:, 4]
    Pi_23 = Pi[:, 5]
    Pi_31 = Pi[:, 6]
    Pi_32 = Pi[:, 7]
    Pi_33 = Pi[:, 8]
    Kd_11 = Kd[:, 0]
    Kd_12 = Kd[:, 1]
    Kd_13 = Kd[:, 2]
    Kd_21 = Kd[:, 3]
    Kd_22 = Kd[:, 4]
    Kd_23 = Kd[:, 5]
    Kd_31 = Kd[:, 6]
    Kd_32 = Kd[:, 7]
    Kd_33 = Kd[:, 8]
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = psi - eta_d3 - 6.283185307179586*np.floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    nu_r1 = t0*v_ref1 + t1*v_ref2
    nu_r2 = t0*v_ref2 - t1*v_ref1
    eta_dot_m1 = t0*u - t1*v
    eta_dot_m2 = t0*v + t1*u
    e_dot1 = eta_dot_m1 - eta_d_dot1
    e_dot2 = eta_dot_m2 - eta_d_dot2
    e_dot3 = r - eta_d_dot3
    t2 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t3 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = nu_r2*r + t0*t2 + t1*t3
    nu_r_dot2 = t0*t3 - nu_r1*r - t1*t2
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    p_m1 = 290.0*u
    p_m2 = 50.0*r + 404.0*v
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3
    tau_fb1 = t0*w_fb1 + t1*w_fb2
    tau_fb2 = t0*w_fb2 - t1*w_fb1
    t4 = u - nu_r1
    t5 = v - nu_r2
    t6 = r - v_ref3
    out = np.zeros((n, 3))
    out[:, 0] = tau_fb1 + 290.0*nu_r_dot1 + nu_r1*(268.0*np.abs(v) + 95.0) - Kd_11*t4 - Kd_12*t5 - Kd_13*t6 - p_m2*v_ref3
    out[:, 1] = tau_fb2 + 50.0*nu_r_dot3 + 404.0*nu_r_dot2 + nu_r2*(164.0*np.abs(u) + 613.0) + p_m1*v_ref3 - Kd_21*t4 - Kd_22*t5 - Kd_23*t6
    out[:, 2] = w_fb3 + 50.0*nu_r_dot2 + 105.0*v_ref3 + 132.0*nu_r_dot3 + nu_r1*p_m2 - Kd_31*t4 - Kd_32*t5 - Kd_33*t6 - nu_r2*p_m1
    _check_result("tau_body", out)
    return out if batched else out[0]


def tau_inertial(eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda=None, Pi=None, Kd=None):
    """inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.

    Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC tracking law (Proposition 4, Corollary 2), corrected: body-frame force tau = J^T tau_eta.

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        nu: body velocity nu in {b} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.
        eta_d: desired pose, same units and frame as eta (angles need not be wrapped); shape (3,) or with a batch axis first.
        eta_d_dot: desired velocity d eta_d/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.
        eta_d_ddot: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]; shape (3,) or with a batch axis first.
        Lambda: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Lambda"].
        Pi: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Pi"].
        Kd: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Kd"].

    Returns:
        array of shape (3,) (batch axis first for a batch); body-frame force and moment tau in {b}; N and N m.

    Cost after CSE: 70 add/sub, 73 mul, 0 div, 5 calls.
    """
    if Lambda is None:
        Lambda = DEFAULT_GAINS["Lambda"]
    if Pi is None:
        Pi = DEFAULT_GAINS["Pi"]
    if Kd is None:
        Kd = DEFAULT_GAINS["Kd"]
    point = _point(
        [(eta, 3), (nu, 3), (eta_d, 3), (eta_d_dot, 3), (eta_d_ddot, 3)],
        [Lambda, Pi, Kd],
    )
    if point is not None:
        try:
            (x, y, psi, u, v, r, eta_d1, eta_d2, eta_d3, eta_d_dot1, eta_d_dot2, eta_d_dot3, eta_d_ddot1, eta_d_ddot2, eta_d_ddot3, Lambda_11, Lambda_12, Lambda_13, Lambda_21, Lambda_22, Lambda_23, Lambda_31, Lambda_32, Lambda_33, Pi_11, Pi_12, Pi_13, Pi_21, Pi_22, Pi_23, Pi_31, Pi_32, Pi_33, Kd_11, Kd_12, Kd_13, Kd_21, Kd_22, Kd_23, Kd_31, Kd_32, Kd_33,) = point
            e1 = x - eta_d1
            e2 = y - eta_d2
            e3 = psi - eta_d3 - 6.283185307179586*_floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
            v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
            v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
            v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            x_dot = t0*u - t1*v
            y_dot = t0*v + t1*u
            t2 = -x_dot
            e_dot1 = -eta_d_dot1 - t2
            t3 = -y_dot
            e_dot2 = -eta_d_dot2 - t3
            e_dot3 = r - eta_d_dot3
            nu_r1 = t0*v_ref1 + t1*v_ref2
            nu_r2 = t0*v_ref2 - t1*v_ref1
            t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
            t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
            nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5
            nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4
            nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
            t6 = 50.0*r + 404.0*v
            t7 = -t2 - v_ref1
            t8 = -t3 - v_ref2
            t9 = r - v_ref3
            t10 = -Kd_11*t7 - Kd_12*t8 - Kd_13*t9 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3
            t11 = -Kd_21*t7 - Kd_22*t8 - Kd_23*t9 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3
            t12 = 290.0*u
            values = [
                290.0*nu_r_dot1 + nu_r1*(268.0*abs(v) + 95.0) + t0*t10 + t1*t11 - t6*v_ref3,
                50.0*nu_r_dot3 + 404.0*nu_r_dot2 + nu_r2*(164.0*abs(u) + 613.0) + t0*t11 + t12*v_ref3 - t1*t10,
                50.0*nu_r_dot2 + 105.0*v_ref3 + 132.0*nu_r_dot3 + nu_r1*t6 - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r2*t12,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("tau_inertial", np.array(values))
            return np.array(values)
    (eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd,), n, batched = _prepare(
        "tau_inertial",
        [("eta", eta, 3), ("nu", nu, 3), ("eta_d", eta_d, 3), ("eta_d_dot", eta_d_dot, 3), ("eta_d_ddot", eta_d_ddot, 3)],
        [("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd)],
    )
    x = eta[:, 0]
    y = eta[:, 1]
    psi = eta[:, 2]
    u = nu[:, 0]
    v = nu[:, 1]
    r = nu[:, 2]
    eta_d1 = eta_d[:, 0]
    eta_d2 = eta_d[:, 1]
    eta_d3 = eta_d[:, 2]
    eta_d_dot1 = eta_d_dot[:, 0]
    eta_d_dot2 = eta_d_dot[:, 1]
    eta_d_dot3 = eta_d_dot[:, 2]
    eta_d_ddot1 = eta_d_ddot[:, 0]
    eta_d_ddot2 = eta_d_ddot[:, 1]
    eta_d_ddot3 = eta_d_ddot[:, 2]
    Lambda_11 = Lambda[:, 0]
    Lambda_12 = Lambda[:, 1]
    Lambda_13 = Lambda[:, 2]
    Lambda_21 = Lambda[:, 3]
    Lambda_22 = Lambda[:, 4]
    Lambda_23 = Lambda[:, 5]
    Lambda_31 = Lambda[:, 6]
    Lambda_32 = Lambda[:, 7]
    Lambda_33 = Lambda[:, 8]
    Pi_11 = Pi[:, 0]
    Pi_12 = Pi[:, 1]
    Pi_13 = Pi[:, 2]
    Pi_21 = Pi[:, 3]
    Pi_22 = Pi[:, 4]
    Pi_23 = Pi[:, 5]
    Pi_31 = Pi[:, 6]
    Pi_32 = Pi[:, 7]
    Pi_33 = Pi[:, 8]
    Kd_11 = Kd[:, 0]
    Kd_12 = Kd[:, 1]
    Kd_13 = Kd[:, 2]
    Kd_21 = Kd[:, 3]
    Kd_22 = Kd[:, 4]
    Kd_23 = Kd[:, 5]
    Kd_31 = Kd[:, 6]
    Kd_32 = Kd[:, 7]
    Kd_33 = Kd[:, 8]
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = psi - eta_d3 - 6.283185307179586*np.floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    x_dot = t0*u - t1*v
    y_dot = t0*v + t1*u
    t2 = -x_dot
    e_dot1 = -eta_d_dot1 - t2
    t3 = -y_dot
    e_dot2 = -eta_d_dot2 - t3
    e_dot3 = r - eta_d_dot3
    nu_r1 = t0*v_ref1 + t1*v_ref2
    nu_r2 = t0*v_ref2 - t1*v_ref1
    t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5
    nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    t6 = 50.0*r + 404.0*v
    t7 = -t2 - v_ref1
    t8 = -t3 - v_ref2
    t9 = r - v_ref3
    t10 = -Kd_11*t7 - Kd_12*t8 - Kd_13*t9 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    t11 = -Kd_21*t7 - Kd_22*t8 - Kd_23*t9 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    t12 = 290.0*u
    out = np.zeros((n, 3))
    out[:, 0] = 290.0*nu_r_dot1 + nu_r1*(268.0*np.abs(v) + 95.0) + t0*t10 + t1*t11 - t6*v_ref3
    out[:, 1] = 50.0*nu_r_dot3 + 404.0*nu_r_dot2 + nu_r2*(164.0*np.abs(u) + 613.0) + t0*t11 + t12*v_ref3 - t1*t10
    out[:, 2] = 50.0*nu_r_dot2 + 105.0*v_ref3 + 132.0*nu_r_dot3 + nu_r1*t6 - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r2*t12
    _check_result("tau_inertial", out)
    return out if batched else out[0]


def tau_body_integral(eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda=None, Pi=None, Kd=None, Ki=None):
    """body-frame tracking law with integral action, tau = tau_body - J^T Ki z, and the integrator rate (docs/integral-action.md).

    Paper: eq:controlaw1. Body-frame v-dPBC law with integral action (extends eq. controlaw1): [tau; z_dot].

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        nu: body velocity nu in {b} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.
        eta_d: desired pose, same units and frame as eta (angles need not be wrapped); shape (3,) or with a batch axis first.
        eta_d_dot: desired velocity d eta_d/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.
        eta_d_ddot: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]; shape (3,) or with a batch axis first.
        z: integrator state z in {n} [m, m, rad], owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md); shape (3,) or with a batch axis first.
        Lambda: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Lambda"].
        Pi: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Pi"].
        Kd: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Kd"].
        Ki: integral gain Ki (symmetric positive definite); Ki z is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Ki"].

    Returns:
        (tau, z_dot), each an array of shape (3,) (batch axis first for a batch):
        tau: body-frame force and moment tau in {b}; N and N m.
        z_dot: integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s.

    Cost after CSE: 85 add/sub, 87 mul, 0 div, 5 calls.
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
        [(eta, 3), (nu, 3), (eta_d, 3), (eta_d_dot, 3), (eta_d_ddot, 3), (z, 3)],
        [Lambda, Pi, Kd, Ki],
    )
    if point is not None:
        try:
            (x, y, psi, u, v, r, eta_d1, eta_d2, eta_d3, eta_d_dot1, eta_d_dot2, eta_d_dot3, eta_d_ddot1, eta_d_ddot2, eta_d_ddot3, z1, z2, z3, Lambda_11, Lambda_12, Lambda_13, Lambda_21, Lambda_22, Lambda_23, Lambda_31, Lambda_32, Lambda_33, Pi_11, Pi_12, Pi_13, Pi_21, Pi_22, Pi_23, Pi_31, Pi_32, Pi_33, Kd_11, Kd_12, Kd_13, Kd_21, Kd_22, Kd_23, Kd_31, Kd_32, Kd_33, Ki_11, Ki_12, Ki_13, Ki_21, Ki_22, Ki_23, Ki_31, Ki_32, Ki_33,) = point
            e1 = x - eta_d1
            e2 = y - eta_d2
            e3 = psi - eta_d3 - 6.283185307179586*_floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
            v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
            v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
            v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            nu_r1 = t0*v_ref1 + t1*v_ref2
            nu_r2 = t0*v_ref2 - t1*v_ref1
            t2 = t1*v
            eta_dot_m1 = -t2 + t0*u
            t3 = t0*v + t1*u
            e_dot1 = eta_dot_m1 - eta_d_dot1
            e_dot2 = t3 - eta_d_dot2
            e_dot3 = r - eta_d_dot3
            t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
            t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
            nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5
            nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4
            nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
            p_m1 = 290.0*u
            p_m2 = 50.0*r + 404.0*v
            w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3
            w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3
            w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3
            tau_fb1 = t0*w_fb1 + t1*w_fb2
            tau_fb2 = t0*w_fb2 - t1*w_fb1
            t6 = u - nu_r1
            t7 = v - nu_r2
            t8 = r - v_ref3
            t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3
            t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3
            values = [
                tau_fb1 + 290.0*nu_r_dot1 + nu_r1*(268.0*abs(v) + 95.0) - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - p_m2*v_ref3 - t0*t9 - t1*t10,
                tau_fb2 + 50.0*nu_r_dot3 + 404.0*nu_r_dot2 + nu_r2*(164.0*abs(u) + 613.0) + p_m1*v_ref3 + t1*t9 - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - t0*t10,
                w_fb3 + 50.0*nu_r_dot2 + 105.0*v_ref3 + 132.0*nu_r_dot3 + nu_r1*p_m2 - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - nu_r2*p_m1,
                -t2 - v_ref1 + t0*u,
                t3 - v_ref2,
                r - v_ref3,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("tau_body_integral", np.array(values))
            return (np.array(values[0:3]), np.array(values[3:6]))
    (eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda, Pi, Kd, Ki,), n, batched = _prepare(
        "tau_body_integral",
        [("eta", eta, 3), ("nu", nu, 3), ("eta_d", eta_d, 3), ("eta_d_dot", eta_d_dot, 3), ("eta_d_ddot", eta_d_ddot, 3), ("z", z, 3)],
        [("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd), ("Ki", Ki)],
    )
    x = eta[:, 0]
    y = eta[:, 1]
    psi = eta[:, 2]
    u = nu[:, 0]
    v = nu[:, 1]
    r = nu[:, 2]
    eta_d1 = eta_d[:, 0]
    eta_d2 = eta_d[:, 1]
    eta_d3 = eta_d[:, 2]
    eta_d_dot1 = eta_d_dot[:, 0]
    eta_d_dot2 = eta_d_dot[:, 1]
    eta_d_dot3 = eta_d_dot[:, 2]
    eta_d_ddot1 = eta_d_ddot[:, 0]
    eta_d_ddot2 = eta_d_ddot[:, 1]
    eta_d_ddot3 = eta_d_ddot[:, 2]
    z1 = z[:, 0]
    z2 = z[:, 1]
    z3 = z[:, 2]
    Lambda_11 = Lambda[:, 0]
    Lambda_12 = Lambda[:, 1]
    Lambda_13 = Lambda[:, 2]
    Lambda_21 = Lambda[:, 3]
    Lambda_22 = Lambda[:, 4]
    Lambda_23 = Lambda[:, 5]
    Lambda_31 = Lambda[:, 6]
    Lambda_32 = Lambda[:, 7]
    Lambda_33 = Lambda[:, 8]
    Pi_11 = Pi[:, 0]
    Pi_12 = Pi[:, 1]
    Pi_13 = Pi[:, 2]
    Pi_21 = Pi[:, 3]
    Pi_22 = Pi[:, 4]
    Pi_23 = Pi[:, 5]
    Pi_31 = Pi[:, 6]
    Pi_32 = Pi[:, 7]
    Pi_33 = Pi[:, 8]
    Kd_11 = Kd[:, 0]
    Kd_12 = Kd[:, 1]
    Kd_13 = Kd[:, 2]
    Kd_21 = Kd[:, 3]
    Kd_22 = Kd[:, 4]
    Kd_23 = Kd[:, 5]
    Kd_31 = Kd[:, 6]
    Kd_32 = Kd[:, 7]
    Kd_33 = Kd[:, 8]
    Ki_11 = Ki[:, 0]
    Ki_12 = Ki[:, 1]
    Ki_13 = Ki[:, 2]
    Ki_21 = Ki[:, 3]
    Ki_22 = Ki[:, 4]
    Ki_23 = Ki[:, 5]
    Ki_31 = Ki[:, 6]
    Ki_32 = Ki[:, 7]
    Ki_33 = Ki[:, 8]
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = psi - eta_d3 - 6.283185307179586*np.floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    nu_r1 = t0*v_ref1 + t1*v_ref2
    nu_r2 = t0*v_ref2 - t1*v_ref1
    t2 = t1*v
    eta_dot_m1 = -t2 + t0*u
    t3 = t0*v + t1*u
    e_dot1 = eta_dot_m1 - eta_d_dot1
    e_dot2 = t3 - eta_d_dot2
    e_dot3 = r - eta_d_dot3
    t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5
    nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    p_m1 = 290.0*u
    p_m2 = 50.0*r + 404.0*v
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3
    tau_fb1 = t0*w_fb1 + t1*w_fb2
    tau_fb2 = t0*w_fb2 - t1*w_fb1
    t6 = u - nu_r1
    t7 = v - nu_r2
    t8 = r - v_ref3
    t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3
    t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3
    out = np.zeros((2, n, 3))
    out[0, :, 0] = tau_fb1 + 290.0*nu_r_dot1 + nu_r1*(268.0*np.abs(v) + 95.0) - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - p_m2*v_ref3 - t0*t9 - t1*t10
    out[0, :, 1] = tau_fb2 + 50.0*nu_r_dot3 + 404.0*nu_r_dot2 + nu_r2*(164.0*np.abs(u) + 613.0) + p_m1*v_ref3 + t1*t9 - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - t0*t10
    out[0, :, 2] = w_fb3 + 50.0*nu_r_dot2 + 105.0*v_ref3 + 132.0*nu_r_dot3 + nu_r1*p_m2 - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - nu_r2*p_m1
    out[1, :, 0] = -t2 - v_ref1 + t0*u
    out[1, :, 1] = t3 - v_ref2
    out[1, :, 2] = r - v_ref3
    _check_result("tau_body_integral", out)
    return (out[0], out[1]) if batched else (out[0, 0], out[1, 0])


def tau_inertial_integral(eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda=None, Pi=None, Kd=None, Ki=None):
    """inertial-frame tracking law with integral action, tau = J^T (tau_eta - Ki z), and the integrator rate (docs/integral-action.md).

    Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC law with integral action (extends eq. controlaw1-inertial): [tau; z_dot].

    Args:
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,) or with a batch axis first.
        nu: body velocity nu in {b} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.
        eta_d: desired pose, same units and frame as eta (angles need not be wrapped); shape (3,) or with a batch axis first.
        eta_d_dot: desired velocity d eta_d/dt in {n} [m/s, m/s, rad/s]; shape (3,) or with a batch axis first.
        eta_d_ddot: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]; shape (3,) or with a batch axis first.
        z: integrator state z in {n} [m, m, rad], owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md); shape (3,) or with a batch axis first.
        Lambda: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Lambda"].
        Pi: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Pi"].
        Kd: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Kd"].
        Ki: integral gain Ki (symmetric positive definite); Ki z is a force in {n} coordinates [N/m, N m/rad], n x n row-major; shape (3, 3) or with a batch axis first; None: DEFAULT_GAINS["Ki"].

    Returns:
        (tau, z_dot), each an array of shape (3,) (batch axis first for a batch):
        tau: body-frame force and moment tau in {b}; N and N m.
        z_dot: integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s.

    Cost after CSE: 85 add/sub, 87 mul, 0 div, 5 calls.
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
        [(eta, 3), (nu, 3), (eta_d, 3), (eta_d_dot, 3), (eta_d_ddot, 3), (z, 3)],
        [Lambda, Pi, Kd, Ki],
    )
    if point is not None:
        try:
            (x, y, psi, u, v, r, eta_d1, eta_d2, eta_d3, eta_d_dot1, eta_d_dot2, eta_d_dot3, eta_d_ddot1, eta_d_ddot2, eta_d_ddot3, z1, z2, z3, Lambda_11, Lambda_12, Lambda_13, Lambda_21, Lambda_22, Lambda_23, Lambda_31, Lambda_32, Lambda_33, Pi_11, Pi_12, Pi_13, Pi_21, Pi_22, Pi_23, Pi_31, Pi_32, Pi_33, Kd_11, Kd_12, Kd_13, Kd_21, Kd_22, Kd_23, Kd_31, Kd_32, Kd_33, Ki_11, Ki_12, Ki_13, Ki_21, Ki_22, Ki_23, Ki_31, Ki_32, Ki_33,) = point
            e1 = x - eta_d1
            e2 = y - eta_d2
            e3 = psi - eta_d3 - 6.283185307179586*_floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
            v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
            v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
            v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
            t0 = math.cos(psi)
            t1 = math.sin(psi)
            t2 = t1*v
            x_dot = -t2 + t0*u
            t3 = t0*v + t1*u
            t4 = -x_dot
            e_dot1 = -eta_d_dot1 - t4
            t5 = -t3
            e_dot2 = -eta_d_dot2 - t5
            e_dot3 = r - eta_d_dot3
            nu_r1 = t0*v_ref1 + t1*v_ref2
            nu_r2 = t0*v_ref2 - t1*v_ref1
            t6 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
            t7 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
            nu_r_dot1 = nu_r2*r + t0*t6 + t1*t7
            nu_r_dot2 = t0*t7 - nu_r1*r - t1*t6
            nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
            t8 = 50.0*r + 404.0*v
            t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3
            t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3
            t11 = -t4 - v_ref1
            t12 = -t5 - v_ref2
            t13 = -v_ref3
            t14 = r + t13
            t15 = -Kd_11*t11 - Kd_12*t12 - Kd_13*t14 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3
            t16 = -Kd_21*t11 - Kd_22*t12 - Kd_23*t14 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3
            t17 = 290.0*u
            values = [
                290.0*nu_r_dot1 + nu_r1*(268.0*abs(v) + 95.0) + t0*t15 + t1*t16 - t0*t9 - t1*t10 - t8*v_ref3,
                50.0*nu_r_dot3 + 404.0*nu_r_dot2 + nu_r2*(164.0*abs(u) + 613.0) + t0*t16 + t1*t9 + t17*v_ref3 - t0*t10 - t1*t15,
                50.0*nu_r_dot2 + 105.0*v_ref3 + 132.0*nu_r_dot3 + nu_r1*t8 - Kd_31*t11 - Kd_32*t12 - Kd_33*t14 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r2*t17,
                -t2 - v_ref1 + t0*u,
                t3 - v_ref2,
                r + t13,
            ]
        except (ArithmeticError, ValueError):
            pass  # math raises where NumPy gives inf or NaN, and so does the pitch check: the batch path decides
        else:
            if not _finite(values):
                _check_result("tau_inertial_integral", np.array(values))
            return (np.array(values[0:3]), np.array(values[3:6]))
    (eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda, Pi, Kd, Ki,), n, batched = _prepare(
        "tau_inertial_integral",
        [("eta", eta, 3), ("nu", nu, 3), ("eta_d", eta_d, 3), ("eta_d_dot", eta_d_dot, 3), ("eta_d_ddot", eta_d_ddot, 3), ("z", z, 3)],
        [("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd), ("Ki", Ki)],
    )
    x = eta[:, 0]
    y = eta[:, 1]
    psi = eta[:, 2]
    u = nu[:, 0]
    v = nu[:, 1]
    r = nu[:, 2]
    eta_d1 = eta_d[:, 0]
    eta_d2 = eta_d[:, 1]
    eta_d3 = eta_d[:, 2]
    eta_d_dot1 = eta_d_dot[:, 0]
    eta_d_dot2 = eta_d_dot[:, 1]
    eta_d_dot3 = eta_d_dot[:, 2]
    eta_d_ddot1 = eta_d_ddot[:, 0]
    eta_d_ddot2 = eta_d_ddot[:, 1]
    eta_d_ddot3 = eta_d_ddot[:, 2]
    z1 = z[:, 0]
    z2 = z[:, 1]
    z3 = z[:, 2]
    Lambda_11 = Lambda[:, 0]
    Lambda_12 = Lambda[:, 1]
    Lambda_13 = Lambda[:, 2]
    Lambda_21 = Lambda[:, 3]
    Lambda_22 = Lambda[:, 4]
    Lambda_23 = Lambda[:, 5]
    Lambda_31 = Lambda[:, 6]
    Lambda_32 = Lambda[:, 7]
    Lambda_33 = Lambda[:, 8]
    Pi_11 = Pi[:, 0]
    Pi_12 = Pi[:, 1]
    Pi_13 = Pi[:, 2]
    Pi_21 = Pi[:, 3]
    Pi_22 = Pi[:, 4]
    Pi_23 = Pi[:, 5]
    Pi_31 = Pi[:, 6]
    Pi_32 = Pi[:, 7]
    Pi_33 = Pi[:, 8]
    Kd_11 = Kd[:, 0]
    Kd_12 = Kd[:, 1]
    Kd_13 = Kd[:, 2]
    Kd_21 = Kd[:, 3]
    Kd_22 = Kd[:, 4]
    Kd_23 = Kd[:, 5]
    Kd_31 = Kd[:, 6]
    Kd_32 = Kd[:, 7]
    Kd_33 = Kd[:, 8]
    Ki_11 = Ki[:, 0]
    Ki_12 = Ki[:, 1]
    Ki_13 = Ki[:, 2]
    Ki_21 = Ki[:, 3]
    Ki_22 = Ki[:, 4]
    Ki_23 = Ki[:, 5]
    Ki_31 = Ki[:, 6]
    Ki_32 = Ki[:, 7]
    Ki_33 = Ki[:, 8]
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = psi - eta_d3 - 6.283185307179586*np.floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
    t0 = np.cos(psi)
    t1 = np.sin(psi)
    t2 = t1*v
    x_dot = -t2 + t0*u
    t3 = t0*v + t1*u
    t4 = -x_dot
    e_dot1 = -eta_d_dot1 - t4
    t5 = -t3
    e_dot2 = -eta_d_dot2 - t5
    e_dot3 = r - eta_d_dot3
    nu_r1 = t0*v_ref1 + t1*v_ref2
    nu_r2 = t0*v_ref2 - t1*v_ref1
    t6 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t7 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = nu_r2*r + t0*t6 + t1*t7
    nu_r_dot2 = t0*t7 - nu_r1*r - t1*t6
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    t8 = 50.0*r + 404.0*v
    t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3
    t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3
    t11 = -t4 - v_ref1
    t12 = -t5 - v_ref2
    t13 = -v_ref3
    t14 = r + t13
    t15 = -Kd_11*t11 - Kd_12*t12 - Kd_13*t14 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    t16 = -Kd_21*t11 - Kd_22*t12 - Kd_23*t14 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    t17 = 290.0*u
    out = np.zeros((2, n, 3))
    out[0, :, 0] = 290.0*nu_r_dot1 + nu_r1*(268.0*np.abs(v) + 95.0) + t0*t15 + t1*t16 - t0*t9 - t1*t10 - t8*v_ref3
    out[0, :, 1] = 50.0*nu_r_dot3 + 404.0*nu_r_dot2 + nu_r2*(164.0*np.abs(u) + 613.0) + t0*t16 + t1*t9 + t17*v_ref3 - t0*t10 - t1*t15
    out[0, :, 2] = 50.0*nu_r_dot2 + 105.0*v_ref3 + 132.0*nu_r_dot3 + nu_r1*t8 - Kd_31*t11 - Kd_32*t12 - Kd_33*t14 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r2*t17
    out[1, :, 0] = -t2 - v_ref1 + t0*u
    out[1, :, 1] = t3 - v_ref2
    out[1, :, 2] = r + t13
    _check_result("tau_inertial_integral", out)
    return (out[0], out[1]) if batched else (out[0, 0], out[1, 0])


class ReferenceState(NamedTuple):
    """State of the reference filter: three arrays of shape (3,) in {n}, in the order of eta.

    eta_d: desired pose [m, rad], angles wrapped to [-pi, pi); eta_d_dot: d eta_d/dt [m/s, rad/s];
    eta_d_ddot: d^2 eta_d/dt^2 [m/s^2, rad/s^2].
    """

    eta_d: np.ndarray
    eta_d_dot: np.ndarray
    eta_d_ddot: np.ndarray


def _reference_vector(fn, name, value):
    a = np.asarray(value, dtype=np.float64)
    if a.shape != (3,):
        raise ValueError(f"{fn}: {name} must have shape (3,), not {a.shape}")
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
        eta: pose in {n}: x, y [m] (North, East), psi [rad] (heading); shape (3,).

    Returns:
        ReferenceState. Raises ValueError for a wrong shape or a NaN or infinite element.
    """
    x = _reference_vector("reference_init", "eta", eta)
    x = [_wrap(t) if angular else t for t, angular in zip(x, _REFERENCE_ANGULAR)]
    return ReferenceState(np.array(x), np.zeros(3), np.zeros(3))


def reference_step(state, setpoint, dt):
    """Advance the reference filter by dt towards setpoint.

    Fossen (2021), Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., ch. 12 (MSS
    refModel): per DOF d^3 eta_d/dt^3 + (2 zeta + 1) omega d^2 eta_d/dt^2 + (2 zeta + 1) omega^2 d eta_d/dt
    + omega^3 eta_d = omega^3 r, the jerk held over the step and clamped so that the acceleration and
    velocity limits hold at its end, the chain integrated exactly for that jerk (docs/codegen.md,
    "Reference filter"). The error of an angle is wrapped with ssa (the short way round), and so is the new
    angle of eta_d (the state keeps its angles in [-pi, pi)). Same arithmetic, in the same order, as the C
    function open_frame_uuv_reference_step.

    Args:
        state: ReferenceState (from reference_init or the previous step; angles in any turn); not modified.
        setpoint: commanded pose r in {n} [m, rad]; shape (3,).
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
        for i in range(3):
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
