"""examples/python/fig06_flutter.py reproduces fig. 6 as the C++ main job prints it (the
README's scripts/rotor12.sh output, computed by the `bladerow` tool from fig06.toml)."""
import os
import pathlib
import re
import subprocess
import sys

SOURCE = pathlib.Path(os.environ.get("BLADEROW_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


def readme_line(name):
    text = (SOURCE / "README.md").read_text()
    return re.search(rf"^  {name} +(0%:.*)$", text, re.M).group(1).strip()


def test_fig06_script_prints_the_main_jobs_numbers(tmp_path):
    png = tmp_path / "fig06.png"
    out = subprocess.run([sys.executable, str(SOURCE / "examples/python/fig06_flutter.py"),
                          "-o", str(png)], check=True, capture_output=True, text=True).stdout
    for name in ("undamped", "damped"):
        got = re.search(rf"^  {name} +(0%:.*)$", out, re.M).group(1).strip()
        assert got == readme_line(name)
    assert png.stat().st_size > 10000 and png.read_bytes()[:4] == b"\x89PNG"
