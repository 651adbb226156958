"""What the claims read from one shear run, and the paper's case matrix as role names.

B(W)       the breakage factor (paper D50, Eq. 4-5; time-series column breakage_factor_paper_d50)
           against the Eq. 2 sliding work per unit area W (sliding_work_per_area_J_m2)
breaks(W)  the number of discs broken off so far (column `breaks`) against W
at equal W two runs compared on a common grid of W: linear interpolation between rows
"""

GRAINS = ["C3", "C4", "C5A", "CMIX"]
STATES = ("loose", "dense")
BCS = ("cs", "cv")


def role(grain, state, bc, damage):
    """The key of one case of the paper's matrix in a group of runs (damage: bool), built from its
    factors; a key is never parsed back into them."""
    return f"{grain}_{state}_{bc}_{'damage' if damage else 'nodamage'}"


# each damage case of the matrix -> its no-damage twin
TWINS = {role(g, s, b, True): role(g, s, b, False) for g in ["Single"] + GRAINS for s in STATES for b in BCS}


def work(run):
    return run.column("sliding_work_per_area_J_m2")


def curve(run):
    """(W, B) of a run; B = 1 throughout for a run without clusters' columns."""
    w = work(run)
    return w, run.column("breakage_factor_paper_d50") if run.has("breakage_factor_paper_d50") else [1.0] * len(w)


def break_counts(run):
    """(W, number of discs broken off so far)."""
    w = work(run)
    return w, run.column("breaks") if run.has("breaks") else [0] * len(w)


def final_breakage(run):
    return curve(run)[1][-1]


def final_breaks(run):
    return break_counts(run)[1][-1]


def interp(xs, ys, x):
    """y at x, linear between rows (xs non-decreasing); the end values outside."""
    if x <= xs[0]:
        return ys[0]
    for k in range(1, len(xs)):
        if xs[k] >= x:
            x0, x1 = xs[k - 1], xs[k]
            return ys[k] if x1 == x0 else ys[k - 1] + (ys[k] - ys[k - 1]) * (x - x0) / (x1 - x0)
    return ys[-1]


def breaks_between(run, w_low, w_high):
    """Discs broken off while W went from w_low to w_high (interpolated between rows)."""
    w, n = break_counts(run)
    return interp(w, n, w_high) - interp(w, n, w_low)


def mean_excess_breakage(run, w_end, points=50):
    """The mean of B - 1 over W in [0, w_end] (midpoint rule on a grid of `points`)."""
    w, b = curve(run)
    return sum(interp(w, b, w_end * (k + 0.5) / points) - 1.0 for k in range(points)) / points
