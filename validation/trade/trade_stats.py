"""Ensemble statistics of the trade study: means with Student t intervals, paired and unpaired shifts
against a reference setting, and the verdict. Standard library only.

Level: two-sided 95 % (LEVEL). With n seeds the interval of a mean is mean +- t(0.975, n-1) s / sqrt(n)
(Student 1908). A shift is paired when seed k of the setting and seed k of the reference start from
the same prepared sample: the differences d_k = x_k - r_k give shift = mean(d), interval
+- t(0.975, n-1) sd(d) / sqrt(n). A knob that changes the sample (the number of grains) cannot be
paired: its shift is the difference of the means with Welch's interval (Welch 1947), se^2 =
s_x^2/n_x + s_r^2/n_r, df = se^4 / ((s_x^2/n_x)^2/(n_x-1) + (s_r^2/n_r)^2/(n_r-1)).

Verdict of a shift against the seed spread sigma (the standard deviation over the seeds of the
reference setting):
  indistinguishable  the interval contains 0 and its half-width is at most FRACTION x sigma
  biased             the interval excludes 0
  inconclusive       the interval contains 0 but is wider than FRACTION x sigma: the ensemble cannot
                     tell; the issue's header names only the first two, and calling such a setting
                     "biased" would claim a bias nobody measured, so the third value is written
                     (the preset derivation treats it like "biased": not shown to be free)
FRACTION = 0.5: a bias of half the seed spread adds in quadrature to the spread of a single run,
sqrt(1 + 0.5^2) = 1.12, i.e. it makes one run's error at most 12 % larger than the sample-to-sample
variation the user has anyway. A measure without spread (sigma = 0: deterministic, e.g. the step
divergence of the reference against itself) is indistinguishable only with a zero-width interval at 0.
"""

import functools
import math
import statistics

LEVEL = 0.95
FRACTION = 0.5
VERDICTS = ("indistinguishable", "biased", "inconclusive")


def t_pdf(x, df):
    c = math.lgamma((df + 1) / 2) - math.lgamma(df / 2) - 0.5 * math.log(df * math.pi)
    return math.exp(c - (df + 1) / 2 * math.log1p(x * x / df))


def t_cdf(x, df, intervals=600):
    """P(T <= x) for Student's t with df > 0 degrees of freedom (composite Simpson rule on [0, |x|]
    after the substitution x = tan(u), which keeps the heavy tails of small df finite)."""
    if x == 0:
        return 0.5
    a, b = 0.0, math.atan(abs(x))
    h = (b - a) / intervals
    f = lambda u: t_pdf(math.tan(u), df) / math.cos(u) ** 2  # noqa: E731
    s = f(a) + f(b) + sum((4 if i % 2 else 2) * f(a + i * h) for i in range(1, intervals))
    half = s * h / 3
    return 0.5 + half if x > 0 else 0.5 - half


def t_quantile(p, df):
    """x with t_cdf(x, df) = p, 0 < p < 1 (bisection to 1e-10)."""
    if not 0 < p < 1:
        raise ValueError(f"t_quantile: p = {p} outside (0, 1)")
    if p < 0.5:
        return -t_quantile(1 - p, df)
    lo, hi = 0.0, 1.0
    while t_cdf(hi, df) < p:
        lo, hi = hi, 2 * hi
    while hi - lo > 1e-10 * max(1.0, hi):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t_cdf(mid, df) < p else (lo, mid)
    return 0.5 * (lo + hi)


@functools.lru_cache(maxsize=None)
def t_critical(df, level=LEVEL):
    return t_quantile(0.5 + level / 2, df)


def mean_interval(values, level=LEVEL):
    """(mean, low, high) of the mean of `values`; the interval is None-wide ((mean, nan, nan)) for one value."""
    n = len(values)
    if n == 0:
        raise ValueError("mean_interval: no values")
    m = statistics.fmean(values)
    if n == 1:
        return m, math.nan, math.nan
    h = t_critical(n - 1, level) * statistics.stdev(values) / math.sqrt(n)
    return m, m - h, m + h


def paired_shift(values, reference, level=LEVEL):
    """(shift, low, high, n) of values - reference over the keys (seeds) present in both dicts."""
    keys = sorted(set(values) & set(reference))
    m, lo, hi = mean_interval([values[k] - reference[k] for k in keys], level) if keys else (math.nan,) * 3
    return m, lo, hi, len(keys)


def welch_shift(values, reference, level=LEVEL):
    """(shift, low, high, n) of mean(values) - mean(reference), independent samples (Welch)."""
    x, r = list(values), list(reference)
    if len(x) < 2 or len(r) < 2:
        return math.nan, math.nan, math.nan, min(len(x), len(r))
    vx, vr = statistics.variance(x) / len(x), statistics.variance(r) / len(r)
    shift = statistics.fmean(x) - statistics.fmean(r)
    se2 = vx + vr
    if se2 == 0:
        return shift, shift, shift, min(len(x), len(r))
    df = se2 ** 2 / (vx ** 2 / (len(x) - 1) + vr ** 2 / (len(r) - 1))
    h = t_critical(df, level) * math.sqrt(se2)
    return shift, shift - h, shift + h, min(len(x), len(r))


def trend_shift(points, reference, target, level=LEVEL):
    """(shift, low, high, df) at the setting `target` predicted by the trend of a measure in a numeric
    knob, pooled over every setting from `reference` to `target` and blocked by seed:

        y_kj = a_k + b x_j + e_kj     (seed k, setting x_j; a_k: the seed's own level)

    b by least squares within seeds (each seed centred on its own mean), s^2 = SSE / (N - K - 1)
    (N points, K seeds with at least two settings), shift = b (target - reference), interval
    +- t(0.975, N - K - 1) s / sqrt(Sxx) |target - reference| (a regression slope's interval; Draper
    and Smith, Applied Regression Analysis, ch. 1). points: [(seed, x, y)] of the settings the line
    is fitted to. The ensemble of one setting gives an interval of about +- sd(d) t / sqrt(n); the
    trend uses all settings at once, so on chaotic measures it resolves shifts the single setting's
    pairs cannot. Assumes the shift grows linearly in x over the settings fitted."""
    by_seed = {}
    for k, x, y in points:
        by_seed.setdefault(k, []).append((x, y))
    groups = [v for v in by_seed.values() if len({x for x, _ in v}) >= 2]
    n = sum(len(v) for v in groups)
    df = n - len(groups) - 1
    if df < 1:
        return math.nan, math.nan, math.nan, max(df, 0)
    sxx = sxy = 0.0
    centred = []
    for v in groups:
        mx, my = statistics.fmean(x for x, _ in v), statistics.fmean(y for _, y in v)
        centred += [(x - mx, y - my) for x, y in v]
    sxx = sum(dx * dx for dx, _ in centred)
    sxy = sum(dx * dy for dx, dy in centred)
    if sxx == 0:
        return math.nan, math.nan, math.nan, df
    b = sxy / sxx
    sse = sum((dy - b * dx) ** 2 for dx, dy in centred)
    lever = abs(target - reference)
    shift = b * (target - reference)
    h = t_critical(df, level) * math.sqrt(sse / df / sxx) * lever
    return shift, shift - h, shift + h, df


def shift_p_value(row_shift, low, high, n, level=LEVEL):
    """Two-sided p-value of a paired shift (t test, n - 1 degrees of freedom) from its interval:
    se = half-width / t(level, n - 1). nan without an interval; 0 for a non-zero shift of zero width."""
    if n < 2 or math.isnan(low) or math.isnan(high):
        return math.nan
    se = (high - low) / 2 / t_critical(n - 1, level)
    if se == 0:
        return 1.0 if row_shift == 0 else 0.0
    return 2 * (1 - t_cdf(abs(row_shift) / se, n - 1))


def seed_spread(reference_values):
    """Standard deviation over the seeds of the reference setting (nan below two seeds)."""
    v = list(reference_values)
    return statistics.stdev(v) if len(v) > 1 else math.nan


def verdict(low, high, spread, fraction=FRACTION):
    """indistinguishable / biased / inconclusive (module docstring); None without an interval."""
    if math.isnan(low) or math.isnan(high):
        return None
    if low > 0 or high < 0:
        return "biased"
    half = (high - low) / 2
    return "indistinguishable" if half <= fraction * spread else "inconclusive"


def loglog_slope(xs, ys):
    """Least-squares slope of log y against log x (the observed order of a measure in the step)."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = statistics.fmean(lx), statistics.fmean(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
