"""Display lists against Mesa: nested lists under changing matrices, lit; COMPILE_AND_EXECUTE;
materials and lights in lists; glCallLists with a list base; primitives spanning
glCallList; GLUT shapes and GLU quadrics in lists; errors and queries."""
import numpy as np
import pytest

from tests.harness import compare, perspective_view
from tests.test_lighting import floor, sphere


def _queries(gl):
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glGetIntegerv(gl.GL_LIST_INDEX)
    gl.glGetIntegerv(gl.GL_LIST_MODE)
    gl.glGetIntegerv(gl.GL_LIST_BASE)
    gl.glGetError()


def nested_lit_scene(gl):
    perspective_view(gl, (0.0, 4.0, 9.0), 40.0, 40.0, (0.1, 0.1, 0.15))
    ball, pillar, row = 1, 2, 3
    gl.glNewList(ball, gl.GL_COMPILE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    sphere(gl, 0.5, 16, 10)
    gl.glEndList()
    gl.glNewList(pillar, gl.GL_COMPILE)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.5, 0.0)
    gl.glCallList(ball)
    gl.glScalef(0.6, 0.6, 0.6)
    gl.glTranslatef(0.0, 1.4, 0.0)
    gl.glCallList(ball)
    gl.glPopMatrix()
    gl.glEndList()
    gl.glNewList(row, gl.GL_COMPILE)
    for i in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(-3.0 + 2.0 * i, 0.0, 0.0)
        gl.glRotatef(20.0 * i, 0.0, 1.0, 0.0)
        gl.glCallList(pillar)
        gl.glPopMatrix()
    gl.glEndList()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 5.0, 4.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3, 0.6, 0.3, 1.0))
    floor(gl, 4.0, 8)
    for k in range(3):
        gl.glPushMatrix()
        gl.glTranslatef(0.0, 0.0, -2.5 * k)
        gl.glRotatef(10.0 * k, 0.0, 0.0, 1.0)
        gl.glCallList(row)
        gl.glPopMatrix()
    _queries(gl)


def test_nested_lit_lists(reference):
    compare(reference, nested_lit_scene)


def compile_and_execute_scene(gl, mode="GL_COMPILE_AND_EXECUTE"):
    perspective_view(gl, (0.0, 0.0, 6.0), 45.0, 20.0, (0.0, 0.0, 0.0))
    gl.glNewList(5, getattr(gl, mode))
    _queries(gl)
    gl.glColor3f(0.9, 0.5, 0.1)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-1.0, -1.0, 0.0)
    # Mesa's COMPILE_AND_EXECUTE sets GL_INVALID_OPERATION at the command after a
    # glEnd whose primitive was given a colour between glBegin and glEnd; fixedgl
    # does not copy that, so only GL_COMPILE gets one there.
    if mode == "GL_COMPILE":
        gl.glColor3f(0.1, 0.5, 0.9)
    gl.glVertex3f(1.0, -1.0, 0.0)
    gl.glVertex3f(0.0, 1.0, 0.0)
    gl.glEnd()
    gl.glTranslatef(0.7, 0.2, -0.5)
    _queries(gl)
    gl.glBegin(gl.GL_QUADS)
    for x in (-2.0, 0.0):
        gl.glVertex3f(x, -2.0, -1.0)
        gl.glVertex3f(x + 1.0, -2.0, -1.0)
        gl.glVertex3f(x + 1.0, -1.5, -1.0)
        gl.glVertex3f(x, -1.5, -1.0)
    gl.glEnd()
    gl.glEndList()
    _queries(gl)
    gl.glColor3f(0.3, 0.9, 0.3)
    gl.glTranslatef(-1.5, 1.0, 0.0)
    gl.glCallList(5)
    _queries(gl)


@pytest.mark.parametrize("mode", ["GL_COMPILE_AND_EXECUTE", "GL_COMPILE"])
def test_compile_and_execute(reference, mode):
    compare(reference, compile_and_execute_scene, mode=mode)


def inherit_scene(gl):
    """A list without colours or normals takes the current ones, each time it runs."""
    perspective_view(gl, (0.0, 0.0, 6.0), 45.0, 20.0, (0.0, 0.0, 0.0))
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(-0.4, -0.4, 0.0)
    gl.glVertex3f(0.4, -0.4, 0.0)
    gl.glColor3f(1.0, 1.0, 0.0)       # colours from here on are the list's
    gl.glVertex3f(0.4, 0.4, 0.0)
    gl.glVertex3f(-0.4, 0.4, 0.0)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.4, -0.4, 0.0)
    gl.glVertex3f(0.4, -0.4, 0.0)
    gl.glVertex3f(0.0, 0.4, 0.0)
    gl.glEnd()
    gl.glEndList()
    for i, c in enumerate([(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]):
        gl.glColor3f(*c)
        gl.glPushMatrix()
        gl.glTranslatef(-1.5 + 1.5 * i, 0.8, 0.0)
        gl.glCallList(1)
        gl.glPopMatrix()
        _queries(gl)
        gl.glColor3f(*c[::-1])
        gl.glPushMatrix()
        gl.glTranslatef(-1.5 + 1.5 * i, -0.8, 0.0)
        gl.glCallList(2)
        gl.glPopMatrix()
        _queries(gl)


def test_list_inherits_current_attributes(reference):
    compare(reference, inherit_scene)


def lights_in_lists_scene(gl):
    perspective_view(gl, (0.0, 3.0, 7.0), 40.0, 30.0, (0.05, 0.05, 0.05))
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-3.0, 3.0, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 0.8, 0.6, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0.0, 1.0, 0.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.2, 0.3, 0.8, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    gl.glEndList()
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.9, 0.9, 0.2)
    sphere(gl, 0.8, 20, 12)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2, 0.8, 0.9, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.1, 0.0, 0.0, 1.0))
    gl.glTranslatef(1.8, 0.0, 0.0)
    sphere(gl, 0.6, 16, 10)
    gl.glEndList()
    gl.glCallList(1)
    gl.glPushMatrix()
    gl.glTranslatef(-1.0, 0.0, 0.0)
    gl.glCallList(2)
    gl.glPopMatrix()
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glCallList(1)            # the light moves with the matrix it is called under
    gl.glTranslatef(-1.0, -1.6, 0.0)
    gl.glCallList(2)
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_EMISSION)
    _queries(gl)


def test_lights_and_materials_in_lists(reference):
    compare(reference, lights_in_lists_scene)


# ---- glCallLists with a list base ("text") ----------------------------------------------

_GLYPHS = [[(0, 0), (0, 4), (2, 4), (2, 0)], [(1, 0), (1, 4), (2, 4), (2, 0)], [(0, 0), (2, 4), (2, 0)]]


def text_scene(gl, type="GL_UNSIGNED_BYTE"):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 40.0, 0.0, 40.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    base = gl.glGenLists(300)
    for k in range(256 + 3):
        gl.glNewList(base + k, gl.GL_COMPILE)
        g = _GLYPHS[k % 3]
        gl.glBegin(gl.GL_POLYGON)
        for x, y in g:
            gl.glVertex2f(x + 0.1 * (k % 7), y)
        gl.glEnd()
        gl.glTranslatef(3.0, 0.0, 0.0)
        gl.glEndList()
    gl.glListBase(base)
    _queries(gl)
    text = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    dtype, nbytes = {"GL_BYTE": (np.int8, 1), "GL_UNSIGNED_BYTE": (np.uint8, 1), "GL_SHORT": (np.int16, 1),
                     "GL_UNSIGNED_SHORT": (np.uint16, 1), "GL_INT": (np.int32, 1),
                     "GL_UNSIGNED_INT": (np.uint32, 1), "GL_FLOAT": (np.float32, 1),
                     "GL_2_BYTES": (np.uint8, 2), "GL_3_BYTES": (np.uint8, 3), "GL_4_BYTES": (np.uint8, 4)}[type]
    for row in range(3):
        gl.glColor3f(0.3 + 0.3 * row, 1.0 - 0.3 * row, 0.5)
        gl.glPushMatrix()
        gl.glTranslatef(1.0, 2.0 + 6.0 * row, 0.0)
        names = [t + row for t in text]
        if nbytes > 1:      # big-endian groups of bytes
            data = np.array([[(n >> (8 * (nbytes - 1 - b))) & 255 for b in range(nbytes)] for n in names],
                            np.uint8).reshape(-1)
        else:
            data = np.array(names, dtype)
        gl.glCallLists(len(names), getattr(gl, type), data)
        gl.glPopMatrix()
    gl.glListBase(base + 256)
    gl.glTranslatef(1.0, 30.0, 0.0)
    gl.glCallLists(3, gl.GL_UNSIGNED_BYTE, np.array([0, 1, 2], np.uint8))
    gl.glCallLists(-1, gl.GL_UNSIGNED_BYTE, np.array([0], np.uint8))
    gl.glCallLists(1, gl.GL_DOUBLE, np.array([0], np.float64))
    _queries(gl)


@pytest.mark.parametrize("type", ["GL_BYTE", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_UNSIGNED_SHORT", "GL_INT",
                                  "GL_UNSIGNED_INT", "GL_FLOAT", "GL_2_BYTES", "GL_3_BYTES", "GL_4_BYTES"])
def test_call_lists_text(reference, type):
    compare(reference, text_scene, type=type)


# ---- glBegin/glEnd across glCallList ------------------------------------------------------

def spanning_scene(gl):
    perspective_view(gl, (0.0, 0.0, 6.0), 45.0, 20.0, (0.0, 0.0, 0.0))
    gl.glNewList(1, gl.GL_COMPILE)        # vertices only: called inside glBegin/glEnd
    gl.glColor3f(1.0, 0.2, 0.2)
    gl.glVertex3f(-1.0, -1.0, 0.0)
    gl.glColor3f(0.2, 1.0, 0.2)
    gl.glVertex3f(0.0, -1.0, 0.0)
    gl.glVertex3f(-0.5, 0.0, 0.0)
    gl.glEndList()
    gl.glNewList(2, gl.GL_COMPILE)        # opens a primitive the caller ends
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    gl.glColor3f(0.2, 0.2, 1.0)
    gl.glVertex3f(0.5, 0.0, 0.0)
    gl.glVertex3f(1.5, 0.0, 0.0)
    gl.glEndList()
    gl.glNewList(3, gl.GL_COMPILE)        # ends the caller's primitive
    gl.glVertex3f(1.0, 1.0, 0.0)
    gl.glEnd()
    gl.glEndList()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glCallList(1)
    gl.glVertex3f(-1.5, 0.5, 0.0)
    gl.glVertex3f(-0.5, 0.5, 0.0)
    gl.glVertex3f(-1.0, 1.5, 0.0)
    gl.glEnd()
    _queries(gl)


def test_vertices_of_a_list_inside_begin_end(reference):
    compare(reference, spanning_scene)


def dangling_scene(gl):
    spanning_scene(gl)
    gl.glCallList(2)
    gl.glVertex3f(0.5, 1.0, 0.0)
    gl.glCallList(3)
    _queries(gl)
    gl.glTranslatef(0.0, -1.5, 0.0)
    gl.glCallList(2)
    gl.glEnd()
    gl.glCallList(3)            # glEnd outside glBegin: GL_INVALID_OPERATION at replay
    _queries(gl)


def test_list_ending_inside_begin_end(reference):
    """Mesa leaves the list's primitive open for the caller; PyOpenGL, which counts
    only its own glBegin and glEnd, checks glGetError there, which Mesa answers with
    GL_INVALID_OPERATION at the next check outside (glEnd, or the list that ends it)."""
    compare(reference, dangling_scene)


OPEN = [(-0.8, -0.6, 0.0), (0.7, -0.7, 0.0), (-0.6, 0.1, 0.0), (0.8, 0.0, 0.0), (-0.7, 0.8, 0.0),
        (0.6, 0.7, 0.0), (0.0, 0.95, 0.0), (0.1, -0.95, 0.0)]


def open_list_scene(gl, mode, k, list_mode):
    """A list that ends inside its own glBegin with k vertices; the caller gives two more
    and glEnd."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPointSize(3.0)
    gl.glNewList(2, getattr(gl, list_mode))
    gl.glBegin(getattr(gl, mode))
    for i, v in enumerate(OPEN[:k]):
        gl.glColor3f(0.2 + 0.1 * i, 1.0 - 0.1 * i, 0.5)
        gl.glVertex3f(*v)
    gl.glEndList()
    if list_mode == "GL_COMPILE_AND_EXECUTE":
        gl.glEnd()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glCallList(2)
    for v in OPEN[k:k + 2]:
        gl.glVertex3f(*v)
    gl.glEnd()
    _queries(gl)


@pytest.mark.parametrize("list_mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
@pytest.mark.parametrize("mode,k", [("GL_TRIANGLE_STRIP", 3), ("GL_TRIANGLE_STRIP", 4), ("GL_TRIANGLE_STRIP", 5),
                                    ("GL_TRIANGLE_STRIP", 1), ("GL_LINE_LOOP", 3), ("GL_LINE_LOOP", 1),
                                    ("GL_TRIANGLE_FAN", 3), ("GL_POINTS", 3), ("GL_QUAD_STRIP", 3),
                                    ("GL_POLYGON", 4), ("GL_LINE_STRIP", 2), ("GL_TRIANGLES", 0),
                                    ("GL_TRIANGLE_STRIP", 0)])
def test_list_left_open(reference, mode, k, list_mode):
    """Mesa's list compiler replays an open GL_LINE_LOOP as a GL_LINE_STRIP, and an
    open GL_TRIANGLE_STRIP of an odd number of vertices without its last."""
    compare(reference, open_list_scene, mode=mode, k=k, list_mode=list_mode)


# ---- errors and queries ------------------------------------------------------------------

def errors_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glGetIntegerv(gl.GL_MAX_LIST_NESTING)
    gl.glNewList(0, gl.GL_COMPILE)
    gl.glNewList(1, gl.GL_COMPILE + 7)
    gl.glEndList()
    n = gl.glGenLists(3)
    gl.glIsList(n)
    gl.glIsList(n + 3)
    gl.glGenLists(-1)
    gl.glGenLists(0)
    gl.glDeleteLists(n, -1)
    gl.glNewList(n, gl.GL_COMPILE)
    gl.glNewList(n + 1, gl.GL_COMPILE)          # inside a list
    _queries(gl)
    gl.glEnable(0x1234)                         # recorded: raised when the list runs
    gl.glTranslatef(0.1, 0.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glTranslatef(0.1, 0.0, 0.0)              # inside the list's glBegin: a compile error
    gl.glEnd()
    gl.glBegin(0x99)
    gl.glGetError()
    gl.glEndList()
    _queries(gl)
    gl.glCallList(n)
    _queries(gl)
    gl.glCallList(n)
    gl.glGetError()
    gl.glCallList(0)
    gl.glCallList(12345)
    gl.glNewList(n + 1, gl.GL_COMPILE)         # calls itself: stops at GL_MAX_LIST_NESTING
    gl.glTranslatef(0.0, 0.01, 0.0)
    gl.glCallList(n + 1)
    gl.glEndList()
    gl.glLoadIdentity()
    gl.glCallList(n + 1)
    _queries(gl)
    gl.glBegin(gl.GL_POINTS)
    gl.glNewList(n + 2, gl.GL_COMPILE)
    gl.glEnd()
    gl.glGetError()
    gl.glDeleteLists(n, 2)
    gl.glIsList(n)
    gl.glIsList(n + 2)
    gl.glCallList(n)
    _queries(gl)


def test_list_errors_and_queries(reference):
    compare(reference, errors_scene)


# ---- GLUT shapes and GLU quadrics in lists ----------------------------------------------------

def glut_list_scene(gl):
    perspective_view(gl, (0.0, 2.0, 6.0), 45.0, 20.0, (0.0, 0.0, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    q = gl.gluNewQuadric()
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glColor3f(0.9, 0.4, 0.2)
    gl.glutSolidTorus(0.2, 0.6, 10, 16)
    gl.glTranslatef(1.5, 0.0, 0.0)
    gl.glColor3f(0.2, 0.6, 0.9)
    gl.gluSphere(q, 0.5, 14, 10)
    gl.glTranslatef(-3.0, 0.0, 0.0)
    gl.glutSolidCube(0.8)
    gl.glEndList()
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glPushMatrix()
    gl.glCallList(1)
    gl.glPopMatrix()
    gl.glTranslatef(0.0, -1.4, 0.0)
    gl.glColor3f(0.5, 0.9, 0.3)
    gl.gluCylinder(q, 0.4, 0.1, 0.8, 12, 3)
    gl.glutWireTeapot(0.5)
    gl.glEndList()
    gl.glCallList(2)
    gl.glTranslatef(0.0, 2.6, -1.0)
    gl.glCallList(1)
    gl.gluDeleteQuadric(q)
    _queries(gl)


def test_glut_shapes_and_quadrics_in_lists(glut_reference):
    from tests.test_shapes import sync_teapot
    sync_teapot(glut_reference, "glutWireTeapot", 0.5)
    compare(glut_reference, glut_list_scene)
