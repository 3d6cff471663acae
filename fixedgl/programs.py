"""State key -> generated program, cached.

As Mesa's ffvertex_prog.c: a small key (make_key) decides which shader code
exists; everything else is uniform data; a dict lookup finds the compiled
program, and generate() builds the GLSL for a key from the files in shaders/.
"""
from importlib import resources
from typing import NamedTuple, Optional, Tuple
import weakref

from . import fragment as fr
from . import lighting as lt
from . import options
from . import textures as tx
from .enums import GL

# GL 1.x points are clipped by their vertex, then drawn as a square around the pixel
# it falls in: ff.vert moves the vertex there, and the renderer draws points with the
# viewport grown by this many pixels a side so a vertex on its edge is not clipped after.
POINT_MARGIN = 128

_FLAT = GL["GL_FLAT"]
_CAP_LIGHTING, _CAP_CM = GL["GL_LIGHTING"], GL["GL_COLOR_MATERIAL"]
_CAP_NORMALIZE, _CAP_RESCALE = GL["GL_NORMALIZE"], GL["GL_RESCALE_NORMAL"]
_LIGHT0 = GL["GL_LIGHT0"]


class LightKey(NamedTuple):
    """One enabled light's code: as Mesa's state_key.unit[i]."""
    index: int
    positional: bool
    spot: bool
    attenuated: bool


class LightingKey(NamedTuple):
    """The lighting part of the key, as the light fields of Mesa's struct state_key."""
    lights: Tuple[LightKey, ...]
    local_viewer: bool
    two_side: bool
    separate_specular: bool
    color_material: tuple           # ((face, term), ...) the current colour tracks
    normalize: bool
    rescale_normal: bool
    shininess_zero: bool            # Mesa's check_active_shininess found 0 on every lit face
    vertex_material: int            # bit 5 * face + term: glMaterial between glBegin/glEnd
    light_flags: bool = False       # specialize off: all 8 lights, each one's kind from its uniforms


class UnitKey(NamedTuple):
    """One enabled texture unit's code in the program key."""
    unit: int
    dims: int                   # 1 or 2
    base: int                   # the base format (picks the env formula)
    env: int                    # GL_TEXTURE_ENV_MODE
    texgen: Tuple[int, ...]     # per s, t, r, q: the texgen mode, 0 when off
    clamp: bool                 # GL_CLAMP on a coordinate: clamped in the shader
    normalize: bool             # GL_NORMALIZE, for the texgen modes that use the normal


class Key(NamedTuple):
    """What selects the program's code. Colours, matrices and positions are uniforms."""
    flat: bool = False
    uniform_color: bool = False     # a cached mesh: the colour is a uniform, not an attribute
    points: bool = False            # GL 1.x point rasterization (not sprites)
    lighting: Optional[LightingKey] = None    # None when lighting is off
    texture: Optional[Tuple[UnitKey, ...]] = None    # the enabled texture units; None when none is
    fragment: Optional[fr.FragmentKey] = None  # alpha test, clip planes, fog; None when all off
    vertex_mvp: bool = False        # each vertex carries its own P x MV (stream.py)
    pixel_lighting: bool = False    # options "lighting": "pixel": lit per fragment (smooth, not points)
    instanced: bool = False         # per-instance P x MV, colour, normal matrix (instancing.py)


def make_key(state, uniform_color: bool = False, points: bool = False, vertex_material: int = 0) -> Key:
    flat, lighting = state.shade_model == _FLAT, lighting_key(state, vertex_material)
    # flat shading and points keep the provoking vertex's (per-vertex) lighting
    pixel = lighting is not None and not flat and not points and options.current["lighting"] == "pixel"
    return Key(flat, uniform_color, points, lighting, texture_key(state), state.frag.key(), pixel_lighting=pixel)


_lighting_keys = weakref.WeakKeyDictionary()    # Lighting -> (what its key depends on, the key)


def lighting_key(state, vertex_material: int = 0) -> Optional[LightingKey]:
    """The lighting key, or None when GL_LIGHTING is off; kept until the state it
    depends on changes (Lighting.serial counts changes to lights and materials)."""
    caps = state.caps
    if not caps[_CAP_LIGHTING]:
        return None
    light = state.light
    generic = not options.current["specialize"]     # one program for every set of lights
    sig = (light.serial, vertex_material, generic, caps[_CAP_CM], caps[_CAP_NORMALIZE],
           caps[_CAP_RESCALE], *[caps[_LIGHT0 + i] for i in range(lt.NLIGHTS)])
    kept = _lighting_keys.get(light)
    if kept is not None and kept[0] == sig:
        return kept[1]
    if generic:     # every light with all its code, disabled ones adding 0
        lights = [LightKey(i, True, True, True) for i in range(lt.NLIGHTS)]
    else:
        lights = [LightKey(i, *light.kind(i)) for i in range(lt.NLIGHTS) if caps[_LIGHT0 + i]]
    vm = vertex_material
    # Mesa's check_active_shininess: shininess 0 on every face that is lit
    front = not vm & (1 << lt.SHI) and light.mat[0, lt.SHI, 0] == 0
    back = not vm & (1 << (5 + lt.SHI)) and light.mat[1, lt.SHI, 0] == 0
    key = LightingKey(
        lights=tuple(lights), local_viewer=light.local_viewer, two_side=light.two_side,
        separate_specular=light.color_control == lt.SEPARATE,
        color_material=light.cm_terms if caps[_CAP_CM] else (),
        normalize=caps[_CAP_NORMALIZE], rescale_normal=caps[_CAP_RESCALE] and not caps[_CAP_NORMALIZE],
        shininess_zero=bool(front and (back or not light.two_side)), vertex_material=vm, light_flags=generic)
    _lighting_keys[light] = (sig, key)
    return key


_texture_keys = weakref.WeakKeyDictionary()     # Textures -> (what its key depends on, the key)
_CAP_T1D, _CAP_T2D = GL["GL_TEXTURE_1D"], GL["GL_TEXTURE_2D"]
_NORMAL_GEN = (tx.SPHERE_MAP, tx.NORMAL_MAP, tx.REFLECTION_MAP)


def texture_key(state) -> Optional[Tuple[UnitKey, ...]]:
    """The texture part of the key: the enabled units (unit 0 only), or None when none
    is; kept until the state it depends on changes (Textures.serial counts changes)."""
    caps = state.caps
    if not caps[_CAP_T2D] and not caps[_CAP_T1D]:
        return None
    textures = state.textures
    sig = (textures.serial, caps[_CAP_T2D], caps[_CAP_NORMALIZE], *[caps[c] for c in tx.GEN_CAPS])
    kept = _texture_keys.get(textures)
    if kept is not None and kept[0] == sig:
        return kept[1]
    tex, dims = textures.current()
    if not tex.complete(dims):      # incomplete (no image, missing mipmaps): Mesa's fixed
        _texture_keys[textures] = (sig, None)   # function then draws as if texturing were off
        return None
    unit = textures.unit
    gen = tuple(unit.gen_mode[i] if caps[tx.GEN_CAPS[i]] else 0 for i in range(4))
    uses_normal = any(g in _NORMAL_GEN for g in gen)
    clamp = tx.CLAMP in (tex.wrap[:1] if dims == 1 else tex.wrap) and tx.clamp_blends(tex)
    key = (UnitKey(0, dims, tex.base, unit.env_mode, gen, clamp, uses_normal and caps[_CAP_NORMALIZE]),)
    _texture_keys[textures] = (sig, key)
    return key


# ---- code generation -------------------------------------------------------------

def shader_source(name: str) -> str:
    """A GLSL file of shaders/ (shipped as the package fixedgl.shaders)."""
    return resources.files("fixedgl.shaders").joinpath(name).read_text()


def generate(key: Key) -> Tuple[str, str]:
    """GLSL (vertex, fragment) sources for a key."""
    defines = ["#version 330", "#define SHADE " + ("flat" if key.flat else "")]
    if key.uniform_color:
        defines.append("#define UNIFORM_COLOR")
    if key.points:
        defines += ["#define LEGACY_POINTS", f"#define POINT_MARGIN {POINT_MARGIN:.1f}"]
    decl, body, extra = lighting_glsl(key.lighting, key.pixel_lighting)
    defines += extra
    pixel_decl, pixel_body = lighting_glsl(key.lighting, key.pixel_lighting, fragment=True)[:2]
    frag_defines, sections = fragment_glsl(key.fragment)
    defines += frag_defines
    head = "\n".join(defines) + "\n"
    vert = head + shader_source("ff.vert").replace("//@DECLARATIONS", decl).replace("//@LIGHTING", body)
    frag = head + shader_source("ff.frag").replace("//@PIXEL_LIGHTING_DECLARATIONS\n", pixel_decl) \
        .replace("//@PIXEL_LIGHTING\n", pixel_body)
    if key.fragment is not None and key.fragment.fog:
        # Mesa fogs the unclamped colour sum (the framebuffer clamps after)
        frag = frag.replace(_COLOR_SUM_CLAMP, "")
    for marker, code in sections.items():     # absent terms leave no trace of their marker
        vcode, fcode = code if isinstance(code, tuple) else (code, code)
        vert = vert.replace(f"//@{marker}\n", vcode)
        frag = frag.replace(f"//@{marker}\n", fcode)
    if key.vertex_mvp or key.instanced:
        vert = _vertex_mvp(vert)
    if key.instanced:
        vert = _instanced(vert)
    return _splice_texture(key.texture, vert, frag)


_MVP_SUM = "u_mvp[0] * a_pos.x + u_mvp[1] * a_pos.y + u_mvp[2] * a_pos.z + u_mvp[3] * a_pos.w"


def _vertex_mvp(vert):
    """ff.vert with the MVP's columns from per-vertex attributes (stream.py): the same
    sum of the same products, the matrix from elsewhere."""
    assert _MVP_SUM in vert
    vert = vert.replace("uniform mat4 u_mvp;", "in vec4 a_mvp0, a_mvp1, a_mvp2, a_mvp3;")
    return vert.replace(_MVP_SUM, _MVP_SUM.replace("u_mvp[", "a_mvp").replace("]", ""))


# uniform -> per-instance attribute (instancing.py): declarations, then uses; the rescale
# factor rides in the first normal-matrix row's w (16 attributes in all, GL 3.3's least)
_INSTANCED = (("uniform vec4 u_color;", "in vec4 i_color;"), ("uniform vec3 u_nm[3];", "in vec4 i_nm0;\nin vec3 i_nm1, i_nm2;"),
              ("uniform float u_nscale;", ""), ("uniform vec4 u_mv[4];", "in vec4 i_mv0, i_mv1, i_mv2, i_mv3;"),
              ("u_color", "i_color"), ("u_nscale", "i_nm0.w"), ("u_nm[0]", "i_nm0.xyz"), ("u_nm[1]", "i_nm1"),
              ("u_nm[2]", "i_nm2"), *((f"u_mv[{k}]", f"i_mv{k}") for k in range(4)))


def _instanced(vert):
    """ff.vert with the colour, normal matrix and modelview from per-instance attributes."""
    for old, new in _INSTANCED:
        vert = vert.replace(old, new)
    return vert


def _splice_texture(units, vert, frag):
    """Put the texture units' code (texture_glsl) at the //@TEXTURE marker lines;
    without units the marker lines go, leaving the untextured program."""
    vdecl = vbody = fdecl = fbody = ""
    if units:
        (vdecl, vbody), (fdecl, fbody) = texture_glsl(units)
    vert = vert.replace("//@TEXTURE_DECLARATIONS\n", vdecl).replace("//@TEXTURE\n", vbody)
    frag = frag.replace("//@TEXTURE_DECLARATIONS\n", fdecl).replace("//@TEXTURE\n", fbody)
    return vert, frag


# ---- texture units (textures.py's state; shaders/texture.glsl) -------------------------

# Table 3.22/3.23 of GL 1.3 per (env mode, base format): (rgb, alpha) of the result
# from Cf/Af (c), Cs/As (t: the swizzled texel) and Cc/Ac (u_envc0).
_ENV = {
    "GL_REPLACE": {tx.ALPHA: ("c.rgb", "t.a"), tx.LUM: ("t.rgb", "c.a"), tx.LUM_A: ("t.rgb", "t.a"),
                   tx.INTENSITY: ("t.rgb", "t.a"), tx.RGB: ("t.rgb", "c.a"), tx.RGBA: ("t.rgb", "t.a")},
    "GL_MODULATE": {tx.ALPHA: ("c.rgb", "c.a * t.a"), tx.LUM: ("c.rgb * t.rgb", "c.a"),
                    tx.LUM_A: ("c.rgb * t.rgb", "c.a * t.a"), tx.INTENSITY: ("c.rgb * t.rgb", "c.a * t.a"),
                    tx.RGB: ("c.rgb * t.rgb", "c.a"), tx.RGBA: ("c.rgb * t.rgb", "c.a * t.a")},
    "GL_DECAL": {tx.ALPHA: ("c.rgb", "c.a"), tx.LUM: ("c.rgb", "c.a"), tx.LUM_A: ("c.rgb", "c.a"),
                 tx.INTENSITY: ("c.rgb", "c.a"), tx.RGB: ("t.rgb", "c.a"),
                 tx.RGBA: ("mix(c.rgb, t.rgb, t.a)", "c.a")},
    "GL_BLEND": {tx.ALPHA: ("c.rgb", "c.a * t.a"), tx.LUM: ("mix(c.rgb, u_envc0.rgb, t.rgb)", "c.a"),
                 tx.LUM_A: ("mix(c.rgb, u_envc0.rgb, t.rgb)", "c.a * t.a"),
                 tx.INTENSITY: ("mix(c.rgb, u_envc0.rgb, t.rgb)", "mix(c.a, u_envc0.a, t.a)"),
                 tx.RGB: ("mix(c.rgb, u_envc0.rgb, t.rgb)", "c.a"),
                 tx.RGBA: ("mix(c.rgb, u_envc0.rgb, t.rgb)", "c.a * t.a")},
    "GL_ADD": {tx.ALPHA: ("c.rgb", "c.a * t.a"), tx.LUM: ("c.rgb + t.rgb", "c.a"), tx.LUM_A: ("c.rgb + t.rgb", "c.a * t.a"),
               tx.INTENSITY: ("c.rgb + t.rgb", "c.a + t.a"), tx.RGB: ("c.rgb + t.rgb", "c.a"),
               tx.RGBA: ("c.rgb + t.rgb", "c.a * t.a")},
}
ENV_GLSL = {GL[m]: table for m, table in _ENV.items()}


def _texture_vertex_glsl(keys):
    """(declarations, body) of the vertex stage for the units' keys."""
    decl, body = [], []
    for k in keys:
        u = k.unit
        decl.append(f"uniform mat4 u_texmat{u};\nout vec4 v_tex{u};")
        gen = k.texgen
        if any(gen):
            decl.append(f"uniform vec4 u_oplane{u}[4];\nuniform vec4 u_eplane{u}[4];")
            body.append(f"    vec4 tc{u} = a_tex;")
            eye = any(g in (tx.EYE_LINEAR, tx.SPHERE_MAP, tx.REFLECTION_MAP) for g in gen)
            normal = any(g in (tx.SPHERE_MAP, tx.NORMAL_MAP, tx.REFLECTION_MAP) for g in gen)
            if eye or normal:
                decl.append("uniform vec4 u_tmv[4];\nuniform vec3 u_tnm[3];")
            if eye:
                body.append("    vec4 t_eye = u_tmv[0] * a_pos.x + u_tmv[1] * a_pos.y + u_tmv[2] * a_pos.z + u_tmv[3] * a_pos.w;")
            if normal:
                body.append("    vec3 t_n = vec3(dot(u_tnm[0], a_normal), dot(u_tnm[1], a_normal), dot(u_tnm[2], a_normal));")
                if k.normalize:
                    body.append("    t_n = normalize(t_n);")
            if any(g in (tx.SPHERE_MAP, tx.REFLECTION_MAP) for g in gen):
                body.append("    vec3 t_u = normalize(t_eye.xyz);\n"
                            "    vec3 t_r = t_u - 2.0 * dot(t_n, t_u) * t_n;")
            if tx.SPHERE_MAP in gen:
                body.append("    vec3 t_rz = t_r + vec3(0.0, 0.0, 1.0);\n"
                            "    float t_m = 0.5 * inversesqrt(dot(t_rz, t_rz));\n"
                            "    vec2 t_sm = t_r.xy * t_m + 0.5;")
            for i, g in enumerate(gen):
                c = "stpq"[i]
                expr = {tx.OBJECT_LINEAR: f"dot(a_pos, u_oplane{u}[{i}])", tx.EYE_LINEAR: f"dot(t_eye, u_eplane{u}[{i}])",
                        tx.SPHERE_MAP: f"t_sm[{i}]", tx.NORMAL_MAP: f"t_n[{i}]", tx.REFLECTION_MAP: f"t_r[{i}]"}.get(g)
                if expr:
                    body.append(f"    tc{u}.{c} = {expr};")
            src = f"tc{u}"
        else:
            src = "a_tex"
        body.append(f"    v_tex{u} = u_texmat{u}[0] * {src}.x + u_texmat{u}[1] * {src}.y + "
                    f"u_texmat{u}[2] * {src}.z + u_texmat{u}[3] * {src}.w;")
    return "\n".join(decl) + "\n", "\n".join(body) + "\n"


def _texture_fragment_glsl(keys):
    """(declarations, body) of the fragment stage: each unit's texel and env formula."""
    decl, body = [], []
    for k in keys:
        u = k.unit
        decl.append(f"in vec4 v_tex{u};\nuniform sampler2D u_tex{u};\nuniform vec4 u_envc{u};")
        coord = f"v_tex{u}.st / v_tex{u}.q" if k.dims == 2 else f"vec2(v_tex{u}.s / v_tex{u}.q, 0.5)"
        body.append("    {")
        if k.clamp:
            decl.append(f"uniform vec2 u_clamp{u};\nuniform vec2 u_clamphi{u};")
            body.append(f"    vec2 st = {coord};\n"
                        f"    vec2 cst = mix(st, clamp(st, vec2(0.0), u_clamphi{u}), u_clamp{u});\n"
                        f"    vec4 t = textureGrad(u_tex{u}, cst, dFdx(st), dFdy(st));")
        elif k.dims == 2:
            body.append(f"    vec4 t = textureProj(u_tex{u}, v_tex{u}.stq);")
        else:
            body.append(f"    vec4 t = texture(u_tex{u}, {coord});")
        rgb, a = ENV_GLSL[k.env][k.base]
        body.append(f"    c = clamp(vec4({rgb}, {a}), 0.0, 1.0);\n    }}")
    return "\n".join(decl) + "\n", "\n".join(body) + "\n"


def texture_glsl(units):
    """((vertex declarations, body), (fragment declarations, body)) for the units' keys."""
    vdecl, vbody = _texture_vertex_glsl(units)
    fdecl, fbody = _texture_fragment_glsl(units)
    return (vdecl, vbody), (shader_source("texture.glsl") + fdecl, fbody)


_ALPHA_TESTS = {GL["GL_NEVER"]: "false", GL["GL_LESS"]: "ALPHA_VALUE < u_alpha_ref",
                GL["GL_EQUAL"]: "ALPHA_VALUE == u_alpha_ref", GL["GL_LEQUAL"]: "ALPHA_VALUE <= u_alpha_ref",
                GL["GL_GREATER"]: "ALPHA_VALUE > u_alpha_ref", GL["GL_NOTEQUAL"]: "ALPHA_VALUE != u_alpha_ref",
                GL["GL_GEQUAL"]: "ALPHA_VALUE >= u_alpha_ref"}
_COLOR_SUM_CLAMP = "    c = clamp(c, 0.0, 1.0);\n"       # in ff.frag, after separate specular
_FOG_MODES = {fr.LINEAR: 1, fr.EXP: 2, fr.EXP2: 3}
_FRAGMENT_MARKERS = ("FRAGMENT_DECLARATIONS", "FRAGMENT_CLIP", "FRAGMENT_FOG", "FRAGMENT_MAIN")


def fragment_glsl(key: Optional[fr.FragmentKey]):
    """(#defines, {marker: code}) for the fragment key; every marker maps to "" without it."""
    sections = dict.fromkeys(_FRAGMENT_MARKERS, "")
    if key is None:
        return [], sections
    sec = _glsl_sections("fragment.glsl")
    d = []
    vert_decl, frag_decl = sec["vert_declarations"], sec["frag_declarations"]
    if key.clip_planes:
        d.append("#define CLIP_PLANES")
        dist = "".join(f"    gl_ClipDistance[{i}] = dot(u_clip[{i}], gl_Position);\n"
                       for i in range(fr.NPLANES) if key.clip_planes >> i & 1)
        sections["FRAGMENT_CLIP"] = sec["vert_clip"].replace("CLIP_DISTANCES\n", dist)
    if key.fog:
        d += ["#define FOG %d" % _FOG_MODES[key.fog], "#define FOG_DISTANCE %d" % key.fog_distance]
        if key.fog_coord:
            d.append("#define FOG_COORD_SRC")
        sections["FRAGMENT_FOG"] = sec["vert_fog"]
    if key.alpha_func:
        # llvmpipe tests alpha in the colour buffer's precision: both sides as 8-bit values
        d += ["#define ALPHA_VALUE roundEven(clamp(c.a, 0.0, 1.0) * 255.0)",
              "#define ALPHA_FUNC " + _ALPHA_TESTS[key.alpha_func]]
    if key.polygon_stipple:
        d.append("#define POLYGON_STIPPLE")
    if key.window_z:
        d.append("#define WINDOW_Z")
        sections["FRAGMENT_CLIP"] += sec["vert_window_z"]
    if key.line_stipple:
        d.append("#define LINE_STIPPLE_SEGMENTS")
        sections["FRAGMENT_CLIP"] += sec["vert_stipple_segments"]
    if key.smooth:
        d.append("#define SMOOTH %d" % key.smooth)
        sections["FRAGMENT_CLIP"] += sec["vert_smooth"]
    sections["FRAGMENT_MAIN"] = sec["frag_main"]
    return d, {**sections, "FRAGMENT_DECLARATIONS": (vert_decl, frag_decl)}


_sections = {}


def _glsl_sections(filename):
    """A shaders/ file's sections by name (each starts with a line `//--- name`)."""
    if filename not in _sections:
        found, name = {}, None
        for line in shader_source(filename).splitlines(keepends=True):
            if line.startswith("//--- "):
                name = line[6:].strip()
                found[name] = ""
            elif name is not None:
                found[name] += line
        _sections[filename] = found
    return _sections[filename]


def _lighting_sections():
    """shaders/lighting.glsl's sections by name."""
    return _glsl_sections("lighting.glsl")


_PIXEL_VARYINGS = ("vec4 v_eye", "vec3 v_n", "float v_nlen")


def lighting_glsl(key: Optional[LightingKey], pixel: bool = False, fragment: bool = False):
    """(declarations, body, #defines) of the vertex stage for a lighting key; with
    fragment, the fragment stage's (its code only for per-pixel lighting). Per pixel,
    the vertex stage passes the eye position, the normal and the material sources
    (colour, per-vertex materials) the fragment stage lights with."""
    if key is None or (fragment and not pixel):
        return "", "", []
    sec = _lighting_sections()
    extra = ["#define LIGHTING"] + (["#define PIXEL_LIGHTING"] if pixel else [])
    if key.two_side:
        extra.append("#define TWO_SIDE")
    if key.separate_specular:
        extra.append("#define SEPARATE_SPECULAR")
    if key.light_flags:
        extra.append("#define LIGHT_FLAGS")
    vm, cm = key.vertex_material, key.color_material
    color, mat = ("v_color", "v_m[{}]") if pixel else ("color", "a_m{}")
    d = []
    for flag, name in ((key.local_viewer, "LOCAL_VIEWER"), (key.normalize, "NORMALIZE"),
                       (key.rescale_normal, "RESCALE"), (key.shininess_zero, "SHININESS_ZERO"),
                       (vm, "VERTEX_MATERIAL"),
                       (key.local_viewer or any(light.positional for light in key.lights), "EYE_POSITION")):
        if flag:
            d.append(f"#define {name}")
    # Where each material term comes from: the vertex colour (colour material),
    # the per-vertex material stream, or uniforms (with products from the CPU).
    for f, side in enumerate("FB"):
        varying = False
        for t, term in enumerate(("AMB", "DIF", "SPE", "EMI")):
            uniform = f"u_lm[{lt.LM_MAT + 4 * f + t}]"
            if (f, t) in cm:
                src = color
            elif vm:
                src = mat.format(4 * f + t)
            else:
                src = uniform
            per_vertex = src != uniform
            varying |= per_vertex and t != lt.SPE
            d.append(f"#define M_{term}_{side} {src}")
            prod = f"(L({10 + t}).xyz * {src}.xyz)" if per_vertex else f"L({4 + 3 * f + t}).xyz"
            if t != lt.EMI:
                d.append(f"#define P_{term}_{side} {prod}")
        d.append(f"#define M_SHI_{side} " + (f"{mat.format(8)}.{'xy'[f]}" if vm else f"u_lm[{lt.LM_SHININESS}].{'xy'[f]}"))
        d.append(f"#define SCENE_VAR_{side} {int(varying)}")
    decl = "\n".join(d) + "\n" + sec["declarations"]
    if pixel:
        varyings = list(_PIXEL_VARYINGS) + ["vec4 v_color"] * bool(cm) + ["vec4 v_m[9]"] * bool(vm)
        decl += "".join(f"{'in' if fragment else 'out'} {v};\n" for v in varyings)
        if not fragment:
            copies = ["    v_color = color;\n"] * bool(cm) + [f"    v_m[{i}] = a_m{i};\n" for i in range(9) if vm]
            return decl + sec["vertex_inputs"], sec["transform"] + sec["pixel_out"] + "".join(copies), extra
    body = [sec["pixel_in"] if pixel else sec["transform"], sec["begin"]]
    for light in key.lights:
        body.append(f"#undef LI\n#undef LP\n#undef LS\n#undef LA\n#define LI {light.index}\n"
                    f"#define LP {int(light.positional)}\n#define LS {int(light.spot)}\n"
                    f"#define LA {int(light.attenuated)}\n")
        body.append(sec["light"])
    body.append(sec["end"])
    return decl + ("" if pixel else sec["vertex_inputs"]), "".join(body), extra


class Programs:
    """Compiled programs by key. `compiled` counts compilations (tests use it)."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.cache = {}
        self.compiled = 0

    def get(self, key: Key):
        prog = self.cache.get(key)
        if prog is None:
            vert, frag = generate(key)
            prog = self.ctx.program(vertex_shader=vert, fragment_shader=frag)
            self.cache[key] = prog
            self.compiled += 1
        return prog
