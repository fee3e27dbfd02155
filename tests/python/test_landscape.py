"""The landscape from Python: every period-1 orbit at one frequency with its name, unstable
dimension, index and amplitude per displacement, and the completeness check; the paper's beam
keeps its names (high, low, saddle) and the orbits the escape problem uses."""
import pytest

import escapade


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
    with pytest.raises(ValueError, match="1 stable period-1 orbit .stable1.: no bistability"):
        escapade.attractors(escapade.Duffing(Omega=0.7))


def test_every_model_has_a_landscape():
    for model in (escapade.DuffingOU(), escapade.DuffingBandpass(), escapade.Helmholtz()):
        l = escapade.landscape(model)
        assert l["orbits"] and all(set(o["amplitudes"]) == {"x"} for o in l["orbits"])
        assert sum(o["index"] for o in l["orbits"]) == l["index_sum"]
