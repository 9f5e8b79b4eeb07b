"""Eigenvalue loci of a parameter study: roots in the s-plane and wn, zeta against the parameter."""
from __future__ import annotations

import numpy as np

from phugoid.errors import PhugoidError
from phugoid.plotting._common import new_figure
from phugoid.plotting._layout import fit_grid


def loci_plot(study, *, modes=None, figsize=(11.0, 4.0)):
    """Eigenvalue loci of a :class:`phugoid.envelope.study.StudyResult` (one varied parameter).

    Three panels: the upper root of each mode in the s-plane [1/s] (marker at the
    first value, arrow towards increasing parameter), omega_n [rad/s] and zeta
    against the parameter in its own unit.

    Parameters
    ----------
    study : StudyResult
    modes : sequence of str, optional
        Mode labels (default: every mode the study found).
    """
    if len(study.parameters) != 1:
        raise PhugoidError("eigenvalue loci are drawn for one varied parameter (drop --vary2)")
    names = list(modes) if modes else [m for m in study.mode_names()]
    if not names:
        raise PhugoidError("the study found no modes to draw")
    fig = new_figure(figsize=figsize)
    ax_s, ax_w, ax_z = fig.subplots(1, 3)
    pname, punit = study.parameters[0], study.units[0]
    for name in names:
        loc = study.loci(name)
        x = loc["values"][:, 0]
        lam = loc["eigenvalue"]
        ok = np.isfinite(lam.real)
        if not ok.any():
            continue
        (line,) = ax_s.plot(lam.real[ok], np.abs(lam.imag[ok]), "o-", ms=3, label=name.replace("_", " "))
        i0 = int(np.flatnonzero(ok)[0])
        ax_s.plot(lam.real[i0], abs(lam.imag[i0]), "s", color=line.get_color(), ms=6)
        ax_w.plot(x, loc["wn"], "o-", ms=3, color=line.get_color(), label=name.replace("_", " "))
        ax_z.plot(x, loc["zeta"], "o-", ms=3, color=line.get_color(), label=name.replace("_", " "))
    ax_s.axvline(0.0, color="0.5", lw=0.8)
    ax_s.set_xlabel("Real part σ [1/s]")
    ax_s.set_ylabel("Imaginary part ω_d [rad/s]")
    ax_s.set_title(f"Roots as {pname} varies (square: first value)")
    ax_w.set_xlabel(f"{pname} [{punit}]")
    ax_w.set_ylabel("Natural frequency ω_n [rad/s]")
    ax_z.set_xlabel(f"{pname} [{punit}]")
    ax_z.set_ylabel("Damping ratio ζ [-]")
    for ax in (ax_s, ax_w, ax_z):
        ax.grid(True, alpha=0.4)
    ax_s.legend(fontsize=8)
    fig.suptitle(f"{study.name}: eigenvalue loci ({study.axes})")
    fit_grid(fig, [[ax_s, ax_w, ax_z]])
    return fig
