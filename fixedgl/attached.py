"""Attaching to a native GL context the program made (glfw, pygame, pyglet, Qt, SDL).

`attach()` wraps the context current on the thread with moderngl
(`moderngl.create_context()` on it) and draws into the framebuffer bound there (the
window's default framebuffer, usually): the program's own swap shows the frame. The
window is stored as Mesa stores windows, so no glClipControl flip is needed; its size
follows the window (asked of GLX / EGL / WGL at each glClear and glReadPixels).

Calls find the context by themselves (current.Unbound): a program that makes its
window's context current and calls fixedgl.GL gets attached at its first GL call.
`detach()` undoes it: fixedgl no longer draws there until `attach()` is called.
"""
from __future__ import annotations

import ctypes

import numpy as np

from . import current, native
from .context import Context
from .enums import GL
from .errors import Error
from .rawgl import RawGL
from .renderer import Renderer
from .state import State

REQUEST = (
    "ask for an OpenGL 3.3 core context when you make the window, e.g.\n"
    "    glfw:   glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)\n"
    "            glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)\n"
    "            glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)\n"
    "            glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)   # needed on macOS\n"
    "    pygame: pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MAJOR_VERSION, 3)\n"
    "            pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MINOR_VERSION, 3)\n"
    "            pygame.display.gl_set_attribute(pygame.GL_CONTEXT_PROFILE_MASK, pygame.GL_CONTEXT_PROFILE_CORE)\n"
    "            pygame.display.gl_set_attribute(pygame.GL_CONTEXT_FLAGS, pygame.GL_CONTEXT_FORWARD_COMPATIBLE_FLAG)\n"
    "(before pygame.display.set_mode(..., pygame.OPENGL | pygame.DOUBLEBUF))")

# GL 3.0 names fixedgl's GL 2.1 table does not hold
_DRAW_FRAMEBUFFER_BINDING = 0x8CA6
_FBO_ATTACHMENTS = (0x8CE0, 0x8D00, 0x8D20)    # colour 0, depth, stencil attachments

_BACKENDS = {"egl": {"backend": "egl"}}     # else glcontext's platform default (GLX, WGL, CGL)
refused = set()          # native keys detach() left: not attached again until attach()

_GET_INT = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.POINTER(ctypes.c_int))
_GET_ATTACHMENT = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_uint, ctypes.c_uint, ctypes.POINTER(ctypes.c_int))
_GET_ERROR = ctypes.CFUNCTYPE(ctypes.c_uint)
_FLUSH = ctypes.CFUNCTYPE(None)


class AttachedState(State):
    """The State of an attached context: a batch is drawn at each glEnd (the program's
    own swap cannot flush it), and glClear follows the window's size."""

    ctx = None
    holds = False       # the program's own swap could not draw held mesh draws

    def end(self):
        e = super().end()
        if self.rec:
            self.flush()
        return e

    def clear(self, mask):
        ctx = self.ctx
        if ctx is not None:
            key = native.current()
            if key != ctx.native and key is not None and key not in current.owned:
                _switch(key)                    # the program made another window current
                return current.state().clear(mask)
            ctx.sync()
        return super().clear(mask)


def _switch(key):
    ctx = current.attached.get(key)
    if ctx is not None:
        ctx.make_current()
    elif key not in refused:
        attach()


class AttachedContext(Context):
    """A native context made by the program, drawn into through moderngl."""

    def __init__(self, mgl, key, state: State | None = None):
        self.mgl = mgl
        self.native = key
        load = mgl.mglo._context.load
        self.gl = RawGL(load)                   # no glClipControl: the window is stored as Mesa's
        self._get = _GET_INT(load("glGetIntegerv"))
        self._attachment = _GET_ATTACHMENT(load("glGetFramebufferAttachmentParameteriv"))
        self._error = _GET_ERROR(load("glGetError"))
        self._flush = _FLUSH(load("glFlush"))
        self.fb = self._int(_DRAW_FRAMEBUFFER_BINDING)
        self.double = bool(self._int(GL["GL_DOUBLEBUFFER"])) if self.fb == 0 else False
        bits = self._bits()
        self.stencil = bits["stencil"] > 0
        self.alpha = bits["alpha"] > 0
        self.fbo = None
        size = self._size()
        self.width, self.height = size
        if state is None:
            state = State(*size)
        elif state.viewport == (0, 0, 0, 0):    # as a context's first make-current sets them
            state.viewport = state.scissor = (0, 0) + size
        state.__class__ = AttachedState
        state.ctx = self
        state.bits = bits
        if not self.double:
            state.draw_buffer = state.read_buffer = GL["GL_FRONT"]
        state.renderer = Renderer(mgl, self.gl)
        state.renderer.height = self.height
        state.version += 1
        self.state = state
        current.attached[key] = self
        current.make_current(self)

    def _int(self, pname):
        v = ctypes.c_int(0)
        self._get(pname, ctypes.byref(v))
        return v.value

    def _bits(self):
        if self.fb == 0:
            color = GL["GL_BACK_LEFT"] if self.double else GL["GL_FRONT_LEFT"]
            depth, stencil = GL["GL_DEPTH"], GL["GL_STENCIL"]
        else:
            color, depth, stencil = _FBO_ATTACHMENTS
        out = {}
        for name, attachment, pname in (("alpha", color, 0x8215), ("depth", depth, 0x8216),
                                        ("stencil", stencil, 0x8217)):
            v = ctypes.c_int(0)
            self._attachment(GL["GL_DRAW_FRAMEBUFFER"], attachment, pname, ctypes.byref(v))
            out[name] = v.value
        while self._error():                    # a missing buffer answers an error: not the program's
            pass
        out["double"] = self.double
        out["samples"] = self._int(0x80A9)      # GL_SAMPLES: a multisampled window resolves itself
        return out

    def _size(self):
        size = native.drawable_size(self.native[0]) if self.fb == 0 else None
        if size is None:
            vp = (ctypes.c_int * 4)()
            self._get(GL["GL_VIEWPORT"], vp)
            size = (max(vp[2], 1), max(vp[3], 1))
        return size

    def sync(self):
        """Follow the window's size (the program may have resized it)."""
        if self.fb == 0:
            size = native.drawable_size(self.native[0])
            if size is not None and size != (self.width, self.height):
                self.width, self.height = size
                self.state.renderer.height = self.height

    def _activate(self):
        self.rebind()

    def rebind(self):
        self.gl.BindFramebuffer(GL["GL_FRAMEBUFFER"], self.fb)
        self.state.renderer.applied = None

    def reset(self, width, height):
        raise Error("an attached context has the window's size and state; it cannot be reset")

    def resize(self, width, height):
        self.sync()

    def read(self, x, y, w, h):
        self.state.flush()
        self.gl.BindFramebuffer(GL["GL_READ_FRAMEBUFFER"], self.fb)
        out = np.zeros((h, w, 4), np.uint8)
        self.gl.ReadPixels(x, y, w, h, GL["GL_RGBA"], GL["GL_UNSIGNED_BYTE"], out.ctypes.data)
        return out

    def _read_name(self, fmt):
        return self.fb

    def present(self, frame=True):
        """glFlush of a single-buffered window: draw the batch and flush the GL."""
        self.state.flush()
        self._flush()

    def release(self):
        """The window's context is the program's: forget it, release nothing."""
        detach(self)


def _version_error(mgl):
    info = mgl.info
    return Error(f"fixedgl needs an OpenGL 3.3 context, and the current one is "
                 f"{info.get('GL_VERSION', mgl.version_code)} ({info.get('GL_RENDERER', '?')}): " + REQUEST)


def attach(state: State | None = None) -> AttachedContext:
    """Draw with fixedgl into the native GL context current on this thread (and its
    bound framebuffer). fixedgl.Error when there is none or it is below GL 3.3."""
    key = native.current()
    if key is None:
        raise Error("fixedgl.context.attach(): no OpenGL context is current on this thread; make "
                    "your window's context current first (e.g. glfw.make_context_current(window))")
    if key in current.owned:
        raise Error("fixedgl.context.attach(): the current GL context is fixedgl's own")
    refused.discard(key)
    ctx = current.attached.get(key)
    if ctx is not None:
        ctx.make_current()
        return ctx
    try:
        import moderngl
    except ImportError as e:  # pragma: no cover
        raise Error("fixedgl needs moderngl: pip install moderngl") from e
    try:
        # with a setting: a new moderngl context each time, not moderngl's one default
        # (glcontext drops settings a backend does not take)
        mgl = moderngl.create_context(require=0, **_BACKENDS.get(key[0], {"attached": True}))
    except Exception as e:
        raise Error(f"fixedgl could not use the current GL context ({e}); " + REQUEST) from None
    if mgl.version_code < 330:
        raise _version_error(mgl)
    if state is None and current.context() is None:
        state = current.state()                # keep what was set before the attach
    return AttachedContext(mgl, key, state)


def detach(ctx: AttachedContext | None = None) -> None:
    """Stop drawing into an attached context (default: the current one). Its window is
    left as it is; GL calls then raise until a context is current again."""
    ctx = ctx if ctx is not None else current.context()
    if not isinstance(ctx, AttachedContext):
        raise Error("fixedgl.context.detach(): the current context is not an attached one")
    current.attached.pop(ctx.native, None)
    refused.add(ctx.native)
    ctx.state.ctx = None
    current.drop(ctx)
