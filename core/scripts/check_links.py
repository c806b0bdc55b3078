#!/usr/bin/env python3
"""Every relative link and image of the Markdown pages resolves.

The pages are README.md, docs/**/*.md and plugins/*/README.md. A link or image `[text](target)`
(and a reference definition `[name]: target`) outside fenced code blocks and code spans must name
a file or directory that exists, relative to the page (or to the repository root when it starts
with `/`); a `#anchor` into a Markdown page (or into the page itself) must be one of its headings
under GitHub's rules: the heading's text without its Markdown, lowercased, punctuation other than
hyphens and underscores dropped, spaces turned into hyphens, and a repeated heading numbered -1,
-2, ... in order. http(s):// and mailto: links are not checked. Exit 0 with "links: N links in M
files resolve"; exit 1 with each broken link as file:line: target.

    /usr/bin/python3 core/scripts/check_links.py [--root DIR]
"""
import argparse
import pathlib
import re
import sys
import urllib.parse

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
ATX = re.compile(r"^ {0,3}(#{1,6})(?:[ \t]+(.*?))?(?:[ \t]+#+)?[ \t]*$")
SETEXT = re.compile(r"^ {0,3}(=+|-+)[ \t]*$")
CODE_SPAN = re.compile(r"(`+)(.+?)\1")
DEFINITION = re.compile(r"^ {0,3}\[([^\]]+)\]:[ \t]*(<[^>]*>|\S+)")
HTML_ANCHOR = re.compile(r"<a\s[^>]*(?:name|id)\s*=\s*[\"']([^\"']+)[\"']", re.I)
SKIPPED = ("http://", "https://", "mailto:")


def pages(root):
    found = [root / "README.md", *sorted(root.glob("docs/**/*.md")), *sorted(root.glob("plugins/*/README.md"))]
    return [p for p in found if p.is_file()]


def prose_lines(text):
    """(line number, line) of every line outside fenced code blocks."""
    fence = None
    for number, line in enumerate(text.splitlines(), 1):
        m = FENCE.match(line)
        if fence is None:
            if m:
                fence = m.group(1)
                continue
            yield number, line
        elif m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence) and not line.strip()[len(m.group(1)):]:
            fence = None


def plain(heading):
    """A heading's text as GitHub renders it: links by their text, no code marks or emphasis."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)
    text = re.sub(r"<[^>]+>", "", text)
    text = text.replace("`", "")
    return re.sub(r"(\*+|(?<!\w)_+|_+(?!\w))", "", text)


def slug(heading):
    text = plain(heading).strip().lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path, cache={}):
    if path not in cache:
        seen, found, previous = {}, set(), None
        for _, line in prose_lines(path.read_text(encoding="utf-8")):
            heading = None
            m = ATX.match(line)
            if m:
                heading = m.group(2) or ""
            elif SETEXT.match(line) and previous and previous.strip() and not ATX.match(previous) \
                    and not previous.lstrip().startswith(("|", "-", "*", ">")):
                heading = previous.strip()
            if heading is not None:
                base = name = slug(heading)
                while name in seen:  # github-slugger: a repeated slug gets -1, -2, ...
                    seen[base] += 1
                    name = f"{base}-{seen[base]}"
                seen[name] = 0
                found.add(name)
            found.update(a.lower() for a in HTML_ANCHOR.findall(line))
            previous = line
        cache[path] = found
    return cache[path]


def targets(line):
    """The targets of the inline links and images of a line, code spans removed."""
    line = CODE_SPAN.sub(lambda m: " " * len(m.group(0)), line)
    m = DEFINITION.match(line)
    if m:
        yield m.group(2).strip("<>")
        return
    start = 0
    while True:
        i = line.find("](", start)
        if i < 0:
            return
        j, depth = i + 2, 1
        while j < len(line) and depth:
            depth += {"(": 1, ")": -1}.get(line[j], 0)
            j += 1
        inside = line[i + 2:j - 1].strip() if depth == 0 else ""
        start = j
        if inside.startswith("<"):
            yield inside[1:inside.find(">")] if ">" in inside else inside[1:]
        elif inside:
            yield inside.split()[0]


def broken(root, page, target):
    """Why target, a link on page, does not resolve; None when it does."""
    if target.lower().startswith(SKIPPED):
        return None
    path, _, anchor = target.partition("#")
    path = urllib.parse.unquote(path)
    if not path:
        file = page
    elif path.startswith("/"):
        file = root / path.lstrip("/")
    else:
        file = page.parent / path
    if not file.exists():
        return "no such file"
    if anchor and file.is_file() and file.suffix.lower() == ".md":
        if urllib.parse.unquote(anchor).lower() not in anchors(file.resolve()):
            return "no such heading"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=str(pathlib.Path(__file__).resolve().parents[2]))
    args = parser.parse_args()
    root = pathlib.Path(args.root).resolve()
    files, links, bad = pages(root), 0, []
    for page in files:
        for number, line in prose_lines(page.read_text(encoding="utf-8")):
            for target in targets(line):
                if target.lower().startswith(SKIPPED):
                    continue
                links += 1
                why = broken(root, page, target)
                if why:
                    bad.append(f"{page.relative_to(root)}:{number}: {target} ({why})")
    if bad:
        print("links that do not resolve:\n  " + "\n  ".join(bad))
        return 1
    print(f"links: {links} links in {len(files)} files resolve")
    return 0


if __name__ == "__main__":
    sys.exit(main())
