"""Textures against Mesa: objects and uploads, parameters, filters, wraps, the texture
environment for every base format, texgen, the texture matrix, lighting with
textures, queries and errors."""
import math

import numpy as np
import pytest

from tests.harness import compare, perspective_view

ENV_MODES = ("GL_REPLACE", "GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_ADD")
FORMATS = {  # internal format: (client format, components)
    "GL_ALPHA": ("GL_ALPHA", 1), "GL_LUMINANCE": ("GL_LUMINANCE", 1),
    "GL_LUMINANCE_ALPHA": ("GL_LUMINANCE_ALPHA", 2), "GL_INTENSITY": ("GL_LUMINANCE", 1),
    "GL_RGB": ("GL_RGB", 3), "GL_RGBA": ("GL_RGBA", 4),
}


def pattern(w, h, n, seed=1):
    """A deterministic image: smooth ramps plus a checker, (h, w, n) uint8."""
    y, x = np.mgrid[0:h, 0:w]
    chans = [(x * 255 // max(w - 1, 1)), (y * 255 // max(h - 1, 1)), ((x // 2 + y // 2) % 2) * 200 + 30,
             ((x + 2 * y) * 37 + seed * 11) % 256]
    return np.stack(chans[:n], -1).astype(np.uint8)


def make_texture(gl, w=8, h=8, internal="GL_RGBA", fmt="GL_RGBA", n=4, data=None, filt="GL_NEAREST"):
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    img = pattern(w, h, n) if data is None else data
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, internal) if isinstance(internal, str) else internal,
                    w, h, 0, getattr(gl, fmt), gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, filt))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, filt))
    return tex


def ortho(gl):
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def quad(gl, s0=0.0, t0=0.0, s1=1.0, t1=1.0, colors=True, z=0.0, r=0.9):
    gl.glBegin(gl.GL_QUADS)
    for (s, t, x, y, c) in ((s0, t0, -r, -r, (1.0, 0.5, 0.25, 0.75)), (s1, t0, r, -r, (0.25, 1.0, 0.5, 1.0)),
                            (s1, t1, r, r, (0.5, 0.25, 1.0, 0.5)), (s0, t1, -r, r, (1.0, 1.0, 1.0, 0.25))):
        if colors:
            gl.glColor4f(*c)
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


# ---- env modes x base formats --------------------------------------------------------

def env_scene(gl, env, internal):
    ortho(gl)
    fmt, n = FORMATS[internal]
    make_texture(gl, 8, 8, internal, fmt, n)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.9, 0.3, 0.6, 0.4))
    gl.glEnable(gl.GL_TEXTURE_2D)
    quad(gl)
    gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)
    gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR)


@pytest.mark.parametrize("internal", list(FORMATS))
@pytest.mark.parametrize("env", ENV_MODES)
def test_env_modes(reference, env, internal):
    compare(reference, env_scene, env=env, internal=internal)


def legacy_formats_scene(gl, internal, fmt, n):
    ortho(gl)
    make_texture(gl, 8, 8, internal, fmt, n)
    gl.glEnable(gl.GL_TEXTURE_2D)
    quad(gl)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_INTERNAL_FORMAT)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
    for p in ("RED", "GREEN", "BLUE", "ALPHA", "LUMINANCE", "INTENSITY"):
        gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, getattr(gl, f"GL_TEXTURE_{p}_SIZE"))


@pytest.mark.parametrize("internal, fmt, n", [
    (1, "GL_LUMINANCE", 1), (2, "GL_LUMINANCE_ALPHA", 2), (3, "GL_RGB", 3), (4, "GL_RGBA", 4),
    ("GL_RGB8", "GL_BGR", 3), ("GL_RGBA8", "GL_BGRA", 4), (3, "GL_LUMINANCE", 1), (4, "GL_ALPHA", 1),
    ("GL_LUMINANCE", "GL_RGB", 3), ("GL_ALPHA", "GL_RGBA", 4), ("GL_INTENSITY", "GL_RGBA", 4)])
def test_internal_and_client_formats(reference, internal, fmt, n):
    compare(reference, legacy_formats_scene, internal=internal, fmt=fmt, n=n)
