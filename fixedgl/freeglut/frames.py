"""The clock of a run and its frame output, in one place.

Clock: virtual (moved only by the loop) or real time. Frames: each display's frame,
counted, handed to the lists record() gave out and saved for FIXEDGL_OUTPUT.
"""
from __future__ import annotations

import os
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

def write_png(path: str, image) -> None:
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

    def __init__(self, output: str | None = None, limit: int | None = None, sinks=()):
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
        if output:
            check_output(output)

    def add(self, ctx) -> bool:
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

    def close(self) -> None:
        if self.last is not None:
            write_png(self.output, self.last)
            self.last = None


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

    def start(self, output: str | None, limit: int | None) -> Frames:
        self.frames = Frames(output, limit, self.sinks)
        return self.frames

    def close(self) -> None:
        """Save the last frame for an output path without %."""
        if self.frames is not None:
            self.frames.close()
