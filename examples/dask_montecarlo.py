"""A 10 000-run Monte Carlo study of the Navion on a Dask cluster: mass, pitch inertia,
CG and the pitching-moment coefficient dispersed, every run trimmed and analysed, and
the short period's spread printed.

    python examples/dask_montecarlo.py                       # a LocalCluster on this machine
    python examples/dask_montecarlo.py tcp://scheduler:8786  # any cluster, by its address

Run i draws from stream i of the study's seed, so the table is the same however the runs
are split among the workers. The workers need the sixdof package installed
(pip install ./python), nothing else.
"""

import sys
import time

from dask.distributed import Client, LocalCluster

import sixdof
import sixdof.dask

DISPERSE = ["mass:normal:5%", "iyy:normal:5%", "cg_x:uniform:0.1m", "Cm:normal:10%"]


def main():
    ac = sixdof.Aircraft.builtin("navion")
    if len(sys.argv) > 1:
        client = Client(sys.argv[1])
    else:
        client = Client(LocalCluster(processes=True, dashboard_address=None))
    with client:
        start = time.perf_counter()
        df = sixdof.dask.montecarlo(client, ac, 10_000, chunk_size=1000, seed=1, disperse=DISPERSE)
        elapsed = time.perf_counter() - start
        workers = len(client.scheduler_info()["workers"])
    print(f"ran {len(df)} runs on {workers} workers in {elapsed:.1f} s "
          f"({elapsed * 1e6 / len(df):.1f} us a run)")
    print(df["status"].value_counts().to_string())
    sp = df["short_period_frequency"]
    print(f"short-period frequency: mean {sp.mean():.4f} rad/s, 5 % {sp.quantile(0.05):.4f}, "
          f"95 % {sp.quantile(0.95):.4f}")


if __name__ == "__main__":
    main()
