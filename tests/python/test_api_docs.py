"""The public functions' docstrings: numpydoc sections (Parameters, naming
every parameter, and Returns), array-like parameters typed ArrayLike rather
than a bare ``object``, and the Examples run as doctests."""

from __future__ import annotations

import doctest
import inspect
import re
import typing

import pytest

import tendon

#: Every public function: the lowercase names of tendon.__all__ (tendon.sweep
#: is loaded on first use, which getattr does).
PUBLIC = [n for n in tendon.__all__ if n[0].islower() and not n.startswith("__")]

#: The core functions, whose docstrings must carry a doctest example.
WITH_EXAMPLES = {
    "structure_report", "coordination", "planar_jacobian", "finger3_jacobian", "dh_jacobian",
    "jacobian", "tip_position", "joint_positions", "velocity_ellipsoid", "isotropy", "tendon_polytope",
    "velocity_polytope", "dexterous_velocity", "dexterity_map", "posture_map", "best_configuration",
    "load_design", "builtin_designs", "analyze",
}

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def sections(doc: str) -> dict[str, str]:
    """numpydoc sections of a docstring: title (a line underlined by dashes of
    its length) -> the text up to the next title."""
    lines = doc.splitlines()
    starts = [i for i in range(len(lines) - 1)
              if lines[i].strip() and re.fullmatch(r"-{3,}", lines[i + 1].strip())
              and len(lines[i + 1].strip()) == len(lines[i].strip())]
    out = {}
    for k, i in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else len(lines)
        out[lines[i].strip()] = "\n".join(lines[i + 2:end])
    return out


def section_problems(fn: typing.Callable, doc: str | None) -> list[str]:
    """What the docstring lacks: a Returns section, and, when fn takes
    parameters, a Parameters section with an entry (``name : type`` or
    ``a, b : type`` at the section's indentation) for each of them."""
    if not doc:
        return ["no docstring"]
    found = sections(doc)
    problems = [] if "Returns" in found else ["no Returns section"]
    params = list(inspect.signature(fn).parameters)
    if params and "Parameters" not in found:
        problems.append("no Parameters section")
    elif params:
        named = {name.strip() for line in found["Parameters"].splitlines()
                 if line[:1].strip() for name in line.split(" : ")[0].split(",")}
        problems += [f"parameter {p!r} not described" for p in params if p not in named]
    return problems


@pytest.fixture(params=PUBLIC)
def public(request) -> tuple[str, typing.Callable]:
    return request.param, getattr(tendon, request.param)


def test_the_list_of_public_functions_is_complete():
    assert {"velocity_polytope", "isotropic_radii", "sweep"} <= set(PUBLIC)
    assert all(inspect.isfunction(getattr(tendon, n)) for n in PUBLIC)


def test_every_public_function_has_numpydoc_parameters_and_returns(public):
    name, fn = public
    problems = section_problems(fn, inspect.getdoc(fn))
    assert not problems, f"tendon.{name}: {problems}"


@pytest.mark.parametrize("title", ["Parameters", "Returns"])
def test_the_check_fails_when_a_section_is_removed(title):
    fn = tendon.velocity_polytope
    doc = inspect.getdoc(fn)
    assert not section_problems(fn, doc)
    cut = re.sub(rf"^{title}\n-+\n.*?(?=^\w+\n-+$)", "", doc, flags=re.S | re.M)
    assert cut != doc
    assert f"no {title} section" in section_problems(fn, cut)


def test_the_check_fails_when_a_parameter_is_not_described():
    fn = tendon.velocity_polytope
    doc = inspect.getdoc(fn).replace("s_min : array_like", "lower : array_like")
    assert section_problems(fn, doc) == ["parameter 's_min' not described"]


def bare_object(annotation: object) -> bool:
    """Whether a resolved annotation is ``object`` or a union with ``object``."""
    return annotation is object or object in typing.get_args(annotation)


def test_no_public_parameter_is_annotated_as_bare_object(public):
    name, fn = public
    hints = typing.get_type_hints(fn)  # every hint resolves (ArrayLike, KinematicsSpec, ...)
    for p in inspect.signature(fn).parameters.values():
        text = p.annotation if isinstance(p.annotation, str) else repr(p.annotation)
        written = {part.strip() for part in text.split("|")}
        assert "object" not in written, f"tendon.{name}({p.name}: {text})"
        assert not bare_object(hints.get(p.name)), f"tendon.{name}({p.name}: {hints[p.name]})"


def test_array_parameters_are_typed_array_like():
    from numpy.typing import ArrayLike

    for fn, names in ((tendon.velocity_polytope, ("A", "J", "s_max")),
                      (tendon.dexterity_map, ("A", "s_max", "Q")),
                      (tendon.planar_jacobian, ("lengths", "q"))):
        hints = typing.get_type_hints(fn)
        assert all(hints[n] == ArrayLike for n in names), fn.__name__


def doctests(name: str) -> list[doctest.DocTest]:
    finder = doctest.DocTestFinder(recurse=False)
    return [t for t in finder.find(getattr(tendon, name), f"tendon.{name}", globs={}) if t.examples]


@pytest.mark.parametrize("name", sorted(WITH_EXAMPLES))
def test_core_function_has_an_example(name):
    assert doctests(name), f"tendon.{name} has no Examples doctest"
    assert "Examples" in sections(inspect.getdoc(getattr(tendon, name)))


@pytest.mark.parametrize("name", PUBLIC)
def test_docstring_examples_pass(name):
    if name == "from_mujoco":
        pytest.importorskip("mujoco", reason="from_mujoco's example needs the optional mujoco package")
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    for test in doctests(name):
        result = runner.run(test, out=lambda s: pytest.fail(s))
        assert result.failed == 0 and result.attempted > 0
