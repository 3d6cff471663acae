"""Render a GLUT program's frames headless, in parallel, and tile them into a contact sheet.

    python -m fixedgl.render PROGRAM.py [--frames A:B] [--jobs N] [--shard I/N]
                             [--out frame_%03d.png] [--sheet sheet.png] [-- ARGS...]

Frames A..B-1 (numbered from 0, as FIXEDGL_OUTPUT numbers them) are split into
contiguous slices, one per job. Each job is the program itself in its own process,
headless on the virtual clock (FIXEDGL_HEADLESS=1), run from the start to the end of
its slice (FIXEDGL_FRAMES=end); the frames before its slice are drawn as in any run
(a display callback may change the program's state, so skipping them would not be the
same run) but not read back or saved (FIXEDGL_FIRST_FRAME=start). Virtual time makes
every run the same, so the frames are byte-identical however they were split. The
gain of more jobs is the read-back and PNG encoding of the saved frames, spread over
processes; each job still draws every frame up to its slice's end.

--shard I/N renders only shard I (0 to N-1) of A:B split into N contiguous shards: a
CI matrix of N machines renders one animation. --sheet tiles the frames A..B-1 into one
image, each frame at its own size with its number in a strip below it.
"""
from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

from .errors import Error

LABEL_H = 16               # the strip under each tile of a contact sheet, in pixels
GAP = 4                    # pixels between tiles


def parse_frames(text: str) -> tuple[int, int]:
    """'A:B' (frames A..B-1), ':B' (0..B-1) or 'B' (0..B-1)."""
    a, sep, b = text.partition(":")
    try:
        start, stop = (int(a or 0), int(b)) if sep else (0, int(a))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--frames {text!r}: use A:B, e.g. 0:100") from None
    if start < 0 or stop <= start:
        raise argparse.ArgumentTypeError(f"--frames {text!r}: need 0 <= A < B")
    return start, stop


def parse_shard(text: str) -> tuple[int, int]:
    i, _, n = text.partition("/")
    try:
        i, n = int(i), int(n)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--shard {text!r}: use I/N, e.g. 0/4") from None
    if not 0 <= i < n:
        raise argparse.ArgumentTypeError(f"--shard {text!r}: need 0 <= I < N")
    return i, n


def split(start: int, stop: int, parts: int) -> list[tuple[int, int]]:
    """start..stop-1 in `parts` contiguous slices (sizes differ by at most one; no empty ones)."""
    n = stop - start
    parts = max(1, min(parts, n))
    out, at = [], start
    for k in range(parts):
        size = n // parts + (1 if k < n % parts else 0)
        out.append((at, at + size))
        at += size
    return out


def job_env(start: int, stop: int, out: str, quiet: bool, base=None) -> dict:
    env = dict(os.environ if base is None else base)
    env.update(FIXEDGL_HEADLESS="1", FIXEDGL_FRAMES=str(stop), FIXEDGL_FIRST_FRAME=str(start),
               FIXEDGL_OUTPUT=out)
    if quiet:
        env["FIXEDGL_PROGRESS"] = "0"
    return env


def render(program: str, start: int, stop: int, out: str, jobs: int = 1, args=(), quiet=None) -> list[str]:
    """Render frames start..stop-1 of `program` into `out` (a % pattern) with `jobs`
    processes; returns the paths of the frames written (a program may end earlier)."""
    if "%" not in out:
        raise Error(f"--out {out!r}: a % pattern takes the frame number, e.g. frame_%03d.png")
    slices = split(start, stop, jobs)
    quiet = len(slices) > 1 if quiet is None else quiet
    procs = [subprocess.Popen([sys.executable, program, *args], env=job_env(a, b, out, quiet),
                              stdin=subprocess.DEVNULL) for a, b in slices]
    failed = [p.args for p in procs if p.wait() != 0]
    if failed:
        raise Error(f"fixedgl.render: {len(failed)} of {len(procs)} jobs failed (see their output above)")
    return [out % k for k in range(start, stop) if os.path.exists(out % k)]


def contact_sheet(paths_by_frame: dict, columns: int | None = None):
    """A pillow image of the frames (number -> PNG path) in a grid, each with its number
    below it. Tile k sits at tile_box(k, ...) and equals the frame pixel for pixel."""
    from PIL import Image, ImageDraw
    items = sorted(paths_by_frame.items())
    if not items:
        raise Error("contact sheet: no frames")
    images = [(k, Image.open(p).convert("RGB")) for k, p in items]
    w = max(im.width for _, im in images)
    h = max(im.height for _, im in images)
    cols = columns or max(1, math.ceil(math.sqrt(len(images))))
    rows = math.ceil(len(images) / cols)
    sheet = Image.new("RGB", (cols * (w + GAP) + GAP, rows * (h + LABEL_H + GAP) + GAP), (32, 32, 32))
    draw = ImageDraw.Draw(sheet)
    for i, (k, im) in enumerate(images):
        x, y, _, _ = tile_box(i, cols, w, h)
        sheet.paste(im, (x, y))
        draw.text((x + 2, y + h + 2), f"frame {k}", fill=(230, 230, 230))
    return sheet


def tile_box(i: int, cols: int, w: int, h: int) -> tuple[int, int, int, int]:
    """(left, top, right, bottom) of the i-th tile of a sheet of cols columns of w x h frames."""
    x = GAP + (i % cols) * (w + GAP)
    y = GAP + (i // cols) * (h + LABEL_H + GAP)
    return x, y, x + w, y + h


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m fixedgl.render", description=__doc__.splitlines()[0])
    ap.add_argument("program", help="the GLUT program (a .py file)")
    ap.add_argument("--frames", type=parse_frames, default=(0, 100), help="frames A:B (A..B-1; default 0:100)")
    ap.add_argument("--jobs", type=int, default=1, help="processes, each its own slice (default 1)")
    ap.add_argument("--shard", type=parse_shard, default=None, help="render only shard I of N (0-based)")
    ap.add_argument("--out", default=None, help="frame path pattern (default frame_%%03d.png; a temporary "
                    "folder with --sheet alone)")
    ap.add_argument("--sheet", default=None, help="tile the frames into this PNG with frame numbers")
    ap.add_argument("--columns", type=int, default=None, help="columns of the sheet (default: square)")
    argv = list(sys.argv[1:] if argv is None else argv)
    args = argv[argv.index("--") + 1:] if "--" in argv else []     # after --: the program's own
    a = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    start, stop = a.frames
    if a.shard is not None:
        shards = split(start, stop, a.shard[1])
        if a.shard[0] >= len(shards):
            print(f"fixedgl.render: shard {a.shard[0]}/{a.shard[1]} has no frames", file=sys.stderr)
            return 0
        start, stop = shards[a.shard[0]]
    tmp = None
    out = a.out
    if out is None:
        if a.sheet and not a.out:
            tmp = tempfile.TemporaryDirectory(prefix="fixedgl-render-")
            out = os.path.join(tmp.name, "frame_%05d.png")
        else:
            out = "frame_%03d.png"
    t = time.perf_counter()
    try:
        paths = render(a.program, start, stop, out, a.jobs, args)
        dt = time.perf_counter() - t
        print(f"fixedgl.render: {len(paths)} frames ({start}..{stop - 1}) in {dt:.2f} s with "
              f"{max(1, min(a.jobs, stop - start))} jobs, {len(paths) / dt:.1f} frames/s", file=sys.stderr)
        if a.sheet:
            sheet = contact_sheet({start + i: p for i, p in enumerate(paths)}, a.columns)
            folder = os.path.dirname(a.sheet)
            if folder:
                os.makedirs(folder, exist_ok=True)
            sheet.save(a.sheet)
    finally:
        if tmp is not None:
            tmp.cleanup()
    return 0


if __name__ == "__main__":
    sys.exit(main())
