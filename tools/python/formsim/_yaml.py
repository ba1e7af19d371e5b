"""Python values as YAML text for formsim's loader (dict specs and --set values).

Block style, one key per line, so the loader's file:line:col points at the key. Floats are
written with repr (the shortest text that reads back to the same double), infinities as
.inf, strings double-quoted with YAML's escapes. numpy scalars and arrays become numbers and
lists. What cannot be written (a set, bytes, a key that is not a string, a lone surrogate, a
number beyond a double, a dict that contains itself, nesting past _MAX_DEPTH) raises a
TypeError or ValueError whose message starts with "formsim:", never another exception
(tests/python/test_dict_fuzz.py holds both to this).
"""

import math
import numbers
import re
import reprlib

__all__ = ["dumps", "scalar"]

# Words a plain YAML scalar may be without being read as anything but a string.
_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_./-]*\Z")
_SPECIAL = {"true", "false", "yes", "no", "on", "off", "null", "y", "n"}
# Characters a double-quoted YAML scalar cannot hold as they are: the quote and the backslash,
# C0 and C1 controls and DEL (not printable in YAML), the line and paragraph separators and
# NEL (YAML 1.1 line breaks: folded into a space), the BOM and the two non-characters. Each is
# written as an escape; everything else, outside the BMP too, stays one UTF-8 character (a
# JSON-style \\ud83d\\ude00 pair is two invalid code points to YAML).
_ESCAPE = re.compile("[\"\\\\\x00-\x1f\x7f-\x9f\u2028\u2029\ufeff\ufffe\uffff]")
_SURROGATE = re.compile("[\ud800-\udfff]")
# Deeper than this is refused here, before Python's recursion limit could be met; the loader
# refuses past 64 maps and lists with its own line:col message (docs/scenario-format.md).
_MAX_DEPTH = 100
_short = reprlib.Repr()
_short.maxstring = _short.maxother = 60


def _escape(match):
    ch = match.group()
    if ch == '"':
        return '\\"'
    if ch == "\\":
        return "\\\\"
    code = ord(ch)
    return f"\\x{code:02x}" if code <= 0xFF else f"\\u{code:04x}"


def _text(value):
    """A string as a plain scalar when it reads back as that string (the loader tells quoted
    from plain scalars: `type: "potential"` is a string where a word is expected), else quoted."""
    if _PLAIN.match(value) and value.lower() not in _SPECIAL:
        return value
    bad = _SURROGATE.search(value)
    if bad:
        # Not text: it has no UTF-8 form (Python would raise UnicodeEncodeError further on).
        raise ValueError(f"formsim: the string {_short.repr(value)} holds a lone surrogate "
                         f"(U+{ord(bad.group()):04X}), which is not a character")
    return '"' + _ESCAPE.sub(_escape, value) + '"'


def _key(k):
    if not isinstance(k, str):
        raise TypeError(f"formsim: scenario keys must be strings, found {_short.repr(k)}")
    return _text(k)


def _deeper(value, depth, seen):
    """The check on entering a map or list: its depth and whether it contains itself."""
    if depth > _MAX_DEPTH:
        raise ValueError(f"formsim: the scenario is nested more than {_MAX_DEPTH} maps and lists deep "
                         "(a scenario allows 64)")
    if id(value) in seen:
        raise ValueError("formsim: the scenario dict contains itself (a map or list inside itself)")


def _plain(value):
    """numpy scalars and arrays as Python numbers and lists."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return value.tolist()
    return value


def _number(value):
    if isinstance(value, numbers.Integral):
        try:
            return str(int(value))
        except ValueError:  # more digits than Python converts (sys.set_int_max_str_digits)
            raise ValueError(f"formsim: an integer of about {int(value).bit_length() * 3 // 10} digits is not a "
                             "scenario value") from None
    try:
        x = float(value)
    except OverflowError:  # a Fraction or int-like Real beyond a double
        raise ValueError(f"formsim: the number {_short.repr(value)} is beyond a double's range") from None
    if math.isnan(x):
        return ".nan"
    if math.isinf(x):
        return ".inf" if x > 0 else "-.inf"
    return repr(x)


def scalar(value, depth=0, seen=frozenset()):
    """One value as a YAML flow node (for --set KEY=VALUE and inside lists)."""
    value = _plain(value)
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Real):
        return _number(value)
    if isinstance(value, str):
        return _text(value)
    if isinstance(value, (list, tuple)):
        _deeper(value, depth + 1, seen)
        inner = seen | {id(value)}
        return "[" + ", ".join(scalar(v, depth + 1, inner) for v in value) + "]"
    if isinstance(value, dict):
        _deeper(value, depth + 1, seen)
        inner = seen | {id(value)}
        return "{" + ", ".join(f"{_key(k)}: {scalar(v, depth + 1, inner)}" for k, v in value.items()) + "}"
    raise TypeError(f"formsim: cannot write a {type(value).__name__} into a scenario (value {_short.repr(value)})")


def _block(value, indent, out, seen=frozenset()):
    pad = "  " * indent
    value = _plain(value)
    depth = indent + 1
    if isinstance(value, (dict, list, tuple)):
        _deeper(value, depth, seen)
        seen = seen | {id(value)}
    if isinstance(value, dict):
        for k, v in value.items():
            key = _key(k)
            v = _plain(v)
            if isinstance(v, dict) and v:
                out.append(f"{pad}{key}:")
                _block(v, indent + 1, out, seen)
            elif isinstance(v, (list, tuple)) and v and any(isinstance(_plain(x), dict) for x in v):
                out.append(f"{pad}{key}:")
                _block(v, indent + 1, out, seen)
            else:
                out.append(f"{pad}{key}: {scalar(v, depth, seen)}")
    elif isinstance(value, (list, tuple)):
        for v in value:
            v = _plain(v)
            if isinstance(v, dict) and v:
                sub = []
                _block(v, indent + 1, sub, seen)
                out.append(f"{pad}- " + sub[0].lstrip())
                out.extend(sub[1:])
            else:
                out.append(f"{pad}- {scalar(v, depth, seen)}")
    else:
        out.append(pad + scalar(value, indent, seen))


def dumps(mapping):
    """A scenario dict as YAML text."""
    if not isinstance(mapping, dict):
        raise TypeError(f"formsim: a scenario is a dict, found {type(mapping).__name__}")
    out = []
    _block(mapping, 0, out)
    return "\n".join(out) + "\n"
