#!/usr/bin/env python3
"""Writes the "Latest long runs" block of docs/validation.md from a ctest log (scripts/validate.sh).

Usage: validation_block.py LOG DOC COMMIT MACHINE CORES [TESTS]

The tests this log ran replace their rows; the rows of tests it did not run (a filtered run) stay,
each marked with the commit it last ran on, so that one filtered run never drops another test's
record. TESTS, a file of the validation tests that exist (one name a line, `ctest -N`), drops the
rows of tests that no longer do. Every other line of DOC stays as it is. Standard library only.
"""
import datetime
import re
import sys

BEGIN = "<!-- scripts/validate.sh writes this block; do not edit it by hand -->"
END = "<!-- end of the block scripts/validate.sh writes -->"
TAG = re.compile(r"^(\S+) \(commit ([^)]+)\)$")  # "Name (commit abc1234)"


def split_tag(name, default_commit):
    m = TAG.match(name.strip())
    return (m.group(1), m.group(2)) if m else (name.strip(), default_commit)


def short(test):  # "HydraulicJump.FreeJump" -> "FreeJump", the name measured() prints
    return test.split(".", 1)[-1]


def parse_log(text):
    """Rows (test, result, seconds) and measured lines {short name: [line]} of a ctest -V log."""
    rows = []
    row = re.compile(r"^\s*\d+/\d+ Test +#\d+: (\S+) [ .*]*(Passed|\*\*\*Failed|Failed|\*\*\*Timeout)\D*([0-9.]+) sec")
    for line in text.splitlines():
        m = row.match(line)
        if m:
            rows.append((m.group(1), m.group(2).strip("*"), m.group(3)))
    measured = {}
    for line in text.splitlines():
        m = re.match(r"^\d+: measured: ([^:]+): (.*)$", line)
        if m:
            measured.setdefault(m.group(1), []).append(m.group(2))
    return rows, measured


def parse_block(lines):
    """The old block's commit, rows [(test, commit, result, time)] and measured {short: (commit, [text])}."""
    commit = "unknown"
    for line in lines:
        m = re.match(r"^Commit `([^`]+)`", line)
        if m:
            commit = m.group(1)
            break
    rows, measured = [], {}
    for line in lines:
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("| ") else []
        if len(cells) == 3 and cells[0] not in ("test", "---"):
            name, c = split_tag(cells[0], commit)
            rows.append((name, c, cells[1], cells[2]))
        m = re.match(r"^- ([^:]+): (.*)$", line)
        if m:
            name, c = split_tag(m.group(1), commit)
            measured.setdefault(name, (c, []))[1].append(m.group(2))
    return commit, rows, measured


def main():
    log, doc, commit, machine, cores = sys.argv[1:6]
    new_rows, new_measured = parse_log(open(log).read())
    text = open(doc).read().splitlines()
    if BEGIN not in text or END not in text:
        sys.exit(f"validate: {doc} has no block marked by '{BEGIN}' ... '{END}'; not written")
    b, e = text.index(BEGIN), text.index(END)
    _, old_rows, old_measured = parse_block(text[b + 1:e])
    ran = {name for name, _, _ in new_rows}
    kept = [r for r in old_rows if r[0] not in ran]  # tests this run did not run keep their last record
    if len(sys.argv) > 6:  # ... unless the test is gone
        exists = {line.strip() for line in open(sys.argv[6]) if line.strip()}
        gone = [r[0] for r in kept if r[0] not in exists]
        kept = [r for r in kept if r[0] in exists]
        for name in gone:
            print(f"validate: dropped the row of {name} (no such test now)")

    out = [BEGIN,
           f"Commit `{commit}`, {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d}, {machine}, {cores} cores. "
           "What each run checks, with its references",
           "and tolerances, is in the comment above its test in `tests/validation/test_long_flumes.cpp`. A row",
           "marked with a commit was not rerun here and gives that commit's run.", "",
           "| test | result | wall time |", "| --- | --- | --- |"]
    out += [f"| {name} | {result} | {secs} s |" for name, result, secs in new_rows]
    out += [f"| {name} (commit {c}) | {result} | {time} |" for name, c, result, time in kept]
    out += ["", "Measured (value, then the test's tolerance):"]
    for name, _, _ in new_rows:
        if new_measured.get(short(name)):
            out.append("")
            out += [f"- {short(name)}: {m}" for m in new_measured[short(name)]]
    for name, c, _, _ in kept:
        if short(name) in old_measured:
            out.append("")
            out += [f"- {short(name)} (commit {c}): {m}" for m in old_measured[short(name)][1]]
    out.append(END)
    open(doc, "w").write("\n".join(text[:b] + out + text[e + 1:]) + "\n")
    print(f"validate: wrote {doc} (commit {commit}; {len(new_rows)} run, {len(kept)} kept from earlier runs)")


if __name__ == "__main__":
    main()
