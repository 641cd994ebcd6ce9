"""The building blocks of every report page, each one kind with one HTML and one Markdown
rendering: adding a kind of block touches this file only."""

from __future__ import annotations

import base64
import html
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np


def fmt(value: Any) -> str:
    """Numbers to 4 significant digits; None and NaN as 'n/a'."""
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return str(value)
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return "n/a" if math.isnan(value) else f"{float(value):.4g}"
    return str(value)


def _is_number(s: str) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False


def _escape_md(s: str) -> str:
    return s.replace("|", "\\|").replace("\n", " ")


def _fence(text: str) -> str:
    # a fence longer than any backtick run inside, so a log cannot close it early
    longest = max((len(run) for run in re.findall(r"`+", text)), default=0)
    return "`" * max(3, longest + 1)


class Block(Protocol):
    def html(self) -> str: ...

    def markdown(self) -> str: ...


@dataclass(frozen=True)
class Text:
    text: str

    def html(self) -> str:
        return f"<p>{html.escape(self.text)}</p>"

    def markdown(self) -> str:
        return self.text


@dataclass(frozen=True)
class Note:
    """A remark in italics (what is missing, and why)."""

    text: str

    def html(self) -> str:
        return f'<p class="note">{html.escape(self.text)}</p>'

    def markdown(self) -> str:
        return f"_{self.text}_"


@dataclass(frozen=True)
class Table:
    header: list[str]
    rows: list[list[str]]

    def html(self) -> str:
        e = html.escape
        head = "".join(f"<th>{e(h)}</th>" for h in self.header)
        body = "".join(
            "<tr>"
            + "".join(
                f'<td class="num">{e(c)}</td>' if _is_number(c) else f"<td>{e(c)}</td>" for c in row
            )
            + "</tr>"
            for row in self.rows
        )
        return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"

    def markdown(self) -> str:
        numeric = [
            bool(self.rows) and all(_is_number(r[i]) for r in self.rows)
            for i in range(len(self.header))
        ]
        lines = [
            "| " + " | ".join(_escape_md(h) for h in self.header) + " |",
            "|" + "|".join("---:" if n else "---" for n in numeric) + "|",
        ]
        lines += ["| " + " | ".join(_escape_md(c) for c in row) + " |" for row in self.rows]
        return "\n".join(lines)


@dataclass(frozen=True)
class Figure:
    """A PNG: embedded in the HTML (the page opens from disk alone), linked from the
    Markdown by its path relative to the page."""

    path: Path
    caption: str
    relative: str

    def html(self) -> str:
        data = base64.b64encode(self.path.read_bytes()).decode("ascii")
        return (
            f'<figure><img src="data:image/png;base64,{data}" '
            f'alt="{html.escape(self.path.stem)}">'
            f"<figcaption>{html.escape(self.caption)}</figcaption></figure>"
        )

    def markdown(self) -> str:
        return f"![{self.path.stem}]({self.relative})\n\n{self.caption}"


@dataclass(frozen=True)
class Definitions:
    """Terms and their meaning (the metric definitions)."""

    terms: dict[str, str]

    def html(self) -> str:
        e = html.escape
        items = "".join(f"<dt>{e(str(k))}</dt><dd>{e(str(v))}</dd>" for k, v in self.terms.items())
        return f"<p>Definitions:</p><dl>{items}</dl>"

    def markdown(self) -> str:
        return "Definitions:\n\n" + "\n".join(f"- **{k}**: {v}" for k, v in self.terms.items())


@dataclass(frozen=True)
class Failure:
    """A method that did not finish: its status, message, folder and the end of its log."""

    label: str
    status: str
    message: str
    case_dir: str
    log_tail: tuple[str, ...]

    def html(self) -> str:
        e = html.escape
        tail = "\n".join(self.log_tail)
        return (
            f'<div class="failure"><h3>{e(self.label)}: {e(self.status)}</h3>'
            f"<p><strong>{e(self.message)}</strong></p>"
            f"<p>Case folder: <code>{e(self.case_dir)}</code></p>"
            f"<p>Last lines of the log:</p><pre>{e(tail)}</pre></div>"
        )

    def markdown(self) -> str:
        tail = "\n".join(self.log_tail)
        fence = _fence(tail)
        return (
            f"### {self.label}: {self.status}\n\n**{self.message}**\n\n"
            f"Case folder: `{self.case_dir}`\n\nLast lines of the log:\n\n"
            f"{fence}\n{tail}\n{fence}"
        )


@dataclass(frozen=True)
class Thumbnail:
    """One tile of a Gallery: a small PNG linking to a page. path None: nothing to show (a
    run that failed), the caption says why; link None: no page to link to."""

    path: Path | None
    caption: str
    link: str | None
    #: the PNG's path relative to the page, for the Markdown
    relative: str = ""


@dataclass(frozen=True)
class Gallery:
    """Small figures in a grid, each linking to its own page (a sweep's per-Re reports). The
    grid's style is inline so the block needs nothing from the page's CSS."""

    tiles: tuple[Thumbnail, ...]
    caption: str

    def html(self) -> str:
        e = html.escape
        tiles = []
        for t in self.tiles:
            if t.path is not None:
                data = base64.b64encode(t.path.read_bytes()).decode("ascii")
                body = f'<img src="data:image/png;base64,{data}" alt="{e(t.caption)}">'
            else:
                body = '<p class="note">no fields to show</p>'
            caption = e(t.caption)
            if t.link is not None:
                body = f'<a href="{e(t.link)}">{body}</a>'
                caption = f'<a href="{e(t.link)}">{caption}</a>'
            tiles.append(
                f'<figure class="thumbnail" style="margin:0">{body}'
                f"<figcaption>{caption}</figcaption></figure>"
            )
        return (
            '<div class="gallery" style="display:grid;gap:0.8em;'
            'grid-template-columns:repeat(auto-fill,minmax(330px,1fr))">'
            + "".join(tiles)
            + f"</div><p>{e(self.caption)}</p>"
        )

    def markdown(self) -> str:
        lines = []
        for t in self.tiles:
            if t.path is not None:
                image = f"![{t.caption}]({t.relative})"
                lines.append(f"[{image}]({t.link}) {t.caption}" if t.link else image)
            else:
                lines.append(f"{t.caption} ([report]({t.link}))" if t.link else t.caption)
        return "\n\n".join(lines + [self.caption])


@dataclass(frozen=True)
class Link:
    """A file beside the page (an animation, an export), linked by its relative path."""

    text: str
    relative: str
    note: str = ""

    def html(self) -> str:
        e = html.escape
        note = f" {e(self.note)}" if self.note else ""
        return f'<p><a href="{e(self.relative)}">{e(self.text)}</a>{note}</p>'

    def markdown(self) -> str:
        note = f" {self.note}" if self.note else ""
        return f"[{self.text}]({self.relative}){note}"
