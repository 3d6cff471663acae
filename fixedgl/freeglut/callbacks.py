"""Callback registration and dispatch (fg_callbacks.c): each window's callbacks, and
each input event delivered to them with glutGetModifiers' value."""
from __future__ import annotations

from ..errors import Error
from ..events import Input, K


def _default_reshape(width, height):
    from .. import GL
    GL.glViewport(0, 0, width, height)


class Callbacks:
    """Registers the current window's callbacks and calls them.

    `closed(window)` is called after the close callback when the user closes a window.
    """

    def __init__(self, windows, state, closed):
        self.windows = windows      # Windows
        self.state = state          # GlutState (key repeat)
        self.closed = closed
        self.modifiers = None       # set only while an input callback runs (glutGetModifiers)

    def set(self, slot: str, func) -> None:
        """glut*Func for the current window; None unregisters (not for display)."""
        if slot == "display" and func is None:
            raise Error("a NULL display callback is not permitted (glutDisplayFunc)")
        win = self.windows.window()
        if func is None:
            win.cb.pop(slot, None)
        else:
            win.cb[slot] = func

    def call(self, win, slot: str, args, mods: int | None = None) -> None:
        """Call `win`'s callback `slot`, if any, with `win` current."""
        func = win.cb.get(slot)
        if func is None:
            return
        self.windows.set_current(win)
        self.modifiers = mods
        try:
            func(*args)
        finally:
            self.modifiers = None

    def reshape(self, win) -> None:
        """The reshape callback (default: the viewport) and a redisplay."""
        self.windows.set_current(win)
        win.cb.get("reshape", _default_reshape)(win.ctx.width, win.ctx.height)
        win.redisplay = True

    def dispatch(self, win, ev: Input) -> None:
        """Deliver one input event to `win` (None: the current or first window)."""
        windows = self.windows
        if win is None:
            win = windows.current or next(iter(windows.values()), None)
        if win is None or win.closing:
            return
        kind, args = ev.kind, ev.args
        windows.set_current(win)
        menus = self.state.menus
        if kind in ("mouse", "motion") and menus.popup is not None:    # an open popup takes the pointer
            win.pointer = args[-2:]
            if kind == "motion":
                menus.popup_motion(*args)
            else:
                menus.pressed(menus.popup_window, next(iter(menus.popup_window.menus)), args[1],
                              args[2], args[3], True, windows.set_current)
            return
        if kind == "reshape":
            win.ctx.resize(*args)
            self.reshape(win)
        elif kind == "close":
            self.call(win, "close", ())         # freeglut's WM close handling
            self.closed(win)
        elif kind == "refresh":
            win.ctx.present(frame=False)        # the window system shows the frame again
        elif kind == "visibility":
            win.visible = args[0] == K.VISIBLE
            win.redisplay = win.redisplay or win.visible
            self.call(win, "visibility", args)
        elif kind == "entry":
            self.call(win, "entry", args)
        elif kind == "motion":
            win.pointer = args
            self.call(win, "motion" if win.buttons else "passive", args, ev.mods)
        elif kind == "menu":
            self.state.menus.choose(win, args[0], args[1], windows.set_current)
        elif kind == "mouse" and args[0] in win.menus:
            button, state, x, y = args          # the menu opens instead of the mouse callback
            win.pointer = (x, y)
            self.state.menus.pressed(win, button, state, x, y, win.windowed, windows.set_current)
        elif kind == "mouse":
            button, state, x, y = args
            win.pointer = (x, y)
            (win.buttons.add if state == K.DOWN else win.buttons.discard)(button)
            if button in (3, 4) and "wheel" in win.cb:
                if state == K.DOWN:
                    self.call(win, "wheel", (0, 1 if button == 3 else -1, x, y), ev.mods)
            else:
                self.call(win, "mouse", args, ev.mods)
        elif kind in ("keyboard", "special"):
            key, down = args
            if ev.repeat and (win.ignore_repeat or self.state.key_repeat == K.KEY_REPEAT_OFF):
                return
            self.call(win, kind if down else kind + "_up", (key,) + tuple(win.pointer), ev.mods)
