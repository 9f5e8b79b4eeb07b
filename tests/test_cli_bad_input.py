"""Help and bad command lines through the installed ``phugoid`` entry point (issue 10, item 3).

Each bad command line runs the installed console script (``phugoid`` next to
``sys.executable``) in a scratch directory of its own, with ``MPLBACKEND=Agg`` and a 60 s
timeout, and must keep the command-line contract:

* exit 0 or 2 (2 whenever the command line is refused), never a traceback;
* stderr holds at most one error line, starting with ``phugoid`` or ``error``; any other
  line is a ``phugoid: note:`` or ``phugoid: warning:`` (a leaked Python warning is a
  defect too); exit 2 always comes with its error line;
* a command that exits 0 prints no ``nan``/``inf`` token and writes none into a CSV, JSON
  or Markdown file; ``--format json`` output is strict JSON;
* a command that fails leaves its directory as it was: a file named by ``--out`` still
  holds ``OLD`` and no partial output appears (one command writes its outputs only after
  every one of them can be made);
* a command that succeeds writes what it was asked to, leaves its input files alone and
  keeps a symlink named by ``--out`` a symlink.

Speed: a fresh interpreter spends most of a second importing numpy, scipy and
matplotlib, which would make ~300 command lines take minutes.  So the cases run in a
small runner process that imports those libraries once and forks one child per case;
the child runs the installed entry-point script itself (``runpy.run_path``), with its
own working directory, stdin, stdout and stderr, and reports the exit status the
interpreter would.  Set ``PHUGOID_CLI_TEST_SUBPROCESS=1`` to run every case as a fresh
process instead (slower, same checks).  The help test and the closed-pipe test always
use fresh processes.  A case that crashes is re-run with ``PHUGOID_DEBUG=1`` and its
failure names the innermost ``phugoid`` frame of the traceback.
"""
from __future__ import annotations

import concurrent.futures
import dataclasses
import json
import os
import pathlib
import re
import subprocess
import sys
import time

import pytest

EXE = pathlib.Path(sys.executable).with_name("phugoid")
TIMEOUT = 60
WORKERS = 2
ENV = {**os.environ, "MPLBACKEND": "Agg", "COLUMNS": "100", "PYTHONIOENCODING": "utf-8",
       "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
for _k in ("PYTHONWARNINGS", "PHUGOID_DEBUG"):
    ENV.pop(_k, None)
FORK = hasattr(os, "fork") and not os.environ.get("PHUGOID_CLI_TEST_SUBPROCESS")

#: Every sub-command of ``phugoid``; ``test_table_covers_every_subcommand`` keeps it complete.
SUBCOMMANDS = ("approx", "bode", "explore", "gust", "import", "linearize", "list", "locus", "modes", "plot",
               "qualities", "replay", "report", "routh", "sensitivity", "simulate", "study", "sweep", "tf", "trim",
               "uncertainty")

#: A non-finite number as printed by Python, numpy or json ("nan", "-inf", "NaN", "Infinity").
NONFINITE = re.compile(r"(?<![\w.])[-+]?(nan|inf|infinity)(?![\w])", re.IGNORECASE)
LONG = "x" * 300  # one path component longer than NAME_MAX (255)


# --------------------------------------------------------------------------------------------
# the table


@dataclasses.dataclass(frozen=True)
class Case:
    id: str
    argv: tuple
    must_fail: bool = False  # exit 0 would be wrong (unknown name, unusable file, impossible number)
    old: tuple = ()          # files pre-filled with b"OLD" before the run


CASES: list[Case] = []


def case(id, *argv, must_fail=False, old=()):
    CASES.append(Case(id, tuple(str(a) for a in argv), must_fail, tuple(old)))


B747 = ("boeing747", "-c", "cruise_high")
B747_FILE = ("b747.toml", "-c", "cruise_high")  # a copy of the built-in file in the scratch dir
SIM = ("simulate", *B747, "--input", "step", "--amplitude-deg", "1", "--t-end", "2")
SIM_LAT = ("simulate", *B747, "--axes", "lateral", "--control", "rudder", "--input", "doublet",
           "--amplitude-deg", "1", "--t-end", "2")
STUDY = ("study", *B747)
TRIM = ("trim", *B747)
LIN = ("linearize", *B747)
REPORT = ("report", *B747, "--no-envelope")
PLOT = ("plot", "poles", *B747)

# --- every command that reads an aircraft: (words before AIRCRAFT, options after it) --------
AIRCRAFT_COMMANDS = {
    "modes": (("modes",), ()),
    "approx": (("approx",), ()),
    "tf": (("tf",), ()),
    "routh": (("routh",), ()),
    "sensitivity": (("sensitivity",), ()),
    "study": (("study",), ("--vary", "airspeed=200:260:30")),
    "trim": (("trim",), ()),
    "linearize": (("linearize",), ()),
    "simulate": (("simulate",), ("--input", "step", "--amplitude-deg", "1", "--t-end", "2", "--out", "s.csv")),
    "plot": (("plot", "poles"), ("--out", "p.png")),
    "qualities": (("qualities",), ()),
    "report": (("report",), ("--out", "r.html", "--no-envelope")),
}
_EXTRA_AIRCRAFT = [  # one more bad aircraft argument per command, in turn
    ("empty-aircraft-name", ("",)), ("empty-file", ("empty.toml",)), ("binary-file", ("garbage.toml",)),
    ("truncated-file", ("truncated.toml", "-c", "cruise_high")), ("condition-missing", ("boeing747",)),
    ("dot-toml-directory", ("adir.toml", "-c", "cruise_high")),
]
for _n, (_cmd, (_pre, _post)) in enumerate(AIRCRAFT_COMMANDS.items()):
    case(f"{_cmd}-unknown-aircraft", *_pre, "nosuch", *_post, must_fail=True)
    case(f"{_cmd}-unknown-condition", *_pre, "boeing747", "-c", "nosuch", *_post, must_fail=True)
    case(f"{_cmd}-missing-file", *_pre, "missing.toml", *_post, must_fail=True)
    case(f"{_cmd}-file-is-directory", *_pre, "adir", *_post, must_fail=True)
    _id, _words = _EXTRA_AIRCRAFT[_n % len(_EXTRA_AIRCRAFT)]
    case(f"{_cmd}-{_id}", *_pre, *_words, *_post, must_fail=_id != "condition-missing")

# --- list and the top level -----------------------------------------------------------------
case("list-unknown-format", "list", "--format", "xml", must_fail=True)
case("list-extra-argument", "list", "boeing747", must_fail=True)
case("list-json", "list", "--format", "json")
case("unknown-subcommand", "nosuch", must_fail=True)
case("unknown-global-option", "--nosuch", must_fail=True)

# --- modes ----------------------------------------------------------------------------------
case("modes-unknown-axes", "modes", *B747, "--axes", "vertical", must_fail=True)
case("modes-unknown-format", "modes", *B747, "--format", "xml", must_fail=True)
case("modes-unknown-lon-form", "modes", *B747, "--lon-form", "nosuch", must_fail=True)
case("modes-unknown-lat-form", "modes", *B747, "--lat-form", "nosuch", must_fail=True)
case("modes-matrix-form-without-matrix", "modes", *B747, "--lon-form", "matrix")
case("modes-unknown-free-surface", "modes", *B747, "--free", "flap", must_fail=True)
case("modes-free-without-controls-data", "modes", *B747, "--free", "elevator")
case("modes-free-elevator-lateral-axes", "modes", *B747, "--free", "elevator", "--axes", "lateral",
     must_fail=True)
case("modes-elastic-without-data", "modes", *B747, "--elastic")
case("modes-all-and-condition", "modes", *B747, "--all", must_fail=True)
case("modes-matrix-aircraft-lateral", "modes", "bizjet", "--axes", "lateral", must_fail=True)
case("modes-all-csv", "modes", "xv5a", "--all", "--format", "csv")
case("modes-all-json", "modes", "boeing747", "--all", "--format", "json")

# --- approx, tf, routh ----------------------------------------------------------------------
case("approx-unknown-axes", "approx", *B747, "--axes", "vertical", must_fail=True)
case("approx-unknown-theta1", "approx", *B747, "--theta1", "beta", must_fail=True)
case("approx-theta1-alpha-json", "approx", *B747, "--theta1", "alpha", "--format", "json")
case("approx-lateral-json", "approx", *B747, "--axes", "lateral", "--format", "json")
case("approx-matrix-aircraft-lateral", "approx", "bizjet", "--axes", "lateral", must_fail=True)
case("bode-unknown-output", "bode", *B747, "--output", "nosuch", "--input", "elevator", must_fail=True)
case("bode-bandwidth-needs-theta", "bode", *B747, "--output", "q", "--input", "elevator", "--bandwidth", "A",
     must_fail=True)
case("bode-margins-bandwidth-plot", "bode", *B747, "--output", "theta", "--input", "elevator", "--loop-gain", "1",
     "--delay-s", "0.1", "--bandwidth", "A", "--plot", "b.png", "--format", "json")
case("locus-bad-loop", "locus", *B747, "--loop", "q", must_fail=True)
case("locus-bad-gains", "locus", *B747, "--loop", "q:elevator", "--gains", "5:0", must_fail=True)
case("locus-yaw-damper-plot", "locus", *B747, "--loop", "r:rudder", "--gains", "0:5", "--washout-s", "1",
     "--plot", "l.png")
case("tf-unknown-output", "tf", *B747, "--output", "nosuch", must_fail=True)
case("tf-unknown-input", "tf", *B747, "--input", "nosuch", must_fail=True)
case("tf-output-of-other-axes", "tf", *B747, "--axes", "lateral", "--output", "alpha", "--input", "rudder",
     must_fail=True)
case("tf-cramer-lateral", "tf", *B747, "--axes", "lateral", "--cramer", must_fail=True)
case("tf-unknown-axes", "tf", *B747, "--axes", "vertical", must_fail=True)
case("tf-wind-input", "tf", *B747, "--output", "n_z", "--input", "wind_alpha")
case("tf-matrix-aircraft-json", "tf", "bizjet", "-c", "cruise", "--format", "json")
case("gust-unknown-intensity", "gust", *B747, "--intensity", "extreme", must_fail=True)
case("gust-no-altitude", "gust", "bizjet", "-c", "cruise", must_fail=True)
case("gust-unknown-axes", "gust", *B747, "--axes", "vertical", must_fail=True)
case("gust-psd-plot-bad-format", "gust", *B747, "--psd-plot", "p.xyz", must_fail=True)
case("gust-json", "gust", *B747, "--format", "json")
case("simulate-turbulence-unknown", "simulate", *B747, "--turbulence", "extreme", must_fail=True)
case("simulate-seed-without-turbulence", *SIM, "--seed", "1", must_fail=True)
case("simulate-seed-negative", "simulate", *B747, "--turbulence", "light", "--seed", "-1", must_fail=True)
case("simulate-seed-not-int", "simulate", *B747, "--turbulence", "light", "--seed", "1.5", must_fail=True)
case("simulate-turbulence-no-altitude", "simulate", "bizjet", "-c", "cruise", "--turbulence", "light", must_fail=True)
case("simulate-turbulence", "simulate", *B747, "--turbulence", "moderate", "--seed", "1", "--t-end", "2", "--out", "s.csv")
case("simulate-turbulence-nonlinear", "simulate", *B747, "--turbulence", "light", "--seed", "1", "--t-end", "2",
     "--nonlinear", "--out", "s.csv")
IMP = ("import", "jsbsim", "c172x", "--altitude-ft", "5000", "--speed-kts", "100", "--out", "x.toml")
case("import-unknown-source", "import", "avl", *IMP[2:], must_fail=True)
case("import-unknown-aircraft", "import", "jsbsim", "nosuch", *IMP[3:], must_fail=True)
case("import-nan-speed", *IMP[:6], "nan", *IMP[7:], must_fail=True)
case("import-existing-out", *IMP, must_fail=True, old=("x.toml",))
case("tf-lateral-json", "tf", *B747, "--axes", "lateral", "--format", "json")
case("routh-unknown-axes", "routh", *B747, "--axes", "vertical", must_fail=True)
case("routh-matrix-aircraft-lateral", "routh", "bizjet", "--axes", "lateral", must_fail=True)
case("routh-lateral-json", "routh", *B747, "--axes", "lateral", "--format", "json")
case("routh-unknown-theta1", "routh", *B747, "--theta1", "nosuch", must_fail=True)

# --- sensitivity ----------------------------------------------------------------------------
case("sensitivity-unknown-mode", "sensitivity", *B747, "--mode", "nosuch", must_fail=True)
case("sensitivity-unknown-by", "sensitivity", *B747, "--by", "nosuch", must_fail=True)
case("sensitivity-unknown-kind", "sensitivity", *B747, "--kind", "nosuch", must_fail=True)
case("sensitivity-top-zero", "sensitivity", *B747, "--top", "0", must_fail=True)
case("sensitivity-top-not-integer", "sensitivity", *B747, "--top", "1.5", must_fail=True)
case("sensitivity-top-huge", "sensitivity", *B747, "--top", "10" * 40)
case("sensitivity-lateral-mode-matrix-aircraft", "sensitivity", "bizjet", "--mode", "dutch_roll",
     must_fail=True)
case("sensitivity-by-tau-of-pair", "sensitivity", *B747, "--mode", "short_period", "--by", "tau")
case("sensitivity-check-json", "sensitivity", *B747, "--mode", "roll", "--check", "--kind", "matrix",
     "--format", "json")

# --- study: (id, --vary, must fail) ---------------------------------------------------------
for _id, _vary, _fail in [
    ("zero-to-inf", "airspeed=0:inf:1", True), ("nan-start", "airspeed=nan:300:10", True),
    ("inf-stop", "airspeed=100:inf:10", True), ("zero-step", "airspeed=100:300:0", True),
    ("reversed", "airspeed=300:100:10", True), ("too-many-points", "airspeed=100:300:1e-9", True),
    ("huge-range", "airspeed=0:1e308:1", True), ("tiny-speed", "airspeed=1e-300,2e-300", True),
    ("zero-speed", "airspeed=0,100", True), ("negative-speed", "airspeed=-200,200", True),
    ("huge-speed", "airspeed=1e308", True), ("list-with-nan", "airspeed=200,nan", True),
    ("huge-mach", "mach=1e200", True), ("zero-mach", "mach=0", True), ("tiny-mach", "mach=1e-308", True),
    ("negative-altitude", "altitude=-1e6", True), ("huge-altitude-ft", "altitude_ft=1e20", True),
    ("zero-mass", "mass=0", True), ("tiny-mass", "mass=5e-324", True), ("mass-pct-minus-100", "mass_pct=-100", True),
    ("zero-inertia", "Iyy=0", True), ("huge-inertia", "Iyy=1e200", False),
    ("negative-inertia-pct", "Iyy_pct=-200", True), ("xcg-nan", "xcg=nan", True), ("xcg-huge", "xcg=1e300", False),
    ("derivative-huge", "Cm_alpha=-1e200", False), ("derivative-inf", "Cm_alpha=-inf", True),
    ("unknown-parameter", "nosuch=1:2:1", True), ("no-equals", "airspeed", True),
    ("units-in-value", "airspeed=200kt", True),
]:
    case(f"study-vary-{_id}", *STUDY, "--vary", _vary, must_fail=_fail)
AVL_GEO = str(pathlib.Path(__file__).parent / "data" / "avl" / "wingtail.avl")
case("study-avl-unknown-surface", "study", AVL_GEO, "--alpha-deg", "3", "--vary", "avl:area@Canard=0.8,1.2",
     must_fail=True)
case("study-avl-parameter-not-avl-aircraft", *STUDY, "--vary", "avl:xcg=0.2,0.3", must_fail=True)
case("study-vary2-nan", *STUDY, "--vary", "airspeed=200:260:30", "--vary2", "altitude=nan", must_fail=True)
# explore and sweep: only failing cases (a successful explore would serve until stopped)
case("explore-unknown-aircraft", "explore", "nosuch", "--no-browser", must_fail=True)
case("explore-bad-port", "explore", *B747, "--port", "70000", "--no-browser", must_fail=True)
case("uncertainty-zero-samples", "uncertainty", *B747, "--samples", "0", must_fail=True)
case("uncertainty-negative-sigma", "uncertainty", *B747, "--sigma-pct", "-5", must_fail=True)
case("sweep-zero-step", "sweep", "xv5a", "--mach", "0.3:0.9:0", "--altitude-ft", "0", "--out", "e.nc", must_fail=True)
case("sweep-no-altitude", "sweep", "xv5a", "--mach", "0.5", "--out", "e.nc", must_fail=True)
case("sweep-negative-workers", "sweep", "xv5a", "--mach", "0.5", "--altitude-ft", "0", "--workers", "-1",
     "--out", "e.nc", must_fail=True)
case("study-vary2-same-parameter", *STUDY, "--vary", "airspeed=200:260:30", "--vary2", "airspeed=210,220")
case("study-unknown-hold", *STUDY, "--vary", "altitude=10000,12000", "--hold", "nosuch", must_fail=True)
case("study-missing-vary", *STUDY, must_fail=True)
case("study-unknown-axes", *STUDY, "--vary", "airspeed=200:260:30", "--axes", "vertical", must_fail=True)
for _id, _plot in [("unknown-extension", "x.xyz"), ("proc", "/proc/x.png"), ("no-dir", "nodir/p.png"),
                   ("long-name", LONG + ".png"), ("directory", "adir")]:
    case(f"study-plot-{_id}", *STUDY, "--vary", "airspeed=200:260:30", "--plot", _plot, must_fail=True)
case("study-plot-aircraft-file", "study", *B747_FILE, "--vary", "airspeed=200:260:30", "--plot", "b747.toml",
     must_fail=True)
case("study-plot-with-vary2", *STUDY, "--vary", "airspeed=200:260:30", "--vary2", "altitude=12000,12500",
     "--plot", "p.png")
case("study-json-lateral", *STUDY, "--vary", "airspeed=200:260:30", "--axes", "lateral", "--format", "json")

# --- trim and linearize: (id, options, must fail) -------------------------------------------
_TRIM_BAD = [
    ("gamma-nan", ("--gamma-deg", "nan"), True), ("gamma-inf", ("--gamma-deg", "inf"), True),
    ("gamma-minus-inf", ("--gamma-deg=-inf",), True), ("gamma-huge", ("--gamma-deg", "1e308"), True),
    ("gamma-beyond-vertical", ("--gamma-deg", "120"), True), ("gamma-90", ("--gamma-deg", "90"), False),
    ("turn-nan", ("--turn-rate-degps", "nan"), True), ("turn-inf", ("--turn-rate-degps", "inf"), True),
    ("turn-huge", ("--turn-rate-degps", "1e308"), True), ("turn-100", ("--turn-rate-degps", "100"), False),
    ("speed-tiny", ("--speed", "1e-300"), True), ("speed-zero", ("--speed", "0"), True),
    ("speed-negative", ("--speed", "-250"), True), ("speed-nan", ("--speed", "nan"), True),
    ("speed-inf", ("--speed", "inf"), True), ("speed-huge", ("--speed", "1e308"), True),
    ("speed-tiny-imperial", ("--speed", "1e-300", "--units", "imperial"), True),
    ("altitude-nan", ("--altitude", "nan"), True), ("altitude-inf", ("--altitude", "inf"), True),
    ("altitude-huge", ("--altitude", "1e308"), True), ("altitude-negative", ("--altitude=-1e6",), True),
    ("altitude-space", ("--altitude", "1e6"), True), ("unknown-units", ("--units", "furlongs"), True),
    ("unknown-reference", ("--reference", "nosuch"), True),
]
for _id, _opts, _fail in _TRIM_BAD:
    case(f"trim-{_id}", *TRIM, *_opts, must_fail=_fail)
for _id, _opts, _fail in _TRIM_BAD[::4]:
    case(f"linearize-{_id}", *LIN, *_opts, must_fail=_fail)
case("trim-matrix-aircraft", "trim", "bizjet", "-c", "cruise", must_fail=True)
case("trim-turn-json", *TRIM, "--turn-rate-degps", "3", "--format", "json")
case("trim-reference-zero-json", *TRIM, "--reference", "zero", "--format", "json")
case("linearize-unknown-form", *LIN, "--form", "nosuch", must_fail=True)
case("linearize-unknown-method", *LIN, "--method", "nosuch", must_fail=True)
case("linearize-analytical-body", *LIN, "--method", "analytical", "--form", "body")
case("linearize-full-turn-json", *LIN, "--form", "full", "--turn-rate-degps", "5", "--format", "json")
case("linearize-matrix-aircraft", "linearize", "bizjet", "-c", "cruise", must_fail=True)

# --- simulate: numbers (id, options, must fail); the CSV goes to s.csv ---------------------
for _id, _opts, _fail in [
    ("x0-alpha-nan", ("--x0", "alpha=nan"), True), ("x0-alpha-inf", ("--x0", "alpha=inf"), True),
    ("x0-alpha-huge", ("--x0", "alpha=1e308"), False), ("x0-unknown-state", ("--x0", "nosuch=1"), True),
    ("x0-no-equals", ("--x0", "alpha"), True),
    ("nz-x-nan", ("--nz-x", "nan"), True), ("nz-x-huge", ("--nz-x", "1e308"), False),
    ("amplitude-deg-huge", ("--amplitude-deg", "1e308"), False),
    ("amplitude-deg-nan", ("--amplitude-deg", "nan"), True),
    ("amplitude-deg-tiny", ("--amplitude-deg", "5e-324"), False),
    ("t-end-negative", ("--t-end", "-1"), True), ("t-end-zero", ("--t-end", "0"), True),
    ("t-end-nan", ("--t-end", "nan"), True), ("t-end-huge", ("--t-end", "1e308"), True),
    ("dt-zero", ("--dt", "0"), True), ("dt-negative", ("--dt", "-0.1"), True),
    ("dt-tiny", ("--dt", "1e-300"), True), ("dt-larger-than-t-end", ("--dt", "10"), True),
    ("start-minus-huge", ("--start=-1e308",), False), ("width-nan", ("--width", "nan"), True),
]:
    _t = () if "--t-end" in _opts else ("--t-end", "2")
    case(f"simulate-{_id}", *SIM[:-2], *_t, *_opts, "--out", "s.csv", must_fail=_fail)
for _id, _opts, _fail in [
    ("pulse-width-zero", ("--input", "pulse", "--width", "0"), False),
    ("doublet-width-inf", ("--input", "doublet", "--width", "inf"), True),
    ("chirp-f0-nan", ("--input", "chirp", "--f0-hz", "nan"), True),
    ("chirp-f1-huge", ("--input", "chirp", "--f1-hz", "1e308"), False),
    ("ramp-duration-zero", ("--input", "ramp", "--duration", "0"), False),
]:
    case(f"simulate-{_id}", "simulate", *B747, "--t-end", "2", "--amplitude-deg", "1", *_opts, "--out", "s.csv",
         must_fail=_fail)
case("simulate-unknown-shape", "simulate", *B747, "--input", "sawtooth", "--amplitude-deg", "1", must_fail=True)
case("simulate-missing-amplitude", "simulate", *B747, "--input", "step", must_fail=True)
case("simulate-wind-amplitude-inf", "simulate", *B747, "--control", "u_wind", "--input", "step",
     "--amplitude", "inf", "--t-end", "2", "--out", "s.csv", must_fail=True)
case("simulate-wind-imperial-huge", "simulate", *B747, "--control", "w_wind", "--input", "step",
     "--amplitude", "1e308", "--units", "imperial", "--t-end", "2", "--out", "s.csv")
case("simulate-lateral-x0-nan", *SIM_LAT, "--x0", "beta=nan", "--out", "s.csv", must_fail=True)
case("simulate-lateral-amplitude-huge", *SIM_LAT, "--amplitude-deg", "1e308", "--out", "s.csv")

# --- simulate: names and combinations -------------------------------------------------------
case("simulate-nothing-to-simulate", "simulate", *B747, must_fail=True)
case("simulate-two-sources", *SIM, "--input-csv", "input.csv", must_fail=True)
case("simulate-unknown-control", *SIM, "--control", "nosuch", must_fail=True)
case("simulate-lateral-control-longitudinal-axes", *SIM, "--control", "rudder", "--axes", "longitudinal",
     must_fail=True)
case("simulate-unknown-maneuver", "simulate", *B747, "--maneuver", "nosuch", must_fail=True)
case("simulate-unknown-form", *SIM, "--form", "nosuch", must_fail=True)
case("simulate-lateral-form-longitudinal-axes", *SIM, "--form", "beta", must_fail=True)
case("simulate-unknown-method", *SIM, "--nonlinear", "--method", "Euler", must_fail=True)
case("simulate-nonlinear-lateral", *SIM_LAT, "--nonlinear", must_fail=True)
case("simulate-nonlinear-matrix-aircraft", "simulate", "bizjet", "-c", "cruise", "--input", "step",
     "--amplitude-deg", "1", "--t-end", "2", "--nonlinear", must_fail=True)
case("simulate-nonlinear-x0-nan", *SIM, "--nonlinear", "--x0", "alpha=nan", "--out", "s.csv", must_fail=True)
case("simulate-nonlinear-amplitude-90", "simulate", *B747, "--input", "step", "--amplitude-deg", "90",
     "--t-end", "5", "--nonlinear", "--out", "s.csv")
case("simulate-nonlinear-x0-speed-huge", *SIM, "--nonlinear", "--x0", "u=1e308", "--out", "s.csv")
case("simulate-nonlinear-rk4-dt-huge", *SIM, "--nonlinear", "--method", "RK4", "--dt", "1.5", "--out", "s.csv")

# --- simulate: input CSV files (id, file, options, must fail) -------------------------------
for _id, _file, _opts in [
    ("missing", "missing.csv", ()), ("directory", "adir", ()), ("empty", "empty.toml", ()),
    ("header-only", "header.csv", ()), ("nan-value", "nan.csv", ()),
    ("inf-value", "inf.csv", ()), ("time-not-increasing", "backwards.csv", ()), ("words", "words.csv", ()),
    ("unknown-column", "input.csv", ("--csv-column", "nosuch")),
    ("unknown-unit", "input.csv", ("--csv-unit", "furlongs")), ("unknown-channel", "channel.csv", ()),
]:
    case(f"simulate-input-csv-{_id}", "simulate", *B747, "--input-csv", _file, "--t-end", "2", *_opts,
         "--out", "s.csv", must_fail=True)
case("simulate-input-csv-good", "simulate", *B747, "--input-csv", "input.csv", "--t-end", "2", "--out", "s.csv")

# --- simulate: outputs ----------------------------------------------------------------------
for _id, _opts in [
    ("out-proc", ("--out", "/proc/x.csv")), ("out-no-dir", ("--out", "nodir/s.csv")),
    ("out-long-name", ("--out", LONG + ".csv")), ("out-directory", ("--out", "adir")),
    ("plot-unknown-extension", ("--plot", "x.xyz")), ("plot-no-dir", ("--plot", "nodir/p.png")),
    ("plot-directory", ("--plot", "adir")), ("out-and-plot-same-file", ("--out", "same.png", "--plot", "same.png")),
    ("stdout-and-bad-plot", ("--out", "-", "--plot", "x.xyz")),
]:
    case(f"simulate-{_id}", *SIM, *_opts, must_fail=True)
case("simulate-out-input-csv", "simulate", *B747, "--t-end", "2", "--input-csv", "input.csv", "--out", "input.csv",
     must_fail=True)
case("simulate-out-aircraft-file", "simulate", *B747_FILE, "--input", "step", "--amplitude-deg", "1",
     "--t-end", "2", "--out", "b747.toml", must_fail=True)
for _id, _opts in [
    ("unknown-extension", ("--plot", "x.xyz")), ("no-dir", ("--plot", "nodir/p.png")),
    ("proc", ("--plot", "/proc/x.png")), ("long-name", ("--plot", LONG + ".png")),
    ("directory", ("--plot", "adir")),
]:
    case(f"simulate-keeps-old-out-plot-{_id}", *SIM, "--out", "old.csv", *_opts, must_fail=True,
         old=("old.csv",))
case("simulate-keeps-old-out-bad-x0", *SIM, "--x0", "alpha=nan", "--out", "old.csv", must_fail=True,
     old=("old.csv",))
case("simulate-keeps-old-plot-bad-out", *SIM, "--out", "nodir/s.csv", "--plot", "old.png", must_fail=True,
     old=("old.png",))
case("simulate-overwrites-old-out", *SIM, "--out", "old.csv", old=("old.csv",))
case("simulate-out-symlink", *SIM, "--out", "link.csv")
case("simulate-stdout-csv", *SIM, "--out", "-")
case("simulate-imperial-plot-svg", *SIM, "--units", "imperial", "--out", "s.csv", "--plot", "s.svg")

# --- plot -----------------------------------------------------------------------------------
case("plot-unknown-kind", "plot", "bode", *B747, "--out", "p.png", must_fail=True)
case("plot-missing-out", "plot", "poles", *B747, must_fail=True)
for _id, _out in [("unknown-extension", "x.xyz"), ("proc", "/proc/x.png"), ("no-dir", "nodir/p.png"),
                  ("long-name", LONG + ".png"), ("directory", "adir")]:
    case(f"plot-out-{_id}", *PLOT, "--out", _out, must_fail=True)
case("plot-out-aircraft-file", "plot", "poles", *B747_FILE, "--out", "b747.toml", must_fail=True)
case("plot-keeps-old-out", "plot", "shapes", "bizjet", "--axes", "lateral", "--out", "old.png", must_fail=True,
     old=("old.png",))
case("plot-keeps-old-all-and-condition", *PLOT, "--all", "--out", "old.png", must_fail=True, old=("old.png",))
case("plot-shapes-all-no-dir", "plot", "shapes", "boeing747", "--all", "--out", "nodir/s.png", must_fail=True)
case("plot-shapes-lateral-dpi-72", "plot", "shapes", *B747, "--axes", "lateral", "--out", "p.png", "--dpi", "72")
for _dpi in ("0", "601", "abc", "nan", "1.5", ""):
    case(f"plot-keeps-old-dpi-{_dpi or 'empty'}", *PLOT, "--out", "old.png", "--dpi", _dpi, must_fail=True,
         old=("old.png",))
case("simulate-keeps-old-plot-dpi-0", *SIM, "--out", "s.csv", "--plot", "old.png", "--dpi", "0", must_fail=True,
     old=("old.png",))
case("study-dpi-huge", *STUDY, "--vary", "airspeed=200:260:30", "--plot", "p.png", "--dpi", "100000", must_fail=True)
case("bode-dpi-nan", "bode", *B747, "--output", "q", "--input", "elevator", "--plot", "b.png", "--dpi", "nan",
     must_fail=True)
case("locus-dpi-text", "locus", *B747, "--loop", "q:elevator", "--plot", "l.png", "--dpi", "high", must_fail=True)
case("gust-keeps-old-dpi-negative", "gust", *B747, "--psd-plot", "old.png", "--dpi", "-5", must_fail=True,
     old=("old.png",))
case("plot-unknown-lon-form", *PLOT, "--lon-form", "nosuch", "--out", "p.png", must_fail=True)
case("plot-matrix-aircraft-lateral", "plot", "poles", "bizjet", "--axes", "lateral", "--out", "p.png",
     must_fail=True)
case("plot-shapes-lateral-pdf", "plot", "shapes", *B747, "--axes", "lateral", "--out", "p.pdf")

# --- qualities ------------------------------------------------------------------------------
case("qualities-unknown-class", "qualities", *B747, "--class", "V", must_fail=True)
case("qualities-unknown-category", "qualities", *B747, "--category", "D", must_fail=True)
case("qualities-unknown-cap-form", "qualities", *B747, "--cap-form", "nosuch", must_fail=True)
case("qualities-unknown-format", "qualities", *B747, "--format", "xml", must_fail=True)
case("qualities-class-iv-combat-json", "qualities", *B747, "--class", "IV", "--flight-phase", "CO",
     "--format", "json")
case("qualities-matrix-aircraft-json", "qualities", "bizjet", "--class", "II-L", "--category", "B",
     "--format", "json")
case("qualities-cap-1797-json", "qualities", "xv5a", "-c", "m08_sl", "--cap-form", "1797", "--format", "json")

# --- report ---------------------------------------------------------------------------------
for _id, _out in [("proc", "/proc/r.html"), ("no-dir", "nodir/r.html"), ("long-name", LONG + ".html"),
                  ("directory", "adir"), ("aircraft-file", "b747.toml")]:
    case(f"report-out-{_id}", "report", *B747_FILE, "--no-envelope", "--out", _out, must_fail=True)
FG = ("simulate", "boeing747", "-c", "cruise_low", "--maneuver", "b747-study-3")
case("replay-missing-csv", "replay", "missing.csv", "-a", "boeing747", "-c", "cruise_low", "--flightgear-file", "o.bin",
     must_fail=True)
case("replay-nothing-to-do", "replay", "r.csv", "-a", "boeing747", "-c", "cruise_low", must_fail=True)
case("simulate-flightgear-not-numeric-host", *FG, "--flightgear", "udp://example.org:5502", must_fail=True)
case("simulate-flightgear-both-outputs", *FG, "--flightgear", "udp://127.0.0.1:5502", "--flightgear-file", "o.bin",
     must_fail=True)
case("simulate-flightgear-speedup-zero", *FG, "--flightgear-file", "o.bin", "--speedup", "0", must_fail=True)
case("simulate-flightgear-lat-without-lon", *FG, "--flightgear-file", "o.bin", "--start-lat", "40", must_fail=True)
case("simulate-flightgear-unknown-airport", *FG, "--flightgear-file", "o.bin", "--airport", "EGLL", must_fail=True)
case("simulate-flightgear-file", *FG, "--flightgear-file", "o.bin", "--airport", "KSFO")
NAVION = str(pathlib.Path(__file__).resolve().parents[1] / "examples" / "navion.toml")
RNAV = ("report", NAVION, "--all", "--out", "r.html", "--no-envelope")
case("report-unknown-maneuver", *RNAV, "--maneuver", "b747-study-9", must_fail=True)
case("report-maneuver-and-input", *RNAV, "--maneuver", "b747-study-1", "--input", "step", must_fail=True)
case("report-negative-width", *RNAV, "--input", "doublet", "--width", "-1", must_fail=True)
case("report-huge-t-end", *RNAV, "--input", "doublet", "--t-end", "1e9", must_fail=True)
case("report-zero-amplitude", *RNAV, "--input", "doublet", "--amplitude-deg", "0", must_fail=True)
case("report-missing-out", "report", *B747, must_fail=True)
case("report-unknown-section", *REPORT, "--out", "r.html", "--sections", "frequency,nosuch", must_fail=True)
case("report-empty-sections", *REPORT, "--out", "r.html", "--sections", "", must_fail=True)
case("report-unknown-format", *REPORT, "--out", "r.html", "--format", "pdf", must_fail=True)
case("report-keeps-old-unknown-class", *REPORT, "--out", "old.html", "--class", "V", must_fail=True,
     old=("old.html",))
case("report-keeps-old-unknown-category", *REPORT, "--out", "old.html", "--category", "D", must_fail=True,
     old=("old.html",))
for _dpi in ("0", "100000"):
    case(f"report-keeps-old-dpi-{_dpi}", *REPORT, "--out", "old.html", "--dpi", _dpi, must_fail=True,
         old=("old.html",))
case("report-dpi-nan", *REPORT, "--out", "r.html", "--dpi", "nan", must_fail=True)
case("report-keeps-old-all-and-condition", *REPORT, "--all", "--out", "old.md", must_fail=True, old=("old.md",))
case("report-keeps-old-unknown-condition", "report", "boeing747", "-c", "nosuch", "--out", "old.html",
     must_fail=True, old=("old.html",))
case("report-out-symlink-markdown", *REPORT, "--out", "link.md")


# --------------------------------------------------------------------------------------------
# scratch directories


INPUT_CSV = "t_s,de_deg\n0,0\n1,0\n1.5,1\n2,0\n"


def _populate(d: pathlib.Path, b747_text: str):
    """The files every case may name (relative paths; the case runs in ``d``)."""
    d.mkdir(parents=True)
    (d / "adir").mkdir()
    (d / "adir.toml").mkdir()
    (d / "b747.toml").write_text(b747_text)
    (d / "truncated.toml").write_text(b747_text[: int(len(b747_text) * 0.6)])
    (d / "empty.toml").write_bytes(b"")
    (d / "garbage.toml").write_bytes(bytes(range(256)) * 4)
    (d / "input.csv").write_text(INPUT_CSV)
    (d / "header.csv").write_text("t_s,de_deg\n")
    (d / "nan.csv").write_text(INPUT_CSV.replace("1.5,1", "1.5,nan"))
    (d / "inf.csv").write_text(INPUT_CSV.replace("1.5,1", "1.5,inf"))
    (d / "overflow.csv").write_text(INPUT_CSV.replace("1.5,1", "1.5,1e400"))
    (d / "nantime.csv").write_text(INPUT_CSV.replace("1.5,1", "nan,1"))
    (d / "backwards.csv").write_text("t_s,de_deg\n0,0\n2,1\n1,0\n")
    (d / "words.csv").write_text("t_s,de_deg\nzero,one\nsome,more\n")
    (d / "channel.csv").write_text(INPUT_CSV.replace("de_deg", "nosuch_deg"))
    (d / "target.csv").write_bytes(b"TARGET")
    (d / "target.md").write_bytes(b"TARGET")
    os.symlink("target.csv", d / "link.csv")
    os.symlink("target.md", d / "link.md")


def _snapshot(d: pathlib.Path) -> dict:
    snap = {}
    for p in sorted(d.rglob("*")):
        rel = str(p.relative_to(d))
        if rel.startswith("_run"):
            continue
        if p.is_symlink():
            snap[rel] = ("link", os.readlink(p))
        elif p.is_dir():
            snap[rel] = ("dir", None)
        else:
            snap[rel] = ("file", p.read_bytes())
    return snap


# --------------------------------------------------------------------------------------------
# running


#: The runner process: imports the heavy libraries once, then forks one child per case; each
#: child runs the installed entry-point script as the interpreter would run it.
RUNNER = r'''
import importlib, json, os, pkgutil, runpy, signal, sys, time, traceback, warnings
exe, timeout, workers = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    for name in ("numpy", "scipy.linalg", "scipy.optimize", "scipy.integrate", "scipy.signal",
                 "scipy.interpolate", "matplotlib", "matplotlib.pyplot", "jinja2"):
        try:
            importlib.import_module(name)
        except Exception:
            pass
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    try:
        import phugoid
        names = [m.name for m in pkgutil.walk_packages(phugoid.__path__, "phugoid.")
                 if not m.name.endswith("__main__")]
    except Exception:
        names = []
    for name in names:
        try:
            importlib.import_module(name)
        except Exception:
            pass
for name in list(sys.modules):  # a child imports afresh what failed, or all of phugoid if it warned
    if name.split(".")[0] == "phugoid" and (caught or sys.modules[name] is None):
        del sys.modules[name]
jobs = json.load(sys.stdin)


def child(job):
    os.chdir(job["cwd"])
    for fd, path, flags in ((0, os.devnull, os.O_RDONLY),
                            (1, job["stdout"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC),
                            (2, job["stderr"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC)):
        f = os.open(path, flags, 0o644)
        os.dup2(f, fd)
        os.close(f)
    os.environ.update(job["env"])
    sys.argv = [exe, *job["argv"]]
    try:
        runpy.run_path(exe, run_name="__main__")
        code = 0
    except SystemExit as exc:
        code = exc.code
        if code is None:
            code = 0
        elif not isinstance(code, int):
            print(code, file=sys.stderr)
            code = 1
    except BaseException:
        traceback.print_exc()
        code = 1
    try:
        sys.stdout.flush()
    except BaseException as exc:
        print(f"Exception ignored while flushing sys.stdout: {exc!r}", file=sys.stderr)
        code = 120
    sys.stderr.flush()
    os._exit(code)


queue, running, killed = list(jobs), {}, set()
sys.stdout.flush()
while queue or running:
    while queue and len(running) < workers:
        job = queue.pop(0)
        pid = os.fork()
        if pid == 0:
            try:
                child(job)
            finally:
                os._exit(1)
        running[pid] = (job, time.monotonic())
    pid, status = os.waitpid(-1, os.WNOHANG)
    if pid == 0:
        for p, (job, t0) in running.items():
            if time.monotonic() - t0 > timeout and p not in killed:
                os.kill(p, signal.SIGKILL)
                killed.add(p)
        time.sleep(0.002)
        continue
    job, t0 = running.pop(pid)
    code = None if pid in killed else os.waitstatus_to_exitcode(status)
    print(json.dumps({"id": job["id"], "code": code, "seconds": time.monotonic() - t0}), flush=True)
'''


def _run_jobs(jobs: list[dict]) -> dict:
    """Run jobs ({id, argv, cwd, stdout, stderr, env}); {id: (exit code or None on timeout, seconds)}."""
    done = {}
    if FORK:
        proc = subprocess.run([sys.executable, "-c", RUNNER, str(EXE), str(TIMEOUT), str(WORKERS)],
                              input=json.dumps(jobs), capture_output=True, text=True, env=ENV,
                              timeout=TIMEOUT * (2 + len(jobs) / WORKERS))
        for line in proc.stdout.splitlines():
            r = json.loads(line)
            done[r["id"]] = (r["code"], r["seconds"])
        for job in jobs:  # the runner itself failed: say so in the case's stderr
            if job["id"] not in done:
                pathlib.Path(job["stderr"]).write_text(f"test runner failed (exit {proc.returncode}):\n"
                                                       f"{proc.stderr[-3000:]}")
                done[job["id"]] = (None, 0.0)
        return done

    def one(job):
        t0 = time.perf_counter()
        with open(job["stdout"], "wb") as out, open(job["stderr"], "wb") as err:
            try:
                code = subprocess.run([str(EXE), *job["argv"]], cwd=job["cwd"], env={**ENV, **job["env"]},
                                      stdout=out, stderr=err, stdin=subprocess.DEVNULL,
                                      timeout=TIMEOUT).returncode
            except subprocess.TimeoutExpired:
                code = None
        return job["id"], (code, time.perf_counter() - t0)

    with concurrent.futures.ThreadPoolExecutor(max_workers=WORKERS) as pool:
        return dict(pool.map(one, jobs))


@dataclasses.dataclass
class Result:
    argv: tuple
    code: int | None
    stdout: str
    stderr: str
    seconds: float
    before: dict
    after: dict
    workdir: pathlib.Path
    crash: str = ""  # innermost phugoid frame and exception of a crash, from a PHUGOID_DEBUG=1 re-run


def _job(cid, argv, d: pathlib.Path, env=None) -> dict:
    (d / "_run").mkdir(exist_ok=True)
    return {"id": cid, "argv": list(argv), "cwd": str(d), "stdout": str(d / "_run" / "stdout"),
            "stderr": str(d / "_run" / "stderr"), "env": env or {}}


def _crash_site(traceback_text: str) -> str:
    frames = re.findall(r'File "([^"]*phugoid[/\\][^"]+)", line (\d+), in (\S+)', traceback_text)
    last = [ln for ln in traceback_text.strip().splitlines() if ln and not ln.startswith(" ")]
    where = ""
    if frames:
        path, line, func = frames[-1]
        where = f"{path.split('src' + os.sep, 1)[-1]}:{line} in {func}: "
    return where + (last[-1] if last else "")


@pytest.fixture(scope="module")
def results(request, tmp_path_factory):
    """Run every selected case of this module, ``WORKERS`` at a time; {case id: Result}."""
    import phugoid

    b747_text = pathlib.Path(phugoid.load_aircraft("boeing747").path).read_text()
    root = tmp_path_factory.mktemp("cli_bad_input")
    wanted = {}
    for item in request.session.items:
        cs = getattr(item, "callspec", None)
        if cs is not None and item.module is request.module and "case" in cs.params:
            wanted[cs.params["case"].id] = cs.params["case"]
    order = sorted(wanted.values(), key=lambda c: ("report" not in c.id, "plot" not in c.id))  # slow first
    jobs, before = [], {}
    for c in order:
        d = root / c.id
        _populate(d, b747_text)
        for name in c.old:
            (d / name).write_bytes(b"OLD")
        before[c.id] = _snapshot(d)
        jobs.append(_job(c.id, c.argv, d))
    done = _run_jobs(jobs)
    res = {}
    for c in order:
        d = root / c.id
        code, seconds = done[c.id]
        res[c.id] = Result(c.argv, code, (d / "_run" / "stdout").read_text("utf-8", "replace"),
                           (d / "_run" / "stderr").read_text("utf-8", "replace"), seconds,
                           before[c.id], _snapshot(d), d)
    crashed = [c for c in order if res[c.id].code not in (0, 2) or "Traceback" in res[c.id].stderr]
    if crashed:  # where did it crash?  Re-run with the traceback on.
        debug = []
        for c in crashed:
            d = root / "_debug" / c.id
            _populate(d, b747_text)
            debug.append(_job(c.id, c.argv, d, env={"PHUGOID_DEBUG": "1"}))
        _run_jobs(debug)
        for c, job in zip(crashed, debug):
            res[c.id].crash = _crash_site(pathlib.Path(job["stderr"]).read_text("utf-8", "replace")
                                          or res[c.id].stderr)
    return res


# --------------------------------------------------------------------------------------------
# checks


def _stderr_lines(stderr: str) -> list[str]:
    """Non-blank stderr lines, without an argparse usage block (``usage: ...`` and its indented lines)."""
    out, in_usage = [], False
    for line in stderr.splitlines():
        if line.startswith("usage:"):
            in_usage = True
            continue
        if in_usage and (line.startswith(" ") or not line.strip()):
            continue
        in_usage = False
        if line.strip():
            out.append(line)
    return out


def _stderr_problems(res: Result) -> list[str]:
    problems = []
    if res.code is None:
        problems.append(f"no exit within {TIMEOUT} s")
    if "Traceback" in res.stderr:
        problems.append("a traceback")
    lines = _stderr_lines(res.stderr)
    errors = [ln for ln in lines if re.match(r"(phugoid[\w -]*: )?error\b", ln)]
    strays = [ln for ln in lines if ln not in errors and not re.match(r"phugoid[\w -]*: (note|warning)\b", ln)]
    if strays:
        problems.append(f"stderr lines that are neither the error line nor a phugoid note: {strays[:3]}")
    if len(errors) > 1:
        problems.append(f"{len(errors)} error lines")
    if res.code == 2 and not errors:
        problems.append("exit 2 without an error line")
    if res.code == 0 and errors:
        problems.append("an error line but exit 0")
    return problems


def _describe(res: Result) -> str:
    tail = "\n   ".join(res.stderr.strip().splitlines()[-4:])
    crash = f"\n crashed at: {res.crash}" if res.crash else ""
    return (f"\n$ phugoid {' '.join(repr(a) if not a or ' ' in a else a for a in res.argv)}"
            f"\n exit {res.code} after {res.seconds:.1f} s{crash}\n stderr: {tail}"
            f"\n stdout: {res.stdout[:300]!r}")


def _outputs(argv) -> set[str]:
    return {argv[i + 1] for i, a in enumerate(argv[:-1]) if a in ("--out", "-o", "--plot")}


def _strict_json(text: str):
    def refuse(name):
        raise ValueError(f"{name} in JSON output")
    return json.loads(text, parse_constant=refuse)


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_command_line(case, results):
    res = results[case.id]
    why, code = _describe(res), res.code
    assert code in (0, 2), f"exit code {code}{why}"
    problems = _stderr_problems(res)
    assert not problems, f"{'; '.join(problems)}{why}"
    if case.must_fail:
        assert code == 2, f"accepted a command line that must be refused{why}"
    changed = sorted(k for k in set(res.before) | set(res.after) if res.before.get(k) != res.after.get(k))
    if res.code != 0:
        assert not changed, f"a refused command changed files: {changed[:5]}{why}"
        return
    # exit 0: finite output, written where asked, inputs untouched
    m = NONFINITE.search(res.stdout)
    assert m is None, f"'{m.group(0)}' in the output of a command that exit 0{why}"
    if "--format" in case.argv and case.argv[case.argv.index("--format") + 1] == "json":
        _strict_json(res.stdout)
    outs = _outputs(case.argv)
    linked = {res.before[o][1] for o in outs if res.before.get(o, ("",))[0] == "link"}
    for rel in changed:
        kind, data = res.after.get(rel, (None, None))
        if kind == "file" and rel.rsplit(".", 1)[-1] in ("csv", "json", "md"):
            m = NONFINITE.search(data.decode("utf-8", "replace"))
            assert m is None, f"'{m.group(0)}' written into {rel}{why}"
        if rel in res.before:
            assert rel in outs or rel in linked, f"changed {rel}, which it was not asked to write{why}"
        else:
            assert not rel.startswith("adir"), f"wrote {rel}, which it was not asked to write{why}"
    for o in outs:
        if res.before.get(o, ("",))[0] == "link":
            assert res.after.get(o, ("",))[0] == "link", f"--out {o}: the symlink was replaced by a file{why}"
        if o != "-" and not o.startswith("/"):
            assert (res.workdir / o).is_file(), f"exit 0 but {o} was not written{why}"
            assert (res.workdir / o).read_bytes() not in (b"OLD", b"TARGET"), f"exit 0 but {o} is unchanged{why}"


# --------------------------------------------------------------------------------------------
# help, sub-command coverage, a closed stdout pipe (fresh processes through the entry point)


HELP_ARGV = {"bare": (), "help": ("--help",), **{f"help-{c}": (c, "--help") for c in SUBCOMMANDS}}


@pytest.fixture(scope="module")
def help_results():
    def one(item):
        cid, argv = item
        try:
            p = subprocess.run([str(EXE), *argv], env=ENV, capture_output=True, text=True, timeout=TIMEOUT,
                               stdin=subprocess.DEVNULL)
            return cid, (p.returncode, p.stdout, p.stderr)
        except subprocess.TimeoutExpired:
            return cid, (None, "", "timeout")

    with concurrent.futures.ThreadPoolExecutor(max_workers=WORKERS) as pool:
        return dict(pool.map(one, HELP_ARGV.items()))


def _listed_subcommands(text: str) -> set[str]:
    """Sub-command names in `phugoid --help` (argparse lists them indented by 4 under COMMAND)."""
    return {m.group(1) for m in re.finditer(r"^ {4}([a-z][\w-]*)(?= {2,}|$)", text, re.MULTILINE)}


@pytest.mark.parametrize("cid", list(HELP_ARGV))
def test_help(cid, help_results):
    """`phugoid`, `phugoid --help`, `phugoid CMD --help`: usage, exit 0 (a bare `phugoid` may exit 2)."""
    code, out, err = help_results[cid]
    why = f"\n$ phugoid {' '.join(HELP_ARGV[cid])}\n exit {code}\n stderr: {err[-1500:]}"
    assert "Traceback" not in err, why
    if cid == "bare":
        assert code in (0, 2), why
        assert "usage: phugoid" in out + err, why
        return
    assert code == 0, why
    assert not err.strip(), why
    if cid == "help":
        assert out.startswith("usage: phugoid"), why
        assert _listed_subcommands(out) == set(SUBCOMMANDS), why
    else:
        assert out.startswith(f"usage: phugoid {HELP_ARGV[cid][0]}"), why


def test_table_covers_every_subcommand():
    """The parser's sub-commands are the ones above and each has bad command lines of its own."""
    import argparse

    from phugoid.cli.main import build_parser

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    assert set(sub.choices) == set(SUBCOMMANDS)
    for name in SUBCOMMANDS:
        assert sum(c.must_fail for c in CASES if c.argv[:1] == (name,)) >= 2, name
    assert 150 <= len(CASES) <= 360
    assert len({c.id for c in CASES}) == len(CASES)


PIPE_CASES = {  # (command line, extra environment): stdout is a pipe whose reader is already gone
    "summary": (SIM[:-2] + ("--t-end", "5", "--plot", "s.png"), {}),
    "summary-unbuffered": (SIM[:-2] + ("--t-end", "5", "--plot", "s.png"), {"PYTHONUNBUFFERED": "1"}),
    "csv-to-stdout": (SIM[:-2] + ("--t-end", "100", "--out", "-", "--plot", "s.png"), {}),
}


@pytest.mark.parametrize("name", list(PIPE_CASES))
def test_simulate_plot_through_closed_pipe(name, tmp_path):
    """`phugoid simulate ... --plot s.png | head -8`: exit 0, no traceback, and the figure is saved.

    The reader closes its end before phugoid writes (``head`` that already has its lines;
    a pipe's buffer can hold the whole summary, so closing later would prove nothing).
    """
    argv, env = PIPE_CASES[name]
    p = subprocess.Popen([str(EXE), *argv], cwd=tmp_path, env={**ENV, **env}, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    p.stdout.close()
    try:
        err = p.communicate(timeout=TIMEOUT)[1].decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail("no exit within the timeout")
    assert "Traceback" not in err and "Exception ignored" not in err, err[-2000:]
    assert p.returncode == 0, err[-2000:]
    png = tmp_path / "s.png"
    assert png.is_file() and png.stat().st_size > 1000, f"the figure was not saved (exit {p.returncode})"
