"""Memory: batches are drawn in bounded parts, and what is kept across frames is capped
and released when no frame uses it. Memory is measured, never time (README: figures)."""
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from fixedgl import batch, context, renderer, state
from fixedgl.GL import GL_COLOR_BUFFER_BIT, GL_POINTS, glBegin, glClear, glEnd, glVertex3f
from tests.harness import compare

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PEAK = '''
def peak():     # VmHWM: this process's own peak (ru_maxrss keeps the parent's across exec)
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) * 1024
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
'''

BOUNDED = """
import resource, sys
from fixedgl import context, state
from fixedgl.GL import *
state.BATCH_LIMIT = 1 << 15
context.create_headless(64, 64)

def frame(n, distinct):
    glClear(GL_COLOR_BUFFER_BIT)
    for i in range(0, n, 1000):
        glBegin(GL_POINTS)
        for k in range(i, i + 1000):
            glVertex3f(k * 1e-7 + distinct, -k * 1e-7, 0.5)   # new floats each vertex
        glEnd()
    glFinish()

{peak}
frame(1 << 16, 0.0)           # two parts: the programs are compiled, the first parts drawn
first = peak()
frame(1 << 20, 0.25)          # sixteen times as many vertices
print(first, peak())
"""


def test_a_frame_of_any_size_is_drawn_in_bounded_parts():
    """1M glVertex3f in glBegin/glEnd blocks need no more memory than 64K do: the batch is
    drawn every BATCH_LIMIT vertices. Kept unbounded, the million would hold at least
    1M x (4 list slots + 2 floats) = 80 MB more."""
    env = dict(os.environ, PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run([sys.executable, "-c", BOUNDED.replace("{peak}", PEAK)], env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    first, last = map(int, r.stdout.split())
    assert last - first < 24 << 20, f"peak RSS grew by {(last - first) >> 20} MB"


@pytest.fixture
def ctx():
    c = context.create_headless(16, 16)
    yield c
    c.release()


def _batch(n, x=0.0):
    glBegin(GL_POINTS)
    for i in range(n):
        glVertex3f(x + i * 1e-4, 0.0, 0.0)
    glEnd()


def test_kept_batch_is_reused_then_released_when_no_frame_uses_it(ctx):
    r = ctx.state.renderer
    for _ in range(3):                       # the same floor each frame: kept and reused
        glClear(GL_COLOR_BUFFER_BIT)
        _batch(300)
        ctx.present()
        assert r.last_batch is not None
    glClear(GL_COLOR_BUFFER_BIT)
    _batch(10)                              # a frame without it
    ctx.present()
    assert r.last_batch is None             # released at the end of the first frame not using it


def test_batches_above_the_cap_are_not_kept(ctx, monkeypatch):
    monkeypatch.setattr(renderer, "REUSE_MAX", 1000)
    r = ctx.state.renderer
    glClear(GL_COLOR_BUFFER_BIT)
    _batch(1001)
    ctx.state.flush()
    assert r.last_batch is None
    _batch(999)
    ctx.state.flush()
    assert r.last_batch is not None
    assert renderer.REUSE_MAX * 128 <= 64 << 20 or renderer.REUSE_MAX == 1000
    assert state.BATCH_LIMIT <= 1 << 18


# ---- one glBegin/glEnd of any size: drawn in parts --------------------------------------

ALL_MODES = [batch.POINTS, batch.LINES, batch.LINE_STRIP, batch.LINE_LOOP, batch.TRIANGLES,
             batch.TRIANGLE_STRIP, batch.TRIANGLE_FAN, batch.QUADS, batch.QUAD_STRIP, batch.POLYGON]


def _elements(mode, starts, counts, ids=None):
    """The elements as tuples of vertex indices (ids: the batch's index of each)."""
    e = batch.element_indices(mode, starts, counts)
    e = e.reshape(len(e), -1)
    return [tuple(t) for t in (e if ids is None else ids[e]).tolist()]


@pytest.mark.parametrize("extra", [0, 1, 5])
@pytest.mark.parametrize("mode", ALL_MODES)
def test_parts_draw_exactly_the_elements_of_the_whole_batch(mode, extra):
    """A run cut into parts gives the same elements, in the same order, with the same
    provoking vertex, as the whole run: each vertex's x is its index in the batch."""
    n = 5 * batch.PIECE + extra
    rec = batch.Recorder((1.0,) * 4 + (0.0, 0.0, 1.0) + (0.0, 0.0, 0.0, 1.0))
    pos = np.zeros((n + 10, 4), np.float32)
    pos[:, 0] = np.arange(n + 10)
    rec.add_vertices(pos)
    rec.runs = [[batch.POINTS, 0, 10]]
    count = batch.add_run(rec.runs, mode, 10, n, join=False)
    rec.n = 10 + count
    whole = [t for m, s, c in rec.runs for t in _elements(m, [s], [c])]
    limit = 2 * batch.PIECE
    parts = list(rec.parts(limit=limit))
    assert len(parts) >= 3
    got = []
    for p, _, _, runs in parts:
        assert len(p) <= limit
        for m, s, c in runs:
            assert m == mode or m == batch.LINE_STRIP and mode == batch.LINE_LOOP or m == batch.POINTS
            if m == batch.QUADS and s + c > 10:         # cut at Mesa's clip pieces
                assert (int(p[s, 0]) - 10) % renderer.CLIP_SEGMENT == 0
            got += _elements(m, [s], [c], p[:, 0].astype(np.int64))
    assert got == whole


def test_parts_keep_runs_of_the_modes_asked_whole():
    rec = batch.Recorder((1.0,) * 4 + (0.0, 0.0, 1.0) + (0.0, 0.0, 0.0, 1.0))
    n = 3 * batch.PIECE
    rec.add_vertices(np.ones((n, 4), np.float32))
    rec.runs, rec.n = [[batch.POLYGON, 0, n]], n
    assert [len(p) for p, *_ in rec.parts({batch.POLYGON}, limit=2 * batch.PIECE)] == [n]


def big_strips_scene(gl, stipple=False):
    """Strips, a fan, a loop and quads of some 40000 vertices each, smooth-coloured."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    if stipple:
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x0F0F)
    n = 40000
    for mode, r0, r1 in ((gl.GL_TRIANGLE_STRIP, 0.55, 0.65), (gl.GL_QUAD_STRIP, 0.7, 0.8),
                         (gl.GL_TRIANGLE_FAN, None, 0.2), (gl.GL_LINE_LOOP, None, 0.9),
                         (gl.GL_POLYGON, None, 0.45)):
        gl.glBegin(mode)
        if r0 is None and mode == gl.GL_TRIANGLE_FAN:
            gl.glColor3f(1, 1, 1)
            gl.glVertex2f(0.0, 0.0)
        for i in range(n):
            a = 6.283185307179586 * i / (n - 2)
            r = r1 if r0 is None or i % 2 else r0
            gl.glColor3f(0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(3 * a), (i % 7) / 7)
            gl.glVertex2f(r * math.cos(a), r * math.sin(a))
        gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for i in range(n // 4):
        x, y = -0.95 + (i % 100) * 0.019, -0.95 + (i // 100) * 0.0001
        gl.glColor3f((i % 5) / 5, 0.3, 0.7)
        for dx, dy in ((0, 0), (0.015, 0), (0.015, 0.04), (0, 0.04)):
            gl.glVertex2f(x + dx, y + dy)
    gl.glEnd()


def _in_parts(monkeypatch):
    """Batches above 1000 vertices drawn in parts of 2 x PIECE; returns the list of calls."""
    monkeypatch.setattr(renderer, "REUSE_MAX", 1000)
    monkeypatch.setattr(batch, "PART", 2 * batch.PIECE)
    calls = []
    real = batch.Recorder.parts
    monkeypatch.setattr(batch.Recorder, "parts", lambda *a, **k: calls.append(1) or real(*a, **k))
    return calls


def test_batches_drawn_in_parts_draw_as_mesa(reference, monkeypatch):
    calls = _in_parts(monkeypatch)
    compare(reference, big_strips_scene)
    assert calls


def test_stippled_strips_are_not_cut(monkeypatch):
    """A stippled line strip's pattern runs on over the whole strip: it stays in one part.
    (Compared with the whole batch drawn at once: Mesa's own 40000-vertex stippled loop
    differs from both in 0.6% of pixels, beyond this test's concern.)"""
    from tests.harness import run_fixedgl
    whole, _ = run_fixedgl(lambda gl: big_strips_scene(gl, stipple=True))
    calls = _in_parts(monkeypatch)
    parts, _ = run_fixedgl(lambda gl: big_strips_scene(gl, stipple=True))
    assert calls and np.array_equal(parts, whole)


PART_PEAK = """
import resource, sys
from fixedgl import context
from fixedgl.GL import *
context.create_headless(64, 64)

def frame(n, mode, colours):
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(mode)
    for k in range(n):
        if colours and not k & 3:
            glColor3f(0.25 * (k & 4), 0.5, 1.0)      # a colour entry each 4 vertices
        glVertex3f(k * 1e-7, -k * 1e-7, 0.5)
    glEnd()
    glFinish()

{peak}
frame(1 << 16, GL_{mode}, {colours})
first = peak()
frame({n}, GL_{mode}, {colours})
print(first, peak())
"""


@pytest.mark.parametrize("mode, colours, n, bound", [("POINTS", False, 1 << 21, 160), ("TRIANGLE_STRIP", False, 1 << 21, 160),
                                                     ("QUADS", True, 1 << 22, 208)])
def test_one_block_of_millions_of_vertices_stays_bounded(mode, colours, n, bound):
    """2M glVertex3f in one glBegin/glEnd are recorded in 16 bytes each (float32) and
    drawn in parts: the peak grows by the 32 MB they take and a part's buffers, not by
    the 2M x 130 bytes of Python floats (or the whole batch's packed arrays). With a
    colour each quad (4M vertices, 1M colours), the colours are packed as they come
    (Recorder.compact): 40 bytes each, where tuples would take 108 (some 295 MB in all)."""
    env = dict(os.environ, PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    code = PART_PEAK.replace("{peak}", PEAK).replace("{mode}", mode).replace("{colours}", str(colours)).replace("{n}", str(n))
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    first, last = map(int, r.stdout.split())
    assert last - first < bound << 20, f"peak RSS grew by {(last - first) >> 20} MB"

def many_colours_scene(gl):
    """A lit strip with its own colour (colour material) and normal at each vertex, and
    points with a colour each (glColor4ub: State.set_color)."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(400):
        x = -0.9 + 1.8 * (i // 2) / 199
        gl.glColor3f((i % 7) / 7, (i % 5) / 5, (i % 3) / 3)
        gl.glNormal3f(math.sin(i * 0.1), 0.3, math.cos(i * 0.1))
        gl.glVertex2f(x, -0.2 + 0.5 * (i % 2))
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glPointSize(2)
    gl.glBegin(gl.GL_POINTS)
    for i in range(300):
        gl.glColor4ub(i % 256, (7 * i) % 256, 200, 255)
        gl.glVertex2f(-0.9 + 1.8 * i / 300, -0.7)
    gl.glEnd()


def test_compacted_colours_and_normals_draw_as_mesa(reference, monkeypatch):
    """Colours and normals packed by Recorder.compact (every 50 entries here) draw as the
    tuples they were."""
    from fixedgl import GL
    monkeypatch.setattr(GL, "_STREAM_MAX", 50)
    monkeypatch.setattr(state, "STREAM_MAX", 50)
    calls = []
    real = batch.Recorder.compact
    monkeypatch.setattr(batch.Recorder, "compact", lambda self: calls.append(1) or real(self))
    compare(reference, many_colours_scene)
    assert len(calls) >= 14


def test_block_lookup_is_the_lookup_of_the_joined_stream():
    """Recorder.pack finds a part's colours in the blocks compact() made as in the whole
    stream, also for a part's carried vertices from before it."""
    rng = np.random.default_rng(5)
    for _ in range(50):
        firsts = np.sort(rng.integers(0, 5000, int(rng.integers(2, 400))))
        firsts[0] = 0
        rows = np.column_stack([firsts, rng.random((len(firsts), 4))])
        cuts = np.sort(rng.choice(np.arange(1, len(rows)), int(rng.integers(1, min(6, len(rows)))), replace=False))
        blocks = np.split(rows, cuts)
        lo = int(rng.integers(0, 5000))
        at = np.concatenate([[0, max(lo - 1, 0)], np.arange(lo, min(lo + int(rng.integers(1, 900)), 5200))])
        got = np.broadcast_to(batch._lookup_blocks(blocks, at), (len(at), 4))     # one row: broadcast
        assert np.array_equal(got, batch._lookup(rows, at))
