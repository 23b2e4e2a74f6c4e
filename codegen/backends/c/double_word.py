"""The C of the double-word block (codegen/extended.py; docs/codegen.md, "Extended precision").

Each double-word operation is printed in place, as a braced group of statements over named scalars, so that
the block is two static functions (the sine and cosine, and the rest) that call nothing but libm: straight-line
code and a few counted loops, which gcc's -fanalyzer explores whole (a tree of small helper functions, called
from every function of the file, exceeds its exploration budget). A double-word value is two scalars, ``<name>_h`` and ``<name>_l``
(or two array elements). Every step is its own statement; nothing may be reassociated.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Emitter:
    """Statements of one routine, for one C flavour."""

    scalar: str
    suffix: str
    uint: str
    mask: str
    lines: list[str] = field(default_factory=list)
    depth: int = 1
    count: int = 0

    def emit(self, text: str) -> None:
        self.lines.append("    " * self.depth + text)

    def lit(self, text: str) -> str:
        return text + self.suffix if text[-1].isdigit() else text

    def _tmp(self) -> str:
        self.count += 1
        return f"w{self.count}_"

    def open(self, head: str = "") -> None:
        self.emit(f"{head} {{" if head else "{")
        self.depth += 1

    def close(self) -> None:
        self.depth -= 1
        self.emit("}")

    def split(self, x: str) -> tuple[str, str]:
        """Statements splitting x into hi + lo by masking the low significand bits; their names."""
        t = self._tmp()
        self.emit(f"union {{ {self.scalar} v; {self.uint} u; }} {t}m;")
        self.emit(f"{t}m.v = {x};")
        self.emit(f"{t}m.u &= {self.mask};")
        self.emit(f"const {self.scalar} {t}1 = {t}m.v;")
        self.emit(f"const {self.scalar} {t}2 = {x} - {t}1;")
        return f"{t}1", f"{t}2"

    def add(self, r: tuple[str, str], a: tuple[str, str], b: tuple[str, str]) -> None:
        """r = a + b: TwoSum of the high parts, the low parts added, FastTwoSum."""
        T = self.scalar
        self.open()
        self.emit(f"const {T} s_ = {a[0]} + {b[0]};")
        self.emit(f"const {T} z_ = s_ - {a[0]};")
        self.emit(f"const {T} e_ = (({a[0]} - (s_ - z_)) + ({b[0]} - z_)) + ({a[1]} + {b[1]});")
        self.emit(f"{r[0]} = s_ + e_;")
        self.emit(f"{r[1]} = e_ - ({r[0]} - s_);")
        self.close()

    def mul(self, r: tuple[str, str], a: tuple[str, str], b: tuple[str, str]) -> None:
        """r = a b: Dekker's TwoProduct of the high parts, the cross terms added, FastTwoSum."""
        T = self.scalar
        self.open()
        a1, a2 = self.split(a[0])
        b1, b2 = self.split(b[0])
        self.emit(f"const {T} p_ = {a[0]} * {b[0]};")
        self.emit(f"const {T} e_ = (((({a1} * {b1} - p_) + {a1} * {b2}) + {a2} * {b1}) + {a2} * {b2}) + ({a[0]} * {b[1]} + {a[1]} * {b[0]});")
        self.emit(f"{r[0]} = p_ + e_;")
        self.emit(f"{r[1]} = e_ - ({r[0]} - p_);")
        self.close()

    def div(self, r: tuple[str, str], a: tuple[str, str], b: tuple[str, str]) -> None:
        """r = a / b: the quotient of the high parts, corrected once by the remainder a - q b."""
        T = self.scalar
        self.open()
        self.emit(f"const {T} q = {a[0]} / {b[0]};")
        self.emit(f"{T} m_h;")
        self.emit(f"{T} m_l;")
        self.emit(f"{T} d_h;")
        self.emit(f"{T} d_l;")
        self.mul(("m_h", "m_l"), ("q", self.lit("0.0")), b)
        self.add(("d_h", "d_l"), a, ("-m_h", "-m_l"))
        self.emit(f"const {T} q2 = (d_h + d_l) / {b[0]};")
        self.emit(f"{r[0]} = q + q2;")
        self.emit(f"{r[1]} = q2 - ({r[0]} - q);")
        self.close()

    def rotate(self, c: tuple[str, str], s: tuple[str, str], sign: int, a: tuple[str, str], b: tuple[str, str]) -> None:
        """(a, b) = (c a + sign s b, c b - sign s a) in place."""
        T = self.scalar
        self.open()
        for name in ("sa", "sb", "ca", "cb"):
            self.emit(f"{T} {name}_h;")
            self.emit(f"{T} {name}_l;")
        self.mul(("sa_h", "sa_l"), s, a)
        self.mul(("sb_h", "sb_l"), s, b)
        self.mul(("ca_h", "ca_l"), c, a)
        self.mul(("cb_h", "cb_l"), c, b)
        plus, minus = ("", "-") if sign > 0 else ("-", "")
        self.add(a, ("ca_h", "ca_l"), (f"{plus}sb_h", f"{plus}sb_l"))
        self.add(b, ("cb_h", "cb_l"), (f"{minus}sa_h", f"{minus}sa_l"))
        self.close()


def block_function(helper: str, scalar: str, suffix: str, dw: dict, dof: int, rotation: bool) -> list[str]:
    """The lines of ``static void <helper>_dw_jt_minv_`` (rotation: p_b = J^T p, then nu) or ``<helper>_dw_minv_``."""
    e = Emitter(scalar, suffix, dw["uint"], dw["mask"])
    T, n, lit = scalar, dof, e.lit
    if rotation:
        what = "p_b = J(eta)^T p (codegen/extended.py jt_p"
        what += "" if dof == 3 else ": R^T = Rx(phi)^T Ry(theta)^T Rz(psi)^T, then T^T p_2 through w = (sin(theta) p4 + p6) / cos(theta)"
        lines = [f"/* {what}) and nu = M^-1 p_b, each rounded once; the pitch check comes first */"]
        lines.append(f"static void {helper}_dw_jt_minv_(const {T} eta[{n}], const {T} p[{n}], {T} pb[{n}], {T} nu[{n}])")
    else:
        lines = ["/* nu = M^-1 p_b, rounded once */", f"static void {helper}_dw_minv_(const {T} p[{n}], {T} nu[{n}])"]
    lines.append("{")
    e.emit(f"{T} h[{n}];")
    e.emit(f"{T} l[{n}];")
    e.emit("int i;")
    if rotation:
        angles = 1 if dof == 3 else 3
        first = 2 if dof == 3 else 3
        for name in ("s_h", "s_l", "c_h", "c_l"):
            e.emit(f"{T} {name}[{angles}];")
    e.open(f"for (i = 0; i < {n}; ++i)")
    e.emit("h[i] = p[i];")
    e.emit(f"l[i] = {lit('0.0')};")
    e.close()
    if rotation and dof == 3:  # one angle: the sine and cosine in place (a call costs the analyzer more here)
        lines[0:0] = _sincos_comment(dw)
        _sincos(e, dw, "eta[2]", ("s_h[0]", "s_l[0]"), ("c_h[0]", "c_l[0]"))
    elif rotation:
        e.open(f"for (i = 0; i < {angles}; ++i)")
        e.emit(f"{T} sv[2];")
        e.emit(f"{T} cv[2];")
        e.emit(f"{helper}_dw_sincos_(eta[{first} + i], sv, cv);")
        e.emit("s_h[i] = sv[0];")
        e.emit("s_l[i] = sv[1];")
        e.emit("c_h[i] = cv[0];")
        e.emit("c_l[i] = cv[1];")
        e.close()
    if rotation:
        if dof == 3:
            e.rotate(("c_h[0]", "c_l[0]"), ("s_h[0]", "s_l[0]"), 1, ("h[0]", "l[0]"), ("h[1]", "l[1]"))
        else:  # psi, theta, phi are angles 2, 1, 0: R^T = Rx(phi)^T Ry(theta)^T Rz(psi)^T, then T^T
            sc = {k: ((f"s_h[{k}]", f"s_l[{k}]"), (f"c_h[{k}]", f"c_l[{k}]")) for k in range(3)}
            e.rotate(sc[2][1], sc[2][0], 1, ("h[0]", "l[0]"), ("h[1]", "l[1]"))
            e.rotate(sc[1][1], sc[1][0], -1, ("h[0]", "l[0]"), ("h[2]", "l[2]"))
            e.open()  # h[5] = w = (sin(theta) p4 + p6) / cos(theta)
            e.emit(f"{T} t_h;")
            e.emit(f"{T} t_l;")
            e.mul(("t_h", "t_l"), sc[1][0], ("h[3]", "l[3]"))
            e.add(("t_h", "t_l"), ("t_h", "t_l"), ("h[5]", "l[5]"))
            e.div(("h[5]", "l[5]"), ("t_h", "t_l"), sc[1][1])
            e.close()
            e.rotate(sc[0][1], sc[0][0], 1, ("h[1]", "l[1]"), ("h[2]", "l[2]"))
            e.rotate(sc[0][1], sc[0][0], -1, ("h[5]", "l[5]"), ("h[4]", "l[4]"))
        e.open(f"for (i = 0; i < {n}; ++i)")
        e.emit("pb[i] = h[i];")
        e.close()
    _minv(e, dw, n)
    lines += e.lines
    lines.append("}")
    return lines


def sincos_function(helper: str, scalar: str, suffix: str, dw: dict) -> list[str]:
    """The lines of ``static void <helper>_dw_sincos_(x, s[2], c[2])`` (6 DOF: called for each angle)."""
    e = Emitter(scalar, suffix, dw["uint"], dw["mask"])
    _sincos(e, dw, "x", ("s[0]", "s[1]"), ("c[0]", "c[1]"))
    return [*_sincos_comment(dw), f"static void {helper}_dw_sincos_(const {scalar} x, {scalar} s[2], {scalar} c[2])", "{", *e.lines, "}"]


def _sincos_comment(dw: dict) -> list[str]:
    return [
        f"/* sin x and cos x as hi + lo, for |x| <= {dw['bound']}: x = k pi/2 + r, pi/2 in three pieces (k P1 exact for",
        f"   |k| < 2^{dw['k_bits']}), the Taylor series of sin r / r and cos r in r^2 to the first term below 2^-{2 * dw['bits']} at",
        "   |r| = 0.8, the quadrant of k selected by products with exact 0 and 1; above the bound the libm values */",
    ]


def _sincos(e: Emitter, dw: dict, x: str, s: tuple[str, str], c: tuple[str, str]) -> None:
    """Statements assigning s, c = sin x, cos x as hi + lo (see :func:`_sincos_comment`), in a block of their own."""
    T, lit = e.scalar, e.lit
    one, two = lit("1.0"), lit("2.0")
    fabs, floor, sin, cos = dw["fabs"], dw["floor"], dw["sin_fn"], dw["cos_fn"]
    e.open()
    e.emit("int j;")
    e.emit(f"const {T} big = ({T})({fabs}({x}) > {dw['bound']});")
    e.emit(f"const {T} xr = {x} * ({one} - big);")
    e.emit(f"const {T} k = {floor}(xr * {dw['two_over_pi']} + {lit('0.5')});")
    e.emit(f"const {T} q = k - {lit('4.0')} * {floor}({lit('0.25')} * k);")
    e.emit(f"const {T} b = {floor}({lit('0.5')} * q); /* q is 2 or 3 */")
    e.emit(f"const {T} a = q - {two} * b; /* q is odd */")
    e.emit(f"const {T} s_sign = ({one} - {two} * b) * ({one} - big);")
    e.emit(f"const {T} c_sign = ({one} - {two} * (a + b - {two} * a * b)) * ({one} - big); /* q is 1 or 2 */")
    e.emit(f"const {T} nk = -k;")
    for name in ("r", "z", "sr", "cr", "acc"):
        e.emit(f"{T} {name}_h;")
        e.emit(f"{T} {name}_l;")
    e.emit(f"r_h = xr - k * {dw['p1']};")
    e.emit(f"r_l = {lit('0.0')};")
    e.mul(("z_h", "z_l"), ("nk", lit("0.0")), (dw["p2"], dw["p3"]))
    e.add(("r_h", "r_l"), ("r_h", "r_l"), ("z_h", "z_l"))
    e.mul(("z_h", "z_l"), ("r_h", "r_l"), ("r_h", "r_l"))
    for out, tab, size in (("sr", dw["sin_table"], len(dw["sin"])), ("cr", dw["cos_table"], len(dw["cos"]))):
        e.emit(f"acc_h = {tab}[{size - 1}][0];")
        e.emit(f"acc_l = {tab}[{size - 1}][1];")
        e.open(f"for (j = {size - 2}; j >= 0; --j)")
        e.mul(("acc_h", "acc_l"), ("acc_h", "acc_l"), ("z_h", "z_l"))
        e.add(("acc_h", "acc_l"), ("acc_h", "acc_l"), (f"{tab}[j][0]", f"{tab}[j][1]"))
        e.close()
        if out == "sr":
            e.mul(("sr_h", "sr_l"), ("r_h", "r_l"), ("acc_h", "acc_l"))
        else:
            e.emit("cr_h = acc_h;")
            e.emit("cr_l = acc_l;")
    e.emit(f"{s[0]} = s_sign * (({one} - a) * sr_h + a * cr_h) + big * {sin}({x});")
    e.emit(f"{s[1]} = s_sign * (({one} - a) * sr_l + a * cr_l);")
    e.emit(f"{c[0]} = c_sign * (({one} - a) * cr_h + a * sr_h) + big * {cos}({x});")
    e.emit(f"{c[1]} = c_sign * (({one} - a) * cr_l + a * sr_l);")
    e.close()


def _minv(e: Emitter, dw: dict, n: int) -> None:
    """nu = M^-1 p_b, rounded once: Dot2 with the entries split at generation time (printed as literals, the zero
    entries left out) and each column of p_b split once at run time; straight-line code."""
    T = e.scalar
    for j in range(n):
        x1, x2 = e.split(f"h[{j}]")
        e.emit(f"const {T} x1_{j} = {x1};")
        e.emit(f"const {T} x2_{j} = {x2};")
    rows = [dw["minv"][i * n : (i + 1) * n] for i in range(n)]
    for i, row in enumerate(rows):
        terms = [(j, m) for j, m in enumerate(row) if float(m[0].rstrip("f")) != 0.0]
        if not terms:
            e.emit(f"nu[{i}] = {e.lit('0.0')};")
            continue
        e.open()
        e.emit(f"{T} s = {e.lit('0.0')};")
        e.emit(f"{T} err = {e.lit('0.0')};")
        for j, (hi, lo, m1, m2) in terms:
            e.open()
            e.emit(f"const {T} pr = {hi} * h[{j}];")
            e.emit(f"const {T} t = s + pr;")
            e.emit(f"const {T} z = t - s;")
            product_error = f"(((({m1}) * x1_{j} - pr) + ({m1}) * x2_{j}) + ({m2}) * x1_{j}) + ({m2}) * x2_{j}"
            e.emit(f"err += ((s - (t - z)) + (pr - z)) + (({product_error}) + (({lo}) * h[{j}] + ({hi}) * l[{j}]));")
            e.emit("s = t;")
            e.close()
        e.emit(f"nu[{i}] = s + err;")
        e.close()
