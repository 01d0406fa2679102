"""A 1 000 000-point envelope sweep of the Navion on a Dask cluster: altitude x speed
x mass, 100 values each, every point trimmed and analysed.

    python examples/dask_sweep.py                       # a LocalCluster on this machine
    python examples/dask_sweep.py tcp://scheduler:8786  # any cluster, by its address

The workers need the sixdof package installed (pip install ./python), nothing else.
"""

import sys
import time

from dask.distributed import Client, LocalCluster

import sixdof
import sixdof.dask


def main():
    ac = sixdof.Aircraft.builtin("navion")
    grid = dict(altitude=(0.0, 6000.0, 100), speed=(35.0, 90.0, 100), mass=(1000.0, 1400.0, 100))
    if len(sys.argv) > 1:
        client = Client(sys.argv[1])
    else:
        client = Client(LocalCluster(processes=True, dashboard_address=None))
    with client:
        start = time.perf_counter()
        df = sixdof.dask.sweep(client, ac, chunk_size=20_000, **grid)
        elapsed = time.perf_counter() - start
        workers = len(client.scheduler_info()["workers"])
    print(f"swept {len(df)} points on {workers} workers in {elapsed:.1f} s "
          f"({elapsed * 1e6 / len(df):.1f} us a point)")
    print(df["status"].value_counts().to_string())


if __name__ == "__main__":
    main()
