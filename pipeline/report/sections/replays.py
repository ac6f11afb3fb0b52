"""Report section "Replays": the side-view frame strips of results/replays/.

Each strip (rule `replay`, pipeline/replays/strips.py) is copied into the report's figures
directory, so the report directory stays self-contained, and captioned with the runs it
shows; a strip that was not drawn is named with the command that draws it.
"""

import shutil
from pathlib import Path

from pipeline import replays
from pipeline.report.render.document import Block, Figure, Heading, Text


def replay_blocks(protocol, figures_dir: Path, figures_rel: str) -> list[Block]:
    """The "Replays" heading and one figure per replay entry of the profile."""
    entries = replays.entries(protocol)
    blocks: list[Block] = [Heading(2, "Replays")]
    if not entries:
        return [*blocks, Text("None: the profile lists no `replays`.")]
    for entry in entries:
        source = Path(replays.path_of(entry))
        if not source.is_file():
            blocks.append(Text(f"Missing `{source}`: run the `replay` rule "
                               f"(`python -m pipeline replay`)."))
            continue
        name = f"replay_{entry.study}_{source.name}"
        shutil.copyfile(source, figures_dir / name)
        blocks.append(Figure(f"{figures_rel}/{name}",
                             f"{replays.caption(entry)} (from `{source}`)"))
    return blocks
