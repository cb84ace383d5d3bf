"""Verified mode's last looks, in a generated home (seed 6) whose template descriptions are
a development set: a robot that has tried every top it saw looks round the rest of the room
before it gives up, and an object it saw on the way but stands too close to at the end is
brought into view by stepping back."""

from __future__ import annotations

from pathlib import Path

from services.experiment.inprocess import run_local
from shared.world import load_world

HOMES = Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "heldout" / "generated6"


def test_every_top_tried_the_robot_looks_round_the_rest_of_the_room():
    # the book lies on a side table in the study's far corner, behind an armchair: the
    # words fit nothing seen from the door, and the desk and bookcase do not hold it
    world = load_world(HOMES / "home_6_3.yaml")
    text = "The book is in the office behind the robot, to the right side."
    trial = run_local(world, "book", text, "verified", asked="book")
    assert trial.success, trial.message
    assert trial.target_furniture == "study_side_table"


def test_an_object_seen_too_close_is_brought_into_view():
    # the remote lies at the bed's foot; the robot sees it while coming round the bed and
    # ends nearer than its sensor sees down to
    world = load_world(HOMES / "home_6_2.yaml")
    text = (
        "Turn around, take the door on the right. Take a left, go forward a few steps, "
        "and you'll see the remote on the bed."
    )
    trial = run_local(world, "remote", text, "verified", asked="remote")
    assert trial.success, trial.message


BUNGALOW = load_world(Path(__file__).resolve().parents[3] / "scenarios" / "homes" / "bungalow.yaml")


def test_paper_mode_told_off_an_item_by_what_lies_on_it_goes_on_to_the_other():
    # the nightstand nearer the bedroom door holds the lamp; the glasses are on the other
    said = "in the bedroom, the glasses are on the bedside table nearest the door"
    trial = run_local(BUNGALOW, "glasses", said, "paper")
    assert not trial.success and trial.target_furniture == "nightstand_south"
    trial = run_local(BUNGALOW, "glasses", said + ", not the one with the lamp on it", "paper")
    assert trial.success and trial.target_furniture == "nightstand_north"
