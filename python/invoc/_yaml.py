"""Problem dicts as block YAML text, for the problem-file loader (dsl::ParseProblem).

Block style (one key per line) so that an invoc.InputError's line and column point at the key
that is wrong in Problem.yaml. Strings are double-quoted (JSON escapes are YAML escapes), numbers
are written exactly (repr), lists of scalars in flow style, numpy arrays and scalars as lists and
Python numbers.
"""

import json
import math
import re

_PLAIN_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")


def _plain(value):
    """numpy arrays and scalars as Python lists and numbers (without importing numpy)."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return value.tolist()
    return value


def _scalar(value):
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    raise TypeError(f"problem dict: cannot write {type(value).__name__} value {value!r} as YAML")


def _key(key):
    if not isinstance(key, str):
        raise TypeError(f"problem dict: keys must be strings, not {key!r}")
    return key if _PLAIN_KEY.match(key) else json.dumps(key, ensure_ascii=False)


def _is_scalar(value):
    return not isinstance(value, (dict, list, tuple))


def _lines(value, indent):
    pad = "  " * indent
    out = []
    if isinstance(value, dict):
        for k, v in value.items():
            v = _plain(v)
            if isinstance(v, dict) and v:
                out.append(f"{pad}{_key(k)}:")
                out.extend(_lines(v, indent + 1))
            elif isinstance(v, (list, tuple)) and v and not all(_is_scalar(_plain(x)) for x in v):
                out.append(f"{pad}{_key(k)}:")
                out.extend(_lines(list(v), indent + 1))
            else:
                out.append(f"{pad}{_key(k)}: {_inline(v)}")
    else:  # a list with a map or a list among its items
        for item in value:
            item = _plain(item)
            if isinstance(item, dict) and item:
                sub = _lines(item, indent + 1)
                out.append(f"{pad}- {sub[0].lstrip()}")
                out.extend(sub[1:])
            elif isinstance(item, (list, tuple)) and item and not all(_is_scalar(_plain(x)) for x in item):
                out.append(f"{pad}-")
                out.extend(_lines(list(item), indent + 1))
            else:
                out.append(f"{pad}- {_inline(item)}")
    return out


def _inline(value):
    value = _plain(value)
    if isinstance(value, dict):
        return "{}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_inline(x) for x in value) + "]"
    return _scalar(value)


def dump(problem):
    """The YAML text of a problem dict (keys as in docs/dsl.md)."""
    if not isinstance(problem, dict):
        raise TypeError("a problem must be a dict of problem-file keys")
    return "\n".join(_lines(problem, 0)) + "\n"
