"""Every ```python snippet of docs/python.md runs as written, from the repository's root."""
import os
import re

import pytest

from conftest import SOURCE

SNIPPETS = re.findall(r"```python\n(.*?)```", (SOURCE / "docs" / "python.md").read_text(), re.S)
README_SNIPPETS = re.findall(r"```python\n(.*?)```", (SOURCE / "README.md").read_text(), re.S)


def test_the_docs_have_a_snippet_per_task():
    assert len(SNIPPETS) >= 6


@pytest.mark.parametrize("index", range(len(SNIPPETS)))
def test_snippet_runs(index, monkeypatch):
    monkeypatch.chdir(SOURCE)
    exec(compile(SNIPPETS[index], f"docs/python.md snippet {index + 1}", "exec"), {"__name__": "__doc_snippet__"})


@pytest.mark.parametrize("index", range(len(README_SNIPPETS)))
def test_readme_snippet_runs(index, monkeypatch):
    """The README's Python block runs as written, from the repository's root."""
    monkeypatch.chdir(SOURCE)
    exec(compile(README_SNIPPETS[index], f"README.md snippet {index + 1}", "exec"), {"__name__": "__doc_snippet__"})
