#!/usr/bin/env python3
"""The layering of src/cubemono/, read from the #include lines themselves.

A file in layer L may include headers of L and of the layers below it (LAYERS, lowest first),
never of one above. Three layers are held tighter, because what they must not reach is the point
of them: numeric/ (the eigensolver sees Eigen matrices only), ball/ (the trusted kernel) and
certify/ (the independent checker must not call the group, lattice, spectrum, analysis or
generator code whose results it re-checks). The build's link lines enforce the module order
within a layer; this script catches an include that a header-only use would slip past them.

usage: check_layers.py SRC_DIR        exit 0 clean, 1 a violation (each printed), 2 bad usage
       check_layers.py --self-test    plants one violation of each rule and expects each caught
"""
import os
import re
import sys
import tempfile

LAYERS = ["core", "exact", "ball", "group", "lattice", "numeric", "surface", "spectrum", "analysis",
          "certify", "proofs", "io", "output"]
# Layers whose allowed includes are a closed list rather than "everything below".
ONLY = {
    "core": {"core"},
    "numeric": {"numeric"},
    "ball": {"core", "exact", "ball"},
    "certify": {"core", "exact", "ball", "certify"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"cubemono/([a-z_0-9]+)/[^"]+"', re.M)


def allowed(layer):
    if layer in ONLY:
        return ONLY[layer]
    return set(LAYERS[: LAYERS.index(layer) + 1])


def violations(src):
    root = os.path.join(src, "cubemono")
    found = []
    for layer in sorted(os.listdir(root)):
        folder = os.path.join(root, layer)
        if not os.path.isdir(folder):
            continue
        if layer not in LAYERS:
            found.append(f"{folder}: a folder that is not a layer (add it to LAYERS in order)")
            continue
        for name in sorted(os.listdir(folder)):
            if not name.endswith((".h", ".cpp")):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                text = f.read()
            for target in INCLUDE.findall(text):
                if target not in LAYERS:
                    found.append(f"{path}: includes from cubemono/{target}/, which is not a layer")
                elif target not in allowed(layer):
                    found.append(f"{path}: {layer}/ includes {target}/ (allowed: {', '.join(sorted(allowed(layer)))})")
    return found


def self_test():
    planted = [("certify", "group"), ("certify", "proofs"), ("certify", "analysis"), ("ball", "lattice"),
               ("numeric", "exact"), ("group", "spectrum"), ("analysis", "output")]
    failures = 0
    for layer, target in planted:
        with tempfile.TemporaryDirectory() as tmp:
            os.makedirs(os.path.join(tmp, "cubemono", layer))
            with open(os.path.join(tmp, "cubemono", layer, "planted.cpp"), "w") as f:
                f.write(f'#include "cubemono/{target}/x.h"\n')
            if len(violations(tmp)) != 1:
                print(f"self-test: {layer}/ including {target}/ was not caught")
                failures += 1
    with tempfile.TemporaryDirectory() as tmp:  # and an allowed include passes
        os.makedirs(os.path.join(tmp, "cubemono", "proofs"))
        with open(os.path.join(tmp, "cubemono", "proofs", "fine.cpp"), "w") as f:
            f.write('#include "cubemono/certify/check_certificate.h"\n#include "cubemono/analysis/x.h"\n')
        if violations(tmp):
            print("self-test: an allowed include was refused")
            failures += 1
    print(f"self-test: {len(planted) + 1 - failures} of {len(planted) + 1} cases behave")
    return 1 if failures else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2 or not os.path.isdir(os.path.join(sys.argv[1], "cubemono")):
        print(__doc__.strip().splitlines()[-2].strip(), file=sys.stderr)
        return 2
    found = violations(sys.argv[1])
    for v in found:
        print(v)
    print(f"layers: {len(found)} violation(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
