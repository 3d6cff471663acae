"""glutInit and what it reads: the FIXEDGL_* settings (with configure() overrides),
freeglut's command-line options, window or headless, the clock (fg_init.c)."""
from __future__ import annotations

import os
import re
import sys

from .. import window as glfw_window
from ..errors import Error
from ..events import K
from .frames import IDLE_STEP_MS, Clock

_ENV = {"headless": "FIXEDGL_HEADLESS", "frames": "FIXEDGL_FRAMES", "output": "FIXEDGL_OUTPUT",
        "input": "FIXEDGL_INPUT", "clock": "FIXEDGL_CLOCK", "fps": "FIXEDGL_FPS",
        "progress": "FIXEDGL_PROGRESS", "first": "FIXEDGL_FIRST_FRAME"}
_overrides = {}


def notice(text: str) -> None:
    print(f"fixedgl: {text}", file=sys.stderr, flush=True)


# ---- settings -------------------------------------------------------------------------

def configure(**settings: bool | int | float | str | None) -> None:
    """Override FIXEDGL_* variables in this process: headless, frames, output, input,
    clock ('virtual' or 'real'), fps (the frame rate of virtual time, 60), progress (0: no
    progress line), first (the first frame saved; those before it are drawn, not saved),
    idle_ms, progress_after (seconds of a run before its progress line shows). A value of
    None goes back to the variable;
    no arguments drop every override."""
    unknown = set(settings) - set(_ENV) - {"idle_ms", "progress_after"}
    if unknown:
        raise TypeError(f"configure() got unknown settings {sorted(unknown)}")
    if not settings:
        _overrides.clear()
    for k, v in settings.items():
        if v is None:
            _overrides.pop(k, None)
        else:
            _overrides[k] = v


def setting(name: str):
    """A setting's configure() override, else its FIXEDGL_* variable, else None."""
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


def display_available() -> bool:
    if sys.platform in ("darwin", "win32"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


NO_DISPLAY = ("FIXEDGL_HEADLESS=0 asks for a window, but there is no display (DISPLAY and "
              "WAYLAND_DISPLAY are unset). Run headless with FIXEDGL_HEADLESS=1 (or leave it "
              "unset): the same callbacks run offscreen in virtual time, and "
              "FIXEDGL_OUTPUT=frame_%03d.png saves the frames. Or start a display, e.g. "
              "`Xvfb :99 -screen 0 1280x1024x24 & export DISPLAY=:99`.")


# ---- glutInitDisplayString (fg_init.c) -----------------------------------------------

# freeglut 3.4's tokens in its order (the freeglut the tests compare with): a token
# matches the first one it begins (up to its comparator), so "d" is depth, "rgb" is rgba
# and "acc" is acca, which sets nothing. samples=N also sets the number of samples, as
# freeglut 3.6 reads it.
_TOKENS = ("alpha acca acc blue buffer conformant depth double green index num red rgba rgb "
           "luminance stencil single stereo samples slow win32pdf win32pfd xvisual xstaticgray "
           "xgrayscale xstaticcolor xpseudocolor xtruecolor xdirectcolor xstaticgrey xgreyscale "
           "xstaticcolour xpseudocolour xtruecolour xdirectcolour borderless aux").split()
_TOKEN_FLAGS = {"alpha": K.ALPHA, "acc": K.ACCUM, "depth": K.DEPTH,
                "double": K.DOUBLE, "index": K.INDEX, "rgba": K.RGBA, "rgb": K.RGB,
                "luminance": K.LUMINANCE, "stencil": K.STENCIL, "single": K.SINGLE,
                "stereo": K.STEREO, "samples": K.MULTISAMPLE, "borderless": K.BORDERLESS,
                "aux": K.AUX}


def _criterion(token):
    """freeglut's parseCriteria: ('=', value), ('none', None), or another comparison."""
    m = re.search(r"[=><!~]", token)
    if m is None:
        return "none", None
    rest = token[m.start():]
    if len(rest) < 2:
        return "invalid", None
    op = rest[:2] if rest[:2] in (">=", "<=", "!=") else rest[0]
    try:
        return op, int(rest[len(op):])
    except ValueError:
        return op, 0


def parse_display_string(text: str):
    """glutInitDisplayString: (display mode, samples or None), and freeglut's warnings
    for tokens it does not know."""
    mode, samples, warnings = 0, None, []
    for token in re.split(r"[ \t]+", text.strip()):
        if not token:
            continue
        n = len(re.split(r"[=<>~!]", token, maxsplit=1)[0])
        name = next((t for t in _TOKENS if len(t) >= n and t[:n] == token[:n]), None)
        if name is None:
            warnings.append(f"Display string token not recognized:  {token}")
            continue
        mode |= _TOKEN_FLAGS.get(name, 0)
        if name == "samples":
            op, value = _criterion(token)
            if op in ("=", "none"):
                samples = 4 if op == "none" else value
    return mode, samples, warnings


# ---- glutInit -------------------------------------------------------------------------

class GlutState:
    """freeglut's fgState: what glutInit, glutInit* and glutSetOption set, and the clock."""

    def __init__(self):
        self.initialized = False
        self.headless = True
        self.clock = Clock(True)
        self.idle_ms = IDLE_STEP_MS
        self.frame_ms = 1000.0 / 60     # virtual time a frame takes when nothing else moves it
        self.display_mode = K.RGBA | K.SINGLE | K.DEPTH
        self.samples = 4                # GLUT_MULTISAMPLE's samples (glutInitDisplayString)
        self.menus = None               # the loop's menus.Menus (glutGet(GLUT_MENU_NUM_ITEMS))
        self.init_pos = (-1, -1)
        self.init_pos_used = False      # fgState.Position.Use: glutGet answers -1 without it
        self.init_size = (300, 300)
        self.init_size_used = True      # freeglut's fgState.Size.Use: false after a size <= 0
        self.key_repeat = K.KEY_REPEAT_ON
        self.game_mode = (-1, -1, -1, -1)   # glutGameModeString: width, height, depth, refresh
        self.aux_buffers = 1                # glutSetOption values glutGet reads back
        self.stroke_join_dots = self.allow_negative_position = 0
        self.action_on_close = K.ACTION_EXIT

    def init(self, args=()) -> list[bytes]:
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
            fps = setting("fps")
            try:
                self.frame_ms = 1000.0 / float(fps if fps is not None else 60)
                if not self.frame_ms > 0:
                    raise ValueError
            except (ValueError, ZeroDivisionError):
                raise Error(f"FIXEDGL_FPS={fps!r}: use a frame rate above 0 (frames per second)") from None
        return argv or [b"fixedgl"]

    def set_init_size(self, width: int, height: int) -> None:
        """glutInitWindowSize as freeglut's: a width or height <= 0 keeps the values but
        leaves the size unused, so windows get the default 300 x 300 and glutGet answers -1."""
        self.init_size = (int(width), int(height))
        self.init_size_used = width > 0 and height > 0

    def window_size(self) -> tuple[int, int]:
        """The size a new window gets."""
        return self.init_size if self.init_size_used else (300, 300)

    def ensure(self) -> None:
        """glutInit() if the program has not called it."""
        if not self.initialized:
            self.init()

    def _parse_options(self, argv):
        """Take out freeglut's own options, as glutInit does (-geometry WxH+X+Y sets the window)."""
        out, i = [], 0
        while i < len(argv):
            a = argv[i]
            if a in (b"-display", b"-geometry") and i + 1 < len(argv):
                if a == b"-geometry":
                    m = re.fullmatch(rb"(?:(\d+)x(\d+))?(?:([+-]\d+)([+-]\d+))?", argv[i + 1])
                    if m and m.group(1):
                        self.set_init_size(int(m.group(1)), int(m.group(2)))
                    if m and m.group(3):
                        self.init_pos, self.init_pos_used = (int(m.group(3)), int(m.group(4))), True
                i += 2
                continue
            if a not in (b"-direct", b"-indirect", b"-iconic", b"-gldebug", b"-sync") or i == 0:
                out.append(a)
            i += 1
        return out

    def _choose_headless(self):
        asked = _flag(setting("headless"), "FIXEDGL_HEADLESS")
        if asked is not None:
            return asked
        if not display_available():
            notice("no display found: running headless (offscreen, virtual time; "
                   "FIXEDGL_OUTPUT=frame_%03d.png saves the frames)")
            return True
        try:
            glfw_window.start()
        except Error as e:
            notice(f"{e}; running headless")
            return True
        return False
