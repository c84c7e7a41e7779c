#!/usr/bin/env python3
"""A small URScript parser for the tests: checks that a program is syntactically valid (the
block structure of def/thread/if/elif/else/while/end, expressions, statements) and calls only
known functions — the URScript built-ins tcc uses, with their arities and keyword arguments,
and the program's own functions with the right number of arguments.

  urscript_check.py FILE.script...      exit 1 and a message per problem
"""

import re
import sys

# name -> (min positional + keyword args, max, allowed keyword names) from the URScript manual.
BUILTINS = {
    "movel": (1, 5, {"a", "v", "t", "r"}),
    "movej": (1, 5, {"a", "v", "t", "r"}),
    "force_mode": (5, 5, set()),
    "end_force_mode": (0, 0, set()),
    "stopl": (1, 2, {"aRot"}),
    "sync": (0, 0, set()),
    "get_steptime": (0, 0, set()),
    "force": (0, 0, set()),
    "get_tcp_force": (0, 0, set()),
    "zero_ftsensor": (0, 0, set()),
    "set_standard_digital_out": (2, 2, set()),
    "sleep": (1, 1, set()),
    "textmsg": (1, 2, set()),
    "popup": (1, 5, {"title", "warning", "error", "blocking"}),
    "request_integer_from_primary_client": (1, 1, set()),
    "get_actual_tcp_pose": (0, 0, set()),
    "point_dist": (2, 2, set()),
    "pose_trans": (2, 2, set()),
    "pose_inv": (1, 1, set()),
    "pose_add": (2, 2, set()),
    "sin": (1, 1, set()),
    "cos": (1, 1, set()),
    "norm": (1, 1, set()),
}

TOKEN = re.compile(r"""\s*(?:(?P<num>\d+\.\d*(?:[eE][-+]?\d+)?|\d+(?:[eE][-+]?\d+)?|\.\d+)|(?P<str>"[^"]*")|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<op>==|!=|<=|>=|[-+*/%<>()\[\],=:]))""")


class Problem(Exception):
    pass


class ExprParser:
    def __init__(self, text, program, line):
        self.tokens = []
        pos = 0
        text = text.rstrip()
        while pos < len(text):
            m = TOKEN.match(text, pos)
            if not m or m.end() == pos:
                if text[pos:].strip() == "":
                    break
                raise Problem(f"line {line}: unexpected character {text[pos:pos + 10]!r}")
            kind = m.lastgroup
            self.tokens.append((kind, m.group(kind)))
            pos = m.end()
        self.i = 0
        self.program = program
        self.line = line

    def peek(self):
        return self.tokens[self.i] if self.i < len(self.tokens) else (None, None)

    def take(self, value=None):
        tok = self.peek()
        if tok[0] is None or (value is not None and tok[1] != value):
            raise Problem(f"line {self.line}: expected {value or 'a value'}, found {tok[1]!r}")
        self.i += 1
        return tok

    def done(self):
        if self.i != len(self.tokens):
            raise Problem(f"line {self.line}: unexpected {self.peek()[1]!r}")

    def expr(self):
        self.or_()

    def or_(self):
        self.and_()
        while self.peek() == ("name", "or"):
            self.take()
            self.and_()

    def and_(self):
        self.not_()
        while self.peek() == ("name", "and"):
            self.take()
            self.not_()

    def not_(self):
        if self.peek() == ("name", "not"):
            self.take()
            self.not_()
        else:
            self.cmp()

    def cmp(self):
        self.add()
        while self.peek()[1] in ("==", "!=", "<", ">", "<=", ">="):
            self.take()
            self.add()

    def add(self):
        self.mul()
        while self.peek()[1] in ("+", "-"):
            self.take()
            self.mul()

    def mul(self):
        self.unary()
        while self.peek()[1] in ("*", "/", "%"):
            self.take()
            self.unary()

    def unary(self):
        if self.peek()[1] == "-":
            self.take()
            self.unary()
        else:
            self.postfix()

    def postfix(self):
        self.primary()
        while self.peek()[1] == "[":
            self.take("[")
            self.expr()
            self.take("]")

    def primary(self):
        kind, value = self.peek()
        if kind == "num" or kind == "str":
            self.take()
        elif kind == "name" and value in ("True", "False"):
            self.take()
        elif kind == "name" and value == "p" and self.tokens[self.i + 1:self.i + 2] == [("op", "[")]:
            self.take()
            n = self.list_()
            if n != 6:
                raise Problem(f"line {self.line}: a pose literal p[...] has 6 elements, not {n}")
        elif kind == "name":
            self.take()
            if self.peek()[1] == "(":
                self.call(value)
            else:
                self.program.use(value, self.line)
        elif value == "[":
            self.list_()
        elif value == "(":
            self.take("(")
            self.expr()
            self.take(")")
        else:
            raise Problem(f"line {self.line}: expected a value, found {value!r}")

    def list_(self):
        self.take("[")
        n = 0
        if self.peek()[1] != "]":
            while True:
                self.expr()
                n += 1
                if self.peek()[1] == ",":
                    self.take()
                    continue
                break
        self.take("]")
        return n

    def call(self, name):
        self.take("(")
        positional, keywords = 0, []
        if self.peek()[1] != ")":
            while True:
                if self.peek()[0] == "name" and self.tokens[self.i + 1:self.i + 2] == [("op", "=")]:
                    keywords.append(self.take()[1])
                    self.take("=")
                    self.expr()
                else:
                    if keywords:
                        raise Problem(f"line {self.line}: positional argument after keyword arguments in {name}()")
                    self.expr()
                    positional += 1
                if self.peek()[1] == ",":
                    self.take()
                    continue
                break
        self.take(")")
        self.program.called(name, positional, keywords, self.line)


class Program:
    def __init__(self):
        self.defined = {}  # user function -> arity
        self.calls = []
        self.scopes = [set()]

    def use(self, name, line):
        pass  # variables are checked loosely: URScript declares them on first assignment

    def called(self, name, positional, keywords, line):
        self.calls.append((name, positional, keywords, line))

    def check_calls(self):
        for name, positional, keywords, line in self.calls:
            if name in self.defined:
                if positional + len(keywords) != self.defined[name] or keywords:
                    raise Problem(f"line {line}: {name}() takes {self.defined[name]} arguments, called with {positional + len(keywords)}")
            elif name in BUILTINS:
                lo, hi, kw = BUILTINS[name]
                bad = [k for k in keywords if k not in kw]
                if bad:
                    raise Problem(f"line {line}: {name}() has no keyword argument {bad[0]!r}")
                if not lo <= positional + len(keywords) <= hi:
                    raise Problem(f"line {line}: {name}() takes {lo} to {hi} arguments, called with {positional + len(keywords)}")
            else:
                raise Problem(f"line {line}: call of unknown function {name}()")


def check(text):
    program = Program()
    stack = []  # open blocks: (kind, line)
    lines = text.split("\n")
    # Function definitions first, so that calls before a definition are checked too.
    for n, raw in enumerate(lines, 1):
        m = re.match(r"\s*def\s+([A-Za-z_]\w*)\s*\(([^)]*)\)\s*:\s*$", raw)
        if m:
            args = [a for a in m.group(2).split(",") if a.strip()]
            program.defined[m.group(1)] = len(args)
    for n, raw in enumerate(lines, 1):
        line = raw.split("#", 1)[0].rstrip() if '"' not in raw.split("#", 1)[0] or raw.count('"') % 2 == 0 else raw.rstrip()
        if "#" in raw and '"' not in raw:
            line = raw.split("#", 1)[0].rstrip()
        s = line.strip()
        if not s:
            continue
        if re.match(r"(def|thread)\s+[A-Za-z_]\w*\s*\([^)]*\)\s*:$", s):
            stack.append(("def", n))
        elif s.startswith("if ") and s.endswith(":"):
            p = ExprParser(s[3:-1], program, n)
            p.expr()
            p.done()
            stack.append(("if", n))
        elif s.startswith("elif ") and s.endswith(":"):
            if not stack or stack[-1][0] != "if":
                raise Problem(f"line {n}: elif without if")
            p = ExprParser(s[5:-1], program, n)
            p.expr()
            p.done()
        elif s == "else:":
            if not stack or stack[-1][0] != "if":
                raise Problem(f"line {n}: else without if")
        elif s.startswith("while ") and s.endswith(":"):
            p = ExprParser(s[6:-1], program, n)
            p.expr()
            p.done()
            stack.append(("while", n))
        elif s == "end":
            if not stack:
                raise Problem(f"line {n}: end without a block")
            stack.pop()
        elif s in ("break", "continue", "halt"):
            if s != "halt" and not any(k == "while" for k, _ in stack):
                raise Problem(f"line {n}: {s} outside a loop")
        elif s.startswith("return"):
            if not any(k == "def" for k, _ in stack):
                raise Problem(f"line {n}: return outside a function")
            if s != "return":
                p = ExprParser(s[6:], program, n)
                p.expr()
                p.done()
        elif s.startswith("kill "):
            if not re.match(r"kill\s+[A-Za-z_]\w*$", s):
                raise Problem(f"line {n}: malformed kill")
        elif re.match(r"(global\s+)?[A-Za-z_]\w*\s*=\s*run\s+[A-Za-z_]\w*\(\)$", s):
            pass
        elif re.match(r"global\s+[A-Za-z_]\w*$", s):
            pass
        elif re.match(r"(global\s+)?[A-Za-z_]\w*\s*=[^=]", s):
            rhs = s.split("=", 1)[1]
            p = ExprParser(rhs, program, n)
            p.expr()
            p.done()
        else:
            p = ExprParser(s, program, n)
            p.expr()
            p.done()
            if not p.tokens or p.tokens[0][0] != "name" or p.tokens[1:2] != [("op", "(")]:
                raise Problem(f"line {n}: a statement must be a call, an assignment or a control statement: {s!r}")
    if stack:
        raise Problem(f"line {stack[-1][1]}: {stack[-1][0]} block is never closed with end")
    program.check_calls()
    return len(program.calls)


def main():
    failures = 0
    for path in sys.argv[1:]:
        try:
            with open(path) as f:
                calls = check(f.read())
            print(f"ok   {path}: {calls} calls")
        except Problem as e:
            failures += 1
            print(f"FAIL {path}: {e}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
