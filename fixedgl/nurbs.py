"""GLU NURBS curves and surfaces, sampled and drawn as libGLU's libnurbs does.

libGLU (SGI's sample implementation, mesa-glu 9.0) converts each B-spline to Bezier
spans and, in its default renderer mode, draws them through GL evaluators; so does
this module, with libGLU's float (REAL) arithmetic step by step, and fixedgl's
evaluators (evaluators.py, Mesa's arithmetic) do the rest. Facts from libGLU:

- gluEndSurface / gluEndCurve draw. With GLU_AUTO_LOAD_MATRIX on, gluBeginSurface /
  gluBeginCurve read the modelview, projection and viewport: vmat = modelview x projection (float, row
  vectors), the culling matrix is vmat, the sampling matrix vmat with its x column
  scaled by width / 2, y by height / 2 and z zeroed.
- A surface: glPushAttrib(GL_EVAL_BIT), glPolygonMode(GL_FRONT_AND_BACK, GL_FILL or,
  for GLU_OUTLINE_POLYGON / GLU_OUTLINE_PATCH, GL_LINE); per Bezier patch glMap2f and
  glEnable of each map; at the end glPopAttrib and the front and back polygon modes
  read at the start put back.
- Sampling (GLU_PATH_LENGTH, the default): the patch's control points through the
  sampling matrix, divided by w; ms = the largest first s-difference length times
  (order - 1) / range (mt likewise in t), the step tolerance / (2 ms), at most the
  range; each border's step from its own row or column: tolerance / velocity. A step
  below range / GLU_U_STEP (100) halves the patch, in t and s alternately, 6 times at
  most. GLU_PARAMETRIC_ERROR uses the second differences (patch.cc's formulas).
- The patch's border is cut in 1 + (int)(length / step) pieces; inside, a grid of
  1 + (int)(range / du) u lines and (int)(range / dv) v lines, evenly spaced (float
  sums) strictly inside. The grid is glMapGrid2d + glEvalMesh2; the band between the
  grid and each border is triangle fans of glEvalCoord2f (libGLU's evalUStrip /
  evalVStrip); a coarse patch (at most 2 lines) is fans and a quad strip of its
  border points alone (slicer.cc's triangulateRect).
- GLU_OUTLINE_PATCH draws each border as a GL_LINE_STRIP of glEvalCoord2f.
- A curve: glPushAttrib(GL_EVAL_BIT), per span glMap1f + glEnable, then
  glMapGrid1f(n, u0, u1) and glEvalMesh1(GL_LINE, 0, n), n = 1 + (int)(range / step).
- GL errors libGLU's calls set are recorded, not raised (glGetError reads them); bad
  GLU use calls the GLU_NURBS_ERROR callback with the GLU code, nothing is raised.
- In a display list libGLU's GL calls are compiled: the sampling is the one of compile
  time; here the vertices are evaluated then, into the list.
- GLU_NURBS_TESSELLATOR mode: the same sampling, no GL evaluator: libGLU's own float
  evaluator gives each vertex (and normal, with a GLU_NURBS_NORMAL callback: auto
  normals) to the callbacks; a surface's grid is quad strips, its patches evaluated at
  gluEndSurface newest first; glPushAttrib(GL_EVAL_BIT) and glPopAttrib still happen.

- The border (or the trim rectangles) is a bin of arcs split at every span line
  (splitInS / splitInT: binary halving over the breakpoints, the domain's ends
  included) and at each halving (samplingSplit), as libGLU's split orders them
  (trim.split_bin); a halving line that cuts a side between two points draws a fan of
  the side's two points and the cut point (arc_split's crack filler). Each rectangle
  of a bin is sliced in the order of its first arc in the bin; GLU_OUTLINE_PATCH draws
  from that arc back along the loop.
- Trimming (fixedgl/trim.py): the trim loops are read and checked as libGLU's, GLU
  errors included; counter-clockwise axis-aligned rectangles (pwl or order-2 NURBS
  trim curves) apart from each other
  are drawn (their sides the loops' points, the cut lines tessellated as the border);
  NURBS trim curves are sampled first (Subdivider::decompose: trim.arc_points at
  findRates' rate). Other trim regions go through fixedgl/nurbtess.py:
  libGLU's bins of pwl arcs split where the region is not t-monotone, each piece
  sampled by its monotone tessellator (a rectangle by _slice); the draws are kept
  until all are known, so the cases not ported raise fixedgl.NotSupported at
  gluEndSurface before any GL call.
"""
import functools
from collections import OrderedDict

import numpy as np

from . import current as _current
from . import errors as _errors
from . import evaluators as _ev
from . import nurbtess as _nt
from . import trim as _trim
from .enums import GL, GLU

F = np.float32
MAXORDER = 24                   # libnurbs' MAXORDER
MAX_SUBDIVISIONS = 6            # Renderhints::subdivisions

# libnurbs' sampling methods (nurbsconsts.h)
N_NOSAMPLING, N_DOMAIN, N_PARAM, N_PATH, N_OBJ_PARA, N_OBJ_PATH = 0.0, 2.0, 5.0, 6.0, 8.0, 9.0
_METHODS = {GLU["GLU_PATH_LENGTH"]: N_PATH, GLU["GLU_PARAMETRIC_ERROR"]: N_PARAM,
            GLU["GLU_DOMAIN_DISTANCE"]: N_DOMAIN, GLU["GLU_OBJECT_PARAMETRIC_ERROR"]: N_OBJ_PARA,
            GLU["GLU_OBJECT_PATH_LENGTH"]: N_OBJ_PATH}
FILL, OUTLINE_POLYGON, OUTLINE_PATCH = GLU["GLU_FILL"], GLU["GLU_OUTLINE_POLYGON"], GLU["GLU_OUTLINE_PATCH"]
INVALID_ENUM, INVALID_VALUE = GLU["GLU_INVALID_ENUM"], GLU["GLU_INVALID_VALUE"]
NURBS_ERROR1 = GLU["GLU_NURBS_ERROR1"]

# maps libGLU defines: type -> (dimensions, rational, coordinates, vertex map), and the
# tessellator's evaluator machine (slot) of each
_MAPS, _SLOTS = {}, {}
for _n in (1, 2):
    for _kind, _rat, _k, _slot in (("VERTEX_3", 0, 3, "vertex"), ("VERTEX_4", 1, 4, "vertex"),
                                   ("NORMAL", 0, 3, "normal"), ("COLOR_4", 0, 4, "color"), ("INDEX", 0, 1, "color"),
                                   ("TEXTURE_COORD_1", 0, 1, "tex"), ("TEXTURE_COORD_2", 0, 2, "tex"),
                                   ("TEXTURE_COORD_3", 0, 3, "tex"), ("TEXTURE_COORD_4", 1, 4, "tex")):
        _MAPS[GL[f"GL_MAP{_n}_{_kind}"]] = (_n, _rat, _k, _slot == "vertex")
        _SLOTS[GL[f"GL_MAP{_n}_{_kind}"]] = _slot
TRIM_TYPES = (GLU["GLU_MAP1_TRIM_2"], GLU["GLU_MAP1_TRIM_3"])

E_BIT = GL["GL_EVAL_BIT"]
FRONT, BACK, FRONT_AND_BACK = GL["GL_FRONT"], GL["GL_BACK"], GL["GL_FRONT_AND_BACK"]
GL_FILL, GL_LINE = GL["GL_FILL"], GL["GL_LINE"]
TRIANGLE_FAN, QUAD_STRIP, LINE_STRIP = GL["GL_TRIANGLE_FAN"], GL["GL_QUAD_STRIP"], GL["GL_LINE_STRIP"]


# gluErrorString's text for GLU_NURBS_ERROR1..37, as libGLU's
ERROR_STRINGS = dict(zip(range(NURBS_ERROR1, NURBS_ERROR1 + 37), (
    'spline order un-supported',
    'too few knots',
    'valid knot range is empty',
    'decreasing knot sequence knot',
    'knot multiplicity greater than order of spline',
    'gluEndCurve() must follow gluBeginCurve()',
    'gluBeginCurve() must precede gluEndCurve()',
    'missing or extra geometric data',
    "can't draw piecewise linear trimming curves",
    'missing or extra domain data',
    'missing or extra domain data',
    'gluEndTrim() must precede gluEndSurface()',
    'gluBeginSurface() must precede gluEndSurface()',
    'curve of improper type passed as trim curve',
    'gluBeginSurface() must precede gluBeginTrim()',
    'gluEndTrim() must follow gluBeginTrim()',
    'gluBeginTrim() must precede gluEndTrim()',
    'invalid or missing trim curve',
    'gluBeginTrim() must precede gluPwlCurve()',
    'piecewise linear trimming curve referenced twice',
    'piecewise linear trimming curve and nurbs curve mixed',
    'improper usage of trim data type',
    'nurbs curve referenced twice',
    'nurbs curve and piecewise linear trimming curve mixed',
    'nurbs surface referenced twice',
    'invalid property',
    'gluEndSurface() must follow gluBeginSurface()',
    'intersecting or misoriented trim curves',
    'intersecting trim curves',
    'UNUSED',
    'unconnected trim curves',
    'unknown knot error',
    'negative vertex count encountered',
    'negative byte-stride encounteed',
    'unknown type descriptor',
    'null control point reference',
    'duplicate point on piecewise linear trimming curve',
)))

# ---- the renderer object -------------------------------------------------------------

class Nurbs:
    """A gluNewNurbsRenderer object: its properties, callbacks and the surface or curve
    being described."""

    def __init__(self):
        self.pixel_tolerance = F(50.0)
        self.error_tolerance = F(0.5)
        self.s_steps = self.t_steps = F(100.0)
        self.method = N_PATH
        self.domain_rates = (F(100.0), F(100.0))
        self.domain_optimized = False       # libGLU sets it for GLU_DOMAIN_DISTANCE and never clears it
        self.culling = False
        self.display = FILL
        self.autoload = True
        self.smat = np.eye(4, dtype=F)
        self.cmat = np.eye(4, dtype=F)
        self.error_callback = None
        self.callbacks = {}                 # GLU_NURBS_BEGIN... -> function (tessellator mode)
        self.user_data = None
        self.tessellator = False            # GLU_NURBS_MODE
        self.in_surface = self.in_curve = self.in_trim = 0
        self.surface_pieces, self.curve_pieces = [], []
        self.trims = []                     # loops of curves [kind ("pwl" / "nurbs" / None), pieces]
        self.trim_curve = None              # the curve of a loop being described
        self.valid = True

    # ---- properties

    def set_property(self, prop, value):
        value = F(value)
        if prop == GLU["GLU_AUTO_LOAD_MATRIX"]:
            self.autoload = bool(value)
        elif prop == GLU["GLU_CULLING"]:
            self.culling = value != 0
        elif prop == GLU["GLU_SAMPLING_METHOD"]:
            method = _METHODS.get(int(value)) if value == int(value) else None
            if method is None:
                return self.error(INVALID_VALUE)
            if method == N_DOMAIN:
                self.domain_optimized = True
            elif method in (N_OBJ_PARA, N_OBJ_PATH):
                self.autoload = False
                self.smat = np.eye(4, dtype=F)
            self.method = method
        elif prop == GLU["GLU_SAMPLING_TOLERANCE"]:
            self.pixel_tolerance = value
        elif prop == GLU["GLU_PARAMETRIC_TOLERANCE"]:
            self.error_tolerance = value
        elif prop == GLU["GLU_DISPLAY_MODE"]:
            if value not in (FILL, OUTLINE_POLYGON, OUTLINE_PATCH):
                return self.error(INVALID_VALUE)
            self.display = int(value)
        elif prop in (GLU["GLU_U_STEP"], GLU["GLU_V_STEP"]):
            steps = max(value, F(0))
            if prop == GLU["GLU_U_STEP"]:
                self.s_steps, self.domain_rates = steps, (value, self.domain_rates[1])
            else:
                self.t_steps, self.domain_rates = steps, (self.domain_rates[0], value)
        elif prop == GLU["GLU_NURBS_MODE"]:
            if value not in (GLU["GLU_NURBS_RENDERER"], GLU["GLU_NURBS_TESSELLATOR"]):
                return self.error(INVALID_ENUM)
            self.tessellator = value == GLU["GLU_NURBS_TESSELLATOR"]
        else:
            return self.error(INVALID_ENUM)

    def get_property(self, prop):
        """The value libGLU's gluGetNurbsProperty writes, or None (GLU_INVALID_ENUM)."""
        if prop == GLU["GLU_AUTO_LOAD_MATRIX"]:
            return float(self.autoload)
        if prop == GLU["GLU_CULLING"]:
            return float(self.culling)
        if prop == GLU["GLU_SAMPLING_METHOD"]:
            return float({v: k for k, v in _METHODS.items()}[self.method])
        values = {GLU["GLU_SAMPLING_TOLERANCE"]: self.pixel_tolerance,
                  GLU["GLU_PARAMETRIC_TOLERANCE"]: self.error_tolerance,
                  GLU["GLU_U_STEP"]: self.s_steps, GLU["GLU_V_STEP"]: self.t_steps,
                  GLU["GLU_DISPLAY_MODE"]: self.display,
                  GLU["GLU_NURBS_MODE"]: GLU["GLU_NURBS_TESSELLATOR" if self.tessellator else "GLU_NURBS_RENDERER"]}
        if prop in values:
            return float(values[prop])
        self.error(INVALID_ENUM)
        return None

    def callback(self, name, *args):
        """libGLU's dispatch: the _DATA form (with the user data) first, else the plain one."""
        f = self.callbacks.get(GLU[f"GLU_NURBS_{name}_DATA"])
        if f is not None:
            return f(*args, self.user_data)
        f = self.callbacks.get(GLU[f"GLU_NURBS_{name}"])
        if f is not None:
            f(*args)

    def error(self, code):
        if self.error_callback is not None:
            self.error_callback(code)

    def nurbs_error(self, n):
        self.error(NURBS_ERROR1 + n - 1)

    def load_matrices(self, model, proj, viewport):
        """libGLU's useGLMatrices: model, proj column-major (16 floats each)."""
        vmat = _mult(np.asarray(model, F).reshape(4, 4), np.asarray(proj, F).reshape(4, 4))
        self.cmat = vmat
        xsize, ysize = F(0.5 * float(viewport[2])), F(0.5 * float(viewport[3]))
        smat = vmat.copy()
        smat[:, 0] = vmat[:, 0] * xsize
        smat[:, 1] = vmat[:, 1] * ysize
        smat[:, 2] = 0
        self.smat = smat

    def _autoload(self, s):
        if self.autoload:
            g = lambda p: s.get(GL[p])
            self.load_matrices(g("GL_MODELVIEW_MATRIX"), g("GL_PROJECTION_MATRIX"), g("GL_VIEWPORT"))

    # ---- begin / end

    def begin_surface(self):
        if self.in_surface:
            self.nurbs_error(27)
            self.end_surface()
        self.in_surface, self.surface_pieces, self.valid, self.trims = 1, [], True, []
        self._autoload(_current.state())

    def end_surface(self):
        if self.in_trim:
            self.nurbs_error(12)
            self.end_trim()
        if not self.in_surface:
            return self.nurbs_error(13)
        self.in_surface = 0
        (pieces, self.surface_pieces), (trims, self.trims) = (self.surface_pieces, []), (self.trims, [])
        if self.valid and pieces:
            _draw_surface(self, _current.state(), pieces, trims)

    def begin_trim(self):
        if not self.in_surface:
            self.nurbs_error(15)
            self.begin_surface()
            self.in_surface = 2
        if self.in_trim:
            self.nurbs_error(16)
            self.end_trim()
        self.in_trim = 1
        self.trims.append([])

    def end_trim(self):
        if not self.in_trim:
            return self.nurbs_error(17)
        self.in_trim = 0
        if not self.trims[-1]:
            self.nurbs_error(18)
            self.valid = False

    def begin_curve(self):
        if self.in_curve:
            self.nurbs_error(6)
            self.end_curve()
        self.in_curve = 1
        if self.in_trim:                # a piece of the loop: nothing drawn, no matrices read
            self.trim_curve = [None, []]
            self.trims[-1].append(self.trim_curve)
            return
        self.curve_pieces, self.valid = [], True
        self._autoload(_current.state())

    def end_curve(self):
        if not self.in_curve:
            return self.nurbs_error(7)
        self.in_curve = 0
        if self.in_trim:
            return
        pieces, self.curve_pieces = self.curve_pieces, []
        if self.valid and pieces:
            _draw_curve(self, _current.state(), pieces)
        elif self.valid:
            self.nurbs_error(9)         # libGLU: a curve of no NURBS curve

    def surface(self, sknots, tknots, control, sorder, torder, type):
        """gluNurbsSurface: control (s count, t count, coordinates)."""
        if type not in _MAPS or _MAPS[type][0] != 2:
            self.nurbs_error(35)
            self.valid = False
            return
        for knots, order in ((sknots, sorder), (tknots, torder)):
            e = _check_knots(knots, order)
            if e:
                return self.nurbs_error(e)
        if not self.in_surface:         # libGLU's implicit surface (also one gluBeginTrim began)
            self.begin_surface()
            self.in_surface = 2
        self.surface_pieces.append(_Quilt(type, (sknots, tknots), control, (sorder, torder)))
        if self.in_surface == 2:
            self.end_surface()

    def _trim_piece(self, kind, piece):
        """A pwl or NURBS piece of the loop being described (libGLU's do_pwlcurve /
        do_nurbscurve in a trim): in its own curve unless gluBeginCurve began one."""
        if not self.in_curve:
            self.begin_curve()
            self.in_curve = 2
        curve = self.trim_curve
        if curve[0] is None:
            curve[0] = kind
        elif curve[0] != kind:
            self.nurbs_error(21 if kind == "pwl" else 24)
            self.valid = False
            return
        curve[1].append(piece)
        if self.in_curve == 2:
            self.end_curve()

    def pwl_curve(self, count, pts, stride, type):
        """gluPwlCurve: pts (count, 2 or 3) float32."""
        if type not in _MAPS and type not in TRIM_TYPES:
            self.nurbs_error(35)
        elif type not in TRIM_TYPES:
            self.nurbs_error(22)
        elif count < 0:
            self.nurbs_error(33)
        elif stride < 0:
            self.nurbs_error(34)
        elif not self.in_trim:
            return self.nurbs_error(19)
        else:
            return self._trim_piece("pwl", _trim.pwl_points(pts, type == TRIM_TYPES[1]))
        self.valid = False

    def curve(self, knots, control, order, type):
        trim = type in TRIM_TYPES
        if not trim and (type not in _MAPS or _MAPS[type][0] != 1):
            self.nurbs_error(35)
            self.valid = False
            return
        e = _check_knots(knots, order)
        if e:
            return self.nurbs_error(e)
        if self.in_trim:
            if not trim:
                _errors.not_supported("gluNurbsCurve", f"a curve of type {type:#x} in a trim loop")
            return self._trim_piece("nurbs", (knots, control, order, type))
        if trim:
            _errors.not_supported("gluNurbsCurve", "a GLU_MAP1_TRIM curve outside gluBeginTrim / gluEndTrim")
        implicit = not self.in_curve
        if implicit:
            self.begin_curve()
        self.curve_pieces.append(_Quilt(type, (knots,), control, (order,)))
        if implicit:
            self.end_curve()


def _mult(a, b):
    """libGLU's multmatrix4d: row i of a times b, float, summed left to right."""
    out = np.zeros((4, 4), F)
    for i in range(4):
        for j in range(4):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j] + a[i, 3] * b[3, j]
    return out


def _check_knots(knots, order):
    """Knotvector::validate's error number (0: valid)."""
    n = len(knots)
    if order < 1 or order > MAXORDER:
        return 1
    if n < 2 * order:
        return 2
    if knots[n - order] - knots[order - 1] < 1e-5:
        return 3
    if any(knots[i] > knots[i + 1] for i in range(n - 1)):
        return 4
    multi = 1
    for k in range(n - 1, 0, -1):
        if knots[k] - knots[k - 1] < 1e-5:
            multi += 1
            continue
        if multi > order:
            return 5
        multi = 1
    return 5 if multi > order else 0


# ---- B-spline to Bezier ----------------------------------------------------------------

def _bezier_spans(knots, cps, order):
    """Breakpoints and the Bezier control points (order, ...) of each span along axis 0,
    each point the blossom f(a..a, b..b) evaluated by de Boor's scheme in float."""
    p = order - 1
    bps, spans = [], []
    for j in range(p, cps.shape[0]):
        a, b = knots[j], knots[j + 1]
        if not a < b:
            continue
        bez = []
        for i in range(order):
            us = [a] * (p - i) + [b] * i
            d = [cps[j - p + r].copy() for r in range(order)]
            for r in range(1, p + 1):
                for ii in range(p, r - 1, -1):
                    t0 = knots[j - p + ii]
                    alpha = (us[r - 1] - t0) / (knots[j + 1 + ii - r] - t0)
                    d[ii] = d[ii - 1] * (F(1) - alpha) + d[ii] * alpha
            bez.append(d[p])
        if not bps:
            bps.append(a)
        bps.append(b)
        spans.append(np.stack(bez).astype(F))
    return bps, spans


SPANS_KEPT = 256         # conversions kept: a program draws the same surfaces each frame
_SPANS = OrderedDict()  # (knots, control points, orders) -> _convert's (breaks, spans)


def _convert(knots, cps, orders):
    """The Bezier spans of a curve or surface: (breaks per axis, spans), read-only
    (_Quilt shares them between conversions of equal input)."""
    if len(knots) == 1:
        breaks, spans = _bezier_spans(knots[0], cps, orders[0])
        breaks = [breaks]
    else:
        sb, srows = _bezier_spans(knots[0], cps, orders[0])
        breaks, spans = [sb, None], []
        for rows in srows:          # (sorder, tcount, k) -> along t
            tb, tcols = _bezier_spans(knots[1], rows.transpose(1, 0, 2), orders[1])
            breaks[1] = tb
            spans.append([c.transpose(1, 0, 2).copy() for c in tcols])
    for a in (spans if len(knots) == 1 else [c for row in spans for c in row]):
        a.setflags(write=False)
    return breaks, spans


class _Quilt:
    """One map of a surface or curve as Bezier spans (libGLU's Quilt)."""

    def __init__(self, type, knots, control, orders):
        self.type = type
        _, self.rational, self.k, self.vertex = _MAPS[type]
        self.orders = orders
        knots = [np.asarray(kn, F).reshape(-1) for kn in knots]
        cps = np.asarray(control, F)
        key = (tuple(kn.tobytes() for kn in knots), cps.tobytes(), cps.shape, tuple(orders))
        done = _SPANS.get(key)
        if done is None:
            done = _SPANS[key] = _convert(knots, cps, orders)
            if len(_SPANS) > SPANS_KEPT:
                _SPANS.popitem(last=False)
        else:
            _SPANS.move_to_end(key)
        breaks, spans = done
        self.breaks = list(breaks)
        self.spans = [s if isinstance(s, np.ndarray) else list(s) for s in spans]

    def span_of(self, dim, lo):
        b = self.breaks[dim]
        for i in range(len(b) - 1):
            if b[i] <= lo < b[i + 1]:
                return i
        return len(b) - 2


def _union(quilts, dim):
    vals = sorted({float(v) for q in quilts for v in q.breaks[dim]})
    return [F(v) for v in vals]


# ---- GL output (libGLU's GL calls: errors recorded, not raised) ------------------------

class _Caps:
    """The state's enables with the maps libGLU enabled on: in a display list glEnable
    is recorded, not run, and the evaluation happens now."""

    def __init__(self, caps):
        self.caps, self.on = caps, set()

    def __getitem__(self, cap):
        return cap in self.on or self.caps[cap]


class _View:
    """The state as the evaluators see it (with _Caps). Between group() and ungroup()
    its cached meshes (a rectangle's fans and grid) are gathered into one."""

    def __init__(self, s):
        self._s, self.caps = s, _Caps(s.caps)
        self.meshes, self.depth = None, 0

    def __getattr__(self, name):
        return getattr(self._s, name)

    def draw_mesh(self, key, build):
        if self.meshes is None:
            return self._s.draw_mesh(key, build)
        self.meshes.append((key, build))

    def group(self):                # nested groups gather into the outermost
        self.depth += 1
        if self.depth == 1:
            self.meshes = []

    def ungroup(self):
        self.depth -= 1
        if self.depth:
            return
        meshes, self.meshes = self.meshes, None
        if len(meshes) == 1:
            self._s.draw_mesh(*meshes[0])
        elif meshes:
            self._s.draw_mesh(("group",) + tuple(k for k, _ in meshes),
                              lambda: _ev.join([build() for _, build in meshes]))


class _Out:
    def __init__(self, s):
        self.s, self.view = s, _View(s)

    def fail(self, e):
        if e:
            self.s.fail(e)

    def map(self, q, idx, lo, hi):
        """glMap1f / glMap2f of span idx of quilt q over [lo, hi], and glEnable."""
        ev = self.s.evaluators
        if len(q.orders) == 1:
            pts = q.spans[idx]
            e = ev.set_map(False, q.type, (lo[0], hi[0]), q.k, q.orders[0], None, 0, 0, pts.reshape(-1))
        else:
            pts = q.spans[idx[0]][idx[1]]
            e = ev.set_map(True, q.type, (lo[0], hi[0]), q.orders[1] * q.k, q.orders[0],
                           (lo[1], hi[1]), q.k, q.orders[1], pts.reshape(-1))
        self.fail(e)
        self.fail(self.s.enable(q.type, True))
        self.view.caps.on.add(q.type)

    def prims(self, prims):
        """Primitives [(mode, [(u, v), ...])], each glBegin, glEvalCoord2f..., glEnd
        (evaluated together: the same float32 values as one by one)."""
        s = self.s
        if not prims:
            return
        uv = np.array([p for _, pts in prims for p in pts], F).reshape(-1, 2)

        def evaluate():
            return s.evaluators.eval2(self.view.caps, uv[:, 0].copy(), uv[:, 1].copy())
        key = _ev.cache_key(s, self.view.caps, True)
        if key is None:             # into the batch (no vertex map on: empty primitives)
            vals = evaluate()
            start = 0
            for mode, pts in prims:
                self.fail(s.begin(mode))
                if vals is not None:
                    _ev.emit(s, vals, np.arange(start, start + len(pts)))
                start += len(pts)
                self.fail(s.end())
            return
        counts = [len(pts) for _, pts in prims]

        def pieces():
            ends = np.cumsum(counts)
            return [(mode, np.arange(e - c, e)) for (mode, _), c, e in zip(prims, counts, ends)]
        _ev.draw(self.view, ("evalprims", key, uv.tobytes(), tuple(m for m, _ in prims), tuple(counts)),
                 evaluate, pieces)

    def grid2(self, nu, u0, u1, nv, v0, v1, mode):
        self.fail(self.s.evaluators.set_grid2(nu, u0, u1, nv, v0, v1))
        self.fail(_ev.eval_mesh2(self.view, mode, 0, nu, 0, nv))

    def mesh(self, nu, u0, u1, nv, v0, v1, rows, mode):
        """glMapGrid2f and a glEvalMesh2(mode, ...) a row (i1, i2, j1, j2)."""
        self.fail(self.s.evaluators.set_grid2(nu, u0, u1, nv, v0, v1))
        for i1, i2, j1, j2 in rows:
            self.fail(_ev.eval_mesh2(self.view, mode, i1, i2, j1, j2))

    def grid1(self, n, u0, u1):
        self.fail(self.s.evaluators.set_grid1(n, u0, u1))
        self.fail(_ev.eval_mesh1(self.view, GL_LINE, 0, n))

    def begin_surface(self, wire):
        s = self.s
        self.saved = tuple(int(m) for m in s.get(GL["GL_POLYGON_MODE"]))
        self.fail(s.push_attrib(E_BIT))
        self.fail(s.set_polygon_mode(FRONT_AND_BACK, GL_LINE if wire else GL_FILL))

    def end_surface(self):
        s = self.s
        self.fail(s.pop_attrib())
        self.fail(s.set_polygon_mode(FRONT, self.saved[0]))
        self.fail(s.set_polygon_mode(BACK, self.saved[1]))

    def begin_curve(self):
        self.fail(self.s.push_attrib(E_BIT))

    def end_curve(self):
        self.fail(self.s.pop_attrib())


class _Tess(_Out):
    """GLU_NURBS_TESSELLATOR mode: libGLU's internal evaluator (insurfeval.cc,
    incurveeval.cc) and the GLU_NURBS_BEGIN / VERTEX / NORMAL / COLOR /
    TEXTURE_COORD / END callbacks instead of GL evaluators. A surface's strips are kept
    per patch (the newest patch first) and evaluated at its end, as libGLU does."""


    def __init__(self, s, nurb):
        super().__init__(s)
        self.nurb = nurb
        self.meshes = []                # [(maps {slot: (pts, lo, hi)}, strips [(mode, uv)])], newest first
        self.maps = {}                  # the evaluator machines: slot -> (control points, lo, hi)
        self.grid = None

    def map(self, q, idx, lo, hi):
        slot = _SLOTS[q.type]
        pts = q.spans[idx] if len(q.orders) == 1 else q.spans[idx[0]][idx[1]]
        if len(q.orders) == 1:
            self.maps[slot] = (pts, lo, hi)
            return
        if not self.meshes or slot in self.meshes[0][0]:
            self.meshes.insert(0, ({}, []))
        self.meshes[0][0][slot] = (pts, lo, hi)

    def prims(self, prims):
        if not self.meshes:
            self.meshes.insert(0, ({}, []))
        self.meshes[0][1].extend((mode, list(pts)) for mode, pts in prims if pts)

    def grid2(self, nu, u0, u1, nv, v0, v1, mode):
        """mapmesh2f's strips of the whole grid: quad strips along the longer side."""
        u0, u1, v0, v1 = F(u0), F(u1), F(v0), F(v1)
        du, dv = (u1 - u0) / F(nu), (v1 - v0) / F(nv)
        at = lambda i, n, a0, a1, d: a1 if i == n else F(a0 + F(i) * d)
        strips = []
        if nu >= nv:
            for i in range(nu):
                a, b = at(i, nu, u0, u1, du), at(i + 1, nu, u0, u1, du)
                strips.append((QUAD_STRIP, [p for j in range(nv, -1, -1)
                                            for p in ((a, at(j, nv, v0, v1, dv)), (b, at(j, nv, v0, v1, dv)))]))
        else:
            for i in range(nv):
                a, b = at(i, nv, v0, v1, dv), at(i + 1, nv, v0, v1, dv)
                strips.append((QUAD_STRIP, [p for j in range(nu, -1, -1)
                                            for p in ((at(j, nu, u0, u1, du), b), (at(j, nu, u0, u1, du), a))]))
        self.prims(strips)

    def mesh(self, nu, u0, u1, nv, v0, v1, rows, mode):
        """mapmesh2f's quad strips of rows (i1, i2, j1, j2) of the grid (any mode)."""
        u0, u1, v0, v1 = F(u0), F(u1), F(v0), F(v1)
        du, dv = (u1 - u0) / F(nu), (v1 - v0) / F(nv)
        at = lambda i, n, a0, a1, d: a1 if i == n else F(a0 + F(i) * d)
        strips = []
        for i1, i2, j1, j2 in rows:
            if nu >= nv:
                for i in range(i1, i2):
                    a, b = at(i, nu, u0, u1, du), at(i + 1, nu, u0, u1, du)
                    strips.append((QUAD_STRIP, [p for j in range(j2, j1 - 1, -1)
                                                for p in ((a, at(j, nv, v0, v1, dv)), (b, at(j, nv, v0, v1, dv)))]))
            else:
                for i in range(j1, j2):
                    a, b = at(i, nv, v0, v1, dv), at(i + 1, nv, v0, v1, dv)
                    strips.append((QUAD_STRIP, [p for j in range(i2, i1 - 1, -1)
                                                for p in ((at(j, nu, u0, u1, du), b), (at(j, nu, u0, u1, du), a))]))
        self.prims(strips)

    def grid1(self, n, u0, u1):
        u0, u1 = F(u0), F(u1)
        du = (u1 - u0) / F(n)
        us = np.array([u1 if i == n else F(u0 + F(i) * du) for i in range(n + 1)], F)
        self.nurb.callback("BEGIN", LINE_STRIP)
        values = {slot: _curve_eval(pts, lo[0], hi[0], us) for slot, (pts, lo, hi) in self.maps.items()}
        for i in range(len(us)):
            for slot, name in (("tex", "TEXTURE_COORD"), ("color", "COLOR"), ("normal", "NORMAL"),
                               ("vertex", "VERTEX")):
                if slot in values:
                    self.nurb.callback(name, values[slot][i])
        self.nurb.callback("END")

    def begin_surface(self, wire):
        self.fail(self.s.push_attrib(E_BIT))

    def end_surface(self):
        nurb, maps = self.nurb, {}
        auto = any(GLU[n] in nurb.callbacks for n in ("GLU_NURBS_NORMAL", "GLU_NURBS_NORMAL_DATA"))
        for mesh_maps, strips in self.meshes:
            maps.update(mesh_maps)          # libGLU's machines keep a map a later patch lacks
            for mode, uv in strips:
                nurb.callback("BEGIN", mode)
                for values in _surface_eval(maps, np.array(uv, F).reshape(-1, 2), auto):
                    for name, v in values:
                        nurb.callback(name, v)
                nurb.callback("END")
        self.fail(self.s.pop_attrib())

    def begin_curve(self):
        pass

    def end_curve(self):
        pass


# ---- surfaces ------------------------------------------------------------------------

def _draw_surface(nurb, s, quilts, trims=()):
    verts = [q for q in quilts if q.vertex]
    if not verts:
        return
    vq = verts[0]
    if nurb.culling and _culled(nurb, vq):
        return
    if trims:
        trims = _sample_trims(nurb, quilts, vq, trims)
        try:
            regions = _trim.regions(trims)
        except _errors.NotSupported:
            regions = None              # not rectangles apart: libGLU's monotone regions
        if regions is None:
            return _draw_regions(nurb, s, quilts, vq, trims)
        return _draw_trimmed(nurb, s, quilts, vq, regions)
    out = _Tess(s, nurb) if nurb.tessellator else _Out(s)
    wire = nurb.display != FILL
    out.begin_surface(wire)
    sb, tb = _union(quilts, 0), _union(quilts, 1)
    optimize = nurb.domain_optimized and nurb.display != OUTLINE_PATCH
    orders = None if optimize else _border_orders(tuple(sb), tuple(tb))
    for i in range(len(sb) - 1):
        for j in range(len(tb) - 1):
            lo, hi = (sb[i], tb[j]), (sb[i + 1], tb[j + 1])
            for q in quilts:
                si, ti = q.span_of(0, lo[0]), q.span_of(1, lo[1])
                out.map(q, (si, ti), (q.breaks[0][si], q.breaks[1][ti]), (q.breaks[0][si + 1], q.breaks[1][ti + 1]))
            if optimize:
                nu = max(int(nurb.domain_rates[0] * (hi[0] - lo[0])), 1)
                nv = max(int(nurb.domain_rates[1] * (hi[1] - lo[1])), 1)
                out.grid2(nu, lo[0], hi[0], nv, hi[1], lo[1], GL_LINE if wire else GL_FILL)
                continue
            patch = _Patch(nurb, vq, (vq.span_of(0, lo[0]), vq.span_of(1, lo[1])), lo, hi)
            rect = _Rect(lo, hi)
            arcs = _trim.loop_arcs(lo, hi, rect)
            _sampling_split(nurb, out, [arcs[side] for side in orders[i, j]], patch, MAX_SUBDIVISIONS, 0)
    out.end_surface()


def _draw_trimmed(nurb, s, quilts, vq, regions):
    """The surface in trim rectangles: the loops' bin split at the span lines (the
    loops' own points on their sides, the span lines tessellated as the patch border),
    each span's part sampled as an untrimmed patch's."""
    rects, order = regions
    sb, tb = _union(quilts, 0), _union(quilts, 1)
    bins = _span_bins(_loops_bin([_Rect(lo, hi, dict(sides)) for lo, hi, sides in rects], order), sb, tb)
    out = _Tess(s, nurb) if nurb.tessellator else _Out(s)
    out.begin_surface(nurb.display != FILL)
    for (i, j), bin in bins.items():
        lo, hi = (sb[i], tb[j]), (sb[i + 1], tb[j + 1])
        for q in quilts:
            si, ti = q.span_of(0, lo[0]), q.span_of(1, lo[1])
            out.map(q, (si, ti), (q.breaks[0][si], q.breaks[1][ti]), (q.breaks[0][si + 1], q.breaks[1][ti + 1]))
        patch = _Patch(nurb, vq, (vq.span_of(0, lo[0]), vq.span_of(1, lo[1])), lo, hi)
        _sampling_split(nurb, out, bin, patch, MAX_SUBDIVISIONS, 0)
    out.end_surface()


class _Ops:
    """The draws of a trimmed surface, kept until all are known (NotSupported before
    any GL call): prims, meshes, grids and arc_split's crack triangles, in order."""

    def __init__(self):
        self.ops = []
        self.view = self

    def __getattr__(self, name):            # prims, mesh, grid2, group, ungroup
        return lambda *args: self.ops.append((name, args))

    def append(self, fan):
        self.prims([(TRIANGLE_FAN, fan)])

    def replay(self, out):
        for name, args in self.ops:
            getattr(out.view if name in ("group", "ungroup") else out, name)(*args)


def _region_bin(trims):
    """The bin of the loops' monotone pwl arcs in libGLU's order (after decompose's
    monotonize): each curve's first arc at the end (the last curve's first), the
    arcs monotonize cuts off before them."""
    curves, loops = [], []
    for loop in trims:
        arcs = []
        for kind, pieces in loop:
            for piece in pieces[:1] if kind == "pwl" else pieces:
                curve = [_nt.Arc(a) for a in _trim.monotone_arcs(piece)]
                if curve:
                    curves.append(curve)
                    arcs += curve
        if not arcs or any(a.head != b.tail for a, b in zip(arcs, arcs[1:] + arcs[:1])):
            _trim.not_ported("a trim loop that is not closed")
        _nt.link_loop(arcs)
        loops.append(arcs)
    order = [a for c in curves for a in c[1:][::-1]] + [c[0] for c in curves[::-1]]
    return order


def _region_split(nurb, bin, patch, subdivisions, param, ops):
    """Subdivider::samplingSplit of a bin of pwl arcs: halved as the patch asks, then
    split where the region is not t-monotone, each piece sliced (GLU_OUTLINE_PATCH:
    the loops' outlines)."""
    if not bin:
        return
    patch.getstepsize()
    sp, tp = patch.specs
    _nt.tessellate(bin, _pwl, (sp.side0, tp.side1, sp.side1, tp.side0))
    if nurb.display == OUTLINE_PATCH:           # Subdivider::outline: back along each loop
        ops.prims([(LINE_STRIP, a.pts[::-1]) for loop in _nt.loops(bin) for a in [loop[0]] + loop[:0:-1]])
        return
    if sp.needs and subdivisions > 0:
        param = 1 - param               # as _sampling_split
        spec = patch.specs[param]
        mid = F((spec.lo + spec.hi) * F(0.5))
        low, high = _nt.split(bin, param, mid, None, None, ops)
        pa, pb = patch.split(param, mid)
        _region_split(nurb, low, pa, subdivisions - 1, param, ops)
        _region_split(nurb, high, pb, subdivisions - 1, param, ops)
        return
    ulinear, vlinear = patch.orders[0] == 2, patch.orders[1] == 2
    mode = GL_FILL if nurb.display == FILL else GL_LINE

    def render(b):
        for loop in _nt.loops(b):
            done = _nt.slice_loop(loop, sp.step, tp.step, ulinear, vlinear)
            if done == "rect":
                lo, hi, sides = _nt.rect_sides(loop)
                _slice(ops, _Rect(lo, hi, sides), sp.step, tp.step, ulinear, vlinear, mode)
                continue
            if done is None:
                continue
            fans, g, blocks = done
            ops.prims([(TRIANGLE_FAN, f) for f in fans])
            if g is None:
                continue
            rows = [(row[k + 1][0], row[k + 1][1], g.nv - 1 - (high - k), g.nv - (high - k))
                    for high, low, row in blocks for k in range(high - low)]
            ops.mesh(g.nu - 1, g.u0, g.u1, g.nv - 1, g.v1, g.v0, rows, mode)
    _nt.monosplit(bin, _pwl, (tp.step, sp.step), ops, render)


def _draw_regions(nurb, s, quilts, vq, trims):
    """Trim regions that are not rectangles apart (libGLU's subdivider and nurbtess,
    in fixedgl/nurbtess.py): the loops' bin split at the span lines (joins left as
    bezier arcs), each span's part sampled."""
    sb, tb = _union(quilts, 0), _union(quilts, 1)
    ops = _Ops()

    def span(i, j, bin):
        lo, hi = (sb[i], tb[j]), (sb[i + 1], tb[j + 1])
        for q in quilts:
            si, ti = q.span_of(0, lo[0]), q.span_of(1, lo[1])
            ops.map(q, (si, ti), (q.breaks[0][si], q.breaks[1][ti]), (q.breaks[0][si + 1], q.breaks[1][ti + 1]))
        patch = _Patch(nurb, vq, (vq.span_of(0, lo[0]), vq.span_of(1, lo[1])), lo, hi)
        ops.group()                     # the span's fans and grids: one cached mesh
        _region_split(nurb, bin, patch, MAX_SUBDIVISIONS, 0, ops)
        ops.ungroup()
    cut = lambda dim: lambda b, value: _nt.split(b, dim, value, None, None, None)
    _nt.walk(_region_bin(trims), sb, cut(0),
             lambda i, b: _nt.walk(b, tb, cut(1), lambda j, c: span(i - 1, j - 1, c), True), True)
    out = _Tess(s, nurb) if nurb.tessellator else _Out(s)
    out.begin_surface(nurb.display != FILL)
    ops.replay(out)
    out.end_surface()


DEF_PATCH_STEPSIZE = F(0.4)


def _trim_rate(nurb, quilts, vq):
    """Quilt::findRates of a surface of one map: the smallest patch step over the
    spans, each over its edge length up to 1, and 0.4 of the domain."""
    rate = [F(DEF_PATCH_STEPSIZE * F(vq.breaks[d][-1] - vq.breaks[d][0])) for d in (0, 1)]
    sb, tb = _union(quilts, 0), _union(quilts, 1)
    for i in range(len(sb) - 1):
        for j in range(len(tb) - 1):
            lo, hi = (sb[i], tb[j]), (sb[i + 1], tb[j + 1])
            patch = _Patch(nurb, vq, (vq.span_of(0, lo[0]), vq.span_of(1, lo[1])), lo, hi)
            patch.getstepsize()
            for d in (0, 1):
                edge = F(min(abs(F(hi[d]) - F(lo[d])), F(1)))
                rate[d] = min(rate[d], F(patch.specs[d].step / edge))
    return min(rate)


def _sample_trims(nurb, quilts, vq, trims):
    """Subdivider::decompose's tessellation of the NURBS trim curves at the patches'
    rate: each Bezier span one arc, ("linear", [arc points]) for an order-2 curve
    (tessellateLinear), ("nurbs", [arc points]) for the others (trim.arc_points)."""
    rate, out = None, []
    for loop in trims:
        pieces = []
        for kind, parts in loop:
            if kind == "nurbs":
                if len(quilts) > 1:     # findRates reads every map's quilt: only the vertex map's is ported
                    _trim.not_ported("a NURBS trim curve on a surface with maps besides its vertex map")
                rate = _trim_rate(nurb, quilts, vq) if rate is None else rate
                arcs = []
                for knots, control, order, type in parts:
                    cps = np.asarray(control, F).reshape(-1, 3 if type == TRIM_TYPES[1] else 2)
                    spans = _convert((np.asarray(knots, F).reshape(-1),), cps, (order,))[1]
                    arcs += [_linear_arc(span, rate) if order == 2 else _trim.arc_points(span, rate) for span in spans]
                    kind = "linear" if order == 2 else "nurbs"
                parts = arcs
            pieces.append((kind, parts))
        out.append(pieces)
    return out


def _linear_arc(span, rate):
    """ArcTessellator::tessellateLinear of an order-2 trim arc: [(s, t)] float32."""
    (s1, t1), (s2, t2) = [(F(c[0] / c[2]), F(c[1] / c[2])) if len(c) == 3 else (F(c[0]), F(c[1])) for c in span]
    if s1 == s2:
        return [(s1, t) for t in _pwl(t1, t2, rate)]
    if t1 == t2:
        return [(s, t1) for s in _pwl(s1, s2, rate)]
    n = max(1, 1 + int(abs(s2 - s1) / rate), 1 + int(abs(t2 - t1) / rate))   # pwl
    ds, dt = F((s2 - s1) / F(n)), F((t2 - t1) / F(n))
    pts = [(s1, t1)]
    for _ in range(n - 1):
        pts.append((F(pts[-1][0] + ds), F(pts[-1][1] + dt)))
    return pts + [(s2, t2)]


def _xform(mat, pts, rational):
    """Mapdesc::xformRational / xformNonrational of points (..., k): (..., 4) float."""
    x, y, z = pts[..., 0], pts[..., 1], pts[..., 2]
    last = pts[..., 3] if rational else None
    cols = []
    for j in range(4):
        d = x * mat[0, j] + y * mat[1, j] + z * mat[2, j]
        d = d + (last * mat[3, j] if rational else mat[3, j])
        cols.append(d.astype(F))
    return np.stack(cols, -1)


def _culled(nurb, q):
    """Mapdesc::xformAndCullCheck: every control point outside one clip plane."""
    pts = np.concatenate([p.reshape(-1, q.k) for row in q.spans for p in row])
    c = _xform(nurb.cmat, pts, q.rational)
    w = c[:, 3:4]
    pos = w > 0
    below = np.where(pos, c[:, :3] <= w, c[:, :3] <= -w)       # libGLU's bits per plane
    above = np.where(pos, c[:, :3] >= -w, c[:, :3] >= w)
    zero = (w == 0)[:, 0]
    below[zero] = above[zero] = True
    return bool(not below.any(axis=0).all() or not above.any(axis=0).all())


def _sqrtf(x):
    return F(np.sqrt(F(x)))


class _Spec:
    """One parameter's range, steps and subdivision flag (libGLU's Patchspec)."""

    def __init__(self, lo, hi):
        self.lo, self.hi, self.range = F(lo), F(hi), F(F(hi) - F(lo))
        self.step = self.side0 = self.side1 = self.range
        self.minstep = F(0)
        self.needs = False

    def single(self):
        self.step = self.side0 = self.side1 = abs(self.range)

    def rate(self, steps):
        self.step = abs(self.range / steps) if steps >= 1 else abs(self.range)
        self.side0 = self.side1 = self.minstep = self.step


class _Patch:
    """The vertex map of a patch in sampling space (libGLU's Patch), with its step sizes."""

    def __init__(self, nurb, q, idx, lo, hi, spts=None):
        self.nurb, self.q, self.lo, self.hi = nurb, q, lo, hi
        self.specs = [_Spec(lo[0], hi[0]), _Spec(lo[1], hi[1])]
        self.orders = q.orders
        if spts is None:
            spts = _xform(nurb.smat, q.spans[idx[0]][idx[1]], q.rational)
            qlo = (q.breaks[0][idx[0]], q.breaks[1][idx[1]])
            qhi = (q.breaks[0][idx[0] + 1], q.breaks[1][idx[1] + 1])
            for dim in (0, 1):         # a map whose span is wider than the patch's (other maps' knots)
                if qlo[dim] != lo[dim]:
                    spts = _subdivide(spts, dim, (lo[dim] - qlo[dim]) / (qhi[dim] - qlo[dim]))[1]
                    qlo = qlo[:dim] + (lo[dim],) + qlo[dim + 1:]
                if qhi[dim] != hi[dim]:
                    spts = _subdivide(spts, dim, (hi[dim] - qlo[dim]) / (qhi[dim] - qlo[dim]))[0]
        self.spts = spts

    def split(self, dim, value):
        """(lower, upper) halves at value (libGLU's Patch(upper, param, value))."""
        sp = self.specs[dim]
        lower, upper = _subdivide(self.spts, dim, (value - sp.lo) / sp.range)
        lo_hi = list(self.hi)
        lo_hi[dim] = value
        up_lo = list(self.lo)
        up_lo[dim] = value
        return (_Patch(self.nurb, self.q, None, self.lo, tuple(lo_hi), lower),
                _Patch(self.nurb, self.q, None, tuple(up_lo), self.hi, upper))

    def getstepsize(self):
        nurb, (s, t) = self.nurb, self.specs
        method = nurb.method
        if method == N_DOMAIN:
            s.rate(nurb.s_steps * s.range)
            t.rate(nurb.t_steps * t.range)
            return
        w = self.spts[..., 3]
        if not ((np.sign(w) == np.sign(w.flat[0])).all()):
            s.rate(nurb.s_steps)
            t.rate(nurb.t_steps)
            return
        tmp = (self.spts[..., :3] / w[..., None]).astype(F)
        s.minstep = s.range / nurb.s_steps if nurb.s_steps > 0 else F(0)
        t.minstep = t.range / nurb.t_steps if nurb.t_steps > 0 else F(0)
        if method in (N_PARAM, N_OBJ_PARA):
            self._parametric(tmp)
        else:
            self._path_length(tmp)
        s.needs = s.step < s.minstep
        t.needs = t.step < t.minstep

    def _path_length(self, tmp):
        t1 = self.nurb.pixel_tolerance
        s, t = self.specs
        ms, msv = _velocity(tmp, 1, 0, s.range, t.range, 0)
        mt, mtv = _velocity(tmp, 0, 1, s.range, t.range, 1)
        for sp, m, mv, m_other in ((s, ms, msv, mt), (t, mt, mtv, ms)):
            if m == 0:
                sp.single()
                continue
            if m_other != 0:
                d = F(float(t1) / (2.0 * float(m)))
                sp.step = d if d < sp.range else sp.range
            else:
                sp.step = t1 / m if t1 < m * sp.range else sp.range
            sp.side0 = (F(1) * t1) / mv[0] if mv[0] * sp.range > t1 else sp.range
            sp.side1 = (F(1) * t1) / mv[1] if mv[1] * sp.range > t1 else sp.range

    def _parametric(self, tmp):
        t2 = self.nurb.error_tolerance
        s, t = self.specs
        ss, ssv = _velocity(tmp, 2, 0, s.range, t.range, 0)
        st, _ = _velocity(tmp, 1, 1, s.range, t.range, -1)
        tt, ttv = _velocity(tmp, 0, 2, s.range, t.range, 1)
        ss, st, tt = abs(ss), abs(st), abs(tt)

        def sides(sp, v):
            cut = F(2.0 * float(t2) / float(sp.range * sp.range))
            sp.side0 = _sqrtf(2.0 * float(t2) / float(v[0])) if v[0] > cut else sp.range
            sp.side1 = _sqrtf(2.0 * float(t2) / float(v[1])) if v[1] > cut else sp.range
        if ss != 0 and tt != 0:
            ttq, ssq = _sqrtf(ss), _sqrtf(tt)
            ds = _sqrtf(F(4) * t2 * ttq / (ss * ttq + st * ssq))
            dt = _sqrtf(F(4) * t2 * ssq / (tt * ssq + st * ttq))
            s.step = ds if ds < s.range else s.range
            t.step = dt if dt < t.range else t.range
            sides(s, ssv)
            sides(t, ttv)
        elif ss != 0 or tt != 0:
            sp, other, m, v = (s, t, ss, ssv) if ss != 0 else (t, s, tt, ttv)
            x = other.range * st
            d = F((float(_sqrtf(float(x) * float(x) + 8.0 * float(t2) * float(m))) - float(x)) / float(m))
            sp.step = d if d < sp.range else sp.range
            sides(sp, v)
            other.single()
        elif F(4.0 * float(t2)) > st * s.range * t.range:
            s.single()
            t.single()
        else:
            area = F(4.0 * float(t2) / float(st))
            ds, dt = _sqrtf(area * s.range / t.range), _sqrtf(area * t.range / s.range)
            s.step = ds if ds < s.range else s.range
            t.step = dt if dt < t.range else t.range
            s.side0 = s.side1 = s.range
            t.side0 = t.side1 = t.range


def _velocity(tmp, sp, tp, srange, trange, side):
    """Mapdesc::calcPartialVelocity: the largest length of the (sp, tp) partial's
    control points, scaled, and the largest on the first and last column (side 0) or
    row (side 1)."""
    d = tmp.astype(F)
    for _ in range(sp):
        d = d[1:] - d[:-1]
    for _ in range(tp):
        d = d[:, 1:] - d[:, :-1]
    mag = np.zeros(d.shape[:2], F)
    for k in range(3):
        mag = mag + d[..., k] * d[..., k]
    fac = F(1)
    invs, invt = F(1.0 / float(srange)), F(1.0 / float(trange))
    nrows, ncols = tmp.shape[:2]
    for n in range(nrows - 1, nrows - 1 - sp, -1):
        fac = fac * (F(n) * invs)
    for n in range(ncols - 1, ncols - 1 - tp, -1):
        fac = fac * (F(n) * invt)
    dist = None
    if side == 0:
        dist = (fac * _sqrtf(mag[:, 0].max()), fac * _sqrtf(mag[:, -1].max()))
    elif side == 1:
        dist = (fac * _sqrtf(mag[0].max()), fac * _sqrtf(mag[-1].max()))
    return fac * _sqrtf(max(F(0), mag.max())), dist


def _subdivide(pts, dim, v):
    """Mapdesc::subdivide along dim at fraction v: (lower, upper) control points."""
    v = F(v)
    mv = F(1) - v
    src = np.moveaxis(pts, dim, 0).astype(F)
    lower = []
    for n in range(src.shape[0], 0, -1):
        lower.append(src[0].copy())
        for q in range(n - 1):
            src[q] = src[q] * mv + src[q + 1] * v
    return np.moveaxis(np.stack(lower), 0, dim), np.moveaxis(src, 0, dim)


# ---- the trimming regions of a patch: its border or trim rectangles, in libGLU's bins --

BORDER_BIN = ("left", "top", "right", "bottom")     # makeBorderTrim's bin, first arc first
PREV = {"left": "top", "top": "right", "right": "bottom", "bottom": "left"}


def _split_rects(bin, dim, value, degenerate=True):
    """A bin of rectangles' arcs split by the line dim = value (trim.split_bin), each
    rectangle it cuts split in two: (low bin, high bin, arc_split's crack fans: drawn
    in libGLU's "degenerate" mode, samplingSplit's, not splitInS / splitInT's)."""
    halves, fans = {}, []
    for a in bin:
        r = a.owner
        if r not in halves:
            halves[r] = r.split(dim, value) if r.lo[dim] < value < r.hi[dim] else (r, r)
    low, high, cut = _trim.split_bin(bin, dim, value)
    for a in cut if degenerate else ():
        fans += a.owner.crossing(a.side, dim, value)
    for side, k in ((low, 0), (high, 1)):
        for a in side:
            a.owner = halves[a.owner][k]
    return low, high, fans


def _owners(bin):
    """The loops of a bin in libGLU's order (of their first arcs), with those arcs' sides."""
    seen = {}
    for a in bin:
        seen.setdefault(a.owner, a.side)
    return list(seen.items())


def _span_bins(bin, sb, tb):
    """splitInS / splitInT: the bin of each span (i, j) the arcs reach, split at the
    breakpoints sb, tb by binary halving (the parts outside the range dropped)."""
    out = {}
    cut = lambda dim: lambda b, value: _split_rects(b, dim, value, False)[:2]
    _nt.walk(bin, sb, cut(0), lambda i, b: _nt.walk(b, tb, cut(1), lambda j, c: out.__setitem__((i - 1, j - 1), c),
                                                     True), True)
    return out


@functools.lru_cache(maxsize=64)
def _border_orders(sb, tb):
    """An untrimmed surface's border bin in each span: (i, j) -> its sides, first first."""
    border = _Rect((sb[0], tb[0]), (sb[-1], tb[-1]))
    bins = _span_bins(_loops_bin([border], [(0, side) for side in BORDER_BIN]), list(sb), list(tb))
    return {key: tuple(a.side for a in bin) for key, bin in bins.items()}


def _loops_bin(rects, order):
    """The bin of rectangles' loops: order [(rectangle index, side)], first arc first."""
    arcs = [_trim.loop_arcs(r.lo, r.hi, r) for r in rects]
    return [arcs[k][side] for k, side in order]


class _Rect:
    """A patch's border or a trim rectangle (its part in a span) as four sides in loop
    order (bottom, right, top, left): None until tessellated (a border, a cut line),
    then the points of libGLU's pwl arc; a trim loop's own sides are its points."""

    def __init__(self, lo, hi, sides=None):
        self.lo, self.hi = lo, hi
        self.sides = sides or {"bottom": None, "right": None, "top": None, "left": None}

    def tessellate(self, s, t):
        (s0, t0), (s1, t1) = self.lo, self.hi
        for name, rate, a, b, fixed, along_u in (("bottom", s.side0, s0, s1, t0, True),
                                                 ("right", t.side1, t0, t1, s1, False),
                                                 ("top", s.side1, s1, s0, t1, True),
                                                 ("left", t.side0, t1, t0, s0, False)):
            if self.sides[name] is None:
                vals = _pwl(a, b, rate)
                self.sides[name] = [(x, fixed) if along_u else (fixed, x) for x in vals]

    def crossing(self, side, dim, value):
        """The fan libGLU's arc_split draws where the line dim = value cuts a side
        between two points (its "degenerate" triangle: the side's chord and the cut
        point, filling the crack between the two halves' borders)."""
        pts = self.sides[side]
        for a, b in zip(pts, pts[1:]):
            if min(a[dim], b[dim]) < value < max(a[dim], b[dim]):
                return [(TRIANGLE_FAN, [b, (value, a[1]) if dim == 0 else (a[0], value), a])]
        return []

    def split(self, dim, value):
        """Two rectangles at value (s: left then right; t: below then above); the new
        sides along the cut untessellated."""
        (s0, t0), (s1, t1) = self.lo, self.hi
        sd = self.sides
        if dim == 0:
            a = _Rect(self.lo, (value, t1), {"bottom": _cut(sd["bottom"], 0, value, True),
                                             "right": None, "top": _cut(sd["top"], 0, value, True),
                                             "left": sd["left"]})
            b = _Rect((value, t0), self.hi, {"bottom": _cut(sd["bottom"], 0, value, False),
                                             "right": sd["right"], "top": _cut(sd["top"], 0, value, False),
                                             "left": None})
        else:
            a = _Rect(self.lo, (s1, value), {"bottom": sd["bottom"], "top": None, "left": _cut(sd["left"], 1, value, True),
                                             "right": _cut(sd["right"], 1, value, True)})
            b = _Rect((s0, value), self.hi, {"bottom": None, "top": sd["top"], "left": _cut(sd["left"], 1, value, False),
                                             "right": _cut(sd["right"], 1, value, False)})
        return a, b

    def outline(self, name):
        """Subdivider::outline: from the arc name (the loop's first in the bin), back
        along the loop, each arc's points last to first."""
        strips = []
        for _ in range(4):
            strips.append((LINE_STRIP, self.sides[name][::-1]))
            name = PREV[name]
        return strips


def _pwl(a, b, rate):
    """ArcTessellator::pwl_*: 1 + (int)(length / rate) pieces (at least 1), the points
    summed in float from the low end, the far end exact; in the arc's direction a -> b."""
    a, b = F(a), F(b)
    lo, hi = min(a, b), max(a, b)
    n = max(1, 1 + int((hi - lo) / F(rate))) if rate > 0 else 1
    step = (hi - lo) / F(n)
    vals = [lo]
    for _ in range(n - 1):
        vals.append(F(vals[-1] + step))
    vals.append(hi)
    return vals if a < b else vals[::-1]


def _cut(pts, dim, value, low):
    """The part of a tessellated side on the low (or high) side of value, the cut point
    added where it falls between two points."""
    if pts is None:
        return None
    other = 1 - dim
    keep = [p for p in pts if (p[dim] <= value if low else p[dim] >= value)]
    if not any(p[dim] == value for p in pts):
        cut = [None, None]
        cut[dim], cut[other] = value, pts[0][other]
        inc = pts[0][dim] < pts[-1][dim]
        if inc == low:
            keep.append(tuple(cut))
        else:
            keep.insert(0, tuple(cut))
    return keep


def _sampling_split(nurb, out, bin, patch, subdivisions, param):
    """Subdivider::samplingSplit of a bin of rectangles' arcs (a patch's border or trim
    rectangles)."""
    if not bin:
        return
    patch.getstepsize()
    s, t = patch.specs
    loops = _owners(bin)
    for rect, _ in loops:
        rect.tessellate(s, t)
    if nurb.display == OUTLINE_PATCH:
        for rect, first in loops:
            out.prims(rect.outline(first))
        return
    if s.needs and subdivisions > 0:
        param = 1 - param               # libGLU's Patchlist sets both flags from s: halves on it, s and t in turn
        sp = patch.specs[param]
        mid = F((sp.lo + sp.hi) * F(0.5))
        low, high, fans = _split_rects(bin, param, mid)
        out.prims(fans)
        pa, pb = patch.split(param, mid)
        _sampling_split(nurb, out, low, pa, subdivisions - 1, param)
        _sampling_split(nurb, out, high, pb, subdivisions - 1, param)
        return
    for rect, _ in loops:
        _slice(out, rect, s.step, t.step, patch.orders[0] == 2, patch.orders[1] == 2,
               GL_LINE if nurb.display != FILL else GL_FILL)


def _slice(out, rect, du, dv, ulinear, vlinear, mode):
    """Slicer::slice_new for a rectangle."""
    (s0, t0), (s1, t1) = rect.lo, rect.hi
    du, dv = abs(du), abs(dv)
    if s1 == s0:
        return
    nu = 2 if du > s1 - s0 else 3 + int((s1 - s0) / du)
    nv = 2 if dv >= t1 - t0 else 2 + int((t1 - t0) / dv)
    sd = rect.sides
    top, left, bot, right = sd["top"], sd["left"], sd["bottom"], sd["right"]
    if nu <= 2 or nv <= 2:
        if vlinear:
            tb = True
        elif ulinear:
            tb = False
        else:
            tb = len(top) + len(bot) >= len(left) + len(right)
        _rect_aux(out, *((top, bot, left, right) if tb else (left, right, bot, top)))
        return
    _rect_gen(out, rect, nu - 2, nv - 2, mode)


def _rect_gen(out, rect, nu, nv, mode):
    """triangulateRectGen: fans between each side and the grid of nu x nv lines inside."""
    (s0, t0), (s1, t1) = rect.lo, rect.hi
    sd = rect.sides
    ustep = (s1 - s0) / (F(nu) + F(1))
    vstep = (t1 - t0) / (F(nv) + F(1))
    us, vs = [], []
    x = F(s0 + ustep)
    for _ in range(nu):
        us.append(x)
        x = F(x + ustep)
    x = F(t0 + vstep)
    for _ in range(nv):
        vs.append(x)
        x = F(x + vstep)
    top = [p[0] for p in sd["top"]][::-1]
    left = [p[1] for p in sd["left"]][::-1]
    out.view.group()            # the fans and the grid: one cached mesh
    out.prims(_strip(top, t1, us, vs[-1], False) + _strip(us, vs[0], [p[0] for p in sd["bottom"]], t0, False)
              + _strip(left, s0, vs, us[0], True) + _strip(vs, us[-1], [p[1] for p in sd["right"]], s1, True))
    if nu > 1 and nv > 1:
        out.grid2(nu - 1, us[0], us[-1], nv - 1, vs[-1], vs[0], mode)
    out.view.ungroup()


def _strip(upper, a_up, lower, a_low, swap):
    """libGLU's evalUStrip (swap: evalVStrip): the triangle fans between two increasing
    rows of parameters, upper at a_up, lower at a_low, scanned from the low end."""
    pt = (lambda x, a: (a, x)) if swap else (lambda x, a: (x, a))
    fans = []
    fan = lambda pts: fans.append((TRIANGLE_FAN, pts))
    nu, nl = len(upper), len(lower)
    if upper[0] <= lower[0]:
        i, j, left = 1, 0, pt(upper[0], a_up)
    else:
        i, j, left = 0, 1, pt(lower[0], a_low)
    while True:
        if i >= nu:
            if j < nl - 1:
                fan([left] + [pt(x, a_low) for x in lower[j:]])
            return fans
        if j >= nl:
            if i < nu - 1:
                fan([left] + [pt(x, a_up) for x in upper[i:][::-1]])
            return fans
        if upper[i] <= lower[j]:
            k = i
            while k < nu and not upper[k] > lower[j]:
                k += 1
            k -= 1
            fan([pt(lower[j], a_low)] + [pt(x, a_up) for x in upper[i:k + 1][::-1]] + [left])
            i, left = k + 1, pt(upper[k], a_up)
        else:
            k = j
            while k < nl and not lower[k] >= upper[i]:
                k += 1
            fan([pt(upper[i], a_up), left] + [pt(x, a_low) for x in lower[j:k]])
            j, left = k, pt(lower[k - 1], a_low)


def _rect_aux(out, top, bot, left, right):
    """triangulateRectAux: a coarse rectangle from its border points alone."""
    prims = []
    fan = lambda pts: prims.append((TRIANGLE_FAN, pts))
    if len(top) == 2:
        fan([top[0]] + left + bot[1:-1])
        fan([bot[-2]] + right)
        return out.prims(prims)
    if len(bot) == 2:
        fan([bot[0]] + right + top[1:-1])
        fan([top[-2]] + left)
        return out.prims(prims)
    d = len(left) // 2
    fan([top[-2]] + left[:d + 1])
    fan([bot[1], top[-2]] + left[d:])
    d = len(right) // 2
    if d < len(right) - 1:
        fan([top[1]] + right[d:])
    fan([bot[-2]] + right[:d + 1] + [top[1]])
    tl, tr, bl, br = len(top) - 2, 1, 1, len(bot) - 2
    if len(top) < len(bot):
        delta = len(bot) - len(top)
        bl, br = 1 + delta // 2, len(bot) - 2 - (delta - delta // 2)
        if bl > 1:
            fan([top[-2]] + bot[1:bl + 1])
        if br < len(bot) - 2:
            fan([top[1]] + bot[br:-1])
    elif len(top) > len(bot):
        delta = len(top) - len(bot)
        tl, tr = len(top) - 2 - delta // 2, 1 + delta - delta // 2
        if tl < len(top) - 2:
            fan([bot[1]] + top[tl:-1])
        if tr > 1:
            fan([bot[-2]] + top[1:tr + 1])
    if tl > tr:
        pts = []
        for n, i in enumerate(range(tl, tr - 1, -1)):
            pts += [top[i], bot[bl + n]]
        prims.append((QUAD_STRIP, pts))
    out.prims(prims)


# ---- curves --------------------------------------------------------------------------

def _draw_curve(nurb, s, quilts):
    verts = [q for q in quilts if q.vertex]
    out = _Tess(s, nurb) if nurb.tessellator else _Out(s)
    out.begin_curve()
    bps = _union(quilts, 0)
    for i in range(len(bps) - 1):
        lo, hi = bps[i], bps[i + 1]
        for q in quilts:
            k = q.span_of(0, lo)
            out.map(q, k, (q.breaks[0][k],), (q.breaks[0][k + 1],))
        curves = []
        for q in verts:
            k = q.span_of(0, lo)
            curves.append(_xform(nurb.smat, q.spans[k], q.rational))
        _curve_split(nurb, out, curves, lo, hi, MAX_SUBDIVISIONS)
    out.end_curve()


def _curve_split(nurb, out, curves, lo, hi, subdivisions):
    """Subdivider::samplingSplit for curves: step, halving, glMapGrid1f + glEvalMesh1."""
    rng = F(hi - lo)
    step, needs = rng, False
    for spts in curves:
        st, minst = _curve_step(nurb, spts, rng)
        if st < minst:
            st = F(0)                       # Curve::clamp with libGLU's clamp factor 0
        step = min(step, st)
        if st < minst:
            needs = True
            break
    if needs and subdivisions > 0:
        mid = F((lo + hi) * F(0.5))
        halves = [_subdivide(c, 0, (mid - lo) / rng) for c in curves]
        _curve_split(nurb, out, [h[0] for h in halves], lo, mid, subdivisions - 1)
        _curve_split(nurb, out, [h[1] for h in halves], mid, hi, subdivisions - 1)
        return
    # 1 + (long)(range / 0) is 1 + LONG_MIN in C: GLint 1
    n = 1 if step == 0 else 1 + int(rng / step)
    out.grid1(n, lo, hi)


def _curve_step(nurb, spts, rng):
    """Curve::getstepsize: (step, minimum step)."""
    if nurb.method == N_DOMAIN:
        st = rng / (nurb.s_steps * rng) if nurb.s_steps * rng >= 1 else rng
        return st, st
    w = spts[:, 3]
    if not (np.sign(w) == np.sign(w[0])).all() or nurb.method not in (N_PARAM, N_PATH):
        st = rng / nurb.s_steps if nurb.s_steps >= 1 else rng
        return st, st
    tmp = (spts[:, :3] / w[:, None]).astype(F)
    partial = 2 if nurb.method == N_PARAM else 1
    d = tmp
    for _ in range(partial):
        d = d[1:] - d[:-1]
    mag = np.zeros(len(d), F)
    for k in range(3):
        mag = mag + d[:, k] * d[:, k]
    fac, invt = F(1), F(1.0 / float(rng))
    for n in range(len(tmp) - 1, len(tmp) - 1 - partial, -1):
        fac = fac * (F(n) * invt)
    vel = fac * _sqrtf(mag.max())
    t = nurb.pixel_tolerance
    minst = rng / nurb.s_steps if nurb.s_steps > 0 else F(0)
    if partial == 2:
        return (_sqrtf(8.0 * float(t) / float(vel)) if vel > 0 else rng), minst
    return (t / vel if vel > 0 else rng), minst


def coordinates(type):
    """The number of floats of a control point of map type (C call forms)."""
    if type in TRIM_TYPES:
        return 2 if type == TRIM_TYPES[0] else 3
    return _MAPS[type][2] if type in _MAPS else 3


# ---- the tessellator mode's evaluator (libGLU's own, float) --------------------------

def _bernstein(order, t):
    """inPreEvaluate: the Bernstein values of order at t (arrays), raised degree by degree."""
    if order == 1:
        return [np.ones_like(t)]
    mt = F(1) - t
    c = [mt, t]
    for i in range(2, order):
        c = _raise(c, t, mt, i)
    return c


def _raise(c, t, mt, i):
    old = c[0] * t
    c = [mt * c[0]] + c[1:]
    for j in range(1, i):
        old, c[j] = c[j] * t, old + mt * c[j]
    return c + [old]


def _bernstein_deriv(order, t):
    """inPreEvaluateWithDeriv: (values, derivatives) at t."""
    mt = F(1) - t
    if order == 1:
        return [np.ones_like(t)], [np.zeros_like(t)]
    if order == 2:
        return [mt, t], [np.full_like(t, -1), np.ones_like(t)]
    c = [mt, t]
    for i in range(2, order - 1):
        c = _raise(c, t, mt, i)
    d = [-c[0]] + [c[j - 1] - c[j] for j in range(1, order - 1)] + [c[-1]]
    return _raise(c, t, mt, max(2, order - 1)), d


def _curve_eval(pts, u1, u2, us):
    """inDoDomain1 at each u: (n, k)."""
    t = (us - F(u1)) / (F(u2) - F(u1))
    c = _bernstein(len(pts), t)
    out = np.zeros((len(us), pts.shape[-1]), F)
    for row in range(len(pts)):
        out = out + c[row][:, None] * pts[row][None, :]
    return out


def _patch_eval(m, u, v, derivs):
    """inDoDomain2(WithDerivs)EM: the point (and its u, v derivatives) at (u, v), (n, k)."""
    pts, lo, hi = m
    tu = (u - F(lo[0])) / (F(hi[0]) - F(lo[0]))
    tv = (v - F(lo[1])) / (F(hi[1]) - F(lo[1]))
    (uc, ucd), (vc, vcd) = _bernstein_deriv(pts.shape[0], tu), _bernstein_deriv(pts.shape[1], tv)
    zero = np.zeros((len(u), pts.shape[2]), F)
    point, du, dv = zero, zero.copy(), zero.copy()
    for row in range(pts.shape[0]):
        p = vc[0][:, None] * pts[row, 0][None, :]
        pdv = vcd[0][:, None] * pts[row, 0][None, :]
        for col in range(1, pts.shape[1]):
            p = p + vc[col][:, None] * pts[row, col][None, :]
            pdv = pdv + vcd[col][:, None] * pts[row, col][None, :]
        point = point + uc[row][:, None] * p
        if derivs:
            du = du + ucd[row][:, None] * p
            dv = dv + uc[row][:, None] * pdv
    return point, du, dv


def _partials(p, du, dv):
    """inComputeFirstPartials: the derivatives of p / w (times w squared)."""
    w = p[:, 3:4]
    du = np.concatenate([du[:, :3] * w - du[:, 3:4] * p[:, :3], du[:, 3:]], 1)
    dv = np.concatenate([dv[:, :3] * w - dv[:, 3:4] * p[:, :3], dv[:, 3:]], 1)
    return du, dv


def _surface_eval(maps, uv, auto):
    """inDoEvalCoord2EM at each (u, v): per point [(callback name, value)...]."""
    u, v = uv[:, 0].copy(), uv[:, 1].copy()
    calls = []
    for slot, name in (("tex", "TEXTURE_COORD"), ("color", "COLOR")):
        if slot in maps:
            calls.append((name, _patch_eval(maps[slot], u, v, False)[0]))
    vertex = maps.get("vertex")
    if "normal" in maps:
        calls.append(("NORMAL", _patch_eval(maps["normal"], u, v, False)[0]))
        auto = False
    if vertex is not None:
        p, du, dv = _patch_eval(vertex, u, v, auto)
        rational = p.shape[1] == 4
        if auto:
            if rational:
                du, dv = _partials(p, du, dv)
            du, dv = _avoid_zero(vertex, u, v, p, du, dv, rational)
            n = np.stack([du[:, 1] * dv[:, 2] - du[:, 2] * dv[:, 1], du[:, 2] * dv[:, 0] - du[:, 0] * dv[:, 2],
                          du[:, 0] * dv[:, 1] - du[:, 1] * dv[:, 0]], 1)
            mag = np.sqrt((n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1] + n[:, 2] * n[:, 2]).astype(np.float64)).astype(F)
            with np.errstate(invalid="ignore", divide="ignore"):
                n = np.where(mag[:, None] > 0, n / mag[:, None], n)
            calls.append(("NORMAL", n))
        if rational:
            p = np.concatenate([p[:, :3] / p[:, 3:4], p[:, 3:]], 1)
        calls.append(("VERTEX", p))
    for i in range(len(u)):
        yield [(name, np.array(vals[i, :4 if name == "COLOR" else 3], F)) for name, vals in calls]


def _avoid_zero(m, u, v, p, du, dv, rational):
    """libGLU's AVOID_ZERO_NORMAL: where dv (else du) is about 0, that derivative again
    from a point moved by 0.001 of the range (its rational partials taken twice, as
    libGLU's code does)."""
    (_, lo, hi), tiny = m, lambda d: (np.abs(d[:, :3]) <= 1e-6).all(1)
    zv = tiny(dv)
    zu = tiny(du) & ~zv
    for mask, dim, keep in ((zv, 0, "dv"), (zu, 1, "du")):
        if not mask.any():
            continue
        a = (u if dim == 0 else v)[mask].astype(np.float64)
        step = 0.001 * (float(hi[dim]) - float(lo[dim]))
        moved = np.where(a - step < float(lo[dim]), a + step, a - step).astype(F)
        uu, vv = (moved, v[mask]) if dim == 0 else (u[mask], moved)
        _, ndu, ndv = _patch_eval(m, uu, vv, True)
        du2, dv2 = du[mask], dv[mask]
        if keep == "dv":
            dv2 = ndv
        else:
            du2 = ndu
        if rational:
            du2, dv2 = _partials(p[mask], du2, dv2)
        du, dv = du.copy(), dv.copy()
        du[mask], dv[mask] = du2, dv2
    return du, dv
