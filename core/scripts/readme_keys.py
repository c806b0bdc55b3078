#!/usr/bin/env python3
"""The key tables of the documentation, generated from the plugins' own declarations.

A block in README.md, docs/**/*.md (the plugins' keys are in docs/case-files.md) or
plugins/*/README.md

    <!-- keys PLUGIN [PREFIX] -->
    ...
    <!-- /keys -->

holds the Markdown table that `sloshwing plugins --keys PLUGIN --markdown` prints, restricted to
the keys whose names start with PREFIX when one is given (a fuel model's own "fuel_sph."), so the
tables say what the code reads. `--check` reports the blocks that differ (exit 1; the test
PluginKeys.TheReadmeTablesAreThePluginsDeclarations runs it); without it the blocks are rewritten
in place.

    core/scripts/readme_keys.py --sloshwing build/bin/sloshwing [--check]
"""
import argparse
import pathlib
import re
import subprocess
import sys

BLOCK = re.compile(r"(<!-- keys (\S+)(?: (\S+))? -->\n)(.*?)(<!-- /keys -->)", re.S)


def table(sloshwing, plugin, prefix):
    out = subprocess.run([sloshwing, "plugins", "--keys", plugin, "--markdown"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{sloshwing} plugins --keys {plugin}: {out.stdout}{out.stderr}")
    lines = out.stdout.splitlines()
    rows = [l for l in lines[2:] if not prefix or l.startswith("| `" + prefix)]
    if prefix:  # the sub-table's keys without its name, which the block's text gives
        rows = [l.replace("| `" + prefix, "| `", 1) for l in rows]
    return "\n".join(lines[:2] + rows) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sloshwing", required=True, help="the sloshwing executable")
    parser.add_argument("--check", action="store_true", help="report differing blocks instead of rewriting them")
    parser.add_argument("--root", default=str(pathlib.Path(__file__).resolve().parents[2]))
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    stale, blocks = [], 0
    pages = [root / "README.md", *sorted(root.glob("docs/**/*.md")), *sorted(root.glob("plugins/*/README.md"))]
    for readme in [p for p in pages if p.is_file()]:
        text = readme.read_text()

        def fill(m):
            nonlocal blocks
            blocks += 1
            want = table(args.sloshwing, m.group(2), m.group(3))
            if m.group(4) != want:
                stale.append(f"{readme.relative_to(root)}: keys {m.group(2)} {m.group(3) or ''}".rstrip())
            return m.group(1) + want + m.group(5)

        new = BLOCK.sub(fill, text)
        if not args.check and new != text:
            readme.write_text(new)
    if blocks == 0:
        sys.exit("no key blocks found")
    if args.check and stale:
        print("key tables that differ from the plugins' declarations (run core/scripts/readme_keys.py --sloshwing "
              "build/bin/sloshwing to rewrite them):\n  " + "\n  ".join(stale))
        return 1
    print(f"{blocks} key blocks {'match' if args.check else 'written'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
