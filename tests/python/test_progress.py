"""Progress where the user works: a bar by default in a Jupyter notebook (seen through IPython's
shell class, as tqdm.auto picks its notebook form), none when stderr is a pipe outside one; the
quasipotential reports its methods as they finish."""
import sys
import types

import escapade
from escapade import _progress


class ZMQInteractiveShell:  # the class name Jupyter's kernel shell has
    pass


def test_a_notebook_gets_a_bar_by_default(monkeypatch, capsys, paper_model):
    escapade.basins(paper_model, nx=21, nv=21, progress=None)
    assert "basins Omega=0.9" not in capsys.readouterr().err  # pytest's stderr is no terminal
    fake = types.ModuleType("IPython")
    fake.get_ipython = lambda: ZMQInteractiveShell()
    monkeypatch.setitem(sys.modules, "IPython", fake)
    assert _progress._in_notebook()
    escapade.basins(paper_model, nx=21, nv=21, progress=None)
    assert "basins Omega=0.9" in capsys.readouterr().err


def test_quasipotential_reports_each_method(paper_model):
    calls = []
    q = escapade.quasipotential(paper_model, "high_to_low", method="direct",
                                progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (1, 1)  # one method, finished
    assert q.barrier == escapade.quasipotential(paper_model, "high_to_low", method="direct", progress=False).barrier
