"""Many flight conditions at once: envelope sweeps and parameter studies.

* :mod:`phugoid.envelope.sweep`: :func:`~phugoid.envelope.sweep.sweep`, modes over a Mach x altitude
  (x weight x c.g.) grid, vectorised (:mod:`phugoid.core.envelope`, :mod:`phugoid.core.modal`);
  helpers in ``tabulated`` (derivative tables), ``buildup`` (level-flight build-up), ``trimmed``
  (``trim=True``: the nonlinear model trimmed at every point), ``result`` (:class:`SweepResult`) and
  ``progress``;
* :mod:`phugoid.envelope.study`: :func:`~phugoid.envelope.study.parameter_study`, modes against one or two
  varied parameters (:func:`phugoid.linear.conditions.vary_condition`).
"""
