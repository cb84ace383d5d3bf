"""The recorder: every bus sample into Rerun ``.rrd`` files, one per trial; and replay.

``python -m services.recorder`` records (see ``README.md`` here for the entity layout);
``python -m services.recorder.replay FILE.rrd`` publishes a recording's raw samples again.
"""

import os

# rerun's native code allocates with its own mimalloc, which by default keeps what it frees
# (pages only advised free, still counted in the process's memory): a burst of robots'
# files, once closed, would leave the recorder at the burst's high point for good. Set
# before rerun loads (options are read once): freed memory goes back to the system at once.
os.environ.setdefault("MIMALLOC_PURGE_DELAY", "0")
os.environ.setdefault("MIMALLOC_PURGE_DECOMMITS", "1")
