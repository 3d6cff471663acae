"""Wrong argument types raise at the call, as PyOpenGL's ctypes conversion does, and
change nothing: every generated and hand-written entry point is swept with each bad kind
of value, then a known frame is drawn and must match Mesa's (drawn without the sweep)."""
import ctypes
import importlib.util
import inspect
import math
import re
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from fixedgl import GL, GLU, args, context
from tests.harness import assert_images_match, assert_logs_match, run_fixedgl

_spec = importlib.util.spec_from_file_location(
    "_generate_api", Path(__file__).resolve().parent.parent / "scripts" / "generate_api.py")
gen = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(gen)

BAD_REAL = [None, "1", 1j, [1.0], (1.0, 2.0), np.zeros(2), object(), 10 ** 400]
BAD_INT = [None, "1", 1j, 1.5, np.float64(1.0), [1], object()]
BAD_VECTOR = [None, "abcd", ["1", 2, 3, 4], [1j, 0, 0, 0], [None, 0, 0, 0], [[1, 2], [3, 4]]]


def signatures():
    """(entry point, kinds): "i" integer, "f" float, "v" float array, for every checked call."""
    out = {}
    for name, _, params in gen.STATE_CALLS:
        p = params.split()
        if p:
            out[name] = ("i" if name in gen.INT_PARAMS else "f") * len(p)
    for prefix, _, head in gen.LIGHTING_CALLS:
        h = "i" * len(head.split())
        out.update({prefix + "f": h + "f", prefix + "i": h + "i", prefix + "fv": h + "v", prefix + "iv": h + "v"})
    out.update(args.GL_SIGNATURES)
    out.update({"glBegin": "i", "glEnable": "i", "glDisable": "i"})
    out.update({f"glRect{t}": "ffff" for t in "dfis"})
    return out


GLU_SIGNATURES = {"gluLookAt": "f" * 9, "gluPerspective": "ffff", "gluOrtho2D": "ffff", "gluPickMatrix": "ffff"}
FILL = {"i": 0, "f": 0.5, "v": [0.5, 0.5, 0.5, 0.5]}


def _n_params(fn):
    fn = getattr(fn, "__wrapped__", fn)
    return sum(1 for p in inspect.signature(fn).parameters.values()
               if p.kind == p.POSITIONAL_OR_KEYWORD and p.default is p.empty)


def bad_calls():
    """(name, args) of every call with one argument of a wrong type."""
    calls = []
    for module, table in ((GL, signatures()), (GLU, GLU_SIGNATURES)):
        for name, kinds in table.items():
            fn = getattr(module, name)
            extra = max(_n_params(fn) - len(kinds), 0)
            good = [FILL[k] for k in kinds] + [None] * extra
            for i, k in enumerate(kinds):
                for bad in {"i": BAD_INT, "f": BAD_REAL, "v": BAD_VECTOR}[k]:
                    calls.append((module, name, tuple(good[:i] + [bad] + good[i + 1:])))
    for name in dir(GL):
        m = re.fullmatch(r"gl(Vertex|Color|Normal|TexCoord)([1-4])(b|d|f|i|s|ub|ui|us)v", name)
        if m:
            n = int(m.group(2))
            for bad in (None, [0.5] * (n + 1), [0.5] * (n - 1), 0.5):
                calls.append((GL, name, (bad,)))
    for name in ("glLoadMatrixf", "glMultMatrixf", "glLoadMatrixd", "glMultMatrixd",
                 "glLoadTransposeMatrixf", "glMultTransposeMatrixf"):
        for bad in (None, [1.0] * 15, [1.0] * 17, ["1"] * 16, [None] * 16):
            calls.append((GL, name, (bad,)))
    return calls


def sweep():
    """Every bad call raises TypeError or ValueError (BadArgument is both a TypeError and
    ctypes.ArgumentError, as PyOpenGL's)."""
    calls = bad_calls()
    for module, name, a in calls:
        try:
            getattr(module, name)(*a)
        except (TypeError, ValueError, OverflowError):
            pass
        else:
            raise AssertionError(f"{name}{a!r} was accepted")
    GL.glGetError()       # nothing set an error code either: checked by the log below
    return len(calls)


def known_frame(gl, sweep_first=False):
    """A lit, coloured, textured-free scene with state set before the sweep and queried after."""
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 2.0, 3.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(50.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(1.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    if sweep_first:
        sweep()
    for p in ("GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_VIEWPORT", "GL_COLOR_CLEAR_VALUE",
              "GL_MATRIX_MODE", "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS",
              "GL_DEPTH_RANGE", "GL_POINT_SIZE", "GL_LINE_WIDTH", "GL_SHADE_MODEL", "GL_BLEND",
              "GL_CULL_FACE", "GL_FOG", "GL_TEXTURE_2D", "GL_ALPHA_TEST", "GL_STENCIL_TEST"):
        gl.glGetFloatv(getattr(gl, p))
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION)
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_QUADS)
    for color, normal, quad in (((1, 0, 0), (0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
                                ((0, 1, 0), (0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
                                ((0, 0, 1), (1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)])):
        gl.glColor3f(*color)
        gl.glNormal3f(*normal)
        for v in quad:
            gl.glVertex3f(*v)
    gl.glEnd()
    gl.glGetError()


def test_every_bad_call_is_swept():
    """The sweep covers the generated calls, the hand-written ones and GLU's camera calls."""
    names = {name for _, name, _ in bad_calls()}
    for must in ("glTranslatef", "glViewport", "glClearColor", "glFrustum", "glOrtho", "glLightfv",
                 "glMaterialf", "glEnable", "glBegin", "glBlendFunc", "glTexParameterf", "glFogfv",
                 "gluLookAt", "gluPerspective", "glVertex3fv", "glColor4ubv", "glLoadMatrixf", "glGetFloatv"):
        assert must in names
    assert len(bad_calls()) > 2000


def test_bad_types_change_nothing_and_the_frame_matches_mesa(reference):
    ref_img, ref_log = reference.run(known_frame, sweep_first=False)
    img, log = run_fixedgl(lambda gl: known_frame(gl, sweep_first=True))
    assert_logs_match(log, ref_log)
    assert_images_match(img, ref_img)


@pytest.fixture
def ctx():
    c = context.create_headless(16, 16)
    yield c
    c.release()


@pytest.mark.parametrize("call", [
    lambda: GL.glTranslatef(None, 0, 0), lambda: GL.glRotatef("30", 0, 0, 1),
    lambda: GLU.gluLookAt(None, 0, 5, 0, 0, 0, 0, 1, 0), lambda: GLU.gluPerspective(None, 1, 1, 10),
    lambda: GL.glViewport(0, 0, 1.5, 8), lambda: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, "2"),
])
def test_bad_argument_is_both_type_error_and_ctypes_argument_error(ctx, call):
    before = GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX).copy()
    with pytest.raises(args.BadArgument) as e:
        call()
    assert isinstance(e.value, TypeError) and isinstance(e.value, ctypes.ArgumentError)
    assert np.array_equal(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), before)


def test_vertex_vector_of_wrong_length_raises_value_error(ctx):
    with pytest.raises(ValueError, match="glVertex3fv: expected 3 values, got 5"):
        GL.glVertex3fv([1, 2, 3, 4, 5])
    GL.glBegin(GL.GL_POINTS)
    with pytest.raises(ValueError):
        GL.glVertex3fv([1, 2])
    assert ctx.state.rec.count() == 0
    GL.glEnd()


def accepted_types_scene(gl):
    """Ints, floats, bools, numpy scalars, Fraction and ctypes floats are all taken."""
    gl.glClearColor(np.float32(0.25), True, Fraction(1, 2), np.float64(1.0))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glViewport(np.int64(0), np.int32(0), 128, True + 127)
    gl.glMatrixMode(np.uint32(gl.GL_MODELVIEW))
    gl.glLoadIdentity()
    gl.glTranslatef(np.float32(0.1), False, ctypes.c_float(-0.5))
    gl.glRotatef(np.int16(30), 0, 0, np.float64(1))
    gl.glScalef(Fraction(3, 4), 0.75, 1)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glGetFloatv(gl.GL_VIEWPORT)
    gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    gl.glColor3f(np.float32(1.0), True, 0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(np.float32(-0.5), -0.5, 0)
    gl.glVertex3fv(np.array([0.5, -0.5, 0.0], np.float32))
    gl.glVertex3fv((0, np.float64(0.5), 0))
    gl.glEnd()


def test_accepted_types_match_mesa(reference):
    from tests.harness import compare
    compare(reference, accepted_types_scene)


def test_gluLookAt_with_nan_is_still_taken(ctx):
    GLU.gluLookAt(math.nan, 0, 5, 0, 0, 0, 0, 1, 0)      # a number: no type error (Mesa: NaN column)
    assert np.isnan(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)).any()
