"""Aircraft and results pickle, so they travel to worker processes; an aircraft from a
file unpickles where the file is not."""

import pickle
import shutil

import numpy as np

import sixdof


def roundtrip(obj):
    return pickle.loads(pickle.dumps(obj))


def test_builtin_aircraft_and_its_results():
    ac = sixdof.Aircraft.builtin("f16", settings={"xcg": 0.3}, atmosphere="stevens-lewis")
    back = roundtrip(ac)
    tp = ac.trim(altitude=3000.0, speed=150.0)
    assert back.trim(altitude=3000.0, speed=150.0).state == tp.state
    tp2 = roundtrip(tp)
    assert tp2.state == tp.state and tp2.controls == tp.controls
    assert tp2.aircraft.name == "f16"
    lin = roundtrip(tp.linearize())
    np.testing.assert_array_equal(lin.models["full"].A, tp.linearize().models["full"].A)
    assert lin.derivatives == tp.linearize().derivatives
    assert roundtrip(tp.modes()) == tp.modes()
    h = roundtrip(tp.handling())
    assert h.criteria == tp.handling().criteria
    hist = ac.simulate(duration=1.0, trim=tp)
    np.testing.assert_array_equal(roundtrip(hist)["q"], hist["q"])
    assert roundtrip(tp.analyze()).handling.level == tp.analyze().handling.level


def test_a_daveml_file_travels_with_its_components(tmp_path, root):
    where = tmp_path / "f16-nesc"
    shutil.copytree(root / "aircraft/f16-nesc", where)
    ac = sixdof.Aircraft.load(str(where / "f16-nesc.toml"))
    data = pickle.dumps(ac)
    shutil.rmtree(where)
    back = pickle.loads(data)
    assert back.name == ac.name
    kw = dict(altitude=3000.0, speed=150.0)
    assert back.trim(**kw).state == ac.trim(**kw).state
    assert pickle.loads(pickle.dumps(back)).trim(**kw).state == ac.trim(**kw).state
