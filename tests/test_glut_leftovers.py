"""glutGet, glutDeviceGet, glutSetOption, glutInitDisplayString and game mode against
real freeglut under Xvfb: one program, run with PyOpenGL + freeglut and with its
imports swapped to fixedgl (headless), printing what each call answers and the
warnings each library gives."""
import json
import os
import re
import subprocess
import sys

import pytest

from fixedgl.enums import GLUT

PROGRAM = r'''
import json, sys
from OpenGL.GLUT import *
out = {}
glutInit([b"x"])
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 150)
win = glutCreateWindow(b"t")
glutDisplayFunc(lambda: None)
glutMainLoopEvent()
out["get"] = {n: glutGet(E[n]) for n in GETS}
out["device"] = {n: glutDeviceGet(E[n]) for n in DEVICES}
out["device_unknown"] = [glutDeviceGet(v) for v in (0x7777, 0, GLUT_WINDOW_WIDTH)]
for n, v in OPTIONS:
    glutSetOption(E[n], v)
out["options"] = {n: glutGet(E[n]) for n, _ in OPTIONS}
out["positions"] = []
for x, y in ((10, 20), (-5, 20), (0, 0)):
    glutSetOption(E["GLUT_ALLOW_NEGATIVE_WINDOW_POSITION"], 0)
    for allow in (0, 1):
        glutSetOption(E["GLUT_ALLOW_NEGATIVE_WINDOW_POSITION"], allow)
        glutInitWindowPosition(x, y)
        out["positions"].append([glutGet(E["GLUT_INIT_WINDOW_X"]), glutGet(E["GLUT_INIT_WINDOW_Y"])])
GM = ("GLUT_GAME_MODE_ACTIVE", "GLUT_GAME_MODE_POSSIBLE", "GLUT_GAME_MODE_WIDTH", "GLUT_GAME_MODE_HEIGHT",
      "GLUT_GAME_MODE_PIXEL_DEPTH", "GLUT_GAME_MODE_REFRESH_RATE", "GLUT_GAME_MODE_DISPLAY_CHANGED")
out["game_default"] = [glutGameModeGet(E[n]) for n in GM]
out["game_strings"] = []
for s in STRINGS:
    glutGameModeString(s.encode())
    out["game_strings"].append([glutGameModeGet(E[n]) for n in GM])
glutGameModeString(b"1280x1024:24@60")
out["enter"] = [glutEnterGameMode(), glutGetWindow(), glutGameModeGet(GLUT_GAME_MODE_ACTIVE)]
glutLeaveGameMode()
out["leave"] = [glutGetWindow(), glutGameModeGet(GLUT_GAME_MODE_ACTIVE), glutGameModeGet(99)]
out["display_strings"] = []
for s in DISPLAY_STRINGS:
    glutInitDisplayString(s.encode())
    out["display_strings"].append(glutGet(GLUT_INIT_DISPLAY_MODE))
print("RESULT" + json.dumps(out))
'''

# glutGet enums whose answer depends on neither the machine nor the clock (the screen,
# elapsed time, window position, visual id and depth size do)
GETS = ["GLUT_INIT_STATE", "GLUT_INIT_WINDOW_X", "GLUT_INIT_WINDOW_Y", "GLUT_INIT_WINDOW_WIDTH",
        "GLUT_INIT_WINDOW_HEIGHT", "GLUT_INIT_DISPLAY_MODE", "GLUT_INIT_MAJOR_VERSION", "GLUT_INIT_MINOR_VERSION",
        "GLUT_INIT_FLAGS", "GLUT_INIT_PROFILE", "GLUT_WINDOW_PARENT", "GLUT_WINDOW_NUM_CHILDREN",
        "GLUT_WINDOW_CURSOR", "GLUT_MENU_NUM_ITEMS", "GLUT_ACTION_ON_WINDOW_CLOSE", "GLUT_RENDERING_CONTEXT",
        "GLUT_DIRECT_RENDERING", "GLUT_AUX", "GLUT_MULTISAMPLE", "GLUT_SKIP_STALE_MOTION_EVENTS",
        "GLUT_GEOMETRY_VISUALIZE_NORMALS", "GLUT_STROKE_FONT_DRAW_JOIN_DOTS",
        "GLUT_ALLOW_NEGATIVE_WINDOW_POSITION", "GLUT_WINDOW_WIDTH", "GLUT_WINDOW_HEIGHT",
        "GLUT_WINDOW_BUFFER_SIZE", "GLUT_WINDOW_STENCIL_SIZE", "GLUT_WINDOW_RED_SIZE", "GLUT_WINDOW_GREEN_SIZE",
        "GLUT_WINDOW_BLUE_SIZE", "GLUT_WINDOW_ALPHA_SIZE", "GLUT_WINDOW_ACCUM_RED_SIZE",
        "GLUT_WINDOW_ACCUM_GREEN_SIZE", "GLUT_WINDOW_ACCUM_BLUE_SIZE", "GLUT_WINDOW_ACCUM_ALPHA_SIZE",
        "GLUT_WINDOW_DOUBLEBUFFER", "GLUT_WINDOW_RGBA", "GLUT_WINDOW_COLORMAP_SIZE", "GLUT_WINDOW_NUM_SAMPLES",
        "GLUT_WINDOW_STEREO", "GLUT_DISPLAY_MODE_POSSIBLE", "GLUT_WINDOW_BORDER_WIDTH",
        "GLUT_WINDOW_HEADER_HEIGHT"]
# glutDeviceGet enums of the keyboard, mouse and absent devices (freeglut under Xvfb
# reports 10 mouse buttons and a phantom joystick and spaceball's counts: not these)
DEVICES = ["GLUT_HAS_KEYBOARD", "GLUT_HAS_MOUSE", "GLUT_HAS_SPACEBALL", "GLUT_HAS_DIAL_AND_BUTTON_BOX",
           "GLUT_HAS_TABLET", "GLUT_NUM_BUTTON_BOX_BUTTONS", "GLUT_NUM_DIALS", "GLUT_NUM_TABLET_BUTTONS",
           "GLUT_DEVICE_IGNORE_KEY_REPEAT", "GLUT_DEVICE_KEY_REPEAT", "GLUT_HAS_JOYSTICK", "GLUT_JOYSTICK_POLL_RATE"]
OPTIONS = [("GLUT_AUX", 3), ("GLUT_MULTISAMPLE", 2), ("GLUT_STROKE_FONT_DRAW_JOIN_DOTS", 1),
           ("GLUT_ALLOW_NEGATIVE_WINDOW_POSITION", 1), ("GLUT_ACTION_ON_WINDOW_CLOSE", 1),
           ("GLUT_INIT_WINDOW_X", 40), ("GLUT_INIT_WINDOW_Y", 30), ("GLUT_INIT_WINDOW_WIDTH", 90),
           ("GLUT_INIT_DISPLAY_MODE", 0x12)]
STRINGS = ["640x480:24@60", "800x600", "1280x1024", "1x1:32", "bogus", "640x480:16@30", "640x480@75",
           ":16@60", ":32", "@85", "640", "640x", "x480", " 800x600", "0x10x20", "010x20:8", "-5x-7:-1@-2",
           "1024x768:", "1024x768:24@", "", "800 x 600"]
DISPLAY_STRINGS = ["rgb double depth", "rgba>=8 depth>=16 stencil alpha", "single index", "d s", "acca acc=8",
                   "borderless aux stereo luminance", "num samples"]
WARNINGS = re.compile(r"(unable to parse game mode string.*|failed to change screen settings|"
                      r"Unknown gamemode get.*|glutDeviceGet\(\): missing enum handle.*)$")


def run(module, tmp_path):
    source = f"E = {GLUT!r}\nGETS = {GETS!r}\nDEVICES = {DEVICES!r}\nOPTIONS = {OPTIONS!r}\nSTRINGS = {STRINGS!r}\n" \
             f"DISPLAY_STRINGS = {DISPLAY_STRINGS!r}\n" + PROGRAM
    if module == "fixedgl":
        source = source.replace("from OpenGL.", "from fixedgl.")
        env = dict(os.environ, FIXEDGL_HEADLESS="1", FIXEDGL_PROGRESS="0")
    else:
        env = dict(os.environ, PYOPENGL_PLATFORM="glx")
    path = tmp_path / f"probe_{module}.py"
    path.write_text(source)
    r = subprocess.run([sys.executable, str(path)], env=env, capture_output=True, text=True, timeout=120,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    result = json.loads(r.stdout.split("RESULT", 1)[1])
    warnings = [m.group(1) for line in r.stderr.splitlines() if (m := WARNINGS.search(line))]
    return result, warnings


@pytest.fixture(scope="module")
def freeglut_answers(tmp_path_factory):
    if not os.environ.get("DISPLAY"):
        pytest.skip("real freeglut needs an X display (run under Xvfb)")
    return run("pyopengl", tmp_path_factory.mktemp("freeglut"))


@pytest.fixture(scope="module")
def fixedgl_answers(tmp_path_factory):
    return run("fixedgl", tmp_path_factory.mktemp("fixedgl"))


@pytest.mark.parametrize("part", ["get", "device", "device_unknown", "options", "positions", "game_default",
                                  "game_strings",
                                  "enter", "leave", "display_strings"])
def test_as_freeglut(freeglut_answers, fixedgl_answers, part):
    assert fixedgl_answers[0][part] == freeglut_answers[0][part]


def test_warnings_as_freeglut(freeglut_answers, fixedgl_answers):
    assert fixedgl_answers[1] == freeglut_answers[1]
