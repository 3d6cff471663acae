"""The GLUT runtime: windows, callbacks, timers, the clock, scripted input, frames.

GLUT.py's functions are thin names over `loop`, the one `Loop` of the process. The
loop is freeglut's glutMainLoop, run in a glfw window (fixedgl/window.py) or headless.
The modules split as freeglut's sources do:
    main.py       the loop (fg_main.c): passes, timers, idle, waiting, stopping
    window.py     GLUT windows (fg_window.c): an offscreen framebuffer or a glfw window
    callbacks.py  callback registration and dispatch (fg_callbacks.c)
    state.py      glutGet, glutDeviceGet, glutGetModifiers, glutSetOption (fg_state.c)
    init.py       glutInit, the display mode and window geometry, FIXEDGL_* settings (fg_init.c)
    input.py      scripted input
    frames.py     the clock and frame output
The input events (Input, the key map K) are in fixedgl/events.py, shared with the glfw
window (fixedgl/window.py), which imports nothing of the loop.

Window or headless
    glutInit decides once. FIXEDGL_HEADLESS=1 runs headless; FIXEDGL_HEADLESS=0 asks
    for a window (with no display glutCreateWindow raises fixedgl.Error saying how to
    run headless). Unset: a window when there is a display (DISPLAY or WAYLAND_DISPLAY;
    always on macOS and Windows) and glfw starts, else headless, with one notice on
    stderr. A headless window is an offscreen framebuffer of the window's size (RGBA8; RGB8,
    reading alpha 1, without GLUT_ALPHA, as an X11 RGB visual;
    24-bit depth, 8-bit stencil with GLUT_STENCIL); drawing works with or without a
    main loop. A window draws into the same kind of framebuffer and shows it
    (glutSwapBuffers, or glFlush when single-buffered), so both give the same pixels.

One pass of the loop (glutMainLoopEvent), in both modes
    1. input: window events, then the scripted events that are due;
    2. timers that are due, in due-time order (ties in registration order); a timer
       registered during this step waits for the next pass;
    3. window work: display, if a redisplay is posted. Each display is one frame,
       numbered from 0, taken when the display callback returns (however often it
       swaps). A glutSwapBuffers (single-buffered: glFlush) in any other callback
       (idle, timer, input) is a frame of its own, counted the same way.
    A new window first gets visibility(GLUT_VISIBLE) and reshape(w, h) (the default
    reshape calls glViewport(0, 0, w, h)), before any input, as on X11.
    glutMainLoop repeats passes; between them it calls the idle function if there is
    one, else waits for the next wake-up (a timer, a timed scripted event, an event).

Virtual time (headless; FIXEDGL_CLOCK=virtual or real picks either clock in either mode)
    GLUT_ELAPSED_TIME reads the clock in whole ms, 0 at glutInit; callbacks take no time.
    With an idle function each pass moves the clock IDLE_STEP_MS = 16 ms (one 60 Hz
    frame). Without one, when nothing is posted the clock jumps to the next wake-up.
    A frame swapped outside a display callback takes 1000 / FIXEDGL_FPS ms (60 frames
    a second by default; configure(fps=)) when nothing else moved the clock in its
    pass, so a program that redraws from its keyboard callback animates in time.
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

Python API (fixedgl.freeglut): configure(headless=, frames=, output=, input=, clock=,
fps=, idle_ms=) overrides the variables; script(...) adds scripted input; record() collects
frames; reset() forgets everything (tests that run several programs in one process).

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
    menu:[BUTTON:]VALUE  choose the entry of value VALUE (depth first through submenus)
                         of the menu attached to BUTTON (default: the first attached of
                         right, left, middle): menu status callbacks, then the menu's
                         callback(VALUE). A press of a button with a menu attached opens
                         the menu (status callbacks only) instead of reaching the mouse
                         callback, as in freeglut. In a window the press opens a popup
                         (fixedgl/popup.py) that the pointer drives as freeglut's.
    MODS: shift, ctrl, alt, super, joined with +; glutGetModifiers reads them in the
    callback. Keyboard and special callbacks get the pointer's last position.
"""
from .frames import IDLE_STEP_MS
from .init import configure, notice
from .main import DEFAULT_FRAMES, STALL_MS, STALL_PASSES, loop, record, reset, script
from .state import VIRTUAL_SCREEN

__all__ = ["configure", "script", "record", "reset", "loop", "notice", "DEFAULT_FRAMES",
           "IDLE_STEP_MS", "STALL_MS", "STALL_PASSES", "VIRTUAL_SCREEN"]
