"""Tests for meshlap.oracle: the log-scale search finds known minima, on integers and at the
range's edge, keeps to its budget, is deterministic, and gives one-line errors."""

from __future__ import annotations

import numpy as np
import pytest
from meshlap import denoise, oracle

# --------------------------------------------------------------------------------------------
# oracle search


def test_oracle_finds_a_known_minimum_on_a_log_scale():
    calls = []

    def f(p):
        calls.append(p)
        return (np.log(p) - np.log(0.0123)) ** 2

    r = oracle.oracle_search(f, 1e-5, 10.0, rtol=1e-3)
    assert r.best == pytest.approx(0.0123, rel=2e-3)
    assert r.evaluations == len(calls) == len(set(calls))  # no parameter evaluated twice
    assert r.value == min(r.values) and "best 0.0123" in str(r)


def test_oracle_on_integers_and_at_the_range_edge():
    r = oracle.oracle_search(lambda k: (k - 37) ** 2, 1, 1000, integer=True)
    assert r.best == 37 and all(isinstance(p, int) for p in r.parameters)
    edge = oracle.oracle_search(lambda p: p, 1.0, 100.0)
    assert edge.best == 1.0  # an edge answer: the range should grow


def test_oracle_keeps_to_its_budget_and_is_deterministic():
    def f(p):
        return np.sin(5 * np.log(p)) + 0.1 * np.log(p) ** 2

    a = oracle.oracle_search(f, 1e-3, 1e3, max_evaluations=12)
    b = oracle.oracle_search(f, 1e-3, 1e3, max_evaluations=12)
    assert a.evaluations <= 12 and a == b


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"lo": 0.0}, r"^lo, hi: need 0 < lo < hi"),
        ({"lo": 5.0, "hi": 1.0}, r"^lo, hi: need 0 < lo < hi"),
        ({"points": 2}, r"^points: must be an integer >= 3"),
        ({"rtol": 0.0}, r"^rtol: must be a positive number"),
        ({"max_evaluations": 3}, r"^max_evaluations: must be an integer >= points"),
        ({"objective": lambda p: float("nan")}, r"^objective: returned nan at 1.0"),
        ({"objective": lambda p: "x"}, r"^objective: returned 'x' at 1.0, not a number"),
    ],
)
def test_oracle_bad_arguments_give_one_line(kwargs, message):
    args = {"objective": lambda p: p, "lo": 1.0, "hi": 10.0, **kwargs}
    with pytest.raises(ValueError, match=message) as info:
        oracle.oracle_search(args.pop("objective"), args.pop("lo"), args.pop("hi"), **args)
    assert "\n" not in str(info.value)


def test_denoise_reexports_the_search():
    assert denoise.oracle_search is oracle.oracle_search
