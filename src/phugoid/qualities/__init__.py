"""Flying-qualities specifications, one module per criterion group.

* :mod:`~phugoid.qualities.mil_f_8785c`: MIL-F-8785C (1980) limits, read
  from ``phugoid/data/mil_f_8785c.toml`` (with the MIL-HDBK-1797 CAP form as
  an option), and the class and category names;
* :mod:`~phugoid.qualities.longitudinal`: phugoid and short period (CAP);
* :mod:`~phugoid.qualities.lateral`: dutch roll, roll mode, spiral;
* :mod:`~phugoid.qualities.evaluation`: every mode of one flight condition;
* :mod:`~phugoid.qualities.criteria`: the result objects and the grading rule.

A new criterion goes in the module of its axis; a new specification (e.g.
MIL-STD-1797A) gets its own limits module beside ``mil_f_8785c``. Inputs are
plain numbers (SI, radians); results are frozen :class:`Criterion` /
:class:`QualityReport` objects whose ``to_dict()`` is JSON-ready. See
``docs/flying-qualities.md`` for what is checked, the sign of margins and what
was verified against the specification's text.
"""
from __future__ import annotations

from phugoid.qualities.criteria import (  # noqa: F401
    Criterion,
    QualityReport,
    format_band,
    format_level,
)
from phugoid.qualities.evaluation import evaluate, evaluate_modes  # noqa: F401
from phugoid.qualities.lateral import dutch_roll, roll_mode, spiral  # noqa: F401
from phugoid.qualities.longitudinal import phugoid, short_period  # noqa: F401
from phugoid.qualities.mil_f_8785c import (  # noqa: F401
    MODES,
    SPECIFICATION,
    limits,
    normalize_category,
    normalize_class,
)

__all__ = [
    "MODES", "SPECIFICATION", "Criterion", "QualityReport", "dutch_roll", "evaluate",
    "evaluate_modes", "format_band", "format_level", "limits", "normalize_category",
    "normalize_class", "phugoid", "roll_mode", "short_period", "spiral",
]
