"""Scripted input: FIXEDGL_INPUT / script() events parsed into Inputs, and the queue
that holds them until their frame or their time (syntax in fixedgl.freeglut's docstring)."""
from __future__ import annotations

import heapq
import math
import re
from typing import NamedTuple

from ..enums import GLUT as _E
from ..errors import Error
from ..events import Input, K, typed


class Scripted(NamedTuple):
    at: float            # frame number, or virtual ms for a timed event
    seq: int
    input: Input


_KEY_NAMES = {"space": " ", "enter": "\r", "return": "\r", "tab": "\t", "esc": "\x1b",
              "escape": "\x1b", "backspace": "\x08", "delete": "\x7f", "colon": ":",
              "semicolon": ";", "plus": "+"}
_MODS = {"shift": K.ACTIVE_SHIFT, "ctrl": K.ACTIVE_CTRL, "control": K.ACTIVE_CTRL,
         "alt": K.ACTIVE_ALT, "super": K.ACTIVE_SUPER}
_BUTTONS = {"left": K.LEFT_BUTTON, "middle": K.MIDDLE_BUTTON, "right": K.RIGHT_BUTTON,
            "wheelup": 3, "wheeldown": 4}


def _split_mods(text):
    """'ctrl+shift+a' -> (mods, 'a'); a lone or trailing '+' is the key itself."""
    if text == "+" or text.endswith("++"):
        head, key = text[:-2], "+"
    else:
        head, _, key = text.rpartition("+")
    mods = 0
    for m in filter(None, head.split("+")):
        if m.lower() not in _MODS:
            raise ValueError(f"unknown modifier {m!r}")
        mods |= _MODS[m.lower()]
    return mods, key


def _char(name):
    if len(name) == 1:
        return name
    if name.lower() in _KEY_NAMES:
        return _KEY_NAMES[name.lower()]
    raise ValueError(f"unknown key {name!r}")


def _special_code(name):
    if name.isdigit():
        return int(name)
    code = _E.get("GLUT_KEY_" + name.upper())
    if code is None:
        raise ValueError(f"unknown special key {name!r}")
    return code


def _button(name):
    return int(name) if name.isdigit() else _BUTTONS[name.lower()]


def _inputs(kind, args):
    """The Input events of one scripted event."""
    kind = kind.lower()
    if kind in ("key", "keydown", "keyup"):
        mods, k = _split_mods(args[0])
        key = typed(_char(k), mods)
        return [Input("keyboard", (key, down), mods)
                for down in {"key": (True, False), "keydown": (True,), "keyup": (False,)}[kind]]
    if kind in ("special", "specialdown", "specialup"):
        mods, k = _split_mods(args[0])
        code = _special_code(k)
        return [Input("special", (code, down), mods)
                for down in {"special": (True, False), "specialdown": (True,), "specialup": (False,)}[kind]]
    if kind == "mouse":
        mods, b = _split_mods(args[0])
        state = {"down": K.DOWN, "up": K.UP}[args[1].lower()]
        return [Input("mouse", (_button(b), state, int(args[2]), int(args[3])), mods)]
    if kind == "click":
        mods, b = _split_mods(args[0])
        x, y = int(args[1]), int(args[2])
        return [Input("mouse", (_button(b), s, x, y), mods) for s in (K.DOWN, K.UP)]
    if kind == "move":
        return [Input("motion", (int(args[0]), int(args[1])))]
    if kind == "reshape":
        return [Input("reshape", (int(args[0]), int(args[1])))]
    if kind == "close":
        return [Input("close")]
    if kind == "menu":
        button = _button(args[0]) if len(args) == 2 else None
        return [Input("menu", (button, int(args[-1])))]
    raise ValueError(f"unknown event kind {kind!r}")


def parse_script(text: str) -> list[tuple[float, bool, Input]]:
    """[(at, timed, Input)] for a FIXEDGL_INPUT string."""
    events = []
    for item in re.split(r"[;\n]", text):
        item = item.strip()
        if not item:
            continue
        try:
            when, kind, *args = [p.strip() for p in item.split(":")]
            timed = when.startswith("@")
            at = float(when[1:]) if timed else int(when)
            if not math.isfinite(at):
                raise ValueError(f"the time {when[1:]!r} is not a finite number of milliseconds")
            events += [(at, timed, i) for i in _inputs(kind, args)]
        except (ValueError, IndexError, KeyError) as e:
            raise Error(f"scripted input {item!r}: {e or 'bad event'}; the syntax is "
                        "FRAME:KIND[:ARGS] or @MS:KIND[:ARGS] "
                        "(see fixedgl/freeglut/__init__.py)") from None
    return events


class Script:
    """Scripted events waiting for their frame or their virtual time, each in order."""

    def __init__(self):
        self._frames = []           # heaps of Scripted: at a frame number
        self._times = []            # and at a time (ms)
        self._count = 0

    def __bool__(self):
        return bool(self._frames or self._times)

    def add(self, events: list[tuple[float, bool, Input]]) -> None:
        for at, timed, ev in events:
            self._count += 1
            heapq.heappush(self._times if timed else self._frames, Scripted(at, self._count, ev))

    def due(self, count: int, now: float, force: bool = False) -> list[Input]:
        """Take the events due once `count` frames are drawn, at `now` ms (force: the next
        one, now)."""
        out = []
        while self._frames and (self._frames[0].at <= count or force):
            out.append(heapq.heappop(self._frames).input)
            force = False
        while self._times and (self._times[0].at <= now or force):
            out.append(heapq.heappop(self._times).input)
            force = False
        return out

    def pending(self, count: int, now: float) -> bool:
        """Whether an event is due."""
        return bool((self._frames and self._frames[0].at <= count)
                    or (self._times and self._times[0].at <= now))

    def next_time(self) -> float | None:
        """When the next timed event is due (ms), if there is one."""
        return self._times[0].at if self._times else None

    def awaits_frames(self) -> bool:
        """Whether events wait for a frame number."""
        return bool(self._frames)
