"""Every relative link in README.md and docs/*.md points to a file of the
repository, and every #anchor to a heading of that file (GitHub's slugs)."""
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "bench" / "README.md"]
LINK = re.compile(r"\]\(([^)\s]+)\)")


def slug(heading):
    """GitHub's anchor of a Markdown heading."""
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(page):
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    return {slug(h) for h in re.findall(r"^#{1,6} (.+)$", text, flags=re.M)}


def test_slug_is_githubs():
    assert slug("A 400 Hz gyro loop") == "a-400-hz-gyro-loop"
    assert slug("Saved Functions (`generated/casadi/NAME.casadi`)") == "saved-functions-generatedcasadinamecasadi"


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_relative_links_resolve(page):
    broken = []
    for target in LINK.findall(page.read_text()):
        if re.match(r"[a-z]+:", target):
            continue
        path, _, anchor = target.partition("#")
        dest = (page.parent / path).resolve() if path else page
        if not dest.exists():
            broken.append(target)
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            broken.append(target)
    assert not broken, f"{page.name}: broken links {broken}"


def test_python_guide_points_to_the_function_list():
    """docs/python.md's pointer to the list of functions lands on a section that lists them all."""
    import json
    names = set(json.loads((ROOT / "generated" / "opcount.json").read_text()))
    target = re.search(r"\[Registered functions\]\((derivations\.md)#([\w-]+)\)", (ROOT / "docs" / "python.md").read_text())
    assert target, "docs/python.md: no link to the function list"
    text = (ROOT / "docs" / target.group(1)).read_text()
    start = next(m.end() for m in re.finditer(r"^#{1,6} (.+)$", text, flags=re.M) if slug(m.group(1)) == target.group(2))
    section = text[start:text.find("\n## ", start)]
    assert set(re.findall(r"^\| `(\w+)` \|", section, flags=re.M)) == names
