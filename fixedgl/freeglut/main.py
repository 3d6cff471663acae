"""The loop (fg_main.c): passes, timers, idle, waiting, glutMainLoop and
glutMainLoopEvent, stopping; and the process's one Loop with its Python API."""
from __future__ import annotations

import atexit
import heapq
import time
from collections import deque

from .. import window as glfw_window
from ..errors import Error
from ..events import K
from .callbacks import Callbacks
from .frames import Frames, Output, Progress, notebook_display, run_progress_text
from .init import GlutState, configure, notice, setting
from .input import Script, parse_script
from .menus import Menus
from .window import Window, Windows

DEFAULT_FRAMES = 100       # a headless run without FIXEDGL_FRAMES stops after these
STALL_MS = 60_000          # a headless run stops after this much virtual time without a frame
STALL_PASSES = 100_000     # or after this many passes without one (timers of 0 ms)


class Timers:
    """glutTimerFunc's queue: due-time order, ties in registration order."""

    def __init__(self):
        self._heap = []             # (due ms, seq, func, value)
        self._count = 0             # never reset: a timer's seq tells when it was registered

    def clear(self) -> None:
        self._heap = []

    def __bool__(self):
        return bool(self._heap)

    def add(self, due: float, func, value) -> None:
        self._count += 1
        heapq.heappush(self._heap, (due, self._count, func, value))

    def next_due(self) -> float | None:
        return self._heap[0][0] if self._heap else None

    def fire(self, now: float, stopped) -> None:
        """Call the timers due at `now` until `stopped()`; those they register wait."""
        last = self._count
        while self._heap and self._heap[0][0] <= now and self._heap[0][1] <= last:
            if stopped():
                return
            _, _, func, value = heapq.heappop(self._heap)
            if func is not None:
                func(value)


def _frame_limit():
    """FIXEDGL_FRAMES as a number, or None."""
    frames = setting("frames")
    try:
        limit = None if frames is None else int(frames)
        if limit is not None and limit < 0:
            raise ValueError
    except ValueError:
        raise Error(f"FIXEDGL_FRAMES={frames!r}: use a number of frames (0 or more)") from None
    return limit


def _first_frame():
    """FIXEDGL_FIRST_FRAME as a number (0 when unset)."""
    first = setting("first")
    try:
        n = 0 if first is None else int(first)
        if n < 0:
            raise ValueError
    except ValueError:
        raise Error(f"FIXEDGL_FIRST_FRAME={first!r}: use a frame number (0 or more)") from None
    return n


def _sleep(seconds):
    time.sleep(seconds or 0)


def _end_notice(reason, limit, default):
    """Say why a headless run stopped, when the program did not ask."""
    if reason == "frames" and default:
        notice(f"headless run stopped after {limit} frames (FIXEDGL_FRAMES=N sets the number)")
    elif reason == "stall":
        notice(f"headless run stopped: no frame in {STALL_MS // 1000} s of virtual time "
               f"or {STALL_PASSES} passes")


class Loop:
    """GLUT's state and glutMainLoop: the init state, windows, callbacks, timers,
    scripted input and frames, and the passes that run them."""

    def __init__(self):
        self.timers = Timers()      # kept: a pass firing timers sees a deinit's clear()
        self._defaults()
        atexit.register(lambda: self.output.close())

    def _defaults(self):
        self.state = GlutState()
        self.menus = self.state.menus = Menus()
        self.windows = Windows()
        self.callbacks = Callbacks(self.windows, self.state, self._closed)
        self.timers.clear()
        self.script = Script()
        self.events = deque()       # (Window or None, Input)
        self.output = Output()
        self.idle = None
        self.running = False
        self.stop_reason = None
        self.last_frame_ms = 0.0
        self.passes = self.last_frame_pass = 0
        self.in_display = None      # the window whose display callback runs: its frame is taken at its end
        self.presented = False      # a frame was swapped outside a display since the loop moved the clock
        self.default_limit = False  # the frame limit is DEFAULT_FRAMES (no FIXEDGL_FRAMES)
        self.platform = None        # fixedgl.window in window mode
        self.progress = None        # the headless run's progress line
        self.inline = None          # IPython's display, in a Jupyter kernel

    # -- windows and timers -----------------------------------------------------

    def create_window(self, title: str | bytes) -> int:
        self.state.ensure()
        win = self.windows.create(title, self.state, lambda w, ev: self.events.append((w, ev)))
        win.ctx.on_present = lambda win=win: self._presented(win)
        if win.windowed:
            self.platform = glfw_window
        return win.id

    def destroy_window(self, win: Window) -> None:
        self.windows.destroy(win)
        if not self.running:
            self.windows.close_pending()

    def _closed(self, win):
        """The user closed `win`: it goes, and the loop ends unless told to continue."""
        self.destroy_window(win)
        if self.state.action_on_close != K.ACTION_CONTINUE_EXECUTION:
            self.stop("closed")

    def add_timer(self, ms: int, func, value) -> None:
        self.state.ensure()
        self.timers.add(self.state.clock.now() + max(0, int(ms)), func, value)

    # -- window work ------------------------------------------------------------

    def _init_work(self):
        """A new window is shown: visibility and reshape, before its first input and display."""
        for win in list(self.windows.values()):
            if win.init_work and not win.closing and self.stop_reason is None:
                win.init_work = False
                if "display" not in win.cb:
                    raise Error(f"no display callback registered for window {win.id} (glutDisplayFunc)")
                self.callbacks.call(win, "visibility", (K.VISIBLE,))
                self.callbacks.reshape(win)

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
        previous = self.windows.current
        self.windows.set_current(win)
        self.in_display = win
        try:
            win.cb["display"]()
        finally:
            self.in_display = None
        self._frame(win)
        if previous is not None and previous is not win and not previous.closing:
            self.windows.set_current(previous)

    def _presented(self, win):
        """glutSwapBuffers (or a single-buffered glFlush): a frame, whichever callback
        presents it; a display callback's frame is taken once, at its end, as always."""
        if self.in_display is None and self.output.frames is not None and not win.closing:
            self._frame(win)
            self.presented = True

    def _frame(self, win):
        self.last_frame_ms, self.last_frame_pass = self.state.clock.now(), self.passes
        frames = self._frames()
        if frames.add(win.ctx, self.last_frame_ms):
            self.stop("frames")
        if self.progress is not None:
            self.progress.update(lambda: run_progress_text(frames.count, self.last_frame_ms,
                                                           self.progress.elapsed()))

    def _frame_time(self):
        """A frame was swapped outside a display callback and nothing moved the clock
        since: it takes one frame interval (time-based animation then moves). Display
        callbacks' frames keep their times (a redisplay posted by input comes at once)."""
        if self.presented and self.state.clock.now() == self.last_frame_ms:
            self.state.clock.advance(self.state.frame_ms)
        self.presented = False

    # -- running ----------------------------------------------------------------

    def _frames(self) -> Frames:
        """The run's Frames, made from FIXEDGL_FRAMES / OUTPUT / INPUT when a loop starts."""
        if self.output.frames is None:
            limit = _frame_limit()
            self.default_limit = limit is None and self.state.headless
            if self.default_limit:
                limit = DEFAULT_FRAMES
            self.inline = notebook_display() if self.state.headless else None
            self.output.start(setting("output"), limit, _first_frame(), keep_last=self.inline is not None,
                              keep_all=self.inline is not None and not self.default_limit)
            if self.state.headless:
                self.progress = Progress()
            if setting("input"):
                self.script.add(parse_script(setting("input")))
        return self.output.frames

    def stop(self, reason: str) -> None:
        if self.stop_reason is None:
            self.stop_reason = reason

    def run_pass(self) -> None:
        """One glutMainLoopEvent: input, timers, window work."""
        self._frames()
        self.passes += 1
        if self.platform is not None:
            self.platform.poll()
        self._init_work()
        if self.script:
            self._queue_script()
        while self.events and self.stop_reason is None:
            self.callbacks.dispatch(*self.events.popleft())
        if self.timers and self.stop_reason is None:
            self.timers.fire(self.state.clock.now(), self._stopped)
        self._work()
        self.windows.close_pending()
        if not self.windows:
            self.stop("closed")
        elif self.state.headless and (self.state.clock.now() - self.last_frame_ms > STALL_MS
                                      or self.passes - self.last_frame_pass > STALL_PASSES):
            self.stop("stall")

    def _stopped(self):
        return self.stop_reason is not None

    def _queue_script(self, force=False):
        """Queue the scripted events that are due (force: the next one, now)."""
        for ev in self.script.due(self.output.count, self.state.clock.now(), force):
            self.events.append((None, ev))      # None: the current window at delivery

    def _pending(self):
        """Work for the next pass right away: events, due scripted input, window work."""
        if self.events or (self.script and self.script.pending(self.output.count,
                                                               self.state.clock.now())):
            return True
        return any(w.init_work or (w.redisplay and w.visible) for w in self.windows.values())

    def _wait(self):
        """No idle function: sleep until the next wake-up (freeglut's fghSleepForEvents)."""
        if self._pending():
            return
        due, at = self.timers.next_due(), self.script.next_time()
        wake = due if at is None else at if due is None else min(due, at)
        if wake is None:
            if self.script.awaits_frames():     # the program waits for input: give it the next
                self._queue_script(force=True)
                return
            if self.state.headless:
                self.stop("idle")
                return
        wait = self.platform.wait if self.platform is not None else _sleep
        self.state.clock.wait(wake, wait)

    def main_loop(self) -> None:
        """glutMainLoop: passes until the run ends (see the package docstring)."""
        self.state.ensure()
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
                    self.state.clock.advance(self.state.idle_ms)
                else:
                    self._wait()
                self._frame_time()
        finally:
            self.running = False
            reason, action = self.stop_reason, self.state.action_on_close
            frames = self.output.frames
            limit = frames.limit if frames else None
            default, inline, progress = self.default_limit, self.inline, self.progress
            if progress is not None and frames is not None:
                progress.close(lambda: run_progress_text(frames.count, self.last_frame_ms, progress.elapsed()))
            self.deinit()
        _end_notice(reason, limit, default)
        if inline is not None and frames is not None and frames.shown() is not None:
            inline(frames.shown())
        if reason in ("leave", "closed") and action == K.ACTION_EXIT:
            raise SystemExit(0)

    def main_loop_event(self) -> None:
        """glutMainLoopEvent: one pass; virtual time moves one idle step per call."""
        self.state.ensure()
        self.run_pass()
        self.state.clock.advance(self.state.idle_ms)
        reason, self.stop_reason = self.stop_reason, None
        if reason in ("frames", "stall") or (reason == "closed"
                                             and self.state.action_on_close == K.ACTION_EXIT):
            self.deinit()
            raise SystemExit(0)

    def leave(self) -> None:
        """glutLeaveMainLoop."""
        self.stop("leave")

    def deinit(self) -> None:
        """Start over, as freeglut's fgDeinitialize: windows, callbacks and timers gone."""
        try:
            self.output.close()
        finally:
            for win in self.windows.values():
                win.closing = True
            self.windows.close_pending()
            self._defaults()


loop = Loop()


# ---- the Python API ---------------------------------------------------------------------

def script(*events: str | tuple) -> None:
    """Add scripted input: strings in FIXEDGL_INPUT's syntax, or tuples (when, kind, *args)."""
    for e in events:
        text = e if isinstance(e, str) else ":".join(str(p) for p in e)
        loop.script.add(parse_script(text))


def record() -> list:
    """A list that receives each frame of the coming run (RGBA uint8, top row first)."""
    return loop.output.record()


def reset() -> None:
    """Forget all GLUT state and configure() overrides (for tests running many programs)."""
    loop.deinit()
    configure()
