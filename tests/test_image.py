"""fixedgl.image: files pillow writes come back bottom row first, tightly packed or
padded to an alignment, in the GL format of their mode."""
import numpy as np
import pytest
from PIL import Image

from fixedgl import image, pixels
from fixedgl.errors import Error
from fixedgl.image import GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA

W, H = 5, 3  # odd width: RGB rows of 15 bytes


def _pattern(n):
    """A (H, W, n) image, top row first, every byte distinct enough to show orientation."""
    rng = np.random.default_rng(n)
    return rng.integers(0, 256, (H, W, n), dtype=np.uint8)


def _bottom_first(arr):
    return np.ascontiguousarray(arr[::-1]).tobytes()


LOSSLESS = [
    ("png", "RGB", 3, GL_RGB), ("png", "RGBA", 4, GL_RGBA), ("png", "L", 1, GL_LUMINANCE),
    ("png", "LA", 2, GL_LUMINANCE_ALPHA), ("bmp", "RGB", 3, GL_RGB),
    ("bmp", "L", 1, GL_LUMINANCE), ("tga", "RGB", 3, GL_RGB), ("tga", "RGBA", 4, GL_RGBA),
    ("tga", "L", 1, GL_LUMINANCE), ("tga", "LA", 2, GL_LUMINANCE_ALPHA),
]


@pytest.mark.parametrize("ext,mode,n,format", LOSSLESS, ids=lambda v: str(v))
def test_lossless_formats(tmp_path, ext, mode, n, format):
    arr = _pattern(n)
    path = tmp_path / f"img.{ext}"
    Image.fromarray(arr if n > 1 else arr[..., 0], mode).save(path)
    img = image.load(path)
    assert (img.width, img.height, img.format) == (W, H, format)
    assert img.data == _bottom_first(arr)
    width, height, fmt, data = img  # unpacks as a tuple
    assert (width, height, fmt, data) == tuple(img)


@pytest.mark.parametrize("mode,format", [("RGB", GL_RGB), ("L", GL_LUMINANCE)])
def test_jpeg_is_flipped_pillow_decode(tmp_path, mode, format):
    arr = _pattern(3 if mode == "RGB" else 1)
    path = tmp_path / "img.jpg"
    Image.fromarray(arr if mode == "RGB" else arr[..., 0], mode).save(path, quality=95)
    decoded = np.asarray(Image.open(path))
    img = image.load(path)
    assert (img.width, img.height, img.format) == (W, H, format)
    assert img.data == _bottom_first(decoded)


def test_orientation_of_a_known_picture(tmp_path):
    arr = np.zeros((2, 1, 3), np.uint8)
    arr[0] = (255, 0, 0)  # top red, bottom blue
    arr[1] = (0, 0, 255)
    for ext in ("png", "bmp", "tga"):
        path = tmp_path / f"rb.{ext}"
        Image.fromarray(arr, "RGB").save(path)
        assert image.load(path).data == bytes([0, 0, 255, 255, 0, 0]), ext


def test_tga_with_bottom_left_origin(tmp_path):
    arr = _pattern(3)
    path = tmp_path / "bl.tga"
    Image.fromarray(arr, "RGB").save(path, orientation=-1)  # stored bottom row first
    assert image.load(path).data == _bottom_first(arr)


def test_palette_becomes_rgb_or_rgba(tmp_path):
    arr = _pattern(3)
    pal = Image.fromarray(arr, "RGB").quantize(colors=8)
    expect = np.asarray(pal.convert("RGB"))
    for ext in ("png", "bmp", "gif"):
        path = tmp_path / f"pal.{ext}"
        pal.save(path)
        img = image.load(path)
        assert (img.format, img.data) == (GL_RGB, _bottom_first(expect)), ext
    pal.info["transparency"] = 2
    path = tmp_path / "palt.png"
    pal.save(path, transparency=2)
    img = image.load(path)
    rgba = np.asarray(Image.open(path).convert("RGBA"))
    assert img.format == GL_RGBA and img.data == _bottom_first(rgba)
    assert (rgba[..., 3] == 0).any()


def test_bilevel_and_16_bit_grey(tmp_path):
    bits = _pattern(1)[..., 0] > 127
    path = tmp_path / "bits.png"
    Image.fromarray(bits).save(path)
    img = image.load(path)
    assert img.format == GL_LUMINANCE and img.data == _bottom_first(bits.astype(np.uint8) * 255)
    grey = np.random.default_rng(9).integers(0, 65536, (H, W), dtype=np.uint16)
    path = tmp_path / "grey16.png"
    Image.fromarray(grey).save(path)
    img = image.load(path)
    assert img.format == GL_LUMINANCE and img.data == _bottom_first((grey >> 8).astype(np.uint8))


@pytest.mark.parametrize("aligned", [1, 2, 4, 8])
def test_aligned_rows_unpack_with_that_alignment(tmp_path, aligned):
    arr = _pattern(3)
    path = tmp_path / "img.bmp"
    Image.fromarray(arr, "RGB").save(path)
    img = image.load(path, aligned=aligned)
    stride = -(-W * 3 // aligned) * aligned
    assert len(img.data) == stride * H
    modes = pixels.PixelModes(alignment=aligned)
    got = pixels.unpack(img.data, W, H, GL_RGB, pixels.GL_UNSIGNED_BYTE, modes)
    assert got.tobytes() == _bottom_first(arr)
    pad = np.frombuffer(img.data, np.uint8).reshape(H, stride)[:, W * 3:]
    assert not pad.any()


def test_bad_alignment():
    with pytest.raises(ValueError, match="aligned"):
        image.load("x.png", aligned=3)


def test_missing_file_names_the_path(tmp_path):
    path = tmp_path / "nope.png"
    with pytest.raises(image.ImageError, match="nope.png") as info:
        image.load(path)
    assert isinstance(info.value, Error) and isinstance(info.value, OSError)
    assert info.value.filename == str(path)
    assert str(info.value) == f"[Errno 2] image file not found: {str(path)!r}"


def test_unreadable_file_names_the_path(tmp_path):
    path = tmp_path / "text.png"
    path.write_text("not an image")
    with pytest.raises(image.ImageError, match="text.png"):
        image.load(path)
    truncated = tmp_path / "cut.png"
    Image.fromarray(_pattern(3), "RGB").save(truncated)
    truncated.write_bytes(truncated.read_bytes()[:60])
    with pytest.raises(OSError, match="cut.png"):
        image.load(truncated)
    with pytest.raises(Error, match=str(tmp_path.name)):
        image.load(tmp_path)
