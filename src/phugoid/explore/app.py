"""The explorer's Bokeh document: widgets, layout and the per-move update.

:class:`Explorer` holds one browser session: the aircraft and condition chosen, the slider values
and the last valid :class:`~phugoid.explore.compute.Snapshot`.  A slider move schedules one
update on the next tick (moves that arrive before it are coalesced into it); the update builds the
modified condition (:func:`phugoid.explore.state.modified_condition`), analyses it
(:func:`phugoid.explore.compute.analyse`) and redraws.  A value that makes the model invalid is
refused: its reason is shown, the slider goes back and the last valid state stays on the page.
"""
from __future__ import annotations

from bokeh.layouts import column, row
from bokeh.models import Button, Div, Select, Slider, TextInput

from phugoid.errors import PhugoidError
from phugoid.explore import compute as C
from phugoid.explore import state as S
from phugoid.explore import views as V
from phugoid.explore.plots import PoleMap, ResponsePlot
from phugoid.explore.save import save_aircraft
from phugoid.io.aircraft_toml import builtin_names, load_aircraft

__all__ = ["Explorer"]

FILE_CHOICE = "(a file: type its path)"
CLASSES = ("I", "II-C", "II-L", "III", "IV")


def _w(cls, key, **kw):
    """A widget whose host element has the CSS class ``ph-KEY`` (the browser test finds it so)."""
    return cls(name=key, css_classes=[f"ph-{key}"], **kw)


def _fmt_spec(s: S.Slider) -> str:
    return "0,0.[" + "0" * (s.decimals + 3) + "]"


class Explorer:
    """One session of the page (module notes)."""

    def __init__(self, doc, *, aircraft: str, condition: str | None, query: dict, default: str | None = None,
                 default_condition: str | None = None):
        self.doc = doc
        self.quiet = False
        self.pending = False
        self.generation = 0
        self.errors: list = []
        self.shown: list = []
        self.snapshot_notes = ()
        self.load_errors: list = []
        self.ref, self.aircraft, self.cond = None, None, None
        self.sliders, self.widgets, self.values = (), {}, {}
        self.snapshot, self.last_good = None, {}
        self.inputs = {}
        self.message, self.modes_div = _w(Div, "message", width=880), _w(Div, "modes", width=880, height=200)
        self.sens_div, self.share = _w(Div, "sensitivities", width=430), _w(Div, "share", width=880)
        self.lon_map, self.lat_map = PoleMap("longitudinal"), PoleMap("lateral")
        self.response = ResponsePlot()
        self.aircraft_select = _w(Select, "aircraft", title="aircraft", options=builtin_names() + [FILE_CHOICE],
                                  width=200)
        self.file_input = _w(TextInput, "file", title="aircraft file (Enter to load)", width=300,
                             placeholder="path/to/aircraft.toml")
        self.condition_select = _w(Select, "condition", title="condition", width=160)
        self.class_select = _w(Select, "class", title="class", options=["(file)", *CLASSES], value="(file)", width=80)
        self.category_select = _w(Select, "category", title="category", options=["(file)", "A", "B", "C"],
                                  value="(file)", width=80)
        self.mode_select = _w(Select, "mode", title="sensitivities of", options=list(C.MODES), value="short_period",
                              width=160)
        self.input_select = _w(Select, "input", title="input", width=330)
        self.set_input = _w(TextInput, "set", title="set NAME=VALUE (Enter)", width=260,
                            placeholder="e.g. Cm_alpha=-1.2 or mass=0")
        self.reset_button = _w(Button, "reset", label="reset all to the file's values", width=220)
        self.save_input = _w(TextInput, "save-path", title="save as (a new .toml file)", width=300)
        self.save_button = _w(Button, "save", label="save as", width=80)
        self.slider_box = column(width=380, height=760, styles={"overflow-y": "auto"}, css_classes=["ph-sliders"])
        for w, cb in ((self.aircraft_select, self._on_aircraft), (self.file_input, self._on_file),
                      (self.condition_select, self._on_condition), (self.class_select, self._on_option),
                      (self.category_select, self._on_option), (self.mode_select, self._on_option),
                      (self.input_select, self._on_option), (self.set_input, self._on_set)):
            w.on_change("value", cb)
        self.reset_button.on_click(self._on_reset)
        self.save_button.on_click(self._on_save)
        self.layout = row(
            column(row(self.aircraft_select, self.condition_select), self.file_input,
                   row(self.class_select, self.category_select, self.set_input), self.reset_button,
                   self.slider_box),
            column(self.message, row(self.lon_map.figure, self.lat_map.figure), self.modes_div,
                   row(column(self.mode_select, self.sens_div), column(self.input_select, self.share,
                                                                     row(self.save_input, self.save_button))),
                   self.response.figure))
        if not self.open(aircraft, condition, query) and default is not None and default != aircraft:
            self.open(default, default_condition)
        if self.aircraft is None:
            self.layout = column(self.message)

    # -- choosing an aircraft and a condition --------------------------------------------------
    def open(self, ref: str, condition: str | None, query: dict | None = None) -> bool:
        """Load ``ref`` (built-in name or file) at ``condition``; on failure keep what was shown."""
        try:
            ac = load_aircraft(ref)
            cond = ac.condition(condition if condition else (None if len(ac.conditions) == 1
                                                             else ac.conditions[0].name))
        except PhugoidError as exc:
            self.load_errors = [exc]
            self._show(self.load_errors)
            return False
        self.ref, self.aircraft, self.cond = ref, ac, cond
        self.sliders = S.sliders(ac, cond)
        values, errors = S.parse_assignments((query or {}).items(), self.sliders)
        self.values = {s.key: s.value for s in self.sliders}
        self.inputs = C.response_inputs(ac, cond)
        self.quiet = True
        try:
            if ref in builtin_names():
                self.aircraft_select.value = ref
            else:
                self.aircraft_select.value, self.file_input.value = FILE_CHOICE, ref
            self.condition_select.options = list(ac.condition_names)
            self.condition_select.value = cond.name
            self.input_select.options = list(self.inputs) or ["(none)"]
            wanted = (query or {}).get("input")
            self.input_select.value = wanted if wanted in self.inputs else self.input_select.options[0]
            if (query or {}).get("mode") in C.MODES:
                self.mode_select.value = query["mode"]
            self._build_sliders()
        finally:
            self.quiet = False
        base = self._analyse(cond)
        self.lon_map.reset(base)
        self.lat_map.reset(base)
        self.last_good = dict(self.values)
        self.errors, self.load_errors = self.load_errors + errors, []
        self._set_values(values)
        self.update()
        return True

    def _build_sliders(self):
        kids, self.widgets = [], {}
        group = None
        for s in self.sliders:
            if s.group != group:
                group = s.group
                kids.append(Div(text=f"<b>{group}</b>", width=360))
            w = _w(Slider, f"slider-{s.key}", start=s.start, end=s.end, value=s.value, step=s.step,
                   format=_fmt_spec(s), width=300, title=f"{s.label}, file {s.value:.6g}")
            w.on_change("value", lambda attr, old, new, key=s.key: self._on_slider(key, new))
            b = _w(Button, f"reset-{s.key}", label="\u21ba", width=34)
            b.on_click(lambda event, key=s.key: self._set_values({key: self._slider(key).value}))
            self.widgets[s.key] = w
            kids.append(row(w, b))
        if not self.sliders:
            kids.append(Div(text="this condition gives its state matrix directly: nothing to vary", width=360))
        self.slider_box.children = kids

    def _slider(self, key) -> S.Slider:
        return next(s for s in self.sliders if s.key == key)

    # -- callbacks -----------------------------------------------------------------------------
    def _on_aircraft(self, attr, old, new):
        if not self.quiet and new != FILE_CHOICE:
            self.open(new, None)

    def _on_file(self, attr, old, new):
        if not self.quiet and new.strip():
            self.open(new.strip(), None)

    def _on_condition(self, attr, old, new):
        if not self.quiet and self.aircraft is not None and new != self.cond.name:
            self.open(self.ref, new)

    def _on_option(self, attr, old, new):
        if not self.quiet:
            self.schedule()

    def _on_slider(self, key, new):
        if self.quiet:
            return
        self.values[key] = S.snap(self._slider(key), new)
        self.schedule()

    def _on_set(self, attr, old, new):
        if self.quiet or not new.strip():
            return
        pairs = [w.split("=", 1) if "=" in w else (w, "") for w in new.replace(",", " ").split()]
        values, errors = S.parse_assignments([(k.strip(), v) for k, v in pairs], self.sliders)
        self.errors = errors
        self._set_values(values)
        self.update()

    def _on_reset(self):
        self._set_values({s.key: s.value for s in self.sliders})
        self.update()

    def _on_save(self):
        try:
            ch = {k: (self._slider(k).value, v) for k, v in S.changed(self.sliders, self.last_good).items()}
            p = save_aircraft(self.aircraft, self.snapshot.condition, self.save_input.value, ch)
        except PhugoidError as exc:
            self._show([exc])
            return
        self._show([], [f"saved {p} ({len(ch)} value(s) changed); it loads with phugoid.load_aircraft"])

    # -- the update ----------------------------------------------------------------------------
    def _set_values(self, values: dict):
        """Put ``values`` (by key) on the sliders without triggering an update per slider."""
        self.quiet = True
        try:
            for k, v in values.items():
                self.values[k] = float(v)
                w = self.widgets.get(k)
                if w is not None:
                    s = self._slider(k)
                    w.start, w.end = min(s.start, float(v)), max(s.end, float(v))
                    w.value = float(v)
        finally:
            self.quiet = False

    def schedule(self):
        """One update on the next tick, however many moves arrive before it."""
        if not self.pending:
            self.pending = True
            self.doc.add_next_tick_callback(self._tick)

    def _tick(self):
        self.pending = False
        self.update()

    def _grading(self, cond):
        cls, cat = C.grading(self.aircraft, cond)
        pick = (lambda w, v: v if w.value == "(file)" else w.value)
        return pick(self.class_select, cls), pick(self.category_select, cat)

    def _analyse(self, cond):
        cls, cat = self._grading(cond)
        return C.analyse(self.aircraft, cond, aircraft_class=cls, category=cat, mode=None, flown=None)

    def update(self):
        """Recompute from the slider values; an invalid state is refused and the last valid one kept.

        The mode table, Levels and pole maps go out first; the sensitivities and the response follow
        on the next tick (:meth:`_details`), unless another move came in between."""
        try:
            cond = S.modified_condition(self.aircraft, self.cond, self.values)
            snap = self._analyse(cond)
        except PhugoidError as exc:
            bad = S.changed(self.sliders, {k: v for k, v in self.values.items() if self.last_good.get(k) != v})
            said = ", ".join(f"{k} = {v:.6g}" for k, v in bad.items())
            self._set_values(dict(self.last_good))
            self._show(self.errors + [f"{said + ': ' if said else ''}{exc}; kept the last valid state"])
            self.errors = []
            return
        self.snapshot, self.last_good = snap, dict(self.values)
        self.generation += 1
        self.doc.hold("combine")        # the numbers first, in a message of their own
        try:
            self.modes_div.text = V.mode_table_html(snap)
            self._share()
            self._show(self.errors, snap.notes)
        finally:
            self.doc.unhold()
        self.doc.hold("combine")
        try:
            self.lon_map.update(snap)
            self.lat_map.update(snap)
        finally:
            self.doc.unhold()
        self.shown, self.errors = list(self.errors), []
        self.doc.add_next_tick_callback(lambda g=self.generation: self._details(g))

    def _details(self, generation):
        if generation != self.generation:      # a newer move is on its way
            return
        self.snapshot_notes = self.snapshot.notes
        snap = C.details(self.aircraft, self.snapshot, mode=self.mode_select.value,
                         flown=self.inputs.get(self.input_select.value))
        self.snapshot = snap
        self.doc.hold("combine")
        try:
            self.sens_div.text = V.sensitivity_html(snap)
            self.response.update(snap, self.input_select.value)
            if snap.notes != self.snapshot_notes:
                self._show(self.shown, snap.notes)
        finally:
            self.doc.unhold()

    def _share(self):
        extra = {"input": self.input_select.value} if self.input_select.value in self.inputs else {}
        if self.mode_select.value != "short_period":
            extra["mode"] = self.mode_select.value
        q = S.query_text(self.ref, self.cond.name, self.values, self.sliders, extra=extra)
        self.share.text = (f'<span style="font:12px sans-serif">shareable link: <a id="share-link" '
                           f'href="?{V.html.escape(q)}">?{V.html.escape(q)}</a></span>')

    def _show(self, errors, notes=()):
        self.message.text = V.message_html(errors, notes)
