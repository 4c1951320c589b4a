#!/usr/bin/env python3
"""Every section a source file or a doc cites exists: `docs/X.md, "Heading"` (or
`docs/X.md "Heading"`, or `docs/X.md, Heading` for a one-word heading) names a heading of
docs/X.md that starts with the cited words. A renamed heading fails here, not in a reader's
hands.

    check_doc_citations.py REPOSITORY_ROOT

Prints each citation it checked, one line per broken one, and the counts; exits 1 on any
broken citation.
"""
import os
import re
import sys

CITED = re.compile(r'docs/([a-z]+)\.md,?\s*"([^"]+)"|docs/([a-z]+)\.md,\s*([A-Z][a-z]+)\b(?![ -][a-z])')
SOURCES = (".cxx", ".h", ".glsl", ".py", ".txt", ".cmake", ".xml", ".sh", ".md")
SKIPPED = {".git", "build", ".deps"}


def headings(path):
    with open(path, encoding="utf-8") as f:
        return [line.lstrip("#").strip() for line in f if line.startswith("#")]


def cited_files(root):
    for directory, subdirectories, files in os.walk(root):
        subdirectories[:] = [d for d in subdirectories if d not in SKIPPED]
        for name in files:
            if name.endswith(SOURCES) or name == "pss":
                yield os.path.join(directory, name)


def main():
    root = sys.argv[1]
    known, broken, checked = {}, 0, 0
    for path in sorted(cited_files(root)):
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        for match in CITED.finditer(text):
            doc = match.group(1) or match.group(3)
            # A citation wrapped in a comment: its continuation markers are not its words.
            cited = re.sub(r"\s*\n\s*(\*|//|#)?\s*", " ", match.group(2) or match.group(4)).strip()
            if doc not in known:
                doc_path = os.path.join(root, "docs", doc + ".md")
                known[doc] = headings(doc_path) if os.path.exists(doc_path) else None
            checked += 1
            line = text.count("\n", 0, match.start()) + 1
            where = "%s:%d" % (os.path.relpath(path, root), line)
            if known[doc] is None:
                print("BROKEN %s: docs/%s.md does not exist" % (where, doc))
                broken += 1
            elif not any(h.startswith(cited) for h in known[doc]):
                print('BROKEN %s: docs/%s.md has no heading "%s"' % (where, doc, cited))
                broken += 1
    print("%d citations of doc sections checked, %d broken" % (checked, broken))
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
