"""Reading the project's YAML and JSON input files with errors that name the file."""
from __future__ import annotations

import json
from pathlib import Path

import yaml


def read_document(path: Path, error: type[Exception], missing: str = "missing"):
    """The parsed file (YAML for .yaml/.yml, JSON for .json); `error` names the file when it
    is missing or does not parse."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise error(f"{path}: {missing}") from None
    if path.suffix == ".json":
        try:
            return json.loads(text)
        except json.JSONDecodeError as e:
            raise error(f"{path}: not valid JSON: {e}") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise error(f"{path}: not valid YAML: {e}") from None
