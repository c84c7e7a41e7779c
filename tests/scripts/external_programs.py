#!/usr/bin/env python3
"""Every external program (and Python module) that the tests, scripts, benchmarks, the Makefile
and CMake call is installed by the setup.

A fresh Debian bookworm machine has the base system only (the required and essential packages,
build-essential, cmake, git and python3, with what they depend on). `make test` and `make demo`
install scripts/packages.txt on top of it. A program that is on the CI machine for another
reason (installed by hand, or by the image) passes there and fails on a fresh machine, so this
test finds the calls, asks dpkg which package provides each program, and fails naming the program
and the file that calls it when that package is neither in the base system nor listed.

What counts as a call:
- shell (scripts, .ci/run, Makefile recipes): the first word of each simple command, after
  assignments and keywords, and the program a wrapper (xargs, env, timeout...) runs; builtins,
  functions the script defines and words made of variables are not calls; CMake's generator
  (-G Ninja) and compilers given on the command line;
- Python: the first element of a list literal passed to subprocess.* or os.exec*, a string given
  to shutil.which(); every module imported that is neither standard library nor the project's;
- CMake: find_program() names, and literal programs after COMMAND.

Programs the project builds (tcc, tcc-run, benchmarks, fuzzers) and the npm checkers that
scripts/setup.sh installs under .tcc-tools are the project's own.
"""
import argparse
import ast
import importlib.util
import os
import re
import shlex
import shutil
import subprocess
import sys

BASE_ROOTS = ["build-essential", "cmake", "git", "python3"]

SHELL_KEYWORDS = {"if", "then", "else", "elif", "fi", "for", "in", "do", "done", "while", "until", "case",
                  "esac", "function", "time", "!", "{", "}", "[[", "]]", "select"}
WRAPPERS = {"xargs", "env", "nice", "timeout", "sudo", "exec", "nohup", "stdbuf", "time"}
SHELL_BUILTINS = {"cd", "echo", "set", "trap", "exit", "local", "read", "mapfile", "readarray", "export",
                  "source", ".", "[", "test", "true", "false", "printf", "return", "shift", "command",
                  "type", "declare", "typeset", "wait", "kill", "unset", "eval", "exec", "pushd", "popd",
                  "shopt", "hash", "let", "break", "continue", "getopts", "umask", "ulimit", "builtin",
                  ":", "alias", "jobs", "fg", "bg", "disown", "caller", "compgen", "complete", "dirs",
                  "enable", "help", "history", "logout", "suspend", "times", "wait"}


def project_programs(root):
    """Targets the build makes: add_executable names in every CMakeLists.txt."""
    names = set()
    for dirpath, _, files in os.walk(root):
        if "/build" in dirpath or "/.git" in dirpath:
            continue
        for f in files:
            if f == "CMakeLists.txt" or f.endswith(".cmake"):
                text = open(os.path.join(dirpath, f), encoding="utf-8").read()
                for m in re.finditer(r"add_executable\(\s*([A-Za-z0-9_.+-]+)", text):
                    names.add(m.group(1))
                for m in re.finditer(r"OUTPUT_NAME\s+([A-Za-z0-9_.+-]+)", text):
                    names.add(m.group(1))
    # Stage functions that make one executable per name (tcc_unit_test(<stage>) -> tcc_<stage>_tests).
    for m in re.finditer(r"tcc_unit_test\(\s*(\w+)", open(os.path.join(root, "tests", "CMakeLists.txt")).read()):
        names.add(f"tcc_{m.group(1)}_tests")
    names.update({"tcc", "tcc-run"})
    return names


# ---- shell ---------------------------------------------------------------------------------------

def strip_heredocs(text):
    """Blanks here-document bodies and their end lines, keeping line numbers."""
    out, lines, i = [], text.split("\n"), 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        m = re.search(r"<<-?\s*(['\"]?)(\w+)\1", line)
        i += 1
        if m:
            end = m.group(2)
            while i < len(lines) and lines[i].strip() != end:
                out.append("")
                i += 1
            if i < len(lines):
                out.append("")
                i += 1
    return "\n".join(out)


def closing_paren(line, start):
    """The index of the `)` that closes the `(` at \\p start (the end of the line if none)."""
    depth = 0
    for j in range(start, len(line)):
        if line[j] == "(":
            depth += 1
        elif line[j] == ")":
            depth -= 1
            if depth == 0:
                return j
    return len(line)


def split_commands(line):
    """Splits one line of shell into simple commands: at ; | & ( ) { } and the keywords that
    start a command list, outside quotes; `$(...)` and backquotes inside any quotes except
    single ones are commands of their own. Arithmetic `((...))` and `$((...))` are dropped."""
    parts, cur, i, quote = [], [], 0, None
    n = len(line)
    while i < n:
        c = line[i]
        if quote == "'":
            cur.append(c)
            if c == "'":
                quote = None
            i += 1
            continue
        if c == "\\" and i + 1 < n:
            cur.append(line[i:i + 2])
            i += 2
            continue
        if line.startswith("$((", i) or (quote is None and line.startswith("((", i)):
            cur.append("$ARITH")
            i = closing_paren(line, line.index("(", i)) + 1
            continue
        if line.startswith("$(", i) or c == "`":
            if c == "`":
                j = line.find("`", i + 1)
                j = n if j < 0 else j
                inner, i = line[i + 1:j], j + 1
            else:
                j = closing_paren(line, i + 1)
                inner, i = line[i + 2:j], j + 1
            parts.extend(split_commands(inner))
            cur.append("$SUB")
            continue
        if line.startswith("${", i):
            j = i + 2
            depth = 1
            while j < n and depth:
                depth += {"{": 1, "}": -1}.get(line[j], 0)
                j += 1
            cur.append("$VAR")
            i = j
            continue
        if quote == '"':
            cur.append(c)
            if c == '"':
                quote = None
            i += 1
            continue
        if c in "'\"":
            quote = c
            cur.append(c)
            i += 1
            continue
        if c == "#" and (not cur or "".join(cur)[-1:] in " \t"):
            break  # a comment
        if c in ";|&(){}":
            if c in "()" and cur and re.search(r"[\w+]=$", "".join(cur)):
                # an array assignment: a=(x y) or a+=(x y)
                j = line.find(")", i)
                j = n if j < 0 else j
                cur.append("ARRAY")
                i = j + 1
                continue
            parts.append("".join(cur))
            cur = []
            i += 1
            continue
        cur.append(c)
        i += 1
    parts.append("".join(cur))
    return parts


def shell_commands(text):
    """Yields (line number, first word, probed) of each simple command in \\p text."""
    text = strip_heredocs(text)
    functions = set(re.findall(r"^\s*(?:function\s+)?([A-Za-z_][\w-]*)\s*\(\)", text, re.M))
    joined = re.sub(r"\\\n", " ", text)
    for lineno, line in enumerate(joined.split("\n"), 1):
        if re.match(r"^\s*[\w*|.'\" -]+\)\s", line) and "(" not in line.split(")")[0]:
            line = line.split(")", 1)[1]  # a case pattern
        for part in split_commands(line):
            try:
                words = shlex.split(part, posix=True)
            except ValueError:
                words = part.split()
            while words:
                if re.match(r"^[A-Za-z_]\w*(\[[^]]*\])?\+?=", words[0]):
                    words = words[1:]
                elif words[0] in ("for", "select", "case"):
                    words = []  # for NAME in WORDS / case WORD in: no command
                elif words[0] in SHELL_KEYWORDS:
                    words = words[1:]
                else:
                    break
            if not words:
                continue
            # Wrappers run the program named after their options.
            while len(words) > 1 and words[0] in WRAPPERS:
                yield lineno, words[0], False
                words = words[1:]
                while words and (words[0].startswith("-") or re.match(r"^\w+=", words[0])):
                    words = words[1:]
            if not words:
                continue
            w = words[0]
            if w in SHELL_BUILTINS or w in functions or w.startswith(("$", "-", ">", "<", "@")) or "=" in w:
                continue
            if not re.match(r"^[\w./+-]+$", w) or w.isdigit():
                continue
            yield lineno, w, False
    # Programs CMake is told to run: the generator and the compilers.
    for m in re.finditer(r"-G\s*\"?Ninja|-DCMAKE_(?:CXX|C)_COMPILER(?:_LAUNCHER)?=([\w.+-]+)", text):
        yield text.count("\n", 0, m.start()) + 1, m.group(1) or "ninja", False


def makefile_commands(text):
    """Recipe lines (after a tab, continuation lines joined), and $(shell ...) calls, as shell."""
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        lineno, line = i + 1, lines[i]
        while line.endswith("\\") and i + 1 < len(lines):
            i += 1
            line = line[:-1] + " " + lines[i].strip()
        i += 1
        body = None
        if line.startswith("\t"):
            body = re.sub(r"^[@+-]+", "", line[1:].lstrip())
        else:
            m = re.search(r"\$\(shell ([^)]*)\)", line)
            if m:
                body = m.group(1)
        if body is None:
            continue
        body = re.sub(r"\$\(\w+\)|\$\{\w+\}", "$VAR", body)
        for _, w, probed in shell_commands(body):
            yield lineno, w, probed


# ---- Python --------------------------------------------------------------------------------------

def python_calls(path, text):
    try:
        tree = ast.parse(text, path)
    except SyntaxError:
        return [], []
    calls, imports = [], []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            name = ""
            if isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name):
                name = f"{f.value.id}.{f.attr}"
            if name.startswith(("subprocess.", "os.exec", "os.spawn")) and node.args:
                a = node.args[0]
                if isinstance(a, (ast.List, ast.Tuple)) and a.elts and isinstance(a.elts[0], ast.Constant) \
                        and isinstance(a.elts[0].value, str):
                    calls.append((node.lineno, a.elts[0].value, False))
                elif isinstance(a, ast.Constant) and isinstance(a.value, str):
                    calls.append((node.lineno, a.value.split()[0], False))
            if name == "shutil.which" and node.args and isinstance(node.args[0], ast.Constant):
                # Looked up, then used when found: tests that need it skip (exit 77) without it,
                # so it must be installed or the test never runs.
                calls.append((node.lineno, node.args[0].value, False))
        elif isinstance(node, ast.Import):
            for a in node.names:
                imports.append((node.lineno, a.name.split(".")[0]))
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            imports.append((node.lineno, node.module.split(".")[0]))
    return calls, imports


def cmake_calls(text):
    for m in re.finditer(r"find_program\(\s*\w+\s+(?:NAMES\s+)?([^)]*)\)", text):
        lineno = text.count("\n", 0, m.start()) + 1
        for w in m.group(1).split():
            if w in {"NAMES", "PATHS", "HINTS", "REQUIRED", "NO_DEFAULT_PATH", "DOC"}:
                break
            yield lineno, w, False
    for m in re.finditer(r"\bCOMMAND\s+([^\s)]+)", text):
        w = m.group(1)
        if not w.startswith("$"):
            yield text.count("\n", 0, m.start()) + 1, w, False


# ---- packages ------------------------------------------------------------------------------------

def dpkg_status():
    """Installed packages: name -> (depends names, provides, priority, essential)."""
    out = subprocess.run(["dpkg-query", "-W", "-f",
                          "${Package}\t${Status}\t${Priority}\t${Essential}\t${Pre-Depends}, ${Depends}\t${Provides}\n"],
                         capture_output=True, text=True, check=True).stdout
    pkgs, provides = {}, {}
    for line in out.splitlines():
        name, status, prio, ess, deps, prov = (line.split("\t") + [""] * 6)[:6]
        if not status.endswith("installed") or "not-installed" in status or "config-files" in status:
            continue
        alternatives = []
        for d in deps.split(","):
            names = [re.sub(r"[\s(:].*", "", a.strip()) for a in d.split("|") if a.strip()]
            if names:
                alternatives.append(names)
        pkgs[name] = (alternatives, prio, ess)
        for p in prov.split(","):
            p = re.sub(r"[\s(].*", "", p.strip())
            if p:
                provides.setdefault(p, []).append(name)
    return pkgs, provides


def closure(roots, pkgs, provides):
    seen, stack = set(), list(roots)
    while stack:
        n = stack.pop()
        real = [n] if n in pkgs else provides.get(n, [])
        for r in real:
            if r in seen:
                continue
            seen.add(r)
            for alts in pkgs[r][0]:
                installed = [a for a in alts if a in pkgs or a in provides]
                stack.extend(installed[:1])
    return seen


def package_of(path):
    real = os.path.realpath(path)
    for p in dict.fromkeys([path, real, real.replace("/usr/bin/", "/bin/"), real.replace("/bin/", "/usr/bin/", 1)]):
        r = subprocess.run(["dpkg-query", "-S", p], capture_output=True, text=True)
        if r.returncode == 0:
            return r.stdout.split(":")[0].split(",")[0].strip()
    return None


def listed_packages(root):
    listed = set()
    for line in open(os.path.join(root, "scripts", "packages.txt"), encoding="utf-8"):
        line = line.split("#")[0].strip()
        if line:
            listed.add(line)
    # setup.sh installs these when the program is missing (a base image may bring its own).
    setup = open(os.path.join(root, "scripts", "setup.sh"), encoding="utf-8").read()
    for m in re.finditer(r"missing\+=\(([^)$]*)\)", setup):
        listed.update(m.group(1).split())
    return listed


def self_check():
    """The scanner must see the calls this test exists for, or a pass proves nothing."""
    sh = 'n=$(jq \'[.a] | length\' f) && echo "(x) see" | sort\nfor p in a b; do cat "$p"; done\n' \
         'cat > f <<\'EOF\'\nnotacommand: x\nEOF\nfind . -exec grep -q x {} \\; | xargs -0 clang-format -i\n'
    got = [w for _, w, _ in shell_commands(sh)]
    want = ["jq", "echo", "sort", "cat", "cat", "find", "xargs", "clang-format"]
    assert [w for w in got if w != "echo"] == [w for w in want if w != "echo"], got
    mk = "fuzz:\n\t@cmake -S . -B b -G Ninja \\\n\t  -DCMAKE_CXX_COMPILER=clang++-14 $(LAUNCHER)\n"
    got = {w for _, w, _ in makefile_commands(mk)}
    assert got == {"cmake", "ninja", "clang++-14"}, got
    calls, _ = python_calls("x.py", "import subprocess, shutil\nsubprocess.run(['dot', '-Tsvg'])\nshutil.which('fuzzylite')\n")
    assert [c[1] for c in calls] == ["dot", "fuzzylite"], calls


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", required=True)
    ap.add_argument("--list", action="store_true", help="print every call found and its package")
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    self_check()

    files = subprocess.run(["git", "-C", root, "ls-files", "tests", "scripts", "bench", "examples", ".ci",
                            "Makefile", "CMakeLists.txt", "cmake", "lib", "tools"],
                           capture_output=True, text=True, check=True).stdout.split()
    calls, imports = [], []  # (file, line, name, probed)
    local_modules = set()
    for f in files:
        path = os.path.join(root, f)
        if f.startswith(("tests/errors/", "golden/")) or not os.path.isfile(path):
            continue
        if f.endswith(".py"):
            local_modules.add(os.path.basename(f)[:-3])
            local_modules.update(f.split("/")[:-1])  # packages: folders of Python files
        try:
            text = open(path, encoding="utf-8").read()
        except UnicodeDecodeError:
            continue
        first = text.split("\n", 1)[0]
        if f == "Makefile":
            calls += [(f, *c) for c in makefile_commands(text)]
        elif f.endswith(".sh") or f == ".ci/run" or (first.startswith("#!") and "bash" in first):
            calls += [(f, *c) for c in shell_commands(text)]
        elif f.endswith(".py"):
            c, i = python_calls(f, text)
            calls += [(f, *x) for x in c]
            imports += [(f, *x) for x in i]
        elif f.endswith("CMakeLists.txt") or f.endswith(".cmake"):
            calls += [(f, *c) for c in cmake_calls(text)]

    pkgs, provides = dpkg_status()
    base = closure(BASE_ROOTS, pkgs, provides)
    base |= {n for n, (_, prio, ess) in pkgs.items() if prio == "required" or ess == "yes"}
    listed = listed_packages(root)
    ours = project_programs(root)

    problems, seen = [], {}
    for f, line, name, probed in calls:
        prog = os.path.basename(name)
        if probed or prog in ours or ".tcc-tools" in name or name.startswith(("./", "../")):
            continue
        if "/" in name and not name.startswith("/"):
            continue  # a path relative to the project: one of its own files
        key = name
        if key not in seen:
            where = name if name.startswith("/") else shutil.which(name)
            pkg = package_of(where) if where else None
            seen[key] = (where, pkg)
        where, pkg = seen[key]
        ok = pkg is not None and (pkg in listed or pkg in base)
        if a.list:
            print(f"{f}:{line}: {name} -> {where or '-'} ({pkg or 'no package'}){'' if ok else '  <-- missing'}")
        if not ok:
            why = (f"not installed here" if not where else
                   f"{where} belongs to no Debian package" if not pkg else
                   f"{where} is from package {pkg!r}, which is neither in the base system nor in scripts/packages.txt")
            problems.append(f"{f}:{line}: program {name!r}: {why}")

    stdlib = set(sys.stdlib_module_names)
    checked_modules = set()
    for f, line, mod in imports:
        if mod in stdlib or mod in local_modules or mod == "__future__":
            continue
        checked_modules.add(mod)
        spec = importlib.util.find_spec(mod)
        origin = spec.origin if spec and spec.origin else (list(spec.submodule_search_locations)[0]
                                                            if spec and spec.submodule_search_locations else None)
        pkg = package_of(origin) if origin else None
        if pkg is None and origin and os.path.basename(origin) == "__init__.py":
            pkg = package_of(os.path.dirname(origin))
        ok = pkg is not None and (pkg in listed or pkg in base)
        if a.list:
            print(f"{f}:{line}: import {mod} -> {origin or '-'} ({pkg or 'no package'}){'' if ok else '  <-- missing'}")
        if not ok:
            why = ("not importable here" if not origin else
                   f"{origin} belongs to no Debian package (pip?)" if not pkg else
                   f"{origin} is from package {pkg!r}, which is neither in the base system nor in scripts/packages.txt")
            problems.append(f"{f}:{line}: Python module {mod!r}: {why}")

    for p in sorted(set(problems)):
        print(p)
    n_calls = len({c[2] for c in calls})
    n_mods = len(checked_modules)
    if problems:
        print(f"{len(set(problems))} call(s) of programs or modules that a fresh machine lacks; "
              f"add their packages to scripts/packages.txt")
        return 1
    print(f"{n_calls} programs and {n_mods} modules called; each is the project's, the base system's "
          f"or from scripts/packages.txt")
    return 0


if __name__ == "__main__":
    sys.exit(main())
