"""Line stipple (glLineStipple, GL_LINE_STIPPLE) as llvmpipe draws it.

Mesa's draw module stipples lines on the CPU (draw_pipe_stipple.c): per line, in
window coordinates, length = max(|dx|, |dy|); for i = 0, 1, ... while i < length the
bit ((int(counter) + i) / factor) & 15 of the pattern says whether the i-th pixel
step is drawn; runs of drawn steps are emitted as lines from t = start / length to
i / length (the last to t = 1); then counter += length (a float). The counter is 0 at
each glBegin, and at each line of GL_LINES.

Where the vertex stage is linear in its inputs (no lighting, fog or texgen), lines are
first cut by the view volume as Mesa's clip stage cuts them (smooth._clip_lines; a line
cut away whole takes its counter reset with it), then the sub-lines are made here as
Mesa makes them: their endpoints' window positions and
attributes interpolated in float32 (screen_interp), the position passed as a_win (window
x, y, NDC z, 1/w) and drawn by llvmpipe's line rasterizer as Mesa's are, pixel for pixel.
Otherwise the draw raises: Mesa interpolates the lit (fogged, texgen) outputs linearly
in window space along the line, which a vertex stage run on interpolated inputs does not
give (tried: testing the pattern per fragment on the whole line differs from Mesa by up
to 94 levels in perspective, and by a pixel row where a sub-line's own 1/256 snapping
moves it).
"""
import numpy as np

from . import batch
from .enums import GL
from .errors import Error

f32 = np.float32
LINE_STIPPLE = GL["GL_LINE_STIPPLE"]


def linear(key):
    """Whether the program's vertex stage is linear in its inputs (colours clamped)."""
    return not (key.lighting is not None or (key.fragment is not None and key.fragment.fog)
                or any(any(u.texgen) for u in key.texture or ()))


def check_linear(key):
    """Raise unless the program's vertex stage is linear in its inputs."""
    if not linear(key):
        raise Error("fixedgl does not draw stippled lines (GL_LINE_STIPPLE) with lighting, fog or "
                    "texgen on yet (Mesa interpolates their outputs along the line in window space)")


def sub_lines(x, y, reset, factor, pattern):
    """draw_pipe_stipple's sub-lines: (line index, t0, t1) arrays, float32 t."""
    lines, t0s, t1s = [], [], []
    counter = f32(0)
    for k in range(len(x)):
        if reset[k]:
            counter = f32(0)
        x0, x1, y0, y1 = x[k, 0], x[k, 1], y[k, 0], y[k, 1]
        dx = x0 - x1 if x0 > x1 else x1 - x0
        dy = y0 - y1 if y0 > y1 else y1 - y0
        length = max(dx, dy)
        c = int(counter)
        state, start = False, 0
        steps = int(np.ceil(length)) if length > 0 else 0
        for i in range(steps):
            on = bool(pattern >> (((c + i) // factor) & 15) & 1)
            if on != state:
                if state:
                    if start != i:
                        lines.append(k)
                        t0s.append(f32(start) / length)
                        t1s.append(f32(i) / length)
                else:
                    start = i
                state = on
        if state and start < length:
            lines.append(k)
            t0s.append(f32(start) / length)
            t1s.append(f32(1))
        counter = f32(counter + f32(steps))
    return np.array(lines, np.int64), np.array(t0s, f32), np.array(t1s, f32)


def _lerp(a, b, t):
    """Mesa's screen_interp, keeping the endpoint where t is 0 or 1 as emit_segment does."""
    t = t[:, None]
    with np.errstate(all="ignore"):
        v = a + t * (b - a)
    return np.where(t == 0, a, np.where(t == 1, b, v)).astype(f32)


def segments(renderer, state, geo, groups, idx, mvp):
    """The sub-lines' vertices, 2 per sub-line: (a_win (window x, y, NDC z, 1/w),
    batch attributes interpolated, positions of their lines' first vertices)."""
    from .renderer import clip_coordinates
    from . import smooth
    idx = _check(state, geo, idx, mvp)
    flat = state.shade_model == GL["GL_FLAT"]
    clip_all = np.zeros((len(geo.pos), 4), f32)
    clip_all[idx.reshape(-1)] = clip_coordinates(geo.pos[idx.reshape(-1)], mvp.array)
    c = clip_all[idx]
    with np.errstate(all="ignore"):
        outside = (np.abs(c[..., :3]) > c[..., 3:4]).any(-1)
    pos_all, attrs_all = geo.pos, geo.attrs
    reset = counters(groups)
    if outside.any():       # Mesa's clip stage comes first: the stipple counts the cut lines
        idx, _, pos_all, attrs_all, clip_all, keep = smooth._clip_lines(
            idx, idx[:, -1], c, outside, geo, flat, clip_all)
        reset = reset[keep]
    clip = clip_all[idx.reshape(-1)]
    x, y = smooth.window(clip, renderer.flipped(state.viewport))
    with np.errstate(all="ignore"):
        iw = f32(1) / clip[:, 3]
        z = clip[:, 2] * iw
    win = np.stack([x, y, z, iw], 1).astype(f32).reshape(-1, 2, 4)
    factor, pattern = state.frag.line_stipple
    k, t0, t1 = sub_lines(x.reshape(-1, 2), y.reshape(-1, 2), reset, factor, pattern)
    attrs = attrs_all[idx.reshape(-1)].astype(f32).reshape(-1, 2, attrs_all.shape[1])
    attrs[:, :, 0:4] = np.clip(attrs[:, :, 0:4], 0, 1)     # the vertex stage clamps colours
    wa, wb, aa, ab = win[k, 0], win[k, 1], attrs[k, 0], attrs[k, 1]
    if flat:                                    # Mesa's flatshade stage comes first
        aa = ab
    out_win = np.stack([_lerp(wa, wb, t0), _lerp(wa, wb, t1)], 1).reshape(-1, 4)
    out_attrs = np.stack([_lerp(aa, ab, t0), _lerp(aa, ab, t1)], 1).reshape(-1, aa.shape[1])
    return out_win, out_attrs, np.repeat(pos_all[idx[k, 0]], 2, 0)


def _check(state, geo, idx, mvp):
    from . import fragment
    idx = np.asarray(idx, np.int64).reshape(-1, 2)
    if fragment.enabled_planes(state):
        raise Error("fixedgl does not draw stippled lines (GL_LINE_STIPPLE) with a user clip plane on yet")
    if geo.vm:
        raise Error("fixedgl does not draw stippled lines with glMaterial between glBegin/glEnd")
    if getattr(geo, "from_list", False):
        # Mesa's display lists count the pattern differently (a GL_LINE_STRIP after GL_LINES
        # in one list takes another phase; the cause is not found yet)
        raise Error("fixedgl does not draw stippled lines (GL_LINE_STIPPLE) from display lists yet")
    return idx


def counters(groups):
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
