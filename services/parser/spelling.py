"""Spelling: the words the rules know and the spatial word a mild misspelling is meant for.

``Spelling(names).correct("behinnd")`` is "behind": one edit (a letter typed twice, two
letters swapped, a neighbouring key, a letter dropped or added), never of the first letter;
the known words (the lexicon's families and every word of the world's names) are never
corrected. ``compound`` splits run-together words ("infront", "livingroom"). A word heard
for one that sounds alike (``sounds_like``) is that word where it makes a name of the home
with the word after it ("the guessed room": the guest room; "the knight stand").
"""

from __future__ import annotations

import re
from functools import lru_cache

from services.parser import vocabulary as V


class Spelling:
    """The words the rules know (never corrected) and the spatial words a misspelling may be
    corrected to: every word of the world's names and the closed-class words that matter."""

    def __init__(self, names: V.Names) -> None:
        name_words = {
            w for tab in (names.rooms, names.furniture, names.objects) for key in tab for w in key
        }
        spatial = (
            V.PHRASE_STARTERS
            | V.DIRECTION_WORDS
            | V.ROOM_REGION_WORDS
            | V.MOTION_VERBS
            | V.RELATION_WORDS
            | V.SUPPORT_PREPOSITIONS
            | V.SPELLING_TARGETS
        )
        inflected = {v + end for v in V.MOTION_VERBS for end in ("s", "es", "d", "ed", "ing")}
        self.known = (
            name_words
            | spatial
            | inflected
            | V.COMMON_WORDS
            | V.DETERMINERS
            | V.COPULAS
            | V.FIND_VERBS
            | V.FILLERS
            | V.SUBJECTS
            | V.AUXILIARIES
            | set(V.CONTINUERS)
            | V.CLAUSE_CONJUNCTIONS
            | V.SUBORDINATORS
            | {w for marker in V.REPAIR_MARKERS for w in marker}
        )
        self.run_together = {
            "".join(key): key
            for tab in (names.rooms, names.furniture, names.objects)
            for key in tab
            if len(key) == 2
        }
        two_word = {key for tab in (names.rooms, names.furniture, names.objects) for key in tab}
        # a name's word heard or typed as two ("bed side table", "work top"): the two words
        # it splits into, both words the rules know, to the word itself
        self.split_apart = {
            (w[:k], w[k:]): w
            for w in name_words
            if w.isalpha()
            for k in range(3, len(w) - 2)
            if w[:k] in self.known and w[k:] in self.known and (w[:k], w[k:]) not in two_word
        }
        # ("sound of a name's first word", the name's next word) -> that first word
        self.heard_as = {
            (sounds_like(key[0]), key[1]): key[0]
            for tab in (names.rooms, names.furniture, names.objects)
            for key in tab
            if len(key) >= 2 and key[0].isalpha()
        }
        self.name_words = name_words
        self.last_name_words = {  # "mug", "case": the word a name ends with
            key[-1] for tab in (names.objects,) for key in tab if len(key[-1]) >= 3
        }
        self.targets: dict[str, list[str]] = {}
        for w in sorted(name_words | spatial):
            if len(w) >= 4 and w.isalpha():
                self.targets.setdefault(w[0], []).append(w)

    def correct(self, word: str) -> str:
        """The spatial word ``word`` misspells by one edit, or ``word`` itself."""
        if len(word) < 4 or not word.isalpha() or word in self.known:
            return word
        cands = [k for k in self.targets.get(word[0], ()) if _near(word, k)]
        if not cands:
            return word
        return min(cands, key=lambda k: (_edit_rank(word, k), k))

    def respell_heard(self, toks: list) -> list:
        """The tokens, each word (in place) the name's word it was heard for (``heard``)."""
        for k, t in enumerate(toks[:-1]):
            if not t.punct:
                t.norm = self.heard(t.norm, toks[k + 1].norm)
        return toks

    def heard(self, word: str, nxt: str) -> str:
        """The name's word ``word`` was heard for, before ``nxt`` ("guessed" before "room" in
        a home with a guest room), or ``word`` itself."""
        if not word.isalpha() or word in self.name_words or len(word) < 3:
            return word
        return self.heard_as.get((sounds_like(word), nxt), word)


_SOUNDS = (
    ("kn", "n"),
    ("wr", "r"),
    ("gh", ""),
    ("ph", "f"),
    ("ck", "k"),
    ("sh", "x"),
    ("ch", "x"),
    ("th", "0"),
    ("wh", "w"),
    ("dg", "j"),
)


@lru_cache(maxsize=8192)
def sounds_like(word: str) -> str:
    """A rough key of how a word sounds (after Metaphone): silent letters dropped, letters
    of one sound merged, vowels after the first letter dropped, repeats merged. "guessed"
    and "guest", "knight" and "night", "sighed" and "side" share a key."""
    w = word.lower()
    for a, b in _SOUNDS:
        w = w.replace(a, b)
    w = re.sub(r"c(?=[eiy])", "s", w)
    w = re.sub(r"g(?=[eiy])", "j", w)
    for a, b in (("c", "k"), ("q", "k"), ("g", "k"), ("z", "s"), ("d", "t"), ("v", "f")):
        w = w.replace(a, b)
    if not w:
        return ""
    head = "a" if w[0] in "aeiouy" else w[0]
    tail = re.sub(r"[aeiouyhw]", "", w[1:])
    return re.sub(r"(.)\1+", r"\1", head + tail)


_LEXICONS: dict[int, tuple[V.Names, Spelling]] = {}


def lexicon(names: V.Names) -> Spelling:
    got = _LEXICONS.get(id(names))
    if got is None or got[0] is not names:
        got = (names, Spelling(names))
        if len(_LEXICONS) > 16:
            _LEXICONS.clear()
        _LEXICONS[id(names)] = got
    return got[1]


def _near(word: str, key: str) -> bool:
    """A mild misspelling: one edit, never of the first letter; a word of four letters
    only by swapping two letters ("lfet"), as one changed letter makes another word."""
    if word[0] != key[0] or min(len(word), len(key)) < 4:
        return False
    if max(len(word), len(key)) <= 4:
        return len(word) == len(key) and _swap1(word, key)
    return _edit1(word, key)


def _edit_rank(word: str, key: str) -> int:
    """How likely a slip the edit is: a letter typed twice ("besside"), two letters swapped
    ("behnid") or a neighbouring key hit ("tabke"), a letter dropped ("frnt"), a letter
    added or changed."""
    if len(word) == len(key) + 1:
        doubled = any(
            word[i] == word[i + 1] and word[:i] + word[i + 1 :] == key for i in range(len(word) - 1)
        )
        return 0 if doubled else 3
    if len(word) == len(key):
        if _swap1(word, key):
            return 1
        i = next(i for i in range(len(word)) if word[i] != key[i])
        return 1 if _neighbours(word[i], key[i]) else 3
    return 2


_KEYS = {
    c: (r, x + 0.25 * r + (0.25 if r == 2 else 0))
    for r, row in enumerate(("qwertyuiop", "asdfghjkl", "zxcvbnm"))
    for x, c in enumerate(row)
}


def _neighbours(a: str, b: str) -> bool:
    """Adjacent keys of a QWERTY keyboard."""
    if a not in _KEYS or b not in _KEYS:
        return False
    (ra, xa), (rb, xb) = _KEYS[a], _KEYS[b]
    return abs(ra - rb) <= 1 and abs(xa - xb) <= 1.0


def _swap1(a: str, b: str) -> bool:
    diffs = [i for i in range(len(a)) if a[i] != b[i]]
    return (
        len(diffs) == 2
        and diffs[1] == diffs[0] + 1
        and a[diffs[0]] == b[diffs[1]]
        and a[diffs[1]] == b[diffs[0]]
    )


def _edit1(a: str, b: str) -> bool:
    if a == b:
        return True
    if len(a) == len(b):
        diffs = [i for i in range(len(a)) if a[i] != b[i]]
        return len(diffs) == 1 or _swap1(a, b)
    if len(a) > len(b):
        a, b = b, a
    return len(b) - len(a) == 1 and any(a == b[:i] + b[i + 1 :] for i in range(len(b)))


def compound(word: str, lex: Spelling) -> tuple[str, ...] | None:
    """'infront' -> ('in', 'front'), 'infornt' -> ('in', 'front'), 'nextto' -> ...;
    a two-word name run together: 'livingroom' -> ('living', 'room')."""
    if word in lex.known or len(word) < 5:
        return None
    if word in lex.run_together:
        return lex.run_together[word]
    for head in V.COMPOUND_HEADS:
        if word.startswith(head):
            tail = word[len(head) :]
            fixed = tail if len(tail) < 4 else lex.correct(tail)
            if fixed in V.COMPOUND_TAILS:
                return head, fixed
    return None


# --- noise -----------------------------------------------------------------------------------
