"""The run-time polynomial model from the commands and Python, against the compiled model it
spells (the paper's Duffing: for one seed every trial's outcome and escape period, the same basins,
folds and barrier), and its refusals: one line, exit 2, nothing written. tests/data/duffing_polynomial.json is
the paper's equation (Sec. 2) written out."""
import csv
import json
import pathlib
import pickle
import subprocess

import jsonschema
import numpy as np
import pytest

import escapade
from conftest import ROOT, built

SPEC = ROOT / "tests" / "data" / "duffing_polynomial.json"


def rows(path):
    with open(path, newline="") as f:
        return [r for r in csv.reader(f) if r and not r[0].startswith("#")]


def test_escape_mc_from_a_model_file_gives_the_compiled_trials(escape_mc, tmp_path):
    common = ["--periods", "2000", "--sigma", "0.006", "--seed", "9", "--no-progress"]
    args = ["--trials", "200", *common]
    a = subprocess.run([escape_mc, *args, "--csv", str(tmp_path / "a.csv"), "--json", str(tmp_path / "a.json")],
                       capture_output=True, text=True, timeout=600)
    b = subprocess.run([escape_mc, *args, "--model", str(SPEC), "--csv", str(tmp_path / "b.csv"),
                        "--json", str(tmp_path / "b.json")], capture_output=True, text=True, timeout=600)
    assert a.returncode == 0, a.stderr
    assert b.returncode == 0, b.stderr
    ra, rb = rows(tmp_path / "a.csv"), rows(tmp_path / "b.csv")
    assert len(ra) == 201 and ra[0] == rb[0]
    # Every trial's outcome, period and destination the same; the section points a rounding apart
    # (the two orbit searches agree to 1e-13, not to the bit, and the trials start there).
    assert [r[:4] for r in ra] == [r[:4] for r in rb]
    assert np.allclose(np.array([r[4:] for r in ra[1:]], float), np.array([r[4:] for r in rb[1:]], float),
                       rtol=0, atol=1e-7)
    escaped = sum(r[1] == "escaped" for r in ra[1:])
    assert escaped > 50
    sb = json.loads((tmp_path / "b.json").read_text())
    schema = json.loads((ROOT / "docs" / "schemas" / "escape_mc_summary.schema.json").read_text())
    jsonschema.Draft202012Validator(schema).validate(sb)  # the summary's schema knows the run-time model
    assert sb["settings"]["model"]["kind"] == "polynomial"
    assert sb["settings"]["model"]["equations"]["v"] == "F*cos(theta) - eta*v - alpha*x - beta*x^3"
    # A single parameter option overrides the file's value, by the user's own parameter name.
    c = subprocess.run([escape_mc, *common, "--trials", "8", "--model", str(SPEC), "--eta", "0.01",
                        "--json", str(tmp_path / "c.json")], capture_output=True, text=True, timeout=600)
    assert c.returncode == 0, c.stderr
    assert json.loads((tmp_path / "c.json").read_text())["settings"]["model"]["parameters"]["eta"] == 0.01
    # The output's model reads back as the model.
    d = subprocess.run([escape_mc, *common, "--trials", "8", "--model", str(tmp_path / "c.json"),
                        "--json", str(tmp_path / "d.json")], capture_output=True, text=True, timeout=600)
    assert d.returncode == 0, d.stderr
    assert json.loads((tmp_path / "d.json").read_text())["settings"]["model"] == \
        json.loads((tmp_path / "c.json").read_text())["settings"]["model"]


BAD = [
    ({"equations": {"v": "-eta*v - gamma*x^5"}}, "'gamma' is neither a state (x, v) nor a parameter"),
    ({"equations": {"v": "-eta*v - alpha*x2"}}, "'x2' is neither a state (x, v)"),
    ({"parameters": {"eta": 0.009, "alpha": 1.0, "beta": -0.48, "F": "0.007", "Omega": 0.9}}, "the parameter F must be a finite number"),
    ({"noise": {"v": ["1", "0"]}}, "is a list of 1"),
    ({"parameters": {"eta": 0.009, "alpha": 1.0, "beta": -0.48, "F": 0.007, "Omega": 0.5}}, "no other attractor to escape to"),
]


@pytest.mark.parametrize("change, message", BAD)
def test_a_bad_model_file_is_one_line_exit_2_and_nothing_written(escape_mc, tmp_path, change, message):
    spec = json.loads(SPEC.read_text())
    spec.update(change)
    path = tmp_path / "model.json"
    path.write_text(json.dumps(spec))
    r = subprocess.run([escape_mc, "--model", str(path), "--trials", "4", "--periods", "10", "--no-progress",
                        "--csv", str(tmp_path / "t.csv"), "--json", str(tmp_path / "s.json")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2
    assert message in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "t.csv").exists() and not (tmp_path / "s.json").exists()


def test_python_polynomial_runs_like_the_compiled_model():
    m = escapade.polynomial(SPEC)
    assert m.kind == "polynomial" and m.state_names == ["x", "v"] and m.beta == -0.48
    same = escapade.polynomial(coordinates=["x"], parameters=json.loads(SPEC.read_text())["parameters"],
                               equations={"v": "F*cos(theta) - eta*v - alpha*x - beta*x^3"})
    assert same.drift(0.3, [0.1, -0.2]).tolist() == m.drift(0.3, [0.1, -0.2]).tolist()
    d = escapade.Duffing()
    assert m.drift(0.3, [0.1, -0.2]).tolist() == d.drift(0.3, [0.1, -0.2]).tolist()
    a = escapade.run_ensemble(d, 0.006, trials=64, periods=1500, seed=4, progress=False)
    b = escapade.run_ensemble(m, 0.006, trials=64, periods=1500, seed=4, progress=False)
    assert a["trials"]["periods"].tolist() == b["trials"]["periods"].tolist()
    assert a["trials"]["outcome"].tolist() == b["trials"]["outcome"].tolist()
    assert np.allclose(a["trials"]["x"], b["trials"]["x"], rtol=0, atol=1e-7)
    assert "polynomial sigma=0.006, Omega=0.9" in repr(b)  # the result reads a run-time model's record
    assert pickle.loads(pickle.dumps(m)) == m
    assert escapade.model_from_dict(m.to_dict()) == m
    changed = m.replace(eta=0.01)
    assert changed.eta == 0.01 and m.eta == 0.009
    with pytest.raises(ValueError, match="neither a state"):
        escapade.polynomial(coordinates=["x"], parameters={"Omega": 1.0}, equations={"v": "-k*x"})
    with pytest.raises(AttributeError):
        m.gamma


def test_the_run_time_duffing_has_the_compiled_basins_folds_and_barrier_in_any_coefficient():
    m, d = escapade.polynomial(SPEC), escapade.Duffing()
    grid = dict(nx=41, nv=41, x_min=-0.4, x_max=0.4, v_min=-0.4, v_max=0.4, progress=False)
    bm, bd = escapade.basins(m, **grid), escapade.basins(d, **grid)
    assert np.array_equal(bm["labels"], bd["labels"])
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots()
    escapade.plot.draw([bm], ax=ax)  # the run-time model's basins drawn with its own axis names
    assert "$x$" in ax.get_xlabel() and "0.9" in ax.get_title()
    plt.close(fig)
    fm = escapade.frequency_response(m, omega_min=0.8, omega_max=1.0)
    fd = escapade.frequency_response(d, omega_min=0.8, omega_max=1.0)
    folds = lambda r: sorted(f["Omega"] for f in r["folds"])  # noqa: E731
    assert len(folds(fd)) == 2
    assert np.allclose(folds(fm), folds(fd), rtol=0, atol=1e-7)
    # Continuation in a coefficient of the user's: the folds in F where the low orbit meets the saddle.
    cm, cd = escapade.continuation(m, "F", 0.001, 0.03), escapade.continuation(d, "F", 0.001, 0.03)
    assert len(cd["folds"]) == 2
    assert np.allclose(sorted(f["F"] for f in cm["folds"]), sorted(f["F"] for f in cd["folds"]), rtol=1e-10, atol=0)
    qm = escapade.quasipotential(m, prefactor=False, progress=False)
    qd = escapade.quasipotential(d, prefactor=False, progress=False)
    assert qm["barrier"] == pytest.approx(qd["barrier"], rel=1e-9)
