"""Entry point of the ``phugoid`` console script."""
from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from phugoid.errors import PhugoidError
from phugoid.cli import commands as _commands


def _command_modules():
    mods = []
    for info in sorted(pkgutil.iter_modules(_commands.__path__), key=lambda i: i.name):
        if info.name.startswith("_"):
            continue
        mod = importlib.import_module(f"{_commands.__name__}.{info.name}")
        if hasattr(mod, "NAME") and hasattr(mod, "run"):
            mods.append(mod)
    return mods


def build_parser() -> argparse.ArgumentParser:
    from phugoid import __version__

    parser = argparse.ArgumentParser(
        prog="phugoid",
        description="Aircraft flight dynamics and dynamic stability.",
    )
    parser.add_argument("--version", action="version", version=f"phugoid {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod in _command_modules():
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=getattr(mod, "DESCRIPTION", mod.HELP))
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except PhugoidError as exc:
        msg = " ".join(str(exc).split())
        print(f"phugoid: error: {msg}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. `phugoid modes ... | head`
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
