"""rexrov: port-Hamiltonian model and v-dPBC tracking controllers, 6 DOF (NumPy).

GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).

Vessel: rexrov - RexROV work-class ROV (SF 30k based) from uuv_simulator, Fossen 6-DOF model, NED/FRD body frame
Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
Method: Reyes-Baez, Donaire, van der Schaft, Jayawardhana, Perez, "Tracking Control of Marine Craft
in the port-Hamiltonian Framework: A Virtual Differential Passivity Approach" (deviations from the
print: docs/errata.md).
Reference:
    uuvsimulator/uuv_simulator (master branch of 2020-06-15), files
    uuv_descriptions/urdf/rexrov_base.xacro and uuv_descriptions/urdf/rexrov.gazebo.xacro [...]
Vessel file: vessels/rexrov.yaml (the full source notes: conversions, cross-checks).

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

VESSEL = "rexrov"
DOF = 6
GENERATOR = "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"
SINGULAR_COS_THRESHOLD = 1e-06
#: Default gains of the vessel file (row-major 6 x 6).
DEFAULT_GAINS = {
    "Lambda": np.array([0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5]).reshape(6, 6),
    "Pi": np.array([0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5]).reshape(6, 6),
    "Kd": np.array([2640.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3080.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 5520.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1060.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1640.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 920.0]).reshape(6, 6),
    "Ki": np.array([1320.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1540.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2760.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 530.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 820.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 460.0]).reshape(6, 6),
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
        (0.0003813809407711281, -1.9192754976404798e-20, 0.0003813809380517341, 2.7193939916743404e-12),
        (1.1109435435468927e-06, -2.6629330349204194e-23, 1.1109435433809267e-06, 1.659659416191131e-16),
        (9.984352921151252e-06, -2.4679122771309656e-22, 9.98435280052945e-06, 1.20621801392648e-13),
        (-3.0824171487332555e-06, 6.871946309300569e-23, -3.082417094901757e-06, -5.3831498449379706e-14),
        (4.0906066139014734e-05, 1.6071504918644934e-21, 4.090606580575695e-05, 3.3325778118001304e-13),
        (2.9489135361595253e-06, 4.5518694009396837e-23, 2.948913504496886e-06, 3.1662639175166147e-14),
    ),
    (
        (1.1109435435468927e-06, -2.6629330349204194e-23, 1.1109435433809267e-06, 1.659659416191131e-16),
        (0.00034230946878809743, 3.945776876026825e-21, 0.00034230946766911075, 1.1189866849954655e-12),
        (-2.981637029445151e-06, 1.4750796612794228e-22, -2.9816370101798384e-06, -1.92653124932217e-14),
        (-0.00013247493644276057, 1.620362671538022e-21, -0.0001324749355262611, -9.16499460958814e-13),
        (-2.7360242589095586e-07, -1.9358151170060972e-23, -2.736024242722124e-07, -1.618743489674012e-15),
        (-2.520015294790868e-05, 4.38547392040446e-22, -2.520015277696075e-05, -1.7094793191684693e-13),
    ),
    (
        (9.984352921151252e-06, -2.4679122771309656e-22, 9.98435280052945e-06, 1.20621801392648e-13),
        (-2.981637029445151e-06, 1.4750796612794228e-22, -2.9816370101798384e-06, -1.92653124932217e-14),
        (0.00018440242867186473, 8.635613127140757e-21, 0.00018440242638462223, 2.2872424982646467e-12),
        (4.670063564861676e-07, 2.0009912106814995e-23, 4.670063518119605e-07, 4.674207112063586e-15),
        (4.453591920465397e-05, 1.3164226209132941e-21, 4.4535919187183026e-05, 1.7470942227648667e-14),
        (-1.9465923471345707e-06, 2.0317648483325881e-22, -1.9465923060124624e-06, -4.1122108312524304e-14),
    ),
    (
        (-3.0824171487332555e-06, 6.871946309300569e-23, -3.082417094901757e-06, -5.3831498449379706e-14),
        (-0.00013247493644276057, 1.620362671538022e-21, -0.0001324749355262611, -9.16499460958814e-13),
        (4.670063564861676e-07, 2.0009912106814995e-23, 4.670063518119605e-07, 4.674207112063586e-15),
        (0.0009946473964776313, -7.296300416032635e-20, 0.0009946473874151707, 9.06246063435423e-12),
        (6.2726392610508295e-06, -4.2585245960756294e-23, 6.272639211601927e-06, 4.944890254644091e-14),
        (2.2495665583750435e-05, -2.293505904706246e-22, 2.2495665234600892e-05, 3.491495422858551e-13),
    ),
    (
        (4.0906066139014734e-05, 1.6071504918644934e-21, 4.090606580575695e-05, 3.3325778118001304e-13),
        (-2.7360242589095586e-07, -1.9358151170060972e-23, -2.736024242722124e-07, -1.618743489674012e-15),
        (4.453591920465397e-05, 1.3164226209132941e-21, 4.4535919187183026e-05, 1.7470942227648667e-14),
        (6.2726392610508295e-06, -4.2585245960756294e-23, 6.272639211601927e-06, 4.944890254644091e-14),
        (0.0006256089897342003, 3.017099531643972e-20, 0.0006256089836824685, 6.051731815323591e-12),
        (-1.085732418421124e-06, -1.0490099031219456e-22, -1.0857324070912e-06, -1.1329923925660072e-14),
    ),
    (
        (2.9489135361595253e-06, 4.5518694009396837e-23, 2.948913504496886e-06, 3.1662639175166147e-14),
        (-2.520015294790868e-05, 4.38547392040446e-22, -2.520015277696075e-05, -1.7094793191684693e-13),
        (-1.9465923471345707e-06, 2.0317648483325881e-22, -1.9465923060124624e-06, -4.1122108312524304e-14),
        (2.2495665583750435e-05, -2.293505904706246e-22, 2.2495665234600892e-05, 3.491495422858551e-13),
        (-1.085732418421124e-06, -1.0490099031219456e-22, -1.0857324070912e-06, -1.1329923925660072e-14),
        (0.0010943204023942572, -5.2840792237858776e-20, 0.001094320381525904, 2.0868353269379303e-11),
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
    return np.array([2642.66, -6.8773, -103.32, 8.5426, -165.54, -7.8033, -6.8773, 3084.87, 51.29, 409.44, -5.8488, 62.726, -103.32, 51.29, 5522.77, 6.1112, -386.42, 10.7745, 8.5426, 409.44, 6.1112, 1060.29, -11.467, -12.391, -165.54, -5.8488, -386.42, -11.467, 1636.89, 1.4838, -7.8033, 62.726, 10.7745, -12.391, 1.4838, 915.55]).reshape(6, 6)


def coriolis(nu):
    """Coriolis-centripetal matrix C(nu), skew-symmetric.

    Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.

    Args:
        nu: body velocity nu in {b} [m/s x3, rad/s x3]; shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {b}; C nu is in N and N m.

    Cost after CSE: 30 add/sub, 36 mul, 0 div, 0 calls.
    """
    point = _point(
        [(nu, 6)],
        [],
    )
    if point is not None:
        try:
            (u, v, w, p, q, r,) = point
            t0 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
            t1 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
            t2 = -t1
            t3 = -t0
            t4 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
            t5 = -t4
            t6 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
            t7 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w
            t8 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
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
                t5,
                0.0,
                0.0,
                0.0,
                t1,
                t4,
                0.0,
                0.0,
                t0,
                t2,
                0.0,
                t6,
                t7,
                t3,
                0.0,
                t5,
                -t6,
                0.0,
                t8,
                t1,
                t4,
                0.0,
                -t7,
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
    t0 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
    t1 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
    t2 = -t1
    t3 = -t0
    t4 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
    t5 = -t4
    t6 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
    t7 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w
    t8 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
    out = np.zeros((n, 6, 6))
    out[:, 0, 4] = t0
    out[:, 0, 5] = t2
    out[:, 1, 3] = t3
    out[:, 1, 5] = t5
    out[:, 2, 3] = t1
    out[:, 2, 4] = t4
    out[:, 3, 1] = t0
    out[:, 3, 2] = t2
    out[:, 3, 4] = t6
    out[:, 3, 5] = t7
    out[:, 4, 0] = t3
    out[:, 4, 2] = t5
    out[:, 4, 3] = -t6
    out[:, 4, 5] = t8
    out[:, 5, 0] = t1
    out[:, 5, 1] = t4
    out[:, 5, 3] = -t7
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

    Cost after CSE: 6 add/sub, 6 mul, 0 div, 6 calls.
    """
    point = _point(
        [(nu, 6)],
        [],
    )
    if point is not None:
        try:
            (u, v, w, p, q, r,) = point
            values = [
                748.22*abs(u) + 74.82,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                992.53*abs(v) + 69.48,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                1821.01*abs(w) + 728.4,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                672.0*abs(p) + 268.8,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                774.44*abs(q) + 309.77,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                523.27*abs(r) + 105.0,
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
    out[:, 0, 0] = 748.22*np.abs(u) + 74.82
    out[:, 1, 1] = 992.53*np.abs(v) + 69.48
    out[:, 2, 2] = 1821.01*np.abs(w) + 728.4
    out[:, 3, 3] = 672.0*np.abs(p) + 268.8
    out[:, 4, 4] = 774.44*np.abs(q) + 309.77
    out[:, 5, 5] = 523.27*np.abs(r) + 105.0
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
            t3 = 263.51*t2
            values = [
                -263.51*t0,
                t1*t3,
                t3*math.cos(phi),
                5561.478*t1*t2,
                5561.478*t0,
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
    t3 = 263.51*t2
    out = np.zeros((n, 6))
    out[:, 0] = -263.51*t0
    out[:, 1] = t1*t3
    out[:, 2] = t3*np.cos(phi)
    out[:, 3] = 5561.478*t1*t2
    out[:, 4] = 5561.478*t0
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
                263.51*z - 5561.478*math.cos(phi)*math.cos(theta),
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
    out[:] = 263.51*z - 5561.478*np.cos(phi)*np.cos(theta)
    _check_result("potential", out)
    return out if batched else out[0]


def M_eta(eta):
    """inertial-frame inertia M_eta = J^-T M J^-1.

    Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.

    Returns:
        array of shape (6, 6) (batch axis first for a batch); {n} coordinates eta.

    Cost after CSE: 127 add/sub, 199 mul, 0 div, 6 calls.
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
            t1 = math.sin(phi)
            t2 = math.sin(psi)
            t3 = t1*t2
            t4 = math.cos(phi)
            t5 = t0*t1
            t6 = math.sin(theta)
            t7 = 6.8773*t6
            t8 = t0*t4
            t9 = 103.32*t6
            t10 = -103.32*t3 - t5*t7 - t8*t9 + 6.8773*t2*t4 + 2642.66*cth*t0
            t11 = cth*t0
            t12 = t6*t8
            t13 = t12 + t3
            t14 = t2*t4
            t15 = 51.29*t14
            t16 = t5*t6
            t17 = -t15 - 103.32*t11 + 51.29*t16 + 5522.77*t12 + 5522.77*t3
            t18 = t16 - t14
            t19 = 51.29*t3
            t20 = t19 - 3084.87*t14 - 6.8773*t11 + 51.29*t12 + 3084.87*t16
            t21 = cth*t2
            t22 = t3*t6
            t23 = t22 + t8
            t24 = -t5 + t2*t4*t6
            t25 = cth*t4
            t26 = cth*t1
            t27 = 409.44*t6
            t28 = 6.1112*t6
            t29 = -409.44*t14 + 6.1112*t3 + 8.5426*t11 + t27*t5 + t28*t8
            t30 = -386.42*t12 - 386.42*t3 - 165.54*t11 - 5.8488*t16 + 5.8488*t2*t4
            t31 = -7.8033*t11 - 62.726*t14 + 10.7745*t12 + 10.7745*t3 + 62.726*t16
            t32 = -6.8773*t8 - t14*t9 - t3*t7 + 103.32*t0*t1 + 2642.66*cth*t2
            t33 = t14*t6
            t34 = -5522.77*t5 - 103.32*t21 + 51.29*t8 + 5522.77*t33 + t19*t6
            t35 = -6.8773*t21 - 51.29*t5 + 3084.87*t22 + 3084.87*t8 + t15*t6
            t36 = -6.1112*t5 + 409.44*t8 + 8.5426*t21 + t14*t28 + t27*t3
            t37 = -386.42*t33 - 165.54*t21 - 5.8488*t22 - 5.8488*t8 + 386.42*t0*t1
            t38 = -7.8033*t21 - 10.7745*t5 + 10.7745*t33 + 62.726*t22 + 62.726*t8
            t39 = -2642.66*t6 - 6.8773*t26 - 103.32*t25
            t40 = t9 + 51.29*t26 + 5522.77*t25
            t41 = t7 + 51.29*t25 + 3084.87*t26
            t42 = 8.5426*t6
            t43 = -t42 + 6.1112*t25 + 409.44*t26
            t44 = 5.8488*t26
            t45 = 386.42*t4
            t46 = -t44 + 165.54*t6 - cth*t45
            t47 = 62.726*t1
            t48 = 10.7745*t25 + 7.8033*t6 + cth*t47
            t49 = -11.467*t4 + 12.391*t1
            t50 = -1060.29*t6 - 12.391*t25 - 11.467*t26
            t51 = -165.54*t4 + 7.8033*t1
            t52 = -t45 - 10.7745*t1
            t53 = -t47 - 5.8488*t4
            t54 = -915.55*t1 + 1.4838*t4
            t55 = 1.4838*t1
            t56 = -t55 + 1636.89*t4
            t57 = -t42 - 7.8033*t25 - 165.54*t26
            t58 = -t28 - 386.42*t26 + 10.7745*cth*t4
            t59 = -t27 - t44 + 62.726*cth*t4
            t60 = 12.391*t6 + 915.55*t25 + cth*t55
            t61 = 11.467*t6 + 1636.89*t26 + 1.4838*cth*t4
            values = [
                t10*t11 + t13*t17 + t18*t20,
                t10*t21 + t17*t24 + t20*t23,
                t17*t25 + t20*t26 - t10*t6,
                t29,
                t30*t4 - t1*t31,
                t25*t31 + t26*t30 - t29*t6,
                t11*t32 + t13*t34 + t18*t35,
                t21*t32 + t23*t35 + t24*t34,
                t25*t34 + t26*t35 - t32*t6,
                t36,
                t37*t4 - t1*t38,
                t25*t38 + t26*t37 - t36*t6,
                t11*t39 + t13*t40 + t18*t41,
                t21*t39 + t23*t41 + t24*t40,
                t25*t40 + t26*t41 - t39*t6,
                t43,
                t4*t46 - t1*t48,
                t25*t48 + t26*t46 - t43*t6,
                t29,
                t36,
                t43,
                1060.29,
                t49,
                t50,
                t11*t51 + t13*t52 + t18*t53,
                t21*t51 + t23*t53 + t24*t52,
                t25*t52 + t26*t53 - t51*t6,
                t49,
                t4*t56 - t1*t54,
                t25*t54 + t26*t56 - t49*t6,
                t11*t57 + t13*t58 + t18*t59,
                t21*t57 + t23*t59 + t24*t58,
                t25*t58 + t26*t59 - t57*t6,
                t50,
                t4*t61 - t1*t60,
                t25*t60 + t26*t61 - t50*t6,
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
    t1 = np.sin(phi)
    t2 = np.sin(psi)
    t3 = t1*t2
    t4 = np.cos(phi)
    t5 = t0*t1
    t6 = np.sin(theta)
    t7 = 6.8773*t6
    t8 = t0*t4
    t9 = 103.32*t6
    t10 = -103.32*t3 - t5*t7 - t8*t9 + 6.8773*t2*t4 + 2642.66*cth*t0
    t11 = cth*t0
    t12 = t6*t8
    t13 = t12 + t3
    t14 = t2*t4
    t15 = 51.29*t14
    t16 = t5*t6
    t17 = -t15 - 103.32*t11 + 51.29*t16 + 5522.77*t12 + 5522.77*t3
    t18 = t16 - t14
    t19 = 51.29*t3
    t20 = t19 - 3084.87*t14 - 6.8773*t11 + 51.29*t12 + 3084.87*t16
    t21 = cth*t2
    t22 = t3*t6
    t23 = t22 + t8
    t24 = -t5 + t2*t4*t6
    t25 = cth*t4
    t26 = cth*t1
    t27 = 409.44*t6
    t28 = 6.1112*t6
    t29 = -409.44*t14 + 6.1112*t3 + 8.5426*t11 + t27*t5 + t28*t8
    t30 = -386.42*t12 - 386.42*t3 - 165.54*t11 - 5.8488*t16 + 5.8488*t2*t4
    t31 = -7.8033*t11 - 62.726*t14 + 10.7745*t12 + 10.7745*t3 + 62.726*t16
    t32 = -6.8773*t8 - t14*t9 - t3*t7 + 103.32*t0*t1 + 2642.66*cth*t2
    t33 = t14*t6
    t34 = -5522.77*t5 - 103.32*t21 + 51.29*t8 + 5522.77*t33 + t19*t6
    t35 = -6.8773*t21 - 51.29*t5 + 3084.87*t22 + 3084.87*t8 + t15*t6
    t36 = -6.1112*t5 + 409.44*t8 + 8.5426*t21 + t14*t28 + t27*t3
    t37 = -386.42*t33 - 165.54*t21 - 5.8488*t22 - 5.8488*t8 + 386.42*t0*t1
    t38 = -7.8033*t21 - 10.7745*t5 + 10.7745*t33 + 62.726*t22 + 62.726*t8
    t39 = -2642.66*t6 - 6.8773*t26 - 103.32*t25
    t40 = t9 + 51.29*t26 + 5522.77*t25
    t41 = t7 + 51.29*t25 + 3084.87*t26
    t42 = 8.5426*t6
    t43 = -t42 + 6.1112*t25 + 409.44*t26
    t44 = 5.8488*t26
    t45 = 386.42*t4
    t46 = -t44 + 165.54*t6 - cth*t45
    t47 = 62.726*t1
    t48 = 10.7745*t25 + 7.8033*t6 + cth*t47
    t49 = -11.467*t4 + 12.391*t1
    t50 = -1060.29*t6 - 12.391*t25 - 11.467*t26
    t51 = -165.54*t4 + 7.8033*t1
    t52 = -t45 - 10.7745*t1
    t53 = -t47 - 5.8488*t4
    t54 = -915.55*t1 + 1.4838*t4
    t55 = 1.4838*t1
    t56 = -t55 + 1636.89*t4
    t57 = -t42 - 7.8033*t25 - 165.54*t26
    t58 = -t28 - 386.42*t26 + 10.7745*cth*t4
    t59 = -t27 - t44 + 62.726*cth*t4
    t60 = 12.391*t6 + 915.55*t25 + cth*t55
    t61 = 11.467*t6 + 1636.89*t26 + 1.4838*cth*t4
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t10*t11 + t13*t17 + t18*t20
    out[:, 0, 1] = t10*t21 + t17*t24 + t20*t23
    out[:, 0, 2] = t17*t25 + t20*t26 - t10*t6
    out[:, 0, 3] = t29
    out[:, 0, 4] = t30*t4 - t1*t31
    out[:, 0, 5] = t25*t31 + t26*t30 - t29*t6
    out[:, 1, 0] = t11*t32 + t13*t34 + t18*t35
    out[:, 1, 1] = t21*t32 + t23*t35 + t24*t34
    out[:, 1, 2] = t25*t34 + t26*t35 - t32*t6
    out[:, 1, 3] = t36
    out[:, 1, 4] = t37*t4 - t1*t38
    out[:, 1, 5] = t25*t38 + t26*t37 - t36*t6
    out[:, 2, 0] = t11*t39 + t13*t40 + t18*t41
    out[:, 2, 1] = t21*t39 + t23*t41 + t24*t40
    out[:, 2, 2] = t25*t40 + t26*t41 - t39*t6
    out[:, 2, 3] = t43
    out[:, 2, 4] = t4*t46 - t1*t48
    out[:, 2, 5] = t25*t48 + t26*t46 - t43*t6
    out[:, 3, 0] = t29
    out[:, 3, 1] = t36
    out[:, 3, 2] = t43
    out[:, 3, 3] = 1060.29
    out[:, 3, 4] = t49
    out[:, 3, 5] = t50
    out[:, 4, 0] = t11*t51 + t13*t52 + t18*t53
    out[:, 4, 1] = t21*t51 + t23*t53 + t24*t52
    out[:, 4, 2] = t25*t52 + t26*t53 - t51*t6
    out[:, 4, 3] = t49
    out[:, 4, 4] = t4*t56 - t1*t54
    out[:, 4, 5] = t25*t54 + t26*t56 - t49*t6
    out[:, 5, 0] = t11*t57 + t13*t58 + t18*t59
    out[:, 5, 1] = t21*t57 + t23*t59 + t24*t58
    out[:, 5, 2] = t25*t58 + t26*t59 - t57*t6
    out[:, 5, 3] = t50
    out[:, 5, 4] = t4*t61 - t1*t60
    out[:, 5, 5] = t25*t60 + t26*t61 - t50*t6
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

    Cost after CSE: 223 add/sub, 379 mul, 1 div, 6 calls.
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
            t16 = 206.64*q
            t17 = 13.7546*r
            t18 = t16 - t17
            t19 = -51.29*q - 103.32*p + 442.21*r
            t20 = -t11
            t21 = -2880.11*q + 51.29*r + 6.8773*p
            t22 = -t12
            t23 = t19*t20 + t21*t22 - t18*t2
            t24 = 102.58*p
            t25 = -t16 - t24
            t26 = -6.8773*q + 103.32*r + 2437.9*p
            t27 = t20*t26 + t22*t25 - t2*t21
            t28 = t17 + t24
            t29 = t20*t28 + t22*t26 - t19*t2
            t30 = cth*t5
            t31 = cth*t6
            t32 = 6.1112*q
            t33 = t32 - 409.44*r
            t34 = -t33
            t35 = 8.5426*r
            t36 = -t35 + 6.1112*p
            t37 = -8.5426*q + 409.44*p
            t38 = -t37
            t39 = t20*t36 + t22*t38 - t2*t34
            t40 = 5.8488*r
            t41 = t5*t5
            t42 = 7.8033*q
            t43 = 1.0/cth
            t44 = t0*t43
            t45 = t44*t5
            t46 = t42*t45
            t47 = 7.8033*r
            t48 = t44*t6
            t49 = t5*t5*t5
            t50 = t6*t6
            t51 = 165.54*q
            t52 = t41*t48
            t53 = -t40 - t46 - 7.8033*p + 386.42*q - t35*t41 - t46*t50 - t47*t48 - t51*t52 + 8.5426*q*t5*t6 + 165.54*r*t0*t43*t49 + 7.8033*r*t0*t41*t43*t6
            t54 = 323.694*p
            t55 = 165.54*r
            t56 = 409.44*r
            t57 = t5*t6
            t58 = q*t57
            t59 = q*t45
            t60 = 62.726*r
            t61 = t48*t60
            t62 = t44*t49
            t63 = q*t50
            t64 = t45*t63
            t65 = q*t52
            t66 = t55 + t61 - t54 - 5.8488*t65 + 409.44*t58 + 62.726*t59 + 62.726*t64 + t40*t62 - t41*t56 - t41*t61
            t67 = 16.6233*p
            t68 = r*t41
            t69 = 10.7745*q
            t70 = t45*t69
            t71 = r*t48
            t72 = 386.42*r
            t73 = 386.42*q
            t74 = t48*t68
            t75 = t67 + t70 - t51 - 10.7745*t74 - 6.1112*t68 + 10.7745*t71 + t32*t57 + t50*t70 + t62*t72 - t52*t73
            t76 = t20*t66 + t22*t75 - t2*t53
            t77 = t45*t51
            t78 = t48*t55
            t79 = t6*t6*t6
            t80 = t44*t79
            t81 = t45*t50
            t82 = t60 + t77 + t78 - t69 + 165.54*p + t41*t78 + t47*t81 - t35*t57 - t42*t80 - t50*t77 + 8.5426*q*t50
            t83 = t40*t48
            t84 = t47 + t67 + t83 - 5.8488*t64 + 5.8488*t59 + 409.44*t63 + t41*t83 - t56*t57 - t60*t81 + 62.726*q*t80
            t85 = t45*t73
            t86 = r*t81
            t87 = t54 + t85 - t42 - 10.7745*t86 + 386.42*t74 + t32*t50 + t48*t72 + t69*t80 - t50*t85 - 6.1112*r*t57
            t88 = t20*t84 + t22*t87 - t2*t82
            t89 = -t9
            t90 = t13*t21 + t19*t89 - t18*t4
            t91 = t13*t25 + t26*t89 - t21*t4
            t92 = t13*t26 + t28*t89 - t19*t4
            t93 = t13*t38 + t36*t89 - t34*t4
            t94 = t13*t75 + t66*t89 - t4*t53
            t95 = t13*t87 + t84*t89 - t4*t82
            t96 = t0*t18 - t19*t30 - t21*t31
            t97 = t0*t21 - t25*t31 - t26*t30
            t98 = t0*t19 - t26*t31 - t28*t30
            t99 = -t0*t34
            t100 = -t99 - t30*t36 - t31*t38
            t101 = t30*t66
            t102 = t6*t75
            t103 = -t101 + t0*t53 - cth*t102
            t104 = t31*t87
            t105 = -t104 + t0*t82 - cth*t5*t84
            t106 = -t36
            t107 = 11.467*p + 11.467*t59 + 11.467*t71 + 11.467*t74 + 12.391*t86 + 1060.29*t63 - 1060.29*r*t5*t6 - 12.391*q*t0*t43*t79 - 11.467*q*t0*t43*t5*t50
            t108 = -t107
            t109 = r*t62
            t110 = -1060.29*t58 - 11.467*t109 + 11.467*t65 + 12.391*p + 12.391*t59 + 12.391*t64 + 12.391*t71 + 1060.29*t68 - 12.391*t48*t68
            t111 = t5*t82 - t53*t6
            t112 = -t102 + t5*t87
            t113 = t5*t84 - t6*t66
            t114 = -t110
            t115 = t107*t5 - t114*t6
            t116 = 2.9676*t74
            t117 = 2.9676*p + 2.9676*t59 + 2.9676*t71
            t118 = -t116 - t117 - 1831.1*t86 - 24.782*t63 + 24.782*r*t5*t6 + 1831.1*q*t0*t43*t79 + 2.9676*q*t0*t43*t5*t50
            t119 = -2552.44*t74 - 721.34*p - 721.34*t59 - 721.34*t71 - 12.391*t58 - 11.467*t63 - 1.4838*t109 - 1.4838*t86 + 12.391*r*t41 + 11.467*r*t5*t6 + 1.4838*q*t0*t43*t79 + 1.4838*q*t0*t41*t43*t6 + 2552.44*q*t0*t43*t5*t50
            t120 = t119*t6
            t121 = -t120 + t118*t5
            t122 = t117 - t116 - 3273.78*t109 - 22.934*t58 + 2.9676*t64 + 22.934*t68 + 3273.78*t65
            t123 = t119*t5 - t122*t6
            t124 = -t99 - t30*t53 - t31*t82
            t125 = -t104 + t0*t38 - t30*t75
            t126 = -t101 + t0*t36 - t31*t84
            t127 = -t107*t31 - t114*t30
            t128 = t0*t107 - t118*t31 - cth*t119*t5
            t129 = t0*t114 - cth*t120 - t122*t30
            values = [
                t11*t29 + t12*t27 + t2*t23,
                t14*t27 + t23*t4 + t29*t9,
                t27*t31 + t29*t30 - t0*t23,
                t39,
                t6*t76 - t5*t88,
                t30*t76 + t31*t88 - t0*t39,
                t11*t92 + t12*t91 + t2*t90,
                t14*t91 + t4*t90 + t9*t92,
                t30*t92 + t31*t91 - t0*t90,
                t93,
                t6*t94 - t5*t95,
                t30*t94 + t31*t95 - t0*t93,
                t11*t98 + t12*t97 + t2*t96,
                t14*t97 + t4*t96 + t9*t98,
                t30*t98 + t31*t97 - t0*t96,
                t100,
                t103*t6 - t105*t5,
                t103*t30 + t105*t31 - t0*t100,
                t106*t11 + t12*t37 + t2*t33,
                t106*t9 + t14*t37 + t33*t4,
                t106*t30 + t31*t37 - t0*t33,
                0.0,
                t110*t6 - t108*t5,
                t108*t31 + t110*t30,
                t11*t113 + t111*t2 + t112*t12,
                t111*t4 + t112*t14 + t113*t9,
                t112*t31 + t113*t30 - t0*t111,
                t115,
                t123*t6 - t121*t5,
                t121*t31 + t123*t30 - t0*t115,
                t11*t126 + t12*t125 + t124*t2,
                t124*t4 + t125*t14 + t126*t9,
                t125*t31 + t126*t30 - t0*t124,
                t127,
                t129*t6 - t128*t5,
                t128*t31 + t129*t30 - t0*t127,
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
    t16 = 206.64*q
    t17 = 13.7546*r
    t18 = t16 - t17
    t19 = -51.29*q - 103.32*p + 442.21*r
    t20 = -t11
    t21 = -2880.11*q + 51.29*r + 6.8773*p
    t22 = -t12
    t23 = t19*t20 + t21*t22 - t18*t2
    t24 = 102.58*p
    t25 = -t16 - t24
    t26 = -6.8773*q + 103.32*r + 2437.9*p
    t27 = t20*t26 + t22*t25 - t2*t21
    t28 = t17 + t24
    t29 = t20*t28 + t22*t26 - t19*t2
    t30 = cth*t5
    t31 = cth*t6
    t32 = 6.1112*q
    t33 = t32 - 409.44*r
    t34 = -t33
    t35 = 8.5426*r
    t36 = -t35 + 6.1112*p
    t37 = -8.5426*q + 409.44*p
    t38 = -t37
    t39 = t20*t36 + t22*t38 - t2*t34
    t40 = 5.8488*r
    t41 = t5*t5
    t42 = 7.8033*q
    t43 = 1.0/cth
    t44 = t0*t43
    t45 = t44*t5
    t46 = t42*t45
    t47 = 7.8033*r
    t48 = t44*t6
    t49 = t5*t5*t5
    t50 = t6*t6
    t51 = 165.54*q
    t52 = t41*t48
    t53 = -t40 - t46 - 7.8033*p + 386.42*q - t35*t41 - t46*t50 - t47*t48 - t51*t52 + 8.5426*q*t5*t6 + 165.54*r*t0*t43*t49 + 7.8033*r*t0*t41*t43*t6
    t54 = 323.694*p
    t55 = 165.54*r
    t56 = 409.44*r
    t57 = t5*t6
    t58 = q*t57
    t59 = q*t45
    t60 = 62.726*r
    t61 = t48*t60
    t62 = t44*t49
    t63 = q*t50
    t64 = t45*t63
    t65 = q*t52
    t66 = t55 + t61 - t54 - 5.8488*t65 + 409.44*t58 + 62.726*t59 + 62.726*t64 + t40*t62 - t41*t56 - t41*t61
    t67 = 16.6233*p
    t68 = r*t41
    t69 = 10.7745*q
    t70 = t45*t69
    t71 = r*t48
    t72 = 386.42*r
    t73 = 386.42*q
    t74 = t48*t68
    t75 = t67 + t70 - t51 - 10.7745*t74 - 6.1112*t68 + 10.7745*t71 + t32*t57 + t50*t70 + t62*t72 - t52*t73
    t76 = t20*t66 + t22*t75 - t2*t53
    t77 = t45*t51
    t78 = t48*t55
    t79 = t6*t6*t6
    t80 = t44*t79
    t81 = t45*t50
    t82 = t60 + t77 + t78 - t69 + 165.54*p + t41*t78 + t47*t81 - t35*t57 - t42*t80 - t50*t77 + 8.5426*q*t50
    t83 = t40*t48
    t84 = t47 + t67 + t83 - 5.8488*t64 + 5.8488*t59 + 409.44*t63 + t41*t83 - t56*t57 - t60*t81 + 62.726*q*t80
    t85 = t45*t73
    t86 = r*t81
    t87 = t54 + t85 - t42 - 10.7745*t86 + 386.42*t74 + t32*t50 + t48*t72 + t69*t80 - t50*t85 - 6.1112*r*t57
    t88 = t20*t84 + t22*t87 - t2*t82
    t89 = -t9
    t90 = t13*t21 + t19*t89 - t18*t4
    t91 = t13*t25 + t26*t89 - t21*t4
    t92 = t13*t26 + t28*t89 - t19*t4
    t93 = t13*t38 + t36*t89 - t34*t4
    t94 = t13*t75 + t66*t89 - t4*t53
    t95 = t13*t87 + t84*t89 - t4*t82
    t96 = t0*t18 - t19*t30 - t21*t31
    t97 = t0*t21 - t25*t31 - t26*t30
    t98 = t0*t19 - t26*t31 - t28*t30
    t99 = -t0*t34
    t100 = -t99 - t30*t36 - t31*t38
    t101 = t30*t66
    t102 = t6*t75
    t103 = -t101 + t0*t53 - cth*t102
    t104 = t31*t87
    t105 = -t104 + t0*t82 - cth*t5*t84
    t106 = -t36
    t107 = 11.467*p + 11.467*t59 + 11.467*t71 + 11.467*t74 + 12.391*t86 + 1060.29*t63 - 1060.29*r*t5*t6 - 12.391*q*t0*t43*t79 - 11.467*q*t0*t43*t5*t50
    t108 = -t107
    t109 = r*t62
    t110 = -1060.29*t58 - 11.467*t109 + 11.467*t65 + 12.391*p + 12.391*t59 + 12.391*t64 + 12.391*t71 + 1060.29*t68 - 12.391*t48*t68
    t111 = t5*t82 - t53*t6
    t112 = -t102 + t5*t87
    t113 = t5*t84 - t6*t66
    t114 = -t110
    t115 = t107*t5 - t114*t6
    t116 = 2.9676*t74
    t117 = 2.9676*p + 2.9676*t59 + 2.9676*t71
    t118 = -t116 - t117 - 1831.1*t86 - 24.782*t63 + 24.782*r*t5*t6 + 1831.1*q*t0*t43*t79 + 2.9676*q*t0*t43*t5*t50
    t119 = -2552.44*t74 - 721.34*p - 721.34*t59 - 721.34*t71 - 12.391*t58 - 11.467*t63 - 1.4838*t109 - 1.4838*t86 + 12.391*r*t41 + 11.467*r*t5*t6 + 1.4838*q*t0*t43*t79 + 1.4838*q*t0*t41*t43*t6 + 2552.44*q*t0*t43*t5*t50
    t120 = t119*t6
    t121 = -t120 + t118*t5
    t122 = t117 - t116 - 3273.78*t109 - 22.934*t58 + 2.9676*t64 + 22.934*t68 + 3273.78*t65
    t123 = t119*t5 - t122*t6
    t124 = -t99 - t30*t53 - t31*t82
    t125 = -t104 + t0*t38 - t30*t75
    t126 = -t101 + t0*t36 - t31*t84
    t127 = -t107*t31 - t114*t30
    t128 = t0*t107 - t118*t31 - cth*t119*t5
    t129 = t0*t114 - cth*t120 - t122*t30
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t11*t29 + t12*t27 + t2*t23
    out[:, 0, 1] = t14*t27 + t23*t4 + t29*t9
    out[:, 0, 2] = t27*t31 + t29*t30 - t0*t23
    out[:, 0, 3] = t39
    out[:, 0, 4] = t6*t76 - t5*t88
    out[:, 0, 5] = t30*t76 + t31*t88 - t0*t39
    out[:, 1, 0] = t11*t92 + t12*t91 + t2*t90
    out[:, 1, 1] = t14*t91 + t4*t90 + t9*t92
    out[:, 1, 2] = t30*t92 + t31*t91 - t0*t90
    out[:, 1, 3] = t93
    out[:, 1, 4] = t6*t94 - t5*t95
    out[:, 1, 5] = t30*t94 + t31*t95 - t0*t93
    out[:, 2, 0] = t11*t98 + t12*t97 + t2*t96
    out[:, 2, 1] = t14*t97 + t4*t96 + t9*t98
    out[:, 2, 2] = t30*t98 + t31*t97 - t0*t96
    out[:, 2, 3] = t100
    out[:, 2, 4] = t103*t6 - t105*t5
    out[:, 2, 5] = t103*t30 + t105*t31 - t0*t100
    out[:, 3, 0] = t106*t11 + t12*t37 + t2*t33
    out[:, 3, 1] = t106*t9 + t14*t37 + t33*t4
    out[:, 3, 2] = t106*t30 + t31*t37 - t0*t33
    out[:, 3, 4] = t110*t6 - t108*t5
    out[:, 3, 5] = t108*t31 + t110*t30
    out[:, 4, 0] = t11*t113 + t111*t2 + t112*t12
    out[:, 4, 1] = t111*t4 + t112*t14 + t113*t9
    out[:, 4, 2] = t112*t31 + t113*t30 - t0*t111
    out[:, 4, 3] = t115
    out[:, 4, 4] = t123*t6 - t121*t5
    out[:, 4, 5] = t121*t31 + t123*t30 - t0*t115
    out[:, 5, 0] = t11*t126 + t12*t125 + t124*t2
    out[:, 5, 1] = t124*t4 + t125*t14 + t126*t9
    out[:, 5, 2] = t125*t31 + t126*t30 - t0*t124
    out[:, 5, 3] = t127
    out[:, 5, 4] = t129*t6 - t128*t5
    out[:, 5, 5] = t128*t31 + t129*t30 - t0*t127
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

    Cost after CSE: 272 add/sub, 450 mul, 1 div, 6 calls.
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
            t16 = 103.32*q
            t17 = 6.8773*r
            t18 = t17 - t16
            t19 = -51.29*r + 5522.77*q
            t20 = -3084.87*r + 51.29*q
            t21 = t12*t20 + t13*t19 + t18*t2
            t22 = -2642.66*q - 6.8773*p
            t23 = 51.29*p
            t24 = t16 + t23
            t25 = 6.8773*q + 3084.87*p
            t26 = t12*t25 + t13*t24 + t2*t22
            t27 = 103.32*p + 2642.66*r
            t28 = -5522.77*p - 103.32*r
            t29 = -t17 - t23
            t30 = t12*t29 + t13*t28 + t2*t27
            t31 = cth*t7
            t32 = cth*t5
            t33 = 409.44*p
            t34 = 5.8488*q
            t35 = 62.726*r
            t36 = -6.8773*u + 51.29*w + 3084.87*v
            t37 = t35 + t36
            t38 = t37 - t34
            t39 = t33 + t38
            t40 = 6.1112*p
            t41 = 10.7745*r
            t42 = 386.42*q
            t43 = -103.32*u + 51.29*v + 5522.77*w
            t44 = t43 - t42
            t45 = t41 + t44
            t46 = -t40 - t45
            t47 = t12*t46 + t13*t39
            t48 = 386.42*p
            t49 = t7*t7
            t50 = 6.1112*q
            t51 = 1.0/cth
            t52 = t0*t51
            t53 = t5*t52
            t54 = t52*t7
            t55 = 386.42*r
            t56 = t7*t7*t7
            t57 = t52*t56
            t58 = q*t57
            t59 = t5*t5
            t60 = r*t59
            t61 = t54*t60
            t62 = -t48 - 10.7745*t58 - 386.42*t61 - t42*t53 - t49*t50 - t54*t55 + 6.1112*r*t5*t7 + 386.42*q*t0*t49*t5*t51 + 10.7745*r*t0*t49*t5*t51
            t63 = q*t49
            t64 = 165.54*q
            t65 = 165.54*r
            t66 = t54*t65
            t67 = 7.8033*r
            t68 = t49*t53
            t69 = -t38 - t66 - 8.5426*t63 - 574.98*p - t53*t64 - t59*t66 - t67*t68 + 8.5426*r*t5*t7 + 7.8033*q*t0*t51*t56 + 165.54*q*t0*t49*t5*t51
            t70 = 5.8488*r
            t71 = 2642.66*u
            t72 = 103.32*w
            t73 = 6.8773*v
            t74 = t72 + t73 - t71
            t75 = t64 + t74
            t76 = t67 - 2.6938*p
            t77 = -t75 - t76 - 62.726*t58 - 409.44*t63 - 5.8488*t61 - t34*t53 - t54*t70 + 409.44*r*t5*t7 + 5.8488*q*t0*t49*t5*t51 + 62.726*r*t0*t49*t5*t51
            t78 = t12*t77 + t13*t62 + t2*t69
            t79 = 62.726*p
            t80 = t5*t7
            t81 = q*t80
            t82 = q*t53
            t83 = t5*t5*t5
            t84 = t52*t83
            t85 = t53*t63
            t86 = -t79 - 62.726*t82 - 62.726*t85 - 409.44*t81 - t35*t54 - t70*t84 + 409.44*r*t59 + 5.8488*q*t0*t51*t59*t7 + 62.726*r*t0*t51*t59*t7
            t87 = 7.8033*q
            t88 = t53*t87
            t89 = t54*t67
            t90 = t54*t59
            t91 = t45 + t88 + t89 - 8.5426*t81 + 13.9145*p + 8.5426*t60 + t49*t88 + t64*t90 - t59*t89 - t65*t84
            t92 = 19.3171*p
            t93 = t64 + t67 + t72 + t73 - t71 - t92 - 10.7745*t82 - 10.7745*t85 - t41*t54 - t50*t80 - t55*t84 + 6.1112*r*t59 + 386.42*q*t0*t51*t59*t7 + 10.7745*r*t0*t51*t59*t7
            t94 = t12*t86 + t13*t93 + t2*t91
            t95 = t10*t20 + t14*t19 + t18*t4
            t96 = t10*t25 + t14*t24 + t22*t4
            t97 = t10*t29 + t14*t28 + t27*t4
            t98 = t10*t46 + t14*t39
            t99 = t10*t77 + t14*t62 + t4*t69
            t100 = t10*t86 + t14*t93 + t4*t91
            t101 = t19*t31 + t20*t32 - t0*t18
            t102 = t24*t31 + t25*t32 - t0*t22
            t103 = t28*t31 + t29*t32 - t0*t27
            t104 = t31*t39 + t32*t46
            t105 = t31*t62 + t32*t77 - t0*t69
            t106 = t31*t93 + t32*t86 - t0*t91
            t107 = t50 - 409.44*r
            t108 = -t37 - 2.6938*q
            t109 = t44 + 19.3171*r
            t110 = -t0*t107
            t111 = 1636.89*q
            t112 = 1.4838*r
            t113 = 165.54*u
            t114 = 5.8488*v
            t115 = 386.42*w
            t116 = 11.467*q
            t117 = 11.467*r
            t118 = 12.391*r
            t119 = 11.467*t60
            t120 = t113 + t114 + t115 - t111 - t112 - 1060.29*t63 - t116*t53 - t117*t54 - t118*t68 - t119*t54 + 1060.29*r*t5*t7 + 12.391*q*t0*t51*t56 + 11.467*q*t0*t49*t5*t51
            t121 = t118*t59
            t122 = 12.391*t63
            t123 = 1.4838*q
            t124 = 915.55*r
            t125 = t123 + t124 - 7.8033*u + 10.7745*w + 62.726*v
            t126 = t125 - 1060.29*t81 + 12.391*t82 + 1060.29*t60 + t116*t90 + t118*t54 + t122*t53 - t117*t84 - t121*t54
            t127 = -t40 - t43 - 4.9257*r
            t128 = t33 + t36 + 4.9257*q
            t129 = t127*t7 - t128*t5
            t130 = t79 + t87
            t131 = -t74 - t76
            t132 = t131*t7 - t130*t5
            t133 = t48 - t65
            t134 = t75 - t92
            t135 = t133*t7 - t134*t5
            t136 = t111 + t112 - t113 - t114 - t115 - 11.467*p
            t137 = -t125 + 12.391*p
            t138 = t137*t7 - t136*t5
            t139 = t123*t53
            t140 = t139*t49
            t141 = t112*t54
            t142 = t139 + t141 + 1.4838*p
            t143 = -t119 - t140 - t142 - t111*t90 + 11.467*q*t5*t7 + 1636.89*r*t0*t51*t83 + 1.4838*r*t0*t51*t59*t7
            t144 = -t116 - t118 + 6.1112*w + 409.44*v + 8.5426*u
            t145 = -t121 - t144 - 1975.84*p - 915.55*t82 - 915.55*t85 - t123*t90 - t124*t54 + 12.391*q*t5*t7 + 1.4838*r*t0*t51*t83 + 915.55*r*t0*t51*t59*t7
            t146 = t143*t7 - t145*t5
            t147 = t122 + t142 - t140 - 915.55*t58 + t124*t68 + t141*t59 - t118*t80
            t148 = t111*t53
            t149 = t144 + t148 + 2697.18*p + 1636.89*t61 + t112*t68 + t116*t49 - t123*t57 - t148*t49 - 11.467*r*t80 + 1636.89*r*t54
            t150 = t149*t7 - t147*t5
            t151 = t110 + t127*t32 + t128*t31
            t152 = t130*t31 + t131*t32 - t0*t108
            t153 = t133*t32 + t134*t31 - t0*t109
            t154 = t136*t31 + t137*t32
            t155 = t143*t32 + t145*t31 - t0*t126
            t156 = t147*t31 + t149*t32 - t0*t120
            values = [
                t12*t30 + t13*t26 + t2*t21,
                t10*t30 + t14*t26 + t21*t4,
                t26*t31 + t30*t32 - t0*t21,
                t47,
                t7*t94 - t5*t78,
                t31*t78 + t32*t94 - t0*t47,
                t12*t97 + t13*t96 + t2*t95,
                t10*t97 + t14*t96 + t4*t95,
                t31*t96 + t32*t97 - t0*t95,
                t98,
                t100*t7 - t5*t99,
                t100*t32 + t31*t99 - t0*t98,
                t101*t2 + t102*t13 + t103*t12,
                t10*t103 + t101*t4 + t102*t14,
                t102*t31 + t103*t32 - t0*t101,
                t104,
                t106*t7 - t105*t5,
                t105*t31 + t106*t32 - t0*t104,
                t107*t2 + t108*t13 + t109*t12,
                t10*t109 + t107*t4 + t108*t14,
                t110 + t108*t31 + t109*t32,
                0.0,
                t126*t7 - t120*t5,
                t120*t31 + t126*t32,
                t12*t135 + t129*t2 + t13*t132,
                t10*t135 + t129*t4 + t132*t14,
                t132*t31 + t135*t32 - t0*t129,
                t138,
                t146*t7 - t150*t5,
                t146*t32 + t150*t31 - t0*t138,
                t12*t153 + t13*t152 + t151*t2,
                t10*t153 + t14*t152 + t151*t4,
                t152*t31 + t153*t32 - t0*t151,
                t154,
                t155*t7 - t156*t5,
                t155*t32 + t156*t31 - t0*t154,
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
    t16 = 103.32*q
    t17 = 6.8773*r
    t18 = t17 - t16
    t19 = -51.29*r + 5522.77*q
    t20 = -3084.87*r + 51.29*q
    t21 = t12*t20 + t13*t19 + t18*t2
    t22 = -2642.66*q - 6.8773*p
    t23 = 51.29*p
    t24 = t16 + t23
    t25 = 6.8773*q + 3084.87*p
    t26 = t12*t25 + t13*t24 + t2*t22
    t27 = 103.32*p + 2642.66*r
    t28 = -5522.77*p - 103.32*r
    t29 = -t17 - t23
    t30 = t12*t29 + t13*t28 + t2*t27
    t31 = cth*t7
    t32 = cth*t5
    t33 = 409.44*p
    t34 = 5.8488*q
    t35 = 62.726*r
    t36 = -6.8773*u + 51.29*w + 3084.87*v
    t37 = t35 + t36
    t38 = t37 - t34
    t39 = t33 + t38
    t40 = 6.1112*p
    t41 = 10.7745*r
    t42 = 386.42*q
    t43 = -103.32*u + 51.29*v + 5522.77*w
    t44 = t43 - t42
    t45 = t41 + t44
    t46 = -t40 - t45
    t47 = t12*t46 + t13*t39
    t48 = 386.42*p
    t49 = t7*t7
    t50 = 6.1112*q
    t51 = 1.0/cth
    t52 = t0*t51
    t53 = t5*t52
    t54 = t52*t7
    t55 = 386.42*r
    t56 = t7*t7*t7
    t57 = t52*t56
    t58 = q*t57
    t59 = t5*t5
    t60 = r*t59
    t61 = t54*t60
    t62 = -t48 - 10.7745*t58 - 386.42*t61 - t42*t53 - t49*t50 - t54*t55 + 6.1112*r*t5*t7 + 386.42*q*t0*t49*t5*t51 + 10.7745*r*t0*t49*t5*t51
    t63 = q*t49
    t64 = 165.54*q
    t65 = 165.54*r
    t66 = t54*t65
    t67 = 7.8033*r
    t68 = t49*t53
    t69 = -t38 - t66 - 8.5426*t63 - 574.98*p - t53*t64 - t59*t66 - t67*t68 + 8.5426*r*t5*t7 + 7.8033*q*t0*t51*t56 + 165.54*q*t0*t49*t5*t51
    t70 = 5.8488*r
    t71 = 2642.66*u
    t72 = 103.32*w
    t73 = 6.8773*v
    t74 = t72 + t73 - t71
    t75 = t64 + t74
    t76 = t67 - 2.6938*p
    t77 = -t75 - t76 - 62.726*t58 - 409.44*t63 - 5.8488*t61 - t34*t53 - t54*t70 + 409.44*r*t5*t7 + 5.8488*q*t0*t49*t5*t51 + 62.726*r*t0*t49*t5*t51
    t78 = t12*t77 + t13*t62 + t2*t69
    t79 = 62.726*p
    t80 = t5*t7
    t81 = q*t80
    t82 = q*t53
    t83 = t5*t5*t5
    t84 = t52*t83
    t85 = t53*t63
    t86 = -t79 - 62.726*t82 - 62.726*t85 - 409.44*t81 - t35*t54 - t70*t84 + 409.44*r*t59 + 5.8488*q*t0*t51*t59*t7 + 62.726*r*t0*t51*t59*t7
    t87 = 7.8033*q
    t88 = t53*t87
    t89 = t54*t67
    t90 = t54*t59
    t91 = t45 + t88 + t89 - 8.5426*t81 + 13.9145*p + 8.5426*t60 + t49*t88 + t64*t90 - t59*t89 - t65*t84
    t92 = 19.3171*p
    t93 = t64 + t67 + t72 + t73 - t71 - t92 - 10.7745*t82 - 10.7745*t85 - t41*t54 - t50*t80 - t55*t84 + 6.1112*r*t59 + 386.42*q*t0*t51*t59*t7 + 10.7745*r*t0*t51*t59*t7
    t94 = t12*t86 + t13*t93 + t2*t91
    t95 = t10*t20 + t14*t19 + t18*t4
    t96 = t10*t25 + t14*t24 + t22*t4
    t97 = t10*t29 + t14*t28 + t27*t4
    t98 = t10*t46 + t14*t39
    t99 = t10*t77 + t14*t62 + t4*t69
    t100 = t10*t86 + t14*t93 + t4*t91
    t101 = t19*t31 + t20*t32 - t0*t18
    t102 = t24*t31 + t25*t32 - t0*t22
    t103 = t28*t31 + t29*t32 - t0*t27
    t104 = t31*t39 + t32*t46
    t105 = t31*t62 + t32*t77 - t0*t69
    t106 = t31*t93 + t32*t86 - t0*t91
    t107 = t50 - 409.44*r
    t108 = -t37 - 2.6938*q
    t109 = t44 + 19.3171*r
    t110 = -t0*t107
    t111 = 1636.89*q
    t112 = 1.4838*r
    t113 = 165.54*u
    t114 = 5.8488*v
    t115 = 386.42*w
    t116 = 11.467*q
    t117 = 11.467*r
    t118 = 12.391*r
    t119 = 11.467*t60
    t120 = t113 + t114 + t115 - t111 - t112 - 1060.29*t63 - t116*t53 - t117*t54 - t118*t68 - t119*t54 + 1060.29*r*t5*t7 + 12.391*q*t0*t51*t56 + 11.467*q*t0*t49*t5*t51
    t121 = t118*t59
    t122 = 12.391*t63
    t123 = 1.4838*q
    t124 = 915.55*r
    t125 = t123 + t124 - 7.8033*u + 10.7745*w + 62.726*v
    t126 = t125 - 1060.29*t81 + 12.391*t82 + 1060.29*t60 + t116*t90 + t118*t54 + t122*t53 - t117*t84 - t121*t54
    t127 = -t40 - t43 - 4.9257*r
    t128 = t33 + t36 + 4.9257*q
    t129 = t127*t7 - t128*t5
    t130 = t79 + t87
    t131 = -t74 - t76
    t132 = t131*t7 - t130*t5
    t133 = t48 - t65
    t134 = t75 - t92
    t135 = t133*t7 - t134*t5
    t136 = t111 + t112 - t113 - t114 - t115 - 11.467*p
    t137 = -t125 + 12.391*p
    t138 = t137*t7 - t136*t5
    t139 = t123*t53
    t140 = t139*t49
    t141 = t112*t54
    t142 = t139 + t141 + 1.4838*p
    t143 = -t119 - t140 - t142 - t111*t90 + 11.467*q*t5*t7 + 1636.89*r*t0*t51*t83 + 1.4838*r*t0*t51*t59*t7
    t144 = -t116 - t118 + 6.1112*w + 409.44*v + 8.5426*u
    t145 = -t121 - t144 - 1975.84*p - 915.55*t82 - 915.55*t85 - t123*t90 - t124*t54 + 12.391*q*t5*t7 + 1.4838*r*t0*t51*t83 + 915.55*r*t0*t51*t59*t7
    t146 = t143*t7 - t145*t5
    t147 = t122 + t142 - t140 - 915.55*t58 + t124*t68 + t141*t59 - t118*t80
    t148 = t111*t53
    t149 = t144 + t148 + 2697.18*p + 1636.89*t61 + t112*t68 + t116*t49 - t123*t57 - t148*t49 - 11.467*r*t80 + 1636.89*r*t54
    t150 = t149*t7 - t147*t5
    t151 = t110 + t127*t32 + t128*t31
    t152 = t130*t31 + t131*t32 - t0*t108
    t153 = t133*t32 + t134*t31 - t0*t109
    t154 = t136*t31 + t137*t32
    t155 = t143*t32 + t145*t31 - t0*t126
    t156 = t147*t31 + t149*t32 - t0*t120
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t12*t30 + t13*t26 + t2*t21
    out[:, 0, 1] = t10*t30 + t14*t26 + t21*t4
    out[:, 0, 2] = t26*t31 + t30*t32 - t0*t21
    out[:, 0, 3] = t47
    out[:, 0, 4] = t7*t94 - t5*t78
    out[:, 0, 5] = t31*t78 + t32*t94 - t0*t47
    out[:, 1, 0] = t12*t97 + t13*t96 + t2*t95
    out[:, 1, 1] = t10*t97 + t14*t96 + t4*t95
    out[:, 1, 2] = t31*t96 + t32*t97 - t0*t95
    out[:, 1, 3] = t98
    out[:, 1, 4] = t100*t7 - t5*t99
    out[:, 1, 5] = t100*t32 + t31*t99 - t0*t98
    out[:, 2, 0] = t101*t2 + t102*t13 + t103*t12
    out[:, 2, 1] = t10*t103 + t101*t4 + t102*t14
    out[:, 2, 2] = t102*t31 + t103*t32 - t0*t101
    out[:, 2, 3] = t104
    out[:, 2, 4] = t106*t7 - t105*t5
    out[:, 2, 5] = t105*t31 + t106*t32 - t0*t104
    out[:, 3, 0] = t107*t2 + t108*t13 + t109*t12
    out[:, 3, 1] = t10*t109 + t107*t4 + t108*t14
    out[:, 3, 2] = t110 + t108*t31 + t109*t32
    out[:, 3, 4] = t126*t7 - t120*t5
    out[:, 3, 5] = t120*t31 + t126*t32
    out[:, 4, 0] = t12*t135 + t129*t2 + t13*t132
    out[:, 4, 1] = t10*t135 + t129*t4 + t132*t14
    out[:, 4, 2] = t132*t31 + t135*t32 - t0*t129
    out[:, 4, 3] = t138
    out[:, 4, 4] = t146*t7 - t150*t5
    out[:, 4, 5] = t146*t32 + t150*t31 - t0*t138
    out[:, 5, 0] = t12*t153 + t13*t152 + t151*t2
    out[:, 5, 1] = t10*t153 + t14*t152 + t151*t4
    out[:, 5, 2] = t152*t31 + t153*t32 - t0*t151
    out[:, 5, 3] = t154
    out[:, 5, 4] = t155*t7 - t156*t5
    out[:, 5, 5] = t155*t32 + t156*t31 - t0*t154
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

    Cost after CSE: 35 add/sub, 81 mul, 0 div, 12 calls.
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
            t16 = 748.22*abs(u) + 74.82
            t17 = cth*cth
            t18 = t16*t17
            t19 = 1821.01*abs(w) + 728.4
            t20 = 992.53*abs(v) + 69.48
            t21 = t13*t19
            t22 = t12*t20
            t23 = t10*t22 + t14*t21 + t1*t18*t3
            t24 = t0*t16
            t25 = cth*t7
            t26 = cth*t5
            t27 = t21*t25 + t22*t26 - t2*t24
            t28 = -t24*t4 + t10*t20*t26 + t14*t19*t25
            t29 = t0*t0
            t30 = t5*t5
            t31 = t17*t30
            t32 = t7*t7
            t33 = t17*t32
            t34 = 672.0*abs(p) + 268.8
            t35 = -t0*t34
            t36 = 774.44*abs(q) + 309.77
            t37 = 523.27*abs(r) + 105.0
            t38 = t26*t7
            t39 = t36*t38 - t37*t38
            values = [
                t18*t1*t1 + t19*t13*t13 + t20*t12*t12,
                t23,
                t27,
                0.0,
                0.0,
                0.0,
                t23,
                t18*t3*t3 + t19*t14*t14 + t20*t10*t10,
                t28,
                0.0,
                0.0,
                0.0,
                t27,
                t28,
                t16*t29 + t19*t33 + t20*t31,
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
                t30*t37 + t32*t36,
                t39,
                0.0,
                0.0,
                0.0,
                t35,
                t39,
                t29*t34 + t31*t36 + t33*t37,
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
    t16 = 748.22*np.abs(u) + 74.82
    t17 = cth*cth
    t18 = t16*t17
    t19 = 1821.01*np.abs(w) + 728.4
    t20 = 992.53*np.abs(v) + 69.48
    t21 = t13*t19
    t22 = t12*t20
    t23 = t10*t22 + t14*t21 + t1*t18*t3
    t24 = t0*t16
    t25 = cth*t7
    t26 = cth*t5
    t27 = t21*t25 + t22*t26 - t2*t24
    t28 = -t24*t4 + t10*t20*t26 + t14*t19*t25
    t29 = t0*t0
    t30 = t5*t5
    t31 = t17*t30
    t32 = t7*t7
    t33 = t17*t32
    t34 = 672.0*np.abs(p) + 268.8
    t35 = -t0*t34
    t36 = 774.44*np.abs(q) + 309.77
    t37 = 523.27*np.abs(r) + 105.0
    t38 = t26*t7
    t39 = t36*t38 - t37*t38
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t18*t1*t1 + t19*t13*t13 + t20*t12*t12
    out[:, 0, 1] = t23
    out[:, 0, 2] = t27
    out[:, 1, 0] = t23
    out[:, 1, 1] = t18*t3*t3 + t19*t14*t14 + t20*t10*t10
    out[:, 1, 2] = t28
    out[:, 2, 0] = t27
    out[:, 2, 1] = t28
    out[:, 2, 2] = t16*t29 + t19*t33 + t20*t31
    out[:, 3, 3] = t34
    out[:, 3, 5] = t35
    out[:, 4, 4] = t30*t37 + t32*t36
    out[:, 4, 5] = t39
    out[:, 5, 3] = t35
    out[:, 5, 4] = t39
    out[:, 5, 5] = t29*t34 + t31*t36 + t33*t37
    _check_result("D_eta", out)
    return out if batched else out[0]


def g_eta(eta):
    """inertial restoring vector J^-T g = dP/deta.

    Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.

    Args:
        eta: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg); shape (6,) or with a batch axis first.

    Returns:
        array of shape (6,) (batch axis first for a batch); {n} coordinates eta; N and N m per rad.

    Cost after CSE: 10 add/sub, 31 mul, 0 div, 6 calls.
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
            t0 = math.cos(psi)
            t1 = math.sin(theta)
            t2 = 263.51*cth
            t3 = t1*t2
            t4 = math.sin(phi)
            t5 = math.sin(psi)
            t6 = t4*t5
            t7 = math.cos(phi)
            t8 = t0*t7
            t9 = t2*t7
            t10 = t0*t4
            t11 = cth*t4
            t12 = 263.51*t11
            t13 = 263.51*cth*cth
            values = [
                t12*(t1*t10 - t5*t7) + t9*(t6 + t1*t8) - t0*t3,
                t12*(t8 + t1*t6) + t9*(-t10 + t1*t5*t7) - t3*t5,
                263.51*t1*t1 + t13*t4*t4 + t13*t7*t7,
                5561.478*t11,
                5561.478*t1*t7,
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
    t0 = np.cos(psi)
    t1 = np.sin(theta)
    t2 = 263.51*cth
    t3 = t1*t2
    t4 = np.sin(phi)
    t5 = np.sin(psi)
    t6 = t4*t5
    t7 = np.cos(phi)
    t8 = t0*t7
    t9 = t2*t7
    t10 = t0*t4
    t11 = cth*t4
    t12 = 263.51*t11
    t13 = 263.51*cth*cth
    out = np.zeros((n, 6))
    out[:, 0] = t12*(t1*t10 - t5*t7) + t9*(t6 + t1*t8) - t0*t3
    out[:, 1] = t12*(t8 + t1*t6) + t9*(-t10 + t1*t5*t7) - t3*t5
    out[:, 2] = 263.51*t1*t1 + t13*t4*t4 + t13*t7*t7
    out[:, 3] = 5561.478*t11
    out[:, 4] = 5561.478*t1*t7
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

    Cost after CSE: 171 add/sub, 288 mul, 1 div, 6 calls.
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
            t16 = -7.8033*q - 103.32*v + 165.54*r + 6.8773*w
            t17 = 0.5*t2
            t18 = -323.694*q - 103.32*u + 102.58*v + 6.1112*p + 2437.9*w + 16.6233*r
            t19 = -0.5*t12
            t20 = -409.44*p - 102.58*w + 2437.9*v + 6.8773*u + 323.694*r + 16.6233*q
            t21 = -0.5*t13
            t22 = t18*t19 + t20*t21 - t16*t17
            t23 = 8.5426*p
            t24 = 13.7546*t5
            t25 = -442.21*t5 - 51.29*t7
            t26 = -6.8773*t7 - 103.32*t5
            t27 = 5.8488*t0
            t28 = 1.0/cth
            t29 = t28*t5*t5
            t30 = 62.726*t5
            t31 = t28*t7
            t32 = t0*t31
            t33 = 243.9*t5 + t30*t32 - t27*t29
            t34 = 7.8033*t5
            t35 = t7*t7
            t36 = t31*t5
            t37 = -t34 + 409.44*t7 - t27*t36 + 62.726*t0*t28*t35
            t38 = q*t33 + r*t37 + t23*t5 + t25*u + t26*w - t24*v
            t39 = 206.64*t7
            t40 = 51.29*t5
            t41 = -t40 - 2880.11*t7
            t42 = 386.42*t7
            t43 = t0*t28*t5
            t44 = -1.6921*t7 - t42*t43 + 10.7745*t0*t28*t35
            t45 = 6.1112*t5
            t46 = 165.54*t7
            t47 = 386.42*t0
            t48 = 10.7745*t0
            t49 = t45 - t46 + t36*t48 - t29*t47
            t50 = q*t49 + r*t44 + t23*t7 + t26*v + t41*u - t39*w
            t51 = -409.44*t5 - 6.1112*t7
            t52 = t0*t29
            t53 = t42 - 165.54*t52 + 14.3914*t5 - t32*t34
            t54 = t0*t28*t35
            t55 = -t30 - 7.8033*t54 - 2.2319*t7 - t43*t46
            t56 = p*t51 + q*t53 + r*t55 + t25*v + t41*w + u*(t24 + t39)
            t57 = t19*t38 + t21*t50 - t17*t56
            t58 = -cth*t45 + 409.44*cth*t7
            t59 = cth*t5
            t60 = cth*t7
            t61 = -5.8488*t60 + 386.42*t59
            t62 = -10.7745*t59 + 62.726*cth*t7
            t63 = 206.64*t59
            t64 = 13.7546*t60
            t65 = 103.32*t0 + 442.21*t60 - cth*t40
            t66 = -2880.11*t59 - 6.8773*t0 + 51.29*cth*t7
            t67 = p*t58 + q*t61 + r*t62 + t65*v + t66*w + u*(t63 - t64)
            t68 = -8.5426*t60 - 6.1112*t0
            t69 = t47 + cth*t46
            t70 = -t48 + 7.8033*t60
            t71 = -102.58*t0
            t72 = -6.8773*t59 - 2437.9*t0 + 103.32*cth*t7
            t73 = p*t68 + q*t69 + r*t70 + t65*u + t72*w + v*(t64 + t71)
            t74 = 409.44*t0 + 8.5426*t59
            t75 = -t27 - 165.54*t59
            t76 = 62.726*t0 - cth*t34
            t77 = p*t74 + q*t75 + r*t76 + t66*u + t72*v + w*(-t63 - t71)
            t78 = t19*t73 + t21*t77 - t17*t67
            t79 = 0.5*t4
            t80 = 0.5*t14
            t81 = -0.5*t10
            t82 = t18*t81 + t20*t80 - t16*t79
            t83 = t38*t81 + t50*t80 - t56*t79
            t84 = t73*t81 + t77*t80 - t67*t79
            t85 = 0.5*t60
            t86 = 0.5*t59
            t87 = t18*t86 + t20*t85 - 0.5*t0*t16
            t88 = t38*t86 + t50*t85 - 0.5*t0*t56
            t89 = t73*t86 + t77*t85 - 0.5*t0*t67
            t90 = t5*v
            t91 = t7*w
            t92 = t51*u
            t93 = -323.694*v - 7.8033*u - 721.34*r - 12.391*p + 2.9676*q + 16.6233*w
            t94 = -721.34*q - 2.9676*r + 165.54*u + 11.467*p + 323.694*w + 16.6233*v
            t95 = 0.5*t5
            t96 = 12.391*t5
            t97 = -11.467*t52 + 1060.29*t5 - t32*t96
            t98 = q*t97
            t99 = 11.467*t7
            t100 = -12.391*t54 + 1060.29*t7 - t43*t99
            t101 = r*t100
            t102 = 0.5*t101 + 0.5*t92 + 0.5*t98 + 4.2713*t90 + 4.2713*t91 + t94*t95 - 0.5*t7*t93
            t103 = 0.5*t0
            t104 = t103*(-12.391*q - 409.44*w + 6.1112*v + 11.467*r) + 0.5*t58*u + 0.5*t68*v + 0.5*t74*w - 0.5*cth*t5*t93 - 0.5*cth*t7*t94
            t105 = t32*t5
            t106 = 2.9676*t105
            t107 = -t96 - t99 + 1.4838*t52 + 1.4838*t54 + 2552.44*t105
            t108 = t85*(p*t100 + q*t107 + r*(t106 - 24.782*t7 + 1831.1*t54) + t37*v + t44*w + t55*u) + t86*(p*t97 + q*(t106 - 22.934*t5 + 3273.78*t52) + r*t107 + t33*v + t49*w + t53*u) + t95*(t62*u + t70*v + t76*w) - t103*(t101 + t92 + t98 + 8.5426*t90 + 8.5426*t91) - 0.5*t7*(t61*u + t69*v + t75*w)
            values = [
                0.0,
                0.0,
                0.0,
                t22,
                t57,
                t78,
                0.0,
                0.0,
                0.0,
                t82,
                t83,
                t84,
                0.0,
                0.0,
                0.0,
                -t87,
                -t88,
                -t89,
                -t22,
                -t82,
                t87,
                0.0,
                -t102,
                -t104,
                -t57,
                -t83,
                t88,
                t102,
                0.0,
                t108,
                -t78,
                -t84,
                t89,
                t104,
                -t108,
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
    t16 = -7.8033*q - 103.32*v + 165.54*r + 6.8773*w
    t17 = 0.5*t2
    t18 = -323.694*q - 103.32*u + 102.58*v + 6.1112*p + 2437.9*w + 16.6233*r
    t19 = -0.5*t12
    t20 = -409.44*p - 102.58*w + 2437.9*v + 6.8773*u + 323.694*r + 16.6233*q
    t21 = -0.5*t13
    t22 = t18*t19 + t20*t21 - t16*t17
    t23 = 8.5426*p
    t24 = 13.7546*t5
    t25 = -442.21*t5 - 51.29*t7
    t26 = -6.8773*t7 - 103.32*t5
    t27 = 5.8488*t0
    t28 = 1.0/cth
    t29 = t28*t5*t5
    t30 = 62.726*t5
    t31 = t28*t7
    t32 = t0*t31
    t33 = 243.9*t5 + t30*t32 - t27*t29
    t34 = 7.8033*t5
    t35 = t7*t7
    t36 = t31*t5
    t37 = -t34 + 409.44*t7 - t27*t36 + 62.726*t0*t28*t35
    t38 = q*t33 + r*t37 + t23*t5 + t25*u + t26*w - t24*v
    t39 = 206.64*t7
    t40 = 51.29*t5
    t41 = -t40 - 2880.11*t7
    t42 = 386.42*t7
    t43 = t0*t28*t5
    t44 = -1.6921*t7 - t42*t43 + 10.7745*t0*t28*t35
    t45 = 6.1112*t5
    t46 = 165.54*t7
    t47 = 386.42*t0
    t48 = 10.7745*t0
    t49 = t45 - t46 + t36*t48 - t29*t47
    t50 = q*t49 + r*t44 + t23*t7 + t26*v + t41*u - t39*w
    t51 = -409.44*t5 - 6.1112*t7
    t52 = t0*t29
    t53 = t42 - 165.54*t52 + 14.3914*t5 - t32*t34
    t54 = t0*t28*t35
    t55 = -t30 - 7.8033*t54 - 2.2319*t7 - t43*t46
    t56 = p*t51 + q*t53 + r*t55 + t25*v + t41*w + u*(t24 + t39)
    t57 = t19*t38 + t21*t50 - t17*t56
    t58 = -cth*t45 + 409.44*cth*t7
    t59 = cth*t5
    t60 = cth*t7
    t61 = -5.8488*t60 + 386.42*t59
    t62 = -10.7745*t59 + 62.726*cth*t7
    t63 = 206.64*t59
    t64 = 13.7546*t60
    t65 = 103.32*t0 + 442.21*t60 - cth*t40
    t66 = -2880.11*t59 - 6.8773*t0 + 51.29*cth*t7
    t67 = p*t58 + q*t61 + r*t62 + t65*v + t66*w + u*(t63 - t64)
    t68 = -8.5426*t60 - 6.1112*t0
    t69 = t47 + cth*t46
    t70 = -t48 + 7.8033*t60
    t71 = -102.58*t0
    t72 = -6.8773*t59 - 2437.9*t0 + 103.32*cth*t7
    t73 = p*t68 + q*t69 + r*t70 + t65*u + t72*w + v*(t64 + t71)
    t74 = 409.44*t0 + 8.5426*t59
    t75 = -t27 - 165.54*t59
    t76 = 62.726*t0 - cth*t34
    t77 = p*t74 + q*t75 + r*t76 + t66*u + t72*v + w*(-t63 - t71)
    t78 = t19*t73 + t21*t77 - t17*t67
    t79 = 0.5*t4
    t80 = 0.5*t14
    t81 = -0.5*t10
    t82 = t18*t81 + t20*t80 - t16*t79
    t83 = t38*t81 + t50*t80 - t56*t79
    t84 = t73*t81 + t77*t80 - t67*t79
    t85 = 0.5*t60
    t86 = 0.5*t59
    t87 = t18*t86 + t20*t85 - 0.5*t0*t16
    t88 = t38*t86 + t50*t85 - 0.5*t0*t56
    t89 = t73*t86 + t77*t85 - 0.5*t0*t67
    t90 = t5*v
    t91 = t7*w
    t92 = t51*u
    t93 = -323.694*v - 7.8033*u - 721.34*r - 12.391*p + 2.9676*q + 16.6233*w
    t94 = -721.34*q - 2.9676*r + 165.54*u + 11.467*p + 323.694*w + 16.6233*v
    t95 = 0.5*t5
    t96 = 12.391*t5
    t97 = -11.467*t52 + 1060.29*t5 - t32*t96
    t98 = q*t97
    t99 = 11.467*t7
    t100 = -12.391*t54 + 1060.29*t7 - t43*t99
    t101 = r*t100
    t102 = 0.5*t101 + 0.5*t92 + 0.5*t98 + 4.2713*t90 + 4.2713*t91 + t94*t95 - 0.5*t7*t93
    t103 = 0.5*t0
    t104 = t103*(-12.391*q - 409.44*w + 6.1112*v + 11.467*r) + 0.5*t58*u + 0.5*t68*v + 0.5*t74*w - 0.5*cth*t5*t93 - 0.5*cth*t7*t94
    t105 = t32*t5
    t106 = 2.9676*t105
    t107 = -t96 - t99 + 1.4838*t52 + 1.4838*t54 + 2552.44*t105
    t108 = t85*(p*t100 + q*t107 + r*(t106 - 24.782*t7 + 1831.1*t54) + t37*v + t44*w + t55*u) + t86*(p*t97 + q*(t106 - 22.934*t5 + 3273.78*t52) + r*t107 + t33*v + t49*w + t53*u) + t95*(t62*u + t70*v + t76*w) - t103*(t101 + t92 + t98 + 8.5426*t90 + 8.5426*t91) - 0.5*t7*(t61*u + t69*v + t75*w)
    out = np.zeros((n, 6, 6))
    out[:, 0, 3] = t22
    out[:, 0, 4] = t57
    out[:, 0, 5] = t78
    out[:, 1, 3] = t82
    out[:, 1, 4] = t83
    out[:, 1, 5] = t84
    out[:, 2, 3] = -t87
    out[:, 2, 4] = -t88
    out[:, 2, 5] = -t89
    out[:, 3, 0] = -t22
    out[:, 3, 1] = -t82
    out[:, 3, 2] = t87
    out[:, 3, 4] = -t102
    out[:, 3, 5] = -t104
    out[:, 4, 0] = -t57
    out[:, 4, 1] = -t83
    out[:, 4, 2] = t88
    out[:, 4, 3] = t102
    out[:, 4, 5] = t108
    out[:, 5, 0] = -t78
    out[:, 5, 1] = -t84
    out[:, 5, 2] = t89
    out[:, 5, 3] = t104
    out[:, 5, 4] = -t108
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

    Cost after CSE: 314 add/sub, 431 mul, 1 div, 6 calls.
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
            t20 = q*t4
            t21 = p*t11
            t22 = t20 - t21
            t23 = -51.29*t12 - 103.32*t2 + 51.29*t14 + 5522.77*t16 + 5522.77*t9
            t24 = t0*t12
            t25 = -6.8773*t4 - 51.29*t13 + 51.29*t24 + 3084.87*t10 + 3084.87*t8
            t26 = r*t2
            t27 = -0.5*t26 + 0.5*p*t17
            t28 = -5522.77*t13 - 103.32*t4 + 51.29*t10 + 51.29*t8 + 5522.77*t24
            t29 = q*t2
            t30 = p*t15
            t31 = 0.5*t29 - 0.5*t30
            t32 = r*t4
            t33 = -t32 + p*t18
            t34 = -3084.87*t12 - 6.8773*t2 + 51.29*t16 + 51.29*t9 + 3084.87*t14
            t35 = 6.8773*t0
            t36 = 103.32*t0
            t37 = -6.8773*t8 - t12*t36 - t35*t9 + 103.32*t1*t5 + 2642.66*cth*t3
            t38 = q*t17
            t39 = -0.5*t38 + 0.5*r*t15
            t40 = q*t18
            t41 = -t40 + r*t11
            t42 = -103.32*t9 - t13*t35 - t36*t8 + 6.8773*t3*t7 + 2642.66*cth*t1
            t43 = t25*t27 + t28*t31 + t37*t39 - 0.5*t22*t23 - 0.5*t33*t34 - 0.5*t41*t42
            t44 = cth*t5
            t45 = cth*t7
            t46 = t35 + 51.29*t45 + 3084.87*t44
            t47 = t36 + 51.29*t44 + 5522.77*t45
            t48 = r*t0
            t49 = cth*p
            t50 = t49*t7
            t51 = t48 + t50
            t52 = q*t0
            t53 = t49*t5
            t54 = -t52 - t53
            t55 = q*t7
            t56 = cth*t55
            t57 = -t56 + cth*r*t5
            t58 = -2642.66*t0 - 6.8773*t44 - 103.32*t45
            t59 = t27*t46 + t31*t47 + t39*t58 - 0.5*t23*t54 - 0.5*t34*t51 - 0.5*t42*t57
            t60 = 4.2713*r*t15
            t61 = 204.72*p*t17
            t62 = 3.0556*t30
            t63 = 4.2713*t38
            t64 = 3.0556*t29
            t65 = 204.72*t26
            t66 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
            t67 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
            t68 = -t67
            t69 = t15*t68 + t17*t66
            t70 = -t66
            t71 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
            t72 = -t71
            t73 = t15*t72 + t2*t70
            t74 = t17*t71 + t2*t67
            t75 = 62.726*t5
            t76 = -t75 - 5.8488*t7
            t77 = 386.42*t7
            t78 = -t77 - 10.7745*t5
            t79 = -165.54*t7 + 7.8033*t5
            t80 = t7*t7
            t81 = r*t5
            t82 = t55 - t81
            t83 = t0/cth
            t84 = t82*t83
            t85 = t5*t80*t84
            t86 = t5*t7
            t87 = t84*t86
            t88 = p + t83*(q*t5 + r*t7)
            t89 = -t87 - t88
            t90 = t7*t89
            t91 = t85 + t90
            t92 = -3.90165*t2 - 31.363*t12 + 5.38725*t16 + 5.38725*t9 + 31.363*t14
            t93 = t5*t5
            t94 = t7*t84*t93
            t95 = t88 - t87
            t96 = t5*t95
            t97 = -t94 - t96
            t98 = -193.21*t16 - 193.21*t9 - 82.77*t2 - 2.9244*t14 + 2.9244*t3*t7
            t99 = t27*t76 + t31*t78 + t39*t79 - t91*t92 - t97*t98
            t100 = 409.44*t0
            t101 = 5.8488*t44
            t102 = -t100 - t101 + 62.726*cth*t7
            t103 = t102*t27
            t104 = 6.1112*t0
            t105 = -t104 - 386.42*t44 + 10.7745*cth*t7
            t106 = t105*t31
            t107 = 8.5426*t0
            t108 = -t107 - 7.8033*t45 - 165.54*t44
            t109 = t108*t39
            t110 = cth*t82
            t111 = t110*t93
            t112 = t110*t80
            t113 = -0.5*t111 - 0.5*t112
            t114 = t113*(-409.44*t12 + 6.1112*t9 + 8.5426*t2 + t100*t13 + t104*t8)
            t115 = t0*t82
            t116 = t115*t5*t5*t5
            t117 = t45*t95
            t118 = t117 - t116
            t119 = t118*t98
            t120 = t115*t7*t7*t7
            t121 = t44*t89
            t122 = t121 - t120
            t123 = t122*t92
            t124 = 0.5*t22
            t125 = 0.5*t33
            t126 = 0.5*t41
            t127 = t124*t47 + t125*t46 + t126*t58 - 0.5*t25*t51 - 0.5*t28*t54 - 0.5*t37*t57
            t128 = 4.2713*r*t11
            t129 = 204.72*p*t18
            t130 = 3.0556*t21
            t131 = 4.2713*t40
            t132 = 3.0556*t20
            t133 = 204.72*t32
            t134 = t11*t68 + t18*t66
            t135 = t11*t72 + t4*t70
            t136 = t18*t71 + t4*t67
            t137 = -3.90165*t4 - 5.38725*t13 + 5.38725*t24 + 31.363*t10 + 31.363*t8
            t138 = -193.21*t24 - 82.77*t4 - 2.9244*t10 - 2.9244*t8 + 193.21*t1*t5
            t139 = t124*t78 + t125*t76 + t126*t79 - t137*t91 - t138*t97
            t140 = t105*t124
            t141 = t102*t125
            t142 = t108*t126
            t143 = t113*(-6.1112*t13 + 409.44*t8 + 8.5426*t4 + t100*t9 + t104*t12)
            t144 = t118*t138
            t145 = t122*t137
            t146 = 204.72*t48
            t147 = 3.0556*t52
            t148 = 4.2713*cth*t81
            t149 = 204.72*t50
            t150 = 3.0556*t53
            t151 = 4.2713*t56
            t152 = t44*t68 + t45*t66
            t153 = 0.5*t51
            t154 = t153*t76
            t155 = 0.5*t54
            t156 = t155*t78
            t157 = 0.5*t57
            t158 = t157*t79
            t159 = t44*t72 - t0*t70
            t160 = t45*t71 - t0*t67
            t161 = -0.5*t101 + 82.77*t0 - 0.5*cth*t77
            t162 = t161*t97
            t163 = 5.38725*t45 + 3.90165*t0 + 0.5*cth*t75
            t164 = t163*t91
            t165 = t118*t161
            t166 = t122*t163
            t167 = t113*(-t107 + 6.1112*t45 + 409.44*t44)
            t168 = t102*t153
            t169 = t105*t155
            t170 = t108*t157
            t171 = t159*t45 + t160*t44 - t0*t152
            t172 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w
            t173 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
            t174 = -5.7335*t94 - 5.7335*t96 + 6.1955*t85 + 6.1955*t90
            t175 = -6.1955*t120 - 5.7335*t116 + 5.7335*t117 + 6.1955*t121 + 530.145*t111 + 530.145*t112
            t176 = t68*t7 - t5*t66
            t177 = t7*t72
            t178 = t5*t71
            t179 = cth*t93
            t180 = -t173
            t181 = -t172
            t182 = t181*t5
            t183 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
            t184 = -t183
            t185 = t113*(-11.467*t7 + 12.391*t5)
            t186 = 1.4838*t5
            t187 = 0.5*t118*(-t186 + 1636.89*t7)
            t188 = 0.5*t122*(-915.55*t5 + 1.4838*t7)
            t189 = 0.5*t97*(11.467*t0 + 1636.89*t44 + 1.4838*cth*t7)
            t190 = 0.5*t91*(12.391*t0 + 915.55*t45 + cth*t186)
            t191 = t180*t44 + t181*t45
            t192 = t183*t44 - t0*t172
            t193 = t184*t45 - t0*t173
            values = [
                0.0,
                -t43,
                -t59,
                t62 + t63 + t65 + t69 - t60 - t61 - t64,
                -t99 + t7*t74 - t5*t73,
                t114 + t119 + t123 - t103 - t106 - t109 + t44*t74 + t45*t73 - t0*t69,
                t43,
                0.0,
                -t127,
                t130 + t131 + t133 + t134 - t128 - t129 - t132,
                -t139 + t136*t7 - t135*t5,
                t143 + t144 + t145 - t140 - t141 - t142 + t135*t45 + t136*t44 - t0*t134,
                t59,
                t127,
                0.0,
                t147 + t150 + t151 + t152 - t146 - t148 - t149,
                t162 + t164 - t154 - t156 - t158 + t160*t7 - t159*t5,
                t165 + t166 + t167 + t171 - t168 - t169 - t170,
                t60 + t61 + t64 - t62 - t63 - t65 + t15*t67 + t17*t70,
                t128 + t129 + t132 - t130 - t131 - t133 + t11*t67 + t18*t70,
                t146 + t148 + t149 - t147 - t150 - t151 + t44*t67 + t45*t70,
                0.0,
                -t174 + t173*t7 - t172*t5,
                -t175 + cth*t172*t7 + cth*t173*t5,
                t99 + t17*t177 + t176*t2 - t15*t178,
                t139 + t176*t4 + t177*t18 - t11*t178,
                t154 + t156 + t158 - t162 - t164 - t0*t176 - t179*t71 + cth*t72*t80,
                t174 - t182 + t180*t7,
                -t183*t86 - t184*t86,
                t185 + t187 + t188 - t189 - t190 - t0*(-t182 + t180*t7) - t179*t184 + cth*t183*t80,
                t103 + t106 + t109 - t114 - t119 - t123 + t15*t160 + t152*t2 + t159*t17,
                t140 + t141 + t142 - t143 - t144 - t145 + t11*t160 + t152*t4 + t159*t18,
                t168 + t169 + t170 + t171 - t165 - t166 - t167,
                t175 + t191,
                t189 + t190 - t185 - t187 - t188 + t193*t7 - t192*t5,
                t192*t45 + t193*t44 - t0*t191,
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
    t20 = q*t4
    t21 = p*t11
    t22 = t20 - t21
    t23 = -51.29*t12 - 103.32*t2 + 51.29*t14 + 5522.77*t16 + 5522.77*t9
    t24 = t0*t12
    t25 = -6.8773*t4 - 51.29*t13 + 51.29*t24 + 3084.87*t10 + 3084.87*t8
    t26 = r*t2
    t27 = -0.5*t26 + 0.5*p*t17
    t28 = -5522.77*t13 - 103.32*t4 + 51.29*t10 + 51.29*t8 + 5522.77*t24
    t29 = q*t2
    t30 = p*t15
    t31 = 0.5*t29 - 0.5*t30
    t32 = r*t4
    t33 = -t32 + p*t18
    t34 = -3084.87*t12 - 6.8773*t2 + 51.29*t16 + 51.29*t9 + 3084.87*t14
    t35 = 6.8773*t0
    t36 = 103.32*t0
    t37 = -6.8773*t8 - t12*t36 - t35*t9 + 103.32*t1*t5 + 2642.66*cth*t3
    t38 = q*t17
    t39 = -0.5*t38 + 0.5*r*t15
    t40 = q*t18
    t41 = -t40 + r*t11
    t42 = -103.32*t9 - t13*t35 - t36*t8 + 6.8773*t3*t7 + 2642.66*cth*t1
    t43 = t25*t27 + t28*t31 + t37*t39 - 0.5*t22*t23 - 0.5*t33*t34 - 0.5*t41*t42
    t44 = cth*t5
    t45 = cth*t7
    t46 = t35 + 51.29*t45 + 3084.87*t44
    t47 = t36 + 51.29*t44 + 5522.77*t45
    t48 = r*t0
    t49 = cth*p
    t50 = t49*t7
    t51 = t48 + t50
    t52 = q*t0
    t53 = t49*t5
    t54 = -t52 - t53
    t55 = q*t7
    t56 = cth*t55
    t57 = -t56 + cth*r*t5
    t58 = -2642.66*t0 - 6.8773*t44 - 103.32*t45
    t59 = t27*t46 + t31*t47 + t39*t58 - 0.5*t23*t54 - 0.5*t34*t51 - 0.5*t42*t57
    t60 = 4.2713*r*t15
    t61 = 204.72*p*t17
    t62 = 3.0556*t30
    t63 = 4.2713*t38
    t64 = 3.0556*t29
    t65 = 204.72*t26
    t66 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
    t67 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
    t68 = -t67
    t69 = t15*t68 + t17*t66
    t70 = -t66
    t71 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
    t72 = -t71
    t73 = t15*t72 + t2*t70
    t74 = t17*t71 + t2*t67
    t75 = 62.726*t5
    t76 = -t75 - 5.8488*t7
    t77 = 386.42*t7
    t78 = -t77 - 10.7745*t5
    t79 = -165.54*t7 + 7.8033*t5
    t80 = t7*t7
    t81 = r*t5
    t82 = t55 - t81
    t83 = t0/cth
    t84 = t82*t83
    t85 = t5*t80*t84
    t86 = t5*t7
    t87 = t84*t86
    t88 = p + t83*(q*t5 + r*t7)
    t89 = -t87 - t88
    t90 = t7*t89
    t91 = t85 + t90
    t92 = -3.90165*t2 - 31.363*t12 + 5.38725*t16 + 5.38725*t9 + 31.363*t14
    t93 = t5*t5
    t94 = t7*t84*t93
    t95 = t88 - t87
    t96 = t5*t95
    t97 = -t94 - t96
    t98 = -193.21*t16 - 193.21*t9 - 82.77*t2 - 2.9244*t14 + 2.9244*t3*t7
    t99 = t27*t76 + t31*t78 + t39*t79 - t91*t92 - t97*t98
    t100 = 409.44*t0
    t101 = 5.8488*t44
    t102 = -t100 - t101 + 62.726*cth*t7
    t103 = t102*t27
    t104 = 6.1112*t0
    t105 = -t104 - 386.42*t44 + 10.7745*cth*t7
    t106 = t105*t31
    t107 = 8.5426*t0
    t108 = -t107 - 7.8033*t45 - 165.54*t44
    t109 = t108*t39
    t110 = cth*t82
    t111 = t110*t93
    t112 = t110*t80
    t113 = -0.5*t111 - 0.5*t112
    t114 = t113*(-409.44*t12 + 6.1112*t9 + 8.5426*t2 + t100*t13 + t104*t8)
    t115 = t0*t82
    t116 = t115*t5*t5*t5
    t117 = t45*t95
    t118 = t117 - t116
    t119 = t118*t98
    t120 = t115*t7*t7*t7
    t121 = t44*t89
    t122 = t121 - t120
    t123 = t122*t92
    t124 = 0.5*t22
    t125 = 0.5*t33
    t126 = 0.5*t41
    t127 = t124*t47 + t125*t46 + t126*t58 - 0.5*t25*t51 - 0.5*t28*t54 - 0.5*t37*t57
    t128 = 4.2713*r*t11
    t129 = 204.72*p*t18
    t130 = 3.0556*t21
    t131 = 4.2713*t40
    t132 = 3.0556*t20
    t133 = 204.72*t32
    t134 = t11*t68 + t18*t66
    t135 = t11*t72 + t4*t70
    t136 = t18*t71 + t4*t67
    t137 = -3.90165*t4 - 5.38725*t13 + 5.38725*t24 + 31.363*t10 + 31.363*t8
    t138 = -193.21*t24 - 82.77*t4 - 2.9244*t10 - 2.9244*t8 + 193.21*t1*t5
    t139 = t124*t78 + t125*t76 + t126*t79 - t137*t91 - t138*t97
    t140 = t105*t124
    t141 = t102*t125
    t142 = t108*t126
    t143 = t113*(-6.1112*t13 + 409.44*t8 + 8.5426*t4 + t100*t9 + t104*t12)
    t144 = t118*t138
    t145 = t122*t137
    t146 = 204.72*t48
    t147 = 3.0556*t52
    t148 = 4.2713*cth*t81
    t149 = 204.72*t50
    t150 = 3.0556*t53
    t151 = 4.2713*t56
    t152 = t44*t68 + t45*t66
    t153 = 0.5*t51
    t154 = t153*t76
    t155 = 0.5*t54
    t156 = t155*t78
    t157 = 0.5*t57
    t158 = t157*t79
    t159 = t44*t72 - t0*t70
    t160 = t45*t71 - t0*t67
    t161 = -0.5*t101 + 82.77*t0 - 0.5*cth*t77
    t162 = t161*t97
    t163 = 5.38725*t45 + 3.90165*t0 + 0.5*cth*t75
    t164 = t163*t91
    t165 = t118*t161
    t166 = t122*t163
    t167 = t113*(-t107 + 6.1112*t45 + 409.44*t44)
    t168 = t102*t153
    t169 = t105*t155
    t170 = t108*t157
    t171 = t159*t45 + t160*t44 - t0*t152
    t172 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w
    t173 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
    t174 = -5.7335*t94 - 5.7335*t96 + 6.1955*t85 + 6.1955*t90
    t175 = -6.1955*t120 - 5.7335*t116 + 5.7335*t117 + 6.1955*t121 + 530.145*t111 + 530.145*t112
    t176 = t68*t7 - t5*t66
    t177 = t7*t72
    t178 = t5*t71
    t179 = cth*t93
    t180 = -t173
    t181 = -t172
    t182 = t181*t5
    t183 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
    t184 = -t183
    t185 = t113*(-11.467*t7 + 12.391*t5)
    t186 = 1.4838*t5
    t187 = 0.5*t118*(-t186 + 1636.89*t7)
    t188 = 0.5*t122*(-915.55*t5 + 1.4838*t7)
    t189 = 0.5*t97*(11.467*t0 + 1636.89*t44 + 1.4838*cth*t7)
    t190 = 0.5*t91*(12.391*t0 + 915.55*t45 + cth*t186)
    t191 = t180*t44 + t181*t45
    t192 = t183*t44 - t0*t172
    t193 = t184*t45 - t0*t173
    out = np.zeros((n, 6, 6))
    out[:, 0, 1] = -t43
    out[:, 0, 2] = -t59
    out[:, 0, 3] = t62 + t63 + t65 + t69 - t60 - t61 - t64
    out[:, 0, 4] = -t99 + t7*t74 - t5*t73
    out[:, 0, 5] = t114 + t119 + t123 - t103 - t106 - t109 + t44*t74 + t45*t73 - t0*t69
    out[:, 1, 0] = t43
    out[:, 1, 2] = -t127
    out[:, 1, 3] = t130 + t131 + t133 + t134 - t128 - t129 - t132
    out[:, 1, 4] = -t139 + t136*t7 - t135*t5
    out[:, 1, 5] = t143 + t144 + t145 - t140 - t141 - t142 + t135*t45 + t136*t44 - t0*t134
    out[:, 2, 0] = t59
    out[:, 2, 1] = t127
    out[:, 2, 3] = t147 + t150 + t151 + t152 - t146 - t148 - t149
    out[:, 2, 4] = t162 + t164 - t154 - t156 - t158 + t160*t7 - t159*t5
    out[:, 2, 5] = t165 + t166 + t167 + t171 - t168 - t169 - t170
    out[:, 3, 0] = t60 + t61 + t64 - t62 - t63 - t65 + t15*t67 + t17*t70
    out[:, 3, 1] = t128 + t129 + t132 - t130 - t131 - t133 + t11*t67 + t18*t70
    out[:, 3, 2] = t146 + t148 + t149 - t147 - t150 - t151 + t44*t67 + t45*t70
    out[:, 3, 4] = -t174 + t173*t7 - t172*t5
    out[:, 3, 5] = -t175 + cth*t172*t7 + cth*t173*t5
    out[:, 4, 0] = t99 + t17*t177 + t176*t2 - t15*t178
    out[:, 4, 1] = t139 + t176*t4 + t177*t18 - t11*t178
    out[:, 4, 2] = t154 + t156 + t158 - t162 - t164 - t0*t176 - t179*t71 + cth*t72*t80
    out[:, 4, 3] = t174 - t182 + t180*t7
    out[:, 4, 4] = -t183*t86 - t184*t86
    out[:, 4, 5] = t185 + t187 + t188 - t189 - t190 - t0*(-t182 + t180*t7) - t179*t184 + cth*t183*t80
    out[:, 5, 0] = t103 + t106 + t109 - t114 - t119 - t123 + t15*t160 + t152*t2 + t159*t17
    out[:, 5, 1] = t140 + t141 + t142 - t143 - t144 - t145 + t11*t160 + t152*t4 + t159*t18
    out[:, 5, 2] = t168 + t169 + t170 + t171 - t165 - t166 - t167
    out[:, 5, 3] = t175 + t191
    out[:, 5, 4] = t189 + t190 - t185 - t187 - t188 + t193*t7 - t192*t5
    out[:, 5, 5] = t192*t45 + t193*t44 - t0*t191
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

    Cost after CSE: 2899 add/sub, 1325 mul, 3 div, 30 calls.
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
            t1 = math.sin(phi)
            t2 = math.sin(psi)
            t3 = t1*t2
            t4 = math.sin(theta)
            t5 = math.cos(phi)
            t6 = t0*t5
            t7 = t3 + t4*t6
            t8 = t2*t5
            t9 = t0*t1
            t10 = -t8 + t4*t9
            t11 = t6 + t3*t4
            t12 = t9 - t2*t4*t5
            t13 = -t12
            t14 = cth*t1
            t15 = cth*t5
            t16 = 1.0/cth
            t17 = t1*t16
            t18 = t16*t5
            t19 = 748.22*abs(u) + 74.82
            t20 = cth*cth
            t21 = t19*t20
            t22 = 1821.01*abs(w) + 728.4
            t23 = 992.53*abs(v) + 69.48
            t24 = t22*t7
            t25 = t10*t23
            t26 = t11*t25 + t13*t24 + t0*t2*t21
            t27 = cth*t0
            t28 = t19*t4
            t29 = t14*t25 + t15*t24 - t27*t28
            t30 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p_ + 62.726*r + 3084.87*v
            t31 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p_ + 10.7745*r + 5522.77*w
            t32 = -t31
            t33 = p_n1*t7 + p_n2*t13 + p_n3*t15
            t34 = p_n1*t10 + p_n2*t11 + p_n3*t14
            t35 = t34*t7 - t10*t33
            t36 = -t30
            t37 = -2642.66*u - 8.5426*p_ + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
            t38 = -t37
            t39 = t10*t38 + t27*t36
            t40 = t27*t31 + t37*t7
            t41 = cth*t2
            t42 = p_n1*t27 + p_n2*t41 - p_n3*t4
            t43 = t4*t42
            t44 = cth*t33
            t45 = cth*t34
            t46 = t44*t6 + t45*t9 - t0*t43
            t47 = cth*t42
            t48 = t2*t47
            t49 = t12*t33
            t50 = -t11
            t51 = t34*t50
            t52 = -t28*t41 + t11*t14*t23 + t13*t15*t22
            t53 = t13*t34 + t33*t50
            t54 = t11*t38 + t36*t41
            t55 = t13*t37 + t31*t41
            t56 = t3*t45 + t44*t8 - t2*t43
            t57 = t0*t47 + t10*t34 + t33*t7
            t58 = t1*t1
            t59 = t5*t5
            t60 = t14*t33
            t61 = t15*t34
            t62 = t14*t32 + t15*t30
            t63 = t15*t37 - t31*t4
            t64 = t14*t38 - t36*t4
            t65 = t47 + t1*t34*t4 + t33*t4*t5
            t66 = t14*t63 + t15*t64 - t4*t62
            t67 = 672.0*abs(p_) + 268.8
            t68 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p_ + 386.42*w
            t69 = -7.8033*u - 12.391*p_ + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
            t70 = p_n4*t4
            t71 = p_n5*t5 + p_n6*t17 + t17*t70
            t72 = t1*t71
            t73 = p_n6*t18 + t18*t70 - p_n5*t1
            t74 = t5*t73
            t75 = t72 + t74
            t76 = -t4*t67
            t77 = t15*t71
            t78 = t14*t73
            t79 = t32*t5 - t1*t30
            t80 = t38*t5
            t81 = t1*t37
            t82 = -t69
            t83 = -t68
            t84 = t1*t83
            t85 = 774.44*abs(q) + 309.77
            t86 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p_
            t87 = -t86
            t88 = t5*t85 - t1*t87
            t89 = 523.27*abs(r) + 105.0
            t90 = t5*t86 - t1*t89
            t91 = cth*p_n4 + t4*t72 + t4*t74
            t92 = t76 + t14*t82 + t15*t83
            t93 = t14*t85 + t15*t87 - t4*t69
            t94 = t14*t86 + t15*t89 - t4*t68
            values = [
                t21*t0*t0 + t22*t7*t7 + t23*t10*t10,
                t26,
                t29,
                -t35 + t10*t32 + t30*t7,
                -t46 + t40*t5 - t1*t39,
                t48 - t49 - t51 + t14*t40 + t15*t39 - t4*(t10*t32 + t30*t7),
                t26,
                t21*t2*t2 + t22*t13*t13 + t23*t11*t11,
                t52,
                -t53 + t11*t32 + t13*t30,
                -t56 + t5*t55 - t1*t54,
                -t57 - t4*(t11*t32 + t13*t30) + cth*t1*t55 + cth*t5*t54,
                t29,
                t52,
                t19*t4*t4 + t20*t22*t59 + t20*t23*t58,
                t60 + t62 - t61,
                t65 + t5*t63 - t1*t64,
                t66,
                t35 + t10*t31 + t36*t7,
                t53 + t11*t31 + t13*t36,
                t61 - t60 + t14*t31 + t15*t36,
                t67,
                -t75 + t5*t69 - t1*t68,
                t76 + t77 - t78 + t14*t69 + t15*t68,
                t46 + t27*t79 + t7*t80 - t10*t81,
                t56 + t13*t80 + t41*t79 - t11*t81,
                -t65 - t4*t79 + cth*t38*t59 - cth*t37*t58,
                t75 - t84 + t5*t82,
                t5*t88 - t1*t90,
                -t91 - t4*(-t84 + t5*t82) + cth*t1*t88 + cth*t5*t90,
                t49 + t51 - t48 + t10*t63 + t27*t62 + t64*t7,
                t57 + t11*t63 + t13*t64 + t41*t62,
                t66,
                t78 + t92 - t77,
                t91 + t5*t93 - t1*t94,
                t14*t93 + t15*t94 - t4*t92,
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
    t1 = np.sin(phi)
    t2 = np.sin(psi)
    t3 = t1*t2
    t4 = np.sin(theta)
    t5 = np.cos(phi)
    t6 = t0*t5
    t7 = t3 + t4*t6
    t8 = t2*t5
    t9 = t0*t1
    t10 = -t8 + t4*t9
    t11 = t6 + t3*t4
    t12 = t9 - t2*t4*t5
    t13 = -t12
    t14 = cth*t1
    t15 = cth*t5
    t16 = 1.0/cth
    t17 = t1*t16
    t18 = t16*t5
    t19 = 748.22*np.abs(u) + 74.82
    t20 = cth*cth
    t21 = t19*t20
    t22 = 1821.01*np.abs(w) + 728.4
    t23 = 992.53*np.abs(v) + 69.48
    t24 = t22*t7
    t25 = t10*t23
    t26 = t11*t25 + t13*t24 + t0*t2*t21
    t27 = cth*t0
    t28 = t19*t4
    t29 = t14*t25 + t15*t24 - t27*t28
    t30 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p_ + 62.726*r + 3084.87*v
    t31 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p_ + 10.7745*r + 5522.77*w
    t32 = -t31
    t33 = p_n1*t7 + p_n2*t13 + p_n3*t15
    t34 = p_n1*t10 + p_n2*t11 + p_n3*t14
    t35 = t34*t7 - t10*t33
    t36 = -t30
    t37 = -2642.66*u - 8.5426*p_ + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
    t38 = -t37
    t39 = t10*t38 + t27*t36
    t40 = t27*t31 + t37*t7
    t41 = cth*t2
    t42 = p_n1*t27 + p_n2*t41 - p_n3*t4
    t43 = t4*t42
    t44 = cth*t33
    t45 = cth*t34
    t46 = t44*t6 + t45*t9 - t0*t43
    t47 = cth*t42
    t48 = t2*t47
    t49 = t12*t33
    t50 = -t11
    t51 = t34*t50
    t52 = -t28*t41 + t11*t14*t23 + t13*t15*t22
    t53 = t13*t34 + t33*t50
    t54 = t11*t38 + t36*t41
    t55 = t13*t37 + t31*t41
    t56 = t3*t45 + t44*t8 - t2*t43
    t57 = t0*t47 + t10*t34 + t33*t7
    t58 = t1*t1
    t59 = t5*t5
    t60 = t14*t33
    t61 = t15*t34
    t62 = t14*t32 + t15*t30
    t63 = t15*t37 - t31*t4
    t64 = t14*t38 - t36*t4
    t65 = t47 + t1*t34*t4 + t33*t4*t5
    t66 = t14*t63 + t15*t64 - t4*t62
    t67 = 672.0*np.abs(p_) + 268.8
    t68 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p_ + 386.42*w
    t69 = -7.8033*u - 12.391*p_ + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
    t70 = p_n4*t4
    t71 = p_n5*t5 + p_n6*t17 + t17*t70
    t72 = t1*t71
    t73 = p_n6*t18 + t18*t70 - p_n5*t1
    t74 = t5*t73
    t75 = t72 + t74
    t76 = -t4*t67
    t77 = t15*t71
    t78 = t14*t73
    t79 = t32*t5 - t1*t30
    t80 = t38*t5
    t81 = t1*t37
    t82 = -t69
    t83 = -t68
    t84 = t1*t83
    t85 = 774.44*np.abs(q) + 309.77
    t86 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p_
    t87 = -t86
    t88 = t5*t85 - t1*t87
    t89 = 523.27*np.abs(r) + 105.0
    t90 = t5*t86 - t1*t89
    t91 = cth*p_n4 + t4*t72 + t4*t74
    t92 = t76 + t14*t82 + t15*t83
    t93 = t14*t85 + t15*t87 - t4*t69
    t94 = t14*t86 + t15*t89 - t4*t68
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t21*t0*t0 + t22*t7*t7 + t23*t10*t10
    out[:, 0, 1] = t26
    out[:, 0, 2] = t29
    out[:, 0, 3] = -t35 + t10*t32 + t30*t7
    out[:, 0, 4] = -t46 + t40*t5 - t1*t39
    out[:, 0, 5] = t48 - t49 - t51 + t14*t40 + t15*t39 - t4*(t10*t32 + t30*t7)
    out[:, 1, 0] = t26
    out[:, 1, 1] = t21*t2*t2 + t22*t13*t13 + t23*t11*t11
    out[:, 1, 2] = t52
    out[:, 1, 3] = -t53 + t11*t32 + t13*t30
    out[:, 1, 4] = -t56 + t5*t55 - t1*t54
    out[:, 1, 5] = -t57 - t4*(t11*t32 + t13*t30) + cth*t1*t55 + cth*t5*t54
    out[:, 2, 0] = t29
    out[:, 2, 1] = t52
    out[:, 2, 2] = t19*t4*t4 + t20*t22*t59 + t20*t23*t58
    out[:, 2, 3] = t60 + t62 - t61
    out[:, 2, 4] = t65 + t5*t63 - t1*t64
    out[:, 2, 5] = t66
    out[:, 3, 0] = t35 + t10*t31 + t36*t7
    out[:, 3, 1] = t53 + t11*t31 + t13*t36
    out[:, 3, 2] = t61 - t60 + t14*t31 + t15*t36
    out[:, 3, 3] = t67
    out[:, 3, 4] = -t75 + t5*t69 - t1*t68
    out[:, 3, 5] = t76 + t77 - t78 + t14*t69 + t15*t68
    out[:, 4, 0] = t46 + t27*t79 + t7*t80 - t10*t81
    out[:, 4, 1] = t56 + t13*t80 + t41*t79 - t11*t81
    out[:, 4, 2] = -t65 - t4*t79 + cth*t38*t59 - cth*t37*t58
    out[:, 4, 3] = t75 - t84 + t5*t82
    out[:, 4, 4] = t5*t88 - t1*t90
    out[:, 4, 5] = -t91 - t4*(-t84 + t5*t82) + cth*t1*t88 + cth*t5*t90
    out[:, 5, 0] = t49 + t51 - t48 + t10*t63 + t27*t62 + t64*t7
    out[:, 5, 1] = t57 + t11*t63 + t13*t64 + t41*t62
    out[:, 5, 2] = t66
    out[:, 5, 3] = t78 + t92 - t77
    out[:, 5, 4] = t91 + t5*t93 - t1*t94
    out[:, 5, 5] = t14*t93 + t15*t94 - t4*t92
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

    Cost after CSE: 2972 add/sub, 1468 mul, 3 div, 24 calls.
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
            t18 = t14*t5
            t19 = r*t18
            t20 = t19*t4
            t21 = q*t5
            t22 = r*t1
            t23 = 103.32*q
            t24 = 6.8773*r
            t25 = t23 - t24
            t26 = cth*t0
            t27 = 6.8773*p_ + 2642.66*q
            t28 = -2642.66*r - 103.32*p_
            t29 = t25*t26 + t27*t7 + t28*t9
            t30 = -5522.77*q + 51.29*r
            t31 = 51.29*p_
            t32 = -t23 - t31
            t33 = 103.32*r + 5522.77*p_
            t34 = t26*t30 + t32*t7 + t33*t9
            t35 = -51.29*q + 3084.87*r
            t36 = -3084.87*p_ - 6.8773*q
            t37 = t24 + t31
            t38 = t26*t35 + t36*t7 + t37*t9
            t39 = cth*t2
            t40 = 6.1112*q
            t41 = -t40 + 409.44*r
            t42 = 8.5426*q
            t43 = p_b2 + t42 - 409.44*p_
            t44 = 8.5426*r
            t45 = -p_b3 - t44 + 6.1112*p_
            t46 = t26*t41 + t43*t7 + t45*t9
            t47 = 10.7745*q
            t48 = -p_b2 - t47 + 62.726*r
            t49 = 62.726*p_
            t50 = 7.8033*q
            t51 = -t49 - t50
            t52 = 7.8033*r
            t53 = p_b1 + 10.7745*p_
            t54 = t52 + t53
            t55 = t26*t48 + t51*t7 + t54*t9
            t56 = 386.42*q
            t57 = 5.8488*r
            t58 = p_b3 + t56 - t57
            t59 = 386.42*p_
            t60 = -t59 + 165.54*r
            t61 = 165.54*q
            t62 = -p_b1 - t61 + 5.8488*p_
            t63 = t26*t58 + t60*t9 + t62*t7
            t64 = t10*t28 + t11*t27 + t25*t39
            t65 = t10*t33 + t11*t32 + t30*t39
            t66 = t10*t37 + t11*t36 + t35*t39
            t67 = t10*t45 + t11*t43 + t39*t41
            t68 = t10*t54 + t11*t51 + t39*t48
            t69 = t10*t60 + t11*t62 + t39*t58
            t70 = t12*t28 + t13*t27 - t25*t4
            t71 = t12*t33 + t13*t32 - t30*t4
            t72 = t12*t37 + t13*t36 - t35*t4
            t73 = t12*t45 + t13*t43 - t4*t41
            t74 = t12*t60 + t13*t62 - t4*t58
            t75 = t12*t54 + t13*t51 - t4*t48
            t76 = t5*t5
            t77 = t22*t5
            t78 = t1*t4
            t79 = t14*t78
            t80 = t61*t79
            t81 = t18*t4
            t82 = 165.54*r*t81
            t83 = t5*t5*t5
            t84 = t4*t83
            t85 = t14*t4
            t86 = t22*t76*t85
            t87 = t1*t1
            t88 = p_b2 + t80 + t82 - 8.5426*t77 + 165.54*p_ + 7.8033*t86 + t42*t76 + t82*t87 - t76*t80 - t14*t50*t84
            t89 = t50*t79
            t90 = t1*t1*t1
            t91 = t21*t85*t87
            t92 = -p_b3 - t89 - 7.8033*p_ - 165.54*t91 - t44*t87 - t52*t81 - t76*t89 + 8.5426*q*t1*t5 + 165.54*r*t14*t4*t90 + 7.8033*r*t14*t4*t5*t87
            t93 = t5*t92 - t1*t88
            t94 = t56*t79
            t95 = 386.42*t20
            t96 = t14*t47
            t97 = t59 + t94 + t95 - 10.7745*t86 - 6.1112*t77 + t40*t76 + t84*t96 + t87*t95 - t76*t94
            t98 = r*t87
            t99 = t1*t21
            t100 = t14*t90
            t101 = r*t100*t4
            t102 = t78*t96
            t103 = 10.7745*t20
            t104 = t102 + t103 + t53 - 386.42*t91 - 6.1112*t98 + 6.1112*t99 + 386.42*t101 + t102*t76 - t103*t87
            t105 = t104*t5 - t1*t97
            t106 = 62.726*t17
            t107 = 62.726*r*t81
            t108 = t4*t57
            t109 = t106 + t107 + t49 - 5.8488*t91 + 409.44*t99 + t100*t108 + t106*t76 - t107*t87 - 409.44*r*t87
            t110 = q*t76
            t111 = 5.8488*t17
            t112 = t108*t18
            t113 = t15*t84
            t114 = t111 + t112 - p_b1 - 62.726*t86 - 409.44*t77 + 5.8488*p_ + 409.44*t110 + 62.726*t113 + t112*t87 - t111*t76
            t115 = t109*t5 - t1*t114
            t116 = 11.467*t17
            t117 = 11.467*t20
            t118 = p_b5 + t116 + t117 - 1060.29*t77 - 12.391*t113 + 11.467*p_ + 12.391*t86 + 1060.29*t110 + t117*t87 - t116*t76
            t119 = 12.391*t17
            t120 = -p_b6 - t119 - 1060.29*t98 - 12.391*p_ - 12.391*t20 - 11.467*t91 - t119*t76 + 1060.29*q*t1*t5 + 11.467*r*t14*t4*t90 + 12.391*r*t14*t4*t5*t87
            t121 = t120*t5 - t1*t118
            t122 = 1.4838*t20
            t123 = t122*t87
            t124 = 1.4838*t17
            t125 = t122 + t124 + 1.4838*p_
            t126 = -t123 - t125 - 915.55*t86 - 12.391*t110 + 12.391*r*t1*t5 + 915.55*q*t14*t4*t83 + 1.4838*q*t1*t14*t4*t76
            t127 = 915.55*t17
            t128 = 915.55*t20
            t129 = p_b4 + t127 + t128 - 12.391*t99 - 1.4838*t101 + 1.4838*t91 + 12.391*t98 + 915.55*p_ + t127*t76 - t128*t87
            t130 = t129*t5 - t1*t126
            t131 = t125 - t123 - 1636.89*t101 - 11.467*t99 + 11.467*t98 + 1636.89*t91 + t124*t76
            t132 = 1636.89*t20
            t133 = -p_b4 - t132 - 1636.89*p_ - 1636.89*t17 - 11.467*t110 - 1.4838*t86 - t132*t87 + 11.467*r*t1*t5 + 1.4838*q*t14*t4*t83 + 1636.89*q*t1*t14*t4*t76
            t134 = t131*t5 - t1*t133
            t135 = t12*t92 + t13*t88
            t136 = p_b2*t4 + t104*t12 + t13*t97
            t137 = t109*t12 + t114*t13 - p_b3*t4
            t138 = t118*t13 + t12*t120
            t139 = p_b5*t4 + t12*t129 + t126*t13
            t140 = t12*t131 + t13*t133 - p_b6*t4
            values = [
                t26*t29 + t34*t7 + t38*t9,
                t10*t38 + t11*t34 + t29*t39,
                t12*t38 + t13*t34 - t29*t4,
                t46,
                t5*t63 - t1*t55,
                t12*t63 + t13*t55 - t4*t46,
                t26*t64 + t65*t7 + t66*t9,
                t10*t66 + t11*t65 + t39*t64,
                t12*t66 + t13*t65 - t4*t64,
                t67,
                t5*t69 - t1*t68,
                t12*t69 + t13*t68 - t4*t67,
                t26*t70 + t7*t71 + t72*t9,
                t10*t72 + t11*t71 + t39*t70,
                t12*t72 + t13*t71 - t4*t70,
                t73,
                t5*t74 - t1*t75,
                t12*t74 + t13*t75 - t4*t73,
                p_b3*t9 - p_b2*t7,
                p_b3*t10 - p_b2*t11,
                -p_b2*t13 + cth*p_b3*t1,
                0.0,
                p_b5*t1 + p_b6*t5,
                -p_b5*t13 + cth*p_b6*t1,
                t105*t7 + t115*t9 + t26*t93,
                t10*t115 + t105*t11 + t39*t93,
                t105*t13 + t115*t12 - t4*t93,
                t121,
                t134*t5 - t1*t130,
                t12*t134 + t13*t130 - t121*t4,
                t135*t26 + t136*t7 + t137*t9,
                t10*t137 + t11*t136 + t135*t39,
                t12*t137 + t13*t136 - t135*t4,
                t138,
                t140*t5 - t1*t139,
                t12*t140 + t13*t139 - t138*t4,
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
    t18 = t14*t5
    t19 = r*t18
    t20 = t19*t4
    t21 = q*t5
    t22 = r*t1
    t23 = 103.32*q
    t24 = 6.8773*r
    t25 = t23 - t24
    t26 = cth*t0
    t27 = 6.8773*p_ + 2642.66*q
    t28 = -2642.66*r - 103.32*p_
    t29 = t25*t26 + t27*t7 + t28*t9
    t30 = -5522.77*q + 51.29*r
    t31 = 51.29*p_
    t32 = -t23 - t31
    t33 = 103.32*r + 5522.77*p_
    t34 = t26*t30 + t32*t7 + t33*t9
    t35 = -51.29*q + 3084.87*r
    t36 = -3084.87*p_ - 6.8773*q
    t37 = t24 + t31
    t38 = t26*t35 + t36*t7 + t37*t9
    t39 = cth*t2
    t40 = 6.1112*q
    t41 = -t40 + 409.44*r
    t42 = 8.5426*q
    t43 = p_b2 + t42 - 409.44*p_
    t44 = 8.5426*r
    t45 = -p_b3 - t44 + 6.1112*p_
    t46 = t26*t41 + t43*t7 + t45*t9
    t47 = 10.7745*q
    t48 = -p_b2 - t47 + 62.726*r
    t49 = 62.726*p_
    t50 = 7.8033*q
    t51 = -t49 - t50
    t52 = 7.8033*r
    t53 = p_b1 + 10.7745*p_
    t54 = t52 + t53
    t55 = t26*t48 + t51*t7 + t54*t9
    t56 = 386.42*q
    t57 = 5.8488*r
    t58 = p_b3 + t56 - t57
    t59 = 386.42*p_
    t60 = -t59 + 165.54*r
    t61 = 165.54*q
    t62 = -p_b1 - t61 + 5.8488*p_
    t63 = t26*t58 + t60*t9 + t62*t7
    t64 = t10*t28 + t11*t27 + t25*t39
    t65 = t10*t33 + t11*t32 + t30*t39
    t66 = t10*t37 + t11*t36 + t35*t39
    t67 = t10*t45 + t11*t43 + t39*t41
    t68 = t10*t54 + t11*t51 + t39*t48
    t69 = t10*t60 + t11*t62 + t39*t58
    t70 = t12*t28 + t13*t27 - t25*t4
    t71 = t12*t33 + t13*t32 - t30*t4
    t72 = t12*t37 + t13*t36 - t35*t4
    t73 = t12*t45 + t13*t43 - t4*t41
    t74 = t12*t60 + t13*t62 - t4*t58
    t75 = t12*t54 + t13*t51 - t4*t48
    t76 = t5*t5
    t77 = t22*t5
    t78 = t1*t4
    t79 = t14*t78
    t80 = t61*t79
    t81 = t18*t4
    t82 = 165.54*r*t81
    t83 = t5*t5*t5
    t84 = t4*t83
    t85 = t14*t4
    t86 = t22*t76*t85
    t87 = t1*t1
    t88 = p_b2 + t80 + t82 - 8.5426*t77 + 165.54*p_ + 7.8033*t86 + t42*t76 + t82*t87 - t76*t80 - t14*t50*t84
    t89 = t50*t79
    t90 = t1*t1*t1
    t91 = t21*t85*t87
    t92 = -p_b3 - t89 - 7.8033*p_ - 165.54*t91 - t44*t87 - t52*t81 - t76*t89 + 8.5426*q*t1*t5 + 165.54*r*t14*t4*t90 + 7.8033*r*t14*t4*t5*t87
    t93 = t5*t92 - t1*t88
    t94 = t56*t79
    t95 = 386.42*t20
    t96 = t14*t47
    t97 = t59 + t94 + t95 - 10.7745*t86 - 6.1112*t77 + t40*t76 + t84*t96 + t87*t95 - t76*t94
    t98 = r*t87
    t99 = t1*t21
    t100 = t14*t90
    t101 = r*t100*t4
    t102 = t78*t96
    t103 = 10.7745*t20
    t104 = t102 + t103 + t53 - 386.42*t91 - 6.1112*t98 + 6.1112*t99 + 386.42*t101 + t102*t76 - t103*t87
    t105 = t104*t5 - t1*t97
    t106 = 62.726*t17
    t107 = 62.726*r*t81
    t108 = t4*t57
    t109 = t106 + t107 + t49 - 5.8488*t91 + 409.44*t99 + t100*t108 + t106*t76 - t107*t87 - 409.44*r*t87
    t110 = q*t76
    t111 = 5.8488*t17
    t112 = t108*t18
    t113 = t15*t84
    t114 = t111 + t112 - p_b1 - 62.726*t86 - 409.44*t77 + 5.8488*p_ + 409.44*t110 + 62.726*t113 + t112*t87 - t111*t76
    t115 = t109*t5 - t1*t114
    t116 = 11.467*t17
    t117 = 11.467*t20
    t118 = p_b5 + t116 + t117 - 1060.29*t77 - 12.391*t113 + 11.467*p_ + 12.391*t86 + 1060.29*t110 + t117*t87 - t116*t76
    t119 = 12.391*t17
    t120 = -p_b6 - t119 - 1060.29*t98 - 12.391*p_ - 12.391*t20 - 11.467*t91 - t119*t76 + 1060.29*q*t1*t5 + 11.467*r*t14*t4*t90 + 12.391*r*t14*t4*t5*t87
    t121 = t120*t5 - t1*t118
    t122 = 1.4838*t20
    t123 = t122*t87
    t124 = 1.4838*t17
    t125 = t122 + t124 + 1.4838*p_
    t126 = -t123 - t125 - 915.55*t86 - 12.391*t110 + 12.391*r*t1*t5 + 915.55*q*t14*t4*t83 + 1.4838*q*t1*t14*t4*t76
    t127 = 915.55*t17
    t128 = 915.55*t20
    t129 = p_b4 + t127 + t128 - 12.391*t99 - 1.4838*t101 + 1.4838*t91 + 12.391*t98 + 915.55*p_ + t127*t76 - t128*t87
    t130 = t129*t5 - t1*t126
    t131 = t125 - t123 - 1636.89*t101 - 11.467*t99 + 11.467*t98 + 1636.89*t91 + t124*t76
    t132 = 1636.89*t20
    t133 = -p_b4 - t132 - 1636.89*p_ - 1636.89*t17 - 11.467*t110 - 1.4838*t86 - t132*t87 + 11.467*r*t1*t5 + 1.4838*q*t14*t4*t83 + 1636.89*q*t1*t14*t4*t76
    t134 = t131*t5 - t1*t133
    t135 = t12*t92 + t13*t88
    t136 = p_b2*t4 + t104*t12 + t13*t97
    t137 = t109*t12 + t114*t13 - p_b3*t4
    t138 = t118*t13 + t12*t120
    t139 = p_b5*t4 + t12*t129 + t126*t13
    t140 = t12*t131 + t13*t133 - p_b6*t4
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t26*t29 + t34*t7 + t38*t9
    out[:, 0, 1] = t10*t38 + t11*t34 + t29*t39
    out[:, 0, 2] = t12*t38 + t13*t34 - t29*t4
    out[:, 0, 3] = t46
    out[:, 0, 4] = t5*t63 - t1*t55
    out[:, 0, 5] = t12*t63 + t13*t55 - t4*t46
    out[:, 1, 0] = t26*t64 + t65*t7 + t66*t9
    out[:, 1, 1] = t10*t66 + t11*t65 + t39*t64
    out[:, 1, 2] = t12*t66 + t13*t65 - t4*t64
    out[:, 1, 3] = t67
    out[:, 1, 4] = t5*t69 - t1*t68
    out[:, 1, 5] = t12*t69 + t13*t68 - t4*t67
    out[:, 2, 0] = t26*t70 + t7*t71 + t72*t9
    out[:, 2, 1] = t10*t72 + t11*t71 + t39*t70
    out[:, 2, 2] = t12*t72 + t13*t71 - t4*t70
    out[:, 2, 3] = t73
    out[:, 2, 4] = t5*t74 - t1*t75
    out[:, 2, 5] = t12*t74 + t13*t75 - t4*t73
    out[:, 3, 0] = p_b3*t9 - p_b2*t7
    out[:, 3, 1] = p_b3*t10 - p_b2*t11
    out[:, 3, 2] = -p_b2*t13 + cth*p_b3*t1
    out[:, 3, 4] = p_b5*t1 + p_b6*t5
    out[:, 3, 5] = -p_b5*t13 + cth*p_b6*t1
    out[:, 4, 0] = t105*t7 + t115*t9 + t26*t93
    out[:, 4, 1] = t10*t115 + t105*t11 + t39*t93
    out[:, 4, 2] = t105*t13 + t115*t12 - t4*t93
    out[:, 4, 3] = t121
    out[:, 4, 4] = t134*t5 - t1*t130
    out[:, 4, 5] = t12*t134 + t13*t130 - t121*t4
    out[:, 5, 0] = t135*t26 + t136*t7 + t137*t9
    out[:, 5, 1] = t10*t137 + t11*t136 + t135*t39
    out[:, 5, 2] = t12*t137 + t13*t136 - t135*t4
    out[:, 5, 3] = t138
    out[:, 5, 4] = t140*t5 - t1*t139
    out[:, 5, 5] = t12*t140 + t13*t139 - t138*t4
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

    Cost after CSE: 2939 add/sub, 1436 mul, 3 div, 24 calls.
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
            t15 = t1*t14
            t16 = q*t15
            t17 = t16*t4
            t18 = r*t14
            t19 = t18*t5
            t20 = t19*t4
            t21 = q*t5
            t22 = r*t1
            t23 = -25.645*r + 3.43865*p_ + 4082.715*q
            t24 = -t23
            t25 = cth*t0
            t26 = 51.66*r + 3.43865*q + 4303.82*p_
            t27 = t24*t25 + t26*t9
            t28 = -25.645*q + 51.66*p_ + 2863.765*r
            t29 = -t26
            t30 = t25*t28 + t29*t7
            t31 = -t28
            t32 = t23*t7 + t31*t9
            t33 = cth*t2
            t34 = 3.0556*q
            t35 = t34 - 204.72*r
            t36 = -t35
            t37 = 4.2713*q
            t38 = p_b2 + t37 - 204.72*p_
            t39 = 4.2713*r
            t40 = p_b3 + t39 - 3.0556*p_
            t41 = -t40
            t42 = t25*t36 + t38*t7 + t41*t9
            t43 = 5.38725*q
            t44 = t5*t5
            t45 = 82.77*q
            t46 = t15*t4
            t47 = 82.77*r
            t48 = t14*t4
            t49 = t48*t5
            t50 = t47*t49
            t51 = t5*t5*t5
            t52 = t22*t44*t48
            t53 = t1*t1
            t54 = p_b2 + t43 + t50 - 31.363*r + 82.77*p_ + 3.90165*t52 + t37*t44 + t45*t46 + t50*t53 - 4.2713*r*t1*t5 - 3.90165*q*t14*t4*t51 - 82.77*q*t1*t14*t4*t44
            t55 = -t54
            t56 = 224.573*p_
            t57 = 3.90165*q
            t58 = 193.21*q
            t59 = 193.21*t20
            t60 = t48*t51
            t61 = t56 + t57 + t59 + t34*t44 + t43*t60 + t46*t58 + t53*t59 - 3.0556*r*t1*t5 - 5.38725*r*t1*t14*t4*t44 - 193.21*q*t1*t14*t4*t44
            t62 = -t61
            t63 = 3.90165*r
            t64 = q*t44
            t65 = t22*t5
            t66 = q*t60
            t67 = 2.9244*t17
            t68 = 2.9244*r
            t69 = t49*t68
            t70 = p_b1 + 2.46285*p_
            t71 = t63 + t70 - t67 - t69 - 31.363*t66 - 204.72*t64 + 204.72*t65 + 31.363*t52 + t44*t67 - t53*t69
            t72 = t25*t55 + t62*t7 + t71*t9
            t73 = t1*t21
            t74 = t46*t57
            t75 = t49*t63
            t76 = t4*t1*t1*t1
            t77 = t14*t76
            t78 = t21*t48*t53
            t79 = p_b3 + t58 + t74 + t75 - t68 - 4.2713*t73 + 82.77*t78 + 3.90165*p_ + t39*t53 + t44*t74 - t47*t77 - t53*t75
            t80 = 31.363*t17
            t81 = t56 + t80 - 82.77*r + 204.72*t73 + t44*t80 + t68*t77 - 204.72*r*t53 + 31.363*r*t49 - 31.363*r*t14*t4*t5*t53 - 2.9244*q*t14*t4*t5*t53
            t82 = -t81
            t83 = t18*t76
            t84 = t43*t46
            t85 = t45 + t70 + t84 + 3.0556*t73 + 193.21*t83 + 5.38725*t20 + t44*t84 - 3.0556*r*t53 - 5.38725*r*t14*t4*t5*t53 - 193.21*q*t14*t4*t5*t53
            t86 = -t85
            t87 = t25*t79 + t7*t86 + t82*t9
            t88 = t10*t26 + t24*t33
            t89 = t10*t31 + t11*t23
            t90 = t11*t29 + t28*t33
            t91 = t10*t41 + t11*t38 + t33*t36
            t92 = t10*t71 + t11*t62 + t33*t55
            t93 = t10*t82 + t11*t86 + t33*t79
            t94 = t12*t31 + t13*t23
            t95 = t12*t26 - t24*t4
            t96 = t13*t29 - t28*t4
            t97 = t12*t41 + t13*t38 - t36*t4
            t98 = t12*t71 + t13*t62 - t4*t55
            t99 = t12*t82 + t13*t86 - t4*t79
            t100 = -t38
            t101 = -t35*t4
            t102 = r*t53
            t103 = 6.1955*t17
            t104 = 6.1955*t20
            t105 = p_b6 + t103 + t104 - 530.145*t73 - 5.7335*t83 + 5.7335*t78 + 6.1955*p_ + 530.145*t102 + t103*t44 - t104*t53
            t106 = 5.7335*t20
            t107 = p_b5 + t106 + 5.7335*p_ + 5.7335*t17 + 6.1955*t52 + 530.145*t64 + t106*t53 - 530.145*r*t1*t5 - 6.1955*q*t14*t4*t51 - 5.7335*q*t1*t14*t4*t44
            t108 = -t107
            t109 = -t79
            t110 = t109*t5 - t1*t54
            t111 = t5*t85 - t1*t61
            t112 = -t71
            t113 = t5*t81 - t1*t112
            t114 = -t105
            t115 = t114*t5 - t1*t107
            t116 = p_b4 - 6.1955*t73 - 5.7335*t65 - 0.7419*t66 - 0.7419*t83 + 0.7419*t52 + 0.7419*t78 + 5.7335*t64 + 6.1955*t102 + 1276.22*p_ + 1276.22*t17 + 1276.22*t20 - 360.67*t17*t44 + 360.67*t20*t53
            t117 = t1*t5
            t118 = -t116
            t119 = t101 + t109*t12 + t13*t54
            t120 = t12*t85 + t13*t61 - t100*t4
            t121 = t112*t13 + t12*t81 - t4*t40
            t122 = t107*t13 + t114*t12
            t123 = t118*t13 - t105*t4
            t124 = t116*t12 - t108*t4
            values = [
                t25*t32 + t27*t7 + t30*t9,
                t10*t30 + t11*t27 + t32*t33,
                t12*t30 + t13*t27 - t32*t4,
                t42,
                t5*t87 - t1*t72,
                t12*t87 + t13*t72 - t4*t42,
                t25*t89 + t7*t88 + t9*t90,
                t10*t90 + t11*t88 + t33*t89,
                t12*t90 + t13*t88 - t4*t89,
                t91,
                t5*t93 - t1*t92,
                t12*t93 + t13*t92 - t4*t91,
                t25*t94 + t7*t95 + t9*t96,
                t10*t96 + t11*t95 + t33*t94,
                t12*t96 + t13*t95 - t4*t94,
                t97,
                t5*t99 - t1*t98,
                t12*t99 + t13*t98 - t4*t97,
                t100*t7 + t25*t35 + t40*t9,
                t10*t40 + t100*t11 + t33*t35,
                t101 + t100*t13 + t12*t40,
                0.0,
                t105*t5 - t1*t108,
                t105*t12 + t108*t13,
                t110*t25 + t111*t7 + t113*t9,
                t10*t113 + t11*t111 + t110*t33,
                t111*t13 + t113*t12 - t110*t4,
                t115,
                -t116*t117 - t117*t118,
                -t115*t4 + cth*t116*t44 - cth*t118*t53,
                t119*t25 + t120*t7 + t121*t9,
                t10*t121 + t11*t120 + t119*t33,
                t12*t121 + t120*t13 - t119*t4,
                t122,
                t123*t5 - t1*t124,
                t12*t123 + t124*t13 - t122*t4,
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
    t15 = t1*t14
    t16 = q*t15
    t17 = t16*t4
    t18 = r*t14
    t19 = t18*t5
    t20 = t19*t4
    t21 = q*t5
    t22 = r*t1
    t23 = -25.645*r + 3.43865*p_ + 4082.715*q
    t24 = -t23
    t25 = cth*t0
    t26 = 51.66*r + 3.43865*q + 4303.82*p_
    t27 = t24*t25 + t26*t9
    t28 = -25.645*q + 51.66*p_ + 2863.765*r
    t29 = -t26
    t30 = t25*t28 + t29*t7
    t31 = -t28
    t32 = t23*t7 + t31*t9
    t33 = cth*t2
    t34 = 3.0556*q
    t35 = t34 - 204.72*r
    t36 = -t35
    t37 = 4.2713*q
    t38 = p_b2 + t37 - 204.72*p_
    t39 = 4.2713*r
    t40 = p_b3 + t39 - 3.0556*p_
    t41 = -t40
    t42 = t25*t36 + t38*t7 + t41*t9
    t43 = 5.38725*q
    t44 = t5*t5
    t45 = 82.77*q
    t46 = t15*t4
    t47 = 82.77*r
    t48 = t14*t4
    t49 = t48*t5
    t50 = t47*t49
    t51 = t5*t5*t5
    t52 = t22*t44*t48
    t53 = t1*t1
    t54 = p_b2 + t43 + t50 - 31.363*r + 82.77*p_ + 3.90165*t52 + t37*t44 + t45*t46 + t50*t53 - 4.2713*r*t1*t5 - 3.90165*q*t14*t4*t51 - 82.77*q*t1*t14*t4*t44
    t55 = -t54
    t56 = 224.573*p_
    t57 = 3.90165*q
    t58 = 193.21*q
    t59 = 193.21*t20
    t60 = t48*t51
    t61 = t56 + t57 + t59 + t34*t44 + t43*t60 + t46*t58 + t53*t59 - 3.0556*r*t1*t5 - 5.38725*r*t1*t14*t4*t44 - 193.21*q*t1*t14*t4*t44
    t62 = -t61
    t63 = 3.90165*r
    t64 = q*t44
    t65 = t22*t5
    t66 = q*t60
    t67 = 2.9244*t17
    t68 = 2.9244*r
    t69 = t49*t68
    t70 = p_b1 + 2.46285*p_
    t71 = t63 + t70 - t67 - t69 - 31.363*t66 - 204.72*t64 + 204.72*t65 + 31.363*t52 + t44*t67 - t53*t69
    t72 = t25*t55 + t62*t7 + t71*t9
    t73 = t1*t21
    t74 = t46*t57
    t75 = t49*t63
    t76 = t4*t1*t1*t1
    t77 = t14*t76
    t78 = t21*t48*t53
    t79 = p_b3 + t58 + t74 + t75 - t68 - 4.2713*t73 + 82.77*t78 + 3.90165*p_ + t39*t53 + t44*t74 - t47*t77 - t53*t75
    t80 = 31.363*t17
    t81 = t56 + t80 - 82.77*r + 204.72*t73 + t44*t80 + t68*t77 - 204.72*r*t53 + 31.363*r*t49 - 31.363*r*t14*t4*t5*t53 - 2.9244*q*t14*t4*t5*t53
    t82 = -t81
    t83 = t18*t76
    t84 = t43*t46
    t85 = t45 + t70 + t84 + 3.0556*t73 + 193.21*t83 + 5.38725*t20 + t44*t84 - 3.0556*r*t53 - 5.38725*r*t14*t4*t5*t53 - 193.21*q*t14*t4*t5*t53
    t86 = -t85
    t87 = t25*t79 + t7*t86 + t82*t9
    t88 = t10*t26 + t24*t33
    t89 = t10*t31 + t11*t23
    t90 = t11*t29 + t28*t33
    t91 = t10*t41 + t11*t38 + t33*t36
    t92 = t10*t71 + t11*t62 + t33*t55
    t93 = t10*t82 + t11*t86 + t33*t79
    t94 = t12*t31 + t13*t23
    t95 = t12*t26 - t24*t4
    t96 = t13*t29 - t28*t4
    t97 = t12*t41 + t13*t38 - t36*t4
    t98 = t12*t71 + t13*t62 - t4*t55
    t99 = t12*t82 + t13*t86 - t4*t79
    t100 = -t38
    t101 = -t35*t4
    t102 = r*t53
    t103 = 6.1955*t17
    t104 = 6.1955*t20
    t105 = p_b6 + t103 + t104 - 530.145*t73 - 5.7335*t83 + 5.7335*t78 + 6.1955*p_ + 530.145*t102 + t103*t44 - t104*t53
    t106 = 5.7335*t20
    t107 = p_b5 + t106 + 5.7335*p_ + 5.7335*t17 + 6.1955*t52 + 530.145*t64 + t106*t53 - 530.145*r*t1*t5 - 6.1955*q*t14*t4*t51 - 5.7335*q*t1*t14*t4*t44
    t108 = -t107
    t109 = -t79
    t110 = t109*t5 - t1*t54
    t111 = t5*t85 - t1*t61
    t112 = -t71
    t113 = t5*t81 - t1*t112
    t114 = -t105
    t115 = t114*t5 - t1*t107
    t116 = p_b4 - 6.1955*t73 - 5.7335*t65 - 0.7419*t66 - 0.7419*t83 + 0.7419*t52 + 0.7419*t78 + 5.7335*t64 + 6.1955*t102 + 1276.22*p_ + 1276.22*t17 + 1276.22*t20 - 360.67*t17*t44 + 360.67*t20*t53
    t117 = t1*t5
    t118 = -t116
    t119 = t101 + t109*t12 + t13*t54
    t120 = t12*t85 + t13*t61 - t100*t4
    t121 = t112*t13 + t12*t81 - t4*t40
    t122 = t107*t13 + t114*t12
    t123 = t118*t13 - t105*t4
    t124 = t116*t12 - t108*t4
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t25*t32 + t27*t7 + t30*t9
    out[:, 0, 1] = t10*t30 + t11*t27 + t32*t33
    out[:, 0, 2] = t12*t30 + t13*t27 - t32*t4
    out[:, 0, 3] = t42
    out[:, 0, 4] = t5*t87 - t1*t72
    out[:, 0, 5] = t12*t87 + t13*t72 - t4*t42
    out[:, 1, 0] = t25*t89 + t7*t88 + t9*t90
    out[:, 1, 1] = t10*t90 + t11*t88 + t33*t89
    out[:, 1, 2] = t12*t90 + t13*t88 - t4*t89
    out[:, 1, 3] = t91
    out[:, 1, 4] = t5*t93 - t1*t92
    out[:, 1, 5] = t12*t93 + t13*t92 - t4*t91
    out[:, 2, 0] = t25*t94 + t7*t95 + t9*t96
    out[:, 2, 1] = t10*t96 + t11*t95 + t33*t94
    out[:, 2, 2] = t12*t96 + t13*t95 - t4*t94
    out[:, 2, 3] = t97
    out[:, 2, 4] = t5*t99 - t1*t98
    out[:, 2, 5] = t12*t99 + t13*t98 - t4*t97
    out[:, 3, 0] = t100*t7 + t25*t35 + t40*t9
    out[:, 3, 1] = t10*t40 + t100*t11 + t33*t35
    out[:, 3, 2] = t101 + t100*t13 + t12*t40
    out[:, 3, 4] = t105*t5 - t1*t108
    out[:, 3, 5] = t105*t12 + t108*t13
    out[:, 4, 0] = t110*t25 + t111*t7 + t113*t9
    out[:, 4, 1] = t10*t113 + t11*t111 + t110*t33
    out[:, 4, 2] = t111*t13 + t113*t12 - t110*t4
    out[:, 4, 3] = t115
    out[:, 4, 4] = -t116*t117 - t117*t118
    out[:, 4, 5] = -t115*t4 + cth*t116*t44 - cth*t118*t53
    out[:, 5, 0] = t119*t25 + t120*t7 + t121*t9
    out[:, 5, 1] = t10*t121 + t11*t120 + t119*t33
    out[:, 5, 2] = t12*t121 + t120*t13 - t119*t4
    out[:, 5, 3] = t122
    out[:, 5, 4] = t123*t5 - t1*t124
    out[:, 5, 5] = t12*t123 + t124*t13 - t122*t4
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

    Cost after CSE: 2767 add/sub, 1148 mul, 2 div, 30 calls.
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
            t14 = 748.22*abs(u) + 74.82
            t15 = cth*cth
            t16 = t14*t15
            t17 = 1821.01*abs(w) + 728.4
            t18 = 992.53*abs(v) + 69.48
            t19 = t17*t7
            t20 = t18*t9
            t21 = t10*t20 + t11*t19 + t0*t16*t2
            t22 = cth*t14*t4
            t23 = t12*t20 + t13*t19 - t0*t22
            t24 = -t2*t22 + t10*t12*t18 + t11*t13*t17
            t25 = t4*t4
            t26 = t1*t1
            t27 = t15*t26
            t28 = t5*t5
            t29 = t15*t28
            t30 = 672.0*abs(p_) + 268.8
            t31 = -t30*t4
            t32 = 774.44*abs(q) + 309.77
            t33 = 523.27*abs(r) + 105.0
            t34 = t12*t5
            t35 = t32*t34 - t33*t34
            values = [
                t16*t0*t0 + t17*t7*t7 + t18*t9*t9,
                t21,
                t23,
                0.0,
                0.0,
                0.0,
                t21,
                t16*t2*t2 + t17*t11*t11 + t18*t10*t10,
                t24,
                0.0,
                0.0,
                0.0,
                t23,
                t24,
                t14*t25 + t17*t29 + t18*t27,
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
                t26*t33 + t28*t32,
                t35,
                0.0,
                0.0,
                0.0,
                t31,
                t35,
                t25*t30 + t27*t32 + t29*t33,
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
    t14 = 748.22*np.abs(u) + 74.82
    t15 = cth*cth
    t16 = t14*t15
    t17 = 1821.01*np.abs(w) + 728.4
    t18 = 992.53*np.abs(v) + 69.48
    t19 = t17*t7
    t20 = t18*t9
    t21 = t10*t20 + t11*t19 + t0*t16*t2
    t22 = cth*t14*t4
    t23 = t12*t20 + t13*t19 - t0*t22
    t24 = -t2*t22 + t10*t12*t18 + t11*t13*t17
    t25 = t4*t4
    t26 = t1*t1
    t27 = t15*t26
    t28 = t5*t5
    t29 = t15*t28
    t30 = 672.0*np.abs(p_) + 268.8
    t31 = -t30*t4
    t32 = 774.44*np.abs(q) + 309.77
    t33 = 523.27*np.abs(r) + 105.0
    t34 = t12*t5
    t35 = t32*t34 - t33*t34
    out = np.zeros((n, 6, 6))
    out[:, 0, 0] = t16*t0*t0 + t17*t7*t7 + t18*t9*t9
    out[:, 0, 1] = t21
    out[:, 0, 2] = t23
    out[:, 1, 0] = t21
    out[:, 1, 1] = t16*t2*t2 + t17*t11*t11 + t18*t10*t10
    out[:, 1, 2] = t24
    out[:, 2, 0] = t23
    out[:, 2, 1] = t24
    out[:, 2, 2] = t14*t25 + t17*t29 + t18*t27
    out[:, 3, 3] = t30
    out[:, 3, 5] = t31
    out[:, 4, 4] = t26*t33 + t28*t32
    out[:, 4, 5] = t35
    out[:, 5, 3] = t31
    out[:, 5, 4] = t35
    out[:, 5, 5] = t25*t30 + t27*t32 + t29*t33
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

    Cost after CSE: 523 add/sub, 267 mul, 0 div, 2 calls.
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
                263.51*z + 0.5*p*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 5561.478*math.cos(phi)*math.cos(theta),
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
    out[:] = 263.51*z + 0.5*p*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 5561.478*np.cos(phi)*np.cos(theta)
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

    Cost after CSE: 2748 add/sub, 1099 mul, 2 div, 20 calls.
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
                263.51*z + 0.5*p_*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 5561.478*cth*math.cos(phi),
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
    out[:] = 263.51*z + 0.5*p_*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 5561.478*cth*np.cos(phi)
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

    Cost after CSE: 566 add/sub, 320 mul, 1 div, 12 calls.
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
            t14 = 5561.478*t5
            values = [
                t0*t1 + v*(t5*t8 - t3*t6) + w*(t4 + t5*t7),
                t1*t3 + v*(t7 + t4*t5) + w*(-t8 + t3*t5*t6),
                t10*w + t9*v - t5*u,
                p + t12*t5 + t13*t5,
                q*t6 - r*t2,
                t12 + t13,
                tau1 + 263.51*t5 + p_b2*r - p_b3*q - u*(748.22*abs(u) + 74.82),
                tau2 - 263.51*t9 + p*p_b3 - p_b1*r - v*(992.53*abs(v) + 69.48),
                tau3 - 263.51*t10 + p_b1*q - p*p_b2 - w*(1821.01*abs(w) + 728.4),
                tau4 - 5561.478*t9 + p_b2*w + p_b5*r - p*(672.0*abs(p) + 268.8) - p_b3*v - p_b6*q,
                tau5 + p*p_b6 + p_b3*u - p_b1*w - p_b4*r - q*(774.44*abs(q) + 309.77) - t14*t2*t2 - t14*t6*t6,
                tau6 + p_b1*v + p_b4*q - p*p_b5 - p_b2*u - r*(523.27*abs(r) + 105.0),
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
    t14 = 5561.478*t5
    out = np.zeros((n, 12))
    out[:, 0] = t0*t1 + v*(t5*t8 - t3*t6) + w*(t4 + t5*t7)
    out[:, 1] = t1*t3 + v*(t7 + t4*t5) + w*(-t8 + t3*t5*t6)
    out[:, 2] = t10*w + t9*v - t5*u
    out[:, 3] = p + t12*t5 + t13*t5
    out[:, 4] = q*t6 - r*t2
    out[:, 5] = t12 + t13
    out[:, 6] = tau1 + 263.51*t5 + p_b2*r - p_b3*q - u*(748.22*np.abs(u) + 74.82)
    out[:, 7] = tau2 - 263.51*t9 + p*p_b3 - p_b1*r - v*(992.53*np.abs(v) + 69.48)
    out[:, 8] = tau3 - 263.51*t10 + p_b1*q - p*p_b2 - w*(1821.01*np.abs(w) + 728.4)
    out[:, 9] = tau4 - 5561.478*t9 + p_b2*w + p_b5*r - p*(672.0*np.abs(p) + 268.8) - p_b3*v - p_b6*q
    out[:, 10] = tau5 + p*p_b6 + p_b3*u - p_b1*w - p_b4*r - q*(774.44*np.abs(q) + 309.77) - t14*t2*t2 - t14*t6*t6
    out[:, 11] = tau6 + p_b1*v + p_b4*q - p*p_b5 - p_b2*u - r*(523.27*np.abs(r) + 105.0)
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

    Cost after CSE: 2983 add/sub, 1440 mul, 4 div, 30 calls.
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
            theta_dot = q*t6 - r*t2
            psi_dot = t19 + t21
            t22 = 748.22*abs(u) + 74.82
            t23 = cth*cth
            t24 = t22*t23
            t25 = 1821.01*abs(w) + 728.4
            t26 = 992.53*abs(v) + 69.48
            t27 = cth*t0
            t28 = t22*t5
            t29 = t25*t8
            t30 = t11*t26
            t31 = t15*t30 + t16*t29 - t27*t28
            t32 = t12*t30 + t14*t29 + t0*t24*t3
            t33 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p_ + 62.726*r + 3084.87*v
            t34 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p_ + 10.7745*r + 5522.77*w
            t35 = -t34
            t36 = -t11
            t37 = cth*p_n3
            t38 = p_n1*t8 + p_n2*t14 + t37*t6
            t39 = t2*t37
            t40 = t39 + p_n1*t11 + p_n2*t12
            t41 = t36*t38 + t40*t8
            t42 = -t33
            t43 = -2642.66*u - 8.5426*p_ + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
            t44 = -t43
            t45 = t11*t44 + t27*t42
            t46 = t27*t34 + t43*t8
            t47 = p_n3*t5
            t48 = cth*t3
            t49 = -t47 + p_n1*t27 + p_n2*t48
            t50 = t49*t5
            t51 = cth*t38
            t52 = cth*t40
            t53 = t10*t52 + t51*t7 - t0*t50
            t54 = cth*t49
            t55 = t3*t54
            t56 = t13*t38
            t57 = -t12
            t58 = t40*t57
            t59 = -t28*t48 + t12*t15*t26 + t14*t16*t25
            t60 = t14*t40 + t38*t57
            t61 = t12*t44 + t42*t48
            t62 = t14*t43 + t34*t48
            t63 = t4*t52 + t51*t9 - t3*t50
            t64 = t0*t54 + t11*t40 + t38*t8
            t65 = t5*t5
            t66 = t2*t2
            t67 = t6*t6
            t68 = t15*t38
            t69 = t16*t40
            t70 = t15*t35 + t16*t33
            t71 = t16*t43 - t34*t5
            t72 = t15*t44 - t42*t5
            t73 = t15*t71 + t16*t72 - t5*t70
            t74 = t5*t6
            t75 = t2*t5
            t76 = t54 + t38*t74 + t40*t75
            t77 = 672.0*abs(p_) + 268.8
            t78 = p_n4*t5
            t79 = p_n6*t20 + t20*t78 - p_n5*t2
            t80 = p_n5*t6 + p_n6*t18 + t18*t78
            t81 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p_ + 386.42*w
            t82 = -7.8033*u - 12.391*p_ + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
            t83 = t2*t80
            t84 = t6*t79
            t85 = t83 + t84
            t86 = -t5*t77
            t87 = t16*t80
            t88 = t15*t79
            t89 = cth*p_n1
            t90 = cth*p_n2
            t91 = 1.0/t23
            t92 = p_n6*t91
            t93 = p_n4*(t65*t91 + 1.0)
            t94 = 774.44*abs(q) + 309.77
            t95 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p_
            t96 = -t95
            t97 = t6*t94 - t2*t96
            t98 = 523.27*abs(r) + 105.0
            t99 = t6*t95 - t2*t98
            t100 = -t82
            t101 = -t81
            t102 = t101*t2
            t103 = cth*p_n4 + t5*t83 + t5*t84
            t104 = t35*t6 - t2*t33
            t105 = t44*t6
            t106 = t2*t43
            t107 = t86 + t100*t15 + t101*t16
            t108 = t15*t94 + t16*t96 - t5*t82
            t109 = t15*t95 + t16*t98 - t5*t81
            values = [
                x_dot,
                y_dot,
                z_dot,
                phi_dot,
                theta_dot,
                psi_dot,
                t11*tau2 + t8*tau3 - phi_dot*(-t41 + t11*t35 + t33*t8) - psi_dot*(t55 - t56 - t58 + t15*t46 + t16*t45 - t5*(t11*t35 + t33*t8)) - t31*z_dot - t32*y_dot - theta_dot*(-t53 + t46*t6 - t2*t45) - x_dot*(t24*t0*t0 + t25*t8*t8 + t26*t11*t11) + cth*t0*tau1,
                t12*tau2 + t14*tau3 - phi_dot*(-t60 + t12*t35 + t14*t33) - psi_dot*(-t64 - t5*(t12*t35 + t14*t33) + cth*t2*t62 + cth*t6*t61) - t32*x_dot - t59*z_dot - theta_dot*(-t63 + t6*t62 - t2*t61) - y_dot*(t24*t3*t3 + t25*t14*t14 + t26*t12*t12) + cth*t3*tau1,
                -phi_dot*(t68 + t70 - t69) - psi_dot*t73 - t31*x_dot - t5*tau1 - t59*y_dot - theta_dot*(t76 + t6*t71 - t2*t72) - z_dot*(t22*t65 + t23*t25*t67 + t23*t26*t66) + cth*t2*tau2 + cth*t6*tau3 - 263.51,
                tau4 - 5561.478*t15 + r*t80 - phi_dot*t77 - psi_dot*(t86 + t87 - t88 + t15*t82 + t16*t81) - q*t79 - t38*v - theta_dot*(-t85 + t6*t82 - t2*t81) - w*(-t39 + p_n1*t36 + p_n2*t57) - x_dot*(t41 + t11*t34 + t42*t8) - y_dot*(t60 + t12*t34 + t14*t42) - z_dot*(t69 - t68 + t15*t34 + t16*t42),
                -5561.478*t74 + t6*tau5 - phi_dot*(t85 - t102 + t100*t6) - psi_dot*(-t103 - t5*(-t102 + t100*t6) + cth*t2*t97 + cth*t6*t99) - q*(t2*t93 + t75*t92) - r*(t6*t93 + t74*t92) - t2*tau6 - theta_dot*(t6*t97 - t2*t99) - u*(-t37 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t89 + t4*t90 - t2*t47) - w*(t7*t89 + t9*t90 - t47*t6) - x_dot*(t53 + t104*t27 + t105*t8 - t106*t11) - y_dot*(t63 + t104*t48 + t105*t14 - t106*t12) - z_dot*(-t76 - t104*t5 + cth*t44*t67 - cth*t43*t66),
                -phi_dot*(t107 + t88 - t87) - psi_dot*(t108*t15 + t109*t16 - t107*t5) - t5*tau4 - t73*z_dot - theta_dot*(t103 + t108*t6 - t109*t2) - u*(-p_n1*t48 + cth*p_n2*t0) - v*(p_n1*t57 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t56 + t58 - t55 + t11*t71 + t27*t70 + t72*t8) - y_dot*(t64 + t12*t71 + t14*t72 + t48*t70) + cth*t2*tau5 + cth*t6*tau6,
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
    theta_dot = q*t6 - r*t2
    psi_dot = t19 + t21
    t22 = 748.22*np.abs(u) + 74.82
    t23 = cth*cth
    t24 = t22*t23
    t25 = 1821.01*np.abs(w) + 728.4
    t26 = 992.53*np.abs(v) + 69.48
    t27 = cth*t0
    t28 = t22*t5
    t29 = t25*t8
    t30 = t11*t26
    t31 = t15*t30 + t16*t29 - t27*t28
    t32 = t12*t30 + t14*t29 + t0*t24*t3
    t33 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p_ + 62.726*r + 3084.87*v
    t34 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p_ + 10.7745*r + 5522.77*w
    t35 = -t34
    t36 = -t11
    t37 = cth*p_n3
    t38 = p_n1*t8 + p_n2*t14 + t37*t6
    t39 = t2*t37
    t40 = t39 + p_n1*t11 + p_n2*t12
    t41 = t36*t38 + t40*t8
    t42 = -t33
    t43 = -2642.66*u - 8.5426*p_ + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
    t44 = -t43
    t45 = t11*t44 + t27*t42
    t46 = t27*t34 + t43*t8
    t47 = p_n3*t5
    t48 = cth*t3
    t49 = -t47 + p_n1*t27 + p_n2*t48
    t50 = t49*t5
    t51 = cth*t38
    t52 = cth*t40
    t53 = t10*t52 + t51*t7 - t0*t50
    t54 = cth*t49
    t55 = t3*t54
    t56 = t13*t38
    t57 = -t12
    t58 = t40*t57
    t59 = -t28*t48 + t12*t15*t26 + t14*t16*t25
    t60 = t14*t40 + t38*t57
    t61 = t12*t44 + t42*t48
    t62 = t14*t43 + t34*t48
    t63 = t4*t52 + t51*t9 - t3*t50
    t64 = t0*t54 + t11*t40 + t38*t8
    t65 = t5*t5
    t66 = t2*t2
    t67 = t6*t6
    t68 = t15*t38
    t69 = t16*t40
    t70 = t15*t35 + t16*t33
    t71 = t16*t43 - t34*t5
    t72 = t15*t44 - t42*t5
    t73 = t15*t71 + t16*t72 - t5*t70
    t74 = t5*t6
    t75 = t2*t5
    t76 = t54 + t38*t74 + t40*t75
    t77 = 672.0*np.abs(p_) + 268.8
    t78 = p_n4*t5
    t79 = p_n6*t20 + t20*t78 - p_n5*t2
    t80 = p_n5*t6 + p_n6*t18 + t18*t78
    t81 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p_ + 386.42*w
    t82 = -7.8033*u - 12.391*p_ + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
    t83 = t2*t80
    t84 = t6*t79
    t85 = t83 + t84
    t86 = -t5*t77
    t87 = t16*t80
    t88 = t15*t79
    t89 = cth*p_n1
    t90 = cth*p_n2
    t91 = 1.0/t23
    t92 = p_n6*t91
    t93 = p_n4*(t65*t91 + 1.0)
    t94 = 774.44*np.abs(q) + 309.77
    t95 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p_
    t96 = -t95
    t97 = t6*t94 - t2*t96
    t98 = 523.27*np.abs(r) + 105.0
    t99 = t6*t95 - t2*t98
    t100 = -t82
    t101 = -t81
    t102 = t101*t2
    t103 = cth*p_n4 + t5*t83 + t5*t84
    t104 = t35*t6 - t2*t33
    t105 = t44*t6
    t106 = t2*t43
    t107 = t86 + t100*t15 + t101*t16
    t108 = t15*t94 + t16*t96 - t5*t82
    t109 = t15*t95 + t16*t98 - t5*t81
    out = np.zeros((n, 12))
    out[:, 0] = x_dot
    out[:, 1] = y_dot
    out[:, 2] = z_dot
    out[:, 3] = phi_dot
    out[:, 4] = theta_dot
    out[:, 5] = psi_dot
    out[:, 6] = t11*tau2 + t8*tau3 - phi_dot*(-t41 + t11*t35 + t33*t8) - psi_dot*(t55 - t56 - t58 + t15*t46 + t16*t45 - t5*(t11*t35 + t33*t8)) - t31*z_dot - t32*y_dot - theta_dot*(-t53 + t46*t6 - t2*t45) - x_dot*(t24*t0*t0 + t25*t8*t8 + t26*t11*t11) + cth*t0*tau1
    out[:, 7] = t12*tau2 + t14*tau3 - phi_dot*(-t60 + t12*t35 + t14*t33) - psi_dot*(-t64 - t5*(t12*t35 + t14*t33) + cth*t2*t62 + cth*t6*t61) - t32*x_dot - t59*z_dot - theta_dot*(-t63 + t6*t62 - t2*t61) - y_dot*(t24*t3*t3 + t25*t14*t14 + t26*t12*t12) + cth*t3*tau1
    out[:, 8] = -phi_dot*(t68 + t70 - t69) - psi_dot*t73 - t31*x_dot - t5*tau1 - t59*y_dot - theta_dot*(t76 + t6*t71 - t2*t72) - z_dot*(t22*t65 + t23*t25*t67 + t23*t26*t66) + cth*t2*tau2 + cth*t6*tau3 - 263.51
    out[:, 9] = tau4 - 5561.478*t15 + r*t80 - phi_dot*t77 - psi_dot*(t86 + t87 - t88 + t15*t82 + t16*t81) - q*t79 - t38*v - theta_dot*(-t85 + t6*t82 - t2*t81) - w*(-t39 + p_n1*t36 + p_n2*t57) - x_dot*(t41 + t11*t34 + t42*t8) - y_dot*(t60 + t12*t34 + t14*t42) - z_dot*(t69 - t68 + t15*t34 + t16*t42)
    out[:, 10] = -5561.478*t74 + t6*tau5 - phi_dot*(t85 - t102 + t100*t6) - psi_dot*(-t103 - t5*(-t102 + t100*t6) + cth*t2*t97 + cth*t6*t99) - q*(t2*t93 + t75*t92) - r*(t6*t93 + t74*t92) - t2*tau6 - theta_dot*(t6*t97 - t2*t99) - u*(-t37 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t89 + t4*t90 - t2*t47) - w*(t7*t89 + t9*t90 - t47*t6) - x_dot*(t53 + t104*t27 + t105*t8 - t106*t11) - y_dot*(t63 + t104*t48 + t105*t14 - t106*t12) - z_dot*(-t76 - t104*t5 + cth*t44*t67 - cth*t43*t66)
    out[:, 11] = -phi_dot*(t107 + t88 - t87) - psi_dot*(t108*t15 + t109*t16 - t107*t5) - t5*tau4 - t73*z_dot - theta_dot*(t103 + t108*t6 - t109*t2) - u*(-p_n1*t48 + cth*p_n2*t0) - v*(p_n1*t57 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t56 + t58 - t55 + t11*t71 + t27*t70 + t72*t8) - y_dot*(t64 + t12*t71 + t14*t72 + t48*t70) + cth*t2*tau5 + cth*t6*tau6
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

    Cost after CSE: 315 add/sub, 343 mul, 1 div, 15 calls.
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
            p_m1 = -7.8033*r - 6.8773*v - 165.54*q - 103.32*w + 8.5426*p + 2642.66*u
            p_m2 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
            p_m3 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
            p_m4 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
            p_m5 = -386.42*w - 11.467*p - 165.54*u - 5.8488*v + 1.4838*r + 1636.89*q
            p_m6 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
            w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
            w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
            w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51
            w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 5561.478*cth*t7
            w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478*t2*t9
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
                tau_fb1 - 7.8033*nu_r_dot6 - 6.8773*nu_r_dot2 - 165.54*nu_r_dot5 - 103.32*nu_r_dot3 + 8.5426*nu_r_dot4 + 2642.66*nu_r_dot1 + nu_r1*(748.22*abs(u) + 74.82) + nu_r5*p_m3 - Kd_11*t30 - Kd_12*t31 - Kd_13*t32 - Kd_14*t33 - Kd_15*t34 - Kd_16*t35 - nu_r6*p_m2,
                tau_fb2 - 6.8773*nu_r_dot1 - 5.8488*nu_r_dot5 + 51.29*nu_r_dot3 + 409.44*nu_r_dot4 + 62.726*nu_r_dot6 + 3084.87*nu_r_dot2 + nu_r2*(992.53*abs(v) + 69.48) + nu_r6*p_m1 - Kd_21*t30 - Kd_22*t31 - Kd_23*t32 - Kd_24*t33 - Kd_25*t34 - Kd_26*t35 - nu_r4*p_m3,
                tau_fb3 - 386.42*nu_r_dot5 - 103.32*nu_r_dot1 + 51.29*nu_r_dot2 + 6.1112*nu_r_dot4 + 10.7745*nu_r_dot6 + 5522.77*nu_r_dot3 + nu_r3*(1821.01*abs(w) + 728.4) + nu_r4*p_m2 - Kd_31*t30 - Kd_32*t31 - Kd_33*t32 - Kd_34*t33 - Kd_35*t34 - Kd_36*t35 - nu_r5*p_m1,
                w_fb4 - 12.391*nu_r_dot6 - 11.467*nu_r_dot5 + 6.1112*nu_r_dot3 + 409.44*nu_r_dot2 + 8.5426*nu_r_dot1 + 1060.29*nu_r_dot4 + nu_r2*p_m3 + nu_r4*(672.0*abs(p) + 268.8) + nu_r5*p_m6 - Kd_41*t30 - Kd_42*t31 - Kd_43*t32 - Kd_44*t33 - Kd_45*t34 - Kd_46*t35 - nu_r3*p_m2 - nu_r6*p_m5,
                tau_fb5 - 386.42*nu_r_dot3 - 11.467*nu_r_dot4 - 165.54*nu_r_dot1 - 5.8488*nu_r_dot2 + 1.4838*nu_r_dot6 + 1636.89*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(774.44*abs(q) + 309.77) + nu_r6*p_m4 - Kd_51*t30 - Kd_52*t31 - Kd_53*t32 - Kd_54*t33 - Kd_55*t34 - Kd_56*t35 - nu_r1*p_m3 - nu_r4*p_m6,
                tau_fb6 - 7.8033*nu_r_dot1 - 12.391*nu_r_dot4 + 1.4838*nu_r_dot5 + 915.55*nu_r_dot6 + 10.7745*nu_r_dot3 + 62.726*nu_r_dot2 + nu_r1*p_m2 + nu_r4*p_m5 + nu_r6*(523.27*abs(r) + 105.0) - Kd_61*t30 - Kd_62*t31 - Kd_63*t32 - Kd_64*t33 - Kd_65*t34 - Kd_66*t35 - nu_r2*p_m1 - nu_r5*p_m4,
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
    p_m1 = -7.8033*r - 6.8773*v - 165.54*q - 103.32*w + 8.5426*p + 2642.66*u
    p_m2 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
    p_m3 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
    p_m4 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
    p_m5 = -386.42*w - 11.467*p - 165.54*u - 5.8488*v + 1.4838*r + 1636.89*q
    p_m6 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51
    w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 5561.478*cth*t7
    w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478*t2*t9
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
    out[:, 0] = tau_fb1 - 7.8033*nu_r_dot6 - 6.8773*nu_r_dot2 - 165.54*nu_r_dot5 - 103.32*nu_r_dot3 + 8.5426*nu_r_dot4 + 2642.66*nu_r_dot1 + nu_r1*(748.22*np.abs(u) + 74.82) + nu_r5*p_m3 - Kd_11*t30 - Kd_12*t31 - Kd_13*t32 - Kd_14*t33 - Kd_15*t34 - Kd_16*t35 - nu_r6*p_m2
    out[:, 1] = tau_fb2 - 6.8773*nu_r_dot1 - 5.8488*nu_r_dot5 + 51.29*nu_r_dot3 + 409.44*nu_r_dot4 + 62.726*nu_r_dot6 + 3084.87*nu_r_dot2 + nu_r2*(992.53*np.abs(v) + 69.48) + nu_r6*p_m1 - Kd_21*t30 - Kd_22*t31 - Kd_23*t32 - Kd_24*t33 - Kd_25*t34 - Kd_26*t35 - nu_r4*p_m3
    out[:, 2] = tau_fb3 - 386.42*nu_r_dot5 - 103.32*nu_r_dot1 + 51.29*nu_r_dot2 + 6.1112*nu_r_dot4 + 10.7745*nu_r_dot6 + 5522.77*nu_r_dot3 + nu_r3*(1821.01*np.abs(w) + 728.4) + nu_r4*p_m2 - Kd_31*t30 - Kd_32*t31 - Kd_33*t32 - Kd_34*t33 - Kd_35*t34 - Kd_36*t35 - nu_r5*p_m1
    out[:, 3] = w_fb4 - 12.391*nu_r_dot6 - 11.467*nu_r_dot5 + 6.1112*nu_r_dot3 + 409.44*nu_r_dot2 + 8.5426*nu_r_dot1 + 1060.29*nu_r_dot4 + nu_r2*p_m3 + nu_r4*(672.0*np.abs(p) + 268.8) + nu_r5*p_m6 - Kd_41*t30 - Kd_42*t31 - Kd_43*t32 - Kd_44*t33 - Kd_45*t34 - Kd_46*t35 - nu_r3*p_m2 - nu_r6*p_m5
    out[:, 4] = tau_fb5 - 386.42*nu_r_dot3 - 11.467*nu_r_dot4 - 165.54*nu_r_dot1 - 5.8488*nu_r_dot2 + 1.4838*nu_r_dot6 + 1636.89*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(774.44*np.abs(q) + 309.77) + nu_r6*p_m4 - Kd_51*t30 - Kd_52*t31 - Kd_53*t32 - Kd_54*t33 - Kd_55*t34 - Kd_56*t35 - nu_r1*p_m3 - nu_r4*p_m6
    out[:, 5] = tau_fb6 - 7.8033*nu_r_dot1 - 12.391*nu_r_dot4 + 1.4838*nu_r_dot5 + 915.55*nu_r_dot6 + 10.7745*nu_r_dot3 + 62.726*nu_r_dot2 + nu_r1*p_m2 + nu_r4*p_m5 + nu_r6*(523.27*np.abs(r) + 105.0) - Kd_61*t30 - Kd_62*t31 - Kd_63*t32 - Kd_64*t33 - Kd_65*t34 - Kd_66*t35 - nu_r2*p_m1 - nu_r5*p_m4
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

    Cost after CSE: 315 add/sub, 342 mul, 1 div, 15 calls.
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
            t31 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
            t32 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
            t33 = -t32
            t34 = -t19 - v_ref1
            t35 = -t20 - v_ref2
            t36 = -t21 - v_ref3
            t37 = phi_dot - v_ref4
            t38 = theta_dot - v_ref5
            t39 = t18 - v_ref6
            t40 = -Kd_11*t34 - Kd_12*t35 - Kd_13*t36 - Kd_14*t37 - Kd_15*t38 - Kd_16*t39 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
            t41 = -Kd_21*t34 - Kd_22*t35 - Kd_23*t36 - Kd_24*t37 - Kd_25*t38 - Kd_26*t39 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
            t42 = -Kd_31*t34 - Kd_32*t35 - Kd_33*t36 - Kd_34*t37 - Kd_35*t38 - Kd_36*t39 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51
            t43 = -t31
            t44 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
            t45 = -t44
            t46 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
            t47 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w
            t48 = Kd_41*t34 + Kd_42*t35 + Kd_43*t36 + Kd_44*t37 + Kd_45*t38 + Kd_46*t39 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 5561.478*cth*t4
            t49 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
            t50 = -Kd_51*t34 - Kd_52*t35 - Kd_53*t36 - Kd_54*t37 - Kd_55*t38 - Kd_56*t39 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478*t7*t8
            t51 = t17*(-Kd_61*t34 - Kd_62*t35 - Kd_63*t36 - Kd_64*t37 - Kd_65*t38 - Kd_66*t39 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t48*t7)
            values = [
                -7.8033*nu_r_dot6 - 6.8773*nu_r_dot2 - 165.54*nu_r_dot5 - 103.32*nu_r_dot3 + 8.5426*nu_r_dot4 + 2642.66*nu_r_dot1 + nu_r1*(748.22*abs(u) + 74.82) + nu_r5*t31 + nu_r6*t33 + t22*t40 + t23*t41 - t42*t7,
                -6.8773*nu_r_dot1 - 5.8488*nu_r_dot5 + 51.29*nu_r_dot3 + 409.44*nu_r_dot4 + 62.726*nu_r_dot6 + 3084.87*nu_r_dot2 + nu_r2*(992.53*abs(v) + 69.48) + nu_r4*t43 + nu_r6*t45 + t12*t40 + t13*t41 + t15*t42,
                -386.42*nu_r_dot5 - 103.32*nu_r_dot1 + 51.29*nu_r_dot2 + 6.1112*nu_r_dot4 + 10.7745*nu_r_dot6 + 5522.77*nu_r_dot3 + nu_r3*(1821.01*abs(w) + 728.4) + nu_r4*t32 + nu_r5*t44 + t10*t40 + t14*t41 + t16*t42,
                -t48 - 12.391*nu_r_dot6 - 11.467*nu_r_dot5 + 6.1112*nu_r_dot3 + 409.44*nu_r_dot2 + 8.5426*nu_r_dot1 + 1060.29*nu_r_dot4 + nu_r2*t31 + nu_r3*t33 + nu_r4*(672.0*abs(p) + 268.8) + nu_r5*t46 + nu_r6*t47,
                -386.42*nu_r_dot3 - 11.467*nu_r_dot4 - 165.54*nu_r_dot1 - 5.8488*nu_r_dot2 + 1.4838*nu_r_dot6 + 1636.89*nu_r_dot5 + nu_r1*t43 + nu_r3*t45 + nu_r5*(774.44*abs(q) + 309.77) + nu_r6*t49 + t4*t51 + t50*t8 - nu_r4*t46,
                -7.8033*nu_r_dot1 - 12.391*nu_r_dot4 + 1.4838*nu_r_dot5 + 915.55*nu_r_dot6 + 10.7745*nu_r_dot3 + 62.726*nu_r_dot2 + nu_r1*t32 + nu_r2*t44 + nu_r6*(523.27*abs(r) + 105.0) + t51*t8 - nu_r4*t47 - nu_r5*t49 - t4*t50,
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
    t31 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
    t32 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
    t33 = -t32
    t34 = -t19 - v_ref1
    t35 = -t20 - v_ref2
    t36 = -t21 - v_ref3
    t37 = phi_dot - v_ref4
    t38 = theta_dot - v_ref5
    t39 = t18 - v_ref6
    t40 = -Kd_11*t34 - Kd_12*t35 - Kd_13*t36 - Kd_14*t37 - Kd_15*t38 - Kd_16*t39 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
    t41 = -Kd_21*t34 - Kd_22*t35 - Kd_23*t36 - Kd_24*t37 - Kd_25*t38 - Kd_26*t39 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
    t42 = -Kd_31*t34 - Kd_32*t35 - Kd_33*t36 - Kd_34*t37 - Kd_35*t38 - Kd_36*t39 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51
    t43 = -t31
    t44 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
    t45 = -t44
    t46 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
    t47 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w
    t48 = Kd_41*t34 + Kd_42*t35 + Kd_43*t36 + Kd_44*t37 + Kd_45*t38 + Kd_46*t39 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 5561.478*cth*t4
    t49 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
    t50 = -Kd_51*t34 - Kd_52*t35 - Kd_53*t36 - Kd_54*t37 - Kd_55*t38 - Kd_56*t39 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478*t7*t8
    t51 = t17*(-Kd_61*t34 - Kd_62*t35 - Kd_63*t36 - Kd_64*t37 - Kd_65*t38 - Kd_66*t39 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t48*t7)
    out = np.zeros((n, 6))
    out[:, 0] = -7.8033*nu_r_dot6 - 6.8773*nu_r_dot2 - 165.54*nu_r_dot5 - 103.32*nu_r_dot3 + 8.5426*nu_r_dot4 + 2642.66*nu_r_dot1 + nu_r1*(748.22*np.abs(u) + 74.82) + nu_r5*t31 + nu_r6*t33 + t22*t40 + t23*t41 - t42*t7
    out[:, 1] = -6.8773*nu_r_dot1 - 5.8488*nu_r_dot5 + 51.29*nu_r_dot3 + 409.44*nu_r_dot4 + 62.726*nu_r_dot6 + 3084.87*nu_r_dot2 + nu_r2*(992.53*np.abs(v) + 69.48) + nu_r4*t43 + nu_r6*t45 + t12*t40 + t13*t41 + t15*t42
    out[:, 2] = -386.42*nu_r_dot5 - 103.32*nu_r_dot1 + 51.29*nu_r_dot2 + 6.1112*nu_r_dot4 + 10.7745*nu_r_dot6 + 5522.77*nu_r_dot3 + nu_r3*(1821.01*np.abs(w) + 728.4) + nu_r4*t32 + nu_r5*t44 + t10*t40 + t14*t41 + t16*t42
    out[:, 3] = -t48 - 12.391*nu_r_dot6 - 11.467*nu_r_dot5 + 6.1112*nu_r_dot3 + 409.44*nu_r_dot2 + 8.5426*nu_r_dot1 + 1060.29*nu_r_dot4 + nu_r2*t31 + nu_r3*t33 + nu_r4*(672.0*np.abs(p) + 268.8) + nu_r5*t46 + nu_r6*t47
    out[:, 4] = -386.42*nu_r_dot3 - 11.467*nu_r_dot4 - 165.54*nu_r_dot1 - 5.8488*nu_r_dot2 + 1.4838*nu_r_dot6 + 1636.89*nu_r_dot5 + nu_r1*t43 + nu_r3*t45 + nu_r5*(774.44*np.abs(q) + 309.77) + nu_r6*t49 + t4*t51 + t50*t8 - nu_r4*t46
    out[:, 5] = -7.8033*nu_r_dot1 - 12.391*nu_r_dot4 + 1.4838*nu_r_dot5 + 915.55*nu_r_dot6 + 10.7745*nu_r_dot3 + 62.726*nu_r_dot2 + nu_r1*t32 + nu_r2*t44 + nu_r6*(523.27*np.abs(r) + 105.0) + t51*t8 - nu_r4*t47 - nu_r5*t49 - t4*t50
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

    Cost after CSE: 371 add/sub, 403 mul, 1 div, 15 calls.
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
            p_m1 = -7.8033*r - 6.8773*v - 165.54*q - 103.32*w + 8.5426*p + 2642.66*u
            p_m2 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
            p_m3 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
            p_m4 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
            p_m5 = -386.42*w - 11.467*p - 165.54*u - 5.8488*v + 1.4838*r + 1636.89*q
            p_m6 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
            w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
            w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
            w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51
            w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 5561.478*cth*t7
            w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478*t2*t9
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
                tau_fb1 - 7.8033*nu_r_dot6 - 6.8773*nu_r_dot2 - 165.54*nu_r_dot5 - 103.32*nu_r_dot3 + 8.5426*nu_r_dot4 + 2642.66*nu_r_dot1 + nu_r1*(748.22*abs(u) + 74.82) + nu_r5*p_m3 + t2*t42 - Kd_11*t36 - Kd_12*t37 - Kd_13*t38 - Kd_14*t39 - Kd_15*t40 - Kd_16*t41 - nu_r6*p_m2 - t4*t43 - t44*t6,
                tau_fb2 - 6.8773*nu_r_dot1 - 5.8488*nu_r_dot5 + 51.29*nu_r_dot3 + 409.44*nu_r_dot4 + 62.726*nu_r_dot6 + 3084.87*nu_r_dot2 + nu_r2*(992.53*abs(v) + 69.48) + nu_r6*p_m1 - Kd_21*t36 - Kd_22*t37 - Kd_23*t38 - Kd_24*t39 - Kd_25*t40 - Kd_26*t41 - nu_r4*p_m3 - t12*t44 - t14*t43 - t21*t42,
                tau_fb3 - 386.42*nu_r_dot5 - 103.32*nu_r_dot1 + 51.29*nu_r_dot2 + 6.1112*nu_r_dot4 + 10.7745*nu_r_dot6 + 5522.77*nu_r_dot3 + nu_r3*(1821.01*abs(w) + 728.4) + nu_r4*p_m2 - Kd_31*t36 - Kd_32*t37 - Kd_33*t38 - Kd_34*t39 - Kd_35*t40 - Kd_36*t41 - nu_r5*p_m1 - t15*t43 - t16*t44 - t22*t42,
                w_fb4 - t45 - 12.391*nu_r_dot6 - 11.467*nu_r_dot5 + 6.1112*nu_r_dot3 + 409.44*nu_r_dot2 + 8.5426*nu_r_dot1 + 1060.29*nu_r_dot4 + nu_r2*p_m3 + nu_r4*(672.0*abs(p) + 268.8) + nu_r5*p_m6 - Kd_41*t36 - Kd_42*t37 - Kd_43*t38 - Kd_44*t39 - Kd_45*t40 - Kd_46*t41 - nu_r3*p_m2 - nu_r6*p_m5,
                tau_fb5 - 386.42*nu_r_dot3 - 11.467*nu_r_dot4 - 165.54*nu_r_dot1 - 5.8488*nu_r_dot2 + 1.4838*nu_r_dot6 + 1636.89*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(774.44*abs(q) + 309.77) + nu_r6*p_m4 - Kd_51*t36 - Kd_52*t37 - Kd_53*t38 - Kd_54*t39 - Kd_55*t40 - Kd_56*t41 - nu_r1*p_m3 - nu_r4*p_m6 - t46*t9 - t47*t7 - t2*t48*t7,
                tau_fb6 - 7.8033*nu_r_dot1 - 12.391*nu_r_dot4 + 1.4838*nu_r_dot5 + 915.55*nu_r_dot6 + 10.7745*nu_r_dot3 + 62.726*nu_r_dot2 + nu_r1*p_m2 + nu_r4*p_m5 + nu_r6*(523.27*abs(r) + 105.0) + t46*t7 - Kd_61*t36 - Kd_62*t37 - Kd_63*t38 - Kd_64*t39 - Kd_65*t40 - Kd_66*t41 - nu_r2*p_m1 - nu_r5*p_m4 - t47*t9 - t2*t48*t9,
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
    p_m1 = -7.8033*r - 6.8773*v - 165.54*q - 103.32*w + 8.5426*p + 2642.66*u
    p_m2 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
    p_m3 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
    p_m4 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
    p_m5 = -386.42*w - 11.467*p - 165.54*u - 5.8488*v + 1.4838*r + 1636.89*q
    p_m6 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51
    w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 5561.478*cth*t7
    w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478*t2*t9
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
    out[0, :, 0] = tau_fb1 - 7.8033*nu_r_dot6 - 6.8773*nu_r_dot2 - 165.54*nu_r_dot5 - 103.32*nu_r_dot3 + 8.5426*nu_r_dot4 + 2642.66*nu_r_dot1 + nu_r1*(748.22*np.abs(u) + 74.82) + nu_r5*p_m3 + t2*t42 - Kd_11*t36 - Kd_12*t37 - Kd_13*t38 - Kd_14*t39 - Kd_15*t40 - Kd_16*t41 - nu_r6*p_m2 - t4*t43 - t44*t6
    out[0, :, 1] = tau_fb2 - 6.8773*nu_r_dot1 - 5.8488*nu_r_dot5 + 51.29*nu_r_dot3 + 409.44*nu_r_dot4 + 62.726*nu_r_dot6 + 3084.87*nu_r_dot2 + nu_r2*(992.53*np.abs(v) + 69.48) + nu_r6*p_m1 - Kd_21*t36 - Kd_22*t37 - Kd_23*t38 - Kd_24*t39 - Kd_25*t40 - Kd_26*t41 - nu_r4*p_m3 - t12*t44 - t14*t43 - t21*t42
    out[0, :, 2] = tau_fb3 - 386.42*nu_r_dot5 - 103.32*nu_r_dot1 + 51.29*nu_r_dot2 + 6.1112*nu_r_dot4 + 10.7745*nu_r_dot6 + 5522.77*nu_r_dot3 + nu_r3*(1821.01*np.abs(w) + 728.4) + nu_r4*p_m2 - Kd_31*t36 - Kd_32*t37 - Kd_33*t38 - Kd_34*t39 - Kd_35*t40 - Kd_36*t41 - nu_r5*p_m1 - t15*t43 - t16*t44 - t22*t42
    out[0, :, 3] = w_fb4 - t45 - 12.391*nu_r_dot6 - 11.467*nu_r_dot5 + 6.1112*nu_r_dot3 + 409.44*nu_r_dot2 + 8.5426*nu_r_dot1 + 1060.29*nu_r_dot4 + nu_r2*p_m3 + nu_r4*(672.0*np.abs(p) + 268.8) + nu_r5*p_m6 - Kd_41*t36 - Kd_42*t37 - Kd_43*t38 - Kd_44*t39 - Kd_45*t40 - Kd_46*t41 - nu_r3*p_m2 - nu_r6*p_m5
    out[0, :, 4] = tau_fb5 - 386.42*nu_r_dot3 - 11.467*nu_r_dot4 - 165.54*nu_r_dot1 - 5.8488*nu_r_dot2 + 1.4838*nu_r_dot6 + 1636.89*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(774.44*np.abs(q) + 309.77) + nu_r6*p_m4 - Kd_51*t36 - Kd_52*t37 - Kd_53*t38 - Kd_54*t39 - Kd_55*t40 - Kd_56*t41 - nu_r1*p_m3 - nu_r4*p_m6 - t46*t9 - t47*t7 - t2*t48*t7
    out[0, :, 5] = tau_fb6 - 7.8033*nu_r_dot1 - 12.391*nu_r_dot4 + 1.4838*nu_r_dot5 + 915.55*nu_r_dot6 + 10.7745*nu_r_dot3 + 62.726*nu_r_dot2 + nu_r1*p_m2 + nu_r4*p_m5 + nu_r6*(523.27*np.abs(r) + 105.0) + t46*t7 - Kd_61*t36 - Kd_62*t37 - Kd_63*t38 - Kd_64*t39 - Kd_65*t40 - Kd_66*t41 - nu_r2*p_m1 - nu_r5*p_m4 - t47*t9 - t2*t48*t9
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

    Cost after CSE: 371 add/sub, 402 mul, 1 div, 15 calls.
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
            t37 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
            t38 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
            t39 = -t38
            t40 = Ki_31*z1 + Ki_32*z2 + Ki_33*z3 + Ki_34*z4 + Ki_35*z5 + Ki_36*z6
            t41 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3 + Ki_14*z4 + Ki_15*z5 + Ki_16*z6
            t42 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3 + Ki_24*z4 + Ki_25*z5 + Ki_26*z6
            t43 = -t25 - v_ref1
            t44 = -t26 - v_ref2
            t45 = -t27 - v_ref3
            t46 = -v_ref4
            t47 = phi_dot + t46
            t48 = theta_dot - v_ref5
            t49 = -v_ref6
            t50 = t23 + t49
            t51 = -Kd_11*t43 - Kd_12*t44 - Kd_13*t45 - Kd_14*t47 - Kd_15*t48 - Kd_16*t50 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
            t52 = -Kd_21*t43 - Kd_22*t44 - Kd_23*t45 - Kd_24*t47 - Kd_25*t48 - Kd_26*t50 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
            t53 = -Kd_31*t43 - Kd_32*t44 - Kd_33*t45 - Kd_34*t47 - Kd_35*t48 - Kd_36*t50 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51
            t54 = -t37
            t55 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
            t56 = -t55
            t57 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
            t58 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w
            t59 = Ki_41*z1 + Ki_42*z2 + Ki_43*z3 + Ki_44*z4 + Ki_45*z5 + Ki_46*z6
            t60 = Kd_41*t43 + Kd_42*t44 + Kd_43*t45 + Kd_44*t47 + Kd_45*t48 + Kd_46*t50 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 5561.478*cth*t4
            t61 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
            t62 = Ki_51*z1 + Ki_52*z2 + Ki_53*z3 + Ki_54*z4 + Ki_55*z5 + Ki_56*z6
            t63 = Ki_61*z1 + Ki_62*z2 + Ki_63*z3 + Ki_64*z4 + Ki_65*z5 + Ki_66*z6
            t64 = t20*t4
            t65 = -Kd_51*t43 - Kd_52*t44 - Kd_53*t45 - Kd_54*t47 - Kd_55*t48 - Kd_56*t50 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478*t7*t8
            t66 = -Kd_61*t43 - Kd_62*t44 - Kd_63*t45 - Kd_64*t47 - Kd_65*t48 - Kd_66*t50 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t60*t7
            t67 = t20*t8
            t68 = t20*t21
            t69 = t20*t22
            values = [
                -7.8033*nu_r_dot6 - 6.8773*nu_r_dot2 - 165.54*nu_r_dot5 - 103.32*nu_r_dot3 + 8.5426*nu_r_dot4 + 2642.66*nu_r_dot1 + nu_r1*(748.22*abs(u) + 74.82) + nu_r5*t37 + nu_r6*t39 + t28*t51 + t29*t52 + t40*t7 - t28*t41 - t29*t42 - t53*t7,
                -6.8773*nu_r_dot1 - 5.8488*nu_r_dot5 + 51.29*nu_r_dot3 + 409.44*nu_r_dot4 + 62.726*nu_r_dot6 + 3084.87*nu_r_dot2 + nu_r2*(992.53*abs(v) + 69.48) + nu_r4*t54 + nu_r6*t56 + t12*t51 + t14*t52 + t17*t53 - t12*t41 - t14*t42 - t17*t40,
                -386.42*nu_r_dot5 - 103.32*nu_r_dot1 + 51.29*nu_r_dot2 + 6.1112*nu_r_dot4 + 10.7745*nu_r_dot6 + 5522.77*nu_r_dot3 + nu_r3*(1821.01*abs(w) + 728.4) + nu_r4*t38 + nu_r5*t55 + t10*t51 + t15*t52 + t18*t53 - t10*t41 - t15*t42 - t18*t40,
                -t59 - t60 - 12.391*nu_r_dot6 - 11.467*nu_r_dot5 + 6.1112*nu_r_dot3 + 409.44*nu_r_dot2 + 8.5426*nu_r_dot1 + 1060.29*nu_r_dot4 + nu_r2*t37 + nu_r3*t39 + nu_r4*(672.0*abs(p) + 268.8) + nu_r5*t57 + nu_r6*t58,
                -386.42*nu_r_dot3 - 11.467*nu_r_dot4 - 165.54*nu_r_dot1 - 5.8488*nu_r_dot2 + 1.4838*nu_r_dot6 + 1636.89*nu_r_dot5 + nu_r1*t54 + nu_r3*t56 + nu_r5*(774.44*abs(q) + 309.77) + nu_r6*t61 + t64*t66 + t65*t8 - nu_r4*t57 - t62*t8 - t63*t64 - t59*t64*t7,
                -7.8033*nu_r_dot1 - 12.391*nu_r_dot4 + 1.4838*nu_r_dot5 + 915.55*nu_r_dot6 + 10.7745*nu_r_dot3 + 62.726*nu_r_dot2 + nu_r1*t38 + nu_r2*t55 + nu_r6*(523.27*abs(r) + 105.0) + t4*t62 + t66*t67 - nu_r4*t58 - nu_r5*t61 - t4*t65 - t63*t67 - t20*t59*t7*t8,
                t13 - v_ref1,
                t16 - v_ref2,
                t19 - v_ref3,
                p + t46 + t68*t7 + t69*t7,
                -t24 - v_ref5 + q*t8,
                t49 + t68 + t69,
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
    t37 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w
    t38 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v
    t39 = -t38
    t40 = Ki_31*z1 + Ki_32*z2 + Ki_33*z3 + Ki_34*z4 + Ki_35*z5 + Ki_36*z6
    t41 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3 + Ki_14*z4 + Ki_15*z5 + Ki_16*z6
    t42 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3 + Ki_24*z4 + Ki_25*z5 + Ki_26*z6
    t43 = -t25 - v_ref1
    t44 = -t26 - v_ref2
    t45 = -t27 - v_ref3
    t46 = -v_ref4
    t47 = phi_dot + t46
    t48 = theta_dot - v_ref5
    t49 = -v_ref6
    t50 = t23 + t49
    t51 = -Kd_11*t43 - Kd_12*t44 - Kd_13*t45 - Kd_14*t47 - Kd_15*t48 - Kd_16*t50 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6
    t52 = -Kd_21*t43 - Kd_22*t44 - Kd_23*t45 - Kd_24*t47 - Kd_25*t48 - Kd_26*t50 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6
    t53 = -Kd_31*t43 - Kd_32*t44 - Kd_33*t45 - Kd_34*t47 - Kd_35*t48 - Kd_36*t50 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51
    t54 = -t37
    t55 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r
    t56 = -t55
    t57 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v
    t58 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w
    t59 = Ki_41*z1 + Ki_42*z2 + Ki_43*z3 + Ki_44*z4 + Ki_45*z5 + Ki_46*z6
    t60 = Kd_41*t43 + Kd_42*t44 + Kd_43*t45 + Kd_44*t47 + Kd_45*t48 + Kd_46*t50 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 5561.478*cth*t4
    t61 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p
    t62 = Ki_51*z1 + Ki_52*z2 + Ki_53*z3 + Ki_54*z4 + Ki_55*z5 + Ki_56*z6
    t63 = Ki_61*z1 + Ki_62*z2 + Ki_63*z3 + Ki_64*z4 + Ki_65*z5 + Ki_66*z6
    t64 = t20*t4
    t65 = -Kd_51*t43 - Kd_52*t44 - Kd_53*t45 - Kd_54*t47 - Kd_55*t48 - Kd_56*t50 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478*t7*t8
    t66 = -Kd_61*t43 - Kd_62*t44 - Kd_63*t45 - Kd_64*t47 - Kd_65*t48 - Kd_66*t50 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t60*t7
    t67 = t20*t8
    t68 = t20*t21
    t69 = t20*t22
    out = np.zeros((2, n, 6))
    out[0, :, 0] = -7.8033*nu_r_dot6 - 6.8773*nu_r_dot2 - 165.54*nu_r_dot5 - 103.32*nu_r_dot3 + 8.5426*nu_r_dot4 + 2642.66*nu_r_dot1 + nu_r1*(748.22*np.abs(u) + 74.82) + nu_r5*t37 + nu_r6*t39 + t28*t51 + t29*t52 + t40*t7 - t28*t41 - t29*t42 - t53*t7
    out[0, :, 1] = -6.8773*nu_r_dot1 - 5.8488*nu_r_dot5 + 51.29*nu_r_dot3 + 409.44*nu_r_dot4 + 62.726*nu_r_dot6 + 3084.87*nu_r_dot2 + nu_r2*(992.53*np.abs(v) + 69.48) + nu_r4*t54 + nu_r6*t56 + t12*t51 + t14*t52 + t17*t53 - t12*t41 - t14*t42 - t17*t40
    out[0, :, 2] = -386.42*nu_r_dot5 - 103.32*nu_r_dot1 + 51.29*nu_r_dot2 + 6.1112*nu_r_dot4 + 10.7745*nu_r_dot6 + 5522.77*nu_r_dot3 + nu_r3*(1821.01*np.abs(w) + 728.4) + nu_r4*t38 + nu_r5*t55 + t10*t51 + t15*t52 + t18*t53 - t10*t41 - t15*t42 - t18*t40
    out[0, :, 3] = -t59 - t60 - 12.391*nu_r_dot6 - 11.467*nu_r_dot5 + 6.1112*nu_r_dot3 + 409.44*nu_r_dot2 + 8.5426*nu_r_dot1 + 1060.29*nu_r_dot4 + nu_r2*t37 + nu_r3*t39 + nu_r4*(672.0*np.abs(p) + 268.8) + nu_r5*t57 + nu_r6*t58
    out[0, :, 4] = -386.42*nu_r_dot3 - 11.467*nu_r_dot4 - 165.54*nu_r_dot1 - 5.8488*nu_r_dot2 + 1.4838*nu_r_dot6 + 1636.89*nu_r_dot5 + nu_r1*t54 + nu_r3*t56 + nu_r5*(774.44*np.abs(q) + 309.77) + nu_r6*t61 + t64*t66 + t65*t8 - nu_r4*t57 - t62*t8 - t63*t64 - t59*t64*t7
    out[0, :, 5] = -7.8033*nu_r_dot1 - 12.391*nu_r_dot4 + 1.4838*nu_r_dot5 + 915.55*nu_r_dot6 + 10.7745*nu_r_dot3 + 62.726*nu_r_dot2 + nu_r1*t38 + nu_r2*t55 + nu_r6*(523.27*np.abs(r) + 105.0) + t4*t62 + t66*t67 - nu_r4*t58 - nu_r5*t61 - t4*t65 - t63*t67 - t20*t59*t7*t8
    out[1, :, 0] = t13 - v_ref1
    out[1, :, 1] = t16 - v_ref2
    out[1, :, 2] = t19 - v_ref3
    out[1, :, 3] = p + t46 + t68*t7 + t69*t7
    out[1, :, 4] = -t24 - v_ref5 + q*t8
    out[1, :, 5] = t49 + t68 + t69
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
    function rexrov_reference_step.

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


# Control allocation (docs/allocation.md): thrusts u of the 8 fixed thrusters of vessels/rexrov.yaml for a
# generalized force tau in {b} (FRD) [N, N m], tau = B u (Fossen 2021, Handbook of Marine Craft Hydrodynamics and
# Motion Control, 2nd ed., ch. 11). The same algorithm, constants and order of operations as the C function
# rexrov_allocate (in double).

#: Thrust configuration matrix B (6 x 8), columns in the order of ALLOCATION["names"].
_THRUST_CONFIGURATION = (
    (0.15974255144012903, 0.15974255144012903, -0.15974255144012908, -0.15974255144012908, 0.7071067811865476, 0.7071067811865476, -0.7071067811865476, -0.7071067811865476,),
    (0.21360999192332106, -0.21360999192332106, 0.21360999192332117, -0.21360999192332117, -0.7071067811865476, 0.7071067811865476, -0.7071067811865476, 0.7071067811865476,),
    (-0.9637702467963599, -0.9637702467963599, -0.9637702467963598, -0.9637702467963598, 0.0, 0.0, 0.0, 0.0,),
    (0.4352319771238753, -0.4352319771238753, 0.43523197712387535, -0.43523197712387535, -0.09121677477306464, 0.09121677477306464, -0.09121677477306464, 0.09121677477306464,),
    (-0.943093469557315, -0.943093469557315, 0.9430934695573149, 0.9430934695573149, -0.09121677477306464, -0.09121677477306464, 0.09121677477306464, 0.09121677477306464,),
    (-0.13688856069121957, 0.13688856069121957, 0.13688856069121966, -0.13688856069121966, 0.6487987560099049, -0.6487987560099049, -0.6487987560099049, 0.6487987560099049,),
)

#: The allocation's parameters: weights Q (6 x 6, stage 1: force error) and W (8 x 8, stage 2: effort),
#: thrust limits u_min, u_max [N], thruster names (the order of u), the stage-1 margin (stage 1 works on
#: (1 - margin) times the attainable set) and the step bound of each stage.
ALLOCATION = {
    "Q": np.diag([1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
    "W": np.diag([1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
    "u_min": np.array([-2000.0, -2000.0, -2000.0, -2000.0, -2000.0, -2000.0, -2000.0, -2000.0]),
    "u_max": np.array([2000.0, 2000.0, 2000.0, 2000.0, 2000.0, 2000.0, 2000.0, 2000.0]),
    "names": ("t0", "t1", "t2", "t3", "t4", "t5", "t6", "t7", ),
    "margin": 9.313225746154785e-10,
    "max_iterations": (216, 96),
}

_A_K = 6
_A_R = 8
_A_NORMALS = (
    (-0.0115316402169312, -0.6161924222849617, 0.08556338612644572, 0.49189470297212456, -0.0893925598211721, 0.6024129799262786,),
    (-0.0115316402169312, 0.6161924222849617, 0.08556338612644572, -0.49189470297212456, -0.0893925598211721, -0.6024129799262786,),
    (-0.011531640216931205, -0.6161924222849616, -0.08556338612644576, 0.49189470297212473, -0.08939255982117213, -0.6024129799262785,),
    (-0.011531640216931205, 0.6161924222849616, -0.08556338612644576, -0.49189470297212473, -0.08939255982117213, 0.6024129799262785,),
    (-0.01374298647083715, -0.6721605190083527, -0.10197130987561179, 0.10408998174021775, -0.10653477884369883, 0.7179337264466559,),
    (-0.01374298647083715, 0.6721605190083527, -0.10197130987561179, -0.10408998174021775, -0.10653477884369883, -0.7179337264466559,),
    (-0.01374298647083716, -0.6721605190083526, 0.10197130987561187, 0.1040899817402177, -0.10653477884369891, -0.7179337264466558,),
    (-0.01374298647083716, 0.6721605190083526, 0.10197130987561187, -0.1040899817402177, -0.10653477884369891, 0.7179337264466558,),
    (-0.05171566312342506, -0.11702179348024433, 1.9332601271666676e-17, 0.9071456858933669, -0.4008966133598842, 0.0,),
    (-0.05171566312342506, 0.11702179348024433, 1.9332601271666676e-17, -0.9071456858933669, -0.4008966133598842, 0.0,),
    (-0.0927888303872065, 0.0, -0.6884819828999698, 0.0, -0.7192932588155543, 0.0,),
    (-0.0927888303872065, 0.0, 0.6884819828999698, 0.0, -0.7192932588155543, 0.0,),
    (-0.6479509956018139, -0.6766325281892801, 2.0374807900975313e-17, 0.332088349382543, -0.10975088746419873, 2.4186241449467953e-16,),
    (-0.6479509956018139, 0.6766325281892801, 2.0374807900975313e-17, -0.332088349382543, -0.10975088746419873, -2.4186241449467953e-16,),
    (-0.6531494119617488, -0.03078850491638139, 0.10095802062451728, 0.23867058074714254, -0.0074599361697723614, -0.7107996165789483,),
    (-0.6531494119617488, 0.03078850491638139, 0.10095802062451728, -0.23867058074714254, -0.0074599361697723614, 0.7107996165789483,),
    (-0.6531494119617488, -0.03078850491638137, -0.10095802062451725, 0.23867058074714242, -0.007459936169772348, 0.7107996165789483,),
    (-0.6531494119617488, 0.03078850491638137, -0.10095802062451725, -0.23867058074714242, -0.007459936169772348, -0.7107996165789483,),
    (-0.6534888978799697, -0.029572401977213607, -0.09697031982684996, 0.22924342617995044, -0.20978524329031592, -0.6827240245608027,),
    (-0.6534888978799697, 0.029572401977213607, -0.09697031982684996, -0.22924342617995044, -0.20978524329031592, 0.6827240245608027,),
    (-0.6534888978799698, -0.02957240197721359, 0.09697031982685002, 0.2292434261799503, -0.20978524329031592, 0.6827240245608027,),
    (-0.6534888978799698, 0.02957240197721359, 0.09697031982685002, -0.2292434261799503, -0.20978524329031592, -0.6827240245608027,),
    (-3.3790274281371153e-18, -0.11797825570231502, 0.38686033000912573, 0.9145601217233723, -2.619401107083035e-17, 0.0,),
    (-3.3790274281371153e-18, 0.11797825570231502, 0.38686033000912573, -0.9145601217233723, -2.619401107083035e-17, 0.0,),
    (0.0115316402169312, -0.6161924222849617, -0.08556338612644572, 0.49189470297212456, 0.0893925598211721, 0.6024129799262786,),
    (0.0115316402169312, 0.6161924222849617, -0.08556338612644572, -0.49189470297212456, 0.0893925598211721, -0.6024129799262786,),
    (0.011531640216931205, -0.6161924222849616, 0.08556338612644576, 0.49189470297212473, 0.08939255982117213, -0.6024129799262785,),
    (0.011531640216931205, 0.6161924222849616, 0.08556338612644576, -0.49189470297212473, 0.08939255982117213, 0.6024129799262785,),
    (0.01374298647083715, -0.6721605190083527, 0.10197130987561179, 0.10408998174021775, 0.10653477884369883, 0.7179337264466559,),
    (0.01374298647083715, 0.6721605190083527, 0.10197130987561179, -0.10408998174021775, 0.10653477884369883, -0.7179337264466559,),
    (0.01374298647083716, -0.6721605190083526, -0.10197130987561187, 0.1040899817402177, 0.10653477884369891, -0.7179337264466558,),
    (0.01374298647083716, 0.6721605190083526, -0.10197130987561187, -0.1040899817402177, 0.10653477884369891, 0.7179337264466558,),
    (0.05171566312342506, -0.11702179348024433, -1.9332601271666676e-17, 0.9071456858933669, 0.4008966133598842, 0.0,),
    (0.05171566312342506, 0.11702179348024433, -1.9332601271666676e-17, -0.9071456858933669, 0.4008966133598842, 0.0,),
    (0.0927888303872065, 0.0, 0.6884819828999698, 0.0, 0.7192932588155543, 0.0,),
    (0.0927888303872065, 0.0, -0.6884819828999698, 0.0, 0.7192932588155543, 0.0,),
    (0.6479509956018139, -0.6766325281892801, -2.0374807900975313e-17, 0.332088349382543, 0.10975088746419873, 2.4186241449467953e-16,),
    (0.6479509956018139, 0.6766325281892801, -2.0374807900975313e-17, -0.332088349382543, 0.10975088746419873, -2.4186241449467953e-16,),
    (0.6531494119617488, -0.03078850491638139, -0.10095802062451728, 0.23867058074714254, 0.0074599361697723614, -0.7107996165789483,),
    (0.6531494119617488, 0.03078850491638139, -0.10095802062451728, -0.23867058074714254, 0.0074599361697723614, 0.7107996165789483,),
    (0.6531494119617488, -0.03078850491638137, 0.10095802062451725, 0.23867058074714242, 0.007459936169772348, 0.7107996165789483,),
    (0.6531494119617488, 0.03078850491638137, 0.10095802062451725, -0.23867058074714242, 0.007459936169772348, -0.7107996165789483,),
    (0.6534888978799697, -0.029572401977213607, 0.09697031982684996, 0.22924342617995044, 0.20978524329031592, -0.6827240245608027,),
    (0.6534888978799697, 0.029572401977213607, 0.09697031982684996, -0.22924342617995044, 0.20978524329031592, 0.6827240245608027,),
    (0.6534888978799698, -0.02957240197721359, -0.09697031982685002, 0.2292434261799503, 0.20978524329031592, 0.6827240245608027,),
    (0.6534888978799698, 0.02957240197721359, -0.09697031982685002, -0.2292434261799503, 0.20978524329031592, -0.6827240245608027,),
    (3.3790274281371153e-18, -0.11797825570231502, -0.38686033000912573, 0.9145601217233723, 2.619401107083035e-17, 0.0,),
    (3.3790274281371153e-18, 0.11797825570231502, -0.38686033000912573, -0.9145601217233723, 2.619401107083035e-17, 0.0,),
)
_A_OFFSETS = (3786.4658984272282, 3786.4658984272282, 3786.4658984272282, 3786.4658984272282, 4512.571380606238, 4512.571380606238, 4512.571380606238, 4512.571380606238, 2958.574285649385, 2958.574285649385, 5308.307599651062, 5308.3075996510615, 3585.2753637301657, 3585.2753637301657, 4467.729943535918, 4467.729943535918, 4467.729943535918, 4467.729943535918, 4291.26085124001, 4291.26085124001, 4291.26085124001, 4291.26085124001, 2982.755803051023, 2982.755803051023, 3786.4658984272282, 3786.4658984272282, 3786.4658984272282, 3786.4658984272282, 4512.571380606238, 4512.571380606238, 4512.571380606238, 4512.571380606238, 2958.574285649385, 2958.574285649385, 5308.307599651062, 5308.3075996510615, 3585.2753637301657, 3585.2753637301657, 4467.729943535918, 4467.729943535918, 4467.729943535918, 4467.729943535918, 4291.26085124001, 4291.26085124001, 4291.26085124001, 4291.26085124001, 2982.755803051023, 2982.755803051023,)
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
    (0.15974255144012903, 0.15974255144012903, -0.15974255144012908, -0.15974255144012908, 0.7071067811865476, 0.7071067811865476, -0.7071067811865476, -0.7071067811865476,),
    (0.21360999192332106, -0.21360999192332106, 0.21360999192332117, -0.21360999192332117, -0.7071067811865476, 0.7071067811865476, -0.7071067811865476, 0.7071067811865476,),
    (-0.9637702467963599, -0.9637702467963599, -0.9637702467963598, -0.9637702467963598, 0.0, 0.0, 0.0, 0.0,),
    (0.4352319771238753, -0.4352319771238753, 0.43523197712387535, -0.43523197712387535, -0.09121677477306464, 0.09121677477306464, -0.09121677477306464, 0.09121677477306464,),
    (-0.943093469557315, -0.943093469557315, 0.9430934695573149, 0.9430934695573149, -0.09121677477306464, -0.09121677477306464, 0.09121677477306464, 0.09121677477306464,),
    (-0.13688856069121957, 0.13688856069121957, 0.13688856069121966, -0.13688856069121966, 0.6487987560099049, -0.6487987560099049, -0.6487987560099049, 0.6487987560099049,),
)
_A_W_ISQRT = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,)
_A_UMIN = (-2000.0, -2000.0, -2000.0, -2000.0, -2000.0, -2000.0, -2000.0, -2000.0,)
_A_UMAX = (2000.0, 2000.0, 2000.0, 2000.0, 2000.0, 2000.0, 2000.0, 2000.0,)
_A_TOL = (7.724604226815876e-08, 2.9103830456733704e-08)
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
