#!/usr/bin/env python3
"""package.xml declares every dependency that scripts/setup.sh installs, by its
rosdep key, and nothing setup.sh leaves out (test/install/rosdep_debian.yaml
maps keys to Debian packages, since rosdep's database cannot be fetched here).
Exit 0 when they agree; otherwise one line per disagreement, and exit 1."""
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import yaml

root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parents[2])
table = yaml.safe_load((root / "test/install/rosdep_debian.yaml").read_text())
keys, toolchain = table["keys"], set(table["toolchain"])

pkg = ET.parse(root / "package.xml").getroot()
dep_tags = ("depend", "build_depend", "build_export_depend", "exec_depend", "test_depend", "buildtool_depend")
declared = {e.text.strip() for tag in dep_tags for e in pkg.findall(tag)}

setup = (root / "scripts/setup.sh").read_text()
m = re.search(r"^PKGS=\((.*?)^\)", setup, re.S | re.M)
if not m:
    print("scripts/setup.sh: no PKGS=( ... ) list found")
    sys.exit(1)
installed = set(m.group(1).split())

errors = []
for key in sorted(declared):
    if key not in keys:
        errors.append(f"package.xml: dependency '{key}' has no Debian resolution in rosdep_debian.yaml")
        continue
    for deb in keys[key]:
        if deb not in installed:
            errors.append(f"package.xml: '{key}' resolves to '{deb}', which scripts/setup.sh does not install")
resolved = {deb for key in declared if key in keys for deb in keys[key]}
for deb in sorted(installed - resolved - toolchain):
    errors.append(f"scripts/setup.sh installs '{deb}', which no package.xml dependency resolves to")
for line in errors:
    print(line)
print(f"{len(declared)} package.xml dependencies, {len(installed)} Debian packages in setup.sh: "
      f"{'agree' if not errors else str(len(errors)) + ' disagreement(s)'}")
sys.exit(1 if errors else 0)
