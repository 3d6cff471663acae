"""A frame per swap, headless: an idle-driven PyOpenGL-style demo (it draws and swaps
in its idle callback, animated by GLUT_ELAPSED_TIME) writes FIXEDGL_FRAMES=N frames, each
equal to Mesa's rendering of the same state."""
import numpy as np
import pytest

import fixedgl as F
from fixedgl import freeglut
from tests.harness import assert_images_match

SIZE = 64


def spin_scene(gl, angle):
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.5, 1.5, -1.5, 1.5, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(angle, 0, 0, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-1.0, -0.8)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(1.0, -0.6)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(0.0, 1.1)
    gl.glEnd()


class IdleDemo:
    """Draws and swaps only from the idle callback, as many PyOpenGL demos do."""

    def __init__(self, swap=True):
        self.angles = []
        self.swap = swap

    def draw(self):
        angle = F.glutGet(F.GLUT_ELAPSED_TIME) * 0.09      # 90 degrees a second
        self.angles.append(angle)
        spin_scene(F, angle)
        if self.swap:
            F.glutSwapBuffers()
        else:
            F.glFlush()

    def main(self):
        F.glutInit()
        F.glutInitDisplayMode((F.GLUT_DOUBLE if self.swap else F.GLUT_SINGLE) | F.GLUT_RGB | F.GLUT_DEPTH)
        F.glutInitWindowSize(SIZE, SIZE)
        F.glutCreateWindow(b"idle demo")
        F.glutDisplayFunc(lambda: None)                      # draws nothing: the idle function does
        F.glutIdleFunc(self.draw)
        F.glutMainLoop()
        return self


@pytest.fixture(autouse=True)
def fresh():
    freeglut.reset()
    yield
    freeglut.reset()


@pytest.mark.parametrize("swap", [True, False], ids=["glutSwapBuffers", "single-buffered glFlush"])
def test_idle_driven_demo_writes_n_frames_as_mesa(reference, swap):
    n = 6
    freeglut.configure(headless=True, frames=n)
    images = freeglut.record()
    demo = IdleDemo(swap).main()
    assert len(images) == n
    # frame 0 is the (empty) display's; then one per idle swap, 16 ms of virtual time apart
    assert demo.angles == pytest.approx([i * 16 * 0.09 for i in range(n - 1)])
    assert len({img.tobytes() for img in images[1:]}) == n - 1    # the animation moves
    for img, angle in zip(images[1:], demo.angles):
        ref, _ = reference.run(spin_scene, (SIZE, SIZE), angle=angle)
        assert_images_match(img[::-1], ref)


def test_swaps_outside_the_loop_and_a_display_keep_one_frame_each():
    """A display callback is one frame however often it swaps (programs that draw in
    display keep their frames); a keyboard callback's swap is a frame of its own, and the
    clock moves one frame interval (60 Hz) when nothing else moves it."""
    times = []

    def display():
        spin_scene(F, 0.0)
        F.glutSwapBuffers()
        F.glutSwapBuffers()

    def keyboard(key, x, y):
        times.append(F.glutGet(F.GLUT_ELAPSED_TIME))
        spin_scene(F, 45.0)
        F.glutSwapBuffers()

    freeglut.configure(headless=True, frames=4)
    freeglut.script("1:key:a; 2:key:b; 3:key:c")
    images = freeglut.record()
    F.glutInit()
    F.glutInitDisplayMode(F.GLUT_DOUBLE | F.GLUT_RGB)
    F.glutInitWindowSize(SIZE, SIZE)
    F.glutCreateWindow(b"keys")
    F.glutDisplayFunc(display)
    F.glutKeyboardFunc(keyboard)
    F.glutMainLoop()
    assert len(images) == 4
    assert times == [0, 16, 33]                 # 1000/60 ms a swapped frame, in whole ms
    assert np.array_equal(images[1], images[2]) and not np.array_equal(images[0], images[1])


def test_frame_rate_is_settable():
    freeglut.configure(headless=True, frames=3, fps=10)
    times = []

    def idle_free_keyboard(key, x, y):
        times.append(F.glutGet(F.GLUT_ELAPSED_TIME))
        F.glutSwapBuffers()

    freeglut.script("1:key:a; 2:key:b")
    F.glutInit()
    F.glutInitWindowSize(8, 8)
    F.glutCreateWindow(b"fps")
    F.glutDisplayFunc(lambda: F.glutSwapBuffers())
    F.glutKeyboardFunc(idle_free_keyboard)
    F.glutMainLoop()
    assert times == [0, 100]
