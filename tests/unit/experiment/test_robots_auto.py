"""--robots: a number, or auto (robots per CPU, never more than trials, one on a mesh
already up), and the run's summary saying which and why."""

from __future__ import annotations

import pytest

from services.experiment import robots
from services.experiment.robots import auto_robots, choose_robots, parse_robots


def test_auto_is_robots_per_cpu_capped_by_trials():
    per = robots.ROBOTS_PER_CPU
    assert auto_robots(2, 149) == 2 * per
    assert auto_robots(8, 149) == 8 * per
    assert auto_robots(2, 3) == min(3, 2 * per)
    assert auto_robots(16, 1) == 1  # one trial: one robot
    assert auto_robots(None, 149) == per  # CPU count unknown: as for one CPU
    assert auto_robots(2, 0) == 1  # never none


def test_parse_robots():
    assert parse_robots("auto") is None and parse_robots(" AUTO ") is None
    assert parse_robots("3") == 3
    for bad in ("0", "-2", "two", "", "1.5"):
        with pytest.raises(ValueError, match="--robots"):
            parse_robots(bad)


def test_choose_robots(monkeypatch):
    monkeypatch.setattr(robots.os, "cpu_count", lambda: 2)
    auto = choose_robots("auto", 149)
    assert auto.count == 2 * robots.ROBOTS_PER_CPU and auto.auto and auto.cpus == 2
    assert "chosen automatically" in auto.describe() and "2 CPUs" in auto.describe()
    assert auto.describe().startswith(f"{auto.count} robots at once")
    fixed = choose_robots("3", 149)
    assert (fixed.count, fixed.auto) == (3, False) and fixed.describe() == "3 robots at once"
    assert choose_robots("1", 149).describe() == "1 robot"
    up = choose_robots("auto", 149, running_mesh=True)  # its robot list is not known here
    assert up.count == 1 and "already up" in up.describe()
    assert choose_robots("5", 149, running_mesh=True).count == 5
