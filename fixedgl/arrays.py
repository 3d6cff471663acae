"""Vertex arrays and buffer objects: client state, pointers, glDrawArrays and friends.

The pointer calls keep what PyOpenGL keeps: the data (a numpy array of the GL type,
referenced, not copied, when it already is one), or an offset into the buffer
object bound to GL_ARRAY_BUFFER. Nothing happens per vertex in Python: a draw
gathers the vertices it uses with numpy (one strided view per array, indexed),
converts them as Mesa's vertex fetch does, and draws them as one batch of
glBegin/glEnd runs (renderer.Geometry), so quads, polygons, flat shading, polygon
modes, lighting, textures and fragment state behave as in immediate mode. A draw
leaves the current attributes as Mesa does: unchanged.

glArrayElement is glColor / glNormal / glTexCoord / glVertex of the element's values.
In a display list, glDrawArrays, glDrawElements and glArrayElement are compiled with
their data dereferenced (GL 2.1 section 5.4), as Mesa compiles them: a glBegin, one
glArrayElement per vertex and a glEnd; client state, pointers and buffer calls run
at once. Buffer objects live in CPU memory (numpy), drawn from as client memory is.

Entry points take the current State (or a lists.Compiler while a list is compiled).
"""
import ctypes

import numpy as np

from . import attrib
from .batch import ATTR_WIDTH, CLASS, PATCHES, add_run
from .enums import GL
from .errors import Error, not_supported
from .state import _GETTERS, CLIENT_CAPS, E_ENUM, E_OP, E_VALUE

BYTE, UBYTE, SHORT, USHORT = GL["GL_BYTE"], GL["GL_UNSIGNED_BYTE"], GL["GL_SHORT"], GL["GL_UNSIGNED_SHORT"]
INT, UINT, FLOAT, DOUBLE = GL["GL_INT"], GL["GL_UNSIGNED_INT"], GL["GL_FLOAT"], GL["GL_DOUBLE"]
HALF, BGRA = GL["GL_HALF_FLOAT"], GL["GL_BGRA"]
PACKED = {GL["GL_INT_2_10_10_10_REV"], GL["GL_UNSIGNED_INT_2_10_10_10_REV"]}
DTYPES = {BYTE: np.int8, UBYTE: np.uint8, SHORT: np.int16, USHORT: np.uint16, INT: np.int32,
          UINT: np.uint32, FLOAT: np.float32, DOUBLE: np.float64, HALF: np.float16}
for _t in PACKED:
    DTYPES[_t] = np.uint32
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = GL["GL_ARRAY_BUFFER"], GL["GL_ELEMENT_ARRAY_BUFFER"]
PIXEL_PACK, PIXEL_UNPACK = GL["GL_PIXEL_PACK_BUFFER"], GL["GL_PIXEL_UNPACK_BUFFER"]
TARGETS = (ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, PIXEL_PACK, PIXEL_UNPACK)
USAGES = {GL[f"GL_{a}_{b}"] for a in ("STREAM", "STATIC", "DYNAMIC") for b in ("DRAW", "READ", "COPY")}
ACCESS = {GL["GL_READ_ONLY"], GL["GL_WRITE_ONLY"], GL["GL_READ_WRITE"]}
INDEX_TYPES = {UBYTE: np.uint8, USHORT: np.uint16, UINT: np.uint32}
MAX_STRIDE = 2048               # GL_MAX_VERTEX_ATTRIB_STRIDE: Mesa sets the error and keeps the stride
MAX_ELEMENTS = 3000             # GL_MAX_ELEMENTS_VERTICES / _INDICES, as Mesa's

_ANY_COLOR = {BYTE, UBYTE, SHORT, USHORT, INT, UINT, FLOAT, DOUBLE, HALF} | PACKED


class Spec:
    """What one array kind takes: capability, sizes, types, pnames' name stem, defaults."""

    def __init__(self, cap, stem, sizes, types, size, type, normalized, sized=True, typed=True):
        self.cap, self.stem = GL[cap], stem
        self.sizes, self.types = sizes, types
        self.size, self.type = size, type
        self.normalized = normalized
        self.sized, self.typed = sized, typed


SPECS = {
    "vertex": Spec("GL_VERTEX_ARRAY", "VERTEX", (2, 3, 4), {SHORT, INT, FLOAT, DOUBLE, HALF} | PACKED,
                   4, FLOAT, False),
    "normal": Spec("GL_NORMAL_ARRAY", "NORMAL", (3,), {BYTE, SHORT, INT, FLOAT, DOUBLE, HALF} | PACKED,
                   3, FLOAT, True, sized=False),
    "color": Spec("GL_COLOR_ARRAY", "COLOR", (3, 4, BGRA), _ANY_COLOR, 4, FLOAT, True),
    "index": Spec("GL_INDEX_ARRAY", "INDEX", (1,), {UBYTE, SHORT, INT, FLOAT, DOUBLE}, 1, FLOAT, False,
                  sized=False),
    "texcoord": Spec("GL_TEXTURE_COORD_ARRAY", "TEXTURE_COORD", (1, 2, 3, 4),
                     {SHORT, INT, FLOAT, DOUBLE, HALF} | PACKED, 4, FLOAT, False),
    "edge": Spec("GL_EDGE_FLAG_ARRAY", "EDGE_FLAG", (1,), {UBYTE}, 1, UBYTE, False, sized=False, typed=False),
    "fog": Spec("GL_FOG_COORD_ARRAY", "FOG_COORD", (1,), {FLOAT, DOUBLE, HALF}, 1, FLOAT, False, sized=False),
    "secondary": Spec("GL_SECONDARY_COLOR_ARRAY", "SECONDARY_COLOR", (3, BGRA), _ANY_COLOR, 3, FLOAT, True),
}
BY_CAP = {spec.cap: kind for kind, spec in SPECS.items()}
assert set(BY_CAP) == CLIENT_CAPS
# arrays fixedgl does not draw: a draw with one enabled raises NotSupported naming it
UNDRAWN = {"index": "colour-index arrays (GL_INDEX_ARRAY)", "edge": "edge flag arrays (GL_EDGE_FLAG_ARRAY)",
           "fog": "fog coordinate arrays (GL_FOG_COORD_ARRAY)",
           "secondary": "secondary colour arrays (GL_SECONDARY_COLOR_ARRAY)"}


class Array:
    """One array's pointer state."""

    __slots__ = ("enabled", "size", "type", "stride", "data", "offset", "buffer", "normalized")

    def __init__(self, spec):
        self.enabled = False
        self.normalized = spec.normalized       # integers map to [0, 1] or [-1, 1]
        self.size, self.type, self.stride = spec.size, spec.type, 0
        self.data = None        # client memory (numpy array, kept as given), or None
        self.offset = 0         # bytes into `buffer` (or into data)
        self.buffer = None      # the Buffer bound to GL_ARRAY_BUFFER at the pointer call


class Buffer:
    __slots__ = ("name", "data", "usage", "mapped", "version")

    def __init__(self, name):
        self.name = name
        self.data = np.zeros(0, np.uint8)
        self.usage = GL["GL_STATIC_DRAW"]
        self.mapped = None          # the access while mapped
        self.version = 0            # bumped by each write (draw caches compare it)


class Client:
    """One context's client state (kept on its State as `_client_arrays`)."""

    def __init__(self):
        self.arrays = {kind: Array(spec) for kind, spec in SPECS.items()}
        self.buffers = {}           # name -> Buffer (a generated name not yet bound: None)
        self.bound = dict.fromkeys(TARGETS, None)
        self.last = None            # (signature, snapshot, Geometry) of the last big draw


def _save_vertex_arrays(state):
    """glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT): every array's pointer state and the
    array and element buffer bindings (Mesa copies its vertex array object)."""
    c = client(state)
    arrays = {k: [getattr(a, f) for f in Array.__slots__] for k, a in c.arrays.items()}
    return arrays, c.bound[ARRAY_BUFFER], c.bound[ELEMENT_ARRAY_BUFFER]


def _restore_vertex_arrays(state, snap):
    c = client(state)
    arrays, array_buffer, element_buffer = snap
    alive = set(map(id, c.buffers.values()))      # a buffer deleted since: unbound, as glDeleteBuffers does
    for k, values in arrays.items():
        for f, v in zip(Array.__slots__, values):
            setattr(c.arrays[k], f, None if f == "buffer" and id(v) not in alive else v)
    c.bound[ARRAY_BUFFER], c.bound[ELEMENT_ARRAY_BUFFER] = (
        b if id(b) in alive else None for b in (array_buffer, element_buffer))
    c.last = None


attrib.register_client(GL["GL_CLIENT_VERTEX_ARRAY_BIT"], _save_vertex_arrays, _restore_vertex_arrays)


def client(state) -> Client:
    state = getattr(state, "real", state)
    c = state.__dict__.get("_client_arrays")
    if c is None:
        c = state.__dict__["_client_arrays"] = Client()
    return c


def _real(s):
    return getattr(s, "real", s)


def _inside(s, compiled=False):
    """True inside glBegin/glEnd: GL_INVALID_OPERATION. (A draw compiled inside a glBegin of
    the list being compiled is not: see _compile.)"""
    real = _real(s)
    if real.rec.mode is not None:
        real.fail(E_OP)
        return True
    return False


# ---- client state -----------------------------------------------------------------------

def enable_client(s, cap, on):
    """glEnableClientState / glDisableClientState (and glEnable of a client capability)."""
    real = _real(s)
    kind = BY_CAP.get(cap)
    if kind is None:
        return real.fail(E_ENUM)
    if _inside(s):
        return E_OP
    client(real).arrays[kind].enabled = bool(on)


def is_client_enabled(s, cap):
    return client(s).arrays[BY_CAP[cap]].enabled


# ---- pointers -----------------------------------------------------------------------------

def _address(p):
    """An offset given as None, an int or a ctypes.c_void_p."""
    if p is None:
        return 0
    if isinstance(p, ctypes.c_void_p):
        return p.value or 0
    return int(p)


def _is_offset(p):
    return p is None or isinstance(p, (int, np.integer, ctypes.c_void_p)) and not isinstance(p, bool)


def client_data(data, dtype):
    """Client memory as PyOpenGL keeps it: a numpy array of the GL type (the caller's own
    when it already is one), or bytes-like memory as raw bytes."""
    if isinstance(data, np.ndarray):
        if dtype is None or data.dtype == dtype:
            return data if data.flags.c_contiguous else np.ascontiguousarray(data)
        return np.ascontiguousarray(data, dtype)
    if isinstance(data, (bytes, bytearray, memoryview)) or hasattr(data, "_type_") or hasattr(data, "_length_"):
        return np.frombuffer(memoryview(data).cast("B"), np.uint8) if not isinstance(data, bytes) \
            else np.frombuffer(data, np.uint8)
    return np.ascontiguousarray(np.asarray(data, dtype or np.float32))


def _set_pointer(s, kind, size, type, stride, pointer, fn_name):
    real = _real(s)
    spec = SPECS[kind]
    if _inside(s):
        return E_OP
    if stride < 0:
        return real.fail(E_VALUE)
    if type not in spec.types:
        return real.fail(E_ENUM)
    if size not in spec.sizes:
        return real.fail(E_VALUE)
    if size == BGRA and type not in PACKED | {UBYTE}:
        return real.fail(E_OP)
    if type in PACKED and size not in (4, BGRA):
        return real.fail(E_OP)
    c = client(real)
    a = c.arrays[kind]
    buf = c.bound[ARRAY_BUFFER]
    if buf is not None:
        if not _is_offset(pointer):
            raise Error(f"{fn_name}: with a buffer bound to GL_ARRAY_BUFFER the pointer is an offset "
                        f"into it (None, an int or ctypes.c_void_p), not {type_name(pointer)}")
        a.data, a.offset = None, _address(pointer)
    elif pointer is None or isinstance(pointer, ctypes.c_void_p):
        a.data, a.offset = None, _address(pointer)
    else:
        a.data, a.offset = client_data(pointer, DTYPES[type]), 0
    a.size, a.type, a.stride, a.buffer = size, type, int(stride), buf
    if stride > MAX_STRIDE:
        real.fail(E_VALUE)
    return real.error or None


def type_name(v):
    return type(v).__name__


def vertex_pointer(s, size, type, stride, pointer):
    return _set_pointer(s, "vertex", size, type, stride, pointer, "glVertexPointer")


def normal_pointer(s, type, stride, pointer):
    return _set_pointer(s, "normal", 3, type, stride, pointer, "glNormalPointer")


def color_pointer(s, size, type, stride, pointer):
    return _set_pointer(s, "color", size, type, stride, pointer, "glColorPointer")


def tex_coord_pointer(s, size, type, stride, pointer):
    return _set_pointer(s, "texcoord", size, type, stride, pointer, "glTexCoordPointer")


def secondary_color_pointer(s, size, type, stride, pointer):
    return _set_pointer(s, "secondary", size, type, stride, pointer, "glSecondaryColorPointer")


def fog_coord_pointer(s, type, stride, pointer):
    return _set_pointer(s, "fog", 1, type, stride, pointer, "glFogCoordPointer")


def index_pointer(s, type, stride, pointer):
    return _set_pointer(s, "index", 1, type, stride, pointer, "glIndexPointer")


def edge_flag_pointer(s, stride, pointer):
    return _set_pointer(s, "edge", 1, UBYTE, stride, pointer, "glEdgeFlagPointer")


# glInterleavedArrays: (texcoord size, colour size and type, normal, vertex size) and,
# per the GL 2.1 table 2.5, their offsets in float units (a C4UB colour takes one)
_C4UB = "c4ub"
_FORMATS = {
    "GL_V2F": (0, 0, False, 2), "GL_V3F": (0, 0, False, 3),
    "GL_C4UB_V2F": (0, _C4UB, False, 2), "GL_C4UB_V3F": (0, _C4UB, False, 3),
    "GL_C3F_V3F": (0, 3, False, 3), "GL_N3F_V3F": (0, 0, True, 3), "GL_C4F_N3F_V3F": (0, 4, True, 3),
    "GL_T2F_V3F": (2, 0, False, 3), "GL_T4F_V4F": (4, 0, False, 4), "GL_T2F_C4UB_V3F": (2, _C4UB, False, 3),
    "GL_T2F_C3F_V3F": (2, 3, False, 3), "GL_T2F_N3F_V3F": (2, 0, True, 3),
    "GL_T2F_C4F_N3F_V3F": (2, 4, True, 3), "GL_T4F_C4F_N3F_V4F": (4, 4, True, 4),
}
FORMATS = {GL[n]: v for n, v in _FORMATS.items()}


def interleaved_arrays(s, format, stride, pointer):
    real = _real(s)
    if _inside(s):
        return E_OP
    if stride < 0:
        return real.fail(E_VALUE)
    if format not in FORMATS:
        return real.fail(E_ENUM)
    tc, col, nrm, vs = FORMATS[format]
    f = 4
    pc = tc * f
    pn = pc + (0 if not col else f if col == _C4UB else col * f)
    pv = pn + (3 * f if nrm else 0)
    size = pv + vs * f
    stride = stride or size
    c = client(real)
    buf = c.bound[ARRAY_BUFFER]
    if buf is not None or _is_offset(pointer):
        if buf is None and pointer is not None and not isinstance(pointer, ctypes.c_void_p):
            data, base = client_data(pointer, None), 0
        else:
            data, base = None, _address(pointer)
    else:
        data, base = client_data(pointer, None), 0
        if data.dtype != np.uint8:
            data = data.reshape(-1).view(np.uint8)
    arrays = c.arrays
    for kind in ("edge", "index", "secondary", "fog"):
        arrays[kind].enabled = False
    parts = {"texcoord": (tc, FLOAT, 0) if tc else None,
             "color": ((4, UBYTE, pc) if col == _C4UB else (col, FLOAT, pc)) if col else None,
             "normal": (3, FLOAT, pn) if nrm else None, "vertex": (vs, FLOAT, pv)}
    for kind, p in parts.items():
        a = arrays[kind]
        a.enabled = p is not None
        if p is not None:
            a.size, a.type, off = p
            a.stride, a.data, a.offset, a.buffer = stride, data, base + off, buf


def get_pointer(s, pname):
    """glGetPointerv: the data given (client memory) or the offset (a buffer object)."""
    real = _real(s)
    for kind, spec in SPECS.items():
        if pname == GL[f"GL_{spec.stem}_ARRAY_POINTER"]:
            a = client(real).arrays[kind]
            return a.data if a.data is not None else a.offset
    if pname == GL["GL_SELECTION_BUFFER_POINTER"]:
        return getattr(real.selection, "sel_buffer", None)
    if pname == GL["GL_FEEDBACK_BUFFER_POINTER"]:
        return getattr(real.selection, "fb_buffer", None)
    real.fail(E_ENUM)
    return None


# ---- fetching ------------------------------------------------------------------------------

def _memory(a, fn_name):
    """The raw bytes an array reads (uint8), and its base offset."""
    if a.buffer is not None:
        if a.buffer.mapped is not None:
            raise Error(f"{fn_name}: drawing from a mapped buffer object (GL_INVALID_OPERATION in GL)")
        return a.buffer.data, a.offset
    if a.data is None:
        raise Error(f"{fn_name}: an enabled array has no data (a NULL pointer and no buffer object bound)")
    d = a.data
    raw = d if d.dtype == np.uint8 and d.ndim == 1 else d.reshape(-1).view(np.uint8)
    return raw, a.offset


def components(a):
    return 4 if a.size == BGRA else a.size


def fetch(a, idx, fn_name, first=None, count=None):
    """The values of array `a` for element indices idx (or the range first..first+count),
    (k, size) in its own type."""
    if a.type in PACKED:
        not_supported(fn_name, "packed 2_10_10_10 vertex array types")
    raw, off = _memory(a, fn_name)
    dt = np.dtype(DTYPES[a.type])
    size = components(a)
    elem = dt.itemsize * size
    stride = a.stride or elem
    avail = len(raw) - off
    rows = (avail - elem) // stride + 1 if avail >= elem else 0
    if first is not None:
        hi = first + count
        if count and (first < 0 or hi > rows):
            raise Error(f"{fn_name}: elements {first} to {hi - 1} read beyond the array "
                        f"({rows} elements)")
    elif len(idx) and (int(idx.min()) < 0 or int(idx.max()) >= rows):
        raise Error(f"{fn_name}: element {int(idx.max())} reads beyond the array ({rows} elements)")
    if rows == 0:
        return np.zeros((0, size), dt)
    view = np.lib.stride_tricks.as_strided(raw[off:], shape=(rows, elem), strides=(stride, 1), writeable=False)
    sel = view[first:first + count] if first is not None else view[idx]
    return np.ascontiguousarray(sel).view(dt).reshape(-1, size)


_SIGNED_MAX = {np.dtype(np.int8): 127.0, np.dtype(np.int16): 32767.0, np.dtype(np.int32): 2147483647.0}
_UNSIGNED_MAX = {np.dtype(np.uint8): 255.0, np.dtype(np.uint16): 65535.0, np.dtype(np.uint32): 4294967295.0}


def as_float(a, v, immediate):
    """Values of array `a` as floats. Normalized integers: as Mesa's vertex fetch converts
    them for a draw (signed: c / max, at least -1), or as glColor*b / glNormal*s do
    (immediate: glArrayElement and compiled draws, (2c + 1) / (2^b - 1))."""
    if v.dtype.kind == "f" and a.size != BGRA:
        return v
    out = v.astype(np.float64)
    if a.normalized and v.dtype.kind in "iu":
        if v.dtype.kind == "u":
            out /= _UNSIGNED_MAX[v.dtype]
        elif immediate:
            out = (2.0 * out + 1.0) / (2.0 * _SIGNED_MAX[v.dtype] + 1.0)
        else:
            out = np.maximum(out / _SIGNED_MAX[v.dtype], -1.0)
    if a.size == BGRA:
        out = out[:, [2, 1, 0, 3]]
    return out


def gather(real, fn_name, idx=None, first=None, count=None, immediate=False):
    """(positions (k, 4) float32, attributes (k, 11) float32, which arrays were used) for
    the elements idx, or first..first+count."""
    c = client(real)
    arrays = c.arrays
    for kind, what in UNDRAWN.items():
        if arrays[kind].enabled:
            not_supported(fn_name, what)
    k = count if idx is None else len(idx)
    pos = np.zeros((k, 4), np.float32)
    pos[:, 3] = 1.0
    v = as_float(arrays["vertex"], fetch(arrays["vertex"], idx, fn_name, first, count), immediate)
    pos[:, :v.shape[1]] = v
    attrs = np.empty((k, ATTR_WIDTH), np.float32)
    a = arrays["color"]
    if a.enabled:
        col = as_float(a, fetch(a, idx, fn_name, first, count), immediate)
        attrs[:, 0:4] = 1.0
        attrs[:, 0:col.shape[1]] = col
    else:
        attrs[:, 0:4] = real.color
    a = arrays["normal"]
    attrs[:, 4:7] = as_float(a, fetch(a, idx, fn_name, first, count), immediate) if a.enabled else real.normal
    a = arrays["texcoord"]
    if a.enabled:
        t = as_float(a, fetch(a, idx, fn_name, first, count), immediate)
        attrs[:, 7:11] = (0.0, 0.0, 0.0, 1.0)
        attrs[:, 7:7 + t.shape[1]] = t
    else:
        attrs[:, 7:11] = real.tex
    return pos, attrs


# ---- drawing ------------------------------------------------------------------------------

def _check_mode(real, mode):
    if mode == PATCHES:
        return real.fail(E_OP)
    if mode not in CLASS:
        return real.fail(E_ENUM)
    return None


def draw_arrays(s, mode, first, count, fn_name="glDrawArrays"):
    real = _real(s)
    if _inside(s, True):
        return E_OP
    if count < 0:
        return real.fail(E_VALUE)
    if _check_mode(real, mode):
        return real.error
    return _draw(s, [(mode, int(first), int(count), None)], fn_name)


def multi_draw_arrays(s, mode, firsts, counts, drawcount):
    real = _real(s)
    if _inside(s, True):
        return E_OP
    if drawcount < 0:
        return real.fail(E_VALUE)
    firsts = [int(v) for v in np.asarray(firsts).reshape(-1)[:drawcount]]
    counts = [int(v) for v in np.asarray(counts).reshape(-1)[:drawcount]]
    if any(c < 0 for c in counts):
        return real.fail(E_VALUE)
    if _check_mode(real, mode):
        return real.error
    return _draw(s, [(mode, f, c, None) for f, c in zip(firsts, counts)], "glMultiDrawArrays")


def element_indices(real, count, type, indices, fn_name):
    """The indices of a glDrawElements, as an int64 array."""
    dt = INDEX_TYPES[type]
    buf = client(real).bound[ELEMENT_ARRAY_BUFFER]
    if buf is not None:
        if not _is_offset(indices):
            raise Error(f"{fn_name}: with a buffer bound to GL_ELEMENT_ARRAY_BUFFER the indices are an "
                        f"offset into it (None, an int or ctypes.c_void_p), not {type_name(indices)}")
        if buf.mapped is not None:
            raise Error(f"{fn_name}: drawing from a mapped buffer object (GL_INVALID_OPERATION in GL)")
        off = _address(indices)
        n = np.dtype(dt).itemsize
        if off < 0 or off + count * n > len(buf.data):
            raise Error(f"{fn_name}: {count} indices at offset {off} read beyond the element buffer "
                        f"({len(buf.data)} bytes)")
        raw = buf.data[off:off + count * n]
        if off % n:
            raw = raw.copy()
        return raw.view(dt).astype(np.int64)
    if indices is None or isinstance(indices, ctypes.c_void_p):
        raise Error(f"{fn_name}: no indices (a NULL pointer and no buffer bound to GL_ELEMENT_ARRAY_BUFFER)")
    data = client_data(indices, dt).reshape(-1)
    if data.dtype != dt:
        data = data.view(dt)
    if len(data) < count:
        raise Error(f"{fn_name}: {count} indices asked for, {len(data)} given")
    return data[:count].astype(np.int64)


def draw_elements(s, mode, count, type, indices, fn_name="glDrawElements", start=None, end=None):
    real = _real(s)
    if _inside(s, True):
        return E_OP
    if count < 0:
        return real.fail(E_VALUE)
    if start is not None and end < start:
        return real.fail(E_VALUE)
    if _check_mode(real, mode):
        return real.error
    if type not in INDEX_TYPES:
        return real.fail(E_ENUM)
    if not count or not client(real).arrays["vertex"].enabled:
        return None
    idx = element_indices(real, count, type, indices, fn_name)
    return _draw(s, [(mode, 0, count, idx)], fn_name)


def multi_draw_elements(s, mode, counts, type, indices, drawcount):
    real = _real(s)
    if _inside(s, True):
        return E_OP
    if drawcount < 0:
        return real.fail(E_VALUE)
    counts = [int(v) for v in np.asarray(counts).reshape(-1)[:drawcount]]
    if any(c < 0 for c in counts):
        return real.fail(E_VALUE)
    if _check_mode(real, mode):
        return real.error
    if type not in INDEX_TYPES:
        return real.fail(E_ENUM)
    if not client(real).arrays["vertex"].enabled:
        return None
    indices = list(indices)[:drawcount]
    draws = [(mode, 0, c, element_indices(real, c, type, i, "glMultiDrawElements"))
             for c, i in zip(counts, indices) if c]
    return _draw(s, draws, "glMultiDrawElements")


def _draw(s, draws, fn_name):
    """Draw (mode, first, count, indices or None) pieces as one batch of runs."""
    real = _real(s)
    c = client(real)
    if not c.arrays["vertex"].enabled:
        return None
    draws = [d for d in draws if d[2] > 0]
    if not draws:
        return None
    if s is not real:           # compiled into a display list, dereferenced now
        if s.rec.mode is not None:
            # inside the list's own glBegin, Mesa records a GL_INVALID_OPERATION and
            # the elements go into the open primitive
            s.fail(E_OP)
        for mode, first, count, idx in draws:
            if idx is None:
                pos, attrs = gather(real, fn_name, first=first, count=count, immediate=True)
            else:
                pos, attrs = gather(real, fn_name, idx=idx, immediate=True)
            _compile(s, mode, pos, attrs)
        return None
    real.flush()
    r = real.renderer
    render = real.selection.mode == GL["GL_RENDER"]
    if not render or r is None:
        geo = None
    else:
        sig = _signature(real, c, draws)
        geo = _reused(c, r, sig)
    if geo is None:
        parts, runs, n = [], [], 0
        for mode, first, count, idx in draws:
            if idx is None:
                pos, attrs = gather(real, fn_name, first=first, count=count)
            else:
                pos, attrs = gather(real, fn_name, idx=idx)
            k = add_run(runs, mode, n, len(pos))
            if k:
                parts.append((pos[:k], attrs[:k]))
                n += k
        if not parts:
            return None
        pos = parts[0][0] if len(parts) == 1 else np.concatenate([p for p, _ in parts])
        attrs = parts[0][1] if len(parts) == 1 else np.concatenate([a for _, a in parts])
        if not render:
            real.selection.consume(real, pos, attrs, runs)
            return None
        if r is None:
            return None
        from .renderer import Geometry
        geo = Geometry(r, pos, attrs, runs)
        geo.split13 = draws[0][3] is not None     # indexed quads, as Mesa splits them
        if len(pos) < REUSE_MIN:
            try:
                r.draw(real, geo)
            finally:
                geo.release()
            return None
        _keep(c, r, sig, geo)
    r.draw(real, geo)
    return None


REUSE_MIN = 256     # vertices: smaller draws are gathered again, not compared

_DRAWN = ("vertex", "color", "normal", "texcoord")


def _signature(real, c, draws):
    """What a draw reads: the arrays' formats and memory (client arrays as the objects
    given, buffers with their version), the current values standing in for disabled
    arrays, and the draws (their indices as arrays, compared by value)."""
    fmt, mem = [], []
    for kind in _DRAWN:
        a = c.arrays[kind]
        if not a.enabled:
            fmt.append(None)
            continue
        b = a.buffer
        fmt.append((a.size, a.type, a.stride, a.offset, b, b.version if b is not None else None))
        if b is None:
            mem.append(a.data)
    for kind in _DRAWN:
        a = c.arrays[kind]
        if not a.enabled:
            fmt.append((tuple(real.color) if kind == "color" else tuple(real.normal) if kind == "normal"
                        else tuple(real.tex) if kind == "texcoord" else None))
    shape = tuple((mode, first, count, idx is None) for mode, first, count, idx in draws)
    mem += [idx for _, _, _, idx in draws if idx is not None]
    return tuple(fmt), shape, mem


def _reused(c, r, sig):
    """The Geometry of the last big draw when this one reads exactly what it read."""
    last = c.last
    if last is None or last[0] is not r or last[1] != sig[0] or last[2] != sig[1]:
        return None
    mem = sig[2]
    if len(mem) != len(last[3]) or any(m is None or s.shape != m.shape or s.dtype != m.dtype
                                       or not np.array_equal(s, m) for s, m in zip(last[3], mem)):
        return None
    return last[4]


def _keep(c, r, sig, geo):
    if c.last is not None:
        c.last[4].release()
    c.last = (r, sig[0], sig[1], [None if m is None else m.copy() for m in sig[2]], geo)


def _compile(s, mode, pos, attrs):
    """A draw compiled into a display list: glBegin, then per element its colour, normal,
    texcoord (those of enabled arrays) and vertex, then glEnd, as Mesa compiles it."""
    c = client(s.real)
    arrays = c.arrays
    nested = s.rec.mode is not None
    if not nested:
        s.begin(mode)
    rec = s.rec
    n0 = rec.count()
    k = len(pos)
    at = (n0 + np.arange(k)).tolist()
    for kind, stream, cols in (("color", rec.C, slice(0, 4)), ("normal", rec.N, slice(4, 7)),
                               ("texcoord", rec.T, slice(7, 11))):
        if arrays[kind].enabled:
            vals = attrs[:, cols].astype(np.float64).tolist()
            if stream is rec.T:
                stream.extend(c for i, v in zip(at, vals) for c in [i] + v)
            else:
                stream.extend(tuple([i] + v) for i, v in zip(at, vals))
    rec.add_vertices(pos)
    if not nested:
        s.end()


def array_element(s, i):
    """glArrayElement: the element's colour, normal, texcoord, then its vertex."""
    real = _real(s)
    c = client(real)
    arrays = c.arrays
    i = int(i)
    if i < 0:
        return None
    idx = np.array([i], np.int64)
    for kind, what in UNDRAWN.items():
        if arrays[kind].enabled:
            not_supported("glArrayElement", what)
    for kind in ("color", "normal", "texcoord"):
        a = arrays[kind]
        if not a.enabled:
            continue
        v = as_float(a, fetch(a, idx, "glArrayElement"), True)[0].tolist()
        if kind == "color":
            s.set_color(*(v + [1.0] * (4 - len(v))))
        elif kind == "normal":
            s.set_normal(*v)
        else:
            s.set_texcoord(*(v + [0.0, 0.0, 1.0][len(v) - 1:]))
    a = arrays["vertex"]
    if a.enabled:
        v = as_float(a, fetch(a, idx, "glArrayElement"), True)[0].tolist()
        s.rec.add_vertices([v + [0.0, 1.0][len(v) - 2:]])
    return None


# ---- buffer objects ------------------------------------------------------------------------

def gen_buffers(s, n):
    real = _real(s)
    if _inside(s):
        return []
    if n < 0:
        real.fail(E_VALUE)
        return []
    c = client(real)
    names, k = [], 1
    while len(names) < n:
        if k not in c.buffers:
            names.append(k)
            c.buffers[k] = None
        k += 1
    return names


def delete_buffers(s, names):
    real = _real(s)
    if _inside(s):
        return E_OP
    c = client(real)
    for name in names:
        name = int(name)
        buf = c.buffers.pop(name, None) if name else None
        if buf is None:
            continue
        for t, b in c.bound.items():
            if b is buf:
                c.bound[t] = None
        for a in c.arrays.values():
            if a.buffer is buf:
                a.buffer = None
        if c.last is not None:
            c.last[4].release()
            c.last = None


def is_buffer(s, name):
    real = _real(s)
    if _inside(s):
        return False
    return client(real).buffers.get(int(name)) is not None


def bind_buffer(s, target, name):
    real = _real(s)
    if target not in TARGETS:
        return real.fail(E_ENUM)
    if _inside(s):
        return E_OP
    name = int(name)
    if name and target in (PIXEL_PACK, PIXEL_UNPACK):
        not_supported("glBindBuffer", "pixel buffer objects (GL_PIXEL_PACK_BUFFER / GL_PIXEL_UNPACK_BUFFER)")
    c = client(real)
    if name == 0:
        c.bound[target] = None
        return None
    buf = c.buffers.get(name)
    if buf is None:
        buf = c.buffers[name] = Buffer(name)
    c.bound[target] = buf


def _bound(real, target):
    """The buffer bound to target, or an error code."""
    if target not in TARGETS:
        return real.fail(E_ENUM)
    buf = client(real).bound[target]
    if buf is None:
        return real.fail(E_OP)
    return buf


def raw_bytes(data, size=None):
    """Bytes of data given to glBufferData / glBufferSubData, as a uint8 array."""
    if data is None:
        return None
    if isinstance(data, np.ndarray):
        b = np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    elif isinstance(data, (bytes, bytearray, memoryview)) or hasattr(data, "_type_") or hasattr(data, "_length_"):
        b = np.frombuffer(bytes(memoryview(data).cast("B")), np.uint8)
    else:
        b = np.ascontiguousarray(np.asarray(data, np.float32)).reshape(-1).view(np.uint8)
    return b if size is None else b[:size]


def buffer_data(s, target, size, data, usage):
    real = _real(s)
    if _inside(s):
        return E_OP
    buf = _bound(real, target)
    if isinstance(buf, int):
        return buf
    if size < 0:
        return real.fail(E_VALUE)
    if usage not in USAGES:
        return real.fail(E_ENUM)
    if buf.mapped is not None:
        buf.mapped = None
    raw = raw_bytes(data, size)
    new = np.zeros(int(size), np.uint8)
    if raw is not None:
        if len(raw) < size:
            raise Error(f"glBufferData: {size} bytes asked for, {len(raw)} given")
        new[:] = raw
    buf.data, buf.usage = new, usage
    buf.version += 1


def buffer_sub_data(s, target, offset, size, data):
    real = _real(s)
    if _inside(s):
        return E_OP
    buf = _bound(real, target)
    if isinstance(buf, int):
        return buf
    if offset < 0 or size < 0 or offset + size > len(buf.data):
        return real.fail(E_VALUE)
    if buf.mapped is not None:
        return real.fail(E_OP)
    raw = raw_bytes(data, size)
    if raw is None or len(raw) < size:
        raise Error(f"glBufferSubData: {size} bytes asked for, {0 if raw is None else len(raw)} given")
    buf.data[offset:offset + size] = raw
    buf.version += 1


def get_buffer_sub_data(s, target, offset, size):
    real = _real(s)
    if _inside(s):
        return None
    buf = _bound(real, target)
    if isinstance(buf, int):
        return None
    if offset < 0 or size < 0 or offset + size > len(buf.data):
        real.fail(E_VALUE)
        return None
    if buf.mapped is not None:
        real.fail(E_OP)
        return None
    return buf.data[offset:offset + size].copy()


_BUFFER_PARAMS = {GL["GL_BUFFER_SIZE"]: lambda b: len(b.data), GL["GL_BUFFER_USAGE"]: lambda b: b.usage,
                  GL["GL_BUFFER_ACCESS"]: lambda b: b.mapped or GL["GL_READ_WRITE"],
                  GL["GL_BUFFER_MAPPED"]: lambda b: int(b.mapped is not None)}


def get_buffer_parameter(s, target, pname):
    real = _real(s)
    if _inside(s):
        return None
    if target not in TARGETS:
        real.fail(E_ENUM)
        return None
    if pname not in _BUFFER_PARAMS:
        real.fail(E_ENUM)
        return None
    buf = _bound(real, target)
    if isinstance(buf, int):
        return None
    return _BUFFER_PARAMS[pname](buf)


def map_buffer(s, target, access):
    """A numpy uint8 array on the buffer's memory (writes land in the buffer)."""
    real = _real(s)
    if _inside(s):
        return None
    if target not in TARGETS:
        real.fail(E_ENUM)
        return None
    if access not in ACCESS:
        real.fail(E_ENUM)
        return None
    buf = _bound(real, target)
    if isinstance(buf, int):
        return None
    if buf.mapped is not None:
        real.fail(E_OP)
        return None
    buf.mapped = access
    return buf.data


def unmap_buffer(s, target):
    real = _real(s)
    if _inside(s):
        return False
    buf = _bound(real, target)
    if isinstance(buf, int):
        return False
    if buf.mapped is None:
        real.fail(E_OP)
        return False
    buf.mapped = None
    buf.version += 1
    c = client(real)
    if c.last is not None:
        c.last[4].release()
        c.last = None
    return True


# ---- queries --------------------------------------------------------------------------------

def _array_get(kind, what):
    def get(s):
        a = client(s).arrays[kind]
        if what == "size":
            return (a.size,)
        if what == "type":
            return (a.type,)
        if what == "stride":
            return (a.stride,)
        return (a.buffer.name if a.buffer is not None else 0,)
    return get


for _kind, _spec in SPECS.items():
    _GETTERS[_spec.cap] = (lambda k: lambda s: (client(s).arrays[k].enabled,))(_kind)
    _whats = (["size"] if _spec.sized else []) + (["type"] if _spec.typed else []) + ["stride", "buffer"]
    for _what in _whats:
        _pn = f"GL_{_spec.stem}_ARRAY_{'BUFFER_BINDING' if _what == 'buffer' else _what.upper()}"
        _GETTERS[GL[_pn]] = _array_get(_kind, _what)
for _t, _pn in ((ARRAY_BUFFER, "GL_ARRAY_BUFFER_BINDING"), (ELEMENT_ARRAY_BUFFER, "GL_ELEMENT_ARRAY_BUFFER_BINDING"),
                (PIXEL_PACK, "GL_PIXEL_PACK_BUFFER_BINDING"), (PIXEL_UNPACK, "GL_PIXEL_UNPACK_BUFFER_BINDING")):
    _GETTERS[GL[_pn]] = (lambda t: lambda s: (getattr(client(s).bound[t], "name", 0),))(_t)
_GETTERS[GL["GL_MAX_ELEMENTS_VERTICES"]] = lambda s: (MAX_ELEMENTS,)
_GETTERS[GL["GL_MAX_ELEMENTS_INDICES"]] = lambda s: (MAX_ELEMENTS,)
_GETTERS[GL["GL_CLIENT_ACTIVE_TEXTURE"]] = lambda s: (GL["GL_TEXTURE0"],)
