"""The landscape from Python: the coupled-beam arrays as models like every other (names of every
coordinate, pickling, options), and every period-1 orbit at one frequency with its name, unstable
dimension, index and amplitude per displacement, and the completeness check; the paper's beam
keeps its names (high, low, saddle) and the orbits the escape problem uses."""
import pickle
import subprocess

import pytest

import escapade
from conftest import built


def test_the_arrays_are_models_like_every_other():
    a = escapade.DuffingArray2(kappa=0.03, detune2=0.01)
    assert escapade.DuffingArray2.state_names == ["x1", "x2", "v1", "v2"]
    assert escapade.DuffingArray3.state_names == ["x1", "x2", "x3", "v1", "v2", "v3"]
    assert "kappa" in a.parameters and "common" in a.parameters and "detune2" in a.parameters
    assert pickle.loads(pickle.dumps(a, protocol=0)) == a
    assert escapade.model_from_dict(a.to_dict()) == a
    with pytest.raises(ValueError, match="ring is 0"):
        escapade.DuffingArray3(ring=0.5)
    with pytest.raises(ValueError, match="common noise share"):
        escapade.DuffingArray2(common=1.5)


def test_two_coupled_beams_have_three_attractors_and_the_mirror_pair():
    l = escapade.landscape(escapade.DuffingArray2())  # kappa = 0.05 at Omega = 0.9
    assert sorted(l["stable"]) == ["HL", "LH", "LL"]
    assert l["complete"] is True and l["index_sum"] == 1
    by_name = {o["name"]: o for o in l["orbits"]}
    assert by_name["HH"]["unstable_dimension"] == 1  # the in-phase high orbit lost stability
    hl, lh = by_name["HL"], by_name["LH"]
    assert hl["amplitudes"]["x1"] == pytest.approx(lh["amplitudes"]["x2"], rel=1e-8)
    assert hl["amplitudes"]["x1"] > 0.7 > 0.3 > hl["amplitudes"]["x2"]


def test_the_commands_take_the_array_and_its_options():
    r = subprocess.run([built("escape_mc"), "--system", "duffing_array3", "--help"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    for option in ("--kappa", "--ring", "--common", "--detune3", "--from", "--to"):
        assert option in r.stdout


def test_the_paper_beams_landscape_keeps_its_names_and_orbits():
    l = escapade.landscape(escapade.Duffing())
    assert [o["name"] for o in l["orbits"]] == ["low", "saddle", "high"]
    assert l["stable"] == ["low", "high"] and l["complete"] is True and l["index_sum"] == 1
    a = escapade.attractors(escapade.Duffing())["attractors"]
    by_name = {o["name"]: o for o in l["orbits"]}
    for name in ("high", "low", "saddle"):
        assert by_name[name]["section_point"] == pytest.approx(a[name]["section_point"], abs=1e-9)
    assert by_name["saddle"]["unstable_dimension"] == 1 and by_name["saddle"]["index"] == -1
    # The amplitude per displacement is the first harmonic the orbit's record already holds.
    assert by_name["high"]["amplitudes"]["x"] == pytest.approx(by_name["high"]["first_harmonic_amplitude"], rel=1e-6)


def test_outside_the_bistable_range_the_one_orbit_is_named_by_its_stability():
    l = escapade.landscape(escapade.Duffing(Omega=0.7))
    assert [o["name"] for o in l["orbits"]] == ["stable1"] and l["complete"] is True
    with pytest.raises(ValueError, match="Omega = 0.7 has 1 stable period-1 orbit .stable1.: no other attractor to escape to"):
        escapade.attractors(escapade.Duffing(Omega=0.7))


def test_every_model_has_a_landscape():
    for model in (escapade.DuffingOU(), escapade.DuffingBandpass(), escapade.Helmholtz()):
        l = escapade.landscape(model)
        assert l["orbits"] and all(set(o["amplitudes"]) == {"x"} for o in l["orbits"])
        assert sum(o["index"] for o in l["orbits"]) == l["index_sum"]
