"""A bench scene's frame time with held groups drawn whole or in parts, interleaved.

    .venv/bin/python scripts/held_parts.py SCENE SIDE FRAMES 0,2048,3072

Each frame (the scene, State.flush, glFinish, a 1 x 1 glReadPixels) takes the next of the
part sizes in turn (instancing.PART_VERTICES, at any viewport size; 0: each group drawn
whole, at its end), so all see the same load; prints the median frame time of each.
"""
import statistics
import sys
import time


def main(argv):
    import fixedgl
    from fixedgl import GL, GLU, GLUT, bench, context, current, instancing
    name, side, frames = argv[0], int(argv[1]), int(argv[2])
    sizes = [int(x) for x in argv[3].split(",")]
    fixedgl.ERROR_CHECKING = False
    ctx = context.create_headless(side, side)
    gl = bench._namespace(GL, GLU, GLUT)
    scene, state = bench.SCENES[name][0], current.state()
    saved = instancing.PART_VERTICES, instancing.PART_MIN, instancing.PART_PIXELS
    instancing.PART_PIXELS = 1 << 40       # in parts at any size here
    times = {s: [] for s in sizes}
    for f in range(-bench.WARMUP * len(sizes), frames * len(sizes)):
        s = sizes[f % len(sizes)]
        instancing.PART_VERTICES, instancing.PART_MIN = (s, saved[1]) if s else (1 << 40, 1 << 40)
        t = time.perf_counter()
        scene(gl, max(f, 0))
        state.flush()
        ctx.mgl.finish()
        GL.glReadPixels(0, 0, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        if f >= 0:
            times[s].append(time.perf_counter() - t)
    instancing.PART_VERTICES, instancing.PART_MIN, instancing.PART_PIXELS = saved
    print(f"{name} {side}x{side}, {frames} frames each: " +
          ", ".join(f"{s or 'whole'} {statistics.median(v) * 1e3:.3f} ms" for s, v in times.items()))


if __name__ == "__main__":
    main(sys.argv[1:])
