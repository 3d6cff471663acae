"""GL contexts: each owns one framebuffer, one State and one Renderer.

A headless context is a standalone EGL context through moderngl; a window
context (window.py) wraps a glfw window. Both draw into the same offscreen
framebuffer (RGBA8, 24-bit depth, 8-bit stencil on request), so a window shows
exactly what a headless run renders.
"""
import ctypes
import os

import numpy as np

from .errors import Error
from .rawgl import RawGL
from .state import State

_current = None

GL_RENDERBUFFER, GL_FRAMEBUFFER = 0x8D41, 0x8D40
GL_RGBA8, GL_DEPTH_COMPONENT24, GL_DEPTH24_STENCIL8 = 0x8058, 0x81A6, 0x88F0
GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT, GL_DEPTH_STENCIL_ATTACHMENT = 0x8CE0, 0x8D00, 0x821A

INSTALL_HINT = ("install Mesa's EGL and software drivers: "
                "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri "
                "(or run with a GPU driver that provides EGL)")


def current():
    return _current


def current_state():
    return _current.state if _current is not None else None


class Context:
    """A moderngl context plus the fixed-function state drawn into its framebuffer."""

    def __init__(self, mgl, width, height, stencil=False, double=False):
        from .pipeline import Renderer
        self.mgl = mgl
        clip_control = mgl.version_code >= 450 or "GL_ARB_clip_control" in mgl.extensions
        self.gl = RawGL(mgl.mglo._context.load, ["glClipControl"] if clip_control else [])
        self.stencil = stencil
        self.double = double
        self.width = self.height = 0
        self.fbo = None
        self.state = self._new_state(width, height)
        self.state.renderer = Renderer(mgl, self.gl)
        self.resize(width, height)
        self.make_current()

    def _new_state(self, width, height):
        state = State(width, height)
        state.bits = {"depth": 24, "stencil": 8 if self.stencil else 0, "double": self.double}
        return state

    def make_current(self):
        global _current
        if _current is not self:
            self._activate()
        _current = self
        from . import GL
        GL._bind(self.state)

    def _activate(self):
        """Bind this context's GL context and framebuffer (another one was current)."""
        self.mgl.__enter__()
        if self.fbo is not None:
            self.fbo.use()
            self.state.renderer.applied = None

    def reset(self, width=None, height=None):
        """Start over with default GL state (and a new size), keeping the GL context."""
        state = self._new_state(*self.state.viewport[2:])
        state.renderer = self.state.renderer
        state.renderer.applied = None
        self.state = state
        if width is not None:
            self.resize(width, height)
            state.viewport = state.scissor = (0, 0, self.width, self.height)
        self.make_current()

    def resize(self, width, height):
        """Make the framebuffer width x height, keeping nothing of the old one."""
        width, height = max(int(width), 1), max(int(height), 1)
        if (width, height) == (self.width, self.height):
            return
        if self.fbo is not None:
            for o in (self.fbo, self._color, self._depth):
                o.release()
        m = self.mgl
        self._color = m.renderbuffer((width, height), 4)
        self._depth = m.depth_renderbuffer((width, height))
        self.fbo = m.framebuffer(self._color, self._depth)
        if self.stencil:
            self._attach_depth_stencil(width, height)
        self.fbo.use()
        self.width, self.height = width, height
        self.state.renderer.height = height
        self.state.renderer.applied = None

    def _attach_depth_stencil(self, width, height):
        load = self.mgl.mglo._context.load
        fn = lambda name, *args: ctypes.CFUNCTYPE(None, *args)(load(name))
        gen = fn("glGenRenderbuffers", ctypes.c_int, ctypes.POINTER(ctypes.c_uint))
        bind = fn("glBindRenderbuffer", ctypes.c_uint, ctypes.c_uint)
        storage = fn("glRenderbufferStorage", ctypes.c_uint, ctypes.c_uint, ctypes.c_int, ctypes.c_int)
        attach = fn("glFramebufferRenderbuffer", ctypes.c_uint, ctypes.c_uint, ctypes.c_uint, ctypes.c_uint)
        rb = ctypes.c_uint()
        gen(1, ctypes.byref(rb))
        bind(GL_RENDERBUFFER, rb.value)
        storage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height)
        self.fbo.use()
        attach(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb.value)
        self._stencil_rb = rb.value

    @property
    def top_first(self):
        """Whether the framebuffer stores its top row first (see Renderer.top_first)."""
        return self.state.renderer.top_first

    def read(self, x, y, w, h, components=4, dtype="f1"):
        """Pixels of the window rectangle, bottom row first as glReadPixels gives them."""
        self.state.flush()
        rect = self.state.renderer.flipped((x, y, w, h))
        data = self.fbo.read(viewport=rect, components=components, dtype=dtype, alignment=1)
        px = np.frombuffer(data, dtype=np.uint8 if dtype == "f1" else np.float32).reshape(h, w, components)
        return px[::-1] if self.top_first else px

    def image(self):
        """The whole frame as RGBA uint8, top row first (for PNG output)."""
        return self.read(0, 0, self.width, self.height)[::-1].copy()

    def present(self):
        """Show the frame (a window copies it to the screen; headless does nothing)."""
        self.state.flush()

    def release(self):
        """Free the GL context. GL calls then go to a state with no context (nothing is
        drawn) until another context is made current."""
        global _current
        self.mgl.release()
        if _current is self:
            _current = None
            from . import GL
            GL._bind(State())


def create_headless(width=300, height=300, stencil=False, double=False):
    """A standalone EGL context with a width x height framebuffer."""
    try:
        import moderngl
    except ImportError as e:  # pragma: no cover
        raise Error("fixedgl needs moderngl: pip install moderngl") from e
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    try:
        mgl = moderngl.create_standalone_context(backend="egl", require=330)
    except Exception as e:
        raise Error(f"no headless OpenGL 3.3 context could be made through EGL ({e}); {INSTALL_HINT}") from None
    return Context(mgl, width, height, stencil=stencil, double=double)


def ensure():
    """The current context, making a default headless one if there is none."""
    if _current is None:
        create_headless()
    return _current
