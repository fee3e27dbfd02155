"""The console scripts of the commands: each runs the executable installed beside the
package (pip install), or built in the checkout's build/ (the editable install of
scripts/setup.sh), with the same arguments and exit code."""
from __future__ import annotations

import os
import pathlib
import sys

_PACKAGE = pathlib.Path(__file__).resolve().parent


def _executable(name: str) -> str:
    for candidate in (_PACKAGE / "bin" / name, _PACKAGE.parents[1] / "build" / name):
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    raise SystemExit(f"{name}: the executable is not installed with this escapade package "
                     f"(looked in {_PACKAGE / 'bin'}); reinstall it with pip install .")


def _run(name: str) -> None:
    path = _executable(name)
    os.execv(path, [name, *sys.argv[1:]])


def escape_mc():
    _run("escape_mc")


def frequency_response():
    _run("frequency_response")


def basins():
    _run("basins")


def sysid():
    _run("sysid")


def quasipotential():
    _run("quasipotential")


def escape_rate():
    _run("escape_rate")
