"""Per-fragment and raster state against Mesa: polygon modes, culling, depth, clears,
viewport and scissor, wide points and lines, colour masks, batching, glReadPixels."""
import math

import numpy as np
import pytest

import fixedgl
from tests.harness import compare, run_fixedgl


def clear(gl, color=(0.1, 0.1, 0.15, 1)):
    gl.glClearColor(*color)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def _star(cx, cy, r, n, phase=0.3):
    return [(cx + r * math.cos(phase + 2 * math.pi * i / n), cy + r * math.sin(phase + 2 * math.pi * i / n))
            for i in range(n)]


COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (0.5, 0.2, 0.9)]


def mixed_facing(gl):
    """Polygons of several modes, some counter-clockwise on screen and some clockwise."""
    def block(mode, pts):
        gl.glBegin(mode)
        for i, p in enumerate(pts):
            gl.glColor3f(*COLORS[i % len(COLORS)])
            gl.glVertex2f(*p)
        gl.glEnd()
    block(gl.GL_TRIANGLES, [(-0.9, 0.3), (-0.5, 0.3), (-0.7, 0.85),        # ccw
                            (-0.4, 0.3), (-0.2, 0.85), (0.0, 0.3)])        # cw
    block(gl.GL_QUADS, [(0.1, 0.3), (0.45, 0.3), (0.45, 0.8), (0.1, 0.8),  # ccw
                        (0.55, 0.3), (0.55, 0.8), (0.9, 0.8), (0.9, 0.3)])  # cw
    block(gl.GL_TRIANGLE_STRIP, [(-0.9, -0.3), (-0.9, 0.1), (-0.6, -0.25), (-0.55, 0.15),
                                 (-0.3, -0.3), (-0.2, 0.1)])
    block(gl.GL_QUAD_STRIP, [(0.0, -0.3), (0.05, 0.1), (0.3, -0.25), (0.35, 0.2), (0.6, -0.3), (0.65, 0.1)])
    block(gl.GL_POLYGON, _star(-0.55, -0.65, 0.28, 7))
    block(gl.GL_POLYGON, _star(0.45, -0.65, 0.28, 6)[::-1])
    block(gl.GL_TRIANGLE_FAN, [(0.0, -0.65)] + _star(0.0, -0.65, 0.2, 5)[:4])


MODES = ["GL_FILL", "GL_LINE", "GL_POINT"]


def polygon_mode_scene(gl, front, back, cull, front_face, shade):
    clear(gl)
    gl.glShadeModel(getattr(gl, shade))
    gl.glPointSize(3)
    gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
    gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
    gl.glFrontFace(getattr(gl, front_face))
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, cull))
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glIsEnabled(gl.GL_CULL_FACE)
    mixed_facing(gl)


@pytest.mark.parametrize("back", MODES)
@pytest.mark.parametrize("front", MODES)
def test_polygon_mode_per_face(reference, front, back):
    compare(reference, polygon_mode_scene, front=front, back=back, cull=None,
            front_face="GL_CCW", shade="GL_SMOOTH")


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("cull", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
@pytest.mark.parametrize("modes", [("GL_FILL", "GL_FILL"), ("GL_LINE", "GL_FILL"), ("GL_POINT", "GL_LINE")])
def test_culling(reference, modes, cull, front_face, shade):
    compare(reference, polygon_mode_scene, front=modes[0], back=modes[1], cull=cull,
            front_face=front_face, shade=shade)


def polygon_mode_3d_scene(gl, front, back):
    """A perspective view where facing is decided after projection."""
    clear(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0, 0, -3.5)
    gl.glRotatef(40, 1, 0.6, 0.2)
    gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
    gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_QUADS)
    for i, (n, quad) in enumerate([((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
                                   ((0, 0, -1), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)]),
                                   ((0, 1, 0), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
                                   ((1, 0, 0), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)])]):
        gl.glColor3f(*COLORS[i])
        for v in quad:
            gl.glVertex3f(*v)
    gl.glEnd()


@pytest.mark.parametrize("front,back", [("GL_LINE", "GL_LINE"), ("GL_FILL", "GL_LINE"),
                                        ("GL_LINE", "GL_POINT"), ("GL_POINT", "GL_FILL")])
def test_polygon_mode_perspective(reference, front, back):
    compare(reference, polygon_mode_3d_scene, front=front, back=back)


# ---- depth -----------------------------------------------------------------------------

DEPTH_FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
               "GL_GEQUAL", "GL_ALWAYS"]


def depth_scene(gl, func, mask=True, clear_depth=1.0, test=True):
    """Overlapping slanted quads, drawn far to near and near to far, over a cleared depth."""
    gl.glClearDepth(clear_depth)
    clear(gl)
    if test:
        gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(getattr(gl, func))
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 0, 0)
    for v in [(-0.8, -0.8, -0.5), (0.4, -0.8, 0.5), (0.4, 0.4, 0.5), (-0.8, 0.4, -0.5)]:
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glDepthMask(mask)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0, 1, 0)
    for v in [(-0.4, -0.4, 0.6), (0.8, -0.4, -0.6), (0.8, 0.8, -0.6), (-0.4, 0.8, 0.6)]:
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)       # a third, to show what the second wrote to depth
    gl.glColor3f(0, 0, 1)
    for v in [(-0.9, 0.0, 0.0), (0.9, -0.1, 0.0), (0.0, 0.9, 0.0)]:
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glGetIntegerv(gl.GL_DEPTH_FUNC)
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
    gl.glGetFloatv(gl.GL_DEPTH_CLEAR_VALUE)


@pytest.mark.parametrize("func", DEPTH_FUNCS)
def test_depth_func(reference, func):
    compare(reference, depth_scene, func=func)


@pytest.mark.parametrize("func", ["GL_LESS", "GL_GEQUAL"])
def test_depth_mask_off(reference, func):
    compare(reference, depth_scene, func=func, mask=False)


@pytest.mark.parametrize("clear_depth", [0.0, 0.3, 0.5, 0.75, 2.0, -1.0])
def test_clear_depth(reference, clear_depth):
    compare(reference, depth_scene, func="GL_LESS", clear_depth=clear_depth)


def test_depth_test_off(reference):
    compare(reference, depth_scene, func="GL_NEVER", test=False)


# ---- clear, colour mask, viewport, scissor ----------------------------------------------

def clear_bits_scene(gl, bits):
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClearDepth(1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 1, 0)
    for v in [(-0.8, -0.8, 0), (0.8, -0.8, 0), (0, 0.8, 0)]:
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glClearColor(0.9, 0.1, 0.3, 0.5)
    gl.glClear(sum(getattr(gl, b) for b in bits))
    gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    gl.glBegin(gl.GL_QUADS)            # shows whether depth was cleared
    gl.glColor3f(0, 0.5, 1)
    for v in [(-0.5, -0.5, 0.2), (0.5, -0.5, 0.2), (0.5, 0.5, 0.2), (-0.5, 0.5, 0.2)]:
        gl.glVertex3f(*v)
    gl.glEnd()


@pytest.mark.parametrize("bits", [(), ("GL_COLOR_BUFFER_BIT",), ("GL_DEPTH_BUFFER_BIT",),
                                  ("GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT"),
                                  ("GL_STENCIL_BUFFER_BIT",), ("GL_ACCUM_BUFFER_BIT",)], ids=str)
def test_clear_bits(reference, bits):
    compare(reference, clear_bits_scene, bits=bits)


@pytest.mark.parametrize("color", [(0, 0, 0, 0), (1, 1, 1, 1), (0.5, 0.25, 0.125, 0.75),
                                   (1.5, -0.5, 0.3, 2), (0.1, 0.2, 0.3, 0.4)], ids=str)
def test_clear_color(reference, color):
    def_scene = clear_color_scene
    compare(reference, def_scene, color=color)


def clear_color_scene(gl, color):
    gl.glClearColor(*color)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    gl.glGetIntegerv(gl.GL_COLOR_CLEAR_VALUE)


def color_mask_scene(gl, mask):
    clear(gl, (0.5, 0.5, 0.5, 0.5))
    gl.glColorMask(*mask)
    gl.glGetBooleanv(gl.GL_COLOR_WRITEMASK)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1, 0.2, 0.9, 0.1)
    for v in [(-0.8, -0.8), (0.8, -0.8), (0, 0.8)]:
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glClearColor(0, 1, 0, 1)       # the mask applies to glClear too
    gl.glScissor(0, 0, 40, 40)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColorMask(1, 1, 1, 1)        # so the harness reads everything


@pytest.mark.parametrize("mask", [(1, 1, 1, 1), (0, 0, 0, 0), (1, 0, 1, 0), (0, 1, 0, 1), (1, 1, 1, 0)], ids=str)
def test_color_mask(reference, mask):
    compare(reference, color_mask_scene, mask=mask)


def viewport_scene(gl, viewport):
    clear(gl)
    gl.glViewport(*viewport)
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glBegin(gl.GL_TRIANGLES)
    for c, v in [((1, 0, 0), (-1, -1)), ((0, 1, 0), (1, -1)), ((0, 0, 1), (0, 1)),
                 ((1, 1, 0), (-1, 1)), ((0, 1, 1), (-0.9, 0.2)), ((1, 0, 1), (-0.2, 0.9))]:
        gl.glColor3f(*c)
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    gl.glColor3f(1, 1, 1)
    for v in [(-0.99, -0.99), (0.99, -0.99), (0.99, 0.99), (-0.99, 0.99)]:
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("viewport", [(0, 0, 128, 128), (10, 20, 60, 90), (-30, -10, 100, 80),
                                      (64, 64, 128, 128), (5, 5, 0, 0), (0, 0, 300, 40)], ids=str)
def test_viewport(reference, viewport):
    compare(reference, viewport_scene, viewport=viewport)


def scissor_scene(gl, box, enabled):
    clear(gl)
    gl.glScissor(*box)
    if enabled:
        gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glGetIntegerv(gl.GL_SCISSOR_BOX)
    gl.glIsEnabled(gl.GL_SCISSOR_TEST)
    gl.glClearColor(0.3, 0.6, 0.3, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)          # the scissor applies to glClear
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 0.5, 0)
    for v in [(-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)]:
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1, 1, 1)
    gl.glVertex2f(-1, 0.05)
    gl.glVertex2f(1, 0.05)
    gl.glEnd()


@pytest.mark.parametrize("enabled", [True, False])
@pytest.mark.parametrize("box", [(20, 30, 50, 40), (-10, -10, 50, 60), (100, 100, 100, 100), (0, 0, 0, 0)], ids=str)
def test_scissor(reference, box, enabled):
    compare(reference, scissor_scene, box=box, enabled=enabled)


# ---- wide points and lines -------------------------------------------------------------

def wide_scene(gl, width, shade="GL_SMOOTH"):
    clear(gl)
    gl.glShadeModel(getattr(gl, shade))
    gl.glPointSize(width)
    gl.glLineWidth(width)
    gl.glGetFloatv(gl.GL_POINT_SIZE)
    gl.glGetFloatv(gl.GL_LINE_WIDTH)
    gl.glBegin(gl.GL_POINTS)
    for i, (x, y) in enumerate([(-0.8, 0.8), (-0.5, 0.83), (-0.2, 0.76), (0.1, 0.8), (0.42, 0.81), (0.73, 0.79)]):
        gl.glColor3f(*COLORS[i])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    for i, (a, b) in enumerate([((-0.9, 0.5), (0.9, 0.55)), ((-0.9, 0.3), (0.9, 0.1)),
                                ((-0.7, -0.9), (-0.6, 0.0)), ((-0.3, -0.9), (0.2, -0.1)),
                                ((0.3, -0.2), (0.9, -0.9))]):
        gl.glColor3f(*COLORS[i])
        gl.glVertex2f(*a)
        gl.glColor3f(*COLORS[i + 2])
        gl.glVertex2f(*b)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    for i, p in enumerate([(0.3, -0.1), (0.5, 0.0), (0.6, -0.3), (0.85, -0.2)]):
        gl.glColor3f(*COLORS[i])
        gl.glVertex2f(*p)
    gl.glEnd()


@pytest.mark.parametrize("width", [1, 1.5, 1.75, 2, 2.5, 3, 3.5, 4, 4.5, 5.5, 7, 10])
def test_wide_points_and_lines(reference, width):
    compare(reference, wide_scene, width=width)


def test_wide_flat(reference):
    compare(reference, wide_scene, width=5, shade="GL_FLAT")


@pytest.mark.parametrize("width", [float("nan"), float("inf"), 1000, 0.25])
def test_extreme_sizes(reference, width):
    """Sizes Mesa accepts: NaN, infinity, past its 255 limit, below 1. Never a crash."""
    compare(reference, wide_scene, width=width)


# ---- batching and ordering ----------------------------------------------------------

def _draws():
    return fixedgl.current.context().state.renderer.draws


def test_consecutive_blocks_are_one_draw():
    def scene(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glFinish()
        before = _draws()
        for i in range(50):
            gl.glBegin(gl.GL_QUADS)
            gl.glColor3f(i / 50, 0, 1)
            for v in [(0, 0), (0.1, 0), (0.1, 0.1), (0, 0.1)]:
                gl.glVertex2f(v[0] - 1 + i * 0.03, v[1])
            gl.glEnd()
            gl.glBegin(gl.GL_TRIANGLES)           # another mode of the same class
            gl.glVertex2f(-1 + i * 0.03, -0.5)
            gl.glVertex2f(-0.95 + i * 0.03, -0.5)
            gl.glVertex2f(-0.97 + i * 0.03, -0.4)
            gl.glEnd()
        gl.glFinish()
        assert _draws() - before == 1
        before = _draws()
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(0, 0)
        gl.glVertex2f(0.5, 0)
        gl.glVertex2f(0, 0.5)
        gl.glEnd()
        gl.glShadeModel(gl.GL_FLAT)               # a state change draws what is pending
        assert _draws() - before == 1
        gl.glShadeModel(gl.GL_FLAT)               # no change: nothing to draw
        gl.glMatrixMode(gl.GL_PROJECTION)         # not a drawing change
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
        assert _draws() - before == 1
    run_fixedgl(scene)


def in_order_scene(gl):
    """State changes and reads between blocks act where they are in the call order."""
    clear(gl)
    tri = [(-0.8, -0.8), (0.0, -0.8), (-0.4, 0.0)]
    for k, change in enumerate(["color", "shade", "matrix", "depth", "viewport", "clear", "read",
                                "width", "mask"]):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(*COLORS[k % 8])
        gl.glVertex2f(*tri[0])
        gl.glColor3f(*COLORS[(k + 3) % 8])
        gl.glVertex2f(*tri[1])
        gl.glVertex2f(*tri[2])
        gl.glEnd()
        if change == "color":
            gl.glColor3f(1, 1, 1)
        elif change == "shade":
            gl.glShadeModel(gl.GL_FLAT)
        elif change == "matrix":
            gl.glTranslatef(0.35, 0.1, 0)
        elif change == "depth":
            gl.glEnable(gl.GL_DEPTH_TEST)
        elif change == "viewport":
            gl.glViewport(10, 10, 100, 100)
        elif change == "clear":
            gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        elif change == "read":
            px = gl.glReadPixels(30, 30, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
            gl.log.append(("mid-frame", bytes(px)))
        elif change == "width":
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
            gl.glLineWidth(3)
        elif change == "mask":
            gl.glColorMask(1, 0, 1, 1)
        gl.glTranslatef(0.12, 0.15, 0)
    gl.glColorMask(1, 1, 1, 1)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)


def test_results_as_if_in_order(reference):
    compare(reference, in_order_scene)


# ---- glReadPixels ---------------------------------------------------------------------

def read_scene(gl, fmt, type_, rect):
    clear(gl, (0.2, 0.4, 0.6, 0.8))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 128, 0, 128, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_POINTS)
    for y in range(4):
        for x in range(5):
            gl.glColor4ub(40 * x + 7, 50 * y + 3, 90 + 10 * x + y, 255 - 30 * x - 7 * y)
            gl.glVertex2f(x + 0.5, y + 0.5)
    gl.glEnd()
    px = gl.glReadPixels(*rect, getattr(gl, fmt), getattr(gl, type_))
    gl.log.append(("pixels", (type(px).__name__, str(getattr(px, "dtype", "")), np.shape(px),
                              bytes(np.asarray(px).tobytes()))))


FORMATS = ["GL_RGB", "GL_RGBA", "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_BGR", "GL_BGRA",
           "GL_LUMINANCE", "GL_LUMINANCE_ALPHA"]


@pytest.mark.parametrize("type_", ["GL_UNSIGNED_BYTE", "GL_FLOAT"])
@pytest.mark.parametrize("fmt", FORMATS)
def test_readpixels_forms(reference, fmt, type_):
    compare(reference, read_scene, fmt=fmt, type_=type_, rect=(0, 0, 5, 4))


@pytest.mark.parametrize("rect", [(1, 1, 3, 2), (0, 0, 1, 1), (0, 0, 1, 4), (3, 0, 1, 1), (-2, -1, 4, 3),
                                  (126, 125, 5, 5), (200, 200, 2, 2), (0, 0, 0, 3)], ids=str)
@pytest.mark.parametrize("type_", ["GL_UNSIGNED_BYTE", "GL_FLOAT"])
def test_readpixels_rects(reference, rect, type_):
    compare(reference, read_scene, fmt="GL_RGB", type_=type_, rect=rect)


def read_bad_scene(gl):
    """Refused by PyOpenGL before GL sees them: negative sizes and unknown formats."""
    clear(gl)
    for args in [(0, 0, -1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE), (0, 0, 1, -1, gl.GL_RGBA, gl.GL_FLOAT),
                 (0, 0, 1, 1, gl.GL_CULL_FACE, gl.GL_UNSIGNED_BYTE)]:
        try:
            gl.glReadPixels(*args)
        except ValueError:
            gl.log.append(("raised", "ValueError"))
    gl.glGetError()


def test_readpixels_refused(reference):
    compare(reference, read_bad_scene)


# ---- how Mesa splits quads --------------------------------------------------------

def quad_grid_scene(gl, n, outside, flat=False, blocks=False):
    """n small smooth quads (four colours each); those in `outside` lie beyond the right
    edge. Mesa splits a quad along v1-v3 when a vertex of its piece of the primitive
    (4096 vertices) needs clipping, else along v0-v2."""
    clear(gl)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    if not blocks:
        gl.glBegin(gl.GL_QUADS)
    for k in range(n):
        cx, cy = -0.98 + 0.049 * (k % 40), -0.98 + 0.049 * ((k // 40) % 40)
        q = [(cx, cy), (cx + 0.04, cy + 0.005), (cx + 0.045, cy + 0.04), (cx + 0.003, cy + 0.035)]
        if k in outside:
            q = [(5.0, 0.0), (5.1, 0.0), (5.1, 0.1), (5.0, 0.1)]
        if blocks:
            gl.glBegin(gl.GL_QUADS)
        for i, v in enumerate(q):
            gl.glColor3f(*COLORS[i])
            gl.glVertex2f(*v)
        if blocks:
            gl.glEnd()
    if not blocks:
        gl.glEnd()


@pytest.mark.parametrize("outside", [(), (10,), (1100,), (10, 2100), (3000,)], ids=str)
def test_quad_split_per_clipped_piece(reference, outside):
    compare(reference, quad_grid_scene, n=3200, outside=outside)


@pytest.mark.parametrize("flat,blocks", [(True, False), (False, True)])
def test_quad_split_flat_and_blocks(reference, flat, blocks):
    compare(reference, quad_grid_scene, n=300, outside=(7,), flat=flat, blocks=blocks)


def clipped_quad_scene(gl, x):
    """One smooth quad with a corner at x: beyond the clip volume it splits the other way."""
    clear(gl)
    gl.glBegin(gl.GL_QUADS)
    for i, v in enumerate([(-0.8, -0.7, 0), (0.6, -0.8, 0), (x, 0.5, 0), (-0.5, 0.9, 0)]):
        gl.glColor3f(*COLORS[i])
        gl.glVertex3f(*v)
    gl.glEnd()


@pytest.mark.parametrize("x", [0.7, 1.0, 1.0001, 1.25, 3.0])
def test_quad_split_at_clip_boundary(reference, x):
    compare(reference, clipped_quad_scene, x=x)


# ---- a repeated batch reuses its GPU buffers --------------------------------------

def repeated_frames_scene(gl, change):
    """Three frames drawing the same large batch, each into its own part of the window;
    between them the matrix, the shading, or one vertex's colour changes."""
    clear(gl)
    for frame in range(3):
        gl.glViewport(0, 40 * frame, 128, 40)
        gl.glLoadIdentity()
        if change == "matrix":
            gl.glRotatef(10.0 * frame, 0, 0, 1)
        if change == "shade" and frame == 1:
            gl.glShadeModel(gl.GL_FLAT)
        gl.glBegin(gl.GL_QUADS)
        for k in range(400):
            cx, cy = -0.9 + 0.09 * (k % 20), -0.9 + 0.09 * (k // 20)
            for i, (dx, dy) in enumerate([(0, 0), (0.08, 0), (0.08, 0.08), (0, 0.08)]):
                c = COLORS[(i + k) % 8]
                if change == "vertex" and frame == 1 and k == 399 and i == 3:
                    c = (0.3, 0.3, 0.3)
                gl.glColor3f(*c)
                gl.glNormal3f(0, 0, 1)
                gl.glVertex2f(cx + dx, cy + dy)
        gl.glEnd()
        gl.glGetFloatv(gl.GL_CURRENT_COLOR)


@pytest.mark.parametrize("change", ["none", "matrix", "shade", "vertex"])
def test_repeated_batches(reference, change):
    compare(reference, repeated_frames_scene, change=change)


def test_repeated_batch_is_reused():
    def scene(gl):
        renderer = fixedgl.current.context().state.renderer
        geos = []
        for frame in range(3):
            gl.glBegin(gl.GL_TRIANGLES)
            for k in range(300):
                gl.glColor3f(1, 0, k / 300)
                gl.glVertex2f(k / 300, 0)
            gl.glEnd()
            gl.glFinish()
            geos.append(renderer.last_batch[1])
        assert geos[0] is geos[1] is geos[2]
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(300):
            gl.glColor3f(1, 0, k / 300)
            gl.glVertex2f(k / 300, 0.5 if k == 299 else 0)
        gl.glEnd()
        gl.glFinish()
        assert renderer.last_batch[1] is not geos[0]
    run_fixedgl(scene)


def current_attributes_scene(gl):
    """glColor and glNormal repeated, changed, given outside glBegin/glEnd, dropped with
    leftover vertices: what stays current, and what each vertex got."""
    clear(gl)
    gl.glColor3f(1, 0, 0)
    gl.glColor3f(1, 0, 0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.9, -0.9)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-0.1, -0.9)
    gl.glColor4f(0, 1, 0, 1)
    gl.glNormal3f(0, 1, 0)
    gl.glVertex2f(-0.5, -0.1)
    gl.glColor3f(0, 0, 1)           # a leftover vertex: dropped, its colour stays current
    gl.glVertex2f(0.5, 0.5)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glColor3fv((0.5, 0.5, 0.5))
    gl.glVertex2f(0, 0)             # outside glBegin/glEnd: ignored
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex2f(0.1, 0.1)
    gl.glColor3ub(255, 128, 0)
    gl.glVertex2f(0.9, 0.1)
    gl.glColor3d(0.5, 0.5, 0.5)
    gl.glNormal3fv((0, 0, -1))
    gl.glVertex2d(0.9, 0.9)
    gl.glVertex2f(0.1, 0.9)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)


def test_current_attributes(reference):
    compare(reference, current_attributes_scene)
