"""Trimmed GLU NURBS surfaces against libGLU + Mesa: the trim grammar and its GLU
errors, the surfaces fixedgl draws (one counter-clockwise pwl rectangle: whole domain,
inside, across spans, outside the domain, halved patches, every display mode, the
GLU_NURBS_TESSELLATOR callbacks value for value) and NotSupported for the rest."""
import numpy as np
import pytest

import fixedgl
from fixedgl import GLU as fglu
from tests.harness import compare, run_fixedgl
from tests.test_evaluators import checker_texture
from tests.test_nurbs import BEZIER, clamped, list_scene, lit, log_values, new_nurb, redbook_net, view, wavy_net

SQUARE = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]
INNER = [[0.2, 0.15], [0.85, 0.15], [0.85, 0.7], [0.2, 0.7], [0.2, 0.15]]


def add_loops(gl, nurb, loops):
    """loops: [[("pwl", points) or ("nurbs", knots, points) or ("curve", [pieces])...]...]."""
    for loop in loops:
        gl.gluBeginTrim(nurb)
        for piece in loop:
            if piece[0] == "curve":
                gl.gluBeginCurve(nurb)
                for sub in piece[1]:
                    add_piece(gl, nurb, sub)
                gl.gluEndCurve(nurb)
            else:
                add_piece(gl, nurb, piece)
        gl.gluEndTrim(nurb)


def add_piece(gl, nurb, piece):
    if piece[0] == "pwl":
        gl.gluPwlCurve(nurb, piece[1], gl.GLU_MAP1_TRIM_2)
    else:
        gl.gluNurbsCurve(nurb, piece[1], piece[2], gl.GLU_MAP1_TRIM_3 if len(piece[2][0]) == 3 else gl.GLU_MAP1_TRIM_2)


def draw_trimmed(gl, nurb, loops, net, sknots, tknots, rational=False):
    """One surface (surface.c's hill unless net) trimmed by loops: the error codes."""
    errors = []
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_ERROR, lambda e: errors.append(float(e)))
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, sknots, tknots, net or redbook_net(),
                       gl.GL_MAP2_VERTEX_4 if rational else gl.GL_MAP2_VERTEX_3)
    add_loops(gl, nurb, loops)
    gl.gluEndSurface(nurb)
    return errors


def trimmed_scene(gl, loops=((("pwl", INNER),),), props=(("GLU_SAMPLING_TOLERANCE", 25.0),), net=None,
                  sknots=BEZIER, tknots=BEZIER, rot=330.0, scale=0.5, rational=False):
    """surface.c's hill (or net) trimmed by loops, lit."""
    view(gl, rot, scale)
    lit(gl)
    errors = draw_trimmed(gl, new_nurb(gl, props), loops, net, sknots, tknots, rational)
    log_values(gl, errors + [-1.0])
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)


def rect(s0, t0, s1, t1):
    return [[s0, t0], [s1, t0], [s1, t1], [s0, t1], [s0, t0]]


@pytest.mark.parametrize("loops", [
    [[("pwl", SQUARE)]],
    [[("pwl", INNER)]],
    [[("pwl", [[0.2, 0.15], [0.5, 0.15], [0.85, 0.15], [0.85, 0.7], [0.2, 0.7], [0.2, 0.4], [0.2, 0.15]])]],
    [[("pwl", INNER[:2]), ("pwl", INNER[1:3]), ("pwl", INNER[2:])]],
    [[("pwl", rect(-0.5, 0.3, 0.6, 1.7))]],
], ids=["domain", "inner", "side-points", "pieces", "past-domain"])
def test_rectangle(reference, loops):
    compare(reference, trimmed_scene, loops=loops)


TWO = [[("pwl", rect(0.05, 0.1, 0.4, 0.9))], [("pwl", rect(0.5, 0.55, 0.95, 0.8))]]
THREE = TWO + [[("pwl", rect(0.5, 0.05, 0.9, 0.4))]]


@pytest.mark.parametrize("tolerance", [25.0, 2.0])
@pytest.mark.parametrize("loops", [TWO, THREE], ids=["two", "three"])
def test_rectangles_apart(reference, loops, tolerance):
    """Several loops apart: each its own region (halved at 2)."""
    compare(reference, trimmed_scene, loops=loops, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


@pytest.mark.parametrize("mode", ["GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"])
def test_rectangles_apart_display_modes(reference, mode):
    compare(reference, trimmed_scene, loops=THREE, props=(("GLU_SAMPLING_TOLERANCE", 25.0), ("GLU_DISPLAY_MODE", mode)))


@pytest.mark.parametrize("tolerance", [8.0, 90.0, 400.0, 5.0, 2.0, 0.6])
def test_rectangle_sampling(reference, tolerance):
    """Finer and coarser grids, the coarse rectangle (fans alone), and patches libGLU
    halves (5, 2, 0.6: the loop's sides cut, the cracks filled by arc_split's fans)."""
    compare(reference, trimmed_scene, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


@pytest.mark.parametrize("tolerance", [25.0, 3.0])
def test_rectangle_across_spans(reference, tolerance):
    """Across three by two spans: the span lines cut it, tessellated as the patch
    border; one side on a knot line; halved spans (3)."""
    compare(reference, trimmed_scene, loops=[[("pwl", rect(0.4, 0.7, 2.6, 2.0))]], net=wavy_net(5, 6, seed=3),
            sknots=clamped(5, 3), tknots=clamped(6, 4), scale=0.35, rot=300.0,
            props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


@pytest.mark.parametrize("mode", ["GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"])
def test_rectangle_display_modes(reference, mode):
    compare(reference, trimmed_scene, props=(("GLU_SAMPLING_TOLERANCE", 25.0), ("GLU_DISPLAY_MODE", mode)))


def tess_trim_scene(gl, loops=((("pwl", INNER),),), props=(("GLU_SAMPLING_TOLERANCE", 25.0),), net=None,
                    sknots=BEZIER, tknots=BEZIER):
    """GLU_NURBS_TESSELLATOR: the callbacks' calls logged as (code, values...): BEGIN 1,
    VERTEX 2, NORMAL 3, END 5."""
    view(gl)
    nurb = new_nurb(gl, props + (("GLU_NURBS_MODE", "GLU_NURBS_TESSELLATOR"),))
    calls = []
    for name, code in (("BEGIN", 1.0), ("VERTEX", 2.0), ("NORMAL", 3.0), ("END", 5.0)):
        def call(*args, code=code):
            calls.append([code] + ([float(a) for a in args[0]] if args and code != 1.0 else [float(a) for a in args]))
        gl.gluNurbsCallback(nurb, getattr(gl, f"GLU_NURBS_{name}"), call)
    errors = draw_trimmed(gl, nurb, loops, net, sknots, tknots)
    log_values(gl, errors + [-1.0, float(len(calls))])
    for c in calls:
        log_values(gl, c)


@pytest.mark.parametrize("variant", [
    {},
    {"loops": [[("pwl", SQUARE)]]},
    {"loops": [[("pwl", rect(-0.5, 0.3, 0.6, 1.7))]]},
    {"props": (("GLU_SAMPLING_TOLERANCE", 8.0),)},
    {"props": (("GLU_SAMPLING_TOLERANCE", 400.0),)},
    {"props": (("GLU_SAMPLING_TOLERANCE", 25.0), ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"))},
    {"props": (("GLU_SAMPLING_TOLERANCE", 2.0),)},
    {"props": (("GLU_SAMPLING_TOLERANCE", 2.0),), "loops": [[("pwl", SQUARE)]]},
    {"props": (("GLU_SAMPLING_TOLERANCE", 2.0),), "loops": ()},
    {"props": (("GLU_SAMPLING_TOLERANCE", 2.0), ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"))},
    {"props": (("GLU_SAMPLING_TOLERANCE", 2.0), ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")), "loops": ()},
    {"loops": [[("pwl", rect(0.4, 0.7, 2.6, 2.0))]], "net": wavy_net(5, 6, seed=3), "sknots": clamped(5, 3),
     "tknots": clamped(6, 4)},
    {"loops": [[("pwl", rect(0.4, 0.7, 2.6, 2.0))]], "net": wavy_net(5, 6, seed=3), "sknots": clamped(5, 3),
     "tknots": clamped(6, 4), "props": (("GLU_SAMPLING_TOLERANCE", 3.0),)},
    {"loops": (), "net": wavy_net(5, 6, seed=3), "sknots": clamped(5, 3), "tknots": clamped(6, 4),
     "props": (("GLU_SAMPLING_TOLERANCE", 3.0),)},
    {"loops": TWO},
    {"loops": THREE, "props": (("GLU_SAMPLING_TOLERANCE", 2.0),)},
    {"loops": THREE, "props": (("GLU_SAMPLING_TOLERANCE", 2.0), ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"))},
    {"loops": [[("pwl", rect(0.4, 0.7, 0.9, 2.0))], [("pwl", rect(1.2, 0.2, 2.6, 2.5))]], "net": wavy_net(5, 6, seed=3),
     "sknots": clamped(5, 3), "tknots": clamped(6, 4), "props": (("GLU_SAMPLING_TOLERANCE", 3.0),)},
], ids=["inner", "domain", "past-domain", "fine", "coarse", "outline-patch", "halved", "halved-domain",
        "halved-untrimmed", "halved-outline-patch", "halved-outline-patch-untrimmed", "spans",
        "spans-halved", "spans-halved-untrimmed", "two-loops", "three-loops-halved", "three-loops-outline-patch",
        "two-loops-spans-halved"])
def test_tessellator_callbacks(reference, variant):
    """The callbacks' vertex and normal streams, value for value, in libGLU's order."""
    compare(reference, tess_trim_scene, **variant)


def test_trim_changes_the_surface(reference):
    """The trimmed frames are not the untrimmed surface's."""
    trimmed, _ = compare(reference, trimmed_scene)
    whole, _ = compare(reference, trimmed_scene, loops=())
    assert (trimmed[..., :3] > 0).sum() < 0.8 * (whole[..., :3] > 0).sum()


def grammar_scene(gl):
    """Trims out of place, nested, empty, mixed; libGLU's error codes, and the surfaces
    it still draws (the error-free ones, and those its implicit begin / end make)."""
    view(gl)
    lit(gl)
    nurb = new_nurb(gl, (("GLU_SAMPLING_TOLERANCE", 30.0),))
    errors = []
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_ERROR, lambda e: errors.append(float(e)))
    net = redbook_net()

    def surface(body, end=True):
        gl.gluBeginSurface(nurb)
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, net, gl.GL_MAP2_VERTEX_3)
        body()
        if end:
            gl.gluEndSurface(nurb)
        errors.append(-1.0)
    gl.gluEndTrim(nurb)                                             # 17
    gl.gluPwlCurve(nurb, INNER, gl.GLU_MAP1_TRIM_2)                 # 19: outside a trim
    errors.append(-1.0)
    surface(lambda: gl.gluPwlCurve(nurb, INNER, gl.GLU_MAP1_TRIM_2))    # 19: drawn untrimmed
    gl.glTranslatef(0.0, 0.0, 0.5)

    def nested():
        gl.gluBeginTrim(nurb)
        gl.gluBeginTrim(nurb)                                       # 16, 18 (the first is empty)
        gl.gluPwlCurve(nurb, INNER, gl.GLU_MAP1_TRIM_2)
        gl.gluEndTrim(nurb)
    surface(nested)

    def unended():
        gl.gluBeginTrim(nurb)
        gl.gluPwlCurve(nurb, rect(0.1, 0.1, 0.4, 0.9), gl.GLU_MAP1_TRIM_2)
    surface(unended)                                                # 12: trimmed, drawn
    for first, second in (("pwl", "nurbs"), ("nurbs", "pwl")):       # 24, 21
        surface(lambda: add_loops(gl, nurb, [[("curve", [
            ("pwl", INNER) if k == "pwl" else ("nurbs", [0.0, 0.0, 1.0, 1.0], [[0.2, 0.15], [0.85, 0.15]])
            for k in (first, second)])]]))
    gl.glTranslatef(0.0, 0.0, -1.0)
    surface(lambda: add_loops(gl, nurb, [[("curve", [("pwl", rect(0.5, 0.2, 0.9, 0.6)), ("pwl", INNER)])]]))
    gl.gluBeginTrim(nurb)                                           # 15: an implicit surface,
    gl.gluPwlCurve(nurb, rect(0.05, 0.6, 0.5, 0.95), gl.GLU_MAP1_TRIM_2)
    gl.gluEndTrim(nurb)
    gl.gluNurbsSurface(nurb, BEZIER, BEZIER, net, gl.GL_MAP2_VERTEX_3)  # which this ends
    gl.gluEndSurface(nurb)                                          # 13
    gl.gluEndTrim(nurb)                                             # 17
    log_values(gl, errors)


def test_trim_grammar_errors(reference):
    compare(reference, grammar_scene)


@pytest.mark.parametrize("loops, name", [
    ([[("nurbs", BEZIER, [[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8]])]], "not closed"),
    ([[("pwl", rect(0.2, 0.2, 0.8, 0.8)[::-1])]], "GLU error 28"),
], ids=["open-cubic", "clockwise"])
def test_not_supported(loops, name):
    """Trimming fixedgl does not draw raises NotSupported at gluEndSurface, naming it,
    before any GL call; the renderer is usable after."""
    def scene(gl):
        view(gl)
        nurb = new_nurb(gl)
        gl.gluBeginSurface(nurb)
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
        add_loops(gl, nurb, loops)
        with pytest.raises(fixedgl.NotSupported, match="trimmed GLU NURBS") as e:
            gl.gluEndSurface(nurb)
        assert name in str(e.value)
        assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 0
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
    img, _ = run_fixedgl(scene)
    assert (img[..., :3] > 0).any()


def test_outside_trim_curves_not_supported():
    nurb = fglu.gluNewNurbsRenderer()
    with pytest.raises(fixedgl.NotSupported, match="GLU_MAP1_TRIM"):
        fglu.gluNurbsCurve(nurb, [0.0, 0.0, 1.0, 1.0], [[0.0, 0.0], [1.0, 1.0]], fglu.GLU_MAP1_TRIM_2)
    with pytest.raises(ValueError):
        fglu.gluPwlCurve(nurb, [[0.0, 0.0], [1.0, 1.0]], fixedgl.GL.GL_MAP1_VERTEX_3)


def test_c_form_and_rational_pwl():
    """C's gluPwlCurve (count, data, stride in floats) and GLU_MAP1_TRIM_3 points
    (s w, t w, w) trim as the PyOpenGL GLU_MAP1_TRIM_2 form (PyOpenGL's own
    GLU_MAP1_TRIM_3 form fails: it reads a GLU_MAP_TRIM_3 it lacks)."""
    def scene(gl, form):
        view(gl)
        lit(gl)
        nurb = new_nurb(gl, (("GLU_SAMPLING_TOLERANCE", 25.0),))
        gl.gluBeginSurface(nurb)
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
        gl.gluBeginTrim(nurb)
        if form == "py":
            gl.gluPwlCurve(nurb, INNER, gl.GLU_MAP1_TRIM_2)
        elif form == "c":
            gl.gluPwlCurve(nurb, 5, [v for p in INNER for v in p + [7.0]], 3, gl.GLU_MAP1_TRIM_2)
        else:
            gl.gluPwlCurve(nurb, 5, [v for p in INNER for v in (p[0] * 4.0, p[1] * 4.0, 4.0)], 3, gl.GLU_MAP1_TRIM_3)
        gl.gluEndTrim(nurb)
        gl.gluEndSurface(nurb)
    py = run_fixedgl(lambda gl: scene(gl, "py"))[0]
    whole = run_fixedgl(lambda gl: trimmed_scene(gl, loops=()))[0]
    assert not np.array_equal(py, whole)
    for form in ("c", "rational"):
        assert np.array_equal(run_fixedgl(lambda gl: scene(gl, form))[0], py)


@pytest.mark.parametrize("props", [
    (("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 9.0), ("GLU_V_STEP", 5.0)),
    (("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.05)),
    (("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH"), ("GLU_SAMPLING_TOLERANCE", 0.3)),
    (("GLU_SAMPLING_TOLERANCE", 2.0), ("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON")),
], ids=["domain", "parametric", "object-path", "halved-outline-polygon"])
def test_rectangle_sampling_methods(reference, props):
    """libGLU keeps its domain-distance shortcut for untrimmed surfaces: trimmed ones
    are sampled and split as any."""
    compare(reference, trimmed_scene, loops=THREE, props=props)


@pytest.mark.parametrize("tolerance", [25.0, 2.0])
def test_rational_trimmed(reference, tolerance):
    compare(reference, trimmed_scene, net=wavy_net(4, 4, seed=5, w=True), rational=True, loops=TWO, rot=310.0,
            scale=0.4, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


def test_untrimmed_halved_asymmetric(reference):
    """An untrimmed asymmetric patch halved: libGLU halves on the s flag alone, and its
    crack fans come in its bins' order (the symmetric hill hides both)."""
    compare(reference, tess_trim_scene, loops=(), net=wavy_net(4, 4, seed=11),
            props=(("GLU_SAMPLING_TOLERANCE", 3.0),))


def two_loops(gl, nurb):
    draw_trimmed(gl, nurb, TWO, None, BEZIER, BEZIER)


def test_display_list(reference):
    """A trimmed surface compiled into a display list (sampled at compile time)."""
    compare(reference, list_scene, draw=two_loops, tolerance=5.0)


def c_pwl_scene(gl):
    """C's gluPwlCurve with another map type (22), an unknown type (35), a negative
    count (33) or stride (34): each error, and the surface not drawn (libGLU's raw
    entry point on the reference: PyOpenGL's wrapper refuses these first)."""
    import numpy
    if gl._modules[0].__name__.startswith("OpenGL"):
        from OpenGL.raw.GLU import gluPwlCurve as pwl
    else:
        pwl = gl.gluPwlCurve
    view(gl)
    lit(gl)
    nurb = new_nurb(gl, (("GLU_SAMPLING_TOLERANCE", 30.0),))
    errors = []
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_ERROR, lambda e: errors.append(float(e)))
    data = numpy.array(INNER, numpy.float32).reshape(-1)
    for count, stride, type in ((5, 2, gl.GL_MAP1_VERTEX_3), (5, 2, 0x1234), (-1, 2, gl.GLU_MAP1_TRIM_2),
                                (5, -2, gl.GLU_MAP1_TRIM_2), (5, 2, gl.GLU_MAP1_TRIM_2)):
        gl.gluBeginSurface(nurb)
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
        gl.gluBeginTrim(nurb)
        pwl(nurb, count, data, stride, type)
        gl.gluEndTrim(nurb)
        gl.gluEndSurface(nurb)
        gl.glTranslatef(0.0, 0.0, 0.3)
        errors.append(-1.0)
    log_values(gl, errors)


def test_c_pwl_errors(reference):
    compare(reference, c_pwl_scene)


# ---- NURBS trim curves: libGLU's samples (trim.c's hole) ------------------------------

TRIM_C_CURVE = [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]]
TRIM_C = [[("pwl", SQUARE)], [("nurbs", BEZIER, TRIM_C_CURVE), ("pwl", [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]])]]

# trim regions that are not rectangles apart: libGLU's subdivider splits them where they
# are not t-monotone and samples each piece with its monotone-polygon tessellator
# (fixedgl/nurbtess.py); pieces that are rectangles go to the rectangle slicer
REGIONS = {
    "trim.c": TRIM_C,
    "square-hole": [[("pwl", SQUARE)], [("pwl", rect(0.3, 0.3, 0.7, 0.7)[::-1])]],
    "diamond-hole": [[("pwl", SQUARE)], [("pwl", [[0.5, 0.2], [0.3, 0.5], [0.5, 0.8], [0.7, 0.5], [0.5, 0.2]])]],
    "nested": [[("pwl", SQUARE)], [("pwl", rect(0.3, 0.3, 0.7, 0.7))]],
    "touching": [[("pwl", rect(0.1, 0.1, 0.5, 0.5))], [("pwl", rect(0.5, 0.1, 0.9, 0.5))]],
    "triangle": [[("pwl", [[0.1, 0.1], [0.9, 0.1], [0.5, 0.9], [0.1, 0.1]])]],
    "pentagon": [[("pwl", [[0.2, 0.1], [0.8, 0.15], [0.9, 0.6], [0.5, 0.9], [0.1, 0.55], [0.2, 0.1]])]],
    "mid-side-start": [[("pwl", [[0.5, 0.1], [0.9, 0.1], [0.9, 0.9], [0.1, 0.9], [0.1, 0.1], [0.5, 0.1]])]],
    "triangle-hole": [[("pwl", SQUARE)], [("pwl", [[0.3, 0.3], [0.5, 0.7], [0.7, 0.3], [0.3, 0.3]])]],
    "two-holes": [[("pwl", SQUARE)], [("pwl", [[0.2, 0.2], [0.3, 0.45], [0.4, 0.2], [0.2, 0.2]])],
                  [("pwl", [[0.6, 0.5], [0.7, 0.8], [0.8, 0.5], [0.6, 0.5]])]],
    "linear-nurbs-triangle": [[("nurbs", [0.0, 0.0, 1.0, 1.0], [[0.0, 0.0], [1.0, 0.0]]),
                               ("pwl", [[1.0, 0.0], [0.5, 1.0], [0.0, 0.0]])]],
    "lens": [[("nurbs", BEZIER, [[0.2, 0.5], [0.4, 0.1], [0.6, 0.1], [0.8, 0.5]]),
              ("nurbs", BEZIER, [[0.8, 0.5], [0.6, 0.9], [0.4, 0.9], [0.2, 0.5]])]],
    "two-arc-hole": [[("pwl", SQUARE)], [("nurbs", BEZIER, [[0.3, 0.5], [0.3, 0.8], [0.7, 0.8], [0.7, 0.5]]),
                                         ("pwl", [[0.7, 0.5], [0.3, 0.5]])]],
    "hole-past-domain": [[("pwl", rect(-0.2, -0.2, 1.2, 1.2))],
                         [("pwl", [[0.5, 0.2], [0.3, 0.5], [0.5, 0.8], [0.7, 0.5], [0.5, 0.2]])]],
}
REGION_CASES = [(k, 25.0) for k in REGIONS] + [(k, 8.0) for k in REGIONS if k != "nested"]


SPANS = {"net": wavy_net(5, 6, seed=3), "sknots": clamped(5, 3), "tknots": clamped(6, 4)}   # 3 x 3 spans


def scaled(loops, k):
    """The loops with their points (and NURBS knots) scaled by k."""
    return [[(p[0], [[x * k, y * k] for x, y in p[1]]) if p[0] == "pwl" else
             (p[0], [v * k for v in p[1]], [[x * k, y * k] for x, y in p[2]]) for p in loop] for loop in loops]


@pytest.mark.parametrize("name", ["trim.c", "square-hole", "triangle-hole", "two-holes", "pentagon"])
@pytest.mark.parametrize("tolerance", [25.0, 3.0])
def test_region_across_spans(reference, name, tolerance):
    """Regions on a surface of three by three spans (the loops split at the span lines,
    the joins tessellated at each span's border rates): the stream value for value."""
    compare(reference, tess_trim_scene, loops=scaled(REGIONS[name], 3.0),
            props=(("GLU_SAMPLING_TOLERANCE", tolerance),), **SPANS)


def test_region_across_spans_frame(reference):
    compare(reference, trimmed_scene, loops=scaled(REGIONS["trim.c"], 3.0), **SPANS)


@pytest.mark.parametrize("name", ["trim.c", "square-hole", "triangle-hole"])
@pytest.mark.parametrize("mode", ["GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"])
@pytest.mark.parametrize("tolerance", [25.0, 8.0])
def test_region_display_modes(reference, name, mode, tolerance):
    compare(reference, trimmed_scene, loops=REGIONS[name],
            props=(("GLU_SAMPLING_TOLERANCE", tolerance), ("GLU_DISPLAY_MODE", mode)))


@pytest.mark.parametrize("mode", ["GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"])
def test_region_display_modes_callbacks(reference, mode):
    compare(reference, tess_trim_scene, loops=REGIONS["trim.c"],
            props=(("GLU_SAMPLING_TOLERANCE", 25.0), ("GLU_DISPLAY_MODE", mode)))


def region_trim_c(gl, nurb):
    draw_trimmed(gl, nurb, TRIM_C, None, BEZIER, BEZIER)


@pytest.mark.parametrize("tolerance", [25.0, 5.0])
def test_region_display_list(reference, tolerance):
    """trim.c's region compiled into a display list (its draws kept, then called)."""
    compare(reference, list_scene, draw=region_trim_c, tolerance=tolerance)


@pytest.mark.parametrize("tolerance", [25.0, 5.0])
def test_region_rational(reference, tolerance):
    compare(reference, trimmed_scene, net=wavy_net(4, 4, seed=5, w=True), rational=True, loops=TRIM_C, rot=310.0,
            scale=0.4, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


def textured_region_scene(gl):
    """A pwl hole in a surface with a GL_MAP2_TEXTURE_COORD_2 map: a checker texture."""
    view(gl)
    lit(gl)
    nurb = new_nurb(gl, (("GLU_SAMPLING_TOLERANCE", 20.0),))
    checker_texture(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
    gl.gluNurbsSurface(nurb, [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 1.0, 1.0],
                       [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]], gl.GL_MAP2_TEXTURE_COORD_2)
    add_loops(gl, nurb, REGIONS["diamond-hole"])
    gl.gluEndSurface(nurb)


def test_region_textured(reference):
    compare(reference, textured_region_scene)


def star(rng, cx, cy, r0, r1, n, clockwise):
    """A closed pwl star of n points around (cx, cy), radii in [r0, r1]."""
    pts = []
    for k in range(n):
        a = 2 * np.pi * k / n + rng.uniform(-0.2, 0.2)
        r = rng.uniform(r0, r1)
        pts.append([round(cx + r * np.cos(a), 3), round(cy + r * np.sin(a), 3)])
    pts = pts[::-1] if clockwise else pts
    return pts + [pts[0]]


def random_region(seed):
    """A star-shaped loop, a star hole in the square or two: (loops, tolerance)."""
    rng = np.random.default_rng(seed)
    kind = seed % 3
    if kind == 0:
        loops = [[("pwl", star(rng, 0.5, 0.5, 0.15, 0.4, rng.integers(3, 10), False))]]
    elif kind == 1:
        loops = [[("pwl", SQUARE)], [("pwl", star(rng, 0.5, 0.5, 0.1, 0.35, rng.integers(3, 10), True))]]
    else:
        loops = [[("pwl", SQUARE)], [("pwl", star(rng, 0.3, 0.3, 0.05, 0.2, rng.integers(3, 8), True))],
                 [("pwl", star(rng, 0.7, 0.65, 0.05, 0.2, rng.integers(3, 8), True))]]
    return loops, float(rng.choice([50.0, 25.0, 8.0]))


@pytest.mark.parametrize("seed", range(24))
def test_random_region_callbacks(reference, seed):
    """Random star loops and holes (each libGLU tessellator branch they reach: necks,
    corners on either chain, pieces with a u cusp, narrow pieces): the stream value for
    value."""
    loops, tolerance = random_region(seed)
    compare(reference, tess_trim_scene, loops=loops, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


@pytest.mark.parametrize("seed", range(100, 106))
def test_random_region_across_spans(reference, seed):
    loops, tolerance = random_region(seed)
    compare(reference, tess_trim_scene, loops=scaled(loops, 3.0), props=(("GLU_SAMPLING_TOLERANCE", tolerance),),
            **SPANS)


@pytest.mark.parametrize("seed", range(6))
def test_random_region_frame(reference, seed):
    loops, tolerance = random_region(seed)
    compare(reference, trimmed_scene, loops=loops, props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


@pytest.mark.parametrize("name, tolerance", REGION_CASES)
def test_region_frame(reference, name, tolerance):
    compare(reference, trimmed_scene, loops=REGIONS[name], props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


@pytest.mark.parametrize("name, tolerance", REGION_CASES)
def test_region_callbacks(reference, name, tolerance):
    """The GLU_NURBS_TESSELLATOR stream value for value (tolerance 8: halved patches)."""
    compare(reference, tess_trim_scene, loops=REGIONS[name], props=(("GLU_SAMPLING_TOLERANCE", tolerance),))


def _on_curve(st, weights=(1.0, 1.0, 1.0, 1.0)):
    """The (s, t) points within 1e-6 of trim.c's Bezier trim curve (rational with weights)."""
    c, w = np.array(TRIM_C_CURVE), np.array(weights)

    def bez(p):
        b = np.stack([(1 - p) ** 3, 3 * p * (1 - p) ** 2, 3 * p * p * (1 - p), p ** 3], 1) * w
        return b @ c / b.sum(axis=1)[:, None]
    ps = np.linspace(0.0, 1.0, 20001)
    out = []
    for pt in st[(st[:, 0] > 0.2499) & (st[:, 0] < 0.7501) & (st[:, 1] > 0.4999) & (st[:, 1] < 0.7501)]:
        k = np.abs(bez(ps) - pt).sum(axis=1).argmin()
        fine = np.linspace(ps[max(k - 1, 0)], ps[min(k + 1, len(ps) - 1)], 2001)
        if np.hypot(*(bez(fine) - pt).T).min() < 1e-6:
            out.append(pt)
    return np.array(out)


@pytest.mark.parametrize("size, tolerance, weights", [((500, 500), 25.0, None), ((500, 500), 8.0, None),
                                                     ((200, 200), 25.0, None), ((500, 500), 25.0, (1.0, 3.0, 0.5, 2.0))])
def test_nurbs_trim_curve_samples(reference, monkeypatch, size, tolerance, weights):
    """trim.c's NURBS trim curve sampled as libGLU's arc tessellation samples it: the
    vertices libGLU's GLU_NURBS_TESSELLATOR callbacks give on the curve (the hill's x
    and y are 6 s - 3 and 6 t - 3) are fixedgl's samples, one for one."""
    props, loops = (("GLU_SAMPLING_TOLERANCE", tolerance),), TRIM_C
    if weights:              # GLU_MAP1_TRIM_3: (s w, t w, w)
        curve = [[p[0] * w, p[1] * w, w] for p, w in zip(TRIM_C_CURVE, weights)]
        loops = [TRIM_C[0], [("nurbs", BEZIER, curve), TRIM_C[1][1]]]
    _, log = reference.run(tess_trim_scene, size, loops=loops, props=props)
    values = [v for name, v in log if name == "glGetFloatv"]
    assert values[0][0] == -1.0 and values[0][1] == len(values) - 1       # no GLU error; one entry a call
    calls = np.array(values[1:])
    xy = calls[calls[:, 0] == 2.0][:, 1:3].astype(np.float64)
    libglu = _on_curve((np.unique(xy, axis=0) + 3.0) / 6.0, weights or (1.0,) * 4)
    samples = []
    arc_points = fixedgl.trim.arc_points
    monkeypatch.setattr(fixedgl.trim, "arc_points", lambda c, g: samples.append(arc_points(c, g)) or samples[-1])
    run_fixedgl(lambda gl: tess_trim_scene(gl, loops=loops, props=props), size)
    assert len(samples) == 1
    ours = np.array(samples[0], np.float64)
    near = np.abs(ours[:, None, :] - libglu[None, :, :]).max(axis=2) < 1e-5
    assert len(ours) > 10 and near.any(axis=1).all() and near.any(axis=0).all()
    assert (near.sum(axis=0) == 1).all()                       # ours are apart: one for one


# ---- order-2 NURBS trim curves: tessellateLinear's sides ------------------------------

LINEAR_KNOTS = [0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0]
LINEAR = {
    "nurbs-rectangle": [[("nurbs", LINEAR_KNOTS, INNER)]],
    "rational": [[("nurbs", LINEAR_KNOTS, [[p[0] * 2.0, p[1] * 2.0, 2.0] for p in INNER])]],
    "mixed": [[("nurbs", [0.0, 0.0, 1.0, 2.0, 2.0], INNER[:3]), ("pwl", INNER[2:])]],
    "two-loops": [[("nurbs", LINEAR_KNOTS, rect(0.1, 0.1, 0.4, 0.9))], [("pwl", rect(0.6, 0.2, 0.9, 0.8))]],
}


@pytest.mark.parametrize("loops", LINEAR.values(), ids=LINEAR.keys())
@pytest.mark.parametrize("tolerance", [25.0, 2.0])
def test_linear_nurbs_rectangles(reference, loops, tolerance):
    """Rectangles of order-2 NURBS trim curves (each span an arc, its side sampled at
    findRates' rate): libGLU's frame and its callbacks' values."""
    props = (("GLU_SAMPLING_TOLERANCE", tolerance),)
    compare(reference, trimmed_scene, loops=loops, props=props)
    compare(reference, tess_trim_scene, loops=loops, props=props)


def test_nurbs_trim_curve_with_other_maps_not_supported():
    """findRates over a colour map's quilt too is not ported: NotSupported, no GL call."""
    def scene(gl):
        view(gl)
        nurb = new_nurb(gl)
        gl.gluBeginSurface(nurb)
        gl.gluNurbsSurface(nurb, BEZIER, BEZIER, redbook_net(), gl.GL_MAP2_VERTEX_3)
        cols = [[[1.0, 0.2, 0.2, 1.0], [0.2, 1.0, 0.2, 1.0]], [[0.2, 0.2, 1.0, 1.0], [1.0, 1.0, 0.2, 1.0]]]
        gl.gluNurbsSurface(nurb, [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 1.0, 1.0], cols, gl.GL_MAP2_COLOR_4)
        add_loops(gl, nurb, LINEAR["nurbs-rectangle"])
        with pytest.raises(fixedgl.NotSupported, match="maps besides its vertex map"):
            gl.gluEndSurface(nurb)
        assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 0
    run_fixedgl(scene)
