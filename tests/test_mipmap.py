"""fixedgl.mipmap against the real libGLU (through PyOpenGL on Mesa's EGL context):
gluScaleImage's output memory byte for byte, gluBuild2DMipmaps's levels as Mesa
stores them (glGetTexImage, sizes from glGetTexLevelParameteriv), the return codes."""
import ctypes
import itertools

import numpy as np
import pytest

from fixedgl import mipmap
from fixedgl import pixels as px
from fixedgl.pixels import (
    GL_ALPHA, GL_BGR, GL_BYTE, GL_FLOAT, GL_INT, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB,
    GL_RGBA, GL_SHORT, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT, PixelStore,
)
from tests.test_pixels import Mesa

SENTINEL = 0x5A


@pytest.fixture(scope="module")
def mesa():
    """PyOpenGL with the real libGLU on Mesa, in a worker process (see test_pixels)."""
    ref = Mesa()
    yield ref
    ref.close()

# Internal formats that keep a level's client components exactly.
INTERNAL = {
    (GL_RGB, GL_UNSIGNED_BYTE): 0x8051, (GL_RGBA, GL_UNSIGNED_BYTE): 0x8058,
    (GL_LUMINANCE, GL_UNSIGNED_BYTE): 0x8040, (GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE): 0x8045,
    (GL_BGR, GL_UNSIGNED_BYTE): 0x8051,
    (GL_RGB, GL_FLOAT): 0x8815, (GL_RGBA, GL_FLOAT): 0x8814,
    (GL_LUMINANCE, GL_FLOAT): 0x8818, (GL_LUMINANCE_ALPHA, GL_FLOAT): 0x8819,
}


_STORE_NAMES = ("ALIGNMENT", "ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS", "SWAP_BYTES")


def _store(unpack=(4, 0, 0, 0), pack=(4, 0, 0, 0)):
    """A PixelStore from (alignment, row length, skip pixels, skip rows[, swap bytes])."""
    s = PixelStore()
    for side, values in (("UNPACK", unpack), ("PACK", pack)):
        for name, value in zip(_STORE_NAMES, values):
            s.set(getattr(px, f"GL_{side}_{name}"), value)
    return s


def _set_store(GL, unpack, pack):
    for side, values in (("UNPACK", unpack), ("PACK", pack)):
        for name, value in zip(_STORE_NAMES, values):
            GL.glPixelStorei(getattr(GL, f"GL_{side}_{name}"), value)


def _image(rng, w, h, format, type, unpack=(4, 0, 0, 0)):
    store = _store(unpack)
    n = px.image_size(w, h, format, type, store)
    if type == GL_FLOAT:
        return rng.uniform(0, 1, n // 4).astype("<f4").tobytes()
    return rng.integers(0, 256, n, dtype=np.uint8).tobytes()


# ---- gluScaleImage ---------------------------------------------------------------------

def ref_scale_image(cases):
    from OpenGL import GL
    from OpenGL.raw.GLU import gluScaleImage
    out = []
    for format, win, hin, tin, data, wout, hout, tout, unpack, pack, size in cases:
        _set_store(GL, unpack + (0,) * (5 - len(unpack)), pack + (0,) * (5 - len(pack)))
        src = ctypes.create_string_buffer(data, max(len(data), 1))
        dst = ctypes.create_string_buffer(bytes([SENTINEL]) * size, max(size, 1))
        code = gluScaleImage(format, win, hin, tin, src, wout, hout, tout, dst)
        out.append((int(code), dst.raw[:size]))
    return out


def _check_scale(mesa, cases):
    ref = mesa(ref_scale_image, cases)
    for case, (code, want) in zip(cases, ref):
        format, win, hin, tin, data, wout, hout, tout, unpack, pack, size = case
        out = bytearray([SENTINEL]) * size
        got, buf = mipmap.glu_scale_image(format, win, hin, tin, data, wout, hout, tout,
                                          _store(unpack, pack), out=out)
        where = (px._name(format), win, hin, px._name(tin), wout, hout, px._name(tout),
                 unpack, pack)
        assert got == code, where
        assert bytes(out) == want, where
        assert buf is (out if code == 0 and 0 not in (win, hin, wout, hout) else None), where


def _scale_case(rng, format, win, hin, tin, wout, hout, tout, unpack=(4, 0, 0, 0),
                pack=(4, 0, 0, 0)):
    data = _image(rng, win, hin, format, tin, unpack)
    if tin == GL_FLOAT and unpack[4:5] == (1,):
        data = np.frombuffer(data, "<f4").byteswap().tobytes()
    size = px.image_size(wout, hout, format, tout, _store(pack=pack), pack=True) + 8
    return (format, win, hin, tin, data, wout, hout, tout, unpack, pack, size)


SIZES = [(64, 64, 32, 32), (37, 21, 64, 64), (100, 3, 17, 9), (1, 1, 5, 3),
         (256, 128, 100, 77), (7, 5, 3, 2), (3, 7, 8, 2), (16, 16, 16, 16), (5, 9, 5, 4)]


@pytest.mark.parametrize("format", [GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                    GL_BGR, GL_ALPHA], ids=px._name)
def test_scale_image_ubyte(mesa, format):
    rng = np.random.default_rng(format)
    cases = [_scale_case(rng, format, *s[:2], GL_UNSIGNED_BYTE, *s[2:], GL_UNSIGNED_BYTE)
             for s in SIZES]
    _check_scale(mesa, cases)


def test_scale_image_types(mesa):
    rng = np.random.default_rng(3)
    types = [GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
             GL_FLOAT]
    cases = [_scale_case(rng, GL_RGB, 13, 7, tin, 6, 10, tout)
             for tin, tout in itertools.product(types, types)]
    _check_scale(mesa, cases)


def test_scale_image_floats_out_of_range(mesa):
    data = np.array([-1.5, -0.5, -1e-6, 0, 1, 1.0001, 1.5, 2.5, 40000.0, 1e10, np.nan, -np.inf],
                    "<f4")
    size = 4 * 6 * 2
    cases = [(GL_LUMINANCE, 12, 1, GL_FLOAT, data.tobytes(), 6, 2, tout, (1, 0, 0, 0),
              (1, 0, 0, 0), size) for tout in (GL_UNSIGNED_SHORT, GL_FLOAT)]
    _check_scale(mesa, cases)


def test_scale_image_pixel_store(mesa):
    rng = np.random.default_rng(5)
    cases = []
    for unpack, pack in [((1, 0, 0, 0), (1, 0, 0, 0)), ((8, 0, 0, 0), (8, 0, 0, 0)),
                         ((2, 40, 3, 2), (4, 0, 0, 0)), ((4, 0, 0, 0), (1, 30, 2, 3)),
                         ((8, 45, 1, 1), (8, 21, 4, 1)), ((4, 0, 0, 0, 1), (2, 0, 0, 0, 1))]:
        for format in (GL_RGB, GL_LUMINANCE):
            cases.append(_scale_case(rng, format, 37, 21, GL_UNSIGNED_BYTE, 19, 13,
                                     GL_UNSIGNED_BYTE, unpack, pack))
            cases.append(_scale_case(rng, format, 37, 21, GL_UNSIGNED_SHORT, 19, 13, GL_FLOAT,
                                     unpack, pack))
            cases.append(_scale_case(rng, format, 21, 37, GL_FLOAT, 40, 9, GL_SHORT,
                                     unpack, pack))
    _check_scale(mesa, cases)


def test_scale_image_errors(mesa):
    bad = [(GL_RGB, 0, 4, GL_UNSIGNED_BYTE, 2, 2, GL_UNSIGNED_BYTE),
           (0x1234, 0, -1, 0, 2, 2, 0),
           (GL_RGB, 4, 4, GL_UNSIGNED_BYTE, 2, 0, GL_UNSIGNED_BYTE),
           (GL_RGB, -1, 4, GL_UNSIGNED_BYTE, 2, 2, GL_UNSIGNED_BYTE),
           (0x1234, 4, 4, GL_UNSIGNED_BYTE, 2, -2, 0x1234),
           (GL_RGB, 4, 4, GL_UNSIGNED_BYTE, -2, 2, GL_UNSIGNED_BYTE),
           (px.GL_INTENSITY, 4, 4, GL_UNSIGNED_BYTE, 2, 2, GL_UNSIGNED_BYTE),
           (GL_RGB, 4, 4, 0x140A, 2, 2, GL_UNSIGNED_BYTE),
           (GL_RGB, 4, 4, GL_UNSIGNED_BYTE, 2, 2, 0),
           (GL_RGBA, 4, 4, px.GL_UNSIGNED_SHORT_5_6_5, 2, 2, GL_UNSIGNED_BYTE),
           (GL_RGB, 4, 4, GL_UNSIGNED_BYTE, 2, 2, px.GL_UNSIGNED_INT_8_8_8_8),
           (GL_LUMINANCE, 4, 4, px.GL_UNSIGNED_SHORT_4_4_4_4, 2, 2, 0x1234)]
    cases = [(f, wi, hi, ti, bytes(64), wo, ho, to, (4, 0, 0, 0), (4, 0, 0, 0), 32)
             for f, wi, hi, ti, wo, ho, to in bad]
    codes = [code for code, _ in mesa(ref_scale_image, cases)]
    assert codes == [0, 0, 0, mipmap.GLU_INVALID_VALUE, mipmap.GLU_INVALID_VALUE,
                     mipmap.GLU_INVALID_VALUE, mipmap.GLU_INVALID_ENUM, mipmap.GLU_INVALID_ENUM,
                     mipmap.GLU_INVALID_ENUM, mipmap.GLU_INVALID_OPERATION,
                     mipmap.GLU_INVALID_OPERATION, mipmap.GLU_INVALID_ENUM]
    _check_scale(mesa, cases)


# ---- gluBuild2DMipmaps -------------------------------------------------------------------

def ref_build_mipmaps(cases):
    from OpenGL import GL
    from OpenGL.raw.GLU import gluBuild2DMipmaps
    out = []
    for format, w, h, type, data, internal, unpack in cases:
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        _set_store(GL, unpack, (1, 0, 0, 0))
        src = ctypes.create_string_buffer(data, max(len(data), 1))
        code = int(gluBuild2DMipmaps(GL.GL_TEXTURE_2D, internal, w, h, format, type, src))
        levels = []
        _set_store(GL, (4, 0, 0, 0), (1, 0, 0, 0))
        for level in range(15):  # 16384 = 2^14
            lw = int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL.GL_TEXTURE_WIDTH))
            lh = int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL.GL_TEXTURE_HEIGHT))
            if lw == 0:
                break
            img = GL.glGetTexImage(GL.GL_TEXTURE_2D, level, format, type)
            levels.append((lw, lh, img if isinstance(img, bytes) else
                           np.ascontiguousarray(img).tobytes()))
        GL.glDeleteTextures([tex])
        out.append((code, levels))
    return out


def _check_build(mesa, cases):
    ref = mesa(ref_build_mipmaps, cases)
    for case, (code, want) in zip(cases, ref):
        format, w, h, type, data, internal, unpack = case
        got, levels = mipmap.glu_build_2d_mipmaps(w, h, format, type, data, _store(unpack))
        where = (px._name(format), w, h, px._name(type), unpack)
        assert got == code, where
        assert [(lw, lh) for lw, lh, _ in levels] == [(lw, lh) for lw, lh, _ in want], where
        for i, ((lw, lh, img), (_, _, raw)) in enumerate(zip(levels, want)):
            assert img.shape == (lh, lw, px.FORMAT_COMPONENTS[format]), (where, i)
            assert img.tobytes() == raw, (where, i)
    return sum(len(levels) for _, levels in ref)


def _build_case(rng, format, w, h, type=GL_UNSIGNED_BYTE, unpack=(4, 0, 0, 0)):
    return (format, w, h, type, _image(rng, w, h, format, type, unpack),
            INTERNAL[format, type], unpack)


# Sizes whose levels libGLU uploads with rows the unpack alignment agrees with (see
# glu_build_2d_mipmaps's docstring): no level 1 or 2 pixels wide uploaded unpadded.
BUILD_SIZES = [(64, 64), (37, 21), (100, 3), (1, 1), (256, 128), (5, 7), (48, 48), (24, 40),
               (33, 1), (1, 33), (2, 2), (4, 1), (97, 61), (12, 200), (640, 480)]


@pytest.mark.parametrize("format", [GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA],
                         ids=px._name)
def test_build_2d_mipmaps_ubyte(mesa, format):
    rng = np.random.default_rng(format + 1)
    sizes = [(w, h) for w, h in BUILD_SIZES if not _misread(format, w, h, 4)]
    assert _check_build(mesa, [_build_case(rng, format, w, h) for w, h in sizes]) >= 80


def _misread(format, w, h, alignment):
    """Does libGLU upload a level whose tight rows the alignment would pad?"""
    g = px.FORMAT_COMPONENTS[format]
    wp, hp = mipmap.closest_fit(w, h)
    first = (wp, hp) if (w, h) != (wp, hp) else (max(wp // 2, 1), max(hp // 2, 1))
    return first[1] > 1 and (first[0] * g) % alignment != 0 and (w, h) != (1, 1)


def test_build_2d_mipmaps_float(mesa):
    rng = np.random.default_rng(11)
    cases = [_build_case(rng, f, w, h, GL_FLOAT)
             for f in (GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA)
             for w, h in [(64, 64), (37, 21), (100, 3), (1, 1), (5, 7), (33, 1), (24, 40)]]
    _check_build(mesa, cases)


def test_build_2d_mipmaps_pixel_store(mesa):
    rng = np.random.default_rng(13)
    cases = []
    for unpack in [(1, 0, 0, 0), (8, 0, 0, 0), (2, 41, 3, 2), (8, 70, 1, 5), (1, 65, 0, 1)]:
        for format in (GL_RGB, GL_LUMINANCE, GL_RGBA):
            for w, h in [(37, 21), (64, 32)]:
                if not _misread(format, w, h, unpack[0]):
                    cases.append(_build_case(rng, format, w, h, unpack=unpack))
    _check_build(mesa, cases)


def test_build_2d_mipmaps_clamps_to_max_texture_size(mesa):
    # nearestPower(30000) = 32768; level 1 (16384) fails the proxy check: level 0 16384
    rng = np.random.default_rng(17)
    assert mipmap.closest_fit(30000, 1) == (16384, 1)
    assert mipmap.closest_fit(30000, 3) == (16384, 2)
    assert mipmap.closest_fit(3, 60000) == (1, 16384)
    # shrinking by more than 2 in both directions: the drifting edge columns
    _check_build(mesa, [_build_case(rng, GL_LUMINANCE, 30000, 1),
                        _build_case(rng, GL_RGB, 30000, 3),
                        _build_case(rng, GL_LUMINANCE, 3, 60000, unpack=(1, 0, 0, 0)),
                        _build_case(rng, GL_LUMINANCE_ALPHA, 7, 50000),
                        _build_case(rng, GL_RGBA, 60000, 5)])


def test_build_2d_mipmaps_errors(mesa):
    bad = [(GL_RGB, 0, 4, GL_UNSIGNED_BYTE), (GL_RGB, 4, -1, GL_UNSIGNED_BYTE),
           (0x1234, -1, 4, GL_UNSIGNED_BYTE), (GL_RGB, 4, 4, 0x140A),
           (px.GL_INTENSITY, 4, 4, GL_UNSIGNED_BYTE), (mipmap.GL_STENCIL_INDEX, 4, 4, GL_BYTE),
           (GL_RGBA, 4, 4, px.GL_UNSIGNED_SHORT_5_6_5), (GL_RGB, 0, 0, px.GL_UNSIGNED_INT_8_8_8_8),
           (GL_ALPHA, 4, 4, 0)]
    cases = [(f, w, h, t, bytes(64), GL_RGBA, (4, 0, 0, 0)) for f, w, h, t in bad]
    ref = mesa(ref_build_mipmaps, cases)
    assert [code for code, _ in ref] == [
        mipmap.GLU_INVALID_VALUE, mipmap.GLU_INVALID_VALUE, mipmap.GLU_INVALID_ENUM,
        mipmap.GLU_INVALID_ENUM, mipmap.GLU_INVALID_ENUM, mipmap.GLU_INVALID_ENUM,
        mipmap.GLU_INVALID_OPERATION, mipmap.GLU_INVALID_OPERATION, mipmap.GLU_INVALID_ENUM]
    for (f, w, h, t, *_), (code, levels) in zip(cases, ref):
        assert mipmap.glu_build_2d_mipmaps(w, h, f, t, bytes(64)) == (code, []) and not levels


def test_nearest_power():
    assert [mipmap.nearest_power(v) for v in (1, 2, 3, 5, 6, 7, 11, 12, 100, 37, 21, 48)] == [
        1, 2, 4, 4, 8, 8, 8, 16, 128, 32, 16, 64]


def test_short_data_is_refused():
    with pytest.raises(ValueError, match="too short"):
        mipmap.glu_build_2d_mipmaps(5, 5, GL_RGB, GL_UNSIGNED_BYTE, bytes(70))
    with pytest.raises(ValueError, match="too short"):
        mipmap.glu_scale_image(GL_RGB, 5, 5, GL_UNSIGNED_BYTE, bytes(70), 2, 2, GL_UNSIGNED_BYTE)
