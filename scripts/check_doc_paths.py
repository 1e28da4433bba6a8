#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""Check that every repository path the docs name exists.

  check_doc_paths.py [--root DIR] [FILE.md ...]     (default: README.md and docs/*.md)

Looks at inline code (`...`, outside fenced blocks) and at Markdown links. A word of inline
code counts as a repository path when it starts with a top-level folder of the repository
(rtl/, verif/, harness/, ...) or is a top-level file (README.md, Makefile, ...), with a
":LINE" suffix dropped; a word that
starts with omu/ and names a header is looked up under harness/include/. `<placeholder>`
and `*` match any name, `{a,b}` either alternative; a path must match at least one file or
folder. Links are resolved from the file's own folder. Paths under build/ and outside the
repository (../shared/...) are not checked. Prints every missing path with file and line;
exit 1 if there is one, 0 otherwise.
"""
import argparse
import glob
import os
import re
import sys

TOP_FILES = {"README.md", "LICENSE", "Makefile", "CMakeLists.txt"}
TRAILING = ".,:;)'\""
LEADING = "('\""


def top_dirs(root):
    return {d for d in os.listdir(root)
            if os.path.isdir(os.path.join(root, d)) and d not in (".git", "build")}


def expand_braces(word):
    m = re.search(r"\{([^{}]*)\}", word)
    if not m:
        return [word]
    out = []
    for alt in m.group(1).split(","):
        out += expand_braces(word[:m.start()] + alt + word[m.end():])
    return out


def exists(root, path):
    pattern = re.sub(r"<[^<>/]*>", "*", path)
    for p in expand_braces(pattern):
        full = os.path.join(root, p)
        if any(ch in p for ch in "*?["):
            if glob.glob(full):
                return True
        elif os.path.exists(full):
            return True
    return False


def candidates(word, dirs):
    """Repository paths (relative to the root) named by one word of inline code."""
    word = word.strip(TRAILING).lstrip(LEADING)
    if "=" in word:  # VAR=path or --flag=path
        word = word.split("=", 1)[1]
    word = re.sub(r":\d+$", "", word)  # file:line
    if not word or "://" in word:
        return []
    if word.startswith("./"):
        word = word[2:]
    first = word.split("/", 1)[0]
    if word in TOP_FILES:
        return [word]
    if "/" in word and first in dirs:
        return [word]
    if word.startswith("omu/") and re.search(r"\.h(pp)?$", word):
        return ["harness/include/" + word]
    return []


def check_file(root, md, dirs):
    missing = []
    rel_md = os.path.relpath(md, root)
    with open(md, encoding="utf-8") as f:
        lines = f.read().split("\n")
    fenced = False
    for n, line in enumerate(lines, 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            continue
        for code in re.findall(r"`([^`]+)`", line):
            for word in code.split():
                for path in candidates(word, dirs):
                    if not exists(root, path):
                        missing.append((rel_md, n, path))
        text = re.sub(r"`[^`]+`", "", line)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            target = target.split("#", 1)[0]
            if not target or "://" in target or target.startswith("mailto:"):
                continue
            path = os.path.normpath(os.path.join(os.path.dirname(rel_md), target))
            if path.startswith(".."):
                continue
            if not exists(root, path):
                missing.append((rel_md, n, path + " (link)"))
    return missing


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.join(os.path.dirname(__file__), ".."))
    ap.add_argument("files", nargs="*")
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    files = args.files or [os.path.join(root, "README.md")] + sorted(
        glob.glob(os.path.join(root, "docs", "*.md")))
    dirs = top_dirs(root)
    missing = []
    for md in files:
        missing += check_file(root, os.path.abspath(md), dirs)
    for f, n, p in missing:
        print("%s:%d: %s does not exist" % (f, n, p))
    print("check_doc_paths: %d file(s), %d missing path(s)" % (len(files), len(missing)))
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
