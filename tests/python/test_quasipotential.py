"""The quasipotential through Python and the command line: the two agree, the paths hold what they
say, the Monte Carlo barrier fit matches an independent weighted fit, and bad input is refused."""
import csv
import json
import subprocess

import numpy as np
import pytest

import escapade


@pytest.fixture(scope="module")
def high_to_low(paper_model):
    return escapade.quasipotential(paper_model, "high_to_low", method="shooting")


def test_binding_and_command_line_give_the_same_barrier_and_path(quasipotential_cli, high_to_low, tmp_path):
    out = tmp_path / "qp"
    r = subprocess.run([quasipotential_cli, "--direction", "high_to_low", "--method", "shooting", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    summary = json.loads((tmp_path / "qp.json").read_text())
    assert summary["high_to_low"]["shooting"]["barrier"] == pytest.approx(high_to_low["barrier"], rel=1e-12)
    assert summary["settings"]["shooting"]["launch_level"] == 1e-8
    assert "version" in summary and summary["model"]["Omega"] == 0.9
    with open(tmp_path / "qp_path_high_to_low_shooting.csv") as f:
        header = f.readline()
        assert header.startswith("# quasipotential path; settings: ")
        rows = list(csv.DictReader(f))
    path = high_to_low["paths"]["shooting"]
    assert len(rows) == len(path["t"])
    assert float(rows[-1]["action"]) == pytest.approx(path["action"][-1], rel=1e-15)


def test_path_action_is_the_integral_of_half_u_squared(high_to_low):
    # The path's own bookkeeping against the trapezoid rule on its control: S = 1/2 int u^2 dt.
    p = high_to_low["paths"]["shooting"]
    integral = p["action"][0] + np.sum(0.5 * np.diff(p["t"]) * 0.5 * (p["u"][1:] ** 2 + p["u"][:-1] ** 2))
    assert integral == pytest.approx(p["action"][-1], rel=1e-4)
    assert p["action"][-1] == pytest.approx(high_to_low["barrier"], rel=1e-12)
    assert np.all(np.diff(p["action"]) >= 0)


def test_paper_value_high_to_low(high_to_low):
    assert high_to_low["barrier"] == pytest.approx(4.21e-5, rel=0.01)


def test_barrier_fit_against_numpy_weighted_polyfit():
    rng = np.random.default_rng(7)
    sigma = np.array([0.0030, 0.0035, 0.0040, 0.0045, 0.0049])
    events = np.array([40, 80, 150, 200, 200])
    rate = np.exp(-1.0 - 4.2e-5 / sigma**2) * np.exp(rng.normal(0, 1 / np.sqrt(events)))
    fit = escapade.barrier_fit(sigma, rate, events=events)
    slope, intercept = np.polyfit(1 / sigma**2, np.log(rate), 1, w=np.sqrt(events))
    assert fit["barrier"] == pytest.approx(-slope, rel=1e-10)
    assert fit["log_prefactor"] == pytest.approx(intercept, rel=1e-10)
    assert fit["lower"] < fit["barrier"] < fit["upper"]
    assert fit["sigma_window"].tolist() == [0.003, 0.0049]


@pytest.mark.parametrize("call, message", [
    (lambda m: escapade.quasipotential(m, "sideways"), "direction"),
    (lambda m: escapade.quasipotential(m, method="guess"), "method"),
    (lambda m: escapade.quasipotential(escapade.Duffing(Omega=0.7)), "no bistability"),
    (lambda m: escapade.barrier_fit([0.004], [1e-3], events=[10]), "two distinct sigma"),
    (lambda m: escapade.barrier_fit([0.004, 0.005], [1e-3, 2e-3]), "events"),
])
def test_bad_input_raises_value_error_with_the_message(paper_model, call, message):
    with pytest.raises(ValueError, match=message):
        call(paper_model)


def test_command_line_refuses_bad_input_in_one_line(quasipotential_cli, tmp_path):
    r = subprocess.run([quasipotential_cli, "--Omega", "0.7", "--out", str(tmp_path / "x")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "no bistability" in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_command_line_fits_the_escape_mc_rates_beside_the_barrier(quasipotential_cli, escape_mc, tmp_path):
    summaries, sigma, rate, events = [], [], [], []
    for s in ("0.006", "0.008"):
        j = tmp_path / f"mc_{s}.json"
        r = subprocess.run([escape_mc, "--sigma", s, "--trials", "32", "--periods", "400", "--dt", "1e-3",
                            "--no-progress", f"--csv={tmp_path / 'trials.csv'}", f"--json={j}"],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        summary = json.loads(j.read_text())
        rate.append(summary["statistics"]["escape_rate"]["rate_per_period"])
        events.append(summary["statistics"]["escape_rate"]["events"])
        sigma.append(float(s))
        summaries.append(str(j))
    r = subprocess.run([quasipotential_cli, "--direction", "high_to_low", "--method", "shooting",
                        "--out", str(tmp_path / "qp"), "--mc-summary", *summaries],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    fit = json.loads((tmp_path / "qp.json").read_text())["monte_carlo_fit"]
    expected = escapade.barrier_fit(sigma, rate, events=events)
    assert fit["barrier"] == pytest.approx(expected["barrier"], rel=1e-12)
    assert fit["sigma_window"] == [0.006, 0.008]
    assert "Monte Carlo fit over sigma in [0.006, 0.008]" in r.stdout
