# SPDX-License-Identifier: BSD-3-Clause
"""The solver's wings use only the wings below them.

    solver_wings.py [ROOT]

solver/src holds one folder per wing, lowest first in WINGS, and solver/include/springblend the
same folders for the public headers; a private header is included by its wing
("energy/InversionBarrier.h"), a public one by its wing too ("springblend/energy/Contact.h"),
and it must sit in the wing of its X.cpp (or of PUBLIC_HEADER_WINGS where it has none).
springblend/Types.h, the types every wing uses, sits above the folders. Every include in
solver/src and solver/include must go to the same wing or a lower one: prints
`file:line: wing -> wing (header)` for each that does not (and for a header in no wing or in
the wrong one) and exits 1 where there is one."""
import os
import re
import sys

WINGS = ["geometry", "energy", "linalg", "equilibrium", "network", "blend"]
# Public headers without a source file of their own.
PUBLIC_HEADER_WINGS = {"EnergyTerm.h": "energy"}
# Public headers above the wing folders, and the wing they count as.
ROOT_HEADERS = {"Types.h": "geometry"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([\w/]+\.h)"', re.M)


def wing_of_public_headers(src):
    wings = dict(PUBLIC_HEADER_WINGS)
    for wing in WINGS:
        for name in os.listdir(os.path.join(src, wing)):
            if name.endswith(".cpp"):
                wings.setdefault(name[:-4] + ".h", wing)
    return wings


def main(argv):
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))))
    src = os.path.join(root, "solver", "src")
    include = os.path.join(root, "solver", "include", "springblend")
    public = wing_of_public_headers(src)
    files = [(os.path.join(src, wing, name), wing) for wing in WINGS
             for name in sorted(os.listdir(os.path.join(src, wing)))]
    faults = []
    for name in sorted(os.listdir(include)):
        path = os.path.join(include, name)
        if os.path.isdir(path):
            for header in sorted(os.listdir(path)):
                files.append((os.path.join(path, header), name if name in WINGS else None))
                if name in WINGS and public.get(header) != name:
                    faults.append(f"{os.path.join(path, header)}: a public header of wing "
                                  f"{public.get(header)} in {name}/")
        else:
            files.append((path, ROOT_HEADERS.get(name)))
    strays = [name for name in os.listdir(src) if os.path.isfile(os.path.join(src, name))]
    faults += [f"{os.path.join(src, name)}: in no wing" for name in strays if name != "README.md"]
    for path, wing in files:
        if wing is None:
            faults.append(f"{path}: a public header in no wing")
            continue
        text = open(path, encoding="utf-8").read()
        for match in INCLUDE.finditer(text):
            header = match.group(1)
            parts = header.split("/")
            if parts[0] == "springblend":
                target = ROOT_HEADERS.get(parts[1]) if len(parts) == 2 else parts[1]
            else:
                target = parts[0]
            line = text.count("\n", 0, match.start()) + 1
            if target not in WINGS:
                faults.append(f"{path}:{line}: {header} is in no wing")
            elif WINGS.index(target) > WINGS.index(wing):
                faults.append(f"{path}:{line}: {wing} -> {target} ({header})")
    for fault in faults:
        print(fault)
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
