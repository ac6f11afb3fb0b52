"""Checks of a self-contained HTML page (results/report/report.html) in a real browser.

Debian's headless Chromium (``CHROMIUM``) loads the page at a given viewport; what is
measured is what a reader of that window would meet:

- tables whose right edge lies beyond the page's content width (the reader has to scroll
  sideways to read them), and whether the document as a whole scrolls sideways;
- in-page links ``<a href="#x">`` whose target does not exist;
- images that did not load (``complete && naturalWidth > 0`` is false);
- where given elements start, and whether they start within the first screen.

Mechanism (standard library only): the page is copied to a fresh temporary directory
with a ``<script>`` added before ``</body>`` (and a ``<base>`` pointing at the original
directory, so that relative URLs resolve as they do in place). On ``load`` (and once the
page's fonts are ready) the script measures the rendered layout and writes the result as
JSON into a hidden ``<pre id="__browser_check__">``; Chromium runs with ``--dump-dom``
and the JSON is read back out of the serialized DOM. Each call starts one Chromium
(about 1 s) with a fresh, afterwards removed, profile directory.

Units are CSS pixels; positions are from the top left corner of the document, which is
loaded unscrolled (no fragment).
"""

import contextlib
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from html import escape, unescape
from pathlib import Path

CHROMIUM = Path("/usr/bin/chromium")
"""Debian's Chromium (``apt-get install chromium``). Read at call time, so a test may
point it elsewhere."""

TIMEOUT_S = 60.0
"""Longest one Chromium run may take before it is killed."""

VIRTUAL_TIME_BUDGET_MS = 5000
"""``--virtual-time-budget``: how much (virtual) time the page gets to load and settle."""

RESULT_ID = "__browser_check__"
"""The id of the ``<pre>`` the injected script writes its JSON into."""

FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)
"""Flags of every run. The background-networking ones are needed where the network is
closed: without them Chromium's own connections are refused and it stalls."""


class BrowserUnavailable(RuntimeError):
    """Chromium is not installed at ``CHROMIUM``."""


class BrowserFailed(RuntimeError):
    """Chromium ran but failed, timed out, or the page did not report its measurements."""


# --------------------------------------------------------------------------- results


@dataclass(frozen=True)
class TableOverflow:
    """A ``<table>`` that extends beyond the content width of the page."""

    index: int
    """1-based position among the page's tables, in document order."""
    label: str
    """``#id`` of the table, else its ``<caption>`` text, else the text of the nearest
    heading (h1-h6) before it; empty if there is none."""
    width_px: float
    """max(getBoundingClientRect().width, scrollWidth) of the table."""
    right_px: float
    """Its right edge: left + width_px, from the left of the document."""
    in_scroll_container: bool
    """Whether an ancestor clips or scrolls it horizontally (computed ``overflow-x`` not
    ``visible``): then the page need not scroll sideways, but the table still does."""


@dataclass(frozen=True)
class UnresolvedAnchor:
    """An ``<a href="#x">`` with no element of id ``x`` and no ``<a name="x">``."""

    href: str
    text: str
    """The link's text, whitespace collapsed."""


@dataclass(frozen=True)
class BrokenImage:
    """An ``<img>`` for which ``complete && naturalWidth > 0`` is false after load."""

    index: int
    """1-based position among the page's images, in document order."""
    alt: str
    src: str
    """The start (at most 80 characters) of its ``src`` attribute."""


@dataclass(frozen=True)
class Placement:
    """Where the first element matching a CSS selector starts."""

    selector: str
    found: bool
    top_px: float | None
    """getBoundingClientRect().top + scrollY; None if nothing matches."""
    in_first_screen: bool
    """Whether it is found and ``top_px < height`` (the requested viewport height)."""


@dataclass(frozen=True)
class PageCheck:
    """What :func:`check_page` measured of one page at one viewport."""

    html: Path
    width: int
    """The requested viewport width (``--window-size``)."""
    height: int
    """The requested viewport height: the extent of the first screen."""
    viewport_width: int
    """window.innerWidth inside the page (vertical scrollbar included)."""
    viewport_height: int
    """window.innerHeight inside the page when it measured. Headless Chromium 156 reports
    less than the window height here (757 for 900) although its screenshots are the full
    height; the first-screen test therefore uses ``height``."""
    content_width: int
    """document.documentElement.clientWidth: the viewport width less a vertical scrollbar;
    the width tables and the page have to fit in."""
    page_scroll_width: int
    """max(scrollWidth of <html>, of <body>): the document's width; the page scrolls
    sideways if it exceeds ``content_width``."""
    table_count: int
    overflowing_tables: tuple[TableOverflow, ...]
    unresolved_anchors: tuple[UnresolvedAnchor, ...]
    broken_images: tuple[BrokenImage, ...]
    first_screen: tuple[Placement, ...]
    """One per selector given to :func:`check_page`, in its order."""

    @property
    def scrolls_sideways(self) -> bool:
        return self.page_scroll_width > self.content_width

    def problems(self) -> list[str]:
        """Every finding as a sentence; empty if the page is clean."""
        out = []
        if self.viewport_width != self.width:
            out.append(f"the page was measured at a viewport {self.viewport_width} px wide, "
                       f"not the requested {self.width} px")
        if self.scrolls_sideways:
            out.append(f"the page scrolls sideways: it is {self.page_scroll_width} px wide "
                       f"in a content width of {self.content_width} px")
        for t in self.overflowing_tables:
            name = f"table {t.index}" + (f" ({t.label})" if t.label else "")
            where = " inside a scrolling container" if t.in_scroll_container else ""
            out.append(f"{name} is {t.width_px:.0f} px wide and ends at {t.right_px:.0f} px, "
                       f"beyond the content width of {self.content_width} px{where}")
        for a in self.unresolved_anchors:
            out.append(f"link {a.href!r} ({a.text!r}) points at no element of the page")
        for i in self.broken_images:
            out.append(f"image {i.index} ({i.alt!r}, src {i.src!r}) did not load")
        for p in self.first_screen:
            if not p.found:
                out.append(f"{p.selector!r} matches no element")
            elif not p.in_first_screen:
                out.append(f"{p.selector!r} starts at y = {p.top_px:.0f} px, below the first "
                           f"screen ({self.height} px)")
        return out


# --------------------------------------------------------------------------- browser

MEASURE_JS = r"""
(function () {
  "use strict";
  var HEIGHT = %(height)d;
  var SELECTORS = %(selectors)s;
  function text(el) { return (el.textContent || "").replace(/\s+/g, " ").trim(); }
  function clipped(el) {
    for (var p = el.parentElement; p && p !== document.body && p !== document.documentElement;
         p = p.parentElement) {
      if (getComputedStyle(p).overflowX !== "visible") return true;
    }
    return false;
  }
  function measure() {
    var root = document.documentElement, body = document.body;
    var sx = window.scrollX, sy = window.scrollY;
    var headings = Array.prototype.slice.call(document.querySelectorAll("h1,h2,h3,h4,h5,h6"));
    function label(table) {
      if (table.id) return "#" + table.id;
      if (table.caption && text(table.caption)) return text(table.caption);
      var before = "";
      for (var i = 0; i < headings.length; i++) {
        if (headings[i].compareDocumentPosition(table) & Node.DOCUMENT_POSITION_FOLLOWING) {
          before = text(headings[i]);
        } else break;
      }
      return before;
    }
    var limit = root.clientWidth;
    var tables = document.querySelectorAll("table"), overflowing = [];
    for (var i = 0; i < tables.length; i++) {
      var t = tables[i], r = t.getBoundingClientRect();
      var width = Math.max(r.width, t.scrollWidth), right = r.left + sx + width;
      if (right > limit + 0.5) {
        overflowing.push({index: i + 1, label: label(t), width_px: width, right_px: right,
                          in_scroll_container: clipped(t)});
      }
    }
    var anchors = [], links = document.querySelectorAll("a[href]");
    for (var j = 0; j < links.length; j++) {
      var href = links[j].getAttribute("href");
      if (href.charAt(0) !== "#" || href.length === 1) continue;
      var id = href.slice(1), decoded = id;
      try { decoded = decodeURIComponent(id); } catch (e) {}
      var named = Array.prototype.some.call(document.getElementsByName(decoded),
        function (el) { return el.tagName === "A"; });
      var found = document.getElementById(id) || document.getElementById(decoded) || named
        || decoded.toLowerCase() === "top";
      if (!found) anchors.push({href: href, text: text(links[j])});
    }
    var broken = [];
    for (var k = 0; k < document.images.length; k++) {
      var img = document.images[k];
      if (!(img.complete && img.naturalWidth > 0)) {
        broken.push({index: k + 1, alt: img.getAttribute("alt") || "",
                     src: (img.getAttribute("src") || "").slice(0, 80)});
      }
    }
    var placements = [];
    for (var m = 0; m < SELECTORS.length; m++) {
      var el;
      try { el = document.querySelector(SELECTORS[m]); }
      catch (e) { return {error: "invalid CSS selector " + JSON.stringify(SELECTORS[m])}; }
      var top = el ? el.getBoundingClientRect().top + sy : null;
      placements.push({selector: SELECTORS[m], found: !!el, top_px: top,
                       in_first_screen: !!el && top < HEIGHT});
    }
    return {
      viewport_width: window.innerWidth, viewport_height: window.innerHeight,
      content_width: limit,
      page_scroll_width: Math.max(root.scrollWidth, body ? body.scrollWidth : 0),
      table_count: tables.length, overflowing_tables: overflowing,
      unresolved_anchors: anchors, broken_images: broken, first_screen: placements
    };
  }
  function report() {
    var result;
    try { result = measure(); } catch (e) { result = {error: String(e)}; }
    var pre = document.createElement("pre");
    pre.id = "%(result_id)s";
    pre.hidden = true;
    pre.textContent = JSON.stringify(result);
    (document.body || document.documentElement).appendChild(pre);
  }
  window.addEventListener("load", function () {
    var fonts = document.fonts ? document.fonts.ready : Promise.resolve();
    fonts.then(report, report);
  });
})();
"""
"""The measuring script; ``%(height)d``, ``%(selectors)s`` (a JSON list) and
``%(result_id)s`` are filled in by :func:`instrumented`."""


def chromium() -> Path:
    """The Chromium executable, or :class:`BrowserUnavailable` if it is not installed."""
    path = Path(CHROMIUM)
    if not (path.is_file() and os.access(path, os.X_OK)):
        raise BrowserUnavailable(
            f"headless Chromium is needed to check the HTML report in a browser, but "
            f"{path} does not exist or is not executable; install it with "
            f"`apt-get install chromium` (Debian/Ubuntu)")
    return path


def instrumented(page: bytes, base_dir: Path, height: int, selectors: Sequence[str]) -> bytes:
    """``page`` with the measuring script added before its last ``</body>`` (or at its
    end) and, if it has a ``<head>`` and no ``<base>``, a ``<base>`` of ``base_dir``
    right after ``<head>``, so that relative URLs resolve as in the original place."""
    script = MEASURE_JS % {"height": height, "selectors": json.dumps(list(selectors)),
                           "result_id": RESULT_ID}
    # "</" inside the script would end it early; JSON strings may contain it
    tag = b"<script>" + script.replace("</", "<\\/").encode("utf-8") + b"</script>"
    lower = page.lower()
    end = lower.rfind(b"</body>")
    page = page + tag if end < 0 else page[:end] + tag + page[end:]
    head = re.search(rb"<head(\s[^>]*)?>", page, re.IGNORECASE)
    if head and not re.search(rb"<base[\s>]", page, re.IGNORECASE):
        base = f'<base href="{escape(base_dir.as_uri() + "/")}">'.encode()
        page = page[:head.end()] + base + page[head.end():]
    return page


def stderr_tail(stderr: str, lines: int = 15) -> str:
    """The last ``lines`` lines of Chromium's stderr, without its D-Bus noise (it finds
    no session bus in a container and says so on every start)."""
    kept = [line for line in stderr.splitlines()
            if line.strip() and "dbus" not in line and "unexpected operator" not in line]
    return "\n".join(kept[-lines:]) or "(empty)"


def run(args: list[str], profile: Path) -> str:
    """Run Chromium with ``FLAGS``, the profile directory ``profile`` and ``args``; its
    stdout. Its whole process group is killed if it exceeds ``TIMEOUT_S``."""
    command = [str(chromium()), *FLAGS, f"--user-data-dir={profile}", *args]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        out, err = process.communicate(timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        with contextlib.suppress(ProcessLookupError):  # it may have ended meanwhile
            os.killpg(process.pid, signal.SIGKILL)
        out, err = process.communicate()
        raise BrowserFailed(f"Chromium did not finish within {TIMEOUT_S:.0f} s: "
                            f"{' '.join(args)}\nstderr:\n"
                            f"{stderr_tail(err.decode(errors='replace'))}") from None
    if process.returncode != 0:
        raise BrowserFailed(f"Chromium exited with status {process.returncode}: "
                            f"{' '.join(args)}\nstderr:\n"
                            f"{stderr_tail(err.decode(errors='replace'))}")
    return out.decode("utf-8", errors="replace")


def page_path(html_path: Path) -> Path:
    path = Path(html_path).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"no HTML file at {path}")
    return path


def check_page(html: Path, width: int = 1400, height: int = 900,
               first_screen: Sequence[str] = ()) -> PageCheck:
    """Load ``html`` in headless Chromium at a ``width`` x ``height`` window and measure
    it (module docstring, :class:`PageCheck`). ``first_screen``: CSS selectors, e.g.
    ``("#claims",)``; the first element each matches is placed (:class:`Placement`).

    Raises :class:`BrowserUnavailable` without Chromium, :class:`BrowserFailed` if it
    fails or the page does not report (e.g. a Content-Security-Policy that forbids
    inline scripts), ValueError for a selector that is not valid CSS."""
    if isinstance(first_screen, str):
        raise TypeError("first_screen is a sequence of CSS selectors, not one string")
    source = page_path(html)
    chromium()
    with tempfile.TemporaryDirectory(prefix="browser-check-") as tmp:
        copy = Path(tmp) / "page.html"
        copy.write_bytes(instrumented(source.read_bytes(), source.parent, height,
                                      first_screen))
        dom = run([f"--window-size={width},{height}",
                   f"--virtual-time-budget={VIRTUAL_TIME_BUDGET_MS}",
                   "--dump-dom", copy.as_uri()], Path(tmp) / "profile")
    found = re.search(rf'<pre id="{RESULT_ID}"[^>]*>(.*?)</pre>', dom, re.DOTALL)
    if found is None:
        raise BrowserFailed(f"{source} did not report its measurements: the script added "
                            f"to it did not run or the page did not finish loading within "
                            f"{VIRTUAL_TIME_BUDGET_MS} ms (virtual)")
    data = json.loads(unescape(found.group(1)))
    if "error" in data:
        if data["error"].startswith("invalid CSS selector"):
            raise ValueError(data["error"])
        raise BrowserFailed(f"measuring {source} failed in the page: {data['error']}")
    return PageCheck(
        html=source, width=width, height=height,
        viewport_width=int(data["viewport_width"]),
        viewport_height=int(data["viewport_height"]),
        content_width=int(data["content_width"]),
        page_scroll_width=int(data["page_scroll_width"]),
        table_count=int(data["table_count"]),
        overflowing_tables=tuple(
            TableOverflow(index=int(t["index"]), label=t["label"],
                          width_px=float(t["width_px"]), right_px=float(t["right_px"]),
                          in_scroll_container=bool(t["in_scroll_container"]))
            for t in data["overflowing_tables"]),
        unresolved_anchors=tuple(UnresolvedAnchor(**a) for a in data["unresolved_anchors"]),
        broken_images=tuple(BrokenImage(**i) for i in data["broken_images"]),
        first_screen=tuple(
            Placement(selector=p["selector"], found=bool(p["found"]),
                      top_px=None if p["top_px"] is None else float(p["top_px"]),
                      in_first_screen=bool(p["in_first_screen"]))
            for p in data["first_screen"]),
    )


def screenshot(html: Path, out_png: Path, width: int = 1400, height: int = 900) -> Path:
    """Write a PNG of the first screen (``width`` x ``height`` px, scrollbars hidden) of
    ``html`` as headless Chromium shows it to ``out_png``; returns ``out_png``. The page
    is loaded in place, unchanged."""
    source = page_path(html)
    chromium()
    out = Path(out_png).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="browser-shot-") as tmp:
        target = Path(tmp) / "shot.png"
        run([f"--window-size={width},{height}", "--hide-scrollbars",
             f"--virtual-time-budget={VIRTUAL_TIME_BUDGET_MS}",
             f"--screenshot={target}", source.as_uri()], Path(tmp) / "profile")
        if not target.is_file() or target.read_bytes()[:8] != b"\x89PNG\r\n\x1a\n":
            raise BrowserFailed(f"Chromium wrote no PNG for {source}")
        shutil.move(target, out)
    return out
