"""fixedgl.pixels against Mesa: glPixelStorei's errors and state, glTexImage2D's
unpacking and conversions (read back with glGetTexImage), glReadPixels's packing.

Mesa runs through PyOpenGL on an EGL pbuffer in a worker process (`Mesa`, the `mesa`
fixture; tests/test_mipmap.py starts its own): each `ref_` function below runs there,
with the pixel-store state at its defaults.
"""
import ctypes
import importlib
import itertools
import multiprocessing as mp
import os

import numpy as np
import pytest

from fixedgl import pixels as px
from fixedgl.pixels import (
    GL_ALPHA, GL_BGR, GL_BGRA, GL_BLUE, GL_BYTE, GL_FLOAT, GL_GREEN, GL_INT, GL_LUMINANCE,
    GL_LUMINANCE_ALPHA, GL_RED, GL_RGB, GL_RGBA, GL_SHORT, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT,
    GL_UNSIGNED_SHORT, PixelModes, PixelStore,
)

GL_RGBA8 = 0x8058
GL_RGBA32F = 0x8814

FORMATS = [GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA, GL_BGR, GL_BGRA,
           GL_LUMINANCE, GL_LUMINANCE_ALPHA]
TYPES = [GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
         GL_FLOAT]
PACKED = [(t, f) for t, (_, fmts, _) in px.PACKED_TYPES.items() for f in fmts]


# ---- the Mesa worker ----------------------------------------------------------------

def _serve(conn):
    os.environ["PYOPENGL_PLATFORM"] = "egl"
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    from OpenGL import GL
    from tests.harness import _egl_context
    _egl_context(16, 16)
    while True:
        req = conn.recv()
        if req is None:
            return
        module, name, args = req
        try:
            for pname, value in _STORE_DEFAULTS:
                GL.glPixelStorei(pname, value)
            while GL.glGetError():
                pass
            fn = getattr(importlib.import_module(module), name)
            conn.send(("ok", fn(*args)))
        except Exception:  # report and keep serving
            import traceback
            conn.send(("error", traceback.format_exc()))


_STORE_DEFAULTS = [(p, 4 if p in (px.GL_UNPACK_ALIGNMENT, px.GL_PACK_ALIGNMENT) else 0)
                   for p in px._PNAMES]


class Mesa:
    """Calls `ref_*` functions in a worker process holding a Mesa compatibility context."""

    def __init__(self):
        ctx = mp.get_context("spawn")
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_serve, args=(child,), daemon=True)
        self.proc.start()

    def __call__(self, fn, *args):
        self.conn.send((fn.__module__, fn.__name__, args))
        status, value = self.conn.recv()
        if status != "ok":
            raise RuntimeError("Mesa reference failed:\n" + value)
        return value

    def close(self):
        try:
            self.conn.send(None)
        except (BrokenPipeError, OSError):
            pass
        self.proc.join(5)


@pytest.fixture(scope="session")
def mesa():
    ref = Mesa()
    yield ref
    ref.close()


# ---- enums ---------------------------------------------------------------------------

def ref_enum_values(names):
    from OpenGL import GL, GLU
    from OpenGL.GL.MESA import pack_invert
    mods = (GL, GLU, pack_invert)
    return {n: int(next(getattr(m, n) for m in mods if hasattr(m, n))) for n in names}


def test_extra_enums_match_pyopengl(mesa):
    from fixedgl import mipmap
    from fixedgl.enums import GL_NAMES
    store = {GL_NAMES[p]: p for p in px._PNAMES}
    names = dict(store, **{n: getattr(mipmap, n) for n in (
        "GLU_INVALID_OPERATION", "GL_COLOR_INDEX", "GL_BITMAP", "GL_UNSIGNED_BYTE_3_3_2",
        "GL_UNSIGNED_BYTE_2_3_3_REV", "GL_UNSIGNED_INT_10_10_10_2",
        "GL_UNSIGNED_INT_2_10_10_10_REV")})
    assert mesa(ref_enum_values, list(names)) == names


# ---- glPixelStore ----------------------------------------------------------------------

PNAMES = list(px._PNAMES)
STORE_CALLS = (
    [(p, v) for p in PNAMES for v in (0, 1, 2, 3, 8, -1, 7)]
    + [(p, v) for p in (px.GL_UNPACK_ALIGNMENT, px.GL_PACK_ALIGNMENT) for v in (16, 5, 6, 0)]
    + [(px.GL_UNPACK_ROW_LENGTH, 2.5), (px.GL_UNPACK_ROW_LENGTH, -0.4),
       (px.GL_UNPACK_ROW_LENGTH, -0.5), (px.GL_PACK_ALIGNMENT, 1.6),
       (px.GL_PACK_ALIGNMENT, 2.4), (px.GL_UNPACK_SWAP_BYTES, 0.4),
       (px.GL_UNPACK_SWAP_BYTES, 0.5), (px.GL_PACK_SKIP_ROWS, 3.5)]
    + [(p, 1) for p in (0, 0x0DE1, 0x0CF6, 0x0D06, 0x806F, 0x8757, 0x912F, 0x1234)]
)


def ref_pixel_store(calls, pnames):
    from OpenGL import GL
    from OpenGL.error import GLError
    log = []
    for pname, value in calls:
        try:
            (GL.glPixelStoref if isinstance(value, float) else GL.glPixelStorei)(pname, value)
            err = GL.glGetError()
        except GLError as e:  # PyOpenGL checks glGetError itself
            err = e.err
        log.append((int(err), [int(GL.glGetIntegerv(p)) for p in pnames]))
    return log


def test_pixel_store_errors_and_state(mesa):
    ref = mesa(ref_pixel_store, STORE_CALLS, PNAMES)
    store = PixelStore()
    ours = []
    for pname, value in STORE_CALLS:
        err = store.set(pname, value)
        ours.append((err or 0, [store.get(p) for p in PNAMES]))
    for call, a, b in zip(STORE_CALLS, ours, ref):
        assert a == b, (call, a, b)
    assert len(ref) == len(STORE_CALLS)


def test_pixel_store_get_other_pname():
    assert PixelStore().get(0x0DE1) is None
    assert PixelStore().get(px.GL_UNPACK_ALIGNMENT) == 4


# ---- unpack (glTexImage2D) ---------------------------------------------------------------

# (alignment, row_length, skip_pixels, skip_rows, swap_bytes). Mesa byte-swaps a copy of
# `height` rows of `width` pixels from the unskipped start (_mesa_swap_bytes_2d_image),
# then applies the skips to that copy: with skips it reads bytes it never copied, so
# swapped layouts here have none (fixedgl swaps the pixels GL reads, as the spec says).
LAYOUTS = [(a, 0, 0, 0, 0) for a in (1, 2, 4, 8)] + [
    (a, 9, 2, 1, 0) for a in (1, 2, 4, 8)] + [(4, 0, 0, 0, 1), (8, 11, 0, 0, 1), (2, 0, 0, 3, 0)]
WIDTHS = [(3, 2), (5, 3), (7, 1), (1, 4)]


def _modes(layout):
    a, row, sp, sr, swap = layout
    return PixelModes(alignment=a, row_length=row, skip_pixels=sp, skip_rows=sr,
                      swap_bytes=bool(swap))


def _client_data(rng, nbytes, type):
    """Random client memory: whole values in [-0.5, 1.5] for floats, random bytes else."""
    if type == GL_FLOAT:
        return rng.uniform(-0.5, 1.5, -(-nbytes // 4)).astype("<f4").tobytes()[:nbytes]
    return rng.integers(0, 256, nbytes, dtype=np.uint8).tobytes()


def _unpack_cases(format, type, seed):
    rng = np.random.default_rng(seed)
    cases = []
    for layout, (w, h) in itertools.product(LAYOUTS, WIDTHS):
        m = _modes(layout)
        need = px.image_size(w, h, format, type, m)
        data = _client_data(rng, need, type)
        if type == GL_FLOAT and m.swap_bytes:
            data = np.frombuffer(data, "<f4").byteswap().tobytes()
        cases.append((layout, w, h, data))
    return cases


def _set_unpack(GL, layout):
    a, row, sp, sr, swap = layout
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, a)
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, row)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_PIXELS, sp)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, sr)
    GL.glPixelStorei(GL.GL_UNPACK_SWAP_BYTES, swap)


def _raw(result):
    """PyOpenGL's glGet*Image / glReadPixels result as bytes."""
    return result if isinstance(result, bytes) else np.ascontiguousarray(result).tobytes()


def ref_tex_roundtrip(format, type, cases):
    """Per case: RGBA8 read as GL_UNSIGNED_BYTE and as GL_FLOAT, RGBA32F read as GL_FLOAT."""
    from OpenGL import GL
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    out = []
    for layout, w, h, data in cases:
        res = []
        for internal, read in ((GL_RGBA8, GL.GL_UNSIGNED_BYTE), (GL_RGBA8, GL.GL_FLOAT),
                               (GL_RGBA32F, GL.GL_FLOAT)):
            _set_unpack(GL, layout)
            buf = ctypes.create_string_buffer(data, len(data))
            GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, buf)
            assert GL.glGetError() == 0
            _set_unpack(GL, (4, 0, 0, 0, 0))
            res.append(_raw(GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, read)))
        out.append(res)
    GL.glDeleteTextures([tex])
    return out


def _check_unpack(mesa, format, type, seed):
    cases = _unpack_cases(format, type, seed)
    ref = mesa(ref_tex_roundtrip, format, type, cases)
    for (layout, w, h, data), (ub, f8, f32) in zip(cases, ref):
        comps = px.unpack(data, w, h, format, type, _modes(layout))
        assert comps.shape == (h, w, px.FORMAT_COMPONENTS[format])
        rgba8 = px.to_rgba(px.to_uint8(comps, type), format)
        where = (layout, w, h)
        assert rgba8.tobytes() == ub, where
        assert px.to_float(rgba8, GL_UNSIGNED_BYTE).tobytes() == f8, where
        assert px.to_rgba(px.to_float(comps, type), format).tobytes() == f32, where
    return len(cases)


@pytest.mark.parametrize("type", TYPES, ids=lambda t: px._name(t))
@pytest.mark.parametrize("format", FORMATS, ids=lambda f: px._name(f))
def test_unpack_matches_teximage(mesa, format, type):
    assert _check_unpack(mesa, format, type, format * 7 + type) == len(LAYOUTS) * len(WIDTHS)


@pytest.mark.parametrize("type,format", PACKED, ids=lambda v: px._name(v))
def test_unpack_packed_types_match_teximage(mesa, type, format):
    _check_unpack(mesa, format, type, type + format)


def test_every_value_converts_as_mesa(mesa):
    """All 8- and 16-bit values, and 32-bit extremes, through RGBA8 and RGBA32F."""
    cases = {
        GL_UNSIGNED_BYTE: np.arange(256, dtype="<u1"), GL_BYTE: np.arange(-128, 128, dtype="<i1"),
        GL_UNSIGNED_SHORT: np.arange(65536, dtype="<u2"),
        GL_SHORT: np.arange(-32768, 32768, dtype="<i2"),
        GL_UNSIGNED_INT: np.array([0, 1, 2**23, 2**24 + 1, 2**31 - 1, 2**31, 2**32 - 2,
                                   2**32 - 1, 16843009, 8421504, 4278190081], "<u4"),
        GL_INT: np.array([-2**31, -2**31 + 1, -2**31 + 2, -1, 0, 1, 2**24 + 1, 2**30,
                          2**31 - 2, 2**31 - 1, 8421504], "<i4"),
        GL_FLOAT: np.array([-1, -0.0, 0, 1e-9, 0.5 / 255, 1.5 / 255, 0.5, 0.999, 1, 1.0001, 2,
                            np.inf, -np.inf], "<f4"),
    }
    for type, values in cases.items():
        data = values.tobytes()
        layout = (1, 0, 0, 0, 0)
        w = min(values.size, 256)
        h = values.size // w
        (ub, f8, f32), = mesa(ref_tex_roundtrip, GL_LUMINANCE, type, [(layout, w, h, data)])
        comps = px.unpack(data, w, h, GL_LUMINANCE, type, _modes(layout))
        rgba8 = px.to_rgba(px.to_uint8(comps, type), GL_LUMINANCE)
        assert rgba8.tobytes() == ub, px._name(type)
        assert px.to_float(rgba8, GL_UNSIGNED_BYTE).tobytes() == f8, px._name(type)
        assert px.to_rgba(px.to_float(comps, type), GL_LUMINANCE).tobytes() == f32, px._name(type)


def test_intensity_is_not_a_client_format():
    with pytest.raises(ValueError, match="GL_INTENSITY"):
        px.unpack(b"\0" * 16, 2, 2, px.GL_INTENSITY, GL_UNSIGNED_BYTE)


def test_packed_type_needs_its_format():
    with pytest.raises(ValueError, match="GL_INVALID_OPERATION"):
        px.unpack(b"\0" * 16, 2, 2, GL_RGBA, px.GL_UNSIGNED_SHORT_5_6_5)


def test_image_size_is_what_gl_reads():
    # 5 RGB ubyte pixels: rows of 15 bytes padded to 16; the last row is not padded.
    assert px.image_size(5, 3, GL_RGB, GL_UNSIGNED_BYTE) == 16 * 2 + 15
    store = PixelStore()
    store.set(px.GL_UNPACK_ALIGNMENT, 1)
    assert px.image_size(5, 3, GL_RGB, GL_UNSIGNED_BYTE, store) == 45
    store.set(px.GL_UNPACK_ROW_LENGTH, 8)
    store.set(px.GL_UNPACK_SKIP_ROWS, 2)
    store.set(px.GL_UNPACK_SKIP_PIXELS, 1)
    assert px.image_size(5, 3, GL_RGB, GL_UNSIGNED_BYTE, store) == 24 * 2 + 3 + 24 * 2 + 15
    assert px.image_size(5, 3, GL_RGB, GL_UNSIGNED_BYTE, store, pack=True) == 16 * 2 + 15
    assert px.image_size(0, 3, GL_RGB, GL_UNSIGNED_BYTE) == 0


def test_short_data_is_refused():
    with pytest.raises(ValueError, match="reads 47 bytes .* 46 given"):
        px.unpack(bytes(46), 5, 3, GL_RGB, GL_UNSIGNED_BYTE)
    px.unpack(bytes(47), 5, 3, GL_RGB, GL_UNSIGNED_BYTE)


def test_none_allocates_only():
    assert px.unpack(None, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE) is None


def test_data_forms_agree():
    values = np.arange(24).reshape(2, 3, 4)
    raw = values.astype(np.uint8).tobytes()
    expect = px.unpack(raw, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE)
    forms = [bytearray(raw), memoryview(raw), values.tolist(), values.reshape(-1).tolist(),
             tuple(values.reshape(-1).tolist()), values, values.astype(np.uint8),
             values.astype(np.float64), (ctypes.c_ubyte * 24)(*raw)]
    for data in forms:
        assert np.array_equal(px.unpack(data, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE), expect), type(data)
    floats = np.linspace(0, 1, 12, dtype=np.float32)
    expect = px.unpack(floats.tobytes(), 3, 1, GL_RGBA, GL_FLOAT)
    for data in (floats, floats.astype(np.float64), floats.tolist(), (ctypes.c_float * 12)(*floats),
                 memoryview(floats)):
        assert px.unpack(data, 3, 1, GL_RGBA, GL_FLOAT).tobytes() == expect.tobytes(), type(data)
    # a numpy array of the type's dtype is taken as raw memory: 3 rows of 4 bytes, aligned
    rows = np.arange(12, dtype=np.uint8).reshape(3, 4)
    assert px.unpack(rows, 3, 3, GL_RED, GL_UNSIGNED_BYTE)[:, :, 0].tolist() == [
        [0, 1, 2], [4, 5, 6], [8, 9, 10]]


# ---- pack (glReadPixels) -------------------------------------------------------------------

FB_W, FB_H = 8, 4
# (alignment, row_length, skip_pixels, skip_rows, swap_bytes, invert)
PACK_LAYOUTS = [(a, 0, 0, 0, 0, 0) for a in (1, 2, 4, 8)] + [
    (a, 10, 2, 1, 0, 0) for a in (1, 2, 4, 8)] + [(4, 0, 1, 0, 1, 0), (8, 0, 0, 0, 0, 1),
                                                  (1, 9, 1, 0, 1, 1)]
SENTINEL = 0xA5


def _framebuffers():
    rng = np.random.default_rng(7)
    fixed = rng.integers(0, 256, (FB_H, FB_W, 4), dtype=np.uint8)
    fixed[:2] //= 3  # rows whose R + G + B stays under 1
    floats = rng.uniform(-0.5, 1.5, (FB_H, FB_W, 4)).astype(np.float32)
    floats[0] = rng.uniform(0, 0.3, (FB_W, 4))
    return fixed, floats


def ref_read_pixels(image, internal, texel_type, reads):
    from OpenGL import GL
    from OpenGL.raw.GL.VERSION.GL_1_0 import glReadPixels
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, internal, FB_W, FB_H, 0, GL.GL_RGBA, texel_type, image)
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_TEXTURE_2D, tex, 0)
    assert GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) == GL.GL_FRAMEBUFFER_COMPLETE
    out = []
    for (a, row, sp, sr, swap, invert), w, h, format, type, size in reads:
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, a)
        GL.glPixelStorei(GL.GL_PACK_ROW_LENGTH, row)
        GL.glPixelStorei(GL.GL_PACK_SKIP_PIXELS, sp)
        GL.glPixelStorei(GL.GL_PACK_SKIP_ROWS, sr)
        GL.glPixelStorei(GL.GL_PACK_SWAP_BYTES, swap)
        GL.glPixelStorei(px.GL_PACK_INVERT_MESA, invert)
        buf = ctypes.create_string_buffer(bytes([SENTINEL]) * size, size)
        glReadPixels(0, 0, w, h, format, type, buf)
        assert GL.glGetError() == 0
        out.append(buf.raw)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glDeleteFramebuffers(1, [fbo])
    GL.glDeleteTextures([tex])
    return out


def _pack_reads(format, type):
    reads = []
    for layout, (w, h) in itertools.product(PACK_LAYOUTS, [(3, 2), (5, 3), (7, 4), (1, 1)]):
        size = px.image_size(w, h, format, type, _pack_modes(layout), pack=True) + 16
        reads.append((layout, w, h, format, type, size))
    return reads


def _pack_modes(layout):
    m = _modes(layout[:5])
    m.invert = bool(layout[5])
    return m


@pytest.mark.parametrize("type", [GL_UNSIGNED_BYTE, GL_FLOAT], ids=lambda t: px._name(t))
@pytest.mark.parametrize("format", FORMATS, ids=lambda f: px._name(f))
def test_pack_matches_read_pixels(mesa, format, type):
    fixed, floats = _framebuffers()
    reads = _pack_reads(format, type)
    for image, internal, texel in ((fixed, GL_RGBA8, GL_UNSIGNED_BYTE),
                                   (floats, GL_RGBA32F, GL_FLOAT)):
        ref = mesa(ref_read_pixels, image, internal, texel, reads)
        for (layout, w, h, _, _, size), want in zip(reads, ref):
            out = bytearray([SENTINEL]) * size
            got = px.pack(image[:h, :w], format, type, _pack_modes(layout), out=out)
            assert got is out
            assert bytes(out) == want, (px._name(internal), layout, w, h)


def test_pack_allocates_what_gl_writes():
    fixed, _ = _framebuffers()
    out = px.pack(fixed[:3, :5], GL_RGB, GL_UNSIGNED_BYTE)
    assert len(out) == 16 * 2 + 15
    assert bytes(out[15:16]) == b"\0"  # padding GL skips
    assert bytes(out[:15]) == fixed[0, :5, :3].tobytes()
    with pytest.raises(ValueError, match="GL writes 47 bytes, 46 given"):
        px.pack(fixed[:3, :5], GL_RGB, GL_UNSIGNED_BYTE, out=bytearray(46))


def test_pack_refuses_invert_with_skipped_rows():
    # Mesa writes the rows of an inverted image with skipped rows before the buffer
    store = PixelStore()
    store.set(px.GL_PACK_INVERT_MESA, 1)
    store.set(px.GL_PACK_SKIP_ROWS, 2)
    fixed, _ = _framebuffers()
    with pytest.raises(ValueError, match="before the start"):
        px.pack(fixed[:3, :1], GL_RED, GL_UNSIGNED_BYTE, store)
