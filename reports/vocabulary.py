"""The one vocabulary of verdicts of every dem2d report (reports/latest, reports/paper, reports/trade,
reports/study, reports/acceptance): each word, what it means, and how it is counted and coloured.

    a check              pass | fail | info
        its reference is a closed form, an independent computation, a bound or a golden regression;
        fail is a defect of the code or of the case; info is a recorded value without a reference
    a claim of the paper reproduced | differs | inconclusive | not tested
        its reference is a number or a band the paper states: one deterministic computation is
        reproduced or differs; a seed ensemble is decided by its 95 % interval
        (validation/study/verdicts.py), which may also be inconclusive; not tested: no evidence
        (fewer than 3 seeds, runs that cannot test it, a solver that cannot run the case)
    an invariant         holds | violated
        a property true by construction (conservation, a fixed boundary, bit-identity)

"differs" is a finding about the model, never a failure; a report fails (make report exits non-zero,
reports/report_verdict.py) on `fail` and `violated` only. The same words are written by the C++ harness
(validation/harness/verdict.hpp) and enforced by docs/schemas/results.schema.json.
Standard library only.
"""

CHECK = ("pass", "fail", "info")
CLAIM = ("reproduced", "differs", "inconclusive", "not tested")
INVARIANT = ("holds", "violated")
VERDICTS = CHECK + CLAIM + INVARIANT
FAMILIES = (("checks", CHECK), ("claims of the paper", CLAIM), ("invariants", INVARIANT))

FAILURES = ("fail", "violated")                 # a defect: the report's banner and exit status
ATTENTION = ("fail", "violated", "differs")     # listed on the first screen of a report

MEANING = {
    "pass": "within the tolerance of its reference (a closed form, an independent computation, a bound, a golden regression)",
    "fail": "outside it: a defect of the code or of the case",
    "info": "a recorded value without a reference",
    "reproduced": "the paper's number or band is met (for a seed ensemble: the whole 95 % interval of the seed mean inside the band)",
    "differs": "the paper's number or band is not met (for a seed ensemble: the whole interval outside the band): "
               "a finding about the model, not a defect",
    "inconclusive": "the 95 % interval of the seed mean straddles an edge of the band: the seeds cannot tell",
    "not tested": "no evidence: fewer than 3 seeds, runs that cannot test it, or a solver that cannot run the case",
    "holds": "a property true by construction held",
    "violated": "a property true by construction did not hold: a defect",
}

# the stylesheet's colour of each verdict (reports/templates/report.css: .v-good, .v-bad, ...)
TONE = {"pass": "good", "reproduced": "good", "holds": "good", "fail": "bad", "violated": "bad",
        "differs": "differs", "inconclusive": "open", "not tested": "none", "info": "none"}


def check(passed):
    return "pass" if passed else "fail"


def claim(met):
    """A claim of the paper compared on one deterministic computation (no seed ensemble)."""
    return "reproduced" if met else "differs"


def invariant(held):
    return "holds" if held else "violated"


def tone(verdict):
    """The colour class of a verdict; "unknown" for a word outside the vocabulary."""
    return TONE.get(verdict, "unknown")


def family(verdict):
    return next((name for name, words in FAMILIES if verdict in words), None)


def counts(verdicts):
    """{verdict: n} in the vocabulary's order, the verdicts that occur only."""
    verdicts = list(verdicts)
    return {v: verdicts.count(v) for v in VERDICTS if v in verdicts}


def counts_text(verdicts):
    """'12 checks: 10 pass, 2 info; 3 claims of the paper: 1 reproduced, 2 differs': every family that
    occurs, with the words that occur (a trade report with no claim never says '0 differ')."""
    found = counts(verdicts)
    parts = []
    for name, words in FAMILIES:
        mine = {v: found[v] for v in words if v in found}
        if mine:
            total = sum(mine.values())
            noun = name if total != 1 else {"checks": "check", "claims of the paper": "claim of the paper",
                                            "invariants": "invariant"}[name]
            parts.append(f"{total} {noun}: " + ", ".join(f"{n} {v}" for v, n in mine.items()))
    return "; ".join(parts) or "no verdicts"
