"""Run-time models: an oscillator written as its equations, no rebuild.

``polynomial`` takes the equations as text (or a JSON file or dict holding them) and returns a
model every function of escapade accepts, at the compiled models' speed: the library parses the
text once and evaluates its expanded terms in the Monte Carlo's vectorised loop.
"""
from __future__ import annotations

import json
import os

from . import _core


def polynomial(spec=None, *, coordinates=None, parameters=None, equations=None, velocities=None,
               auxiliary=None, noise=None, help=None, response_range=None, guesses=None):
    """A model from its equations: each velocity's (and auxiliary state's) rate a polynomial in the
    state, with named parameters and harmonic forcing cos(h*theta), sin(h*Omega*t).

    The paper's beam::

        escapade.polynomial(coordinates=["x"],
                            parameters={"eta": 0.009, "alpha": 1, "beta": -0.48, "F": 0.007, "Omega": 0.9},
                            equations={"v": "F*cos(theta) - eta*v - alpha*x - beta*x^3"})

    ``spec`` may instead be the whole dict (``{"kind": "polynomial", ...}``, as any output's
    ``"model"`` holds it) or the path of a JSON file with it. ``noise`` maps a velocity or
    auxiliary state to its noise (a formula, or a list with one per noise column; default 1 on
    each velocity). Bad equations raise ValueError naming the problem.
    """
    if spec is not None:
        if isinstance(spec, (str, os.PathLike)):
            with open(spec, encoding="utf-8") as f:
                spec = json.load(f)
        if not isinstance(spec, dict):
            raise TypeError("spec is a dict of the model or the path of a JSON file holding one")
        d = dict(spec.get("model", spec))
    else:
        d = {}
    d["kind"] = "polynomial"
    for key, value in (("coordinates", coordinates), ("parameters", parameters), ("equations", equations),
                       ("velocities", velocities), ("auxiliary", auxiliary), ("noise", noise), ("help", help),
                       ("response_range", response_range), ("guesses", guesses)):
        if value is not None:
            d[key] = value
    return _core.model_from_dict(d)
