import math

import pytest

from shared import keys, metrics
from tests.factories import odometry


def test_keys_are_built_and_parsed():
    assert keys.key("robot1", keys.ODOM) == "fetch/robot1/odom"
    assert keys.key("*", keys.TRIAL_START) == "fetch/*/trial/start"
    assert keys.error_key("r2", "planner") == "fetch/r2/error/planner"
    assert keys.alive("simulator") == "fetch/@alive/simulator"
    assert keys.parse("fetch/r1/trial/end") == ("r1", "trial/end")
    for bad in ("Robot1", "r/1", "", "a b"):
        with pytest.raises(ValueError):
            keys.key(bad, keys.ODOM)
    with pytest.raises(ValueError):
        keys.parse("other/r1/odom")


def test_metrics_from_odometry():
    odom = [
        odometry(0, 0, 0, v_mps=0, w_radps=0, robot="r", trial="t"),
        odometry(1, 0.05, 0, v_mps=0.5, w_radps=0, robot="r", trial="t"),
        odometry(2, 0.1, 0, v_mps=0.5, w_radps=0, robot="r", trial="t"),
        odometry(3, 0.1, 0, v_mps=0.0, w_radps=1.0, robot="r", trial="t"),
        odometry(4, 0.1, 0, v_mps=0.0, w_radps=0.0, robot="r", trial="t"),
    ]
    assert math.isclose(metrics.path_length_m(odom), 0.1)
    assert metrics.spin_pct(odom) == 25.0
    assert metrics.stop_pct(odom) == 25.0
    assert math.isclose(metrics.sim_duration_s(odom), 0.4)
    assert metrics.spin_pct([]) == 0.0 and metrics.path_length_m([]) == 0.0


def test_spl():
    assert metrics.spl([True, False], [5.0, 5.0], [10.0, 5.0]) == 0.25
    assert metrics.spl([True], [5.0], [4.0]) == 1.0
    assert metrics.spl([], [], []) == 0.0
