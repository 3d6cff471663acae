"""Vertex arrays and buffer objects against Mesa: every array type and stride, the 14
interleaved formats, indexed and not, client memory and buffer objects, glArrayElement
inside glBegin/glEnd, arrays compiled into display lists, errors and array state."""
import ctypes
import struct

import numpy as np
import pytest

import fixedgl
from fixedgl import GL as FGL
from tests.harness import compare, perspective_view, run_fixedgl

# numpy types of the GL types
NP = {"GL_BYTE": np.int8, "GL_UNSIGNED_BYTE": np.uint8, "GL_SHORT": np.int16, "GL_UNSIGNED_SHORT": np.uint16,
      "GL_INT": np.int32, "GL_UNSIGNED_INT": np.uint32, "GL_FLOAT": np.float32, "GL_DOUBLE": np.float64}
# the largest value of each integer type (normalized arrays map it to 1)
TOP = {"GL_BYTE": 127, "GL_UNSIGNED_BYTE": 255, "GL_SHORT": 32767, "GL_UNSIGNED_SHORT": 65535,
       "GL_INT": 2147483647, "GL_UNSIGNED_INT": 4294967295}


def _ortho(gl, extent=10.0):
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-extent, extent, -extent, extent, -extent, extent)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _grid(n=4, cell=4.0):
    """n x n quads as (4 n^2, 3) integer-valued corners, counter-clockwise."""
    out = []
    for i in range(n):
        for j in range(n):
            x, y = -8.0 + i * cell, -8.0 + j * cell
            out += [(x, y, 0.0), (x + cell - 0.5, y, 0.0), (x + cell - 0.5, y + cell - 0.5, 0.0), (x, y + cell - 0.5, 0.0)]
    return np.array(out, np.float64)


def _colors(k, size, type):
    rng = np.random.default_rng(7)
    c = rng.random((k, size))
    if size == 4:
        c[:, 3] = 1.0
    if type in TOP:
        return np.round(c * TOP[type]).astype(NP[type])
    return c.astype(NP[type])


def _strided(values, pad):
    """Elements padded to a stride of their size + pad bytes, as bytes (PyOpenGL passes
    bytes through as they are)."""
    k = len(values)
    raw = np.ascontiguousarray(values).view(np.uint8).reshape(k, -1)
    out = np.zeros((k, raw.shape[1] + pad), np.uint8)
    out[:, :raw.shape[1]] = raw
    return out.tobytes(), raw.shape[1] + pad


def _array(gl, pointer, kind, size, type, values, pad):
    if pad:
        data, stride = _strided(values, pad)
    else:
        data, stride = values, 0
    if kind == "normal":
        pointer(getattr(gl, type), stride, data)
    else:
        pointer(size, getattr(gl, type), stride, data)


def _array_state(gl):
    for stem in ("VERTEX", "COLOR", "TEXTURE_COORD"):
        for what in ("SIZE", "TYPE", "STRIDE"):
            gl.glGetIntegerv(getattr(gl, f"GL_{stem}_ARRAY_{what}"))
    gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE)
    gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_STRIDE)
    for cap in ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_TEXTURE_COORD_ARRAY"):
        gl.glIsEnabled(getattr(gl, cap))
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glGetError()


# ---- every type, size and stride ------------------------------------------------------------

def vertex_type_scene(gl, type, comps, pad):
    size = comps
    _ortho(gl)
    v = _grid()
    if size == 2:
        v = v[:, :2]
    elif size == 4:
        v = np.hstack([v, np.ones((len(v), 1))]) * np.repeat([1.0, 2.0], len(v) // 2)[:, None]
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    _array(gl, gl.glVertexPointer, "vertex", size, type, v.astype(NP[type]), pad)
    gl.glColor3f(0.9, 0.6, 0.2)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    _array_state(gl)


@pytest.mark.parametrize("pad", [0, 4])
@pytest.mark.parametrize("size", [2, 3, 4])
@pytest.mark.parametrize("type", ["GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"])
def test_vertex_types(reference, type, size, pad):
    compare(reference, vertex_type_scene, type=type, comps=size, pad=pad)


def color_type_scene(gl, type, comps, pad):
    size = comps
    _ortho(gl)
    v = _grid().astype(np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    _array(gl, gl.glColorPointer, "color", size, type, _colors(len(v), size, type), pad)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    _array_state(gl)


@pytest.mark.parametrize("pad", [0, 8])
@pytest.mark.parametrize("size", [3, 4])
@pytest.mark.parametrize("type", list(NP))
def test_color_types(reference, type, size, pad):
    compare(reference, color_type_scene, type=type, comps=size, pad=pad)


def bgra_scene(gl):
    _ortho(gl)
    v = _grid().astype(np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, 0, _colors(len(v), 4, "GL_UNSIGNED_BYTE"))
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    _array_state(gl)


def test_bgra_colors(reference):
    compare(reference, bgra_scene)


def normal_type_scene(gl, type, pad):
    perspective_view(gl, (0.0, 0.0, 30.0), 40.0, 60.0, (0.0, 0.0, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    v = _grid().astype(np.float32)
    rng = np.random.default_rng(3)
    n = rng.random((len(v), 3)) * 2.0 - 1.0
    n[:, 2] = 1.0
    n /= np.linalg.norm(n, axis=1)[:, None]
    n = np.round(n * TOP[type]).astype(NP[type]) if type in TOP else n.astype(NP[type])
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    _array(gl, gl.glNormalPointer, "normal", 3, type, n, pad)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    _array_state(gl)


@pytest.mark.parametrize("pad", [0, 2])
@pytest.mark.parametrize("type", ["GL_BYTE", "GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"])
def test_normal_types(reference, type, pad):
    compare(reference, normal_type_scene, type=type, pad=pad)


def _checker(gl):
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    img = np.zeros((8, 8, 4), np.uint8)
    img[...] = (40, 60, 200, 255)
    img[(np.add.outer(np.arange(8), np.arange(8)) & 1) == 1] = (230, 220, 90, 255)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glEnable(gl.GL_TEXTURE_2D)


def texcoord_type_scene(gl, type, comps, pad):
    size = comps
    _ortho(gl)
    _checker(gl)
    v = _grid(2, 8.0).astype(np.float32)
    corners = np.tile(np.array([[0, 0], [2, 0], [2, 2], [0, 2]], np.float64), (len(v) // 4, 1))
    t = np.hstack([corners, np.zeros((len(v), 1)), np.ones((len(v), 1))])[:, :size]
    if size == 1:
        t = corners[:, :1]
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    _array(gl, gl.glTexCoordPointer, "texcoord", size, type, t.astype(NP[type]), pad)
    gl.glTexCoord4f(0.3, 0.6, 0.0, 1.0)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    _array_state(gl)


@pytest.mark.parametrize("pad", [0, 4])
@pytest.mark.parametrize("size", [1, 2, 3, 4])
@pytest.mark.parametrize("type", ["GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"])
def test_texcoord_types(reference, type, size, pad):
    compare(reference, texcoord_type_scene, type=type, comps=size, pad=pad)


# ---- modes and drawing state as in immediate mode -------------------------------------------

MODES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
         "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]


def _ring(k=14):
    a = np.linspace(0.0, 2.0 * np.pi, k, endpoint=False)
    v = np.stack([7.0 * np.cos(a), 7.0 * np.sin(a) * 0.8, 0.5 * np.sin(3 * a)], 1)
    return v.astype(np.float32), _colors(k, 4, "GL_FLOAT")


def modes_scene(gl, mode, shade, poly):
    _ortho(gl)
    gl.glShadeModel(getattr(gl, shade))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, poly))
    gl.glPointSize(3.0)
    v, c = _ring()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, c)
    gl.glDrawArrays(getattr(gl, mode), 1, 13)
    gl.glTranslatef(1.0, 1.0, 0.0)
    gl.glScalef(0.5, 0.5, 1.0)
    gl.glDrawArrays(getattr(gl, mode), 0, 14)
    _array_state(gl)


@pytest.mark.parametrize("poly", ["GL_FILL", "GL_LINE"])
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", MODES)
def test_modes(reference, mode, shade, poly):
    compare(reference, modes_scene, mode=mode, shade=shade, poly=poly)


def lit_quads_scene(gl, clipped):
    """Lit, smooth quads partly outside the view (Mesa's quad split follows clipping)."""
    perspective_view(gl, (0.0, 6.0, 14.0 if not clipped else 9.0), 45.0, 60.0, (0.0, 0.0, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 5.0, 3.0, 1.0))
    n = 24
    s = 20.0 / n
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    x, z = (-10.0 + i * s).ravel(), (-10.0 + j * s).ravel()
    y = np.zeros_like(x)
    quads = np.stack([np.stack([x, y, z], 1), np.stack([x, y, z + s], 1),
                      np.stack([x + s, y, z + s], 1), np.stack([x + s, y, z], 1)], 1).reshape(-1, 3)
    col = np.where(((i + j) & 1).ravel()[:, None], (0.9, 0.9, 0.9), (0.2, 0.3, 0.5))
    col = np.repeat(col, 4, 0).astype(np.float32)
    nrm = np.tile(np.array([[0.0, 1.0, 0.0]], np.float32), (len(quads), 1))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, quads.astype(np.float32))
    gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(quads))
    _array_state(gl)


@pytest.mark.parametrize("clipped", [False, True])
def test_lit_quads(reference, clipped):
    compare(reference, lit_quads_scene, clipped=clipped)


# ---- interleaved arrays ----------------------------------------------------------------------

FORMATS = {"GL_V2F": "v2", "GL_V3F": "v3", "GL_C4UB_V2F": "c4ub v2", "GL_C4UB_V3F": "c4ub v3",
           "GL_C3F_V3F": "c3 v3", "GL_N3F_V3F": "n v3", "GL_C4F_N3F_V3F": "c4 n v3", "GL_T2F_V3F": "t2 v3",
           "GL_T4F_V4F": "t4 v4", "GL_T2F_C4UB_V3F": "t2 c4ub v3", "GL_T2F_C3F_V3F": "t2 c3 v3",
           "GL_T2F_N3F_V3F": "t2 n v3", "GL_T2F_C4F_N3F_V3F": "t2 c4 n v3", "GL_T4F_C4F_N3F_V4F": "t4 c4 n v4"}


def _interleaved(fmt, pad):
    v = _grid(3, 5.0)
    c = _colors(len(v), 4, "GL_FLOAT")
    corners = np.tile(np.array([[0, 0], [2, 0], [2, 2], [0, 2]], np.float64), (len(v) // 4, 1))
    out = b""
    for k in range(len(v)):
        rec = b""
        for part in FORMATS[fmt].split():
            if part == "c4ub":
                rec += bytes(int(round(x * 255)) for x in c[k])
            elif part[0] == "c":
                rec += struct.pack(f"{part[1]}f", *c[k][:int(part[1])])
            elif part == "n":
                rec += struct.pack("3f", 0.0, 0.6, 0.8)
            elif part[0] == "t":
                t = (*corners[k], 0.0, 1.0)
                rec += struct.pack(f"{part[1]}f", *t[:int(part[1])])
            else:
                p = (*v[k], 1.0)
                rec += struct.pack(f"{part[1]}f", *p[:int(part[1])])
        out += rec + bytes(pad)
    return out, len(v), (len(rec) + pad if pad else 0)


def interleaved_scene(gl, fmt, pad, buffer):
    _ortho(gl)
    _checker(gl)
    gl.glEnable(gl.GL_LIGHTING) if " n " in f" {FORMATS[fmt]} " else None
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)    # glInterleavedArrays disables it
    data, k, stride = _interleaved(fmt, pad)
    gl.glColor3f(0.8, 0.4, 0.4)
    if buffer:
        b = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, len(data), data, gl.GL_STATIC_DRAW)
        gl.glInterleavedArrays(getattr(gl, fmt), stride, None)
        gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_BUFFER_BINDING)
    else:
        gl.glInterleavedArrays(getattr(gl, fmt), stride, data)
    gl.glDrawArrays(gl.GL_QUADS, 0, k)
    gl.glIsEnabled(gl.GL_EDGE_FLAG_ARRAY)
    _array_state(gl)


@pytest.mark.parametrize("buffer", [False, True])
@pytest.mark.parametrize("pad", [0, 8])
@pytest.mark.parametrize("fmt", list(FORMATS))
def test_interleaved(reference, fmt, pad, buffer):
    compare(reference, interleaved_scene, fmt=fmt, pad=pad, buffer=buffer)


# ---- indexed draws ---------------------------------------------------------------------------

def _mesh():
    """A 5 x 5 grid of shared vertices and the quads between them."""
    n = 5
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    v = np.stack([-8.0 + 4.0 * i.ravel(), -8.0 + 4.0 * j.ravel() + 0.3 * i.ravel(), np.zeros(n * n)], 1)
    q = []
    for a in range(n - 1):
        for b in range(n - 1):
            q += [a * n + b, (a + 1) * n + b, (a + 1) * n + b + 1, a * n + b + 1]
    return v.astype(np.float32), _colors(n * n, 3, "GL_FLOAT"), np.array(q)


def indexed_scene(gl, type, call, buffer):
    _ortho(gl)
    v, c, q = _mesh()
    q = q.astype(NP[type])
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    if buffer:
        vb, ib = gl.glGenBuffers(2)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vb)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, v.nbytes + c.nbytes, None, gl.GL_DYNAMIC_DRAW)
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, v.nbytes, v)
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, v.nbytes, c.nbytes, c)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, ctypes.c_void_p(v.nbytes))
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ib)
        gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, q.nbytes, q, gl.GL_STATIC_DRAW)
        gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)
        gl.glGetIntegerv(gl.GL_ELEMENT_ARRAY_BUFFER_BINDING)
        gl.glGetIntegerv(gl.GL_COLOR_ARRAY_BUFFER_BINDING)
        gl.glGetBufferSubData(gl.GL_ELEMENT_ARRAY_BUFFER, 0, 8)
        half = ctypes.c_void_p(q.nbytes // 2)
        first = None
    else:
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, c)
        half, first = q[len(q) // 2:], q
    t = getattr(gl, type)
    k = len(q) // 2
    if call == "elements":
        gl.glDrawElements(gl.GL_QUADS, k, t, first)
        gl.glTranslatef(0.5, 0.5, 0.0)
        gl.glDrawElements(gl.GL_LINE_LOOP, k, t, half)
    elif call == "range":
        gl.glDrawRangeElements(gl.GL_QUADS, 0, 24, k, t, first)
        gl.glTranslatef(0.5, 0.5, 0.0)
        gl.glDrawRangeElements(gl.GL_POINTS, 0, 24, k, t, half)
    else:
        gl.glDrawElements(gl.GL_TRIANGLE_STRIP, k - 3, t, half)
    _array_state(gl)


@pytest.mark.parametrize("buffer", [False, True])
@pytest.mark.parametrize("call", ["elements", "range", "strip"])
@pytest.mark.parametrize("type", ["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"])
def test_indexed(reference, type, call, buffer):
    compare(reference, indexed_scene, type=type, call=call, buffer=buffer)


def indexed_modes_scene(gl, mode, shade, poly):
    """Every mode through glDrawElements (Mesa splits indexed quads along v1-v3 even when smooth)."""
    _ortho(gl)
    gl.glShadeModel(getattr(gl, shade))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, poly))
    v, c = _ring(14)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, c)
    idx = np.array([0, 2, 4, 6, 8, 10, 12, 1, 3, 5, 7, 9, 11, 13], np.uint16)
    gl.glDrawElements(getattr(gl, mode), 12, gl.GL_UNSIGNED_SHORT, idx)
    gl.glTranslatef(1.0, 1.0, 0.0)
    gl.glScalef(0.5, 0.5, 1.0)
    gl.glDrawElements(getattr(gl, mode), 14, gl.GL_UNSIGNED_SHORT, np.arange(14, dtype=np.uint16))
    _array_state(gl)


@pytest.mark.parametrize("poly", ["GL_FILL", "GL_LINE"])
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", MODES)
def test_indexed_modes(reference, mode, shade, poly):
    compare(reference, indexed_modes_scene, mode=mode, shade=shade, poly=poly)


def typed_elements_scene(gl, suffix):
    _ortho(gl)
    v, c, q = _mesh()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointerf(v)
    gl.glColorPointerf(c)
    getattr(gl, f"glDrawElements{suffix}")(gl.GL_QUADS, q[:32].astype({"ub": np.uint8, "us": np.uint16,
                                                                       "ui": np.uint32}[suffix]))
    _array_state(gl)


@pytest.mark.parametrize("suffix", ["ub", "us", "ui"])
def test_typed_draw_elements(reference, suffix):
    compare(reference, typed_elements_scene, suffix=suffix)


def typed_pointers_scene(gl, suffix):
    _ortho(gl)
    v = _grid(3, 5.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    getattr(gl, "glVertexPointer" + {"ub": "f", "us": "s", "ui": "i", "b": "b"}.get(suffix, suffix))(v)
    t = {"f": "GL_FLOAT", "d": "GL_DOUBLE", "i": "GL_INT", "s": "GL_SHORT", "b": "GL_BYTE", "ub": "GL_UNSIGNED_BYTE",
         "us": "GL_UNSIGNED_SHORT", "ui": "GL_UNSIGNED_INT"}[suffix]
    getattr(gl, "glColorPointer" + suffix)(_colors(len(v), 3, t))
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    _array_state(gl)


@pytest.mark.parametrize("suffix", ["f", "d", "i", "s", "b", "ub", "us", "ui"])
def test_typed_pointers(reference, suffix):
    compare(reference, typed_pointers_scene, suffix=suffix)


def multi_draw_scene(gl, buffer):
    _ortho(gl)
    v, c = _ring(14)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, c)
    gl.glMultiDrawArrays(gl.GL_TRIANGLE_FAN, np.array([0, 5, 9], np.int32), np.array([5, 4, 5], np.int32), 3)
    gl.glTranslatef(0.5, -0.5, 0.0)
    gl.glMultiDrawArrays(gl.GL_LINE_STRIP, np.array([0, 7], np.int32), np.array([7, 7], np.int32), 2)
    if buffer:
        idx = np.array([0, 3, 6, 9, 1, 4, 7, 10, 13], np.uint16)
        ib = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ib)
        gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, gl.GL_STATIC_DRAW)
        gl.glTranslatef(-1.0, 0.0, 0.0)
        offsets = (ctypes.c_void_p * 2)(0, 8)
        gl.glMultiDrawElements(gl.GL_POLYGON, np.array([4, 5], np.int32), gl.GL_UNSIGNED_SHORT, offsets, 2)
    _array_state(gl)


@pytest.mark.parametrize("buffer", [False, True])
def test_multi_draw(reference, buffer):
    compare(reference, multi_draw_scene, buffer=buffer)


# ---- glArrayElement, current attributes ------------------------------------------------------

def array_element_scene(gl):
    _ortho(gl)
    v, c = _ring(12)
    n = np.tile(np.array([[0.0, 0.6, 0.8]], np.float32), (12, 1))
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, c)
    gl.glNormalPointer(gl.GL_FLOAT, 0, n)
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 12)
    _array_state(gl)                    # a draw leaves the current attributes
    gl.glTranslatef(1.0, 0.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in (0, 3, 6, 1, 5, 9):
        gl.glArrayElement(i)
    gl.glColor3f(1.0, 1.0, 1.0)         # the immediate calls mix with array elements
    gl.glVertex3f(-2.0, -2.0, 0.0)
    gl.glArrayElement(10)
    gl.glArrayElement(11)
    gl.glEnd()
    _array_state(gl)                    # the last element's colour and normal
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glArrayElement(4)                # outside glBegin/glEnd: sets the normal
    _array_state(gl)


def test_array_element(reference):
    compare(reference, array_element_scene)


# ---- arrays in display lists -----------------------------------------------------------------

def arrays_in_lists_scene(gl, mode):
    _ortho(gl)
    v, c, q = _mesh()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, c)
    gl.glNewList(1, getattr(gl, mode))
    gl.glDrawElements(gl.GL_QUADS, 32, gl.GL_UNSIGNED_INT, q.astype(np.uint32))
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glDrawArrays(gl.GL_LINE_STRIP, 0, 25)
    gl.glBegin(gl.GL_POINTS)
    gl.glArrayElement(3)
    gl.glArrayElement(7)
    gl.glEnd()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)     # runs now: not in the list
    gl.glEndList()
    _array_state(gl)
    c[:] = 1.0                                     # the list keeps the data it was compiled with
    v[:, 0] *= 0.5
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glLoadIdentity()
    gl.glTranslatef(-1.0, 0.0, 0.0)
    gl.glCallList(1)
    _array_state(gl)                               # the list's glArrayElement set the colour
    gl.glDrawArrays(gl.GL_POINTS, 0, 25)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_arrays_in_lists(reference, mode):
    compare(reference, arrays_in_lists_scene, mode=mode)


# ---- errors and queries ----------------------------------------------------------------------

def errors_scene(gl):
    _ortho(gl)
    gl.glEnable(gl.GL_VERTEX_ARRAY)          # Mesa's compatibility profile: client state
    gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    gl.glDisable(gl.GL_VERTEX_ARRAY)
    gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_LIGHTING)
    gl.glDisableClientState(gl.GL_TEXTURE_2D)
    v = np.zeros((3, 3), np.float32)
    gl.glVertexPointer(1, gl.GL_FLOAT, 0, v)
    gl.glVertexPointer(5, gl.GL_UNSIGNED_BYTE, 0, v)
    gl.glVertexPointer(3, gl.GL_UNSIGNED_BYTE, 0, v)
    gl.glVertexPointer(3, gl.GL_FLOAT, -1, v)
    gl.glVertexPointer(3, gl.GL_BYTE, -1, v)
    gl.glVertexPointer(gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, 0, v)
    gl.glColorPointer(gl.GL_BGRA, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(2, gl.GL_FLOAT, 0, v)
    gl.glNormalPointer(gl.GL_UNSIGNED_BYTE, 0, v)
    gl.glTexCoordPointer(2, gl.GL_BYTE, 0, v)
    gl.glTexCoordPointer(5, gl.GL_FLOAT, 0, v)
    gl.glVertexPointer(3, gl.GL_FLOAT, 5000, v)
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_STRIDE)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDrawArrays(0x20, 0, 3)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, -1)
    gl.glDrawArrays(0x20, 0, -3)
    gl.glDrawArrays(gl.GL_PATCHES, 0, 3)
    idx = np.array([0, 1, 2], np.uint32)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_FLOAT, idx)
    gl.glDrawElements(gl.GL_TRIANGLES, -3, gl.GL_UNSIGNED_INT, idx)
    gl.glDrawElements(0x20, 3, gl.GL_UNSIGNED_INT, idx)
    gl.glDrawElements(0x20, 3, gl.GL_FLOAT, idx)
    gl.glDrawElements(0x20, -3, gl.GL_FLOAT, idx)
    gl.glDrawRangeElements(gl.GL_TRIANGLES, 5, 2, 3, gl.GL_UNSIGNED_INT, idx)
    gl.glDrawRangeElements(0x20, 5, 2, 3, gl.GL_UNSIGNED_INT, idx)
    gl.glMultiDrawArrays(gl.GL_TRIANGLES, np.array([0], np.int32), np.array([-3], np.int32), 1)
    gl.glMultiDrawArrays(gl.GL_TRIANGLES, np.array([0], np.int32), np.array([3], np.int32), -1)
    gl.glInterleavedArrays(gl.GL_FLOAT, 0, v)
    gl.glInterleavedArrays(gl.GL_V3F, -1, v)
    gl.glInterleavedArrays(gl.GL_FLOAT, -1, v)
    gl.glGetPointerv(gl.GL_VERTEX_ARRAY)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glEnd()
    gl.glGetError()
    for call in ("ecs", "da", "da-", "de", "isen", "gen", "inter", "bind"):
        gl.glBegin(gl.GL_TRIANGLES)
        if call == "ecs":
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        elif call == "da":
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        elif call == "da-":
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, -1)
        elif call == "de":
            gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, idx)
        elif call == "isen":
            gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
        elif call == "gen":
            gl.glGenBuffers(1)
        elif call == "inter":
            gl.glInterleavedArrays(gl.GL_V3F, 0, v)
        else:
            gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        gl.glEnd()
        gl.glGetError()
    _array_state(gl)


def test_errors(reference):
    compare(reference, errors_scene)


def buffer_errors_scene(gl):
    _ortho(gl)
    data = np.arange(12, dtype=np.float32)
    b = gl.glGenBuffers(1)
    gl.glIsBuffer(b)                          # not a buffer until bound
    gl.glBindBuffer(gl.GL_TEXTURE_2D, b)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, None, gl.GL_STATIC_DRAW)    # none bound
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
    gl.glIsBuffer(b)
    gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, -1, None, gl.GL_STATIC_DRAW)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, None, gl.GL_TEXTURE_2D)
    gl.glBufferData(gl.GL_TEXTURE_2D, 16, None, gl.GL_STATIC_DRAW)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, data.nbytes, data, gl.GL_STREAM_DRAW)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 40, 16, data)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, -4, 4, data)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, 8, np.array([7.0, 9.0], np.float32))
    gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 20)
    gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 40, 20)
    gl.glVertexPointer(2, gl.GL_FLOAT, 8, ctypes.c_void_p(4))
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_BUFFER_BINDING)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_BUFFER_BINDING)      # the array keeps its buffer
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, 4, data)
    gl.glDeleteBuffers(1, [b])
    gl.glIsBuffer(b)
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_BUFFER_BINDING)      # deleting it unbinds it
    gl.glIsBuffer(0)
    gl.glGetIntegerv(gl.GL_MAX_ELEMENTS_VERTICES)
    gl.glGetIntegerv(gl.GL_MAX_ELEMENTS_INDICES)
    gl.glGetError()


def test_buffer_errors(reference):
    compare(reference, buffer_errors_scene)


# ---- fixedgl only: what PyOpenGL gives back, and what is not drawn ---------------------------

def test_get_pointer_returns_the_data():
    def scene(gl):
        v = np.zeros((3, 3), np.float32)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
        assert gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) is v
        d = np.zeros((3, 3), np.float64)
        kept = gl.glVertexPointer(3, gl.GL_FLOAT, 0, d)      # converted, as PyOpenGL converts
        assert kept.dtype == np.float32 and gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) is kept
        b = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, ctypes.c_void_p(24))
        assert gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) == 24
    run_fixedgl(scene)


def test_map_buffer_writes_land():
    def scene(gl):
        _ortho(gl)
        b = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 36, None, gl.GL_DYNAMIC_DRAW)
        m = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY)
        m.view(np.float32)[:] = [-8, -8, 0, 8, -8, 0, 0, 8, 0]
        assert gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED) == 1
        assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        assert list(gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 12, 4).view(np.float32)) == [8.0]
    img, _ = run_fixedgl(scene)
    assert img[64, 64, 0] == 255


@pytest.mark.parametrize("kind", ["GL_EDGE_FLAG_ARRAY", "GL_FOG_COORD_ARRAY", "GL_SECONDARY_COLOR_ARRAY",
                                  "GL_INDEX_ARRAY"])
def test_undrawn_arrays_raise(kind):
    def scene(gl):
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros((3, 3), np.float32))
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(getattr(gl, kind))
        with pytest.raises(fixedgl.NotSupported):
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glDisableClientState(getattr(gl, kind))
    run_fixedgl(scene)


def test_reading_past_an_array_raises():
    def scene(gl):
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros((3, 3), np.float32))
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        with pytest.raises(fixedgl.Error):
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)
    run_fixedgl(scene)


def test_names():
    assert FGL.glVertexPointerb.__name__ == "glVertexPointerb"




def list_quads_scene(gl, mode, shade):
    """Smooth quads with per-vertex colours in a list: Mesa's lists draw them as indexed
    triangles split along v1-v3, while COMPILE_AND_EXECUTE's execution is immediate mode."""
    _ortho(gl)
    gl.glShadeModel(getattr(gl, shade))
    v, c, q = _mesh()
    gl.glNewList(1, getattr(gl, mode))
    gl.glBegin(gl.GL_QUADS)
    for i in q[:32]:
        gl.glColor3fv(c[i])
        gl.glVertex3fv(v[i])
    gl.glEnd()
    gl.glEndList()
    gl.glTranslatef(4.0, 0.0, 0.0)
    gl.glCallList(1)


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_list_quads_split_as_mesa(reference, mode, shade):
    compare(reference, list_quads_scene, mode=mode, shade=shade)


def redraw_scene(gl, buffer):
    """The same big draw twice with its memory changed in between (in place, or by
    glBufferSubData): the second draw reads the new values."""
    _ortho(gl)
    v = _grid(16, 1.0).astype(np.float32)          # 1024 vertices
    c = _colors(len(v), 3, "GL_FLOAT")
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    if buffer:
        b = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, v.nbytes + c.nbytes, None, gl.GL_STATIC_DRAW)
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, v.nbytes, v)
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, v.nbytes, c.nbytes, c)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, ctypes.c_void_p(v.nbytes))
    else:
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, c)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    c[: len(c) // 2] = (1.0, 0.2, 0.2)
    if buffer:
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, v.nbytes, c.nbytes, c)
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glColor3f(0.2, 0.9, 0.2)
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v) // 2)
    _array_state(gl)


@pytest.mark.parametrize("buffer", [False, True])
def test_redraw_reads_new_memory(reference, buffer):
    compare(reference, redraw_scene, buffer=buffer)



def draw_in_list_begin_scene(gl):
    """A glDrawArrays compiled between the list's own glBegin and glEnd: Mesa records a
    GL_INVALID_OPERATION (raised when the list runs) and its elements join the open primitive."""
    _ortho(gl)
    v, c = _ring(6)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glEnd()
    gl.glEndList()
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)
    gl.glCallList(1)
    gl.glGetError()
    gl.glDrawArrays(gl.GL_TRIANGLES, 3, 3)


def test_draw_in_list_begin(reference):
    compare(reference, draw_in_list_begin_scene)


def feedback_scene(gl, indexed):
    """Array draws in GL_FEEDBACK and GL_SELECT go through the same stages as immediate mode."""
    from tests.test_select import _feedback, _records
    perspective_view(gl, (0.3, 0.4, 3.0), 50.0, 10.0, (0.0, 0.0, 0.0))
    v = np.array([[-1.0, -1.0, 0.0], [1.0, -0.8, 0.5], [0.0, 1.0, 2.7], [-0.5, -0.5, -1.0], [0.5, -0.5, -1.0],
                  [0.5, 0.5, -1.2], [-0.5, 0.5, -1.2]], np.float32)
    c = _colors(len(v), 4, "GL_FLOAT")
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, c)
    gl.glFeedbackBuffer(2000, gl.GL_3D_COLOR)
    gl.glRenderMode(gl.GL_FEEDBACK)
    if indexed:
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_BYTE, np.array([2, 0, 1], np.uint8))
        gl.glDrawElements(gl.GL_LINE_LOOP, 4, gl.GL_UNSIGNED_BYTE, np.array([3, 5, 4, 6], np.uint8))
        gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_BYTE, np.array([3, 4, 5, 6], np.uint8))
    else:
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glDrawArrays(gl.GL_QUADS, 3, 4)
        gl.glDrawArrays(gl.GL_LINE_STRIP, 2, 4)
    _feedback(gl, gl.glRenderMode(gl.GL_RENDER))
    gl.glSelectBuffer(64)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(7)
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 3, 4)
    gl.glLoadName(8)
    gl.glDrawArrays(gl.GL_POINTS, 0, 2)
    _records(gl, gl.glRenderMode(gl.GL_RENDER))


@pytest.mark.parametrize("indexed", [False, True])
def test_feedback_and_select(reference, indexed):
    compare(reference, feedback_scene, indexed=indexed)


def _outside_reference(pos, mvp):
    """The clip test summed plainly: x m0 + y m1 + z m2 + w m3 per row, float32."""
    x, y, z, w = pos[:, 0], pos[:, 1], pos[:, 2], pos[:, 3]
    with np.errstate(all="ignore"):
        rows = [x * mvp[r, 0] + y * mvp[r, 1] + z * mvp[r, 2] + w * mvp[r, 3] for r in range(4)]
        return ~(np.abs(rows[0]) <= rows[3]) | ~(np.abs(rows[1]) <= rows[3]) | ~(np.abs(rows[2]) <= rows[3])


def test_clip_test_on_columns_is_the_plain_sum():
    """renderer.outside_clip_volume (contiguous columns, w = 1 folded) decides every vertex
    as the plain float32 sum does, on the boundary, with NaN, infinities and w != 1."""
    from fixedgl import renderer
    rng = np.random.default_rng(7)
    for trial in range(60):
        n = int(rng.integers(1, 2000))
        pos = np.ones((n, 4), np.float32)
        pos[:, :3] = rng.normal(size=(n, 3)) * rng.choice([0.5, 2.0, 50.0])
        mvp = rng.normal(size=(4, 4)).astype(np.float32)
        if trial % 3 == 0:
            mvp = np.eye(4, dtype=np.float32)
            pos[::3, 0] = pos[::3, 3]           # exactly on the plane x = w
        if trial % 4 == 0:
            pos[:, 3] = rng.uniform(-1, 2, n)
        if trial % 5 == 0:
            pos[rng.integers(0, n, 3), rng.integers(0, 4, 3)] = [np.nan, np.inf, -np.inf]
        want = _outside_reference(pos, mvp)
        assert np.array_equal(renderer.outside_clip_volume(pos, mvp), want)
        assert np.array_equal(renderer.outside_clip_volume(pos, mvp, renderer.clip_columns(pos)), want)


def test_clipped_quads_flags_each_quad_by_its_clip_piece():
    """A quad goes through the draw pipeline when a vertex of its CLIP_SEGMENT piece of
    its draw is outside: checked quad by quad, over runs with gaps, GL_QUADS draws cut at
    breaks (vertices at quad boundaries, and some outside every run), quad strips (a
    piece of a strip reaches two vertices further; breaks do not cut strips)."""
    from fixedgl import batch, renderer
    seg = renderer.CLIP_SEGMENT
    rng = np.random.default_rng(3)
    for trial in range(120):
        mode = batch.QUADS if trial % 3 else batch.QUAD_STRIP
        runs, n, breaks = [], 0, []
        for _ in range(int(rng.integers(1, 5))):
            gap = int(rng.integers(0, 9))
            c = 4 * int(rng.integers(1, 3 * seg // 4)) if mode == batch.QUADS else int(rng.integers(4, 3 * seg))
            runs.append((n + gap, c))
            if trial % 2:
                breaks += sorted(n + gap + 4 * int(k) for k in rng.integers(0, c // 4 + 1, int(rng.integers(0, 4))))
            n += gap + c
        if trial % 4 == 1:
            breaks.append(n + 5)
        outside = rng.random(n) < rng.choice([0.0002, 0.002, 0.3])
        groups = [(mode, [s for s, _ in runs], [c for _, c in runs]), (batch.TRIANGLES, [0], [3])]
        got = renderer.clipped_quads(outside, groups, breaks)
        if not outside.any():
            assert got is False
            continue
        want = []
        for s, c in runs:
            if mode == batch.QUAD_STRIP:
                for j in range(c // 2 - 1):
                    lo = s + 2 * j // seg * seg
                    want.append(outside[lo:min(lo + seg + 2, s + c - c % 2)].any())
                continue
            for q in range(s, s + c, 4):
                first = max([s] + [b for b in breaks if s <= b <= q])
                end = min([s + c] + [b for b in breaks if q < b <= s + c])
                lo = first + (q - first) // seg * seg
                want.append(outside[lo:min(lo + seg, end)].any())
        assert got[1] is False and np.array_equal(got[0], np.array(want, bool))
