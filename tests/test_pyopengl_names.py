"""PyOpenGL's own names (its ctypes types, array types, suffixless aliases and
dispatchers) in fixedgl.GL / GLU / GLUT, compared with PyOpenGL's namespaces; and the
call forms PyOpenGL programs use, drawn on both backends."""
import ctypes
import os

import numpy as np
import pytest

import fixedgl
from fixedgl import GL, GLU, GLUT
from tests.harness import _plain, compare

# PyOpenGL's helpers that are no ctypes value types: callback prototypes, its array
# handlers and its opaque sync pointer.
NOT_VALUE_TYPES = {"GLDEBUGPROC", "GLDEBUGPROCAMD", "GLDEBUGPROCARB", "GLDEBUGPROCKHR",
                   "GLenumArray", "GLintArray", "GLsync", "GLerror"}
ALIASES = ["glRotate", "glTranslate", "glScale", "glColor", "glVertex", "glNormal", "glTexCoord",
           "glRasterPos", "glLight", "glMaterial", "glTexParameter", "glGetFloat", "glGetInteger",
           "glGetDouble", "glGetBoolean", "glGetPolygonStippleub", "GLerror"]


@pytest.fixture(scope="module")
def pyopengl():
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    pytest.importorskip("OpenGL")
    from OpenGL import GL as PGL, GLU as PGLU, GLUT as PGLUT
    return {GL: PGL, GLU: PGLU, GLUT: PGLUT}


def _types(module):
    return sorted(n for n in dir(module) if n.startswith("GL") and n[2:3].islower() and n not in NOT_VALUE_TYPES)


@pytest.mark.parametrize("module", [GL, GLU, GLUT], ids=["GL", "GLU", "GLUT"])
def test_every_pyopengl_type_exists_as_the_same_ctypes_type(pyopengl, module):
    theirs = pyopengl[module]
    names = _types(theirs)
    assert len(names) >= (8 if module is GLU else 40)
    for n in names:
        ref, ours = getattr(theirs, n), getattr(module, n, "missing")
        assert n in module.__all__, n
        if ref is None:
            assert ours is None, n
            continue
        assert isinstance(ours, type) and issubclass(ours, ctypes._SimpleCData if hasattr(ref, "_type_") and
                                                     isinstance(ref._type_, str) else ctypes.Array), n
        assert ctypes.sizeof(ours) == ctypes.sizeof(ref), n
        if issubclass(ref, ctypes.Array):
            assert ours._length_ == ref._length_ and ours._type_._type_ == ref._type_._type_, n
        else:
            assert ours._type_ == ref._type_, n


def test_aliases_exist_as_in_pyopengl(pyopengl):
    theirs = pyopengl[GL]
    for n in ALIASES:
        assert hasattr(theirs, n), n           # the list is PyOpenGL's
        assert callable(getattr(GL, n)) and n in GL.__all__, n


def alias_scene(gl):
    gl.glClearColor(gl.GLfloat(0.1), 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-2, 2, -2, 2, -5, 5)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslate(0.1, -0.2, 0.0)
    gl.glRotate(gl.GLdouble(25.0), 0, 0, 1)
    gl.glScale(1.2, 0.9, 1.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLight(gl.GL_LIGHT0, gl.GL_POSITION, gl.GLfloat_4(0.5, 1.0, 2.0, 0.0))
    gl.glMaterial(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.4, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, gl.GLfloat_4(1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, gl.GLfloat(50.0))
    gl.glMaterial(gl.GL_FRONT, gl.GL_EMISSION, gl.GLfloat_4(0.0, 0.05, 0.1, 1.0))
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal(0.0, 0.3, 1.0)
    gl.glVertex(-1.0, -1.0)
    gl.glVertex((1.0, -1.0, 0.5))
    gl.glNormal(0.3, 0.0, 1.0)
    gl.glVertex(gl.GLfloat_3(1.0, 1.0, 0.0))
    gl.glVertex(-1.0, 1.0, 0.0, 1.0)
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor(1.0, 0.0, 0.0)
    gl.glVertex(-1.8, -1.8, 1.0)
    gl.glColor((0.0, 1.0, 0.0, 1.0))
    gl.glVertex3f(gl.GLfloat(0.0), gl.GLfloat(1.8), gl.GLfloat(1.0))
    gl.glColor(gl.GLfloat_3(0.0, 0.0, 1.0))
    gl.glTexCoord(0.5, 0.5)
    gl.glVertex(1.8, -1.8, 1.0)
    gl.glEnd()
    gl.glGetFloat(gl.GL_CURRENT_COLOR)
    gl.glGetInteger(gl.GL_VIEWPORT)
    gl.glGetDouble(gl.GL_MODELVIEW_MATRIX)
    gl.glGetBoolean(gl.GL_DEPTH_TEST)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)


def test_aliases_and_ctypes_values_draw_as_mesa(reference):
    compare(reference, alias_scene)


def depth_stencil_scene(gl):
    gl.glClearDepth(0.75)
    gl.glClearStencil(5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 3, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.9, -0.9, -0.5)
    gl.glVertex3f(0.9, -0.9, 0.2)
    gl.glVertex3f(0.0, 0.9, 0.6)
    gl.glEnd()
    for fmt, types in ((gl.GL_DEPTH_COMPONENT, (gl.GL_FLOAT, gl.GL_UNSIGNED_INT, gl.GL_UNSIGNED_SHORT,
                                                gl.GL_UNSIGNED_BYTE)),
                       (gl.GL_STENCIL_INDEX, (gl.GL_UNSIGNED_BYTE, gl.GL_FLOAT, gl.GL_INT))):
        for t in types:
            for output in (bytes, None):
                v = gl.glReadPixels(3, 5, 40, 30, fmt, t, None, output)
                a = np.frombuffer(v, np.uint8) if isinstance(v, bytes) else v
                gl.log.append((f"glReadPixels {int(fmt)} {int(t)} {output}: {type(v).__name__} {a.shape} {a.dtype}",
                               _plain(a)))
    v = gl.glReadPixels(0, 0, 8, 6, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None, None)
    gl.log.append((f"glReadPixels rgb array {v.shape} {v.dtype}", _plain(v)))


def test_depth_and_stencil_read_back_as_mesa(reference):
    from tests import harness
    saved = harness._ctx
    harness._ctx = fixedgl.context.create_headless(*harness.SIZE, stencil=True)
    try:
        compare(reference, depth_stencil_scene)
    finally:
        harness._ctx.release()
        harness._ctx = saved
        if saved is not None:
            saved.make_current()


DISPLAY_STRINGS = ["rgba double depth>=16", "rgb d st samples=8", "double=1 alpha foo",
                   "acc aux=2 samples<4", "acca alpha=8 auxbufs=1", "index single stereo luminance", "borderless num xvisual=3",
                   "  rgba\tdouble  "]


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="freeglut needs an X display (Xvfb)")
def test_glut_init_display_string_as_freeglut_parses_it(tmp_path):
    """Each string's display mode as real freeglut's glutGet(GLUT_INIT_DISPLAY_MODE) reports it."""
    import subprocess
    import sys
    program = (
        "import sys\n"
        "from OpenGL.GLUT import glutInit, glutInitDisplayString, glutGet, GLUT_INIT_DISPLAY_MODE\n"
        "glutInit([b'ref'])\n"
        "for s in sys.argv[1:]:\n"
        "    glutInitDisplayString(s.encode())\n"
        "    print(glutGet(GLUT_INIT_DISPLAY_MODE))\n")
    r = subprocess.run([sys.executable, "-c", program, *DISPLAY_STRINGS], capture_output=True, text=True,
                       env={**os.environ, "PYOPENGL_PLATFORM": "glx"})
    assert r.returncode == 0, r.stderr
    ref = [int(v) for v in r.stdout.split()]
    from fixedgl.freeglut import loop
    ours = []
    for s in DISPLAY_STRINGS:
        GLUT.glutInitDisplayString(s.encode())
        ours.append(GLUT.glutGet(GLUT.GLUT_INIT_DISPLAY_MODE))
    loop.deinit()
    assert ours == ref
    assert "Display string token not recognized:  foo" in r.stderr
