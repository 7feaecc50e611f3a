"""Reports: parametrised notebooks (``notebooks/*.py``) rendered to HTML and
PDF by ``tendon report``. The notebooks hold the prose; the figures, tables
and the rendering pipeline live here so no notebook copies them.

- :mod:`.figures`: matplotlib figures embedded as inline SVG with captions
  (polytopes in 2-D and 3-D, ellipsoids, styles) and the v_a map over
  configurations, for every report; it never chooses matplotlib's backend
  (the renderer gives the kernel a non-interactive one);
- :mod:`.drawing`: the finger at a configuration and its tendon routing;
- :mod:`.paper_examples`, :mod:`.paper_figures`, :mod:`.paper_results`: the
  paper report's own content (the general modules above do not import them);
- :mod:`.tables`: HTML tables and number formatting (paper labels, 1-based);
- :mod:`.golden`: the nightly suite and its comparison with golden values;
- :mod:`.render`: papermill -> nbconvert HTML -> chromium PDF, atomically;
- :mod:`.command`: the ``tendon report`` subcommand.
"""

from __future__ import annotations

from pathlib import Path

from ..design_file import Design, load_design, resolve_design


def repo_path(path: str | Path) -> Path:
    """A path a report's parameter names: as given when it exists or is
    absolute, else relative to the repository root, so a notebook opened in
    JupyterLab (whose working folder is ``notebooks/``) reads the same files
    as ``tendon report`` (run from the root)."""
    p = Path(path)
    if p.is_absolute() or p.exists():
        return p
    from .render import ReportError, find_repo_root

    try:
        return find_repo_root() / p
    except ReportError:
        return p


def design(name_or_path: str | Path) -> Design:
    """Load a design file (a path relative to the working folder or to the
    repository root), or a design shipped with the package by name."""
    p = repo_path(name_or_path)
    return load_design(resolve_design(str(p if p.exists() else name_or_path)))


__all__ = ["design", "repo_path"]
