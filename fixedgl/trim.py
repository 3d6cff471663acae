"""GLU NURBS trim loops as libGLU reads them (for fixedgl/nurbs.py): pwl points, the
monotone arcs libGLU cuts a loop into, the trimmed regions fixedgl draws, and libGLU's
split of their arcs at a line (the order its bins leave them in).

Facts from libGLU (mesa-glu 9.0's libnurbs, float arithmetic):
- gluPwlCurve's GLU_MAP1_TRIM_2 points drop a point within 1e-5 (in s and t) of the
  previous kept one; GLU_MAP1_TRIM_3 points are (s / w, t / w), none dropped.
- gluEndSurface adds, per loop and per curve, the curve's first pwl (a curve begun
  with gluBeginCurve keeps the others but libGLU never reads them) as one arc; the
  arcs' points are never checked for closing (only NURBS trim arcs are).
- Subdivider::monotonize cuts each arc where the sign (-, 0, +) of its s or t
  difference changes; an arc of no length disappears.
- A loop of four arcs, each along s or t, is slicer.cc's rectangle: split at the
  span and halving lines like the patch's own border and triangulated as one
  (triangulateRect / triangulateRectGen), the loop's points its sides.

- A NURBS trim curve is one arc a Bezier span (in libGLU's bin as a pwl curve each),
  sampled at Quilt::findRates' rate: order 2 by tessellateLinear (the pwl_* sides),
  above by tessellateNonlinear (arc_points; libGLU builds it with NOELIMINATION:
  every step kept).

regions() finds a surface whose trims are such loops (of pwl or order-2 NURBS curves),
counter-clockwise (the region kept), apart from each other (each then a region of its
own in libGLU's bins); it raises fixedgl.NotSupported for any other trimming, which
nurbs.py then draws through fixedgl/nurbtess.py (libGLU's monotone regions).
"""
from math import comb

import numpy as np

from . import errors as _errors

F = np.float32
FEATURE = "a trimmed GLU NURBS surface"


def pwl_points(pts, rational):
    """O_pwlcurve's points: [(s, t)] float32."""
    pts = np.asarray(pts, F)
    if rational:
        return [(F(p[0] / p[2]), F(p[1] / p[2])) for p in pts]
    out = []
    for p in pts:
        s, t = F(p[0]), F(p[1])
        if out and abs(float(out[-1][0]) - float(s)) <= 1e-5 and abs(float(out[-1][1]) - float(t)) <= 1e-5:
            continue
        out.append((s, t))
    return out


def monotone_arcs(pts):
    """Subdivider::monotonize: the arcs (point lists) of one pwl arc."""
    arcs, first, dirs, degenerate = [], 0, (None, None), True
    for i in range(len(pts) - 1):
        ds = [pts[i + 1][k] - pts[i][k] for k in (0, 1)]
        new = tuple(0 if d == 0 else (1 if d > 0 else -1) for d in ds)
        if new != dirs:
            if not degenerate:
                arcs.append(pts[first:i + 1])
            first, degenerate = i, ds[0] == 0 and ds[1] == 0
        dirs = new
    if not degenerate:
        arcs.append(pts[first:])
    return arcs


def regions(trims):
    """The trim loops as counter-clockwise rectangles apart from each other: ([(lo, hi,
    sides)], the arcs of libGLU's bin [(rectangle, side)], first first); else
    NotSupported."""
    out = [rectangle(loop) for loop in trims]
    for k, (lo, hi, _, _) in enumerate(out):
        for lo2, hi2, _, _ in out[:k]:
            if not any(hi[d] < lo2[d] or hi2[d] < lo[d] for d in (0, 1)):
                _errors.not_supported("gluEndSurface", FEATURE + " (trim rectangles overlapping or touching)")
    # the bin: each curve's arc added first, then (from the last curve back) the arcs
    # monotonize cuts off, each put first
    curves = [[(k, name) for name in c] for k, r in enumerate(out) for c in r[3] if c]
    order = [c[0] for c in curves[::-1]]
    for c in curves[::-1]:
        for arc in c[1:]:
            order.insert(0, arc)
    return [r[:3] for r in out], order


def rectangle(loop):
    """A trim loop as a counter-clockwise rectangle: (lo, hi, sides, curves) with sides
    {bottom, right, top, left} lists of points in loop order and curves each curve's
    arcs (their sides); else NotSupported."""
    arcs, curves = [], []
    for kind, pieces in loop:
        if kind == "nurbs":
            _errors.not_supported("gluEndSurface", FEATURE + " (a NURBS trim curve of order above 2)")
        # a pwl curve is one arc in libGLU's bin; an order-2 NURBS curve one a span
        for piece in pieces[:1] if kind == "pwl" else pieces:
            curve = monotone_arcs(piece)
            curves.append(range(len(arcs), len(arcs) + len(curve)))
            arcs += curve
    shape = FEATURE + " (this loop)"
    if len(arcs) != 4 or any(a[-1] != b[0] for a, b in zip(arcs, arcs[1:] + arcs[:1])):
        _errors.not_supported("gluEndSurface", shape)
    along = [0 if len({p[1] for p in a}) == 1 else 1 if len({p[0] for p in a}) == 1 else None for a in arcs]
    if None in along or along[0] == along[1]:
        _errors.not_supported("gluEndSurface", shape)
    s = [p[0] for a in arcs for p in a]
    t = [p[1] for a in arcs for p in a]
    lo, hi = (min(s), min(t)), (max(s), max(t))
    sides, names = {}, []
    for a, dim in zip(arcs, along):
        other = 1 - dim
        inc = bool(a[0][dim] < a[-1][dim])
        at_low = bool(a[0][other] == lo[other])
        name = (("top", "bottom"), ("left", "right"))[dim][at_low == (dim == 0)]
        # counter-clockwise: bottom and right increase, top and left decrease
        if name in sides:
            _errors.not_supported("gluEndSurface", shape)
        if inc != (name in ("bottom", "right")):
            _errors.not_supported("gluEndSurface", FEATURE + " (a clockwise loop)")
        sides[name] = list(a)
        names.append(name)
    return lo, hi, sides, [[names[k] for k in c] for c in curves]


# ---- libGLU's bins of arcs: the order its split leaves a rectangle's arcs in ----------
# (it decides the order of the crack fans, of the loops' triangles and of outlines)

SIDES = ("bottom", "right", "top", "left")       # a loop's sides, counter-clockwise


class Arc:
    """An arc of a rectangle's loop: its side, owner (the rectangle), end points, loop
    links and libGLU's itail flag."""
    __slots__ = ("side", "owner", "tail", "head", "prev", "next", "itail")

    def __init__(self, side, owner, tail, head):
        self.side, self.owner, self.tail, self.head = side, owner, tail, head
        self.prev = self.next = None
        self.itail = False


def loop_arcs(lo, hi, owner):
    """The four arcs of a rectangle, linked: {side: Arc}."""
    (s0, t0), (s1, t1) = lo, hi
    ends = {"bottom": ((s0, t0), (s1, t0)), "right": ((s1, t0), (s1, t1)), "top": ((s1, t1), (s0, t1)),
            "left": ((s0, t1), (s0, t0))}
    arcs = {n: Arc(n, owner, *ends[n]) for n in SIDES}
    for k, n in enumerate(SIDES):
        _link(arcs[n], arcs[SIDES[(k + 1) % 4]])
    return arcs


def _link(a, b):
    a.next, b.prev = b, a


def not_ported(what):
    _errors.not_supported("gluEndSurface", FEATURE + f" ({what})")


# classify_{head,tail}on{left,right}_{s,t}: (itail, the neighbour's far end: next head or
# prev tail, sign -> "in" / "out" / None: a ccw turn test, not ported), and for the
# neighbour on the line, when "in": {dim: the test on the neighbour's other coordinate}
_CLASSIFY = {
    "headonleft": (True, "prev", {1: "out", -1: None}, {0: lambda n: n.tail[1] > n.head[1],
                                                        1: lambda n: not n.tail[0] > n.head[0]}),
    "tailonleft": (False, "next", {1: "in", -1: None}, {0: lambda n: n.tail[1] > n.head[1],
                                                        1: lambda n: not n.tail[0] > n.head[0]}),
    "headonright": (True, "prev", {1: None, -1: "out"}, {0: lambda n: not n.tail[1] > n.head[1],
                                                         1: lambda n: n.tail[0] > n.head[0]}),
    "tailonright": (False, "next", {1: None, -1: "in"}, {0: lambda n: not n.tail[1] > n.head[1],
                                                         1: lambda n: n.tail[0] > n.head[0]}),
}


def split_bin(bin, dim, value):
    """Subdivider::split of a bin (arcs, first first) by the line dim = value, as
    libGLU's partition, classify, join and adopt order them: (low bin, high bin,
    the arcs cut, in the order cut). A cut arc's head part is a new Arc of the same
    side and owner; a join adds two Arcs along the line."""
    low, high, unknown, cut = [], [], [], []
    cat = {k: [] for k in _CLASSIFY}
    for a in bin:                               # partition
        td, hd = a.tail[dim] - value, a.head[dim] - value
        if (td > 0) != (hd > 0) and td != 0 and hd != 0:       # across: cut in two
            cut.append(a)
            p = list(a.tail)
            p[dim] = value
            b = Arc(a.side, a.owner, tuple(p), a.head)
            a.head = b.tail
            _link(b, a.next)
            _link(a, b)
            cat["tailonright" if td > 0 else "tailonleft"].insert(0, a)
            cat["headonleft" if td > 0 else "headonright"].insert(0, b)
        elif td > 0 or (td == 0 and hd > 0):
            (high if hd > 0 and td > 0 else cat["tailonright" if td > 0 else "headonright"]).insert(0, a)
        elif td < 0 or hd < 0:
            (low if hd < 0 and td < 0 else cat["tailonleft" if td < 0 else "headonleft"]).insert(0, a)
        else:
            unknown.insert(0, a)
    inter = []
    for name in ("headonleft", "tailonleft", "headonright", "tailonright"):
        itail, way, signs, tie = _CLASSIFY[name]
        out = low if name.endswith("left") else high
        for j in cat[name]:
            j.itail = itail
            n = getattr(j, way)
            far = (n.head if way == "next" else n.tail)[dim] - value
            verdict = signs[1 if far > 0 else -1] if far != 0 else ("in" if tie[dim](n) else "out")
            if verdict is None:
                not_ported("a turn at a split line")
            (inter if verdict == "in" else out).insert(0, j)
    key = lambda a: (a.tail if a.itail else a.head)[1 - dim]
    inter.sort(key=key, reverse=dim == 1)
    if len({key(a) for a in inter}) != len(inter):
        not_ported("arcs meeting a split line at one point")
    for j1, j2 in zip(inter[::2], inter[1::2]):
        _join(low, high, j1, j2, dim)
    for a in inter:
        (low if a.head[dim] <= value and a.tail[dim] <= value else high).insert(0, a)
    adopt(unknown, low, high)
    return low, high, cut


def adopt(unknown, low, high):
    """Bin::adopt: each arc on the split line after the next arc of its loop placed."""
    for k, orphan in enumerate(unknown):
        parent = orphan.next
        while parent is not orphan and parent in unknown[k:]:
            parent = parent.next
        if parent is not orphan:
            home = low if parent in low else high
            home.insert(home.index(parent) + 1, orphan)


def _join(low, high, j1, j2, dim):
    """join_s / join_t: two arcs along the line between the pair's loops."""
    if not (j1.tail[dim] < j1.head[dim] and j2.tail[dim] > j2.head[dim]):
        not_ported("misoriented arcs at a split line")           # libGLU's check_s / check_t: error 28
    if j1.owner is not j2.owner:
        not_ported("two loops joined at a split line")
    j1 = j1 if j1.itail else j1.next
    j2 = j2 if j2.itail else j2.next
    a, b = j1.tail, j2.tail
    if a == b:
        not_ported("a loop touching a split line")
    up = Arc(("right", "top")[dim], j1.owner, a, b)
    down = Arc(("left", "bottom")[dim], j1.owner, b, a)
    p1, p2 = j1.prev, j2.prev
    _link(up, j2)
    _link(down, j1)
    _link(p1, up)
    _link(p2, down)
    low.insert(0, up)
    high.insert(0, down)


# ---- NURBS trim curves: libGLU's sampling of a Bezier arc (arctess.cc) -----------------

def _power_row(order, k):
    """Bernstein-to-power coefficients of p**k for each control point (gl_Bernstein's
    row order - 1 - k)."""
    n = order - 1
    return [comb(n, i) * comb(n - i, k - i) * (-1) ** (k - i) if k >= i else 0 for i in range(order)]


def arc_velocity(cpts):
    """Mapdesc::calcVelocityNonrational / calcVelocityRational of a trim arc (float32):
    the bound on its first derivative's length in (s, t)."""
    cpts = np.asarray(cpts, F)
    if cpts.shape[1] == 3:
        if len({int(np.sign(w)) for w in cpts[:, 2]}) != 1:
            not_ported("a rational trim arc whose weights change sign")
        cpts = np.stack([cpts[:, 0] / cpts[:, 2], cpts[:, 1] / cpts[:, 2]], 1).astype(F)
    d = cpts[1:] - cpts[:-1]
    mag = max(F(F(a * a) + F(b * b)) for a, b in d)
    return F(F(len(cpts) - 1) * np.sqrt(F(mag), dtype=F))


def arc_points(cpts, geo_stepsize):
    """ArcTessellator::tessellateNonlinear (libGLU builds it with NOELIMINATION: every
    step kept) of one Bezier trim arc of order > 2, control points (order, 2) or
    (order, 3) homogeneous; geo_stepsize the patches' smallest step (Quilt::findRates).
    [(s, t)] float32, the end points exact."""
    cpts = np.asarray(cpts, F)
    order, rational = len(cpts), cpts.shape[1] == 3
    vel = arc_velocity(cpts)
    stepsize = F(F(geo_stepsize) * (F(1.0 / float(vel)) if vel > 1.0 else F(1)))
    size = max(F(cpts[:, 0].max() - cpts[:, 0].min()), F(cpts[:, 1].max() - cpts[:, 1].min()))
    nsteps = max(int(F(size / stepsize)), 1)
    dp = F(1.0 / nsteps)
    coeffs = []
    for c in range(cpts.shape[1]):
        row = []
        for k in range(order - 1, -1, -1):
            acc = F(0)
            for m, x in zip(_power_row(order, k), cpts[:, c]):
                acc = F(acc + F(F(m) * x))
            row.append(acc)
        coeffs.append(row)

    def point(k):
        c = cpts[k]
        return (F(c[0] / c[2]), F(c[1] / c[2])) if rational else (F(c[0]), F(c[1]))
    out = [point(0)]
    for step in range(1, nsteps):
        p = F(dp * F(step))
        vals = []
        for row in coeffs:
            acc = row[0]
            for a in row[1:]:
                acc = F(F(acc * p) + a)
            vals.append(acc)
        out.append((F(vals[0] / vals[2]), F(vals[1] / vals[2])) if rational else (vals[0], vals[1]))
    out.append(point(order - 1))
    return out
