"""sysid as a user meets it: a sweep file in, a model out that the other commands read back."""
import json
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def nayfeh_sweep(path, beta=-0.48, F0=0.0104):
    lines = ["# samples of Nayfeh's curve, eta = F0", "omega,amplitude,branch"]
    for sign, branch in ((+1, "high"), (-1, "low")):
        for A in np.linspace(0.15, 0.95, 20):
            omega = 1 + 3 / 8 * beta * A**2 + sign * np.sqrt(F0**2 / (4 * A**2) - F0**2 / 4)
            lines.append(f"{float(omega)!r},{float(A)!r},{branch}")
    path.write_text("\n".join(lines) + "\n")


def test_analytic_fit_and_the_model_round_trip(tmp_path):
    nayfeh_sweep(tmp_path / "sweep.csv")
    r = subprocess.run([str(ROOT / "build" / "sysid"), str(tmp_path / "sweep.csv"), "--a-p", "1", "--analytic-only",
                        "--json", str(tmp_path / "fit.json")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    fit = json.loads((tmp_path / "fit.json").read_text())
    assert fit["analytic"]["values"]["beta"] == pytest.approx(-0.48, rel=1e-4)
    assert fit["analytic"]["values"]["F0"] == pytest.approx(0.0104, rel=1e-4)
    assert fit["model"]["eta"] == fit["model"]["F"]
    # escape_mc reads the fitted model and records it in its own output.
    r = subprocess.run([str(ROOT / "build" / "escape_mc"), "--model", str(tmp_path / "fit.json"), "--trials", "2",
                        "--periods", "2", "--dt", "1e-3", "--no-progress", f"--csv={tmp_path / 't.csv'}",
                        f"--json={tmp_path / 's.json'}"], capture_output=True, text=True, timeout=120)
    # The paper's analytic parameters put the high orbit past the barrier at Omega = 0.9: escape_mc
    # either runs with the fitted model or refuses it for want of bistability, never ignores it.
    if r.returncode == 0:
        model = json.loads((tmp_path / "s.json").read_text())["settings"]["model"]
        for key in ("eta", "beta", "F"):
            assert model[key] == fit["model"][key]
    else:
        assert r.returncode == 2 and "bistability" in r.stderr


def test_malformed_sweep_is_one_line_with_the_line_number(tmp_path):
    (tmp_path / "bad.csv").write_text("f_hz,amplitude,branch\n18,0.5,high\n17,oops,high\n16,0.1,low\n")
    r = subprocess.run([str(ROOT / "build" / "sysid"), str(tmp_path / "bad.csv"), "--json", str(tmp_path / "o.json")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert r.stderr.strip() == f"sysid: error: {tmp_path / 'bad.csv'}:3: column 'amplitude' holds 'oops', not a finite number"
    assert not (tmp_path / "o.json").exists()


def test_python_fit_matches_the_command(tmp_path):
    import escapade

    nayfeh_sweep(tmp_path / "sweep.csv", beta=-0.3, F0=0.012)
    data = escapade.read_sweep(str(tmp_path / "sweep.csv"), a_p=1.0)
    fit = escapade.fit_analytic(data["omega"], data["amplitude"], data["sign"])
    assert fit["values"]["beta"] == pytest.approx(-0.3, rel=1e-6)
    assert fit["values"]["F0"] == pytest.approx(0.012, rel=1e-6)
    r = subprocess.run([str(ROOT / "build" / "sysid"), str(tmp_path / "sweep.csv"), "--a-p", "1", "--analytic-only",
                        "--json", str(tmp_path / "fit.json")], capture_output=True, text=True, timeout=60)
    assert json.loads((tmp_path / "fit.json").read_text())["analytic"]["values"]["beta"] == fit["values"]["beta"]
    with pytest.raises(ValueError, match="same length"):
        escapade.fit_analytic(data["omega"][:3], data["amplitude"], data["sign"])


def test_simulated_sweep_through_the_command_gives_back_the_model(tmp_path):
    """The whole loop a laboratory would run: a simulated sweep in sysid's format, sysid on it."""
    import escapade

    sweep = escapade.simulate_sweep(escapade.Duffing(), frequencies=26, csv_path=str(tmp_path / "sweep.csv"))
    assert set(sweep["direction"]) == {"down", "up"}
    # Without the branch column the command assigns branches from the sweep direction.
    lines = (tmp_path / "sweep.csv").read_text().splitlines()
    rows = [l for l in lines if not l.startswith("#")]
    header = rows[0].split(",")
    keep = [header.index(c) for c in ("order", "direction", "f_hz", "amplitude")]
    (tmp_path / "lab.csv").write_text("\n".join(",".join(r.split(",")[k] for k in keep) for r in rows) + "\n")
    r = subprocess.run([str(ROOT / "build" / "sysid"), str(tmp_path / "lab.csv"), "--a-p", "1",
                        "--json", str(tmp_path / "fit.json")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    model = json.loads((tmp_path / "fit.json").read_text())["model"]
    assert model["beta"] == pytest.approx(-0.48, rel=0.02)
    assert model["F"] == pytest.approx(0.007, rel=0.02)
    assert model["eta"] == pytest.approx(0.009, rel=0.02)


def test_trial_protocol_escapes_after_the_noise_is_switched_on():
    import escapade

    run = escapade.trial_protocol(escapade.Duffing(), sigma=0.0045, trial=2)
    assert 70.0 < run["escape_time_s"] < 225.0
    t, envelope = np.array(run["envelope_t_s"]), np.array(run["envelope"])
    # Noise-free until 70 s: on the high attractor at 18 Hz by then.
    assert envelope[t < 70.0][-1] == pytest.approx(run["high_amplitude"], rel=1e-3)
    # After the escape the response stays near the low attractor: the noise adds to the envelope,
    # but it stays far below the midpoint between the two attractors.
    assert np.max(envelope[t > run["escape_time_s"] + 5]) < 0.5 * run["threshold"]
    assert run["f_hz"][0] == pytest.approx(20.0) and run["f_hz"][-1] == pytest.approx(18.0)
