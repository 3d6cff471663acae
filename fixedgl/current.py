"""The current context: the one place that knows which context GL calls go to.

As Mesa's GET_CURRENT_CONTEXT, `context()` is the one accessor. Making a context
current (or dropping it) rebinds the hot-path names of the modules that asked
for it with `on_bind` (GL.py: its recorder's list methods, so a glVertex3f is one
list extend).

With no fixedgl context, calls go to an `Unbound` State. Each call on it first looks
for a native GL context current on the thread (glfw, pygame, pyglet, Qt, SDL make
them; native.py asks GLX / EGL / WGL / CGL): if there is one fixedgl did not make, it
attaches to it (attached.py) and the State becomes that context's, with whatever the
program set before. Without one, state calls work as on any State, and the calls that
draw or read pixels raise fixedgl.Error naming the fix: nothing is drawn silently and
no headless context is made behind the program's back.
"""
from typing import Callable, List

from . import native
from .enums import GL as _GL
from .errors import Error
from .state import CLEAR_BITS, State

_RENDER = _GL["GL_RENDER"]

_context = None
_binders: List[Callable[[State], None]] = []
owned = set()            # native (api, handle) of the contexts fixedgl made: never attached to
attached = {}            # native (api, handle) -> AttachedContext

NO_CONTEXT = ("{what} needs a GL context, and there is none: call "
              "fixedgl.context.create_headless() (offscreen), glutCreateWindow (a GLUT window), "
              "or make your own window's OpenGL 3.3 context current first (e.g. "
              "glfw.make_context_current(window)); fixedgl then draws into it")
RELEASED = ("{what}: the GL context was released (Context.release()) or detached "
            "(fixedgl.context.detach()); make another context current, attach() again, or create "
            "one (fixedgl.context.create_headless(), glutCreateWindow)")


_probing = [False]       # inside a probe (or building a State): no probe


class Unbound(State):
    """The State of no fixedgl context: attaches to a native context when one is
    current, else keeps state and refuses to draw."""

    def __init__(self, released=False):
        _probing[0] = True
        try:
            super().__init__()
        finally:
            _probing[0] = False
        object.__setattr__(self, "_released", released)

    def __getattribute__(self, name):
        if not _probing[0]:
            _probing[0] = True
            try:
                _try_attach(self)
            finally:
                _probing[0] = False
        return object.__getattribute__(self, name)

    def no_context(self, what):
        msg = RELEASED if object.__getattribute__(self, "_released") else NO_CONTEXT
        raise Error(msg.format(what=what))

    def flush(self):
        if self.rec and self.selection.mode == _RENDER:     # GL_RENDER: there is something to draw
            self.rec.take()
            self.no_context("drawing (glBegin / glEnd)")
        super().flush()

    def clear(self, mask):
        if self.selection.mode == _RENDER and not (mask & ~CLEAR_BITS) and self.rec.mode is None:
            self.no_context("glClear")
        return super().clear(mask)

    def draw_mesh(self, key, build):
        if self.selection.mode == _RENDER and self.rec.mode is None:
            self.no_context("drawing a GLUT or GLU shape")
        return super().draw_mesh(key, build)


def _try_attach(state):
    key = native.current()
    if key is None or key in owned:
        return
    from . import attached as _attached
    if key in _attached.refused:            # detach()ed: not again until attach()
        return
    ctx = attached.get(key)
    if ctx is None:
        _attached.attach(state=state)
    else:
        ctx.make_current()


_state: State = Unbound()


def context():
    """The current context (a context.Context), or None."""
    return _context


def state() -> State:
    """The State GL calls go to: the current context's, or an Unbound one."""
    return _state


def on_bind(binder: Callable[[State], None]) -> None:
    """Call binder(state) now and whenever the current State changes."""
    _binders.append(binder)
    binder(_state)


def make_current(ctx) -> None:
    """Send GL calls to ctx (its State may be new: Context.reset)."""
    global _context
    _context = ctx
    _bind(ctx.state)


def drop(ctx) -> None:
    """ctx is gone: if it was current, later calls go to an Unbound State."""
    global _context
    if _context is ctx:
        _context = None
        _bind(Unbound(True))


def bind(state) -> None:
    """Send GL calls to `state` for now: a State, or a display-list compiler that looks
    like one (lists.py, between glNewList and glEndList); the current context stays."""
    _bind(state)


def _bind(state: State) -> None:
    global _state
    _state = state
    for binder in _binders:
        binder(state)
