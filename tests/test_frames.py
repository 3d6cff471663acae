"""Frames people look at: animated output (GIF, WebP, APNG; mp4's missing extra), frames
in notebooks (_repr_png_, inline display), the progress line, fixedgl.render's split
runs and contact sheet. No wall-clock asserts: progress is driven by a threshold."""
import io
import os
import runpy
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import fixedgl
from fixedgl import freeglut, render
from fixedgl.freeglut import frames as fr

ROOT = Path(__file__).resolve().parent.parent
ANIMATED = ROOT / "demos" / "animated.py"
N = 6


@pytest.fixture(autouse=True)
def _glut(fresh_glut):
    """Every test here starts from a fresh headless GLUT (conftest.fresh_glut)."""


def run_demo(**settings):
    """demos/animated.py in this process (headless, virtual time) with configure(**settings)."""
    freeglut.configure(headless=True, **settings)
    runpy.run_path(str(ANIMATED), run_name="__main__")


@pytest.fixture(scope="module")
def pngs(tmp_path_factory):
    """The demo's first N frames as PNGs (RGB arrays)."""
    freeglut.reset()
    d = tmp_path_factory.mktemp("png")
    run_demo(frames=N, output=str(d / "f_%02d.png"))
    freeglut.reset()
    return [np.asarray(Image.open(d / f"f_{k:02d}.png")) for k in range(N)]


def frames_of(path):
    """(RGB arrays, durations in ms) of an animated file."""
    im = Image.open(path)
    out, durations = [], []
    for k in range(im.n_frames):
        im.seek(k)
        im.load()
        out.append(np.asarray(im.convert("RGB")))
        durations.append(im.info.get("duration"))
    return out, durations


# ---- animated output -------------------------------------------------------------------

def test_gif_has_the_frames_and_the_timer_delays(tmp_path, pngs):
    """The demo's 50 ms timer posts each redisplay: N frames, each shown 50 ms; each GIF
    frame is the PNG frame through the GIF writer's quantisation (gif_frame)."""
    path = tmp_path / "run.gif"
    run_demo(frames=N, output=str(path))
    images, durations = frames_of(path)
    assert len(images) == N
    assert durations == [50] * N
    for got, png in zip(images, pngs):
        want = np.asarray(fr.gif_frame(png).convert("RGB"))
        assert np.array_equal(got, want)


@pytest.mark.parametrize("ext", ["webp", "apng"])
def test_lossless_animation_equals_the_png_frames(tmp_path, pngs, ext):
    path = tmp_path / f"run.{ext}"
    run_demo(frames=N, output=str(path))
    images, durations = frames_of(path)
    assert len(images) == N
    assert [round(d) for d in durations] == [50] * N
    for got, png in zip(images, pngs):
        assert np.array_equal(got, png)


def test_delays_follow_the_virtual_clock(tmp_path):
    """An idle-driven program: a frame per idle pass of IDLE_STEP_MS virtual ms; the
    configured idle step shows up as the frame delay."""
    path = tmp_path / "idle.apng"
    freeglut.configure(headless=True, frames=4, output=str(path), idle_ms=40)
    angle = [0.0]

    def display():
        fixedgl.glClearColor(angle[0] / 360.0, 0.0, 0.0, 1.0)
        fixedgl.glClear(fixedgl.GL_COLOR_BUFFER_BIT)
        fixedgl.glutSwapBuffers()

    def idle():
        angle[0] += 30.0
        fixedgl.glutPostRedisplay()

    fixedgl.glutInit()
    fixedgl.glutInitWindowSize(32, 32)
    fixedgl.glutCreateWindow("idle")
    fixedgl.glutDisplayFunc(display)
    fixedgl.glutIdleFunc(idle)
    fixedgl.glutMainLoop()
    images, durations = frames_of(path)
    assert len(images) == 4
    assert [round(d) for d in durations] == [40] * 4


def test_delays_function():
    assert fr.delays([0, 50, 100, 180]) == [50, 50, 80, 80]
    assert fr.delays([0]) == [100]
    assert fr.delays([0, 0, 16]) == [1, 16, 16]


def test_mp4_without_imageio_ffmpeg_names_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)     # import fails
    with pytest.raises(fixedgl.Error, match=r"pip install fixedgl\[video\]"):
        run_demo(frames=2, output=str(tmp_path / "run.mp4"))


# ---- notebooks --------------------------------------------------------------------------

def _drawn(size=(40, 30)):
    ctx = fixedgl.context.create_headless(*size)
    fixedgl.glClearColor(0.2, 0.4, 0.6, 1.0)
    fixedgl.glClear(fixedgl.GL_COLOR_BUFFER_BIT)
    fixedgl.glColor3f(1.0, 0.5, 0.0)
    fixedgl.glRectf(-0.5, -0.5, 0.5, 0.5)
    return ctx


def test_context_repr_png_is_the_frame():
    ctx = _drawn()
    data = ctx._repr_png_()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    im = Image.open(io.BytesIO(data))
    assert im.format == "PNG" and im.size == (40, 30)
    assert np.array_equal(np.asarray(im.convert("RGB")), ctx.image()[..., :3])
    ctx.release()


def test_show_returns_a_frame_outside_a_notebook():
    ctx = _drawn()
    frame = fixedgl.show()
    assert np.array_equal(np.asarray(Image.open(io.BytesIO(frame._repr_png_()))), ctx.image()[..., :3])
    ctx.release()


def test_main_loop_in_a_notebook_shows_the_last_frame(monkeypatch, pngs):
    shown = []
    monkeypatch.setattr("fixedgl.freeglut.main.notebook_display", lambda: shown.append)
    run_demo(frames=None)       # the default limit: the last frame only
    assert len(shown) == 1 and isinstance(shown[0], fr.Frame)
    shown.clear()
    run_demo(frames=3)          # FIXEDGL_FRAMES=3: the animation
    assert len(shown) == 1 and isinstance(shown[0], fr.Animation)
    data = shown[0]._repr_png_()
    images, durations = frames_of(io.BytesIO(data))
    assert len(images) == 3 and all(np.array_equal(a, b) for a, b in zip(images, pngs))


@pytest.mark.skipif(not all(__import__("importlib").util.find_spec(m) for m in ("nbclient", "ipykernel", "nbformat")),
                    reason="executing demos/notebook.ipynb needs nbclient and ipykernel (pip install -e .[test])")
def test_notebook_demo_executes_and_shows_images(tmp_path):
    import nbformat
    from nbclient import NotebookClient
    nb = nbformat.read(ROOT / "demos" / "notebook.ipynb", as_version=4)
    env_backup = dict(os.environ)
    os.environ["FIXEDGL_HEADLESS"] = "1"
    try:
        NotebookClient(nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(ROOT / "demos")}}).execute()
    finally:
        os.environ.clear()
        os.environ.update(env_backup)
    pngs_shown = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
                  if "image/png" in o.get("data", {})]
    assert len(pngs_shown) >= 3
    import base64
    for o in pngs_shown:
        assert base64.b64decode(o["data"]["image/png"])[:8] == b"\x89PNG\r\n\x1a\n"


# ---- progress ---------------------------------------------------------------------------

class FakeClock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


class Tty(io.StringIO):
    def isatty(self):
        return True


def test_progress_line_waits_for_the_threshold_then_updates():
    clock, out = FakeClock(), Tty()
    p = fr.Progress(out, after=3.0, every=0.25, clock=clock)
    p.update("one")
    assert out.getvalue() == ""
    clock.t = 3.0
    p.update("two")
    clock.t = 3.1
    p.update("three")         # too soon after the last
    clock.t = 3.5
    p.update("four")
    p.close("done")
    assert out.getvalue() == "\rfixedgl: two\rfixedgl: four\rfixedgl: done\n"


def test_progress_off_in_a_pipe_and_with_progress_0(monkeypatch):
    assert not fr.Progress(io.StringIO(), after=0).enabled
    monkeypatch.setenv("FIXEDGL_PROGRESS", "0")
    assert not fr.Progress(Tty(), after=0).enabled


_RUN = ("import runpy; from fixedgl import freeglut; "
        "freeglut.configure(headless=True, frames=5, progress_after=0); "
        f"runpy.run_path({str(ANIMATED)!r}, run_name='__main__')")


def test_progress_line_on_a_terminal_not_in_a_pipe():
    import pty
    env = dict(os.environ, FIXEDGL_HEADLESS="1")
    env.pop("FIXEDGL_PROGRESS", None)
    master, slave = pty.openpty()
    p = subprocess.Popen([sys.executable, "-c", _RUN], stderr=slave, stdout=subprocess.DEVNULL, env=env)
    os.close(slave)
    data = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:
            break
        if not chunk:
            break
        data += chunk
    assert p.wait() == 0
    os.close(master)
    text = data.decode()
    assert "fixedgl: 5 frames" in text and "frames/s" in text and "virtual time 0.20 s" in text
    piped = subprocess.run([sys.executable, "-c", _RUN], capture_output=True, env=env, text=True)
    assert piped.returncode == 0
    assert "frames/s" not in piped.stderr


# ---- fixedgl.render ----------------------------------------------------------------------

def test_split():
    assert render.split(0, 10, 3) == [(0, 4), (4, 7), (7, 10)]
    assert render.split(5, 7, 4) == [(5, 6), (6, 7)]


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    base = tmp_path_factory.mktemp("render")
    one = base / "one" / "f_%03d.png"
    assert render.main([str(ANIMATED), "--frames", "0:7", "--jobs", "1", "--out", str(one)]) == 0
    return base, one


def _bytes(pattern, frames):
    return [Path(str(pattern) % k).read_bytes() for k in frames]


def test_frames_are_byte_identical_however_split(rendered):
    base, one = rendered
    three = base / "three" / "f_%03d.png"
    assert render.main([str(ANIMATED), "--frames", "0:7", "--jobs", "3", "--out", str(three)]) == 0
    sharded = base / "shards" / "f_%03d.png"
    for i in range(2):
        assert render.main([str(ANIMATED), "--frames", "0:7", "--shard", f"{i}/2", "--out", str(sharded)]) == 0
    want = _bytes(one, range(7))
    assert _bytes(three, range(7)) == want
    assert _bytes(sharded, range(7)) == want
    late = base / "late" / "f_%03d.png"
    assert render.main([str(ANIMATED), "--frames", "4:7", "--out", str(late)]) == 0
    assert not Path(str(late) % 3).exists()
    assert _bytes(late, range(4, 7)) == want[4:]


def test_contact_sheet_tiles_equal_the_frames(rendered, tmp_path):
    _, one = rendered
    sheet_path = tmp_path / "sheet.png"
    assert render.main([str(ANIMATED), "--frames", "2:7", "--sheet", str(sheet_path), "--columns", "3"]) == 0
    sheet = np.asarray(Image.open(sheet_path).convert("RGB"))
    for i, k in enumerate(range(2, 7)):
        frame = np.asarray(Image.open(str(one) % k).convert("RGB"))
        h, w = frame.shape[:2]
        x0, y0, x1, y1 = render.tile_box(i, 3, w, h)
        assert np.array_equal(sheet[y0:y1, x0:x1], frame)
        label = sheet[y1:y1 + render.LABEL_H, x0:x1]
        assert (label > 128).any()          # the frame number is written under the tile


# ---- the speed-against-error report -------------------------------------------------------

def test_report_quick_writes_the_fields(tmp_path):
    """`python -m fixedgl.bench --report DIR --quick` (tiny sizes): the files and their
    fields, not the speeds."""
    pytest.importorskip("OpenGL")
    out = tmp_path / "rep"
    cmd = [sys.executable, "-m", "fixedgl.bench", "--report", str(out), "--quick", "--frames", "1",
           "--size", "64x64", "--max-vertices", "1e3", "--max-calls", "10",
           "--scene", "floor", "--scene", "lights1", "--scene", "animated", "--scene", "spotquad"]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert r.returncode == 0, r.stderr
    md = (out / "report.md").read_text()
    for field in ("machine:", "renderer:", "versions:", "PyOpenGL", "floor ms", "fixedgl / floor",
                  "worst level", "within 1 level", "## Options", "within 1 vs fine mesh", "## Scaling",
                  "draw calls", "jobs"):
        assert field in md
    import csv
    rows = list(csv.DictReader(open(out / "report.csv")))
    assert set(rows[0]) == {"section", "name", "option", "backend", "x", "frame_ms", "worst_level", "within_1_share",
                            "true_worst_level", "true_within_1_share"}
    scenes = {(r["name"], r["backend"]) for r in rows if r["section"] == "scene"}
    assert {("floor", "fixedgl"), ("floor", "PyOpenGL"), ("floor", "floor"), ("lights1", "fixedgl")} <= scenes
    fl = next(r for r in rows if r["section"] == "scene" and r["name"] == "floor" and r["backend"] == "fixedgl")
    assert fl["worst_level"] != "" and 0.0 <= float(fl["within_1_share"]) <= 1.0
    # every option a row: the lighting options on the lit scenes, batching and instancing on all
    options = {(r["name"], r["option"]): r for r in rows if r["section"] == "scene" and r["backend"] == "fixedgl"}
    for name in ("floor", "lights1", "animated", "spotquad"):
        assert {(name, o) for o in ("default", "batching off", "instancing off")} <= set(options)
    for name in ("lights1", "animated", "spotquad"):
        assert {(name, "per-pixel lighting"), (name, "specialize off")} <= set(options)
    assert ("floor", "per-pixel lighting") not in options
    assert options[("spotquad", "specialize off")]["worst_level"] in ("0", "1")
    # the one-quad spot: per-vertex (exact) misses it, per-pixel lighting shows it (far from
    # Mesa, closer to the finely tessellated floor)
    exact, pixel = options[("spotquad", "default")], options[("spotquad", "per-pixel lighting")]
    assert exact["worst_level"] in ("0", "1") and int(pixel["worst_level"]) > 100
    assert float(pixel["true_within_1_share"]) > float(exact["true_within_1_share"])
    assert exact["true_worst_level"] != "" and options[("floor", "default")]["true_worst_level"] == ""
    assert {r["backend"] for r in rows if r["section"] == "scaling vertices"} == {"fixedgl", "PyOpenGL", "floor"}
    assert {r["x"] for r in rows if r["section"] == "scaling calls"} == {"1", "10"}
    assert {r["option"] for r in rows if r["section"] == "jobs"} == {"1 jobs", "2 jobs", "4 jobs"}
    for png in ("speed_vs_error.png", "scaling.png"):
        assert Image.open(out / png).format == "PNG"
