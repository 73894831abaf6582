"""Keyword options are the YAML keys: the same names, defaults, bounds and
messages (the configuration layer parses them), a ValueError naming the key
and the allowed range for a bad value, a TypeError for an unknown keyword or
a wrong type."""

import numpy as np
import pytest

import gelnet


def test_defaults_are_the_yaml_defaults():
    table = {row["key"]: row for row in gelnet.options()}
    defaults = gelnet.config().as_dict()
    assert defaults["network"]["lx"] == 64 and table["network.lx"]["default"] == "64"
    assert defaults["relax"]["minimizer"] == "preconditioned_lbfgs"
    assert defaults["seed"] == 12345
    net = gelnet.Network()
    assert (net.lx, net.ly, net.gamma) == (64, 48, defaults["network"]["gamma"])
    # Every key of docs/options.md's table is in the table, with its kind.
    assert table["relax.lbfgs_rank"]["kind"] == "int"
    assert table["analysis.q"]["kind"] == "list"
    assert table["relax.line_search"]["spellings"] == ["wolfe", "armijo"]
    assert "analysis.tips" in table
    assert set(gelnet.minimizers()) == set(table["relax.minimizer"]["spellings"])
    assert gelnet._gelnet.options_markdown().startswith("| key | default |")


@pytest.mark.parametrize("call, key, text", [
    (lambda: gelnet.Network(lx=2), "network.lx", "lx: must be >= 3, got 2"),
    (lambda: gelnet.Network(ly=1), "network.ly", "ly: must be >= 2, got 1"),
    (lambda: gelnet.Network(gamma=0.0), "network.gamma", "gamma: must be > 0, got 0"),
    (lambda: gelnet.Network(gravity=-1.0), "network.gravity", "gravity: must be >= 0, got -1"),
    (lambda: gelnet.Network(vacancy_concentration=1.0), "network.vacancy_concentrations",
     "vacancy_concentration: must be in [0, 1), got 1"),
    (lambda: gelnet.Network(periodic_y=True, ly=5), "network.ly",
     "needs an even network.ly >= 4"),
    (lambda: gelnet.Network(seed=-1), "seed", "expected a non-negative integer"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), lbfgs_rank=0), "relax.lbfgs_rank",
     "lbfgs_rank: must be >= 1, got 0"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), force_tolerance=0.0), "relax.force_tolerance",
     "force_tolerance: must be > 0, got 0"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), fire_f_alpha=1.5), "relax.fire_f_alpha",
     "fire_f_alpha: must be in (0, 1], got 1.5"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), sufficient_decrease=0.95),
     "relax.sufficient_decrease", "must be < relax.sufficient_curvature_decrease (0.9), got 0.95"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), "bogus"), "relax.minimizer",
     "unknown value 'bogus'; allowed values: lbfgs, fused_lbfgs"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), line_search="strong"), "relax.line_search",
     "allowed values: wolfe, armijo"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), lbfgs_rank=10**9), "relax.lbfgs_rank",
     "history vectors"),
    (lambda: gelnet.analyze_profile(np.zeros(64), dx=1, samples_per_unit=10),
     "analysis.samples_per_unit", "must be a multiple of 16 and >= 16, got 10"),
    (lambda: gelnet.analyze_profile(np.zeros(64), dx=1, q=[1, 1]), "analysis.q",
     "duplicate value 1"),
    (lambda: gelnet.analyze_profile(np.zeros(64), dx=1, tip={"shape": "cone", "half_angle": 90}),
     "analysis.tip.half_angle", "must be in (0, 90), got 90"),
    (lambda: gelnet.analyze_profile(np.zeros(64), dx=1, crossover_hurst=float("nan")),
     "analysis.crossover_hurst", "must be a finite number"),
    (lambda: gelnet.dilate(np.zeros(64), "paraboloid", dx=1, radius=-2), "analysis.tip.radius",
     "radius: must be > 0, got -2"),
    (lambda: gelnet.dilate(np.zeros(64), "spike", dx=1), "analysis.tip.shape",
     "unknown value 'spike'"),
])
def test_bad_values_raise_option_error_naming_key_and_range(call, key, text):
    with pytest.raises(gelnet.OptionError) as info:
        call()
    assert isinstance(info.value, ValueError)
    assert info.value.key == key
    assert text in str(info.value), str(info.value)


def test_unknown_keywords_are_type_errors_with_a_suggestion():
    with pytest.raises(TypeError, match=r"Network\(\) got an unexpected keyword argument 'lxx'; "
                                        r"did you mean 'lx'\?"):
        gelnet.Network(lxx=4)
    net = gelnet.Network(lx=8, ly=6)
    with pytest.raises(TypeError, match="did you mean 'lbfgs_rank'"):
        gelnet.relax(net, lbfgs_rnk=4)
    with pytest.raises(TypeError, match="unexpected keyword argument 'frobnicate'"):
        gelnet.analyze_profile(np.zeros(64), dx=1, frobnicate=1)
    with pytest.raises(TypeError, match="vacancy_concentrations"):
        gelnet.Network(vacancy_concentrations=[0.1])


@pytest.mark.parametrize("call, text", [
    (lambda: gelnet.Network(lx="64"), "lx must be an integer, got str '64'"),
    (lambda: gelnet.Network(lx=64.0), "lx must be an integer, got float"),
    (lambda: gelnet.Network(periodic_y=1), "periodic_y must be a boolean"),
    (lambda: gelnet.Network(gamma="1"), "gamma must be a number"),
    (lambda: gelnet.Network(vacancy_concentration="0.3"), "vacancy_concentration must be a number"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), threads=True), "threads must be an integer"),
    (lambda: gelnet.relax(gelnet.Network(lx=8, ly=6), ["lbfgs", "fire"]), "minimizer must be"),
    (lambda: gelnet.analyze_profile(np.zeros(64), dx=1, q="2"), "q must be a number or a sequence"),
    (lambda: gelnet.analyze_profile(np.zeros(64), dx=1, tip="cone"), "tip is a group of options"),
])
def test_wrong_types_are_type_errors(call, text):
    with pytest.raises(TypeError) as info:
        call()
    assert text in str(info.value), str(info.value)


def test_numpy_scalars_are_accepted():
    net = gelnet.Network(lx=np.int64(8), ly=np.int32(6), vacancy_concentration=np.float64(0.1),
                         gamma=np.float32(0.5), periodic_y=np.bool_(False))
    assert (net.lx, net.ly, net.gamma) == (8, 6, float(np.float32(0.5)))
    a = gelnet.analyze_profile(np.sin(np.arange(256) / 9.0), dx=0.25, q=np.array([1.0, 2.0]))
    np.testing.assert_array_equal(a.correlations.q, [1.0, 2.0])


def test_config_from_a_file_text_dict_and_overrides(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("name: t\nnetwork:\n  lx: 12\n")
    for source in (str(path), path, "name: t\nnetwork:\n  lx: 12\n",
                   {"name": "t", "network": {"lx": 12}}):
        cfg = gelnet.config(source)
        assert cfg.name == "t" and cfg.as_dict()["network"]["lx"] == 12
    cfg = gelnet.config(str(path), ["relax.threads=1", "network.ly=4"])
    assert cfg.as_dict()["relax"]["threads"] == 1 and cfg.as_dict()["network"]["ly"] == 4
    cfg = gelnet.config(path, {"relax.threads": 1, "network.vacancy_concentrations": [0.1, 0.2]})
    assert cfg.vacancy_concentrations == [0.1, 0.2] and cfg.num_tasks == 2
    # The messages are the CLI's: file, line and key.
    path.write_text("name: t\nnetwork:\n  lx: 2\n")
    with pytest.raises(gelnet.OptionError, match=r"c.yaml:3: key 'network.lx': must be >= 3, got 2"):
        gelnet.config(str(path))
    with pytest.raises(gelnet.OptionError, match="--set: key 'relax.lbfgs_rank'"):
        gelnet.config(None, ["relax.lbfgs_rank=0"])
    with pytest.raises(FileNotFoundError) as info:
        gelnet.config(str(tmp_path / "missing.yaml"))
    assert info.value.filename.endswith("missing.yaml")
    # The resolved YAML reads back to the same configuration.
    assert gelnet.config(cfg.yaml()).yaml() == cfg.yaml()
