"""Entry point of the ``phugoid`` console script."""
from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys
import warnings

from phugoid.errors import PhugoidError, PhugoidWarning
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


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line: ``phugoid CMD: error: ... (see --help)``."""

    def error(self, message):
        msg = " ".join(str(message).split())
        self.exit(2, f"{self.prog}: error: {msg} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    from phugoid import __version__

    parser = _Parser(
        prog="phugoid",
        description="Aircraft flight dynamics and dynamic stability.",
    )
    parser.add_argument("--version", action="version", version=f"phugoid {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for mod in _command_modules():
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=getattr(mod, "DESCRIPTION", mod.HELP))
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """phugoid's own warnings as one line on stderr; others as Python shows them."""
    if issubclass(category, PhugoidWarning):
        print(f"phugoid: warning: {' '.join(str(message).split())}", file=sys.stderr)
    else:
        _PYTHON_SHOWWARNING(message, category, filename, lineno, file, line)


_PYTHON_SHOWWARNING = warnings.showwarning


def main(argv: list[str] | None = None) -> int:
    warnings.showwarning = _show_warning
    warnings.filterwarnings("once", category=PhugoidWarning)   # each message once per command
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
    except BrokenPipeError:  # e.g. `phugoid modes ... | head`: the reader has what it wanted
        try:  # no second error when Python flushes stdout at exit
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except OSError:
            pass
        return 0
    except KeyboardInterrupt:
        print("phugoid: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - a defect in phugoid: one line, not a traceback
        if os.environ.get("PHUGOID_DEBUG"):
            raise
        where = exc.__traceback__
        while where is not None and where.tb_next is not None:
            where = where.tb_next
        at = f" at {os.path.basename(where.tb_frame.f_code.co_filename)}:{where.tb_lineno}" if where else ""
        msg = " ".join(str(exc).split())[:300]
        print(f"phugoid: internal error: {type(exc).__name__}: {msg}{at}; this is a bug in phugoid, please "
              f"report it (PHUGOID_DEBUG=1 shows the traceback)", file=sys.stderr)
        return 70


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
