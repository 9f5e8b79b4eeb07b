"""`phugoid explore` in a real browser: headless Chromium (Debian's) driven by Playwright.

The command is started as a user starts it (``phugoid explore boeing747 -c cruise_high --port 0
--no-browser``, on 127.0.0.1); the test loads the page, drags the Cm_alpha slider to its end and
checks that the short-period omega_n shown is what ``phugoid modes`` gives for the modified file,
that the short period's Level cell changes colour (it crosses the Category B damping boundary,
MIL-F-8785C 3.2.2.1.2: zeta_sp >= 0.30 for Level 1), that the pole map is drawn, that every
request went to the app's own 127.0.0.1 port, the error paths, save-as and the URL state.  The
latency from the click on the slider's track to the updated numbers is printed (the benchmark,
benchmarks/bench_explore.py, asserts it).
"""
import io
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import parse_qsl, urlparse

import numpy as np
import pytest

from test_explore import cli_modes, modified_747_file

EXE = Path(sys.executable).with_name("phugoid")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
#: Level cell colours (phugoid.explore.views.LEVEL_COLOURS) as the browser reports them.
LEVEL1_RGB, LEVEL2_RGB = "rgb(183, 225, 176)", "rgb(255, 224, 138)"
#: Short-period marker colour (phugoid.explore.plots.MODE_COLOURS) [RGB].
SP_RGB = (0xd6, 0x27, 0x28)

# Bokeh 3 draws every component in its own shadow root: find an element through all of them.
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

# The page's JavaScript: time from the last pointerdown to the next change of the omega_n cell.
LATENCY_JS = """() => {
  const cell = window.__deep('.ph-modes').shadowRoot.querySelector('#wn-short_period');
  window.__ph = {t0: null, t1: null, text: cell.textContent};
  document.addEventListener('pointerdown', () => { window.__ph.t0 = performance.now(); window.__ph.t1 = null; },
                            true);
  new MutationObserver(() => {
    const c = window.__deep('.ph-modes').shadowRoot.querySelector('#wn-short_period');
    if (c && c.textContent !== window.__ph.text && window.__ph.t1 === null) {
      window.__ph.t1 = performance.now(); window.__ph.text = c.textContent; }
  }).observe(window.__deep('.ph-modes').shadowRoot, {subtree: true, childList: true,
                                                               characterData: true});
}"""


def _chromium():
    exe = shutil.which("chromium") or ("/usr/bin/chromium" if os.path.exists("/usr/bin/chromium") else None)
    if exe is None:
        pytest.skip("Chromium not installed (Debian: apt-get install -y chromium); browser test skipped")
    try:
        import playwright.sync_api  # noqa: F401 - only whether it imports
    except ImportError:
        pytest.skip("Playwright for Python not installed (pip install playwright; its browser download is "
                    "not needed: the system Chromium is used); browser test skipped")
    pytest.importorskip("bokeh", reason="Bokeh not installed (pip install 'phugoid[explore]')")
    return exe


@pytest.fixture(scope="module")
def app():
    """(url, process) of `phugoid explore` on a free 127.0.0.1 port; stopped by its pid at the end."""
    _chromium()
    proc = subprocess.Popen([str(EXE), "explore", "boeing747", "-c", "cruise_high", "--port", "0", "--no-browser"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, stdin=subprocess.DEVNULL)
    line = proc.stdout.readline()
    m = re.search(r"at (http://127\.0\.0\.1:\d+/) \(bound to 127\.0\.0\.1, this machine only\)", line)
    if m is None:
        proc.kill()
        pytest.fail(f"no start line: {line!r} {proc.stderr.read()[-2000:]}")
    yield m.group(1), proc
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()


@pytest.fixture(scope="module")
def browser():
    exe = _chromium()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=exe, headless=True, args=CHROMIUM_ARGS)
        yield b
        b.close()


def open_page(browser, url, requests):
    page = browser.new_page(viewport={"width": 1400, "height": 1100})
    page.on("request", lambda r: requests.append(r.url))
    page.add_init_script(DEEP_JS)
    page.goto(url)
    page.wait_for_selector(".ph-modes >> #wn-short_period", timeout=30000)
    return page


def text(page, sel):
    return page.locator(sel).inner_text().strip()


def level_colour(page):
    return page.locator(".ph-modes >> #level-short_period").evaluate("e => getComputedStyle(e).backgroundColor")


def wait_change(page, sel, old, timeout=10.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        now = text(page, sel)
        if now != old:
            return now
        time.sleep(0.01)
    raise AssertionError(f"{sel} still {old!r} after {timeout} s")


def share_query(page) -> dict:
    href = page.locator(".ph-share >> #share-link").get_attribute("href")
    return dict(parse_qsl(urlparse(href).query))


def test_slider_moves_numbers_level_colour_and_pole_map(app, browser, tmp_path):
    url, _ = app
    requests = []
    page = open_page(browser, url, requests)
    assert text(page, ".ph-modes >> #wn-short_period") == "1.322"       # the file's value
    assert level_colour(page) == LEVEL1_RGB
    page.evaluate(LATENCY_JS)
    handle = page.locator(".ph-slider-Cm_alpha >> .noUi-handle")
    handle.scroll_into_view_if_needed()
    box = handle.bounding_box()
    base = page.locator(".ph-slider-Cm_alpha >> .noUi-base").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(base["x"] - 40, box["y"] + box["height"] / 2, steps=8)   # past the left end: -2.4
    page.mouse.up()
    wn = wait_change(page, ".ph-modes >> #wn-short_period", "1.322")
    time.sleep(0.5)                              # let the last moves of the drag arrive
    wn = text(page, ".ph-modes >> #wn-short_period")
    state = share_query(page)
    assert state["Cm_alpha"] == "-2.4" and state["aircraft"] == "boeing747"
    cli = cli_modes(modified_747_file(tmp_path, -2.4))
    sp = next(m for m in cli["longitudinal"]["modes"] if m["name"] == "short_period")
    assert wn == f"{sp['wn']:.4g}"
    assert level_colour(page) == LEVEL2_RGB and text(page, ".ph-modes >> #level-short_period") == "2"
    # the pole map is drawn: its canvas has the short-period marker colour
    from PIL import Image
    png = page.locator(".ph-poles-longitudinal").screenshot()
    img = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=int)
    hits = int(np.sum(np.all(np.abs(img - np.array(SP_RGB)) < 30, axis=-1)))
    assert hits > 20, f"{hits} short-period-coloured pixels in the pole map"
    # a click on the track: the latency to the updated numbers, as measured in the page
    shot = os.environ.get("PHUGOID_EXPLORE_SCREENSHOT")      # docs/figures/explore.png is made so
    if shot:
        page.screenshot(path=shot)
    old = text(page, ".ph-modes >> #wn-short_period")
    time.sleep(0.35)                             # noUiSlider ignores a tap during the last one's 300 ms animation
    page.mouse.click(base["x"] + 0.75 * base["width"], base["y"] + base["height"] / 2)
    wait_change(page, ".ph-modes >> #wn-short_period", old)
    lat = page.evaluate("() => window.__ph.t1 - window.__ph.t0")
    print(f"\nexplore: slider click -> numbers updated in {lat:.1f} ms (in the test's browser)")
    assert lat > 0
    hosts = {urlparse(u).netloc for u in requests if not u.startswith("data:")}
    assert hosts == {urlparse(url).netloc}, hosts
    page.close()


def test_invalid_value_and_bad_file_show_why_and_keep_the_state(app, browser, tmp_path):
    url, _ = app
    page = open_page(browser, url, [])
    wn = text(page, ".ph-modes >> #wn-short_period")
    box = page.locator(".ph-set >> input")
    box.fill("mass=0")
    box.press("Enter")
    page.wait_for_selector(".ph-message >> #error", timeout=10000)
    msg = text(page, ".ph-message >> #error")
    assert "mass = 0" in msg and "outside the sensible range" in msg and "kept the last valid state" in msg
    assert text(page, ".ph-modes >> #wn-short_period") == wn
    bad = tmp_path / "broken.toml"
    bad.write_text("name = 'x'\nunits = \n")
    f = page.locator(".ph-file >> input")
    f.fill(str(bad))
    f.press("Enter")
    page.wait_for_function("() => window.__deep('.ph-message').shadowRoot.textContent"
                           ".includes('not valid TOML')", timeout=10000)
    msg = text(page, ".ph-message >> #error")
    assert str(bad) in msg and "not valid TOML" in msg and "\n" not in msg
    assert text(page, ".ph-modes >> #wn-short_period") == wn
    page.close()


def test_save_as_and_url_state(app, browser, tmp_path):
    url, _ = app
    page = open_page(browser, url + "?aircraft=boeing747&condition=cruise_high&Cm_alpha=-2.4&mass=300000", [])
    page.wait_for_function("() => window.__deep('.ph-modes').shadowRoot"
                           ".querySelector('#level-short_period').textContent === '2'", timeout=10000)
    wn = text(page, ".ph-modes >> #wn-short_period")
    assert share_query(page)["mass"] == "300000"
    out = tmp_path / "mine.toml"
    page.locator(".ph-save-path >> input").fill(str(out))
    page.locator(".ph-save-path >> input").press("Enter")
    page.locator(".ph-save >> button").click()
    page.wait_for_function("() => window.__deep('.ph-message').shadowRoot.textContent"
                           ".includes('saved')", timeout=10000)
    cli = cli_modes(out)
    sp = next(m for m in cli["longitudinal"]["modes"] if m["name"] == "short_period")
    assert wn == f"{sp['wn']:.4g}"
    page.locator(".ph-save >> button").click()                 # again: the file exists now
    page.wait_for_function("() => window.__deep('.ph-message').shadowRoot.textContent"
                           ".includes('refusing')", timeout=10000)
    assert json.loads(json.dumps(cli))["condition"] == "cruise_high"
    page.close()
