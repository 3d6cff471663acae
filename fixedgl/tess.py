"""The GLU tessellator: libGLU's libtess (Eric Veach's sweep) computed in Python.

The contours go into a half-edge mesh; the vertices are projected onto the
polygon's plane; a sweep from left to right (a priority queue of vertex events,
a sorted list of the edges crossing the sweep line) cuts the plane into monotone
regions marked inside or outside by the winding rule; those are cut into
triangles and handed to the callbacks as fans, strips and lone triangles.
Whatever decides the output is kept as libGLU has it -- the order of the mesh's
lists, the queue's tie-breaking quicksort, double arithmetic in the same order of
operations, float32 combine weights -- so the callbacks see the same primitives
and vertices in the same order.  The callbacks are called as PyOpenGL's GLU calls
them (fixedgl/GLU.py holds the C-named entry points).
"""

import math
import struct
from collections import OrderedDict

import numpy as np

# GLU enums (glu.h)
TESS_BEGIN, TESS_VERTEX, TESS_END, TESS_ERROR, TESS_EDGE_FLAG, TESS_COMBINE = range(100100, 100106)
TESS_BEGIN_DATA, TESS_VERTEX_DATA, TESS_END_DATA, TESS_ERROR_DATA = range(100106, 100110)
TESS_EDGE_FLAG_DATA, TESS_COMBINE_DATA = 100110, 100111
WINDING_ODD, WINDING_NONZERO, WINDING_POSITIVE, WINDING_NEGATIVE, WINDING_ABS_GEQ_TWO = range(100130, 100135)
TESS_WINDING_RULE, TESS_BOUNDARY_ONLY, TESS_TOLERANCE = 100140, 100141, 100142
MISSING_BEGIN_POLYGON, MISSING_BEGIN_CONTOUR, MISSING_END_POLYGON, MISSING_END_CONTOUR = range(100151, 100155)
COORD_TOO_LARGE, NEED_COMBINE_CALLBACK = 100155, 100156
GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901
MAX_COORD = 1.0e150
_LINE_LOOP, _TRIANGLES, _TRIANGLE_STRIP, _TRIANGLE_FAN = 2, 4, 5, 6

ERROR_STRINGS = {
    MISSING_BEGIN_POLYGON: "gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    MISSING_BEGIN_CONTOUR: "gluTessBeginContour() must precede a gluTessEndContour()",
    MISSING_END_POLYGON: "gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    MISSING_END_CONTOUR: "gluTessEndContour() must follow a gluTessBeginContour()",
    COORD_TOO_LARGE: "a coordinate is too large",
    NEED_COMBINE_CALLBACK: "need combine callback",
}

_CALLBACKS = (TESS_BEGIN, TESS_VERTEX, TESS_END, TESS_ERROR, TESS_EDGE_FLAG, TESS_COMBINE,
              TESS_BEGIN_DATA, TESS_VERTEX_DATA, TESS_END_DATA, TESS_ERROR_DATA,
              TESS_EDGE_FLAG_DATA, TESS_COMBINE_DATA)
NULL = object()        # a C NULL vertex or polygon pointer (None is a client's value)
_CACHE_SIZE = 100       # a single contour this long or shorter may take the fan fast path


def _f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


# ---- the half-edge mesh (a quad-edge structure; libtess's mesh.c semantics) ----------------

class _Vertex:
    __slots__ = ("next", "prev", "edge", "data", "coords", "s", "t", "handle")

    def __init__(self):
        self.next = self.prev = self
        self.edge = None
        self.data = NULL
        self.coords = [0.0, 0.0, 0.0]
        self.s = self.t = 0.0
        self.handle = 0


class _Face:
    __slots__ = ("next", "prev", "edge", "trail", "marked", "inside")

    def __init__(self):
        self.next = self.prev = self
        self.edge = self.trail = None
        self.marked = self.inside = False


class _Edge:
    """A half-edge.  `first` says which of a pair was allocated first: libtess
    orders pairs by address, and that decides where new edges go in the list."""
    __slots__ = ("next", "sym", "onext", "lnext", "org", "lface", "region", "winding", "first")

    def __init__(self, first):
        self.next = self.sym = self.onext = self.lnext = None
        self.org = self.lface = self.region = None
        self.winding = 0
        self.first = first

    dst = property(lambda e: e.sym.org)
    rface = property(lambda e: e.sym.lface)
    oprev = property(lambda e: e.sym.lnext)
    lprev = property(lambda e: e.onext.sym)
    dprev = property(lambda e: e.lnext.sym)
    rprev = property(lambda e: e.sym.onext)
    dnext = property(lambda e: e.sym.onext.sym)


def _new_pair(before):
    """Two half-edges forming their own loop, put in the edge list before `before`."""
    e, es = _Edge(True), _Edge(False)
    if not before.first:
        before = before.sym
    prev = before.sym.next
    es.next = prev
    prev.sym.next = e
    e.next = before
    before.sym.next = es
    e.sym, es.sym = es, e
    e.onext, e.lnext = e, es
    es.onext, es.lnext = es, e
    return e


def _swap_onext(a, b):
    an, bn = a.onext, b.onext
    an.sym.lnext = b
    bn.sym.lnext = a
    a.onext, b.onext = bn, an


def _link(node, before):
    """Insert a vertex or face into its circular list just before `before`."""
    prev = before.prev
    node.prev, node.next = prev, before
    prev.next = before.prev = node


def _unlink(node):
    node.next.prev = node.prev
    node.prev.next = node.next


def _new_vertex(edge, before):
    v = _Vertex()
    _link(v, before)
    v.edge = edge
    e = edge
    while True:
        e.org = v
        e = e.onext
        if e is edge:
            return v


def _new_face(edge, before):
    f = _Face()
    _link(f, before)
    f.edge = edge
    f.inside = before.inside
    e = edge
    while True:
        e.lface = f
        e = e.lnext
        if e is edge:
            return f


def _kill_edge(e):
    if not e.first:
        e = e.sym
    nxt, prev = e.next, e.sym.next
    nxt.sym.next = prev
    prev.sym.next = nxt


def _kill_vertex(v, new_org):
    e = start = v.edge
    while True:
        e.org = new_org
        e = e.onext
        if e is start:
            break
    _unlink(v)


def _kill_face(f, new_face):
    e = start = f.edge
    while True:
        e.lface = new_face
        e = e.lnext
        if e is start:
            break
    _unlink(f)


class _Mesh:
    def __init__(self):
        self.vhead = _Vertex()
        self.fhead = _Face()
        self.ehead = _Edge(True)
        hs = _Edge(False)
        self.ehead.sym, hs.sym = hs, self.ehead
        self.ehead.next, hs.next = self.ehead, hs

    def make_edge(self):
        e = _new_pair(self.ehead)
        _new_vertex(e, self.vhead)
        _new_vertex(e.sym, self.vhead)
        _new_face(e, self.fhead)
        return e

    def faces(self):
        f = self.fhead.next
        while f is not self.fhead:
            nxt = f.next        # taken first: the caller may split f
            yield f
            f = nxt


def _splice(e_org, e_dst):
    """Exchange e_org.onext and e_dst.onext, joining or splitting vertices and loops."""
    if e_org is e_dst:
        return
    joined_vertices = e_dst.org is not e_org.org
    if joined_vertices:
        _kill_vertex(e_dst.org, e_org.org)
    joined_loops = e_dst.lface is not e_org.lface
    if joined_loops:
        _kill_face(e_dst.lface, e_org.lface)
    _swap_onext(e_dst, e_org)
    if not joined_vertices:
        _new_vertex(e_dst, e_org.org)
        e_org.org.edge = e_org
    if not joined_loops:
        _new_face(e_dst, e_org.lface)
        e_org.lface.edge = e_org


def _delete(e_del):
    """Remove an edge, joining its two loops or splitting one; lone vertices go too."""
    e_sym = e_del.sym
    joined_loops = e_del.lface is not e_del.sym.lface
    if joined_loops:
        _kill_face(e_del.lface, e_del.sym.lface)
    if e_del.onext is e_del:
        _kill_vertex(e_del.org, None)
    else:
        e_del.sym.lface.edge = e_del.sym.lnext
        e_del.org.edge = e_del.onext
        _swap_onext(e_del, e_del.sym.lnext)
        if not joined_loops:
            _new_face(e_del, e_del.lface)
    if e_sym.onext is e_sym:
        _kill_vertex(e_sym.org, None)
        _kill_face(e_sym.lface, None)
    else:
        e_del.lface.edge = e_sym.sym.lnext
        e_sym.org.edge = e_sym.onext
        _swap_onext(e_sym, e_sym.sym.lnext)
    _kill_edge(e_del)


def _add_edge_vertex(e_org):
    """A new edge after e_org around its left face, ending at a new vertex."""
    e = _new_pair(e_org)
    _swap_onext(e, e_org.lnext)
    e.org = e_org.sym.org
    _new_vertex(e.sym, e.org)
    e.lface = e.sym.lface = e_org.lface
    return e


def _split_edge(e_org):
    """Split e_org in two at a new vertex; returns the second half (e_org.lnext)."""
    e = _add_edge_vertex(e_org).sym
    _swap_onext(e_org.sym, e_org.sym.sym.lnext)
    _swap_onext(e_org.sym, e)
    e_org.sym.org = e.org
    e.sym.org.edge = e.sym
    e.sym.lface = e_org.sym.lface
    e.winding = e_org.winding
    e.sym.winding = e_org.sym.winding
    return e


def _connect(e_org, e_dst):
    """A new edge from e_org.sym.org to e_dst.org, splitting a loop or joining two."""
    e = _new_pair(e_org)
    es = e.sym
    joined_loops = e_dst.lface is not e_org.lface
    if joined_loops:
        _kill_face(e_dst.lface, e_org.lface)
    _swap_onext(e, e_org.lnext)
    _swap_onext(es, e_dst)
    e.org = e_org.sym.org
    es.org = e_dst.org
    e.lface = es.lface = e_org.lface
    e_org.lface.edge = es
    if not joined_loops:
        _new_face(e, e_org.lface)
    return e


# ---- geometry on the sweep plane (s, t), in libtess's order of operations --------------------

def _leq(u, v):
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def _trans_leq(u, v):
    return u.t < v.t or (u.t == v.t and u.s <= v.s)


def _eq(u, v):
    return u.s == v.s and u.t == v.t


def _eval(us, ut, vs, vt, ws, wt):
    gl, gr = vs - us, ws - vs
    if gl + gr > 0:
        if gl < gr:
            return (vt - ut) + (ut - wt) * (gl / (gl + gr))
        return (vt - wt) + (wt - ut) * (gr / (gl + gr))
    return 0


def _sign(us, ut, vs, vt, ws, wt):
    gl, gr = vs - us, ws - vs
    if gl + gr > 0:
        return (vt - wt) * gl + (vt - ut) * gr
    return 0


def _edge_eval(u, v, w):
    """The t distance of v above the edge uw, at v's s (u <= v <= w)."""
    return _eval(u.s, u.t, v.s, v.t, w.s, w.t)


def _edge_sign(u, v, w):
    return _sign(u.s, u.t, v.s, v.t, w.s, w.t)


def _trans_eval(u, v, w):
    return _eval(u.t, u.s, v.t, v.s, w.t, w.s)


def _trans_sign(u, v, w):
    return _sign(u.t, u.s, v.t, v.s, w.t, w.s)


def _goes_left(e):
    return _leq(e.sym.org, e.org)


def _goes_right(e):
    return _leq(e.org, e.sym.org)


def _interpolate(a, x, b, y):
    a = 0 if a < 0 else a
    b = 0 if b < 0 else b
    if a <= b:
        if b == 0:
            return (x + y) / 2
        return x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


def _intersect_axis(o1, d1, o2, d2, leq, ev, sg, coord):
    if not leq(o1, d1):
        o1, d1 = d1, o1
    if not leq(o2, d2):
        o2, d2 = d2, o2
    if not leq(o1, o2):
        o1, o2, d1, d2 = o2, o1, d2, d1
    if not leq(o2, d1):
        return (coord(o2) + coord(d1)) / 2     # no real overlap: the best guess
    if leq(d1, d2):
        z1, z2 = ev(o1, o2, d1), ev(o2, d1, d2)
        far = d1
    else:
        z1, z2 = sg(o1, o2, d1), -sg(o1, d2, d1)
        far = d2
    if z1 + z2 < 0:
        z1, z2 = -z1, -z2
    return _interpolate(z1, coord(o2), z2, coord(far))


def _intersect(o1, d1, o2, d2, v):
    """Where edges o1-d1 and o2-d2 cross, within both bounding boxes, into v.s, v.t."""
    v.s = _intersect_axis(o1, d1, o2, d2, _leq, _edge_eval, _edge_sign, lambda p: p.s)
    v.t = _intersect_axis(o1, d1, o2, d2, _trans_leq, _trans_eval, _trans_sign, lambda p: p.t)


# ---- the event queue: libtess's sorted array (its own quicksort) beside a binary heap -------

class _Heap:
    def __init__(self):
        self.nodes = [0, 1]         # heap position -> handle
        self.keys = [None, None]    # handle -> vertex
        self.pos = [0, 0]           # handle -> heap position (a free-list link when free)
        self.size = 0
        self.free = 0

    def _down(self, curr):
        n, k, size = self.nodes, self.keys, self.size
        h = n[curr]
        while True:
            child = curr << 1
            if child < size and _leq(k[n[child + 1]], k[n[child]]):
                child += 1
            if child > size or _leq(k[h], k[n[child]]):
                n[curr] = h
                self.pos[h] = curr
                return
            n[curr] = n[child]
            self.pos[n[child]] = curr
            curr = child

    def _up(self, curr):
        n, k = self.nodes, self.keys
        h = n[curr]
        while True:
            parent = curr >> 1
            hp = n[parent]
            if parent == 0 or _leq(k[hp], k[h]):
                n[curr] = h
                self.pos[h] = curr
                return
            n[curr] = hp
            self.pos[hp] = curr
            curr = parent

    def insert(self, key):
        self.size += 1
        curr = self.size
        while len(self.nodes) <= curr + 1:
            self.nodes.append(0)
        if self.free == 0:
            h = curr
            while len(self.keys) <= h:
                self.keys.append(None)
                self.pos.append(0)
        else:
            h = self.free
            self.free = self.pos[h]
        self.nodes[curr] = h
        self.pos[h] = curr
        self.keys[h] = key
        self._up(curr)
        return h

    def minimum(self):
        return self.keys[self.nodes[1]] if self.size else None

    def extract_min(self):
        if not self.size:
            return None
        n = self.nodes
        hmin = n[1]
        key = self.keys[hmin]
        n[1] = n[self.size]
        self.pos[n[1]] = 1
        self.keys[hmin] = None
        self.pos[hmin] = self.free
        self.free = hmin
        self.size -= 1
        if self.size > 0:
            self._down(1)
        return key

    def delete(self, h):
        n, k = self.nodes, self.keys
        curr = self.pos[h]
        n[curr] = n[self.size]
        self.pos[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or _leq(k[n[curr >> 1]], k[n[curr]]):
                self._down(curr)
            else:
                self._up(curr)
        k[h] = None
        self.pos[h] = self.free
        self.free = h


class _EventQueue:
    """The vertices in sweep order.  The initial ones are sorted once (handles < 0);
    intersections found later go into the heap (handles > 0)."""

    def __init__(self, vertices):
        self.keys = list(vertices)
        self.heap = _Heap()
        for i, v in enumerate(self.keys):
            v.handle = -(i + 1)
        self.order = self._sorted()
        self.size = len(self.order)

    def _sorted(self):
        """Indices of keys in decreasing order, by libtess's randomized quicksort (its seed
        and its insertion sort of short runs), so equal vertices come out as they do there."""
        keys = self.keys
        st = [(v.s, v.t) for v in keys]
        if len(set(st)) == len(st) and not any(x != x or y != y for x, y in st):
            # no two vertices equal (nor -0.0 and 0.0) and no NaN: one order sorts them
            return sorted(range(len(st)), key=st.__getitem__, reverse=True)
        order = list(range(len(keys)))
        gt = lambda a, b: not _leq(keys[a], keys[b])
        lt = lambda a, b: not _leq(keys[b], keys[a])
        seed = 2016473283
        stack = [(0, len(order) - 1)]
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & 0xFFFFFFFFFFFFFFFF
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                i, j = p - 1, r + 1
                while True:
                    i += 1
                    while gt(order[i], piv):
                        i += 1
                    j -= 1
                    while lt(order[j], piv):
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if i >= j:
                        break
                order[i], order[j] = order[j], order[i]
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):
                piv = order[i]
                j = i
                while j > p and lt(order[j - 1], piv):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        return order

    def _trim(self):
        while self.size > 0 and self.keys[self.order[self.size - 1]] is None:
            self.size -= 1

    def _sort_min(self):
        return self.keys[self.order[self.size - 1]]

    def minimum(self):
        if self.size == 0:
            return self.heap.minimum()
        smin = self._sort_min()
        hmin = self.heap.minimum()
        if hmin is not None and _leq(hmin, smin):
            return hmin
        return smin

    def extract_min(self):
        if self.size == 0:
            return self.heap.extract_min()
        smin = self._sort_min()
        hmin = self.heap.minimum()
        if hmin is not None and _leq(hmin, smin):
            return self.heap.extract_min()
        self.size -= 1
        self._trim()
        return smin

    def insert(self, v):
        return self.heap.insert(v)

    def delete(self, h):
        if h >= 0:
            self.heap.delete(h)
            return
        self.keys[-(h + 1)] = None
        self._trim()


# ---- the sweep (libtess's sweep.c semantics) --------------------------------------------------

class _Node:
    """A node of the sorted list of edges crossing the sweep line."""
    __slots__ = ("key", "next", "prev")

    def __init__(self, key):
        self.key = key
        self.next = self.prev = self


class _Region:
    """The region between an edge crossing the sweep line and the one below it."""
    __slots__ = ("up", "node", "winding", "inside", "sentinel", "dirty", "fix")

    def __init__(self, up):
        self.up = up
        self.node = None
        self.winding = 0
        self.inside = self.sentinel = self.dirty = self.fix = False

    below = property(lambda r: r.node.prev.key)
    above = property(lambda r: r.node.next.key)


_SENTINEL = 4 * MAX_COORD


def _inside(rule, n):
    if rule == WINDING_ODD:
        return bool(n & 1)
    if rule == WINDING_NONZERO:
        return n != 0
    if rule == WINDING_POSITIVE:
        return n > 0
    if rule == WINDING_NEGATIVE:
        return n < 0
    return n >= 2 or n <= -2


def _add_winding(dst, src):
    dst.winding += src.winding
    dst.sym.winding += src.sym.winding


class _Sweep:
    def __init__(self, tess, mesh):
        self.tess = tess
        self.mesh = mesh
        self.rule = tess.winding_rule
        self.head = _Node(None)
        self.event = None

    # -- the edge list, ordered by where the edges cross the sweep line at self.event
    def edge_leq(self, r1, r2):
        ev = self.event
        e1, e2 = r1.up, r2.up
        if e1.sym.org is ev:
            if e2.sym.org is ev:
                # both start at the event: order by slope
                if _leq(e1.org, e2.org):
                    return _edge_sign(e2.sym.org, e1.org, e2.org) <= 0
                return _edge_sign(e1.sym.org, e2.org, e1.org) >= 0
            return _edge_sign(e2.sym.org, ev, e2.org) <= 0
        if e2.sym.org is ev:
            return _edge_sign(e1.sym.org, ev, e1.org) >= 0
        return _edge_eval(e1.sym.org, ev, e1.org) >= _edge_eval(e2.sym.org, ev, e2.org)

    def insert_before(self, node, reg):
        while True:
            node = node.prev
            if node.key is None or self.edge_leq(node.key, reg):
                break
        new = _Node(reg)
        new.next = node.next
        node.next.prev = new
        new.prev = node
        node.next = new
        return new

    def search(self, reg):
        node = self.head
        while True:
            node = node.next
            if node.key is None or self.edge_leq(reg, node.key):
                return node

    def delete_region(self, reg):
        reg.up.region = None
        reg.node.next.prev = reg.node.prev
        reg.node.prev.next = reg.node.next

    def add_region_below(self, above, e_up):
        reg = _Region(e_up)
        reg.node = self.insert_before(above.node, reg)
        e_up.region = reg
        return reg

    def fix_upper_edge(self, reg, new_edge):
        _delete(reg.up)
        reg.fix = False
        reg.up = new_edge
        new_edge.region = reg

    def top_left_region(self, reg):
        org = reg.up.org
        while True:
            reg = reg.above
            if reg.up.org is not org:
                break
        if reg.fix:
            e = _connect(reg.below.up.sym, reg.up.lnext)
            self.fix_upper_edge(reg, e)
            reg = reg.above
        return reg

    @staticmethod
    def top_right_region(reg):
        dst = reg.up.sym.org
        while True:
            reg = reg.above
            if reg.up.sym.org is not dst:
                return reg

    def compute_winding(self, reg):
        reg.winding = reg.above.winding + reg.up.winding
        reg.inside = _inside(self.rule, reg.winding)

    def finish_region(self, reg):
        e = reg.up
        f = e.lface
        f.inside = reg.inside
        f.edge = e
        self.delete_region(reg)

    def finish_left_regions(self, first, last):
        """Close the regions between left-going edges of the event, from `first` down
        to the one above `last` (or as far as they share the origin), relinking the
        mesh to the list's order."""
        prev_reg = first
        e_prev = first.up
        while prev_reg is not last:
            prev_reg.fix = False
            reg = prev_reg.below
            e = reg.up
            if e.org is not e_prev.org:
                if not reg.fix:
                    self.finish_region(prev_reg)
                    break
                e = _connect(e_prev.onext.sym, e.sym)
                self.fix_upper_edge(reg, e)
            if e_prev.onext is not e:
                _splice(e.sym.lnext, e)
                _splice(e_prev, e)
            self.finish_region(prev_reg)
            e_prev = reg.up
            prev_reg = reg
        return e_prev

    def add_right_edges(self, reg_up, e_first, e_last, e_top_left, clean_up):
        """Put the right-going edges of one vertex (CCW from e_first to before e_last)
        into the list, with their winding numbers."""
        e = e_first
        while True:
            self.add_region_below(reg_up, e.sym)
            e = e.onext
            if e is e_last:
                break
        if e_top_left is None:
            e_top_left = reg_up.below.up.sym.onext
        prev_reg, e_prev = reg_up, e_top_left
        first_time = True
        while True:
            reg = prev_reg.below
            e = reg.up.sym
            if e.org is not e_prev.org:
                break
            if e.onext is not e_prev:
                _splice(e.sym.lnext, e)
                _splice(e_prev.sym.lnext, e)
            reg.winding = prev_reg.winding - e.winding
            reg.inside = _inside(self.rule, reg.winding)
            prev_reg.dirty = True
            if not first_time and self.check_right_splice(prev_reg):
                _add_winding(e, e_prev)
                self.delete_region(prev_reg)
                _delete(e_prev)
            first_time = False
            prev_reg, e_prev = reg, e
        prev_reg.dirty = True
        if clean_up:
            self.walk_dirty_regions(prev_reg)

    # -- new vertex data through the combine callback
    def combine(self, v, data, weights, needed):
        coords = np.array(v.coords, dtype=np.float64)
        v.data = NULL
        out = self.tess.call_combine(coords, data, weights)
        if out is not NULL:
            v.data = out
        elif not needed:
            v.data = data[0]
        elif not self.tess.fatal:
            self.tess.error(NEED_COMBINE_CALLBACK)
            self.tess.fatal = True

    def merge_vertices(self, e1, e2):
        """Two vertices at the same place become e1.org."""
        data = [e1.org.data, e2.org.data, NULL, NULL]
        self.combine(e1.org, data, [0.5, 0.5, 0.0, 0.0], False)
        _splice(e1, e2)

    @staticmethod
    def _weights(isect, org, dst):
        t1 = abs(org.s - isect.s) + abs(org.t - isect.t)
        t2 = abs(dst.s - isect.s) + abs(dst.t - isect.t)
        total = t1 + t2
        w0 = _f32(0.5 * t2 / total) if total else float("nan")
        w1 = _f32(0.5 * t1 / total) if total else float("nan")
        c, oc, dc = isect.coords, org.coords, dst.coords
        for i in range(3):
            c[i] += w0 * oc[i] + w1 * dc[i]
        return [w0, w1]

    def intersect_data(self, isect, org_up, dst_up, org_lo, dst_lo):
        data = [org_up.data, dst_up.data, org_lo.data, dst_lo.data]
        isect.coords = [0.0, 0.0, 0.0]
        weights = self._weights(isect, org_up, dst_up) + self._weights(isect, org_lo, dst_lo)
        self.combine(isect, data, weights, True)

    # -- keeping the list's order valid where edges meet or cross
    def check_right_splice(self, reg_up):
        reg_lo = reg_up.below
        e_up, e_lo = reg_up.up, reg_lo.up
        if _leq(e_up.org, e_lo.org):
            if _edge_sign(e_lo.sym.org, e_up.org, e_lo.org) > 0:
                return False
            if not _eq(e_up.org, e_lo.org):
                _split_edge(e_lo.sym)
                _splice(e_up, e_lo.sym.lnext)
                reg_up.dirty = reg_lo.dirty = True
            elif e_up.org is not e_lo.org:
                self.pq.delete(e_up.org.handle)
                self.merge_vertices(e_lo.sym.lnext, e_up)
        else:
            if _edge_sign(e_up.sym.org, e_lo.org, e_up.org) < 0:
                return False
            reg_up.above.dirty = reg_up.dirty = True
            _split_edge(e_up.sym)
            _splice(e_lo.sym.lnext, e_up)
        return True

    @staticmethod
    def check_left_splice(reg_up):
        reg_lo = reg_up.below
        e_up, e_lo = reg_up.up, reg_lo.up
        if _leq(e_up.sym.org, e_lo.sym.org):
            if _edge_sign(e_up.sym.org, e_lo.sym.org, e_up.org) < 0:
                return False
            reg_up.above.dirty = reg_up.dirty = True
            e = _split_edge(e_up)
            _splice(e_lo.sym, e)
            e.lface.inside = reg_up.inside
        else:
            if _edge_sign(e_lo.sym.org, e_up.sym.org, e_lo.org) > 0:
                return False
            reg_up.dirty = reg_lo.dirty = True
            e = _split_edge(e_lo)
            _splice(e_up.lnext, e_lo.sym)
            e.sym.lface.inside = reg_up.inside
        return True

    def check_intersect(self, reg_up):
        """Split the edges above and below reg_up where they cross.  True when that
        re-entered add_right_edges (then every dirty region has been walked)."""
        ev = self.event
        reg_lo = reg_up.below
        e_up, e_lo = reg_up.up, reg_lo.up
        org_up, org_lo, dst_up, dst_lo = e_up.org, e_lo.org, e_up.sym.org, e_lo.sym.org
        if org_up is org_lo:
            return False
        t_min_up = org_up.t if org_up.t <= dst_up.t else dst_up.t
        t_max_lo = org_lo.t if org_lo.t >= dst_lo.t else dst_lo.t
        if t_min_up > t_max_lo:
            return False
        if _leq(org_up, org_lo):
            if _edge_sign(dst_lo, org_up, org_lo) > 0:
                return False
        elif _edge_sign(dst_up, org_lo, org_up) < 0:
            return False

        isect = _Vertex()
        _intersect(dst_up, org_up, dst_lo, org_lo, isect)
        if _leq(isect, ev):
            isect.s, isect.t = ev.s, ev.t
        org_min = org_up if _leq(org_up, org_lo) else org_lo
        if _leq(org_min, isect):
            isect.s, isect.t = org_min.s, org_min.t
        if _eq(isect, org_up) or _eq(isect, org_lo):
            self.check_right_splice(reg_up)
            return False

        if ((not _eq(dst_up, ev) and _edge_sign(dst_up, ev, isect) >= 0)
                or (not _eq(dst_lo, ev) and _edge_sign(dst_lo, ev, isect) <= 0)):
            # rounding put the crossing on the wrong side of the event
            if dst_lo is ev:
                _split_edge(e_up.sym)
                _splice(e_lo.sym, e_up)
                reg_up = self.top_left_region(reg_up)
                e_up = reg_up.below.up
                self.finish_left_regions(reg_up.below, reg_lo)
                self.add_right_edges(reg_up, e_up.sym.lnext, e_up, e_up, True)
                return True
            if dst_up is ev:
                _split_edge(e_lo.sym)
                _splice(e_up.lnext, e_lo.sym.lnext)
                reg_lo = reg_up
                reg_up = self.top_right_region(reg_up)
                e = reg_up.below.up.sym.onext
                reg_lo.up = e_lo.sym.lnext
                e_lo = self.finish_left_regions(reg_lo, None)
                self.add_right_edges(reg_up, e_lo.onext, e_up.sym.onext, e, True)
                return True
            if _edge_sign(dst_up, ev, isect) >= 0:
                reg_up.above.dirty = reg_up.dirty = True
                _split_edge(e_up.sym)
                e_up.org.s, e_up.org.t = ev.s, ev.t
            if _edge_sign(dst_lo, ev, isect) <= 0:
                reg_up.dirty = reg_lo.dirty = True
                _split_edge(e_lo.sym)
                e_lo.org.s, e_lo.org.t = ev.s, ev.t
            return False        # connect_right_vertex finishes the job

        _split_edge(e_up.sym)
        _split_edge(e_lo.sym)
        _splice(e_lo.sym.lnext, e_up)
        v = e_up.org
        v.s, v.t = isect.s, isect.t
        v.handle = self.pq.insert(v)
        self.intersect_data(v, org_up, dst_up, org_lo, dst_lo)
        reg_up.above.dirty = reg_up.dirty = reg_lo.dirty = True
        return False

    def walk_dirty_regions(self, reg_up):
        reg_lo = reg_up.below
        while True:
            while reg_lo.dirty:         # start from the lowest dirty region
                reg_up = reg_lo
                reg_lo = reg_lo.below
            if not reg_up.dirty:
                reg_lo = reg_up
                reg_up = reg_up.above
                if reg_up is None or not reg_up.dirty:
                    return
            reg_up.dirty = False
            e_up, e_lo = reg_up.up, reg_lo.up
            if e_up.sym.org is not e_lo.sym.org and self.check_left_splice(reg_up):
                if reg_lo.fix:
                    self.delete_region(reg_lo)
                    _delete(e_lo)
                    reg_lo = reg_up.below
                    e_lo = reg_lo.up
                elif reg_up.fix:
                    self.delete_region(reg_up)
                    _delete(e_up)
                    reg_up = reg_lo.above
                    e_up = reg_up.up
            if e_up.org is not e_lo.org:
                if (e_up.sym.org is not e_lo.sym.org and not reg_up.fix and not reg_lo.fix
                        and (e_up.sym.org is self.event or e_lo.sym.org is self.event)):
                    if self.check_intersect(reg_up):
                        return
                else:
                    self.check_right_splice(reg_up)
            if e_up.org is e_lo.org and e_up.sym.org is e_lo.sym.org:
                # a loop of two edges: drop one
                _add_winding(e_lo, e_up)
                self.delete_region(reg_up)
                _delete(e_up)
                reg_up = reg_lo.above

    def connect_right_vertex(self, reg_up, e_bottom_left):
        """The event has only left-going edges: give it a temporary right-going edge."""
        e_top_left = e_bottom_left.onext
        reg_lo = reg_up.below
        e_up, e_lo = reg_up.up, reg_lo.up
        degenerate = False
        if e_up.sym.org is not e_lo.sym.org:
            self.check_intersect(reg_up)
        if _eq(e_up.org, self.event):
            _splice(e_top_left.sym.lnext, e_up)
            reg_up = self.top_left_region(reg_up)
            e_top_left = reg_up.below.up
            self.finish_left_regions(reg_up.below, reg_lo)
            degenerate = True
        if _eq(e_lo.org, self.event):
            _splice(e_bottom_left, e_lo.sym.lnext)
            e_bottom_left = self.finish_left_regions(reg_lo, None)
            degenerate = True
        if degenerate:
            self.add_right_edges(reg_up, e_bottom_left.onext, e_top_left, e_top_left, True)
            return
        e_new = e_lo.sym.lnext if _leq(e_lo.org, e_up.org) else e_up
        e_new = _connect(e_bottom_left.onext.sym, e_new)
        self.add_right_edges(reg_up, e_new, e_new.onext, e_new.onext, False)
        e_new.sym.region.fix = True
        self.walk_dirty_regions(reg_up)

    def connect_left_degenerate(self, reg_up, v):
        """The event lies on an edge (or vertex) already in the list."""
        e = reg_up.up
        if _eq(e.org, v):
            self.merge_vertices(e, v.edge)
            return
        if not _eq(e.sym.org, v):
            _split_edge(e.sym)
            if reg_up.fix:
                _delete(e.onext)
                reg_up.fix = False
            _splice(v.edge, e)
            self.sweep_event(v)
            return
        reg_up = self.top_right_region(reg_up)
        reg = reg_up.below
        e_top_right = reg.up.sym
        e_top_left = e_last = e_top_right.onext
        if reg.fix:
            self.delete_region(reg)
            _delete(e_top_right)
            e_top_right = e_top_left.sym.lnext
        _splice(v.edge, e_top_right)
        if not _goes_left(e_top_left):
            e_top_left = None
        self.add_right_edges(reg_up, e_top_right.onext, e_last, e_top_left, True)

    def connect_left_vertex(self, v):
        """The event has only right-going edges."""
        probe = _Region(v.edge.sym)
        reg_up = self.search(probe).key
        reg_lo = reg_up.below
        e_up, e_lo = reg_up.up, reg_lo.up
        if _edge_sign(e_up.sym.org, v, e_up.org) == 0:
            self.connect_left_degenerate(reg_up, v)
            return
        reg = reg_up if _leq(e_lo.sym.org, e_up.sym.org) else reg_lo
        if reg_up.inside or reg.fix:
            if reg is reg_up:
                e_new = _connect(v.edge.sym, e_up.lnext)
            else:
                e_new = _connect(e_lo.sym.onext.sym, v.edge).sym
            if reg.fix:
                self.fix_upper_edge(reg, e_new)
            else:
                self.compute_winding(self.add_region_below(reg_up, e_new))
            self.sweep_event(v)
        else:
            self.add_right_edges(reg_up, v.edge, v.edge, None, True)

    def sweep_event(self, v):
        self.event = v
        e = v.edge
        while e.region is None:
            e = e.onext
            if e is v.edge:
                self.connect_left_vertex(v)
                return
        reg_up = self.top_left_region(e.region)
        reg = reg_up.below
        e_top_left = reg.up
        e_bottom_left = self.finish_left_regions(reg, None)
        if e_bottom_left.onext is e_top_left:
            self.connect_right_vertex(reg_up, e_bottom_left)
        else:
            self.add_right_edges(reg_up, e_bottom_left.onext, e_top_left, e_top_left, True)

    def add_sentinel(self, t):
        e = self.mesh.make_edge()
        e.org.s, e.org.t = _SENTINEL, t
        e.sym.org.s, e.sym.org.t = -_SENTINEL, t
        self.event = e.sym.org
        reg = _Region(e)
        reg.sentinel = True
        reg.node = self.insert_before(self.head, reg)

    def remove_degenerate_edges(self):
        """Zero-length edges, and contours of fewer than three edges."""
        head = self.mesh.ehead
        e = head.next
        while e is not head:
            e_next = e.next
            e_lnext = e.lnext
            if _eq(e.org, e.sym.org) and e.lnext.lnext is not e:
                self.merge_vertices(e_lnext, e)
                _delete(e)
                e = e_lnext
                e_lnext = e.lnext
            if e_lnext.lnext is e:
                if e_lnext is not e:
                    if e_lnext is e_next or e_lnext is e_next.sym:
                        e_next = e_next.next
                    _delete(e_lnext)
                if e is e_next or e is e_next.sym:
                    e_next = e_next.next
                _delete(e)
            e = e_next

    def remove_degenerate_faces(self):
        for f in self.mesh.faces():
            e = f.edge
            if e.lnext.lnext is e:
                _add_winding(e.onext, e)
                _delete(e)

    def run(self):
        """Split the plane into monotone regions marked inside or outside."""
        self.remove_degenerate_edges()
        vertices = []
        v = self.mesh.vhead.next
        while v is not self.mesh.vhead:
            vertices.append(v)
            v = v.next
        self.pq = _EventQueue(vertices)
        self.add_sentinel(-_SENTINEL)
        self.add_sentinel(_SENTINEL)
        while True:
            v = self.pq.extract_min()
            if v is None:
                break
            while True:         # all vertices at one place become one event
                nxt = self.pq.minimum()
                if nxt is None or not _eq(nxt, v):
                    break
                nxt = self.pq.extract_min()
                self.merge_vertices(v.edge, nxt.edge)
            self.sweep_event(v)
        while self.head.next.key is not None:
            self.delete_region(self.head.next.key)
        self.remove_degenerate_faces()


# ---- projection onto the polygon's plane (normal.c) ---------------------------------------

def _long_axis(v):
    i = 1 if abs(v[1]) > abs(v[0]) else 0
    return 2 if abs(v[2]) > abs(v[i]) else i


def _vertices(mesh):
    v = mesh.vhead.next
    while v is not mesh.vhead:
        yield v
        v = v.next


def _mesh_normal(mesh):
    """The normal of the largest triangle with the two vertices farthest apart on
    the longest axis of the bounding box."""
    lo, hi = [2 * MAX_COORD] * 3, [-2 * MAX_COORD] * 3
    lo_v, hi_v = [None] * 3, [None] * 3
    for v in _vertices(mesh):
        for i in range(3):
            c = v.coords[i]
            if c < lo[i]:
                lo[i], lo_v[i] = c, v
            if c > hi[i]:
                hi[i], hi_v[i] = c, v
    i = 1 if hi[1] - lo[1] > hi[0] - lo[0] else 0
    if hi[2] - lo[2] > hi[i] - lo[i]:
        i = 2
    if lo[i] >= hi[i]:
        return [0.0, 0.0, 1.0]          # all vertices at one place
    v1, v2 = lo_v[i], hi_v[i]
    d1 = [v1.coords[k] - v2.coords[k] for k in range(3)]
    best, norm = 0, None
    for v in _vertices(mesh):
        d2 = [v.coords[k] - v2.coords[k] for k in range(3)]
        n = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]]
        len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
        if len2 > best:
            best, norm = len2, n
    if best <= 0:                       # all on one line
        norm = [0.0, 0.0, 0.0]
        norm[_long_axis(d1)] = 1.0
    return norm


def _project(tess, mesh):
    norm = list(tess.normal)
    computed = norm[0] == 0 and norm[1] == 0 and norm[2] == 0
    if computed:
        norm = _mesh_normal(mesh)
    i = _long_axis(norm)
    s_unit, t_unit = [0.0] * 3, [0.0] * 3
    s_unit[(i + 1) % 3] = 1.0
    t_unit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    t_unit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    for v in _vertices(mesh):
        c = v.coords
        v.s = c[0] * s_unit[0] + c[1] * s_unit[1] + c[2] * s_unit[2]
        v.t = c[0] * t_unit[0] + c[1] * t_unit[1] + c[2] * t_unit[2]
    if computed:
        # orient so that the contours' signed area is not negative
        area = 0
        for f in mesh.faces():
            e = f.edge
            if e.winding <= 0:
                continue
            while True:
                area += (e.org.s - e.sym.org.s) * (e.org.t + e.sym.org.t)
                e = e.lnext
                if e is f.edge:
                    break
        if area < 0:
            for v in _vertices(mesh):
                v.t = -v.t


# ---- cutting the inside regions into triangles (tessmono.c) --------------------------------

def _tessellate_monotone(face):
    up = face.edge
    while _leq(up.sym.org, up.org):
        up = up.onext.sym
    while _leq(up.org, up.sym.org):
        up = up.lnext
    lo = up.onext.sym
    while up.lnext is not lo:
        if _leq(up.sym.org, lo.org):
            while lo.lnext is not up and (_goes_left(lo.lnext)
                                          or _edge_sign(lo.org, lo.sym.org, lo.lnext.sym.org) <= 0):
                lo = _connect(lo.lnext, lo).sym
            lo = lo.onext.sym
        else:
            while lo.lnext is not up and (_goes_right(up.onext.sym)
                                          or _edge_sign(up.sym.org, up.org, up.onext.sym.org) >= 0):
                up = _connect(up, up.onext.sym).sym
            up = up.lnext
    while lo.lnext.lnext is not up:     # a fan from the leftmost vertex
        lo = _connect(lo.lnext, lo).sym


def _keep_boundary(mesh):
    """Delete the edges between two inside or two outside regions."""
    e = mesh.ehead.next
    while e is not mesh.ehead:
        nxt = e.next
        if e.sym.lface.inside != e.lface.inside:
            e.winding = 1 if e.lface.inside else -1
        else:
            _delete(e)
        e = nxt


# ---- output as fans, strips and triangles (render.c) ---------------------------------------

def _marked(f):
    return not f.inside or f.marked


class _Trail:
    """Faces marked while measuring a fan or strip, unmarked afterwards."""

    def __init__(self):
        self.faces = []

    def add(self, f):
        f.marked = True
        self.faces.append(f)

    def free(self):
        for f in self.faces:
            f.marked = False


def _max_fan(e_orig):
    trail, size = _Trail(), 0
    e = e_orig
    while not _marked(e.lface):
        trail.add(e.lface)
        size += 1
        e = e.onext
    e = e_orig
    while not _marked(e.sym.lface):
        trail.add(e.sym.lface)
        size += 1
        e = e.sym.lnext
    trail.free()
    return size, e, "fan"


def _max_strip(e_orig):
    trail = _Trail()
    tail = head = 0
    e = e_orig
    while not _marked(e.lface):
        trail.add(e.lface)
        tail += 1
        e = e.lnext.sym
        if _marked(e.lface):
            break
        trail.add(e.lface)
        tail += 1
        e = e.onext
    e_tail = e
    e = e_orig
    while not _marked(e.sym.lface):
        trail.add(e.sym.lface)
        head += 1
        e = e.sym.lnext
        if _marked(e.sym.lface):
            break
        trail.add(e.sym.lface)
        head += 1
        e = e.sym.onext.sym
    e_head = e
    size = tail + head
    if tail % 2 == 0:
        start = e_tail.sym
    elif head % 2 == 0:
        start = e_head
    else:       # both odd: shorten one side, keeping e_orig's face
        size -= 1
        start = e_head.onext
    trail.free()
    return size, start, "strip"


class _Renderer:
    def __init__(self, tess):
        self.tess = tess
        self.lonely = []

    def mesh(self, mesh):
        for f in mesh.faces():
            f.marked = False
        for f in mesh.faces():
            if f.inside and not f.marked:
                self.group(f)
        if self.lonely:
            self.triangles()

    def group(self, f):
        """Render the largest fan or strip through f (only triangles with edge flags)."""
        e = f.edge
        best = (1, e, "triangle")
        if not self.tess.flag_boundary:
            for cand in (_max_fan(e), _max_fan(e.lnext), _max_fan(e.onext.sym),
                         _max_strip(e), _max_strip(e.lnext), _max_strip(e.onext.sym)):
                if cand[0] > best[0]:
                    best = cand
        size, start, kind = best
        if kind == "triangle":
            start.lface.marked = True
            self.lonely.append(start.lface)
        elif kind == "fan":
            self.fan(start)
        else:
            self.strip(start)

    def triangles(self):
        t = self.tess
        t.begin(_TRIANGLES)
        state = -1
        for f in reversed(self.lonely):     # libtess keeps them on a stack
            e = f.edge
            while True:
                if t.flag_boundary:
                    new = 0 if e.sym.lface.inside else 1
                    if new != state:
                        state = new
                        t.edge_flag(state)
                t.vertex(e.org.data)
                e = e.lnext
                if e is f.edge:
                    break
        t.end()
        self.lonely = []

    def fan(self, e):
        t = self.tess
        t.begin(_TRIANGLE_FAN)
        t.vertex(e.org.data)
        t.vertex(e.sym.org.data)
        while not _marked(e.lface):
            e.lface.marked = True
            e = e.onext
            t.vertex(e.sym.org.data)
        t.end()

    def strip(self, e):
        t = self.tess
        t.begin(_TRIANGLE_STRIP)
        t.vertex(e.org.data)
        t.vertex(e.sym.org.data)
        while not _marked(e.lface):
            e.lface.marked = True
            e = e.lnext.sym
            t.vertex(e.org.data)
            if _marked(e.lface):
                break
            e.lface.marked = True
            e = e.onext
            t.vertex(e.sym.org.data)
        t.end()

    def boundary(self, mesh):
        t = self.tess
        for f in mesh.faces():
            if f.inside:
                t.begin(_LINE_LOOP)
                e = f.edge
                while True:
                    t.vertex(e.org.data)
                    e = e.lnext
                    if e is f.edge:
                        break
                t.end()


def _fan_sign(cache, norm, check):
    """Sum of the fan's triangle normals (check False), or whether all of them
    face along norm: 1, against it: -1, all flat: 0, mixed: 2."""
    x0, y0, z0 = cache[0][0]
    xc, yc, zc = cache[1][0][0] - x0, cache[1][0][1] - y0, cache[1][0][2] - z0
    sign = 0
    for (x, y, z), _ in cache[2:]:
        xp, yp, zp = xc, yc, zc
        xc, yc, zc = x - x0, y - y0, z - z0
        n0, n1, n2 = yp * zc - zp * yc, zp * xc - xp * zc, xp * yc - yp * xc
        dot = n0 * norm[0] + n1 * norm[1] + n2 * norm[2]
        if not check:
            if dot >= 0:
                norm[0] += n0
                norm[1] += n1
                norm[2] += n2
            else:
                norm[0] -= n0
                norm[1] -= n1
                norm[2] -= n2
        elif dot != 0:
            if dot > 0:
                if sign < 0:
                    return 2
                sign = 1
            else:
                if sign > 0:
                    return 2
                sign = -1
    return sign


def _render_cache(tess):
    """libtess's fast path for one contour: a fan, when every fan triangle from the
    first vertex turns the same way.  False when it does not apply."""
    cache = tess.cache
    if len(cache) < 3:
        return True
    norm = list(tess.normal)
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        norm = [0.0, 0.0, 0.0]
        _fan_sign(cache, norm, False)
    sign = _fan_sign(cache, norm, True)
    if sign == 2:
        return False
    if sign == 0:
        return True
    rule = tess.winding_rule
    if (rule == WINDING_POSITIVE and sign < 0) or (rule == WINDING_NEGATIVE and sign > 0) \
            or rule == WINDING_ABS_GEQ_TWO:
        return True
    tess.begin(_LINE_LOOP if tess.boundary_only else _TRIANGLE_FAN if len(cache) > 3 else _TRIANGLES)
    tess.vertex(cache[0][1])
    for _, data in (cache[1:] if sign > 0 else cache[:0:-1]):
        tess.vertex(data)
    tess.end()
    return True


# ---- the trace cache: a polygon tessellated again replays its callbacks -------------------

TRACES = True               # replay the callbacks of a polygon tessellated before
TRACE_ITEMS = 20000         # vertices plus callbacks kept, all traces together (a few MB)
_traces = OrderedDict()     # key (_trace_key) -> _Trace, least recently used first
_trace_items = [0]
_BEGIN, _VERTEX, _END, _FLAG, _ERROR, _COMBINE = range(6)


def _trace_key(tess, inputs):
    """Everything end_polygon's callbacks depend on: each vertex's coordinates (their
    bits) and data (by identity), the contours, the properties, which callbacks are set."""
    coords = [x for e in inputs if e is not None for x in e[0]]
    return (struct.pack(f"{len(coords)}d", *coords),
            tuple(-1 if e is None else id(e[1]) for e in inputs),
            tess.winding_rule, tess.boundary_only, tess.flag_boundary, tess.tolerance,
            struct.pack("3d", *tess.normal), frozenset(tess.callbacks))


class _Trace:
    """The callbacks one end_polygon made. Vertex data is (0, input data) or (1, k):
    what the k-th COMBINE returned, which a replay takes from its own k-th COMBINE."""

    def __init__(self, inputs):
        self.data = [e[1] for e in inputs if e is not None]     # keeps their ids taken
        self.inputs = {id(d) for d in self.data}
        self.events, self.results, self.combined = [], {}, []
        self.ok, self.fatal = True, False

    def ref(self, data):
        k = self.results.get(id(data))
        return (0, data) if k is None else (1, k)

    def combined_data(self, out):
        """A COMBINE's return value; one that is input data or returned before could
        not be told apart at replay: such a polygon is not kept."""
        if id(out) in self.inputs or id(out) in self.results:
            self.ok = False
        self.results[id(out)] = len(self.combined)
        self.combined.append(out)

    def replay(self, tess):
        new = []
        for ev in self.events:
            kind = ev[0]
            if kind == _VERTEX:
                tess.vertex(new[ev[2]] if ev[1] else ev[2])
            elif kind == _BEGIN:
                tess.begin(ev[1])
            elif kind == _END:
                tess.end()
            elif kind == _FLAG:
                tess.edge_flag(ev[1])
            elif kind == _ERROR:
                tess.error(ev[1])
            else:
                data = [new[d] if r else d for r, d in ev[2]]
                new.append(tess.call_combine(ev[1].copy(), data, ev[3]))
        tess.fatal = self.fatal


def _keep_trace(key, trace):
    trace.inputs = trace.results = trace.combined = None     # only recording needs them
    size = len(trace.data) + len(trace.events)
    if size > TRACE_ITEMS:
        return
    _traces[key] = trace
    _trace_items[0] += size
    while _trace_items[0] > TRACE_ITEMS:
        old = _traces.popitem(last=False)[1]
        _trace_items[0] -= len(old.data) + len(old.events)


# ---- the tessellator object and its API (tess.c) -------------------------------------------

_DORMANT, _IN_POLYGON, _IN_CONTOUR = range(3)
_RENDER_CALLBACKS = (TESS_BEGIN, TESS_END, TESS_VERTEX, TESS_EDGE_FLAG,
                     TESS_BEGIN_DATA, TESS_END_DATA, TESS_VERTEX_DATA, TESS_EDGE_FLAG_DATA)


def _client(x):
    return None if x is NULL else x


class Tessellator:
    """A GLUtesselator.  The polygon and vertex data are any Python objects; the
    callbacks get them back as PyOpenGL's GLU hands them over."""

    def __init__(self):
        self.state = _DORMANT
        self.normal = [0.0, 0.0, 0.0]
        self.tolerance = 0.0
        self.winding_rule = WINDING_ODD
        self.boundary_only = False
        self.flag_boundary = False
        self.callbacks = {}
        self.polygon_data = NULL
        self.mesh = None
        self.last_edge = None
        self.cache = []
        self.empty_cache = False
        self.fatal = False
        self.inputs = None      # this polygon's contours and vertices, for _trace_key
        self.trace = None       # the _Trace end_polygon is recording

    # -- calling the client, as PyOpenGL's wrappers call Python callbacks
    def _call(self, which, which_data, *args):
        fn = self.callbacks.get(which_data)
        if fn is not None:
            return fn(*args, _client(self.polygon_data))
        fn = self.callbacks.get(which)
        if fn is not None:
            return fn(*args)
        return None

    def begin(self, kind):
        if self.trace is not None:
            self.trace.events.append((_BEGIN, kind))
        self._call(TESS_BEGIN, TESS_BEGIN_DATA, kind)

    def end(self):
        if self.trace is not None:
            self.trace.events.append((_END,))
        self._call(TESS_END, TESS_END_DATA)

    def edge_flag(self, flag):
        if self.trace is not None:
            self.trace.events.append((_FLAG, flag))
        self._call(TESS_EDGE_FLAG, TESS_EDGE_FLAG_DATA, flag)

    def error(self, code):
        if self.trace is not None:
            self.trace.events.append((_ERROR, code))
        self._call(TESS_ERROR, TESS_ERROR_DATA, code)

    def vertex(self, data):
        if self.trace is not None:
            self.trace.events.append((_VERTEX,) + self.trace.ref(data))
        fn = self.callbacks.get(TESS_VERTEX_DATA)
        if fn is not None and self.polygon_data is not NULL:
            fn(_client(data), self.polygon_data)
        elif fn is not None:
            fn(_client(data))       # PyOpenGL drops a NULL polygon pointer here
        elif TESS_VERTEX in self.callbacks:
            self.callbacks[TESS_VERTEX](_client(data))

    def call_combine(self, coords, data, weights):
        """The client's new vertex data, or NULL with no combine callback."""
        if TESS_COMBINE not in self.callbacks and TESS_COMBINE_DATA not in self.callbacks:
            return NULL
        trace = self.trace
        if trace is not None:
            trace.events.append((_COMBINE, coords.copy(), [trace.ref(d) for d in data], list(weights)))
        w = np.array(weights, dtype=np.float32)
        out = self._call(TESS_COMBINE, TESS_COMBINE_DATA, coords, [_client(d) for d in data], w)
        if trace is not None:
            trace.combined_data(out)
        return out

    # -- the begin/end state machine: a missing call is reported and made up
    def require(self, state):
        while self.state != state:
            if self.state < state:
                if self.state == _DORMANT:
                    self.error(MISSING_BEGIN_POLYGON)
                    self.begin_polygon(NULL)
                else:
                    self.error(MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            elif self.state == _IN_CONTOUR:
                self.error(MISSING_END_CONTOUR)
                self.end_contour()
            else:
                self.error(MISSING_END_POLYGON)
                self.state, self.mesh, self.last_edge = _DORMANT, None, None

    def delete(self):
        self.require(_DORMANT)

    def set_property(self, which, value):
        value = float(value)
        if which == TESS_TOLERANCE:
            if 0.0 <= value <= 1.0:
                self.tolerance = value
                return
        elif which == TESS_WINDING_RULE:
            if math.isfinite(value) and value == int(value) and 0 <= value < 2 ** 32:
                if value in (WINDING_ODD, WINDING_NONZERO, WINDING_POSITIVE, WINDING_NEGATIVE,
                             WINDING_ABS_GEQ_TWO):
                    self.winding_rule = int(value)
                else:
                    # an integer that is no rule: libGLU's switch falls through to
                    # GLU_TESS_BOUNDARY_ONLY
                    self.boundary_only = value != 0
                return
        elif which == TESS_BOUNDARY_ONLY:
            self.boundary_only = value != 0
            return
        else:
            self.error(GLU_INVALID_ENUM)
            return
        self.error(GLU_INVALID_VALUE)

    def get_property(self, which):
        if which == TESS_TOLERANCE:
            return self.tolerance
        if which == TESS_WINDING_RULE:
            return float(self.winding_rule)
        if which == TESS_BOUNDARY_ONLY:
            return float(self.boundary_only)
        self.error(GLU_INVALID_ENUM)
        return 0.0

    def set_callback(self, which, fn):
        if which not in _CALLBACKS:
            raise ValueError(f"Don't have a registered callback type for {which!r}")
        if fn is not None and not callable(fn):
            raise TypeError(f"Require a callable callback, got:  {fn}")
        if fn is None:
            self.callbacks.pop(which, None)
        else:
            self.callbacks[which] = fn
        if which in (TESS_EDGE_FLAG, TESS_EDGE_FLAG_DATA):
            self.flag_boundary = fn is not None     # edge flags: separate triangles only

    # -- input
    def _add_vertex(self, coords, data):
        e = self.last_edge
        if e is None:
            e = self.mesh.make_edge()       # a loop of one vertex and one edge
            _splice(e, e.sym)
        else:
            _split_edge(e)
            e = e.lnext
        e.org.data = data
        e.org.coords = list(coords)
        e.winding = 1       # a CCW contour adds 1 to the winding inside it
        e.sym.winding = -1
        self.last_edge = e

    def _empty_cache(self):
        self.mesh = _Mesh()
        for coords, data in self.cache:
            self._add_vertex(coords, data)
        self.cache = []
        self.empty_cache = False

    def add_vertex(self, coords, data):
        self.require(_IN_CONTOUR)
        clamped, too_large = [], False
        for x in coords:
            if x < -MAX_COORD:
                x, too_large = -MAX_COORD, True
            if x > MAX_COORD:
                x, too_large = MAX_COORD, True
            clamped.append(x)
        if too_large:
            self.error(COORD_TOO_LARGE)
        if self.inputs is not None:
            self.inputs.append((clamped, data))     # into the mesh at end_polygon, if at all
        else:
            self._place(clamped, data)

    def _place(self, clamped, data):
        """A vertex into the first contour's cache or the mesh."""
        if self.empty_cache:
            self._empty_cache()
            self.last_edge = None
        if self.mesh is None:
            if len(self.cache) < _CACHE_SIZE:
                self.cache.append((clamped, data))
                return
            self._empty_cache()
        self._add_vertex(clamped, data)

    def begin_polygon(self, data):
        self.require(_DORMANT)
        self.state = _IN_POLYGON
        self.cache = []
        self.empty_cache = False
        self.mesh = None
        self.polygon_data = data
        self.inputs = [] if TRACES else None

    def begin_contour(self):
        self.require(_IN_POLYGON)
        self.state = _IN_CONTOUR
        if self.inputs is not None:
            self.inputs.append(None)
        else:
            self._new_contour()

    def _new_contour(self):
        self.last_edge = None
        if self.cache:
            # a later vertex moves the cached first contour into the mesh
            self.empty_cache = True

    def end_contour(self):
        self.require(_IN_CONTOUR)
        self.state = _IN_POLYGON

    def end_polygon(self):
        self.require(_IN_POLYGON)
        self.state = _DORMANT
        inputs, self.inputs = self.inputs, None
        key = None if inputs is None else _trace_key(self, inputs)
        trace = _traces.get(key) if key is not None else None
        try:
            if trace is not None:
                _traces.move_to_end(key)
                trace.replay(self)
                return
            if key is not None:
                self.trace = _Trace(inputs)
                self._build(inputs)
            self._tessellate()
            trace, self.trace = self.trace, None
            if trace is not None and trace.ok:
                trace.fatal = self.fatal
                _keep_trace(key, trace)
        finally:
            self.trace = None
            self.mesh = None
            self.polygon_data = NULL

    def _build(self, inputs):
        """The cache or mesh add_vertex and begin_contour would have built from inputs."""
        self.cache, self.empty_cache, self.mesh, self.last_edge = [], False, None, None
        for e in inputs:
            if e is None:
                self._new_contour()
            else:
                self._place(*e)

    def _tessellate(self):
        """end_polygon's work: the sweep, then the callbacks."""
        if self.mesh is None:
            if not self.flag_boundary and _render_cache(self):
                return
            self._empty_cache()
        mesh = self.mesh
        _project(self, mesh)
        self.fatal = False
        _Sweep(self, mesh).run()
        if self.fatal:
            return
        if self.boundary_only:
            _keep_boundary(mesh)
        else:
            for f in mesh.faces():
                if f.inside:
                    _tessellate_monotone(f)
        if any(w in self.callbacks for w in _RENDER_CALLBACKS):
            if self.boundary_only:
                _Renderer(self).boundary(mesh)
            else:
                _Renderer(self).mesh(mesh)
