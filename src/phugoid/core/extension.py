"""Loading the optional compiled extension modules (built by ``pip install`` where a C compiler is present).

Set the environment variable ``PHUGOID_NO_COMPILED=1`` to ignore them (the tests use it to check the
pure-Python and numpy paths, which give the same results).
"""
from __future__ import annotations

import importlib
import os


def switched_off() -> bool:
    """Whether ``PHUGOID_NO_COMPILED`` asks for the uncompiled paths."""
    return os.environ.get("PHUGOID_NO_COMPILED", "") not in ("", "0")


def load(name: str):
    """The extension module ``name`` (e.g. ``"phugoid.core._cmatrices"``), or None where it is not built."""
    try:
        return importlib.import_module(name)
    except ImportError:                    # pragma: no cover - no compiler at install
        return None
