"""GOMS over numpy arrays equals its scalar calls and the command line's table."""

import numpy as np
import pytest

import sylva
from conftest import read_csv, run_cli


def test_arrays_equal_scalar_calls():
    p = sylva.GomsParameters()
    vza = np.linspace(-65, 65, 27)
    k = sylva.goms_proportions(p, 45, 180, vza, 180)
    assert k.kc.shape == (27,) and k.kc.dtype == np.float64
    for i, z in enumerate(vza):
        t = sylva.goms_terms(p, 45, 180, float(z), 180)
        assert (k.kc[i], k.kt[i], k.kg[i], k.kz[i]) == pytest.approx((t["kc"], t["kt"], t["kg"], t["kz"]), rel=1e-12,
                                                                     abs=1e-15)
    np.testing.assert_allclose(k.kc + k.kt + k.kg + k.kz, 1, rtol=1e-12)


def test_broadcasting_over_suns_and_views():
    p = sylva.GomsParameters(lambda_r2=0.1, b_over_r=2.0, h_over_b=2.0, dh_over_b=0.5)
    sza = np.array([10.0, 30.0, 50.0])[:, None]
    vza = np.linspace(0, 60, 7)[None, :]
    k = sylva.goms_proportions(p, sza, 180, vza, 0)
    assert k.kg.shape == (3, 7)
    for i in range(3):
        row = sylva.goms_proportions(p, float(sza[i, 0]), 180, vza[0], 0)
        np.testing.assert_allclose(k.kg[i], row.kg, rtol=1e-12, atol=1e-15)
    # Hotspot: the view along the sun sees no shadow.
    hot = sylva.goms_proportions(p, 30, 180, 30, 180)
    assert float(hot.kz) == pytest.approx(0, abs=1e-9) and float(hot.kt) == pytest.approx(0, abs=1e-9)


def test_brf_from_signatures():
    k = sylva.goms_proportions(None, 45, 180, np.array([-30.0, 0.0, 45.0]), 180)
    s = sylva.GomsSignatures(c=0.46, t=0.05, g=0.15, z=0.05)
    brf = sylva.goms_brf(k, s)
    np.testing.assert_allclose(brf, 0.46 * k.kc + 0.05 * k.kt + 0.15 * k.kg + 0.05 * k.kz)


def test_invalid_parameters_raise():
    with pytest.raises(sylva.InputError):
        sylva.goms_proportions(sylva.GomsParameters(b_over_r=-1), 45, 180, 0, 0)
    with pytest.raises(sylva.InputError):
        sylva.GomsParameters(lambda_r2=-0.1).validate()


def test_run_goms_equals_the_command_line(cli, source_dir, tmp_path):
    example = source_dir / "examples" / "goms_paper.yaml"
    run_cli(cli, "goms", example, "-o", tmp_path)
    rows = read_csv(tmp_path / "goms.csv")
    t = sylva.run_goms(example)
    assert len(rows) == len(t.brf)
    for i, row in enumerate(rows):
        assert row["band"] == t.band[i]
        assert float(row["vza_deg"]) == t.vza_deg[i] and float(row["vaa_deg"]) == t.vaa_deg[i]
        for key in ("kc", "kt", "kg", "kz", "brf"):
            assert row[key] == f"{getattr(t, key)[i]:.6f}", key
