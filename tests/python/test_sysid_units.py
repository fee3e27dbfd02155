"""sysid states its amplitude scale and maps the model back to physical units; the numerical step
does not stop in the local minimum a unit scale led it into; a laboratory's own column names and
units read; a parameter the data cannot fix is reported, with a non-zero exit unless asked."""
import json
import subprocess

import numpy as np
import pytest

import escapade

from conftest import built

TRUE = escapade.Duffing()  # the paper's model: beta = -0.48, F = 0.007, eta = 0.009


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    path = d / "sweep.csv"
    escapade.simulate_sweep(TRUE, frequencies=31, csv_path=str(path))
    return path


def sysid(*args, cwd=None):
    return subprocess.run([built("sysid"), *map(str, args)], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, timeout=900)


def test_the_physical_model_is_the_true_one_and_the_scale_is_stated(sweep, tmp_path):
    r = sysid(sweep, "--json", tmp_path / "fit.json")
    assert r.returncode == 0, r.stderr
    fit = json.loads((tmp_path / "fit.json").read_text())
    a_p = fit["amplitude_scale"]["a_p"]
    # a_p is the largest amplitude of the data (the paper's choice), and the stated mapping holds:
    # x_model = x / a_p in the model's equation gives beta / a_p^2 and F a_p for x.
    assert a_p == pytest.approx(np.loadtxt(sweep, delimiter=",", comments="#", skiprows=3, usecols=4).max(), rel=1e-12)
    m, phys = fit["model"], fit["physical"]["model"]
    assert phys["beta"] == pytest.approx(m["beta"] / a_p ** 2, rel=1e-12)
    assert phys["F"] == pytest.approx(m["F"] * a_p, rel=1e-12)
    # The data lie on the true model's curve: the physical model is the true one.
    assert phys["beta"] == pytest.approx(TRUE.beta, rel=1e-4)
    assert phys["F"] == pytest.approx(TRUE.F, rel=1e-4)
    assert phys["eta"] == pytest.approx(TRUE.eta, rel=1e-4)
    # ... and the residual at precision is said, since its standard errors then mean nothing.
    assert fit["numerical"]["residual_at_precision"] is True
    assert "a_p" in r.stdout and "physical" in r.stdout


def test_a_unit_scale_does_not_stop_the_numerical_step_in_a_local_minimum(sweep, tmp_path):
    r = sysid(sweep, "--a-p", "1", "--json", tmp_path / "fit.json")
    assert r.returncode == 0, r.stderr
    fit = json.loads((tmp_path / "fit.json").read_text())
    assert fit["amplitude_scale"]["a_p"] == 1.0
    # With a_p = 1 the model is the physical one.
    assert fit["numerical"]["rms"] < 1e-6
    assert fit["model"]["beta"] == pytest.approx(TRUE.beta, rel=1e-4)
    assert fit["model"]["F"] == pytest.approx(TRUE.F, rel=1e-4)


def test_a_laboratory_file_reads_with_its_own_columns_and_units(sweep, tmp_path):
    rows = [line for line in sweep.read_text().splitlines() if not line.startswith("#")]
    header = rows[0].split(",")
    assert header == ["order", "direction", "f_hz", "omega", "amplitude", "branch"]
    # The same data as a laboratory writes it: frequency in rad/s, amplitude in volts (x 2.5).
    f_n = 20.0
    lab = ["time_index,sweep,frequency_rad_s,amplitude_v,state"]
    for line in rows[1:]:
        order, direction, f_hz, omega, amplitude, branch = line.split(",")
        lab.append(f"{order},{direction},{2 * np.pi * float(f_hz):.17g},{2.5 * float(amplitude):.17g},{branch}")
    (tmp_path / "lab.csv").write_text("\n".join(lab) + "\n")
    plain = sysid(sweep, "--analytic-only", "--json", tmp_path / "plain.json")
    r = sysid(tmp_path / "lab.csv", "--analytic-only", "--frequency-column", "frequency_rad_s", "--frequency-unit",
              "rad/s", "--amplitude-column", "amplitude_v", "--amplitude-unit", "V", "--branch-column", "state",
              "--json", tmp_path / "lab.json")
    assert plain.returncode == 0 and r.returncode == 0, (plain.stderr, r.stderr)
    a, b = (json.loads((tmp_path / n).read_text()) for n in ("plain.json", "lab.json"))
    # The amplitude scale is the largest amplitude, so the nondimensional fit is the same.
    assert b["amplitude_scale"]["a_p"] == pytest.approx(2.5 * a["amplitude_scale"]["a_p"], rel=1e-12)
    assert b["amplitude_scale"]["unit"] == "V"
    for name, value in a["analytic"]["values"].items():
        assert b["analytic"]["values"][name] == pytest.approx(value, rel=1e-9), name
    # Without the unit, a column name that says none is refused with one line.
    r = sysid(tmp_path / "lab.csv", "--frequency-column", "frequency_rad", "--amplitude-column", "amplitude_v",
              "--branch-column", "state", "--json", tmp_path / "x.json")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_an_unidentifiable_fit_says_so_and_exits_nonzero(tmp_path):
    """Every amplitude equal: the curvature cannot fix the parameters."""
    flat = tmp_path / "flat.csv"
    flat.write_text("f_hz,amplitude,branch\n" + "".join(f"{f},0.5,high\n" for f in (17.0, 17.5, 18.0, 18.5, 19.0)))
    r = sysid(flat, "--analytic-only", "--json", tmp_path / "fit.json")
    assert r.returncode != 0, r.stderr
    assert "not identified" in r.stderr and "--allow-unidentified" in r.stderr
    assert not (tmp_path / "fit.json").exists()
    again = sysid(flat, "--analytic-only", "--allow-unidentified", "--json", tmp_path / "fit.json")
    assert again.returncode == 0, again.stderr
    fit = json.loads((tmp_path / "fit.json").read_text())
    assert fit["identified"] is False
    assert fit["analytic"]["not_identified"]
    assert any(e is None for e in fit["analytic"]["std_errors"].values())
