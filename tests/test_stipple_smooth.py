"""Smooth lines and points against Mesa (fixedgl/smooth.py): llvmpipe draws them as
Mesa's draw module does, as quads with a coverage factor on alpha (draw_pipe_aaline.c,
draw_pipe_aapoint.c); with GL_BLEND off the quad's colour is written whole.
"""
import math

import numpy as np

import pytest

import fixedgl
from fixedgl import context
from tests.harness import compare, perspective_view, run_fixedgl
from tests.test_lighting import sphere


def ortho(gl, blend):
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if blend:
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)


def smooth_lines_scene(gl, width=1.0, blend=True, alpha=1.0, flat=False, short=False):
    """A fan of lines at every angle, a strip and a loop, one shorter than a pixel."""
    ortho(gl, blend)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glLineWidth(width)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_LINES)
    for i in range(24):
        a = i * 0.26
        gl.glColor4f(1.0, 0.8, 0.2, alpha)
        gl.glVertex2f(0.05 * math.cos(a), 0.05 * math.sin(a))
        gl.glColor4f(0.2, 0.9, 1.0, alpha)
        gl.glVertex2f(0.9 * math.cos(a), 0.9 * math.sin(a))
    if short:
        gl.glVertex2f(0.93, -0.93)
        gl.glVertex2f(0.934, -0.931)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor4f(1, 1, 1, alpha)
    for i in range(5):
        gl.glVertex2f(-0.95 + 0.3 * i, -0.95 + 0.07 * i * i)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    gl.glColor4f(1, 0.3, 0.6, alpha)
    for v in ((0.5, 0.6), (0.9, 0.62), (0.7, 0.95)):
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("width", [1.0, 1.5, 3.0, 0.5])
@pytest.mark.parametrize("blend", [True, False])
def test_smooth_lines(reference, width, blend):
    compare(reference, smooth_lines_scene, width=width, blend=blend)


@pytest.mark.xfail(reason="a line shorter than a pixel: one pixel of its quad differs from Mesa's "
                   "by up to 12 levels (coverage along the line scaled by min(.., length) as "
                   "Mesa's aaline lowering; the remaining difference is not found yet)", strict=True)
def test_smooth_line_shorter_than_a_pixel(reference):
    compare(reference, smooth_lines_scene, short=True)


@pytest.mark.parametrize("flat", [False, True])
def test_smooth_lines_translucent(reference, flat):
    compare(reference, smooth_lines_scene, width=2.0, alpha=0.6, flat=flat)


def smooth_points_scene(gl, psize=4.0, blend=True, alpha=1.0):
    ortho(gl, blend)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glPointSize(psize)
    gl.glBegin(gl.GL_POINTS)
    for i in range(40):
        gl.glColor4f(1.0, 0.5 + i / 80, 0.2, alpha)
        gl.glVertex2f(-0.9 + 0.045 * i, -0.8 + 0.037 * i + 0.013 * (i % 3))
    gl.glEnd()


@pytest.mark.parametrize("psize", [1.0, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0])
def test_smooth_points(reference, psize):
    compare(reference, smooth_points_scene, psize=psize, alpha=0.7)


@pytest.mark.parametrize("blend", [True, False])
def test_smooth_points_opaque(reference, blend):
    compare(reference, smooth_points_scene, psize=5.0, blend=blend)


def grid_scene(gl, mode="lines", width=1.0, flat=False, lit=False, extent=1.0):
    """A smooth grid in perspective under the depth test, or a sphere's vertices as
    smooth points (glPolygonMode GL_POINT)."""
    perspective_view(gl, (1.0, 2.0, 4.0), 40.0, 20.0, (0.1, 0.2, 0.3))
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glLineWidth(width)
    gl.glPointSize(3.0)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    if mode == "points":
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glColor3f(0.9, 0.6, 0.3)
        sphere(gl, 1.0, 12, 8)
        return
    gl.glBegin(gl.GL_LINES)
    for i in range(-5, 6):
        gl.glColor3f(1, 0.5 + i / 12, 0.2)
        gl.glVertex3f(i * 0.2 * extent, 0, -extent)
        gl.glColor3f(0.2, 0.5, 1)
        gl.glVertex3f(i * 0.2 * extent, 0, extent)
        gl.glVertex3f(-extent, 0, i * 0.2 * extent)
        gl.glColor3f(1, 1, 1)
        gl.glVertex3f(extent, 0, i * 0.2 * extent)
    gl.glEnd()


@pytest.mark.parametrize("kw", [{}, {"width": 2.0}, {"flat": True}, {"mode": "points"},
                                {"mode": "points", "flat": True, "lit": True}, {"extent": 3.0},
                                pytest.param({"extent": 8.0, "width": 1.5}, marks=pytest.mark.xfail(
                                    strict=True, reason="lines cut by the near plane: one pixel of 16384 "
                                    "differs (by 207); the cut vertex's z and w come from its interpolated "
                                    "object position, Mesa's from clip space"))],
                         ids=["lines", "wide", "flat", "points", "points-flat-lit", "clipped", "near-clipped"])
def test_smooth_in_perspective(reference, kw):
    compare(reference, grid_scene, **kw)


def test_smooth_lines_not_drawn_raise():
    """Lit smooth lines that Mesa clips, and smooth GL_LINE polygons, raise naming what."""
    from fixedgl import GL as F
    ctx = context.create_headless(16, 16)
    try:
        F.glEnable(F.GL_LINE_SMOOTH)
        F.glEnable(F.GL_LIGHTING)
        F.glBegin(F.GL_LINES)
        F.glVertex2f(0, 0)
        F.glVertex2f(3, 0)
        F.glEnd()
        with pytest.raises(fixedgl.Error, match="GL_LINE_SMOOTH"):
            F.glFinish()
        F.glDisable(F.GL_LIGHTING)
        F.glPolygonMode(F.GL_FRONT_AND_BACK, F.GL_LINE)
        F.glBegin(F.GL_TRIANGLES)
        for v in ((0, 0), (0.5, 0), (0, 0.5)):
            F.glVertex2f(*v)
        F.glEnd()
        with pytest.raises(fixedgl.Error, match="GL_LINE_SMOOTH"):
            F.glFinish()
    finally:
        ctx.release()


# ---- line stipple -------------------------------------------------------------------

def stipple_scene(gl, pattern=0x0F0F, factor=1, pixels=False, width=1.0, flat=False):
    """Stippled lines in every direction, strips and loops; in pixel coordinates
    (glOrtho to the window, integer vertices, as course code draws) or not."""
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if pixels:
        gl.glOrtho(0, 128, 0, 128, -1, 1)
    else:
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if pixels:
        gl.glTranslatef(64, 64, 0)
        gl.glScalef(64, 64, 1)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(factor, pattern)
    gl.glLineWidth(width)

    def v(x, y):
        if pixels:
            gl.glVertex2f(round(x * 64) / 64, round(y * 64) / 64)
        else:
            gl.glVertex2f(x, y)
    gl.glBegin(gl.GL_LINES)
    for i in range(16):
        a = i * 0.3927 + 0.05
        gl.glColor3f(1.0, 0.8, 0.2)
        v(0.1 * math.cos(a), 0.1 * math.sin(a))
        gl.glColor3f(0.2, 0.9, 1.0)
        v(0.6 * math.cos(a), 0.6 * math.sin(a))
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(1, 1, 1)
    for i in range(6):
        v(-0.95 + 0.3 * i, -0.95 + 0.05 * i * i)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    gl.glColor3f(1, 0.3, 0.6)
    for p in ((0.5, 0.6), (0.9, 0.62), (0.7, 0.95), (0.45, 0.8)):
        v(*p)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(0.4, 1, 0.4)
    for p in ((-0.9, 0.9), (-0.4, 0.9), (-0.4, 0.4), (-0.9, 0.4), (-0.9, 0.85)):
        v(*p)
    gl.glEnd()


@pytest.mark.parametrize("pixels", [False, True], ids=["ndc", "pixels"])
@pytest.mark.parametrize("pattern,factor", [(0x0F0F, 1), (0xAAAA, 1), (0x00FF, 2), (0x1C47, 3),
                                            (0x8001, 1), (0xFFFF, 1), (0x3333, 256)])
def test_line_stipple(reference, pattern, factor, pixels):
    compare(reference, stipple_scene, pattern=pattern, factor=factor, pixels=pixels)


@pytest.mark.parametrize("kw", [{"width": 3.0}, {"flat": True}, {"width": 2.0, "pixels": True}])
def test_line_stipple_wide_flat(reference, kw):
    compare(reference, stipple_scene, pattern=0x33FF, factor=2, **kw)


def stipple_grid_scene(gl, lit=False, fog=False, extent=1.0):
    """A stippled grid and loop in perspective under the depth test (lit or fogged: not
    drawn by fixedgl yet)."""
    perspective_view(gl, (1.0, 2.0, 4.0), 40.0, 20.0, (0.1, 0.2, 0.3))
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x3F3F)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glNormal3f(0.0, 1.0, 0.3)
    if fog:
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 3.0)
        gl.glFogf(gl.GL_FOG_END, 6.0)
    gl.glBegin(gl.GL_LINES)
    for i in range(-5, 6):
        gl.glColor3f(1, 0.5 + i / 12, 0.2)
        gl.glVertex3f(i * 0.2 * extent, 0, -extent)
        gl.glColor3f(0.2, 0.5, 1)
        gl.glVertex3f(i * 0.2 * extent, 0, extent)
        gl.glVertex3f(-extent, 0, i * 0.2 * extent)
        gl.glColor3f(1, 1, 1)
        gl.glVertex3f(extent, 0, i * 0.2 * extent)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    for i in range(24):
        a = i * math.pi / 12
        gl.glVertex3f(1.1 * math.cos(a), 0.3, 1.1 * math.sin(a))
    gl.glEnd()


@pytest.mark.parametrize("extent", [1.0, 3.0])
def test_line_stipple_in_perspective(reference, extent):
    compare(reference, stipple_grid_scene, extent=extent)


@pytest.mark.parametrize("kw", [{"lit": True}, {"fog": True}], ids=["lit", "fog"])
def test_line_stipple_not_drawn_raise(kw):
    """Lit or fogged stippled lines raise naming what is not drawn."""
    with pytest.raises(fixedgl.Error, match="GL_LINE_STIPPLE"):
        run_fixedgl(lambda gl: stipple_grid_scene(gl, **kw))


def stipple_offscreen_scene(gl, flat=False):
    """Stippled lines, a strip and a loop running off the window's edges."""
    ortho(gl, False)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x1C47)
    gl.glBegin(gl.GL_LINES)
    for i in range(12):
        a = i * 0.52 + 0.1
        gl.glColor3f(1.0, 0.8, 0.2)
        gl.glVertex2f(0.3 * math.cos(a), 0.3 * math.sin(a))
        gl.glColor3f(0.2, 0.9, 1.0)
        gl.glVertex2f(2.5 * math.cos(a), 2.5 * math.sin(a))
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(1, 1, 1)
    for v in ((-1.5, -0.8), (-0.5, -0.7), (0.2, -1.6), (0.6, -0.6), (1.7, -0.5)):
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    gl.glColor3f(1, 0.3, 0.6)
    for v in ((-2.0, 2.0), (-1.2, 2.0), (-0.6, 0.6), (-1.3, 0.7)):       # the first line is cut away
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("flat", [False, True])
def test_line_stipple_off_the_window(reference, flat):
    compare(reference, stipple_offscreen_scene, flat=flat)


# ---- polygon stipple ----------------------------------------------------------------

# the Red Book's "fly" (polys.c), and an asymmetric pattern that shows any flip or shift
FLY = bytes([
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x80, 0x01, 0xC0, 0x06, 0xC0, 0x03, 0x60,
    0x04, 0x60, 0x06, 0x20, 0x04, 0x30, 0x0C, 0x20, 0x04, 0x18, 0x18, 0x20, 0x04, 0x0C, 0x30, 0x20,
    0x04, 0x06, 0x60, 0x20, 0x44, 0x03, 0xC0, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x66, 0x01, 0x80, 0x66, 0x33, 0x01, 0x80, 0xCC, 0x19, 0x81, 0x81, 0x98, 0x0C, 0xC1, 0x83, 0x30,
    0x07, 0xE1, 0x87, 0xE0, 0x03, 0x3F, 0xFC, 0xC0, 0x03, 0x31, 0x8C, 0xC0, 0x03, 0x33, 0xCC, 0xC0,
    0x06, 0x64, 0x26, 0x60, 0x0C, 0xCC, 0x33, 0x30, 0x18, 0xCC, 0x33, 0x18, 0x10, 0xC4, 0x23, 0x08,
    0x10, 0x63, 0xC6, 0x08, 0x10, 0x30, 0x0C, 0x08, 0x10, 0x18, 0x18, 0x08, 0x10, 0x00, 0x00, 0x08])
RAMP = bytes((r * 7 + c * 3 + (r >> 2)) & 0xFF if c != 0 else (1 << (r & 7)) for r in range(32) for c in range(4))


def pstipple_scene(gl, pattern=FLY, modes=False, lit=False):
    """Stippled quads and a triangle fan over a cleared background; a lit sphere."""
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(pattern)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.8, 0.2)
    for v in ((-0.9, -0.9), (0.1, -0.9), (0.1, 0.1), (-0.9, 0.1)):
        gl.glVertex2f(*v)
    gl.glColor3f(0.3, 0.9, 0.5)
    for v in ((0.0, 0.2), (0.95, 0.25), (0.9, 0.95), (0.05, 0.9)):
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)        # lines are not polygon-stippled
    gl.glColor3f(1, 1, 1)
    gl.glVertex2f(-0.9, 0.5)
    gl.glVertex2f(-0.1, 0.6)
    gl.glEnd()
    if modes:       # GL_LINE back faces: their edges are not stippled, the filled front faces are
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.9, 0.3, 0.6)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glNormal3f(0, 0, 1)
    gl.glVertex2f(0.5, -0.5)
    for i in range(9):
        a = i * 0.8
        gl.glVertex2f(0.5 + 0.4 * math.cos(a), -0.5 + 0.4 * math.sin(a))
    gl.glEnd()


@pytest.mark.parametrize("size", [(128, 128), (100, 70), (67, 45)])
@pytest.mark.parametrize("pattern", [FLY, RAMP], ids=["fly", "ramp"])
def test_polygon_stipple(reference, pattern, size):
    compare(reference, pstipple_scene, size=size, pattern=pattern)


@pytest.mark.parametrize("kw", [{"modes": True}, {"lit": True}], ids=["modes", "lit"])
def test_polygon_stipple_with(reference, kw):
    compare(reference, pstipple_scene, size=(100, 70), **kw)


def _get_polygon_stipple(gl):
    """glGetPolygonStipple's 128 bytes. PyOpenGL 3.1.10's wrapper fails to finalise
    (its output size is a float), so the reference calls the raw C entry point."""
    buf = np.zeros(128, np.uint8)
    if gl._modules[0].__name__.startswith("fixedgl"):     # unlogged, as the raw call is
        out = gl._modules[0].glGetPolygonStipple()
        gl._modules[0].glGetPolygonStipple(buf)
        assert out is None or (np.asarray(out) == buf).all()
    else:
        from OpenGL.raw.GL.VERSION.GL_1_0 import glGetPolygonStipple
        glGetPolygonStipple(buf)
    return buf


def get_pstipple_scene(gl):
    """glPolygonStipple under unpack modes, read back under pack modes: the bytes are
    drawn as points' colours (one pixel a byte), so the images compare them."""
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 128, -1, 1)
    reads = []
    gl.glPolygonStipple(RAMP)
    reads.append(_get_polygon_stipple(gl))
    gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, 1)
    reads.append(_get_polygon_stipple(gl))
    gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, 0)
    for pname, value in (("GL_UNPACK_LSB_FIRST", 1), ("GL_UNPACK_SKIP_ROWS", 2), ("GL_UNPACK_SKIP_PIXELS", 5),
                         ("GL_UNPACK_ROW_LENGTH", 40), ("GL_UNPACK_ALIGNMENT", 8)):
        gl.glPixelStorei(getattr(gl, pname), value)
        gl.glPolygonStipple(RAMP + FLY + RAMP)
        gl.glPixelStorei(getattr(gl, pname), {"GL_UNPACK_ALIGNMENT": 4}.get(pname, 0))
        reads.append(_get_polygon_stipple(gl))
    gl.glBegin(gl.GL_POINTS)
    for r, data in enumerate(reads):
        for i, b in enumerate(data):
            gl.glColor3ub(int(b), 0, 0)
            gl.glVertex2f(i + 0.5, r + 0.5)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    _get_polygon_stipple(gl)        # GL_INVALID_OPERATION inside glBegin/glEnd
    gl.glEnd()
    gl.glGetError()


def test_get_polygon_stipple(reference):
    compare(reference, get_pstipple_scene)


# ---- polygon offset of GL_LINE / GL_POINT polygons ---------------------------------------------

def outline_scene(gl, factor=-1.0, units=-1.0, mode="GL_LINE", flat=False, lit=True, func="GL_LESS", on=True):
    """A lit sphere filled, then drawn again as lines (points) with a polygon offset
    toward the eye, as course code outlines solids."""
    perspective_view(gl, (1.0, 2.0, 4.0), 40.0, 20.0, (0.1, 0.2, 0.3))
    gl.glDepthFunc(getattr(gl, func))
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.9, 0.5, 0.2)
    sphere(gl, 1.0, 16, 10)
    gl.glDisable(gl.GL_LIGHTING)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
    if on:
        gl.glEnable(gl.GL_POLYGON_OFFSET_LINE if mode == "GL_LINE" else gl.GL_POLYGON_OFFSET_POINT)
    gl.glPolygonOffset(factor, units)
    gl.glPointSize(2.0)
    gl.glColor3f(0.1, 0.1, 0.1)
    sphere(gl, 1.0, 16, 10)
    # a floor quad: its outline offset by the slope of a steep plane
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 1, 1)
    for v in ((-1.0, -1, -1.0), (1.0, -1, -1.0), (1.0, -1, 1.0), (-1.0, -1, 1.0)):
        gl.glVertex3f(*v)
    gl.glEnd()


@pytest.mark.parametrize("kw", [{}, {"factor": 0.0, "units": -2.0}, {"factor": -2.0, "units": 0.0},
                                {"factor": 1.0, "units": 1.0}, {"mode": "GL_POINT"}, {"flat": True},
                                {"func": "GL_LEQUAL", "factor": 0.0, "units": 0.0},
                                {"func": "GL_LEQUAL", "on": False}],
                         ids=["outline", "units", "factor", "away", "points", "flat", "none", "off"])
def test_polygon_offset_line_point(reference, kw):
    compare(reference, outline_scene, **kw)


def test_polygon_offset_mixed_modes_raise():
    """Different front and back modes with a line offset on: Mesa decides the offset by
    a draw's first triangle; fixedgl raises, naming it."""
    from fixedgl import GL as F
    ctx = context.create_headless(16, 16)
    try:
        F.glEnable(F.GL_POLYGON_OFFSET_LINE)
        F.glPolygonMode(F.GL_BACK, F.GL_LINE)
        F.glBegin(F.GL_TRIANGLES)
        for v in ((0, 0), (0.5, 0), (0, 0.5)):
            F.glVertex2f(*v)
        F.glEnd()
        with pytest.raises(fixedgl.Error, match="GL_POLYGON_OFFSET_LINE"):
            F.glFinish()
    finally:
        ctx.release()


def offscreen_scene(gl, what="lines", width=1.0):
    """Smooth lines and points running off the window's edges (inside the depth range)."""
    ortho(gl, True)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glLineWidth(width)
    gl.glPointSize(6.0)
    if what == "points":
        gl.glBegin(gl.GL_POINTS)
        for i in range(30):
            gl.glColor4f(1, 0.5, 0.2, 0.8)
            gl.glVertex2f(-1.02 + 0.07 * i, 1.0 - 0.069 * i)
            gl.glVertex2f(0.99 + 0.003 * i, -0.9 + 0.06 * i)
        gl.glEnd()
        return
    if what == "flat":
        gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_LINES)
    for i in range(12):
        a = i * 0.52 + 0.1
        gl.glColor4f(1.0, 0.8, 0.2, 1.0)
        gl.glVertex2f(0.3 * math.cos(a), 0.3 * math.sin(a))
        gl.glColor4f(0.2, 0.9, 1.0, 0.5)
        gl.glVertex2f(2.5 * math.cos(a), 2.5 * math.sin(a))
    gl.glEnd()


@pytest.mark.parametrize("kw", [{}, {"width": 2.5}, {"what": "points"}, {"what": "flat"}],
                         ids=["lines", "wide", "points", "flat"])
def test_smooth_off_the_window(reference, kw):
    compare(reference, offscreen_scene, **kw)


def list_scene(gl, use_list=True):
    """Smooth lines and polygon stipple compiled into a display list, called twice."""
    ortho(gl, False)
    lst = gl.glGenLists(1)
    if use_list:
        gl.glNewList(lst, gl.GL_COMPILE)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glBegin(gl.GL_LINE_LOOP)
    for v in ((-0.8, -0.2), (0.7, -0.3), (0.2, 0.8)):
        gl.glColor4f(1, 1, 0.5, 0.8)
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glDisable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(FLY)
    gl.glRectf(-0.5, -0.5, 0.5, 0.0)
    if use_list:
        gl.glEndList()
        gl.glCallList(lst)
        gl.glDisable(gl.GL_POLYGON_STIPPLE)
        gl.glCallList(lst)


@pytest.mark.parametrize("use_list", [True, False], ids=["list", "immediate"])
def test_in_display_lists(reference, use_list):
    compare(reference, list_scene, use_list=use_list)


def stipple_list_scene(gl):
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    stipple_scene(gl, pattern=0x0F0F, factor=2)
    gl.glEndList()
    gl.glCallList(lst)


def test_line_stipple_in_display_lists_raise():
    """Mesa's display lists stipple a GL_LINE_STRIP after GL_LINES with another phase
    (cause not found yet): fixedgl raises for stippled lines from lists."""
    with pytest.raises(fixedgl.Error, match="GL_LINE_STIPPLE"):
        run_fixedgl(stipple_list_scene)
