#!/usr/bin/env python3
"""Adds to fixedgl/enums.py's table every constant of PyOpenGL's namespaces that it lacks.

The names: OpenGL.GL.VERSION.GL_1_0 ... GL_2_1 (what GL 1.0 to 2.1 define), OpenGL.GLU
and OpenGL.GLUT; the values: PyOpenGL's. Names already in the table keep their line
(and value: tests/test_enums.py checks them, and keeps freeglut's where PyOpenGL's are
wrong). New lines go after the last line of their prefix, in PyOpenGL's name order.
GLUT's font ids (pointers in PyOpenGL) are fixedgl.fonts' and not in the table.
Run it with the venv that has PyOpenGL, then scripts/generate_api.py.
"""
import importlib
import os
import re
from pathlib import Path

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

ROOT = Path(__file__).resolve().parent.parent
ENUMS = ROOT / "fixedgl" / "enums.py"
VERSIONS = ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0", "2_1")


def pyopengl_constants():
    """{prefix: [(name, value)]} of PyOpenGL's integer and float constants."""
    from OpenGL import GLU, GLUT
    from OpenGL.constant import Constant
    out = {"GL_": {}, "GLU_": {}, "GLUT_": {}}
    modules = [importlib.import_module(f"OpenGL.GL.VERSION.GL_{v}") for v in VERSIONS]
    for prefix, mods in (("GL_", modules), ("GLU_", [GLU]), ("GLUT_", [GLUT])):
        for m in mods:
            for name in sorted(dir(m)):
                v = getattr(m, name)
                if not name.startswith(prefix) or isinstance(v, bool):
                    continue
                if prefix == "GL_" and name.startswith(("GLU_", "GLUT_")):
                    continue
                if isinstance(v, (int, Constant)) and not isinstance(v, type):
                    out[prefix].setdefault(name, float(v) if isinstance(v, float) else int(v))
    return out


def fmt(name, value):
    if isinstance(value, float):
        return f"{name} {value!r}"
    return f"{name} {value:#06X}".replace("0X", "0x")


def main():
    text = ENUMS.read_text()
    start = text.index('_TABLE = """\n') + len('_TABLE = """\n')
    end = text.index('"""', start)
    lines = text[start:end].splitlines()
    have = {ln.split()[0] for ln in lines if ln.strip()}
    added = 0
    for prefix, table in pyopengl_constants().items():
        new = [fmt(n, v) for n, v in table.items() if n not in have]
        last = max(i for i, ln in enumerate(lines) if re.match(prefix + r"[A-Z0-9]", ln))
        lines[last + 1:last + 1] = new
        added += len(new)
    ENUMS.write_text(text[:start] + "\n".join(lines) + "\n" + text[end:])
    print(f"added {added} constants")


if __name__ == "__main__":
    main()
