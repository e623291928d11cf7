"""Paths as the command line takes them, with the checkout's own files as a fallback."""

import os

from . import _native


def resolve(path):
    """``path`` as given when it exists (relative to the working directory), else
    relative to the tat-sumo checkout (so ``routes/town05_short.xml`` works anywhere)."""
    p = os.fspath(path)
    if os.path.exists(p) or os.path.isabs(p):
        return p
    in_root = os.path.join(_native.project_root(), p)
    return in_root if os.path.exists(in_root) else p
