"""libGLU's tessellation of trim regions that are not rectangles, for fixedgl/nurbs.py,
in libGLU's order and float arithmetic:

- its subdivider's bins of pwl arcs (splitarcs.cc, intersect.cc, ccw.cc,
  subdivider.cc): a bin split at a line (partition, classify, the crossings sorted and
  joined by arcs along the line: pwl, or bezier until the patch tessellates them; the
  crack triangles of degenerate mode), the splits at the loops' irregular vertices
  that leave each piece monotone in t (findIrregularS / T, monosplitInS / T), the
  loops each piece renders;
- its slicer's monotone-polygon sampler (slicer.cc's slice_new, nurbtess: gridWrap,
  sampleMonoPoly, sampleComp*, monoTriangulation): a piece sampled on a grid of the
  patch's step sizes, the grid's inner quads as rectangle blocks (quad strips) and the
  border between the grid and the piece's chains as triangle fans.

The branches of libGLU's code that none of the tested regions reaches (tests/
test_nurbs_trim.py: holes, polygons, NURBS loops, random star regions, across spans)
raise fixedgl.NotSupported (trim.not_ported) before any GL call."""
import functools
import math

import numpy as np

from . import trim as _trim

F = np.float32
ZERO = 0.00001


not_ported = _trim.not_ported


def area(a, b, c):
    """polyUtil's area (float): twice the signed area of a, b, c."""
    bx, by = F(b[0] - a[0]), F(b[1] - a[1])
    cx, cy = F(c[0] - a[0]), F(c[1] - a[1])
    return F(F(bx * cy) - F(cx * by))


def comp_y(a, b):
    if a[1] < b[1] or (a[1] == b[1] and a[0] < b[0]):
        return -1
    return 0 if a[1] == b[1] and a[0] == b[0] else 1


def comp_x(a, b):
    if a[0] < b[0] or (a[0] == b[0] and a[1] < b[1]):
        return -1
    return 0 if a[0] == b[0] and a[1] == b[1] else 1


class Stream:
    """primStream: the fans, in order."""

    def __init__(self):
        self.prims = []
        self.cur = None

    def begin(self):
        self.cur = []

    def insert(self, p):
        self.cur.append((F(p[0]), F(p[1])))

    def end(self):
        if self.cur:
            self.prims.append(self.cur)
        self.cur = None

    def triangle(self, a, b, c):
        self.prims.append([a, b, c])


class Grid:
    """gridWrap: n_u x n_v lines over [u0, u1] x [v0, v1], summed in float."""

    def __init__(self, nu, nv, u0, u1, v0, v1):
        self.nu, self.nv, self.u0, self.u1, self.v0, self.v1 = nu, nv, F(u0), F(u1), F(v0), F(v1)
        self.us, self.vs = self._steps(nu, self.u0, self.u1), self._steps(nv, self.v0, self.v1)

    @staticmethod
    def _steps(n, a, b):
        d = F(F(b - a) / F(n - 1))
        out, x = [a], a
        for _ in range(1, n):
            x = F(x + d)
            out.append(x)
        out[-1] = b
        return out

    def fan_with_point(self, v, uleft, uright, vert, st):
        """outputFanWithPoint."""
        if uleft >= uright:
            return
        st.begin()
        st.insert(vert)
        order = range(uleft, uright + 1) if vert[1] > self.vs[v] else range(uright, uleft - 1, -1)
        for i in order:
            st.insert((self.us[i], self.vs[v]))
        st.end()


class GridChain:
    """gridBoundaryChain: per grid line (from the top one down), its boundary u line
    index and inner index."""

    def __init__(self, grid, first, n, ulines, inner):
        self.grid, self.first, self.n = grid, first, n
        self.ul, self.inner = list(ulines), list(inner)
        self.verts = [(grid.us[self.ul[i]], grid.vs[first - i]) for i in range(n)]

    def v(self, i):
        return self.verts[i][1]

    def u(self, i):
        return self.verts[i][0]

    def vline(self, i):
        return self.first - i

    def lookfor(self, v, i1, i2):
        while i1 < i2 - 1:
            mid = (i1 + i2) // 2
            if v > self.verts[mid][1]:
                i2 = mid
            else:
                i1 = mid
        return i1

    def _end_fan(self, i, st):
        g = self.grid
        if self.ul[i] > self.ul[i - 1]:
            st.begin()
            st.insert(self.verts[i - 1])
            for j in range(self.ul[i - 1], self.ul[i] + 1):
                st.insert((g.us[j], self.v(i)))
            st.end()
        elif self.ul[i] < self.ul[i - 1]:
            st.begin()
            st.insert(self.verts[i])
            for j in range(self.ul[i - 1], self.ul[i] - 1, -1):
                st.insert((g.us[j], self.v(i - 1)))
            st.end()

    def right_end_fan(self, i, st):
        self._end_fan(i, st)

    def left_end_fan(self, i, st):
        g = self.grid
        if self.ul[i] < self.ul[i - 1]:
            st.begin()
            st.insert(self.verts[i - 1])
            for j in range(self.ul[i], self.ul[i - 1] + 1):
                st.insert((g.us[j], self.v(i)))
            st.end()
        elif self.ul[i] > self.ul[i - 1]:
            st.begin()
            st.insert(self.verts[i])
            for j in range(self.ul[i], self.ul[i - 1] - 1, -1):
                st.insert((g.us[j], self.v(i - 1)))
            st.end()


# ---- vertexArray searches (a chain: a list of points, top to bottom) ----------------

def index_below(ch, v, start, end):
    """findIndexBelowGen."""
    if start > end:
        return end + 1
    if ch[end][1] > v:
        return end + 1
    i = end - 1
    while i >= start and not ch[i][1] > v:
        i -= 1
    return i + 1


def index_strict_below(ch, v, start, end):
    """findIndexStrictBelowGen."""
    if start > end:
        return end + 1
    if ch[end][1] >= v:
        return end + 1
    i = end - 1
    while i >= start and not ch[i][1] >= v:
        i -= 1
    return i + 1


def index_first_above_equal(ch, v, start, end):
    """findIndexFirstAboveEqualGen."""
    if start > end or ch[start][1] < v:
        return start - 1
    i = start
    while i <= end and not ch[i][1] <= v:
        i += 1
    if i > end:
        return end
    return i if ch[i][1] == v else i - 1


def index_above(ch, v, start, end):
    """findIndexAboveGen."""
    if start > end or ch[start][1] < v:
        return start - 1
    i = start + 1
    while i <= end and not ch[i][1] < v:
        i += 1
    return i - 1


def skip_equality(ch, v, start, end):
    if ch[start][1] != v:
        return start
    i = start + 1
    while i <= end and ch[i][1] == v:
        i += 1
    return i - 1


def _edges_intersect(a, b, c, d):
    return F(area(a, b, c) * area(a, b, d)) < 0 and F(area(c, d, a) * area(c, d, b)) < 0


def intersect_chain(ch, start, end, a, b):
    """DBG_intersectChain."""
    return any(_edges_intersect(ch[i], ch[i + 1], a, b) for i in range(start, end - 1))


# ---- monoTriangulation.cc -----------------------------------------------------------

class Reflex:
    """reflexChain: the chain's reflex vertices, a fan each time new ones turn convex."""

    def __init__(self, increasing):
        self.q, self.inc = [], increasing

    def add(self, v, st):
        q = self.q
        if len(q) <= 1:
            q.append(v)
            return
        j = len(q) - 1
        i = j
        while i >= 1:
            if (area(q[i - 1], q[i], v) if self.inc else area(v, q[i], q[i - 1])) <= 0.0:
                break
            i -= 1
        if i < j:
            st.prims.append([v] + (q[i:j + 1] if self.inc else q[i:j + 1][::-1]))
        del q[i + 1:]
        q.append(v)

    def fan(self, v, st):
        st.prims.append([v] + (self.q if self.inc else self.q[::-1]))


def mono_rec(top, bot, inc, ic, iend, dec, dc, dend, comp, st):
    """monoTriangulationRecGen / monoTriangulationRecFun."""
    while True:
        if ic > iend and dc > dend:
            return
        if ic > iend or dc > dend:
            chain, a, b = (dec, dc, dend) if ic > iend else (inc, ic, iend)
            r = Reflex(ic <= iend)
            r.add(top, st)
            for i in range(a, b + 1):
                r.add(chain[i], st)
            r.add(bot, st)
            return
        if comp(inc[ic], dec[dc]) <= 0:
            r = Reflex(False)
            r.add(top, st)
            i = dc
            while i <= dend and comp(inc[ic], dec[i]) <= 0:
                r.add(dec[i], st)
                i += 1
            r.fan(inc[ic], st)
            top, dc = dec[i - 1], i
        else:
            r = Reflex(True)
            r.add(top, st)
            i = ic
            while i <= iend and comp(inc[i], dec[dc]) > 0:
                r.add(inc[i], st)
                i += 1
            r.fan(dec[dc], st)
            top, ic = inc[i - 1], i


def mono2(top, bot, chain, lo, hi, increasing, st):
    """monoTriangulation2: between a chain part and a top and bottom vertex."""
    while True:
        if lo > hi:
            return
        if lo == hi:
            st.triangle(chain[lo], *((bot, top) if increasing else (top, bot)))
            return
        if increasing and bot[1] == chain[hi][1]:
            st.triangle(bot, chain[hi - 1], chain[hi])
            hi -= 1
            continue
        if not increasing and top[1] == chain[lo][1]:
            st.triangle(top, chain[lo + 1], chain[lo])
            lo += 1
            continue
        r = Reflex(increasing)
        r.add(top, st)
        for i in range(lo, hi + 1):
            r.add(chain[i], st)
        r.add(bot, st)
        return


def top_bot(poly, comp):
    """The edges whose heads are the polygon's top and bottom (the first of equals)."""
    top = bot = 0
    for k in range(1, len(poly)):
        if comp(poly[top][0], poly[k][0]) < 0:
            top = k
        if comp(poly[bot][0], poly[k][0]) > 0:
            bot = k
    return top, bot


def chains(poly, comp):
    """A monotone polygon (edges, each a point list, first the root): its top and bottom
    vertices and increasing and decreasing chains, as monoTriangulationFun and
    sampleMonoPoly read them."""
    n = len(poly)
    top, bot = top_bot(poly, comp)
    inc = list(poly[top][1:-1])
    k = (top + 1) % n
    while k != bot:
        inc += poly[k][:-1]
        k = (k + 1) % n
    dec = []
    k = (top - 1) % n
    while k != bot:
        dec += poly[k][:-1][::-1]
        k = (k - 1) % n
    dec += poly[bot][1:-1][::-1]
    return top, bot, inc, dec


def mono_fun(poly, comp, st):
    """monoTriangulationFun."""
    top, bot, inc, dec = chains(poly, comp)
    if inc or dec:
        mono_rec(poly[top][0], poly[bot][0], inc, 0, len(inc) - 1, dec, 0, len(dec) - 1, comp, st)


def _cusp_x(poly, k):
    """cuspTypeX != 1 for every vertex, else not ported."""
    n = len(poly)
    t, p, nx = poly[k][0], poly[(k - 1) % n][0], poly[(k + 1) % n][0]
    cusp = (comp_x(t, p) != -1 and comp_x(t, nx) != -1) or (comp_x(t, p) != 1 and comp_x(t, nx) != 1)
    if not cusp:
        return False
    a, b, c = p, t, poly[k][-1]
    bx, by = F(F(10) * F(b[0] - a[0])), F(F(10) * F(b[1] - a[1]))
    cx, cy = F(F(10) * F(c[0] - a[0])), F(F(10) * F(c[1] - a[1]))
    return F(F(bx * cy) - F(cx * by)) < -1.0e-6


def mono_opt(poly, st):
    """monoTriangulationOpt: a polygon monotone in u, or with one interior u cusp
    split there by a diagonal (polygonConvert, findDiagonal_singleCuspX,
    connectDiagonal_2slines), or with more triangulated as monotone in t."""
    cusps = [k for k in range(len(poly)) if _cusp_x(poly, k)]
    if not cusps:
        mono_fun(poly, comp_x, st)
        return
    if len(cusps) > 1:
        mono_fun(poly, comp_y, st)
        return
    c = cusps[0]
    edges = [[e[i], e[i + 1]] for e in poly[c:] + poly[:c] for i in range(len(e) - 1)]
    head = edges[0][0]
    minimal = comp_x(head, edges[0][1]) == -1
    other = next((k for k in range(1, len(edges)) if comp_x(head, edges[k][0]) == (1 if minimal else -1)), None)
    if other is None:
        mono_fun(poly, comp_x, st)
        return
    mono_fun([[edges[other][0], head]] + edges[:other], comp_x, st)
    mono_fun([[head, edges[other][0]]] + edges[other:], comp_x, st)


def mono_gen_opt(top, bot, inc, ic, iend, dec, dc, dend, st):
    """monoTriangulationRecGenOpt."""
    if ic <= iend:
        poly = [[top, inc[ic]]] + [[inc[i], inc[i + 1]] for i in range(ic, iend)] + [[inc[iend], bot]]
    else:
        poly = [[top, bot]]
    if dc <= dend:
        poly += [[bot, dec[dend]]] + [[dec[i], dec[i - 1]] for i in range(dend, dc, -1)] + [[dec[dc], top]]
    else:
        poly += [[bot, top]]
    mono_opt(poly, st)


# ---- sampleMonoPoly.cc ----------------------------------------------------------------

def _two_lines(poly, g, ulinear, vlinear, st):
    """sampleMonoPoly on a grid of two lines in u or v: a convex piece, or one monotone
    in u (split at its one cusp), triangulated without the grid; False: the grid's
    way."""
    n = len(poly)
    if ulinear and g.nu == 2:
        mono_fun(poly, comp_y, st)
        return True
    if n >= 4 and all(area(e[0], e[-1], poly[(k + 1) % n][-1]) >= 0 for k, e in enumerate(poly)):   # DBG_isConvex
        _convex(poly, ulinear, vlinear, st)
        return True
    if vlinear or _u_direction(poly):
        cusps = [k for k in range(n) if _cusp_x(poly, k)]
        if len(cusps) <= 1:
            mono_opt(poly, st)
            return True
    return False


def _u_direction(poly):
    """DBG_is_U_direction: more points on the edges longer in u than in v."""
    u = v = 0
    for e in poly:
        if abs(F(e[0][0] - e[-1][0])) <= abs(F(e[0][1] - e[-1][1])):
            v += len(e)
        else:
            u += len(e)
    return u > v


def _convex(poly, ulinear, vlinear, st):
    """triangulateConvexPoly: between its lower and upper chains (Horiz) or its left
    and right ones (Vertical)."""
    n = len(poly)
    top, bot = top_bot(poly, comp_y)
    k = top
    while k != bot and not poly[k][-1][0] >= poly[k][0][0]:
        k = (k + 1) % n
    left = k
    k = bot
    while k != top and not poly[k][-1][0] <= poly[k][0][0]:
        k = (k + 1) % n
    right = k
    if vlinear or (not ulinear and _u_direction(poly)):
        lower = [p for k in _cycle(n, left, right, 1) for p in poly[k]]
        upper = [p for k in _cycle(n, (left - 1) % n, (right - 1) % n, -1) for p in poly[k][::-1]]
        xy_mono(upper, lower, st)
    else:
        lv = [p for k in _cycle(n, top, bot, 1) for p in poly[k][1:]]
        rv = [p for k in _cycle(n, (top - 1) % n, (bot - 1) % n, -1) for p in poly[k][:0:-1]]
        _xy_mono_tb(lv, rv, st)


def _cycle(n, a, b, step):
    """The edge indices from a up to b (excluded) stepping around n edges."""
    k = a
    while k != b:
        yield k
        k = (k + step) % n


def _first(a, b, a_first):
    """Where two chains' fans start: the next indices in a and b and the first vertex."""
    return (1, 0, a[0]) if a_first else (0, 1, b[0])


def _xy_mono_tb(left, right, st):
    """triangulateXYMonoTB: the fans between a left and a right chain, top down."""
    i, j, top = _first(left, right, left[0][1] >= right[0][1])
    nl, nr = len(left), len(right)
    while True:
        if i >= nl:
            if j < nr - 1:
                st.prims.append([top] + [right[j]] * (nr - j))     # libGLU repeats right[j]
            return
        if j >= nr:
            if i < nl - 1:
                st.prims.append([top] + left[i:])
            return
        if left[i][1] >= right[j][1]:
            k = i
            while k < nl and not left[k][1] < right[j][1]:
                k += 1
            k -= 1
            st.prims.append([right[j], top] + left[i:k + 1])
            i, top = k + 1, left[k]
        else:
            k = j
            while k < nr and not right[k][1] <= left[i][1]:
                k += 1
            k -= 1
            st.prims.append([left[i]] + right[j:k + 1][::-1] + [top])
            j, top = k + 1, right[k]


def _left_indices(poly, top, first, last, g):
    """findLeftGridIndices: per grid line first..last (down), the first u line right of
    the left chain, and the inner index."""
    n = len(poly)
    k = top
    vtail = F(float(g.vs[first]) + 1.0)
    maxu, slope, horiz = g.u0, F(0), False
    ind, inner = [], []
    for i in range(first, last - 1, -1):
        gv = g.vs[i]
        if vtail > gv:
            while True:
                vtail = poly[k][-1][1]
                if not vtail > gv:
                    break
                maxu = max(maxu, poly[k][-1][0])
                k = (k + 1) % n
            head, tail = poly[k][0], poly[k][-1]
            horiz = abs(float(F(head[1] - vtail))) < ZERO
            if not horiz:
                slope = F(F(head[0] - tail[0]) / F(head[1] - vtail))
        head, tail = poly[k][0], poly[k][-1]
        uin = max(head[0], tail[0]) if horiz else F(F(slope * F(gv - vtail)) + tail[0])
        maxu = max(maxu, uin)
        if g.u0 - ZERO <= uin < g.u0:
            uin = g.u0
        if g.u1 < uin <= g.u1 + ZERO:
            uin = g.u1
        if not g.u0 <= uin <= g.u1:
            not_ported("a trim region outside its grid")
        r = g.nu - 1 if uin == g.u1 else int(F(F(F(uin - g.u0) / F(g.u1 - g.u0)) * F(g.nu - 1))) + 1
        ind.append(min(r, g.nu - 1))
        inner.append(int(F(F(F(maxu - g.u0) / F(g.u1 - g.u0)) * F(g.nu - 1))) + 1)
        maxu = uin
    return ind, inner


def _right_indices(poly, top, first, last, g):
    """findRightGridIndices."""
    n = len(poly)
    k = (top - 1) % n
    vhead = poly[k][-1][1]
    minu, slope = g.u1, F(0)
    ind, inner = [], []
    for i in range(first, last - 1, -1):
        gv = g.vs[i]
        if vhead >= gv:
            while True:
                vhead = poly[k][0][1]
                if not vhead > gv:
                    break
                minu = min(minu, poly[k][0][0])
                k = (k - 1) % n
            while poly[k][0][1] == gv:
                k = (k - 1) % n
            head, tail = poly[k][0], poly[k][-1]
            slope = F(F(tail[0] - head[0]) / F(tail[1] - head[1]))
        head = poly[k][0]
        uin = F(F(slope * F(gv - head[1])) + head[0])
        uin = min(max(uin, g.u0), g.u1)
        minu = min(minu, uin)
        ind.append(0 if uin == g.u0 else
                   int(math.ceil(float(F(F(F(uin - g.u0) / F(g.u1 - g.u0)) * F(g.nu - 1))))) - 1)
        inner.append(int(math.ceil(float(F(F(F(minu - g.u0) / F(g.u1 - g.u0)) * F(g.nu - 1))))) - 1)
        minu = uin
    return ind, inner


def sample_mono_poly(poly, g, ulinear, vlinear, st, blocks):
    """sampleMonoPoly of a t-monotone polygon on grid g: fans into st, rectangle blocks
    (the inner quads: (upper v line, lower v line, [(left, right) u line index per
    line])) into blocks."""
    if (g.nu == 2 or g.nv == 2) and _two_lines(poly, g, ulinear, vlinear, st):
        return
    top, bot, left, right = chains(poly, comp_y)
    tv, bv = poly[top][0], poly[bot][0]
    span = F(g.v1 - g.v0)
    first = int(F(F(F(tv[1] - g.v0) / span) * F(g.nv - 1)))
    last = int(F(F(F(bv[1] - g.v0) / span) * F(g.nv - 1))) + 1
    li, lin = _left_indices(poly, top, first, last, g)
    ri, rin = _right_indices(poly, top, first, last, g)
    lg = GridChain(g, first, first - last + 1, li, lin)
    rg = GridChain(g, first, first - last + 1, ri, rin)
    _mono_poly_rec(tv, bv, left, 0, right, 0, lg, rg, 0, st, blocks)


def _mono_poly_rec(top, bot, lc, ls, rc, rs, lg, rg, gstart, st, blocks):
    """sampleMonoPolyRec."""
    while top[1] > bot[1]:
        i = gstart
        while i < lg.n and not lg.v(i) < top[1]:
            i += 1
        index1 = i
        while index1 < lg.n and not lg.ul[index1] <= rg.ul[index1]:
            index1 += 1
        if index1 >= lg.n:
            if index1 - i >= 2:         # narrow and long: monoTriangulationRec, top down
                mono_rec(top, bot, lc, ls, len(lc) - 1, rc, rs, len(rc) - 1, comp_y, st)
            else:
                mono_gen_opt(top, bot, lc, ls, len(lc) - 1, rc, rs, len(rc) - 1, st)
            return
        index2 = index1 + 1
        if index2 < lg.n:
            while lg.inner[index2] <= rg.inner[index2]:
                index2 += 1
                if index2 >= lg.n:
                    break
        index2 -= 1
        bl = index_strict_below(lc, lg.v(index2), ls, len(lc) - 1)
        br = index_strict_below(rc, rg.v(index2), rs, len(rc) - 1)
        neck = _find_neck(lc, bl, rc, br, lg, rg, index2)
        if neck is None:
            tbot, ntop, bl, br, nls, nrs = bot, bot, len(lc) - 1, len(rc) - 1, 0, 0
        else:
            nl, nr = neck
            if lc[nl][1] <= rc[nr][1]:
                tbot, bl, br, ntop, nls, nrs = lc[nl], nl - 1, nr, rc[nr], nl, nr + 1
            else:
                tbot, bl, br, ntop, nls, nrs = rc[nr], nl, nr - 1, lc[nl], nl + 1, nr
        up = _corners(top, lc, ls, bl, rc, rs, br, lg.v(index1), lg.u(index1), rg.u(index1), True)
        down = _corners(tbot, lc, ls, bl, rc, rs, br, lg.v(index2), lg.u(index2), rg.u(index2), False)
        _comp_side(top, tbot, lc, ls, bl, rc, rs, br, lg, index1, index2, up[0], up[1], down[0], down[1], st, True)
        _comp_side(top, tbot, rc, rs, br, lc, ls, bl, rg, index1, index2, up[2], up[3], down[2], down[3], st, False)
        _comp_top(top, lc, ls, rc, rs, lg, rg, index1, *up, st)
        _comp_bot(tbot, lc, bl, rc, br, lg, rg, index2, *down, st)
        blocks.append((lg.vline(index1), lg.vline(index2),
                       [(lg.inner[k], rg.inner[k]) for k in range(index1, index2 + 1)]))
        top, ls, rs, gstart = ntop, nls, nrs, index2 + 1


def _find_neck(lc, bl, rc, br, lg, rg, gstart):
    """findNeckF: (left index, right index) or None."""
    if bl >= len(lc) or br >= len(rc):
        return None
    v = min(lc[bl][1], rc[br][1])
    i = gstart
    while i < lg.n and not (lg.v(i) <= v and lg.ul[i] <= rg.ul[i]):
        i += 1
    if i == lg.n:
        return None
    gv = lg.v(i)
    bl2 = max(index_first_above_equal(lc, gv, bl, len(lc) - 1) - 1, bl)
    br2 = max(index_first_above_equal(rc, gv, br, len(rc) - 1) - 1, br)
    nl = bl
    for k in range(bl + 1, bl2 + 1):
        if lc[k][0] > lc[nl][0]:
            nl = k
    nr = br
    for k in range(br + 1, br2 + 1):
        if rc[k][0] < rc[nr][0]:
            nr = k
    return nl, nr


def _corners(vert, lc, ls, le, rc, rs, re, v, uleft, uright, up):
    """findUpCorners (up: vert the top vertex) / findDownCorners: (left where, left
    index, right where, right index); where 0 the left chain, 1 the vertex, 2 the
    right chain."""
    lgp, rgp = (uleft, v), (uright, v)
    if up:
        i1, i2 = index_first_above_equal(lc, v, ls, le), index_first_above_equal(rc, v, rs, re)
        if i2 >= ls:
            i2 = skip_equality(rc, v, i2, re)
        lnone, rnone = i1 < ls, i2 < rs
        lrange, rrange = (lambda i: range(i - 1, ls - 1, -1)), (lambda i: range(i - 1, rs - 1, -1))
    else:
        i1, i2 = index_below(lc, v, ls, le), index_below(rc, v, rs, re)
        if i2 <= re:
            i2 = skip_equality(rc, v, i2, re)
        lnone, rnone = i1 > le, i2 > re
        lrange, rrange = (lambda i: range(i + 1, le + 1)), (lambda i: range(i + 1, re + 1))
    beyond = (lambda a, b: a > b) if up else (lambda a, b: a < b)     # further from the grid line
    if lnone and rnone:
        return 1, None, 1, None
    if lnone:
        tmin, ti = rc[i2][0], i2
        for i in rrange(i2):
            if rc[i][0] < tmin:
                tmin, ti = rc[i][0], i
        if intersect_chain(rc, rs, re, lgp, vert):
            return 2, i2, 2, i2
        return (1, None, 2, i2) if vert[0] < tmin else (2, ti, 2, i2)
    if rnone:
        start, scan = i1, lrange(i1)
        if not up:
            while start <= le and not lc[start][1] < v:
                start += 1
            if start > le:
                return 0, i1, 1, None
            scan = range(start, le + 1)
        tmax, ti = lc[start][0], start
        for i in scan:
            if lc[i][0] > tmax:
                tmax, ti = lc[i][0], i
        if intersect_chain(lc, ls, le, rgp, vert):
            return 0, i1, 0, i1
        return (0, i1, 1, None) if vert[0] > tmax else (0, i1, 0, ti)
    if not beyond(lc[i1][1], rc[i2][1]):
        tmax, ti = lc[i1][0], i1
        for i in lrange(i1):
            if beyond(lc[i][1], rc[i2][1]):
                break
            if lc[i][0] > tmax:
                tmax, ti = lc[i][0], i
        if intersect_chain(lc, ls, le, rgp, rc[i2]):
            return 0, i1, 0, i1
        return (0, i1, 0, ti) if tmax >= rc[i2][0] or tmax >= uright else (0, i1, 2, i2)
    tmin, ti = rc[i2][0], i2
    for i in rrange(i2):
        if beyond(rc[i][1], lc[i1][1]):
            break
        if rc[i][0] < tmin:
            tmin, ti = rc[i][0], i
    if intersect_chain(rc, rs, re, lgp, lc[i1]):
        return 2, i2, 2, i2
    return (2, ti, 2, i2) if tmin <= lc[i1][0] or tmin <= uleft else (0, i1, 2, i2)


# ---- sampleComp*.cc: a connected component's left, right, top and bottom ---------

def _edge_region(top, bot, chain, cs, ce, gc, gb, ge, other, ub, ue, db, de, st, left):
    """sample{Left,Right}SingleTrimEdgeRegionGen."""
    arr = [other[i] for i in range(ub, ue + 1)] + [gc.verts[gb]]
    for i in range(gb + 1, ge + 1):
        arr.append(gc.verts[i])
        (gc.left_end_fan if left else gc.right_end_fan)(i, st)
    arr += [other[i] for i in range(db, de + 1)]
    if left:
        mono_rec(top, bot, chain, cs, ce, arr, 0, len(arr) - 1, comp_y, st)
    else:
        mono_rec(top, bot, arr, 0, len(arr) - 1, chain, cs, ce, comp_y, st)


def _comp_side(top, bot, ch, cs, ce, other, os, oe, gc, g1, g2, uw, ui, dw, di, st, left):
    """sampleCompLeft (left: ch the left chain, other the right) / sampleCompRight."""
    m1 = index_below(ch, gc.v(g1), cs, ce)
    m2 = -1
    if m1 <= ce and g1 < g2 and ch[m1][1] >= gc.v(g2):
        m2 = index_above(ch, gc.v(g2), m1, ce)
        if left:
            gm1 = gc.lookfor(ch[m1][1], g1, g2)
            gm2 = 1 + gc.lookfor(ch[m2][1], gm1, g2)
        else:
            gm1 = g1
            if gc.v(g1) != ch[m1][1]:
                while gc.v(gm1) > ch[m1][1]:
                    gm1 += 1
                gm1 -= 1
            gm2 = gm1 + 1
            while gm2 <= g2 and not gc.v(gm2) <= ch[m2][1]:
                gm2 += 1
    own = 0 if left else 2                     # the chain's "where" code
    ctop, ccs, oue = (ch[ui], ui + 1, -1) if uw == own else (top, cs, -1 if uw == 1 else ui)
    if dw == own:
        cbot, cce, ods = ch[di], di - 1, oe + 1
    else:
        cbot, cce, ods = bot, ce, oe + 1 if dw == 1 else di
    if m2 >= 0:
        _edge_region(ctop, ch[m1], ch, ccs, m1 - 1, gc, g1, gm1, other, os, oue, 0, -1, st, left)
        _edge_region(ch[m2], cbot, ch, m2 + 1, cce, gc, gm2, g2, other, 0, -1, ods, oe, st, left)
        _strip_rec(ch, m1, m2, gc, gm1, gm2, st, left)
    else:
        _edge_region(ctop, cbot, ch, ccs, cce, gc, g1, g2, other, os, oue, ods, oe, st, left)


def _strip_rec(ch, ti, bi, gc, gs, ge, st, left):
    """sample{Left,Right}StripRecF."""
    while ti <= bi and gs < ge:
        v2 = gc.v(gs + 1)
        i1 = ti
        if left:
            while ch[i1][1] > v2:
                i1 += 1
                if i1 > bi:
                    break
            if i1 > bi or ch[i1][1] < v2:
                i1 -= 1
        else:
            while ch[i1][1] >= v2:
                i1 += 1
                if i1 > bi:
                    break
            i1 -= 1
        _one_grid_step(ch, ti, i1, gc, gs, st, left)
        if ch[i1][1] == v2:
            ti, gs = i1, gs + 1
            continue
        if i1 >= bi:
            return
        upper, lower = ch[i1], ch[i1 + 1]
        i2 = gs + 1
        while (gc.v(i2) >= lower[1]) if left else (gc.v(i2) > lower[1]):
            i2 += 1
            if i2 > ge:
                break
        i2 -= 1
        arr = [gc.verts[gs + 1]]
        for i in range(gs + 2, i2 + 1):
            arr.append(gc.verts[i])
            (gc.left_end_fan if left else gc.right_end_fan)(i, st)
        mono2(upper, lower, arr, 0, i2 - gs - 1, not left, st)
        ti, gs = i1 + 1, i2


def _one_grid_step(ch, b, e, gc, gs, st, left):
    """sample{Left,Right}OneGridStep."""
    g = gc.grid
    uv, lv = gc.v(gs), gc.v(gs + 1)
    if not any(lv < ch[i][1] < uv for i in range(b, e + 1)):        # checkMiddle
        (gc.left_end_fan if left else gc.right_end_fan)(gs + 1, st)
        mono2(gc.verts[gs], gc.verts[gs + 1], ch, b, e, left, st)
        return
    inner, ui, li = gc.inner[gs + 1], gc.ul[gs], gc.ul[gs + 1]
    if left:
        poly = [[(g.us[i], uv), (g.us[i - 1], uv)] for i in range(inner, ui, -1)]
        poly += [[(g.us[ui], uv), ch[b]]] + [[ch[i], ch[i + 1]] for i in range(b, e)]
        poly += [[ch[e], (g.us[li], lv)]] + [[(g.us[i], lv), (g.us[i + 1], lv)] for i in range(li, inner)]
        poly += [[(g.us[inner], lv), (g.us[inner], uv)]]
    else:
        poly = [[(g.us[i], uv), (g.us[i - 1], uv)] for i in range(ui, inner, -1)]
        poly += [[(g.us[inner], uv), (g.us[inner], lv)]]
        poly += [[(g.us[i], lv), (g.us[i + 1], lv)] for i in range(inner, li)]
        poly += [[(g.us[li], lv), ch[e]]] + [[ch[i], ch[i - 1]] for i in range(e, b, -1)]
        poly += [[ch[b], (g.us[ui], uv)]]
    mono_opt(poly, st)


def _comp_top(top, lc, ls, rc, rs, lg, rg, g1, lw, li, rw, ri, st):
    """sampleCompTop (the cases sampleCompTopSimple draws)."""
    g = lg.grid
    if lw == 1 and rw == 1:
        g.fan_with_point(lg.vline(g1), lg.ul[g1], rg.ul[g1], top, st)
        return
    gv, gl, gr = lg.vline(g1), lg.ul[g1], rg.ul[g1]
    if lw != 0:
        if ri is None:
            not_ported("a trim region piece with both top corners off its right chain")
        ttop, trs = (top, rs) if lw == 1 else (rc[li], li + 1)
        _top_right_with_grid_line(ttop, rc, trs, ri, g, gv, gl, gr, st)
        return
    pts = [(g.us[i], g.vs[gv]) for i in range(gr, gl - 1, -1)]
    ars = rs if lw != 2 else li + 1
    are = rs - 1 if rw != 2 else ri
    arc = [rc[i] for i in range(ars, are + 1)] + pts
    ale = ls - 1 if lw != 0 else li
    als = ls if rw != 0 else ri + 1
    atop = (lc[ri] if rw == 0 else top) if lw == 0 else (top if lw == 1 else rc[li])
    abot = pts[-1]
    if lc[ale][1] == abot[1]:
        args = (atop, lc[ale], lc, als, ale - 1, arc, 0, len(arc) - 1)
    else:
        args = (atop, abot, lc, als, ale, arc, 0, len(arc) - 2)
    _top_simple_opt(g, gv, *args, st)


def _top_simple_opt(g, gv, top, bot, inc, ic, ie, dec, dc, de, st):
    """sampleCompTopSimpleOpt: the top's chains joined at each grid line above their
    bottom, each part triangulated."""
    while True:
        if gv <= 0 or de < dc or ie < ic or gv + 1 >= g.nv or g.vs[gv + 1] >= top[1]:
            mono_gen_opt(top, bot, inc, ic, ie, dec, dc, de, st)
            return
        v = g.vs[gv + 1]
        gv += 1
        if not (inc[ie][1] <= v and dec[de][1] < v):
            continue
        i = ie
        while i >= ic and not inc[i][1] > v:
            i -= 1
        i += 1
        j = de
        while j >= dc and not dec[j][1] >= v:
            j -= 1
        j += 1
        dist = lambda a, b: abs(F(a[0] - b[0]))
        if inc[i][1] <= dec[j][1]:
            k = j
            while k <= de and not dec[k][1] < inc[i][1]:
                k += 1
            best, tmin = j, dist(inc[i], dec[j])
            for m in range(j + 1, k):
                if dist(inc[i], dec[m]) <= tmin:
                    best, tmin = m, dist(inc[i], dec[m])
            mono_gen_opt(dec[best], bot, inc, i, ie, dec, best + 1, de, st)
            bot, ie, de = inc[i], i - 1, best
        else:
            k = i
            while k <= ie and not inc[k][1] <= dec[j][1]:
                k += 1
            best, tmin = i, dist(inc[i], dec[j])
            for m in range(i + 1, k):
                if dist(inc[m], dec[j]) <= tmin:
                    best, tmin = m, dist(inc[m], dec[j])
            mono_gen_opt(inc[best], bot, inc, best + 1, ie, dec, j, de, st)
            bot, ie, de = dec[j], best, j - 1


def _top_right_with_grid_line(top, rc, rs, re, g, gv, lu, ru, st):
    """sampleTopRightWithGridLine(Post)."""
    if re < rs:
        g.fan_with_point(gv, lu, ru, top, st)
        return
    large = re
    while large >= rs and not rc[large][0] <= g.us[ru]:
        large -= 1
    if large < re:
        mono_gen_opt(rc[large] if large >= rs else top, (g.us[ru], g.vs[gv]), [], 1, 0, rc, large + 1, re, st)
    if large < rs:
        g.fan_with_point(gv, lu, ru, top, st)
        return
    small = large
    while small > rs and not rc[small - 1][0] >= rc[small][0]:
        small -= 1
    xy_mono(rc[small:large + 1], [(g.us[k], g.vs[gv]) for k in range(lu, ru + 1)], st)     # stripOfFanRight
    mono2(top, (g.us[lu], g.vs[gv]), rc, rs, small, False, st)


def _comp_bot(bot, lc, le, rc, re, lg, rg, g2, lw, li, rw, ri, st):
    """sampleCompBot."""
    g = lg.grid
    gv, gl, gr = lg.vline(g2), lg.ul[g2], rg.ul[g2]
    if lw == 1 and rw == 1:
        g.fan_with_point(gv, gl, gr, bot, st)
    elif lw != 0:
        tend, tbot = (re, bot) if lw == 1 else (li - 1, rc[li])
        _bot_with_grid_line(tbot, rc, tend, ri, g, gv, gl, gr, st, False)
    elif rw != 2:
        tend, tbot = (le, bot) if rw == 1 else (ri - 1, lc[ri])
        _bot_with_grid_line(tbot, lc, tend, li, g, gv, gl, gr, st, True)
    else:
        pts = [(g.us[i], g.vs[gv]) for i in range(gr, gl - 1, -1)]
        ale = le if rw != 0 else ri - 1
        als = le + 1 if lw != 0 else li
        alc = pts + [lc[i] for i in range(als, ale + 1)]
        ars = re + 1 if rw != 2 else ri
        are = re if lw != 2 else li - 1
        abot = (rc[li] if lw == 2 else bot) if rw == 2 else (bot if rw == 1 else lc[ri])
        atop = pts[0]
        if rc[ars][1] == atop[1]:
            mono_gen_opt(rc[ars], abot, alc, 0, len(alc) - 1, rc, ars + 1, are, st)
        else:
            mono_gen_opt(atop, abot, alc, 1, len(alc) - 1, rc, ars, are, st)


def _bot_with_grid_line(bot, ch, end, corner, g, gv, lu, ru, st, left):
    """sampleBot{Left,Right}WithGridLine(Post)."""
    if end < corner:
        g.fan_with_point(gv, lu, ru, bot, st)
        return
    u = g.us[lu] if left else g.us[ru]
    i = corner
    while i <= end and not (ch[i][0] >= u if left else ch[i][0] <= u):
        i += 1
    passi = i
    if passi > corner:
        tbot = ch[passi] if passi <= end else bot
        mono2((u, g.vs[gv]), tbot, ch, corner, passi - 1, left, st)
    if passi > end:
        g.fan_with_point(gv, lu, ru, bot, st)
        return
    mono = passi
    while mono < end and ((ch[mono + 1][0] > ch[mono][0]) if left else (ch[mono + 1][0] < ch[mono][0])):
        mono += 1
    grid_row = lambda a, b: [(g.us[k], g.vs[gv]) for k in range(a, b + 1)]
    if left:            # stripOfFanLeft, the grid line above
        xy_mono(grid_row(lu, ru), ch[passi:mono + 1], st)
        mono2((g.us[ru], g.vs[gv]), bot, ch, mono, end, True, st)
        return
    mid = lu
    if bot[0] > g.us[lu] and not any(ch[k][0] <= bot[0] for k in range(mono, end + 1)):
        while g.us[mid] <= bot[0]:
            mid += 1
            if mid > ru:
                break
        mid -= 1
        g.fan_with_point(gv, lu, mid, bot, st)
    xy_mono(grid_row(mid, ru), ch[passi:mono + 1][::-1], st)        # stripOfFanRight
    mono2((g.us[mid], g.vs[gv]), bot, ch, mono, end, False, st)


def xy_mono(upper, lower, st):
    """triangulateXYMono: the fans between two rows of points increasing in u."""
    i, j, left = _first(upper, lower, upper[0][0] <= lower[0][0])
    nu, nl = len(upper), len(lower)
    while True:
        if i >= nu:
            if j < nl - 1:
                st.prims.append([left] + lower[j:])
            return
        if j >= nl:
            if i < nu - 1:
                st.prims.append([left] + upper[i:][::-1])
            return
        if upper[i][0] <= lower[j][0]:
            k = i
            while k < nu and not upper[k][0] > lower[j][0]:
                k += 1
            k -= 1
            st.prims.append([lower[j]] + upper[i:k + 1][::-1] + [left])
            i, left = k + 1, upper[k]
        else:
            k = j
            while k < nl and not lower[k][0] >= upper[i][0]:
                k += 1
            st.prims.append([upper[i], left] + lower[j:k])
            j, left = k, lower[k - 1]


# ---- the subdivider's bins of pwl arcs (libGLU's splitarcs.cc, intersect.cc,
# subdivider.cc, ccw.cc) for trim regions that are not rectangles ------------------

class Arc:
    """A pwl arc of a trim loop: its points (tail first), loop links, libGLU's itail;
    bezier: a join line not yet tessellated (its two end points)."""
    __slots__ = ("pts", "prev", "next", "itail", "bezier")

    def __init__(self, pts, bezier=False):
        self.pts, self.prev, self.next, self.itail, self.bezier = list(pts), None, None, False, bezier

    @property
    def tail(self):
        return self.pts[0]

    @property
    def head(self):
        return self.pts[-1]


def link_loop(arcs):
    for a, b in zip(arcs, arcs[1:] + arcs[:1]):
        a.next, b.prev = b, a


def _arc_split(a, dim, value, dir, fans):
    """Subdivider::arc_split of an arc across the line (dir 1: tail below): the head
    part a new arc after it; where the line cuts an edge, the new point and libGLU's
    crack triangle (degenerate mode)."""
    v = a.pts
    if dir:
        lo, hi = 0, len(v) - 1
        step = 1
    else:
        lo, hi = len(v) - 1, 0
        step = -1
    while (hi - lo) * step > 1:
        mid = (lo + hi) // 2
        if v[mid][dim] > value:
            hi = mid
        elif v[mid][dim] < value:
            lo = mid
        else:
            b = Arc(v[mid:], a.bezier)
            a.pts = v[:mid + 1]
            _insert_after(a, b)
            return
    i, j = (lo, hi) if dir == 0 else (hi, lo)
    l, r = v[lo], v[hi]
    new = [None, None]
    new[dim] = F(value)
    if l[1 - dim] != r[1 - dim]:
        ratio = F(F(F(value) - l[dim]) / F(r[dim] - l[dim]))
        new[1 - dim] = F(l[1 - dim] + F(ratio * F(r[1 - dim] - l[1 - dim])))
    else:
        new[1 - dim] = l[1 - dim]
    new = tuple(new)
    if fans is not None:
        fans.append([v[i], new, v[j]])
    b = Arc([new] + v[i:], a.bezier)
    a.pts = v[:j + 1] + [new]
    _insert_after(a, b)


def _insert_after(a, b):
    b.next, b.prev = a.next, a
    a.next.prev = b
    a.next = b


def _bbox(sa, sb, sc):
    if sa < sb:
        return -1 if sc <= sa else (1 if sb <= sc else 0)
    if sa > sb:
        return 1 if sc >= sa else (-1 if sb >= sc else 0)
    return 1 if sc > sa else (-1 if sb > sc else 0)


def _ccw(a, b, c):
    """Subdivider::ccw: 1 counter-clockwise, 0 clockwise, -1 too close to tell."""
    d = F(F(F(a[0] * F(b[1] - c[1])) + F(b[0] * F(c[1] - a[1]))) + F(c[0] * F(a[1] - b[1])))
    return -1 if abs(d) < 0.0001 else (0 if d < 0.0 else 1)


# ccwTurn_{sr,sl,tr,tl}: (the coordinate along the line, arcs increasing along it, the
# answer when j1's point is lower in the other coordinate)
_TURNS = {"sr": (0, True, 0), "sl": (0, False, 1), "tr": (1, True, 1), "tl": (1, False, 0)}


def ccw_turn(j1, j2, kind):
    """Subdivider::ccwTurn_sr / _sl / _tr / _tl: does j1 then j2 (meeting on a split
    line) turn counter-clockwise."""
    p, inc, lt = _TURNS[kind]
    q = 1 - p
    a, b = j1.pts, j2.pts
    i1, i2 = len(a) - 1, 0
    n1, n2 = i1 - 1, 1
    if a[i1][p] == a[n1][p] and b[i2][p] == b[n2][p]:
        return 0
    if (b[n2][p] < b[i2][p] or a[n1][p] < a[i1][p]) if inc else (b[n2][p] > b[i2][p] or a[n1][p] > a[i1][p]):
        not_ported("misoriented trim arcs (GLU error 28)")
    if a[i1][q] != b[i2][q]:
        return lt if a[i1][q] < b[i2][q] else 1 - lt
    while True:
        v1, v1n, v2, v2n = a[i1], a[n1], b[i2], b[n2]
        if (v1n[p] < v2n[p]) == inc and v1n[p] != v2n[p]:
            box = _bbox(v2[q], v2n[q], v1n[q]) if inc else _bbox(v2n[q], v2[q], v1n[q])
            if box:
                return lt if box < 0 else 1 - lt
            sgn = _ccw(v1n, v2, v2n)
            if sgn != -1:
                return sgn
            i1, n1 = n1, n1 - 1
            if i1 == 0:
                return 0
        elif v1n[p] != v2n[p]:
            box = _bbox(v1[q], v1n[q], v2n[q]) if inc else _bbox(v1n[q], v1[q], v2n[q])
            if box:
                return 1 - lt if box < 0 else lt
            sgn = _ccw(v1n, v1, v2n)
            if sgn != -1:
                return sgn
            i2, n2 = n2, n2 + 1
            if i2 == len(b) - 1:
                return 0
        elif v1n[q] != v2n[q]:
            return lt if v1n[q] < v2n[q] else 1 - lt
        else:
            i2, n2 = n2, n2 + 1
            if i2 == len(b) - 1:
                return 0


def _sort_cmp(dim):
    """ArcSdirSorter (dim 0: increasing t) / ArcTdirSorter (dim 1: decreasing s) of
    the arcs meeting a split line, ties decided by ccw turns."""
    o = 1 - dim
    side = ("sl", "sr") if dim == 0 else ("tl", "tr")

    def cmp(j1, j2):
        k1, k2 = (j1.tail if j1.itail else j1.head)[o], (j2.tail if j2.itail else j2.head)[o]
        if k1 != k2:
            return (-1 if k1 < k2 else 1) * (1 if dim == 0 else -1)
        if j1.itail:
            if j2.tail[dim] < j1.tail[dim]:
                return 1 if ccw_turn(j2, j1, side[0]) else -1
            return -1 if ccw_turn(j2, j1, side[1]) else 1
        if j2.head[dim] < j1.head[dim]:
            return -1 if ccw_turn(j1, j2, side[0]) else 1
        return 1 if ccw_turn(j1, j2, side[1]) else -1
    return functools.cmp_to_key(cmp)


# classify_{head,tail}on{left,right}_{s,t}: (itail, the neighbour, its far end's sign
# + / - -> "in", "out" or libGLU's ccw turn (j1 j2 the arc and its neighbour in loop
# order), and on a tie, the neighbour's other coordinate falling -> the s / t verdict)
_CLASSIFY = {
    "headonleft": (True, "prev", ("out", "ccw"), ("in", "out")),
    "tailonleft": (False, "next", ("in", "ccw"), ("in", "out")),
    "headonright": (True, "prev", ("ccw", "out"), ("out", "in")),
    "tailonright": (False, "next", ("ccw", "in"), ("out", "in")),
}


def _classify(name, arcs, inter, out, dim, value):
    itail, way, signs, ties = _CLASSIFY[name]
    for j in arcs:
        j.itail = itail
        n = getattr(j, way)
        diff = F((n.tail if way == "prev" else n.head)[dim] - F(value))
        if diff != 0:
            verdict = signs[0 if diff > 0 else 1]
            if verdict == "ccw":
                j1, j2 = (n, j) if way == "prev" else (j, n)
                kind = "st"[dim] + ("r" if name.endswith("right") else "l")
                verdict = "out" if ccw_turn(j1, j2, kind) else "in"
        else:
            falls = n.tail[1 - dim] > n.head[1 - dim]
            verdict = ties[dim] if falls else {"in": "out", "out": "in"}[ties[dim]]
        (inter if verdict == "in" else out).insert(0, j)


def split(bin, dim, value, pwl, rates, fans):
    """Subdivider::split of a bin (arcs, first first) by the line dim = value: (low
    bin, high bin). pwl(a, b, rate) tessellates the joins (ArcTessellator::pwl_*, at
    rates[0] along t, rates[1] along s); fans gets the crack triangles (degenerate
    mode) or is None. pwl None: the joins are bezier arcs, tessellated later."""
    value = F(value)
    low, high, unknown = [], [], []
    cat = {k: [] for k in _CLASSIFY}
    for a in bin:
        td, hd = F(a.tail[dim] - value), F(a.head[dim] - value)
        if td > 0:
            if hd > 0:
                high.insert(0, a)
            elif hd == 0:
                cat["tailonright"].insert(0, a)
            else:
                _arc_split(a, dim, value, 0, fans)
                cat["tailonright"].insert(0, a)
                cat["headonleft"].insert(0, a.next)
        elif td == 0:
            (cat["headonright"] if hd > 0 else unknown if hd == 0 else cat["headonleft"]).insert(0, a)
        elif hd > 0:
            _arc_split(a, dim, value, 1, fans)
            cat["tailonleft"].insert(0, a)
            cat["headonright"].insert(0, a.next)
        else:
            (cat["tailonleft"] if hd == 0 else low).insert(0, a)
    inter = []
    for name in ("headonleft", "tailonleft", "headonright", "tailonright"):
        _classify(name, cat[name], inter, low if name.endswith("left") else high, dim, value)
    if len(inter) % 2:
        not_ported("trim curves crossing a split line an odd number of times")
    inter.sort(key=_sort_cmp(dim))
    for j1, j2 in zip(inter[::2], inter[1::2]):
        if not (j1.tail[dim] < j1.head[dim] and j2.tail[dim] > j2.head[dim]):
            not_ported("misoriented trim arcs (GLU error 28)")
        _join(low, high, j1, j2, dim, pwl, rates)
    for a in inter:
        (low if a.head[dim] <= value and a.tail[dim] <= value else high).insert(0, a)
    _trim.adopt(unknown, low, high)
    return low, high


def _join(low, high, j1, j2, dim, pwl, rates):
    """join_s / join_t: two pwl arcs along the line between the pair."""
    j1 = j1 if j1.itail else j1.next
    j2 = j2 if j2.itail else j2.next
    a, b = j1.tail, j2.tail
    if a[1 - dim] == b[1 - dim]:                # simple_link: the loops joined at the point
        t = j2.prev
        j2.prev, j1.prev = j1.prev, t
        j2.prev.next, j1.prev.next = j2, j1
        return
    if pwl is None:
        up, down = Arc([a, b], True), Arc([b, a], True)
    else:
        fixed = a[dim]
        along = lambda x, y: [(fixed, w) if dim == 0 else (w, fixed) for w in pwl(x, y, rates[dim])]
        up, down = Arc(along(a[1 - dim], b[1 - dim])), Arc(along(b[1 - dim], a[1 - dim]))
    p1, p2 = j1.prev, j2.prev
    up.next, j2.prev, down.next, j1.prev = j2, up, j1, down
    up.prev, p1.next, down.prev, p2.next = p1, up, p2, down
    low.insert(0, up)
    high.insert(0, down)


def tessellate(bin, pwl, rates):
    """Subdivider::tessellate: the bin's bezier joins as pwl arcs, at rates (bottom,
    right, top, left)."""
    for a in bin:
        if a.bezier:
            (s1, t1), (s2, t2) = a.tail, a.head
            if s1 == s2:
                a.pts = [(s1, w) for w in pwl(t1, t2, rates[1] if t1 < t2 else rates[3])]
            else:
                a.pts = [(w, t1) for w in pwl(s1, s2, rates[0] if s1 < s2 else rates[2])]
            a.bezier = False


def _irregular(bin, dim):
    """findIrregularS (dim 0: the s values of the loops' vertices where the region is
    not t-monotone) / findIrregularT, sorted, duplicates dropped (Flist::filter)."""
    pts = []
    for j in bin:
        a, b, c = j.prev.tail, j.tail, j.head
        o = 1 - dim
        if b[o] == a[o] and b[o] == c[o]:
            continue
        if dim == 0:
            if (b[1] <= a[1] and b[1] <= c[1]) or (b[1] >= a[1] and b[1] >= c[1]):
                if a[0] == c[0] and a[1] == c[1]:         # a loop of two arcs
                    if len(j.pts) > 2:
                        c = j.pts[-2]
                    elif len(j.prev.pts) > 2:
                        a = j.prev.pts[-2]
                    else:
                        not_ported("a trim loop of two segments")
                if area(a, b, c) < 0:
                    pts.append(b[0])
        elif b[0] <= a[0] and b[0] <= c[0]:
            if a[1] != b[1] and b[1] != c[1]:
                continue
            if not ccw_turn(j.prev, j, "sr"):
                pts.append(b[1])
        elif b[0] >= a[0] and b[0] >= c[0]:
            if a[1] != b[1] and b[1] != c[1]:
                continue
            if not ccw_turn(j.prev, j, "sl"):
                pts.append(b[1])
    return sorted(set(pts))


def walk(bin, pts, cut, leaf, inner=False, start=0, end=None):
    """libGLU's splitIn{S,T} / monosplitIn{S,T}: the bin split at pts[start:end] by
    binary halving (cut(bin, value) -> (low, high)), leaf(k, part) for each nonempty
    part k (the part between pts[k - 1] and pts[k]; inner: the parts outside the first
    and last dropped)."""
    end = len(pts) if end is None else end
    if not bin:
        return
    if start == end:
        if not inner or 0 < start < len(pts):
            leaf(start, bin)
        return
    i = start + (end - start) // 2
    low, high = cut(bin, pts[i])
    walk(low, pts, cut, leaf, inner, start, i)
    walk(high, pts, cut, leaf, inner, i + 1, end)


def monosplit(bin, pwl, rates, fans, render):
    """monosplitInS / monosplitInT: the bin split at its irregular s values, each part
    at its irregular t values, each part rendered (render(bin)) in libGLU's order."""
    cut = lambda dim: lambda b, value: split(b, dim, value, pwl, rates, fans)
    walk(bin, _irregular(bin, 0), cut(0), lambda _, b: walk(b, _irregular(b, 1), cut(1), lambda _, c: render(c)))


def loops(bin):
    """Subdivider::render's loops: each from the first of its arcs in the bin."""
    seen, out = set(), []
    for a in bin:
        if id(a) in seen:
            continue
        loop, j = [], a
        while True:
            seen.add(id(j))
            loop.append(j)
            j = j.next
            if j is a:
                break
        out.append(loop)
    return out


def _is_rect(loop):
    """slicer.cc's is_rect of a loop of four arcs."""
    def flat(a, d):
        return abs(float(F(a.tail[d] - a.head[d]))) <= ZERO
    p, pp = loop[-1], loop[-2]
    return ((flat(loop[0], 0) and flat(loop[1], 1) and flat(p, 1) and flat(pp, 0))
            or (flat(loop[0], 1) and flat(loop[1], 0) and flat(p, 0) and flat(pp, 1)))


def rect_sides(loop):
    """A rectangle loop's sides {bottom, right, top, left}: its arcs' points, for
    nurbs.py's rectangle slicer."""
    ss = [p[0] for a in loop for p in a.pts]
    ts = [p[1] for a in loop for p in a.pts]
    lo, hi = (min(ss), min(ts)), (max(ss), max(ts))
    sides = {}
    for a in loop:
        if all(p[1] == a.tail[1] for p in a.pts) and a.tail[0] != a.head[0]:
            name = ("bottom", a.tail[0] < a.head[0]) if a.tail[1] == lo[1] else ("top", a.tail[0] > a.head[0])
        elif all(p[0] == a.tail[0] for p in a.pts) and a.tail[1] != a.head[1]:
            name = ("right", a.tail[1] < a.head[1]) if a.tail[0] == hi[0] else ("left", a.tail[1] > a.head[1])
        else:
            name = (None, False)
        if not name[1] or name[0] in sides:
            not_ported("a trim region piece of four arcs that is not a counter-clockwise rectangle")
        sides[name[0]] = list(a.pts)
    return lo, hi, sides


def slice_loop(loop, du, dv, ulinear, vlinear):
    """Slicer::slice_new of a loop: (fans, grid, blocks), "rect" for a rectangle
    (nurbs.py's), None for a degenerate loop."""
    us = [a.tail[0] for a in loop]
    vs = [a.tail[1] for a in loop]
    u0, u1, v0, v1 = min(us), max(us), min(vs), max(vs)
    if u1 == u0:
        return None
    du, dv = abs(du), abs(dv)
    nu = 2 if du > F(u1 - u0) else 3 + int(F(F(u1 - u0) / du))
    nv = 2 if dv >= F(v1 - v0) else 2 + int(F(F(v1 - v0) / dv))
    if len(loop) == 4 and _is_rect(loop):
        return "rect"
    if (nu <= 2 or nv <= 2) and ulinear or (not ulinear and not vlinear and nu == 2 and nv > 2):
        st = Stream()                   # monoTriangulationFunBackend: no grid
        mono_fun([list(a.pts) for a in loop], comp_y, st)
        return st.prims, None, []
    poly = []
    for a in loop:                      # arcToMultDLines
        p = a.pts
        if len(p) == 2 or area(p[0], p[1], p[-1]) == 0.0:
            poly.append(list(p))
        else:
            poly += [[p[i], p[i + 1]] for i in range(len(p) - 1)]
    g = Grid(nu, nv, u0, u1, v0, v1)
    st, blocks = Stream(), []
    sample_mono_poly(poly, g, ulinear, vlinear, st, blocks)
    return st.prims, g, blocks
