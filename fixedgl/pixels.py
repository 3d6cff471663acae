"""GL pixel transfer on the CPU: the pixel-store state, client images read as
glTexImage2D reads them (unpack), written as glReadPixels writes them (pack), and
Mesa's conversions between client types, normalized floats and 8-bit unorm.

Images are numpy arrays (height, width, components), row 0 first: the bottom row,
as GL lays an image out in client memory. No GL context is needed.
"""
from __future__ import annotations

import ctypes
import math

import numpy as np

from .enums import GL as _GL

GL_INVALID_ENUM = _GL["GL_INVALID_ENUM"]
GL_INVALID_VALUE = _GL["GL_INVALID_VALUE"]

GL_UNPACK_SWAP_BYTES = _GL["GL_UNPACK_SWAP_BYTES"]
GL_UNPACK_LSB_FIRST = _GL["GL_UNPACK_LSB_FIRST"]
GL_UNPACK_ROW_LENGTH = _GL["GL_UNPACK_ROW_LENGTH"]
GL_UNPACK_SKIP_ROWS = _GL["GL_UNPACK_SKIP_ROWS"]
GL_UNPACK_SKIP_PIXELS = _GL["GL_UNPACK_SKIP_PIXELS"]
GL_UNPACK_ALIGNMENT = _GL["GL_UNPACK_ALIGNMENT"]
GL_UNPACK_SKIP_IMAGES = _GL["GL_UNPACK_SKIP_IMAGES"]
GL_UNPACK_IMAGE_HEIGHT = _GL["GL_UNPACK_IMAGE_HEIGHT"]
GL_PACK_SWAP_BYTES = _GL["GL_PACK_SWAP_BYTES"]
GL_PACK_LSB_FIRST = _GL["GL_PACK_LSB_FIRST"]
GL_PACK_ROW_LENGTH = _GL["GL_PACK_ROW_LENGTH"]
GL_PACK_SKIP_ROWS = _GL["GL_PACK_SKIP_ROWS"]
GL_PACK_SKIP_PIXELS = _GL["GL_PACK_SKIP_PIXELS"]
GL_PACK_ALIGNMENT = _GL["GL_PACK_ALIGNMENT"]
GL_PACK_SKIP_IMAGES = _GL["GL_PACK_SKIP_IMAGES"]
GL_PACK_IMAGE_HEIGHT = _GL["GL_PACK_IMAGE_HEIGHT"]
GL_PACK_INVERT_MESA = _GL["GL_PACK_INVERT_MESA"]

GL_RED = _GL["GL_RED"]
GL_GREEN = _GL["GL_GREEN"]
GL_BLUE = _GL["GL_BLUE"]
GL_ALPHA = _GL["GL_ALPHA"]
GL_RGB = _GL["GL_RGB"]
GL_RGBA = _GL["GL_RGBA"]
GL_BGR = _GL["GL_BGR"]
GL_BGRA = _GL["GL_BGRA"]
GL_LUMINANCE = _GL["GL_LUMINANCE"]
GL_LUMINANCE_ALPHA = _GL["GL_LUMINANCE_ALPHA"]
GL_INTENSITY = _GL["GL_INTENSITY"]

GL_UNSIGNED_BYTE = _GL["GL_UNSIGNED_BYTE"]
GL_BYTE = _GL["GL_BYTE"]
GL_UNSIGNED_SHORT = _GL["GL_UNSIGNED_SHORT"]
GL_SHORT = _GL["GL_SHORT"]
GL_UNSIGNED_INT = _GL["GL_UNSIGNED_INT"]
GL_INT = _GL["GL_INT"]
GL_FLOAT = _GL["GL_FLOAT"]
GL_UNSIGNED_SHORT_5_6_5 = _GL["GL_UNSIGNED_SHORT_5_6_5"]
GL_UNSIGNED_SHORT_5_6_5_REV = _GL["GL_UNSIGNED_SHORT_5_6_5_REV"]
GL_UNSIGNED_SHORT_4_4_4_4 = _GL["GL_UNSIGNED_SHORT_4_4_4_4"]
GL_UNSIGNED_SHORT_4_4_4_4_REV = _GL["GL_UNSIGNED_SHORT_4_4_4_4_REV"]
GL_UNSIGNED_SHORT_5_5_5_1 = _GL["GL_UNSIGNED_SHORT_5_5_5_1"]
GL_UNSIGNED_SHORT_1_5_5_5_REV = _GL["GL_UNSIGNED_SHORT_1_5_5_5_REV"]
GL_UNSIGNED_INT_8_8_8_8 = _GL["GL_UNSIGNED_INT_8_8_8_8"]
GL_UNSIGNED_INT_8_8_8_8_REV = _GL["GL_UNSIGNED_INT_8_8_8_8_REV"]

# Client formats: components per pixel.
FORMAT_COMPONENTS = {
    GL_RED: 1, GL_GREEN: 1, GL_BLUE: 1, GL_ALPHA: 1, GL_LUMINANCE: 1,
    GL_LUMINANCE_ALPHA: 2, GL_RGB: 3, GL_BGR: 3, GL_RGBA: 4, GL_BGRA: 4,
}
# The component each RGBA channel comes from; None: 0, or 1 for alpha.
_TO_RGBA = {
    GL_RED: (0, None, None, None), GL_GREEN: (None, 0, None, None),
    GL_BLUE: (None, None, 0, None), GL_ALPHA: (None, None, None, 0),
    GL_LUMINANCE: (0, 0, 0, None), GL_LUMINANCE_ALPHA: (0, 0, 0, 1),
    GL_RGB: (0, 1, 2, None), GL_BGR: (2, 1, 0, None),
    GL_RGBA: (0, 1, 2, 3), GL_BGRA: (2, 1, 0, 3),
}

# Plain types: numpy dtype (little-endian, as the client's memory on x86/ARM).
TYPE_DTYPES = {
    GL_UNSIGNED_BYTE: np.dtype("<u1"), GL_BYTE: np.dtype("<i1"),
    GL_UNSIGNED_SHORT: np.dtype("<u2"), GL_SHORT: np.dtype("<i2"),
    GL_UNSIGNED_INT: np.dtype("<u4"), GL_INT: np.dtype("<i4"),
    GL_FLOAT: np.dtype("<f4"),
}
# Packed types: container dtype, the formats Mesa accepts, (shift, bits) per component
# in the format's component order (the first component is in the high bits unless _REV).
PACKED_TYPES = {
    GL_UNSIGNED_SHORT_5_6_5: ("<u2", (GL_RGB,), ((11, 5), (5, 6), (0, 5))),
    GL_UNSIGNED_SHORT_5_6_5_REV: ("<u2", (GL_RGB,), ((0, 5), (5, 6), (11, 5))),
    GL_UNSIGNED_SHORT_4_4_4_4: ("<u2", (GL_RGBA, GL_BGRA), ((12, 4), (8, 4), (4, 4), (0, 4))),
    GL_UNSIGNED_SHORT_4_4_4_4_REV: ("<u2", (GL_RGBA, GL_BGRA), ((0, 4), (4, 4), (8, 4), (12, 4))),
    GL_UNSIGNED_SHORT_5_5_5_1: ("<u2", (GL_RGBA, GL_BGRA), ((11, 5), (6, 5), (1, 5), (0, 1))),
    GL_UNSIGNED_SHORT_1_5_5_5_REV: ("<u2", (GL_RGBA, GL_BGRA), ((0, 5), (5, 5), (10, 5), (15, 1))),
    GL_UNSIGNED_INT_8_8_8_8: ("<u4", (GL_RGBA, GL_BGRA), ((24, 8), (16, 8), (8, 8), (0, 8))),
    GL_UNSIGNED_INT_8_8_8_8_REV: ("<u4", (GL_RGBA, GL_BGRA), ((0, 8), (8, 8), (16, 8), (24, 8))),
}

_F32 = np.float32


# ---- pixel-store state -------------------------------------------------------------

class PixelModes:
    """One side of the pixel-store state (GL_UNPACK_* or GL_PACK_*), Mesa's defaults."""

    def __init__(self, alignment: int = 4, row_length: int = 0, skip_rows: int = 0,
                 skip_pixels: int = 0, swap_bytes: bool = False) -> None:
        self.alignment = alignment
        self.row_length = row_length
        self.skip_rows = skip_rows
        self.skip_pixels = skip_pixels
        self.swap_bytes = swap_bytes
        self.lsb_first = False
        self.image_height = 0
        self.skip_images = 0
        self.invert = 0  # GL_PACK_INVERT_MESA (pack side only), 0-255
        self.compressed_block = [0, 0, 0, 0]  # width, height, depth, size

    def __repr__(self) -> str:
        return (f"PixelModes(alignment={self.alignment}, row_length={self.row_length}, "
                f"skip_rows={self.skip_rows}, skip_pixels={self.skip_pixels}, "
                f"swap_bytes={self.swap_bytes})")


_BOOL, _COUNT, _ALIGN, _ANY = range(4)
# pname -> (side, attribute, compressed-block index or None, kind), as Mesa's glPixelStorei.
_PNAMES = {
    GL_UNPACK_SWAP_BYTES: ("unpack", "swap_bytes", None, _BOOL),
    GL_UNPACK_LSB_FIRST: ("unpack", "lsb_first", None, _BOOL),
    GL_UNPACK_ROW_LENGTH: ("unpack", "row_length", None, _COUNT),
    GL_UNPACK_IMAGE_HEIGHT: ("unpack", "image_height", None, _COUNT),
    GL_UNPACK_SKIP_PIXELS: ("unpack", "skip_pixels", None, _COUNT),
    GL_UNPACK_SKIP_ROWS: ("unpack", "skip_rows", None, _COUNT),
    GL_UNPACK_SKIP_IMAGES: ("unpack", "skip_images", None, _COUNT),
    GL_UNPACK_ALIGNMENT: ("unpack", "alignment", None, _ALIGN),
    GL_PACK_SWAP_BYTES: ("pack", "swap_bytes", None, _BOOL),
    GL_PACK_LSB_FIRST: ("pack", "lsb_first", None, _BOOL),
    GL_PACK_ROW_LENGTH: ("pack", "row_length", None, _COUNT),
    GL_PACK_IMAGE_HEIGHT: ("pack", "image_height", None, _COUNT),
    GL_PACK_SKIP_PIXELS: ("pack", "skip_pixels", None, _COUNT),
    GL_PACK_SKIP_ROWS: ("pack", "skip_rows", None, _COUNT),
    GL_PACK_SKIP_IMAGES: ("pack", "skip_images", None, _COUNT),
    GL_PACK_ALIGNMENT: ("pack", "alignment", None, _ALIGN),
    GL_PACK_INVERT_MESA: ("pack", "invert", None, _ANY),
}
for _i, _part in enumerate(("WIDTH", "HEIGHT", "DEPTH", "SIZE")):
    for _side in ("unpack", "pack"):
        _PNAMES[_GL[f"GL_{_side.upper()}_COMPRESSED_BLOCK_{_part}"]] = (
            _side, "compressed_block", _i, _COUNT)


class PixelStore:
    """glPixelStore state: `.unpack` and `.pack` are PixelModes."""

    def __init__(self) -> None:
        self.unpack = PixelModes()
        self.pack = PixelModes()

    def set(self, pname: int, value: float) -> int | None:
        """glPixelStorei / glPixelStoref: None, or the GL error Mesa raises (state unchanged)."""
        entry = _PNAMES.get(pname)
        if entry is None:
            return GL_INVALID_ENUM
        side, attr, index, kind = entry
        if isinstance(value, float):  # glPixelStoref rounds with lroundf
            value = int(math.copysign(math.floor(abs(value) + 0.5), value))
        value = int(value)
        if kind == _COUNT and value < 0:
            return GL_INVALID_VALUE
        if kind == _ALIGN and value not in (1, 2, 4, 8):
            return GL_INVALID_VALUE
        modes = getattr(self, side)
        if index is not None:
            modes.compressed_block[index] = value
        else:
            if kind == _ANY:  # Mesa keeps it in a GLboolean, unchecked
                value &= 0xFF
            setattr(modes, attr, bool(value) if kind == _BOOL else value)
        return None

    def get(self, pname: int) -> int | None:
        """glGetIntegerv for a pixel-store pname (booleans as 0/1); None for any other pname."""
        entry = _PNAMES.get(pname)
        if entry is None:
            return None
        side, attr, index, _ = entry
        modes = getattr(self, side)
        return int(modes.compressed_block[index] if index is not None else getattr(modes, attr))


def _modes(store: PixelStore | PixelModes | None, side: str) -> PixelModes:
    if store is None:
        return PixelModes()
    if isinstance(store, PixelStore):
        return getattr(store, side)
    return store


# ---- layout ------------------------------------------------------------------------

def _pixel_layout(format: int, type: int) -> tuple[int, int, int]:
    """(components, bytes per element, bytes per pixel); ValueError for what GL refuses."""
    if format not in FORMAT_COMPONENTS:
        raise ValueError(f"format {_name(format)} is not a client pixel format this module reads")
    n = FORMAT_COMPONENTS[format]
    if type in TYPE_DTYPES:
        size = TYPE_DTYPES[type].itemsize
        return n, size, size * n
    if type in PACKED_TYPES:
        dtype, formats, _ = PACKED_TYPES[type]
        if format not in formats:
            raise ValueError(f"type {_name(type)} does not go with format {_name(format)} "
                             "(GL_INVALID_OPERATION)")
        size = np.dtype(dtype).itemsize
        return n, size, size
    raise ValueError(f"type {_name(type)} is not supported")


def _name(value: int) -> str:
    for k, v in _GL.items():
        if v == value and not k.startswith(("GL_INVALID", "GL_NO_ERROR")):
            return k
    return hex(value)


def row_stride(width: int, format: int, type: int,
               store: PixelStore | PixelModes | None = None, pack: bool = False) -> int:
    """Bytes from one row's start to the next's (GL 2.1 eq. 3.12 with the row length)."""
    m = _modes(store, "pack" if pack else "unpack")
    n, size, group = _pixel_layout(format, type)
    length = m.row_length if m.row_length > 0 else width
    row = length * group
    if size >= m.alignment:
        return row
    return -(-row // m.alignment) * m.alignment


def _offsets(width: int, height: int, format: int, type: int, m: PixelModes):
    """(first byte, row stride, bytes per pixel, bytes GL touches in all)."""
    _, _, group = _pixel_layout(format, type)
    stride = row_stride(width, format, type, m)
    start = m.skip_rows * stride + m.skip_pixels * group
    if width <= 0 or height <= 0:
        return start, stride, group, 0
    return start, stride, group, start + (height - 1) * stride + width * group


def image_size(width: int, height: int, format: int, type: int,
               store: PixelStore | PixelModes | None = None, pack: bool = False) -> int:
    """Bytes of client memory GL reads (unpack) or writes (pack), skips included, up to
    the last pixel of the last row (its row padding is not touched)."""
    m = _modes(store, "pack" if pack else "unpack")
    return _offsets(width, height, format, type, m)[3]


# ---- client data ---------------------------------------------------------------------

def _element_dtype(type: int) -> np.dtype:
    return TYPE_DTYPES[type] if type in TYPE_DTYPES else np.dtype(PACKED_TYPES[type][0])


def client_bytes(data, type: int) -> np.ndarray:
    """The client memory `data` stands for, as a flat uint8 array: the raw bytes of
    buffers, ctypes arrays and numpy arrays whose dtype is the type's; the values,
    as `type`, of lists, tuples and other numpy arrays."""
    if isinstance(data, ctypes.Array):
        raw = ctypes.string_at(ctypes.addressof(data), ctypes.sizeof(data))
        return np.frombuffer(raw, np.uint8)
    dtype = _element_dtype(type)
    if isinstance(data, np.ndarray):
        if data.dtype.kind != dtype.kind or data.dtype.itemsize != dtype.itemsize:
            data = data.astype(dtype)
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (list, tuple)):
        return np.asarray(data).astype(dtype).reshape(-1).view(np.uint8)
    try:
        return np.frombuffer(data, np.uint8)
    except TypeError:
        raise TypeError(f"cannot read pixels from a {data.__class__.__name__}") from None


def _rows(buf: np.ndarray, start: int, stride: int, height: int, nbytes: int) -> np.ndarray:
    """A (height, nbytes) view of the rows at start + r * stride (the caller has checked
    that buf holds them)."""
    return np.lib.stride_tricks.as_strided(buf[start:], (height, nbytes), (stride, 1),
                                           writeable=buf.flags.writeable)


def unpack(data, width: int, height: int, format: int, type: int,
           store: PixelStore | PixelModes | None = None) -> np.ndarray | None:
    """The image GL reads from client memory with the unpack state: (height, width, n)
    raw component values of `type` (packed types split into their fields, uint8),
    in the format's component order. None for data None (allocate only)."""
    m = _modes(store, "unpack")
    n, size, group = _pixel_layout(format, type)
    if data is None:
        return None
    start, stride, _, need = _offsets(width, height, format, type, m)
    buf = client_bytes(data, type)
    if buf.size < need:
        raise ValueError(f"pixel data too short: GL reads {need} bytes for a {width}x{height} "
                         f"{_name(format)}/{_name(type)} image with these unpack settings, "
                         f"{buf.size} given")
    if width <= 0 or height <= 0:
        dtype = _element_dtype(type) if type in TYPE_DTYPES else np.uint8
        return np.zeros((max(height, 0), max(width, 0), n), dtype)
    rows = _rows(buf, start, stride, height, width * group).copy()
    dtype = _element_dtype(type)
    if m.swap_bytes and size > 1:
        rows = rows.reshape(height, -1, size)[:, :, ::-1].reshape(height, -1)
    values = np.ascontiguousarray(rows).view(dtype)
    if type in TYPE_DTYPES:
        return values.reshape(height, width, n)
    fields = PACKED_TYPES[type][2]
    return np.stack([(values >> s) & ((1 << b) - 1) for s, b in fields], axis=-1).astype(np.uint8)


# ---- conversions (Mesa's util/format_utils.h) ------------------------------------------

def _bits(type: int) -> tuple[int, ...] | None:
    return tuple(b for _, b in PACKED_TYPES[type][2]) if type in PACKED_TYPES else None


def to_float(components: np.ndarray, type: int) -> np.ndarray:
    """Client values to normalized floats as Mesa's texture upload converts them:
    unsigned x * (1.0f / max), signed max(x * (1.0f / max), -1) (GL 4.2's snorm rule,
    not GL 2.1 table 2.9), floats unchanged. float32, same shape."""
    c = np.asarray(components)
    if type == GL_FLOAT:
        return c.astype(_F32)
    bits = _bits(type)
    if bits is not None:
        scale = np.array([_F32(1) / _F32((1 << b) - 1) for b in bits], _F32)
        return c.astype(_F32) * scale[:c.shape[-1]]
    dtype = TYPE_DTYPES[type]
    info = np.iinfo(dtype)
    recip = _F32(1) / _F32(info.max)  # (float)UINT_MAX rounds up to 2^32, as in C
    if info.min == 0:
        return c.astype(dtype).astype(_F32) * recip
    x = c.astype(dtype)
    return np.where(x <= -info.max, _F32(-1), x.astype(_F32) * recip).astype(_F32)


def float_to_uint8(values: np.ndarray) -> np.ndarray:
    """Mesa's _mesa_float_to_unorm(x, 8): clamp to [0, 1], x * 255 rounded to even (NaN: 0)."""
    v = np.clip(np.nan_to_num(np.asarray(values, _F32), nan=0.0), _F32(0), _F32(1))
    return np.rint(v * _F32(255)).astype(np.uint8)


def _unorm_narrow(x: np.ndarray, src_bits: int) -> np.ndarray:
    """_mesa_unorm_to_unorm(x, src_bits, 8) for src_bits > 8: (x * 255 + half) / max."""
    top = (1 << src_bits) - 1
    half = (1 << (src_bits - 1)) - 1
    return ((x.astype(np.uint64) * 255 + half) // top).astype(np.uint8)


def to_uint8(components: np.ndarray, type: int) -> np.ndarray:
    """Client values to 8-bit unorm as Mesa stores them in an RGBA8 texture (integer
    rescaling for integer types, _mesa_float_to_unorm for floats)."""
    c = np.asarray(components)
    if type == GL_FLOAT:
        return float_to_uint8(c)
    bits = _bits(type)
    if bits is not None:
        out = np.empty(c.shape, np.uint8)
        for k in range(c.shape[-1]):
            b = bits[k]
            x = c[..., k].astype(np.int64)
            # EXTEND_NORMALIZED_INT(x, b, 8)
            extra = (x >> (b - 8 % b)) if 8 % b else 0
            out[..., k] = x * (255 // ((1 << b) - 1)) + extra
        return out
    x = c.astype(TYPE_DTYPES[type]).astype(np.int64)
    if type == GL_UNSIGNED_BYTE:
        return x.astype(np.uint8)
    if type == GL_BYTE:  # snorm 8 -> unorm 8: negative -> 0, else 7 -> 8 bits
        return np.where(x < 0, 0, x * 2 + (x >> 6)).astype(np.uint8)
    if type == GL_UNSIGNED_SHORT:
        return _unorm_narrow(x, 16)
    if type == GL_UNSIGNED_INT:
        return _unorm_narrow(x, 32)
    src = 15 if type == GL_SHORT else 31
    return np.where(x < 0, 0, _unorm_narrow(np.maximum(x, 0), src)).astype(np.uint8)


def to_rgba(values: np.ndarray, format: int) -> np.ndarray:
    """Components of `format` to RGBA as GL expands them (L -> L,L,L,1; A -> 0,0,0,A ...).
    1 is 255 for uint8 values, 1.0 for floats."""
    v = np.asarray(values)
    one = 255 if v.dtype == np.uint8 else 1
    out = np.zeros(v.shape[:-1] + (4,), v.dtype)
    for ch, src in enumerate(_TO_RGBA[format]):
        if src is not None:
            out[..., ch] = v[..., src]
        elif ch == 3:
            out[..., ch] = one
    return out


# ---- pack (glReadPixels) ---------------------------------------------------------------

# RGBA channel read for each component of a format.
_FROM_RGBA = {
    GL_RED: (0,), GL_GREEN: (1,), GL_BLUE: (2,), GL_ALPHA: (3,),
    GL_LUMINANCE: (0,), GL_LUMINANCE_ALPHA: (0, 3),
    GL_RGB: (0, 1, 2), GL_BGR: (2, 1, 0), GL_RGBA: (0, 1, 2, 3), GL_BGRA: (2, 1, 0, 3),
}


def store_values(values: np.ndarray, format: int, type: int,
                 store: PixelStore | PixelModes | None = None, out=None) -> bytearray:
    """Write (height, width, n) component values of a plain `type` to client memory as
    GL lays them out with the pack state (the inverse of unpack; GL_PACK_INVERT_MESA
    writes the rows top first). Writes into `out` (a
    writable buffer of at least image_size(pack=True) bytes) or a new zeroed bytearray;
    bytes GL skips keep their contents."""
    m = _modes(store, "pack")
    n, size, group = _pixel_layout(format, type)
    if type not in TYPE_DTYPES:
        raise ValueError(f"cannot write packed type {_name(type)}")
    vals = np.asarray(values)
    height, width = vals.shape[:2]
    if vals.shape != (height, width, n):
        raise ValueError(f"expected values of shape (height, width, {n}), got {vals.shape}")
    start, stride, _, need = _offsets(width, height, format, type, m)
    if out is None:
        out = bytearray(need)
    dst = np.frombuffer(out, np.uint8)
    if not dst.flags.writeable:
        raise ValueError("pack buffer is read-only")
    if dst.size < need:
        raise ValueError(f"pack buffer too short: GL writes {need} bytes, {dst.size} given")
    if width == 0 or height == 0:
        return out
    vals = np.ascontiguousarray(vals.astype(TYPE_DTYPES[type]))
    if m.invert:
        if m.skip_rows:  # Mesa counts skipped rows upwards from the last: before the buffer
            raise ValueError("GL_PACK_INVERT_MESA with GL_PACK_SKIP_ROWS writes before the "
                             "start of the buffer")
        vals = vals[::-1]
    rows = vals.reshape(height, -1).view(np.uint8).reshape(height, width * group)
    if m.swap_bytes and size > 1:
        rows = rows.reshape(height, -1, size)[:, :, ::-1].reshape(height, -1)
    _rows(dst, start, stride, height, width * group)[...] = rows
    return out


def pack(rgba: np.ndarray, format: int, type: int,
         store: PixelStore | PixelModes | None = None, out=None) -> bytearray:
    """glReadPixels's client memory for an RGBA framebuffer image (height, width, 4),
    bottom row first, with the pack state (GL_PACK_INVERT_MESA included).

    uint8 input is a fixed-point (RGBA8) framebuffer, float input a float one: as Mesa
    with GL_CLAMP_READ_COLOR at GL_FIXED_ONLY, only the first is clamped for GL_FLOAT.
    Luminance is R + G + B, summed in float (Mesa's _mesa_pack_luminance_from_rgba_float);
    where Mesa clamps, it clamps the components, then the sum.
    Types GL_UNSIGNED_BYTE and GL_FLOAT; `out` as for store_values.
    """
    if type not in (GL_UNSIGNED_BYTE, GL_FLOAT):
        raise ValueError(f"pack supports GL_UNSIGNED_BYTE and GL_FLOAT, not {_name(type)}")
    _pixel_layout(format, type)
    img = np.asarray(rgba)
    if img.ndim != 3 or img.shape[2] != 4:
        raise ValueError(f"expected an RGBA image of shape (height, width, 4), got {img.shape}")
    fixed = img.dtype == np.uint8
    if format in (GL_LUMINANCE, GL_LUMINANCE_ALPHA):
        f = to_float(img, GL_UNSIGNED_BYTE) if fixed else img.astype(_F32)
        clamp = fixed or type != GL_FLOAT  # Mesa's IMAGE_CLAMP_BIT: components, then the sum
        if clamp:
            f = np.clip(f, _F32(0), _F32(1))
        lum = (f[..., 0] + f[..., 1]) + f[..., 2]
        if clamp:
            lum = np.clip(lum, _F32(0), _F32(1))
        vals = np.stack([lum] + ([f[..., 3]] if format == GL_LUMINANCE_ALPHA else []), -1)
        vals = vals if type == GL_FLOAT else float_to_uint8(vals)
    else:
        sel = img[..., list(_FROM_RGBA[format])]
        if type == GL_FLOAT:
            vals = to_float(sel, GL_UNSIGNED_BYTE) if fixed else sel.astype(_F32)
        else:
            vals = sel if fixed else float_to_uint8(sel)
    return store_values(vals, format, type, store, out)
