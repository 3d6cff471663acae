"""Poisoned values drawn as Mesa draws them (differential tests)."""
import math

import pytest

from tests.harness import compare

NAN, INF = math.nan, math.inf


def colour_scene(gl, colour, smooth=True, lit=False):
    """A triangle whose first vertex has the given colour, beside a plain one."""
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glShadeModel(gl.GL_SMOOTH if smooth else gl.GL_FLAT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(*colour)
    gl.glVertex2f(-0.9, -0.9)
    gl.glColor4f(0.2, 0.6, 0.4, 1.0)
    gl.glVertex2f(0.0, -0.9)
    gl.glColor4f(*colour)             # the provoking vertex of flat shading
    gl.glVertex2f(-0.45, 0.0)
    gl.glColor4f(0.3, 0.5, 0.7, 1.0)
    gl.glVertex2f(0.1, 0.1)
    gl.glVertex2f(0.9, 0.1)
    gl.glVertex2f(0.5, 0.9)
    gl.glEnd()


COLOURS = [(NAN, 0.5, 0.5, 1.0), (0.5, NAN, 0.5, 1.0), (0.5, 0.5, 0.5, NAN), (INF, 0.5, -INF, 1.0)]


@pytest.mark.parametrize("smooth", [True, False], ids=["smooth", "flat"])
@pytest.mark.parametrize("colour", COLOURS, ids=["nan-red", "nan-green", "nan-alpha", "inf"])
def test_non_finite_colour(reference, colour, smooth):
    """Mesa clamps the vertex colour so that a NaN channel becomes 1.0 (its saturate keeps
    the bound when the value is NaN) and then interpolates it; GLSL's clamp on llvmpipe
    gives 0, so fixedgl's vertex stage maps NaN to 1 (no finite value changes)."""
    compare(reference, colour_scene, colour=colour, smooth=smooth)


def quad_scene(gl, bad, smooth=True, which=0):
    """Two GL_QUADS; vertex `which` of the first is `bad`."""
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glShadeModel(gl.GL_SMOOTH if smooth else gl.GL_FLAT)
    gl.glBegin(gl.GL_QUADS)
    for i, (x, y) in enumerate([(-0.9, -0.9), (-0.1, -0.9), (-0.1, -0.1), (-0.9, -0.1)]):
        gl.glColor3f(0.2 + 0.2 * i, 0.8 - 0.2 * i, 0.5)
        gl.glVertex2f(bad if i == which else x, y)
    gl.glColor3f(0.9, 0.9, 0.2)
    for x, y in [(0.1, 0.1), (0.9, 0.1), (0.9, 0.9), (0.1, 0.9)]:
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("smooth", [True, False], ids=["smooth", "flat"])
@pytest.mark.parametrize("which", range(4))
@pytest.mark.parametrize("bad", [NAN, INF], ids=["nan", "inf"])
def test_non_finite_vertex_in_quads(reference, bad, which, smooth):
    """Mesa splits the quad in two triangles and drops only those with the bad vertex."""
    compare(reference, quad_scene, bad=bad, which=which, smooth=smooth)


def nan_matrix_scene(gl, call, args):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.1, 0.2, 0.3)
    getattr(gl, call)(*args)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
    gl.glMultMatrixf([1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0.5, 0.5, 0, 1.0])
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)


NAN_CALLS = [("glOrtho", (NAN, 1, -1, 1, -1, 1)), ("glOrtho", (-1, 1, -1, 1, NAN, 1)),
             ("glFrustum", (NAN, 1, -1, 1, 1, 10)), ("gluLookAt", (NAN, 0, 5, 0, 0, 0, 0, 1, 0)),
             ("gluLookAt", (0, 0, 5, 0, 0, 0, 0, NAN, 0)), ("glTranslatef", (NAN, 0, 0)),
             ("glRotatef", (NAN, 0, 0, 1)), ("glRotatef", (30, NAN, 0, 1)), ("glScalef", (INF, 1, 1)),
             ("gluPerspective", (NAN, 1, 1, 10)), ("gluOrtho2D", (NAN, 1, -1, 1))]


@pytest.mark.parametrize("call,args", NAN_CALLS, ids=[f"{c}-{i}" for i, (c, _) in enumerate(NAN_CALLS)])
def test_nan_matrices_read_back_as_mesa(reference, call, args):
    compare(reference, nan_matrix_scene, call=call, args=args)
