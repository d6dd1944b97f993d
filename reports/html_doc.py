"""A small self-contained HTML document: headings, tables, notes and base64-embedded figures."""
import base64
import html
import os

STYLE = """
body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;max-width:1100px;margin:1.5em auto;
 padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.6em;border-bottom:2px solid #1f77b4;padding-bottom:.2em}
h2{font-size:1.25em;margin-top:1.6em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:.6em 0;font-size:.85em}
td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left;vertical-align:top}
th{background:#f0f4f8}
td.mono{font-family:ui-monospace,monospace;word-break:break-all}
p.note{color:#8a5a00;background:#fff6e0;padding:.3em .6em;border-left:3px solid #e0a000}
p.key{font-weight:600}
figure{margin:1em 0}
figure img{max-width:100%}
figcaption{font-size:.85em;color:#555}
pre{background:#f6f6f6;padding:.6em;overflow-x:auto;font-size:.8em}
nav a{margin-right:.8em}
"""


class Document:
    def __init__(self):
        self.title = "Sortie report"
        self.parts = []
        self.sections = []
        self.figures = []

    def heading(self, text):
        anchor = "s" + str(len(self.sections))
        self.sections.append((anchor, text))
        self.parts.append(f'<h2 id="{anchor}">{html.escape(text)}</h2>')

    def para(self, text, cls=None):
        c = f' class="{cls}"' if cls else ""
        self.parts.append(f"<p{c}>{html.escape(text)}</p>")

    def note(self, text):
        self.para(text, cls="note")

    def table(self, header, rows, mono=False):
        td = '<td class="mono">' if mono else "<td>"
        out = ["<table><tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in header) + "</tr>"]
        for r in rows:
            out.append("<tr>" + "".join(f"{td}{html.escape(str(c))}</td>" for c in r) + "</tr>")
        out.append("</table>")
        self.parts.append("\n".join(out))

    def details(self, summary, body):
        self.parts.append(f"<details><summary>{html.escape(summary)}</summary><pre>{html.escape(body)}</pre>"
                          "</details>")

    def figure(self, path, caption):
        if not path:
            return
        with open(path, "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
        name = os.path.basename(path)
        self.figures.append(name)
        self.parts.append(f'<figure><img alt="{html.escape(name)}" src="data:image/png;base64,{data}">'
                          f"<figcaption>{html.escape(caption)} ({html.escape(name)})</figcaption></figure>")

    def write(self, path):
        nav = " ".join(f'<a href="#{a}">{html.escape(t)}</a>' for a, t in self.sections)
        page = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
                f"<title>{html.escape(self.title)}</title><style>{STYLE}</style></head><body>",
                f"<h1>{html.escape(self.title)}</h1>", f"<nav>{nav}</nav>"] + self.parts + ["</body></html>"]
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(page) + "\n")
