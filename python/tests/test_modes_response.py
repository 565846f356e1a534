"""Modes and forced responses through the bindings against the C++ tool and the dense path;
NumPy dtype, shape and ownership of the results."""
import numpy as np
import pytest

import bladerow as br
from conftest import case_text, read_csv, relative_error, rotor12_row, run_case


def test_all_modes_equal_cpp_tool(tmp_path, geometry):
    mistuning = '[mistuning]\nkind = "random-normal"\nlevel = 0.01\nseed = 3'
    out = run_case(tmp_path, case_text(12, "coupled", "[modes]\nk = 0.642", mistuning))
    cpp = read_csv(out / "eigenvalues.csv")
    cpp_gamma = np.array([float(r["gamma_re"]) + 1j * float(r["gamma_im"]) for r in cpp])
    row = br.mistune(rotor12_row(12, dof="coupled"), "random-normal", level=0.01, seed=3)
    result = br.solve_all_modes(br.Problem(row, geometry), 0.642, method="dense-e-matrix")
    assert result.status == "converged" and result.count == 24
    assert relative_error(result.gamma, cpp_gamma) < 1e-12


def test_modes_fast_vs_dense_and_arrays(geometry):
    row = br.mistune(rotor12_row(12, dof="coupled"), "random-normal", level=0.01, seed=3)
    problem = br.Problem(row, geometry)
    dense = br.solve_all_modes(problem, 0.642, method="dense-e-matrix")
    fast = br.solve_all_modes(problem, 0.642)  # automatic: dense physical / woodbury
    assert relative_error(np.sort_complex(fast.gamma), np.sort_complex(dense.gamma)) < 1e-10
    head = br.solve_least_stable(problem, 0.642, count=4)
    assert head.usable and head.count == 4
    assert np.allclose(head.mu_bar, dense.mu_bar[:4], rtol=0, atol=1e-12)
    # dtype / shape / ownership
    gamma = dense.gamma
    assert gamma.dtype == np.complex128 and gamma.shape == (24,)
    assert not gamma.flags.owndata and gamma.base is not None  # the Eigen buffer, by capsule
    assert dense.mu_bar.dtype == np.float64 and dense.dominant_r.dtype == np.int64
    blades = dense.blades
    assert blades.shape == (24, 12, 2) and blades.dtype == np.complex128
    assert dense.waves.shape == (24, 12, 2) and dense.wave_content.shape == (24, 12)
    # normalisation (eigenmode.hpp): largest |entry| of each mode is 1
    assert np.allclose(np.abs(blades).reshape(24, -1).max(axis=1), 1.0, rtol=0, atol=1e-12)
    nu = np.real(1 / np.sqrt(gamma))
    assert np.allclose(dense.nu_bar, nu, rtol=0, atol=1e-12)


def test_response_equals_cpp_tool_and_dense(tmp_path, geometry):
    text = case_text(12, "coupled", "[response]\nk = 1.2\nengine_orders = [5]\n"
                     "omega_min = 0.99\nomega_max = 1.01\npoints = 3\nrefine = false",
                     '[mistuning]\nkind = "alternating"\nlevel = 0.01', zeta_alpha=0.002)
    cpp = [r for r in read_csv(run_case(tmp_path, text) / "response.csv")
           if float(r["omega_ratio"]) == 1.0]
    cpp_alpha = np.array([float(r["alpha_re"]) + 1j * float(r["alpha_im"]) for r in cpp])
    row = rotor12_row(12, dof="coupled", level=0.01, zeta_alpha=0.002)
    problem = br.Problem(row, geometry)
    result = br.solve_forced_response(problem, 1.2, 5, 1.0)
    dense = br.solve_forced_response(problem, 1.2, 5, 1.0, method="dense-e-matrix")
    assert result.usable and dense.usable
    assert relative_error(result.blades[:, 1], cpp_alpha) < 1e-9
    assert relative_error(result.blades, dense.blades) < 1e-9
    blades = result.blades  # a view of the result's own matrix
    assert blades.shape == (12, 2) and blades.dtype == np.complex128
    assert blades.base is result and not blades.flags.owndata and not blades.flags.writeable
    del result
    assert np.isfinite(blades).all()  # the view keeps the result alive


def test_sweep_equals_single_responses(geometry):
    problem = br.Problem(rotor12_row(12, dof="coupled", level=0.01, zeta_alpha=0.002), geometry,
                         band=(0.98, 1.02, 5))
    sweep = br.solve_response_sweep(problem, 1.2, 5)
    assert sweep.usable and sweep.blades.shape == (5, 12, 2)
    assert np.allclose(sweep.omega_ratio, np.linspace(0.98, 1.02, 5), rtol=0, atol=1e-15)
    one = br.solve_forced_response(problem, 1.2, 5, float(sweep.omega_ratio[2]))
    assert relative_error(sweep.blades[2], one.blades) < 1e-9
    given = br.solve_response_sweep(problem, 1.2, 5, omega_ratios=[1.0, 1.01])
    assert given.blades.shape == (2, 12, 2)


def test_failures_are_statuses(geometry):
    problem = br.Problem(rotor12_row(12, dof="coupled"), geometry)
    bad = br.solve_forced_response(problem, 1.2, 12, 1.0)
    assert bad.status == "invalid-input" and "engine" in bad.message and not bad.usable
    singular = br.solve_forced_response(problem, 1.2, 5, 0.999999)  # undamped, tuned
    assert singular.status in ("converged", "singular")
    wrong = br.solve_all_modes(br.Problem(rotor12_row(12, level=0.01), geometry), 0.6,
                               method="tuned")
    assert wrong.status == "invalid-input"
