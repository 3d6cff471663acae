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

ENABLED = False draws every block by itself again, as before.
"""
import numpy as np

from . import batch
from . import fragment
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
    """Whether the batch recorded so far may go on across a change of the current matrix."""
    if not ENABLED or state.matrix_mode == _TEXTURE or state.renderer is None:
        return False
    caps = state.caps
    for c in _BLOCKING:
        if caps[c]:
            return False
    pm = state.polygon_mode
    return pm[0] == _FILL and pm[1] == _FILL and state.selection.mode == sl.RENDER


def _mark(state):
    """Note the matrices current from the next vertex on (after a change)."""
    rec = state.rec
    n = rec.n
    M = rec.M
    entry = (n, state.stacks[_PROJECTION].items[-1], state.stacks[_MODELVIEW].items[-1])
    if M[-1][0] == n:
        M[-1] = entry
    else:
        M.append(entry)


def _first(state):
    rec = state.rec
    if not rec.M:
        rec.M.append((0, state.stacks[_PROJECTION].items[-1], state.stacks[_MODELVIEW].items[-1]))


def set_top(state, t):
    """State._set_top without a flush, where mergeable(state) allows it and a batch is open."""
    _first(state)
    state.stack.items[-1] = t
    _mark(state)


def pop(state):
    """State.pop_matrix's change without a flush."""
    _first(state)
    state.stack.pop()
    _mark(state)


# ---- drawing -------------------------------------------------------------------------------

_BOTTOM = np.array([0, 0, 0, 1], np.float32)


def mvps(p, m):
    """Products p @ m of (k, 4, 4) float32 stacks, each as matrices.mul (and so
    fastmat.mul) computes it: Mesa's matmul4, or matmul34 where both are affine."""
    with np.errstate(all="ignore"):
        r = (p[:, :, 0:1] * m[:, 0:1, :] + p[:, :, 1:2] * m[:, 1:2, :]) + p[:, :, 2:3] * m[:, 2:3, :]
        affine = (p[:, 3] == _BOTTOM).all(1) & (m[:, 3] == _BOTTOM).all(1)
        full = r + p[:, :, 3:4] * m[:, 3:4, :]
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
    from .renderer import clipped_quads, raster_size
    rec = state.rec
    marks = rec.M
    state.light.take_vertex_materials(rec)      # lighting is off: they change nothing drawn
    pos, attrs, runs = rec.take()
    n = len(pos)
    if not n:
        return
    starts = np.array([e[0] for e in marks], np.int64)
    uniq = {}
    which = np.array([uniq.setdefault((id(e[1]), id(e[2])), len(uniq)) for e in marks], np.int64)
    firsts = {}
    for e, w in zip(marks, which.tolist()):
        firsts.setdefault(w, e)
    order = [firsts[w] for w in range(len(uniq))]
    p = np.array([e[1] for e in order], np.float32).reshape(-1, 4, 4)
    m = np.array([e[2] for e in order], np.float32).reshape(-1, 4, 4)
    per = which[np.searchsorted(starts, np.arange(n), side="right") - 1]
    mv = mvps(p, m)[per]                                        # (n, 4, 4), M[row, col]
    segments = batch.assemble(runs)
    front, back = state.polygon_mode
    fragment.check_drawable(state, {cls for cls, _ in segments}, (front, back))
    renderer.apply(state)
    flat = state.shade_model == _FLAT
    cols = np.ascontiguousarray(mv.transpose(0, 2, 1).reshape(n, 16))      # a_mvp0..3: the columns
    data = np.ascontiguousarray(np.hstack([pos, attrs[:, 0:4], cols]), np.float32)
    ctx = renderer.ctx
    vbo = ctx.buffer(data.tobytes())
    clipped = None
    try:
        for cls, groups in segments:
            v13 = flat
            if not flat and any(g[0] == batch.QUADS for g in groups):
                if clipped is None:
                    clipped = outside(pos, mv)
                v13 = clipped_quads(clipped, groups)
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
