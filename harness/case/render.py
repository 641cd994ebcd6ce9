"""Render a case into a plain OpenFOAM case folder from templates/.

The template tree mirrors the case tree: templates/common/ is shared by both methods,
templates/<method>/ adds the method's files; `X.j2` becomes `X`, other files are copied.
jinja2 runs with StrictUndefined, so a template can only place what the case defines.
"""

from __future__ import annotations

import math
import os
import re
import shlex
import shutil
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from pathlib import Path
from typing import Any

import jinja2
import numpy as np

from ..errors import HarnessError
from ..folders import check_path
from ..toolchain import Toolchain
from .aperture import table_entries
from .case import REPO_ROOT, Case
from .decomposition import expected_load
from .methods import method as method_record
from .parameters import GROUPS, PARAMETERS
from .ports import port_concentration, port_flow, real_interval, wall_patches
from .schedule import port_series, share_series, table_text

TEMPLATES = REPO_ROOT / "templates"
EXECUTABLE = {"Allrun", "Allclean"}
_PARTIALS = {"header.j2"}
#: Rendered once per initial-parcel group, not as a single file.
_PER_GROUP = "kinematicCloudPositions.j2"
#: Rendered once more per proppant class (as C.<class>), beside the total.
_PER_CLASS = "C.j2"
#: Files only some cases have: template name -> does this case have it.
_ONLY_IF = {
    "topoSetDict.j2": lambda case: bool(case.ports),
    "createPatchDict.j2": lambda case: bool(case.ports),
    "apertureTable.j2": lambda case: case.aperture_table is not None,
}


def template_ports(case: Case) -> list[dict[str, Any]]:
    """What the templates need of each port: its flow and concentration as the text of
    an OpenFOAM Function1 (a number, or a table when a schedule changes them)."""
    ports = []
    for p in case.ports:
        entry: dict[str, Any] = {
            "name": p.name,
            "wall": p.wall,
            "kind": p.kind,
            "inlet": p.inlet,
            "start": p.start,
            "end": p.end,
            "real": real_interval(case, p),
        }
        if p.inlet:
            series = port_series(case, p)
            if series is None:
                entry["flow"] = f"{port_flow(case, p):.12g}"
                entry["concentration"] = f"{port_concentration(case, p):.12g}"
                entry["injects"] = port_concentration(case, p) > 0
                entry["basis"] = f"${p.name}Concentration"
            else:
                times, flows, concs = series
                entry["flow"] = table_text(times, flows)
                entry["concentration"] = table_text(times, concs)
                entry["injects"] = max(concs) > 0
                # MP-PIC's parcel basis: the schedule's peak (only the parcel weight)
                entry["basis"] = f"{max(concs):.12g}"
        ports.append(entry)
    return ports


def class_inlets(case: Case, ports: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """MP-PIC's inlets of a case with proppant classes (one portInjection per inlet and
    class): each inlet's patch, its slurry flow and concentration as caseParameters
    text, and the parcel basis (the concentration a parcel's particle count is for). The
    paper's whole-wall inlet is one of them; without classes there are none (ports use
    their own portInjection, the paper's inlet OpenFOAM's patchInjection)."""
    if not case.proppants or case.closed:
        return []
    if case.ports:
        return [
            {
                "name": p["name"],
                "flow": f"${p['name']}Flow",
                "concentration": f"${p['name']}Concentration",
                "basis": p["basis"],
                "port": True,
            }
            for p in ports
            if p["inlet"] and p["injects"]
        ]
    if case.parameters["inletConcentration"] <= 0:
        return []
    return [
        {
            "name": "inlet",
            "flow": "#eval{ $inletVelocity*$height*$aperture }",
            "concentration": "$inletConcentration",
            "basis": "$inletConcentration",
            "port": False,
        }
    ]


def class_share_context(case: Case) -> dict[str, Any]:
    """What the templates need of the classes' shares of the injected proppant: the
    caseParameters tables of a schedule that sets them (`class_tables`: name -> table), the
    macro each inflow scales by (`class_share`: $<class>Share, else $<class>Fraction), and
    MP-PIC's parcel basis (`class_basis`: the class's largest share, or its fraction)."""
    tables, share, basis = {}, {}, {}
    for c in case.proppants:
        series = share_series(case, c.name)
        if series is None:
            share[c.name] = f"${c.name}Fraction"
            basis[c.name] = f"${c.name}Fraction"
        else:
            tables[c.name] = table_text(*series)
            share[c.name] = f"${c.name}Share"
            basis[c.name] = f"{max(max(series[1]), 1e-12):.12g}"
    # an inlet port's own shares ([ports.proppants]) over the case's: <port>_<class>Share
    port_values, port_share, port_basis = {}, {}, {}
    for p in case.ports:
        if p.inlet and p.proppants:
            for c in case.proppants:
                key = f"{p.name}_{c.name}Share"
                port_values[key] = f"{p.proppants[c.name]!r}"
            port_share[p.name] = {c.name: f"${p.name}_{c.name}Share" for c in case.proppants}
            port_basis[p.name] = {
                c.name: f"{max(p.proppants[c.name], 1e-12):.12g}" for c in case.proppants
            }
        else:
            port_share[p.name], port_basis[p.name] = dict(share), dict(basis)
    return {
        "class_tables": tables,
        "class_share": share,
        "class_basis": basis,
        "port_share_values": port_values,
        "port_share": port_share,
        "port_basis": port_basis,
    }


def initial_parcel_groups(case: Case) -> list[dict]:
    """The MP-PIC method's initial parcels: k x k parcels per cell (k^2 ~ parcelsPerCell)
    at mid-aperture, each placed at random inside its own sub-cell (a seeded jitter: on a
    regular lattice whole rows cross cell faces in the same step, and the coherent jumps
    of the fluid fraction shake the fluid), each carrying the concentration of the last
    region that contains it (setFields' order), else initialConcentration. One group
    (one manualInjection) per distinct concentration."""
    p = case.parameters
    if not case.regions and p["initialConcentration"] <= 0:
        return []
    k = max(1, round(math.sqrt(p["parcelsPerCell"])))
    sx = p["length"] / (p["cellsX"] * k)
    sy = p["height"] / (p["cellsY"] * k)
    xs = (np.arange(p["cellsX"] * k) + 0.5) * sx
    ys = (np.arange(p["cellsY"] * k) + 0.5) * sy
    X, Y = np.meshgrid(xs, ys)
    rng = np.random.default_rng(12345 + int(p["randomSeed"]))  # randomSeed 0: the old jitter
    X = X + rng.uniform(-0.5, 0.5, X.shape) * sx
    Y = Y + rng.uniform(-0.5, 0.5, Y.shape) * sy
    C = np.full(X.shape, p["initialConcentration"])
    for r in case.regions:
        C[(r.x0 <= X) & (r.x1 >= X) & (r.y0 <= Y) & (r.y1 >= Y)] = r.C
    groups = []
    for c in sorted(set(np.unique(C)) - {0.0}):
        mask = c == C
        positions = np.column_stack([X[mask], Y[mask], np.full(mask.sum(), p["aperture"] / 2)])
        groups.append(
            {
                "C": float(c),
                "cell_area": sx * sy,
                "count": int(mask.sum()),
                "positions": positions.tolist(),
            }
        )
    return groups


def initial_field_text(case: Case) -> dict[str, str]:
    """OpenFOAM text of the case's explicit initial fields (Case.initial_fields): a scalar
    field as a nonuniform list of cell values, a vector as a uniform value."""
    p = case.parameters
    text = {}
    for name, values in case.initial_fields.items():
        values = np.asarray(values, dtype=float)
        if values.shape == (3,):
            text[name] = "uniform (" + " ".join(f"{v!r}" for v in values.tolist()) + ")"
            continue
        if values.ndim != 1 or values.size != p["cellsX"] * p["cellsY"]:
            raise HarnessError(
                f"initial field {name}: {values.size} values for "
                f"{p['cellsX']} x {p['cellsY']} cells"
            )
        if not np.all(np.isfinite(values)):
            raise HarnessError(f"initial field {name} has non-finite values")
        body = "\n".join(f"{v:.17g}" for v in values.tolist())
        text[name] = f"nonuniform List<scalar>\n{values.size}\n(\n{body}\n)"
    return text


def parameter_groups(case: Case) -> list[dict]:
    """The registry's entries with this case's values, section by section (an entry
    written only when set is left out at its default)."""
    return [
        {
            "title": g.title,
            "entries": [
                (s, case.parameters[s.name])
                for s in PARAMETERS.values()
                if s.group == g.key
                and not (s.written_when_set and case.parameters[s.name] == s.default)
            ],
        }
        for g in GROUPS
    ]


def _table_source(case: Case) -> str:
    """The aperture table's file name for a comment, only when it is plain text (a user's
    file name never reaches a dictionary unchecked)."""
    name = Path(case.aperture_table.source).name if case.aperture_table else ""
    return (
        name if re.fullmatch(r"[A-Za-z0-9._-]{1,100}", name) else "the case file's aperture_table"
    )


def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        autoescape=False,
    )
    # Every string a shell script takes from outside goes through `sh` (quoted).
    env.filters["sh"] = lambda value: shlex.quote(str(value))
    env.filters["repr"] = lambda value: repr(float(value))
    return env


def _sources(method: str) -> dict[Path, Path]:
    """Relative output path -> template file; the method's tree overrides common/."""
    files: dict[Path, Path] = {}
    for tree in ("common", method):
        root = TEMPLATES / tree
        for path in sorted(root.rglob("*")):
            if path.is_file() and path.name not in _PARTIALS:
                rel = path.relative_to(root)
                out = rel.with_suffix("") if rel.suffix == ".j2" else rel
                files[out] = path
    return files


#: MPI ranks every case rendered in this context runs on (the command line's --np; None:
#: each case's own numberOfSubdomains), and where to say that a case got fewer. Set with
#: `ranks(n, note)`.
RANKS: ContextVar[tuple[int | None, Callable[[str], None] | None]] = ContextVar(
    "RANKS", default=(None, None)
)


@contextmanager
def ranks(n: int | None, note: Callable[[str], None] | None = None) -> Iterator[None]:
    """Render every case inside on n MPI ranks (None: as the cases say). A case narrower
    than n columns gets one rank per column (the strips are whole columns), and note is
    told so (by default a UserWarning, for callers from Python)."""
    token = RANKS.set((n, note))
    try:
        yield
    finally:
        RANKS.reset(token)


def _warn(text: str) -> None:
    warnings.warn(text, UserWarning, stacklevel=4)


def _apply_ranks(case: Case) -> None:
    """numberOfSubdomains from the ranks() context, at most one rank per column."""
    requested, note = RANKS.get()
    if requested is None:
        return
    columns = int(case.parameters["cellsX"])
    case.set("numberOfSubdomains", min(requested, columns))
    if requested > columns:
        (note or _warn)(
            f"{requested} ranks asked for, but the slot of case {case.name!r} has {columns} "
            f"column{'s' if columns > 1 else ''} (cellsX) and each rank takes whole columns: "
            f"it runs on {columns} rank{'s' if columns > 1 else ''}"
        )


def render_case(case: Case, method: str, dest: Path, toolchain: Toolchain | None = None) -> Path:
    """Write the OpenFOAM case of `case` for `method` into dest (which must not exist)."""
    record = method_record(method)
    case = case.for_method(method)  # its [method] overrides: a case renders as it runs
    _apply_ranks(case)
    case.validate((method,))
    dest = check_path(Path(dest), "case folder")
    if dest.exists() and any(dest.iterdir()):
        raise HarnessError(f"{dest} exists and is not empty; choose another folder or --force")
    toolchain = toolchain or Toolchain.locate()
    for path in (toolchain.project_dir, toolchain.build_dir):
        check_path(path, "OpenFOAM or build folder")
    env = _environment()
    initial_parcels = initial_parcel_groups(case) if record.lagrangian else []
    context: dict[str, Any] = {
        "case": case,
        "p": case.parameters,
        "method": method,
        "record": record,
        "solver": record.solver,
        "parameter_groups": parameter_groups(case),
        "toolchain": toolchain,
        "initial_parcels": initial_parcels,
        "ports": template_ports(case) if case.ports else [],
        "wall_patches": wall_patches(case) if case.ports else (),
        "aperture_table": table_entries(case.aperture_table) if case.aperture_table else {},
        "aperture_table_source": _table_source(case),
        "proppant_class": None,
    }
    context["expected_load"] = expected_load(case) if record.lagrangian else None
    context["class_inlets"] = class_inlets(case, context["ports"])
    context.update(class_share_context(case))
    context["initial_field_text"] = initial_field_text(case)
    dest.mkdir(parents=True, exist_ok=True)
    for rel, src in _sources(method).items():
        if src.name in _ONLY_IF and not _ONLY_IF[src.name](case):
            continue
        out = dest / rel
        out.parent.mkdir(parents=True, exist_ok=True)
        if src.name == _PER_GROUP:
            template = env.get_template(src.relative_to(TEMPLATES).as_posix())
            groups: list[dict[str, Any]] = initial_parcels
            for index, group in enumerate(groups):
                (out.parent / f"{out.name}{index}").write_text(
                    template.render(index=index, group=group, **context)
                )
            continue
        if src.suffix == ".j2":
            template = env.get_template(src.relative_to(TEMPLATES).as_posix())
            out.write_text(template.render(**context))
            if src.name == _PER_CLASS:
                for proppant_class in case.proppants:
                    (out.parent / proppant_class.field).write_text(
                        template.render(**{**context, "proppant_class": proppant_class})
                    )
        else:
            shutil.copyfile(src, out)
        if out.name in EXECUTABLE:
            os.chmod(out, 0o755)
    return dest
