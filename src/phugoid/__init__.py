"""phugoid: aircraft flight dynamics and dynamic stability.

>>> import phugoid
>>> ac = phugoid.load_aircraft("boeing747")
>>> lon = phugoid.longitudinal_model(ac, "cruise_high")
>>> modes = phugoid.find_modes(lon)
>>> round(modes["short_period"].wn, 3)
1.322
"""
from __future__ import annotations

from phugoid._version import __version__  # noqa: E402,F401

from phugoid.errors import PhugoidError, DataError, ModelError, TrimError  # noqa: E402,F401
from phugoid.aircraft import Aircraft, FlightCondition, Geometry  # noqa: E402,F401
from phugoid.linear.model import LinearModel  # noqa: E402,F401
from phugoid.io.aircraft_toml import load_aircraft, builtin_names  # noqa: E402,F401
from phugoid.linear.forms import longitudinal_model, lateral_model, dimensional_derivatives, n_alpha  # noqa: E402,F401
from phugoid.linear.modes import Mode, ModeTable, find_modes  # noqa: E402,F401

# The rest of the public API is imported on first use, so that `import phugoid` and the CLI
# start fast (scipy.optimize, scipy.integrate and the report stack load only when needed).
# Each name maps to the module that defines it; no submodule of `phugoid` is named like a
# public function, so `phugoid.trim` is the function.
_LAZY = {
    # linear models and their analysis (phugoid.linear)
    "vary_condition": "phugoid.linear.conditions",
    "approximations": "phugoid.linear.approx",
    "approximations_from_model": "phugoid.linear.approx",
    "transfer_function": "phugoid.linear.transfer",
    "transfer_functions": "phugoid.linear.transfer",
    "characteristic_equation": "phugoid.linear.transfer",
    "condition_characteristic_equation": "phugoid.linear.transfer",
    "steady_state": "phugoid.linear.steady",
    "TransferFunction": "phugoid.linear.transfer",
    "routh_hurwitz": "phugoid.core.routh",
    "mode_sensitivities": "phugoid.linear.sensitivity",
    "simulate_linear": "phugoid.linear.response",
    "initial_condition_responses": "phugoid.linear.response",
    "TimeHistory": "phugoid.linear.timehistory",
    "controls_free_model": "phugoid.linear.controls_free",
    "free_longitudinal_model": "phugoid.linear.controls_free",
    "free_lateral_model": "phugoid.linear.controls_free",
    "elastic_aircraft": "phugoid.linear.aeroelastic",
    "rigid_aircraft": "phugoid.linear.aeroelastic",
    # frequency domain and feedback (phugoid.linear, phugoid.qualities)
    "frequency_response": "phugoid.linear.frequency",
    "margins": "phugoid.linear.frequency",
    "FrequencyResponse": "phugoid.linear.frequency",
    "close_loop": "phugoid.linear.feedback",
    "root_locus": "phugoid.linear.feedback",
    "RootLocus": "phugoid.linear.feedback",
    "pitch_bandwidth": "phugoid.qualities.bandwidth",
    "grade_bandwidth": "phugoid.qualities.bandwidth",
    # atmospheric turbulence (MIL-F-8785C 3.7 Dryden)
    "gust_model": "phugoid.linear.gust",
    "gust_covariance": "phugoid.linear.gust",
    "gust_histories": "phugoid.linear.gust",
    "turbulence_inputs": "phugoid.linear.gust",
    "GustModel": "phugoid.linear.gust",
    "GustCovariance": "phugoid.linear.gust",
    # nonlinear model, trim, linearisation, simulation (phugoid.nonlinear)
    "NonlinearModel": "phugoid.nonlinear.model",
    "nonlinear_model": "phugoid.nonlinear.model",
    "TrimPoint": "phugoid.nonlinear.trim_point",
    "trim": "phugoid.nonlinear.trim",
    "trim_batch": "phugoid.nonlinear.grid",
    "trim_grid": "phugoid.nonlinear.grid",
    "linearize": "phugoid.nonlinear.linearize",
    "linearize_batch": "phugoid.nonlinear.linearize",
    "simulate_nonlinear": "phugoid.nonlinear.simulate",
    # envelopes and parameter studies (phugoid.envelope)
    "sweep": "phugoid.envelope.sweep",
    "SweepResult": "phugoid.envelope.result",
    "parameter_study": "phugoid.envelope.study",
    "sweep_grid": "phugoid.envelope.parallel_sweep",
    "run_tasks": "phugoid.envelope.executor",
    "open_executor": "phugoid.envelope.executor",
    "chunk_seeds": "phugoid.envelope.executor",
    "TaskFailure": "phugoid.envelope.executor",
    "monte_carlo": "phugoid.envelope.uncertainty",
    "uncertainty_envelope": "phugoid.envelope.uncertainty",
    "UncertaintyResult": "phugoid.envelope.uncertainty_result",
    # flying qualities (phugoid.qualities)
    "evaluate_modes": "phugoid.qualities",
    "QualityReport": "phugoid.qualities",
    "levels_batch": "phugoid.qualities.batch",
    # other programs' aircraft (phugoid.interop, phugoid.envelope)
    "from_jsbsim": "phugoid.interop.jsbsim",
    "jsbsim_linearization": "phugoid.interop.jsbsim",
    "jsbsim_envelope": "phugoid.envelope.jsbsim_envelope",
    "from_avl": "phugoid.interop.avl",
    "avl_eigenvalues": "phugoid.interop.avl",
    "read_avl_stability": "phugoid.interop.avl_st",
    "aircraft_from_avl_stability": "phugoid.interop.avl_st",
    "AVLStability": "phugoid.interop.avl_st",
    "fg_trajectory": "phugoid.interop.flightgear",
    "FGTrajectory": "phugoid.interop.flightgear",
    "history_from_csv": "phugoid.interop.flightgear",
    "avl_study": "phugoid.envelope.avl_study",
    "AVLGeometry": "phugoid.envelope.avl_study",
    # reports (phugoid.report)
    "build_report": "phugoid.report",
    "write_report": "phugoid.report",
}

__all__ = [
    "__version__", "PhugoidError", "DataError", "ModelError", "TrimError",
    "Aircraft", "FlightCondition", "Geometry", "LinearModel", "load_aircraft", "builtin_names",
    "longitudinal_model", "lateral_model", "dimensional_derivatives", "n_alpha",
    "Mode", "ModeTable", "find_modes", *_LAZY,
]


def __getattr__(name):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'phugoid' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
