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
