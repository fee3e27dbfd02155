"""The JSON Schemas of escapade's outputs, derived from what the commands write.

    python docs/schemas/derive.py [--build build] [--check]

runs every command on the small inputs of samples.py, infers each output's structure from the
records it wrote (every key, its JSON types, whether it is always there; objects closed to other
keys) and joins the descriptions of keys.py, one line per key: docs/schemas/<kind>.schema.json.
The model objects' schema comes from the models themselves (escapade.MODELS: each kind, its
parameters and their descriptions). --check compares with the committed files and exits 1 on a
difference, naming it; tests/python/test_output_schemas.py does the same and validates the runs.

A key the samples never write is dropped, unless keys.py keeps it with the reason (e.g. the MPI
commands' "distributed"); a key they write and keys.py does not describe is an error.
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import keys  # noqa: E402
import samples  # noqa: E402

DRAFT = "https://json-schema.org/draft/2020-12/schema"

# Records that recur inside outputs, recognised by their exact keys: one definition each.
SHAPES = {
    "periodic_orbit": {"section_point", "monodromy", "floquet_multipliers", "stability", "floquet_type",
                       "first_harmonic_amplitude", "max_abs_x", "residual"},
    "quantile": {"probability", "reached", "value", "lower", "upper"},
    "estimate": {"value", "standard_error", "lower", "upper", "confidence", "runs"},
    "capture_check": {"periods", "safe", "samples", "worst_distance"},
}


class Undescribed(Exception):
    pass


def json_type(v) -> str:
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "boolean"
    if isinstance(v, int):
        return "integer"
    if isinstance(v, float):
        return "number"
    if isinstance(v, str):
        return "string"
    if isinstance(v, list):
        return "array"
    if isinstance(v, dict):
        return "object"
    raise TypeError(f"not a JSON value: {v!r}")


def _types(names: set) -> list:
    if "number" in names:
        names = names - {"integer"}  # an integer is a number; a key written both ways is a number
    order = ["object", "array", "string", "number", "integer", "boolean", "null"]
    return [t for t in order if t in names]


def _type_field(types: list):
    return types[0] if len(types) == 1 else types


class Deriver:
    """Infers one output kind's schema from its records, with keys.py's descriptions."""

    def __init__(self, kind: str, model_kinds: set):
        self.kind = kind
        self.described = keys.DESCRIPTIONS[kind]
        self.model_kinds = model_kinds
        self.defs_values: dict[str, list] = {}
        self.missing: list[str] = []
        self.used_keys: set[str] = set()

    def describe(self, table: dict, path: str, where: str) -> dict:
        entry = table.get(path)
        if entry is None:
            if path.endswith("[]") or path.endswith("{}"):  # elements are described by their array or map
                return {}
            self.missing.append(f"{where}{path}")
            return {"description": ""}
        self.used_keys.add(f"{where}{path}")
        return dict(entry) if isinstance(entry, dict) else {"description": entry}

    def node(self, values: list, path: str, table: dict, where: str = "") -> dict:
        info = self.describe(table, path, where) if path else {}
        extra_types = set(info.pop("type", []))
        info.pop("keep", None)
        if info.pop("map", False):  # an object keyed by names (orbits, coordinates): one schema for every value
            members = [x for v in values if isinstance(v, dict) for x in v.values()]
            return {**info, "type": "object", "additionalProperties": self.node(members, path + "{}", table, where)
                    if members else {}}
        names = {json_type(v) for v in values} | extra_types
        objects = [v for v in values if isinstance(v, dict)]
        arrays = [v for v in values if isinstance(v, list)]
        if objects and "kind" in objects[0] and all(o.get("kind") in self.model_kinds for o in objects):
            self.defs_values.setdefault("model", [])
            return self._ref("model", names, info)
        shape = next((s for s, k in SHAPES.items() if objects and all(set(o) == k for o in objects)), None)
        if shape and path:
            self.defs_values.setdefault(shape, []).extend(objects)
            return self._ref(shape, names, info)
        schema = {"type": _type_field(_types(names))}
        schema.update(info)
        if objects:
            schema.update(self.properties(objects, path, table, where))
        if arrays:
            elements = [x for a in arrays for x in a]
            if elements:
                schema["items"] = self.node(elements, path + "[]", table, where)
            elif f"{where}{path}[]" in {f"{where}{k}" for k in table}:
                schema["items"] = self.describe(table, path + "[]", where)
        return schema

    def _ref(self, name: str, names: set, info: dict) -> dict:
        ref = {"$ref": f"#/$defs/{name}"}
        others = sorted(names - {"object"})
        body = {"anyOf": [ref, {"type": _type_field(_types(set(others)))}]} if others else ref
        return {**info, **body} if info else body

    def properties(self, objects: list, path: str, table: dict, where: str) -> dict:
        every = set.intersection(*(set(o) for o in objects))
        seen = []
        for o in objects:
            seen += [k for k in o if k not in seen]
        props = {}
        prefix = path + "." if path else ""
        for k in sorted(seen):
            props[k] = self.node([o[k] for o in objects if k in o], prefix + k, table, where)
        # Keys the samples cannot make, kept with their reason.
        for full, entry in table.items():
            if isinstance(entry, dict) and "keep" in entry and full.startswith(prefix) and "." not in full[len(prefix):] \
                    and "[" not in full[len(prefix):] and full[len(prefix):] not in props:
                self.used_keys.add(f"{where}{full}")
                if not entry.get("type"):
                    raise Undescribed(f"{self.kind}: keys.py keeps {where}{full} but gives no type")
                kept = {k: v for k, v in entry.items() if k not in ("keep", "type")}
                kept["type"] = _type_field(_types(set(entry["type"])))
                kept["$comment"] = "not in the samples: " + entry["keep"]
                props[full[len(prefix):]] = kept
        return {"properties": props, "required": sorted(every), "additionalProperties": False}

    def defs(self) -> dict:
        out = {}
        for name in sorted(self.defs_values):
            if name == "model":
                out[name] = model_schema()
                continue
            table = keys.SHARED[name]
            body = self.node(self.defs_values[name], "", table, where=f"$defs.{name}:")
            out[name] = {"description": table[""], **body}
        return out


def _parameter_descriptions(doc: str) -> dict:
    """'name: description' lines under 'Parameters (keywords):' of a model's docstring."""
    out, inside = {}, False
    for line in (doc or "").splitlines():
        if line.strip().startswith("Parameters"):
            inside = True
            continue
        if inside and ":" in line and line.startswith("  "):
            name, text = line.strip().split(":", 1)
            out[name.strip()] = text.strip()
    return out


def model_schema() -> dict:
    """The 'model' object from the models escapade ships: its kind and parameters, described by
    the model class's own docstring."""
    import escapade

    branches = []
    for cls in escapade.MODELS:
        m = cls()
        described = _parameter_descriptions(cls.__doc__)
        equation = (cls.__doc__ or "").strip().splitlines()[0]
        props = {"kind": {"const": m.kind, "description": equation}}
        for p in m.parameters:
            props[p] = {"type": "number", "description": described.get(p, "")}
        branches.append({"title": m.kind, "type": "object", "properties": props, "required": ["kind"],
                         "additionalProperties": False})
    names = {"type": "array", "items": {"type": "string"}}
    formulas = {"type": "object", "additionalProperties": {"type": "string"}}
    branches.append({
        "title": "polynomial", "type": "object", "required": ["kind", "coordinates", "parameters", "equations"],
        "additionalProperties": False,
        "properties": {
            "kind": {"const": "polynomial", "description": "a run-time model: each velocity's and auxiliary state's "
                                                           "rate a polynomial in the state (escapade.polynomial)"},
            "coordinates": {**names, "description": "the displacements' names"},
            "velocities": {**names, "description": "the velocities' names, one per coordinate"},
            "auxiliary": {**names, "description": "further states' names (a noise filter's)"},
            "parameters": {"type": "object", "additionalProperties": {"type": "number"},
                           "description": "every parameter by name, Omega among them, at the run's values"},
            "equations": {**formulas, "description": "the rate of each velocity and auxiliary state, as written"},
            "noise": {"type": "object", "additionalProperties": {"type": ["string", "array"]},
                      "description": "each noisy state's row of the diffusion matrix (one formula per noise column)"},
            "help": {**formulas, "description": "a line describing each parameter"},
            "response_range": {"type": "array", "items": {"type": "number"},
                               "description": "the Omega range the landscape's continuation covers"},
            "guesses": {"type": "array", "items": {"type": "array", "items": {"type": "number"}},
                        "description": "phase-0 states the orbit search starts from, besides its own"},
        }})
    branches.append({
        "title": "python", "type": "object", "required": ["kind", "coordinates", "parameters", "function", "jit"],
        "additionalProperties": False,
        "properties": {
            "kind": {"enum": ["python", "python2"],
                     "description": "a model from a Python function of 1 or 2 coordinates (escapade.python_model)"},
            "coordinates": {**names, "description": "the displacements' names"},
            "velocities": {**names, "description": "the velocities' names, one per coordinate"},
            "parameters": {"type": "object", "additionalProperties": {"type": "number"},
                           "description": "every parameter by name, Omega among them, at the run's values"},
            "help": {**formulas, "description": "a line describing each parameter"},
            "noise": {"type": "array", "items": {"type": "array", "items": {"type": "number"}},
                      "description": "the velocities' diffusion matrix G (sigma G dW)"},
            "guesses": {"type": "array", "items": {"type": "array", "items": {"type": "number"}},
                        "description": "phase-0 states the orbit search starts from, instead of its own"},
            "response_range": {"type": ["array", "null"], "items": {"type": "number"},
                               "description": "the Omega range the landscape's continuation covers (null: its own)"},
            "function": {"type": "string", "description": "the acceleration function, module.qualified_name"},
            "source": {"type": ["string", "null"], "description": "its source text, where Python could read it"},
            "jit": {"enum": ["numba", "python"], "description": "compiled by numba, or run in the interpreter"},
        }})
    return {"description": "The model: its kind and parameters (what --model FILE and escapade.model_from_dict "
                           "read back; sysid's fitted model has no Omega).",
            "oneOf": branches}


def derive(kind: str, records: list) -> dict:
    import escapade

    d = Deriver(kind, {cls().kind for cls in escapade.MODELS})
    top = d.properties([r for _, r in records], "", d.described, "")
    schema = {"$schema": DRAFT, "title": kind, "description": f"{samples.KINDS[kind][1]}: {d.described['']}",
              "type": "object", **top}
    defs = d.defs()
    if defs:
        schema["$defs"] = defs
    d.used_keys.add("")
    unused = [k for k in d.described if k not in d.used_keys]
    unused += [f"$defs.{n}:{k}" for n in d.defs_values if n != "model" for k in keys.SHARED[n]
               if k and f"$defs.{n}:{k}" not in d.used_keys]
    problems = [f"{kind}: {k} is written but not described in docs/schemas/keys.py" for k in d.missing]
    problems += [f"{kind}: keys.py describes {k}, which no sample writes (remove it, or keep it with a reason)"
                 for k in unused if not k.startswith("$defs.") or k.split(":")[0][6:] in d.defs_values]
    if problems:
        raise Undescribed("\n".join(problems))
    return schema


def derive_all(records: dict) -> dict:
    return {kind: derive(kind, records[kind]) for kind in samples.KINDS}


def path_of(kind: str) -> pathlib.Path:
    return HERE / f"{kind}.schema.json"


def dump(schema: dict) -> str:
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--build", default=str(HERE.parents[1] / "build"), help="the build folder holding the commands")
    p.add_argument("--check", action="store_true", help="compare with the committed schemas; write nothing")
    a = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as work:
        records = samples.run_samples(pathlib.Path(a.build), pathlib.Path(work))
    try:
        schemas = derive_all(records)
    except Undescribed as e:
        print(e, file=sys.stderr)
        return 1
    differ = [k for k, s in schemas.items() if not path_of(k).exists() or path_of(k).read_text() != dump(s)]
    if a.check:
        for k in differ:
            print(f"{path_of(k).name} differs from what the commands write now", file=sys.stderr)
        return 1 if differ else 0
    for k, s in schemas.items():
        tmp = path_of(k).with_suffix(".tmp")
        tmp.write_text(dump(s))
        tmp.replace(path_of(k))
    print(f"wrote {len(schemas)} schemas; changed: {', '.join(differ) or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
