"""cull.py: retained triangles outside the view volume left out, the rest drawn in runs
by whether they may need clipping. The pixels are those of one whole draw (bit for bit)
and Mesa's; the blocks it leaves out are wholly outside a plane."""
import math

import numpy as np
import pytest

import fixedgl
from fixedgl import bench, cull, matrices, renderer
from fixedgl.renderer import MVP
from tests.harness import compare, run_fixedgl

N = 48      # the floor's quads a side: 4 x 48 x 48 vertices, above cull.MIN_TRIANGLES


def _quads(gl, n=N, lit=False):
    s = 16.0 / n
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        for j in range(n):
            x, z = -8.0 + i * s, -8.0 + j * s
            gl.glColor3f(0.9, 0.9, 0.9) if (i + j) & 1 else gl.glColor3f(0.2, 0.3, 0.5)
            for dx, dz in ((0, 0), (0, 1), (1, 1), (1, 0)):
                y = 0.3 * math.sin(x + dx * s) * math.cos(z + dz * s)
                gl.glNormal3f(0.1 * dx, 1.0, 0.1 * dz)
                gl.glVertex3f(x + dx * s, y, z + dz * s)
    gl.glEnd()


# Views of the floor: from above (cut at the bottom of the window), from inside it (the
# near plane cuts it, half of it behind the eye), from far (all of it in view), from
# below looking away (none of it), tilted (every side plane cuts it).
VIEWS = [((0.0, 6.0, 14.0), (0.0, 0.0, 0.0), 45.0), ((0.0, 0.5, 0.0), (3.0, 0.0, 5.0), 60.0),
         ((0.0, 40.0, 30.0), (0.0, 0.0, 0.0), 45.0), ((0.0, -1.0, 0.0), (0.0, -5.0, 0.0), 30.0),
         ((7.0, 3.0, 7.0), (-2.0, 0.0, -1.0), 25.0)]


def _view(gl, eye, at, fovy, spin=0.0, clear=True):
    if clear:
        gl.glClearColor(0.1, 0.1, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(fovy, 1.0, 0.5, 60.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, *at, 0.0, 1.0, 0.0)
    gl.glRotatef(spin, 0.0, 1.0, 0.0)


def list_views(gl, lit=False, flat=False):
    """The floor compiled once, replayed under each view (drawn twice per view: the
    second replay draws in blocks) and a few spins, each frame read back."""
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 5.0, 3.0, 1.0))
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    gl.glNewList(1, gl.GL_COMPILE)
    _quads(gl)
    gl.glEndList()
    frames = []
    for eye, at, fovy in VIEWS:
        for spin in (0.0, 37.0):
            _view(gl, eye, at, fovy, spin)
            gl.glCallList(1)
            gl.glTranslatef(0.0, 0.01, 0.0)
            gl.glCallList(1)
            frames.append(gl.glReadPixels(0, 0, 96, 96, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    return frames


def array_views(gl):
    """The floor from client arrays, glDrawArrays(GL_QUADS) twice per view."""
    n, s = N, 16.0 / N
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    x, z = (-8.0 + i * s).ravel(), (-8.0 + j * s).ravel()
    y = np.zeros_like(x)
    v = np.stack([np.stack([x, y, z], 1), np.stack([x, y, z + s], 1), np.stack([x + s, y, z + s], 1),
                  np.stack([x + s, y, z], 1)], 1).reshape(-1, 3).astype(np.float32)
    c = np.repeat(np.where(((i + j) & 1).ravel()[:, None], (0.9, 0.9, 0.9), (0.2, 0.3, 0.5)), 4, 0).astype(np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, c)
    frames = []
    for eye, at, fovy in VIEWS:
        _view(gl, eye, at, fovy, 20.0)
        gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
        gl.glTranslatef(0.0, 0.01, 0.0)
        gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
        frames.append(gl.glReadPixels(0, 0, 96, 96, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    return frames


def immediate_views(gl):
    """The floor in immediate mode, the same batch each view (drawn from the kept buffers)."""
    frames = []
    for eye, at, fovy in VIEWS:
        _view(gl, eye, at, fovy, 10.0)
        _quads(gl)
        gl.glFinish()
        frames.append(gl.glReadPixels(0, 0, 96, 96, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    return frames


def _left_out(monkeypatch):
    """Record every Blocks.runs result: (blocks left out, runs drawn or None)."""
    seen = []
    runs = cull.Blocks.runs

    def spy(self, mvp):
        out = runs(self, mvp)
        seen.append((self.left_out, None if out is None else len(out[1])))
        return out
    monkeypatch.setattr(cull.Blocks, "runs", spy)
    return seen


@pytest.mark.parametrize("scene", [list_views, array_views, immediate_views,
                                   lambda gl: list_views(gl, lit=True), lambda gl: list_views(gl, flat=True)],
                         ids=["list", "arrays", "immediate", "list-lit", "list-flat"])
def test_same_pixels_as_one_draw(scene, monkeypatch):
    seen = _left_out(monkeypatch)
    images = {}
    for on in (True, False):
        old = fixedgl.hint(frustum=on)
        try:
            images[on] = run_fixedgl(scene, (96, 96))[1]
        finally:
            fixedgl.hint(**old)
    frames = [v for name, v in images[True] if name == "glReadPixels"]
    assert len(frames) >= len(VIEWS)
    for (name, a), (_, b) in zip(images[True], images[False]):
        if name == "glReadPixels":
            assert np.array_equal(np.frombuffer(a, np.uint8), np.frombuffer(b, np.uint8))
    # it did leave blocks out, and drew in several runs, and all in one draw somewhere
    assert any(left > 0 for left, _ in seen)
    assert any(runs is not None and runs > 1 for _, runs in seen)
    assert any(runs is None for _, runs in seen) or any(runs == 0 for _, runs in seen)


def test_blocks_left_out_are_outside():
    """Every vertex of a block left out is outside one plane (float64 clip coordinates,
    beyond the rounding margin); a block drawn alone in one run has its vertices inside."""
    rng = np.random.default_rng(7)
    pos = np.ones((6000, 4), np.float32)
    pos[:, :3] = rng.uniform(-20, 20, (6000, 3)).astype(np.float32)
    # neighbouring vertices in the same triangles: blocks with small boxes
    order = np.argsort(pos[:, 0] // 2 * 100 + pos[:, 2] // 2)
    idx = order[np.arange(len(order) - 2)[:, None] + np.arange(3)].reshape(-1).astype(np.uint32)
    b = cull.blocks(pos, idx)
    proj = tuple(float(v) for v in np.asarray(matrices.glu_perspective(50.0, 1.0, 1.0, 30.0), np.float32).ravel())
    for spin in range(0, 360, 45):
        c, s = math.cos(math.radians(spin)), math.sin(math.radians(spin))
        mv = tuple(float(v) for v in np.float32([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, -4.0], [0, 0, 0, 1]]).ravel())
        mvp = MVP(proj, mv)
        runs = b.runs(mvp)
        clip = pos.astype(np.float64) @ mvp.array.astype(np.float64).T
        tri_in = (np.abs(clip[:, :3]) <= clip[:, 3:4]).all(1)[idx].reshape(-1, 3)
        drawn = np.zeros(len(idx) // 3, bool)
        if runs is None:
            drawn[:] = True
        else:
            for off, count in zip(*runs):
                drawn[off // 12:(off // 4 + count) // 3] = True
        assert drawn[tri_in.any(1)].all()           # every triangle with a vertex inside is drawn
        assert b.left_out > 0 or runs is None


def mesa_scene(gl, view, lit):
    """The list drawn twice under one view (the second replay in blocks); the frame."""
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 5.0, 3.0, 1.0))
    gl.glNewList(1, gl.GL_COMPILE)
    _quads(gl)
    gl.glEndList()
    _view(gl, *VIEWS[view], 37.0)
    gl.glCallList(1)
    gl.glTranslatef(0.3, 0.2, 0.0)
    gl.glCallList(1)


@pytest.mark.parametrize("view", [0, 1, 4])
@pytest.mark.parametrize("lit", [False, True])
def test_against_mesa(reference, view, lit, monkeypatch):
    seen = _left_out(monkeypatch)
    compare(reference, mesa_scene, (96, 96), view=view, lit=lit)
    assert any(left > 0 for left, _ in seen)


# ---- llvmpipe's scenes: a glFlush after renderer.SCENE_TRIANGLES --------------------------

def teapots_and_spheres(gl):
    """bench.teapots (64 held: one instanced draw, in parts) and 6 finely tessellated spheres
    (one draw each), lit."""
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)        # opaque: GLUT's window has no alpha
    bench.teapots(gl, 3)
    q = gl.gluNewQuadric()
    for k in range(6):
        gl.glPushMatrix()
        gl.glTranslatef(-5.0 + 2.0 * k, 2.0, 0.0)
        gl.gluSphere(q, 0.8, 48, 32)
        gl.glPopMatrix()
    gl.gluDeleteQuadric(q)


def _flushes(monkeypatch):
    from fixedgl import current
    r = current.context().state.renderer
    calls = []
    fence = r.gl.FenceSync          # Renderer.flush_scene's flush (a fence flushes, as glFlush)
    monkeypatch.setattr(r.gl, "FenceSync", lambda *a: (calls.append(1), fence(*a))[1])
    return calls


def test_scene_parts_same_pixels(monkeypatch):
    run_fixedgl(lambda gl: None, (96, 96))          # the harness's context, made current
    calls = _flushes(monkeypatch)
    images = {}
    for limit in (1 << 40, 2000):
        monkeypatch.setattr(renderer, "SCENE_TRIANGLES", limit)
        calls.clear()
        images[limit] = run_fixedgl(teapots_and_spheres, (96, 96))[0]
        if limit == 2000:
            assert len(calls) > 10          # the instanced teapots in parts, the spheres
    assert np.array_equal(images[1 << 40], images[2000])


def test_scene_parts_against_mesa(glut_reference, monkeypatch):
    monkeypatch.setattr(renderer, "SCENE_TRIANGLES", 2000)
    compare(glut_reference, teapots_and_spheres, (96, 96))
