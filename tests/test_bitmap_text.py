"""glutBitmapCharacter and glutBitmapString against real freeglut (PyOpenGL under Xvfb):
every bitmap font over a lit scene, with the raster position valid, clipped, and moved
by the text; the raster state afterwards and the pixel-store state freeglut restores."""
import pytest

from tests.harness import compare

FONTS = ("GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10", "GLUT_BITMAP_TIMES_ROMAN_24",
         "GLUT_BITMAP_HELVETICA_10", "GLUT_BITMAP_HELVETICA_12", "GLUT_BITMAP_HELVETICA_18")
SIZE = (200, 160)


def lit_scene(gl):
    gl.glClearColor(0.1, 0.15, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(50, 200 / 160, 1, 50)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(0, 2, 6, 0, 0, 0, 0, 1, 0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [2, 4, 3, 1])
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.8, 0.5, 0.2)
    gl.glNormal3f(0, 1, 0)
    gl.glBegin(gl.GL_QUADS)
    for x, z in [(-3, -3), (-3, 3), (3, 3), (3, -3)]:
        gl.glVertex3f(x, -1, z)
    gl.glEnd()
    gl.glColor3f(0.3, 0.9, 0.6)
    gl.glutSolidSphere(1.0, 24, 16)


def text(gl, font, mode):
    lit_scene(gl)
    f = getattr(gl, font)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)       # freeglut sets its own and restores this
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 3)
    if mode == "lit":           # the raster colour from lighting, z from the scene
        gl.glColor3f(1, 1, 0)
        gl.glRasterPos3f(-1.2, 0.2, 1.2)
        gl.glutBitmapString(f, b"Lit text, 3D\nsecond line")
    elif mode == "overlay":     # the usual 2D overlay: lighting and depth test off
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glPushMatrix()
        gl.glLoadIdentity()
        gl.gluOrtho2D(0, 200, 0, 160)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPushMatrix()
        gl.glLoadIdentity()
        gl.glColor3f(1, 1, 1)
        gl.glRasterPos2i(5, 140)
        for c in b"Score: 42 \xe9\xff~":
            gl.glutBitmapCharacter(f, c)
        gl.glColor4f(1, 0.2, 0.2, 1)
        gl.glRasterPos2f(150.5, 10.25)
        gl.glutBitmapString(f, b"off the edge of the window")
        gl.glRasterPos2i(-5, 80)           # clipped: nothing drawn, nothing moves
        gl.glutBitmapString(f, b"invisible")
        gl.glRasterPos2i(10, 100)
        gl.glutBitmapString(f, b"a\tb\nc d\n\ne")
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glPopMatrix()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPopMatrix()
    else:                       # clipped in 3D: behind the eye
        gl.glColor3f(1, 1, 1)
        gl.glRasterPos3f(0, 2, 8)
        gl.glutBitmapString(f, b"behind")
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR)
    gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID)
    gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)
    gl.glGetIntegerv(gl.GL_UNPACK_ROW_LENGTH)


@pytest.mark.parametrize("mode", ["lit", "overlay", "clipped"])
@pytest.mark.parametrize("font", FONTS)
def test_bitmap_text(glut_reference, font, mode):
    compare(glut_reference, text, size=SIZE, font=font, mode=mode)
