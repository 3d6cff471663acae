"""Display lists: glNewList records, glCallList replays.

While a list is compiled, GL.py, GLU.py and GLUT.py are bound (current.bind) to a
Compiler, which looks like a State:
- its recorder is a batch Recorder of its own, so a glVertex3f in a list is still one
  list extend; glBegin/glEnd are kept as events at the vertex count they came at;
- a call of a State method (or of a method of one of its parts, `light`, `textures`) is recorded
  as a command, named and with its arguments copied, and run on the real State when
  the list executes, where its errors are raised as GL raises them then; methods GL
  executes at once even in a list (GL 2.1 section 5.4: glGet*, glIsEnabled, glGen*,
  glDelete*, glReadPixels, pixel store, client state, glFlush/glFinish...) run on the
  real State: see `immediate`. A method added to State later is recorded without
  more work; one that must run at once takes a name `immediate` accepts.
- GL_COMPILE_AND_EXECUTE also runs each command, and each piece of geometry when the
  next command comes.

The geometry between two commands is a Chunk. At glEndList a chunk whose glBegin and
glEnd pair up inside it is packed once (batch.Recorder.take) and, at its first replay,
put in GPU buffers (renderer.Geometry): it then costs one draw per primitive class.
Attributes a chunk does not set itself (the colour, normal or texcoord current when
the list runs) are filled in from the current ones, the buffers rewritten only when
they change. A chunk replayed between the caller's glBegin and glEnd, or whose
glBegin/glEnd do not pair up, feeds its vertices to the caller's recorder, so
primitives spanning glCallList boundaries work as in GL.
"""
import copy
import math

import numpy as np

from . import current as _current
from .batch import TEX, Recorder, add_run, entries
from .enums import GL
from .state import _GETTERS, E_ENUM, E_OP, E_VALUE, State

COMPILE, COMPILE_AND_EXECUTE = GL["GL_COMPILE"], GL["GL_COMPILE_AND_EXECUTE"]
MAX_NESTING = 64                    # GL_MAX_LIST_NESTING, as Mesa's MAX_LIST_NESTING
_NAN = float("nan")
_UNSET = (_NAN,) * 11               # attributes a list did not set: the caller's current ones

# State methods GL executes at once even while compiling (and names of such calls).
_IMMEDIATE = {"fail", "flush", "finish", "clear_errors", "changing", "inside_begin_end", "gen", "delete"}
_IMMEDIATE_PREFIXES = ("get", "is_", "gen_", "delete_", "read_", "pixel_store", "client_", "render_mode",
                       "feedback", "select_buffer", "enable_client", "disable_client", "vertex_pointer",
                       "normal_pointer", "color_pointer", "tex_coord_pointer", "interleaved", "buffer_",
                       "bind_buffer", "map_buffer", "unmap_buffer", "_")

# Special commands: (kind, name, args)
_CALL, _CALLS, _BASE, _FAIL = "call", "calls", "base", "fail"


def immediate(name):
    """Whether a State method runs at once while a list is compiled (not recorded)."""
    return name in _IMMEDIATE or name.startswith(_IMMEDIATE_PREFIXES)


def _frozen(args):
    """Arguments kept in a list: mutable data copied (the caller may change it later)."""
    out = []
    for a in args:
        if isinstance(a, np.ndarray):
            a = a.copy()
        elif isinstance(a, (list, dict, bytearray)):
            a = copy.deepcopy(a)
        out.append(a)
    return tuple(out)


def _isnan(v):
    try:
        return math.isnan(v)
    except TypeError:
        return False


class Lists:
    """One context's display lists (kept on its State as `_display_lists`)."""

    def __init__(self):
        self.table = {}             # name -> DisplayList (None: generated, still empty)
        self.base = 0
        self.compiler = None


def registry(state) -> Lists:
    state = getattr(state, "real", state)
    reg = state.__dict__.get("_display_lists")
    if reg is None:
        reg = state.__dict__["_display_lists"] = Lists()
    return reg


# ---- compiling ----------------------------------------------------------------------------

class _Part:
    """A part of the State (`light`, `textures`, `frag`) while compiling: its method calls are recorded."""

    def __init__(self, compiler, path):
        self._compiler = compiler
        self._path = path

    def __getattr__(self, name):
        target = getattr(self._compiler.real, self._path)
        value = getattr(target, name)
        if not callable(value) or immediate(name):
            return value
        return self._compiler._recording(self._path, name)


class Compiler:
    """Looks like a State to GL.py while a list is compiled (see the module's docstring)."""

    def __init__(self, real, name, mode):
        self.real = real
        self.name = name
        self.mode = mode
        self.execute = mode == COMPILE_AND_EXECUTE
        self.rec = Recorder(_UNSET)
        self.rec.compacts = False       # Chunk copies its entries as tuples
        self.rec.exec_copies = False    # vbo_save's rules, not vbo_exec's
        self.unchecked = real.unchecked
        self.items = []
        self.events = []            # (vertex, 3, "begin" or "end", mode) of the current chunk
        self._parts = {}
        self.has_vertex = False     # the open primitive has a vertex before this chunk
        self.wrapped = False        # see _wrap

    # -- errors: a compile error is recorded (and raised now too with COMPILE_AND_EXECUTE),
    # as Mesa's _mesa_compile_error
    @property
    def error(self):
        return self.real.error

    @error.setter
    def error(self, value):
        self.real.error = value

    def fail(self, code):
        self._cut()
        self.items.append((_FAIL, None, (code,)))
        if self.execute:
            self.real.fail(code)
        return code

    def inside_begin_end(self):
        if self.rec.mode is not None:
            self.fail(E_OP)
            return True
        return False

    def changing(self, raster=False):
        return not self.inside_begin_end()

    # -- current attributes: the list's where it set them, else the caller's
    @property
    def color(self):
        c = self.rec.C[-1]
        return self.real.color if _isnan(c[1]) else tuple(float(v) for v in c[1:])

    @property
    def normal(self):
        n = self.rec.N[-1]
        return self.real.normal if _isnan(n[1]) else tuple(float(v) for v in n[1:])

    @property
    def tex(self):
        t = self.rec.T[-4:]
        return self.real.tex if _isnan(t[0]) else tuple(float(v) for v in t)

    # the attribute setters append to this compiler's recorder, as a State's to its own
    set_color, set_normal, set_texcoord = State.set_color, State.set_normal, State.set_texcoord
    begin_error = State.begin_error

    # -- glBegin / glEnd: events of the chunk; errors found here are compile errors
    def begin(self, mode):
        e = self.begin_error(mode)
        if e:
            return self.fail(e)
        self.rec.mode = mode
        self.has_vertex = False
        self.events.append((self.rec.count(), 3, "begin", mode))

    def end(self):
        if self.rec.mode is None:   # no primitive open: Mesa's save_End, a command (run now when executing)
            return self._recording(None, "end")()
        self.rec.mode = None
        self.events.append((self.rec.count(), 3, "end", None))
        if self.execute and self.events[0][2] == "end":     # begun in a chunk already run: end it
            self._cut()                                     # there too, as Mesa's exec is outside

    # -- everything else
    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        value = getattr(self.real, name)
        if name in self._parts:
            return self._parts[name]
        if not callable(value):
            if type(value).__module__.startswith("fixedgl.") and name in _PARTS:
                part = self._parts[name] = _Part(self, name)
                return part
            return value
        if immediate(name) or not hasattr(State, name):
            return self._immediately(value)
        return self._recording(None, name)

    def _immediately(self, fn):
        """fn runs now, on the real State; with GL_COMPILE_AND_EXECUTE the geometry compiled
        before it is not run yet (as Mesa's vbo_save, which runs it at the next command
        compiled or at glEndList: a glGet meanwhile sees the current values before it)."""
        return fn

    def _wrap(self, name):
        """GL_COMPILE_AND_EXECUTE, observed on Mesa: a glMaterial or glFogCoord after a vertex
        of an open primitive is a new vertex attribute; its vbo_save runs the primitive so far
        and, at the next command compiled or glEndList, the rest, whose glEnd then sets
        GL_INVALID_OPERATION."""
        if not self.execute:
            return
        rec = self.rec
        if rec.mode is None:
            if self.wrapped:
                self.wrapped = False
                self.real.fail(E_OP)
        elif name in _NEW_ATTRIBUTES and not self.wrapped:
            self.wrapped = self._primitive_has_vertex()

    def _primitive_has_vertex(self):
        start = self.events[-1][0] if self.events and self.events[-1][2] == "begin" else 0
        return self.has_vertex or self.rec.count() > start

    def _recording(self, path, name):
        def record(*args):
            self._wrap(name)
            target = self.real if path is None else getattr(self.real, path)
            keep = getattr(target, "list_args", None)   # a part's compile-time reading of its
            if keep is not None:                        # arguments (textures: pixel data)
                args = keep(name, args)
            args = _frozen(args)
            self._cut()
            self.items.append((path, name, args))
            if self.execute:
                return getattr(target, name)(*args)
            return None
        return record

    def command(self, kind, args, run=None):
        """Record a list command of lists.py's own (glCallList, glCallLists, glListBase)."""
        self._wrap(kind)
        self._cut()
        self.items.append((kind, None, args))
        if self.execute and run is not None:
            run()

    def _cut(self, last=False):
        """Close the geometry recorded since the last command into a Chunk; what follows
        starts with no attributes of its own (a command may change the current ones).
        last: at glEndList."""
        rec = self.rec
        if rec.V or self.events or len(rec.C) > 1 or len(rec.N) > 1 or len(rec.T) > TEX or len(rec.attrs) > 1:
            if rec.mode is not None:
                self.has_vertex = self._primitive_has_vertex()
            chunk = Chunk(rec, self.events)
            if last and rec.mode is not None:
                _dangling(chunk)
            self.items.append(chunk)
            if self.execute:
                chunk.replay(self.real, executing=True)
        self.events = []
        mode = rec.mode
        rec.discard()
        rec.mode = mode
        rec.C[:] = [(0,) + _UNSET[0:4]]
        rec.N[:] = [(0,) + _UNSET[4:7]]
        rec.T[:] = [0, *_UNSET[7:11]]
        rec.attrs[:] = [_UNSET]


_PARTS = {"light", "textures", "frag"}
_NEW_ATTRIBUTES = {"set_material", "set_fog_coord"}     # vertex attributes Mesa's vbo_save adds


class Chunk:
    """Geometry recorded between two commands of a list."""

    def __init__(self, rec, events):
        self.V = bytes(rec.V)
        self.C, self.N, self.T = list(rec.C), list(rec.N), entries(rec.T, TEX)
        self.attrs, self.marks = list(rec.attrs), list(rec.marks)
        self.events = list(events)
        kinds = [e[2] for e in self.events]
        self.balanced = kinds == ["begin", "end"] * (len(kinds) // 2)
        self.final = (_last_set(self.C), _last_set(self.N), _last_set(self.T))
        self.packed = None
        self.geo = None             # (renderer, Geometry, filled values, uniform colour)
        if self.balanced:
            self._pack()

    def _pack(self):
        runs = []
        for (b, _, _, mode), (e, _, _, _) in zip(self.events[0::2], self.events[1::2]):
            add_run(runs, mode, b, e - b)
        if not runs:
            return
        r = Recorder(_UNSET)
        n = len(self.V) >> 4
        r.V, r.C, r.N, r.T = bytearray(self.V), list(self.C), list(self.N), [c for e in self.T for c in e]
        r.attrs, r.marks = list(self.attrs), list(self.marks)
        r.runs, r.n = runs, n
        pos, attrs, runs = r.take()
        inherit = (np.isnan(attrs[:, 0]), np.isnan(attrs[:, 4]), np.isnan(attrs[:, 7]))
        self.packed = (pos, attrs, runs, inherit)

    def replay(self, state, executing=False):
        """executing: GL_COMPILE_AND_EXECUTE running the chunk as it is compiled (drawn as
        immediate mode is; a list's replay splits quads as Mesa's lists do, see draw)."""
        if self.balanced and state.rec.mode is None:
            self.draw(state, executing)
            color, normal, tex = self.final
            if color is not None:
                state.set_color(*color)
            if normal is not None:
                state.set_normal(*normal)
            if tex is not None:
                state.set_texcoord(*tex)
        else:
            self.feed(state)

    def draw(self, state, executing=False):
        if self.packed is None:
            return
        state.flush()
        r = state.renderer
        if r is None:
            return
        pos, attrs, runs, (ic, inn, it) = self.packed
        uniform = bool(ic.all())
        want = (None if uniform or not ic.any() else tuple(state.color),
                tuple(state.normal) if inn.any() else None,
                tuple(state.tex) if it.any() else None)
        if self.geo is None or self.geo[0] is not r:
            from .renderer import Geometry
            a = attrs.copy()
            if uniform:
                a[:, 0:4] = 1.0
            self.geo = [r, Geometry(r, pos, a, runs), None]
            self.geo[1].from_list = True
        geo = self.geo[1]
        geo.split13 = not executing     # Mesa's lists draw quads as indexed triangles, split v1-v3
        if self.geo[2] != want:
            a = geo.attrs
            for (cols, mask), v in zip(((slice(0, 4), ic), (slice(4, 7), inn), (slice(7, 11), it)), want):
                if v is not None:
                    a[mask, cols] = v
            for o in list(geo.vaos.values()) + list(geo.vbos.values()):
                o.release()
            geo.vaos.clear()
            geo.vbos.clear()
            self.geo[2] = want
        r.draw(state, geo, uniform_color=uniform)

    def feed(self, state):
        """Give the vertices, attributes and glBegin/glEnd to a State's recorder in order."""
        changes = [(e[0], 0, 0, e) for e in self.C] + [(e[0], 0, 1, e) for e in self.N]
        changes += [(e[0], 0, 2, e) for e in self.T]
        changes += [(e[0], 1, 3, e) for e in self.events]
        changes.sort(key=lambda c: (c[0], c[1]))
        V, ext = self.V, state.rec.V.extend
        pos = 0
        for at, _, kind, e in changes:
            if at > pos:
                ext(V[16 * pos:16 * at])
                pos = at
            if kind == 3:
                if e[2] == "begin":
                    state.begin(e[3])
                else:
                    state.end()
            elif not _isnan(e[1]):
                (state.set_color, state.set_normal, state.set_texcoord)[kind](*e[1:])
        if 16 * pos < len(V):
            ext(V[16 * pos:])

    def release(self):
        if self.geo is not None:
            self.geo[1].release()
            self.geo = None


def _last_set(entries):
    e = entries[-1]
    return None if _isnan(e[1]) else tuple(e[1:])


class DisplayList:
    def __init__(self, items):
        self.items = items

    def run(self, state, depth):
        for item in self.items:
            if type(item) is Chunk:
                item.replay(state)
                continue
            kind, name, args = item
            if kind is None:
                getattr(state, name)(*args)
            elif kind == _FAIL:
                state.fail(args[0])
            elif kind == _CALL:
                execute(state, args[0], depth + 1)
            elif kind == _CALLS:
                base = registry(state).base
                for n in args[0]:
                    execute(state, base + n, depth + 1)
            elif kind == _BASE:
                registry(state).base = args[0]
            else:
                getattr(getattr(state, kind), name)(*args)

    def release(self):
        for item in self.items:
            if type(item) is Chunk:
                item.release()


def execute(state, name, depth=1):
    if depth > MAX_NESTING:
        return
    dl = registry(state).table.get(name)
    if dl is not None:
        dl.run(state, depth)


# ---- entry points (GL.py calls these with its current State, or a Compiler) ---------------

def _real(s):
    return s.real if isinstance(s, Compiler) else s


def new_list(s, name, mode):
    real = _real(s)
    if real.rec.mode is not None or (isinstance(s, Compiler) and s.rec.mode is not None):
        return real.fail(E_OP)
    if name == 0:
        return real.fail(E_VALUE)
    if mode not in (COMPILE, COMPILE_AND_EXECUTE):
        return real.fail(E_ENUM)
    reg = registry(real)
    if reg.compiler is not None:
        return real.fail(E_OP)
    real.flush()
    reg.compiler = Compiler(real, int(name), mode)
    _current.bind(reg.compiler)


def end_list(s):
    real = _real(s)
    reg = registry(real)
    c = reg.compiler
    if c is None:
        return real.fail(E_OP)
    dangling = c.rec.mode is not None
    c._cut(last=True)
    if (dangling and c.execute) or c.wrapped:   # Mesa's "glEndList() called inside glBegin/End"
        real.fail(E_OP)                         # or Compiler._wrap's; the list is kept
    reg.compiler = None
    old = reg.table.get(c.name)
    if old is not None:
        old.release()
    reg.table[c.name] = DisplayList(c.items)
    real.unchecked = c.unchecked
    _current.bind(real)


def _dangling(chunk):
    """A list that ends inside its own glBegin replays as Mesa's list compiler leaves it
    (observed): a GL_LINE_LOOP goes on as a GL_LINE_STRIP (it never closes), and a
    GL_TRIANGLE_STRIP of an odd number of vertices loses its last one, with the
    attributes given for it (one left with none is not begun at all)."""
    at, _, kind, mode = chunk.events[-1]
    if kind != "begin":
        return
    if mode == GL["GL_LINE_LOOP"]:
        chunk.events[-1] = (at, 3, kind, GL["GL_LINE_STRIP"])
    elif mode == GL["GL_TRIANGLE_STRIP"] and ((len(chunk.V) >> 4) - at) % 2:
        chunk.V = chunk.V[:-16]
        last = len(chunk.V) >> 4
        for stream in (chunk.C, chunk.N, chunk.T):
            stream[:] = [e for e in stream if e[0] != last or e is stream[0]]
        if last == at:          # no vertex left: no primitive either
            del chunk.events[-1]


def call_list(s, name):
    if isinstance(s, Compiler):
        s.command(_CALL, (int(name),), lambda: _run_now(s.real, int(name)))
        return
    _run_now(s, int(name))


def _run_now(real, name):
    if name == 0:
        return real.fail(E_VALUE)
    execute(real, name)


_CALLS_TYPES = {GL["GL_BYTE"]: np.int8, GL["GL_UNSIGNED_BYTE"]: np.uint8, GL["GL_SHORT"]: np.int16,
                GL["GL_UNSIGNED_SHORT"]: np.uint16, GL["GL_INT"]: np.int32, GL["GL_UNSIGNED_INT"]: np.uint32,
                GL["GL_FLOAT"]: np.float32}
_N_BYTES = {GL["GL_2_BYTES"]: 2, GL["GL_3_BYTES"]: 3, GL["GL_4_BYTES"]: 4}


def list_names(n, type, lists):
    """glCallLists' names (before the list base): a list of ints, or an error code."""
    if n < 0:
        return E_VALUE
    if type not in _CALLS_TYPES and type not in _N_BYTES:
        return E_ENUM
    if n == 0 or lists is None:
        return []
    if type in _N_BYTES:
        k = _N_BYTES[type]
        b = np.frombuffer(_as_bytes(lists, np.uint8), np.uint8)[:n * k].astype(np.int64).reshape(-1, k)
        return [int(v) for v in (b * (256 ** np.arange(k - 1, -1, -1))).sum(1)]
    dt = _CALLS_TYPES[type]
    if isinstance(lists, (bytes, bytearray, memoryview)) or hasattr(lists, "_type_"):
        a = np.frombuffer(_as_bytes(lists, dt), dt)
    else:
        a = np.asarray(lists).reshape(-1)
        if a.dtype != dt:
            a = a.astype(dt)
    a = a[:n]
    if dt == np.float32:
        return [int(v) for v in a.astype(np.float64)]
    return [int(v) for v in a]


def _as_bytes(data, dt):
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    if hasattr(data, "_type_") or hasattr(data, "_length_"):
        return bytes(memoryview(data).cast("B"))
    return np.ascontiguousarray(np.asarray(data), dtype=dt).tobytes()


def call_lists(s, n, type, lists):
    names = list_names(n, type, lists)
    real = _real(s)
    if isinstance(s, Compiler):
        if isinstance(names, int):
            s.fail(names)
            return
        s.command(_CALLS, (names,), lambda: _calls_now(real, names))
        return
    if isinstance(names, int):
        return real.fail(names)
    _calls_now(real, names)


def _calls_now(real, names):
    base = registry(real).base
    for n in names:
        execute(real, base + n)


def list_base(s, base):
    if isinstance(s, Compiler):
        real = s.real
        s.command(_BASE, (int(base),), lambda: setattr(registry(real), "base", int(base)))
        return
    if s.inside_begin_end():
        return E_OP
    registry(s).base = int(base)


def gen_lists(s, rng):
    real = _real(s)
    if real.inside_begin_end():
        return 0
    if rng < 0:
        real.fail(E_VALUE)
        return 0
    if rng == 0:
        return 0
    table = registry(real).table
    start = 1
    while True:
        taken = [k for k in range(start, start + rng) if k in table]
        if not taken:
            break
        start = taken[-1] + 1
    for k in range(start, start + rng):
        table[k] = DisplayList([])
    return start


def delete_lists(s, first, rng):
    real = _real(s)
    if real.inside_begin_end():
        return E_OP
    if rng < 0:
        return real.fail(E_VALUE)
    table = registry(real).table
    for k in range(first, first + rng):
        dl = table.pop(k, None)
        if dl is not None:
            dl.release()


def is_list(s, name):
    real = _real(s)
    if real.inside_begin_end():
        return False
    return name in registry(real).table


def _compiling(s, attr):
    c = registry(s).compiler
    return getattr(c, attr) if c is not None else 0


_GETTERS.update({
    GL["GL_LIST_INDEX"]: lambda s: (_compiling(s, "name"),),
    GL["GL_LIST_MODE"]: lambda s: (_compiling(s, "mode"),),
    GL["GL_LIST_BASE"]: lambda s: (registry(s).base,),
    GL["GL_MAX_LIST_NESTING"]: lambda s: (MAX_NESTING,),
})
