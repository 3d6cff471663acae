"""The glfw window: a Context whose offscreen framebuffer is shown in a window.

The window has a 3.3 core, forward-compatible context (what macOS offers), with
moderngl on it and the same offscreen framebuffer as a headless context, so it
shows exactly the pixels a headless run renders: `present()` blits the framebuffer
to the window and swaps (glutSwapBuffers, or glFlush when single-buffered).

glfw's callbacks only translate events into events.Input values for the loop, with
freeglut's codes (keys as bytes, GLUT_KEY_*, buttons, wheel as buttons 3 and 4);
the loop calls the program's callbacks after glfw returns, so an exception (or
sys.exit) in a callback propagates as in any Python code.
"""
import ctypes

import numpy as np

from .context import Context
from .enums import GL as _GL, GLUT as _E
from .errors import Error
from .events import Input, K

GL_READ_FRAMEBUFFER, GL_DRAW_FRAMEBUFFER = _GL["GL_READ_FRAMEBUFFER"], _GL["GL_DRAW_FRAMEBUFFER"]
GL_COLOR_BUFFER_BIT, GL_NEAREST, GL_SCISSOR_TEST = _GL["GL_COLOR_BUFFER_BIT"], _GL["GL_NEAREST"], _GL["GL_SCISSOR_TEST"]
GL_RGBA, GL_UNSIGNED_BYTE = _GL["GL_RGBA"], _GL["GL_UNSIGNED_BYTE"]

glfw = None
_errors = []


def start():
    """Start glfw (once); fixedgl.Error when it cannot."""
    global glfw
    if glfw is not None:
        return
    try:
        import glfw as g
    except ImportError as e:
        raise Error(f"a window needs glfw ({e}): pip install glfw") from None
    g.set_error_callback(lambda code, text: _errors.append(
        text.decode(errors="replace") if isinstance(text, bytes) else str(text)))
    if not g.init():
        raise Error(f"glfw could not start ({_last_error()})")
    glfw = g


def _last_error():
    return _errors[-1] if _errors else "no reason given"


def poll():
    glfw.poll_events()


def wait(seconds):
    if seconds is None:
        glfw.wait_events()
    else:
        glfw.wait_events_timeout(seconds)


def screen():
    """((width, height), (width mm, height mm)) of the primary monitor."""
    mon = glfw.get_primary_monitor()
    mode = glfw.get_video_mode(mon) if mon else None
    if mode is None:
        return (0, 0), (0, 0)
    return (mode.size.width, mode.size.height), tuple(glfw.get_monitor_physical_size(mon))


# Context hints tried in order: a forward-compatible context refuses wide lines
# (glLineWidth > 1 is INVALID_VALUE there); macOS needs one.
_CONTEXTS = [("3.3 core", False), ("3.3 core, forward-compatible", True)]


def _open(title, x, y, width, height):
    glfw.default_window_hints()
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    glfw.window_hint(glfw.DOUBLEBUFFER, True)
    glfw.window_hint(glfw.DEPTH_BITS, 0)         # the window only receives blits
    glfw.window_hint(glfw.STENCIL_BITS, 0)
    glfw.window_hint(glfw.COCOA_RETINA_FRAMEBUFFER, False)   # pixels = GLUT's window size
    glfw.window_hint(glfw.VISIBLE, False)
    tried = []
    for name, forward in _CONTEXTS:
        glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, forward)
        win = glfw.create_window(max(int(width), 1), max(int(height), 1), title, None, None)
        if win:
            if x >= 0 and y >= 0:
                glfw.set_window_pos(win, int(x), int(y))
            glfw.show_window(win)
            return win
        tried.append(f"{name}: {_last_error()}")
    raise Error("glfw could not open a window with an OpenGL 3.3 core context ("
                + "; ".join(tried) + ")")


class _Loader:
    """GL entry points of the current glfw context, for moderngl."""

    def load_opengl_function(self, name):
        return glfw.get_proc_address(name) or 0

    load = load_opengl_function

    def __enter__(self):
        pass

    def __exit__(self, *args):
        pass

    def release(self):
        pass


class WindowContext(Context):
    """A glfw window showing a Context's offscreen framebuffer."""

    native_api = None           # GLX, EGL, WGL or CGL: whatever glfw made current

    def __init__(self, title, x, y, width, height, stencil=False, double=False, alpha=True, samples=0):
        start()
        import moderngl
        self.window = _open(title, x, y, width, height)
        self.on_input = lambda ev: None          # set by the loop
        glfw.make_context_current(self.window)
        glfw.swap_interval(1 if double else 0)   # single-buffered: glFlush shows at once
        try:
            # our own loader: a new moderngl context per window, and the `load` context.py uses
            mgl = moderngl.create_context(require=330, context=_Loader())
        except Exception as e:
            glfw.destroy_window(self.window)
            raise Error(f"no OpenGL 3.3 context on the window ({e})") from None
        load = mgl.mglo._context.load
        self._blit = ctypes.CFUNCTYPE(None, *[ctypes.c_int] * 8, ctypes.c_uint, ctypes.c_uint)(
            load("glBlitFramebuffer"))
        self._saved = None                       # geometry before full screen
        self._typed = {}                         # glfw key -> the byte its press delivered
        self._char_key = None                    # (glfw key, mods, repeat) awaiting its character,
        #                                          or _HANDLED when the key event delivered it
        self._mods = 0
        fw, fh = glfw.get_framebuffer_size(self.window)
        super().__init__(mgl, fw or width, fh or height, stencil=stencil, double=double, alpha=alpha,
                         samples=samples)
        self._callbacks()

    def _activate(self):
        glfw.make_context_current(self.window)
        self.rebind()

    # -- showing the frame ------------------------------------------------------------

    def blit(self):
        """Copy the framebuffer to the window's back buffer."""
        self.state.flush()
        gl = self.gl
        fw, fh = glfw.get_framebuffer_size(self.window)
        source = self.resolved()                       # multisampled: its resolved copy
        gl.Disable(GL_SCISSOR_TEST)                    # the scissor test clips blits
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, source.glo)
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0)
        top, bottom = (fh, 0) if self.top_first else (0, fh)
        if self.tiles:      # larger than the GL's renderbuffers: tile by tile, unscaled
            for (x, y, w, h), tile in zip(self.tiles, self._tile_sets):
                gl.BindFramebuffer(GL_READ_FRAMEBUFFER, tile[0].glo)
                y0, y1 = (fh - y, fh - y - h) if self.top_first else (y, y + h)
                self._blit(0, 0, w, h, x, y0, x + w, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST)
        else:
            self._blit(0, 0, self.width, self.height, 0, top, fw, bottom, GL_COLOR_BUFFER_BIT, GL_NEAREST)
        self._draw_overlay()
        self.rebind()

    overlay = ()                # [(x, y, RGBA image top row first)]: the open GLUT menus

    def show(self):
        """Show the frame again, with the overlay (a menu opened or closed): no new frame."""
        self.blit()
        glfw.swap_buffers(self.window)

    def _draw_overlay(self):
        """Copy each overlay image onto the window's back buffer (after the frame's blit)."""
        if not self.overlay:
            return
        fw, fh = glfw.get_framebuffer_size(self.window)
        gl = self.gl
        for x, y, image in self.overlay:
            h, w = image.shape[:2]
            tex = self.mgl.texture((w, h), 4, np.ascontiguousarray(image[::-1]).tobytes())
            fbo = self.mgl.framebuffer([tex])
            gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo.glo)
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0)
            x0, y0 = int(x), fh - int(y) - h
            self._blit(0, 0, w, h, x0, y0, x0 + w, y0 + h, GL_COLOR_BUFFER_BIT, GL_NEAREST)
            fbo.release()
            tex.release()
        self.rebind()

    def present(self, frame=True):
        self.blit()
        glfw.swap_buffers(self.window)
        self.state.renderer.frame_done()
        if frame and self.on_present is not None:
            self.on_present()

    def screen_image(self):
        """The window's back buffer as RGBA, top row first (after blit(), for tests)."""
        fw, fh = glfw.get_framebuffer_size(self.window)
        out = np.zeros((fh, fw, 4), np.uint8)
        self.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0)
        self.gl.ReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, out.ctypes.data)
        self.rebind()
        return out[::-1].copy()

    def release(self):
        glfw.make_context_current(self.window)
        super().release()
        glfw.destroy_window(self.window)

    # -- window controls ------------------------------------------------------------

    def position(self):
        return tuple(glfw.get_window_pos(self.window))

    def border(self):
        left, top, _, _ = glfw.get_window_frame_size(self.window)
        return left, top

    def set_title(self, title):
        glfw.set_window_title(self.window, title)

    def set_position(self, x, y):
        glfw.set_window_pos(self.window, x, y)

    def set_size(self, width, height):
        glfw.set_window_size(self.window, max(int(width), 1), max(int(height), 1))

    def set_fullscreen(self, on):
        if on:
            mon = glfw.get_primary_monitor()
            mode = glfw.get_video_mode(mon)
            self._saved = self.position() + tuple(glfw.get_window_size(self.window))
            glfw.set_window_monitor(self.window, mon, 0, 0, mode.size.width, mode.size.height,
                                    mode.refresh_rate)
        elif self._saved:
            glfw.set_window_monitor(self.window, None, *self._saved, 0)

    def set_cursor(self, cursor):
        if cursor == K.CURSOR_NONE:
            glfw.set_input_mode(self.window, glfw.CURSOR, glfw.CURSOR_HIDDEN)
            return
        glfw.set_input_mode(self.window, glfw.CURSOR, glfw.CURSOR_NORMAL)
        shape = _CURSORS.get(cursor)
        if shape and shape not in _cursors:
            _cursors[shape] = glfw.create_standard_cursor(getattr(glfw, shape))
        glfw.set_cursor(self.window, _cursors.get(shape))

    def warp(self, x, y):
        sx, sy = self._scale()
        glfw.set_cursor_pos(self.window, x / sx, y / sy)

    # -- events -> events.Input -------------------------------------------------------

    def _scale(self):
        ww, wh = glfw.get_window_size(self.window)
        fw, fh = glfw.get_framebuffer_size(self.window)
        return (fw / ww if ww else 1.0), (fh / wh if wh else 1.0)

    def _pointer(self):
        x, y = glfw.get_cursor_pos(self.window)
        sx, sy = self._scale()
        return int(x * sx), int(y * sy)

    def _callbacks(self):
        w, post = self.window, self._post
        glfw.set_input_mode(w, glfw.LOCK_KEY_MODS, True)
        glfw.set_key_callback(w, self._on_key)
        glfw.set_char_callback(w, self._on_char)
        glfw.set_mouse_button_callback(w, self._on_button)
        glfw.set_scroll_callback(w, self._on_scroll)
        glfw.set_cursor_pos_callback(w, lambda _, x, y: post("motion", self._pointer(), self._mods))
        glfw.set_cursor_enter_callback(w, lambda _, entered: post(
            "entry", (K.ENTERED if entered else K.LEFT,)))
        glfw.set_window_iconify_callback(w, lambda _, icon: post(
            "visibility", (K.NOT_VISIBLE if icon else K.VISIBLE,)))
        glfw.set_framebuffer_size_callback(w, lambda _, fw, fh: fw and fh and post("reshape", (fw, fh)))
        glfw.set_window_refresh_callback(w, lambda _: post("refresh", ()))
        glfw.set_window_close_callback(w, self._on_close)

    def _post(self, kind, args, mods=0, repeat=False):
        self.on_input(Input(kind, tuple(args), mods, repeat))

    def _on_close(self, w):
        glfw.set_window_should_close(w, False)   # the loop decides (GLUT_ACTION_ON_WINDOW_CLOSE)
        self._post("close", ())

    def _on_key(self, w, key, scancode, action, mods):
        m = _glut_mods(mods)
        self._mods = m
        down, repeat = action != glfw.RELEASE, action == glfw.REPEAT
        self._char_key = _HANDLED
        special = _special(key, mods)
        if special is not None:
            self._post("special", (special, down), m, repeat)
            return
        if not down:
            code = self._typed.pop(key, None)
            if code is not None:
                self._post("keyboard", (code, False), m)
            return
        code = _ascii(key, mods)
        if code is None:
            self._char_key = (key, m, repeat)    # the character callback follows
            return
        self._typed[key] = code
        self._post("keyboard", (code, True), m, repeat)

    def _on_char(self, w, codepoint):
        pending, self._char_key = self._char_key, None
        if pending is _HANDLED or codepoint > 255:
            return
        key, m, repeat = pending or (None, self._mods, False)   # None: a character without a key
        code = bytes([codepoint])
        if key is not None:
            self._typed[key] = code
        self._post("keyboard", (code, True), m, repeat)

    def _on_button(self, w, button, action, mods):
        self._mods = _glut_mods(mods)
        b = _BUTTONS.get(button, button + 4)     # glfw 3, 4 are X buttons 8, 9: GLUT 7, 8
        state = K.DOWN if action == glfw.PRESS else K.UP
        self._post("mouse", (b, state) + self._pointer(), self._mods)

    def _on_scroll(self, w, dx, dy):
        x, y = self._pointer()
        for offset, buttons in ((dy, (4, 3)), (dx, (5, 6))):   # X11: wheel down/up 4/3, left/right 5/6
            if offset:
                b = buttons[offset > 0]
                for state in (K.DOWN, K.UP):
                    self._post("mouse", (b, state, x, y), self._mods)


_HANDLED = object()
_cursors = {}                # glfw standard cursors, made once
_BUTTONS = {0: K.LEFT_BUTTON, 1: K.RIGHT_BUTTON, 2: K.MIDDLE_BUTTON}

_CURSORS = {K.CURSOR_TEXT: "IBEAM_CURSOR", K.CURSOR_CROSSHAIR: "CROSSHAIR_CURSOR",
            K.CURSOR_FULL_CROSSHAIR: "CROSSHAIR_CURSOR", K.CURSOR_UP_DOWN: "VRESIZE_CURSOR",
            K.CURSOR_TOP_SIDE: "VRESIZE_CURSOR", K.CURSOR_BOTTOM_SIDE: "VRESIZE_CURSOR",
            K.CURSOR_LEFT_RIGHT: "HRESIZE_CURSOR", K.CURSOR_LEFT_SIDE: "HRESIZE_CURSOR",
            K.CURSOR_RIGHT_SIDE: "HRESIZE_CURSOR", K.CURSOR_INFO: "POINTING_HAND_CURSOR"}


def _glut_mods(mods):
    """glfw modifier bits -> GLUT_ACTIVE_* (caps lock counts as shift, as on X11)."""
    out = 0
    if mods & (glfw.MOD_SHIFT | glfw.MOD_CAPS_LOCK):
        out |= K.ACTIVE_SHIFT
    if mods & glfw.MOD_CONTROL:
        out |= K.ACTIVE_CTRL
    if mods & glfw.MOD_ALT:
        out |= K.ACTIVE_ALT
    if mods & glfw.MOD_SUPER:
        out |= K.ACTIVE_SUPER
    return out


_SPECIAL_NAMES = {
    "LEFT": "LEFT", "UP": "UP", "RIGHT": "RIGHT", "DOWN": "DOWN", "PAGE_UP": "PAGE_UP",
    "PAGE_DOWN": "PAGE_DOWN", "HOME": "HOME", "END": "END", "INSERT": "INSERT",
    "NUM_LOCK": "NUM_LOCK", "LEFT_SHIFT": "SHIFT_L", "RIGHT_SHIFT": "SHIFT_R",
    "LEFT_CONTROL": "CTRL_L", "RIGHT_CONTROL": "CTRL_R", "LEFT_ALT": "ALT_L",
    "RIGHT_ALT": "ALT_R", "LEFT_SUPER": "SUPER_L", "RIGHT_SUPER": "SUPER_R",
}
# The keypad without num lock, as X11 reports it (KP_Left, ..., KP_Begin, KP_Delete).
_KEYPAD = {"KP_4": "LEFT", "KP_6": "RIGHT", "KP_8": "UP", "KP_2": "DOWN", "KP_9": "PAGE_UP",
           "KP_3": "PAGE_DOWN", "KP_7": "HOME", "KP_1": "END", "KP_0": "INSERT",
           "KP_5": "BEGIN", "KP_DECIMAL": "DELETE"}
# Keys that type a control character (glfw gives no character for them).
_ASCII = {"ESCAPE": 27, "ENTER": 13, "KP_ENTER": 13, "TAB": 9, "BACKSPACE": 8, "DELETE": 127}
_maps = {}


def _keymaps():
    if not _maps:
        key = lambda n: getattr(glfw, "KEY_" + n)
        _maps["special"] = {key(n): _E["GLUT_KEY_" + g] for n, g in _SPECIAL_NAMES.items()}
        _maps["special"].update({key(f"F{i}"): _E[f"GLUT_KEY_F{i}"] for i in range(1, 13)})
        _maps["keypad"] = {key(n): _E["GLUT_KEY_" + g] for n, g in _KEYPAD.items()}
        _maps["ascii"] = {key(n): bytes([c]) for n, c in _ASCII.items()}
    return _maps


def _special(key, mods):
    m = _keymaps()
    if key in m["keypad"] and not mods & glfw.MOD_NUM_LOCK:
        return m["keypad"][key]
    return m["special"].get(key)


def _ascii(key, mods):
    """The byte of a key that types no character: Escape, Enter, ..., ctrl + letter."""
    code = _keymaps()["ascii"].get(key)
    if code is None and mods & glfw.MOD_CONTROL:
        if glfw.KEY_A <= key <= glfw.KEY_Z:
            code = bytes([key - glfw.KEY_A + 1])
        elif key in (glfw.KEY_LEFT_BRACKET, glfw.KEY_BACKSLASH, glfw.KEY_RIGHT_BRACKET):
            code = bytes([key - glfw.KEY_LEFT_BRACKET + 27])
    return code
