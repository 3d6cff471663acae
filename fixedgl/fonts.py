"""freeglut's bitmap and stroke fonts: their data, and what freeglut's font functions return.

Pure data, no GL. The data (fixedgl/data/font_*.json, made by scripts/make_font_data.py
from freeglut 3.4's fg_font_data.c, fg_stroke_roman.c and fg_stroke_mono_roman.c) load on
first use. Font ids are the small integers freeglut uses on Windows (FONTS); freeglut on
X11 uses addresses of its font structs, which have no meaning here.

Strings are C strings of unsigned chars: bytes, bytearray or str (str as Latin-1, the
fonts' encoding); like freeglut's functions, these stop at the first NUL.
Where freeglut finds no such font it prints a warning and returns 0 or draws nothing:
the functions here return the same value (bitmap_font / stroke_font return None); the
warning is left to the caller.
"""
import functools
import importlib.resources
import json
import operator
import struct
from typing import List, NamedTuple, Optional, Tuple, Union

import numpy as np

GLUT_STROKE_ROMAN = 0
GLUT_STROKE_MONO_ROMAN = 1
GLUT_BITMAP_9_BY_15 = 2
GLUT_BITMAP_8_BY_13 = 3
GLUT_BITMAP_TIMES_ROMAN_10 = 4
GLUT_BITMAP_TIMES_ROMAN_24 = 5
GLUT_BITMAP_HELVETICA_10 = 6
GLUT_BITMAP_HELVETICA_12 = 7
GLUT_BITMAP_HELVETICA_18 = 8

FONTS = {
    "GLUT_STROKE_ROMAN": GLUT_STROKE_ROMAN,
    "GLUT_STROKE_MONO_ROMAN": GLUT_STROKE_MONO_ROMAN,
    "GLUT_BITMAP_9_BY_15": GLUT_BITMAP_9_BY_15,
    "GLUT_BITMAP_8_BY_13": GLUT_BITMAP_8_BY_13,
    "GLUT_BITMAP_TIMES_ROMAN_10": GLUT_BITMAP_TIMES_ROMAN_10,
    "GLUT_BITMAP_TIMES_ROMAN_24": GLUT_BITMAP_TIMES_ROMAN_24,
    "GLUT_BITMAP_HELVETICA_10": GLUT_BITMAP_HELVETICA_10,
    "GLUT_BITMAP_HELVETICA_12": GLUT_BITMAP_HELVETICA_12,
    "GLUT_BITMAP_HELVETICA_18": GLUT_BITMAP_HELVETICA_18,
}
BITMAP_FONTS = tuple(range(2, 9))
STROKE_FONTS = (0, 1)

_FILES = {0: "stroke_roman", 1: "stroke_mono_roman", 2: "9_by_15", 3: "8_by_13",
          4: "times_roman_10", 5: "times_roman_24", 6: "helvetica_10", 7: "helvetica_12",
          8: "helvetica_18"}

# the unpack state glutBitmapCharacter and glutBitmapString set (inside
# glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) ... glPopClientAttrib())
UNPACK_STATE = {"GL_UNPACK_SWAP_BYTES": 0, "GL_UNPACK_LSB_FIRST": 0, "GL_UNPACK_ROW_LENGTH": 0,
                "GL_UNPACK_SKIP_ROWS": 0, "GL_UNPACK_SKIP_PIXELS": 0, "GL_UNPACK_ALIGNMENT": 1}

Text = Union[bytes, bytearray, str]
Point = Tuple[float, float]


def _f32(x: float) -> float:
    return struct.unpack("f", struct.pack("f", x))[0]


def _codes(string: Text) -> bytes:
    """The unsigned chars freeglut reads: up to the first NUL."""
    b = string.encode("latin-1") if isinstance(string, str) else bytes(string)
    return b.split(b"\0", 1)[0]


def _load(font_id: int) -> dict:
    path = importlib.resources.files("fixedgl") / "data" / f"font_{_FILES[font_id]}.json"
    return json.loads(path.read_text(encoding="ascii"))


class BitmapGlyph(NamedTuple):
    """glBitmap's arguments: the rows bottom first, ceil(width / 8) bytes each, MSB first."""
    width: int
    height: int
    xorig: float
    yorig: float
    xmove: float
    ymove: float
    bitmap: bytes


class BitmapFont:
    """One of freeglut's SFG_Font: 256 characters, all `height` rows high."""
    quantity = 256

    def __init__(self, font_id: int):
        d = _load(font_id)
        self.font_id = font_id
        self.name: str = d["name"]
        self.height: int = d["height"]
        self.xorig: float = float(d["xorig"])
        self.yorig: float = float(d["yorig"])
        self._faces = [(w, bytes.fromhex(h)) for w, h in d["glyphs"]]

    def face(self, code: int) -> BitmapGlyph:
        """glBitmap's arguments for any code 0..255, as freeglut's data hold them."""
        w, bits = self._faces[code]
        return BitmapGlyph(w, self.height, self.xorig, self.yorig, float(w), 0.0, bits)

    def glyph(self, code: int) -> Optional[BitmapGlyph]:
        """What glutBitmapCharacter passes to glBitmap; None where it draws nothing (code not in 1..255)."""
        if not 1 <= code < 256:
            return None
        return self.face(code)

    def width(self, code: int) -> int:
        """glutBitmapWidth."""
        if not 0 < code < 256:
            return 0
        return self._faces[code][0]

    def length(self, string: Text) -> int:
        """glutBitmapLength: the widest line; '\\n' starts a new line."""
        longest = line = 0
        for c in _codes(string):
            if c == 10:
                longest = max(longest, line)
                line = 0
            else:
                line += self._faces[c][0]
        return max(longest, line)

    def string(self, string: Text) -> List[BitmapGlyph]:
        """glutBitmapString's glBitmap calls, in order. A '\\n' is glBitmap(0, 0, 0, 0, -x, -height,
        NULL) (bitmap b"" here), x the sum of the line's advances: back to the line's start, one line down."""
        calls = []
        x = 0.0
        for c in _codes(string):
            if c == 10:
                calls.append(BitmapGlyph(0, 0, 0.0, 0.0, -x, -float(self.height), b""))
                x = 0.0
            else:
                g = self.face(c)
                calls.append(g)
                x = _f32(x + g.xmove)
        return calls


class StrokeGlyph(NamedTuple):
    """A stroke character: its strokes (each a GL_LINE_STRIP, an (n, 2) float32 array) and
    the advance glutStrokeCharacter then applies with glTranslatef(advance, 0, 0)."""
    advance: float
    strokes: Tuple[np.ndarray, ...]


class StrokeFont:
    """One of freeglut's SFG_StrokeFont: characters 0..127, some of them missing."""
    quantity = 128

    def __init__(self, font_id: int):
        d = _load(font_id)
        self.font_id = font_id
        self.name: str = d["name"]
        self.height: float = _f32(d["height"])
        self._glyphs: List[Optional[StrokeGlyph]] = []
        for g in d["glyphs"]:
            if g is None:
                self._glyphs.append(None)
                continue
            strokes = []
            for xy in g[1]:
                a = np.array(xy, dtype=np.float32).reshape(-1, 2)
                a.flags.writeable = False
                strokes.append(a)
            self._glyphs.append(StrokeGlyph(_f32(g[0]), tuple(strokes)))
        assert len(self._glyphs) == self.quantity

    def glyph(self, code: int) -> Optional[StrokeGlyph]:
        """What glutStrokeCharacter draws; None where it draws nothing and does not translate.
        With GLUT_STROKE_FONT_DRAW_JOIN_DOTS set it also draws each stroke's vertices as GL_POINTS."""
        if not 0 <= code < self.quantity:
            return None
        return self._glyphs[code]

    def widthf(self, code: int) -> float:
        """glutStrokeWidthf."""
        g = self.glyph(code)
        return g.advance if g else 0.0

    def width(self, code: int) -> int:
        """glutStrokeWidth: (int)(glutStrokeWidthf + 0.5f)."""
        return int(_f32(self.widthf(code) + 0.5))

    def lengthf(self, string: Text) -> float:
        """glutStrokeLengthf: the widest line, summed in float; '\\n' starts a new line,
        codes without a character (and 128..255) add nothing."""
        longest = line = 0.0
        for c in _codes(string):
            if c >= self.quantity:
                continue
            if c == 10:
                longest = max(longest, line)
                line = 0.0
            elif self._glyphs[c] is not None:
                line = _f32(line + self._glyphs[c].advance)
        return max(longest, line)

    def length(self, string: Text) -> int:
        """glutStrokeLength: (int)(glutStrokeLengthf + 0.5f)."""
        return int(_f32(self.lengthf(string) + 0.5))

    def string(self, string: Text) -> List[Tuple[Tuple[np.ndarray, ...], Point]]:
        """glutStrokeString, in order: (strokes drawn, then the glTranslatef (dx, dy)) per step.
        A '\\n' is ((), (-x, -height)), x the line's advances summed in float. No join dots."""
        steps = []
        x = 0.0
        for c in _codes(string):
            if c >= self.quantity:
                continue
            if c == 10:
                steps.append(((), (-x, -self.height)))
                x = 0.0
            elif self._glyphs[c] is not None:
                g = self._glyphs[c]
                steps.append((g.strokes, (g.advance, 0.0)))
                x = _f32(x + g.advance)
        return steps


@functools.lru_cache(maxsize=None)
def _bitmap(font_id: int) -> BitmapFont:
    return BitmapFont(font_id)


@functools.lru_cache(maxsize=None)
def _stroke(font_id: int) -> StrokeFont:
    return StrokeFont(font_id)


def bitmap_font(font_id: object) -> Optional[BitmapFont]:
    """The bitmap font of that id (loaded once), or None: freeglut's fghFontByID."""
    if isinstance(font_id, BitmapFont):
        return font_id
    try:
        font_id = operator.index(font_id)
    except TypeError:
        return None
    return _bitmap(font_id) if font_id in BITMAP_FONTS else None


def stroke_font(font_id: object) -> Optional[StrokeFont]:
    """The stroke font of that id (loaded once), or None: freeglut's fghStrokeByID."""
    if isinstance(font_id, StrokeFont):
        return font_id
    try:
        font_id = operator.index(font_id)
    except TypeError:
        return None
    return _stroke(font_id) if font_id in STROKE_FONTS else None


def bitmap_width(font: object, character: int) -> int:
    """glutBitmapWidth: 0 for a character outside 1..255 or a font that is not a bitmap font."""
    f = bitmap_font(font)
    return f.width(character) if f else 0


def bitmap_length(font: object, string: Text) -> int:
    """glutBitmapLength."""
    f = bitmap_font(font)
    return f.length(string) if f else 0


def bitmap_height(font: object) -> int:
    """glutBitmapHeight."""
    f = bitmap_font(font)
    return f.height if f else 0


def stroke_width(font: object, character: int) -> int:
    """glutStrokeWidth."""
    f = stroke_font(font)
    return f.width(character) if f else 0


def stroke_widthf(font: object, character: int) -> float:
    """glutStrokeWidthf."""
    f = stroke_font(font)
    return f.widthf(character) if f else 0.0


def stroke_length(font: object, string: Text) -> int:
    """glutStrokeLength."""
    f = stroke_font(font)
    return f.length(string) if f else 0


def stroke_lengthf(font: object, string: Text) -> float:
    """glutStrokeLengthf."""
    f = stroke_font(font)
    return f.lengthf(string) if f else 0.0


def stroke_height(font: object) -> float:
    """glutStrokeHeight (a GLfloat)."""
    f = stroke_font(font)
    return f.height if f else 0.0
