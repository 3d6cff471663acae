"""Smooth lines and points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) as llvmpipe draws them.

llvmpipe has no antialiased rasterization of its own: Mesa's draw module turns each
smooth line into a quad (draw_pipe_aaline.c) and each smooth point into a square
(draw_pipe_aapoint.c), in window coordinates, with an extra varying the fragment
shader turns into a coverage factor that multiplies the fragment's alpha (only the
alpha: with GL_BLEND off, the quad's whole area is written in the colour).

Here the quads are built on the CPU: each endpoint (point) is copied to the quad's
corners with all its attributes, so the vertex stage computes the same colours, and
two per-corner attributes carry Mesa's numbers in float32: the corner's window
position (a_aa_off: the vertex's window position, as Mesa's viewport transform gives
it, plus Mesa's offset; ff.vert takes it back to clip space with the vertex's w) and
the coverage varying (a_aa). Points outside the view volume are dropped whole and
lines cut as Mesa's clip stage does it first (_clip_lines). Lines: half width hw = 1 for widths up to 1, else
width / 2 + 0.5; the quad runs 0.5 px beyond each end; coverage is
sat(hw - |s|) * min(sat(hl - |t|), 2 hl - 1) with hl = length / 2 + 0.5. Points: radius 1 up to
size 2, else size / 2; fragments with (s^2 + t^2) > 1 are discarded; coverage
(1 - d) / (1 - k) where k >= d, else 1 (the comparison as Mesa's NIR lowering has it),
with k = (1 - 1/radius)^2.
The quads are drawn without culling, polygon offset or stipple, as Mesa binds a
fresh rasterizer state for them (draw_get_rasterizer_no_cull).
"""
import numpy as np

from .enums import GL
from .errors import Error

f32 = np.float32
LINE_SMOOTH, POINT_SMOOTH = GL["GL_LINE_SMOOTH"], GL["GL_POINT_SMOOTH"]
LINES, POINTS = 1, 2            # the FragmentKey.smooth term


def kind(state, cls):
    """The smooth term for a drawing class (0 points, 1 lines), 0 when not smooth."""
    if cls == 1 and state.caps[LINE_SMOOTH]:
        return LINES
    if cls == 0 and state.caps[POINT_SMOOTH]:
        return POINTS
    return 0


def window(clip, viewport):
    """Window x, y (y down, the framebuffer's stored order) as llvmpipe's viewport
    transform computes them; viewport as stored (flipped)."""
    vx, vy, vw, vh = (f32(v) for v in viewport)
    hw, hh = vw / f32(2), vh / f32(2)
    with np.errstate(all="ignore"):
        inv = f32(1) / clip[:, 3]
        return clip[:, 0] * inv * hw + (vx + hw), clip[:, 1] * inv * -hh + (vy + hh)


def line_quads(x0, y0, x1, y1, width):
    """Per line: corner offsets (n, 4, 2) and coverage varyings (n, 4, 4), float32,
    corners in draw_pipe_aaline's order."""
    hw = f32(1.0) if width <= 1.0 else f32(0.5) * f32(width) + f32(0.5)
    with np.errstate(all="ignore"):
        dx, dy = x1 - x0, y1 - y0
        length = np.sqrt(dx * dx + dy * dy)
        c, s = dx / length, dy / length
        hl = f32(0.5) * length + f32(0.5)
    tl, tw = f32(0.5), hw
    n = len(x0)
    off = np.empty((n, 4, 2), f32)
    off[:, 0, 0], off[:, 0, 1] = -tl * c - tw * s, -tl * s + tw * c
    off[:, 1, 0], off[:, 1, 1] = -tl * c - -tw * s, -tl * s + -tw * c
    off[:, 2, 0], off[:, 2, 1] = tl * c - tw * s, tl * s + tw * c
    off[:, 3, 0], off[:, 3, 1] = tl * c - -tw * s, tl * s + -tw * c
    aa = np.empty((n, 4, 4), f32)
    aa[:, :, 1] = hw
    aa[:, :, 3] = hl[:, None]
    aa[:, :, 0] = [-hw, hw, -hw, hw]
    aa[:, 0:2, 2] = -hl[:, None]
    aa[:, 2:4, 2] = hl[:, None]
    return off, aa


def point_quads(n, size):
    """Per point: corner offsets (n, 4, 2) and coverage varyings (n, 4, 4)."""
    r = f32(1.0) if size <= 2.0 else f32(0.5) * f32(size)
    k = f32(1) / r
    k = f32(1) - f32(2) * k + k * k
    corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], f32)
    off = np.broadcast_to(corners * r, (n, 4, 2)).astype(f32)
    aa = np.empty((n, 4, 4), f32)
    aa[:, :, 0:2] = corners
    aa[:, :, 2] = k
    aa[:, :, 3] = 1
    return off, aa


# the two triangles of each quad, by corner: Mesa's order; flat shading takes the last
# vertex's colour, so the line's first triangle is rotated to end on the second endpoint
LINE_TRIS = np.array([2, 1, 0, 3, 1, 2])
LINE_TRIS_FLAT = np.array([1, 0, 2, 3, 1, 2])
POINT_TRIS = np.array([0, 1, 2, 0, 2, 3])


def expand(renderer, state, geo, idx, mvp, smooth, flat, prov=None, linear=False):
    """(vertex indices into geo (4 per primitive), the vertices whose attributes each
    corner takes, corner offsets, coverage varyings, triangle indices into the corners)
    for lines (idx pairs) or points; prov: per primitive, the vertex whose attributes
    all its corners take (None: each corner its endpoint's)."""
    from .renderer import clip_coordinates
    per = 2 if smooth == LINES else 1
    idx = np.asarray(idx, np.int64).reshape(-1, per)
    own = prov is None
    prov = idx[:, -1] if own else np.asarray(prov, np.int64).reshape(-1)
    if _planes(state):
        raise Error("fixedgl does not draw smooth lines or points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) "
                    "with a user clip plane on yet")
    if geo.vm:
        raise Error("fixedgl does not draw smooth lines or points with glMaterial between glBegin/glEnd")
    pos_all, attrs_all = geo.pos, geo.attrs
    clip_all = np.zeros((len(geo.pos), 4), f32)
    clip_all[idx.reshape(-1)] = clip_coordinates(geo.pos[idx.reshape(-1)], mvp.array)
    c = clip_all[idx]
    with np.errstate(all="ignore"):
        outside = ((np.abs(c[..., :3]) > c[..., 3:4]).any(-1))
    if smooth == POINTS and outside.any():     # the clip stage drops a point whole
        keep = ~outside[:, 0]
        idx, prov = idx[keep], prov[keep]
    elif smooth == LINES and outside.any():
        if not linear:
            raise Error("fixedgl does not draw smooth lines (GL_LINE_SMOOTH) that Mesa clips with "
                        "lighting, fog or texgen on yet (Mesa interpolates their outputs)")
        idx, prov, pos_all, attrs_all, clip_all, _ = _clip_lines(idx, prov, c, outside, geo, flat, clip_all)
    used = idx.reshape(-1)
    x, y = window(clip_all[used], renderer.flipped(state.viewport))
    wx, wy = x, y
    n = len(idx)
    if smooth == LINES:
        from .renderer import raster_size
        x, y = x.reshape(-1, 2), y.reshape(-1, 2)
        keep = (x[:, 0] != x[:, 1]) | (y[:, 0] != y[:, 1])      # zero length: nothing drawn
        idx, x, y, prov = idx[keep], x[keep], y[keep], prov[keep]
        n = len(idx)
        off, aa = line_quads(x[:, 0], y[:, 0], x[:, 1], y[:, 1], raster_size(state.line_width, False))
        verts = idx[:, [0, 0, 1, 1]]
        tris = LINE_TRIS_FLAT if flat else LINE_TRIS
    else:
        from .renderer import raster_size
        off, aa = point_quads(n, raster_size(state.point_size, False))
        verts = np.repeat(idx, 4, 1)
        tris = POINT_TRIS
    tri_idx = (np.arange(n)[:, None] * 4 + tris[None, :]).reshape(-1)
    attr_verts = verts if own else np.repeat(prov[:, None], 4, 1)
    # the corners' window positions, as Mesa's stage adds the offsets to its vertices'
    if smooth == LINES:
        base = np.stack([x[:, [0, 0, 1, 1]], y[:, [0, 0, 1, 1]]], -1)
    else:
        base = np.repeat(np.stack([wx, wy], -1)[:, None, :], 4, 1)
    off = (base + off).astype(f32)
    return (pos_all, attrs_all, verts.reshape(-1), attr_verts.reshape(-1), off.reshape(-1, 2),
            aa.reshape(-1, 4), tri_idx)


# the view volume's planes as draw_pipe_clip tests them: dot(plane, clip position)
_PLANES = np.array([[-1, 0, 0, 1], [1, 0, 0, 1], [0, -1, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [0, 0, -1, 1]],
                   np.float32)


def _clip_lines(idx, prov, c, outside, geo, flat, clip_all):
    """Lines cut as draw_pipe_clip's do_clip_line: t0, t1 from each plane the line
    crosses (float32); a cut end becomes a new vertex, its position and attributes
    interpolated (the vertex stage being linear, its inputs; colours clamped first as
    it clamps them); flat shading gives it the provoking vertex's (copy_flat). Returns
    the lines and the grown vertex arrays."""
    pos, attrs, clips = [geo.pos], [geo.attrs], [clip_all]
    n0 = len(geo.pos)
    new_idx, new_prov = idx.copy(), prov.copy()
    keep = np.ones(len(idx), bool)
    extra = 0
    for k in np.flatnonzero(outside.any(1)):
        c0, c1 = c[k, 0], c[k, 1]
        t0, t1 = np.float32(0), np.float32(0)
        for p in _PLANES:
            dp0 = np.float32(p[0] * c0[0] + p[1] * c0[1] + p[2] * c0[2] + p[3] * c0[3])
            dp1 = np.float32(p[0] * c1[0] + p[1] * c1[1] + p[2] * c1[2] + p[3] * c1[3])
            if dp1 < 0:
                t1 = max(t1, np.float32(dp1 / (dp1 - dp0)))
            if dp0 < 0:
                t0 = max(t0, np.float32(dp0 / (dp0 - dp1)))
            if t0 + t1 >= 1:
                keep[k] = False
                break
        if not keep[k]:
            continue
        a, b = idx[k]
        for end, t, src, dst in ((0, t0, a, b), (1, t1, b, a)):
            if not outside[k, end]:
                continue
            pa, pb = geo.pos[src].astype(np.float32), geo.pos[dst].astype(np.float32)
            aa = geo.attrs[src].astype(np.float32).copy()
            ab = geo.attrs[dst].astype(np.float32).copy()
            aa[:4], ab[:4] = np.clip(aa[:4], 0, 1), np.clip(ab[:4], 0, 1)
            pos.append((pa + t * (pb - pa))[None])
            ca, cb = (c0, c1) if end == 0 else (c1, c0)
            clips.append((ca + t * (cb - ca)).astype(f32)[None])     # Mesa's interp, in clip space
            attrs.append(geo.attrs[b][None].astype(np.float32) if flat else (aa + t * (ab - aa))[None])
            new_idx[k, end] = n0 + extra
            extra += 1
    new_prov = np.where(prov == idx[:, -1], new_idx[:, -1], prov)    # a polygon edge's own provoking vertex stays
    return (new_idx[keep], new_prov[keep], np.concatenate(pos).astype(np.float32), np.concatenate(attrs),
            np.concatenate(clips), keep)


def _planes(state):
    from . import fragment
    return fragment.enabled_planes(state)
