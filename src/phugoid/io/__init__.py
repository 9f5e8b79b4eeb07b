"""Files in and out: the aircraft TOML schema and loader (``schema``, ``aircraft_toml``, ``controls``),
input CSV (``inputs_csv``), output files checked before the work and written together (``outputs``),
plain-text tables (``tables``)."""
