"""GLU entry points with PyOpenGL's names: matrix helpers and quadrics."""
import numpy as np

from . import GL as _gl
from . import matrices as _mx
from .enums import GLU as _ENUMS

globals().update(_ENUMS)


# libGLU's own GL calls go straight to GL: an error they set is not raised here but
# stays recorded, and PyOpenGL raises it at the next checked GL call.

def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    s = _gl._s
    s.mult_matrix(_mx.glu_look_at((eyeX, eyeY, eyeZ), (centerX, centerY, centerZ), (upX, upY, upZ)))
    s.translate(-eyeX, -eyeY, -eyeZ)


def gluPerspective(fovy, aspect, zNear, zFar):
    m = _mx.glu_perspective(fovy, aspect, zNear, zFar)
    if m is not None:
        _gl._s.mult_matrix(m)


def gluOrtho2D(left, right, bottom, top):
    _gl._s.ortho(left, right, bottom, top, -1.0, 1.0)


def _matrices(model, proj, view):
    if model is None:
        model = _gl.glGetDoublev(_gl.GL_MODELVIEW_MATRIX)
    if proj is None:
        proj = _gl.glGetDoublev(_gl.GL_PROJECTION_MATRIX)
    if view is None:
        view = _gl.glGetIntegerv(_gl.GL_VIEWPORT)
    as_m = lambda m: np.asarray(m, dtype=np.float64).reshape(4, 4).T
    return as_m(model), as_m(proj), np.asarray(view, dtype=np.float64).reshape(-1)[:4]


def _result(v):
    """PyOpenGL's: a tuple of floats; ValueError where libGLU returns GL_FALSE."""
    if v is None:
        raise ValueError("Projection failed!")
    return tuple(float(c) for c in v)


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """(winX, winY, winZ)."""
    return _result(_mx.glu_project((objX, objY, objZ), *_matrices(model, proj, view)))


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """(objX, objY, objZ)."""
    return _result(_mx.glu_unproject((winX, winY, winZ), *_matrices(model, proj, view)))


# ---- shapes: GLU quadrics, built as libGLU builds them and cached in GPU buffers

from . import pipeline as _pipeline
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


_left_current = {}   # mesh key -> (normal, texcoord) libGLU's last glNormal/glTexCoord leave current


def _last_attributes(prims):
    """The normal and texcoord of the last vertex libGLU gives (None: it gives none)."""
    for _, pos, nrm, tex in reversed(prims):
        if len(pos):
            return (None if nrm is None else tuple(float(c) for c in nrm[-1]),
                    None if tex is None else (float(tex[-1][0]), float(tex[-1][1]), 0.0, 1.0))
    return None, None


def _quadric(name, build, flat_inherits=False):
    def f(quad, *params):
        s = _gl._s
        # Without normals or texcoords the mesh takes the current ones; so does a
        # GLU_FLAT sphere's first vertex (flat_inherits), given no normal of its own.
        inherit = flat_inherits and quad.normals == GLU_FLAT
        key = (name, quad.draw_style, quad.normals, quad.orientation, quad.texture, tuple(float(p) for p in params),
               s.normal if quad.normals == GLU_NONE or inherit else None, s.tex)
        extra = {"normal": s.normal} if inherit else {}
        built = []

        def make():
            if not built:
                try:
                    built.append(build(quad, *params, **extra))
                except ValueError:      # libGLU reports GLU_INVALID_VALUE and draws nothing
                    built.append([])
            return built[0]
        e = s.draw_mesh(key, make)
        if not e:
            # libGLU draws in immediate mode: its last normal and texcoord stay current.
            last = _left_current.get(key)
            if last is None:
                if len(_left_current) >= _pipeline.MESH_CACHE:
                    _left_current.pop(next(iter(_left_current)))
                last = _left_current[key] = _last_attributes(make())
            if last[0] is not None:
                s.set_normal(*last[0])
            if last[1] is not None:
                s.set_texcoord(*last[1])
        _gl._check(e, f)
    f.__name__ = f.__qualname__ = name
    return f


gluSphere = _quadric("gluSphere", _shapes.glu_sphere, flat_inherits=True)
gluCylinder = _quadric("gluCylinder", _shapes.glu_cylinder)
gluDisk = _quadric("gluDisk", _shapes.glu_disk)
gluPartialDisk = _quadric("gluPartialDisk", _shapes.glu_partial_disk)


__all__ = [n for n in globals() if n.startswith(("glu", "GLU_"))]
