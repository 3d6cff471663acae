"""What a draw derives only when it changed: small batches drawn again from their kept
buffers (Renderer.small), the raster state set only when its values changed
(Renderer.apply), the quad split kept while the clip test is the same, the MVP kept for
matrices of the same bits, the lighting rows kept by their inputs, light values given
again found without numpy (lighting._unchanged), and the plain glReadPixels. Each
against the path that derives it all every time, bit for bit, and against Mesa."""
import numpy as np
import pytest

from fixedgl import context, lighting, renderer
from fixedgl.GL import (GL_AMBIENT, GL_COLOR_BUFFER_BIT, GL_DIFFUSE, GL_LIGHT1, GL_LIGHT_MODEL_AMBIENT, GL_LINES,
                        GL_PACK_ROW_LENGTH, GL_RGBA, GL_SPECULAR, GL_UNSIGNED_BYTE, glBegin, glClear, glEnd,
                        glGetError, glGetFloatv, glGetLightfv, glLightfv, glLightModelfv, glPixelStorei,
                        glReadPixels, glRotatef, glScalef, glVertex3f, GL_SPOT_DIRECTION)
from tests import harness
from tests.harness import compare, run_fixedgl

SIZE = (64, 64)


def _grid(gl):
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glBegin(gl.GL_LINES)
    for i in range(-8, 9, 2):
        gl.glVertex3f(-8.0, 0.0, float(i))
        gl.glVertex3f(8.0, 0.0, float(i))
        gl.glVertex3f(float(i), 0.0, -8.0)
        gl.glVertex3f(float(i), 0.0, 8.0)
    gl.glEnd()


def _quad(gl, y=0.0, r=20.0):
    """A smooth lit quad of corners of their own colours, 2r a side: its split (v0-v2, or
    v1-v3 where a vertex needs clipping) shows."""
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.9, 0.2, 0.1)
    gl.glVertex3f(-r, y, -r)
    gl.glColor3f(0.1, 0.9, 0.2)
    gl.glVertex3f(-r, y, r)
    gl.glColor3f(0.2, 0.1, 0.9)
    gl.glVertex3f(r, y, r)
    gl.glColor3f(0.9, 0.9, 0.1)
    gl.glVertex3f(r, y, -r)
    gl.glEnd()


def _view(gl, eye):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(50.0, 1.0, 1.0, 60.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def repeated_small_batches(gl, frames=6, read=True):
    """Frames of the same few small batches: some under the last frame's view, some
    under another, with raster state changed and changed back between them, each read
    back (read)."""
    gl.glClearColor(0.9, 0.95, 1.0, 1.0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 6.0, 3.0, 1.0))
    eyes = [(0.0, 6.0, 14.0), (0.0, 6.0, 14.0), (5.0, 3.0, 9.0), (0.0, 6.0, 14.0), (-4.0, 10.0, 2.0),
            (-4.0, 10.0, 2.0)]
    for k, eye in enumerate(eyes[:frames]):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _view(gl, eye)
        gl.glDisable(gl.GL_LIGHTING)
        _grid(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0 + (k % 3), 6.0, 3.0, 1.0))    # moved, and back
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60.0 if k == 3 else 180.0)
        gl.glShadeModel(gl.GL_SMOOTH if k != 4 else gl.GL_FLAT)
        _quad(gl, -0.5)
        gl.glDepthFunc(gl.GL_GREATER if k == 2 else gl.GL_LESS)
        gl.glColorMask(True, k != 5, True, True)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glDisable(gl.GL_BLEND)           # changed and back: the same raster values
        gl.glPushMatrix()
        gl.glTranslatef(0.5 * k, 1.0, 0.0)
        _quad(gl, 0.0, 3.0)                 # inside the view from some eyes, not others
        gl.glPopMatrix()
        gl.glDepthFunc(gl.GL_LESS)
        gl.glColorMask(True, True, True, True)
        gl.glFinish()
        if read:
            gl.glReadPixels(0, 0, SIZE[0], SIZE[1], gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)


def _frames(log):
    return [v for name, v in log if name == "glReadPixels"]


def _everything_again(monkeypatch):
    """The path that derives it all at each draw: no small batch kept, every raster
    value set, the quad split, the MVP and the lighting rows made again."""
    monkeypatch.setattr(renderer, "SMALL_KEPT", 0)
    monkeypatch.setattr(renderer.Renderer, "_raster_values", lambda self, state: object())
    monkeypatch.setattr(renderer.Geometry, "splits", property(lambda self: {}, lambda self, v: None), raising=False)
    monkeypatch.setattr(renderer, "_BITS32", lambda *a: object())         # an MVP per draw
    monkeypatch.setattr(lighting.Lighting, "_packed", property(lambda self: {}, lambda self, v: None), raising=False)


def _forget_kept():
    """The harness's renderer without the small batches earlier tests left it."""
    if harness._ctx is not None:
        for _ in range(2):
            harness._ctx.state.renderer.frame_done()


def test_same_pixels_as_deriving_everything(monkeypatch):
    _forget_kept()
    kept = run_fixedgl(repeated_small_batches, SIZE)[1]
    assert len(harness._ctx.state.renderer.small) >= 3, "the small batches were kept"
    with monkeypatch.context() as m:
        _everything_again(m)
        fresh = run_fixedgl(repeated_small_batches, SIZE)[1]
    a, b = _frames(kept), _frames(fresh)
    assert len(a) == 6
    assert a == b
    assert len(set(a)) >= 4             # the views and state changes drew different frames


def test_small_batches_are_drawn_from_kept_buffers(monkeypatch):
    made = []
    init = renderer.Geometry.__init__

    def spy(self, *a, **k):
        made.append(1)
        init(self, *a, **k)
    monkeypatch.setattr(renderer.Geometry, "__init__", spy)
    _forget_kept()
    run_fixedgl(repeated_small_batches, SIZE)
    # the grid and the two quads, and the grid once more: the first frame's carries the
    # default normal, later ones the quads' (0, 1, 0); 3 a frame without the kept ones
    assert len(made) == 4


@pytest.mark.parametrize("frames", range(1, 7))
def test_against_mesa(reference, frames):
    compare(reference, repeated_small_batches, SIZE, frames=frames, read=False)


@pytest.fixture
def ctx():
    c = context.create_headless(16, 16)
    yield c
    c.release()


def _batch(x):
    glBegin(GL_LINES)
    glVertex3f(x, 0.0, 0.0)
    glVertex3f(x + 0.5, 0.5, 0.0)
    glEnd()


def test_kept_small_batches_go_when_a_frame_does_not_draw_them(ctx, monkeypatch):
    monkeypatch.setattr(renderer, "SMALL_KEPT", 3)
    r = ctx.state.renderer
    for x in (0.0, 0.1, 0.2, 0.3):      # one more than kept: the oldest goes
        _batch(x)
        ctx.state.flush()
    assert len(r.small) == 3
    ctx.present()
    assert len(r.small) == 3            # drawn in that frame: kept
    _batch(0.3)
    ctx.present()
    assert len(r.small) == 1            # the others were not drawn in this frame


def test_plain_read_is_the_packed_read(ctx):
    glClear(GL_COLOR_BUFFER_BIT)
    _batch(0.0)
    plain = glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE)
    glPixelStorei(GL_PACK_ROW_LENGTH, 16)       # the same rows through pixels.pack
    packed = glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE)
    glPixelStorei(GL_PACK_ROW_LENGTH, 0)
    assert plain == packed and len(plain) == 16 * 16 * 4
    assert np.frombuffer(plain, np.uint8).reshape(16, 16, 4)[:, :, :3].any()
    part = glReadPixels(3, 5, 7, 2, GL_RGBA, GL_UNSIGNED_BYTE)
    rows = np.frombuffer(plain, np.uint8).reshape(16, 16, 4)[5:7, 3:10]
    assert part == rows.tobytes()


def _light_calls(seed):
    """glLightfv colours and spot directions and glLightModelfv(GL_LIGHT_MODEL_AMBIENT)
    calls, repeating values often: tuples and lists of 1 to 5 floats (NaN, infinities,
    -0.0, values beyond float32), ints and numpy values among them; rotations and scales
    (tiny and huge) of the modelview between them."""
    rng = np.random.default_rng(seed)
    pool = [0.0, -0.0, 1.0, 0.5, 0.1, float("nan"), float("inf"), 1e39, -3.5, 2, np.float32(0.25)]
    calls, last = [], None
    for _ in range(300):
        if last is not None and rng.random() < 0.5:
            calls.append(last)
            continue
        if rng.random() < 0.1:      # the modelview the spot direction is transformed by
            calls.append(("matrix", tuple(float(x) for x in rng.normal(0, 3, 4)) + (float(rng.choice(
                [1.0, 1e-20, 1e20, 3.0])),)))
            continue
        vals = [pool[k] for k in rng.integers(0, len(pool), rng.integers(1, 6))]
        pname = [GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_SPOT_DIRECTION, None][rng.integers(0, 5)]
        last = (pname, tuple(vals) if rng.random() < 0.5 else vals)
        calls.append(last)
    return calls


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_repeated_light_values_as_the_numpy_path(ctx, monkeypatch, seed):
    """_unchanged only ever skips a call that changes nothing: the queried values (light
    1's, or the model's), errors and serial changes are those of the path that converts
    every call with numpy."""
    def run():
        light = ctx.state.light
        out = []
        for pname, vals in _light_calls(seed):
            before = light.serial
            if pname == "matrix":
                glRotatef(*vals[:4])
                glScalef(vals[4], 1.0, 0.5)
                continue
            if pname is None:
                glLightModelfv(GL_LIGHT_MODEL_AMBIENT, vals)
                got = glGetFloatv(GL_LIGHT_MODEL_AMBIENT)
            else:
                glLightfv(GL_LIGHT1, pname, vals)
                got = glGetLightfv(GL_LIGHT1, pname)
            out.append((np.asarray(got, np.float32).tobytes(), glGetError(), light.serial != before))
        return out
    skipped = []
    unchanged = lighting._unchanged
    monkeypatch.setattr(lighting, "_unchanged", lambda *a: skipped.append(unchanged(*a)) or skipped[-1])
    fast = run()
    ctx.reset(16, 16)
    monkeypatch.setattr(lighting, "_unchanged", lambda *a: False)
    assert run() == fast
    assert sum(skipped) > 50          # it did skip repeated calls
