"""95 % Student t-intervals of a mean over seeds, for the result scripts not yet ported to `star report`
(tables.py). The eval's own tables (`star eval`) compute theirs in Rust."""
import math
import statistics

# Two-sided 95 % Student t quantiles by degrees of freedom (1..30); normal beyond.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
       2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def interval(xs):
    """(mean, low, high) of xs; low and high None for a single value; None for none."""
    xs = list(xs)
    if not xs:
        return None
    m = statistics.fmean(xs)
    if len(xs) < 2:
        return m, None, None
    t = T95[len(xs) - 2] if len(xs) - 1 <= len(T95) else 1.96
    half = t * statistics.stdev(xs) / math.sqrt(len(xs))
    return m, m - half, m + half


def fmt(iv, digits=2, mark=False):
    """'+m [+lo, +hi]', with '*' after it when `mark` and the interval excludes 0."""
    if iv is None:
        return "–"
    m, lo, hi = iv
    if lo is None:
        return f"{m:+.{digits}f}"
    star = "*" if mark and (lo > 0 or hi < 0) else ""
    return f"{m:+.{digits}f} [{lo:+.{digits}f}, {hi:+.{digits}f}]{star}"
