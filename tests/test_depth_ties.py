"""Depth ties between lines and polygons in one plane: a GL_LINES grid on y = 0 and a
planar shadow projected onto y = 0 (glMultMatrixf of the shadow matrix), drawn with
GL_LESS or GL_LEQUAL in either order. Where the shadow's interpolated depth is below the
line's, Mesa draws the shadow over the grid; fixedgl must pick the same pixels."""
import math

import pytest

from tests.harness import compare, perspective_view
from tests.test_lighting import shadow_matrix


def grid_and_shadow(gl, eye=(4.0, 5.0, 8.0), extent=5, func="GL_LESS", shadow_first=False,
                    light=(2.0, 6.0, 1.0, 1.0), teapot=False, lit=False):
    perspective_view(gl, eye, 50.0, 50.0, (0.2, 0.3, 0.4))
    gl.glDepthFunc(getattr(gl, func))

    def grid():
        if lit:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glNormal3f(0.0, 1.0, 0.0)
        gl.glBegin(gl.GL_LINES)
        e = float(extent)
        for i in range(-extent, extent + 1):
            gl.glVertex3f(float(i), 0.0, -e)
            gl.glVertex3f(float(i), 0.0, e)
            gl.glVertex3f(-e, 0.0, float(i))
            gl.glVertex3f(e, 0.0, float(i))
        gl.glEnd()
        gl.glDisable(gl.GL_LIGHTING)

    def shadow():
        gl.glPushMatrix()
        gl.glMultMatrixf(shadow_matrix(light, (0.0, 1.0, 0.0, 0.0)))
        gl.glColor3f(0.05, 0.05, 0.05)
        if teapot:
            gl.glTranslatef(0.0, 1.5, 0.0)
            gl.glutSolidTeapot(1.0)
        else:
            gl.glBegin(gl.GL_QUADS)
            for v in [(-1.0, 1.0, -1.0), (1.0, 1.0, -1.0), (1.0, 2.0, 1.0), (-1.0, 2.0, 1.0)]:
                gl.glVertex3f(*v)
            gl.glEnd()
        gl.glPopMatrix()

    for part in ((shadow, grid) if shadow_first else (grid, shadow)):
        part()


@pytest.mark.parametrize("shadow_first", [False, True], ids=["grid-first", "shadow-first"])
@pytest.mark.parametrize("func", ["GL_LESS", "GL_LEQUAL"])
@pytest.mark.parametrize("light", [(2.0, 6.0, 1.0, 1.0), (1.0, 3.0, 0.5, 0.0)], ids=["point", "directional"])
def test_grid_and_shadow_quad(reference, func, shadow_first, light):
    compare(reference, grid_and_shadow, func=func, shadow_first=shadow_first, light=light)


def test_wide_grid_through_the_near_plane(reference):
    compare(reference, grid_and_shadow, eye=(1.0, 2.0, 3.0), extent=20)


@pytest.mark.parametrize("angle", [0.3, 2.0, 4.0])
def test_grid_and_teapot_shadow(glut_reference, angle):
    """The course's planar shadow of a teapot over a grid, seen from around it."""
    compare(glut_reference, grid_and_shadow, size=(300, 300), teapot=True,
            eye=(6.0 * math.cos(angle), 4.0, 6.0 * math.sin(angle)), lit=angle > 1.0)
