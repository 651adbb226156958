"""The one place reports are rendered: jinja2 templates in reports/templates/ with one stylesheet
(report.css, inlined into every page so that a page is one self-contained file) and the one verdict
vocabulary (reports/vocabulary.py). Every report page goes through here: reports/latest, reports/paper
and reports/trade (make_report.py), reports/study (validation/study/study_html.py) and
reports/acceptance/<solver> (validation/acceptance/).

    render.html("report.html.j2", **view)      -> str, every value escaped unless it is Markup
    render.markdown("report.md.j2", **view)    -> str, every value Markdown-escaped unless it is Markup
    render.fragment("study_parts.html.j2", "choice", **kwargs)   -> str, one macro of a template

Filters: verdict_tone (the colour class of a verdict), md (Markdown escape), code (an inline code span),
plural ("3 checks"), wbr (an id that wraps only after its '_' and '.'). Globals: vocabulary (the module), stylesheet (report.css).
Debian's python3-jinja2 (scripts/install_deps.sh).
"""

import re
from pathlib import Path

import jinja2
from markupsafe import Markup

from reports import vocabulary

TEMPLATES = Path(__file__).resolve().parent / "templates"


def plural(n, word, many=None):
    return f"{n} {word}" if n == 1 else f"{n} {many or word + 's'}"


def md_escape(text):
    """Markdown/HTML specials escaped, kept on one line (safe in a table cell): ids like a_b_c and notes
    like "x < y | z" show literally."""
    text = re.sub(r"\s*\n\s*", " ", str(text))
    text = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return re.sub(r"([\\`*_\[\]|#])", r"\\\1", text)


def md_code(text):
    """An inline code span (ids): shown literally; a backtick would end it, a pipe would split a cell."""
    return Markup("`" + str(text).replace("`", "'").replace("|", "\\|") + "`")


def breakable(text):
    """An id that may wrap after its '_' and '.' only (not inside a word): escaped, with <wbr>."""
    return Markup(re.sub(r"([_.])", r"\1<wbr>", str(Markup.escape(text))))


def _finalize_markdown(value):
    if value is None:
        return ""
    return value if isinstance(value, Markup) else md_escape(value)


def _environment(markdown):
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATES)), undefined=jinja2.StrictUndefined,
                             autoescape=not markdown, trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
                             finalize=_finalize_markdown if markdown else None)
    env.filters.update(verdict_tone=vocabulary.tone, md=lambda t: Markup(md_escape(t)), code=md_code, plural=plural, wbr=breakable)
    env.globals.update(vocabulary=vocabulary, stylesheet=Markup((TEMPLATES / "report.css").read_text(encoding="utf-8")))
    return env


_HTML, _MARKDOWN = _environment(False), _environment(True)


def html(template, **view):
    return _HTML.get_template(template).render(**view)


def fragment(template, macro, **kwargs):
    """A piece of a page: one macro of a template, called with kwargs (HTML, escaped)."""
    return str(getattr(_HTML.get_template(template).module, macro)(**kwargs))


def markdown(template, **view):
    """The Markdown page; runs of blank lines collapsed to one (a block may be generous with them)."""
    text = _MARKDOWN.get_template(template).render(**view)
    return re.sub(r"\n{3,}", "\n\n", text).lstrip("\n")


def legend(verdicts):
    """[(word, meaning, tone)] of the vocabulary's words that occur in `verdicts`, in its order."""
    found = set(verdicts)
    return [(v, vocabulary.MEANING[v], vocabulary.tone(v)) for v in vocabulary.VERDICTS if v in found]
