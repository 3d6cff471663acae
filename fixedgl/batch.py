"""Immediate-mode recording and primitive assembly.

glVertex packs x, y, z, w as float32 onto a bytearray (16 bytes a vertex, no Python
float kept); nothing else happens per vertex.
glColor and glNormal append (first vertex, values) to a list of their own (packed into
arrays every STREAM_MAX entries), glTexCoord the same values onto one flat list; other
attribute calls record a whole attribute tuple and the vertex it starts at. At
flush the lists are packed with
numpy once, and each run of glBegin/glEnd is assembled into indices, vectorized
over all runs of one mode. GLUT shapes reuse the same path (pack_primitives).

Every element is emitted with its provoking vertex last, so GL's default
last-vertex convention gives flat shading as GL 1.x specifies it (GL_POLYGON
takes its first vertex).
"""
from bisect import bisect_left, bisect_right
import gc
from itertools import chain
import struct

import numpy as np

from .enums import GL

POINTS, LINES, LINE_LOOP, LINE_STRIP = GL["GL_POINTS"], GL["GL_LINES"], GL["GL_LINE_LOOP"], GL["GL_LINE_STRIP"]
TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = GL["GL_TRIANGLES"], GL["GL_TRIANGLE_STRIP"], GL["GL_TRIANGLE_FAN"]
QUADS, QUAD_STRIP, POLYGON = GL["GL_QUADS"], GL["GL_QUAD_STRIP"], GL["GL_POLYGON"]
# GL 3.2's modes with adjacency, which Mesa's compatibility profile takes in glBegin
# (without a geometry shader only their base primitives are drawn)
LINES_ADJ, LINE_STRIP_ADJ = GL["GL_LINES_ADJACENCY"], GL["GL_LINE_STRIP_ADJACENCY"]
TRIANGLES_ADJ, TRIANGLE_STRIP_ADJ = GL["GL_TRIANGLES_ADJACENCY"], GL["GL_TRIANGLE_STRIP_ADJACENCY"]
PATCHES = GL["GL_PATCHES"]

# Drawing class of each mode: 0 points, 1 lines, 2 polygons.
CLASS = {POINTS: 0, LINES: 1, LINE_LOOP: 1, LINE_STRIP: 1,
         TRIANGLES: 2, TRIANGLE_STRIP: 2, TRIANGLE_FAN: 2, QUADS: 2, QUAD_STRIP: 2, POLYGON: 2,
         LINES_ADJ: 1, LINE_STRIP_ADJ: 1, TRIANGLES_ADJ: 2, TRIANGLE_STRIP_ADJ: 2}
# Independent modes: (vertices per element, minimum). Runs of one of these merge.
_INDEPENDENT = {POINTS: 1, LINES: 2, TRIANGLES: 3, QUADS: 4, LINES_ADJ: 4, TRIANGLES_ADJ: 6}
_MINIMUM = {POINTS: 1, LINES: 2, LINE_LOOP: 2, LINE_STRIP: 2, TRIANGLES: 3, TRIANGLE_STRIP: 3,
            TRIANGLE_FAN: 3, QUADS: 4, QUAD_STRIP: 4, POLYGON: 3,
            LINES_ADJ: 4, LINE_STRIP_ADJ: 4, TRIANGLES_ADJ: 6, TRIANGLE_STRIP_ADJ: 6}
ATTR_WIDTH = 11     # r g b a, nx ny nz, s t r q
VERTEX = struct.Struct("=4f")       # a recorded vertex: x, y, z, w (Recorder.V)
TEX = 5             # values of a Recorder.T entry
STREAM_MAX = 1 << 16    # glColor / glNormal entries kept as tuples; beyond, Recorder.compact packs them
# A batch drawn in parts (Recorder.parts) is cut within a run only at multiples of PIECE
# vertices from its start: a multiple of every element's size (1, 2, 3, 4, 6) and of the
# 4096-vertex pieces Mesa's draw module clips in (renderer.CLIP_SEGMENT).
PIECE = 3 << 12
PART = 2 * PIECE     # vertices of a part (24576), carried ones included: llvmpipe takes some
#                     kilobytes a vertex while it draws a part
# Modes a part boundary may cut: the vertices a continuation carries from before it
# (a fan's and polygon's: its first vertex and the last one), as Mesa's vbo carries them on a wrap.
_CARRY = {POINTS: 0, LINES: 0, TRIANGLES: 0, QUADS: 0, LINES_ADJ: 0, TRIANGLES_ADJ: 0,
          LINE_STRIP: 1, LINE_LOOP: 1, TRIANGLE_STRIP: 2, QUAD_STRIP: 2, TRIANGLE_FAN: 2, POLYGON: 2}


class Recorder:
    """The vertices of the glBegin/glEnd blocks not yet drawn."""

    def __init__(self, attrs):
        self.V = bytearray()   # x, y, z, w of each vertex, VERTEX-packed float32
        self.C = [(0,) + _fresh(attrs[0:4])]   # (first vertex, r, g, b, a) per glColor
        self.N = [(0,) + _fresh(attrs[4:7])]   # (first vertex, x, y, z) per glNormal
        # first vertex, s, t, r, q per glTexCoord, flat (TEX entries; most vertices have one)
        self.T = [0, *attrs[7:11]]
        self.E = [(0, 1.0)]    # (first vertex, 1.0 or 0.0) per glEdgeFlag that changed it
        self.edges = None      # after take(): per-vertex edge flags (bool), None when all set
        self.attrs = [attrs]   # attribute tuples, in the order they were set (their
        #                        colour and normal are placeholders: C and N hold those)
        self.marks = [0]       # marks[i]: the first vertex that attrs[i] applies to
        self.runs = []         # [mode, start, count]
        self.n = 0             # vertices in closed runs
        self.mode = None       # mode of the open glBegin, else None
        self.start = 0
        self.problem = None    # the first value no number seen while packing (State.flush raises it)
        self.M = []            # (first vertex, projection, modelview) per block when the matrices
        #                        changed within the batch (stream.py); empty otherwise
        self.packed = ([], [])  # C's and N's entries packed by compact(): (k, 5) and (k, 4) arrays
        self.compacted = [0, 0]  # how many entries of C and N compact() packed
        self.compacts = True    # a display list's compiler keeps its entries as they are
        self.exec_copies = True  # vbo_exec's rule for the vertices a format change copies (_narrow_join)
        # Mesa's vbo vertex format (see _format_flush): bit k for the C, N, T, E streams
        # given inside a block since its last flush; their entry counts at the last glEnd, glBegin
        self.fmt, self.fmt_from, self.at_end, self.at_begin = 0, 0, (1, 1, 1, 1), (1, 1, 1, 1)
        # the C and T streams' wider calls, which grow the format where they are in it
        # with fewer components: a colour of 4 (every glColor but glColor3f), a texcoord of
        # 3 or 4. GL.py notes the vertex of the first since the last glBegin or glEnd
        # (even when it repeats the value); bit k of `big`: stream k is in the format that wide
        self.wide, self.big = ([], []), 0
        self.breaks = []       # vertices where Mesa's vbo starts a new draw within a run
        self.prev = self.dropping = None    # (draw start, mode) of the last block; of the blocks Mesa drops
        self.taken_breaks = []  # the breaks of the batch take() packed

    def __bool__(self):
        return bool(self.runs)

    def count(self):
        """Vertices recorded, in closed runs or not."""
        return len(self.V) >> 4

    def add_vertices(self, pos):
        """Append vertices given as an (n, 4) array of numbers."""
        with np.errstate(over="ignore"):
            self.V += np.ascontiguousarray(pos, np.float32).tobytes()

    def bad_vertex(self, *xyzw):
        """A glVertex whose values VERTEX could not pack: those no number become NaN (not
        drawn) and the first is `problem`, raised by State.flush once the batch is drawn;
        one beyond float32's range becomes infinite, as Mesa converts it."""
        out = []
        for c in xyzw:
            v = as_number(c, np.nan)
            if v != v and self.problem is None and not (isinstance(c, float) and c != c):
                self.problem = _problem("glVertex", self.count(), c)
            out.append(v)
        with np.errstate(over="ignore"):
            self.V += np.array(out, np.float32).tobytes()

    def set_attrs(self, attrs):
        """New current attributes, for the vertices from now on."""
        if self.marks[-1] == self.count():
            self.attrs[-1] = attrs
        else:
            self.attrs.append(attrs)
            self.marks.append(self.count())

    def compact(self):
        """Pack the colour and normal entries but the last into float64 arrays (a value
        no number becomes 0 and the batch's `problem`, as take() does): a batch with a
        colour per quad then holds 40 bytes an entry, not a tuple and its floats."""
        if not self.compacts:
            return
        for k, stream, width, call in ((0, self.C, 4, "glColor"), (1, self.N, 3, "glNormal")):
            if len(stream) > 1:
                self.packed[k].append(self._parse(stream[:-1], width, call))
                self.compacted[k] += len(stream) - 1
                del stream[:-1]

    def _truncate(self, k):
        del self.V[16 * k:]
        marks = self.marks
        for j in range(len(marks) - 1, -1, -1):
            if marks[j] <= k:
                break
            marks[j] = k
        for stream in (self.C, self.N, self.E):
            for j in range(len(stream) - 1, 0, -1):
                if stream[j][0] <= k:
                    break
                stream[j] = (k,) + stream[j][1:]
        for packed in self.packed:
            for a in packed:
                np.minimum(a[:, 0], k, out=a[:, 0])
        T = self.T
        for j in range(len(T) - TEX, 0, -TEX):
            if T[j] <= k:
                break
            T[j] = k

    def begin(self, mode):
        n = self.n
        if len(self.V) >> 4 > n:         # vertices given outside glBegin/glEnd
            self._truncate(n)
        self.mode = mode
        self.start = n
        stale = 0       # C, N (bits 0, 1) whose value given again inside the block must be recorded
        if self.M and self.M[-1][0] == n and self.fmt_from != n:
            # new matrices (stream.py): Mesa drew what it held at the change, and its
            # format starts over (attributes given since do not stay: see _between)
            self.fmt, self.fmt_from, self.big = 0, n, 0
            stale = 3
        lens = self.at_begin = self._lengths()
        wide = self.wide
        if lens != self.at_end or wide[0] or wide[1]:     # attributes given since the last glEnd
            stale |= self._between(lens)
        if stale & ~self.fmt:
            self._refresh(stale)        # in place: the lengths stay

    def _between(self, lens):
        """glBegin after attribute calls: one not in the vertex format, given while Mesa
        holds vertices, grows the format, which draws them first (a break). Given with
        none held, it does not stay (vbo_exec_Begin flushes a format without positions).
        Returns the streams given (bit k for C, N, T, E)."""
        ends, given = self.at_end, 0
        for k in range(4):
            if lens[k] > ends[k]:
                given |= 1 << k
        w0, w2 = self.wide
        if self.n > self.fmt_from:
            grown = given & ~self.fmt
            wide = 0            # the streams in the format (or joining it) given wide
            if w0 or w2:
                wide = ((1 if w0 else 0) | (4 if w2 else 0)) & (self.fmt | grown)
            if grown or wide & self.fmt & ~self.big:    # joining, or growing wider
                self.breaks.append(self.n)
                if grown and self.n - self.fmt_from > 8:
                    # more than 8 held: vbo starts its format over with the attribute
                    # alone (vbo_exec_wrap_upgrade_vertex), which glBegin then flushes
                    self.fmt = self.big = wide = grown = 0
                self.fmt, self.fmt_from = self.fmt | grown, self.n
            self.big |= wide
        if w0:
            w0.clear()
        if w2:
            w2.clear()
        return given

    def _refresh(self, streams=3):
        """Let the next glColor, glNormal (bits 0, 1 of streams) not in the vertex format be
        recorded even when it repeats the current value (it still grows Mesa's format;
        GL.py records every glTexCoord)."""
        skip = self.fmt | ~streams
        for k, stream in enumerate((self.C, self.N)):
            last = stream[-1]
            if skip >> k & 1 or type(last[1]) is _Fresh:
                continue
            try:        # GL.py compares the first value first: that one is enough
                stream[-1] = (last[0], _Fresh(last[1])) + last[2:]     # in place: the same values
            except (TypeError, ValueError, OverflowError):     # a value no number: left as it is
                continue

    def _lengths(self):
        """The entries of C, N, T, E given in the batch (those compact() packed too)."""
        c, n = self.compacted
        return c + len(self.C), n + len(self.N), len(self.T) // TEX, len(self.E)

    def _first(self, k, i):
        """The first vertex of entry i (counted as _lengths counts) of C, N, T or E."""
        if k >= 2:
            return self.T[TEX * i] if k == 2 else self.E[i][0]
        i -= self.compacted[k]
        if i >= 0:
            return (self.C, self.N)[k][i][0]
        for a in reversed(self.packed[k]):
            i += len(a)
            if i >= 0:
                return int(a[i, 0])

    def _format_flush(self, mode):
        """The vertices where Mesa may have flushed inside the block, in order: where an
        attribute not in its vertex format, or a colour or texcoord wider than the format's
        (Recorder.wide), is first given, vbo grows the format and draws the vertices it holds first
        (vbo_exec_wrap_upgrade_vertex), so runs on either side do not merge
        (vbo_merge_draws needs them in one buffer)."""
        lens = self.at_end = self._lengths()
        begin, (w0, w2) = self.at_begin, self.wide
        if lens == begin and not (w0 or w2):       # nothing given inside the block
            return ()
        cuts, fmt = [], self.fmt
        for k in range(4):
            if lens[k] > begin[k] and not fmt >> k & 1:
                cuts.append((self._first(k, begin[k]), k))     # the first vertex it applies to
                fmt |= 1 << k
        if self.exec_copies:
            for j, k in cuts:
                note = {0: w0, 2: w2}.get(k)
                if note is not None and (not note or note[0] > j):     # joined narrow (glColor3, glTexCoord2)
                    self._narrow_join(k, begin[k], j, mode)
        if w0 or w2:
            cuts = self._widened(cuts, fmt)
        self.fmt = fmt
        self._refresh()
        return sorted(v for v, _ in cuts) if len(cuts) > 1 else [v for v, _ in cuts]

    def _narrow_join(self, k, i, j, mode):
        """Colour (k 0) or texcoord (k 2) joins the format with 3 or 2 components at vertex j
        (entry i the first in the block): vbo_exec_wrap_upgrade_vertex copies the open
        primitive's vertices to the new buffer with only that many components of the
        current value, so they read alpha 1 or r 0, q 1 (the current value's are lost).
        Only for the independent modes: a strip's, loop's or fan's copies are new vertices
        that only the elements after the wrap use, which a run cannot express (not done)."""
        if k == 0:
            i -= self.compacted[0]
            if i < 1:               # the value before the block is packed: left as it is
                return
            stream = self.C
            cur = stream[i - 1][1:]
            short = cur[:3] + (1.0,)
        else:
            stream = self.T
            cur = tuple(stream[TEX * (i - 1) + 1:TEX * i])
            short = cur[:2] + (0.0, 1.0)
        try:
            if short == cur:
                return
        except (TypeError, ValueError):
            return
        per = _INDEPENDENT.get(mode)
        first = j - (j - self.start) % per if per else j     # the open element's first vertex
        if first == j:
            return
        if k == 0:
            stream.insert(i, (first, *short))
        else:
            stream[TEX * i:TEX * i] = (first, *short)

    def _widened(self, cuts, fmt):
        """_format_flush's cuts (vertex, stream) with the wider calls GL.py noted: a stream
        that joined the format wide joins it where the first of them came, if earlier; one
        in the format, not that wide, grows there."""
        for k, note in ((0, self.wide[0]), (2, self.wide[1])):
            if not note:
                continue
            w = note[0]
            note.clear()
            joined = [i for i, (_, j) in enumerate(cuts) if j == k]
            if joined and w <= cuts[joined[0]][0]:
                cuts[joined[0]] = (w, k)
                self.big |= 1 << k
            elif fmt >> k & 1 and not self.big >> k & 1:
                cuts.append((w, k))
                self.big |= 1 << k
        return cuts

    def end(self):
        mode, start = self.mode, self.start
        self.mode = None
        new_matrices = bool(self.M and self.M[-1][0] == start)
        for cut in self._format_flush(mode):
            if cut <= self.fmt_from:        # Mesa held no vertex there
                continue
            per = _INDEPENDENT.get(mode)
            if per:                 # the whole elements before it were drawn first
                cut = start + (cut - start) // per * per
            self.fmt_from = cut
            if not self.breaks or self.breaks[-1] != cut:
                self.breaks.append(cut)
        draw = self.fmt_from        # the vertex Mesa's current draw starts at
        prev, self.prev = self.prev, (draw, mode)
        if self.dropping == (draw, mode):       # not drawn by Mesa (below)
            self._truncate(start)
            self.n = start
            return
        self.dropping = None
        given = (len(self.V) >> 4) - start
        if not given and mode not in _INDEPENDENT and prev is not None and prev[0] == draw \
                and prev[1] != mode:
            # An empty strip, loop, fan or polygon after a block of another mode in one
            # draw: Mesa draws none of the blocks of its mode that follow it there (its
            # multi-draw of that mode starts with the empty one, and draws nothing)
            self.dropping = (draw, mode)
        count = add_run(self.runs, mode, start, given, not new_matrices)     # a block under new matrices stays apart
        if count < given:
            self._truncate(start + count)
        self.n = start + count

    def recorded(self):
        """What the closed runs hold, as lists to compare with `==` (Renderer.draw_batch
        keeps the last batch's to reuse its GPU buffers when a frame repeats it).
        The vertices (bytes) come last."""
        n = 16 * self.n
        V = self.V if len(self.V) == n else self.V[:n]
        for stream in (self.C, self.N, self.E):
            _settle(stream)
        T = self.T
        if len(T) > TEX and T[TEX] == 0:
            T[1:TEX] = T[TEX + 1:2 * TEX]
        packed = [a.tobytes() for p in self.packed for a in p]
        return self.runs, self.marks, packed, self.C, self.N, T, self.E, self.attrs, self.M, V

    def snapshot(self):
        """recorded(), copied (the tuples inside are shared: they never change)."""
        runs, *rest, V = self.recorded()
        return (list(map(list.copy, runs)), *(r[:] for r in rest), bytes(V))

    def same_as(self, snap):
        """Whether the closed runs hold exactly what `snap` (a snapshot) held."""
        now = self.recorded()
        try:
            return len(now[-1]) == len(snap[-1]) and now == snap
        except (TypeError, ValueError):     # a value no number (an array) makes == ambiguous
            return False

    def discard(self):
        """Clear as take() does, without packing."""
        self.V.clear()
        self.attrs[:] = self.attrs[-1:]
        self.marks[:] = [0]
        self.C[:] = [(0,) + _fresh(_numbers(self.C[-1][1:]))]
        self.N[:] = [(0,) + _fresh(_numbers(self.N[-1][1:]))]
        self.T[:] = [0, *_numbers(self.T[-4:])]
        self.E[:] = [(0, self.E[-1][1])]
        self.runs = []
        self.M = []
        self.packed = ([], [])
        self.compacted = [0, 0]
        self.breaks = []
        self.prev = self.dropping = None
        self.n = self.start = 0
        self.fmt, self.fmt_from, self.at_end, self.at_begin = 0, 0, (1, 1, 1, 1), (1, 1, 1, 1)
        self.big = 0
        for note in self.wide:
            note.clear()

    def take(self):
        """Pack and clear: (positions (n,4), attributes (n,11), runs)."""
        pos, attrs, self.edges = self.pack()
        runs = self.runs
        self.taken_breaks = self.breaks
        self.discard()
        return pos, attrs, runs

    def sources(self):
        """The batch's attribute entries as arrays, for pack(): (marks, attribute tuples,
        then colours, normals, texcoords and edge flags (None when all set) as (first
        vertex, values...) rows; colours and normals as a list of blocks, compact()'s
        arrays then the rest, joined only where a part needs them)."""
        e = self._parse(self.E, 1, "glEdgeFlag") if len(self.E) > 1 or not self.E[0][1] else None
        return (np.array(self.marks), np.array(self.attrs, np.float32).reshape(-1, ATTR_WIDTH),
                [*self.packed[0], self._parse(self.C, 4, "glColor")],
                [*self.packed[1], self._parse(self.N, 3, "glNormal")],
                self._parse(self.T, 4, "glTexCoord", flat=True), e)

    def pack(self, at=None, sources=None):
        """(positions, attributes, edge flags or None) of the closed runs' vertices, or of
        those at the indices `at` (sources: the batch's, when already made)."""
        marks, table, C, N, T, E = sources or self.sources()
        n = self.n
        view = np.frombuffer(self.V, np.float32, 4 * n).reshape(n, 4)
        pos = view.copy() if at is None else view[at]
        del view                # the bytearray may grow again once no array views it
        every = at is None      # every vertex, in order
        at = np.arange(n) if every else at
        attrs = table[np.searchsorted(marks, at, side="right") - 1]
        attrs[:, 0:4] = _lookup_blocks(C, at, every)
        attrs[:, 4:7] = _lookup_blocks(N, at, every)
        attrs[:, 7:11] = _lookup(T, at, every)
        edges = None
        if E is not None:
            e = np.broadcast_to(_lookup(E, at, every), (len(at), 1))[:, 0] != 0
            edges = None if e.all() else e
        return pos, attrs, edges

    def parts(self, whole=(), limit=None):
        """The closed runs drawn in parts of at most `limit` vertices, each as pack() gives
        it plus its runs: (positions, attributes, edge flags, runs). A run too long for
        one part is cut, its continuation carrying the vertices its primitive needs (the
        strip's last, the fan's first and last; a line loop closes to its first vertex),
        so the elements drawn are exactly those of the whole run; runs of the modes in
        `whole` (and the adjacency strips) are never cut, so they may make a larger part.
        A GL_QUADS run is first cut at its breaks: a part's runs start Mesa's draws, as
        renderer.clipped_quads counts them."""
        limit = max(limit or PART, PIECE + 2)
        plan, at, runs, size = [], [], [], 0     # at: a part's pieces (carried, first, end, closing)

        def close():
            nonlocal at, runs, size
            if runs:
                plan.append((at, runs))
            at, runs, size = [], [], 0

        for mode, start, count in _cut_quads(self.runs, self.breaks):
            carry = _CARRY.get(mode)
            if size + count <= limit or carry is None or mode in whole:
                if size + count > limit:
                    close()
                at.append(((), start, start + count, ()))
                runs.append([mode, size, count])
                size += count
                if size > limit:
                    close()
                continue
            done = 0                # vertices of the run given to parts so far
            while done < count:
                if not done:
                    keep = ()
                elif mode in (TRIANGLE_FAN, POLYGON):
                    keep = (start, start + done - 1)
                else:
                    keep = tuple(range(start + done - carry, start + done))
                room = limit - size - len(keep)
                take = count - done
                if take > room:
                    take = max(room, 0) // PIECE * PIECE
                    if not take:
                        close()
                        continue
                last = done + take == count
                tail = (start,) if last and mode == LINE_LOOP and done else ()
                k = len(keep) + take + len(tail)
                local = LINE_STRIP if mode == LINE_LOOP and (done or not last) else mode
                if k >= _MINIMUM[local]:
                    at.append((keep, start + done, start + done + take, tail))
                    runs.append([local, size, k])
                    size += k
                done += take
                if not last:
                    close()
        close()
        sources = self.sources()
        for pieces, local in plan:
            idx = np.concatenate([np.r_[keep, np.arange(a, b), tail] for keep, a, b, tail in pieces])
            pos, attrs, edges = self.pack(idx.astype(np.int64), sources)
            yield pos, attrs, edges, local

    def _parse(self, stream, width, call, flat=False):
        """A stream's entries as a (k, width + 1) float64 array."""
        k = len(stream) // (width + 1) if flat else len(stream)
        try:
            values = stream if flat else chain.from_iterable(stream)
            a = np.fromiter(values, np.float64, k * (width + 1)).reshape(k, width + 1)
        except (TypeError, ValueError, OverflowError):     # a value that is no number counts as 0
            items = entries(stream, width + 1) if flat else stream
            for e in items:
                bad = [c for c in e[1:] if as_number(c, None) is None]
                if bad and self.problem is None:
                    self.problem = _problem(call, e[0], bad[0])
            a = np.array([[e[0]] + [as_number(c) for c in e[1:]] for e in items], np.float64)
        else:
            if np.isnan(a).any():       # numpy takes None as NaN: it counts as 0, and raises
                items = entries(stream, width + 1) if flat else stream
                bad = [(e[0], c) for e in items for c in e[1:] if c is None]
                if bad:
                    if self.problem is None:
                        self.problem = _problem(call, *bad[0])
                    a = np.array([[e[0]] + [as_number(c) for c in e[1:]] for e in items], np.float64)
        return a


def _cut_quads(runs, breaks):
    """The runs with each GL_QUADS run cut at the breaks within it."""
    cuts = sorted(set(breaks))
    for mode, start, count in runs:
        if mode == QUADS and cuts:
            for b in cuts[bisect_right(cuts, start):bisect_left(cuts, start + count)]:
                yield mode, start, b - start
                count -= b - start
                start = b
        yield mode, start, count


def _lookup(a, at, every=False):
    """Per vertex of `at`, the values of the last (first vertex, values...) row of `a` at
    or before it (every: `at` is every vertex of the batch, in order)."""
    k, n = len(a), len(at)
    if k == 1:
        return a[0, 1:]
    if every and k == n + 1 and n > 1 and a[1, 0] == 0 and a[-1, 0] == n - 1 and (np.diff(a[1:, 0]) == 1).all():
        return a[1:, 1:]        # one entry per vertex (a texcoord each): no search
    return a[np.searchsorted(a[:, 0], at, side="right") - 1, 1:]


def _lookup_blocks(blocks, at, every=False):
    """_lookup over a stream in blocks sorted by first vertex, joining only the blocks
    from the one that holds the entry of at's first vertex to that of its last."""
    if len(blocks) > 1 and len(at):
        firsts = np.array([b[0, 0] for b in blocks])
        lo, hi = np.maximum(np.searchsorted(firsts, [at.min(), at.max()], side="right") - 1, 0)
        every = every and lo == 0 and hi == len(blocks) - 1
        blocks = blocks[lo:hi + 1]
    return _lookup(blocks[0] if len(blocks) == 1 else np.concatenate(blocks), at, every)


def entries(flat, width):
    """A flat stream as (first vertex, values...) tuples."""
    return [tuple(flat[i:i + width]) for i in range(0, len(flat), width)]


def _settle(stream):
    """The value current before the batch (a stream's first entry) made the one that replaces
    it at the first vertex, if one does: a batch then compares equal to one recorded after
    another current value."""
    if len(stream) > 1 and stream[1][0] == 0:
        stream[0] = stream[1]


def as_number(c, bad=0.0):
    if c is None:
        return bad
    try:
        return float(c)
    except (TypeError, ValueError, OverflowError):
        return bad


class _Fresh(float):
    """A current value carried past a point where Mesa's vertex format starts over:
    unequal to everything, so that GL.py's glColor3f etc., which skip a value equal to
    the last, record the next call (Recorder._refresh)."""
    __slots__ = ()

    def __ne__(self, other):
        return True


def _fresh(values):
    """The values as _Fresh floats, or themselves where one is no float."""
    try:
        return tuple(map(_Fresh, values))
    except (TypeError, ValueError, OverflowError):
        return values


def _numbers(values):
    """The current colour or normal carried into the next batch, never a value no number."""
    for c in values:
        if type(c) is not float and as_number(c, None) is None:
            return tuple(as_number(c) for c in values)
    return values


def _problem(call, index, value):
    kind = OverflowError if isinstance(value, int) else TypeError
    return kind(f"{call}: vertex {index} of the batch was given {value!r}, which is not a float "
                f"(taken as NaN for a coordinate, 0 for a colour or normal component)")


def add_run(runs, mode, start, count, join=True):
    """Append a glBegin/glEnd run, dropping incomplete elements; returns the count kept.
    join: an independent mode's run may extend the last one."""
    per = _INDEPENDENT.get(mode)
    if per:
        count -= count % per
    if count < _MINIMUM[mode]:
        return 0
    last = runs[-1] if runs else None
    if per and join and last and last[0] == mode and last[1] + last[2] == start:
        last[2] += count
    else:
        runs.append([mode, start, count])
    return count


def pack_primitives(prims, normal, tex):
    """(positions, attributes, runs) for primitives given as arrays.

    prims: (mode, positions (n,3), normals (n,3) or None, texcoords (n,2) or None).
    Missing normals and texcoords take the given current values; colour is left
    to a uniform (shapes use the current colour).
    """
    pos, attrs, runs, n = [], [], [], 0
    for mode, p, nrm, tc in prims:
        k = add_run(runs, mode, n, len(p))
        if not k:
            continue
        a = np.empty((k, ATTR_WIDTH), np.float32)
        a[:, 0:4] = 1.0
        a[:, 4:7] = normal if nrm is None else nrm[:k]
        if tc is None:
            a[:, 7:11] = tex
        else:
            a[:, 7:9] = tc[:k]
            a[:, 9:11] = (0.0, 1.0)
        q = np.ones((k, 4), np.float32)
        q[:, :3] = p[:k]
        pos.append(q)
        attrs.append(a)
        n += k
    if not pos:
        return np.zeros((0, 4), np.float32), np.zeros((0, ATTR_WIDTH), np.float32), []
    return np.concatenate(pos), np.concatenate(attrs), runs


# ---- assembly ------------------------------------------------------------

def spans(counts):
    """For runs of `counts` elements: the run index and the local index of each element."""
    total = int(counts.sum())
    run = np.repeat(np.arange(len(counts)), counts)
    local = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
    return run, local


def element_indices(mode, starts, counts, flat=False):
    """Index arrays for runs of one mode: points (k,), lines (k,2) or triangles (k,3)."""
    s = np.asarray(starts, dtype=np.int64)
    c = np.asarray(counts, dtype=np.int64)
    if mode == POINTS:
        run, j = spans(c)
        return s[run] + j
    if mode == LINES:
        run, j = spans(c // 2)
        b = s[run] + 2 * j
        return np.stack([b, b + 1], 1)
    if mode in (LINE_STRIP, LINE_LOOP):
        run, j = spans(c - 1)
        b = s[run] + j
        seg = np.stack([b, b + 1], 1)
        if mode == LINE_LOOP:   # closing segment: its provoking vertex is the first
            close = np.stack([s + c - 1, s], 1)
            seg = np.insert(seg, np.cumsum(c - 1), close, axis=0)
        return seg
    if mode == TRIANGLES:
        run, j = spans(c // 3)
        b = s[run] + 3 * j
        return np.stack([b, b + 1, b + 2], 1)
    if mode == TRIANGLE_STRIP:
        run, j = spans(c - 2)
        b = s[run] + j
        odd = (j & 1).astype(bool)
        return np.stack([np.where(odd, b + 1, b), np.where(odd, b, b + 1), b + 2], 1)
    if mode in (TRIANGLE_FAN, POLYGON):
        run, j = spans(c - 2)
        b = s[run] + j
        if mode == TRIANGLE_FAN:
            return np.stack([s[run], b + 1, b + 2], 1)
        return np.stack([b + 1, b + 2, s[run]], 1)      # provoking: the polygon's first
    if mode == LINES_ADJ:           # a b c d: the line b c
        run, j = spans(c // 4)
        b = s[run] + 4 * j
        return np.stack([b + 1, b + 2], 1)
    if mode == LINE_STRIP_ADJ:      # the strip without its first and last vertex
        run, j = spans(c - 3)
        b = s[run] + j
        return np.stack([b + 1, b + 2], 1)
    if mode == TRIANGLES_ADJ:       # vertices 0, 2, 4 of each 6
        run, j = spans(c // 6)
        b = s[run] + 6 * j
        return np.stack([b, b + 2, b + 4], 1)
    if mode == TRIANGLE_STRIP_ADJ:  # the strip of the even vertices, as GL 3.2's table 2.4
        run, j = spans((c - 4) // 2)
        b = s[run] + 2 * j
        odd = (j & 1).astype(bool)
        return np.stack([np.where(odd, b + 2, b), np.where(odd, b, b + 2), b + 4], 1)
    if mode in (QUADS, QUAD_STRIP):
        if mode == QUADS:
            run, j = spans(c // 4)
            b = s[run] + 4 * j
            v0, v1, v2, v3 = b, b + 1, b + 2, b + 3
        else:
            run, j = spans(c // 2 - 1)
            b = s[run] + 2 * j
            v0, v1, v2, v3 = b, b + 1, b + 3, b + 2
        # Outline v0 v1 v2 v3. GL's provoking vertex is the quad's last one:
        # v3 for quads, v2 (= 2j+3) for strips; each triangle ends with it.
        # Mesa splits smooth quads along v0-v2 and flat ones along v1-v3; `flat` may
        # also be one flag per quad (renderer.clipped_quads).
        if mode == QUADS:
            v13 = np.stack([np.stack([v0, v1, v3], 1), np.stack([v1, v2, v3], 1)], 1)
            v02 = np.stack([np.stack([v0, v1, v2], 1), np.stack([v0, v2, v3], 1)], 1)
            t = np.where(np.asarray(flat)[:, None, None], v13, v02) if np.ndim(flat) else (v13 if flat else v02)
        else:
            # (0 1 3), (2 0 3) of a strip's quad 0 1 3 2; Mesa's draw pipeline (a quad that
            # needs clipping, `flat` true) gives (2 0 3) first: where a self-intersecting
            # quad overlaps itself, the other triangle shows
            drawn = np.stack([np.stack([v0, v1, v2], 1), np.stack([v3, v0, v2], 1)], 1)
            piped = drawn[:, ::-1]
            t = np.where(np.asarray(flat)[:, None, None], piped, drawn) if np.ndim(flat) else (piped if flat else drawn)
        return t.reshape(-1, 3)
    raise ValueError(mode)


def assemble(runs):
    """Group runs into draws in order: a list of (class, [(mode, starts, counts)])."""
    if len(runs) < 1 << 12:
        return _assemble(runs)
    collecting = gc.isenabled()     # the lists made hold numbers only: no cycle to find
    gc.disable()
    try:
        return _assemble(runs)
    finally:
        if collecting:
            gc.enable()


def _assemble(runs):
    segments = []
    last_cls = last_mode = None
    for mode, start, count in runs:
        if mode != last_mode:       # a new group (of the same class: the same segment)
            cls = CLASS[mode]
            if cls != last_cls:
                segments.append((cls, []))
                last_cls = cls
            starts, counts = [], []
            segments[-1][1].append((mode, starts, counts))
            last_mode = mode
        starts.append(start)
        counts.append(count)
    return segments


def indices(groups, flat=False):
    """The element indices of one segment's groups, concatenated in order
    (flat: for all groups, or a list with each group's, see element_indices)."""
    flats = flat if isinstance(flat, list) else [flat] * len(groups)
    if len(groups) >= MANY_GROUPS:
        idx = _interleaved(groups, flats)
        if idx is not None:
            return idx
    parts = [element_indices(mode, st, ct, f) for (mode, st, ct), f in zip(groups, flats)]
    return parts[0] if len(parts) == 1 else np.concatenate(parts)


MANY_GROUPS = 8     # groups of a segment from which indices() builds each mode's at once
_QUAD_MODES = (QUADS, QUAD_STRIP)


def _elements(mode, c):
    """How many elements element_indices gives for runs of `counts` c (an int64 array)."""
    if mode in (POINTS, LINE_LOOP):
        return c
    per = {LINES: 2, TRIANGLES: 3, LINES_ADJ: 4, TRIANGLES_ADJ: 6}.get(mode)
    if per:
        return c // per
    if mode == QUADS:
        return 2 * (c // 4)
    if mode == QUAD_STRIP:
        return 2 * (c // 2 - 1)
    if mode == TRIANGLE_STRIP_ADJ:
        return (c - 4) // 2
    return c - {LINE_STRIP: 1, LINE_STRIP_ADJ: 3}.get(mode, 2)     # strips, fans, polygons


def _interleaved(groups, flats):
    """indices() for many groups (alternating strips and fans: a group each): the runs of
    each mode (and quad split) indexed in one element_indices call, then put back in the
    groups' order. None where a group's split is per quad (an array)."""
    k = len(groups)
    gmode = np.fromiter((g[0] for g in groups), np.int64, k)
    gflat = np.zeros(k, bool)
    for i in np.flatnonzero(np.isin(gmode, _QUAD_MODES)):
        if np.ndim(flats[i]):
            return None
        gflat[i] = bool(flats[i])
    lens = np.fromiter((len(g[2]) for g in groups), np.int64, k)
    starts = np.fromiter(chain.from_iterable(g[1] for g in groups), np.int64)
    counts = np.fromiter(chain.from_iterable(g[2] for g in groups), np.int64)
    rmode, rflat = np.repeat(gmode, lens), np.repeat(gflat, lens)     # per run, in order
    n, first = np.empty_like(counts), np.empty_like(counts)     # each run's elements; its first in `built`
    built, base = [], 0
    for mode in np.unique(gmode).tolist():
        for f in (False, True) if mode in _QUAD_MODES else (False,):
            sel = (rmode == mode) & (rflat == f)
            if not sel.any():
                continue
            c = counts[sel]
            idx = element_indices(mode, starts[sel], c, f)
            e = _elements(mode, c)
            n[sel] = e
            first[sel] = base + np.cumsum(e) - e
            base += len(idx)
            built.append(idx)
    at = np.repeat(first - (np.cumsum(n) - n), n) + np.arange(int(n.sum()))
    return np.concatenate(built)[at]


def unfilled(groups):
    """A polygon segment's triangles as Mesa's draw pipeline gives them to polygon
    modes and culling (draw_decompose_tmp.h, last vertex provoking), with their edge
    flags: (k,3) vertex indices and (k,3) booleans for the edges v0v1, v1v2, v2v0
    that lie on the primitive's outline."""
    tris, flags = [], []
    for mode, st, ct in groups:
        s = np.asarray(st, dtype=np.int64)
        c = np.asarray(ct, dtype=np.int64)
        if mode in (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, TRIANGLES_ADJ, TRIANGLE_STRIP_ADJ):
            t = element_indices(mode, s, c)
            f = np.ones(t.shape, bool)
        elif mode == QUADS:     # (0,1,3) (1,2,3), as flat quads are split
            t = element_indices(mode, s, c, True)
            f = np.tile(np.array([[1, 0, 1], [1, 1, 0]], bool), (len(t) // 2, 1))
        elif mode == QUAD_STRIP:  # (2,0,3) (0,1,3) of each quad 0,1,2,3 of the strip
            run, j = spans(c // 2 - 1)
            b = s[run] + 2 * j
            t = np.stack([np.stack([b + 2, b, b + 3], 1), np.stack([b, b + 1, b + 3], 1)], 1).reshape(-1, 3)
            f = np.tile(np.array([[1, 0, 1], [1, 1, 0]], bool), (len(b), 1))
        else:                   # POLYGON: fan (i+1, i+2, 0)
            t = element_indices(mode, s, c)
            run, j = spans(c - 2)
            f = np.zeros(t.shape, bool)
            f[:, 0] = True
            f[j == 0, 2] = True
            f[j == c[run] - 3, 1] = True
        tris.append(t)
        flags.append(f)
    return np.concatenate(tris), np.concatenate(flags)
