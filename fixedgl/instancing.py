"""Repeated draws of one cached mesh as one instanced draw.

Course code draws the same GLUT solid or GLU quadric many times, each under its own
modelview and colour (glPushMatrix; glTranslatef; glColor3f; glutSolidCube;
glPopMatrix). A mesh drawn where nothing but the matrices and the current colour
changed since the last one joins a held group (State.held) instead of drawing: the
group notes each draw's projection, modelview and colour, and is drawn as one
instanced draw when anything else happens (State.flush: any state change, another
draw, a read, a swap). Every change that could reorder a draw against the group
flushes it first, so the draw order is the program's.

Bits: the instanced program (Key.instanced) is ff.vert with u_mvp, u_color, u_nm,
u_nscale and u_mv taken from per-instance attributes: the same sums of the same
float32 products. Each instance's P x MV is stream.mvps (fastmat.mul vectorized), its
normal matrix and rescale factor normal_matrices (fastmat.normal_matrix vectorized:
the same double operations rounded to float32 at the same steps).
tests/test_instancing.py compares images with instancing on and off, and with Mesa.

Held: lit or unlit filled triangles and plain lines (no points, smooth or stippled
lines, polygon modes, texturing, fog or clip planes) in GL_RENDER mode, with options
"instancing" and "batching" on; other draws go through Renderer.draw as before. Quads
are held when flat, or smooth under an MVP that keeps the whole mesh inside the clip
volume (`inside`): only where a vertex needs clipping does Mesa split a smooth quad
otherwise (renderer.clipped_quads), so such a draw is the unclipped one held or not.
"""
import struct

import numpy as np

from . import fastmat
from . import fragment
from . import options
from . import stream
from .enums import GL
from .lighting import _normal_matrix
from .state import _as_floats

_PROJECTION, _MODELVIEW = GL["GL_PROJECTION"], GL["GL_MODELVIEW"]
_FILL, _FLAT = GL["GL_FILL"], GL["GL_FLAT"]
_LAST_VERTEX = GL["GL_LAST_VERTEX_CONVENTION"]
_BLOCKING = tuple(GL[n] for n in ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_FOG", "GL_LINE_SMOOTH",
                                  "GL_LINE_STIPPLE")) + \
    tuple(fragment.CLIP_PLANE0 + i for i in range(fragment.NPLANES))
_FLT_MAX = float(np.finfo(np.float32).max)

# per-instance attributes: (name, floats), in the instance buffer's order
_INSTANCE = (("a_mvp0", 4), ("a_mvp1", 4), ("a_mvp2", 4), ("a_mvp3", 4), ("i_color", 4),
             ("i_nm0", 4), ("i_nm1", 3), ("i_nm2", 3),           # i_nm0.w: the rescale factor
             ("i_mv0", 4), ("i_mv1", 4), ("i_mv2", 4), ("i_mv3", 4))
LIMIT = 1 << 16         # draws held at most (the instance buffer: 184 bytes each)
# A group is drawn in parts of about PART_VERTICES vertices (PART_MIN draws at least),
# each flushed: llvmpipe's threads rasterize one while the calls record the next. Only
# in viewports of at most PART_PIXELS: on two cores, where shading a part costs more
# than the calls between parts, the three threads' contention loses what overlap gains
# (the humanoids: 17% faster at 256 x 256, the same at 384, 5% slower at 512 in parts).
PART_VERTICES, PART_MIN, PART_PIXELS = 2048, 32, 384 * 384
# inside: how far within the clip volume, relative to the sizes of the sums, the box
# must be (float32 sums of 4 products err by under 3e-7 of that), and within what range
_MARGIN, _TINY, _HUGE = 1e-5, 1e-30, 1e37

try:
    from . import _accel
except ImportError:
    _accel = None
if not options.current["accel"]:
    _accel = None


def bounds(geo):
    """The box of geo's positions: (x, y, z, w lows, then highs) as floats, kept on geo."""
    b = geo.bounds
    if b is None:
        pos = np.asarray(geo.pos, np.float64)
        b = geo.bounds = tuple(pos.min(0).tolist() + pos.max(0).tolist())
    return b


def box_inside_py(t, box):
    """Whether every point of box (bounds) is inside the clip volume under t (a
    row-major 4 x 4 tuple: clip row r is t[4r:4r+4]) by _MARGIN of its sums' sizes:
    each of w - x, w + x, ... is linear in the point, its least over the box a corner's.
    False for any non-finite or huge value (nothing is taken for inside). _accel.c's
    box_inside is this, operation for operation in double."""
    for v in t + box:
        if not abs(v) < _HUGE:      # NaN fails too
            return False
    lo, hi = box[0:4], box[4:8]
    reach = [max(abs(a), abs(b)) for a, b in zip(lo, hi)]
    for r in (0, 4, 8):
        for sign in (1.0, -1.0):
            least = size = 0.0
            for j in range(4):
                w, c = t[12 + j], t[r + j]
                f = w - sign * c
                a, b = f * lo[j], f * hi[j]
                least += a if a < b else b
                size += (abs(w) + abs(c)) * reach[j]
            if not (size < _HUGE and least > _MARGIN * size + _TINY):
                return False
    return True


def inside(state, geo):
    """Whether geo drawn under the state's P x MV (as the program gets it) needs no
    clipping at any vertex, by box_inside's margin."""
    stacks = state.stacks
    p, m = stacks[_PROJECTION].items[-1], stacks[_MODELVIEW].items[-1]
    if _accel is not None and options.current["accel"]:
        try:
            return _accel.box_inside(p, m, bounds(geo))
        except TypeError:       # a matrix not a tuple of 16 floats: the Python form
            pass
    return box_inside_py(fastmat.mul(p, m), bounds(geo))


def _smooth_quads(state, geo):
    """Whether geo has quads that Mesa splits by clipping under the state (smooth)."""
    return state.shade_model != _FLAT and any(cls == 2 and geo._has_quads(i)
                                               for i, (cls, _) in enumerate(geo.segments))


class Held:
    """A mesh's draws waiting to be drawn as one: per draw, the projection and
    modelview tuples and the current colour as recorded. clip: the mesh has smooth
    quads, so each draw must be inside the clip volume to join."""

    __slots__ = ("key", "geo", "ps", "ms", "cs", "clip", "part", "limit", "draws")
    LIMIT = LIMIT

    def __init__(self, key, geo, clip=False, parts=True):
        self.key, self.geo, self.clip = key, geo, clip
        self.ps, self.ms, self.cs = [], [], []
        self.part = min(self.LIMIT, max(PART_MIN, PART_VERTICES // max(1, len(geo.pos))) if parts else self.LIMIT)
        self.limit = self.part      # draws held before a part is drawn (Renderer.draw_part; _accel.c's hold)
        self.draws = None       # (program, key, slot, indices, class) per segment, from the first part (draw)

    def add(self, state):
        """One more draw, under the state's current matrices and colour; False (and
        nothing added) where the group cannot take it."""
        if self.clip and not inside(state, self.geo):
            return False
        stacks = state.stacks
        self.ps.append(stacks[_PROJECTION].items[-1])
        self.ms.append(stacks[_MODELVIEW].items[-1])
        self.cs.append(state.rec.C[-1])
        return True


def holdable(state, geo):
    """Whether draws of geo under the current state may be held (see the docstring)."""
    cur = options.current
    if not (cur["instancing"] and cur["batching"]) or not state.holds:
        return False
    caps = state.caps
    for c in _BLOCKING:
        if caps[c]:
            return False
    pm = state.polygon_mode
    if pm[0] != _FILL or pm[1] != _FILL or (state.provoking != _LAST_VERTEX and state.shade_model == _FLAT):
        return False
    if geo.vm or not len(geo.pos):
        return False
    for cls, _ in geo.segments:
        if cls == 0:
            return False
    return not _smooth_quads(state, geo) or inside(state, geo)


def hold(state, key, geo):
    """Start a held group with this draw of geo (the mesh cached by key; holdable)."""
    if state.held is not None:
        state.flush()
    fragment.check_drawable(state, {cls for cls, _ in geo.segments}, tuple(state.polygon_mode))
    vw, vh = state.viewport[2:]
    h = state.held = Held(key, geo, _smooth_quads(state, geo), vw * vh <= PART_PIXELS)
    h.add(state)


def _option_changed():
    """Draw what is held when an option changes (the next draws follow the new value)."""
    from . import current
    s = current.state()
    if getattr(s, "held", None) is not None:
        s.flush()


options.listeners.append(_option_changed)


def _colors(cs):
    """The recorded colours (k, 4) as State.color reads each, rounded to float32 as a
    uniform's value is."""
    try:
        return stream.float32_rows(cs, 5)[:, 1:]
    except (TypeError, ValueError, OverflowError, struct.error):
        return np.array([_as_floats(c[1:]) for c in cs], np.float64).astype(np.float32)


def normal_matrices(ms):
    """fastmat.normal_matrix of each modelview (k, 16) float64: (rows (k, 9), rescale
    factors (k,)) as float32. Projective modelviews take lighting._normal_matrix."""
    a, b, c, d, e, f, g, h, i = (ms[:, j] for j in (0, 1, 2, 4, 5, 6, 8, 9, 10))
    with np.errstate(all="ignore"):
        A, B, C = e * i - f * h, f * g - d * i, d * h - e * g
        det = a * A + b * B + c * C
        r = 1.0 / det
        inv = np.stack([A * r, (c * h - b * i) * r, (b * f - c * e) * r,
                        B * r, (a * i - c * g) * r, (c * d - a * f) * r,
                        C * r, (b * g - a * h) * r, (a * e - b * d) * r], 1)
        bad = ~(np.abs(det) >= 1e-25) | ~np.isfinite(det) | ~np.isfinite(inv).all(1)
        inv[bad] = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
        rows = inv[:, [0, 3, 6, 1, 4, 7, 2, 5, 8]].astype(np.float32)
        rows = np.clip(rows, -_FLT_MAX, _FLT_MAX)
        inv32 = inv.astype(np.float32).astype(np.float64)
        sq = (inv32[:, 6:9] * inv32[:, 6:9]).astype(np.float32).astype(np.float64)
        s = ((sq[:, 0] + sq[:, 1]).astype(np.float32).astype(np.float64) + sq[:, 2]).astype(np.float32)
        root = np.sqrt(s.astype(np.float64)).astype(np.float32).astype(np.float64)
        scale = (1.0 / root).astype(np.float32)
        scale = np.where((s.astype(np.float64) >= 1e-12) & np.isfinite(scale), scale, np.float32(1.0))
    affine = (ms[:, 12] == 0) & (ms[:, 13] == 0) & (ms[:, 14] == 0) & (ms[:, 15] == 1)
    for k in np.flatnonzero(~affine).tolist():
        nm, sc = _normal_matrix(np.array(ms[k], np.float32).reshape(4, 4))
        rows[k] = np.frombuffer(nm, np.float32)
        scale[k] = sc
    return rows, scale


def instance_data(h):
    """The instance buffer's data for a held group, (k, 46) float32: _INSTANCE per draw
    (_accel.c's instance_data where it can, the same bits)."""
    if _accel is not None and options.current["accel"]:
        data = _accel.instance_data(h.ps, h.ms, h.cs)
        if data is not None:
            return np.frombuffer(data, np.float32).reshape(-1, 46)
    return instance_data_py(h)


def instance_data_py(h):
    """instance_data in numpy."""
    k = len(h.ms)
    p = stream.float32_rows(h.ps, 16).reshape(k, 4, 4)
    m16 = stream.float32_rows(h.ms, 16)
    m = m16.reshape(k, 4, 4)
    out = np.empty((k, 46), np.float32)
    out[:, 0:16] = stream.mvps(p, m).transpose(0, 2, 1).reshape(k, 16)      # columns
    out[:, 16:20] = _colors(h.cs)
    rows, out[:, 23] = normal_matrices(m16.astype(np.float64))
    out[:, 20:23], out[:, 24:30] = rows[:, :3], rows[:, 3:]
    out[:, 30:46] = m.transpose(0, 2, 1).reshape(k, 16)
    return out


def instance_content(buf, prog):
    """VAO content for the instance buffer: the attributes the program uses."""
    fmt, names = [], []
    for name, n in _INSTANCE:
        if name in prog:
            fmt.append(f"{n}f")
            names.append(name)
        else:
            fmt.append(f"{4 * n}x")
    return (buf, " ".join(fmt) + "/i", *names)


def draw(renderer, state, part=False):
    """Draw the held group (State.flush calls it first); part: the draws held so far,
    the group going on (Renderer.draw_part), then flushed (Renderer.flush_scene).
    Nothing but matrices and colour changes while a group is held, so later parts
    reuse what the first part set up."""
    h = state.held
    if not part:
        state.held = None
    geo, k = h.geo, len(h.ms)
    if not k:
        return
    if renderer.meshes.get(h.key) is geo:       # in use: last in the cache's LRU order
        renderer.meshes.move_to_end(h.key)
    data = instance_data(h)
    h.ps.clear()        # drawn (and not kept: _accel.c keeps the last Held it saw)
    h.ms.clear()
    h.cs.clear()
    draws = h.draws
    if draws is None:       # the first part: the state's programs and each segment's indices
        renderer.apply(state)
        programs, draws = {}, []
        flat = state.shade_model == _FLAT
        for i, (cls, groups) in enumerate(geo.segments):
            if cls not in programs:
                programs[cls] = renderer.program(state, None, True, False, fill=cls == 2, instanced=True)
            split = flat if geo._has_quads(i) else False        # smooth ones unclipped (inside)
            draws.append(programs[cls] + (("s", i, split), geo.indices(i, flat, split), cls))
        h.draws = draws
    renderer.instance_buffer(data)
    for prog, key, slot, idx, cls in draws:
        renderer._draw_indices(geo, prog, key, slot, idx, cls, instances=k)
    if part:
        renderer.flush_scene()
