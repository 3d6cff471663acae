"""Textures against Mesa, continued: gluBuild*Mipmaps and gluScaleImage (libGLU's),
glReadPixels with the pack state, glMultiTexCoord, 1D copies, residency and priorities,
textures in display lists, textured GLUT and GLU shapes, separate specular and fog
with a texture."""
import ctypes

import numpy as np
import pytest

from tests.harness import compare
from tests.test_textures import ortho, pattern, perspective_floor, quad

# ---- gluBuild2DMipmaps, gluBuild1DMipmaps, gluBuild2DMipmapLevels ------------------------

MIP_FILTERS = ("GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST", "GL_NEAREST_MIPMAP_LINEAR",
               "GL_LINEAR_MIPMAP_LINEAR")


def glu_mipmaps_scene(gl, w, h, n, min_filter, alignment):
    fmt = {1: gl.GL_LUMINANCE, 3: gl.GL_RGB, 4: gl.GL_RGBA}[n]
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, alignment)
    img = pattern(w, h, n, seed=3)
    stride = -(-w * n // alignment) * alignment
    data = np.zeros((h, stride), np.uint8)
    data[:, :w * n] = img.reshape(h, w * n)
    gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, n, w, h, fmt, gl.GL_UNSIGNED_BYTE, data.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    gl.glEnable(gl.GL_TEXTURE_2D)
    perspective_floor(gl)
    for level in range(8):
        gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, gl.GL_TEXTURE_WIDTH)
        gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, gl.GL_TEXTURE_HEIGHT)
    gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)


@pytest.mark.parametrize("min_filter", MIP_FILTERS)
@pytest.mark.parametrize("w, h, n, alignment", [(16, 16, 3, 4), (32, 8, 4, 4), (13, 7, 3, 4), (13, 7, 3, 1),
                                                (20, 30, 4, 4), (9, 9, 1, 1)])
def test_glu_build_2d_mipmaps(reference, w, h, n, min_filter, alignment):
    compare(reference, glu_mipmaps_scene, w=w, h=h, n=n, min_filter=min_filter, alignment=alignment)


def glu_codes_scene(gl):
    ortho(gl)
    T, U = gl.GL_TEXTURE_2D, gl.GL_UNSIGNED_BYTE
    data = bytes(64)
    gl.gluBuild2DMipmaps(T, 3, 0, 4, gl.GL_RGB, U, data)                 # GLU_INVALID_VALUE
    gl.gluBuild2DMipmaps(T, 3, 4, 4, 0x1234, U, data)                    # GLU_INVALID_ENUM
    gl.gluBuild2DMipmaps(T, 3, 4, 4, gl.GL_RGB, 0x1234, data)
    gl.gluBuild2DMipmaps(T, 3, 2, 2, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_4_4_4_4, data)  # GLU_INVALID_OPERATION
    gl.gluBuild2DMipmaps(T, 3, 2, 2, gl.GL_STENCIL_INDEX, U, data)
    gl.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, 3, -1, gl.GL_RGB, U, data)
    gl.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, 3, 4, 0x1234, U, data)
    gl.gluBuild2DMipmapLevels(T, 3, 4, 4, gl.GL_RGB, U, 0, 1, 0, data)   # base > max
    gl.gluBuild2DMipmapLevels(T, 3, 4, 4, gl.GL_RGB, U, 0, 0, 5, data)   # max past the levels
    gl.gluBuild2DMipmapLevels(T, 3, 4, 4, gl.GL_RGB, U, 2, 1, 3, data)   # base < level
    gl.gluBuild2DMipmapLevels(T, 3, 4, 4, 0x1234, U, 0, 0, 2, data)
    out = ctypes.create_string_buffer(64)
    gl.gluScaleImage(gl.GL_RGB, 2, 2, U, data, -1, 2, U, out)            # GLU_INVALID_VALUE
    gl.gluScaleImage(0x1234, 2, 2, U, data, 2, 2, U, out)                # GLU_INVALID_ENUM
    gl.gluScaleImage(gl.GL_RGB, 2, 2, U, data, 2, 2, gl.GL_UNSIGNED_SHORT_4_4_4_4, out)
    gl.gluScaleImage(gl.GL_RGB, 0, 2, U, data, 2, 2, U, out)             # 0: nothing done
    gl.glGetError()


def test_glu_return_codes(reference):
    compare(reference, glu_codes_scene)


def glu_1d_and_levels_scene(gl, which, w=37, filt="GL_LINEAR_MIPMAP_LINEAR"):
    ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    tex = gl.glGenTextures(1)
    if which == "1d":
        gl.glBindTexture(gl.GL_TEXTURE_1D, tex)
        row = pattern(w, 1, 3, seed=5)
        gl.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, gl.GL_RGB, w, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, row.tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, filt))
        gl.glEnable(gl.GL_TEXTURE_1D)
        for k, r in enumerate((0.9, 0.5, 0.2, 0.08)):      # ever smaller quads: ever higher LODs
            gl.glPushMatrix()
            gl.glTranslatef(-0.6 + 0.5 * k, 0.0, 0.0)
            quad(gl, 0.0, 0.0, 1.0, 1.0, colors=False, r=r * 0.5)
            gl.glPopMatrix()
        for level in range(7):
            gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_1D, level, gl.GL_TEXTURE_WIDTH)
    else:
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        img = pattern(16, 16, 4, seed=2)
        gl.gluBuild2DMipmapLevels(gl.GL_TEXTURE_2D, gl.GL_RGBA, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                  0, 1, 3, img.tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, 1)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, 3)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        perspective_floor(gl)
        for level in range(6):
            gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, gl.GL_TEXTURE_WIDTH)


@pytest.mark.parametrize("w, filt", [(32, "GL_NEAREST_MIPMAP_NEAREST"), (37, "GL_LINEAR"),
                                     (37, "GL_LINEAR_MIPMAP_LINEAR"), (5, "GL_NEAREST_MIPMAP_LINEAR")])
def test_glu_build_1d_mipmaps(reference, w, filt):
    compare(reference, glu_1d_and_levels_scene, which="1d", w=w, filt=filt)


def test_glu_build_2d_mipmap_levels(reference):
    compare(reference, glu_1d_and_levels_scene, which="levels")


def test_glu_scale_image_writes_what_mipmap_computes():
    """GLU.gluScaleImage is mipmap.glu_scale_image (byte for byte against libGLU in
    tests/test_mipmap.py) with the context's pixel store; without dataOut it returns bytes."""
    from fixedgl import GL, GLU, mipmap
    from tests import harness
    harness.run_fixedgl(lambda gl: None)
    img = pattern(5, 3, 3).tobytes()
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
    out = bytearray(64)
    assert GLU.gluScaleImage(GL.GL_RGB, 5, 3, GL.GL_UNSIGNED_BYTE, img, 7, 2, GL.GL_UNSIGNED_BYTE, out) == 0
    from fixedgl.pixels import PixelStore
    store = PixelStore()
    store.set(GL.GL_UNPACK_ALIGNMENT, 1)
    want = bytearray(64)
    mipmap.glu_scale_image(GL.GL_RGB, 5, 3, GL.GL_UNSIGNED_BYTE, img, 7, 2, GL.GL_UNSIGNED_BYTE, store, want)
    assert out == want
    assert GLU.gluScaleImage(GL.GL_RGB, 5, 3, GL.GL_UNSIGNED_BYTE, img, 7, 2, GL.GL_UNSIGNED_BYTE) == bytes(want[:24 + 21])
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)


# ---- glReadPixels with the pack state ---------------------------------------------------

def points_scene(gl):
    ortho(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 128, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_POINTS)
    for y in range(6):
        for x in range(9):
            gl.glColor4ub(27 * x + 7, 40 * y + 3, 90 + 13 * x + y, 255 - 25 * x - 9 * y)
            gl.glVertex2f(x + 0.5, y + 0.5)
    gl.glEnd()


def read_pack_scene(gl, fmt, type_, layout):
    from fixedgl import pixels
    points_scene(gl)
    alignment, row_length, skip_pixels, skip_rows = layout
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, alignment)
    gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, row_length)
    gl.glPixelStorei(gl.GL_PACK_SKIP_PIXELS, skip_pixels)
    gl.glPixelStorei(gl.GL_PACK_SKIP_ROWS, skip_rows)
    f, t = getattr(gl, fmt), getattr(gl, type_)
    for w, h in ((5, 3), (7, 4), (1, 2)):
        store = pixels.PixelStore()
        for pname, v in ((gl.GL_PACK_ALIGNMENT, alignment), (gl.GL_PACK_ROW_LENGTH, row_length),
                         (gl.GL_PACK_SKIP_PIXELS, skip_pixels), (gl.GL_PACK_SKIP_ROWS, skip_rows)):
            store.set(int(pname), v)
        size = pixels.image_size(w, h, int(f), int(t), store, pack=True) + 8
        dtype = np.uint8 if type_ == "GL_UNSIGNED_BYTE" else np.float32
        arr = np.full(-(-size // np.dtype(dtype).itemsize), 7, dtype)
        got = gl.glReadPixels(1, 1, w, h, f, t, arr)
        gl.log.append(("pixels", bytes(np.asarray(got).tobytes())))
    gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)
    for pname in (gl.GL_PACK_ROW_LENGTH, gl.GL_PACK_SKIP_PIXELS, gl.GL_PACK_SKIP_ROWS):
        gl.glPixelStorei(pname, 0)               # else GL writes past PyOpenGL's own array
    gl.glReadPixels(0, 0, 3, 2, f, t)            # PyOpenGL's own array: alignment set to 1
    gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)
    gl.glGetIntegerv(gl.GL_PACK_ROW_LENGTH)


@pytest.mark.parametrize("layout", [(4, 0, 0, 0), (1, 0, 0, 0), (8, 0, 0, 0), (2, 11, 0, 0), (4, 0, 3, 2),
                                    (1, 9, 2, 1)], ids=str)
@pytest.mark.parametrize("type_", ["GL_UNSIGNED_BYTE", "GL_FLOAT"])
@pytest.mark.parametrize("fmt", ["GL_RGB", "GL_RGBA", "GL_BGR", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA"])
def test_read_pixels_pack_state(reference, fmt, type_, layout):
    compare(reference, read_pack_scene, fmt=fmt, type_=type_, layout=layout)


# ---- glMultiTexCoord, 1D copies, residency and priorities --------------------------------

MULTI_FORMS = [f"glMultiTexCoord{n}{t}{v}" for n in (1, 2, 3, 4) for t in "dfis" for v in ("", "v")]


def multitexcoord_scene(gl):
    """Every glMultiTexCoord form on unit 0, one small quad each (integer forms draw
    whole-texel coordinates: the repeat wraps them onto texel 0)."""
    ortho(gl)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, pattern(4, 4, 3).tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(0.25, 0.25, 1.0)        # integer coordinates land on texel centres' grid
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for k, name in enumerate(MULTI_FORMS):
        n = int(name[15])
        fn = getattr(gl, name)
        x, y = -0.95 + (k % 8) * 0.24, -0.95 + (k // 8) * 0.48
        gl.glBegin(gl.GL_QUADS)
        for c, (dx, dy) in enumerate(((0, 0), (0.2, 0), (0.2, 0.4), (0, 0.4))):
            vals = [(c + k) % 4, (c * 3 + k) % 4, 0, 1][:n]
            if name.endswith("v"):
                fn(gl.GL_TEXTURE0, vals)
            else:
                fn(gl.GL_TEXTURE0, *vals)
            gl.glVertex2f(x + dx, y + dy)
        gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)


def test_multitexcoord_unit0(reference):
    compare(reference, multitexcoord_scene)


def test_multitexcoord_other_units_raise():
    import fixedgl
    from fixedgl import GL
    from tests import harness
    harness.run_fixedgl(lambda gl: None)
    with pytest.raises(fixedgl.Error, match="GL_TEXTURE0"):
        GL.glMultiTexCoord2f(GL.GL_TEXTURE1, 0.5, 0.5)
    with pytest.raises(fixedgl.Error, match="GL_TEXTURE0"):
        GL.glMultiTexCoord3iv(GL.GL_TEXTURE0 + 1, (1, 2, 3))


def copy_1d_scene(gl):
    ortho(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glVertex2f(-1.0, -1.0)
    gl.glColor3f(0.0, 0.5, 1.0)
    gl.glVertex2f(0.0, -1.0)
    gl.glVertex2f(-1.0, 0.0)
    gl.glEnd()
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, tex)
    gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 0, 2, 64, 0)
    gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 40, 60, 60, 8)
    gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 60, 0, 0, 8)      # past the image: GL_INVALID_VALUE
    gl.glGetError()
    gl.glCopyTexImage1D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, 0, 8, 0)  # GL_INVALID_ENUM
    gl.glGetError()
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glColor3f(1.0, 1.0, 1.0)
    quad(gl, colors=False, r=0.5)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_1D, 0, gl.GL_TEXTURE_WIDTH)


def test_copy_tex_image_1d(reference):
    compare(reference, copy_1d_scene)


def residency_scene(gl):
    ortho(gl)
    a, b, c = gl.glGenTextures(3)
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(16))
    gl.glAreTexturesResident([a, b])
    gl.glAreTexturesResident([a, 999])            # GL_INVALID_VALUE
    gl.glAreTexturesResident([0])
    gl.glPrioritizeTextures(3, [a, b, 999], [0.25, 2.0, 0.5])
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_RESIDENT)
    gl.glBindTexture(gl.GL_TEXTURE_2D, b)
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY)
    gl.glBindTexture(gl.GL_TEXTURE_2D, c)
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY)
    gl.glPrioritizeTextures(-1, [a], [0.5])       # GL_INVALID_VALUE
    gl.glBegin(gl.GL_POINTS)
    gl.glPrioritizeTextures(1, [a], [0.5])        # GL_INVALID_OPERATION
    gl.glEnd()
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY)


def test_residency_and_priorities(reference):
    compare(reference, residency_scene)


# ---- textures in display lists ----------------------------------------------------------

def list_scene(gl, mode):
    """A list that binds, fills (with the unpack state of compile time), sets the env and
    draws; the pixel store and the client data change before it runs."""
    ortho(gl)
    a, b = gl.glGenTextures(2)
    w, h = 5, 3
    img = pattern(8, h, 3, seed=4)          # rows of 8 pixels: GL_UNPACK_ROW_LENGTH 8
    data = bytearray(img.tobytes())
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 8)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 2)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, getattr(gl, mode))
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, w, h, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(range(60, 90)))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    # one colour per quad: Mesa's list replay splits a smooth quad along the other
    # diagonal than its immediate mode (fixedgl's lists draw the immediate mode's split)
    gl.glColor4f(0.9, 0.7, 0.5, 1.0)
    quad(gl, 0.0, 0.0, 1.0, 1.0, colors=False, r=0.45)
    gl.glBindTexture(gl.GL_TEXTURE_2D, b)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 2, 2, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE,
                    bytes([20, 0, 0, 0, 0, 0, 0, 0, 0, 0, 200, 250, 0, 0, 0, 0, 0, 0, 0, 0]))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glPushMatrix()
    gl.glTranslatef(0.5, 0.5, 0.0)
    quad(gl, 0.0, 0.0, 1.0, 1.0, colors=False, r=0.3)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    data[:] = bytes(len(data))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glTranslatef(-0.4, -0.4, 0.0)
    gl.glCallList(lst)
    gl.glTranslatef(0.1, 0.1, 0.0)
    gl.glCallList(lst)
    gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)
    gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)
    gl.glIsEnabled(gl.GL_TEXTURE_2D)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_textures_in_display_lists(reference, mode):
    compare(reference, list_scene, mode=mode)



# ---- textured shapes, separate specular, GL_CLAMP with mixed filters, fog ------------------

def checker_texture(gl, n=16, filt="GL_LINEAR", mipmaps=False):
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    img = pattern(n, n, 3, seed=6)
    img[((np.arange(n)[:, None] // 4 + np.arange(n)[None, :] // 4) % 2).astype(bool)] //= 3
    if mipmaps:
        gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, 3, n, n, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img.tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    else:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, n, n, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img.tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, filt))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, filt))
    gl.glEnable(gl.GL_TEXTURE_2D)
    return tex


def lights(gl, separate=False):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.8, 0.7, 0.6, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 24.0)
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)


def teapot_scene(gl, separate, env):
    from tests.harness import perspective_view
    perspective_view(gl, (2.2, 2.6, 5.0), 36.0, 20.0, (0.1, 0.12, 0.15))
    lights(gl, separate)
    checker_texture(gl, 32, mipmaps=True)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glutSolidTeapot(1.0)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL)


@pytest.mark.parametrize("separate, env", [(False, "GL_MODULATE"), (True, "GL_MODULATE"), (False, "GL_REPLACE"),
                                           (True, "GL_DECAL")])
def test_lit_textured_teapot(glut_reference, separate, env):
    from tests.test_shapes import sync_teapot
    sync_teapot(glut_reference, "glutSolidTeapot", 1.0)
    compare(glut_reference, teapot_scene, separate=separate, env=env)


def quadric_scene(gl, shape, lit, orientation):
    from tests.harness import perspective_view
    perspective_view(gl, (0.5, 1.8, 4.5), 40.0, 20.0, (0.1, 0.12, 0.15))
    if lit:
        lights(gl)
    else:
        gl.glColor3f(0.9, 0.85, 0.8)
    checker_texture(gl, 16)
    q = gl.gluNewQuadric()
    gl.gluQuadricTexture(q, gl.GL_TRUE)
    gl.gluQuadricOrientation(q, getattr(gl, orientation))
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    if shape == "sphere":
        gl.gluSphere(q, 1.2, 20, 14)
    elif shape == "cylinder":
        gl.glTranslatef(0.0, 0.0, -0.8)
        gl.gluCylinder(q, 1.0, 0.5, 1.6, 18, 4)
    elif shape == "disk":
        gl.gluDisk(q, 0.3, 1.3, 20, 3)
    else:
        gl.gluPartialDisk(q, 0.2, 1.3, 16, 3, 30.0, 250.0)
    gl.gluDeleteQuadric(q)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)


@pytest.mark.parametrize("orientation", ["GLU_OUTSIDE", "GLU_INSIDE"])
@pytest.mark.parametrize("lit", [False, True])
@pytest.mark.parametrize("shape", ["sphere", "cylinder", "disk", "partial_disk"])
def test_textured_quadrics(reference, shape, lit, orientation):
    compare(reference, quadric_scene, shape=shape, lit=lit, orientation=orientation)


def separate_specular_scene(gl, separate, env):
    from tests.harness import perspective_view
    perspective_view(gl, (0.0, 1.5, 4.0), 45.0, 20.0, (0.0, 0.0, 0.0))
    lights(gl, separate)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 2.0, 1.0, 1.0))
    checker_texture(gl, 8, "GL_NEAREST")
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    n = 12
    for i in range(n):
        for j in range(n):
            for di, dj in ((0, 0), (0, 1), (1, 1), (1, 0)):
                u, v = (i + di) / n, (j + dj) / n
                gl.glTexCoord2f(u, v)
                gl.glVertex3f(-2.0 + 4.0 * u, 0.0, -2.0 + 4.0 * v)
    gl.glEnd()


@pytest.mark.parametrize("env", ["GL_MODULATE", "GL_REPLACE", "GL_ADD", "GL_BLEND"])
@pytest.mark.parametrize("separate", [False, True])
def test_separate_specular_with_texture(reference, separate, env):
    compare(reference, separate_specular_scene, separate=separate, env=env)


def clamp_mixed_scene(gl, min_filter, mag_filter, minify):
    ortho(gl)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    n = 64 if minify else 4
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, n, n, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    pattern(n, n, 3).tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, mag_filter))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP)
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (1.0, 0.8, 0.0, 1.0))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(1.0, 1.0, 1.0)
    quad(gl, -2.0, -2.0, 3.0, 3.0, colors=False)


@pytest.mark.parametrize("minify", [False, True])
@pytest.mark.parametrize("min_filter, mag_filter", [("GL_NEAREST", "GL_LINEAR"), ("GL_LINEAR", "GL_NEAREST")])
def test_clamp_with_mixed_filters(reference, min_filter, mag_filter, minify):
    compare(reference, clamp_mixed_scene, min_filter=min_filter, mag_filter=mag_filter, minify=minify)


def fog_texture_scene(gl, fog_mode, env):
    from tests.harness import perspective_view
    perspective_view(gl, (0.0, 1.2, 4.0), 60.0, 50.0, (0.1, 0.2, 0.3))
    checker_texture(gl, 16, mipmaps=True)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, fog_mode))
    gl.glFogfv(gl.GL_FOG_COLOR, (0.6, 0.3, 0.9, 1.0))
    gl.glFogf(gl.GL_FOG_DENSITY, 0.15)
    gl.glFogf(gl.GL_FOG_START, 2.0)
    gl.glFogf(gl.GL_FOG_END, 14.0)
    gl.glColor3f(0.9, 0.8, 0.7)
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, z in ((0, 0, -6, -20), (6, 0, 6, -20), (6, 6, 6, 4), (0, 6, -6, 4)):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, 0.0, z)
    gl.glEnd()


@pytest.mark.parametrize("env", ["GL_MODULATE", "GL_REPLACE", "GL_DECAL"])
@pytest.mark.parametrize("fog_mode", ["GL_LINEAR", "GL_EXP", "GL_EXP2"])
def test_fog_after_texturing(reference, fog_mode, env):
    compare(reference, fog_texture_scene, fog_mode=fog_mode, env=env)
