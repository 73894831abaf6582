"""Files through the io layer's readers and writers: a run directory, network.h5,
summary.yaml, the CSVs, images (.gwy, .npy, text); an unreadable or damaged
file is an OSError naming it."""

import os

import h5py
import numpy as np
import pytest

import gelnet
from conftest import REGRESSION, cli


def test_read_run_directory(cli_run):
    run = gelnet.read_run(cli_run)
    assert run.config.name == "regression" and run.config.num_tasks == 4
    assert [t.state for t in run.tasks] == ["done"] * 4
    assert run.runs.shape == (4,)
    assert list(run.runs["realization"]) == [0, 1, 0, 1]
    assert run.runs["minimizer"][0] == "lbfgs"
    assert run.hurst_table.shape == (2,) and "H_2" in run.hurst_table.dtype.names
    task = run.tasks[3]
    assert (task.vacancy_concentration, task.realization) == (0.3, 1)
    summary = task.summary
    assert isinstance(summary, gelnet.Summary)
    assert summary.seed == task.seed == run.runs["seed"][3]
    assert summary.energy == float(run.runs["energy"][3])
    net, u = task.network()
    assert net.seed == summary.seed and net.energy(u) == summary.energy
    analysis = task.analysis()
    np.testing.assert_array_equal(analysis.surface.width.width, task.table("width")["w"])
    # The ensemble of the stored analyses is the stored ensemble.
    e = gelnet.ensemble([t.analysis() for t in run.tasks[2:]])
    np.testing.assert_array_equal(e.hurst.value[3], run.ensemble(0.3, "hurst")["H_2"])
    assert len(run.summaries()) == 4
    assert run.config.as_dict()["relax"]["minimizer"] == "lbfgs"


def test_network_file_round_trip(tmp_path):
    net = gelnet.Network(lx=12, ly=8, vacancy_concentration=0.2, seed=4, gravity=0.001)
    u, summary = gelnet.relax(net, "fused_lbfgs", threads=1)
    path = tmp_path / "network.h5"
    gelnet.write_network(path, net, u)
    back, v = gelnet.read_network(path)
    np.testing.assert_array_equal(v, u)
    for name in ("node_site", "springs", "rest_length", "stiffness", "image_shift", "fixed"):
        np.testing.assert_array_equal(getattr(back, name), getattr(net, name))
    assert (back.seed, back.gravity, back.vacancies) == (net.seed, net.gravity, net.vacancies)
    assert back.energy(v) == summary.energy
    np.testing.assert_array_equal(back.vacancy_sites, net.vacancy_sites)


def test_summary_round_trip(tmp_path):
    net = gelnet.Network(lx=12, ly=8, seed=4)
    _, summary = gelnet.relax(net, "lbfgs", threads=1)
    path = tmp_path / "summary.yaml"
    summary.write(path)
    back = gelnet.read_summary(path)
    assert back.as_dict() == summary.as_dict()
    # A damaged file is refused: its checksum does not match.
    text = path.read_text().replace("lbfgs_rank: 20", "lbfgs_rank: 21")
    path.write_text(text)
    with pytest.raises(gelnet.InputFileError, match="checksum mismatch") as info:
        gelnet.read_summary(path)
    assert isinstance(info.value, OSError) and isinstance(info.value, ValueError)
    assert str(path) in str(info.value)


@pytest.mark.parametrize("extension", ["npy", "gwy", "txt"])
def test_images_round_trip_through_the_cli_formats(tmp_path, extension):
    image = gelnet.fractional_brownian_surface(32, 16, 0.7, seed=5)
    z = image.z * 1e-9
    path = tmp_path / f"scan.{extension}"
    gelnet.write_image(path, z, pixel_size=(2e-9, 3e-9), title="Topo")
    read = gelnet.read_image(path, pixel_size=2e-9 if extension == "npy" else None)
    assert read.format == {"npy": "npy", "gwy": "gwy", "txt": "text"}[extension]
    np.testing.assert_array_equal(read.image.z, z)
    assert read.image.shape == (16, 32)
    if extension != "npy":
        assert read.title == "Topo" and read.pixel_size_source == "file"
        assert read.image.dx == pytest.approx(2e-9, rel=1e-15)
        assert read.image.dy == pytest.approx(3e-9, rel=1e-15)
    # NumPy reads the .npy gelnet wrote, and gelnet NumPy's.
    if extension == "npy":
        np.testing.assert_array_equal(np.load(path), z)
        np.save(tmp_path / "numpy.npy", z.astype(np.float32))
        np.testing.assert_array_equal(
            gelnet.read_image(tmp_path / "numpy.npy", pixel_size=1.0).image.z,
            z.astype(np.float32).astype(np.float64))


def test_profile_files(tmp_path, cli_run):
    path = os.path.join(cli_run, "c0.300", "r001", "surface.csv")
    profile = gelnet.read_profile(path)
    np.testing.assert_array_equal(profile.h, gelnet.read_csv(path)["h"])
    out = tmp_path / "profile"
    a = gelnet.analyze_profile_file(path, out, q=[1, 2])
    np.testing.assert_array_equal(a.hurst.value, gelnet.analyze_profile(profile, q=[1, 2]).hurst.value)
    assert (out / "hurst_table.csv").exists()


def test_unreadable_files_are_os_errors_naming_the_file(tmp_path):
    missing = str(tmp_path / "missing")
    for call in (lambda: gelnet.read_network(missing + ".h5"),
                 lambda: gelnet.read_image(missing + ".gwy"),
                 lambda: gelnet.read_summary(missing + ".yaml"),
                 lambda: gelnet.read_csv(missing + ".csv"),
                 lambda: gelnet.read_profile(missing + ".csv"),
                 lambda: gelnet.run(missing + ".yaml", str(tmp_path / "out")),
                 lambda: gelnet.read_run(missing),
                 lambda: gelnet.analyze_image_file(missing + ".npy", str(tmp_path / "o"),
                                                   pixel_size=1.0)):
        with pytest.raises(FileNotFoundError) as info:
            call()
        assert missing in str(info.value.filename)
    with pytest.raises(IsADirectoryError):
        gelnet.read_image(str(tmp_path))
    os.mkdir(tmp_path / "empty")
    with pytest.raises(gelnet.InputFileError, match="not a gelnet run directory"):
        gelnet.read_run(tmp_path / "empty")


def test_malformed_files_are_input_file_errors_naming_the_file(tmp_path):
    bad_npy = tmp_path / "bad.npy"
    bad_npy.write_bytes(b"not a numpy file at all")
    bad_h5 = tmp_path / "bad.h5"
    bad_h5.write_bytes(b"not hdf5")
    bad_csv = tmp_path / "bad.csv"
    bad_csv.write_text("x,h\n0,1\n1,oops\n")
    ragged = tmp_path / "ragged.txt"
    ragged.write_text("1 2 3\n4 5\n")
    unknown = tmp_path / "scan.tiff"
    unknown.write_bytes(b"II*\x00")
    for path, call in ((bad_npy, lambda: gelnet.read_image(bad_npy, pixel_size=1.0)),
                       (bad_h5, lambda: gelnet.read_network(bad_h5)),
                       (bad_csv, lambda: gelnet.read_csv(bad_csv)),
                       (bad_csv, lambda: gelnet.read_profile(bad_csv)),
                       (ragged, lambda: gelnet.read_image(ragged, pixel_size=1.0)),
                       (unknown, lambda: gelnet.read_image(unknown))):
        with pytest.raises(gelnet.InputFileError) as info:
            call()
        assert isinstance(info.value, OSError) and isinstance(info.value, ValueError)
        assert str(path) in str(info.value), str(info.value)
    # An image file without a pixel size, as the CLI says.
    good = tmp_path / "good.npy"
    np.save(good, np.zeros((4, 16)))
    with pytest.raises(gelnet.InputFileError, match="pixel"):
        gelnet.read_image(good)
    with pytest.raises(ValueError, match="unknown image format"):
        gelnet.write_image(tmp_path / "x.png", np.zeros((4, 16)), pixel_size=1.0)


def test_every_yaml_of_a_run_loads_with_safe_load_numbers_as_numbers(cli_run):
    # docs/outputs.md: summary.yaml and config.yaml load with
    # yaml.safe_load(open(path)). PyYAML reads YAML 1.1, where "1e-06" is a
    # string; gelnet writes such values as "1.0e-06".
    import yaml

    paths = [os.path.join(d, f) for d, _, files in os.walk(cli_run)
             for f in files if f.endswith(".yaml")]
    assert any(p.endswith("summary.yaml") for p in paths)
    assert any(p.endswith("config.yaml") for p in paths)

    def strings(node, key=""):
        if isinstance(node, dict):
            for k, v in node.items():
                yield from strings(v, f"{key}.{k}" if key else str(k))
        elif isinstance(node, list):
            for v in node:
                yield from strings(v, key)
        elif isinstance(node, str):
            yield key, node

    for path in paths:
        with open(path) as f:
            data = yaml.safe_load(f)
        for key, text in strings(data):
            try:
                float(text)
            except ValueError:
                continue
            if key in ("gelnet_commit",):
                continue
            raise AssertionError(f"{path}: {key} = {text!r} loads as a string")
    summary = yaml.safe_load(open(paths[[p.endswith("summary.yaml") for p in paths].index(True)]))
    assert isinstance(summary["force_tolerance"], float)


def test_a_3d_network_is_refused_with_what_to_use_instead(tmp_path):
    # The package's networks are 2D (positions N x 2): a 3D network.h5 must
    # not be read as one, nor a 3D network built.
    out = str(tmp_path / "three_d")
    source = os.path.join(os.path.dirname(REGRESSION), "three_d.yaml")
    cli("run", source, "--out", out, "-q", "--set", "network.vacancy_concentrations=[0.0]",
        "--set", "network.realizations=1", "--set", "network.lx=8", "--set", "network.ly=8",
        "--set", "network.lz=4")
    path = os.path.join(out, "c0.000", "r000", "network.h5")
    with h5py.File(path, "r") as f:
        assert f["/nodes/position"].shape[1] == 3
    with pytest.raises(ValueError, match="3D network .* h5py"):
        gelnet.read_network(path)
    with pytest.raises(ValueError, match="3D network"):
        gelnet.Network(dimension=3, lx=8, ly=8, lz=4)
    assert np.load(os.path.join(out, "c0.000", "r000", "surface.npy")).ndim == 2
