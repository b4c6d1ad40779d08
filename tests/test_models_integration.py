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


def test_paper_low_gains_stable_high_gains_unstable_on_z_model(z_plant):
    """With the default Z model the loop first goes unstable at the 4.5 kHz extension
    mode: a bending mode is a pole-zero dipole whose closed-loop pole stays trapped
    between its stable pole and zero."""
    params, tf = z_plant
    dc = float(control.dcgain(tf))
    low = scan.closed_loop_poles(tf, 0.005 / dc, 2 * np.pi * 40 / dc, sample_rate=1e5)
    high = scan.closed_loop_poles(tf, 0.05 / dc, 2 * np.pi * 400 / dc, sample_rate=1e5)
    assert np.max(low.real) < 0
    unstable = high[high.real > 0]
    frequency = np.abs(unstable.imag) / (2 * np.pi)
    assert unstable.size and np.all(np.abs(frequency - 4500) < 300)


def test_scan_on_z_model_tracks_flat_sample(z_plant):
    params, tf = z_plant
    dc = float(control.dcgain(tf))
    x = np.arange(128) * 40e-9
    result = scan.simulate_scan(np.full(128, 50e-9), None, 50e-6, tf, 0.005 / dc,
                                2 * np.pi * 40 / dc, 5e-9, params.cantilever_stiffness_n_per_m,
                                20 * params.cantilever_stiffness_n_per_m, x=x)
    np.testing.assert_allclose(result.image, 50e-9, atol=1e-12)
    assert not result.lost_contact
