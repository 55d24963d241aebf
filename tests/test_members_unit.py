"""A batch member is the same aircraft alone, bit for bit: every output of every frame of each
member of a batch of three (different turbulence seeds, and for the take-off the same
aircraft three times) equals the same member flown alone (`fspk batch`'s build, member i's
seeds), through the trim's INIT frames and the flight — the compiled kernels loop over
members, each on its own (docs/compiled-models.md)."""
import numpy as np
import pytest

from fspk_core.commands.batch import build
from fspk_core.commands.scenario import load_scenario
from fspk_core.paths import CONFIG
from fspk_core.runtime.core import MODE_INIT, MODE_RUN

pytestmark = pytest.mark.unit

INIT_FRAMES = 60


def _fly(scn, n: int, first: int, frames: int) -> list[dict]:
    loop, _ = build(scn, n, first=first)
    out = []
    with np.errstate(all="ignore"):
        for k in range(frames):
            loop.frame(MODE_INIT if k < INIT_FRAMES else MODE_RUN)
            out.append({(topic, field): v for topic, hist in loop.history.items()
                        for field, v in hist.get(k, {}).items()
                        if isinstance(v, np.ndarray) and v.ndim and v.shape[0] == n})
    return out


@pytest.mark.parametrize("scenario, frames", [("approach_engine_failure", 400),
                                              ("takeoff", 300), ("crosswind_landing", 300)])
def test_each_member_of_a_batch_is_the_same_bits_as_flown_alone(scenario, frames):
    scn = load_scenario(CONFIG / "scenarios" / f"{scenario}.yaml")
    batch = _fly(scn, 3, 0, frames)
    compared = 0
    for i in range(3):
        alone = _fly(scn, 1, i, frames)
        for k, (together, single) in enumerate(zip(batch, alone)):
            for key, v in together.items():
                one = single[key]
                assert v[i].tobytes() == one[0].tobytes(), (scenario, i, k, key)
                compared += 1
    assert compared > 3 * frames * 100          # every topic's fields, not a few
