"""Evaluators against Mesa: Bezier surfaces lit with GL_AUTO_NORMAL (the Red Book's
bezmesh), curves by glEvalCoord1f and glEvalMesh1, colour and normal maps, rational
(vertex-4) maps, every glEvalMesh2 mode, glEvalPoint, glGetMap values and errors."""
import numpy as np
import pytest

from tests.harness import compare


def checker_texture(gl):
    """An 8 x 8 RGB checker of 2 x 2 texels (255 and 60), nearest filtering, bound now."""
    texels = bytes(255 if (i // 2 + j // 2) % 2 else 60 for i in range(8) for j in range(8) for _ in range(3))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, texels)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)


# The Red Book's bezmesh.c / bezsurf.c control net
BEZMESH = [[[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
           [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
           [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
           [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]]
# The Red Book's bezcurve.c
BEZCURVE = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]


def net(uorder, vorder, w=None, seed=0):
    """A wavy control net over [-1.5, 1.5]^2; with w, rational (x w, y w, z w, w)."""
    rng = np.random.default_rng(seed)
    pts = []
    for i in range(uorder):
        row = []
        for j in range(vorder):
            x = -1.5 + 3.0 * i / (uorder - 1) if uorder > 1 else 0.0
            y = -1.5 + 3.0 * j / (vorder - 1) if vorder > 1 else 0.0
            z = float(rng.uniform(-1.5, 1.5))
            if w is None:
                row.append([x, y, z])
            else:
                ww = float(rng.uniform(0.6, 1.6))
                row.append([x * ww, y * ww, z * ww, ww])
        pts.append(row)
    return pts


def ortho(gl, s=4.0):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-s, s, -s, s, -s, s)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def lights(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50.0)


# ---- surfaces ------------------------------------------------------------------------

def bezmesh_scene(gl, mode="GL_FILL", n=20, two_sided=False):
    """The Red Book's bezmesh.c: a lit bicubic patch, GL_AUTO_NORMAL, a 20 x 20 grid."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    ortho(gl)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, BEZMESH)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(n, 0.0, 1.0, n, 0.0, 1.0)
    lights(gl)
    if two_sided:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glPushMatrix()
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glEvalMesh2(getattr(gl, mode), 0, n, 0, n)
    gl.glPopMatrix()
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)
    gl.glIsEnabled(gl.GL_AUTO_NORMAL)
    gl.glIsEnabled(gl.GL_MAP2_VERTEX_3)


@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE", "GL_POINT"])
def test_bezmesh(reference, mode):
    compare(reference, bezmesh_scene, mode=mode)


def test_bezmesh_two_sided_fine_grid(reference):
    compare(reference, bezmesh_scene, n=33, two_sided=True)


def surface_scene(gl, uorder, vorder, rational=False, auto=True, normal_map=False, color_map=False,
                  shade="GL_SMOOTH", polygon="GL_FILL", grid=(12, 0.0, 1.0, 10, 0.0, 1.0),
                  mesh=(0, 12, 0, 10), domain=(0.0, 1.0, 0.0, 1.0), seed=1, double=False):
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(getattr(gl, shade))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon))
    ortho(gl, 2.5)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    u1, u2, v1, v2 = domain
    target = gl.GL_MAP2_VERTEX_4 if rational else gl.GL_MAP2_VERTEX_3
    pts = net(uorder, vorder, w=rational or None, seed=seed)
    (gl.glMap2d if double else gl.glMap2f)(target, u1, u2, v1, v2, pts)
    gl.glEnable(target)
    if auto:
        gl.glEnable(gl.GL_AUTO_NORMAL)
    if normal_map:
        normals = [[[0.3 * i - 0.4, 0.2 * j - 0.3, 1.0] for j in range(3)] for i in range(3)]
        gl.glMap2f(gl.GL_MAP2_NORMAL, u1, u2, v1, v2, normals)
        gl.glEnable(gl.GL_MAP2_NORMAL)
    if color_map:
        cols = [[[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]], [[0.0, 0.0, 1.0, 1.0], [1.0, 1.0, 0.2, 1.0]]]
        gl.glMap2f(gl.GL_MAP2_COLOR_4, u1, u2, v1, v2, cols)
        gl.glEnable(gl.GL_MAP2_COLOR_4)
    if auto or normal_map:
        lights(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        if color_map:
            gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.9, 0.8, 0.3)
    gl.glMapGrid2f(*grid)
    gl.glEvalMesh2(gl.GL_FILL, *mesh)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)


# (uorder, vorder) pairs that take each branch of Mesa's de Casteljau code
ORDERS = [(4, 4), (2, 2), (2, 4), (4, 2), (3, 5), (6, 3), (5, 5), (1, 3), (3, 1)]


STALE = ("Mesa's _math_de_casteljau_surf reads row uorder - 1 of its scratch net, which it never "
         "computed, when uorder > vorder >= 3 (and past the net for an order of 1): the result "
         "depends on stale memory")


def _stale(uorder, vorder):
    return 1 in (uorder, vorder) or uorder > vorder >= 3


@pytest.mark.parametrize("uorder,vorder", ORDERS)
def test_auto_normal_orders(reference, uorder, vorder):
    if _stale(uorder, vorder):
        pytest.xfail(STALE)
    compare(reference, surface_scene, uorder=uorder, vorder=vorder)


@pytest.mark.parametrize("uorder,vorder", ORDERS)
def test_horner_orders(reference, uorder, vorder):
    """Without GL_AUTO_NORMAL points come from Horner's scheme; the colour map shows them."""
    compare(reference, surface_scene, uorder=uorder, vorder=vorder, auto=False, color_map=True)


@pytest.mark.parametrize("uorder,vorder", [(4, 4), (3, 5), (2, 3), (3, 2)])
def test_rational_auto_normal(reference, uorder, vorder):
    compare(reference, surface_scene, uorder=uorder, vorder=vorder, rational=True)


def test_normal_map(reference):
    compare(reference, surface_scene, uorder=4, vorder=4, auto=False, normal_map=True)


def test_auto_normal_wins_over_normal_map(reference):
    compare(reference, surface_scene, uorder=3, vorder=4, auto=True, normal_map=True)


def test_color_map_lit_flat(reference):
    compare(reference, surface_scene, uorder=4, vorder=4, color_map=True, shade="GL_FLAT")


@pytest.mark.parametrize("polygon", ["GL_LINE", "GL_POINT"])
def test_polygon_mode_on_mesh(reference, polygon):
    compare(reference, surface_scene, uorder=4, vorder=4, color_map=True, polygon=polygon)


def test_domain_and_partial_grid(reference):
    """A map over [2, 5] x [-1, 1], a grid beyond it, a mesh over part of the grid."""
    compare(reference, surface_scene, uorder=4, vorder=4, color_map=True, domain=(2.0, 5.0, -1.0, 1.0),
            grid=(7, 1.7, 5.3, 9, -1.1, 0.9), mesh=(1, 6, 2, 8))


def test_map2d(reference):
    compare(reference, surface_scene, uorder=3, vorder=4, double=True)


# ---- curves ---------------------------------------------------------------------------

def bezcurve_scene(gl, how="coord", n=30):
    """The Red Book's bezcurve.c: a cubic drawn with glEvalCoord1f, glEvalMesh1 or
    glEvalPoint1, and its control points."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glShadeModel(gl.GL_FLAT)
    ortho(gl, 5.0)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, BEZCURVE)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glColor3f(1.0, 1.0, 1.0)
    if how == "coord":
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(n + 1):
            gl.glEvalCoord1f(i / n)
        gl.glEnd()
    elif how == "mesh":
        gl.glMapGrid1f(n, 0.0, 1.0)
        gl.glEvalMesh1(gl.GL_LINE, 0, n)
    elif how == "points":
        gl.glMapGrid1f(n, 0.0, 1.0)
        gl.glPointSize(3.0)
        gl.glEvalMesh1(gl.GL_POINT, 0, n)
    else:
        gl.glMapGrid1d(n, 0.0, 1.0)
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(n + 1):
            gl.glEvalPoint1(i)
        gl.glEnd()
    gl.glPointSize(5.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    for p in BEZCURVE:
        gl.glVertex3fv(p)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)


@pytest.mark.parametrize("how", ["coord", "mesh", "points", "evalpoint"])
def test_bezcurve(reference, how):
    compare(reference, bezcurve_scene, how=how)


def curve_attrs_scene(gl, inside=True):
    """A 1D vertex-4 map with colour, normal and texture maps: the curve's colour
    varies, and the current colour, normal and texture coordinates stay as they were.

    Mesa keeps them only when the attribute is already in its vbo's vertex format at
    that size (set between the same glBegin and glEnd): an attribute that an
    evaluation brings into the format gets a slot that vbo_exec_wrap_upgrade_vertex
    leaves uninitialized, and glEvalCoord's save and restore of the current vertex
    then keeps that stale memory as the current value (inside=False shows it)."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    ortho(gl, 2.0)
    gl.glLineWidth(3.0)
    gl.glPointSize(6.0)
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, -1.0, 3.0,
               [[-1.5, -1.0, 0.0, 1.0], [-1.0, 3.0, 0.0, 2.0], [1.0, -2.0, 0.0, 1.0], [3.0, 1.5, 0.0, 2.0]])
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, -1.0, 3.0, [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]])
    gl.glMap1f(gl.GL_MAP1_COLOR_4, -1.0, 3.0, [[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]])
    gl.glMap1f(gl.GL_MAP1_NORMAL, -1.0, 3.0, [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_2, -1.0, 3.0, [[0.0, 0.0], [1.0, 1.0]])
    for cap in (gl.GL_MAP1_VERTEX_4, gl.GL_MAP1_VERTEX_3, gl.GL_MAP1_COLOR_4, gl.GL_MAP1_NORMAL,
                gl.GL_MAP1_TEXTURE_COORD_2):
        gl.glEnable(cap)
    gl.glMapGrid1f(40, -1.0, 3.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    if inside:
        gl.glColor4f(0.2, 0.3, 0.4, 1.0)
        gl.glNormal3f(0.0, 1.0, 0.0)
        gl.glTexCoord2f(0.25, 0.75)
    for i in range(41):
        gl.glEvalPoint1(i)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalCoord1f(0.5)
    gl.glVertex2f(1.5, -1.5)        # the current colour again
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glEvalMesh1(gl.GL_POINT, 0, 40)


def test_curve_attributes_not_current(reference):
    compare(reference, curve_attrs_scene)


@pytest.mark.xfail(reason="Mesa keeps stale vbo memory as the current colour / normal / texcoord "
                          "when an evaluation brings the attribute into its vertex format; fixedgl "
                          "keeps the current values, as the GL spec says", strict=True)
def test_curve_attributes_new_to_vertex_format(reference):
    compare(reference, curve_attrs_scene, inside=False)


def default_grid_scene(gl):
    """Mesa never sets the default grid's step: glEvalMesh without glMapGrid stays at u1,
    while glEvalPoint computes (u2 - u1) / n afresh."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    ortho(gl, 5.0)
    gl.glPointSize(4.0)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, BEZCURVE)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEvalMesh1(gl.GL_POINT, 0, 5)
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalPoint1(1)
    gl.glEnd()
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, BEZMESH)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalPoint2(1, 0)
    gl.glEvalPoint2(0, 1)
    gl.glEvalCoord2f(0.5, 0.5)
    gl.glEvalCoord2fv((0.25, 0.75))
    gl.glEnd()
    gl.glEvalMesh2(gl.GL_POINT, 0, 3, 0, 3)


def test_default_grid_and_eval_point(reference):
    compare(reference, default_grid_scene)


def no_vertex_map_scene(gl):
    """Nothing is drawn without a vertex map, even with other maps on."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0, 1, 0, 1, [[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [1, 1, 1, 1]]])
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    gl.glMapGrid2f(4, -1, 1, 4, -1, 1)
    gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 4)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 1.0, 1.0, 1.0)      # in the vertex format before the evaluation (see below)
    gl.glEvalCoord2f(0.5, 0.5)
    gl.glVertex2f(-0.5, -0.5)
    gl.glVertex2f(0.5, -0.5)
    gl.glVertex2f(0.0, 0.5)
    gl.glEnd()
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, BEZMESH)
    gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 4)       # not enabled: nothing


def test_no_vertex_map(reference):
    compare(reference, no_vertex_map_scene)


# ---- queries and errors -------------------------------------------------------------------

def get_map_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    out = []
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.5, 2.25, BEZCURVE)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, -1.5, 2.5, 3.0, 7.0,
               [[[0.4, 1.6], [2.5, -3.5]], [[1.5, 0.5], [-0.5, 7.49]], [[3.3, 4.4], [5.5, 6.6]]])
    targets = [gl.GL_MAP1_VERTEX_3, gl.GL_MAP2_TEXTURE_COORD_2, gl.GL_MAP1_COLOR_4, gl.GL_MAP2_NORMAL,
               gl.GL_MAP1_INDEX, gl.GL_MAP2_VERTEX_4, gl.GL_MAP1_TEXTURE_COORD_3]
    for t in targets:
        for q in (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN):
            for fn, dtype in ((gl.glGetMapfv, np.float32), (gl.glGetMapdv, np.float64), (gl.glGetMapiv, np.int32)):
                v = np.zeros(64, dtype)
                fn(t, q, v)
                out.append(v.astype(np.float64))
    for t, q in ((0x0D00, gl.GL_COEFF), (gl.GL_MAP1_VERTEX_3, gl.GL_VERTEX_ARRAY if hasattr(gl, "GL_VERTEX_ARRAY") else 0x8074)):
        v = np.zeros(4, np.float32)
        gl.glGetMapfv(t, q, v)
        out.append(v.astype(np.float64))
        gl.glGetError()
    gl.log.append(("maps", np.concatenate(out)))
    gl.glGetIntegerv(gl.GL_MAX_EVAL_ORDER)
    gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN)
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)
    gl.glMapGrid2d(3, 0.25, 1.75, 5, -2.5, 2.5)
    gl.glMapGrid1f(7, 1.5, -2.5)
    gl.glGetIntegerv(gl.GL_MAP2_GRID_DOMAIN)
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)
    gl.glGetDoublev(gl.GL_MAP1_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)
    for name in ("GL_MAP1_VERTEX_3", "GL_MAP2_COLOR_4", "GL_AUTO_NORMAL", "GL_MAP1_INDEX"):
        gl.glEnable(getattr(gl, name))
        gl.glGetBooleanv(getattr(gl, name))
        gl.glIsEnabled(getattr(gl, name))
        gl.glDisable(getattr(gl, name))
        gl.glIsEnabled(getattr(gl, name))


def test_get_map(reference):
    compare(reference, get_map_scene)


def error_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    pts1 = BEZCURVE
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 1.0, 1.0, pts1)                 # u1 == u2
    gl.glGetError()
    gl.glMap1f(0x0D00, 0.0, 1.0, pts1)                               # bad target
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, pts1)                  # a 2D target
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, pts1)                  # stride 3 < 4
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [[0.0, 0.0, 0.0]] * 31)   # order > 30
    gl.glGetError()
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 2.0, 2.0, BEZMESH)     # v1 == v2
    gl.glGetError()
    gl.glMap2f(gl.GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, BEZMESH)     # vstride 3 < 4
    gl.glGetError()
    gl.glMap2f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, 0.0, 1.0, BEZMESH)     # a 1D target
    gl.glGetError()
    gl.glMapGrid1f(0, 0.0, 1.0)
    gl.glGetError()
    gl.glMapGrid2f(2, 0.0, 1.0, 0, 0.0, 1.0)
    gl.glGetError()
    gl.glMapGrid2f(2, 0.0, 0.0, 2, 1.0, 1.0)                         # empty ranges are fine
    gl.glGetError()
    gl.glEvalMesh1(gl.GL_FILL, 0, 1)
    gl.glGetError()
    gl.glEvalMesh2(gl.GL_LINE_STRIP, 0, 1, 0, 1)
    gl.glGetError()
    gl.glEvalMesh2(gl.GL_FILL, 3, 1, 3, 1)                           # reversed: nothing, no error
    gl.glGetError()
    # maps, grids, meshes and queries are not allowed between glBegin and glEnd
    gl.glBegin(gl.GL_POINTS)
    gl.glMapGrid1f(2, 0.0, 1.0)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalMesh1(gl.GL_POINT, 0, 1)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, pts1)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalCoord1f(0.5)
    gl.glEvalPoint2(1, 1)
    gl.glEnd()
    gl.glGetError()
    # a failed glMap keeps the map it had
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 5.0, 5.0, pts1)
    gl.glGetError()
    v = np.zeros(8, np.float32)
    gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, gl.GL_COEFF, v)
    gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, gl.GL_DOMAIN, v[6:])
    gl.log.append(("coeff", v.astype(np.float64)))


def test_errors(reference):
    compare(reference, error_scene)


def texture_map_scene(gl, normal_map=False):
    """A GL_MAP2_TEXTURE_COORD_2 map over a lit surface (the texture coordinates go
    through the batch's texture coordinate stream)."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ortho(gl)
    checker_texture(gl)
    gl.glEnable(gl.GL_TEXTURE_2D)
    lights(gl)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, BEZMESH)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    if normal_map:
        gl.glMap2f(gl.GL_MAP2_NORMAL, 0, 1, 0, 1, [[[-0.6, 0.0, 1.0], [-0.6, 0.3, 1.0]], [[0.7, 0.0, 1.0], [0.5, 0.5, 1.0]]])
        gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)


@pytest.mark.parametrize("normal_map", [False, True])
def test_texture_coordinate_map(reference, normal_map):
    compare(reference, texture_map_scene, normal_map=normal_map)


def eval_bit_scene(gl):
    """glPushAttrib(GL_EVAL_BIT) saves the enables and grids, not the maps: a map set
    before glPopAttrib stays (as after libGLU's NURBS)."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, BEZMESH)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, BEZCURVE)
    gl.glMapGrid2f(5, 0.0, 1.0, 6, 0.0, 1.0)
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, -1, 2, 0, 3, net(3, 2, seed=4))
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 2, BEZCURVE[:2])
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(9, 0.5, 1.0, 3, 0.0, 0.5)
    gl.glPopAttrib()
    out = []
    for query in (gl.GL_ORDER, gl.GL_DOMAIN, gl.GL_COEFF):
        for target in (gl.GL_MAP2_VERTEX_3, gl.GL_MAP1_VERTEX_3):
            v = np.zeros(64, np.float32)
            gl.glGetMapfv(target, query, v)
            out.append(v.astype(np.float64))
    gl.log.append(("maps", np.concatenate(out)))
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN)
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)
    gl.glIsEnabled(gl.GL_MAP2_VERTEX_3)
    gl.glIsEnabled(gl.GL_AUTO_NORMAL)


def test_eval_bit_keeps_maps(reference):
    compare(reference, eval_bit_scene)
