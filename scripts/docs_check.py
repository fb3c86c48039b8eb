#!/usr/bin/python3
"""Checks that the generated figures of docs/ and README.md are what their generators make.

    scripts/docs_check.py [--root DIR] [--write] [--stale]

A generated file starts with the line
    <!-- generated: COMMAND (...) -->
and a generated block inside a hand-written file is
    <!-- generated: COMMAND -->
    ...
    <!-- end generated -->
COMMAND runs from the repository root (DIR, default: this script's repository) and its standard
output must equal the file (from its first line) or the block (the lines between the markers).
Exit 1 naming every file that differs; --write rewrites them instead.

--stale also lists, for each generated text, the revisions it names (`0123456789ab`, the binary's
own revision of a bench slice) whose code (apps, framework, include, plugins and the examples a
bench reads) has changed since: the figures then measure an older build. Exit 1 when any is stale
(a release gate; the test suite checks only that the texts match their inputs, since every code
change would otherwise fail it until the benches are run again).
"""
import argparse
import pathlib
import re
import shlex
import subprocess
import sys

MARKER = re.compile(r"^<!-- generated: (.+?)(?: \(.*\))? -->$")
END = "<!-- end generated -->"
REVISION = re.compile(r"`([0-9a-f]{12})(?:-dirty)?`")
CODE = ["apps", "framework", "include", "plugins", "examples/pipelines", "examples/scenarios", "examples/bench"]


def generated_texts(path):
    """(command, first line index, end line index or None for the rest of the file) per marker."""
    lines = path.read_text().split("\n")
    found = []
    for i, line in enumerate(lines):
        m = MARKER.match(line)
        if not m:
            continue
        end = next((j for j in range(i + 1, len(lines)) if lines[j] == END), None)
        if end is None and i != 0:
            sys.exit(f"{path}:{i + 1}: a generated block needs a closing '{END}' line (only a marker on the first "
                     "line stands for the whole file)")
        found.append((m.group(1), i, end))
    return lines, found


def run(command, root):
    result = subprocess.run(shlex.split(command), cwd=root, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"'{command}' failed (exit {result.returncode}) in {root}:\n{result.stderr}")
    return result.stdout


def changed_since(revision, root):
    known = subprocess.run(["git", "cat-file", "-e", revision + "^{commit}"], cwd=root, capture_output=True)
    if known.returncode != 0:
        return None  # not in this clone's history
    diff = subprocess.run(["git", "diff", "--name-only", revision, "HEAD", "--", *CODE], cwd=root,
                          capture_output=True, text=True)
    return [f for f in diff.stdout.split("\n") if f]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=str(pathlib.Path(__file__).resolve().parent.parent))
    parser.add_argument("--write", action="store_true", help="rewrite the texts that differ")
    parser.add_argument("--stale", action="store_true", help="also fail on texts that name an older build")
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    docs = sorted((root / "docs").glob("*.md")) + [root / "README.md"]
    differ, stale, checked = [], [], 0
    for path in docs:
        if not path.exists():
            continue
        lines, found = generated_texts(path)
        if not found:
            continue
        new_lines = list(lines)
        for command, begin, end in reversed(found):
            checked += 1
            output = run(command, root)
            if end is None:
                current = "\n".join(lines)
                if current != output:
                    differ.append(f"{path.relative_to(root)}: differs from the output of '{command}'")
                    new_lines = output.split("\n")
                text = output
            else:
                current = "\n".join(lines[begin + 1:end]) + "\n"
                if current != output:
                    differ.append(f"{path.relative_to(root)}:{begin + 1}: the block differs from the output of '{command}'")
                    new_lines[begin + 1:end] = output.rstrip("\n").split("\n")
                text = output
            if args.stale:
                for revision in sorted(set(REVISION.findall(text))):
                    changed = changed_since(revision, root)
                    if changed is None:
                        stale.append(f"{path.relative_to(root)}: names revision {revision}, which this clone does not have")
                    elif changed:
                        stale.append(f"{path.relative_to(root)}: names revision {revision}; {len(changed)} code files "
                                     f"changed since (e.g. {changed[0]})")
        if args.write and new_lines != lines:
            path.write_text("\n".join(new_lines))
    for message in differ:
        print(("rewrote " if args.write else "") + message)
    for message in stale:
        print("stale: " + message)
    print(f"{checked} generated text(s) checked: {len(differ)} differ, "
          f"{len(stale) if args.stale else 'not checked for'} stale")
    if (differ and not args.write) or stale:
        sys.exit(1)


if __name__ == "__main__":
    main()
