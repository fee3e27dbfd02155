"""The progress argument of long runs: a tqdm bar fed by the C++ run's counter."""
from __future__ import annotations

import contextlib
import sys


def _in_notebook() -> bool:
    shell = sys.modules.get("IPython")
    try:
        return shell is not None and type(shell.get_ipython()).__name__ == "ZMQInteractiveShell"
    except Exception:  # noqa: BLE001 - IPython's internals are not ours to trust
        return False


@contextlib.contextmanager
def progress_callback(progress, description: str, unit: str):
    """Yields what the C++ function takes as `progress`: None (no reporting) or a callable
    (done, total). progress None: a bar in a Jupyter notebook or when stderr is a terminal;
    True/False: always/never; a callable: called as progress(done, total) itself."""
    if callable(progress):
        yield progress
        return
    show = (_in_notebook() or sys.stderr.isatty()) if progress is None else bool(progress)
    if not show:
        yield None
        return
    try:
        from tqdm.auto import tqdm
    except ImportError:  # the bar is a convenience: without tqdm the run goes on silently
        yield None
        return
    bar = tqdm(desc=description, unit=unit, unit_scale=True, leave=False, dynamic_ncols=True)

    def update(done, total):
        if total and bar.total != total:
            bar.total = total
        bar.n = done
        bar.refresh()

    try:
        yield update
        # done can stop short of total (a trial that ends counts the rest of its horizon only at
        # the next section crossing); a finished run is complete
        if bar.total:
            bar.n = bar.total
            bar.refresh()
    finally:
        bar.close()
