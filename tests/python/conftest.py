import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def built(name):
    path = ROOT / "build" / name
    if not path.exists():
        pytest.fail(f"{path} is not built: run scripts/build.sh first")
    return str(path)


@pytest.fixture(scope="session")
def escape_mc():
    return built("escape_mc")


@pytest.fixture(scope="session")
def paper_model():
    import escapade

    return escapade.Duffing()


@pytest.fixture(scope="session")
def quasipotential_cli():
    return built("quasipotential")
