"""Frame times and process CPU time per frame, PyOpenGL against fixedgl, in turn.

    DISPLAY=:99 .venv/bin/python scripts/bench_cpu.py humanoids,smallbatches ROUNDS [FRAMES [SIZE]]

For a shared machine, where one run of `python -m fixedgl.bench` swings with the load:
each round runs every scene on PyOpenGL (a worker process, error checking off) and then
on fixedgl (error checking off), FRAMES frames each after 3 warm-up ones; it prints the
medians over all rounds of each backend's median frame time and process CPU time (all
threads: llvmpipe's rasterizer threads count), and the range of the per-round ratios.
"""
import multiprocessing as mp
import os
import statistics
import sys
import time

from fixedgl import bench


def timed(scene, gl, frames):
    """(median wall seconds, median process CPU seconds) per frame, as bench times a frame."""
    wall, cpu = [], []
    for f in range(-bench.WARMUP, frames):
        t, c = time.perf_counter(), time.process_time()
        scene(gl, max(f, 0))
        gl.glFinish()
        gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        if f >= 0:
            wall.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
    return statistics.median(wall), statistics.median(cpu)


def _worker(kind, name, frames, size, out):
    os.environ["PYOPENGL_PLATFORM"] = "egl" if kind == "egl" else "glx"
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    import OpenGL
    OpenGL.ERROR_CHECKING = False
    from OpenGL import GL, GLU, GLUT
    (bench._egl_pbuffer if kind == "egl" else bench._glut_window)(*size)
    gl = bench._namespace(GL, GLU, GLUT)
    gl.glViewport(0, 0, *size)
    out.put(timed(bench.SCENES[name][0], gl, frames))


def pyopengl(name, frames, size):
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    kind = "glut" if bench.SCENES[name][1] else "egl"
    p = ctx.Process(target=_worker, args=(kind, name, frames, size, q))
    p.start()
    r = q.get()
    p.join()
    return r


def main(argv):
    names, rounds = argv[0].split(","), int(argv[1])
    frames = int(argv[2]) if len(argv) > 2 else 20
    size = (int(argv[3]),) * 2 if len(argv) > 3 else (512, 512)       # SIZE: the side, square
    import fixedgl
    from fixedgl import GL, GLU, GLUT, context
    fixedgl.ERROR_CHECKING = False
    ctx = context.create_headless(*size)
    gl = bench._namespace(GL, GLU, GLUT)
    res = {n: [] for n in names}
    for _ in range(rounds):
        for n in names:
            ref = pyopengl(n, frames, size)
            ctx.reset(*size)
            res[n].append((ref, timed(bench.SCENES[n][0], gl, frames)))
    print(f"{rounds} rounds of {frames} frames, {size[0]}x{size[1]}, error checking off; ms per frame")
    for n in names:
        med = lambda who, k: statistics.median(r[who][k] for r in res[n]) * 1e3       # noqa: E731
        ratios = sorted(r[0][0] / r[1][0] for r in res[n])
        print(f"{n:16} PyOpenGL {med(0, 0):8.2f} (CPU {med(0, 1):8.2f})  fixedgl {med(1, 0):8.2f} "
              f"(CPU {med(1, 1):8.2f})  speed-up {statistics.median(ratios):.2f}x ({ratios[0]:.2f}-{ratios[-1]:.2f}), "
              f"CPU {med(0, 1) / med(1, 1):.2f}x")


if __name__ == "__main__":
    main(sys.argv[1:])
