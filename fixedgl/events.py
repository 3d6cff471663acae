"""Input events for the GLUT loop, from the window system or a script.

The loop (fixedgl.freeglut) and the glfw window (window.py) both use these, so
window.py needs nothing of the loop. An Input carries freeglut's codes: keys as
bytes, GLUT_KEY_*, mouse buttons, the wheel as buttons 3 and 4.
"""
from __future__ import annotations

from types import SimpleNamespace
from typing import NamedTuple

from .enums import GLUT as _E

K = SimpleNamespace(**{k[5:]: v for k, v in _E.items()})   # K.DOWN is GLUT_DOWN


class Input(NamedTuple):
    """One input event for a window, from the window system or a script."""
    kind: str            # keyboard, special, mouse, motion, entry, visibility, reshape, close, refresh
    args: tuple = ()
    mods: int = 0
    repeat: bool = False


def typed(char: str, mods: int) -> bytes:
    """The byte freeglut (X11) delivers for a key typed with modifiers."""
    if mods & K.ACTIVE_SHIFT and "a" <= char <= "z":
        char = char.upper()
    if mods & K.ACTIVE_CTRL and ("a" <= char.lower() <= "z" or char in "@[\\]^_"):
        char = chr(ord(char.upper()) & 0x1F)
    return char.encode("latin-1")
