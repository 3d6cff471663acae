"""Every primitive mode, flat and smooth, against Mesa."""
import math

import pytest

from tests.harness import compare

MODES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
         "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]

COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (0.5, 0.2, 0.9)]


def _ring(n, r=0.8, phase=0.1):
    return [(r * math.cos(phase + 2 * math.pi * i / n), r * math.sin(phase + 2 * math.pi * i / n)) for i in range(n)]


def _strip(n):
    return [(-0.9 + 1.8 * (i // 2) / max(1, (n - 1) // 2), -0.5 + 1.1 * (i % 2) + 0.05 * i) for i in range(n)]


def primitive_scene(gl, mode, shade, count):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glShadeModel(getattr(gl, shade))
    gl.glPointSize(3)
    strip_like = mode in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP", "GL_LINES", "GL_TRIANGLES", "GL_QUADS", "GL_POINTS", "GL_LINE_STRIP")
    pts = _strip(count) if strip_like else _ring(count)
    gl.glBegin(getattr(gl, mode))
    for i, (x, y) in enumerate(pts):
        gl.glColor3f(*COLORS[i % len(COLORS)])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", MODES)
def test_primitive(reference, mode, shade):
    compare(reference, primitive_scene, mode=mode, shade=shade, count=8)


@pytest.mark.parametrize("mode", MODES)
def test_leftover_vertices_dropped(reference, mode):
    compare(reference, primitive_scene, mode=mode, shade="GL_SMOOTH", count=7)


def pixel_center_scene(gl):
    """Edges through pixel centres and corners exercise the rasterizer's tie rules."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 128, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPointSize(3)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    for x, y in [(10.5, 10.5), (40.5, 10.5), (10.5, 40.5), (50, 50), (80, 50), (50, 80),
                 (90.5, 90), (120, 90.5), (90, 120.5)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(0, 1, 0)
    for x, y in [(20, 100), (30.5, 100.5), (40, 100.5), (50.5, 100), (60.25, 100.75)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(0, 0, 1)
    for x, y in [(5, 60.5), (45, 60.5), (5.5, 70), (5.5, 110), (60, 10), (100, 30.5), (60.5, 20), (100.5, 20)]:
        gl.glVertex2f(x, y)
    gl.glEnd()


def test_pixel_center_ties(reference):
    compare(reference, pixel_center_scene)
