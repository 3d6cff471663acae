"""State key -> generated program, cached; and the renderer that draws batches.

As Mesa's ffvertex_prog.c: a small key decides which shader code exists;
everything else is uniform data; a dict lookup finds the compiled program.
"""
from collections import OrderedDict
from importlib import resources
from pathlib import Path
from typing import NamedTuple

import numpy as np

from . import batch as B
from . import matrices as mx
from .enums import GL

_SHADER_DIR = Path(__file__).resolve().parent.parent / "shaders"


def shader_source(name):
    """A GLSL file from shaders/ (the source tree, or fixedgl/shaders in a wheel)."""
    path = _SHADER_DIR / name
    if path.exists():
        return path.read_text()
    return resources.files("fixedgl").joinpath("shaders", name).read_text()


class Key(NamedTuple):
    """What selects the program's code. Colours, matrices and positions are uniforms."""
    flat: bool = False
    uniform_color: bool = False
    points: bool = False        # GL 1.x point rasterization (not sprites)
    lighting: tuple = None      # Lighting.key(): None when lighting is off


def key_for(state, uniform_color=False, points=False):
    return Key(state.shade_model == GL["GL_FLAT"], uniform_color, points, state.light.key())


def generate(key):
    """GLSL (vertex, fragment) sources for a key."""
    from .lighting import glsl   # lighting code generation lives with its state
    defines = ["#version 330", "#define SHADE " + ("flat" if key.flat else "")]
    if key.uniform_color:
        defines.append("#define UNIFORM_COLOR")
    if key.points:
        defines.append("#define LEGACY_POINTS")
    decl, body, extra = glsl(key.lighting)
    defines += extra
    head = "\n".join(defines) + "\n"
    vert = head + shader_source("ff.vert").replace("//@DECLARATIONS", decl).replace("//@LIGHTING", body)
    frag = head + shader_source("ff.frag")
    return vert, frag


class Programs:
    """Compiled programs by key. `compiled` counts compilations (tests use it)."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.cache = {}
        self.compiled = 0

    def get(self, key):
        prog = self.cache.get(key)
        if prog is None:
            vert, frag = generate(key)
            prog = self.ctx.program(vertex_shader=vert, fragment_shader=frag)
            self.cache[key] = prog
            self.compiled += 1
        return prog


MESH_CACHE = 512               # shapes kept in GPU buffers
_ATTRS = (("a_pos", 16), ("a_color", 16), ("a_normal", 12), ("a_tex", 16))
STRIDE = 4 + B.ATTR_WIDTH   # floats per vertex: position, then the attributes


def pack(pos, attrs):
    return np.ascontiguousarray(np.hstack([pos, attrs]), dtype=np.float32)


class Geometry:
    """Vertices in a GPU buffer plus their draws: a flushed batch, a shape, a display list."""

    def __init__(self, renderer, pos, attrs, runs):
        self.pos = pos
        self.attrs = attrs
        self.segments = B.assemble(runs)
        self.vbo = renderer.ctx.buffer(pack(pos, attrs).tobytes()) if len(pos) else None
        self.ibos = {}
        self.vaos = {}
        self._indices = {}

    def indices(self, i, flat):
        """Element indices of segment i (cached per shade model: quads split differently)."""
        k = (i, flat and self._has_quads(i))
        idx = self._indices.get(k)
        if idx is None:
            idx = self._indices[k] = B.indices(self.segments[i][1], flat)
        return idx

    def _has_quads(self, i):
        return any(g[0] == B.QUADS for g in self.segments[i][1])

    def release(self):
        for o in list(self.vaos.values()) + list(self.ibos.values()) + [self.vbo]:
            if o is not None:
                o.release()


class Renderer:
    """Draws geometry with the program and raster state a State asks for."""

    def __init__(self, ctx, gl):
        self.ctx = ctx
        self.gl = gl
        self.programs = Programs(ctx)
        self.applied = None
        self.draws = 0            # draw calls issued (tests and benchmarks read it)
        self.meshes = OrderedDict()   # cached Geometry of shapes, by the caller's key, LRU

    # -- state ---------------------------------------------------------------

    def apply(self, state):
        """Set the GL raster state for drawing, when it changed since last time."""
        if self.applied == state.version:
            return
        gl, c = self.gl, state.caps
        gl.Viewport(*state.viewport)
        gl.Scissor(*state.scissor)
        self._cap(GL["GL_SCISSOR_TEST"], c[GL["GL_SCISSOR_TEST"]])
        self._cap(GL["GL_DEPTH_TEST"], c[GL["GL_DEPTH_TEST"]])
        gl.DepthFunc(state.depth_func)
        gl.DepthMask(state.depth_mask)
        gl.ColorMask(*state.color_mask)
        self._cap(GL["GL_CULL_FACE"], c[GL["GL_CULL_FACE"]])
        gl.CullFace(state.cull_face)
        gl.FrontFace(state.front_face)
        gl.LineWidth(state.line_width)
        gl.PointSize(max(1.0, float(round(state.point_size))))
        self.applied = state.version

    def _cap(self, cap, on):
        (self.gl.Enable if on else self.gl.Disable)(cap)

    def clear(self, state, mask):
        self.apply(state)
        gl = self.gl
        gl.ClearColor(*state.clear_color)
        gl.ClearDepth(state.clear_depth)
        gl.ClearStencil(state.clear_stencil)
        gl.Clear(mask)

    # -- drawing -------------------------------------------------------------

    def draw_batch(self, state):
        pos, attrs, runs = state.rec.take()
        geo = Geometry(self, pos, attrs, runs)
        try:
            self.draw(state, geo)
        finally:
            geo.release()

    def draw_mesh(self, state, key, build):
        """Draw a cached mesh; build() gives its primitives the first time."""
        geo = self.meshes.get(key)
        if geo is None:
            pos, attrs, runs = B.pack_primitives(build(), state.normal, state.tex)
            geo = self.meshes[key] = Geometry(self, pos, attrs, runs)
            if len(self.meshes) > MESH_CACHE:
                self.meshes.popitem(last=False)[1].release()
        else:
            self.meshes.move_to_end(key)
        self.draw(state, geo, uniform_color=True)

    def draw(self, state, geo, uniform_color=False):
        if geo.vbo is None:
            return
        self.apply(state)
        mvp = mx.mul(state.projection, state.modelview)
        pm = state.polygon_mode
        fill = pm[0] == pm[1] == GL["GL_FILL"]
        flat = state.shade_model == GL["GL_FLAT"]
        for i, (cls, groups) in enumerate(geo.segments):
            if cls == 2 and not fill:
                self._draw_polygon_modes(state, geo, groups, mvp, uniform_color)
            else:
                prog, key = self.program(state, mvp, uniform_color, cls == 0)
                self._elements(geo, prog, key, ("s", i, flat), geo.indices(i, flat), cls)

    def program(self, state, mvp, uniform_color, points):
        """The program for the state, with its uniforms set."""
        key = key_for(state, uniform_color, points)
        prog = self.programs.get(key)
        prog["u_mvp"].write(mvp.T.tobytes())
        if uniform_color:
            prog["u_color"].value = tuple(state.color)
        if points:
            prog["u_viewport"].value = tuple(float(v) for v in state.viewport)
            prog["u_point_size"].value = max(1.0, float(round(state.point_size)))
        state.light.uniforms(prog)
        return prog, key

    _MODES = {0: 0x0000, 1: 0x0001, 2: 0x0004}

    def _elements(self, geo, prog, key, slot, idx, cls, back=False):
        """Draw indices of one class; slot None draws them once without caching."""
        if not len(idx):
            return
        ibo = geo.ibos.get(slot)
        if ibo is None:
            ibo = self.ctx.buffer(np.ascontiguousarray(idx, dtype=np.uint32).tobytes())
            if slot is not None:
                geo.ibos[slot] = ibo
        vao = geo.vaos.get((key, slot))
        if vao is None:
            fmt, names = [], []
            for name, size in _ATTRS:
                if name in prog:
                    fmt.append(f"{size // 4}f")
                    names.append(name)
                else:
                    fmt.append(f"{size}x")
            vao = self.ctx.vertex_array(
                prog, [(geo.vbo, " ".join(fmt), *names)], index_buffer=ibo, index_element_size=4)
            if slot is not None:
                geo.vaos[(key, slot)] = vao
        if "u_back" in prog:
            prog["u_back"].value = back
        vao.render(self._MODES[cls])
        self.draws += 1
        if slot is None:
            vao.release()
            ibo.release()

    def _draw_polygon_modes(self, state, geo, groups, mvp, uniform_color):
        """GL_LINE / GL_POINT polygon modes: facing and culling per polygon on the CPU."""
        tris, tpoly, edges, epoly, npoly = B.polygons(groups, state.shade_model == GL["GL_FLAT"])
        clip = geo.pos.astype(np.float64) @ mvp.T.astype(np.float64)
        with np.errstate(all="ignore"):
            w = np.where(clip[:, 3] == 0, 1e-30, clip[:, 3])
            x = clip[:, 0] / w * state.viewport[2]
            y = clip[:, 1] / w * state.viewport[3]
        a, b = edges[:, 0], edges[:, 1]
        area = np.bincount(epoly, weights=x[a] * y[b] - x[b] * y[a], minlength=npoly)
        ccw = area > 0
        front = ccw if state.front_face == GL["GL_CCW"] else ~ccw
        culled = np.zeros(npoly, bool)
        if state.caps[GL["GL_CULL_FACE"]]:
            cf = state.cull_face
            if cf in (GL["GL_FRONT"], GL["GL_FRONT_AND_BACK"]):
                culled |= front
            if cf in (GL["GL_BACK"], GL["GL_FRONT_AND_BACK"]):
                culled |= ~front
        self._cap(GL["GL_CULL_FACE"], False)
        for face, sel in ((0, front & ~culled), (1, ~front & ~culled)):
            mode = state.polygon_mode[face]
            prog, key = self.program(state, mvp, uniform_color, mode == GL["GL_POINT"])
            if mode == GL["GL_FILL"]:
                self._elements(geo, prog, key, None, tris[sel[tpoly]], 2)
            elif mode == GL["GL_LINE"]:
                self._elements(geo, prog, key, None, edges[sel[epoly]], 1, back=face == 1)
            else:
                self._elements(geo, prog, key, None, edges[sel[epoly], 0], 0, back=face == 1)
        self._cap(GL["GL_CULL_FACE"], state.caps[GL["GL_CULL_FACE"]])
