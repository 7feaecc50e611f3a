"""Tables and formatted quantities for the reports.

Everything returns an :class:`IPython.display.HTML` object (or a string) so a
notebook cell shows it with a bare expression. Numbers use ASCII minus signs
and fixed decimals, so the same text can be found again with ``pdftotext``.
Labels are the paper's 1-based ones (s1..sm, p1..pk, q1..qn).
"""

from __future__ import annotations

import html
from typing import Any, Iterable, Sequence

import numpy as np
from IPython.display import HTML, Markdown

from ..polytope import Polytope


def num(x: float, prec: int = 4) -> str:
    """Fixed-point text with an ASCII minus and no negative zero."""
    v = float(x)
    if not np.isfinite(v):
        return "inf" if v > 0 else ("-inf" if v < 0 else "nan")
    s = f"{v:.{prec}f}"
    return s[1:] if s.startswith("-") and float(s) == 0 else s


def vec(v: Iterable[float], prec: int = 4) -> str:
    return "(" + ", ".join(num(x, prec) for x in v) + ")"


def latex_sci(x: float, prec: int = 1) -> str:
    r"""LaTeX scientific notation, ``3.6\times10^{-17}`` (``0`` for zero)."""
    v = float(x)
    if v == 0 or not np.isfinite(v):
        return num(v, prec)
    m, e = f"{v:.{prec}e}".split("e")
    return rf"{m}\times10^{{{int(e)}}}"


def latex_matrix(M: np.ndarray, prec: int = 4) -> str:
    r"""A matrix as LaTeX ``\begin{bmatrix}`` (for display maths in Markdown)."""
    M = np.atleast_2d(np.asarray(M, dtype=float))
    rows = [" & ".join(num(x, prec) for x in r) for r in M]
    return r"\begin{bmatrix}" + r" \\ ".join(rows) + r"\end{bmatrix}"


def linear_combination(coef: Iterable[float], names: Sequence[str], prec: int = 4) -> str:
    """LaTeX for sum coef_i name_i: ``-\\dot s_1 + 0.5\\,\\dot s_2``."""
    out = []
    for c, name in zip(coef, names):
        if abs(c) < 1e-12:
            continue
        mag = "" if abs(abs(c) - 1) < 1e-12 else f"{abs(c):.{prec}g}\\,"
        sign = "-" if c < 0 else ("+" if out else "")
        out.append(f"{sign} {mag}{name}".strip())
    return " ".join(out) or "0"


def design_name(source: str) -> str:
    """A shipped design's name, or the file path as given."""
    from pathlib import Path

    p = Path(source)
    return p.stem if "site-packages" in p.parts or "designs" in p.parts else source


def limits_text(lo: Sequence[float], hi: Sequence[float], symbol: str) -> str:
    """"lo ≤ symbol1 ≤ hi, ..." per tendon. Within one inequality the spaces
    do not break (U+00A0) and the minus is U+2212, after which a line does not
    break: a line ends only between two inequalities."""
    nb = "\u00a0"
    return ", ".join(f"{float(a):g}{nb}≤{nb}{symbol}{i + 1}{nb}≤{nb}{float(b):g}".replace("-", "\u2212")
                     for i, (a, b) in enumerate(zip(lo, hi)))


def speed_limits(s_min: Sequence[float] | None, s_max: Sequence[float]) -> str:
    """:func:`limits_text` of the tendon speeds ṡi; without ``s_min`` the
    limits are symmetric, -s_max ≤ ṡi ≤ s_max."""
    lo = [-float(x) for x in s_max] if s_min is None else s_min
    return limits_text(lo, s_max, "ṡ")


def isotropy_criterion(d: int, n: int) -> str:
    """The isotropy condition that applies (LaTeX): eq. 10, c²AᵀA = JᵀJ, for a
    square Jacobian; the sphere criterion J(AᵀA)⁻¹Jᵀ = c²I when the tip moves
    in fewer dimensions than the finger has joints (d < n), where JᵀJ is
    singular and eq. 10 cannot hold."""
    return "c^2A^TA = J^TJ" if d == n else "J(A^TA)^{-1}J^T = c^2 I"


def isotropy_c_wording(isotropic: bool, d: int, n: int) -> str:
    """What the reported c is (Markdown): the isotropy constant when the
    finger is isotropic; otherwise, for d = n, the Frobenius least-squares
    fit of c²AᵀA to JᵀJ, and for d < n the c of the sphere criterion,
    c² = tr(J(AᵀA)⁻¹Jᵀ)/d, the mean squared semi-axis of the ellipsoid."""
    if isotropic:
        return "c"
    if d == n:
        return "least-squares c (the Frobenius fit of $c^2A^TA$ to $J^TJ$)"
    return ("c of the sphere criterion, $c^2 = \\operatorname{tr}(J(A^TA)^{-1}J^T)/d$ "
            "(the mean squared semi-axis of the ellipsoid)")


def md(text: str) -> Markdown:
    """Prose with computed numbers (Markdown, maths in $...$)."""
    return Markdown(text)


def table(header: Sequence[str], rows: Iterable[Sequence[object]], caption: str | None = None,
          css: str = "", row_classes: Sequence[str] | None = None,
          groups: Sequence[tuple[str, int]] | None = None) -> HTML:
    """An HTML table; cells are escaped unless they are already HTML
    (wrap them in :class:`Raw`); an underscore is a place a line may break
    (``<wbr>``), so a long design name wraps there in a narrow column rather
    than widen the table past the page. ``groups`` adds a first header row of
    (title, number of columns spanned)."""
    def cell(c: object, tag: str) -> str:
        text = c.html if isinstance(c, Raw) else html.escape(str(c)).replace("_", "_<wbr>")
        return f"<{tag}>{text}</{tag}>"

    out = [f'<table class="tendon-table {css}">']
    if caption:
        out.append(f"<caption>{caption}</caption>")
    out.append("<thead>")
    if groups:
        out.append('<tr class="group">' + "".join(
            f'<th colspan="{k}">{html.escape(t)}</th>' for t, k in groups) + "</tr>")
    out.append("<tr>" + "".join(cell(h, "th") for h in header) + "</tr></thead><tbody>")
    for i, r in enumerate(rows):
        cls = f' class="{row_classes[i]}"' if row_classes and row_classes[i] else ""
        out.append(f"<tr{cls}>" + "".join(cell(c, "td") for c in r) + "</tr>")
    out.append("</tbody></table>")
    return HTML("".join(out))


def side_by_side(*tables: HTML) -> HTML:
    """Tables next to each other while the page is wide enough for them,
    else one below the other (two short tables would leave half a page empty)."""
    return HTML('<div class="table-row">' + "".join(t.data for t in tables) + "</div>")


def keep_together(*parts: str) -> HTML:
    """HTML pieces (a heading, its paragraph, a figure) printed on one page."""
    return HTML('<div class="keep-together">' + "".join(parts) + "</div>")


class Raw:
    """A table cell holding HTML markup."""

    def __init__(self, markup: str) -> None:
        self.html = markup


def sub(name: str, index: str) -> Raw:
    """``v<sub>a</sub>``-style cell."""
    return Raw(f"{html.escape(name)}<sub>{html.escape(index)}</sub>")


def matrix_table(M: np.ndarray, row_labels: Sequence[str], col_labels: Sequence[str],
                 caption: str | None = None, prec: int = 4) -> HTML:
    M = np.atleast_2d(np.asarray(M, dtype=float))
    return table([""] + list(col_labels),
                 ([lab] + [num(x, prec) for x in r] for lab, r in zip(row_labels, M)),
                 caption, css="matrix")


def vertex_table(V: np.ndarray, coords: Sequence[str], caption: str | None = None,
                 labels: Sequence[str] | None = None, prec: int = 4) -> HTML:
    """One row per vertex: label, coordinates, norm."""
    labels = labels or [f"p{i + 1}" for i in range(len(V))]
    rows = ([lab] + [num(x, prec) for x in v] + [num(np.linalg.norm(v), prec)]
            for lab, v in zip(labels, V))
    return table(["vertex"] + list(coords) + ["norm"], rows, caption, css="vertices")


def facet_table(P: Polytope, coords: Sequence[str], caption: str | None = None,
                labels: Sequence[str] | None = None, prec: int = 4) -> HTML:
    """One row per facet: outward unit normal, distance from the origin, and
    the (1-based) vertices on it. The smallest distance is v_a (eq. 17)."""
    labels = labels or [f"p{i + 1}" for i in range(len(P.vertices))]
    h_min = float(np.min(P.offsets)) if len(P.offsets) else 0.0
    rows, classes = [], []
    for f, (nrm, h) in enumerate(zip(P.normals, P.offsets)):
        rows.append([f"F{f + 1}"] + [num(x, prec) for x in nrm] + [num(h, prec),
                    " ".join(labels[i] for i in P.facet_vertices[f])])
        classes.append("closest" if abs(h - h_min) <= 1e-9 * max(1.0, h_min) else "")
    header = ["facet"] + [f"n_{c}" for c in coords] + ["distance h", "vertices on it"]
    return table(header, rows, caption, css="facets", row_classes=classes)


def comparison_table(computed: np.ndarray, printed: np.ndarray, labels: Sequence[str],
                     coords: Sequence[str], tol: float, caption: str | None = None,
                     prec: int = 4) -> HTML:
    """Computed and printed coordinates side by side with the largest absolute
    coordinate difference per row; rows beyond ``tol`` are marked. A row whose
    computed vertex is missing (NaN) shows dashes."""
    rows, classes = [], []
    for lab, c, p in zip(labels, computed, printed):
        c = np.asarray(c, dtype=float)
        diff = float(np.max(np.abs(c - np.asarray(p)))) if np.all(np.isfinite(c)) else np.inf
        ok = diff <= tol
        rows.append([lab] + [num(x, prec) if np.isfinite(x) else "-" for x in c]
                    + [num(x, prec) for x in p]
                    + [f"{diff:.1e}" if np.isfinite(diff) else "-", verdict_badge(ok, "ok", "differs")])
        classes.append("" if ok else "fail")
    header = ["vertex"] + list(coords) * 2 + ["max |diff|", f"≤ {tol:g}"]
    groups = [("", 1), ("computed", len(coords)), ("printed in the paper", len(coords)), ("", 2)]
    return table(header, rows, caption, css="comparison", row_classes=classes, groups=groups)


def check_table(checks: Sequence[Any], what: str, caption: str | None = None,
                css: str = "") -> HTML:
    """The nightly checks (:class:`tendon.reporting.golden.Check`), one row each,
    failed rows marked; ``what`` heads the first column."""
    rows = [[c.design, c.quantity, c.golden, c.computed,
             f"{c.difference:.2e}" if np.isfinite(c.difference) else "inf", f"{c.tol:g}",
             verdict_badge(c.passed)] for c in checks]
    return table([what, "quantity", "golden", "computed", "difference", "tol", "result"], rows,
                 caption=caption, css=css, row_classes=["" if c.passed else "fail" for c in checks])


def verdict_badge(ok: bool, yes: str = "PASS", no: str = "FAIL") -> Raw:
    return Raw(f'<span class="badge {"pass" if ok else "fail"}">{yes if ok else no}</span>')


__all__ = ["num", "vec", "isotropy_criterion", "isotropy_c_wording", "linear_combination", "design_name", "speed_limits", "latex_matrix", "md", "table", "Raw", "sub", "matrix_table",
           "vertex_table", "facet_table", "side_by_side", "keep_together",
           "comparison_table", "check_table", "verdict_badge"]
