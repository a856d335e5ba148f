"""Rendering a drawn spec (:class:`~checker.difftest.grammar.SpecTerm`) as a spec module.

The module is what a user would write: ``from frob_spec import ...``, task generator
functions with plain Python around their results, a task, and ``spec(...)`` with its
assumptions and properties. Every task construct starts its own source line, so each
phase of the lowered automaton has a line of its own and the cross-check can pin every
active task to it. :func:`build` writes the module and loads it as ``frob-check`` does.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

from checker.difftest.grammar import DT, SpecTerm, Term
from frob_spec.atomic import write_atomically
from frob_spec.properties import Spec

__all__ = ["render", "build", "SPEC_NAME"]

SPEC_NAME = "gen"

Lines = list[str]

_IND = "    "

_EVENT_EXPR = {"e1": 'sensor_event("e1")', "e2": 'sensor_event("e2")', "key": "Keyboard.key",
               "bumped": "Bumpers.bumped", "stuck": "StuckDetection.stuck",
               "lost_target": "Vision.lost_target", "lost_object": "GripperState.lost_object"}
_EVENT_CAP = {"key": "Keyboard", "bumped": "Bumpers", "stuck": "StuckDetection",
              "lost_target": "Vision", "lost_object": "GripperState"}
_SENSOR_EXPR = {"x": 'sensor("x")', "front": "RangeDetection.front", "battery": "Battery.level",
                "heading": "Odometry.heading", "diameter": "RobotProperties.diameter",
                "ball": "Vision.ball"}
_SENSOR_CAP = {"front": "RangeDetection", "battery": "Battery", "heading": "Odometry",
               "diameter": "RobotProperties", "ball": "Vision"}
# a dict state is read and written through this helper of the rendered module: any state
# (None, a number another writer put there, or a dict) reads as a dict
_AS_DICT = ["def _as_dict(s):", f"{' ' * 4}return s if isinstance(s, dict) else {{}}"]
_EFFECTOR_CAP = {"WHEELS": "WheelControl", "SPEED": "HeadingControl",
                 "HEADING": "HeadingControl", "BUZZER": "Buzzer", "CAMERA": "Camera",
                 "GRIPPER": "Gripper", "SPEAKER": "Speaker"}


def _sec(ticks: int) -> str:
    return f"{ticks * DT:.10g}"


def _indent(lines: Lines, by: str = _IND) -> Lines:
    return [by + x for x in lines]


@dataclass
class _Module:
    names: set[str] = field(default_factory=set)  # frob_spec names the module uses
    helpers: list[Lines] = field(default_factory=list)  # controller functions, sequences
    caps: set[str] = field(default_factory=set)  # capabilities the robot needs
    clock: bool = False
    seqs: int = 0
    ctls: int = 0

    def use(self, *names: str) -> None:
        self.names.update(names)

    def state_helpers(self) -> None:
        if _AS_DICT not in self.helpers:
            self.helpers.append(list(_AS_DICT))

    # -- calls, one construct per line ---------------------------------------------------------
    def call(self, fn: str, *args: Lines | str) -> Lines:
        """``fn(args)``: an argument given as lines (a construct) starts its own line."""
        self.use(fn.split(".")[0])
        if all(isinstance(a, str) for a in args):
            return [f"{fn}({', '.join(args)})"]  # type: ignore[arg-type]
        out = [f"{fn}("]
        parts: list[Lines] = [a if isinstance(a, list) else [a] for a in args]
        for i, p in enumerate(parts):
            p = _indent(p)
            if i < len(parts) - 1:
                p[-1] += ","
            out += p
        out[-1] += ")"
        return out

    def method(self, obj: Lines, name: str, *args: Lines | str) -> Lines:
        """``obj.name(args)`` with ``.name(`` on its own line (its construct's line)."""
        inner = self.call("_", *args)
        inner[0] = "." + name + inner[0][1:]
        self.names.discard("_")
        return [*obj, *inner]

    # -- behaviors --------------------------------------------------------------------------------
    def b(self, t: Term) -> str:
        op = t[0]
        if op == "sens":
            name = t[1]
            if name in _SENSOR_CAP:
                self.caps.add(_SENSOR_CAP[name])
                self.use(_SENSOR_CAP[name])
            else:
                self.use("sensor")
            return _SENSOR_EXPR[name]
        if op == "const":
            self.use("const")
            return f"const({t[1]})"
        if op == "lift0":
            self.use("lift0")
            return f"lift0({t[1]})"
        if op == "asb":
            self.use("as_behavior")
            return f"as_behavior({t[1]})"
        if op == "time":
            self.use("time")
            return "time()"
        if op == "ltime":
            self.use("local_time")
            return "local_time()"
        if op == "dbb":
            self.use("db")
            return f'db("{t[1]}", 0)'
        if op == "statenum":
            self.use("lift", "state")
            return "lift(lambda s: s or 0, state())"
        if op == "cmded":
            self.use("lift", "commanded", "SPEED")
            self.caps.add("HeadingControl")
            return "lift(lambda v: v or 0.0, commanded(SPEED, 0.0))"
        if op == "bin":
            return f"({self.b(t[2])} {t[1]} {t[3]})"
        if op == "bin2":
            return f"({self.b(t[2])} {t[1]} {self.b(t[3])})"
        if op == "neg":
            return f"(-{self.b(t[1])})"
        if op == "abs":
            return f"abs({self.b(t[1])})"
        if op == "lift":
            self.use(t[1])
            return f"{t[1]}(lambda v: v + 1, {self.b(t[2])})"
        if op == "lift2":
            self.use("lift2")
            return f"lift2(lambda a, b: a + b, {self.b(t[1])}, {self.b(t[2])})"
        if op == "lift3":
            self.use("lift3")
            return f"lift3(lambda a, b, c: a + b - c, {', '.join(self.b(x) for x in t[1:])})"
        if op == "lift4":
            self.use("lift4")
            return (f"lift4(lambda a, b, c, d: a + b + c + d, "
                    f"{', '.join(self.b(x) for x in t[1:])})")
        if op == "ap":
            self.use("ap", "lift")
            return f"ap(lift(lambda a: (lambda b: a + b), {self.b(t[1])}), {self.b(t[2])})"
        if op == "ifb":
            self.use("if_b")
            return f"if_b({self.bb(t[1])}, {self.b(t[2])}, {self.b(t[3])})"
        if op == "integral":
            self.use("integral")
            return f"integral({self.b(t[1])})"
        if op == "deriv":
            self.use("derivative")
            return f"derivative({self.b(t[1])})"
        if op == "delay":
            self.use("delay")
            return f"delay({self.b(t[1])}, {_sec(t[2])}, 0)"
        if op == "step":
            self.use(t[1])
            return f"{t[1]}({t[2]}, {self.e(t[3])})"
        if op == "stepacc":
            self.use("step_accum")
            return f"step_accum(0, {self.e(t[1])}.tag(lambda n: n + 1))"
        if op in ("btill", "bswitch"):
            fn = "till" if op == "btill" else "switch"
            self.use("const")
            ev = f"{self.e(t[3])}.tag(const({t[4]}))"
            if t[1] == "fn":
                self.use(fn)
                return f"{fn}({self.b(t[2])}, {ev})"
            return f"{self.b(t[2])}.{fn}({ev})"
        if op == "rec":
            self.use("recursive")
            return (f"recursive(lambda c: c.switch({self.e(t[1])}.snapshot_(c)"
                    ".map(lambda v: v + 1)), 0)")
        if op == "pairidx":
            self.use("pair")
            return f"pair({self.b(t[1])}, {self.b(t[2])})[0]"
        raise AssertionError(t)

    def bb(self, t: Term) -> str:
        op = t[0]
        if op == "cmp":
            return f"({self.b(t[2])} {t[1]} {t[3]})"
        if op == "true":
            self.use("true_b")
            return "true_b()"
        if op == "false":
            self.use("false_b")
            return "false_b()"
        if op == "isrun":
            self.use("is_running")
            return f'is_running("{t[1]}")'
        if op == "status":
            self.use("status")
            return f'(status("{t[1]}") == "{t[2]}")'
        if op == "cmding":
            self.use("commanding", t[1])
            self.caps.add(_EFFECTOR_CAP[t[1]])
            return f"commanding({t[1]})"
        if op == "band":
            return f"({self.bb(t[1])} & {self.bb(t[2])})"
        if op == "bor":
            return f"({self.bb(t[1])} | {self.bb(t[2])})"
        if op == "bnot":
            return f"~{self.bb(t[1])}"
        raise AssertionError(t)

    # -- events -----------------------------------------------------------------------------------
    def e(self, t: Term) -> str:
        op = t[0]
        if op == "ev":
            name = t[1]
            if name in _EVENT_CAP:
                self.caps.add(_EVENT_CAP[name])
                self.use(_EVENT_CAP[name])
            else:
                self.use("sensor_event")
            return _EVENT_EXPR[name]
        if op == "never":
            self.use("never")
            return "never()"
        if op in ("after", "every"):
            self.use(op)
            return f"{op}({_sec(t[1])})"
        if op == "afterv":  # after(seconds computed by the task function)
            self.use("after")
            return f"after({t[1]})"
        if op in ("when", "holds"):
            self.use(op)
            return f"{op}({self.bb(t[1])})"
        if op == "msg":
            self.use("message")
            return f'message("{t[1]}")'
        if op == "filter":
            return f"{self.e(t[1])}.filter({t[2]})"
        if op == "emap":
            return f"{self.e(t[1])}.map({t[2]})"
        if op == "tag":
            return f"{self.e(t[1])}.tag({t[2]})"
        if op == "once":
            return f"{self.e(t[1])}.once()"
        if op == "bar":
            return f"({self.e(t[1])} | {self.e(t[2])})"
        if op == "merge":
            self.use("merge")
            return f"merge({self.e(t[1])}, {self.e(t[2])})"
        if op == "mergew":
            self.use("merge_with")
            return f"merge_with(lambda a, b: a + b, {self.e(t[1])}, {self.e(t[2])})"
        if op == "snap":
            return f"{self.e(t[1])}.snapshot({self.b(t[2])})"
        if op == "snap_":
            return f"{self.e(t[1])}.snapshot_({self.b(t[2])})"
        if op == "clk":
            self.clock = True
            return f"CLK.sample({self.b(t[1])})"
        if op == "lifte":
            self.clock = True
            self.use("lift_e")
            return f"lift_e(lambda a, b: a + b, CLK.sample({self.b(t[1])}), " \
                   f"CLK.sample({self.b(t[2])}))"
        if op == "eplus":
            self.clock = True
            return f"(CLK.sample({self.b(t[1])}) + CLK.sample({self.b(t[2])}))"
        raise AssertionError(t)

    # -- controllers ------------------------------------------------------------------------------
    def c(self, t: Term) -> str:
        op = t[0]
        if op == "wheels":
            self.use("WheelControl")
            self.caps.add("WheelControl")
            if t[1] is None:
                return "WheelControl.set_wheel_speeds((0.2, 0.2))"
            self.use("pair")
            b = self.b(t[1])
            return f"WheelControl.set_wheel_speeds(pair({b}, {b}))"
        if op == "speed":
            self.use("HeadingControl")
            self.caps.add("HeadingControl")
            return f"HeadingControl.set_speed({'0.3' if t[1] is None else self.b(t[1])})"
        if op == "heading":
            self.use("HeadingControl")
            self.caps.add("HeadingControl")
            if t[1] is None:
                return "HeadingControl.set_heading((90.0, 30.0))"
            self.use("pair")
            return f"HeadingControl.set_heading(pair({self.b(t[1])}, 30.0))"
        if op == "buzzer":
            self.use("Buzzer")
            self.caps.add("Buzzer")
            return f"Buzzer.set_buzzer({self.e(t[1])}.tag((440.0, 0.1)))"
        if op == "none":
            self.use("no_command")
            return "no_command()"
        if op == "raw":
            eff = t[1]
            self.use("Controller", eff)
            self.caps.add(_EFFECTOR_CAP[eff])
            value = {"SPEAKER": '"hi"', "CAMERA": "True", "GRIPPER": '"grasp"'}[eff]
            return f"Controller({{{eff}: {value}}}, name=\"{eff.lower()}\")"
        if op == "plus":
            return f"({self.c(t[1])} + {self.c(t[2])})"
        if op == "subsumes":
            self.use("subsumes", "with_priority")
            return (f"subsumes(with_priority({self.c(t[2])}, {self.b(t[4])}), "
                    f"with_priority({self.c(t[3])}, {self.b(t[5])})).{t[1]}")
        if op == "situ":
            self.use("situation")
            return (f"(situation({self.bb(t[1])}, {self.c(t[2])}) + "
                    f"situation({self.bb(t[3])}, {self.c(t[4])})).controller")
        if op == "vote":
            self.use("vote", "WHEELS", "lift", "const")
            self.caps.add("WheelControl")
            return (f"vote(WHEELS, [(0.2, 0.2), (0.0, 0.2)], "
                    f"[lift(lambda v: (v, 1), {self.b(t[1])}), const((1, 0))])")
        if op == "decl":
            name = f"ctl{self.ctls}"
            self.ctls += 1
            before = set(self.caps)
            self.caps = set()
            body = self.c(t[1])
            inner, self.caps = self.caps, before | self.caps
            sensing = {*_EVENT_CAP.values(), *_SENSOR_CAP.values()}
            reads = sorted(c for c in inner if c in sensing)
            writes = sorted(c for c in inner if c not in sensing)
            self.use("controller", *reads, *writes)
            self.helpers.append([
                f"@controller(reads=[{', '.join(reads)}], writes=[{', '.join(writes)}])",
                f"def {name}():", f"{_IND}return {body}"])
            return f"{name}()"
        raise AssertionError(t)

    # -- tasks ------------------------------------------------------------------------------------
    def t(self, t: Term) -> Lines:
        op = t[0]
        if op == "drive":
            ctl, n, via = t[1], t[2], t[3]
            self.use("after")
            if via == "method":  # mk_task with a timer is the same drive
                return self.call("mk_task", self.c(ctl), [f"after({_sec(n)})"])
            return self.method(self.call(via, self.c(ctl)), "till", [f"after({_sec(n)})"])
        if op == "run":
            return self.call("lift_t", self.c(t[1]))
        if op == "mk":
            return self.call("mk_task", self.c(t[1]), [self.e(t[2])])
        if op == "mkc":
            hi = "None" if t[4] is None else _sec(t[4])
            return self.call("mk_task", self.c(t[1]), [self.e(t[2])],
                             f'contract={self.call("declared", _sec(t[3]), hi, repr("drawn"))[0]}')
        if op == "wait":
            return self.call("wait", [self.e(t[1])])
        if op == "pure":
            return self.call("pure", str(t[1]))
        if op == "snapnow":
            return self.call("snapshot_now", self.b(t[1]))
        if op == "cmd":
            k = t[1]
            if k == "wheels":
                self.use("WHEELS")
                self.caps.add("WheelControl")
                return self.call("command", "WHEELS", "(0.1, 0.1)")
            if k == "speed":
                self.use("SPEED")
                self.caps.add("HeadingControl")
                return self.call("command", "SPEED", "0.2")
            cap = {"camera": "Camera", "grasp": "Gripper", "ungrasp": "Gripper",
                   "say": "Speaker", "beep": "Buzzer"}[k]
            self.caps.add(cap)
            given = {"camera": ("True",), "say": ('"hello"',)}.get(k, ())
            return self.call(k, *given)
        if op == "send":
            return self.call("send", f'"{t[1]}"', str(t[2]))
        if op == "recv":
            return self.call("receive", *(() if t[1] is None else (f'"{t[1]}"',)))
        if op == "getstate":
            return self.call("get_state")
        if op == "setstate":
            f = f"lambda s: (s or 0) + {t[2]}" if t[1] == "add" else f"lambda _: {t[2]}"
            return self.call("set_state", f)
        if op == "setkey":
            self.state_helpers()
            f = ('lambda s: {**_as_dict(s), "a": (_as_dict(s).get("a") or 0) + ' + str(t[2]) + '}'
                 if t[1] == "add" else 'lambda s: {**_as_dict(s), "a": ' + str(t[2]) + '}')
            return self.call("set_state", f)
        if op == "getkey":
            self.state_helpers()
            return self.method(self.call("get_state"), "map", 'lambda s: _as_dict(s).get("a")')
        if op == "mutkey":
            self.state_helpers()
            return self.method(self.call("get_state"), "map",
                               f'lambda s: _as_dict(s).__setitem__("a", {t[1]})')
        if op == "snapball":
            return self.call("snapshot_now", self.b(("sens", "ball")))
        if op == "dbset":
            return self.call("db_set", f'"{t[1]}"', str(t[2]))
        if op == "dbupd":
            return self.call("db_update", f'"{t[1]}"', f"lambda v: v + {t[2]}", "0")
        if op == "signal":
            return self.call(t[1], f'"{t[2]}"')
        if op in ("signal_db", "send_db"):
            # the name or topic goes through db, which the checker does not track
            key = "nm" if op == "signal_db" else "tp"
            self.use("db", "db_set", "snapshot_now", t[1])
            use = f"{t[1]}(v)" if op == "signal_db" else f"send(v, {t[2]})"
            value = t[2] if op == "signal_db" else t[1]
            if op == "send_db":
                self.use("send")
                self.names.discard(t[1])
            return [f'db_set("{key}", "{value}").then(lambda _: snapshot_now(db("{key}"))'
                    f'.then(lambda v: {use}))']
        if op == "fail":
            self.use("fail")
            return [f'fail({t[1]}("failed"))']
        if op == "race":
            style, kids = t[1], t[2]
            if style == "or":
                a, b = (self.t(k) for k in kids)
                return ["(", *_indent(a), *_indent(["| " + b[0], *b[1:]]), ")"]
            return self.call("race", *(self.t(k) for k in kids))
        if op == "both":
            if t[1] == "and":
                a, b = self.t(t[2]), self.t(t[3])
                return ["(", *_indent(a), *_indent(["& " + b[0], *b[1:]]), ")"]
            return self.call("both", self.t(t[2]), self.t(t[3]))
        if op == "par":
            return self.call("parallel", *(self.t(k) for k in t[1]))
        if op == "then":
            return self.method(self.t(t[1]), "then", ["lambda _: (", *_indent(self.t(t[2])),
                                                      ")"])
        if op == "limit":
            style, n, body = t[1], t[2], self.t(t[3])
            if style == "method":
                return self.method(body, "time_limit", _sec(n))
            return self.call(style, _sec(n), body)
        if op == "till":
            return self.method(self.t(t[1]), "till", [self.e(t[2])])
        if op == "tillb":
            self.use("when", "lift")
            pred = {"any": "lambda d: len(d) > 0", "wheels": 'lambda d: "wheels" in d',
                    "none": "lambda d: not d"}[t[2]]
            return self.method(self.t(t[1]), "till_b",
                               f"lambda out: when(lift({pred}, out))")
        if op == "parobs":
            self.use("when", "lift")
            pred = {"any": "lambda d: len(d) > 0", "wheels": 'lambda d: "wheels" in d'}[t[3]]
            right = self.method(self.t(t[2]), "till", [f"when(lift({pred}, o))"])
            return self.call("par_obs", ["lambda o: (", *_indent(self.t(t[1])), ")"],
                             ["lambda o: (", *_indent(right), ")"])
        if op == "repeat":
            return self.call("repeat", str(t[1]), self.t(t[2]))
        if op == "forever":
            return self.call("forever", self.t(t[1]))
        if op == "periodic":
            return self.call("periodic", _sec(t[1]), self.t(t[2]))
        if op == "scope":
            return self.call("scope", self.t(t[1]))
        if op == "spawn":
            return self.call("spawn", f'"{t[1]}"', self.t(t[2]))
        if op == "named":
            args: list[Lines | str] = [f'"{t[1]}"', self.t(t[2])]
            if t[3] is not None:
                args.append(["on_interrupt=", *_indent(self.t(t[3]))])
            if t[4] is not None:
                args.append(["on_resume=", *_indent(self.t(t[4]))])
            if not t[5]:
                args.append("restart=False")
            return self.call("named", *args)
        if op == "catch":
            return self.call("catch", self.t(t[1]), t[2],
                             ["lambda ex: (", *_indent(self.t(t[3])), ")"])
        if op == "maintain":
            return self.call("maintain", self.bb(t[1]), self.t(t[2]), self.t(t[3]))
        if op == "tmap":
            return self.method(self.t(t[1]), "map", t[2])
        if op == "bmap":
            f = {"same": "lambda c: c", "none": "lambda c: no_command()",
                 "speed": "lambda c: HeadingControl.set_speed(0.1)"}[t[2]]
            if t[2] == "none":
                self.use("no_command")
            if t[2] == "speed":
                self.use("HeadingControl")
                self.caps.add("HeadingControl")
            return self.method(self.t(t[1]), "bmap", f)
        if op == "tsnap":
            return self.method(self.t(t[1]), "snapshot", self.b(t[2]))
        if op == "tsnapb":
            return self.method(self.t(t[1]), "snapshot", self.b(("sens", "ball")))
        if op == "gsnap":  # ("gsnap", sensor, guard, task or None)
            guard = f"holds({self.bb(t[2])})"
            reading = self.b(("sens", t[1]))
            self.use("holds")
            if t[3] is None:
                return self.call("wait", f"{guard}.snapshot_({reading})")
            cut = self.method(self.method(self.t(t[3]), "till", guard), "snapshot", reading)
            return self.method(cut, "map", "lambda r: r[1]")
        if op == "call":
            return [f"{t[1]}({_arg(t[1], t[2])})"]
        if op == "gen_seq":
            name = f"seq{self.seqs}"
            self.seqs += 1
            steps: Lines = []
            for item in t[1]:
                steps += self.stmt(("yield", item))
            self.use("task")
            self.helpers.append(["@task", f"def {name}():", *_indent(steps)])
            return [f"{name}()"]
        raise AssertionError(t)

    # -- generator functions ----------------------------------------------------------------------
    def stmts(self, ss: tuple[Term, ...]) -> Lines:
        out: Lines = []
        for s in ss:
            out += self.stmt(s)
        return out or ["pass"]

    def stmt(self, s: Term) -> Lines:
        op = s[0]
        if op in ("bind", "yield"):
            lines = self.t(s[-1])
            lead = f"{s[1]} = yield " if op == "bind" else "yield "
            if len(lines) == 1:
                return [lead + lines[0]]
            return [lead + "(", *_indent(lines), ")"]
        if op == "assign":
            return [f"{s[1]} = {s[2]}"]
        if op == "if":
            self._py_names(s[1])
            out = [f"if {s[1]}:", *_indent(self.stmts(s[2]))]
            if s[3]:
                out += ["else:", *_indent(self.stmts(s[3]))]
            return out
        if op == "for":
            return [f"for {s[1]} in range({s[2]}):", *_indent(self.stmts(s[3]))]
        if op == "forin":
            return [f"for {s[1]} in {s[2]}:", *_indent(self.stmts(s[3]))]
        if op == "while":
            return [f"{s[1]} = {s[2]}", f"while {s[1]} > 0:", f"{_IND}{s[1]} -= 1",
                    *_indent(self.stmts(s[3]))]
        if op == "loop":
            return ["while True:", *_indent(self.stmts(s[1]))]
        if op == "popyield":  # ("popyield", list local, task, task, what is put back)
            _, xs, a, b, k = s
            return [f"{xs} = [1, 0]", "while True:", f"{_IND}yield (",
                    *_indent(self.t(a), _IND * 2), f"{_IND * 2}if {xs}.pop() == 0 else",
                    *_indent(self.t(b), _IND * 2), f"{_IND})", f"{_IND}{xs}.append({k})"]
        if op == "loopn":
            return ["while True:", f"{_IND}n += 1", *_indent(self.stmts(s[1]))]
        if op == "break":
            return ["break"]
        if op == "try":
            exc = "(Oops, Lost) as ex" if s[2] == "both" else s[2]
            return ["try:", *_indent(self.stmts(s[1])), f"except {exc}:",
                    *_indent(self.stmts(s[3]))]
        if op == "raise":
            return [f'raise {s[1]}("raised")']
        if op == "reraise":  # only the last statement of a handler
            return ["raise"]
        if op == "return":
            return [f"return {s[1]}"]
        if op == "tail":
            return [f"return {s[1]}({_arg(s[1], s[2])})"]
        raise AssertionError(s)

    def _py_names(self, text: str) -> None:
        if "TIMED_OUT" in text:
            self.use("TIMED_OUT")
        if "Task)" in text:
            self.use("Task")

    def gen_def(self, d: Term) -> Lines:
        body = self.stmts(d[2])
        if not any("yield" in x for x in body):  # a task function must be a generator
            self.use("pure")
            body = ["yield pure(None)", *body]
        self.use("task")
        return ["@task", f"def {d[1]}(n):", *_indent(body)]

    # -- assumptions and properties ---------------------------------------------------------------
    def event_ref(self, name: str, style: int) -> str:
        if style == 0:
            return f'"{name}"'
        return self.e(("ev", name))

    def assumption(self, a: Term, i: int) -> str:
        kind, ev = a[0], a[1]
        self.use(kind)
        ref = self.event_ref(ev, i % 2)
        if kind == "at_most":
            return f"at_most({ref}, {a[2]})"
        if kind in ("not_before", "min_separation"):
            return f"{kind}({ref}, {_sec(a[2])})"
        return f"occurs_within({ref}, {_sec(a[2])}, {_sec(a[3])})"

    def prop(self, p: Term, i: int) -> str:
        if p[0] == "deadline":
            self.use("deadline")
            return f'deadline({_sec(p[1])}, "d{i}")'
        self.use(p[0])
        return f'{p[0]}({self.bb(p[1])}, "{p[2]}")'


def render(term: SpecTerm, doc: str = "A spec drawn by the differential harness.") -> str:
    """The spec module of ``term`` (Python source)."""
    m = _Module()
    defs = [m.gen_def(d) for d in term.defs]
    task = m.t(term.task)
    assumptions = [m.assumption(a, i) for i, a in enumerate(term.assumptions)]
    props = [m.prop(p, i) for i, p in enumerate(term.properties)]
    m.use("spec")
    robot = ""
    if term.robot:
        if term.messages:
            m.caps.add("Messages")
        m.use("Robot", *sorted(m.caps))
        robot = f'    robot=Robot("gen", [{", ".join(sorted(m.caps))}]),'
    uses_exc = any(e in line for e in ("Oops", "Lost") for block in (*defs, task, *m.helpers)
                   for line in block)
    if uses_exc:
        m.use("TaskException")
    if m.clock:
        m.use("Clock")
    out: Lines = [f'"""{doc}"""', "", "from frob_spec import ("]
    out += _indent(_wrap(sorted(m.names)))
    out += [")", ""]
    if m.clock:
        out += ['CLK = Clock("clk", period=3)', ""]
    if uses_exc:
        out += ["", "class Oops(TaskException):", f"{_IND}pass", "", "",
                "class Lost(TaskException):", f"{_IND}pass", ""]
    for block in [*m.helpers, *defs]:
        out += ["", *block, ""]
    out += ["", "TASK = (", *_indent(task), ")", "", f"{SPEC_NAME} = spec(", f"{_IND}TASK,",
            f'{_IND}name="{SPEC_NAME}",']
    if robot:
        out.append(robot)
    out.append(f"{_IND}assumptions=[")
    out += [f"{_IND * 2}{a}," for a in assumptions]
    out.append(f"{_IND}],")
    out.append(f"{_IND}properties=[")
    out += [f"{_IND * 2}{p}," for p in props]
    out += [f"{_IND}],", ")", ""]
    return "\n".join(out)


def _wrap(names: list[str], width: int = 92) -> Lines:
    lines: Lines = []
    cur = ""
    for n in names:
        piece = f"{n},"
        if cur and len(cur) + 1 + len(piece) > width:
            lines.append(cur)
            cur = piece
        else:
            cur = f"{cur} {piece}" if cur else piece
    if cur:
        lines.append(cur)
    return lines


def build(term: SpecTerm, folder: Path, stem: str | None = None) -> tuple[Spec, Path]:
    """Write ``term``'s module into ``folder`` and load it as ``frob-check`` does."""
    import sys

    from frob_spec.loader import _module_name, find_spec, load_path

    source = render(term)
    stem = stem or "spec_" + hashlib.sha256(source.encode()).hexdigest()[:12]
    path = folder / f"{stem}.py"
    write_atomically(path, source)
    m = load_path(path)
    sys.modules.pop(_module_name(path), None)  # a soak loads thousands: keep none of them
    return find_spec(m, SPEC_NAME), path


def _arg(fname: str, arg: object) -> str:
    """The argument of a call of a drawn task function: by keyword for every other
    function (``g1(n=2)``), as users write it, so both ways of calling are lowered."""
    return f"n={arg}" if fname[1:].isdigit() and int(fname[1:]) % 2 == 1 else str(arg)
