"""glEdgeFlag against Mesa: per-vertex edge flags hide the edges (GL_LINE) and the
vertices (GL_POINT) that start at a flagged-off vertex, for every polygon mode's
decomposition; GL_FILL draws as before; the GL_EDGE_FLAG query."""
import pytest

from tests.harness import compare

PRIMS = {
    "GL_TRIANGLES": [(-0.9, -0.9), (-0.3, -0.9), (-0.6, -0.3), (-0.2, -0.8), (0.3, -0.8), (0.0, -0.2)],
    "GL_QUADS": [(-0.9, 0.1), (-0.4, 0.1), (-0.4, 0.6), (-0.9, 0.6), (0.1, 0.1), (0.6, 0.15), (0.55, 0.6), (0.1, 0.5)],
    "GL_POLYGON": [(0.4, -0.9), (0.9, -0.8), (0.95, -0.3), (0.6, -0.05), (0.35, -0.4)],
    "GL_TRIANGLE_STRIP": [(-0.9, 0.7), (-0.9, 0.95), (-0.5, 0.7), (-0.5, 0.95), (-0.1, 0.7)],
    "GL_TRIANGLE_FAN": [(0.6, 0.8), (0.95, 0.7), (0.9, 0.95), (0.7, 0.99), (0.4, 0.95)],
    "GL_QUAD_STRIP": [(0.0, 0.7), (0.0, 0.95), (0.2, 0.72), (0.2, 0.97), (0.4, 0.7), (0.4, 0.95)],
}


def edges(gl, mode, pattern):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
    gl.glPointSize(3)
    for k, (prim, pts) in enumerate(PRIMS.items()):
        gl.glBegin(getattr(gl, prim))
        for i, p in enumerate(pts):
            gl.glColor3f((i * 0.3) % 1, 1 - (k * 0.15) % 1, 0.5)
            gl.glEdgeFlag(pattern[(i + k) % len(pattern)])
            gl.glVertex2f(*p)
        gl.glEnd()
        gl.glGetBooleanv(gl.GL_EDGE_FLAG)
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glBegin(gl.GL_TRIANGLES)                # all set again
    gl.glVertex2f(-0.1, 0.2)
    gl.glVertex2f(0.05, 0.2)
    gl.glVertex2f(0.0, 0.35)
    gl.glEnd()
    gl.glEdgeFlagv([0])
    gl.glGetBooleanv(gl.GL_EDGE_FLAG)
    gl.glRectf(-0.2, -0.15, -0.05, 0.0)        # glRect's vertices take the current flag too


@pytest.mark.parametrize("pattern", [(0,), (1, 0), (0, 1, 1), (1, 1, 0, 1, 0)])
@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT", "GL_FILL"])
def test_edge_flags(reference, mode, pattern):
    compare(reference, edges, mode=mode, pattern=pattern)
