"""The renderer: draws recorded batches and cached meshes with the program and GL
raster state the State asks for.

Geometry holds one flush's vertices in GPU buffers; meshes (GLUT shapes, GLU
quadrics) stay cached by their parameters. Where Mesa's draw module decides
pixels (quad splits at clipping, polygon modes, culling), it is followed here.
"""
from collections import OrderedDict, deque
import math
import struct

import numpy as np

from . import batch
from . import clip as _clip
from . import cull as _cull
from . import fastmat as _fm
from . import fragment
from . import instancing
from . import options
from . import stream
from . import offset as _offset
from . import smooth as _smooth
from . import stipple as _stipple
from .enums import GL
from .programs import POINT_MARGIN, Programs, make_key


def clip_coordinates(pos, mvp):
    """Clip coordinates (n, 4) summed from x to w in float32, as ff.vert sums them."""
    x, y, z, w = pos[:, 0], pos[:, 1], pos[:, 2], pos[:, 3]
    with np.errstate(all="ignore"):
        return np.stack([x * mvp[r, 0] + y * mvp[r, 1] + z * mvp[r, 2] + w * mvp[r, 3] for r in range(4)], 1)


def outside_clip_volume(pos, mvp, columns=None):
    """Per vertex: clip coordinates with |x|, |y| or |z| > w, each summed from x to w in
    float32 as ff.vert sums them (one row at a time, on contiguous columns: numpy is
    quickest so). A NaN coordinate counts as outside (not |x| <= w), as in Mesa's clip
    test: its quad goes through the draw pipeline, which drops only the triangles with
    that vertex. columns: clip_columns(pos), when kept."""
    x, y, z, w = columns if columns is not None else clip_columns(pos)

    def row(r):
        c = x * mvp[r, 0]
        c += y * mvp[r, 1]
        c += z * mvp[r, 2]
        c += mvp[r, 3] if w is None else w * mvp[r, 3]
        return c
    with np.errstate(all="ignore"):
        cw = row(3)
        out = np.zeros(len(x), bool)
        for r in range(3):
            c = row(r)
            np.abs(c, out=c)
            out |= ~(c <= cw)
    return out


def clip_columns(pos):
    """x, y, z, w of positions as contiguous arrays; w None when every w is 1 (w * m is m)."""
    x, y, z, w = np.ascontiguousarray(pos.T)
    return x, y, z, (None if (w == 1.0).all() else w)


REUSE_MIN = 256         # vertices: smaller batches are kept apart (Renderer.small)
SMALL_KEPT = 16         # small batches kept, most recently drawn last
# A kept batch costs about 128 bytes a vertex (its arrays, GPU buffers and snapshot):
# batches above this are not kept (64 MB) but drawn in parts (Recorder.parts), and a
# kept one no frame used is released (frame_done).
REUSE_MAX = 1 << 19
CLIP_SEGMENT = 4096     # vertices: Mesa's draw module cuts a primitive into pieces of this size


def clipped_quads(outside, groups, breaks=()):
    """Per group of a segment, per quad: whether it goes through Mesa's draw pipeline,
    which decomposes smooth GL_QUADS along v1-v3 as flat ones (else v0-v2). That is
    when a vertex of its piece of the draw needs clipping: a draw is cut into pieces
    of CLIP_SEGMENT vertices, and consecutive GL_QUADS blocks are one draw there as
    they are one run here, but at `breaks` (vertices where Mesa's vbo drew what it held,
    batch.Recorder.breaks) another draw starts."""
    if not outside.any():
        return False
    padded = np.append(outside, False)      # reduceat's bounds stay within it
    brk = np.asarray(breaks, np.int64)
    flags = []
    for mode, starts, counts in groups:
        if mode not in (batch.QUADS, batch.QUAD_STRIP):
            flags.append(False)
            continue
        st, ct = np.asarray(starts, np.int64), np.asarray(counts, np.int64)
        if mode == batch.QUADS:
            end = st + ct - ct % 4
            if len(brk):                # the runs cut into draws at the breaks within them
                i = np.maximum(np.searchsorted(st, brk, side="right") - 1, 0)
                inside = np.unique(brk[(brk > st[i]) & (brk < end[i])])
                st, end = np.sort(np.r_[st, inside]), np.sort(np.r_[inside, end])
            quads, per, reach = (end - st) // 4, CLIP_SEGMENT // 4, CLIP_SEGMENT
        else:                           # a strip's quad j: vertices 2j .. 2j + 3, in piece 2j // CLIP_SEGMENT
            end = st + ct - ct % 2
            quads, per, reach = np.maximum(ct // 2 - 1, 0), CLIP_SEGMENT // 2, CLIP_SEGMENT + 2
        run, p = batch.spans(-(-quads // per))      # the pieces of each draw
        lo = st[run] + p * CLIP_SEGMENT
        hi = np.minimum(lo + reach, end[run])
        cut = np.logical_or.reduceat(padded, np.stack([lo, hi], 1).reshape(-1))[0::2] if len(lo) else lo > 0
        flags.append(np.repeat(cut, np.minimum(quads[run] - p * per, per)))     # a flag per quad of its piece
    return flags


def quad_split(v13, groups, clipped, breaks=()):
    """batch.indices' `flat` for a segment with quads: smooth quads split v1-v3 where
    they need clipping (clipped: the vertices outside the clip volume, or None when no
    quad can need it), strips as Mesa's draw pipeline gives them there, else as drawn;
    v13: flat shading (or the geometry's split13), which splits every GL_QUADS quad v1-v3."""
    strips = any(g[0] == batch.QUAD_STRIP for g in groups)
    if v13 and not strips:
        return v13
    cq = clipped_quads(clipped, groups, breaks)
    if v13 and cq is not False:         # quads split v1-v3 anyway; strips as clipped
        cq = [True if g[0] == batch.QUADS else f for g, f in zip(groups, cq)]
    v13 = v13 if cq is False else cq
    if v13 is True:                     # no strip needs clipping: strips as drawn
        v13 = [g[0] == batch.QUADS for g in groups]
    return v13


def split_key(flat):
    """A hashable key for a quad split (bool, or clipped_quads' list)."""
    if isinstance(flat, list):
        return tuple(f if isinstance(f, bool) else np.packbits(f).tobytes() + bytes([len(f) % 8]) for f in flat)
    return bool(flat)


def raster_size(v, rounded=True):
    """A point size or line width as llvmpipe rasterizes it: within [1, 255], NaN as 1;
    GL 1.x aliased points take whole pixels, halves rounded down (1.5 draws 1, 1.75 2)."""
    v = min(float(v), 255.0) if v >= 1.0 else 1.0
    return float(max(1, math.ceil(v - 0.5))) if rounded else v


# triangles: llvmpipe is given a glFlush after about this many (Renderer._submitted)
SCENE_TRIANGLES = 8192
IN_FLIGHT = 2          # flushed parts llvmpipe may have to rasterize before another (scene_done)
_SYNC_GPU_COMMANDS_COMPLETE = 0x9117
_SIGNALED = (0x911A, 0x911C)       # GL_ALREADY_SIGNALED, GL_CONDITION_SATISFIED
TILE_REACH = 256        # pixels: how far beyond its viewport a draw can reach (wide lines)
MESH_CACHE = 512                # shapes kept in GPU buffers
_ATTRS = (("a_pos", 16), ("a_color", 16), ("a_normal", 12), ("a_tex", 16))
_COLUMNS = {"a_color": slice(0, 4), "a_normal": slice(4, 7), "a_tex": slice(7, 11)}   # of batch's attributes


def _material_content(buf, prog):
    """VAO content for a per-vertex material buffer (a_m0..a_m8, those the program uses)."""
    fmt, names = [], []
    for k in range(9):
        if f"a_m{k}" in prog:
            fmt.append("4f")
            names.append(f"a_m{k}")
        else:
            fmt.append("16x")
    return (buf, " ".join(fmt), *names)


def _parts(offsets, counts, limit):
    """Runs of indices (byte offsets, counts) cut into parts of about `limit` indices (a
    multiple of 3): [(offsets, counts)] per part, in order."""
    parts, cur_o, cur_c, size = [], [], [], 0
    for o, c in zip(offsets.tolist(), counts.tolist()):
        while c:
            n = min(c, limit - size)
            cur_o.append(o)
            cur_c.append(n)
            o, c, size = o + 4 * n, c - n, size + n
            if size >= limit:
                parts.append((cur_o, cur_c))
                cur_o, cur_c, size = [], [], 0
    if cur_c:
        parts.append((cur_o, cur_c))
    return [(np.array(o, np.intp), np.array(c, np.int32)) for o, c in parts]


def _has(prog, name):
    """Whether the program uses the uniform or attribute (`name in prog` walks them all)."""
    return prog.get(name, None) is not None


class Geometry:
    """Vertices in GPU buffers plus their draws: a flushed batch, or a cached shape."""

    def __init__(self, renderer, pos, attrs, runs, materials=None, shared=False, index=None):
        self.ctx = renderer.ctx
        self.pos = pos
        self.attrs = attrs
        self.segments = batch.assemble(runs)
        # shared: store each distinct vertex once (a shape's strips and triangles repeat
        # them), so the vertex stage runs once per vertex as for freeglut's glDrawElements.
        self.remap = None
        self.gpu = (pos, attrs)
        if shared and index is not None and len(index[0]) == len(pos) and materials is None:
            # already indexed (index, rows: evaluators.Indexed): a vertex per row used
            index, rows = index
            first = np.full(rows, -1, np.int64)
            first[index[::-1]] = np.arange(len(index) - 1, -1, -1)     # a row's first use
            used = np.flatnonzero(first >= 0)
            if len(used) < len(pos):
                rank = np.empty(rows, np.int64)
                rank[used] = np.arange(len(used))
                self.remap = rank[index]
                self.gpu = (pos[first[used]], attrs[first[used]])
        elif shared and len(pos) and materials is None:
            _, first, inverse = np.unique(np.hstack([pos, attrs]), axis=0,
                                          return_index=True, return_inverse=True)
            if len(first) < len(pos):
                order = np.argsort(first)           # keep the order of first use
                rank = np.empty_like(order)
                rank[order] = np.arange(len(order))
                self.remap = rank[inverse.reshape(-1)]
                self.gpu = (pos[first[order]], attrs[first[order]])
        self.vbos = {}      # vertex buffers by the attributes they hold (Geometry.buffer)
        # glMaterial between glBegin/glEnd: per-vertex materials (Lighting.take_vertex_materials)
        self.vm, self.mvbo = 0, None
        if materials is not None and len(pos):
            self.mvbo = renderer.ctx.buffer(np.ascontiguousarray(materials[0], np.float32).tobytes())
            self.vm = materials[1]
        self.ibos = {}
        self.blocks = {}        # cull.Blocks (or None) by draw slot
        self.vaos = {}
        self._indices = {}
        self.edges = None       # per-vertex edge flags (glEdgeFlag), None when all set
        self.breaks = ()        # vertices where Mesa starts another draw (Recorder.breaks)
        # Mesa splits the quads of a glDrawElements along v1-v3 whatever the shading (arrays.py)
        self.split13 = False
        self.clipped = None     # (MVP tuple, per-vertex outside_clip_volume) (Renderer._clipped)
        self.splits = {}        # (segment, v13) -> (the clip test, quad split, split key) (Renderer.draw)
        self.columns = None     # clip_columns(pos), made at the first clip test
        self.bounds = None      # the box of pos (instancing.bounds)
        self.from_list = False      # a display list's geometry (lists.py)

    def indices(self, i, flat, split):
        """Element indices of segment i for a quad split (flat, or batch.indices' list;
        split: its split_key), cached."""
        idx = self._indices.get((i, split))
        if idx is None:
            idx = self._indices[(i, split)] = batch.indices(self.segments[i][1], flat)
        return idx

    def _has_quads(self, i):
        return any(g[0] in (batch.QUADS, batch.QUAD_STRIP) for g in self.segments[i][1])

    def buffer(self, names):
        """A vertex buffer of just the attributes `names` (in _ATTRS' order), packed the
        first time a program asks: llvmpipe's vertex fetch costs by the byte, and a
        floor's 32-byte vertices draw in half the time of all attributes' 60."""
        buf = self.vbos.get(names)
        if buf is None:
            pos, attrs = self.gpu
            cols = [pos if n == "a_pos" else attrs[:, _COLUMNS[n]] for n in names]
            data = np.ascontiguousarray(np.hstack(cols), np.float32)
            buf = self.vbos[names] = self.ctx.buffer(data.tobytes())
        return buf

    def release(self):
        for o in list(self.vaos.values()) + list(self.ibos.values()) + list(self.vbos.values()) + [self.mvbo]:
            if o is not None:
                o.release()


def _polygon_modes(state):
    """(front, back) polygon modes as Mesa rasterizes them: a culled face takes the
    other's mode (st_atom_rasterizer.c), so culling one face of GL_LINE/GL_FILL fills."""
    front, back = state.polygon_mode
    if state.caps[GL["GL_CULL_FACE"]]:
        if state.cull_face == GL["GL_FRONT"]:
            front = back
        elif state.cull_face == GL["GL_BACK"]:
            back = front
    return front, back


def _window_xy(pos, mvp, viewport):
    """Window x, y of positions in float32 as Mesa's draw module computes them, y down."""
    m = np.asarray(mvp, np.float32)
    p = np.asarray(pos, np.float32)
    with np.errstate(all="ignore"):
        clip = m[:, 0] * p[:, 0:1] + m[:, 1] * p[:, 1:2] + m[:, 2] * p[:, 2:3] + m[:, 3] * p[:, 3:4]
    return _clip.window_xy(clip, viewport)


_PROJECTION, _MODELVIEW = GL["GL_PROJECTION"], GL["GL_MODELVIEW"]
_IDENTITY = tuple(float(i % 5 == 0) for i in range(16))
_BITS32 = struct.Struct("32d").pack      # a projection and a modelview tuple, bit for bit
_LAST_VERTEX = GL["GL_LAST_VERTEX_CONVENTION"]
_POLYGON_STIPPLE = GL["GL_POLYGON_STIPPLE"]
# the enables Renderer.apply sets (fragment.apply's among them)
_RASTER_CAPS = tuple(GL[n] for n in ("GL_SCISSOR_TEST", "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_MULTISAMPLE", "GL_BLEND",
                                     "GL_STENCIL_TEST", "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE",
                                     "GL_POLYGON_OFFSET_POINT", "GL_COLOR_LOGIC_OP", "GL_DITHER")) + \
    tuple(fragment.CLIP_PLANE0 + i for i in range(fragment.NPLANES))


class MVP:
    """projection x modelview in float32 as Mesa's matmul4 (fastmat.mul), from the two
    matrix tuples; its uniform bytes, and a (4, 4) array when asked."""

    __slots__ = ("p", "m", "t", "data", "_array", "bits")

    def __init__(self, p, m):
        self.p, self.m, self.bits = p, m, None
        self.t = _fm.mul(p, m)
        self.data = _fm.column_major_bytes(self.t)
        self._array = None

    @property
    def array(self):
        if self._array is None:
            self._array = np.array(self.t, np.float32).reshape(4, 4)
        return self._array


class Renderer:
    """Draws geometry with the program and raster state a State asks for."""

    def __init__(self, ctx, gl):
        self.ctx = ctx
        self.gl = gl
        self.programs = Programs(ctx)
        self.applied = None       # the state version apply set last (None: set it all again)
        self._raster = None       # the values it set (_raster_values)
        self.height = 0           # the framebuffer's, set by the context
        # Where the GL has clip control, the framebuffer is stored top row first
        # (glClipControl(GL_UPPER_LEFT)), as Mesa stores a window: the rasterizer
        # then breaks ties on edges exactly as it does for a window.
        self.top_first = gl.ClipControl is not None
        self.tiles = None         # [(framebuffer name, x, y, w, h as stored)]: see in_tiles
        self.draws = 0            # draw calls issued (tests and benchmarks read it)
        self.meshes = OrderedDict()   # cached Geometry of shapes, by the caller's key, LRU
        self.last_batch = None        # (Recorder.snapshot(), Geometry) of the last big batch
        self.last_batch_used = False  # whether a batch drew from it since the last frame_done
        # small batches (under REUSE_MIN vertices) drawn lately: id(Geometry) -> [snapshot,
        # Geometry, drawn since the last frame_done], so a frame's few small batches
        # (a grid, one quad) are compared, not packed, buffered and clip-tested again
        self.small = OrderedDict()
        self._mvp = None              # the last MVP (Renderer.mvp)
        self._written = {}            # id(program) -> the MVP its u_mvp holds
        self._instances = None        # the instance buffer of held draws (instancing.py)
        self.pending = 0              # triangles drawn since the last glFlush (_submitted)
        self._fences = deque()     # of the scenes flush_scene flushed (scene_done)

    # -- state ---------------------------------------------------------------

    def apply(self, state):
        """Set the GL raster state for drawing, when it changed since last time (the
        state's version moves at every raster call: its values are compared then)."""
        if self.applied == state.version:
            return
        values = self._raster_values(state)
        if self.applied is not None and values == self._raster:
            self.applied = state.version
            return
        gl, c = self.gl, state.caps
        if self.top_first:
            gl.ClipControl(GL["GL_UPPER_LEFT"], GL["GL_NEGATIVE_ONE_TO_ONE"])
        self._viewport, self._scissor = self.flipped(state.viewport), self.flipped(state.scissor)
        gl.Viewport(*self._viewport)
        gl.Scissor(*self._scissor)
        self._cap(GL["GL_SCISSOR_TEST"], c[GL["GL_SCISSOR_TEST"]])
        self._cap(GL["GL_DEPTH_TEST"], c[GL["GL_DEPTH_TEST"]])
        gl.DepthFunc(state.depth_func)
        gl.DepthMask(state.depth_mask)
        gl.ColorMask(*state.color_mask)
        self._cap(GL["GL_CULL_FACE"], c[GL["GL_CULL_FACE"]])
        self._cap(GL["GL_MULTISAMPLE"], c[GL["GL_MULTISAMPLE"]])    # matters with samples only
        gl.CullFace(state.cull_face)
        gl.FrontFace(state.front_face)
        gl.LineWidth(raster_size(state.line_width, False))
        gl.PointSize(raster_size(state.point_size))
        state.frag.apply(gl, c)
        self.applied, self._raster = state.version, values

    def _raster_values(self, state):
        """What apply sets on the GL, as one tuple of immutable values."""
        f, caps = state.frag, state.caps
        return (self.height, state.viewport, state.scissor, tuple(map(caps.__getitem__, _RASTER_CAPS)),
                state.depth_func, state.depth_mask, state.color_mask, state.cull_face, state.front_face,
                state.line_width, state.point_size, f.blend, f.blend_eq, f.blend_color,
                tuple(map(tuple, f.stencil_func)), tuple(map(tuple, f.stencil_op)), tuple(f.stencil_writemask),
                f.offset, f.depth_range, f.logic_op)

    def in_tiles(self, run, viewport=None, everywhere=False):
        """run(tile) in each tile of a framebuffer larger than the GL's renderbuffers (as Mesa's
        EGL pbuffer can be) that the draw can reach: the viewport (as stored; default the
        state's) grown by TILE_REACH, or everywhere (a clear); viewport and scissor moved
        to the tile. Tile offsets are multiples of 16384, so polygon stipple is unchanged."""
        gl = self.gl
        vx, vy, vw, vh = viewport or self._viewport
        sx, sy, sw, sh = self._scissor
        m = TILE_REACH
        for glo, ox, oy, tw, th in self.tiles:
            if not everywhere and (vx - m >= ox + tw or vx + vw + m <= ox or vy - m >= oy + th or vy + vh + m <= oy):
                continue
            gl.BindFramebuffer(GL["GL_FRAMEBUFFER"], glo)
            gl.Viewport(vx - ox, vy - oy, vw, vh)
            gl.Scissor(sx - ox, sy - oy, sw, sh)
            run((ox, oy, tw, th))
        gl.BindFramebuffer(GL["GL_FRAMEBUFFER"], self.tiles[0][0])
        gl.Viewport(*self._viewport)
        gl.Scissor(*self._scissor)

    def flipped(self, rect):
        """A window rectangle (x, y from the bottom, w, h) as stored in the framebuffer."""
        x, y, w, h = rect
        return (x, self.height - y - h, w, h) if self.top_first else rect

    def _cap(self, cap, on):
        (self.gl.Enable if on else self.gl.Disable)(cap)

    def clear(self, state, mask):
        self.apply(state)
        gl = self.gl
        gl.ClearColor(*state.clear_color)
        gl.ClearDepth(state.clear_depth)
        gl.ClearStencil(state.clear_stencil)
        if self.tiles is not None:
            self.in_tiles(lambda _: gl.Clear(mask), everywhere=True)
        else:
            gl.Clear(mask)

    # -- drawing -------------------------------------------------------------

    def draw_batch(self, state):
        """Draw the recorded batch. A frame that records what the last batch held (the
        same floor every frame), or one of the small batches drawn lately, draws the GPU
        buffers kept from then."""
        rec = state.rec
        if rec.M:           # blocks under matrices of their own, drawn as one (stream.py)
            return stream.draw(self, state)
        materials = state.light.take_vertex_materials(rec)
        if materials is None and rec.n > REUSE_MAX:     # never kept: drawn in bounded parts
            return self._draw_parts(state)
        last = self.last_batch
        small = materials is None and rec.n < REUSE_MIN and SMALL_KEPT > 0
        geo = self._small_batch(rec) if small else None
        if geo is not None:
            rec.discard()
        elif materials is None and last is not None and rec.same_as(last[0]):
            rec.discard()
            geo = last[1]
            self.last_batch_used = True
        else:
            snap = rec.snapshot() if small or materials is None and REUSE_MIN <= rec.n <= REUSE_MAX else None
            pos, attrs, runs = rec.take()
            geo = Geometry(self, pos, attrs, runs, materials)
            geo.edges, geo.breaks = rec.edges, rec.taken_breaks
            if small:
                if len(self.small) >= SMALL_KEPT:
                    self.small.popitem(last=False)[1][1].release()
                self.small[id(geo)] = [snap, geo, True]
            elif snap is not None:
                if last is not None:
                    last[1].release()
                self.last_batch, self.last_batch_used = (snap, geo), True
        try:
            self.draw(state, geo)
        finally:
            if id(geo) not in self.small and (self.last_batch is None or geo is not self.last_batch[1]):
                geo.release()

    def _small_batch(self, rec):
        """The kept Geometry of a small batch the recorder holds again, or None."""
        n = 16 * rec.n
        for k, entry in reversed(self.small.items()):
            if len(entry[0][-1]) == n and rec.same_as(entry[0]):
                entry[2] = True
                self.small.move_to_end(k)
                return entry[1]
        return None

    def _draw_parts(self, state):
        """A batch too large to keep, drawn in batch.PART-vertex parts (Recorder.parts);
        runs whose cut would change what is drawn stay whole: stippled line strips (the
        pattern runs on) and unfilled polygons (their outline edges)."""
        whole = set()
        if state.caps[_stipple.LINE_STIPPLE]:
            whole |= {batch.LINE_STRIP, batch.LINE_LOOP}
        if _polygon_modes(state) != (GL["GL_FILL"], GL["GL_FILL"]):
            whole.add(batch.POLYGON)
        rec = state.rec
        try:
            for pos, attrs, edges, runs in rec.parts(whole):
                geo = Geometry(self, pos, attrs, runs)
                geo.edges = edges
                try:
                    self.draw(state, geo)
                finally:
                    geo.release()
                self.gl.Flush()     # llvmpipe holds a drawn part's data until flushed
        finally:
            rec.discard()

    def frame_done(self):
        """A frame was shown: a kept batch goes when no batch of that frame used it."""
        if self.last_batch is not None and not self.last_batch_used:
            self.last_batch[1].release()
            self.last_batch = None
        self.last_batch_used = False
        for k, entry in list(self.small.items()):
            if not entry[2]:
                del self.small[k]
                entry[1].release()
            entry[2] = False

    def draw_mesh(self, state, key, build):
        """Draw a cached mesh, or hold the draw (instancing.py); build() gives its
        primitives the first time."""
        geo = self.meshes.get(key)
        if geo is None:
            if state.held is not None:      # it may hold a mesh this one pushes out
                state.flush()
            prims = build()
            pos, attrs, runs = batch.pack_primitives(prims, state.normal, state.tex)
            index = getattr(prims, "row_of", None)      # evaluators.Indexed
            geo = self.meshes[key] = Geometry(self, pos, attrs, runs, shared=True,
                                              index=None if index is None else (index, prims.rows))
            if len(self.meshes) > MESH_CACHE:
                self.meshes.popitem(last=False)[1].release()
        else:
            self.meshes.move_to_end(key)
        if instancing.holdable(state, geo):
            instancing.hold(state, key, geo)
        else:
            if state.held is not None:
                state.flush()
            self.draw(state, geo, uniform_color=True)

    def draw_held(self, state):
        """Draw the held draws as one (State.flush)."""
        instancing.draw(self, state)

    def draw_part(self, state):
        """Draw the held draws so far as a part, the group going on (State.draw_mesh);
        while llvmpipe has IN_FLIGHT of them to rasterize, hold a part more first."""
        h = state.held
        if len(h.ms) < h.LIMIT and not self.scene_done():
            h.limit = min(len(h.ms) + h.part, h.LIMIT)     # LIMIT stays the most held
            return
        instancing.draw(self, state, part=True)
        h.limit = h.part

    def instance_buffer(self, data):
        """The instance buffer, holding data (bytes or an array; the same buffer each
        time, new storage)."""
        buf = self._instances
        if buf is None:
            buf = self._instances = self.ctx.buffer(data)
        else:
            buf.orphan(memoryview(data).nbytes)
            buf.write(data)
        return buf

    def mvp(self, state):
        """The projection times the modelview (an MVP), kept while both stay the same:
        the same tuples, or tuples of the same bits (a frame that loads the same camera)."""
        p, m = state.stacks[_PROJECTION].items[-1], state.stacks[_MODELVIEW].items[-1]
        c = self._mvp
        if c is not None and c.p is p and c.m is m:
            return c
        try:
            bits = _BITS32(*p, *m)
        except (struct.error, TypeError):
            bits = None
        if c is None or bits is None or bits != c.bits:
            c = self._mvp = MVP(p, m)
        c.p, c.m, c.bits = p, m, bits
        return c

    def draw(self, state, geo, uniform_color=False):
        if not len(geo.pos):
            return
        pm = _polygon_modes(state)
        fragment.check_drawable(state, {cls for cls, _ in geo.segments}, pm)
        if state.provoking != _LAST_VERTEX and state.shade_model == GL["GL_FLAT"]:
            from .errors import not_supported
            not_supported("glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)",
                          "flat shading with the first-vertex convention")
        self.apply(state)
        mvp = self.mvp(state)
        fill = pm[0] == pm[1] == GL["GL_FILL"]
        flat = state.shade_model == GL["GL_FLAT"]
        clipped = None
        programs = {}           # by drawing class: the state is the same for every segment
        for i, (cls, groups) in enumerate(geo.segments):
            if cls == 2 and not fill:
                try:
                    self._draw_polygon_modes(state, geo, groups, mvp, uniform_color, pm)
                except BaseException:
                    self.applied = None     # what it turned off is set again at the next draw
                    raise
                programs.clear()        # it set the uniforms of programs of its own
                continue
            v13 = flat or geo.split13
            if geo._has_quads(i):
                if clipped is None and (not v13 or any(g[0] == batch.QUAD_STRIP for g in groups)):
                    clipped = self._clipped(state, geo, mvp)
                kept = geo.splits.get((i, v13))
                if kept is not None and kept[0] is clipped:     # the same clip test as last time
                    v13, split = kept[1:]
                else:
                    inputs = v13
                    v13 = quad_split(v13, groups, clipped, geo.breaks)
                    split = split_key(v13)
                    geo.splits[(i, inputs)] = (clipped, v13, split)
            else:
                split = False
            points = cls == 0
            if cls == 1 and state.caps[_stipple.LINE_STIPPLE]:
                self._draw_stippled(state, geo, groups, geo.indices(i, False, False), mvp, uniform_color)
                continue
            sm = _smooth.kind(state, cls) if cls < 2 else 0
            if sm:
                self._draw_smooth(state, geo, geo.indices(i, False, False), mvp, uniform_color, sm)
                continue
            if cls not in programs:
                programs[cls] = self.program(state, mvp, uniform_color, points, geo.vm, fill=cls == 2)
            prog, key = programs[cls]
            self._draw_indices(geo, prog, key, ("s", i, split), geo.indices(i, v13, split), cls, mvp=mvp)

    def _clipped(self, state, geo, mvp):
        """Per vertex of geo, whether it needs clipping: kept on geo while the MVP stays the
        same (a static view redrawing retained geometry), without user clip planes."""
        if fragment.enabled_planes(state):
            clipped = outside_clip_volume(geo.pos, mvp.array)
            return clipped | state.frag.outside_planes(clip_coordinates(geo.pos, mvp.array))
        kept = geo.clipped
        if kept is not None and kept[0] == mvp.t:
            return kept[1]
        if geo.columns is None:
            geo.columns = clip_columns(geo.pos)
        clipped = outside_clip_volume(geo.pos, mvp.array, geo.columns)
        geo.clipped = (mvp.t, clipped)
        return clipped

    def program(self, state, mvp, uniform_color, points, vertex_material=0, smooth=0, stipple=False,
                fill=False, zwin=False, unlit=False, instanced=False):
        """The program for the state, with its uniforms set (mvp: Renderer.mvp, None
        where the program may not use it; smooth: the smooth.py term, for lines or
        points drawn as quads; unlit: without its lighting, for colours lit already;
        instanced: instancing.py's)."""
        key = make_key(state, uniform_color, points, vertex_material)
        if unlit:
            key = key._replace(lighting=None)
        if instanced:
            key = key._replace(instanced=True)
        if smooth:
            frag = key.fragment or fragment.FragmentKey()
            key = key._replace(points=False, fragment=frag._replace(smooth=smooth))
        if stipple:
            frag = key.fragment or fragment.FragmentKey()
            key = key._replace(fragment=frag._replace(line_stipple=True))
        if zwin:
            frag = key.fragment or fragment.FragmentKey()
            key = key._replace(fragment=frag._replace(window_z=True))
        if fill and state.caps[_POLYGON_STIPPLE]:       # filled polygons only
            frag = key.fragment or fragment.FragmentKey()
            key = key._replace(fragment=frag._replace(polygon_stipple=True))
        prog = self.programs.get(key)
        if (mvp is None or self._written.get(id(prog)) is not mvp) and _has(prog, "u_mvp"):   # as its last draw
            if mvp is None:
                mvp = self.mvp(state)
            prog["u_mvp"].write(mvp.data)
            self._written[id(prog)] = mvp
        if uniform_color and _has(prog, "u_color"):     # unused (optimized out) when lighting ignores it
            prog["u_color"].value = tuple(state.color)
        if zwin and "u_depth_range" in prog:
            prog["u_depth_range"].value = state.frag.depth_range
        if (smooth or stipple) and "u_viewport" in prog:
            prog["u_viewport"].value = tuple(float(v) for v in self.flipped(state.viewport))
        if points:
            x, y, w, h = state.viewport
            m = POINT_MARGIN
            prog["u_viewport"].value = (float(x), float(y), float(w), float(h))
            prog["u_point_size"].value = raster_size(state.point_size)
            self._viewports = self.flipped((x - m, y - m, w + 2 * m, h + 2 * m)), self.flipped(state.viewport)
        state.light.uniforms(prog)
        if key.texture is not None:
            state.textures.uniforms(prog, key.texture, self.ctx)
        state.frag.uniforms(prog, key.fragment)
        return prog, key

    _MODES = {0: GL["GL_POINTS"], 1: GL["GL_LINES"], 2: GL["GL_TRIANGLES"]}   # by drawing class

    def _draw_indices(self, geo, prog, key, slot, idx, cls, back=False, instances=0, mvp=None):
        """Draw indices of one class; slot None draws them once without caching;
        instances: that many of the instance buffer's (instancing.py); mvp: filled
        triangles of a cached slot under it are drawn in cull.py's runs."""
        if not len(idx):
            return
        ibo = geo.ibos.get(slot)
        if ibo is None:
            if geo.remap is not None:
                idx = geo.remap[idx]
            ibo = self.ctx.buffer(np.ascontiguousarray(idx, dtype=np.uint32).tobytes())
            if slot is not None:
                geo.ibos[slot] = ibo
        elif mvp is not None and cls == 2 and slot not in geo.blocks:     # drawn again: worth its blocks
            geo.blocks[slot] = _cull.blocks(geo.gpu[0], idx if geo.remap is None else geo.remap[idx])
        vao = geo.vaos.get((key, slot))
        if vao is None:
            names = tuple(name for name, _ in _ATTRS if name in prog)
            fmt = " ".join(f"{size // 4}f" for name, size in _ATTRS if name in names)
            content = [(geo.buffer(names), fmt, *names)]
            if geo.mvbo is not None and any(f"a_m{k}" in prog for k in range(9)):
                content.append(_material_content(geo.mvbo, prog))
            if instances:
                content.append(instancing.instance_content(self._instances, prog))
            vao = self.ctx.vertex_array(prog, content, index_buffer=ibo, index_element_size=4)
            if slot is not None:
                geo.vaos[(key, slot)] = vao
        u_back = prog.get("u_back", None)
        if u_back is not None:
            u_back.value = back
        if self.tiles is not None:
            self.in_tiles(lambda _: vao.render(self._MODES[cls]), self._viewports[0] if key.points else None)
        elif key.points:    # the viewport grown by POINT_MARGIN (see ff.vert), then back
            self.gl.Viewport(*self._viewports[0])
            vao.render(self._MODES[cls])
            self.gl.Viewport(*self._viewports[1])
        elif instances:
            self._draw_instances(vao, prog, cls, ibo.size // 4, instances)
        elif mvp is not None and cls == 2:
            blocks = geo.blocks.get(slot) if options.current["frustum"] else None
            self._draw_runs(prog, vao, None if blocks is None else blocks.runs(mvp), ibo.size // 4)
        else:
            vao.render(self._MODES[cls])
        self.draws += 1
        if slot is None:
            vao.release()
            ibo.release()

    def _submitted(self, triangles):
        """Count triangles given to llvmpipe; past SCENE_TRIANGLES since the last time,
        glFlush: its rasterizer threads take that scene while this thread sets up the
        next, and its scenes stay small (a 200k-triangle frame in one costs more)."""
        self.pending += triangles
        if self.pending >= SCENE_TRIANGLES:
            self.flush_scene()

    def flush_scene(self):
        """Flush (a fence, which flushes as glFlush does): llvmpipe rasterizes what it
        was given while this thread goes on, and the fence tells when (scene_done)."""
        fences = self._fences
        fences.append(self.gl.FenceSync(_SYNC_GPU_COMMANDS_COMPLETE, 0))     # flushes, as glFlush
        if len(fences) > IN_FLIGHT:
            self.gl.DeleteSync(fences.popleft())    # the later ones tell as much
        self.pending = 0

    def scene_done(self):
        """Whether llvmpipe has at most IN_FLIGHT - 1 of the scenes flush_scene flushed
        still to rasterize (another may follow without waiting for it)."""
        fences, gl = self._fences, self.gl
        while fences and gl.ClientWaitSync(fences[0], 0, 0) in _SIGNALED:
            gl.DeleteSync(fences.popleft())
        return len(fences) < IN_FLIGHT

    def _draw_instances(self, vao, prog, cls, count, instances):
        """An instanced draw; a big one in parts of about SCENE_TRIANGLES triangles."""
        tris = count // 3 if cls == 2 else 0
        per = max(1, SCENE_TRIANGLES // tris) if tris else instances
        draw = self.gl.DrawElementsInstancedBaseInstance
        if per >= instances or draw is None:
            vao.render(self._MODES[cls], instances=instances)
            self._submitted(tris * instances)
            return
        gl = self.gl
        gl.UseProgram(prog.glo)
        gl.BindVertexArray(vao.glo)
        for first in range(0, instances, per):
            n = min(per, instances - first)
            draw(self._MODES[cls], count, GL["GL_UNSIGNED_INT"], None, n, first)
            self._submitted(tris * n)

    def _draw_runs(self, prog, vao, runs, count):
        """Triangles in cull.Blocks' runs (None: all `count` indices) as glMultiDrawElements,
        in parts of about SCENE_TRIANGLES triangles."""
        limit = 3 * SCENE_TRIANGLES
        if runs is None:
            if count <= limit:
                vao.render(self._MODES[2])
                self._submitted(count // 3)
                return
            runs = (np.zeros(1, np.intp), np.full(1, count, np.int32))
        gl = self.gl
        for offsets, counts in _parts(*runs, limit):
            gl.UseProgram(prog.glo)
            gl.BindVertexArray(vao.glo)
            gl.MultiDrawElements(GL["GL_TRIANGLES"], counts.ctypes.data, GL["GL_UNSIGNED_INT"],
                                 offsets.ctypes.data, len(counts))
            self._submitted(int(counts.sum()) // 3)

    def _draw_polygon_modes(self, state, geo, groups, mvp, uniform_color, pm):
        """GL_LINE / GL_POINT polygon modes on the CPU, as Mesa's draw pipeline does them:
        its triangles and edge flags (batch.unfilled), facing from each triangle's
        window-space determinant; a zero-area triangle is back-facing for culling
        and clockwise for the polygon mode (draw_pipe_cull.c, draw_pipe_unfilled.c)."""
        tris, flags = batch.unfilled(groups)
        if geo.edges is not None:       # draw_pipe_unfilled: edge i also needs vertex i's flag
            flags = flags & geo.edges[tris]
        x, y = _window_xy(geo.pos, mvp.array, state.viewport)
        a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
        with np.errstate(all="ignore"):
            det = (x[a] - x[c]) * (y[b] - y[c]) - (y[a] - y[c]) * (x[b] - x[c])
        zero = det == 0
        ccw = det < 0                   # y runs down the window, as on Mesa's winsys buffers
        front = (ccw if state.front_face == GL["GL_CCW"] else ~ccw) & ~zero
        back = ~front & ~zero
        culled = np.zeros(len(tris), bool)
        cull = state.cull_face if state.caps[GL["GL_CULL_FACE"]] else None
        if cull in (GL["GL_FRONT"], GL["GL_FRONT_AND_BACK"]):
            culled |= front
        if cull in (GL["GL_BACK"], GL["GL_FRONT_AND_BACK"]):
            culled |= ~front
        zero_face = 1 if state.front_face == GL["GL_CCW"] else 0   # zero area: the clockwise face's mode
        faces = np.where(front, 0, np.where(back, 1, zero_face))
        keep = ~culled
        if not keep.any():
            return
        tris, flags, faces, back, zero = tris[keep], flags[keep], faces[keep], back[keep], zero[keep]
        self._cap(GL["GL_CULL_FACE"], False)
        progs = []
        for face in (0, 1):
            mode = pm[face]
            progs.append((mode,) + self.program(state, mvp, uniform_color, mode == GL["GL_POINT"], geo.vm,
                                                fill=mode == GL["GL_FILL"]))
        cut, polys = self._clip_unfilled(state, geo, tris, flags, faces, back, pm, progs, mvp, uniform_color, zero)
        if cut is not None and polys is None:       # dropped, as Mesa drops them
            tris, flags, faces, back = tris[~cut], flags[~cut], faces[~cut], back[~cut]
            cut = None
        elif cut is not None:       # the clipped polygons' pieces faced one by one, as Mesa
            culled_faces = {GL["GL_FRONT"]: {0}, GL["GL_BACK"]: {1}, GL["GL_FRONT_AND_BACK"]: {0, 1}}.get(cull, set())
            tris, flags, faces, back, cut, polys = _clip.by_piece(
                tris, flags, faces, back, cut, polys, [m != GL["GL_FILL"] for m in pm], state.viewport,
                state.front_face == GL["GL_CCW"], culled_faces)
        if not len(tris):
            return
        # Mesa draws triangle by triangle: keep that order, one draw per run of triangles
        # sharing a mode (and colour side, where two-sided lighting makes it matter;
        # zero-area triangles take the front colours) and whether clip.py cut them.
        sided = any("u_back" in p for _, p, _ in progs)
        run_key = np.array(pm)[faces] * 4 + (back if sided else 0) + (0 if cut is None else 2 * cut)
        # the GPU clips the edges of triangles across the view volume: draw them in Mesa's
        # clipped polygon's order (v0v1, v1v2, v2v0), which shows where they overlap
        m = _clip.outcodes(clip_coordinates(geo.pos, mvp.array).astype(np.float32))[tris]
        crossing = (m[:, 0] | m[:, 1] | m[:, 2]) != 0
        run_key = run_key * 2 + crossing
        cuts = np.flatnonzero(np.diff(run_key)) + 1
        flat = state.shade_model == GL["GL_FLAT"]
        for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, len(tris)]):
            mode, prog, key = progs[faces[lo]]
            t, f, side = tris[lo:hi], flags[lo:hi], bool(back[lo])
            if cut is not None and cut[lo]:
                self._draw_clipped(state, polys[lo:hi], mode, side, mvp, uniform_color)
                continue
            if mode == GL["GL_FILL"]:
                self._draw_indices(geo, prog, key, None, t, 2)
                continue
            if mode == GL["GL_LINE"]:       # draw_pipe_unfilled's order: v2v0, v0v1, v1v2 (or as above)
                order = [0, 1, 2] if crossing[lo] else [2, 0, 1]
                idx = np.stack([t[:, [i, (i + 1) % 3]] for i in order], 1)[f[:, order]]
            else:
                order = [0, 1, 2]
                idx = t[f]
            sm = _smooth.kind(state, 1 if mode == GL["GL_LINE"] else 0)
            if _offset.wanted(state, mode):
                self._draw_offset(state, geo, t, f, order, idx, mvp, uniform_color, mode, side, flat)
                continue
            if sm:
                prov = np.repeat(t[:, 2:3], 3, 1)[f[:, order]] if flat else None
                self._draw_smooth(state, geo, idx, mvp, uniform_color, sm, back=side, prov=prov)
                continue
            if not flat:
                self._draw_indices(geo, prog, key, None, idx, 1 if mode == GL["GL_LINE"] else 0, back=side)
                continue
            # GL_FLAT: each edge and point takes its triangle's provoking (last) vertex's
            # attributes (Mesa's flatshade stage), so draw copies of the vertices carrying them.
            prov = np.repeat(t[:, 2:3], 3, 1)[f[:, order]]
            if mode == GL["GL_LINE"]:
                prov = np.repeat(prov, 2)
            v = idx.reshape(-1)
            copy = Geometry(self, geo.pos[v], geo.attrs[prov], [])
            try:
                seq = np.arange(len(v)).reshape(idx.shape)
                self._draw_indices(copy, prog, key, None, seq, 1 if mode == GL["GL_LINE"] else 0, back=side)
            finally:
                copy.release()
        self._cap(GL["GL_CULL_FACE"], state.caps[GL["GL_CULL_FACE"]])

    def _clip_unfilled(self, state, geo, tris, flags, faces, back, pm, progs, mvp, uniform_color, zero):
        """GL_LINE / GL_POINT triangles that cross the view volume, clipped on the CPU as
        Mesa's clip stage does before its unfilled stage (clip.py), their attributes
        interpolated: the inputs where the vertex stage is linear in them, the lit
        colours (_lit_colours) where lighting is all that is not. With fog, texgen,
        separate specular or per-pixel lighting the GPU clips: only the triangles Mesa
        drops (a NaN or infinite plane distance) are taken, with polygons None.
        Returns (which triangles, [clipped polygon or None per triangle]), or Nones."""
        mode = np.array(pm)[faces]
        sel = np.arange(len(tris))
        if not len(sel) or fragment.enabled_planes(state) or geo.vm and state.caps[GL["GL_LIGHTING"]] or \
                any(_offset.wanted(state, m) or _smooth.kind(state, int(m == GL["GL_LINE"])) for m in pm):
            return None, None
        clip = clip_coordinates(geo.pos, mvp.array).astype(np.float32)
        mask = _clip.outcodes(clip)[tris[sel]]
        sel = sel[((mask[:, 0] | mask[:, 1] | mask[:, 2]) != 0) & ((mask[:, 0] & mask[:, 1] & mask[:, 2]) == 0)]
        # The GPU cuts GL_LINE edges where Mesa's clipper does, but for far or non-finite
        # vertices (beyond about 1e7 w it loses them); points where edges come back in
        # it cannot make, nor the order of the clipped polygon's edges, which shows where
        # they overlap (a zero-area triangle, wide lines' corners), nor the zero-area
        # pieces of its fan where a vertex is on a plane: those polygons are clipped here
        with np.errstate(invalid="ignore"):
            far = ~(np.abs(clip[:, :3]) <= _clip.FAR * np.abs(clip[:, 3:4])).all(1)
        # (those, filled ones too, whose fan may hold a piece of the other face)
        wide = (mode[sel] == GL["GL_LINE"]) & (state.line_width > 1)    # corners overlap
        sel = sel[(mode[sel] != GL["GL_FILL"]) & ((mode[sel] == GL["GL_POINT"]) | far[tris[sel]].any(1) | wide)
                  | zero[sel] | _clip.on_plane(clip, tris[sel])]
        if not len(sel):
            return None, None
        cut = np.zeros(len(tris), bool)
        keys = [progs[f][2] for f in (0, 1) if pm[f] != GL["GL_FILL"]]
        lit = None
        if not all(_stipple.linear(k) for k in keys):
            if all(_stipple.linear(k._replace(lighting=None)) and not k.lighting.separate_specular
                   and not k.pixel_lighting for k in keys):
                lit = self._lit_colours(state, geo, keys[0], mvp, uniform_color)
            else:
                cut[sel] = ~np.isfinite(clip[tris[sel]]).all((1, 2))
                return (cut, None) if cut.any() else (None, None)
        cut[sel] = True
        attrs = geo.attrs.astype(np.float32)
        c = attrs[:, 0:4]
        attrs[:, 0:4] = np.where(np.isnan(c), 1, np.clip(c, 0, 1))     # the vertex stage clamps colours
        polys = [None] * len(tris)
        sides = [(sel, None)] if lit is None else [(sel[~back[sel]], lit[0]), (sel[back[sel]], lit[1])]
        for part, colours in sides:
            if colours is not None:         # lit: the colours the vertex stage gave that side
                attrs[:, 0:4] = colours
            for k, poly in zip(part, _clip.clip_polygons(clip, attrs, tris[part], flags[part],
                                                         state.shade_model == GL["GL_FLAT"])):
                polys[k] = poly
        return cut, polys

    def _lit_colours(self, state, geo, key, mvp, uniform_color):
        """(front, back) colours of geo's vertices as the vertex stage lights them, read back
        by transform feedback: what Mesa's clipper interpolates (back: front's without
        two-sided lighting)."""
        from .programs import generate
        key = key._replace(points=False, fragment=None, texture=None)
        cache = self.__dict__.setdefault("_feedback", {})
        prog = cache.get(key)
        if prog is None:
            names = ["v_front", "v_back"] if key.lighting.two_side else ["v_front"]
            prog = cache[key] = self.ctx.program(vertex_shader=generate(key)[0], varyings=names)
        if "u_mvp" in prog:
            prog["u_mvp"].write(mvp.data)
        if uniform_color and "u_color" in prog:
            prog["u_color"].value = tuple(state.color)
        state.light.uniforms(prog)
        names = tuple(name for name, _ in _ATTRS if name in prog)
        fmt = " ".join(f"{size // 4}f" for name, size in _ATTRS if name in names)
        n = len(geo.gpu[0])
        k = 2 if key.lighting.two_side else 1
        out = self.ctx.buffer(reserve=n * 16 * k)
        vao = self.ctx.vertex_array(prog, [(geo.buffer(names), fmt, *names)])
        try:
            vao.transform(out, mode=self._MODES[0], vertices=n)
            col = np.frombuffer(out.read(), np.float32).reshape(n, 4 * k)
        finally:
            vao.release()
            out.release()
        if geo.remap is not None:
            col = col[geo.remap]
        return col[:, 0:4], col[:, 4 * (k - 1):4 * k]

    def _draw_clipped(self, state, polys, mode, back, mvp, uniform_color):
        """Clipped polygons' drawn edges (in emit_poly's fan order) or points, in clip
        space under an identity MVP (lit: their colours lit already)."""
        points = mode == GL["GL_POINT"]
        lit = state.caps[GL["GL_LIGHTING"]]
        prog, key = self.program(state, MVP(_IDENTITY, _IDENTITY), uniform_color and not lit, points, 0,
                                 unlit=lit)
        rows, idx = [], []
        n0 = 0
        for poly in polys:
            if poly is None:
                continue
            r, drawn = poly
            n = len(r)
            if points:
                idx += [n0 + i for i in _clip.point_order(n) if drawn[i]]
            else:
                idx += [(n0 + i, n0 + (i + 1) % n) for i in range(n) if drawn[i]]
            rows.append(r)
            n0 += n
        if not idx:
            return
        rows = np.concatenate(rows)
        w = rows[:, 3:4]
        rows[:, 0:3] = np.clip(rows[:, 0:3], -w, w)     # on a plane, not a rounding beyond it
        self._draw_copies(state, prog, back, {"a_pos": rows[:, :4]}, rows[:, 4:], np.array(idx, np.int64),
                          0 if points else 1, key=key)
        prog["u_mvp"].write(mvp.data)           # the program is the batch's own: its MVP back
        self._written[id(prog)] = mvp

    def _draw_smooth(self, state, geo, idx, mvp, uniform_color, sm, back=False, prov=None):
        """Smooth lines or points as Mesa's draw module draws them: quads (smooth.py).
        prov: per primitive, the vertex whose attributes it takes (GL_FLAT polygon modes)."""
        flat = state.shade_model == GL["GL_FLAT"]
        prog, key = self.program(state, mvp, uniform_color, False, geo.vm, smooth=sm)
        linear = _stipple.linear(key)
        pos_all, attrs_all, verts, attr_verts, off, aa, tri_idx = _smooth.expand(
            self, state, geo, idx, mvp, sm, flat, prov, linear)
        if not len(tri_idx):
            return
        pos, attrs = pos_all[verts], attrs_all[attr_verts]
        self._draw_copies(state, prog, back, {"a_pos": pos, "a_aa_off": off, "a_aa": aa}, attrs, tri_idx, 2)

    def _draw_offset(self, state, geo, t, f, order, idx, mvp, uniform_color, mode, side, flat):
        """GL_LINE / GL_POINT polygons with their polygon offset (offset.py): copies of
        each triangle's edge or point vertices carrying its offset window z."""
        points = mode == GL["GL_POINT"]
        if _smooth.kind(state, 0 if points else 1):
            raise fragment.Error("fixedgl does not draw smooth points of GL_POINT polygons with "
                                 "GL_POLYGON_OFFSET_POINT yet")
        used = np.unique(t)
        clip = np.zeros((len(geo.pos), 4), np.float32)
        clip[used] = clip_coordinates(geo.pos[used], mvp.array)
        x, y = _smooth.window(clip, self.flipped(state.viewport))
        z = _offset.window_z(state, clip)
        zoff = _offset.triangle_offsets(state, x, y, z, t)
        tri = np.repeat(np.arange(len(t))[:, None], 3, 1)[f[:, order]]
        v = idx.reshape(-1)
        tri_v = np.repeat(tri, 1 if points else 2)
        zwin = _offset.saturate(z[v] + zoff[tri_v])
        src = v
        if flat:                        # the triangle's provoking (last) vertex's attributes
            src = t[tri_v, 2]
        prog, key = self.program(state, mvp, uniform_color, points, geo.vm, zwin=True)
        self._draw_copies(state, prog, side, {"a_pos": geo.pos[v], "a_zwin": zwin[:, None]}, geo.attrs[src],
                          np.arange(len(v)), 0 if points else 1, key=key)

    def _draw_stippled(self, state, geo, groups, idx, mvp, uniform_color):
        """Stippled lines: Mesa's sub-lines, made on the CPU (stipple.py)."""
        prog, key = self.program(state, mvp, uniform_color, False, geo.vm, stipple=True)
        _stipple.check_linear(key)
        win, attrs, pos = _stipple.segments(self, state, geo, groups, idx, mvp)
        if len(win):
            self._draw_copies(state, prog, False, {"a_pos": pos, "a_win": win}, attrs, np.arange(len(win)), 1)

    def _draw_copies(self, state, prog, back, extra, attrs, idx, cls, key=None):
        """Draw vertex copies once: positions and extra attributes by name, the batch
        attributes `attrs`, elements `idx` of drawing class cls, cull and fill offset off."""
        cols = dict(extra)
        cols.update({n: attrs[:, sl] for n, sl in _COLUMNS.items()})
        bufs, content = [], []
        for name in ("a_pos", "a_color", "a_normal", "a_tex", "a_aa_off", "a_aa", "a_win", "a_zwin"):
            if name in prog and name in cols:
                data = np.ascontiguousarray(cols[name], np.float32)
                b = self.ctx.buffer(data.tobytes())
                bufs.append(b)
                content.append((b, f"{data.shape[1]}f", name))
        ibo = self.ctx.buffer(np.ascontiguousarray(idx, np.uint32).tobytes())
        vao = self.ctx.vertex_array(prog, content, index_buffer=ibo, index_element_size=4)
        if "u_back" in prog:
            prog["u_back"].value = back
        gl = self.gl
        gl.Disable(GL["GL_CULL_FACE"])
        gl.Disable(GL["GL_POLYGON_OFFSET_FILL"])
        try:
            points = key is not None and key.points
            if self.tiles is not None:
                self.in_tiles(lambda _: vao.render(self._MODES[cls]), self._viewports[0] if points else None)
            else:
                if points:      # the viewport grown by POINT_MARGIN, then back
                    gl.Viewport(*self._viewports[0])
                vao.render(self._MODES[cls])
            self.draws += 1
        finally:
            if key is not None and key.points:
                gl.Viewport(*self._viewports[1])
            self._cap(GL["GL_CULL_FACE"], state.caps[GL["GL_CULL_FACE"]])
            self._cap(GL["GL_POLYGON_OFFSET_FILL"], state.caps[GL["GL_POLYGON_OFFSET_FILL"]])
            vao.release()
            ibo.release()
            for b in bufs:
                b.release()
