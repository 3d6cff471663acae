"""The accelerator's small-batch entry points (_accel.c: glBegin, glEnd, glColor3f, a
matrix change inside a batch) leave the recorder exactly as the Python forms do: every
attribute of batch.Recorder (the vertex format's bookkeeping, breaks, runs, matrices per
block, the _Fresh values, with their types), the stacks and the errors, after every call
of random call sequences, and the same images; and they take their fast path where the
call is plain."""
import random

import numpy as np
import pytest

import fixedgl
from fixedgl import GL, GLU, GLUT, bench, context
from tests.test_accel import finish, outcome

accel = pytest.importorskip("fixedgl._accel", reason="built without the accelerator (no C compiler)")
pytestmark = pytest.mark.skipif(GL._accel is None, reason="FIXEDGL_ACCEL=0: the Python forms only")

_MODES = [GL.GL_QUADS, GL.GL_QUADS, GL.GL_TRIANGLES, GL.GL_TRIANGLE_STRIP, GL.GL_TRIANGLE_FAN, GL.GL_POLYGON,
          GL.GL_LINES, GL.GL_LINE_STRIP, GL.GL_LINE_LOOP, GL.GL_POINTS, GL.GL_QUAD_STRIP, GL.GL_LINES_ADJACENCY,
          GL.GL_TRIANGLES_ADJACENCY, GL.GL_TRIANGLE_STRIP_ADJACENCY, GL.GL_PATCHES, 0x77, True]
_COLOURS = [(0.5, 0.5, 0.8), (0.2, 0.5, 0.8), (1.0, 1.0, 1.0), (1, 0.0, 0.0), (np.float32(0.5), 0.5, 0.8),
            (float("nan"), 0.0, 1.0), (-0.0, 0.0, 0.0)]


def _step(r, calm):
    """One call (name, args); calm: no matrix, enable, list or option calls (blocks that
    Mesa's format bookkeeping carries from one to the next; _run then reads the error
    after each call, so that none stays pending)."""
    k = r.randrange(30)
    if calm and 20 <= k <= 28:
        k = r.choice([0, 4, 8, 13, 14, 18, 19])
    if k < 4:
        return "glBegin", [r.choice(_MODES)]
    if k < 8:
        return "glEnd", []
    if k < 13:
        return r.choice(["glVertex3f", "glVertex3f", "glVertex2f"]), [r.uniform(-1.5, 1.5), r.uniform(-1.5, 1.5), 0.0][
            :2 if r.random() < 0.2 else 3]
    if k == 13:         # several vertices (more than 8 held where an attribute joins the format)
        return "vertices", [[r.uniform(-1.5, 1.5), r.uniform(-1.5, 1.5), 0.0] for _ in range(r.randrange(2, 13))]
    if k < 18:
        return "glColor3f", list(r.choice(_COLOURS) if r.random() < 0.7 else (r.random(), r.random(), r.random()))
    if k == 18:
        return r.choice([("glColor4f", [0.5, 0.5, 0.8, 1.0]), ("glColor3d", [0.5, 0.5, 0.8]),
                         ("glColor3ub", [10, 20, 30])])
    if k == 19:
        return r.choice([("glNormal3f", [0.0, 0.0, 1.0]), ("glNormal3f", [0.0, 1.0, 0.0]),
                         ("glTexCoord2f", [0.5, 0.5]), ("glTexCoord3f", [0.5, 0.5, 0.5]), ("glEdgeFlag", [False]),
                         ("glEdgeFlag", [True])])
    if k < 22:
        return r.choice(["glPushMatrix", "glPopMatrix"]), []
    if k < 25:
        return r.choice([("glTranslatef", [r.uniform(-0.3, 0.3), r.uniform(-0.3, 0.3), 0.0]),
                         ("glRotatef", [r.uniform(-40, 40), 0.0, 0.0, 1.0]), ("glScalef", [1.1, 0.9, 1.0]),
                         ("glLoadIdentity", []), ("glTranslatef", [np.float32(0.1), 0.0, 0.0])])
    if k == 25:
        return "glMatrixMode", [r.choice([GL.GL_MODELVIEW, GL.GL_MODELVIEW, GL.GL_PROJECTION, GL.GL_TEXTURE])]
    if k == 26:
        return r.choice([("glEnable", [GL.GL_LIGHTING]), ("glDisable", [GL.GL_LIGHTING]),
                         ("glShadeModel", [GL.GL_FLAT]), ("glShadeModel", [GL.GL_SMOOTH])])
    if k == 27:
        return r.choice([("glFlush", []), ("glNewList", [1, GL.GL_COMPILE]), ("glEndList", []),
                         ("glCallList", [1])])
    if k == 28:
        return "hint", [r.choice([True, True, False])]
    return "glGetError", []


def _value(v):
    if isinstance(v, (tuple, list)):
        return type(v).__name__, tuple(_value(x) for x in v)
    if isinstance(v, np.ndarray):
        return "ndarray", v.tobytes()
    return type(v).__name__, repr(v)


_RECORDER = ("V", "C", "N", "T", "E", "attrs", "marks", "runs", "n", "mode", "start", "problem", "M", "packed",
             "compacted", "fmt", "fmt_from", "at_end", "at_begin", "wide", "big", "breaks", "prev", "dropping",
             "taken_breaks")


def _snapshot():
    s = GL._s
    rec = s.rec
    out = [(name, _value(bytes(rec.V) if name == "V" else getattr(rec, name, None))) for name in _RECORDER]
    stacks = [_value(s.stacks[m].items) for m in (GL.GL_MODELVIEW, GL.GL_PROJECTION, GL.GL_TEXTURE)]
    return out, stacks, s.unchecked, s.matrix_mode, s.error


def _run(seed, n, on, calm=False):
    old = fixedgl.hint(accel=on)
    checking, fixedgl.ERROR_CHECKING = fixedgl.ERROR_CHECKING, seed % 2 == 0
    ctx = context.create_headless(40, 40)
    try:
        GL.glEnable(GL.GL_DEPTH_TEST)
        r = random.Random(seed)
        out = []
        for _ in range(n):
            name, args = _step(r, calm)
            if calm and name.startswith(("glVertex", "vertices")) and GL._s.rec.mode is None:
                name, args = "glBegin", [r.choice(_MODES[:11])]     # (mostly) no vertex outside a block
            if name == "hint":
                what = outcome(lambda on: fixedgl.hint(batching=on), *args)
            elif name == "vertices":
                what = outcome(lambda *vs: [GL.glVertex3f(*v) for v in vs], *args)
            else:
                what = outcome(getattr(GL, name), *args)
            out.append((name, what, _snapshot(), calm and GL.glGetError()))
        return out, finish(40)
    finally:
        ctx.release()
        fixedgl.ERROR_CHECKING = checking
        fixedgl.hint(accel=old["accel"], batching=True)


@pytest.mark.parametrize("seed", range(20))
def test_recorder_matches_python(seed):
    calm = seed >= 10
    fast, fast_image = _run(seed, 400, True, calm)
    slow, slow_image = _run(seed, 400, False, calm)
    assert len(fast) == len(slow) == 400
    for i, (a, b) in enumerate(zip(fast, slow)):
        assert a == b, (i, a[:2], b[:2])
    assert fast_image == slow_image
    assert sum(what is None and name in ("glBegin", "glEnd") for name, what, *_ in fast) > 40


def _blocks(gl, per_block):
    """Small batches of every kind the fast paths take: colours given between blocks and
    inside them (the same value again after a matrix change), blocks under their own
    matrices and not, independent modes that join and connected ones that do not."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    modes = [gl.GL_QUADS, gl.GL_TRIANGLE_FAN, gl.GL_TRIANGLE_STRIP, gl.GL_POLYGON, gl.GL_QUADS, gl.GL_TRIANGLES]
    for k in range(60):
        x, y = -0.95 + 0.3 * (k % 7), -0.95 + 0.3 * (k // 7)
        own = k % 3 != 2
        if own:
            gl.glPushMatrix()
            gl.glTranslatef(x, y, 0.0)
            x = y = 0.0
        if k % 4 == 0:
            gl.glColor3f(0.2 + 0.1 * (k % 5), 0.5, 0.8)
        mode = modes[k % len(modes)]
        gl.glBegin(mode)
        n = 3 if mode == gl.GL_TRIANGLES else 4
        for j, (dx, dy) in enumerate(((0, 0), (0.2, 0), (0.2, 0.2), (0, 0.2))[:n]):
            if per_block and j == 2 and k % 5 == 1:
                gl.glColor3f(0.9, 0.1 * (k % 3), 0.3)
            gl.glVertex3f(x + dx, y + dy, 0.0)
        gl.glEnd()
        if own:
            gl.glPopMatrix()


@pytest.mark.parametrize("scene", ["stripfan", "smallbatches", "blocks", "blocks_inside"])
def test_images_match_python(scene):
    gl = bench._namespace(GL, GLU, GLUT)
    fn = {"blocks": lambda gl, f: _blocks(gl, False), "blocks_inside": lambda gl, f: _blocks(gl, True)}.get(
        scene) or bench.SCENES[scene][0]
    images = []
    for on in (True, False):
        old = fixedgl.hint(accel=on)
        ctx = context.create_headless(96, 96)
        try:
            fn(gl, 2)
            images.append(GL.glReadPixels(0, 0, 96, 96, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE))
        finally:
            ctx.release()
            fixedgl.hint(**old)
    assert images[0] == images[1]
    rgb = np.frombuffer(images[0], np.uint8).reshape(-1, 4)[:, :3]
    assert (rgb != 0).any(1).sum() > 400       # something was drawn


def test_fast_paths_are_taken():
    """The comparisons above would pass if every call fell back: a small batch under its
    own glTranslatef (glPushMatrix ... glPopMatrix), the colour given between blocks,
    takes the C forms throughout; a vertex outside glBegin, an incomplete element, a
    colour given inside a block and a non-float colour take the Python forms."""
    calls = []
    ctx = context.create_headless(16, 16)
    try:
        fast = {name: accel.entry(name, (lambda name: lambda *a: calls.append(name))(name))
                for name in ("glBegin", "glEnd", "glColor3f")}
        GL.glBegin(GL.GL_QUADS)
        for v in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)):
            GL.glVertex2f(*v)
        GL.glEnd()
        before = accel.hits()
        for k in range(5):
            GL.glPushMatrix()
            GL.glTranslatef(0.1 * k, 0.0, 0.0)
            fast["glColor3f"](0.1 * k, 0.5, 0.5)
            fast["glBegin"](GL.GL_TRIANGLE_FAN if k & 1 else GL.GL_QUADS)
            for v in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)):
                GL.glVertex2f(*v)
            fast["glEnd"]()
            GL.glPopMatrix()
        assert calls == [] and accel.hits() - before == 5 * 5     # push, translate, begin, end, pop
        rec = GL._s.rec
        assert len(rec.runs) == 6 and len(rec.M) == 7 and rec.n == 24
        GL.glVertex2f(0.0, 0.0)             # outside glBegin: glBegin's Python form drops it
        fast["glBegin"](GL.GL_TRIANGLES)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex2f(0.0, 0.0)
        fast["glEnd"]()                     # one vertex: not a triangle
        GL.glEnd()
        GL.glBegin(GL.GL_TRIANGLES)
        fast["glColor3f"](1, 0.0, 0.0)      # an int
        GL.glColor3f(1.0, 0.0, 0.0)
        for v in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0)):
            GL.glVertex2f(*v)
        fast["glEnd"]()                     # a colour given inside the block
        GL.glEnd()
        assert calls == ["glBegin", "glEnd", "glColor3f", "glEnd"]
    finally:
        ctx.release()
