"""Minimal failing cases the fuzzer (tests/test_fuzz.py) found, as plain regression tests."""
import numpy as np
import pytest

from tests.harness import compare


def incomplete_texture_scene(gl, tex_coord=True):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_TEXTURE_2D)           # texture 0 has no image: incomplete
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(0.2, 0.9, 0.5, 0.75)
    if tex_coord:
        gl.glTexCoord2f(0.5, 0.5)
    gl.glVertex3f(-0.8, -0.7, 0.1)
    gl.glVertex3f(0.7, -0.6, -0.2)
    gl.glVertex3f(0.0, 0.8, 0.3)
    gl.glEnd()
    gl.glGetError()


def test_incomplete_texture_draws_as_mesa(reference):
    """Texturing on with no image: Mesa draws as if it were off (fixedgl drew black)."""
    compare(reference, incomplete_texture_scene)


def mipmap_completeness_scene(gl, levels, min_filter=None, base=None, max_level=None):
    """A textured triangle whose texture has the given (level, size) images (RGB, a
    pattern per level); texturing draws only where Mesa finds the texture complete."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for level, (w, h) in levels:
        data = bytes((37 * i + 11 + 50 * level) % 256 for i in range(w * h * 3))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGB, w, h, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
    if min_filter is not None:
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    for pname, value in ((gl.GL_TEXTURE_BASE_LEVEL, base),
                         (gl.GL_TEXTURE_MAX_LEVEL, max_level)):
        if value is not None:
            gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, value)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(0.2, 0.9, 0.5)
    gl.glBegin(gl.GL_TRIANGLES)
    for st, v in (((0, 0), (-0.8, -0.7)), ((1, 0), (0.7, -0.6)), ((0.5, 1), (0.0, 0.8))):
        gl.glTexCoord2f(*st)
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("case", [
    dict(levels=[(0, (2, 2))]),                                     # the fuzzer's: no level 1
    dict(levels=[(0, (4, 4)), (1, (2, 2))]),                        # no 1 x 1
    dict(levels=[(0, (4, 4)), (1, (2, 2)), (2, (1, 1))]),           # complete
    dict(levels=[(0, (4, 2)), (1, (2, 1)), (2, (1, 1))]),           # complete, not square
    dict(levels=[(0, (4, 4)), (1, (2, 1)), (2, (1, 1))]),           # a level of the wrong size
    dict(levels=[(0, (4, 4)), (1, (2, 2))], max_level=1),           # complete up to max_level
    dict(levels=[(0, (2, 2))], min_filter="GL_LINEAR"),             # no mipmaps needed
    dict(levels=[(0, (4, 4)), (1, (2, 2))], base=1),                # from level 1: no 1 x 1
    dict(levels=[(0, (4, 4)), (1, (2, 2)), (2, (1, 1))], base=2, max_level=1),  # base beyond max
], ids=lambda c: str(c))
def test_texture_completeness_as_mesa(reference, case):
    """A texture whose mipmaps are missing, or of the wrong size: Mesa's fixed function
    draws as if texturing were off (fixedgl sampled black)."""
    compare(reference, mipmap_completeness_scene, **case)


def bowtie_quad_strip_scene(gl):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i, v in enumerate([(1.25, 0.5, 0.0), (0.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 1.25, 0.0)]):
        gl.glColor3f(*[(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)][i])
        gl.glVertex3f(*v)
    gl.glEnd()


def test_clipped_bowtie_quad_strip(reference):
    """A self-intersecting GL_QUAD_STRIP quad that needs clipping: Mesa's (2 0 3), (0 1 3)."""
    compare(reference, bowtie_quad_strip_scene)


def fragment_state_in_list_scene(gl, mode):
    """Per-fragment calls in a list are recorded, not run, under GL_COMPILE."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glNewList(1, getattr(gl, mode))
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glAlphaFunc(gl.GL_LESS, 0.5)
    gl.glFogf(gl.GL_FOG_START, 0.5)
    gl.glDepthRange(0.2, 0.7)
    gl.glEndList()
    for p in ("GL_BLEND_SRC", "GL_ALPHA_TEST_FUNC", "GL_FOG_START", "GL_DEPTH_RANGE"):
        gl.glGetFloatv(getattr(gl, p))
    gl.glCallList(1)
    for p in ("GL_BLEND_SRC", "GL_ALPHA_TEST_FUNC", "GL_FOG_START", "GL_DEPTH_RANGE"):
        gl.glGetFloatv(getattr(gl, p))


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_fragment_state_in_a_list(reference, mode):
    compare(reference, fragment_state_in_list_scene, mode=mode)


def test_clipped_bowtie_quad_strip_on_the_axis(reference):
    """Found by a 10,000-example fuzz run (FIXEDGL_FUZZ_EXAMPLES=10000), after 2,000 passed:
    the glLoadIdentity after the strip kept the batch open (stream.py), whose draw split
    the clipped strip quad as drawn, not as Mesa's draw pipeline gives it."""
    from tests.test_fuzz import fuzz_scene
    ops = [("prim", "GL_QUAD_STRIP", [(0.0, 1.25, 0.0), (1.25, 0.0, 0.0), (0.5, 0.0, 0.0), (0.0, 0.0, 0.0)], None),
           ("glLoadIdentity",)]
    compare(reference, fuzz_scene, ops=ops)


def strips_across_a_matrix_change(gl, shade):
    """Clipped and unclipped quad strips and quads, each block under its own modelview
    (one batch drawn with a matrix per vertex, stream.py)."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glShadeModel(getattr(gl, shade))
    blocks = [("GL_QUAD_STRIP", [(0.0, 1.25, 0.0), (1.25, 0.0, 0.0), (0.5, 0.0, 0.0), (0.0, 0.0, 0.0)]),
              ("GL_QUAD_STRIP", [(-0.9, -0.2, 0.0), (-0.2, -0.9, 0.0), (-0.3, -0.3, 0.0), (-0.8, -0.8, 0.0)]),
              ("GL_QUADS", [(-1.3, 0.2, 0.0), (-0.2, 0.3, 0.0), (-0.3, 0.9, 0.0), (-0.9, 0.8, 0.0)])]
    for k, (mode, verts) in enumerate(blocks):
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.05 * k, 0.0)
        gl.glBegin(getattr(gl, mode))
        for i, v in enumerate(verts):
            gl.glColor3f(*[(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)][i])
            gl.glVertex3f(*v)
        gl.glEnd()


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_quad_strips_across_matrix_changes(reference, shade):
    compare(reference, strips_across_a_matrix_change, shade=shade)


def negative_stride_scene(gl):
    gl.glVertexPointer(2, gl.GL_FLOAT, -4, None)
    gl.glColorPointer(3, gl.GL_FLOAT, -4, None)
    gl.glNormalPointer(gl.GL_FLOAT, -8, None)
    for p in ("GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_STRIDE", "GL_COLOR_ARRAY_SIZE", "GL_COLOR_ARRAY_STRIDE",
              "GL_NORMAL_ARRAY_STRIDE"):
        gl.glGetFloatv(getattr(gl, p))


def test_negative_stride_changes_nothing(reference):
    """A deliberate difference the fuzzer found (README, Bad input): both set
    GL_INVALID_VALUE for a negative stride; Mesa still takes the array's size and
    stride (its validate_array records the error and goes on), fixedgl changes nothing."""
    from tests.harness import _bound, run_fixedgl
    _, ref_log = reference.run(negative_stride_scene, (8, 8))
    _, log = run_fixedgl(_bound(negative_stride_scene, {}), (8, 8))
    errors = [e for e in log if e[0].endswith("Pointer")]
    assert errors == [e for e in ref_log if e[0].endswith("Pointer")] == [
        ("glVertexPointer", 0x501), ("glColorPointer", 0x501), ("glNormalPointer", 0x501)]
    values = [float(v) for name, v in log if name == "glGetFloatv"]
    assert values == [4.0, 0.0, 4.0, 0.0, 0.0]         # GL's defaults
    assert [float(v) for name, v in ref_log if name == "glGetFloatv"] == [2.0, -4.0, 3.0, -4.0, -8.0]


@pytest.mark.parametrize("ops", [
    [("list", 1, "GL_COMPILE_AND_EXECUTE", [("prim", "GL_POINTS", [(0.0, 0.0, 0.0)] * 8, None), ("query",)])],
    [("list", 1, "GL_COMPILE_AND_EXECUTE", [("prim", "GL_POINTS", [(0.0, 0.0, 0.0)] * 2, ("glGetError",))])],
], ids=["query-after-geometry", "glGetError-inside-glBegin"])
def test_compile_and_execute_runs_geometry_at_the_next_command(reference, ops):
    """Found by a 10,000-example run: with GL_COMPILE_AND_EXECUTE, Mesa's vbo_save runs the
    geometry compiled so far at the next command compiled or at glEndList, not at a call
    that runs at once: a glGet after it still reads the current colour before it, and a
    glGetError inside the list's glBegin is outside one (fixedgl ran the geometry first)."""
    from tests.test_fuzz import fuzz_scene
    compare(reference, fuzz_scene, ops=ops)


def float_tex_parameter_scene(gl, pname, value):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, getattr(gl, pname), value)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, getattr(gl, pname))
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, getattr(gl, pname), [value])
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, getattr(gl, pname))


@pytest.mark.parametrize("pname,value", [
    ("GL_TEXTURE_MAX_LEVEL", 0.5),          # the fuzzer's: Mesa rounds to 1
    ("GL_TEXTURE_MAX_LEVEL", 2.49), ("GL_TEXTURE_BASE_LEVEL", -0.4), ("GL_TEXTURE_BASE_LEVEL", -0.6),
    ("GL_TEXTURE_MIN_FILTER", 9728.4), ("GL_TEXTURE_MAG_FILTER", 9728.6), ("GL_TEXTURE_WRAP_T", 10497.5),
    ("GL_GENERATE_MIPMAP", 0.3), ("GL_GENERATE_MIPMAP", 0.5), ("GL_TEXTURE_MAX_LEVEL", 1.5),
    ("GL_TEXTURE_MAX_LEVEL", float("nan")),
])
def test_float_texture_parameter_rounds(reference, pname, value):
    """An integer texture parameter given as a float: Mesa's glTexParameterf rounds it
    to the nearest, halves away from zero, glTexParameterfv truncates it (fixedgl
    truncated both, and refused a filter or wrap that is not a whole number)."""
    compare(reference, float_tex_parameter_scene, pname=pname, value=value)


def glu_error_then_scene(gl, then):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
    gl.gluOrtho2D(-1.0, -1.0, -1.0, -1.0)       # GL_INVALID_VALUE; PyOpenGL checks no GLU call
    if then == "glEndList":
        gl.glEndList()
        return
    gl.glEndList()
    gl.gluOrtho2D(-1.0, -1.0, -1.0, -1.0)
    getattr(gl, then)(*{"glLightf": (gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 2.0),
                        "glColorMaterial": (gl.GL_FRONT, gl.GL_DIFFUSE), "glGenTextures": (1,),
                        "glNewList": (2, gl.GL_COMPILE)}[then])
    gl.glGetError()


@pytest.mark.parametrize("then", ["glEndList", "glLightf", "glColorMaterial", "glGenTextures", "glNewList"])
def test_error_a_glu_call_left_is_raised_next(reference, then):
    """Found by a 10,000-example run (the first case): an error a GLU call leaves (PyOpenGL
    checks none) is raised at the next checked call, glEndList too."""
    compare(reference, glu_error_then_scene, then=then)


@pytest.mark.parametrize("ops", [
    [("glScalef", 0.0, 2.0, 0.0), ("glPolygonMode", "GL_BACK", "GL_LINE")],      # the fuzzer's
    [("glScalef", 2.0, 0.0, 1.0), ("glPolygonMode", "GL_FRONT_AND_BACK", "GL_LINE")],
    [("glScalef", 0.0, 2.0, 0.0), ("glPolygonMode", "GL_BACK", "GL_POINT")],
], ids=["column", "row", "points"])
def test_zero_area_triangle_across_the_view_volume(reference, ops):
    """Found by a 10,000-example run: a zero-area GL_LINE triangle crossing the view
    volume, whose clipped edges overlap: Mesa's clip stage gives them in its clipped
    polygon's order (the last drawn shows), which the GPU's own clipping does not."""
    from tests.test_fuzz import fuzz_scene
    compare(reference, fuzz_scene, ops=ops)


def test_zero_area_triangle_clipped_to_w_zero(reference):
    """Found by a 10,000-example run with FIXEDGL_FUZZ_SEED=2 (one pixel): the clipped
    polygon of a zero-area triangle has a vertex at w = 0 (a near plane at 0), so its
    pieces' determinants are NaN and they take the front's polygon mode (Mesa faces each
    piece of its clipper's fan, clip.piece_faces); fixedgl faced the triangle before
    clipping (zero area: the back's)."""
    from tests.test_fuzz import fuzz_scene
    ops = [("gluPerspective", 30.0, 0.5, 0.0, 0.5), ("glPolygonMode", "GL_FRONT", "GL_POINT"),
           ("glScalef", 0.0, 0.0, 1.0)]
    compare(reference, fuzz_scene, ops=ops)


@pytest.mark.parametrize("x,face,mode", [(1.0, "GL_FRONT", "GL_LINE"), (-1.0, "GL_FRONT", "GL_LINE"),
                                         (1.0, "GL_FRONT", "GL_POINT"), (0.999, "GL_FRONT", "GL_LINE"),
                                         (1.0, "GL_BACK", "GL_LINE"), (1.0, "GL_BACK", "GL_POINT")])
def test_line_polygon_with_a_vertex_on_a_frustum_plane(reference, x, face, mode):
    """Found by 10,000-example runs with FIXEDGL_FUZZ_SEED=4 (96 pixels, then 45): the
    triangle's last vertex exactly on the right plane (x = w), another beyond it. Mesa's
    clipper repeats that vertex, and the zero-area piece of its fan holding the edge
    back to the first vertex is clockwise, so it takes the back's mode: under a GL_LINE
    front that edge is not drawn (the back fills), under a GL_LINE back it is drawn over
    the filled front. fixedgl's GPU drew the triangle whole in the front's mode."""
    from tests.test_fuzz import fuzz_scene
    ops = [("glTranslatef", x, 0.0, 0.0), ("glPolygonMode", face, mode)]
    compare(reference, fuzz_scene, ops=ops)


def test_unlit_point_polygon_in_a_batch_with_a_material(reference):
    """Found by a 10,000-example run with FIXEDGL_FUZZ_SEED=3: a glMaterialfv inside a
    later block (lighting off) sent the batch's GL_POINT triangle across the view volume
    to the GPU's clipping, which loses the point where an edge comes back in."""
    from tests.test_fuzz import fuzz_scene
    ops = [("glPolygonMode", "GL_FRONT", "GL_POINT"),
           ("prim", "GL_TRIANGLES", [(0.0, 0.0, 0.0), (0.0, -1.25, 0.0), (0.999, 0.0, 0.0)], None),
           ("prim2", "GL_TRIANGLES", [((-0.8, -0.8, -0.5), (0, 0, 1), (0.0, 0.0))] * 2,
            ("glMaterialfv", "GL_FRONT", "GL_DIFFUSE", (1.0, 0.0, 0.0, 1.0)))]
    compare(reference, fuzz_scene, ops=ops)


def test_clip_plane_under_a_nearly_singular_modelview(reference):
    """Found by a 10,000-example run with FIXEDGL_FUZZ_SEED=3, after the fix above: fixedgl
    inverted the modelview in float64, Mesa in float32 by m_matrix.c's formula for the
    matrix's type (matrices.mesa_inverse); the plane read back differed by 7e-4 relative."""
    from tests.test_fuzz import fuzz_scene
    ops = [("glMultMatrixf", [0.0, -1.25, 0.34347158670425415, 0.0, 1.5, 1.25, 0.0, 0.0, 0.4375, -1.0, 0.375, 0.0,
                              0.0, 0.0, 0.0, 1.0]),
           ("glClipPlane", "GL_CLIP_PLANE0", (1.0, 0.0, 0.0, 0.2))]
    compare(reference, fuzz_scene, ops=ops)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="the plane read back is Mesa's, but under this modelview its eye-space coefficients "
                          "are about 2.5e4 and the final triangle's distances to it cancel to about 0.5: the "
                          "last bits of the shader's gl_ClipDistance (dot(u_clip, gl_Position)) decide 2 "
                          "pixels on the plane's edge; a left-to-right sum or a precise one leaves 1")
def test_clip_plane_enabled_under_a_nearly_singular_modelview(reference):
    from tests.test_fuzz import fuzz_scene
    ops = [("glMultMatrixf", [0.0, -1.25, 0.34347158670425415, 0.0, 1.5, 1.25, 0.0, 0.0, 0.4375, -1.0, 0.375, 0.0,
                              0.0, 0.0, 0.0, 1.0]),
           ("glClipPlane", "GL_CLIP_PLANE0", (1.0, 0.0, 0.0, 0.2)), ("glEnable", "GL_CLIP_PLANE0")]
    compare(reference, fuzz_scene, ops=ops)


def kinds_of_matrices(seed, n):
    """n float32 matrices M[row, col] of each of Mesa's matrix types in turn, nearly
    singular ones among them."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        m = np.identity(4)
        kind = k % 8
        if kind in (0, 1):                  # 3D; then nearly singular: a column close to a mix of two
            m[:3] = rng.uniform(-2, 2, (3, 4))
            if kind == 1:
                m[:3, 2] = m[:3, 0] * rng.uniform(-1, 1) + m[:3, 1] * rng.uniform(-1, 1) + rng.uniform(-1e-3, 1e-3, 3)
        elif kind == 2:                     # 3D and 2D without rotation, zeros (singular) among them
            m[[0, 1, 2], [0, 1, 2]] = rng.choice([0.5, 2.0, -1.0, 1.0, 1.0, 3e-4, 0.0], 3)
            m[:3, 3] = rng.choice([0.0, 0.5, -1.5], 3)
        elif kind == 3:                     # 2D
            m[:2, :2], m[:2, 3] = rng.uniform(-2, 2, (2, 2)), rng.uniform(-1, 1, 2)
        elif kind == 4:                     # rotations, uniformly scaled
            m[:3, :3] = np.linalg.qr(rng.normal(size=(3, 3)))[0] * rng.choice([1.0, 2.0, 0.5])
            m[:3, 3] = rng.uniform(-1, 1, 3)
        elif kind == 5:                     # general
            m = rng.uniform(-2, 2, (4, 4))
        elif kind == 6:                     # the fuzzer's values: often singular or nearly
            m[:3, :3] = rng.choice([0.0, -1.25, 1.5, 1.25, 0.4375, -1.0, 0.375, 0.34347158670425415], (3, 3))
        else:                               # perspective
            m = np.zeros((4, 4))
            m[0, 0], m[1, 1], m[0, 2], m[1, 2] = rng.uniform(0.5, 2, 4)
            m[2, 2], m[2, 3], m[3, 2] = rng.uniform(-2, -1), rng.uniform(-2, -0.5), -1
        out.append(m.astype(np.float32))
    return out


def clip_planes_scene(gl, seed, n):
    for m in kinds_of_matrices(seed, n):
        gl.glLoadIdentity()     # Mesa keeps the last inverse's bottom row where the next leaves it
        gl.glLoadMatrixf(m.T.reshape(-1).tolist())
        for p in [(1.0, 0.0, 0.0, 0.2), (0.0, -1.0, 0.5, 0.0), (0.3, 0.7, -0.2, 0.9)]:
            gl.glClipPlane(gl.GL_CLIP_PLANE0, p)
            gl.glGetClipPlane(gl.GL_CLIP_PLANE0)
            gl.glTexGenfv(gl.GL_S, gl.GL_EYE_PLANE, p)
            gl.glGetTexGenfv(gl.GL_S, gl.GL_EYE_PLANE)


@pytest.mark.parametrize("seed", [1, 2])
def test_clip_and_eye_planes_bit_for_bit(reference, seed):
    """glClipPlane and glTexGen's eye plane times Mesa's inverse of the modelview, bit for
    bit over 400 matrices of each of its types (general, 3D, 2D, without rotation,
    perspective; nearly singular and singular ones among them)."""
    from tests.harness import _bound, run_fixedgl
    _, ref_log = reference.run(clip_planes_scene, (8, 8), seed=seed, n=400)
    _, log = run_fixedgl(_bound(clip_planes_scene, {"seed": seed, "n": 400}), (8, 8))
    assert [n for n, _ in log] == [n for n, _ in ref_log]
    ours = np.array([v for n, v in log if n.startswith("glGet")], np.float32)
    mesa = np.array([v for n, v in ref_log if n.startswith("glGet")], np.float32)
    assert ours.shape == (2400, 4) and np.isfinite(mesa).all()
    assert ours.tobytes() == mesa.tobytes()


def test_clip_plane_pixels_under_nearly_singular_modelviews(reference):
    """The fuzzer's final triangle cut by a plane given under each kind of modelview
    (two of each type, nearly singular ones among them)."""
    from tests.test_fuzz import fuzz_scene
    drawn = 0
    for m in kinds_of_matrices(3, 16):
        ops = [("glMultMatrixf", m.T.reshape(-1).tolist()), ("glClipPlane", "GL_CLIP_PLANE0", (0.3, 0.7, -0.2, 0.1)),
               ("glEnable", "GL_CLIP_PLANE0")]
        ours, _ = compare(reference, fuzz_scene, ops=ops)
        drawn += bool((ours != ours[0, 0]).any())
    assert drawn >= 10


@pytest.mark.parametrize("extra", [[], [("glShadeModel", "GL_FLAT")], [("glLineWidth", 3.0)]],
                         ids=["smooth", "flat", "width-3"])
def test_wide_back_facing_line_polygon_under_a_mirror(reference, extra):
    """Found by the last 10,000-example run with the derandomized seed, after 2 minutes:
    the mirrored triangle crosses the left plane, and its 5-pixel-wide edges overlap at
    the corners, where the last drawn shows: Mesa draws them in its clipped polygon's
    order (v0 to the cut, the cut to v2, v2 to v0), fixedgl's GPU clipped them in the
    unfilled stage's order for the whole triangle (v2v0, v0v1, v1v2): 9 pixels up to 3
    levels off. Wide GL_LINE polygons across the view volume are clipped by clip.py."""
    from tests.test_fuzz import fuzz_scene
    ops = [("glMultMatrixf", [-1.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]),
           ("glLineWidth", 5.0), ("glPolygonMode", "GL_BACK", "GL_LINE")] + extra
    compare(reference, fuzz_scene, ops=ops)


def lone_end_scene(gl, mode, begin, call_inside):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glNewList(1, getattr(gl, mode))
    if begin is not None:
        gl.glBegin(begin)       # 15: not a mode, nothing begun
    gl.glEnd()
    gl.glDepthFunc(4660)
    gl.glEndList()
    gl.glGetError()
    if call_inside:             # the list's glEnd ends the caller's triangle
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(0.9, 0.6, 0.2)
        for v in [(-0.8, -0.7), (0.7, -0.6), (0.0, 0.8)]:
            gl.glVertex2f(*v)
    gl.glCallList(1)
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(0.5, 0.5)
    gl.glEnd()


@pytest.mark.parametrize("mode,begin,call_inside", [
    ("GL_COMPILE_AND_EXECUTE", 15, False),      # the fuzzer's
    ("GL_COMPILE_AND_EXECUTE", None, False), ("GL_COMPILE", 15, False), ("GL_COMPILE", None, True),
    ("GL_COMPILE_AND_EXECUTE", None, True)])
def test_glend_outside_a_primitive_in_a_list(reference, mode, begin, call_inside):
    """Found by a 10,000-example run (derandomized): a glEnd compiled with no primitive
    open (after a glBegin of a bad mode) is a command of its own in Mesa's list, run at
    once under GL_COMPILE_AND_EXECUTE; fixedgl kept it with the geometry, run at the next
    command, so glEndList and the next compiled call failed as if inside glBegin."""
    compare(reference, lone_end_scene, mode=mode, begin=begin, call_inside=call_inside)


def stale_vertex_scene(gl):
    from tests.test_fuzz import _run
    _run(gl, ("list", 2, "GL_COMPILE", [("prim", "GL_POINTS", [(0.1, 0.0, 0.0)] * 5, None)]))
    _run(gl, ("list", 1, "GL_COMPILE_AND_EXECUTE", [("prim", "GL_POINTS", [(0.0, 0.0, 0.0)], None),
                                                     ("prim", "GL_LINE_LOOP", [], None)]))
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)


def test_empty_line_loop_in_a_compile_and_execute_list(reference):
    """A deliberate difference the derandomized 10,000-example run found (README, Bad
    input): an empty GL_LINE_LOOP at the end of a GL_COMPILE_AND_EXECUTE list. Mesa's
    vbo_save turns the loop into a strip closed by a copy of its first vertex slot,
    which this list never wrote: here a vertex of the list compiled before (green), whose
    colour its loopback makes current. fixedgl keeps GL's current colour (red, the last
    glColor). The fuzzer leaves such loops out (test_fuzz._no_stale_vertex)."""
    from tests.harness import run_fixedgl
    _, ref_log = reference.run(stale_vertex_scene, (8, 8))
    _, log = run_fixedgl(stale_vertex_scene, (8, 8))
    assert [n for n, _ in log] == [n for n, _ in ref_log] == ["glGetFloatv"]
    assert list(log[0][1]) == [1.0, 0.0, 0.0, 1.0]
    assert list(ref_log[0][1]) == [0.0, 1.0, 0.0, 1.0]


def client_vertex_array_scene(gl, mask):
    import numpy as np
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    verts = np.array([(-0.8, -0.7), (0.7, -0.6), (0.0, 0.8)], np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
    buf = gl.glGenBuffers(1)
    gl.glPushClientAttrib(getattr(gl, mask))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buf)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glVertexPointer(3, gl.GL_FLOAT, 12, np.zeros(9, np.float32))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buf)
    gl.glPopClientAttrib()
    for p in ("GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_STRIDE", "GL_ARRAY_BUFFER_BINDING"):
        gl.glGetFloatv(getattr(gl, p))
    for cap in ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY"):
        gl.glIsEnabled(getattr(gl, cap))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glColor3f(0.9, 0.6, 0.2)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)      # the pointer given before the push, where restored
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@pytest.mark.parametrize("mask", ["GL_CLIENT_ALL_ATTRIB_BITS", "GL_CLIENT_VERTEX_ARRAY_BIT",
                                  "GL_CLIENT_PIXEL_STORE_BIT"])
def test_pop_client_attrib_restores_the_vertex_arrays(reference, mask):
    """Found by a 10,000-example run (derandomized): glPopClientAttrib restored no vertex
    array state (size, stride, pointer, enables, the array buffer binding)."""
    compare(reference, client_vertex_array_scene, mask=mask)


def test_material_inside_an_incomplete_triangle_in_a_list(reference):
    """Found by a 10,000-example run with FIXEDGL_FUZZ_SEED=2, after 2 minutes: a glMaterialfv
    after a vertex inside a GL_COMPILE_AND_EXECUTE list's glBegin; Mesa's glEndList then sets
    GL_INVALID_OPERATION (fixedgl set none)."""
    from tests.test_fuzz import fuzz_scene
    ops = [("list", 1, "GL_COMPILE_AND_EXECUTE",
            [("prim2", "GL_TRIANGLES", [((-0.8, -0.8, -0.5), (0, 0, 1), (0.0, 0.0))] * 2,
              ("glMaterialfv", "GL_FRONT", "GL_DIFFUSE", (1.0, 0.0, 0.0, 1.0)))])]
    compare(reference, fuzz_scene, ops=ops)


_MATERIAL_VERTS = [(-0.8, -0.8, -0.5), (0.7, -0.6, 0.0), (0.0, 0.8, 0.3), (-0.5, 0.5, 0.0), (0.5, 0.5, 0.0),
                   (0.6, 0.1, 0.0)]


def _attribute(gl, call):
    if call == "fog":
        gl.glFogCoordf(0.5)
    else:
        face, pname = ("GL_FRONT", "GL_DIFFUSE") if call == "diffuse" else ("GL_FRONT_AND_BACK", "GL_AMBIENT")
        gl.glMaterialfv(getattr(gl, face), getattr(gl, pname), (1.0, 0.0, 0.0, 1.0))


def attribute_in_list_scene(gl, mode="GL_COMPILE_AND_EXECUTE", prim="GL_TRIANGLES", n=2, at=1, call="diffuse",
                            between=None, lit=False, call_after=False, late=False):
    """A list's glBegin of n vertices with a glMaterialfv (or glFogCoordf) before vertex `at`
    (at == n: after the last; late: after its colour, normal and texcoord), then `between` after its glEnd, glEndList, queries, a draw."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
    gl.glNewList(1, getattr(gl, mode))
    gl.glBegin(getattr(gl, prim))
    for i in range(n + 1):
        if i == at and not (late and i < n):
            _attribute(gl, call)
        if i == n:
            break
        gl.glColor4f(0.2 + 0.1 * i, 0.9 - 0.1 * i, 0.5, 0.75)
        gl.glNormal3f(0, 0, 1)
        gl.glTexCoord2f(0, 0)
        if i == at and late:
            _attribute(gl, call)
        gl.glVertex3f(*_MATERIAL_VERTS[i])
    gl.glEnd()
    if between == "get_error":
        gl.glGetError()
    elif between == "enable":
        gl.glEnable(gl.GL_DEPTH_TEST)
    elif between == "primitive":
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0, 0)
        gl.glEnd()
    elif between == "finish":
        gl.glFinish()
    elif between == "color":
        gl.glColor3f(1, 1, 1)
    elif between == "get":
        gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glEndList()
    gl.glGetError()
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glGetMaterialfv(gl.GL_BACK, gl.GL_AMBIENT)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glIsEnabled(gl.GL_DEPTH_TEST)
    if call_after:
        gl.glCallList(1)
        gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0, 0.6, 0.8)
    for v in ((-0.5, -0.5, 0), (0.5, -0.5, 0), (0, 0.5, 0)):
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glGetError()


@pytest.mark.parametrize("kwargs", [
    {}, {"at": 0}, {"n": 3}, {"n": 3, "at": 2}, {"n": 3, "at": 0}, {"n": 4, "at": 3}, {"n": 1, "at": 0},
    {"prim": "GL_POINTS"}, {"call": "ambient"}, {"call": "fog"}, {"mode": "GL_COMPILE"},
    {"mode": "GL_COMPILE", "call_after": True}, {"call_after": True}, {"between": "get_error"},
    {"between": "get_error", "at": 0}, {"between": "get_error", "late": True}, {"late": True}, {"late": True, "n": 3},
    {"call": "fog", "late": True}, {"between": "enable"}, {"between": "primitive"}, {"between": "finish"},
    {"lit": True}, {"lit": True, "n": 3, "call_after": True},
    pytest.param({"at": 2}, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
        "a glMaterial after the last vertex (before glEnd) of a GL_COMPILE_AND_EXECUTE list: Mesa leaves "
        "the current material as it was (vbo_save keeps it as a vertex attribute no vertex carries); "
        "fixedgl sets it"))),
    pytest.param({"between": "color"}, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
        "Mesa's error comes at a glColor after the glEnd; fixedgl's glColor is recorded with no "
        "hook (its hot path), so the error comes at glEndList"))),
    pytest.param({"between": "get"}, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
        "a glGet of the current colour after the glEnd: Mesa has not run the list's rest yet (the "
        "colour before the list); fixedgl ran it at the glEnd (the list's last colour)"))),
], ids=repr)
def test_attribute_inside_a_list_primitive(reference, kwargs):
    """Mesa's rule, probed: in GL_COMPILE_AND_EXECUTE, a new vertex attribute (glMaterial,
    glFogCoord) after a vertex of an open glBegin makes the next command compiled after its
    glEnd, or glEndList, set GL_INVALID_OPERATION (a glGetError, glGet, glFinish or another
    primitive in between do not)."""
    compare(reference, attribute_in_list_scene, **kwargs)


def test_overlapping_line_edges_across_the_view_volume(reference):
    """Found by a 10,000-example run with FIXEDGL_FUZZ_SEED=3, after 4 minutes: 1-pixel
    GL_LINE edges of a triangle across the bottom plane, two at a narrow angle overlapping
    near their shared vertex. Mesa draws its clipped polygon's edges in the order v0v1,
    v1v2, v2v0; fixedgl's GPU-clipped path drew v2v0, v0v1, v1v2 (2 pixels up to 3 levels)."""
    from tests.test_fuzz import fuzz_scene
    ops = [("glFrontFace", "GL_CW"),
           ("glMultMatrixf", [0.0, -0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0]),
           ("glPolygonMode", "GL_FRONT", "GL_LINE")]
    compare(reference, fuzz_scene, ops=ops)


def two_quad_blocks(gl, between):
    """A smooth GL_QUADS block whose first two vertices coincide, a call between, then a
    GL_QUADS block that needs clipping: one draw (Mesa splits a draw's quads v1-v3 where a
    vertex needs clipping) or two, which shows in the first quad's colour at the shared
    corner."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_QUADS)
    for i, v in enumerate([(-0.8, -0.8, -0.5), (-0.8, -0.8, -0.5), (-0.8, -0.35, -0.5), (-0.35, -0.8, -0.5)]):
        gl.glColor4f(0.2 + 0.1 * i, 0.9 - 0.1 * i, 0.5, 0.75)
        gl.glVertex3f(*v)
    gl.glEnd()
    if between == "material":
        gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    elif between == "material_bad_face":
        gl.glGetMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE)
        gl.glGetError()
    elif between == "light":
        gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE)
    elif between == "current_color":
        gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glBegin(gl.GL_QUADS)
    for v in [(0.0, 0.0, 0.0)] * 3 + [(0.0, 1.25, 0.0)]:
        gl.glColor3f(0.5, 0.5, 0.5)
        gl.glVertex3f(*v)
    gl.glEnd()


@pytest.mark.parametrize("between", [None, "material", "material_bad_face", "light", "current_color"])
def test_get_material_ends_the_draw(reference, between):
    """Found by a 10,000-example run with FIXEDGL_FUZZ_SEED=2 (the fuzzer's queries after
    each call): Mesa's glGetMaterialfv flushes the vertices before it (FLUSH_VERTICES), so
    the blocks around it are two draws; glGetLightfv and glGetFloatv(GL_CURRENT_COLOR) do not."""
    compare(reference, two_quad_blocks, between=between)


def test_get_material_between_quad_blocks_fuzz_case(reference):
    from tests.test_fuzz import fuzz_scene
    a = (-0.8, -0.8, -0.5)
    ops = [("prim2", "GL_QUADS", [(a, (0, 0, 1), (0.0, 0.0)), (a, (0, 0, 1), (0.0, 0.0)),
                                  ((-0.8, -0.35, -0.5), (0, 0, 1), (0.0, 0.0)),
                                  ((-0.35, -0.8, -0.5), (0, 0, 1), (0.0, 0.0))], None),
           ("prim", "GL_QUADS", [(0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 1.25, 0.0)], None)]
    compare(reference, fuzz_scene, ops=ops)
