"""Evaluators in display lists, against Mesa: glMap1/glMap2 are compiled with a copy of
their control points, glMapGrid / glEvalCoord / glEvalPoint / glEvalMesh are commands
evaluated at replay with the maps, grids and enables current then (Mesa's dlist.c).
And evaluated meshes drawn from the cache: the same pixels and current attributes when
the maps, grid, enables or current attributes change between draws."""
import numpy as np
import pytest

from tests.harness import compare, run_fixedgl
from tests.test_evaluators import BEZCURVE, BEZMESH, checker_texture, lights, net, ortho


def _map_coeff(gl, target, n):
    v = np.zeros(n, np.float32)
    gl.glGetMapfv(target, gl.GL_COEFF, v)
    gl.glGetMapfv(target, gl.GL_DOMAIN, v[n - 4:])
    gl.log.append(("coeff", v.astype(np.float64)))


def surface_list_scene(gl, mode="GL_COMPILE", enable_inside=True, change=False, points=False):
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    ortho(gl)
    lights(gl)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    pts = np.array(BEZMESH, np.float32)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, getattr(gl, mode))
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, pts)
    if enable_inside:
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(12, 0.0, 1.0, 10, 0.0, 1.0)
    if points:
        gl.glBegin(gl.GL_POINTS)
        for i in range(13):
            gl.glEvalPoint2(i, i % 11)
            gl.glEvalCoord2f(i / 12.0, 0.5)
        gl.glEnd()
    else:
        gl.glEvalMesh2(gl.GL_FILL, 0, 12, 0, 10)
    gl.glEndList()
    pts[0, 0, 2] = -3.0         # the list keeps its copy
    if change:
        # the list's own glMap replaces this one; the grid and the enables are the list's
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, net(3, 3, seed=4))
        gl.glDisable(gl.GL_AUTO_NORMAL)
        # Mesa's current normal is stale vbo memory here (see test_evaluators' xfail)
        gl.glNormal3f(0.3, 0.4, 0.8)
    if not enable_inside:
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glPointSize(3.0)
    gl.glCallList(lst)
    gl.glTranslatef(0.3, 0.2, -0.5)
    gl.glCallList(lst)
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)
    _map_coeff(gl, gl.GL_MAP2_VERTEX_3, 52)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
@pytest.mark.parametrize("enable_inside", [True, False])
def test_surface_in_list(reference, mode, enable_inside):
    compare(reference, surface_list_scene, mode=mode, enable_inside=enable_inside)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_surface_in_list_state_changed(reference, mode):
    compare(reference, surface_list_scene, mode=mode, change=True)


def test_eval_points_in_list(reference):
    compare(reference, surface_list_scene, points=True)


def mesh_only_list_scene(gl, mode="GL_COMPILE"):
    """A list with only glEvalMesh2: the maps, grid and enables are those current at
    each replay."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    ortho(gl)
    lights(gl)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, getattr(gl, mode))
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)
    gl.glEndList()
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, BEZMESH)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0)
    gl.glPushMatrix()
    gl.glTranslatef(-1.5, 0.0, 0.0)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glScalef(0.6, 0.6, 0.6)
    gl.glCallList(lst)
    gl.glPopMatrix()
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, net(4, 3, seed=2))
    gl.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 0.5)
    gl.glTranslatef(1.5, 0.0, 0.0)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    gl.glCallList(lst)
    gl.glDisable(gl.GL_MAP2_VERTEX_3)
    gl.glTranslatef(0.0, 2.0, 0.0)
    gl.glCallList(lst)              # no vertex map on: nothing


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_mesh_only_list(reference, mode):
    compare(reference, mesh_only_list_scene, mode=mode)


def curve_list_scene(gl, mode="GL_COMPILE"):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    ortho(gl, 5.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    lst = gl.glGenLists(2)
    gl.glNewList(lst, getattr(gl, mode))
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, BEZCURVE)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(31):
        gl.glEvalCoord1f(i / 30.0)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(lst + 1, getattr(gl, mode))
    gl.glMapGrid1f(20, 0.0, 1.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 20)
    gl.glEvalMesh1(gl.GL_POINT, 0, 20)
    gl.glEndList()
    gl.glDisable(gl.GL_MAP1_VERTEX_3)
    gl.glCallList(lst)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glPointSize(4.0)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [[-4.0, 2.0, 0.0], [0.0, -4.0, 0.0], [4.0, 3.0, 0.0]])
    gl.glCallList(lst + 1)
    gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)


def test_curve_in_list(reference):
    compare(reference, curve_list_scene)


@pytest.mark.xfail(reason="Mesa's replay of a glEvalMesh1 list compiled with GL_COMPILE_AND_EXECUTE "
                          "draws a zigzag between points of the map current at compile time and of "
                          "the one current at replay; fixedgl evaluates the replay's map only",
                   strict=True)
def test_curve_in_list_compile_and_execute(reference):
    compare(reference, curve_list_scene, mode="GL_COMPILE_AND_EXECUTE")


def get_map_scene(gl, mode="GL_COMPILE"):
    """glGetMap after a list compiles a map: GL_COMPILE leaves the map alone until the
    list runs; errors in the list come when it runs (or at once with COMPILE_AND_EXECUTE)."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    lst = gl.glGenLists(1)
    gl.glNewList(lst, getattr(gl, mode))
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, -1.0, 2.0, [[7.0, 8.0, 9.0], [1.5, 2.5, 3.5]])
    gl.glMapGrid1f(0, 0.0, 1.0)                 # GL_INVALID_VALUE
    gl.glEvalMesh1(gl.GL_FILL, 0, 4)            # GL_INVALID_ENUM
    gl.glEndList()
    gl.log.append(("compile error", gl.glGetError()))
    _map_coeff(gl, gl.GL_MAP1_VERTEX_3, 10)
    gl.glGetFloatv(gl.GL_MAP1_GRID_SEGMENTS)
    gl.glCallList(lst)
    gl.log.append(("replay error", gl.glGetError()))
    gl.log.append(("replay error 2", gl.glGetError()))
    _map_coeff(gl, gl.GL_MAP1_VERTEX_3, 10)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_get_map_after_list(reference, mode):
    compare(reference, get_map_scene, mode=mode)


# ---- cached evaluated meshes -----------------------------------------------------------

def cached_scene(gl, auto=True):
    """The same mesh drawn again and again, with a map, the grid, an enable or the
    current normal / texture coordinate changed in between; current values queried.
    auto=False: without GL_AUTO_NORMAL from the start (after a GL_AUTO_NORMAL mesh,
    Mesa's current normal is stale vbo memory, see test_evaluators' xfail)."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    ortho(gl, 6.0)
    lights(gl)
    checker_texture(gl)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, BEZMESH)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    if auto:
        gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0)
    gl.glColor3f(0.9, 0.8, 0.3)
    gl.glNormal3f(0.0, 0.6, 0.8)
    gl.glTexCoord2f(0.3, 0.6)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)
    gl.glEndList()

    def at(x, y):
        gl.glLoadIdentity()
        gl.glTranslatef(x, y, 0.0)
        gl.glRotatef(85.0, 1.0, 1.0, 1.0)
        gl.glScalef(0.55, 0.55, 0.55)

    def queries():
        gl.glGetFloatv(gl.GL_CURRENT_COLOR)
        if not auto:
            gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
        gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)

    at(-4.0, 4.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)
    at(0.0, 4.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)          # the same mesh again
    queries()
    at(4.0, 4.0)
    gl.glCallList(lst)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, net(4, 4, seed=3))
    at(-4.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)          # a new map
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, BEZMESH)
    gl.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 0.5)
    at(0.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)          # the old map, a new grid
    gl.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    at(4.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)          # a texture map on
    queries()
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glTexCoord2f(0.3, 0.6)       # Mesa draws with stale vbo memory otherwise
    at(-4.0, -4.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)          # the current texcoord
    if not auto:
        gl.glNormal3f(0.8, 0.0, 0.6)
    gl.glTexCoord2f(0.9, 0.1)
    at(0.0, -4.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)          # other current ones
    queries()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    at(4.0, -4.0)
    gl.glEvalMesh2(gl.GL_FILL, 2, 6, 0, 8)          # other mesh arguments
    gl.glEvalMesh2(gl.GL_LINE, 2, 6, 0, 8)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 3, 3)          # one row: no strip
    gl.glEvalMesh2(gl.GL_LINE, 5, 4, 0, 8)          # no columns
    gl.glEvalMesh1(gl.GL_LINE, 3, 2)
    queries()


@pytest.mark.parametrize("auto", [True, False])
def test_cached_meshes(reference, auto):
    compare(reference, cached_scene, auto=auto)


def test_cached_meshes_evaluated_once(monkeypatch):
    """A frame drawn again evaluates nothing: its meshes are all in the renderer's cache."""
    from fixedgl import evaluators as ev
    calls = []
    eval2 = ev.Evaluators.eval2

    def counting(self, *args):
        calls.append(1)
        return eval2(self, *args)
    monkeypatch.setattr(ev.Evaluators, "eval2", counting)
    counts = []

    def twice(gl):
        from tests import harness
        meshes = harness._ctx.state.renderer.meshes     # other tests' meshes out
        while meshes:
            meshes.popitem()[1].release()
        for _ in range(2):
            cached_scene(gl)
            counts.append(len(calls))
    run_fixedgl(twice)
    assert counts[0] > 0 and counts[1] == counts[0]


def test_cached_meshes_indexed(monkeypatch):
    """Evaluated meshes come indexed (evaluators.Indexed): the renderer stores each grid
    point once without np.unique, the same pixels as deduplicating them by value."""
    from fixedgl import renderer
    from tests import harness
    geos = []
    init = renderer.Geometry.__init__

    def keeping(self, *args, **kw):
        init(self, *args, **kw)
        geos.append((self, kw.get("index")))
    monkeypatch.setattr(renderer.Geometry, "__init__", keeping)

    def fresh(gl):
        meshes = harness._ctx.state.renderer.meshes     # other tests' meshes out
        while meshes:
            meshes.popitem()[1].release()
        cached_scene(gl)
    indexed = run_fixedgl(fresh)
    meshes = [(g, i) for g, i in geos if i is not None]
    assert meshes and all(len(g.gpu[0]) == len(np.unique(i[0])) for g, i in meshes)
    mesh = next(g for g, i in meshes if len(g.gpu[0]) == 81)   # the 9 x 9 grid's strips
    assert len(mesh.pos) == 8 * 18 and np.array_equal(mesh.gpu[0][mesh.remap], mesh.pos)
    monkeypatch.setattr(renderer.Geometry, "__init__", lambda self, *a, index=None, **kw: init(self, *a, **kw))
    assert np.array_equal(run_fixedgl(fresh)[0], indexed[0])       # np.unique's sharing


def feedback_scene(gl, kind="GL_3D_COLOR_TEXTURE"):
    """Evaluated meshes in GL_FEEDBACK and GL_SELECT: the values the cached path gives."""
    from tests.test_select import _feedback, _records
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    ortho(gl, 2.0)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, net(3, 2, seed=5))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glMapGrid2f(2, 0.0, 1.0, 2, 0.0, 1.0)
    gl.glColor3f(0.2, 0.7, 0.4)
    buf = gl.glFeedbackBuffer(2048, getattr(gl, kind))
    gl.glRenderMode(gl.GL_FEEDBACK)
    for _ in range(2):
        gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2)
        gl.glEvalMesh2(gl.GL_LINE, 0, 2, 0, 1)
    items = gl.glRenderMode(gl.GL_RENDER)
    _feedback(gl, items)
    del buf
    sel = gl.glSelectBuffer(64)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(3)
    gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2)
    gl.glLoadName(4)
    gl.glTranslatef(9.0, 0.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2)          # outside: no hit
    _records(gl, gl.glRenderMode(gl.GL_RENDER))
    gl.log.append(("buffer", np.array(sel, np.float64)))


def test_feedback_and_select(reference):
    compare(reference, feedback_scene)
