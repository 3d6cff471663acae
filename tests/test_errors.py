"""GL error semantics as Mesa's, and GLError / ERROR_CHECKING as PyOpenGL's.

Through the harness every call's raised GLError code, and every glGetError result,
is compared with Mesa through PyOpenGL. After each failing call the state it would
have changed is read back, so "the failing call changes nothing" is compared too.
"""
import numpy as np
import pytest

import fixedgl
from tests.harness import compare, run_fixedgl

BAD = 0x1234        # no GL enum


def clear(gl):
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def triangle(gl, color=(1, 1, 1)):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(*color)
    for v in [(-0.7, -0.6), (0.8, -0.5), (0.1, 0.7)]:
        gl.glVertex2f(*v)
    gl.glEnd()


# ---- GL_INVALID_ENUM and GL_INVALID_VALUE; the failing call changes nothing -----------

# (call, args, the state to read back after it)
BAD_CALLS = [
    ("glMatrixMode", (BAD,), "GL_MATRIX_MODE"),
    ("glMatrixMode", (0x1703,), "GL_MATRIX_MODE"),        # GL_COLOR's neighbour: not a stack here
    ("glEnable", (BAD,), None),
    ("glDisable", (BAD,), None),
    ("glEnable", (0x4008,), None),                         # GL_LIGHT0 + 8: Mesa has 8 lights
    ("glIsEnabled", (BAD,), None),
    ("glShadeModel", (BAD,), "GL_SHADE_MODEL"),
    ("glShadeModel", (0x1B01,), "GL_SHADE_MODEL"),        # GL_LINE
    ("glPolygonMode", (BAD, 0x1B01), "GL_POLYGON_MODE"),
    ("glPolygonMode", (0x0408, BAD), "GL_POLYGON_MODE"),
    ("glPolygonMode", (0x0406, 0x1B01), "GL_POLYGON_MODE"),  # GL_LEFT is no face
    ("glCullFace", (0x0406,), "GL_CULL_FACE_MODE"),
    ("glCullFace", (BAD,), "GL_CULL_FACE_MODE"),
    ("glFrontFace", (BAD,), "GL_FRONT_FACE"),
    ("glDepthFunc", (0x0208,), "GL_DEPTH_FUNC"),
    ("glDepthFunc", (0,), "GL_DEPTH_FUNC"),
    ("glHint", (BAD, 0x1102), None),
    ("glHint", (0x0C50, BAD), None),
    ("glGetString", (BAD,), None),
    ("glGetFloatv", (0x0004,), None),                      # GL_TRIANGLES is no state
    ("glGetIntegerv", (0x1B01,), None),
    ("glFrustum", (-1, 1, -1, 1, 0, 10), "GL_MODELVIEW_MATRIX"),
    ("glFrustum", (-1, 1, -1, 1, -1, 10), "GL_MODELVIEW_MATRIX"),
    ("glFrustum", (-1, 1, -1, 1, 1, 0), "GL_MODELVIEW_MATRIX"),
    ("glFrustum", (-1, 1, -1, 1, 1, -5), "GL_MODELVIEW_MATRIX"),
    ("glFrustum", (-1, 1, -1, 1, 2, 2), "GL_MODELVIEW_MATRIX"),
    ("glFrustum", (1, 1, -1, 1, 1, 10), "GL_MODELVIEW_MATRIX"),
    ("glFrustum", (-1, 1, 3, 3, 1, 10), "GL_MODELVIEW_MATRIX"),
    ("glFrustum", (-1, 1, -1, 1, 1e-50, 10), "GL_MODELVIEW_MATRIX"),      # 0 as a float
    ("glFrustum", (-1, 1, -1, 1, 1, 1 + 1e-12), "GL_MODELVIEW_MATRIX"),   # equal as floats
    ("glFrustum", (1, 1 + 1e-12, -1, 1, 1, 10), "GL_MODELVIEW_MATRIX"),
    ("glOrtho", (2, 2, -1, 1, -1, 1), "GL_MODELVIEW_MATRIX"),
    ("glOrtho", (-1, 1, 0.5, 0.5, -1, 1), "GL_MODELVIEW_MATRIX"),
    ("glOrtho", (-1, 1, -1, 1, 3, 3), "GL_MODELVIEW_MATRIX"),
    ("glOrtho", (-1, 1, -1, 1, 1, 1 + 1e-12), "GL_MODELVIEW_MATRIX"),
    ("glViewport", (0, 0, -1, 10), "GL_VIEWPORT"),
    ("glViewport", (0, 0, 10, -1), "GL_VIEWPORT"),
    ("glScissor", (0, 0, -5, 10), "GL_SCISSOR_BOX"),
    ("glLineWidth", (0,), "GL_LINE_WIDTH"),
    ("glLineWidth", (-1,), "GL_LINE_WIDTH"),
    ("glPointSize", (0,), "GL_POINT_SIZE"),
    ("glPointSize", (-2.5,), "GL_POINT_SIZE"),
    ("glClear", (0x0001,), None),
    ("glClear", (0xFFFFFFFF,), None),
]


def bad_call_scene(gl, name, args, readback):
    clear(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.1, 0.2, 0.3)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glLineWidth(3)
    gl.glPointSize(2)
    gl.glViewport(4, 5, 100, 110)
    gl.glScissor(1, 2, 30, 40)
    if readback:
        gl.glGetFloatv(getattr(gl, readback))
    getattr(gl, name)(*args)
    gl.glGetError()
    if readback:
        gl.glGetFloatv(getattr(gl, readback))
        gl.glGetIntegerv(getattr(gl, readback))
    triangle(gl)


@pytest.mark.parametrize("name,args,readback", BAD_CALLS,
                         ids=[f"{n}{a}" for n, a, _ in BAD_CALLS])
def test_bad_arguments(reference, name, args, readback):
    compare(reference, bad_call_scene, name=name, args=args, readback=readback)


def accepted_scene(gl):
    """What Mesa accepts though it looks bad: NaN sizes (its test is `<= 0`), a
    viewport beyond GL_MAX_VIEWPORT_DIMS (clamped), negative x and y, GL_FRONT for a
    polygon mode, a GLboolean depth mask of 5, clear colours outside [0, 1] or NaN."""
    clear(gl)
    gl.glLineWidth(float("nan"))
    gl.glGetFloatv(gl.GL_LINE_WIDTH)
    gl.glPointSize(float("inf"))
    gl.glGetFloatv(gl.GL_POINT_SIZE)
    gl.glPointSize(1e10)
    gl.glGetIntegerv(gl.GL_POINT_SIZE)
    gl.glViewport(-100000, 100000, 20000, 20000)
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glViewport(-7, -9, 140, 130)
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glScissor(-100000, 100000, 20000, 20000)
    gl.glGetIntegerv(gl.GL_SCISSOR_BOX)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glDepthMask(5)
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
    gl.glColorMask(2, 0, 0, 7)
    gl.glGetBooleanv(gl.GL_COLOR_WRITEMASK)
    gl.glClearColor(float("nan"), 2, -1, 0.5)
    gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    gl.glClearDepth(float("nan"))
    gl.glGetFloatv(gl.GL_DEPTH_CLEAR_VALUE)
    gl.glClearDepth(7)
    gl.glGetDoublev(gl.GL_DEPTH_CLEAR_VALUE)
    gl.glRotatef(0, 0, 0, 0)
    gl.glMultMatrixf([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_NICEST)
    gl.glHint(gl.GL_POINT_SMOOTH_HINT, gl.GL_DONT_CARE)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glGetError()


def test_accepted_values(reference):
    compare(reference, accepted_scene)


# ---- between glBegin and glEnd ------------------------------------------------------

# Every call here is refused between glBegin and glEnd with GL_INVALID_OPERATION,
# whatever its arguments (Mesa's begin/end dispatch does not look at them).
INSIDE = [
    ("glMatrixMode", ("GL_PROJECTION",)), ("glMatrixMode", (BAD,)), ("glLoadIdentity", ()),
    ("glPushMatrix", ()), ("glPopMatrix", ()), ("glTranslatef", (1, 2, 3)),
    ("glTranslated", (1, 2, 3)), ("glRotatef", (30, 0, 0, 1)), ("glRotated", (0, 1, 0, 0)),
    ("glRotatef", (30, 0, 0, 0)), ("glScalef", (2, 2, 2)), ("glScaled", (1, 1, 1)),
    ("glLoadMatrixf", ([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1],)),
    ("glMultMatrixd", ([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],)),
    ("glFrustum", (-1, 1, -1, 1, 1, 10)), ("glFrustum", (0, 0, 0, 0, 0, 0)),
    ("glOrtho", (-1, 1, -1, 1, -1, 1)), ("glEnable", ("GL_DEPTH_TEST",)), ("glEnable", (BAD,)),
    ("glDisable", ("GL_CULL_FACE",)), ("glShadeModel", ("GL_FLAT",)), ("glShadeModel", (BAD,)),
    ("glPointSize", (4,)), ("glPointSize", (0,)), ("glLineWidth", (3,)), ("glLineWidth", (-1,)),
    ("glPolygonMode", ("GL_FRONT_AND_BACK", "GL_LINE")), ("glCullFace", ("GL_FRONT",)),
    ("glFrontFace", ("GL_CW",)), ("glDepthFunc", ("GL_ALWAYS",)), ("glDepthMask", (0,)),
    ("glColorMask", (0, 1, 0, 1)), ("glClearColor", (1, 0, 0, 1)), ("glClearDepth", (0.5,)),
    ("glViewport", (0, 0, 10, 10)), ("glViewport", (0, 0, -1, -1)), ("glScissor", (0, 0, 5, 5)),
    ("glClear", ("GL_COLOR_BUFFER_BIT",)), ("glClear", (0xFFFFFFFF,)), ("glFlush", ()),
    ("glFinish", ()), ("glHint", ("GL_PERSPECTIVE_CORRECTION_HINT", "GL_NICEST")),
    ("glBegin", ("GL_POINTS",)), ("glBegin", (77,)), ("glGetError", ()),
    ("glGetFloatv", ("GL_MODELVIEW_MATRIX",)), ("glGetIntegerv", ("GL_VIEWPORT",)),
    ("glGetBooleanv", ("GL_DEPTH_TEST",)), ("glGetDoublev", ("GL_CURRENT_COLOR",)),
    ("glIsEnabled", ("GL_DEPTH_TEST",)), ("glIsEnabled", (BAD,)), ("glGetString", ("GL_VENDOR",)),
    ("gluPerspective", (45, 1, 1, 10)), ("gluLookAt", (0, 0, 1, 0, 0, 0, 0, 1, 0)),
    ("gluOrtho2D", (0, 1, 0, 1)),
]


def _arg(gl, a):
    return getattr(gl, a) if isinstance(a, str) else a


def inside_scene(gl, name, args):
    """The call between glBegin and glEnd: refused (PyOpenGL raises at glEnd), its
    result is PyOpenGL's zeroed buffer, nothing changes, the primitive still draws."""
    clear(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.2, 0.9, 0.4)
    gl.glVertex2f(-0.7, -0.6)
    result = getattr(gl, name)(*(_arg(gl, a) for a in args))
    if name.startswith("glGet") and name != "glGetString":
        gl.log.append(("result", (type(result).__name__, np.shape(result), np.asarray(result).tolist())))
    else:
        gl.log.append(("result", result))
    gl.glVertex2f(0.8, -0.5)
    gl.glVertex2f(0.1, 0.7)
    gl.glEnd()
    gl.glGetError()
    for p in ("GL_MATRIX_MODE", "GL_MODELVIEW_MATRIX", "GL_SHADE_MODEL", "GL_VIEWPORT",
              "GL_DEPTH_TEST", "GL_POINT_SIZE", "GL_LINE_WIDTH", "GL_POLYGON_MODE",
              "GL_COLOR_WRITEMASK", "GL_COLOR_CLEAR_VALUE", "GL_CURRENT_COLOR"):
        gl.glGetFloatv(getattr(gl, p))
    triangle(gl, (0.5, 0.5, 1))


@pytest.mark.parametrize("name,args", INSIDE, ids=[f"{n}{a}" for n, a in INSIDE])
def test_refused_between_begin_end(reference, name, args):
    compare(reference, inside_scene, name=name, args=args)


def inside_readpixels_scene(gl, fmt, type_):
    clear(gl)
    gl.glBegin(gl.GL_POINTS)
    px = gl.glReadPixels(0, 0, 3, 2, getattr(gl, fmt), getattr(gl, type_))
    gl.glEnd()
    gl.log.append(("pixels", (type(px).__name__, np.shape(px), bytes(np.asarray(px).tobytes()))))
    gl.glGetError()


@pytest.mark.parametrize("type_", ["GL_UNSIGNED_BYTE", "GL_FLOAT"])
@pytest.mark.parametrize("fmt", ["GL_RGB", "GL_RGBA", "GL_RED"])
def test_readpixels_between_begin_end(reference, fmt, type_):
    compare(reference, inside_readpixels_scene, fmt=fmt, type_=type_)


def vertex_calls_inside_scene(gl):
    """The vertex attribute calls are what is allowed between glBegin and glEnd."""
    clear(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1, 0.5, 0.25, 1)
    gl.glNormal3f(0, 1, 0)
    gl.glTexCoord2f(0.5, 0.5)
    gl.glVertex3f(-0.5, -0.5, 0)
    gl.glColor3ub(20, 200, 100)
    gl.glNormal3d(1, 0, 0)
    gl.glTexCoord4f(1, 2, 3, 4)
    gl.glVertex2d(0.5, -0.5)
    gl.glColor3fv((0.1, 0.2, 0.9))
    gl.glVertex4f(0, 0.5, 0, 1)
    gl.glEnd()
    gl.glGetError()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)


def test_vertex_calls_allowed_inside(reference):
    compare(reference, vertex_calls_inside_scene)


def begin_end_misuse_scene(gl):
    """glEnd without glBegin, glBegin with a bad mode (PyOpenGL stops checking at any
    glBegin, so what follows is not raised until glEnd, which raises the first error:
    GL keeps the first code until glGetError), glBegin inside glBegin."""
    clear(gl)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(15)
    gl.glMatrixMode(BAD)            # Mesa is not between glBegin and glEnd: INVALID_ENUM, kept behind the first
    gl.glLineWidth(0)
    gl.glTranslatef(0.25, 0, 0)     # this one is done
    gl.glEnd()
    gl.glGetError()
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1, 0, 0)
    for v in [(-0.7, -0.6), (0.8, -0.5), (0.1, 0.7)]:
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_QUADS)         # an empty block is fine
    gl.glEnd()
    gl.glGetError()


def test_begin_end_misuse(reference):
    compare(reference, begin_end_misuse_scene)


def adjacency_scene(gl, mode, shade="GL_SMOOTH", polygon="GL_FILL"):
    clear(gl)
    gl.glShadeModel(getattr(gl, shade))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon))
    gl.glBegin(mode)
    for i in range(12):
        gl.glColor3f(i / 12, 1 - i / 12, 0.5)
        gl.glVertex2f(0.8 * np.cos(i * 0.5), 0.8 * np.sin(i * 0.65))
    gl.glEnd()
    gl.glGetError()


@pytest.mark.parametrize("shade,polygon", [("GL_SMOOTH", "GL_FILL"), ("GL_FLAT", "GL_FILL"),
                                           ("GL_FLAT", "GL_LINE")])
@pytest.mark.parametrize("mode", [10, 11, 12, 13, 14])
def test_adjacency_modes(reference, mode, shade, polygon):
    """Mesa's compatibility profile takes GL 3.2's adjacency modes (10-13) in glBegin and
    draws their base primitives (flat: each one's last vertex); GL_PATCHES (14) gives
    INVALID_OPERATION."""
    compare(reference, adjacency_scene, mode=mode, shade=shade, polygon=polygon)


def glu_error_scene(gl):
    """libGLU's GL calls are not checked by PyOpenGL: their error stays recorded and
    the next checked GL call raises it."""
    clear(gl)
    gl.gluOrtho2D(1, 1, 0, 1)
    gl.glGetError()
    gl.gluOrtho2D(1, 1, 0, 1)
    gl.glLoadIdentity()             # raises the recorded INVALID_VALUE (and is done)
    gl.glGetError()
    gl.gluPerspective(45, 1, -1, 10)     # glMultMatrixd of a finite matrix: no error
    gl.glGetError()
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)


def test_glu_errors_raise_later(reference):
    compare(reference, glu_error_scene)


# ---- stacks ------------------------------------------------------------------------

def stack_scene(gl, mode, depth_pname):
    """Fill a stack to its depth, push once more (overflow: nothing changes), pop to the
    bottom, pop once more (underflow: the matrix stays)."""
    clear(gl)
    gl.glMatrixMode(getattr(gl, mode))
    gl.glGetIntegerv(getattr(gl, depth_pname.replace("GL_", "GL_MAX_")))
    gl.glLoadIdentity()
    for i in range(40):
        gl.glPushMatrix()
        gl.glTranslatef(0.01, 0, 0)
        if i % 8 == 0 or i > 28:
            gl.glGetIntegerv(getattr(gl, depth_pname))
    gl.glGetFloatv(getattr(gl, mode + "_MATRIX"))
    for i in range(45):
        gl.glPopMatrix()
        if i % 8 == 0 or i > 28:
            gl.glGetIntegerv(getattr(gl, depth_pname))
            gl.glGetFloatv(getattr(gl, mode + "_MATRIX"))
    gl.glGetError()


@pytest.mark.parametrize("mode,depth", [("GL_MODELVIEW", "GL_MODELVIEW_STACK_DEPTH"),
                                        ("GL_PROJECTION", "GL_PROJECTION_STACK_DEPTH"),
                                        ("GL_TEXTURE", "GL_TEXTURE_STACK_DEPTH")])
def test_stack_overflow_underflow(reference, mode, depth):
    compare(reference, stack_scene, mode=mode, depth_pname=depth)


# ---- glGetError --------------------------------------------------------------------

def get_error_scene(gl):
    clear(gl)
    for _ in range(3):
        gl.glGetError()             # nothing recorded: 0, again and again
    gl.glBegin(gl.GL_POINTS)
    gl.glGetError()                 # 0, and records INVALID_OPERATION
    gl.glGetError()
    gl.glEnd()                      # raises it
    gl.glGetError()
    gl.glPopMatrix()                # underflow, raised and so consumed
    gl.glGetError()


def test_get_error_returns_and_clears(reference):
    compare(reference, get_error_scene)


# ---- GLError and ERROR_CHECKING, on fixedgl itself ----------------------------------

@pytest.fixture
def checking():
    saved = fixedgl.ERROR_CHECKING
    yield
    fixedgl.ERROR_CHECKING = saved


def test_glerror_raised_with_code_and_name(checking):
    def scene(gl):
        from fixedgl import GL
        fixedgl.ERROR_CHECKING = True
        for fn, args, code in [(GL.glMatrixMode, (BAD,), GL.GL_INVALID_ENUM),
                               (GL.glFrustum, (-1, 1, -1, 1, 0, 1), GL.GL_INVALID_VALUE),
                               (GL.glPopMatrix, (), GL.GL_STACK_UNDERFLOW),
                               (GL.glEnd, (), GL.GL_INVALID_OPERATION),
                               (GL.glGetFloatv, (GL.GL_TRIANGLES,), GL.GL_INVALID_ENUM),
                               (GL.glEnable, (BAD,), GL.GL_INVALID_ENUM)]:
            with pytest.raises(fixedgl.GLError) as e:
                fn(*args)
            assert e.value.err == code
            assert e.value.baseOperation.__name__ == fn.__name__
            assert GL.glGetError() == GL.GL_NO_ERROR     # the raise consumed it
        assert isinstance(fixedgl.GLError(GL.GL_INVALID_ENUM), fixedgl.Error)
        # between glBegin and glEnd the raise waits for glEnd
        GL.glBegin(GL.GL_POINTS)
        GL.glLoadIdentity()
        GL.glVertex2f(0, 0)
        with pytest.raises(fixedgl.GLError) as e:
            GL.glEnd()
        assert e.value.err == GL.GL_INVALID_OPERATION and e.value.baseOperation.__name__ == "glEnd"
    run_fixedgl(scene)


def test_unchecked_only_glgeterror_reports(checking):
    def scene(gl):
        from fixedgl import GL
        fixedgl.ERROR_CHECKING = False
        GL.glMatrixMode(BAD)
        GL.glLineWidth(0)           # a second error: the first code is kept
        GL.glEnd()
        assert GL.glGetFloatv(GL.GL_TRIANGLES) is None
        assert GL.glGetError() == GL.GL_INVALID_ENUM
        assert GL.glGetError() == GL.GL_NO_ERROR
        GL.glPopMatrix()
        # turned back on, the recorded code is raised by the next checked call (as PyOpenGL)
        fixedgl.ERROR_CHECKING = True
        with pytest.raises(fixedgl.GLError) as e:
            GL.glLoadIdentity()
        assert e.value.err == GL.GL_STACK_UNDERFLOW
        assert e.value.baseOperation.__name__ == "glLoadIdentity"
        assert GL.glGetError() == GL.GL_NO_ERROR
    run_fixedgl(scene)
