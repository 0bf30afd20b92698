"""sylva.write_report: the run's report.html (docs/report.md); its page is checked in a browser by
tests/report/, here only what Python sees."""

import pytest

import sylva


def test_report_of_a_run(small, tmp_path):
    sylva.run_experiment(small, out=tmp_path)
    r = sylva.write_report(tmp_path)
    assert r.path == tmp_path / "report.html"
    assert r.bytes == (tmp_path / "report.html").stat().st_size
    assert r.patches_shown == r.patches_total > 0
    text = (tmp_path / "report.html").read_text()
    assert text.startswith("<!DOCTYPE html>") and '"absorbed_area_nir"' in text
    thinned = sylva.write_report(tmp_path, max_patches=10)
    assert thinned.patches_shown <= 10 < thinned.patches_total


def test_report_of_a_folder_that_is_not_a_run(tmp_path):
    with pytest.raises(sylva.InputError, match="is not a sylva run folder: it has no run.json"):
        sylva.write_report(tmp_path)
    with pytest.raises(ValueError, match="max_patches = 0"):
        sylva.write_report(tmp_path, max_patches=0)
