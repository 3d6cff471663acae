"""Texture objects, the texture environment, texgen and pixel unpacking, as Mesa's
compatibility profile keeps them (main/texobj.c, teximage.c, texparam.c, texenv.c,
texgen.c).

Each texture object holds a GL texture of the 3.3 core context: luminance,
alpha and intensity images are stored as R8 / RG8 with a swizzle (L -> rrr1,
LA -> rrrg, A -> 000r, I -> rrrr); the base format still picks the env formula.
GL_CLAMP becomes GL_CLAMP_TO_BORDER with the coordinate clamped to [0, 1] in the
shader (llvmpipe's PIPE_TEX_WRAP_CLAMP does that), a 1D texture a 2D one of height 1
sampled on its row's centre. Calls validate first and change nothing on error.
"""
import ctypes
from typing import NamedTuple

import numpy as np

from .enums import GL, GL_NAMES
from .errors import Error
from . import matrices as mx
from . import pixels as px

E_ENUM, E_VALUE, E_OP = GL["GL_INVALID_ENUM"], GL["GL_INVALID_VALUE"], GL["GL_INVALID_OPERATION"]
T1D, T2D = GL["GL_TEXTURE_1D"], GL["GL_TEXTURE_2D"]
MAX_SIZE, MAX_LEVELS = 16384, 15         # llvmpipe's GL_MAX_TEXTURE_SIZE and levels
NUNITS = 1

ALPHA, LUM, LUM_A, INTENSITY = GL["GL_ALPHA"], GL["GL_LUMINANCE"], GL["GL_LUMINANCE_ALPHA"], GL["GL_INTENSITY"]
RGB, RGBA = GL["GL_RGB"], GL["GL_RGBA"]
# internal format -> base format
INTERNAL = {1: LUM, 2: LUM_A, 3: RGB, 4: RGBA, ALPHA: ALPHA, LUM: LUM, LUM_A: LUM_A, INTENSITY: INTENSITY,
            RGB: RGB, RGBA: RGBA, GL["GL_RGB8"]: RGB, GL["GL_RGBA8"]: RGBA, GL["GL_ALPHA8"]: ALPHA,
            GL["GL_LUMINANCE8"]: LUM, GL["GL_LUMINANCE8_ALPHA8"]: LUM_A, GL["GL_INTENSITY8"]: INTENSITY}
# base format -> (core internal format, core format, swizzle, the RGBA channels stored)
_ZERO, _ONE = 0, 1
_R, _G, _B, _A = GL["GL_RED"], GL["GL_GREEN"], GL["GL_BLUE"], GL["GL_ALPHA"]
STORAGE = {
    LUM: (GL["GL_R8"], _R, (_R, _R, _R, _ONE), (0,)),
    LUM_A: (GL["GL_RG8"], GL["GL_RG"], (_R, _R, _R, _G), (0, 3)),
    ALPHA: (GL["GL_R8"], _R, (_ZERO, _ZERO, _ZERO, _R), (3,)),
    INTENSITY: (GL["GL_R8"], _R, (_R, _R, _R, _R), (0,)),
    RGB: (GL["GL_RGB8"], RGB, (_R, _G, _B, _ONE), (0, 1, 2)),
    RGBA: (GL["GL_RGBA8"], RGBA, (_R, _G, _B, _A), (0, 1, 2, 3)),
}
# client format -> its channels as indices of RGBA ("L": luminance), for glGetTexImage
FORMATS = {RGB: (0, 1, 2), RGBA: (0, 1, 2, 3), GL["GL_BGR"]: (2, 1, 0), GL["GL_BGRA"]: (2, 1, 0, 3),
           LUM: ("L",), LUM_A: ("L", 3), ALPHA: (3,), GL["GL_RED"]: (0,), GL["GL_GREEN"]: (1,),
           GL["GL_BLUE"]: (2,)}
UBYTE, FLOAT = GL["GL_UNSIGNED_BYTE"], GL["GL_FLOAT"]
# types pixels.py converts (every plain type, the 16- and 32-bit packed ones), and the
# packed types GL takes that fixedgl does not convert (it raises fixedgl.Error naming them)
TYPES = set(px.TYPE_DTYPES) | set(px.PACKED_TYPES)
OTHER_TYPES = {GL["GL_UNSIGNED_BYTE_3_3_2"], GL["GL_UNSIGNED_BYTE_2_3_3_REV"],
               GL["GL_UNSIGNED_INT_10_10_10_2"], GL["GL_UNSIGNED_INT_2_10_10_10_REV"]}

NEAREST, LINEAR = GL["GL_NEAREST"], GL["GL_LINEAR"]
MIN_FILTERS = {NEAREST, LINEAR, GL["GL_NEAREST_MIPMAP_NEAREST"], GL["GL_LINEAR_MIPMAP_NEAREST"],
               GL["GL_NEAREST_MIPMAP_LINEAR"], GL["GL_LINEAR_MIPMAP_LINEAR"]}
CLAMP, CLAMP_TO_BORDER = GL["GL_CLAMP"], GL["GL_CLAMP_TO_BORDER"]
WRAPS = {GL["GL_REPEAT"], CLAMP, GL["GL_CLAMP_TO_EDGE"], CLAMP_TO_BORDER, GL["GL_MIRRORED_REPEAT"]}
P = {n: GL["GL_TEXTURE_" + n] for n in ("MIN_FILTER", "MAG_FILTER", "WRAP_S", "WRAP_T", "BORDER_COLOR",
                                         "MIN_LOD", "MAX_LOD", "BASE_LEVEL", "MAX_LEVEL", "PRIORITY",
                                         "RESIDENT")}
GENERATE_MIPMAP = GL["GL_GENERATE_MIPMAP"]
# integer parameters, which a float form rounds as Mesa's _mesa_texture_parameterf
_ROUNDED = {P["MIN_FILTER"], P["MAG_FILTER"], P["WRAP_S"], P["WRAP_T"], P["BASE_LEVEL"], P["MAX_LEVEL"],
            GENERATE_MIPMAP}

ENV_MODES = {GL["GL_MODULATE"], GL["GL_REPLACE"], GL["GL_DECAL"], GL["GL_BLEND"], GL["GL_ADD"]}
COMBINE = GL["GL_COMBINE"]
COORDS = (GL["GL_S"], GL["GL_T"], GL["GL_R"], GL["GL_Q"])
GEN_CAPS = (GL["GL_TEXTURE_GEN_S"], GL["GL_TEXTURE_GEN_T"], GL["GL_TEXTURE_GEN_R"], GL["GL_TEXTURE_GEN_Q"])
OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP = GL["GL_OBJECT_LINEAR"], GL["GL_EYE_LINEAR"], GL["GL_SPHERE_MAP"]
NORMAL_MAP, REFLECTION_MAP = GL["GL_NORMAL_MAP"], GL["GL_REFLECTION_MAP"]
# modes each coordinate takes (Mesa's texgen.c)
GEN_MODES = {0: {OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, NORMAL_MAP, REFLECTION_MAP},
             1: {OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, NORMAL_MAP, REFLECTION_MAP},
             2: {OBJECT_LINEAR, EYE_LINEAR, NORMAL_MAP, REFLECTION_MAP},
             3: {OBJECT_LINEAR, EYE_LINEAR}}


def _as_int(v, rounding):
    """A float parameter as Mesa makes it a GLint: rounded to the nearest, halves away
    from zero, in float32 and clamped (rounding), or cast (out of range or NaN as x86's
    conversion gives them)."""
    f = np.float32(v)
    if rounding:
        if f > 0:
            return 2147483647 if f > 2147483648.0 else int(f + np.float32(0.5))
        if f < -2147483648.0:
            return -2147483648
        f = f - np.float32(0.5)
    return int(f) if -2147483648.0 <= f < 2147483648.0 else -2147483648

class Unpacked(NamedTuple):
    """Client pixels already read with the unpack state (pixels.unpack's array): what a
    display list keeps of glTexImage's data, read when the list was compiled."""
    values: np.ndarray


# ---- raw GL ------------------------------------------------------------------

_SIG = {"glGenTextures": "ip", "glDeleteTextures": "ip", "glBindTexture": "ei", "glActiveTexture": "e",
        "glTexImage2D": "eiiiiieep", "glTexSubImage2D": "eiiiiieep", "glTexParameteri": "eei",
        "glTexParameterf": "eef", "glTexParameteriv": "eep", "glTexParameterfv": "eep",
        "glGenerateMipmap": "e", "glPixelStorei": "ei", "glGetTexImage": "eieep"}
_T = {"e": ctypes.c_uint, "i": ctypes.c_int, "f": ctypes.c_float, "p": ctypes.c_void_p}


class _Raw:
    def __init__(self, load):
        for name, sig in _SIG.items():
            setattr(self, name[2:], ctypes.CFUNCTYPE(None, *(_T[c] for c in sig))(load(name)))


_raw = {}
_kept = []


def _ptr(ctype, values):
    """The address of a C array of the values (kept alive until the next call)."""
    arr = (ctype * len(values))(*values)
    _kept[:] = [arr]
    return ctypes.addressof(arr)


def raw(ctx):
    """The texture entry points of a moderngl context."""
    r = _raw.get(id(ctx))
    if r is None:
        r = _raw[id(ctx)] = _Raw(ctx.mglo._context.load)
    return r


# ---- objects -------------------------------------------------------------------

class Level(NamedTuple):
    width: int
    height: int
    internal: int       # as the caller gave it (Mesa returns it so)
    base: int


class Texture:
    """A texture object: its images' sizes and formats, parameters, and the GL texture."""

    def __init__(self, name, target=0):
        self.name = name
        self.target = target            # 0 until first bound
        self.levels = {}                # level -> Level
        self.min_filter = GL["GL_NEAREST_MIPMAP_LINEAR"]
        self.mag_filter = LINEAR
        self.wrap = [GL["GL_REPEAT"], GL["GL_REPEAT"]]
        self.border = (0.0, 0.0, 0.0, 0.0)
        self.min_lod, self.max_lod = -1000.0, 1000.0
        self.base_level, self.max_level = 0, 1000
        self.priority = 1.0
        self.generate_mipmap = False
        self.gl = None                  # the GL texture's name, made when first drawn or filled
        self.dirty = True               # parameters to send
        self.storage = None             # the base format the GL texture's swizzle is set for

    @property
    def base(self):
        lv = self.levels.get(self.base_level)
        return lv.base if lv is not None else RGBA

    def complete(self, dims):
        """Mesa's completeness test (_mesa_test_texobj_completeness): a base image no
        larger than max_level allows, and with a mipmap min filter every level below it
        down to 1 x 1 (or max_level), each at its size and in the base's internal format."""
        first = self.levels.get(self.base_level)
        if first is None or first.width <= 0 or first.height <= 0 or self.base_level > self.max_level:
            return False
        if self.min_filter in (NEAREST, LINEAR):
            return True
        w, h = first.width, (first.height if dims == 2 else 1)
        last = min(self.max_level, self.base_level + max(w, h).bit_length() - 1)
        for k, level in enumerate(range(self.base_level + 1, last + 1), 1):
            lv = self.levels.get(level)
            if lv is None or lv.width != max(1, w >> k) or (dims == 2 and lv.height != max(1, h >> k)) \
                    or lv.internal != first.internal:
                return False
        return True


class Unit:
    """One texture unit's environment and texgen state."""

    def __init__(self):
        self.env_mode = GL["GL_MODULATE"]
        self.env_color = (0.0, 0.0, 0.0, 0.0)
        self.gen_mode = [EYE_LINEAR] * 4
        self.object_plane = [np.array(v, np.float32) for v in np.eye(4)]
        self.eye_plane = [np.array(v, np.float32) for v in np.eye(4)]


_NEAREST_MIN = {NEAREST, GL["GL_NEAREST_MIPMAP_NEAREST"], GL["GL_NEAREST_MIPMAP_LINEAR"]}


def clamp_blends(tex):
    """Whether GL_CLAMP can blend in the border: some filter is linear (where the other
    is nearest, _clamp_top keeps it off the border)."""
    return not (tex.mag_filter == NEAREST and tex.min_filter in _NEAREST_MIN)


def _clamp_top(tex):
    """GL_CLAMP's upper bound on (s, t) in the shader: 1, or where one filter is nearest
    and the other linear, a 512th of a texel below 1, so the nearest filter reads the
    edge texel at coordinates past 1 (llvmpipe clamps its texel index) while the linear
    one still blends the border in (its weight changes by 1/512)."""
    nearest = (tex.mag_filter == NEAREST, tex.min_filter in _NEAREST_MIN)
    if nearest[0] == nearest[1]:
        return (1.0, 1.0)
    lv = tex.levels.get(tex.base_level)
    w, h = (lv.width, lv.height) if lv is not None else (1, 1)
    return tuple(1.0 - 1.0 / (512.0 * max(n, 1)) for n in (w, h))


def _clamp4(v):
    return tuple(min(max(float(x), 0.0), 1.0) if x == x else 0.0 for x in v)


class Textures:
    """A context's texture state: objects by name, bindings, units, pixel store."""

    def __init__(self, state):
        self.state = state
        self.objects = {}                   # name -> Texture (bound at least once, or generated)
        self.generated = set()
        self.defaults = {T1D: Texture(0, T1D), T2D: Texture(0, T2D)}
        self.bound = {T1D: self.defaults[T1D], T2D: self.defaults[T2D]}
        self.unit = Unit()
        self.store = px.PixelStore()        # glPixelStore's state, both sides
        self.serial = 0                     # bumped by each change to what the key reads

    @property
    def ctx(self):
        """The moderngl context (None without a renderer: images are then not kept)."""
        r = self.state.renderer
        return r.ctx if r is not None else None

    # -- objects --

    def gen(self, n):
        if n < 0:
            return self.state.fail(E_VALUE), []
        names, k = [], 1
        while len(names) < n:
            if k not in self.objects and k not in self.generated:
                names.append(k)
            k += 1
        self.generated.update(names)
        return None, names

    def bind(self, target, name):
        s = self.state
        if target not in self.bound:
            return s.fail(E_ENUM)
        name = int(name)
        if name == 0:
            tex = self.defaults[target]
        else:
            tex = self.objects.get(name)
            if tex is not None and tex.target not in (0, target):
                return s.fail(E_OP)
        if tex is self.bound[target]:
            return None
        if not s.changing():
            return E_OP
        if tex is None:
            tex = self.objects[name] = Texture(name, target)
            self.generated.discard(name)
        tex.target = target
        self.bound[target] = tex
        self.serial += 1

    def delete(self, names):
        s = self.state
        names = [int(x) for x in names]
        if any(x < 0 for x in names):
            return s.fail(E_VALUE)
        for name in names:
            self.generated.discard(name)
            tex = self.objects.pop(name, None)
            if tex is None:
                continue
            s.flush()
            for target, b in self.bound.items():
                if b is tex:
                    self.bound[target] = self.defaults[target]
                    self.serial += 1
            if tex.gl is not None and self.ctx is not None:
                raw(self.ctx).DeleteTextures(1, _ptr(ctypes.c_uint, [tex.gl]))

    def is_resident(self, names):
        """glAreTexturesResident: True (every texture is resident, as in Mesa) or False
        with GL_INVALID_VALUE for a name no texture has."""
        for name in names:
            if name == 0 or (name not in self.objects and name not in self.generated):
                self.state.fail(E_VALUE)
                return False
        return True

    def prioritize(self, names, priorities):
        """glPrioritizeTextures: kept for GL_TEXTURE_PRIORITY; unknown names are skipped."""
        for name, p in zip(names, priorities):
            tex = self.objects.get(name)
            if tex is None and name in self.generated:      # Mesa made the object at glGenTextures
                tex = self.objects[name] = Texture(name)
                self.generated.discard(name)
            if tex is not None:
                tex.priority = min(max(float(p), 0.0), 1.0)

    def is_texture(self, name):
        tex = self.objects.get(int(name))
        return tex is not None and tex.target != 0

    # -- images --

    def _target(self, target, dims):
        ok = {1: (T1D,), 2: (T2D,)}[dims]
        if target not in ok:
            return None
        return self.bound[target]

    def _image_target(self, dims, target, level, width, height, fmt, typ):
        """(texture, 0), or (None, the error) for glTex{Sub}Image's common checks, in Mesa's order."""
        tex = self._target(target, dims)
        if tex is None:
            return None, E_ENUM
        if level < 0 or level >= MAX_LEVELS or width < 0 or height < 0:
            return None, E_VALUE
        e = self._check_format(fmt, typ)
        return (None, e) if e else (tex, 0)

    def tex_image(self, dims, target, level, internal, width, height, border, fmt, typ, data):
        s = self.state
        if border not in (0, 1) and self._target(target, dims) is not None and 0 <= level < MAX_LEVELS:
            return s.fail(E_VALUE)
        tex, e = self._image_target(dims, target, level, width, height, fmt, typ)
        if e:
            return s.fail(e)
        base = INTERNAL.get(internal)
        if base is None:
            return s.fail(E_VALUE)
        maxsize = MAX_SIZE >> level
        if width > maxsize or height > maxsize:
            return s.fail(E_VALUE)
        if border:
            raise Error("texture borders (border = 1) are not drawn by fixedgl")
        pixels = self._pixels(data, width, height, fmt, typ, base)
        if not s.changing():
            return E_OP
        tex.levels[level] = Level(width, height, internal, base)
        self._upload(tex, level, width, height, base, pixels, full=True)
        self.serial += 1

    def tex_sub_image(self, dims, target, level, x, y, width, height, fmt, typ, data):
        s = self.state
        tex, e = self._image_target(dims, target, level, width, height, fmt, typ)
        if e:
            return s.fail(e)
        lv = tex.levels.get(level)
        if lv is None:
            return s.fail(E_OP)
        if x < 0 or y < 0 or x + width > lv.width or y + height > lv.height:
            return s.fail(E_VALUE)
        pixels = self._pixels(data, width, height, fmt, typ, lv.base)
        if not s.changing():
            return E_OP
        if width and height:
            self._upload(tex, level, width, height, lv.base, pixels, offset=(x, y))

    def copy_image(self, target, level, internal, x, y, width, height, border, sub=None, dims=2):
        """glCopyTexImage{1,2}D, or glCopyTexSubImage{1,2}D when sub = (xoffset, yoffset)."""
        s = self.state
        tex = self._target(target, dims)
        if tex is None:
            return s.fail(E_ENUM)
        if level < 0 or level >= MAX_LEVELS or width < 0 or height < 0:
            return s.fail(E_VALUE)
        if sub is None:
            base = INTERNAL.get(internal)
            if base is None or border not in (0, 1):
                return s.fail(E_VALUE)
            if width > MAX_SIZE >> level or height > MAX_SIZE >> level:
                return s.fail(E_VALUE)
            if border:
                raise Error("texture borders (border = 1) are not drawn by fixedgl")
        else:
            lv = tex.levels.get(level)
            if lv is None:
                return s.fail(E_OP)
            base = lv.base
            if sub[0] < 0 or sub[1] < 0 or sub[0] + width > lv.width or sub[1] + height > lv.height:
                return s.fail(E_VALUE)
        if not s.changing():
            return E_OP
        px = self._read_framebuffer(x, y, width, height)
        pixels = np.ascontiguousarray(px[..., list(STORAGE[base][3])])
        if sub is None:
            tex.levels[level] = Level(width, height, internal, base)
            self._upload(tex, level, width, height, base, pixels, full=True)
            self.serial += 1
        elif width and height:
            self._upload(tex, level, width, height, base, pixels, offset=sub)

    def _read_framebuffer(self, x, y, w, h):
        """RGBA uint8 (h, w, 4) of the framebuffer rectangle; outside it reads 0."""
        from . import current
        out = np.zeros((h, w, 4), np.uint8)
        ctx = current.context()
        if ctx is None or not w or not h:
            return out
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + w, ctx.width), min(y + h, ctx.height)
        if x1 > x0 and y1 > y0:
            out[y0 - y:y1 - y, x0 - x:x1 - x] = ctx.read(x0, y0, x1 - x0, y1 - y0)
        return out

    @staticmethod
    def _check_format(fmt, typ):
        if typ not in TYPES and typ not in OTHER_TYPES:
            return E_ENUM
        if fmt not in FORMATS:
            return E_ENUM
        if typ in px.PACKED_TYPES and fmt not in px.PACKED_TYPES[typ][1]:
            return E_OP
        return 0

    def _unpack(self, data, width, height, fmt, typ):
        """The client image as pixels.unpack reads it with the unpack state now."""
        if typ in OTHER_TYPES:
            raise Error(f"texture data of type {GL_NAMES.get(typ, hex(typ))} is not converted by fixedgl")
        if isinstance(data, Unpacked):
            return data.values
        return px.unpack(data, width, height, fmt, typ, self.store)

    def _pixels(self, data, width, height, fmt, typ, base):
        """The stored channels of `base` (h, w, k) uint8 of client data; None for None."""
        values = self._unpack(data, width, height, fmt, typ)
        if values is None:
            return None
        rgba = px.to_rgba(px.to_uint8(values, typ), fmt)
        return np.ascontiguousarray(rgba[..., list(STORAGE[base][3])])

    def list_args(self, method, args):
        """Arguments a display list keeps: glTexImage/glTexSubImage's data is read at
        compile time with the unpack state of then (GL 2.1 section 5.4)."""
        if method in ("tex_image", "tex_sub_image") and args[9] is not None:
            fmt, typ = args[7], args[8]
            if not self._check_format(fmt, typ) and typ not in OTHER_TYPES:
                w, h = args[5:7] if method == "tex_sub_image" else args[4:6]
                if w >= 0 and h >= 0:
                    args = args[:9] + (Unpacked(self._unpack(args[9], w, h, fmt, typ)),)
        return args

    # -- GL side --

    def _gl_texture(self, tex):
        r = raw(self.ctx)
        if tex.gl is None:
            n = (ctypes.c_uint * 1)()
            r.GenTextures(1, ctypes.addressof(n))
            tex.gl = n[0]
        r.ActiveTexture(GL["GL_TEXTURE0"])
        r.BindTexture(T2D, tex.gl)
        return r

    def _upload(self, tex, level, w, h, base, pixels, full=False, offset=None):
        if self.ctx is None:
            return
        r = self._gl_texture(tex)
        core, cfmt, swz, chans = STORAGE[base]
        r.PixelStorei(GL["GL_UNPACK_ALIGNMENT"], 1)
        for p in ("GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS"):
            r.PixelStorei(GL[p], 0)
        ptr = None if pixels is None else pixels.ctypes.data
        if full:
            r.TexImage2D(T2D, level, core, w, h, 0, cfmt, UBYTE, ptr)
        else:
            r.TexSubImage2D(T2D, level, offset[0], offset[1], w, h, cfmt, UBYTE, ptr)
        if level == tex.base_level and tex.storage != base:
            tex.storage = base
            r.TexParameteriv(T2D, GL["GL_TEXTURE_SWIZZLE_RGBA"], _ptr(ctypes.c_int, swz))
        if level == tex.base_level and tex.generate_mipmap:
            r.GenerateMipmap(T2D)
            # GL_GENERATE_MIPMAP fills every level below the base level
            lv = tex.levels[level]
            w, h, k = lv.width, lv.height, level
            while w > 1 or h > 1:
                w, h, k = max(w >> 1, 1), max(h >> 1, 1), k + 1
                tex.levels[k] = Level(w, h, lv.internal, lv.base)
        tex.dirty = True

    def _send_params(self, tex, r):
        # GL_CLAMP: with GL_NEAREST it is GL_CLAMP_TO_EDGE (llvmpipe clamps the texel index);
        # with GL_LINEAR the coordinate is clamped to [0, 1] and the border blends in
        clamp = CLAMP_TO_BORDER if clamp_blends(tex) else GL["GL_CLAMP_TO_EDGE"]
        wrap = [clamp if w == CLAMP else w for w in tex.wrap]
        if tex.target == T1D:
            wrap[1] = GL["GL_CLAMP_TO_EDGE"]
        r.TexParameteri(T2D, P["MIN_FILTER"], tex.min_filter)
        r.TexParameteri(T2D, P["MAG_FILTER"], tex.mag_filter)
        r.TexParameteri(T2D, P["WRAP_S"], wrap[0])
        r.TexParameteri(T2D, P["WRAP_T"], wrap[1])
        r.TexParameterfv(T2D, P["BORDER_COLOR"], _ptr(ctypes.c_float, _clamp4(tex.border)))
        r.TexParameterf(T2D, P["MIN_LOD"], tex.min_lod)
        r.TexParameterf(T2D, P["MAX_LOD"], tex.max_lod)
        r.TexParameteri(T2D, P["BASE_LEVEL"], tex.base_level)
        r.TexParameteri(T2D, P["MAX_LEVEL"], tex.max_level)
        tex.dirty = False

    # -- parameters --

    def set_parameter(self, target, pname, values, rounding=False):
        """glTexParameter*: values as floats (the integer forms converted by the caller);
        an integer parameter is rounded (glTexParameterf, rounding) or truncated (the
        vector forms), as Mesa's _mesa_texture_parameterf and _fv."""
        s = self.state
        if target not in self.bound:
            return s.fail(E_ENUM)
        tex = self.bound[target]
        v = values[0]
        if pname in _ROUNDED:
            v = _as_int(v, rounding)
        if pname in (P["MIN_FILTER"], P["MAG_FILTER"]):
            ok = MIN_FILTERS if pname == P["MIN_FILTER"] else (NEAREST, LINEAR)
            if int(v) != v or int(v) not in ok:
                return s.fail(E_ENUM)
            attr, val = ("min_filter" if pname == P["MIN_FILTER"] else "mag_filter"), int(v)
        elif pname in (P["WRAP_S"], P["WRAP_T"]):
            if int(v) != v or int(v) not in WRAPS:
                return s.fail(E_ENUM)
            k = 0 if pname == P["WRAP_S"] else 1
            attr, val = "wrap", [int(v) if i == k else tex.wrap[i] for i in (0, 1)]
        elif pname == P["BORDER_COLOR"]:
            attr, val = "border", _clamp4(values[:4])
        elif pname in (P["MIN_LOD"], P["MAX_LOD"]):
            attr, val = ("min_lod" if pname == P["MIN_LOD"] else "max_lod"), float(v)
        elif pname in (P["BASE_LEVEL"], P["MAX_LEVEL"]):
            if v < 0:
                return s.fail(E_VALUE)
            attr, val = ("base_level" if pname == P["BASE_LEVEL"] else "max_level"), int(v)
        elif pname == P["PRIORITY"]:
            attr, val = "priority", min(max(float(v), 0.0), 1.0)
        elif pname == GENERATE_MIPMAP:
            attr, val = "generate_mipmap", bool(v)
        else:
            return s.fail(E_ENUM)
        return self._store(tex, attr, val, dirty=True)

    def _store(self, obj, attr, val, dirty=False):
        """Set obj.attr (a texture's parameter, a unit's env) as GL does: nothing when it is
        the value already (GL_INVALID_OPERATION still inside glBegin/glEnd); else flush,
        store and bump `serial` (dirty: the GL texture's parameters are to be sent)."""
        s = self.state
        if getattr(obj, attr) == val:
            return s.inside_begin_end() and E_OP or None
        if not s.changing():
            return E_OP
        setattr(obj, attr, val)
        if dirty:
            obj.dirty = True
        self.serial += 1

    def get_parameter(self, target, pname):
        s = self.state
        if target not in self.bound:
            s.fail(E_ENUM)
            return None
        t = self.bound[target]
        v = {P["MIN_FILTER"]: (t.min_filter,), P["MAG_FILTER"]: (t.mag_filter,),
             P["WRAP_S"]: (t.wrap[0],), P["WRAP_T"]: (t.wrap[1],), P["BORDER_COLOR"]: t.border,
             P["MIN_LOD"]: (t.min_lod,), P["MAX_LOD"]: (t.max_lod,), P["BASE_LEVEL"]: (t.base_level,),
             P["MAX_LEVEL"]: (t.max_level,), P["PRIORITY"]: (t.priority,), P["RESIDENT"]: (1,),
             GENERATE_MIPMAP: (int(t.generate_mipmap),)}.get(pname)
        if v is None:
            s.fail(E_ENUM)
        return v

    def get_level_parameter(self, target, level, pname):
        s = self.state
        if target not in self.bound:
            s.fail(E_ENUM)
            return None
        if level < 0 or level >= MAX_LEVELS:
            s.fail(E_VALUE)
            return None
        lv = self.bound[target].levels.get(level)
        w, h, internal, base = lv if lv is not None else (0, 0, 1, 0)
        chans = STORAGE[base][3] if lv is not None else ()
        size = {GL["GL_TEXTURE_RED_SIZE"]: 0, GL["GL_TEXTURE_GREEN_SIZE"]: 1, GL["GL_TEXTURE_BLUE_SIZE"]: 2,
                GL["GL_TEXTURE_ALPHA_SIZE"]: 3}
        if pname == GL["GL_TEXTURE_WIDTH"]:
            return (w,)
        if pname == GL["GL_TEXTURE_HEIGHT"]:
            return (h,)
        if pname == GL["GL_TEXTURE_INTERNAL_FORMAT"]:
            return (internal,)
        if pname == GL["GL_TEXTURE_BORDER"]:
            return (0,)
        if pname in size:
            c = size[pname]
            if base in (LUM, LUM_A, INTENSITY) and c < 3:
                return (0,)
            return (8 if c in chans else 0,)
        if pname == GL["GL_TEXTURE_LUMINANCE_SIZE"]:
            return (8 if base in (LUM, LUM_A) else 0,)
        if pname == GL["GL_TEXTURE_INTENSITY_SIZE"]:
            return (8 if base == INTENSITY else 0,)
        s.fail(E_ENUM)
        return None

    def get_image(self, target, level, fmt, typ):
        """glGetTexImage: (h, w, n) of the format's channels, uint8 or float32."""
        s = self.state
        if target not in self.bound:
            s.fail(E_ENUM)
            return None
        if level < 0 or level >= MAX_LEVELS:
            s.fail(E_VALUE)
            return None
        e = self._check_format(fmt, typ)
        if e:
            s.fail(e)
            return None
        if typ not in (UBYTE, FLOAT):
            raise Error(f"glGetTexImage of type {GL_NAMES.get(typ, hex(typ))} is not converted by fixedgl")
        tex = self.bound[target]
        lv = tex.levels.get(level)
        if lv is None or self.ctx is None:
            return np.zeros((0, 0, len(FORMATS[fmt])), np.uint8)
        r = self._gl_texture(tex)
        core, cfmt, swz, chans = STORAGE[lv.base]
        buf = np.zeros((lv.height, lv.width, 4), np.uint8)
        r.PixelStorei(GL["GL_PACK_ALIGNMENT"], 1)
        r.GetTexImage(T2D, level, RGBA, UBYTE, buf.ctypes.data)   # with the swizzle applied
        f = buf.astype(np.float32) * np.float32(1 / 255)
        lum = f[..., 0] if lv.base in (LUM, LUM_A, INTENSITY) else np.minimum(f[..., 0] + f[..., 1] + f[..., 2], 1)
        out = np.stack([lum if c == "L" else f[..., c] for c in FORMATS[fmt]], -1)
        return out if typ == FLOAT else px.float_to_uint8(out)

    # -- environment --

    def set_env(self, target, pname, values):
        s = self.state
        if target != GL["GL_TEXTURE_ENV"]:
            return s.fail(E_ENUM)
        u = self.unit
        if pname == GL["GL_TEXTURE_ENV_MODE"]:
            m = values[0]
            if m == COMBINE:
                raise Error("GL_COMBINE texture environments are not drawn by fixedgl")
            if int(m) != m or int(m) not in ENV_MODES:
                return s.fail(E_ENUM)
            attr, val = "env_mode", int(m)
        elif pname == GL["GL_TEXTURE_ENV_COLOR"]:
            attr, val = "env_color", _clamp4(values[:4])
        else:
            return s.fail(E_ENUM)
        return self._store(u, attr, val)

    def get_env(self, target, pname):
        s = self.state
        if target != GL["GL_TEXTURE_ENV"]:
            s.fail(E_ENUM)
            return None
        if pname == GL["GL_TEXTURE_ENV_MODE"]:
            return (self.unit.env_mode,)
        if pname == GL["GL_TEXTURE_ENV_COLOR"]:
            return self.unit.env_color
        s.fail(E_ENUM)
        return None

    # -- texgen --

    def set_gen(self, coord, pname, values):
        s = self.state
        if coord not in COORDS:
            return s.fail(E_ENUM)
        i = COORDS.index(coord)
        u = self.unit
        if pname == GL["GL_TEXTURE_GEN_MODE"]:
            m = values[0]
            if int(m) != m or int(m) not in GEN_MODES[i]:
                return s.fail(E_ENUM)
            if not s.changing():
                return E_OP
            u.gen_mode[i] = int(m)
        elif pname == GL["GL_OBJECT_PLANE"]:
            if not s.changing():
                return E_OP
            u.object_plane[i] = np.array(values[:4], np.float32)
        elif pname == GL["GL_EYE_PLANE"]:
            if not s.changing():
                return E_OP
            # Mesa: the plane times the inverse modelview current now
            u.eye_plane[i] = mx.transform_vector(values[:4], mx.mesa_inverse(s.modelview))
        else:
            return s.fail(E_ENUM)
        self.serial += 1

    def get_gen(self, coord, pname):
        s = self.state
        if coord not in COORDS:
            s.fail(E_ENUM)
            return None
        i = COORDS.index(coord)
        if pname == GL["GL_TEXTURE_GEN_MODE"]:
            return (self.unit.gen_mode[i],)
        if pname == GL["GL_OBJECT_PLANE"]:
            return tuple(self.unit.object_plane[i])
        if pname == GL["GL_EYE_PLANE"]:
            return tuple(self.unit.eye_plane[i])
        s.fail(E_ENUM)
        return None

    # -- pixel store --

    def pixel_store(self, pname, value):
        """glPixelStore{i,f} (pixels.PixelStore: Mesa's checks and rounding)."""
        s = self.state
        if pname not in px._PNAMES:
            return s.fail(E_ENUM)
        if s.inside_begin_end():
            return E_OP
        e = self.store.set(pname, value)
        if e:
            return s.fail(e)

    def get_store(self, pname):
        return (self.store.get(pname),)

    # -- drawing --

    def current(self):
        """The texture the enabled target of unit 0 samples, with its dimensions, or None."""
        caps = self.state.caps
        if caps[T2D]:
            return self.bound[T2D], 2
        if caps[T1D]:
            return self.bound[T1D], 1
        return None

    def uniforms(self, prog, key, ctx):
        """Bind unit 0's texture and set the texture uniforms the program uses."""
        s = self.state
        tex, dims = self.current()
        r = self._gl_texture(tex)
        if tex.storage is None:     # no image yet: incomplete, samples (0, 0, 0, 1) as Mesa's fallback
            tex.storage = RGBA
        if tex.dirty:
            self._send_params(tex, r)
        if "u_tex0" in prog:
            prog["u_tex0"].value = 0
        u = self.unit
        if "u_texmat0" in prog:
            prog["u_texmat0"].write(np.ascontiguousarray(s.stacks[GL["GL_TEXTURE"]].top.T, np.float32).tobytes())
        if "u_envc0" in prog:
            prog["u_envc0"].value = u.env_color
        if "u_clamp0" in prog:
            prog["u_clamp0"].value = tuple(float(w == CLAMP) for w in tex.wrap)
            prog["u_clamphi0"].value = _clamp_top(tex)
        for name, planes in (("u_oplane0", u.object_plane), ("u_eplane0", u.eye_plane)):
            if name in prog:
                n = prog[name].array_length
                prog[name].write(np.ascontiguousarray(planes[:n], np.float32).tobytes())
        if "u_tmv" in prog:
            prog["u_tmv"].write(np.ascontiguousarray(s.modelview.T, np.float32).tobytes())
        if "u_tnm" in prog:
            from .lighting import _normal_matrix
            prog["u_tnm"].write(_normal_matrix(s.modelview)[0])
