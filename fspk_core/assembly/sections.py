"""The section implementations by kind, and the one way a section model is built: from the
aircraft constants, its options (what a scenario or a node's parameters give it) and the
batch size. The graph's nodes, the in-process loop (batch, trim, linear models, drop tests)
and the test kit all build their models here; adding an implementation of a section (another
aerodynamic model, another engine) is one entry of `IMPLEMENTATIONS`.

Options reach a model only through its builder's keyword arguments, checked by name; nothing
patches a model after it is built.
"""
from __future__ import annotations

import importlib
import inspect
from dataclasses import dataclass
from typing import Callable

import numpy as np

from fspk_core.assembly import plugins
from fspk_core.assembly.plugins import PluginError, build_plugin, plugin_class, plugin_options
from fspk_core.contract.model import SectionModel
from fspk_core.data.aircraft import Constants

# The seven sections of the report in the order of Table 3.2.
SECTIONS = ("airframe", "cockpit", "engine", "gear", "aero", "instruments", "visual")
# What `fspk run` starts for every scenario: the sections and the ROS view (fspk_ros), which
# the in-process loop leaves out (it only draws the aircraft for the ecosystem's tools).
VIEW = "ros"
LAUNCHED = (*SECTIONS, VIEW)


def _initial(value):
    """A trim request or state: a scenario's `initial:` mapping, or its InitialValues /
    InitialState; a list of them, one per member."""
    from fspk_airframe.trim import initial_values
    if isinstance(value, list):
        return [_initial(v) for v in value]
    return initial_values(value) if isinstance(value, dict) else value


def _airframe(cls, c, n, *, initial, seeds=None, wind=None, strict=True, trim_gains=None):
    """initial: the trim request (per member: a list); seeds: TASK WIND's four starting
    values (per member: rows); wind: the `wind:` command (its sigma_u per member: an array);
    strict: a bad value is an error (False in a batch: that member's own, tasks.airflow);
    trim_gains: TRIM:SET's gains (the offline trim switches the feedback off)."""
    from fspk_airframe.wind import SEEDS, wind_settings
    if seeds is None:
        seeds = SEEDS
    elif np.ndim(seeds) == 2:
        seeds = np.asarray(seeds, dtype=np.uint64)
    else:
        seeds = tuple(seeds)
    return cls(c, _initial(initial), n, seeds=seeds,
               wind=wind_settings(wind) if wind else None, gains=trim_gains, strict=strict)


def _cockpit(cls, c, n, *, flags=None):
    """flags: the scenario's `flags:`, over the cockpit's defaults (config/flags.yaml)."""
    from fspk_cockpit.switch import FlagSet
    return cls(c, n, flags=FlagSet.load(overrides=flags))


def _gear(cls, c, n, *, runway=None):
    """runway: the scenario's `runway:` (its surface, its length, width and friction)."""
    return cls(c, n, runway=runway)


def _instruments(cls, c, n, **settings):
    """The scenario's `instruments:` over config/instruments.yaml (gyro_horizon, the ILS's
    glide_slope_x_m, ...)."""
    from fspk_instruments.model import load_settings
    s = load_settings()
    unknown = sorted(set(settings) - set(s))
    if unknown:
        raise PluginError(f"instruments: unknown option(s) {', '.join(unknown)} (known: "
                          f"{', '.join(sorted(s))})")
    s.update(settings)
    return cls(c, n, settings=s)


def _view(cls, c, n, *, site=None, instruments=None):
    """site: where the runway is on the Earth (config/ros.yaml); instruments: as the
    instruments' (the ILS antennas drawn where the instruments have them)."""
    return cls(c, n, site=site, instruments=instruments)


def _plain(cls, c, n):
    return cls(c, n)


def _joystick(cls, c, n, *, mapping=None):
    """mapping: the axes and buttons of the device (config/joystick.yaml)."""
    return cls(mapping)


@dataclass(frozen=True)
class Implementation:
    model: str                  # module:Class of its SectionModel
    build: Callable             # build(cls, constants, n, **options) -> the model

    def model_class(self) -> type[SectionModel]:
        module, _, name = self.model.partition(":")
        return getattr(importlib.import_module(module), name)

    def options(self) -> set[str] | None:
        """The options it takes (None: any of the model's settings)."""
        params = inspect.signature(self.build).parameters.values()
        if any(p.kind is p.VAR_KEYWORD for p in params):
            return None
        return {p.name for p in params if p.kind is p.KEYWORD_ONLY}


IMPLEMENTATIONS: dict[str, Implementation] = {
    "airframe": Implementation("fspk_airframe.model:AirframeModel", _airframe),
    "cockpit": Implementation("fspk_cockpit.model:CockpitModel", _cockpit),
    "engine": Implementation("fspk_engine.model:EngineModel", _plain),
    "gear": Implementation("fspk_gear.model:GearModel", _gear),
    "aero": Implementation("fspk_aero.model:AeroModel", _plain),
    "instruments": Implementation("fspk_instruments.model:InstrumentsModel", _instruments),
    "visual": Implementation("fspk_visual.model:VisualModel", _plain),
    VIEW: Implementation("fspk_ros.model:EcosystemModel", _view),
    # the cockpit's input device in the graph (sensor_msgs/Joy in): no aircraft data
    "joystick": Implementation("fspk_cockpit.joystick:JoystickModel", _joystick),
}
NO_CONSTANTS = {"joystick"}


def model_class(kind: str) -> type[SectionModel]:
    """The model class of a section kind or a plug-in kind."""
    if kind in IMPLEMENTATIONS:
        return IMPLEMENTATIONS[kind].model_class()
    return plugin_class(kind)


def build(kind: str, constants: Constants, options: dict | None = None,
          n: int = 1) -> SectionModel:
    """The model of a section (`IMPLEMENTATIONS`) or a plug-in kind, for n aircraft;
    PluginError naming an option it does not take."""
    options = dict(options or {})
    if kind not in IMPLEMENTATIONS:
        return build_plugin(plugin_class(kind), options, constants, n)
    impl = IMPLEMENTATIONS[kind]
    known = impl.options()
    if known is not None and set(options) - known:
        raise PluginError(f"{kind}: unknown option(s) {', '.join(sorted(set(options) - known))}"
                          f" (known: {', '.join(sorted(known)) or 'none'})")
    return impl.build(impl.model_class(), constants, n, **options)


def section_models(constants: Constants, options: dict[str, dict] | None = None, n: int = 1,
                   sections=SECTIONS) -> list[SectionModel]:
    """The report's sections of one aircraft (or n) for the in-process loop, each with its
    options (`options[section]`; the airframe's `initial` is required)."""
    options = options or {}
    return [build(s, constants, options.get(s), n) for s in sections]


def needs_constants(kind: str) -> bool:
    """Built from the aircraft constants (every section; a plug-in that asks for them)."""
    if kind in IMPLEMENTATIONS:
        return kind not in NO_CONSTANTS
    return plugins.needs_constants(plugin_class(kind))


def declared_options(kind: str, options: dict) -> dict:
    """The options a participant shows (its node's ROS parameters): a plug-in's defaults
    under those it is given (unset ones left out), a section's as given."""
    if kind in IMPLEMENTATIONS:
        return dict(options)
    declared = {**plugin_options(plugin_class(kind)), **options}
    return {k: v for k, v in declared.items() if v is not None}
