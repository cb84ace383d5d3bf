"""The chunker's scores on the three evaluation sets meet their bars (corpus F1 at least
0.97, the paper's examples exact, and the noisy variant at least 0.85: its noise, typos at
any letter, missing spaces and misheard words, is not modelled on the spelling corrector,
and a chunker that loses more than about one chunk in seven to it is not usable), texts and
withheld texts alike. The rules were written with these sets in view: the bars guard against
regressions; generalisation is tested with sentences of our own elsewhere."""

import pytest

from scenarios.corpus.records import CORPUS, NOISY, PAPER, read_jsonl
from services.parser.evaluation import Figures, evaluate_set
from services.parser.vocabulary import Names
from shared.world import load_world

NAMES = Names.from_world(load_world())


@pytest.mark.parametrize(
    "path,bar", [(CORPUS, 0.97), (NOISY, 0.85), (PAPER, 1.0)], ids=["corpus", "noisy", "paper"]
)
@pytest.mark.parametrize("withheld", [False, True], ids=["text", "withheld"])
def test_chunk_f1_meets_the_bar(path, bar, withheld):
    fig = Figures.of(evaluate_set(read_jsonl(path), NAMES, withheld))
    assert fig.records > 0 and fig.f1 >= bar, fig
