"""The shared lexicon: its loader refuses broken files, and a home's names reach its items
through their kinds."""

from __future__ import annotations

from pathlib import Path

import pytest

from shared.errors import LexiconError
from shared.home_names import home_names
from shared.lexicon import DEFAULT_LEXICON, load_lexicon
from shared.world import DEFAULT_WORLD, load_world

LEX = load_lexicon()


def test_the_data_file_loads_with_every_family_the_services_read():
    for family in ("determiners", "doors", "passing", "motion_verbs", "fillers", "ordinals"):
        assert LEX.family(family), family
    assert LEX.furniture_kind("settee") == "couch"
    assert LEX.furniture_kind("tallboy") == LEX.furniture_kind("bureau") == "dresser"
    assert LEX.room_kind("lounge") == LEX.room_kind("den") == "living room"
    # "@family" references are expanded: every door word is a word of entering
    assert LEX.family("doors") <= LEX.family("entering")
    # YAML 1.1 would read these as booleans; here they are words
    assert {"on", "off"} <= LEX.family("phrase_starters")
    assert load_lexicon() is LEX  # cached
    # the phrase dictionary is the lexicon's too, longest phrase first
    assert (("behind",), "back") in LEX.furniture_relations
    lengths = [len(p) for p, _ in LEX.furniture_relations]
    assert lengths == sorted(lengths, reverse=True)
    assert (("a", "few", "steps"), 1.0, "") in LEX.distances
    assert LEX.undirected_regions["doorway"] == "front"  # "@doors"
    assert {"small", "round"} <= LEX.family("modifiers")


def test_a_missing_family_is_a_lexicon_error():
    with pytest.raises(LexiconError, match="no family 'no_such_family'"):
        LEX.family("no_such_family")


def _broken(tmp_path: Path, old: str, new: str) -> Path:
    text = DEFAULT_LEXICON.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "lexicon.yaml"
    # a kind the kinds file does not know is declared by the home itself
    kinds = "kinds:\n  seat: {has_top: false, table_like: false, height_m: 0.8}\n"
    text = text.replace("format: fetch-world/1\n", "format: fetch-world/1\n" + kinds, 1)
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("format: fetch-lexicon/1", "format: other/1", "not a fetch-lexicon/1 file"),
        ('door_picks: ["@ordinals", only]', 'door_picks: ["@no_such", only]', "@no_such"),
        (
            "shorthands: {u: you,",
            "shorthands: [u]\nx: {u: you,",
            "shorthands: missing or not a mapping",
        ),
        (
            "generic_objects: [target, object, item]",
            "generic_objects: 3",
            "generic_objects: must be",
        ),
        ("  piano: [piano]", "  piano: [piano, settee]", "'settee' is also a word of"),
        ("  sides: [left, right]", "  sides: left", "words: sides: must be a list of words"),
        ("numbers: {a: 1.0,", "numbers: {a: lots,", "numbers: a: must be a number"),
        ("ordinal_places: {first: 1,", "ordinal_places: {", "no place for first"),
        ("directions:\n  left:", "directions:\n  left: [[", "not YAML"),
        ('"just inside", "just in"], metres: 1.0}', '"just in"], metres: far}', "entry 1: needs"),
        ("{reference: WALL, words:", "{refers: WALL, words:", "region_references: entry 1"),
        (
            "undirected_regions: {side: side,",
            'undirected_regions: {"@nope": x, side: side,',
            "no family '@nope'",
        ),
        ("frame_cues:\n  relative: [", "frame_cues:\n  relative: 3\n  x: [", "frame_cues: rel"),
    ],
)
def test_a_broken_file_is_refused_naming_what_is_wrong(tmp_path, old, new, message):
    with pytest.raises(LexiconError, match="lexicon.yaml") as err:
        load_lexicon(_broken(tmp_path, old, new))
    assert message in str(err.value)


def test_a_missing_file_is_a_lexicon_error(tmp_path):
    with pytest.raises(LexiconError, match="cannot be read"):
        load_lexicon(tmp_path / "absent.yaml")


def test_synonyms_reach_the_paper_home_through_kinds():
    home = home_names(load_world())
    assert home.furniture[("settee",)] == "couch"
    assert home.furniture[("telly", "stand")] == "tv stand"
    assert home.furniture[("telly",)] == "television"
    assert home.furniture[("tallboy",)] == home.furniture[("bureau",)] == "dresser"
    assert home.furniture[("bedside", "cabinet")] == "nightstand"  # both nightstands
    assert home.furniture[("hall", "table")] == "console table"  # the sofa table
    assert home.rooms[("lounge",)] == home.rooms[("sitting", "room")] == "living_room"
    assert home.rooms[("landing",)] == "hallway"
    assert home.rooms[("master", "bedroom")] == "bedroom"
    assert ("fridge",) not in home.furniture  # this home has none
    assert "kitchen" in home.missing_rooms and "lounge" not in home.missing_rooms


def _world(tmp_path: Path, old: str, new: str):
    text = DEFAULT_WORLD.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "home.yaml"
    # a kind the kinds file does not know is declared by the home itself
    kinds = "kinds:\n  seat: {has_top: false, table_like: false, height_m: 0.8}\n"
    text = text.replace("format: fetch-world/1\n", "format: fetch-world/1\n" + kinds, 1)
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return load_world(path)


def test_a_synonym_maps_to_the_name_the_world_file_gives(tmp_path):
    # the world calls its couch only "sofa", of a kind the lexicon does not know
    world = _world(
        tmp_path, "category: couch\n    names: [couch, sofa]", "category: seat\n    names: [sofa]"
    )
    home = home_names(world)
    assert home.furniture[("settee",)] == home.furniture[("divan",)] == "sofa"
    assert ("couch",) in home.furniture and home.furniture[("couch",)] == "sofa"


def test_a_world_name_wins_over_a_synonym(tmp_path):
    # a home whose world file calls its bedroom "the den": "den" is that room, not the lounge
    world = _world(tmp_path, "names: [bedroom, bed room]", "names: [bedroom, bed room, study]")
    home = home_names(world)
    assert home.rooms[("study",)] == "bedroom"
    assert home.rooms[("office",)] == "bedroom"  # a synonym of the kind its name belongs to
    assert "study" not in home.missing_rooms and "office" not in home.missing_rooms
