"""Evaluators (glMap1/glMap2, glEvalCoord, glEvalPoint, glMapGrid, glEvalMesh), as Mesa.

Computed on the CPU in float32 with Mesa's arithmetic, one numpy operation per C
float operation in the same order (math/m_eval.c: Horner's scheme for points, the
de Casteljau scheme when GL_AUTO_NORMAL wants the partial derivatives), vectorized
over the points of a grid. The results go into the batch recorder as glColor /
glNormal / glTexCoord / glVertex would, so lighting, polygon modes and shading
downstream are the usual ones. As in Mesa's vbo (vbo_exec_api.c), an evaluated
colour, normal or texture coordinate applies to its vertex only: the current values
are kept. Index maps are stored and queried but evaluate to nothing (RGBA mode).

Facts from Mesa (main/eval.c, main/draw.c, vbo/vbo_exec_eval.c):
- glMap takes u1, u2 as floats and keeps du = 1 / (u2 - u1); a point's parameter is
  (u - u1) * du.
- glMapGrid keeps du = (u2 - u1) / n; glEvalMesh starts at u1 + i1 * du and adds du
  at each step (float). The default grid's du is 0 (Mesa never sets it).
  glEvalPoint computes (u2 - u1) / n afresh and u = i * du + u1.
- glEvalMesh1: GL_POINTS or one GL_LINE_STRIP. glEvalMesh2: GL_POINTS row by row;
  GL_LINE: a strip per row (v fixed) then a strip per column; GL_FILL: a
  GL_TRIANGLE_STRIP per row j in [j1, j2) with (u, v), (u, v + dv) for each u.
- The vertex-4 map wins over vertex-3, texture 4 over 3 over 2 over 1. Nothing is
  emitted unless a vertex map is on.
- GL_AUTO_NORMAL: the normal is cross(du, dv), normalized by 1/sqrtf of its squared
  length (left alone when that is 0); for vertex-4 maps du, dv are first made
  du * w - dw * p. It replaces a GL_MAP2_NORMAL result.

glEvalMesh and the glEvalCoord fans GLU NURBS emits are drawn as cached meshes
(State.draw_mesh, GPU buffers kept in the renderer's LRU) keyed on the exact map
data, the grid, the enables, the mesh arguments and the current attributes the
evaluation does not replace: unchanged ones are evaluated once. Not cached (evaluated
into the batch): colour maps, vertex-4 and 3/4-component texture maps (draw_mesh
takes a uniform colour, 3D positions and 2D texture coordinates), and display-list
compiles.
"""
import numpy as np

from .enums import GL

f32 = np.float32
MAX_ORDER = 30          # GL_MAX_EVAL_ORDER
_INV = [f32(0)] + [f32(1) / f32(i) for i in range(1, MAX_ORDER)]    # Mesa's inv_tab

_KINDS = ("COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3",
          "TEXTURE_COORD_4", "VERTEX_3", "VERTEX_4")
_SIZE = {"COLOR_4": 4, "INDEX": 1, "NORMAL": 3, "TEXTURE_COORD_1": 1, "TEXTURE_COORD_2": 2,
         "TEXTURE_COORD_3": 3, "TEXTURE_COORD_4": 4, "VERTEX_3": 3, "VERTEX_4": 4}
_INITIAL = {"COLOR_4": (1, 1, 1, 1), "INDEX": (1,), "NORMAL": (0, 0, 1)}
MAP1 = {GL[f"GL_MAP1_{k}"]: k for k in _KINDS}
MAP2 = {GL[f"GL_MAP2_{k}"]: k for k in _KINDS}
COMPONENTS = {t: _SIZE[k] for t, k in list(MAP1.items()) + list(MAP2.items())}
CAPS = list(MAP1) + list(MAP2) + [GL["GL_AUTO_NORMAL"]]
COEFF, ORDER, DOMAIN = GL["GL_COEFF"], GL["GL_ORDER"], GL["GL_DOMAIN"]
E_ENUM, E_VALUE, E_OP = GL["GL_INVALID_ENUM"], GL["GL_INVALID_VALUE"], GL["GL_INVALID_OPERATION"]
POINT, LINE, FILL = GL["GL_POINT"], GL["GL_LINE"], GL["GL_FILL"]
POINTS, LINE_STRIP, TRIANGLE_STRIP = GL["GL_POINTS"], GL["GL_LINE_STRIP"], GL["GL_TRIANGLE_STRIP"]
AUTO_NORMAL = GL["GL_AUTO_NORMAL"]
GETS = [GL[n] for n in ("GL_MAP1_GRID_DOMAIN", "GL_MAP1_GRID_SEGMENTS", "GL_MAP2_GRID_DOMAIN",
                        "GL_MAP2_GRID_SEGMENTS", "GL_MAX_EVAL_ORDER")]


class Map:
    """One map: control points (uorder, vorder, k) float32 (vorder 1 for 1D maps)."""

    def __init__(self, kind, points, u=(0.0, 1.0), v=(0.0, 1.0), du=0.0, dv=0.0):
        self.kind = kind
        self.points = points
        self.u1, self.u2 = f32(u[0]), f32(u[1])
        self.v1, self.v2 = f32(v[0]), f32(v[1])
        self.du, self.dv = f32(du), f32(dv)      # Mesa's initial maps leave them 0
        # the exact map data, for the keys of cached meshes (equal maps, equal keys)
        self.key = (kind, points.shape, self.u1, self.u2, self.v1, self.v2, points.tobytes())


def _initial(kind):
    p = _INITIAL.get(kind, (0, 0, 0, 1))[:_SIZE[kind]]
    return np.array(p, np.float32).reshape(1, 1, -1)


class Evaluators:
    """A context's evaluator state (Mesa's ctx->Eval and ctx->EvalMap)."""

    def __init__(self):
        self.map1 = {t: Map(k, _initial(k)) for t, k in MAP1.items()}
        self.map2 = {t: Map(k, _initial(k)) for t, k in MAP2.items()}
        self.grid1 = (1, f32(0), f32(1), f32(0))                       # n, u1, u2, du
        self.grid2 = ((1, f32(0), f32(1), f32(0)), (1, f32(0), f32(1), f32(0)))

    # ---- setting maps and grids ----------------------------------------------

    def set_map(self, two, target, u, ustride, uorder, v, vstride, vorder, points):
        """glMap1 / glMap2 after Mesa's checks (in its order); returns an error or None.
        points: flat float32 values the strides index."""
        u1, u2 = f32(u[0]), f32(u[1])
        if u1 == u2:
            return E_VALUE
        if two:
            v1, v2 = f32(v[0]), f32(v[1])
            if v1 == v2:
                return E_VALUE
        if not 1 <= uorder <= MAX_ORDER or (two and not 1 <= vorder <= MAX_ORDER):
            return E_VALUE
        if points is None:
            return E_VALUE
        maps = self.map2 if two else self.map1
        k = COMPONENTS.get(target, 0)
        if target not in maps:
            return E_ENUM
        if ustride < k or (two and vstride < k):
            return E_VALUE
        if not two:
            vorder, vstride = 1, 0
        flat = np.asarray(points, np.float32).reshape(-1)
        idx = (np.arange(uorder)[:, None, None] * ustride + np.arange(vorder)[None, :, None] * vstride
               + np.arange(k)[None, None, :])
        if idx.size and idx.max() >= flat.size:
            raise ValueError(f"glMap{2 if two else 1}: {flat.size} control values, "
                             f"the orders and strides need {idx.max() + 1}")
        m = Map(maps[target].kind, flat[idx], (u1, u2), (v1, v2) if two else (0.0, 1.0))
        m.du = f32(1) / (u2 - u1)
        if two:
            m.dv = f32(1) / (v2 - v1)
        maps[target] = m

    def set_grid1(self, un, u1, u2):
        if un < 1:
            return E_VALUE
        u1, u2 = f32(u1), f32(u2)
        self.grid1 = (int(un), u1, u2, (u2 - u1) / f32(un))

    def set_grid2(self, un, u1, u2, vn, v1, v2):
        if un < 1 or vn < 1:
            return E_VALUE
        u1, u2, v1, v2 = f32(u1), f32(u2), f32(v1), f32(v2)
        self.grid2 = ((int(un), u1, u2, (u2 - u1) / f32(un)), (int(vn), v1, v2, (v2 - v1) / f32(vn)))

    def get_map(self, target, query):
        """glGetMap*v's values (float32 array), or an error code."""
        if target not in COMPONENTS:
            return E_ENUM
        m = self.map1.get(target) or self.map2[target]
        one = target in self.map1
        if query == COEFF:
            return m.points.reshape(-1).copy()
        if query == ORDER:
            return np.array([m.points.shape[0]] if one else m.points.shape[:2], np.float32)
        if query == DOMAIN:
            return np.array([m.u1, m.u2] if one else [m.u1, m.u2, m.v1, m.v2], np.float32)
        return E_ENUM

    def get(self, pname):
        """GL_MAP*_GRID_* values, or None."""
        if pname == GL["GL_MAP1_GRID_DOMAIN"]:
            return self.grid1[1:3]
        if pname == GL["GL_MAP1_GRID_SEGMENTS"]:
            return self.grid1[:1]
        if pname == GL["GL_MAP2_GRID_DOMAIN"]:
            return self.grid2[0][1:3] + self.grid2[1][1:3]
        if pname == GL["GL_MAP2_GRID_SEGMENTS"]:
            return (self.grid2[0][0], self.grid2[1][0])
        if pname == GL["GL_MAX_EVAL_ORDER"]:
            return (MAX_ORDER,)
        return None

    # ---- which maps apply (vbo_exec_eval_update) ----------------------------------

    def active(self, caps, two):
        """{attribute: map} for the enabled maps, the larger size winning."""
        maps, n = (self.map2, 2) if two else (self.map1, 1)
        out = {}

        def pick(attr, *kinds):
            for kind in kinds:
                t = GL[f"GL_MAP{n}_{kind}"]
                if caps[t]:
                    out[attr] = maps[t]
                    return
        pick("color", "COLOR_4")
        pick("tex", "TEXTURE_COORD_4", "TEXTURE_COORD_3", "TEXTURE_COORD_2", "TEXTURE_COORD_1")
        pick("normal", "NORMAL")
        pick("vertex", "VERTEX_4", "VERTEX_3")
        return out

    # ---- evaluation ------------------------------------------------------------

    def eval1(self, caps, u):
        """Attributes for parameters u (float32 array): {attr: (n, size)}; no "vertex"
        key when no vertex map is on (nothing is emitted then)."""
        act = self.active(caps, False)
        if "vertex" not in act:
            return None
        out = {}
        for attr, m in act.items():
            uu = (u - m.u1) * m.du
            out[attr] = horner_curve(m.points[:, 0, None, :], uu)
        return out

    def eval2(self, caps, u, v):
        act = self.active(caps, True)
        if "vertex" not in act:
            return None
        out = {}
        for attr, m in act.items():
            uu = (u - m.u1) * m.du
            vv = (v - m.v1) * m.dv
            if attr == "vertex" and caps[AUTO_NORMAL]:
                p, du, dv = de_casteljau_surf(m.points, uu, vv)
                if p.shape[1] == 4:
                    w, dw_u, dw_v = p[:, 3:4], du[:, 3:4], dv[:, 3:4]
                    du = du[:, :3] * w - dw_u * p[:, :3]
                    dv = dv[:, :3] * w - dw_v * p[:, :3]
                out["normal"] = normalize(cross(du, dv))
                out[attr] = p
            else:
                out[attr] = horner_surf(m.points, uu, vv)
        return out


# ---- Mesa's m_eval.c in numpy float32 ----------------------------------------------

def horner_curve(cp, t):
    """_math_horner_bezier_curve for each t: cp (order, n or 1, dim), t (n,) -> (n, dim)."""
    order = cp.shape[0]
    if order < 2:
        return np.broadcast_to(cp[0], (len(t), cp.shape[2])).astype(np.float32)
    t = t[:, None]
    bincoeff = f32(order - 1)
    s = f32(1) - t
    out = s * cp[0] + (bincoeff * t) * cp[1]
    powert = t * t
    for i in range(2, order):
        bincoeff = bincoeff * f32(order - i)
        bincoeff = bincoeff * _INV[i]
        out = s * out + (bincoeff * powert) * cp[i]
        powert = powert * t
    return out


def horner_surf(cn, u, v):
    """_math_horner_bezier_surf: cn (uorder, vorder, dim) -> (n, dim)."""
    uorder, vorder = cn.shape[:2]
    if vorder > uorder:
        if uorder >= 2:
            cp = np.stack([horner_curve(cn[:, j, None, :], u) for j in range(vorder)])
            return horner_curve(cp, v)
        return horner_curve(cn[0, :, None, :], v)
    if vorder > 1:
        cp = np.stack([horner_curve(cn[i, :, None, :], v) for i in range(uorder)])
        return horner_curve(cp, u)
    return horner_curve(cn[:, 0, None, :], u)


def de_casteljau_surf(cn, u, v):
    """_math_de_casteljau_surf: (point, du, dv), each (n, dim). Every component is
    computed as Mesa does, the points at once. Control values Mesa would read past the
    net's end (an order of 1) are taken as 0."""
    uorder, vorder, dim = cn.shape
    n = len(u)
    u, v = u[:, None], v[:, None]
    us, vs = f32(1) - u, f32(1) - v
    zero = np.zeros((n, dim), np.float32)

    def CN(i, j):
        if i < uorder and j < vorder:
            return np.broadcast_to(cn[i, j], (n, dim))
        return zero
    # Mesa's dcn scratch net; an entry it never computed reads as 0 (Mesa reads stale
    # memory there: rows past uorder - 2 when uorder > vorder >= 3)
    D = np.zeros((max(uorder, 3), max(vorder, 3), n, dim), np.result_type(u, cn))

    minorder = min(uorder, vorder)
    if minorder < 3:
        if uorder == vorder:
            du = vs * (CN(1, 0) - CN(0, 0)) + v * (CN(1, 1) - CN(0, 1))
            dv = us * (CN(0, 1) - CN(0, 0)) + u * (CN(1, 1) - CN(1, 0))
            out = us * (vs * CN(0, 0) + v * CN(0, 1)) + u * (vs * CN(1, 0) + v * CN(1, 1))
            return out, du, dv
        if minorder == uorder:
            D[1, 0] = CN(1, 0) - CN(0, 0)
            D[0, 0] = us * CN(0, 0) + u * CN(1, 0)
            for j in range(vorder - 1):
                D[1, j + 1] = CN(1, j + 1) - CN(0, j + 1)
                D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                D[0, j + 1] = us * CN(0, j + 1) + u * CN(1, j + 1)
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            for h in range(minorder, vorder - 1):
                for j in range(vorder - h):
                    D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                    D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            dv = D[0, 1] - D[0, 0]
            du = vs * D[1, 0] + v * D[1, 1]
            out = vs * D[0, 0] + v * D[0, 1]
            return out, du, dv
        # minorder == vorder
        D[0, 1] = CN(0, 1) - CN(0, 0)
        D[0, 0] = vs * CN(0, 0) + v * CN(0, 1)
        for i in range(uorder - 1):
            D[i + 1, 1] = CN(i + 1, 1) - CN(i + 1, 0)
            D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
            D[i + 1, 0] = vs * CN(i + 1, 0) + v * CN(i + 1, 1)
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
        for h in range(minorder, uorder - 1):
            for i in range(uorder - h):
                D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
                D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
        du = D[1, 0] - D[0, 0]
        dv = us * D[0, 1] + u * D[1, 1]
        out = us * D[0, 0] + u * D[1, 0]
        return out, du, dv

    # first bilinear step, then the remaining ones until the second last
    # (Mesa's loops over i, j: each entry reads only entries of the step before)
    _bilinear_step(D, cn[:, :, None, :], us, u, vs, v, uorder - 1, vorder - 1)
    for h in range(2, minorder - 1):
        _bilinear_step(D, D, us, u, vs, v, uorder - h, vorder - h)
    if uorder == vorder:
        du = vs * (D[1, 0] - D[0, 0]) + v * (D[1, 1] - D[0, 1])
        dv = us * (D[0, 1] - D[0, 0]) + u * (D[1, 1] - D[1, 0])
        out = us * (vs * D[0, 0] + v * D[0, 1]) + u * (vs * D[1, 0] + v * D[1, 1])
        return out, du, dv
    if minorder == uorder:
        D[2, 0] = D[1, 0] - D[0, 0]
        D[0, 0] = us * D[0, 0] + u * D[1, 0]
        for j in range(vorder - 1):
            D[2, j + 1] = D[1, j + 1] - D[0, j + 1]
            D[2, j] = vs * D[2, j] + v * D[2, j + 1]
            D[0, j + 1] = us * D[0, j + 1] + u * D[1, j + 1]
            D[0, j] = vs * D[0, j] + v * D[0, j + 1]
        for h in range(minorder, vorder - 1):
            for j in range(vorder - h):
                D[2, j] = vs * D[2, j] + v * D[2, j + 1]
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
        dv = D[0, 1] - D[0, 0]
        du = vs * D[2, 0] + v * D[2, 1]
        out = vs * D[0, 0] + v * D[0, 1]
        return out, du, dv
    # minorder == vorder
    D[0, 2] = D[0, 1] - D[0, 0]
    D[0, 0] = vs * D[0, 0] + v * D[0, 1]
    for i in range(uorder - 1):
        D[i + 1, 2] = D[i + 1, 1] - D[i + 1, 0]
        D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
        D[i + 1, 0] = vs * D[i + 1, 0] + v * D[i + 1, 1]
        D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
    for h in range(minorder, uorder - 1):
        for i in range(uorder - h):
            D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
    du = D[1, 0] - D[0, 0]
    dv = us * D[0, 2] + u * D[1, 2]
    out = us * D[0, 0] + u * D[1, 0]
    return out, du, dv


def _bilinear_step(D, S, us, u, vs, v, m, k):
    """One de Casteljau step of the net S into D, rows < m, columns <= k: Mesa's
    dcn[i][j] = us * S[i][j] + u * S[i+1][j], then dcn[i][j] = vs * dcn[i][j] + v *
    dcn[i][j+1] for j < k, all (i, j) at once."""
    U = us * S[:m, :k + 1] + u * S[1:m + 1, :k + 1]
    D[:m, :k + 1] = U
    D[:m, :k] = vs * U[:, :k] + v * U[:, 1:]


def cross(a, b):
    """Mesa's CROSS3, per row."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
                     a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], 1)


def normalize(n):
    """Mesa's NORMALIZE_3FV: times 1 / sqrtf(x*x + y*y + z*z), unless that is 0."""
    ln = n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1] + n[:, 2] * n[:, 2]
    with np.errstate(divide="ignore"):
        inv = np.where(ln != 0, f32(1) / np.sqrt(ln), f32(1)).astype(np.float32)
    return n * inv[:, None]


# ---- feeding the recorder --------------------------------------------------------------

def grid_steps(start, delta, i1, i2):
    """u1 + i1 * du, then du added at each step, in float (Mesa's glEvalMesh loops)."""
    u = f32(start) + f32(i1) * f32(delta)
    out = []
    for _ in range(i1, i2 + 1):
        out.append(u)
        u = f32(u + delta)
    return np.array(out, np.float32)


def emit(state, values, index=None):
    """Record evaluated vertices (values from eval1/eval2, taken at `index`) as if by
    glColor / glNormal / glTexCoord / glVertex, then put the current colour, normal and
    texture coordinate back as they were."""
    rec = state.rec
    pos = values["vertex"] if index is None else values["vertex"][index]
    n = len(pos)
    if not n:
        return
    first = rec.count()
    if "color" in values:
        c = values["color"] if index is None else values["color"][index]
        saved = rec.C[-1][1:]
        rec.C.extend(zip(range(first, first + n), *c.T.tolist()))
        rec.C.append((first + n,) + tuple(saved))
    if "normal" in values:
        nm = values["normal"] if index is None else values["normal"][index]
        saved = rec.N[-1][1:]
        rec.N.extend(zip(range(first, first + n), *nm.T.tolist()))
        rec.N.append((first + n,) + tuple(saved))
    if "tex" in values:
        t = values["tex"] if index is None else values["tex"][index]
        pad = np.zeros((n, 4), np.float32)
        pad[:, 3] = 1
        pad[:, :t.shape[1]] = t
        saved = rec.T[-4:]          # the flat stream: first vertex, s, t, r, q per entry
        rec.T.extend(v for e in zip(range(first, first + n), *pad.T.tolist()) for v in e)
        rec.T.extend((first + n, *saved))
    if pos.shape[1] == 3:
        p = np.ones((n, 4), np.float32)
        p[:, :3] = pos
        pos = p
    rec.add_vertices(pos)


def eval_coord1(state, u):
    ev = state.evaluators
    vals = ev.eval1(state.caps, np.array([u], np.float32))
    if vals is not None:
        emit(state, vals)


def eval_coord2(state, u, v):
    ev = state.evaluators
    vals = ev.eval2(state.caps, np.array([u], np.float32), np.array([v], np.float32))
    if vals is not None:
        emit(state, vals)


def eval_point1(state, i):
    n, u1, u2, _ = state.evaluators.grid1
    du = (u2 - u1) / f32(n)
    eval_coord1(state, f32(i) * du + u1)


def eval_point2(state, i, j):
    (un, u1, u2, _), (vn, v1, v2, _) = state.evaluators.grid2
    du = (u2 - u1) / f32(un)
    dv = (v2 - v1) / f32(vn)
    eval_coord2(state, f32(i) * du + u1, f32(j) * dv + v1)


CACHE = True          # draw unchanged evaluated meshes from GPU buffers


def cache_key(state, caps, two):
    """The maps' and current attributes' part of a cached mesh's key, or None when the
    evaluation is to go to the batch (see the module's docstring)."""
    if not CACHE or getattr(state, "real", None) is not None:    # a list's Compiler
        return None
    act = state.evaluators.active(caps, two)
    vertex, tex = act.get("vertex"), act.get("tex")
    if vertex is None or vertex.kind[-1] == "4" or "color" in act or (tex is not None and tex.kind[-1] in "34"):
        return None
    auto = two and bool(caps[AUTO_NORMAL])
    return (tuple((attr, m.key) for attr, m in act.items()), auto,
            None if auto or "normal" in act else tuple(state.normal), None if tex else tuple(state.tex))


class Indexed(list):
    """draw_mesh's primitives with .row_of: each vertex's row in the evaluated values
    (.rows of them), so the renderer shares equal vertices without sorting them."""

    def __init__(self, prims, index, rows):
        super().__init__(prims)
        self.row_of, self.rows = index, rows


def join(lists):
    """One primitive list of several (a group's meshes); Indexed when all are."""
    prims = [p for ps in lists for p in ps]
    if not all(isinstance(ps, Indexed) for ps in lists):
        return prims
    offsets = np.cumsum([0] + [ps.rows for ps in lists])
    return Indexed(prims, np.concatenate([ps.row_of + o for ps, o in zip(lists, offsets)]), int(offsets[-1]))


def mesh_prims(values, pieces):
    """draw_mesh's primitives (Indexed) for evaluated values and [(mode, index array)]."""
    if not pieces:
        return Indexed([], np.zeros(0, np.int64), 0)
    index = np.concatenate([i for _, i in pieces])      # one gather, then views
    ends = np.cumsum([len(i) for _, i in pieces]).tolist()
    pos, nrm, tex = values["vertex"][index], values.get("normal"), values.get("tex")
    nrm = None if nrm is None else nrm[index]
    if tex is not None:
        tex = tex[index] if tex.shape[1] == 2 else np.concatenate([tex[index], np.zeros((len(index), 1), f32)], 1)
    return Indexed([(mode, pos[e - len(i):e], None if nrm is None else nrm[e - len(i):e],
                     None if tex is None else tex[e - len(i):e]) for (mode, i), e in zip(pieces, ends)],
                   index, len(values["vertex"]))


def draw(state, key, evaluate, pieces):
    """Draw pieces() [(mode, index array)] of the values evaluate() gives: as a cached
    mesh when key is not None, else into the batch as glBegin / glEvalCoord... / glEnd."""
    if key is not None:
        state.draw_mesh(key, lambda: mesh_prims(evaluate(), pieces()))
        return
    values = evaluate()
    for mode, index in pieces():
        _run(state, mode, values, index)


def _run(state, mode, values, index):
    state.begin(mode)
    emit(state, values, index)
    state.end()


def eval_mesh1(state, mode, i1, i2):
    """glEvalMesh1 once the mode is valid and outside glBegin/glEnd."""
    prim = {POINT: POINTS, LINE: LINE_STRIP}.get(mode)
    if prim is None:
        return E_ENUM
    ev = state.evaluators
    if "vertex" not in ev.active(state.caps, False):
        return None
    _, u1, _, du = ev.grid1
    us = grid_steps(u1, du, i1, i2)
    key = cache_key(state, state.caps, False)
    if key is not None:
        key = ("evalmesh1", key, u1, du, prim, i1, i2)
    draw(state, key, lambda: ev.eval1(state.caps, us), lambda: [(prim, np.arange(len(us)))])


def eval_mesh2(state, mode, i1, i2, j1, j2):
    if mode not in (POINT, LINE, FILL):
        return E_ENUM
    ev = state.evaluators
    if "vertex" not in ev.active(state.caps, True):
        return None
    (_, u1, _, du), (_, v1, _, dv) = ev.grid2
    us = grid_steps(u1, du, i1, i2)
    vs = grid_steps(v1, dv, j1, j2)
    nu, nv = len(us), len(vs)

    def pieces():
        # every grid point once, row (v) major: point (i, j) is j * nu + i
        grid = np.arange(nu * nv).reshape(nv, nu)
        if mode == POINT:
            return [(POINTS, grid.reshape(-1))]
        if mode == LINE:
            return [(LINE_STRIP, grid[j]) for j in range(nv)] + [(LINE_STRIP, grid[:, i]) for i in range(nu)]
        return [(TRIANGLE_STRIP, np.stack([grid[j], grid[j + 1]], 1).reshape(-1)) for j in range(nv - 1)]
    key = cache_key(state, state.caps, True)
    if key is not None:
        key = ("evalmesh2", key, u1, du, v1, dv, mode, i1, i2, j1, j2)
    draw(state, key, lambda: ev.eval2(state.caps, np.tile(us, nv), np.repeat(vs, nu)), pieces)
