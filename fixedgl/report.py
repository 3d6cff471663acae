"""The speed-against-error report: `python -m fixedgl.bench --report DIR [--quick]`.

Per scene, in one run on one machine:
  fixedgl       headless, error checking on (as users get it);
  PyOpenGL      Mesa's own fixed function, error checking off (as its docs advise for
                speed), each scene in a fresh worker process;
  floor         the same geometry through raw moderngl: buffers uploaded once, one
                hand-written shader (per-vertex lighting; its light count and texturing
                constants), the fewest draw calls (instancing for repeated shapes, each
                instance's modelview made before the frame is timed): as fast as this
                stack goes;
  error         fixedgl's frame against PyOpenGL's (Mesa) at the same frame: the worst
                channel difference in levels of 255, and the share of pixels within 1.
Options (fixedgl.hint), each a point and a row: per-pixel lighting, specialize off (one
program for all lights, all 8 evaluated), batching off, instancing off; their frame time and error against
Mesa, and where a scene refines (bench.FINE) against the "true" image too: the same frame
finely tessellated, per-vertex (fixedgl's default, Mesa's pixels), which per-pixel
lighting approaches and the exact default does not. The options and the default run
OPTION_ROUNDS times interleaved, and the chart and the options table take the best time
of each (the scene table and the CSV's default row: the default's first run).
Scaling: frame time against vertices per frame (the immediate floor) and draw calls per
frame (one quad per glBegin/glEnd), for fixedgl, PyOpenGL and the floor; the peak memory
of one frame of the largest floor (one glBegin/glEnd), each backend in a fresh process.
Jobs: frames per second of fixedgl.render on demos/animated.py with 1, 2 and 4 processes.

Writes DIR/report.md, DIR/report.csv, DIR/speed_vs_error.png and DIR/scaling.png.
A frame's time includes glFinish and reading one pixel back, as bench.py times it.
"""
from __future__ import annotations

import csv
import math
import multiprocessing as mp
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from . import bench
from .freeglut.frames import Progress

SCENES = ["floor", "humanoids", "teapots", "lights1", "lights8", "texfloor", "floorlist", "animated", "spotquad"]
# option name -> fixedgl.hint arguments, and whether it applies to lit scenes only
OPTIONS = {"per-pixel lighting": (dict(lighting="pixel"), True), "specialize off": (dict(specialize=False), True),
           "batching off": (dict(batching=False), False), "instancing off": (dict(instancing=False), False)}
IMAGE_FRAME = 7            # the frame whose pixels are compared
FLOOR_SCENES = {"floor", "humanoids", "teapots", "lights1", "lights8", "texfloor", "floorlist", "animated"}
ANIMATED_FRAMES = 100
OPTION_ROUNDS = 3          # the options' runs, interleaved with the default's (quick: 1)      # the course-style program's headless run (quick: 10)


# ---- one scene in a worker process (PyOpenGL or the floor) -----------------------------------

def _spawn(target, *args):
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    p = ctx.Process(target=target, args=(*args, q), daemon=True)
    p.start()
    result = q.get()
    p.join(10)
    if "_error" in result:
        raise RuntimeError(result["_error"])
    return result


def _read_image(gl, size):
    w, h = size
    data = gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(bytes(data), dtype=np.uint8).reshape(h, w, 4).copy()


def _ref_worker(kind, jobs, size, out):
    """PyOpenGL with error checking off: jobs is [(what, arg, frames)], what 'scene',
    'vertices' or 'calls'; returns {key: (seconds per frame, image or None)}."""
    try:
        os.environ["PYOPENGL_PLATFORM"] = "egl" if kind == "egl" else "glx"
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        import OpenGL
        OpenGL.ERROR_CHECKING = False
        from OpenGL import GL, GLU, GLUT
        if kind == "egl":
            bench._egl_pbuffer(*size)
        else:
            bench._glut_window(*size)
        gl = bench._namespace(GL, GLU, GLUT)
        gl.glViewport(0, 0, *size)
        out.put({"result": _run_jobs(gl, jobs, size), "_renderer": GL.glGetString(GL.GL_RENDERER).decode()})
    except Exception as e:      # reported by the parent
        out.put({"_error": f"PyOpenGL ({kind}): {type(e).__name__}: {e}"})


def _scene_fn(what, arg):
    if what == "scene":
        return bench.SCENES[arg][0]
    if what == "fine":
        return bench.FINE[arg]
    if what == "vertices":
        n = max(1, int(round(math.sqrt(arg / 4))))
        return lambda gl, frame: bench.floor(gl, frame, n)
    return lambda gl, frame: bench._small_batches(gl, frame, int(arg))


def _max_rss():
    """This process's peak RSS: VmHWM where Linux gives it (getrusage's ru_maxrss keeps
    the parent's peak across exec, so a spawned worker would start at the report's)."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    import resource
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def _run_jobs(gl, jobs, size):
    result = {}
    for what, arg, frames in jobs:
        if what == "peak":      # (peak RSS, RSS peak before it) of one frame of the `arg`-vertex floor
            _scene_fn("vertices", 1e3)(gl, 0)        # programs compiled, buffers made
            gl.glFinish()
            before = _max_rss()
            _scene_fn("vertices", arg)(gl, 0)
            gl.glFinish()
            result[(what, arg)] = (_max_rss(), before)
            continue
        fn = _scene_fn(what, arg)
        t = bench._time_frames(fn, gl, frames)
        image = None
        if what in ("scene", "fine"):
            fn(gl, IMAGE_FRAME)
            gl.glFinish()
            image = _read_image(gl, size)
        result[(what, arg)] = (t, image)
    return result


def run_reference(kind, jobs, size):
    r = _spawn(_ref_worker, kind, jobs, size)
    return r["result"], r["_renderer"]


def _ours_worker(jobs, size, out):
    """fixedgl in a fresh process (the memory job)."""
    try:
        from fixedgl import GL, GLU, GLUT, context
        context.create_headless(*size)
        out.put({"result": _run_jobs(bench._namespace(GL, GLU, GLUT), jobs, size)})
    except Exception as e:      # reported by the parent
        out.put({"_error": f"fixedgl: {type(e).__name__}: {e}"})


def run_ours(jobs, size, **hints):
    """fixedgl in this process: each job on a fresh state, under the options hinted."""
    import fixedgl
    from fixedgl import GL, GLU, GLUT, context, current
    saved = fixedgl.hint(**hints)
    try:
        ctx = current.context() or context.create_headless(*size)
        gl = bench._namespace(GL, GLU, GLUT)
        result = {}
        for job in jobs:
            ctx.reset(*size)
            result.update(_run_jobs(gl, [job], size))
        return result, ctx.mgl.info.get("GL_RENDERER", "?"), fixedgl
    finally:
        fixedgl.hint(**saved)


# ---- the floor: raw moderngl ------------------------------------------------------------------

_VS = """
#version 330
uniform mat4 proj;
uniform int nlights;
uniform vec4 lpos[8];
uniform vec3 ldiff[8];
uniform vec3 tint;
in vec3 in_pos; in vec3 in_nrm; in vec3 in_col; in vec2 in_uv;
in vec4 m0; in vec4 m1; in vec4 m2; in vec4 m3; in vec3 i_col;
out vec3 v_col; out vec2 v_uv;
void main() {
    mat4 mv = mat4(m0, m1, m2, m3);     // the view times the instance's model, made on the CPU
    vec4 eye = mv * vec4(in_pos, 1.0);
    vec3 c = in_col * i_col * tint;
    if (nlights > 0) {
        vec3 n = normalize(mat3(mv) * in_nrm);
        vec3 acc = 0.2 * c;
        for (int i = 0; i < nlights; i++) {
            vec3 L = normalize(lpos[i].xyz - eye.xyz);
            float d = max(dot(n, L), 0.0);
            acc += d * ldiff[i] * c;
            if (d > 0.0) acc += 0.7 * pow(max(dot(n, normalize(L + vec3(0.0, 0.0, 1.0))), 0.0), 40.0);
        }
        c = acc;
    }
    v_col = c; v_uv = in_uv;
    gl_Position = proj * eye;
}
"""
_FS = """
#version 330
uniform bool textured;
uniform sampler2D tex;
in vec3 v_col; in vec2 v_uv;
out vec4 color;
void main() { color = vec4(v_col, 1.0) * (textured ? texture(tex, v_uv) : vec4(1.0)); }
"""


def _persp(fovy, aspect, near, far):
    f = 1.0 / math.tan(math.radians(fovy) / 2)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]])


def _look(eye, at, up=(0.0, 1.0, 0.0)):
    eye, at, up = (np.array(v, float) for v in (eye, at, up))
    f = at - eye
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.identity(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    return m @ _translate(*(-eye))


def _translate(x, y, z):
    m = np.identity(4)
    m[:3, 3] = (x, y, z)
    return m


def _scale(x, y, z):
    return np.diag([x, y, z, 1.0])


def _roty(deg):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def _verts(pos, nrm=None, col=None, uv=None):
    """Interleaved 3f position, 3f normal, 3f colour, 2f texcoord."""
    n = len(pos)
    cols = [np.asarray(pos, "f4").reshape(n, 3),
            np.zeros((n, 3), "f4") if nrm is None else np.asarray(nrm, "f4").reshape(n, 3),
            np.ones((n, 3), "f4") if col is None else np.asarray(col, "f4").reshape(n, 3),
            np.zeros((n, 2), "f4") if uv is None else np.asarray(uv, "f4").reshape(n, 2)]
    return np.ascontiguousarray(np.concatenate(cols, axis=1), "f4")


def _grid(n, uv=False):
    """The floor's n x n quads as triangles; checker colours (or texcoords)."""
    s = 20.0 / n
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    x, z = (-10.0 + i * s).ravel(), (-10.0 + j * s).ravel()
    corners = [(0, 0), (0, 1), (1, 1), (0, 0), (1, 1), (1, 0)]
    pos = np.stack([np.stack([x + a * s, np.zeros_like(x), z + b * s], -1) for a, b in corners], 1)
    if uv:
        t = 1.0 / 8
        tc = np.stack([np.stack([i.ravel() * t + a * t, j.ravel() * t + b * t], -1) for a, b in corners], 1)
        return _verts(pos.reshape(-1, 3), uv=tc.reshape(-1, 2))
    odd = ((i + j) & 1).ravel()[:, None]
    col = np.where(odd, [0.9, 0.9, 0.9], [0.2, 0.3, 0.5])
    return _verts(pos.reshape(-1, 3), np.tile([0, 1, 0], (len(pos) * 6, 1)), np.repeat(col, 6, 0))


def _sphere(r, slices, stacks):
    th = np.linspace(0, 2 * np.pi, slices + 1)
    ph = np.linspace(0, np.pi, stacks + 1)
    p = np.stack([np.cos(th)[None] * np.sin(ph)[:, None], np.sin(th)[None] * np.sin(ph)[:, None],
                  np.broadcast_to(np.cos(ph)[:, None], (stacks + 1, slices + 1))], -1)
    a, b, c, d = p[:-1, :-1], p[1:, :-1], p[1:, 1:], p[:-1, 1:]
    tri = np.stack([a, b, c, a, c, d], 2).reshape(-1, 3)
    return _verts(tri * r, tri)


def _mesh(prims):
    mode, pos, nrm, _ = prims[0]
    return _verts(pos, nrm)


def _lights_eye(view, frame, n):
    pos, dif = [], []
    for i in range(n):
        a = 0.8 * i + 0.05 * frame
        pos.append(view @ np.array([5.0 * math.cos(a), 3.0, 5.0 * math.sin(a), 1.0]))
        dif.append(bench.LIGHT_COLORS[i])
    return pos, dif


def _floor_scene(name, arg=None):
    """(draws, clear colour): draws are (vertices, mode, instances(frame), uniforms(frame))
    where instances gives (model matrices, colours) and uniforms a dict."""
    from . import shapes
    one = lambda frame: ([np.identity(4)], [(1.0, 1.0, 1.0)])
    lit1 = lambda view, frame: dict(zip(("lpos", "ldiff"), _lights_eye(view, frame, 1)), nlights=1)
    proj = _persp(45.0, 1.0, 0.5, 100.0)
    if name in ("floor", "floorlist", "texfloor", "vertices"):
        n = 120 if name != "vertices" else max(1, int(round(math.sqrt(arg / 4))))
        view = lambda f: _look((0.0, 6.0, 14.0), (0, 0, 0)) @ _roty(0.5 * f)
        uni = lambda f: dict(proj=proj, view=view(f), nlights=0,
                             textured=name == "texfloor", tint=(0.9, 0.8, 0.7) if name == "texfloor" else (1, 1, 1))
        return [(_grid(n, uv=name == "texfloor"), "triangles", one, uni)], (0, 0, 0)
    if name == "calls":
        n = int(arg)
        side = int(math.sqrt(n))
        d = 20.0 / side
        quad = _verts(np.array([(0, 0, 0), (0.8 * d, 0, 0), (0.8 * d, 0.8 * d, 0), (0, 0, 0),
                                (0.8 * d, 0.8 * d, 0), (0, 0.8 * d, 0)]))
        mats = [_translate(-10.0 + d * (k % side), -10.0 + d * (k // side), 0.0) for k in range(n)]
        cols = [(0.2 + 0.6 * ((k * 7) % 10) / 10.0, 0.5, 0.8) for k in range(n)]
        v = _look((0.0, 0.0, 30.0), (0, 0, 0))
        return [(quad, "triangles", lambda f: (mats, cols), lambda f: dict(proj=proj, view=v, nlights=0))], (0, 0, 0)
    if name == "humanoids":
        parts = [(0.0, 1.5, 0.0, 1.0, 1.4, 0.6), (0.0, 2.6, 0.0, 0.6, 0.6, 0.6), (-0.7, 1.6, 0.0, 0.3, 1.2, 0.3),
                 (0.7, 1.6, 0.0, 0.3, 1.2, 0.3), (-0.3, 0.4, 0.0, 0.35, 1.2, 0.35),
                 (0.3, 0.4, 0.0, 0.35, 1.2, 0.35), (0.0, 0.9, 0.0, 0.9, 0.2, 0.5)]
        v = _look((0.0, 8.0, 18.0), (0, 0, 0))

        def inst(f):
            mats, cols = [], []
            for k in range(36):
                base = _translate(-7.5 + 3.0 * (k % 6), 0.0, -7.5 + 3.0 * (k // 6))
                for j, (x, y, z, sx, sy, sz) in enumerate(parts):
                    mats.append(base @ _translate(x, y, z) @ _roty(5.0 * f + 10.0 * j) @ _scale(sx, sy, sz))
                    cols.append((0.3 + 0.1 * j, 0.5, 0.9 - 0.02 * k))
            return mats, cols
        return [(_mesh(shapes.solid_cube(1.0)), "triangles", inst, lambda f: dict(proj=proj, view=v, **lit1(v, f)))], \
            (0, 0, 0)
    if name == "teapots":
        v = _look((0.0, 9.0, 16.0), (0, 0, 0))
        inst = lambda f: ([_translate(-7.0 + 2.0 * (k % 8), 0.0, -7.0 + 2.0 * (k // 8)) @ _roty(3.0 * f + 11.0 * k)
                           for k in range(64)], [(0.4 + 0.008 * k, 0.6, 0.9 - 0.008 * k) for k in range(64)])
        return [(_mesh(shapes.solid_teapot(0.7)), "triangles", inst,
                 lambda f: dict(proj=proj, view=v, **lit1(v, f)))], (0, 0, 0)
    if name in ("lights1", "lights8"):
        nl = 1 if name == "lights1" else 8
        v = _look((0.0, 2.0, 12.0), (0, 0, 0))
        p2 = _persp(45.0, 1.0, 1.0, 50.0)
        inst = lambda f: ([_translate(-4.5 + 3.0 * (k % 4), -3.0 + 2.0 * (k // 4), 0.0) for k in range(16)],
                          [(0.3 + 0.04 * k, 0.5, 0.9 - 0.04 * k) for k in range(16)])
        uni = lambda f: dict(proj=p2, view=v, nlights=nl, **dict(zip(("lpos", "ldiff"), _lights_eye(v, f, nl))))
        return [(_sphere(0.9, 64, 48), "triangles", inst, uni)], (0, 0, 0)
    if name == "animated":
        v = _look((0.0, 6.0, 20.0), (0.0, 1.0, 0.0))
        p3 = _persp(45.0, 1.0, 1.0, 200.0)
        lines = []
        for i in range(-20, 21, 2):
            lines += [(-20, 0, i), (20, 0, i), (i, 0, -20), (i, 0, 20)]
        line_v = _verts(np.array(lines, float), col=np.tile([0.3, 0.3, 0.3], (len(lines), 1)))
        light = dict(nlights=1, lpos=[v @ np.array([10.0, 20.0, 10.0, 1.0])], ldiff=[(1.0, 1.0, 1.0)])
        pot = lambda f: ([_translate(0.0, 1.5, 0.0) @ _roty((5.0 * f) % 360.0)], [(0.9, 0.5, 0.1)])
        return [(line_v, "lines", one, lambda f: dict(proj=p3, view=v, nlights=0)),
                (_mesh(shapes.solid_teapot(2.0)), "triangles", pot, lambda f: dict(proj=p3, view=v, **light))], \
            (0.9, 0.95, 1.0)
    raise KeyError(name)


def _floor_worker(jobs, size, out):
    try:
        import moderngl
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        ctx = moderngl.create_standalone_context(backend="egl", require=330)
        fbo = ctx.framebuffer(ctx.renderbuffer(size, 4), ctx.depth_renderbuffer(size))
        fbo.use()
        programs = {}           # by light count: a constant, so the loop is unrolled as fixedgl's lights are
        checker = bytes(v for i in range(8) for j in range(8)
                        for v in ((230, 230, 230) if (i + j) & 1 else (50, 80, 130)))
        tex = ctx.texture((8, 8), 3, checker)
        tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
        tex.use(0)
        result = {}
        for what, arg, frames in jobs:
            name = arg if what == "scene" else what
            draws, clear = _floor_scene(name, arg)
            made = []
            for verts, mode, inst, uni in draws:
                lights, textured = uni(0).get("nlights", 0), bool(uni(0).get("textured"))
                if (lights, textured) not in programs:
                    programs[lights, textured] = ctx.program(
                        vertex_shader=_VS.replace("uniform int nlights;", f"const int nlights = {lights};"),
                        fragment_shader=_FS.replace("uniform bool textured;",
                                                    f"const bool textured = {str(textured).lower()};"))
                prog = programs[lights, textured]
                # shared vertices once, an index buffer (each vertex lit once per draw)
                unique, index = np.unique(verts, axis=0, return_inverse=True)
                vbo = ctx.buffer(np.ascontiguousarray(unique, "f4").tobytes())      # uploaded once
                ebo = ctx.buffer(np.ascontiguousarray(index.ravel(), "u4").tobytes())
                n_inst = len(inst(0)[0])
                ibo = ctx.buffer(reserve=n_inst * 19 * 4)
                vao = ctx.vertex_array(prog, [(vbo, "3f 3f 3f 2f", "in_pos", "in_nrm", "in_col", "in_uv"),
                                              (ibo, "4f 4f 4f 4f 3f/i", "m0", "m1", "m2", "m3", "i_col")],
                                       index_buffer=ebo, index_element_size=4, skip_errors=True)
                made.append((vao, ibo, moderngl.LINES if mode == "lines" else moderngl.TRIANGLES, inst, uni, n_inst,
                             prog))

            def prepare(f):
                """Each draw's instance bytes and uniform writes for frame f, made before the
                frame is timed: the floor times the draws, not the numpy that builds them."""
                out = []
                for vao, ibo, mode, inst, uni, n_inst, prog in made:
                    mats, cols = inst(f)
                    u = uni(f)
                    data = np.concatenate([np.array([(u["view"] @ m).T.ravel() for m in mats]), np.array(cols)], 1)
                    writes = []
                    for k, val in u.items():
                        if k not in prog:
                            continue
                        if k == "proj":
                            writes.append((k, np.ascontiguousarray(val.T, "f4").tobytes()))
                        elif k in ("lpos", "ldiff"):
                            arr = np.zeros((8, 4 if k == "lpos" else 3), "f4")
                            arr[:len(val)] = np.array(val)[:, :arr.shape[1]]
                            writes.append((k, arr[:prog[k].array_length].tobytes()))  # as long as the shader uses
                        else:
                            prog[k].value = val
                    out.append(np.ascontiguousarray(data, "f4").tobytes())
                    out.append(writes)
                return out

            def frame(prepared):
                ctx.enable(moderngl.DEPTH_TEST)
                fbo.clear(*clear, 1.0, depth=1.0)
                for (vao, ibo, mode, inst, uni, n_inst, prog), data, writes in zip(made, prepared[0::2], prepared[1::2]):
                    ibo.write(data)
                    for k, b in writes:
                        prog[k].write(b)
                    vao.render(mode, instances=n_inst)
            times = []
            for f in range(-bench.WARMUP, frames):
                prepared = prepare(max(f, 0))
                t = time.perf_counter()
                frame(prepared)
                ctx.finish()
                fbo.read(viewport=(0, 0, 1, 1))
                if f >= 0:
                    times.append(time.perf_counter() - t)
            result[(what, arg)] = (statistics.median(times), None)
            for vao, ibo, *_ in made:
                vao.release()
                ibo.release()
        out.put({"result": result})
    except Exception as e:
        import traceback
        out.put({"_error": f"floor: {type(e).__name__}: {e}\n{traceback.format_exc()}"})


def run_floor(jobs, size):
    return _spawn(_floor_worker, jobs, size)["result"]


# ---- errors, jobs --------------------------------------------------------------------------

def pixel_error(a, b):
    """(worst channel difference in levels, share of pixels within 1 level) of two frames'
    colours. Alpha is left out: the GLUT scenes' reference is a freeglut window without
    an alpha channel (it reads 255), while fixedgl's benchmark context keeps alpha."""
    if a is None or b is None:
        return None, None
    d = np.abs(a[..., :3].astype(np.int16) - b[..., :3].astype(np.int16)).max(axis=-1)
    return int(d.max()), float((d <= 1).mean())


def jobs_fps(frames, jobs=(1, 2, 4)):
    """Frames per second of fixedgl.render on demos/animated.py with each number of jobs."""
    from . import render
    program = Path(__file__).resolve().parent.parent / "demos" / "animated.py"
    if not program.exists():
        return {}
    out = {}
    for n in jobs:
        with tempfile.TemporaryDirectory() as d:
            t = time.perf_counter()
            render.render(str(program), 0, frames, os.path.join(d, "f_%03d.png"), n, quiet=True)
            out[n] = frames / (time.perf_counter() - t)
    return out


# ---- charts (pillow) -------------------------------------------------------------------------

COLORS = {"fixedgl": (31, 119, 180), "fixedgl, specialize off": (255, 127, 14),
          "PyOpenGL": (44, 160, 44), "floor": (148, 103, 189), "fixedgl, per-pixel lighting": (214, 39, 40),
          "fixedgl, batching off": (140, 86, 75), "fixedgl, instancing off": (227, 119, 194),
          "fixedgl vs fine mesh": (23, 190, 207), "per-pixel vs fine mesh": (188, 189, 34)}
_FINE_SERIES = {"default": "fixedgl vs fine mesh", "per-pixel lighting": "per-pixel vs fine mesh"}


def chart(path, title, xlabel, ylabel, series, logx=True, logy=False, lines=False, size=(900, 600)):
    """A scatter (or line) chart: series is {label: [(x, y, text or None)]}."""
    from PIL import Image, ImageDraw
    W, H = size
    L, R, T, B = 80, 220, 40, 60
    im = Image.new("RGB", size, "white")
    dr = ImageDraw.Draw(im)
    pts = [(x, y) for s in series.values() for x, y, _ in s if x and x > 0 and y is not None and (y > 0 or not logy)]
    if not pts:
        im.save(path)
        return
    tx = (lambda v: math.log10(v)) if logx else (lambda v: v)
    ty = (lambda v: math.log10(v)) if logy else (lambda v: v)
    xs, ys = [tx(x) for x, _ in pts], [ty(y) for _, y in pts]
    x0, x1 = (math.floor(min(xs)), math.ceil(max(xs))) if logx else (0.0, max(xs) * 1.1 or 1.0)
    y0, y1 = (math.floor(min(ys)), math.ceil(max(ys))) if logy else (0.0, max(max(ys) * 1.15, 1.0))
    x1, y1 = (x1 if x1 > x0 else x0 + 1), (y1 if y1 > y0 else y0 + 1)
    px = lambda v: L + (tx(v) - x0) / (x1 - x0) * (W - L - R)
    py = lambda v: H - B - (ty(v) - y0) / (y1 - y0) * (H - T - B)
    dr.rectangle([L, T, W - R, H - B], outline="black")
    for k in range(int(x0), int(x1) + 1) if logx else [x0 + (x1 - x0) * i / 5 for i in range(6)]:
        v = 10.0 ** k if logx else k
        X = px(v)
        dr.line([X, H - B, X, H - B + 5], fill="black")
        dr.text((X - 14, H - B + 8), f"{v:g}", fill="black")
    for k in range(int(y0), int(y1) + 1) if logy else [y0 + (y1 - y0) * i / 5 for i in range(6)]:
        v = 10.0 ** k if logy else k
        Y = py(v)
        dr.line([L - 5, Y, L, Y], fill="black")
        dr.line([L, Y, W - R, Y], fill=(230, 230, 230))
        dr.text((8, Y - 6), f"{v:.3g}", fill="black")
    dr.text((L, 4), title, fill="black")
    dr.text(((W - R + L) // 2 - 60, H - 24), xlabel, fill="black")
    dr.text((8, T - 18), ylabel, fill="black")
    for i, (label, s) in enumerate(series.items()):
        color = COLORS.get(label.split(" (")[0], ((i * 67) % 255, (i * 131) % 255, (i * 29) % 255))
        good = [(x, y, t) for x, y, t in s if x and x > 0 and y is not None and (y > 0 or not logy)]
        if lines and len(good) > 1:
            dr.line([(px(x), py(y)) for x, y, _ in good], fill=color, width=2)
        for x, y, t in good:
            X, Y = px(x), py(y)
            dr.ellipse([X - 4, Y - 4, X + 4, Y + 4], fill=color)
            if t:
                dr.text((X + 6, Y - 6), t, fill=color)
        dr.rectangle([W - R + 12, T + 18 * i + 4, W - R + 22, T + 18 * i + 14], fill=color)
        dr.text((W - R + 28, T + 18 * i + 2), label, fill="black")
    im.save(path)


# ---- the report ----------------------------------------------------------------------------------

def _versions():
    out = {"python": platform.python_version()}
    for mod in ("numpy", "moderngl", "PIL", "OpenGL"):
        try:
            out[{"PIL": "pillow", "OpenGL": "PyOpenGL"}.get(mod, mod)] = __import__(mod).__version__
        except Exception:
            out[mod] = "-"
    return out


def _ms(v):
    return "-" if v is None else f"{v * 1e3:.2f}"


def _pct(share):
    return "-" if share is None else f"{100 * share:.3f}%"


def _ratio(a, b):
    return "-" if a is None or b is None else f"{a / b:.2f}x"


def main_report(a) -> int:
    try:
        import OpenGL  # noqa: F401
    except ImportError:
        print("the report compares with PyOpenGL, a test dependency: pip install -e .[test]")
        return 2
    out_dir = Path(a.report)
    out_dir.mkdir(parents=True, exist_ok=True)
    quick = a.quick
    size = a.size if a.size != (512, 512) or not quick else (256, 256)
    frames = a.frames if a.frames != 20 or not quick else 3
    anim_frames = 10 if quick else ANIMATED_FRAMES
    rounds = 1 if quick else OPTION_ROUNDS
    max_v = a.max_vertices or (1e6 if quick else 1e7)
    max_c = a.max_calls or (1e4 if quick else 1e5)
    vert_sizes = [v for v in (1e3, 1e4, 1e5, 1e6, 1e7) if v <= max_v]
    call_sizes = [c for c in (1, 10, 100, 1e3, 1e4, 1e5) if c <= max_c]
    scale_frames = lambda v: max(1, min(frames, int(2e6 / v)))
    display = bool(os.environ.get("DISPLAY"))
    names = [n for n in (a.scene or SCENES) if n in bench.SCENES]
    progress = Progress(after=0.0, every=0.0)
    step = [0]
    total = len(names) * 3 + 3
    lit = {n: bench.SCENES[n][2] for n in names}

    def say(text):
        step[0] += 1
        progress.update(f"report {step[0]}/{total}: {text}")

    scene_jobs = {n: ("scene", n, anim_frames if n == "animated" else frames) for n in names}
    ref, renderers, skipped = {}, {}, []
    for n in names:
        needs_glut = bench.SCENES[n][1]
        say(f"{n} on PyOpenGL")
        if needs_glut and not display:
            skipped.append(n)
            continue
        r, renderers["PyOpenGL"] = run_reference("glut" if needs_glut else "egl", [scene_jobs[n]], size)
        ref.update(r)
    say("floor (raw moderngl)")
    floor = run_floor([j for n, j in scene_jobs.items() if n in FLOOR_SCENES], size)
    ours, fine = {}, {}
    optional = {o: {} for o in OPTIONS}     # option -> {job key: (best seconds, image)}
    for n in names:
        runs = [(o, hints) for o, (hints, lit_only) in OPTIONS.items() if lit[n] or not lit_only]
        say(f"{n} on fixedgl, {len(runs)} options, best of {rounds}")
        key = scene_jobs[n][:2]
        for r in range(rounds):         # the options interleaved with the default, the best time of each
            for o, hints in [("default", {})] + runs:
                result, renderers["fixedgl"], _ = run_ours([scene_jobs[n]], size, **hints)
                if o == "default" and r == 0:
                    ours.update(result)     # the scene table: one run, as PyOpenGL's
                best = optional.setdefault(o, {}).get(key)
                if best is None or result[key][0] < best[0]:
                    optional[o][key] = (result[key][0], (best or result[key])[1])
        if n in bench.FINE:
            fine[n] = run_ours([("fine", n, 1)], size)[0][("fine", n)][1]
    say("scaling")
    vjobs = [("vertices", v, scale_frames(v)) for v in vert_sizes]
    cjobs = [("calls", c, scale_frames(4 * c)) for c in call_sizes]
    sref = run_reference("egl", vjobs + cjobs, size)[0]
    sours = run_ours(vjobs + cjobs, size)[0]
    sfloor = run_floor(vjobs + cjobs, size)
    peak_job = [("peak", vert_sizes[-1], 1)]
    peaks = {"fixedgl": _spawn(_ours_worker, peak_job, size)["result"][peak_job[0][:2]],
             "PyOpenGL": run_reference("egl", peak_job, size)[0][peak_job[0][:2]]}
    say("frames per second against jobs")
    fps = jobs_fps(8 if quick else 100)
    progress.close()

    rows = []          # the CSV: long format
    table, option_table = [], []
    points = {"fixedgl": [], "PyOpenGL": [], **{f"fixedgl, {o}": [] for o in OPTIONS},
              **{label: [] for label in _FINE_SERIES.values()}}

    def fixedgl_row(n, option, t, image, t_best):
        """The CSV row (time t) and chart points (time t_best, as the other options') of one
        fixedgl run: its errors against Mesa and against the fine mesh, where there is one."""
        worst, within = pixel_error(image, ref.get(("scene", n), (None, None))[1])
        tworst, twithin = pixel_error(image, fine.get(n))
        rows.append(dict(section="scene", name=n, option=option, backend="fixedgl", x="", frame_ms=t * 1e3,
                         worst_level=worst, within_1_share=within, true_worst_level=tworst,
                         true_within_1_share=twithin))
        label = "fixedgl" if option == "default" else f"fixedgl, {option}"
        if within is not None:
            points[label].append((t_best * 1e3, 100.0 * (1 - within), n))
        if twithin is not None and option in _FINE_SERIES:
            points[_FINE_SERIES[option]].append((t_best * 1e3, 100.0 * (1 - twithin), n))
        return worst, within, tworst, twithin

    for n in names:
        key = ("scene", n)
        t_ours = ours[key][0]
        t_ref, img_ref = ref.get(key, (None, None))
        t_floor = floor.get(key, (None, None))[0]
        t_best = optional["default"][key][0]
        worst, within, tworst, twithin = fixedgl_row(n, "default", t_ours, ours[key][1], t_best)
        generic = optional["specialize off"].get(key)
        table.append((n, t_ours, t_ref, t_floor, worst, within, generic))
        option_table.append((n, "exact (default)", t_best, t_best, worst, within, tworst, twithin))
        rows.append(dict(section="scene", name=n, option="error checking off", backend="PyOpenGL", x="",
                         frame_ms=None if t_ref is None else t_ref * 1e3, worst_level=0 if t_ref else None,
                         within_1_share=1.0 if t_ref else None))
        if t_floor is not None:
            rows.append(dict(section="scene", name=n, option="buffers once, one shader", backend="floor", x="",
                             frame_ms=t_floor * 1e3, worst_level=None, within_1_share=None))
        if within is not None:
            points["PyOpenGL"].append((t_ref * 1e3, 0.0, n))
        for o in OPTIONS:
            if key in optional[o]:
                t, image = optional[o][key]
                option_table.append((n, o, t, t_best, *fixedgl_row(n, o, t, image, t)))
    scaling = {"vertices": {}, "calls": {}}
    for what, sizes in (("vertices", vert_sizes), ("calls", call_sizes)):
        for s in sizes:
            k = (what, s)
            for backend, res in (("fixedgl", sours), ("PyOpenGL", sref), ("floor", sfloor)):
                t = res[k][0]
                scaling[what].setdefault(backend, []).append((s, t * 1e3, None))
                rows.append(dict(section=f"scaling {what}", name=f"{s:g}", option="", backend=backend, x=s,
                                 frame_ms=t * 1e3, worst_level=None, within_1_share=None))
    for backend, (peak, before) in peaks.items():
        rows.append(dict(section="memory", name=f"{vert_sizes[-1]:g}", option=f"peak RSS {peak >> 20} MB "
                         f"(before the frame {before >> 20} MB)", backend=backend, x=vert_sizes[-1], frame_ms=None,
                         worst_level=None, within_1_share=None))
    for n, f in fps.items():
        rows.append(dict(section="jobs", name="demos/animated.py", option=f"{n} jobs", backend="fixedgl.render",
                         x=n, frame_ms=1e3 / f, worst_level=None, within_1_share=None))

    with open(out_dir / "report.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, ["section", "name", "option", "backend", "x", "frame_ms", "worst_level",
                                "within_1_share", "true_worst_level", "true_within_1_share"])
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else f"{v:.4g}" if isinstance(v, float) else v) for k, v in r.items()})

    chart(out_dir / "speed_vs_error.png", "frame time against pixel error (vs Mesa's fixed function, or vs the fine mesh)",
          "frame time, ms (log)", "pixels off by more than 1 level, %",
          {("fixedgl (exact, the default)" if k == "fixedgl" else k): v for k, v in points.items() if v})
    sc = {f"{b} ({w})": pts for w in ("vertices", "calls") for b, pts in scaling[w].items()}
    chart(out_dir / "scaling.png", "frame time against vertices per frame and draw calls per frame",
          "vertices per frame / draw calls per frame (log)", "frame time, ms (log)", sc, logy=True, lines=True)

    v = _versions()
    md = ["# fixedgl: speed against error", "",
          f"`python -m fixedgl.bench --report {a.report}{' --quick' if quick else ''}`", "",
          f"- machine: {platform.platform()}, {platform.machine()}, {os.cpu_count()} CPUs",
          f"- renderer: fixedgl on {renderers.get('fixedgl', '?')}; PyOpenGL on {renderers.get('PyOpenGL', '?')}",
          "- versions: " + ", ".join(f"{k} {val}" for k, val in v.items()),
          f"- {size[0]}x{size[1]}, median of {frames} frames after {bench.WARMUP} warm-up "
          f"({anim_frames} for animated); fixedgl with error checking on, PyOpenGL off; error at frame {IMAGE_FRAME}",
          ""]
    if skipped:
        md += [f"- not on PyOpenGL (its freeglut needs an X display): {', '.join(skipped)}", ""]
    md += ["| scene | fixedgl ms | PyOpenGL ms | PyOpenGL / fixedgl | floor ms | fixedgl / floor | worst level | "
           "within 1 level | all-8-lights ms |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for n, t_ours, t_ref, t_floor, worst, within, al in table:
        md.append(f"| {n} | {_ms(t_ours)} | {_ms(t_ref)} | {_ratio(t_ref, t_ours)} | {_ms(t_floor)} | "
                  f"{_ratio(t_ours, t_floor)} | {'-' if worst is None else worst} | "
                  f"{_pct(within)} | {_ms(al[0]) if al else '-'} |")
    md += ["", "The floor draws the same geometry through raw moderngl (buffers uploaded once, one hand-written "
           "shader with its own approximate lighting, instanced draws); its pixels are not Mesa's, so it has no "
           "error column.", "", "![speed against error](speed_vs_error.png)", "", "## Options", "",
           f"Each option set with `fixedgl.hint` (or its FIXEDGL_* variable) on its own; per-pixel lighting and "
           f"specialize off on the lit scenes; each run {rounds} times interleaved with the default, the best "
           "frame time of each (the scene table above: the default's first run). Against the fine mesh: the same frame finely tessellated with "
           "per-vertex lighting (bench.FINE), the image both lightings tend to as triangles shrink.", "",
           "| scene | option | fixedgl ms | / default | worst level | within 1 level | worst vs fine mesh | "
           "within 1 vs fine mesh |", "|---|---|---:|---:|---:|---:|---:|---:|"]
    for n, o, t, t0, worst, within, tworst, twithin in option_table:
        md.append(f"| {n} | {o} | {_ms(t)} | {_ratio(t, t0)} | {'-' if worst is None else worst} | "
                  f"{_pct(within)} | {'-' if tworst is None else tworst} | {_pct(twithin)} |")
    md += ["", "## Scaling", "",
           "| per frame | count | fixedgl ms | PyOpenGL ms | floor ms |", "|---|---:|---:|---:|---:|"]
    for what, sizes in (("vertices", vert_sizes), ("calls", call_sizes)):
        for i, s in enumerate(sizes):
            cells = [_ms(scaling[what][b][i][1] / 1e3) for b in ("fixedgl", "PyOpenGL", "floor")]
            md.append(f"| {'vertices' if what == 'vertices' else 'draw calls'} | {s:g} | " + " | ".join(cells) + " |")
    (ours_peak, ours_before), (ref_peak, ref_before) = peaks["fixedgl"], peaks["PyOpenGL"]
    md += ["", f"Memory: one frame of the {vert_sizes[-1]:g}-vertex floor (one glBegin/glEnd) peaks at "
           f"{ours_peak >> 20} MB of RSS on fixedgl and {ref_peak >> 20} MB on PyOpenGL "
           f"({ours_peak / ref_peak:.2f}x; each a fresh process, {ours_before >> 20} and {ref_before >> 20} MB "
           "before the frame): the batch is recorded as float32 and drawn in bounded parts.",
           "", "![scaling](scaling.png)", "", "## Frames per second against jobs (fixedgl.render)", ""]
    if fps:
        md += ["| jobs | frames/s |", "|---:|---:|"] + [f"| {n} | {f:.1f} |" for n, f in fps.items()]
        md += ["", "Each job runs the program from the start and saves only its slice, so more jobs spread the "
               "read-back and PNG encoding, not the drawing."]
    else:
        md += ["(demos/animated.py not found: run from a source checkout)"]
    (out_dir / "report.md").write_text("\n".join(md) + "\n")
    print("\n".join(md[: 8 + len(table) + 3]))
    print(f"wrote {out_dir / 'report.md'}, report.csv, speed_vs_error.png, scaling.png", file=sys.stderr)
    return 0
