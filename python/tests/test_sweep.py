"""The sweep: the program's table, point for point; the Dask sweep equal to it."""

import csv
import math
import subprocess

import numpy as np
import pandas as pd
import pytest

import sixdof

AXES = dict(altitude=(0.0, 3000.0, 4), speed=(30.0, 80.0, 11))


@pytest.fixture(scope="module")
def navion():
    return sixdof.Aircraft.builtin("navion")


@pytest.fixture(scope="module")
def df(navion):
    return sixdof.sweep(navion, **AXES)


def test_one_row_per_point_in_row_major_order(df):
    assert len(df) == 44
    assert list(df.columns[:5]) == ["altitude", "speed", "status", "reason", "limiting"]
    assert list(df["altitude"][:11]) == [0.0] * 11
    assert list(df["speed"][:11]) == [30.0 + 5 * i for i in range(11)]
    assert set(df["status"]) <= {"ok", "limit", "no_convergence", "invalid"}
    ok = df[df["status"] == "ok"]
    assert len(ok) > 20 and (ok["reason"] == "").all()
    assert df[df["status"] != "ok"]["alpha"].isna().all()
    # Trimmed level flight: alpha falls as the speed rises at each altitude, load 1.
    for _, line in ok.groupby("altitude"):
        assert (np.diff(line["alpha"]) < 0).all()
    np.testing.assert_allclose(ok["load_factor"], 1.0, atol=1e-9)


def test_the_points_equal_single_trims(navion, df):
    row = df[(df["altitude"] == 1000.0) & (df["speed"] == 55.0)].iloc[0]
    tp = navion.trim(altitude=1000.0, speed=55.0)
    # Warm-started from a neighbour, the sweep converges to the same point.
    assert row["alpha"] == pytest.approx(tp.alpha, abs=1e-9)
    sp = [m for m in tp.modes() if m.name == "short_period"][0]
    assert row["short_period_frequency"] == pytest.approx(sp.wn, rel=1e-7)


def test_the_table_equals_the_programs_csv(df, program, tmp_path):
    out = tmp_path / "sweep.csv"
    subprocess.run([program, "sweep", "--altitude", "0m..3000m:4", "--speed",
                    "30m/s..80m/s:11", "--out", str(out)], check=True, capture_output=True)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0].keys()) == list(df.columns)
    for row, (_, ours) in zip(rows, df.iterrows(), strict=True):
        for name, text in row.items():
            if name in ("status", "reason", "limiting"):
                assert ours[name] == text
            elif text == "":
                assert math.isnan(ours[name])
            else:
                assert ours[name] == float(text), name


def test_held_quantities_and_a_turn_grid(navion):
    bank = math.radians(30)
    t = sixdof.sweep(navion, altitude=1000.0, speed=(50.0, 60.0, 3), bank=bank)
    assert list(t["status"]) == ["ok"] * 3
    np.testing.assert_allclose(t["phi"], bank, rtol=1e-12)
    for speed, n in zip(t["speed"], t["load_factor"]):
        assert n == pytest.approx(navion.trim(altitude=1000.0, speed=speed, bank=bank).load_factor,
                                  rel=1e-9)


def test_without_pandas_a_dict_of_arrays(navion, monkeypatch):
    import builtins
    real = builtins.__import__

    def no_pandas(name, *a, **k):
        if name == "pandas":
            raise ImportError(name)
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", no_pandas)
    columns = sixdof.sweep(navion, speed=(40.0, 60.0, 3))
    assert isinstance(columns, dict) and isinstance(columns["alpha"], np.ndarray)


def test_dask_sweep_equals_the_single_process_one(navion):
    distributed = pytest.importorskip("distributed")
    import sixdof.dask

    axes = dict(altitude=(0.0, 3000.0, 7), speed=(30.0, 80.0, 11), gamma=(-0.05, 0.05, 3))
    single = sixdof.sweep(navion, **axes)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        # Chunks of 2 lines of 11 points: 11 chunks over both workers.
        spread = sixdof.dask.sweep(client, navion, chunk_size=22, **axes)
        whole = sixdof.dask.sweep(client, navion, chunk_size=10_000, **axes)
    pd.testing.assert_frame_equal(spread, single, check_exact=True)
    pd.testing.assert_frame_equal(whole, single, check_exact=True)


def test_chunks_are_whole_lines():
    import sixdof.dask

    assert sixdof.dask.chunks(10, 110, 25) == [(0, 2), (2, 4), (4, 6), (6, 8), (8, 10)]
    assert sixdof.dask.chunks(3, 30, 5) == [(0, 1), (1, 2), (2, 3)]
    with pytest.raises(sixdof.InputError):
        sixdof.dask.chunks(3, 30, 0)
