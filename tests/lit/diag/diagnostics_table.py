#!/usr/bin/env python3
"""The diagnostics of frontend/*Diagnostics.def, in one place.

  diagnostics_table.py --markdown             print docs/diagnostics.md's table
  diagnostics_table.py --check-docs DOC       fail if DOC's table differs from the .def files
  diagnostics_table.py --check-coverage DIR   fail if some id never appears as [id] under DIR
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
FRONTEND = os.path.normpath(os.path.join(HERE, "..", "..", "..", "frontend"))
PHASES = [("Lex", "LexDiagnostics.def"), ("Parse", "ParseDiagnostics.def"), ("Check", "CheckDiagnostics.def")]
ROW = re.compile(r'^DIAG\((\w+),\s*(\w+),\s*"(.*)"\)\s*$')


def rows():
    for phase, name in PHASES:
        with open(os.path.join(FRONTEND, name), encoding="utf-8") as f:
            for line in f:
                m = ROW.match(line.strip())
                if m:
                    yield phase, m.group(1), m.group(2).lower(), m.group(3).replace('\\"', '"')


def markdown():
    out = ["| id | phase | severity | message |", "|---|---|---|---|"]
    for phase, ident, severity, fmt in rows():
        out.append("| `%s` | %s | %s | %s |" % (ident, phase, severity, fmt.replace("|", "\\|")))
    return "\n".join(out) + "\n"


def main(argv):
    if argv[1:2] == ["--markdown"]:
        sys.stdout.write(markdown())
        return 0
    if argv[1:2] == ["--check-docs"]:
        with open(argv[2], encoding="utf-8") as f:
            doc = f.read()
        if markdown() not in doc:
            print("docs/diagnostics.md is out of date: regenerate its table with "
                  "tests/lit/diag/diagnostics_table.py --markdown")
            return 1
        return 0
    if argv[1:2] == ["--check-coverage"]:
        seen = set()
        for root, _, files in os.walk(argv[2]):
            for name in files:
                if name.endswith((".vbox", ".test")):
                    with open(os.path.join(root, name), encoding="utf-8", errors="replace") as f:
                        seen.update(re.findall(r"\[(\w+)\]", f.read()))
        missing = [ident for _, ident, _, _ in rows() if ident not in seen]
        for ident in missing:
            print("no test shows [%s]" % ident)
        return 1 if missing else 0
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
