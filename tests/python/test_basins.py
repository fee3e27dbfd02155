"""Basins from Python and from the basins command: the same labels, and the capture decision
checked against scipy's integrator on a sample of grid points."""
import json
import pathlib
import subprocess

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import escapade

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def basin():
    return escapade.basins(escapade.Duffing(), nx=61, nv=61)


def test_labels_and_legend(basin):
    assert basin["labels"].shape == (61, 61) and basin["labels"].dtype == np.uint8
    assert basin["legend"] == ["low", "high", "diverged", "undetermined"]
    assert sum(basin["fractions"].values()) == pytest.approx(1.0)
    assert list(basin["fractions"]) == sorted(basin["legend"])  # one fraction per label, by name
    assert 0 < basin["fractions"]["high"] < basin["fractions"]["low"]  # the high basin is the smaller one


def test_command_writes_the_same_labels_as_npy(basin, tmp_path):
    r = subprocess.run([str(ROOT / "build" / "basins"), "--nx", "61", "--nv", "61", "--out-prefix", str(tmp_path / "b")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    np.testing.assert_array_equal(np.load(tmp_path / "b.npy"), basin["labels"])
    sidecar = json.loads((tmp_path / "b.json").read_text())
    assert sidecar["version"] == escapade.__version__
    assert sidecar["settings"]["nx"] == 61


def test_scipy_agrees_on_sampled_points(basin):
    """Follow 40 grid points with scipy (DOP853, rtol 1e-10) until they come within 1e-3 of an
    attractor's section point or run past |x| = 10: the label must be the same."""
    m = escapade.Duffing()
    T = m.period

    def rhs(t, y):
        return [y[1], m.F * np.cos(m.Omega * t) - m.eta * y[1] - m.alpha * y[0] - m.beta * y[0] ** 3]

    points = [a["section_point"] for a in basin["attractors"]]
    rng = np.random.default_rng(5)
    checked = 0
    for flat in rng.choice(basin["labels"].size, size=40, replace=False):
        i, j = divmod(int(flat), 61)
        y = np.array([basin["x"][j], basin["v"][i]])
        label = None
        for period in range(3000):
            if not np.all(np.isfinite(y)) or abs(y[0]) > 10:
                label = 2
                break
            near = [k for k, p in enumerate(points) if np.linalg.norm(y - p) < 1e-3]
            if near:
                label = near[0]
                break
            sol = solve_ivp(rhs, (period * T, (period + 1) * T), y, method="DOP853", rtol=1e-10, atol=1e-12)
            if sol.status != 0:
                label = 2
                break
            y = sol.y[:, -1]
        if label is None:
            continue
        checked += 1
        assert label == basin["labels"][i, j], (i, j)
    assert checked >= 35


def test_two_beams_slice_through_an_attractor_names_its_attractors():
    # Uncoupled, beam 1 held at low: the slice (x2, v2) through LH holds LL's and LH's basins only,
    # in the single beam's proportions on the same grid (the C++ test compares them point by point).
    pair = escapade.basins(escapade.DuffingArray2(kappa=0.0), nx=31, nv=31, x_axis="x2", v_axis="v2", through="LH",
                           max_periods=3000)
    one = escapade.basins(escapade.Duffing(), nx=31, nv=31, max_periods=3000)
    s = pair["settings"]
    assert (s["x_axis"], s["v_axis"], s["through"]) == ("x2", "v2", "LH")
    assert s["base_point"][0] == pytest.approx(escapade.landscape(escapade.DuffingArray2(kappa=0.0))["orbits"][0]
                                               ["section_point"][0], abs=1e-9)  # x1 = LL's = LH's beam 1
    f, g = pair["fractions"], one["fractions"]
    assert f["LH"] == pytest.approx(g["high"], abs=3 / 961) and f["LL"] == pytest.approx(g["low"], abs=3 / 961)
    assert f["HL"] == f["HH"] == 0.0


@pytest.mark.parametrize("args, message", [
    (["--axes", "x3", "v3"], "no coordinate 'x3' (duffing_array2 has x1, x2, v1, v2)"),
    (["--axes", "x1", "x1"], "two different coordinates"),
    (["--through", "XX"], "no orbit named 'XX'"),
    (["--at", "x1=abc"], "--at takes NAME=VALUE"),
    (["--at", "z=0.1"], "no coordinate 'z'"),
])
def test_a_slice_the_model_lacks_is_one_line_naming_what_exists(tmp_path, args, message):
    r = subprocess.run([str(ROOT / "build" / "basins"), "--system", "duffing_array2", "--nx", "5", "--nv", "5", *args,
                        "--out-prefix", str(tmp_path / "b")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], r.stderr
    assert list(tmp_path.iterdir()) == []
