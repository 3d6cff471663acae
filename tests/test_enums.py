"""Every constant in fixedgl/enums.py has PyOpenGL's value (or freeglut's, where
PyOpenGL's own table is known to be wrong), and the star imports give all three modules."""
import os
import re
from pathlib import Path

import pytest

from fixedgl import enums

# freeglut_ext.h's values where PyOpenGL 3.1.10's GLUT table differs: it gives 6
# (GLUT_KEY_F6's value) for the first three, 1 for GLUT_DIRECT_RENDERING and
# GLUT_FULL_SCREEN, and lacks the modifier keys.
FREEGLUT = {
    "GLUT_KEY_NUM_LOCK": 0x006D, "GLUT_KEY_BEGIN": 0x006E, "GLUT_KEY_DELETE": 0x006F,
    "GLUT_DIRECT_RENDERING": 0x01FE, "GLUT_FULL_SCREEN": 0x01FF,
    "GLUT_KEY_SHIFT_L": 0x0070, "GLUT_KEY_SHIFT_R": 0x0071, "GLUT_KEY_CTRL_L": 0x0072,
    "GLUT_KEY_CTRL_R": 0x0073, "GLUT_KEY_ALT_L": 0x0074, "GLUT_KEY_ALT_R": 0x0075,
}
# GLUT names PyOpenGL has from other GLUTs (Apple's), not in freeglut's headers: PyOpenGL's values.
NOT_FREEGLUT = {"GLUT_3_2_CORE_PROFILE", "GLUT_NO_RECOVERY"}
HEADERS = [Path("/usr/include/GL/freeglut_std.h"), Path("/usr/include/GL/freeglut_ext.h")]


@pytest.fixture(scope="module")
def pyopengl():
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    pytest.importorskip("OpenGL")
    from OpenGL import GL, GLU, GLUT
    from OpenGL.GL.MESA import pack_invert      # GL_PACK_INVERT_MESA, which Mesa's glPixelStore takes
    from OpenGL.GL.NV import fog_distance       # GL_NV_fog_distance, which Mesa exposes
    return GL, GLU, GLUT, pack_invert, fog_distance


def test_values_equal_pyopengl(pyopengl):
    mismatched, missing = [], []
    for name, value in enums.ENUMS.items():
        if name in FREEGLUT:
            continue
        for module in pyopengl:
            if hasattr(module, name):
                if int(getattr(module, name)) != value:
                    mismatched.append((name, hex(value), hex(int(getattr(module, name)))))
                break
        else:
            missing.append(name)
    assert not mismatched, mismatched
    # freeglut-only GLUT names PyOpenGL lacks are checked against freeglut's headers below
    missing = [n for n in missing if not n.startswith("GLUT_")]
    assert not missing, f"not in PyOpenGL: {missing}"


def test_freeglut_values():
    for name, value in FREEGLUT.items():
        assert enums.ENUMS[name] == value, name


def test_glut_values_equal_freeglut_headers():
    """Where freeglut's headers are installed (freeglut3-dev), every GLUT_ value is theirs."""
    if not all(h.exists() for h in HEADERS):
        pytest.skip("freeglut headers not installed")
    defined = {}
    for h in HEADERS:
        defined.update(re.findall(r"#define\s+(GLUT_\w+)\s+\(?\s*(0x[0-9A-Fa-f]+|\d+)\b", h.read_text()))
    glut = {k: v for k, v in enums.ENUMS.items() if k.startswith("GLUT_") and k not in NOT_FREEGLUT}
    assert not [k for k in glut if k not in defined]
    assert not [(k, v, defined[k]) for k, v in glut.items() if int(defined[k], 0) != v]


def test_pyopengl_still_differs_where_listed(pyopengl):
    """If PyOpenGL fixes its table, this list should shrink."""
    GLUT = pyopengl[2]
    differs = [n for n in FREEGLUT if not hasattr(GLUT, n) or int(getattr(GLUT, n)) != FREEGLUT[n]]
    assert differs == list(FREEGLUT)


def test_enum_arithmetic():
    from fixedgl import GL
    assert GL.GL_LIGHT0 == 0x4000
    assert GL.GL_LIGHT0 + 7 == GL.GL_LIGHT7
    assert GL.GL_TRIANGLES == 4 and GL.GL_POLYGON == 9
    assert GL.GL_INVALID_ENUM == 0x0500 and GL.GL_STACK_UNDERFLOW == 0x0504
    assert enums.GL_NAMES[0x0501] == "GL_INVALID_VALUE"


def test_star_imports():
    ns = {}
    exec("from fixedgl import *", ns)
    for name in ["glBegin", "glVertex3f", "glGetFloatv", "GL_LIGHT0", "GL_MODELVIEW_MATRIX",
                 "gluLookAt", "gluPerspective", "gluProject", "GLU_FILL",
                 "glutInit", "glutCreateWindow", "GLUT_RGBA", "GLUT_KEY_DELETE", "GLError"]:
        assert name in ns, name
    gl = {}
    exec("from fixedgl.GL import *", gl)
    assert "glBegin" in gl and "GL_LIGHT0" in gl and "gluLookAt" not in gl and "GLUT_RGBA" not in gl
    glu = {}
    exec("from fixedgl.GLU import *", glu)
    assert "gluLookAt" in glu and "glBegin" not in glu
    glut = {}
    exec("from fixedgl.GLUT import *", glut)
    assert "glutInit" in glut and "GLUT_DOUBLE" in glut and "glBegin" not in glut


def test_every_exported_constant_comes_from_the_table():
    """GLUT's font ids excepted: they are fixedgl.fonts' (pointers in freeglut and PyOpenGL)."""
    from fixedgl import GL, GLU, GLUT, fonts
    for name, value in fonts.FONTS.items():
        assert getattr(GLUT, name) == value and name in GLUT.__all__
    for module, prefix in ((GL, "GL_"), (GLU, "GLU_"), (GLUT, "GLUT_")):
        for name in module.__all__:
            if name.startswith(prefix) and name not in fonts.FONTS:
                assert getattr(module, name) == enums.ENUMS[name], name
