"""GLUT windows (fg_window.c): create, destroy, the current window, window controls.

Headless a window is an offscreen context (context.py); otherwise a glfw window
(fixedgl/window.py's WindowContext). Both draw into the same kind of framebuffer.
"""
from __future__ import annotations

from .. import context, current
from .. import window as glfw_window
from ..errors import Error
from ..events import Input, K
from .init import NO_DISPLAY, display_available

_spares = []               # offscreen contexts of destroyed headless windows, for reuse


class Window:
    """A GLUT window: its context (offscreen or glfw), callbacks and pending work."""

    def __init__(self, wid, ctx, title, x, y):
        self.id = wid
        self.ctx = ctx
        self.title = title
        self.x, self.y = x, y
        self.cb = {}                # callback slot -> function
        self.init_work = True       # visibility and reshape before the first display
        self.redisplay = True
        self.visible = True
        self.closing = False
        self.fullscreen = False
        self.cursor = K.CURSOR_INHERIT
        self.ignore_repeat = False
        self.pointer = (0, 0)
        self.buttons = set()
        self.menus = {}             # button -> the menu attached to it (menus.Menu)
        self.post = lambda ev: None  # queues an Input for this window (set by Windows.create)

    @property
    def windowed(self) -> bool:
        return hasattr(self.ctx, "window")

    def position(self) -> tuple[int, int]:
        return self.ctx.position() if self.windowed else (self.x, self.y)

    def border(self) -> tuple[int, int]:
        return self.ctx.border() if self.windowed else (0, 0)

    # -- window controls ------------------------------------------------------------

    def set_title(self, title: str | bytes) -> None:
        self.title = title.decode() if isinstance(title, bytes) else str(title)
        if self.windowed:
            self.ctx.set_title(self.title)

    def move(self, x: int, y: int) -> None:
        """glutPositionWindow."""
        self.x, self.y = int(x), int(y)
        if self.windowed:
            self.ctx.set_position(self.x, self.y)

    def reshape(self, w: int, h: int) -> None:
        """glutReshapeWindow: a window asks the window system; headless it is an event."""
        if self.windowed:
            self.ctx.set_size(w, h)
        else:
            self.post(Input("reshape", (int(w), int(h))))

    def full_screen(self, on: bool | None) -> None:
        """Headless there is no screen to fill: the window keeps its size (only the flag)."""
        on = (not self.fullscreen) if on is None else on
        if self.windowed and on != self.fullscreen:
            self.ctx.set_fullscreen(on)
        self.fullscreen = on

    def set_cursor(self, cursor: int) -> None:
        self.cursor = int(cursor)
        if self.windowed:
            self.ctx.set_cursor(self.cursor)

    def warp_pointer(self, x: int, y: int) -> None:
        if self.windowed:
            self.ctx.warp(x, y)
        self.post(Input("motion", (int(x), int(y))))   # freeglut reports the warp

    def swap_buffers(self) -> None:
        self.ctx.present()


def _offscreen(w, h, stencil, double, alpha, samples):
    for i, ctx in enumerate(_spares):
        if ctx.stencil == stencil and ctx.alpha == alpha and ctx.samples == min(samples, ctx.mgl.max_samples):
            del _spares[i]
            ctx.make_current()              # its GL context, before it makes new buffers
            ctx.double = double             # before reset: the new state reads it
            ctx.reset(w, h)
            return ctx
    return context.create_headless(w, h, stencil=stencil, double=double, alpha=alpha, samples=samples)


class Windows(dict):
    """The GLUT windows, id -> Window in creation order, and the current one."""

    def __init__(self):
        super().__init__()
        self.current = None
        self.next_id = 1

    def create(self, title: str | bytes, state, post) -> Window:
        """A window of glutInitWindowSize / Position and the display mode in `state`
        (a GlutState); `post(window, input)` queues its events."""
        title = title.decode() if isinstance(title, bytes) else str(title)
        (x, y), (w, h) = state.init_pos, state.window_size()
        stencil, double = bool(state.display_mode & K.STENCIL), bool(state.display_mode & K.DOUBLE)
        alpha = bool(state.display_mode & K.ALPHA)     # without GLUT_ALPHA: an RGB visual, as on X11
        samples = state.samples if state.display_mode & K.MULTISAMPLE else 0
        if state.headless:
            ctx = _offscreen(w, h, stencil, double, alpha, samples)
        else:
            if not display_available():
                raise Error(NO_DISPLAY)
            try:
                ctx = glfw_window.WindowContext(title, x, y, w, h, stencil, double, alpha, samples)
            except Error as e:
                raise Error(f"{e}; FIXEDGL_HEADLESS=1 runs headless") from None
        win = Window(self.next_id, ctx, title, max(x, 0), max(y, 0))
        win.post = lambda ev, win=win: post(win, ev)
        if win.windowed:
            ctx.on_input = win.post
        self.next_id += 1
        self[win.id] = win
        self.set_current(win)
        return win

    def window(self, wid: int | None = None) -> Window:
        """The window `wid` (default: the current one); Error if there is none."""
        win = self.current if wid is None else self.get(wid)
        if win is None or win.closing:
            raise Error("no current GLUT window: call glutCreateWindow first" if wid is None
                        else f"no GLUT window {wid}")
        return win

    def set_current(self, win: Window) -> None:
        self.current = win
        if current.context() is not win.ctx:
            win.ctx.make_current()

    def destroy(self, win: Window) -> None:
        """Mark `win` closing; close_pending() releases it."""
        win.closing = True
        if self.current is win:
            self.current = None

    def close_pending(self) -> None:
        """Release the windows marked closing (headless contexts are kept for reuse)."""
        for win in [w for w in self.values() if w.closing]:
            del self[win.id]
            if win.windowed:
                win.ctx.release()
            else:
                _spares.append(win.ctx)
                while len(_spares) > 2:
                    _spares.pop(0).release()
