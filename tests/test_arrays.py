"""Tests for meshlap._arrays: the row cross product is NumPy's to the bit (it replaces
``np.cross`` where a mesh's faces are measured), safe division fills where the divisor is 0."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from meshlap._arrays import cross_rows, safe_divide

ROWS = st.integers(1, 40).flatmap(
    lambda k: st.tuples(*[arrays(np.float64, (k, 3), elements=st.floats(
        -1e150, 1e150, allow_subnormal=True)) for _ in range(2)]))


@settings(max_examples=200, deadline=None)
@given(ROWS)
def test_cross_rows_is_numpys_cross_to_the_bit(ab):
    a, b = ab
    assert np.array_equal(cross_rows(a, b), np.cross(a, b))


def test_cross_rows_of_strided_views_and_non_finite_values():
    rng = np.random.default_rng(0)
    T = rng.normal(size=(50, 3, 3))
    a, b = T[:, 1] - T[:, 0], T[:, 2]  # a view with a stride of 9 doubles
    assert np.array_equal(cross_rows(a, b), np.cross(a, b))
    a[3, 0], b[4, 1] = np.inf, np.nan
    with np.errstate(invalid="ignore"):
        np.testing.assert_array_equal(cross_rows(a, b), np.cross(a, b))
    assert cross_rows(a, b).flags.c_contiguous


def test_safe_divide_fills_where_the_divisor_is_zero():
    out = safe_divide(np.array([[1.0, 2.0], [3.0, 4.0]]), np.array([[2.0], [0.0]]), fill=-1.0)
    assert out.tolist() == [[0.5, 1.0], [-1.0, -1.0]]


def test_memo_by_content_follows_the_contents_and_keeps_values_read_only():
    from meshlap import _arrays

    calls = []

    def compute(a):
        calls.append(1)
        return a * 2, int(a.sum())

    a = np.arange(6)
    first = _arrays.memo_by_content("double", (a,), lambda: compute(a))
    again = _arrays.memo_by_content("double", (a.copy(),), lambda: compute(a))
    assert again is first and len(calls) == 1  # equal contents, another array: kept
    with pytest.raises(ValueError):
        first[0][0] = 5
    a[0] = 7  # edited in place: computed afresh
    assert _arrays.memo_by_content("double", (a,), lambda: compute(a))[1] == first[1] + 7
    assert len(calls) == 2
    assert _arrays.memo_by_content("other", (a,), lambda: "x") == "x"  # labels kept apart
