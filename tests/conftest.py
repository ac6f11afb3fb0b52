"""The robustness cases of the suite, counted: ``make test`` ends with one line per kind.

A test marked ``@pytest.mark.case(kind)`` is one case of that kind per parameter: a
malformed protocol that must be refused naming the file and the field, a value exactly at
a sanity bound that must load, an altered deviation record, a tampered, truncated or
deleted result record, a kill -9 at a seeded point of a run. The summary counts each
kind's cases and how many held, from the test reports (also under pytest-xdist, whose
workers send each report's ``user_properties``), so the counts the README states are the
ones a reader sees at the end of ``make test``.
"""

import json
from collections import Counter, defaultdict

CASE_KINDS = {
    "malformed protocols": "refused at check time naming file, field and rule",
    "values at a sanity bound": "accepted",
    "altered deviation records": "refused naming lock and field",
    "tampered records": "refused by name, or rebuilt",
    "kill -9 trials": "resumed to byte-identical records",
}
"""Each kind of case and what holding means for it, in the order the summary prints."""

_TALLY: defaultdict[str, Counter] = defaultdict(Counter)


def pytest_addoption(parser):
    parser.addoption("--case-counts", action="store_true",
                     help="with --collect-only: print the number of collected robustness "
                          "cases of each kind as one JSON line")


def collected_counts(items) -> dict[str, int]:
    """Collected robustness cases by kind."""
    counts = Counter(dict(item.user_properties).get("case") for item in items)
    return {kind: counts[kind] for kind in CASE_KINDS if counts[kind]}


def pytest_collection_modifyitems(items):
    for item in items:
        mark = item.get_closest_marker("case")
        if mark is not None:
            kind = mark.args[0]
            if kind not in CASE_KINDS:
                raise ValueError(f"{item.nodeid}: unknown case kind {kind!r}")
            item.user_properties.append(("case", kind))


def pytest_collection_finish(session):
    if session.config.getoption("--case-counts"):
        print("case counts: " + json.dumps(collected_counts(session.items)))


def pytest_runtest_logreport(report):
    kind = dict(report.user_properties).get("case")
    if kind is None:
        return
    if report.when == "call" or (report.when == "setup" and report.outcome != "passed"):
        _TALLY[kind][report.outcome] += 1


def summary_lines(tally) -> list[str]:
    """One line per kind run: held / cases, and how many failed or were skipped."""
    lines = []
    for kind, meaning in CASE_KINDS.items():
        counts = tally.get(kind)
        if not counts:
            continue
        total = sum(counts.values())
        rest = ", ".join(f"{n} {outcome}" for outcome, n in sorted(counts.items())
                         if outcome != "passed")
        lines.append(f"{kind}: {counts['passed']}/{total} {meaning}"
                     + (f" ({rest})" if rest else ""))
    return lines


def pytest_terminal_summary(terminalreporter):
    lines = summary_lines(_TALLY)
    if lines:
        terminalreporter.write_sep("=", "robustness cases")
        for line in lines:
            terminalreporter.write_line(line)
