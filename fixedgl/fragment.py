"""Per-fragment state: blending, alpha and stencil tests, polygon offset, depth range,
logic op, user clip planes, fog and stipples, as Mesa keeps and validates them.

Each piece is either raster state the renderer sets on the GL (Renderer.apply_fragment)
or a term of the program key (fragment_key: the alpha function, which clip planes,
the fog mode); the values (reference, planes, fog parameters) are uniforms. Every
setter validates first and changes nothing on error; it returns the error code set.
"""
from typing import NamedTuple, Optional

import numpy as np

from . import matrices as mx
from .enums import GL
from .errors import Error

E_ENUM, E_VALUE = GL["GL_INVALID_ENUM"], GL["GL_INVALID_VALUE"]
f32 = np.float32

FUNCS = {GL[n] for n in ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER",
                         "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS")}
# Dual-source factors: Mesa accepts them (ARB_blend_func_extended); fixedgl does not draw them.
DUAL_SOURCE = {GL[n] for n in ("GL_SRC1_COLOR", "GL_SRC1_ALPHA", "GL_ONE_MINUS_SRC1_COLOR", "GL_ONE_MINUS_SRC1_ALPHA")}
BLEND_FACTORS = {GL[n] for n in (
    "GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
    "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_ALPHA_SATURATE", "GL_CONSTANT_COLOR",
    "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA")} | DUAL_SOURCE
BLEND_EQUATIONS = {GL[n] for n in ("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT",
                                   "GL_MIN", "GL_MAX")}
STENCIL_OPS = {GL[n] for n in ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR",
                               "GL_INVERT", "GL_INCR_WRAP", "GL_DECR_WRAP")}
LOGIC_OPS = set(range(GL["GL_CLEAR"], GL["GL_SET"] + 1))
FRONT, BACK, FRONT_AND_BACK = GL["GL_FRONT"], GL["GL_BACK"], GL["GL_FRONT_AND_BACK"]
NPLANES = 8                     # GL_MAX_CLIP_PLANES on llvmpipe
CLIP_PLANE0 = GL["GL_CLIP_PLANE0"]
LINEAR, EXP, EXP2 = GL["GL_LINEAR"], GL["GL_EXP"], GL["GL_EXP2"]
FOG_COORD, FRAGMENT_DEPTH = GL["GL_FOG_COORD"], GL["GL_FRAGMENT_DEPTH"]
# NV_fog_distance (Mesa exposes it): GL_FOG_DISTANCE_MODE_NV and its modes
FOG_DISTANCE_MODE, EYE_RADIAL, EYE_PLANE, EYE_PLANE_ABSOLUTE = (GL[n] for n in (
    "GL_FOG_DISTANCE_MODE_NV", "GL_EYE_RADIAL_NV", "GL_EYE_PLANE", "GL_EYE_PLANE_ABSOLUTE_NV"))
FOG_DISTANCES = {EYE_RADIAL: 1, EYE_PLANE: 2, EYE_PLANE_ABSOLUTE: 0}

_CAP_ALPHA, _CAP_FOG = GL["GL_ALPHA_TEST"], GL["GL_FOG"]
_ALWAYS = GL["GL_ALWAYS"]


def clamp01(v):
    v = float(v)
    return min(v, 1.0) if v > 0.0 else 0.0


class FragmentKey(NamedTuple):
    """The fragment part of the program key; None when no term is on."""
    alpha_func: int = 0         # GL_ALPHA_TEST's function, 0 when off (or GL_ALWAYS)
    clip_planes: int = 0        # bit i: GL_CLIP_PLANEi enabled
    fog: int = 0                # GL_LINEAR / GL_EXP / GL_EXP2 when GL_FOG is on
    fog_coord: bool = False     # GL_FOG_COORD_SRC is GL_FOG_COORD
    fog_distance: int = 0       # 0 |z_eye|, 1 radial, 2 signed z_eye (NV_fog_distance)
    smooth: int = 0             # smooth.py: 1 smooth lines, 2 smooth points drawn as quads
    line_stipple: bool = False  # stipple.py: sub-lines made on the CPU, positions given in window space
    polygon_stipple: bool = False   # GL_POLYGON_STIPPLE, for filled polygons: the pattern by window position
    window_z: bool = False      # offset.py: the window z of each vertex given (polygon offset of lines, points)


class Fragment:
    """One context's per-fragment state."""

    def __init__(self, state):
        self.state = state
        one, zero, add = GL["GL_ONE"], GL["GL_ZERO"], GL["GL_FUNC_ADD"]
        self.blend = (one, zero, one, zero)             # src rgb, dst rgb, src alpha, dst alpha
        self.blend_eq = (add, add)
        self.blend_color = (0.0, 0.0, 0.0, 0.0)
        self.alpha_func, self.alpha_ref = _ALWAYS, 0.0
        keep = GL["GL_KEEP"]
        self.stencil_func = [[_ALWAYS, 0, 0xFF], [_ALWAYS, 0, 0xFF]]     # front, back: func, ref, mask
        self.stencil_op = [[keep, keep, keep], [keep, keep, keep]]
        self.stencil_writemask = [0xFF, 0xFF]
        self.offset = (0.0, 0.0)                        # factor, units
        self.depth_range = (0.0, 1.0)
        self.logic_op = GL["GL_COPY"]
        self.planes = np.zeros((NPLANES, 4), f32)       # eye space
        self.serial = 0                                 # bumped when a plane changes
        self._clip = None                               # (projection, serial, clip-space planes)
        self.fog_mode, self.fog_density, self.fog_start, self.fog_end = EXP, 1.0, 0.0, 1.0
        self.fog_color = (0.0, 0.0, 0.0, 0.0)
        self.fog_index = 0.0
        self.fog_src = FRAGMENT_DEPTH
        self.fog_distance = EYE_PLANE_ABSOLUTE
        self.fog_coord = 0.0                            # the current fog coordinate
        self.line_stipple = (1, 0xFFFF)
        self.polygon_stipple = bytes([0xFF]) * 128

    # ---- setters ---------------------------------------------------------------

    def _set(self, attr, value):
        """Set raster state: flushes first (False inside glBegin/glEnd, error set)."""
        if getattr(self, attr) != value:
            if not self.state.changing(raster=True):
                return GL["GL_INVALID_OPERATION"]
            setattr(self, attr, value)

    def blend_func(self, src_rgb, dst_rgb, src_a, dst_a):
        if not {src_rgb, dst_rgb, src_a, dst_a} <= BLEND_FACTORS:
            return self.state.fail(E_ENUM)
        return self._set("blend", (src_rgb, dst_rgb, src_a, dst_a))

    def blend_equation(self, rgb, alpha):
        if rgb not in BLEND_EQUATIONS or alpha not in BLEND_EQUATIONS:
            return self.state.fail(E_ENUM)
        return self._set("blend_eq", (rgb, alpha))

    def set_blend_color(self, r, g, b, a):
        return self._set("blend_color", tuple(clamp01(v) for v in (r, g, b, a)))

    def set_alpha_func(self, func, ref):
        if func not in FUNCS:
            return self.state.fail(E_ENUM)
        return self._set("alpha_func", func) or self._set("alpha_ref", clamp01(ref))

    @staticmethod
    def _faces(face):
        return {FRONT: (0,), BACK: (1,), FRONT_AND_BACK: (0, 1)}.get(face)

    def stencil_func_separate(self, face, func, ref, mask):
        faces = self._faces(face)
        if faces is None or func not in FUNCS:
            return self.state.fail(E_ENUM)
        new = [list(f) for f in self.stencil_func]
        for i in faces:
            new[i] = [func, int(ref), int(mask) & 0xFFFFFFFF]
        return self._set("stencil_func", new)

    def stencil_op_separate(self, face, fail, zfail, zpass):
        faces = self._faces(face)
        if faces is None or not {fail, zfail, zpass} <= STENCIL_OPS:
            return self.state.fail(E_ENUM)
        new = [list(f) for f in self.stencil_op]
        for i in faces:
            new[i] = [fail, zfail, zpass]
        return self._set("stencil_op", new)

    def stencil_mask_separate(self, face, mask):
        faces = self._faces(face)
        if faces is None:
            return self.state.fail(E_ENUM)
        new = list(self.stencil_writemask)
        for i in faces:
            new[i] = int(mask) & 0xFFFFFFFF
        return self._set("stencil_writemask", new)

    def set_polygon_offset(self, factor, units):
        return self._set("offset", (float(f32(factor)), float(f32(units))))

    def set_depth_range(self, near, far):
        return self._set("depth_range", (clamp01(near), clamp01(far)))

    def set_logic_op(self, op):
        if op not in LOGIC_OPS:
            return self.state.fail(E_ENUM)
        return self._set("logic_op", op)

    def clip_plane(self, plane, eqn):
        """The plane times the inverse of the modelview current now (eye space), as Mesa."""
        i = plane - CLIP_PLANE0
        if not 0 <= i < NPLANES:
            return self.state.fail(E_ENUM)
        eqn = f32([float(v) for v in list(eqn)[:4]])
        if not self.state.changing(raster=True):
            return GL["GL_INVALID_OPERATION"]
        self.serial += 1
        self.planes[i] = mx.transform_vector(eqn, mx.mesa_inverse(self.state.modelview))

    def get_clip_plane(self, plane):
        i = plane - CLIP_PLANE0
        if not 0 <= i < NPLANES:
            self.state.fail(E_ENUM)
            return None
        return tuple(float(v) for v in self.planes[i])

    def fog(self, pname, values, ints=False):
        """glFog{f,i}[v]: values is a list (a scalar call passes [param, 0, 0, 0])."""
        s = self.state
        v = list(values)
        if pname == GL["GL_FOG_MODE"]:
            if int(v[0]) not in (LINEAR, EXP, EXP2):
                return s.fail(E_ENUM)
            return self._set("fog_mode", int(v[0]))
        if pname == GL["GL_FOG_DENSITY"]:
            if v[0] < 0:
                return s.fail(E_VALUE)
            return self._set("fog_density", float(f32(v[0])))
        if pname == GL["GL_FOG_START"]:
            return self._set("fog_start", float(f32(v[0])))
        if pname == GL["GL_FOG_END"]:
            return self._set("fog_end", float(f32(v[0])))
        if pname == GL["GL_FOG_INDEX"]:
            return self._set("fog_index", float(f32(v[0])))
        if pname == GL["GL_FOG_COLOR"]:
            c = [float(f32(x)) for x in (v + [0.0] * 4)[:4]]
            return self._set("fog_color", tuple(clamp01(x) for x in c))
        if pname == GL["GL_FOG_COORD_SRC"]:
            if int(v[0]) not in (FOG_COORD, FRAGMENT_DEPTH):
                return s.fail(E_ENUM)
            return self._set("fog_src", int(v[0]))
        if pname == FOG_DISTANCE_MODE:
            if int(v[0]) not in FOG_DISTANCES:
                return s.fail(E_ENUM)
            return self._set("fog_distance", int(v[0]))
        return s.fail(E_ENUM)

    def set_fog_coord(self, c):
        """glFogCoord: a vertex attribute. fixedgl holds one value per draw, so a change
        between glBegin and glEnd while fog takes the coordinate cannot be drawn."""
        c = float(c)
        if c == self.fog_coord:
            return
        s = self.state
        if s.rec.mode is not None or s.rec:
            if s.caps[_CAP_FOG] and self.fog_src == FOG_COORD and s.rec.mode is not None:
                raise Error("fixedgl does not draw glFogCoord changing between glBegin and glEnd "
                            "(per-vertex fog coordinates); set it before glBegin")
            if s.rec.mode is None:
                s.flush()
        self.fog_coord = c

    def set_line_stipple(self, factor, pattern):
        return self._set("line_stipple", (min(max(int(factor), 1), 256), int(pattern) & 0xFFFF))

    def stipple_rows(self):
        """The pattern as 32 rows (bottom first) of 32 bits, the leftmost pixel the
        most significant bit (glPolygonStipple's default unpacking)."""
        return np.frombuffer(self.polygon_stipple, ">u4").astype(np.uint32)

    def set_polygon_stipple(self, mask, store=None):
        """glPolygonStipple: a 32 x 32 bitmap unpacked as Mesa's _mesa_unpack_bitmap
        (store: the unpack state; rows padded to its alignment, row length and skips in
        bits, GL_UNPACK_LSB_FIRST)."""
        return self._set("polygon_stipple", unpack_bitmap32(mask, store))

    def get_polygon_stipple(self, store=None):
        """glGetPolygonStipple's 128 bytes, packed by the pack state (GL_PACK_LSB_FIRST;
        a layout larger than 128 bytes is not written here: it raises)."""
        if store is not None and (store.row_length not in (0, 32) or store.skip_rows or store.skip_pixels
                                  or store.alignment > 4):
            raise Error("fixedgl does not pack glGetPolygonStipple with GL_PACK_ROW_LENGTH, "
                        "GL_PACK_SKIP_* or GL_PACK_ALIGNMENT 8 (the image would be larger than 128 bytes)")
        data = np.frombuffer(self.polygon_stipple, np.uint8)
        if store is not None and store.lsb_first:
            data = np.packbits(np.unpackbits(data, bitorder="big"), bitorder="little")
        return data.copy()

    # ---- key and uniforms ---------------------------------------------------------

    def key(self) -> Optional[FragmentKey]:
        s = self.state
        caps = s.caps
        alpha = self.alpha_func if caps[_CAP_ALPHA] and self.alpha_func != _ALWAYS else 0
        planes = 0
        for i in range(NPLANES):
            if caps[CLIP_PLANE0 + i]:
                planes |= 1 << i
        fog = self.fog_mode if caps[_CAP_FOG] else 0
        if not (alpha or planes or fog):
            return None
        return FragmentKey(alpha, planes, fog, bool(fog) and self.fog_src == FOG_COORD,
                           FOG_DISTANCES[self.fog_distance] if fog else 0)

    def fog_params(self):
        """Mesa's STATE_FOG_PARAMS_OPTIMIZED: (-1/(end-start), end/(end-start),
        density/ln 2, density/sqrt(ln 2)), in float32."""
        e, st, d = f32(self.fog_end), f32(self.fog_start), f32(self.fog_density)
        a = f32(1.0) if e == st else f32(-1.0) / (e - st)
        return (float(a), float(e * -a), float(d * f32(1.4426950408889634)),
                float(d * f32(1.2011224087864498)))

    def uniforms(self, prog, key):
        if key is None:
            return
        if key.alpha_func and "u_alpha_ref" in prog:
            prog["u_alpha_ref"].value = alpha_ref8(self.alpha_ref)
        if key.clip_planes and "u_clip" in prog:
            u = prog["u_clip"]      # as long as its highest used index
            u.write(self.clip_planes()[:u.array_length].tobytes())
        if key.fog:
            if "u_fog" in prog:
                prog["u_fog"].value = self.fog_params()
            if "u_fog_color" in prog:
                prog["u_fog_color"].value = self.fog_color
            if "u_fog_coord" in prog:
                prog["u_fog_coord"].value = self.fog_coord
        if key.polygon_stipple and "u_pstipple" in prog:
            prog["u_pstipple"].write(self.stipple_rows().tobytes())
            r = self.state.renderer      # the framebuffer's stored order: window y from the bottom
            if "u_pstipple_h" in prog:
                prog["u_pstipple_h"].value = int(r.height) if r.top_first else 0
        if key.fog and "u_mv_rows" in prog:
            u = prog["u_mv_rows"]
            u.write(np.ascontiguousarray(self.state.modelview[:u.array_length], f32).tobytes())

    def clip_planes(self):
        """The planes in clip space, as Mesa's _ClipUserPlane: each eye plane times the
        inverse of the projection (the draw module tests them against clip coordinates)."""
        proj = self.state.projection
        if self._clip is None or self._clip[0] is not proj or self._clip[1] != self.serial:
            inv = mx.mesa_inverse(proj)
            out = np.zeros((NPLANES, 4), f32)
            for i in range(NPLANES):
                out[i] = mx.transform_vector(self.planes[i], inv)
            self._clip = (proj, self.serial, out)
        return self._clip[2]

    # ---- raster state -----------------------------------------------------------

    def apply(self, gl, caps):
        """Set the GL's per-fragment raster state (Renderer.apply calls it)."""
        cap = _caps(gl)
        on = caps[GL["GL_BLEND"]]
        cap(GL["GL_BLEND"], on)
        if on and DUAL_SOURCE & set(self.blend):
            raise Error("fixedgl does not draw dual-source blend factors (GL_SRC1_COLOR, GL_SRC1_ALPHA)")
        gl.BlendFuncSeparate(*self.blend)
        gl.BlendEquationSeparate(*self.blend_eq)
        gl.BlendColor(*self.blend_color)
        cap(GL["GL_STENCIL_TEST"], caps[GL["GL_STENCIL_TEST"]])
        for face, i in ((FRONT, 0), (BACK, 1)):
            f, r, m = self.stencil_func[i]
            gl.StencilFuncSeparate(face, f, r, m)
            gl.StencilOpSeparate(face, *self.stencil_op[i])
            gl.StencilMaskSeparate(face, self.stencil_writemask[i])
        gl.PolygonOffset(*self.offset)
        cap(GL["GL_POLYGON_OFFSET_FILL"], caps[GL["GL_POLYGON_OFFSET_FILL"]])
        cap(GL["GL_POLYGON_OFFSET_LINE"], caps[GL["GL_POLYGON_OFFSET_LINE"]])
        cap(GL["GL_POLYGON_OFFSET_POINT"], caps[GL["GL_POLYGON_OFFSET_POINT"]])
        gl.DepthRange(*self.depth_range)
        cap(GL["GL_COLOR_LOGIC_OP"], caps[GL["GL_COLOR_LOGIC_OP"]])
        gl.LogicOp(self.logic_op)
        cap(GL["GL_DITHER"], caps[GL["GL_DITHER"]])
        for i in range(NPLANES):
            cap(CLIP_PLANE0 + i, caps[CLIP_PLANE0 + i])    # GL_CLIP_DISTANCEi has the same value

    def outside_planes(self, clip):
        """Per vertex (clip coordinates, n x 4): outside an enabled user plane, as Mesa's
        draw clipper tests them along with the frustum's planes."""
        out = np.zeros(len(clip), bool)
        planes = self.clip_planes()
        for i in range(NPLANES):
            if self.state.caps[CLIP_PLANE0 + i]:
                p = planes[i]
                with np.errstate(all="ignore"):
                    d = clip[:, 0] * p[0] + clip[:, 1] * p[1] + clip[:, 2] * p[2] + clip[:, 3] * p[3]
                out |= d < 0
        return out


def unpack_bitmap32(mask, store=None):
    """32 rows of 32 bits (4 bytes each, leftmost pixel in the first byte's top bit) from
    a client bitmap laid out as the unpack state says."""
    raw = np.frombuffer(bytes(bytearray(np.asarray(mask, np.uint8).reshape(-1).tobytes()
                                        if isinstance(mask, np.ndarray) else mask)), np.uint8)
    align = store.alignment if store is not None else 4
    length = (store.row_length or 32) if store is not None else 32
    skip_rows = store.skip_rows if store is not None else 0
    skip_pixels = store.skip_pixels if store is not None else 0
    lsb = bool(store.lsb_first) if store is not None else False
    stride = (length + 7) // 8
    if stride % align:
        stride += align - stride % align
    rows = []
    for r in range(32):
        at = (skip_rows + r) * stride + skip_pixels // 8
        chunk = raw[at:at + 5]
        if at + (skip_pixels % 8 + 32 + 7) // 8 > len(raw):
            raise ValueError(f"glPolygonStipple: the bitmap needs more than the {len(raw)} bytes given")
        bits = np.unpackbits(chunk, bitorder="little" if lsb else "big")
        off = skip_pixels % 8
        rows.append(np.packbits(bits[off:off + 32], bitorder="big"))
    return bytes(np.concatenate(rows))


def alpha_ref8(ref):
    """The alpha reference as llvmpipe compares it: in the 8-bit colour buffer's
    precision, float32 times 255 rounded to nearest even."""
    return float(np.rint(f32(ref) * f32(255)))


def _caps(gl):
    def cap(c, on):
        (gl.Enable if on else gl.Disable)(c)
    return cap


def enabled_planes(state):
    return any(state.caps[CLIP_PLANE0 + i] for i in range(NPLANES))


def stencil_ref(state, i):
    """GL_STENCIL_REF as Mesa answers it: clamped to the stencil buffer's range."""
    top = (1 << state.bits["stencil"]) - 1
    return min(max(state.frag.stencil_func[i][0 + 1], 0), top)


# glGet values by pname: lambda state -> tuple of numbers.
def _f(attr, k=None):
    if k is None:
        return lambda s: tuple(getattr(s.frag, attr)) if isinstance(getattr(s.frag, attr), tuple) \
            else (getattr(s.frag, attr),)
    return lambda s: (getattr(s.frag, attr)[k],)


GETTERS = {
    GL["GL_BLEND_SRC"]: lambda s: (s.frag.blend[0],),
    GL["GL_BLEND_DST"]: lambda s: (s.frag.blend[1],),
    GL["GL_BLEND_SRC_RGB"]: lambda s: (s.frag.blend[0],),
    GL["GL_BLEND_DST_RGB"]: lambda s: (s.frag.blend[1],),
    GL["GL_BLEND_SRC_ALPHA"]: lambda s: (s.frag.blend[2],),
    GL["GL_BLEND_DST_ALPHA"]: lambda s: (s.frag.blend[3],),
    GL["GL_BLEND_EQUATION_RGB"]: lambda s: (s.frag.blend_eq[0],),
    GL["GL_BLEND_EQUATION_ALPHA"]: lambda s: (s.frag.blend_eq[1],),
    GL["GL_BLEND_COLOR"]: lambda s: s.frag.blend_color,
    GL["GL_ALPHA_TEST_FUNC"]: lambda s: (s.frag.alpha_func,),
    GL["GL_ALPHA_TEST_REF"]: lambda s: (s.frag.alpha_ref,),
    GL["GL_STENCIL_FUNC"]: lambda s: (s.frag.stencil_func[0][0],),
    GL["GL_STENCIL_REF"]: lambda s: (stencil_ref(s, 0),),
    GL["GL_STENCIL_VALUE_MASK"]: lambda s: (s.frag.stencil_func[0][2],),
    GL["GL_STENCIL_FAIL"]: lambda s: (s.frag.stencil_op[0][0],),
    GL["GL_STENCIL_PASS_DEPTH_FAIL"]: lambda s: (s.frag.stencil_op[0][1],),
    GL["GL_STENCIL_PASS_DEPTH_PASS"]: lambda s: (s.frag.stencil_op[0][2],),
    GL["GL_STENCIL_WRITEMASK"]: lambda s: (s.frag.stencil_writemask[0],),
    GL["GL_STENCIL_BACK_FUNC"]: lambda s: (s.frag.stencil_func[1][0],),
    GL["GL_STENCIL_BACK_REF"]: lambda s: (stencil_ref(s, 1),),
    GL["GL_STENCIL_BACK_VALUE_MASK"]: lambda s: (s.frag.stencil_func[1][2],),
    GL["GL_STENCIL_BACK_FAIL"]: lambda s: (s.frag.stencil_op[1][0],),
    GL["GL_STENCIL_BACK_PASS_DEPTH_FAIL"]: lambda s: (s.frag.stencil_op[1][1],),
    GL["GL_STENCIL_BACK_PASS_DEPTH_PASS"]: lambda s: (s.frag.stencil_op[1][2],),
    GL["GL_STENCIL_BACK_WRITEMASK"]: lambda s: (s.frag.stencil_writemask[1],),
    GL["GL_STENCIL_CLEAR_VALUE"]: lambda s: (s.clear_stencil,),
    GL["GL_POLYGON_OFFSET_FACTOR"]: lambda s: (s.frag.offset[0],),
    GL["GL_POLYGON_OFFSET_UNITS"]: lambda s: (s.frag.offset[1],),
    GL["GL_DEPTH_RANGE"]: lambda s: s.frag.depth_range,
    GL["GL_LOGIC_OP_MODE"]: lambda s: (s.frag.logic_op,),
    GL["GL_MAX_CLIP_PLANES"]: lambda s: (NPLANES,),
    GL["GL_FOG_MODE"]: lambda s: (s.frag.fog_mode,),
    GL["GL_FOG_DENSITY"]: lambda s: (s.frag.fog_density,),
    GL["GL_FOG_START"]: lambda s: (s.frag.fog_start,),
    GL["GL_FOG_END"]: lambda s: (s.frag.fog_end,),
    GL["GL_FOG_INDEX"]: lambda s: (s.frag.fog_index,),
    GL["GL_FOG_COLOR"]: lambda s: s.frag.fog_color,
    GL["GL_FOG_COORD_SRC"]: lambda s: (s.frag.fog_src,),
    GL["GL_CURRENT_FOG_COORD"]: lambda s: (s.frag.fog_coord,),
    FOG_DISTANCE_MODE: lambda s: (s.frag.fog_distance,),
    GL["GL_LINE_STIPPLE_PATTERN"]: lambda s: (s.frag.line_stipple[1],),
    GL["GL_LINE_STIPPLE_REPEAT"]: lambda s: (s.frag.line_stipple[0],),
}
# glGetIntegerv: colours and the alpha reference map [0, 1] to the integer range (FLOAT_TO_INT)
INT_NORMALIZED = {GL["GL_BLEND_COLOR"], GL["GL_ALPHA_TEST_REF"], GL["GL_FOG_COLOR"]}
# GLuint masks: glGetIntegerv clamps them to INT_MAX
UINT_CLAMPED = {GL["GL_STENCIL_VALUE_MASK"], GL["GL_STENCIL_WRITEMASK"],
                GL["GL_STENCIL_BACK_VALUE_MASK"], GL["GL_STENCIL_BACK_WRITEMASK"]}
# Capabilities glEnable accepts that this module adds, with their defaults.
CAPS = {GL["GL_COLOR_LOGIC_OP"]: False, **{CLIP_PLANE0 + i: False for i in range(NPLANES)}}


_POINT, _LINE, _FILL = GL["GL_POINT"], GL["GL_LINE"], GL["GL_FILL"]
# What fixedgl does not draw yet, by what it affects: (capability, rasterized as, feature).
# (GL_POLYGON_SMOOTH is not here: llvmpipe draws the same pixels with it on or off.)
_NOT_DRAWN = [
    # smooth lines are drawn (smooth.py), but not yet those of GL_LINE polygons: a shared
    # edge is drawn twice (once each way); under the depth test with blending, which of its
    # pixels pass the second time turns on last-bit depth differences, and there fixedgl's
    # pixels differ from Mesa's (1.6% of a wire sphere, by up to 52 levels)
    (GL["GL_LINE_SMOOTH"], "polygon lines", "smooth lines of GL_LINE polygons (GL_LINE_SMOOTH)"),
    (GL["GL_LINE_STIPPLE"], "polygon lines", "line stipple of GL_LINE polygons (GL_LINE_STIPPLE)"),
]


_NOT_DRAWN_CAPS = tuple(c for c, _, _ in _NOT_DRAWN)


def check_drawable(state, classes, modes):
    """Raise fixedgl.Error naming a per-fragment feature the draw needs and fixedgl does
    not draw (nothing is accepted silently). classes: drawing classes (0 points, 1 lines,
    2 triangles); modes: the (front, back) polygon modes as rasterized."""
    caps = state.caps
    if caps[GL["GL_LINE_STIPPLE"]] and caps[GL["GL_LINE_SMOOTH"]] and classes & {1, 2}:
        raise Error("fixedgl does not draw smooth stippled lines (GL_LINE_SMOOTH with GL_LINE_STIPPLE) "
                    "yet; glDisable one of them to draw")
    if 2 in classes and modes[0] != modes[1] and (
            (caps[GL["GL_POLYGON_OFFSET_LINE"]] and _LINE in modes)
            or (caps[GL["GL_POLYGON_OFFSET_POINT"]] and _POINT in modes)):
        raise Error("fixedgl does not draw polygon offset (GL_POLYGON_OFFSET_LINE / GL_POLYGON_OFFSET_POINT) "
                    "with different front and back polygon modes yet (Mesa decides it by a draw's first "
                    "triangle); glDisable it to draw without")
    if not any(caps[c] for c, _, _ in _NOT_DRAWN):
        return
    kinds = set()
    if 0 in classes:
        kinds.add("points")
    if 1 in classes:
        kinds.add("lines")
    if 2 in classes:
        for m in modes:
            kinds.add({_POINT: "polygon points", _LINE: "polygon lines", _FILL: "fill"}[m])
    if "polygon points" in kinds:
        kinds.add("points")
    if "polygon lines" in kinds:
        kinds.add("lines")
    for cap, what, name in _NOT_DRAWN:
        if caps[cap] and what in kinds:
            raise Error(f"fixedgl does not draw {name} yet; glDisable it to draw without")
