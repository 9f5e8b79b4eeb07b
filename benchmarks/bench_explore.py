"""Benchmark: `phugoid explore`, latency from a slider move to the updated numbers, Boeing 747 cruise-high.

The explorer is started as a user starts it (``phugoid explore boeing747 -c cruise_high --port 0
--no-browser``, an embedded Bokeh server on 127.0.0.1) and driven by headless Chromium (Debian's
``/usr/bin/chromium``) through Playwright.  One move is a click on the C_m_alpha slider's track
(press and release at one point; the handle jumps there), alternating between two points so that
every click changes the value.  Its latency, measured in the page, is the time from the
``pointerdown`` event to the change of the short-period omega_n cell of the mode table (the
server builds the modified condition, both axes' models, their modes and MIL-F-8785C Levels, and
sends the table; the pole maps follow in a second message, the sensitivities and the time
response on the next tick).  Median of 15 moves.

Peer: the same recompute by python-control from scratch, ``control.ss`` + ``control.damp`` of
the modified longitudinal and lateral state matrices (phugoid's, given to it for free, not
timed), timed in the same rounds as the browser moves (interleaved, the same count, median).
The ratio ``vs_control`` is python-control's time over the explorer's latency (it is below 1:
the page's latency includes the browser, the websocket and the Levels, which python-control
does not do).  Checked before timing: the omega_n the page shows equals python-control's for
the same matrices to the page's 4 significant digits.  The script asserts latency < 100 ms.

Last line:

    explore: latency_ms=<ms> vs_control=<x>x

(``latency_ms=nan`` when Chromium, Playwright or Bokeh is missing.)

Run: python benchmarks/bench_explore.py   (about 15-25 s)
"""
from __future__ import annotations

import os
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import parse_qsl, urlparse

t0_import = time.perf_counter()
import numpy as np  # noqa: E402

import phugoid  # noqa: E402

t1_import = time.perf_counter()
try:
    import control  # noqa: E402
except ImportError:  # pragma: no cover
    control = None
t2_import = time.perf_counter()

from _timing import fmt, machine  # noqa: E402

MOVES = 15
LIMIT_MS = 100.0
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
DEEP_JS = """window.__deep = (sel) => {
  const walk = (root) => {
    const e = root.querySelector(sel);
    if (e) return e;
    for (const el of root.querySelectorAll('*')) {
      if (el.shadowRoot) { const f = walk(el.shadowRoot); if (f) return f; }
    }
    return null;
  };
  return walk(document);
};"""
LATENCY_JS = """() => {
  const root = window.__deep('.ph-modes').shadowRoot;
  window.__ph = {t0: null, t1: null, text: root.querySelector('#wn-short_period').textContent};
  document.addEventListener('pointerdown', () => { window.__ph.t0 = performance.now(); window.__ph.t1 = null; },
                            true);
  new MutationObserver(() => {
    const c = root.querySelector('#wn-short_period');
    if (c && c.textContent !== window.__ph.text && window.__ph.t1 === null) {
      window.__ph.t1 = performance.now(); window.__ph.text = c.textContent; }
  }).observe(root, {subtree: true, childList: true, characterData: true});
}"""


def skip(why):
    print(f"skipped: {why}")
    print("explore: latency_ms=nan vs_control=nanx")
    sys.exit(0)


def main():
    print(f"imports: numpy + phugoid {fmt(t1_import - t0_import)}, control {fmt(t2_import - t1_import)} "
          f"(outside every timed region)")
    print(machine())
    exe = shutil.which("chromium") or ("/usr/bin/chromium" if os.path.exists("/usr/bin/chromium") else None)
    if exe is None:
        skip("Chromium not installed (Debian: apt-get install -y chromium)")
    try:
        from playwright.sync_api import sync_playwright
        import bokeh  # noqa: F401 - only whether it imports
    except ImportError as exc:
        skip(f"{exc.name} not installed (pip install playwright 'phugoid[explore]')")
    if control is None:
        skip("python-control not installed (pip install 'phugoid[control]')")
    ac = phugoid.load_aircraft("boeing747")
    cond = ac.condition("cruise_high")
    Cm = np.eye(4)

    def matrices(cma):
        c = phugoid.vary_condition(ac, cond, derivatives={"Cm_alpha": cma})
        return [np.asarray(b(ac, c).A, dtype=float) for b in (phugoid.longitudinal_model, phugoid.lateral_model)]

    def with_control(As):
        return [control.damp(control.ss(A, np.zeros((4, 1)), Cm, np.zeros((4, 1))), doprint=False) for A in As]

    # the server's share of a move, in Python without a browser (informative, not the ratio)
    from phugoid.explore import compute, state, views
    sl = state.sliders(ac, cond)
    flown = next(iter(compute.response_inputs(ac, cond).values()))
    samples = []
    for k in range(MOVES):
        t = time.perf_counter()
        c = state.modified_condition(ac, cond, {"Cm_alpha": -1.6 - 0.01 * (k + 1)})
        snap = compute.analyse(ac, c, aircraft_class="III", category="B", mode=None)
        views.mode_table_html(snap)
        t_numbers = time.perf_counter() - t
        snap = compute.details(ac, snap, mode="short_period", flown=flown)
        views.sensitivity_html(snap)
        samples.append((t_numbers, time.perf_counter() - t))
    print(f"server side per move (Python, no browser, {len(sl)} sliders): numbers "
          f"{fmt(statistics.median(a for a, _ in samples))}, with sensitivities and response "
          f"{fmt(statistics.median(b for _, b in samples))} (medians of {MOVES})")

    phugoid_exe = Path(sys.executable).with_name("phugoid")
    proc = subprocess.Popen([str(phugoid_exe), "explore", "boeing747", "-c", "cruise_high", "--port", "0",
                             "--no-browser"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            stdin=subprocess.DEVNULL)
    try:
        line = proc.stdout.readline()
        m = re.search(r"at (http://127\.0\.0\.1:\d+/) ", line)
        if m is None:
            raise SystemExit(f"the explorer did not start: {line!r} {proc.stderr.read()[-500:]}")
        url = m.group(1)
        with sync_playwright() as p:
            t = time.perf_counter()
            browser = p.chromium.launch(executable_path=exe, headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1400, "height": 1100})
            page.add_init_script(DEEP_JS)
            page.goto(url)
            page.wait_for_selector(".ph-modes >> #wn-short_period", timeout=30000)
            print(f"browser start and first page load: {fmt(time.perf_counter() - t)} (not timed)")
            page.evaluate(LATENCY_JS)
            track = page.locator(".ph-slider-Cm_alpha >> .noUi-base")
            track.scroll_into_view_if_needed()
            box = track.bounding_box()
            y = box["y"] + box["height"] / 2
            xs = (box["x"] + 0.2 * box["width"], box["x"] + 0.8 * box["width"])

            def move(k):
                cell = page.locator(".ph-modes >> #wn-short_period")
                old = cell.inner_text()
                time.sleep(0.35)                 # noUiSlider ignores a tap during the last one's 300 ms animation
                page.mouse.click(xs[k % 2], y)
                end = time.monotonic() + 10
                while page.evaluate("() => window.__ph.t1") is None:
                    if time.monotonic() > end:
                        raise SystemExit(f"move {k}: the numbers did not change from {old}")
                    time.sleep(0.002)
                time.sleep(0.05)                 # the pole maps, sensitivities and response follow
                href = page.locator(".ph-share >> #share-link").get_attribute("href")
                cma = float(dict(parse_qsl(urlparse(href).query))["Cm_alpha"])
                return page.evaluate("() => window.__ph.t1 - window.__ph.t0"), cell.inner_text(), cma

            # check: the page's omega_n is python-control's for the same matrices (4 significant digits)
            _, shown, cma = move(0)
            wn, _, _ = with_control(matrices(cma)[:1])[0]
            sp = float(np.max(wn))
            print(f"check: Cm_alpha = {cma}: page omega_n_sp {shown} rad/s, python-control {sp:.6g} rad/s")
            if shown != f"{sp:.4g}":
                raise SystemExit("the page's short-period omega_n differs from python-control's")
            ours, theirs = [], []
            As = matrices(cma)

            def peer():
                t = time.perf_counter()
                with_control(As)
                theirs.append((time.perf_counter() - t) * 1e3)

            for k in range(1, MOVES + 1):       # interleaved: peer then page, page then peer, ...
                if k % 2:
                    peer()
                ms, _, cma = move(k)
                ours.append(ms)
                As = matrices(cma)
                if not k % 2:
                    peer()
            browser.close()
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
    lat, pc = statistics.median(ours), statistics.median(theirs)
    print(f"slider move -> numbers updated in the page: median {lat:.1f} ms, range {min(ours):.1f}-{max(ours):.1f} "
          f"ms over {MOVES} moves; python-control ss + damp (both axes) median {pc:.3f} ms")
    if not lat < LIMIT_MS:
        raise SystemExit(f"latency {lat:.1f} ms is not below {LIMIT_MS:g} ms")
    print(f"explore: latency_ms={lat:.1f} vs_control={pc / lat:.3g}x")


if __name__ == "__main__":
    main()
