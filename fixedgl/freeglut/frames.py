"""The clock of a run and its frame output, in one place.

Clock: virtual (moved only by the loop) or real time. Frames: each display's frame,
counted, handed to the lists record() gave out and saved for FIXEDGL_OUTPUT: PNGs,
or one animated file (.gif, .webp, .apng through pillow; .mp4 through imageio-ffmpeg)
whose frame delays are the virtual time between redisplays. Progress: a line on
stderr while a long headless run goes. Frame and Animation show themselves in
IPython / Jupyter (`_repr_png_`).
"""
from __future__ import annotations

import io
import os
import sys
import time

from ..errors import Error

IDLE_STEP_MS = 16          # virtual time of one pass with an idle function


# ---- the clock ----------------------------------------------------------------------

class Clock:
    """Milliseconds since glutInit: virtual (moved only by the loop) or real (monotonic)."""

    def __init__(self, virtual: bool):
        self.virtual = virtual
        self._t = 0.0
        self._start = time.monotonic()

    def now(self) -> float:
        return self._t if self.virtual else (time.monotonic() - self._start) * 1000.0

    def advance(self, ms: float) -> None:
        """An idle pass: virtual time moves `ms`; real time moves by itself."""
        if self.virtual:
            self._t += ms

    def wait(self, until, wait_events) -> None:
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

ANIMATED = (".gif", ".webp", ".apng", ".png", ".mp4")   # .png: only as an Animation's bytes
VIDEO_HINT = "pip install fixedgl[video]"


def _pil():
    try:
        from PIL import Image
    except ImportError:
        raise Error("saving frames needs pillow: pip install pillow") from None
    return Image


def _rgb(image):
    """An RGB pillow image of an RGBA (or RGB) frame, top row first."""
    import numpy as np
    return _pil().fromarray(np.ascontiguousarray(image[..., :3]))


def _makedirs(path):
    folder = os.path.dirname(path)
    if folder:
        os.makedirs(folder, exist_ok=True)


def write_png(path: str, image) -> None:
    """Save an RGBA frame (top row first) as an RGB PNG, as a window shows it."""
    _rgb(image)  # pillow first: its error names the install
    _makedirs(path)
    _rgb(image).save(path)


def png_bytes(image) -> bytes:
    """The frame as an RGB PNG file's bytes."""
    out = io.BytesIO()
    _rgb(image).save(out, format="PNG")
    return out.getvalue()


def animation_kind(path: str | None) -> str | None:
    """'gif', 'webp', 'apng' or 'mp4' for an animated FIXEDGL_OUTPUT path, else None."""
    if not path or "%" in path:
        return None
    ext = os.path.splitext(path)[1].lower()
    return ext[1:] if ext in (".gif", ".webp", ".apng", ".mp4") else None


def delays(times_ms, default_ms=100.0) -> list[int]:
    """Each frame's delay in whole ms: the virtual time to the next frame; the last frame
    keeps the delay before it (one frame alone: default_ms). Never below 1 ms."""
    t = [float(x) for x in times_ms]
    d = [b - a for a, b in zip(t, t[1:])]
    d.append(d[-1] if d else default_ms)
    return [max(1, int(round(x))) for x in d]


def gif_frame(image):
    """A frame as the GIF writer stores it: pillow's median-cut quantisation to 256
    colours of its RGB pixels (a P-mode image). Decoded, a GIF frame equals this."""
    Image = _pil()
    return _rgb(image).quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)


def write_animation(path: str, images, times_ms, kind: str | None = None) -> None:
    """One animated file of the frames (RGBA or RGB, top row first), frame i shown for
    the virtual time until frame i+1. pillow merges identical consecutive frames into
    one (their delays add up), so the animation plays the same with fewer frames.
    GIF: 256 colours per frame (gif_frame); WebP and APNG: lossless."""
    kind = kind or animation_kind(path) or "apng"
    images = list(images)
    if not images:
        return
    if kind == "mp4":
        return _write_mp4(path, images, times_ms)
    if isinstance(path, str):
        _makedirs(path)
    durations = delays(times_ms)
    if kind == "gif":
        frames = [gif_frame(im) for im in images]
        opts = {"format": "GIF", "loop": 0, "disposal": 1, "optimize": False}
    elif kind == "webp":
        frames = [_rgb(im) for im in images]
        opts = {"format": "WEBP", "loop": 0, "lossless": True, "quality": 100, "method": 0}
    else:
        frames = [_rgb(im) for im in images]
        opts = {"format": "PNG", "loop": 0}
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=durations, **opts)


def video_writer():
    """imageio-ffmpeg's write_frames, or an Error naming the `video` extra."""
    try:
        import imageio_ffmpeg
    except ImportError:
        raise Error(f"FIXEDGL_OUTPUT=*.mp4 writes video through imageio-ffmpeg, which is not "
                    f"installed: {VIDEO_HINT} (or use .gif, .webp or .apng)") from None
    return imageio_ffmpeg.write_frames


def _write_mp4(path, images, times_ms):
    """H.264 at a constant rate: the mean virtual time between frames (mp4 through
    imageio-ffmpeg has no per-frame delays); sizes are padded to even by ffmpeg."""
    import numpy as np
    write_frames = video_writer()
    d = delays(times_ms)
    fps = 1000.0 / (sum(d) / len(d))
    h, w = images[0].shape[:2]
    _makedirs(path)
    gen = write_frames(path, (w, h), fps=fps, macro_block_size=1, quality=8)
    gen.send(None)
    for im in images:
        gen.send(np.ascontiguousarray(im[..., :3]))
    gen.close()


class Frame:
    """One frame (RGBA uint8, top row first) that shows itself inline in IPython/Jupyter."""

    def __init__(self, image):
        self.image = image

    def _repr_png_(self) -> bytes:
        return png_bytes(self.image)

    def save(self, path: str) -> None:
        write_png(path, self.image)

    def __repr__(self):
        h, w = self.image.shape[:2]
        return f"<fixedgl frame {w}x{h}>"


class Animation:
    """Frames and their virtual times, shown inline as an animated PNG (no JavaScript)."""

    def __init__(self, images, times_ms):
        self.images = list(images)
        self.times = list(times_ms)

    def _repr_png_(self) -> bytes:
        out = io.BytesIO()
        write_animation(out, self.images, self.times, "apng")
        return out.getvalue()

    def save(self, path: str) -> None:
        write_animation(path, self.images, self.times)

    def __len__(self):
        return len(self.images)

    def __repr__(self):
        return f"<fixedgl animation of {len(self.images)} frames>"


# ---- notebooks --------------------------------------------------------------------------

def notebook_display():
    """IPython's display function when running in a Jupyter kernel, else None."""
    ipython = sys.modules.get("IPython")
    if ipython is None:
        return None
    try:
        shell = ipython.get_ipython()
    except Exception:
        return None
    if shell is None or not hasattr(shell, "kernel"):
        return None
    from IPython.display import display
    return display


def show(ctx=None):
    """Show the current context's frame (or ctx's) inline in Jupyter; elsewhere return it
    as a Frame (which a notebook cell's last line shows too; Frame.save writes a PNG)."""
    from .. import current
    ctx = ctx if ctx is not None else current.context()
    if ctx is None:
        raise Error("fixedgl.show(): nothing drawn yet (no current context)")
    frame = Frame(ctx.image())
    display = notebook_display()
    if display is not None:
        display(frame)
        return None
    return frame


# ---- progress ---------------------------------------------------------------------------

PROGRESS_AFTER_S = 3.0     # a run shows progress once it has gone this long (wall clock)
PROGRESS_EVERY_S = 0.25    # and then updates its line at most this often


class Progress:
    """A line on a terminal's stderr, rewritten in place: `update(text)` is cheap to call
    often; the line shows once the run has gone `after` seconds. Off (does nothing) when
    the stream is not a terminal or FIXEDGL_PROGRESS=0."""

    def __init__(self, stream=None, enabled=None, after=None, every=PROGRESS_EVERY_S, clock=time.monotonic):
        self.stream = sys.stderr if stream is None else stream
        if enabled is None:
            enabled = progress_enabled(self.stream)
        self.enabled = enabled
        self.after = progress_after() if after is None else after
        self.every = every
        self.clock = clock
        self.start = clock()
        self.last = None
        self.shown = False
        self.width = 0

    def due(self) -> bool:
        if not self.enabled:
            return False
        now = self.clock()
        if now - self.start < self.after or (self.last is not None and now - self.last < self.every):
            return False
        self.last = now
        return True

    def update(self, text) -> None:
        """Show `text` (a string, or a function giving it, called only when shown)."""
        if self.due():
            self._write(text() if callable(text) else text)

    def _write(self, text):
        line = f"fixedgl: {text}"
        pad = max(0, self.width - len(line))
        self.width = len(line)
        self.stream.write("\r" + line + " " * pad)
        self.stream.flush()
        self.shown = True

    def elapsed(self) -> float:
        return self.clock() - self.start

    def close(self, text=None) -> None:
        """End the line (with a last `text` if given and the line was shown)."""
        if self.shown:
            if text is not None:
                self._write(text() if callable(text) else text)
            self.stream.write("\n")
            self.stream.flush()
            self.shown = False


def progress_enabled(stream) -> bool:
    from .init import setting
    value = setting("progress")
    if value is not None and str(value).strip().lower() in ("0", "false", "no", "off"):
        return False
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def progress_after() -> float:
    from .init import _overrides
    return float(_overrides.get("progress_after", PROGRESS_AFTER_S))


def run_progress_text(count, virtual_ms, elapsed_s) -> str:
    fps = count / elapsed_s if elapsed_s > 0 else 0.0
    return f"{count} frames, {fps:.1f} frames/s, virtual time {virtual_ms / 1000.0:.2f} s"


def check_output(output: str) -> None:
    """FIXEDGL_OUTPUT is writable, before the first frame: an image extension pillow
    writes, and a folder that is (or can be made) a writable directory."""
    path = output % 0 if "%" in output else output
    ext = os.path.splitext(path)[1].lower()
    try:
        from PIL import Image
    except ImportError:
        raise Error("saving frames needs pillow: pip install pillow") from None
    Image.init()
    fmt = Image.registered_extensions().get(ext)
    if fmt is None or fmt not in Image.SAVE:
        raise Error(f"FIXEDGL_OUTPUT={output!r}: {ext or 'no extension'} is not an image type "
                    "fixedgl can write; use .png (or another extension pillow saves)")
    folder = os.path.dirname(os.path.abspath(path))
    probe = folder
    while not os.path.exists(probe):        # the nearest existing folder must take the new ones
        probe = os.path.dirname(probe)
    if not os.path.isdir(probe):
        raise Error(f"FIXEDGL_OUTPUT={output!r}: {probe} is a file, not a folder")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise Error(f"FIXEDGL_OUTPUT={output!r}: the folder {probe} is not writable")
    if os.path.isdir(path) or (os.path.exists(path) and not os.access(path, os.W_OK)):
        raise Error(f"FIXEDGL_OUTPUT={output!r}: {path} cannot be written")


class Frames:
    """The frames of a run: counted, handed to record() lists, saved for FIXEDGL_OUTPUT.

    `add` is the one frame-output function; the loop calls it after each display.
    """

    def __init__(self, output: str | None = None, limit: int | None = None, sinks=(),
                 first: int = 0, keep_last: bool = False, keep_all: bool = False):
        self.count = 0
        self.output = output
        self.limit = limit
        self.first = first          # frames before this one are drawn but not saved
        self.sinks = list(sinks)
        self.last = None            # the last frame, for an output path without % (or inline)
        self.kind = animation_kind(output)
        self.keep_last = keep_last or bool(output and "%" not in output)
        self.keep_all = keep_all or self.kind is not None
        self.images, self.times = [], []    # every saved frame and its virtual time (ms)
        if self.kind == "mp4":
            video_writer()          # missing: say so before the run, not after it
        if output and "%" in output:
            try:
                output % 0
            except (TypeError, ValueError):
                raise Error(f"FIXEDGL_OUTPUT={output!r}: a % pattern takes the frame number, "
                            "e.g. frame_%03d.png") from None
        if output:
            check_output(output)

    def add(self, ctx, now_ms: float = 0.0) -> bool:
        """Frame `count` is in ctx's framebuffer, drawn at virtual time now_ms. True once
        the frame limit is reached."""
        if self.count >= self.first and (self.output or self.sinks or self.keep_last or self.keep_all):
            image = ctx.image()
            for sink in self.sinks:
                sink.append(image)
            if self.output and "%" in self.output:
                write_png(self.output % self.count, image)
            if self.keep_last:
                self.last = image
            if self.keep_all:
                self.images.append(image)
                self.times.append(now_ms)
        self.count += 1
        return self.limit is not None and self.count >= self.limit

    def close(self) -> None:
        images, self.images = self.images, []
        if self.kind is not None and images:
            write_animation(self.output, images, self.times, self.kind)
        elif self.output and "%" not in self.output and self.last is not None:
            write_png(self.output, self.last)
        self._inline = (Animation(images, self.times) if len(images) > 1
                        else Frame(self.last) if self.last is not None else None)
        self.last = None

    def shown(self):
        """What a notebook shows of the closed run: an Animation, a Frame, or None."""
        return getattr(self, "_inline", None)


class Output:
    """The frame output of the coming run: the lists record() gave out, and the run's
    Frames once a loop starts."""

    def __init__(self):
        self.sinks = []
        self.frames = None

    @property
    def count(self) -> int:
        """Frames drawn so far in this run."""
        return self.frames.count if self.frames else 0

    def record(self) -> list:
        """A list that receives each frame from now on (RGBA uint8, top row first)."""
        frames = []
        self.sinks.append(frames)
        if self.frames is not None:
            self.frames.sinks.append(frames)
        return frames

    def start(self, output: str | None, limit: int | None, first: int = 0,
              keep_last: bool = False, keep_all: bool = False) -> Frames:
        self.frames = Frames(output, limit, self.sinks, first, keep_last, keep_all)
        return self.frames

    def close(self) -> None:
        """Save the last frame for an output path without %."""
        if self.frames is not None:
            self.frames.close()
