"""A claim's verdict from a seed ensemble, decided by its interval (issue 27 item 1).

For a claim and a configuration, each sample seed whose runs test the claim gives one value
(validation/claims/). With n of them (n >= 3; fewer: `not tested`):

    mean and its 95 % interval  mean +- t(0.975, n - 1) s / sqrt(n)   (Student t; s the sample
                                standard deviation)
                                for a `ratio` claim on the log scale: the geometric mean and the
                                interval exp(mean(ln v) +- t s_ln / sqrt(n))
    reproduced                  the interval lies inside the band
    differs                     the interval lies outside it (wholly below or above)
    inconclusive                the interval straddles an edge of the band
    not tested                  fewer than 3 seeds with a value

The rule is symmetric: reproduced and differs each need the whole interval on their side of an edge.
t quantiles: the 0.975 quantile of Student's t (any table, e.g. Abramowitz and Stegun 26.7; they
agree with the inverse of the regularised incomplete beta function to the digits given).
A claim with sub-rows whose claim is a conjunction (unique_relation: both comparisons must hold)
takes the verdict of its parts: reproduced only if every part is, differs if any part does,
inconclusive if a part is, else (a part not tested) not tested.
Standard library only.
"""

import math
import statistics

T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228,
        11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120, 17: 2.110, 18: 2.101, 19: 2.093, 20: 2.086,
        25: 2.060, 30: 2.042, 40: 2.021, 60: 2.000, 120: 1.980}
MIN_SEEDS = 3
VERDICTS = ("reproduced", "differs", "inconclusive", "not tested")


def t975(df):
    if df in T975:
        return T975[df]
    keys = sorted(T975)
    if df > keys[-1]:
        return 1.960
    hi = next(k for k in keys if k > df)
    lo = max(k for k in keys if k < df)
    return T975[lo] + (T975[hi] - T975[lo]) * (df - lo) / (hi - lo)  # linear between table rows


def interval(values, kind):
    """(mean, low, high) of the 95 % interval of the seed mean; None with fewer than MIN_SEEDS."""
    values = [v for v in values if v is not None and not math.isnan(v)]
    if len(values) < MIN_SEEDS:
        return None
    log = kind == "ratio" and all(v > 0 and math.isfinite(v) for v in values)
    xs = [math.log(v) for v in values] if log else values
    if not all(math.isfinite(x) for x in xs):
        m = statistics.fmean(values) if all(math.isfinite(v) for v in values) else math.inf
        return m, min(values), max(values)
    m, s = statistics.fmean(xs), statistics.stdev(xs)
    half = t975(len(xs) - 1) * s / math.sqrt(len(xs))
    if log:
        return math.exp(m), math.exp(m - half), math.exp(m + half)
    return m, m - half, m + half


def decide(ci, low, high):
    """The verdict of an interval (mean, ci_low, ci_high) against the band [low, high]."""
    if ci is None:
        return "not tested"
    _, a, b = ci
    if a >= low and b <= high:
        return "reproduced"
    if b < low or a > high:
        return "differs"
    return "inconclusive"


def combine(verdicts):
    """A conjunction's verdict from its parts' verdicts."""
    verdicts = list(verdicts)
    if not verdicts or all(v == "not tested" for v in verdicts):
        return "not tested"
    if "differs" in verdicts:
        return "differs"
    if all(v == "reproduced" for v in verdicts):
        return "reproduced"
    return "inconclusive" if "inconclusive" in verdicts else "not tested"  # a part untested: not decided
