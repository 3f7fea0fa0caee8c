"""The derivation store: keyed on each model's own inputs, loadable without re-deriving."""

from __future__ import annotations

import pickle

import sympy as sp

from derive import derivation
from derive.derivation import derivation_hash, model_sources, stored
from derive.emit.render import inputs_hash


def test_a_model_hash_covers_its_file_and_parts_only(tmp_path):
    names = {p.name for p in model_sources("ddmm")}
    assert names == {"ddmm.py", "differential_drive.py", "planar_arm.py"}
    assert {p.name for p in model_sources("tractor_trailer")} == {"tractor_trailer.py"}
    # another model file in the folder does not enter the hash (adding a model derives it only)
    folder = tmp_path / "models"
    folder.mkdir()
    src = (derivation.ROOT / "derive" / "models" / "tractor_trailer.py").read_text()
    (folder / "tractor_trailer.py").write_text(src)
    before = derivation_hash("tractor_trailer", folder)
    (folder / "other.py").write_text(src.replace('"tractor_trailer"', '"other"'))
    assert derivation_hash("tractor_trailer", folder) == before
    (folder / "tractor_trailer.py").write_text(src + "\n# edited\n")
    assert derivation_hash("tractor_trailer", folder) != before


def test_emission_inputs_extend_the_derivation_hash():
    """A template or printer change alters inputs_hash (re-emit) but not derivation_hash
    (the stored derivation is reused)."""
    assert inputs_hash("wmr") != derivation_hash("wmr")
    engine = {p.relative_to(derivation.ROOT).as_posix() for p in model_sources("wmr")}
    assert not any(p.startswith("derive/emit") for p in engine)


def test_stored_derivation_round_trips(tmp_path):
    dv = stored("tractor_trailer", cache=tmp_path)
    files = list(tmp_path.glob("tractor_trailer-*.pickle"))
    assert len(files) == 1 and derivation_hash("tractor_trailer") in files[0].name
    entry = pickle.loads(files[0].read_bytes())  # what it is for, checked on load (issue 22)
    assert entry["model"] == "tractor_trailer"
    assert entry["derivation_hash"] == derivation_hash("tractor_trailer")
    again = entry["derivation"]
    assert again.M_red == dv.M_red and again.families[1].det == dv.families[1].det
    assert stored("tractor_trailer", cache=tmp_path).V_red == dv.V_red  # loaded, same
    d1, th0, th1 = sp.symbols("d1 theta0 theta1", real=True)
    assert dv.families[1].det == sp.sin(th0 - th1) / d1


def test_a_stored_derivation_loads_as_it_was_stored_without_evaluating(tmp_path,
                                                                       monkeypatch):
    """Plain pickle rebuilds every sum and product through Add(*args) / Mul(*args), which
    sort and collect again (25 s for TIAGo); the store rebuilds them from their arguments as
    they are: the same tree (srepr), and SymPy's flattening never runs while loading."""
    dv = stored("spatial_mm", cache=tmp_path)
    entry = next(tmp_path.glob("spatial_mm-*.pickle")).read_bytes()
    calls = []
    for cls in (sp.Add, sp.Mul):
        real = cls.flatten.__func__

        def counting(c, seq, real=real):
            calls.append(c.__name__)
            return real(c, seq)

        monkeypatch.setattr(cls, "flatten", classmethod(counting))
    loaded = pickle.loads(entry)["derivation"]
    monkeypatch.undo()
    assert calls == []
    for name in ("M", "V", "S", "M_red", "V_red", "G_red", "kinetic_energy"):
        assert sp.srepr(getattr(loaded, name)) == sp.srepr(getattr(dv, name)), name
    assert sp.srepr(loaded.families[0].det) == sp.srepr(dv.families[0].det)
    # the loaded tree is a valid expression: evaluating it again changes nothing
    assert sp.expand(loaded.M_red - dv.M_red) == sp.zeros(*dv.M_red.shape)
