"""GLU entry points with PyOpenGL's names: matrix helpers and quadrics."""
import numpy as np

from . import GL as _gl
from . import matrices as _mx
from .enums import GLU as _ENUMS

globals().update(_ENUMS)


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    _gl.glMultMatrixf(_mx.glu_look_at((eyeX, eyeY, eyeZ), (centerX, centerY, centerZ),
                                      (upX, upY, upZ)).T)
    _gl.glTranslated(-eyeX, -eyeY, -eyeZ)


def gluPerspective(fovy, aspect, zNear, zFar):
    m = _mx.glu_perspective(fovy, aspect, zNear, zFar)
    if m is not None:
        _gl.glMultMatrixd(m.T)


def gluOrtho2D(left, right, bottom, top):
    _gl.glOrtho(left, right, bottom, top, -1.0, 1.0)


def _matrices(model, proj, view):
    if model is None:
        model = _gl.glGetDoublev(_gl.GL_MODELVIEW_MATRIX)
    if proj is None:
        proj = _gl.glGetDoublev(_gl.GL_PROJECTION_MATRIX)
    if view is None:
        view = _gl.glGetIntegerv(_gl.GL_VIEWPORT)
    as_m = lambda m: np.asarray(m, dtype=np.float64).reshape(4, 4).T
    return as_m(model), as_m(proj), [float(v) for v in np.asarray(view).reshape(-1)[:4]]


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """(winX, winY, winZ), or None where libGLU returns GL_FALSE."""
    return _mx.glu_project((objX, objY, objZ), *_matrices(model, proj, view))


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """(objX, objY, objZ), or None where libGLU returns GL_FALSE."""
    return _mx.glu_unproject((winX, winY, winZ), *_matrices(model, proj, view))


# ---- shapes: GLU quadrics, built as libGLU builds them and cached in GPU buffers

from . import shapes as _shapes  # noqa: E402


def gluNewQuadric():
    return _shapes.Quadric()


def gluDeleteQuadric(quad):
    pass


def gluQuadricDrawStyle(quad, draw):
    if draw in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        quad.draw_style = draw


def gluQuadricNormals(quad, normal):
    if normal in (GLU_NONE, GLU_FLAT, GLU_SMOOTH):
        quad.normals = normal


def gluQuadricOrientation(quad, orientation):
    if orientation in (GLU_OUTSIDE, GLU_INSIDE):
        quad.orientation = orientation


def gluQuadricTexture(quad, texture):
    quad.texture = bool(texture)


def _quadric(name, build):
    def f(quad, *params):
        s = _gl._s
        # Without normals or texcoords the mesh takes the current ones.
        key = (name, quad.draw_style, quad.normals, quad.orientation, quad.texture,
               tuple(float(p) for p in params), s.normal if quad.normals == GLU_NONE else None, s.tex)

        def make():
            try:
                return build(quad, *params)
            except ValueError:      # libGLU reports GLU_INVALID_VALUE and draws nothing
                return []
        _gl._check(s.draw_mesh(key, make), f)
    f.__name__ = f.__qualname__ = name
    return f


gluSphere = _quadric("gluSphere", _shapes.glu_sphere)
gluCylinder = _quadric("gluCylinder", _shapes.glu_cylinder)
gluDisk = _quadric("gluDisk", _shapes.glu_disk)
gluPartialDisk = _quadric("gluPartialDisk", _shapes.glu_partial_disk)


__all__ = [n for n in globals() if n.startswith(("glu", "GLU_"))]
