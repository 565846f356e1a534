"""The rest of the surface: closed forms, the parallel-axis move, explicit rows, problem
ranges, crossing modes and reports, complex wake amplitudes."""
import math

import numpy as np
import pytest

import bladerow as br
from conftest import relative_error, rotor12_row


def test_steady_lift_slope_closed_form():
    # Zero stagger: 4 (s/c) tanh(pi c / (2 s)) (aero/whitehead.hpp).
    for gap_chord in (0.5, 1.0, 2.0):
        got = br.steady_lift_slope(br.CascadeGeometry(gap_chord))
        assert got == pytest.approx(4 * gap_chord * math.tanh(math.pi / (2 * gap_chord)), rel=1e-8)


def test_moved_to_axis_parallel_axis_rule():
    # Rotor 12 (c.g. at mid-chord): r_alpha 0.5774 about a = 0 is 0.7638 about a = +-0.5.
    blade = br.BladeProperties(mu=258.5, r_alpha=0.5774)
    for a in (-0.5, 0.5):
        moved = blade.moved_to_axis(a)
        assert moved.r_alpha == pytest.approx(math.sqrt(0.5774**2 + 0.25), rel=1e-15)
        assert moved.x_alpha == pytest.approx(-a, abs=1e-15) and moved.a == a
    assert round(blade.moved_to_axis(0.5).r_alpha, 4) == 0.7638


def test_explicit_row_and_values():
    blades = [br.BladeProperties(omega_alpha=w) for w in (1.0, 1.02, 0.98)]
    row = br.BladeRow(blades, dof="bending-only", omega0=2.0)
    assert row.dof == "bending-only" and row.omega0 == 2.0 and row.reference_frequency() == 2.0
    assert [b.omega_alpha for b in row.blades] == [1.0, 1.02, 0.98]
    other = row.with_values("mu", [1.0, 2.0, 3.0])
    assert np.array_equal(other.field("mu"), [1.0, 2.0, 3.0]) and row.field("mu")[1] == 1.0
    with pytest.raises(ValueError, match="torsion"):
        br.BladeRow(blades, dof="twist")
    with pytest.raises(ValueError):
        br.BladeRow(blades[:1])  # N >= 2


def test_problem_ranges_and_crossing_mode(geometry):
    problem = br.Problem(rotor12_row(8, dof="coupled", level=0.01), geometry)
    problem.k_range = (0.2, 1.5, 30)
    problem.band = (0.95, 1.05, 11)
    assert problem.k_range == (0.2, 1.5, 30) and problem.band == (0.95, 1.05, 11)
    result = br.solve_flutter(problem)
    crossing = result.search.critical
    assert crossing.k == pytest.approx(crossing.nu_bar / crossing.speed, rel=1e-14)
    assert crossing.converged and abs(crossing.mu_bar) <= 1e-10
    mode = crossing.blades
    assert mode.shape == (8, 2) and mode.base is crossing and not mode.flags.writeable
    assert np.max(np.abs(mode)) == pytest.approx(1.0, abs=1e-12)  # eigenmode.hpp normalisation
    r, beta, content = crossing.dominant_phases[0]
    assert r == crossing.dominant_r and beta == pytest.approx(360.0 * r / 8)
    assert "k_F" in result.search.full_report() and problem.aero_evaluations > 0
    assert result.search.k_min == 0.2 and result.search.k_max == 1.5


def test_wake_amplitude_is_linear(geometry):
    problem = br.Problem(rotor12_row(8, dof="coupled", level=0.01, zeta_alpha=0.002), geometry)
    one = br.solve_forced_response(problem, 1.2, 3, 1.0)
    phased = br.solve_forced_response(problem, 1.2, 3, 1.0, amplitude=0.5j)
    assert relative_error(phased.blades, 0.5j * one.blades) < 1e-12
    assert relative_error(phased.waves, 0.5j * one.waves) < 1e-12
    assert one.gamma == pytest.approx(1.0) and one.omega_ratio == 1.0
