"""A self-contained HTML report: sections of text, tables and figures (PNG embedded)."""

from __future__ import annotations

import base64
import html
import io
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from matplotlib.figure import Figure

from flexflight.io.results import atomic_write

_STYLE = """
body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;color:#222}
h1{border-bottom:2px solid #345}h2{margin-top:2em;color:#234}
table{border-collapse:collapse;margin:1em 0;font-size:90%}
td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eef}
td:first-child,th:first-child{text-align:left}img{max-width:100%}
p.note{color:#555;font-size:90%}
"""


@dataclass(frozen=True)
class Table:
    """A table with a header row."""

    header: Sequence[str]
    rows: Sequence[Sequence[object]]


@dataclass(frozen=True)
class Section:
    """One section of a report: a title, paragraphs, tables and figures."""

    title: str
    paragraphs: Sequence[str] = ()
    tables: Sequence[Table] = ()
    figures: Sequence[Figure] = field(default_factory=tuple)


def _table_html(table: Table) -> str:
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in table.header)
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(_cell(c))}</td>" for c in row) + "</tr>"
        for row in table.rows
    )
    return f"<table><tr>{head}</tr>{body}</table>"


def _cell(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def figure_title(fig: Figure) -> str:
    """The figure's suptitle, else its axes titles joined by "; "."""
    titles = [fig.get_suptitle()] if fig.get_suptitle() else [a.get_title() for a in fig.axes]
    return "; ".join(t for t in titles if t) or "figure"


def _figure_html(fig: Figure) -> str:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    data = base64.b64encode(buffer.getvalue()).decode("ascii")
    return f'<img alt="{html.escape(figure_title(fig))}" src="data:image/png;base64,{data}"/>'


def render(title: str, sections: Sequence[Section]) -> str:
    """The report as one HTML document."""
    parts = [
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}"
        f"</title><style>{_STYLE}</style></head><body><h1>{html.escape(title)}</h1>"
    ]
    for section in sections:
        parts.append(f"<h2>{html.escape(section.title)}</h2>")
        parts += [f"<p>{html.escape(p)}</p>" for p in section.paragraphs]
        parts += [_table_html(t) for t in section.tables]
        parts += [_figure_html(f) for f in section.figures]
    parts.append("</body></html>")
    return "\n".join(parts)


def write_report(path: str | os.PathLike[str], title: str, sections: Sequence[Section]) -> Path:
    """Render and write the report atomically."""
    text = render(title, sections)
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
