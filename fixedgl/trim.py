"""GLU NURBS trim loops as libGLU reads them (for fixedgl/nurbs.py): pwl points, the
monotone arcs libGLU cuts a loop into, and the one trimmed region fixedgl draws.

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

fixedgl draws a surface whose trims are such loops, counter-clockwise (the region
kept), apart from each other (each then a region of its own in libGLU; one loop in
GLU_NURBS_TESSELLATOR mode). Any other trimming (holes, NURBS trim curves, other
shapes: libGLU's monotone-region tessellation, nurbtess) raises fixedgl.NotSupported.
"""
import numpy as np

from . import errors as _errors

F = np.float32
FEATURE = "trimmed GLU NURBS surfaces other than by counter-clockwise axis-aligned pwl rectangles"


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


def regions(trims, tessellator):
    """The trim loops as counter-clockwise rectangles apart from each other (one in
    GLU_NURBS_TESSELLATOR mode, where the order of several loops' triangles is not
    libGLU's), each (lo, hi, sides, bin); else NotSupported."""
    if len(trims) > 1 and tessellator:
        _errors.not_supported("gluEndSurface", FEATURE + f" in GLU_NURBS_TESSELLATOR mode ({len(trims)} trim loops)")
    out = [rectangle(loop) for loop in trims]
    for k, (lo, hi, _, _) in enumerate(out):
        for lo2, hi2, _, _ in out[:k]:
            if not any(hi[d] < lo2[d] or hi2[d] < lo[d] for d in (0, 1)):
                _errors.not_supported("gluEndSurface", FEATURE + "s apart (overlapping or touching trim loops)")
    return out


def rectangle(loop):
    """A trim loop as a counter-clockwise rectangle: (lo, hi, sides, bin) with sides
    {bottom, right, top, left} lists of points in loop order and bin the sides in the
    order of libGLU's bin; else NotSupported."""
    arcs, bin = [], []
    for kind, pieces in loop:
        if kind != "pwl":
            _errors.not_supported("gluEndSurface", FEATURE + " (a NURBS trim curve)")
        curve = monotone_arcs(pieces[0])
        arcs += curve
        bin.append([len(arcs) - len(curve) + k for k in range(len(curve))])
    # the bin: each curve's arc added first, then (from the last curve back) the arcs
    # monotonize cuts off, each put first
    order = [c[0] for c in bin[::-1] if c]
    for c in bin[::-1]:
        for k in c[1:]:
            order.insert(0, k)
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
    return lo, hi, sides, tuple(names[k] for k in order)
