"""Unit tests (no ROS): a batch's members over several processes (fspk_core/commands/workers)."""
import os

import pytest

from fspk_core.commands.batch import fly_members, parse_vary
from fspk_core.commands.scenario import ScenarioError, load_scenario
from fspk_core.commands.workers import (MEMBERS_PER_PROCESS, run_slices, slices,
                                        worker_count)

pytestmark = pytest.mark.unit

SCENARIO = "config/scenarios/approach_engine_failure.yaml"


def test_slices_cover_the_members_once_in_order():
    for n, count in ((10, 1), (10, 3), (7, 7), (401, 2)):
        parts = slices(n, count)
        assert len(parts) == count
        assert [f for f, _ in parts] == [sum(s for _, s in parts[:i]) for i in range(count)]
        assert sum(s for _, s in parts) == n
        assert max(s for _, s in parts) - min(s for _, s in parts) <= 1


def test_worker_count_by_default_one_per_core_with_enough_members_each_and_as_asked():
    cores = os.cpu_count() or 1
    assert worker_count(MEMBERS_PER_PROCESS - 1) == 1
    assert worker_count(100 * MEMBERS_PER_PROCESS) == cores
    # --workers K is obeyed (a small batch on two processes is two processes) ...
    assert worker_count(10, 2) == 2 and worker_count(3, 3) == 3
    # ... or refused with the reason
    for n, k in ((10, 0), (3, 4)):
        with pytest.raises(ValueError, match="each process flies at least one member"):
            worker_count(n, k)


def test_members_split_over_processes_fly_the_bits_of_one_process():
    """Four members with their own seeds and speeds, in one process and in two spawned ones:
    every batch.csv row (metrics, checks, seeds, re-fly command) the same."""
    scn = load_scenario(SCENARIO, duration_s=3)
    vary = parse_vary(["seed=11:14", "initial.tas_kt=75:80"], 4)
    one = run_slices(fly_members, (scn, vary), 4, 1)
    two = run_slices(fly_members, (scn, vary), 4, 2)
    rows_one = [r for rows, _, _ in one for r in rows]
    rows_two = [r for rows, _, _ in two for r in rows]
    assert [r["member"] for r in rows_two] == [0, 1, 2, 3]
    assert rows_one == rows_two
    assert rows_two[3]["refly"].endswith("--seed 14 --set initial.tas_kt=80.0")


def test_a_workers_input_error_reaches_the_caller_as_itself():
    scn = load_scenario(SCENARIO, duration_s=3)
    scn.max_trim_frames = 1                    # no trim converges in one INIT frame
    with pytest.raises(ScenarioError, match="trim did not converge"):
        run_slices(fly_members, (scn, {}), 2, 2)
