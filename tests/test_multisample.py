"""GLUT_MULTISAMPLE: a multisampled GLUT window, resolved as Mesa resolves freeglut's
multisampled X11 window (real freeglut under Xvfb is the reference), headless and in a
glfw window; GL_MULTISAMPLE off draws single-sampled in it."""
import os
import subprocess
import sys

import numpy as np
import pytest

from tests.harness import assert_images_match

needs_display = pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (Xvfb)")
SIZE = 64

PROGRAM = '''
import sys, numpy as np
backend, out = sys.argv[1], sys.argv[2]
if backend == "fixedgl":
    from fixedgl import *
else:
    from OpenGL.GL import *
    from OpenGL.GLUT import *
glutInit([b"ms"])
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_MULTISAMPLE)
glutInitWindowSize(64, 64)
glutCreateWindow(b"ms")
results = {}
for name, multisample in (("on", True), ("off", False)):
    (glEnable if multisample else glDisable)(GL_MULTISAMPLE)
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(17, 0, 0, 1)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0.5, 0); glVertex3f(-0.9, -0.7, 0.2); glVertex3f(0.8, -0.85, -0.3); glVertex3f(0.1, 0.9, 0.0)
    glColor3f(0, 0.6, 1); glVertex3f(-0.7, 0.6, -0.5); glVertex3f(0.7, 0.3, 0.5); glVertex3f(-0.2, -0.9, 0.1)
    glEnd()
    glFinish()
    px = glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE)
    results[name] = np.frombuffer(px, np.uint8).reshape(64, 64, 4)
info = [int(glGetIntegerv(GL_SAMPLES)), int(glGetIntegerv(GL_SAMPLE_BUFFERS)), glutGet(GLUT_WINDOW_NUM_SAMPLES),
        int(glIsEnabled(GL_MULTISAMPLE))]
np.savez(out, info=np.array(info), **results)
'''


def run(backend, tmp_path, **env):
    path = tmp_path / "ms.py"
    path.write_text(PROGRAM)
    out = tmp_path / f"{backend}.npz"
    r = subprocess.run([sys.executable, str(path), backend, str(out)], capture_output=True, text=True,
                       env={**os.environ, "PYOPENGL_PLATFORM": "glx", **env},
                       cwd=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    assert r.returncode == 0, r.stderr
    return dict(np.load(out))


@needs_display
@pytest.mark.parametrize("headless", ["1", "0"], ids=["headless", "window"])
def test_multisampled_window_matches_freeglut(tmp_path, headless):
    ref = run("mesa", tmp_path)
    ours = run("fixedgl", tmp_path, FIXEDGL_HEADLESS=headless)
    assert ours["info"].tolist() == ref["info"].tolist()
    assert ref["info"][0] > 0
    for k in ("on", "off"):
        assert_images_match(ours[k], ref[k])
    edge = np.abs(ref["on"].astype(int) - ref["off"].astype(int)).max(-1)
    assert (edge > 2).sum() > 20              # the scene shows the multisampling
