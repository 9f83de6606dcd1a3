"""Settings dataclasses as the one source of a command's options: tyro makes the command line from
a dataclass (field names, types, defaults and docstrings), and `to_argv` turns an instance back
into the arguments that give it, so a policy's `reproduce` line is derived, never hand-built.

A field may carry its flag name with `Annotated[T, tyro.conf.arg(name=...)]` (e.g. `--envs` for
`num_envs`); tyro and `to_argv` both read it.
"""

from __future__ import annotations

import json
import shlex
from dataclasses import fields
from pathlib import Path
from typing import Any, get_type_hints


def flag_names(cls: type) -> dict[str, str]:
    """Field name -> its command-line flag (without --), as tyro spells it."""
    hints = get_type_hints(cls, include_extras=True)
    out = {}
    for f in fields(cls):
        name = f.name.replace("_", "-")
        for meta in getattr(hints[f.name], "__metadata__", ()):
            if isinstance(getattr(meta, "name", None), str):
                name = meta.name
        out[f.name] = name
    return out


def _value_args(value: Any) -> list[str]:
    if value is None:
        return ["None"]
    if isinstance(value, (tuple, list)):
        return [str(v) for v in value]
    if isinstance(value, dict):
        return [str(x) for k, v in value.items() for x in (k, float(v))]
    if isinstance(value, Path):
        return [str(value)]
    return [str(value)]


def to_argv(obj: Any, base: Any, positional: tuple[str, ...] = (), ignore: tuple[str, ...] = ()) -> list[str]:
    """The arguments that make `obj` from `base` (an instance of the same class holding the
    defaults): the positional fields' values, then a flag for every other field that differs,
    except the `ignore`d ones (bookkeeping such as where a run writes, which changes no result)."""
    names = flag_names(type(obj))
    out = [str(getattr(obj, p)) for p in positional]
    for f in fields(obj):
        if f.name in positional or f.name in ignore:
            continue
        value = getattr(obj, f.name)
        if value == getattr(base, f.name):
            continue
        flag = names[f.name]
        if isinstance(value, bool):
            out.append(f"--{flag}" if value else f"--no-{flag}")
        else:
            out += [f"--{flag}", *_value_args(value)]
    return out


def command_line(prefix: str, argv: list[str]) -> str:
    """`prefix` followed by the arguments, each quoted for a POSIX shell where it needs it."""
    return prefix + (" " + shlex.join(argv) if argv else "")


def json_object(text: str, flag: str) -> dict[str, Any]:
    """A JSON object given on the command line as `flag`; ValueError with one line otherwise."""
    try:
        value = json.loads(text)
    except json.JSONDecodeError as err:
        raise ValueError(f"{flag} is not valid JSON: {err}") from None
    if not isinstance(value, dict):
        raise ValueError(f"{flag} must be a JSON object")
    return value
