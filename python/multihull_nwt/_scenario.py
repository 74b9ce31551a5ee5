"""Scenarios: loaded, inspected and changed through the C++ loader (docs/scenario.md)."""

import json
import os

from . import _core
from ._errors import InputError


def _located(path, call, *args):
    """call(*args); an InputError whose message names no file gets ``path`` as its file."""
    try:
        return call(*args)
    except InputError as e:
        if e.file is None:
            e.file = path
        raise


def _yaml_value(value):
    """The YAML text of a Python value for an override (numbers shortest round-trip)."""
    if hasattr(value, "item") and not isinstance(value, (list, dict, str)):
        value = value.item()  # numpy scalars
    if hasattr(value, "tolist"):
        value = value.tolist()  # numpy arrays -> flow lists
    return json.dumps(value)


def _pairs(changes):
    return [(str(k), _yaml_value(v)) for k, v in dict(changes or {}).items()]


class Scenario:
    """A validated scenario: the same loader and checks as ``nwt run``.

    ``sc["wavemaker.frequency"]`` reads the resolved tree (defaults filled in; list
    indices as integers: ``sc["bodies.0.mass"]``); ``sc["wavemaker.frequency"] = 0.9``
    re-validates the whole scenario with that override (as ``--set``) and raises
    InputError (the scenario unchanged) when it is bad. Values are in the units of
    docs/scenario.md (SI: m, s, Hz, kg/m, rad).
    """

    def __init__(self, native):
        self._native = native

    @property
    def name(self):
        """Key ``name`` (default: the file stem); names the default output folder runs/<name>."""
        return self._native.name

    @property
    def path(self):
        """The scenario file."""
        return self._native.path

    @property
    def sets(self):
        """The overrides applied to the file, in order: {key: YAML value text}."""
        return dict(self._native.sets)

    @property
    def warnings(self):
        """Non-fatal advice of the loader, one line each."""
        return list(self._native.warnings)

    @property
    def dt(self):
        """time.dt [s]."""
        return self._native.dt

    @property
    def end(self):
        """time.end [s]."""
        return self._native.end

    def __getitem__(self, key):
        return self._native.get(key)

    def __contains__(self, key):
        try:
            self._native.get(key)
            return True
        except KeyError:
            return False

    def __setitem__(self, key, value):
        self.update({key: value})

    def update(self, changes):
        """Applies several overrides {key: value} at once. Raises InputError (unchanged)."""
        self._native = _located(self.path, self._native.with_sets, _pairs(changes))

    def changed(self, changes):
        """A new Scenario with the overrides {key: value}; this one is left as it is."""
        return Scenario(_located(self.path, self._native.with_sets, _pairs(changes)))

    def to_dict(self):
        """The resolved tree as nested dicts and lists."""
        return self._native.resolved()

    def yaml(self):
        """The resolved scenario as YAML text with units as comments (as ``nwt check``)."""
        return self._native.yaml()

    def __repr__(self):
        return f"<multihull_nwt.Scenario {self.name!r} from {self.path!r}, {len(self.sets)} overrides>"


def load_scenario(path, set=None):  # noqa: A002 (the issue's name for the overrides)
    """Loads and validates the scenario file ``path`` with the overrides ``set``
    ({"wavemaker.frequency": 0.8, "gauges.1.x": 4.5}), as ``nwt run FILE --set KEY=VALUE``.

    Raises InputError (key, file, line) for a missing file, bad YAML, an unknown key,
    a wrong type or a value out of range.
    """
    return Scenario(_located(os.fspath(path), _core.load_scenario, os.fspath(path), _pairs(set)))


def scenario_from_yaml(text, origin="<string>", set=None):  # noqa: A002
    """As load_scenario, from YAML text; ``origin`` names it in messages (and its stem the run)."""
    return Scenario(_located(origin, _core.load_scenario_text, text, origin, _pairs(set)))


def modes(scenario):
    """The natural frequencies [Hz] of the dry structure (no water, no gravity),
    lowest first, rigid-body modes as 0, as ``nwt modes``: a numpy array.
    Raises InputError for a scenario without bodies."""
    return _core.dry_modes(scenario._native)


def statics(scenario):
    """The static equilibrium of the structure in still water, as ``nwt statics``
    (docs/statics.md): a dict with ``iterations``, ``evaluations``, ``residual`` [-] and
    ``bodies``, per body name ``draft_m``, ``heel_deg``, ``x_m``, ``y_m`` and the
    ``offset`` from the given pose: the record summary.json holds under ``statics``.
    Raises InputError naming the body when no equilibrium exists (it sinks, leaves
    the water or capsizes) or for a scenario without free bodies."""
    return json.loads(_located(scenario.path, _core.statics, scenario._native))
