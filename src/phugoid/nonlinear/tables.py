"""Lookup tables for the nonlinear aerodynamic model.

:class:`Table1D` (y of x) and :class:`Table2D` (z of x, y) interpolate
linearly, hold their end values outside their range, and give the slopes of
the interpolant, which the analytic Jacobians of
:func:`phugoid.nonlinear.linearize.hybrid_jacobians` use.  They replace
parts of the coefficient build-up of :class:`phugoid.nonlinear.aero.AeroModel`
(``tables={"CL": Table1D(alpha, CL), "CD": Table1D(CL, CD), "Cm":
Table2D(alpha, elevator, Cm)}``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phugoid.errors import ModelError

__all__ = ["Table1D", "Table2D"]


@dataclass(frozen=True)
class Table1D:
    """A one-dimensional table y(x), linear interpolation, held constant outside.

    Parameters
    ----------
    x : array_like
        Breakpoints, strictly increasing [SI, rad].
    y : array_like
        Values [-].
    """

    x: np.ndarray
    y: np.ndarray

    def __post_init__(self):
        x = np.array(self.x, dtype=float)
        y = np.array(self.y, dtype=float)
        if x.ndim != 1 or x.size < 2 or y.shape != x.shape:
            raise ModelError(f"Table1D needs x and y of the same length >= 2, got {x.shape} and {y.shape}")
        if np.any(np.diff(x) <= 0) or not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            raise ModelError("Table1D x must be finite and strictly increasing, y finite")
        x.setflags(write=False)
        y.setflags(write=False)
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "y", y)

    def __call__(self, v):
        r = np.interp(v, self.x, self.y)
        return float(r) if np.ndim(r) == 0 else r

    def slope(self, v):
        """dy/dx of the interpolant at ``v`` (0 outside the table)."""
        v = np.asarray(v, dtype=float)
        i = np.clip(np.searchsorted(self.x, v, side="right") - 1, 0, self.x.size - 2)
        s = (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i])
        s = np.where((v < self.x[0]) | (v > self.x[-1]), 0.0, s)
        return float(s) if s.ndim == 0 else s

    @property
    def range(self):
        """(first, last) breakpoint [SI, rad]."""
        return float(self.x[0]), float(self.x[-1])


@dataclass(frozen=True)
class Table2D:
    """A table z(x, y) on a rectangular grid, bilinear, held constant outside.

    Parameters
    ----------
    x : array_like, shape (nx,)
        First argument breakpoints (e.g. alpha [rad]), strictly increasing.
    y : array_like, shape (ny,)
        Second argument breakpoints (e.g. elevator [rad]), strictly increasing.
    z : array_like, shape (nx, ny)
        Values [-].
    """

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray

    def __post_init__(self):
        x, y, z = (np.array(a, dtype=float) for a in (self.x, self.y, self.z))
        if x.ndim != 1 or y.ndim != 1 or x.size < 2 or y.size < 2 or z.shape != (x.size, y.size):
            raise ModelError(f"Table2D needs x (nx >= 2), y (ny >= 2) and z of shape (nx, ny), "
                             f"got {x.shape}, {y.shape}, {z.shape}")
        if np.any(np.diff(x) <= 0) or np.any(np.diff(y) <= 0):
            raise ModelError("Table2D breakpoints must be strictly increasing")
        for a, n in ((x, "x"), (y, "y"), (z, "z")):
            a.setflags(write=False)
            object.__setattr__(self, n, a)

    def _locate(self, grid, v):
        v = np.clip(np.asarray(v, dtype=float), grid[0], grid[-1])
        i = np.clip(np.searchsorted(grid, v, side="right") - 1, 0, grid.size - 2)
        h = grid[i + 1] - grid[i]
        return i, (v - grid[i]) / h, h

    def _eval(self, a, b):
        i, tx, hx = self._locate(self.x, a)
        j, ty, hy = self._locate(self.y, b)
        z = self.z
        z00, z10, z01, z11 = z[i, j], z[i + 1, j], z[i, j + 1], z[i + 1, j + 1]
        val = (1 - tx) * (1 - ty) * z00 + tx * (1 - ty) * z10 + (1 - tx) * ty * z01 + tx * ty * z11
        dx = ((1 - ty) * (z10 - z00) + ty * (z11 - z01)) / hx
        dy = ((1 - tx) * (z01 - z00) + tx * (z11 - z10)) / hy
        a = np.asarray(a, dtype=float)
        b = np.asarray(b, dtype=float)
        dx = np.where((a < self.x[0]) | (a > self.x[-1]), 0.0, dx)
        dy = np.where((b < self.y[0]) | (b > self.y[-1]), 0.0, dy)
        return val, dx, dy

    def __call__(self, a, b):
        v = self._eval(a, b)[0]
        return float(v) if np.ndim(v) == 0 else v

    def slopes(self, a, b):
        """(dz/dx, dz/dy) at (a, b)."""
        _, dx, dy = self._eval(a, b)
        return (float(dx), float(dy)) if np.ndim(dx) == 0 else (dx, dy)
