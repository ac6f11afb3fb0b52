"""Design check: can each confirmatory contrast reach alpha at its declared S?

A one-condition contrast is tested by the exact sign-flip test over its S session
effects: 2^S equally likely sign patterns, so the smallest attainable p is 2/2^S
two-sided (the identity and its mirror) and 1/2^S one-sided. A condition-weighted
contrast (``conditions``) is tested by the exact Wilcoxon signed-rank test over its J
session tuples (``analysis.across``); J is at most S (a study declares one S for every
condition), and W+ at its extreme has probability 2^-J (all signs alike), so the same
bound holds with S = J. A cross-study contrast (``terms``) has the same test over the
session labels every term's study has: J = the smallest S of its terms' studies. Holm's
first (most lenient) step multiplies the smallest raw p of a family of m contrasts by m,
so a confirmatory contrast can only pass if m * p_min < alpha (``analysis.contrasts``: a
claim needs p_holm < alpha).

The arithmetic is exact (``fractions.Fraction``): 2^-S is no float for large S
(``2.0**S`` overflows at S = 1024), and the comparison with alpha is then exact for any S;
the rows report p_min and the Holm bound as floats (exact for every S the schema admits).
"""

from fractions import Fraction

from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.model import Contrast, Family

SIGN_FLIP, TUPLE_WILCOXON = "sign-flip", "wilcoxon-session-tuples"
"""The test of a contrast (the ``test`` column of ``analysis.contrasts`` rows; not imported
from there, so that the design check does not load the statistics stack)."""


def min_attainable_p(sessions: int, alternative: str) -> Fraction:
    """Smallest p of the exact sign-flip test at S = ``sessions``, and of the exact
    Wilcoxon signed-rank test over J = ``sessions`` session tuples, as an exact
    fraction."""
    return Fraction(2 if alternative == "two-sided" else 1, 2**sessions)


def contrast_test(contrast: Contrast) -> str:
    """The test of a contrast: Wilcoxon over session tuples across conditions or studies,
    the sign-flip test at one condition."""
    return TUPLE_WILCOXON if contrast.across else SIGN_FLIP


def contrast_sessions(protocol, family: Family, contrast: Contrast) -> int:
    """S of a contrast's study; for a cross-study contrast the number of session tuples J,
    the smallest S of its terms' studies (session labels run 1..S in every study)."""
    if contrast.terms is not None:
        return min(protocol.studies[t.study].sessions for t in contrast.terms)
    return protocol.studies[family.study].sessions


def design_rows(protocol) -> list[dict]:
    """One row per contrast: its test, S, family size m, p_min and the Holm bound m * p_min."""
    alpha = protocol.analysis["alpha"]
    rows = []
    for family_id, family in protocol.families.items():
        size = len(family.contrasts)
        for index, contrast in enumerate(family.contrasts):
            sessions = contrast_sessions(protocol, family, contrast)
            p_min = min_attainable_p(sessions, contrast.alternative)
            rows.append({"family": family_id, "index": index, "contrast": contrast.id,
                         "status": contrast.status, "test": contrast_test(contrast),
                         "sessions": sessions, "family_size": size,
                         "alternative": contrast.alternative, "p_min": float(p_min),
                         "holm_bound": float(size * p_min),
                         "reachable": size * p_min < Fraction(alpha)})
    return rows


def check(protocol) -> list[dict]:
    """Refuse a confirmatory contrast whose best Holm-adjusted p is not below alpha."""
    alpha = protocol.analysis["alpha"]
    rows = design_rows(protocol)
    for row in rows:
        if row["status"] == "confirmatory" and not row["reachable"]:
            side = "2/2^S" if row["alternative"] == "two-sided" else "1/2^S"
            raise ProtocolError(
                protocol.path(f"claims/{row['family']}.yaml"), f"contrasts[{row['index']}]",
                "design cannot reach alpha",
                f"contrast '{row['contrast']}' ({row['test']}): S = {row['sessions']} "
                f"sessions, {row['alternative']} p_min = {side} = {row['p_min']:.6g}, times "
                f"family size m = {row['family_size']} gives {row['holm_bound']:.6g} >= "
                f"alpha = {alpha:g}; add sessions or make it descriptive")
    return rows
