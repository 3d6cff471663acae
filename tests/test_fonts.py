"""fixedgl.fonts against real freeglut: metrics, bitmap pixels and stroke feedback.

The reference runs PyOpenGL + freeglut (GLX, under Xvfb) once, in a worker process,
and hands back every value the tests compare.
"""
import ctypes
import multiprocessing as mp
import os

import numpy as np
import pytest

from fixedgl import fonts as F

SAMPLES = [
    b"", b"A", b"Hello, world!", b"ab\ncde", b"\n", b"abc\n", b"\nabc", b"\n\n",
    b"long line\nx\nlonger line here", b"a\x00bc", b"\x01\x1f\x7f\x80\x9f\xa0\xe9\xff",
    bytes(range(1, 128)), bytes(range(1, 256)), bytes(range(255, 0, -1)),
]
# glutBitmapString / glutStrokeString samples: each fits the frames below
DRAWN = [b"Hello, world!", b"ab\ncde\n\nfg", b"\nx", b"tab\tend\x7f\n\x80\xe9\xff!", b"A\x00B"]
CELL, GRID = 32, 16                          # one bitmap glyph per 32x32 cell, 16x16 cells
BAD_CODES = (-1, 0, 256, 1000)               # glutBitmapCharacter draws nothing, moves nothing
# feedback viewports and glOrtho: characters 1:1, strings 4 object units a window unit
CHAR_VIEW = ((400, 400), (-100.0, 300.0, -100.0, 300.0))
STRING_VIEW = ((400, 200), (-200.0, 1400.0, -600.0, 200.0))
JOIN_DOTS = 0x0206                            # GLUT_STROKE_FONT_DRAW_JOIN_DOTS (freeglut_ext.h)
UNPACK = {"GL_UNPACK_SWAP_BYTES": 1, "GL_UNPACK_LSB_FIRST": 1, "GL_UNPACK_ROW_LENGTH": 5,
          "GL_UNPACK_SKIP_ROWS": 2, "GL_UNPACK_SKIP_PIXELS": 3, "GL_UNPACK_ALIGNMENT": 8}


# ---- reference (worker process) ------------------------------------------------

def _parse_feedback(buf):
    """Feedback records (GL_3D) split at pass-through tokens: {marker: [(kind, xyz...)]}."""
    from OpenGL import GL
    out, cur, i = {}, None, 0
    while i < len(buf):
        t = int(buf[i])
        if t == GL.GL_PASS_THROUGH_TOKEN:
            cur = out.setdefault(int(buf[i + 1]), [])
            i += 2
        elif t in (GL.GL_LINE_TOKEN, GL.GL_LINE_RESET_TOKEN):   # Mesa sends no resets here
            cur.append(("line", tuple(buf[i + 1:i + 7])))
            i += 7
        elif t == GL.GL_POINT_TOKEN:
            cur.append(("point", tuple(buf[i + 1:i + 4])))
            i += 4
        else:
            raise ValueError(f"feedback token {t}")
    return out


def _reference(conn):
    os.environ["PYOPENGL_PLATFORM"] = "glx"
    try:
        conn.send(("ok", _collect()))
    except Exception:
        import traceback
        conn.send(("error", traceback.format_exc()))


def _collect():
    from OpenGL import GL, GLUT
    from OpenGL.platform import PLATFORM
    from OpenGL.raw.GL.VERSION.GL_1_0 import glRenderMode
    lib = PLATFORM.GLUT
    c_fn = {}
    for name, res, arg in (("glutBitmapLength", ctypes.c_int, ctypes.c_char_p),
                           ("glutStrokeLength", ctypes.c_int, ctypes.c_char_p),
                           ("glutStrokeLengthf", ctypes.c_float, ctypes.c_char_p),
                           ("glutStrokeWidthf", ctypes.c_float, ctypes.c_int),
                           ("glutStrokeHeight", ctypes.c_float, None)):
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = res, [ctypes.c_void_p] + ([arg] if arg else [])
        c_fn[name] = fn

    GLUT.glutInit([b"fonts"])
    GLUT.glutInitDisplayMode(GLUT.GLUT_DOUBLE | GLUT.GLUT_RGBA)
    w = h = CELL * GRID
    GLUT.glutInitWindowSize(w, h)
    GLUT.glutCreateWindow(b"fonts")
    GL.glDrawBuffer(GL.GL_BACK)
    GL.glReadBuffer(GL.GL_BACK)
    ids = {name: getattr(GLUT, name) for name in F.FONTS}
    out = {"bitmap": {}, "stroke": {}}
    codes = range(-1, 258)

    for name in (n for n in F.FONTS if "BITMAP" in n):
        fid = ids[name]
        r = {"height": GLUT.glutBitmapHeight(fid),
             "width": [GLUT.glutBitmapWidth(fid, c) for c in codes],
             "length": [c_fn["glutBitmapLength"](fid, s) for s in SAMPLES]}
        for pname, v in UNPACK.items():   # freeglut must override these, then restore them
            GL.glPixelStorei(getattr(GL, pname), v)
        GL.glClearColor(0, 0, 0, 0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glColor3f(1, 1, 1)
        after = []
        for c in range(256):
            GL.glWindowPos2i(*_cell(c, F.bitmap_font(F.FONTS[name]).yorig))
            GLUT.glutBitmapCharacter(fid, c)
            after.append(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2])
        for c in BAD_CODES:
            GL.glWindowPos2i(3, 4)
            GLUT.glutBitmapCharacter(fid, c)
            after.append(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2])
        r["unpack"] = {p: int(GL.glGetIntegerv(getattr(GL, p))) for p in UNPACK}
        for p in UNPACK:
            GL.glPixelStorei(getattr(GL, p), 4 if p == "GL_UNPACK_ALIGNMENT" else 0)
        r["raster"] = np.array(after, np.float64)
        r["frame"] = _read_mask(GL, w, h)
        # glutBitmapString: each sample from its own start, one frame for all
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        ends = []
        for i, s in enumerate(DRAWN):
            GL.glWindowPos2i(*_string_start(i))
            GLUT.glutBitmapString(fid, s)
            ends.append(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2])
        r["string_raster"] = np.array(ends, np.float64)
        r["string_frame"] = _read_mask(GL, w, h)
        out["bitmap"][name] = r

    for name in (n for n in F.FONTS if "STROKE" in n):
        fid = ids[name]
        r = {"height": c_fn["glutStrokeHeight"](fid),
             "width": [GLUT.glutStrokeWidth(fid, c) for c in codes],
             "widthf": [c_fn["glutStrokeWidthf"](fid, c) for c in codes],
             "length": [c_fn["glutStrokeLength"](fid, s) for s in SAMPLES],
             "lengthf": [c_fn["glutStrokeLengthf"](fid, s) for s in SAMPLES]}
        buf = GL.glFeedbackBuffer(1 << 18, GL.GL_3D)
        glRenderMode(GL.GL_FEEDBACK)
        moved = []
        _view(GL, CHAR_VIEW)
        for dots in (0, 1):
            GLUT.glutSetOption(JOIN_DOTS, dots)
            for c in codes:
                GL.glPassThrough(c + 1000 * dots)
                GL.glLoadIdentity()
                GLUT.glutStrokeCharacter(fid, c)
                moved.append(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)[3, :2])
        GLUT.glutSetOption(JOIN_DOTS, 0)
        _view(GL, STRING_VIEW)
        for i, s in enumerate(DRAWN):
            GL.glPassThrough(5000 + i)
            GL.glLoadIdentity()
            GLUT.glutStrokeString(fid, s)
            moved.append(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)[3, :2])
        n = glRenderMode(GL.GL_RENDER)
        assert 0 < n < len(buf), n
        r["feedback"] = _parse_feedback(np.array(buf[:n], np.float64))
        r["moved"] = np.array(moved, np.float64)
        out["stroke"][name] = r
    return out


def _view(GL, view):
    (w, h), ortho = view
    GL.glViewport(0, 0, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(*ortho, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)


def _read_mask(GL, w, h):
    px = GL.glReadPixels(0, 0, w, h, GL.GL_RED, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(px, np.uint8).reshape(h, w) > 127


# ---- layout and our side ------------------------------------------------------------

def _cell(c, yorig):
    """Window position of glyph c's raster position: its cell's lower left, plus the origin."""
    return (c % GRID) * CELL + 1, (c // GRID) * CELL + int(yorig) + 1


def _string_start(i):
    return 20 + 40 * i, CELL * GRID - 40 - 60 * i


def _blit(mask, g, x, y):
    """CPU glBitmap at raster position (x, y), as Mesa places it, into a bool mask (row 0 bottom)."""
    if g.width == 0 or g.height == 0:
        return
    x0 = int(np.floor(x - g.xorig + 1e-4))
    y0 = int(np.floor(y - g.yorig + 1e-4))
    rows = np.frombuffer(g.bitmap, np.uint8).reshape(g.height, -1)
    bits = np.unpackbits(rows, axis=1)[:, :g.width].astype(bool)   # MSB first
    mask[y0:y0 + g.height, x0:x0 + g.width] |= bits


def _ortho_window(p, view):
    (w, h), (l, r, b, t) = view
    p = np.asarray(p, np.float64)
    return np.stack([(p[:, 0] - l) / (r - l) * w, (p[:, 1] - b) / (t - b) * h], axis=1)


def _records(strokes, view, offset=(0.0, 0.0), dots=False):
    """The feedback records of line strips drawn at offset, in window coordinates. Segments
    only (Mesa marks no strip's start with GL_LINE_RESET_TOKEN): join dots show the strips."""
    out = []
    for s in strokes:
        win = _ortho_window(np.asarray(s, np.float64) + np.asarray(offset), view)
        for k in range(len(win) - 1):
            out.append(("line", (*win[k], 0.5, *win[k + 1], 0.5)))
        if dots:
            out.extend(("point", (*p, 0.5)) for p in win)
    return out


def _assert_records(got, want, what):
    assert [k for k, _ in got] == [k for k, _ in want], what
    if want:
        a = np.concatenate([v for _, v in got])
        b = np.concatenate([v for _, v in want])
        assert np.abs(a - b).max() <= 1e-4, (what, np.abs(a - b).max())
        return np.abs(a - b).max()
    return 0.0


@pytest.fixture(scope="module")
def ref():
    if not os.environ.get("DISPLAY"):
        pytest.skip("the freeglut reference needs an X display (run under Xvfb)")
    ctx = mp.get_context("spawn")
    conn, child = ctx.Pipe()
    proc = ctx.Process(target=_reference, args=(child,), daemon=True)
    proc.start()
    status, value = conn.recv()
    proc.join()
    if status != "ok":
        raise RuntimeError("freeglut reference failed:\n" + value)
    return value


BITMAPS = [n for n in F.FONTS if "BITMAP" in n]
STROKES = [n for n in F.FONTS if "STROKE" in n]


# ---- against freeglut ----------------------------------------------------------------

@pytest.mark.parametrize("name", BITMAPS)
def test_bitmap_metrics(ref, name):
    r, fid = ref["bitmap"][name], F.FONTS[name]
    assert F.bitmap_height(fid) == r["height"]
    assert [F.bitmap_width(fid, c) for c in range(-1, 258)] == r["width"]
    assert [F.bitmap_length(fid, s) for s in SAMPLES] == r["length"]
    assert [F.bitmap_length(fid, s.decode("latin-1")) for s in SAMPLES] == r["length"]


@pytest.mark.parametrize("name", BITMAPS)
def test_bitmap_glyphs(ref, name):
    """Every glyph drawn by glutBitmapCharacter, bit for bit, and where it leaves the raster."""
    r, font = ref["bitmap"][name], F.bitmap_font(F.FONTS[name])
    mask = np.zeros_like(r["frame"])
    after = []
    for c in range(256):
        x, y = _cell(c, font.yorig)
        g = font.glyph(c)
        if g is not None:
            assert len(g.bitmap) == (g.width + 7) // 8 * g.height
            _blit(mask, g, x, y)
            x, y = x + g.xmove, y + g.ymove
        after.append((x, y))
    for c in BAD_CODES:
        assert font.glyph(c) is None
        after.append((3, 4))
    assert r["unpack"] == UNPACK, "freeglut restores the unpack state"
    np.testing.assert_array_equal(np.array(after, np.float64), r["raster"])
    bad = np.argwhere(mask != r["frame"])
    assert len(bad) == 0, f"{len(bad)} pixels differ, first (y, x) {bad[:5].tolist()}"
    assert r["frame"].sum() > 1000


@pytest.mark.parametrize("name", BITMAPS)
def test_bitmap_string(ref, name):
    r, font = ref["bitmap"][name], F.bitmap_font(F.FONTS[name])
    mask = np.zeros_like(r["string_frame"])
    ends = []
    for i, s in enumerate(DRAWN):
        x, y = _string_start(i)
        for g in font.string(s):
            _blit(mask, g, x, y)
            x, y = x + g.xmove, y + g.ymove
        ends.append((x, y))
    np.testing.assert_array_equal(np.array(ends, np.float64), r["string_raster"])
    assert np.array_equal(mask, r["string_frame"]), int((mask != r["string_frame"]).sum())


@pytest.mark.parametrize("name", STROKES)
def test_stroke_metrics(ref, name):
    r, fid = ref["stroke"][name], F.FONTS[name]
    assert F.stroke_height(fid) == r["height"]
    codes = range(-1, 258)
    assert [F.stroke_width(fid, c) for c in codes] == r["width"]
    assert [F.stroke_widthf(fid, c) for c in codes] == r["widthf"]
    assert [F.stroke_length(fid, s) for s in SAMPLES] == r["length"]
    assert [F.stroke_lengthf(fid, s) for s in SAMPLES] == r["lengthf"]


@pytest.mark.parametrize("name", STROKES)
def test_stroke_glyphs(ref, name):
    """glutStrokeCharacter's line strips (and join dots) through feedback, and its translation."""
    r, font = ref["stroke"][name], F.stroke_font(F.FONTS[name])
    moved = []
    for dots in (0, 1):
        for c in range(-1, 258):
            g = font.glyph(c)
            want = _records(g.strokes, CHAR_VIEW, dots=bool(dots)) if g else []
            _assert_records(r["feedback"].get(c + 1000 * dots, []), want, (c, dots))
            moved.append((g.advance if g else 0.0, 0.0))
    ends = []
    for i, s in enumerate(DRAWN):
        x = y = np.float32(0)
        want = []
        for strokes, (dx, dy) in font.string(s):
            want += _records(strokes, STRING_VIEW, (float(x), float(y)))
            x, y = x + np.float32(dx), y + np.float32(dy)
        _assert_records(r["feedback"].get(5000 + i, []), want, s)
        ends.append((float(x), float(y)))
    np.testing.assert_array_equal(np.array(moved + ends), r["moved"])
    assert sum(len(v) for v in r["feedback"].values()) > 1000


# ---- data and API, no display needed ---------------------------------------------------

def test_font_ids():
    assert sorted(F.FONTS.values()) == list(range(9))
    for name, fid in F.FONTS.items():
        assert getattr(F, name) == fid
        assert (F.bitmap_font(fid) is None) == ("STROKE" in name)
        assert (F.stroke_font(fid) is None) == ("BITMAP" in name)
    assert F.bitmap_font(F.GLUT_BITMAP_8_BY_13) is F.bitmap_font(np.int64(3))
    for bad in (9, -1, None, "GLUT_BITMAP_8_BY_13", 2.0):
        assert F.bitmap_font(bad) is None and F.stroke_font(bad) is None
    assert F.bitmap_width(F.GLUT_STROKE_ROMAN, 65) == F.bitmap_length(0, b"A") == F.bitmap_height(1) == 0
    assert F.stroke_width(F.GLUT_BITMAP_8_BY_13, 65) == F.stroke_length(3, b"A") == 0
    assert F.stroke_widthf(3, 65) == F.stroke_lengthf(3, b"A") == F.stroke_height(3) == 0.0


def test_data_shapes():
    for fid in F.BITMAP_FONTS:
        f = F.bitmap_font(fid)
        for c in range(256):
            g = f.face(c)
            assert g.height == f.height and g.xmove == g.width and g.ymove == 0.0
            assert len(g.bitmap) == (g.width + 7) // 8 * f.height
        assert f.glyph(0) is None and f.glyph(1) == f.face(1)
    for fid in F.STROKE_FONTS:
        f = F.stroke_font(fid)
        assert [c for c in range(128) if f.glyph(c)] == list(range(32, 128))
        assert f.glyph(32).strokes == () and f.glyph(128) is None
        for c in range(33, 128):
            for s in f.glyph(c).strokes:
                assert s.dtype == np.float32 and s.shape[1] == 2 and len(s) >= 2
                assert not s.flags.writeable


def test_strings():
    f = F.bitmap_font(F.GLUT_BITMAP_8_BY_13)
    assert f.length("ab\ncde") == f.length(bytearray(b"ab\ncde")) == 24
    assert f.length(b"ab\x00cde") == 16
    calls = f.string(b"ab\nc")
    assert [g.width for g in calls] == [8, 8, 0, 8]
    assert calls[2] == F.BitmapGlyph(0, 0, 0.0, 0.0, -16.0, -14.0, b"")
    s = F.stroke_font(F.GLUT_STROKE_MONO_ROMAN)
    steps = s.string(b"a\xff\x01\nb")
    assert [d for _, d in steps] == [(s.widthf(97), 0.0), ((-s.widthf(97)), -s.height), (s.widthf(98), 0.0)]
    with pytest.raises(UnicodeEncodeError):
        f.length("\u20ac")
