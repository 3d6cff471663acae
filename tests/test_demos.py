"""The demos in demos/, run from their own source on Mesa (PyOpenGL, real freeglut)
and on fixedgl, frame for frame.

A demo defines initialize(), display() and its callbacks at module level and calls
GLUT's setup only in main(); the scene execs its source in a namespace of the
backend's GL/GLU/GLUT names, sets the demo's globals for a variant and draws one
frame as its display callback would.
"""
from pathlib import Path

import pytest

from tests.harness import compare
from tests.test_shapes import HAS_LIGHTING, sync_teapot

DEMOS = Path(__file__).resolve().parent.parent / "demos"
SIZE = (160, 160)

pytestmark = pytest.mark.skipif(not HAS_LIGHTING, reason="the demos need lighting: fixedgl.GL has no glLightfv yet")


def _noop(*args):
    pass


def demo_scene(gl, demo, **variables):
    """One frame of demos/<demo>.py: initialize() then display(), with `variables` set."""
    path = DEMOS / f"{demo}.py"
    source = path.read_text().replace("from fixedgl import *\n", "")
    ns = {n: getattr(gl, n) for m in gl._modules for n in dir(m) if n.startswith(("gl", "GL", "glu", "GLU"))}
    ns.update(glutSwapBuffers=_noop, glutPostRedisplay=_noop, glutSetWindowTitle=_noop)
    ns["__name__"] = f"demo_{demo}"
    exec(compile(source, str(path), "exec"), ns)
    ns.update(variables)
    ns["initialize"]()
    ns["display"]()
    gl.glGetError()


def _compare(ref, demo, size=SIZE, teapot=None, **variables):
    if teapot:
        sync_teapot(ref, "glutSolidTeapot", teapot)
    return compare(ref, demo_scene, size=size, demo=demo, **variables)


@pytest.mark.parametrize("placement", [0, 1, 2], ids=["scene", "object", "camera"])
def test_teapot(glut_reference, placement):
    _compare(glut_reference, "teapot", teapot=3.0, placement=placement)


def test_teapot_turned(glut_reference):
    _compare(glut_reference, "teapot", teapot=3.0, placement=0, angle=-65.0)


@pytest.mark.parametrize("variant", range(6), ids=lambda v: "cutoff%g-exponent%g" % (
    [(15, 2), (15, 50), (15, 100), (8, 2), (8, 50), (8, 100)][v]))
def test_spotlight(glut_reference, variant):
    _compare(glut_reference, "spotlight", variant=variant, subdivided=True)


def test_spotlight_unsubdivided_floor(glut_reference):
    """One large quad: per-vertex lighting misses the spot, the floor stays dark."""
    ours, _ = _compare(glut_reference, "spotlight", variant=0, subdivided=False)
    lit, _ = _compare(glut_reference, "spotlight", variant=0, subdivided=True)
    h, w = SIZE[1], SIZE[0]
    centre = (slice(h // 2 - 10, h // 2 + 10), slice(w // 2 - 10, w // 2 + 10))
    assert int(ours[centre][..., :3].max()) < int(lit[centre][..., :3].max()) - 100


@pytest.mark.parametrize("angle", [20.0, 75.0])
def test_shadow(glut_reference, angle):
    _compare(glut_reference, "shadow", teapot=2.0, angle=angle)


def test_shininess(glut_reference):
    _compare(glut_reference, "shininess", size=(250, 100))


@pytest.mark.parametrize("on", [True, False], ids=["on", "off"])
def test_colormaterial(glut_reference, on):
    ours, _ = _compare(glut_reference, "colormaterial", color_material=on)
    if not on:  # every object takes the grey glMaterial: no pure red, green or blue left
        rgb = ours[..., :3].astype(int)
        assert not ((rgb[..., 0] > 120) & (rgb[..., 1] < 40)).any()


@pytest.mark.parametrize("theta,cam_angle,cam_height", [(0.0, 0.0, 6.0), (125.0, -40.0, 9.0)])
def test_animated(glut_reference, theta, cam_angle, cam_height):
    _compare(glut_reference, "animated", teapot=2.0, theta=theta, cam_angle=cam_angle, cam_height=cam_height)
