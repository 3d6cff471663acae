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
