"""Every glGet pname of GL 1.0 to 2.1 answers as Mesa's (values and errors, in all four
types), glIsEnabled answers every GL 2.1 capability, and the small GL 1.x calls: glRect,
glHint's values, glDrawBuffer / glReadBuffer, transpose matrices, stroke text."""
import ctypes
import fnmatch
import importlib
import os

import pytest

import fixedgl
from fixedgl import GL, enums, state
from tests.harness import compare

VERSIONS = ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0", "2_1")

# State other branches hold, skipped in the sweep until they land (each deletes its line).
OTHER_BRANCHES = (
)
# GL_STENCIL_CLEAR_VALUE is glClearStencil's, here; GL_STENCIL_BITS the framebuffer's
MINE = {"GL_STENCIL_CLEAR_VALUE", "GL_STENCIL_BITS"}
# framebuffer-dependent (the harness' pbuffer has 8 stencil bits, fixedgl's headless context none)
FRAMEBUFFER = {"GL_STENCIL_BITS"}
# the driver's compressed formats (llvmpipe's S3TC, RGTC, ETC2...): fixedgl has no compressed
# textures, so it has none to list
DRIVER = {"GL_COMPRESSED_TEXTURE_FORMATS", "GL_NUM_COMPRESSED_TEXTURE_FORMATS"}
# PyOpenGL's size table gives 1 value where GL writes 4: Mesa writes past PyOpenGL's
# buffer and the reference process later dies of the corrupted heap
PYOPENGL_SIZE_WRONG = {"GL_CURRENT_SECONDARY_COLOR"}


def _skipped(name):
    return name in FRAMEBUFFER | DRIVER | PYOPENGL_SIZE_WRONG or (name not in MINE and any(fnmatch.fnmatchcase(name, p) for p in OTHER_BRANCHES))


def _gl21_names():
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    names = set()
    for v in VERSIONS:
        m = importlib.import_module(f"OpenGL.GL.VERSION.GL_{v}")
        names |= {n for n in dir(m) if n.startswith("GL_") and type(getattr(m, n)).__name__ == "IntConstant"}
    # PyOpenGL's glGet knows a value's size only for the pnames of its table: others
    # raise KeyError before GL sees them
    from OpenGL.raw.GL._glgets import _glget_size_mapping
    # one name per value, the table's first
    seen, out = set(), []
    for n in enums.GL:
        if n in names and enums.GL[n] not in seen and enums.GL[n] in _glget_size_mapping:
            seen.add(enums.GL[n])
            out.append(n)
    return out


pytest.importorskip("OpenGL")
NAMES = [n for n in _gl21_names() if not _skipped(n)]
CHUNKS = [NAMES[i:i + 120] for i in range(0, len(NAMES), 120)]


def sweep_scene(gl, names, getter):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    for n in names:
        getattr(gl, getter)(getattr(gl, n))
        gl.glGetError()


@pytest.mark.parametrize("getter", ["glGetFloatv", "glGetIntegerv", "glGetBooleanv", "glGetDoublev"])
@pytest.mark.parametrize("chunk", range(len(CHUNKS)))
def test_every_pname_as_mesa(reference, getter, chunk):
    """Every GL 1.0-2.1 enum as a glGet pname: Mesa's value, or its GL_INVALID_ENUM."""
    compare(reference, sweep_scene, names=CHUNKS[chunk], getter=getter)


def changed_state_scene(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)
    gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_FASTEST)
    gl.glHint(gl.GL_GENERATE_MIPMAP_HINT, gl.GL_NICEST)
    gl.glHint(gl.GL_LINE_SMOOTH, gl.GL_NICEST)           # not a hint target
    gl.glHint(gl.GL_POINT_SMOOTH_HINT, gl.GL_LINE)       # not a mode
    for h in ("GL_FOG_HINT", "GL_PERSPECTIVE_CORRECTION_HINT", "GL_GENERATE_MIPMAP_HINT", "GL_POINT_SMOOTH_HINT"):
        gl.glGetIntegerv(getattr(gl, h))
    gl.glDrawBuffer(gl.GL_FRONT)
    gl.glGetIntegerv(gl.GL_DRAW_BUFFER)
    gl.glDrawBuffer(gl.GL_BACK)
    gl.glDrawBuffer(gl.GL_AUX0)          # no aux buffers
    gl.glDrawBuffer(gl.GL_LINE)          # not a buffer
    gl.glReadBuffer(gl.GL_BACK)
    gl.glGetIntegerv(gl.GL_READ_BUFFER)
    gl.glReadBuffer(gl.GL_NONE)
    gl.glReadBuffer(gl.GL_FRONT_AND_BACK)
    gl.glGetIntegerv(gl.GL_READ_BUFFER)
    gl.glReadBuffer(gl.GL_FRONT)         # the harness reads the frame back
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadTransposeMatrixf([1, 0, 0, 0.25, 0, 1, 0, -0.5, 0, 0, 1, 0, 0, 0, 0, 1])
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glMultTransposeMatrixd([2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    gl.glGetFloatv(gl.GL_TRANSPOSE_MODELVIEW_MATRIX)
    gl.glGetIntegerv(gl.GL_TRANSPOSE_MODELVIEW_MATRIX)
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glGetBooleanv(gl.GL_EDGE_FLAG)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glGetIntegerv(gl.GL_FOG_HINT)
    gl.glEnd()
    gl.glGetError()


def test_changed_state_reads_back_as_mesa(reference):
    compare(reference, changed_state_scene)


def caps_scene(gl, names):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    for n in names:
        gl.glIsEnabled(getattr(gl, n))
        gl.glGetError()
    for n in ("GL_LIGHTING", "GL_DEPTH_TEST", "GL_DITHER", "GL_MULTISAMPLE", "GL_NORMALIZE"):
        gl.glDisable(getattr(gl, n))
        gl.glIsEnabled(getattr(gl, n))
        gl.glEnable(getattr(gl, n))
        gl.glIsEnabled(getattr(gl, n))
    # glEnable(GL_VERTEX_ARRAY), which Mesa takes as glEnableClientState, is the arrays branch's
    gl.glEnable(gl.GL_MODELVIEW_MATRIX)       # no capability
    gl.glIsEnabled(gl.GL_MODELVIEW_MATRIX)


def test_is_enabled_answers_every_capability(reference):
    compare(reference, caps_scene, names=[n for n in _gl21_names() if not _skipped(n)])


def test_undrawn_capabilities_raise_naming_the_feature():
    from tests.harness import run_fixedgl
    for cap, what in state.UNDRAWN_CAPS.items():
        def scene(gl, cap=cap):
            gl.glDisable(cap)
            with pytest.raises(fixedgl.NotSupported, match=what.replace("(", r"\(").replace(")", r"\)").replace("*", r"\*")):
                gl.glEnable(cap)
            assert not gl.glIsEnabled(cap)
        run_fixedgl(scene)
    assert GL.GL_DITHER not in state.UNDRAWN_CAPS


def rect_scene(gl):
    gl.glClearColor(0.1, 0.1, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor3f(1, 0.5, 0)
    gl.glRectf(-0.8, -0.8, -0.1, -0.2)
    gl.glColor3f(0, 1, 0.5)
    gl.glRectd(0.7, 0.9, 0.1, 0.3)          # reversed corners: clockwise
    gl.glColor3f(0.3, 0.3, 1)
    gl.glRectfv([0.2, -0.9], [0.9, -0.1])
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 128, 0, 128, -1, 1)
    gl.glColor3f(1, 1, 1)
    gl.glRecti(5, 70, 40, 120)
    gl.glRectsv([50, 60], [60, 64])
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glRectiv([70, 70], [120, 120])
    gl.glBegin(gl.GL_POINTS)
    gl.glRectf(0, 0, 1, 1)                   # inside glBegin: GL_INVALID_OPERATION at glEnd
    gl.glEnd()


def test_rect_as_mesa(reference):
    compare(reference, rect_scene)


def stroke_scene(gl, font, clip):
    gl.glClearColor(0.05, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 128, 0, 128, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(-20 if clip else 4, 90, 0)
    gl.glScalef(0.12, 0.12, 1)
    f = getattr(gl, font)
    gl.glColor3f(1, 1, 0)
    for c in b"Ag#":
        gl.glutStrokeCharacter(f, c)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glLoadIdentity()
    gl.glTranslatef(2, 40, 0)
    gl.glScalef(0.1, 0.1, 1)
    gl.glColor3f(0.5, 1, 1)
    gl.glutStrokeString(f, b"Hi,\nfixedgl")
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glutStrokeWidth(f, ord("W"))
    gl.glutStrokeLength(f, (ctypes.c_ubyte * 8)(*b"fixedgl"))
    gl.glutStrokeHeight(f)


@pytest.mark.parametrize("clip", [False, True])
@pytest.mark.parametrize("font", ["GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN"])
def test_stroke_text_as_freeglut(glut_reference, font, clip):
    compare(glut_reference, stroke_scene, font=font, clip=clip)


def test_glu_strings_as_libglu():
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from OpenGL import GLU as PGLU
    from fixedgl import GLU
    for code in [0, 0x0500, 0x0501, 0x0502, 0x0503, 0x0504, 0x0505, 100900, 100901, 100902, 100903, 100904]:
        assert GLU.gluErrorString(code) == PGLU.gluErrorString(code), code
    assert GLU.gluCheckExtension(b"GL_b", b"GL_a GL_b") and not GLU.gluCheckExtension(b"GL_", b"GL_a GL_b")
