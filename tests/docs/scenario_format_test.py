"""docs/formats.md's "Scenario files" section lists exactly the keys the scenario reader accepts.

The accepted keys come from the reader itself: `c3to plan --scenario` on a file with an unknown
key fails with the list of known keys, for the document, each generator type and each primitive
type (the types from the errors for an unknown type). Each subsection's tables must name the same
keys in their first column, and the primitives' table must give each key the types that take it.
Usage: python3 scenario_format_test.py C3TO_EXE SOURCE_DIR
"""
import re
import subprocess
import sys
import tempfile
from pathlib import Path

UNKNOWN = "zz_not_a_key"


def reader_error(c3to, folder, text):
    """The error c3to gives for a scenario file; it must be a bad-input exit."""
    path = Path(folder) / "probe_keys.yaml"
    path.write_text(text)
    run = subprocess.run([c3to, "plan", "--scenario", str(path), "--out", str(Path(folder) / "out")],
                         capture_output=True, text=True, timeout=60)
    if run.returncode != 2:
        sys.exit(f"expected exit 2 for\n{text}\ngot {run.returncode}: {run.stdout}{run.stderr}")
    return run.stderr


def known(c3to, folder, text):
    """The known keys listed in the unknown-key error for `text`."""
    error = reader_error(c3to, folder, text)
    match = re.search(r"unknown key '" + UNKNOWN + r"' in .*\(known: ([^)]*)\)", error)
    if not match:
        sys.exit(f"no list of known keys in: {error}")
    return set(match.group(1).split(", "))


def one_of(c3to, folder, text, pattern, name):
    """The names an unknown-type error offers: `name` matches within `pattern`'s group."""
    error = reader_error(c3to, folder, text)
    match = re.search(pattern, error)
    if not match:
        sys.exit(f"no list of types in: {error}")
    return re.findall(name, match.group(1))


def subsections(doc):
    """'### heading' -> its text, within '## Scenario files'."""
    start = doc.find("\n## Scenario files")
    if start < 0:
        sys.exit("docs/formats.md has no '## Scenario files' section")
    end = doc.find("\n## ", start + 1)
    section = doc[start:end if end > 0 else len(doc)]
    parts = re.split(r"\n### (.*)\n", section)
    return dict(zip(parts[1::2], parts[2::2]))


def table_rows(text):
    """{first-column key: second column} for the rows of the tables in `text`."""
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        match = re.fullmatch(r"`([a-z_0-9]+)`", cells[0]) if line.startswith("|") else None
        if match:
            rows[match.group(1)] = cells[1] if len(cells) > 1 else ""
    return rows


def compare(failures, where, documented, accepted):
    for key in sorted(accepted - documented):
        failures.append(f"{where}: the reader accepts '{key}', the section does not list it")
    for key in sorted(documented - accepted):
        failures.append(f"{where}: the section lists '{key}', the reader does not accept it")


def heading(sections, needle):
    matches = [h for h in sections if needle in h]
    if len(matches) != 1:
        sys.exit(f"expected one '### ...{needle}...' subsection in 'Scenario files', found {matches}")
    return sections[matches[0]]


def main(c3to, source):
    sections = subsections((Path(source) / "docs" / "formats.md").read_text())
    failures = []
    path = "start: [0, 0, 1]\nglobal_path: [[0, 0, 1], [1, 0, 1]]\n"
    with tempfile.TemporaryDirectory() as folder:
        top = known(c3to, folder, f"name: a\n{path}world: []\n{UNKNOWN}: 1\n")
        compare(failures, "top-level keys", set(table_rows(heading(sections, "Top-level"))), top)

        generators = one_of(c3to, folder, f"name: a\ngenerator: {{type: {UNKNOWN}}}\n",
                            r"'generator\.type' must be (.*), got", r"'([a-z_]+)'")
        if not generators:
            failures.append("no generator types in the reader's error")
        for kind in generators:
            keys = known(c3to, folder, f"name: a\ngenerator: {{type: {kind}, {UNKNOWN}: 1}}\n")
            compare(failures, f"generator {kind}", set(table_rows(heading(sections, f"type: {kind}"))), keys)

        types = one_of(c3to, folder, f"name: a\n{path}world:\n  - {{type: {UNKNOWN}}}\n",
                       r"must be one of: ([a-z_, ]*);", r"[a-z_]+")
        rows = table_rows(heading(sections, "Primitives"))
        accepted = {}
        for kind in types:
            for key in known(c3to, folder, f"name: a\n{path}world:\n  - {{type: {kind}, {UNKNOWN}: 1}}\n"):
                accepted.setdefault(key, set()).add(kind)
        compare(failures, "primitives", set(rows), set(accepted))
        for key in set(rows) & set(accepted):
            listed = set(re.findall(r"`([a-z_]+)`", rows[key]))
            if listed != accepted[key]:
                failures.append(f"primitives: '{key}' is listed for {sorted(listed)}, the reader takes it for "
                                f"{sorted(accepted[key])}")
    print(f"scenario keys: {len(top)} top-level, generators {generators}, primitive types {types}")
    if failures:
        sys.exit("docs/formats.md 'Scenario files' does not match the reader:\n  " + "\n  ".join(failures))
    print("docs/formats.md 'Scenario files' lists every key the reader accepts, and no other")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
