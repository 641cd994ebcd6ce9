"""A report page from sections of blocks: one self-contained index.html (figures
embedded, opens from disk) and report.md beside it. Run reports, sweeps and validation
all use it."""

from __future__ import annotations

import html
from dataclasses import dataclass, field
from pathlib import Path

from .blocks import Block

CSS = """
body { font-family: sans-serif; max-width: 1200px; margin: 1em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: left; }
th { background: #eee; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
img { max-width: 100%; }
.failure { border: 3px solid #c00; background: #fee; padding: 0.5em 1em; margin: 1em 0; }
.failure pre { background: #fff; padding: 0.5em; overflow-x: auto; }
.note { color: #666; font-style: italic; }
"""


@dataclass
class Section:
    title: str
    blocks: list[Block] = field(default_factory=list)


def write_page(out_dir: Path, title: str, sections: list[Section], subtitle: str = "") -> Path:
    """Write out_dir/index.html and out_dir/report.md; return the path of index.html."""
    out_dir = Path(out_dir)
    e = html.escape
    parts = [
        f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">'
        f"<title>{e(title)}</title><style>{CSS}</style></head><body>",
        f"<h1>{e(title)}</h1>",
    ] + ([f"<p>{e(subtitle)}</p>"] if subtitle else [])
    md = [f"# {title}"] + ([subtitle] if subtitle else [])
    for sec in sections:
        parts.append(f"<section><h2>{e(sec.title)}</h2>")
        parts += [b.html() for b in sec.blocks]
        parts.append("</section>")
        md.append(f"## {sec.title}")
        md += [b.markdown() for b in sec.blocks]
    parts.append("</body></html>\n")
    (out_dir / "report.md").write_text("\n\n".join(md) + "\n", encoding="utf-8")
    index = out_dir / "index.html"
    index.write_text("\n".join(parts), encoding="utf-8")
    return index
