"""Aeroelastic corrections: elastic/rigid derivative ratios applied to rigid-airframe derivatives.

The XV-5A report (GE R64FPD151, section 3.1-3.2, Tables 3.1 and 3.2) gives
elastic/rigid ratios by Mach number and altitude for the model minus tail
(M-T: elastic wing, rigid body) and for the empennage (elastic empennage and
body), and builds every elastic derivative from its components::

    *C_L_alpha(CM) = *C_L_alpha(M-T) + *C_L_alpha_t eta_t S_t/S (1 - d eps/d alpha)
    *C_m_alpha(CM) = *C_m_alpha(M-T) - *C_L_alpha_t eta_t S_t/S l_t/c (1 - d eps/d alpha)
    *C_m_alpha(M-T) = C_m_alpha(M-T) [*C_m_alpha/C_m_alpha](M-T)
    *C_L_alpha_t = C_L_alpha_t [*C_L_alpha/C_L_alpha](HT)
    *C_m_de = C_m_de [*C_L_de/C_L_de](HT)
    *C_l_p = C_l_p(M-T) [*C_l_p/C_l_p](M-T) + ...
    vertical-tail parts of C_Y_beta, C_n_beta, C_l_beta, C_Y_r, C_n_r, C_l_r, C_l_p
        times [*C_Y_beta/C_Y_beta](VT); of C_Y_p, C_n_p times their own ratios;
    C_Y_dr, C_n_dr, C_l_dr times their ratios; C_l_da times the M-T ratio.

Here a derivative is split into parts by component (``MT``, ``HT``, ``VT``
or ``rigid``, the last never corrected); each part is multiplied by the
ratio the report assigns to it (:data:`phugoid.surfaces.COMPONENT_RATIO`).  Because every
tail term is linear in the tail lift-curve slope, scaling the tail part of
C_L_alpha, C_m_alpha, C_L_q, C_m_q, C_L_alphadot and C_m_alphadot by the
horizontal tail's C_L_alpha ratio *is* the report's construction of the
complete-model derivatives.  Parts not given explicitly are the remainder
(complete value minus the given parts), assigned to the component in
:data:`phugoid.surfaces.REST_COMPONENT`.  u-derivatives, drag, hinge moments and trim are not
changed (the report: drag polar unaffected; hinge moments rigid).

The data live in the aircraft file's ``[controls.aeroelastic]`` table
(``docs/aircraft-format.md``); :func:`elastic_aircraft` and
:func:`rigid_aircraft` are transformations ``Aircraft -> Aircraft``.
"""
from __future__ import annotations

import math
from dataclasses import replace
from typing import Mapping

from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.errors import DataError, ModelError
from phugoid.surfaces import COMPONENT_RATIO, PART_KEYS, REST_COMPONENT, AeroelasticData

def correct_derivatives(derivatives: Mapping, ratios: Mapping, parts: Mapping | None = None, *,
                        inverse: bool = False) -> dict:
    """Elastic derivatives from rigid ones (or, with ``inverse``, rigid from elastic).

    Parameters
    ----------
    derivatives : mapping
        Nondimensional derivatives (per rad; rates per c/2V).
    ratios : mapping
        Ratio name -> elastic/rigid ratio at the flight condition
        (:meth:`phugoid.surfaces.ElasticRatios.at`).
    parts : mapping, optional
        ``"<derivative>_<component>"`` -> part of that derivative, same state
        as ``derivatives``.
    inverse : bool
        Divide instead of multiply (elastic data to rigid).

    Returns
    -------
    dict
        All derivatives, the corrected ones replaced.

    Raises
    ------
    DataError
        A part names a derivative the data do not have, or a ratio the table
        lacks.

    Notes
    -----
    For each derivative D: D* = sum_c r_c D_c + r_rest (D - sum_c D_c), with
    r_c = ratio of :data:`COMPONENT_RATIO` [(D, c)] (1 for ``rigid``) and the
    remainder in :data:`REST_COMPONENT` [D] (unscaled when that component is
    itself given).  XV-5A report section 3.1-3.2.
    """
    parts = dict(parts or {})
    given = {}
    for key, val in parts.items():
        d, _, comp = key.rpartition("_")
        if key not in PART_KEYS:
            raise DataError(f"unknown derivative part '{key}'; expected <derivative>_<component> with "
                            f"component MT, HT, VT or rigid (see docs/aircraft-format.md)", key=key)
        if d not in derivatives:
            raise DataError(f"part '{key}' given but the condition has no '{d}'", key=key)
        given.setdefault(d, {})[comp] = float(val)

    def ratio(d, comp):
        if comp == "rigid":
            return 1.0
        name = COMPONENT_RATIO[(d, comp)]
        if name not in ratios:
            raise DataError(f"no elastic/rigid ratio '{name}' (needed for the {comp} part of {d})",
                            key=f"ratios.{name}")
        r = float(ratios[name])
        if not (math.isfinite(r) and r > 0):
            raise DataError(f"ratio '{name}' must be positive, got {r}", key=f"ratios.{name}")
        return 1.0 / r if inverse else r

    out = dict(derivatives)
    for d, rest_comp in REST_COMPONENT.items():
        if d not in derivatives:
            continue
        g = given.get(d, {})
        rest = float(derivatives[d]) - sum(g.values())
        if rest_comp in g:
            rest_comp = "rigid"
        out[d] = sum(v * ratio(d, c) for c, v in g.items()) + rest * ratio(d, rest_comp)
    return out


def aeroelastic_data(aircraft: Aircraft) -> AeroelasticData:
    """The aircraft's ``[controls.aeroelastic]`` data (DataError if it has none)."""
    if aircraft.controls is None:
        raise DataError("no [controls] table: controls-free and aeroelastic analyses need the "
                        "hinge-moment data of docs/aircraft-format.md", source=aircraft.path or aircraft.name,
                        key="controls")
    data = aircraft.controls.aeroelastic
    if data is None:
        raise DataError("no [controls.aeroelastic] table with elastic/rigid ratios "
                        "(see docs/aircraft-format.md)", source=aircraft.path or aircraft.name,
                        key="controls.aeroelastic")
    return data


def _convert(aircraft, data, conditions, inverse):
    want = "elastic" if inverse else "rigid"
    if data.state != want:
        raise ModelError(f"{aircraft.path or aircraft.name}: its derivatives are already "
                         f"{'rigid' if inverse else 'elastic'} ([controls.aeroelastic] derivatives = "
                         f"'{data.state}'); {'rigid_aircraft' if inverse else '--elastic / elastic_aircraft'} "
                         f"applies to {want} data")
    names = aircraft.condition_names if conditions is None else (
        (conditions,) if isinstance(conditions, str) else tuple(conditions))
    out, new_parts = [], {}
    for n in names:
        cond, parts = _convert_condition(aircraft, aircraft.condition(n), data, inverse)
        out.append(cond)
        if parts:
            new_parts[n] = parts
    new_state = "rigid" if inverse else "elastic"
    controls = replace(aircraft.controls, aeroelastic=replace(data, state=new_state, parts=new_parts))
    label = "rigid airframe (phugoid.linear.aeroelastic, inverse of the elastic/rigid ratios)" if inverse \
        else "elastic airframe (phugoid.linear.aeroelastic, elastic/rigid ratios)"
    return replace(aircraft, conditions=tuple(out), controls=controls,
                   title=f"{aircraft.title}; {label}" if aircraft.title else label)


def _convert_condition(aircraft, cond: FlightCondition, data: AeroelasticData, inverse: bool) -> FlightCondition:
    if cond.form != "nondimensional":
        raise ModelError(f"{aircraft.path or aircraft.name}: condition '{cond.name}' gives "
                         f"{cond.form} data; aeroelastic ratios apply to nondimensional derivatives only")
    if not (math.isfinite(cond.mach) and math.isfinite(cond.altitude)):
        raise ModelError(f"condition '{cond.name}': the elastic/rigid ratios need its Mach number and altitude")
    try:
        r = data.ratios.at(cond.mach, cond.altitude)
    except ModelError as exc:
        raise ModelError(f"{aircraft.path or aircraft.name}: condition '{cond.name}': {exc}") from None
    parts = dict(data.parts.get(cond.name, {}))
    try:
        d = correct_derivatives(cond.derivatives, r, parts, inverse=inverse)
        new_parts = convert_parts(parts, r, inverse=inverse)
    except DataError as exc:
        raise DataError(str(exc), source=aircraft.path or aircraft.name, condition=cond.name) from None
    what = "rigid" if inverse else "elastic"
    title = f"{cond.title} [{what}, phugoid.linear.aeroelastic]" if cond.title else f"{what} airframe"
    return replace(cond, derivatives=d, title=title), new_parts


def convert_parts(parts: Mapping, ratios: Mapping, *, inverse: bool = False) -> dict:
    """The parts themselves in the other state: part x ratio (or / ratio with ``inverse``)."""
    out = {}
    for key, v in parts.items():
        d, _, comp = key.rpartition("_")
        if comp == "rigid":
            out[key] = float(v)
            continue
        r = float(ratios[COMPONENT_RATIO[(d, comp)]])
        out[key] = float(v) / r if inverse else float(v) * r
    return out


def elastic_aircraft(aircraft: Aircraft, *, data: AeroelasticData | None = None, conditions=None) -> Aircraft:
    """A new Aircraft whose conditions carry elastic-airframe derivatives.

    Parameters
    ----------
    aircraft : Aircraft
        With rigid derivatives (``[controls.aeroelastic] derivatives = "rigid"``).
    data : AeroelasticData, optional
        Default: the aircraft's own ``[controls.aeroelastic]``.
    conditions : str or sequence of str, optional
        Only these conditions (the result holds only them); default all.

    Raises
    ------
    ModelError
        The data are already elastic, or a condition lies outside the ratio grid.

    Notes
    -----
    :func:`correct_derivatives` at each condition's Mach number and altitude
    (bilinear interpolation in :class:`ElasticRatios`).  XV-5A report section
    3.1-3.2, Tables 3.1 and 3.2.
    """
    return _convert(aircraft, data if data is not None else aeroelastic_data(aircraft), conditions, False)


def rigid_aircraft(aircraft: Aircraft, *, data: AeroelasticData | None = None, conditions=None) -> Aircraft:
    """The inverse of :func:`elastic_aircraft`: rigid derivatives from elastic ones (e.g. the XV-5A's
    Table 3.3 data); same parameters."""
    return _convert(aircraft, data if data is not None else aeroelastic_data(aircraft), conditions, True)


def static_margin(cond: FlightCondition) -> float:
    """dC_m/dC_L = C_m_alpha / C_L_alpha [-] (negative when stable), the report's static margin."""
    d = cond.derivatives
    if "Cm_alpha" not in d or "CL_alpha" not in d:
        raise ModelError(f"condition '{cond.name}' has no C_m_alpha and C_L_alpha")
    return float(d["Cm_alpha"]) / float(d["CL_alpha"])
