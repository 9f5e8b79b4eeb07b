"""The interactive explorer of ``phugoid explore``: sliders on one flight condition, live modes.

* :mod:`~phugoid.explore.state`: the sliders of a condition (ranges from the file's values) and the
  modified condition they give (pure Python, no web stack);
* :mod:`~phugoid.explore.compute`: what the page shows for one state: modes, MIL-F-8785C Levels,
  eigenvalue sensitivities, a linear time response;
* :mod:`~phugoid.explore.save`: the modified aircraft as a phugoid TOML file;
* :mod:`~phugoid.explore.app` and :mod:`~phugoid.explore.server`: the Bokeh document and the
  embedded Bokeh server (Bokeh is imported only there, by the command).

See ``docs/explore.md``.
"""
