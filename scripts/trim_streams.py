"""libGLU's and fixedgl's GLU_NURBS_TESSELLATOR streams for a trimmed surface (the Red
Book's hill), side by side, primitive by primitive: the first differing primitives in
full (as (s, t): the hill's x and y are 6 s - 3 and 6 t - 3), then a count.

    .venv/bin/python scripts/trim_streams.py                 # trim.c's loops
    .venv/bin/python scripts/trim_streams.py '[[["pwl", [[0,0],[1,0],[1,1],[0,1],[0,0]]]]]' 8
"""
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from tests.harness import Reference, run_fixedgl  # noqa: E402
from tests.test_nurbs_trim import TRIM_C, tess_trim_scene  # noqa: E402

NAMES = {1: "LINES", 2: "LINE_LOOP", 3: "LINE_STRIP", 4: "TRIANGLES", 5: "TRIANGLE_STRIP", 6: "TRIANGLE_FAN",
         8: "QUAD_STRIP"}


def primitives(log):
    """(the GLU errors and call count, [(mode, [(x, y, z)...])]) of tess_trim_scene's log."""
    values = [v for name, v in log if name == "glGetFloatv"]
    prims = []
    for call in values[1:]:
        if call[0] == 1.0:
            prims.append((int(call[1]), []))
        elif call[0] == 2.0:
            prims[-1][1].append(tuple(call[1:4]))
    return values[0], prims


def show(prim):
    if prim is None:
        return "-"
    mode, pts = prim
    return f"{NAMES.get(mode, mode)} {len(pts)}: " + " ".join(f"{(x + 3) / 6:.6g},{(y + 3) / 6:.6g}" for x, y, _ in pts)


def main(argv):
    loops = json.loads(argv[1]) if len(argv) > 1 else TRIM_C
    props = (("GLU_SAMPLING_TOLERANCE", float(argv[2]) if len(argv) > 2 else 25.0),)
    ref = Reference("egl")
    try:
        _, glu_log = ref.run(tess_trim_scene, (500, 500), loops=loops, props=props)
    finally:
        ref.close()
    _, ours_log = run_fixedgl(lambda gl: tess_trim_scene(gl, loops=loops, props=props), (500, 500))
    (glu_head, glu), (ours_head, ours) = primitives(glu_log), primitives(ours_log)
    print(f"libGLU: errors {glu_head[:1]}, {len(glu)} primitives; fixedgl: errors {ours_head[:1]}, "
          f"{len(ours)} primitives")
    differ = 0
    for k in range(max(len(glu), len(ours))):
        a = glu[k] if k < len(glu) else None
        b = ours[k] if k < len(ours) else None
        if a and b and a[0] == b[0] and len(a[1]) == len(b[1]) and np.allclose(a[1], b[1], rtol=0, atol=1e-6):
            continue
        differ += 1
        if differ <= 10:
            print(f"#{k} libGLU  {show(a)}\n#{k} fixedgl {show(b)}")
    print(f"{differ} primitives differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
