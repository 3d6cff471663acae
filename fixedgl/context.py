"""GL contexts: each owns one framebuffer, one State and one Renderer.

A headless context is a standalone EGL context through moderngl; a window
context (window.py) wraps a glfw window. Both draw into the same offscreen
framebuffer (RGBA8, 24-bit depth, 8-bit stencil on request), so a window shows
exactly what a headless run renders.
"""
import ctypes
import os

import numpy as np

from . import current, native
from .enums import GL
from .errors import Error
from .rawgl import RawGL
from .renderer import Renderer
from .state import State

INSTALL_HINT = ("install Mesa's EGL and software drivers: "
                "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri "
                "(or run with a GPU driver that provides EGL)")


class Context:
    """A moderngl context plus the fixed-function state drawn into its framebuffer."""

    def __init__(self, mgl, width: int, height: int, stencil: bool = False, double: bool = False,
                 alpha: bool = True, samples: int = 0):
        self.mgl = mgl
        self.samples = min(int(samples), mgl.max_samples) if samples else 0   # multisampled: resolved to read
        self._sample_zero = None
        self.alpha = alpha          # False: an RGB colour buffer (reads alpha 1, as an RGB visual)
        clip_control = mgl.version_code >= 450 or "GL_ARB_clip_control" in mgl.extensions
        base_instance = mgl.version_code >= 420 or "GL_ARB_base_instance" in mgl.extensions
        self.gl = RawGL(mgl.mglo._context.load, ["glClipControl"] * clip_control +
                        ["glDrawElementsInstancedBaseInstance"] * base_instance)
        self.stencil = stencil
        self.double = double
        self.width = self.height = 0
        self.fbo = None
        self.tiles = None           # [(x, y, w, h) as stored] of a framebuffer over the GL's limit
        self.state = self._new_state(width, height)
        self.state.renderer = Renderer(mgl, self.gl)
        self.resize(width, height)
        self.make_current()
        key = native.current(self.native_api)
        if key is not None:
            current.owned.add(key)              # never attached to as a program's own context

    def _new_state(self, width, height):
        state = State(width, height)
        state.bits = {"depth": 24, "stencil": 8 if self.stencil else 0, "double": self.double,
                      "alpha": 8 if self.alpha else 0, "samples": self.samples}
        return state

    def make_current(self) -> None:
        if current.context() is not self:
            left = current.context()
            if left is not None and left.state.held is not None:    # drawn in its own context
                left.state.renderer.draw_held(left.state)
            self._activate()
        current.make_current(self)

    def _activate(self):
        """Bind this context's GL context and framebuffer (another one was current)."""
        self.mgl.__enter__()
        if self.fbo is not None:
            self.rebind()

    def rebind(self):
        """Draw into this context's framebuffer again (after a blit or a context switch)."""
        self.fbo.use()
        self.state.renderer.applied = None     # the raster state is set again on the next draw

    def reset(self, width, height):
        """Start over with default GL state at a new size, keeping the GL context."""
        if current.context() is not self:     # the new buffers belong to this GL context
            self._activate()
        self.resize(width, height)
        state = self._new_state(self.width, self.height)
        state.renderer = self.state.renderer
        state.renderer.applied = None
        self.state = state
        self.make_current()

    def resize(self, width, height):
        """Make the framebuffer width x height, keeping nothing of the old one."""
        width, height = max(int(width), 1), max(int(height), 1)
        if (width, height) == (self.width, self.height):
            return
        limit = self.mgl.info.get("GL_MAX_RENDERBUFFER_SIZE", 16384)
        big = width > limit or height > limit
        if big and self.samples:
            raise Error(f"a multisampled {width} x {height} framebuffer is larger than the driver's "
                        f"GL_MAX_RENDERBUFFER_SIZE of {limit}: fixedgl draws larger ones in tiles, "
                        "single-sampled only")
        self._release_buffers()
        self.tiles = None
        if big:     # Mesa's EGL pbuffer takes it (the viewport clamped): tiles of at most limit
            self.tiles = [(ox, oy, min(limit, width - ox), min(limit, height - oy))
                          for oy in range(0, height, limit) for ox in range(0, width, limit)]
            self._tile_sets = [self._buffers(w, h, 0) for _, _, w, h in self.tiles]
            self.fbo, self._color, self._depth, self._stencil_rb = self._tile_sets[0]
        else:
            self.fbo, self._color, self._depth, self._stencil_rb = self._buffers(width, height, self.samples)
        if self.samples:        # the single-sampled copy reads and blits come from
            self._resolve = self._buffers(width, height, 0)
        self.width, self.height = width, height
        r = self.state.renderer
        r.height = height
        r.tiles = None if not big else [(b[0].glo, ox, oy, w, h)
                                        for (ox, oy, w, h), b in zip(self.tiles, self._tile_sets)]
        self.rebind()

    def _buffers(self, width, height, samples):
        """(framebuffer, colour, depth, depth-stencil renderbuffer name) of the size."""
        m = self.mgl
        if samples:             # a texture: resolved by a shader (multisample.py)
            color = m.texture((width, height), 4 if self.alpha else 3, samples=samples)
        else:
            color = m.renderbuffer((width, height), 4 if self.alpha else 3)
        depth = None if self.stencil else m.depth_renderbuffer((width, height), samples=samples)
        fbo = m.framebuffer(color, depth)
        stencil = None
        if self.stencil:        # moderngl has no depth-stencil renderbuffer: make one
            stencil = self._renderbuffer_calls().make(width, height, fbo, samples)
        return fbo, color, depth, stencil

    def _release_buffers(self):
        if self.fbo is None:
            return
        sets = self._tile_sets if self.tiles else [(self.fbo, self._color, self._depth, self._stencil_rb)]
        if self.samples:
            sets.append(self._resolve)
        for fbo, color, depth, stencil in sets:
            for o in (fbo, color, depth):
                if o is not None:
                    o.release()
            if stencil is not None:
                self._renderbuffer_calls().delete(stencil)

    def resolved(self, mask=None):
        """The framebuffer to read: this one, or (multisampled) its single-sampled copy,
        resolved as Mesa resolves a window: the colour's sample 0, or a blit of `mask`."""
        if not self.samples:
            return self.fbo
        self.state.flush()
        gl, w, h = self.gl, self.width, self.height
        if mask is None:
            if self._sample_zero is None:
                from .multisample import SampleZero
                self._sample_zero = SampleZero(self.mgl)
            self._sample_zero.resolve(gl, self._color, self._resolve[0], w, h)
        else:
            gl.Disable(GL["GL_SCISSOR_TEST"])   # the scissor test clips blits
            gl.BindFramebuffer(GL["GL_READ_FRAMEBUFFER"], self.fbo.glo)
            gl.BindFramebuffer(GL["GL_DRAW_FRAMEBUFFER"], self._resolve[0].glo)
            gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, mask, GL["GL_NEAREST"])
        self.rebind()
        return self._resolve[0]

    def _renderbuffer_calls(self):
        return _Renderbuffers(self.mgl.mglo._context.load)

    @property
    def top_first(self):
        """Whether the framebuffer stores its top row first (see Renderer.top_first)."""
        return self.state.renderer.top_first

    def read(self, x, y, w, h):
        """RGBA pixels of the window rectangle, bottom row first as glReadPixels gives them."""
        self.state.flush()
        rect = self.state.renderer.flipped((x, y, w, h))
        if self.tiles:
            px = self._read_tiles(rect, np.zeros((h, w, 4), np.uint8),
                                  lambda r: np.frombuffer(self.fbo.read(viewport=r, components=4, alignment=1),
                                                          np.uint8).reshape(r[3], r[2], 4))
        else:
            data = self.resolved().read(viewport=rect, components=4, alignment=1)
            if self.samples:
                self.rebind()
            px = np.frombuffer(data, dtype=np.uint8).reshape(h, w, 4)
        return px[::-1] if self.top_first else px

    def read_raw(self, x, y, w, h, fmt, typ, dtype):
        """One component (depth or stencil) of the window rectangle, converted by the GL
        to `typ`, bottom row first: (h, w) of dtype."""
        self.state.flush()
        self.gl.PixelStorei(GL["GL_PACK_ALIGNMENT"], 1)
        rect = self.state.renderer.flipped((x, y, w, h))

        def read(r):
            out = np.zeros((r[3], r[2]), dtype)
            self.gl.BindFramebuffer(GL["GL_READ_FRAMEBUFFER"], self._read_name(fmt))
            self.gl.ReadPixels(*r, fmt, typ, out.ctypes.data)
            return out
        out = self._read_tiles(rect, np.zeros((h, w), dtype), read) if self.tiles else read(rect)
        self.rebind()
        return out[::-1] if self.top_first else out

    def _read_tiles(self, rect, out, read):
        """Fill out (rows as stored) with the rectangle (as stored) read from each tile it
        meets: read((x, y, w, h) of the tile, the tile's framebuffer bound as self.fbo)."""
        x, y, w, h = rect
        first = self.fbo
        for (ox, oy, tw, th), tile in zip(self.tiles, self._tile_sets):
            x0, y0 = max(x, ox), max(y, oy)
            x1, y1 = min(x + w, ox + tw), min(y + h, oy + th)
            if x1 > x0 and y1 > y0:
                self.fbo = tile[0]
                out[y0 - y:y1 - y, x0 - x:x1 - x] = read((x0 - ox, y0 - oy, x1 - x0, y1 - y0))
        self.fbo = first
        return out

    def _read_name(self, fmt):
        if self.samples:
            bit = GL["GL_DEPTH_BUFFER_BIT"] if fmt == GL["GL_DEPTH_COMPONENT"] else GL["GL_STENCIL_BUFFER_BIT"]
            return self.resolved(bit).glo
        return self.fbo.glo

    def image(self):
        """The whole frame as RGBA uint8, top row first (for PNG output)."""
        return self.read(0, 0, self.width, self.height)[::-1].copy()

    def _repr_png_(self):
        """The current frame as PNG bytes: a context shows itself inline in Jupyter."""
        from .freeglut.frames import png_bytes
        return png_bytes(self.image())

    def sync(self):
        """Follow the window's size (attached contexts); a framebuffer of ours keeps it."""

    on_present = None           # called after each present (the GLUT loop counts frames)
    native_api = "egl"          # the window-system API of the context (a glfw window: any)

    def present(self, frame=True):
        """Show the frame (a window copies it to the screen; headless does nothing).
        frame=False: a window system refresh, no new frame."""
        self.state.flush()
        self.state.renderer.frame_done()
        if frame and self.on_present is not None:
            self.on_present()

    def release(self):
        """Free the GL context. GL calls then go to a state with no context (nothing is
        drawn) until another context is made current."""
        self.mgl.release()
        current.drop(self)


class _Renderbuffers:
    """The GL calls that make and delete a depth-stencil renderbuffer."""

    def __init__(self, load):
        fn = lambda name, *args: ctypes.CFUNCTYPE(None, *args)(load(name))
        u, i = ctypes.c_uint, ctypes.c_int
        self.gen = fn("glGenRenderbuffers", i, ctypes.POINTER(u))
        self.free = fn("glDeleteRenderbuffers", i, ctypes.POINTER(u))
        self.bind = fn("glBindRenderbuffer", u, u)
        self.storage = fn("glRenderbufferStorage", u, u, i, i)
        self.storage_ms = fn("glRenderbufferStorageMultisample", u, i, u, i, i)
        self.attach = fn("glFramebufferRenderbuffer", u, u, u, u)

    def make(self, width, height, fbo, samples=0):
        """A DEPTH24_STENCIL8 renderbuffer attached to fbo; its name."""
        rb = ctypes.c_uint()
        self.gen(1, ctypes.byref(rb))
        self.bind(GL["GL_RENDERBUFFER"], rb.value)
        if samples:
            self.storage_ms(GL["GL_RENDERBUFFER"], samples, GL["GL_DEPTH24_STENCIL8"], width, height)
        else:
            self.storage(GL["GL_RENDERBUFFER"], GL["GL_DEPTH24_STENCIL8"], width, height)
        fbo.use()
        self.attach(GL["GL_FRAMEBUFFER"], GL["GL_DEPTH_STENCIL_ATTACHMENT"], GL["GL_RENDERBUFFER"], rb.value)
        return rb.value

    def delete(self, name):
        self.free(1, ctypes.byref(ctypes.c_uint(name)))


def create_headless(width: int = 300, height: int = 300, stencil: bool = False, double: bool = False,
                    alpha: bool = True, samples: int = 0) -> Context:
    """A standalone EGL context with a width x height framebuffer (RGBA8, or RGB8 with
    alpha=False: alpha then reads 1, as in a window without GLUT_ALPHA)."""
    if not (int(width) >= 1 and int(height) >= 1):
        raise ValueError(f"a headless context needs a size of at least 1 x 1, not {width} x {height}")
    try:
        import moderngl
    except ImportError as e:  # pragma: no cover
        raise Error("fixedgl needs moderngl: pip install moderngl") from e
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    try:
        mgl = moderngl.create_standalone_context(backend="egl", require=330)
    except Exception as e:
        if "eglCreateContext" in str(e):    # EGL works; the driver has no desktop GL 3.3 context
            raise Error(f"the EGL driver cannot make an OpenGL 3.3 core context ({e}); fixedgl needs "
                        f"GL 3.3: use Mesa 10 or newer (llvmpipe: {INSTALL_HINT.split(': ', 1)[1]}) or a "
                        "GPU driver with OpenGL 3.3") from None
        raise Error(f"no headless OpenGL 3.3 context could be made through EGL ({e}); {INSTALL_HINT}") from None
    try:
        return Context(mgl, width, height, stencil=stencil, double=double, alpha=alpha, samples=samples)
    except Error:
        mgl.release()
        raise


def ensure(what: str = "this call") -> Context:
    """The current context: the native one attached if the program made one current;
    fixedgl.Error naming the fix if there is none (no headless context is made here)."""
    ctx = current.context()
    if ctx is None:
        current.state().renderer         # an Unbound state attaches to a current native context
        ctx = current.context()
    if ctx is None:
        current.state().no_context(what)
    ctx.sync()
    return ctx


def attach():
    """Draw into the native GL context current on this thread (see fixedgl/attached.py)."""
    from .attached import attach as _attach
    return _attach()


def detach(ctx=None):
    """Stop drawing into an attached context (default: the current one)."""
    from .attached import detach as _detach
    return _detach(ctx)
