"""Rendering every case file gives exactly the saved golden case trees (tests/golden/);
regenerate them with `.venv/bin/python tests/golden_cases.py` and review the diff."""

from __future__ import annotations

import difflib

import pytest
from golden_cases import GOLDEN, KEYS, case_names, files, render


@pytest.mark.parametrize("method", KEYS)
@pytest.mark.parametrize("name", case_names())
def test_rendering_matches_the_golden_case(tmp_path, name, method):
    golden = GOLDEN / name / method
    assert golden.is_dir(), f"no golden case for {name}/{method}: run tests/golden_cases.py"
    rendered = render(name, method, tmp_path / method)
    want, got = files(golden), files(rendered)
    assert sorted(got) == sorted(want), "the case tree has other files than the golden one"
    for rel, path in got.items():
        a, b = want[rel].read_text(), path.read_text()
        if a != b:
            diff = "".join(
                difflib.unified_diff(
                    a.splitlines(True), b.splitlines(True), f"golden/{rel}", f"rendered/{rel}"
                )
            )
            pytest.fail(f"{name}/{method}/{rel} differs from the golden case:\n{diff}")
        assert (path.stat().st_mode & 0o111) == (want[rel].stat().st_mode & 0o111), rel
