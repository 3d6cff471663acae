"""The compiled accelerator (fixedgl/_accel.c) gives the same bits as the pure-Python
forms (NaN as NaN, whatever its sign): its arithmetic against fastmat's for any float32 matrix and arguments, and whole
call sequences (errors, stacks, batches, display lists, wrong types) against the same
sequences with every call sent to the Python forms (fixedgl.hint(accel=False)), down to
glGetFloatv's matrices and the image."""
import types
import random
import struct

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fixedgl
from fixedgl import GL, GLU, GLUT, bench, context, fastmat as fm
from tests.test_fastmat import angles, matrices, nice

accel = pytest.importorskip("fixedgl._accel", reason="built without the accelerator (no C compiler)")


def bits(t):
    """The float32 bits, any NaN as one NaN: where two NaNs meet, which one an addition
    returns (and so its sign) is the compiler's choice, in CPython's own float ops too."""
    return canon(struct.pack(f"{len(t)}f", *t))


def canon(b):
    a = np.frombuffer(b, np.float32).copy()
    a[np.isnan(a)] = np.nan
    return a.tobytes()


def tup(m):
    return fm.from_array(m)


@settings(max_examples=300, deadline=None)
@given(matrices(), nice, nice, nice)
def test_translate_scale(m, x, y, z):
    m = tup(m)
    assert bits(accel.transform("translate", m, x, y, z)) == bits(fm.translated(m, x, y, z))
    assert bits(accel.transform("scale", m, x, y, z)) == bits(fm.scaled(m, x, y, z))


@settings(max_examples=400, deadline=None)
@given(matrices(), angles, st.sampled_from([(0.0, 0.0, 1.0), (0.0, -1.0, 0.0), (2.0, 0.0, 0.0), (0.0, 0.0, 0.0),
                                            (1e-5, 0.0, 0.0)]) | st.tuples(nice, nice, nice))
def test_rotate(m, angle, axis):
    m = tup(m)
    assert bits(accel.transform("rotate", m, *axis, angle)) == bits(fm.rotated(m, angle, *axis))


@settings(max_examples=300, deadline=None)
@given(matrices(), matrices())
def test_mul(a, b):
    a, b = tup(a), tup(b)
    assert bits(accel.mul(a, b)) == bits(fm.mul(a, b))
    assert bits(accel.mul(a, b, True)) == bits(fm.mul4(a, b))


@settings(max_examples=300, deadline=None)
@given(st.lists(nice, min_size=9, max_size=9), st.lists(nice, min_size=4, max_size=4))
def test_glu(look, persp):
    assert bits(accel.glu("look_at", *look)) == bits(fm.glu_look_at(look[0:3], look[3:6], look[6:9]))
    if not np.isfinite(persp[0]):       # math.sin refuses infinities: the C entry point calls Python
        return
    ours, ref = accel.glu("perspective", *persp), fm.glu_perspective(*persp)
    assert (ours is None) == (ref is None) and (ref is None or bits(ours) == bits(ref))


@settings(max_examples=400, deadline=None)
@given(matrices(), matrices(), st.lists(nice, min_size=8, max_size=8),
       st.sampled_from([None, (-1.0, -1.0, -1.0, 1.0, 1.0, 1.0, 1.0, 1.0), (-0.5, 0.0, -2.0, 1.0, 0.5, 1.0, 0.0, 1.0)]),
       st.floats(1e-3, 10.0))
def test_box_inside(p, m, box, nicebox, scale):
    """instancing's clip-volume test for a held draw: the C form's answer is the Python
    form's, for any matrices and boxes (NaN, infinity, huge and tiny values)."""
    from fixedgl import instancing
    if nicebox is not None:      # a perspective and a plain box: answers both ways
        p = tup(np.array(fm.glu_perspective(45.0, 1.0, 0.5, 50.0), np.float32).reshape(4, 4))
        m = fm.translated(fm.scaled(tup(m), scale, scale, scale), 0.0, 0.0, -4.0 * scale)
        box = nicebox
    else:
        p, m = tup(p), tup(m)
    box = tuple(float(v) for v in box)
    assert accel.box_inside(p, m, box) is instancing.box_inside_py(fm.mul(p, m), box)


colors = st.tuples(st.just(0), nice, nice, nice, nice) | st.sampled_from([(3, 1, 0, 0.5, 1.0), (0, 1e39, 0.0, 0.0, 1.0)])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(matrices(), matrices(), colors), min_size=1, max_size=6))
def test_instance_data(draws):
    """A held group's instance data (P x MV, colour, normal matrix and rescale factor,
    modelview per draw) from C, as instancing's numpy form gives it (colours beyond
    float32's range infinite, as native struct packs them); None (the numpy form then)
    for a projective modelview."""
    from fixedgl import instancing
    h = instancing.Held(None, types.SimpleNamespace(pos=()))
    for p, m, c in draws:
        h.ps.append(tup(p))
        h.ms.append(tup(m))
        h.cs.append(c)
    data = accel.instance_data(h.ps, h.ms, h.cs)
    affine = all(m[12:16] == (0.0, 0.0, 0.0, 1.0) for m in h.ms)
    assert (data is not None) == affine
    if data is not None:
        assert canon(data) == canon(instancing.instance_data_py(h).tobytes())


# ---- whole call sequences, accelerated and not -------------------------------------------

VALUES = [0.0, -0.0, 1.0, -1.0, 0.5, 2, -3, 30.0, 90.0, 1e-3, 1e30, 1e39, float("inf"), float("nan"),
          np.float32(0.25), True, 2 ** 30]
BAD = ["1", None, [1.0]]
MODES = [GL.GL_MODELVIEW, GL.GL_PROJECTION, GL.GL_TEXTURE]


def _value(r):
    return r.choice(BAD) if r.random() < 0.02 else r.choice(VALUES) if r.random() < 0.3 else r.uniform(-5, 5)


def _matrix(r):
    vals = [_value(r) if r.random() < 0.2 else r.uniform(-2, 2) for _ in range(16)]
    return vals if r.random() < 0.5 else tuple(vals)


_QUAD = GLU.gluNewQuadric()      # the sequences' quadric (its normals change in them)


def _step(r):
    """One call (name, function, args)."""
    k = r.randrange(23)
    if k == 20:         # held mesh draws (_accel.c's hold), the colour they take
        return r.choice([("glutSolidCube", GLUT.glutSolidCube, [r.choice([1.0, 0.5, 1, _value(r)])]),
                         ("glutSolidTeapot", GLUT.glutSolidTeapot, [0.5]),
                         ("glutSolidSphere", GLUT.glutSolidSphere, [r.choice([0.5, 1]), 8, r.choice([6, 6.0, np.float32(6)])]),
                         ("glutWireTorus", GLUT.glutWireTorus, [0.2, 0.6, 6, r.choice([8, 9])]),
                         ("gluCylinder", GLU.gluCylinder, [_QUAD, 0.3, r.choice([0.3, 0.1]), 0.5, 8, 2]),
                         ("gluSphere", GLU.gluSphere, [_QUAD, r.choice([0.4, 1]), 8, 6]),
                         ("gluDisk", GLU.gluDisk, [_QUAD, 0.1, 0.5, 8, r.choice([1, 2.0])]),
                         ("gluQuadricNormals", GLU.gluQuadricNormals,
                          [_QUAD, r.choice([GLU.GLU_NONE, GLU.GLU_FLAT, GLU.GLU_SMOOTH])]),
                         ("gluQuadricTexture", GLU.gluQuadricTexture, [_QUAD, r.random() < 0.3]),
                         ("glNormal3f", GL.glNormal3f, [0.0, r.choice([1.0, 0.6]), 0.0]),
                         ("glTexCoord2f", GL.glTexCoord2f, [r.choice([0.0, 0.5]), 0.25])])
    if k == 21:
        return "glColor3f", GL.glColor3f, [r.choice([0.5, 1, _value(r)]), r.random(), r.random()]
    if k == 22:
        return "glColor4f", GL.glColor4f, [r.random(), 0.5, r.random(), 1.0]
    if k == 18:
        light = r.choice([GL.GL_LIGHT0, GL.GL_LIGHT1, GL.GL_LIGHT0 + 8])
        pname = GL.GL_POSITION if r.random() < 0.9 else GL.GL_DIFFUSE
        v = r.choice([[1.0, 2.0, 3.0, 1.0], (0, 0, 1, 0), [_value(r) for _ in range(4)], [1.0, 2.0, 3.0]])
        return "glLightfv", GL.glLightfv, [light, pname, v]
    if k == 19:
        face = r.choice([GL.GL_FRONT, GL.GL_BACK, GL.GL_FRONT_AND_BACK, GL.GL_LIGHT0])
        pname = GL.GL_SHININESS if r.random() < 0.9 else GL.GL_AMBIENT
        return "glMaterialf", GL.glMaterialf, [face, pname, r.choice([40.0, 0, 20, 128.0, 200.0, _value(r)])]
    if k < 3:
        name = r.choice(["glTranslatef", "glTranslated", "glScalef", "glScaled"])
        return name, getattr(GL, name), [_value(r) for _ in range(3)]
    if k < 6:
        name = r.choice(["glRotatef", "glRotated"])
        axis = r.choice([[0.0, 0.0, 1.0], [0, -1, 0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]]) if r.random() < 0.5 \
            else [_value(r) for _ in range(3)]
        return name, getattr(GL, name), [r.choice([30.0, 45, -90.0, r.uniform(-400, 400), _value(r)])] + axis
    if k < 8:
        return r.choice([("glPushMatrix", GL.glPushMatrix, []), ("glPopMatrix", GL.glPopMatrix, [])])
    if k == 8:
        return "glLoadIdentity", GL.glLoadIdentity, []
    if k == 9:
        name = r.choice(["glLoadMatrixf", "glMultMatrixf"])
        return name, getattr(GL, name), [_matrix(r)]
    if k == 10:
        return "glMatrixMode", GL.glMatrixMode, [r.choice(MODES)]
    if k == 11:
        eye = [r.uniform(-10, 10) for _ in range(3)]
        args = eye + [r.choice([0.0, 1, _value(r)]) for _ in range(3)] + r.choice([[0.0, 1.0, 0.0], eye])
        return "gluLookAt", GLU.gluLookAt, args
    if k == 12:
        return "gluPerspective", GLU.gluPerspective, [r.choice([45.0, 60, 0.0, _value(r)]), r.choice([1.0, 1.5, 0]),
                                                      r.choice([0.5, 1, 0.0]), r.choice([100.0, 0.5, _value(r)])]
    if k in (13, 14):
        return "glBegin", GL.glBegin, [r.choice([GL.GL_TRIANGLES, GL.GL_QUADS, GL.GL_POINTS])]
    if k == 15:
        return "glEnd", GL.glEnd, []
    if k == 16:
        name = r.choice(["glVertex2f", "glVertex3f", "glVertex3d", "glVertex4f"])
        n = int(name[8])
        return name, getattr(GL, name), [r.uniform(-1, 1) if r.random() < 0.95 else _value(r) for _ in range(n)]
    return r.choice([("glEnable", GL.glEnable, [GL.GL_LIGHTING]), ("glDisable", GL.glDisable, [GL.GL_LIGHTING]),
                     ("glNewList", GL.glNewList, [1, GL.GL_COMPILE]), ("glEndList", GL.glEndList, []),
                     ("glCallList", GL.glCallList, [1])])


def _matrices():
    """What each step of a sequence leaves: the matrices, stack depths, light positions
    and current normal and texcoords (queries that draw nothing held: see _materials)."""
    return [canon(GL.glGetFloatv(q).tobytes()) for q in (GL.GL_MODELVIEW_MATRIX, GL.GL_PROJECTION_MATRIX,
                                                    GL.GL_TEXTURE_MATRIX, GL.GL_CURRENT_NORMAL,
                                                    GL.GL_CURRENT_TEXTURE_COORDS)] + \
        [int(GL.glGetIntegerv(q)) for q in (GL.GL_MODELVIEW_STACK_DEPTH, GL.GL_PROJECTION_STACK_DEPTH)] + \
        [canon(GL.glGetLightfv(GL.GL_LIGHT0 + i, GL.GL_POSITION).tobytes()) for i in range(2)]


def _materials():
    """The shininess set: read at a sequence's end (glGetMaterialfv draws what is held,
    as Mesa's FLUSH_VERTICES, so read at each step it would keep every group to one draw)."""
    return [GL.glGetMaterialfv(f, GL.GL_SHININESS).tobytes() for f in (GL.GL_FRONT, GL.GL_BACK)]


def outcome(fn, *args):
    """A call's outcome: None, or its exception's type and GL error."""
    try:
        fn(*args)
    except Exception as e:      # noqa: BLE001 (compared between two runs)
        return type(e).__name__, getattr(e, "err", None)


def finish(size):
    """Close what a call sequence left open (a block, a list, an error), draw, and read
    the size x size image."""
    fixedgl.ERROR_CHECKING = False
    if GL._s.rec.mode is not None:
        GL.glEnd()
    GL.glEndList()
    GL.glGetError()
    GL.glFinish()
    return GL.glReadPixels(0, 0, size, size, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)


def _run(seed, n, on):
    """What a random sequence of n calls gives: each call's outcome (None, an exception's
    type, the GL error), the matrices after it, and the image."""
    old = fixedgl.hint(accel=on)
    checking, fixedgl.ERROR_CHECKING = fixedgl.ERROR_CHECKING, seed % 2 == 0
    ctx = context.create_headless(48, 48)
    GLU.gluQuadricNormals(_QUAD, GLU.GLU_SMOOTH)
    GLU.gluQuadricTexture(_QUAD, False)
    try:
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_LIGHT0)
        r = random.Random(seed)
        out = []
        for _ in range(n):
            name, fn, args = _step(r)
            what = outcome(fn, *args)
            inside = GL._s.rec.mode is not None
            out.append((name, what, GL.glGetError()))
            if not inside:
                out.append(_matrices())
        out.append(_materials() if GL._s.rec.mode is None else "inside glBegin")
        return out, finish(48)
    finally:
        ctx.release()
        fixedgl.ERROR_CHECKING = checking
        fixedgl.hint(**old)


needs_accel = pytest.mark.skipif(GL._accel is None, reason="FIXEDGL_ACCEL=0: the Python forms only")


@needs_accel
@pytest.mark.parametrize("seed", range(12))
def test_sequences_match_python(seed):
    fast, fast_image = _run(seed, 300, True)
    slow, slow_image = _run(seed, 300, False)
    assert len(fast) == len(slow)
    for i, (a, b) in enumerate(zip(fast, slow)):
        assert a == b, (i, a, b)
    assert fast_image == slow_image


@needs_accel
@pytest.mark.parametrize("scene", ["humanoids", "animated", "smallbatches", "lights8"])
def test_image_matches_python(scene):
    """bench.py's scenes (push, translate, rotate, scale, GLU's camera, light positions,
    materials, small batches under their own matrices), accelerated and not."""
    gl = bench._namespace(GL, GLU, GLUT)
    images = []
    for on in (True, False):
        old = fixedgl.hint(accel=on)
        ctx = context.create_headless(96, 96)
        try:
            bench.SCENES[scene][0](gl, 3)
            images.append((GL.glReadPixels(0, 0, 96, 96, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), _matrices()))
        finally:
            ctx.release()
            fixedgl.hint(**old)
    assert images[0] == images[1]
    assert len(set(images[0][0])) > 3       # something was drawn


@needs_accel
def test_fast_paths_are_taken():
    """The comparisons above would pass if every call fell back: plain calls must not."""
    ctx = context.create_headless(16, 16)
    try:
        assert accel.bound() is GL._s
        before = accel.hits()
        GL.glPushMatrix()
        GL.glTranslatef(1.0, 2, 3.0)
        GL.glRotated(30, 0.0, 1.0, 0.0)
        GL.glScalef(2.0, 2.0, 2.0)
        GL.glMultMatrixf([1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
        GL.glLoadMatrixf((1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1))
        GLU.gluLookAt(0.0, 1.0, 5.0, 0, 0, 0, 0, 1, 0)
        GLU.gluPerspective(45.0, 1.0, 1.0, 10.0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 0.0)
        GL.glPopMatrix()
        GL.glLoadIdentity()
        assert accel.hits() - before == 12
        GL.glTranslatef(np.float32(1.0), 0.0, 0.0)      # numpy: the Python form
        GL.glNewList(1, GL.GL_COMPILE)
        assert accel.bound() is None                    # compiling: every call records
        GL.glTranslatef(1.0, 0.0, 0.0)
        GL.glEndList()
        assert accel.bound() is GL._s and accel.hits() - before == 12
        fixedgl.hint(accel=False)
        assert accel.bound() is None
    finally:
        fixedgl.hint(accel=True)
        ctx.release()


def _both_ways(body):
    """body(on) with the accelerator on and then off, each in a new 16 x 16 context:
    the two results."""
    out = []
    for on in (True, False):
        old = fixedgl.hint(accel=on)
        ctx = context.create_headless(16, 16)
        try:
            out.append(body(on))
        finally:
            ctx.release()
            fixedgl.hint(**old)
    return out


@needs_accel
def test_held_draws_join_in_c():
    """A GLUT solid repeated under new matrices and colours joins the held group in C
    (GLUT._hold is _accel.hold); what it holds is what the Python form holds."""
    def body(on):
        for k in range(5):
            GL.glTranslatef(0.1, 0.0, 0.0)
            GL.glColor3f(0.1 * k, 0.5, 0.5)
            taken = accel.hold(("glutSolidCube", 1.0)) if k and on else None
            if not taken:
                GLUT.glutSolidCube(1.0)
            assert taken is None or taken is True
        h = GL._s.held
        assert len(h.ms) == 5
        group = list(h.ps), list(h.ms), list(h.cs)      # drawing empties them
        GL.glEnable(GL.GL_LIGHTING)      # a change: drawn
        assert GL._s.held is None and not accel.hold(("glutSolidCube", 1.0))
        return group
    fast, python = _both_ways(body)
    assert fast == python
    assert GLUT._hold is accel.hold


@needs_accel
def test_solids_join_in_c():
    """glutSolidCube, glutSolidSphere, glutWireTorus, gluCylinder and gluSphere repeated
    under new matrices and colours join the held group in their compiled entry points
    (the quadrics: inside the clip volume); what the group holds is what the Python
    forms hold, and other parameters start a group of their own."""
    def body(on):
        groups = []
        q = GLU.gluNewQuadric()
        for solid, args in ((GLUT.glutSolidCube, (1,)), (GLUT.glutSolidSphere, (0.5, 8, 6)),
                            (GLUT.glutWireTorus, (0.2, 0.6, 6, 8)), (GLU.gluCylinder, (q, 0.2, 0.2, 0.5, 8, 2)),
                            (GLU.gluSphere, (q, 0.3, 8, 6))):
            GL.glLoadIdentity()         # the quadrics inside the clip volume
            for k in range(4):
                GL.glTranslatef(0.1, 0.0, 0.0)
                GL.glColor3f(0.1 * k, 0.5, 0.5)
                hits = accel.hits()
                solid(*args)
                assert accel.hits() - hits == (1 if on and k else 0), (solid, k)
            h = GL._s.held
            groups.append((h.key, list(h.ps), list(h.ms), list(h.cs)))
            solid(*args[:-1], args[-1] + 1)         # another mesh: a new group
            assert GL._s.held is not h and len(GL._s.held.ms) == 1
        return groups
    fast, python = _both_ways(body)
    assert fast == python


@needs_accel
def test_held_quadric_leaves_libglu_normal():
    """A quadric drawn after a glNormal3f and glTexCoord2f leaves libGLU's last normal
    and texcoord current, the compiled entry point as the Python form; repeated, with
    texture or without, it joins the held group (the texcoord it leaves current already)."""
    def body(on):
        q = GLU.gluNewQuadric()
        out = []
        for texture in (False, True):
            GLU.gluQuadricTexture(q, texture)
            for k in range(6):
                if k == 2:
                    GL.glNormal3f(0.3, 0.4, 0.5)
                if k == 4:
                    GL.glTexCoord2f(0.7, 0.2)
                hits = accel.hits()
                GLU.gluCylinder(q, 0.2, 0.2, 0.5, 8, 2)
                out.append((accel.hits() - hits, GL.glGetFloatv(GL.GL_CURRENT_NORMAL).tobytes(),
                            GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS).tobytes(), len(GL._s.held.ms)))
        return out
    fast, python = _both_ways(body)
    assert [o[1:] for o in fast] == [o[1:] for o in python]
    assert [o[0] for o in fast] == [0, 1, 0, 1, 0, 1] * 2
    assert fast[2][1] != np.float32([0.3, 0.4, 0.5]).tobytes()
    assert fast[10][2] != np.float32([0.7, 0.2, 0.0, 1.0]).tobytes()
    # without texture the glTexCoord2f made another key (the mesh takes the current
    # texcoord); with it the group goes on, the Python form setting libGLU's again
    assert [o[3] for o in fast] == [1, 2, 3, 4, 1, 2] + [1, 2, 3, 4, 5, 6]


@needs_accel
def test_entry_points_are_compiled():
    for name in accel.names():
        fn = getattr(GLUT if name.startswith("glut") else GLU if name.startswith("glu") else GL, name)
        assert type(fn).__name__ == "builtin_function_or_method", name
    assert GL.glRotate is GL.glRotated       # the aliases too


def test_fallback_is_python():
    """FIXEDGL_ACCEL=0 keeps the Python forms (scripts/test.sh runs the suite both ways)."""
    if fixedgl.options.current["accel"]:
        pytest.skip("accelerated run")
    assert GL._accel is None and type(GL.glRotatef).__name__ == "function"


_VERTEX_VALUES = [0.0, -0.0, 1.0, 0.1, 1 / 3, -2.5e-3, 3.4028234e38, 3.40282356e38, 3.5e38, -1e300,
                  float("inf"), float("-inf"), float("nan"), 1e-46, 1.4e-45, 5e-324, 7, -3, 0, 2 ** 24 + 1,
                  2 ** 60 + 1, -(10 ** 308), 10 ** 400, True, np.float32(0.1), np.float64(0.2), None, "1"]


def _vertices(calls, on):
    """The recorder's vertex bytes, texcoord entries and first problem after the calls."""
    old = fixedgl.hint(accel=on)
    ctx = context.create_headless(8, 8)
    try:
        GL.glBegin(GL.GL_POINTS)
        for name, args in calls:
            getattr(GL, name)(*args)
        rec = GL._s.rec
        out = bytes(rec.V), [(type(x), repr(x)) for x in rec.T], repr(rec.problem)
        rec.discard()
        rec.problem = None
        GL.glEnd()
        return out
    finally:
        ctx.release()
        fixedgl.hint(**old)


@needs_accel
@pytest.mark.parametrize("seed", range(4))
def test_vertex_packs_as_python(seed):
    """glVertex's compiled form packs float32 bit for bit as GL.py's struct pack (a
    double's rounding, ints, infinities, NaN, float32's range) and gives every other
    value to the Python form (bad_vertex: the same bytes and problem); glTexCoord2f/2d's
    add the same entries (the same objects) as their Python form."""
    r = random.Random(seed)
    calls = []
    for _ in range(400):
        name = r.choice(["glVertex2f", "glVertex3f", "glVertex3d", "glVertex4f", "glVertex2i", "glVertex4s",
                         "glTexCoord2f", "glTexCoord2d"])
        n = 2 if name.startswith("glTexCoord") else int(name[8])
        calls.append((name, [r.choice(_VERTEX_VALUES) if r.random() < 0.3 else r.uniform(-1e3, 1e3)
                             for _ in range(n)]))
    fast, slow = _vertices(calls, True), _vertices(calls, False)
    assert len(fast[0]) == 16 * sum(name.startswith("glVertex") for name, _ in calls)
    assert len(fast[1]) == 5 * (1 + sum(name.startswith("glTexCoord") for name, _ in calls))
    assert fast == slow


@needs_accel
def test_vertex_fast_path():
    """Exact floats and ints within float32's range take the fast path; anything else the fallback."""
    calls = []
    ctx = context.create_headless(8, 8)
    try:
        fast = accel.entry("glVertex3f", lambda *a: calls.append(a))
        rec = GL._s.rec
        fast(1.0, 2, -3.5)
        fast(2 ** 60, 1e38, float("nan"))
        assert not calls and len(rec.V) == 32
        assert np.frombuffer(rec.V, np.float32)[:3].tolist() == [1.0, 2.0, -3.5]
        odd = [(np.float32(1), 2.0, 3.0), (True, 0.0, 0.0), (1e39, 0.0, 0.0), (10 ** 400, 0, 0), (None, 0.0, 0.0)]
        for args in odd:
            fast(*args)
        assert calls == odd and len(rec.V) == 32
        rec.discard()
    finally:
        ctx.release()
