"""Reading the project's YAML data files (worlds, furniture kinds, the graph) with one error
path: a file that cannot be read or is not YAML becomes the caller's own error type."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml


def read_yaml(path: Path, refuse: Callable[[str], Exception]) -> Any:
    """The parsed content of ``path``; ``refuse(reason)`` is raised when it cannot be read
    ("cannot read: ...") or is not valid YAML ("not valid YAML: ...")."""
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise refuse(f"cannot read: {exc}") from None
    except yaml.YAMLError as exc:
        raise refuse(f"not valid YAML: {exc}") from None
