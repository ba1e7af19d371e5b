"""Python values as YAML text for formsim's loader (dict specs and --set values).

Block style, one key per line, so the loader's file:line:col points at the key. Floats are
written with repr (the shortest text that reads back to the same double), infinities as
.inf, strings double-quoted (JSON quoting is valid YAML). numpy scalars and arrays become
numbers and lists.
"""

import json
import math
import numbers
import re

__all__ = ["dumps", "scalar"]

# Words a plain YAML scalar may be without being read as anything but a string.
_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_./-]*\Z")
_SPECIAL = {"true", "false", "yes", "no", "on", "off", "null", "y", "n"}


def _text(value):
    """A string as a plain scalar when it reads back as that string (the loader tells quoted
    from plain scalars: `type: "potential"` is a string where a word is expected), else quoted."""
    if _PLAIN.match(value) and value.lower() not in _SPECIAL:
        return value
    # ensure_ascii=False: a character outside the BMP stays one UTF-8 character; escaped, it
    # became a surrogate pair (\\ud83d\\ude00), which YAML reads as two invalid code points.
    return json.dumps(value, ensure_ascii=False)


def _plain(value):
    """numpy scalars and arrays as Python numbers and lists."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return value.tolist()
    return value


def scalar(value):
    """One value as a YAML flow node (for --set KEY=VALUE and inside lists)."""
    value = _plain(value)
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            return ".nan"
        if math.isinf(x):
            return ".inf" if x > 0 else "-.inf"
        return repr(x)
    if isinstance(value, str):
        return _text(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(scalar(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_text(str(k))}: {scalar(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"formsim: cannot write a {type(value).__name__} into a scenario (value {value!r})")


def _block(value, indent, out):
    pad = "  " * indent
    value = _plain(value)
    if isinstance(value, dict):
        for k, v in value.items():
            if not isinstance(k, str):
                raise TypeError(f"formsim: scenario keys must be strings, found {k!r}")
            v = _plain(v)
            if isinstance(v, dict) and v:
                out.append(f"{pad}{_text(k)}:")
                _block(v, indent + 1, out)
            elif isinstance(v, (list, tuple)) and v and any(isinstance(_plain(x), dict) for x in v):
                out.append(f"{pad}{_text(k)}:")
                _block(v, indent + 1, out)
            else:
                out.append(f"{pad}{_text(k)}: {scalar(v)}")
    elif isinstance(value, (list, tuple)):
        for v in value:
            v = _plain(v)
            if isinstance(v, dict) and v:
                sub = []
                _block(v, indent + 1, sub)
                out.append(f"{pad}- " + sub[0].lstrip())
                out.extend(sub[1:])
            else:
                out.append(f"{pad}- {scalar(v)}")
    else:
        out.append(pad + scalar(value))


def dumps(mapping):
    """A scenario dict as YAML text."""
    if not isinstance(mapping, dict):
        raise TypeError(f"formsim: a scenario is a dict, found {type(mapping).__name__}")
    out = []
    _block(mapping, 0, out)
    return "\n".join(out) + "\n"
