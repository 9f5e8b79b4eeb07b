"""Regenerate the example figures of docs/simulation.md (run from the repository root).

    python docs/figures/make_figures.py
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

import phugoid
from phugoid.core.inputs import b747_study_maneuver
from phugoid.plotting import mode_shape_plot, overlay_plot, pole_map_plot, time_history_plot
from phugoid.linear.response import simulate_linear

HERE = Path(__file__).parent
DPI = 150


def main():
    b747 = phugoid.load_aircraft("boeing747")
    lon = phugoid.longitudinal_model(b747, "cruise_high")

    # the Boeing 747 study's grid: the 747 at cruise-high after the study's manoeuvre 1
    t, de = b747_study_maneuver("b747-study-1")
    th = simulate_linear(lon, t, {"elevator": de},
                         name="Boeing 747, condition cruise_high: b747-study-1 (single doublet impulse)")
    time_history_plot(th, units="imperial").savefig(HERE / "b747_study_1.png", dpi=DPI)

    modes = phugoid.find_modes(lon)
    pole_map_plot(modes, title="Boeing 747 cruise_high: longitudinal poles").savefig(HERE / "b747_poles.png", dpi=DPI)
    mode_shape_plot(modes, title="Boeing 747 cruise_high: mode shapes").savefig(HERE / "b747_mode_shapes.png",
                                                                               dpi=DPI)

    # Stengel's bizjet: 4th order against the 2nd-order approximations, two time scales
    bj = phugoid.longitudinal_model(phugoid.load_aircraft("bizjet"), "cruise", form="hybrid")
    t_sp = np.arange(0, 6.0001, 0.01)
    full = simulate_linear(bj, t_sp, x0={"alpha": np.radians(1)}, name="4th order")
    sp = simulate_linear(bj.submodel(("q", "alpha")), t_sp, x0={"alpha": np.radians(1)},
                         name="2nd order: short period")
    overlay_plot([full, sp], ["q", "alpha"], title="Bizjet, α(0) = 1 deg, 0-6 s",
                 figsize=(7.5, 3.6)).savefig(HERE / "bizjet_short_period_overlay.png", dpi=DPI)
    t_ph = np.arange(0, 100.0001, 0.05)
    full = simulate_linear(bj, t_ph, x0={"V": 1.0}, name="4th order")
    ph = simulate_linear(bj.submodel(("V", "gamma")), t_ph, x0={"V": 1.0}, name="2nd order: phugoid")
    overlay_plot([full, ph], ["V", "gamma"], title="Bizjet, V(0) = 1 m/s, 0-100 s",
                 figsize=(7.5, 3.6)).savefig(HERE / "bizjet_phugoid_overlay.png", dpi=DPI)


if __name__ == "__main__":
    main()
