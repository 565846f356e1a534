"""Blade properties, rows and mistuning through the bindings."""
import numpy as np
import pytest

import bladerow as br
from conftest import ROTOR12_BLADE, rotor12_row


def test_blade_dict_round_trip():
    blade = br.BladeProperties.from_dict(dict(ROTOR12_BLADE, zeta_alpha=0.002))
    d = blade.to_dict()
    assert d["mu"] == 258.5 and d["omega_h"] == 0.357 and d["zeta_alpha"] == 0.002
    assert d["a"] == 0.0 and d["omega_alpha"] == 1.0  # defaults of the C++ struct
    assert br.BladeProperties.from_dict(d) == blade


def test_blade_errors_name_the_field():
    with pytest.raises(ValueError, match="r_alpha"):
        br.BladeProperties(r_alpha=0.1, x_alpha=0.2)
    with pytest.raises(ValueError, match="muu"):
        br.BladeProperties.from_dict({"muu": 1.0})


def test_row_from_arrays_and_fields():
    omega = np.array([1.0, 1.01, 0.99, 1.02])
    row = br.row_from_arrays({"omega_alpha": omega, "mu": 258.5}, dof="coupled")
    assert len(row) == 4 and row.dof == "coupled" and not row.is_tuned()
    got = row.field("omega_alpha")
    assert got.dtype == np.float64 and np.array_equal(got, omega)
    assert np.all(row.field("mu") == 258.5)
    assert row.reference_frequency() == pytest.approx(omega.mean(), rel=1e-15)
    with pytest.raises(ValueError, match="mu"):
        br.row_from_arrays({"omega_alpha": omega, "mu": np.ones(3)})
    with pytest.raises(ValueError):
        br.row_from_arrays({"omega_alpha": np.array([1.0, -1.0])})


def test_mistuning_patterns():
    d = br.alternating_deviations(6, 0.01)
    assert np.array_equal(d, [0.005, -0.005] * 3)
    row = rotor12_row(6, level=0.01)
    assert np.allclose(row.field("omega_alpha"), 1 + d, rtol=0, atol=1e-15)
    r = br.random_normal_deviations(8, 0.02, 7)
    assert r.shape == (8,) and np.array_equal(r, br.random_normal_deviations(8, 0.02, 7))
    spec = br.mistune(rotor12_row(8), "random-normal", level=0.02, seed=7)
    assert np.array_equal(spec.field("omega_alpha"), 1 + r)
    rogue = br.mistune(rotor12_row(8), "rogue-blade", field="mu", level=0.1, blade=3)
    assert np.array_equal(rogue.field("mu") / 258.5, [1, 1, 1, 1.1, 1, 1, 1, 1])
    with pytest.raises(ValueError, match="blade"):
        br.rogue_blade_deviations(8, 9, 0.1)
    with pytest.raises(ValueError):
        br.apply_deviations(rotor12_row(8), "omega_alpha", np.zeros(7))
