"""Reading YAML files with errors that name the file instead of tracebacks."""
from __future__ import annotations

from pathlib import Path

import yaml

from swimmer_ros.errors import SwimmerError


def load_yaml(path: str | Path, what: str, error: type[SwimmerError]) -> object:
    """Parse ``path``; an unreadable file or invalid YAML raises ``error("<what> <path>: ...")``."""
    try:
        return yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except OSError as exc:
        raise error(f"{what} {path}: cannot read: {exc.strerror}") from None
    except yaml.YAMLError as exc:
        raise error(f"{what} {path}: not valid YAML: {exc}") from None
