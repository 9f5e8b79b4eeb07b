"""Flying-qualities specifications, one module per specification.

Currently :mod:`phugoid.qualities.mil_f_8785c` (MIL-F-8785C, 1980, with the
MIL-HDBK-1797 CAP form as an option). Inputs are plain numbers (SI, radians);
results are frozen :class:`Criterion` / :class:`QualityReport` objects whose
``to_dict()`` is JSON-ready. See ``docs/flying-qualities.md`` for what is
checked, the sign of margins and what was verified against the
specification's text.
"""
from __future__ import annotations

from phugoid.qualities.mil_f_8785c import (  # noqa: F401
    MODES,
    SPECIFICATION,
    Criterion,
    QualityReport,
    dutch_roll,
    evaluate,
    evaluate_modes,
    limits,
    normalize_category,
    normalize_class,
    phugoid,
    roll_mode,
    short_period,
    spiral,
)

__all__ = [
    "MODES", "SPECIFICATION", "Criterion", "QualityReport", "dutch_roll", "evaluate",
    "evaluate_modes", "limits", "normalize_category", "normalize_class", "phugoid",
    "roll_mode", "short_period", "spiral",
]
