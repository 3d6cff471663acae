"""gluScaleImage and gluBuild2DMipmaps's levels, computed as libGLU 9.0.2's mipmap.c
computes them, float rounding included (x86-64 SSE: float expressions rounded to float
after each operation, those with a double constant computed in double).

gluScaleImage goes through 16-bit components with one box filter; gluBuild2DMipmaps
rescales a non-power-of-two image with another (scale_internal_ubyte/_float, with its
quirks: a clamp on the last input row only, the first/last columns of the inner rows
read one pixel further right per row) and halves with rounding in 2D, truncation in 1D.
"""
from __future__ import annotations

import copy
import math

import numpy as np

from . import pixels as px
from .enums import GL as _GL, GLU as _GLU

GLU_INVALID_ENUM = _GLU["GLU_INVALID_ENUM"]
GLU_INVALID_VALUE = _GLU["GLU_INVALID_VALUE"]
GLU_INVALID_OPERATION = _GLU["GLU_INVALID_OPERATION"]

GL_COLOR_INDEX = _GL["GL_COLOR_INDEX"]
GL_STENCIL_INDEX = _GL["GL_STENCIL_INDEX"]
GL_DEPTH_COMPONENT = _GL["GL_DEPTH_COMPONENT"]
GL_BITMAP = _GL["GL_BITMAP"]
GL_UNSIGNED_BYTE_3_3_2 = _GL["GL_UNSIGNED_BYTE_3_3_2"]
GL_UNSIGNED_BYTE_2_3_3_REV = _GL["GL_UNSIGNED_BYTE_2_3_3_REV"]
GL_UNSIGNED_INT_10_10_10_2 = _GL["GL_UNSIGNED_INT_10_10_10_2"]
GL_UNSIGNED_INT_2_10_10_10_REV = _GL["GL_UNSIGNED_INT_2_10_10_10_REV"]

# The formats and types libGLU accepts, and the packed types' format rules.
_LEGAL_FORMATS = {
    GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT, px.GL_RED, px.GL_GREEN,
    px.GL_BLUE, px.GL_ALPHA, px.GL_RGB, px.GL_RGBA, px.GL_LUMINANCE,
    px.GL_LUMINANCE_ALPHA, px.GL_BGR, px.GL_BGRA,
}
_RGB_ONLY = {GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, px.GL_UNSIGNED_SHORT_5_6_5,
             px.GL_UNSIGNED_SHORT_5_6_5_REV}
_RGBA_ONLY = {
    px.GL_UNSIGNED_SHORT_4_4_4_4, px.GL_UNSIGNED_SHORT_4_4_4_4_REV,
    px.GL_UNSIGNED_SHORT_5_5_5_1, px.GL_UNSIGNED_SHORT_1_5_5_5_REV,
    px.GL_UNSIGNED_INT_8_8_8_8, px.GL_UNSIGNED_INT_8_8_8_8_REV,
    GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV,
}
_LEGAL_TYPES = {GL_BITMAP, *px.TYPE_DTYPES} | _RGB_ONLY | _RGBA_ONLY
_COMPONENTS = {px.GL_RGB: 3, px.GL_BGR: 3, px.GL_LUMINANCE_ALPHA: 2, px.GL_RGBA: 4, px.GL_BGRA: 4}

_F = np.float32


def _components(format: int) -> int:
    return _COMPONENTS.get(format, 1)


def _packed_mismatch(format: int, type: int) -> bool:
    return ((type in _RGB_ONLY and format != px.GL_RGB)
            or (type in _RGBA_ONLY and format not in (px.GL_RGBA, px.GL_BGRA)))


def _unpack_modes(store) -> px.PixelModes:
    return px._modes(store, "unpack")


# ---- gluScaleImage ------------------------------------------------------------------

def scale_image_error(format: int, win: int, hin: int, typein: int,
                      wout: int, hout: int, typeout: int) -> int:
    """gluScaleImage's return code for its arguments: 0 (also for any zero size, when it
    does nothing), GLU_INVALID_VALUE, GLU_INVALID_ENUM or GLU_INVALID_OPERATION."""
    if 0 in (win, hin, wout, hout):
        return 0
    if min(win, hin, wout, hout) < 0:
        return GLU_INVALID_VALUE
    if format not in _LEGAL_FORMATS or typein not in _LEGAL_TYPES or typeout not in _LEGAL_TYPES:
        return GLU_INVALID_ENUM
    if _packed_mismatch(format, typein) or _packed_mismatch(format, typeout):
        return GLU_INVALID_OPERATION
    return 0


def _to_ushort(values: np.ndarray, type: int) -> np.ndarray:
    """fill_image: client values to libGLU's 16-bit working components."""
    if type == px.GL_FLOAT:
        t = np.trunc(_F(65535) * values.astype(_F)).astype(np.float64)
        ok = np.isfinite(t) & (t >= -2.0 ** 31) & (t < 2.0 ** 31)  # cvttss2si, low 16 bits
        v = np.where(ok, t, 0).astype(np.int64)
    else:
        v = values.astype(np.int64)
        v = {px.GL_UNSIGNED_BYTE: lambda x: x * 257, px.GL_BYTE: lambda x: x * 516,
             px.GL_UNSIGNED_SHORT: lambda x: x, px.GL_SHORT: lambda x: x * 2,
             px.GL_UNSIGNED_INT: lambda x: x >> 16, px.GL_INT: lambda x: x >> 15}[type](v)
    return (v & 0xFFFF).astype(np.uint16)


def _from_ushort(u: np.ndarray, type: int) -> np.ndarray:
    """empty_image: 16-bit working components to client values."""
    if type == px.GL_FLOAT:
        return u.astype(_F) / _F(65535)
    x = u.astype(np.int64)
    x = {px.GL_UNSIGNED_BYTE: lambda v: v >> 8, px.GL_BYTE: lambda v: v >> 9,
         px.GL_UNSIGNED_SHORT: lambda v: v, px.GL_SHORT: lambda v: v >> 1,
         px.GL_UNSIGNED_INT: lambda v: v * 65537, px.GL_INT: lambda v: (v * 65537) // 2}[type](x)
    return x.astype(px.TYPE_DTYPES[type])


def _scale_spans(n_in: int, n_out: int):
    """scale_internal's box along one axis: per output index the (input index, weight)
    pairs in the order it visits them, as (n_out, L) arrays padded with weight 0."""
    conv = _F(_F(n_in) / _F(n_out))
    half = _F(conv / _F(2))
    spans = []
    for i in range(n_out):
        c = _F(float(conv) * (i + 0.5))  # float * double
        if n_in > n_out:
            high, low = _F(c + half), _F(c - half)
        else:
            high, low = _F(float(c) + 0.5), _F(float(c) - 0.5)
        cur, k = low, math.floor(low)
        span = []
        while cur < high:
            w = _F(high - cur) if high < _F(k + 1) else _F(_F(k + 1) - cur)
            span.append(((k + n_in) % n_in, w))
            k += 1
            cur = _F(k)
        spans.append(span)
    width = max(len(s) for s in spans)
    index = np.zeros((n_out, width), np.int64)
    weight = np.zeros((n_out, width), _F)
    for i, s in enumerate(spans):
        for j, (k, w) in enumerate(s):
            index[i, j], weight[i, j] = k, w
    return index, weight


def _scale_internal(img: np.ndarray, wout: int, hout: int) -> np.ndarray:
    """libGLU's scale_internal on (h, w, n) uint16 components."""
    hin, win, n = img.shape
    if win == 2 * wout and hin == 2 * hout:  # halveImage
        s = img.astype(np.int64)
        s = s[0::2, 0::2] + s[0::2, 1::2] + s[1::2, 0::2] + s[1::2, 1::2]
        return ((s + 2) // 4).astype(np.uint16)
    yi, yw = _scale_spans(hin, hout)
    xi, xw = _scale_spans(win, wout)
    area = np.zeros((hout, wout), _F)
    totals = np.zeros((hout, wout, n), _F)
    data = img.astype(_F)
    for ky in range(yi.shape[1]):
        rows = data[yi[:, ky]]
        for kx in range(xi.shape[1]):
            percent = yw[:, ky][:, None] * xw[:, kx][None, :]
            area += percent
            totals += rows[:, xi[:, kx]] * percent[..., None]
    out = (totals.astype(np.float64) + 0.5) / area.astype(np.float64)[..., None]
    return (np.trunc(out).astype(np.int64) & 0xFFFF).astype(np.uint16)


def glu_scale_image(format: int, win: int, hin: int, typein: int, datain,
                    wout: int, hout: int, typeout: int,
                    store: px.PixelStore | None = None, out=None) -> tuple[int, bytearray | None]:
    """gluScaleImage: (return code, output memory). Reads `datain` with the unpack state,
    writes with the pack state into `out` (a writable buffer) or a new zeroed bytearray
    of pixels.image_size(pack=True) bytes; bytes libGLU skips keep their contents.
    The output is None when the code is not 0 or a size is 0 (nothing written).
    Plain types only (no GL_BITMAP, packed types or index formats)."""
    code = scale_image_error(format, win, hin, typein, wout, hout, typeout)
    if code or 0 in (win, hin, wout, hout):
        return code, None
    for t in (typein, typeout):
        if t not in px.TYPE_DTYPES:
            raise NotImplementedError(f"gluScaleImage with type {hex(t)}")
    if format in (GL_COLOR_INDEX, GL_STENCIL_INDEX):
        raise NotImplementedError("gluScaleImage of index formats")
    fmt = _client_format(format)
    values = px.unpack(datain, win, hin, fmt, typein, _unpack_modes(store))
    scaled = _scale_internal(_to_ushort(values, typein), wout, hout)
    pack = copy.copy(px._modes(store, "pack"))
    pack.invert = 0  # libGLU lays out rows itself, without GL_PACK_INVERT_MESA
    return 0, px.store_values(_from_ushort(scaled, typeout), fmt, typeout, pack, out)


def _client_format(format: int) -> int:
    """A format pixels.py lays out the same way (GL_DEPTH_COMPONENT: one component)."""
    return px.GL_RED if format == GL_DEPTH_COMPONENT else format


# ---- gluBuild2DMipmaps -----------------------------------------------------------------

def build_2d_mipmaps_error(width: int, height: int, format: int, type: int) -> int:
    """gluBuild2DMipmaps's return code for its arguments (checkMipmapArgs, then sizes)."""
    if format not in _LEGAL_FORMATS or type not in _LEGAL_TYPES or format == GL_STENCIL_INDEX:
        return GLU_INVALID_ENUM
    if _packed_mismatch(format, type):
        return GLU_INVALID_OPERATION
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    return 0


def nearest_power(value: int) -> int:
    """libGLU's nearestPower: the power of two from the top two bits (0b11... rounds up)."""
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def closest_fit(width: int, height: int, max_texture_size: int = 16384) -> tuple[int, int]:
    """closestFit: the nearest powers of two, both halved until level 1 passes the proxy
    texture check (each side at most max_texture_size >> 1 there, as Mesa checks it)."""
    w, h = nearest_power(width), nearest_power(height)
    limit = max_texture_size >> 1
    while True:
        w1, h1 = max(w >> 1, 1), max(h >> 1, 1)
        if w1 <= limit and h1 <= limit:
            return w, h
        if w == 1 and h == 1:  # libGLU's no-proxy fallback: clamp each side
            return min(nearest_power(width), max_texture_size), min(nearest_power(height),
                                                                     max_texture_size)
        w, h = w1, h1


class _Flat:
    """An image as libGLU addresses it: flat elements, the first pixel, the row stride
    and the pixel size (in elements), with the width and height it has there."""

    def __init__(self, elems: np.ndarray, base: int, stride: int, n: int, w: int, h: int):
        self.elems, self.base, self.stride, self.n, self.w, self.h = elems, base, stride, n, w, h

    @classmethod
    def tight(cls, img: np.ndarray) -> _Flat:
        h, w, n = img.shape
        return cls(img.reshape(-1), 0, w * n, n, w, h)

    def view(self) -> np.ndarray:
        """The (h, w, n) image as a strided view of the elements."""
        e = self.elems.itemsize
        return np.lib.stride_tricks.as_strided(
            self.elems[self.base:], (self.h, self.w, self.n),
            (self.stride * e, self.n * e, e), writeable=False)

    def at(self, x, y) -> np.ndarray:
        """Components of the pixels at integer arrays x, y (broadcast together)."""
        x, y = np.asarray(x), np.asarray(y)
        if x.min() >= 0 and x.max() < self.w and y.min() >= 0 and y.max() < self.h:
            return self.view()[y, x]
        # past a row's end: the flat elements after it, zeros past the buffer's end
        # (where libGLU reads garbage)
        addr = (self.base + y * self.stride + x * self.n)[..., None] + np.arange(self.n)
        if addr.max() >= self.elems.size:
            self.elems = np.concatenate([self.elems, np.zeros(addr.max() + 1 - self.elems.size,
                                                              self.elems.dtype)])
        return self.elems[addr]


def _halve(src: _Flat, is_float: bool) -> np.ndarray:
    """halveImage_ubyte / _float (and their 1D versions) -> tight (h', w', n) image."""
    w, h = src.w, src.h
    v = src.view()
    if not is_float:
        v = v.astype(np.int32)
    if w == 1 or h == 1:
        s = v[:, 0:w - 1:2] + v[:, 1::2] if h == 1 else v[0:h - 1:2] + v[1::2]
        out = s / _F(2) if is_float else s // 2
    elif w % 2 == 0:
        s = ((v[0::2, 0::2] + v[0::2, 1::2]) + v[1::2, 0::2]) + v[1::2, 1::2]
        out = s / _F(4) if is_float else (s + 2) // 4
    else:  # odd width: libGLU's pointer walk drifts a pixel left per pair of rows
        nw, nh, g, ys = w // 2, h // 2, src.n, src.stride
        pair = nw * 2 * g + 2 * ys - w * g
        e = src.elems if is_float else src.elems.astype(np.int64)
        a = (src.base + np.arange(nh)[:, None, None] * pair
             + np.arange(nw)[None, :, None] * 2 * g + np.arange(g))
        s = ((e[a] + e[a + g]) + e[a + ys]) + e[a + ys + g]
        out = s / _F(4) if is_float else (s + 2) // 4
    return out.astype(_F if is_float else np.uint8)


def _spans(n_in: int, n_out: int, clamp: bool):
    """scale_internal_ubyte's per-output (low int, low frac, high int, high frac)."""
    conv = _F(_F(n_in) / _F(n_out))
    ci = math.floor(conv)
    cf = _F(conv - _F(ci))
    lo_i, lo_f, hi_i, hi_f = 0, _F(0), ci, cf
    out = []
    for _ in range(n_out):
        if clamp and hi_i >= n_in:
            hi_i = n_in - 1
        out.append((lo_i, lo_f, hi_i, hi_f))
        lo_i, lo_f = hi_i, hi_f
        hi_i += ci
        hi_f = _F(hi_f + cf)
        if hi_f > 1:
            hi_f = _F(float(hi_f) - 1.0)
            hi_i += 1
    lo_i, lo_f, hi_i, hi_f = (np.array(v) for v in zip(*out))
    return conv, lo_i.astype(np.int64), lo_f.astype(_F), hi_i.astype(np.int64), hi_f.astype(_F)


def _box_totals(src: _Flat, ys, xs, ny: int, nx: int) -> np.ndarray:
    """scale_internal_ubyte's sums for output rows `ys` and columns `xs` (each a tuple
    of low int, low frac, high int, high frac arrays, shaped (R, 1) and (1, C)) whose
    boxes span ny and nx input rows and columns past the first: (R, C, n) float32."""
    Ly, Lyf, Hy, Hyf = ys
    Lx, Lxf, Hx, Hxf = xs
    one = _F(1)
    tot = np.zeros((Ly.shape[0], Lx.shape[1], src.n), _F)

    def add(x, y, w):
        tot[...] += src.at(x, y) * w[..., None]

    if ny > 0 and nx > 0:
        for yrow, yp in ((Ly, one - Lyf), (Hy, Hyf)):  # first and last rows
            add(Lx, yrow, yp * (one - Lxf))
            for p in range(1, nx):
                add(Lx + p, yrow, yp)
            add(Hx, yrow, yp * Hxf)
        for q in range(ny - 1):  # first and last columns: libGLU's pointers drift right
            m = Ly + 1 + q
            tot[...] += (src.at(Lx + q, m) * (one - Lxf)[..., None]
                         + src.at(Hx + q, m) * Hxf[..., None])
    elif ny > 0:
        xp = Hxf - Lxf
        add(Lx, Ly, (one - Lyf) * xp)
        for q in range(1, ny):
            add(Lx, Ly + q, xp)
        add(Lx, Hy, xp * Hyf)
    elif nx > 0:
        yp = Hyf - Lyf
        add(Lx, Ly, (one - Lxf) * yp)
        for p in range(1, nx):
            add(Lx + p, Ly, yp)
        add(Hx, Ly, yp * Hxf)
    else:
        add(Lx, Ly, (Hyf - Lyf) * (Hxf - Lxf))
    for q in range(1, ny):  # the inside
        for p in range(1, nx):
            tot[...] += src.at(Lx + p, Ly + q)
    return tot


def _scale_box(src: _Flat, wout: int, hout: int, is_float: bool) -> np.ndarray:
    """scale_internal_ubyte / scale_internal_float -> tight (hout, wout, n) image."""
    win, hin = src.w, src.h
    if win == wout * 2 and hin == hout * 2:
        return _halve(src, is_float)
    convy, *ys = _spans(hin, hout, True)
    convx, *xs = _spans(win, wout, False)
    area = _F(convx * convy)
    out = np.zeros((hout, wout, src.n), _F)
    ny_all, nx_all = ys[2] - ys[0], xs[2] - xs[0]
    for ny in np.unique(ny_all):
        rows = np.nonzero(ny_all == ny)[0]
        for nx in np.unique(nx_all):
            c = np.nonzero(nx_all == nx)[0]
            cols = tuple(a[c][None] for a in xs)
            step = max(1, (1 << 20) // (c.size * src.n))  # bounded temporaries
            for i in range(0, rows.size, step):
                r = rows[i:i + step]
                tot = _box_totals(src, tuple(a[r][:, None] for a in ys), cols, ny, nx)
                out[np.ix_(r, c)] = tot / area
    if is_float:
        return out
    return (np.trunc(out).astype(np.int64) & 0xFF).astype(np.uint8)  # float -> GLubyte


def glu_build_2d_mipmaps(width: int, height: int, format: int, type: int, data,
                         store: px.PixelStore | None = None,
                         max_texture_size: int = 16384) -> tuple[int, list]:
    """gluBuild2DMipmaps's levels: (return code, [(width, height, image), ...]) from level
    0 down to 1x1, each image (height, width, components) in the format's components,
    uint8 for GL_UNSIGNED_BYTE, float32 for GL_FLOAT; [] when the code is not 0.

    Reads `data` with the unpack state (GL_UNPACK_SWAP_BYTES is not supported for
    GL_FLOAT). libGLU uploads the first level it computes (level 0 of a rescaled image,
    level 1 of a power-of-two one) with tight rows under the caller's alignment: where
    those rows are not a multiple of GL_UNPACK_ALIGNMENT (1 or 2 pixels wide, or 4 RGB
    pixels at alignment 8) and the level has more than one row, the GL reads past
    libGLU's buffer. The level here is then the image libGLU computed, not what the GL
    stores.
    """
    code = build_2d_mipmaps_error(width, height, format, type)
    if code:
        return code, []
    if data is None:
        raise ValueError("gluBuild2DMipmaps needs image data (libGLU reads it)")
    if type not in (px.GL_UNSIGNED_BYTE, px.GL_FLOAT) or format == GL_COLOR_INDEX:
        raise NotImplementedError("gluBuild2DMipmaps for GL_UNSIGNED_BYTE and GL_FLOAT only")
    is_float = type == px.GL_FLOAT
    m = _unpack_modes(store)
    if is_float and m.swap_bytes:
        raise NotImplementedError("GL_UNPACK_SWAP_BYTES with GL_FLOAT data")
    fmt = _client_format(format)
    n = _components(format)
    wp, hp = closest_fit(width, height, max_texture_size)
    levels = max(wp.bit_length(), hp.bit_length()) - 1

    # The user's image as libGLU walks it; pixels.unpack checks the data is long enough.
    level0 = px.unpack(data, width, height, fmt, type, m)
    esize = 4 if is_float else 1
    stride = px.row_stride(width, fmt, type, m) // esize
    raw = px.client_bytes(data, type)
    elems = raw[:raw.size // esize * esize].view(np.dtype("<f4") if is_float else np.uint8)
    user = _Flat(elems, m.skip_rows * stride + m.skip_pixels * n, stride, n, width, height)

    if (width, height) == (wp, hp):
        out = [(width, height, level0)]
        if levels == 0:
            return 0, out
        img = _halve(user, is_float)
    else:
        img = _scale_box(user, wp, hp, is_float)
        out = []
    out.append((img.shape[1], img.shape[0], img))
    while len(out) <= levels:
        img = _halve(_Flat.tight(img), is_float)
        out.append((img.shape[1], img.shape[0], img))
    return 0, out


# ---- gluBuild1DMipmaps ----------------------------------------------------------------

def glu_build_1d_mipmaps(width: int, format: int, type: int, data,
                         store: px.PixelStore | None = None,
                         max_texture_size: int = 16384) -> tuple[int, list]:
    """gluBuild1DMipmaps's levels: (return code, [(width, 1, image), ...]), each image
    (1, width, components) uint16, as libGLU uploads them (type GL_UNSIGNED_SHORT):
    libGLU's 1D path keeps the image in its 16-bit working components (fill_image) and
    makes each level from the one before with gluScaleImage's box filter (scale_internal),
    the first one rescaled to the nearest power of two."""
    code = build_2d_mipmaps_error(width, 1, format, type)
    if code:
        return code, []
    if data is None:
        raise ValueError("gluBuild1DMipmaps needs image data (libGLU reads it)")
    if type not in px.TYPE_DTYPES or format in (GL_COLOR_INDEX, GL_STENCIL_INDEX):
        raise NotImplementedError("gluBuild1DMipmaps for plain types and colour formats only")
    fmt = _client_format(format)
    img = _to_ushort(px.unpack(data, width, 1, fmt, type, _unpack_modes(store)), type)
    target = closest_fit(width, 1, max_texture_size)[0]
    out = []
    while True:
        if img.shape[1] != target:
            img = _scale_internal(img, target, 1)
        out.append((target, 1, img))
        if target == 1:
            return 0, out
        target //= 2
