"""Where the robot can stand to see a furniture top, and stepping back to see one."""

import math
from pathlib import Path

import pytest

from services.experiment.inprocess import run_local
from services.planner.approach import LEFT_SHARE, MAX_LOOKS
from services.planner.viewpoints import TopView
from shared.geometry import Box
from shared.world import load_world

WORLD = load_world()
SENSOR = WORLD.robot.sensor
NIGHTSTAND = WORLD.furniture_by_id("nightstand_north")
TOP = NIGHTSTAND.box  # 0.45 m square, 0.6 m high, at (0.3, 5.15) by the west wall
WALLS = list(WORLD.walls)


def shows_all(xy, boxes=()) -> bool:
    view = TopView(TOP, NIGHTSTAND.height_m, SENSOR, WALLS, list(boxes))
    return view.spot_at(*xy).shows == len(view.points)


def test_a_top_is_seen_from_a_good_distance_not_from_too_close_or_too_far():
    # 1 m from the sensor, a 0.6 m top is below the vertical field of view
    assert not shows_all((1.2, 5.15))
    assert shows_all((1.8, 5.15))
    # beyond small-object recognition range (2.5 m) for the top's far side
    assert not shows_all((2.9, 5.15))
    # a taller item in between hides it
    cabinet = (Box(1.0, 4.9, 1.3, 5.4), 1.5)
    assert not shows_all((1.8, 5.15), [cabinet])


def test_every_offered_spot_shows_some_of_the_top_from_within_range():
    view = TopView(TOP, NIGHTSTAND.height_m, SENSOR, WALLS, [])
    spots = view.spots()
    assert spots and max(s.shows for s in spots) == len(view.points)
    for s in spots:
        assert 0 < s.shows <= len(view.points)
        assert TOP.distance(s.x_m, s.y_m) <= SENSOR.small_object_recognition_range_m
        assert s.yaw_rad == pytest.approx(math.atan2(5.15 - s.y_m, 0.3 - s.x_m), abs=0.02)


def test_what_was_seen_is_not_offered_again_and_the_rest_of_a_long_top_is():
    counter = Box(0.5, 0.5, 3.3, 1.1)  # 2.8 m long, 0.9 m high, against a south wall
    walls = [((0.0, 0.5), (6.0, 0.5))]
    view = TopView(counter, 0.9, SENSOR, walls, [])
    first = max(view.spots(), key=lambda s: s.shows)
    view.observe(first.x_m, first.y_m, first.yaw_rad)
    assert view.spot_at(first.x_m, first.y_m, fresh=True).shows == 0
    assert 0 < view.unseen_share < 1
    for _ in range(MAX_LOOKS):  # as many looks again as verified mode takes
        if view.unseen_share <= LEFT_SHARE:
            break
        rest = view.spots(fresh=True)
        assert rest, "no spot shows the rest of the counter"
        best = max(rest, key=lambda s: s.shows)
        view.observe(best.x_m, best.y_m, best.yaw_rad)
    assert view.unseen_share <= LEFT_SHARE


def test_the_robot_steps_back_rather_than_turning_around():
    # the route ends close to the mug's nightstand, facing it: one step back shows its top
    text = "Take the door on the left. Go straight, then take a left and you'll find the mug"
    text += " on the table next to the bed."
    # paper mode: the top must come into view (verified mode stops once the mug is in view)
    trial = run_local(WORLD, "mug", text, "paper")
    assert trial.success and trial.target_furniture == "nightstand_north"
    backwards = [o for o in trial.odometry if o.v_mps < -0.1]
    assert backwards, "no step back"
    turned = sum(
        abs(b.yaw_rad - a.yaw_rad) > 0.05
        for a, b in zip(trial.odometry, trial.odometry[1:], strict=False)
    )
    assert turned < 0.15 * len(trial.odometry)


def test_predicted_moves_toward_a_landmark_stop_short_of_it():
    from shared.moves import TOWARD_STOP_M, predict_pose
    from shared.schema import RdtNode

    node = RdtNode(reference="NONE", direction="toward", target="table", reference_object="dresser")
    dresser = WORLD.furniture_by_id("dresser").center_m
    room = WORLD.room("bedroom")
    x, y, yaw = predict_pose(
        [node],
        4.1,
        6.0,
        math.pi,
        room,
        lambda x, y: True,
        locate=lambda name: dresser if name == "dresser" else None,
    )
    assert math.hypot(x - dresser[0], y - dresser[1]) == pytest.approx(TOWARD_STOP_M, abs=0.06)
    assert yaw == pytest.approx(math.atan2(dresser[1] - 6.0, dresser[0] - 4.1))
    # an unknown landmark: the move is skipped
    assert predict_pose([node], 4.1, 6.0, math.pi, room, lambda x, y: True) == (4.1, 6.0, math.pi)


def test_a_walk_to_the_wall_goes_round_what_stands_in_the_way():
    """ "straight across to the far wall" with a table in the way: the walk ends at the wall,
    beyond the table (a person walks round it), where a plain "go forward" stops at it."""
    from shared.moves import predict_pose, wall_ahead
    from shared.schema import RdtNode

    room = WORLD.room("bedroom")
    b = room.bounds
    x0, y0 = b.xmin + 0.6, (b.ymin + b.ymax) / 2
    table = (x0 + 1.2, x0 + 2.0)  # across the way, 1.2 m to 2 m ahead

    def free(x, y):
        return not (table[0] - 0.3 <= x <= table[1] + 0.3 and abs(y - y0) < 0.6)

    to_wall = RdtNode(reference="NONE", direction="front", target="table", until="wall")
    forward = RdtNode(reference="NONE", direction="front", target="table")
    x, _, _ = predict_pose([to_wall], x0, y0, 0.0, room, free)
    assert x > table[1] and x == pytest.approx(wall_ahead(x0, y0, 0.0, room, free)[0])
    assert b.xmax - x < 0.6
    stopped, _, _ = predict_pose([forward], x0, y0, 0.0, room, free)
    assert stopped < table[0]
    assert wall_ahead(b.xmax - 0.2, y0, 0.0, room, free) is None  # at the wall already
    around = RdtNode(reference="NONE", direction="around", target="table")
    _, _, yaw = predict_pose([around, to_wall], x0, y0, 0.0, room, free)
    assert abs(abs(yaw) - math.pi) < 1e-9  # turned round, then to the wall behind


def test_the_robot_walks_toward_a_landmark_it_has_to_look_for():
    # the dresser is beyond sensor range from the bedroom door: the robot walks into the room
    # until it sees it, then toward it, and ends near it
    text = "go into the bedroom and walk towards the dresser, the monitor is on the table"
    trial = run_local(WORLD, "monitor", text, "verified")
    assert trial.success and trial.target_furniture == "bedroom_table"
    dresser = WORLD.furniture_by_id("dresser").center_m
    nearest = min(math.hypot(o.x_m - dresser[0], o.y_m - dresser[1]) for o in trial.odometry)
    assert nearest < 2.5  # it went toward the dresser (the door is 4.9 m from it)


BUNGALOW = load_world(Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "bungalow.yaml")
COUNTER = BUNGALOW.furniture_by_id("counter")  # 2.8 m long, along the kitchen's east wall


def test_a_named_part_of_a_long_top_is_what_the_chosen_view_shows():
    walls = list(BUNGALOW.walls)
    boxes = [(f.box, f.height_m) for f in BUNGALOW.furniture]
    south_end = (COUNTER.center_m[0], COUNTER.center_m[1] - 1.1)
    view = TopView(COUNTER.box, COUNTER.height_m, BUNGALOW.robot.sensor, walls, boxes, south_end)
    part = view.weights > 1
    assert 0 < part.sum() < len(part)  # the south half of the top
    best = max(view.spots(), key=lambda s: s.shows)
    shown = view.shown(best.x_m, best.y_m, best.yaw_rad)[part].mean()
    plain = TopView(COUNTER.box, COUNTER.height_m, BUNGALOW.robot.sensor, walls, boxes)
    seen = max(plain.spots(), key=lambda s: s.shows)
    assert shown >= 0.9 > plain.shown(seen.x_m, seen.y_m, seen.yaw_rad)[part].mean()
    assert best.y_m < seen.y_m  # faced from the south end's side


@pytest.mark.parametrize("mode", ["paper", "verified"])
def test_the_end_of_a_worktop_said_is_the_end_looked_at(mode):
    # the keys lie at the counter's south end, by the cooker; its north end is by the fridge
    trial = run_local(BUNGALOW, "keys", "keys. kitchen worktop. the end by the cooker.", mode)
    assert trial.success, trial.status
    assert trial.target_furniture == "counter"
