"""The GLU tessellator against libGLU's (through PyOpenGL): every callback, value for value,
and the pixels of polygons drawn from the callbacks against Mesa + libGLU."""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from OpenGL import GLU as REF
from fixedgl import GLU as OURS
from tests.harness import compare

RULES = (100130, 100131, 100132, 100133, 100134)    # ODD NONZERO POSITIVE NEGATIVE ABS_GEQ_TWO


def _circle(n, r, cx=0.0, cy=0.0, z=0.0, cw=False):
    a = [2 * math.pi * i / n for i in range(n)]
    return [(cx + r * math.cos(t), cy + (-1 if cw else 1) * r * math.sin(t), z) for t in a]


def _star(n, r):
    return [(r * math.cos(4 * math.pi * i / n), r * math.sin(4 * math.pi * i / n), 0.0) for i in range(n)]


SQUARE = [(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)]
POLYGONS = {
    "triangle": [[(0, 0, 0), (3, 0, 0), (0, 2, 0)]],
    "convex": [SQUARE],
    "clockwise": [SQUARE[::-1]],
    "concave": [[(0, 0, 0), (6, 0, 0), (6, 6, 0), (3, 2, 0), (0, 6, 0)]],
    "comb": [[(0, 0, 0), (9, 0, 0), (9, 5, 0), (8, 5, 0), (7, 1, 0), (6, 5, 0), (5, 1, 0), (4, 5, 0),
              (3, 1, 0), (2, 5, 0), (1, 1, 0), (0, 5, 0)]],
    "star": [_star(5, 5.0)],
    "star7": [_star(7, 3.0)],
    "bowtie": [[(0, 0, 0), (4, 4, 0), (4, 0, 0), (0, 4, 0)]],
    "hole": [SQUARE, [(1, 1, 0), (1, 3, 0), (3, 3, 0), (3, 1, 0)]],
    "hole same turn": [SQUARE, [(1, 1, 0), (3, 1, 0), (3, 3, 0), (1, 3, 0)]],
    "concave two holes": [[(0, 0, 0), (10, 0, 0), (10, 8, 0), (5, 4, 0), (0, 8, 0)],
                          [(1, 1, 0), (1, 3, 0), (3, 3, 0), (3, 1, 0)],
                          [(6, 1, 0), (6, 2, 0), (9, 2, 0), (9, 1, 0)]],
    "nested": [_circle(12, 5), _circle(12, 3), _circle(8, 1)],
    "overlapping": [SQUARE, [(2, 2, 0), (6, 2, 0), (6, 6, 0), (2, 6, 0)], [(1, -1, 0), (3, -1, 0), (3, 5, 0)]],
    "shared edge": [[(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)], [(2, 0, 0), (4, 0, 0), (4, 2, 0), (2, 2, 0)]],
    "collinear": [[(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0), (3, 3, 0), (0, 3, 0)]],
    "all collinear": [[(0, 0, 0), (1, 1, 0), (2, 2, 0), (3, 3, 0)]],
    "duplicates": [[(0, 0, 0), (0, 0, 0), (4, 0, 0), (4, 0, 0), (4, 4, 0), (2, 2, 0), (2, 2, 0), (0, 4, 0)]],
    "one point": [[(1, 1, 0), (1, 1, 0), (1, 1, 0)]],
    "two vertices": [[(0, 0, 0), (1, 0, 0)], [(0, 0, 0), (3, 0, 0), (0, 3, 0)]],
    "spike": [[(0, 0, 0), (4, 0, 0), (4, 4, 0), (2, 4, 0), (2, 8, 0), (2, 4, 0), (0, 4, 0)]],
    "tilted 3d": [[(x, y, 0.5 * x - 0.25 * y + 1) for x, y, _ in _circle(9, 3)]],
    "vertical plane": [[(0, x, y) for x, y, _ in [(0, 0, 0), (5, 0, 0), (5, 5, 0), (2, 1, 0), (0, 5, 0)]]],
    "long circle": [_circle(140, 4)],                    # past libtess's 100-vertex cache
    "long with hole": [_circle(60, 4), _circle(50, 2, cw=True)],
}


class Log:
    """Records every callback a tessellator makes; vertex data are ints, combined
    vertices get new tagged tuples."""

    def __init__(self, glu, data_forms=False, edge_flag=False, combine=True):
        self.glu, self.events = glu, []
        t = self.tess = glu.gluNewTess()
        ev = self.events
        if data_forms:
            glu.gluTessCallback(t, glu.GLU_TESS_BEGIN_DATA, lambda k, p: ev.append(("begin", k, p)))
            glu.gluTessCallback(t, glu.GLU_TESS_VERTEX_DATA, lambda *a: ev.append(("vertex",) + a))
            glu.gluTessCallback(t, glu.GLU_TESS_END_DATA, lambda p: ev.append(("end", p)))
            glu.gluTessCallback(t, glu.GLU_TESS_ERROR_DATA, lambda e, p: ev.append(("error", e, p)))
            if edge_flag:
                glu.gluTessCallback(t, glu.GLU_TESS_EDGE_FLAG_DATA, lambda f, p: ev.append(("flag", f, p)))
            if combine:
                glu.gluTessCallback(t, glu.GLU_TESS_COMBINE_DATA, lambda c, d, w, p: self._combine(c, d, w, p))
        else:
            glu.gluTessCallback(t, glu.GLU_TESS_BEGIN, lambda k: ev.append(("begin", k)))
            glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, lambda v: ev.append(("vertex", v)))
            glu.gluTessCallback(t, glu.GLU_TESS_END, lambda: ev.append(("end",)))
            glu.gluTessCallback(t, glu.GLU_TESS_ERROR, lambda e: ev.append(("error", e)))
            if edge_flag:
                glu.gluTessCallback(t, glu.GLU_TESS_EDGE_FLAG, lambda f: ev.append(("flag", f)))
            if combine:
                glu.gluTessCallback(t, glu.GLU_TESS_COMBINE, lambda c, d, w: self._combine(c, d, w))

    def _combine(self, coords, data, weights, *poly):
        assert coords.dtype == np.float64 and weights.dtype == np.float32
        self.events.append(("combine", tuple(coords.tolist()), tuple(data), tuple(weights.tolist())) + poly)
        return ("new", len(self.events))


def tessellate(glu, contours, rule=None, boundary=False, normal=None, poly="polygon", old_api=False, **kw):
    log = Log(glu, **kw)
    t = log.tess
    if rule is not None:
        glu.gluTessProperty(t, glu.GLU_TESS_WINDING_RULE, rule)
    if boundary:
        glu.gluTessProperty(t, glu.GLU_TESS_BOUNDARY_ONLY, True)
    if normal is not None:
        glu.gluTessNormal(t, *normal)
    k = 0
    if old_api:
        glu.gluBeginPolygon(t)
    else:
        glu.gluTessBeginPolygon(t, poly)
    for i, contour in enumerate(contours):
        if old_api:
            if i:
                glu.gluNextContour(t, glu.GLU_UNKNOWN)
        else:
            glu.gluTessBeginContour(t)
        for p in contour:
            glu.gluTessVertex(t, p, k)
            k += 1
        if not old_api:
            glu.gluTessEndContour(t)
    if old_api:
        glu.gluEndPolygon(t)
    else:
        glu.gluTessEndPolygon(t)
    glu.gluDeleteTess(t)
    return log.events


def same(contours, **kw):
    """Ours twice (the second may replay the first's trace, fixedgl.tess.TRACES) and libGLU."""
    ours = tessellate(OURS, contours, **kw)
    again = tessellate(OURS, contours, **kw)
    ref = tessellate(REF, contours, **kw)
    assert ours == ref
    assert again == ref
    return ours


@pytest.mark.parametrize("name", sorted(POLYGONS))
@pytest.mark.parametrize("rule", RULES)
def test_callbacks_match_libglu(name, rule):
    for boundary in (False, True):
        for edge_flag in (False, True):
            same(POLYGONS[name], rule=rule, boundary=boundary, edge_flag=edge_flag)


@pytest.mark.parametrize("name", sorted(POLYGONS))
def test_callbacks_with_normal_and_data_forms(name):
    for normal in ((0, 0, 1), (0, 0, -1), (1, 1, 1), (0, 0, 0)):
        for rule in (100130, 100132, 100133):
            same(POLYGONS[name], rule=rule, normal=normal, data_forms=True, edge_flag=(rule == 100132))


def test_output_is_not_trivial():
    """The comparisons above see fans, strips, lone triangles, line loops and combines."""
    kinds = set()
    for contours in POLYGONS.values():
        for kw in ({}, {"edge_flag": True}, {"boundary": True}):
            kinds |= {e[0] if e[0] != "begin" else e[1] for e in tessellate(OURS, contours, **kw)}
    assert {2, 4, 5, 6, "combine", "flag", "vertex"} <= kinds


def test_star_combines_intersections():
    events = same(POLYGONS["star"], rule=100131)
    combines = [e for e in events if e[0] == "combine"]
    assert len(combines) == 5
    assert all(abs(sum(e[3]) - 1) < 1e-6 for e in combines)
    assert any(isinstance(e[1], tuple) and e[1][0] == "new" for e in events if e[0] == "vertex")


def test_no_combine_callback_reports_need_combine():
    events = same(POLYGONS["star"], combine=False)
    assert events == [("error", 100156)]
    # merging duplicate vertices needs no combine callback
    assert ("error", 100156) not in same(POLYGONS["duplicates"], combine=False)


# ---- the trace cache: a polygon tessellated again replays its callbacks ------------------------

@pytest.fixture
def replays(monkeypatch):
    """The traces replayed (fixedgl.tess._Trace.replay), from an empty cache."""
    from fixedgl import tess
    monkeypatch.setattr(tess, "_traces", type(tess._traces)())
    monkeypatch.setattr(tess, "_trace_items", [0])
    calls, replay = [], tess._Trace.replay
    monkeypatch.setattr(tess._Trace, "replay", lambda self, t: (calls.append(self), replay(self, t)))
    return calls


@pytest.mark.parametrize("name", ["star", "concave two holes", "long with hole", "duplicates", "convex"])
def test_trace_replayed_equals_libglu(replays, name):
    ref = tessellate(REF, POLYGONS[name], rule=100131, edge_flag=(name == "star"))
    for k in range(3):
        assert tessellate(OURS, POLYGONS[name], rule=100131, edge_flag=(name == "star")) == ref
        assert len(replays) == k


def _tessellate_objects(contours, datas, combine=True):
    """Our callbacks for contours whose vertices carry the objects datas; COMBINE returns
    a new object each time. (vertex data seen, combine calls)"""
    seen, combines = [], []
    t = OURS.gluNewTess()
    OURS.gluTessCallback(t, OURS.GLU_TESS_VERTEX, seen.append)
    if combine:
        OURS.gluTessCallback(t, OURS.GLU_TESS_COMBINE,
                             lambda c, d, w: combines.append((c.tolist(), d, w.tolist(), object())) or combines[-1][3])
    OURS.gluTessProperty(t, OURS.GLU_TESS_WINDING_RULE, OURS.GLU_TESS_WINDING_NONZERO)
    OURS.gluTessBeginPolygon(t, None)
    it = iter(datas)
    for contour in contours:
        OURS.gluTessBeginContour(t)
        for p in contour:
            OURS.gluTessVertex(t, p, next(it))
        OURS.gluTessEndContour(t)
    OURS.gluTessEndPolygon(t)
    OURS.gluDeleteTess(t)
    return seen, combines


def test_trace_substitutes_combine_data(replays):
    """The star's intersections: a replay hands out what its own COMBINE calls returned,
    and passes those (not the first run's) to later COMBINE calls."""
    datas = [object() for _ in range(7)]
    contours = [_star(7, 3.0)]
    seen1, comb1 = _tessellate_objects(contours, datas)
    seen2, comb2 = _tessellate_objects(contours, datas)
    assert len(replays) == 1 and len(comb1) == len(comb2) >= 7
    new1, new2 = [c[3] for c in comb1], [c[3] for c in comb2]
    assert [(c, w) for c, _, w, _ in comb1] == [(c, w) for c, _, w, _ in comb2]
    assert any(n in new1 for _, d, _, _ in comb1 for n in d)     # a combine of a combined vertex
    swap = dict(zip(map(id, new1), new2))
    assert [[swap.get(id(x), x) for x in d] for _, d, _, _ in comb1] == [d for _, d, _, _ in comb2]
    assert [swap.get(id(x), x) for x in seen1] == seen2 and not set(map(id, new1)) & set(map(id, seen2))


def test_trace_keyed_on_inputs(replays):
    """Other coordinates, other data objects, another rule: tessellated afresh."""
    contours = [list(c) for c in POLYGONS["concave two holes"]]
    datas = list(range(len(sum(contours, []))))
    _tessellate_objects(contours, datas)
    _tessellate_objects(contours, datas)
    assert len(replays) == 1
    moved = [list(c) for c in contours]
    moved[0][3] = (5.0, 4.5, 0.0)
    assert _tessellate_objects(moved, datas)[0] == _tessellate_objects(moved, datas)[0]
    assert len(replays) == 2            # the moved polygon's own trace, once
    seen, _ = _tessellate_objects(contours, [object() for _ in datas])
    assert len(replays) == 2 and len(seen) > 0
    ref = tessellate(REF, moved, rule=100130)
    assert tessellate(OURS, moved, rule=100130) == ref and len(replays) == 2


def test_trace_not_kept_when_combine_returns_input_data(replays):
    datas = [object() for _ in range(5)]
    t = OURS.gluNewTess()
    seen = []
    OURS.gluTessCallback(t, OURS.GLU_TESS_VERTEX, seen.append)
    OURS.gluTessCallback(t, OURS.GLU_TESS_COMBINE, lambda c, d, w: datas[0])
    for _ in range(2):
        OURS.gluTessBeginPolygon(t, None)
        OURS.gluTessBeginContour(t)
        for p, d in zip(_star(5, 5.0), datas):
            OURS.gluTessVertex(t, p, d)
        OURS.gluTessEndContour(t)
        OURS.gluTessEndPolygon(t)
    assert not replays and seen[:len(seen) // 2] == seen[len(seen) // 2:]


def test_trace_cache_bound(replays, monkeypatch):
    from fixedgl import tess
    monkeypatch.setattr(tess, "TRACE_ITEMS", 200)
    for k in range(40):
        _tessellate_objects([_circle(12, 1.0 + k)], list(range(12)))
        assert tess._trace_items[0] <= 200
        assert tess._trace_items[0] == sum(len(t.data) + len(t.events) for t in tess._traces.values())
    assert 0 < len(tess._traces) < 40
    _tessellate_objects([_circle(12, 40.0)], list(range(12)))       # the latest is kept
    assert len(replays) == 1
    _tessellate_objects([_circle(12, 1.0)], list(range(12)))        # the first is gone
    assert len(replays) == 1
    _tessellate_objects([_circle(200, 1.0)], list(range(200)))      # past the bound: not kept
    assert all(len(t.data) < 200 for t in tess._traces.values())


def test_old_polygon_api():
    """gluBeginPolygon passes a NULL polygon pointer: PyOpenGL then calls a
    VERTEX_DATA callback with the vertex alone."""
    for name in ("concave", "hole", "star", "long with hole"):
        for data_forms in (False, True):
            events = same(POLYGONS[name], old_api=True, data_forms=data_forms)
            assert events
    assert ("vertex", 0) in same(POLYGONS["triangle"], old_api=True, data_forms=True)


def test_polygon_data_reaches_callbacks():
    poly = {"any": "object"}
    events = same(POLYGONS["hole"], data_forms=True, edge_flag=True, poly=poly)
    assert all(e[-1] is poly for e in events)


def _calls(glu, script):
    events = []
    t = glu.gluNewTess()
    glu.gluTessCallback(t, glu.GLU_TESS_ERROR, lambda e: events.append(("error", e)))
    glu.gluTessCallback(t, glu.GLU_TESS_BEGIN, lambda k: events.append(("begin", k)))
    glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, lambda v: events.append(("vertex", v)))
    glu.gluTessCallback(t, glu.GLU_TESS_END, lambda: events.append(("end",)))
    script(glu, t, events)
    return events


def _misuse(glu, t, ev):
    tri = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    for i, p in enumerate(tri):         # no begin at all
        glu.gluTessVertex(t, p, i)
    glu.gluTessEndPolygon(t)
    glu.gluTessBeginPolygon(t, None)    # no contour
    glu.gluTessEndContour(t)
    glu.gluTessBeginContour(t)
    glu.gluTessBeginPolygon(t, None)    # polygon inside a contour
    glu.gluTessEndContour(t)
    glu.gluTessBeginContour(t)
    for i, p in enumerate(tri):
        glu.gluTessVertex(t, p, 10 + i)
    glu.gluTessEndPolygon(t)
    glu.gluTessBeginPolygon(t, None)
    glu.gluTessBeginContour(t)
    glu.gluTessVertex(t, (1e200, 0, 0), 20)
    glu.gluTessVertex(t, (0, -1e151, 0), 21)
    glu.gluTessVertex(t, (0, 1, 0), 22)
    glu.gluTessEndContour(t)
    glu.gluTessEndPolygon(t)
    glu.gluTessBeginPolygon(t, None)
    glu.gluDeleteTess(t)                # inside a polygon


def _properties(glu, t, ev):
    get = lambda: ev.append(tuple(glu.gluGetTessProperty(t, w) for w in (
        glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_BOUNDARY_ONLY, glu.GLU_TESS_TOLERANCE)))
    get()
    for which, value in ((glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_POSITIVE),
                         (glu.GLU_TESS_WINDING_RULE, 100130.5), (glu.GLU_TESS_WINDING_RULE, -1),
                         (glu.GLU_TESS_WINDING_RULE, 7),        # libGLU falls into BOUNDARY_ONLY
                         (glu.GLU_TESS_WINDING_RULE, 0),
                         (glu.GLU_TESS_BOUNDARY_ONLY, 2), (glu.GLU_TESS_TOLERANCE, 0.25),
                         (glu.GLU_TESS_TOLERANCE, 1.5), (glu.GLU_TESS_TOLERANCE, -0.1), (12345, 1)):
        glu.gluTessProperty(t, which, value)
        get()
    ev.append(glu.gluGetTessProperty(t, 12345))


@pytest.mark.parametrize("script", [_misuse, _properties])
def test_errors_match_libglu(script):
    ours = _calls(OURS, script)
    assert ours == _calls(REF, script)
    assert any(e[0] == "error" for e in ours if isinstance(e[0], str))


def test_error_strings_and_bad_calls():
    for code in range(100151, 100158):
        assert OURS.gluErrorString(code) == REF.gluErrorString(code)
    t = OURS.gluNewTess()
    for glu in (OURS, REF):
        with pytest.raises(ValueError):
            glu.gluTessCallback(glu.gluNewTess(), 100112, None)    # GLU_TESS_MESH: not in PyOpenGL
        with pytest.raises(ValueError):
            glu.gluTessVertex(t if glu is OURS else glu.gluNewTess(), (1, 2), 0)


def test_get_property_into_an_array():
    import ctypes
    t = OURS.gluNewTess()
    OURS.gluTessProperty(t, OURS.GLU_TESS_TOLERANCE, 0.5)
    out, cd = np.zeros(1), ctypes.c_double()
    assert OURS.gluGetTessProperty(t, OURS.GLU_TESS_TOLERANCE, out) is None
    assert OURS.gluGetTessProperty(t, OURS.GLU_TESS_WINDING_RULE, cd) is None
    assert out[0] == 0.5 and cd.value == OURS.GLU_TESS_WINDING_ODD


def test_removing_a_callback():
    log = Log(OURS, edge_flag=True)
    OURS.gluTessCallback(log.tess, OURS.GLU_TESS_EDGE_FLAG, None)   # back to fans and strips
    OURS.gluTessBeginPolygon(log.tess, None)
    OURS.gluTessBeginContour(log.tess)
    for i, p in enumerate(POLYGONS["convex"][0]):
        OURS.gluTessVertex(log.tess, p, i)
    OURS.gluTessEndContour(log.tess)
    OURS.gluTessEndPolygon(log.tess)
    assert log.events == [("begin", 6), ("vertex", 0), ("vertex", 1), ("vertex", 2), ("vertex", 3), ("end",)]


_coord = st.one_of(st.integers(-4, 4).map(float), st.floats(-5, 5, allow_nan=False, width=32))
_contour = st.lists(st.tuples(_coord, _coord, st.just(0.0)), min_size=1, max_size=12)


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(contours=st.lists(_contour, min_size=1, max_size=4), rule=st.sampled_from(RULES),
       boundary=st.booleans(), edge_flag=st.booleans(),
       normal=st.sampled_from([None, (0, 0, 1), (0, 0, -1), (0.2, -0.3, 1)]))
def test_random_polygons_match_libglu(contours, rule, boundary, edge_flag, normal):
    same(contours, rule=rule, boundary=boundary, edge_flag=edge_flag, normal=normal)


# ---- pixels: a concave polygon with holes and a star, drawn from the callbacks ----------------

def tess_scene(gl, rule, use_list=False, outline=False):
    """outline: GL_LINE polygons with the EDGE_FLAG callback on glEdgeFlag (the boundary only)."""
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluOrtho2D(-1.0, 11.0, -1.0, 11.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    t = gl.gluNewTess()
    gl.gluTessCallback(t, gl.GLU_TESS_BEGIN, gl.glBegin)
    gl.gluTessCallback(t, gl.GLU_TESS_VERTEX, lambda v: (gl.glColor3f(*v[3:]), gl.glVertex3d(*v[:3])))
    gl.gluTessCallback(t, gl.GLU_TESS_END, gl.glEnd)
    gl.gluTessCallback(t, gl.GLU_TESS_COMBINE, lambda c, d, w: (c[0], c[1], c[2], 1.0, 1.0, 1.0))
    gl.gluTessProperty(t, gl.GLU_TESS_WINDING_RULE, rule)
    gl.gluTessNormal(t, 0.0, 0.0, 1.0)      # keeps the clockwise star's windings negative
    if outline:
        gl.gluTessCallback(t, gl.GLU_TESS_EDGE_FLAG, gl.glEdgeFlag)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    if use_list:
        gl.glNewList(1, gl.GL_COMPILE)
    contours = [
        [(0, 0), (10, 0), (10, 10), (7, 4), (5, 9), (3, 4), (0, 10)],      # concave
        [(1, 1), (1, 3), (4, 3), (4, 1)],                                   # holes
        [(6, 1), (9, 1), (9, 3), (6, 3)],
        [(2, 0.5), (8, 0.5), (8, 2), (2, 2)],                               # overlapping both
    ]
    star = [(5 + 3 * math.cos(4 * math.pi * i / 5 + 0.3), 6 + 3 * math.sin(4 * math.pi * i / 5 + 0.3))
            for i in range(5)]
    for poly in (contours, [star[::-1]]):             # the star clockwise: negative windings
        gl.gluTessBeginPolygon(t, None)
        for c in poly:
            gl.gluTessBeginContour(t)
            for x, y in c:
                v = (x, y, 0.0, x / 10, y / 10, 0.5)
                gl.gluTessVertex(t, v[:3], v)
            gl.gluTessEndContour(t)
        gl.gluTessEndPolygon(t)
    gl.gluDeleteTess(t)
    if use_list:
        gl.glEndList()
        gl.glTranslatef(0.25, 0.0, 0.0)
        gl.glCallList(1)


@pytest.mark.parametrize("rule", RULES)
def test_tessellated_pixels_match_mesa(reference, rule):
    ours, ref = compare(reference, tess_scene, rule=rule)
    background = np.array([26, 26, 51, 255])
    assert (np.abs(ours.astype(int) - background).max(axis=2) > 2).mean() > 0.05


@pytest.mark.parametrize("use_list, outline", [(True, False), (False, True)])
def test_tessellated_list_and_outline_match_mesa(reference, use_list, outline):
    ours, ref = compare(reference, tess_scene, rule=100131, use_list=use_list, outline=outline)
    background = np.array([26, 26, 51, 255])
    assert (np.abs(ours.astype(int) - background).max(axis=2) > 2).mean() > 0.05


def test_event_queue_sort_without_ties():
    """Distinct vertices are sorted by sorted(); the same order as libtess's quicksort
    (which a duplicate vertex, left out afterwards, makes run)."""
    import random
    from types import SimpleNamespace
    from fixedgl import tess
    rng = random.Random(3)

    def order(pts):
        q = tess._EventQueue.__new__(tess._EventQueue)
        q.keys = pts
        return q._sorted()
    for _ in range(500):
        pts = [SimpleNamespace(s=rng.choice([rng.randint(-5, 5), rng.random()]), t=rng.random())
               for _ in range(rng.randint(1, 60))]
        if len({(p.s, p.t) for p in pts}) < len(pts):
            continue
        n = len(pts)
        slow = [i for i in order(pts + [SimpleNamespace(s=pts[0].s, t=pts[0].t)]) if i != n]
        assert order(pts) == slow
