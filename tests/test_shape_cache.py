"""GLUT shapes and GLU quadrics are built once per parameter set, kept in GPU buffers
and drawn with one draw call per primitive class, never per vertex."""
import pytest

import fixedgl
from fixedgl import batch, current, renderer as renderer_module
from fixedgl.GL import *
from fixedgl.GLU import *
from fixedgl.GLUT import *
from tests import harness


@pytest.fixture
def renderer():
    """The harness's headless context with fresh default state (one GL context per
    process: a second one would leave the harness drawing into the wrong one)."""
    harness.run_fixedgl(lambda gl: None, (32, 32))
    r = current.context().state.renderer
    while r.meshes:                  # start from an empty mesh cache
        r.meshes.popitem()[1].release()
    return r


@pytest.fixture
def builds(monkeypatch):
    """Counts meshes packed for the GPU (one per build)."""
    count = [0]
    pack = batch.pack_primitives

    def counting(*a):
        count[0] += 1
        return pack(*a)
    monkeypatch.setattr(batch, "pack_primitives", counting)
    return count


def _quadric(call, style=GLU_FILL, normals=GLU_SMOOTH):
    def draw(*args):
        q = gluNewQuadric()
        gluQuadricDrawStyle(q, style)
        gluQuadricNormals(q, normals)
        call(q, *args)
        gluDeleteQuadric(q)
    draw.__name__ = f"{call.__name__}[{style}]"
    return draw


SHAPES = [
    (glutSolidCube, (0.731,)), (glutWireCube, (0.731,)),
    (glutSolidSphere, (0.731, 9, 5)), (glutWireSphere, (0.731, 9, 5)),
    (glutSolidCone, (0.731, 1.1, 9, 3)), (glutWireCone, (0.731, 1.1, 9, 3)),
    (glutSolidTorus, (0.2, 0.731, 7, 9)), (glutWireTorus, (0.2, 0.731, 7, 9)),
    (glutSolidCylinder, (0.731, 1.1, 9, 3)), (glutWireCylinder, (0.731, 1.1, 9, 3)),
    (glutSolidOctahedron, ()), (glutWireOctahedron, ()),
    (glutSolidTetrahedron, ()), (glutWireTetrahedron, ()),
    (glutSolidIcosahedron, ()), (glutWireIcosahedron, ()),
    (glutSolidDodecahedron, ()), (glutWireDodecahedron, ()),
    (glutSolidRhombicDodecahedron, ()), (glutWireRhombicDodecahedron, ()),
    (glutSolidSierpinskiSponge, (2, (0.0, 0.1, 0.0), 0.731)),
    (glutWireSierpinskiSponge, (2, (0.0, 0.1, 0.0), 0.731)),
    (glutSolidTeapot, (0.731,)), (glutWireTeapot, (0.731,)),
] + [(_quadric(c, s), a) for c, a in [(gluSphere, (0.731, 9, 5)), (gluCylinder, (0.731, 0.3, 1.1, 9, 3)),
                                      (gluDisk, (0.2, 0.731, 9, 3)),
                                      (gluPartialDisk, (0.0, 0.731, 9, 3, 10.0, 200.0))]
     for s in (GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT)]


@pytest.mark.parametrize("draw,args", SHAPES, ids=[f.__name__ for f, _ in SHAPES])
def test_built_once_drawn_in_one_call(renderer, builds, draw, args):
    meshes, draws = len(renderer.meshes), renderer.draws
    draw(*args)
    glFlush()                                    # (a held draw is drawn here: instancing.py)
    assert (builds[0], len(renderer.meshes)) == (1, meshes + 1)
    assert renderer.draws == draws + 1          # one primitive class: one draw call
    glColor3f(0.2, 0.9, 0.4)                     # colour is a uniform: same mesh
    glTranslatef(0.1, 0, 0)
    draw(*args)
    glFlush()
    assert (builds[0], len(renderer.meshes)) == (1, meshes + 1)
    assert renderer.draws == draws + 2


def test_new_parameters_new_mesh(renderer, builds):
    glutSolidSphere(0.5, 11, 7)
    glutSolidSphere(0.5, 11, 8)
    glutSolidSphere(0.5, 11, 7)
    assert builds[0] == 2


def test_quadric_without_normals_takes_current_normal(renderer, builds):
    """GLU_NONE meshes carry the current normal, so a new one is a new mesh."""
    sphere = _quadric(gluSphere, normals=GLU_NONE)
    glNormal3f(0, 1, 0)
    sphere(0.611, 7, 5)
    sphere(0.611, 7, 5)
    glNormal3f(1, 0, 0)
    sphere(0.611, 7, 5)
    assert builds[0] == 2


def test_quadric_leaves_its_last_normal_current(renderer, builds):
    """libGLU draws in immediate mode: the last normal it gives stays current, drawn or cached."""
    for _ in range(2):
        glNormal3f(1, 0, 0)
        _quadric(gluDisk)(0.0, 0.611, 7, 2)
        assert tuple(glGetFloatv(GL_CURRENT_NORMAL)) == (0.0, 0.0, 1.0)
    assert builds[0] == 1


def test_polygon_mode_draws_per_face_not_per_vertex(renderer):
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    draws = renderer.draws
    glutSolidSphere(0.7, 17, 9)
    assert renderer.draws - draws <= 4          # per face and colour side (zero-area ones), not per vertex


def test_cache_is_bounded(renderer):
    for i in range(renderer_module.MESH_CACHE + 20):
        glutSolidCube(1.0 + i / 4096.0)
    assert len(renderer.meshes) == renderer_module.MESH_CACHE


@pytest.mark.parametrize("draw,args", [(glutSolidCube, (0.731,)), (glutWireTorus, (0.2, 0.731, 7, 9)),
                                       (glutSolidTeapot, (0.731,)), (_quadric(gluSphere), (0.731, 9, 5)),
                                       (_quadric(gluDisk, GLU_LINE), (0.2, 0.731, 9, 3))],
                         ids=lambda v: getattr(v, "__name__", "args"))
def test_inside_begin_end_is_invalid_operation(renderer, builds, draw, args):
    """As Mesa: the shape's calls are errors between glBegin and glEnd, reported at glEnd."""
    draws = renderer.draws
    glBegin(GL_TRIANGLES)
    draw(*args)                                  # no raise before glEnd (PyOpenGL's rule)
    glVertex3f(0, 0, 0)
    with pytest.raises(fixedgl.GLError) as e:
        glEnd()
    assert e.value.err == GL_INVALID_OPERATION
    assert (builds[0], renderer.draws) == (0, draws)
    assert glGetError() == GL_NO_ERROR


def test_inside_begin_end_without_error_checking(renderer, monkeypatch):
    monkeypatch.setattr(fixedgl, "ERROR_CHECKING", False)
    glBegin(GL_LINES)
    glutWireCube(0.731)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert glGetError() == GL_NO_ERROR
