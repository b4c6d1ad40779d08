"""The models working together as the simulator and the paper figures use them."""

import control
import numpy as np
import pytest

from afmid.models import scan, zdynamics


@pytest.fixture(scope="module")
def z_plant():
    params = zdynamics.ZDynamicsParams()
    tf = zdynamics.z_transfer_function(20.0, params) * params.deflection_sensitivity_m_per_v
    return params, tf


def test_scaled_realisation_keeps_poles_and_dc_gain(z_plant):
    _, tf = z_plant
    ss = scan.frequency_scaled_state_space(tf)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(ss.A)),
                               np.sort_complex(tf.poles()), rtol=1e-8)
    assert control.dcgain(ss) == pytest.approx(control.dcgain(tf), rel=1e-10)
    for fs in (1e5, 1e6):   # the raw control.ss realisation turns these unstable
        discrete = control.c2d(ss, 1 / fs)
        assert np.max(np.abs(np.linalg.eigvals(discrete.A))) < 1


def _step_scan(ratio, gain, speed=20e-6):
    params = zdynamics.ZDynamicsParams()
    tf = zdynamics.z_transfer_function(ratio, params) * params.deflection_sensitivity_m_per_v
    dc = float(control.dcgain(tf))
    k_c = params.cantilever_stiffness_n_per_m
    x = np.arange(300) * 10e-9
    profile = np.where(x > 0.5e-6, 20e-9, 0.0)
    kp, ki = 0.005 * gain / dc, 2 * np.pi * 40 * gain / dc
    result = scan.simulate_scan(profile, None, speed, tf, kp, ki, 5e-9, k_c, ratio * k_c,
                                adhesion_force=1e-9, x=x, sample_rate=1e5)
    return result, scan.closed_loop_poles(tf, kp, ki, sample_rate=1e5)


def _ringing_after_step(result):
    """(dominant frequency above 100 Hz, peak-to-peak) of the recorded height from 10 ms
    after the up-step on."""
    settled = result.position > 0.5e-6 + 20e-6 * 0.01
    residual = result.recorded_height[settled] - 20e-9
    residual = residual - residual.mean()
    freq = np.fft.rfftfreq(len(residual), 1 / result.sample_rate)
    power = np.abs(np.fft.rfft(residual * np.hanning(len(residual)))) ** 2
    band = freq > 100
    return freq[band][np.argmax(power[band])], np.ptp(residual)


def test_high_gains_ring_at_the_bending_mode_low_gains_do_not():
    """Seed V-E: high bandwidth makes the image oscillate at the 380 Hz bending mode.
    The mode is a pole-zero dipole, so the loop stays stable and rings instead."""
    low, low_poles = _step_scan(1.0, 1.0)
    high, high_poles = _step_scan(1.0, 20.0)
    assert np.max(low_poles.real) < 0 and np.max(high_poles.real) < 0
    frequency, ringing = _ringing_after_step(high)
    assert 360 < frequency < 400
    assert ringing > 0.1e-9
    medium = _ringing_after_step(_step_scan(1.0, 8.0)[0])[1]
    assert ringing > 1.5 * medium      # the ringing grows with the gains


def test_ringing_vanishes_where_the_bending_zero_cancels_its_pole():
    """Seed V-E: a set-point moving k_s/k_c to the cancellation ratio hides the mode."""
    cancel = zdynamics.cancellation_ratio(zdynamics.ZDynamicsParams(), 0)
    at_cancel = _ringing_after_step(_step_scan(cancel, 20.0)[0])[1]
    away = _ringing_after_step(_step_scan(1.0, 20.0)[0])[1]
    assert at_cancel < 0.1 * away


def test_faster_scans_round_the_step_edges_more():
    rises = []
    for speed in (20e-6, 80e-6, 320e-6):
        result, _ = _step_scan(20.0, 1.0, speed)
        rises.append(scan.edge_rise_distance(result.position, result.recorded_height, 0.5e-6,
                                             0.0, 20e-9))
    assert rises[0] < rises[1] < rises[2]


def test_scan_on_z_model_tracks_flat_sample(z_plant):
    params, tf = z_plant
    dc = float(control.dcgain(tf))
    x = np.arange(128) * 40e-9
    result = scan.simulate_scan(np.full(128, 50e-9), None, 50e-6, tf, 0.005 / dc,
                                2 * np.pi * 40 / dc, 5e-9, params.cantilever_stiffness_n_per_m,
                                20 * params.cantilever_stiffness_n_per_m, x=x)
    np.testing.assert_allclose(result.image, 50e-9, atol=1e-12)
    assert not result.lost_contact
