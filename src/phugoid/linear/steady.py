"""Steady-state responses of linear models to constant inputs: x_ss = -A^-1 B u.

The steady values of the states and of every derived output of
:func:`phugoid.linear.transfer.output_row` (flight-path angle, load factors ...)
after constant control or wind inputs, i.e. the DC gains of
:mod:`phugoid.linear.transfer` times the inputs.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phugoid.errors import ModelError
from phugoid.linear.model import LinearModel
from phugoid.linear.modes import _r
from phugoid.linear.transfer import WIND_INPUTS, output_names, output_row, with_wind_inputs

__all__ = ["SteadyState", "steady_state"]


@dataclass(frozen=True)
class SteadyState:
    """Steady-state response x_ss = -A^-1 B u to constant inputs.

    Attributes
    ----------
    inputs : dict
        Input name -> constant value [input units].
    outputs : dict
        Output name -> steady value [output units, see ``units``].
    units : dict
    """

    inputs: dict
    outputs: dict
    units: dict
    name: str = ""

    def to_dict(self) -> dict:
        return {"inputs": dict(self.inputs), "outputs": {k: _r(v, 8) for k, v in self.outputs.items()},
                "units": dict(self.units)}


def steady_state(model: LinearModel, inputs: dict) -> SteadyState:
    """Steady-state response of every available output to constant inputs.

    Parameters
    ----------
    model : LinearModel
    inputs : dict
        Input name -> constant value, e.g. ``{"throttle": 0.1}`` [input units].

    Raises
    ------
    ModelError
        For an unknown input, or a singular A (a neutral root: no steady state).

    Notes
    -----
    0 = A x + B u, so x = -A^-1 B u (the DC gains times the inputs).
    """
    if any(k in WIND_INPUTS[model.axes] for k in inputs) and not set(WIND_INPUTS[model.axes]) <= set(model.inputs):
        model = with_wind_inputs(model)
    u = np.zeros(model.B.shape[1])
    for k, v in inputs.items():
        u[model.input_index(k)] = float(v)
    if abs(np.linalg.det(model.A)) < 1e-14 * max(1.0, np.max(np.abs(model.A))) ** model.n_states:
        raise ModelError("the model has a root at the origin (neutral mode); it has no steady state")
    x = -np.linalg.solve(model.A, model.B @ u)
    outs, units = {}, {}
    for name in output_names(model):
        c, d, unit = output_row(model, name)
        outs[name] = float(c @ x + d @ u)
        units[name] = unit
    return SteadyState(inputs=dict(inputs), outputs=outs, units=units, name=model.name)
