"""What a calibrated study takes from its calibration: the frozen tables, their hashes, the
``controller.params.selector`` of a selector arm's run spec (docs/selector.md, selector in
the run loop) and the ``controller.params.gate_table`` of a speed-gated arm's
(``pipeline.gatetable``).

The tables are read from ``results/<calibration study>/<table>.parquet`` (refused if made
under another protocol hash): calmap, outcome and baseline if the study has a selector arm,
gate if it has a speed-gated arm. Each is identified by its content hash
(``calibration.digest``), which goes into the provenance of the session spec and of every
output downstream of it.
"""

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pipeline import layout
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import Condition
from pipeline.protocol.points import design_point


def table_path(calibration_id: str, table: str) -> str:
    """Path of one calibration table of a calibration study."""
    return layout.CALIBRATION_TABLE.format(study=calibration_id, table=table)


def embedded_tables(protocol, study_id: str) -> tuple[str, ...]:
    """The calibration tables a calibrated study's arms embed: calmap, outcome and baseline
    for a selector arm, gate for a speed-gated arm."""
    controllers = [protocol.controllers[a.controller] for a in protocol.studies[study_id].arms]
    selector = any(c.action == "selector" for c in controllers)
    gated = any(c.speed_gate for c in controllers)
    return (*(layout.SELECTOR_TABLES if selector else ()),
            *((layout.GATE_TABLE,) if gated else ()))


@dataclass(frozen=True)
class EmbeddedTables:
    """Calibration tables as a job reads them: ``rows`` by table name, the ``entry`` that
    identifies them in provenance ``calibration`` (``{"study": <calibration study>,
    "sha256": {<table>: calibration.digest}}``), and ``inputs``, the content hash of each
    file read by path (provenance ``inputs``, the hash chain of the results)."""

    rows: dict[str, list[dict]]
    entry: dict[str, Any]
    inputs: dict[str, str]


def load(protocol, study_id: str) -> EmbeddedTables:
    """The calibration tables a calibrated study embeds (:func:`embedded_tables`)."""
    return load_tables(protocol, protocol.studies[study_id].calibrated_by,
                       embedded_tables(protocol, study_id))


def load_tables(protocol, calibration_id: str,
                names: tuple[str, ...] = layout.SELECTOR_TABLES) -> EmbeddedTables:
    """The tables ``names`` of calibration study ``calibration_id``, each verified against
    its content hash and refused if made under another protocol (``tables.read_input``)."""
    # deferred: these import pandas (0.6 s), which a session job of an uncalibrated study
    # (most of them) never needs
    from pipeline import calibration, tables

    rows, hashes, read = {}, {}, []
    for table in names:
        path = Path(table_path(calibration_id, table))
        frame, prov = tables.read_input(path, protocol)
        rows[table] = calibration.records(frame)
        hashes[table] = calibration.digest(frame)
        read.append((path, prov))
    return EmbeddedTables(rows, {"study": calibration_id, "sha256": hashes},
                          tables.input_hashes(read))


def profile_class(protocol, study_id: str, condition: Condition) -> str:
    """The ramp-profile class of a selector study's condition (its calibration's map)."""
    calibration_id = protocol.studies[study_id].calibrated_by
    classes = protocol.studies[calibration_id].calibration.profile_classes
    return classes[condition.terrain]


def selector_params(protocol, study_id: str, condition: Condition, selector: dict,
                    rows_by_table: dict[str, list[dict]]) -> dict[str, Any]:
    """``selector`` (the arm's protocol params) completed with the condition's profile class
    and the rows of that class of each calibration table (fewer rows, same decisions:
    support box, radii and baseline are per class)."""
    calibration_id = protocol.studies[study_id].calibrated_by
    return completed(selector, profile_class(protocol, study_id, condition), rows_by_table,
                     calibration_id, f"condition '{condition.id}' of study '{study_id}'")


def completed(selector: dict, cls: str, rows_by_table: dict[str, list[dict]],
              calibration_id: str, context: str) -> dict[str, Any]:
    """``selector`` with ``profile_class`` = ``cls`` and the rows of class ``cls`` of each
    table of calibration study ``calibration_id``; ``context`` names the condition in the
    error raised when a table has no row of the class."""
    embedded = {name: [row for row in rows_by_table[name] if row["profile_class"] == cls]
                for name in layout.SELECTOR_TABLES}
    empty = [name for name, rows in embedded.items() if not rows]
    if empty:
        raise ProtocolError(table_path(calibration_id, empty[0]), "profile_class",
                            "no calibration rows of the condition's profile class",
                            f"'{cls}' ({context}): "
                            "the calibration runs produced no usable pair or run there")
    return {**selector, "profile_class": cls, **embedded}


def gate_params(protocol, study_id: str, condition: Condition,
                gate_rows: list[dict]) -> list[dict]:
    """``controller.params.gate_table`` of a speed-gated arm at ``condition``: the gate.parquet
    rows of the condition's profile class at exactly its designed ramp angle
    (``gatetable.gate_rows``); refused if the table has none there."""
    from pipeline.calibration import gatetable  # deferred: imports pandas, as above

    calibration_id = protocol.studies[study_id].calibrated_by
    cls = profile_class(protocol, study_id, condition)
    angle = design_point(protocol, condition)[0]
    rows = gatetable.gate_rows(gate_rows, cls, angle)
    if not rows:
        raise ProtocolError(table_path(calibration_id, layout.GATE_TABLE), "angle_deg",
                            "no gate-table rows at the condition's class and ramp angle",
                            f"'{cls}' at {angle:g} deg (condition '{condition.id}' of "
                            f"study '{study_id}'): the calibration runs produced no usable "
                            "DART run there")
    return rows


def check_sessions(protocol, study_id: str, recorded: dict[str, Any | None]) -> dict[str, Any]:
    """Refuse sessions of a calibrated study built from other calibration tables than the
    current ones; ``recorded`` maps a session path to its provenance ``calibration``.
    Returns the current provenance entry."""
    current = load(protocol, study_id).entry
    for path, entry in recorded.items():
        if entry != current:
            raise ProtocolError(path, "dart_s.provenance.calibration",
                                "session built from other calibration tables",
                                f"{entry} != current {current}; rerun the session")
    return current
