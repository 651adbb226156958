"""Renders an HTML page in Debian's headless chromium at a given window width and reports its
layout: the page's scroll width, every table wider than the box that holds it (the tolerance and
verdict columns would be off screen), and the first screen: each heading of class "first" (what a
report opens with, reports/templates) with the top of its heading and of the table after it, in px
from the top of the page. Used by test_report_layout.py; screenshot() takes a PNG of a page or image."""

import json
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync"]

# Opens every <details> when asked, then writes the measures into the DOM that --dump-dom prints.
PROBE = """<script>
window.addEventListener('load', function () {
  if (OPEN_DETAILS) document.querySelectorAll('details').forEach(function (d) { d.open = true; });
  var doc = document.documentElement, wide = [];
  document.querySelectorAll('table').forEach(function (t) {
    var box = t.parentElement, right = t.getBoundingClientRect().right;
    if (box.scrollWidth > box.clientWidth + 1 || right > window.innerWidth + 1)
      wide.push({first_cell: (t.querySelector('td') || t).textContent.slice(0, 60), width: box.scrollWidth,
                 box: box.clientWidth, right: right});
  });
  var first = [];
  document.querySelectorAll('h2.first').forEach(function (h) {
    var t = h.nextElementSibling;
    while (t && !t.querySelector('table') && t.tagName !== 'TABLE') t = t.nextElementSibling;
    var table = t ? (t.tagName === 'TABLE' ? t : t.querySelector('table')) : null;
    var row = table ? table.querySelector('tbody tr') : null;
    first.push({id: h.id, top: h.getBoundingClientRect().top + window.scrollY,
                table_top: table ? table.getBoundingClientRect().top + window.scrollY : null,
                first_row_bottom: row ? row.getBoundingClientRect().bottom + window.scrollY : null,
                rows: table ? table.querySelectorAll('tbody tr').length : 0});
  });
  var body_first = document.body.firstElementChild;
  var out = document.createElement('pre');
  out.id = 'layout-probe';
  out.textContent = JSON.stringify({scroll_width: doc.scrollWidth, client_width: doc.clientWidth,
                                    inner_width: window.innerWidth, tables: document.querySelectorAll('table').length,
                                    wide_tables: wide, first_screen: first,
                                    first_element: body_first ? body_first.tagName + '#' + body_first.id : ''});
  document.body.appendChild(out);
});
</script>"""


def chromium():
    return shutil.which("chromium") or shutil.which("chromium-browser")


def measure(html_path, width=1280, height=900, open_details=False):
    page = Path(html_path)
    probe = PROBE.replace("OPEN_DETAILS", "true" if open_details else "false")
    html = page.read_text(encoding="utf-8").replace("</body>", probe + "\n</body>", 1)
    with tempfile.TemporaryDirectory(prefix="dem2d_chromium_") as tmp:
        copy = page.parent / f".layout_probe_{page.name}"
        copy.write_text(html, encoding="utf-8")
        try:
            run = subprocess.run([chromium(), *CHROMIUM_FLAGS, f"--user-data-dir={tmp}", f"--window-size={width},{height}",
                                  "--virtual-time-budget=5000", "--dump-dom", copy.resolve().as_uri()],
                                 capture_output=True, text=True, timeout=120)
        finally:
            copy.unlink()
    m = re.search(r'<pre id="layout-probe">(.*?)</pre>', run.stdout, re.S)
    if not m:
        raise RuntimeError(f"chromium printed no layout (exit {run.returncode}): {run.stderr[-2000:]}")
    return json.loads(m.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"))


def screenshot(path, png, width=1280, height=900):
    """A PNG of the page or image at `path` (a file), as headless chromium shows it at width x height."""
    with tempfile.TemporaryDirectory(prefix="dem2d_chromium_") as tmp:
        run = subprocess.run([chromium(), *CHROMIUM_FLAGS, f"--user-data-dir={tmp}", f"--window-size={width},{height}",
                              "--hide-scrollbars", f"--screenshot={Path(png).resolve()}", Path(path).resolve().as_uri()],
                             capture_output=True, text=True, timeout=120)
    if not Path(png).is_file():
        raise RuntimeError(f"chromium wrote no screenshot (exit {run.returncode}): {run.stderr[-2000:]}")
    return Path(png)
