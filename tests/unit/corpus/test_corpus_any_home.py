"""Corpora for any home: a small home in the extended world format (an east-west hallway,
a room with two doors, the robot starting inside a room) is generated, and every record's
truth recomputes; a door's side is judged where the robot reaches it."""

import json

import pytest

from scenarios.corpus import generate
from scenarios.corpus import truth as T
from scenarios.corpus.records import preorder, read_jsonl
from shared.world import load_world
from tests.unit.corpus.corpus_checks import record_problems
from tests.unit.corpus.small_home import small_home, write_home


@pytest.fixture(scope="module")
def home(tmp_path_factory):
    return load_world(write_home(tmp_path_factory.mktemp("home"), small_home()))


@pytest.fixture(scope="module")
def corpus(home):
    return generate.generate_corpus(home)


def moves_of(record):
    return [
        c["text"]
        for c, m in zip(preorder(record["gold"]["chunks"]), record["gold"]["meaning"], strict=True)
        if m.get("kind") == "move"
    ]


def test_every_record_of_the_small_home_is_true(home, corpus):
    assert len(corpus.records) >= 30
    grid = T.corpus_grid(home)
    problems = {r["id"]: record_problems(r, home, grid) for r in corpus.records}
    assert {k: v for k, v in problems.items() if v} == {}
    # what could not be made true is counted, with its reason, and never written
    written = {r["id"] for r in corpus.records} | {
        d for r in corpus.records for d in r.get("duplicates", [])
    }
    assert all(rid not in written and why for rid, why in corpus.skipped)
    assert len(written) + len(corpus.skipped) == 4 * 24


def test_a_route_through_the_hallway_takes_two_doors(home, corpus):
    path = T.door_path(home, "dining_room", home.furniture_by_id("dining_table").center_m)
    assert [d.id for d in path.doors] == ["bedroom_door", "dining_door"]
    hows = [r for r in corpus.records if r["scenario"] == "mug" and r["instruction"] == "how"]
    assert hows
    for r in hows:
        walk = T.walk(
            [s for m in moves_of(r) for s in T.steps_of(m)], home, goal_room="dining_room"
        )
        assert walk.ok and walk.rooms == ("bedroom", "hallway", "dining_room"), r["text"]


def test_a_room_with_two_doors_is_entered_by_the_nearer_one(tmp_path):
    # from the kitchen the dining room is through the wide opening, not the hallway
    w = load_world(write_home(tmp_path, small_home(start=(2.5, 1.8, 0.0))))
    path = T.door_path(w, "dining_room", w.furniture_by_id("dining_table").center_m)
    assert [d.id for d in path.doors] == ["kitchen_dining"]
    assert len(w.doors_of("dining_room")) == 2


def test_starting_in_the_goal_room_there_is_no_route_into_it(home, corpus):
    glasses = [r for r in corpus.records if r["scenario"] == "glasses"]
    assert glasses
    for r in glasses:
        meanings = r["gold"]["meaning"]
        assert not any(m.get("kind") == "move" and "room" in m for m in meanings)
        if r["instruction"] == "where":
            side = next(m for m in meanings if m["kind"] == "room_side")
            assert side["side"] == "here" and "where" in side["phrase"].lower()
        else:
            types = [c["type"] for c in preorder(r["gold"]["chunks"])]
            assert "ORMRP" not in types and "IRMRP" in types


def test_furniture_words_come_from_the_world_file(home, corpus):
    keys = [r for r in corpus.records if r["scenario"] == "keys" and r["landmark"] == "goal"]
    assert keys and all("console table" in r["text"].lower() for r in keys)
    assert all(r["gold"]["chunks"] for r in keys)


def test_a_doors_side_is_judged_where_the_robot_reaches_it(tmp_path):
    # the robot stands in the hallway facing east, past the kitchen door: the door is behind
    # it on its right; turned around, walking to it, the door is on its LEFT
    start = (3.5, 3.75, 0.0)
    w = load_world(write_home(tmp_path, small_home(start=start)))
    door = w.door("kitchen_door")
    pose = T.start_pose(w)
    assert T.relative_bearing_deg(pose, *door.center) < -90  # right, seen from the start
    assert T.side_of(pose, door.center) == "behind"

    def walk(*phrases):
        steps = [s for p in phrases for s in T.steps_of(p)]
        return T.walk(steps, w, goal_room="kitchen")

    ok = walk("turn around", "take the door on the left")
    assert ok.ok and ok.rooms == ("hallway", "kitchen"), ok.reason
    assert not walk("turn around", "take the door on the right").ok
    # "the door on the right" from the start is the one ahead on the right: the dining room's
    assert walk("take the door on the right").rooms == ("hallway", "dining_room")
    corpus = generate.generate_corpus(w)
    hows = [
        r
        for r in corpus.records
        if r["scenario"] is not None
        and r["gold"]["room"] == "kitchen"
        and r["instruction"] == "how"
    ]
    assert hows
    for r in hows:
        door_moves = [m for m in moves_of(r) if "door" in m.lower() or "into" in m.lower()]
        turned = " ".join(moves_of(r)).lower()
        assert "around" in turned, r["text"]
        assert all("right" not in m.lower() for m in door_moves), r["text"]


def test_the_second_door_on_a_side_is_counted(tmp_path):
    # walking east along the hallway from its west end, the dining room's door is the
    # second door on the right (the kitchen's the first)
    w = load_world(write_home(tmp_path, small_home(start=(0.6, 3.75, 0.0))))
    steps = [s for p in ("take the second door on the right",) for s in T.steps_of(p)]
    assert steps[0].ordinal == 2
    walk = T.walk(steps, w, goal_room="dining_room")
    assert walk.ok and walk.rooms == ("hallway", "dining_room"), walk.reason
    first = T.walk(T.steps_of("take the door on the right"), w, goal_room="dining_room")
    assert first.rooms[-1] == "kitchen"


def test_the_homes_command_writes_one_corpus_per_home(tmp_path):
    src = tmp_path / "homes"
    src.mkdir()
    write_home(src, small_home(), "a.yaml")
    write_home(src, small_home(start=(2.5, 1.8, 0.0)), "b.yaml")
    out = tmp_path / "corpora"
    assert generate.main(["--homes", str(src), "--out", str(out), "--quiet"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["a.jsonl", "b.jsonl"]
    a = read_jsonl(out / "a.jsonl")
    assert a and all(json.dumps(r) for r in a)
    single = tmp_path / "one.jsonl"
    assert generate.main(["--world", str(src / "a.yaml"), "--out", str(single), "--quiet"]) == 0
    assert single.read_bytes() == (out / "a.jsonl").read_bytes()


def test_a_broken_world_file_is_an_error_not_a_traceback(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: fetch-world/1\nname: x\n", encoding="utf-8")
    assert generate.main(["--world", str(bad), "--out", str(tmp_path / "o.jsonl")]) == 1
    assert "error:" in capsys.readouterr().err
