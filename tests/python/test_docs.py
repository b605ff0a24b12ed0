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


def test_every_public_function_has_a_docstring_help_can_show():
    import inspect

    import psd
    import psd.envs
    import psd.stats
    missing = []
    for module in (psd, psd.envs, psd.stats):
        for name in getattr(module, "__all__", None) or [n for n in dir(module) if not n.startswith("_")]:
            obj = getattr(module, name)
            if callable(obj) and (getattr(obj, "__module__", "") or "").startswith("psd"):
                doc = inspect.getdoc(obj) or ""
                if len(doc) < 20:
                    missing.append(f"{module.__name__}.{name}")
    assert not missing
    # the POT-compatible functions show their own text first, not pybind11's C++ signature again
    assert psd.emd.__doc__.startswith("Exact optimal transport") and psd.emd2.__doc__.startswith("Exact optimal")
