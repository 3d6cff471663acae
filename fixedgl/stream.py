"""Small batches under their own transform, drawn as one.

Course code draws many small glBegin/glEnd blocks, each under its own glTranslatef
(glPushMatrix; glTranslatef; glBegin ... glEnd; glPopMatrix). A matrix change used to
draw the batch recorded so far: one draw, fresh GPU buffers and a vertex array per
block. Here, while nothing in the state reads the modelview except the position
transform (no lighting, texturing, fog, alpha test or clip planes; filled polygons;
GL_RENDER mode), a change to the modelview or projection does not flush: the recorder
notes the two matrices and the vertex they start at (Recorder.M), and the whole batch
is drawn once with each vertex carrying its own projection x modelview as an attribute.

Bits: ff.vert sums the same float32 products in the same order whether the matrix
columns come from the uniform u_mvp or from the per-vertex attributes a_mvp0..3
(programs.generate swaps only where they come from); each block's MVP is multiplied
as fastmat.mul (Mesa's matmul4 / matmul34) does, vectorized (mvps); each block stays a
primitive of its own for Mesa's quad split at clipping (runs do not merge across a
mark). tests/test_stream.py compares these draws with Mesa's and with separate draws.

ENABLED = False (or the option "batching" off: fixedgl.hint(batching=False)) draws every
block by itself again, as before.
"""
from itertools import chain
import struct

import numpy as np

from . import batch
from . import fragment
from . import options
from . import select as sl
from .enums import GL
from .programs import POINT_MARGIN, make_key

ENABLED = True

_PROJECTION, _MODELVIEW, _TEXTURE = GL["GL_PROJECTION"], GL["GL_MODELVIEW"], GL["GL_TEXTURE"]
_FILL, _FLAT = GL["GL_FILL"], GL["GL_FLAT"]
# state under which the modelview reaches more than gl_Position (or the draw leaves the GPU)
# (smooth and stippled lines and points are built on the CPU in window space: smooth.py, stipple.py)
_BLOCKING = tuple(GL[n] for n in ("GL_LIGHTING", "GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_ALPHA_TEST", "GL_FOG",
                                  "GL_LINE_SMOOTH", "GL_POINT_SMOOTH", "GL_LINE_STIPPLE")) + \
    tuple(fragment.CLIP_PLANE0 + i for i in range(fragment.NPLANES))


def mergeable(state):
    """Whether the batch recorded so far may go on across a change of the current matrix;
    kept while state.version (bumped by each enable, polygon mode and render mode change)
    and the switches stay the same."""
    if state.matrix_mode == _TEXTURE:
        return False
    kept = state.merge_kept
    if kept is not None and kept[0] == state.version and kept[1] == ENABLED and \
            kept[2] == options.current["batching"] and kept[3] == (state.renderer is None):
        return kept[4]
    sig = (state.version, ENABLED, options.current["batching"], state.renderer is None)
    ok = ENABLED and options.current["batching"] and sig[3] is False and \
        not any(state.caps[c] for c in _BLOCKING)
    pm = state.polygon_mode
    ok = bool(ok and pm[0] == _FILL and pm[1] == _FILL and state.selection.mode == sl.RENDER)
    state.merge_kept = sig + (ok,)
    return ok


def _mark(state):
    """Note the matrices current from the next vertex on (after a change)."""
    rec = state.rec
    n = rec.n
    M = rec.M
    stacks = state.stacks
    entry = (n, stacks[_PROJECTION].items[-1], stacks[_MODELVIEW].items[-1])
    if M[-1][0] == n:
        M[-1] = entry
    else:
        M.append(entry)


def set_top(state, t):
    """State._set_top without a flush, where mergeable(state) allows it and a batch is open."""
    if not state.rec.M:
        _first(state)
    state.stack.items[-1] = t
    _mark(state)


def pop(state):
    """State.pop_matrix's change without a flush."""
    if not state.rec.M:
        _first(state)
    state.stack.pop()
    _mark(state)


def _first(state):
    state.rec.M.append((0, state.stacks[_PROJECTION].items[-1], state.stacks[_MODELVIEW].items[-1]))


# ---- drawing -------------------------------------------------------------------------------

_BOTTOM = np.array([0, 0, 0, 1], np.float32)


def float32_rows(rows, n):
    """Tuples of n numbers as a (k, n) float32 array (a view of one row when all are the
    same tuple). Raises struct.error or OverflowError for what struct cannot pack."""
    k, first = len(rows), rows[0]
    if all(r is first for r in rows):
        return np.broadcast_to(np.array(first, np.float32), (k, n))
    return np.frombuffer(struct.pack(f"{n * k}f", *chain.from_iterable(rows)), np.float32).reshape(k, n)


def mvps(p, m):
    """Products p @ m of (k, 4, 4) float32 stacks, each as matrices.mul (and so
    fastmat.mul) computes it: Mesa's matmul4, or matmul34 where both are affine."""
    with np.errstate(all="ignore"):
        r = (p[:, :, 0:1] * m[:, 0:1, :] + p[:, :, 1:2] * m[:, 1:2, :]) + p[:, :, 2:3] * m[:, 2:3, :]
        affine = (p[:, 3] == _BOTTOM).all(1) & (m[:, 3] == _BOTTOM).all(1)
        full = r + p[:, :, 3:4] * m[:, 3:4, :]
        if not affine.any():        # (a perspective projection: all of them)
            return full
        part = r.copy()
        part[:, :3, 3] += p[:, :3, 3]
        part[:, 3] = _BOTTOM
    return np.where(affine[:, None, None], part, full)


def outside(pos, mv):
    """renderer.outside_clip_volume with a matrix per vertex (mv: (n, 4, 4))."""
    x, y, z, w = pos[:, 0], pos[:, 1], pos[:, 2], pos[:, 3]
    with np.errstate(all="ignore"):
        cw = x * mv[:, 3, 0] + y * mv[:, 3, 1] + z * mv[:, 3, 2] + w * mv[:, 3, 3]
        out = np.zeros(len(pos), bool)
        for r in range(3):
            out |= np.abs(x * mv[:, r, 0] + y * mv[:, r, 1] + z * mv[:, r, 2] + w * mv[:, r, 3]) > cw
    return out


_MODES = {0: GL["GL_POINTS"], 1: GL["GL_LINES"], 2: GL["GL_TRIANGLES"]}


def draw(renderer, state):
    """Draw the recorded batch, whose Recorder.M names each block's matrices."""
    from .renderer import quad_split, raster_size
    rec = state.rec
    marks = rec.M
    state.light.take_vertex_materials(rec)      # lighting is off: they change nothing drawn
    pos, attrs, runs = rec.take()
    breaks = rec.taken_breaks
    n = len(pos)
    if not n:
        return
    starts = np.fromiter((e[0] for e in marks), np.int64, len(marks))
    p = float32_rows([e[1] for e in marks], 16).reshape(-1, 4, 4)     # one a mark
    m = float32_rows([e[2] for e in marks], 16).reshape(-1, 4, 4)
    per = np.searchsorted(starts, np.arange(n), side="right") - 1
    mk = mvps(p, m)                                             # (marks, 4, 4), M[row, col]
    segments = batch.assemble(runs)
    front, back = state.polygon_mode
    fragment.check_drawable(state, {cls for cls, _ in segments}, (front, back))
    renderer.apply(state)
    flat = state.shade_model == _FLAT
    data = np.empty((n, 24), np.float32)
    data[:, 0:4] = pos
    data[:, 4:8] = attrs[:, 0:4]
    data[:, 8:24] = mk.transpose(0, 2, 1).reshape(-1, 16)[per]     # a_mvp0..3: the columns
    ctx = renderer.ctx
    vbo = ctx.buffer(data)
    clipped = None
    try:
        for cls, groups in segments:
            v13 = flat
            if any(g[0] in (batch.QUADS, batch.QUAD_STRIP) for g in groups):
                if clipped is None:
                    clipped = outside(pos, mk[per])
                v13 = quad_split(flat, groups, clipped, breaks)
            idx = batch.indices(groups, v13)
            if not len(idx):
                continue
            points = cls == 0
            key = make_key(state, False, points)._replace(vertex_mvp=True)
            prog = renderer.programs.get(key)
            if points:
                x, y, w, h = state.viewport
                prog["u_viewport"].value = (float(x), float(y), float(w), float(h))
                prog["u_point_size"].value = raster_size(state.point_size)
            state.light.uniforms(prog)
            names = [nm for nm in ("a_pos", "a_color", "a_mvp0", "a_mvp1", "a_mvp2", "a_mvp3") if nm in prog]
            fmt = " ".join("4f" if nm in names else "16x" for nm in
                           ("a_pos", "a_color", "a_mvp0", "a_mvp1", "a_mvp2", "a_mvp3"))
            ibo = ctx.buffer(np.ascontiguousarray(idx, np.uint32).tobytes())
            vao = ctx.vertex_array(prog, [(vbo, fmt, *names)], index_buffer=ibo, index_element_size=4)
            try:
                mg = POINT_MARGIN
                x, y, w, h = state.viewport
                if renderer.tiles is not None:
                    renderer.in_tiles(lambda _: vao.render(_MODES[cls]),
                                      renderer.flipped((x - mg, y - mg, w + 2 * mg, h + 2 * mg)) if points else None)
                elif points:
                    renderer.gl.Viewport(*renderer.flipped((x - mg, y - mg, w + 2 * mg, h + 2 * mg)))
                    vao.render(_MODES[cls])
                    renderer.gl.Viewport(*renderer.flipped(state.viewport))
                else:
                    vao.render(_MODES[cls])
                renderer.draws += 1
            finally:
                vao.release()
                ibo.release()
    finally:
        vbo.release()
