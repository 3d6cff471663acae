"""The raster position and pixel rectangles: glRasterPos, glWindowPos, glBitmap,
glDrawPixels, glCopyPixels, glPixelZoom.

As Mesa's main/rastpos.c (the fixed-function path st_RasterPos takes when no vertex
program is bound): the point goes through the modelview and projection in float32,
is clipped against the near, far, side and user planes (clipped: the raster
position is invalid), divided by w and mapped by the viewport; the raster colour is
the current colour, or when GL_LIGHTING is on the result of rastpos.c's own CPU
lighting (shade_rastpos, mirrored here in float32 with its quirks: the object-space
vertex, its space choice, the skipped dim lights); texture coordinates go through
texgen and the texture matrix.

glBitmap, glDrawPixels and glCopyPixels draw a rectangle of fragments through the
GL, with the per-fragment state the renderer sets (scissor, alpha test, stencil,
depth against the raster z, blending, logic op, masks), at the window positions
main/drawpix.c computes: glBitmap floors raster position + 0.0001 - origin,
glDrawPixels and glCopyPixels round the raster position (lroundf), and the
rectangle spans width * zoom by height * zoom from there, as st_cb_drawpixels.c's
quad. Texturing and fog of these fragments are not drawn (a call with them on
raises fixedgl.NotSupported).
"""
import math

import numpy as np

from . import pixels as px
from .enums import GL
from .errors import not_supported

f32 = np.float32
E_ENUM, E_VALUE, E_OP = GL["GL_INVALID_ENUM"], GL["GL_INVALID_VALUE"], GL["GL_INVALID_OPERATION"]
LIGHT0 = GL["GL_LIGHT0"]
_SEPARATE = GL["GL_SEPARATE_SPECULAR_COLOR"]
_FOG_COORD = GL["GL_FOG_COORD"]
_GEN = (GL["GL_TEXTURE_GEN_S"], GL["GL_TEXTURE_GEN_T"], GL["GL_TEXTURE_GEN_R"], GL["GL_TEXTURE_GEN_Q"])
_OBJECT_LINEAR, _EYE_LINEAR, _SPHERE = GL["GL_OBJECT_LINEAR"], GL["GL_EYE_LINEAR"], GL["GL_SPHERE_MAP"]
_REFLECTION, _NORMAL_MAP = GL["GL_REFLECTION_MAP"], GL["GL_NORMAL_MAP"]


class Raster:
    """The current raster position and what glRasterPos captured with it."""

    def __init__(self):
        self.pos = (0.0, 0.0, 0.0, 1.0)         # window x, y, z, and clip w
        self.valid = True
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.secondary = (0.0, 0.0, 0.0, 1.0)
        self.tex = (0.0, 0.0, 0.0, 1.0)
        self.distance = 0.0
        self.zoom = (1.0, 1.0)
        self.cache = None       # glBitmaps not drawn yet (BitmapCache)


CACHE_W, CACHE_H = 512, 32      # st_cb_bitmap.c's BITMAP_CACHE_WIDTH / HEIGHT
Z_EPSILON = 1e-6


class BitmapCache:
    """st_cb_bitmap.c's bitmap cache: small glBitmaps of one colour and z accumulate
    (their bits ORed) in a 512 x 32 mask drawn as one rectangle when the cache is
    flushed: before anything else draws, at glClear, glReadPixels, glFlush/glFinish, a
    scissor change, or a bitmap that does not fit or differs in colour or z. It is drawn
    with the per-fragment state Mesa last validated: that of the last glBitmap call
    (`snapshot`), which validates before it flushes an earlier cache."""

    def __init__(self, x, y, z, color, height):
        py = (CACHE_H - height) // 2
        self.x, self.y, self.z, self.color = x, y - py, z, color
        self.mask = np.zeros((CACHE_H, CACHE_W), bool)
        self.snapshot = None

    def fits(self, x, y, w, h, z, color):
        px, py = x - self.x, y - self.y
        return (0 <= px and px + w <= CACHE_W and 0 <= py and py + h <= CACHE_H and color == self.color
                and not abs(f32(z) - f32(self.z)) > Z_EPSILON)


def _snapshot(state):
    """The per-fragment state a pixel rectangle is drawn with, as of now."""
    import copy
    snap = copy.copy(state)
    snap.caps = dict(state.caps)
    snap.frag = copy.copy(state.frag)
    for attr in ("stencil_func", "stencil_op", "stencil_writemask"):
        setattr(snap.frag, attr, copy.deepcopy(getattr(state.frag, attr)))
    return snap


def flush_bitmaps(state, snapshot=None):
    """st_flush_bitmap_cache: draw the cached bitmaps (with `snapshot`'s state, else the
    cache's)."""
    c = state.raster.cache
    if c is None:
        return
    if state.held is not None:      # mesh draws held before these bitmaps (instancing.py)
        state.renderer.draw_held(state)
    state.raster.cache = None
    _check_drawable(state, "glBitmap")      # (what Mesa's bitmap shader would do then: not drawn)
    if state.renderer is not None and c.mask.any():
        rgba = np.zeros((CACHE_H, CACHE_W, 4), np.float32)
        rgba[c.mask] = c.color
        _rects(state).draw(snapshot or c.snapshot or state, c.x, c.y, rgba, (1.0, 1.0), c.z, c.mask)


# ---- float32 helpers (each operation rounded as C floats are) --------------------------

def _transform(m, v):
    """TRANSFORM_POINT: m (4x4, rows) times v, each row summed left to right in float32."""
    return [f32(m[r, 0]) * v[0] + f32(m[r, 1]) * v[1] + f32(m[r, 2]) * v[2] + f32(m[r, 3]) * v[3]
            for r in range(4)]


def _dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _normalize(v):
    """NORMALIZE_3FV: times 1/sqrt(length^2), unchanged when the length is 0."""
    n = _dot3(v, v)
    if n:
        k = f32(1) / f32(math.sqrt(n))
        return [v[0] * k, v[1] * k, v[2] * k]
    return list(v)


def _clamp(v):
    return float(min(max(v, f32(0)), f32(1))) if v == v else 0.0


def _length_preserving(m):
    """Whether Mesa would flag the modelview rotation/translation only."""
    a = np.asarray(m, np.float64)[:3, :3]
    return bool(np.allclose(a.T @ a, np.identity(3), atol=1e-6)) and bool(
        np.allclose(np.asarray(m)[3], (0, 0, 0, 1)))


# ---- glRasterPos ----------------------------------------------------------------------

def raster_pos(state, x, y, z, w):
    from .matrices import mesa_inverse
    if state.inside_begin_end():
        return E_OP
    state.flush()
    r = state.raster
    obj = [f32(x), f32(y), f32(z), f32(w)]
    mv, proj = state.modelview, state.projection
    with np.errstate(all="ignore"):
        eye = _transform(mv, obj)
        clip = _transform(proj, eye)
        cx, cy, cz, cw = clip
        if cz < -cw or cz > cw or cx > cw or cx < -cw or cy > cw or cy < -cw:
            r.valid = False
            return None
        from . import fragment
        if fragment.enabled_planes(state):
            planes = state.frag.clip_planes()
            for i in range(fragment.NPLANES):
                if state.caps[fragment.CLIP_PLANE0 + i]:
                    p = planes[i]
                    if cx * p[0] + cy * p[1] + cz * p[2] + cw * p[3] < f32(0):
                        r.valid = False
                        return None
        d = f32(1) if cw == 0 else f32(1) / cw
        ndc = (cx * d, cy * d, cz * d)
        vx, vy, vw, vh = (f32(v) for v in state.viewport)
        hw, hh = f32(0.5) * vw, f32(0.5) * vh
        n, fa = (float(f32(v)) for v in state.frag.depth_range)
        sz, tz = f32(0.5 * (fa - n)), f32(0.5 * (n + fa))
        pos = (ndc[0] * hw + (hw + vx), ndc[1] * hh + (hh + vy), ndc[2] * sz + tz, cw)
        if state.frag.fog_src == _FOG_COORD:
            dist = f32(state.frag.fog_coord)
        else:
            dist = f32(math.sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]))
        lit = state.caps[GL["GL_LIGHTING"]]
        objn = [f32(c) for c in state.normal]
        need_eye = lit and _need_eye(state, mv)
        inv = None
        if lit or any(state.caps[c] for c in _GEN):
            inv = mesa_inverse(mv)
        norm = objn
        if need_eye:     # TRANSFORM_NORMAL by the inverse: the normal matrix, not normalized
            norm = [objn[0] * inv[0, j] + objn[1] * inv[1, j] + objn[2] * inv[2, j] for j in range(3)]
        if lit:
            color, spec = _shade(state, obj, norm, need_eye, mv, inv)
        else:
            color, spec = state.color, (0.0, 0.0, 0.0, 1.0)
        tc = [f32(c) for c in state.tex]
        if any(state.caps[c] for c in _GEN):
            tc = _texgen(state, obj, eye, norm, tc)
        tex = _transform(state.stacks[GL["GL_TEXTURE"]].top, tc)
    r.pos = tuple(float(v) for v in pos)
    r.color, r.secondary = tuple(float(c) for c in color), tuple(float(c) for c in spec)
    r.tex = tuple(float(v) for v in tex)
    r.distance = float(dist)
    r.valid = True
    _hit(state)


def _hit(state):
    from . import select as sl
    if state.selection.mode == sl.SELECT and hasattr(state.selection, "hit"):
        state.selection.hit(state.raster.pos[2])


def window_pos(state, x, y, z):
    """glWindowPos3f (rastpos.c's window_pos3f): no transform, z mapped into the depth range."""
    if state.inside_begin_end():
        return E_OP
    state.flush()
    r = state.raster
    n, fa = (f32(v) for v in state.frag.depth_range)
    z2 = f32(_clamp(f32(z))) * (fa - n) + n
    r.pos = (float(f32(x)), float(f32(y)), float(z2), 1.0)
    r.valid = True
    r.distance = float(f32(state.frag.fog_coord)) if state.frag.fog_src == _FOG_COORD else 0.0
    r.color = tuple(_clamp(f32(c)) for c in state.color)
    r.secondary = (0.0, 0.0, 0.0, 1.0)
    r.tex = tuple(float(f32(c)) for c in state.tex)
    _hit(state)


def _need_eye(state, mv):
    """ctx->_NeedEyeCoords with lighting on: a positional light or a local viewer, or a
    modelview that is not length-preserving."""
    L = state.light
    if L.local_viewer:
        return True
    for i in range(8):
        if state.caps[LIGHT0 + i] and L.position[i][3] != 0:
            return True
    return not _length_preserving(mv)


def _shade(state, vertex, normal, need_eye, mv, inv):
    """rastpos.c's shade_rastpos in float32: (colour, secondary colour), clamped."""
    L = state.light
    mat = L.materials()[0]
    AMB, DIF, SPE, EMI, SHI = range(5)
    ma = L.model_ambient
    diffuse = [mat[EMI][k] + ma[k] * mat[AMB][k] for k in range(3)]      # _BaseColor[0]
    alpha = min(max(mat[DIF][3], f32(0)), f32(1))
    specular = [f32(0), f32(0), f32(0)]
    if need_eye:
        eye_z = [f32(0), f32(0), f32(1)]
    else:       # TRANSFORM_NORMAL((0, 0, 1), modelview)
        eye_z = [f32(mv[2, j]) for j in range(3)]
    from .lighting import cos_cutoff
    for i in range(8):
        if not state.caps[LIGHT0 + i]:
            continue
        ep = [f32(c) for c in L.position[i]]
        P = ep if need_eye else _transform(inv, ep)
        positional = ep[3] != 0
        spot = L.cutoff[i] != 180.0
        amb = [L.color[i, 0, k] * mat[AMB][k] for k in range(3)]
        dif = [L.color[i, 1, k] * mat[DIF][k] for k in range(3)]
        spe = [L.color[i, 2, k] * mat[SPE][k] for k in range(3)]
        if spot:
            sd = _normalize([f32(c) for c in L.spot_dir[i]])
            if not need_eye:
                sd = [sd[0] * f32(mv[0, j]) + sd[1] * f32(mv[1, j]) + sd[2] * f32(mv[2, j]) for j in range(3)]
            sd = _normalize(sd)
        cosc = cos_cutoff(L.cutoff[i])
        exponent = f32(L.exponent[i])
        if not positional:
            VP = _normalize(P[:3])
            att = f32(1)
            if spot:
                pv = -_dot3(VP, sd)
                att = f32(math.pow(pv, exponent)) if pv > cosc else f32(0)
        else:
            w = f32(1) / P[3]
            pos = [P[0] * w, P[1] * w, P[2] * w]
            VP = [pos[k] - vertex[k] for k in range(3)]
            d = f32(math.sqrt(_dot3(VP, VP)))
            if d > f32(1e-6):
                invd = f32(1) / d
                VP = [c * invd for c in VP]
            k0, k1, k2 = (f32(c) for c in L.atten[i])
            att = f32(1) / (k0 + d * (k1 + d * k2))
            if spot:
                pv = -_dot3(VP, sd)
                if pv < cosc:
                    continue
                att = att * f32(math.pow(pv, exponent))
        if att < f32(1e-3):
            continue
        ndv = _dot3(normal, VP)
        if ndv < f32(0):
            diffuse = [diffuse[k] + att * amb[k] for k in range(3)]
            continue
        contrib = [amb[k] + ndv * dif[k] for k in range(3)]
        spec_c = [f32(0), f32(0), f32(0)]
        if L.local_viewer:
            v = _normalize(list(vertex[:3]))
            h = _normalize([VP[k] - v[k] for k in range(3)])
        elif positional:
            h = _normalize([VP[k] + eye_z[k] for k in range(3)])
        else:
            h = _normalize([VP[k] + eye_z[k] for k in range(3)])
        ndh = _dot3(normal, h)
        if ndh > f32(0):
            coef = f32(math.pow(ndh, f32(mat[SHI][0])))
            if coef > f32(1e-10):
                if L.color_control == _SEPARATE:
                    spec_c = [spec_c[k] + coef * spe[k] for k in range(3)]
                else:
                    contrib = [contrib[k] + coef * spe[k] for k in range(3)]
        diffuse = [diffuse[k] + att * contrib[k] for k in range(3)]
        specular = [specular[k] + att * spec_c[k] for k in range(3)]
    color = tuple(_clamp(c) for c in diffuse) + (_clamp(alpha),)
    return color, tuple(_clamp(c) for c in specular) + (1.0,)


def _texgen(state, obj, eye, normal, tc):
    """rastpos.c's compute_texgen for the enabled coordinates."""
    unit = state.textures.unit
    u = _normalize(eye[:3])
    two_nu = f32(2) * _dot3(normal, u)
    r = [u[k] - normal[k] * two_nu for k in range(3)]
    m = r[0] * r[0] + r[1] * r[1] + (r[2] + f32(1)) * (r[2] + f32(1))
    minv = f32(0.5) * (f32(1) / f32(math.sqrt(m))) if m > 0 else f32(0)
    out = list(tc)
    for i, cap in enumerate(_GEN):
        if not state.caps[cap]:
            continue
        mode = unit.gen_mode[i]
        if mode == _OBJECT_LINEAR:
            p = [f32(c) for c in unit.object_plane[i]]
            out[i] = obj[0] * p[0] + obj[1] * p[1] + obj[2] * p[2] + obj[3] * p[3]
        elif mode == _EYE_LINEAR:
            p = [f32(c) for c in unit.eye_plane[i]]
            out[i] = eye[0] * p[0] + eye[1] * p[1] + eye[2] * p[2] + eye[3] * p[3]
        elif mode == _SPHERE and i < 2:
            out[i] = r[i] * minv + f32(0.5)
        elif mode == _REFLECTION and i < 3:
            out[i] = r[i]
        elif mode == _NORMAL_MAP and i < 3:
            out[i] = normal[i]
    return out


# ---- pixel rectangles ------------------------------------------------------------------

def _check_drawable(state, what):
    c = state.caps
    if c[GL["GL_TEXTURE_2D"]] or c[GL["GL_TEXTURE_1D"]]:
        not_supported(what, "texturing the fragments of glBitmap, glDrawPixels and glCopyPixels")
    if c[GL["GL_FOG"]]:
        not_supported(what, "fog on the fragments of glBitmap, glDrawPixels and glCopyPixels")


def _render_mode(state, what):
    """True when pixels are drawn; glBitmap/glDrawPixels in GL_FEEDBACK are not supported."""
    from . import select as sl
    mode = state.selection.mode
    if mode == sl.RENDER:
        return True
    if mode == sl.FEEDBACK:
        not_supported(what, "pixel-rectangle tokens in feedback mode")
    return False


def bitmap(state, width, height, xorig, yorig, xmove, ymove, mask):
    """glBitmap; mask: the image unpacked by unpack_bitmap when the call came (a list
    keeps it so)."""
    if state.inside_begin_end():
        return E_OP
    if width < 0 or height < 0:
        return state.fail(E_VALUE)
    r = state.raster
    if not r.valid:
        return None
    if state.rec:
        state.flush()
    if _render_mode(state, "glBitmap") and width > 0 and height > 0 and state.renderer is not None:
        _check_drawable(state, "glBitmap")
        x = math.floor(f32(f32(r.pos[0]) + f32(0.0001)) - f32(xorig))
        y = math.floor(f32(f32(r.pos[1]) + f32(0.0001)) - f32(yorig))
        if width > CACHE_W or height > CACHE_H:     # too big to cache: drawn now, alone
            rgba = np.zeros((height, width, 4), np.float32)
            rgba[mask] = r.color
            _rects(state).draw(state, x, y, rgba, (1.0, 1.0), r.pos[2], mask)
        else:
            snap = _snapshot(state)       # st_Bitmap validates the state first
            c = r.cache
            if c is not None and not c.fits(x, y, width, height, r.pos[2], r.color):
                flush_bitmaps(state, snap)
                c = None
            if c is None:
                c = r.cache = BitmapCache(x, y, r.pos[2], r.color, height)
            c.mask[y - c.y:y - c.y + height, x - c.x:x - c.x + width] |= mask
            c.snapshot = snap
    r.pos = (float(f32(r.pos[0]) + f32(xmove)), float(f32(r.pos[1]) + f32(ymove))) + r.pos[2:]


def unpack_bitmap(state, data, width, height):
    """A glBitmap image as a (height, width) bool array, row 0 the bottom, read with the
    unpack state (alignment, row length, skips, LSB first); None for no pixels."""
    if width <= 0 or height <= 0 or data is None:
        return None
    st = state.textures.store.unpack
    row_px = st.row_length if st.row_length > 0 else width
    stride = -(-(-(-row_px // 8)) // st.alignment) * st.alignment
    raw = np.frombuffer(bytes(data) if not isinstance(data, np.ndarray) else
                        np.ascontiguousarray(data).tobytes(), np.uint8)
    start = st.skip_rows * stride
    need = start + (height - 1) * stride + -(-(st.skip_pixels + width) // 8)
    if len(raw) < need:
        raise ValueError(f"bitmap data holds {len(raw)} bytes; {width} x {height} under the unpack "
                         f"state needs {need}")
    out = np.zeros((height, width), bool)
    bits = np.arange(st.skip_pixels, st.skip_pixels + width)
    for j in range(height):
        row = raw[start + j * stride:]
        b = row[bits >> 3]
        shift = (bits & 7) if st.lsb_first else 7 - (bits & 7)
        out[j] = (b >> shift) & 1
    return out


_COLOR_FORMATS = {GL[n] for n in ("GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_RGB", "GL_RGBA", "GL_BGR",
                                  "GL_BGRA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA")}
_OTHER_FORMATS = {GL[n] for n in ("GL_COLOR_INDEX", "GL_STENCIL_INDEX", "GL_DEPTH_COMPONENT", "GL_DEPTH_STENCIL")}


def _modes(state):
    return state.textures.store.unpack


def unpack_pixels(state, width, height, format, type, data):
    """glDrawPixels' image as (height, width, 4) float RGBA, read with the unpack state
    when the call came (a list keeps it so); None where the call fails or draws nothing."""
    if width <= 0 or height <= 0 or format not in _COLOR_FORMATS or data is None:
        return None
    try:
        px._pixel_layout(format, type)
    except Exception:
        return None
    values = px.unpack(data, width, height, format, type, _modes(state))
    return px.to_rgba(px.to_float(values, type), format)


def draw_pixels(state, width, height, format, type, rgba):
    if state.inside_begin_end():
        return E_OP
    if width < 0 or height < 0:
        return state.fail(E_VALUE)
    if format not in _COLOR_FORMATS and format not in _OTHER_FORMATS:
        return state.fail(E_ENUM)
    try:
        px._pixel_layout(format, type)
    except Exception:
        return state.fail(E_ENUM if type not in px.TYPE_DTYPES and type not in px.PACKED_TYPES else E_OP)
    if format in _OTHER_FORMATS:
        if format == GL["GL_COLOR_INDEX"]:
            not_supported("glDrawPixels(GL_COLOR_INDEX)", "colour-index mode")
        not_supported("glDrawPixels", "drawing depth and stencil pixels")
    r = state.raster
    state.flush()
    if not r.valid or not _render_mode(state, "glDrawPixels") or rgba is None:
        return None
    _check_drawable(state, "glDrawPixels")
    x, y = _lround(r.pos[0]), _lround(r.pos[1])
    if state.renderer is not None:
        _rects(state).draw(state, x, y, rgba, r.zoom, r.pos[2], None)


def _lround(v):
    v = float(f32(v))
    return int(math.floor(abs(v) + 0.5)) * (1 if v >= 0 else -1)


def copy_pixels(state, x, y, width, height, type):
    if state.inside_begin_end():
        return E_OP
    if width < 0 or height < 0:
        return state.fail(E_VALUE)
    if type not in (GL["GL_COLOR"], GL["GL_DEPTH"], GL["GL_STENCIL"], GL["GL_DEPTH_STENCIL"]):
        return state.fail(E_ENUM)
    if type == GL["GL_STENCIL"] and not state.bits["stencil"] or type == GL["GL_DEPTH_STENCIL"] and not state.bits["stencil"]:
        return state.fail(E_OP)
    if type != GL["GL_COLOR"]:
        not_supported("glCopyPixels", "copying depth and stencil pixels")
    r = state.raster
    state.flush()
    if not r.valid or width == 0 or height == 0 or not _render_mode(state, "glCopyPixels"):
        return None
    _check_drawable(state, "glCopyPixels")
    from . import current
    ctx = current.context()
    if ctx is None or state.renderer is None:
        return None
    # the source rectangle (outside the window, GL leaves the pixels undefined)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, ctx.width), min(y + height, ctx.height)
    if x1 <= x0 or y1 <= y0:
        return None
    if (x0, y0, x1, y1) != (x, y, x + width, y + height):
        not_supported("glCopyPixels", "copying from outside the window (Mesa draws undefined pixels there)")
    src = ctx.read(x, y, width, height).astype(np.float32) * np.float32(1 / 255)
    dx, dy = _lround(r.pos[0]), _lround(r.pos[1])
    # st_CopyPixels reads the window (stored top row first) into a texture the same way up
    _rects(state).draw(state, dx, dy, src, r.zoom, r.pos[2], None, inverted=ctx.top_first)


def pixel_zoom(state, zx, zy):
    if state.inside_begin_end():
        return E_OP
    state.raster.zoom = (float(f32(zx)), float(f32(zy)))


# ---- drawing --------------------------------------------------------------------------

_VERT = """#version 330
in vec3 a_pos;
in vec2 a_tex;
out vec2 v_tex;
void main() {
    gl_Position = vec4(a_pos, 1.0);
    v_tex = a_tex;
}
"""
_FRAG = """#version 330
in vec2 v_tex;
uniform sampler2D u_image;
uniform sampler2D u_mask;
out vec4 f_color;
void main() {
#ifdef MASK
    if (texture(u_mask, v_tex).r < 0.5) discard;
#endif
    vec4 c = texture(u_image, v_tex);
#ifdef ALPHA_FUNC
    if (!(ALPHA_FUNC)) discard;
#endif
    f_color = c;
}
"""


def quad(x, y, w, h, zoom, z, W, H, inverted=False):
    """st_cb_drawpixels.c's draw_textured_quad: the rectangle's clip coordinates and
    normalized texture coordinates, in float32 as Mesa computes them."""
    zx, zy = f32(zoom[0]), f32(zoom[1])
    x0, y0 = f32(x), f32(y)
    x1, y1 = f32(x) + f32(w) * zx, f32(y) + f32(h) * zy
    cx0, cx1 = (v / f32(W) * f32(2) - f32(1) for v in (x0, x1))
    cy0, cy1 = (v / f32(H) * f32(2) - f32(1) for v in (y0, y1))
    cz = f32(z) * f32(2) - f32(1)
    # st_draw_quad's triangle fan: (x0, y1), (x1, y1), (x1, y0), (x0, y0), t = 0 at y0
    # (inverted, for an image stored top row first: t = 0 at y1)
    tb, tt = (1, 0) if inverted else (0, 1)
    return np.array([(cx0, cy1, cz, 0, tt), (cx1, cy1, cz, 1, tt), (cx1, cy0, cz, 1, tb), (cx0, cy0, cz, 0, tb)],
                    np.float32)


def _rects(state):
    ren = state.renderer
    r = ren.__dict__.get("_pixel_rects")
    if r is None:
        r = ren.__dict__["_pixel_rects"] = PixelRects(ren)
    return r


class PixelRects:
    """Draws pixel rectangles for one renderer: a textured quad per call."""

    def __init__(self, renderer):
        self.renderer = renderer
        self.programs = {}

    def _program(self, mask, alpha_func):
        key = (mask, alpha_func)
        prog = self.programs.get(key)
        if prog is None:
            from .programs import _ALPHA_TESTS
            d = []
            if mask:
                d.append("#define MASK")
            if alpha_func:
                d += ["#define ALPHA_VALUE roundEven(clamp(c.a, 0.0, 1.0) * 255.0)",
                      "#define ALPHA_FUNC " + _ALPHA_TESTS[alpha_func], "uniform float u_alpha_ref;"]
            frag = _FRAG.replace("out vec4 f_color;", "\n".join(d) + "\nout vec4 f_color;")
            prog = self.programs[key] = self.renderer.ctx.program(vertex_shader=_VERT, fragment_shader=frag)
        return prog

    def draw(self, state, x, y, rgba, zoom, z, mask, inverted=False):
        """Draw the image (h, w, 4 floats) with its bottom-left at window (x, y), each texel
        zoom[0] x zoom[1] pixels; mask (h, w bool) keeps only its set texels (glBitmap);
        inverted: sampled as glCopyPixels samples its copy of a top-first window."""
        ren = self.renderer
        ctx, gl = ren.ctx, ren.gl
        h, w = rgba.shape[:2]
        ren.applied = None          # (state may be a snapshot of an earlier state)
        ren.apply(state)
        frag = state.frag
        alpha = frag.alpha_func if state.caps[GL["GL_ALPHA_TEST"]] and frag.alpha_func != GL["GL_ALWAYS"] else 0
        prog = self._program(mask is not None, alpha)
        from . import current
        c = current.context()
        W, H = (c.width, c.height) if c is not None else (state.viewport[2], state.viewport[3])
        if alpha:
            from .fragment import alpha_ref8
            prog["u_alpha_ref"].value = alpha_ref8(frag.alpha_ref)
        if inverted:
            rgba = rgba[::-1]
        tex = ctx.texture((w, h), 4, np.ascontiguousarray(rgba, np.float32).tobytes(), dtype="f4")
        tex.filter = (ctx.NEAREST, ctx.NEAREST)
        tex.repeat_x = tex.repeat_y = False
        objs = [tex]
        tex.use(0)
        if "u_image" in prog:
            prog["u_image"].value = 0
        if mask is not None:
            m8 = np.ascontiguousarray(mask, np.uint8) * 255
            mt = ctx.texture((w, h), 1, m8.tobytes(), alignment=1)
            mt.filter = (ctx.NEAREST, ctx.NEAREST)
            mt.repeat_x = mt.repeat_y = False
            mt.use(1)
            prog["u_mask"].value = 1
            objs.append(mt)
        vbo = ctx.buffer(quad(x, y, w, h, zoom, z, W, H, inverted).tobytes())
        vao = ctx.vertex_array(prog, [(vbo, "3f 2f", "a_pos", "a_tex")])
        objs += [vbo, vao]
        # Mesa's pixel path: its own rasterizer state (no culling, offset or user clip
        # planes), the whole window as viewport, depth written as the raster z
        gl.Viewport(*ren.flipped((0, 0, W, H)))
        gl.Disable(GL["GL_CULL_FACE"])
        gl.Disable(GL["GL_POLYGON_OFFSET_FILL"])
        for i in range(8):
            gl.Disable(GL["GL_CLIP_PLANE0"] + i)
        gl.DepthRange(0.0, 1.0)
        try:
            if ren.tiles is not None:       # the quad in each tile's own window
                def tile(t):
                    ox, oy, tw, th = t
                    wy = H - oy - th if ren.top_first else oy
                    vbo.write(quad(x - ox, y - wy, w, h, zoom, z, tw, th, inverted).tobytes())
                    gl.Viewport(0, 0, tw, th)
                    vao.render(GL["GL_TRIANGLE_FAN"])
                ren.in_tiles(tile, everywhere=True)
            else:
                vao.render(GL["GL_TRIANGLE_FAN"])
            ren.draws += 1
        finally:
            for o in objs:
                o.release()
            ren.applied = None      # the raster state is set again at the next draw
