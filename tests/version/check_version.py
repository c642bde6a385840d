#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks that every place that states srl's version agrees.

    check_version.py ROOT CMAKE_VERSION     the check (CMAKE_VERSION: PROJECT_VERSION as configured)
    check_version.py --self-test            the check against small trees with known faults

The places:
  include/srl/version.hpp   SRL_VERSION_MAJOR/MINOR/PATCH and SRL_VERSION_STRING (the source
                            that the top-level CMakeLists.txt reads for project(VERSION))
  CMake                     the configured PROJECT_VERSION, passed in by CTest
  library.json              "version" (required when the file exists: PlatformIO's manifest)
  library.properties        version= (required when the file exists: the Arduino manifest)
  CHANGELOG.md              the newest released heading "## [X.Y.Z] - date" is the version; or,
                            between releases, an "## [Unreleased]" heading stands above it and
                            the version is the next patch, minor or major version after it
  find_package(srl X.Y ...) in the tracked CMake files and Markdown pages: X.Y is the
                            version's major.minor (the package's SameMinorVersion compatibility)
Exit status 0 when all agree; 1 with one line per disagreement (file, line, what).
"""
import json
import os
import re
import sys
import tempfile

SEMVER = re.compile(r"^(0|[1-9][0-9]*)\.(0|[1-9][0-9]*)\.(0|[1-9][0-9]*)$")


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from spdx import files as tracked_files  # noqa: E402  (the checkout's files: git ls-files, or a walk)


def read_lines(root, rel):
    with open(os.path.join(root, rel), encoding="utf-8") as f:
        return f.read().splitlines()


def version_hpp(root, errors):
    rel = "include/srl/version.hpp"
    parts, string = {}, None
    for n, line in enumerate(read_lines(root, rel), 1):
        m = re.match(r"#define SRL_VERSION_(MAJOR|MINOR|PATCH) ([0-9]+)\s*$", line)
        if m:
            parts[m.group(1)] = (int(m.group(2)), n)
        m = re.match(r'#define SRL_VERSION_STRING "([^"]*)"', line)
        if m:
            string = (m.group(1), n)
    if len(parts) != 3 or string is None:
        errors.append(f"{rel}: needs SRL_VERSION_MAJOR, _MINOR, _PATCH and _STRING")
        return None
    numbers = "{}.{}.{}".format(parts["MAJOR"][0], parts["MINOR"][0], parts["PATCH"][0])
    if string[0] != numbers:
        errors.append(f'{rel}:{string[1]}: SRL_VERSION_STRING "{string[0]}" is not MAJOR.MINOR.PATCH {numbers}')
    return numbers


def next_versions(v):
    major, minor, patch = (int(x) for x in v.split("."))
    return {f"{major}.{minor}.{patch + 1}", f"{major}.{minor + 1}.0", f"{major + 1}.0.0"}


def changelog(root, version, errors, places):
    rel = "CHANGELOG.md"
    unreleased, released = None, None
    for n, line in enumerate(read_lines(root, rel), 1):
        if re.match(r"## \[Unreleased\]\s*$", line, re.IGNORECASE):
            if released is None and unreleased is None:
                unreleased = n
            continue
        m = re.match(r"## \[([^\]]+)\](.*)$", line)
        if m:
            if not SEMVER.match(m.group(1)) or not re.match(r" - [0-9]{4}-[0-9]{2}-[0-9]{2}\s*$", m.group(2)):
                errors.append(f"{rel}:{n}: a release heading is '## [X.Y.Z] - YYYY-MM-DD', got: {line}")
                return
            released = (m.group(1), n)
            break
    if released is None:
        errors.append(f"{rel}: no release heading '## [X.Y.Z] - YYYY-MM-DD'")
        return
    if released[0] == version:
        places.append((f"{rel}:{released[1]}", f"newest release {released[0]}"))
    elif unreleased is not None and version in next_versions(released[0]):
        places.append((f"{rel}:{unreleased}", f"[Unreleased] after {released[0]}: {version} is next"))
    elif unreleased is not None:
        errors.append(f"{rel}:{released[1]}: the newest release is {released[0]}; {version} is not the next "
                      f"patch, minor or major version after it ({', '.join(sorted(next_versions(released[0])))})")
    else:
        errors.append(f"{rel}:{released[1]}: the newest release is {released[0]}, the version {version}, and "
                      "there is no [Unreleased] section above it")


def manifests(root, version, errors, places):
    path = os.path.join(root, "library.json")
    if os.path.exists(path):
        try:
            with open(path, encoding="utf-8") as f:
                v = json.load(f).get("version")
        except (ValueError, AttributeError) as e:
            errors.append(f"library.json: not a JSON object: {e}")
            v = None
        if v is not None and v != version:
            errors.append(f'library.json: "version" is "{v}", not {version}')
        elif v is None:
            errors.append('library.json: no "version" field')
        else:
            places.append(("library.json", v))
    path = os.path.join(root, "library.properties")
    if os.path.exists(path):
        found = [(n, l.split("=", 1)[1].strip()) for n, l in enumerate(read_lines(root, "library.properties"), 1)
                 if l.startswith("version=")]
        if len(found) != 1:
            errors.append(f"library.properties: needs exactly one version= line, has {len(found)}")
        elif found[0][1] != version:
            errors.append(f"library.properties:{found[0][0]}: version={found[0][1]}, not {version}")
        else:
            places.append((f"library.properties:{found[0][0]}", found[0][1]))


def find_package_calls(root, version, errors, places):
    want = ".".join(version.split(".")[:2])
    call = re.compile(r"find_package\(\s*srl\s+([0-9][0-9.]*)")
    count = 0
    for rel in tracked_files(root):
        name = os.path.basename(rel)
        if not (name == "CMakeLists.txt" or name.endswith((".cmake", ".cmake.in", ".md"))):
            continue
        if rel.startswith("docs/design/") or rel == "CHANGELOG.md":
            continue  # dated notes and the history speak of the versions of their time
        for n, line in enumerate(read_lines(root, rel), 1):
            for m in call.finditer(line):
                count += 1
                if ".".join(m.group(1).split(".")[:2]) != want:
                    errors.append(f"{rel}:{n}: find_package(srl {m.group(1)} ...) asks for another minor version than {version}")
    places.append(("find_package(srl X.Y) calls", f"{count}, all {want}" if count else "none"))


def check(root, cmake_version):
    errors, places = [], []
    version = version_hpp(root, errors)
    if version is None:
        return errors, places
    places.append(("include/srl/version.hpp", version))
    if not SEMVER.match(version):
        errors.append(f"include/srl/version.hpp: {version} is not MAJOR.MINOR.PATCH")
    if cmake_version != version:
        errors.append(f"CMakeLists.txt: project() VERSION is {cmake_version}, include/srl/version.hpp says {version}")
    else:
        places.append(("CMakeLists.txt project()", cmake_version))
    manifests(root, version, errors, places)
    changelog(root, version, errors, places)
    find_package_calls(root, version, errors, places)
    return errors, places


def self_test():
    """Each known fault in a small tree must be reported, and a consistent tree must pass."""
    def tree(d, hpp="0.3.0", string=None, changelog_text=None, json_version=None, properties=None, readme=None):
        os.makedirs(os.path.join(d, "include/srl"))
        a, b, c = hpp.split(".")
        with open(os.path.join(d, "include/srl/version.hpp"), "w") as f:
            f.write(f"#define SRL_VERSION_MAJOR {a}\n#define SRL_VERSION_MINOR {b}\n#define SRL_VERSION_PATCH {c}\n"
                    f'#define SRL_VERSION_STRING "{string or hpp}"\n')
        with open(os.path.join(d, "CHANGELOG.md"), "w") as f:
            f.write(changelog_text or "# Changelog\n\n## [Unreleased]\n\n## [0.2.0] - 2026-12-13\n")
        if json_version is not None:
            with open(os.path.join(d, "library.json"), "w") as f:
                json.dump({"name": "srl", "version": json_version}, f)
        if properties is not None:
            with open(os.path.join(d, "library.properties"), "w") as f:
                f.write(f"name=srl\nversion={properties}\n")
        if readme is not None:
            with open(os.path.join(d, "README.md"), "w") as f:
                f.write(readme)

    cases = [  # (what, tree arguments, CMake's version, a phrase the report must hold; None: passes)
        ("consistent, between releases", {}, "0.3.0", None),
        ("consistent, released", {"changelog_text": "## [0.3.0] - 2027-01-01\n## [0.2.0] - 2026-12-13\n",
                                  "json_version": "0.3.0", "properties": "0.3.0",
                                  "readme": "find_package(srl 0.3 CONFIG REQUIRED)\n"}, "0.3.0", None),
        ("CMake disagrees", {}, "0.2.0", "project() VERSION is 0.2.0"),
        ("string disagrees", {"string": "0.3.1"}, "0.3.0", 'SRL_VERSION_STRING "0.3.1"'),
        ("library.json disagrees", {"json_version": "0.2.0"}, "0.3.0", 'library.json: "version" is "0.2.0"'),
        ("library.properties disagrees", {"properties": "0.3"}, "0.3.0", "version=0.3, not 0.3.0"),
        ("a version skipped", {"hpp": "0.4.0"}, "0.4.0", "is not the next"),
        ("released without its heading", {"changelog_text": "## [0.2.0] - 2026-12-13\n"}, "0.3.0",
         "no [Unreleased] section"),
        ("heading without a date", {"changelog_text": "## [0.3.0]\n"}, "0.3.0", "a release heading is"),
        ("stale find_package", {"readme": "x\nfind_package(srl 0.2 CONFIG REQUIRED)\n"}, "0.3.0",
         "README.md:2: find_package(srl 0.2"),
    ]
    failures = 0
    for what, args, cmake_version, phrase in cases:
        with tempfile.TemporaryDirectory() as d:
            tree(d, **args)
            errors, _ = check(d, cmake_version)
        text = "\n".join(errors)
        ok = not errors if phrase is None else phrase in text
        failures += not ok
        print(f"self-test: {'ok  ' if ok else 'FAIL'} {what}" + (f": {text}" if not ok or phrase else ""))
    return failures


def main(argv):
    if argv[1:] == ["--self-test"]:
        failures = self_test()
        print(f"self-test: {failures} failure(s)")
        return 1 if failures else 0
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    errors, places = check(argv[1], argv[2])
    for where, what in places:
        print(f"{where}: {what}")
    for e in errors:
        print(f"error: {e}")
    print(f"version check: {'FAILED' if errors else 'all agree'}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
