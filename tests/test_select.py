"""Selection and feedback against Mesa, value for value: hit records (name stacks and
depths as Mesa scales them) for picking with gluPickMatrix over immediate-mode
primitives and GLUT shapes, partly clipped primitives, the name stack and its errors,
feedback buffers of every type, glPassThrough, overflow."""
import numpy as np
import pytest

from tests.harness import compare, perspective_view


def _records(gl, hits):
    """PyOpenGL's hit records as plain numbers, into the log."""
    if isinstance(hits, int) or hits is None:
        gl.log.append(("hits", np.array([-2.0 if hits is None else hits])))
        return
    flat = []
    for h in hits:
        flat += [len(h.names), h.near, h.far] + list(h.names)
    gl.log.append(("records", np.array(flat, np.float64)))


def _feedback(gl, items):
    if isinstance(items, int) or items is None:
        gl.log.append(("feedback", np.array([-2.0 if items is None else items])))
        return
    flat = []
    for it in items:
        flat.append(float(it[0]))
        for v in it[1:]:
            if hasattr(v, "vertex"):
                flat += list(np.asarray(v.vertex, np.float64))
                for extra in (v.color, v.texture):
                    if extra is not None:
                        flat += list(np.asarray(extra, np.float64))
            else:
                flat.append(float(v))
    gl.log.append(("feedback", np.array(flat, np.float64)))


def objects(gl, names=True):
    """Named immediate-mode objects: quads, a triangle fan, lines, points, a polygon."""
    def name(n):
        if names:
            gl.glLoadName(n)
    name(1)
    gl.glBegin(gl.GL_QUADS)
    for x, z in ((-1.5, 0.0), (0.5, -1.0)):
        gl.glVertex3f(x, -0.5, z)
        gl.glVertex3f(x + 1.0, -0.5, z + 0.3)
        gl.glVertex3f(x + 1.0, 0.5, z + 0.3)
        gl.glVertex3f(x, 0.5, z)
    gl.glEnd()
    name(2)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glVertex3f(0.0, 0.0, 0.5)
    for i in range(7):
        a = i * 0.9
        gl.glVertex3f(0.6 * np.cos(a), 0.6 * np.sin(a), 0.2 * i - 0.5)
    gl.glEnd()
    name(3)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-2.0, -1.0, 1.0)
    gl.glVertex3f(2.0, 1.0, -1.0)
    gl.glEnd()
    name(4)
    gl.glPointSize(4.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.1, 0.05, 0.3)
    gl.glVertex3f(-0.2, 0.1, -0.7)
    gl.glEnd()
    name(5)
    gl.glBegin(gl.GL_POLYGON)
    for i in range(5):
        a = i * 2 * np.pi / 5
        gl.glVertex3f(1.2 + 0.5 * np.cos(a), 0.9 + 0.5 * np.sin(a), -0.4 + 0.1 * i)
    gl.glEnd()


def pick_scene(gl, x=64, y=64, box=5.0, push=False):
    perspective_view(gl, (0.5, 1.0, 5.0), 45.0, 20.0, (0.1, 0.1, 0.1))
    buf = gl.glSelectBuffer(256)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glGetIntegerv(gl.GL_RENDER_MODE)
    gl.glInitNames()
    gl.glPushName(0)
    if push:
        gl.glPushName(7)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    vp = gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.gluPickMatrix(x, y, box, box, vp)
    gl.gluPerspective(45.0, 1.0, 1.0, 20.0)
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    objects(gl)
    gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    hits = gl.glRenderMode(gl.GL_RENDER)
    _records(gl, hits)
    gl.log.append(("buffer", np.array(buf, np.float64)))
    # nothing was drawn in GL_SELECT mode; drawn now
    objects(gl, names=False)


@pytest.mark.parametrize("x,y,box,push", [(64, 64, 5.0, False), (40, 60, 9.0, True), (90, 85, 3.0, False),
                                           (64, 64, 200.0, False), (5, 120, 4.0, True)])
def test_pick(reference, x, y, box, push):
    compare(reference, pick_scene, x=x, y=y, box=box, push=push)


def clipped_scene(gl, cull=False):
    """Primitives crossing the near plane and the sides: hits from their clipped parts."""
    perspective_view(gl, (0.0, 0.0, 3.0), 50.0, 10.0, (0.0, 0.0, 0.0))
    buf = gl.glSelectBuffer(128)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(10)
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)
    gl.glBegin(gl.GL_TRIANGLES)             # through the near plane
    gl.glVertex3f(-1.0, -1.0, 0.0)
    gl.glVertex3f(1.0, -0.8, 0.5)
    gl.glVertex3f(0.0, 1.0, 2.7)
    gl.glEnd()
    gl.glLoadName(11)
    gl.glBegin(gl.GL_QUADS)                 # wider than the view, behind
    gl.glVertex3f(-9.0, -0.5, -2.0)
    gl.glVertex3f(9.0, -0.5, -1.0)
    gl.glVertex3f(9.0, 0.5, -3.0)
    gl.glVertex3f(-9.0, 0.5, -2.5)
    gl.glEnd()
    gl.glLoadName(12)
    gl.glBegin(gl.GL_LINE_STRIP)            # out past the far plane and back
    gl.glVertex3f(-0.5, 0.2, 1.0)
    gl.glVertex3f(0.3, -0.2, -12.0)
    gl.glVertex3f(0.6, 0.4, 2.9)
    gl.glEnd()
    gl.glLoadName(13)
    gl.glBegin(gl.GL_POINTS)                # one in, one out
    gl.glVertex3f(0.2, 0.2, 0.0)
    gl.glVertex3f(5.0, 0.2, 0.0)
    gl.glEnd()
    gl.glLoadName(14)
    gl.glBegin(gl.GL_TRIANGLES)             # all outside: no hit
    gl.glVertex3f(5.0, 5.0, 0.0)
    gl.glVertex3f(6.0, 5.0, 0.0)
    gl.glVertex3f(5.0, 6.0, 0.0)
    gl.glEnd()
    gl.glLoadName(15)
    gl.glBegin(gl.GL_TRIANGLES)             # clockwise: culled when culling
    gl.glVertex3f(-0.5, -0.5, -1.0)
    gl.glVertex3f(-0.4, 0.5, -1.5)
    gl.glVertex3f(0.5, -0.5, -2.0)
    gl.glEnd()
    hits = gl.glRenderMode(gl.GL_RENDER)
    _records(gl, hits)
    gl.log.append(("buffer", np.array(buf, np.float64)))


@pytest.mark.parametrize("cull", [False, True])
def test_clipped_hits(reference, cull):
    compare(reference, clipped_scene, cull=cull)


def name_stack_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPushName(3)                        # not in GL_SELECT: ignored
    gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
    gl.glLoadName(3)
    gl.glGetError()
    buf = gl.glSelectBuffer(400)
    gl.glGetIntegerv(gl.GL_SELECTION_BUFFER_SIZE)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glSelectBuffer(10)                   # in GL_SELECT: an error
    gl.glGetError()
    gl.glLoadName(1)                        # empty stack
    gl.glGetError()
    gl.glPopName()
    gl.glGetError()
    gl.glInitNames()
    for i in range(66):
        gl.glPushName(i + 100)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_MAX_NAME_STACK_DEPTH)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.5, -0.5, 0.25)
    gl.glVertex3f(0.5, -0.5, -0.5)
    gl.glVertex3f(0.0, 0.5, 0.0)
    gl.glEnd()
    gl.glInitNames()                        # writes the hit, empties the stack
    gl.glPushName(1)
    gl.glPushName(2)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.0, 0.0, 1.0)            # on the far plane: z 1 wraps to 0 in the record
    gl.glVertex3f(0.1, 0.0, -1.0)
    gl.glEnd()
    gl.glPopName()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(0.0, 0.0, 0.3)
    gl.glVertex3f(0.5, 0.5, 0.3)
    gl.glEnd()
    gl.glLoadName(9)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(0.0, 0.0, 0.6)
    gl.glVertex3f(0.5, 0.5, -0.2)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glPushName(5)                        # between glBegin and glEnd
    gl.glEnd()
    gl.glGetError()
    hits = gl.glRenderMode(gl.GL_RENDER)
    _records(gl, hits)
    gl.log.append(("buffer", np.array(buf, np.float64)))
    gl.glRenderMode(0x1234)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_RENDER_MODE)


def test_name_stack(reference):
    compare(reference, name_stack_scene)


def overflow_scene(gl, n=7):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    buf = gl.glSelectBuffer(n)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    for n in range(3):
        gl.glPushName(n)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0.1 * n, 0.0)
        gl.glEnd()
    hits = gl.glRenderMode(gl.GL_RENDER)
    _records(gl, hits)
    gl.log.append(("buffer", np.array(buf, np.float64)))
    gl.glGetError()


@pytest.mark.parametrize("n", [7, 12, 15])
def test_select_overflow(reference, n):
    compare(reference, overflow_scene, n=n)


# ---- feedback -------------------------------------------------------------------------------

FB_TYPES = ["GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"]


def feedback_scene(gl, kind, n=2000, persp=True, flat=False, texmat=False):
    if persp:
        perspective_view(gl, (0.3, 0.4, 3.0), 50.0, 10.0, (0.0, 0.0, 0.0))
    else:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    if texmat:
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        gl.glScalef(2.0, 0.5, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
    buf = gl.glFeedbackBuffer(n, getattr(gl, kind))
    gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_SIZE)
    gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_TYPE)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glPassThrough(1.5)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glTexCoord2f(0.0, 0.0)
    gl.glVertex3f(-1.0, -1.0, 0.0)
    gl.glColor4f(0.0, 1.0, 0.0, 0.5)
    gl.glTexCoord3f(1.0, 0.0, 0.5)
    gl.glVertex3f(1.0, -0.8, 0.5)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glTexCoord4f(0.5, 1.0, 0.0, 2.0)
    gl.glVertex3f(0.0, 1.0, 2.7)            # past the near plane: clipped
    gl.glEnd()
    gl.glPassThrough(2.0)
    gl.glColor3f(0.3, 0.6, 0.9)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(-0.5, -0.5, -1.0)
    gl.glColor3f(1.2, 0.5, -0.1)           # clamped
    gl.glVertex3f(0.5, -0.5, -1.0)
    gl.glVertex3f(0.5, 0.5, -1.2)
    gl.glTexCoord2f(0.25, 0.75)
    gl.glVertex3f(-0.5, 0.5, -1.2)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glVertex3f(-3.0, 0.2, 0.0)            # starts outside on the left
    gl.glColor3f(0.5, 0.5, 0.5)
    gl.glVertex3f(0.0, 0.3, 0.0)
    gl.glVertex3f(0.5, -0.3, 0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    gl.glVertex2f(0.1, 0.1)
    gl.glVertex2f(0.4, 0.1)
    gl.glVertex2f(0.3, 0.4)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.2, -0.3, 0.1)
    gl.glVertex3f(9.0, 0.0, 0.0)
    gl.glVertex4f(0.2, 0.4, 0.2, 2.0)
    gl.glEnd()
    gl.glBegin(gl.GL_POLYGON)
    for i in range(6):
        a = i * np.pi / 3
        gl.glVertex3f(0.8 * np.cos(a), 0.8 * np.sin(a) - 0.2, -0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(5):
        gl.glVertex3f(-1.0 + 0.4 * i, 0.8 + 0.2 * (i % 2), -2.0)
    gl.glEnd()
    items = gl.glRenderMode(gl.GL_RENDER)
    _feedback(gl, items)
    gl.log.append(("buffer", np.array(buf, np.float64)[:400]))


@pytest.mark.parametrize("kind", FB_TYPES)
def test_feedback(reference, kind):
    compare(reference, feedback_scene, kind=kind)


@pytest.mark.xfail(reason="with GL_FLAT, the colour Mesa's feedback reports for a vertex that "
                          "polygon clipping made (but the polygon's first) is uninitialised memory: "
                          "draw_pipe_clip's interp() does not write flat attributes into its temp "
                          "vertex, which holds 0 in a fresh context, an earlier smooth clip's colour "
                          "after one, or garbage (seen: -3072.28) in a context made after another "
                          "was destroyed; no rule to match",
                   strict=True)
def test_feedback_ortho_flat(reference):
    compare(reference, feedback_scene, kind="GL_3D_COLOR", persp=False, flat=True)


def test_feedback_texture_matrix(reference):
    compare(reference, feedback_scene, kind="GL_4D_COLOR_TEXTURE", texmat=True)


@pytest.mark.parametrize("n", [10, 40])
def test_feedback_overflow(reference, n):
    compare(reference, feedback_scene, kind="GL_3D", n=n)


def feedback_errors_scene(gl):
    # (glRenderMode without a buffer is left out: PyOpenGL 3.1.10 then fails in its
    # glGetPointerv, which uses a ctypes.voidp that does not exist)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glFeedbackBuffer(10, 0x1234)
    gl.glGetError()
    buf = gl.glFeedbackBuffer(64, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glFeedbackBuffer(64, gl.GL_3D)       # in GL_FEEDBACK: an error
    gl.glGetError()
    gl.glPassThrough(7.0)
    items = gl.glRenderMode(gl.GL_RENDER)
    _feedback(gl, items)
    gl.glPassThrough(8.0)                   # not in GL_FEEDBACK: nothing
    gl.log.append(("buffer", np.array(buf, np.float64)))


def test_feedback_errors(reference):
    compare(reference, feedback_errors_scene)


# ---- GLUT shapes -------------------------------------------------------------------------

def glut_pick_scene(gl, x, y):
    perspective_view(gl, (0.0, 2.0, 6.0), 40.0, 20.0, (0.1, 0.1, 0.1))
    buf = gl.glSelectBuffer(256)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPickMatrix(x, y, 6.0, 6.0, gl.glGetIntegerv(gl.GL_VIEWPORT))
    gl.gluPerspective(40.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for n, (dx, draw) in enumerate(((-1.5, lambda: gl.glutSolidTeapot(0.6)), (0.0, lambda: gl.glutSolidSphere(0.6, 16, 12)),
                                    (1.5, lambda: gl.glutWireCube(0.9)))):
        gl.glLoadName(n + 1)
        gl.glPushMatrix()
        gl.glTranslatef(dx, 0.0, 0.0)
        draw()
        gl.glPopMatrix()
    hits = gl.glRenderMode(gl.GL_RENDER)
    _records(gl, hits)
    gl.log.append(("buffer", np.array(buf, np.float64)))


@pytest.mark.parametrize("x,y", [(27, 64), (64, 64), (101, 64), (64, 40)])
def test_pick_glut_shapes(glut_reference, x, y):
    compare(glut_reference, glut_pick_scene, x=x, y=y)


# ---- vbo's copied vertices ------------------------------------------------------------------

def copied_scene(gl, mode, color_at, tex_at, n=9):
    """A narrow glColor3f / glTexCoord2f inside a block, after a current value with alpha 0.5
    and q 2 given outside: the open primitive's vertices Mesa's vbo copies when the attribute
    joins its vertex format keep only 3 / 2 components (alpha 1, q 1); the others the current."""
    perspective_view(gl, (0.2, 0.3, 4.0), 50.0, 10.0, (0.0, 0.0, 0.0))
    buf = gl.glFeedbackBuffer(4000, gl.GL_4D_COLOR_TEXTURE)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glColor4f(0.2, 0.4, 0.6, 0.5)
    gl.glTexCoord4f(0.1, 0.2, 0.3, 2.0)
    gl.glBegin(getattr(gl, mode))
    for i in range(n):
        if i == color_at:
            gl.glColor3f(0.9, 0.8, 0.7)
        if i == tex_at:
            gl.glTexCoord2f(0.6, 0.5)
        a = 2.0 * np.pi * i / n
        gl.glVertex3f(np.cos(a) * (0.4 + 0.5 * (i % 2)), np.sin(a) * 0.8, -0.1 * i)
    gl.glEnd()
    items = gl.glRenderMode(gl.GL_RENDER)
    _feedback(gl, items)
    gl.log.append(("buffer", np.array(buf, np.float64)[:400]))


@pytest.mark.parametrize("mode", ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
                                  "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
                                  "GL_POLYGON"])
@pytest.mark.parametrize("color_at,tex_at", [(None, 3), (2, None), (1, 5), (4, 7), (0, 6)])
def test_feedback_copied_vertices(request, reference, mode, color_at, tex_at):
    if mode not in ("GL_POINTS", "GL_LINES", "GL_TRIANGLES", "GL_QUADS"):
        request.applymarker(pytest.mark.xfail(
            reason="a strip's, loop's or fan's vertices that vbo copies are new vertices that only "
                   "the elements after the wrap use (batch.Recorder._narrow_join does not do them)",
            strict=True))
    compare(reference, copied_scene, mode=mode, color_at=color_at, tex_at=tex_at)


def texture_matrix_scene(gl, enable):
    """The texture matrix applies to feedback texcoords only while unit 0 samples a texture."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(16)))
    if enable:
        gl.glEnable(gl.GL_TEXTURE_2D)
    feedback_scene(gl, "GL_4D_COLOR_TEXTURE", texmat=True)


@pytest.mark.parametrize("enable", [False, True])
def test_feedback_texture_matrix_enabled(reference, enable):
    compare(reference, texture_matrix_scene, enable=enable)


def flat_unclipped_scene(gl):
    """GL_FLAT feedback of primitives inside the view: every vertex keeps its own colour
    (Mesa's draw module copies the provoking colour only onto vertices clipping made)."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glShadeModel(gl.GL_FLAT)
    buf = gl.glFeedbackBuffer(1000, gl.GL_3D_COLOR)
    gl.glRenderMode(gl.GL_FEEDBACK)
    for mode, verts in (("GL_TRIANGLES", ((-0.8, -0.8), (0.2, -0.7), (-0.3, 0.4))),
                        ("GL_QUADS", ((0.1, 0.1), (0.7, 0.2), (0.8, 0.8), (0.2, 0.7))),
                        ("GL_LINE_STRIP", ((-2.0, 0.5), (-0.5, 0.6), (0.5, 2.0))),
                        ("GL_POLYGON", ((-0.9, 0.1), (-0.5, 0.0), (-0.4, 0.5), (-0.7, 0.8), (-0.95, 0.5)))):
        gl.glBegin(getattr(gl, mode))
        for i, (x, y) in enumerate(verts):
            gl.glColor3f(0.1 * i, 1.0 - 0.2 * i, 0.5)
            gl.glVertex2f(x, y)
        gl.glEnd()
    items = gl.glRenderMode(gl.GL_RENDER)
    _feedback(gl, items)
    gl.log.append(("buffer", np.array(buf, np.float64)[:300]))


def test_feedback_flat_colours(reference):
    compare(reference, flat_unclipped_scene)


def copied_render_scene(gl, mode, tex=True, blend=True):
    """copied_scene's rule drawn: blended colours and a projected texture (q) of quads and
    triangles whose narrow glColor3f / glTexCoord2f come inside an element."""
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    bytes([255, 255, 255, 255, 90, 90, 90, 255, 200, 160, 120, 255, 40, 200, 80, 255]))
    if tex:
        gl.glEnable(gl.GL_TEXTURE_2D)
    if blend:
        gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    per = 4 if mode == "GL_QUADS" else 3
    # two rows: a third would meet another vbo rule (not done): after a glColor3f in a format
    # of 4, a glColor4f leaves vbo's active size 3, so the next glColor3f keeps its alpha
    for row in range(2):
        gl.glColor4f(0.9, 0.6, 0.3, 0.4)
        gl.glTexCoord4f(0.3, 0.9, 0.0, 2.0)
        gl.glBegin(getattr(gl, mode))
        for e in range(3):
            x0, y0 = -0.9 + 0.6 * e, -0.9 + 0.6 * row
            corners = ((x0, y0), (x0 + 0.5, y0), (x0 + 0.5, y0 + 0.5), (x0, y0 + 0.5))[:per]
            for i, (x, y) in enumerate(corners):
                if e == 1 and i == row % per + (row == 0):
                    gl.glColor3f(0.2, 0.9, 0.4)
                if e == 2 and i == 2:
                    gl.glTexCoord2f(0.8, 0.2)
                gl.glVertex2f(x, y)
        gl.glEnd()


@pytest.mark.parametrize("mode", ["GL_TRIANGLES", "GL_QUADS"])
@pytest.mark.parametrize("tex,blend", [(True, False), (False, True), (True, True)])
def test_copied_vertices_drawn(reference, mode, tex, blend):
    compare(reference, copied_render_scene, mode=mode, tex=tex, blend=blend)
