"""Headless contexts, environment faults, and bad data that must never crash or poison a frame."""
import math

import numpy as np
import pytest

import fixedgl
from fixedgl import batch, context
from fixedgl.GL import *


@pytest.fixture
def ctx():
    c = context.create_headless(64, 48)
    yield c
    c.release()


def frame(w=64, h=48):
    return np.frombuffer(glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(h, w, 4)


def triangle(*vertex):
    glBegin(GL_TRIANGLES)
    glColor3f(0, 1, 0)
    glVertex2f(-0.8, -0.8)
    glVertex2f(0.8, -0.8)
    glVertex2f(*vertex)
    glEnd()


def test_headless_framebuffer(ctx):
    assert (ctx.width, ctx.height) == (64, 48)
    assert glGetIntegerv(GL_VIEWPORT).tolist() == [0, 0, 64, 48]
    assert glGetIntegerv(GL_DEPTH_BITS) == 24
    assert glGetIntegerv(GL_STENCIL_BITS) == 0
    glClearColor(1, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    assert (frame()[..., :3] == [255, 0, 0]).all()
    assert ctx.image().shape == (48, 64, 4)


def test_stencil_when_asked():
    c = context.create_headless(16, 16, stencil=True)
    try:
        assert glGetIntegerv(GL_STENCIL_BITS) == 8
        glClear(GL_STENCIL_BUFFER_BIT)
        assert glGetError() == GL_NO_ERROR
    finally:
        c.release()


def test_no_egl_names_the_fix(monkeypatch):
    import moderngl

    def broken(**kwargs):
        raise Exception("libEGL.so: cannot open shared object file")
    monkeypatch.setattr(moderngl, "create_standalone_context", broken)
    with pytest.raises(fixedgl.Error) as e:
        context.create_headless()
    assert "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri" in str(e.value)
    assert "Traceback" not in str(e.value)


def test_a_driver_without_gl33_is_named(monkeypatch):
    import moderngl

    def old_driver(**kwargs):
        raise Exception("eglCreateContext failed (0x3009)")
    monkeypatch.setattr(moderngl, "create_standalone_context", old_driver)
    with pytest.raises(fixedgl.Error, match="cannot make an OpenGL 3.3 core context") as e:
        context.create_headless()
    assert "needs GL 3.3" in str(e.value)


@pytest.mark.parametrize("size", [(-5, -5), (0, 10), (10, -1)])
def test_headless_size_must_be_positive(size):
    with pytest.raises(ValueError, match="at least 1 x 1"):
        context.create_headless(*size)


def test_nan_vertex_never_poisons_the_frame(ctx):
    glClear(GL_COLOR_BUFFER_BIT)
    triangle(math.nan, 0.8)
    triangle(0.0, 0.8)
    img = frame()
    assert img[24, 32, 1] == 255           # the good triangle is drawn
    glClear(GL_COLOR_BUFFER_BIT)
    assert frame().max() == 0              # and the next frame is clean


def test_non_numeric_vertex_raises_once_and_the_rest_is_drawn(ctx):
    glClear(GL_COLOR_BUFFER_BIT)
    triangle("not a number", 0.8)
    triangle(0.0, 0.8)
    with pytest.raises(TypeError, match="vertex 2 of the batch was given 'not a number'"):
        glFinish()
    assert frame()[24, 32, 1] == 255        # the good triangle was drawn, and nothing is raised again


@pytest.mark.parametrize("bad", ["array", "huge", "colour", "normal"])
def test_bad_values_never_break_the_context(ctx, bad):
    """A value no float (an array, an int beyond float range, a string) raises once, names
    the call, and leaves later frames clean, also after a batch large enough to be kept."""
    def floor(extra=None):
        glBegin(GL_POINTS)
        for i in range(300):
            glVertex3f(-0.5 + i / 300.0, 0.0, 0.0)
        if extra:
            extra()
        glEnd()
    glClear(GL_COLOR_BUFFER_BIT)
    floor()
    glFinish()
    call = {"array": lambda: glVertex3fv(np.zeros((3, 3))),     # three rows: caught at flush
            "huge": lambda: glVertex3f(10 ** 400, 0, 0),
            "colour": lambda: (glColor3f("red", 0, 0), glVertex3f(0, 0, 0)),
            "normal": lambda: (glNormal3f(None, 0, 0), glVertex3f(0, 0, 0))}[bad]
    floor(call)
    name = {"colour": "glColor", "normal": "glNormal"}.get(bad, "glVertex")
    with pytest.raises((TypeError, OverflowError), match=name):
        glFinish()
    for _ in range(2):                      # the next frames are clean
        glClear(GL_COLOR_BUFFER_BIT)
        glColor3f(0, 1, 0)
        triangle(0.0, 0.8)
        glFinish()
        assert frame()[24, 32, 1] == 255


def test_singular_and_nan_matrices(ctx):
    glLoadMatrixf([0.0] * 16)
    triangle(0.0, 0.8)
    glLoadIdentity()
    glTranslatef(math.nan, 0, 0)
    triangle(0.0, 0.8)
    assert frame().max() == 0
    glLoadIdentity()
    triangle(0.0, 0.8)
    assert frame()[24, 32, 1] == 255


def test_huge_batch_is_drawn_in_parts(ctx):
    glClear(GL_COLOR_BUFFER_BIT)
    draws = ctx.state.renderer.draws
    glBegin(GL_POINTS)
    glColor3f(1, 1, 1)
    for _ in range((1 << 20) + 10):
        glVertex2f(0.0, 0.0)
    glEnd()
    n = (1 << 20) + 10                              # drawn at glEnd, not held, in parts
    assert ctx.state.renderer.draws == draws + -(-n // batch.PART)
    glBegin(GL_POINTS)
    glVertex2f(0.5, 0.5)
    glEnd()
    img = frame()
    assert img[24, 32, 0] == 255 and img[36, 48, 0] == 255


def test_released_context_is_not_drawn_into():
    a = context.create_headless(32, 32)
    b = context.create_headless(16, 16)
    b.release()
    with pytest.raises(fixedgl.Error, match="was released"):    # no current context: never silent
        glClear(GL_COLOR_BUFFER_BIT)
    triangle(0.0, 0.8)
    with pytest.raises(fixedgl.Error, match="was released"):
        glFinish()
    a.make_current()
    glClearColor(1, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    assert glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE) == b"\xff\x00\x00"
    a.release()
