"""Report sections on the reduced-order views of the linear model: approximations and transfer functions.

"Approximations and their errors" tabulates
:func:`phugoid.linear.approx.approximations` (the formulas are in
:mod:`phugoid.core.approx`) against the exact modes, laid out like Gehlot et
al. (2019), Tables 4.1-4.3.  "Transfer functions" gives the characteristic
equation and the main control transfer functions of
:mod:`phugoid.linear.transfer` (closed-form longitudinal coefficients by
Cramer's rule in :mod:`phugoid.core.cramer`).
"""
from __future__ import annotations

from phugoid.errors import PhugoidError
from phugoid.linear.approx import approximations
from phugoid.linear.transfer import condition_characteristic_equation, condition_model, transfer_function
from phugoid.io.tables import format_columns, transfer_function_in_units as in_units
from phugoid.report.context import ReportContext, fmt
from phugoid.report.document import Note, Paragraph, Pre, Table, slug

__all__ = ["approx_blocks", "tf_blocks", "MAIN_TRANSFER_FUNCTIONS"]

#: (output, input) pairs of the transfer-function tables, per axis.
MAIN_TRANSFER_FUNCTIONS = {
    "longitudinal": (("u", "elevator"), ("alpha", "elevator"), ("theta", "elevator"),
                     ("n_z", "elevator"), ("u", "throttle"), ("gamma", "throttle")),
    "lateral": (("beta", "rudder"), ("r", "rudder"), ("p", "aileron"), ("phi", "aileron"),
                ("beta", "aileron"), ("phi", "rudder")),
}


def approx_blocks(ctx: ReportContext, cond):
    """"Approximations and their errors": each approximation's ωn, ζ, τ and its error against the exact mode."""
    blocks = []
    for axis in ("longitudinal", "lateral"):
        if axis not in cond.axes_available:
            continue
        tab = approximations(ctx.ac, cond, axes=axis)
        rows = []
        for a in tab.approximations:
            rows.append((a.mode.replace("_", " "), a.method, fmt(a.wn), fmt(a.zeta, "{:.4f}"),
                         fmt(a.tau_s), fmt(a.wn_error_pct, "{:+.2f}"), fmt(a.zeta_error_pct, "{:+.2f}"),
                         fmt(a.tau_error_pct, "{:+.2f}"), a.description or ""))
        header = ("mode", "method", "omega_n [rad/s]", "zeta", "tau [s]", "omega_n error [%]", "zeta error [%]",
                  "tau error [%]", "what it is")
        rows, _ = format_columns(header, rows)
        blocks.append(Table(header, tuple(tuple(r) for r in rows),
                            caption=f"{axis.capitalize()} approximations against the exact modes "
                                    f"(layout of Gehlot et al. (2019) Tables 4.1-4.3)",
                            id=f"approx-{slug(cond.name)}-{axis}"))
    if not blocks:
        blocks.append(Note("no derivative-based model at this condition", "missing"))
    return blocks


def tf_blocks(ctx: ReportContext, cond):
    """"Transfer functions": det(sI - A) per axis and the factored main transfer functions with their gains."""
    blocks = []
    for axis in ("longitudinal", "lateral"):
        if axis not in cond.axes_available:
            continue
        ce = condition_characteristic_equation(ctx.ac, cond, axis)
        coef = "  ".join(f"{c:+.6g}" for c in ce.coefficients)
        blocks.append(Paragraph(f"{axis.capitalize()} characteristic equation det(sI - A), monic, "
                                f"highest power first [1/s^k]:"))
        blocks.append(Pre(coef))
        model = condition_model(ctx.ac, cond, axis, wind=False)
        rows, skipped = [], []
        for out, inp in MAIN_TRANSFER_FUNCTIONS[axis]:
            if inp not in model.inputs:
                continue
            try:
                tf = transfer_function(model, output=out, input=inp)
            except PhugoidError as exc:
                skipped.append(f"{out}/{inp}: {' '.join(str(exc).split())}")
                continue
            tf = in_units(tf, ctx.units)
            rows.append((f"{out}/{inp}", tf.factored(), fmt(tf.dc_gain, "{:.5g}"), fmt(tf.gain, "{:.5g}"),
                         tf.units["gain"]))
        for msg in skipped:
            blocks.append(Note(f"transfer function {msg}", "missing"))
        if rows:
            blocks.append(Table(("output/input", "factored form k (zeros)/(poles)", "DC gain",
                                 "high-frequency gain", "unit"), tuple(rows),
                                caption=f"Main {axis} transfer functions ({ctx.units} units, radians)",
                                id=f"tf-{slug(cond.name)}-{axis}"))
        else:
            blocks.append(Note(f"no {axis} control derivatives in the data: no {axis} control transfer "
                               f"function", "missing"))
    if not blocks:
        blocks.append(Note("no derivative-based model at this condition", "missing"))
    return blocks
