"""The analysis on NumPy arrays: the same numbers as gelnet run's and gelnet
analyze's files, bit for bit; array arguments checked; an image copied at
most once."""

import os
import tracemalloc

import numpy as np
import pytest

import gelnet
from conftest import cli


def _relaxed(c, r):
    net = gelnet.Network(lx=32, ly=24, seed=2002, vacancy_concentration=c, realization=r)
    u, summary = gelnet.relax(net, "lbfgs", threads=1)
    return net, u


def _csv(run, c, r, name):
    return gelnet.read_csv(os.path.join(run, f"c{c:.3f}", f"r{r:03d}", f"{name}.csv"))


def test_network_analysis_bit_for_bit_as_gelnet_run(cli_run):
    for c, r in [(0.0, 1), (0.3, 0)]:
        net, u = _relaxed(c, r)
        analysis = gelnet.analyze_network(net, u)
        surface = gelnet.surface(net, u)
        stored = _csv(cli_run, c, r, "surface")
        np.testing.assert_array_equal(surface.h, stored["h"])
        np.testing.assert_array_equal(surface.x, stored["x"])
        np.testing.assert_array_equal(analysis.surface.profile.h, surface.h)
        width = _csv(cli_run, c, r, "width")
        np.testing.assert_array_equal(analysis.surface.width.length, width["L"])
        np.testing.assert_array_equal(analysis.surface.width.width, width["w"])
        np.testing.assert_array_equal(analysis.surface.width.width_error, width["w_err"])
        correlation = _csv(cli_run, c, r, "correlation")
        hurst = _csv(cli_run, c, r, "hurst")
        for iq, q in enumerate(analysis.surface.correlations.q):
            name = f"{q:g}"
            np.testing.assert_array_equal(analysis.surface.correlations.value[iq],
                                          correlation["C_" + name])
            np.testing.assert_array_equal(analysis.surface.hurst.value[iq], hurst["H_" + name])
        # The functions one by one give the same numbers.
        np.testing.assert_array_equal(gelnet.width(surface).width, width["w"])
        np.testing.assert_array_equal(gelnet.correlations(surface).value,
                                      analysis.surface.correlations.value)
        np.testing.assert_array_equal(gelnet.hurst(surface).value, analysis.surface.hurst.value)
        np.testing.assert_array_equal(gelnet.hurst(gelnet.correlations(surface)).value,
                                      analysis.surface.hurst.value)
        np.testing.assert_array_equal(
            gelnet.saturation(analysis.surface.correlations, surface.period),
            analysis.surface.saturation)
        np.testing.assert_array_equal(gelnet.crossover(analysis.surface.hurst),
                                      analysis.surface.crossover)
        bulk = _csv(cli_run, c, r, "bulk")
        np.testing.assert_array_equal(analysis.bulk["box_size"], bulk["L"])
        np.testing.assert_array_equal(analysis.bulk["ratio"], bulk["R"])
        np.testing.assert_array_equal(gelnet.bulk(net, u)["ratio"], bulk["R"])
        profile = _csv(cli_run, c, r, "profile")
        layers = gelnet.layer_profile(net, u)
        np.testing.assert_array_equal(layers["y_mean"], profile["y_mean"])
        np.testing.assert_array_equal(analysis.layers["y_reference"], profile["y_reference"])


def test_ensemble_and_tables_bit_for_bit_as_gelnet_run(cli_run):
    run = gelnet.read_run(cli_run)
    for row, c in enumerate([0.0, 0.3]):
        analyses = [gelnet.analyze_network(*_relaxed(c, r)) for r in range(2)]
        e = gelnet.ensemble(analyses)
        assert e.realizations == 2
        hurst = run.ensemble(c, "hurst")
        for iq, q in enumerate(e.hurst.q):
            np.testing.assert_array_equal(e.hurst.value[iq], hurst[f"H_{q:g}"])
            np.testing.assert_array_equal(e.hurst.error[iq], hurst[f"err_H_{q:g}"])
            assert e.hurst.at(q) == run.hurst_table[f"H_{q:g}"][row]
            assert e.saturation[iq] == run.saturation[f"Csat_{q:g}"][row]
            assert e.saturation_error[iq] == run.saturation[f"err_Csat_{q:g}"][row]
            assert e.crossover[iq] == run.crossover[f"lx_{q:g}"][row]
            assert e.crossover_error[iq] == run.crossover[f"err_lx_{q:g}"][row]
        assert e.width_saturation == run.saturation["w_sat"][row]
        assert e.width_saturation_error == run.saturation["err_w_sat"][row]
        bulk = run.ensemble(c, "bulk")
        np.testing.assert_array_equal(e.bulk_ratio, bulk["R"])
        np.testing.assert_array_equal(e.bulk_ratio_error, bulk["R_err"])
        # Surfaces alone: the same surface statistics.
        surfaces = gelnet.ensemble([a.surface for a in analyses])
        np.testing.assert_array_equal(surfaces.hurst.value, e.hurst.value)
        np.testing.assert_array_equal(surfaces.saturation_error, e.saturation_error)
        assert len(surfaces.bulk_ratio) == 0


def test_image_analysis_bit_for_bit_as_gelnet_analyze(tmp_path):
    image = gelnet.fractional_brownian_surface(128, 32, 0.6, seed=3)
    z = image.z * 1e-9
    path = str(tmp_path / "scan.npy")
    np.save(path, z)
    out = str(tmp_path / "scan")
    cli("analyze", path, "--out", out, "--pixel-size", "2e-8", "--set",
        "analysis.image.row_level_order=2")
    analysis = gelnet.analyze_image(z, pixel_size=2e-8, image={"row_level_order": 2})
    hurst = gelnet.read_csv(os.path.join(out, "hurst.csv"))
    width = gelnet.read_csv(os.path.join(out, "width.csv"))
    table = gelnet.read_csv(os.path.join(out, "hurst_table.csv"))
    for iq, q in enumerate(analysis.hurst.q):
        np.testing.assert_array_equal(analysis.hurst.value[iq], hurst[f"H_{q:g}"])
        np.testing.assert_array_equal(analysis.hurst.error[iq], hurst[f"err_H_{q:g}"])
        # (NaN here: 2^-3.5 is no midpoint of these lengths, in either.)
        np.testing.assert_array_equal(analysis.hurst.at(q), table[f"H_{q:g}"][0])
    np.testing.assert_array_equal(analysis.width.width, width["w"])
    levelled = np.load(os.path.join(out, "levelled.npy"))
    np.testing.assert_array_equal(analysis.analysed.z, levelled)
    assert analysis.rows == 32
    # The same from the file, by the same reader.
    file_image = gelnet.read_image(path, pixel_size=2e-8)
    again = gelnet.analyze_image(file_image.image, image={"row_level_order": 2})
    np.testing.assert_array_equal(again.hurst.value, analysis.hurst.value)
    # And through gelnet.analyze_image_file, which writes what the CLI writes.
    out2 = str(tmp_path / "scan2")
    f, a = gelnet.analyze_image_file(path, out2, pixel_size=2e-8, image={"row_level_order": 2})
    assert f.format == "npy"
    for name in ("hurst.csv", "width.csv", "correlation.csv", "correlation_2d.csv"):
        with open(os.path.join(out, name)) as x, open(os.path.join(out2, name)) as y:
            assert x.read() == y.read(), name


def test_tips_on_profiles_and_images():
    profile = gelnet.self_affine_profile(6, 0.7, samples_per_unit=16, seed=2)
    assert isinstance(profile, gelnet.Profile) and len(profile) == 64 * 16
    dilated = gelnet.dilate(profile, "paraboloid", radius=2.0)
    assert (dilated.h >= profile.h).all()
    eroded = gelnet.erode(dilated, "paraboloid", radius=2.0)
    assert (eroded.h <= dilated.h + 1e-15).all() and (eroded.h >= profile.h - 1e-12).all()
    # As analyze_profile sees it through the same tip.
    a = gelnet.analyze_profile(profile, tip={"shape": "paraboloid", "radius": 2.0})
    assert a.tip_applied
    np.testing.assert_array_equal(a.profile.h, dilated.h)
    np.testing.assert_array_equal(a.raw_profile.h, profile.h)
    smooth = gelnet.running_average(profile, 0.5)
    assert np.std(np.diff(smooth.h)) < np.std(np.diff(profile.h))
    image = gelnet.fractional_brownian_surface(32, 16, 0.5, seed=4)
    d = gelnet.dilate(image, "cone", radius=1.0, half_angle=30)
    r = gelnet.erode(d, "cone", radius=1.0, half_angle=30)
    assert (d.z >= image.z).all() and (r.z <= d.z + 1e-15).all()
    certain = gelnet.certainty_map(d, r, "cone", radius=1.0, half_angle=30)
    assert certain.shape == (16, 32) and certain.dtype == np.uint8 and certain.any()
    cut, jumps = gelnet.remove_jumps(profile, 10.0)
    assert jumps == 0 and np.array_equal(cut.h, profile.h)


def test_profiles_from_arrays_and_their_errors():
    h = np.sin(np.arange(256) * 0.1)
    a = gelnet.analyze_profile(h, dx=0.125)
    p = gelnet.Profile(h, 0.125)
    np.testing.assert_array_equal(gelnet.analyze_profile(p).hurst.value, a.hurst.value)
    assert p.period == 32.0 and not p.h.flags.writeable
    np.testing.assert_array_equal(gelnet.analyze_profile(h.astype(np.float32), dx=0.125).profile.h,
                                  h.astype(np.float32).astype(np.float64))
    np.testing.assert_array_equal(gelnet.analyze_profile(list(h), dx=0.125).hurst.value,
                                  a.hurst.value)
    with pytest.raises(ValueError, match="needs its spacing: pass dx"):
        gelnet.analyze_profile(h)
    with pytest.raises(ValueError, match="dx must be a finite number > 0"):
        gelnet.analyze_profile(h, dx=-1.0)
    with pytest.raises(ValueError, match=r"profile: expected a 1-D array, got shape \(16, 16\)"):
        gelnet.analyze_profile(h.reshape(16, 16), dx=1.0)
    with pytest.raises(TypeError, match="expected an array of real numbers.*complex128"):
        gelnet.analyze_profile(h.astype(complex), dx=1.0)
    with pytest.raises(TypeError, match="dtype bool"):
        gelnet.width(h > 0, dx=1.0)
    with pytest.raises(TypeError, match="expected an array of numbers, got str"):
        gelnet.width("abc", dx=1.0)
    bad = h.copy()
    bad[17] = np.nan
    with pytest.raises(ValueError, match=r"profile: the value at \[17\] is not finite \(nan\)"):
        gelnet.analyze_profile(bad, dx=1.0)
    with pytest.raises(ValueError, match="dx: profile is a gelnet.Profile with its own dx"):
        gelnet.analyze_profile(p, dx=0.5)
    with pytest.raises(TypeError, match="element 1 is a str"):
        gelnet.ensemble([a, "x"])


def test_images_from_arrays_and_their_errors():
    z = gelnet.fractional_brownian_surface(64, 16, 0.5, seed=1).z
    with pytest.raises(ValueError, match="needs its pixel size"):
        gelnet.analyze_image(z)
    with pytest.raises(ValueError, match=r"image: expected a 2-D array, got shape \(1024,\)"):
        gelnet.analyze_image(z.ravel(), pixel_size=1.0)
    with pytest.raises(ValueError, match="at least 16 columns and 2 rows"):
        gelnet.analyze_image(z[:1], pixel_size=1.0)
    with pytest.raises(ValueError, match="pixel_size dy must be a finite number > 0"):
        gelnet.analyze_image(z, pixel_size=(1.0, 0.0))
    with pytest.raises(TypeError, match="pixel_size: expected a number or"):
        gelnet.analyze_image(z, pixel_size="1 nm")
    bad = z.copy()
    bad[3, 5] = -np.inf
    with pytest.raises(ValueError, match=r"image: the value at \[3, 5\] is not finite \(-inf\)"):
        gelnet.analyze_image(bad, pixel_size=1.0)
    with pytest.raises(TypeError, match="dtype <U1|dtype .U"):
        gelnet.analyze_image(np.full((16, 16), "a"), pixel_size=1.0)
    with pytest.raises(ValueError, match="remove_jumps_threshold: does not apply to images"):
        gelnet.analyze_image(z, pixel_size=1.0, remove_jumps_threshold=0.1)
    # Any real dtype and any strides, converted once: the same numbers as
    # float64 in C order.
    reference = gelnet.analyze_image(z, pixel_size=0.5)
    fortran = gelnet.analyze_image(np.asfortranarray(z), pixel_size=0.5)
    np.testing.assert_array_equal(fortran.hurst.value, reference.hurst.value)
    doubled = np.repeat(z, 2, axis=1)[:, ::2]
    np.testing.assert_array_equal(gelnet.analyze_image(doubled, pixel_size=0.5).hurst.value,
                                  reference.hurst.value)
    ints = np.round(z * 1000).astype(np.int16)
    np.testing.assert_array_equal(gelnet.analyze_image(ints, pixel_size=0.5).levelled.z,
                                  gelnet.level_image(ints.astype(float), pixel_size=0.5).z)


def test_a_large_image_is_copied_at_most_once():
    # 2048 x 2048 float32 in Fortran order: converting it needs a copy,
    # made straight into the C++ image. No NumPy temporary of the image's
    # size is allocated on the way (tracemalloc sees NumPy's allocations).
    z = np.asfortranarray(np.random.default_rng(0).standard_normal((2048, 2048), dtype=np.float32))
    for array in (z, np.ascontiguousarray(z, dtype=np.float64)):
        tracemalloc.start()
        try:
            levelled = gelnet.level_image(array, pixel_size=1.0, row_level_order=0)
            _, peak = tracemalloc.get_traced_memory()
        finally:
            tracemalloc.stop()
        assert peak < 0.05 * 2048 * 2048 * 8, peak
        assert levelled.z.shape == (2048, 2048)
    # The result is a view of the C++ image, no copy either.
    assert levelled.z.base is not None and not levelled.z.flags.writeable
