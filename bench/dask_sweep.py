"""The Dask sweep's throughput on a two-worker LocalCluster beside the native parallel
sweep (``sixdof.sweep``: rayon over every core) on the same machine, in one run.
Run: ``python bench/dask_sweep.py [POINTS_PER_AXIS]`` (the package and
``dask[distributed]`` installed)."""

import os
import sys
import time

import sixdof


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 60
    ac = sixdof.Aircraft.builtin("navion")
    grid = dict(altitude=(0.0, 6000.0, n), speed=(35.0, 90.0, n), mass=(1000.0, 1400.0, 8))
    points = n * n * 8
    sixdof.sweep(ac, altitude=(0.0, 100.0, 2), speed=(50.0, 60.0, 2))
    start = time.perf_counter()
    native = sixdof.sweep(ac, **grid)
    t_native = time.perf_counter() - start

    from dask.distributed import Client, LocalCluster

    # One Rust thread per worker process: two workers fill the two cores as the native
    # sweep's two threads do.
    os.environ["RAYON_NUM_THREADS"] = "1"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        sixdof.dask.sweep(client, ac, altitude=(0.0, 100.0, 2), speed=(50.0, 60.0, 2))
        start = time.perf_counter()
        spread = sixdof.dask.sweep(client, ac, chunk_size=points // 16, **grid)
        t_dask = time.perf_counter() - start
    assert spread.equals(native)
    print(f"{points} points on {os.cpu_count()} cores: native {points / t_native:.0f} points/s "
          f"({t_native:.2f} s), Dask on 2 workers {points / t_dask:.0f} points/s "
          f"({t_dask:.2f} s): {100 * t_native / t_dask:.0f} % of native")


if __name__ == "__main__":
    import sixdof.dask  # noqa: F401

    main()
