"""GLUT menus: building them as freeglut does (compared with real freeglut's glutGetMenu
and GLUT_MENU_NUM_ITEMS), and choosing entries by scripted input headless."""
import os
import subprocess
import sys

import pytest

import fixedgl
import fixedgl as F
from fixedgl import freeglut


@pytest.fixture(autouse=True)
def fresh():
    freeglut.reset()
    freeglut.configure(headless=True)
    yield
    freeglut.reset()


def build(G, log):
    """Menu calls on namespace G; log what freeglut reports after each."""
    G.glutInitWindowSize(32, 32)
    G.glutCreateWindow(b"menus")
    G.glutDisplayFunc(lambda: None)
    sub = G.glutCreateMenu(lambda v: None)
    G.glutAddMenuEntry(b"small", 11)
    G.glutAddMenuEntry(b"large", 12)
    log.append((G.glutGetMenu(), G.glutGet(G.GLUT_MENU_NUM_ITEMS)))
    top = G.glutCreateMenu(lambda v: None)
    G.glutAddMenuEntry(b"red", 1)
    G.glutAddSubMenu(b"size", sub)
    G.glutAddMenuEntry(b"quit", 99)
    log.append((G.glutGetMenu(), G.glutGet(G.GLUT_MENU_NUM_ITEMS)))
    G.glutChangeToMenuEntry(2, b"green", 2)
    G.glutChangeToSubMenu(1, b"sizes", sub)
    G.glutRemoveMenuItem(3)
    G.glutRemoveMenuItem(7)                  # no such item: ignored
    log.append((G.glutGetMenu(), G.glutGet(G.GLUT_MENU_NUM_ITEMS)))
    G.glutSetMenu(sub)
    log.append((G.glutGetMenu(), G.glutGet(G.GLUT_MENU_NUM_ITEMS)))
    G.glutSetMenu(42)                        # no such menu: ignored
    log.append((G.glutGetMenu(), G.glutGet(G.GLUT_MENU_NUM_ITEMS)))
    G.glutSetMenu(top)
    G.glutAttachMenu(G.GLUT_RIGHT_BUTTON)
    G.glutDestroyMenu(sub)
    log.append((G.glutGetMenu(), G.glutGet(G.GLUT_MENU_NUM_ITEMS)))
    G.glutDestroyMenu(top)
    log.append((G.glutGetMenu(), G.glutGet(G.GLUT_MENU_NUM_ITEMS)))
    third = G.glutCreateMenu(lambda v: None)
    log.append((third, G.glutGetMenu()))


PROGRAM = '''
import sys
sys.path.insert(0, {root!r})
from OpenGL import GLUT
from tests.test_menus import build
GLUT.glutInit([b"ref"])
log = []
build(GLUT, log)
print(log)
'''


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="freeglut needs an X display (Xvfb)")
def test_building_menus_as_freeglut():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    r = subprocess.run([sys.executable, "-c", PROGRAM.format(root=root)], capture_output=True, text=True,
                       env={**os.environ, "PYOPENGL_PLATFORM": "glx"})
    assert r.returncode == 0, r.stderr
    ours = []
    F.glutInit()
    build(F, ours)
    assert str(ours) == r.stdout.strip()


class MenuProgram:
    def __init__(self):
        self.chosen, self.status, self.mouse = [], [], []

    def main(self):
        F.glutInit()
        F.glutInitWindowSize(32, 32)
        F.glutCreateWindow(b"menu program")
        F.glutDisplayFunc(lambda: (F.glClear(F.GL_COLOR_BUFFER_BIT), F.glutSwapBuffers()))
        F.glutMouseFunc(lambda *a: self.mouse.append(a))
        sub = F.glutCreateMenu(lambda v: self.chosen.append(("sub", v, F.glutGetMenu(), F.glutGetWindow())))
        F.glutAddMenuEntry(b"small", 11)
        F.glutAddMenuEntry(b"large", 12)
        self.top = F.glutCreateMenu(lambda v: self.chosen.append(("top", v, F.glutGetMenu(), F.glutGetWindow())))
        F.glutAddMenuEntry(b"red", 1)
        F.glutAddSubMenu(b"size", sub)
        F.glutAddMenuEntry(b"blue", 3)
        F.glutAttachMenu(F.GLUT_RIGHT_BUTTON)
        F.glutMenuStatusFunc(lambda s, x, y: self.status.append((s, x, y)))
        self.sub = sub
        F.glutMainLoop()
        return self


def test_scripted_menu_choices_call_the_right_callback():
    freeglut.configure(frames=5)
    freeglut.script("1:move:5:6; 1:menu:3; 2:menu:12; 3:menu:right:1; 4:click:right:7:8; 4:click:left:9:9")
    p = MenuProgram().main()
    assert p.chosen == [("top", 3, p.top, 1), ("sub", 12, p.sub, 1), ("top", 1, p.top, 1)]
    IN, OUT = F.GLUT_MENU_IN_USE, F.GLUT_MENU_NOT_IN_USE
    assert p.status == [(IN, 5, 6), (OUT, 5, 6)] * 3 + [(IN, 7, 8), (OUT, 7, 8)]
    # the right button opens the menu instead of reaching the mouse callback; the left does
    assert p.mouse == [(F.GLUT_LEFT_BUTTON, F.GLUT_DOWN, 9, 9), (F.GLUT_LEFT_BUTTON, F.GLUT_UP, 9, 9)]


@pytest.mark.parametrize("script, message", [("1:menu:7", "no entry with that value"),
                                             ("1:menu:left:1", "no menu attached to button 0")])
def test_a_menu_choice_that_cannot_be_made_is_named(script, message):
    freeglut.configure(frames=3)
    freeglut.script(script)
    with pytest.raises(fixedgl.Error, match=message):
        MenuProgram().main()


WINDOW_MENU = r'''
import json
import numpy as np
import fixedgl as F
from fixedgl import current, popup
chosen, status, shots = [], [], []
F.glutInit()
F.glutInitDisplayMode(F.GLUT_DOUBLE | F.GLUT_RGB)
F.glutInitWindowSize(200, 160)
F.glutInitWindowPosition(0, 0)
F.glutCreateWindow(b"popup")
F.glutDisplayFunc(lambda: (F.glClearColor(0, 0, 1, 1), F.glClear(F.GL_COLOR_BUFFER_BIT), F.glutSwapBuffers()))
sub = F.glutCreateMenu(lambda v: chosen.append(("sub", v)))
F.glutAddMenuEntry(b"small", 11)
F.glutAddMenuEntry(b"large", 12)
F.glutCreateMenu(lambda v: chosen.append(("top", v)))
F.glutAddMenuEntry(b"red", 1)
F.glutAddSubMenu(b"size", sub)
F.glutAddMenuEntry(b"blue", 3)
F.glutAttachMenu(F.GLUT_RIGHT_BUTTON)
F.glutMenuStatusFunc(lambda s, x, y: status.append(s))
eh = popup.entry_height()
w, _ = popup.box_size(["red", "size", "blue"])
def shot(v):
    ctx = current.context()
    ctx.blit()
    img = ctx.screen_image()
    shots.append([int(img[20 + 2 + eh // 2, 20 + w // 2, 2]), int(img[150, 190, 2])])
F.glutTimerFunc(0, lambda v: None, 0)
x3, y3 = 25, 20 + 2 + 2 * eh + eh // 2          # over "blue"
xs, ys = 25, 20 + 2 + eh + eh // 2              # over "size": opens the submenu
script = (f"1:mouse:right:down:20:20; 1:move:{x3}:{y3}; 1:mouse:right:up:{x3}:{y3}; "
          f"2:mouse:right:down:20:20; 2:move:{xs}:{ys}; 2:move:{20 + w + 10}:{20 + eh + 2 + eh // 2}; "
          f"2:mouse:right:up:{20 + w + 10}:{20 + eh + 2 + eh // 2}; "
          f"3:click:right:20:20; 3:click:right:{x3}:{y3}; 3:close")
from fixedgl import freeglut
freeglut.script(script)
F.glutIdleFunc(None)
F.glutMainLoop()
'''


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (Xvfb)")
def test_window_popup_chooses_entries_and_submenu_entries(tmp_path):
    program = WINDOW_MENU.replace("F.glutMainLoop()\n", "F.glutMainLoop()\n") + (
        "\n")
    path = tmp_path / "popup.py"
    path.write_text(program.replace("F.glutMainLoop()", "try:\n    F.glutMainLoop()\nexcept SystemExit:\n    pass\n"
                                    "print(json.dumps([chosen, status]))"))
    env = {**os.environ, "FIXEDGL_HEADLESS": "0", "FIXEDGL_FRAMES": "5", "FIXEDGL_CLOCK": "virtual"}
    r = subprocess.run([sys.executable, str(path)], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    chosen, status = __import__("json").loads(r.stdout.strip().splitlines()[-1])
    assert chosen == [["top", 3], ["sub", 11], ["top", 3]]
    assert status == [1, 0] * 3
