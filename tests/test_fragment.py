"""Per-fragment state against Mesa: blending, alpha test, stencil, clip planes, fog,
polygon offset, depth range, logic op; their queries and errors.

Scenes are immediate mode (the EGL reference has no GLUT) except the teapot, which
needs freeglut's. Stencil scenes run on a fixedgl context with a stencil buffer, as
the reference has one.
"""
import math

import pytest

import fixedgl
from fixedgl import context, programs
from tests import harness
from tests.harness import compare, perspective_view
from tests.test_errors import inside_scene
from tests.test_lighting import floor, sphere

WHITE = (1.0, 1.0, 1.0, 1.0)


@pytest.fixture
def stencil_context():
    """fixedgl's harness context swapped for one with an 8-bit stencil buffer."""
    saved = harness._ctx
    harness._ctx = context.create_headless(*harness.SIZE, stencil=True)
    try:
        yield
    finally:
        harness._ctx.release()
        harness._ctx = saved
        if saved is not None:
            saved.make_current()


def lit_sphere(gl, color=(0.9, 0.5, 0.2), eye=(0.0, 1.0, 5.0)):
    gl.glClearColor(0.1, 0.2, 0.3, 0.5)
    perspective_view(gl, eye, 40.0, 50.0, (0.1, 0.2, 0.3))
    gl.glClearColor(0.1, 0.2, 0.3, 0.5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, WHITE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, WHITE)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)
    gl.glColor3f(*color)
    sphere(gl, 1.0, 32, 20)
    gl.glDisable(gl.GL_LIGHTING)


# ---- blending --------------------------------------------------------------------

FACTORS = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
           "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
           "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_ALPHA_SATURATE", "GL_CONSTANT_COLOR",
           "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA"]


def blend_grid_scene(gl, src, equation="GL_FUNC_ADD"):
    """Glass tiles over a lit sphere: one source factor, every destination factor."""
    lit_sphere(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendColor(0.2, 0.7, 0.4, 0.6)
    gl.glBlendEquation(getattr(gl, equation))
    n = 4
    for k, dst in enumerate(FACTORS):
        gl.glBlendFunc(getattr(gl, src), getattr(gl, dst))
        x, y = -1.0 + 2.0 * (k % n) / n, -1.0 + 2.0 * (k // n) / n
        gl.glBegin(gl.GL_QUADS)
        gl.glColor4f(0.3, 0.6, 0.9, 0.4)
        gl.glVertex2f(x, y)
        gl.glColor4f(0.9, 0.2, 0.5, 0.8)
        gl.glVertex2f(x + 2.0 / n, y)
        gl.glColor4f(0.6, 0.9, 0.1, 0.1)
        gl.glVertex2f(x + 2.0 / n, y + 2.0 / n)
        gl.glColor4f(0.1, 0.4, 0.7, 1.0)
        gl.glVertex2f(x, y + 2.0 / n)
        gl.glEnd()
    for p in ("GL_BLEND_SRC", "GL_BLEND_DST", "GL_BLEND_SRC_RGB", "GL_BLEND_DST_ALPHA",
              "GL_BLEND_EQUATION_RGB", "GL_BLEND_EQUATION_ALPHA", "GL_BLEND_COLOR"):
        gl.glGetIntegerv(getattr(gl, p))
        gl.glGetFloatv(getattr(gl, p))
    gl.glIsEnabled(gl.GL_BLEND)


@pytest.mark.parametrize("src", FACTORS)
def test_blend_factor_grid(reference, src):
    compare(reference, blend_grid_scene, src=src)


@pytest.mark.parametrize("equation", ["GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX"])
def test_blend_equations(reference, equation):
    compare(reference, blend_grid_scene, src="GL_SRC_ALPHA", equation=equation)


def blend_separate_scene(gl):
    lit_sphere(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO)
    gl.glBlendEquationSeparate(gl.GL_FUNC_ADD, gl.GL_MAX)
    gl.glColor4f(0.2, 0.8, 0.6, 0.35)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-1.5, -1.0, 1.2)
    gl.glVertex3f(1.5, -1.0, 1.2)
    gl.glVertex3f(0.0, 1.5, 1.2)
    gl.glEnd()
    for p in ("GL_BLEND_SRC_ALPHA", "GL_BLEND_DST_RGB", "GL_BLEND_EQUATION_ALPHA"):
        gl.glGetIntegerv(getattr(gl, p))


def test_blend_separate(reference):
    compare(reference, blend_separate_scene)


# ---- alpha test ---------------------------------------------------------------------

FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"]


def alpha_scene(gl, func, ref):
    """Sprites of flat alpha at and next to the reference (in 1/255 steps and finer),
    then a gradient quad."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(getattr(gl, func), ref)
    gl.glGetFloatv(gl.GL_ALPHA_TEST_REF)
    gl.glGetIntegerv(gl.GL_ALPHA_TEST_REF)
    gl.glGetIntegerv(gl.GL_ALPHA_TEST_FUNC)
    r8 = round(ref * 255)
    alphas = [(r8 + d) / 255 for d in (-2, -1, 0, 1, 2)] + [ref, ref - 1e-4, ref + 1e-4,
                                                             (r8 - 0.5) / 255, (r8 + 0.5) / 255,
                                                             (r8 - 1.5) / 255]
    for k, a in enumerate(alphas):
        x = -1.0 + 2.0 / 11 * k
        gl.glColor4f(1.0, 0.5 + 0.05 * k, 0.2, a)
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex2f(x, 0.0)
        gl.glVertex2f(x + 2.0 / 11, 0.0)
        gl.glVertex2f(x + 2.0 / 11, 1.0)
        gl.glVertex2f(x, 1.0)
        gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.2, 0.9, 0.4, 0.0)
    gl.glVertex2f(-1.0, -1.0)
    gl.glColor4f(0.2, 0.9, 0.4, 1.0)
    gl.glVertex2f(1.0, -1.0)
    gl.glVertex2f(1.0, 0.0)
    gl.glColor4f(0.2, 0.9, 0.4, 0.0)
    gl.glVertex2f(-1.0, 0.0)
    gl.glEnd()


@pytest.mark.parametrize("ref", [0.5, 0.25, 0.0, 1.0, 0.7, 2.0])
@pytest.mark.parametrize("func", FUNCS)
def test_alpha_test(reference, func, ref):
    compare(reference, alpha_scene, func=func, ref=ref)


def test_alpha_test_key():
    """The function is a key term; GL_ALWAYS and a disabled test compile nothing new."""
    ctx = context.create_headless(16, 16)
    try:
        s = ctx.state
        base = programs.make_key(s)
        assert base.fragment is None
        s.caps[fixedgl.GL.GL_ALPHA_TEST] = True
        assert programs.make_key(s) == base          # GL_ALWAYS
        s.frag.set_alpha_func(fixedgl.GL.GL_GREATER, 0.5)
        assert programs.make_key(s).fragment.alpha_func == fixedgl.GL.GL_GREATER
        s.frag.set_alpha_func(fixedgl.GL.GL_GREATER, 0.25)
        assert programs.make_key(s).fragment.alpha_func == fixedgl.GL.GL_GREATER
    finally:
        ctx.release()


def test_unused_fragment_state_keeps_the_glsl():
    """No term on: the GLSL is what it was before the fragment markers existed."""
    vert, frag = programs.generate(programs.Key())
    assert "//@FRAGMENT" not in vert + frag and "v_fog" not in vert + frag and "discard" not in frag


# ---- stencil ----------------------------------------------------------------------------

def reflection_scene(gl):
    """The course's stencil reflection: mark the floor, draw the mirrored sphere where
    marked, blend the floor over it, draw the sphere."""
    gl.glClearStencil(0)
    perspective_view(gl, (0.0, 2.5, 6.0), 40.0, 50.0, (0.1, 0.1, 0.15))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 4.0, 3.0, 0.0))
    # 1: the floor into the stencil only
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glColorMask(0, 0, 0, 0)
    gl.glDepthMask(0)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    floor(gl, 1.5, 6, 0.0)
    gl.glColorMask(1, 1, 1, 1)
    gl.glDepthMask(1)
    # 2: the mirrored sphere where the stencil is 1
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glPushMatrix()
    gl.glScalef(1.0, -1.0, 1.0)
    gl.glFrontFace(gl.GL_CW)
    gl.glTranslatef(0.0, 1.0, 0.0)
    gl.glColor3f(0.9, 0.3, 0.2)
    sphere(gl, 0.8, 24, 16)
    gl.glFrontFace(gl.GL_CCW)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_STENCIL_TEST)
    # 3: the floor blended over the reflection
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(0.7, 0.7, 0.8, 0.6)
    floor(gl, 1.5, 6, 0.0)
    gl.glDisable(gl.GL_BLEND)
    # 4: the sphere
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 1.0, 0.0)
    gl.glColor3f(0.9, 0.3, 0.2)
    sphere(gl, 0.8, 24, 16)
    gl.glPopMatrix()
    for p in ("GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_FAIL",
              "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS", "GL_STENCIL_WRITEMASK",
              "GL_STENCIL_BACK_FUNC", "GL_STENCIL_CLEAR_VALUE"):
        gl.glGetIntegerv(getattr(gl, p))


def test_stencil_reflection(reference, stencil_context):
    compare(reference, reflection_scene)


def stencil_ops_scene(gl, op):
    """Overlapping quads counting into the stencil with one op, then bands by value."""
    gl.glClearStencil(3)
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 200, 0xFF)
    gl.glStencilMask(0x7F)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, getattr(gl, op))
    for k in range(4):
        x = -0.9 + 0.3 * k
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(x, -0.9)
        gl.glVertex2f(x + 0.9, -0.9)
        gl.glVertex2f(x + 0.45, 0.9)
        gl.glEnd()
    gl.glStencilMask(0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    for value in range(0, 256, 1):
        gl.glStencilFunc(gl.GL_EQUAL, value, 0xFF)
        gl.glColor3f((value % 7) / 6, (value % 5) / 4, (value % 3) / 2)
        if value in (0, 1, 2, 3, 4, 5, 6, 7, 72, 74, 76, 124, 125, 126, 127, 200, 252, 253, 254, 255):
            gl.glBegin(gl.GL_QUADS)
            gl.glVertex2f(-1, -1)
            gl.glVertex2f(1, -1)
            gl.glVertex2f(1, 1)
            gl.glVertex2f(-1, 1)
            gl.glEnd()
    gl.glGetIntegerv(gl.GL_STENCIL_WRITEMASK)


@pytest.mark.parametrize("op", ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
                                "GL_INCR_WRAP", "GL_DECR_WRAP"])
def test_stencil_ops(reference, stencil_context, op):
    compare(reference, stencil_ops_scene, op=op)


def stencil_separate_scene(gl):
    """Two-sided stencil: front faces increment, back faces decrement."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_KEEP, gl.GL_DECR_WRAP)
    gl.glStencilMaskSeparate(gl.GL_BACK, 0x0F)
    gl.glBegin(gl.GL_TRIANGLES)
    for a, b, c in (((-0.9, -0.9), (0.5, -0.9), (-0.2, 0.8)), ((0.9, -0.5), (-0.5, -0.6), (0.2, 0.9))):
        for v in (a, b, c):
            gl.glVertex2f(*v)
    gl.glEnd()
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    for value, color in ((1, (1, 0, 0)), (0x0F, (0, 1, 0)), (0, (0, 0, 1)), (0xFF, (1, 1, 0))):
        gl.glStencilFunc(gl.GL_EQUAL, value, 0xFF)
        gl.glColor3f(*color)
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex2f(-1, -1)
        gl.glVertex2f(1, -1)
        gl.glVertex2f(1, 1)
        gl.glVertex2f(-1, 1)
        gl.glEnd()
    for p in ("GL_STENCIL_BACK_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_PASS", "GL_STENCIL_BACK_WRITEMASK",
              "GL_STENCIL_WRITEMASK", "GL_STENCIL_BACK_VALUE_MASK", "GL_STENCIL_BACK_REF"):
        gl.glGetIntegerv(getattr(gl, p))


def test_stencil_separate(reference, stencil_context):
    compare(reference, stencil_separate_scene)


# ---- user clip planes ------------------------------------------------------------------

def clip_scene(gl, angle, planes=(0,)):
    """A plane set under one modelview, the sphere drawn under a rotated one."""
    lit_sphere(gl, eye=(0.0, 2.0, 5.0))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPushMatrix()
    gl.glRotatef(angle, 0.3, 1.0, 0.2)
    for i in planes:
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + i, (math.cos(i), 0.3 * i - 0.5, math.sin(i), 0.2 * i))
        gl.glEnable(gl.GL_CLIP_PLANE0 + i)
        gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + i)
        gl.glIsEnabled(gl.GL_CLIP_PLANE0 + i)
    gl.glPopMatrix()
    gl.glRotatef(-0.5 * angle, 0.0, 1.0, 0.0)
    gl.glColor3f(0.3, 0.8, 0.5)
    sphere(gl, 1.2, 28, 18)
    gl.glColor3f(0.8, 0.8, 0.3)
    floor(gl, 2.0, 8, -1.2)         # GL_QUADS crossing the planes: Mesa's split of clipped quads
    gl.glGetIntegerv(gl.GL_MAX_CLIP_PLANES)


@pytest.mark.parametrize("angle", [0.0, 35.0, -120.0])
@pytest.mark.parametrize("planes", [(0,), (1, 3), (0, 2, 5, 7)], ids=str)
def test_clip_planes(reference, angle, planes):
    compare(reference, clip_scene, angle=angle, planes=planes)


def teapot_clip_scene(gl, angle):
    gl.glClearColor(0.2, 0.2, 0.2, 1.0)
    perspective_view(gl, (0.0, 2.0, 6.0), 40.0, 50.0, (0.2, 0.2, 0.2))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glRotatef(angle, 0.0, 1.0, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.5, 0.0, 0.2))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glRotatef(angle, 1.0, 0.0, 0.0)
    gl.glColor3f(0.8, 0.6, 0.2)
    gl.glutSolidTeapot(1.2)


@pytest.mark.parametrize("angle", [20.0, 70.0])
def test_clip_plane_teapot(glut_reference, angle):
    compare(glut_reference, teapot_clip_scene, angle=angle)


# ---- fog ---------------------------------------------------------------------------------

def fog_scene(gl, mode, density=0.35, start=3.0, end=9.0, color=(0.6, 0.6, 0.7, 1.0), src=None,
              coord=None, separate=False, distance=None):
    gl.glClearColor(*color)
    perspective_view(gl, (0.0, 2.0, 7.0), 45.0, 50.0, color[:3])
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, WHITE)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, WHITE)
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glEnable(gl.GL_FOG)
    if mode is not None:
        gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
        gl.glFogf(gl.GL_FOG_DENSITY, density)
        gl.glFogf(gl.GL_FOG_START, start)
        gl.glFogf(gl.GL_FOG_END, end)
        gl.glFogfv(gl.GL_FOG_COLOR, color)
    gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)
    if distance is not None:
        gl.glFogi(0x855A, distance)
    if src is not None:
        gl.glFogi(gl.GL_FOG_COORD_SRC, getattr(gl, src))
        gl.glFogCoordf(coord)
    gl.glColor3f(0.9, 0.4, 0.3)
    for k in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(-1.8 + 1.4 * k, 0.0, -3.5 * k + 1.5)
        sphere(gl, 0.8, 20, 12)
        gl.glPopMatrix()
    gl.glColor3f(0.5, 0.8, 0.5)
    floor(gl, 8.0, 16, -0.8)
    for p in ("GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_COLOR",
              "GL_FOG_COORD_SRC"):
        gl.glGetFloatv(getattr(gl, p))
    gl.glGetIntegerv(gl.GL_FOG_COLOR)
    gl.glIsEnabled(gl.GL_FOG)


@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP", "GL_EXP2"])
@pytest.mark.parametrize("separate", [False, True])
def test_fog_modes(reference, mode, separate):
    compare(reference, fog_scene, mode=mode, separate=separate)


def test_fog_defaults(reference):
    """Fog enabled with its defaults (GL_EXP, density 1, black)."""
    compare(reference, fog_scene, mode=None, color=(0.0, 0.0, 0.0, 0.0))


@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP2"])
@pytest.mark.parametrize("coord", [2.0, 5.5, -4.0])
def test_fog_coord_source(reference, mode, coord):
    compare(reference, fog_scene, mode=mode, src="GL_FOG_COORD", coord=coord)


@pytest.mark.parametrize("distance", [0x855B, 0x2502, 0x855C], ids=["radial", "plane", "plane_abs"])
def test_fog_distance_mode(reference, distance):
    compare(reference, fog_scene, mode="GL_EXP", density=0.2, distance=distance)


def test_fog_linear_equal_start_end(reference):
    compare(reference, fog_scene, mode="GL_LINEAR", start=4.0, end=4.0)


# ---- polygon offset, depth range, logic op ----------------------------------------------

def offset_scene(gl, factor, units):
    """A decal on a tilted floor with GL_POLYGON_OFFSET_FILL; outlines of a sphere drawn
    in GL_LINE over its offset fill."""
    perspective_view(gl, (0.0, 3.0, 6.0), 40.0, 50.0, (0.1, 0.1, 0.1))
    gl.glColor3f(0.4, 0.4, 0.5)
    floor(gl, 2.5, 10, -1.0)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(factor, units)
    gl.glColor3f(0.9, 0.9, 0.2)
    floor(gl, 0.8, 2, -1.0)          # the decal: coplanar with the floor, pulled forward
    gl.glPolygonOffset(-factor, -units)
    gl.glColor3f(0.2, 0.5, 0.9)
    sphere(gl, 0.9, 16, 10)           # its fill pushed back
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(1.0, 1.0, 1.0)
    sphere(gl, 0.9, 16, 10)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glGetFloatv(gl.GL_POLYGON_OFFSET_FACTOR)
    gl.glGetFloatv(gl.GL_POLYGON_OFFSET_UNITS)
    gl.glIsEnabled(gl.GL_POLYGON_OFFSET_FILL)


@pytest.mark.parametrize("factor,units", [(-1.0, -1.0), (-2.0, 0.0), (0.0, -4.0), (1.0, 1.0)])
def test_polygon_offset(reference, factor, units):
    compare(reference, offset_scene, factor=factor, units=units)


def depth_range_scene(gl, near, far):
    perspective_view(gl, (0.0, 1.0, 5.0), 40.0, 50.0, (0.1, 0.1, 0.1))
    gl.glDepthRange(near, far)
    gl.glColor3f(0.9, 0.3, 0.3)
    sphere(gl, 1.0)
    gl.glDepthRange(0.0, 1.0)
    gl.glColor3f(0.3, 0.9, 0.3)
    floor(gl, 2.0, 8, -0.3)
    gl.glDepthRange(near, far)
    gl.glGetDoublev(gl.GL_DEPTH_RANGE)
    gl.glGetIntegerv(gl.GL_DEPTH_RANGE)


@pytest.mark.parametrize("near,far", [(0.0, 0.5), (0.5, 1.0), (0.2, 0.21), (1.0, 0.0), (-1.0, 2.0)])
def test_depth_range(reference, near, far):
    compare(reference, depth_range_scene, near=near, far=far)


LOGIC_OPS = ["GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP", "GL_XOR",
             "GL_OR", "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE", "GL_COPY_INVERTED",
             "GL_OR_INVERTED", "GL_NAND", "GL_SET"]


def logic_op_scene(gl, op):
    lit_sphere(gl)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(getattr(gl, op))
    gl.glColor4f(0.3, 0.7, 0.55, 0.6)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-1.5, -1.0, 1.2)
    gl.glVertex3f(1.5, -1.0, 1.2)
    gl.glVertex3f(0.0, 1.5, 1.2)
    gl.glEnd()
    gl.glGetIntegerv(gl.GL_LOGIC_OP_MODE)
    gl.glIsEnabled(gl.GL_COLOR_LOGIC_OP)


@pytest.mark.parametrize("op", LOGIC_OPS)
def test_logic_op(reference, op):
    compare(reference, logic_op_scene, op=op)


def dither_scene(gl):
    gl.glDisable(gl.GL_DITHER)
    gl.glIsEnabled(gl.GL_DITHER)
    gl.glEnable(gl.GL_DITHER)
    gl.glIsEnabled(gl.GL_DITHER)
    lit_sphere(gl)


def test_dither_draws_nothing_different(reference):
    compare(reference, dither_scene)


def polygon_smooth_scene(gl):
    """GL_POLYGON_SMOOTH with the saturate blend it is used with: llvmpipe draws the
    polygon as without it (fixedgl accepts it so)."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_POLYGON_SMOOTH)
    gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, gl.GL_NICEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA_SATURATE, gl.GL_ONE)
    gl.glColor3f(1.0, 0.5, 0.2)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in ((-0.83, -0.71), (0.77, -0.52), (0.13, 0.81)):
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glIsEnabled(gl.GL_POLYGON_SMOOTH)


def test_polygon_smooth(reference):
    compare(reference, polygon_smooth_scene)


# ---- queries and errors ----------------------------------------------------------------------

def defaults_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    for p in ("GL_BLEND_SRC", "GL_BLEND_DST", "GL_BLEND_SRC_RGB", "GL_BLEND_DST_RGB", "GL_BLEND_SRC_ALPHA",
              "GL_BLEND_DST_ALPHA", "GL_BLEND_EQUATION_RGB", "GL_BLEND_EQUATION_ALPHA", "GL_BLEND_COLOR",
              "GL_ALPHA_TEST_FUNC", "GL_ALPHA_TEST_REF", "GL_STENCIL_FUNC", "GL_STENCIL_REF",
              "GL_STENCIL_VALUE_MASK", "GL_STENCIL_WRITEMASK", "GL_STENCIL_FAIL", "GL_STENCIL_BACK_FUNC",
              "GL_STENCIL_BACK_WRITEMASK", "GL_POLYGON_OFFSET_FACTOR", "GL_POLYGON_OFFSET_UNITS",
              "GL_DEPTH_RANGE", "GL_LOGIC_OP_MODE", "GL_MAX_CLIP_PLANES", "GL_FOG_MODE", "GL_FOG_DENSITY",
              "GL_FOG_START", "GL_FOG_END", "GL_FOG_COLOR", "GL_FOG_INDEX", "GL_FOG_COORD_SRC",
              "GL_CURRENT_FOG_COORD", "GL_LINE_STIPPLE_PATTERN", "GL_LINE_STIPPLE_REPEAT",
              "GL_STENCIL_CLEAR_VALUE"):
        for get in ("glGetIntegerv", "glGetFloatv", "glGetBooleanv"):
            getattr(gl, get)(getattr(gl, p))
    for cap in ["GL_BLEND", "GL_ALPHA_TEST", "GL_STENCIL_TEST", "GL_FOG", "GL_DITHER", "GL_COLOR_LOGIC_OP",
                "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT",
                "GL_LINE_STIPPLE", "GL_POLYGON_STIPPLE", "GL_POINT_SMOOTH", "GL_LINE_SMOOTH",
                "GL_POLYGON_SMOOTH"]:
        gl.glIsEnabled(getattr(gl, cap))
    for i in range(8):
        gl.glIsEnabled(gl.GL_CLIP_PLANE0 + i)
        gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + i)


def test_defaults(reference, stencil_context):
    compare(reference, defaults_scene)


def values_scene(gl):
    """Values as Mesa keeps them: clamped colours and references, masks, stipple."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glBlendColor(2.0, -1.0, 0.5, 0.25)
    gl.glAlphaFunc(gl.GL_LESS, 1.5)
    gl.glGetFloatv(gl.GL_ALPHA_TEST_REF)
    gl.glAlphaFunc(gl.GL_LESS, 0.3)
    gl.glStencilFunc(gl.GL_LESS, 300, 0x1FF)
    gl.glGetIntegerv(gl.GL_STENCIL_REF)
    gl.glGetIntegerv(gl.GL_STENCIL_VALUE_MASK)
    gl.glStencilFunc(gl.GL_LESS, -5, 0xFFFFFFFF)
    gl.glStencilMask(0x1FF)
    gl.glFogfv(gl.GL_FOG_COLOR, (2.0, -1.0, 0.5, 0.25))
    gl.glGetFloatv(gl.GL_FOG_COLOR)
    gl.glFogiv(gl.GL_FOG_COLOR, (2 ** 31 - 1, 0, 2 ** 30, -5))
    gl.glGetFloatv(gl.GL_FOG_COLOR)
    gl.glFogf(gl.GL_FOG_COLOR, 0.5)
    gl.glFogi(gl.GL_FOG_START, 3)
    gl.glFogf(gl.GL_FOG_MODE, float(gl.GL_LINEAR))
    gl.glFogf(gl.GL_FOG_INDEX, 2.5)
    gl.glDepthRange(-1.0, 2.0)
    gl.glPolygonOffset(1.5, -2.25)
    gl.glLineStipple(0, 0x12345)
    gl.glGetIntegerv(gl.GL_LINE_STIPPLE_REPEAT)
    gl.glLineStipple(1000, 0xF0F0)
    gl.glLogicOp(gl.GL_XOR)
    gl.glFogCoordf(2.5)
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glRotatef(30.0, 1.0, 1.0, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE3, (1.0, -2.0, 0.5, 4.0))
    gl.glClipPlane(gl.GL_CLIP_PLANE0 + 7, (0.0, 0.0, 1.0, 1.0))
    gl.glGetClipPlane(gl.GL_CLIP_PLANE3)
    gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + 7)
    defaults_scene(gl)


def test_values(reference, stencil_context):
    compare(reference, values_scene)


BAD = 0x1234
ERROR_CALLS = [
    ("glBlendFunc", (BAD, "GL_ONE")), ("glBlendFunc", ("GL_ONE", BAD)),
    ("glBlendFunc", ("GL_ONE", "GL_SRC_ALPHA_SATURATE")),
    ("glBlendFuncSeparate", ("GL_ONE", "GL_ONE", BAD, "GL_ONE")),
    ("glBlendEquation", ("GL_ONE",)), ("glBlendEquationSeparate", ("GL_FUNC_ADD", BAD)),
    ("glAlphaFunc", (BAD, 0.5)), ("glAlphaFunc", ("GL_ZERO", 0.5)),
    ("glStencilFunc", (BAD, 1, 1)), ("glStencilFuncSeparate", ("GL_LEFT", "GL_LESS", 1, 1)),
    ("glStencilOp", ("GL_ONE", "GL_KEEP", "GL_KEEP")), ("glStencilOp", ("GL_KEEP", "GL_KEEP", BAD)),
    ("glStencilOpSeparate", ("GL_FRONT_AND_BACK", "GL_KEEP", "GL_ZERO", "GL_INVERT")),
    ("glStencilOpSeparate", (BAD, "GL_KEEP", "GL_ZERO", "GL_INVERT")),
    ("glStencilMaskSeparate", ("GL_LEFT", 1)), ("glLogicOp", ("GL_ONE",)), ("glLogicOp", (0x1510,)),
    ("glClipPlane", (0x3008, (1, 2, 3, 4))), ("glClipPlane", (BAD, (1, 2, 3, 4))),
    ("glGetClipPlane", (0x3008,)), ("glEnable", (0x3008,)), ("glIsEnabled", (0x3008,)),
    ("glFogf", ("GL_FOG_DENSITY", -1.0)), ("glFogi", ("GL_FOG_MODE", "GL_ZERO")),
    ("glFogi", ("GL_FOG_COORD_SRC", "GL_ONE")), ("glFogf", (BAD, 1.0)), ("glFogi", (0x855A, BAD)),
    ("glFogfv", ("GL_FOG_COLOR", (0.1, 0.2, 0.3, 0.4))),
]


def errors_scene(gl, name, args):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    getattr(gl, name)(*(getattr(gl, a) if isinstance(a, str) else a for a in args))
    gl.glGetError()
    defaults_scene(gl)


@pytest.mark.parametrize("name,args", ERROR_CALLS, ids=[f"{n}{a}" for n, a in ERROR_CALLS])
def test_errors(reference, stencil_context, name, args):
    compare(reference, errors_scene, name=name, args=args)


INSIDE = [
    ("glBlendFunc", ("GL_SRC_ALPHA", "GL_ONE")), ("glBlendFuncSeparate", ("GL_ONE", "GL_ONE", "GL_ONE", "GL_ONE")),
    ("glBlendEquation", ("GL_MAX",)), ("glBlendEquationSeparate", ("GL_MAX", "GL_MIN")),
    ("glBlendColor", (1, 1, 1, 1)), ("glAlphaFunc", ("GL_LESS", 0.5)), ("glAlphaFunc", (BAD, 0.5)),
    ("glStencilFunc", ("GL_LESS", 1, 1)), ("glStencilFuncSeparate", ("GL_BACK", "GL_LESS", 1, 1)),
    ("glStencilOp", ("GL_ZERO", "GL_KEEP", "GL_KEEP")),
    ("glStencilOpSeparate", ("GL_BACK", "GL_ZERO", "GL_KEEP", "GL_KEEP")), ("glStencilMask", (3,)),
    ("glStencilMaskSeparate", ("GL_FRONT", 3)), ("glPolygonOffset", (1.0, 1.0)), ("glDepthRange", (0.2, 0.3)),
    ("glLogicOp", ("GL_XOR",)), ("glClipPlane", ("GL_CLIP_PLANE0", (1, 0, 0, 0))),
    ("glGetClipPlane", ("GL_CLIP_PLANE0",)), ("glFogf", ("GL_FOG_DENSITY", 0.5)),
    ("glFogi", ("GL_FOG_MODE", "GL_LINEAR")), ("glFogfv", ("GL_FOG_COLOR", (1, 0, 0, 1))),
    ("glFogiv", ("GL_FOG_MODE", (0x0801,))), ("glLineStipple", (2, 0xF0F0)),
    ("glEnable", ("GL_BLEND",)), ("glIsEnabled", ("GL_CLIP_PLANE0",)), ("glFogCoordf", (0.5,)),
    ("glGetFloatv", ("GL_FOG_COLOR",)),
]


@pytest.mark.parametrize("name,args", INSIDE, ids=[f"{n}{a}" for n, a in INSIDE])
def test_refused_between_begin_end(reference, name, args):
    compare(reference, inside_scene, name=name, args=args)

