"""One backend's frame of a bench scene, part by part, and its CPU by thread.

    DISPLAY=:99 .venv/bin/python scripts/frame_parts.py SCENE SIDE FRAMES pyopengl|fixedgl

Per frame (medians): the scene's calls, fixedgl's drawing of what they left held or
recorded (State.flush; nothing on PyOpenGL), glFinish (the GL's own: llvmpipe's
rasterization), the 1 x 1 glReadPixels; then, over all frames, the CPU time per frame of
the calling thread (the calls, llvmpipe's vertex stage and binning) and of the others
(llvmpipe's rasterizer threads), from /proc/self/task/*/stat.
"""
import os
import statistics
import sys
import threading
import time


def _fixedgl(size):
    import fixedgl
    from fixedgl import GL, GLU, GLUT, bench, context, current
    fixedgl.ERROR_CHECKING = False
    ctx = context.create_headless(*size)
    return bench, bench._namespace(GL, GLU, GLUT), lambda: current.state().flush(), ctx.mgl.finish


def _pyopengl(size, glut):
    os.environ["PYOPENGL_PLATFORM"] = "glx" if glut else "egl"
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    import OpenGL
    OpenGL.ERROR_CHECKING = False
    from OpenGL import GL, GLU, GLUT
    from fixedgl import bench
    (bench._glut_window if glut else bench._egl_pbuffer)(*size)
    gl = bench._namespace(GL, GLU, GLUT)
    gl.glViewport(0, 0, *size)
    return bench, gl, lambda: None, GL.glFinish


def _ticks():
    """(calling thread, other threads) CPU clock ticks of this process."""
    me, own, other = str(threading.get_native_id()), 0, 0
    for t in os.listdir("/proc/self/task"):
        with open(f"/proc/self/task/{t}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        used = int(fields[11]) + int(fields[12])        # utime + stime
        if t == me:
            own += used
        else:
            other += used
    return own, other


def main(argv):
    name, size, frames, which = argv[0], (int(argv[1]),) * 2, int(argv[2]), argv[3]
    if which == "fixedgl":
        bench, gl, flush, finish = _fixedgl(size)
    else:
        from fixedgl import bench
        bench, gl, flush, finish = _pyopengl(size, bench.SCENES[name][1])
    scene = bench.SCENES[name][0]
    for f in range(bench.WARMUP):
        scene(gl, f)
        gl.glFinish()
        gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    parts = [[], [], [], []]
    before = _ticks()
    for f in range(frames):
        t0 = time.perf_counter()
        scene(gl, f)
        t1 = time.perf_counter()
        flush()
        t2 = time.perf_counter()
        finish()
        t3 = time.perf_counter()
        gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        t4 = time.perf_counter()
        for p, d in zip(parts, (t1 - t0, t2 - t1, t3 - t2, t4 - t3)):
            p.append(d)
    after = _ticks()
    ms = [statistics.median(p) * 1e3 for p in parts]
    per = [(a - b) / os.sysconf("SC_CLK_TCK") / frames * 1e3 for a, b in zip(after, before)]
    print(f"{which} {name} {size[0]}x{size[1]}, {frames} frames: calls {ms[0]:.3f} ms, drawing {ms[1]:.3f}, "
          f"glFinish {ms[2]:.3f}, read {ms[3]:.3f}; CPU a frame: calling thread {per[0]:.2f} ms, "
          f"other threads {per[1]:.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])
