"""The report in a real browser: Debian's Chromium, headless, driven by Playwright (no
browser download: `make setup` installs chromium). The page must load from disk with no
console error, every image must decode, and the time slider must change what is shown."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest
from playwright.sync_api import Browser, Page, sync_playwright
from test_report import TIMES, write_results

from harness.report.run_report import build_report

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
#: As the machine notes have it: without the background-networking flags Chromium keeps
#: dialling Google's hosts, which this closed network refuses.
ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        yield b
        b.close()


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = write_results(
        tmp_path_factory.mktemp("browser") / "run", dict.fromkeys(["concentration", "MP-PIC"], "ok")
    )
    return build_report(out)


def open_page(browser: Browser, index: Path) -> tuple[Page, list[str], list[str]]:
    """The page, the console errors and page errors it raised, and the requests that
    left the file (there must be none: the page is self-contained)."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    errors: list[str] = []
    outside: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    page.on(
        "request",
        lambda r: outside.append(r.url) if not r.url.startswith(("file:", "data:")) else None,
    )
    page.goto(index.as_uri())
    page.wait_for_load_state("load")
    return page, errors, outside


def canvas_checksum(page: Page, panel: int) -> int:
    return page.evaluate(
        """(i) => {
          const c = document.querySelector('canvas.field[data-panel="' + i + '"]');
          const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
          let s = 0;
          for (let k = 0; k < d.length; k++) s = (s * 31 + d[k]) % 1000000007;
          return s;
        }""",
        panel,
    )


def test_report_loads_without_errors_and_every_image_decodes(browser, report):
    page, errors, outside = open_page(browser, report)
    assert errors == []
    assert outside == []
    images = page.evaluate(
        "() => Array.from(document.images).map(i => [i.alt, i.complete, i.naturalWidth])"
    )
    assert len(images) >= 4, images
    broken = [alt for alt, complete, width in images if not (complete and width > 0)]
    assert broken == []
    # three panels: both methods and their difference, each drawn at its mesh
    sizes = page.evaluate(
        "() => Array.from(document.querySelectorAll('canvas.field')).map(c => [c.width, c.height])"
    )
    assert sizes == [[100, 25]] * 3
    page.close()


def test_the_slider_and_the_arrow_keys_change_the_shown_time(browser, report):
    page, errors, _ = open_page(browser, report)
    written = [float(t) for t in TIMES]
    label = page.locator("#explorer-time")
    assert label.text_content() == f"t = {written[-1]:g} s"  # opens at the last time
    last = canvas_checksum(page, 0), canvas_checksum(page, 2)
    marker = page.locator("line.marker").first.get_attribute("x1")

    page.locator("#explorer-slider").fill("2")  # a range input: fill sets its value
    assert label.text_content() == f"t = {written[2]:g} s"
    assert page.locator(".panel-title").first.text_content() == (
        f"concentration, t = {written[2]:g} s"
    )
    assert (canvas_checksum(page, 0), canvas_checksum(page, 2)) != last
    assert page.locator("line.marker").first.get_attribute("x1") != marker
    visible = page.evaluate(
        "() => Array.from(document.querySelectorAll('g.profile'))"
        ".filter(g => g.style.display !== 'none').map(g => g.dataset.frame)"
    )
    assert visible == ["2"]

    page.locator("body").press("ArrowRight")
    assert label.text_content() == f"t = {written[3]:g} s"
    page.locator("body").press("ArrowLeft")
    page.locator("body").press("ArrowLeft")
    assert label.text_content() == f"t = {written[1]:g} s"
    assert errors == []
    page.screenshot(path=str(report.parent / "report-screenshot.png"), full_page=True)
    assert (report.parent / "report-screenshot.png").stat().st_size > 20_000
    page.close()
