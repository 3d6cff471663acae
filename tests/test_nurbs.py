"""GLU NURBS against libGLU + Mesa: the Red Book's surface.c and NURBS curves in each
sampling method and display mode, multi-span and rational B-splines, patches fine
enough to be halved, coarse ones, culling, extra maps, display lists; properties,
error callbacks and the GL state libGLU leaves."""
import numpy as np
import pytest

import fixedgl
from fixedgl import GLU as fglu
from tests.harness import compare, run_fixedgl
from tests.test_evaluators import checker_texture


def redbook_net():
    """surface.c's control points: a hill of 4 x 4 points, 3 up in the middle."""
    return [[[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0]
             for v in range(4)] for u in range(4)]


def wavy_net(ns, nt, seed=0, w=False):
    rng = np.random.default_rng(seed)
    pts = np.zeros((ns, nt, 4 if w else 3), np.float32)
    for i in range(ns):
        for j in range(nt):
            p = (3.0 * (i / (ns - 1) - 0.5) * 2, 3.0 * (j / (nt - 1) - 0.5) * 2, rng.uniform(-2.5, 2.5))
            ww = rng.uniform(0.5, 1.8) if w else 1.0
            pts[i, j, :3] = np.array(p) * ww
            if w:
                pts[i, j, 3] = ww
    return pts.tolist()


def clamped(n, order):
    """A clamped uniform knot vector for n control points."""
    inner = list(range(1, n - order + 1))
    return [0.0] * order + [float(k) for k in inner] + [float(n - order + 1)] * order


BEZIER = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]


def lit(gl):
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, (100.0,))
    for c in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_DEPTH_TEST, gl.GL_AUTO_NORMAL, gl.GL_NORMALIZE):
        gl.glEnable(c)


def view(gl, rot=330.0, scale=0.5):
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(45.0, 1.0, 3.0, 8.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glRotatef(rot, 1.0, 0.0, 0.0)
    gl.glScalef(scale, scale, scale)


def new_nurb(gl, props=()):
    nurb = gl.gluNewNurbsRenderer()
    for name, value in props:
        gl.gluNurbsProperty(nurb, getattr(gl, name), getattr(gl, value) if isinstance(value, str) else value)
    return nurb


def surface_scene(gl, props=(("GLU_SAMPLING_TOLERANCE", 25.0), ("GLU_DISPLAY_MODE", "GLU_FILL")),
                  net=None, sknots=BEZIER, tknots=BEZIER, rational=False, rot=330.0, scale=0.5,
                  color_map=False):
    """The Red Book's surface.c (lit, GL_AUTO_NORMAL, knots {0,0,0,0,1,1,1,1})."""
    view(gl, rot, scale)
    lit(gl)
    nurb = new_nurb(gl, props)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, sknots, tknots, net or redbook_net(),
                       gl.GL_MAP2_VERTEX_4 if rational else gl.GL_MAP2_VERTEX_3)
    if color_map:
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        cols = [[[1.0, 0.2, 0.2, 1.0], [0.2, 1.0, 0.2, 1.0]], [[0.2, 0.2, 1.0, 1.0], [1.0, 1.0, 0.2, 1.0]]]
        gl.gluNurbsSurface(nurb, [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 1.0, 1.0], cols, gl.GL_MAP2_COLOR_4)
    gl.gluEndSurface(nurb)
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glIsEnabled(gl.GL_MAP2_VERTEX_3)


def test_redbook_surface(reference):
    compare(reference, surface_scene)


@pytest.mark.parametrize("tolerance", [5.0, 12.0, 50.0, 90.0, 300.0])
def test_sampling_tolerance(reference, tolerance):
    """Finer and coarser grids; at 300 pixels libGLU's coarse rectangle (fans alone)."""
    compare(reference, surface_scene, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


@pytest.mark.parametrize("tolerance", [1.0, 0.4])
def test_patch_halved(reference, tolerance):
    """A step below 1/100 of the range: libGLU halves the patch (t, then s, ...)."""
    compare(reference, surface_scene, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


@pytest.mark.parametrize("mode", ["GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"])
def test_display_modes(reference, mode):
    compare(reference, surface_scene, props=(("GLU_SAMPLING_TOLERANCE", 25.0), ("GLU_DISPLAY_MODE", mode)))


@pytest.mark.parametrize("props", [
    (("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"),),
    (("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.05)),
    (("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 9.0), ("GLU_V_STEP", 5.0)),
    (("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"),
     ("GLU_U_STEP", 7.0)),
    (("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH"), ("GLU_SAMPLING_TOLERANCE", 0.3)),
    (("GLU_SAMPLING_METHOD", "GLU_OBJECT_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.02)),
    (("GLU_U_STEP", 20.0), ("GLU_V_STEP", 30.0), ("GLU_SAMPLING_TOLERANCE", 2.0)),
], ids=["parametric", "parametric-fine", "domain", "domain-outline", "object-path", "object-parametric",
        "steps"])
def test_sampling_methods(reference, props):
    compare(reference, surface_scene, props=props)


def test_multi_span_surface(reference):
    """Three by two cubic/quadratic spans (s order 3 <= t order 4, where Mesa's
    evaluator reads no stale memory)."""
    compare(reference, surface_scene, net=wavy_net(5, 6, seed=3), sknots=clamped(5, 3), tknots=clamped(6, 4),
            scale=0.35, rot=300.0)


def test_rational_surface(reference):
    compare(reference, surface_scene, net=wavy_net(4, 4, seed=5, w=True), rational=True, scale=0.4, rot=310.0)


def test_linear_patch(reference):
    """Order 2 in both directions: libGLU's 'linear' rectangle."""
    compare(reference, surface_scene, net=wavy_net(3, 3, seed=7), sknots=clamped(3, 2), tknots=clamped(3, 2),
            scale=0.4)


def test_color_map_surface(reference):
    """A GL_MAP2_COLOR_4 surface next to the vertex one, COLOR_MATERIAL on."""
    compare(reference, surface_scene, color_map=True)


def normal_map_scene(gl):
    """A GL_MAP2_NORMAL surface beside the vertex one, GL_AUTO_NORMAL off: its normals
    light the surface."""
    view(gl)
    lit(gl)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    nurb = new_nurb(gl, (("GLU_SAMPLING_TOLERANCE", 20.0),))
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
    gl.gluNurbsSurface(nurb, [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], [0.0, 0.0, 1.0, 1.0],
                       [[[-0.6, 0.0, 1.0], [-0.6, 0.3, 1.0]], [[0.0, -0.4, 1.0], [0.2, 0.2, 1.0]],
                        [[0.7, 0.0, 1.0], [0.5, 0.5, 1.0]]], gl.GL_MAP2_NORMAL)
    gl.gluEndSurface(nurb)


def test_normal_map_surface(reference):
    compare(reference, normal_map_scene)


def texture_scene(gl, first_untextured=False):
    """A GL_MAP2_TEXTURE_COORD_2 surface (order 2) beside the vertex one: a checker
    texture, GL_MODULATE."""
    view(gl)
    lit(gl)
    nurb = new_nurb(gl, (("GLU_SAMPLING_TOLERANCE", 20.0),))
    if first_untextured:       # a texture coordinate already set in this batch
        gl.glTexCoord2f(0.3, 0.6)
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
    checker_texture(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glRotatef(25.0, 0.0, 0.0, 1.0)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
    gl.gluNurbsSurface(nurb, [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 1.0, 1.0],
                       [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]], gl.GL_MAP2_TEXTURE_COORD_2)
    gl.gluEndSurface(nurb)


@pytest.mark.parametrize("first_untextured", [False, True])
def test_texture_coordinate_surface(reference, first_untextured):
    """The evaluated texture coordinates reach their vertices, whatever the batch held."""
    compare(reference, texture_scene, first_untextured=first_untextured)


def culling_scene(gl, dx):
    view(gl)
    lit(gl)
    gl.glTranslatef(dx, 0.0, 0.0)
    nurb = new_nurb(gl, (("GLU_CULLING", 1.0), ("GLU_SAMPLING_TOLERANCE", 20.0)))
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
    gl.gluEndSurface(nurb)


@pytest.mark.parametrize("dx", [0.0, 5.0, 30.0])
def test_culling(reference, dx):
    compare(reference, culling_scene, dx=dx)


def sampling_matrices_scene(gl):
    """GLU_AUTO_LOAD_MATRIX off: gluLoadSamplingMatrices' matrices set the sampling."""
    view(gl)
    lit(gl)
    nurb = new_nurb(gl, (("GLU_AUTO_LOAD_MATRIX", 0.0), ("GLU_SAMPLING_TOLERANCE", 10.0)))
    model = np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.float32).reshape(-1)
    proj = np.array(gl.glGetFloatv(gl.GL_PROJECTION_MATRIX), np.float32).reshape(-1)
    gl.gluLoadSamplingMatrices(nurb, model, proj, np.array([0, 0, 40, 30], np.int32))
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
    gl.gluEndSurface(nurb)


def test_load_sampling_matrices(reference):
    compare(reference, sampling_matrices_scene)


def polygon_mode_scene(gl):
    """libGLU reads the polygon mode first and puts GL_FRONT and GL_BACK back after."""
    view(gl)
    lit(gl)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
    nurb = new_nurb(gl, (("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"),))
    gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)     # no begin/end
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)


def test_polygon_mode_restored(reference):
    compare(reference, polygon_mode_scene)


def hill(gl, nurb):
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
    gl.gluEndSurface(nurb)


def list_scene(gl, draw=hill, tolerance=25.0):
    """draw(gl, nurb) compiled into a display list, called rotated."""
    view(gl)
    lit(gl)
    nurb = new_nurb(gl, (("GLU_SAMPLING_TOLERANCE", tolerance),))
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    draw(gl, nurb)
    gl.glEndList()
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glCallList(lst)


def test_display_list(reference):
    """Compiled with the matrices of compile time, as libGLU's GL calls are."""
    compare(reference, list_scene)


# ---- curves -------------------------------------------------------------------------

CURVE = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]
CURVE7 = [[-4.0, -4.0, 0.0], [-3.0, 4.0, 0.0], [-1.0, -4.0, 0.0], [0.0, 4.0, 0.0], [1.0, -3.0, 0.0],
          [3.0, 3.0, 0.0], [4.0, -4.0, 0.0]]


def curve_scene(gl, props=(("GLU_SAMPLING_TOLERANCE", 25.0),), knots=BEZIER, pts=CURVE, rational=False,
                color=False):
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glColor3f(1.0, 1.0, 0.0)
    nurb = new_nurb(gl, props)
    gl.gluBeginCurve(nurb)
    if rational:
        pts = [[x * w, y * w, z * w, w] for (x, y, z), w in zip(pts, (1.0, 3.0, 0.5, 1.0, 2.0, 1.0, 1.0))]
    gl.gluNurbsCurve(nurb, knots, pts, gl.GL_MAP1_VERTEX_4 if rational else gl.GL_MAP1_VERTEX_3)
    if color:
        gl.gluNurbsCurve(nurb, [0.0, 0.0, 1.0, 1.0], [[1.0, 0.0, 0.0, 1.0], [0.0, 0.5, 1.0, 1.0]],
                         gl.GL_MAP1_COLOR_4)
    gl.gluEndCurve(nurb)
    gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN)


@pytest.mark.parametrize("tolerance", [2.0, 25.0, 80.0])
def test_bezier_curve(reference, tolerance):
    compare(reference, curve_scene, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


def test_multi_span_curve(reference):
    compare(reference, curve_scene, knots=clamped(7, 4), pts=CURVE7)


def test_rational_curve(reference):
    compare(reference, curve_scene, knots=clamped(7, 4), pts=CURVE7, rational=True)


@pytest.mark.parametrize("props", [
    (("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.2)),
    (("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 6.0)),
    (("GLU_SAMPLING_TOLERANCE", 0.2),),
], ids=["parametric", "domain", "halved"])
def test_curve_sampling(reference, props):
    compare(reference, curve_scene, props=props, knots=clamped(7, 4), pts=CURVE7)


def test_color_curve(reference):
    compare(reference, curve_scene, color=True)


# ---- properties and errors ------------------------------------------------------------

PROPS = ("GLU_SAMPLING_TOLERANCE", "GLU_PARAMETRIC_TOLERANCE", "GLU_SAMPLING_METHOD", "GLU_U_STEP",
         "GLU_V_STEP", "GLU_DISPLAY_MODE", "GLU_CULLING", "GLU_AUTO_LOAD_MATRIX", "GLU_NURBS_MODE")


def log_values(gl, values):
    """Values the harness can compare: through the current texture coordinate."""
    values = list(values) + [0.0] * (-len(values) % 4)
    for i in range(0, len(values), 4):
        gl.glTexCoord4f(*values[i:i + 4])
        gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)


def properties_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    nurb = gl.gluNewNurbsRenderer()
    errors = []
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_ERROR, lambda e: errors.append(float(e)))

    def get_all():
        out = []
        for name in PROPS:
            data = np.zeros(1, np.float32)
            gl.gluGetNurbsProperty(nurb, getattr(gl, name), data)
            out.append(float(data[0]))
        return out
    values = get_all()
    for name, value in (("GLU_SAMPLING_TOLERANCE", 12.5), ("GLU_PARAMETRIC_TOLERANCE", 0.25),
                        ("GLU_SAMPLING_METHOD", gl.GLU_DOMAIN_DISTANCE), ("GLU_U_STEP", -3.0),
                        ("GLU_V_STEP", 7.0), ("GLU_DISPLAY_MODE", gl.GLU_OUTLINE_PATCH), ("GLU_CULLING", 2.0),
                        ("GLU_AUTO_LOAD_MATRIX", 0.0),
                        ("GLU_DISPLAY_MODE", 5.0), ("GLU_SAMPLING_METHOD", 3.0), ("GLU_INSIDE", 1.0)):
        gl.gluNurbsProperty(nurb, getattr(gl, name), value)
    values += get_all()
    gl.gluGetNurbsProperty(nurb, gl.GLU_INSIDE, np.zeros(1, np.float32))
    log_values(gl, values + errors)


def test_properties(reference):
    compare(reference, properties_scene)


def errors_scene(gl):
    view(gl)
    nurb = gl.gluNewNurbsRenderer()
    errors = []
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_ERROR, lambda e: errors.append(float(e)))
    gl.gluEndSurface(nurb)                                   # 13: no gluBeginSurface
    gl.gluEndCurve(nurb)                                     # 7: no gluBeginCurve
    gl.gluBeginSurface(nurb)
    gl.gluBeginSurface(nurb)                                 # 27: nested (ends the first)
    gl.gluNurbsSurface(nurb, [0.0] * 8, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)   # 3: empty range
    gl.gluNurbsSurface(nurb, [0.0] * 5 + [1.0] * 4, BEZIER, redbook_net() + [redbook_net()[0]],
                       gl.GL_MAP2_VERTEX_3)                  # 5: multiplicity above the order
    gl.gluEndSurface(nurb)
    gl.gluBeginCurve(nurb)
    gl.gluBeginCurve(nurb)                                   # 6
    gl.gluNurbsCurve(nurb, BEZIER, CURVE, 0x1234)             # 35: no such map
    gl.gluEndCurve(nurb)
    log_values(gl, errors)
    gl.glGetError()


def test_error_callback(reference):
    compare(reference, errors_scene)


def test_pyopengl_checks():
    """PyOpenGL refuses bad orders and decreasing knots before libGLU (GLUError: a
    ValueError here); with error checking off they go to libGLU's callback."""
    from fixedgl import context
    context.create_headless(16, 16)
    nurb = fglu.gluNewNurbsRenderer()
    codes = []
    fglu.gluNurbsCallback(nurb, fglu.GLU_NURBS_ERROR, codes.append)
    with pytest.raises(ValueError):
        fglu.gluNurbsCurve(nurb, [0.0, 0.5, 0.2, 0.0, 1.0, 1.0, 1.0, 1.0], CURVE, fixedgl.GL.GL_MAP1_VERTEX_3)
    with pytest.raises(ValueError):
        fglu.gluNurbsCurve(nurb, [0.0] * 10 + [1.0] * 10, [[0.0, 0.0, 0.0]], fixedgl.GL.GL_MAP1_VERTEX_3)
    fixedgl.ERROR_CHECKING = False
    try:
        fglu.gluNurbsCurve(nurb, [0.0, 0.5, 0.2, 0.0, 1.0, 1.0, 1.0, 1.0], CURVE, fixedgl.GL.GL_MAP1_VERTEX_3)
    finally:
        fixedgl.ERROR_CHECKING = True
    assert codes == [fglu.GLU_NURBS_ERROR4]


def test_c_call_forms():
    """C's gluNurbsSurface / gluNurbsCurve (counts, strides in floats) draw what the
    PyOpenGL forms draw."""
    net = np.array(redbook_net(), np.float32)
    padded = np.zeros((4, 4, 5), np.float32)
    padded[..., :3] = net

    def c_form(gl):
        view(gl)
        lit(gl)
        nurb = gl.gluNewNurbsRenderer()
        gl.gluNurbsSurface(nurb, 8, BEZIER, 8, BEZIER, 20, 5, padded.reshape(-1), 4, 4, gl.GL_MAP2_VERTEX_3)
        gl.gluNurbsCurve(nurb, 8, BEZIER, 4, np.array([p + [9.0] for p in CURVE]).reshape(-1), 4,
                         gl.GL_MAP1_VERTEX_3)

    def py_form(gl):
        view(gl)
        lit(gl)
        nurb = gl.gluNewNurbsRenderer()
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, net, gl.GL_MAP2_VERTEX_3)
        gl.gluNurbsCurve(nurb, BEZIER, CURVE, gl.GL_MAP1_VERTEX_3)
    a, _ = run_fixedgl(c_form)
    b, _ = run_fixedgl(py_form)
    assert (a[..., :3] > 0).any()
    assert np.array_equal(a, b)


# ---- GLU_NURBS_TESSELLATOR: the callbacks' values ------------------------------------

def tessellator_scene(gl, kind="surface", callbacks=("BEGIN", "VERTEX", "NORMAL", "END"), data=False,
                      props=(("GLU_SAMPLING_TOLERANCE", 40.0),), net=None, rational=False, color=False):
    """The callbacks' calls, logged through the current texture coordinate as
    (code, values...): BEGIN 1, VERTEX 2, NORMAL 3, COLOR 4, END 5."""
    view(gl)
    nurb = new_nurb(gl, props + (("GLU_NURBS_MODE", "GLU_NURBS_TESSELLATOR"),))
    calls = []
    codes = {"BEGIN": 1, "VERTEX": 2, "NORMAL": 3, "COLOR": 4, "END": 5}

    def recorder(name):
        def call(*args):
            if data:
                assert args[-1] == "user data"
                args = args[:-1]
            calls.append([float(codes[name])] + [float(a) for a in (args[0] if args and name != "BEGIN" else args)])
        return call
    if data:
        gl.gluNurbsCallbackData(nurb, "user data")
    for name in callbacks:
        gl.gluNurbsCallback(nurb, getattr(gl, f"GLU_NURBS_{name}" + ("_DATA" if data else "")), recorder(name))
    if kind == "surface":
        gl.gluBeginSurface(nurb)
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, net or redbook_net(),
                           gl.GL_MAP2_VERTEX_4 if rational else gl.GL_MAP2_VERTEX_3)
        if color:
            cols = [[[1.0, 0.2, 0.2, 1.0], [0.2, 1.0, 0.2, 1.0]], [[0.2, 0.2, 1.0, 1.0], [1.0, 1.0, 0.2, 1.0]]]
            gl.gluNurbsSurface(nurb, [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 1.0, 1.0], cols, gl.GL_MAP2_COLOR_4)
        gl.gluEndSurface(nurb)
    else:
        gl.gluBeginCurve(nurb)
        gl.gluNurbsCurve(nurb, clamped(7, 4), CURVE7, gl.GL_MAP1_VERTEX_3)
        gl.gluEndCurve(nurb)
    data_out = np.zeros(1, np.float32)
    gl.gluGetNurbsProperty(nurb, gl.GLU_NURBS_MODE, data_out)
    log_values(gl, [float(data_out[0]), float(len(calls))])
    for c in calls:
        log_values(gl, (c + [0.0] * 4)[:4])
        if len(c) > 4:
            log_values(gl, c[4:])
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)


@pytest.mark.parametrize("variant", [
    {},
    {"callbacks": ("BEGIN", "VERTEX", "END")},
    {"rational": True, "net": wavy_net(4, 4, seed=5, w=True)},
    {"color": True, "callbacks": ("BEGIN", "VERTEX", "NORMAL", "COLOR", "END")},
    {"props": (("GLU_SAMPLING_TOLERANCE", 300.0),)},
    {"props": (("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 5.0), ("GLU_V_STEP", 3.0))},
    {"props": (("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 3.0), ("GLU_V_STEP", 6.0))},
    {"kind": "curve"},
], ids=["surface", "no-normals", "rational", "color", "coarse", "grid-u", "grid-v", "curve"])
def test_tessellator_callbacks(reference, variant):
    compare(reference, tessellator_scene, **variant)


def test_tessellator_data_callbacks():
    """The _DATA callbacks get gluNurbsCallbackData's object and the same values
    (PyOpenGL's gluNurbsCallbackData fails to pass a Python object to libGLU)."""
    plain = run_fixedgl(tessellator_scene)[1]
    with_data = run_fixedgl(lambda gl: tessellator_scene(gl, data=True))[1]
    assert len(plain) > 20 and len(plain) == len(with_data)
    assert all(a[0] == b[0] and np.array_equal(a[1], b[1]) for a, b in zip(plain, with_data))


def test_glu_strings_as_libglu():
    """gluErrorString for every GL, GLU, NURBS and tessellator code (and codes around
    them), gluGetString and gluCheckExtension, against libGLU's."""
    import os
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from OpenGL import GLU as PGLU
    codes = list(range(0, 0x510)) + list(range(100890, 100910)) + list(range(100140, 100170)) + \
        list(range(100240, 100300))
    for code in codes:
        assert fglu.gluErrorString(code) == PGLU.gluErrorString(code), code
    for name in (fglu.GLU_VERSION, fglu.GLU_EXTENSIONS, 0, 5):
        assert fglu.gluGetString(name) == PGLU.gluGetString(name)
    ext = PGLU.gluGetString(fglu.GLU_EXTENSIONS)
    for name in (b"GLU_EXT_nurbs_tessellator", b"GLU_EXT_object_space_tess", b"GLU_EXT", b"", b"nurbs"):
        for string in (ext, b"", b"a b", name):
            assert bool(fglu.gluCheckExtension(name, string)) == bool(PGLU.gluCheckExtension(name, string)), \
                (name, string)


def test_bezier_conversion_kept():
    """Equal knots, control points and orders share one (read-only) Bezier conversion;
    another control point converts afresh, the same values as with nothing kept."""
    from fixedgl import nurbs
    from fixedgl.enums import GL
    GL_MAP2_VERTEX_3 = GL["GL_MAP2_VERTEX_3"]
    rng = np.random.default_rng(7)
    knots = ([0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0],) * 2
    net = rng.standard_normal((5, 5, 3)).astype(np.float32)
    a = nurbs._Quilt(GL_MAP2_VERTEX_3, knots, net, (4, 4))
    b = nurbs._Quilt(GL_MAP2_VERTEX_3, knots, net.copy(), (4, 4))
    assert b.spans[0][0] is a.spans[0][0] and not a.spans[0][0].flags.writeable
    moved = net.copy()
    moved[2, 2, 2] += 1.0
    c = nurbs._Quilt(GL_MAP2_VERTEX_3, knots, moved, (4, 4))
    nurbs._SPANS.clear()
    fresh = nurbs._Quilt(GL_MAP2_VERTEX_3, knots, moved, (4, 4))
    assert c.spans[0][0] is not a.spans[0][0] and c.breaks == fresh.breaks
    assert all(np.array_equal(x, y) for r, s in zip(c.spans, fresh.spans) for x, y in zip(r, s))
    assert not all(np.array_equal(x, y) for r, s in zip(c.spans, a.spans) for x, y in zip(r, s))
