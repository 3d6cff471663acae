"""The source tree's own checks: generated regions are current, and ruff's pyflakes
rules find nothing (no undefined or unused names, no star-import guesses)."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_generated_regions_are_current():
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "generate_api.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_generator_notices_a_stale_region(tmp_path, monkeypatch):
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import generate_api
    finally:
        sys.path.pop(0)
    text = (ROOT / "fixedgl" / "GLU.py").read_text()
    stale = text.replace("GLU_SMOOTH = ", "GLU_SMOOTH_OLD = ", 1)
    fresh = generate_api.render(stale, "constants", generate_api.regions()["GLU.py"]["constants"])
    assert "GLU_SMOOTH_OLD" not in fresh and fresh == text


def test_ruff_finds_nothing():
    r = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "fixedgl", "scripts", "shaders"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
