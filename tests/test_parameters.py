"""The parameter registry (harness/case/parameters.py) is the one declaration of every
caseParameters entry: for each entry, one value it does not allow is refused by the harness
and by both solvers' start-up checks (a user who edits caseParameters and reruns ./Allrun),
each naming the entry; the dictionary documents every entry from the registry."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from foamlib import FoamFile

from harness.case.case import paper_case
from harness.case.methods import KEYS, METHODS
from harness.case.parameters import PARAMETERS, RELATIONS, Relation, Requires, Spec
from harness.case.render import render_case
from harness.closures import DEFAULTS, Closures
from harness.errors import HarnessError


def bad_value(spec: Spec) -> object:
    """A value the entry does not allow: above its range, outside its choices, not a switch."""
    if spec.kind is bool:
        return "maybe"
    if spec.choices:
        return "notAChoice"
    high = float(spec.high)  # type: ignore[arg-type]
    value = 10 * high + 1
    return int(value) if spec.kind is int else value


def foam_text(spec: Spec, value: object) -> object:
    """How a hand edit writes the value into the dictionary."""
    if spec.downward_vector:
        return [0, -float(value), 0]  # type: ignore[arg-type]
    return value


@pytest.mark.parametrize("name", list(PARAMETERS))
def test_the_harness_refuses_a_value_outside_the_registry(name):
    case = paper_case(1000)
    with pytest.raises(HarnessError, match=f"'{name}'"):
        case.set(name, bad_value(PARAMETERS[name]))
        case.validate()


@pytest.mark.parametrize("relation", RELATIONS, ids=lambda r: type(r).__name__)
def broken_relation(relation) -> tuple[str, object, str]:
    """(entry, value, words): one entry set so that the relation just fails on the paper
    case, and what the refusal must say."""
    values = paper_case(1000).parameters
    if isinstance(relation, Relation):
        bound = relation.bound(values)
        value = bound if relation.op == "<" else bound * (1.5 if relation.op == "<=" else 0.5)
        return relation.left, value, f"'{relation.left}'"
    choices = PARAMETERS[relation.required].choices
    other = next(c for c in choices if c not in relation.required_values)
    return relation.required, other, f"'{relation.name}'"


@pytest.mark.parametrize("relation", RELATIONS, ids=str)
def test_the_harness_checks_every_relation(relation):
    case = paper_case(1000)
    name, value, words = broken_relation(relation)
    if isinstance(relation, Requires):
        case.set(relation.name, relation.value)
    case.set(name, value)
    assert case.parameters[name] == value
    with pytest.raises(HarnessError, match=words) as refused:
        case.validate()
    # the relation itself refused it, not a range
    assert "must be" in str(refused.value) or "needs" in str(refused.value)


def test_the_harness_refuses_a_step_longer_than_max_particle_courant():
    case = paper_case(1000)  # 0.2 m/s at the inlet, 10 mm cells: 0.1 cells a step
    case.set("maxParticleCourant", 0.05)
    with pytest.raises(HarnessError, match=r"'deltaT' = 0.005 moves .* 0.1 cells"):
        case.validate()
    case.set("maxParticleCourant", 0.1)
    case.validate()


def test_closures_take_their_defaults_from_the_registry():
    cl = Closures(rho_fluid=1000.0, mu_fluid=1e-3, rho_particle=2500.0, d_particle=6e-4)
    assert cl.viscosity_exponent == PARAMETERS["viscosityExponent"].default
    assert cl.close_packing == PARAMETERS["closePacking"].default
    assert set(DEFAULTS) == {n for n, s in PARAMETERS.items() if s.optional and s.numeric}


def test_every_entry_is_documented_in_the_dictionary(tmp_path):
    case = paper_case(1000)
    for spec in PARAMETERS.values():  # entries written only when set: set them
        if spec.written_when_set:
            other = (
                next(c for c in spec.choices if c != spec.default)
                if spec.choices
                else (spec.default + spec.high) / 2  # in range, not the default
            )
            case.set(spec.name, other)
    case_dir = render_case(case, "concentration", tmp_path / "c")
    text = (case_dir / "constant" / "caseParameters").read_text()
    lines = text.splitlines()
    for name, spec in PARAMETERS.items():
        index = next(i for i, line in enumerate(lines) if line.startswith(f"{name} "))
        # the comment above the entry: its meaning and the allowed range from the registry
        comment = []
        for line in reversed(lines[:index]):
            if not line.startswith("//"):
                break
            comment.insert(0, line[2:].strip())
        joined = " ".join(comment)
        assert spec.doc.split()[0] in joined, name
        assert " ".join(spec.describe_range().split()) in joined, name


@pytest.fixture(scope="module")
def meshed_cases(tmp_path_factory, toolchain):
    """One small, meshed case per method, its solver not yet run."""
    root = tmp_path_factory.mktemp("startup")
    case = paper_case(100)
    for name, value in (("cellsX", 10), ("cellsY", 4), ("endTime", 0.01), ("writeInterval", 0.01)):
        case.set(name, value)
    cases = {}
    for key in KEYS:
        case_dir = render_case(case, key, root / key, toolchain)
        shutil.copytree(case_dir / "0.orig", case_dir / "0")
        for app in ("blockMesh", *METHODS[key].preprocessing):
            out = toolchain.run([app], cwd=case_dir, timeout=120)
            assert out.returncode == 0, out.stdout[-2000:]
        cases[key] = case_dir
    return cases


def start_up_refusals(case_dir, toolchain, method, edits) -> list[str]:
    """Run the solver on the meshed case once per (entries to write, word its refusal must
    name); the edits it did not refuse."""
    solver = str(toolchain.solver(METHODS[method].solver))
    path = case_dir / "constant" / "caseParameters"
    original = path.read_text()
    missed = []
    try:
        for entries, word in edits:
            path.write_text(original)
            with FoamFile(path) as f:
                for name, value in entries.items():
                    f[name] = value
            out = subprocess.run(
                [solver],
                cwd=case_dir,
                env=toolchain.environment_in(case_dir),
                capture_output=True,
                text=True,
                timeout=120,
            )
            log = out.stdout + out.stderr
            if out.returncode == 0 or word not in log:
                fatal = [line for line in log.splitlines() if "FATAL" in line][:1]
                missed.append(f"{entries}: exit {out.returncode}, {fatal}")
    finally:
        path.write_text(original)
    return missed


@pytest.mark.parametrize("method", KEYS)
def test_each_solver_refuses_each_entry_out_of_range_at_start_up(meshed_cases, toolchain, method):
    edits = [
        ({name: foam_text(spec, bad_value(spec))}, f"Parameter '{name}'")
        for name, spec in PARAMETERS.items()
    ]
    assert not start_up_refusals(meshed_cases[method], toolchain, method, edits)


@pytest.mark.parametrize("method", KEYS)
def test_each_solver_refuses_each_of_its_relations_at_start_up(meshed_cases, toolchain, method):
    edits = []
    for relation in RELATIONS:
        if not relation.applies((method,)):
            continue
        name, value, words = broken_relation(relation)
        entries = {relation.name: relation.value} if isinstance(relation, Requires) else {}
        entries[name] = value
        edits.append((entries, "Parameter " + words))
    edits.append(({"maxParticleCourant": 1e-3}, "maxParticleCourant"))  # the step check
    assert not start_up_refusals(meshed_cases[method], toolchain, method, edits)


def test_options_added_after_the_paper_stay_out_of_its_dictionaries(tmp_path):
    """The paper cases render as before: an entry written only when set is absent at its
    default (the solvers default it) and present once a case sets it."""
    late = [s for s in PARAMETERS.values() if s.written_when_set]
    assert {s.name for s in late} >= {"wallFrictionLaw", "turbulentFrictionCoefficient"}
    assert all(s.optional for s in late)
    text = (
        render_case(paper_case(1000), "concentration", tmp_path / "a")
        / "constant"
        / "caseParameters"
    ).read_text()
    assert not any(line.startswith(s.name + " ") for s in late for line in text.splitlines())
    case = paper_case(1000)
    case.set("wallFrictionLaw", "dean")
    text = (render_case(case, "mppic", tmp_path / "b") / "constant" / "caseParameters").read_text()
    assert any(line.split() == ["wallFrictionLaw", "dean;"] for line in text.splitlines())
