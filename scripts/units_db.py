#!/usr/bin/env python3
"""Write share/chuteperf-units.xml: the part of udunits2's own database
(Debian package udunits-bin / libudunits2-data, /usr/share/xml/udunits)
that chuteperf's units are made of, in udunits2's XML format, so that
units_open reads a few dozen units instead of the whole database (about half
of a one-case run's start-up).  Run by hand when the list below changes:

    python3 scripts/units_db.py /usr/share/xml/udunits share/chuteperf-units.xml

The units: every unit host/system/units.c names (its spellings and the units of
its messages) and the ones a system file's values use; each with what its
definition needs, and the SI prefixes."""
import re
import sys
import xml.etree.ElementTree as ET

# every spelling host/system/units.c takes or names (its dim_words, the udunits
# units of its field_spellings, its SI and output units), and the base units
WANTED = """
meter metre m kilogram kg gram g second s sec minute min hour h hr
newton N kip lbf pound_force kgf kilogram_force
foot feet ft inch in yard yd mile mi nautical_mile
pound lb knot kt percent %
kelvin K ampere mole candela radian
degC degF degR degree_Celsius fahrenheit celsius degree arc_degree
pi ppm count hertz Hz
radian rad arc_minute arc_second steradian sr turn revolution cycle rpm
""".split()
# (the last two lines: the slips host/system/units.c names with their own message:
# a temperature for a weight, an angle for a coefficient, a pure number as a
# unit, a frequency for a time)
PREFIXES = "M k h da d c m u".split()

src, out = sys.argv[1], sys.argv[2]
units, prefixes = [], []
for name in ["udunits2-prefixes.xml", "udunits2-base.xml", "udunits2-derived.xml",
             "udunits2-accepted.xml", "udunits2-common.xml"]:
    root = ET.parse(f"{src}/{name}").getroot()
    for el in root:
        if el.tag == "prefix":
            prefixes.append(el)
        elif el.tag == "unit":
            units.append(el)


def names(el):
    ns = set()
    for tag in ("singular", "plural", "symbol"):
        for n in el.iter(tag):
            ns.add(n.text.strip())
    for n in el.iter("singular"):  # the plurals udunits2 forms itself
        w = n.text.strip()
        ns.update({w + "s", w + "es", w[:-1] + "ies" if w.endswith("y") else w})
    return ns


by_name = {}
for el in units:
    for n in names(el):
        by_name.setdefault(n, el)
prefix_syms = {}
for p in prefixes:
    for n in list(p.iter("name")) + list(p.iter("symbol")):
        prefix_syms[n.text.strip()] = p

# every unit that defines one of them (udunits2 has "kt" in a unit of its
# own, defined as "knot")
todo = [el for el in units if names(el) & set(WANTED)]
missing = [w for w in WANTED if w not in by_name]
if missing:
    print(f"units_db: udunits2 has no unit {missing}: left out", file=sys.stderr)
chosen = []
while todo:
    el = todo.pop()
    if any(el is c for c in chosen):
        continue
    chosen.append(el)
    d = el.find("def")
    if d is None:
        continue
    for tok in re.findall(r"[A-Za-z_]+", d.text):
        if tok in by_name:
            todo.append(by_name[tok])
            continue
        for p in sorted(prefix_syms, key=len, reverse=True):
            if tok.startswith(p) and tok[len(p):] in by_name:
                todo.append(by_name[tok[len(p):]])
                break
        else:
            sys.exit(f"units_db: no unit for '{tok}' in the definition of {sorted(names(el))}")

keep_prefixes = [p for p in prefixes if p.find("symbol") is not None and
                 p.find("symbol").text.strip() in PREFIXES]
order = {id(u): i for i, u in enumerate(units)}
chosen.sort(key=lambda u: order[id(u)])
with open(out, "w", encoding="utf-8") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    f.write("<!--\n  chuteperf's unit database: a part of the udunits2 database (UCAR/Unidata,\n"
            "  udunits-2, /usr/share/xml/udunits), chosen and written by\n"
            "  scripts/units_db.py; the definitions are udunits2's, unchanged.\n"
            "  Copyright UCAR/Unidata; udunits-2 is distributed under its own\n"
            "  BSD-style licence (/usr/share/doc/libudunits2-0/copyright).\n-->\n")
    f.write("<unit-system>\n")
    for el in keep_prefixes + chosen:
        ET.indent(el, space="    ", level=1)
        f.write("    " + ET.tostring(el, encoding="unicode").strip() + "\n")
    f.write("</unit-system>\n")
print(f"{out}: {len(keep_prefixes)} prefixes, {len(chosen)} units")
