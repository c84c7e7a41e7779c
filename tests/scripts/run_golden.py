#!/usr/bin/env python3
"""Golden-file tests: each line of golden/manifest.txt is `<file under golden/> <tcc args...>`;
the command runs from the repository root and its stdout must equal the golden file. A name
ending in `/` is a folder of golden files: `{out}` in the arguments becomes a fresh output
folder, and every text file written there (not meshes/ or .glb, which other tests check) must
equal its golden twin, with no file missing or extra.

Every entry also pins how the command ended: `<name>.status` (for a folder, `<folder>.status`
beside it) holds its exit status and its standard error, so a new warning, a changed message or
an exit code that flips is a reviewed change too.

CTest runs one entry per test (`--only NAME`, registered from the manifest); without --only
every entry runs. --update rewrites the golden files (make golden-update); review the diff like
code."""

import argparse
import difflib
import os
import shlex
import subprocess
import shutil
import sys
import tempfile


def written_files(folder):
    out = {}
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if d != "meshes")
        for fn in sorted(filenames):
            if fn.endswith(".glb"):
                continue
            full = os.path.join(dirpath, fn)
            with open(full, "rb") as f:
                out[os.path.relpath(full, folder)] = f.read()
    return out


def status_text(p, out_dir=None):
    """The exit status and stderr, with the temporary output folder written as {out}."""
    err = p.stderr
    if out_dir:
        err = err.replace(out_dir.encode(), b"{out}")
    return b"exit: %d\n--- stderr\n" % p.returncode + err


def compare(label, expected, actual, what):
    if expected == actual:
        return 0
    diff = difflib.unified_diff(expected.decode("utf-8", "replace").splitlines(True),
                                actual.decode("utf-8", "replace").splitlines(True), label, "actual", n=2)
    print(f"FAIL {label} ({what}):\n" + "".join(list(diff)[:80]))
    return 1


def read(path):
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError:
        return None


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def check_status(root, name, p, rest, update, out_dir=None):
    path = os.path.join(root, "golden", name.rstrip("/") + ".status")
    actual = status_text(p, out_dir)
    if update:
        write(path, actual)
        return 0
    expected = read(path)
    if expected is None:
        print(f"FAIL {name}: golden/{name.rstrip('/')}.status missing (make golden-update, review it)")
        return 1
    return compare("golden/" + name.rstrip("/") + ".status", expected, actual, "tcc " + rest)


def run_folder(tcc, root, name, rest, env, update):
    golden = os.path.join(root, "golden", name)
    with tempfile.TemporaryDirectory() as tmp:
        out_dir = os.path.join(tmp, "out")
        argv = [a.replace("{out}", out_dir) for a in shlex.split(rest)]
        p = subprocess.run([tcc] + argv, cwd=root, capture_output=True, timeout=300, env=env)
        if p.returncode < 0:
            print(f"FAIL {name}: killed by signal {-p.returncode}")
            return 1
        actual = written_files(out_dir)
    bad = check_status(root, name, p, rest, update, out_dir)
    if update:
        shutil.rmtree(golden, ignore_errors=True)
        for rel, data in actual.items():
            write(os.path.join(golden, rel), data)
        return 0
    expected = written_files(golden) if os.path.isdir(golden) else {}
    for rel in sorted(set(expected) | set(actual)):
        if rel not in actual:
            print(f"FAIL {name}{rel}: not written any more")
            bad = 1
        elif rel not in expected:
            print(f"FAIL {name}{rel}: new output without a golden file (make golden-update, review it)")
            bad = 1
        else:
            bad |= compare("golden/" + name + rel, expected[rel], actual[rel], "tcc " + rest)
    return bad


def run_file(tcc, root, name, rest, env, update):
    p = subprocess.run([tcc] + shlex.split(rest), cwd=root, capture_output=True, timeout=300, env=env)
    if p.returncode < 0:
        print(f"FAIL {name}: killed by signal {-p.returncode}")
        return 1
    bad = check_status(root, name, p, rest, update)
    path = os.path.join(root, "golden", name)
    if update:
        write(path, p.stdout)
        return 0
    expected = read(path)
    if expected is None:
        print(f"FAIL {name}: missing (run make golden-update and review it)")
        return 1
    return bad | compare("golden/" + name, expected, p.stdout, f"tcc {rest}; exit {p.returncode}")


def manifest_entries(root):
    with open(os.path.join(root, "golden", "manifest.txt")) as f:
        lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    return [tuple(l.partition(" ")[::2]) for l in lines]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tcc", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--only", help="run the one manifest entry with this name")
    ap.add_argument("--update", action="store_true")
    args = ap.parse_args()
    tcc = os.path.abspath(args.tcc)
    root = os.path.abspath(args.root)
    env = dict(os.environ, NO_COLOR="1", LC_ALL="C")
    entries = manifest_entries(root)
    if args.only:
        entries = [e for e in entries if e[0] == args.only]
        if not entries:
            print(f"no entry {args.only!r} in golden/manifest.txt")
            return 2
    failures = 0
    for name, rest in entries:
        run = run_folder if name.endswith("/") else run_file
        failures += run(tcc, root, name, rest, env, args.update)
    if args.update:
        # Status files of entries that left the manifest go with them.
        wanted = {os.path.join(root, "golden", n.rstrip("/") + ".status") for n, _ in manifest_entries(root)}
        for dirpath, _, files in os.walk(os.path.join(root, "golden")):
            for fn in files:
                full = os.path.join(dirpath, fn)
                if fn.endswith(".status") and full not in wanted and not args.only:
                    os.remove(full)
        print(f"rewrote {len(entries)} golden entries")
        return 0
    print(f"{len(entries) - failures}/{len(entries)} golden entries match")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
