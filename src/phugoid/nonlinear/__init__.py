"""The nonlinear aircraft: aerodynamic and thrust model, equations of motion, trim, linearisation, simulation.

* :mod:`~phugoid.nonlinear.tables`, :mod:`~phugoid.nonlinear.thrust`, :mod:`~phugoid.nonlinear.aero`: the
  coefficient build-up (derivatives about a reference, optional tables or callables) and the thrust law;
* :mod:`~phugoid.nonlinear.model`: :class:`NonlinearModel`, the state equations of :mod:`phugoid.core.eom`
  (body, hybrid and 12-state forms) with that model;
* :mod:`~phugoid.nonlinear.trim` (with ``trim_point``, ``trim_solver``, ``turn``, ``grid``): steady flight
  as the minimum of the trim-error cost (Stengel (2014a)); level, climbing, turning; grids and batches;
* :mod:`~phugoid.nonlinear.linearize`: F, G, L by central differences or analytically (Stengel (2012));
* :mod:`~phugoid.nonlinear.simulate`: integration from a trim point to a
  :class:`~phugoid.linear.timehistory.TimeHistory` (:mod:`~phugoid.nonlinear.history`: perturbations
  from the trim trajectory and the derived outputs);
* :mod:`~phugoid.nonlinear.compiled`: the model packed for the compiled kernels of ``core.flight_rhs``
  (the equations) and ``core.flight_loops`` (fixed-step RK4, Jacobians, Newton trim), numba, and the
  choice of backend (``backend="auto" | "numba" | "numpy"`` of simulate, trim, linearize and the batches).

Use them through :mod:`phugoid` (``phugoid.nonlinear_model``, ``phugoid.trim``, ``phugoid.linearize``,
``phugoid.simulate_nonlinear``).
"""
