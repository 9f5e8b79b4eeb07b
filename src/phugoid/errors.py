"""One error family for phugoid.

Every error raised on purpose by phugoid is a :class:`PhugoidError`.  The
command line prints ``phugoid: error: <message>`` on one line and exits with
status 2; it never shows a traceback for these.
"""
from __future__ import annotations


_LINE_BREAKS = frozenset("\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029")  # where str.splitlines splits


def one_line(text) -> str:
    """``text`` as printed in a one-line message: its line breaks escaped (``\\n``), the rest as it is."""
    s = str(text)
    if _LINE_BREAKS.isdisjoint(s):
        return s
    return "".join(c.encode("unicode_escape").decode("ascii") if c in _LINE_BREAKS else c for c in s)


class PhugoidError(Exception):
    """Base class of every error phugoid raises on purpose.

    ``source`` (file or aircraft name), ``condition`` and ``key``, where given, lead the message:
    ``plane.toml, condition 'cruise', key 'Cm_alpha': expected a number``.
    """

    def __init__(self, message: str = "", *, source: str | None = None,
                 condition: str | None = None, key: str | None = None):
        where = []
        if source:
            where.append(one_line(source))
        if condition:
            where.append(f"condition '{one_line(condition)}'")
        if key:
            where.append(f"key '{one_line(key)}'")
        prefix = ", ".join(where)
        super().__init__(f"{prefix}: {message}" if prefix else message)
        self.message = message
        self.source = source
        self.condition = condition
        self.key = key

    def located(self, *, source: str | None = None, condition: str | None = None):
        """The same error with the file and condition named, unless it names them already."""
        if self.source or not source:
            return self
        msg = getattr(self, "message", str(self))
        if str(source) in msg:          # the message names the file already
            return self
        if condition and msg.startswith(f"condition '{condition}': "):
            msg = msg[len(f"condition '{condition}': "):]
        elif condition and f"condition '{condition}'" in msg:
            condition = None
        new = type(self).__new__(type(self))
        PhugoidError.__init__(new, msg, source=source, condition=condition, key=self.key)
        new.__dict__.update({k: v for k, v in self.__dict__.items()
                             if k not in ("source", "condition", "key", "message")})
        return new


class DataError(PhugoidError, ValueError):
    """An aircraft file, or data passed in from Python, is wrong.

    The message names the file, the condition and the key, and says what is
    expected.
    """


class UnknownAircraftError(DataError):
    """A built-in aircraft name or file path that does not exist."""


class UnknownConditionError(DataError):
    """A flight-condition name the aircraft does not have."""


class ModelError(PhugoidError):
    """A model cannot be built or analysed as asked (e.g. missing axis data)."""


class TrimError(PhugoidError):
    """A trim that did not converge; carries the residual and closest point."""

    def __init__(self, message: str = "", *, residual=None, point=None, **where):
        super().__init__(message, **where)
        self.residual = residual
        self.point = point


class PhugoidWarning(UserWarning):
    """Base class of phugoid's warnings: data that work but look wrong (a thrust law far from any
    engine's, a trim above the throttle limit).  The command line prints each as one line,
    ``phugoid: warning: ...``."""
