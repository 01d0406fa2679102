"""An exception of the sixdof hierarchy for each kind of bad input, with the
program's message."""

import math
import subprocess

import pytest

import sixdof


@pytest.fixture(scope="module")
def navion():
    return sixdof.Aircraft.builtin("navion")


def test_the_hierarchy():
    for e in (sixdof.FileError, sixdof.InputError, sixdof.TrimError, sixdof.ModesError,
              sixdof.SimulationError):
        assert issubclass(e, sixdof.SixdofError)
    assert issubclass(sixdof.SixdofError, Exception)


def program_error(program, *args):
    out = subprocess.run([program, *args], capture_output=True, text=True)
    assert out.returncode != 0
    return out.stderr.strip().removeprefix("error: ")


def test_unknown_aircraft_is_the_programs_message(program):
    with pytest.raises(sixdof.FileError) as e:
        sixdof.Aircraft.load("no-such-aircraft")
    assert str(e.value) == program_error(program, "trim", "--aircraft", "no-such-aircraft")
    with pytest.raises(sixdof.FileError, match="no built-in aircraft named 'nope'"):
        sixdof.Aircraft.builtin("nope")


def test_malformed_file_names_file_line_and_field(tmp_path, program, root):
    path = tmp_path / "bad.toml"
    text = (root / "aircraft/navion.toml").read_text()
    path.write_text(text.replace("ixz =", "ixz = \"heavy\" #", 1))
    with pytest.raises(sixdof.FileError) as e:
        sixdof.Aircraft.load(str(path))
    message = str(e.value)
    assert message.startswith(f"{path}:39: mass.ixz: ")
    assert message == program_error(program, "trim", "--aircraft", str(path))


def test_a_trim_beyond_a_limit(navion, program):
    with pytest.raises(sixdof.TrimError) as e:
        navion.trim(altitude=0.0, speed=15.0)
    assert str(e.value) == program_error(program, "trim", "--altitude", "0m", "--speed", "15m/s")


def test_bad_conditions(navion):
    with pytest.raises(sixdof.InputError, match="speed must not be negative"):
        navion.trim(speed=-1.0)
    with pytest.raises(sixdof.InputError, match="not both"):
        navion.trim(speed=50.0, mach=0.2)
    with pytest.raises(sixdof.InputError, match="one of bank, turn rate or load factor"):
        navion.trim(bank=0.3, turn_rate=0.1)
    with pytest.raises(sixdof.InputError, match="finite"):
        navion.trim(altitude=math.nan)
    with pytest.raises(sixdof.InputError, match="sideslip"):
        navion.trim(sideslip="sideways", bank=0.3)
    with pytest.raises(sixdof.InputError):
        navion.trim(sideslip=0.05)
    with pytest.raises(TypeError):
        navion.trim(bogus=1.0)


def test_bad_settings_and_options(navion):
    with pytest.raises(sixdof.InputError, match="no control or parameter 'wings'"):
        sixdof.Aircraft.builtin("navion", settings={"wings": 2.0})
    with pytest.raises(sixdof.InputError, match="atmosphere"):
        sixdof.Aircraft.builtin("navion", atmosphere="mars")
    tp = navion.trim(speed=55.0)
    with pytest.raises(sixdof.InputError, match="category"):
        tp.handling(category="Z")
    with pytest.raises(sixdof.InputError, match="class"):
        tp.handling(aircraft_class="VII")
    with pytest.raises(sixdof.InputError, match="the models are"):
        tp.modes("sideways")
    with pytest.raises(sixdof.InputError, match="axes"):
        tp.linearize("wind")


def test_bad_simulation(navion):
    tp = navion.trim(speed=55.0)
    with pytest.raises(sixdof.InputError, match="input 'elevator:wiggle"):
        navion.simulate(duration=1.0, trim=tp, inputs=["elevator:wiggle:2deg"])
    with pytest.raises(sixdof.SimulationError):
        navion.simulate(duration=1.0, dt=-0.01, trim=tp)
    with pytest.raises(sixdof.SimulationError, match="RK4"):
        navion.simulate(duration=1.0, dt=2.0, trim=tp)
    with pytest.raises(sixdof.InputError, match="method"):
        navion.simulate(duration=1.0, trim=tp, method="euler")


def test_bad_sweeps(navion):
    with pytest.raises(sixdof.InputError, match="one to three ranges"):
        sixdof.sweep(navion, altitude=1000.0)
    with pytest.raises(sixdof.InputError, match="not a sweep variable"):
        sixdof.sweep(navion, wind=(0.0, 1.0, 3))
    with pytest.raises(sixdof.InputError, match="count"):
        sixdof.sweep(navion, speed=(40.0, 80.0, 2.5))
    with pytest.raises(sixdof.InputError, match="too many"):
        sixdof.sweep(navion, speed=(40.0, 80.0, 1_000_000))
    with pytest.raises(sixdof.InputError, match="not both"):
        sixdof.sweep(navion, speed=(40.0, 80.0, 3), mach=0.2)
    with pytest.raises(sixdof.InputError, match="would hold about .* sweep fewer points"):
        sixdof.sweep(navion, altitude=(0.0, 1e4, 100_000), speed=(40.0, 80.0, 100_000))



def test_a_body_without_aerodynamics_has_no_sweep(root, program):
    sphere = str(root / "aircraft/examples/sphere.toml")
    with pytest.raises(sixdof.InputError) as e:
        sixdof.sweep(sixdof.Aircraft.load(sphere), speed=(40.0, 80.0, 3))
    assert str(e.value) == program_error(program, "sweep", "--aircraft", sphere,
                                         "--speed", "40..80:3")
