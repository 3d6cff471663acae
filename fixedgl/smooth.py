"""Smooth lines and points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) as llvmpipe draws them.

llvmpipe has no antialiased rasterization of its own: Mesa's draw module turns each
smooth line into a quad (draw_pipe_aaline.c) and each smooth point into a square
(draw_pipe_aapoint.c), in window coordinates, with an extra varying the fragment
shader turns into a coverage factor that multiplies the fragment's alpha (only the
alpha: with GL_BLEND off, the quad's whole area is written in the colour).

Here the quads are built on the CPU: each endpoint (point) is copied to the quad's
corners with all its attributes, so the vertex stage computes the same colours, and
two per-corner attributes carry Mesa's numbers in float32: the window-space offset
of the corner (a_aa_off, added to the vertex's window position in ff.vert) and the
coverage varying (a_aa). Lines: half width hw = 1 for widths up to 1, else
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


def expand(renderer, state, geo, idx, mvp, smooth, flat, prov=None):
    """(vertex indices into geo (4 per primitive), the vertices whose attributes each
    corner takes, corner offsets, coverage varyings, triangle indices into the corners)
    for lines (idx pairs) or points; prov: per primitive, the vertex whose attributes
    all its corners take (None: each corner its endpoint's)."""
    from .renderer import clip_coordinates, outside_clip_volume
    per = 2 if smooth == LINES else 1
    idx = np.asarray(idx, np.int64).reshape(-1, per)
    own = prov is None
    prov = idx[:, -1] if own else np.asarray(prov, np.int64).reshape(-1)
    used = idx.reshape(-1)
    pos = geo.pos[used]
    if outside_clip_volume(pos, mvp.array).any() or _planes(state):
        raise Error("fixedgl does not draw smooth lines or points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) "
                    "that Mesa clips (a vertex outside the view volume or a user clip plane on)")
    if geo.vm:
        raise Error("fixedgl does not draw smooth lines or points with glMaterial between glBegin/glEnd")
    clip = clip_coordinates(pos, mvp.array)
    x, y = window(clip, renderer.flipped(state.viewport))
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
    return verts.reshape(-1), attr_verts.reshape(-1), off.reshape(-1, 2), aa.reshape(-1, 4), tri_idx


def _planes(state):
    from . import fragment
    return fragment.enabled_planes(state)
