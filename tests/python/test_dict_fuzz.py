"""formsim.load(dict) with hostile dicts: a seeded property test (issue 26, docs/security.md).

The dict loader is Python (formsim._yaml.dumps writes the dict as YAML text) in front of the
C++ loader (_formsim._load_string), so it cannot be driven by the C++ fuzzers in tests/fuzz.
A fixed-seed generator builds a few thousand dicts instead: hostile values anywhere (deep
nesting up to and past the loader's 64 limit, NUL, control bytes, lone surrogates, characters
outside the BMP, YAML-special strings, keys that are not strings, huge ints, nan/inf, bytes,
tuples, sets, very long strings, cycles) and mutations of a valid scenario. For every one:
  - formsim.load either returns a Spec, or raises the loader's ScenarioError (a ValueError
    whose text is the CLI's message without its "formsim: ", so it starts with the name the
    dict stands under: "<dict>:LINE:COL: key: ...", docs/python.md), or raises a ValueError or
    TypeError whose message starts with "formsim" (the writer's); never another exception
    type, never a crash of the interpreter;
  - a dict that loads gives the same resolved scenario as its YAML text written to a file
    and loaded with formsim.load(path), and a string it holds reads back as that string
    (the scenario's name is compared: the writer round-trips).
"""
import copy
import fractions
import math
import os
import random
import reprlib
import sys

import formsim
from formsim import _yaml

SHORT = reprlib.Repr()  # a case in a message: bounded, and safe for deep or cyclic dicts
SHORT.maxstring = SHORT.maxother = 200
SEED = 20261222
CASES = 3000

VALID = {
    "name": "fuzz",
    "robots": {"count": 3, "start": [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 2.0, 0.0]]},
    "formation": {"shape": "line", "spacing": 1.0},
    "controller": {"type": "potential", "k_vl": 0.2},
    "leader": {"position": [1, 0]},
    "sim": {"dt": 0.05, "duration": 1},
    "output": {"trajectory_every": 1},
}

YAML_SPECIAL = [
    "", " ", "---", "...", "--- a", "*a", "&a", "&a x", "!!python/object", "!!python/object/apply:os.system",
    "!!binary", "!tag", "? ", "? a", "- ", "-", ": ", "a: b", "#", "# c", "a #b", "%YAML 1.2", "%TAG ! x", "@",
    "`", "|", ">", "|-\n x", "'", "''", '"', "\\", "\\0", "{", "}", "[", "]", ",", "<<", "=", "~", "null", "Null",
    "NULL", "true", "True", "yes", "No", "on", "OFF", "y", "n", ".inf", "-.inf", ".nan", "nan", "inf", "0x10",
    "0o7", "1e3", "1_000", "+1", "-0", "12:30", "2026-12-22", "\t", "\r\n", "\n", "a\nb", " a", "a ",
]
ODD_CHARS = ["\0", "\x01", "\x07", "\x08", "\x1b", "\x1b[2J", "\x1b]0;t\x07", "\x7f", "\x85", "\x9b", "\xa0",
             "\u2028", "\u2029", "\ufeff", "\ufffe", "\uffff", "\ud800", "\udfff", "\ud83d", "\U0001F600",
             "\U0010FFFF", "é", "ß", "中", "\u200b", "\\", '"', "'", "\t"]


def hostile_string(rng):
    r = rng.random()
    if r < 0.35:
        return rng.choice(YAML_SPECIAL)
    if r < 0.45:
        return rng.choice(YAML_SPECIAL) * rng.randint(1, 3) + rng.choice(ODD_CHARS)
    if r < 0.5:
        return "x" * rng.choice([1000, 70000, 300000]) + rng.choice(["", "\0", "\U0001F600"])
    parts = [rng.choice(ODD_CHARS + ["a", "b", " ", "robot", ":", "#", "-"]) for _ in range(rng.randint(1, 8))]
    return "".join(parts)


def hostile_scalar(rng):
    r = rng.randrange(14)
    if r == 0:
        return None
    if r == 1:
        return rng.random() < 0.5
    if r == 2:
        return rng.choice([0, 1, -1, 3, 2**31, 2**63, -2**63 - 1, 2**64, 10**30, -10**300, 10**5000])
    if r == 3:
        return rng.choice([math.nan, math.inf, -math.inf, 1e300, -1e300, 5e-324, -0.0, 0.1, 1e-300, 3.0])
    if r == 4:
        return rng.choice([b"", b"abc", b"\0\xff", bytearray(b"x")])
    if r == 5:
        return rng.choice([set(), {1, 2}, frozenset({"a"})])
    if r == 6:
        return rng.choice([fractions.Fraction(1, 3), fractions.Fraction(10**400), complex(1, 2), object(), len])
    return hostile_string(rng)


def hostile_key(rng):
    r = rng.random()
    if r < 0.15:
        return rng.choice([1, 0, -1, 1.5, None, True, False, (1, 2), 10**40, math.nan, b"name", frozenset()])
    if r < 0.35:
        return rng.choice(list(VALID)) + rng.choice(["", " ", "\0", ".x", "\U0001F600"])
    return hostile_string(rng)


def nested(rng, depth):
    """A list or dict nested `depth` deep, with a hostile leaf."""
    node = hostile_scalar(rng) if rng.random() < 0.5 else 1.0
    for _ in range(depth):
        node = [node] if rng.random() < 0.5 else {"k": node}
    return node


def hostile_value(rng, depth=0):
    r = rng.random()
    if r < 0.55 or depth > 3:
        return hostile_scalar(rng)
    if r < 0.65:
        return nested(rng, rng.choice([1, 5, 30, 62, 63, 64, 65, 66, 100, 500, 5000]))
    if r < 0.8:
        return [hostile_value(rng, depth + 1) for _ in range(rng.randint(0, 4))]
    if r < 0.85:
        return tuple(hostile_value(rng, depth + 1) for _ in range(rng.randint(0, 3)))
    return {hostile_key(rng): hostile_value(rng, depth + 1) for _ in range(rng.randint(0, 4))}


def paths(node, prefix=()):
    """Every (path, container) below node: the places a mutation can go."""
    out = [prefix]
    if len(prefix) > 8:  # a deep value from an earlier mutation: mutate near the top only
        return out
    if isinstance(node, dict):
        for k, v in node.items():
            out += paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += paths(v, prefix + (i,))
    return out


def mutated(rng):
    d = copy.deepcopy(VALID)
    for _ in range(rng.randint(1, 3)):
        where = rng.choice(paths(d))
        parent, last = d, None
        for step in where[:-1]:
            parent = parent[step]
        if not where:
            d[hostile_key(rng)] = hostile_value(rng)
            continue
        last = where[-1]
        r = rng.random()
        if r < 0.6:
            parent[last] = hostile_value(rng)
        elif r < 0.75 and isinstance(parent, dict):
            del parent[last]
        elif r < 0.9 and isinstance(parent, dict):
            parent[hostile_key(rng)] = parent.pop(last)
        elif isinstance(parent[last], dict):
            parent[last][hostile_key(rng)] = hostile_value(rng)
        elif isinstance(parent[last], list):
            parent[last].append(hostile_value(rng))
    return d


def case(rng, i):
    r = rng.random()
    if r < 0.6:
        return mutated(rng)
    if r < 0.7:  # the name alone: strings the loader accepts, which must read back as written
        d = copy.deepcopy(VALID)
        d["name"] = hostile_string(rng)
        return d
    if r < 0.75:
        d = copy.deepcopy(VALID)
        d["output"]["self"] = d  # a cycle
        return d
    if r < 0.8:
        v = hostile_value(rng)  # not a dict at all, mostly; a str or bytes would name a file
        return [v] if isinstance(v, (str, bytes, bytearray)) else v
    return {hostile_key(rng): hostile_value(rng) for _ in range(rng.randint(0, 6))}


def load_checked(d, tmp_path, i):
    """formsim.load(d) under the properties of the module docstring."""
    try:
        spec = formsim.load(d)
    except formsim.ScenarioError as e:
        message = str(e)
        assert message.startswith("<dict>:") and e.file == "<dict>", f"case {i}: a ScenarioError not at the dict: {message[:300]!r}"
        return None
    except (ValueError, TypeError) as e:
        message = str(e)
        assert message.startswith("formsim"), f"case {i}: {type(e).__name__} without formsim's prefix: {message[:300]!r}"
        return None
    except BaseException as e:  # noqa: B902 - the property is that nothing else comes out
        raise AssertionError(f"case {i}: load raised {type(e).__name__}: {str(e)[:300]!r} for {SHORT.repr(d)}") from e
    text = _yaml.dumps(d)
    path = os.path.join(tmp_path, "case.yaml")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    from_file = formsim.load(path)
    assert spec._resolved_yaml() == from_file._resolved_yaml(), f"case {i}: the dict and its file differ:\n{text[:500]}"
    if isinstance(d.get("name"), str):
        assert spec.name == d["name"], f"case {i}: the name {d['name']!r} read back as {spec.name!r}"
    return spec


def test_hostile_dicts_load_or_raise_a_formsim_error(tmp_path):
    rng = random.Random(SEED)
    loaded = refused = 0
    for i in range(CASES):
        d = case(rng, i)
        if load_checked(d, str(tmp_path), i) is None:
            refused += 1
        else:
            loaded += 1
    # The generator must reach both sides, or the property says little.
    assert loaded >= 100 and refused >= 1000, (loaded, refused)


def test_nesting_at_and_past_the_limit(tmp_path):
    """Deep nesting under robots.start and at the top: a formsim message, not RecursionError."""
    for depth in (60, 63, 64, 65, 70, 1000, sys.getrecursionlimit() + 10, 100000):
        for leaf_holder in ("robots", "extra"):
            d = copy.deepcopy(VALID)
            node = 0.0
            for _ in range(depth):
                node = [node]
            if leaf_holder == "robots":
                d["robots"]["start"] = node
            else:
                d["extra"] = node
            load_checked(d, str(tmp_path), f"depth {depth} in {leaf_holder}")


def test_valid_strings_round_trip(tmp_path):
    """Names the loader must keep exactly as given: outside the BMP, YAML words, quotes."""
    for name in ["\U0001F600 swarm", "---", "*a", "&a", "!!python/object", "? x", "yes", "null", "~", "a: b",
                 "# not a comment", "é中", "del\x7fhere", "nel\x85", "\u2028", "'quoted'", '"dq"', "back\\slash", "tab\there", ".inf", "0x10", "1e3"]:
        d = copy.deepcopy(VALID)
        d["name"] = name
        spec = load_checked(d, str(tmp_path), name)
        assert spec is not None and spec.name == name, name
