"""Framebuffers larger than GL_MAX_RENDERBUFFER_SIZE (16384 on llvmpipe), against Mesa's
EGL pbuffer of the same size: the viewport clamped to 16384, clears, draws through an
offset viewport, pixel rectangles and reads over the whole width (fixedgl draws them
in tiles of at most 16384)."""
import os
import subprocess
import sys

import numpy as np
import pytest

from tests.harness import assert_images_match, compare, run_fixedgl

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

WIDE = (20000, 100)
TALL = (48, 17000)


def limits(gl):
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glGetIntegerv(gl.GL_SCISSOR_BOX)
    gl.glGetIntegerv(gl.GL_MAX_VIEWPORT_DIMS)
    gl.glViewport(0, 0, 30000, 30000)
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glClearColor(1.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)


def across_the_seam(gl):
    """Depth-tested triangles, wide lines and points through a viewport that straddles
    x = 16384, a scissored clear beyond it."""
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glViewport(10000, -20, 9000, 140)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glVertex3f(-0.9, -0.8, 0.5)
    gl.glVertex3f(0.95, -0.2, -0.5)
    gl.glVertex3f(0.1, 0.9, 0.0)
    gl.glColor3f(0.0, 0.8, 0.4)
    gl.glVertex3f(0.0, -0.9, -0.2)
    gl.glVertex3f(0.9, 0.9, 0.3)
    gl.glVertex3f(0.3, 0.8, -0.9)
    gl.glEnd()
    gl.glLineWidth(5.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex2f(0.3, -0.5)
    gl.glVertex2f(0.6, 0.7)
    gl.glEnd()
    gl.glPointSize(7.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1.0, 0.0, 1.0)
    for x in np.linspace(0.45, 0.55, 7):
        gl.glVertex2f(float(x), 0.1 * float(x))
    gl.glEnd()
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(16300, 10, 3000, 30)
    gl.glClearColor(0.0, 0.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glReadPixels(16380, 50, 8, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)


def pixel_rectangles(gl):
    """glDrawPixels, glBitmap and glCopyPixels beyond 16384 and across it."""
    gl.glClearColor(0.5, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    img = np.zeros((9, 11, 4), np.uint8)
    img[..., 0] = np.arange(11) * 20
    img[..., 1] = np.arange(9)[:, None] * 25
    img[..., 2:] = 255
    gl.glWindowPos2i(18000, 5)
    gl.glDrawPixels(11, 9, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glWindowPos2i(16378, 40)
    gl.glPixelZoom(2.0, 3.0)
    gl.glDrawPixels(11, 9, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glPixelZoom(1.0, 1.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glWindowPos2i(19990, 80)
    gl.glBitmap(16, 2, 0.0, 0.0, 0.0, 0.0, bytes([0xA5, 0x3C, 0, 0] * 2))
    gl.glWindowPos2i(100, 0)
    gl.glCopyPixels(17995, 3, 20, 14, gl.GL_COLOR)
    gl.glWindowPos2i(16370, 60)
    gl.glCopyPixels(16375, 38, 30, 30, gl.GL_COLOR)


def tall(gl):
    """A framebuffer taller than the limit: triangles above it through an offset viewport."""
    gl.glClearColor(0.0, 0.3, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glViewport(-10, 16300, 60, 200)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex2f(-0.8, -0.9)
    gl.glVertex2f(0.9, 0.2)
    gl.glVertex2f(-0.3, 0.95)
    gl.glEnd()
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(bytes((0x55 if i % 8 < 4 else 0xF0) for i in range(128)))
    gl.glRectf(0.2, -0.95, 0.95, 0.95)
    gl.glWindowPos2i(3, 16380)
    gl.glCopyPixels(5, 16370, 20, 20, gl.GL_COLOR)


@pytest.mark.parametrize("scene", [limits, across_the_seam, pixel_rectangles])
def test_wide_framebuffer_as_mesa(reference, scene):
    ours, ref = compare(reference, scene, WIDE)
    assert (ref[:, 16384:] != ref[:, :1]).any() or scene is limits     # something beyond the seam


def test_tall_framebuffer_as_mesa(reference):
    compare(reference, tall, TALL)


def test_wide_clear_reaches_every_column(reference):
    img, _ = run_fixedgl(limits, WIDE)
    assert (img[..., :3] == [255, 0, 0]).all()


WINDOW = '''
import sys, types
import numpy as np
from fixedgl import GL, GLUT, current
from tests.test_big_framebuffer import across_the_seam
GLUT.glutInit()
GLUT.glutInitDisplayMode(GLUT.GLUT_DOUBLE | GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH)
GLUT.glutInitWindowSize(*WIDE)
GLUT.glutCreateWindow("wide")
ctx = current.context()
GL.glViewport(0, 0, *WIDE)
across_the_seam(types.SimpleNamespace(**vars(GL)))
ctx.blit()
np.save(sys.argv[1], np.stack([ctx.screen_image(), ctx.image()]))
print(type(ctx).__name__)
'''.replace("WIDE", repr(WIDE))


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (Xvfb)")
def test_wide_window_as_freeglut(glut_reference, tmp_path):
    """A glfw window of 20000 x 100 under Xvfb shows what Mesa's freeglut window draws."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FIXEDGL_")}
    env.update(PYTHONPATH=ROOT, FIXEDGL_HEADLESS="0")
    out = tmp_path / "shots.npy"
    r = subprocess.run([sys.executable, "-c", WINDOW, str(out)], cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["WindowContext"]
    screen, image = np.load(out)
    ref, _ = glut_reference.run(across_the_seam, WIDE)
    assert (screen == image).all()
    assert_images_match(screen[::-1], ref)


def seam_effects(gl):
    """Smooth and stippled lines, smooth points, polygon stipple, GL_LINE polygons and
    polygon offset through a viewport across x = 16384; depth read across it."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glViewport(16000, 0, 800, 100)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glLineWidth(3.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex2f(-0.9, 0.8)
    gl.glVertex2f(0.9, 0.6)
    gl.glEnd()
    gl.glDisable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glPointSize(6.0)
    gl.glBegin(gl.GL_POINTS)
    for x in (-0.05, -0.02, 0.01, 0.04):
        gl.glVertex2f(x, 0.3)
    gl.glEnd()
    gl.glDisable(gl.GL_POINT_SMOOTH)
    gl.glDisable(gl.GL_BLEND)
    gl.glLineWidth(1.0)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x33F1)
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glVertex2f(-0.8, 0.1)
    gl.glVertex2f(0.8, 0.0)
    gl.glVertex2f(0.7, -0.2)
    gl.glEnd()
    gl.glDisable(gl.GL_LINE_STIPPLE)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(bytes((0x0F if i % 8 < 4 else 0xA5) for i in range(128)))
    gl.glColor3f(1.0, 0.0, 1.0)
    gl.glRectf(-0.3, -0.9, 0.3, -0.3)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
    gl.glPolygonOffset(1.0, 1.0)
    gl.glColor3f(0.5, 1.0, 0.5)
    gl.glRectf(-0.6, -0.8, 0.6, 0.9)
    gl.glReadPixels(16390, 20, 4, 60, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)


def test_effects_across_the_seam(reference):
    ours, ref = compare(reference, seam_effects, WIDE)
    assert (ref[:, 16384:16800] != 0).any() and (ref[:, 16000:16384] != 0).any()


def test_resize_over_and_under_the_limit():
    """reset() to a tiled size, back to a small one and to a tiled one again: each works."""
    from fixedgl import GL, context
    c = context.create_headless(16, 16)
    try:
        for size in [(20000, 10), (16, 16), (10, 17000)]:
            c.reset(*size)
            assert (c.tiles is None) == (max(size) <= 16384)
            GL.glClearColor(0.0, 0.0, 1.0, 1.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            w, h = size
            assert GL.glReadPixels(w - 1, h - 1, 1, 1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE) == b"\x00\x00\xff"
    finally:
        c.release()


def test_batches_in_parts_across_the_seam(reference, monkeypatch):
    """Batches drawn in parts (Renderer._draw_parts) reach every tile too."""
    from fixedgl import batch, renderer
    monkeypatch.setattr(renderer, "REUSE_MAX", 2)
    calls = []
    real = batch.Recorder.parts
    monkeypatch.setattr(batch.Recorder, "parts", lambda *a, **k: calls.append(1) or real(*a, **k))
    ours, ref = compare(reference, across_the_seam, WIDE)
    assert calls and (ref[:, 16384:] != ref[:, :1]).any()
