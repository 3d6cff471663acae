"""Sizes and the environment: window sizes as freeglut gives them, framebuffers beyond the
driver's limit, and FIXEDGL_OUTPUT / FIXEDGL_INPUT settings refused before the first frame."""
import os
import subprocess
import sys

import pytest

import fixedgl as F
from fixedgl import Error, context
from fixedgl.freeglut.input import parse_script


@pytest.fixture(autouse=True)
def _glut(fresh_glut):
    """Every test here starts from a fresh headless GLUT (conftest.fresh_glut)."""


SIZES = [(0, 0), (-5, -5), (0, 200), (200, 0), (-5, 100), (200, 150)]

FREEGLUT = """
import sys
from OpenGL.GLUT import *
glutInit([b"x"])
for w, h in {sizes!r}:
    glutInitWindowSize(w, h)
    init = (glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT))
    win = glutCreateWindow(b"t")
    glutDisplayFunc(lambda: None)
    for _ in range(5):
        glutMainLoopEvent()
    print(init + (glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)))
    glutDestroyWindow(win)
"""


def freeglut_sizes():
    if not os.environ.get("DISPLAY"):
        pytest.skip("real freeglut needs an X display (run under Xvfb)")
    env = dict(os.environ, PYOPENGL_PLATFORM="glx")
    r = subprocess.run([sys.executable, "-c", FREEGLUT.format(sizes=SIZES)], env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return [eval(line) for line in r.stdout.split("\n") if line.startswith("(")]


def test_init_window_size_zero_or_negative_is_freeglut_default():
    F.glutInit()
    ours = []
    for w, h in SIZES:
        F.glutInitWindowSize(w, h)
        init = (F.glutGet(F.GLUT_INIT_WINDOW_WIDTH), F.glutGet(F.GLUT_INIT_WINDOW_HEIGHT))
        win = F.glutCreateWindow("t")
        F.glutDisplayFunc(lambda: None)
        ours.append(init + (F.glutGet(F.GLUT_WINDOW_WIDTH), F.glutGet(F.GLUT_WINDOW_HEIGHT)))
        F.glutDestroyWindow(win)
    assert ours[0] == (-1, -1, 300, 300)
    assert ours == freeglut_sizes()


def test_multisampled_framebuffer_beyond_max_renderbuffer_size_names_the_limit():
    """Framebuffers over GL_MAX_RENDERBUFFER_SIZE are drawn in tiles (test_big_framebuffer.py),
    single-sampled only: a multisampled one is refused with the limit named."""
    c = context.create_headless(16, 16, samples=4)
    with pytest.raises(Error, match="multisampled 20000 x 10 framebuffer .* GL_MAX_RENDERBUFFER_SIZE of 16384"):
        c.reset(20000, 10)
    assert (c.width, c.height) == (16, 16)      # the old framebuffer is kept
    F.glClearColor(1, 0, 0, 1)
    F.glClear(F.GL_COLOR_BUFFER_BIT)
    assert F.glReadPixels(15, 15, 1, 1, F.GL_RGB, F.GL_UNSIGNED_BYTE) == b"\xff\x00\x00"
    c.release()


def test_glut_window_beyond_the_limit():
    F.glutInit()
    F.glutInitWindowSize(20000, 100)
    F.glutCreateWindow("big")
    assert (F.glutGet(F.GLUT_WINDOW_WIDTH), F.glutGet(F.GLUT_WINDOW_HEIGHT)) == (20000, 100)
    assert F.glGetIntegerv(F.GL_VIEWPORT).tolist() == [0, 0, 16384, 100]
    F.glClearColor(0, 1, 0, 1)
    F.glClear(F.GL_COLOR_BUFFER_BIT)
    assert F.glReadPixels(19999, 99, 1, 1, F.GL_RGB, F.GL_UNSIGNED_BYTE) == b"\x00\xff\x00"


@pytest.mark.parametrize("kind", ["under a file", "unknown extension", "a folder", "read-only folder"])
def test_unwritable_output_is_an_error_before_the_first_frame(tmp_path, monkeypatch, kind):
    (tmp_path / "afile").write_text("x")
    (tmp_path / "adir.png").mkdir()
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    if kind == "read-only folder" and os.access(ro, os.W_OK):
        pytest.skip("running as root: a read-only folder is writable")
    out = {"under a file": tmp_path / "afile" / "f_%03d.png", "unknown extension": tmp_path / "f.xyz",
           "a folder": tmp_path / "adir.png", "read-only folder": ro / "sub" / "f.png"}[kind]
    monkeypatch.setenv("FIXEDGL_OUTPUT", str(out))
    monkeypatch.setenv("FIXEDGL_FRAMES", "2")
    drawn = []
    F.glutInit()
    F.glutInitWindowSize(8, 8)
    F.glutCreateWindow("t")
    F.glutDisplayFunc(lambda: drawn.append(1))
    with pytest.raises(Error, match="FIXEDGL_OUTPUT"):
        F.glutMainLoop()
    assert drawn == []


def test_writable_output_in_a_new_folder_is_accepted(tmp_path):
    from fixedgl.freeglut.frames import check_output
    check_output(str(tmp_path / "new" / "deeper" / "f_%03d.png"))
    check_output(str(tmp_path / "last.jpg"))


@pytest.mark.parametrize("when", ["@nan", "@inf", "@-inf", "@1e999"])
def test_input_times_must_be_finite(when):
    with pytest.raises(Error, match="finite"):
        parse_script(f"{when}:key:a")
    assert parse_script("@16.5:key:a")[0][0] == 16.5


def test_reset_after_another_context_was_released_draws_into_the_new_size():
    """reset() makes its GL context current before it makes the new buffers (the suite's
    shared context was left drawing into a stale size after a test released its own)."""
    a = context.create_headless(16, 16)
    b = context.create_headless(8, 8)
    b.release()
    a.reset(40, 30)
    F.glClearColor(1, 0, 0, 1)
    F.glClear(F.GL_COLOR_BUFFER_BIT)
    assert F.glReadPixels(39, 29, 1, 1, F.GL_RGB, F.GL_UNSIGNED_BYTE) == b"\xff\x00\x00"
    a.release()
