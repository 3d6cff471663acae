"""The current context: the one place that knows which context GL calls go to.

As Mesa's GET_CURRENT_CONTEXT, `context()` is the one accessor. Making a context
current (or dropping it) rebinds the hot-path names of the modules that asked
for it with `on_bind` (GL.py: its recorder's list methods, so a glVertex3f is one
list extend). Before any context exists, calls go to a State with no renderer.
"""
from typing import Callable, List

from .state import State

_context = None
_state = State()
_binders: List[Callable[[State], None]] = []


def context():
    """The current context (a context.Context), or None."""
    return _context


def state() -> State:
    """The State GL calls go to: the current context's, or one that draws nothing."""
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
    """ctx is gone: if it was current, later calls go to a State with no context."""
    global _context
    if _context is ctx:
        _context = None
        _bind(State())


def bind(state) -> None:
    """Send GL calls to `state` for now: a State, or a display-list compiler that looks
    like one (lists.py, between glNewList and glEndList); the current context stays."""
    _bind(state)


def _bind(state: State) -> None:
    global _state
    _state = state
    for binder in _binders:
        binder(state)
