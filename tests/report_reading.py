"""Read a flexflight HTML report back: its tables as rows of text and its figures as images.

Tests of reports assert on this content (numbers in the tables, figure titles, decodable
images), not on markers in the markup.
"""

from __future__ import annotations

import base64
import io
from dataclasses import dataclass, field
from html.parser import HTMLParser
from pathlib import Path

import matplotlib.image
import numpy as np


@dataclass
class Report:
    """Headings, tables (rows of cell text) and figures (alt title, RGBA pixels) of a page."""

    headings: list[str] = field(default_factory=list)
    tables: list[list[list[str]]] = field(default_factory=list)
    figures: list[tuple[str, np.ndarray]] = field(default_factory=list)

    def table_after(self, heading: str) -> list[list[str]]:
        """The first table whose header row starts with ``heading``."""
        for table in self.tables:
            if table and table[0] and table[0][0] == heading:
                return table
        raise AssertionError(f"no table headed {heading!r}; headers {[t[0] for t in self.tables]}")

    def figure(self, title_part: str) -> np.ndarray:
        """Pixels of the first figure whose title contains ``title_part``."""
        for title, pixels in self.figures:
            if title_part in title:
                return pixels
        raise AssertionError(f"no figure titled ~{title_part!r}; {[t for t, _ in self.figures]}")


class _Parser(HTMLParser):
    def __init__(self, report: Report) -> None:
        super().__init__()
        self.report = report
        self.cell: list[str] | None = None
        self.heading: list[str] | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        values = dict(attrs)
        if tag == "table":
            self.report.tables.append([])
        elif tag == "tr":
            self.report.tables[-1].append([])
        elif tag in ("td", "th"):
            self.cell = []
        elif tag in ("h1", "h2"):
            self.heading = []
        elif tag == "img":
            source = values.get("src") or ""
            png = base64.b64decode(source.split("base64,", 1)[1])
            pixels = matplotlib.image.imread(io.BytesIO(png), format="png")
            self.report.figures.append((values.get("alt") or "", pixels))

    def handle_endtag(self, tag: str) -> None:
        if tag in ("td", "th") and self.cell is not None:
            self.report.tables[-1][-1].append("".join(self.cell).strip())
            self.cell = None
        elif tag in ("h1", "h2") and self.heading is not None:
            self.report.headings.append("".join(self.heading).strip())
            self.heading = None

    def handle_data(self, data: str) -> None:
        for part in (self.cell, self.heading):
            if part is not None:
                part.append(data)


def read_report(path: Path) -> Report:
    """Parse the report at ``path``; every embedded PNG is decoded (a broken one raises)."""
    report = Report()
    _Parser(report).feed(path.read_text(encoding="utf-8"))
    return report


def assert_drawn(pixels: np.ndarray, min_size: int = 200) -> None:
    """The image is at least ``min_size`` pixels each way and not one flat colour."""
    assert min(pixels.shape[:2]) >= min_size, pixels.shape
    assert float(np.std(pixels[..., :3])) > 0.01, "blank figure"
