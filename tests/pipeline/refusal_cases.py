"""The refusal suite: malformed protocols that must stop at check time, by name.

Each case edits one file of a private protocol copy (``conftest.copy_protocol``: protocol/
plus the ci profile) and must be refused when the profile is frozen or checked, by a
``ProtocolError`` naming the file, the field and the rule, with nothing written: no
prereg.lock, no stamp (``check --out``), no change in the protocol directory; the CLI
exits 2 with ``error: <file>: field '<field>': <rule>: ...``. Each ``EDGES`` case puts a
sanity bound exactly at its edge and must load.

Kinds: non-finite numbers in every shared file, a study, a claims file and a profile;
non-string mapping keys at several depths; values JSON cannot hold; anchors and aliases
(an alias bomb included, refused before it expands); bytes that are not UTF-8; controller
params (names, types, ranges; on controllers, arms and audits); physical sanity bounds
just past their edge. ``tests/pipeline/test_refusals.py`` runs the table;

    python -m tests.pipeline.refusal_cases

runs it without pytest and prints the count of cases and their outcome.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import itertools
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import yaml

from pipeline import protocol
from pipeline.__main__ import main as cli_main
from pipeline.protocol import design, freeze
from pipeline.protocol.errors import ProtocolError

from .conftest import copy_protocol, dump_yaml

Edit = Callable[[Path], str | None]
"""Changes the protocol copy at the given root; may return a substring the refusal's
detail must contain."""


@dataclass(frozen=True)
class Case:
    """One malformed protocol: ``edit`` applied to a copy, refused in ``file`` (relative
    to the protocol root) at ``field`` under ``rule`` when ``profile`` is loaded."""

    id: str
    edit: Edit
    file: str
    field: str
    rule: str
    profile: str = "ci"


@dataclass(frozen=True)
class Edge:
    """A value exactly at a sanity bound: ``edit`` applied to a copy, ``profile`` loads."""

    id: str
    edit: Edit
    profile: str = "ci"


# --------------------------------------------------------------------------- edits


def _dig(document, path: tuple):
    """The container that holds ``path[-1]``, creating mappings on the way."""
    node = document
    for part in path[:-1]:
        if isinstance(node, dict) and part not in node:
            node[part] = {}
        node = node[part]
    return node


def put(rel: str, path: tuple, value) -> Edit:
    """Set ``path`` (keys and indices) of ``rel`` to ``value`` (parse, set, dump)."""
    def edit(root: Path) -> None:
        file = root / rel
        document = yaml.safe_load(file.read_text(encoding="utf-8"))
        _dig(document, path)[path[-1]] = value
        file.write_text(dump_yaml(document), encoding="utf-8")
    return edit


def raw(rel: str, change: Callable[[bytes], bytes], detail: Callable[[bytes], str] | None = None
        ) -> Edit:
    """Rewrite the bytes of ``rel``; ``detail(original)`` is the expected detail part."""
    def edit(root: Path) -> str | None:
        file = root / rel
        original = file.read_bytes()
        file.write_bytes(change(original))
        return detail(original) if detail else None
    return edit


def put_text(rel: str, path: tuple, text: str) -> Edit:
    """Set ``path`` of ``rel`` to the YAML source ``text`` verbatim (an anchor, an alias,
    a literal the dumper would not write)."""
    marker = "REFUSAL_CASE_MARKER"

    def edit(root: Path) -> None:
        put(rel, path, marker)(root)
        file = root / rel
        file.write_text(file.read_text(encoding="utf-8").replace(marker, text),
                        encoding="utf-8")
    return edit


def alias_bomb(levels: int = 9, width: int = 9) -> str:
    """A billion laughs: ``width ** levels`` strings when expanded, a few hundred bytes."""
    names = [chr(ord("a") + i) for i in range(levels)]
    parts = [f"{names[0]}: &{names[0]} [{', '.join(['lol'] * width)}]"]
    for prev, name in itertools.pairwise(names):
        parts.append(f"{name}: &{name} [{', '.join([f'*{prev}'] * width)}]")
    return "{" + ", ".join(parts) + "}"


def bad_byte_at_start(original: bytes) -> bytes:
    return b"# caf\xe9\n" + original


def truncated_at_end(original: bytes) -> bytes:
    return original + b"# \xc3"


def _at_end(original: bytes) -> str:
    """The position of :func:`truncated_at_end`'s bad byte."""
    line = original.count(b"\n") + 1
    return f"byte offset {len(original) + 2} (line {line},"


STATIC, JUMP, CAL = "studies/ci_static.yaml", "studies/ci_jump.yaml", "studies/ci_calibration.yaml"
CTRL = "controllers.yaml"
IDENT = "identification/ci_identify.yaml"
FINITE, KEYS, JSON = "numbers are finite", "mapping keys are strings", "values are JSON data"
ANCHOR, UTF8 = "no anchors or aliases", "not UTF-8"
EXTRA, TYPE = "schema rule 'additionalProperties'", "schema rule 'type'"
MAX, MIN = "schema rule 'maximum'", "schema rule 'minimum'"
NAN, INF = float("nan"), float("inf")


# --------------------------------------------------------------------------- the table

CASES: tuple[Case, ...] = (
    # non-finite numbers: every shared file, a study, a claims file, the profile
    Case("nan-alpha", put("analysis.yaml", ("alpha",), NAN), "analysis.yaml", "alpha", FINITE),
    Case("inf-n-resamples", put("analysis.yaml", ("bootstrap", "n_resamples"), INF),
         "analysis.yaml", "bootstrap.n_resamples", FINITE),
    Case("neg-inf-timebase", put("analysis.yaml", ("timebase_rtol",), -INF), "analysis.yaml",
         "timebase_rtol", FINITE),
    Case("nan-preset-u", put(CTRL, ("controllers", "static_nose_up", "params", "preset_u", 2),
                             NAN),
         CTRL, "controllers.static_nose_up.params.preset_u[2]", FINITE),
    Case("inf-window", put("endpoints.yaml", ("window_s",), INF), "endpoints.yaml", "window_s",
         FINITE),
    Case("nan-gate-tol", put("gates.yaml", ("gate_sets", "confirmatory", "speed_match_tol_mps"),
                             NAN),
         "gates.yaml", "gate_sets.confirmatory.speed_match_tol_mps", FINITE),
    Case("nan-noise-sd", put("noise.yaml", ("models", "standard", "session", "friction_scale",
                                            "sd"), NAN),
         "noise.yaml", "models.standard.session.friction_scale.sd", FINITE),
    Case("nan-paper-sign", put("paper.yaml", ("claims", 0, "expected_sign"), NAN), "paper.yaml",
         "claims[0].expected_sign", FINITE),
    Case("nan-terrain-angle", put("terrain.yaml", ("profiles", "tabletop_20", "angle_deg"), NAN),
         "terrain.yaml", "profiles.tabletop_20.angle_deg", FINITE),
    Case("nan-chassis-kg", put("vehicle.yaml", ("mass", "chassis_kg"), NAN), "vehicle.yaml",
         "mass.chassis_kg", FINITE),
    Case("nan-timeout", put(STATIC, ("timeout_s",), NAN), STATIC, "timeout_s", FINITE),
    Case("inf-entry-speed", put(STATIC, ("conditions", 0, "entry_speed_mps"), INF), STATIC,
         "conditions[0].entry_speed_mps", FINITE),
    Case("nan-arm-landing-u", put(JUMP, ("arms", 2, "params", "landing_u", 1), NAN), JUMP,
         "arms[2].params.landing_u[1]", FINITE),
    Case("nan-in-vehicle-overrides", put(STATIC, ("vehicle_overrides", "mass", "chassis_kg"), NAN),
         STATIC, "vehicle_overrides.mass.chassis_kg", FINITE),
    Case("nan-audit-selector", put(CAL, ("calibration", "perturbation_audit", "params",
                                         "selector", "delta_speed_mps"), NAN),
         CAL, "calibration.perturbation_audit.params.selector.delta_speed_mps", FINITE),
    Case("nan-claim-weight", put("claims/ci_cross_study.yaml", ("contrasts", 0, "terms", 1,
                                                                "weight"), NAN),
         "claims/ci_cross_study.yaml", "contrasts[0].terms[1].weight", FINITE),
    Case("inf-replay-session", put("profiles/ci.yaml", ("replays", 0, "session"), INF),
         "profiles/ci.yaml", "replays[0].session", FINITE),
    Case("overflowing-literal", put_text(STATIC, ("timeout_s",), "1.0e+999"), STATIC,
         "timeout_s", FINITE),
    # non-string mapping keys, at several depths
    Case("int-key-arm-params", put(STATIC, ("arms", 0, "params"), {1: 2.0}), STATIC,
         "arms[0].params.1", KEYS),
    Case("int-key-root", put(STATIC, (7,), "seven"), STATIC, "7", KEYS),
    Case("bool-key-controllers", put_text(CTRL, ("controllers", "neutral", "params"),
                                          "{true: 1}"),
         CTRL, "controllers.neutral.params.true", KEYS),
    Case("null-key-terrain-overrides", put(JUMP, ("conditions", 0, "terrain_overrides"),
                                           {None: 1.0}),
         JUMP, "conditions[0].terrain_overrides.null", KEYS),
    Case("date-key-selector", put_text(CAL, ("calibration", "branch_fidelity", "params",
                                             "selector"), "{2026-12-13: 1}"),
         CAL, "calibration.branch_fidelity.params.selector.2026-12-13", KEYS),
    Case("float-key-noise", put_text("noise.yaml", ("models", "standard", "pair"), "{0.5: 1}"),
         "noise.yaml", "models.standard.pair.0.5", KEYS),
    # values JSON cannot hold (in free-form fields the schema does not type)
    Case("date-value", put_text(STATIC, ("vehicle_overrides", "note"), "2026-12-13"), STATIC,
         "vehicle_overrides.note", JSON),
    Case("binary-value", put_text(STATIC, ("vehicle_overrides", "blob"), "!!binary aGVsbG8="),
         STATIC, "vehicle_overrides.blob", JSON),
    Case("set-value", put_text(JUMP, ("conditions", 0, "terrain_overrides", "tags"),
                               "!!set {a, b}"),
         JUMP, "conditions[0].terrain_overrides.tags", JSON),
    # anchors and aliases: refused at the parser's events, before anything expands
    Case("alias-bomb-arm-params", put_text(STATIC, ("arms", 0, "params"), alias_bomb()), STATIC,
         "arms[0].params.a", ANCHOR),
    Case("anchor-in-study", put_text(JUMP, ("conditions", 0, "terrain"), "&t tabletop_20"), JUMP,
         "conditions[0].terrain", ANCHOR),
    Case("undefined-alias", put_text(STATIC, ("arms", 1, "controller"), "*nose"), STATIC,
         "arms[1].controller", ANCHOR),
    Case("anchor-in-controllers", put_text(CTRL, ("controllers", "timed", "params"),
                                           "&p {t_lead_s: 0.3}"),
         CTRL, "controllers.timed.params", ANCHOR),
    Case("anchor-in-claims", put_text("claims/ci_jump.yaml", ("contrasts", 1, "gates"),
                                      "&g descriptive"),
         "claims/ci_jump.yaml", "contrasts[1].gates", ANCHOR),
    # bytes that are not UTF-8: the file, the byte offset and the line
    Case("latin1-in-claims", raw("claims/ci_jump.yaml", bad_byte_at_start,
                                 lambda _: "byte offset 5 (line 1,"),
         "claims/ci_jump.yaml", "", UTF8),
    Case("truncated-utf8-in-study", raw(STATIC, truncated_at_end, _at_end), STATIC, "", UTF8),
    Case("bad-byte-in-vehicle", raw("vehicle.yaml", lambda b: b.replace(b"chassis_kg",
                                                                        b"chassis\xffkg", 1)),
         "vehicle.yaml", "", UTF8),
    # controller params: names, types, ranges; on a controller, an arm and the audits
    Case("unknown-arm-param", put(STATIC, ("arms", 0, "params"), {"warp": 9}), STATIC,
         "arms[0].params.warp", EXTRA),
    Case("landing-u-word", put(JUMP, ("arms", 2, "params", "landing_u"), "up"), JUMP,
         "arms[2].params.landing_u", TYPE),
    Case("landing-u-out-of-range", put(JUMP, ("arms", 2, "params", "landing_u"), [5, 0, 0, 0]),
         JUMP, "arms[2].params.landing_u[0]", MAX),
    Case("negative-t-lead", put(STATIC, ("arms", 1, "params"), {"t_lead_s": -0.1}), STATIC,
         "arms[1].params.t_lead_s", MIN),
    Case("zero-t-act", put(STATIC, ("arms", 1, "params"), {"t_act_s": 0}), STATIC,
         "arms[1].params.t_act_s", "schema rule 'exclusiveMinimum'"),
    Case("torque-split-word", put(STATIC, ("arms", 0, "params"), {"torque_split_front": "half"}),
         STATIC, "arms[0].params.torque_split_front", TYPE),
    Case("selector-params-on-fixed-arm", put(STATIC, ("arms", 0, "params"),
                                             {"selector": {"variant": "joint"}}),
         STATIC, "arms[0].params.selector", "only a selector controller takes selector params"),
    Case("unknown-controller-param", put(CTRL, ("controllers", "neutral", "params"), {"warp": 9}),
         CTRL, "controllers.neutral.params.warp", EXTRA),
    Case("short-preset-u", put(CTRL, ("controllers", "static_nose_up", "params", "preset_u"),
                               [1.0, 1.0, -1.0]),
         CTRL, "controllers.static_nose_up.params.preset_u", "schema rule 'minItems'"),
    Case("preset-scale-above-one", put(CTRL, ("controllers", "static_nose_up", "params",
                                              "preset_scale"), 2.0),
         CTRL, "controllers.static_nose_up.params.preset_scale", MAX),
    Case("unknown-audit-param", put(CAL, ("calibration", "perturbation_audit", "params", "warp"),
                                    1),
         CAL, "calibration.perturbation_audit.params.warp", EXTRA),
    Case("bad-branch-fidelity-param", put(CAL, ("calibration", "branch_fidelity", "params",
                                                "dart_gain_nm_per_radps"), 0),
         CAL, "calibration.branch_fidelity.params.dart_gain_nm_per_radps",
         "schema rule 'exclusiveMinimum'"),
    # physical sanity: each bound just past its edge (EDGES holds the edges themselves)
    Case("physics-dt-tiny", put(STATIC, ("physics_dt_s",), 1e-300), STATIC, "physics_dt_s", MIN),
    Case("physics-dt-below-edge", put(STATIC, ("physics_dt_s",), 0.00009), STATIC,
         "physics_dt_s", MIN),
    Case("physics-dt-above-edge", put(STATIC, ("physics_dt_s",), 0.002), STATIC, "physics_dt_s",
         MAX),
    Case("physics-dt-not-a-divisor", put(STATIC, ("physics_dt_s",), 0.0003), STATIC,
         "physics_dt_s", "the physics step divides the control step"),
    Case("timeout-huge", put(STATIC, ("timeout_s",), 1e300), STATIC, "timeout_s", MAX),
    Case("timeout-past-edge", put(STATIC, ("timeout_s",), 120.5), STATIC, "timeout_s", MAX),
    Case("entry-speed-past-edge", put(JUMP, ("conditions", 0, "entry_speed_mps"), 25.01), JUMP,
         "conditions[0].entry_speed_mps", MAX),
    Case("sessions-overflow", put(STATIC, ("sessions",), 1024), STATIC, "sessions", MAX),
    Case("sessions-past-edge", put(STATIC, ("sessions",), 41), STATIC, "sessions", MAX),
    Case("pairs-past-edge", put(STATIC, ("pairs_per_session",), 65), STATIC, "pairs_per_session",
         MAX),
    Case("n-resamples-huge", put("analysis.yaml", ("bootstrap", "n_resamples"), 10**12),
         "analysis.yaml", "bootstrap.n_resamples", MAX),
    Case("n-resamples-past-edge", put("analysis.yaml", ("bootstrap", "n_resamples"), 10**6 + 1),
         "analysis.yaml", "bootstrap.n_resamples", MAX),
    Case("audit-grid-past-edge", put(CAL, ("calibration", "perturbation_audit",
                                           "angle_error_deg"),
                                     [round(-5 + 0.1 * i, 1) for i in range(102)]),
         CAL, "calibration.perturbation_audit.angle_error_deg", "schema rule 'maxItems'"),
    Case("washboard-mesh-past-edge", put("terrain.yaml", ("mesh",
                                                          "washboard_points_per_wavelength"), 257),
         "terrain.yaml", "mesh.washboard_points_per_wavelength", MAX),
    Case("washboard-count-in-overrides", put(JUMP, ("conditions", 0, "terrain_overrides",
                                                    "washboard"),
                                             {"amplitude_m": 0.04, "wavelength_m": 0.001,
                                              "count": 10**6}),
         JUMP, "conditions[0].terrain_overrides", MAX),
    # the identification method (profile identify_ci): baseline arms only, known ids, sound
    # ranges, checks that fit the design
    *(Case(f"identify-{cid}", put(IDENT, path, value), IDENT, field, rule, "identify_ci")
      for cid, path, value, field, rule in (
          ("unknown-parameter", ("parameters", 0, "id"), "spring_gain",
           "parameters[0].id", "unknown parameter"),
          ("empty-range", ("parameters", 0, "high"), 1.0, "parameters[0].high",
           "must exceed low"),
          ("log-from-zero", ("parameters", 1, "scale"), "log", "parameters[1].low",
           "must be > 0 on a log scale"),
          ("treatment-arm-on-a-jump", ("conditions", 2, "controller"), "static_dart",
           "conditions[2].controller", "not a baseline arm"),
          ("selector-arm", ("conditions", 2, "controller"), "dart_s",
           "conditions[2].controller", "not a baseline arm"),
          ("preset-on-a-jump", ("conditions", 2, "controller"), "static_nose_up",
           "conditions[2].controller", "not a baseline arm"),
          ("unknown-terrain", ("conditions", 2, "terrain"), "tabletop_99",
           "conditions[2].terrain", "unknown terrain profile"),
          ("speed-on-flat", ("conditions", 0, "entry_speed_mps"), 5.0,
           "conditions[0].entry_speed_mps", "0 on flat ground and only there"),
          ("unknown-noise", ("conditions", 2, "noise"), "stormy", "conditions[2].noise",
           "unknown noise model"),
          ("unknown-quantity", ("targets", 1, "quantity"), "bounce", "targets[1].quantity",
           "unknown quantity"),
          ("unknown-target-condition", ("targets", 1, "condition"), "dart_99_1",
           "targets[1].condition", "unknown condition"),
          ("reference-on-a-jump-quantity", ("targets", 1, "reference"), "static_neutral",
           "targets[1].reference", "a static change and only it has a reference"),
          ("inverted-bounds", ("targets", 0, "upper"), 1.0, "targets[0].upper",
           "must be >= lower"),
          ("soft-with-check", ("targets", 3, "check"), {"all_runs": True}, "targets[3].check",
           "a hard target and only it has a check"),
          ("count-beyond-pairs", ("targets", 1, "check"), {"min_successes": 3},
           "targets[1].check.min_successes", "more than the check's pairs"),
          ("count-on-a-static-run", ("targets", 0, "check"), {"max_successes": 1},
           "targets[0].check.max_successes", "a count check reads one jump condition"),
          ("sobol-not-a-power-of-two", ("design", "sobol", "points"), 6,
           "design.sobol.points", "must be a power of two"),
          ("duplicate-condition", ("conditions", 1, "id"), "static_neutral",
           "conditions[1].id", "duplicate id"),
          ("method-not-its-file-name", ("identification",), "other", "identification",
           "must equal the file name"),
          ("unknown-key", ("design", "refine", "patience"), 3, "design.refine.patience", EXTRA),
      )),
    Case("identify-profile-with-studies", put("profiles/identify_ci.yaml", ("studies",),
                                              ["ci_static"]),
         "profiles/identify_ci.yaml", "studies", "schema rule 'maxItems'", "identify_ci"),
)

EDGES: tuple[Edge, ...] = (
    Edge("physics-dt-0.1ms", put(STATIC, ("physics_dt_s",), 0.0001)),
    Edge("physics-dt-0.5ms", put(STATIC, ("physics_dt_s",), 0.0005)),
    Edge("physics-dt-1ms", put(STATIC, ("physics_dt_s",), 0.001)),
    Edge("timeout-120s", put(STATIC, ("timeout_s",), 120.0)),
    Edge("entry-speed-25", put(JUMP, ("conditions", 0, "entry_speed_mps"), 25.0)),
    Edge("sessions-40", put(STATIC, ("sessions",), 40)),
    Edge("pairs-64", put(STATIC, ("pairs_per_session",), 64)),
    Edge("n-resamples-1e6", put("analysis.yaml", ("bootstrap", "n_resamples"), 10**6)),
    Edge("audit-grid-101", put(CAL, ("calibration", "perturbation_audit", "angle_error_deg"),
                               [round(-5 + 0.1 * i, 1) for i in range(101)])),
    Edge("washboard-mesh-256", put("terrain.yaml", ("mesh", "washboard_points_per_wavelength"),
                                   256)),
    Edge("params-at-their-bounds", put(STATIC, ("arms", 1, "params"),
                                       {"preset_u": [-1.0, 1.0, -1.0, 1.0], "preset_scale": 0.0,
                                        "landing_u": None, "t_act_s": None, "t_lead_s": 0.0,
                                        "gamma_release": 1.0})),
)


# --------------------------------------------------------------------------- running


def _snapshot(root: Path) -> dict[str, str]:
    """SHA-256 of every file under ``root``, by relative path."""
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


def refusal_problem(case: Case, root: Path, scratch: Path) -> str | None:
    """Apply ``case`` to the protocol copy at ``root`` and return what is wrong with its
    refusal (None: refused by freeze and by ``check --out`` with the expected file, field
    and rule, the CLI's line and exit code 2, nothing written)."""
    detail = case.edit(root)
    before = _snapshot(root)
    try:
        freeze.freeze(root, [case.profile])
    except ProtocolError as exc:
        err = exc
    except Exception as exc:   # any other exception is the failure to report
        return f"raised {type(exc).__name__} instead of ProtocolError: {exc}"
    else:
        return "accepted: the profile was frozen"
    got = (err.file, err.field, err.rule)
    want = (str(root / case.file), case.field, case.rule)
    if got != want:
        return f"refused as {got}, expected {want} ({err.detail})"
    if detail is not None and detail not in err.detail:
        return f"detail {err.detail!r} lacks {detail!r}"
    out, stderr = scratch / "check.json", io.StringIO()
    with contextlib.redirect_stderr(stderr):
        code = cli_main(["--protocol-dir", str(root), "--stage2-lock",
                         str(scratch / "stage2.lock"), "check", "--profile", case.profile,
                         "--out", str(out)])
    if code != 2 or stderr.getvalue() != f"error: {err}\n":
        return f"check exited {code} with {stderr.getvalue()!r}"
    if out.exists():
        return "check wrote its stamp"
    if _snapshot(root) != before:
        return "something was written into the protocol directory"
    return None


def edge_problem(edge: Edge, root: Path) -> str | None:
    """Apply ``edge`` to the copy at ``root``; None if the profile loads and passes the
    design check, else the refusal."""
    edge.edit(root)
    try:
        design.check(protocol.load(edge.profile, root))
    except ProtocolError as exc:
        return f"refused: {exc}"
    return None


def run_all() -> tuple[dict[str, str | None], dict[str, str | None]]:
    """Every case and edge in its own temporary copy: id -> problem (None if as expected)."""
    results: dict[str, dict[str, str | None]] = {"cases": {}, "edges": {}}
    for kind, table in (("cases", CASES), ("edges", EDGES)):
        for item in table:
            with tempfile.TemporaryDirectory() as tmp:
                root = copy_protocol(Path(tmp))
                results[kind][item.id] = (refusal_problem(item, root, Path(tmp)) if kind == "cases"
                                          else edge_problem(item, root))
    return results["cases"], results["edges"]


def main() -> int:
    cases, edges = run_all()
    for kind, results in (("case", cases), ("edge", edges)):
        for name, problem in results.items():
            if problem is not None:
                print(f"{kind} {name}: {problem}")
    bad = sum(p is not None for p in cases.values())
    print(f"{len(cases)} cases: {len(cases) - bad} refused with file and field, {bad} otherwise")
    bad_edges = sum(p is not None for p in edges.values())
    print(f"{len(edges)} values at a sanity bound: {len(edges) - bad_edges} accepted, "
          f"{bad_edges} refused")
    return 1 if bad or bad_edges else 0


if __name__ == "__main__":
    sys.exit(main())
