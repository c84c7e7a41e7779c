#!/usr/bin/env python3
"""The HTML report of `tcc compile`: written for every example, self-contained (no scripts, no
external resources), every inline SVG well-formed XML, and the sections the report promises
(sequence, schedule, parameters with provenance, graphs, transfers, diagnostics)."""

import argparse
import html.parser
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET


class Checker(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.external, self.scripts = set(), [], 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "script":
            self.scripts += 1
        for k in ("src", "href"):
            v = a.get(k, "")
            if v and not v.startswith("#"):
                self.external.append(v)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tcc", required=True)
    ap.add_argument("--root", required=True)
    a = ap.parse_args()
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    examples = sorted(e for e in os.listdir(os.path.join(a.root, "examples"))
                      if os.path.exists(os.path.join(a.root, "examples", e, "workflow.yaml")))
    with tempfile.TemporaryDirectory() as tmp:
        for ex in examples:
            out = os.path.join(tmp, ex)
            p = subprocess.run([a.tcc, "compile", "-q", "--emit", "report", "-o", out,
                                os.path.join(a.root, "examples", ex, "workflow.yaml")], capture_output=True, text=True)
            check(p.returncode == 0, f"{ex}: compiles with --emit report ({p.stderr.strip()[:200]})")
            path = os.path.join(out, "report.html")
            if not os.path.exists(path):
                check(False, f"{ex}: report.html written")
                continue
            text = open(path, encoding="utf-8").read()
            c = Checker()
            c.feed(text)
            check(c.scripts == 0 and not c.external, f"{ex}: self-contained (no scripts, no external links)")
            for section in ("sequence", "schedule", "parameters", "graphs", "transfers", "diagnostics"):
                check(section in c.ids, f"{ex}: has the {section} section")
            svgs = re.findall(r"<svg.*?</svg>", text, re.S)
            check(len(svgs) >= 2, f"{ex}: graphs drawn as inline SVG ({len(svgs)})")
            for i, s in enumerate(svgs):
                try:
                    ET.fromstring(s)
                    ok = True
                except ET.ParseError as e:
                    ok = False
                    print(e)
                check(ok, f"{ex}: SVG {i} is well-formed")
            if ex == "compressor":
                check("fuzzy:std:rulebases/peg_in_hole.fll" in text, f"{ex}: parameters show their provenance")
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
