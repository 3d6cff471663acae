"""The fuzzer: random call sequences over the landed API (matrices, raster and fragment
state, lighting, textures, display lists, evaluators, enables, calls inside glBegin/glEnd
and wrong argument types), valid and invalid, run on Mesa (PyOpenGL) and on fixedgl.
After every call the GL errors and the queried state are compared, and the image at the
end. Derandomized and bounded for CI; FIXEDGL_FUZZ_EXAMPLES=10000 runs a long one, and
FIXEDGL_FUZZ_SEED=N other sequences (hypothesis's seed N instead of the derandomized one)."""
import os

from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st

from tests.harness import SIZE, _bound, assert_images_match, assert_logs_match, run_fixedgl
from tests.test_properties import BAD, MATRIX_OPS, STATE_OPS, _arg, _primitive

EXAMPLES = int(os.environ.get("FIXEDGL_FUZZ_EXAMPLES", "30"))
SEED = os.environ.get("FIXEDGL_FUZZ_SEED")
SETTINGS = dict(deadline=None, derandomize=SEED is None, database=None, max_examples=EXAMPLES,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture,
                                       HealthCheck.data_too_large])

unit = st.sampled_from([0.0, 0.25, 0.5, 1.0])
rgba = st.tuples(unit, unit, unit, st.sampled_from([1.0, 0.5]))
light = st.sampled_from(["GL_LIGHT0", "GL_LIGHT1", BAD])
xy = st.sampled_from([-0.8, -0.35, 0.0, 0.3, 0.75])
vertex = st.tuples(xy, xy, st.sampled_from([-0.5, 0.0, 0.4]))
normal = st.sampled_from([(0, 0, 1), (0, 1, 0), (0.6, 0, 0.8), (0, 0, 2)])
texcoord = st.tuples(st.sampled_from([0.0, 0.5, 1.0, 2.0]), st.sampled_from([0.0, 1.0, -0.5]))
CAPS = ["GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT1", "GL_COLOR_MATERIAL", "GL_NORMALIZE", "GL_BLEND",
        "GL_ALPHA_TEST", "GL_TEXTURE_2D", "GL_FOG", "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_MAP1_VERTEX_3",
        "GL_SCISSOR_TEST", "GL_POLYGON_OFFSET_FILL", "GL_COLOR_LOGIC_OP", "GL_CLIP_PLANE0", BAD]
CLIENT_CAPS = ["GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY", "GL_TEXTURE_COORD_ARRAY"]

LIGHT_OPS = st.one_of(
    st.tuples(st.just("glLightfv"), light, st.sampled_from(["GL_DIFFUSE", "GL_AMBIENT", "GL_SPECULAR", BAD]), rgba),
    st.tuples(st.just("glLightfv"), light, st.just("GL_POSITION"),
              st.tuples(xy, xy, st.sampled_from([1.0, 2.0]), st.sampled_from([0.0, 1.0]))),
    st.tuples(st.just("glLightf"), light, st.sampled_from(["GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF",
                                                           "GL_LINEAR_ATTENUATION"]),
              st.sampled_from([0.0, 10.0, 45.0, 180.0, -1.0, 200.0])),
    st.tuples(st.just("glMaterialfv"), st.sampled_from(["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK", BAD]),
              st.sampled_from(["GL_DIFFUSE", "GL_AMBIENT", "GL_SPECULAR", "GL_EMISSION",
                               "GL_AMBIENT_AND_DIFFUSE"]), rgba),
    st.tuples(st.just("glMaterialf"), st.just("GL_FRONT_AND_BACK"), st.just("GL_SHININESS"),
              st.sampled_from([0.0, 20.0, 128.0, 129.0, -1.0])),
    st.tuples(st.just("glLightModelfv"), st.just("GL_LIGHT_MODEL_AMBIENT"), rgba),
    st.tuples(st.just("glLightModeli"), st.sampled_from(["GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_LOCAL_VIEWER"]),
              st.sampled_from([0, 1])),
    st.tuples(st.just("glColorMaterial"), st.sampled_from(["GL_FRONT", "GL_FRONT_AND_BACK", BAD]),
              st.sampled_from(["GL_DIFFUSE", "GL_AMBIENT_AND_DIFFUSE", "GL_EMISSION", BAD])),
)

FRAGMENT_OPS = st.one_of(
    st.tuples(st.just("glBlendFunc"), st.sampled_from(["GL_SRC_ALPHA", "GL_ONE", "GL_ZERO", BAD]),
              st.sampled_from(["GL_ONE_MINUS_SRC_ALPHA", "GL_ONE", "GL_ZERO"])),
    st.tuples(st.just("glAlphaFunc"), st.sampled_from(["GL_GREATER", "GL_LESS", "GL_ALWAYS", BAD]),
              st.sampled_from([0.0, 0.5, 0.75])),
    st.tuples(st.just("glFogi"), st.just("GL_FOG_MODE"), st.sampled_from(["GL_LINEAR", "GL_EXP", BAD])),
    st.tuples(st.just("glFogf"), st.sampled_from(["GL_FOG_START", "GL_FOG_END", "GL_FOG_DENSITY"]),
              st.sampled_from([0.0, 0.5, 2.0, -1.0])),
    st.tuples(st.just("glFogfv"), st.just("GL_FOG_COLOR"), rgba),
    st.tuples(st.just("glDepthRange"), unit, unit),
    # no stencil test, nor GL_STENCIL_REF (clamped to the stencil bits): the harness's fixedgl
    # context has no stencil buffer
    st.tuples(st.just("glStencilFunc"), st.sampled_from(["GL_EQUAL", "GL_ALWAYS", BAD]), st.sampled_from([0, 1, -1]),
              st.sampled_from([255, 1])),
    st.tuples(st.just("glStencilOp"), st.sampled_from(["GL_KEEP", "GL_INCR", BAD]), st.just("GL_KEEP"),
              st.sampled_from(["GL_REPLACE", "GL_INVERT", BAD])),
    st.tuples(st.just("glPolygonMode"), st.sampled_from(["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK", BAD]),
              st.sampled_from(["GL_LINE", "GL_POINT", "GL_FILL", BAD])),
    st.tuples(st.just("glPolygonOffset"), st.sampled_from([0.0, 1.0, -2.0]), st.sampled_from([0.0, 1.0, 4.0])),
    st.tuples(st.just("glLogicOp"), st.sampled_from(["GL_XOR", "GL_COPY", "GL_INVERT", "GL_AND_REVERSE", BAD])),
    st.tuples(st.just("glColorMask"), *[st.sampled_from([0, 1])] * 4),
    st.tuples(st.just("glClipPlane"), st.sampled_from(["GL_CLIP_PLANE0", BAD]),
              st.sampled_from([(1.0, 0.0, 0.0, 0.2), (0.0, -1.0, 0.5, 0.0), (0.0, 0.0, 0.0, 0.0)])),
    st.tuples(st.just("glScissor"), st.sampled_from([0, 20]), st.sampled_from([10, -1]), st.sampled_from([60, 128]),
              st.sampled_from([128, 40, -2])),
)

TEXTURE_OPS = st.one_of(
    st.tuples(st.just("glBindTexture"), st.sampled_from(["GL_TEXTURE_2D", BAD]), st.sampled_from([0, 1, 2])),
    st.tuples(st.just("teximage"), st.sampled_from([1, 2, 3]), st.sampled_from([0, 1, -1])),
    st.tuples(st.just("glTexParameteri"), st.just("GL_TEXTURE_2D"),
              st.sampled_from(["GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S", BAD]),
              st.sampled_from(["GL_NEAREST", "GL_LINEAR", "GL_REPEAT", "GL_CLAMP_TO_EDGE", BAD])),
    st.tuples(st.just("glTexEnvi"), st.just("GL_TEXTURE_ENV"), st.just("GL_TEXTURE_ENV_MODE"),
              st.sampled_from(["GL_MODULATE", "GL_REPLACE", "GL_DECAL", "GL_BLEND", BAD])),
)

TEXTURE_OPS = st.one_of(TEXTURE_OPS, st.tuples(
    st.just("glTexParameterf"), st.sampled_from(["GL_TEXTURE_2D", BAD]),
    st.sampled_from(["GL_TEXTURE_WRAP_T", "GL_TEXTURE_MAX_LEVEL", "GL_TEXTURE_PRIORITY", BAD]),
    st.sampled_from([0.0, 0.5, 2.0, -1.0, 10497.0])))      # 10497: GL_REPEAT

# Client arrays: each op draws with only the pointers it sets, and leaves them disabled
# (a pointer left enabled would outlive the array it names)
ARRAY_OPS = st.one_of(
    st.tuples(st.just("arrays"), st.sampled_from(["GL_TRIANGLES", "GL_QUADS", "GL_LINE_LOOP", "GL_POINTS",
                                                  "GL_TRIANGLE_STRIP", BAD]),
              st.sampled_from([(0, 4), (1, 3), (0, 0), (2, -1), (0, 6)]), st.sampled_from([None, "color", "normal"]),
              st.sampled_from([None, "GL_UNSIGNED_INT", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_BYTE", "GL_FLOAT"])),
    st.tuples(st.sampled_from(["glEnableClientState", "glDisableClientState"]),
              st.sampled_from(["GL_NORMAL_ARRAY", BAD])),
    # (PyOpenGL takes no bad type here; a negative stride is a deliberate difference: README, Bad input)
    st.tuples(st.just("glVertexPointer"), st.sampled_from([1, 2, 3, 5]), st.just("GL_FLOAT"),
              st.sampled_from([0, 8]), st.just(None)),
)

ATTRIB_OPS = st.one_of(
    st.tuples(st.just("glPushAttrib"), st.sampled_from(["GL_ALL_ATTRIB_BITS", "GL_ENABLE_BIT", "GL_LIGHTING_BIT",
                                                        "GL_CURRENT_BIT", "GL_POLYGON_BIT", "GL_TRANSFORM_BIT"])),
    st.tuples(st.just("glPopAttrib")),
    st.tuples(st.just("pushattrib_n"), st.sampled_from([3, 17, 20])),
    st.tuples(st.just("glPushClientAttrib"), st.sampled_from(["GL_CLIENT_ALL_ATTRIB_BITS", "GL_CLIENT_VERTEX_ARRAY_BIT"])),
    st.tuples(st.just("glPopClientAttrib")),
)

EVAL_OPS = st.one_of(
    st.tuples(st.just("map1"), st.lists(vertex, min_size=2, max_size=4)),
    st.tuples(st.just("glMapGrid1f"), st.sampled_from([0, 1, 5, -1]), st.just(0.0), st.just(1.0)),
    st.tuples(st.just("glEvalMesh1"), st.sampled_from(["GL_LINE", "GL_POINT", BAD]), st.just(0),
              st.sampled_from([0, 3, 5])),
)

# A wrong argument type: both refuse the call (PyOpenGL: ctypes.ArgumentError, TypeError
# or ValueError; fixedgl: BadArgument or ValueError) and nothing changes.
BAD_TYPE_OPS = st.sampled_from([
    ("glTranslatef", None, 0.0, 0.0), ("glRotatef", "30", 0.0, 0.0, 1.0), ("glScalef", 1j, 1.0, 1.0),
    ("glViewport", 0, 0, 1.5, 64), ("glEnable", None), ("glMatrixMode", 5888.0),
    ("glClearColor", None, 0.0, 0.0, 1.0), ("glLightf", "GL_LIGHT0", "GL_SPOT_EXPONENT", "2"),
    ("glVertex3fv", [1.0, 2.0, 3.0, 4.0, 5.0]), ("glColor3fv", [1.0, 0.0]),
    ("gluLookAt", None, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0), ("gluPerspective", "45", 1.0, 1.0, 10.0),
    ("glBlendFunc", None, "GL_ONE"), ("glLoadMatrixf", [1.0] * 15), ("glPointSize", [2.0]),
    ("glOrtho", None, 1.0, -1.0, 1.0, -1.0, 1.0), ("glShadeModel", "GL_FLAT "),
]).map(lambda op: ("bad",) + op)


def _prim():
    return st.tuples(st.just("prim2"), st.sampled_from(["GL_TRIANGLES", "GL_QUADS", "GL_LINES", "GL_POINTS",
                                                       "GL_TRIANGLE_FAN", "GL_LINE_STRIP"]),
                     st.lists(st.tuples(vertex, normal, texcoord), min_size=0, max_size=8),
                     st.sampled_from([None, None, ("glNormal3f", 0.0, 0.0, 1.0), ("glTexCoord2f", 0.5, 0.5),
                                      ("glMaterialfv", "GL_FRONT", "GL_DIFFUSE", (1.0, 0.0, 0.0, 1.0)),
                                      ("glBindTexture", "GL_TEXTURE_2D", 1), ("glNewList", 3, "GL_COMPILE"),
                                      ("glLightfv", "GL_LIGHT0", "GL_DIFFUSE", (1.0, 1.0, 1.0, 1.0))]))


def _no_stale_vertex(op):
    """No empty GL_LINE_LOOP in a GL_COMPILE_AND_EXECUTE list: Mesa's vbo_save closes it
    with a copy of a vertex slot this list never wrote, whose colour becomes current (a
    deliberate difference: README, Bad input; tests/test_fuzz_found.py)."""
    name, n, mode, body = op
    if mode != "GL_COMPILE_AND_EXECUTE":
        return op
    return name, n, mode, [o for o in body if not (o[0] == "prim" and o[1] == "GL_LINE_LOOP" and not o[2])]


SIMPLE = st.one_of(MATRIX_OPS, STATE_OPS, LIGHT_OPS, FRAGMENT_OPS, _prim())
LIST_OPS = st.one_of(
    st.tuples(st.just("list"), st.sampled_from([1, 2, 0]), st.sampled_from(["GL_COMPILE", "GL_COMPILE_AND_EXECUTE", BAD]),
              st.lists(SIMPLE, min_size=0, max_size=5)).map(_no_stale_vertex),
    st.tuples(st.just("glCallList"), st.sampled_from([1, 2, 9])),
    st.tuples(st.just("glDeleteLists"), st.sampled_from([1, 2]), st.sampled_from([1, 0, -1])),
    st.tuples(st.just("glEndList")),
)
OPS = st.one_of(MATRIX_OPS, STATE_OPS, LIGHT_OPS, LIGHT_OPS, FRAGMENT_OPS, TEXTURE_OPS, EVAL_OPS, LIST_OPS,
                _prim(), _prim(), BAD_TYPE_OPS, ARRAY_OPS, ATTRIB_OPS,
                st.tuples(st.sampled_from(["glEnable", "glDisable"]), st.sampled_from(CAPS)))

QUERIED = ["GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX", "GL_MODELVIEW_STACK_DEPTH",
           "GL_PROJECTION_STACK_DEPTH", "GL_MATRIX_MODE", "GL_VIEWPORT", "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL",
           "GL_CURRENT_TEXTURE_COORDS", "GL_TEXTURE_BINDING_2D", "GL_LIST_INDEX", "GL_LIST_MODE",
           "GL_BLEND_SRC", "GL_ALPHA_TEST_FUNC", "GL_ALPHA_TEST_REF", "GL_FOG_MODE", "GL_FOG_START",
           "GL_DEPTH_RANGE", "GL_LIGHT_MODEL_AMBIENT", "GL_COLOR_MATERIAL_PARAMETER", "GL_SHADE_MODEL",
           "GL_MAP1_GRID_DOMAIN", "GL_MAP1_GRID_SEGMENTS", "GL_STENCIL_FUNC",
           "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_PASS", "GL_POLYGON_MODE", "GL_POLYGON_OFFSET_FACTOR",
           "GL_POLYGON_OFFSET_UNITS", "GL_LOGIC_OP_MODE", "GL_COLOR_WRITEMASK", "GL_SCISSOR_BOX",
           "GL_ATTRIB_STACK_DEPTH", "GL_CLIENT_ATTRIB_STACK_DEPTH", "GL_VERTEX_ARRAY_SIZE",
           "GL_VERTEX_ARRAY_STRIDE"]
QUERIED_CAPS = [c for c in CAPS if c != BAD] + CLIENT_CAPS


def _query(gl):
    for p in QUERIED:
        gl.glGetFloatv(getattr(gl, p))
    for c in QUERIED_CAPS:
        gl.glIsEnabled(getattr(gl, c))
    for pname in ("GL_DIFFUSE", "GL_POSITION", "GL_SPOT_CUTOFF"):
        gl.glGetLightfv(gl.GL_LIGHT0, getattr(gl, pname))
    for pname in ("GL_DIFFUSE", "GL_SHININESS", "GL_EMISSION"):
        gl.glGetMaterialfv(gl.GL_FRONT, getattr(gl, pname))
    for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_WRAP_T", "GL_TEXTURE_MAX_LEVEL"):
        gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, getattr(gl, pname))
    gl.glGetClipPlane(gl.GL_CLIP_PLANE0)


def _args(gl, args):
    return [tuple(args_) if isinstance(args_, tuple) else _arg(gl, args_) for args_ in args]


def _run(gl, op, inside=False):
    name, *args = op
    if name == "prim":
        _primitive(gl, *args)
    elif name == "prim2":
        mode, verts, inner = args
        gl.glBegin(getattr(gl, mode))
        for i, (v, n, t) in enumerate(verts):
            gl.glColor4f(0.2 + 0.1 * (i % 7), 0.9 - 0.1 * (i % 5), 0.5, 0.75)
            gl.glNormal3f(*n)
            gl.glTexCoord2f(*t)
            if inner is not None and i == 1:
                _run(gl, inner, inside=True)
            gl.glVertex3f(*v)
        gl.glEnd()
    elif name == "list":
        n, mode, body = args
        gl.glNewList(n, _arg(gl, mode))
        for sub in body:
            _run(gl, sub)
        gl.glEndList()
    elif name == "teximage":
        size, level = args
        data = bytes((37 * i + 11) % 256 for i in range(size * size * 3))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGB, size, size, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
    elif name == "map1":
        (pts,) = args
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [list(p) for p in pts])
    elif name == "arrays":
        _arrays(gl, *args)
    elif name == "pushattrib_n":
        for _ in range(args[0]):
            gl.glPushAttrib(gl.GL_ENABLE_BIT)
    elif name in ("push_n", "pop_n"):
        for _ in range(args[0]):
            (gl.glPushMatrix if name == "push_n" else gl.glPopMatrix)()
    elif name == "query":
        _query(gl)
    elif name == "bad":
        name, *args = args
        try:
            getattr(gl, name)(*_args(gl, args))
        except Exception as e:      # PyOpenGL: ctypes.ArgumentError (no TypeError), TypeError, ValueError
            kind = "ValueError" if isinstance(e, ValueError) else "refused"
            if type(e).__name__ == "GLError":
                raise
            gl.log.append(("raised", kind))
        else:
            gl.log.append(("raised", None))
    else:
        getattr(gl, name)(*_args(gl, args))


ARRAY_VERTS = [(-0.7, -0.6, 0.0), (0.6, -0.7, 0.2), (0.7, 0.5, -0.1), (-0.5, 0.7, 0.3), (0.0, 0.0, 0.5),
               (0.3, -0.2, -0.4)]


def _arrays(gl, mode, span, extra, index_type):
    """glDrawArrays (index_type None) or glDrawElements of `span` (first, count) over six
    vertices, with a colour or normal array."""
    import numpy as np
    first, count = span
    verts = np.array(ARRAY_VERTS, np.float32)
    colors = np.array([(0.2 * i, 1.0 - 0.15 * i, 0.5, 1.0) for i in range(6)], np.float32)
    normals = np.array([(0.0, 0.6, 0.8)] * 3 + [(0.0, 0.0, 1.0)] * 3, np.float32)
    for cap in CLIENT_CAPS:     # none enabled without data (GL reads memory there; fixedgl raises)
        gl.glDisableClientState(getattr(gl, cap))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
    if extra == "color":
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
    elif extra == "normal":
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    if index_type is None:
        gl.glDrawArrays(_arg(gl, mode), first, count)
    else:
        dt = {"GL_UNSIGNED_INT": np.uint32, "GL_UNSIGNED_SHORT": np.uint16}.get(index_type, np.uint8)
        idx = (np.arange(max(count, 0)) * 5 + first) % 6
        gl.glDrawElements(_arg(gl, mode), count, getattr(gl, index_type), idx.astype(dt))
    for cap in CLIENT_CAPS:
        gl.glDisableClientState(getattr(gl, cap))


def fuzz_scene(gl, ops):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)     # tight rows: fixedgl refuses short images
    for op in ops:
        _run(gl, op)
        gl.glGetError()
        _query(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _run(gl, ("prim2", "GL_TRIANGLES", [((-0.8, -0.7, 0.1), (0, 0, 1), (0, 0)), ((0.7, -0.6, -0.2), (0, 0, 1), (1, 0)),
                                       ((0.0, 0.8, 0.3), (0, 0.6, 0.8), (0.5, 1))], None))
    gl.glGetError()


def check(reference, ops):
    ref_img, ref_log = reference.run(fuzz_scene, SIZE, ops=ops)
    img, log = run_fixedgl(_bound(fuzz_scene, {"ops": ops}), SIZE)
    assert_logs_match(log, ref_log)
    assert_images_match(img, ref_img)


@settings(**SETTINGS)
@(seed(int(SEED)) if SEED else lambda f: f)
@given(ops=st.lists(OPS, min_size=1, max_size=12))
def test_fuzz_sequences(reference, ops):
    check(reference, ops)
