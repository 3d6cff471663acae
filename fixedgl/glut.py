"""The GLUT program loop: windows, callbacks, timers, the clock, scripted input, frames.

GLUT.py's functions are thin names over `loop`, the one `Loop` of the process. The
loop is freeglut's glutMainLoop, run in a glfw window (window.py) or headless.

Window or headless
    glutInit decides once. FIXEDGL_HEADLESS=1 runs headless; FIXEDGL_HEADLESS=0 asks
    for a window (with no display glutCreateWindow raises fixedgl.Error saying how to
    run headless). Unset: a window when there is a display (DISPLAY or WAYLAND_DISPLAY;
    always on macOS and Windows) and glfw starts, else headless, with one notice on
    stderr. A headless window is an offscreen framebuffer of the window's size (RGBA8,
    24-bit depth, 8-bit stencil with GLUT_STENCIL); drawing works with or without a
    main loop. A window draws into the same kind of framebuffer and shows it
    (glutSwapBuffers, or glFlush when single-buffered), so both give the same pixels.

One pass of the loop (glutMainLoopEvent), in both modes
    1. input: window events, then the scripted events that are due;
    2. timers that are due, in due-time order (ties in registration order); a timer
       registered during this step waits for the next pass;
    3. window work: display, if a redisplay is posted. Each display is one frame,
       numbered from 0.
    A new window first gets visibility(GLUT_VISIBLE) and reshape(w, h) (the default
    reshape calls glViewport(0, 0, w, h)), before any input, as on X11.
    glutMainLoop repeats passes; between them it calls the idle function if there is
    one, else waits for the next wake-up (a timer, a timed scripted event, an event).

Virtual time (headless; FIXEDGL_CLOCK=virtual or real picks either clock in either mode)
    GLUT_ELAPSED_TIME reads the clock in whole ms, 0 at glutInit; callbacks take no time.
    With an idle function each pass moves the clock IDLE_STEP_MS = 16 ms (one 60 Hz
    frame). Without one, when nothing is posted the clock jumps to the next wake-up.
    A 50 ms timer that re-arms itself and posts a redisplay thus gives frame k at
    t = 50 k ms.

End of a headless run (it always ends)
    After FIXEDGL_FRAMES=N frames; without FIXEDGL_FRAMES after DEFAULT_FRAMES = 100
    (with a notice); as soon as nothing is pending (no redisplay posted, no timer, no
    idle function, no scripted input left: the program would wait for input forever);
    after STALL_MS = 60 s of virtual time, or STALL_PASSES = 100 000 passes (a chain of
    0 ms timers), without a frame. glutMainLoop then returns.
    In a window FIXEDGL_FRAMES stops the loop too; else it runs until the window closes.
    glutLeaveMainLoop, closing or destroying the last window end the loop as freeglut
    does: with GLUT_ACTION_ON_WINDOW_CLOSE at its default GLUT_ACTION_EXIT, glutMainLoop
    raises SystemExit(0) (freeglut calls exit(0)); GLUT_ACTION_GLUTMAINLOOP_RETURNS
    returns. Afterwards GLUT starts over, as after freeglut's fgDeinitialize: windows,
    callbacks and timers are gone. A program that runs its own loop of
    glutMainLoopEvent (one pass and one idle step of virtual time per call) gets
    SystemExit(0) at the frame limit or stall instead.

Frames (in both modes; all windows' displays, in the order drawn)
    FIXEDGL_OUTPUT=path_%03d.png saves every frame (path % frame number); a path
    without % saves the last frame when the run ends. PNGs are RGB, as a window shows
    them. `record()` gives a list that receives each frame (RGBA, top row first).
    Headless, glutFullScreen keeps the window's size (there is no screen to fill);
    glutGet(GLUT_SCREEN_WIDTH / HEIGHT) reports VIRTUAL_SCREEN.

Python API: configure(headless=, frames=, output=, input=, clock=, idle_ms=) overrides
the variables; script(...) adds scripted input; record() collects frames; reset()
forgets everything (tests that run several programs in one process).

Scripted input (both modes): FIXEDGL_INPUT="2:key:a; 5:special:shift+LEFT;
@500:click:left:10:20", or script("2:key:a", (5, "special", "LEFT")). Events are
separated by ; or newlines; each is WHEN:KIND[:ARGS], for the current window:
    WHEN   N: once N frames are drawn (right after frame N-1, so a callback that posts a
           redisplay shows its effect in frame N); @MS: at virtual time MS ms. When the
           program waits with nothing pending, the next event comes at once.
    key:[MODS+]K         keyboard(key, x, y) then keyboardUp; keydown: / keyup: one
                         of them. K is one character or space, enter, tab, esc,
                         backspace, delete, colon, semicolon, plus. The key arrives as
                         freeglut on X11 delivers it: bytes, capital with shift,
                         a control code with ctrl (ctrl+a gives b'\\x01').
    special:[MODS+]NAME  special(GLUT_KEY_NAME, x, y) then specialUp (NAME: LEFT, F1,
                         PAGE_UP, ... or a number); specialdown: / specialup:.
    mouse:[MODS+]BUTTON:down|up:X:Y, click:[MODS+]BUTTON:X:Y   mouse(button, state,
                         x, y); BUTTON is left, middle, right, wheelup, wheeldown or a
                         number.
    move:X:Y             motion(x, y) while a button is down, else passiveMotion.
    reshape:W:H          the user resizes the window.      close   the user closes it.
    MODS: shift, ctrl, alt, super, joined with +; glutGetModifiers reads them in the
    callback. Keyboard and special callbacks get the pointer's last position.
"""
import atexit
import heapq
import os
import re
import sys
import time
from collections import deque
from types import SimpleNamespace
from typing import NamedTuple

from . import context
from .enums import GLUT as _E
from .errors import Error

DEFAULT_FRAMES = 100       # a headless run without FIXEDGL_FRAMES stops after these
IDLE_STEP_MS = 16          # virtual time of one pass with an idle function
STALL_MS = 60_000          # a headless run stops after this much virtual time without a frame
STALL_PASSES = 100_000     # or after this many passes without one (timers of 0 ms)
VIRTUAL_SCREEN = (1920, 1080)   # what a headless glutGet(GLUT_SCREEN_*) reports (at 96 dpi)

K = SimpleNamespace(**{k[5:]: v for k, v in _E.items()})   # K.DOWN is GLUT_DOWN

_ENV = {"headless": "FIXEDGL_HEADLESS", "frames": "FIXEDGL_FRAMES", "output": "FIXEDGL_OUTPUT",
        "input": "FIXEDGL_INPUT", "clock": "FIXEDGL_CLOCK"}
_overrides = {}
_spares = []               # offscreen contexts of destroyed headless windows, for reuse
_warned = set()            # glutGet enums already warned about


# glutGet: what each enum reads (of the loop, and of the current window).
_GET = {
    K.ELAPSED_TIME: lambda lp: int(lp.clock.now()),
    K.INIT_STATE: lambda lp: int(lp.initialized),
    K.INIT_WINDOW_X: lambda lp: lp.init_pos[0], K.INIT_WINDOW_Y: lambda lp: lp.init_pos[1],
    K.INIT_WINDOW_WIDTH: lambda lp: lp.init_size[0], K.INIT_WINDOW_HEIGHT: lambda lp: lp.init_size[1],
    K.INIT_DISPLAY_MODE: lambda lp: lp.display_mode,
    K.DISPLAY_MODE_POSSIBLE: lambda lp: int(not lp.display_mode & (K.INDEX | K.STEREO | K.LUMINANCE)),
    K.SCREEN_WIDTH: lambda lp: lp.screen()[0][0], K.SCREEN_HEIGHT: lambda lp: lp.screen()[0][1],
    K.SCREEN_WIDTH_MM: lambda lp: lp.screen()[1][0], K.SCREEN_HEIGHT_MM: lambda lp: lp.screen()[1][1],
    K.ACTION_ON_WINDOW_CLOSE: lambda lp: lp.action_on_close,
    K.VERSION: lambda lp: 30400,          # freeglut 3.4.0
    K.RENDERING_CONTEXT: lambda lp: K.CREATE_NEW_CONTEXT,
    K.DIRECT_RENDERING: lambda lp: K.TRY_DIRECT_CONTEXT,
    K.MENU_NUM_ITEMS: lambda lp: 0,
    K.SKIP_STALE_MOTION_EVENTS: lambda lp: 0, K.GEOMETRY_VISUALIZE_NORMALS: lambda lp: 0,
    K.INIT_MAJOR_VERSION: lambda lp: 1, K.INIT_MINOR_VERSION: lambda lp: 0,
    K.INIT_FLAGS: lambda lp: 0, K.INIT_PROFILE: lambda lp: 0,
}
_GET_WINDOW = {
    K.WINDOW_X: lambda lp, w: lp._position(w)[0], K.WINDOW_Y: lambda lp, w: lp._position(w)[1],
    K.WINDOW_WIDTH: lambda lp, w: w.ctx.width, K.WINDOW_HEIGHT: lambda lp, w: w.ctx.height,
    K.WINDOW_BUFFER_SIZE: lambda lp, w: 32, K.WINDOW_DEPTH_SIZE: lambda lp, w: 24,
    K.WINDOW_STENCIL_SIZE: lambda lp, w: 8 if w.ctx.stencil else 0,
    K.WINDOW_RED_SIZE: lambda lp, w: 8, K.WINDOW_GREEN_SIZE: lambda lp, w: 8,
    K.WINDOW_BLUE_SIZE: lambda lp, w: 8, K.WINDOW_ALPHA_SIZE: lambda lp, w: 8,
    K.WINDOW_DOUBLEBUFFER: lambda lp, w: int(w.ctx.double), K.WINDOW_RGBA: lambda lp, w: 1,
    K.WINDOW_CURSOR: lambda lp, w: w.cursor, K.FULL_SCREEN: lambda lp, w: int(w.fullscreen),
    K.WINDOW_BORDER_WIDTH: lambda lp, w: lp._border(w)[0],
    K.WINDOW_BORDER_HEIGHT: lambda lp, w: lp._border(w)[1],
}
_GET_ZERO = {K.WINDOW_ACCUM_RED_SIZE, K.WINDOW_ACCUM_GREEN_SIZE, K.WINDOW_ACCUM_BLUE_SIZE,
             K.WINDOW_ACCUM_ALPHA_SIZE, K.WINDOW_PARENT, K.WINDOW_NUM_CHILDREN,
             K.WINDOW_COLORMAP_SIZE, K.WINDOW_NUM_SAMPLES, K.WINDOW_STEREO,
             K.WINDOW_FORMAT_ID, K.WINDOW_SRGB}


def notice(text):
    print(f"fixedgl: {text}", file=sys.stderr, flush=True)


# ---- settings -------------------------------------------------------------------------

def configure(**settings):
    """Override FIXEDGL_* variables in this process: headless, frames, output, input,
    clock ('virtual' or 'real'), idle_ms. A value of None goes back to the variable;
    no arguments drop every override."""
    unknown = set(settings) - set(_ENV) - {"idle_ms"}
    if unknown:
        raise TypeError(f"configure() got unknown settings {sorted(unknown)}")
    if not settings:
        _overrides.clear()
    for k, v in settings.items():
        if v is None:
            _overrides.pop(k, None)
        else:
            _overrides[k] = v


def setting(name):
    if name in _overrides:
        return _overrides[name]
    v = os.environ.get(_ENV[name], "").strip()
    return v or None


def _flag(value, name):
    if value is None or isinstance(value, bool):
        return value
    s = str(value).strip().lower()
    if s in ("1", "true", "yes", "on"):
        return True
    if s in ("0", "false", "no", "off"):
        return False
    raise Error(f"{name}={value!r}: use 1 or 0")


def display_available():
    if sys.platform in ("darwin", "win32"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


NO_DISPLAY = ("FIXEDGL_HEADLESS=0 asks for a window, but there is no display (DISPLAY and "
              "WAYLAND_DISPLAY are unset). Run headless with FIXEDGL_HEADLESS=1 (or leave it "
              "unset): the same callbacks run offscreen in virtual time, and "
              "FIXEDGL_OUTPUT=frame_%03d.png saves the frames. Or start a display, e.g. "
              "`Xvfb :99 -screen 0 1280x1024x24 & export DISPLAY=:99`.")


# ---- the clock ----------------------------------------------------------------------

class Clock:
    """Milliseconds since glutInit: virtual (moved only by the loop) or real (monotonic)."""

    def __init__(self, virtual):
        self.virtual = virtual
        self._t = 0.0
        self._start = time.monotonic()

    def now(self):
        return self._t if self.virtual else (time.monotonic() - self._start) * 1000.0

    def advance(self, ms):
        """An idle pass: virtual time moves `ms`; real time moves by itself."""
        if self.virtual:
            self._t += ms

    def wait(self, until, wait_events):
        """Sleep until `until` ms (None: until an event comes). `wait_events(seconds or
        None)` blocks for window events; virtual time jumps instead."""
        if self.virtual:
            if until is None:
                wait_events(None)
            else:
                self._t = max(float(until), self._t)
        else:
            wait_events(None if until is None else max(0.0, until - self.now()) / 1000.0)


# ---- frames -------------------------------------------------------------------------

def write_png(path, image):
    """Save an RGBA frame (top row first) as an RGB PNG, as a window shows it."""
    try:
        from PIL import Image
    except ImportError:
        raise Error("saving frames needs pillow: pip install pillow") from None
    import numpy as np
    folder = os.path.dirname(path)
    if folder:
        os.makedirs(folder, exist_ok=True)
    Image.fromarray(np.ascontiguousarray(image[..., :3])).save(path)


class Frames:
    """The frames of a run: counted, handed to record() lists, saved for FIXEDGL_OUTPUT.

    `add` is the one frame-output function; the loop calls it after each display.
    """

    def __init__(self, output=None, limit=None, sinks=()):
        self.count = 0
        self.output = output
        self.limit = limit
        self.sinks = list(sinks)
        self.last = None            # the last frame, for an output path without %
        if output and "%" in output:
            try:
                output % 0
            except (TypeError, ValueError):
                raise Error(f"FIXEDGL_OUTPUT={output!r}: a % pattern takes the frame number, "
                            "e.g. frame_%03d.png") from None

    def add(self, ctx):
        """Frame `count` is in ctx's framebuffer. True once the frame limit is reached."""
        if self.output or self.sinks:
            image = ctx.image()
            for sink in self.sinks:
                sink.append(image)
            if self.output and "%" in self.output:
                write_png(self.output % self.count, image)
            elif self.output:
                self.last = image
        self.count += 1
        return self.limit is not None and self.count >= self.limit

    def close(self):
        if self.last is not None:
            write_png(self.output, self.last)
            self.last = None


# ---- scripted input -----------------------------------------------------------------

class Input(NamedTuple):
    """One input event for a window, from the window system or a script."""
    kind: str            # keyboard, special, mouse, motion, entry, visibility, reshape, close, refresh
    args: tuple = ()
    mods: int = 0
    repeat: bool = False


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


def typed(char, mods):
    """The byte freeglut (X11) delivers for a key typed with modifiers."""
    if mods & K.ACTIVE_SHIFT and "a" <= char <= "z":
        char = char.upper()
    if mods & K.ACTIVE_CTRL and ("a" <= char.lower() <= "z" or char in "@[\\]^_"):
        char = chr(ord(char.upper()) & 0x1F)
    return char.encode("latin-1")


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
    raise ValueError(f"unknown event kind {kind!r}")


def parse_script(text):
    """[(at, timed, Input)] for a FIXEDGL_INPUT string (syntax in the module docstring)."""
    events = []
    for item in re.split(r"[;\n]", text):
        item = item.strip()
        if not item:
            continue
        try:
            when, kind, *args = [p.strip() for p in item.split(":")]
            timed = when.startswith("@")
            at = float(when[1:]) if timed else int(when)
            events += [(at, timed, i) for i in _inputs(kind, args)]
        except (ValueError, IndexError, KeyError) as e:
            raise Error(f"scripted input {item!r}: {e or 'bad event'}; the syntax is "
                        "FRAME:KIND[:ARGS] or @MS:KIND[:ARGS] (see fixedgl/glut.py)") from None
    return events


def script(*events):
    """Add scripted input: strings in FIXEDGL_INPUT's syntax, or tuples (when, kind, *args)."""
    for e in events:
        text = e if isinstance(e, str) else ":".join(str(p) for p in e)
        loop.add_script(parse_script(text))


def record():
    """A list that receives each frame of the coming run (RGBA uint8, top row first)."""
    frames = []
    loop.sinks.append(frames)
    if loop.frames is not None:
        loop.frames.sinks.append(frames)
    return frames


# ---- windows and the loop -------------------------------------------------------------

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

    @property
    def windowed(self):
        return hasattr(self.ctx, "window")


def _default_reshape(width, height):
    from . import GL
    GL.glViewport(0, 0, width, height)


class Loop:
    """GLUT's state: windows, callbacks, timers, the clock, input and frames."""

    def __init__(self):
        self._sequence = 0
        self._defaults()
        atexit.register(self._finish_output)

    def _defaults(self):
        self.initialized = False
        self.headless = True
        self.clock = Clock(True)
        self.idle_ms = IDLE_STEP_MS
        self.display_mode = K.RGBA | K.SINGLE | K.DEPTH
        self.init_pos = (-1, -1)
        self.init_size = (300, 300)
        self.windows = {}           # id -> Window, in creation order
        self.current = None
        self.next_id = 1
        self.timers = []            # heap of (due ms, seq, func, value)
        self.idle = None
        self.modifiers = None       # set only while an input callback runs
        self.key_repeat = K.KEY_REPEAT_DEFAULT
        self.action_on_close = K.ACTION_EXIT
        self.running = False
        self.stop_reason = None
        self.events = deque()       # (Window or None, Input)
        self.frame_script = []      # heaps of Scripted
        self.time_script = []
        self.sinks = []
        self.frames = None          # the run's Frames, once a loop has started
        self.last_frame_ms = 0.0
        self.passes = self.last_frame_pass = 0
        self.default_limit = False  # the frame limit is DEFAULT_FRAMES (no FIXEDGL_FRAMES)
        self.platform = None        # window.py in window mode

    def _seq(self):
        self._sequence += 1
        return self._sequence

    # -- init and windows ------------------------------------------------------

    def init(self, args=()):
        """glutInit: choose window or headless, start the clock. Returns argv as bytes."""
        if len(args) == 1 and not isinstance(args[0], (str, bytes, int)):
            args = list(args[0])
        elif args and isinstance(args[0], int):
            args = list(args[1:])
        argv = [a if isinstance(a, bytes) else str(a).encode() for a in args]
        if not self.initialized:
            self.initialized = True
            argv = self._parse_options(argv)
            self.headless = self._choose_headless()
            clock = setting("clock") and str(setting("clock")).lower()
            if clock not in (None, "virtual", "real"):
                raise Error(f"FIXEDGL_CLOCK={clock!r}: use virtual or real")
            self.clock = Clock(clock == "virtual" if clock else self.headless)
            self.idle_ms = float(_overrides.get("idle_ms", IDLE_STEP_MS))
        return argv or [b"fixedgl"]

    def _parse_options(self, argv):
        """Take out freeglut's own options, as glutInit does (-geometry WxH+X+Y sets the window)."""
        out, i = [], 0
        while i < len(argv):
            a = argv[i]
            if a in (b"-display", b"-geometry") and i + 1 < len(argv):
                if a == b"-geometry":
                    m = re.fullmatch(rb"(?:(\d+)x(\d+))?(?:([+-]\d+)([+-]\d+))?", argv[i + 1])
                    if m and m.group(1):
                        self.init_size = (int(m.group(1)), int(m.group(2)))
                    if m and m.group(3):
                        self.init_pos = (int(m.group(3)), int(m.group(4)))
                i += 2
                continue
            if a not in (b"-direct", b"-indirect", b"-iconic", b"-gldebug", b"-sync") or i == 0:
                out.append(a)
            i += 1
        return out

    def ensure_init(self):
        if not self.initialized:
            self.init()

    def _choose_headless(self):
        asked = _flag(setting("headless"), "FIXEDGL_HEADLESS")
        if asked is not None:
            return asked
        if not display_available():
            notice("no display found: running headless (offscreen, virtual time; "
                   "FIXEDGL_OUTPUT=frame_%03d.png saves the frames)")
            return True
        try:
            from . import window
            window.start()
        except Error as e:
            notice(f"{e}; running headless")
            return True
        return False

    def create_window(self, title):
        self.ensure_init()
        title = title.decode() if isinstance(title, bytes) else str(title)
        (x, y), (w, h) = self.init_pos, self.init_size
        stencil, double = bool(self.display_mode & K.STENCIL), bool(self.display_mode & K.DOUBLE)
        if self.headless:
            ctx = self._offscreen(w, h, stencil, double)
        else:
            if not display_available():
                raise Error(NO_DISPLAY)
            from . import window
            try:
                ctx = window.WindowContext(title, x, y, w, h, stencil, double)
            except Error as e:
                raise Error(f"{e}; FIXEDGL_HEADLESS=1 runs headless") from None
            self.platform = window
        win = Window(self.next_id, ctx, title, max(x, 0), max(y, 0))
        if win.windowed:
            ctx.on_input = lambda ev, win=win: self.events.append((win, ev))
        self.next_id += 1
        self.windows[win.id] = win
        self.set_current(win)
        return win.id

    def _offscreen(self, w, h, stencil, double):
        for i, ctx in enumerate(_spares):
            if ctx.stencil == stencil:
                del _spares[i]
                ctx.make_current()              # its GL context, before it makes new buffers
                ctx.double = double             # before reset: the new state reads it
                ctx.reset(w, h)
                return ctx
        return context.create_headless(w, h, stencil=stencil, double=double)

    def window(self, wid=None):
        """The window `wid` (default: the current one); Error if there is none."""
        win = self.current if wid is None else self.windows.get(wid)
        if win is None or win.closing:
            raise Error("no current GLUT window: call glutCreateWindow first" if wid is None
                        else f"no GLUT window {wid}")
        return win

    def set_current(self, win):
        self.current = win
        if context.current() is not win.ctx:
            win.ctx.make_current()

    def destroy(self, win):
        win.closing = True
        if self.current is win:
            self.current = None
        if not self.running:
            self._close_windows()

    def _close_windows(self):
        for win in [w for w in self.windows.values() if w.closing]:
            del self.windows[win.id]
            if win.windowed:
                win.ctx.release()
            else:
                _spares.append(win.ctx)
                while len(_spares) > 2:
                    _spares.pop(0).release()

    def set_callback(self, slot, func):
        if slot == "display" and func is None:
            raise Error("a NULL display callback is not permitted (glutDisplayFunc)")
        win = self.window()
        if func is None:
            win.cb.pop(slot, None)
        else:
            win.cb[slot] = func

    def post_redisplay(self, wid=None):
        self.window(wid).redisplay = True

    def reshape_window(self, w, h):
        win = self.window()
        if win.windowed:
            win.ctx.set_size(w, h)
        else:
            self.events.append((win, Input("reshape", (int(w), int(h)))))

    def warp_pointer(self, x, y):
        win = self.window()
        if win.windowed:
            win.ctx.warp(x, y)
        self.events.append((win, Input("motion", (int(x), int(y)))))   # freeglut reports the warp

    # -- timers and script ------------------------------------------------------

    def add_timer(self, ms, func, value):
        self.ensure_init()
        due = self.clock.now() + max(0, int(ms))
        heapq.heappush(self.timers, (due, self._seq(), func, value))

    def add_script(self, events):
        for at, timed, ev in events:
            heapq.heappush(self.time_script if timed else self.frame_script, Scripted(at, self._seq(), ev))

    def _due_script(self, force=False):
        """Queue the scripted events that are due (force: the next one, now)."""
        count = self.frames.count if self.frames else 0
        now = self.clock.now()
        while self.frame_script and (self.frame_script[0].at <= count or force):
            self._queue_scripted(heapq.heappop(self.frame_script))
            force = False
        while self.time_script and (self.time_script[0].at <= now or force):
            self._queue_scripted(heapq.heappop(self.time_script))
            force = False

    def _queue_scripted(self, item):
        self.events.append((None, item.input))      # None: the current window at delivery

    def _fire_timers(self):
        now, last = self.clock.now(), self._sequence
        while self.timers and self.timers[0][0] <= now and self.timers[0][1] <= last:
            if self.stop_reason is not None:
                return
            _, _, func, value = heapq.heappop(self.timers)
            if func is not None:
                func(value)

    # -- input ------------------------------------------------------------------------

    def _dispatch(self, win, ev):
        if win is None:
            win = self.current or next(iter(self.windows.values()), None)
        if win is None or win.closing:
            return
        kind, args = ev.kind, ev.args
        self.set_current(win)
        if kind == "reshape":
            win.ctx.resize(*args)
            self._reshape(win)
        elif kind == "close":
            self._close(win)
        elif kind == "refresh":
            win.ctx.present()
        elif kind == "visibility":
            win.visible = args[0] == K.VISIBLE
            win.redisplay = win.redisplay or win.visible
            self._call(win, "visibility", args)
        elif kind == "entry":
            self._call(win, "entry", args)
        elif kind == "motion":
            win.pointer = args
            self._call(win, "motion" if win.buttons else "passive", args, ev.mods)
        elif kind == "mouse":
            button, state, x, y = args
            win.pointer = (x, y)
            (win.buttons.add if state == K.DOWN else win.buttons.discard)(button)
            if button in (3, 4) and "wheel" in win.cb:
                if state == K.DOWN:
                    self._call(win, "wheel", (0, 1 if button == 3 else -1, x, y), ev.mods)
            else:
                self._call(win, "mouse", args, ev.mods)
        elif kind in ("keyboard", "special"):
            key, down = args
            if ev.repeat and (win.ignore_repeat or self.key_repeat == K.KEY_REPEAT_OFF):
                return
            self._call(win, kind if down else kind + "_up", (key,) + tuple(win.pointer), ev.mods)

    def _call(self, win, slot, args, mods=None):
        func = win.cb.get(slot)
        if func is None:
            return
        self.set_current(win)
        self.modifiers = mods
        try:
            func(*args)
        finally:
            self.modifiers = None

    def _close(self, win):
        """The user closes the window (freeglut's WM close handling)."""
        self._call(win, "close", ())
        self.destroy(win)
        if self.action_on_close != K.ACTION_CONTINUE_EXECUTION:
            self.stop("closed")

    # -- window work ----------------------------------------------------------------

    def _reshape(self, win):
        self.set_current(win)
        win.cb.get("reshape", _default_reshape)(win.ctx.width, win.ctx.height)
        win.redisplay = True

    def _init_work(self):
        """A new window is shown: visibility and reshape, before its first input and display."""
        for win in list(self.windows.values()):
            if win.init_work and not win.closing and self.stop_reason is None:
                win.init_work = False
                if "display" not in win.cb:
                    raise Error(f"no display callback registered for window {win.id} (glutDisplayFunc)")
                self._call(win, "visibility", (K.VISIBLE,))
                self._reshape(win)

    def _work(self):
        for win in list(self.windows.values()):
            if self.stop_reason is not None:
                return
            if win.closing:
                continue
            if win.redisplay:
                win.redisplay = False
                if win.visible:
                    self._display(win)

    def _display(self, win):
        previous = self.current
        self.set_current(win)
        win.cb["display"]()
        self.last_frame_ms, self.last_frame_pass = self.clock.now(), self.passes
        if self._frames().add(win.ctx):
            self.stop("frames")
        if previous is not None and previous is not win and not previous.closing:
            self.set_current(previous)

    # -- running --------------------------------------------------------------------

    def _frames(self):
        """The run's Frames, made from FIXEDGL_FRAMES / OUTPUT / INPUT when a loop starts."""
        if self.frames is None:
            frames = setting("frames")
            try:
                limit = None if frames is None else int(frames)
                if limit is not None and limit < 0:
                    raise ValueError
            except ValueError:
                raise Error(f"FIXEDGL_FRAMES={frames!r}: use a number of frames (0 or more)") from None
            self.default_limit = limit is None and self.headless
            if self.default_limit:
                limit = DEFAULT_FRAMES
            self.frames = Frames(setting("output"), limit, self.sinks)
            if setting("input"):
                self.add_script(parse_script(setting("input")))
        return self.frames

    def stop(self, reason):
        if self.stop_reason is None:
            self.stop_reason = reason

    def run_pass(self):
        """One glutMainLoopEvent: input, timers, window work."""
        self._frames()
        self.passes += 1
        if self.platform is not None:
            self.platform.poll()
        self._init_work()
        self._due_script()
        while self.events and self.stop_reason is None:
            self._dispatch(*self.events.popleft())
        if self.timers and self.stop_reason is None:
            self._fire_timers()
        self._work()
        self._close_windows()
        if not self.windows:
            self.stop("closed")
        elif self.headless and (self.clock.now() - self.last_frame_ms > STALL_MS
                                or self.passes - self.last_frame_pass > STALL_PASSES):
            self.stop("stall")

    def _pending(self):
        """Work for the next pass right away: events, due scripted input, window work."""
        count = self.frames.count if self.frames else 0
        if self.events or (self.frame_script and self.frame_script[0].at <= count) or (
                self.time_script and self.time_script[0].at <= self.clock.now()):
            return True
        return any(w.init_work or (w.redisplay and w.visible) for w in self.windows.values())

    def _wait(self):
        """No idle function: sleep until the next wake-up (freeglut's fghSleepForEvents)."""
        if self._pending():
            return
        wake = [q[0][0] for q in (self.timers, self.time_script) if q]
        if not wake:
            if self.frame_script:           # the program waits for input: give it the next
                self._due_script(force=True)
                return
            if self.headless:
                self.stop("idle")
                return
        wait = self.platform.wait if self.platform is not None else self._sleep
        self.clock.wait(min(wake) if wake else None, wait)

    @staticmethod
    def _sleep(seconds):
        time.sleep(seconds or 0)

    def main_loop(self):
        self.ensure_init()
        if not self.windows:
            raise Error("glutMainLoop called with no windows created")
        self.stop_reason = None
        self.running = True
        try:
            if self._frames().limit == 0:
                self.stop("frames")
            while self.stop_reason is None:
                self.run_pass()
                if self.stop_reason is not None:
                    break
                if self.idle is not None:
                    self.idle()
                    self.clock.advance(self.idle_ms)
                else:
                    self._wait()
        finally:
            self.running = False
            reason, action = self.stop_reason, self.action_on_close
            limit = self.frames.limit if self.frames else None
            default = self.default_limit
            self.deinit()
        if reason == "frames" and default:
            notice(f"headless run stopped after {limit} frames (FIXEDGL_FRAMES=N sets the number)")
        elif reason == "stall":
            notice(f"headless run stopped: no frame in {STALL_MS // 1000} s of virtual time "
                   f"or {STALL_PASSES} passes")
        if reason in ("leave", "closed") and action == K.ACTION_EXIT:
            raise SystemExit(0)

    def main_loop_event(self):
        """glutMainLoopEvent: one pass; virtual time moves one idle step per call."""
        self.ensure_init()
        self.run_pass()
        self.clock.advance(self.idle_ms)
        reason, self.stop_reason = self.stop_reason, None
        if reason in ("frames", "stall") or (reason == "closed" and self.action_on_close == K.ACTION_EXIT):
            self.deinit()
            raise SystemExit(0)

    def leave(self):
        self.stop("leave")

    def _finish_output(self):
        if self.frames is not None:
            self.frames.close()

    def deinit(self):
        """Start over, as freeglut's fgDeinitialize: windows closed, callbacks and timers dropped."""
        try:
            self._finish_output()
        finally:
            for win in self.windows.values():
                win.closing = True
            self._close_windows()
            self._defaults()

    # -- queries --------------------------------------------------------------------

    def get(self, what):
        """glutGet."""
        self.ensure_init()
        f = _GET.get(what)
        if f is not None:
            return f(self)
        win = self.current
        f = _GET_WINDOW.get(what)
        if f is not None or what in _GET_ZERO:
            return f(self, win) if win is not None and f is not None else 0
        if what not in _warned:
            _warned.add(what)
            notice(f"glutGet(): missing enum handle {what}")
        return -1

    def device_get(self, what):
        """glutDeviceGet: a keyboard and a three-button mouse."""
        win = self.current
        values = {K.HAS_KEYBOARD: 1, K.HAS_MOUSE: 1, K.NUM_MOUSE_BUTTONS: 3,
                  K.DEVICE_KEY_REPEAT: self.key_repeat,
                  K.DEVICE_IGNORE_KEY_REPEAT: int(bool(win and win.ignore_repeat))}
        return values.get(what, 0)

    def screen(self):
        if not self.headless and display_available():
            from . import window
            window.start()
            return window.screen()
        w, h = VIRTUAL_SCREEN
        return (w, h), (round(w * 25.4 / 96), round(h * 25.4 / 96))

    @staticmethod
    def _position(win):
        return win.ctx.position() if win.windowed else (win.x, win.y)

    @staticmethod
    def _border(win):
        return win.ctx.border() if win.windowed else (0, 0)

    def get_modifiers(self):
        return self.modifiers or 0      # freeglut: 0 (and a warning) outside input callbacks

    def set_option(self, what, value):
        value = int(value)
        if what == K.ACTION_ON_WINDOW_CLOSE:
            self.action_on_close = value
        elif what == K.INIT_WINDOW_X:
            self.init_pos = (value, self.init_pos[1])
        elif what == K.INIT_WINDOW_Y:
            self.init_pos = (self.init_pos[0], value)
        elif what == K.INIT_WINDOW_WIDTH:
            self.init_size = (value, self.init_size[1])
        elif what == K.INIT_WINDOW_HEIGHT:
            self.init_size = (self.init_size[0], value)
        elif what == K.INIT_DISPLAY_MODE:
            self.display_mode = value
        # other options (context version, multisampling, ...) do not apply here

    # -- window controls ------------------------------------------------------------

    def set_title(self, title):
        win = self.window()
        win.title = title.decode() if isinstance(title, bytes) else str(title)
        if win.windowed:
            win.ctx.set_title(win.title)

    def position_window(self, x, y):
        win = self.window()
        win.x, win.y = int(x), int(y)
        if win.windowed:
            win.ctx.set_position(win.x, win.y)

    def full_screen(self, on):
        """Headless there is no screen to fill: the window keeps its size (only the flag)."""
        win = self.window()
        on = (not win.fullscreen) if on is None else on
        if win.windowed and on != win.fullscreen:
            win.ctx.set_fullscreen(on)
        win.fullscreen = on

    def set_cursor(self, cursor):
        win = self.window()
        win.cursor = int(cursor)
        if win.windowed:
            win.ctx.set_cursor(win.cursor)

    def swap_buffers(self):
        self.window().ctx.present()


loop = Loop()


def reset():
    """Forget all GLUT state and configure() overrides (for tests running many programs)."""
    loop.deinit()
    configure()
