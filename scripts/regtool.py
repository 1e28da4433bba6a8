#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""regtool.py: the OMU register map, written once, generated into RTL, C++ and docs.

Reads rtl/reg/omu_regs.json, validates it, and writes (deterministically):
  rtl/reg/omu_reg_pkg.sv          package omu_reg_pkg: offsets, reset values, reg2hw_t/hw2reg_t
  rtl/reg/omu_regs.sv             module omu_regs: AXI4-Lite slave (omu_axil_slave) + register file
  harness/include/omu/driver/omu_regs.h  namespace omu::regs: offsets, fields, resets, register table
  docs/registers.md               the programmer's reference

Usage:
  scripts/regtool.py            regenerate the files in place
  scripts/regtool.py --check    regenerate into a temporary directory; exit 1 with a diff if a
                                committed file is missing or stale (a ctest test runs this)
  scripts/regtool.py --json F --root DIR   other input / output root

JSON format (see the comment at the top of rtl/reg/omu_regs.json):
  {"name", "width": 32, "space": 4096, "registers": [REG...], "reserved": [{offset, size, desc}]}
  REG   = {name (UPPER_SNAKE), offset, access, desc, fields: [FIELD...],
           width: 32|64 (64: ro only, two words NAME_LO/NAME_HI), count: N (ro only),
           qe: bool (rw only), group: [rw register names] (push only)}
  FIELD = {name (lower_snake), bits "msb:lsb" | "bit", desc, access (default: the register's),
           reset (rw, w1c, const), const: bool (ro only),
           set_by: "slverr" | "push_timeout" (w1c only: set by the register file itself),
           role: "push_timeout" (one rw field: a push that waits this many cycles for its
           ready is dropped and answered SLVERR; 0: wait forever)}

The generated SV stays inside the subset Verilator 5.006 and Yosys 0.23 both accept
(docs/style.md): qualified package names, no casts to types, no struct literals, no two packed
dimensions in one declaration (arrays in reg2hw/hw2reg are flat vectors of N elements).
"""

import argparse
import difflib
import json
import os
import re
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
JSON_REL = "rtl/reg/omu_regs.json"
OUT_PKG = "rtl/reg/omu_reg_pkg.sv"
OUT_RTL = "rtl/reg/omu_regs.sv"
OUT_HDR = "harness/include/omu/driver/omu_regs.h"
OUT_DOC = "docs/registers.md"
OUTPUTS = (OUT_PKG, OUT_RTL, OUT_HDR, OUT_DOC)

ACCESS = ("ro", "rw", "w1c", "wo_pulse", "push")
REG_KEYS = {"name", "offset", "access", "desc", "fields", "width", "count", "qe", "group"}
FIELD_KEYS = {"name", "bits", "desc", "access", "reset", "const", "set_by", "role"}
SET_BY = ("slverr", "push_timeout")
# Member names the generator adds to the structs; fields may not use them.
GEN_MEMBERS = {"qe", "valid", "ready"}
SV_KEYWORDS = set("""
accept_on alias always always_comb always_ff always_latch and assert assign assume automatic
before begin bind bins binsof bit break buf bufif0 bufif1 byte case casex casez cell chandle
checker class clocking cmos config const constraint context continue cover covergroup coverpoint
cross deassign default defparam design disable dist do edge else end endcase endchecker endclass
endclocking endconfig endfunction endgenerate endgroup endinterface endmodule endpackage
endprimitive endprogram endproperty endspecify endsequence endtable endtask enum event eventually
expect export extends extern final first_match for force foreach forever fork forkjoin function
generate genvar global highz0 highz1 if iff ifnone ignore_bins illegal_bins implements implies
import incdir include initial inout input inside instance int integer interconnect interface
intersect join join_any join_none large let liblist library local localparam logic longint
macromodule matches medium modport module nand negedge nettype new nexttime nmos nor
noshowcancelled not notif0 notif1 null or output package packed parameter pmos posedge primitive
priority program property protected pull0 pull1 pulldown pullup pulsestyle_ondetect
pulsestyle_onevent pure rand randc randcase randsequence rcmos real realtime ref reg
reject_on release repeat restrict return rnmos rpmos rtran rtranif0 rtranif1 s_always
s_eventually s_nexttime s_until s_until_with scalared sequence shortint shortreal showcancelled
signed small soft solve specify specparam static string strong strong0 strong1 struct super
supply0 supply1 sync_accept_on sync_reject_on table tagged task this throughout time timeprecision
timeunit tran tranif0 tranif1 tri tri0 tri1 triand trior trireg type typedef union unique unique0
unsigned until until_with untyped use uwire var vectored virtual void wait wait_order wand weak
weak0 weak1 while wildcard wire with within wor xnor xor
""".split())
CXX_KEYWORDS = set("""
alignas alignof and asm auto bitand bitor bool break case catch char class compl const constexpr
continue default delete do double else enum explicit export extern false float for friend goto if
inline int long mutable namespace new noexcept not nullptr operator or private protected public
register return short signed sizeof static struct switch template this throw true try typedef
typeid typename union unsigned using virtual void volatile while xor
""".split())

HEADER_LINES = ["Copyright 2026 The OMU Authors", "SPDX-License-Identifier: Apache-2.0", "",
                "Generated by scripts/regtool.py from rtl/reg/omu_regs.json, do not edit.",
                "Regenerate with: python3 scripts/regtool.py"]


class MapError(Exception):
    pass


# ------------------------------------------------------------------------------------------
# Model
# ------------------------------------------------------------------------------------------
class Field:
    def __init__(self, reg, d):
        self.reg = reg
        unknown = set(d) - FIELD_KEYS
        if unknown:
            raise MapError("%s: field %s: unknown keys %s" % (reg.name, d.get("name"), sorted(unknown)))
        self.name = req(d, "name", "%s: field" % reg.name)
        where = "%s.%s" % (reg.name, self.name)
        if not re.fullmatch(r"[a-z][a-z0-9_]*", self.name) or self.name.endswith("_"):
            raise MapError("%s: field names are lower_snake_case" % where)
        if self.name in SV_KEYWORDS or self.name in CXX_KEYWORDS or self.name in GEN_MEMBERS:
            raise MapError("%s: field name is a reserved word" % where)
        self.desc = req(d, "desc", where)
        bits = str(req(d, "bits", where))
        m = re.fullmatch(r"\s*(\d+)\s*(?::\s*(\d+)\s*)?", bits)
        if not m:
            raise MapError("%s: bits must be \"msb:lsb\" or \"bit\", got %r" % (where, bits))
        self.msb = int(m.group(1))
        self.lsb = int(m.group(2)) if m.group(2) is not None else self.msb
        if self.lsb > self.msb:
            raise MapError("%s: bits %s: msb < lsb" % (where, bits))
        if self.msb >= reg.width:
            raise MapError("%s: bits %s outside the %d-bit register" % (where, bits, reg.width))
        self.width = self.msb - self.lsb + 1
        self.access = d.get("access", reg.access)
        if self.access not in ACCESS:
            raise MapError("%s: access %r not one of %s" % (where, self.access, ACCESS))
        self.const = bool(d.get("const", False))
        if self.const and self.access != "ro":
            raise MapError("%s: const is only for ro fields" % where)
        self.set_by = d.get("set_by")
        if self.set_by is not None and (self.access != "w1c" or self.set_by not in SET_BY):
            raise MapError("%s: set_by must be one of %s on a w1c field" % (where, SET_BY))
        self.role = d.get("role")
        if self.role is not None and (self.role != "push_timeout" or self.access != "rw"):
            raise MapError("%s: role must be \"push_timeout\" on an rw field" % where)
        has_reset = "reset" in d
        if self.access in ("rw", "w1c") or self.const:
            if not has_reset:
                raise MapError("%s: %s field needs a reset value" % (where, "const" if self.const
                                                                    else self.access))
            self.reset = to_int(d["reset"], where + ".reset")
        elif self.access == "wo_pulse":
            self.reset = to_int(d.get("reset", 0), where + ".reset")
            if self.reset != 0:
                raise MapError("%s: a wo_pulse field resets to 0" % where)
        else:
            if has_reset:
                raise MapError("%s: a %s field has no reset value (the hardware drives it)"
                               % (where, "push" if self.access == "push" else "ro"))
            self.reset = 0
        if self.reset < 0 or self.reset >= (1 << self.width):
            raise MapError("%s: reset 0x%x does not fit %d bits" % (where, self.reset, self.width))

    # Names in the generated code.
    @property
    def sv(self):  # storage signal base name
        return "%s_%s" % (self.reg.lname, self.name)

    @property
    def camel(self):
        return self.reg.camel + camel(self.name)

    @property
    def hw_driven(self):  # an ro field whose value comes from hw2reg
        return self.access == "ro" and not self.const

    @property
    def readable(self):  # reads return the field's value (else 0)
        return self.access in ("ro", "rw", "w1c")

    @property
    def mask(self):
        return ((1 << self.width) - 1) << self.lsb


class Reg:
    def __init__(self, d):
        unknown = set(d) - REG_KEYS
        if unknown:
            raise MapError("register %s: unknown keys %s" % (d.get("name"), sorted(unknown)))
        self.name = req(d, "name", "register")
        if not re.fullmatch(r"[A-Z][A-Z0-9_]*", self.name) or self.name.endswith("_") or \
                "__" in self.name:
            raise MapError("register %s: names are UPPER_SNAKE_CASE" % self.name)
        if self.lname in SV_KEYWORDS or self.lname in CXX_KEYWORDS:
            raise MapError("register %s: name is a reserved word" % self.name)
        self.offset = to_int(req(d, "offset", self.name), self.name + ".offset")
        self.access = req(d, "access", self.name)
        if self.access not in ACCESS:
            raise MapError("register %s: access %r not one of %s" % (self.name, self.access, ACCESS))
        self.desc = req(d, "desc", self.name)
        self.width = to_int(d.get("width", 32), self.name + ".width")
        if self.width not in (32, 64):
            raise MapError("register %s: width is 32 or 64" % self.name)
        self.count = to_int(d.get("count", 1), self.name + ".count")
        if self.count < 1:
            raise MapError("register %s: count >= 1" % self.name)
        self.qe = bool(d.get("qe", False))
        self.group_names = list(d.get("group", []))
        self.group = []  # resolved Regs
        self.owner = None  # push register whose group holds this register
        self.fields = [Field(self, f) for f in req(d, "fields", self.name)]
        if not self.fields:
            raise MapError("register %s: no fields" % self.name)
        self.fields.sort(key=lambda f: f.lsb)
        names = set()
        for f in self.fields:
            if f.name in names:
                raise MapError("register %s: two fields named %s" % (self.name, f.name))
            names.add(f.name)
        for a, b in zip(self.fields, self.fields[1:]):
            if b.lsb <= a.msb:
                raise MapError("register %s: fields %s and %s overlap" % (self.name, a.name, b.name))
        accs = {f.access for f in self.fields}
        if "push" in accs and accs != {"push"}:
            raise MapError("register %s: a push register has only push fields" % self.name)
        if self.is_push and self.access != "push":
            raise MapError("register %s: push fields need access push on the register" % self.name)
        if self.width == 64 and accs != {"ro"}:
            raise MapError("register %s: 64-bit registers are read-only (ro fields only)" % self.name)
        if self.count > 1 and accs != {"ro"}:
            raise MapError("register %s: arrays (count > 1) are supported for ro registers only"
                           % self.name)
        if self.qe and "rw" not in accs:
            raise MapError("register %s: qe needs an rw field" % self.name)
        if self.group_names and not self.is_push:
            raise MapError("register %s: only push registers have a group" % self.name)
        if any(f.set_by for f in self.fields) and self.count > 1:
            raise MapError("register %s: set_by on an array" % self.name)
        self.stride = self.width // 8
        align = 4
        if self.offset % align:
            raise MapError("register %s: offset 0x%x not 4-byte aligned" % (self.name, self.offset))

    @property
    def lname(self):
        return self.name.lower()

    @property
    def camel(self):
        return camel(self.name)

    @property
    def is_push(self):
        return any(f.access == "push" for f in self.fields)

    @property
    def writable(self):  # a write can succeed (anything else answers SLVERR)
        return any(f.access in ("rw", "w1c", "wo_pulse", "push") for f in self.fields)

    @property
    def all_const(self):
        return all(f.const for f in self.fields)

    @property
    def reset_known(self):  # the whole read value after reset is defined by the map
        return not any(f.hw_driven for f in self.fields)

    @property
    def reset_value(self):
        v = 0
        for f in self.fields:
            if f.readable:
                v |= f.reset << f.lsb
        return v

    def words(self):
        """(suffix, byte offset of element 0, half) per 32-bit word."""
        if self.width == 64:
            return [("_LO", self.offset, 0), ("_HI", self.offset + 4, 1)]
        return [("", self.offset, 0)]

    def size(self):
        return self.count * self.stride

    def access_str(self):
        accs = []
        for f in self.fields:
            a = "ro (const)" if f.const else f.access
            if a not in accs:
                accs.append(a)
        if set(accs) == {"ro", "ro (const)"}:
            accs = ["ro"]
        return "/".join(accs)

    # Struct members, MSB first: (name, width, kind, field or None, comment)
    def reg2hw_members(self):
        m = []
        if self.is_push:
            m.append(("valid", 1, "valid", None, "transfer valid: held until hw2reg.%s.ready" % self.lname))
            for g in self.group:
                for f in reversed(g.fields):
                    m.append((f.name, f.width, "group", f, "%s[%s] sampled with the push" % (g.name, bits_str(f))))
            for f in reversed(self.fields):
                m.append((f.name, f.width, "push", f, "%s[%s], the written value" % (self.name, bits_str(f))))
            return m
        if self.owner is not None:
            return m  # storage is seen through the push register's transfer
        for f in reversed(self.fields):
            if f.access == "rw" and f.role is None:  # a role field is used inside the register file
                m.append((f.name, f.width, "rw", f, "%s[%s]" % (self.name, bits_str(f))))
            elif f.access == "w1c":
                m.append((f.name, f.width, "w1c", f, "%s[%s], sticky value" % (self.name, bits_str(f))))
            elif f.access == "wo_pulse":
                m.append((f.name, f.width, "pulse", f, "%s[%s], one-cycle pulse on a written 1"
                          % (self.name, bits_str(f))))
        if self.qe and m:
            m.append(("qe", 1, "qe", None, "one-cycle pulse: %s was written" % self.name))
        return m

    def hw2reg_members(self):
        m = []
        if self.is_push:
            m.append(("ready", 1, "ready", None, "the hardware takes the %s transfer" % self.name))
            return m
        for f in reversed(self.fields):
            if f.hw_driven:
                m.append((f.name, f.width, "ro", f, "%s[%s]" % (self.name, bits_str(f))))
            elif f.access == "w1c" and f.set_by is None:
                m.append((f.name + "_set", 1 if f.width == 1 else f.width, "set", f,
                          "pulse: set %s.%s" % (self.name, f.name)))
        return m


class RegMap:
    def __init__(self, d):
        for k in ("name", "width", "space", "registers"):
            if k not in d:
                raise MapError("top level: missing %r" % k)
        self.name = d["name"]
        self.width = to_int(d["width"], "width")
        if self.width != 32:
            raise MapError("only 32-bit data is supported")
        self.space = to_int(d["space"], "space")
        if self.space & (self.space - 1) or self.space < 16:
            raise MapError("space must be a power of two")
        self.addr_w = self.space.bit_length() - 1
        self.regs = [Reg(r) for r in d["registers"]]
        self.regs.sort(key=lambda r: r.offset)
        self.reserved = []
        for i, r in enumerate(d.get("reserved", [])):
            off = to_int(req(r, "offset", "reserved[%d]" % i), "reserved offset")
            size = to_int(req(r, "size", "reserved[%d]" % i), "reserved size")
            self.reserved.append((off, size, r.get("desc", "")))
        self.reserved.sort()
        self._validate()

    def _validate(self):
        by_name = {}
        words = {}
        for r in self.regs:
            for n in [r.name] + [r.name + s for s, _, _ in r.words() if s]:
                if n in by_name:
                    raise MapError("register name %s used twice" % n)
                by_name[n] = r
            for suffix, off0, _ in r.words():
                for i in range(r.count):
                    a = off0 + i * r.stride
                    if a + 4 > self.space:
                        raise MapError("%s%s[%d] at 0x%x is outside the %d-byte space"
                                       % (r.name, suffix, i, a, self.space))
                    if a in words:
                        raise MapError("%s overlaps %s at 0x%03x" % (r.name, words[a].name, a))
                    words[a] = r
        # camelCase / lower names must stay unique too
        for attr in ("camel", "lname"):
            seen = {}
            for r in self.regs:
                k = getattr(r, attr)
                if k in seen:
                    raise MapError("registers %s and %s map to the same name %s"
                                   % (seen[k], r.name, k))
                seen[k] = r.name
        self.by_name = by_name
        # groups
        for r in self.regs:
            names = set(f.name for f in r.fields)
            for gn in r.group_names:
                g = by_name.get(gn)
                if g is None or g.name != gn:
                    raise MapError("%s: group member %s does not exist" % (r.name, gn))
                if {f.access for f in g.fields} != {"rw"} or g.count != 1 or g.qe:
                    raise MapError("%s: group member %s must be a plain rw register" % (r.name, gn))
                if g.owner is not None:
                    raise MapError("%s: %s is already in the group of %s" % (r.name, gn, g.owner.name))
                for f in g.fields:
                    if f.name in names:
                        raise MapError("%s: field name %s appears twice in the push group"
                                       % (r.name, f.name))
                    names.add(f.name)
                g.owner = r
                r.group.append(g)
        # reserved ranges: aligned, inside the space, no overlap with registers or each other
        prev_end = 0
        for off, size, _ in self.reserved:
            if off % 4 or size % 4 or size <= 0 or off + size > self.space:
                raise MapError("reserved range 0x%x+0x%x: aligned, non-empty, inside the space"
                               % (off, size))
            if off < prev_end:
                raise MapError("reserved ranges overlap at 0x%x" % off)
            prev_end = off + size
            for a in range(off, off + size, 4):
                if a in words:
                    raise MapError("reserved range 0x%x+0x%x overlaps %s" % (off, size, words[a].name))
        # every word is a register or reserved, so docs/registers.md lists the whole space
        if self.reserved:
            covered = set(words)
            for off, size, _ in self.reserved:
                covered.update(range(off, off + size, 4))
            missing = [a for a in range(0, self.space, 4) if a not in covered]
            if missing:
                raise MapError("0x%03x (and %d more words) is neither a register nor reserved"
                               % (missing[0], len(missing) - 1))
        self.words = words
        # the push timeout: one rw field with role push_timeout, and the w1c flag it sets
        roles = [(r, f) for r in self.regs for f in r.fields if f.role == "push_timeout"]
        flags = [(r, f) for r in self.regs for f in r.fields if f.set_by == "push_timeout"]
        if len(roles) > 1 or len(flags) > 1:
            raise MapError("at most one push_timeout field and one flag set by it")
        if bool(roles) != bool(flags):
            raise MapError("a push_timeout field needs a w1c flag with set_by push_timeout, and back")
        if roles and (roles[0][0].count > 1 or not any(r.is_push for r in self.regs)):
            raise MapError("push_timeout: a single register, and push registers to time out")
        if roles and roles[0][1].width != 32:
            raise MapError("push_timeout: the field must be 32 bits")
        self.push_timeout = roles[0][1] if roles else None
        self.push_timeout_reg = roles[0][0] if roles else None
        # reg2hw / hw2reg layout: members of the top structs, first register = MSB
        self.reg2hw = []  # (reg, members, width)
        self.hw2reg = []
        for r in self.regs:
            m = r.reg2hw_members()
            if m:
                self.reg2hw.append((r, m, sum(w for _, w, _, _, _ in m)))
            m = r.hw2reg_members()
            if m:
                self.hw2reg.append((r, m, sum(w for _, w, _, _, _ in m)))
        if not self.reg2hw or not self.hw2reg:
            raise MapError("reg2hw and hw2reg must both have members")
        self.reg2hw_bits = sum(w for _, _, w in self.reg2hw)
        self.hw2reg_bits = sum(w * r.count for r, _, w in self.hw2reg)

    def regs64(self):
        return [r for r in self.regs if r.width == 64]

    def pushes(self):
        return [r for r in self.regs if r.is_push]

    def layout(self, which):
        """{(reg name, member name): absolute lsb of element 0}, plus element bits per reg."""
        entries = self.reg2hw if which == "reg2hw" else self.hw2reg
        pos = {}
        elem = {}
        top = self.reg2hw_bits if which == "reg2hw" else self.hw2reg_bits
        for r, members, w in entries:
            total = w * r.count
            base = top - total  # lsb of this register's member
            top = base
            elem[r.name] = w
            p = base + w
            for name, mw, _, _, _ in members:
                p -= mw
                pos[(r.name, name)] = p
        return pos, elem


def req(d, key, where):
    if key not in d:
        raise MapError("%s: missing %r" % (where, key))
    return d[key]


def to_int(v, where):
    if isinstance(v, bool):
        raise MapError("%s: expected a number" % where)
    if isinstance(v, int):
        return v
    if isinstance(v, str):
        try:
            return int(v, 0)
        except ValueError:
            pass
    raise MapError("%s: expected an integer or a \"0x..\" string, got %r" % (where, v))


def camel(name):
    return "".join(p[:1].upper() + p[1:].lower() for p in name.split("_"))


def bits_str(f):
    return "%d" % f.lsb if f.width == 1 else "%d:%d" % (f.msb, f.lsb)


def vec(w):
    return "logic" if w == 1 else "logic [%d:0]" % (w - 1)


def svlit(w, v):
    return "%d'h%x" % (w, v)


def comment_block(prefix, lines):
    return "\n".join((prefix + " " + l).rstrip() for l in lines) + "\n"


# ------------------------------------------------------------------------------------------
# rtl/reg/omu_reg_pkg.sv
# ------------------------------------------------------------------------------------------
def gen_pkg(rm):
    aw = rm.addr_w
    o = []
    o.append(comment_block("//", HEADER_LINES))
    o.append("""//
// omu_reg_pkg: the OMU register map for the RTL (docs/registers.md is the reference).
//   - <Reg>Offset: byte offset of each 32-bit word (<Reg>LoOffset/<Reg>HiOffset for 64-bit
//     registers; arrays: element 0, with <Reg>Count elements <Reg>Stride bytes apart).
//   - <Reg><Field>Resval: reset values of rw and w1c fields, values of constant fields.
//   - reg2hw_t (register file -> hardware) and hw2reg_t (hardware -> register file), one
//     member per register, named after it in lower case. Arrays are flat vectors of <Reg>Count
//     elements of the typedef <reg>_hw2reg_t: element i is [i*<Reg>Hw2regW +: <Reg>Hw2regW].
//     Push registers: reg2hw.<reg>.valid holds until hw2reg.<reg>.ready; the written fields
//     and the fields of the rw registers of its group travel with it (the group registers
//     have no reg2hw member of their own).
package omu_reg_pkg;

  localparam int unsigned AddrW = %d;  // %d-byte register space
  localparam int unsigned DataW = 32;

  // -------------------------------------------------------------------------------------------
  // Address map (byte offsets)
  // -------------------------------------------------------------------------------------------
""" % (aw, rm.space))
    for r in rm.regs:
        acc = r.access_str()
        for suffix, off, _ in r.words():
            nm = r.camel + camel(suffix[1:]) if suffix else r.camel
            arr = " (element 0)" if r.count > 1 else ""
            o.append("  localparam logic [AddrW-1:0] %-24s = %d'h%03x;  // %s%s, %s%s\n"
                     % (nm + "Offset", aw, off, r.name, suffix, acc, arr))
        if r.count > 1:
            o.append("  localparam int unsigned      %-24s = %d;\n" % (r.camel + "Count", r.count))
            o.append("  localparam int unsigned      %-24s = %d;  // bytes between elements\n"
                     % (r.camel + "Stride", r.stride))
    o.append("""
  // -------------------------------------------------------------------------------------------
  // Reset values of rw and w1c fields; values of constant fields
  // -------------------------------------------------------------------------------------------
""")
    for r in rm.regs:
        for f in r.fields:
            if f.access in ("rw", "w1c") or f.const:
                o.append("  localparam %-13s %-26s = %s;  // %s.%s\n"
                         % (vec(f.width), f.camel + "Resval", svlit(f.width, f.reset), r.name, f.name))
    pos, _ = rm.layout("reg2hw")
    o.append("""
  // -------------------------------------------------------------------------------------------
  // reg2hw: register file -> hardware (all members are flip-flops in omu_regs)
  // -------------------------------------------------------------------------------------------
""")
    for r, members, w in rm.reg2hw:
        o.append("  typedef struct packed {\n")
        for name, mw, _, _, cmt in members:
            o.append("    %-13s %-22s // %s\n" % (vec(mw), name + ";", cmt))
        o.append("  } %s_reg2hw_t;\n\n" % r.lname)
    o.append("  typedef struct packed {\n")
    for r, members, w in rm.reg2hw:
        p = pos[(r.name, members[-1][0])]
        o.append("    %-24s %-18s // [%d:%d]\n" % (r.lname + "_reg2hw_t", r.lname + ";", p + w - 1, p))
    o.append("  } reg2hw_t;  // %d bits\n" % rm.reg2hw_bits)
    pos, _ = rm.layout("hw2reg")
    o.append("""
  // -------------------------------------------------------------------------------------------
  // hw2reg: hardware -> register file
  // -------------------------------------------------------------------------------------------
""")
    for r, members, w in rm.hw2reg:
        o.append("  typedef struct packed {\n")
        for name, mw, _, _, cmt in members:
            o.append("    %-13s %-22s // %s\n" % (vec(mw), name + ";", cmt))
        o.append("  } %s_hw2reg_t;\n" % r.lname)
        if r.count > 1:
            o.append("  localparam int unsigned %s = %d;  // $bits(%s_hw2reg_t)\n"
                     % (r.camel + "Hw2regW", w, r.lname))
        o.append("\n")
    o.append("  typedef struct packed {\n")
    for r, members, w in rm.hw2reg:
        p = pos[(r.name, members[-1][0])]
        total = w * r.count
        if r.count > 1:
            o.append("    %-24s %-18s // [%d:%d]: %d x %s_hw2reg_t, element i at [i*%s +: %s]\n"
                     % (vec(total), r.lname + ";", p + total - 1, p, r.count, r.lname,
                        r.camel + "Hw2regW", r.camel + "Hw2regW"))
        else:
            o.append("    %-24s %-18s // [%d:%d]\n" % (r.lname + "_hw2reg_t", r.lname + ";", p + w - 1, p))
    o.append("  } hw2reg_t;  // %d bits\n" % rm.hw2reg_bits)
    o.append("\nendpackage : omu_reg_pkg\n")
    return "".join(o)


# ------------------------------------------------------------------------------------------
# rtl/reg/omu_regs.sv
# ------------------------------------------------------------------------------------------
def byte_slices(f):
    """(byte, msb, lsb) of the parts of field f in each byte lane (register bit numbers)."""
    out = []
    for b in range(4):
        lo, hi = max(f.lsb, 8 * b), min(f.msb, 8 * b + 7)
        if lo <= hi:
            out.append((b, hi, lo))
    return out


def sel(sig, f, hi, lo):
    """Slice of the field storage `sig` that holds register bits hi:lo."""
    if f.width == 1:
        return sig
    if hi == f.msb and lo == f.lsb:
        return sig
    if hi == lo:
        return "%s[%d]" % (sig, hi - f.lsb)
    return "%s[%d:%d]" % (sig, hi - f.lsb, lo - f.lsb)


def wbits(hi, lo):
    return "reg_wdata[%d]" % hi if hi == lo else "reg_wdata[%d:%d]" % (hi, lo)


def rval_expr(r, elem=None):
    """Concatenation (MSB first) of the register's read value; elem: array element variable."""
    parts = []
    nxt = r.width - 1
    for f in reversed([f for f in r.fields if f.readable]):  # write-only fields read as 0
        if f.msb < nxt:
            parts.append("%d'h0" % (nxt - f.msb))
        if f.const:
            parts.append("omu_reg_pkg::%sResval" % f.camel)
        elif f.hw_driven:
            parts.append("%s.%s" % (elem, f.name) if elem else "hw2reg_i.%s.%s" % (r.lname, f.name))
        else:
            parts.append("%s_q" % f.sv)
        nxt = f.lsb - 1
    if nxt >= 0:
        parts.append("%d'h0" % (nxt + 1))
    return parts[0] if len(parts) == 1 else "{" + ", ".join(parts) + "}"


def _rtl_head(rm):
    """Header comment, ports and the AXI4-Lite slave instance."""
    aw = rm.addr_w
    regs64 = rm.regs64()
    pushes = rm.pushes()
    o = []
    o.append(comment_block("//", HEADER_LINES))
    o.append("""//
// omu_regs: the OMU register file behind an AXI4-Lite slave (rtl/reg/omu_axil_slave.sv).
// The register map and the access rules are in docs/registers.md.
//
// Ports
//   clk_i, rst_ni   clock, asynchronous active-low reset (all registers to their reset value)
//   s_axil_*        AXI4-Lite slave, 32-bit data, %d-bit byte address; see omu_axil_slave for
//                   the handshakes. Every output is a flip-flop.
//   reg2hw_o        register file -> hardware (omu_reg_pkg::reg2hw_t), flip-flops only
//   hw2reg_i        hardware -> register file (omu_reg_pkg::hw2reg_t)
//
// Behaviour
//   - rw fields honour wstrb byte by byte; w1c bits clear where a 1 is written (with its
//     strobe); a hardware set in the same cycle wins; wo_pulse fields pulse for one cycle.
//   - Push registers (%s): a write with wstrb = 4'hF raises reg2hw.<reg>.valid with
//     the written value and the group registers; valid and the data hold until
//     hw2reg.<reg>.ready; the B response is sent after that cycle. Meanwhile the AXI write
//     channel is stalled (no new write is accepted), so nothing can change the group
//     registers while the transfer waits. Reads keep working.
//   - SLVERR (rdata 0, nothing changed) for unmapped or unaligned addresses, writes to
//     registers without writable fields, and push writes with wstrb != 4'hF. Each SLVERR
//     sets ERR.axi_error. Reads of write-only fields (wo_pulse, push) return 0 with OKAY.
//   - 64-bit registers (%s): reading the _LO word captures the _HI word;
//     a read of that _HI word right after returns the captured value, so LO-then-HI reads
//     are atomic. A _HI read without the preceding _LO read returns the live value.
`include "omu_assert.svh"

module omu_regs (
  input  logic                 clk_i,
  input  logic                 rst_ni,

  // AXI4-Lite slave
  input  logic [%d:0]          s_axil_awaddr,
  input  logic [2:0]           s_axil_awprot,
  input  logic                 s_axil_awvalid,
  output logic                 s_axil_awready,
  input  logic [31:0]          s_axil_wdata,
  input  logic [3:0]           s_axil_wstrb,
  input  logic                 s_axil_wvalid,
  output logic                 s_axil_wready,
  output logic [1:0]           s_axil_bresp,
  output logic                 s_axil_bvalid,
  input  logic                 s_axil_bready,
  input  logic [%d:0]          s_axil_araddr,
  input  logic [2:0]           s_axil_arprot,
  input  logic                 s_axil_arvalid,
  output logic                 s_axil_arready,
  output logic [31:0]          s_axil_rdata,
  output logic [1:0]           s_axil_rresp,
  output logic                 s_axil_rvalid,
  input  logic                 s_axil_rready,

  // Hardware interface
  output omu_reg_pkg::reg2hw_t reg2hw_o,
  input  omu_reg_pkg::hw2reg_t hw2reg_i
);

  localparam int unsigned AW = omu_reg_pkg::AddrW;
  localparam int unsigned DW = omu_reg_pkg::DataW;

  // -------------------------------------------------------------------------------------------
  // AXI4-Lite slave -> register bus
  // -------------------------------------------------------------------------------------------
  logic          reg_wreq, reg_wack, reg_werr;
  logic [AW-1:0] reg_waddr;
  logic [DW-1:0] reg_wdata;
  logic [3:0]    reg_wstrb;
  logic          reg_rreq, reg_rerr;
  logic [AW-1:0] reg_raddr;
  logic [DW-1:0] reg_rdata;

  omu_axil_slave #(
    .AddrW (AW)
  ) u_axil (
    .clk_i,
    .rst_ni,
    .s_axil_awaddr,
    .s_axil_awprot,
    .s_axil_awvalid,
    .s_axil_awready,
    .s_axil_wdata,
    .s_axil_wstrb,
    .s_axil_wvalid,
    .s_axil_wready,
    .s_axil_bresp,
    .s_axil_bvalid,
    .s_axil_bready,
    .s_axil_araddr,
    .s_axil_arprot,
    .s_axil_arvalid,
    .s_axil_arready,
    .s_axil_rdata,
    .s_axil_rresp,
    .s_axil_rvalid,
    .s_axil_rready,
    .reg_wreq_o  (reg_wreq),
    .reg_waddr_o (reg_waddr),
    .reg_wdata_o (reg_wdata),
    .reg_wstrb_o (reg_wstrb),
    .reg_wack_i  (reg_wack),
    .reg_werr_i  (reg_werr),
    .reg_rreq_o  (reg_rreq),
    .reg_raddr_o (reg_raddr),
    .reg_rdata_i (reg_rdata),
    .reg_rerr_i  (reg_rerr)
  );

""" % (aw, ", ".join(r.name for r in pushes) or "none",
       ", ".join(r.name for r in regs64) or "none", aw - 1, aw - 1))
    return o


def _rtl_storage(rm):
    """Declarations: the _q/_d pairs of every field, push and 64-bit read state."""
    regs64 = rm.regs64()
    pushes = rm.pushes()
    o = ["""\
  // -------------------------------------------------------------------------------------------
  // Storage
  // -------------------------------------------------------------------------------------------
"""]
    for r in rm.regs:
        decl = []
        for f in r.fields:
            if f.access in ("rw", "w1c"):
                decl.append("  %-13s %s_q, %s_d;  // %s[%s] %s\n"
                            % (vec(f.width), f.sv, f.sv, r.name, bits_str(f), f.access))
            elif f.access == "wo_pulse":
                decl.append("  %-13s %s_q, %s_d;  // %s[%s] pulse\n"
                            % (vec(f.width), f.sv, f.sv, r.name, bits_str(f)))
            elif f.access == "push":
                decl.append("  %-13s %s_q, %s_d;  // %s[%s] push data\n"
                            % (vec(f.width), f.sv, f.sv, r.name, bits_str(f)))
            if f.access == "w1c":
                decl.append("  %-13s %s_clr;     // written 1s\n" % (vec(f.width), f.sv))
        if r.qe:
            decl.append("  %-13s %s_qe_q, %s_qe_d;\n" % ("logic", r.lname, r.lname))
        if r.is_push:
            decl.append("  %-13s %s_valid_q, %s_valid_d;\n" % ("logic", r.lname, r.lname))
        o.extend(decl)
    if pushes:
        o.append("  logic         push_pending;  // a push waits for its ready: B is held\n")
        o.append("  logic         push_done;     // a push is taken at this edge: B is sent\n")
        if rm.push_timeout is not None:
            o.append("  logic [31:0]  push_wait_q, push_wait_d;  // cycles the pending push has waited\n")
            o.append("  logic         push_abort;    // it waited %s cycles: dropped, SLVERR\n"
                     % rm.push_timeout_reg.name)
    if regs64:
        o.append("  logic [31:0]  snap_q, snap_d;            // _HI word captured by a _LO read\n")
        o.append("  logic [AW-1:0] snap_addr_q, snap_addr_d;  // address of that _HI word\n")
        o.append("  logic         snap_valid_q, snap_valid_d;\n")
        o.append("  logic         snap_take, snap_hit;\n")
        o.append("  logic [31:0]  snap_val;\n")
    o.append("  logic         rd_hit, wr_hit, wr_push, slverr;\n")
    return o


def _rtl_read_values(rm):
    """Read values of every register (write-only fields read as 0)."""
    o = []
    o.append("""
  // -------------------------------------------------------------------------------------------
  // Read values (write-only fields read as 0)
  // -------------------------------------------------------------------------------------------
""")
    for r in rm.regs:
        if r.count == 1:
            o.append("  logic [%d:0] %s_rval;\n" % (r.width - 1, r.lname))
            o.append("  assign %s_rval = %s;\n" % (r.lname, rval_expr(r)))
        else:
            tot = r.width * r.count
            ename = "%s_e" % r.lname
            o.append("  logic [%d:0] %s_rval;  // element i at [i*%d +: %d]\n"
                     % (tot - 1, r.lname, r.width, r.width))
            o.append("  omu_reg_pkg::%s_hw2reg_t %s;\n" % (r.lname, ename))
            o.append("  always_comb begin : p_%s_rval\n" % r.lname)
            o.append("    %s = '0;\n" % ename)
            o.append("    %s_rval = '0;\n" % r.lname)
            o.append("    for (int unsigned i = 0; i < omu_reg_pkg::%sCount; i++) begin\n" % r.camel)
            o.append("      %s = hw2reg_i.%s[i*omu_reg_pkg::%sHw2regW +: omu_reg_pkg::%sHw2regW];\n"
                     % (ename, r.lname, r.camel, r.camel))
            o.append("      %s_rval[i*%d +: %d] = %s;\n" % (r.lname, r.width, r.width,
                                                          rval_expr(r, ename)))
            o.append("    end\n  end\n")
    return o


def _rtl_read_decode(rm):
    """Read decode: the word at reg_raddr, one case item per word."""
    aw = rm.addr_w
    regs64 = rm.regs64()
    o = []
    o.append("""
  // -------------------------------------------------------------------------------------------
  // Read decode: the word at reg_raddr (only meaningful with reg_rreq)
  // -------------------------------------------------------------------------------------------
""")
    if regs64:
        o.append("  assign snap_hit = snap_valid_q && (snap_addr_q == reg_raddr);\n\n")
    o.append("  always_comb begin : p_read\n")
    o.append("    rd_hit    = 1'b1;\n")
    o.append("    reg_rdata = '0;\n")
    if regs64:
        o.append("    snap_take = 1'b0;\n")
        o.append("    snap_val  = '0;\n")
    # One case item per word (array elements unrolled): a parallel mux, not a priority chain.
    o.append("    unique case (reg_raddr)\n")
    for r in rm.regs:
        for suffix, _, half in r.words():
            offname = "omu_reg_pkg::%s%sOffset" % (r.camel, camel(suffix[1:]) if suffix else "")
            for e in range(r.count):
                if r.count > 1:
                    label = "%s + %d'(%d * omu_reg_pkg::%sStride)" % (offname, aw, e, r.camel)
                    cmt = "%s%s[%d]" % (r.name, suffix, e)
                else:
                    label = offname
                    cmt = r.name + suffix
                base = e * r.width
                if r.width == 32 and r.count == 1:
                    lo = "%s_rval" % r.lname
                else:
                    lo = "%s_rval[%d +: 32]" % (r.lname, base + 32 * half)
                if r.width == 64 and half == 0:
                    o.append("      %s: begin  // %s\n" % (label, cmt))
                    o.append("        reg_rdata = %s;\n" % lo)
                    o.append("        snap_take = 1'b1;\n")
                    o.append("        snap_val  = %s_rval[%d +: 32];\n" % (r.lname, base + 32))
                    o.append("      end\n")
                elif r.width == 64:
                    o.append("      %s:  // %s\n        reg_rdata = snap_hit ? snap_q : %s;\n"
                             % (label, cmt, lo))
                else:
                    o.append("      %s:  // %s\n        reg_rdata = %s;\n" % (label, cmt, lo))
    o.append("      default: rd_hit = 1'b0;  // unmapped or unaligned: SLVERR\n")
    o.append("    endcase\n")
    o.append("  end\n")
    o.append("  assign reg_rerr = !rd_hit;\n")
    return o


def _rtl_write_decode(rm):
    """Write decode and next state, the 64-bit read capture."""
    aw = rm.addr_w
    regs64 = rm.regs64()
    pushes = rm.pushes()
    o = []
    o.append("""
  // -------------------------------------------------------------------------------------------
  // Write decode and next state
  // -------------------------------------------------------------------------------------------
""")
    if pushes:
        o.append("  assign push_pending = %s;\n" % " | ".join("%s_valid_q" % r.lname for r in pushes))
        o.append("  assign push_done    = %s;\n" % " |\n                        ".join(
            "(%s_valid_q & hw2reg_i.%s.ready)" % (r.lname, r.lname) for r in pushes))
        if rm.push_timeout is not None:
            t = rm.push_timeout.sv + "_q"
            o.append("  // A push that waits %s cycles for its ready (0: forever) is dropped and\n"
                     "  // answered SLVERR, so that the write channel, and CTRL.soft_reset behind it,\n"
                     "  // is never blocked for longer than that.\n" % t)
            o.append("  assign push_abort   = push_pending & ~push_done & (%s != '0) &\n"
                     "                        (push_wait_q >= %s - 32'd1);\n" % (t, t))
            o.append("  assign push_wait_d  = (push_pending & ~push_done & ~push_abort) ? push_wait_q + 32'd1 : '0;\n")
    o.append("  // Each SLVERR (write or read) sets ERR.axi_error.\n")
    o.append("  assign slverr = (reg_wreq && !wr_hit) || (reg_rreq && !rd_hit);\n\n")
    o.append("  always_comb begin : p_write\n")
    o.append("    wr_hit  = 1'b0;\n")
    o.append("    wr_push = 1'b0;\n")
    for r in rm.regs:
        for f in r.fields:
            if f.access in ("rw",):
                o.append("    %s_d = %s_q;\n" % (f.sv, f.sv))
            elif f.access == "w1c":
                o.append("    %s_clr = '0;\n" % f.sv)
            elif f.access == "wo_pulse":
                o.append("    %s_d = '0;\n" % f.sv)
            elif f.access == "push":
                o.append("    %s_d = %s_q;\n" % (f.sv, f.sv))
        if r.qe:
            o.append("    %s_qe_d = 1'b0;\n" % r.lname)
        if r.is_push:
            o.append("    %s_valid_d = %s_valid_q & ~hw2reg_i.%s.ready%s;\n"
                     % (r.lname, r.lname, r.lname, " & ~push_abort" if rm.push_timeout is not None else ""))
    o.append("    if (reg_wreq) begin\n")
    o.append("      unique case (reg_waddr)\n")
    case_start = len(o)
    for r in rm.regs:
        if not r.writable:
            continue
        offname = "omu_reg_pkg::%sOffset" % r.camel
        o.append("      %s: begin  // %s\n" % (offname, r.name))
        if r.is_push:
            o.append("        if (reg_wstrb == 4'hf) begin  // partial push writes answer SLVERR\n")
            o.append("          wr_hit  = 1'b1;\n")
            o.append("          wr_push = 1'b1;\n")
            o.append("          %s_valid_d = 1'b1;\n" % r.lname)
            for f in r.fields:
                o.append("          %s_d = %s;\n" % (f.sv, wbits(f.msb, f.lsb)))
            o.append("        end\n")
        else:
            o.append("        wr_hit = 1'b1;\n")
            if r.qe:
                o.append("        %s_qe_d = 1'b1;\n" % r.lname)
            for b in range(4):
                lines = []
                for f in r.fields:
                    for bb, hi, lo in byte_slices(f):
                        if bb != b:
                            continue
                        if f.access in ("rw", "wo_pulse"):
                            lines.append("%s = %s;" % (sel(f.sv + "_d", f, hi, lo), wbits(hi, lo)))
                        elif f.access == "w1c":
                            lines.append("%s = %s;" % (sel(f.sv + "_clr", f, hi, lo), wbits(hi, lo)))
                if not lines:
                    continue
                if len(lines) == 1:
                    o.append("        if (reg_wstrb[%d]) %s\n" % (b, lines[0]))
                else:
                    o.append("        if (reg_wstrb[%d]) begin\n" % b)
                    for l in lines:
                        o.append("          %s\n" % l)
                    o.append("        end\n")
        o.append("      end\n")
    o.append("      default: ;  // read-only, unmapped or unaligned: SLVERR\n")
    # indent the case items one level below `unique case`
    o[case_start:] = ["".join("  " + l + "\n" if l else "\n" for l in chunk.split("\n")[:-1])
                      for chunk in o[case_start:]]
    o.append("      endcase\n")
    o.append("    end\n")
    for r in rm.regs:
        for f in r.fields:
            if f.access != "w1c":
                continue
            src = "slverr" if f.set_by == "slverr" else "push_abort"
            setx = "{%d{%s}}" % (f.width, src) if f.width > 1 else src
            if f.set_by is None:
                setx = "hw2reg_i.%s.%s_set" % (r.lname, f.name)
            o.append("    %s_d = (%s_q & ~%s_clr) | %s;  // a set wins over a clear\n"
                     % (f.sv, f.sv, f.sv, setx))
    o.append("  end\n")
    if pushes:
        o.append("  // A write completes now, except an accepted push, which completes with its ready.\n")
        if rm.push_timeout is not None:
            o.append("  assign reg_wack = (reg_wreq && !wr_push) || push_done || push_abort;\n")
        else:
            o.append("  assign reg_wack = (reg_wreq && !wr_push) || push_done;\n")
    else:
        o.append("  assign reg_wack = reg_wreq;\n")
    if rm.push_timeout is not None:
        o.append("  assign reg_werr = (reg_wreq && !wr_hit) || push_abort;\n")
    else:
        o.append("  assign reg_werr = reg_wreq && !wr_hit;\n")
    if regs64:
        o.append("""
  // 64-bit reads: a _LO read captures the _HI word for the _HI read that follows.
  always_comb begin : p_snap
    snap_d       = snap_q;
    snap_addr_d  = snap_addr_q;
    snap_valid_d = snap_valid_q;
    if (reg_rreq && snap_take) begin
      snap_d       = snap_val;
      snap_addr_d  = reg_raddr + %d'd4;
      snap_valid_d = 1'b1;
    end
  end
""" % aw)
    return o


def _rtl_flops(rm):
    """The flip-flops: reset values and q <= d."""
    regs64 = rm.regs64()
    o = []
    o.append("""
  // -------------------------------------------------------------------------------------------
  // Flip-flops
  // -------------------------------------------------------------------------------------------
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
""")
    ff_reset, ff_copy = [], []
    for r in rm.regs:
        for f in r.fields:
            if f.access in ("rw", "w1c"):
                ff_reset.append("%s_q <= omu_reg_pkg::%sResval;" % (f.sv, f.camel))
                ff_copy.append("%s_q <= %s_d;" % (f.sv, f.sv))
            elif f.access in ("wo_pulse", "push"):
                ff_reset.append("%s_q <= '0;" % f.sv)
                ff_copy.append("%s_q <= %s_d;" % (f.sv, f.sv))
        if r.qe:
            ff_reset.append("%s_qe_q <= 1'b0;" % r.lname)
            ff_copy.append("%s_qe_q <= %s_qe_d;" % (r.lname, r.lname))
        if r.is_push:
            ff_reset.append("%s_valid_q <= 1'b0;" % r.lname)
            ff_copy.append("%s_valid_q <= %s_valid_d;" % (r.lname, r.lname))
    if rm.push_timeout is not None:
        ff_reset.append("push_wait_q <= '0;")
        ff_copy.append("push_wait_q <= push_wait_d;")
    if regs64:
        ff_reset += ["snap_q <= '0;", "snap_addr_q <= '0;", "snap_valid_q <= 1'b0;"]
        ff_copy += ["snap_q <= snap_d;", "snap_addr_q <= snap_addr_d;", "snap_valid_q <= snap_valid_d;"]
    o.extend("      %s\n" % l for l in ff_reset)
    o.append("    end else begin\n")
    o.extend("      %s\n" % l for l in ff_copy)
    o.append("    end\n  end\n")
    return o


def _rtl_reg2hw(rm):
    """reg2hw_o, from flip-flops only."""
    o = []
    o.append("""
  // -------------------------------------------------------------------------------------------
  // reg2hw: flip-flops only
  // -------------------------------------------------------------------------------------------
  always_comb begin : p_reg2hw
    reg2hw_o = '0;
""")
    for r, members, _ in rm.reg2hw:
        for name, _, kind, f, _ in members:
            if kind == "valid":
                src = "%s_valid_q" % r.lname
            elif kind == "qe":
                src = "%s_qe_q" % r.lname
            else:
                src = "%s_q" % f.sv
            o.append("    reg2hw_o.%s.%s = %s;\n" % (r.lname, name, src))
    o.append("  end\n")
    return o


def _rtl_assertions(rm):
    """Assertions on pushes and pulses."""
    pushes = rm.pushes()
    o = []
    o.append("""
  // -------------------------------------------------------------------------------------------
  // Assertions
  // -------------------------------------------------------------------------------------------
  // The B slot stays busy while a push waits, so no write arrives then.
""")
    if pushes:
        o.append("  `OMU_ASSERT(NoWriteWhilePush_A, !(reg_wreq && push_pending))\n")
        o.append("  `OMU_ASSERT(OnePushPending_A, $onehot0({%s}))\n"
                 % ", ".join("%s_valid_q" % r.lname for r in pushes))
        abort = " && !push_abort" if rm.push_timeout is not None else ""
        for r in pushes:
            o.append("  // %s: valid and its data hold until ready%s.\n"
                     % (r.name, " (or the push timeout drops it)" if abort else ""))
            o.append("  `OMU_ASSERT(%sHold_A, reg2hw_o.%s.valid && !hw2reg_i.%s.ready%s |=>\n"
                     "              reg2hw_o.%s.valid && $stable(reg2hw_o.%s))\n"
                     % (r.camel, r.lname, r.lname, abort, r.lname, r.lname))
        if abort:
            o.append("  // A push is dropped only after it waited, and the B it gets is SLVERR.\n")
            o.append("  `OMU_ASSERT(PushAbortOnlyWhenPending_A, push_abort |-> push_pending && !push_done)\n")
    for r in rm.regs:
        pulses = [f for f in r.fields if f.access == "wo_pulse"]
        if pulses:
            x = " || ".join("(%s_q != '0)" % f.sv for f in pulses) if any(f.width > 1 for f in pulses) \
                else " || ".join("%s_q" % f.sv for f in pulses)
            o.append("  // %s: command pulses last one cycle (writes are at least two cycles apart).\n" % r.name)
            o.append("  `OMU_ASSERT(%sPulseOneCycle_A, (%s) |=> !(%s))\n" % (r.camel, x, x))
        if r.qe:
            o.append("  `OMU_ASSERT(%sQeOneCycle_A, %s_qe_q |=> !%s_qe_q)\n" % (r.camel, r.lname, r.lname))
    return o


def gen_rtl(rm):
    o = []
    for part in (_rtl_head, _rtl_storage, _rtl_read_values, _rtl_read_decode, _rtl_write_decode,
                 _rtl_flops, _rtl_reg2hw, _rtl_assertions):
        o.extend(part(rm))
    o.append("\nendmodule : omu_regs\n")
    return "".join(o)


# ------------------------------------------------------------------------------------------
# harness/include/omu/driver/omu_regs.h
# ------------------------------------------------------------------------------------------
def hexw(v, w=8):
    return "0x%0*x" % (w, v)


def gen_hdr(rm):
    o = []
    o.append(comment_block("//", HEADER_LINES))
    o.append("""//
// omu::regs: the OMU register map for software. Byte offsets in the %d-byte AXI4-Lite space,
// field shifts, widths and in-place masks, reset values, and a table of every register.
// docs/registers.md describes each register and the access rules.
//
//   k<Reg>                  byte offset (64-bit registers: k<Reg>Lo, k<Reg>Hi; read Lo first)
//   k<Reg>Count, k<Reg>Stride, <reg>(i) / <reg>_lo(i), <reg>_hi(i)   arrays
//   k<Reg>Reset             value read after reset (registers without hardware-driven fields)
//   k<Reg><Field>Shift, k<Reg><Field>Width, k<Reg><Field>Mask (in place; uint64_t for 64-bit)
//
// The table (kRegisters) also gives, for testbenches that drive omu_regs directly, the bit
// position of every field in omu_reg_pkg::reg2hw_t and hw2reg_t (-1 where absent).
#pragma once

#include <cstddef>
#include <cstdint>

namespace omu::regs {

inline constexpr uint32_t kAddrSpace = %s;  // bytes
inline constexpr unsigned kAddrBits = %d;

""" % (rm.space, hexw(rm.space, 4), rm.addr_w))
    for r in rm.regs:
        arr = "[%d]" % r.count if r.count > 1 else ""
        o.append("// %s%s (%s, %s%s): %s\n" % (r.name, arr, hexw(r.offset, 3), r.access_str(),
                                              ", 64 bit" if r.width == 64 else "", r.desc))
        for suffix, off, _ in r.words():
            o.append("inline constexpr uint32_t k%s%s = %s;\n" % (r.camel, camel(suffix[1:]) if suffix else "",
                                                                hexw(off, 3)))
        if r.count > 1:
            o.append("inline constexpr unsigned k%sCount = %d;\n" % (r.camel, r.count))
            o.append("inline constexpr uint32_t k%sStride = %d;\n" % (r.camel, r.stride))
            for suffix, _, _ in r.words():
                fn = r.lname + suffix.lower()
                o.append("constexpr uint32_t %s(unsigned i) { return k%s%s + i * k%sStride; }\n"
                         % (fn, r.camel, camel(suffix[1:]) if suffix else "", r.camel))
        if r.reset_known:
            if r.width == 64:
                o.append("inline constexpr uint64_t k%sReset = 0x%016xull;\n" % (r.camel, r.reset_value))
            else:
                o.append("inline constexpr uint32_t k%sReset = %s;\n" % (r.camel, hexw(r.reset_value)))
        for f in r.fields:
            ty = "uint64_t" if r.width == 64 else "uint32_t"
            mask = ("0x%016xull" % f.mask) if r.width == 64 else hexw(f.mask)
            o.append("inline constexpr unsigned k%sShift = %d;\n" % (f.camel, f.lsb))
            o.append("inline constexpr unsigned k%sWidth = %d;\n" % (f.camel, f.width))
            o.append("inline constexpr %s k%sMask = %s;\n" % (ty, f.camel, mask))
        o.append("\n")
    o.append("""// Field helpers: get(reg, kFooBarMask, kFooBarShift), set(reg, mask, shift, value).
constexpr uint64_t get(uint64_t reg, uint64_t mask, unsigned shift) { return (reg & mask) >> shift; }
constexpr uint64_t set(uint64_t reg, uint64_t mask, unsigned shift, uint64_t v) {
  return (reg & ~mask) | ((v << shift) & mask);
}

// ---------------------------------------------------------------------------------------------
// Table of registers
// ---------------------------------------------------------------------------------------------
enum class Access : uint8_t {
  kRo,       // hardware value (hw2reg)
  kConst,    // constant
  kRw,       // software storage (reg2hw), honours wstrb
  kW1c,      // sticky, set by hardware, cleared by writing 1
  kWoPulse,  // write 1: one-cycle pulse in reg2hw; reads 0
  kPush,     // write-only transfer into the hardware with back-pressure; reads 0
};

struct FieldInfo {
  const char* name;
  unsigned lsb;          // in the register (0..63 for 64-bit registers)
  unsigned width;
  Access access;
  uint64_t reset;        // rw, w1c, const; 0 otherwise
  int reg2hw_lsb;        // position in reg2hw_t (group members: in their push register's member)
  int hw2reg_lsb;        // kRo: position of the value in hw2reg_t (element 0 of an array)
  int hw2reg_set_lsb;    // kW1c: position of <field>_set in hw2reg_t
  bool set_by_regfile;   // kW1c set by the register file itself (SLVERR, push timeout), no _set input
};

struct RegInfo {
  const char* name;       // 64-bit registers: the words are <name>_LO and <name>_HI
  uint32_t offset;        // element 0, low word
  unsigned bits;          // 32 or 64
  unsigned count;         // array elements
  uint32_t stride;        // bytes between elements
  bool writable;          // a write can answer OKAY (else SLVERR)
  const FieldInfo* fields;
  unsigned num_fields;
  int reg2hw_valid_lsb;   // push registers: reg2hw.<reg>.valid
  int reg2hw_qe_lsb;      // qe registers: reg2hw.<reg>.qe
  int hw2reg_ready_lsb;   // push registers: hw2reg.<reg>.ready
  unsigned hw2reg_elem_bits;  // arrays: bits per element in hw2reg_t
  const char* group_of;   // rw register sampled by this push register (nullptr if none)
};

""")
    p2h, _ = rm.layout("reg2hw")
    h2r, h2e = rm.layout("hw2reg")
    acc = {"ro": "kRo", "rw": "kRw", "w1c": "kW1c", "wo_pulse": "kWoPulse", "push": "kPush"}
    o.append("inline constexpr unsigned kReg2hwBits = %d;  // $bits(omu_reg_pkg::reg2hw_t)\n" % rm.reg2hw_bits)
    o.append("inline constexpr unsigned kHw2regBits = %d;  // $bits(omu_reg_pkg::hw2reg_t)\n\n" % rm.hw2reg_bits)
    for r in rm.regs:
        o.append("inline constexpr FieldInfo k%sFields[] = {\n" % r.camel)
        for f in r.fields:
            holder = r.owner.name if r.owner is not None else r.name
            r2h = p2h.get((holder, f.name), -1)
            if f.access == "ro" and f.const:
                a = "kConst"
            else:
                a = acc[f.access]
            hl = h2r.get((r.name, f.name), -1) if f.hw_driven else -1
            hs = h2r.get((r.name, f.name + "_set"), -1) if f.access == "w1c" else -1
            o.append("    {\"%s\", %d, %d, Access::%s, 0x%x, %d, %d, %d, %s},\n"
                     % (f.name, f.lsb, f.width, a, f.reset, r2h, hl, hs,
                        "true" if f.set_by else "false"))
        o.append("};\n")
    o.append("\ninline constexpr RegInfo kRegisters[] = {\n")
    for r in rm.regs:
        o.append("    {\"%s\", %s, %d, %d, %d, %s, k%sFields, %d, %d, %d, %d, %d, %s},\n"
                 % (r.name, hexw(r.offset, 3), r.width, r.count, r.stride,
                    "true" if r.writable else "false", r.camel, len(r.fields),
                    p2h.get((r.name, "valid"), -1), p2h.get((r.name, "qe"), -1),
                    h2r.get((r.name, "ready"), -1), h2e.get(r.name, 0) if r.count > 1 else 0,
                    "\"%s\"" % r.owner.name if r.owner is not None else "nullptr"))
    o.append("};\n")
    o.append("inline constexpr size_t kNumRegisters = sizeof(kRegisters) / sizeof(kRegisters[0]);\n")
    o.append("\n}  // namespace omu::regs\n")
    return "".join(o)


# ------------------------------------------------------------------------------------------
# docs/registers.md
# ------------------------------------------------------------------------------------------
def md(s):
    return s.replace("|", "\\|")


def gen_doc(rm):
    o = []
    o.append("<!--\n%s\n-->\n" % "\n".join(HEADER_LINES))
    o.append("""# OMU registers

The host programs OMU through a %d-byte AXI4-Lite slave (`omu_regs`, 32-bit data). This page
is generated from `rtl/reg/omu_regs.json`, like the RTL package `omu_reg_pkg`, the register
file `rtl/reg/omu_regs.sv` and the C++ header `harness/include/omu/driver/omu_regs.h` (`omu::regs`).

## Access rules

| access | read | write |
|---|---|---|
| `ro` | the hardware's value (`hw2reg`); `ro (const)`: a constant | SLVERR if the register has no writable field; else the bits are ignored |
| `rw` | the stored value | stores the bytes whose `wstrb` bit is set (`reg2hw`) |
| `w1c` | the sticky flags | a 1 (with its strobe) clears the flag; a hardware set in the same cycle wins |
| `wo_pulse` | 0 | a 1 (with its strobe) gives a one-cycle pulse to the hardware |
| `push` | 0 | a transfer into the hardware, see below; `wstrb` must be `0xF` (else SLVERR, nothing sent) |

- **SLVERR** (`bresp`/`rresp` = 2, read data 0, nothing changed): unmapped addresses (the gaps
  marked *reserved*), unaligned addresses (`addr[1:0] != 0`), writes to registers without a
  writable field, partial writes to push registers. Every SLVERR sets `ERR.axi_error`.
- **Push registers** (`POINT_Z`, `VOX_Z`, `QUERY_Z`, `RB_ROW`): the write sends the written value
  together with the registers of its group (e.g. `POINT_X`, `POINT_Y` with `POINT_Z`) to the
  hardware. When the command FIFO is full, the write waits: the B response comes only once the
  hardware took the transfer, and no other write is accepted meanwhile (reads still are).
  Nothing is lost; software that wants to avoid the stall polls `STATUS.cmd_fifo_level`.
  Write the group registers first, the push register last.
- **64-bit registers** (counters, `RB_DATA`): two words, `_LO` at the offset and `_HI` 4 bytes
  above. Read `_LO` first: it captures `_HI`, and the next read of that `_HI` returns the
  captured half, so the 64-bit value is consistent. Counters count from reset (`rst_ni`).
- Arrays (`[8]`): element *i* at offset + *i* x stride. Per-PE registers of PEs that do not exist
  (`PARAMS.num_pes`) read 0.
- One outstanding read and one outstanding write are served at a time (in parallel); a
  write takes at least 2 cycles from `awvalid`/`wvalid` to `bvalid`, a read 2 cycles from
  `arvalid` to `rvalid`.
- Log-odds are signed 16-bit fixed point s3.12 (value / 4096). Floats are IEEE-754 single bits.

## Register map

| offset | name | access | reset | description |
|---|---|---|---|---|
""" % rm.space)
    items = []
    for r in rm.regs:
        items.append((r.offset, "reg", r))
    for off, size, desc in rm.reserved:
        items.append((off, "res", (off, size, desc)))
    items.sort(key=lambda x: x[0])
    for off, kind, x in items:
        if kind == "res":
            o.append("| `0x%03x`-`0x%03x` | *reserved* | | | %s |\n" % (x[0], x[0] + x[1] - 1, md(x[2])))
            continue
        r = x
        if r.count > 1:
            offs = "`0x%03x` + *i* x %d, *i* < %d" % (r.offset, r.stride, r.count)
        else:
            offs = "`0x%03x`" % r.offset
        name = "[%s](#%s)%s" % (r.name, r.name.lower(), "[%d]" % r.count if r.count > 1 else "")
        if r.width == 64:
            name += " (`_LO`, `_HI`)"
        reset = ("`0x%0*x`" % (16 if r.width == 64 else 8, r.reset_value)) if r.reset_known else "hw"
        o.append("| %s | %s | %s | %s | %s |\n" % (offs, name, r.access_str(), reset, md(r.desc)))
    o.append("\n## Registers\n")
    for r in rm.regs:
        o.append("\n### %s\n\n" % r.name)
        words = ", ".join("`%s%s` at `0x%03x`" % (r.name, s, off) for s, off, _ in r.words())
        arr = (" Array of %d, stride %d bytes (element *i* at offset + *i* x %d)."
               % (r.count, r.stride, r.stride)) if r.count > 1 else ""
        o.append("%s (%s%s).%s %s\n\n" % (words, r.access_str(), ", 64 bit" if r.width == 64 else "",
                                          arr, md(r.desc)))
        extra = []
        if r.is_push:
            grp = [g.name for g in r.group]
            extra.append("Hardware: `reg2hw.%s.valid` with the written fields%s, held until "
                         "`hw2reg.%s.ready`." % (r.lname, (" and the fields of " + ", ".join(
                             "`%s`" % g for g in grp)) if grp else "", r.lname))
        if r.owner is not None:
            extra.append("Sent to the hardware with each `%s` write (`reg2hw.%s`)."
                         % (r.owner.name, r.owner.lname))
        if r.qe:
            extra.append("`reg2hw.%s.qe` pulses for one cycle after each write." % r.lname)
        for e in extra:
            o.append("%s\n\n" % e)
        o.append("| bits | field | access | reset | description |\n|---|---|---|---|---|\n")
        for f in reversed(r.fields):
            a = "ro (const)" if f.const else f.access
            if f.access in ("rw", "w1c") or f.const:
                reset = "`0x%x`" % f.reset
            elif f.access == "wo_pulse":
                reset = "`0x0`"
            elif f.access == "push":
                reset = "-"
            else:
                reset = "hw"
            d = f.desc
            if f.set_by is not None:
                d += " (set by the register file itself)"
            o.append("| `%s` | `%s` | %s | %s | %s |\n" % (bits_str(f), f.name, a, reset, md(d)))
    return "".join(o)


# ------------------------------------------------------------------------------------------
# Driver
# ------------------------------------------------------------------------------------------
def generate(rm):
    return {OUT_PKG: gen_pkg(rm), OUT_RTL: gen_rtl(rm), OUT_HDR: gen_hdr(rm), OUT_DOC: gen_doc(rm)}


def load(path):
    with open(path, encoding="utf-8") as f:
        try:
            d = json.load(f)
        except json.JSONDecodeError as e:
            raise MapError("%s: %s" % (path, e))
    return RegMap(d)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", default=None, help="register map (default: %s)" % JSON_REL)
    ap.add_argument("--root", default=ROOT, help="repository root the outputs go under")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 with a diff if a generated file is missing or stale")
    a = ap.parse_args()
    src = a.json or os.path.join(a.root, JSON_REL)
    try:
        rm = load(src)
    except (MapError, OSError) as e:
        print("regtool: error: %s" % e, file=sys.stderr)
        return 2
    files = generate(rm)
    if a.check:
        stale = 0
        with tempfile.TemporaryDirectory(prefix="regtool_") as tmp:
            for rel, text in sorted(files.items()):
                fresh = os.path.join(tmp, rel)
                os.makedirs(os.path.dirname(fresh), exist_ok=True)
                with open(fresh, "w", encoding="utf-8", newline="\n") as f:
                    f.write(text)
                have = os.path.join(a.root, rel)
                try:
                    with open(have, encoding="utf-8", newline="") as f:
                        old = f.read()
                except OSError:
                    print("regtool: %s is missing" % rel)
                    stale += 1
                    continue
                if old != text:
                    stale += 1
                    diff = difflib.unified_diff(old.splitlines(True), text.splitlines(True),
                                                "a/" + rel + " (committed)",
                                                "b/" + rel + " (from " + JSON_REL + ")")
                    sys.stdout.writelines(diff)
        if stale:
            print("regtool: %d generated file(s) out of date; run: python3 scripts/regtool.py"
                  % stale)
            return 1
        print("regtool: %d generated files up to date (%d registers)" % (len(files), len(rm.regs)))
        return 0
    for rel, text in sorted(files.items()):
        path = os.path.join(a.root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        old = None
        if os.path.exists(path):
            with open(path, encoding="utf-8", newline="") as f:
                old = f.read()
        if old != text:
            with open(path, "w", encoding="utf-8", newline="\n") as f:
                f.write(text)
            print("regtool: wrote %s" % rel)
        else:
            print("regtool: %s unchanged" % rel)
    return 0


if __name__ == "__main__":
    sys.exit(main())
