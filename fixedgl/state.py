"""The GL state machine: current attributes, enables, matrices, raster state, errors.

Every entry point validates first and changes nothing when it sets an error, as
Mesa does. A method returns the GL error code it set, or None. A change that
affects drawing flushes the recorded batch first, so each call behaves as if
it ran in order.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from . import fastmat as _fm
from . import matrices as mx
from . import fragment
from .batch import CLASS, PATCHES, STREAM_MAX, Recorder, as_number
from .enums import GL
from . import evaluators as ev
from . import select as sl
from . import stream
from .lighting import Lighting
from . import rasterpos as rp
from . import attrib
from .textures import GEN_CAPS, Textures
from .pixels import _PNAMES as _PIXEL_STORE_PNAMES

E_ENUM, E_VALUE, E_OP = GL["GL_INVALID_ENUM"], GL["GL_INVALID_VALUE"], GL["GL_INVALID_OPERATION"]
E_OVER, E_UNDER = GL["GL_STACK_OVERFLOW"], GL["GL_STACK_UNDERFLOW"]

MODELVIEW, PROJECTION, TEXTURE = GL["GL_MODELVIEW"], GL["GL_PROJECTION"], GL["GL_TEXTURE"]
STACK_DEPTH = {MODELVIEW: 32, PROJECTION: 32, TEXTURE: 10}
MAX_VIEWPORT = 16384    # GL_MAX_VIEWPORT_DIMS; x and y are kept within [-2 * it, 2 * it)

# Capabilities glEnable accepts, with their defaults.
CAPS = {GL[n]: d for n, d in [
    ("GL_DEPTH_TEST", False), ("GL_CULL_FACE", False), ("GL_LIGHTING", False),
    ("GL_COLOR_MATERIAL", False), ("GL_NORMALIZE", False), ("GL_RESCALE_NORMAL", False),
    ("GL_SCISSOR_TEST", False), ("GL_BLEND", False), ("GL_TEXTURE_2D", False),
    ("GL_TEXTURE_1D", False), ("GL_FOG", False), ("GL_ALPHA_TEST", False),
    ("GL_STENCIL_TEST", False), ("GL_DITHER", True), ("GL_POINT_SMOOTH", False),
    ("GL_LINE_SMOOTH", False), ("GL_POLYGON_SMOOTH", False), ("GL_LINE_STIPPLE", False),
    ("GL_POLYGON_STIPPLE", False), ("GL_POLYGON_OFFSET_FILL", False),
    ("GL_POLYGON_OFFSET_LINE", False), ("GL_POLYGON_OFFSET_POINT", False),
]}
for _i in range(8):
    CAPS[GL["GL_LIGHT0"] + _i] = False
CAPS.update({cap: False for cap in GEN_CAPS})     # texgen (textures.py)
CAPS.update(fragment.CAPS)      # GL_COLOR_LOGIC_OP, GL_CLIP_PLANE0-7
CAPS.update(dict.fromkeys(ev.CAPS, False))     # evaluator maps and GL_AUTO_NORMAL

# ---- capabilities fixedgl does not draw: glEnable of one raises fixedgl.NotSupported
# naming it (glDisable and glIsEnabled work). Each branch that draws one deletes its line.
UNDRAWN_CAPS = {GL[n]: what for names, what in [
    ("GL_TEXTURE_3D GL_TEXTURE_CUBE_MAP", "3D and cube-map textures"),
    ("GL_INDEX_LOGIC_OP", "colour-index mode"),
    ("GL_COLOR_SUM", "secondary colour (GL_COLOR_SUM)"),
    ("GL_POINT_SPRITE", "point sprites"),
    ("GL_VERTEX_PROGRAM_POINT_SIZE GL_VERTEX_PROGRAM_TWO_SIDE", "GLSL shader programs"),
    ("GL_SAMPLE_ALPHA_TO_COVERAGE GL_SAMPLE_ALPHA_TO_ONE GL_SAMPLE_COVERAGE GL_SAMPLE_COVERAGE_INVERT",
     "multisample coverage"),
] for n in names.split()}
# accepted: GL_MULTISAMPLE (on by default; there is no multisample buffer, as on Mesa's
# pbuffer), and the polygon-offset enables (offsets are 0 until glPolygonOffset exists)
CAPS.update({c: False for c in UNDRAWN_CAPS})
CAPS[GL["GL_MULTISAMPLE"]] = True
# client-state capabilities (arrays.py): glEnableClientState, and glEnable as Mesa's compatibility profile
CLIENT_CAPS = {GL[n] for n in ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_INDEX_ARRAY",
                               "GL_TEXTURE_COORD_ARRAY", "GL_EDGE_FLAG_ARRAY", "GL_FOG_COORD_ARRAY",
                               "GL_SECONDARY_COLOR_ARRAY")}

HINTS = tuple(GL[n] for n in (
    "GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT", "GL_POLYGON_SMOOTH_HINT",
    "GL_FOG_HINT", "GL_GENERATE_MIPMAP_HINT", "GL_TEXTURE_COMPRESSION_HINT", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT"))
HINT_MODES = {GL["GL_DONT_CARE"], GL["GL_FASTEST"], GL["GL_NICEST"]}
DEPTH_FUNCS = {GL[n] for n in ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER",
                               "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS")}
# Mesa, on a window with a front and a back left buffer (no stereo, no aux buffers):
# these name buffers it has; other buffer names give GL_INVALID_OPERATION, non-names GL_INVALID_ENUM
_BUF = {n: GL[n] for n in ("GL_NONE", "GL_FRONT_LEFT", "GL_FRONT_RIGHT", "GL_BACK_LEFT", "GL_BACK_RIGHT",
                            "GL_FRONT", "GL_BACK", "GL_LEFT", "GL_RIGHT", "GL_FRONT_AND_BACK",
                            "GL_AUX0", "GL_AUX1", "GL_AUX2", "GL_AUX3")}
ALL_BUFFERS = set(_BUF.values())
DRAW_BUFFERS = {_BUF[n] for n in ("GL_NONE", "GL_FRONT_LEFT", "GL_BACK_LEFT", "GL_FRONT", "GL_BACK",
                                  "GL_LEFT", "GL_FRONT_AND_BACK")}
READ_BUFFERS = DRAW_BUFFERS      # Mesa's compatibility profile takes GL_NONE and GL_FRONT_AND_BACK too
FACES = {GL["GL_FRONT"], GL["GL_BACK"], GL["GL_FRONT_AND_BACK"]}
POLY_MODES = {GL["GL_POINT"], GL["GL_LINE"], GL["GL_FILL"]}
BATCH_LIMIT = 1 << 18      # vertices (4 MB recorded, some 40 MB packed); a larger batch is drawn at the next glEnd
_BEGIN_MODES = frozenset(CLASS) - {PATCHES}   # glBegin's modes that draw (begin_error)
CLEAR_BITS = GL["GL_COLOR_BUFFER_BIT"] | GL["GL_DEPTH_BUFFER_BIT"] | GL["GL_STENCIL_BUFFER_BIT"] | GL["GL_ACCUM_BUFFER_BIT"]


def _as_floats(values):
    """Floats of what a fast glColor / glNormal stored (anything else counts as 0)."""
    try:
        return tuple(map(float, values))
    except (TypeError, ValueError):
        return tuple(as_number(v) for v in values)


def clamp01(v):
    """Clamp to [0, 1]; NaN gives 0, as Mesa's SATURATE."""
    v = float(v)
    return min(v, 1.0) if v > 0.0 else 0.0


class State:
    """One context's GL state. The renderer draws what the recorder holds."""

    holds = True        # whether mesh draws may wait to be drawn as one (instancing.py)

    def __init__(self, width=0, height=0):
        self.renderer = None            # set by the context; draws batches
        self.held = None                # mesh draws waiting to be drawn as one (instancing.Held)
        self.merge_kept = None          # what stream.mergeable's answer depends on, then the answer
        self.error = 0
        self.unchecked = False          # between glBegin and glEnd as PyOpenGL counts them: no GLError
        self.rec = Recorder((1.0, 1.0, 1.0, 1.0) + (0.0, 0.0, 1.0) + (0.0, 0.0, 0.0, 1.0))
        self.caps = dict(CAPS)
        self.stacks = {m: mx.MatrixStack(d) for m, d in STACK_DEPTH.items()}
        self.matrix_mode = MODELVIEW
        self.stack = self.stacks[MODELVIEW]
        self.light = Lighting(self)
        self.textures = Textures(self)
        self.frag = fragment.Fragment(self)     # blending, stencil, alpha test, fog, clip planes
        self.evaluators = ev.Evaluators()
        self.selection = sl.Selection()     # glRenderMode: GL_SELECT / GL_FEEDBACK draw nothing
        self.shade_model = GL["GL_SMOOTH"]
        self.point_size = 1.0
        self.line_width = 1.0
        self.polygon_mode = [GL["GL_FILL"], GL["GL_FILL"]]     # front, back
        self.cull_face = GL["GL_BACK"]
        self.front_face = GL["GL_CCW"]
        self.depth_func = GL["GL_LESS"]
        self.depth_mask = True
        self.color_mask = (True, True, True, True)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        self.clear_stencil = 0
        self.viewport = (0, 0, min(width, MAX_VIEWPORT), min(height, MAX_VIEWPORT))
        self.scissor = (0, 0, width, height)
        self.version = 0                # bumped by each change to the raster state
        self.bits = {"depth": 24, "stencil": 0, "double": False}   # the framebuffer's, set by the context
        self.hints = dict.fromkeys(HINTS, GL["GL_DONT_CARE"])
        self.edge_flag = True
        self.draw_buffer = GL["GL_BACK"]     # as Mesa's pbuffer and double-buffered windows
        self.read_buffer = GL["GL_FRONT"]
        self.raster = rp.Raster()        # the raster position (rasterpos.py)
        self.provoking = GL["GL_LAST_VERTEX_CONVENTION"]    # glProvokingVertex

    # ---- errors ---------------------------------------------------------

    def fail(self, code: int) -> int:
        if not self.error:
            self.error = code
        return code

    def get_error(self) -> int:
        if self.rec.mode is not None:
            self.fail(E_OP)
            return 0
        e, self.error = self.error, 0
        return e

    def inside_begin_end(self) -> bool:
        """True when called between glBegin and glEnd (and sets the error)."""
        if self.rec.mode is not None:
            self.fail(E_OP)
            return True
        return False

    def changing(self, raster: bool = False, matrix: bool = False) -> bool:
        """Call before a change that affects drawing; False inside glBegin/glEnd.
        raster: the change is to state the renderer sets on the GL (Renderer.apply);
        matrix: to a current matrix, which held mesh draws keep their own of."""
        if self.rec.mode is not None:
            self.fail(E_OP)
            return False
        if self.rec or (self.held is not None and not matrix):
            self.flush()
        if raster:
            self.version += 1
        return True

    def flush(self) -> None:
        """Draw the recorded batch. A value that was no number raises once it is drawn
        (the batch is gone by then, so later frames are clean)."""
        if self.held is not None:       # held mesh draws are older than all else here
            self.renderer.draw_held(self)
        if self.raster.cache is not None:      # glBitmaps not drawn yet draw first
            rp.flush_bitmaps(self)
        rec = self.rec
        if rec and self.selection.mode != sl.RENDER:
            self.light.take_vertex_materials(rec)
            taken = rec.take()
            if rec.edges is not None:
                from .errors import not_supported
                not_supported("glEdgeFlag(GL_FALSE)", "edge flags in selection and feedback modes")
            self.selection.consume(self, *taken)
        elif rec and self.renderer is not None:
            self.renderer.draw_batch(self)
        elif rec:
            self.light.take_vertex_materials(rec)
            rec.take()
        if rec.problem is not None:
            problem, rec.problem = rec.problem, None
            raise problem

    # ---- current attributes -----------------------------------------------

    @property
    def color(self) -> tuple:
        """The current colour: the last glColor's (GL.py's glColor3f appends it itself)."""
        return _as_floats(self.rec.C[-1][1:])

    @property
    def normal(self) -> tuple:
        return _as_floats(self.rec.N[-1][1:])

    def _attrs_changed(self):
        """Start an attribute entry at the next vertex (its values are placeholders:
        the recorder's C, N and T streams hold colour, normal and texcoords)."""
        self.rec.set_attrs((0.0,) * 11)

    @property
    def tex(self) -> tuple:
        """The current texture coordinates (GL.py's glTexCoord2f appends them itself)."""
        return _as_floats(self.rec.T[-4:])

    def set_color(self, r: float, g: float, b: float, a: float) -> Optional[int]:
        rec = self.rec
        if not rec.wide[0]:     # a 4-component colour in Mesa's vbo (batch.Recorder.wide)
            rec.wide[0].append(rec.count())
        rec.C.append((rec.count(), float(r), float(g), float(b), float(a)))
        if len(rec.C) > STREAM_MAX:
            rec.compact()

    def set_normal(self, x: float, y: float, z: float) -> Optional[int]:
        rec = self.rec
        rec.N.append((rec.count(), float(x), float(y), float(z)))
        if len(rec.N) > STREAM_MAX:
            rec.compact()

    def set_texcoord(self, s: float, t: float, r: float, q: float) -> Optional[int]:
        self.rec.T.extend((self.rec.count(), float(s), float(t), float(r), float(q)))

    def begin_error(self, mode: int) -> int:
        """The error glBegin(mode) sets, or 0."""
        if self.rec.mode is not None or mode == PATCHES:    # PATCHES: Mesa has no tessellation program
            return E_OP
        return 0 if mode in CLASS else E_ENUM

    def begin(self, mode: int) -> Optional[int]:
        rec = self.rec
        if rec.mode is None and mode in _BEGIN_MODES:
            return rec.begin(mode)
        return self.fail(self.begin_error(mode))

    def end(self) -> Optional[int]:
        rec = self.rec
        if rec.mode is None:
            return self.fail(E_OP)
        rec.end()
        if rec.n >= BATCH_LIMIT:
            self.flush()
            if self.renderer is not None:   # llvmpipe holds a drawn part's data until flushed
                self.renderer.gl.Flush()

    # ---- enables ---------------------------------------------------------

    def enable(self, cap: int, on: bool) -> Optional[int]:
        if cap in CLIENT_CAPS:      # Mesa's compatibility profile takes them as client state
            from .arrays import enable_client
            return enable_client(self, cap, on)
        if cap not in self.caps:
            return self.fail(E_ENUM)
        if self.rec.mode is not None:
            return self.fail(E_OP)
        if on and cap in UNDRAWN_CAPS:
            from .enums import GL_NAMES
            from .errors import not_supported
            not_supported(f"glEnable({GL_NAMES.get(cap, hex(cap))})", UNDRAWN_CAPS[cap])
        if self.caps[cap] != on:
            if cap == GL["GL_SCISSOR_TEST"]:
                rp.flush_bitmaps(self)
            self.changing(raster=True)
            if cap == GL["GL_COLOR_MATERIAL"]:
                self.light.color_material_changed()
            self.caps[cap] = on

    def is_enabled(self, cap: int) -> bool:
        if cap in CLIENT_CAPS:
            from .arrays import is_client_enabled
            return False if self.inside_begin_end() else is_client_enabled(self, cap)
        if cap not in self.caps:
            self.fail(E_ENUM)
            return False
        if self.inside_begin_end():
            return False
        return self.caps[cap]

    # ---- matrices --------------------------------------------------------

    def set_matrix_mode(self, mode: int) -> Optional[int]:
        if mode not in self.stacks:
            return self.fail(E_ENUM)
        if self.inside_begin_end():
            return E_OP
        self.matrix_mode = mode
        self.stack = self.stacks[mode]

    def _set_top(self, t):
        """Replace the current stack's top by the matrix tuple t (fastmat). With no batch
        recorded, the compiled entry points (_accel.c) replace it themselves: what this
        must do besides, they must do too."""
        rec = self.rec
        if rec.runs and rec.mode is None and stream.mergeable(self):
            return stream.set_top(self, t)      # the batch goes on (stream.py)
        if not self.changing(matrix=True):
            return E_OP
        self.stack.items[-1] = t

    def load_identity(self) -> Optional[int]:
        return self._set_top(_fm.IDENTITY)

    def load_matrix(self, m: np.ndarray) -> Optional[int]:
        return self._set_top(_fm.from_array(np.asarray(m, dtype=np.float32)))

    def mult_matrix(self, m: np.ndarray, general: bool = True) -> Optional[int]:
        """glMultMatrix: Mesa flags the product general and takes matmul4, whose bottom
        row turns NaN when m holds a NaN or infinity; glOrtho and glFrustum (general
        False) take matmul34 where both matrices are affine."""
        mul = _fm.mul4 if general else _fm.mul
        if isinstance(m, tuple):
            return self._set_top(mul(self.stack.items[-1], m))
        return self._set_top(mul(self.stack.items[-1], _fm.from_array(np.asarray(m, dtype=np.float32))))

    def translate(self, x: float, y: float, z: float) -> Optional[int]:
        return self._set_top(_fm.translated(self.stack.items[-1], x, y, z))

    def scale(self, x: float, y: float, z: float) -> Optional[int]:
        return self._set_top(_fm.scaled(self.stack.items[-1], x, y, z))

    def rotate(self, angle: float, x: float, y: float, z: float) -> Optional[int]:
        if self.inside_begin_end():
            return E_OP
        t = self.stack.items[-1]
        r = _fm.rotated(t, angle, x, y, z)
        if r is not t:
            return self._set_top(r)

    def frustum(self, l: float, r: float, b: float, t: float, n: float, f: float) -> Optional[int]:
        if self.inside_begin_end():
            return E_OP
        l, r, b, t, n, f = (np.float32(v) for v in (l, r, b, t, n, f))   # Mesa checks floats
        if n <= 0 or f <= 0 or n == f or l == r or t == b:
            return self.fail(E_VALUE)
        return self.mult_matrix(mx.frustum(l, r, b, t, n, f), general=False)

    def ortho(self, l: float, r: float, b: float, t: float, n: float, f: float) -> Optional[int]:
        if self.inside_begin_end():
            return E_OP
        l, r, b, t, n, f = (np.float32(v) for v in (l, r, b, t, n, f))
        if l == r or b == t or n == f:
            return self.fail(E_VALUE)
        return self.mult_matrix(mx.ortho(l, r, b, t, n, f), general=False)

    def push_matrix(self) -> Optional[int]:
        if self.inside_begin_end():
            return E_OP
        if not self.stack.push():
            return self.fail(E_OVER)

    def pop_matrix(self) -> Optional[int]:
        if self.inside_begin_end():
            return E_OP
        stack = self.stack
        items = stack.items
        if len(items) <= 1:
            return self.fail(E_UNDER)
        if items[-1] is not items[-2]:
            if self.rec.runs and stream.mergeable(self):
                return stream.pop(self)     # the batch goes on (stream.py)
            self.changing(matrix=True)
        stack.pop()

    @property
    def modelview(self) -> np.ndarray:
        return self.stacks[MODELVIEW].top

    @property
    def projection(self) -> np.ndarray:
        return self.stacks[PROJECTION].top

    # ---- raster state ------------------------------------------------------

    def _set(self, attr, value):
        if getattr(self, attr) != value:
            if not self.changing(raster=True):
                return E_OP
            setattr(self, attr, value)
        elif self.inside_begin_end():
            return E_OP

    def set_shade_model(self, mode: int) -> Optional[int]:
        if mode not in (GL["GL_FLAT"], GL["GL_SMOOTH"]):
            return self.fail(E_ENUM)
        return self._set("shade_model", mode)

    def set_point_size(self, size: float) -> Optional[int]:
        if size <= 0:       # NaN passes, as in Mesa
            return self.fail(E_VALUE)
        return self._set("point_size", float(size))

    def set_line_width(self, width: float) -> Optional[int]:
        if width <= 0:
            return self.fail(E_VALUE)
        return self._set("line_width", float(width))

    def set_polygon_mode(self, face: int, mode: int) -> Optional[int]:
        if face not in FACES or mode not in POLY_MODES:
            return self.fail(E_ENUM)
        pm = list(self.polygon_mode)
        if face != GL["GL_BACK"]:
            pm[0] = mode
        if face != GL["GL_FRONT"]:
            pm[1] = mode
        return self._set("polygon_mode", pm)

    def set_cull_face(self, face: int) -> Optional[int]:
        if face not in FACES:
            return self.fail(E_ENUM)
        return self._set("cull_face", face)

    def set_front_face(self, mode: int) -> Optional[int]:
        if mode not in (GL["GL_CW"], GL["GL_CCW"]):
            return self.fail(E_ENUM)
        return self._set("front_face", mode)

    def set_depth_func(self, func: int) -> Optional[int]:
        if func not in DEPTH_FUNCS:
            return self.fail(E_ENUM)
        return self._set("depth_func", func)

    def set_depth_mask(self, flag: bool) -> Optional[int]:
        return self._set("depth_mask", int(flag) & 0xFF)    # a GLboolean, kept as given

    def set_color_mask(self, r: bool, g: bool, b: bool, a: bool) -> Optional[int]:
        return self._set("color_mask", (bool(r), bool(g), bool(b), bool(a)))

    def set_clear_color(self, r: float, g: float, b: float, a: float) -> Optional[int]:
        return self._set("clear_color", tuple(clamp01(v) for v in (r, g, b, a)))

    def set_clear_depth(self, d: float) -> Optional[int]:
        return self._set("clear_depth", clamp01(d))

    def set_clear_stencil(self, s: int) -> Optional[int]:
        return self._set("clear_stencil", int(s))

    def set_viewport(self, x: int, y: int, w: int, h: int) -> Optional[int]:
        if w < 0 or h < 0:
            return self.fail(E_VALUE)
        # Mesa clamps to GL_MAX_VIEWPORT_DIMS and llvmpipe's viewport bounds
        x, y = (min(max(int(v), -2 * MAX_VIEWPORT), 2 * MAX_VIEWPORT - 1) for v in (x, y))
        return self._set("viewport", (x, y, min(int(w), MAX_VIEWPORT), min(int(h), MAX_VIEWPORT)))

    def set_scissor(self, x: int, y: int, w: int, h: int) -> Optional[int]:
        if w < 0 or h < 0:
            return self.fail(E_VALUE)
        box = (int(x), int(y), int(w), int(h))
        if box != self.scissor and self.caps[GL["GL_SCISSOR_TEST"]] and self.rec.mode is None:
            rp.flush_bitmaps(self)
        return self._set("scissor", box)

    def set_hint(self, target: int, mode: int) -> Optional[int]:
        if target not in self.hints or mode not in HINT_MODES:
            return self.fail(E_ENUM)
        if self.inside_begin_end():
            return E_OP
        self.hints[target] = mode       # hints change no pixels in llvmpipe

    def set_edge_flag(self, flag: bool) -> Optional[int]:
        """glEdgeFlag: a per-vertex stream of the recorder, as colour (allowed between glBegin
        and glEnd); GL_LINE / GL_POINT polygons draw only the edges whose flag is set."""
        flag = bool(flag)
        if flag != self.edge_flag:
            self.rec.E.append((self.rec.count(), 1.0 if flag else 0.0))
            self.edge_flag = flag

    def set_draw_buffer(self, which: int, read: bool = False) -> Optional[int]:
        """glDrawBuffer / glReadBuffer on the window: one colour buffer holds front and back."""
        if which not in (READ_BUFFERS if read else DRAW_BUFFERS):
            return self.fail(E_ENUM if which not in ALL_BUFFERS else E_OP)
        if self.inside_begin_end():
            return E_OP
        if read:
            self.read_buffer = which
        elif which != self.draw_buffer:
            if which == GL["GL_NONE"]:
                from .errors import not_supported
                not_supported("glDrawBuffer(GL_NONE)", "drawing to no colour buffer")
            self.changing()
            self.draw_buffer = which

    # ---- the raster position and pixel rectangles (rasterpos.py) ---------------

    def raster_pos(self, x: float, y: float, z: float, w: float) -> Optional[int]:
        return rp.raster_pos(self, x, y, z, w)

    def window_pos(self, x: float, y: float, z: float) -> Optional[int]:
        return rp.window_pos(self, x, y, z)

    def bitmap(self, width: int, height: int, xorig: float, yorig: float, xmove: float, ymove: float,
               data) -> Optional[int]:
        return rp.bitmap(self, width, height, xorig, yorig, xmove, ymove, data)

    def draw_pixels(self, width: int, height: int, format: int, type: int, data) -> Optional[int]:
        return rp.draw_pixels(self, width, height, format, type, data)

    def copy_pixels(self, x: int, y: int, width: int, height: int, type: int) -> Optional[int]:
        return rp.copy_pixels(self, x, y, width, height, type)

    def set_pixel_zoom(self, zx: float, zy: float) -> Optional[int]:
        return rp.pixel_zoom(self, zx, zy)

    def set_provoking_vertex(self, mode: int) -> Optional[int]:
        """glProvokingVertex (GL_ARB/EXT_provoking_vertex). The first-vertex convention is
        drawn for smooth shading (where it changes no pixel); flat-shaded primitives under
        it raise fixedgl.NotSupported when drawn (Renderer.draw)."""
        if mode not in (GL["GL_FIRST_VERTEX_CONVENTION"], GL["GL_LAST_VERTEX_CONVENTION"]):
            return self.fail(E_ENUM)
        return self._set("provoking", mode)

    # ---- saved state (attrib.py) -----------------------------------------------

    def push_attrib(self, mask: int) -> Optional[int]:
        return attrib.push_attrib(self, mask)

    def pop_attrib(self) -> Optional[int]:
        return attrib.pop_attrib(self)

    def client_push_attrib(self, mask: int) -> Optional[int]:      # client_*: run at once even in a display list
        return attrib.push_client_attrib(self, mask)

    def client_pop_attrib(self) -> Optional[int]:
        return attrib.pop_client_attrib(self)

    # ---- framebuffer --------------------------------------------------------

    def clear(self, mask: int) -> Optional[int]:
        if mask & ~CLEAR_BITS:
            return self.fail(E_VALUE)
        if not self.changing():
            return E_OP
        rp.flush_bitmaps(self)
        if self.renderer is not None and self.selection.mode == sl.RENDER:
            self.renderer.clear(self, mask)

    def draw_mesh(self, key, build) -> Optional[int]:
        """Draw a cached mesh (GLUT shapes, GLU quadrics) with the current state."""
        rec = self.rec
        if rec.mode is not None:
            return self.fail(E_OP)
        if rec or self.raster.cache is not None or rec.problem is not None:
            self.flush()
        else:
            held = self.held
            if held is not None and held.key == key:    # only matrices and colour changed since
                if len(held.ms) >= held.limit:
                    self.renderer.draw_part(self)       # drawn as it goes on (instancing.py)
                if held.add(self):
                    return None
        if self.selection.mode != sl.RENDER:
            from .batch import pack_primitives
            self.selection.consume(self, *pack_primitives(build(), self.normal, self.tex), color=self.color)
        elif self.renderer is not None:
            self.renderer.draw_mesh(self, key, build)

    # ---- evaluators (evaluators.py): display lists record these as commands, run
    # at replay with the maps, grids and enables current then (as Mesa's dlist.c)

    def _evaluator_call(self, fn, *args) -> Optional[int]:
        """fn(*args) outside glBegin/glEnd, the GL error it returns set."""
        if self.inside_begin_end():
            return E_OP
        e = fn(*args)
        return e and self.fail(e)

    def eval_map(self, two, target, u, ustride, uorder, v, vstride, vorder, points) -> Optional[int]:
        """glMap1 / glMap2 (points: flat float32 values the strides index)."""
        return self._evaluator_call(self.evaluators.set_map, two, target, u, ustride, uorder, v, vstride, vorder,
                                    points)

    def map_grid1(self, un, u1, u2) -> Optional[int]:
        return self._evaluator_call(self.evaluators.set_grid1, un, u1, u2)

    def map_grid2(self, un, u1, u2, vn, v1, v2) -> Optional[int]:
        return self._evaluator_call(self.evaluators.set_grid2, un, u1, u2, vn, v1, v2)

    def eval_mesh1(self, mode, i1, i2) -> Optional[int]:
        return self._evaluator_call(ev.eval_mesh1, self, mode, i1, i2)

    def eval_mesh2(self, mode, i1, i2, j1, j2) -> Optional[int]:
        return self._evaluator_call(ev.eval_mesh2, self, mode, i1, i2, j1, j2)

    def eval_coord1(self, u) -> None:
        ev.eval_coord1(self, u)

    def eval_coord2(self, u, v) -> None:
        ev.eval_coord2(self, u, v)

    def eval_point1(self, i) -> None:
        ev.eval_point1(self, i)

    def eval_point2(self, i, j) -> None:
        ev.eval_point2(self, i, j)

    def finish(self) -> Optional[int]:
        if self.inside_begin_end():
            return E_OP
        self.flush()

    # ---- queries --------------------------------------------------------------

    def get(self, pname: int) -> Optional[tuple]:
        """The value of a state variable as a flat tuple of floats, or None for a bad pname.

        Between glBegin and glEnd: zeros of the value's size (Mesa writes nothing)."""
        g = _GETTERS.get(pname)
        v = tuple(float(v) for v in g(self)) if g is not None else self.light.get(pname)
        if self.inside_begin_end():
            return (0.0,) * len(v or (0,))
        if v is None:
            self.fail(E_ENUM)
        return v


def _matrix_get(mode):
    return lambda s: _fm.column_major(s.stacks[mode].items[-1])


def _bool(cap):
    return lambda s: (s.caps[cap],)


_GETTERS = {
    GL["GL_MODELVIEW_MATRIX"]: _matrix_get(MODELVIEW),
    GL["GL_PROJECTION_MATRIX"]: _matrix_get(PROJECTION),
    GL["GL_TEXTURE_MATRIX"]: _matrix_get(TEXTURE),
    GL["GL_MODELVIEW_STACK_DEPTH"]: lambda s: (len(s.stacks[MODELVIEW].items),),
    GL["GL_PROJECTION_STACK_DEPTH"]: lambda s: (len(s.stacks[PROJECTION].items),),
    GL["GL_TEXTURE_STACK_DEPTH"]: lambda s: (len(s.stacks[TEXTURE].items),),
    GL["GL_MAX_MODELVIEW_STACK_DEPTH"]: lambda s: (STACK_DEPTH[MODELVIEW],),
    GL["GL_MAX_PROJECTION_STACK_DEPTH"]: lambda s: (STACK_DEPTH[PROJECTION],),
    GL["GL_MAX_TEXTURE_STACK_DEPTH"]: lambda s: (STACK_DEPTH[TEXTURE],),
    GL["GL_MATRIX_MODE"]: lambda s: (s.matrix_mode,),
    GL["GL_CURRENT_COLOR"]: lambda s: s.color,
    GL["GL_CURRENT_NORMAL"]: lambda s: s.normal,
    GL["GL_CURRENT_TEXTURE_COORDS"]: lambda s: s.tex,
    GL["GL_SHADE_MODEL"]: lambda s: (s.shade_model,),
    GL["GL_POINT_SIZE"]: lambda s: (s.point_size,),
    GL["GL_LINE_WIDTH"]: lambda s: (s.line_width,),
    GL["GL_POLYGON_MODE"]: lambda s: tuple(s.polygon_mode),
    GL["GL_CULL_FACE_MODE"]: lambda s: (s.cull_face,),
    GL["GL_FRONT_FACE"]: lambda s: (s.front_face,),
    GL["GL_DEPTH_FUNC"]: lambda s: (s.depth_func,),
    GL["GL_DEPTH_WRITEMASK"]: lambda s: (s.depth_mask,),
    GL["GL_COLOR_WRITEMASK"]: lambda s: s.color_mask,
    GL["GL_COLOR_CLEAR_VALUE"]: lambda s: s.clear_color,
    GL["GL_DEPTH_CLEAR_VALUE"]: lambda s: (s.clear_depth,),
    GL["GL_VIEWPORT"]: lambda s: s.viewport,
    GL["GL_SCISSOR_BOX"]: lambda s: s.scissor,
    GL["GL_MAX_LIGHTS"]: lambda s: (8,),
    GL["GL_RED_BITS"]: lambda s: (8,),
    GL["GL_GREEN_BITS"]: lambda s: (8,),
    GL["GL_BLUE_BITS"]: lambda s: (8,),
    GL["GL_ALPHA_BITS"]: lambda s: (s.bits.get("alpha", 8),),
    GL["GL_DEPTH_BITS"]: lambda s: (s.bits["depth"],),
    GL["GL_STENCIL_BITS"]: lambda s: (s.bits["stencil"],),
    GL["GL_DOUBLEBUFFER"]: lambda s: (s.bits["double"],),
    # textures (textures.py)
    GL["GL_TEXTURE_BINDING_1D"]: lambda s: (s.textures.bound[GL["GL_TEXTURE_1D"]].name,),
    GL["GL_TEXTURE_BINDING_2D"]: lambda s: (s.textures.bound[GL["GL_TEXTURE_2D"]].name,),
    GL["GL_MAX_TEXTURE_SIZE"]: lambda s: (16384,),
    GL["GL_MAX_TEXTURE_UNITS"]: lambda s: (8,),
    GL["GL_ACTIVE_TEXTURE"]: lambda s: (GL["GL_TEXTURE0"],),
}
_GETTERS.update(fragment.GETTERS)
for _pn in _PIXEL_STORE_PNAMES:      # pixels.PixelStore's, kept by textures.py
    _GETTERS[_pn] = (lambda pn: lambda s: s.textures.get_store(pn))(_pn)
_GETTERS.update({cap: _bool(cap) for cap in CAPS})


# ---- every other GL 2.1 query -------------------------------------------------------
_GETTERS.update({h: (lambda h: lambda s: (s.hints[h],))(h) for h in HINTS})
_GETTERS.update({
    GL["GL_EDGE_FLAG"]: lambda s: (s.edge_flag,),
    GL["GL_DRAW_BUFFER"]: lambda s: (s.draw_buffer,),
    GL["GL_DRAW_BUFFER0"]: lambda s: (s.draw_buffer,),
    GL["GL_READ_BUFFER"]: lambda s: (s.read_buffer,),
    GL["GL_STENCIL_CLEAR_VALUE"]: lambda s: (s.clear_stencil,),
    GL["GL_TRANSPOSE_MODELVIEW_MATRIX"]: lambda s: s.stacks[MODELVIEW].top.reshape(16),
    GL["GL_TRANSPOSE_PROJECTION_MATRIX"]: lambda s: s.stacks[PROJECTION].top.reshape(16),
    GL["GL_TRANSPOSE_TEXTURE_MATRIX"]: lambda s: s.stacks[TEXTURE].top.reshape(16),
    # the raster position (rasterpos.py)
    GL["GL_CURRENT_RASTER_POSITION"]: lambda s: s.raster.pos,
    GL["GL_CURRENT_RASTER_COLOR"]: lambda s: s.raster.color,
    GL["GL_CURRENT_RASTER_SECONDARY_COLOR"]: lambda s: s.raster.secondary,
    GL["GL_CURRENT_RASTER_TEXTURE_COORDS"]: lambda s: s.raster.tex,
    GL["GL_CURRENT_RASTER_POSITION_VALID"]: lambda s: (s.raster.valid,),
    GL["GL_CURRENT_RASTER_DISTANCE"]: lambda s: (s.raster.distance,),
    GL["GL_ZOOM_X"]: lambda s: (s.raster.zoom[0],),
    GL["GL_ZOOM_Y"]: lambda s: (s.raster.zoom[1],),
    GL["GL_PROVOKING_VERTEX"]: lambda s: (s.provoking,),
    GL["GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION"]: lambda s: (False,),     # as llvmpipe
    GL["GL_ATTRIB_STACK_DEPTH"]: lambda s: (attrib.depth(s),),
    GL["GL_CLIENT_ATTRIB_STACK_DEPTH"]: lambda s: (attrib.depth(s, client=True),),
})
_GETTERS.update({cap: _bool(cap) for cap in UNDRAWN_CAPS})
_GETTERS[GL["GL_MULTISAMPLE"]] = _bool(GL["GL_MULTISAMPLE"])
# the framebuffer's samples (GLUT_MULTISAMPLE; a multisampled window attached)
_GETTERS[GL["GL_SAMPLES"]] = lambda s: (s.bits.get("samples", 0),)
_GETTERS[GL["GL_SAMPLE_BUFFERS"]] = lambda s: (1 if s.bits.get("samples", 0) else 0,)
_GETTERS.update({cap: (lambda s: (False,)) for cap in CLIENT_CAPS})

# The extensions fixedgl implements as Mesa does (glGetString(GL_EXTENSIONS), glGetStringi):
# names and order as Mesa's compatibility profile announces them
EXTENSIONS = (
    "GL_EXT_bgra", "GL_EXT_blend_color", "GL_EXT_blend_minmax", "GL_EXT_blend_subtract", "GL_EXT_texture_object",
    "GL_EXT_rescale_normal", "GL_EXT_separate_specular_color", "GL_EXT_texture_edge_clamp",
    "GL_SGIS_generate_mipmap", "GL_SGIS_texture_edge_clamp", "GL_ARB_texture_env_add", "GL_ARB_transpose_matrix",
    "GL_EXT_blend_func_separate", "GL_EXT_fog_coord", "GL_EXT_texture_env_add", "GL_ARB_window_pos",
    "GL_NV_fog_distance", "GL_EXT_stencil_wrap", "GL_EXT_blend_equation_separate", "GL_ARB_provoking_vertex",
    "GL_EXT_provoking_vertex",
)
_GETTERS[GL["GL_NUM_EXTENSIONS"]] = lambda s: (len(EXTENSIONS),)

# Implementation limits and the state of features fixedgl does not implement (their
# setters raise NotSupported): Mesa's values (llvmpipe, GL 4.5 compatibility profile).
CONSTANTS = {
    "GL_POINT_SIZE_RANGE": (1, 255), "GL_POINT_SIZE_GRANULARITY": (0.1,),
    "GL_LINE_WIDTH_RANGE": (1, 255), "GL_LINE_WIDTH_GRANULARITY": (0.1,),
    "GL_ALIASED_POINT_SIZE_RANGE": (1, 255), "GL_ALIASED_LINE_WIDTH_RANGE": (1, 255),
    "GL_MAX_VIEWPORT_DIMS": (MAX_VIEWPORT, MAX_VIEWPORT), "GL_MAX_CLIP_PLANES": (8,),
    "GL_SUBPIXEL_BITS": (8,), "GL_MAX_ATTRIB_STACK_DEPTH": (16,), "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH": (16,),
    "GL_MAX_NAME_STACK_DEPTH": (64,), "GL_MAX_EVAL_ORDER": (30,), "GL_MAX_PIXEL_MAP_TABLE": (256,),
    "GL_MAX_DRAW_BUFFERS": (8,), "GL_AUX_BUFFERS": (0,), "GL_STEREO": (0,), "GL_RGBA_MODE": (1,),
    "GL_INDEX_MODE": (0,), "GL_INDEX_BITS": (0,), "GL_SAMPLES": (0,), "GL_SAMPLE_BUFFERS": (0,),
    "GL_ACCUM_RED_BITS": (0,), "GL_ACCUM_GREEN_BITS": (0,), "GL_ACCUM_BLUE_BITS": (0,),
    "GL_ACCUM_ALPHA_BITS": (0,), "GL_ACCUM_CLEAR_VALUE": (0, 0, 0, 0),
    "GL_CURRENT_INDEX": (1,), "GL_CURRENT_RASTER_INDEX": (1,),
    "GL_CURRENT_SECONDARY_COLOR": (0, 0, 0, 1), "GL_INDEX_CLEAR_VALUE": (0,), "GL_INDEX_WRITEMASK": (-1,),
    "GL_RENDER_MODE": (GL["GL_RENDER"],), "GL_SELECTION_BUFFER_SIZE": (0,), "GL_FEEDBACK_BUFFER_SIZE": (0,),
    "GL_FEEDBACK_BUFFER_TYPE": (GL["GL_2D"],), "GL_NAME_STACK_DEPTH": (0,),
    "GL_MAP1_GRID_DOMAIN": (0, 1), "GL_MAP1_GRID_SEGMENTS": (1,),
    "GL_MAP2_GRID_DOMAIN": (0, 1, 0, 1), "GL_MAP2_GRID_SEGMENTS": (1, 1),
    "GL_MAP_COLOR": (0,), "GL_MAP_STENCIL": (0,), "GL_INDEX_SHIFT": (0,), "GL_INDEX_OFFSET": (0,),
    "GL_CURRENT_PROGRAM": (0,),
    "GL_POINT_SIZE_MIN": (0,), "GL_POINT_SIZE_MAX": (255,), "GL_POINT_FADE_THRESHOLD_SIZE": (1,),
    "GL_POINT_DISTANCE_ATTENUATION": (1, 0, 0), "GL_POINT_SPRITE_COORD_ORIGIN": (GL["GL_UPPER_LEFT"],),
    "GL_SAMPLE_COVERAGE_VALUE": (1,), "GL_SAMPLE_COVERAGE_INVERT": (0,),
    "GL_MAX_VERTEX_ATTRIBS": (16,), "GL_MAX_VARYING_FLOATS": (128,),
    "GL_MAX_VERTEX_UNIFORM_COMPONENTS": (16384,), "GL_MAX_FRAGMENT_UNIFORM_COMPONENTS": (16384,),
    # texture limits and the state of texture kinds fixedgl does not draw (3D, cube maps)
    "GL_MAX_3D_TEXTURE_SIZE": (2048,), "GL_MAX_CUBE_MAP_TEXTURE_SIZE": (16384,), "GL_MAX_TEXTURE_LOD_BIAS": (16,),
    "GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS": (192,), "GL_MAX_TEXTURE_COORDS": (8,),
    "GL_MAX_TEXTURE_IMAGE_UNITS": (32,), "GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS": (32,),
    "GL_TEXTURE_BINDING_3D": (0,), "GL_TEXTURE_BINDING_CUBE_MAP": (0,),
    "GL_CLIENT_ACTIVE_TEXTURE": (GL["GL_TEXTURE0"],),
    "GL_PACK_IMAGE_HEIGHT": (0,), "GL_PACK_SKIP_IMAGES": (0,), "GL_UNPACK_IMAGE_HEIGHT": (0,),
    "GL_UNPACK_SKIP_IMAGES": (0,),
    "GL_NUM_COMPRESSED_TEXTURE_FORMATS": (0,), "GL_COMPRESSED_TEXTURE_FORMATS": (),   # none: no compressed textures
}
CONSTANTS.update({f"GL_DRAW_BUFFER{i}": (0,) for i in range(1, 8)})
CONSTANTS.update({f"GL_{c}_{k}": (v,) for c in ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH")
                  for k, v in (("SCALE", 1), ("BIAS", 0))})
CONSTANTS.update({f"GL_PIXEL_MAP_{m}_SIZE": (1,) for m in (
    "I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A", "R_TO_R", "G_TO_G", "B_TO_B", "A_TO_A")})
for _n, _v in CONSTANTS.items():
    _GETTERS.setdefault(GL[_n], (lambda v: lambda s: v)(_v))
_GETTERS.update({p: (lambda p: lambda s: s.evaluators.get(p))(p) for p in ev.GETS})
_GETTERS.update({
    GL["GL_RENDER_MODE"]: lambda s: (s.selection.mode,),
    GL["GL_NAME_STACK_DEPTH"]: lambda s: (len(s.selection.names),),
    GL["GL_MAX_NAME_STACK_DEPTH"]: lambda s: (sl.MAX_NAME_STACK_DEPTH,),
    GL["GL_SELECTION_BUFFER_SIZE"]: lambda s: (s.selection.sel_size,),
    GL["GL_FEEDBACK_BUFFER_SIZE"]: lambda s: (s.selection.fb_size,),
    GL["GL_FEEDBACK_BUFFER_TYPE"]: lambda s: (s.selection.fb_type,),
})
