"""Cascade coefficients through the bindings against the C++ tool, Theodorsen and each other."""
import os
import signal
import threading

import numpy as np
import pytest
import scipy.special

import bladerow as br
from conftest import cli_lines, relative_error


def test_table_equals_cpp_tool(geometry):
    # The same call through `bladerow aero` (C++, %.17g): equal to the last bits.
    got = br.cascade_coefficients_all(geometry, 0.642, 56, elastic_axis=0.0)
    lines = cli_lines(["aero", "--gap-chord", "0.534", "--stagger", "55.6", "--k", "0.642",
                       "--blades", "56", "--axis", "0"])
    assert lines[0].startswith("r,beta_deg,l_hh_re")
    cpp = np.array([[float(v) for v in line.split(",")[2:]] for line in lines[1:]])
    cpp = cpp[:, 0::2] + 1j * cpp[:, 1::2]
    assert got.shape == (56, 6) and got.dtype == np.complex128
    assert relative_error(got, cpp) < 1e-14


def test_isolated_airfoil_is_theodorsen():
    # s/c = 1000: the cascade is an isolated airfoil; l_hh = 1 - 2iC(k)/k (coefficients.hpp).
    k = np.array([0.2, 0.5, 1.0])
    got = br.cascade_coefficients(br.CascadeGeometry(1000.0), k, 0.0)
    h1, h0 = scipy.special.hankel2(1, k), scipy.special.hankel2(0, k)
    theodorsen = h1 / (h1 + 1j * h0)
    assert relative_error(got[:, 0], 1 - 2j * theodorsen / k) < 1e-4


def test_vectorised_broadcast_equals_table(geometry):
    n = 8
    betas = 2 * np.pi * np.arange(n) / n
    ks = np.array([0.3, 0.642, 1.2])
    grid = br.cascade_coefficients(geometry, ks[:, None], betas[None, :], elastic_axis=-0.5)
    assert grid.shape == (3, n, 6) and grid.dtype == np.complex128
    tables = br.cascade_coefficients_all(geometry, ks, n, elastic_axis=-0.5)
    assert tables.shape == (3, n, 6)
    assert relative_error(grid, tables) < 1e-10
    scalar = br.cascade_coefficients(geometry, 0.642, betas[3], elastic_axis=-0.5)
    assert scalar.shape == (6,)
    assert relative_error(scalar, grid[1, 3]) < 1e-15
    assert br.COEFFICIENTS == ("l_hh", "l_ha", "l_ah", "l_aa", "l_wh", "l_wa")


def test_bad_input_is_value_error_with_the_library_message(geometry):
    with pytest.raises(ValueError, match="k"):
        br.cascade_coefficients(geometry, -1.0, 0.0)
    with pytest.raises(ValueError, match="gap_chord"):
        br.CascadeGeometry(0.0)
    with pytest.raises(ValueError, match="terms"):
        br.cascade_coefficients_all(geometry, 0.5, 4, terms=-3)
    with pytest.raises(ValueError, match="blades"):
        br.cascade_coefficients_all(geometry, np.array([0.5]), 0)


def test_ctrl_c_interrupts_a_long_evaluation(geometry):
    # ~10^4 points (about a second); SIGINT after 0.1 s must stop it with KeyboardInterrupt.
    k = np.linspace(0.3, 1.5, 20000)
    timer = threading.Timer(0.1, os.kill, (os.getpid(), signal.SIGINT))
    try:
        with pytest.raises(KeyboardInterrupt):
            timer.start()
            br.cascade_coefficients(geometry, k, 1.0)
    finally:
        timer.cancel()
