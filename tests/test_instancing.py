"""Repeated mesh draws held and drawn as one instanced draw (instancing.py): the same
pixels and queries as drawing each by itself, and as Mesa."""
import math
import random
import types

import numpy as np
import pytest

import fixedgl
from fixedgl import current, fastmat, instancing, options
from tests.harness import compare, run_fixedgl

SIZE = (96, 96)


def _view(gl, eye=(0.0, 5.0, 12.0)):
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glColorMask(True, True, True, True)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(45.0, 1.0, 1.0, 60.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def _lit(gl, positional=True):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (3.0, 6.0, 4.0, 1.0 if positional else 0.0))
    gl.glEnable(gl.GL_COLOR_MATERIAL)


def humanoids(gl, frame=3):
    """bench.humanoids, smaller: parts scaled, rotated and coloured each."""
    _view(gl, (0.0, 6.0, 13.0))
    _lit(gl)
    parts = [(0.0, 1.5, 0.0, 1.0, 1.4, 0.6), (0.0, 2.6, 0.0, 0.6, 0.6, 0.6), (-0.7, 1.6, 0.0, 0.3, 1.2, 0.3),
             (0.7, 1.6, 0.0, 0.3, 1.2, 0.3), (0.0, 0.4, 0.0, 0.7, 1.2, 0.35)]
    for k in range(9):
        gl.glPushMatrix()
        gl.glTranslatef(-4.0 + 4.0 * (k % 3), -1.5, -4.0 + 4.0 * (k // 3))
        for j, (x, y, z, sx, sy, sz) in enumerate(parts):
            gl.glPushMatrix()
            gl.glTranslatef(x, y, z)
            gl.glRotatef(5.0 * frame + 17.0 * j + 3.0 * k, 0.0, 1.0, 0.0)
            gl.glColor3f(0.3 + 0.1 * j, 0.5, 0.9 - 0.05 * k)
            gl.glScalef(sx, sy, sz)
            gl.glutSolidCube(1.0)
            gl.glPopMatrix()
        gl.glPopMatrix()
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)


def lit_variants(gl, normalize="GL_RESCALE_NORMAL", two_side=False, local=True, flat=False):
    """Scaled spheres and tori under a local viewer: the eye position, the normal
    matrix and its rescale factor per instance; the projection changes midway."""
    _view(gl)
    _lit(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
    if normalize:
        gl.glEnable(getattr(gl, normalize))
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    for k in range(8):
        if k == 4:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.gluPerspective(50.0, 1.0, 1.0, 60.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPushMatrix()
        gl.glTranslatef(-4.5 + 3.0 * (k % 4), 1.5 - 3.0 * (k // 4), 0.0)
        gl.glRotatef(20.0 * k, 1.0, 0.3, 0.0)
        s = 0.6 + 0.15 * k
        gl.glScalef(s, s, s)
        gl.glColor3f(0.2 + 0.1 * k, 0.7, 0.4)
        gl.glutSolidSphere(1.0, 12, 8)
        gl.glutSolidTorus(0.2, 0.9, 8, 12)
        gl.glPopMatrix()


def projective(gl):
    """A modelview with a projective bottom row: the normal matrix by elimination."""
    _view(gl)
    _lit(gl, positional=False)
    for k in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(-3.0 + 2.0 * k, 0.0, 0.0)
        gl.glMultMatrixf((1, 0, 0, 0.02 * k, 0, 1, 0, 0.01, 0, 0, 1, 0, 0, 0, 0, 1))
        gl.glColor3f(0.9, 0.3 + 0.2 * k, 0.2)
        gl.glutSolidTeapot(0.8)
        gl.glPopMatrix()


def unlit_and_wire(gl):
    """Unlit solids and wire shapes (lines), and two meshes in turn."""
    _view(gl)
    for k in range(6):
        gl.glPushMatrix()
        gl.glTranslatef(-4.0 + 1.6 * k, 0.3 * k - 1.0, 0.0)
        gl.glColor3f(0.1 * k, 1.0 - 0.1 * k, 0.5)
        gl.glutSolidOctahedron()
        gl.glTranslatef(0.0, 2.0, 0.0)
        gl.glutWireCube(1.0)
        gl.glutWireCube(1.0)
        gl.glPopMatrix()


def interleaved(gl, read=True):
    """Order: held cubes, then immediate-mode quads at the same depth (GL_LEQUAL, blended),
    a read back (read: logged, so not against Mesa's GLUT window, which has no alpha),
    a state change, more cubes, a bitmap."""
    _view(gl, (0.0, 0.0, 10.0))
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    for k in range(5):
        gl.glPushMatrix()
        gl.glTranslatef(-3.0 + 1.5 * k, 0.0, 0.0)
        gl.glColor4f(1.0, 0.2 * k, 0.0, 0.6)
        gl.glutSolidCube(1.0)
        gl.glColor4f(0.0, 0.3, 1.0, 0.5)
        gl.glBegin(gl.GL_QUADS)         # in front of the cube: the next cube blends behind it
        for x, y in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
            gl.glVertex3f(x, y, 0.6)
        gl.glEnd()
        gl.glutSolidCube(1.0)
        gl.glPopMatrix()
    if read:
        gl.glReadPixels(40, 48, 4, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    else:
        gl.glFinish()
    gl.glColor3f(0.2, 1.0, 0.2)
    for k in range(3):
        gl.glPushMatrix()
        gl.glTranslatef(-2.0 + 2.0 * k, 2.0, 0.0)
        gl.glutSolidCube(0.8)
        gl.glPopMatrix()
    gl.glDisable(gl.GL_BLEND)
    gl.glRasterPos3f(0.0, 2.0, 0.5)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, bytes([0xAA, 0x55] * 4))
    gl.glutSolidCube(0.8)
    gl.glColorMask(False, False, False, True)      # opaque, as Mesa's GLUT window (no alpha)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)


def quadrics(gl, frame=2):
    """Smooth-shaded GLU quadrics (quad strips) in a row across the view: the middle
    ones inside the clip volume (held), those at the sides and the one through the near
    plane clipped (drawn by themselves, their quads split where Mesa clips)."""
    _view(gl, (0.0, 2.0, 9.0))
    _lit(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    q = gl.gluNewQuadric()
    for k in range(9):
        gl.glPushMatrix()
        gl.glTranslatef(-7.0 + 1.75 * k, 0.4 * (k % 3) - 0.5, 0.0)
        gl.glRotatef(30.0 * frame + 25.0 * k, 1.0, 0.4, 0.0)
        gl.glColor3f(0.2 + 0.08 * k, 0.8 - 0.05 * k, 0.5)
        gl.gluCylinder(q, 0.6, 0.3, 1.2, 12, 3)
        gl.glPopMatrix()
    for k in range(5):
        gl.glPushMatrix()
        gl.glTranslatef(-3.0 + 1.5 * k, -2.2, 0.0 if k != 2 else 7.6)     # k = 2 crosses the near plane
        gl.glColor3f(0.9, 0.3 + 0.1 * k, 0.2)
        gl.gluSphere(q, 0.7, 10, 7)
        gl.glTranslatef(0.0, 2.6, 0.0)
        gl.gluDisk(q, 0.2, 0.6, 10, 2)
        gl.glPopMatrix()
    gl.gluDeleteQuadric(q)


def crowd(gl, frame=4, n=150, spheres=False):
    """n lit cubes (or glutSolidSpheres), each moved, rotated, scaled and coloured: more
    than a group holds before it is drawn in parts (Held.part)."""
    _view(gl, (0.0, 7.0, 14.0))
    _lit(gl)
    for k in range(n):
        gl.glPushMatrix()
        gl.glTranslatef(-6.0 + 0.9 * (k % 14), -2.0 + 0.45 * (k // 14), -3.0 + 0.3 * (k % 5))
        gl.glRotatef(7.0 * frame + 11.0 * k, 0.3, 1.0, 0.2)
        gl.glColor3f(0.2 + 0.005 * k, 0.9 - 0.004 * k, 0.5)
        gl.glScalef(0.4 + 0.002 * k, 0.5, 0.35)
        if spheres:
            gl.glutSolidSphere(0.8, 10, 7)
        else:
            gl.glutSolidCube(1.0)
        gl.glPopMatrix()


SCENES = {       # name: (scene, its arguments)
    "humanoids": (humanoids, {}),
    "crowd": (crowd, {}),
    "crowd_spheres": (crowd, dict(spheres=True, n=80)),
    "rescale": (lit_variants, {}),
    "normalize_two_side": (lit_variants, dict(normalize="GL_NORMALIZE", two_side=True)),
    "flat_infinite_viewer": (lit_variants, dict(normalize=None, local=False, flat=True)),
    "projective": (projective, {}),
    "unlit_and_wire": (unlit_and_wire, {}),
    "interleaved": (interleaved, {}),
    "quadrics": (quadrics, {}),
}


def _run(scene, **opts):
    old = options.hint(**opts)
    try:
        img, log = run_fixedgl(scene, SIZE)
        r = current.context().state.renderer
        return img, log, r.draws
    finally:
        options.hint(**old)


def _draws(scene, **opts):
    old = options.hint(**opts)
    try:
        run_fixedgl(lambda gl: None, SIZE)
        r = current.context().state.renderer
        before = r.draws
        run_fixedgl(scene, SIZE)
        return r.draws - before
    finally:
        options.hint(**old)


def _same(a, b):
    (img, log, _), (img2, log2, _) = a, b
    assert np.array_equal(img, img2)
    assert [(n, np.asarray(v).tobytes()) for n, v in log] == [(n, np.asarray(v).tobytes()) for n, v in log2]


@pytest.mark.parametrize("name", SCENES)
def test_bit_identical_to_separate_draws(name):
    fn, kw = SCENES[name]
    scene = lambda gl: fn(gl, **kw)
    _same(_run(scene, instancing=True), _run(scene, instancing=False))


@pytest.mark.parametrize("name", SCENES)
def test_against_mesa(glut_reference, name):
    fn, kw = SCENES[name]
    compare(glut_reference, fn, SIZE, **(dict(read=False) if fn is interleaved else kw))


def test_fewer_draws():
    on, off = _draws(humanoids, instancing=True), _draws(humanoids, instancing=False)
    assert off == 45 and on == 1
    assert _draws(humanoids, batching=False) == 45      # batching off: every shape by itself


def test_batching_off_draws_each_block():
    def blocks(gl):
        _view(gl)
        for k in range(10):
            gl.glPushMatrix()
            gl.glTranslatef(0.3 * k, 0.0, 0.0)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex3f(0, 0, 0)
            gl.glVertex3f(1, 0, 0)
            gl.glVertex3f(0, 1, 0)
            gl.glEnd()
            gl.glPopMatrix()
    assert _draws(blocks) == 1
    assert _draws(blocks, batching=False) == 10
    _same(_run(blocks), _run(blocks, batching=False))


def test_state_change_draws_the_held_group():
    """A change of anything but the matrices and the colour draws what is held first."""
    def scene(gl):
        _view(gl)
        _lit(gl)
        gl.glutSolidCube(1.0)
        gl.glTranslatef(1.0, 0.0, 0.0)
        gl.glutSolidCube(1.0)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glTranslatef(1.0, 0.0, 0.0)
        gl.glutSolidCube(1.0)
    assert _draws(scene) == 2
    _same(_run(scene), _run(scene, instancing=False))


def test_held_until_drawn():
    run_fixedgl(lambda gl: None, SIZE)
    from fixedgl.GL import glFlush
    from fixedgl.GLUT import glutSolidCube
    s = current.context().state
    glutSolidCube(1.0)
    glutSolidCube(1.0)
    assert s.held is not None and len(s.held.ms) == 2
    glFlush()
    assert s.held is None


def _matrices():
    rnd = random.Random(7)
    out = [fastmat.IDENTITY, (0.0,) * 16, (1e-9, 0, 0, 0, 0, 1e-9, 0, 0, 0, 0, 1e-9, 0, 0, 0, 0, 1),
           (1e30, 0, 0, 0, 0, 1e30, 0, 0, 0, 0, 1e-30, 0, 0, 0, 0, 1), (math.nan,) + fastmat.IDENTITY[1:],
           (math.inf,) + fastmat.IDENTITY[1:]]
    for _ in range(300):
        m = [rnd.uniform(-3, 3) * 10.0 ** rnd.randint(-6, 6) for _ in range(12)] + [0.0, 0.0, 0.0, 1.0]
        out.append(fastmat.r32(*m))
    return out


def test_normal_matrices_bit_identical():
    from fixedgl.lighting import _normal_matrix
    ms = _matrices()
    rows, scale = instancing.normal_matrices(np.array(ms, np.float64))
    for m, r, sc in zip(ms, rows, scale):
        want = fastmat.normal_matrix(m) or _normal_matrix(np.array(m, np.float32).reshape(4, 4))
        assert r.tobytes() == want[0]
        assert np.float32(sc) == np.float32(want[1])


def test_option_from_hint_and_environment():
    assert options.current["instancing"] is True
    env = {"FIXEDGL_INSTANCING": "0"}
    saved = dict(options.current)
    try:
        options.from_environment(env)
        assert options.current["instancing"] is False
    finally:
        options.current.update(saved)
    with pytest.raises(fixedgl.Error):
        options.hint(instancing="maybe")


def test_held_draws_limited(monkeypatch):
    """Past Held.LIMIT draws a group is drawn and a new one begins."""
    def scene(gl):
        _view(gl)
        _lit(gl)
        for k in range(10):
            gl.glPushMatrix()
            gl.glTranslatef(-4.5 + k, 0.0, 0.0)
            gl.glColor3f(0.1 * k, 0.5, 0.5)
            gl.glutSolidCube(0.8)
            gl.glPopMatrix()
    monkeypatch.setattr(instancing.Held, "LIMIT", 3)
    assert _draws(scene) == 4
    _same(_run(scene), _run(scene, instancing=False))


def test_held_group_drawn_in_parts(monkeypatch):
    """A group past Held.part draws what it holds as a part and glFlushes (llvmpipe
    rasterizes it while the next draws are recorded), then goes on; while the last
    part flushed is still being rasterized (Renderer.scene_done) it holds a part more
    first. The same pixels as drawing every cube by itself."""
    from fixedgl import renderer as _renderer
    flushes, real = [], _renderer.Renderer.flush_scene
    monkeypatch.setattr(_renderer.Renderer, "flush_scene", lambda self: (flushes.append(1), real(self)))
    monkeypatch.setattr(_renderer, "SCENE_TRIANGLES", 1 << 30)     # only the parts flush
    run_fixedgl(lambda gl: None, SIZE)
    s = current.context().state
    parts = []
    held = instancing.Held.__init__
    monkeypatch.setattr(instancing.Held, "__init__", lambda h, *a: (held(h, *a), parts.append(h.part))[0])
    for done in (True, False):
        monkeypatch.setattr(_renderer.Renderer, "scene_done", lambda self: done)
        del flushes[:], parts[:]
        draws = _draws(crowd)
        assert len(parts) == 1 and 32 <= parts[0] < 150
        assert draws == (math.ceil(150 / parts[0]) if done else 1) and len(flushes) == draws - 1
        assert s.held is None
        _same(_run(crowd), _run(crowd, instancing=False))


def test_scene_done_after_finish():
    """The fences flush_scene sets are signalled once llvmpipe has drawn the scenes."""
    run_fixedgl(crowd, SIZE)
    r = current.context().state.renderer
    from fixedgl.renderer import IN_FLIGHT
    for _ in range(IN_FLIGHT + 3):
        r.flush_scene()
    assert len(r._fences) == IN_FLIGHT      # only the last ones kept
    fixedgl.GL.glFinish()
    assert r.scene_done() and not r._fences


def test_part_sizes():
    """A part holds about PART_VERTICES vertices, PART_MIN draws at least."""
    for n, want in ((36, instancing.PART_VERTICES // 36), (10 ** 5, instancing.PART_MIN),
                    (1, instancing.PART_VERTICES)):
        geo = types.SimpleNamespace(pos=np.zeros((n, 4), np.float32))
        h = instancing.Held(None, geo)
        assert h.part == h.limit == max(instancing.PART_MIN, want)
        assert instancing.Held(None, geo, parts=False).part == instancing.LIMIT


def test_whole_in_a_large_viewport():
    """Past PART_PIXELS of viewport a group is drawn whole, at its end."""
    def scene(gl):
        gl.glViewport(0, 0, 400, 400)
        crowd(gl)
    run_fixedgl(lambda gl: None, SIZE)
    assert 400 * 400 > instancing.PART_PIXELS
    assert _draws(scene) == 1 and _draws(crowd) > 1


def _bumpy_quads():
    """A cached mesh of smooth GL_QUADS (4 x 4 cells, normals tilted every way): which
    diagonal splits each quad shows in its lit colours."""
    rnd = np.random.default_rng(5)
    g = np.linspace(-1.0, 1.0, 5)
    pos, nrm = [], []
    for i in range(4):
        for j in range(4):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                pos.append((g[i + di], g[j + dj], 0.0))
                n = rnd.uniform(-1, 1, 3) + (0.0, 0.0, 1.5)
                nrm.append(n / np.linalg.norm(n))
    return [(fixedgl.GL.GL_QUADS, np.array(pos, np.float32), np.array(nrm, np.float32), None)]


def bumpy(gl):
    """The bumpy quads six times in a row, the outer ones through the sides of the view;
    smooth shading, a local light: held where inside, drawn by themselves where clipped."""
    _view(gl, (0.0, 0.0, 6.0))
    _lit(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.5, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    s = current.state()
    for k in range(6):
        gl.glPushMatrix()
        gl.glTranslatef(-2.75 + 1.1 * k, 0.1 * k - 0.3, 0.0)
        gl.glRotatef(6.0 * k, 0.0, 1.0, 0.0)
        gl.glScalef(0.5, 0.5, 0.5)
        gl.glColor3f(0.3 + 0.1 * k, 0.6, 0.4)
        s.draw_mesh(("test bumpy quads",), _bumpy_quads)
        gl.glPopMatrix()


def _held_sizes(scene):
    sizes, real = [], instancing.draw

    def draw(renderer, state, part=False):
        sizes.append(len(state.held.ms))
        real(renderer, state, part)
    instancing.draw = draw
    try:
        img = _run(scene)[0]
    finally:
        instancing.draw = real
    return img, sizes


def test_smooth_quads_held_where_inside(monkeypatch):
    """Smooth quads join a held group where the whole mesh is inside the clip volume; a
    clipped draw ends the group and draws by itself, split as Mesa splits clipped quads:
    bit-identical to drawing each by itself. Taken as inside, the clipped ones draw
    other pixels (so the comparison can fail)."""
    img, sizes = _held_sizes(bumpy)
    assert sizes == [4]
    assert np.array_equal(img, _run(bumpy, instancing=False)[0])
    monkeypatch.setattr(instancing, "inside", lambda state, geo: True)
    wrong, sizes = _held_sizes(bumpy)
    assert sizes == [6] and not np.array_equal(img, wrong)


def test_quadrics_held():
    """GLU's quad strips held where inside (a few groups), the clipped ones not."""
    _, sizes = _held_sizes(quadrics)
    assert sum(sizes) < 9 + 10 and max(sizes) >= 3


def _outside_any(t, pos):
    from fixedgl.renderer import outside_clip_volume
    return outside_clip_volume(np.asarray(pos, np.float32), np.array(t, np.float32).reshape(4, 4)).any()


def test_box_inside_is_conservative():
    """box_inside True only where no vertex needs clipping; near the volume's faces
    (within its margin) it says False. C and Python forms agree."""
    rnd = np.random.default_rng(3)
    pos = np.c_[rnd.uniform(-1, 1, (200, 3)), np.ones(200)].astype(np.float32)
    box = tuple(pos.astype(np.float64).min(0).tolist() + pos.astype(np.float64).max(0).tolist())
    p = fastmat.glu_perspective(45.0, 1.0, 1.0, 50.0)
    held = unclipped = 0
    for k in range(400):
        z = -float(rnd.uniform(2.5, 9.0)) if k % 7 else -1.0 - float(rnd.uniform(0, 0.02))
        x, y = rnd.uniform(-2, 2, 2).tolist()
        m = fastmat.rotated(fastmat.translated(fastmat.IDENTITY, x, y, z), float(rnd.uniform(0, 360)),
                            *rnd.uniform(-1, 1, 3).tolist())
        t = fastmat.mul(p, m)
        ok = instancing.box_inside_py(t, box)
        if instancing._accel is not None:
            assert instancing._accel.box_inside(p, m, box) is ok
        unclipped += not _outside_any(t, pos)
        if ok:
            held += 1
            assert not _outside_any(t, pos)
    assert 50 < held < 380 and held > 0.6 * unclipped, (held, unclipped)
    assert not instancing.box_inside_py((math.nan,) + fastmat.IDENTITY[1:], box)
    assert not instancing.box_inside_py((math.inf,) + fastmat.IDENTITY[1:], box)
    assert not instancing.box_inside_py(fastmat.IDENTITY, (-1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0))    # on x = w
    assert instancing.box_inside_py(fastmat.IDENTITY, (-0.9, 0.0, 0.0, 1.0, 0.9, 0.0, 0.0, 1.0))
