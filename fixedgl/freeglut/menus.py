"""GLUT menus (fg_menu.c): menus, entries, submenus, attaching to buttons, choosing.

Menus are numbered from 1 in creation order; the current menu is what glutAddMenuEntry
and friends change. A button with a menu attached opens the menu instead of reaching
the mouse callback, as in freeglut. Headless, a menu entry is chosen by scripted input
`menu:[BUTTON:]VALUE` (the first entry with that value, depth first through submenus,
of the menu attached to BUTTON, by default the first attached of right, left, middle).
Choosing calls the status callbacks (GLUT_MENU_IN_USE, then GLUT_MENU_NOT_IN_USE), then
the menu's callback with the entry's value, with that menu and the window current.
In a glfw window the button opens a popup (fixedgl/popup.py draws it over the frame,
never into it): moving highlights an entry and opens a submenu, releasing over an
entry chooses it; a click without moving leaves the menu open until the next click.
"""
from __future__ import annotations

from ..errors import Error
from ..events import K


class Entry:
    def __init__(self, label, value=None, submenu=None):
        self.label, self.value, self.submenu = label, value, submenu


class Menu:
    def __init__(self, mid, callback):
        self.id = mid
        self.callback = callback
        self.entries: list[Entry] = []
        self.data = None
        self.destroy_callback = None


class _Level:
    """One open menu box of a popup, at (x, y) from the window's top left."""

    def __init__(self, menu, x, y):
        self.menu, self.x, self.y, self.highlight = menu, x, y, None

    def size(self):
        from .. import popup
        return popup.box_size([e.label for e in self.menu.entries])

    def index(self, x, y):
        from .. import popup
        w, h = self.size()
        if not (self.x <= x < self.x + w and self.y + popup.BORDER <= y < self.y + h - popup.BORDER):
            return None
        i = (y - self.y - popup.BORDER) // popup.entry_height()
        return i if i < len(self.menu.entries) else None


def _label(label):
    return label.decode() if isinstance(label, bytes) else str(label)


class Menus:
    """The menus of a GLUT run and the current one, with freeglut's calls."""

    def __init__(self):
        self.menus: dict[int, Menu] = {}
        self.current: Menu | None = None
        self.next_id = 1
        self.status = None          # glutMenuStatusFunc(status, x, y)
        self.state = None           # glutMenuStateFunc(status)
        self.popup = None           # [Level] of the open popup, in a window
        self.popup_window = None
        self._press = None          # where the popup was opened

    # -- building -----------------------------------------------------------------

    def create(self, callback) -> int:
        if not callable(callback):
            raise Error("glutCreateMenu needs a callback taking the chosen entry's value")
        menu = Menu(self.next_id, callback)
        self.next_id += 1
        self.menus[menu.id] = menu
        self.current = menu
        return menu.id

    def destroy(self, mid, windows) -> None:
        menu = self.menus.pop(int(mid), None)
        if menu is None:
            return
        for win in windows.values():
            for button in [b for b, m in win.menus.items() if m is menu]:
                del win.menus[button]
        for m in self.menus.values():          # entries that opened it stay, as entries of value -1
            for e in m.entries:
                if e.submenu is menu:
                    e.submenu = None
        if menu.destroy_callback is not None:
            saved, self.current = self.current, menu
            menu.destroy_callback()
            self.current = saved
        if self.current is menu:
            self.current = None

    def set(self, mid) -> None:
        menu = self.menus.get(int(mid))
        if menu is not None:                   # freeglut ignores an unknown menu
            self.current = menu

    def get(self) -> int:
        return self.current.id if self.current is not None else 0

    def add_entry(self, label, value) -> None:
        if self.current is not None:
            self.current.entries.append(Entry(_label(label), int(value)))

    def add_submenu(self, label, mid) -> None:
        sub = self.menus.get(int(mid))
        if self.current is not None and sub is not None:
            self.current.entries.append(Entry(_label(label), -1, sub))

    def _item(self, item):
        if self.current is None or not 1 <= int(item) <= len(self.current.entries):
            return None
        return self.current.entries[int(item) - 1]

    def change_to_entry(self, item, label, value) -> None:
        e = self._item(item)
        if e is not None:
            e.label, e.value, e.submenu = _label(label), int(value), None

    def change_to_submenu(self, item, label, mid) -> None:
        e, sub = self._item(item), self.menus.get(int(mid))
        if e is not None and sub is not None:
            e.label, e.value, e.submenu = _label(label), -1, sub

    def remove_item(self, item) -> None:
        if self._item(item) is not None:
            del self.current.entries[int(item) - 1]

    def attach(self, win, button) -> None:
        if self.current is not None:
            win.menus[int(button)] = self.current

    def detach(self, win, button) -> None:
        win.menus.pop(int(button), None)

    def num_items(self) -> int:
        return len(self.current.entries) if self.current is not None else 0

    # -- choosing -----------------------------------------------------------------

    def _notify(self, status, x, y):
        if self.state is not None:
            self.state(status)
        if self.status is not None:
            self.status(status, x, y)

    def pressed(self, win, button, state, x, y, windowed, set_current=None) -> None:
        """A press or release of a button with a menu. Headless the menu opens and closes
        with nothing chosen (a script chooses with menu:VALUE); a window shows a popup."""
        menu = win.menus[button]
        if windowed:
            return self._popup_button(win, menu, state, x, y, set_current)
        saved, self.current = self.current, menu
        try:
            self._notify(K.MENU_IN_USE if state == K.DOWN else K.MENU_NOT_IN_USE, x, y)
        finally:
            self.current = saved

    # -- the popup of a window ----------------------------------------------------

    def _popup_button(self, win, menu, state, x, y, set_current):
        if self.popup is None:
            if state == K.DOWN:
                self.popup, self.popup_window, self._press = [_Level(menu, x, y)], win, (x, y)
                saved, self.current = self.current, menu
                self._notify(K.MENU_IN_USE, x, y)
                self.current = saved
                self._show()
            return
        if state == K.DOWN:
            return
        hit = self._hit(x, y)
        if hit is None and (x, y) == self._press:
            self._press = None                  # a click: the menu stays open
            return
        self._close(x, y)
        if hit is not None and hit[0].entries[hit[1]].submenu is None:
            owner, entry = hit[0], hit[0].entries[hit[1]]
            saved = self.current
            set_current(win)
            self.current = owner
            try:
                owner.callback(entry.value)
            finally:
                self.current = saved if saved is None or saved.id in self.menus else None

    def popup_motion(self, x, y) -> None:
        """The pointer moves over an open popup: highlight, open or close submenus."""
        for depth in range(len(self.popup) - 1, -1, -1):
            level = self.popup[depth]
            i = level.index(x, y)
            if i is None:
                continue
            del self.popup[depth + 1:]
            level.highlight = i
            sub = level.menu.entries[i].submenu
            if sub is not None:
                from .. import popup
                self.popup.append(_Level(sub, level.x + level.size()[0], level.y + i * popup.entry_height()))
            self._show()
            return
        self.popup[-1].highlight = None
        self._show()

    def _hit(self, x, y):
        for level in reversed(self.popup):
            i = level.index(x, y)
            if i is not None and i < len(level.menu.entries):
                return level.menu, i
        return None

    def _close(self, x, y):
        win = self.popup_window
        self.popup = self.popup_window = None
        saved, self.current = self.current, win.menus and next(iter(win.menus.values()))
        self._notify(K.MENU_NOT_IN_USE, x, y)
        self.current = saved
        win.ctx.overlay = []
        win.ctx.show()

    def _show(self):
        from .. import popup
        ctx = self.popup_window.ctx
        ctx.overlay = [(lv.x, lv.y, popup.render([e.label for e in lv.menu.entries],
                                                [e.submenu is not None for e in lv.menu.entries],
                                                lv.highlight)) for lv in self.popup]
        ctx.show()

    def describe(self, menu, depth=0) -> str:
        parts = []
        for e in menu.entries:
            if e.submenu is not None:
                parts.append(f"{e.label!r} > [{self.describe(e.submenu, depth + 1)}]" if depth < 8 else "...")
            else:
                parts.append(f"{e.label!r} = {e.value}")
        return ", ".join(parts)

    def choose(self, win, button, value, set_current) -> None:
        """Scripted menu:[BUTTON:]VALUE on `win`."""
        buttons = [button] if button is not None else [K.RIGHT_BUTTON, K.LEFT_BUTTON, K.MIDDLE_BUTTON]
        menu = next((win.menus[b] for b in buttons if b in win.menus), None)
        if menu is None:
            raise Error(f"scripted menu choice {value}: window {win.id} has no menu attached"
                        + ("" if button is None else f" to button {button}") + " (glutAttachMenu)")
        owner = self._find(menu, value, set())
        if owner is None:
            raise Error(f"scripted menu choice {value}: menu {menu.id} has no entry with that value "
                        f"(entries: {self.describe(menu)})")
        x, y = win.pointer
        saved = self.current
        self.current = menu
        self._notify(K.MENU_IN_USE, x, y)
        set_current(win)
        self.current = owner
        self._notify(K.MENU_NOT_IN_USE, x, y)
        try:
            owner.callback(value)
        finally:
            self.current = saved if saved is None or saved.id in self.menus else None

    def _find(self, menu, value, seen):
        if menu.id in seen:
            return None
        seen.add(menu.id)
        for e in menu.entries:
            if e.submenu is None and e.value == value:
                return menu
        for e in menu.entries:
            if e.submenu is not None:
                found = self._find(e.submenu, value, seen)
                if found is not None:
                    return found
        return None
