"""The GLUT menu popup of a glfw window: each open menu's box, drawn on the CPU with
freeglut's menu font (Helvetica 18) and copied onto the window after the frame. The
frame itself (glReadPixels, FIXEDGL_OUTPUT) never holds it, as freeglut's menus are
windows of their own."""
from __future__ import annotations

import numpy as np

from . import fonts

BORDER = 2
PAD = 4
BACKGROUND = (191, 191, 191, 255)
HIGHLIGHT = (128, 128, 128, 255)
TEXT = (0, 0, 0, 255)
EDGE = (64, 64, 64, 255)


def _font():
    return fonts.bitmap_font(fonts.GLUT_BITMAP_HELVETICA_18)


def entry_height() -> int:
    return _font().height + PAD


def box_size(labels) -> tuple[int, int]:
    f = _font()
    width = max([f.length(lbl.encode("latin-1", "replace")) for lbl in labels] + [40]) + 2 * PAD + 12
    return width + 2 * BORDER, len(labels) * entry_height() + 2 * BORDER


def render(labels, submenu_flags, highlight) -> np.ndarray:
    """The menu box, RGBA top row first."""
    w, h = box_size(labels)
    img = np.empty((h, w, 4), np.uint8)
    img[:] = EDGE
    img[BORDER:h - BORDER, BORDER:w - BORDER] = BACKGROUND
    f, eh = _font(), entry_height()
    for i, label in enumerate(labels):
        top = BORDER + i * eh
        if i == highlight:
            img[top:top + eh, BORDER:w - BORDER] = HIGHLIGHT
        baseline = top + eh - PAD // 2 - 4
        x = BORDER + PAD
        for code in label.encode("latin-1", "replace"):
            g = f.face(code)
            stride = (g.width + 7) // 8
            for r in range(g.height):
                row = g.bitmap[r * stride:(r + 1) * stride]
                y = int(baseline + g.yorig - r)
                if not 0 <= y < h:
                    continue
                for c in range(g.width):
                    if row[c // 8] & (0x80 >> (c % 8)):
                        px = int(x - g.xorig + c)
                        if 0 <= px < w:
                            img[y, px] = TEXT
            x += g.xmove
        if submenu_flags[i]:                    # an arrow for a submenu
            cy = top + eh // 2
            for d in range(5):
                img[cy - 4 + d:cy + 5 - d, w - BORDER - PAD - 5 + d] = TEXT
    return img
