"""GLUT game mode (fg_gamemode.c) as freeglut behaves under Xvfb: the game mode string
is parsed and read back, but the display mode cannot change, so glutEnterGameMode
warns and returns 0 (no game mode window), GLUT_GAME_MODE_POSSIBLE is 0 and
glutLeaveGameMode has nothing to leave. fixedgl never changes the display mode."""
from __future__ import annotations

import re

from ..events import K
from .init import notice

# freeglut tries these sscanf formats in turn; each writes the values it read before
# failing, so a later format starts from what an earlier one left
_FORMATS = ("%ix%i:%i@%i", "%ix%i:%i", "%ix%i@%i", "%ix%i", ":%i@%i", ":%i", "@%i")
_NAMES = {"%ix%i:%i@%i": "whdr", "%ix%i:%i": "whd", "%ix%i@%i": "whr", "%ix%i": "wh", ":%i@%i": "dr",
          ":%i": "d", "@%i": "r"}
_INT = re.compile(r"\s*([+-]?)(0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)")


def _scan(text: str, fmt: str) -> list[int]:
    """The values C's sscanf(text, fmt) assigns (its return value is their number)."""
    values, pos = [], 0
    for part in re.findall(r"%i|.", fmt):
        if part == "%i":
            m = _INT.match(text, pos)
            if m is None:
                break
            digits = m.group(2)
            base = 16 if digits[:2].lower() == "0x" else 8 if digits.startswith("0") and len(digits) > 1 else 10
            v = int(digits, base)
            values.append(-v if m.group(1) == "-" else v)
            pos = m.end()
        elif text[pos:pos + 1] == part:
            pos += 1
        else:
            break
    return values


def game_mode_string(state, text: str) -> None:
    found = dict(w=-1, h=-1, d=-1, r=-1)
    for fmt in _FORMATS:
        values = _scan(text, fmt)
        found.update(zip(_NAMES[fmt], values))
        if len(values) == len(_NAMES[fmt]):
            break
    else:
        notice(f"unable to parse game mode string `{text}'")
    state.game_mode = (found["w"], found["h"], found["d"], found["r"])


def enter_game_mode(state) -> int:
    notice("failed to change screen settings")
    return 0


def game_mode_get(state, what: int) -> int:
    w, h, d, r = state.game_mode
    values = {K.GAME_MODE_ACTIVE: 0, K.GAME_MODE_POSSIBLE: 0, K.GAME_MODE_WIDTH: w, K.GAME_MODE_HEIGHT: h,
              K.GAME_MODE_PIXEL_DEPTH: d, K.GAME_MODE_REFRESH_RATE: r, K.GAME_MODE_DISPLAY_CHANGED: 0}
    if what in values:
        return values[what]
    notice(f"Unknown gamemode get: {what}")
    return -1
