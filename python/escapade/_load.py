"""escapade.load: any output of the five commands back as the result type the Python API returns.

A JSON record becomes Python values by the rules of the bindings' converter (bindings/convert.hpp):
a list of numbers (null: NaN) is a numpy vector, int64 when every entry is an integer; rows of
numbers of one length a float64 matrix; anything else stays a list or dict. A CSV's columns become
numpy columns as the bindings hand tables over: strings as str, 'trial' and 'periods' as int64
(the only integer columns the commands write), the rest float64. A JSON and its CSV are paired by
the settings the CSV's first comment line repeats, so the files may have any names.
"""
from __future__ import annotations

import json
import math
import os
import pathlib
import stat

import numpy as np

from ._results import (BasinsResult, EnsembleResult, FrequencyResponseResult, PathResult, QuasipotentialCurveResult,
                       QuasipotentialResult, QuasipotentialRun, Result, SysidResult)

_INTEGER_COLUMNS = ("trial", "periods")
# The first comment line of each command's CSV: "<tag>; settings: <JSON>".
_CSV_TAGS = {"escape_mc trials": "escape_mc", "frequency_response": "frequency_response",
             "quasipotential path": "quasipotential_path", "quasipotential curve": "quasipotential_curve"}


def _is_number(e) -> bool:
    return e is None or (isinstance(e, (int, float)) and not isinstance(e, bool))


def _numeric_list(j) -> bool:
    return isinstance(j, list) and len(j) > 0 and all(_is_number(e) for e in j) and any(e is not None for e in j)


def from_json(j):
    """A parsed JSON value as the bindings give it to Python (numpy for numeric arrays, NaN for null
    inside one)."""
    if isinstance(j, dict):
        return {k: from_json(v) for k, v in j.items()}
    if not isinstance(j, list):
        return j
    if _numeric_list(j):
        if all(isinstance(e, int) for e in j):
            return np.array(j, dtype=np.int64)
        return np.array([math.nan if e is None else e for e in j], dtype=np.float64)
    if j and all(_numeric_list(row) and len(row) == len(j[0]) for row in j):
        return np.array([[math.nan if e is None else e for e in row] for row in j], dtype=np.float64)
    return [from_json(e) for e in j]


def _csv_header(path) -> tuple[str | None, dict | None]:
    """The command and settings a CSV's first comment line names (None, None for another file)."""
    _regular(path)
    with open(path, encoding="utf-8") as f:
        first = f.readline(1 << 20).rstrip("\n")
    if not first.startswith("# ") or "; settings: " not in first:
        return None, None
    tag, settings = first[2:].split("; settings: ", 1)
    try:
        return _CSV_TAGS.get(tag), json.loads(settings)
    except (json.JSONDecodeError, RecursionError):
        return None, None


def read_table(path) -> dict:
    """A command's CSV as a dict of numpy columns ('#' comment lines skipped)."""
    lines = [line for line in _read_text(pathlib.Path(path)).split("\n") if not line.startswith("#") and line.strip()]
    if not lines:
        raise ValueError(f"{path}: a CSV without a header line")
    header = lines[0].split(",")
    cells = list(zip(*[line.split(",") for line in lines[1:]])) if len(lines) > 1 else [()] * len(header)
    columns = {}
    for name, column in zip(header, cells):
        try:
            values = np.array(column, dtype=np.float64)
        except ValueError:
            columns[name] = np.array(column, dtype=str)
            continue
        columns[name] = values.astype(np.int64) if name in _INTEGER_COLUMNS else values
    return columns


def _partner(path: pathlib.Path, suffix: str, match) -> pathlib.Path | None:
    """The file beside `path` with `suffix` for which match(file) holds, the likeliest names first."""
    stem = path.stem
    guesses = [path.with_suffix(suffix), path.with_name(stem.replace("summary", "trials") + suffix),
               path.with_name(stem.replace("trials", "summary") + suffix)]
    others = sorted(p for p in path.parent.glob("*" + suffix) if p not in guesses)
    for candidate in guesses + others:
        try:
            if candidate.is_file() and match(candidate):
                return candidate
        except (OSError, ValueError, RecursionError, KeyError, TypeError, AttributeError):
            continue  # a file beside it that is not its partner, whatever it holds
    return None


# The largest file load reads: a bounded run's outputs are far smaller.
_MAX_BYTES = 1 << 30


def _regular(path) -> os.stat_result:
    """The file's status; ValueError for a device, FIFO or directory (which could block or never end)."""
    st = os.stat(path)
    if not stat.S_ISREG(st.st_mode):
        raise ValueError(f"{path}: not a regular file")
    return st


def _read_text(path: pathlib.Path, limit: int = _MAX_BYTES) -> str:
    """A regular file's text, at most `limit` bytes; ValueError for any other file or a larger one."""
    st = _regular(path)
    if st.st_size > limit:
        raise ValueError(f"{path}: {st.st_size} bytes, more than the {limit} an output of escapade holds")
    with open(path, encoding="utf-8") as f:
        return f.read(limit + 1)


def _read_json(path: pathlib.Path, limit: int = _MAX_BYTES):
    """A JSON file's value (ValueError when it is not JSON or nested too deep)."""
    try:
        return json.loads(_read_text(path, limit))
    except RecursionError:
        raise ValueError(f"{path}: JSON nested too deep for an output of escapade") from None


def _json_settings(candidate):
    record = _read_json(candidate, 64 << 20)
    return record.get("settings") if isinstance(record, dict) else None


def _kind_of(record: dict) -> str:
    if "checkpoint" in record and "finished" in record:
        command = record["checkpoint"]
        raise ValueError(f"a checkpoint of {command}, not its output: `{command} ... --resume FILE` continues the run "
                         "and writes the output")
    if isinstance(record.get("settings"), dict) and record["settings"].get("method") == "splitting" and "rate" in record:
        return "escape_rate"
    if "statistics" in record and "problem" in record:
        return "escape_mc"
    if "legend" in record and "fractions" in record:
        return "basins"
    if "folds" in record and "settings" in record:
        return "frequency_response"
    if "high_to_low" in record or "low_to_high" in record:
        return "quasipotential"
    if "analytic" in record and "input" in record:
        return "sysid"
    raise ValueError("not an output of escape_mc, escape_rate, basins, frequency_response, quasipotential or sysid")


def _quasipotential(record: dict, path: pathlib.Path) -> QuasipotentialRun:
    out = {k: v for k, v in record.items() if k not in ("high_to_low", "low_to_high", "curve")}
    for direction in ("high_to_low", "low_to_high"):
        if direction not in record:
            continue
        one = dict(record[direction])
        paths = {}
        for method, name in (one.get("path_csv") or {}).items():
            file = pathlib.Path(name)
            for candidate in (file, path.parent / file.name):  # as written, or moved with the JSON
                if candidate.is_file():
                    paths[method] = read_table(candidate)
                    break
        one.pop("path_csv", None)  # the files it names are read into paths
        one["settings"] = record["settings"]
        one["paths"] = paths
        out[direction] = QuasipotentialResult(one)
    if "curve" in record:
        out["curve"] = QuasipotentialCurveResult(record["curve"])
    return QuasipotentialRun(out)


def _from_record(record: dict, path: pathlib.Path):
    if record.get("source") == "experiment":  # the experiment command's outputs (escapade.experiment)
        from .experiment._load import from_record
        return from_record(from_json(record))
    kind = _kind_of(record)
    record = from_json(record)
    if kind == "escape_mc":
        settings = _read_json(path)["settings"]
        csv = _partner(path, ".csv", lambda c: _csv_header(c) == ("escape_mc", settings))
        if csv is not None:
            record["trials"] = read_table(csv)
        return EnsembleResult(record)
    if kind == "frequency_response":
        settings = _read_json(path)["settings"]
        csv = _partner(path, ".csv", lambda c: _csv_header(c) == ("frequency_response", settings))
        if csv is not None:
            record["curve"] = read_table(csv)
        return FrequencyResponseResult(record)
    if kind == "basins":
        name = record["labels"].get("file") if isinstance(record["labels"], dict) else None
        npy = path.parent / name if name else path.with_suffix(".npy")
        if not npy.is_file():
            npy = path.with_suffix(".npy")
        if not npy.is_file():
            raise ValueError(f"the basins labels {npy.name} are not beside their sidecar")
        record["labels"] = np.load(npy)
        axes = record["axes"]
        for key in ("x", "v"):  # x[j] = ((n-1-j) min + j max) / (n-1), as the command states
            a, n = axes[key], int(axes[key]["n"])
            j = np.arange(n)
            record[key] = ((n - 1 - j) * a["min"] + j * a["max"]) / (n - 1)
        return BasinsResult(record)
    if kind == "quasipotential":
        return _quasipotential(record, path)
    if kind == "escape_rate":
        from ._rare import RareEventResult
        return RareEventResult(record)
    return SysidResult(record)


def load(path):
    """Reads an output of the commands back as the Python API's result type.

    escape_mc: its JSON summary (with the per-trial CSV found beside it, under 'trials') or its
    CSV (with its summary when one is beside it; alone, its statistics recomputed from the rows
    and problem, interrupted and wall_seconds None) -> EnsembleResult, as run_ensemble returns.
    basins: PREFIX.json or PREFIX.npy -> BasinsResult (labels, x, v), as basins returns.
    frequency_response: its JSON or CSV -> FrequencyResponseResult (the CSV under 'curve').
    quasipotential: PREFIX.json -> QuasipotentialRun, each direction a QuasipotentialResult (as
    quasipotential returns, the paths read from their CSVs) and 'curve' a QuasipotentialCurveResult;
    PREFIX_path_<direction>_<method>.csv -> PathResult; PREFIX_curve.csv -> QuasipotentialCurveResult.
    escape_rate: its JSON summary -> RareEventResult, as rare_event_rate returns.
    sysid: its JSON -> SysidResult. The experiment command: experiment.json -> ExperimentResult
    (each group an ExperimentGroupResult, escape_mc's summary keys), calibration.json ->
    CalibrationResult, a calibration grid -> CalibrationGrid. The model of any of them: escapade.model_from_dict(result), or
    Duffing(**result.settings.model) for a Duffing run (sysid, basins, quasipotential: result.model).
    Raises ValueError for a file no command writes, a damaged or hostile one (not a regular file,
    over 1 GiB, not UTF-8, JSON nested too deep, keys missing) and a checkpoint, which --resume
    reads; OSError (FileNotFoundError, PermissionError) when the file cannot be opened.
    """
    path = pathlib.Path(os.fspath(path))
    try:
        return _load(path)
    except (OSError, ValueError):
        raise
    except (KeyError, TypeError, IndexError, AttributeError, RecursionError) as e:
        # A file with the outline of an output but not its content: what is wrong, not a traceback.
        raise ValueError(f"{path}: not a readable output of escapade's commands ({type(e).__name__}: "
                         f"{str(e)[:200]})") from None


def _load(path: pathlib.Path):
    suffix = path.suffix.lower()
    if suffix == ".npy":
        sidecar = path.with_suffix(".json")
        if not sidecar.is_file():
            raise ValueError(f"{path}: the basins labels need their sidecar {sidecar.name} beside them")
        return _from_record(_read_json(sidecar), sidecar)
    if suffix in (".json", ".checkpoint"):  # a checkpoint is JSON too: refused with what reads it
        record = _read_json(path)
        if not isinstance(record, dict):
            raise ValueError(f"{path}: not an output of escapade's commands")
        try:
            return _from_record(record, path)
        except ValueError as e:
            raise ValueError(f"{path}: {e}") from None
    if suffix == ".csv":
        kind, settings = _csv_header(path)
        if kind is None:
            raise ValueError(f"{path}: not a CSV of escapade's commands (its first line names no settings)")
        table = read_table(path)
        if kind in ("escape_mc", "frequency_response"):
            summary = _partner(path, ".json", lambda c: _json_settings(c) == settings)
            if summary is not None:
                result = _load(summary)
                result["trials" if kind == "escape_mc" else "curve"] = table
                return result
            if kind == "frequency_response":  # the CSV alone: its settings and its points
                return Result(settings=from_json(settings), curve=table)
            # escape_mc's CSV alone: the statistics recomputed from its rows as escape_mc computes
            # them; what only the summary holds (the problem, interrupted, the wall time) is None.
            from . import _core

            s = from_json(settings)
            statistics = _core.escape_statistics(list(table["outcome"]), table["periods"], tail_start=s["tail_start"],
                                                 horizon=s["periods"], bin_size=min(50, s["trials"]), seed=s["seed"])
            return EnsembleResult(settings=s, problem=None, statistics=statistics, interrupted=None,
                                  wall_seconds=None, trials=table)
        if kind == "quasipotential_curve":
            return QuasipotentialCurveResult(dict(table, **from_json(settings)))
        return PathResult(dict(from_json(settings), path=table))
    raise ValueError(f"{path}: escapade's commands write .json, .csv and .npy files")
