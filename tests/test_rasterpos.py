"""The raster position, glBitmap, glDrawPixels, glCopyPixels and glPixelZoom against
Mesa: the raster state glGet returns (position, validity, colour with and without
lighting, texture coordinates, distance), and the pixels the rectangles draw."""
import math

import numpy as np
import pytest

from tests.harness import compare

RASTER_QUERIES = ("GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_POSITION_VALID", "GL_CURRENT_RASTER_COLOR",
                  "GL_CURRENT_RASTER_TEXTURE_COORDS", "GL_CURRENT_RASTER_DISTANCE")
# (PyOpenGL has no size for GL_CURRENT_RASTER_SECONDARY_COLOR: its glGet raises)


def query(gl):
    for name in RASTER_QUERIES:
        gl.glGetFloatv(getattr(gl, name))
    gl.glGetIntegerv(gl.GL_CURRENT_RASTER_COLOR)
    gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID)


def perspective(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.2, -0.1, -5)
    gl.glRotatef(30, 1, 1, 0)


def positions(gl):
    """Transforms, every call form, clipping by each plane, glWindowPos."""
    perspective(gl)
    gl.glColor4f(0.3, 0.6, 0.9, 0.5)
    gl.glTexCoord4f(0.1, 0.2, 0.3, 0.9)
    for args in [(0, 0), (0.5, -0.25), (1.7, 0.3), (-3, 0.1)]:
        gl.glRasterPos2f(*args)
        query(gl)
    gl.glRasterPos3d(0.25, 0.5, 0.75)
    query(gl)
    gl.glRasterPos4f(0.5, 0.5, 0.5, 2.0)
    query(gl)
    gl.glRasterPos3i(1, 1, 1)
    query(gl)
    gl.glRasterPos2sv([1, -1])
    query(gl)
    gl.glRasterPos3fv([0.1, 0.2, 0.3])
    query(gl)
    gl.glRasterPos3f(0, 0, 10)          # behind the far plane
    query(gl)
    gl.glRasterPos3f(0, 0, -10)         # in front of the near plane
    query(gl)
    gl.glRasterPos4f(0, 0, 0, 0)
    query(gl)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glRotatef(40, 0, 0, 1)
    gl.glScalef(2, 3, 4)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRasterPos2f(0.2, 0.1)
    query(gl)
    gl.glDepthRange(0.2, 0.7)
    gl.glViewport(10, 20, 90, 70)
    gl.glRasterPos2f(0.2, 0.1)
    query(gl)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, [1, 0, 0, 0])
    gl.glEnable(gl.GL_CLIP_PLANE1)
    gl.glRasterPos2f(0.2, 0.1)
    query(gl)
    gl.glRasterPos2f(-0.2, 0.1)
    query(gl)
    gl.glDisable(gl.GL_CLIP_PLANE1)
    gl.glWindowPos2i(7, 9)
    query(gl)
    gl.glColor4f(1.5, -0.5, 0.25, 2)
    gl.glWindowPos3f(3.5, 4.25, 0.5)
    query(gl)
    gl.glWindowPos3d(-4, 5, 2)
    query(gl)
    gl.glWindowPos2fv([10.5, 11.5])
    query(gl)
    gl.glBegin(gl.GL_POINTS)
    gl.glRasterPos2f(0, 0)
    gl.glWindowPos2f(0, 0)
    gl.glEnd()
    query(gl)


def _light_setup(gl, variant):
    perspective(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.8, 0.7, 0.6, 1])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.5, 0.6, 0.7, 0.8])
    gl.glNormal3f(0.2, 0.3, 0.9)
    if variant == "directional":
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.5, 1, 0])
    elif variant == "positional":
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1, 2, 3, 1])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.1)
    elif variant == "spot":
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0, 0, 4, 1])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0, 0, -1])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 3)
    elif variant == "local_viewer":
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.5, 1, 0])
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    elif variant == "two_lights":
        gl.glEnable(gl.GL_LIGHT1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.9, 0.2, 0.1, 1])
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, [0.1, 0.2, 0.1, 1])
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [-1, 0.5, 0.2, 0])
    elif variant == "color_material":
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.9, 0.4, 0.1)
    elif variant == "separate":
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    elif variant == "scaled":
        gl.glScalef(1, 2, 0.5)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.5, 1, 0])
    elif variant == "dark_side":
        gl.glNormal3f(0, 0, -1)


LIGHT_VARIANTS = ("directional", "positional", "spot", "local_viewer", "two_lights", "color_material",
                  "separate", "scaled", "dark_side")


def lit_positions(gl, variant):
    _light_setup(gl, variant)
    for p in [(0, 0, 0), (0.4, -0.3, 0.2), (-0.6, 0.5, -0.3), (0.1, 0.8, 0.5)]:
        gl.glRasterPos3f(*p)
        query(gl)


def texgen_positions(gl):
    perspective(gl)
    gl.glNormal3f(0, 0.6, 0.8)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, [1, 2, 3, 4])
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
    gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glRasterPos3f(0.3, 0.2, 0.1)
    query(gl)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glRasterPos3f(0.3, 0.2, 0.1)
    query(gl)


def test_positions(reference):
    compare(reference, positions)


@pytest.mark.parametrize("variant", LIGHT_VARIANTS)
def test_lit_positions(reference, variant):
    compare(reference, lit_positions, variant=variant)


def test_texgen_positions(reference):
    compare(reference, texgen_positions)


# ---- glBitmap ------------------------------------------------------------------------------

def _pattern(w, h, seed):
    rng = np.random.default_rng(seed)
    return bytes(rng.integers(0, 256, size=((w + 31) // 8) * (h + 2), dtype=np.uint8))


def ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 128, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def bitmaps(gl, variant):
    gl.glClearColor(0.1, 0.1, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    if variant == "depth":
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0.2, 0.8, 0.3)
        gl.glRectf(20, 20, 100, 100)           # at z 0: window z 0.5
    if variant == "blend":
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    if variant == "alpha":
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    if variant == "unpack":
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 3)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 1)
    colours = [(1, 0.5, 0.25, 0.75), (0.3, 0.9, 1, 0.25), (1, 1, 0, 1)]
    k = 0
    for (x, y, z) in [(10, 10, 0.5), (30.4, 12.6, -0.5), (50.9999, 40.00005, 0.9), (-3, 60, 0), (70.5, 70.5, -0.9),
                      (100, 110, 0.2)]:
        gl.glColor4f(*colours[k % 3])
        gl.glRasterPos3f(x, y, z)
        w, h = 13 + 4 * k, 9 + 3 * k
        gl.glBitmap(w, h, 1.5, 2.25, 3.0, -2.0, _pattern(w + 8, h + 2, k))
        gl.glBitmap(w, h, 0, 0, 0, 0, _pattern(w + 8, h + 2, k + 10))
        query(gl)
        k += 1
    gl.glRasterPos2f(200, 10)           # invalid: nothing drawn, nothing moves
    gl.glBitmap(8, 8, 0, 0, 5, 5, bytes([255]) * 64)
    query(gl)
    gl.glWindowPos2i(120, 120)          # partly outside the window
    gl.glBitmap(16, 16, 0, 0, 0, 0, bytes([0xAA]) * 128)
    gl.glWindowPos2f(-5.5, 3)           # a valid position left of the window
    gl.glBitmap(16, 16, 0, 0, 10, 0, bytes([0xF0]) * 128)
    gl.glBitmap(16, 16, 0, 0, 10, 0, bytes([0x0F]) * 128)
    gl.glBitmap(0, 0, 0, 0, 10, 20, None)
    query(gl)
    gl.glBitmap(-1, 2, 0, 0, 0, 0, bytes(4))
    gl.glBegin(gl.GL_POINTS)
    gl.glBitmap(1, 1, 0, 0, 0, 0, bytes(1))
    gl.glEnd()


@pytest.mark.parametrize("variant", ["plain", "depth", "blend", "alpha", "unpack"])
def test_bitmaps(reference, variant):
    compare(reference, bitmaps, variant=variant)


def lit_bitmap(gl, clipped):
    """A lit scene with a bitmap at a lit raster position over it."""
    gl.glClearColor(0.0, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _light_setup(gl, "positional")
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_QUADS)
    for x, y in [(-1, -1), (1, -1), (1, 1), (-1, 1)]:
        gl.glVertex3f(x, y, 0)
    gl.glEnd()
    gl.glRasterPos3f(-0.5, 0.2, 0.1 if not clipped else 9)
    gl.glBitmap(40, 20, 0, 0, 0, 0, _pattern(40, 20, 3))
    query(gl)


@pytest.mark.parametrize("clipped", [False, True])
def test_lit_bitmap(reference, clipped):
    compare(reference, lit_bitmap, clipped=clipped)


# ---- glDrawPixels, glCopyPixels, glPixelZoom ------------------------------------------------

def _image(w, h, n, seed):
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, size=(h, w, n), dtype=np.uint8)


def draw_pixels(gl, variant):
    gl.glClearColor(0.2, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ortho(gl)
    img = _image(21, 13, 4, 1)
    rgb = _image(17, 11, 3, 2).tobytes() + bytes(64)      # room for rows padded to 4
    if variant == "depth":
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0.2, 0.8, 0.3)
        gl.glRectf(0, 0, 64, 128)
    if variant == "blend":
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    if variant == "alpha":
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_LESS, 0.4)
    gl.glRasterPos3f(5.4, 6.6, 0.5)
    gl.glDrawPixels(21, 13, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glRasterPos3f(40.5, 5.5, -0.5)
    gl.glDrawPixels(17, 11, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, rgb)    # rows padded to 4
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    # other bytes: Mesa's glDrawPixels cache (st_cb_drawpixels.c) takes an image equal in
    # its first width * height * 3 bytes, at the same address, for the same one whatever
    # the unpack alignment
    gl.glDrawPixels(17, 11, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(17, 11, 3, 3).tobytes())
    for zoom, pos in [((2, 2), (70, 5)), ((-1, 1), (60, 30)), ((1, -1), (5, 60)), ((1.5, 0.75), (30, 40)),
                      ((-2, -1.5), (120, 120)), ((3, 0.5), (70, 60))]:
        gl.glPixelZoom(*zoom)
        gl.glRasterPos2f(*pos)
        gl.glDrawPixels(21, 13, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glGetFloatv(gl.GL_ZOOM_X)
    gl.glGetFloatv(gl.GL_ZOOM_Y)
    gl.glPixelZoom(1, 1)
    f = np.linspace(0, 1, 8 * 8 * 4, dtype=np.float32).reshape(8, 8, 4)
    gl.glRasterPos2f(100, 10)
    gl.glDrawPixels(8, 8, gl.GL_RGBA, gl.GL_FLOAT, f)
    gl.glRasterPos2f(100, 30)
    gl.glDrawPixels(8, 8, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, _image(8, 8, 1, 5).tobytes())
    gl.glRasterPos2f(110, 30)
    gl.glDrawPixels(8, 8, gl.GL_LUMINANCE_ALPHA, gl.GL_UNSIGNED_BYTE, _image(8, 8, 2, 6).tobytes())
    gl.glRasterPos2f(100, 45)
    gl.glDrawPixels(8, 8, gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, _image(8, 8, 4, 7).tobytes())
    gl.glRasterPos2f(110, 45)
    gl.glDrawPixels(8, 8, gl.GL_RED, gl.GL_UNSIGNED_BYTE, _image(8, 8, 1, 8).tobytes())
    gl.glRasterPos2f(200, 45)           # invalid: nothing drawn
    gl.glDrawPixels(8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(8, 8, 3, 9).tobytes())
    gl.glDrawPixels(-1, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"")


@pytest.mark.parametrize("variant", ["plain", "depth", "blend", "alpha"])
def test_draw_pixels(reference, variant):
    compare(reference, draw_pixels, variant=variant)


def copy_pixels(gl):
    gl.glClearColor(0.2, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ortho(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(2, 2)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(40, 5)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(15, 35)
    gl.glEnd()
    for zoom, pos in [((1, 1), (50, 5)), ((2, 2), (60, 50)), ((-1, 1), (45, 60)), ((1.5, -0.5), (5, 120))]:
        gl.glPixelZoom(*zoom)
        gl.glRasterPos2f(*pos)
        gl.glCopyPixels(0, 0, 40, 36, gl.GL_COLOR)
    gl.glPixelZoom(1, 1)
    gl.glRasterPos2f(100, 100)
    gl.glCopyPixels(90, 80, 30, 30, gl.GL_COLOR)        # overlapping its source
    gl.glCopyPixels(0, 0, 10, 10, 0x1234)
    gl.glCopyPixels(0, 0, -1, 10, gl.GL_COLOR)


def test_copy_pixels(reference):
    compare(reference, copy_pixels)


def test_names_exist():
    from fixedgl import GL
    for n in (2, 3, 4):
        for t in "dfis":
            assert callable(getattr(GL, f"glRasterPos{n}{t}v"))
    assert math.isfinite(1.0)


def bitmaps_in_lists(gl):
    """A font as display lists (glBitmap per list, the image read at compile time), the
    raster position set in a list, and glDrawPixels in a list."""
    gl.glClearColor(0.1, 0.1, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    ortho(gl)
    base = gl.glGenLists(4)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for i in range(3):
        gl.glNewList(base + i, gl.GL_COMPILE)
        gl.glBitmap(10, 12, 0, 0, 12, 0, _pattern(10, 12, 20 + i))
        gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)         # the lists keep what they read
    gl.glNewList(base + 3, gl.GL_COMPILE)
    gl.glColor3f(1, 0.5, 0)
    gl.glRasterPos2f(20, 80)
    gl.glDrawPixels(5, 4, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(5, 4, 3, 4).tobytes() + bytes(16))
    gl.glEndList()
    gl.glColor3f(1, 1, 1)
    gl.glRasterPos2i(10, 20)
    gl.glListBase(base)
    gl.glCallLists([0, 1, 2, 1, 0])
    query(gl)
    gl.glCallList(base + 3)
    query(gl)
    gl.glCallLists([2, 2])
    query(gl)


def test_bitmaps_in_lists(reference):
    compare(reference, bitmaps_in_lists)


def cache_order(gl):
    """Mesa keeps small glBitmaps in a cache drawn at the next draw, clear, read or
    scissor change, with the state its last glBitmap validated: a blend turned off after
    the text still blends it, a blend changed between two glBitmaps of one cache changes
    both; a colour or z change starts a new cache."""
    gl.glClearColor(0.1, 0.1, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(1, 0.5, 0.2, 0.5)
    gl.glRasterPos2f(10, 10)
    for k in range(4):
        gl.glBitmap(16, 16, 0, 0, 8, 4, _pattern(16, 16, 30 + k))     # overlapping: ORed once
    gl.glColor4f(0.2, 1, 0.5, 0.5)
    gl.glRasterPos2f(10, 50)
    gl.glBitmap(16, 16, 0, 0, 8, 0, _pattern(16, 16, 40))
    gl.glDisable(gl.GL_BLEND)            # the cached bitmap above is still drawn blended
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(100, 100)
    gl.glEnd()
    gl.glEnable(gl.GL_BLEND)
    gl.glRasterPos2f(10, 90)
    gl.glBitmap(16, 16, 0, 0, 8, 0, _pattern(16, 16, 41))
    gl.glBitmap(600, 2, 0, 0, 0, 0, _pattern(600, 2, 42))   # too big to cache: drawn at once
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(0, 0, 64, 128)
    gl.glRasterPos2f(50, 110)
    gl.glBitmap(30, 10, 0, 0, 8, 0, _pattern(30, 10, 43))
    gl.glScissor(0, 0, 128, 128)         # with the scissor on, a new box flushes the cache first
    gl.glRasterPos2f(70, 30)
    gl.glBitmap(16, 16, 0, 0, 8, 0, _pattern(16, 16, 44))
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)  # both bitmaps of this cache add
    gl.glBitmap(16, 16, 0, 0, 8, 0, _pattern(16, 16, 45))
    gl.glBlendFunc(gl.GL_ZERO, gl.GL_ONE)


def test_bitmap_cache_order(reference):
    compare(reference, cache_order)


def test_cached_bitmap_then_texturing_raises():
    import fixedgl
    from tests.harness import run_fixedgl

    def scene(gl):
        gl.glWindowPos2i(5, 5)
        gl.glBitmap(8, 1, 0, 0, 0, 0, bytes([0xFF]))
        gl.glEnable(gl.GL_TEXTURE_2D)
        with pytest.raises(fixedgl.NotSupported, match="texturing"):
            gl.glFinish()
        gl.glDisable(gl.GL_TEXTURE_2D)
    run_fixedgl(scene)
