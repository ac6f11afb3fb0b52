"""The ballistic time-base check with the modelled aerodynamic impulse (Δt_eff = Δv_z /
(g N_steps) plus the ``aero_dvz_mps`` term, docs/statistics.md)."""

import numpy as np
import pytest

from analysis.endpoints import EndpointParams, timebase_check

P = EndpointParams()
N = 100


def flight(dt_s, drag_mps2=0.0):
    """v_z over N control steps of length ``dt_s`` under g plus a constant drag."""
    k = np.arange(N + 1)
    vz = 5.0 - (P.g_mps2 - drag_mps2) * dt_s * k
    aero = drag_mps2 * dt_s * k
    return vz, aero


def test_drag_free_flight_with_the_right_time_base_passes():
    vz, aero = flight(0.01)
    assert timebase_check(vz, 0, N, P) == (True, pytest.approx(0.01))
    assert timebase_check(vz, 0, N, P, aero) == (True, pytest.approx(0.01))


def test_modelled_drag_is_not_a_time_base_fault():
    # 0.2 m/s² of upward drag: 2 % of g, twice the 1 % tolerance without the A term
    vz, aero = flight(0.01, drag_mps2=0.2)
    ok, dt_eff = timebase_check(vz, 0, N, P)
    assert not ok and dt_eff == pytest.approx(0.01 * (1 - 0.2 / P.g_mps2))
    assert timebase_check(vz, 0, N, P, aero) == (True, pytest.approx(0.01))


def test_a_wrong_time_base_still_fails_with_drag_accounted():
    vz, aero = flight(0.0105, drag_mps2=0.2)
    ok, dt_eff = timebase_check(vz, 0, N, P, aero)
    assert not ok and dt_eff == pytest.approx(0.0105)


def test_non_finite_drag_makes_the_check_not_applicable():
    vz, aero = flight(0.01)
    aero[N] = np.nan
    ok, dt_eff = timebase_check(vz, 0, N, P, aero)
    assert ok and np.isnan(dt_eff)
