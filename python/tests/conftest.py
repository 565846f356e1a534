"""Shared fixtures of the Python bindings' tests (issue 17).

The C++ side of "the same row through both" is the command-line tool (BLADEROW_CLI, set by
ctest): it runs a case file through the same library and writes its tables in %.17g.
"""
import csv
import math
import os
import subprocess

import numpy as np
import pytest

import bladerow as br

ROTOR12_BLADE = dict(mu=258.5, r_alpha=0.5774, omega_h=0.357)
ROTOR12_GAP_CHORD = 0.534
ROTOR12_STAGGER_DEG = 55.6


@pytest.fixture
def geometry():
    return br.CascadeGeometry(ROTOR12_GAP_CHORD, stagger_deg=ROTOR12_STAGGER_DEG)


def rotor12_row(blades=56, dof="torsion-only", level=0.0, zeta_alpha=0.0):
    blade = br.BladeProperties(**ROTOR12_BLADE, zeta_alpha=zeta_alpha)
    row = br.tuned_row(blades, blade, dof)
    if level:
        row = br.apply_deviations(row, "omega_alpha", br.alternating_deviations(blades, level))
    return row


def cli():
    path = os.environ.get("BLADEROW_CLI", "")
    if not path or not os.path.exists(path):
        pytest.skip("the bladerow tool (BLADEROW_CLI) is not built")
    return path


def case_text(blades, dof, analyses, mistuning="", zeta_alpha=0.0):
    """A case file of a Rotor-12 row (examples/rotor12/fig06.toml's blade)."""
    return f"""[row]
blades = {blades}
gap_chord = {ROTOR12_GAP_CHORD}
stagger_deg = {ROTOR12_STAGGER_DEG}
dof = "{dof}"

[blade]
mu = 258.5
r_alpha = 0.5774
omega_h = 0.357
omega_alpha = 1.0
zeta_alpha = {zeta_alpha}

{mistuning}

{analyses}
"""


def run_case(tmp_path, text):
    """Runs the case through `bladerow run`; returns the result folder."""
    case = tmp_path / "case.toml"
    case.write_text(text)
    out = tmp_path / "case.out"
    subprocess.run([cli(), "run", str(case), "-o", str(out), "--quiet"], check=True,
                   stdout=subprocess.DEVNULL)
    return out


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def cli_lines(args):
    return subprocess.run([cli()] + args, check=True, capture_output=True,
                          text=True).stdout.splitlines()


def close(a, b, rel):
    return math.isclose(a, b, rel_tol=rel, abs_tol=rel)


def relative_error(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))
