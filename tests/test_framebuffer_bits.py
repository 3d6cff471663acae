"""The framebuffer a GLUT window gets, as real freeglut on Mesa (Xvfb) reports it: no
alpha without GLUT_ALPHA (alpha reads back 255, GL_ALPHA_BITS 0), alpha with it."""
import os
import subprocess
import sys

import numpy as np
import pytest

from fixedgl import GL, GLUT, freeglut

MODES = {"rgb": ("GLUT_RGB", "GLUT_DOUBLE", "GLUT_DEPTH"),
         "rgba_alpha": ("GLUT_RGBA", "GLUT_ALPHA", "GLUT_DOUBLE", "GLUT_DEPTH"),
         "single": ("GLUT_RGB", "GLUT_SINGLE", "GLUT_DEPTH"),
         "stencil": ("GLUT_RGB", "GLUT_DOUBLE", "GLUT_DEPTH", "GLUT_STENCIL")}
GL_QUERIES = ("GL_RED_BITS", "GL_GREEN_BITS", "GL_BLUE_BITS", "GL_ALPHA_BITS", "GL_STENCIL_BITS",
              "GL_DOUBLEBUFFER")
GLUT_QUERIES = ("GLUT_WINDOW_BUFFER_SIZE", "GLUT_WINDOW_ALPHA_SIZE", "GLUT_WINDOW_STENCIL_SIZE",
                "GLUT_WINDOW_DOUBLEBUFFER")

PROGRAM = '''
import sys, json
from OpenGL.GLUT import *
from OpenGL.GL import *
import OpenGL.GL as G, OpenGL.GLUT as U
glutInit([b"ref"])
out = {}
for name, flags in json.loads(sys.argv[1]).items():
    mode = 0
    for f in flags:
        mode |= getattr(U, f)
    glutInitDisplayMode(mode)
    glutInitWindowSize(16, 16)
    w = glutCreateWindow(b"bits")
    glClearColor(0.2, 0.4, 0.6, 0.5)
    glClear(GL_COLOR_BUFFER_BIT)
    px = list(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE))
    out[name] = ([int(glGetIntegerv(getattr(G, q))) for q in json.loads(sys.argv[2])],
                 [glutGet(getattr(U, q)) for q in json.loads(sys.argv[3])], px)
    glutDestroyWindow(w)
print(json.dumps(out))
'''


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="freeglut needs an X display (Xvfb)")
def test_window_bits_and_alpha_as_freeglut():
    import json
    r = subprocess.run([sys.executable, "-c", PROGRAM, json.dumps(MODES), json.dumps(GL_QUERIES),
                        json.dumps(GLUT_QUERIES)], capture_output=True, text=True,
                       env={**os.environ, "PYOPENGL_PLATFORM": "glx"})
    assert r.returncode == 0, r.stderr
    ref = json.loads(r.stdout)
    freeglut.reset()
    freeglut.configure(headless=True)
    try:
        ours = {}
        GLUT.glutInit()
        for name, flags in MODES.items():
            mode = 0
            for f in flags:
                mode |= getattr(GLUT, f)
            GLUT.glutInitDisplayMode(mode)
            GLUT.glutInitWindowSize(16, 16)
            w = GLUT.glutCreateWindow(b"bits")
            GL.glClearColor(0.2, 0.4, 0.6, 0.5)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            px = list(GL.glReadPixels(0, 0, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE))
            ours[name] = [[int(GL.glGetIntegerv(getattr(GL, q))) for q in GL_QUERIES],
                          [GLUT.glutGet(getattr(GLUT, q)) for q in GLUT_QUERIES], px]
            GLUT.glutDestroyWindow(w)
    finally:
        freeglut.reset()
    assert ours == ref
    assert ref["rgb"][2][3] == 255 and ref["rgba_alpha"][2][3] == 128


@pytest.mark.xfail(reason="Mesa's Xvfb GLX visuals have a 32-bit depth buffer without GLUT_STENCIL and "
                          "none without GLUT_DEPTH; fixedgl's framebuffers always have 24 bits",
                   strict=True)
def test_depth_bits_as_freeglut():
    freeglut.reset()
    freeglut.configure(headless=True)
    try:
        GLUT.glutInit()
        GLUT.glutInitDisplayMode(GLUT.GLUT_RGB | GLUT.GLUT_DEPTH)
        GLUT.glutCreateWindow(b"depth")
        assert GL.glGetIntegerv(GL.GL_DEPTH_BITS) == 32
    finally:
        freeglut.reset()


def test_rgb_window_blends_with_destination_alpha_one():
    """GL_DST_ALPHA on an RGB window is 1, as Mesa's RGB visual gives it."""
    freeglut.reset()
    freeglut.configure(headless=True)
    try:
        GLUT.glutInit()
        GLUT.glutInitDisplayMode(GLUT.GLUT_RGB)
        GLUT.glutInitWindowSize(8, 8)
        GLUT.glutCreateWindow(b"blend")
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_DST_ALPHA, GL.GL_ZERO)
        GL.glColor4f(1.0, 0.5, 0.25, 0.3)
        GL.glRectf(-1, -1, 1, 1)
        px = np.frombuffer(GL.glReadPixels(4, 4, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8)
        assert px.tolist() == [255, 128, 64, 255]
    finally:
        freeglut.reset()
