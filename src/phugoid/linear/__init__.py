"""Linear models of an aircraft and everything computed from them.

* :mod:`~phugoid.linear.model`: :class:`LinearModel` (x_dot = A x + B u with names and units);
* :mod:`~phugoid.linear.forms`: the textbook forms from an aircraft's data (:mod:`phugoid.core.linear`,
  :mod:`phugoid.core.derivatives`); :mod:`~phugoid.linear.conditions`: conditions with inputs varied;
* :mod:`~phugoid.linear.single`: one condition's model in Python floats, the fast path of ``forms``
  (:mod:`phugoid.core.linear` ``*_scalar``, :mod:`phugoid.core.derivatives`);
* :mod:`~phugoid.linear.modes`: eigenvalues and the named modes (:mod:`phugoid.core.eigen`);
* :mod:`~phugoid.linear.approx`: second-order and lateral approximations (:mod:`phugoid.core.approx`);
* :mod:`~phugoid.linear.transfer`, :mod:`~phugoid.linear.steady`: transfer functions, characteristic
  equation, Routh-Hurwitz, steady state (:mod:`phugoid.core.cramer`, :mod:`phugoid.core.routh`);
* :mod:`~phugoid.linear.sensitivity`: eigenvalue sensitivities (:mod:`phugoid.core.sensitivity`);
* :mod:`~phugoid.linear.response`, :mod:`~phugoid.linear.timehistory`: time responses
  (:mod:`phugoid.core.lsim`, inputs from :mod:`phugoid.core.inputs`);
* :mod:`~phugoid.linear.controls_free`, :mod:`~phugoid.linear.aeroelastic`: free control surfaces and
  elastic corrections (:mod:`phugoid.core.controls_free`).

Use them through :mod:`phugoid` (``phugoid.longitudinal_model``, ``phugoid.find_modes`` ...).
"""
