"""Replays: the runs a profile names under ``replays:``, re-simulated and drawn.

For one entry ``{study, condition, arms, session, pair}`` the run specs are taken
verbatim from the session spec (results/specs/...), so the replay is the recorded run
(same seed-drawn nuisance); each is re-simulated by ``sim.render`` and its events are
compared with the study's run-table row (refused if any differs), then the frames of the
listed arms are drawn as one strip, a row per arm, at results/replays/.
"""

import math
from pathlib import Path

import provenance
from pipeline import layout, tables
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import Replay


def entries(protocol) -> list[Replay]:
    """The profile's replay entries, in profile order."""
    return list(protocol.replays)


def path_of(entry: Replay) -> str:
    """Output PNG of one entry (pipeline.layout.REPLAY)."""
    return layout.REPLAY.format(study=entry.study, condition=entry.condition,
                                session=entry.session, pair=entry.pair)


def find(protocol, study: str, condition: str, session: int, pair: int) -> Replay:
    """The entry for one (study, condition, session, pair); refused if none."""
    for entry in entries(protocol):
        if (entry.study, entry.condition, entry.session, entry.pair) == (
                study, condition, session, pair):
            return entry
    raise ProtocolError(protocol.path(f"profiles/{protocol.profile}.yaml"), "replays",
                        "no such replay", f"{study}/{condition} session {session} pair "
                        f"{pair} is not listed")


def recorded_events(row: dict, events: list[str]) -> dict:
    """The recorded value of each event in a run-table row (an event whose name an
    endpoint column took is kept as ``sim_<name>``, docs/interfaces.md, run table)."""
    return {k: row[f"sim_{k}"] if f"sim_{k}" in row else row[k] for k in events if
            k in row or f"sim_{k}" in row}


def caption(entry: Replay) -> str:
    """Which runs a replay shows and how it was made."""
    return (f"Replay of study `{entry.study}`, condition `{entry.condition}`, session "
            f"{entry.session}, pair {entry.pair}: arms {', '.join(entry.arms)} "
            "(one row each). Re-simulations of the recorded run specs (same seed-drawn "
            "nuisance), verified against the recorded events of the run table; side view "
            "(PyBullet TinyRenderer), frames at takeoff, apex, first contact and first "
            "contact + 0.5 s, labelled with time and pitch.")


def render(protocol, entry: Replay, spec_path: Path, runs_path: Path, out: Path) -> list[str]:
    """Re-simulate, verify and draw one entry; return the run ids drawn."""
    from sim import render as sim_render  # PyBullet and matplotlib: only replays pay
    from sim.spec import parse_run_spec

    spec, _ = provenance.read_spec(Path(spec_path))
    found = (spec.get("provenance") or {}).get("protocol_sha256")
    if found != protocol.sha256:
        raise ProtocolError(str(spec_path), "provenance.protocol_sha256",
                            "spec made under another protocol",
                            f"{found} != frozen {protocol.sha256}")
    table, _ = tables.read_input(Path(runs_path), protocol)
    nuisance = (spec.get("session") or {}).get("nuisance")
    runs = {r["meta"]["arm"]: r for r in spec["runs"] if r["meta"]["pair"] == entry.pair}
    rows, drawn = [], []
    for arm in entry.arms:
        raw = runs.get(arm)
        if raw is None:
            raise ProtocolError(str(spec_path), "runs", "run missing",
                                f"no run of arm '{arm}' in pair {entry.pair}")
        match = table[table["run_id"] == raw["run_id"]]
        if len(match) != 1:
            raise ProtocolError(str(runs_path), "run_id", "recorded run missing",
                                f"{len(match)} rows for '{raw['run_id']}'")
        row = match.iloc[0].to_dict()
        run, poses = sim_render.replay(raw, nuisance)
        try:
            sim_render.verify(run.events, recorded_events(row, list(run.events)),
                              run.run_id)
        except sim_render.ReplayMismatch as exc:
            raise ProtocolError(str(runs_path), raw["run_id"],
                                "replay differs from the recorded run", str(exc)) from None
        run_spec = parse_run_spec(raw, nuisance)
        frames = sim_render.render_run(run_spec, poses,
                                       sim_render.event_times(run.events, poses))
        action = run.events.get("action_executed")
        rows.append((f"{arm}\n(ground action: {action})", frames))
        drawn.append(run.run_id)
        takeoff = run.events.get("takeoff_pitch_rad", math.nan)
        contact = run.events.get("first_contact_pitch_rad", math.nan)
        print(f"{run.run_id}: replay matches the record ({len(run.events)} events); "
              f"takeoff pitch {math.degrees(takeoff):+.2f} deg, first-contact pitch "
              f"{math.degrees(contact):+.2f} deg; {len(frames)} frames")
    sim_render.strip(rows, out, f"{entry.study} / {entry.condition}, session "
                                f"{entry.session}, pair {entry.pair} (re-simulated, "
                                "verified against the recorded events)")
    return drawn


def write_replay(protocol, study: str, condition: str, session: int, pair: int,
                 spec_path: Path, runs_path: Path, out: Path) -> list[str]:
    """The job of rule ``replay``: re-simulate one replay the profile lists, verify it
    against the recorded run, draw it at ``out``; return the run ids drawn."""
    entry = find(protocol, study, condition, session, pair)
    return render(protocol, entry, Path(spec_path), Path(runs_path), Path(out))
