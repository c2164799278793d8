# The compiled module: its public names are re-exported, and typed, by
# capsize/__init__.pyi and capsize/roll.pyi; the private helpers that the
# Python layer calls are typed loosely here.
from typing import Any

def __getattr__(name: str) -> Any: ...
