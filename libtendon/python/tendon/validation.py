"""Reading YAML/JSON documents and checking their values: the one set of
rules design files and sweep files share.

:func:`read_document` turns a file into plain data (a key given twice is an
error, in YAML as in JSON); a :class:`Reader` then reads each value as the
type it must be. Numbers may be written as expressions such as ``10/sqrt(2)``
(arithmetic, ``sqrt``, ``sin``, ``cos``, ``tan``, ``pi``). Every problem is a
:class:`~tendon.errors.TendonError` of one line naming the file, the key and
what is wrong (``FILE: key 'limits.s_max[1]': -1 must be > 0 ...``), status
``INVALID_ARGUMENT`` unless the caller gives another.
"""

from __future__ import annotations

import ast
import difflib
import json
import math
import operator
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np
import yaml

from .errors import Status, TendonError

#: Angle units of the files, as the factor to radians.
ANGLE_UNITS = {"deg": math.pi / 180.0, "rad": 1.0}
_FUNCS = {"sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan}
_CONSTS = {"pi": math.pi}
_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
        ast.Div: operator.truediv, ast.Pow: operator.pow}

#: Longest expression accepted: the parser recurses, so a very long one (say
#: 100 000 characters of "----1") would exhaust the memory instead of failing
#: in one line.
MAX_EXPRESSION = 200


def short(x: Any, limit: int = 60) -> str:
    """repr of x, cut to `limit` characters so an error stays one short line."""
    text = repr(x)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def is_integer(x: Any) -> bool:
    """Whether x is an integer of the file (YAML's true/false are not)."""
    return isinstance(x, int) and not isinstance(x, bool)


def alternatives(options: Sequence[str]) -> str:
    """``'a', 'b' or 'c'``: the choices a message offers."""
    quoted = [f"'{o}'" for o in options]
    return quoted[0] if len(quoted) == 1 else f"{', '.join(quoted[:-1])} or {quoted[-1]}"


# ---------------------------------------------------------------- documents

class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that rejects a key given twice in one mapping (PyYAML
    silently keeps the last one, hiding typos such as two `limits:`)."""


def _construct_unique(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    seen = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            duplicate = key in seen
        except TypeError:  # unhashable key: let the default constructor report it
            break
        if duplicate:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {short(key)}", key_node.start_mark)
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_unique)


class _DuplicateJSONKey(ValueError):
    pass


def _unique_json_object(pairs: list) -> dict:
    """json object_pairs_hook: a key given twice is an error, as in YAML."""
    out: dict = {}
    for k, v in pairs:
        if k in out:
            raise _DuplicateJSONKey(f"duplicate key {short(k)}")
        out[k] = v
    return out


def _syntax_error(source: str, exc: Exception, kind: str) -> TendonError:
    """'FILE: not valid YAML at line 2, column 1: PROBLEM'."""
    where = ""
    mark = getattr(exc, "problem_mark", None)
    if mark is not None:
        where = f" at line {mark.line + 1}, column {mark.column + 1}"
    elif isinstance(exc, json.JSONDecodeError):
        where = f" at line {exc.lineno}, column {exc.colno}"
    problem = getattr(exc, "problem", None) or getattr(exc, "msg", None)
    detail = f": {problem}" if problem else ""
    return TendonError(f"{source}: not valid {kind}{where}{detail}")


def read_document(path: str | Path, what: str = "design file") -> Any:
    """The content of a YAML (.yaml/.yml) or JSON (.json) file; TendonError
    (naming the file, and the line where the syntax breaks) if unreadable or empty."""
    p = Path(path)
    source = str(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise TendonError(f"{source}: cannot read {what}: {exc.strerror}") from None
    except UnicodeDecodeError as exc:
        raise TendonError(f"{source}: not a text file (invalid UTF-8 at byte {exc.start})") from None
    is_json = p.suffix.lower() == ".json"
    try:
        data = (json.loads(text, object_pairs_hook=_unique_json_object) if is_json
                else yaml.load(text, Loader=_UniqueKeyLoader))
    except RecursionError:
        raise TendonError(f"{source}: nested too deeply to read") from None
    except _DuplicateJSONKey as exc:
        raise TendonError(f"{source}: not valid JSON: {exc}") from None
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise _syntax_error(source, exc, "JSON" if is_json else "YAML") from None
    if data is None:
        raise TendonError(f"{source}: the {what} is empty")
    return data


# ---------------------------------------------------------------- values

def _integer_kind(minimum: int) -> str:
    return {1: "a positive integer", 0: "a non-negative integer"}.get(minimum, f"an integer >= {minimum}")


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """``"did you mean 'X'? "`` for the choice ``word`` most resembles (a
    likely typo), or "" when none is close."""
    close = difflib.get_close_matches(word, sorted(choices), n=1, cutoff=0.6)
    return f"did you mean '{close[0]}'? " if close else ""


class Reader:
    """Reads the values of one document (``source``, the file's name in the
    messages). Each method takes the value and its key (``limits.s_max``,
    ``parameters[0].range.num``) and returns it as its type, or raises
    :meth:`fail`."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, problem: str, code: int = Status.INVALID_ARGUMENT) -> TendonError:
        """The error for ``key``: 'SOURCE: key 'KEY': PROBLEM' (to raise)."""
        return TendonError(f"{self.source}: key '{key}': {problem}", code)

    def number(self, x: Any, key: str) -> float:
        """A finite number, or an expression giving one."""
        if isinstance(x, bool):
            raise self.fail(key, f"expected a number, got {x!r}")
        if isinstance(x, (int, float)):
            try:
                v = float(x)
            except OverflowError:  # an integer beyond the double range
                raise self.fail(key, f"{short(x)} is too large for a floating-point number") from None
        elif isinstance(x, str):
            v = self.expression(x, key)
        else:
            raise self.fail(key, f"expected a number, got {short(x)}")
        if not math.isfinite(v):
            raise self.fail(key, f"{short(x)} is not a finite number")
        return v

    def expression(self, text: str, key: str) -> float:
        """The value of an arithmetic expression such as ``3*sqrt(6)/4``."""
        if len(text) > MAX_EXPRESSION:
            raise self.fail(key, f"expression of {len(text)} characters is longer than "
                                 f"{MAX_EXPRESSION}: {short(text)}")
        try:
            tree = ast.parse(text, mode="eval")
        except (SyntaxError, ValueError, MemoryError, RecursionError):
            raise self.fail(key, f"{short(text)} is not a number or arithmetic expression") from None
        try:
            v = self._evaluate(tree, text, key)
        except TendonError:  # a ValueError too: must not be wrapped a second time
            raise
        except (ZeroDivisionError, ValueError, OverflowError, RecursionError, MemoryError) as exc:
            raise self.fail(key, f"{short(text)} cannot be evaluated: {exc}") from None
        if isinstance(v, complex):  # (-1) ** 0.5
            raise self.fail(key, f"{short(text)} is not a real number")
        return v

    def _evaluate(self, node: ast.AST, text: str, key: str) -> float:
        """The expression tree's value; only numbers, + - * / **, the
        functions of ``_FUNCS`` and ``pi``."""
        ev = lambda child: self._evaluate(child, text, key)  # noqa: E731
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) \
                and not isinstance(node.value, bool):
            return float(node.value)
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = ev(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.Name) and node.id in _CONSTS:
            return _CONSTS[node.id]
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id in _FUNCS and len(node.args) == 1 and not node.keywords):
            return _FUNCS[node.func.id](ev(node.args[0]))
        raise self.fail(key, f"{short(text)} uses something other than numbers, + - * / **, "
                             f"sqrt, sin, cos, tan and pi")

    def vector(self, x: Any, key: str, length: int | None = None) -> np.ndarray:
        """A non-empty list of numbers (``length`` of them, when given)."""
        if not isinstance(x, list) or not x:
            raise self.fail(key, f"expected a non-empty list of numbers, got {short(x)}")
        if length is not None and len(x) != length:
            raise self.fail(key, f"expected {length} numbers, got {len(x)}")
        return np.array([self.number(v, f"{key}[{i}]") for i, v in enumerate(x)])

    def matrix(self, x: Any, key: str, cols: int | None = None) -> np.ndarray:
        """A non-empty list of rows of equally many numbers (``cols``, when
        given; else as many as the first row)."""
        if not isinstance(x, list) or not x:
            raise self.fail(key, f"expected a non-empty list of rows, got {short(x)}")
        rows = [self.vector(r, f"{key}[{i}]") for i, r in enumerate(x)]
        width = cols if cols is not None else len(rows[0])
        for i, r in enumerate(rows):
            if len(r) != width:
                raise self.fail(f"{key}[{i}]", f"row has {len(r)} entries but {width} are expected")
        return np.array(rows)

    def mapping(self, x: Any, key: str, required: set[str], optional: set[str]) -> dict:
        """A mapping with these keys. Unknown keys are reported first, with the
        allowed key they most resemble: a misspelt required key would otherwise
        be reported as missing, without a word about the typo."""
        if not isinstance(x, dict):
            raise self.fail(key, f"expected a mapping, got {short(x)}")
        allowed = required | optional
        for k in x:
            if k not in allowed:
                name = f"{key}.{k}" if key else str(k)
                hint = did_you_mean(str(k), allowed)
                raise self.fail(short(name, 40).strip("'"),
                                f"unknown key ({hint}allowed: {', '.join(sorted(allowed))})")
        for k in sorted(required):
            if k not in x:
                raise self.fail(f"{key}.{k}" if key else k, "is missing")
        return x

    def exactly_one(self, x: dict, key: str, options: dict[str, str]) -> str:
        """Which one of the keys ``options`` (key -> what it holds) the
        mapping ``x`` gives; an error when it gives none or several."""
        given = [k for k in options if k in x]
        if len(given) != 1:
            listed = [f"'{k}' ({what})" for k, what in options.items()]
            raise self.fail(key, f"give exactly one of {', '.join(listed[:-1])} or {listed[-1]}")
        return given[0]

    def choice(self, x: Any, key: str, options: Sequence[str], what: str = "") -> str:
        """One of the words ``options``; ``what`` names it in the message
        ("angle unit must be 'deg' or 'rad', got ...")."""
        if not isinstance(x, str) or x not in options:  # a list is unhashable: check the type first
            raise self.fail(key, f"{what + ' ' if what else ''}must be {alternatives(options)}, "
                                 f"got {short(x)}")
        return x

    def unit(self, x: Any, key: str) -> float:
        """An angle unit, as its factor to radians."""
        return ANGLE_UNITS[self.choice(x, key, tuple(ANGLE_UNITS), "angle unit")]

    def angles(self, x: Any, key: str, n: int) -> np.ndarray:
        """``{unit, q}``: n angles in the unit given, returned in radians."""
        m = self.mapping(x, key, {"unit", "q"}, set())
        return self.vector(m["q"], f"{key}.q", n) * self.unit(m["unit"], f"{key}.unit")

    def bounds(self, lower: np.ndarray, upper: np.ndarray, key: str, strict: bool) -> None:
        """Each ``key.lower[i]`` below (``strict``) or at most ``key.upper[i]``."""
        bad = np.flatnonzero(lower >= upper if strict else lower > upper)
        if bad.size:
            i = int(bad[0])
            rule = "must be below" if strict else "must not exceed"
            raise self.fail(f"{key}.lower[{i}]", f"{rule} {key}.upper[{i}]")

    def text(self, x: Any, key: str, empty: bool = False) -> str:
        """Text (non-empty unless ``empty``)."""
        if not isinstance(x, str):
            raise self.fail(key, f"expected {'' if empty else 'non-empty '}text, got {short(x)}")
        if not (empty or x.strip()):
            raise self.fail(key, f"expected non-empty text, got {short(x)}")
        return x

    def flag(self, x: Any, key: str) -> bool:
        """true or false."""
        if not isinstance(x, bool):
            raise self.fail(key, f"expected true or false, got {short(x)}")
        return x

    def integer(self, x: Any, key: str, minimum: int = 1, alternative: str = "") -> int:
        """An integer >= ``minimum`` (1: "a positive integer", 0: "a
        non-negative integer"); ``alternative`` names what else the key
        takes (" or 'auto'"), for the message."""
        if not (is_integer(x) and x >= minimum):
            raise self.fail(key, f"expected {_integer_kind(minimum)}{alternative}, got {short(x)}")
        return x

    def integers(self, x: Any, key: str, length: int, minimum: int = 1) -> list[int]:
        """``length`` integers >= ``minimum``: a list of them, or one for all."""
        if not isinstance(x, list):
            return [self.integer(x, key, minimum, f" or a list of {length} of them")] * length
        if len(x) != length:
            raise self.fail(key, f"expected {_integer_kind(minimum)} or a list of {length} of them, "
                                 f"got {len(x)} entries")
        return [self.integer(v, f"{key}[{i}]", minimum) for i, v in enumerate(x)]

    def index(self, x: Any, key: str, size: int, what: str) -> int:
        """An index into ``size`` things ("... is not a tendon index in 0..3")."""
        if not (is_integer(x) and 0 <= x < size):
            raise self.fail(key, f"{short(x)} is not a {what} index in 0..{size - 1}")
        return x


__all__ = ["ANGLE_UNITS", "MAX_EXPRESSION", "Reader", "alternatives", "is_integer",
           "read_document", "short"]
