"""Monte Carlo studies: the program's table, run for run; split into ranges or over a
Dask cluster, the same runs; the moments of a dispersion; errors as the program's."""

import csv
import math
import subprocess

import numpy as np
import pytest

import sixdof
import sixdof.dask

DISPERSE = ["mass:normal:5%", "Cm:uniform:20%", "cg_x:normal:0.05m"]


@pytest.fixture(scope="module")
def navion():
    return sixdof.Aircraft.builtin("navion")


@pytest.fixture(scope="module")
def df(navion):
    return sixdof.montecarlo(navion, 60, seed=7, disperse=DISPERSE)


def test_one_row_per_run_with_its_draws(navion, df):
    assert len(df) == 60
    assert list(df["run"]) == list(range(60))
    assert list(df.columns[:5]) == ["run", "turbulence_seed", "mass", "Cm", "cg_x"]
    assert (df["status"] == "ok").all()
    assert df["turbulence_seed"].isna().all()
    # The draws spread about the nominal: 4-sigma bounds of the mean of 60 draws.
    assert abs(df["mass"].mean() - navion.mass) < 4 * 0.05 * navion.mass / math.sqrt(60)
    assert df["Cm"].between(0.8, 1.2).all()
    # A CG further aft (negative cg_x) lowers the short-period frequency.
    r = np.corrcoef(df["cg_x"], df["short_period_frequency"])[0, 1]
    assert r > 0.5


def test_the_table_equals_the_programs_csv(df, program, tmp_path):
    out = tmp_path / "runs.csv"
    args = [program, "montecarlo", "--runs", "60", "--seed", "7", "--out", str(out)]
    for d in DISPERSE:
        args += ["--disperse", d]
    subprocess.run(args, check=True, capture_output=True)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0].keys()) == list(df.columns)
    for row, (_, ours) in zip(rows, df.iterrows(), strict=True):
        for name, text in row.items():
            if name in ("status", "reason"):
                assert ours[name] == text
            elif text == "":
                assert ours[name] is None or math.isnan(ours[name])
            else:
                assert float(text) == ours[name], name


def test_ranges_of_runs_are_the_runs_of_the_whole(navion, df):
    whole = sixdof._sixdof.montecarlo(navion, 60, 7, DISPERSE)
    part = sixdof._sixdof.montecarlo(navion, 60, 7, DISPERSE, range=(25, 40))
    assert list(part["run"]) == list(range(25, 40))
    np.testing.assert_array_equal(part["mass"], whole["mass"][25:40])
    np.testing.assert_array_equal(part["short_period_damping"], whole["short_period_damping"][25:40])


def test_a_simulated_study_in_turbulence(navion):
    df = sixdof.montecarlo(navion, 8, seed=3, disperse=["initial_q:normal:1deg/s"], altitude=1000.0,
                           duration=3.0, turbulence="moderate",
                           inputs=["elevator:doublet:2deg:1s:1s"])
    assert (df["status"] == "ok").all()
    assert df["turbulence_seed"].notna().all() and df["turbulence_seed"].nunique() == 8
    assert (df["flight_time"] == 3.0).all()
    assert (df["load_factor_max"] > 1.0).all() and (df["load_factor_min"] < 1.0).all()


def test_dask_runs_equal_the_single_call(navion, df):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        spread = sixdof.dask.montecarlo(client, navion, 60, chunk_size=13, seed=7, disperse=DISPERSE)
    assert list(spread.columns) == list(df.columns)
    for name in df.columns:
        if name in ("status", "reason", "turbulence_seed"):
            assert list(spread[name]) == list(df[name])
        else:
            np.testing.assert_array_equal(spread[name].to_numpy(), df[name].to_numpy())


@pytest.mark.parametrize("disperse, message", [
    (["mass:gauss:5%"], "mass:gauss:5%: 'gauss' is not normal or uniform"),
    (["span:normal:1"], "span:normal:1: no quantity 'span'"),
    (["mass:normal"], "a dispersion is QUANTITY:normal|uniform:SIZE"),
    (["cg_x:normal:5%"], "cg_x is dispersed about 0"),
    (["initial_q:normal:1deg/s"], "simulate the runs"),
])
def test_bad_studies_raise_the_programs_message(navion, disperse, message, program):
    with pytest.raises(sixdof.InputError, match=message.replace("|", r"\|")):
        sixdof.montecarlo(navion, 5, disperse=disperse)
    cli = subprocess.run([program, "montecarlo", "--runs", "5", "--disperse", disperse[0]],
                         capture_output=True, text=True)
    assert cli.returncode != 0 and message in cli.stderr


def test_other_bad_input(navion):
    with pytest.raises(sixdof.InputError, match="a study has 1 to"):
        sixdof.montecarlo(navion, 0)
    with pytest.raises(sixdof.InputError, match="give its duration"):
        sixdof.montecarlo(navion, 5, turbulence="light")
    with pytest.raises(sixdof.InputError, match="turbulence 'stormy'"):
        sixdof.montecarlo(navion, 5, duration=1.0, turbulence="stormy")
    with pytest.raises(sixdof.InputError, match="chunk_size"):
        sixdof.dask.montecarlo(None, navion, 5, chunk_size=0)
