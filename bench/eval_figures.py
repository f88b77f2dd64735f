"""Shared by the bench scripts' tables: figures out of `aerial_lift eval --json` files, and the
table cell of one figure over seeds."""
import math
import statistics


def get(figures, *path):
    """The number at `path` in an eval JSON, NaN where it is missing or not a number."""
    for key in path:
        if not isinstance(figures, dict) or key not in figures:
            return float("nan")
        figures = figures[key]
    return figures if isinstance(figures, (int, float)) else float("nan")


def cell(values, single_note=""):
    """'-' without values, one value with `single_note` after it, else mean ± sd (NaNs left out)."""
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return "-"
    if len(values) == 1:
        return f"{values[0]:.2f}{single_note}"
    return f"{statistics.mean(values):.2f} ± {statistics.stdev(values):.2f}"
