"""The models beyond the paper's through Python: filtered noise tends to white noise as its
correlation time shrinks (rates within their combined interval) and slows escapes when it grows;
the filtered models' basins on the slice z = 0 are the white model's; the Helmholtz oscillator
runs the whole pipeline."""
import math

import numpy as np
import pytest

import escapade

PERIOD = escapade.Duffing().period


def rate(model, sigma, trials, seed=3):
    r = escapade.run_ensemble(model, sigma, trials=trials, periods=3000, steps_per_period=128, scheme="ou-strang",
                              seed=seed, progress=False)
    e = r["statistics"]["escape_rate"]
    return e["rate_per_period"], e["events"]


def test_ou_noise_tends_to_white_noise_as_tau_c_shrinks():
    """At tau_c = 0.005 periods the OU force's spectral density at the resonance is white noise's
    to 1e-4 (1 / (1 + (Omega tau_c)^2)): the rates must agree within their combined 95% interval,
    the standard error of each log rate being 1 / sqrt(events). At tau_c = 0.3 periods the density
    there is a fifth of white noise's: the rate must fall far outside that interval."""
    sigma, trials = 0.006, 3000
    white, n_white = rate(escapade.Duffing(), sigma, trials)
    short, n_short = rate(escapade.DuffingOU(tau_c=0.005 * PERIOD), sigma, trials, seed=4)
    long_, n_long = rate(escapade.DuffingOU(tau_c=0.3 * PERIOD), sigma, trials, seed=5)
    se = math.sqrt(1 / n_white + 1 / n_short)
    assert abs(math.log(short / white)) < 1.96 * se, (white, short, se)
    assert math.log(white / long_) > 5 * math.sqrt(1 / n_white + 1 / max(n_long, 1)), (white, long_)


def test_band_pass_noise_tends_to_white_noise_as_the_band_widens():
    """A band-pass force of bandwidth 200 (a thousand times the resonance's width) centred on the
    forcing frequency has white noise's density across the resonance to 1e-4."""
    sigma, trials = 0.006, 3000
    white, n_white = rate(escapade.Duffing(), sigma, trials)
    wide, n_wide = rate(escapade.DuffingBandpass(omega_c=0.9, bandwidth=200.0), sigma, trials, seed=6)
    se = math.sqrt(1 / n_white + 1 / n_wide)
    assert abs(math.log(wide / white)) < 1.96 * se, (white, wide, se)


def test_filtered_models_basins_on_the_slice_are_the_white_models():
    """On the slice z = 0 the noise state stays at rest without noise, so the flow is Duffing's:
    the labels agree but where a capture ball of another radius (the 3-D check samples the z axis
    too) decides a point on a basin's edge."""
    white = escapade.basins(escapade.Duffing(), nx=81, nv=81, progress=False)
    ou = escapade.basins(escapade.DuffingOU(tau_c=1.0), nx=81, nv=81, progress=False)
    assert ou["legend"] == white["legend"]
    assert np.mean(ou["labels"] == white["labels"]) > 0.999
    for name in white["legend"]:
        assert ou["fractions"][name] == pytest.approx(white["fractions"][name], abs=2e-3)


def test_helmholtz_runs_the_pipeline():
    m = escapade.Helmholtz()
    fr = escapade.frequency_response(m, omega_min=0.5, omega_max=1.1)
    assert [f["name"] for f in fr["folds"]] == ["jump-up", "jump-down"]
    assert fr["folds"][1]["Omega"] < m.Omega < fr["folds"][0]["Omega"]
    r = escapade.run_ensemble(m, 0.02, trials=64, periods=1000, steps_per_period=128, scheme="ou-strang",
                              progress=False)
    assert r["settings"]["model"]["kind"] == "helmholtz"
    assert r["statistics"]["escaped"] > 32
    q = escapade.quasipotential(m, "high_to_low", method="direct")
    # The barrier and the observed rate: exp(-U / sigma^2) must not exceed the rate by orders.
    assert 0 < q["barrier"] < 0.02**2 * 10


def test_a_higher_dimensional_model_gets_a_clear_quasipotential_error():
    with pytest.raises(ValueError, match="two-dimensional for now: duffing_ou has a 3-dimensional state"):
        escapade.quasipotential(escapade.DuffingOU())
