"""glPushAttrib / glPopAttrib and the client forms against Mesa: for each group, set
one state, push the group, change everything in it, pop, then query everything
(glGet, glIsEnabled, glGetLight, ...) and draw; a push of another group leaves the
changes in place; stack depth and errors."""
import pytest

from tests.harness import compare

# group -> (set before the push, change after it, queries: (function, args...))
GROUPS = {
    "GL_CURRENT_BIT": (
        lambda gl: (gl.glColor4f(0.2, 0.4, 0.6, 0.8), gl.glNormal3f(0, 1, 0), gl.glTexCoord4f(1, 2, 3, 4),
                    gl.glRasterPos2f(0.25, 0.5)),
        lambda gl: (gl.glColor3f(1, 0, 0), gl.glNormal3f(1, 0, 0), gl.glTexCoord2f(5, 6),
                    gl.glRasterPos2f(-0.5, 0.1), gl.glRasterPos2f(5, 5)),
        [("glGetFloatv", "GL_CURRENT_COLOR"), ("glGetFloatv", "GL_CURRENT_NORMAL"),
         ("glGetFloatv", "GL_CURRENT_TEXTURE_COORDS"), ("glGetFloatv", "GL_CURRENT_RASTER_POSITION"),
         ("glGetFloatv", "GL_CURRENT_RASTER_COLOR"), ("glGetIntegerv", "GL_CURRENT_RASTER_POSITION_VALID"),
         ("glGetFloatv", "GL_CURRENT_RASTER_TEXTURE_COORDS"), ("glGetBooleanv", "GL_EDGE_FLAG")]),
    "GL_POINT_BIT": (
        lambda gl: gl.glPointSize(3),
        lambda gl: (gl.glPointSize(7), gl.glEnable(gl.GL_POINT_SMOOTH)),
        [("glGetFloatv", "GL_POINT_SIZE"), ("glIsEnabled", "GL_POINT_SMOOTH")]),
    "GL_LINE_BIT": (
        lambda gl: gl.glLineWidth(2),
        lambda gl: (gl.glLineWidth(5), gl.glEnable(gl.GL_LINE_SMOOTH), gl.glEnable(gl.GL_LINE_STIPPLE),
                    gl.glLineStipple(3, 0xF0F0)),
        [("glGetFloatv", "GL_LINE_WIDTH"), ("glIsEnabled", "GL_LINE_SMOOTH"), ("glIsEnabled", "GL_LINE_STIPPLE"),
         ("glGetIntegerv", "GL_LINE_STIPPLE_PATTERN"), ("glGetIntegerv", "GL_LINE_STIPPLE_REPEAT")]),
    "GL_POLYGON_BIT": (
        lambda gl: (gl.glEnable(gl.GL_CULL_FACE), gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)),
        lambda gl: (gl.glDisable(gl.GL_CULL_FACE), gl.glCullFace(gl.GL_FRONT), gl.glFrontFace(gl.GL_CW),
                    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT), gl.glPolygonOffset(2, 3),
                    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL), gl.glEnable(gl.GL_POLYGON_STIPPLE),
                    gl.glEnable(gl.GL_POLYGON_SMOOTH)),
        [("glIsEnabled", "GL_CULL_FACE"), ("glGetIntegerv", "GL_CULL_FACE_MODE"), ("glGetIntegerv", "GL_FRONT_FACE"),
         ("glGetIntegerv", "GL_POLYGON_MODE"), ("glGetFloatv", "GL_POLYGON_OFFSET_FACTOR"),
         ("glGetFloatv", "GL_POLYGON_OFFSET_UNITS"), ("glIsEnabled", "GL_POLYGON_OFFSET_FILL"),
         ("glIsEnabled", "GL_POLYGON_STIPPLE"), ("glIsEnabled", "GL_POLYGON_SMOOTH")]),
    "GL_PIXEL_MODE_BIT": (
        lambda gl: gl.glPixelZoom(2, 3),
        lambda gl: (gl.glPixelZoom(-1, 0.5), gl.glReadBuffer(gl.GL_BACK)),
        [("glGetFloatv", "GL_ZOOM_X"), ("glGetFloatv", "GL_ZOOM_Y"), ("glGetIntegerv", "GL_READ_BUFFER")]),
    "GL_LIGHTING_BIT": (
        lambda gl: (gl.glEnable(gl.GL_LIGHTING), gl.glEnable(gl.GL_LIGHT0),
                    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1, 2, 3, 1]),
                    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.5, 0.2, 0.9, 1])),
        lambda gl: (gl.glDisable(gl.GL_LIGHT0), gl.glEnable(gl.GL_LIGHT2), gl.glShadeModel(gl.GL_FLAT),
                    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.1, 0.2, 0.3, 1]),
                    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0, 0, 1, 0]),
                    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30),
                    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0, 1, 0]),
                    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.5, 0.5, 0.5, 1]),
                    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1),
                    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [1, 1, 1, 1]),
                    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40),
                    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE),
                    # Mesa's vbo module holds a glMaterial as a current value until something
                    # flushes them (a glGet does): one given after the push and not flushed
                    # before the pop survives the pop there
                    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR)),
        [("glIsEnabled", "GL_LIGHTING"), ("glIsEnabled", "GL_LIGHT0"), ("glIsEnabled", "GL_LIGHT2"),
         ("glGetIntegerv", "GL_SHADE_MODEL"), ("glGetLightfv", "GL_LIGHT0", "GL_DIFFUSE"),
         ("glGetLightfv", "GL_LIGHT0", "GL_POSITION"), ("glGetLightfv", "GL_LIGHT0", "GL_SPOT_CUTOFF"),
         ("glGetLightfv", "GL_LIGHT0", "GL_SPOT_DIRECTION"), ("glGetFloatv", "GL_LIGHT_MODEL_AMBIENT"),
         ("glGetIntegerv", "GL_LIGHT_MODEL_TWO_SIDE"), ("glGetMaterialfv", "GL_FRONT", "GL_SPECULAR"),
         ("glGetMaterialfv", "GL_BACK", "GL_SPECULAR"), ("glGetMaterialfv", "GL_FRONT", "GL_DIFFUSE"),
         ("glGetMaterialfv", "GL_FRONT", "GL_SHININESS"), ("glGetIntegerv", "GL_COLOR_MATERIAL_PARAMETER"),
         ("glGetIntegerv", "GL_COLOR_MATERIAL_FACE")]),
    "GL_FOG_BIT": (
        lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, 0.5),
        lambda gl: (gl.glEnable(gl.GL_FOG), gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR), gl.glFogf(gl.GL_FOG_START, 2),
                    gl.glFogf(gl.GL_FOG_END, 9), gl.glFogfv(gl.GL_FOG_COLOR, [0.3, 0.2, 0.1, 1]),
                    gl.glFogf(gl.GL_FOG_DENSITY, 2)),
        [("glIsEnabled", "GL_FOG"), ("glGetIntegerv", "GL_FOG_MODE"), ("glGetFloatv", "GL_FOG_START"),
         ("glGetFloatv", "GL_FOG_END"), ("glGetFloatv", "GL_FOG_COLOR"), ("glGetFloatv", "GL_FOG_DENSITY")]),
    "GL_DEPTH_BUFFER_BIT": (
        lambda gl: gl.glEnable(gl.GL_DEPTH_TEST),
        lambda gl: (gl.glDisable(gl.GL_DEPTH_TEST), gl.glDepthFunc(gl.GL_GREATER), gl.glClearDepth(0.25),
                    gl.glDepthMask(0)),
        [("glIsEnabled", "GL_DEPTH_TEST"), ("glGetIntegerv", "GL_DEPTH_FUNC"), ("glGetFloatv", "GL_DEPTH_CLEAR_VALUE"),
         ("glGetBooleanv", "GL_DEPTH_WRITEMASK")]),
    "GL_STENCIL_BUFFER_BIT": (
        lambda gl: gl.glStencilMask(0x0F),
        lambda gl: (gl.glEnable(gl.GL_STENCIL_TEST), gl.glStencilFunc(gl.GL_EQUAL, 3, 0x7),
                    gl.glStencilOp(gl.GL_INCR, gl.GL_DECR, gl.GL_INVERT), gl.glClearStencil(5),
                    gl.glStencilMask(0xF0)),
        [("glIsEnabled", "GL_STENCIL_TEST"), ("glGetIntegerv", "GL_STENCIL_FUNC"),
         ("glGetIntegerv", "GL_STENCIL_VALUE_MASK"),   # (GL_STENCIL_REF: clamped to the stencil bits, 0 here) ("glGetIntegerv", "GL_STENCIL_FAIL"),
         ("glGetIntegerv", "GL_STENCIL_PASS_DEPTH_FAIL"), ("glGetIntegerv", "GL_STENCIL_CLEAR_VALUE"),
         ("glGetIntegerv", "GL_STENCIL_WRITEMASK")]),
    "GL_VIEWPORT_BIT": (
        lambda gl: gl.glViewport(4, 8, 100, 90),
        lambda gl: (gl.glViewport(0, 0, 50, 60), gl.glDepthRange(0.2, 0.6)),
        [("glGetIntegerv", "GL_VIEWPORT"), ("glGetFloatv", "GL_DEPTH_RANGE")]),
    "GL_TRANSFORM_BIT": (
        lambda gl: (gl.glMatrixMode(gl.GL_PROJECTION), gl.glClipPlane(gl.GL_CLIP_PLANE0, [1, 0, 0, 0.5])),
        lambda gl: (gl.glMatrixMode(gl.GL_TEXTURE), gl.glEnable(gl.GL_NORMALIZE), gl.glEnable(gl.GL_RESCALE_NORMAL),
                    gl.glClipPlane(gl.GL_CLIP_PLANE0, [0, 1, 0, 0]), gl.glEnable(gl.GL_CLIP_PLANE0),
                    gl.glEnable(gl.GL_CLIP_PLANE3)),
        [("glGetIntegerv", "GL_MATRIX_MODE"), ("glIsEnabled", "GL_NORMALIZE"), ("glIsEnabled", "GL_RESCALE_NORMAL"),
         ("glGetClipPlane", "GL_CLIP_PLANE0"), ("glIsEnabled", "GL_CLIP_PLANE0"), ("glIsEnabled", "GL_CLIP_PLANE3")]),
    "GL_ENABLE_BIT": (
        lambda gl: (gl.glEnable(gl.GL_BLEND), gl.glEnable(gl.GL_LIGHT4)),
        lambda gl: (gl.glDisable(gl.GL_BLEND), gl.glEnable(gl.GL_DEPTH_TEST), gl.glEnable(gl.GL_LIGHTING),
                    gl.glEnable(gl.GL_TEXTURE_2D), gl.glEnable(gl.GL_FOG), gl.glEnable(gl.GL_ALPHA_TEST),
                    gl.glEnable(gl.GL_CULL_FACE), gl.glEnable(gl.GL_SCISSOR_TEST), gl.glDisable(gl.GL_DITHER),
                    gl.glEnable(gl.GL_TEXTURE_GEN_S), gl.glEnable(gl.GL_MAP1_VERTEX_3), gl.glDisable(gl.GL_LIGHT4)),
        [("glIsEnabled", c) for c in ("GL_BLEND", "GL_DEPTH_TEST", "GL_LIGHTING", "GL_TEXTURE_2D", "GL_FOG",
                                      "GL_ALPHA_TEST", "GL_CULL_FACE", "GL_SCISSOR_TEST", "GL_DITHER",
                                      "GL_TEXTURE_GEN_S", "GL_MAP1_VERTEX_3", "GL_LIGHT4")]),
    "GL_COLOR_BUFFER_BIT": (
        lambda gl: (gl.glEnable(gl.GL_BLEND), gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)),
        lambda gl: (gl.glDisable(gl.GL_BLEND), gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE), gl.glEnable(gl.GL_ALPHA_TEST),
                    gl.glAlphaFunc(gl.GL_GREATER, 0.3), gl.glEnable(gl.GL_COLOR_LOGIC_OP), gl.glLogicOp(gl.GL_XOR),
                    gl.glDisable(gl.GL_DITHER), gl.glClearColor(0.5, 0.4, 0.3, 0.2), gl.glColorMask(1, 0, 1, 0),
                    gl.glBlendColor(0.1, 0.2, 0.3, 0.4), gl.glBlendEquation(gl.GL_FUNC_SUBTRACT),
                    gl.glDrawBuffer(gl.GL_FRONT)),
        [("glIsEnabled", "GL_BLEND"), ("glGetIntegerv", "GL_BLEND_SRC"), ("glGetIntegerv", "GL_BLEND_DST"),
         ("glIsEnabled", "GL_ALPHA_TEST"), ("glGetIntegerv", "GL_ALPHA_TEST_FUNC"), ("glGetFloatv", "GL_ALPHA_TEST_REF"),
         ("glIsEnabled", "GL_COLOR_LOGIC_OP"), ("glGetIntegerv", "GL_LOGIC_OP_MODE"), ("glIsEnabled", "GL_DITHER"),
         ("glGetFloatv", "GL_COLOR_CLEAR_VALUE"), ("glGetBooleanv", "GL_COLOR_WRITEMASK"),
         ("glGetFloatv", "GL_BLEND_COLOR"), ("glGetIntegerv", "GL_BLEND_EQUATION"), ("glGetIntegerv", "GL_DRAW_BUFFER")]),
    "GL_HINT_BIT": (
        lambda gl: gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST),
        lambda gl: (gl.glHint(gl.GL_FOG_HINT, gl.GL_FASTEST), gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_NICEST),
                    gl.glHint(gl.GL_LINE_SMOOTH_HINT, gl.GL_FASTEST)),
        [("glGetIntegerv", "GL_FOG_HINT"), ("glGetIntegerv", "GL_PERSPECTIVE_CORRECTION_HINT"),
         ("glGetIntegerv", "GL_LINE_SMOOTH_HINT")]),
    "GL_SCISSOR_BIT": (
        lambda gl: gl.glScissor(10, 10, 50, 50),
        lambda gl: (gl.glEnable(gl.GL_SCISSOR_TEST), gl.glScissor(0, 0, 20, 30)),
        [("glIsEnabled", "GL_SCISSOR_TEST"), ("glGetIntegerv", "GL_SCISSOR_BOX")]),
    "GL_TEXTURE_BIT": (
        lambda gl: (gl.glBindTexture(gl.GL_TEXTURE_2D, 3),
                    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)),
        lambda gl: (gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST),
                    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP),
                    gl.glBindTexture(gl.GL_TEXTURE_2D, 5), gl.glEnable(gl.GL_TEXTURE_2D),
                    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE),
                    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.1, 0.2, 0.3, 0.4]),
                    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR),
                    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, [1, 2, 3, 4]), gl.glEnable(gl.GL_TEXTURE_GEN_S)),
        [("glGetIntegerv", "GL_TEXTURE_BINDING_2D"), ("glIsEnabled", "GL_TEXTURE_2D"),
         ("glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER"),
         ("glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S"),
         ("glGetTexEnviv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE"),
         ("glGetTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR"),
         ("glGetTexGeniv", "GL_S", "GL_TEXTURE_GEN_MODE"), ("glGetTexGenfv", "GL_S", "GL_OBJECT_PLANE"),
         ("glIsEnabled", "GL_TEXTURE_GEN_S")]),
    "GL_LIST_BIT": (
        lambda gl: gl.glListBase(3),
        lambda gl: gl.glListBase(10),
        [("glGetIntegerv", "GL_LIST_BASE")]),
    "GL_EVAL_BIT": (
        lambda gl: gl.glMapGrid1f(4, 0, 1),
        lambda gl: (gl.glMapGrid1f(9, 0.5, 2), gl.glEnable(gl.GL_AUTO_NORMAL), gl.glEnable(gl.GL_MAP2_VERTEX_3)),
        [("glGetFloatv", "GL_MAP1_GRID_DOMAIN"), ("glGetIntegerv", "GL_MAP1_GRID_SEGMENTS"),
         ("glIsEnabled", "GL_AUTO_NORMAL"), ("glIsEnabled", "GL_MAP2_VERTEX_3")]),
}


def _query(gl, queries):
    for fn, *args in queries:
        getattr(gl, fn)(*[getattr(gl, a) for a in args])


def _draw(gl):
    """A small lit, blended, depth-tested frame that most groups change."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.8, -0.8, 0.2)
    gl.glVertex3f(0.8, -0.6, -0.3)
    gl.glVertex3f(0.1, 0.9, 0.1)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(-0.9, 0.5)
    gl.glVertex2f(0.9, 0.4)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(-0.5, -0.2)
    gl.glEnd()


def group_scene(gl, group, other):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    before, change, queries = GROUPS[group]
    mask = getattr(gl, group)
    if other:           # push a group that does not hold this state: the change stays
        mask = gl.GL_CURRENT_BIT if group != "GL_CURRENT_BIT" else gl.GL_POINT_BIT
    before(gl)
    gl.glPushAttrib(mask)
    gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)
    change(gl)
    gl.glPopAttrib()
    gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)
    _query(gl, queries)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glDisable(gl.GL_TEXTURE_2D)      # fixedgl draws neither unbound textures nor GL_FOG with
    gl.glDisable(gl.GL_LINE_SMOOTH)     # every mode; smooth lines and stipple raise
    gl.glDisable(gl.GL_LINE_STIPPLE)
    gl.glDisable(gl.GL_POINT_SMOOTH)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glDisable(gl.GL_MAP1_VERTEX_3)
    gl.glDisable(gl.GL_MAP2_VERTEX_3)
    gl.glDisable(gl.GL_STENCIL_TEST)    # the harness's fixedgl context has no stencil buffer
    gl.glColor4f(0.9, 0.6, 0.3, 0.7)
    _draw(gl)


@pytest.mark.parametrize("other", [False, True])
@pytest.mark.parametrize("group", list(GROUPS))
def test_group(reference, group, other):
    compare(reference, group_scene, group=group, other=other)


def all_groups(gl):
    """GL_ALL_ATTRIB_BITS: every change of every group undone at once."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    for before, _, _ in GROUPS.values():
        before(gl)
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    for _, change, _ in GROUPS.values():
        change(gl)
    gl.glPopAttrib()
    for _, _, queries in GROUPS.values():
        _query(gl, queries)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_BLEND)
    _draw(gl)


def test_all_groups(reference):
    compare(reference, all_groups)


def errors(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPopAttrib()                        # underflow
    gl.glPopClientAttrib()
    for _ in range(17):                     # the 17th overflows
        gl.glPushAttrib(gl.GL_POINT_BIT)
        gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_MAX_ATTRIB_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH)
    for _ in range(16):
        gl.glPopAttrib()
        gl.glPopClientAttrib()
    gl.glBegin(gl.GL_POINTS)
    gl.glPushAttrib(gl.GL_POINT_BIT)
    gl.glPopAttrib()
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    gl.glPopClientAttrib()
    gl.glEnd()
    gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)
    gl.glGetError()


def test_errors(reference):
    compare(reference, errors)


def client_pixel_store(gl):
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 7)
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    for name in ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "SWAP_BYTES", "LSB_FIRST"):
        for side in ("UNPACK", "PACK"):
            gl.glPixelStorei(getattr(gl, f"GL_{side}_{name}"), 8 if name == "ALIGNMENT" else 1)
    gl.glPopClientAttrib()
    for name in ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "SWAP_BYTES", "LSB_FIRST"):
        for side in ("UNPACK", "PACK"):
            gl.glGetIntegerv(getattr(gl, f"GL_{side}_{name}"))
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPopClientAttrib()
    gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)


def test_client_pixel_store(reference):
    compare(reference, client_pixel_store)


def in_list(gl):
    """glPushAttrib / glPopAttrib are compiled into a list; the client forms run at once."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glPushAttrib(gl.GL_POINT_BIT)
    gl.glPointSize(6)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(0.2, 0.2)
    gl.glEnd()
    gl.glPopAttrib()
    gl.glEndList()
    gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)
    gl.glCallList(1)
    gl.glGetFloatv(gl.GL_POINT_SIZE)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(-0.2, -0.2)
    gl.glEnd()


def test_in_list(reference):
    compare(reference, in_list)
