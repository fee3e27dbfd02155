"""Reference pages generated from the code as the site is built.

``command-help``: a command's --help, by running the built command (build/NAME, or
$ESCAPADE_BUILD/NAME); a command that is missing or fails stops the build.
``python-help``: the same for ``python -m escapade ...``.
``output-schema``: one output kind's keys from docs/schemas/<kind>.schema.json, one row per key
(its dotted path, JSON types, whether always written, its description), each key an index entry
and a link target ``<kind>-<path>``.
"""
from __future__ import annotations

import json
import os
import pathlib
import re
import subprocess
import sys

from docutils import nodes
from docutils.parsers.rst import directives
from sphinx import addnodes
from sphinx.errors import ExtensionError
from sphinx.util.docutils import SphinxDirective

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCHEMAS = ROOT / "docs" / "schemas"


def build_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("ESCAPADE_BUILD", ROOT / "build"))


def _literal(text: str) -> nodes.literal_block:
    block = nodes.literal_block(text, text)
    block["language"] = "text"
    return block


class CommandHelp(SphinxDirective):
    """.. command-help:: escape_mc  (options: :system: KIND)"""

    required_arguments = 1
    option_spec = {"system": directives.unchanged}

    def run(self):
        name = self.arguments[0]
        path = build_dir() / name
        if not path.exists():
            raise ExtensionError(f"command-help: {path} is not built (run scripts/build.sh)")
        args = [name, "--help"] + (["--system", self.options["system"]] if "system" in self.options else [])
        r = subprocess.run(args, executable=str(path), capture_output=True, text=True, timeout=60)
        if r.returncode != 0:
            raise ExtensionError(f"command-help: {name} --help exited {r.returncode}: {r.stderr.strip()}")
        self.env.note_dependency(str(path))
        return [_literal(r.stdout.rstrip())]


class PythonHelp(SphinxDirective):
    """.. python-help:: reproduce   (python -m escapade reproduce --help; no argument: the top level)"""

    optional_arguments = 1

    def run(self):
        args = [sys.executable, "-m", "escapade", *self.arguments, "--help"]
        r = subprocess.run(args, capture_output=True, text=True, timeout=120,
                           env={**os.environ, "COLUMNS": "100"})
        if r.returncode != 0:
            raise ExtensionError(f"python-help: {' '.join(args[1:])} exited {r.returncode}: {r.stderr.strip()}")
        return [_literal(r.stdout.rstrip())]


def _types(node: dict, defs: dict) -> str:
    if "$ref" in node:
        return _ref_name(node["$ref"])
    if "anyOf" in node:
        return " | ".join(_types(n, defs) for n in node["anyOf"])
    if "oneOf" in node:
        return "model"
    t = node.get("type", "any")
    names = t if isinstance(t, list) else [t]
    out = []
    for n in names:
        if n == "array":
            items = node.get("items")
            out.append(f"array of {_types(items, defs)}" if items else "array")
        else:
            out.append(n)
    return " | ".join(out)


def _ref_name(ref: str) -> str:
    return ref.rsplit("/", 1)[-1]


def _rows(node: dict, path: str, required: bool, defs: dict, out: list):
    """(path, types, required, description, ref) for every key under node, depth first."""
    for key, sub in node.get("properties", {}).items():
        p = f"{path}.{key}" if path else key
        req = key in node.get("required", [])
        ref = sub.get("$ref") or next((a["$ref"] for a in sub.get("anyOf", []) if "$ref" in a), None)
        out.append((p, _types(sub, defs), req, sub.get("description", ""), _ref_name(ref) if ref else None,
                    sub.get("$comment")))
        _rows(sub, p, req, defs, out)
        items = sub.get("items")
        while isinstance(items, dict):
            if "properties" in items:
                _rows(items, p + "[]", True, defs, out)
            items = items.get("items")
    return out


def _anchor(kind: str, path: str) -> str:
    return nodes.make_id(f"{kind}-{path}")


class OutputSchema(SphinxDirective):
    """.. output-schema:: escape_mc_summary"""

    required_arguments = 1

    def table(self, kind: str, rows: list, defs_section: str) -> nodes.table:
        table = nodes.table(classes=["output-keys"])
        group = nodes.tgroup(cols=3)
        table += group
        for width in (34, 16, 50):
            group += nodes.colspec(colwidth=width)
        head = nodes.thead()
        group += head
        head += self._row([nodes.Text("key"), nodes.Text("type"), nodes.Text("meaning")])
        body = nodes.tbody()
        group += body
        for path, types, required, text, ref, comment in rows:
            anchor = _anchor(kind, path)
            key = nodes.paragraph()
            target = nodes.target("", "", ids=[anchor])
            key += target
            key += nodes.literal(path, path)
            index = addnodes.index(entries=[("single", f"{path} ({kind})", anchor, "", None)])
            type_cell = nodes.paragraph()
            if ref and ref != "model":
                type_cell += nodes.reference(ref, ref, refid=_anchor(defs_section, ref))
            elif ref == "model":
                xref = addnodes.pending_xref("", refdomain="std", reftype="ref", reftarget="the-model-object",
                                             refexplicit=True, refwarn=True)
                xref += nodes.inline("model", "model")
                type_cell += xref
            else:
                type_cell += nodes.Text(types)
            if not required:
                type_cell += nodes.Text(", optional")
            meaning = nodes.paragraph(text=text + (f" ({comment})" if comment else ""))
            body += self._row([index, key], type_cell, meaning)
        return table

    @staticmethod
    def _row(*cells):
        row = nodes.row()
        if len(cells) == 1:
            cells = cells[0]
        for c in cells:
            entry = nodes.entry()
            for part in (c if isinstance(c, list) else [c]):
                entry += part if isinstance(part, nodes.Node) and not isinstance(part, nodes.Text) else nodes.paragraph(
                    "", "", part)
            row += entry
        return row

    def run(self):
        kind = self.arguments[0]
        path = SCHEMAS / f"{kind}.schema.json"
        if not path.exists():
            raise ExtensionError(f"output-schema: no schema {path}")
        self.env.note_dependency(str(path))
        schema = json.loads(path.read_text())
        defs = schema.get("$defs", {})
        out = [nodes.paragraph(text=schema.get("description", ""))]
        out.append(self.table(kind, _rows(schema, "", True, defs, []), kind + "-def"))
        for name, d in defs.items():
            if name == "model":
                continue
            section = nodes.rubric(text=f"{name}")
            section["ids"].append(_anchor(kind + "-def", name))
            out += [section, nodes.paragraph(text=d.get("description", ""))]
            out.append(self.table(f"{kind}-{name}", _rows(d, "", True, defs, []), kind + "-def"))
        return out


class ModelSchema(SphinxDirective):
    """.. model-schema::  the 'model' object of every output, per kind, from escapade.MODELS."""

    def run(self):
        schema = json.loads((SCHEMAS / "escape_mc_summary.schema.json").read_text())["$defs"]["model"]
        out = [nodes.paragraph(text=schema["description"])]
        for branch in schema["oneOf"]:
            k = branch["properties"]["kind"]
            kind = k["const"] if "const" in k else ", ".join(k["enum"])
            out.append(nodes.rubric(text=f"kind: {kind}"))
            out.append(nodes.paragraph(text=branch["properties"]["kind"]["description"]))
            items = nodes.bullet_list()
            for name, p in branch["properties"].items():
                if name == "kind":
                    continue
                item = nodes.list_item()
                para = nodes.paragraph()
                para += nodes.literal(name, name)
                para += nodes.Text(f": {p['description']}")
                item += para
                items += item
            out.append(items)
        return out


_INLINE = re.compile(r"([\\*|`])|_(?=\W|$)")


def _escape(line: str) -> str:
    return _INLINE.sub(lambda m: "\\" + (m.group(1) or "_"), line)


_MODEL = re.compile(r"escapade\._core\.(?:Duffing|DuffingOU|DuffingBandpass|Helmholtz)\b")
_NUMBER = "typing.SupportsFloat | typing.SupportsIndex"


def _overloads(doc: str):
    """pybind11's 'Overloaded function.' docstring as [(signature, text)], or None."""
    if not doc or not doc.lstrip().splitlines()[1:2] or "Overloaded function." not in doc.splitlines()[1]:
        return None
    parts = re.split(r"^\d+\. ", doc.split("Overloaded function.", 1)[1].strip(), flags=re.M)
    out = []
    for part in filter(None, (p.strip() for p in parts)):
        sig, _, text = part.partition("\n")
        out.append((sig.strip(), text.strip()))
    return out


def _tidy(sig: str) -> str:
    return (_MODEL.sub("Model", sig).replace(_NUMBER, "float").replace("typing.SupportsInt | typing.SupportsIndex", "int")
            .replace("collections.abc.", ""))


def _one_overload(obj):
    """(signature, text) when every overload differs only in the model class (one per model)."""
    over = _overloads(getattr(obj, "__doc__", None))
    if not over:
        return None
    tidy = {(_tidy(sig), text) for sig, text in over}
    return tidy.pop() if len(tidy) == 1 else None


def compiled_signature(app, what, name, obj, options, signature, return_annotation):
    """The compiled functions' signatures: one per model class in pybind11's docstring; shown once,
    'Model' standing for any model class and float for pybind11's SupportsFloat | SupportsIndex."""
    if not name.startswith("escapade") or what != "function":
        return None
    one = _one_overload(obj)
    if one:
        sig = one[0]
        args, _, ret = sig[sig.index("("):].rpartition(" -> ")
        return (args, ret) if args else (sig[sig.index("("):], None)
    doc = getattr(obj, "__doc__", None) or ""
    first = doc.splitlines()[0] if doc else ""
    if first.startswith(name.rsplit(".", 1)[-1] + "(") and first.strip() != "":
        sig = _tidy(first)
        args, _, ret = sig[sig.index("("):].rpartition(" -> ")
        return (args, ret) if args else None
    return None


def plain_docstring(app, what, name, obj, options, lines):
    """escapade's docstrings are plain text written for help() (|x|, **r.model, indented lists):
    prose paragraphs are kept with RST's markup characters escaped, indented blocks as literal text."""
    if not name.startswith("escapade"):
        return
    one = _one_overload(obj) if what == "function" else None
    if one:
        lines[:] = one[1].splitlines() + ["", "(One overload per model class: Model is any of them.)"]
    out, block = [], []

    def flush():
        if not block:
            return
        rest = [b for b in block[1:] if b.strip()]
        if rest and all(b.startswith((" ", "\t")) for b in rest) or any(b.startswith("  ") for b in block[:1]):
            out.extend([_escape(block[0].rstrip(":")) + "::", ""] + ["    " + b for b in block[1:]] + [""])
        elif any(b[:1].isspace() for b in block[1:]):
            out.extend(["::", ""] + ["    " + b for b in block] + [""])
        else:
            out.extend([_escape(b) for b in block] + [""])
        block.clear()

    for line in lines:
        if line.strip():
            block.append(line)
        else:
            flush()
    flush()
    lines[:] = out


def setup(app):
    app.connect("autodoc-process-docstring", plain_docstring)
    app.connect("autodoc-process-signature", compiled_signature)
    app.add_directive("command-help", CommandHelp)
    app.add_directive("python-help", PythonHelp)
    app.add_directive("output-schema", OutputSchema)
    app.add_directive("model-schema", ModelSchema)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
