"""Every matrix call and GLU matrix helper against Mesa and libGLU.

Matrices are read back with glGetFloatv / glGetDoublev after each step. The harness
compares them within float32 rounding; `compare_bits` also asks glGetFloatv's float32
results to be bit-identical, which is what computing as Mesa does gives.
"""
import math

import numpy as np
import pytest

from tests.harness import SIZE, _bound, assert_images_match, assert_logs_match, compare, run_fixedgl

M_PNAMES = ("GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX")


def compare_bits(reference, scene, **kwargs):
    """compare(), plus: every glGetFloatv result bit-identical (NaN equal to NaN)."""
    ref_img, ref_log = reference.run(scene, SIZE, **kwargs)
    img, log = run_fixedgl(_bound(scene, kwargs), SIZE)
    assert_logs_match(log, ref_log)
    for (name, a), (_, b) in zip(log, ref_log):
        if name == "glGetFloatv" and isinstance(b, np.ndarray):
            assert np.array_equal(a, b, equal_nan=True), (name, a, b, a - b)
    assert_images_match(img, ref_img)


def form(gl, v):
    """Log what a query returned: its type, dtype and shape (compared as data)."""
    gl.log.append(("form", (type(v).__name__, str(getattr(v, "dtype", "")), tuple(np.shape(v)))))


def guarded(gl, fn, *args):
    """Call fn; log a Python exception by its type (PyOpenGL raises some before GL runs)."""
    try:
        return fn(*args)
    except (ValueError, TypeError, KeyError) as e:
        gl.log.append(("raised", type(e).__name__))


def snap(gl, which=("GL_MODELVIEW_MATRIX",)):
    for p in which:
        gl.glGetFloatv(getattr(gl, p))
        gl.glGetDoublev(getattr(gl, p))


def draw_cube(gl):
    """Six coloured faces of the unit cube: shows the whole matrix chain. Back faces are
    culled, so no two faces overlap: a depth tie along a silhouette edge would be decided
    by the last bit of the interpolated depth, which is no matrix's business."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    faces = [((1, 0, 0), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
             ((0, 1, 0), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)]),
             ((0, 0, 1), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
             ((1, 1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]),
             ((0, 1, 1), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)]),
             ((1, 0, 1), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)])]
    gl.glBegin(gl.GL_QUADS)
    for color, quad in faces:
        gl.glColor3f(*color)
        for v in quad:
            gl.glVertex3f(*v)
    gl.glEnd()


# ---- translate / rotate / scale, both precisions ---------------------------------------

def transform_scene(gl, suffix):
    t, r, s = (getattr(gl, "gl" + n + suffix) for n in ("Translate", "Rotate", "Scale"))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20)
    snap(gl, ("GL_PROJECTION_MATRIX",))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    t(0.1, -0.2, -6.3)
    snap(gl)
    r(33.3, 0.2, 0.5, 0.8)
    snap(gl)
    s(1.1, 0.9, 1.3)
    snap(gl)
    r(-71, 0, 0, 1)
    snap(gl)
    r(15, 1, 0, 0)
    r(200, 0, -1, 0)
    snap(gl)
    t(1 / 3, 2 / 7, -0.1)
    s(0.7, -1.2, 0.8)
    snap(gl)
    draw_cube(gl)


@pytest.mark.parametrize("suffix", ["f", "d"])
def test_translate_rotate_scale(reference, suffix):
    compare_bits(reference, transform_scene, suffix=suffix)


AXES = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -2.5), (1, 1, 0),
        (0.3, -0.4, 0.5), (1e-30, 0, 0), (0, 0, 1e-30)]


def rotate_axis_scene(gl, axis, angle):
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(10, 0.1, 0.2, 0.3)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glRotatef(angle, *axis)
    snap(gl)
    gl.glRotated(angle, *axis)
    snap(gl)
    draw_cube(gl)


@pytest.mark.parametrize("angle", [30, -137.5, 90, 720.25])
@pytest.mark.parametrize("axis", AXES, ids=str)
def test_rotate_each_axis_form(reference, axis, angle):
    compare_bits(reference, rotate_axis_scene, axis=axis, angle=angle)


def degenerate_rotate_scene(gl):
    """Zero axis, an axis below Mesa's 1e-4 magnitude, angle 0: the matrix stays as it was."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glLoadIdentity()
    gl.glTranslatef(0.1, 0.2, 0.3)
    snap(gl)
    gl.glRotatef(30, 0, 0, 0)
    snap(gl)
    gl.glRotatef(30, 1e-5, 0, 1e-5)
    snap(gl)
    gl.glRotatef(0, 1, 0, 0)
    snap(gl)
    gl.glRotated(45, 0, 0, 0)
    snap(gl)
    gl.glRotatef(30, 1e-4, 1e-4, 0)     # magnitude 1.4e-4: rotates
    snap(gl)
    gl.glGetError()


def test_rotate_zero_axis_leaves_matrix(reference):
    compare_bits(reference, degenerate_rotate_scene)


def nan_matrix_scene(gl, op):
    """NaN and infinity in matrix calls: the same matrix as Mesa, nothing drawn that is NaN."""
    nan, inf = float("nan"), float("inf")
    gl.glLoadIdentity()
    gl.glClearColor(0.2, 0.3, 0.4, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    if op == "rotate":
        gl.glRotatef(nan, 0, 0, 1)
    elif op == "rotate_axis":
        gl.glRotatef(30, nan, 1, 0)
    elif op == "rotate_inf":
        gl.glRotatef(inf, 1, 1, 0)
    elif op == "rotate_huge_axis":
        gl.glRotatef(30, 1e30, 1e30, 0)
    elif op == "scale":
        gl.glScalef(inf, 1, 1)
    elif op == "translate":
        gl.glTranslatef(nan, 0, 0)
    elif op == "load":
        gl.glLoadMatrixf([nan] * 16)
    snap(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 1, 1)
    for v in [(-0.5, -0.5), (0.5, -0.5), (0, 0.5)]:
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("op", ["rotate", "rotate_axis", "rotate_inf", "rotate_huge_axis", "scale",
                                "translate", "load"])
def test_nan_matrices(reference, op):
    compare_bits(reference, nan_matrix_scene, op=op)


# ---- glLoadMatrix / glMultMatrix, every argument form ---------------------------------

VALUES = [0.9, 0.1, -0.2, 0.0, -0.15, 0.8, 0.3, 0.0, 0.25, -0.3, 0.85, 0.0, 0.1, -0.05, -0.4, 1.0]
FORMS = ["list", "tuple", "nested_list", "nested_tuple", "np_f32_flat", "np_f64_4x4",
         "np_f32_4x4_transposed_view", "np_f64_fortran"]


def matrix_value(gl, name, values=VALUES):
    if name == "list":
        return list(values)
    if name == "tuple":
        return tuple(values)
    if name == "nested_list":
        return [list(values[i:i + 4]) for i in range(0, 16, 4)]
    if name == "nested_tuple":
        return tuple(tuple(values[i:i + 4]) for i in range(0, 16, 4))
    if name == "np_f32_flat":
        return np.array(values, np.float32)
    if name == "np_f64_4x4":
        return np.array(values, np.float64).reshape(4, 4)
    if name == "np_f32_4x4_transposed_view":   # a non-contiguous view: its logical order counts
        return np.array(values, np.float32).reshape(4, 4).T.copy().T
    if name == "np_f64_fortran":
        return np.asfortranarray(np.array(values, np.float64).reshape(4, 4))
    raise ValueError(name)


def load_mult_scene(gl, form_name, fn):
    m = matrix_value(gl, form_name)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(20, 0, 1, 0)
    getattr(gl, fn)(m)
    snap(gl)
    getattr(gl, fn)(m)
    snap(gl)
    draw_cube(gl)


@pytest.mark.parametrize("fn", ["glLoadMatrixf", "glLoadMatrixd", "glMultMatrixf", "glMultMatrixd"])
@pytest.mark.parametrize("form_name", FORMS)
def test_load_mult_matrix_forms(reference, form_name, fn):
    compare_bits(reference, load_mult_scene, form_name=form_name, fn=fn)


def double_precision_scene(gl):
    """glLoadMatrixd / glMultMatrixd values that float32 rounds: rounded as Mesa rounds them."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    vals = [1 / 3, 2 / 3, 1e-9, 0, -1 / 7, 1 + 1e-8, 0, 0, 0.1, 0.2, 0.7, 0, 1e8 + 1, -1e-8, 0.5, 1]
    gl.glLoadMatrixd(vals)
    snap(gl)
    gl.glMultMatrixd(vals)
    snap(gl)
    gl.glMultMatrixf(np.array(vals, np.float64))
    snap(gl)


def test_double_matrix_values_round_as_mesa(reference):
    compare_bits(reference, double_precision_scene)


def bad_matrix_scene(gl, value):
    """Wrong sizes are refused before GL runs (PyOpenGL raises ValueError); the matrix stays."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glLoadIdentity()
    gl.glTranslatef(1, 2, 3)
    guarded(gl, gl.glLoadMatrixf, value)
    guarded(gl, gl.glMultMatrixd, value)
    snap(gl)
    gl.glGetError()


@pytest.mark.parametrize("value", [[1.0] * 15, [1.0] * 17, "abc"], ids=["15", "17", "str"])
def test_bad_matrix_arguments(reference, value):
    compare(reference, bad_matrix_scene, value=value)


# ---- glFrustum, glOrtho and the stacks -------------------------------------------------

def projection_scene(gl, kind, args):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    getattr(gl, kind)(*args)
    snap(gl, ("GL_PROJECTION_MATRIX",))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.1, 0.2, -4.5)
    gl.glRotatef(35, 1, 1, 0)
    draw_cube(gl)


PROJECTIONS = [
    ("glFrustum", (-1, 1, -1, 1, 1.5, 20)),
    ("glFrustum", (-0.3, 0.7, -0.6, 0.4, 2, 9)),
    ("glFrustum", (0.7, -0.3, 0.4, -0.6, 2, 9)),        # mirrored
    ("glFrustum", (-1 / 3, 1 / 3, -0.25, 0.25, 0.1, 1000)),
    ("glOrtho", (-3, 3, -3, 3, -10, 10)),
    ("glOrtho", (-2.5, 1.5, -1, 3, 0.5, 12)),
    ("glOrtho", (3, -3, -3, 3, 10, -10)),               # mirrored, reversed depth
]


@pytest.mark.parametrize("kind,args", PROJECTIONS, ids=[f"{k}{a}" for k, a in PROJECTIONS])
def test_projection_matrices(reference, kind, args):
    compare_bits(reference, projection_scene, kind=kind, args=args)


def stacks_scene(gl):
    """Push and pop on all three stacks; each keeps its own matrices and depth."""
    for mode, p in zip(("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"), M_PNAMES):
        gl.glMatrixMode(getattr(gl, mode))
        gl.glLoadIdentity()
        gl.glTranslatef(0.5, 0.25, 0)
        gl.glPushMatrix()
        gl.glRotatef(30, 0, 0, 1)
        gl.glPushMatrix()
        gl.glScalef(2, 3, 4)
        snap(gl, (p,))
        gl.glGetIntegerv(getattr(gl, p.replace("MATRIX", "STACK_DEPTH")))
        gl.glPopMatrix()
        snap(gl, (p,))
        gl.glPopMatrix()
        snap(gl, (p,))
        gl.glPushMatrix()
        gl.glGetIntegerv(getattr(gl, p.replace("MATRIX", "STACK_DEPTH")))
    for mode, p in zip(("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"), M_PNAMES):
        snap(gl, (p,))
        gl.glGetIntegerv(getattr(gl, p.replace("MATRIX", "STACK_DEPTH")))
        gl.glGetIntegerv(getattr(gl, p.replace("_MATRIX", "_STACK_DEPTH").replace("GL_", "GL_MAX_")))
    gl.glGetIntegerv(gl.GL_MATRIX_MODE)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-2, 2, -2, 2, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for i in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(-1.2 + 0.8 * i, 0, 0)
        gl.glRotatef(20 * i, 1, 1, 1)
        gl.glScalef(0.3, 0.3, 0.3)
        draw_cube(gl) if i == 0 else _cube_no_clear(gl)
        gl.glPopMatrix()
    snap(gl)


def _cube_no_clear(gl):
    gl.glBegin(gl.GL_QUADS)
    for x, c in ((1, (1, 0.5, 0)), (-1, (0, 0.5, 1))):
        gl.glColor3f(*c)
        for v in [(x, -1, -1), (x, 1, -1), (x, 1, 1), (x, -1, 1)]:
            gl.glVertex3f(*v)
    gl.glEnd()


def test_matrix_stacks(reference):
    compare_bits(reference, stacks_scene)


# ---- GLU ---------------------------------------------------------------------------------

LOOKATS = [
    ((0, 0, 5), (0, 0, 0), (0, 1, 0)),
    ((3, 4, 5), (0.5, -0.2, 0.1), (0, 1, 0)),
    ((-2, 1.5, -4), (1, 0, 0), (0.3, 1, -0.2)),
    ((0, 5, 0), (0, 0, 0), (0, 1, 0)),          # up parallel to the view direction
    ((1, 2, 3), (1, 2, 3), (0, 1, 0)),          # eye == center
    ((0, 0, 0), (0, 0, 0), (0, 0, 0)),          # all zero
    ((2, 2, 2), (0, 0, 0), (0, 0, 0)),          # zero up
]


def look_at_scene(gl, eye, center, up):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(50, 1, 0.5, 50)
    snap(gl, ("GL_PROJECTION_MATRIX",))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, *center, *up)
    snap(gl)
    draw_cube(gl)


@pytest.mark.parametrize("eye,center,up", LOOKATS, ids=[str(e) for e in LOOKATS])
def test_glu_look_at(reference, eye, center, up):
    compare_bits(reference, look_at_scene, eye=eye, center=center, up=up)


PERSPECTIVES = [(45, 1, 0.1, 100), (60, 4 / 3, 1, 10), (90, 0.5, 2, 3), (170, 2, 0.01, 5),
                (-30, 1, 1, 10), (0, 1, 1, 10), (360, 1, 1, 10), (45, 0, 1, 10), (45, 1, 5, 5),
                (45, 1, -1, 10), (45, 1, 10, 1)]


def perspective_scene(gl, args):
    """gluPerspective multiplies the current matrix; fovy 0, aspect 0 and near == far
    leave it as it was (libGLU returns early)."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-4, 4, -4, 4, -8, 8)
    gl.gluPerspective(*args)
    snap(gl, ("GL_PROJECTION_MATRIX",))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -4)
    gl.glRotatef(30, 1, 1, 0)
    draw_cube(gl)


@pytest.mark.parametrize("args", PERSPECTIVES, ids=str)
def test_glu_perspective(reference, args):
    # fovy 360: sin(pi) is 1.2e-16, not 0, so libGLU builds x and y scales of -8e15;
    # the window then shows a 1e-15-wide sliver of eye space (what Mesa clips, we clip)
    compare_bits(reference, perspective_scene, args=args)


def ortho2d_scene(gl, args):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    guarded(gl, gl.gluOrtho2D, *args)
    snap(gl, ("GL_PROJECTION_MATRIX",))
    gl.glGetError()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_TRIANGLES)
    for c, v in [((1, 0, 0), (10, 10)), ((0, 1, 0), (100, 20)), ((0, 0, 1), (40, 110))]:
        gl.glColor3f(*c)
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("args", [(0, 128, 0, 128), (128, 0, 0, 128), (-5, 200, 30, 90), (1, 1, 0, 1)], ids=str)
def test_glu_ortho2d(reference, args):
    compare_bits(reference, ortho2d_scene, args=args)


def project_scene(gl, explicit):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glViewport(8, 4, 100, 120)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(60, 100 / 120, 0.5, 30)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(2, 3, 6, 0, 0, 0, 0, 1, 0)
    if explicit:
        model = gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
        proj = gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)
        view = gl.glGetIntegerv(gl.GL_VIEWPORT)
        gl.glLoadIdentity()             # the explicit matrices are what count
        args = (model, proj, view)
    else:
        args = ()
    for p in [(0, 0, 0), (1, -0.5, 2), (-3, 2, 1), (0.25, 0.125, -7)]:
        w = gl.gluProject(*p, *args)
        form(gl, w)
        gl.log.append(("float", all(type(c) is float for c in w)))
        gl.gluUnProject(*w, *args)
    for w in [(50, 60, 0), (8, 4, 1), (107, 123, 0.5)]:
        gl.gluUnProject(*w, *args)


@pytest.mark.parametrize("explicit", [False, True])
def test_glu_project_unproject(reference, explicit):
    compare(reference, project_scene, explicit=explicit)


def project_failure_scene(gl):
    """libGLU's GL_FALSE (w == 0, singular matrix) is PyOpenGL's ValueError; a zero
    viewport gives NaN, not an exception."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    ident = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    zero = [0.0] * 16
    view = [0, 0, 128, 128]
    guarded(gl, gl.gluProject, 1, 2, 3, zero, ident, view)
    guarded(gl, gl.gluUnProject, 1, 2, 0.5, zero, ident, view)
    gl.glScalef(0, 1, 1)
    guarded(gl, gl.gluUnProject, 1, 2, 0.5)
    gl.log.append(("nan", [math.isnan(c) for c in gl.gluUnProject(1, 2, 0.5, ident, ident, [0, 0, 0, 0])]))


def test_glu_project_failures(reference):
    compare(reference, project_failure_scene)


# ---- glGet return forms --------------------------------------------------------------

GET_PNAMES = ["GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX", "GL_MATRIX_MODE",
              "GL_MODELVIEW_STACK_DEPTH", "GL_MAX_MODELVIEW_STACK_DEPTH", "GL_VIEWPORT",
              "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS", "GL_LINE_WIDTH",
              "GL_POINT_SIZE", "GL_POLYGON_MODE", "GL_COLOR_WRITEMASK", "GL_DEPTH_TEST",
              "GL_DEPTH_RANGE", "GL_COLOR_CLEAR_VALUE", "GL_DEPTH_CLEAR_VALUE", "GL_DEPTH_WRITEMASK",
              "GL_SHADE_MODEL", "GL_SCISSOR_BOX", "GL_MAX_LIGHTS"]
GETTERS = ["glGetFloatv", "glGetDoublev", "glGetIntegerv", "glGetBooleanv"]


def get_forms_scene(gl):
    """Every getter on every pname: values (as Mesa converts them: integers from
    normalized floats, rounding, booleans) and PyOpenGL's return types and shapes."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.5, 0.75, -0.25, 1.5, 0.5, 3)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(2.5, -3.5, 0.5)
    gl.glScalef(0.25, -1.5, 1e-3)
    gl.glColor4f(0.5, -0.2, 0.1, 0.25)
    gl.glNormal3f(0.5, -2, 0.3)
    gl.glTexCoord4f(2.5, -1.5, 0.5, 1e10)
    gl.glLineWidth(2.5)
    gl.glPointSize(1.5)
    gl.glClearColor(0.3, 0.6, 0.9, 0.1)
    gl.glClearDepth(0.3)
    gl.glViewport(-3, 2, 50, 60)
    gl.glDepthMask(0)
    for p in GET_PNAMES:
        for g in GETTERS:
            form(gl, getattr(gl, g)(getattr(gl, p)))
    gl.glMatrixMode(gl.GL_TEXTURE)
    for g in GETTERS:
        form(gl, getattr(gl, g)(gl.GL_MATRIX_MODE))
    form(gl, gl.glIsEnabled(gl.GL_DEPTH_TEST))
    form(gl, gl.glGetError())


def test_get_forms_and_conversions(reference):
    compare(reference, get_forms_scene)


def direct_forms_scene(gl):
    """The same forms, spelled out (the differential test above checks them against PyOpenGL)."""
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert isinstance(m, np.ndarray) and m.dtype == np.float32 and m.shape == (4, 4)
    assert gl.glGetDoublev(gl.GL_PROJECTION_MATRIX).dtype == np.float64
    mode = gl.glGetIntegerv(gl.GL_MATRIX_MODE)
    assert type(mode) is np.int32 and mode == gl.GL_MODELVIEW
    assert gl.glGetIntegerv(gl.GL_VIEWPORT).dtype == np.int32
    assert gl.glGetBooleanv(gl.GL_DEPTH_TEST).dtype == np.uint8
    gl.glTranslatef(1, 2, 3)
    assert gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3].tolist() == [1, 2, 3, 1]   # column major


def test_get_forms_directly():
    run_fixedgl(direct_forms_scene)
