"""GLUT shapes and GLU quadrics, pixel for pixel against real freeglut and libGLU on Mesa.

Each scene runs on Mesa's fixed function through PyOpenGL with the real freeglut
and libGLU (the glut_reference fixture: needs an X display, e.g. Xvfb) and on
fixedgl; the harness asserts identical GL errors and queries and images within
the project's target (99.9% of pixels within 1 level, none beyond 2).
"""
import pytest

import fixedgl
import fixedgl.GLUT
from tests.harness import compare, perspective_view

HAS_LIGHTING = hasattr(fixedgl.GL, "glLightfv")
needs_lighting = pytest.mark.skipif(not HAS_LIGHTING, reason="fixedgl.GL has no glLightfv yet (lighting not landed)")

# libGLU 9.0.2 never fills the normal caches it reads for GLU_FLAT with GLU_POINT or
# GLU_SILHOUETTE (gluSphere, gluCylinder): the reference lights stack garbage.
GLU_UNINITIALISED = "libGLU reads uninitialised normal caches for GLU_FLAT with GLU_POINT/GLU_SILHOUETTE"

SIZE = (128, 128)

# (name, args) for every freeglut shape, in small and large tessellations.
GLUT_SHAPES = [
    ("Cube", (1.3,)), ("Cube", (0.6,)),
    ("Sphere", (1.1, 6, 4)), ("Sphere", (1.1, 32, 24)),
    ("Cone", (0.9, 1.6, 5, 2)), ("Cone", (0.9, 1.6, 30, 12)),
    ("Torus", (0.25, 0.85, 4, 6)), ("Torus", (0.3, 0.8, 20, 36)),
    ("Cylinder", (0.8, 1.5, 5, 1)), ("Cylinder", (0.8, 1.5, 28, 6)),
    ("Octahedron", ()), ("Tetrahedron", ()), ("Icosahedron", ()),
    ("Dodecahedron", ()), ("RhombicDodecahedron", ()),
    ("SierpinskiSponge", (0, (0.0, 0.0, 0.0), 1.2)), ("SierpinskiSponge", (3, (0.1, -0.1, 0.0), 1.4)),
    ("Teapot", (1.0,)),
]


def _id(v):
    return "-".join(str(x) for x in v) if isinstance(v, tuple) else str(v)


def sync_teapot(reference, name, size):
    """freeglut computes teapot normals once per process, at the size of the first
    teapot drawn (fixedgl mirrors it in GLUT._first_teapot). The reference worker
    lives for the session while other tests may draw teapots in this process, so
    give fixedgl the reference's first size before each comparison."""
    seen = reference.__dict__.setdefault("first_teapot", {})
    fixedgl.GLUT._first_teapot[name] = seen.setdefault(name, float(size))


# ---- scene pieces ---------------------------------------------------------------

def view(gl, clear=(0.1, 0.12, 0.15), eye=(2.2, 2.6, 5.0), fovy=36.0):
    perspective_view(gl, eye, fovy, 20.0, clear)


def raster_modes(gl, cull=None, front_face=None, polygon_mode=None, shade=None,
                 line_width=None, point_size=None):
    """Raster state by enum name; polygon_mode is (face, mode) or a list of them."""
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, cull))
    if front_face:
        gl.glFrontFace(getattr(gl, front_face))
    if polygon_mode:
        for face, mode in ([polygon_mode] if isinstance(polygon_mode[0], str) else polygon_mode):
            gl.glPolygonMode(getattr(gl, face), getattr(gl, mode))
    if shade:
        gl.glShadeModel(getattr(gl, shade))
    if line_width:
        gl.glLineWidth(line_width)
    if point_size:
        gl.glPointSize(point_size)


def queries(gl):
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glGetError()


def glut_shape(gl, name, args, solid=True):
    getattr(gl, ("glutSolid" if solid else "glutWire") + name)(*args)


# ---- unlit GLUT shapes ------------------------------------------------------------

def glut_scene(gl, name, args, solid=True, second=True, **modes):
    """The shape in orange, and (solid) a shifted copy in blue whose intersection
    with the first exercises depth; a wire shape runs through a solid sphere."""
    view(gl)
    raster_modes(gl, **modes)
    gl.glNormal3f(0.0, 0.6, 0.8)
    if not solid and second:
        gl.glColor3f(0.3, 0.5, 0.9)
        gl.glutSolidSphere(0.55, 14, 10)
    gl.glColor3f(0.95, 0.6, 0.2)
    glut_shape(gl, name, args, solid)
    if solid and second:
        gl.glPushMatrix()
        gl.glTranslatef(0.45, 0.3, 0.35)
        gl.glColor3f(0.3, 0.5, 0.9)
        glut_shape(gl, name, args, solid)
        gl.glPopMatrix()
    queries(gl)


def _compare_glut(ref, name, args, solid=True, **kw):
    if name == "Teapot":
        sync_teapot(ref, "glutSolidTeapot" if solid else "glutWireTeapot", args[0])
    return compare(ref, glut_scene, size=SIZE, name=name, args=args, solid=solid, **kw)


@pytest.mark.parametrize("solid", [True, False], ids=["solid", "wire"])
@pytest.mark.parametrize("name,args", GLUT_SHAPES, ids=[f"{n}-{_id(a)}" for n, a in GLUT_SHAPES])
def test_glut_shape(glut_reference, name, args, solid):
    _compare_glut(glut_reference, name, args, solid)


POLYGON_MODES = {
    "line": ("GL_FRONT_AND_BACK", "GL_LINE"),
    "point": ("GL_FRONT_AND_BACK", "GL_POINT"),
    "front-line": [("GL_FRONT", "GL_LINE"), ("GL_BACK", "GL_FILL")],
    "back-line": [("GL_FRONT", "GL_FILL"), ("GL_BACK", "GL_LINE")],
}


@pytest.mark.parametrize("mode", list(POLYGON_MODES))
@pytest.mark.parametrize("name,args", [("Cube", (1.3,)), ("Sphere", (1.1, 10, 7)), ("Cone", (0.9, 1.6, 8, 3)),
                                       ("Torus", (0.3, 0.8, 8, 12)), ("Cylinder", (0.8, 1.5, 7, 2)),
                                       ("Icosahedron", ()), ("Dodecahedron", ()), ("Teapot", (1.0,))],
                         ids=lambda v: _id(v))
def test_glut_polygon_mode(glut_reference, name, args, mode):
    """glPolygonMode on solids: facing is decided per triangle (the teapot's are clockwise)."""
    _compare_glut(glut_reference, name, args, polygon_mode=POLYGON_MODES[mode], second=False)


@pytest.mark.parametrize("polygon_mode", [None, "line"])
@pytest.mark.parametrize("front_face", [None, "GL_CW"])
@pytest.mark.parametrize("cull", ["GL_BACK", "GL_FRONT", "GL_FRONT_AND_BACK"])
def test_teapot_culling(glut_reference, cull, front_face, polygon_mode):
    """The teapot winds clockwise: GL_BACK culling under GL_CCW shows its inside."""
    _compare_glut(glut_reference, "Teapot", (1.0,), cull=cull, front_face=front_face, second=False,
                  polygon_mode=POLYGON_MODES.get(polygon_mode))


@pytest.mark.parametrize("name,args", [("Cube", (1.3,)), ("Sphere", (1.1, 12, 8)), ("Cone", (0.9, 1.6, 10, 3)),
                                       ("Torus", (0.3, 0.8, 10, 14)), ("Cylinder", (0.8, 1.5, 9, 2)),
                                       ("Octahedron", ()), ("Tetrahedron", ()), ("Icosahedron", ()),
                                       ("Dodecahedron", ()), ("RhombicDodecahedron", ())],
                         ids=lambda v: _id(v))
@pytest.mark.parametrize("cull", ["GL_BACK", "GL_FRONT"])
def test_glut_culling(glut_reference, name, args, cull):
    """The other solids wind counter-clockwise seen from outside."""
    _compare_glut(glut_reference, name, args, cull=cull, second=False)


@pytest.mark.parametrize("width", [2.0, 3.0])
@pytest.mark.parametrize("name,args", [("Cube", (1.3,)), ("Sphere", (1.1, 10, 7)), ("Teapot", (1.0,))],
                         ids=lambda v: _id(v))
def test_glut_wide_lines(glut_reference, name, args, width):
    _compare_glut(glut_reference, name, args, solid=False, line_width=width)


@pytest.mark.parametrize("size", [1.0, 3.0])
def test_glut_polygon_mode_points(glut_reference, size):
    _compare_glut(glut_reference, "Sphere", (1.1, 12, 8), polygon_mode=POLYGON_MODES["point"],
                  point_size=size, second=False)


EDGE_SHAPES = [("Sphere", (1.1, 0, 5)), ("Sphere", (1.1, 1, 5)), ("Sphere", (1.1, 6, 1)), ("Sphere", (1.1, 2, 2)),
               ("Cone", (0.9, 1.6, 6, 0)), ("Cone", (0.9, 1.6, 1, 3)), ("Cone", (0.9, -1.6, 8, 2)),
               ("Torus", (0.3, 0.8, 1, 8)), ("Torus", (0.3, 0.8, 8, 2)), ("Cylinder", (0.8, 1.5, 6, 0)),
               ("Cylinder", (-0.8, 1.5, 6, 2)), ("Cube", (-1.3,)), ("Cube", (0.0,)),
               ("SierpinskiSponge", (-1, (0.0, 0.0, 0.0), 1.0)), ("Teapot", (-1.0,))]


@pytest.mark.parametrize("solid", [True, False], ids=["solid", "wire"])
@pytest.mark.parametrize("name,args", EDGE_SHAPES, ids=[f"{n}-{_id(a)}" for n, a in EDGE_SHAPES])
def test_glut_shape_edge_parameters(glut_reference, name, args, solid):
    """Degenerate and negative parameters draw what freeglut draws (often nothing)."""
    _compare_glut(glut_reference, name, args, solid, cull="GL_BACK", second=False)


def two_teapots_scene(gl, sizes):
    """Teapots at several sizes in one frame: freeglut scales the vertices."""
    view(gl, eye=(0.5, 3.0, 7.0))
    gl.glColor3f(0.95, 0.6, 0.2)
    for i, s in enumerate(sizes):
        gl.glPushMatrix()
        gl.glTranslatef(-1.6 + 1.6 * i, 0.2 * i, 0)
        gl.glutSolidTeapot(s)
        gl.glColor3f(0.3, 0.5 + 0.2 * i, 0.9)
        gl.glPopMatrix()
    queries(gl)


def test_teapot_sizes(glut_reference):
    sizes = (0.8, 1.0, 0.5)
    sync_teapot(glut_reference, "glutSolidTeapot", sizes[0])
    compare(glut_reference, two_teapots_scene, size=SIZE, sizes=sizes)


def inside_begin_scene(gl, call, args):
    """A shape between glBegin and glEnd: GL_INVALID_OPERATION, drawn at glEnd's check."""
    view(gl)
    gl.glColor3f(1, 1, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-1, -1, 0)
    getattr(gl, call)(*args)
    gl.glVertex3f(1, -1, 0)
    gl.glVertex3f(0, 1, 0)
    gl.glEnd()
    gl.glGetError()


@pytest.mark.parametrize("call,args", [("glutSolidCube", (1.0,)), ("glutWireSphere", (1.0, 8, 6)),
                                       ("glutSolidTeapot", (1.0,))], ids=lambda v: _id(v))
def test_glut_shape_inside_begin_end(glut_reference, call, args):
    if "Teapot" in call:
        sync_teapot(glut_reference, call, 1.0)
    compare(glut_reference, inside_begin_scene, size=SIZE, call=call, args=args)


# ---- unlit GLU quadrics -------------------------------------------------------------

GLU_SHAPES = [
    ("gluSphere", (1.1, 5, 3)), ("gluSphere", (1.1, 30, 20)),
    ("gluCylinder", (0.8, 0.4, 1.6, 5, 2)), ("gluCylinder", (0.7, 0.7, 1.6, 28, 6)),
    ("gluCylinder", (0.0, 0.8, 1.5, 12, 3)),
    ("gluDisk", (0.0, 1.2, 6, 2)), ("gluDisk", (0.4, 1.2, 28, 4)),
    ("gluPartialDisk", (0.3, 1.2, 10, 3, 30.0, 220.0)), ("gluPartialDisk", (0.0, 1.2, 20, 2, 90.0, -135.0)),
]
GLU_STYLES = ["GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT"]


def glu_scene(gl, call, args, style="GLU_FILL", normals="GLU_SMOOTH", orientation="GLU_OUTSIDE",
              texture=False, light=None, **modes):
    """A quadric seen from an angle (cylinders tilted off the z axis); `light`: the
    arguments of lights() to light it."""
    view(gl)
    if light is not None:
        lights(gl, **light)
    raster_modes(gl, **modes)
    gl.glNormal3f(0.0, 0.6, 0.8)
    gl.glTexCoord2f(0.25, 0.75)
    q = gl.gluNewQuadric()
    gl.gluQuadricDrawStyle(q, getattr(gl, style))
    gl.gluQuadricNormals(q, getattr(gl, normals))
    gl.gluQuadricOrientation(q, getattr(gl, orientation))
    gl.gluQuadricTexture(q, texture)
    gl.glColor3f(0.95, 0.6, 0.2)
    gl.glPushMatrix()
    gl.glRotatef(-70, 1, 0.2, 0)
    if call == "gluCylinder":
        gl.glTranslatef(0, 0, -0.8)
    getattr(gl, call)(q, *args)
    gl.glPopMatrix()
    gl.gluDeleteQuadric(q)
    queries(gl)


@pytest.mark.parametrize("style", GLU_STYLES)
@pytest.mark.parametrize("call,args", GLU_SHAPES, ids=[f"{c}-{_id(a)}" for c, a in GLU_SHAPES])
def test_glu_quadric(glut_reference, call, args, style):
    compare(glut_reference, glu_scene, size=SIZE, call=call, args=args, style=style)


@pytest.mark.parametrize("texture", [False, True])
@pytest.mark.parametrize("normals", ["GLU_NONE", "GLU_FLAT", "GLU_SMOOTH"])
@pytest.mark.parametrize("call,args", [GLU_SHAPES[0], GLU_SHAPES[2], GLU_SHAPES[6], GLU_SHAPES[7]],
                         ids=lambda v: _id(v))
def test_glu_current_attributes(glut_reference, call, args, normals, texture):
    """Quadrics draw in immediate mode: the last glNormal/glTexCoord they give stays current."""
    compare(glut_reference, glu_scene, size=SIZE, call=call, args=args, normals=normals, texture=texture)


@pytest.mark.parametrize("cull", ["GL_BACK", "GL_FRONT"])
@pytest.mark.parametrize("orientation", ["GLU_OUTSIDE", "GLU_INSIDE"])
@pytest.mark.parametrize("call,args", [GLU_SHAPES[1], GLU_SHAPES[3], GLU_SHAPES[4], GLU_SHAPES[6], GLU_SHAPES[8]],
                         ids=lambda v: _id(v))
def test_glu_orientation(glut_reference, call, args, orientation, cull):
    """GLU_INSIDE reverses the winding: culling shows the other side."""
    compare(glut_reference, glu_scene, size=SIZE, call=call, args=args, orientation=orientation, cull=cull)


@pytest.mark.parametrize("mode", ["line", "front-line"])
@pytest.mark.parametrize("call,args", [GLU_SHAPES[0], GLU_SHAPES[2], GLU_SHAPES[6]], ids=lambda v: _id(v))
def test_glu_polygon_mode(glut_reference, call, args, mode):
    """glPolygonMode GL_LINE on filled quadrics: quad strips outline whole quads."""
    compare(glut_reference, glu_scene, size=SIZE, call=call, args=args, polygon_mode=POLYGON_MODES[mode])


@pytest.mark.parametrize("cull", [None, "GL_BACK", "GL_FRONT"])
@pytest.mark.parametrize("mode", ["line", "point", "back-line"])
@pytest.mark.parametrize("call,args,texture", [("gluCylinder", (0.0, 0.8, 1.5, 12, 3), False),
                                               ("gluCylinder", (0.8, 0.0, 1.5, 12, 3), False),
                                               ("gluSphere", (1.1, 8, 5), True),
                                               ("gluDisk", (0.0, 1.2, 9, 2), False)], ids=lambda v: _id(v))
def test_glu_degenerate_quads_polygon_mode(glut_reference, call, args, texture, mode, cull):
    """Quads with two corners in one point (a cone's apex, a textured sphere's poles):
    Mesa splits them into triangles and treats the zero-area one as back-facing
    for culling and clockwise for the polygon mode."""
    compare(glut_reference, glu_scene, size=SIZE, call=call, args=args, texture=texture,
            polygon_mode=POLYGON_MODES[mode], cull=cull)


@pytest.mark.parametrize("point_size", [1.0, 4.0])
@pytest.mark.parametrize("call,args", [GLU_SHAPES[1], GLU_SHAPES[3], GLU_SHAPES[7]], ids=lambda v: _id(v))
def test_glu_points(glut_reference, call, args, point_size):
    compare(glut_reference, glu_scene, size=SIZE, call=call, args=args, style="GLU_POINT", point_size=point_size)


def test_glu_cache_size_limit(glut_reference):
    """libGLU clamps slices and stacks to its cache size (240)."""
    compare(glut_reference, glu_scene, size=SIZE, call="gluSphere", args=(1.1, 300, 260), style="GLU_LINE")
    compare(glut_reference, glu_scene, size=SIZE, call="gluCylinder", args=(0.7, 0.7, 1.6, 250, 3),
            style="GLU_LINE")


@pytest.mark.parametrize("call,args", [("gluSphere", (-1.0, 8, 6)), ("gluSphere", (1.0, 1, 6)),
                                       ("gluCylinder", (0.5, 0.5, 1.0, 1, 1)), ("gluCylinder", (0.0, 0.0, 0.0, 8, 1)),
                                       ("gluDisk", (1.0, 0.5, 8, 1)), ("gluPartialDisk", (0.0, 1.0, 8, 0, 0.0, 90.0))],
                         ids=lambda v: _id(v))
def test_glu_invalid_values(glut_reference, call, args):
    """libGLU reports GLU_INVALID_VALUE through the error callback and draws nothing."""
    compare(glut_reference, glu_scene, size=SIZE, call=call, args=args)


# ---- lit ------------------------------------------------------------------------------

def lights(gl, normalize=False, two_side=False, local=False):
    """GL_LIGHT0 fixed in the scene, a specular material; call after the camera."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [2.0, 4.0, 3.0, 1.0] if local else [3.0, 4.0, 5.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.9, 0.6, 0.2, 1.0])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
    if normalize:
        gl.glEnable(gl.GL_NORMALIZE)
    if two_side:
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.2, 0.5, 0.9, 1.0])
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)


def lit_glut_scene(gl, name, args, solid=True, scale=None, normalize=False, two_side=False, local=False, **modes):
    view(gl)
    lights(gl, normalize, two_side, local)
    raster_modes(gl, **modes)
    gl.glNormal3f(0.0, 0.6, 0.8)
    if scale:
        gl.glScalef(scale, scale, scale)
    glut_shape(gl, name, args, solid)
    queries(gl)


def _compare_lit_glut(ref, name, args, solid=True, **kw):
    if name == "Teapot":
        sync_teapot(ref, "glutSolidTeapot" if solid else "glutWireTeapot", args[0])
    return compare(ref, lit_glut_scene, size=SIZE, name=name, args=args, solid=solid, **kw)


LIT_SHAPES = [s for s in GLUT_SHAPES if s[0] != "Cube" or s[1] == (1.3,)]


@needs_lighting
@pytest.mark.parametrize("solid", [True, False], ids=["solid", "wire"])
@pytest.mark.parametrize("name,args", LIT_SHAPES, ids=[f"{n}-{_id(a)}" for n, a in LIT_SHAPES])
def test_lit_glut_shape(glut_reference, name, args, solid):
    """The wire teapot's patch seams are coincident lines: their depth ties break as
    on Mesa's window only because the framebuffer is stored top row first."""
    _compare_lit_glut(glut_reference, name, args, solid)


FLAT_SHAPES = [("Cube", (1.3,)), ("Sphere", (1.1, 12, 8)), ("Cone", (0.9, 1.6, 10, 3)),
               ("Torus", (0.3, 0.8, 10, 14)), ("Cylinder", (0.8, 1.5, 9, 2)), ("Icosahedron", ()),
               ("Dodecahedron", ()), ("Teapot", (1.0,))]


@needs_lighting
@pytest.mark.parametrize("name,args", FLAT_SHAPES, ids=lambda v: _id(v))
def test_lit_flat_shading(glut_reference, name, args):
    """GL_FLAT takes each triangle's last vertex (strips and elements as freeglut draws them)."""
    _compare_lit_glut(glut_reference, name, args, shade="GL_FLAT")


@needs_lighting
@pytest.mark.parametrize("name,args", [("Sphere", (1.1, 12, 8)), ("Torus", (0.3, 0.8, 10, 14)), ("Teapot", (1.0,))],
                         ids=lambda v: _id(v))
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_lit_polygon_mode_line(glut_reference, name, args, shade):
    """Flat: every edge of a triangle takes its provoking vertex's colour, so a shared
    edge is drawn twice (in opposite directions) in two colours, tying in depth."""
    _compare_lit_glut(glut_reference, name, args, polygon_mode=POLYGON_MODES["line"], shade=shade)


@needs_lighting
@pytest.mark.parametrize("normalize", [False, True], ids=["plain", "normalize"])
@pytest.mark.parametrize("size", [0.5, 1.0, 1.6])
def test_lit_teapot_sizes(glut_reference, size, normalize):
    """freeglut scales the teapot's vertices, not the matrix: unit normals at any size,
    so lighting is right without GL_NORMALIZE."""
    _compare_lit_glut(glut_reference, "Teapot", (size,), normalize=normalize, local=True)


@needs_lighting
@pytest.mark.parametrize("normalize", [False, True], ids=["plain", "normalize"])
@pytest.mark.parametrize("name,args", [("Sphere", (1.1, 20, 14)), ("Teapot", (1.0,))], ids=lambda v: _id(v))
def test_lit_scaled_matrix(glut_reference, name, args, normalize):
    """glScalef shrinks the normals: darker without GL_NORMALIZE, right with it."""
    _compare_lit_glut(glut_reference, name, args, scale=0.6, normalize=normalize)


@needs_lighting
@pytest.mark.parametrize("cull", [None, "GL_BACK"])
def test_lit_teapot_two_side(glut_reference, cull):
    """Two-sided lighting: the teapot's visible faces are back faces (clockwise), so
    they take the back material and the reversed normals."""
    if not hasattr(fixedgl.GL, "glLightModeli"):
        pytest.skip("fixedgl.GL has no glLightModeli yet")
    _compare_lit_glut(glut_reference, "Teapot", (1.0,), two_side=True, cull=cull)


@needs_lighting
def test_lit_teapot_sizes_in_one_frame(glut_reference):
    sizes = (0.8, 1.0, 0.5)
    sync_teapot(glut_reference, "glutSolidTeapot", sizes[0])
    compare(glut_reference, lit_teapots_scene, size=SIZE, sizes=sizes)


def lit_teapots_scene(gl, sizes):
    view(gl, eye=(0.5, 3.0, 7.0))
    lights(gl, local=True)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    two_teapots_scene(gl, sizes)


def lit_glu_scene(gl, call, args, **kw):
    glu_scene(gl, call, args, light={}, **kw)


@needs_lighting
@pytest.mark.parametrize("orientation", ["GLU_OUTSIDE", "GLU_INSIDE"])
@pytest.mark.parametrize("normals", ["GLU_NONE", "GLU_FLAT", "GLU_SMOOTH"])
@pytest.mark.parametrize("call,args", GLU_SHAPES, ids=[f"{c}-{_id(a)}" for c, a in GLU_SHAPES])
def test_lit_glu_quadric(glut_reference, call, args, normals, orientation):
    compare(glut_reference, lit_glu_scene, size=SIZE, call=call, args=args, normals=normals,
            orientation=orientation)


@needs_lighting
@pytest.mark.parametrize("style", ["GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT"])
@pytest.mark.parametrize("normals", ["GLU_FLAT", "GLU_SMOOTH"])
@pytest.mark.parametrize("call,args", [GLU_SHAPES[1], GLU_SHAPES[3], GLU_SHAPES[6]], ids=lambda v: _id(v))
def test_lit_glu_styles(glut_reference, request, call, args, normals, style):
    if normals == "GLU_FLAT" and style != "GLU_LINE" and call in ("gluSphere", "gluCylinder"):
        request.applymarker(pytest.mark.xfail(reason=GLU_UNINITIALISED))
    compare(glut_reference, lit_glu_scene, size=SIZE, call=call, args=args, normals=normals, style=style,
            point_size=2.0 if style == "GLU_POINT" else None)


@needs_lighting
@pytest.mark.parametrize("call,args", [GLU_SHAPES[1], GLU_SHAPES[3], GLU_SHAPES[6]], ids=lambda v: _id(v))
def test_lit_glu_flat_shading(glut_reference, call, args):
    """GL_FLAT on quad strips and fans: the provoking vertex is each quad's last."""
    compare(glut_reference, lit_glu_scene, size=SIZE, call=call, args=args, shade="GL_FLAT")


def after_quadric_scene(gl, normals):
    """Course code draws a floor after gluDisk without its own glNormal: the
    quadric's last normal lights it."""
    view(gl)
    lights(gl)
    q = gl.gluNewQuadric()
    gl.gluQuadricNormals(q, getattr(gl, normals))
    gl.glNormal3f(0.8, 0.0, -0.6)
    gl.glPushMatrix()
    gl.glTranslatef(0, 0.8, 0)
    gl.glRotatef(-60, 1, 0, 0)
    gl.gluCylinder(q, 0.3, 0.3, 0.8, 10, 1)
    gl.glPopMatrix()
    gl.glBegin(gl.GL_QUADS)
    for x, z in [(-1.5, -1.5), (-1.5, 1.5), (1.5, 1.5), (1.5, -1.5)]:
        gl.glVertex3f(x, -0.5, z)
    gl.glEnd()
    gl.gluDeleteQuadric(q)
    queries(gl)


@needs_lighting
@pytest.mark.parametrize("normals", ["GLU_NONE", "GLU_SMOOTH"])
def test_lit_after_quadric(glut_reference, normals):
    compare(glut_reference, after_quadric_scene, size=SIZE, normals=normals)
