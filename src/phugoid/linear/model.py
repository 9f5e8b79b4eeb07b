"""The :class:`LinearModel` domain object: x_dot = A x + B u, with names and units."""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from phugoid.errors import ModelError

_NAN = float("nan")
_new = object.__new__


def _finite(A, B) -> bool:
    """Every entry of A and B finite.  Small matrices (a flight-dynamics model) in one Python-float
    sum, finite when every entry is (a non-finite sum, also that of finite entries that overflows,
    leaves it to the exact test), without numpy's floating-point warnings."""
    if A.size + B.size <= 256 and math.isfinite(sum(A.ravel().tolist()) + sum(B.ravel().tolist())):
        return True
    return bool(np.all(np.isfinite(A)) and np.all(np.isfinite(B)))


@dataclass(frozen=True, init=False)
class LinearModel:
    """A linear time-invariant model ``x_dot = A x + B u`` in SI units and radians.

    Parameters
    ----------
    A : ndarray, shape (n, n)
        State matrix [1/s in consistent SI units].
    B : ndarray, shape (n, m)
        Control matrix; ``m`` may be 0.
    states : tuple of str
        State names, e.g. ``("u", "alpha", "q", "theta")``.
    state_units : tuple of str
        SI unit of each state (``"m/s"``, ``"rad"``, ``"rad/s"``, ``"m"``).
    inputs : tuple of str
        Input names (``"elevator"``, ``"throttle"``, ``"flap"``, ``"aileron"``, ``"rudder"``).
    input_units : tuple of str
        SI unit of each input (``"rad"`` for surfaces; throttle as given).
    axes : str
        ``"longitudinal"`` or ``"lateral"``.
    form : str
        Which textbook form: ``"napolitano"`` (u, alpha, q, theta), ``"body"``
        (u, w, q, theta, Etkin), ``"stability"`` (u, w, q, theta in stability
        axes), ``"hybrid"`` (V, gamma, q, alpha, Stengel), ``"sixth"``
        (adds range x and altitude h), ``"beta"`` (beta, p, r, phi), ``"v"``
        (v, p, r, phi), ``"fifth"`` (adds psi), or ``"matrix"`` (given directly).
    V0 : float
        Reference true airspeed [m/s] (``nan`` if unknown).
    g : float
        Gravitational acceleration [m/s^2].
    name : str
        ``aircraft/condition``.
    rho : float
        Air density at the condition [kg/m^3] (``nan`` if unknown); used for
        equivalent-airspeed ratios such as the dutch roll's phi/v_e.
    """

    A: np.ndarray
    B: np.ndarray
    states: tuple[str, ...]
    state_units: tuple[str, ...]
    inputs: tuple[str, ...] = ()
    input_units: tuple[str, ...] = ()
    axes: str = "longitudinal"
    form: str = "matrix"
    V0: float = float("nan")
    g: float = 9.80665
    name: str = ""
    rho: float = float("nan")

    def __init__(self, A, B, states, state_units, inputs=(), input_units=(), axes="longitudinal", form="matrix",
                 V0=_NAN, g=9.80665, name="", rho=_NAN):
        # the dataclass's own __init__ (fields in this order, same defaults) with the checks of a
        # __post_init__, the fields set in one step (the model of one condition is built in microseconds)
        A = np.asarray(A, dtype=float)
        shape = A.shape
        n = shape[0] if len(shape) == 2 else -1
        if len(shape) != 2 or shape[1] != n:
            raise ModelError(f"A must be square, got shape {A.shape}")
        B = np.asarray(B, dtype=float)
        if B.size == 0:
            B = np.zeros((n, 0))
        bshape = B.shape
        if len(bshape) != 2 or bshape[0] != n:
            raise ModelError(f"B must have {n} rows, got shape {B.shape}")
        m = bshape[1]
        if len(states) != n or len(state_units) != n:
            raise ModelError(f"need {n} state names and units, got {len(states)} and {len(state_units)}")
        if len(inputs) != m or len(input_units) != m:
            raise ModelError(f"need {m} input names and units, got {len(inputs)} and {len(input_units)}")
        if not _finite(A, B):
            raise ModelError("A and B must be finite (no NaN or inf)")
        A.setflags(write=False)
        B.setflags(write=False)
        self.__dict__.update(
            A=A, B=B, states=states if type(states) is tuple else tuple(states),
            state_units=state_units if type(state_units) is tuple else tuple(state_units),
            inputs=inputs if type(inputs) is tuple else tuple(inputs),
            input_units=input_units if type(input_units) is tuple else tuple(input_units),
            axes=axes, form=form, V0=V0, g=g, name=name, rho=rho)

    @classmethod
    def _trusted(cls, A, B, states, state_units, inputs, input_units, axes, form, V0, g, name, rho):
        """The model ``LinearModel(A, B, ...)`` builds, without repeating its checks: for a builder
        (:mod:`phugoid.linear.single`) that made A (n, n) and B (n, m) float64 arrays itself, checked
        every entry finite and passes tuples of n and m names.  ``tests/test_speed_single.py`` checks
        the two equal."""
        A.setflags(write=False)
        B.setflags(write=False)
        self = _new(cls)
        self.__dict__.update(A=A, B=B, states=states, state_units=state_units, inputs=inputs,
                             input_units=input_units, axes=axes, form=form, V0=V0, g=g, name=name, rho=rho)
        return self

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    def state_index(self, name: str) -> int:
        try:
            return self.states.index(name)
        except ValueError:
            raise ModelError(f"model has no state '{name}' (states: {', '.join(self.states)})") from None

    def input_index(self, name: str) -> int:
        try:
            return self.inputs.index(name)
        except ValueError:
            have = ", ".join(self.inputs) or "none"
            raise ModelError(f"model has no input '{name}' (inputs: {have})") from None

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of A [1/s]."""
        return np.linalg.eigvals(self.A)

    def submodel(self, states) -> "LinearModel":
        """The block of A and rows of B for the named states (e.g. a 2x2 approximation)."""
        idx = [self.state_index(s) for s in states]
        return replace(self, A=self.A[np.ix_(idx, idx)], B=self.B[idx, :],
                       states=tuple(self.states[i] for i in idx),
                       state_units=tuple(self.state_units[i] for i in idx), form=self.form + "-block")

    def transform(self, T, states, state_units, *, form: str) -> "LinearModel":
        """The same system in new coordinates z = T x: A' = T A T^-1, B' = T B."""
        T = np.asarray(T, dtype=float)
        Ti = np.linalg.inv(T)
        return replace(self, A=T @ self.A @ Ti, B=T @ self.B, states=tuple(states),
                       state_units=tuple(state_units), form=form)

    def to_statespace(self):
        """A python-control ``StateSpace`` (needs the ``control`` extra), C = I, D = 0."""
        try:
            import control
        except ImportError as exc:  # pragma: no cover - depends on install
            raise ModelError("python-control is not installed: pip install 'phugoid[control]'") from exc
        n, m = self.B.shape
        return control.ss(self.A, self.B, np.eye(n), np.zeros((n, m)),
                          states=list(self.states), inputs=list(self.inputs) or None,
                          outputs=list(self.states))

    def to_dict(self) -> dict:
        return {"A": self.A.tolist(), "B": self.B.tolist(), "states": list(self.states),
                "state_units": list(self.state_units), "inputs": list(self.inputs),
                "input_units": list(self.input_units), "axes": self.axes, "form": self.form,
                "V0": self.V0, "g": self.g, "name": self.name}

    def __repr__(self) -> str:
        rows = [f"LinearModel {self.name!r} ({self.axes}, {self.form}), states "
                + ", ".join(f"{s} [{u}]" for s, u in zip(self.states, self.state_units))]
        if self.inputs:
            rows.append("  inputs " + ", ".join(f"{s} [{u}]" for s, u in zip(self.inputs, self.input_units)))
        with np.printoptions(precision=5, suppress=False, linewidth=120):
            rows.append("  A =\n" + str(self.A))
            if self.B.size:
                rows.append("  B =\n" + str(self.B))
        return "\n".join(rows)
