"""The explorer in a real browser: a notebook served by Voila on localhost, opened in
headless Chromium through Selenium and chromedriver; a slider is dragged and the
seat a_w the page shows is checked against the Python API for the values the page
reports.

Chromium and chromedriver come from the system's package manager
(``apt-get install chromium chromium-driver``), Voila and Selenium from the
``[e2e]`` extra; ``.ci/run`` installs all of them. Without them the test is
skipped, except under ``CI=true``, where a skip would hide a missing install
and is a failure instead.
"""

import importlib.util
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
NAME = "k_fs"            # the slider moved: the model's own symbol, checked below to be a seat value


def _missing() -> list:
    out = [p for p in (CHROMIUM, CHROMEDRIVER) if not os.path.exists(p)]
    out += [m for m in ("voila", "selenium", "ipywidgets", "ipykernel") if importlib.util.find_spec(m) is None]
    return out


def _require():
    missing = _missing()
    if not missing:
        return
    reason = (f"browser test needs {', '.join(missing)} (apt-get install chromium chromium-driver; "
              f"pip install 'aircraft_ss[e2e]')")
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(f"CI=true: {reason}; .ci/run installs them, so this is a broken install")
    pytest.skip(reason)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _notebook(path: Path):
    import nbformat

    code = ("import aircraft_ss\n"
            f"ex = aircraft_ss.explore(aircraft_ss.paper_model(), [{NAME!r}])\n"
            "ex")
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(code)])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)


def _wait_http(url, proc, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if proc.poll() is not None:
            return False
        try:
            with urllib.request.urlopen(url, timeout=2):
                return True
        except urllib.error.HTTPError:
            return True                      # the server answers
        except OSError:
            time.sleep(0.2)
    return False


@pytest.fixture
def served():
    """(url, log path) of a Voila server of the explorer notebook, stopped afterwards."""
    _require()
    work = Path(tempfile.mkdtemp(prefix="ass-e2e-"))
    _notebook(work / "explorer.ipynb")
    port = _free_port()
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
               MPLBACKEND="Agg", JUPYTER_CONFIG_DIR=str(work / "config"),
               JUPYTER_RUNTIME_DIR=str(work / "runtime"), JUPYTER_DATA_DIR=str(work / "data"),
               JUPYTER_PLATFORM_DIRS="1", PYDEVD_DISABLE_FILE_VALIDATION="1")
    log = open(work / "voila.log", "w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "voila", "explorer.ipynb", f"--port={port}", "--no-browser",
         "--Voila.ip=127.0.0.1", "--show_tracebacks=True"],
        cwd=work, env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        url = f"http://127.0.0.1:{port}/"
        if not _wait_http(url + "voila/static/", proc, 30):
            log.flush()
            pytest.fail(f"Voila did not start:\n{(work / 'voila.log').read_text()[-3000:]}")
        yield url, work / "voila.log"
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()
        shutil.rmtree(work, ignore_errors=True)


@pytest.fixture
def browser():
    _require()
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="ass-chromium-")
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", f"--user-data-dir={profile}", "--window-size=1400,1100"):
        opts.add_argument(flag)
    os.environ.setdefault("SE_AVOID_STATS", "true")
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def _settled(read, timeout=10.0):
    """``read()`` once the page holds still: an element redrawn under the reader is read again."""
    from selenium.common.exceptions import StaleElementReferenceException

    end = time.monotonic() + timeout
    while True:
        try:
            return read()
        except StaleElementReferenceException:
            if time.monotonic() > end:
                raise
            time.sleep(0.1)


def _shown_a_w(driver):
    from selenium.webdriver.common.by import By

    def read():
        els = driver.find_elements(By.CSS_SELECTOR, ".ass-seat-aw")
        return float(els[0].get_attribute("data-value")) if els else None

    return _settled(read)


def _text(driver, css):
    from selenium.webdriver.common.by import By

    return _settled(lambda: driver.find_element(By.CSS_SELECTOR, css).text)


def test_dragging_a_slider_shows_the_a_w_the_api_computes(served, browser):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    from aircraft_ss import paper_model
    from aircraft_ss.comfort.randomrunway import random_runway_rms
    from aircraft_ss.reporting.explorer import _css, default_symbols

    model = paper_model()
    assert NAME in default_symbols(model)["seat"]
    url, log = served
    t0 = time.monotonic()
    browser.get(url)
    try:
        WebDriverWait(browser, 60).until(lambda d: _shown_a_w(d) is not None)
    except Exception:
        pytest.fail(f"the explorer did not render in {time.monotonic() - t0:.0f} s; page text: "
                    f"{browser.find_element(By.TAG_NAME, 'body').text[:1500]!r}\nVoila log:\n"
                    f"{log.read_text()[-3000:]}")
    start = _shown_a_w(browser)
    assert start == random_runway_rms(model, "C", 10.0).a_w

    # drag the slider's handle to the right, as a user does
    handle = browser.find_element(By.CSS_SELECTOR, f".ass-slider-{_css(NAME)} .noUi-handle")
    ActionChains(browser).click_and_hold(handle).move_by_offset(60, 0).release().perform()
    WebDriverWait(browser, 30).until(lambda d: _shown_a_w(d) not in (None, start))
    shown = _shown_a_w(browser)

    # the page's own account of its values: the with_values(...) call behind the button
    browser.find_element(By.XPATH, "//button[contains(., 'with_values')]").click()
    WebDriverWait(browser, 20).until(lambda d: d.find_elements(By.CSS_SELECTOR, "pre.ass-call"))
    call = _text(browser, "pre.ass-call")
    m = re.fullmatch(rf"model\.with_values\({NAME}=([^,)]+)\)", call.strip())
    assert m, call
    value = float(m.group(1))
    assert value > model.description.value(NAME)           # dragged to the right: stiffer
    expected = random_runway_rms(model.with_values(**{NAME: value}), "C", 10.0).a_w
    assert shown == pytest.approx(expected, rel=1e-12)
    assert _text(browser, ".ass-seat-aw") == f"{expected:.4g}"
    # the label the page prints is the one of that value
    from aircraft_ss.comfort.iso2631 import comfort_label

    verdict = _text(browser, ".ass-verdict")
    assert verdict == comfort_label(expected)
    assert time.monotonic() - t0 < 60, json.dumps({"seconds": time.monotonic() - t0})


def test_a_missing_browser_skips_locally_and_fails_under_ci(monkeypatch):
    module = sys.modules[__name__]
    monkeypatch.setattr(module, "_missing", lambda: ["/usr/bin/chromium"])
    monkeypatch.setenv("CI", "false")
    with pytest.raises(pytest.skip.Exception, match="chromium"):
        _require()
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match="CI=true"):
        _require()
