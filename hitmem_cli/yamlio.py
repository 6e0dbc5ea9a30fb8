"""Reading the project's YAML files (scenes, tasks) and turning validation errors into one-line messages."""

from __future__ import annotations

import re
from pathlib import Path
from typing import TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from .errors import HitmemError

M = TypeVar("M", bound=BaseModel)


class YamlLoader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 booleans: only true/false, so ``on:`` and ``off:`` stay keys."""


YamlLoader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
YamlLoader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                                 list("tTfF"))


_LINE_BREAKS = re.compile("[\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029]")  # what str.splitlines() splits at


def one_line(text) -> str:
    """``text`` with its line breaks written as escapes (``\\n``): an error quoting a user's value stays one line."""
    return _LINE_BREAKS.sub(lambda m: repr(m.group())[1:-1], str(text))


class OneLineError(HitmemError):
    """A user error whose text is kept to one line whatever values it quotes (the scene and task errors)."""

    def __init__(self, message: str):
        super().__init__(one_line(message))


def read_yaml(path: Path, error: type[HitmemError], *, where: str | None = None):
    """Parse one YAML file; unreadable or malformed files raise ``error`` with one line naming the file."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as e:
        raise error(f"{where or path}: cannot read {path}: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise error(f"{path}: byte {e.start}: not UTF-8 text") from None
    try:
        return yaml.load(text, Loader=YamlLoader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f"line {mark.line + 1}" if mark else "yaml"
        problem = getattr(e, "problem", None) or getattr(e, "reason", None) or e
        raise error(f"{path}: {line}: malformed YAML ({one_line(problem)})") from None
    except RecursionError:  # PyYAML parses nested flow collections recursively
        raise error(f"{path}: yaml: nested too deeply") from None


def field_path(loc: tuple) -> str:
    """A pydantic error location as a field path: ('objects', 2, 'on') -> objects[2].on."""
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out.replace("in_", "in")


def validate_model(model: type[M], data, source: str, error: type[HitmemError], what: str) -> M:
    """``model`` from parsed YAML, with ``source`` recorded; the first schema problem raises ``error``."""
    if not isinstance(data, dict):
        raise error(f"{source}: top level: must be a mapping, got {type(data).__name__}")
    try:
        obj = model.model_validate(data)
    except ValidationError as e:
        err = e.errors()[0]
        raise error(one_line(f"{source}: {field_path(err['loc']) or what}: {err['msg']}")) from None
    return obj.model_copy(update={"source": source})
