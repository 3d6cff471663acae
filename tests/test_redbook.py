"""The Red Book's evaluator and NURBS examples (demos/redbook/), PyOpenGL programs run
unchanged on PyOpenGL + real freeglut and libGLU, and with the import swapped to
fixedgl: in-process frame for frame (the program's init, reshape and display), and as
a whole program (main, glutMainLoop) headless in a fresh interpreter."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.harness import _bound, assert_images_match, assert_logs_match, run_fixedgl

REDBOOK = Path(__file__).resolve().parent.parent / "demos" / "redbook"
PROGRAMS = ["bezcurve", "bezsurf", "bezmesh", "surface", "teapot_evaluators", "trim"]
SIZE = (200, 200)


def _noop(*args):
    pass


def program_scene(gl, program, w, h, **variables):
    """init(), reshape(w, h) and display() of demos/redbook/<program>.py, its names
    those of the backend's GL, GLU and GLUT."""
    path = REDBOOK / f"{program}.py"
    source = "\n".join(line for line in path.read_text().splitlines() if not line.startswith("from OpenGL."))
    ns = {n: getattr(gl, n) for m in gl._modules for n in dir(m) if n.startswith(("gl", "GL"))}
    ns.update(glutPostRedisplay=_noop, __name__=f"redbook_{program}")
    exec(compile(source, str(path), "exec"), ns)
    ns.update(variables)
    ns["init"]()
    ns["reshape"](w, h)
    ns["display"]()
    gl.glGetError()


def compare_rgb(ref, scene, size, **kwargs):
    """compare() on colour alone: a freeglut window without GLUT_ALPHA reads alpha 255."""
    ref_img, ref_log = ref.run(scene, size, **kwargs)
    ours_img, ours_log = run_fixedgl(_bound(scene, kwargs), size)
    assert_logs_match(ours_log, ref_log)
    assert_images_match(ours_img[..., :3], ref_img[..., :3])
    assert (ours_img[..., :3] > 0).any()


@pytest.mark.parametrize("program", PROGRAMS)
def test_program_frame(glut_reference, program):
    compare_rgb(glut_reference, program_scene, size=SIZE, program=program, w=SIZE[0], h=SIZE[1])


@pytest.mark.parametrize("size", [(260, 180), (150, 240)], ids=["wide", "tall"])
@pytest.mark.parametrize("program", PROGRAMS)
def test_program_reshaped(glut_reference, program, size):
    compare_rgb(glut_reference, program_scene, size=size, program=program, w=size[0], h=size[1])


@pytest.mark.parametrize("variables", [{"showPoints": True}, {"outline": True}], ids=["points", "outline"])
def test_surface_keys(glut_reference, variables):
    compare_rgb(glut_reference, program_scene, size=SIZE, program="surface", w=SIZE[0], h=SIZE[1], **variables)


@pytest.mark.parametrize("variables", [{"wire": True}, {"grid": 4, "angle": -70.0}], ids=["wire", "coarse"])
def test_teapot_variants(glut_reference, variables):
    compare_rgb(glut_reference, program_scene, size=SIZE, program="teapot_evaluators", w=SIZE[0], h=SIZE[1],
                **variables)


@pytest.mark.parametrize("program", PROGRAMS)
def test_import_swap_runs_whole_program(glut_reference, tmp_path, program):
    """The program with `OpenGL` replaced by `fixedgl` in its imports, run to its first
    frame headless (500 x 500, as its main asks), is PyOpenGL + freeglut's frame."""
    source = (REDBOOK / f"{program}.py").read_text()
    swapped = source.replace("from OpenGL.", "from fixedgl.")
    assert swapped != source
    assert not any(line.startswith(("from OpenGL", "import OpenGL")) for line in swapped.splitlines())
    (tmp_path / f"{program}.py").write_text(swapped)
    env = dict(os.environ, FIXEDGL_HEADLESS="1", FIXEDGL_FRAMES="1", FIXEDGL_OUTPUT="frame.png",
               FIXEDGL_PROGRESS="0")
    r = subprocess.run([sys.executable, f"{program}.py"], cwd=tmp_path, env=env, capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    from PIL import Image
    ours = np.asarray(Image.open(tmp_path / "frame.png"))[::-1, :, :3]
    ref, _ = glut_reference.run(program_scene, (500, 500), program=program, w=500, h=500)
    assert ours.shape == (500, 500, 3)
    assert (ours > 0).any()
    assert_images_match(ours, ref[..., :3])

