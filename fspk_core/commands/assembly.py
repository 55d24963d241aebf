"""The seven section models of one aircraft, built from its data: what the graph's nodes
build one by one, assembled for the in-process loop (batch runs, offline trim, benchmarks).
"""
from __future__ import annotations

from fspk_core.data.aircraft import Constants, load_constants


def section_models(constants: Constants | str, initial, n: int = 1, *, seeds=None,
                   flags: dict | None = None, wind=None, sections=None, runway=None):
    from fspk_aero.model import AeroModel
    from fspk_airframe.model import AirframeModel
    from fspk_airframe.wind import SEEDS
    from fspk_cockpit.model import CockpitModel
    from fspk_cockpit.switch import FlagSet
    from fspk_engine.model import EngineModel
    from fspk_gear.model import GearModel
    from fspk_instruments.model import InstrumentsModel
    from fspk_visual.model import VisualModel
    c = load_constants(constants) if isinstance(constants, str) else constants
    models = {
        "airframe": lambda: AirframeModel(c, initial, n, seeds=SEEDS if seeds is None else seeds,
                                          wind=wind),
        "cockpit": lambda: CockpitModel(c, n, flags=FlagSet.load(overrides=flags)),
        "engine": lambda: EngineModel(c, n),
        "gear": lambda: GearModel(c, n, runway=runway),
        "aero": lambda: AeroModel(c, n),
    }
    models["instruments"] = lambda: InstrumentsModel(c, n)
    models["visual"] = lambda: VisualModel(c, n)
    names = sections or list(models)
    return [models[s]() for s in names]
