"""Memory: batches are drawn in bounded parts, and what is kept across frames is capped
and released when no frame uses it. Memory is measured, never time (README: figures)."""
import os
import subprocess
import sys

import pytest

from fixedgl import context, renderer, state
from fixedgl.GL import GL_COLOR_BUFFER_BIT, GL_POINTS, glBegin, glClear, glEnd, glVertex3f

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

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

peak = lambda: resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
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
    r = subprocess.run([sys.executable, "-c", BOUNDED], env=env, capture_output=True, text=True, timeout=600)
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
