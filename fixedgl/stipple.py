"""Line stipple (glLineStipple, GL_LINE_STIPPLE) as llvmpipe draws it.

Mesa's draw module stipples lines on the CPU (draw_pipe_stipple.c): per line, in
window coordinates, length = max(|dx|, |dy|); for i = 0, 1, ... while i < length the
bit ((int(counter) + i) / factor) & 15 of the pattern says whether the i-th pixel
step is drawn; runs of drawn steps are emitted as lines from t = start / length to
i / length (the last to t = 1); then counter += length (a float). The counter is 0 at
each glBegin, and at each line of GL_LINES.

Here the whole line is drawn and the fragment stage discards what the sub-lines would
not cover: a pixel belongs to the step whose sub-line exits its diamond, the one
ending past the pixel's exit edge along the major axis. The per-line numbers (window
start on the major axis with the direction, int(counter), length) are flat attributes
of copies of the line's two vertices (a_stipple), computed here in float32 as Mesa.
"""
import numpy as np

from . import batch
from .enums import GL
from .errors import Error

f32 = np.float32
LINE_STIPPLE = GL["GL_LINE_STIPPLE"]


def counters(groups, nlines_check=None):
    """Per line of a segment's groups (in batch.indices' order): whether the stipple
    counter restarts at it."""
    out = []
    for mode, starts, counts in groups:
        e = batch.element_indices(mode, starts, counts)
        n = len(e)
        reset = np.zeros(n, bool)
        if mode in (batch.LINES, batch.LINES_ADJ):
            reset[:] = True
        else:
            c = np.asarray(counts, np.int64)
            per = c - 1 if mode in (batch.LINE_STRIP, batch.LINE_LOOP) else c - 3
            if mode == batch.LINE_LOOP:
                per = per + 1
            first = np.concatenate([[0], np.cumsum(per)[:-1]])
            reset[first[per > 0]] = True
        out.append(reset)
    return np.concatenate(out) if out else np.zeros(0, bool)


def line_data(x, y, reset):
    """Per line (x, y: (n, 2) window coordinates, float32): (start on the major axis,
    start on the minor axis, slope minor / major, direction: +-1 along x, +-2 along y),
    and (int(counter) at its start, length)."""
    n = len(x)
    out = np.zeros((n, 4), f32)
    out2 = np.zeros((n, 2), f32)
    counter = f32(0)
    for k in range(n):
        if reset[k]:
            counter = f32(0)
        x0, x1, y0, y1 = x[k, 0], x[k, 1], y[k, 0], y[k, 1]
        dx = x0 - x1 if x0 > x1 else x1 - x0
        dy = y0 - y1 if y0 > y1 else y1 - y0
        length = max(dx, dy)
        with np.errstate(all="ignore"):
            if dx >= dy:
                out[k] = x0, y0, (y1 - y0) / (x1 - x0) if x1 != x0 else 0.0, (1.0 if x1 >= x0 else -1.0)
            else:
                out[k] = y0, x0, (x1 - x0) / (y1 - y0), (2.0 if y1 >= y0 else -2.0)
        out2[k] = int(counter), length
        # Mesa 22's stage advances the counter by its whole steps (i < length: ceil)
        counter = f32(counter + np.ceil(length))
    return out, out2


def expand(renderer, state, geo, groups, idx, mvp):
    """(vertex indices into geo, 2 per line; the per-vertex a_stipple, a_stipple2 values)."""
    from .renderer import clip_coordinates, outside_clip_volume
    from . import fragment, smooth
    idx = np.asarray(idx, np.int64).reshape(-1, 2)
    pos = geo.pos[idx.reshape(-1)]
    if outside_clip_volume(pos, mvp.array).any() or fragment.enabled_planes(state):
        raise Error("fixedgl does not draw stippled lines (GL_LINE_STIPPLE) that Mesa clips "
                    "(a vertex outside the view volume or a user clip plane on)")
    if geo.vm:
        raise Error("fixedgl does not draw stippled lines with glMaterial between glBegin/glEnd")
    x, y = smooth.window(clip_coordinates(pos, mvp.array), renderer.flipped(state.viewport))
    data, data2 = line_data(x.reshape(-1, 2), y.reshape(-1, 2), counters(groups))
    return idx.reshape(-1), np.repeat(data, 2, 0), np.repeat(data2, 2, 0)
