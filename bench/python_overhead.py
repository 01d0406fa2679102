"""The Python call's overhead for one trim: the median time of ``Aircraft.trim`` from
Python less the median time of the same trim called in Rust (inside the extension, no
Python in between). Run: ``python bench/python_overhead.py`` (the package installed)."""

import statistics
import time

import sixdof

REPEAT = 2000


def python_seconds(ac, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        ac.trim(altitude=1000.0, speed=55.0)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    ac = sixdof.Aircraft.builtin("navion")
    ac.trim(altitude=1000.0, speed=55.0)
    # Interleaved rounds, so that both see the same machine load.
    rust, python = [], []
    for _ in range(5):
        rust.append(sixdof._sixdof.rust_trim_seconds(ac, 1000.0, 55.0, REPEAT))
        python.append(python_seconds(ac, REPEAT))
    r, p = statistics.median(rust), statistics.median(python)
    print(f"one navion trim: Rust {r * 1e6:.1f} us, from Python {p * 1e6:.1f} us, "
          f"overhead {(p - r) * 1e6:.1f} us")


if __name__ == "__main__":
    main()
