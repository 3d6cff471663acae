"""Small batches under their own transform drawn as one (fixedgl/stream.py): against
Mesa, bit for bit against drawing each block by itself, and the vectorized MVP
against fastmat.mul."""
import math

import numpy as np
import pytest

from fixedgl import fastmat, stream
from tests.harness import compare, run_fixedgl

MODES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
         "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]
SQUARE = [(0.0, 0.0), (0.3, 0.02), (0.33, 0.31), (0.01, 0.3)]
STRIP = [(0.0, 0.0), (0.0, 0.3), (0.15, 0.02), (0.16, 0.31), (0.3, 0.0), (0.31, 0.3)]


def blocks_scene(gl, mode, shade, n=30, projection_change=False):
    """The course pattern: glPushMatrix, glTranslatef (+ glRotatef, glScalef), one
    glBegin/glEnd block, glPopMatrix; some blocks cross the view volume's edge."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(getattr(gl, shade))
    gl.glPointSize(3)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(50.0, 1.0, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(0.0, 0.3, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    pts = STRIP if mode in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP") else SQUARE
    side = int(math.ceil(math.sqrt(n)))
    for k in range(n):
        if projection_change and k == n // 2:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glFrustum(-0.3, 0.3, -0.25, 0.25, 0.5, 20.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPushMatrix()
        gl.glTranslatef(-1.9 + 3.9 * (k % side) / (side - 1), -1.6 + 3.3 * (k // side) / (side - 1), -0.1 * (k % 3))
        gl.glRotatef(7.0 * k, 0.0, 0.0, 1.0)
        if k % 4 == 1:
            gl.glScalef(1.5, 0.7, 1.0)
        gl.glBegin(getattr(gl, mode))
        for i, (x, y) in enumerate(pts):
            gl.glColor3f(0.2 + 0.8 * ((k + i) % 3 == 0), 0.3 + 0.1 * i, 1.0 - 0.03 * k)
            gl.glVertex3f(x, y, 0.05 * i)
        gl.glEnd()
        gl.glPopMatrix()
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", MODES)
def test_blocks_against_mesa(reference, mode, shade):
    compare(reference, blocks_scene, mode=mode, shade=shade)


@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_TRIANGLES", "GL_POINTS", "GL_LINE_LOOP"])
def test_projection_change_within_batch(reference, mode):
    compare(reference, blocks_scene, mode=mode, shade="GL_SMOOTH", projection_change=True)


def mixed_scene(gl):
    """Blocks of different modes, matrix changes with nothing drawn between, and a
    state change (line width) that does flush in the middle."""
    blocks_scene(gl, "GL_QUADS", "GL_SMOOTH", n=9)
    for k, mode in enumerate(["GL_TRIANGLE_FAN", "GL_LINES", "GL_QUADS", "GL_POINTS", "GL_TRIANGLE_STRIP"]):
        gl.glPushMatrix()
        gl.glTranslatef(0.2 * k - 0.5, 0.1 * k, 0.0)
        gl.glPushMatrix()
        gl.glScalef(0.5, 0.5, 0.5)
        gl.glPopMatrix()
        gl.glRotatef(20.0 * k, 1.0, 1.0, 0.0)
        if k == 2:
            gl.glLineWidth(3.0)
        gl.glBegin(getattr(gl, mode))
        for x, y in SQUARE:
            gl.glColor3f(x + 0.5, y + 0.4, 0.5)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glPopMatrix()


def test_mixed_blocks_against_mesa(reference):
    compare(reference, mixed_scene)


def _both(scene):
    """The scene's pixels and log with blocks drawn as one and each by itself."""
    saved = stream.ENABLED
    try:
        stream.ENABLED = True
        merged = run_fixedgl(scene)
        stream.ENABLED = False
        apart = run_fixedgl(scene)
    finally:
        stream.ENABLED = saved
    return merged, apart


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_bit_identical_to_separate_draws(mode, shade):
    (img, log), (img2, log2) = _both(lambda gl: blocks_scene(gl, mode, shade, n=40))
    assert np.array_equal(img, img2)
    assert [(n, np.asarray(v).tobytes()) for n, v in log] == [(n, np.asarray(v).tobytes()) for n, v in log2]


def test_mixed_bit_identical():
    (img, _), (img2, _) = _both(mixed_scene)
    assert np.array_equal(img, img2)


def test_one_draw_for_the_blocks():
    from fixedgl import current
    run_fixedgl(lambda gl: None)
    r = current.context().state.renderer if hasattr(current.context(), "state") else None
    if r is None:
        pytest.skip("no renderer handle")
    before = r.draws
    run_fixedgl(lambda gl: blocks_scene(gl, "GL_QUADS", "GL_SMOOTH", n=40))
    assert r.draws - before <= 3


def lit_scene(gl):
    """Lighting reads the modelview beyond the position: each block draws by itself."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glNormal3f(0.0, 0.0, 1.0)
    blocks_scene(gl, "GL_QUADS", "GL_SMOOTH", n=16)


def test_lit_blocks_against_mesa(reference):
    compare(reference, lit_scene)


def test_lit_blocks_not_merged():
    (img, _), (img2, _) = _both(lit_scene)
    assert np.array_equal(img, img2)


# ---- the MVP of each block ------------------------------------------------------------

def _random_matrices(rng, k):
    out = []
    for i in range(k):
        m = rng.standard_normal(16).astype(np.float32) * np.float32(10.0 ** rng.integers(-3, 4))
        if i % 2:
            m[12:] = (0, 0, 0, 1)
        if i % 7 == 3:
            m[rng.integers(0, 16)] = np.float32(rng.choice([np.inf, -np.inf, np.nan, 0.0, -0.0]))
        out.append(tuple(float(v) for v in m))
    return out


def test_mvps_as_fastmat_mul():
    rng = np.random.default_rng(9)
    ps, ms = _random_matrices(rng, 300), _random_matrices(rng, 300)
    rng.shuffle(ms)
    got = stream.mvps(np.array(ps, np.float32).reshape(-1, 4, 4), np.array(ms, np.float32).reshape(-1, 4, 4))
    want = np.array([fastmat.mul(p, m) for p, m in zip(ps, ms)], np.float32).reshape(-1, 4, 4)
    assert got.tobytes() == want.tobytes()


# ---- GLU's matrices on Python floats (fastmat) ---------------------------------------------

def test_glu_matrices_as_numpy():
    from fixedgl import matrices
    rng = np.random.default_rng(3)
    vals = [0.0, -0.0, 1.0, 1e-30, 1e30, 3e38, np.inf, np.nan]
    for i in range(3000):
        eye, center, up = (tuple(float(v) for v in rng.standard_normal(3) * 10.0 ** rng.integers(-4, 5))
                           for _ in range(3))
        if i % 5 == 0:
            up = (0.0, 1.0, 0.0)
        if i % 11 == 0:
            center = eye
        if i % 13 == 0:
            eye = tuple(rng.choice(vals) for _ in range(3))
        want = matrices.glu_look_at(eye, center, up)
        got = np.array(fastmat.glu_look_at(eye, center, up), np.float32).reshape(4, 4)
        assert got.tobytes() == want.tobytes(), (eye, center, up)
        fovy, aspect, n, f = (float(v) for v in rng.uniform(-5, 200, 4))
        if i % 7 == 0:
            n = f
        if i % 17 == 0:
            aspect = rng.choice(vals[:6])
        want = matrices.glu_perspective(fovy, aspect, n, f)
        got = fastmat.glu_perspective(fovy, aspect, n, f)
        if want is None:
            assert got is None
        else:
            assert np.array(got, np.float32).reshape(4, 4).tobytes() == want.tobytes()
    for ints in [(45, 1, 1, 100), (90, 2, 3, 7)]:
        assert np.array(fastmat.glu_perspective(*ints), np.float32).tobytes() == \
            matrices.glu_perspective(*ints).reshape(16).tobytes()
