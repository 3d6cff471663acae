"""GLUT entry points with freeglut's names, over the loop in fixedgl.freeglut."""
from .enums import GLUT as _ENUMS

globals().update(_ENUMS)



# ---- the loop: windows, callbacks, timers (fixedgl/freeglut/ holds the rules)

from . import freeglut as _fg  # noqa: E402
from .freeglut import state as _state  # noqa: E402

_loop = _fg.loop


def _window(window=None):
    return _loop.windows.window(window)


def glutInit(*args):
    """glutInit(sys.argv) or glutInit(): returns argv (bytes) without freeglut's options."""
    return _loop.state.init(args)


def glutInitDisplayMode(mode):
    _loop.state.display_mode = int(mode)


def glutInitWindowSize(width, height):
    _loop.state.init_size = (int(width), int(height))


def glutInitWindowPosition(x, y):
    _loop.state.init_pos = (int(x), int(y))


def glutCreateWindow(title):
    return _loop.create_window(title)


def glutDestroyWindow(window):
    _loop.destroy_window(_window(int(window)))


def glutGetWindow():
    current = _loop.windows.current
    return current.id if current is not None else 0


def glutSetWindow(window):
    win = _loop.windows.get(int(window))
    if win is None or win.closing:
        _fg.notice(f"glutSetWindow(): window ID {window} not found")
    else:
        _loop.windows.set_current(win)


def glutSetWindowTitle(title):
    _window().set_title(title)


glutSetIconTitle = glutSetWindowTitle


def glutFullScreen():
    _window().full_screen(True)


def glutLeaveFullScreen():
    _window().full_screen(False)


def glutFullScreenToggle():
    _window().full_screen(None)


def glutReshapeWindow(width, height):
    _window().reshape(width, height)


def glutPositionWindow(x, y):
    _window().move(x, y)


def _callback(name, slot):
    def f(func):
        _loop.callbacks.set(slot, func)
    f.__name__ = f.__qualname__ = name
    return f


for _name, _slot in [
    ("glutDisplayFunc", "display"), ("glutReshapeFunc", "reshape"),
    ("glutKeyboardFunc", "keyboard"), ("glutKeyboardUpFunc", "keyboard_up"),
    ("glutSpecialFunc", "special"), ("glutSpecialUpFunc", "special_up"),
    ("glutMouseFunc", "mouse"), ("glutMotionFunc", "motion"),
    ("glutPassiveMotionFunc", "passive"), ("glutMouseWheelFunc", "wheel"),
    ("glutVisibilityFunc", "visibility"), ("glutEntryFunc", "entry"),
    ("glutCloseFunc", "close"), ("glutWMCloseFunc", "close"),
]:
    globals()[_name] = _callback(_name, _slot)


def glutTimerFunc(msecs, func, value):
    _loop.add_timer(msecs, func, value)


def glutIdleFunc(func):
    _loop.idle = func


def glutPostRedisplay():
    _window().redisplay = True


def glutPostWindowRedisplay(window):
    _window(int(window)).redisplay = True


def glutSwapBuffers():
    _window().swap_buffers()


def glutMainLoop():
    _loop.main_loop()


def glutMainLoopEvent():
    _loop.main_loop_event()


def glutLeaveMainLoop():
    _loop.leave()


def glutGet(what):
    return _state.get(_loop.state, _loop.windows.current, what)


def glutDeviceGet(what):
    return _state.device_get(_loop.state, _loop.windows.current, what)


def glutGetModifiers():
    return _state.get_modifiers(_loop.callbacks.modifiers)


def glutSetOption(what, value):
    _state.set_option(_loop.state, what, value)


def glutIgnoreKeyRepeat(ignore):
    _window().ignore_repeat = bool(ignore)


def glutSetKeyRepeat(mode):
    _loop.state.key_repeat = int(mode)


def glutSetCursor(cursor):
    _window().set_cursor(cursor)


def glutWarpPointer(x, y):
    _window().warp_pointer(x, y)

# ---- shapes: freeglut's solids, built as freeglut builds them and cached in GPU buffers

from . import GL as _gl  # noqa: E402
from . import shapes as _shapes  # noqa: E402


def _param(p):
    # numbers, or a sequence of them (glutSolidSierpinskiSponge's offset)
    return float(p) if not hasattr(p, "__len__") else tuple(float(x) for x in p)


def _shape(name, build):
    def f(*params):
        key = (name,) + tuple(_param(p) for p in params)
        _gl._check(_gl._s.draw_mesh(key, lambda: build(*params)), f)
    f.__name__ = f.__qualname__ = name
    return f


_first_teapot = {}


def _teapot(name, build):
    # freeglut computes teapot normals once, at the size of the first teapot drawn.
    def f(size):
        first = _first_teapot.setdefault(name, float(size))
        key = (name, float(size), first)
        _gl._check(_gl._s.draw_mesh(key, lambda: build(size, normals_size=first)), f)
    f.__name__ = f.__qualname__ = name
    return f


for _name, _build in [
    ("glutSolidCube", _shapes.solid_cube), ("glutWireCube", _shapes.wire_cube),
    ("glutSolidSphere", _shapes.solid_sphere), ("glutWireSphere", _shapes.wire_sphere),
    ("glutSolidCone", _shapes.solid_cone), ("glutWireCone", _shapes.wire_cone),
    ("glutSolidTorus", _shapes.solid_torus), ("glutWireTorus", _shapes.wire_torus),
    ("glutSolidCylinder", _shapes.solid_cylinder), ("glutWireCylinder", _shapes.wire_cylinder),
    ("glutSolidOctahedron", _shapes.solid_octahedron), ("glutWireOctahedron", _shapes.wire_octahedron),
    ("glutSolidTetrahedron", _shapes.solid_tetrahedron), ("glutWireTetrahedron", _shapes.wire_tetrahedron),
    ("glutSolidIcosahedron", _shapes.solid_icosahedron), ("glutWireIcosahedron", _shapes.wire_icosahedron),
    ("glutSolidDodecahedron", _shapes.solid_dodecahedron), ("glutWireDodecahedron", _shapes.wire_dodecahedron),
    ("glutSolidRhombicDodecahedron", _shapes.solid_rhombic_dodecahedron),
    ("glutWireRhombicDodecahedron", _shapes.wire_rhombic_dodecahedron),
    ("glutSolidSierpinskiSponge", _shapes.solid_sierpinski_sponge),
    ("glutWireSierpinskiSponge", _shapes.wire_sierpinski_sponge),
]:
    globals()[_name] = _shape(_name, _build)
glutSolidTeapot = _teapot("glutSolidTeapot", _shapes.solid_teapot)
glutWireTeapot = _teapot("glutWireTeapot", _shapes.wire_teapot)


__all__ = [n for n in globals() if n.startswith(("glut", "GLUT_"))]
