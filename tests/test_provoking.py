"""glProvokingVertex, glGetString(GL_EXTENSIONS) and glGetStringi against Mesa."""
import pytest

import fixedgl
from fixedgl import GL
from tests.harness import compare, run_fixedgl


def provoking(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glGetIntegerv(gl.GL_PROVOKING_VERTEX)
    gl.glGetBooleanv(gl.GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION)
    gl.glProvokingVertex(gl.GL_FIRST_VERTEX_CONVENTION)
    gl.glGetIntegerv(gl.GL_PROVOKING_VERTEX)
    gl.glProvokingVertex(gl.GL_TRIANGLES)               # not a convention
    gl.glBegin(gl.GL_TRIANGLES)                         # smooth: the convention changes nothing
    for (x, y), c in zip([(-0.9, -0.9), (0.9, -0.8), (0.0, 0.9)], [(1, 0, 0), (0, 1, 0), (0, 0, 1)]):
        gl.glColor3f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glProvokingVertex(gl.GL_LAST_VERTEX_CONVENTION)
    gl.glPopAttrib()
    gl.glGetIntegerv(gl.GL_PROVOKING_VERTEX)
    gl.glProvokingVertex(gl.GL_LAST_VERTEX_CONVENTION)
    gl.glBegin(gl.GL_POINTS)
    gl.glProvokingVertex(gl.GL_LAST_VERTEX_CONVENTION)
    gl.glEnd()


def test_provoking_vertex(reference):
    compare(reference, provoking)


def test_flat_first_vertex_raises():
    def scene(gl):
        gl.glShadeModel(gl.GL_FLAT)
        gl.glProvokingVertex(gl.GL_FIRST_VERTEX_CONVENTION)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(0, 0)
        gl.glVertex2f(1, 0)
        gl.glVertex2f(0, 1)
        gl.glEnd()
        with pytest.raises(fixedgl.NotSupported, match="first-vertex convention"):
            gl.glFinish()
    run_fixedgl(scene)


def strings(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glGetStringi(gl.GL_EXTENSIONS, 100000)
    gl.glGetError()
    gl.glGetStringi(gl.GL_VENDOR, 0)
    gl.glGetError()


def test_string_errors(reference):
    compare(reference, strings)


def _mesa_extensions():
    import multiprocessing as mp
    ctx = mp.get_context("spawn")
    with ctx.Pool(1) as pool:
        return pool.apply(_extensions_worker)


def _extensions_worker():
    import os
    os.environ["PYOPENGL_PLATFORM"] = "egl"
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    from tests.harness import _egl_context
    done = _egl_context(16, 16)
    from OpenGL import GL as P
    names = P.glGetString(P.GL_EXTENSIONS).decode().split()
    first = P.glGetStringi(P.GL_EXTENSIONS, 0).decode()
    done()
    return names, first


def test_extensions_are_mesas_in_its_order():
    mesa, first = _mesa_extensions()
    run_fixedgl(lambda gl: None)
    ours = GL.glGetString(GL.GL_EXTENSIONS).decode().split()
    assert ours and set(ours) <= set(mesa)
    assert ours == [e for e in mesa if e in ours]
    assert "GL_ARB_provoking_vertex" in ours and "GL_EXT_provoking_vertex" in ours
    assert [GL.glGetStringi(GL.GL_EXTENSIONS, i).decode() for i in range(len(ours))] == ours
    assert GL.glGetIntegerv(GL.GL_NUM_EXTENSIONS) == len(ours)
    assert first in mesa      # (Mesa indexes them in another order than its string)
