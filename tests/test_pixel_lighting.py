"""The speed/accuracy options of the lighting programs: per-pixel lighting
(fixedgl.hint(lighting="pixel")) and one program for every set of lights
(fixedgl.hint(specialize=False))."""
import numpy as np
import pytest

import fixedgl
from fixedgl import programs
from tests import harness
from tests.harness import compare, pixel_report
from tests.test_lighting import camera, flat_scene, lights8_scene, sphere, spot_scene, two_side_scene


@pytest.fixture
def hint():
    """fixedgl.hint for one test: the options come back after it."""
    saved = dict(fixedgl.options.current)
    yield fixedgl.hint
    fixedgl.hint(**saved)


def ours(scene, size=harness.SIZE, **kwargs):
    return harness.run_fixedgl(lambda gl: scene(gl, **kwargs), size)[0]


def features_scene(gl, n=96, colors="color"):
    """The lighting features at once on a sphere of n slices: a directional light, a
    local attenuated one and a spot (soft edged: a hard cutoff is an edge no mesh
    samples), local viewer, separate specular, and colour material or glMaterial
    between glBegin and glEnd."""
    gl.glEnable(gl.GL_LIGHTING)
    camera(gl, (0.0, 1.0, 6.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    for light, pos, col in ((gl.GL_LIGHT0, (1.0, 2.0, 3.0, 0.0), (0.5, 0.5, 0.4, 1.0)),
                            (gl.GL_LIGHT1, (-2.0, 0.5, 2.5, 1.0), (0.2, 0.5, 0.9, 1.0)),
                            (gl.GL_LIGHT2, (0.5, 3.0, 2.0, 1.0), (0.9, 0.6, 0.2, 1.0))):
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, pos)
        gl.glLightfv(light, gl.GL_DIFFUSE, col)
        gl.glLightfv(light, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.2)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_QUADRATIC_ATTENUATION, 0.05)
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_SPOT_DIRECTION, (-0.5, -3.0, -2.0))
    gl.glLightf(gl.GL_LIGHT2, gl.GL_SPOT_CUTOFF, 45.0)
    gl.glLightf(gl.GL_LIGHT2, gl.GL_SPOT_EXPONENT, 30.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    if colors == "color":
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glRotatef(25.0, 1.0, 0.3, 0.0)
    sphere(gl, 1.6, n, n * 2 // 3, colors=colors)


# ---- per-pixel lighting --------------------------------------------------------------------

def test_default_is_per_vertex_and_mesa_equal(reference, hint):
    """Per-pixel off (the default) draws today's program: Mesa's pixels, even after the
    per-pixel programs were made."""
    hint(lighting="pixel")
    pixel = ours(lights8_scene, separate=True, spots=True)
    hint(lighting="vertex")
    vert, _ = compare(reference, lights8_scene, separate=True, spots=True)
    assert pixel_report(pixel, vert)[2] > 0         # the option did change the program
    state = fixedgl.state.State()
    state.enable(fixedgl.GL.GL_LIGHTING, True)
    key = programs.make_key(state)
    assert not key.pixel_lighting
    vs, fs = programs.generate(key)
    assert "v_nlen" not in vs + fs and "PIXEL_LIGHTING" not in vs


@pytest.mark.parametrize("colors", ["color", "material"])
def test_per_pixel_close_to_per_vertex_on_a_fine_mesh(hint, colors):
    """Per-pixel lighting is the per-vertex equation sampled at every pixel: on a fine
    mesh (triangles of a pixel or two) the per-vertex rendering comes within a level of it
    (measured: worst 2 levels, 99.98% within 1); on a coarser one, less close (98%)."""
    size = (160, 160)
    meshes = (192, 96)
    vert = [ours(features_scene, size, n=n, colors=colors) for n in meshes]
    hint(lighting="pixel")
    pixel = [ours(features_scene, size, n=n, colors=colors) for n in meshes]
    within1, beyond2, worst = pixel_report(pixel[0], vert[0])
    assert within1 >= 0.999 and beyond2 == 0, (within1, beyond2, worst)
    assert (pixel[0] != vert[0]).any()
    assert pixel_report(pixel[1], vert[1])[0] < 0.99


def test_per_pixel_shows_the_spot_on_one_quad(hint):
    """Spotlight.cpp's one large quad: per vertex, the spot misses every corner and the
    floor stays at its ambient level; per pixel, the centre is lit and the corners are not,
    close to the per-vertex rendering of a finely subdivided floor."""
    centre, corners = (slice(58, 70), slice(58, 70)), [(5, 5), (5, 122), (122, 5), (122, 122)]
    vert = ours(spot_scene, cutoff=15.0, exponent=2.0, n=1)
    true = ours(spot_scene, cutoff=15.0, exponent=2.0, n=100)
    hint(lighting="pixel")
    pixel = ours(spot_scene, cutoff=15.0, exponent=2.0, n=1)
    ambient = int(vert[..., :3].max())
    assert ambient < 40 and int(true[centre][..., :3].min()) > 150
    assert int(pixel[centre][..., :3].min()) > 150
    assert all(int(pixel[y, x, :3].max()) <= ambient + 1 for y, x in corners)
    within1, _, worst = pixel_report(pixel, true)
    assert within1 >= 0.99, (within1, worst)


def test_flat_shading_keeps_per_vertex_lighting(reference, hint):
    """Flat shading lights the provoking vertex per vertex, as Mesa, with per-pixel on."""
    hint(lighting="pixel")
    compare(reference, flat_scene)
    compare(reference, two_side_scene, shade="GL_FLAT")


def test_per_pixel_two_sided_faces(hint):
    """Two-sided per-pixel lighting on the tube picks the back material for its inside."""
    vert = ours(two_side_scene, (128, 128))
    hint(lighting="pixel")
    pixel = ours(two_side_scene, (128, 128))
    d = np.abs(pixel.astype(int) - vert.astype(int)).max(axis=2)
    assert (d <= 8).mean() > 0.97, (d <= 8).mean()      # the tube is coarse: the highlight moves


# ---- one program for every set of lights ----------------------------------------------------

def one_light_scene(gl, light=0, spot=False):
    """A sphere under one light: directional, or a positional attenuated spot."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0 + light)
    camera(gl)
    gl.glLightfv(gl.GL_LIGHT0 + light, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0 if spot else 0.0))
    if spot:
        gl.glLightfv(gl.GL_LIGHT0 + light, gl.GL_SPOT_DIRECTION, (-1.0, -2.0, -3.0))
        gl.glLightf(gl.GL_LIGHT0 + light, gl.GL_SPOT_CUTOFF, 30.0)
        gl.glLightf(gl.GL_LIGHT0 + light, gl.GL_SPOT_EXPONENT, 10.0)
        gl.glLightf(gl.GL_LIGHT0 + light, gl.GL_LINEAR_ATTENUATION, 0.1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    sphere(gl, 2.0, 24, 16)


def test_specialize_off_is_mesa_equal(reference, hint):
    """One program for all lights: each light's kind from its uniforms, Mesa's pixels."""
    hint(specialize=False)
    compare(reference, lights8_scene, separate=True, spots=True, count=3)
    compare(reference, lights8_scene, local_viewer=False, count=8)
    compare(reference, one_light_scene, light=2, spot=True)
    compare(reference, two_side_scene, separate=True)


def test_specialize_off_shares_one_program_between_lights(reference, hint):
    """Specialised, a directional LIGHT0 and a spot LIGHT5 each get their program; not
    specialised, one program draws both."""
    compiled = lambda: harness._ctx.state.renderer.programs.compiled
    hint(specialize=True)
    compare(reference, one_light_scene, light=0)
    before = compiled()
    compare(reference, one_light_scene, light=5, spot=True)
    assert compiled() == before + 1
    hint(specialize=False)
    compare(reference, one_light_scene, light=1)
    before = compiled()
    compare(reference, one_light_scene, light=6, spot=True)
    assert compiled() == before
