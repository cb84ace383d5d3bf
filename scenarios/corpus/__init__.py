"""The paper's template corpus of spatial descriptions, its noisy variants, and their truth.

- ``generate``: ``python -m scenarios.corpus.generate`` writes ``fetch_corpus.jsonl`` from
  ``templates.yaml`` (deterministic; the gold chunks come from the assembled parts);
  ``--world FILE`` / ``--homes DIR`` the corpus of any home.
- ``perturb``: ``python -m scenarios.corpus.perturb`` writes ``fetch_corpus_noisy.jsonl``.
- ``truth``: what makes a description true in the world (relations in the intrinsic and
  relative frames, room regions, and the walk a route description prescribes).
- ``records``: reading the JSONL files and walking gold chunk trees.

The file formats are described in ``scenarios/corpus/README.md``.
"""
