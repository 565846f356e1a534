"""Monte Carlo studies through the bindings: each sample's record against the same sample's
row solved on its own (sample_row + the façade's calls: the dense E-matrix modes, the flutter
search), reproducibility across threads, error mapping."""
import math

import numpy as np
import pytest

import bladerow as br
from conftest import rotor12_row

MODEL = [{"field": "omega_alpha", "distribution": "normal"}]


def test_study_records_equal_single_samples(geometry):
    tuned = rotor12_row(8, dof="coupled", zeta_alpha=0.002)
    study = br.run_study(tuned, geometry, MODEL, levels=[0.01], samples=3, seed=11,
                         modes_k=0.642, flutter_range=(0.3, 1.5, 20))
    assert study.status == "converged", study.message
    rec = study.records
    assert rec["value"].dtype == np.float64 and rec["seed"].dtype == np.uint64
    assert sorted(set(rec["quantity"])) == ["flutter_speed", "localisation", "mu_bar"]
    for i in range(3):
        seed = br.sample_seed(11, i)
        row = br.sample_row(tuned, MODEL, 0.01, seed)
        assert np.all(row.field("mu") == 258.5) and not row.is_tuned()
        problem = br.Problem(row, geometry, k_range=(0.3, 1.5, 20))
        dense = br.solve_all_modes(problem, 0.642, method="dense-e-matrix")
        flutter = br.solve_flutter(problem)
        pick = lambda q: rec["value"][(rec["sample"] == i) & (np.array(rec["quantity"]) == q)]
        assert int(rec["seed"][rec["sample"] == i][0]) == seed
        assert pick("mu_bar")[0] == pytest.approx(dense.mu_bar[0], abs=1e-10)
        speed = flutter.flutter_speed if flutter.flutter_speed is not None else math.inf
        assert pick("flutter_speed")[0] == pytest.approx(speed, rel=1e-7)


def test_study_same_records_on_two_threads(geometry):
    tuned = rotor12_row(6, dof="coupled")
    one = br.run_study(tuned, geometry, MODEL, [0.0, 0.02], 4, seed=5, modes_k=1.0, threads=1)
    two = br.run_study(tuned, geometry, MODEL, [0.0, 0.02], 4, seed=5, modes_k=1.0, threads=2)
    assert np.array_equal(one.records["value"], two.records["value"])
    assert len(one.records["value"]) == 2 * 4 * 2  # levels x samples x (mu_bar, localisation)


def test_study_errors(geometry):
    tuned = rotor12_row(6)
    with pytest.raises(ValueError, match="sigma_rate"):
        br.run_study(tuned, geometry, [{"field": "omega_alpha", "sigma_rate": 1.0}], [0.01], 2)
    with pytest.raises(ValueError, match="uniformly"):
        br.run_study(tuned, geometry, [{"distribution": "uniformly"}], [0.01], 2)
    bad = br.run_study(tuned, geometry, MODEL, [-0.01], 2, modes_k=1.0)
    assert bad.status == "invalid-input" and "level" in bad.message


def test_subsonic_study_on_one_interpolant_equals_direct_tables(geometry):
    # 32 searches read one SubsonicInterpolant; the same samples' searches on direct subsonic
    # tables (Problem(mach=...), the facade's direct path) give the same flutter speeds.
    tuned = rotor12_row(3, dof="coupled")
    study = br.run_study(tuned, geometry, MODEL, [0.02], 32, seed=5,
                         flutter_range=(0.3, 1.6, 12), mach=0.5)
    assert study.status == "converged", study.message
    assert study.flutter_tables_path == "subsonic-interpolant"
    rec = study.records
    finite = 0
    for i in range(2):
        row = br.sample_row(tuned, MODEL, 0.02, br.sample_seed(5, i))
        flutter = br.solve_flutter(br.Problem(row, geometry, k_range=(0.3, 1.6, 12), mach=0.5))
        speed = flutter.flutter_speed if flutter.flutter_speed is not None else math.inf
        value = rec["value"][rec["sample"] == i][0]
        assert value == pytest.approx(speed, rel=1e-7)
        finite += math.isfinite(speed)
    assert finite > 0
    few = br.run_study(tuned, geometry, MODEL, [0.02], 2, seed=5, flutter_range=(0.3, 1.6, 12),
                       mach=0.5)
    assert few.flutter_tables_path.startswith("direct (2 searches")
    with pytest.raises(ValueError):
        br.run_study(tuned, geometry, MODEL, [0.02], 2, flutter_range=(0.3, 1.6, 12), mach=1.2)
