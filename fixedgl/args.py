"""Argument types as PyOpenGL's ctypes conversion takes them, checked at the call.

PyOpenGL converts each scalar argument with ctypes before GL sees it: a GLfloat or
GLdouble takes anything with __float__ (int, float, bool, numpy scalars, Fraction,
Decimal) and a ctypes scalar, and refuses str, None, complex, sequences and ints
beyond double range; a GLint, GLenum, GLbitfield or GLboolean takes ints (anything
with __index__: bool, numpy integers) and refuses floats. A refused argument raises
ctypes.ArgumentError and nothing changes. fixedgl raises `BadArgument`, which is both
a ctypes.ArgumentError (as PyOpenGL's) and a TypeError, naming the call and argument.

The generated entry points check each scalar with one C call (`real(x)`, `index(w)`,
about 12 ns each; a sum of the arguments would be cheaper but numpy scalars take ctypes
values into their arithmetic): that refuses every bad kind above, and ctypes scalars.
When it raises, `scalars` looks at each argument, unwraps ctypes scalars and either
returns the values or raises BadArgument.
"""
import ctypes
import math
import operator

real = math.isfinite       # raises TypeError for non-numbers, OverflowError beyond double range
index = operator.index     # raises TypeError for anything that is not an integer


class BadArgument(ctypes.ArgumentError, TypeError):
    """A wrong argument type, refused at the call as PyOpenGL's ctypes conversion does."""


def _name(fn):
    return getattr(fn, "__name__", str(fn))


def _one(fn, i, kind, v):
    if isinstance(v, ctypes._SimpleCData):
        v = v.value
    try:
        if kind == "i":
            index(v)
        else:
            real(v)
            if getattr(v, "ndim", 0):       # numpy arrays: PyOpenGL refuses even one element
                raise TypeError
    except (TypeError, ValueError, OverflowError):
        want = "an integer" if kind == "i" else "a number"
        raise BadArgument(f"{_name(fn)}: argument {i + 1} must be {want}, not "
                          f"{type(v).__name__} {_short(v)}") from None
    return v


def _short(v):
    r = repr(v)
    return r if len(r) <= 60 else r[:57] + "..."


def scalars(fn, kinds, *values, first=1):
    """The values, ctypes scalars unwrapped; BadArgument for the first one of a wrong type.
    `kinds` is a string of "f" (GLfloat, GLdouble) and "i" (integer types), one per value."""
    out = tuple(_one(fn, i, k, v) for i, (k, v) in enumerate(zip(kinds, values), first - 1))
    return out if len(out) != 1 else out[0]


def floats(fn, values, n=None, what="values"):
    """A sequence of numbers as a list of Python floats (n of them if given, else any
    number): ValueError for a wrong count, BadArgument for a wrong element."""
    if values is None or isinstance(values, (str, bytes)):
        raise BadArgument(f"{_name(fn)}: {what} must be a sequence of numbers, not {_short(values)}")
    if isinstance(values, ctypes.Array):
        values = list(values)
    try:
        seq = list(values)
    except TypeError:
        seq = [values]
    if n is not None and len(seq) != n:
        raise ValueError(f"{_name(fn)}: expected {n} {what}, got {len(seq)}: {_short(values)}")
    out = []
    for v in seq:
        if isinstance(v, ctypes._SimpleCData):
            v = v.value
        try:
            out.append(float(v))
        except (TypeError, ValueError, OverflowError):
            raise BadArgument(f"{_name(fn)}: {what} must be numbers, not {type(v).__name__} {_short(v)}") from None
        if isinstance(v, (str, bytes, complex)) or getattr(v, "ndim", 0):
            raise BadArgument(f"{_name(fn)}: {what} must be numbers, not {type(v).__name__} {_short(v)}")
    return out


def sequence(fn, v, n):
    """A vector argument (glVertex3fv's v) of exactly n components, as PyOpenGL's
    array-size check: ValueError otherwise."""
    try:
        k = len(v)
    except TypeError:
        raise BadArgument(f"{_name(fn)}: expected a sequence of {n} numbers, not {type(v).__name__} "
                          f"{_short(v)}") from None
    raise ValueError(f"{_name(fn)}: expected {n} values, got {k}: {_short(v)}")


# ---- hand-written entry points ---------------------------------------------------------
# Their scalar argument kinds, one letter per leading parameter: "i" an integer type
# (GLenum, GLint, GLsizei, GLuint, GLboolean, GLbitfield), "f" GLfloat or GLdouble, "v" an
# array of floats, "." not checked here (pixels, buffers, lists of names). `guard` wraps
# each named function in a checking function made for its signature (one extra call,
# about 80 ns); glBegin, glEnable and glDisable check inline.

GL_SIGNATURES = {
    "glIsEnabled": "i", "glHint": "ii", "glGetString": "i", "glReadPixels": "iiiiii", "glEdgeFlag": "i",
    "glDrawBuffer": "i", "glReadBuffer": "i", "glColorMaterial": "ii", "glGenTextures": "i",
    "glBindTexture": "ii", "glIsTexture": "i", "glTexImage2D": "iiiiiiii", "glTexImage1D": "iiiiiii",
    "glTexSubImage2D": "iiiiiiii", "glTexSubImage1D": "iiiiii", "glCopyTexImage2D": "iiiiiiii",
    "glCopyTexSubImage2D": "iiiiiiii", "glTexParameterf": "iif", "glTexParameteri": "iii",
    "glTexParameterfv": "iiv", "glTexParameteriv": "iiv", "glGetTexParameterfv": "ii",
    "glGetTexParameteriv": "ii", "glGetTexLevelParameterfv": "iii", "glGetTexLevelParameteriv": "iii",
    "glTexEnvf": "iif", "glTexEnvi": "iii", "glTexEnvfv": "iiv", "glTexEnviv": "iiv", "glGetTexEnvfv": "ii",
    "glGetTexEnviv": "ii", "glTexGeni": "iii", "glTexGenf": "iif", "glTexGenfv": "iiv", "glTexGeniv": "iiv",
    "glGetTexGenfv": "ii", "glGetTexGeniv": "ii", "glPixelStorei": "ii", "glPixelStoref": "if",
    "glGetTexImage": "iiii", "glNewList": "ii", "glCallList": "i", "glListBase": "i", "glGenLists": "i",
    "glDeleteLists": "ii", "glIsList": "i", "glBlendFunc": "ii", "glBlendFuncSeparate": "iiii",
    "glBlendEquation": "i", "glBlendEquationSeparate": "ii", "glBlendColor": "ffff", "glAlphaFunc": "if",
    "glStencilFunc": "iii", "glStencilFuncSeparate": "iiii", "glStencilOp": "iii",
    "glStencilOpSeparate": "iiii", "glStencilMask": "i", "glStencilMaskSeparate": "ii",
    "glPolygonOffset": "ff", "glDepthRange": "ff", "glLogicOp": "i", "glClipPlane": "iv",
    "glGetClipPlane": "i", "glFogf": "if", "glFogfv": "iv", "glFogi": "ii", "glFogiv": "iv",
    "glFogCoordf": "f", "glLineStipple": "ii", "glMap1f": "iff", "glMap1d": "iff", "glMap2f": "iff",
    "glMap2d": "iff", "glEvalCoord1f": "f", "glEvalCoord2f": "ff", "glEvalPoint1": "i", "glEvalPoint2": "ii",
    "glMapGrid1f": "iff", "glMapGrid1d": "iff", "glMapGrid2f": "iffiff", "glMapGrid2d": "iffiff",
    "glEvalMesh1": "iii", "glEvalMesh2": "iiiii", "glGetMapfv": "ii", "glGetMapdv": "ii", "glGetMapiv": "ii",
    "glSelectBuffer": "i", "glFeedbackBuffer": "ii", "glRenderMode": "i", "glLoadName": "i",
    "glPushName": "i", "glPassThrough": "f", "glActiveTexture": "i", "glMultiTexCoord2f": "iff",
    "glGetFloatv": "i", "glGetDoublev": "i", "glGetIntegerv": "i", "glGetBooleanv": "i",
    "glGetLightfv": "ii", "glGetLightiv": "ii", "glGetMaterialfv": "ii", "glGetMaterialiv": "ii",
}


def _vector(fn, v):
    """Refuses what `floats` refuses; the value itself is passed on unchanged."""
    floats(fn, v)


def _checker(fn, kinds):
    params = [f"a{i}" for i in range(len(kinds))]
    ints = [p for p, k in zip(params, kinds) if k == "i"]
    reals = [p for p, k in zip(params, kinds) if k == "f"]
    vecs = [p for p, k in zip(params, kinds) if k == "v"]
    fast = [f"_index({p})" for p in ints] + [f"_real({p})" for p in reals]
    fast += [f"_real(sum({p}))" for p in vecs]
    scal = [p for p in params if p not in vecs]
    slow = ([f"({', '.join(scal)},) = _tuple(_scalars(_fn, {''.join(k for k in kinds if k != 'v')!r}, "
             f"{', '.join(scal)}))"] if scal else []) + [f"_vector(_fn, {p})" for p in vecs]
    src = (f"def {fn.__name__}({', '.join(params)}, *rest, **kw):\n    try:\n"
           + "".join(f"        {line}\n" for line in fast) + "    except Exception:\n"
           + "".join(f"        {line}\n" for line in slow)
           + f"    return _fn({', '.join(params)}, *rest, **kw)\n")
    ns = {"_index": index, "_real": real, "_scalars": scalars, "_vector": _vector, "_fn": fn,
          "_tuple": lambda v: v if isinstance(v, tuple) else (v,)}
    exec(compile(src, f"<fixedgl.args check of {fn.__name__}>", "exec"), ns)
    checked = ns[fn.__name__]
    checked.__doc__, checked.__wrapped__ = fn.__doc__, fn
    checked.__module__, checked.__qualname__ = fn.__module__, fn.__qualname__
    return checked


def guard(namespace, signatures):
    """Wraps each named function of a module namespace in its argument check; aliases
    of it (glDepthRangef, glGetFloat, ...) get the same check."""
    for name, kinds in signatures.items():
        fn = namespace[name]
        checked = _checker(fn, kinds)
        for k, v in list(namespace.items()):
            if v is fn:
                namespace[k] = checked
