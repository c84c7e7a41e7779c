#!/usr/bin/env python3
"""Every C++ file of the checkout is formatted as .clang-format says (`make format` fixes it).

Which files: all .cpp and .h files git knows of or would add (tracked, plus untracked ones that
.gitignore does not exclude), so a new file is checked before its first commit. Checking the
whole tree rather than "the files changed since main" works the same on a developer's checkout
and on CI's clean clone of main, where nothing is changed; it takes a few seconds. Only .cpp and
.h are passed: clang-format would also reformat .json or .def files if it were given them.

With --fix the same files are formatted in place (that is `make format`).
Exit codes: 0 formatted, 1 files need formatting, 77 (skipped) not a git checkout.
"""
import argparse
import os
import re
import subprocess
import sys

CHUNK = 100  # files per clang-format call: keeps the command line short


def cpp_files(root):
    r = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard",
                        "--", "*.cpp", "*.h"], capture_output=True, text=True)
    if r.returncode != 0:
        return None
    # A file deleted in the working tree but not yet in the index is still listed as cached.
    return sorted({f for f in r.stdout.split("\0") if f and os.path.isfile(os.path.join(root, f))})


def clang_format(root, files, fix):
    """Returns the files clang-format would change, with its first complaint about each."""
    flags = ["-i"] if fix else ["--dry-run", "--Werror"]
    complaints = {}
    for i in range(0, len(files), CHUNK):
        r = subprocess.run(["clang-format", "--style=file", *flags, *files[i:i + CHUNK]], cwd=root,
                           capture_output=True, text=True)
        for line in r.stderr.splitlines():
            # "lib/x.cpp:12:34: error: code should be clang-formatted [-Wclang-format-violations]"
            m = re.match(r"^(.+?):(\d+):\d+: (?:error|warning): ", line)
            if m:
                complaints.setdefault(m.group(1), m.group(2))
        if r.returncode != 0 and not complaints:
            sys.stderr.write(r.stderr)
            raise SystemExit(f"clang-format failed (exit {r.returncode})")
    return complaints


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--fix", action="store_true", help="format the files in place")
    args = ap.parse_args()
    files = cpp_files(args.root)
    if files is None:
        print(f"{args.root} is not a git checkout: no file list to check (skipped)")
        return 77
    complaints = clang_format(args.root, files, args.fix)
    if args.fix:
        print(f"formatted {len(files)} C++ files")
        return 0
    for f, line in sorted(complaints.items()):
        print(f"{f}:{line}: not formatted as .clang-format says")
    if complaints:
        print(f"{len(complaints)} of {len(files)} C++ files need formatting: run `make format` "
              f"(clang-format -i on them) and commit the result")
        return 1
    print(f"{len(files)} C++ files formatted")
    return 0


if __name__ == "__main__":
    sys.exit(main())
