#!/usr/bin/env python3
"""Side-by-side timing of JSBSim and sixdof, measured in the same run.

JSBSim (the `jsbsim` package from PyPI): its own trim (`FGFDMExec.do_trim`) and
linearization (`jsbsim.FGLinearization`) of its 737 (and, as an extra, of its B747).
sixdof: trim + linearization of its jet transport `b747`, timed inside one process
with `sixdof sweep` (1000 points near the reference condition, each a full trim and
linearization) and, for honesty, single `sixdof trim` / `sixdof linearize` calls
including process start-up.

Prints a table of per-call medians, the ratios JSBSim/sixdof and the machine
(nproc, CPU model, load average), everything measured in this one run.

Usage:  python3 bench/jsbsim_vs_sixdof.py [--trim-reps N] [--lin-reps N] ...
        (see --help; bench/README.md explains the method)

Only the standard library is needed to start it: if `import jsbsim` fails, the script
makes a venv (default ~/.cache/sixdof-bench/venv), runs `pip install jsbsim` there and
re-runs itself with that venv's python. If that fails it says so and still times
sixdof.
"""

import argparse
import contextlib
import datetime
import gc
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
FT = 0.3048

# sixdof's b747 reference condition: 12192 m (40 000 ft), 235.9 m/s (Mach 0.7995).
REF_ALT_FT = 40000.0
REF_MACH = 0.8
SWEEP_ALTITUDES = "12000m..12400m"  # brackets the reference 12192 m
SWEEP_SPEED = "235.9m/s"


# --------------------------------------------------------------------------- setup


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--trim-reps", type=int, default=100,
                   help="JSBSim trims to time, each from a fresh initial condition (100)")
    p.add_argument("--lin-reps", type=int, default=20,
                   help="JSBSim linearizations to time, each at a fresh trim (20)")
    p.add_argument("--points", type=int, default=1000,
                   help="sixdof sweep points (each a trim + linearization) (1000)")
    p.add_argument("--rounds", type=int, default=5,
                   help="rounds: each times a share of every measurement, JSBSim and "
                        "sixdof alternating, and one of each sixdof sweep (5)")
    p.add_argument("--cli-reps", type=int, default=20,
                   help="single sixdof trim / linearize process calls to time (20)")
    p.add_argument("--jsbsim-aircraft", default="737,B747",
                   help="JSBSim models to time, comma-separated; the first is the "
                        "headline (737,B747)")
    p.add_argument("--sixdof", type=Path, default=REPO / "target/release/sixdof",
                   help="the sixdof binary (built with cargo build --release -p "
                        "sixdof-cli if missing)")
    p.add_argument("--build", action="store_true",
                   help="run cargo build --release -p sixdof-cli first even if the "
                        "binary exists")
    p.add_argument("--venv", type=Path,
                   default=Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
                   / "sixdof-bench" / "venv",
                   help="venv to create for jsbsim when it is not importable")
    p.add_argument("--jsbsim-spec", default="jsbsim",
                   help="what to pip install (jsbsim; e.g. jsbsim==1.3.3 to pin)")
    p.add_argument("--no-install", action="store_true",
                   help="never create a venv or pip install; time sixdof alone if "
                        "jsbsim is not importable")
    p.add_argument("--json", type=Path, help="also write every figure to this JSON file")
    p.add_argument("--same-reps", type=int, default=20,
                   help="JSBSim trims and linearizations of each aircraft timed in the "
                        "same-aircraft comparison (20)")
    p.add_argument("--no-same", action="store_true",
                   help="skip the same-aircraft comparison (JSBSim's files in both tools)")
    return p.parse_args()


def ensure_jsbsim(args):
    """Return (jsbsim module or None, note). May re-exec under a venv's python."""
    try:
        import jsbsim  # noqa: F401
        return jsbsim, os.environ.get("SIXDOF_BENCH_NOTE", "")
    except ImportError as e:
        first_error = str(e)
    if os.environ.get("SIXDOF_BENCH_IN_VENV"):
        return None, os.environ.get("SIXDOF_BENCH_NOTE", "") or (
            f"jsbsim still not importable in the venv: {first_error}")
    if args.no_install:
        return None, "jsbsim is not importable and --no-install was given"
    venv = args.venv
    py = venv / "bin" / "python"
    note = ""
    if py.exists() and subprocess.run([str(py), "-c", "import jsbsim"],
                                      capture_output=True).returncode == 0:
        env = dict(os.environ, SIXDOF_BENCH_IN_VENV="1")
        os.execve(str(py), [str(py), str(Path(__file__).resolve())] + sys.argv[1:], env)
    try:
        if not py.exists():
            print(f"[setup] creating venv {venv}", file=sys.stderr)
            subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True,
                           capture_output=True, text=True)
        print(f"[setup] pip install {args.jsbsim_spec} into {venv}", file=sys.stderr)
        r = subprocess.run([str(py), "-m", "pip", "install", "--quiet",
                            "--disable-pip-version-check", args.jsbsim_spec],
                           capture_output=True, text=True)
        if r.returncode != 0:
            note = ("`pip install " + args.jsbsim_spec + "` failed: "
                    + (r.stderr.strip().splitlines() or ["(no message)"])[-1])
    except (subprocess.CalledProcessError, OSError) as e:
        msg = getattr(e, "stderr", "") or str(e)
        note = f"could not create the venv {venv}: {msg.strip().splitlines()[-1] if msg.strip() else e}"
    if note:
        return None, note
    env = dict(os.environ, SIXDOF_BENCH_IN_VENV="1")
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(str(py), [str(py), str(Path(__file__).resolve())] + sys.argv[1:], env)


@contextlib.contextmanager
def quiet_fds():
    """Silence C/C++ output (JSBSim's banner and trim messages) at the fd level."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in saved + [null]:
            os.close(fd)


# --------------------------------------------------------------------------- machine


def machine():
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = ""
    try:
        for line in open("/proc/meminfo"):
            if line.startswith("MemTotal"):
                mem = f"{int(line.split()[1]) / 1024 / 1024:.1f} GiB"
                break
    except OSError:
        pass
    try:
        nproc = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
    except OSError:
        nproc = str(os.cpu_count())
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "nproc": nproc,
        "cpu": cpu,
        "memory": mem,
        "kernel": platform.release(),
        "python": platform.python_version(),
    }


def loadavg():
    try:
        return " ".join(open("/proc/loadavg").read().split()[:3])
    except OSError:
        return "unknown"


def median_ms(samples_ns):
    return statistics.median(samples_ns) / 1e6


# --------------------------------------------------------------------------- JSBSim


def sanitized_aircraft_dir(root, names, tmp):
    """Copy the models into tmp/aircraft without their <input port=...> / socket
    <output> elements: the 737 opens a telnet and a UDP port (5137, 5139) otherwise,
    which a benchmark has no business doing (and they clash on every re-init)."""
    out = Path(tmp) / "aircraft"
    for name in names:
        src = Path(root) / "aircraft" / name
        dst = out / name
        shutil.copytree(src, dst)
        xml = dst / f"{name}.xml"
        text = xml.read_text()
        text = re.sub(r"<input\b[^>]*\bport\s*=[^>]*/>", "", text)
        text = re.sub(r"<input\b[^>]*\bport\s*=[^>]*>.*?</input>", "", text, flags=re.S)
        text = re.sub(r"<output\b[^>]*type\s*=\s*\"SOCKET\"[^>]*>.*?</output>", "",
                      text, flags=re.S)
        xml.write_text(text)
    return out


def cruise_condition(path):
    """Altitude (ft) and true airspeed (ft/s) of a JSBSim initialisation file."""
    import xml.etree.ElementTree as ET
    if not path.exists():
        return None
    try:
        r = ET.parse(path).getroot()
        alt, vt = r.find("altitude"), r.find("vt")
        to_ft = {"FT": 1.0, "M": 1 / FT}
        to_fps = {"FT/SEC": 1.0, "FT/S": 1.0, "M/SEC": 1 / FT, "M/S": 1 / FT,
                  "KTS": 1.6878098571}
        return {"alt_ft": float(alt.text) * to_ft[alt.get("unit", "FT").upper()],
                "vt_fps": float(vt.text) * to_fps[vt.get("unit", "FT/SEC").upper()]}
    except (ET.ParseError, AttributeError, KeyError, ValueError):
        return None


class JsbModel:
    """One JSBSim model, loaded once; its trim condition found once; then timed in
    rounds."""

    def __init__(self, jsbsim, name, aircraft_dir):
        self.jsbsim = jsbsim
        self.name = name
        self.trim_ns, self.lin_ns, self.failures, self.shapes = [], [], 0, None
        root = Path(jsbsim.get_default_root_dir())
        self.res = res = {"model": name, "xml": str(root / "aircraft" / name / f"{name}.xml")}
        if not (root / "aircraft" / name / f"{name}.xml").exists():
            res["error"] = f"the jsbsim package ships no aircraft/{name}/{name}.xml"
            return
        with quiet_fds():
            self.fdm = fdm = jsbsim.FGFDMExec(str(root))
            fdm.set_debug_level(0)
            ok = fdm.load_model_with_paths(name, str(aircraft_dir), str(root / "engine"),
                                           str(root / "systems"))
        if not ok:
            res["error"] = f"JSBSim could not load {name}"
            return
        self.n_engines = int(fdm.get_propulsion().get_num_engines())

        # The condition: sixdof's reference (40 000 ft, Mach 0.8) if the model trims
        # there, else the model's own cruise initialisation file.
        candidates = [{"alt_ft": REF_ALT_FT, "mach": REF_MACH,
                       "label": "40000 ft, Mach 0.80 (sixdof's b747 reference)"}]
        cruise = cruise_condition(root / "aircraft" / name / "cruise_init.xml")
        if cruise:
            cruise["label"] = (f"{name}'s own cruise_init.xml: {cruise['alt_ft']:.0f} ft, "
                               f"{cruise['vt_fps']:.0f} ft/s true")
            candidates.append(cruise)
        tried = []
        self.cond = None
        with quiet_fds():
            for cond in candidates:
                self.set_ic(cond)
                if self.trim():
                    self.cond = cond
                    break
                tried.append(cond["label"])
        res["not_trimmable"] = tried
        if self.cond is None:
            res["error"] = "JSBSim's trim failed at " + " and at ".join(tried)
            return
        res["condition"] = self.cond["label"]
        res["trimmed"] = {
            "altitude_ft": fdm["position/h-sl-ft"],
            "mach": fdm["velocities/mach"],
            "vtrue_fps": fdm["velocities/vt-fps"],
            "alpha_deg": fdm["aero/alpha-deg"],
            "elevator_deg": fdm["fcs/elevator-pos-deg"],
            "throttle": fdm["fcs/throttle-cmd-norm[0]"],
            "weight_lb": fdm["inertia/weight-lbs"],
            "udot_ftps2": fdm["accelerations/udot-ft_sec2"],
            "wdot_ftps2": fdm["accelerations/wdot-ft_sec2"],
            "qdot_radps2": fdm["accelerations/qdot-rad_sec2"],
        }

    @property
    def ok(self):
        return "error" not in self.res

    def set_ic(self, cond):
        # A fresh initial condition, wings level at zero flight-path angle; FGTrim
        # itself starts every control at the middle of its range, so each trim is a
        # cold start. (Properties, not load_ic: an IC file loaded after the Mach
        # number was set by property keeps a wrong airspeed in JSBSim 1.3.)
        fdm = self.fdm
        fdm["ic/h-sl-ft"] = cond["alt_ft"]
        if "mach" in cond:
            fdm["ic/mach"] = cond["mach"]
        else:
            fdm["ic/vt-fps"] = cond["vt_fps"]
        for p in ("ic/gamma-deg", "ic/beta-deg", "ic/phi-deg", "ic/psi-true-deg",
                  "ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec"):
            fdm[p] = 0.0
        for i in range(self.n_engines):
            fdm[f"fcs/throttle-cmd-norm[{i}]"] = 0.0
        for p in ("fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm",
                  "fcs/rudder-cmd-norm", "fcs/pitch-trim-cmd-norm"):
            fdm[p] = 0.0
        fdm.run_ic()
        fdm["propulsion/set-running"] = -1

    def trim(self):
        try:
            self.fdm.do_trim(1)  # tFull: longitudinal + lateral-directional axes
            return True
        except self.jsbsim.TrimFailureError:
            return False

    def time_trims(self, n):
        """n trims, a fresh IC each time (untimed), the trim itself timed."""
        gc.disable()
        with quiet_fds():
            for _ in range(n):
                self.set_ic(self.cond)
                t0 = time.perf_counter_ns()
                ok = self.trim()
                self.trim_ns.append(time.perf_counter_ns() - t0)
                self.failures += not ok
        gc.enable()

    def time_lins(self, n):
        """n linearizations, each at a fresh IC + trim (untimed); FGLinearization
        timed (its constructor computes the whole Jacobian) with reading A, B, C, D."""
        gc.disable()
        with quiet_fds():
            for _ in range(n):
                self.set_ic(self.cond)
                self.trim()
                t0 = time.perf_counter_ns()
                lin = self.jsbsim.FGLinearization(self.fdm)
                a, b = lin.system_matrix, lin.input_matrix
                c, d = lin.output_matrix, lin.feedforward_matrix
                self.lin_ns.append(time.perf_counter_ns() - t0)
                self.shapes = [list(m.shape) for m in (a, b, c, d)]
        gc.enable()

    def result(self):
        res = self.res
        if self.ok:
            res.update(trim_ms=median_ms(self.trim_ns), trim_ms_min=min(self.trim_ns) / 1e6,
                       trim_reps=len(self.trim_ns), trim_failures=self.failures,
                       lin_ms=median_ms(self.lin_ns), lin_ms_min=min(self.lin_ns) / 1e6,
                       lin_reps=len(self.lin_ns), lin_shapes=self.shapes)
        return res


# --------------------------------------------------------------------------- sixdof


def ensure_sixdof(args):
    exe = args.sixdof
    if args.build or not exe.exists():
        print("[setup] cargo build --release -p sixdof-cli", file=sys.stderr)
        r = subprocess.run(["cargo", "build", "--release", "-p", "sixdof-cli"], cwd=REPO)
        if r.returncode != 0 or not exe.exists():
            sys.exit(f"could not build {exe}")
    return exe


def run_timed(cmd, env=None):
    t0 = time.perf_counter_ns()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=env)
    dt = time.perf_counter_ns() - t0
    if r.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed:\n{r.stderr}")
    return dt, r.stdout


SWEEP_LINE = re.compile(r"over (\d+) points in ([0-9.]+) s")
TRIMMED = re.compile(r"^\s*trimmed\s+(\d+)", re.M)


class Sixdof:
    """The sixdof binary on its b747: single CLI calls and sweeps, timed in rounds."""

    def __init__(self, exe, points):
        self.exe, self.n = exe, points
        self.res = res = {"binary": str(exe)}
        res["version"] = subprocess.run([str(exe), "--version"], capture_output=True,
                                        text=True).stdout.strip()
        res["binary_built"] = datetime.datetime.fromtimestamp(
            exe.stat().st_mtime, datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        # The trimmed reference point, for the record.
        _, out = run_timed([exe, "trim", "--aircraft", "b747", "--json"])
        t = json.loads(out)
        deg = 57.29577951308232
        res["trimmed"] = {
            "altitude_m": t["condition"]["altitude"], "airspeed_mps": t["airspeed"],
            "mach": t["mach"], "alpha_deg": t["alpha"] * deg,
            "elevator_deg": t["controls"]["elevator"] * deg,
            "throttle": t["controls"]["throttle"], "residual": t["residual"],
        }
        self.cli = {"version_call_ms": [exe, "--version"],
                    "trim_call_ms": [exe, "trim", "--aircraft", "b747"],
                    "lin_call_ms": [exe, "linearize", "--aircraft", "b747"]}
        self.cli_ns = {k: [] for k in self.cli}
        for cmd in self.cli.values():
            run_timed(cmd)  # warm the page cache
        # Sweeps: n points near the reference, each a full trim + linearization.
        alt = f"{SWEEP_ALTITUDES}:{points}"
        one_speed = ["--speed", f"{SWEEP_SPEED}..{SWEEP_SPEED}:1"]
        base = [exe, "sweep", "--aircraft", "b747", "--altitude", alt]
        self.variants = {
            # A speed axis of one value makes every point its own line: a cold trim.
            "cold_1thread": (base + one_speed, "1"),
            "cold_all_threads": (base + one_speed, None),
            # One line along altitude: each point warm-started from its neighbour.
            "warm_line": (base + ["--speed", SWEEP_SPEED], None),
            # For scale: sixdof's table-driven model (Stevens & Lewis F-16 data), cold,
            # near its own reference (sea level, 153.0096 m/s = 502 ft/s).
            "f16_cold_1thread": ([exe, "sweep", "--aircraft", "f16", "--altitude",
                                  f"0m..400m:{points}", "--speed",
                                  "153.0096m/s..153.0096m/s:1"], "1"),
        }
        self.inner = {k: [] for k in self.variants}
        self.outer = {k: [] for k in self.variants}

    def time_cli(self, n):
        for key, cmd in self.cli.items():
            for _ in range(n):
                self.cli_ns[key].append(run_timed(cmd)[0])

    def time_sweeps(self):
        for key, (cmd, threads) in self.variants.items():
            env = dict(os.environ)
            env.pop("RAYON_NUM_THREADS", None)
            if threads:
                env["RAYON_NUM_THREADS"] = threads
            dt, out = run_timed(cmd, env)
            m, k = SWEEP_LINE.search(out), TRIMMED.search(out)
            if not m or int(m.group(1)) != self.n:
                sys.exit(f"unexpected sweep output:\n{out}")
            if not k or int(k.group(1)) != self.n:
                sys.exit(f"not every sweep point trimmed:\n{out}")
            self.inner[key].append(float(m.group(2)) * 1e9 / self.n)
            self.outer[key].append(dt / self.n)

    def result(self):
        res = self.res
        for key, samples in self.cli_ns.items():
            res[key] = median_ms(samples)
            res[key + "_min"] = min(samples) / 1e6
        res["cli_reps"] = len(self.cli_ns["trim_call_ms"])
        for key, (cmd, threads) in self.variants.items():
            res[key] = {"us_per_point": statistics.median(self.inner[key]) / 1e3,
                        "us_per_point_min": min(self.inner[key]) / 1e3,
                        "us_per_point_with_process": statistics.median(self.outer[key]) / 1e3,
                        "sweeps": len(self.inner[key]),
                        "threads": threads or "all",
                        "command": "sixdof " + " ".join(map(str, cmd[1:]))}
        return res


# --------------------------------------------------------------------------- report


def fmt_ms(ms):
    if ms >= 100:
        return f"{ms:.0f} ms"
    if ms >= 1:
        return f"{ms:.2f} ms"
    if ms >= 0.01:
        return f"{ms * 1000:.0f} us"
    return f"{ms * 1000:.2f} us"


def report(info, jsb, jsb_note, sd):
    w = print
    w("JSBSim vs sixdof: trim and linearization, measured in one run")
    w("=" * 64)
    w(f"date         {info['date']}")
    w(f"machine      {info['nproc']} cores (nproc), {info['cpu']}, {info['memory']}, "
      f"Linux {info['kernel']}")
    w(f"load average {info['load_start']} at start, {info['load_end']} at end (1/5/15 min)")
    w(f"python       {info['python']}; jsbsim {info.get('jsbsim_version', '-')}; "
      f"{sd['version']} (binary built {sd['binary_built']}"
      + (f", repo at {info['git']}" if info.get("git") else "") + ")")
    w("")
    if jsb_note:
        w(f"JSBSim: NOT TIMED. {jsb_note}")
        w("")
    for r in jsb:
        w(f"JSBSim {r['model']}: " + (r.get("condition") or "-"))
        if r.get("not_trimmable"):
            w(f"  does not trim at: {'; '.join(r['not_trimmable'])}")
        if r.get("error"):
            w(f"  NOT TIMED: {r['error']}")
            continue
        t = r["trimmed"]
        w(f"  trimmed at {t['altitude_ft']:.0f} ft, Mach {t['mach']:.3f}, "
          f"{t['weight_lb']:.0f} lb: alpha {t['alpha_deg']:.2f} deg, elevator "
          f"{t['elevator_deg']:.2f} deg, throttle {t['throttle']:.3f}; left udot "
          f"{t['udot_ftps2']:.1e} ft/s^2, wdot {t['wdot_ftps2']:.1e} ft/s^2, qdot "
          f"{t['qdot_radps2']:.1e} rad/s^2")
        w(f"  FGLinearization: A {r['lin_shapes'][0]}, B {r['lin_shapes'][1]}, "
          f"C {r['lin_shapes'][2]}, D {r['lin_shapes'][3]}")
        if r["trim_failures"]:
            w(f"  {r['trim_failures']} of {r['trim_reps']} timed trims FAILED")
    t = sd["trimmed"]
    w(f"sixdof b747: {t['altitude_m']:.0f} m, {t['airspeed_mps']:.1f} m/s (Mach "
      f"{t['mach']:.4f}): alpha {t['alpha_deg']:.3f} deg, elevator "
      f"{t['elevator_deg']:.3f} deg, throttle {t['throttle']:.4f}; largest acceleration "
      f"left {t['residual']:.1e} (SI)")
    w("")

    rows = []
    for r in jsb:
        if r.get("error"):
            continue
        rows.append((f"JSBSim {r['model']} trim (do_trim(1), in process)",
                     r["trim_ms"], r["trim_ms_min"], r["trim_reps"]))
        rows.append((f"JSBSim {r['model']} linearization (FGLinearization)",
                     r["lin_ms"], r["lin_ms_min"], r["lin_reps"]))
        rows.append((f"JSBSim {r['model']} trim + linearization (sum)",
                     r["trim_ms"] + r["lin_ms"], r["trim_ms_min"] + r["lin_ms_min"], None))
    c1 = sd["cold_1thread"]
    for key, label in (
            ("cold_1thread", "sixdof b747 trim + linearization, sweep point, cold, 1 thread"),
            ("cold_all_threads",
             f"sixdof b747 ditto, cold, all {info['nproc']} threads (wall / points)"),
            ("warm_line", "sixdof b747 ditto, warm-started line (continuation)"),
            ("f16_cold_1thread", "sixdof f16 (table-driven data) ditto, cold, 1 thread")):
        v = sd[key]
        rows.append((label, v["us_per_point"] / 1e3, v["us_per_point_min"] / 1e3,
                     f"{v['sweeps']} sweeps"))
    for key, label in (("version_call_ms", "sixdof process start (sixdof --version)"),
                       ("trim_call_ms", "sixdof trim --aircraft b747 (one process)"),
                       ("lin_call_ms", "sixdof linearize --aircraft b747 (one process)")):
        rows.append((label, sd[key], sd[key + "_min"], sd["cli_reps"]))
    width = max(len(r[0]) for r in rows)
    w(f"{'per call':<{width}}  {'median':>9}  {'min':>9}  of")
    for label, med, lo, n in rows:
        w(f"{label:<{width}}  {fmt_ms(med):>9}  {fmt_ms(lo):>9}  {n if n else ''}")
    w(f"  sixdof sweeps: {sd['points']} points, altitude {SWEEP_ALTITUDES} at "
      f"{SWEEP_SPEED} (f16: 0..400 m at 153.0096 m/s), each point a full trim and")
    w(f"  linearization, timed by the sweep's own clock (no process start; with it the "
      f"cold 1-thread point is {c1['us_per_point_with_process']:.0f} us)")
    w("")

    ok = [r for r in jsb if not r.get("error")]
    if ok:
        w("ratio JSBSim / sixdof, against the cold 1-thread sweep point (one trim + one "
          "linearization, one core)")
        w(f"  {'':<46}{'medians':>10}{'minima':>10}")
        point, point_lo = c1["us_per_point"] / 1e3, c1["us_per_point_min"] / 1e3
        procs = sd["trim_call_ms"] + sd["lin_call_ms"]
        procs_lo = sd["trim_call_ms_min"] + sd["lin_call_ms_min"]
        for r in ok:
            both, both_lo = r["trim_ms"] + r["lin_ms"], r["trim_ms_min"] + r["lin_ms_min"]
            for label, a, b in (
                    ("trim + linearization", both / point, both_lo / point_lo),
                    ("trim alone (1)", r["trim_ms"] / point, r["trim_ms_min"] / point_lo),
                    ("linearization alone (1)", r["lin_ms"] / point,
                     r["lin_ms_min"] / point_lo),
                    ("trim + lin vs two sixdof processes (2)", both / procs,
                     both_lo / procs_lo)):
                fa = f"{a:.0f}x" if a >= 100 else f"{a:.1f}x"
                fb = f"{b:.0f}x" if b >= 100 else f"{b:.1f}x"
                w(f"  {r['model'] + ' ' + label:<46}{fa:>10}{fb:>10}")
        w("  (1) against the same sixdof point, which still includes its linearization")
        w("  (2) one `sixdof trim` plus one `sixdof linearize` call, process start included")
    else:
        w("ratio: not available (JSBSim was not timed; see above)")


# --------------------------------------------------------------------------- same files

# The aircraft both tools read from JSBSim's files, with the condition of
# `verification/jsbsim/record_flight.py` (level flight): altitude ft, true airspeed ft/s.
# These must match AIRCRAFT in crates/sixdof/benches/jsbsim.rs.
SAME = [("737", 30000.0, 750.0), ("B747", 35000.0, 800.0), ("A320", 20000.0, 600.0)]
JSB_DT = 1.0 / 120.0
BENCHER = re.compile(r"^test (\S+) \.\.\. bench:\s+([\d,]+) ns/iter", re.M)


def jsbsim_same(jsbsim, aircraft_dir, reps):
    """JSBSim on each SAME aircraft: do_trim(1) from a fresh initial condition,
    FGLinearization at the trim, one step (fdm.run() at 1/120 s, the mean of 1200 from
    the trim) and a 60 s flight (7200 steps), each the median of `reps` (the flight:
    of 3)."""
    root = Path(jsbsim.get_default_root_dir())
    out = {}
    for name, alt, vt in SAME:
        res = out[name] = {"condition": f"{alt:.0f} ft, {vt:.2f} ft/s true, level"}
        with quiet_fds():
            fdm = jsbsim.FGFDMExec(str(root))
            fdm.set_debug_level(0)
            ok = fdm.load_model_with_paths(name, str(aircraft_dir), str(root / "engine"),
                                           str(root / "systems"))
        if not ok:
            res["error"] = f"JSBSim could not load {name}"
            continue
        fdm.set_dt(JSB_DT)

        def start():
            fdm["ic/h-sl-ft"], fdm["ic/vt-fps"] = alt, vt
            for p in ("ic/gamma-deg", "ic/beta-deg", "ic/phi-deg", "ic/psi-true-deg",
                      "ic/lat-geod-deg", "ic/long-gc-deg"):
                fdm[p] = 0.0
            fdm.run_ic()
            fdm["propulsion/set-running"] = -1
            fdm["propulsion/fuel_freeze"] = 1
            fdm.run()

        trim_ns, lin_ns, step_ns, flight_ns = [], [], [], []
        gc.disable()
        try:
            with quiet_fds():
                for _ in range(reps):
                    start()
                    t0 = time.perf_counter_ns()
                    fdm.do_trim(1)
                    trim_ns.append(time.perf_counter_ns() - t0)
                    t0 = time.perf_counter_ns()
                    jsbsim.FGLinearization(fdm)
                    lin_ns.append(time.perf_counter_ns() - t0)
                for _ in range(3):
                    start()
                    fdm.do_trim(1)
                    t0 = time.perf_counter_ns()
                    for _ in range(1200):
                        fdm.run()
                    step_ns.append((time.perf_counter_ns() - t0) / 1200)
                    start()
                    fdm.do_trim(1)
                    t0 = time.perf_counter_ns()
                    for _ in range(7200):
                        fdm.run()
                    flight_ns.append(time.perf_counter_ns() - t0)
        except jsbsim.TrimFailureError as e:
            res["error"] = f"JSBSim's trim failed: {e}"
            continue
        finally:
            gc.enable()
        res.update(trim_ns=statistics.median(trim_ns), lin_ns=statistics.median(lin_ns),
                   step_ns=statistics.median(step_ns),
                   flight_ns=statistics.median(flight_ns))
    return out


def sixdof_same(jsbsim_root):
    """sixdof's criterion benchmark `benches/jsbsim.rs` on the same files: its medians."""
    env = dict(os.environ, JSBSIM_ROOT=str(jsbsim_root))
    cmd = ["cargo", "bench", "-q", "-p", "sixdof", "--bench", "jsbsim", "--", "--noplot",
           "--warm-up-time", "1", "--measurement-time", "3", "--output-format", "bencher"]
    r = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        return {"error": f"`{' '.join(cmd)}` failed: "
                + (r.stderr.strip().splitlines() or ["(no message)"])[-1]}
    return {k: float(v.replace(",", "")) for k, v in BENCHER.findall(r.stdout)}


def report_same(jsb, sd):
    w = print
    w("")
    w("The same JSBSim aircraft files in both tools (JSBSim's own trim, linearization")
    w("and step; sixdof's benches/jsbsim.rs, criterion medians)")
    if "error" in sd:
        w(f"  sixdof: NOT TIMED. {sd['error']}")
        return
    rows = [("trim", "trim_ns", "jsbsim_trim", "do_trim(1)", "trim::trim"),
            ("linearization", "lin_ns", "jsbsim_jacobian", "FGLinearization",
             "full_model (exact)"),
            ("one step at 1/120 s", "step_ns", "jsbsim_rk4_step", "fdm.run()", "RK4 step"),
            ("60 s flight", "flight_ns", "jsbsim_simulate_60s", "7200 fdm.run()",
             "simulate, RK4")]
    w(f"  {'aircraft':<8} {'':<20} {'JSBSim':>10} {'sixdof':>10} {'ratio':>8}")
    for name, alt, vt in SAME:
        r = jsb.get(name, {})
        if "error" in r:
            w(f"  {name:<8} JSBSim NOT TIMED: {r['error']}")
            continue
        for label, jk, sk, _, _ in rows:
            s = sd.get(f"{sk}/{name}")
            if s is None or jk not in r:
                w(f"  {name:<8} {label:<20} {'-':>10} {'-':>10}")
                continue
            ratio = r[jk] / s
            shown = f"{ratio:.0f}x" if ratio >= 10 else f"{ratio:.2f}x"
            w(f"  {name:<8} {label:<20} {fmt_ms(r[jk] / 1e6):>10} {fmt_ms(s / 1e6):>10} "
              f"{shown:>8}")
    w("  one step: JSBSim's frame (one evaluation of the model, its integrators of")
    w("  Adams-Bashforth or Euler kind); sixdof's RK4 step (four evaluations)")


def split(total, rounds):
    """total spread over rounds as evenly as possible (at least one per round)."""
    total = max(total, rounds)
    return [total // rounds + (i < total % rounds) for i in range(rounds)]


def main():
    args = parse_args()
    jsbsim, jsb_note = ensure_jsbsim(args)
    info = machine()
    info["load_start"] = loadavg()
    try:
        info["git"] = subprocess.run(["git", "-C", str(REPO), "log", "-1",
                                      "--format=%h"], capture_output=True,
                                     text=True).stdout.strip()
    except OSError:
        pass
    exe = ensure_sixdof(args)

    models = []
    with tempfile.TemporaryDirectory() as tmp:
        if jsbsim is not None:
            info["jsbsim_version"] = jsbsim.__version__
            names = [n.strip() for n in args.jsbsim_aircraft.split(",") if n.strip()]
            root = jsbsim.get_default_root_dir()
            present = [n for n in names
                       if (Path(root) / "aircraft" / n / f"{n}.xml").exists()]
            aircraft_dir = sanitized_aircraft_dir(root, present, tmp)
            models = [JsbModel(jsbsim, n, aircraft_dir) for n in names]
        sd = Sixdof(exe, args.points)

        # Rounds: each does a share of every measurement, so that a change in the
        # machine's load during the run falls on JSBSim and sixdof alike.
        rounds = max(1, args.rounds)
        trims, lins = split(args.trim_reps, rounds), split(args.lin_reps, rounds)
        clis = split(args.cli_reps, rounds)
        for i in range(rounds):
            print(f"[run] round {i + 1}/{rounds}", file=sys.stderr)
            for m in models:
                if m.ok:
                    m.time_trims(trims[i])
                    m.time_lins(lins[i])
            sd.time_sweeps()
            sd.time_cli(clis[i])
        jsb = [m.result() for m in models]
        sdr = sd.result()
        same = None
        if jsbsim is not None and not args.no_same:
            print("[run] the same aircraft files in both tools", file=sys.stderr)
            root = jsbsim.get_default_root_dir()
            same_dir = sanitized_aircraft_dir(root, [n for n, _, _ in SAME],
                                              Path(tmp) / "same")
            same = {"jsbsim": jsbsim_same(jsbsim, same_dir, args.same_reps),
                    "sixdof": sixdof_same(root)}
    sdr["points"], sdr["rounds"] = args.points, rounds
    info["load_end"] = loadavg()

    report(info, jsb, jsb_note, sdr)
    if same is not None:
        report_same(same["jsbsim"], same["sixdof"])
    if args.json:
        args.json.write_text(json.dumps({"machine": info, "jsbsim": jsb,
                                         "jsbsim_note": jsb_note, "sixdof": sdr,
                                         "same_files": same},
                                        indent=2) + "\n")


if __name__ == "__main__":
    main()
