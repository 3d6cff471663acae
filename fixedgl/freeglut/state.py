"""glutGet, glutDeviceGet, glutGetModifiers and glutSetOption (fg_state.c): what each
enum reads or sets."""
from __future__ import annotations

from .. import window as glfw_window
from ..events import K
from .init import display_available, notice

VIRTUAL_SCREEN = (1920, 1080)   # what a headless glutGet(GLUT_SCREEN_*) reports (at 96 dpi)

_warned = set()            # glutGet enums already warned about


def screen(headless: bool) -> tuple[tuple[int, int], tuple[int, int]]:
    """((width, height) in pixels, (width, height) in mm) of the screen."""
    if not headless and display_available():
        glfw_window.start()
        return glfw_window.screen()
    w, h = VIRTUAL_SCREEN
    return (w, h), (round(w * 25.4 / 96), round(h * 25.4 / 96))


# glutGet: what each enum reads, of the GlutState st and of the current window w.
_GET = {
    K.ELAPSED_TIME: lambda st: int(st.clock.now()),
    K.INIT_STATE: lambda st: int(st.initialized),
    K.INIT_WINDOW_X: lambda st: st.init_pos[0] if st.init_pos_used else -1,
    K.INIT_WINDOW_Y: lambda st: st.init_pos[1] if st.init_pos_used else -1,
    K.INIT_WINDOW_WIDTH: lambda st: st.init_size[0] if st.init_size_used else -1,
    K.INIT_WINDOW_HEIGHT: lambda st: st.init_size[1] if st.init_size_used else -1,
    K.INIT_DISPLAY_MODE: lambda st: st.display_mode,
    K.DISPLAY_MODE_POSSIBLE: lambda st: int(not st.display_mode & (K.INDEX | K.STEREO | K.LUMINANCE)),
    K.SCREEN_WIDTH: lambda st: screen(st.headless)[0][0],
    K.SCREEN_HEIGHT: lambda st: screen(st.headless)[0][1],
    K.SCREEN_WIDTH_MM: lambda st: screen(st.headless)[1][0],
    K.SCREEN_HEIGHT_MM: lambda st: screen(st.headless)[1][1],
    K.ACTION_ON_WINDOW_CLOSE: lambda st: st.action_on_close,
    K.VERSION: lambda st: 30400,          # freeglut 3.4.0
    K.RENDERING_CONTEXT: lambda st: K.CREATE_NEW_CONTEXT,
    K.DIRECT_RENDERING: lambda st: K.TRY_DIRECT_CONTEXT,
    K.MENU_NUM_ITEMS: lambda st: st.menus.num_items(),
    K.SKIP_STALE_MOTION_EVENTS: lambda st: 0, K.GEOMETRY_VISUALIZE_NORMALS: lambda st: 0,
    K.INIT_MAJOR_VERSION: lambda st: 1, K.INIT_MINOR_VERSION: lambda st: 0,
    K.INIT_FLAGS: lambda st: 0, K.INIT_PROFILE: lambda st: 0,
    K.AUX: lambda st: st.aux_buffers, K.MULTISAMPLE: lambda st: st.samples,
    K.STROKE_FONT_DRAW_JOIN_DOTS: lambda st: st.stroke_join_dots,
    K.ALLOW_NEGATIVE_WINDOW_POSITION: lambda st: st.allow_negative_position,
}
_GET_WINDOW = {
    K.WINDOW_X: lambda w: w.position()[0], K.WINDOW_Y: lambda w: w.position()[1],
    K.WINDOW_WIDTH: lambda w: w.ctx.width, K.WINDOW_HEIGHT: lambda w: w.ctx.height,
    K.WINDOW_BUFFER_SIZE: lambda w: 32 if w.ctx.alpha else 24, K.WINDOW_DEPTH_SIZE: lambda w: 24,
    K.WINDOW_STENCIL_SIZE: lambda w: 8 if w.ctx.stencil else 0,
    K.WINDOW_RED_SIZE: lambda w: 8, K.WINDOW_GREEN_SIZE: lambda w: 8,
    K.WINDOW_BLUE_SIZE: lambda w: 8, K.WINDOW_ALPHA_SIZE: lambda w: 8 if w.ctx.alpha else 0,
    K.WINDOW_DOUBLEBUFFER: lambda w: int(w.ctx.double), K.WINDOW_RGBA: lambda w: 1,
    K.WINDOW_CURSOR: lambda w: w.cursor, K.FULL_SCREEN: lambda w: int(w.fullscreen),
    K.WINDOW_NUM_SAMPLES: lambda w: w.ctx.samples,
    K.WINDOW_BORDER_WIDTH: lambda w: w.border()[0],
    K.WINDOW_BORDER_HEIGHT: lambda w: w.border()[1],
}
_GET_ZERO = {K.WINDOW_ACCUM_RED_SIZE, K.WINDOW_ACCUM_GREEN_SIZE, K.WINDOW_ACCUM_BLUE_SIZE,
             K.WINDOW_ACCUM_ALPHA_SIZE, K.WINDOW_PARENT, K.WINDOW_NUM_CHILDREN,
             K.WINDOW_COLORMAP_SIZE, K.WINDOW_STEREO,
             K.WINDOW_FORMAT_ID, K.WINDOW_SRGB}


def get(state, win, what: int) -> int:
    """glutGet, of `state` (a GlutState) and the current window `win` (or None)."""
    state.ensure()
    f = _GET.get(what)
    if f is not None:
        return f(state)
    f = _GET_WINDOW.get(what)
    if f is not None or what in _GET_ZERO:
        return f(win) if win is not None and f is not None else 0
    if what not in _warned:
        _warned.add(what)
        notice(f"glutGet(): missing enum handle {what}")
    return -1


_NO_DEVICE = (K.HAS_SPACEBALL, K.HAS_DIAL_AND_BUTTON_BOX, K.HAS_TABLET, K.NUM_SPACEBALL_BUTTONS,
              K.NUM_BUTTON_BOX_BUTTONS, K.NUM_DIALS, K.NUM_TABLET_BUTTONS, K.HAS_JOYSTICK, K.OWNS_JOYSTICK,
              K.JOYSTICK_BUTTONS, K.JOYSTICK_AXES, K.JOYSTICK_POLL_RATE)


def device_get(state, win, what: int) -> int:
    """glutDeviceGet: a keyboard and a three-button mouse, no other device; another
    enum warns and answers -1, as freeglut's."""
    values = {K.HAS_KEYBOARD: 1, K.HAS_MOUSE: 1, K.NUM_MOUSE_BUTTONS: 3,
              K.DEVICE_KEY_REPEAT: state.key_repeat,
              K.DEVICE_IGNORE_KEY_REPEAT: int(bool(win and win.ignore_repeat))}
    if what in values:
        return values[what]
    if what in _NO_DEVICE:
        return 0
    notice(f"glutDeviceGet(): missing enum handle {what}")
    return -1


def get_modifiers(modifiers: int | None) -> int:
    """glutGetModifiers, of Callbacks.modifiers: 0 outside input callbacks (freeglut also warns)."""
    return modifiers or 0


def set_option(state, what: int, value: int) -> None:
    """glutSetOption on `state` (a GlutState)."""
    value = int(value)
    if what == K.ACTION_ON_WINDOW_CLOSE:
        state.action_on_close = value
    elif what == K.INIT_WINDOW_X:
        state.init_pos = (value, state.init_pos[1])
    elif what == K.INIT_WINDOW_Y:
        state.init_pos = (state.init_pos[0], value)
    elif what == K.INIT_WINDOW_WIDTH:
        state.set_init_size(value, state.init_size[1])
    elif what == K.INIT_WINDOW_HEIGHT:
        state.set_init_size(state.init_size[0], value)
    elif what == K.INIT_DISPLAY_MODE:
        state.display_mode = value
    elif what == K.MULTISAMPLE:
        state.samples = value
    elif what == K.AUX:
        state.aux_buffers = value
    elif what == K.STROKE_FONT_DRAW_JOIN_DOTS:
        state.stroke_join_dots = value
    elif what == K.ALLOW_NEGATIVE_WINDOW_POSITION:
        state.allow_negative_position = value
    # other options (context version, multisampling, ...) do not apply here
