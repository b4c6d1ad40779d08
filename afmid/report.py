"""Self-contained reports: one HTML file with its figures embedded, and Markdown.

A :class:`Report` is a list of sections, each with paragraphs, key-value tables
(numbers with their uncertainty and unit) and matplotlib figures.  ``write(outdir)``
renders ``report.html`` (figures as base64 PNG, inline CSS, no external links: it
opens offline in any browser) and ``report.md`` (figures as PNG files beside it),
atomically, refusing to overwrite unless asked.
"""

from __future__ import annotations

import base64
import html
import io
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import quote

from .errors import DataError
from .export import atomic_write_bytes, atomic_write_text

_CSS = """
body { font-family: system-ui, sans-serif; max-width: 60rem; margin: 2rem auto;
       padding: 0 1rem; color: #222; line-height: 1.45; }
h1 { border-bottom: 2px solid #446; padding-bottom: .3rem; }
h2 { margin-top: 2.2rem; color: #335; }
table { border-collapse: collapse; margin: .8rem 0; }
td, th { border: 1px solid #ccd; padding: .25rem .6rem; text-align: left; }
th { background: #eef; }
td.num { font-variant-numeric: tabular-nums; text-align: right; }
figure { margin: 1rem 0; }
figure img { max-width: 100%; border: 1px solid #dde; }
figcaption { font-size: .9rem; color: #555; }
pre { background: #f6f6fa; padding: .6rem; overflow-x: auto; font-size: .85rem; }
.warn { background: #fff4e0; border-left: 4px solid #e90; padding: .4rem .8rem; }
"""


# Marks on <body> how many figures the browser decoded: a headless browser test
# (and a reader's devtools) can tell that every figure rendered.
_RENDER_CHECK = """<script>window.addEventListener('load', function () {
  var images = document.images, shown = 0;
  for (var k = 0; k < images.length; k++) {
    if (images[k].complete && images[k].naturalWidth > 0) { shown++; }
  }
  document.body.setAttribute('data-figures-rendered', shown + '/' + images.length);
});</script>"""


def format_quantity(value, stderr=None, unit="", digits=4) -> str:
    """'1.234e-08 +/- 2.1e-10 m' style text; 'n/a' for None/NaN."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "n/a"
    if isinstance(value, str):
        return value
    text = f"{value:.{digits}g}"
    if stderr is not None and math.isfinite(stderr):
        text += f" +/- {stderr:.2g}"
    return f"{text} {unit}".strip()


@dataclass
class Section:
    title: str
    paragraphs: list = field(default_factory=list)
    tables: list = field(default_factory=list)        # (caption, [(name, text), ...])
    figures: list = field(default_factory=list)       # (name, caption, png bytes)
    warnings: list = field(default_factory=list)

    def text(self, paragraph):
        self.paragraphs.append(str(paragraph))
        return self

    def table(self, caption, rows):
        self.tables.append((caption, [(str(k), str(v)) for k, v in rows]))
        return self

    def figure(self, name, caption, fig):
        """Add a matplotlib figure (rendered to PNG now, then closed)."""
        import matplotlib.pyplot as plt
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=90, bbox_inches="tight")
        plt.close(fig)
        self.figures.append((name, caption, buffer.getvalue()))
        return self


@dataclass
class Report:
    title: str
    intro: str = ""
    sections: list = field(default_factory=list)

    def section(self, title) -> Section:
        section = Section(title)
        self.sections.append(section)
        return section

    # ------------------------------------------------------------------ HTML

    def to_html(self) -> str:
        parts = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'>",
                 f"<title>{html.escape(self.title)}</title><style>{_CSS}</style></head><body>",
                 f"<h1>{html.escape(self.title)}</h1>"]
        if self.intro:
            parts.append(f"<p>{html.escape(self.intro)}</p>")
        for section in self.sections:
            parts += _html_section(section)
        parts.append(_RENDER_CHECK)
        parts.append("</body></html>")
        return "\n".join(parts)

    # ------------------------------------------------------------------ Markdown

    def to_markdown(self, figure_dir="figures") -> str:
        """The report as Markdown: every text (titles, file names, labels, warnings,
        table cells, captions) escaped by :func:`markdown_escape`; multi-line text in
        a code fence longer than any backtick run inside it."""
        lines = [f"# {markdown_escape(self.title)}", ""]
        if self.intro:
            lines += [markdown_escape(self.intro), ""]
        for section in self.sections:
            lines += _markdown_section(section, figure_dir)
        return "\n".join(lines)

    def write(self, outdir, *, figure_dir="figures") -> dict:
        """Write report.html, report.md and the Markdown's PNG files into ``outdir``."""
        outdir = Path(outdir)
        _check_figure_names(self.sections)
        (outdir / figure_dir).mkdir(parents=True, exist_ok=True)
        for section in self.sections:
            for name, _, png in section.figures:
                atomic_write_bytes(outdir / figure_dir / f"{name}.png", png)
        html_path = atomic_write_text(outdir / "report.html", self.to_html())
        md_path = atomic_write_text(outdir / "report.md", self.to_markdown(figure_dir))
        return {"html": html_path, "markdown": md_path}


# Markdown's (CommonMark's) backslash-escapable punctuation that can start markup
# (emphasis, links, headings, lists, tables, HTML, entities); a backslash before any
# of them shows it literally
_MARKDOWN_SPECIAL = re.compile(r"([\\`*_{}\[\]<>()#+\-.!|&~=\"'^$:;%?])")


def markdown_escape(text) -> str:
    """``text`` shown literally in Markdown: each special character backslash-escaped
    and line breaks as spaces (a line break could start a heading or end a table row).

    Examples
    --------
    >>> print(markdown_escape("a_b.csv"))
    a\\_b\\.csv
    """
    return _MARKDOWN_SPECIAL.sub(r"\\\1", " ".join(str(text).splitlines()))


def _code_block(text):
    """``text`` verbatim in a fenced block whose fence outgrows its backtick runs."""
    longest = max((len(run) for run in re.findall(r"`+", text)), default=0)
    fence = "`" * max(3, longest + 1)
    return [fence, text, fence, ""]


def _markdown_section(section, figure_dir):
    lines = [f"## {markdown_escape(section.title)}", ""]
    for warning in section.warnings:
        lines += [f"> **Warning:** {markdown_escape(warning)}", ""]
    for paragraph in section.paragraphs:
        lines += (_code_block(paragraph) if "\n" in paragraph
                  else [markdown_escape(paragraph), ""])
    for caption, rows in section.tables:
        lines += [f"**{markdown_escape(caption)}**", "", "| quantity | value |", "|---|---|"]
        lines += [f"| {markdown_escape(k)} | {markdown_escape(v)} |" for k, v in rows] + [""]
    for name, caption, _ in section.figures:
        target = quote(f"{figure_dir}/{name}.png")       # a name with spaces or ( ) stays one link
        lines += [f"![{markdown_escape(caption)}]({target})", "",
                  f"*{markdown_escape(caption)}*", ""]
    return lines


def _check_figure_names(sections):
    """Two figures of one name would share one PNG file: refuse rather than lose one."""
    seen = set()
    for section in sections:
        for name, _, _ in section.figures:
            if name in seen:
                raise DataError(f"two report figures are named {name!r}; each needs its own "
                                "file")
            seen.add(name)


def _html_section(section):
    parts = [f"<section><h2>{html.escape(section.title)}</h2>"]
    for warning in section.warnings:
        parts.append(f"<p class='warn'>{html.escape(warning)}</p>")
    for paragraph in section.paragraphs:
        tag = "pre" if "\n" in paragraph else "p"     # reports and tables keep their layout
        parts.append(f"<{tag}>{html.escape(paragraph)}</{tag}>")
    for caption, rows in section.tables:
        body = "".join(f"<tr><td>{html.escape(k)}</td><td class='num'>{html.escape(v)}</td></tr>"
                       for k, v in rows)
        parts.append(f"<table><caption>{html.escape(caption)}</caption>"
                     f"<tr><th>quantity</th><th>value</th></tr>{body}</table>")
    for name, caption, png in section.figures:
        data = base64.b64encode(png).decode("ascii")
        parts.append(f"<figure id='{html.escape(name)}'><img alt='{html.escape(caption)}' "
                     f"src='data:image/png;base64,{data}'><figcaption>{html.escape(caption)}"
                     "</figcaption></figure>")
    parts.append("</section>")
    return parts
