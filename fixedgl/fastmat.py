"""Matrix calls on plain Python floats, bit-identical to matrices.py's float32 numpy code.

A matrix here is a tuple of 16 floats, M[row, col] at 4 * row + col, each exactly a
float32. Every float32 operation of Mesa's m_matrix.c is done in double and rounded
to float32 (struct's 'f' packing): for +, - and * of two float32 values the double
result rounded once is the float32 result (double has more than 2 * 24 + 2 bits), and
an operation whose exact result is a float32 (a product by 0 or 1, a sum with a zero)
needs no rounding at all. Rounding many values costs one struct call, so each step of
a product is rounded for all of its entries at once.

A translate changes one column and an axis rotation two, as Mesa's matmul34 on
those matrices computes them; other products go through `mul`, the whole matmul4 /
matmul34. tests/test_fastmat.py checks each against matrices.py's numpy versions.
"""
from array import array
import math
import struct

IDENTITY = (1.0, 0.0, 0.0, 0.0,
            0.0, 1.0, 0.0, 0.0,
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0)

_S = {n: struct.Struct(f"{n}f") for n in (1, 3, 4, 6, 9, 12, 16, 18)}
_P3, _U3 = _S[3].pack, _S[3].unpack
_P6, _U6 = _S[6].pack, _S[6].unpack
_P9, _U9 = _S[9].pack, _S[9].unpack
_P12, _U12 = _S[12].pack, _S[12].unpack
_P18, _U18 = _S[18].pack, _S[18].unpack
_P16, _U16 = _S[16].pack, _S[16].unpack
_P1, _U1 = _S[1].pack, _S[1].unpack


def r32(*v):
    """The values rounded to float32 (a value beyond float32's range becomes infinite, as
    a C cast does; struct refuses those, array does not)."""
    s = _S.get(len(v)) or struct.Struct(f"{len(v)}f")
    try:
        return s.unpack(s.pack(*v))
    except OverflowError:
        return tuple(array("f", v))


def f32(x):
    """One value rounded to float32, as a Python float."""
    try:
        return _U1(_P1(x))[0]
    except OverflowError:
        return array("f", (x,))[0]
    except TypeError:
        return array("f", (float(x),))[0]


def from_array(m):
    """A float32 (4, 4) array as a matrix tuple."""
    return tuple(m.reshape(16).tolist())


def column_major(m):
    """The 16 values in glGetFloatv's order."""
    return m[0::4] + m[1::4] + m[2::4] + m[3::4]


def _affine(m):
    return m[12] == 0.0 and m[13] == 0.0 and m[14] == 0.0 and m[15] == 1.0


def _finite(*v):
    return all(x - x == 0.0 for x in v)     # False for NaN and infinities


def translated(m, x, y, z):
    """m times a translation: the last column becomes m[:, 0] x + m[:, 1] y + m[:, 2] z +
    m[:, 3], summed left to right in float32 (Mesa's _math_matrix_translate)."""
    x, y, z = r32(x, y, z)
    if _affine(m) and _finite(x, y, z):
        # rows 0-2; the bottom row's 0 x + 0 y + 0 z + 1 is 1 exactly
        try:
            p = _U9(_P9(m[0] * x, m[4] * x, m[8] * x, m[1] * y, m[5] * y, m[9] * y,
                        m[2] * z, m[6] * z, m[10] * z))
            s = _U3(_P3(p[0] + p[3], p[1] + p[4], p[2] + p[5]))
            s = _U3(_P3(s[0] + p[6], s[1] + p[7], s[2] + p[8]))
            s = _U3(_P3(s[0] + m[3], s[1] + m[7], s[2] + m[11]))
        except OverflowError:
            return _translated_general(m, x, y, z)
        return (m[0], m[1], m[2], s[0], m[4], m[5], m[6], s[1],
                m[8], m[9], m[10], s[2], m[12], m[13], m[14], m[15])
    return _translated_general(m, x, y, z)


def _translated_general(m, x, y, z):
    p = r32(*(m[4 * r + c] * v for c, v in enumerate((x, y, z)) for r in range(4)))
    s = r32(*(p[r] + p[4 + r] for r in range(4)))
    s = r32(*(s[r] + p[8 + r] for r in range(4)))
    s = r32(*(s[r] + m[4 * r + 3] for r in range(4)))
    return (m[0], m[1], m[2], s[0], m[4], m[5], m[6], s[1],
            m[8], m[9], m[10], s[2], m[12], m[13], m[14], s[3])


def scaled(m, x, y, z):
    """m with its first three columns times x, y and z in float32 (_math_matrix_scale)."""
    x, y, z = r32(x, y, z)
    try:
        r = _U12(_P12(m[0] * x, m[1] * y, m[2] * z, m[4] * x, m[5] * y, m[6] * z,
                      m[8] * x, m[9] * y, m[10] * z, m[12] * x, m[13] * y, m[14] * z))
    except OverflowError:
        r = tuple(array("f", (m[0] * x, m[1] * y, m[2] * z, m[4] * x, m[5] * y, m[6] * z,
                              m[8] * x, m[9] * y, m[10] * z, m[12] * x, m[13] * y, m[14] * z)))
    return (r[0], r[1], r[2], m[3], r[3], r[4], r[5], m[7],
            r[6], r[7], r[8], m[11], r[9], r[10], r[11], m[15])


def _gen_mul(rows):
    """Straight-line code for a product of `rows` rows (4: matmul4, 3: matmul34)."""
    n = 4 * rows
    terms = 3 if rows == 3 else 4
    prods = ", ".join(f"a{4 * (i // 4) + t} * b{4 * t + i % 4}" for t in range(terms) for i in range(n))
    lines = [f"def f(a, b, P=_S[{n * terms}].pack, U=_S[{n * terms}].unpack, P2=_S[{n}].pack, U2=_S[{n}].unpack):",
             "    " + ", ".join(f"a{i}" for i in range(16)) + " = a",
             "    " + ", ".join(f"b{i}" for i in range(16)) + " = b",
             f"    p = U(P({prods}))",
             "    s = U2(P2(" + ", ".join(f"p[{i}] + p[{n + i}]" for i in range(n)) + "))",
             "    s = U2(P2(" + ", ".join(f"s[{i}] + p[{2 * n + i}]" for i in range(n)) + "))"]
    if rows == 4:
        lines.append("    return U2(P2(" + ", ".join(f"s[{i}] + p[{3 * n + i}]" for i in range(n)) + "))")
    else:
        lines.append("    t = _U3(_P3(s[3] + a3, s[7] + a7, s[11] + a11))")
        lines.append("    return (s[0], s[1], s[2], t[0], s[4], s[5], s[6], t[1], s[8], s[9], s[10], t[2],"
                     " 0.0, 0.0, 0.0, 1.0)")
    ns = {"_S": _S, "_U3": _U3, "_P3": _P3}
    exec("\n".join(lines), ns)
    return ns["f"]


_S.update({n: struct.Struct(f"{n}f") for n in (36, 64)})
_MUL4, _MUL34 = _gen_mul(4), _gen_mul(3)


def mul(a, b):
    """a b as matrices.mul computes it: Mesa's matmul4, or matmul34 when both are affine
    (their bottom rows 0 0 0 1: the products with b's bottom row are left out)."""
    try:
        if a[12] == 0.0 and a[13] == 0.0 and a[14] == 0.0 and a[15] == 1.0 and \
                b[12] == 0.0 and b[13] == 0.0 and b[14] == 0.0 and b[15] == 1.0:
            return _MUL34(a, b)
        return _MUL4(a, b)
    except OverflowError:
        return _mul_slow(a, b)


def mul4(a, b):
    """a b as Mesa's matmul4 always (glMultMatrix, whose product Mesa flags general)."""
    try:
        return _MUL4(a, b)
    except OverflowError:
        return _mul_slow(a, b, True)


def _mul_slow(a, b, general=False):
    """mul with each step through r32 (values beyond float32's range become infinite)."""
    rows = 3 if not general and _affine(a) and _affine(b) else 4
    n = 4 * rows
    p0 = r32(*(a[i & ~3] * b[i & 3] for i in range(n)))
    p1 = r32(*(a[(i & ~3) + 1] * b[4 + (i & 3)] for i in range(n)))
    p2 = r32(*(a[(i & ~3) + 2] * b[8 + (i & 3)] for i in range(n)))
    s = r32(*(p0[i] + p1[i] for i in range(n)))
    s = r32(*(s[i] + p2[i] for i in range(n)))
    if rows == 3:
        last = r32(s[3] + a[3], s[7] + a[7], s[11] + a[11])
        return (s[0], s[1], s[2], last[0], s[4], s[5], s[6], last[1],
                s[8], s[9], s[10], last[2], 0.0, 0.0, 0.0, 1.0)
    p3 = r32(*(a[(i & ~3) + 3] * b[12 + (i & 3)] for i in range(n)))
    return r32(*(s[i] + p3[i] for i in range(n)))


# ---- rotations --------------------------------------------------------------------------

def _libm():
    """The C library's sinf and cosf, as matrices._libm (Mesa calls them)."""
    try:
        import ctypes
        import ctypes.util
        m = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
        for fn in (m.sinf, m.cosf):
            fn.restype, fn.argtypes = ctypes.c_float, [ctypes.c_float]
        return m.sinf, m.cosf
    except (OSError, AttributeError):
        return math.sin, math.cos


_SINF, _COSF = _libm()
_SINCOS = {}        # float32 angle in degrees -> (sinf, cosf) of it in radians, as float32
_SINCOS_MAX = 4096


def sincos(angle):
    """(s, c) of a float32 angle in degrees as matrices._sinf_cosf gives them."""
    sc = _SINCOS.get(angle)
    if sc is None:
        a = f32(angle * math.pi / 180.0)
        if not math.isfinite(a):
            sc = (math.nan, math.nan)
        else:
            sc = r32(_SINF(a), _COSF(a))
        if len(_SINCOS) >= _SINCOS_MAX:
            _SINCOS.clear()
        _SINCOS[angle] = sc
    return sc


def rotated(m, angle, x, y, z):
    """m times Mesa's rotation matrix, or m itself where Mesa leaves it unchanged."""
    angle, x, y, z = r32(angle, x, y, z)
    if angle == 0:
        return m
    s, c = sincos(angle)
    if x == 0 and y == 0 and z != 0:
        if z < 0:
            s = -s
        return _rot2(m, 0, 1, 2, (c, -s, 0.0, 0.0, s, c, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0))
    if x == 0 and z == 0 and y != 0:
        if y < 0:
            s = -s
        return _rot2(m, 0, 2, 1, (c, 0.0, s, 0.0, 0.0, 1.0, 0.0, 0.0, -s, 0.0, c, 0.0, 0.0, 0.0, 0.0, 1.0))
    if y == 0 and z == 0 and x != 0:
        if x < 0:
            s = -s
        return _rot2(m, 1, 2, 0, (1.0, 0.0, 0.0, 0.0, 0.0, c, -s, 0.0, 0.0, s, c, 0.0, 0.0, 0.0, 0.0, 1.0))
    r = _general_rotation(s, c, x, y, z)
    return m if r is None else mul(m, r)


def _rot2(m, i, j, k, R):
    """m R for an axis rotation R (a tuple as the others) about axis k, which mixes
    columns i and j. Summed as matrices.mul sums the product (Mesa's matmul34), left to
    right over R's rows; the columns k and 3 hold only products by R's zeros and ones
    and sums with zeros, which are exact, so only columns i and j round."""
    if not _affine(m):
        return mul(m, R)
    a0, a1, a2 = R[i], R[4 + i], R[8 + i]
    b0, b1, b2 = R[j], R[4 + j], R[8 + j]
    m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11 = m[:12]
    try:
        t = _U18(_P18(m0 * a0, m4 * a0, m8 * a0, m0 * b0, m4 * b0, m8 * b0,
                      m1 * a1, m5 * a1, m9 * a1, m1 * b1, m5 * b1, m9 * b1,
                      m2 * a2, m6 * a2, m10 * a2, m2 * b2, m6 * b2, m10 * b2))
        s = _U6(_P6(t[0] + t[6], t[1] + t[7], t[2] + t[8], t[3] + t[9], t[4] + t[10], t[5] + t[11]))
        s = _U6(_P6(s[0] + t[12], s[1] + t[13], s[2] + t[14], s[3] + t[15], s[4] + t[16], s[5] + t[17]))
    except OverflowError:
        return mul(m, R)
    out = [0.0] * 12
    c0, c1, c2 = R[k], R[4 + k], R[8 + k]
    out[k] = (m0 * c0 + m1 * c1) + m2 * c2
    out[4 + k] = (m4 * c0 + m5 * c1) + m6 * c2
    out[8 + k] = (m8 * c0 + m9 * c1) + m10 * c2
    out[3] = ((m0 * 0.0 + m1 * 0.0) + m2 * 0.0) + m3
    out[7] = ((m4 * 0.0 + m5 * 0.0) + m6 * 0.0) + m7
    out[11] = ((m8 * 0.0 + m9 * 0.0) + m10 * 0.0) + m11
    out[i], out[4 + i], out[8 + i] = s[0], s[1], s[2]
    out[j], out[4 + j], out[8 + j] = s[3], s[4], s[5]
    return (*out, 0.0, 0.0, 0.0, 1.0)


def _general_rotation(s, c, x, y, z):
    """Mesa's rotation matrix about a general axis, as a tuple, or None where its axis is
    too short (matrices._rotation's else branch, computed the same way)."""
    mag = f32(math.sqrt(f32(f32(f32(x * x) + f32(y * y)) + f32(z * z))))
    if mag <= 1.0e-4:       # NaN goes on, as in Mesa
        return None
    x, y, z = r32(x / mag, y / mag, z / mag)
    one_c = f32(1.0 - c)
    xs, ys, zs = r32(x * s, y * s, z * s)
    xx, yy, zz, xy, yz, zx = r32(x * x, y * y, z * z, x * y, y * z, z * x)
    a = r32(one_c * xx, one_c * xy, one_c * zx, one_c * xy, one_c * yy, one_c * yz,
            one_c * zx, one_c * yz, one_c * zz)
    r = r32(a[0] + c, a[1] - zs, a[2] + ys, a[3] + zs, a[4] + c, a[5] - xs, a[6] - ys, a[7] + xs, a[8] + c)
    return (r[0], r[1], r[2], 0.0, r[3], r[4], r[5], 0.0, r[6], r[7], r[8], 0.0, 0.0, 0.0, 0.0, 1.0)


# ---- what the draw path derives from a matrix ------------------------------------------

_P9B = _S[9].pack
_FLT_MAX = 3.4028234663852886e38


def column_major_bytes(m):
    """The matrix as a float32 mat4 uniform's bytes (column major)."""
    return _P16(*column_major(m))


def normal_matrix(m):
    """lighting._normal_matrix for an affine matrix tuple: (the normal matrix's rows as
    float32 bytes, the rescale factor), or None for a projective one (that path
    inverts by Gaussian elimination: use lighting's)."""
    if not _affine(m):
        return None
    a, b, c, _, d, e, f, _, g, h, i = m[:11]
    A, B, C = e * i - f * h, f * g - d * i, d * h - e * g
    det = a * A + b * B + c * C
    if not abs(det) >= 1e-25 or not math.isfinite(det):
        inv = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
    else:
        r = 1.0 / det
        v = (A * r, (c * h - b * i) * r, (b * f - c * e) * r,
             B * r, (a * i - c * g) * r, (c * d - a * f) * r,
             C * r, (b * g - a * h) * r, (a * e - b * d) * r)
        if not all(math.isfinite(x) for x in v):
            inv = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
        else:
            inv = v
    t = (inv[0], inv[3], inv[6], inv[1], inv[4], inv[7], inv[2], inv[5], inv[8])
    t = r32(*t)
    if not all(-_FLT_MAX <= x <= _FLT_MAX for x in t):   # infinite: sent as the largest float32
        t = [min(max(x, -_FLT_MAX), _FLT_MAX) for x in t]
    rows = _P9B(*t)
    inv = r32(*inv)
    sq = r32(inv[6] * inv[6], inv[7] * inv[7], inv[8] * inv[8])
    f = f32(f32(sq[0] + sq[1]) + sq[2])
    if not f >= 1e-12:
        return rows, 1.0
    scale = f32(1.0 / f32(math.sqrt(f)))
    return rows, scale if math.isfinite(scale) else 1.0


# ---- GLU's matrices (matrices.glu_perspective / glu_look_at on Python floats) -----------

def glu_perspective(fovy, aspect, znear, zfar):
    """matrices.glu_perspective as a matrix tuple (libGLU computes it in double), or None
    where libGLU returns early. Only for Python numbers: numpy scalars keep numpy's types
    there, so they go through matrices.py."""
    radians = fovy / 2 * math.pi / 180
    dz = zfar - znear
    sine = math.sin(radians)
    if dz == 0 or sine == 0 or aspect == 0:
        return None
    cot = math.cos(radians) / sine
    a, b, c, d = r32(cot / aspect, cot, -(zfar + znear) / dz, -2 * znear * zfar / dz)
    return (a, 0.0, 0.0, 0.0, 0.0, b, 0.0, 0.0, 0.0, 0.0, c, d, 0.0, 0.0, -1.0, 0.0)


def _normalized(v):
    sq = r32(v[0] * v[0], v[1] * v[1], v[2] * v[2])
    r = f32(math.sqrt(f32(f32(sq[0] + sq[1]) + sq[2])))
    return v if r == 0 else r32(v[0] / r, v[1] / r, v[2] / r)


def _cross(a, b):
    p = r32(a[1] * b[2], a[2] * b[1], a[2] * b[0], a[0] * b[2], a[0] * b[1], a[1] * b[0])
    return r32(p[0] - p[1], p[2] - p[3], p[4] - p[5])


def glu_look_at(eye, center, up):
    """matrices.glu_look_at (libGLU's float arithmetic) as a matrix tuple."""
    e, c, u = r32(*eye), r32(*center), r32(*up)
    f = _normalized(r32(c[0] - e[0], c[1] - e[1], c[2] - e[2]))
    s = _normalized(_cross(f, u))
    v = _cross(s, f)
    return (s[0], s[1], s[2], 0.0, v[0], v[1], v[2], 0.0, -f[0], -f[1], -f[2], 0.0, 0.0, 0.0, 0.0, 1.0)
