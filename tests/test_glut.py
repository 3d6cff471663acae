"""The GLUT loop: headless windows, virtual time, timers, scripted input, frame output,
and a window under Xvfb giving the same frames as a headless run.

In-process tests run headless (freeglut.configure(headless=True)); every run that may
open a glfw window, or reads the FIXEDGL_* variables, is a subprocess.
"""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import fixedgl as F
from fixedgl import current, freeglut
from tests.harness import assert_images_match

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIZE = 128


@pytest.fixture(autouse=True)
def _glut(fresh_glut):
    """Every test here starts from a fresh headless GLUT (conftest.fresh_glut)."""


def frame_of(image):
    """A recorded frame (top row first) in glReadPixels' order, as the harness returns."""
    return np.ascontiguousarray(image[::-1])


# ---- scenes (module level: the Mesa reference imports them) ---------------------------

def depth_scene(gl):
    gl.glClearColor(0.2, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0, 1, 0)                       # near, drawn first
    for x, y in [(-0.8, -0.6), (0.6, -0.7), (0.0, 0.8)]:
        gl.glVertex3f(x, y, -0.5)
    gl.glColor3f(1, 0, 0)                       # far, hidden where they overlap
    for x, y in [(-0.3, -0.9), (0.9, -0.2), (0.2, 0.9)]:
        gl.glVertex3f(x, y, 0.5)
    gl.glEnd()


CUBE = [((1, 0, 0), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
        ((0, 1, 0), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
        ((0, 0, 1), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
        ((1, 1, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
        ((0, 1, 1), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
        ((1, 0, 1), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]


def animated_scene(gl, angle=0.0, cam=0.0):
    """The state of the animated program's frame: a floor grid and a spinning cube."""
    gl.glClearColor(0.1, 0.12, 0.15, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(50.0, 1.0, 1.0, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(cam, 3.0, 8.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0)
    gl.glColor3f(0.6, 0.6, 0.6)
    gl.glBegin(gl.GL_LINES)
    for i in range(-5, 6):
        gl.glVertex3f(-5, 0, i)
        gl.glVertex3f(5, 0, i)
        gl.glVertex3f(i, 0, -5)
        gl.glVertex3f(i, 0, 5)
    gl.glEnd()
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 1.2, 0.0)
    gl.glRotatef(angle, 0, 1, 0)
    gl.glRotatef(25, 1, 0, 0)
    gl.glBegin(gl.GL_QUADS)
    for color, corners in CUBE:
        for k, v in enumerate(corners):
            gl.glColor3f(*[c * (0.6 + 0.1 * k) for c in color])
            gl.glVertex3f(*v)
    gl.glEnd()
    gl.glPopMatrix()


# ---- the animated program (also run in subprocesses) ----------------------------------

SCRIPT = "3:special:LEFT; 5:special:shift+RIGHT"
# (angle, camera x, GLUT_ELAPSED_TIME) of frames 0..7 by the loop's rules: a 50 ms timer
# spins 7 degrees and redisplays; each scripted key comes right after the frame before
# its number and redisplays at once (shift doubles the step).
EXPECTED = [(0, 0.0, 0), (7, 0.0, 50), (14, 0.0, 100), (14, -0.5, 100), (21, -0.5, 150),
            (21, 0.5, 150), (28, 0.5, 200), (35, 0.5, 250)]


class Animated:
    """A course-style program: timer + glutPostRedisplay, special keys move the camera."""

    def __init__(self):
        self.angle, self.cam, self.log = 0, 0.0, []

    def display(self):
        self.log.append((self.angle, self.cam, F.glutGet(F.GLUT_ELAPSED_TIME)))
        animated_scene(F, self.angle, self.cam)
        F.glutSwapBuffers()

    def timer(self, value):
        self.angle = (self.angle + 7) % 360
        F.glutPostRedisplay()
        F.glutTimerFunc(50, self.timer, value + 1)

    def special(self, key, x, y):
        step = 1.0 if F.glutGetModifiers() & F.GLUT_ACTIVE_SHIFT else 0.5
        if key == F.GLUT_KEY_LEFT:
            self.cam -= step
        elif key == F.GLUT_KEY_RIGHT:
            self.cam += step
        F.glutPostRedisplay()

    def main(self):
        F.glutInit(sys.argv[:1])
        F.glutInitDisplayMode(F.GLUT_DOUBLE | F.GLUT_RGB | F.GLUT_DEPTH)
        F.glutInitWindowSize(SIZE, SIZE)
        F.glutCreateWindow(b"animated")
        print("context:", type(current.context()).__name__, flush=True)
        F.glutDisplayFunc(self.display)
        F.glutSpecialFunc(self.special)
        F.glutTimerFunc(50, self.timer, 0)
        F.glutMainLoop()
        return self


def animated_main():
    Animated().main()


class Typing:
    """A program driven only by input: each key turns the cube and redisplays."""

    def __init__(self):
        self.angle = 0

    def display(self):
        animated_scene(F, self.angle, 0.0)
        F.glFlush()

    def keyboard(self, key, x, y):
        self.angle += 10 if key == b"a" else 20
        F.glutPostRedisplay()

    def special(self, key, x, y):
        self.angle -= 15
        F.glutPostRedisplay()

    def main(self):
        F.glutInit()
        F.glutInitDisplayMode(F.GLUT_SINGLE | F.GLUT_RGB | F.GLUT_DEPTH)
        F.glutInitWindowSize(SIZE, 96)
        F.glutCreateWindow("typing")
        print("context:", type(current.context()).__name__, flush=True)
        F.glutDisplayFunc(self.display)
        F.glutKeyboardFunc(self.keyboard)
        F.glutSpecialFunc(self.special)
        F.glutMainLoop()


def typing_main():
    Typing().main()


def run_program(main, tmp_path, **env):
    """Run tests.test_glut.<main>() in a fresh interpreter with FIXEDGL_* settings."""
    full = {k: v for k, v in os.environ.items() if not k.startswith("FIXEDGL_")}
    full["PYTHONPATH"] = ROOT + os.pathsep + full.get("PYTHONPATH", "")
    for k, v in env.items():
        if v is None:
            full.pop(k, None)
        else:
            full[k] = str(v)
    return subprocess.run([sys.executable, "-c", f"from tests.test_glut import {main}; {main}()"],
                          cwd=str(tmp_path), env=full, capture_output=True, text=True, timeout=300)


def read_png(path):
    from PIL import Image
    return np.asarray(Image.open(path))


def run_animated(frames=8, script=SCRIPT):
    freeglut.configure(headless=True, frames=frames)
    freeglut.script(script)
    images = freeglut.record()
    prog = Animated().main()
    return prog.log, images


# ---- headless windows ------------------------------------------------------------------

def test_create_window_headless_framebuffer():
    assert F.glutInit([b"prog", "-geometry", "96x64+10+20", "arg"]) == [b"prog", b"arg"]
    F.glutInitDisplayMode(F.GLUT_SINGLE | F.GLUT_RGB | F.GLUT_DEPTH)
    assert F.glutCreateWindow(b"bytes title") == 1
    ctx = current.context()
    assert (ctx.width, ctx.height) == (96, 64) and not ctx.double
    assert F.glGetIntegerv(F.GL_VIEWPORT).tolist() == [0, 0, 96, 64]
    assert F.glGetIntegerv(F.GL_DEPTH_BITS) == 24
    assert F.glGetIntegerv(F.GL_STENCIL_BITS) == 0
    assert [F.glutGet(getattr(F, "GLUT_" + n)) for n in (
        "WINDOW_WIDTH", "WINDOW_HEIGHT", "WINDOW_X", "WINDOW_Y", "WINDOW_DEPTH_SIZE",
        "WINDOW_STENCIL_SIZE", "WINDOW_DOUBLEBUFFER", "ELAPSED_TIME", "INIT_WINDOW_WIDTH",
        "DISPLAY_MODE_POSSIBLE", "WINDOW_RGBA")] == [96, 64, 10, 20, 24, 0, 0, 0, 96, 1, 1]
    assert F.glutGet(F.GLUT_INIT_DISPLAY_MODE) == F.GLUT_DEPTH
    assert F.glutGetWindow() == 1


def test_stencil_and_double_when_asked():
    F.glutInit()
    F.glutInitDisplayMode(F.GLUT_DOUBLE | F.GLUT_RGBA | F.GLUT_DEPTH | F.GLUT_STENCIL)
    F.glutInitWindowSize(40, 30)
    F.glutCreateWindow("stencil")
    ctx = current.context()
    assert (ctx.width, ctx.height, ctx.double) == (40, 30, True)
    assert F.glGetIntegerv(F.GL_STENCIL_BITS) == 8
    assert F.glutGet(F.GLUT_WINDOW_STENCIL_SIZE) == 8 and F.glutGet(F.GLUT_WINDOW_DOUBLEBUFFER) == 1
    F.glClear(F.GL_STENCIL_BUFFER_BIT)
    assert F.glGetError() == F.GL_NO_ERROR


def test_drawing_without_main_loop(reference):
    F.glutInit()
    F.glutInitDisplayMode(F.GLUT_SINGLE | F.GLUT_RGB | F.GLUT_DEPTH)
    F.glutInitWindowSize(SIZE, SIZE)
    F.glutCreateWindow("no loop")
    depth_scene(F)
    F.glFlush()
    ours = np.frombuffer(F.glReadPixels(0, 0, SIZE, SIZE, F.GL_RGBA, F.GL_UNSIGNED_BYTE),
                         np.uint8).reshape(SIZE, SIZE, 4)
    ref, _ = reference.run(depth_scene, (SIZE, SIZE))
    assert_images_match(ours, ref)


def test_calls_before_a_window_name_the_fix():
    F.glutInit()
    with pytest.raises(F.Error, match="glutCreateWindow"):
        F.glutPostRedisplay()
    with pytest.raises(F.Error, match="no windows"):
        F.glutMainLoop()


# ---- the animated program: deterministic, and Mesa's pixels --------------------------------

def test_animated_program_frames_are_deterministic_and_match_mesa(reference):
    log, images = run_animated()
    assert log == EXPECTED
    assert len(images) == 8 and images[0].shape == (SIZE, SIZE, 4)
    freeglut.reset()
    log2, images2 = run_animated()
    assert log2 == log
    assert all(np.array_equal(a, b) for a, b in zip(images, images2))
    assert not np.array_equal(images[2], images[3])          # the key moved the camera
    for k in (0, 3, 5, 7):
        angle, cam, _ = EXPECTED[k]
        ref, _ = reference.run(animated_scene, (SIZE, SIZE), angle=angle, cam=cam)
        assert_images_match(frame_of(images[k]), ref)


# ---- virtual time ---------------------------------------------------------------------------

def _window(display=lambda: None, size=(32, 32)):
    F.glutInit()
    F.glutInitWindowSize(*size)
    wid = F.glutCreateWindow("t")
    F.glutDisplayFunc(display)
    return wid


def test_timers_fire_in_due_time_order_on_the_virtual_clock():
    fired = []

    def timer(name):
        fired.append((name, F.glutGet(F.GLUT_ELAPSED_TIME)))
        if name == "C":
            F.glutTimerFunc(5, timer, "E")
            F.glutTimerFunc(0, timer, "F")       # waits for the next pass, still at 10 ms

    _window()
    for ms, name in [(30, "A"), (10, "B"), (10, "C"), (0, "D"), (-5, "G")]:
        F.glutTimerFunc(ms, timer, name)
    F.glutMainLoop()                             # returns: nothing pending after A
    assert fired == [("D", 0), ("G", 0), ("B", 10), ("C", 10), ("F", 10), ("E", 15), ("A", 30)]
    assert freeglut.loop.windows == {}           # GLUT starts over, as after fgDeinitialize


def test_idle_function_advances_16_ms_per_pass():
    seen = []

    def idle():
        seen.append(F.glutGet(F.GLUT_ELAPSED_TIME))
        F.glutPostRedisplay()
        if len(seen) == 8:
            F.glutLeaveMainLoop()

    _window(display=lambda: seen.append("frame"))
    F.glutSetOption(F.GLUT_ACTION_ON_WINDOW_CLOSE, F.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    F.glutIdleFunc(idle)
    F.glutMainLoop()
    assert seen == ["frame", 0, "frame", 16, "frame", 32, "frame", 48]


def test_headless_run_without_frame_limit_ends_after_default_frames(capsys):
    freeglut.configure(frames=None)
    count = []
    _window(display=lambda: count.append(1))
    F.glutIdleFunc(F.glutPostRedisplay)
    F.glutMainLoop()
    assert len(count) == freeglut.DEFAULT_FRAMES == 100
    assert "stopped after 100 frames" in capsys.readouterr().err


def test_timer_chain_without_frames_stops_after_virtual_stall():
    ticks = []

    def timer(v):
        ticks.append(v)
        F.glutTimerFunc(1000, timer, v + 1)

    _window()
    F.glutTimerFunc(0, timer, 0)
    F.glutMainLoop()        # the first pass more than 60 s after the only frame (t = 0) stops
    assert ticks == list(range(freeglut.STALL_MS // 1000 + 2))


def test_zero_ms_timer_chain_without_frames_stops():
    ticks = []

    def timer(v):
        ticks.append(F.glutGet(F.GLUT_ELAPSED_TIME))
        F.glutTimerFunc(0, timer, v + 1)

    _window()
    F.glutTimerFunc(0, timer, 0)
    F.glutMainLoop()
    assert set(ticks) == {0} and len(ticks) > 1000


def test_main_loop_event_pass_by_pass():
    frames = []
    _window(display=lambda: frames.append(F.glutGet(F.GLUT_ELAPSED_TIME)))
    F.glutTimerFunc(20, lambda v: F.glutPostRedisplay(), 0)
    for _ in range(3):
        F.glutMainLoopEvent()
    assert frames == [0, 32]                    # 16 ms per call; the timer fired at 32 >= 20


def test_frame_limit_ends_a_glut_main_loop_event_program():
    freeglut.configure(frames=3)
    _window(display=F.glutPostRedisplay)
    with pytest.raises(SystemExit):
        while True:
            F.glutMainLoopEvent()


# ---- input: scripted keys, special keys, mouse -----------------------------------------------

def test_keyboard_special_and_mouse_through_scripted_input():
    events = []
    frames = []

    def log(name):
        return lambda *args: (events.append((name, len(frames), args, F.glutGetModifiers())),
                              F.glutPostRedisplay())

    _window(display=lambda: frames.append(1))
    for name in ("Keyboard", "KeyboardUp", "Special", "SpecialUp", "Mouse", "Motion", "PassiveMotion"):
        getattr(F, f"glut{name}Func")(log(name))
    freeglut.script("1:key:a; 1:key:shift+b; 2:keydown:ctrl+c; 2:special:F1; 3:specialdown:alt+UP",
                    "@500:click:right:5:6; 4:mouse:left:down:10:11; 4:move:12:13; "
                    "4:mouse:left:up:12:13; 5:move:1:2; 5:key:esc; 5:key:colon; 5:key:+",
                    (6, "special", "shift+ctrl+PAGE_DOWN"), (6, "key", "plus"))
    F.glutMainLoop()
    S, C, A = F.GLUT_ACTIVE_SHIFT, F.GLUT_ACTIVE_CTRL, F.GLUT_ACTIVE_ALT
    assert events == [
        ("Keyboard", 1, (b"a", 0, 0), 0), ("KeyboardUp", 1, (b"a", 0, 0), 0),
        ("Keyboard", 1, (b"B", 0, 0), S), ("KeyboardUp", 1, (b"B", 0, 0), S),
        ("Keyboard", 2, (b"\x03", 0, 0), C),
        ("Special", 2, (F.GLUT_KEY_F1, 0, 0), 0), ("SpecialUp", 2, (F.GLUT_KEY_F1, 0, 0), 0),
        ("Special", 3, (F.GLUT_KEY_UP, 0, 0), A),
        ("Mouse", 4, (F.GLUT_LEFT_BUTTON, F.GLUT_DOWN, 10, 11), 0),
        ("Motion", 4, (12, 13), 0),
        ("Mouse", 4, (F.GLUT_LEFT_BUTTON, F.GLUT_UP, 12, 13), 0),
        ("PassiveMotion", 5, (1, 2), 0),
        ("Keyboard", 5, (b"\x1b", 1, 2), 0), ("KeyboardUp", 5, (b"\x1b", 1, 2), 0),
        ("Keyboard", 5, (b":", 1, 2), 0), ("KeyboardUp", 5, (b":", 1, 2), 0),
        ("Keyboard", 5, (b"+", 1, 2), 0), ("KeyboardUp", 5, (b"+", 1, 2), 0),
        ("Special", 6, (F.GLUT_KEY_PAGE_DOWN, 1, 2), S | C),
        ("SpecialUp", 6, (F.GLUT_KEY_PAGE_DOWN, 1, 2), S | C),
        ("Keyboard", 6, (b"+", 1, 2), 0), ("KeyboardUp", 6, (b"+", 1, 2), 0),
        # nothing left but the timed click: the clock jumps to it
        ("Mouse", 7, (F.GLUT_RIGHT_BUTTON, F.GLUT_DOWN, 5, 6), 0),
        ("Mouse", 7, (F.GLUT_RIGHT_BUTTON, F.GLUT_UP, 5, 6), 0),
    ]
    assert F.glutGetModifiers() == 0             # outside input callbacks


def test_wheel_buttons_and_mouse_wheel_func():
    got = []
    _window()
    F.glutMouseFunc(lambda *a: got.append(("mouse",) + a))
    freeglut.script("0:click:wheelup:3:4")
    F.glutMainLoop()
    assert got == [("mouse", 3, F.GLUT_DOWN, 3, 4), ("mouse", 3, F.GLUT_UP, 3, 4)]
    got.clear()
    _window()
    F.glutMouseWheelFunc(lambda *a: got.append(("wheel",) + a))
    freeglut.script("0:click:wheeldown:3:4")
    F.glutMainLoop()
    assert got == [("wheel", 0, -1, 3, 4)]


def test_bad_script_names_the_syntax():
    for bad in ("x:key:a", "1:key:ab", "1:special:NOPE", "1:jump", "1:key:hyper+a"):
        with pytest.raises(F.Error, match="FRAME:KIND"):
            freeglut.script(bad)


def test_reshape_event_resizes_and_default_reshape_sets_viewport():
    sizes = []
    _window(display=lambda: sizes.append(tuple(F.glGetIntegerv(F.GL_VIEWPORT))), size=(50, 40))
    freeglut.script("1:reshape:64:32")
    images = freeglut.record()
    F.glutMainLoop()
    assert sizes == [(0, 0, 50, 40), (0, 0, 64, 32)]
    assert [i.shape[:2] for i in images] == [(40, 50), (32, 64)]
    got = []
    _window(size=(50, 40))
    F.glutReshapeFunc(lambda w, h: got.append((w, h)))
    F.glutReshapeWindow(20, 10)
    F.glutMainLoop()
    assert got == [(50, 40), (20, 10)]


# ---- ending the loop ---------------------------------------------------------------------------

def test_leave_main_loop_exits_as_freeglut_by_default():
    _window(display=F.glutLeaveMainLoop)
    with pytest.raises(SystemExit) as e:
        F.glutMainLoop()
    assert e.value.code == 0
    _window(display=F.glutLeaveMainLoop)
    F.glutSetOption(F.GLUT_ACTION_ON_WINDOW_CLOSE, F.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    F.glutMainLoop()
    assert freeglut.loop.windows == {}


def test_closing_the_window():
    closed = []
    _window()
    F.glutCloseFunc(lambda: closed.append(1))
    freeglut.script("0:close")
    with pytest.raises(SystemExit):
        F.glutMainLoop()
    _window()
    F.glutCloseFunc(lambda: closed.append(2))
    F.glutSetOption(F.GLUT_ACTION_ON_WINDOW_CLOSE, F.GLUT_ACTION_CONTINUE_EXECUTION)
    freeglut.script("0:close")
    F.glutMainLoop()                              # the last window is gone: returns
    assert closed == [1, 2]


def test_sys_exit_in_a_callback_ends_the_program_with_its_output(tmp_path):
    freeglut.configure(output=str(tmp_path / "last.png"))
    _window(display=lambda: F.glClear(F.GL_COLOR_BUFFER_BIT))
    F.glClearColor(0, 0, 1, 1)
    F.glutKeyboardFunc(lambda key, x, y: sys.exit(3) if key == b"q" else None)
    freeglut.script("1:key:q")
    with pytest.raises(SystemExit) as e:
        F.glutMainLoop()
    assert e.value.code == 3
    assert (read_png(tmp_path / "last.png") == [0, 0, 255]).all()


# ---- FIXEDGL_FRAMES and FIXEDGL_OUTPUT in a fresh interpreter -----------------------------------

def test_frames_and_output_variables(tmp_path):
    _, images = run_animated(frames=4)
    r = run_program("animated_main", tmp_path, FIXEDGL_HEADLESS=1, FIXEDGL_FRAMES=4,
                    FIXEDGL_INPUT=SCRIPT, FIXEDGL_OUTPUT="out/f_%03d.png")
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(tmp_path / "out")) == [f"f_{i:03d}.png" for i in range(4)]
    for i in range(4):
        png = read_png(tmp_path / "out" / f"f_{i:03d}.png")
        assert png.shape == (SIZE, SIZE, 3)
        assert np.array_equal(png, images[i][..., :3])
    r = run_program("animated_main", tmp_path, FIXEDGL_HEADLESS=1, FIXEDGL_FRAMES=4,
                    FIXEDGL_INPUT=SCRIPT, FIXEDGL_OUTPUT="last.png")
    assert r.returncode == 0, r.stderr
    assert np.array_equal(read_png(tmp_path / "last.png"), images[3][..., :3])


def test_no_display_runs_headless_with_a_notice(tmp_path):
    r = run_program("animated_main", tmp_path, DISPLAY=None, WAYLAND_DISPLAY=None,
                    FIXEDGL_FRAMES=2, FIXEDGL_OUTPUT="auto.png")
    assert r.returncode == 0, r.stderr
    assert "context: Context" in r.stdout
    assert r.stderr.count("no display found: running headless") == 1
    assert read_png(tmp_path / "auto.png").shape == (SIZE, SIZE, 3)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="a display always exists there")
def test_forced_window_without_display_says_how_to_run_headless(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setenv("FIXEDGL_HEADLESS", "0")
    freeglut.configure()
    F.glutInit()
    with pytest.raises(F.Error) as e:
        F.glutCreateWindow("needs a window")
    assert "FIXEDGL_HEADLESS=1" in str(e.value) and "no display" in str(e.value)


# ---- a window under Xvfb gives the headless frames --------------------------------------------------

needs_display = pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (Xvfb)")


def _compare_runs(tmp_path, main, frames, **env):
    runs = {}
    for mode, headless in (("window", 0), ("headless", 1)):
        r = run_program(main, tmp_path, FIXEDGL_HEADLESS=headless, FIXEDGL_FRAMES=frames,
                        FIXEDGL_OUTPUT=f"{mode}/f_%03d.png", **env)
        assert r.returncode == 0, r.stderr
        assert ("WindowContext" if headless == 0 else "context: Context") in r.stdout
        runs[mode] = [read_png(tmp_path / mode / f"f_{i:03d}.png") for i in range(frames)]
    for a, b in zip(runs["window"], runs["headless"]):
        assert np.array_equal(a, b)
    return runs["headless"]


@needs_display
def test_window_run_gives_the_headless_frames(tmp_path):
    frames = _compare_runs(tmp_path, "animated_main", 8, FIXEDGL_CLOCK="virtual", FIXEDGL_INPUT=SCRIPT)
    assert not np.array_equal(frames[2], frames[3])


@needs_display
def test_window_run_on_the_real_clock_gives_the_headless_frames(tmp_path):
    frames = _compare_runs(tmp_path, "typing_main", 4, FIXEDGL_INPUT="1:key:a; 2:key:b; 3:special:LEFT")
    assert frames[0].shape == (96, SIZE, 3)
    assert len({f.tobytes() for f in frames}) == 4


WINDOW_EVENTS = r'''
import json, time, glfw
from fixedgl import *
from fixedgl import context, current
got = []
def log(name):
    def f(*a):
        got.append([name, [x.decode("latin-1") if isinstance(x, bytes) else x for x in a], glutGetModifiers()])
    return f
glutInit()
glutInitWindowSize(64, 48)
glutCreateWindow("events")
ctx = current.context()
glutDisplayFunc(lambda: (glClearColor(1, 0.5, 0, 1), glClear(GL_COLOR_BUFFER_BIT), glFlush()))
for n in ("Keyboard", "KeyboardUp", "Special", "SpecialUp", "Mouse"):
    globals()["glut%sFunc" % n](log(n))
w = ctx.window
def key(k, action=glfw.PRESS, mods=0, char=None):
    ctx._on_key(w, k, 0, action, mods)
    if char:
        ctx._on_char(w, ord(char))
key(glfw.KEY_A, char="a"); key(glfw.KEY_A, glfw.RELEASE)
key(glfw.KEY_A, mods=glfw.MOD_SHIFT, char="A"); key(glfw.KEY_A, glfw.RELEASE, glfw.MOD_SHIFT)
key(glfw.KEY_C, mods=glfw.MOD_CONTROL); key(glfw.KEY_C, glfw.RELEASE, glfw.MOD_CONTROL)
key(glfw.KEY_ESCAPE)
key(glfw.KEY_LEFT); key(glfw.KEY_LEFT, glfw.RELEASE)
key(glfw.KEY_F1)
key(glfw.KEY_KP_4)
key(glfw.KEY_KP_4, mods=glfw.MOD_NUM_LOCK, char="4")
key(glfw.KEY_LEFT_SHIFT)
ctx._on_button(w, glfw.MOUSE_BUTTON_RIGHT, glfw.PRESS, glfw.MOD_ALT)
ctx._on_scroll(w, 0, 1)
glutMainLoopEvent()
glutIgnoreKeyRepeat(1)
key(glfw.KEY_B, glfw.REPEAT, char="b")
glutMainLoopEvent()
ctx.blit()
same = bool((ctx.screen_image()[..., :3] == ctx.image()[..., :3]).all())
events = [[n, a[:-2] if n != "Mouse" else a[:2], m] for n, a, m in got]
size = [glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)]
got.clear()
glutReshapeFunc(log("Reshape"))
glutReshapeWindow(80, 60)                  # through the X server: glfw reports the new size
for _ in range(200):
    glutMainLoopEvent()
    if got:
        break
    time.sleep(0.01)
print(json.dumps({"events": events, "screen": same, "size": size, "kind": type(ctx).__name__,
                  "reshaped": got, "fbo": [ctx.width, ctx.height]}), flush=True)
glutCloseFunc(lambda: print("closed", flush=True))
ctx._on_close(w)                           # glfw's close callback: the user closes the window
glutMainLoop()                             # GLUT_ACTION_EXIT: SystemExit(0)
print("not reached")
'''


@needs_display
def test_window_events_map_to_glut_callbacks(tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("FIXEDGL_")}
    env.update(PYTHONPATH=ROOT, FIXEDGL_HEADLESS="0")
    r = subprocess.run([sys.executable, "-c", WINDOW_EVENTS], cwd=str(tmp_path), env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.strip().splitlines()
    assert lines[-1] == "closed"                # closing the window ends the program cleanly
    out = json.loads(lines[-2])
    assert out["reshaped"] == [["Reshape", [80, 60], 0]] and out["fbo"] == [80, 60]
    S, C, A = F.GLUT_ACTIVE_SHIFT, F.GLUT_ACTIVE_CTRL, F.GLUT_ACTIVE_ALT
    assert out["kind"] == "WindowContext" and out["size"] == [64, 48] and out["screen"]
    assert out["events"] == [
        ["Keyboard", ["a"], 0], ["KeyboardUp", ["a"], 0],
        ["Keyboard", ["A"], S], ["KeyboardUp", ["A"], S],
        ["Keyboard", ["\x03"], C], ["KeyboardUp", ["\x03"], C],
        ["Keyboard", ["\x1b"], 0],
        ["Special", [F.GLUT_KEY_LEFT], 0], ["SpecialUp", [F.GLUT_KEY_LEFT], 0],
        ["Special", [F.GLUT_KEY_F1], 0],
        ["Special", [F.GLUT_KEY_LEFT], 0],              # keypad 4 without num lock
        ["Keyboard", ["4"], 0],                          # and with it
        ["Special", [F.GLUT_KEY_SHIFT_L], 0],
        ["Mouse", [F.GLUT_RIGHT_BUTTON, F.GLUT_DOWN], A],
        ["Mouse", [3, F.GLUT_DOWN], A], ["Mouse", [3, F.GLUT_UP], A],
        # the repeated b is ignored (glutIgnoreKeyRepeat)
    ]


def test_freeglut_key_codes():
    codes = {n: getattr(F, "GLUT_KEY_" + n) for n in (
        "F1", "F12", "LEFT", "UP", "RIGHT", "DOWN", "PAGE_UP", "PAGE_DOWN", "HOME", "END",
        "INSERT", "NUM_LOCK", "BEGIN", "DELETE", "SHIFT_L", "SHIFT_R", "CTRL_L", "CTRL_R",
        "ALT_L", "ALT_R", "SUPER_L", "SUPER_R")}
    assert list(codes.values()) == [1, 12, 100, 101, 102, 103, 104, 105, 106, 107, 108,
                                    0x6D, 0x6E, 0x6F, 0x70, 0x71, 0x72, 0x73, 0x74, 0x75, 0x76, 0x77]
    assert (F.GLUT_ACTIVE_SHIFT, F.GLUT_ACTIVE_CTRL, F.GLUT_ACTIVE_ALT, F.GLUT_ACTIVE_SUPER) == (1, 2, 4, 8)
