"""Property-based fuzz test of the Python API on mutated aircraft files.

Each example takes one aircraft file in one of the forms the format has --
the built-in ``boeing747`` (nondimensional derivatives, imperial), ``bizjet``
(a ``[matrix]`` given directly), ``xv5a`` (nondimensional with
``[controls]``), and two files derived here from the 747 through the
documented format: the same airplane written in the ``[dimensional]`` form
(SI) and in the ``[matrix]`` form with both axes (imperial, degrees) -- and
mutates it: delete, rename or retype a key; NaN, inf, huge, tiny, negative or
zero numbers; ``_per_deg`` on keys that are not angle derivatives;
true/false or strings inside matrices; wrong ``state_units``; a value nested
1000 levels deep; long strings; duplicated lines, truncated text and random
bytes.  The mutated file is written to a temporary ``.toml`` and run through
what users run: ``load_aircraft``, both axes' models in every form,
``find_modes``, ``approximations``, ``transfer_function``, the characteristic
equation and Routh-Hurwitz, ``mode_sensitivities`` and the flying qualities.

Every step must either return finite numbers (every float of the result
object, its ``to_dict()`` and its text form must work) or raise a
``PhugoidError`` whose message is one line naming the file (and the key and
condition the mutation touched).  Anything else fails: another exception
type, a numpy ``RuntimeWarning`` (made an error: it means a NaN or inf is
being made silently), a NaN or inf in a result, or a file that the format
forbids (``mass_per_deg``, ``true`` inside a matrix, a speed unit on a rate)
loading without an error.

``test_unmutated_files`` runs the same pipeline on the five files as they
are; a refusal the unmutated file also gets (the bizjet has no airspeed, so
no body-axis form) is checked there once, not again for every mutant, and the
conditions a mutation did not touch are not run again.

The default run is sized for CI (well under a minute on two cores); set
``PHUGOID_FUZZ_EXAMPLES=N`` for a longer one.  Run this file directly for a
report of many mutations grouped by exception type and raise site::

    python tests/test_fuzz_files.py -n 3000 --random-state 1
"""
from __future__ import annotations

import argparse
import copy
import dataclasses
import datetime
import importlib
import inspect
import math
import os
import random
import re
import sys
import tempfile
import time
import tomllib
import traceback
import warnings
from collections import defaultdict
from functools import lru_cache
from pathlib import Path

import numpy as np

import phugoid
from phugoid import PhugoidError


# ---------------------------------------------------------------------------
# Adapters: top-level names that the package layout is growing into.  Each
# falls back to the module that holds the function today.
# ---------------------------------------------------------------------------
def _lookup(name, module, attr=None):
    f = getattr(phugoid, name, None)
    if f is not None:
        return f
    return getattr(importlib.import_module(module), attr or name)


def characteristic_equation(aircraft, condition, axes, model):
    """The characteristic equation of one axis at a condition."""
    f = getattr(phugoid, "characteristic_equation", None)
    if f is None:
        f = importlib.import_module("phugoid.transfer").condition_characteristic_equation
        return f(aircraft, condition, axes)
    if "axes" in inspect.signature(f).parameters:
        return f(aircraft, condition, axes=axes)
    return f(model)


def routh_hurwitz(coefficients):
    return _lookup("routh_hurwitz", "phugoid.core.routh")(coefficients)


def evaluate_modes(*tables, **kw):
    return _lookup("evaluate_modes", "phugoid.qualities")(*tables, **kw)


# ---------------------------------------------------------------------------
# The files mutated: the built-ins, and the 747 in two more forms
# ---------------------------------------------------------------------------
BUILTINS = ("boeing747", "bizjet", "xv5a")
LON_FORMS = ("napolitano", "stability", "body", "hybrid", "sixth")
LAT_FORMS = ("beta", "v", "fifth")
AXES = ("longitudinal", "lateral")
FORMS = {"longitudinal": LON_FORMS, "lateral": LAT_FORMS}
SENS_MODES = {"longitudinal": ("short_period", "phugoid"), "lateral": ("dutch_roll", "roll", "spiral")}
WIND = {"longitudinal": ("wind_V", "wind_alpha"), "lateral": ("wind_beta",)}
FT = 0.3048
DEG = math.pi / 180.0


def _dimensional_747() -> dict:
    """The built-in 747 written in the [dimensional] form: absolute SI stability-axis derivatives."""
    ac = phugoid.load_aircraft("boeing747")
    g = ac.geometry
    doc = {"name": "b747dim", "title": "Boeing 747-200, dimensional derivatives", "units": "SI",
           "source": "the built-in boeing747, converted with Roskam Part I Tables 5.1 and 5.3",
           "aircraft_class": ac.aircraft_class, "category": ac.category,
           "geometry": {"S": g.S, "c": g.c, "b": g.b}, "conditions": {}}
    for c in ac.conditions:
        d = phugoid.dimensional_derivatives(ac, c.name)
        cond = {"title": c.title, "altitude": c.altitude, "V": c.V, "alpha": c.alpha0, "gamma": c.gamma0,
                "mass": c.mass, "g": c.g, "inertia_axes": c.inertia_axes,
                "Ix": c.Ix, "Iy": c.Iy, "Iz": c.Iz, "Ixz": c.Ixz,
                "dimensional": {"axes": "stability", "per_unit": "absolute",
                                **{k: float(v) for k, v in d.items()}}}
        if c.category:
            cond["category"] = c.category
        doc["conditions"][c.name] = cond
    return doc


def _matrix_747() -> dict:
    """The built-in 747 as state matrices (stability axes), imperial, rates and angles in degrees."""
    ac = phugoid.load_aircraft("boeing747")
    doc = {"name": "b747mat", "title": "Boeing 747-200, state matrices", "units": "imperial",
           "source": "the built-in boeing747, its stability-axis models", "aircraft_class": ac.aircraft_class,
           "category": ac.category, "conditions": {}}
    scale = {"m/s": 1 / FT, "rad": 1 / DEG, "rad/s": 1 / DEG}   # SI unit -> factor to the file's unit
    label = {"m/s": "ft/s", "rad": "deg", "rad/s": "deg/s"}
    for c in ac.conditions:
        mats = {}
        for axes, m in (("longitudinal", phugoid.longitudinal_model(ac, c.name, form="stability")),
                        ("lateral", phugoid.lateral_model(ac, c.name, form="fifth"))):
            k = np.array([scale[u] for u in m.state_units])
            A = m.A * k[:, None] / k[None, :]      # x_file = k x_si
            B = m.B * k[:, None] / (1 / DEG)       # inputs in degrees
            mats[axes] = {"states": list(m.states), "state_units": [label[u] for u in m.state_units],
                          "inputs": list(m.inputs), "input_units": ["deg"] * len(m.inputs),
                          "A": A.tolist(), "B": B.tolist()}
        doc["conditions"][c.name] = {"title": c.title, "altitude": c.altitude / FT, "V": c.V / FT,
                                     "alpha_deg": c.alpha0 / DEG, "gamma_deg": c.gamma0 / DEG,
                                     "matrix": mats, **({"category": c.category} if c.category else {})}
    return doc


@lru_cache(maxsize=None)
def _base_docs() -> dict:
    docs = {}
    for name in BUILTINS:
        path = Path(phugoid.load_aircraft(name).path)
        docs[name] = tomllib.loads(path.read_text(encoding="utf-8"))
    docs["b747dim"] = _dimensional_747()
    docs["b747mat"] = _matrix_747()
    return docs


BASES = ("boeing747", "bizjet", "xv5a", "b747dim", "b747mat")


def base_doc(name) -> dict:
    return copy.deepcopy(_base_docs()[name])


@lru_cache(maxsize=None)
def known_keys() -> frozenset:
    """Every key the format documents (the glossary tables of docs/aircraft-format.md) and the bases use."""
    keys = set()
    doc = Path(__file__).resolve().parents[1] / "docs" / "aircraft-format.md"
    if doc.exists():
        for line in doc.read_text(encoding="utf-8").splitlines():
            m = re.match(r"\|\s*`([^`]+)`", line)
            if m:
                keys.update(k.strip(" `") for k in m.group(1).split(","))
        keys.update(re.findall(r"`(\w+)`", doc.read_text(encoding="utf-8")))
    for d in _base_docs().values():
        for path, _ in walk(d):
            keys.update(p for p in path if isinstance(p, str))
    return frozenset(keys | {k + "_deg" for k in keys} | {k + "_per_deg" for k in keys})


# ---------------------------------------------------------------------------
# A small TOML writer (mutations need values no writer library emits:
# 1000-level nesting, integers of 5000 digits)
# ---------------------------------------------------------------------------
class Nested:
    """A value ``depth`` arrays (or inline tables) deep, written without recursion."""

    def __init__(self, depth, kind="array"):
        self.depth, self.kind = depth, kind

    def text(self):
        if self.kind == "array":
            return "[" * self.depth + "1.0" + "]" * self.depth
        return "{a = " * self.depth + "1.0" + "}" * self.depth

    def __repr__(self):
        return f"<{self.kind} nested {self.depth} deep>"


class Raw:
    """A literal written into the TOML text as is (e.g. an integer of 5000 digits)."""

    def __init__(self, text, label):
        self.text, self.label = text, label

    def __repr__(self):
        return self.label


_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _tstr(s: str) -> str:
    out = ['"']
    for ch in s:
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def _tkey(k) -> str:
    k = str(k)
    return k if _BARE.match(k) else _tstr(k)


def _tval(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return _tstr(v)
    if isinstance(v, (datetime.datetime, datetime.date, datetime.time)):
        return v.isoformat()
    if isinstance(v, Nested):
        return v.text()
    if isinstance(v, Raw):
        return v.text
    if isinstance(v, list):
        return "[" + ", ".join(_tval(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_tkey(k)} = {_tval(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"cannot write {type(v).__name__} as TOML")


def dumps(doc: dict) -> str:
    lines = []

    def table(d, prefix):
        subs = []
        for k, v in d.items():
            if isinstance(v, dict):
                subs.append((k, v))
            else:
                lines.append(f"{_tkey(k)} = {_tval(v)}")
        for k, v in subs:
            path = prefix + [k]
            lines.append("")
            lines.append("[" + ".".join(_tkey(p) for p in path) + "]")
            table(v, path)

    table(doc, [])
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------
# Paths into a document
# ---------------------------------------------------------------------------
def walk(node, path=()):
    yield path, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from walk(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from walk(v, path + (i,))


def get(doc, path):
    for p in path:
        doc = doc[p]
    return doc


def put(doc, path, value):
    get(doc, path[:-1])[path[-1]] = value


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def leaf_key(path):
    """The name of the key a path is under (the list's key for a list element)."""
    for p in reversed(path):
        if isinstance(p, str):
            return p
    return None


def condition_of(path):
    if len(path) >= 2 and path[0] == "conditions":
        return path[1]
    if len(path) >= 4 and path[:3] == ("controls", "aeroelastic", "parts"):
        return path[3]
    return None


def pstr(path):
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (("." if out else "") + str(p))
    return out or "<root>"


# ---------------------------------------------------------------------------
# Choosers: the same mutations drawn from hypothesis or from random.Random
# ---------------------------------------------------------------------------
class NoCandidate(Exception):
    """A mutation found nothing to act on (an earlier one removed it)."""


class RandomChooser:
    def __init__(self, rng: random.Random):
        self.rng = rng

    def integer(self, lo, hi):
        return self.rng.randint(lo, hi)

    def choice(self, seq):
        seq = list(seq)
        if not seq:
            raise NoCandidate
        return seq[self.integer(0, len(seq) - 1)]

    def real(self):
        r = self.rng.random()
        if r < 0.15:
            return self.choice(SPECIAL_NUMBERS)
        if r < 0.6:
            return self.rng.choice((-1, 1)) * 10.0 ** self.rng.uniform(-320, 308)
        return self.rng.uniform(-1e3, 1e3)

    def raw_bytes(self, n):
        return bytes(self.rng.getrandbits(8) for _ in range(n))

    def text(self, n):
        alphabet = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_ -.\u03b1\u00e9\"'\\\n\t"
        return "".join(self.rng.choice(alphabet) for _ in range(n))


class DrawChooser:
    def __init__(self, draw):
        self.draw = draw

    def integer(self, lo, hi):
        from hypothesis import strategies as st
        return self.draw(st.integers(lo, hi))

    def choice(self, seq):
        seq = list(seq)
        if not seq:
            raise NoCandidate
        return seq[self.integer(0, len(seq) - 1)]

    def real(self):
        from hypothesis import strategies as st
        return self.draw(st.one_of(st.sampled_from(SPECIAL_NUMBERS), st.floats(allow_nan=True,
                                                                                allow_infinity=True)))

    def raw_bytes(self, n):
        from hypothesis import strategies as st
        return self.draw(st.binary(min_size=n, max_size=n))

    def text(self, n):
        from hypothesis import strategies as st
        return self.draw(st.text(st.characters(exclude_categories=("Cs",)), min_size=n, max_size=n))


SPECIAL_NUMBERS = (math.nan, math.inf, -math.inf, 1e200, -1e200, 1e308, -1e308, 1.7976931348623157e308,
                   10 ** 400, -(10 ** 400), 2 ** 63, 5e-324, -5e-324, 1e-308, 2.2e-308, 1e-200, 0, 0.0, -0.0,
                   -1.0, 1, 1e154, 1e-154, 1e20, -1e20)


# ---------------------------------------------------------------------------
# Mutations
# ---------------------------------------------------------------------------
@dataclasses.dataclass(repr=False)
class Mutant:
    base: str
    ops: list = dataclasses.field(default_factory=list)
    regs: list = dataclasses.field(default_factory=list)    # (keys, condition) each mutation touched
    expect_refusal: list = dataclasses.field(default_factory=list)  # (label, why the file must be refused)
    data: bytes = b""
    toml_ok: bool = True                                    # the text is valid TOML
    scope: set = dataclasses.field(default_factory=set)     # conditions touched (others are unchanged)
    global_: bool = False                                   # a mutation outside [conditions.NAME]
    bom: bool = False
    renamed: dict = dataclasses.field(default_factory=dict)  # condition renamed: {new: old}

    def refuse(self, label, reason):
        self.expect_refusal.append((label, reason))

    def describe(self):
        return f"{self.base}: " + "; ".join(self.ops)

    def __repr__(self):
        return f"<mutant {self.describe()}>"

    def _repr_pretty_(self, p, cycle):  # what hypothesis prints for a failing example
        p.text(repr(self))


def _short(v, n=60):
    s = repr(v)
    return s if len(s) <= n else s[:n] + f"...({len(s)} chars)"


def _typo(ch, name):
    name = str(name)
    kind = ch.integer(0, 7)
    if len(name) < 2 or kind == 0:
        return name + "_x"
    i = ch.integer(0, len(name) - 2)
    if kind == 1:
        return name[:i] + name[i + 1:]
    if kind == 2:
        return name[:i] + name[i + 1] + name[i] + name[i + 2:]
    if kind == 3:
        return name[:i] + name[i] + name[i:]
    if kind == 4:
        return name.swapcase()
    if kind == 5:
        return name.lower() if name != name.lower() else name.upper()
    if kind == 6:
        return name + "2"
    return name[:i] + name[i].swapcase() + name[i + 1:]


def _new_name(ch, old):
    kind = ch.integer(0, 9)
    if kind <= 3:
        return _typo(ch, old)
    return ch.choice([f"{old}_deg", f"{old}_per_deg", "x" * ch.integer(300, 600), f"{old}\nsecond line",
                      f" {old}", "", f"{old}.x", f"{old}\u03b1", ch.text(ch.integer(1, 12))])


def _paths(doc, pred):
    return [p for p, v in walk(doc) if p and pred(p, v)]


def _dict_key_paths(doc):
    return _paths(doc, lambda p, v: isinstance(p[-1], str))


def _is_angle_derivative(path):
    """True for keys the format allows with _per_deg: form-a derivatives per angle or rate, Ch_ derivatives."""
    key = path[-1]
    if not isinstance(key, str):
        return False
    if len(path) >= 3 and path[0] == "conditions" and path[2] == "nondimensional" and len(path) == 4:
        return key not in ("u_derivative", "rates")
    if len(path) == 3 and path[0] == "controls" and key.startswith("Ch_"):
        return True
    return False


def _ambiguous_per_deg(path):
    """Form-a keys that are not per angle (u and throttle derivatives, zero-alpha coefficients)."""
    key = path[-1]
    return key in ("CL0", "CD0", "Cm0", "Ch_mach") or key.endswith(("_u", "_dT"))


# Keys checked against each other: an error caused by one may rightly name another of its group
KEY_GROUPS = (
    {"A", "B", "states", "state_units", "inputs", "input_units"},
    {"V", "V_kt", "mach", "altitude", "qbar", "rho"},
    {"mass", "weight", "g"},
    {"alpha", "alpha_deg"},
    {"gamma", "gamma_deg"},
)


def _register(m, path, *names, cond=True):
    """Record what a mutation touched: an error it causes must name one of ``names`` (if any) and the condition."""
    keys = {str(n) for n in names if n is not None}
    for n in list(keys):
        for grp in KEY_GROUPS:
            if n in grp or n.removesuffix("_per_deg") in grp:
                keys |= grp
    if path and path[0] == "controls" and len(path) >= 2:
        keys.add(f"controls.{path[1]}")  # errors name controls keys by their dotted path
    c = condition_of(path)
    m.regs.append((frozenset(k for k in keys if k), str(c) if c is not None and cond else None))
    if c is not None:
        m.scope.add(str(c))
    elif not (path and path[0] == "controls"):  # [controls] is read at load time only
        m.global_ = True


def op_delete(doc, ch, m):
    path = ch.choice(_dict_key_paths(doc))
    value = get(doc, path)
    del get(doc, path[:-1])[path[-1]]
    if len(path) == 2 and path[0] == "conditions":  # the condition is gone: the error cannot name it
        _register(m, path, "conditions", path[1], cond=False)
    elif isinstance(value, dict):
        _register(m, path)
    else:
        _register(m, path, path[-1])
    return f"delete {pstr(path)}"


def op_rename(doc, ch, m):
    path = ch.choice(_dict_key_paths(doc))
    parent = get(doc, path[:-1])
    new = _new_name(ch, path[-1])
    while new in parent:
        new = new + "_2"
    items = list(parent.items())
    parent.clear()
    for k, v in items:
        parent[new if k == path[-1] else k] = v
    if len(path) == 2 and path[0] == "conditions":  # a valid change: errors must name the new name
        _register(m, ("conditions", new))
        m.renamed[new] = path[-1]
    else:
        _register(m, path, path[-1], new)
    return f"rename {pstr(path)} -> {_short(new)}"


def _retype_value(ch, v):
    if is_number(v):
        return ch.choice(["1.0", "abc", "", True, False, [], [v], [[v]], {}, {"value": v},
                          datetime.date(1979, 5, 27), datetime.time(7, 32), datetime.datetime(1979, 5, 27, 7, 32),
                          "nan", "x" * 300])
    if isinstance(v, str):
        return ch.choice([0, 1.5, -2, True, [], [v], {}, {"x": v}, datetime.date(2000, 1, 1), 10 ** 400])
    if isinstance(v, bool):
        return ch.choice([1, 0.0, "true", [v]])
    if isinstance(v, list):
        opts = [1.0, "list", True, {}, [], ["a"] * max(len(v), 1), [True] * max(len(v), 1), [v]]
        if v and all(isinstance(r, list) for r in v):
            opts += [[x for r in v for x in r], [r[:-1] if i == 0 else r for i, r in enumerate(v)],
                     [[[x] for x in r] for r in v], v[:-1], v + [v[-1]], [r + [0.0] for r in v]]
        return ch.choice(opts)
    if isinstance(v, dict):
        return ch.choice([1.0, "table", True, [], [v], {}])
    return ch.choice([1.0, "x"])


def op_retype(doc, ch, m):
    path = ch.choice(_paths(doc, lambda p, v: True))
    old = get(doc, path)
    new = _retype_value(ch, old)
    put(doc, path, new)
    _register(m, path, leaf_key(path))
    in_matrix = leaf_key(path) in ("A", "B") and "matrix" in path
    if is_number(old) and not is_number(new):
        m.refuse('retype: non-number where a number is expected', f"{type(new).__name__} where a number is expected")
    elif in_matrix and isinstance(old, list) and new != old and (
            _shape(new) != _shape(old) or not all(is_number(v) for p, v in walk(new) if not isinstance(v, list))):
        m.refuse('retype: malformed matrix', "a matrix of the wrong shape or with non-numbers")
    return f"retype {pstr(path)}: {_short(old, 30)} -> {_short(new)}"


def _shape(v):
    if isinstance(v, list):
        return (len(v),) + (_shape(v[0]) if v else ())
    return ()


def op_number(doc, ch, m):
    path = ch.choice(_paths(doc, lambda p, v: is_number(v)))
    old = get(doc, path)
    kind = ch.integer(0, 5)
    if kind <= 2:
        new = ch.choice(SPECIAL_NUMBERS)
    elif kind == 3:
        new = ch.real()
    elif kind == 4:
        new = -old if old else ch.choice((-1.0, 1.0))
    else:
        e = ch.integer(-320, 308)
        try:
            new = float(old) * 10.0 ** e if old else 10.0 ** e
        except OverflowError:  # an earlier mutation made it an integer beyond float range
            new = math.inf
    put(doc, path, new)
    _register(m, path, leaf_key(path))
    if isinstance(new, float) and not math.isfinite(new):
        m.refuse('number: non-finite', "a non-finite number")
    elif isinstance(new, int) and abs(new) > 1.8e308:
        m.refuse('number: integer beyond float range', "an integer too big for a float")
    return f"set {pstr(path)} = {_short(new)} (was {_short(old, 30)})"


def op_huge_int_text(doc, ch, m):
    path = ch.choice(_paths(doc, lambda p, v: is_number(v)))
    digits = ch.choice((400, 5000))
    put(doc, path, Raw("1" + "0" * digits, f"<int of {digits + 1} digits>"))
    _register(m, path, leaf_key(path))
    m.refuse('number: integer beyond float range', "an integer too big for a float")
    return f"set {pstr(path)} = <int of {digits + 1} digits>"


def op_deep(doc, ch, m):
    path = ch.choice(_paths(doc, lambda p, v: not isinstance(v, dict)))
    new = Nested(ch.choice((1000, 1000, 200)), ch.choice(("array", "table")))
    old = get(doc, path)
    put(doc, path, new)
    _register(m, path, leaf_key(path))
    if not isinstance(old, str):  # (a text field may take any value's text)
        m.refuse('deep nesting', "a value nested deeply where a number or list is expected")
    return f"set {pstr(path)} = {new!r}"


def op_long_string(doc, ch, m):
    strs = _paths(doc, lambda p, v: isinstance(v, str))
    path = ch.choice(strs if strs and ch.integer(0, 2) else _paths(doc, lambda p, v: not isinstance(v, dict)))
    new = ch.choice(["y" * ch.integer(300, 5000), ch.text(ch.integer(300, 400)), "\u00e9" * 1000])
    old = get(doc, path)
    put(doc, path, new)
    _register(m, path, leaf_key(path))
    if is_number(old):
        m.refuse('long string where a number is expected', "a string where a number is expected")
    return f"set {pstr(path)} = <string of {len(new)} chars>"


def op_per_deg(doc, ch, m):
    path = ch.choice(_paths(doc, lambda p, v: isinstance(p[-1], str) and not isinstance(v, dict)
                            and not str(p[-1]).endswith("_deg")))
    parent = get(doc, path[:-1])
    new = f"{path[-1]}_per_deg"
    if new in parent:
        return "no-op"
    alongside = ch.integer(0, 2) == 0
    if alongside:
        parent[new] = parent[path[-1]]
        m.refuse('KEY and KEY_per_deg both given', f"'{path[-1]}' and '{new}' both given")
        desc = f"add {pstr(path[:-1] + (new,))} next to {path[-1]}"
    else:
        items = list(parent.items())
        parent.clear()
        for k, v in items:
            parent[new if k == path[-1] else k] = v
        if not _is_angle_derivative(path) and not _ambiguous_per_deg(path):
            m.refuse('_per_deg on a key that is not an angle derivative', f"_per_deg on '{path[-1]}', which is not an angle derivative")
        desc = f"rename {pstr(path)} -> {new}"
    _register(m, path, path[-1], new)
    return desc


def _matrix_paths(doc, key):
    return _paths(doc, lambda p, v: len(p) >= 2 and p[-1] == key and "matrix" in p)


def op_matrix_entry(doc, ch, m):
    mats = [p for p in _matrix_paths(doc, "A") + _matrix_paths(doc, "B")
            if isinstance(get(doc, p), list) and get(doc, p) and isinstance(get(doc, p)[0], list)
            and get(doc, p)[0]]
    if not mats:
        return op_number(doc, ch, m)
    path = ch.choice(mats)
    A = get(doc, path)
    i = ch.integer(0, len(A) - 1)
    j = ch.integer(0, len(A[i]) - 1)
    new = ch.choice([True, False, "1.0", "0", " 2 ", "nan", "inf", "1e400", None])
    if new is None:  # a number, specially chosen
        new = ch.choice(SPECIAL_NUMBERS)
        if isinstance(new, float) and not math.isfinite(new) or isinstance(new, int) and abs(new) > 1.8e308:
            m.refuse('matrix: non-finite entry', "a non-finite number in a matrix")
    else:
        m.refuse('matrix: bool or string entry', f"{new!r} inside a matrix")
    old = A[i][j]
    A[i][j] = new
    _register(m, path, path[-1])
    return f"set {pstr(path)}[{i}][{j}] = {_short(new)} (was {old!r})"


_DIM_OF_STATE = {"u": "speed", "w": "speed", "V": "speed", "v": "speed", "alpha": "angle", "theta": "angle",
                 "gamma": "angle", "beta": "angle", "phi": "angle", "psi": "angle", "q": "rate", "p": "rate",
                 "r": "rate", "x": "length", "h": "length"}
_DIM_OF_UNIT = {"m/s": "speed", "ft/s": "speed", "kt": "speed", "rad": "angle", "deg": "angle",
                "rad/s": "rate", "deg/s": "rate", "m": "length", "ft": "length", "-": "none", "1": "none"}
_DIM_OF_INPUT = {"elevator": "angle", "stabilizer": "angle", "flap": "angle", "aileron": "angle",
                 "rudder": "angle", "throttle": "none"}


def op_units(doc, ch, m):
    which = ch.choice(("state_units", "input_units"))
    paths = [p for p in _matrix_paths(doc, which) if isinstance(get(doc, p), list) and get(doc, p)]
    if not paths:
        return op_retype(doc, ch, m)
    path = ch.choice(paths)
    units = get(doc, path)
    names = get(doc, path[:-1]).get("states" if which == "state_units" else "inputs", [])
    dims = _DIM_OF_STATE if which == "state_units" else _DIM_OF_INPUT
    i = ch.integer(0, len(units) - 1)
    if ch.integer(0, 3) == 0 and len(units) > 1:  # swap two
        j = (i + 1 + ch.integer(0, len(units) - 2)) % len(units)
        units[i], units[j] = units[j], units[i]
        desc = f"swap {pstr(path)}[{i}] and [{j}]"
    else:
        units[i] = ch.choice(list(_DIM_OF_UNIT) + ["furlong/s", "RAD", "", "m / s"])
        desc = f"set {pstr(path)}[{i}] = {units[i]!r}"
    for n, u in zip(names, units):
        if isinstance(n, str) and n in dims and _DIM_OF_UNIT.get(u) != dims[n]:
            m.refuse('state/input unit of the wrong dimension', f"unit {u!r} for {n}")
            break
    _register(m, path, which)
    return desc


def op_states(doc, ch, m):
    paths = [p for p in _matrix_paths(doc, "states") if isinstance(get(doc, p), list) and get(doc, p)]
    if not paths:
        return op_retype(doc, ch, m)
    path = ch.choice(paths)
    st = get(doc, path)
    i = ch.integer(0, len(st) - 1)
    kind = ch.integer(0, 3)
    if kind == 0 and len(st) > 1:
        st[i] = st[(i + 1) % len(st)]
        desc = f"duplicate state in {pstr(path)}: {st}"
    elif kind == 1:
        st[i] = ch.choice(list(_DIM_OF_STATE) + ["delta_e", "Q", ""])
        desc = f"set {pstr(path)}[{i}] = {st[i]!r}"
    elif kind == 2:
        del st[i]
        desc = f"drop {pstr(path)}[{i}]"
        m.refuse('states: fewer than matrix rows', "fewer states than matrix rows")
    else:
        st.append(ch.choice(list(_DIM_OF_STATE)))
        desc = f"append {st[-1]!r} to {pstr(path)}"
        m.refuse('states: more than matrix rows', "more states than matrix rows")
    _register(m, path, "states")
    return desc


def op_add_key(doc, ch, m):
    tables = _paths(doc, lambda p, v: isinstance(v, dict)) + [()]
    path = ch.choice(tables)
    parent = get(doc, path)
    siblings = [k for k in parent if isinstance(k, str)]
    new = _typo(ch, ch.choice(siblings)) if siblings and ch.integer(0, 3) else ch.text(ch.integer(1, 8))
    if new in parent or new in known_keys() or (path and path[-1] in ("conditions", "parts")):
        return "no-op"
    parent[new] = ch.choice([1.0, 0.0, "x", True])
    m.refuse('unknown key added', f"unknown key {new!r}")
    _register(m, path + (new,), new)
    return f"add {pstr(path + (new,))}"


def op_second_form(doc, ch, m):
    conds = [k for k, v in doc.get("conditions", {}).items() if isinstance(v, dict)] \
        if isinstance(doc.get("conditions"), dict) else []
    if not conds:
        return "no-op"
    c = ch.choice(conds)
    cond = doc["conditions"][c]
    have = [f for f in ("nondimensional", "dimensional", "matrix") if f in cond]
    other = [f for f in ("nondimensional", "dimensional", "matrix") if f not in have]
    f = ch.choice(other)
    cond[f] = ch.choice([{}, {"Xu": 1.0}])
    if have:
        m.refuse('two derivative forms', f"two derivative forms ({have[0]}, {f})")
    _register(m, ("conditions", c), f, *have)
    return f"add [conditions.{c}.{f}]"


def op_swap(doc, ch, m):
    nums = _paths(doc, lambda p, v: is_number(v))
    a, b = ch.choice(nums), ch.choice(nums)
    va, vb = get(doc, a), get(doc, b)
    put(doc, a, vb)
    put(doc, b, va)
    _register(m, a, leaf_key(a))
    _register(m, b, leaf_key(b))
    return f"swap {pstr(a)} and {pstr(b)}"


def op_scale_table(doc, ch, m):
    tables = _paths(doc, lambda p, v: isinstance(v, dict) and any(is_number(x) for x in v.values()))
    if not tables:
        return "no-op"
    path = ch.choice(tables)
    e = ch.choice((-300, -150, -30, -8, 8, 30, 150, 300))
    for k, v in get(doc, path).items():
        if is_number(v) and abs(v) < 1.7e308:
            get(doc, path)[k] = float(v) * 10.0 ** e if v else v
            _register(m, path + (k,), k)
    return f"scale every number of {pstr(path)} by 1e{e}"


STRUCTURED_OPS = {
    "delete": op_delete, "rename": op_rename, "retype": op_retype, "number": op_number,
    "huge_int": op_huge_int_text, "deep": op_deep, "long_string": op_long_string, "per_deg": op_per_deg,
    "matrix_entry": op_matrix_entry, "units": op_units, "states": op_states, "add_key": op_add_key,
    "second_form": op_second_form, "swap": op_swap, "scale": op_scale_table,
}
# weights: how often each is drawn (number and retype do most of the work)
OP_WEIGHTS = {"delete": 3, "rename": 3, "retype": 4, "number": 8, "huge_int": 1, "deep": 1, "long_string": 1,
              "per_deg": 2, "matrix_entry": 2, "units": 2, "states": 1, "add_key": 1, "second_form": 1,
              "swap": 1, "scale": 2}
TEXT_WEIGHTS = {"none": 30, "dup_line": 3, "truncate": 3, "random_bytes": 1, "insert_bytes": 2,
                "invalid_utf8": 1, "bom": 1, "crlf": 1, "empty": 1}


def _weighted(ch, weights):
    names = [n for n, w in weights.items() for _ in range(w)]
    return ch.choice(names)


def text_op(text: str, ch, m) -> bytes:
    kind = _weighted(ch, TEXT_WEIGHTS)
    data = text.encode("utf-8")
    if kind == "none":
        return data
    if kind == "dup_line":
        lines = text.split("\n")
        cand = [i for i, ln in enumerate(lines) if re.match(r"^(\[.*\]|[^=#\s][^=]*=)", ln)]
        if not cand:
            return data
        i = ch.choice(cand)
        # a key line is repeated inside its own table; a header anywhere after itself
        lines.insert(i + 1, lines[i])
        m.ops.append(f"text: duplicate line {i + 1} ({_short(lines[i], 40)})")
        m.refuse('duplicate key or table (text)', "a duplicate key or table")
        return "\n".join(lines).encode("utf-8")
    if kind == "truncate":
        k = ch.integer(0, max(len(data) - 1, 0))
        m.ops.append(f"text: truncate to {k} of {len(data)} bytes")
        return data[:k]
    if kind == "random_bytes":
        n = ch.integer(0, 200)
        m.ops.append(f"text: replace with {n} random bytes")
        return ch.raw_bytes(n)
    if kind == "insert_bytes":
        k = ch.integer(0, len(data))
        b = ch.raw_bytes(ch.integer(1, 8))
        m.ops.append(f"text: insert {b!r} at byte {k}")
        return data[:k] + b + data[k:]
    if kind == "invalid_utf8":
        k = ch.integer(0, len(data))
        m.ops.append(f"text: insert b'\\xff\\xfe' at byte {k}")
        m.refuse('not UTF-8', "not UTF-8")
        return data[:k] + b"\xff\xfe" + data[k:]
    if kind == "bom":
        m.ops.append("text: UTF-8 byte-order mark")
        m.bom = True  # a loader may accept it or refuse it
        return b"\xef\xbb\xbf" + data
    if kind == "crlf":
        m.ops.append("text: CRLF line ends")
        return text.replace("\n", "\r\n").encode("utf-8")
    m.ops.append("text: empty file")
    m.refuse('empty file', "an empty file")
    return b""


def make_mutant(ch, base=None) -> Mutant:
    base = base or ch.choice(BASES)
    m = Mutant(base=base)
    doc = base_doc(base)
    if "geometry" not in doc:  # a condition that stops being a matrix makes [geometry] required
        m.regs.append((frozenset({"geometry"}), None))
    for _ in range(ch.choice((1, 1, 1, 1, 2))):
        op = _weighted(ch, OP_WEIGHTS)
        try:
            m.ops.append(STRUCTURED_OPS[op](doc, ch, m))
        except NoCandidate:
            m.ops.append(f"no-op ({op}: nothing left to mutate)")
    n_ops = len(m.ops)
    m.data = text_op(dumps(doc), ch, m)
    if len(m.ops) > n_ops:
        m.global_ = True
        if not m.ops[-1].startswith("text: CRLF"):  # the text no longer says which key was meant
            m.regs = []
    try:
        tomllib.loads(m.data.decode("utf-8"))
    except BaseException:  # noqa: BLE001 - any failure means "not a TOML document"
        m.toml_ok = False
    if not m.toml_ok:  # the loader can only say where the text is wrong, not which key is meant
        m.regs = []
        if not m.expect_refusal and not m.bom:
            m.refuse('not valid TOML', "not valid TOML")
    return m


# ---------------------------------------------------------------------------
# Checks on results
# ---------------------------------------------------------------------------
_IDX = re.compile(r"\[\d+\]")


def nonfinite(obj, path="", allow=None, ctx=(None, None), depth=0):
    """(path, value) of every non-finite float reachable from ``obj``.

    ``allow(owner, field, value)`` accepts documented non-finite values; ``ctx`` is the
    (dataclass name, field) the value sits under.
    """
    allow = allow or (lambda owner, field, value: False)
    out = []
    if depth > 40 or obj is None or isinstance(obj, (bool, str, bytes, int)):
        return out
    if isinstance(obj, (float, np.floating)):
        if not math.isfinite(float(obj)) and not allow(*ctx, float(obj)):
            out.append((path, float(obj)))
        return out
    if isinstance(obj, (complex, np.complexfloating)):
        if not (math.isfinite(obj.real) and math.isfinite(obj.imag)) and not allow(*ctx, complex(obj)):
            out.append((path, complex(obj)))
        return out
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind in "fc":
            if not np.all(np.isfinite(obj)):
                vals = sorted({str(x) for x in obj[~np.isfinite(obj)].ravel()})
                out.append((path, "array with " + ", ".join(vals)))
        elif obj.dtype.kind == "O":
            for i, x in enumerate(obj.ravel()):
                out += nonfinite(x, f"{path}[{i}]", allow, ctx, depth + 1)
        return out
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        owner = type(obj).__name__
        for f in dataclasses.fields(obj):
            out += nonfinite(getattr(obj, f.name), f"{path}.{f.name}", allow, (owner, f.name), depth + 1)
        return out
    if hasattr(obj, "items"):
        for k, v in obj.items():
            out += nonfinite(v, f"{path}.{k}", allow, ctx, depth + 1)
        return out
    if isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            out += nonfinite(v, f"{path}[{i}]", allow, ctx, depth + 1)
    return out


def make_allow(cond):
    """Non-finite values the API documents as meaning 'unknown' or 'unbounded'."""
    V_unknown = cond is not None and not math.isfinite(getattr(cond, "V", math.nan))
    rho_unknown = cond is not None and not math.isfinite(getattr(cond, "rho", math.nan))

    def allow(owner, field, value):
        isnan = isinstance(value, complex) or math.isnan(value)
        if owner == "LinearModel" and field == "V0":
            return isnan and V_unknown
        if owner == "LinearModel" and field == "rho":
            return isnan and rho_unknown
        if owner == "TransferFunction" and field == "dc_gain":
            return not isnan  # inf: a pole at the origin no zero cancels
        if owner == "Criterion" and field in ("value", "margin", "limits"):
            return not isnan  # inf: time to double of a stable mode, an open band
        return False
    return allow


def mode_gaps(table, where):
    """Named modes whose defining numbers are missing (they were non-finite and dropped)."""
    out = []
    for k, m in enumerate(getattr(table, "modes", ()) or ()):
        if len(m.eigenvalues) == 2 and (m.wn is None or m.zeta is None or m.period_s is None):
            out.append((f"{where}.modes[{k}]({m.name}).wn/zeta/period", None))
    return out


def sensitivity_gaps(table):
    out = []
    osc = table.mode.oscillatory
    lam = complex(table.mode.eigenvalue)
    for k, s in enumerate(table.sensitivities):
        if osc and (s.dwn is None or s.dzeta is None):
            out.append((f".sensitivities[{k}]({s.parameter}).dwn/dzeta", None))
        if not osc and lam != 0 and s.dtau is None:
            out.append((f".sensitivities[{k}]({s.parameter}).dtau", None))
    return out


# fields of a loaded condition that are NaN when the file does not give them (form c) or does not need them
_COND_MAY_BE_NAN = {"altitude", "mach", "a", "rho", "Ix", "Iy", "Iz", "Ixz"}
_MATRIX_MAY_BE_NAN = _COND_MAY_BE_NAN | {"V", "qbar", "mass"}


def aircraft_gaps(ac):
    """Non-finite numbers in a loaded Aircraft that the file cannot have meant."""
    out = []
    for f in ("S", "c", "b", "xcg"):
        v = getattr(ac.geometry, f)
        if isinstance(v, float) and math.isinf(v):
            out.append((f"geometry.{f}", v))
    for c in ac.conditions:
        may = _MATRIX_MAY_BE_NAN if c.form == "matrix" else _COND_MAY_BE_NAN
        for f in dataclasses.fields(c):
            v = getattr(c, f.name)
            if isinstance(v, float) and not math.isfinite(v) and (math.isinf(v) or f.name not in may):
                out.append((f"conditions.{c.name}.{f.name}", v))
        for k, v in c.derivatives.items():
            if not math.isfinite(v):
                out.append((f"conditions.{c.name}.derivatives.{k}", v))
        for k, v in c.coefficients.items():
            if math.isinf(v) or (math.isnan(v) and k not in ("CD", "CTx")):
                out.append((f"conditions.{c.name}.coefficients.{k}", v))
        for ax, md in c.matrices.items():
            for name in ("A", "B"):
                M = getattr(md, name)
                if M.size and not np.all(np.isfinite(M)):
                    out.append((f"conditions.{c.name}.matrix.{ax}.{name}", "non-finite entries"))
    return out


# ---------------------------------------------------------------------------
# The pipeline
# ---------------------------------------------------------------------------
PKG_DIR = Path(phugoid.__file__).resolve().parent


def raise_site(exc) -> tuple[str, str]:
    """(src file:line of the deepest phugoid frame, the library frame below it or "")."""
    tb = traceback.extract_tb(exc.__traceback__)
    ours = [f for f in tb if Path(f.filename).resolve().is_relative_to(PKG_DIR)]
    if not ours:
        f = tb[-1] if tb else None
        return (f"{Path(f.filename).name}:{f.lineno}" if f else "?"), ""
    f = ours[-1]
    rel = Path(f.filename).resolve().relative_to(PKG_DIR.parent)
    via = f" (in {Path(tb[-1].filename).name}:{tb[-1].lineno})" if tb[-1] is not f else ""
    return f"src/{rel.as_posix()}:{f.lineno} ({f.name})", via


@dataclasses.dataclass
class Finding:
    kind: str      # crash, nonfinite, message, accepted
    step: str
    exc_type: str
    site: str
    detail: str
    exc: BaseException | None = None

    def group(self):
        return (self.kind, self.exc_type, self.site)

    def __str__(self):
        return f"[{self.kind}] {self.step}: {self.exc_type} at {self.site}: {self.detail}"


def _one_line(s, n=300):
    s = " ".join(str(s).split())
    return s if len(s) <= n else s[:n] + "..."


FAILED = object()


class Run:
    """One pass of the user pipeline over one file."""

    def __init__(self, path: str, mutant: Mutant | None = None, known_refusals=frozenset()):
        self.path = path
        self.mutant = mutant
        self.known = known_refusals
        self.findings: list[Finding] = []
        self.refusals: list[tuple[str, str]] = []  # (step, message with the path as <FILE>)
        self.steps = 0

    def step(self, name, fn, *args, allow=None, gaps=None, **kw):
        self.steps += 1
        try:
            result = fn(*args, **kw)
            repr(result)  # what printing the result runs
            d = result.to_dict() if hasattr(result, "to_dict") else None
        except PhugoidError as exc:
            self._refused(name, exc)
            return FAILED
        except Exception as exc:  # noqa: BLE001 - this is what the test looks for
            site, via = raise_site(exc)
            self.findings.append(Finding("crash", name, type(exc).__name__, site, _one_line(exc) + via, exc))
            return FAILED
        bad = nonfinite(result, "", allow)
        if isinstance(d, dict):
            for k, v in d.items():
                bad += nonfinite(v, f".to_dict()[{k!r}]", allow, (type(result).__name__, k))
        if gaps is not None:
            bad += gaps(result)
        for p, v in bad[:1]:
            where = re.sub(r"^transfer_function\((\w+), [^)]*\)", r"transfer_function(\1)", _stepkind(name))
            self.findings.append(Finding("nonfinite", name, "NaN/inf", _IDX.sub("[i]", f"{where}{p}"),
                                         f"{p} = {v!r}" + (f" (+{len(bad) - 1} more)" if len(bad) > 1 else "")))
        return result

    def _refused(self, step, exc):
        msg = str(exc)
        norm = msg.replace(self.path, "<FILE>")
        self.refusals.append((step, norm))
        for new, old in (self.mutant.renamed.items() if self.mutant else ()):
            norm = norm.replace(f"condition '{new}'", f"condition '{old}'")
        if (_stepkind(step), norm) in self.known:
            return  # the unmutated file is refused the same way: reported by test_unmutated_files
        problems = []
        if "\n" in msg or "\r" in msg:
            problems.append("message is not one line")
        if self.path not in msg:
            problems.append("message does not name the file")
        m = self.mutant
        if m is not None and m.regs:
            key_ok = [not keys or any(_names(msg, k) for k in keys) for keys, _ in m.regs]
            cond_ok = [cond is None or cond in msg for _, cond in m.regs]
            if not any(k and c for k, c in zip(key_ok, cond_ok)):
                keys = sorted({k for ks, _ in m.regs for k in ks})
                conds = sorted({c for _, c in m.regs if c})
                if not any(key_ok):
                    problems.append(f"message names none of the mutated keys ({', '.join(keys[:3])})")
                if not any(cond_ok):
                    problems.append(f"message does not name the condition ({', '.join(conds)})")
                if any(key_ok) and any(cond_ok):
                    problems.append("message names a mutated key or its condition, not both")
        if problems:
            self.findings.append(Finding("message", step, type(exc).__name__, raise_site(exc)[0],
                                         "; ".join(problems) + f": {_one_line(msg, 200)!r}", exc))

    @property
    def loaded(self):
        return not any(s == "load_aircraft" for s, _ in self.refusals) and not any(
            f.step == "load_aircraft" and f.kind == "crash" for f in self.findings)


@lru_cache(maxsize=4096)
def _key_pattern(key):
    return re.compile(r"(?<![A-Za-z0-9_])" + re.escape(key) + r"(?![A-Za-z0-9_])")


def _names(msg, key):
    """True when ``msg`` names ``key`` as a word (so 'g' is not found in 'missing')."""
    return bool(_key_pattern(key).search(msg))


def _stepkind(step):
    """A step's name without the condition (so findings group across conditions)."""
    return re.sub(r"condition '[^']*' ", "", step)


def run_pipeline(path: str, mutant: Mutant | None = None, known_refusals=frozenset()) -> Run:
    run = Run(path, mutant, known_refusals)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        ac = run.step("load_aircraft", phugoid.load_aircraft, path, allow=lambda *a: True)
        if ac is FAILED:
            return run
        for p, v in aircraft_gaps(ac):
            run.findings.append(Finding("nonfinite", "load_aircraft", "NaN/inf", f"Aircraft.{p.split('.')[-1]}",
                                        f"{p} = {v!r} accepted"))
        for k, cond in enumerate(ac.conditions):
            # conditions a mutation did not touch are the unmutated file's (test_unmutated_files);
            # a mutation of [controls] only (read at load) runs the first condition
            if mutant is None or mutant.global_ or cond.name in mutant.scope or (not mutant.scope and k == 0):
                _run_condition(run, ac, cond)
    if mutant is not None and mutant.expect_refusal and run.loaded:
        label, reason = mutant.expect_refusal[0]
        run.findings.append(Finding("accepted", "load_aircraft", "no error", label, f"loaded although {reason}"))
    return run


def _run_condition(run, ac, cond):
    c = cond.name
    allow = make_allow(cond)
    tables = {}
    for axes in AXES:
        build = phugoid.longitudinal_model if axes == "longitudinal" else phugoid.lateral_model
        base_model = None
        for form in FORMS[axes]:
            model = run.step(f"condition '{c}' {axes}_model(form={form})", build, ac, c, form=form, allow=allow)
            if model is FAILED:
                if form == FORMS[axes][0] and axes not in cond.axes_available:
                    break  # the file has no data for this axis: refused (message checked), skip the axis
                continue
            table = run.step(f"condition '{c}' find_modes({axes}, {form})", phugoid.find_modes, model, allow=allow,
                             gaps=lambda t, w=form: mode_gaps(t, w))
            if form == FORMS[axes][0]:
                base_model = model
                if table is not FAILED:
                    tables[axes] = table
        if base_model is None:
            continue
        run.step(f"condition '{c}' approximations({axes})", phugoid.approximations, ac, c, axes=axes, allow=allow,
                 gaps=lambda t: mode_gaps(t.exact, ".exact"))
        outputs = list(base_model.states)
        if axes == "longitudinal" and math.isfinite(base_model.V0) and base_model.V0 > 0:
            outputs.append("n_z")
        for inp in tuple(base_model.inputs) + WIND[axes]:
            for out in outputs:
                run.step(f"condition '{c}' transfer_function({axes}, {out}/{inp})", phugoid.transfer_function,
                         base_model, output=out, input=inp, allow=allow)
        ce = run.step(f"condition '{c}' characteristic_equation({axes})", characteristic_equation, ac, c, axes,
                      base_model, allow=allow)
        if ce is not FAILED and not nonfinite(ce.coefficients):  # (non-finite ones are reported already)
            run.step(f"condition '{c}' routh_hurwitz({axes})", routh_hurwitz, ce.coefficients, allow=allow)
        if axes in tables:
            for mode in SENS_MODES[axes]:
                if tables[axes].get(mode) is not None:
                    run.step(f"condition '{c}' mode_sensitivities({mode})", phugoid.mode_sensitivities, ac, c, mode,
                             allow=allow, gaps=sensitivity_gaps)
    if not tables:
        return
    n_alpha = None
    if "longitudinal" in tables:
        n_alpha = run.step(f"condition '{c}' n_alpha", phugoid.n_alpha, ac, c, allow=allow)
        n_alpha = None if n_alpha is FAILED else n_alpha
    run.step(f"condition '{c}' evaluate_modes", evaluate_modes, *tables.values(),
             aircraft_class=ac.aircraft_class or "I", category=cond.category or ac.category or "B",
             n_alpha=n_alpha, allow=allow)
    # controls-free and aeroelastic analyses of the files with a [controls] table
    if getattr(ac, "controls", None) is not None:
        for free in (("elevator",), ("rudder",), ("rudder", "aileron")):
            if all(f in ac.controls.surfaces for f in free):
                m = run.step(f"condition '{c}' controls_free_model({'+'.join(free)})", phugoid.controls_free_model,
                             ac, c, free=free, allow=allow)
                if m is not FAILED:
                    run.step(f"condition '{c}' find_modes(free {'+'.join(free)})", phugoid.find_modes, m,
                             allow=allow, gaps=lambda t: mode_gaps(t, "free"))
        if ac.controls.aeroelastic is not None and ac.controls.aeroelastic.state == "rigid":
            el = run.step(f"condition '{c}' elastic_aircraft", phugoid.elastic_aircraft, ac, conditions=c,
                          allow=allow)
            if el is not FAILED and "longitudinal" in cond.axes_available:
                run.step(f"condition '{c}' longitudinal_model(elastic)", phugoid.longitudinal_model, el, c,
                         allow=allow)


@lru_cache(maxsize=None)
def baseline(base: str) -> Run:
    """The pipeline on the unmutated base file (written the way mutants are)."""
    with tempfile.TemporaryDirectory(prefix="phugoid-fuzz-") as d:
        p = Path(d) / f"{base}.toml"
        p.write_text(dumps(base_doc(base)), encoding="utf-8")
        return run_pipeline(str(p))


def known_refusals(base: str) -> frozenset:
    return frozenset((_stepkind(s), msg) for s, msg in baseline(base).refusals)


def fuzz_one(mutant: Mutant, directory: Path) -> Run:
    p = directory / "fuzz.toml"
    p.write_bytes(mutant.data)
    return run_pipeline(str(p), mutant, known_refusals(mutant.base))


# ---------------------------------------------------------------------------
# The tests
# ---------------------------------------------------------------------------
try:
    import pytest
    from hypothesis import HealthCheck, Phase, given, settings
    from hypothesis import strategies as st
except ImportError:  # the driver below needs neither
    pytest = None

if pytest is not None:
    EXAMPLES = int(os.environ.get("PHUGOID_FUZZ_EXAMPLES", "0") or 0)
    DEFAULT_EXAMPLES = 100  # 0.1-0.2 s each: about 25 s with the five baselines

    @st.composite
    def mutants(draw):
        return make_mutant(DrawChooser(draw))

    @pytest.mark.parametrize("base", BASES)
    def test_unmutated_files(base):
        """The files the fuzzer starts from run the whole pipeline cleanly."""
        run = baseline(base)
        assert not run.findings, "\n".join(map(str, run.findings))
        assert run.steps > 10

    def test_derived_files_match_builtin(tmp_path):
        """The 747 written in the [dimensional] and [matrix] forms has the built-in 747's eigenvalues."""
        ref = phugoid.load_aircraft("boeing747")
        for base in ("b747dim", "b747mat"):
            p = tmp_path / f"{base}.toml"
            p.write_text(dumps(base_doc(base)), encoding="utf-8")
            ac = phugoid.load_aircraft(str(p))
            for c in ref.conditions:
                for build, form in ((phugoid.longitudinal_model, "napolitano"), (phugoid.lateral_model, "beta")):
                    e0 = np.sort_complex(np.linalg.eigvals(build(ref, c.name, form=form).A))
                    e1 = np.sort_complex(np.linalg.eigvals(build(ac, c.name, form=form).A))
                    np.testing.assert_allclose(e1, e0, rtol=1e-12, err_msg=f"{base} {c.name} {form}")

    def test_writer_round_trip():
        """The TOML writer reproduces the documents it is given (the mutations rely on it)."""
        for base in BASES:
            assert tomllib.loads(dumps(base_doc(base))) == base_doc(base)

    @settings(max_examples=EXAMPLES or DEFAULT_EXAMPLES, deadline=None, derandomize=True, database=None,
              phases=(Phase.explicit, Phase.generate), print_blob=False,
              suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                     HealthCheck.data_too_large])
    @given(mutant=mutants())
    def test_fuzz_files(tmp_path, mutant):
        """A mutated aircraft file gives finite results or one clean PhugoidError naming file and key."""
        run = fuzz_one(mutant, tmp_path)
        if run.findings:
            first = next((f.exc for f in run.findings if f.exc is not None and f.kind == "crash"), None)
            msg = (f"mutation {mutant.describe()}\n"
                   + "\n".join(f"  {f}" for f in run.findings[:12])
                   + (f"\n  ... {len(run.findings) - 12} more" if len(run.findings) > 12 else ""))
            raise AssertionError(msg) from first


# ---------------------------------------------------------------------------
# Standalone driver: N random mutations, a summary grouped by exception type and raise site
# ---------------------------------------------------------------------------
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("-n", type=int, default=1000, help="number of mutated files (default 1000)")
    ap.add_argument("--random-state", type=int, default=1, help="state of the random-number generator")
    ap.add_argument("--base", choices=BASES, help="mutate only this file")
    ap.add_argument("--examples", type=int, default=2, help="example mutations shown per group")
    args = ap.parse_args(argv)

    rng = random.Random(args.random_state)
    ch = RandomChooser(rng)
    t0 = time.perf_counter()
    groups = defaultdict(list)
    n_clean = n_refused = n_bad = 0
    for base in BASES:
        seen = set()
        for f in baseline(base).findings:
            if f.group() not in seen:
                seen.add(f.group())
                groups[f.group()].append((f"{base} (unmutated)", f))
    with tempfile.TemporaryDirectory(prefix="phugoid-fuzz-") as d:
        for i in range(args.n):
            m = make_mutant(ch, args.base)
            run = fuzz_one(m, Path(d))
            if run.findings:
                n_bad += 1
                seen = set()
                for f in run.findings:
                    if f.group() not in seen:
                        seen.add(f.group())
                        groups[f.group()].append((m.describe(), f))
            elif run.refusals:
                n_refused += 1
            else:
                n_clean += 1
    dt = time.perf_counter() - t0
    print(f"{args.n} mutated files (random state {args.random_state}) in {dt:.0f} s: {n_clean} ran clean, "
          f"{n_refused} refused cleanly (PhugoidError, one line, naming the file and key), "
          f"{n_bad} with failures; {len(groups)} distinct (kind, exception, site)")
    order = {"crash": 0, "nonfinite": 1, "accepted": 2, "message": 3}
    for (kind, exc, site), items in sorted(groups.items(), key=lambda kv: (order.get(kv[0][0], 9), -len(kv[1]))):
        print(f"\n{len(items):5d}  {kind:9s} {exc}  at {site}")
        for desc, f in sorted(items, key=lambda x: len(x[0]))[:args.examples]:
            print(f"         e.g. {_one_line(desc, 160)}")
            print(f"              -> {f.step}: {_one_line(f.detail, 200)}")
    return 1 if n_bad else 0


if __name__ == "__main__":
    sys.exit(main())
