"""Keyword options -> the configuration layer (the YAML keys, docs/options.md).

Every function of gelnet that takes options takes them as keyword arguments
named like the YAML keys of one section (Network: the network: table, relax:
the relax: table, the analysis functions: the analysis: table). They are
rendered as the `--set KEY=VALUE` overrides of the CLI and parsed by the same
C++ parser, so that names, defaults, bounds and messages are the YAML files'
own. Only the types are checked here (a TypeError before anything is
parsed); every value check is the parser's (gelnet.OptionError, a
ValueError naming the key and what is allowed).
"""

import difflib
import json
import math
import numbers
import os

import numpy as np

from . import _gelnet

OptionError = _gelnet.OptionError

_TABLE = None


def table():
    """{key: (key, kind, default, allowed, meaning, spellings)}."""
    global _TABLE
    if _TABLE is None:
        _TABLE = {row[0]: row for row in _gelnet.option_table()}
    return _TABLE


def _is_section(key):
    prefix = key + "."
    return any(k.startswith(prefix) for k in table())


def _children(prefix):
    """The names directly under a section prefix ("relax." -> lbfgs_rank, ...)."""
    names = set()
    for key in table():
        if key.startswith(prefix):
            names.add(key[len(prefix):].split(".")[0])
    return sorted(names)


def _is_real(value):
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def _is_integer(value):
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def _number(value):
    value = float(value)
    if math.isnan(value):
        return ".nan"
    if math.isinf(value):
        return ".inf" if value > 0 else "-.inf"
    return repr(value)


def _string(value):
    # A YAML double-quoted scalar (JSON's escapes are YAML's).
    return json.dumps(value, ensure_ascii=False)


def render(value):
    """A Python value as a YAML flow value."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if _is_integer(value):
        return str(int(value))
    if _is_real(value):
        return _number(value)
    if isinstance(value, (str, os.PathLike)):
        return _string(os.fspath(value))
    if value is None:
        return "null"
    if isinstance(value, dict):
        return "{" + ", ".join(_string(str(k)) + ": " + render(v) for k, v in value.items()) + "}"
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(render(v) for v in value) + "]"
    raise TypeError(f"cannot give a {type(value).__name__} as an option value")


_KIND_TEXT = {
    "bool": "a boolean (True or False)",
    "int": "an integer",
    "uint64": "a non-negative integer",
    "double": "a number",
    "list": "a number or a sequence of numbers",
    "string": "a string",
    "path": "a file path (str or os.PathLike)",
    "enum": "a string",
    "minimizer": "a minimiser's name",
    "tips": "a list of dicts with the keys of analysis.tip",
}


def _type_ok(kind, value, allow_minimizer_list):
    if kind == "bool":
        return isinstance(value, (bool, np.bool_))
    if kind in ("int", "uint64"):
        return _is_integer(value)
    if kind == "double":
        return _is_real(value)
    if kind == "list":
        if _is_real(value):
            return True
        if isinstance(value, np.ndarray):
            return value.ndim <= 1 and value.dtype.kind in "fiu"
        return isinstance(value, (list, tuple)) and all(_is_real(v) for v in value)
    if kind == "path":
        return value is None or isinstance(value, (str, os.PathLike))
    if kind in ("string", "enum"):
        return isinstance(value, str)
    if kind == "minimizer":
        if isinstance(value, str):
            return True
        return (allow_minimizer_list and isinstance(value, (list, tuple))
                and all(isinstance(v, str) for v in value))
    if kind == "tips":
        return isinstance(value, (list, tuple)) and all(isinstance(v, dict) for v in value)
    return False


def _unknown(caller, shown, key, prefix):
    name = key[len(prefix):] if key.startswith(prefix) else key
    options = _children(prefix) if prefix else sorted({k.split(".")[0] for k in table()})
    close = difflib.get_close_matches(name, options, n=1)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    return TypeError(f"{caller}() got an unexpected keyword argument '{shown}'{hint}")


def assignments(caller, prefix, options, allow_minimizer_list=False, shown_prefix=""):
    """The --set overrides of keyword `options` under the section `prefix`."""
    overrides = []
    for name, value in options.items():
        key = prefix + name
        shown = shown_prefix + name
        row = table().get(key)
        if row is None:
            if _is_section(key):
                if not isinstance(value, dict):
                    raise TypeError(
                        f"{caller}: {shown} is a group of options "
                        f"({', '.join(_children(key + '.'))}): give a dict, "
                        f"got {type(value).__name__}")
                overrides += assignments(caller, key + ".", value, allow_minimizer_list,
                                         shown + ".")
                continue
            raise _unknown(caller, shown, key, prefix)
        kind = row[1]
        if not _type_ok(kind, value, allow_minimizer_list):
            raise TypeError(f"{caller}: {shown} must be {_KIND_TEXT[kind]}, "
                            f"got {type(value).__name__} {value!r}")
        overrides.append(f"{key}={render(value)}")
    return overrides


def parse(caller, overrides, text="", source="<keywords>", rename=None, prefix=""):
    """gelnet.Config from YAML `text` and the overrides, errors as OptionError.

    `rename` maps a YAML key to the keyword the caller knows it by; keys
    under `prefix` are the caller's keywords without it.
    """
    try:
        return _gelnet.parse_config(text, source, overrides)
    except OptionError as error:
        raise _restate(caller, error, rename or {}, prefix) from None


def _restate(caller, error, rename, prefix):
    key = getattr(error, "key", "")
    problem = getattr(error, "problem", str(error))
    if key in rename:
        shown = rename[key]
        if problem.startswith("element 0: "):
            problem = problem[len("element 0: "):]
    elif prefix and key.startswith(prefix):
        shown = key[len(prefix):]
    else:
        shown = key
    if error.source not in ("--set", "<keywords>") or not key:
        message = str(error)
    else:
        message = f"{caller}: {shown}: {problem}"
        if shown != key:
            message += f" (YAML key {key})"
    restated = OptionError(message)
    restated.key = key
    restated.problem = problem
    restated.source = error.source
    restated.line = error.line
    return restated


# -- the callers -------------------------------------------------------------

_NETWORK_ONLY = ("realizations", "realizations_by_concentration", "vacancy_concentrations")


def network_spec(kwargs):
    """Network(**kwargs) -> (config, vacancy_concentration, realization, network_seed)."""
    options = dict(kwargs)
    concentration = options.pop("vacancy_concentration", 0.0)
    realization = options.pop("realization", 0)
    network_seed = options.pop("network_seed", None)
    seed = options.pop("seed", None)
    for name in _NETWORK_ONLY:
        if name in options:
            raise TypeError(f"Network() got an unexpected keyword argument '{name}' "
                            f"(one network: give vacancy_concentration and realization)")
    if not _is_real(concentration):
        raise TypeError(f"Network: vacancy_concentration must be a number, got "
                        f"{type(concentration).__name__} {concentration!r}")
    if not _is_integer(realization):
        raise TypeError(f"Network: realization must be an integer, got "
                        f"{type(realization).__name__} {realization!r}")
    if realization < 0 or realization >= 100000:
        raise OptionError(f"Network: realization must be in [0, 99999], got {realization}")
    if network_seed is not None:
        if not _is_integer(network_seed):
            raise TypeError(f"Network: network_seed must be an integer, got "
                            f"{type(network_seed).__name__} {network_seed!r}")
        if not 0 <= network_seed < 2**64:
            raise OptionError(f"Network: network_seed must be in 0 .. 2^64-1, got {network_seed}")
        if seed is not None:
            raise TypeError("Network: give seed (the experiment's, with realization) "
                            "or network_seed (the network's own), not both")
    overrides = assignments("Network", "network.", options)
    overrides.append(f"network.vacancy_concentrations=[{render(concentration)}]")
    if seed is not None:
        overrides += assignments("Network", "", {"seed": seed})
    config = parse("Network", overrides,
                   rename={"network.vacancy_concentrations": "vacancy_concentration"},
                   prefix="network.")
    return (config, float(concentration), int(realization),
            None if network_seed is None else int(network_seed))


def relax_config(network, minimizer, options):
    """The Config of gelnet.relax(network, minimizer, **options)."""
    options = dict(options)
    if minimizer is not None:
        options["minimizer"] = minimizer
    overrides = assignments("relax", "relax.", options)
    # The network's size, for the configuration layer's memory check of the
    # L-BFGS histories (relax.memory_limit_gb).
    overrides += [f"network.lx={network.lx}", f"network.ly={network.ly}"]
    return parse("relax", overrides, prefix="relax.")


def analysis_config(caller, options, section="analysis."):
    """The Config of an analysis function's keyword options."""
    if not options:
        return None
    return parse(caller, assignments(caller, section, options), prefix=section)


def tip_config(caller, shape, options):
    options = dict(options)
    if shape is not None:
        options["shape"] = shape
    return parse(caller, assignments(caller, "analysis.tip.", options), prefix="analysis.tip.")


def experiment_config(caller, config, overrides):
    """A YAML file (str or PathLike), YAML text with a newline, a dict or a
    gelnet.Config, with --set style overrides (strings KEY=VALUE, or a dict
    of dotted keys)."""
    if isinstance(overrides, dict):
        flat = []
        for key, value in overrides.items():
            if "." in key:
                section, _, name = key.rpartition(".")
                flat += assignments(caller, section + ".", {name: value},
                                    allow_minimizer_list=True)
            else:
                flat += assignments(caller, "", {key: value}, allow_minimizer_list=True)
        overrides = flat
    elif isinstance(overrides, str):
        overrides = [overrides]
    else:
        overrides = list(overrides or [])
    if isinstance(config, _gelnet.Config):
        if not overrides:
            return config
        return _gelnet.parse_config(config.yaml(), "<config>", overrides)
    if isinstance(config, dict):
        return _gelnet.parse_config(render(config), "<dict>", overrides)
    if isinstance(config, (str, os.PathLike)):
        path = os.fspath(config)
        if isinstance(config, str) and "\n" in config:
            return _gelnet.parse_config(config, "<text>", overrides)
        with open(path, "rb"):  # an unreadable file is an OSError naming it
            pass
        return _gelnet.load_config(path, overrides)
    if config is None:
        return _gelnet.parse_config("", "<defaults>", overrides)
    raise TypeError(f"{caller}: config must be a YAML file, YAML text, a dict or a "
                    f"gelnet.Config, got {type(config).__name__}")
