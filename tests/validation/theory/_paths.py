"""Puts tools/ and tools/theory/ on sys.path for the tests (found relative to this file)."""
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
TOOLS = os.path.join(ROOT, "tools")
for p in (TOOLS, os.path.join(TOOLS, "theory")):
    if p not in sys.path:
        sys.path.insert(0, p)
