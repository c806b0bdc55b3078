#!/usr/bin/env python3
"""The layout page (docs/layout.md) says where each part of the tree lives; this checks what of it
can be checked:

- every folder its table names exists (a line's first word, a path ending in '/'; a run of
  folders after it counts each one: "tests/unit/, integration/, validation/" names three beside
  each other, "docs/figures/, docs/tables/" two whole paths);
- every plugin folder under plugins/ is named in it;
- a plugin that declares keys of its own (a `KeyDeclarations` in its sources) declares them in a
  header named <something>_keys.hpp, as the page says.

Exit 0 with "layout: N folders and M plugins as docs/layout.md says"; exit 1 with each claim that
does not hold.

    /usr/bin/python3 core/scripts/check_layout.py [--root DIR]
"""
import argparse
import pathlib
import re
import sys

FOLDER = re.compile(r"([A-Za-z0-9_.-]+(?:/[A-Za-z0-9_.-]+)*/)")


def table(text):
    """The lines of the page's first fenced block."""
    lines, inside = [], False
    for line in text.splitlines():
        if line.startswith("```"):
            if inside:
                break
            inside = True
            continue
        if inside:
            lines.append(line)
    return lines


def named_folders(lines):
    """The folders the table's lines start with, siblings included."""
    folders = []
    for line in lines:
        if not line or line[0] == " ":
            continue
        head = line.split("  ")[0]  # the path column ends at the first run of spaces
        first = FOLDER.match(head)
        if not first:
            continue
        folders.append(first.group(1))
        parent = first.group(1).rstrip("/").rsplit("/", 1)[0] + "/" if "/" in first.group(1).rstrip("/") else ""
        # A one-word sibling sits beside the first folder; a longer one is a whole path.
        for sibling in re.findall(r",\s*" + FOLDER.pattern, head):
            folders.append(sibling if sibling.count("/") > 1 else parent + sibling)
    return folders


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--root", default=str(pathlib.Path(__file__).resolve().parents[2]))
    root = pathlib.Path(p.parse_args().root)
    text = (root / "docs" / "layout.md").read_text()
    problems = []
    folders = named_folders(table(text))
    for folder in folders:
        if not (root / folder).is_dir():
            problems.append(f"docs/layout.md names {folder}, which does not exist")
    plugins = sorted(d for d in (root / "plugins").iterdir() if d.is_dir())
    for d in plugins:
        if f"{d.name}/" not in text:
            problems.append(f"plugins/{d.name}/ is not named in docs/layout.md")
        sources = [f for f in d.iterdir() if f.suffix in (".hpp", ".cpp")]
        declaring = [f for f in sources if "KeyDeclarations" in f.read_text()]
        if declaring and not any(f.name.endswith("_keys.hpp") for f in declaring):
            problems.append(f"plugins/{d.name}/ declares keys in {', '.join(f.name for f in declaring)}, "
                            "not in a <name>_keys.hpp")
    for line in problems:
        print(line)
    if problems:
        return 1
    print(f"layout: {len(folders)} folders and {len(plugins)} plugins as docs/layout.md says")
    return 0


if __name__ == "__main__":
    sys.exit(main())
