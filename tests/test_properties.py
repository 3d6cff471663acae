"""Property-based: random sequences of matrix, state and primitive calls, valid and
invalid, give the same GL errors, the same matrices and the same image on Mesa and on
fixedgl. Bounded and derandomized so CI runs the same examples every time."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.harness import SIZE, _bound, assert_images_match, assert_logs_match, compare, run_fixedgl

BAD = 0x1234
COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (0.5, 0.2, 0.9)]
SETTINGS = dict(deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])

# ---- the call vocabulary ----------------------------------------------------------

coord = st.floats(-2, 2, width=32)
small = st.sampled_from([0.0, 1.0, -1.0, 0.5, 2.0]) | st.floats(-3, 3, width=32)
angle = st.sampled_from([0.0, 90.0, -45.0, 180.0]) | st.floats(-400, 400, width=32)
axis = st.sampled_from([(0, 0, 0), (1, 0, 0), (0, -1, 0), (0, 0, 1), (1e-5, 0, 0)]) | st.tuples(small, small, small)
mode_name = st.sampled_from(["GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE", BAD])
plane = st.sampled_from([-1.0, 1.0, 0.5, -0.5, 2.0])
near = st.sampled_from([-1.0, 0.0, 0.5, 1.0, 2.0])
far = st.sampled_from([0.5, 1.0, 3.0, 10.0, -2.0])
affine = st.lists(st.floats(-1.5, 1.5, width=32), min_size=12, max_size=12).map(
    lambda v: v[0:3] + [0.0] + v[3:6] + [0.0] + v[6:9] + [0.0] + v[9:12] + [1.0])

MATRIX_OPS = st.one_of(
    st.tuples(st.just("glMatrixMode"), mode_name),
    st.tuples(st.just("glLoadIdentity")),
    st.tuples(st.just("glPushMatrix")),
    st.tuples(st.just("glPopMatrix")),
    st.tuples(st.just("push_n"), st.integers(1, 40)),
    st.tuples(st.just("pop_n"), st.integers(1, 40)),
    st.tuples(st.sampled_from(["glTranslatef", "glTranslated"]), small, small, small),
    st.tuples(st.sampled_from(["glScalef", "glScaled"]), small, small, small),
    st.tuples(st.sampled_from(["glRotatef", "glRotated"]), angle, axis).map(lambda t: (t[0], t[1], *t[2])),
    st.tuples(st.sampled_from(["glFrustum", "glOrtho"]), plane, plane, plane, plane, near, far),
    st.tuples(st.sampled_from(["glMultMatrixf", "glLoadMatrixd", "glMultMatrixd"]), affine),
    st.tuples(st.just("gluPerspective"), st.sampled_from([0.0, 30.0, 60.0, 120.0, -20.0]),
              st.sampled_from([0.0, 0.5, 1.0, 2.0]), near, far),
    st.tuples(st.just("gluLookAt"), *[st.sampled_from([0.0, 1.0, -2.0, 3.0])] * 9),
    st.tuples(st.just("gluOrtho2D"), plane, plane, plane, plane),
    st.tuples(st.just("query")),
    st.tuples(st.just("glGetError")),
)

xy = st.floats(-1.25, 1.25, width=32)
vertex = st.tuples(xy, xy, st.floats(-0.875, 0.875, width=32))
prim_mode = st.sampled_from(["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
                             "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
                             "GL_POLYGON", 15])
inner_call = st.sampled_from([None, None, None, ("glLoadIdentity",), ("glShadeModel", "GL_FLAT"),
                              ("glMatrixMode", BAD), ("glGetError",), ("glBegin", "GL_POINTS"),
                              ("glPointSize", 0.0), ("glEnable", "GL_DEPTH_TEST")])
cap = st.sampled_from(["GL_DEPTH_TEST", "GL_CULL_FACE", "GL_SCISSOR_TEST", BAD])

def prims(max_vertices):
    return st.tuples(st.just("prim"), prim_mode, st.lists(vertex, min_size=0, max_size=max_vertices),
                     inner_call)


STATE_OPS = st.one_of(
    prims(9),
    st.tuples(st.sampled_from(["glEnable", "glDisable"]), cap),
    st.tuples(st.just("glShadeModel"), st.sampled_from(["GL_FLAT", "GL_SMOOTH", BAD])),
    st.tuples(st.just("glPointSize"), st.sampled_from([0.0, -1.0, 1.0, 2.0, 3.0, 4.5])),
    st.tuples(st.just("glLineWidth"), st.sampled_from([0.0, 1.0, 2.0, 3.0, 5.0])),
    st.tuples(st.just("glCullFace"), st.sampled_from(["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK", BAD])),
    st.tuples(st.just("glFrontFace"), st.sampled_from(["GL_CW", "GL_CCW", BAD])),
    st.tuples(st.just("glDepthFunc"), st.sampled_from(["GL_LESS", "GL_GREATER", "GL_ALWAYS", "GL_EQUAL", BAD])),
    st.tuples(st.just("glDepthMask"), st.sampled_from([0, 1])),
    st.tuples(st.just("glViewport"), st.sampled_from([0, 10, -5]), st.sampled_from([0, 20]),
              st.sampled_from([128, 64, -1]), st.sampled_from([128, 90, -3])),
    st.tuples(st.just("glScissor"), st.sampled_from([0, 16]), st.sampled_from([0, 30]),
              st.sampled_from([128, 50, -1]), st.sampled_from([128, 70])),
    st.tuples(st.just("glClearColor"), st.sampled_from([0.0, 0.3, 1.0]), st.sampled_from([0.2, 0.6]),
              st.sampled_from([0.1, 0.9]), st.just(1.0)),
    st.tuples(st.just("glClear"), st.sampled_from(["GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT", 1])),
)


# ---- running a sequence --------------------------------------------------------------

def _arg(gl, a):
    return getattr(gl, a) if isinstance(a, str) and a.startswith("GL") else a


def _call(gl, op):
    name, *args = op
    getattr(gl, name)(*(_arg(gl, a) for a in args))


def _query(gl):
    for p in ("GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX"):
        gl.glGetFloatv(getattr(gl, p))
    for p in ("GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH", "GL_TEXTURE_STACK_DEPTH",
              "GL_MATRIX_MODE", "GL_VIEWPORT", "GL_SHADE_MODEL", "GL_POINT_SIZE", "GL_LINE_WIDTH",
              "GL_DEPTH_TEST", "GL_CULL_FACE_MODE", "GL_FRONT_FACE", "GL_DEPTH_FUNC", "GL_SCISSOR_BOX"):
        gl.glGetIntegerv(getattr(gl, p))


def _primitive(gl, mode, verts, inner):
    gl.glBegin(_arg(gl, mode))
    for i, v in enumerate(verts):
        gl.glColor3f(*COLORS[i % 8])
        if inner is not None and i == 1:
            _call(gl, inner)
        gl.glVertex3f(*v)
    gl.glEnd()


def _probe_geometry(gl):
    """A fixed set of shapes drawn through whatever matrices the sequence left."""
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _primitive(gl, "GL_TRIANGLES", [(-0.8, -0.7, 0.1), (0.7, -0.6, -0.2), (0.0, 0.8, 0.3),
                                    (-0.3, 0.1, -0.5), (0.4, 0.2, 0.5), (0.1, -0.4, 0.0)], None)
    # An irregular outline: a square's edges turn into exact 45-degree lines under
    # "nice" rotations, where fixedgl differs (test_exact_diagonal_line below).
    _primitive(gl, "GL_LINE_LOOP", [(-0.83, -0.91, 0), (0.87, -0.79, 0.1), (0.93, 0.85, 0), (-0.77, 0.89, -0.1)], None)


def ops_scene(gl, ops, probe=True):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    for op in ops:
        name = op[0]
        if name == "prim":
            _primitive(gl, *op[1:])
        elif name == "push_n":
            for _ in range(op[1]):
                gl.glPushMatrix()
        elif name == "pop_n":
            for _ in range(op[1]):
                gl.glPopMatrix()
        elif name == "query":
            _query(gl)
        else:
            _call(gl, op)
    _query(gl)
    gl.glGetError()
    if probe:
        _probe_geometry(gl)
        gl.glGetError()


def check(reference, ops, bits=False):
    """Both backends agree on every raised error, glGet result and pixel."""
    ref_img, ref_log = reference.run(ops_scene, SIZE, ops=ops)
    img, log = run_fixedgl(_bound(ops_scene, {"ops": ops}), SIZE)
    assert_logs_match(log, ref_log)
    if bits:        # matrices computed as Mesa does: the same float32 bits
        for (name, a), (_, b) in zip(log, ref_log):
            if name == "glGetFloatv" and isinstance(b, np.ndarray):
                assert np.array_equal(a, b, equal_nan=True), (name, a, b)
    assert_images_match(img, ref_img)


@settings(max_examples=40, **SETTINGS)
@given(ops=st.lists(MATRIX_OPS, min_size=1, max_size=25))
def test_matrix_sequences(reference, ops):
    check(reference, ops, bits=True)


@settings(max_examples=40, **SETTINGS)
@given(ops=st.lists(st.one_of(MATRIX_OPS, STATE_OPS, STATE_OPS), min_size=1, max_size=20))
def test_mixed_sequences(reference, ops):
    check(reference, ops)


@settings(max_examples=25, **SETTINGS)
@given(ops=st.lists(prims(12), min_size=1, max_size=8),
       shade=st.sampled_from(["GL_FLAT", "GL_SMOOTH"]))
def test_primitive_sequences(reference, ops, shade):
    check(reference, [("glShadeModel", shade), ("glPointSize", 3.0)] + ops)


# ---- what the sequences found -------------------------------------------------------

def exact_diagonal_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glRotatef(90.0, 0.5, 1.0, 1.0)      # takes this edge to an exact 45-degree line
    _primitive(gl, "GL_LINES", [(-0.9, 0.9, 0), (-0.9, -0.9, 0)], None)


def test_exact_diagonal_line(reference):
    """Which axis is major is a tie decided by the last bit of the transformed positions."""
    compare(reference, exact_diagonal_scene)


def edge_point_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPointSize(3)
    _primitive(gl, "GL_POINTS", [(0.0, 1.0, 0.0), (1.0, 0.0, 0.0), (-1.0, -0.5, 0.0), (0.5, -1.0, 0.0)], None)


def test_point_on_top_right_edge(reference):
    """An odd-sized point centred exactly on the viewport's top or right edge: Mesa keeps
    it (its vertex is inside the clip volume) and draws the inner half of its square."""
    compare(reference, edge_point_scene)


def degenerate_quad_scene(gl, mode):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    _primitive(gl, mode, [(0, 0, 0), (0, 0.25, 0), (0, 0.5, 0), (1.25, 0, 0), (1.5, 0.5, 0), (1.5, 0.6, 0)], None)


def test_clipped_quads_split_as_mesa(reference):
    """Found by test_primitive_sequences: Mesa splits smooth quads along v1-v3 whenever a
    vertex of the draw lies outside the clip volume (renderer.outside_clip_volume)."""
    compare(reference, degenerate_quad_scene, mode="GL_QUADS")


def test_degenerate_quad_strip(reference):
    """Found by test_primitive_sequences: a clipped quad-strip quad with three collinear
    corners; Mesa's draw pipeline gives a strip's quad 0 1 3 2 as (2 0 3) then (0 1 3)."""
    compare(reference, degenerate_quad_scene, mode="GL_QUAD_STRIP")


def nonconvex_quad_strip_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for c, v in zip([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)],
                    [(0.0, 0.0, 0.0), (0.0, -1.0, 0.0), (1.25, 0.0, 0.0), (0.5, 0.5, 0.0)]):
        gl.glColor3f(*c)
        gl.glVertex3f(*v)
    gl.glEnd()


def test_nonconvex_clipped_quad_strip(reference):
    """Found by test_primitive_sequences: a self-intersecting quad-strip quad that needs
    clipping; its two triangles overlap, the second, (0 1 3), drawn over the first."""
    compare(reference, nonconvex_quad_strip_scene)


def test_point_then_degenerate_line_strip(reference):
    """Found by test_primitive_sequences: a wide point, an empty line strip, then a line
    strip. Mesa draws nothing of the strips after an empty one that follows another
    mode in one draw (batch.Recorder.end); fixedgl drew the last strip."""
    check(reference, [("glShadeModel", "GL_FLAT"), ("glPointSize", 3.0),
                      ("prim", "GL_POINTS", [(0.0, 0.0, 0.0)], None), ("prim", "GL_LINE_STRIP", [], None),
                      ("prim", "GL_LINE_STRIP", [(0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.875, 0.0)], None)])


def test_point_then_empty_and_folded_line_strip(reference):
    """As test_point_then_degenerate_line_strip, the last strip folding back over itself."""
    check(reference, [("glShadeModel", "GL_FLAT"), ("glPointSize", 3.0),
                      ("prim", "GL_POINTS", [(0.0, 0.0, 0.0)], None), ("prim", "GL_LINE_STRIP", [], None),
                      ("prim", "GL_LINE_STRIP", [(0.0, 0.0, 0.0), (0.0, 1.25, 0.0), (0.0, 0.0, 0.0)], None)])


_STRIP = [(-0.5, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.5, 0.0), (0.5, 0.5, 0.0)]
_EMPTY_CASES = {    # (blocks: mode and vertex count of _STRIP, or a call), as Mesa draws them
    "point-empty-strip": [("GL_POINTS", 1), ("GL_LINE_STRIP", 0), ("GL_LINE_STRIP", 4), ("GL_LINE_STRIP", 3)],
    "point-empty-point-strip": [("GL_POINTS", 1), ("GL_LINE_STRIP", 0), ("GL_POINTS", 1), ("GL_LINE_STRIP", 4)],
    "strip-empty-strip": [("GL_LINE_STRIP", 3), ("GL_LINE_STRIP", 0), ("GL_LINE_STRIP", 4)],
    "empty-strip-first": [("GL_LINE_STRIP", 0), ("GL_LINE_STRIP", 4)],
    "point-one-vertex-strip": [("GL_POINTS", 1), ("GL_LINE_STRIP", 1), ("GL_LINE_STRIP", 4)],
    "point-empty-lines": [("GL_POINTS", 1), ("GL_LINES", 0), ("GL_LINE_STRIP", 4)],
    "point-empty-loop": [("GL_POINTS", 1), ("GL_LINE_LOOP", 0), ("GL_LINE_LOOP", 4)],
    "point-empty-tristrip": [("GL_POINTS", 1), ("GL_TRIANGLE_STRIP", 0), ("GL_TRIANGLE_STRIP", 4)],
    "point-empty-fan": [("GL_POINTS", 1), ("GL_TRIANGLE_FAN", 0), ("GL_TRIANGLE_FAN", 4)],
    "point-empty-quadstrip": [("GL_POINTS", 1), ("GL_QUAD_STRIP", 0), ("GL_QUAD_STRIP", 4)],
    "point-empty-polygon": [("GL_POINTS", 1), ("GL_POLYGON", 0), ("GL_POLYGON", 4)],
    "point-empty-other-strip": [("GL_POINTS", 1), ("GL_LINE_STRIP", 0), ("GL_TRIANGLE_STRIP", 4),
                                ("GL_LINE_STRIP", 4)],
    "point-empty-colour-strip": [("GL_POINTS", 1), ("GL_LINE_STRIP", 0), ("glColor3f", 1.0, 0.5, 0.5),
                                 ("GL_LINE_STRIP", 4)],
    "point-empty-normal-strip": [("GL_POINTS", 1), ("GL_LINE_STRIP", 0), ("glNormal3f", 0.0, 1.0, 0.0),
                                 ("GL_LINE_STRIP", 4)],
}


@pytest.mark.parametrize("case", list(_EMPTY_CASES))
def test_empty_block_before_blocks_of_its_mode(reference, case):
    """An empty strip, loop, fan or polygon after a block of another mode: Mesa draws
    none of the blocks of its mode that follow in the same draw (a block of another
    mode, or a normal that makes vbo draw what it holds, ends that)."""
    ops = [("glShadeModel", "GL_FLAT"), ("glPointSize", 3.0)]
    for block in _EMPTY_CASES[case]:
        if block[0].startswith("gl"):
            ops.append(block)
        else:
            verts = [(0.5, -0.5, 0.0)] if block[0] == "GL_POINTS" else _STRIP[:block[1]]
            ops.append(("prim", block[0], verts[:block[1]], None))
    check(reference, ops)



def viewport_edge_points_scene(gl, psize):
    """Wide points on and near the edges of a viewport smaller than the window: they
    are clipped by their vertex, and their squares reach past the viewport."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glViewport(20, 30, 60, 50)
    gl.glPointSize(psize)
    _primitive(gl, "GL_POINTS", [(1.0, 0.0, 0.0), (0.97, 0.97, 0.0), (-1.0, -1.0, 0.0), (1.01, 0.3, 0.0),
                                 (0.0, -1.0, 0.0), (-0.5, 1.0, 0.0), (0.2, 1.02, 0.0)], None)


@pytest.mark.parametrize("psize", [1, 4, 7])
def test_points_at_a_small_viewports_edges(reference, psize):
    compare(reference, viewport_edge_points_scene, psize=psize)
