"""glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib, as Mesa's
main/attrib.c.

A table maps each attribute group (a GL_*_BIT) to (save, restore) pairs: save(state)
returns a snapshot, restore(state, snapshot) puts it back. State owned by a module
registers its own entries with `register` (or `register_client`), so a module that
adds state adds its entry, nothing else changes. The groups' contents are GL 2.1's
tables 6.5 to 6.31 ("attribute" column), as Mesa saves them.

Both stacks are 16 deep (Mesa's MAX_ATTRIB_STACK_DEPTH / MAX_CLIENT_ATTRIB_STACK_DEPTH):
pushing a 17th sets GL_STACK_OVERFLOW, popping an empty stack GL_STACK_UNDERFLOW,
either between glBegin and glEnd GL_INVALID_OPERATION (the client calls are allowed
there, as Mesa allows them), and nothing changes then. A pop flushes the batch, then
puts back every group the matching push saved, and marks the derived state (uniform
caches, the program key, the raster state the renderer set) to be made again.
"""
import copy

from .enums import GL

E_OP, E_OVER, E_UNDER = GL["GL_INVALID_OPERATION"], GL["GL_STACK_OVERFLOW"], GL["GL_STACK_UNDERFLOW"]
MAX_DEPTH = 16

GROUPS = {}             # bit -> [(save, restore)]
CLIENT_GROUPS = {}


def register(bit, save, restore, table=None):
    """Add a (save, restore) entry to the attribute group `bit`."""
    (GROUPS if table is None else table).setdefault(bit, []).append((save, restore))


def register_client(bit, save, restore):
    register(bit, save, restore, CLIENT_GROUPS)


class Stacks:
    """One context's attribute stacks (kept on its State as `attrib`)."""

    def __init__(self):
        self.server = []        # [(mask, [(restore, snapshot)])]
        self.client = []


def _stacks(state):
    st = state.__dict__.get("_attrib_stacks")
    if st is None:
        st = state.__dict__["_attrib_stacks"] = Stacks()
    return st


def depth(state, client=False):
    st = _stacks(state)
    return len(st.client if client else st.server)


def _push(state, mask, groups, stack):
    saved = []
    for bit, entries in groups.items():
        if mask & bit:
            for save, restore in entries:
                saved.append((restore, save(state)))
    stack.append((mask, saved))


def push_attrib(state, mask):
    if state.inside_begin_end():
        return E_OP
    st = _stacks(state)
    if len(st.server) >= MAX_DEPTH:
        return state.fail(E_OVER)
    if state.rec:
        state.flush()
    _push(state, int(mask), GROUPS, st.server)


def pop_attrib(state):
    if state.inside_begin_end():
        return E_OP
    st = _stacks(state)
    if not st.server:
        return state.fail(E_UNDER)
    state.changing(raster=True)
    if state.caps[GL["GL_COLOR_MATERIAL"]]:     # the material holds the tracked colour now
        state.light.mat = state.light.materials()
    _, saved = st.server.pop()
    for restore, snap in saved:
        restore(state, snap)
    _derived_changed(state)


def push_client_attrib(state, mask):
    st = _stacks(state)
    if len(st.client) >= MAX_DEPTH:
        return state.fail(E_OVER)
    _push(state, int(mask), CLIENT_GROUPS, st.client)


def pop_client_attrib(state):
    st = _stacks(state)
    if not st.client:
        return state.fail(E_UNDER)
    _, saved = st.client.pop()
    for restore, snap in saved:
        restore(state, snap)


def _derived_changed(state):
    """What other modules derive from their state is made again at the next draw."""
    state.version += 1
    state.light.serial += 1
    state.light._cache = None
    state.textures.serial += 1
    state.textures._key = None
    state.frag.serial += 1
    state.frag._clip = None


# ---- helpers ---------------------------------------------------------------------------

def _fields(part, names):
    """(save, restore) of attributes `names` of state.<part> (part None: the State; a
    dotted part such as "textures.store" names a part of a part)."""
    def obj(state):
        for p in ([] if part is None else part.split(".")):
            state = getattr(state, p)
        return state

    def save(state):
        o = obj(state)
        return [copy.deepcopy(getattr(o, n)) for n in names]

    def restore(state, snap):
        o = obj(state)
        for n, v in zip(names, snap):
            setattr(o, n, copy.deepcopy(v))
    return save, restore


def _caps(*names_or_values):
    caps = [GL[c] if isinstance(c, str) else c for c in names_or_values]

    def save(state):
        return [state.caps[c] for c in caps]

    def restore(state, snap):
        for c, v in zip(caps, snap):
            state.caps[c] = v
    return save, restore


B = GL   # GL_*_BIT values


# ---- the State's own (state.py) ------------------------------------------------------------

_RASTER = ("pos", "valid", "color", "secondary", "tex", "distance")


def _save_current(state):
    r = state.raster
    return (state.color, state.normal, state.tex, state.edge_flag, state.frag.fog_coord,
            [getattr(r, n) for n in _RASTER])


def _restore_current(state, snap):
    color, normal, tex, edge, fog, raster = snap
    state.set_color(*color)
    state.set_normal(*normal)
    state.set_texcoord(*tex)
    state.set_edge_flag(edge)
    state.frag.fog_coord = fog
    for n, v in zip(_RASTER, raster):
        setattr(state.raster, n, v)


def _save_raster_zoom(state):
    return state.raster.zoom


def _restore_raster_zoom(state, snap):
    state.raster.zoom = snap


_LIGHT_CAPS = ["GL_LIGHTING", "GL_COLOR_MATERIAL"] + [GL["GL_LIGHT0"] + i for i in range(8)]

register(B["GL_CURRENT_BIT"], _save_current, _restore_current)
register(B["GL_POINT_BIT"], *_fields(None, ["point_size"]))
register(B["GL_POINT_BIT"], *_caps("GL_POINT_SMOOTH", "GL_POINT_SPRITE"))
register(B["GL_LINE_BIT"], *_fields(None, ["line_width"]))
register(B["GL_LINE_BIT"], *_caps("GL_LINE_SMOOTH", "GL_LINE_STIPPLE"))
register(B["GL_POLYGON_BIT"], *_fields(None, ["cull_face", "front_face", "polygon_mode"]))
register(B["GL_POLYGON_BIT"], *_caps("GL_CULL_FACE", "GL_POLYGON_SMOOTH", "GL_POLYGON_STIPPLE",
                                     "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT"))
register(B["GL_PIXEL_MODE_BIT"], *_fields(None, ["read_buffer"]))
register(B["GL_PIXEL_MODE_BIT"], _save_raster_zoom, _restore_raster_zoom)
register(B["GL_LIGHTING_BIT"], *_fields(None, ["shade_model"]))     # (Mesa saves no provoking vertex)
register(B["GL_LIGHTING_BIT"], *_caps(*_LIGHT_CAPS))
register(B["GL_DEPTH_BUFFER_BIT"], *_fields(None, ["depth_func", "clear_depth", "depth_mask"]))
register(B["GL_DEPTH_BUFFER_BIT"], *_caps("GL_DEPTH_TEST"))
register(B["GL_STENCIL_BUFFER_BIT"], *_fields(None, ["clear_stencil"]))
register(B["GL_STENCIL_BUFFER_BIT"], *_caps("GL_STENCIL_TEST"))
register(B["GL_VIEWPORT_BIT"], *_fields(None, ["viewport"]))
register(B["GL_TRANSFORM_BIT"], *_caps("GL_NORMALIZE", "GL_RESCALE_NORMAL",
                                       *[GL["GL_CLIP_PLANE0"] + i for i in range(8)]))


def _save_matrix_mode(state):
    return state.matrix_mode


def _restore_matrix_mode(state, mode):
    state.matrix_mode = mode
    state.stack = state.stacks[mode]


register(B["GL_TRANSFORM_BIT"], _save_matrix_mode, _restore_matrix_mode)
_LIGHTS = {GL["GL_LIGHT0"] + i for i in range(8)}


def _restore_enables(state, snap):
    # Mesa's pop_enable_group (attrib.c) saves the GL_LIGHTi enables but puts none back
    state.caps.update({c: v for c, v in snap.items() if c not in _LIGHTS})


register(B["GL_ENABLE_BIT"], lambda s: dict(s.caps), _restore_enables)
register(B["GL_COLOR_BUFFER_BIT"], *_fields(None, ["draw_buffer", "color_mask", "clear_color"]))
register(B["GL_COLOR_BUFFER_BIT"], *_caps("GL_ALPHA_TEST", "GL_BLEND", "GL_DITHER", "GL_COLOR_LOGIC_OP",
                                          "GL_INDEX_LOGIC_OP"))
register(B["GL_HINT_BIT"], *_fields(None, ["hints"]))
register(B["GL_SCISSOR_BIT"], *_fields(None, ["scissor"]))
register(B["GL_SCISSOR_BIT"], *_caps("GL_SCISSOR_TEST"))
register(B["GL_MULTISAMPLE_BIT"], *_caps("GL_MULTISAMPLE", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE",
                                         "GL_SAMPLE_COVERAGE"))

# ---- lighting (lighting.py) -------------------------------------------------------------


def _save_lighting(state):
    L = state.light
    return (L.color.copy(), L.position.copy(), L.spot_dir.copy(), list(L.exponent), list(L.cutoff),
            L.atten.copy(), L.model_ambient.copy(), L.local_viewer, L.two_side, L.color_control,
            L.materials(), copy.deepcopy(L.indexes), L.cm_face, L.cm_mode, L.cm_terms)


def _restore_lighting(state, snap):
    L = state.light
    (L.color, L.position, L.spot_dir, L.exponent, L.cutoff, L.atten, L.model_ambient, L.local_viewer,
     L.two_side, L.color_control, L.mat, L.indexes, L.cm_face, L.cm_mode, L.cm_terms) = copy.deepcopy(snap)


register(B["GL_LIGHTING_BIT"], _save_lighting, _restore_lighting)

# ---- per-fragment state (fragment.py) -----------------------------------------------------

register(B["GL_COLOR_BUFFER_BIT"], *_fields("frag", ["blend", "blend_eq", "blend_color", "alpha_func",
                                                     "alpha_ref", "logic_op"]))
register(B["GL_STENCIL_BUFFER_BIT"], *_fields("frag", ["stencil_func", "stencil_op", "stencil_writemask"]))
register(B["GL_POLYGON_BIT"], *_fields("frag", ["offset"]))
register(B["GL_POLYGON_STIPPLE_BIT"], *_fields("frag", ["polygon_stipple"]))
register(B["GL_LINE_BIT"], *_fields("frag", ["line_stipple"]))
register(B["GL_VIEWPORT_BIT"], *_fields("frag", ["depth_range"]))
register(B["GL_TRANSFORM_BIT"], *_fields("frag", ["planes"]))
register(B["GL_FOG_BIT"], *_fields("frag", ["fog_mode", "fog_density", "fog_start", "fog_end", "fog_color",
                                            "fog_index", "fog_src", "fog_distance"]))
register(B["GL_FOG_BIT"], *_caps("GL_FOG"))

# ---- textures (textures.py) -------------------------------------------------------------

_TEX_PARAMS = ("min_filter", "mag_filter", "wrap", "border", "min_lod", "max_lod", "base_level", "max_level",
               "priority", "generate_mipmap")
_TEX_CAPS = ["GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP",
             "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T", "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q"]


def _save_textures(state):
    t = state.textures
    bound = {target: (tex, {p: copy.deepcopy(getattr(tex, p)) for p in _TEX_PARAMS}) for target, tex in t.bound.items()}
    return copy.deepcopy(t.unit), bound


def _restore_textures(state, snap):
    t = state.textures
    unit, bound = snap
    t.unit = copy.deepcopy(unit)
    for target, (tex, params) in bound.items():
        # a texture deleted since is not bound again (Mesa binds the default then)
        if tex.name != 0 and t.objects.get(tex.name) is not tex:
            t.bound[target] = t.defaults[target]
            continue
        t.bound[target] = tex
        for p, v in params.items():
            setattr(tex, p, copy.deepcopy(v))
        tex.dirty = True


register(B["GL_TEXTURE_BIT"], _save_textures, _restore_textures)
register(B["GL_TEXTURE_BIT"], *_caps(*_TEX_CAPS))

# ---- evaluators (evaluators.py) and display lists (lists.py) ------------------------------


def _save_eval(state):
    """The grids (the enables are below); not the maps' control points, which Mesa keeps
    outside its eval attribute group (ctx->EvalMap)."""
    ev = state.evaluators
    return ev.grid1, ev.grid2


def _restore_eval(state, snap):
    state.evaluators.grid1, state.evaluators.grid2 = snap


def _eval_caps():
    from . import evaluators as ev
    return list(ev.CAPS)


register(B["GL_EVAL_BIT"], _save_eval, _restore_eval)
register(B["GL_EVAL_BIT"], *_caps(*_eval_caps()))


def _save_list_base(state):
    from . import lists
    return lists.registry(state).base


def _restore_list_base(state, base):
    from . import lists
    lists.registry(state).base = base


register(B["GL_LIST_BIT"], _save_list_base, _restore_list_base)

# ---- client state -------------------------------------------------------------------------

register_client(B["GL_CLIENT_PIXEL_STORE_BIT"], *_fields("textures.store", ["unpack", "pack"]))
# GL_CLIENT_VERTEX_ARRAY_BIT: its entry registers with the vertex arrays (arrays.py)
