"""The page `gallop analyse` writes (`index.html`) opened in headless Chromium as a reader would:
no console error, no request leaving the folder, every plot drawn, nothing wider than a
laptop screen, and a screenshot that is not blank.

Chromium is Debian's `chromium` (`.ci/run` installs it); it is driven through Playwright.
Without either the tests are skipped, unless `GALLOP_CI` is set (as `.ci/run` does), when
their absence is a failure."""

import io
import os
import pathlib
import shutil
import subprocess

import pytest
from conftest import ROOT, gallop_binary, need

LAPTOP = {"width": 1366, "height": 768}


def chromium():
    need("playwright.sync_api")
    need("PIL")
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        message = "Chromium is not installed (Debian: apt-get install chromium)"
        if os.environ.get("GALLOP_CI"):
            pytest.fail(message)
        pytest.skip(message)
    return path


def analyse(out, *cases):
    run = subprocess.run(
        [str(gallop_binary()), "analyse", *map(str, cases), "--out", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    return out


class Browser:
    """One page at a time, recording what a reader would see go wrong."""

    def __init__(self, executable):
        from playwright.sync_api import sync_playwright

        self._playwright = sync_playwright().start()
        self._browser = self._playwright.chromium.launch(
            executable_path=executable, args=["--no-sandbox"]
        )

    def open(self, page_path):
        context = self._browser.new_context(viewport=LAPTOP)
        page = context.new_page()
        problems = []
        page.on(
            "console",
            lambda m: problems.append(f"console {m.type}: {m.text}")
            if m.type in ("error", "warning")
            else None,
        )
        page.on("pageerror", lambda e: problems.append(f"script error: {e}"))
        page.on("requestfailed", lambda r: problems.append(f"failed to load {r.url}"))

        def only_files(route):
            if route.request.url.startswith("file://"):
                route.continue_()
            else:
                problems.append(f"request to the network: {route.request.url}")
                route.abort()

        context.route("**/*", only_files)
        page.goto(page_path.as_uri(), wait_until="load")
        return page, problems

    def close(self):
        self._browser.close()
        self._playwright.stop()


@pytest.fixture(scope="module")
def browser():
    b = Browser(chromium())
    yield b
    b.close()


def drawn_figures(page):
    """Width and height on screen of the plot in each figure, and images that did not load."""
    figures = page.evaluate(
        """() => [...document.querySelectorAll('figure')].map(f => {
               const svg = f.querySelector('svg');
               if (!svg) return [0, 0];
               const r = svg.getBoundingClientRect();
               return [r.width, r.height];
           })"""
    )
    broken = page.evaluate(
        """() => [...document.images].filter(i => !i.complete || i.naturalWidth === 0)
                                      .map(i => i.src)"""
    )
    return figures, broken


def not_blank(png):
    from PIL import Image

    image = Image.open(io.BytesIO(png)).convert("RGB")
    small = image.resize((image.width // 4, image.height // 4))
    data = small.tobytes()
    pixels = [data[i : i + 3] for i in range(0, len(data), 3)]
    inked = sum(1 for p in pixels if min(p) < 200)
    colours = len(set(pixels))
    return inked / len(pixels), colours


def test_the_page_of_a_case_opens_with_every_plot_drawn(browser, tmp_path):
    out = analyse(tmp_path / "cs2-d3", "examples/cs2-d3.toml")
    svg_files = sorted(p.name for p in out.glob("*.svg"))
    page, problems = browser.open(out / "index.html")
    assert problems == []

    figures, broken = drawn_figures(page)
    assert broken == []
    assert len(figures) == len(svg_files), "every plot of the folder is on the page"
    assert all(w > 300 and h > 150 for w, h in figures), figures
    captions = page.eval_on_selector_all("figcaption", "cs => cs.map(c => c.textContent)")
    assert sorted(captions) == svg_files

    text = page.inner_text("body")
    assert "6.291088" in text and "6.400619" in text, "the critical speeds with and without H"
    assert "complete" in text and "6.438142" in text, "the complete-model check"
    width = page.evaluate("() => document.documentElement.scrollWidth")
    assert width <= LAPTOP["width"], f"the page is {width} px wide on a laptop screen"

    for href in page.eval_on_selector_all("a", "as => as.map(a => a.getAttribute('href'))"):
        assert (out / href).is_file(), f"the link to {href} leads to a file of the folder"

    inked, colours = not_blank(page.screenshot(full_page=True))
    assert inked > 0.02 and colours > 50, (inked, colours)


def test_the_critical_mode_has_a_panel_for_each_component(browser, tmp_path):
    out = analyse(tmp_path / "cs2-d3", "examples/cs2-d3.toml")
    svg = (out / "mode_1_loses.svg").read_text()
    for title in ("v (in-plane, m)", "w (out-of-plane, m)", "theta (twist, rad)"):
        assert title in svg
    page, problems = browser.open(out / "mode_1_loses.svg")
    assert problems == []
    inked, colours = not_blank(page.screenshot(full_page=True))
    assert inked > 0.02 and colours > 20, (inked, colours)


def test_the_index_of_several_cases_links_to_each_page(browser, tmp_path):
    cases = ["examples/fold.toml", "examples/cs1-basic.toml"]
    out = analyse(tmp_path / "two", *cases)
    page, problems = browser.open(out / "index.html")
    assert problems == []
    links = page.eval_on_selector_all("h2 a", "as => as.map(a => a.getAttribute('href'))")
    assert links == [f"{pathlib.Path(c).stem}/index.html" for c in cases]
    text = page.inner_text("body")
    assert "11.793013" in text and "12.298690" in text, "the fold case's Hopf losses"
    assert "folds at U = 23.365116 m/s, phi -34.3934°" in text and "jumps to phi -58.2823°" in text
    for link in links:
        page, problems = browser.open(out / link)
        assert problems == []
        figures, broken = drawn_figures(page)
        assert broken == [] and figures and all(w > 300 for w, _ in figures)


def test_the_checks_see_a_broken_page(browser, tmp_path):
    page_path = tmp_path / "broken.html"
    page_path.write_text(
        "<!DOCTYPE html><html><body><figure><img src='missing.png'></figure>"
        "<img src='https://example.com/plot.png'>"
        "<script>console.error('a script failed')</script></body></html>"
    )
    page, problems = browser.open(page_path)
    figures, broken = drawn_figures(page)
    assert any("console error: a script failed" in p for p in problems), problems
    assert any("request to the network" in p for p in problems), problems
    assert any("missing.png" in p for p in problems), problems
    assert len(broken) == 2 and figures == [[0, 0]]
    inked, _ = not_blank(page.screenshot(full_page=True))
    assert inked < 0.02
