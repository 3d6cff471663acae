"""Image files to texture data: PNG, JPEG, BMP, TGA (whatever pillow reads) as bytes
glTexImage2D takes, bottom row first.

Rows are tightly packed by default: call glPixelStorei(GL_UNPACK_ALIGNMENT, 1) before
uploading them, or load with aligned=4 to pad each row to GL's default alignment, as
the BMP loaders of OpenGL courses hand their data over.
"""
from __future__ import annotations

import os
from typing import NamedTuple

import numpy as np

from .enums import GL as _GL
from .errors import Error

GL_RGB = _GL["GL_RGB"]
GL_RGBA = _GL["GL_RGBA"]
GL_LUMINANCE = _GL["GL_LUMINANCE"]
GL_LUMINANCE_ALPHA = _GL["GL_LUMINANCE_ALPHA"]

# pillow mode -> (mode to convert to, GL format)
_MODES = {
    "RGB": ("RGB", GL_RGB), "RGBA": ("RGBA", GL_RGBA), "L": ("L", GL_LUMINANCE),
    "LA": ("LA", GL_LUMINANCE_ALPHA), "1": ("L", GL_LUMINANCE), "PA": ("RGBA", GL_RGBA),
    "RGBa": ("RGBA", GL_RGBA), "La": ("LA", GL_LUMINANCE_ALPHA),
}


class ImageError(Error, OSError):
    """An image file that is missing or that pillow cannot read; the message names it."""


class Image(NamedTuple):
    width: int
    height: int
    format: int  # GL_RGB, GL_RGBA, GL_LUMINANCE or GL_LUMINANCE_ALPHA
    data: bytes  # GL_UNSIGNED_BYTE components, bottom row first


def load(path: str | os.PathLike[str], aligned: int = 1) -> Image:
    """Read an image file as (width, height, format, data), 8 bits per component.

    Palette images become RGB, or RGBA when they have a transparent colour; 16-bit
    greyscale keeps its high byte; other modes (CMYK, YCbCr, ...) become RGB. Each row
    of `data` is padded with zeros to a multiple of `aligned` bytes (1, 2, 4 or 8).
    """
    if aligned not in (1, 2, 4, 8):
        raise ValueError(f"aligned must be 1, 2, 4 or 8 (a GL_UNPACK_ALIGNMENT), not {aligned}")
    from PIL import Image as PILImage, UnidentifiedImageError

    name = os.fspath(path)
    try:
        with PILImage.open(name) as img:
            img.load()
            pixels, format = _decode(img)
    except FileNotFoundError as e:
        raise ImageError(e.errno, "image file not found", name) from None
    except (OSError, UnidentifiedImageError, ValueError, SyntaxError) as e:
        raise ImageError(f"cannot read image {name!r}: {e}") from e
    height, width, n = pixels.shape
    rows = np.ascontiguousarray(pixels[::-1]).reshape(height, width * n)
    pad = -(width * n) % aligned
    if pad:
        rows = np.concatenate([rows, np.zeros((height, pad), np.uint8)], axis=1)
    return Image(width, height, format, rows.tobytes())


def _decode(img) -> tuple[np.ndarray, int]:
    """pillow image -> ((height, width, n) uint8, GL format), top row first."""
    mode = img.mode
    if mode == "P":
        target, format = ("RGBA", GL_RGBA) if "transparency" in img.info else ("RGB", GL_RGB)
    elif mode.startswith("I;16"):
        grey = np.asarray(img).astype(np.uint16) >> 8
        return grey.astype(np.uint8)[..., None], GL_LUMINANCE
    else:
        target, format = _MODES.get(mode, ("RGB", GL_RGB))
    if mode != target:
        img = img.convert(target)
    arr = np.asarray(img, np.uint8)
    if arr.ndim == 2:
        arr = arr[..., None]
    return arr, format
