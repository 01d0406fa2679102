"""The exports of `sixdof linearize` in their real clients.

For each built-in aircraft and a derivatives file:

- `--format matlab`: the script runs in GNU Octave with its control package, every
  `sys_<model>` is an `ss` object whose A is the script's `A_<model>`, and the poles
  of each `ss` equal the eigenvalues `sixdof modes --json` reports;
- `--format csv`: every `<model>_A.csv` loads into numpy (states in the header and the
  first column), and `numpy.linalg.eig` of it gives the same eigenvalues.

Agreement is to 1e-9 of max(1, |lambda|) for every eigenvalue, matched one to one.
Usage: python check_exports.py SIXDOF_BINARY
"""

import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy

TOLERANCE = 1e-9
ROOT = Path(__file__).resolve().parent.parent
CASES = [
    ("navion", ["--aircraft", "navion"]),
    ("b747", ["--aircraft", "b747"]),
    ("aerosonde", ["--aircraft", "aerosonde"]),
    ("f16", ["--aircraft", "f16"]),
    ("b747-derivatives", ["--derivatives", str(ROOT / "docs" / "b747-derivatives.toml")]),
]


def run(command, **kwargs):
    result = subprocess.run(command, capture_output=True, text=True, timeout=600, **kwargs)
    if result.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode}:\n{result.stderr}")
    return result.stdout


def reported_eigenvalues(sixdof, source):
    """Every eigenvalue of every model, from `sixdof modes --json` (one mode per
    conjugate pair, im >= 0, so each pair is expanded)."""
    doc = json.loads(run([sixdof, "modes", "--json", *source]))
    values = {}
    for mode in doc["modes"]:
        re, im = mode["eigenvalue"]
        roots = [complex(re, im), complex(re, -im)] if im != 0 else [complex(re, 0)]
        values.setdefault(mode["model"], []).extend(roots)
    return values


def compare(case, client, model, got, want):
    """Matches each client eigenvalue to the nearest unmatched reported one; returns the
    largest scaled difference or exits with a message."""
    if len(got) != len(want):
        sys.exit(
            f"FAIL {case} {client} {model}: {len(got)} eigenvalues, sixdof reports {len(want)}"
        )
    left = list(want)
    worst = 0.0
    for z in sorted(got, key=lambda z: (z.real, z.imag)):
        k = min(range(len(left)), key=lambda i: abs(left[i] - z))
        error = abs(left[k] - z) / max(1.0, abs(z))
        if error > TOLERANCE:
            sys.exit(
                f"FAIL {case} {client} {model}: eigenvalue {z} against sixdof's nearest "
                f"{left[k]}: difference {error:.3e} of max(1, |lambda|) > {TOLERANCE}"
            )
        worst = max(worst, error)
        left.pop(k)
    return worst


OCTAVE_PROGRAM = r"""
pkg load control
run(script);
for k = 1:numel(models)
  name = models{k};
  sys = eval(['sys_' name]);
  A = eval(['A_' name]);
  if !isa(sys, 'ss')
    error('sys_%s is not an ss object', name);
  end
  if !isequal(sys.a, A)
    error('sys_%s.a is not A_%s', name, name);
  end
  if numel(sys.stname) != rows(A)
    error('sys_%s has %d state names for %d states', name, numel(sys.stname), rows(A));
  end
  p = pole(sys);
  for j = 1:numel(p)
    printf('%s %.17g %.17g\n', name, real(p(j)), imag(p(j)));
  end
end
"""


def octave_poles(script, models):
    cell = "{" + ", ".join(f"'{m}'" for m in models) + "}"
    program = f"script = '{script}'; models = {cell};\n" + OCTAVE_PROGRAM
    out = run(["octave", "--no-gui", "--norc", "--quiet", "--eval", program])
    poles = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0] in models:
            poles.setdefault(parts[0], []).append(complex(float(parts[1]), float(parts[2])))
    return poles


def numpy_eigenvalues(directory, model, states):
    path = directory / f"{model}_A.csv"
    with open(path) as f:
        header = f.readline().strip().split(",")
    if header != ["state", *states]:
        sys.exit(f"FAIL {path}: header {header}, expected the states {states}")
    names = numpy.loadtxt(path, delimiter=",", skiprows=1, usecols=0, dtype=str, ndmin=1)
    if list(names) != states:
        sys.exit(f"FAIL {path}: rows {list(names)}, expected the states {states}")
    a = numpy.loadtxt(path, delimiter=",", skiprows=1, usecols=range(1, len(states) + 1), ndmin=2)
    if a.shape != (len(states), len(states)):
        sys.exit(f"FAIL {path}: a {a.shape} matrix for {len(states)} states")
    return list(numpy.linalg.eig(a)[0])


def main():
    sixdof = sys.argv[1]
    checks = 0
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for case, source in CASES:
            want = reported_eigenvalues(sixdof, source)
            states = {
                name: model["states"]
                for name, model in json.loads(
                    run([sixdof, "linearize", "--json", *source])
                )["models"].items()
            }
            if set(states) != set(want):
                sys.exit(f"FAIL {case}: models {sorted(states)}, modes of {sorted(want)}")
            script = tmp / f"{case.replace('-', '_')}.m"
            run([sixdof, "linearize", "--format", "matlab", "--out", str(script), *source])
            poles = octave_poles(script, list(states))
            csv = tmp / case
            run([sixdof, "linearize", "--format", "csv", "--out", str(csv), *source])
            for model in states:
                if model not in poles:
                    sys.exit(f"FAIL {case} octave: no poles of sys_{model}")
                octave = compare(case, "octave", model, poles[model], want[model])
                eig = numpy_eigenvalues(csv, model, states[model])
                npy = compare(case, "numpy", model, eig, want[model])
                print(
                    f"ok {case:<17} {model:<19} {len(want[model]):>2} eigenvalues: "
                    f"octave {octave:.1e}, numpy {npy:.1e}"
                )
                checks += 2
    print(f"{checks} passed, 0 failed")


if __name__ == "__main__":
    main()
