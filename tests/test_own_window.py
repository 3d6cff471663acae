"""The program's own window (glfw, pygame): fixedgl attaches to the context it made
current and draws into it; compared with the same program on Mesa's legacy GL in the
same kind of window (PyOpenGL, a compatibility context), each in a subprocess."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import fixedgl
from tests.harness import assert_images_match

needs_display = pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (Xvfb)")

SCENE = '''
def frame(width, height, angle):
    glViewport(0, 0, width, height)
    glClearColor(0.1, 0.2, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / height, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    glRotatef(angle, 0, 1, 0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    gluSphere(gluNewQuadric(), 1.0, 24, 16)
    glDisable(GL_LIGHTING)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex3f(-2.0, -1.5, 0.5)
    glColor3f(0, 1, 0); glVertex3f(1.5, -1.2, -0.5)
    glColor3f(0, 0, 1); glVertex3f(0.0, 1.4, 0.0)
    glEnd()
    px = glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE)
    return np.frombuffer(px, np.uint8).reshape(height, width, 4).copy()
'''

HEADER = '''
import sys
import numpy as np
backend, out, core = sys.argv[1], sys.argv[2], sys.argv[3] == "core"
if backend == "fixedgl":
    from fixedgl.GL import *
    from fixedgl.GLU import *
else:
    from OpenGL.GL import *
    from OpenGL.GLU import *
'''

GLFW = HEADER + SCENE + '''
import os
import glfw
glfw.init()
if int(os.environ.get("TEST_SAMPLES", "0")):
    glfw.window_hint(glfw.SAMPLES, int(os.environ["TEST_SAMPLES"]))
if core:
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
window = glfw.create_window(320, 240, "own window", None, None)
glfw.make_context_current(window)
a = frame(320, 240, 30.0)
glfw.swap_buffers(window)
glfw.set_window_size(window, 200, 150)
glfw.poll_events()
width, height = glfw.get_framebuffer_size(window)
b = frame(width, height, 60.0)
glfw.swap_buffers(window)
info = [glGetIntegerv(GL_DEPTH_BITS), glGetIntegerv(GL_STENCIL_BITS), glGetIntegerv(GL_SAMPLES),
        glGetIntegerv(GL_SAMPLE_BUFFERS), glGetError()]
if backend == "fixedgl":
    import fixedgl.current, fixedgl.attached
    assert isinstance(fixedgl.current.context(), fixedgl.attached.AttachedContext)
np.savez(out, a=a, b=b, info=np.array(info))
glfw.terminate()
'''

PYGAME = HEADER + SCENE + '''
import os
os.environ.setdefault("SDL_VIDEODRIVER", "x11")
import pygame
pygame.display.init()
pygame.display.gl_set_attribute(pygame.GL_DEPTH_SIZE, 24)
if core:
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MAJOR_VERSION, 3)
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MINOR_VERSION, 3)
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_PROFILE_MASK, pygame.GL_CONTEXT_PROFILE_CORE)
pygame.display.set_mode((320, 240), pygame.OPENGL | pygame.DOUBLEBUF)
a = frame(320, 240, 30.0)
pygame.display.flip()
np.savez(out, a=a, b=a, info=np.array([glGetIntegerv(GL_DEPTH_BITS), 0, glGetError()]))
pygame.quit()
'''


def run(program, backend, tmp_path, core=False, env=None):
    path = tmp_path / f"prog_{backend}.py"
    path.write_text(textwrap.dedent(program))
    out = tmp_path / f"{backend}.npz"
    r = subprocess.run([sys.executable, str(path), backend, str(out), "core" if core else "compat"],
                       capture_output=True, text=True, timeout=None, env={**os.environ, **(env or {})},
                       cwd=os.path.dirname(os.path.dirname(__file__)))
    assert r.returncode == 0, r.stderr
    return dict(np.load(out))


@needs_display
@pytest.mark.parametrize("core", [False, True], ids=["compat", "core"])
def test_glfw_window_matches_mesa_and_follows_resizing(tmp_path, core):
    ref = run(GLFW, "mesa", tmp_path)            # Mesa's legacy GL: a compatibility context
    ours = run(GLFW, "fixedgl", tmp_path, core=core)
    assert ours["a"].shape == (240, 320, 4) and ours["b"].shape == ref["b"].shape == (150, 200, 4)
    assert_images_match(ours["a"], ref["a"])
    assert_images_match(ours["b"], ref["b"])     # after the resize
    assert ours["info"].tolist() == ref["info"].tolist()


@needs_display
def test_multisampled_glfw_window_matches_mesa(tmp_path):
    env = {"TEST_SAMPLES": "4"}
    ref = run(GLFW, "mesa", tmp_path, env=env)
    ours = run(GLFW, "fixedgl", tmp_path, core=True, env=env)
    assert ref["info"][2] == 4
    assert_images_match(ours["a"], ref["a"])
    assert_images_match(ours["b"], ref["b"])
    assert ours["info"].tolist() == ref["info"].tolist()


@needs_display
def test_pygame_window_matches_mesa(tmp_path):
    pytest.importorskip("pygame", reason="pygame is not installed (pip install pygame)")
    ref = run(PYGAME, "mesa", tmp_path)
    ours = run(PYGAME, "fixedgl", tmp_path, core=True)
    assert_images_match(ours["a"], ref["a"])
    assert ours["info"].tolist() == ref["info"].tolist()


@needs_display
def test_a_legacy_context_is_told_what_to_request(tmp_path):
    program = HEADER + '''
import glfw
glfw.init()
window = glfw.create_window(64, 64, "legacy", None, None)
glfw.make_context_current(window)
glClear(GL_COLOR_BUFFER_BIT)
'''
    path = tmp_path / "legacy.py"
    path.write_text(program)
    r = subprocess.run([sys.executable, str(path), "fixedgl", "x", "compat"], capture_output=True,
                       text=True, env={**os.environ, "MESA_GL_VERSION_OVERRIDE": "2.1"})
    assert r.returncode == 1
    assert "fixedgl.errors.Error: fixedgl needs an OpenGL 3.3 context, and the current one is 2.1" in r.stderr
    assert "glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)" in r.stderr
    assert "pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MAJOR_VERSION, 3)" in r.stderr


def test_no_context_raises_and_names_the_fix(tmp_path):
    """No context at all: state calls work, drawing and reading raise; nothing is made behind
    the program's back."""
    program = '''
import fixedgl, fixedgl.current
from fixedgl.GL import *
glClearColor(1, 0, 0, 1)
assert glGetError() == GL_NO_ERROR
for call in (lambda: glClear(GL_COLOR_BUFFER_BIT),
             lambda: glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE),
             lambda: (glBegin(GL_POINTS), glVertex2f(0, 0), glEnd(), glFinish())):
    try:
        call()
    except fixedgl.Error as e:
        assert "fixedgl.context.create_headless()" in str(e) and "glutCreateWindow" in str(e), e
    else:
        raise AssertionError("no error")
assert fixedgl.current.context() is None
print("ok")
'''
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, env=env)
    assert r.stdout.strip() == "ok", r.stderr


def test_explicit_attach_needs_a_current_context():
    from fixedgl import context
    with pytest.raises(fixedgl.Error, match="fixedgl's own|no OpenGL context is current"):
        context.attach()


@needs_display
def test_detach_and_attach_again(tmp_path):
    program = '''
import glfw, numpy as np
import fixedgl
from fixedgl import context, current
from fixedgl.GL import *
glfw.init()
window = glfw.create_window(40, 30, "attach", None, None)
glfw.make_context_current(window)
glClearColor(0, 1, 0, 1)
glClear(GL_COLOR_BUFFER_BIT)                   # attaches to the window
ctx = current.context()
assert type(ctx).__name__ == "AttachedContext" and (ctx.width, ctx.height) == (40, 30)
context.detach()
try:
    glClear(GL_COLOR_BUFFER_BIT)
except fixedgl.Error:
    pass
else:
    raise AssertionError("drew after detach()")
again = context.attach()
glClearColor(1, 0, 0, 1)
glClear(GL_COLOR_BUFFER_BIT)
px = np.frombuffer(glReadPixels(0, 0, 40, 30, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(30, 40, 4)
assert (px[..., :3] == [255, 0, 0]).all(), px[0, 0]
print("ok")
'''
    r = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True)
    assert r.stdout.strip() == "ok", r.stderr
