"""Converts freeglut's font sources into fixedgl/data/font_*.json.

    python scripts/make_font_data.py SRC            # SRC: a folder holding freeglut's src/*.c
    python scripts/make_font_data.py --git REPO REV # or read them from a freeglut git repository

freeglut's sources are read, never copied: only the JSON goes into fixedgl.
Bitmap fonts: {"name", "height", "xorig", "yorig", "glyphs": 256 x [width, hex rows]},
the rows as glBitmap reads them (bottom row first, ceil(width / 8) bytes a row).
Stroke fonts: {"name", "height", "glyphs": 128 x (null | [advance, [[x, y, x, y, ...], ...]])},
the numbers as freeglut's float literals spell them.
"""
import argparse
import json
import os
import re
import subprocess
import sys

BITMAP_FONTS = {  # file stem: freeglut's SFG_Font
    "8_by_13": "fgFontFixed8x13",
    "9_by_15": "fgFontFixed9x15",
    "times_roman_10": "fgFontTimesRoman10",
    "times_roman_24": "fgFontTimesRoman24",
    "helvetica_10": "fgFontHelvetica10",
    "helvetica_12": "fgFontHelvetica12",
    "helvetica_18": "fgFontHelvetica18",
}
STROKE_FONTS = {  # file stem: (source file, freeglut's SFG_StrokeFont)
    "stroke_roman": ("fg_stroke_roman.c", "fgStrokeRoman"),
    "stroke_mono_roman": ("fg_stroke_mono_roman.c", "fgStrokeMonoRoman"),
}
NUM = r"-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?"


def _num(text):
    """A C float literal as JSON number text, e.g. '104.762f' -> 104.762."""
    text = text.strip().rstrip("fF")
    if not re.fullmatch(NUM, text):
        raise ValueError(f"not a number: {text!r}")
    return json.loads(text if "." not in text or not text.endswith(".") else text + "0")


def _strip_comments(src):
    return re.sub(r"/\*.*?\*/", "", src, flags=re.S)


def bitmap_fonts(src):
    src = _strip_comments(src)
    arrays = {m[1]: [int(v) for v in m[2].split(",") if v.strip()]
              for m in re.finditer(r"static const GLubyte (\w+)\[\]\s*=\s*\{([^}]*)\}", src)}
    maps = {m[1]: re.findall(r"\w+", m[2])
            for m in re.finditer(r"static const GLubyte\*\s*(\w+)\[\]\s*=\s*\{([^}]*)\}", src)}
    fonts = {}
    for m in re.finditer(r"SFG_Font (\w+)\s*=\s*\{\s*\"([^\"]*)\"\s*,([^}]*)\}", src):
        quantity, height, cmap, xorig, yorig = [v.strip() for v in m[3].split(",")]
        quantity, height = int(quantity), int(height)
        faces = maps[cmap]
        if faces[-1] == "NULL":  # the map ends with a NULL sentinel
            faces = faces[:-1]
        assert quantity == 256 == len(faces), (m[1], quantity, len(faces))
        glyphs = []
        for name in faces:
            face = arrays[name]
            width = face[0]
            size = (width + 7) // 8 * height
            assert len(face) == 1 + size, (name, len(face), size)
            glyphs.append([width, bytes(face[1:]).hex()])
        fonts[m[1]] = {"name": m[2], "height": height, "xorig": _num(xorig),
                       "yorig": _num(yorig), "glyphs": glyphs}
    return fonts


def stroke_font(src, font_name):
    src = _strip_comments(src)
    verts = {m[1]: [_num(v) for v in re.findall(r"[-\d.eE+]+f?", m[2])]
             for m in re.finditer(r"static const SFG_StrokeVertex (\w+)\[\]\s*=\s*\{(.*?)\};", src, re.S)}
    strips = {}
    for m in re.finditer(r"static const SFG_StrokeStrip (\w+)\[\]\s*=\s*\{(.*?)\};", src, re.S):
        strips[m[1]] = [(int(n), None if v == "NULL" else v)
                        for n, v in re.findall(r"\{\s*(\d+)\s*,\s*(\w+)\s*\}", m[2])]
    chars = {}
    for m in re.finditer(r"static const SFG_StrokeChar (\w+)\s*=\s*\{([^,]+),(\d+),(\w+)\}", src):
        right, number, strip_name = _num(m[2]), int(m[3]), m[4]
        out = []
        for n, v in strips[strip_name][:number]:
            xy = verts[v] if v else []
            assert len(xy) == 2 * n, (m[1], v, len(xy), n)
            out.append(xy)
        assert len(out) == number, m[1]
        chars[m[1]] = [right, out]
    table = re.search(r"static const SFG_StrokeChar \*\s*\w+\[\]\s*=\s*\{(.*?)\};", src, re.S)[1]
    entries = [e.strip() for e in table.split(",")]
    m = re.search(r"SFG_StrokeFont " + font_name + r"\s*=\s*\{\s*\"([^\"]*)\"\s*,\s*(\d+)\s*,([^,]+),", src)
    quantity = int(m[2])
    assert len(entries) == quantity, (font_name, len(entries), quantity)
    glyphs = [None if e in ("0", "NULL") else chars[e.lstrip("&")] for e in entries]
    return {"name": m[1], "height": _num(m[3]), "glyphs": glyphs}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src", nargs="?", help="folder with fg_font_data.c, fg_stroke_roman.c, fg_stroke_mono_roman.c")
    ap.add_argument("--git", nargs=2, metavar=("REPO", "REV"), help="read src/*.c at REV of a freeglut repository")
    ap.add_argument("--out", default=os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "fixedgl", "data")))
    args = ap.parse_args()
    if bool(args.src) == bool(args.git):
        ap.error("give SRC or --git REPO REV")

    def read(name):
        if args.git:
            repo, rev = args.git
            return subprocess.run(["git", "-C", repo, "show", f"{rev}:src/{name}"], check=True,
                                  capture_output=True, text=True).stdout
        with open(os.path.join(args.src, name), encoding="latin-1") as f:
            return f.read()

    bitmaps = bitmap_fonts(read("fg_font_data.c"))
    out = {stem: bitmaps[c_name] for stem, c_name in BITMAP_FONTS.items()}
    for stem, (file, c_name) in STROKE_FONTS.items():
        out[stem] = stroke_font(read(file), c_name)
    for stem, data in out.items():
        path = os.path.join(args.out, f"font_{stem}.json")
        with open(path, "w") as f:
            json.dump(data, f, separators=(",", ":"))
            f.write("\n")
        print(path, os.path.getsize(path), file=sys.stderr)


if __name__ == "__main__":
    main()
