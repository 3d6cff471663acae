"""Fixed-function lighting against Mesa: lights, materials, spotlights, colour
material, normals, two-sided lighting, queries and errors.

Scenes use immediate-mode meshes (a sphere of quad strips, a subdivided floor, an
open cylinder) so that they run on the EGL reference without GLUT.
"""
import math

import numpy as np
import pytest

import fixedgl
from fixedgl import lighting
from fixedgl.programs import lighting_key
from tests import harness
from tests.harness import compare, perspective_view

WHITE = (1.0, 1.0, 1.0, 1.0)


# ---- meshes ------------------------------------------------------------------

def sphere(gl, r=1.0, slices=24, stacks=16, normals=1.0, colors=None):
    """Quad strips from the south pole up; `normals` scales the normals; colors: None,
    "color" (a glColor per vertex, from its normal) or "material" (glMaterial's front
    ambient and diffuse, the same colour)."""
    for j in range(stacks):
        t0 = math.pi * j / stacks - math.pi / 2
        t1 = math.pi * (j + 1) / stacks - math.pi / 2
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(slices + 1):
            p = 2 * math.pi * i / slices
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                rgb = (0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 + 0.5 * z)
                if colors == "color":
                    gl.glColor3f(*rgb)
                elif colors == "material":
                    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, rgb + (1.0,))
                gl.glNormal3f(x * normals, y * normals, z * normals)
                gl.glVertex3f(r * x, r * y, r * z)
        gl.glEnd()


def floor(gl, half=3.0, n=30, y=0.0):
    """A subdivided square at height y, normal up."""
    step = 2 * half / n
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        x = -half + i * step
        for j in range(n):
            z = -half + j * step
            gl.glVertex3f(x, y, z)
            gl.glVertex3f(x, y, z + step)
            gl.glVertex3f(x + step, y, z + step)
            gl.glVertex3f(x + step, y, z)
    gl.glEnd()


def tube(gl, r=1.0, h=2.0, slices=20, stacks=6):
    """An open cylinder (outward normals), triangle strips: its inside shows back faces."""
    for j in range(stacks):
        y0, y1 = -h / 2 + h * j / stacks, -h / 2 + h * (j + 1) / stacks
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for i in range(slices + 1):
            p = 2 * math.pi * i / slices
            c, s = math.cos(p), math.sin(p)
            gl.glNormal3f(c, 0.0, s)
            gl.glVertex3f(r * c, y1, r * s)
            gl.glVertex3f(r * c, y0, r * s)
        gl.glEnd()


def camera(gl, eye=(0.0, 3.0, 8.0), fovy=40.0):
    perspective_view(gl, eye, fovy, 50.0, (0.1, 0.1, 0.15))


# ---- the course demos' scenes ------------------------------------------------------

def placement_scene(gl, placement, angle=30.0):
    """Teapot.cpp with a sphere: the light fixed in the scene, on the object or on the camera."""
    grey = (0.2, 0.2, 0.2, 1.0)
    gl.glClearColor(1.0, 1.0, 1.0, 1.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, grey)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, WHITE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, WHITE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, WHITE)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-5.0, 5.0, -5.0, 5.0, 10.0, 1000.0)
    lpos = (5.0, 5.0, 5.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if placement == 2:
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, lpos)
    gl.gluLookAt(0, 4, 12, 0, 0, 0, 0, 1, 0)
    if placement == 0:
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, lpos)
    gl.glRotatef(angle, 0, 1, 0)
    if placement == 1:
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, lpos)
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glScalef(2.4, 1.6, 2.4)       # a squat body: NORMALIZE matters
    sphere(gl, 1.0, 32, 20)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)


@pytest.mark.parametrize("placement", [0, 1, 2], ids=["scene", "object", "camera"])
@pytest.mark.parametrize("angle", [30.0, -65.0])
def test_light_placement(reference, placement, angle):
    compare(reference, placement_scene, placement=placement, angle=angle)


def test_light_placements_differ(reference):
    """The three placements give three different pictures (the light is not re-transformed)."""
    images = [compare(reference, placement_scene, placement=p)[0] for p in range(3)]
    for a, b in [(0, 1), (0, 2), (1, 2)]:
        assert np.abs(images[a].astype(int) - images[b].astype(int)).max() > 40


def spot_scene(gl, cutoff, exponent, n=36, half=3.5, eye=(0.0, 9.0, 9.0), fovy=50.0):
    """Spotlight.cpp: a spotlight straight down on a subdivided floor."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, WHITE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, WHITE)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    camera(gl, eye, fovy)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 10.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, -1.0, 0.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION)
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF)
    gl.glColor3f(0.8, 0.8, 0.8)
    floor(gl, half, n)


@pytest.mark.parametrize("cutoff", [8.0, 15.0])
@pytest.mark.parametrize("exponent", [2.0, 50.0, 100.0])
def test_spotlight(reference, cutoff, exponent):
    compare(reference, spot_scene, cutoff=cutoff, exponent=exponent)


@pytest.mark.parametrize("cutoff,exponent", [(15.0, 2.0), (8.0, 100.0)])
def test_spotlight_demo_camera(reference, cutoff, exponent):
    """Spotlight.cpp's own camera and 40 x 40 floor, which runs out of the view (clipped)."""
    compare(reference, spot_scene, size=(160, 160), cutoff=cutoff, exponent=exponent, n=50, half=20.0,
            eye=(0.0, 12.0, 18.0), fovy=60.0)


def test_spotlight_on_one_quad_stays_dark(reference):
    """Per-vertex lighting: a spot that misses the corners of one big quad is not seen."""
    ours, _ = compare(reference, spot_scene, cutoff=15.0, exponent=2.0, n=1)
    lit, _ = compare(reference, spot_scene, cutoff=15.0, exponent=2.0, n=40)
    centre = (slice(54, 74), slice(54, 74))
    assert int(ours[centre][..., :3].max()) < int(lit[centre][..., :3].max()) - 100


def shininess_scene(gl, values=(0.0, 5.0, 20.0, 50.0, 128.0), spot=False):
    """Shininess.cpp: a row of spheres from dull to sharp."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl, (0.0, 0.0, 12.0), 40.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-3.0, 4.0, 6.0, 1.0))
    if spot:
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 40.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (3.0, -4.0, -6.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.3, 0.8, 1.0))
    for k, s in enumerate(values):
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, s)
        gl.glPushMatrix()
        gl.glTranslatef(-4.0 + 2.0 * k, 0.0, 0.0)
        sphere(gl, 0.9, 20, 14)
        gl.glPopMatrix()
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)


def test_shininess_row(reference):
    compare(reference, shininess_scene, size=(200, 80))


@pytest.mark.parametrize("spot", [False, True], ids=["plain", "spot"])
def test_shininess_zero(reference, spot):
    """Shininess 0: Mesa's specular is 1 wherever n.L > 0 (and its LIT quirk with a spot)."""
    compare(reference, shininess_scene, values=(0.0,), spot=spot)


def color_material_scene(gl, face, mode, enable=True, lit=True, two_side=False):
    """colour material on a lit sphere, per-vertex colours; glMaterial on every term."""
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    camera(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-3.0, -1.0, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.6, 0.2, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, (0.1, 0.0, 0.3, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.5, 0.5, 0.9, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    for f, c in (("GL_FRONT", 0.2), ("GL_BACK", 0.5)):
        gl.glMaterialfv(getattr(gl, f), gl.GL_AMBIENT, (c, 0.1, 0.1, 1.0))
        gl.glMaterialfv(getattr(gl, f), gl.GL_DIFFUSE, (0.1, c, 0.3, 0.7))
        gl.glMaterialfv(getattr(gl, f), gl.GL_SPECULAR, (0.4, 0.4, c, 1.0))
        gl.glMaterialfv(getattr(gl, f), gl.GL_EMISSION, (0.0, 0.05, c / 4, 1.0))
        gl.glMaterialf(getattr(gl, f), gl.GL_SHININESS, 20.0)
    gl.glColorMaterial(getattr(gl, face), getattr(gl, mode))
    if enable:
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor4f(0.9, 0.1, 0.2, 0.5)
    gl.glGetMaterialfv(gl.GL_FRONT, getattr(gl, "GL_DIFFUSE" if mode == "GL_AMBIENT_AND_DIFFUSE" else mode))
    gl.glGetMaterialfv(gl.GL_BACK, gl.GL_AMBIENT)
    gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_FACE)
    gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER)
    for j in range(10):
        t0, t1 = math.pi * j / 10 - math.pi / 2, math.pi * (j + 1) / 10 - math.pi / 2
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(17):
            p = 2 * math.pi * i / 16
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 + 0.5 * z)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(1.8 * x, 1.8 * y, 1.8 * z)
        gl.glEnd()
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    # the material keeps the last colour; glColor no longer shows with lighting on
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glGetMaterialfv(gl.GL_BACK, gl.GL_SPECULAR)
    gl.glPushMatrix()
    gl.glTranslatef(2.0, 1.5, 0.0)
    sphere(gl, 0.6, 12, 8)
    gl.glPopMatrix()


CM_MODES = ["GL_AMBIENT_AND_DIFFUSE", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"]


@pytest.mark.parametrize("mode", CM_MODES)
@pytest.mark.parametrize("face", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
def test_color_material(reference, face, mode):
    compare(reference, color_material_scene, face=face, mode=mode)


@pytest.mark.parametrize("face", ["GL_FRONT_AND_BACK", "GL_FRONT"])
def test_color_material_two_sided(reference, face):
    compare(reference, color_material_scene, face=face, mode="GL_AMBIENT_AND_DIFFUSE", two_side=True)


@pytest.mark.parametrize("enable,lit", [(False, True), (True, False), (False, False)],
                         ids=["glColor-ignored", "unlit-tracks", "unlit"])
def test_color_without_color_material(reference, enable, lit):
    """Lighting on, colour material off: glColor is ignored; lighting off: glColor as is."""
    compare(reference, color_material_scene, face="GL_FRONT", mode="GL_DIFFUSE", enable=enable, lit=lit)


# ---- many lights, attenuation, local viewer ----------------------------------------

LIGHTS8 = [((3.0, 2.0, 4.0, 1.0), (1.0, 0.2, 0.2)), ((-3.0, 2.0, 3.0, 1.0), (0.2, 1.0, 0.2)),
           ((0.0, -3.0, 3.0, 1.0), (0.2, 0.2, 1.0)), ((0.0, 4.0, -1.0, 1.0), (0.8, 0.8, 0.2)),
           ((1.0, 1.0, 1.0, 0.0), (0.3, 0.3, 0.3)), ((4.0, -2.0, 1.0, 2.0), (0.6, 0.1, 0.6)),
           ((-2.0, -2.0, 5.0, 1.0), (0.1, 0.6, 0.6)), ((-1.0, 0.5, 0.2, 0.0), (0.4, 0.2, 0.1))]


def lights8_scene(gl, local_viewer=True, attenuation=True, separate=False, spots=False, count=8):
    gl.glEnable(gl.GL_LIGHTING)
    camera(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local_viewer))
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    for i, (pos, col) in enumerate(LIGHTS8[:count]):
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, pos)
        gl.glLightfv(light, gl.GL_DIFFUSE, col + (1.0,))
        gl.glLightfv(light, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        gl.glLightfv(light, gl.GL_AMBIENT, (0.02 * i, 0.01, 0.0, 1.0))
        if attenuation:
            gl.glLightf(light, gl.GL_CONSTANT_ATTENUATION, 0.5 + 0.1 * i)
            gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, 0.05 * (i % 3))
            gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, 0.02 * (i % 2))
        if spots and i % 2 == 0:
            gl.glLightfv(light, gl.GL_SPOT_DIRECTION, tuple(-c for c in pos[:3]))
            gl.glLightf(light, gl.GL_SPOT_CUTOFF, 25.0 + 5 * i)
            gl.glLightf(light, gl.GL_SPOT_EXPONENT, 4.0 * i)
        gl.glGetLightfv(light, gl.GL_POSITION)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    gl.glRotatef(20.0, 0.3, 1.0, 0.0)
    sphere(gl, 2.0, 36, 24)
    gl.glGetLightfv(gl.GL_LIGHT5, gl.GL_QUADRATIC_ATTENUATION)


@pytest.mark.parametrize("local_viewer", [True, False], ids=["local", "infinite"])
@pytest.mark.parametrize("attenuation", [True, False], ids=["att", "noatt"])
def test_eight_lights(reference, local_viewer, attenuation):
    compare(reference, lights8_scene, local_viewer=local_viewer, attenuation=attenuation)


def test_eight_lights_separate_specular_spots(reference):
    compare(reference, lights8_scene, separate=True, spots=True)


@pytest.mark.parametrize("count", [1, 3])
def test_separate_specular(reference, count):
    compare(reference, lights8_scene, separate=True, local_viewer=False, count=count)


# ---- two-sided lighting, shading ------------------------------------------------------

def two_side_scene(gl, two_side=True, shade="GL_SMOOTH", polygon_mode="GL_FILL", separate=False):
    """An open tube seen from above: the inside shows back faces (their own material, -n)."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl, (0.0, 5.0, 3.5))
    gl.glShadeModel(getattr(gl, shade))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 4.0, 2.0, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.6, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.5, 0.9, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialf(gl.GL_BACK, gl.GL_SHININESS, 10.0)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 60.0)
    gl.glGetMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE)
    if polygon_mode == "GL_FILL":
        tube(gl, 1.2, 2.0)


@pytest.mark.parametrize("two_side", [True, False], ids=["two-side", "one-side"])
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_two_sided(reference, two_side, shade):
    compare(reference, two_side_scene, two_side=two_side, shade=shade)


def test_two_sided_separate_specular(reference):
    compare(reference, two_side_scene, separate=True)


def cards_scene(gl, polygon_mode="GL_LINE"):
    """Separate cards turned to show their front or their back, in polygon mode LINE or
    POINT: lines and points of back faces take the back colour. (Separate: edges that a
    front and a back face share tie in depth, and which one wins depends on draw order.)"""
    two_side_scene(gl, polygon_mode=polygon_mode)
    for k in range(6):
        gl.glPushMatrix()
        gl.glTranslatef(-1.75 + 0.7 * k, 0.0, 0.0)
        gl.glRotatef(-75.0 + 30.0 * k, 0.0, 1.0, 0.0)
        gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.4, -0.9), (0.4, -0.9), (0.4, 0.9), (-0.4, 0.9)):
            gl.glNormal3f(0.3 * x, 0.2 * y, 1.0)
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        gl.glPopMatrix()


@pytest.mark.parametrize("polygon_mode", ["GL_LINE", "GL_POINT"])
def test_two_sided_polygon_modes(reference, polygon_mode):
    """GL_POINT: Mesa clips the polygon first and draws the vertex its clipper adds (at
    x = 0) as a point too, in the interpolated lit colour (renderer._clip_unfilled)."""
    compare(reference, cards_scene, polygon_mode=polygon_mode)


def flat_scene(gl):
    """Flat shading takes the provoking vertex's lit colour."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glShadeModel(gl.GL_FLAT)
    camera(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 12.0)
    sphere(gl, 2.0, 16, 10)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(6):
        a = 2 * math.pi * k / 6
        gl.glNormal3f(math.cos(a), math.sin(a), 0.5)
        gl.glVertex3f(2.5 * math.cos(a), 2.5 * math.sin(a), 1.0)
    gl.glEnd()


def test_flat_shading(reference):
    compare(reference, flat_scene)


# ---- normals ------------------------------------------------------------------------

def normals_scene(gl, normalize=False, rescale=False, scale=(1.0, 1.0, 1.0), normal_length=1.0):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 25.0)
    if normalize:
        gl.glEnable(gl.GL_NORMALIZE)
    if rescale:
        gl.glEnable(gl.GL_RESCALE_NORMAL)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    gl.glScalef(*scale)
    sphere(gl, 1.0, 28, 18, normal_length)


@pytest.mark.parametrize("normalize", [False, True], ids=["raw", "normalize"])
@pytest.mark.parametrize("scale", [(2.0, 0.6, 1.2), (1.7, 1.7, 1.7), (1.0, 1.0, 1.0)],
                         ids=["nonuniform", "uniform", "none"])
def test_normals_under_scale(reference, normalize, scale):
    compare(reference, normals_scene, normalize=normalize, scale=scale)


@pytest.mark.parametrize("normal_length", [1.0, 0.5])
def test_rescale_normal(reference, normal_length):
    compare(reference, normals_scene, rescale=True, scale=(1.6, 1.6, 1.6), normal_length=normal_length)


def test_normalize_short_normals(reference):
    compare(reference, normals_scene, normalize=True, normal_length=0.3)


# ---- edge cases -----------------------------------------------------------------------

def spot90_scene(gl, cutoff=90.0, exponent=128.0):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl, (0.0, 7.0, 7.0), 60.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 1.5, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.3, -1.0, 0.2))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    floor(gl, 4.0, 40)
    floor(gl, 1.5, 10, y=2.0)        # above the light: outside a 90 degree cone


@pytest.mark.parametrize("cutoff,exponent", [(90.0, 128.0), (90.0, 0.0), (0.0, 0.0), (45.0, 1.0)])
def test_spot_cutoff_limits(reference, cutoff, exponent):
    compare(reference, spot90_scene, cutoff=cutoff, exponent=exponent)


def light_at_vertex_scene(gl, attenuation=0.0):
    """A positional light exactly at a vertex of the floor (VP = 0 there)."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl, (0.0, 6.0, 6.0), 60.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.4, 0.0, -0.6, 1.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, attenuation)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0)
    floor(gl, 3.0, 15)


@pytest.mark.parametrize("attenuation", [0.0, 0.5])
def test_light_at_a_vertex(reference, attenuation):
    compare(reference, light_at_vertex_scene, attenuation=attenuation)


def shadow_matrix(light, plane):
    """The planar shadow matrix (column major): projects onto `plane` from `light`."""
    d = sum(p * l for p, l in zip(plane, light))
    m = [[(d if r == c else 0.0) - light[r] * plane[c] for c in range(4)] for r in range(4)]
    return [m[r][c] for c in range(4) for r in range(4)]


def singular_scene(gl, kind, normalize=True):
    """Lighting under a singular modelview: Mesa's inverse is then the identity."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    if normalize:
        gl.glEnable(gl.GL_NORMALIZE)
    camera(gl, (0.0, 4.0, 9.0), 50.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-3.0, 10.0, 3.0, 1.0))
    gl.glColor3f(0.3, 0.8, 0.3)
    floor(gl, 2.5, 10, y=-1.0)
    gl.glColor3f(0.9, 0.2, 0.2)
    sphere(gl, 1.0, 16, 10)
    gl.glPushMatrix()
    if kind == "shadow":      # as the course's Shadow.cpp, after the camera
        gl.glTranslatef(0.0, 0.01, 0.0)
        gl.glMultMatrixf(shadow_matrix((-3.0, 10.0, 3.0, 1.0), (0.0, 1.0, 0.0, 1.0)))
    elif kind == "shadow-only":
        gl.glLoadMatrixf(shadow_matrix((-3.0, 10.0, 3.0, 1.0), (0.0, 1.0, 0.0, 1.0)))
        gl.glTranslatef(0.0, 0.0, -10.0)
    else:
        gl.glScalef(1.0, 0.0, 1.0)
    gl.glColor3f(0.2, 0.2, 0.2)
    sphere(gl, 1.0, 16, 10)
    gl.glPopMatrix()


@pytest.mark.parametrize("kind", ["shadow", "shadow-only", "flatten"])
@pytest.mark.parametrize("normalize", [True, False], ids=["normalize", "raw"])
def test_singular_modelview(reference, kind, normalize):
    """camera x shadow is singular only up to rounding: Mesa's float32 Gaussian elimination
    finds a tiny pivot and a huge inverse whose sign depends on each rounding."""
    compare(reference, singular_scene, kind=kind, normalize=normalize)


def test_no_nan_from_bad_data():
    """Singular and non-finite matrices and values give finite uniforms, never a raise."""
    state = fixedgl.state.State()
    for m in (np.zeros((4, 4), np.float32), np.full((4, 4), np.nan, np.float32),
              np.diag([1e30, 1e-30, 1.0, 1.0]).astype(np.float32)):
        rows, scale = lighting._normal_matrix(m)
        assert np.isfinite(np.frombuffer(rows, np.float32)).all() and math.isfinite(scale)
    light = state.light
    light.set_light(fixedgl.GL.GL_LIGHT0, fixedgl.GL.GL_POSITION, (np.inf, np.nan, 1.0, 1.0))
    light.set_light(fixedgl.GL.GL_LIGHT0, fixedgl.GL.GL_DIFFUSE, (np.nan, 1e38, 1.0, 1.0))
    for data in light._pack((True,) * 8):
        assert np.isfinite(np.frombuffer(data, np.float32)).all()


# ---- glMaterial between glBegin and glEnd ----------------------------------------------

def material_in_begin_scene(gl, shininess=False):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 3.0, 2.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)   # one strip, a material per column
    for i in range(13):
        x = -3.0 + 0.5 * i
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2 + 0.06 * i, 0.8 - 0.05 * i, 0.3, 1.0))
        if shininess:
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5.0 * i)
        for z in (1.0, -1.0):
            gl.glNormal3f(0.2 * x, 1.0, 0.3 * z)
            gl.glVertex3f(x, 0.0, z)
    gl.glEnd()
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glBegin(gl.GL_QUADS)            # keeps the last material
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((-1.0, 1.2), (1.0, 1.2), (1.0, 2.2), (-1.0, 2.2)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.0, 0.3, 1.0))
    sphere(gl, 0.5, 10, 6)


@pytest.mark.parametrize("shininess", [False, True])
def test_material_between_begin_end(reference, shininess):
    compare(reference, material_in_begin_scene, shininess=shininess)


# ---- queries and errors ------------------------------------------------------------------

def queries_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for i in (0, 1, 7):
        light = gl.GL_LIGHT0 + i
        for pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION",
                      "GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION",
                      "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"):
            gl.glGetLightfv(light, getattr(gl, pname))
            gl.glGetLightiv(light, getattr(gl, pname))
    for face in ("GL_FRONT", "GL_BACK"):
        for pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS"):
            gl.glGetMaterialfv(getattr(gl, face), getattr(gl, pname))
            gl.glGetMaterialiv(getattr(gl, face), getattr(gl, pname))
    for pname in ("GL_LIGHT_MODEL_AMBIENT", "GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE",
                  "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_COLOR_MATERIAL_FACE", "GL_COLOR_MATERIAL_PARAMETER",
                  "GL_LIGHTING", "GL_LIGHT3", "GL_COLOR_MATERIAL", "GL_NORMALIZE", "GL_RESCALE_NORMAL"):
        gl.glGetFloatv(getattr(gl, pname))
    # positions and directions are kept in eye space, as at the call, positional not divided
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glScalef(2.0, 1.0, 0.5)
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (1.0, 2.0, 3.0, 2.0))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_SPOT_DIRECTION, (0.0, 0.0, -3.0))
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, (1.0, 1.0, 0.0, 0.0))
    gl.glLoadIdentity()
    for pname in (gl.GL_POSITION, gl.GL_SPOT_DIRECTION):
        gl.glGetLightfv(gl.GL_LIGHT2, pname)
        gl.glGetLightiv(gl.GL_LIGHT2, pname)
    gl.glGetLightfv(gl.GL_LIGHT3, gl.GL_POSITION)
    # integer forms
    gl.glLightiv(gl.GL_LIGHT4, gl.GL_DIFFUSE, (2147483647, 0, -2147483647, 1000000000))
    gl.glLighti(gl.GL_LIGHT4, gl.GL_SPOT_CUTOFF, 45)
    gl.glLightiv(gl.GL_LIGHT4, gl.GL_POSITION, (1, 2, 3, 1))
    gl.glLightModeliv(gl.GL_LIGHT_MODEL_AMBIENT, (1073741823, 0, 2147483647, 2147483647))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glMaterialiv(gl.GL_BACK, gl.GL_EMISSION, (214748364, 0, 0, 2147483647))
    gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, 17)
    gl.glLightfv(gl.GL_LIGHT4, gl.GL_AMBIENT, (2.0, -3.0, 0.5, 1.0))
    gl.glMaterialf(gl.GL_BACK, gl.GL_SHININESS, 10.6)
    gl.glLightModelf(gl.GL_LIGHT_MODEL_TWO_SIDE, 0.5)
    gl.glLightf(gl.GL_LIGHT5, gl.GL_POSITION, 3.0)      # Mesa takes (3, 0, 0, 0)
    for pname in (gl.GL_DIFFUSE, gl.GL_AMBIENT, gl.GL_SPOT_CUTOFF, gl.GL_POSITION):
        gl.glGetLightfv(gl.GL_LIGHT4, pname)
        gl.glGetLightiv(gl.GL_LIGHT4, pname)
    gl.glGetLightfv(gl.GL_LIGHT5, gl.GL_POSITION)
    gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT)
    gl.glGetFloatv(gl.GL_LIGHT_MODEL_COLOR_CONTROL)
    gl.glGetFloatv(gl.GL_LIGHT_MODEL_TWO_SIDE)
    gl.glGetMaterialfv(gl.GL_BACK, gl.GL_EMISSION)
    gl.glGetMaterialiv(gl.GL_BACK, gl.GL_SHININESS)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_COLOR_INDEXES)


def test_queries(reference):
    compare(reference, queries_scene)


BAD_CALLS = [
    ("glLightf", ("GL_LIGHT0", "GL_SPOT_CUTOFF", 91.0)), ("glLightf", ("GL_LIGHT0", "GL_SPOT_CUTOFF", -1.0)),
    ("glLightf", ("GL_LIGHT0", "GL_SPOT_CUTOFF", 179.0)), ("glLightf", ("GL_LIGHT1", "GL_SPOT_EXPONENT", 129.0)),
    ("glLightf", ("GL_LIGHT1", "GL_SPOT_EXPONENT", -0.5)),
    ("glLightf", ("GL_LIGHT2", "GL_CONSTANT_ATTENUATION", -1.0)),
    ("glLightf", ("GL_LIGHT2", "GL_LINEAR_ATTENUATION", -0.1)),
    ("glLightf", ("GL_LIGHT2", "GL_QUADRATIC_ATTENUATION", -2.0)),
    ("glLightfv", (0x4008, "GL_DIFFUSE", (1.0, 0.0, 0.0, 1.0))),
    ("glLightfv", ("GL_LIGHT0", "GL_EMISSION", (1.0, 0.0, 0.0, 1.0))),
    ("glLightfv", ("GL_LIGHT0", "GL_SHININESS", (1.0,))),
    ("glLightModelf", ("GL_LIGHT_MODEL_COLOR_CONTROL", 5.0)), ("glLightModelf", ("GL_SHININESS", 1.0)),
    ("glMaterialf", ("GL_FRONT", "GL_SHININESS", 128.5)), ("glMaterialf", ("GL_BACK", "GL_SHININESS", -1.0)),
    ("glMaterialfv", ("GL_FRONT", "GL_POSITION", (1.0, 1.0, 1.0, 1.0))),
    ("glMaterialfv", ("GL_LEFT", "GL_DIFFUSE", (1.0, 1.0, 1.0, 1.0))),
    ("glColorMaterial", ("GL_FRONT", "GL_SHININESS")), ("glColorMaterial", ("GL_LEFT", "GL_DIFFUSE")),
    ("glColorMaterial", ("GL_FRONT", "GL_POSITION")),
    ("glGetLightfv", ("GL_LIGHT0", "GL_EMISSION")), ("glGetLightfv", (0x4008, "GL_DIFFUSE")),
    ("glGetMaterialfv", ("GL_FRONT_AND_BACK", "GL_DIFFUSE")), ("glGetMaterialfv", ("GL_FRONT", "GL_POSITION")),
]


def _arg(gl, a):
    return getattr(gl, a) if isinstance(a, str) else a


def errors_scene(gl, calls=tuple(range(len(BAD_CALLS)))):
    """Each bad call gives Mesa's error and changes nothing; the scene then draws with the
    state as it was (a spot of cutoff 30, exponent 10, on a floor)."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl, (0.0, 6.0, 6.0), 60.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 3.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, -1.0, 0.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 10.0)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    for k in calls:
        name, args = BAD_CALLS[k]
        getattr(gl, name)(*(_arg(gl, a) for a in args))
        gl.glGetError()
    for pname in ("GL_SPOT_CUTOFF", "GL_SPOT_EXPONENT", "GL_CONSTANT_ATTENUATION"):
        gl.glGetLightfv(gl.GL_LIGHT0, getattr(gl, pname))
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)
    gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL)
    floor(gl, 3.0, 24)


def test_bad_values_and_enums(reference):
    compare(reference, errors_scene)


def inside_begin_scene(gl):
    """Light, light model and colour material calls between glBegin and glEnd are
    GL_INVALID_OPERATION; glMaterial is allowed there."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))
    gl.glLightModelf(gl.GL_LIGHT_MODEL_TWO_SIDE, 1.0)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glVertex3f(-2.0, -1.0, 0.0)
    gl.glVertex3f(2.0, -1.0, 0.0)
    gl.glVertex3f(0.0, 2.0, 0.0)
    gl.glEnd()
    gl.glGetError()
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE)
    gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)


def test_calls_between_begin_end(reference):
    compare(reference, inside_begin_scene)


# ---- programs are cached by key --------------------------------------------------------

def key_scene(gl, variant=0):
    """Variants 0-2 differ only in colours, positions, directions, matrices and shininess
    (not 0): one key. Variant 3 adds a light."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT2)
    camera(gl, (variant, 3.0, 8.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0 + variant, 2.0, 3.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 0.5 * variant, 0.2, 1.0))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (-1.0, 1.0, variant, 0.0))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_SPOT_DIRECTION, (0.0, -1.0, -variant))
    gl.glLightf(gl.GL_LIGHT2, gl.GL_SPOT_CUTOFF, 30.0 + 10 * variant)
    gl.glLightf(gl.GL_LIGHT2, gl.GL_SPOT_EXPONENT, 2.0 * variant)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1 * variant, 0.2, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5 + 0.1 * variant, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0 + 30 * variant)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3 * variant, 0.6, 0.2, 1.0))
    if variant == 3:
        gl.glEnable(gl.GL_LIGHT5)
    gl.glRotatef(17.0 * variant, 0.0, 1.0, 0.0)
    sphere(gl, 1.5, 16, 10)


def test_state_change_keeping_the_key_compiles_nothing(reference):
    compare(reference, key_scene, variant=0)
    programs = harness._ctx.state.renderer.programs
    before = programs.compiled
    for variant in (1, 2):
        compare(reference, key_scene, variant=variant)
    assert programs.compiled == before
    compare(reference, key_scene, variant=3)
    assert programs.compiled == before + 1


def test_key_names_only_what_the_scene_needs():
    state = fixedgl.state.State()
    GL = fixedgl.GL
    assert lighting_key(state) is None
    state.enable(GL.GL_LIGHTING, True)
    state.enable(GL.GL_LIGHT3, True)
    k = lighting_key(state)
    assert k.lights == ((3, False, False, False),)
    assert not (k.local_viewer or k.two_side or k.separate_specular or k.color_material or k.normalize
                or k.rescale_normal or k.vertex_material)
    assert k.shininess_zero
    state.light.set_light(GL.GL_LIGHT3, GL.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    state.light.set_light(GL.GL_LIGHT3, GL.GL_SPOT_CUTOFF, (20.0,))
    state.light.set_light(GL.GL_LIGHT3, GL.GL_LINEAR_ATTENUATION, (0.5,))
    state.enable(GL.GL_COLOR_MATERIAL, True)
    assert lighting_key(state).lights == ((3, True, True, True),)
    assert lighting_key(state).lights[0].spot
    assert lighting_key(state).color_material == ((0, 0), (0, 1), (1, 0), (1, 1))
    old = fixedgl.hint(specialize=False)
    try:
        k = lighting_key(state)
        assert k.lights == tuple((i, True, True, True) for i in range(8)) and k.light_flags
    finally:
        fixedgl.hint(**old)
