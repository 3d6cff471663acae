"""Matrix stacks and matrix builders, computed as Mesa's m_matrix.c and libGLU do.

A matrix is a float32 numpy array M[row, col]. Mesa works in float32, term by
term from left to right; every builder here does the same operations in the same
order, so glGetFloatv returns Mesa's bits and positions rasterize identically.
"""
import math

import numpy as np

from . import fastmat as _fm

f32 = np.float32
IDENTITY = np.identity(4, dtype=f32)
IDENTITY.flags.writeable = False


_BOTTOM = np.array([0, 0, 0, 1], dtype=f32)


def mul(a, b):
    """a @ b summed left to right in float32, as Mesa's matmul4; for two affine matrices
    (bottom row 0 0 0 1) as its matmul34, which skips the bottom row's terms (this only
    shows where a value is NaN or infinite)."""
    with np.errstate(all="ignore"):
        p = (a[:, 0:1] * b[0:1, :] + a[:, 1:2] * b[1:2, :]) + a[:, 2:3] * b[2:3, :]
        if (a[3] == _BOTTOM).all() and (b[3] == _BOTTOM).all():
            p[:3, 3] += a[:3, 3]
            p[3] = _BOTTOM
            return p
        return p + a[:, 3:4] * b[3:4, :]


def from_column_major(values):
    """The 16 values of glLoadMatrix/glMultMatrix (column major) as M[row, col]."""
    m = np.asarray(values, dtype=np.float64).reshape(-1)
    if m.size != 16:
        raise ValueError("a matrix has 16 values")
    return m.astype(f32).reshape(4, 4).T.copy()


def translated(m, x, y, z):
    x, y, z = f32(x), f32(y), f32(z)
    r = m.copy()
    with np.errstate(all="ignore"):
        r[:, 3] = m[:, 0] * x + m[:, 1] * y + m[:, 2] * z + m[:, 3]
    return r


def scaled(m, x, y, z):
    r = m.copy()
    with np.errstate(all="ignore"):
        r[:, 0] *= f32(x)
        r[:, 1] *= f32(y)
        r[:, 2] *= f32(z)
    return r


def _libm():
    """The C library's sinf and cosf: Mesa calls them, and they are not always the
    correctly rounded result that float32(math.sin(x)) gives (1 ulp off at 13 degrees)."""
    try:
        import ctypes
        import ctypes.util
        m = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
        for fn in (m.sinf, m.cosf):
            fn.restype, fn.argtypes = ctypes.c_float, [ctypes.c_float]
        return m.sinf, m.cosf
    except (OSError, AttributeError):   # no C library to call: correctly rounded instead
        return math.sin, math.cos


_SINF, _COSF = _libm()


def _sinf_cosf(angle):
    a = float(f32(float(f32(angle)) * math.pi / 180.0))
    if not math.isfinite(a):
        return f32("nan"), f32("nan")
    return f32(_SINF(a)), f32(_COSF(a))


def rotation(angle, x, y, z):
    """Mesa's rotation matrix, or None where Mesa leaves the matrix unchanged."""
    with np.errstate(all="ignore"):
        return _rotation(*(f32(v) for v in (angle, x, y, z)))


def _rotation(angle, x, y, z):
    if angle == 0:
        return None
    s, c = _sinf_cosf(angle)
    r = np.identity(4, dtype=f32)
    if x == 0 and y == 0 and z != 0:
        r[0, 0] = r[1, 1] = c
        r[0, 1], r[1, 0] = (s, -s) if z < 0 else (-s, s)
    elif x == 0 and z == 0 and y != 0:
        r[0, 0] = r[2, 2] = c
        r[0, 2], r[2, 0] = (-s, s) if y < 0 else (s, -s)
    elif y == 0 and z == 0 and x != 0:
        r[1, 1] = r[2, 2] = c
        r[1, 2], r[2, 1] = (s, -s) if x < 0 else (-s, s)
    else:
        mag = f32(math.sqrt(f32(f32(x * x) + f32(y * y)) + f32(z * z)))
        if mag <= f32(1.0e-4):      # NaN goes on, as in Mesa
            return None
        x, y, z = x / mag, y / mag, z / mag
        one_c = f32(1) - c
        xs, ys, zs = x * s, y * s, z * s
        r[0, 0] = one_c * (x * x) + c
        r[0, 1] = one_c * (x * y) - zs
        r[0, 2] = one_c * (z * x) + ys
        r[1, 0] = one_c * (x * y) + zs
        r[1, 1] = one_c * (y * y) + c
        r[1, 2] = one_c * (y * z) - xs
        r[2, 0] = one_c * (z * x) - ys
        r[2, 1] = one_c * (y * z) + xs
        r[2, 2] = one_c * (z * z) + c
    return r


def frustum(l, r, b, t, n, f):
    l, r, b, t, n, f = (f32(v) for v in (l, r, b, t, n, f))
    m = np.zeros((4, 4), dtype=f32)
    m[0, 0] = (f32(2) * n) / (r - l)
    m[1, 1] = (f32(2) * n) / (t - b)
    m[0, 2] = (r + l) / (r - l)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -(f32(2) * f * n) / (f - n)
    m[3, 2] = -1
    return m


def ortho(l, r, b, t, n, f):
    l, r, b, t, n, f = (f32(v) for v in (l, r, b, t, n, f))
    m = np.identity(4, dtype=f32)
    m[0, 0] = f32(2) / (r - l)
    m[0, 3] = -(r + l) / (r - l)
    m[1, 1] = f32(2) / (t - b)
    m[1, 3] = -(t + b) / (t - b)
    m[2, 2] = f32(-2) / (f - n)
    m[2, 3] = -(f + n) / (f - n)
    return m


def _gauss_inverse(m):
    """The inverse by Gaussian elimination with partial pivoting in float32, step for
    step as Mesa's util_invert_mat4x4 (its inverse of a general matrix, such as a
    projective shadow matrix); None where a pivot is exactly 0."""
    rows = [[f32(v) for v in m[r]] + [f32(r == c) for c in range(4)] for r in range(4)]
    zero, one = f32(0), f32(1)
    with np.errstate(all="ignore"):
        for k in range(3):                  # eliminate variable k
            for r in range(3, k, -1):       # the largest |pivot| bubbles up
                if abs(rows[r][k]) > abs(rows[r - 1][k]):
                    rows[r], rows[r - 1] = rows[r - 1], rows[r]
            p = rows[k]
            if p[k] == zero:
                return None
            for q in rows[k + 1:]:
                f = q[k] / p[k]
                for c in range(k + 1, 8):
                    if c < 4 or k == 2 or p[c] != zero:     # Mesa skips zero terms first
                        q[c] = q[c] - f * p[c]
        if rows[3][3] == zero:
            return None
        s = one / rows[3][3]
        rows[3][4:] = [v * s for v in rows[3][4:]]
        for k in (2, 1, 0):                 # back substitution
            p, below = rows[k], rows[k + 1]
            mk, s = p[k + 1], one / p[k]
            p[4:] = [s * (p[c] - below[c] * mk) for c in range(4, 8)]
            for q in rows[:k]:
                mq = q[k + 1]
                q[4:] = [q[c] - below[c] * mq for c in range(4, 8)]
    return np.array([r[4:] for r in rows], dtype=f32)


def inverse(m):
    """Mesa's inverse: the identity where the matrix is singular. Never raises."""
    a = m.astype(np.float64)
    with np.errstate(all="ignore"):
        if not np.isfinite(a).all():
            return np.identity(4)
        affine = a[3, 0] == 0 and a[3, 1] == 0 and a[3, 2] == 0 and a[3, 3] == 1
        if not affine:
            g = _gauss_inverse(m)
            return np.identity(4) if g is None or not np.isfinite(g).all() else g.astype(np.float64)
        det = np.linalg.det(a[:3, :3])
        if not abs(det) >= 1e-25:
            return np.identity(4)
        try:
            inv = np.linalg.inv(a)
        except np.linalg.LinAlgError:
            return np.identity(4)
    return inv if np.isfinite(inv).all() else np.identity(4)


def inverse3(m):
    """The upper 3x3 of Mesa's inverse (the normal matrix's transpose), float32 (3,3)."""
    (a, b, c, _), (d, e, f, _), (g, h, i, _), last = m.tolist()
    if last != [0.0, 0.0, 0.0, 1.0]:
        return inverse(m)[:3, :3].astype(f32)
    A, B, C = e * i - f * h, f * g - d * i, d * h - e * g
    det = a * A + b * B + c * C
    if not abs(det) >= 1e-25 or not math.isfinite(det):
        return np.identity(3, dtype=f32)
    r = 1.0 / det
    inv = np.array([[A * r, (c * h - b * i) * r, (b * f - c * e) * r],
                    [B * r, (a * i - c * g) * r, (c * d - a * f) * r],
                    [C * r, (b * g - a * h) * r, (a * e - b * d) * r]])
    return inv.astype(f32) if np.isfinite(inv).all() else np.identity(3, dtype=f32)


class MatrixStack:
    """One of GL's matrix stacks; the top is replaced, never changed in place.

    The stack holds matrix tuples (fastmat: 16 floats, M[row, col] at 4 row + col), which
    the matrix calls compute on directly; `top` is the top as a float32 (4, 4) array,
    made when asked and kept while the top stays the same tuple."""

    __slots__ = ("depth", "items", "_arrays")

    def __init__(self, depth):
        self.depth = depth
        self.items = [_fm.IDENTITY]
        self._arrays = {id(_fm.IDENTITY): (_fm.IDENTITY, IDENTITY)}

    @property
    def t(self):
        """The top as a matrix tuple."""
        return self.items[-1]

    @t.setter
    def t(self, m):
        self.items[-1] = m

    @property
    def top(self):
        t = self.items[-1]
        a = self._arrays.get(id(t))
        if a is None or a[0] is not t:
            if len(self._arrays) >= 64:
                self._arrays.clear()
            arr = np.array(t, dtype=f32).reshape(4, 4)
            arr.flags.writeable = False
            a = self._arrays[id(t)] = (t, arr)
        return a[1]

    @top.setter
    def top(self, m):
        m = np.asarray(m, dtype=f32)
        t = _fm.from_array(m)
        if len(self._arrays) >= 64:
            self._arrays.clear()
        arr = m.copy()
        arr.flags.writeable = False
        self._arrays[id(t)] = (t, arr)
        self.items[-1] = t

    def push(self):
        if len(self.items) >= self.depth:
            return False
        self.items.append(self.items[-1])
        return True

    def pop(self):
        if len(self.items) <= 1:
            return False
        self.items.pop()
        return True


# ---- GLU (libGLU project.c): computed in double (perspective) or float (lookAt)

def glu_perspective(fovy, aspect, znear, zfar):
    """The matrix gluPerspective multiplies by, or None where libGLU returns early."""
    radians = fovy / 2 * math.pi / 180
    dz = zfar - znear
    sine = math.sin(radians)
    if dz == 0 or sine == 0 or aspect == 0:
        return None
    cot = math.cos(radians) / sine
    m = np.identity(4)
    m[0, 0] = cot / aspect
    m[1, 1] = cot
    m[2, 2] = -(zfar + znear) / dz
    m[3, 2] = -1
    m[2, 3] = -2 * znear * zfar / dz
    m[3, 3] = 0
    return m.astype(f32)


def _normalized(v):
    r = f32(math.sqrt(float(f32(f32(v[0] * v[0]) + f32(v[1] * v[1])) + f32(v[2] * v[2]))))
    return v if r == 0 else (v / r).astype(f32)


def _cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]], dtype=f32)


def glu_look_at(eye, center, up):
    """The rotation gluLookAt multiplies by (before its glTranslated(-eye))."""
    forward = _normalized(np.array(center, dtype=f32) - np.array(eye, dtype=f32))
    side = _normalized(_cross(forward, np.array(up, dtype=f32)))
    upv = _cross(side, forward)
    m = np.identity(4, dtype=f32)
    m[0, :3] = side
    m[1, :3] = upv
    m[2, :3] = -forward
    return m


def _glu_invert(m):
    """libGLU's __gluInvertMatrixd: None when singular."""
    try:
        det = np.linalg.det(m)
        if det == 0 or not np.isfinite(det):
            return None
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return None


def glu_project(obj, model, proj, viewport):
    """gluProject with matrices given as M[row, col]; None on failure."""
    v = np.array([obj[0], obj[1], obj[2], 1.0])
    v = proj.astype(np.float64) @ (model.astype(np.float64) @ v)
    if v[3] == 0.0:
        return None
    v = v[:3] / v[3] * 0.5 + 0.5
    return (v[0] * viewport[2] + viewport[0], v[1] * viewport[3] + viewport[1], v[2])


def glu_unproject(win, model, proj, viewport):
    inv = _glu_invert(proj.astype(np.float64) @ model.astype(np.float64))
    if inv is None:
        return None
    vp = np.asarray(viewport, dtype=np.float64)
    with np.errstate(all="ignore"):     # a zero-size viewport gives NaN, as in libGLU
        v = np.array([(win[0] - vp[0]) / vp[2], (win[1] - vp[1]) / vp[3], win[2], 1.0])
        v = inv @ (v * 2 - 1)
        if v[3] == 0.0:
            return None
        return tuple(float(c) for c in v[:3] / v[3])


# ---- Mesa's inverse (m_matrix.c): by the matrix's type, in float32 ------------------

# Mesa's matrix types, and its flags as analyse_from_scratch sets them
_GENERAL, _IDENT, _3D_NO_ROT, _PERSPECTIVE, _2D, _2D_NO_ROT, _3D = range(7)
_ROTATION, _TRANSLATION, _UNIFORM, _SCALE, _GENERAL_3D = 0x2, 0x4, 0x8, 0x10, 0x20
_TINY = f32(1e-6) * f32(1e-6)      # SQ(1e-6F)


def _zeros_where(m, rows_cols):
    return all(m[r, c] == 0 for r, c in rows_cols)


# entries that must be 0 (row, col) and 1 for each of Mesa's masks
_NO_ROT_2D = ((1, 0), (2, 0), (3, 0), (0, 1), (2, 1), (3, 1), (0, 2), (1, 2), (3, 2), (2, 3))
_ONLY_2D = ((2, 0), (3, 0), (2, 1), (3, 1), (0, 2), (1, 2), (3, 2), (2, 3))
_NO_ROT_3D = ((1, 0), (2, 0), (3, 0), (0, 1), (2, 1), (3, 1), (0, 2), (1, 2), (3, 2))
_PERSP = ((1, 0), (2, 0), (3, 0), (0, 1), (2, 1), (3, 1), (0, 3), (1, 3), (3, 3))


def _sq(v):
    return v * v


def _scaled_axes(c1, c2, c3):
    """Mesa's uniform-or-general scale test over three squared lengths (or scales)."""
    if _sq(c1 - c2) < _TINY and _sq(c1 - c3) < _TINY:
        return _UNIFORM if _sq(c1 - f32(1)) > _TINY else 0
    return _SCALE


def analyse(m):
    """(type, flags) of the float32 matrix m as Mesa's analyse_from_scratch finds them."""
    one = f32(1)
    flags = 0 if m[0, 3] == 0 and m[1, 3] == 0 and m[2, 3] == 0 else _TRANSLATION
    bottom = m[3, 0] == 0 and m[3, 1] == 0 and m[3, 2] == 0 and m[3, 3] == one
    if bottom and m[2, 2] == one and _zeros_where(m, _ONLY_2D):
        if _zeros_where(m, _NO_ROT_2D):
            if (m[0, 0] == one and m[1, 1] == one and m[0, 1] == 0 and m[1, 0] == 0
                    and not flags):
                return _IDENT, flags
            return _2D_NO_ROT, flags | (0 if m[0, 0] == one and m[1, 1] == one else _SCALE)
        mm = m[0, 0] * m[0, 0] + m[1, 0] * m[1, 0]
        m4m4 = m[0, 1] * m[0, 1] + m[1, 1] * m[1, 1]
        mm4 = m[0, 0] * m[0, 1] + m[1, 0] * m[1, 1]
        if _sq(mm - one) > _TINY or _sq(m4m4 - one) > _TINY:
            flags |= _SCALE
        return _2D, flags | (_GENERAL_3D if _sq(mm4) > _TINY else _ROTATION)
    if bottom and _zeros_where(m, _NO_ROT_3D):
        return _3D_NO_ROT, flags | _scaled_axes(m[0, 0], m[1, 1], m[2, 2])
    if bottom:
        c = [m[0, j] * m[0, j] + m[1, j] * m[1, j] + m[2, j] * m[2, j] for j in range(3)]
        flags |= _scaled_axes(*c)
        d1 = m[0, 0] * m[0, 1] + m[1, 0] * m[1, 1] + m[2, 0] * m[2, 1]
        if _sq(d1) < _TINY:
            a, b = m[:3, 0], m[:3, 1]
            cp = (a[1] * b[2] - a[2] * b[1] - m[0, 2], a[2] * b[0] - a[0] * b[2] - m[1, 2],
                  a[0] * b[1] - a[1] * b[0] - m[2, 2])
            flags |= _ROTATION if cp[0] * cp[0] + cp[1] * cp[1] + cp[2] * cp[2] < _TINY else _GENERAL_3D
        else:
            flags |= _GENERAL_3D
        return _3D, flags
    if _zeros_where(m, _PERSP) and m[3, 2] == -one:
        return _PERSPECTIVE, flags
    return _GENERAL, flags


def _diagonal_inverse(m, n, flags):
    """invert_matrix_3d_no_rot (n = 3) and invert_matrix_2d_no_rot (n = 2)."""
    if any(m[i, i] == 0 for i in range(n)):
        return None
    out = np.identity(4, dtype=f32)
    for i in range(n):
        out[i, i] = f32(1) / m[i, i]
        if flags & _TRANSLATION:
            out[i, 3] = -(m[i, 3] * out[i, i])
    return out


def _translation_part(m, out):
    for r in range(3):
        out[r, 3] = -(m[0, 3] * out[r, 0] + m[1, 3] * out[r, 1] + m[2, 3] * out[r, 2])


def _general_3d_inverse(m):
    """invert_matrix_3d_general: the adjugate over the determinant, its six terms summed
    as positive and negative parts."""
    pos = neg = f32(0)
    for t in (m[0, 0] * m[1, 1] * m[2, 2], m[1, 0] * m[2, 1] * m[0, 2], m[2, 0] * m[0, 1] * m[1, 2],
              -m[2, 0] * m[1, 1] * m[0, 2], -m[1, 0] * m[0, 1] * m[2, 2], -m[0, 0] * m[2, 1] * m[1, 2]):
        if t >= 0:
            pos += t
        else:
            neg += t
    det = pos + neg
    if abs(det) < f32(1e-25):
        return None
    det = f32(1) / det
    out = np.identity(4, dtype=f32)
    for r in range(3):
        for c in range(3):
            # the cofactor of (c, r): the 2 x 2 minor without row c and column r
            (r0, r1), (c0, c1) = [k for k in range(3) if k != c], [k for k in range(3) if k != r]
            minor = m[r0, c0] * m[r1, c1] - m[r1, c0] * m[r0, c1]
            out[r, c] = (minor if (r + c) % 2 == 0 else -minor) * det
    _translation_part(m, out)
    return out


def _affine_inverse(m, flags):
    """invert_matrix_3d: transposes (and scales) an angle-preserving matrix."""
    if flags & (_SCALE | _GENERAL_3D):
        return _general_3d_inverse(m)
    out = np.identity(4, dtype=f32)
    if flags & _UNIFORM:
        scale = m[0, 0] * m[0, 0] + m[0, 1] * m[0, 1] + m[0, 2] * m[0, 2]
        if scale == 0:
            return None
        out[:3, :3] = (f32(1) / scale) * m[:3, :3].T
    elif flags & _ROTATION:
        out[:3, :3] = m[:3, :3].T
    else:
        out[:3, 3] = -m[:3, 3]
        return out
    if flags & _TRANSLATION:
        _translation_part(m, out)
    return out


def mesa_inverse(m):
    """Mesa's m->inv of the float32 matrix m (what it transforms clip planes, texgen eye
    planes and glRasterPos normals by), bit for bit, for the type analyse_from_scratch
    gives it; the identity where that inverse fails. NaN and infinity go through as in
    Mesa. (Mesa's type also keeps flags of the glScale, glRotate... calls since the last
    glLoadMatrix or glMultMatrix: then it may take another of these formulas, which
    differ in the last bits.)"""
    m = np.asarray(m, dtype=f32)
    key = m.tobytes()
    if _LAST_INVERSE[0] == key:
        return _LAST_INVERSE[1].copy()
    with np.errstate(all="ignore"):
        kind, flags = analyse(m)
        if kind == _IDENT:
            out = np.identity(4, dtype=f32)
        elif kind == _3D_NO_ROT:
            out = _diagonal_inverse(m, 3, flags)
        elif kind == _2D_NO_ROT:
            out = _diagonal_inverse(m, 2, flags)
        elif kind in (_2D, _3D):
            out = _affine_inverse(m, flags)
        else:
            out = _gauss_inverse(m)
    out = np.identity(4, dtype=f32) if out is None else out
    _LAST_INVERSE[:] = key, out.copy()
    return out


_LAST_INVERSE = [None, None]


def transform_vector(v, m):
    """Mesa's _mesa_transform_vector: the row vector v times m, float32, summed left to
    right (clip and texgen eye planes times the inverse modelview)."""
    v = np.asarray(v, dtype=f32)
    with np.errstate(all="ignore"):
        return np.array([v[0] * m[0, j] + v[1] * m[1, j] + v[2] * m[2, j] + v[3] * m[3, j] for j in range(4)],
                        dtype=f32)
