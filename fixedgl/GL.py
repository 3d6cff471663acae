"""OpenGL 1.x entry points with PyOpenGL's names, call forms and enum values.

Thin functions over the current context's State (state.py). A function that sets
a GL error raises GLError while fixedgl.ERROR_CHECKING is on; between glBegin and
glEnd the check waits for glEnd, as PyOpenGL's does.
"""
import numpy as np

import fixedgl as _pkg
from . import matrices as _mx
from .enums import GL as _ENUMS
from .errors import GLError
from .state import State as _State

globals().update(_ENUMS)

_s = None          # the current State
_va = None         # its recorder's vertex append
_unchecked = False  # between glBegin and glEnd as PyOpenGL counts them: no error checks


def _bind(state):
    global _s, _va, _unchecked
    _s = state
    _va = state.rec.V.append
    _unchecked = False


_bind(_State())


def _check(e, fn):
    if e and _pkg.ERROR_CHECKING and not _unchecked:
        # PyOpenGL raises what glGetError returns (the first recorded code) and so consumes it
        e, _s.error = _s.error or e, 0
        raise GLError(e, fn)


def _inside():
    """True between glBegin and glEnd, where Mesa answers every non-vertex call with
    GL_INVALID_OPERATION before looking at its arguments."""
    return _s.rec.mode is not None and bool(_s.fail(GL_INVALID_OPERATION))


# ---- glBegin / glEnd and vertex attributes ------------------------------------

def glBegin(mode):
    """As PyOpenGL's: checking stops here even when glBegin fails, until glEnd."""
    global _unchecked
    _unchecked = True
    _s.begin(mode)


def glEnd():
    global _unchecked
    _unchecked = False
    _check(_s.end() or _s.error, glEnd)


def glVertex3f(x, y, z):
    _va((x, y, z, 1.0))


def glVertex2f(x, y):
    _va((x, y, 0.0, 1.0))


def glVertex4f(x, y, z, w):
    _va((x, y, z, w))


def glVertex2fv(v):
    _va((v[0], v[1], 0.0, 1.0))


def glVertex3fv(v):
    _va((v[0], v[1], v[2], 1.0))


def glVertex4fv(v):
    _va((v[0], v[1], v[2], v[3]))


def glNormal3f(x, y, z):
    _s.set_normal(x, y, z)


def glNormal3fv(v):
    _s.set_normal(v[0], v[1], v[2])


def glColor3f(r, g, b):
    _s.set_color(r, g, b, 1.0)


def glColor4f(r, g, b, a):
    _s.set_color(r, g, b, a)


def glColor3fv(v):
    _s.set_color(v[0], v[1], v[2], 1.0)


def glColor4fv(v):
    _s.set_color(v[0], v[1], v[2], v[3])


def glTexCoord2f(s, t):
    _s.set_texcoord(s, t, 0.0, 1.0)


# Integer colour and normal components map to [-1, 1] or [0, 1] as Mesa's
# BYTE_TO_FLOAT and friends do.
_NORM = {
    "b": lambda c: (2.0 * c + 1.0) / 255.0, "s": lambda c: (2.0 * c + 1.0) / 65535.0,
    "i": lambda c: (2.0 * c + 1.0) / 4294967295.0, "ub": lambda c: c / 255.0,
    "us": lambda c: c / 65535.0, "ui": lambda c: c / 4294967295.0,
}
_POS_TYPES = ("d", "f", "i", "s")


def _define(name, fn):
    fn.__name__ = fn.__qualname__ = name
    globals().setdefault(name, fn)


def _vertex(n):
    fill = (0.0, 0.0, 0.0, 1.0)[n:]

    def f(*c):
        _va(tuple(c) + fill)

    def fv(v):
        _va(tuple(v[i] for i in range(n)) + fill)
    return f, fv


def _attr(setter, n, default, conv=None):
    def f(*c):
        c = tuple(c) if conv is None else tuple(conv(x) for x in c)
        getattr(_s, setter)(*(c + default[n:]))

    def fv(v):
        f(*(v[i] for i in range(n)))
    return f, fv


for _n in (2, 3, 4):
    for _t in _POS_TYPES:
        _f, _fv = _vertex(_n)
        _define(f"glVertex{_n}{_t}", _f)
        _define(f"glVertex{_n}{_t}v", _fv)
for _t in ("b", "d", "f", "i", "s"):
    _f, _fv = _attr("set_normal", 3, (), _NORM.get(_t) if _t in "bsi" else None)
    _define(f"glNormal3{_t}", _f)
    _define(f"glNormal3{_t}v", _fv)
for _n in (3, 4):
    for _t in ("b", "d", "f", "i", "s", "ub", "ui", "us"):
        _f, _fv = _attr("set_color", _n, (1.0, 1.0, 1.0, 1.0), _NORM.get(_t))
        _define(f"glColor{_n}{_t}", _f)
        _define(f"glColor{_n}{_t}v", _fv)
for _n in (1, 2, 3, 4):
    for _t in _POS_TYPES:
        _f, _fv = _attr("set_texcoord", _n, (0.0, 0.0, 0.0, 1.0))
        _define(f"glTexCoord{_n}{_t}", _f)
        _define(f"glTexCoord{_n}{_t}v", _fv)


# ---- state calls ------------------------------------------------------------------

def _call(name, method, *pre):
    """A thin entry point: call the State method, raise on the error it sets."""
    def f(*args):
        e = GL_INVALID_OPERATION if _inside() else getattr(_s, method)(*pre, *args)
        if e:
            _check(e, f)
    _define(name, f)


for _name, _method, _pre in [
    ("glMatrixMode", "set_matrix_mode", ()),
    ("glLoadIdentity", "load_identity", ()), ("glPushMatrix", "push_matrix", ()),
    ("glPopMatrix", "pop_matrix", ()), ("glTranslatef", "translate", ()),
    ("glTranslated", "translate", ()), ("glScalef", "scale", ()), ("glScaled", "scale", ()),
    ("glRotatef", "rotate", ()), ("glRotated", "rotate", ()), ("glFrustum", "frustum", ()),
    ("glOrtho", "ortho", ()), ("glShadeModel", "set_shade_model", ()),
    ("glPointSize", "set_point_size", ()), ("glLineWidth", "set_line_width", ()),
    ("glPolygonMode", "set_polygon_mode", ()), ("glCullFace", "set_cull_face", ()),
    ("glFrontFace", "set_front_face", ()), ("glDepthFunc", "set_depth_func", ()),
    ("glDepthMask", "set_depth_mask", ()), ("glColorMask", "set_color_mask", ()),
    ("glClearColor", "set_clear_color", ()), ("glClearDepth", "set_clear_depth", ()),
    ("glClearStencil", "set_clear_stencil", ()), ("glViewport", "set_viewport", ()),
    ("glScissor", "set_scissor", ()), ("glClear", "clear", ()), ("glFinish", "finish", ()),
]:
    _call(_name, _method, *_pre)


def glDisable(cap):
    e = GL_INVALID_OPERATION if _inside() else _s.enable(cap, False)
    if e:
        _check(e, glDisable)


def glEnable(cap):
    e = GL_INVALID_OPERATION if _inside() else _s.enable(cap, True)
    if e:
        _check(e, glEnable)


glClearDepthf = glClearDepth


def glFlush():
    e = _s.finish()
    if e:
        _check(e, glFlush)
    from . import context
    ctx = context.current()
    if ctx is not None and not ctx.double:
        ctx.present()


def glIsEnabled(cap):
    if _inside():
        return 0
    v = _s.is_enabled(cap)
    _check(_s.error, glIsEnabled)
    return int(v)


def _matrix_arg(m):
    """16 values, column major; anything else raises ValueError before GL sees it, as PyOpenGL."""
    try:
        return _mx.from_column_major(m)
    except (ValueError, TypeError):
        raise ValueError(f"Expected 16 matrix values, got {m!r}") from None


def glLoadMatrixf(m):
    m = _matrix_arg(m)
    _check(GL_INVALID_OPERATION if _inside() else _s.load_matrix(m), glLoadMatrixf)


def glMultMatrixf(m):
    m = _matrix_arg(m)
    _check(GL_INVALID_OPERATION if _inside() else _s.mult_matrix(m), glMultMatrixf)


glLoadMatrixd, glMultMatrixd = glLoadMatrixf, glMultMatrixf

_HINTS = (GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
          GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT)


def glHint(target, mode):
    if _inside():
        return
    if target not in _HINTS or mode not in (GL_DONT_CARE, GL_FASTEST, GL_NICEST):
        _check(_s.fail(GL_INVALID_ENUM), glHint)


def glGetError():
    return _s.get_error()


# ---- queries ------------------------------------------------------------------------

_MATRICES = (GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX)
# Values Mesa's glGetIntegerv maps from [-1, 1] to the integer range (its FLOAT_TO_INT);
# other float state is rounded (IROUND). Lighting may add its colours here.
INT_NORMALIZED = set(_MATRICES) | {GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_COLOR_CLEAR_VALUE,
                                   GL_DEPTH_CLEAR_VALUE, GL_DEPTH_RANGE, GL_LIGHT_MODEL_AMBIENT}
_INT_MIN = -2147483648.0


def _as_int(a, pname):
    """Float state as Mesa's glGetIntegerv returns it (x86 conversions: overflow and NaN
    give INT_MIN for FLOAT_TO_INT; lroundf wraps to 32 bits, or 0 past 64)."""
    with np.errstate(invalid="ignore", over="ignore"):
        if pname not in (GL_DEPTH_CLEAR_VALUE, GL_DEPTH_RANGE):   # Mesa holds these in double
            a = a.astype(np.float32).astype(np.float64)
        if pname in INT_NORMALIZED:
            v = np.trunc(a * 2147483647.0)
            return np.where((v >= _INT_MIN) & (v <= 2147483647.0), v, _INT_MIN).astype(np.int32)
        r = np.sign(a) * np.floor(np.abs(a) + 0.5)
        r = np.where(np.abs(r) < 2.0 ** 63, r, 0.0)
        return (r.astype(np.int64) & 0xFFFFFFFF).astype(np.uint32).view(np.int32)


def _getter(name, dtype):
    def f(pname):
        v = _s.get(pname)
        if v is None:
            _check(_s.error, f)
            return None
        a = np.array(v, dtype=np.float64)
        if dtype == np.int32:
            a = _as_int(a, pname)
        elif dtype == np.uint8:
            a = (a != 0).astype(np.uint8)
        else:
            a = a.astype(dtype)
        if pname in _MATRICES:
            return a.reshape(4, 4)
        return a[0] if a.size == 1 else a
    _define(name, f)


_getter("glGetFloatv", np.float32)
_getter("glGetDoublev", np.float64)
_getter("glGetIntegerv", np.int32)
_getter("glGetBooleanv", np.uint8)
glGetFloat, glGetDouble, glGetInteger, glGetBoolean = glGetFloatv, glGetDoublev, glGetIntegerv, glGetBooleanv


def glGetString(name):
    from . import context
    ctx = context.current()
    info = ctx.mgl.info if ctx is not None else {}
    v = {GL_VENDOR: "fixedgl", GL_RENDERER: f"fixedgl on {info.get('GL_RENDERER', 'no context')}",
         GL_VERSION: "2.1 fixedgl", GL_EXTENSIONS: ""}.get(name)
    if v is None:
        _check(_s.fail(GL_INVALID_ENUM), glGetString)
        return None
    return v.encode()


_FORMATS = {GL_RGB: (0, 3), GL_RGBA: (0, 4), GL_RED: (0, 1), GL_GREEN: (1, 1), GL_BLUE: (2, 1),
            GL_ALPHA: (3, 1), GL_BGR: (None, 3), GL_BGRA: (None, 4), GL_LUMINANCE: (0, 1)}


def glReadPixels(x, y, width, height, format, type, array=None):
    """As PyOpenGL: bytes for GL_UNSIGNED_BYTE, a float array (w, h, n) for GL_FLOAT."""
    if _s.outside():
        return _check(GL_INVALID_OPERATION, glReadPixels)
    if format not in _FORMATS or type not in (GL_UNSIGNED_BYTE, GL_FLOAT):
        return _check(_s.fail(GL_INVALID_ENUM), glReadPixels)
    if width < 0 or height < 0:
        return _check(_s.fail(GL_INVALID_VALUE), glReadPixels)
    from . import context
    ctx = context.ensure()
    _s.flush()
    px = np.zeros((height, width, 4), np.uint8)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, ctx.width), min(y + height, ctx.height)
    if x1 > x0 and y1 > y0:
        px[y0 - y:y1 - y, x0 - x:x1 - x] = ctx.read(x0, y0, x1 - x0, y1 - y0)
    first, n = _FORMATS[format]
    if first is None:
        px = px[..., [2, 1, 0, 3]]
        first = 0
    px = px[..., first:first + n]
    if type == GL_UNSIGNED_BYTE:
        return np.ascontiguousarray(px).tobytes()
    return (px.astype(np.float32) / 255.0).transpose(1, 0, 2).squeeze()


__all__ = [n for n in globals() if n.startswith(("gl", "GL_")) or n == "GLError"]
