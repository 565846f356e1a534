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


def test_readme_script_is_the_example_and_runs(tmp_path):
    # README's script (at most ten lines) == examples/python/rotor12_locus.py (less its comment line);
    # it prints the 1 % alternating flutter speed of the main job's fig. 6 line.
    text = (SOURCE / "README.md").read_text()
    python = text[text.index("## Python"):]
    block = python[python.index("```python\n") + 10:]
    block = block[:block.index("```")]
    example = (SOURCE / "examples/python/rotor12_locus.py").read_text()
    assert block == "".join(example.splitlines(True)[1:]) and len(block.splitlines()) <= 10
    out = subprocess.run([sys.executable, str(SOURCE / "examples/python/rotor12_locus.py")],
                         cwd=tmp_path, check=True, capture_output=True, text=True).stdout
    speed = float(out.split("V_F/(b omega0) =")[-1])
    assert f"{speed:.3f}" == re.search(r" 1%:([0-9.]+)", readme_line("undamped")).group(1)
    assert (tmp_path / "rotor12_locus.png").stat().st_size > 10000
