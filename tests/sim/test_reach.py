"""Exact-pair certificate, interval LP and wheel budgets (sim/control/reach.py;
docs/platform.md, reachability)."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from sim.control.reach import (
    EXCESS_TOL,
    certificate_theta_slack,
    discretisation,
    exact_pair_certificate,
    interval_reachable,
    rest_to_rest_envelope,
    wheel_budgets,
)

A_THETA = 4 * 1200.0 / 2043.0  # a_θ = 4 τ_max / I_yy ≈ 2.35 rad/s² (paper Sec. IV)
PROPERTY = settings(max_examples=120, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.filter_too_much])

angles = st.floats(-1.2, 1.2)
rates = st.floats(-0.9, 0.9)
budgets = st.floats(0.0, 0.8)
accels = st.floats(1.0, 3.0)
times = st.floats(0.2, 2.2)
surfaces = st.floats(-0.3, 0.3)


def exact_lp(theta0, omega0, b_up, b_down, a, T, theta_surf=0.0, theta_slack=0.0):
    return interval_reachable(theta0, omega0, b_up, b_down, a, T, theta_surf,
                              theta_half=theta_slack, omega_half=0.0)


# --- wheel budgets -------------------------------------------------------------------------

def test_budget_asymmetry_at_forward_roll_nose_up_is_tighter():
    # All wheels at +40 rad/s forward roll: throttle headroom 85.7, brake headroom 165.7.
    b = wheel_budgets([40.0] * 4, 1.2, 2043.0)
    assert b.b_up == pytest.approx(4 * 1.2 * 85.7 / 2043.0)
    assert b.b_down == pytest.approx(4 * 1.2 * 165.7 / 2043.0)
    assert b.b_up < b.b_down
    # The same pitch error is certified nose-down but not nose-up.
    T = 1.55
    d_up = rest_to_rest_envelope(T, A_THETA, b.b_up)
    d_down = rest_to_rest_envelope(T, A_THETA, b.b_down)
    x = 0.5 * (d_up + d_down)
    needs_nose_up = exact_pair_certificate(-x, 0.0, b.b_up, b.b_down, A_THETA, T)
    needs_nose_down = exact_pair_certificate(+x, 0.0, b.b_up, b.b_down, A_THETA, T)
    assert not needs_nose_up.certified and needs_nose_up.reason == "residual_exceeds_envelope"
    assert needs_nose_down.certified


def test_budget_wheel_beyond_envelope_contributes_zero_and_inertia_per_wheel():
    b = wheel_budgets([130.0, 40.0, 40.0, -130.0], [1.2, 1.2, 1.2, 1.2], 2043.0)
    assert b.b_up == pytest.approx(1.2 * (85.7 * 2 + 255.7) / 2043.0)
    assert b.b_down == pytest.approx(1.2 * (255.7 + 165.7 * 2) / 2043.0)
    scalar = wheel_budgets([130.0, 40.0, 40.0, -130.0], 1.2, 2043.0)
    assert scalar == b


@pytest.mark.parametrize("speeds", [[], [math.nan, 0, 0, 0]])
def test_budget_rejects_bad_wheels(speeds):
    with pytest.raises(ValueError):
        wheel_budgets(speeds, 1.2, 2043.0)


# --- closed form: hand cases ---------------------------------------------------------------

def test_rate_beyond_directional_budget_is_uncertified_and_lp_agrees():
    # natural 35°/13 m/s jump as measured on a prototype: ω₀ = −0.665 rad/s nose-down at
    # takeoff; wheels ≈ +40 rad/s give B↑ ≈ 0.20 rad/s, far less than the 0.665 rad/s the
    # wheels would have to add.
    b = wheel_budgets([40.0] * 4, 1.2, 2043.0)
    cert = exact_pair_certificate(0.58, -0.665, b.b_up, b.b_down, A_THETA, 1.55)
    assert not cert.certified and cert.reason == "rate_infeasible"
    assert not exact_lp(0.58, -0.665, b.b_up, b.b_down, A_THETA, 1.55).feasible
    # and the same state is outside the interval set: |ω(T)| ≥ 0.665 − B↑ > 25°/s
    res = interval_reachable(0.58, -0.665, b.b_up, b.b_down, A_THETA, 1.55)
    assert not res.feasible and res.excess > 0
    assert abs(res.omega_T) == pytest.approx(0.665 - b.b_up, abs=1e-6)


@pytest.mark.parametrize("b", [0.0, 0.3])
def test_zero_error_state_is_certified(b):
    cert = exact_pair_certificate(0.1, 0.0, b, b, A_THETA, 1.0, theta_surf=0.1)
    assert cert.certified and cert.reason == "ok" and cert.residual == 0.0
    assert exact_lp(0.1, 0.0, b, b, A_THETA, 1.0, theta_surf=0.1).feasible


def test_time_infeasible():
    cert = exact_pair_certificate(0.0, 0.5, 1.0, 1.0, A_THETA, 0.5 / A_THETA * 0.9)
    assert not cert.certified and cert.reason == "time_infeasible"


def test_margins_follow_spec_steps():
    cert = exact_pair_certificate(0.2, 0.3, 0.5, 0.6, 2.0, 1.5, theta_surf=-0.1)
    assert cert.t1 == pytest.approx(0.15)
    assert cert.theta1 == pytest.approx(0.2 + 0.3 * 0.15 / 2)
    assert cert.t_remaining == pytest.approx(1.35)
    assert (cert.b_up_after, cert.b_down_after) == pytest.approx((0.8, 0.3))
    assert cert.residual == pytest.approx(-0.1 - cert.theta1)
    # Δ < 0 uses B↓' = 0.3 < a T₁/2: trapezoid D = w (T₁ − w/a)
    assert cert.envelope == pytest.approx(0.3 * (1.35 - 0.3 / 2.0))
    assert cert.certified and cert.residual_margin == pytest.approx(cert.envelope
                                                                    - abs(cert.residual))
    assert rest_to_rest_envelope(1.0, 2.0, 5.0) == pytest.approx(0.5)  # triangle a T²/4


def test_discretisation_error_direction_at_the_certificate_boundary():
    # On the certificate boundary (|Δ| = D) the continuous optimum is bang-bang with switches
    # off the 10 ms grid: the zero-width LP misses by less than the documented slack.
    T, b = 1.555, 0.5
    theta0 = -rest_to_rest_envelope(T, A_THETA, b)
    cert = exact_pair_certificate(theta0, 0.0, b, b, A_THETA, T)
    assert cert.certified and cert.residual_margin == pytest.approx(0.0, abs=1e-12)
    strict = exact_lp(theta0, 0.0, b, b, A_THETA, T)
    assert not strict.feasible
    miss = abs(strict.theta_T) - 0.0
    assert 0 < miss <= certificate_theta_slack(A_THETA, T)
    assert exact_lp(theta0, 0.0, b, b, A_THETA, T,
                    theta_slack=certificate_theta_slack(A_THETA, T)).feasible


def test_discretisation_keeps_horizon_exact():
    assert discretisation(1.55) == (155, pytest.approx(0.01))
    n, h = discretisation(1.552)  # not a multiple of dt: one more, shorter cell (never longer)
    assert n == 156 and h == pytest.approx(1.552 / 156) and h < 0.01
    assert discretisation(0.004) == (1, pytest.approx(0.004))


@pytest.mark.parametrize("bad", [dict(b_up=-0.1), dict(T=0.0), dict(theta0=math.nan)])
def test_invalid_inputs_raise(bad):
    args = dict(theta0=0.0, omega0=0.0, b_up=0.2, b_down=0.2, a_theta=A_THETA, T=1.0)
    args.update(bad)
    with pytest.raises(ValueError):
        exact_pair_certificate(**args)
    with pytest.raises(ValueError):
        interval_reachable(**args)


# --- properties ----------------------------------------------------------------------------

@PROPERTY
@given(angles, rates, budgets, budgets, accels, times, surfaces)
def test_closed_form_never_certifies_what_the_lp_rejects(theta0, omega0, b_up, b_down, a, T,
                                                         theta_surf):
    cert = exact_pair_certificate(theta0, omega0, b_up, b_down, a, T, theta_surf)
    if cert.certified:
        slack = certificate_theta_slack(a, T)
        assert exact_lp(theta0, omega0, b_up, b_down, a, T, theta_surf, slack).feasible


@PROPERTY
@given(rates, budgets, budgets, accels, times, surfaces, st.sampled_from([-1.0, 1.0]),
       st.floats(0.9, 1.0))
def test_closed_form_boundary_states_are_lp_feasible(omega0, b_up, b_down, a, T, theta_surf,
                                                     sign, fraction):
    # Construct θ₀ so the residual sits at (or just inside) the rest-to-rest envelope: the
    # states where the discretisation gap is largest.
    assume(-b_up <= omega0 <= b_down and abs(omega0) / a <= T)
    t1 = abs(omega0) / a
    w = b_up + omega0 if sign > 0 else b_down - omega0
    delta = sign * fraction * rest_to_rest_envelope(T - t1, a, w)
    theta0 = theta_surf - delta - omega0 * t1 / 2
    cert = exact_pair_certificate(theta0, omega0, b_up, b_down, a, T, theta_surf)
    assume(cert.certified)
    slack = certificate_theta_slack(a, T)
    assert exact_lp(theta0, omega0, b_up, b_down, a, T, theta_surf, slack).feasible


@PROPERTY
@given(st.floats(0.05, 1.0), st.floats(0.0, 0.8), accels, times, surfaces,
       st.sampled_from(["up", "down", "time"]), st.floats(1e-4, 0.5))
def test_rate_or_time_violations_are_never_certified(magnitude, budget, a, T, theta_surf,
                                                     kind, excess):
    if kind == "up":  # nose-down rate larger than the nose-up budget can remove
        omega0, b_up, b_down = -magnitude, max(magnitude - excess, 0.0), budget
    elif kind == "down":
        omega0, b_up, b_down = magnitude, budget, max(magnitude - excess, 0.0)
    else:  # enough budget, not enough time to null the rate
        omega0, b_up, b_down = magnitude, budget, magnitude + budget
        T = magnitude / a * (1 - min(excess, 0.9))
    cert = exact_pair_certificate(0.0, omega0, b_up, b_down, a, T, theta_surf)
    assert not cert.certified
    assert cert.reason == ("time_infeasible" if kind == "time" else "rate_infeasible")
    # a violation proves the exact pair unreachable: the LP rejects it too
    assert not exact_lp(0.0, omega0, b_up, b_down, a, T, theta_surf).feasible


@PROPERTY
@given(angles, rates, budgets, budgets, times,
       st.floats(0.0, 0.8), st.floats(0.0, 0.6), st.floats(0.0, 0.5), st.floats(0.0, 0.4))
def test_widening_the_interval_never_removes_feasibility(theta0, omega0, b_up, b_down, T,
                                                         th_half, om_half, d_th, d_om):
    narrow = interval_reachable(theta0, omega0, b_up, b_down, A_THETA, T, 0.0, th_half, om_half)
    wide = interval_reachable(theta0, omega0, b_up, b_down, A_THETA, T, 0.0,
                              th_half + d_th, om_half + d_om)
    assert narrow.status == 0 and wide.status == 0
    assert wide.excess <= narrow.excess + EXCESS_TOL
    if narrow.feasible:
        assert wide.feasible
        assert abs(narrow.theta_T) <= th_half + 1e-7
        assert abs(narrow.omega_T) <= om_half + 1e-7
