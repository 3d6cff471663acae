"""Lighting state: lights, light model, materials, colour material, and the
uniforms they give.

As Mesa's light.c and ffvertex_prog.c: positions and spot directions are taken to
eye space by the modelview current at the glLight call and kept there; the values
Mesa derives on the CPU in float32 (positional lights divided by w, normalized
directions and half vectors, spot cosines, light x material products, scene
colours) are derived here the same way and passed as uniforms; the shader
(shaders/lighting.glsl) evaluates only the terms the key names (programs.py
makes the key and the code). As light.c, an entry point validates, returns
early when nothing changed, flushes, stores and bumps `serial`.
"""
import math
import struct
import weakref

import numpy as np

from . import fastmat as _fm
from . import matrices as mx
from .enums import GL
from .matrices import f32

MODELVIEW = GL["GL_MODELVIEW"]

E_ENUM, E_VALUE, E_OP = GL["GL_INVALID_ENUM"], GL["GL_INVALID_VALUE"], GL["GL_INVALID_OPERATION"]
LIGHT0, NLIGHTS = GL["GL_LIGHT0"], 8
MAX_EXPONENT = MAX_SHININESS = 128.0

# Material terms, as rows of Lighting.mat[face]; per-vertex material streams use the same order.
AMB, DIF, SPE, EMI, SHI = range(5)
_MAT_TERMS = {GL["GL_AMBIENT"]: (AMB,), GL["GL_DIFFUSE"]: (DIF,), GL["GL_SPECULAR"]: (SPE,),
              GL["GL_EMISSION"]: (EMI,), GL["GL_SHININESS"]: (SHI,),
              GL["GL_AMBIENT_AND_DIFFUSE"]: (AMB, DIF)}
_FACES = {GL["GL_FRONT"]: (0,), GL["GL_BACK"]: (1,), GL["GL_FRONT_AND_BACK"]: (0, 1)}
_LIGHT_COLORS = {GL["GL_AMBIENT"]: 0, GL["GL_DIFFUSE"]: 1, GL["GL_SPECULAR"]: 2}
_MODEL_AMBIENT = GL["GL_LIGHT_MODEL_AMBIENT"]
_ATTEN = {GL["GL_CONSTANT_ATTENUATION"]: 0, GL["GL_LINEAR_ATTENUATION"]: 1,
          GL["GL_QUADRATIC_ATTENUATION"]: 2}
GL_POSITION, GL_SPOT_DIRECTION = GL["GL_POSITION"], GL["GL_SPOT_DIRECTION"]
GL_SPOT_EXPONENT, GL_SPOT_CUTOFF = GL["GL_SPOT_EXPONENT"], GL["GL_SPOT_CUTOFF"]
GL_COLOR_INDEXES = GL["GL_COLOR_INDEXES"]
SINGLE, SEPARATE = GL["GL_SINGLE_COLOR"], GL["GL_SEPARATE_SPECULAR_COLOR"]
CAP_CM = GL["GL_COLOR_MATERIAL"]

# Uniform layout (see shaders/lighting.glsl).
PER_LIGHT = 13
LM_SCENE, LM_AMBIENT, LM_MAT, LM_SHININESS, LM_SIZE = 0, 2, 3, 11, 12


def normalized3(v):
    """Mesa's NORMALIZE_3FV in float32 (unchanged when the length is 0)."""
    v = np.array(v, dtype=f32)
    n = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    if n:
        v[:3] = v[:3] * (f32(1) / np.sqrt(n))
    return v


def cos_cutoff(cutoff):
    """Mesa's _CosCutoff: cosf of the angle, never below 0. (A NaN cutoff lights
    nothing there; 2 does the same without a NaN uniform.)"""
    c = f32(math.cos(float(f32(float(cutoff) * math.pi / 180.0))))
    return f32(2) if c != c else max(c, f32(0))


class Lighting:
    def __init__(self, state):
        self.state = state
        z = np.zeros((NLIGHTS, 4), f32)
        z[:, 3] = 1
        self.color = np.stack([z, z, z], 1)               # [light, ambient/diffuse/specular]
        self.color[0, 1:] = 1
        self.position = np.tile(f32([0, 0, 1, 0]), (NLIGHTS, 1))      # eye space, as given
        self.spot_dir = np.tile(f32([0, 0, -1]), (NLIGHTS, 1))        # eye space
        self.exponent = [0.0] * NLIGHTS
        self.cutoff = [180.0] * NLIGHTS
        self.atten = np.tile(f32([1, 0, 0]), (NLIGHTS, 1))
        self.model_ambient = f32([0.2, 0.2, 0.2, 1])
        self.local_viewer = self.two_side = False
        self.color_control = SINGLE
        m = f32([[0.2, 0.2, 0.2, 1], [0.8, 0.8, 0.8, 1], [0, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0, 0]])
        self.mat = np.stack([m, m])                        # [face, term]
        self.indexes = [[0.0, 1.0, 1.0], [0.0, 1.0, 1.0]]
        self.cm_face, self.cm_mode = GL["GL_FRONT_AND_BACK"], GL["GL_AMBIENT_AND_DIFFUSE"]
        self.cm_terms = _cm_terms(self.cm_face, self.cm_mode)
        self.serial = 0         # bumped by each change of what the uniforms hold
        self._cache = None      # (serial, enabled lights, packed uniform bytes)
        self._packed = {}       # _pack's rows by their inputs: the material's, each light's
        self._mv = None         # (modelview, normal matrix rows, rescale) for the last modelview
        self._vm = []           # glMaterial between glBegin/glEnd: [(attribute id, material)]
        self._vm_mask = 0       # which terms (bit 5 * face + term) were set there

    # ---- entry points -------------------------------------------------------

    def set_light(self, light, pname, values):
        """glLightfv (values: at least one float, four for colours and positions)."""
        s = self.state
        if s.inside_begin_end():
            return E_OP
        i = light - LIGHT0
        if not 0 <= i < NLIGHTS:
            return s.fail(E_ENUM)
        if pname in _LIGHT_COLORS and _unchanged(self.color[i, _LIGHT_COLORS[pname]], values):
            return None
        v = _padded_f32(values, 4)
        if pname in _LIGHT_COLORS:
            k = _LIGHT_COLORS[pname]
            return self._change(self.color[i, k], v)
        if pname == GL_POSITION:
            m = s.modelview      # TRANSFORM_POINT, summed left to right in float32
            with np.errstate(all="ignore"):
                p = m[:, 0] * v[0] + m[:, 1] * v[1] + m[:, 2] * v[2] + m[:, 3] * v[3]
            return self._change(self.position[i], p)
        if pname == GL_SPOT_DIRECTION:
            if _unchanged(self.spot_dir[i], values, s.stacks[MODELVIEW].items[-1]):
                return None
            m = s.modelview      # TRANSFORM_DIRECTION: the upper 3x3
            with np.errstate(all="ignore"):
                d = m[:3, 0] * v[0] + m[:3, 1] * v[1] + m[:3, 2] * v[2]
            return self._change(self.spot_dir[i], d)
        p = v[0]
        if pname == GL_SPOT_EXPONENT:
            if p < 0 or p > MAX_EXPONENT:       # NaN passes, as in Mesa
                return s.fail(E_VALUE)
            return self._set_scalar(self.exponent, i, p)
        if pname == GL_SPOT_CUTOFF:
            if (p < 0 or p > 90) and p != 180:
                return s.fail(E_VALUE)
            return self._set_scalar(self.cutoff, i, p)
        if pname in _ATTEN:
            if p < 0:
                return s.fail(E_VALUE)
            return self._change(self.atten[i, _ATTEN[pname]:_ATTEN[pname] + 1], v[:1])
        return s.fail(E_ENUM)

    def set_light_model(self, pname, values):
        s = self.state
        if s.inside_begin_end():
            return E_OP
        if pname == _MODEL_AMBIENT and _unchanged(self.model_ambient, values):
            return None
        v = _padded_f32(values, 4)
        if pname == _MODEL_AMBIENT:
            return self._change(self.model_ambient, v)
        if pname == GL["GL_LIGHT_MODEL_LOCAL_VIEWER"]:
            return self._set_attr("local_viewer", bool(v[0] != 0))
        if pname == GL["GL_LIGHT_MODEL_TWO_SIDE"]:
            return self._set_attr("two_side", bool(v[0] != 0))
        if pname == GL["GL_LIGHT_MODEL_COLOR_CONTROL"]:
            if v[0] == SINGLE or v[0] == SEPARATE:
                return self._set_attr("color_control", int(v[0]))
            return s.fail(E_ENUM)
        return s.fail(E_ENUM)

    def set_material(self, face, pname, values):
        """glMaterialfv; between glBegin and glEnd it applies from the next vertex on."""
        s = self.state
        faces = _FACES.get(face)
        if faces is None:
            return s.fail(E_ENUM)
        if pname == _SHININESS and s.rec.mode is None and type(values) is tuple:
            # glMaterialf(face, GL_SHININESS, x) with x what the faces hold: nothing to do
            try:
                x = _fm.f32(values[0])
            except (TypeError, ValueError, IndexError):
                x = None
            if x is not None and 0.0 <= x <= MAX_SHININESS and values[1:] in _NO_REST and \
                    all(self.mat[f, SHI].tolist() == [x, 0.0, 0.0, 0.0] for f in faces):
                return None
        if pname not in _MAT_TERMS and pname != GL_COLOR_INDEXES:
            return s.fail(E_ENUM)
        v = _padded_f32(values, 4)
        if pname == GL["GL_SHININESS"] and (v[0] < 0 or v[0] > MAX_SHININESS):
            return s.fail(E_VALUE)
        if pname == GL_COLOR_INDEXES:
            for f in faces:
                self.indexes[f] = [float(x) for x in v[:3]]
            return None
        # Terms that colour material tracks ignore glMaterial, as Mesa's.
        tracked = self.cm_terms if s.caps[CAP_CM] else ()
        terms = [(f, t) for f in faces for t in _MAT_TERMS[pname] if (f, t) not in tracked]
        value = f32([v[0], 0, 0, 0]) if pname == GL["GL_SHININESS"] else v
        if not any((self.mat[f, t] != value).any() for f, t in terms):
            return None
        inside = s.rec.mode is not None
        if inside:
            if not self._vm:
                self._vm.append((0, self.materials()))
        elif not s.changing():
            return E_OP
        for f, t in terms:
            self.mat[f, t] = value
            self._vm_mask |= (1 << (5 * f + t)) if inside else 0
        self.serial += 1
        if inside:
            s._attrs_changed()      # an attribute entry for the vertices from here on
            self._vm.append((len(s.rec.attrs) - 1, self.materials()))

    def set_color_material(self, face, mode):
        s = self.state
        if s.inside_begin_end():
            return E_OP
        if mode not in _MAT_TERMS and mode != GL_COLOR_INDEXES:
            return s.fail(E_ENUM)
        if face not in _FACES or mode in (GL["GL_SHININESS"], GL_COLOR_INDEXES):
            return s.fail(E_ENUM)
        if (face, mode) == (self.cm_face, self.cm_mode):
            return None
        s.changing()
        self.color_material_changed()
        self.cm_face, self.cm_mode = face, mode
        self.cm_terms = _cm_terms(face, mode)
        self.serial += 1

    def color_material_changed(self):
        """Keep the current colour in the terms colour material tracks (called before
        GL_COLOR_MATERIAL or its mode changes: the material keeps the last colour)."""
        if self.state.caps[CAP_CM]:
            self.mat = self.materials()
            self.serial += 1

    # ---- queries ------------------------------------------------------------

    def get_light(self, light, pname):
        """glGetLightfv: a tuple of floats, or None (the error is set)."""
        s = self.state
        i = light - LIGHT0
        if s.inside_begin_end():
            return None
        if not 0 <= i < NLIGHTS:
            s.fail(E_ENUM)
            return None
        if pname in _LIGHT_COLORS:
            return tuple(self.color[i, _LIGHT_COLORS[pname]])
        v = {GL_POSITION: lambda: self.position[i], GL_SPOT_DIRECTION: lambda: self.spot_dir[i],
             GL_SPOT_EXPONENT: lambda: (self.exponent[i],), GL_SPOT_CUTOFF: lambda: (self.cutoff[i],)}.get(pname)
        if v is not None:
            return tuple(v())
        if pname in _ATTEN:
            return (self.atten[i, _ATTEN[pname]],)
        s.fail(E_ENUM)
        return None

    def get_material(self, face, pname):
        """glGetMaterialfv: a tuple of floats, or None (the error is set)."""
        s = self.state
        if s.inside_begin_end():
            return None
        s.flush()           # as Mesa's FLUSH_VERTICES here: the blocks before and after draw apart
        f = {GL["GL_FRONT"]: 0, GL["GL_BACK"]: 1}.get(face)
        if f is None:
            s.fail(E_ENUM)
            return None
        if pname == GL_COLOR_INDEXES:
            return tuple(self.indexes[f])
        if pname not in _MAT_TERMS or pname == GL["GL_AMBIENT_AND_DIFFUSE"]:
            s.fail(E_ENUM)
            return None
        t = _MAT_TERMS[pname][0]
        m = self.materials()[f, t]
        return (m[0],) if t == SHI else tuple(m)

    def get(self, pname):
        """glGet of the light model and colour material state; None for other pnames."""
        g = {
            GL["GL_LIGHT_MODEL_AMBIENT"]: lambda: tuple(self.model_ambient),
            GL["GL_LIGHT_MODEL_LOCAL_VIEWER"]: lambda: (self.local_viewer,),
            GL["GL_LIGHT_MODEL_TWO_SIDE"]: lambda: (self.two_side,),
            GL["GL_LIGHT_MODEL_COLOR_CONTROL"]: lambda: (self.color_control,),
            GL["GL_COLOR_MATERIAL_FACE"]: lambda: (self.cm_face,),
            GL["GL_COLOR_MATERIAL_PARAMETER"]: lambda: (self.cm_mode,),
        }.get(pname)
        return None if g is None else tuple(float(x) for x in g())

    def materials(self):
        """The material as GL reports it: tracked terms follow the current colour."""
        m = self.mat.copy()
        if self.state.caps[CAP_CM]:
            for f, t in self.cm_terms:
                m[f, t] = self.state.color
        return m

    # ---- the shader key and uniforms -------------------------------------------

    def uniforms(self, prog):
        """Set the lighting uniforms the program uses."""
        entry = _HANDLE_CACHE.get(prog)
        if entry is None:
            _handles(prog)
            entry = _HANDLE_CACHE[prog]
        h = entry[0]
        if not h:
            return
        s = self.state
        enabled = tuple(map(s.caps.__getitem__, _LIGHT_CAPS))
        c = self._cache
        if c is None or c[0] != self.serial or c[1] != enabled:
            lm, lt = self._pack(enabled)
            c = self._cache = (self.serial, enabled, lm, lt)
        mv = s.stacks[MODELVIEW].items[-1]     # a matrix tuple (fastmat)
        d = self._mv
        if h[2] is None and h[3] is None and h[4] is None:
            d = _NO_MV          # instanced: the matrices come per instance
        elif d is None or d[0] is not mv:
            upper = mv[0:3] + mv[4:7] + mv[8:11]
            if d is not None and d[4] == upper and mv[12:] == _AFFINE_ROW == d[0][12:]:
                nm = d[1:3]     # the normal matrix comes from the upper 3 x 3 alone (affine)
            else:
                nm = _fm.normal_matrix(mv) or _normal_matrix(s.modelview)
            d = self._mv = (mv,) + nm + (_fm.column_major_bytes(mv), upper)
        # what the program holds: skip writes of the same values (the packed bytes
        # and the matrix tuple are kept by identity while they stay the same)
        w = entry[1]
        if w is not None and w[0] is c and w[1] is d:
            return
        u_lm, u_lt, u_nm, u_nscale, u_mv = h
        if w is None or w[0] is not c:
            if u_lm is not None:
                u_lm.write(c[2][:u_lm.array_length * 16])
            if u_lt is not None:
                u_lt.write(c[3][:u_lt.array_length * 16])
        if w is None or w[1] is not d:
            if u_nm is not None and (w is None or w[1][1] != d[1]):
                u_nm.write(d[1])
            if u_nscale is not None and (w is None or w[1][2] != d[2]):
                u_nscale.value = d[2]
            if u_mv is not None:
                u_mv.write(d[3])
        entry[1] = (c, d)

    def kind(self, i):
        """(positional, spot, attenuated) of light i: what its code in the program needs."""
        positional = bool(self.position[i, 3] != 0)
        return positional, bool(self.cutoff[i] != 180.0), positional and self.atten[i].tolist() != [1.0, 0.0, 0.0]

    def _pack(self, enabled):
        """The uniform arrays u_lm and u_lt as bytes, derived as Mesa derives them; what
        does not depend on a light's position is kept by its inputs (a light moving
        each frame is the common change)."""
        mat = self.mat
        mat_bytes = mat.tobytes()
        kept = self._packed
        lm_key = (mat_bytes, self.model_ambient.tobytes())
        lm = kept.get(lm_key)
        if lm is None:
            kept.clear()        # materials changed: the light rows' products too
            lm = kept[lm_key] = _finite(self._pack_material()).tobytes()
        lt = np.zeros((NLIGHTS, PER_LIGHT, 4), f32)
        for i in range(NLIGHTS):
            if not enabled[i]:
                continue        # all zero: a disabled light adds nothing (specialize off)
            p = self.position[i].copy()
            if p[3] != 0:       # positional: divided by w (times its reciprocal, as Mesa)
                p[:3] = p[:3] * (f32(1) / p[3])
                lt[i, 0] = p
            else:
                lt[i, 0] = normalized3(p)
                h = lt[i, 0, :3].copy()         # the infinite half vector
                h[2] = h[2] + f32(1)
                lt[i, 3, :3] = normalized3(h)
            positional, spot, attenuated = self.kind(i)
            lt[i, 3, 3] = positional + 2 * spot + 4 * attenuated     # for the one program of all lights
            key = (i, self.spot_dir[i].tobytes(), self.cutoff[i], self.atten[i].tobytes(), self.exponent[i],
                   self.color[i].tobytes())
            rows = kept.get(key)
            if rows is None:
                if len(kept) > 4 * NLIGHTS:
                    kept.clear()
                    kept[lm_key] = lm
                rows = kept[key] = self._pack_light(i)
            lt[i, 1:3], lt[i, 4:] = rows[0:2], rows[2:]
        return lm, _finite(lt).tobytes()

    def _pack_material(self):
        """u_lm: the light model and material rows."""
        mat = self.mat
        lm = np.zeros((LM_SIZE, 4), f32)
        # scene colour: model ambient * material ambient + emission, alpha of the diffuse
        lm[LM_SCENE:LM_SCENE + 2, :3] = self.model_ambient[:3] * mat[:, AMB, :3] + mat[:, EMI, :3]
        lm[LM_SCENE:LM_SCENE + 2, 3] = mat[:, DIF, 3]
        lm[LM_AMBIENT] = self.model_ambient
        lm[LM_MAT:LM_MAT + 4] = mat[0, :4]
        lm[LM_MAT + 4:LM_MAT + 8] = mat[1, :4]
        lm[LM_SHININESS, :2] = mat[:, SHI, 0]
        return lm

    def _pack_light(self, i):
        """Light i's rows of u_lt that do not depend on its position: 1, 2, then 4 on."""
        mat = self.mat
        rows = np.zeros((PER_LIGHT - 2, 4), f32)
        d = normalized3(normalized3(self.spot_dir[i]))
        rows[0] = (d[0], d[1], d[2], cos_cutoff(self.cutoff[i]))
        rows[1] = (*self.atten[i], self.exponent[i])
        # light x material products (alpha: the material's), then the light colours
        prod = self.color[i][None, :, :] * mat[:, :3, :]
        prod[..., 3] = mat[:, :3, 3]
        rows[2:8] = prod.reshape(6, 4)
        rows[8:11] = self.color[i]
        return rows

    # ---- glMaterial between glBegin and glEnd ---------------------------------------

    def take_vertex_materials(self, rec):
        """Per-vertex materials of the batch about to be drawn: (array (n, 36), term
        mask), or None when glMaterial was not called between its glBegin/glEnd.
        Forgets them (the recorder's attribute ids start over)."""
        if not self._vm:
            return None
        entries = np.array([r[0] for r in self._vm])
        mats = np.stack([_vertex_material(r[1]) for r in self._vm])
        # each vertex's attribute entry (as Recorder.take finds it), then its material
        a = np.searchsorted(np.array(rec.marks), np.arange(rec.n), side="right") - 1
        per_vertex = mats[np.searchsorted(entries, a, side="right") - 1]
        mask = self._vm_mask
        self._vm, self._vm_mask = [], 0
        return per_vertex, mask

    # ---- helpers ---------------------------------------------------------------

    def _change(self, target, value):
        """Store a vector (a view into the state) after flushing; nothing when equal."""
        value = np.asarray(value, f32)[:len(target)]
        if (target == value).all():
            return None
        if not self.state.changing():
            return E_OP
        target[:] = value
        self.serial += 1

    def _set_scalar(self, array, i, value):
        value = float(f32(value))
        if array[i] == value:
            return None
        if not self.state.changing():
            return E_OP
        array[i] = value
        self.serial += 1

    def _set_attr(self, name, value):
        if getattr(self, name) == value:
            return None
        if not self.state.changing():
            return E_OP
        setattr(self, name, value)
        self.serial += 1


_PACK4 = struct.Struct("4f")
_PAD4 = (0.0, 0.0, 0.0, 1.0)


def _plain4(values):
    """values (a tuple or list of plain floats) as _padded_f32(values, 4) reads them, as
    Python floats; None for anything else."""
    if type(values) is not tuple and type(values) is not list:
        return None
    v = tuple(values[:4])
    for x in v:
        if type(x) is not float:
            return None
    try:
        return _PACK4.unpack(_PACK4.pack(*v, *_PAD4[len(v):]))
    except OverflowError:       # beyond float32: the numpy path rounds it to infinity
        return None


def _unchanged(target, values, m=None):
    """Whether values hold what target (float32) holds, as set_light would store them:
    a repeated call, found without numpy (False where that cannot tell). m: a modelview
    tuple whose upper 3 x 3 transforms them first (a spot direction), in float32 at
    each step as set_light's numpy."""
    v = _plain4(values)
    if v is None:
        return False
    if m is not None:
        f, (x, y, z) = _fm.f32, v[:3]
        v = [f(f(f(m[r] * x) + f(m[r + 1] * y)) + f(m[r + 2] * z)) for r in (0, 4, 8)]
    return list(v) == target.tolist()


def _padded_f32(values, n):
    """A scalar or sequence as float32, padded to n with (0, 0, 0, 1)."""
    if np.isscalar(values):
        values = (values,)
    v = [f32(x) for x in list(values)[:n]]
    return np.array(v + [f32(c) for c in (0, 0, 0, 1)[len(v):n]], dtype=f32)


def _cm_terms(face, mode):
    return tuple((f, t) for f in _FACES[face] for t in _MAT_TERMS[mode])


def _vertex_material(m):
    """A material [face, term] as the 36 floats of the per-vertex stream."""
    return np.concatenate([m[0, :4].ravel(), m[1, :4].ravel(), [m[0, SHI, 0], m[1, SHI, 0], 0, 0]]).astype(f32)


def _finite(a):
    """Uniform data without NaN or infinity (bad input never reaches the shader as NaN)."""
    if np.isfinite(a).all():
        return a
    big = np.finfo(f32).max
    return np.nan_to_num(a, nan=0.0, posinf=big, neginf=-big)


def _normal_matrix(mv):
    """(rows of the normal matrix as bytes, rescale factor): the upper 3x3 of the
    inverse transpose of the full modelview; the identity where it is singular."""
    inv = mx.inverse3(mv)
    rows = _finite(np.ascontiguousarray(inv.T))
    f = inv[2, 0] * inv[2, 0] + inv[2, 1] * inv[2, 1] + inv[2, 2] * inv[2, 2]
    scale = 1.0 if not f >= 1e-12 else float(f32(1) / np.sqrt(f))
    return rows.tobytes(), scale if math.isfinite(scale) else 1.0


_HANDLE_CACHE = weakref.WeakKeyDictionary()


_AFFINE_ROW = (0.0, 0.0, 0.0, 1.0)
_NO_MV = (None,)        # Lighting.uniforms' modelview entry for programs without its uniforms
_SHININESS = GL["GL_SHININESS"]
_NO_REST = {(0, 0, 0), (), (0,), (0, 0)}      # what glMaterialf pads its one value with
_LIGHT_CAPS = tuple(LIGHT0 + i for i in range(NLIGHTS))


def _handles(prog):
    """The program's lighting uniforms (lm, lt, nm, nscale, mv), or None without lighting."""
    entry = _HANDLE_CACHE.get(prog)
    if entry is None:
        h = tuple(prog.get(n, None) for n in ("u_lm", "u_lt", "u_nm", "u_nscale", "u_mv"))
        # [handles, (the Lighting._cache, the Lighting._mv) the program's uniforms hold]
        entry = _HANDLE_CACHE[prog] = [h if any(u is not None for u in h) else (), None]
    return entry[0] or None
