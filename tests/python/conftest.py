import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def built(name):
    path = ROOT / "build" / name
    if not path.exists():
        pytest.fail(f"{path} is not built: run scripts/build.sh first")
    return str(path)


def wait_until_working(process, folder, timeout=600):
    """Waits for the event a signal test needs: the command's outputs are open (their temporaries
    ".NAME.tmp-PID" appear once the set-up is done and the work starts), however loaded the machine.
    A checkpoint's probe (".NAME.checkpoint.tmp-PID", made and removed before the set-up) does not
    count. Fails when the process ends first or the wait passes `timeout` seconds."""
    import time

    folder = pathlib.Path(folder)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process.poll() is not None:
            pytest.fail(f"the command ended (exit {process.returncode}) before its work was seen running")
        if any(".tmp-" in n and ".checkpoint.tmp-" not in n for n in os.listdir(folder)):
            return
        time.sleep(0.01)
    pytest.fail(f"no output of the command opened within {timeout} s")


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
