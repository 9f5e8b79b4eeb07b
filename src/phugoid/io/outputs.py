"""Output files: every file a command writes is checked before the work starts, then all are written or none.

A command that writes a CSV and a figure must not leave a new CSV beside a
figure that failed, and must not replace the user's files by anything but a
finished output.  :class:`OutputFiles` does it in three steps:

1. :meth:`OutputFiles.add` checks each path at once (before any computation):
   not a directory, an existing parent directory, a file name the file system
   accepts, a known figure format where one is needed, not one of the
   command's input files, and not a device, FIFO or socket; it then creates
   an empty temporary file beside the target, so that a directory that cannot
   be written (``/proc``, a read-only mount) is reported here too.
2. The command writes each output into the temporary file that :meth:`OutputFiles.add` returned.
3. :meth:`OutputFiles.commit` renames every temporary file over its target;
   :meth:`OutputFiles.discard` (or leaving the ``with`` block on an error)
   removes them and leaves the targets untouched.

An existing regular file named as an output is replaced (the user named it);
a symbolic link is followed, so its target is replaced and the link stays.
Every refusal is a one-line :class:`~phugoid.errors.DataError` naming the
option and the path.
"""
from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path

from phugoid.errors import DataError

__all__ = ["FIGURE_FORMATS", "OutputFiles", "check_output", "same_file"]

#: file-name extensions matplotlib can save without extra packages
FIGURE_FORMATS = ("png", "pdf", "svg", "svgz", "eps", "ps", "jpg", "jpeg", "tif", "tiff", "webp", "pgf", "raw",
                  "rgba")


def same_file(a: Path, b: Path) -> bool:
    """Whether ``a`` and ``b`` name the same file (after following links)."""
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
    except OSError:
        pass
    return a.resolve() == b.resolve()


def check_output(path, *, flag: str = "--out", protect=(), formats=None) -> Path:
    """The file to write for output ``path`` (a link's target), or a DataError saying why not.

    Parameters
    ----------
    path : str or path-like
        The output as the user gave it.
    flag : str
        The option that named it, for messages (``--out``, ``--plot``).
    protect : sequence of (str, path-like)
        ``(what, path)`` of the command's inputs, which are never written.
    formats : sequence of str, optional
        Allowed file-name extensions (without the dot), e.g. :data:`FIGURE_FORMATS`.
    """
    try:
        return _check_output(path, flag=flag, protect=protect, formats=formats)
    except OSError as exc:
        raise DataError(f"{flag} '{os.fspath(path)[:60]}': {exc.strerror or exc}") from None


def _check_output(path, *, flag, protect, formats) -> Path:
    text = os.fspath(path)
    if not text.strip():
        raise DataError(f"{flag}: empty file name")
    p = Path(text)
    if len(os.fsencode(p.name)) > 255:
        raise DataError(f"{flag} '{text[:40]}...': the file name is {len(os.fsencode(p.name))} bytes long; "
                        f"file systems allow 255")
    if text.endswith(("/", os.sep)) or p.is_dir():
        raise DataError(f"{flag} '{text}' is a directory; give a file name")
    if formats is not None:
        ext = p.suffix.lower().lstrip(".")
        if ext not in formats:
            raise DataError(f"{flag} '{text}': unknown file type '{p.suffix or '(none)'}'; "
                            f"expected one of {', '.join('.' + f for f in formats)}")
    target = Path(os.path.realpath(p)) if p.is_symlink() else p
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise DataError(f"{flag} '{text}': the directory '{parent}' does not exist")
    if target.exists():
        mode = target.stat().st_mode
        if not stat.S_ISREG(mode):
            raise DataError(f"{flag} '{text}' is not a regular file (a device, FIFO or socket); refusing to "
                            f"replace it")
    for what, q in protect:
        if q and Path(q).exists() and same_file(target, Path(q)):
            raise DataError(f"{flag} '{text}' is the {what}; refusing to overwrite an input file, choose "
                            f"another output name")
    return target


class OutputFiles:
    """The output files of one command, written together or not at all (module notes).

    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> with OutputFiles() as out:
    ...     tmp = out.add(d / "a.csv")
    ...     _ = tmp.write_text("t_s\\n0\\n")
    ...     out.commit()
    >>> (d / "a.csv").read_text()
    't_s\\n0\\n'
    """

    def __init__(self, protect=()):
        self._protect = tuple(protect)
        self._staged: list[tuple[Path, Path, str]] = []

    def __enter__(self) -> "OutputFiles":
        return self

    def __exit__(self, *exc) -> None:
        self.discard()

    def add(self, path, *, flag: str = "--out", formats=None) -> Path:
        """Check ``path`` (:func:`check_output`) and return the temporary file to write it into."""
        target = check_output(path, flag=flag, protect=self._protect, formats=formats)
        for t, _, f in self._staged:
            if same_file(t, target):
                raise DataError(f"{f} and {flag} name the same file '{os.fspath(path)}'")
        parent = target.parent if str(target.parent) else Path(".")
        try:
            fd, tmp = tempfile.mkstemp(prefix=f".{target.name[:80]}.", suffix=".part" + target.suffix, dir=parent)
        except OSError as exc:
            raise DataError(f"{flag} '{os.fspath(path)}': cannot write in '{parent}' "
                            f"({exc.strerror or exc})") from None
        os.close(fd)
        self._staged.append((target, Path(tmp), flag))
        return Path(tmp)

    def commit(self) -> None:
        """Rename every temporary file over its target (the targets keep their permissions)."""
        for target, tmp, flag in self._staged:
            try:
                if target.exists():
                    os.chmod(tmp, stat.S_IMODE(target.stat().st_mode))
                else:
                    umask = os.umask(0)
                    os.umask(umask)
                    os.chmod(tmp, 0o666 & ~umask)
                os.replace(tmp, target)
            except OSError as exc:
                raise DataError(f"{flag} '{target}': cannot write ({exc.strerror or exc})") from None
        self._staged = []

    def discard(self) -> None:
        """Remove the temporary files; the targets stay as they were."""
        for _, tmp, _ in self._staged:
            try:
                tmp.unlink()
            except OSError:
                pass
        self._staged = []
