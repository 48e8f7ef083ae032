"""Headless Chromium for the browser tests (test_replay_browser.py,
test_live_browser.py): Debian's chromium and chromium-driver through
python3-selenium, with software WebGL; animation frames paced by what the compositor presents.

find() returns (selenium's webdriver module, the Chromium binary, the driver
binary), or a reason to skip as a string when one of them is absent.
"""
import os
import shutil


def find():
    try:
        from selenium import webdriver  # noqa: F401
    except ImportError:
        return "python3-selenium is not installed (scripts/install-deps.sh installs it)"
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver_exe = shutil.which("chromedriver") or "/usr/bin/chromedriver"
    if not chromium or not os.path.exists(driver_exe):
        return "chromium or chromium-driver is not installed (scripts/install-deps.sh installs them)"
    return webdriver, chromium, driver_exe


def start(webdriver, chromium, driver_exe, extra=()):
    """A 1200 x 900 headless browser that keeps the page's console log."""
    from selenium.webdriver.chrome.service import Service
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--window-size=1200,900",
              "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
              # no --disable-frame-rate-limit: it lets the page submit frames
              # far faster than software compositing presents them (hundreds
              # a second against ~7), and the backlog then holds the page's
              # main thread, and every script the test runs, for tens of seconds
              *extra):
        options.add_argument(a)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    browser = webdriver.Chrome(service=Service(driver_exe), options=options)
    # software WebGL on a machine whose two cores also run other tests draws
    # slowly: a script then waits for its turn on the page's main thread
    browser.set_script_timeout(120)
    return browser
