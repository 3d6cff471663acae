"""Poisoned values drawn as Mesa draws them (differential tests)."""
import math

import pytest

from tests.harness import compare, perspective_view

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


def polygon_mode_scene(gl, bad, which=0, mode="GL_LINE", prim="GL_TRIANGLES", lit=False):
    """GL_LINE / GL_POINT polygons with vertex `which` at x = `bad` (NaN, infinite, huge
    or just outside the view volume): Mesa clips the triangle before its unfilled stage,
    so its edges are cut where they leave, a point marks where an edge comes back in,
    and a triangle with a NaN or infinite plane distance is dropped whole."""
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
    gl.glPointSize(3.0)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    pts = [(-0.9, -0.9), (0.7, -0.8), (0.6, 0.7), (-0.8, 0.6)]
    if prim == "GL_TRIANGLES":
        pts = pts[:3] + [(0.1, 0.1), (0.9, 0.2), (0.5, 0.9)]
    gl.glBegin(getattr(gl, prim))
    gl.glNormal3f(0.0, 0.0, 1.0)
    for i, (x, y) in enumerate(pts):
        gl.glColor3f(0.2 + 0.1 * i, 0.8 - 0.1 * i, 0.5)
        gl.glVertex2f(bad if i == which else x, y)
    gl.glEnd()


@pytest.mark.parametrize("prim", ["GL_TRIANGLES", "GL_QUADS"])
@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
@pytest.mark.parametrize("which", [0, 2])
@pytest.mark.parametrize("bad", [NAN, INF, -1e8, 3e7, 3.0], ids=["nan", "inf", "-1e8", "3e7", "3"])
def test_polygon_mode_vertex_outside(reference, bad, which, mode, prim):
    compare(reference, polygon_mode_scene, bad=bad, which=which, mode=mode, prim=prim)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
@pytest.mark.parametrize("bad", [NAN, -1e8, 3.0], ids=["nan", "-1e8", "3"])
def test_lit_polygon_mode_vertex_outside(reference, bad, mode):
    """Lit: clip.py interpolates the colours the vertex stage lit (transform feedback)."""
    compare(reference, polygon_mode_scene, bad=bad, which=1, mode=mode, lit=True)


def two_sided_scene(gl, mode, color_material):
    """Two-sided lighting, a front and a back triangle, each crossing the view volume."""
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
    gl.glPointSize(3.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.9, 0.3, 1.0))
    if color_material:
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.3, 1.0)
    for i, (x, y) in enumerate([(-0.9, -0.9), (3.0, -0.8), (0.6, 0.7), (0.1, 0.1), (0.5, 0.9), (-3.0, 0.2)]):
        gl.glColor3f(0.2 + 0.1 * i, 0.8 - 0.1 * i, 0.5)
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("color_material", [False, True], ids=["material", "colour-material"])
@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_two_sided_polygon_mode_clipped(reference, mode, color_material):
    compare(reference, two_sided_scene, mode=mode, color_material=color_material)


def sphere_points_scene(gl):
    """glutSolidSphere (a mesh of the current colour) in GL_POINT mode, half out of view."""
    perspective_view(gl, (-0.4, 0.3, 2.2), 60.0, 20.0, (0.1, 0.1, 0.1))
    gl.glTranslatef(-1.2, 0.0, 0.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(2.0)
    gl.glColor3f(0.8, 0.5, 0.2)
    gl.glutSolidSphere(1.0, 16, 12)


def test_lit_sphere_points_half_out_of_view(glut_reference):
    compare(glut_reference, sphere_points_scene)


def wire_floor(gl, mode="GL_LINE", lit=False, flat=False):
    """A floor of GL_QUADS in GL_LINE / GL_POINT mode, seen from just above it: the
    quads cross the near, left and bottom planes."""
    perspective_view(gl, (-2.7, -0.3, 4.0), 70.0, 50.0, (0.1, 0.1, 0.1))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
    gl.glPointSize(2.0)
    gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
    for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0) if lit else ():
        gl.glEnable(cap)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 1.0, 0.5, 0.0))
    gl.glBegin(gl.GL_QUADS)
    for i in range(-4, 4):
        for j in range(-4, 4):
            gl.glColor3f(0.5 + 0.06 * i, 0.5 + 0.06 * j, 0.8)
            gl.glNormal3f(0.0, 1.0, 0.0)
            for dx, dz in ((0, 0), (0, 1), (1, 1), (1, 0)):     # the floor 1.2 below the eye
                gl.glVertex3f(float(i + dx) - 3.0, -1.5, float(j + dz) + 4.0)
    gl.glEnd()


@pytest.mark.parametrize("flat", [False, True], ids=["smooth", "flat"])
@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_wire_floor_through_the_near_plane(reference, mode, flat):
    compare(reference, wire_floor, mode=mode, flat=flat)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_lit_wire_floor(reference, mode):
    compare(reference, wire_floor, mode=mode, lit=True)


def infinite_normal_scene(gl, scaled_first):
    """glNormal3f(0, 0, inf), GL_NORMALIZE off, a directional light on the normal's axis.
    Mesa lights in object space while it has only seen length-preserving modelviews
    with lighting on (full diffuse); once a scaling one was drawn, in eye space, where
    the normal matrix makes the normal NaN (ambient only), as fixedgl always does."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    for scale in ([2.0, 1.0] if scaled_first else [1.0]):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glLoadIdentity()
        if scale != 1.0:
            gl.glScalef(scale, scale, scale)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(0.0, 0.0, INF)
        gl.glVertex2f(-0.5, -0.5)
        gl.glVertex2f(0.5, -0.5)
        gl.glVertex2f(0.0, 0.5)
        gl.glEnd()


def test_infinite_normal_after_a_scaling_modelview(reference):
    compare(reference, infinite_normal_scene, scaled_first=True)


@pytest.mark.xfail(strict=True, reason="Mesa's lighting space (_NeedEyeCoords) depends on the modelviews drawn "
                   "before: object space, where an infinite normal meets the light unchanged, until a "
                   "non-length-preserving modelview is drawn lit; fixedgl lights in eye space (README: Bad input)")
def test_infinite_normal_in_a_fresh_context(reference):
    compare(reference, infinite_normal_scene, scaled_first=False)
