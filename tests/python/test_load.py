"""escapade.load: every command's output read back is the result the Python API returns for the
same settings (the API's own run as the independent value), the model rebuilt from a record
reruns it identically, and escapade.plot draws what the record holds."""
import json
import pickle
import subprocess
import sys

import numpy as np
import pytest

import escapade
from conftest import ROOT, built
from test_api import _same


@pytest.fixture(scope="module")
def mc_files(tmp_path_factory):
    """Two escape_mc runs (sigma 0.006 and 0.008) under names that do not pair them by themselves."""
    out = tmp_path_factory.mktemp("mc")
    files = []
    for i, sigma in enumerate((0.006, 0.008)):
        r = subprocess.run([built("escape_mc"), f"--sigma={sigma}", "--trials=40", "--periods=300", "--seed=3",
                            "--no-progress", "--csv", str(out / f"rows_{i}.csv"), "--json", str(out / f"run_{i}.json")],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        files.append((out / f"run_{i}.json", out / f"rows_{i}.csv", sigma))
    return files


def test_escape_mc_json_and_csv_load_as_run_ensemble_returns(mc_files, paper_model, tmp_path):
    summary, rows, sigma = mc_files[0]
    loaded = escapade.load(summary)
    assert type(loaded) is escapade.EnsembleResult
    # The record's own model reruns the ensemble: every key and value as the file has them.
    again = escapade.run_ensemble(escapade.Duffing(**loaded.settings.model), sigma, trials=40, periods=300, seed=3,
                                  progress=False)
    assert set(again) == set(loaded)
    _same({k: v for k, v in loaded.items() if k != "wall_seconds"},
          {k: v for k, v in again.items() if k != "wall_seconds"})
    assert loaded.trials.periods.dtype == np.int64 and loaded.trials.outcome.dtype.kind == "U"
    # The CSV alone finds its summary by the settings it repeats.
    from_csv = escapade.load(rows)
    _same({k: v for k, v in from_csv.items()}, {k: v for k, v in loaded.items()})
    # Without its summary the CSV still gives the statistics, recomputed from its rows.
    alone = tmp_path / "alone.csv"
    alone.write_text(rows.read_text())
    lone = escapade.load(alone)
    assert lone.problem is None
    _same(dict(lone.statistics), dict(loaded.statistics))
    assert escapade.model_from_dict(loaded) == paper_model.replace()
    back = pickle.loads(pickle.dumps(loaded))
    assert type(back) is escapade.EnsembleResult and back.statistics.escape_rate == loaded.statistics.escape_rate


def test_basins_npy_and_json_load_as_basins_returns(tmp_path, paper_model):
    r = subprocess.run([built("basins"), "--nx=41", "--nv=31", "--max-periods=1500", "--out-prefix",
                        str(tmp_path / "b")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    loaded = escapade.load(tmp_path / "b.npy")
    assert type(loaded) is escapade.BasinsResult
    api = escapade.basins(escapade.model_from_dict(loaded), nx=41, nv=31, max_periods=1500, progress=False)
    np.testing.assert_array_equal(loaded.labels, api.labels)
    np.testing.assert_allclose(loaded.x, api.x, rtol=0, atol=1e-15)
    np.testing.assert_allclose(loaded.v, api.v, rtol=0, atol=1e-15)
    assert loaded.fractions == api.fractions
    assert loaded.to_xarray().sel(x=loaded.x[5], v=loaded.v[7]).item() == api.labels[7, 5]


def test_frequency_response_loads_with_numpy_columns_and_attributes_in_lists(tmp_path, paper_model):
    r = subprocess.run([built("frequency_response"), "--csv", str(tmp_path / "c.csv"), "--json",
                        str(tmp_path / "r.json")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    fr = escapade.load(tmp_path / "c.csv")
    api = escapade.frequency_response(paper_model)
    assert [f.name for f in fr.folds] == [f["name"] for f in api["folds"]]
    for a, b in zip(fr.folds, api["folds"]):
        assert a.Omega == b["Omega"]
    stable = fr.curve.stability == "stable"  # an array comparison, elementwise
    assert stable.shape == fr.curve.Omega.shape
    np.testing.assert_array_equal(stable, api["curve"]["stability"] == "stable")
    np.testing.assert_array_equal(fr.curve.amplitude, api["curve"]["amplitude"])
    assert list(fr.to_pandas().columns) == list(api["curve"])


def test_quasipotential_json_loads_both_directions_with_their_paths(quasipotential_cli, tmp_path, paper_model):
    r = subprocess.run([quasipotential_cli, "--method", "direct", "--out", str(tmp_path / "q")], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    run = escapade.load(tmp_path / "q.json")
    assert type(run) is escapade.QuasipotentialRun
    api = escapade.quasipotential(paper_model, "high_to_low", method="direct", progress=False)
    loaded = run.high_to_low
    assert type(loaded) is escapade.QuasipotentialResult and set(loaded) == set(api)
    assert loaded.barrier == api.barrier
    np.testing.assert_array_equal(loaded.paths.direct.action, api.paths.direct.action)
    assert run.low_to_high.barrier == pytest.approx(2.82e-3, rel=0.01)  # the paper's value
    path = escapade.load(tmp_path / "q_path_low_to_high_direct.csv")
    assert path.direction == "low_to_high" and path.path.action[-1] == pytest.approx(run.low_to_high.barrier, rel=1e-2)


def test_sysid_json_loads_and_its_model_builds(tmp_path):
    from test_sysid_cli import nayfeh_sweep

    nayfeh_sweep(tmp_path / "sweep.csv")
    r = subprocess.run([built("sysid"), str(tmp_path / "sweep.csv"), "--a-p", "1", "--analytic-only", "--json",
                        str(tmp_path / "fit.json")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    fit = escapade.load(tmp_path / "fit.json")
    assert type(fit) is escapade.SysidResult
    assert fit.analytic["values"]["beta"] == pytest.approx(-0.48, rel=1e-4)  # the sweep's own beta
    model = escapade.Duffing(**fit.model)
    assert model.beta == fit.analytic["values"]["beta"]


def test_a_file_no_command_writes_is_refused(tmp_path):
    (tmp_path / "other.json").write_text(json.dumps({"hello": 1}))
    with pytest.raises(ValueError, match="not an output of escape_mc"):
        escapade.load(tmp_path / "other.json")
    (tmp_path / "other.csv").write_text("a,b\n1,2\n")
    with pytest.raises(ValueError, match="names no settings"):
        escapade.load(tmp_path / "other.csv")


def test_plot_draws_each_runs_kaplan_meier_with_its_band(mc_files, tmp_path):
    """The picture holds the record's numbers: each run's step curve is its Kaplan-Meier survival,
    its band +-1.96 Greenwood errors; the legend names the sigma that differs."""
    import matplotlib
    matplotlib.use("Agg")
    import escapade.plot

    runs = [escapade.load(s) for s, _, _ in mc_files]
    fig = escapade.plot.draw(runs)
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["sigma = 0.006", "sigma = 0.008"]
    for line, run in zip(ax.get_lines(), runs):
        km = run.statistics.survival_kaplan_meier
        np.testing.assert_array_equal(line.get_ydata(), km.survival)
    band = ax.collections[0].get_paths()[0].vertices
    km = runs[0].statistics.survival_kaplan_meier
    top = np.clip(km.survival + 1.959964 * np.nan_to_num(km.std_error), 0, 1)
    assert np.isclose(band[:, 1].max(), top.max(), atol=1e-5)
    # and the command writes the picture
    r = subprocess.run([sys.executable, "-m", "escapade", "plot", *[str(s) for s, _, _ in mc_files], "--out",
                        str(tmp_path / "survival.png")], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    png = (tmp_path / "survival.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    # its metadata names the runs' seed and scheme
    from PIL import Image
    described = json.loads(Image.open(tmp_path / "survival.png").text["Description"])
    assert [r["sigma"] for r in described["results"]] == [s for _, _, s in mc_files]
    assert all(r["seed"] == 3 and r["scheme"] == "ou-strang" for r in described["results"])


@pytest.fixture(scope="module")
def rate_files(tmp_path_factory):
    """escape_rate at three noise levels, small: 6 runs of 40 replicas each."""
    out = tmp_path_factory.mktemp("rate")
    files = []
    for sigma in (0.0045, 0.004, 0.0035):
        path = out / f"rate_{sigma}.json"
        r = subprocess.run([built("escape_rate"), f"--sigma={sigma}", "--replicas=40", "--kill=2", "--runs=6",
                            "--seed=3", "--no-progress", f"--json={path}"], capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        files.append((path, sigma))
    return files


def test_escape_rate_json_loads_as_rare_event_rate_returns(rate_files, paper_model, tmp_path):
    path, sigma = rate_files[0]
    loaded = escapade.load(path)
    direct = escapade.rare_event_rate(paper_model, sigma, replicas=40, kill=2, runs=6, seed=3, progress=False)
    assert type(loaded) is type(direct) is escapade.RareEventResult
    assert set(loaded) == set(direct)
    for key in ("rate", "probability", "excursion_rate", "runs", "iterations", "steps", "start_set", "problem"):
        _same(loaded[key], direct[key], key)
    assert loaded.rate.value == direct.rate["value"] and loaded.settings.sigma == sigma
    # A checkpoint is not an output: load says what reads it.
    (tmp_path / "c.checkpoint").write_text(json.dumps({"checkpoint": "escape_rate", "version": "x", "settings": {},
                                                       "finished": []}))
    with pytest.raises(ValueError, match="--resume"):
        escapade.load(tmp_path / "c.checkpoint")


def test_plot_draws_the_splitting_runs_and_the_arrhenius_line(rate_files, tmp_path):
    """One escape_rate run: its runs' rates and the mean's interval; several: ln(rate) against
    1/sigma^2 with the least-squares slope -U, the barrier the legend states."""
    import matplotlib
    matplotlib.use("Agg")
    import escapade.plot

    one = escapade.load(rate_files[0][0])
    ax = escapade.plot.draw(one).axes[0]
    np.testing.assert_array_equal(ax.get_lines()[0].get_ydata(), [r["rate_per_period"] for r in one.runs])
    band = ax.patches[0]  # axhspan: a Rectangle (a Polygon before matplotlib 3.9)
    ys = [band.get_y(), band.get_y() + band.get_height()] if hasattr(band, "get_height") else band.get_xy()[:, 1]
    assert np.isclose(min(ys), one.rate.lower) and np.isclose(max(ys), one.rate.upper)
    runs = [escapade.load(p) for p, _ in rate_files]
    ax = escapade.plot.draw(runs).axes[0]
    inv = np.array([1 / s ** 2 for _, s in rate_files])
    y = np.log([r.rate.value for r in runs])
    fit = ax.get_lines()[-1]  # after the errorbar's markers
    # the line is the least-squares fit through the points: its slope from its own ends
    (x0, x1), (y0, y1) = fit.get_xdata()[[0, -1]], fit.get_ydata()[[0, -1]]
    slope = (y1 - y0) / (x1 - x0)
    residual = y - (y0 + slope * (inv - x0))
    assert abs(residual.sum()) < 1e-9 and abs((residual * inv).sum()) < 1e-9 * inv.max()  # the normal equations
    assert f"fit: U = {-slope:.4g}" in [t.get_text() for t in ax.get_legend().get_texts()]
    assert -slope > 0  # escapes get rarer as the noise falls
    r = subprocess.run([sys.executable, "-m", "escapade", "plot", *[str(p) for p, _ in rate_files], "--out",
                        str(tmp_path / "arrhenius.png")], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "arrhenius.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
