"""Textures against Mesa: objects and uploads, parameters, filters, wraps, the texture
environment for every base format, texgen, the texture matrix, lighting with
textures, queries and errors."""

import numpy as np
import pytest

from tests.harness import compare, perspective_view
from tests.test_lighting import sphere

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


# ---- filters and mipmaps ----------------------------------------------------------------

MIN_FILTERS = ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
               "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")


def perspective_floor(gl, s_rep=8.0):
    perspective_view(gl, (0.0, 1.2, 4.0), 60.0, 50.0, (0.1, 0.2, 0.3))
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, z in ((0, 0, -6, -20), (s_rep, 0, 6, -20), (s_rep, s_rep, 6, 4), (0, s_rep, -6, 4)):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, 0.0, z)
    gl.glEnd()


def mip_levels_scene(gl, min_filter, mag_filter):
    """Each level its own colour, uploaded level by level."""
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    size, level = 16, 0
    while size >= 1:
        img = pattern(size, size, 3, seed=level)
        img[..., level % 3] = 255
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGB, size, size, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        img.tobytes())
        size //= 2
        level += 1
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, mag_filter))
    gl.glEnable(gl.GL_TEXTURE_2D)
    perspective_floor(gl)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER)


@pytest.mark.parametrize("mag_filter", ("GL_NEAREST", "GL_LINEAR"))
@pytest.mark.parametrize("min_filter", MIN_FILTERS)
def test_filters_with_uploaded_levels(reference, min_filter, mag_filter):
    compare(reference, mip_levels_scene, min_filter=min_filter, mag_filter=mag_filter)


def generate_mipmap_scene(gl, min_filter):
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 32, 32, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    pattern(32, 32, 4).tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    gl.glEnable(gl.GL_TEXTURE_2D)
    perspective_floor(gl)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 3, gl.GL_TEXTURE_WIDTH)


@pytest.mark.parametrize("min_filter", MIN_FILTERS[2:])
def test_generate_mipmap(reference, min_filter):
    compare(reference, generate_mipmap_scene, min_filter=min_filter)


# ---- wraps -------------------------------------------------------------------------------

WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT")


def wrap_scene(gl, wrap_s, wrap_t, filt):
    ortho(gl)
    make_texture(gl, 4, 4, "GL_RGB", "GL_RGB", 3, filt=filt)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, getattr(gl, wrap_s))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, getattr(gl, wrap_t))
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (1.0, 0.8, 0.0, 1.0))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(1.0, 1.0, 1.0)
    quad(gl, -2.0, -2.0, 3.0, 3.0, colors=False)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S)
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)


@pytest.mark.parametrize("filt", ("GL_NEAREST", "GL_LINEAR"))
@pytest.mark.parametrize("wrap", WRAPS)
def test_wraps(reference, wrap, filt):
    compare(reference, wrap_scene, wrap_s=wrap, wrap_t=WRAPS[(WRAPS.index(wrap) + 1) % len(WRAPS)], filt=filt)


def clamp_mipmap_scene(gl):
    """GL_CLAMP with mipmaps on a floor repeated past [0, 1]: the LOD near the edges."""
    generate_mipmap_scene.__wrapped__ if False else None
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 16, 16, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    pattern(16, 16, 3).tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP)
    gl.glEnable(gl.GL_TEXTURE_2D)
    perspective_floor(gl, 1.5)


def test_clamp_with_mipmaps(reference):
    compare(reference, clamp_mipmap_scene)


# ---- texgen and the texture matrix ---------------------------------------------------------

def texgen_scene(gl, mode):
    perspective_view(gl, (0.5, 1.0, 3.5), 50.0, 20.0, (0.1, 0.2, 0.3))
    make_texture(gl, 8, 8, "GL_RGB", "GL_RGB", 3, filt="GL_LINEAR")
    coords = ("GL_S", "GL_T") if mode == "GL_SPHERE_MAP" else ("GL_S", "GL_T", "GL_R")
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    for i, c in enumerate(coords):
        gl.glTexGeni(getattr(gl, c), gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
        plane = [(0.5, 0.0, 0.2, 0.5), (0.0, 0.5, 0.3, 0.5), (0.2, 0.1, 0.5, 0.0)][i]
        gl.glTexGenfv(getattr(gl, c), gl.GL_OBJECT_PLANE, plane)
        gl.glTexGenfv(getattr(gl, c), gl.GL_EYE_PLANE, plane)
        gl.glEnable(getattr(gl, "GL_TEXTURE_GEN_" + c[3]))
    gl.glPopMatrix()
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    sphere(gl)
    gl.glGetTexGenfv(gl.GL_S, gl.GL_EYE_PLANE)
    gl.glGetTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE)
    gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE)
    gl.glIsEnabled(gl.GL_TEXTURE_GEN_S)


@pytest.mark.parametrize("mode", ("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_NORMAL_MAP",
                                  "GL_REFLECTION_MAP"))
def test_texgen(reference, mode):
    compare(reference, texgen_scene, mode=mode)


def texture_matrix_scene(gl, frame):
    ortho(gl)
    make_texture(gl, 8, 8, "GL_RGBA", "GL_RGBA", 4, filt="GL_LINEAR")
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glTranslatef(0.037 * frame, 0.011 * frame, 0.0)
    gl.glRotatef(7.0 * frame, 0.0, 0.0, 1.0)
    gl.glScalef(1.5, 1.5, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_TEXTURE_2D)
    quad(gl)
    gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)


@pytest.mark.parametrize("frame", (0, 3, 17))
def test_scrolling_texture_matrix(reference, frame):
    compare(reference, texture_matrix_scene, frame=frame)


# ---- unpack alignment, odd widths, non-power-of-two -----------------------------------------

def alignment_scene(gl, alignment, width, height):
    ortho(gl)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, alignment)
    stride = -(-width * 3 // alignment) * alignment
    raw = np.zeros((height, stride), np.uint8)
    raw[:, :width * 3] = pattern(width, height, 3).reshape(height, -1)
    raw[:, width * 3:] = 255            # padding that must not be read
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, width, height, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    raw.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    quad(gl, colors=False)
    gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)


@pytest.mark.parametrize("alignment, width, height", [(1, 5, 7), (4, 5, 7), (4, 13, 3), (1, 13, 3), (4, 10, 6)])
def test_unpack_alignment_and_npot(reference, alignment, width, height):
    compare(reference, alignment_scene, alignment=alignment, width=width, height=height)


def sub_image_scene(gl):
    ortho(gl)
    make_texture(gl, 8, 8, "GL_RGB", "GL_RGB", 3)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 3, 3, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                       np.full((2, 3, 3), 250, np.uint8).tobytes())
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 6, 6, 3, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"\0" * 27)
    gl.glGetError()
    gl.glEnable(gl.GL_TEXTURE_2D)
    quad(gl, colors=False)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)


def test_sub_image_and_get_image(reference):
    compare(reference, sub_image_scene)


def float_and_1d_scene(gl):
    ortho(gl)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, tex)
    data = np.linspace(0.0, 1.0, 8 * 3).astype(np.float32)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 8, 0, gl.GL_RGB, gl.GL_FLOAT, data)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_1D)
    quad(gl)
    gl.glIsEnabled(gl.GL_TEXTURE_1D)
    gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_1D)


def test_float_data_and_1d(reference):
    compare(reference, float_and_1d_scene)


def copy_scene(gl):
    ortho(gl)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-1.0, -1.0)
    gl.glVertex2f(0.0, -1.0)
    gl.glVertex2f(-1.0, 0.0)
    gl.glEnd()
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, 0, 64, 64, 0)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 60, 60, 8, 8)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(1.0, 1.0, 1.0)
    quad(gl, colors=False, r=0.5)


def test_copy_tex_image(reference):
    compare(reference, copy_scene)


# ---- objects, queries, errors ------------------------------------------------------------

def objects_scene(gl):
    ortho(gl)
    a, b = gl.glGenTextures(2)
    gl.glIsTexture(a)
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    gl.glIsTexture(a)
    gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)
    gl.glBindTexture(gl.GL_TEXTURE_1D, a)           # GL_INVALID_OPERATION: a is 2D
    gl.glGetError()
    gl.glDeleteTextures([a])
    gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)      # unbound by the delete
    gl.glIsTexture(a)
    gl.glBindTexture(gl.GL_TEXTURE_2D, b)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_LOD, -3.5)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, 4)
    for p in ("MIN_FILTER", "MAG_FILTER", "WRAP_S", "WRAP_T", "MIN_LOD", "MAX_LOD", "BASE_LEVEL", "MAX_LEVEL"):
        gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, getattr(gl, "GL_TEXTURE_" + p))
        gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, getattr(gl, "GL_TEXTURE_" + p))
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (2.0, -1.0, 0.5, 1.0))
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
    gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE)
    gl.glGetTexGenfv(gl.GL_T, gl.GL_EYE_PLANE)
    gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)
    gl.glIsEnabled(gl.GL_TEXTURE_2D)
    gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)
    gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)
    gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE)


def test_objects_and_queries(reference):
    compare(reference, objects_scene)


def errors_scene(gl):
    ortho(gl)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    T = gl.GL_TEXTURE_2D
    U = gl.GL_UNSIGNED_BYTE
    gl.glTexImage2D(T, 0, 99, 2, 2, 0, gl.GL_RGB, U, None)                  # bad internal format
    gl.glTexImage2D(T, 0, gl.GL_RGB, -1, 2, 0, gl.GL_RGB, U, None)          # negative size
    gl.glTexImage2D(T, 0, gl.GL_RGB, 32768, 2, 0, gl.GL_RGB, U, None)       # too large
    gl.glTexImage2D(T, -1, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, U, None)          # bad level
    gl.glTexImage2D(T, 20, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, U, None)
    gl.glTexImage2D(T, 0, gl.GL_RGB, 2, 2, 2, gl.GL_RGB, U, None)           # bad border
    gl.glTexImage2D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, U, None)   # bad target
    gl.glTexImage2D(T, 0, gl.GL_RGB, 2, 2, 0, 0x1234, U, None)              # bad format
    gl.glTexParameteri(T, gl.GL_TEXTURE_MIN_FILTER, gl.GL_REPEAT)
    gl.glTexParameteri(T, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameteri(T, 0x1234, gl.GL_REPEAT)
    gl.glTexParameteri(T, gl.GL_TEXTURE_WRAP_S, gl.GL_LINEAR)
    gl.glTexParameteri(T, gl.GL_TEXTURE_BASE_LEVEL, -1)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_LINEAR)
    gl.glTexEnvi(0x1234, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_NORMAL_MAP)
    gl.glTexGeni(0x1234, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 3)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, -1)
    gl.glTexSubImage2D(T, 0, 0, 0, 1, 1, gl.GL_RGB, U, b"\0\0\0\0")     # no image yet
    gl.glTexImage2D(T, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, U, None)
    gl.glTexSubImage2D(T, 0, 1, 1, 2, 2, gl.GL_RGB, U, b"\0" * 16)      # outside
    gl.glDeleteTextures([])
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glBindTexture(T, tex)
    gl.glTexParameteri(T, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTexImage2D(T, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, U, None)
    gl.glTexCoord2f(0.5, 0.5)
    gl.glEnd()
    gl.glGetError()
    gl.glGetTexParameteriv(T, gl.GL_TEXTURE_MIN_FILTER)


def test_errors(reference):
    compare(reference, errors_scene)


def test_short_data_is_refused():
    import fixedgl
    from fixedgl import GL, context
    from tests import harness
    harness.run_fixedgl(lambda gl: None)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
    with pytest.raises(ValueError, match="reads 33 bytes"):
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 3, 3, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, b"\0" * 27)
    with pytest.raises(fixedgl.Error, match="GL_COMBINE"):
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_COMBINE)
    assert context is not None


def test_untextured_programs_unchanged():
    """Without an enabled unit the generated GLSL is what it was before textures."""
    from fixedgl import programs
    key = programs.Key()
    vert, frag = programs.generate(key)
    assert "TEXTURE" not in vert and "v_tex" not in frag
