"""`phugoid tf`: transfer functions, characteristic equation, gains."""
from __future__ import annotations

from phugoid.cli.commands._analysis import add_common, check_axes, load

NAME = "tf"
HELP = "transfer functions output/input: numerator, denominator, zeros, poles, gain, DC gain"
DESCRIPTION = (HELP + ". Outputs: u, V, alpha, w, q, theta, gamma, n_z (longitudinal); beta, v, p, r, phi "
               "(lateral). Inputs: the model's controls and wind_V, wind_alpha, wind_beta. Speeds in the --units "
               "system (default the aircraft file's), angles in radians.")


def add_arguments(p):
    add_common(p, units="the numerators and gains of transfer functions with a speed output or input "
                        "(u, V, w, v: (ft/s)/(rad) or (m/s)/(rad)) and the quartic A..E")
    p.add_argument("--output", "-y", default="all", help="output name, or 'all' (default)")
    p.add_argument("--input", "-u", default="all", help="input name, or 'all' (default)")
    p.add_argument("--cramer", action="store_true",
                   help="also show Gehlot et al. (2019)'s closed-form (Cramer's rule) coefficients (longitudinal, table format)")
    p.add_argument("--script-typos", action="store_true",
                   help="with --cramer: reproduce the typos of the 747 stability study's script")


def run(args) -> int:
    from phugoid.linear.transfer import (LAT_OUTPUTS, LON_OUTPUTS, condition_characteristic_equation, condition_model,
                             cramer_transfer_functions, output_names, transfer_function)
    from phugoid.errors import ModelError
    from phugoid.cli.common import dumps, output_units
    from phugoid.io.tables import transfer_function_in_units

    ac, cond = load(args)
    axes = check_axes(args.axes)
    if args.output != "all":
        if args.output in LON_OUTPUTS:
            axes = "longitudinal"
        elif args.output in LAT_OUTPUTS:
            axes = "lateral"
        else:
            raise ModelError(f"unknown output '{args.output}'; expected one of "
                             f"{', '.join(LON_OUTPUTS + LAT_OUTPUTS)} or 'all'")
    model = condition_model(ac, cond, axes)
    outputs = output_names(model) if args.output == "all" else (args.output,)
    inputs = model.inputs if args.input == "all" else (args.input,)
    units = output_units(args, ac)
    tfs = [transfer_function_in_units(transfer_function(model, output=o, input=i), units)
           for i in inputs for o in outputs]
    if args.format == "json":
        docs = [t.to_dict() for t in tfs]
        print(dumps(docs[0] if len(docs) == 1 else docs))
        return 0
    ce = condition_characteristic_equation(ac, cond, axes)
    head = f"{ac.name} / {cond.name}: {axes} transfer functions ({model.form} model, {units} units, s in 1/s)"
    print(head)
    print("=" * len(head))
    print("D(s) = " + poly_text(ce.coefficients) + "  (monic)")
    if ce.cramer_quartic is not None:
        print("Gehlot et al. (2019) quartic A..E = " + quartic_text(ce.cramer_quartic, units))
    for t in tfs:
        print()
        print(f"{t.output}/{t.input}  [{t.units['gain']}]")
        print("  N(s) = " + poly_text(t.numerator))
        print(f"  = {t.factored()}")
        print("  zeros: " + (", ".join(f"{z.real:.5g}{z.imag:+.5g}j" for z in t.zeros) or "none"))
        print(f"  high-frequency gain {t.gain:.6g} (relative degree {t.relative_degree}); DC gain {t.dc_gain_text()}")
    if args.cramer:
        if axes != "longitudinal":
            raise ModelError("--cramer applies to the longitudinal axes only (Gehlot et al. (2019))")
        ins = [i for i in inputs if not i.startswith("wind_")]
        for i in ins:
            c = cramer_transfer_functions(ac, cond, input=i, script_typos=args.script_typos)
            print()
            print(f"Gehlot et al. (2019) closed form (Cramer's rule), input {i}"
                  + (" [with the script's typos]" if args.script_typos else "") + ", not normalised:")
            for k in ("den", "u", "alpha", "theta"):
                print(f"  {k:<6} " + " ".join(f"{x:+.6g}" for x in c[k]))
    return 0


def quartic_text(quartic, units) -> str:
    """Gehlot et al. (2019)'s A..E, the monic quartic times A1 = V - Z_alphadot [m/s or ft/s per ``units``]."""
    from phugoid.io.tables import display_unit

    unit, f = display_unit("m/s", units)
    return ", ".join(f"{v * f:.6g}" for v in quartic) + f"  (A = V - Z_alphadot [{unit}])"


def poly_text(coefficients) -> str:
    """A polynomial, highest power first, written with its powers of s: ``s^4 + 2.57 s^3 - 0.1 s + 3``."""
    c = [float(x) for x in coefficients]
    n = len(c) - 1
    terms = []
    for k, a in enumerate(c):
        p = n - k
        if a == 0.0 and len(c) > 1:
            continue
        mag = abs(a)
        power = "" if p == 0 else ("s" if p == 1 else f"s^{p}")
        body = (f"{mag:.6g}" if not power else (power if mag == 1.0 else f"{mag:.6g} {power}"))
        sign = "-" if a < 0 else "+"
        terms.append((sign, body))
    if not terms:
        return "0"
    first_sign, first = terms[0]
    out = ("-" if first_sign == "-" else "") + first
    return out + "".join(f" {sg} {b}" for sg, b in terms[1:])

