"""aeroform's exceptions (the native module raises them too)."""
from __future__ import annotations

import json
from typing import NamedTuple


class Diagnostic(NamedTuple):
    """One problem with a scene, located as the command line locates it."""

    file: str  #: the scene path, or "--set KEY=VALUE" for an override
    line: int  #: 1-based; 0 when the problem has no single place
    column: int
    key: str  #: the dotted key, e.g. "physics.altitude_km"
    message: str
    text: str  #: "file:line:column: key: message", as the command line prints it

    def __str__(self) -> str:
        return self.text


class SceneError(ValueError):
    """A scene that cannot be flown: every diagnostic, as the command line prints them."""

    def __init__(self, message: str, diagnostics=()):
        super().__init__(message)
        self.diagnostics: list[Diagnostic] = [Diagnostic(*d) for d in diagnostics]


class RunError(RuntimeError):
    """A run that could not go on or failed on valid input, with the message the command line
    prints; `summary` is its summary.json as a dict when it wrote one (with out=, the file is there
    too), else None."""

    def __init__(self, message: str, summary_json: str = ""):
        super().__init__(message)
        self.summary: dict | None = json.loads(summary_json) if summary_json else None
