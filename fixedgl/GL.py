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
_va = _ca = _na = _vn = None   # its recorder's vertex extend, colour and normal appends, vertex count
_C = _N = None                 # its recorder's colour and normal lists
_unchecked = False  # between glBegin and glEnd as PyOpenGL counts them: no error checks


def _bind(state):
    global _s, _va, _ca, _na, _vn, _C, _N, _unchecked
    _s = state
    rec = state.rec
    _va, _ca, _na, _vn = rec.V.extend, rec.C.append, rec.N.append, rec.count
    _C, _N = rec.C, rec.N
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


# glNormal and glColor in float or double: one append of (first vertex, values), like
# glVertex; nothing when the value is the current one (a floor's normal, an object's colour).

def glNormal3f(x, y, z):
    n = _N[-1]
    if n[1] != x or n[2] != y or n[3] != z:
        _na((_vn(), x, y, z))


def glNormal3fv(v):
    glNormal3f(v[0], v[1], v[2])


def glColor3f(r, g, b):
    c = _C[-1]
    if c[1] != r or c[2] != g or c[3] != b or c[4] != 1.0:
        _ca((_vn(), r, g, b, 1.0))


def glColor4f(r, g, b, a):
    c = _C[-1]
    if c[1] != r or c[2] != g or c[3] != b or c[4] != a:
        _ca((_vn(), r, g, b, a))


def glColor3fv(v):
    glColor3f(v[0], v[1], v[2])


def glColor4fv(v):
    glColor4f(v[0], v[1], v[2], v[3])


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
# The double forms take the float forms' fast path (values are packed as float32 anyway).
for _name in ("glVertex2", "glVertex3", "glVertex4", "glNormal3", "glColor3", "glColor4"):
    for _v in ("", "v"):
        globals()[f"{_name}d{_v}"] = globals()[f"{_name}f{_v}"]


# ---- state calls ------------------------------------------------------------------

def _call(name, method):
    """A thin entry point: call the State method, raise on the error it sets."""
    def f(*args):
        if not _inside():
            getattr(_s, method)(*args)
        if _s.error:        # PyOpenGL checks glGetError after each call
            _check(_s.error, f)
    _define(name, f)


for _name, _method in [
    ("glMatrixMode", "set_matrix_mode"),
    ("glLoadIdentity", "load_identity"), ("glPushMatrix", "push_matrix"),
    ("glPopMatrix", "pop_matrix"), ("glTranslatef", "translate"),
    ("glTranslated", "translate"), ("glScalef", "scale"), ("glScaled", "scale"),
    ("glRotatef", "rotate"), ("glRotated", "rotate"), ("glFrustum", "frustum"),
    ("glOrtho", "ortho"), ("glShadeModel", "set_shade_model"),
    ("glPointSize", "set_point_size"), ("glLineWidth", "set_line_width"),
    ("glPolygonMode", "set_polygon_mode"), ("glCullFace", "set_cull_face"),
    ("glFrontFace", "set_front_face"), ("glDepthFunc", "set_depth_func"),
    ("glDepthMask", "set_depth_mask"), ("glColorMask", "set_color_mask"),
    ("glClearColor", "set_clear_color"), ("glClearDepth", "set_clear_depth"),
    ("glClearStencil", "set_clear_stencil"), ("glViewport", "set_viewport"),
    ("glScissor", "set_scissor"), ("glClear", "clear"), ("glFinish", "finish"),
]:
    _call(_name, _method)


def glDisable(cap):
    if not _inside():
        _s.enable(cap, False)
    _check(_s.error, glDisable)


def glEnable(cap):
    if not _inside():
        _s.enable(cap, True)
    _check(_s.error, glEnable)


glClearDepthf = glClearDepth


def glFlush():
    _s.finish()
    _check(_s.error, glFlush)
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
    _inside() or _s.load_matrix(m)
    _check(_s.error, glLoadMatrixf)


def glMultMatrixf(m):
    m = _matrix_arg(m)
    _inside() or _s.mult_matrix(m)
    _check(_s.error, glMultMatrixf)


glLoadMatrixd, glMultMatrixd = glLoadMatrixf, glMultMatrixf

_HINTS = (GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
          GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT)


def glHint(target, mode):
    if _inside():
        return
    if target not in _HINTS or mode not in (GL_DONT_CARE, GL_FASTEST, GL_NICEST):
        _s.fail(GL_INVALID_ENUM)
    _check(_s.error, glHint)


def glGetError():
    return _s.get_error()


# ---- queries ------------------------------------------------------------------------

_MATRICES = (GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX)
# Values Mesa's glGetIntegerv maps from [-1, 1] to the integer range (its FLOAT_TO_INT);
# other float state is rounded (IROUND).
INT_NORMALIZED = set(_MATRICES) | {GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_COLOR_CLEAR_VALUE,
                                   GL_DEPTH_CLEAR_VALUE, GL_DEPTH_RANGE, GL_LIGHT_MODEL_AMBIENT}
_INT_MIN = -2147483648.0
_GLBOOLEAN = {GL_DEPTH_WRITEMASK}      # held as the GLboolean given: glGetBooleanv returns it as is


def _as_int(a, pname):
    """Float state as Mesa's glGetIntegerv returns it (x86 conversions: overflow and NaN
    give INT_MIN for FLOAT_TO_INT; lroundf wraps to 32 bits, or 0 past 64)."""
    with np.errstate(invalid="ignore", over="ignore"):
        if pname not in (GL_DEPTH_CLEAR_VALUE, GL_DEPTH_RANGE):   # Mesa holds these in double
            a = a.astype(np.float32).astype(np.float64)
        if pname in INT_NORMALIZED:
            return _clamp_int32(np.trunc(a * 2147483647.0))
        r = np.sign(a) * np.floor(np.abs(a) + 0.5)
        r = np.where(np.abs(r) < 2.0 ** 63, r, 0.0)
        return (r.astype(np.int64) & 0xFFFFFFFF).astype(np.uint32).view(np.int32)


def _clamp_int32(a):
    """Whole numbers as GLint, as an x86 float-to-int cast gives them: INT_MIN out of range."""
    return np.where((a >= _INT_MIN) & (a <= 2147483647.0), a, _INT_MIN).astype(np.int32)


def _getter(name, dtype):
    def f(pname):
        v = _s.get(pname)
        _check(_s.error, f)
        if v is None:
            return None
        a = np.array(v, dtype=np.float64)
        if dtype == np.int32:
            a = _as_int(a, pname)
        elif dtype == np.uint8:
            a = a.astype(np.uint8) if pname in _GLBOOLEAN else (a != 0).astype(np.uint8)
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
    if _inside():
        return None
    from . import context
    ctx = context.current()
    info = ctx.mgl.info if ctx is not None else {}
    v = {GL_VENDOR: "fixedgl", GL_RENDERER: f"fixedgl on {info.get('GL_RENDERER', 'no context')}",
         GL_VERSION: "2.1 fixedgl", GL_EXTENSIONS: ""}.get(name)
    if v is None:
        _s.fail(GL_INVALID_ENUM)
    _check(_s.error, glGetString)
    return None if v is None else v.encode()


# Channels of each format; "L" is luminance, R + G + B clamped, as Mesa packs it.
_FORMATS = {GL_RGB: (0, 1, 2), GL_RGBA: (0, 1, 2, 3), GL_RED: (0,), GL_GREEN: (1,), GL_BLUE: (2,),
            GL_ALPHA: (3,), GL_BGR: (2, 1, 0), GL_BGRA: (2, 1, 0, 3), GL_LUMINANCE: ("L",),
            GL_LUMINANCE_ALPHA: ("L", 3)}


def glReadPixels(x, y, width, height, format, type, array=None):
    """As PyOpenGL: bytes for GL_UNSIGNED_BYTE; for GL_FLOAT a float32 array of the
    rows' memory shaped (width, height, n), without the last axis when n is 1."""
    if width < 0 or height < 0:
        raise ValueError("negative dimensions are not allowed")
    if format not in _FORMATS:
        raise ValueError(f"Unrecognised image format: {format}")
    chans = _FORMATS[format]
    px = np.zeros((height, width, 4), np.uint8)
    if _inside():
        pass            # PyOpenGL hands back its zeroed buffer
    elif type not in (GL_UNSIGNED_BYTE, GL_FLOAT):
        _s.fail(GL_INVALID_ENUM)
    else:
        from . import context
        ctx = context.ensure()
        _s.flush()
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + width, ctx.width), min(y + height, ctx.height)
        if x1 > x0 and y1 > y0:
            px[y0 - y:y1 - y, x0 - x:x1 - x] = ctx.read(x0, y0, x1 - x0, y1 - y0)
    _check(_s.error, glReadPixels)
    f = px.astype(np.float32) * np.float32(1 / 255)    # Mesa's UBYTE_TO_FLOAT: times the reciprocal
    lum = np.minimum(f[..., 0] + f[..., 1] + f[..., 2], np.float32(1))
    if type == GL_FLOAT:
        out = np.stack([lum if c == "L" else f[..., c] for c in chans], -1)
        return out.reshape(width, height, len(chans)) if len(chans) > 1 else out.reshape(width, height)
    lum8 = np.rint(lum * 255).astype(np.uint8)
    return np.stack([lum8 if c == "L" else px[..., c] for c in chans], -1).tobytes()


# ---- lighting

# Parameters that are colours: integer forms map to [-1, 1] (Mesa's INT_TO_FLOAT and FLOAT_TO_INT).
_LIGHT_COLOR_PNAMES = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE,
                       GL_LIGHT_MODEL_AMBIENT}


def _params(values):
    return [values] if np.isscalar(values) else list(values)


def _from_ints(pname, values):
    """Integer parameters as Mesa takes them: colours (2i + 1) / (2^32 - 2), others as is."""
    v = [int(x) for x in _params(values)]
    if pname not in _LIGHT_COLOR_PNAMES:
        return [float(x) for x in v]
    f = np.float32
    return [float(f(float(f(2.0) * f(x) + f(1.0)) * (1.0 / 4294967294.0))) for x in v]


def _to_ints(v, pname, rounded=()):
    """glGet*iv of lighting state: colours as FLOAT_TO_INT, `rounded` pnames with lroundf,
    the rest truncated ((GLint) casts; out of range gives INT_MIN, as on x86)."""
    a = np.array(v, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        if pname in _LIGHT_COLOR_PNAMES:
            a = a * 2147483647.0
        if pname in rounded:
            a = np.sign(a) * np.floor(np.abs(a) + 0.5)
        return _clamp_int32(np.trunc(a))


def _lighting_call(name, method, convert=None, scalar=False):
    """glLight*, glLightModel*, glMaterial*: thin over the Lighting method."""
    def f(*args):
        *head, values = args
        if scalar:
            values = (values, 0, 0, 0)
        if convert is not None:
            values = convert(head[-1], values)
        e = getattr(_s.light, method)(*head, values)
        if e:
            _check(e, f)
    _define(name, f)


for _suffix, _conv, _scalar in (("f", None, True), ("fv", None, False), ("i", _from_ints, True),
                                ("iv", _from_ints, False)):
    _lighting_call("glLight" + _suffix, "set_light", _conv, _scalar)
    _lighting_call("glLightModel" + _suffix, "set_light_model", _conv, _scalar)
    _lighting_call("glMaterial" + _suffix, "set_material", _conv, _scalar)


def glColorMaterial(face, mode):
    e = _s.light.set_color_material(face, mode)
    if e:
        _check(e, glColorMaterial)


def _lighting_getter(name, method, ints, rounded=()):
    """glGetLight*v, glGetMaterial*v: a scalar for one value, else an array, as PyOpenGL."""
    def f(what, pname):
        v = getattr(_s.light, method)(what, pname)
        _check(_s.error, f)
        if v is None:
            return None
        a = _to_ints(v, pname, rounded) if ints else np.array(v, dtype=np.float32)
        return a[0] if a.size == 1 else a
    _define(name, f)


_lighting_getter("glGetLightfv", "get_light", False)
_lighting_getter("glGetLightiv", "get_light", True)
_lighting_getter("glGetMaterialfv", "get_material", False)
_lighting_getter("glGetMaterialiv", "get_material", True, (GL_SHININESS, GL_COLOR_INDEXES))

__all__ = [n for n in globals() if n.startswith(("gl", "GL_")) or n == "GLError"]
