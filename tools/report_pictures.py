"""The README's pictures of the report: its first screen in headless Chromium at 1400 x 900
and its forest plot, from a finished run (default: the default profile in results/).

    .venv/bin/python tools/report_pictures.py [RESULTS_DIR]

Writes docs/images/report_first_screen.png and docs/images/report_forest.png; needs
Debian's Chromium (``apt-get install chromium``).
"""

import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pipeline.report.render import browser  # noqa: E402


def main(results: Path) -> None:
    report = results / "report"
    images = ROOT / "docs" / "images"
    images.mkdir(parents=True, exist_ok=True)
    browser.screenshot(report / "report.html", images / "report_first_screen.png", 1400, 900)
    shutil.copyfile(report / "figures" / "forest.png", images / "report_forest.png")
    print(f"wrote {images / 'report_first_screen.png'} and {images / 'report_forest.png'}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "results")
