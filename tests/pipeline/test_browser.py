"""The headless-browser checks of HTML pages (pipeline.report.render.browser), on small
synthetic pages: one page with every kind of fault, one clean page, one screenshot. Each
page is loaded once (a Chromium start takes about 1 s) and its result shared."""

import base64
import struct
import zlib
from pathlib import Path

import pytest

from pipeline.report.render import browser


def one_pixel_png() -> bytes:
    """A valid 1x1 RGBA PNG."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))
    header = struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0)
    pixels = zlib.compress(b"\x00\x20\x40\x80\xff")
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", pixels)
            + chunk(b"IEND", b""))


DOT_PNG = one_pixel_png()
DOT_URI = "data:image/png;base64," + base64.b64encode(DOT_PNG).decode("ascii")

BAD_PAGE = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>bad</title></head>
<body>
<h2>Narrow</h2>
<table id="narrow"><tr><td>fits</td></tr></table>
<h2>Wide section</h2>
<table><tr><td style="min-width: 3000px">wide</td></tr></table>
<div style="overflow-x: auto">
<table><caption>Wrapped wide</caption><tr><td style="min-width: 2500px">x</td></tr></table>
</div>
<p><a href="#missing">gone</a> <a href="#present">by id</a> <a href="#byname">by name</a>
<a href="#top">top</a> <a href="#">hash</a> <a href="other.html#elsewhere">other page</a></p>
<p id="present">target</p><a name="byname"></a>
<img alt="good dot" src="{DOT_URI}">
<img alt="broken dot" src="data:image/png;base64,AAAA">
<div id="early">early</div>
<div id="late" style="margin-top: 2000px">late</div>
</body></html>
"""
"""Faults: a 3000 px table (the page scrolls sideways), a 2500 px table inside a scrolling
container, a link to a missing anchor, a broken image, and #late 2000 px down."""

CLEAN_PAGE = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>clean</title></head>
<body>
<h1 id="claims">Claims</h1>
<table><tr><th>claim</th><th>verdict</th></tr><tr><td>c1</td><td>holds</td></tr></table>
<p><a href="#claims">up</a> <a href="#sources">sources</a></p>
<img alt="inline dot" src="{DOT_URI}"> <img alt="file dot" src="dot.png">
<h2 id="sources">Sources</h2>
</body></html>
"""
"""Nothing wrong; ``dot.png`` lies beside the page (a relative URL must still resolve)."""

needs_chromium = pytest.mark.skipif(
    not browser.CHROMIUM.is_file(),
    reason=f"Chromium is not installed at {browser.CHROMIUM} (apt-get install chromium)")


def write(directory: Path, name: str, text: str) -> Path:
    path = directory / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def bad(tmp_path_factory) -> browser.PageCheck:
    if not browser.CHROMIUM.is_file():
        pytest.skip(f"Chromium is not installed at {browser.CHROMIUM}")
    page = write(tmp_path_factory.mktemp("bad"), "bad.html", BAD_PAGE)
    return browser.check_page(page, width=1400, height=900,
                              first_screen=("#early", "#late", "#absent"))


@pytest.fixture(scope="module")
def clean(tmp_path_factory) -> browser.PageCheck:
    if not browser.CHROMIUM.is_file():
        pytest.skip(f"Chromium is not installed at {browser.CHROMIUM}")
    directory = tmp_path_factory.mktemp("clean")
    (directory / "dot.png").write_bytes(DOT_PNG)
    page = write(directory, "clean.html", CLEAN_PAGE)
    return browser.check_page(page, width=1200, height=800, first_screen=("#claims",))


# --------------------------------------------------------------------------- faults


def test_the_viewport_is_the_requested_width(bad):
    assert bad.viewport_width == 1400
    assert 1300 < bad.content_width <= 1400


def test_a_wide_table_overflows_and_the_page_scrolls_sideways(bad):
    assert bad.table_count == 3
    wide = {t.index: t for t in bad.overflowing_tables}
    assert set(wide) == {2, 3}
    assert wide[2].label == "Wide section"
    assert wide[2].width_px >= 3000 and wide[2].right_px > bad.content_width
    assert not wide[2].in_scroll_container
    assert bad.page_scroll_width >= 3000 and bad.scrolls_sideways


def test_a_table_in_a_scrolling_container_still_overflows(bad):
    wrapped = next(t for t in bad.overflowing_tables if t.index == 3)
    assert wrapped.label == "Wrapped wide"
    assert wrapped.width_px >= 2500 and wrapped.in_scroll_container


def test_a_link_to_a_missing_anchor_is_unresolved(bad):
    assert bad.unresolved_anchors == (browser.UnresolvedAnchor(href="#missing", text="gone"),)


def test_a_broken_image_did_not_load(bad):
    assert bad.broken_images == (
        browser.BrokenImage(index=2, alt="broken dot", src="data:image/png;base64,AAAA"),)


def test_an_element_2000_px_down_is_not_in_the_first_screen(bad):
    early, late, absent = bad.first_screen
    assert early.found and early.in_first_screen and early.top_px < 900
    assert late.found and not late.in_first_screen and late.top_px > 2000
    assert not absent.found and absent.top_px is None and not absent.in_first_screen


def test_every_fault_is_a_problem(bad):
    problems = bad.problems()
    assert len(problems) == 7, problems
    text = "\n".join(problems)
    for part in ("scrolls sideways", "table 2 (Wide section)", "table 3 (Wrapped wide)",
                 "'#missing'", "'broken dot'", "'#late' starts at y", "'#absent' matches no"):
        assert part in text, part


# --------------------------------------------------------------------------- clean page


def test_a_clean_page_reports_nothing(clean):
    assert clean.problems() == []
    assert clean.viewport_width == 1200 and not clean.scrolls_sideways
    assert clean.table_count == 1 and clean.overflowing_tables == ()
    assert clean.unresolved_anchors == () and clean.broken_images == ()
    (claims,) = clean.first_screen
    assert claims.found and claims.in_first_screen and claims.top_px < 100


# --------------------------------------------------------------------------- the rest


@needs_chromium
def test_screenshot_is_a_png_of_the_first_screen(tmp_path):
    page = write(tmp_path, "clean.html", CLEAN_PAGE)
    out = browser.screenshot(page, tmp_path / "shots" / "first.png", width=800, height=600)
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert struct.unpack(">II", data[16:24]) == (800, 600)


@needs_chromium
def test_an_invalid_selector_is_refused(tmp_path):
    page = write(tmp_path, "clean.html", CLEAN_PAGE)
    with pytest.raises(ValueError, match="invalid CSS selector"):
        browser.check_page(page, first_screen=("##",))


def test_without_chromium_the_error_says_how_to_install_it(tmp_path, monkeypatch):
    monkeypatch.setattr(browser, "CHROMIUM", tmp_path / "no-chromium")
    page = write(tmp_path, "clean.html", CLEAN_PAGE)
    with pytest.raises(browser.BrowserUnavailable, match="apt-get install chromium"):
        browser.check_page(page)
    with pytest.raises(browser.BrowserUnavailable, match="apt-get install chromium"):
        browser.screenshot(page, tmp_path / "x.png")


def test_the_script_goes_before_body_end_and_a_base_after_head(tmp_path):
    page = b"<html><head><meta charset='utf-8'></head><body><p>x</p></body></html>"
    out = browser.instrumented(page, tmp_path, 900, ["#a"])
    assert out.startswith(b"<html><head><base href=\"" + tmp_path.as_uri().encode() + b"/\">")
    assert out.endswith(b"</script></body></html>")
    assert b'["#a"]' in out and browser.RESULT_ID.encode() in out
    kept = browser.instrumented(b"<head><base href='x/'></head>", tmp_path, 900, [])
    assert kept.count(b"<base") == 1


def fake_chromium(directory: Path, script: str) -> Path:
    path = directory / "fake-chromium"
    path.write_text("#!/bin/sh\n" + script + "\n", encoding="utf-8")
    path.chmod(0o755)
    return path


def test_a_failing_chromium_is_reported_with_its_stderr(tmp_path, monkeypatch):
    fake = fake_chromium(tmp_path, "echo 'dbus/bus.cc: noise' >&2; echo 'fatal: no display' >&2; "
                                   "exit 3")
    monkeypatch.setattr(browser, "CHROMIUM", fake)
    page = write(tmp_path, "clean.html", CLEAN_PAGE)
    with pytest.raises(browser.BrowserFailed, match="status 3") as info:
        browser.check_page(page)
    assert "fatal: no display" in str(info.value) and "noise" not in str(info.value)


def test_a_page_that_does_not_report_is_an_error(tmp_path, monkeypatch):
    monkeypatch.setattr(browser, "CHROMIUM", fake_chromium(tmp_path, "echo '<html></html>'"))
    page = write(tmp_path, "clean.html", CLEAN_PAGE)
    with pytest.raises(browser.BrowserFailed, match="did not report its measurements"):
        browser.check_page(page)
