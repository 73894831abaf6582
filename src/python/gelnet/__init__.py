"""gelnet from Python: the frustrated spring-network model of Buendia,
Mitchell and Rikvold, Phys. Rev. E 66, 046119 (2002), over the same C++
libraries as the command line (docs/python.md).

    import gelnet
    net = gelnet.Network(lx=64, ly=48, vacancy_concentration=0.3, seed=1)
    u, summary = gelnet.relax(net, minimizer="lbfgs", progress=print)
    profile = gelnet.surface(net, u)
    result = gelnet.analyze_profile(profile)        # w(L), C_q(L), H_q(L), ...
    image = gelnet.analyze_image(z, pixel_size=1e-9)  # an AFM scan as an array

Keyword options are the YAML keys of docs/options.md (Network: the network:
table and seed; relax: the relax: table; the analysis functions: the
analysis: table), with the same defaults, bounds and messages: a bad value
raises gelnet.OptionError (a ValueError), an unknown keyword a TypeError.
"""

from . import _gelnet
from ._gelnet import (Config, CorrelationEnsemble, Correlations, EnsembleAnalysis,
                      HeightCorrelation2D, Hurst, Image, ImageAnalysis, ImageFile,
                      InputFileError, Network, NetworkAnalysis, OptionError, Profile,
                      ProfileAnalysis, RelaxProgress, RunSetupError, Width)
from . import _options
from ._results import RelaxResult, Run, RunReport, Summary, Task, read_run
from ._run import analyze_image_file, analyze_profile_file, analyze_run, collect, compare, run

# The extension's classes are gelnet's.
for _name in ("Config", "CorrelationEnsemble", "Correlations", "EnsembleAnalysis",
              "HeightCorrelation2D", "Hurst", "Image", "ImageAnalysis", "ImageFile",
              "InputFileError", "Network", "NetworkAnalysis", "OptionError", "Profile",
              "ProfileAnalysis", "RelaxProgress", "RunSetupError", "Width"):
    getattr(_gelnet, _name).__module__ = "gelnet"
del _name

__version__ = _gelnet.__version__
#: The git commit the extension was built from (summary.yaml's gelnet_commit).
commit = _gelnet.commit

#: Table I's length L = 2^-3.5, the midpoint of the doubling 1/16 -> 1/8.
TABLE_LENGTH = 2.0 ** -3.5

__all__ = [
    "Config", "CorrelationEnsemble", "Correlations", "EnsembleAnalysis", "HeightCorrelation2D",
    "Hurst", "Image", "ImageAnalysis", "ImageFile", "InputFileError", "Network",
    "NetworkAnalysis", "OptionError", "Profile", "ProfileAnalysis", "RelaxProgress",
    "RelaxResult", "Run", "RunReport", "RunSetupError", "Summary", "Task", "Width",
    "TABLE_LENGTH", "analyze_image", "analyze_image_file", "analyze_network",
    "analyze_profile", "analyze_profile_file", "analyze_run", "bulk", "bulk_points",
    "certainty_map", "collect", "compare", "config", "correlations", "crossover",
    "dilate", "ensemble", "erode", "fractional_brownian_surface", "height_correlations_2d",
    "hurst", "layer_profile", "level_image", "minimizers", "options", "read_csv",
    "read_image", "read_network", "read_profile", "read_run", "read_summary", "relax",
    "remove_jumps", "run", "running_average", "saturation", "self_affine_profile",
    "surface", "terminations", "width", "write_image", "write_network",
]


# -- configuration -------------------------------------------------------------

def config(source=None, overrides=()):
    """A validated gelnet.Config: `source` a YAML file, YAML text, a dict
    (nested like the YAML) or None (the defaults), with `overrides` as
    gelnet run's --set (["relax.threads=1", ...] or {"relax.threads": 1}).
    Raises OptionError (a ValueError) naming the key."""
    return _options.experiment_config("config", source, overrides)


def options():
    """Every configuration key: a list of dicts with key, kind, default,
    allowed and meaning (the table of docs/options.md)."""
    return [dict(key=r[0], kind=r[1], default=r[2], allowed=r[3], meaning=r[4],
                 spellings=list(r[5])) for r in _gelnet.option_table()]


def minimizers():
    """The minimisers' names (relax.minimizer; docs/minimizers.md)."""
    return list(_gelnet.minimizers())


def terminations():
    """Every termination a summary may report ('interrupted' on Ctrl-C)."""
    return list(_gelnet.terminations())


# -- relaxation ----------------------------------------------------------------

def relax(network, minimizer=None, *, displacement=None, progress=None, log=None,
          progress_interval=0.1, **options):
    """Relaxes `network` to a local energy minimum, as gelnet run does.

    minimizer: one of gelnet.minimizers() (default relax.minimizer's,
    preconditioned_lbfgs); options: the keys of the relax: table
    (force_tolerance=1e-8, threads=1, lbfgs_rank=5, ...).
    displacement: the (N, 2) start (default the reference configuration).
    progress: called with a gelnet.RelaxProgress at most every
    progress_interval seconds and once at the end (final=True), with the
    GIL held; returning True stops the relaxation (as Ctrl-C).
    log: called with the CLI's progress lines (every
    progress_interval_seconds of the relax table), e.g. log=print.

    Releases the GIL while it works. Ctrl-C (KeyboardInterrupt, also one
    raised by `progress`) stops it cleanly at the next iteration: the
    result holds the state so far and summary.termination is 'interrupted'.
    Another exception raised by `progress` or `log` stops it and is raised.

    Returns a RelaxResult: (displacement (N, 2), summary), the summary with
    the fields of summary.yaml.
    """
    if not isinstance(network, Network):
        raise TypeError(f"relax: network must be a gelnet.Network, got {type(network).__name__}")
    if progress is not None and not callable(progress):
        raise TypeError("relax: progress must be callable")
    if log is not None and not callable(log):
        raise TypeError("relax: log must be callable (e.g. print)")
    cfg = _options.relax_config(network, minimizer, options)
    u, summary = _gelnet.relax(network, cfg, displacement, progress, log,
                               float(progress_interval))
    return RelaxResult(u, summary)


# -- analysis ------------------------------------------------------------------

def _config(caller, options):
    return _options.analysis_config(caller, options)


def surface(network, displacement=None, **options):
    """The free surface h(x_m) of the network with `displacement` (default
    the reference configuration) as a gelnet.Profile (docs/model.md,
    "Surface"; option samples_per_unit)."""
    return _gelnet.surface(network, displacement, _config("surface", options))


def width(profile, dx=None, **options):
    """w_L against L of a profile (a Profile, or heights with dx): a
    gelnet.Width (options: widths_per_octave)."""
    return _gelnet.width(profile, dx, _config("width", options))


def correlations(profile, dx=None, periodic=True, **options):
    """C_q(L) of a profile: a gelnet.Correlations (options: q,
    lags_per_octave). periodic=False uses only the pairs inside the profile
    (a line scan that does not wrap around, as the image analysis does)."""
    return _gelnet.correlations(profile, dx, _config("correlations", options), bool(periodic))


def hurst(profile_or_correlations, dx=None, periodic=True, **options):
    """The effective exponents H_q(L) of a profile or of its Correlations: a
    gelnet.Hurst."""
    c = profile_or_correlations
    if not isinstance(c, Correlations):
        c = correlations(c, dx, periodic, **options)
    elif options:
        raise TypeError("hurst: options apply to a profile, not to Correlations")
    return _gelnet.effective_hurst(c)


def saturation(correlations, period, **options):
    """C_sat^(1/q) per q of the Correlations of a profile of this period
    (option saturation_fraction)."""
    import numpy as np
    return np.asarray(_gelnet.saturation(correlations, period, _config("saturation", options)))


def crossover(hurst, **options):
    """The crossover lengths l_x per q of a Hurst curve (option
    crossover_hurst)."""
    import numpy as np
    return np.asarray(_gelnet.crossover(hurst, _config("crossover", options)))


def analyze_profile(profile, dx=None, **options):
    """The whole scaling analysis of one profile, as gelnet run analyses a
    surface (the tip, jump removal, w_L, C_q, H_q, saturation, crossover): a
    gelnet.ProfileAnalysis. options: the analysis: keys (q, tip={...},
    remove_jumps_threshold, ...)."""
    return _gelnet.analyze_profile(profile, dx, _config("analyze_profile", options))


def analyze_network(network, displacement=None, **options):
    """Everything gelnet run measures on one relaxed network (surface, its
    scaling, the bulk R(L), the layer profile): a gelnet.NetworkAnalysis."""
    return _gelnet.analyze_network(network, displacement, _config("analyze_network", options))


def bulk(network, displacement=None, **options):
    """R(L) of the bulk band (docs/model.md, "Bulk density fluctuations"): a
    structured array (box_size, boxes, mean_count, variance, ratio).
    options: bulk_band_bottom, bulk_band_top, bulk_min_box, bulk_max_box,
    bulk_boxes_per_octave."""
    return _gelnet.bulk(network, displacement, _config("bulk", options))


def bulk_points(x, y, width, y_bottom, y_top, **options):
    """R(L) of a plain point set (x periodic with period `width`, y in
    [y_bottom, y_top))."""
    return _gelnet.bulk_points(x, y, width, y_bottom, y_top, _config("bulk_points", options))


def layer_profile(network, displacement=None):
    """The mean relaxed y of every row: a structured array (row, nodes,
    y_reference, y_mean)."""
    return _gelnet.layer_profile(network, displacement)


def ensemble(items, **options):
    """The average over realisations as gelnet run computes it (C_q first,
    then H_q, C_sat, l_x, w_sat, jackknife errors; R(L) and the layers):
    `items` NetworkAnalysis results, ProfileAnalysis results or Profiles
    (analysed first with the same options). A gelnet.EnsembleAnalysis."""
    cfg = _config("ensemble", options)
    items = [(_gelnet.analyze_profile(i, None, cfg) if isinstance(i, Profile) else i)
             for i in items]
    if not items:
        raise ValueError("ensemble: needs at least one realisation")
    return _gelnet.ensemble(items, cfg)


def remove_jumps(profile, threshold, dx=None):
    """(profile with its steps > threshold spliced out, number removed):
    paper Fig. 8(b)."""
    return _gelnet.remove_jumps(profile, dx, float(threshold))


# -- tips ----------------------------------------------------------------------

def _is_image(value):
    import numpy as np
    return isinstance(value, Image) or np.ndim(value) == 2


def running_average(profile, width, dx=None):
    """The running average of a periodic profile over a window `width`
    (analysis.tip.shape running_average)."""
    cfg = _options.tip_config("running_average", "running_average", {"width": width})
    return _gelnet.apply_tip(profile, dx, cfg)


def dilate(surface, shape="paraboloid", *, dx=None, pixel_size=None, **tip):
    """What a tip records of a surface (docs/afm.md, "Tips"): a Profile
    (periodic) or an Image (no wrap-around) dilated by the tip of `shape`
    (paraboloid, cone, file) with the keys of analysis.tip (radius,
    half_angle, file)."""
    cfg = _options.tip_config("dilate", shape, tip)
    if _is_image(surface):
        return _gelnet.dilate_image(surface, pixel_size, cfg)
    return _gelnet.apply_tip(surface, dx, cfg)


def erode(image, shape="paraboloid", *, dx=None, pixel_size=None, **tip):
    """The reconstruction of a surface from what a tip recorded: the erosion
    of a Profile or an Image by the tip."""
    cfg = _options.tip_config("erode", shape, tip)
    if _is_image(image):
        return _gelnet.erode_image(image, pixel_size, cfg)
    return _gelnet.erode_profile(image, dx, cfg)


def certainty_map(image, reconstruction, shape="paraboloid", *, pixel_size=None,
                  tolerance=None, **tip):
    """Villarrubia's certainty map of a reconstruction (uint8, 1 = certain);
    tolerance defaults to 1e-9 of the image's height range, as gelnet
    analyze uses."""
    import numpy as np
    cfg = _options.tip_config("certainty_map", shape, tip)
    if tolerance is None:
        z = image.z if isinstance(image, Image) else np.asarray(image)
        tolerance = 1e-9 * float(np.max(z) - np.min(z))
    return _gelnet.certainty_map(image, reconstruction, pixel_size, cfg, float(tolerance))


# -- images --------------------------------------------------------------------

def level_image(image, pixel_size=None, **options):
    """The image with the corrections of analysis.image applied
    (subtract_plane, row_level_order): a gelnet.Image."""
    return _gelnet.level_image(image, pixel_size,
                               _options.analysis_config("level_image", options, "analysis.image."))


def analyze_image(image, /, pixel_size=None, **options):
    """The analysis gelnet analyze applies to a measured image: levelling,
    the tip (a reconstruction by erosion), the rows as an ensemble (w_L,
    C_q, H_q, saturation, crossover with jackknife errors), G_x and G_y.
    `image` a gelnet.Image (used in place) or a 2-D array z[row, column]
    with pixel_size dx or (dx, dy) (copied once). options: the analysis:
    keys (q, image={"row_level_order": 2}, tip={...}, ...). A
    gelnet.ImageAnalysis."""
    return _gelnet.analyze_image(image, pixel_size, _config("analyze_image", options))


def height_correlations_2d(image, pixel_size=None, **options):
    """G_x(L) and G_y(L) of an image (option lags_per_octave)."""
    return _gelnet.height_correlations_2d(image, pixel_size,
                                          _config("height_correlations_2d", options))


def fractional_brownian_surface(nx, ny, hurst_exponent, seed=0):
    """A periodic fractional Brownian surface of nx x ny pixels (powers of
    two), unit spacing and unit standard deviation (docs/model.md,
    "Synthetic surfaces"): a gelnet.Image."""
    return _gelnet.fractional_brownian_surface(int(nx), int(ny), float(hurst_exponent), int(seed))


def self_affine_profile(levels, hurst_exponent, samples_per_unit=64, seed=0):
    """A periodic self-affine profile of 2^levels unit segments with Hurst
    exponent H (Voss's successive random additions, gelnet synthetic's
    surfaces), sampled at dx = 1/samples_per_unit: a gelnet.Profile."""
    return _gelnet.self_affine_profile(int(levels), float(hurst_exponent),
                                       int(samples_per_unit), int(seed))


# -- files ---------------------------------------------------------------------

def read_network(path):
    """(Network, displacement (N, 2)) from a network.h5."""
    import os
    return _gelnet.read_network(os.fspath(path))


def write_network(path, network, displacement=None):
    """Writes network.h5 as gelnet run does (atomically)."""
    import os
    _gelnet.write_network(os.fspath(path), network, displacement)


def read_summary(path):
    """A summary.yaml (its checksum checked) as a gelnet.Summary."""
    import os
    return _gelnet.read_summary(os.fspath(path))


def read_csv(path):
    """A numeric CSV of gelnet (the analysis files, the tables) as a
    structured array, by the reader gelnet collect uses."""
    import os
    return _gelnet.read_csv(os.fspath(path))


def read_profile(path):
    """A height profile CSV with columns x, h (surface.csv, or a line scan)
    as a gelnet.Profile."""
    import os
    return _gelnet.read_profile(os.fspath(path))


def read_image(path, pixel_size=None, channel=-1):
    """A height image from .gwy, .npy or a text matrix (.txt, .asc, .dat)
    by gelnet analyze's reader: a gelnet.ImageFile (.image is the
    gelnet.Image). pixel_size is needed for .npy and text without a Width
    header, and overrides the file's otherwise."""
    import os
    return _gelnet.read_image(os.fspath(path), pixel_size, int(channel))


def write_image(path, image, pixel_size=None, title="Height", z_unit="m"):
    """Writes an image (a gelnet.Image, or an array with pixel_size) as .gwy,
    .npy or a text matrix, by the extension of `path`."""
    import os
    _gelnet.write_image(os.fspath(path), image, pixel_size, title, z_unit)
