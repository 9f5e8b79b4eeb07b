"""Helpers shared by the command modules."""
from __future__ import annotations

import argparse
import json
import math

from phugoid.errors import PhugoidError


def finite_float(text: str) -> float:
    """argparse type: a finite number (``nan``, ``inf`` and overflowing literals are refused)."""
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got '{text}'") from None
    if not math.isfinite(x):
        raise argparse.ArgumentTypeError(f"expected a finite number, got '{text}'")
    return x


def add_aircraft_args(p, *, all_flag=True):
    p.add_argument("aircraft", metavar="AIRCRAFT", help="built-in aircraft name (see `phugoid list`) or path to a .toml file")
    p.add_argument("--condition", "-c", metavar="NAME", help="flight condition name")
    if all_flag:
        p.add_argument("--all", action="store_true", help="every condition of the aircraft")


def selected_conditions(aircraft, args):
    if getattr(args, "all", False):
        if args.condition:
            raise PhugoidError("give --condition NAME or --all, not both")
        return list(aircraft.conditions)
    return [aircraft.condition(args.condition)]


def _clean(o):
    if isinstance(o, float):
        return o if math.isfinite(o) else None
    if isinstance(o, dict):
        return {k: _clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_clean(v) for v in o]
    return o


def dumps(obj) -> str:
    return json.dumps(_clean(obj), indent=2)


def save_figure(fig, path, *, fmt=None):
    """Save a matplotlib figure to ``path`` (a temporary file of :class:`phugoid.io.outputs.OutputFiles`).

    The figures of :mod:`phugoid.plotting` are made without pyplot, so there
    is nothing to close (and pyplot, with its backend, is not imported).
    """
    try:
        fig.savefig(path, dpi=110, format=fmt)
    except OSError as exc:
        raise PhugoidError(f"cannot write {path}: {exc.strerror or exc}") from None
    except ValueError as exc:
        raise PhugoidError(f"cannot save figure {path}: {exc}") from None


def figure_format(path) -> str:
    """The figure format named by the extension of ``path`` (``png``, ``pdf`` ...)."""
    import os

    return os.path.splitext(os.fspath(path))[1].lstrip(".").lower()
