#!/usr/bin/env python3
"""Checks that the repository's Markdown documents link only to files inside it.

Every Markdown file under ROOT (but build folders, node_modules, .git and the --exclude
folders) is read; outside fenced code blocks and inline code, each link target
([text](target), ![alt](target), [label]: target, <a href>, <img src>) must be a relative path
to a file or folder that exists inside ROOT, and a #fragment must name a heading of the
target Markdown file (GitHub's heading anchors). Links with a scheme (https:, mailto:, ...)
and absolute paths are errors, as is a path written in the text (not linked) that climbs out of
the repository from the file's folder (`../../outside/file.md` in a top-level README).
Prints one line per problem, FILE:LINE: what, then the count; exit 1 if there is any.
"""
import os
import re
import sys

SKIP_DIRS = {".git", "node_modules", "out"}
INLINE = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
REFDEF = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
HTML = re.compile(r"<(?:a|img)\b[^>]*?\b(?:href|src)\s*=\s*\"([^\"]*)\"", re.I)
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
OUTSIDE = re.compile(r"(?<![\w./-])((?:\.\./)+[\w.-][\w./-]*)")


def markdown_files(root, excludes):
    for d, subdirs, files in os.walk(root):
        rel = os.path.relpath(d, root)
        subdirs[:] = sorted(s for s in subdirs
                            if s not in SKIP_DIRS and not s.startswith("build")
                            and os.path.normpath(os.path.join(rel, s)) not in excludes)
        for f in sorted(files):
            if f.endswith(".md"):
                yield os.path.join(d, f)


def slug(heading):
    s = heading.strip().lower()
    s = re.sub(r"`", "", s)
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def anchors(path, cache):
    if path not in cache:
        seen, out, fenced = {}, set(), False
        with open(path, encoding="utf-8") as f:
            for line in f:
                if line.lstrip().startswith("```"):
                    fenced = not fenced
                m = None if fenced else re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
                if m:
                    base = slug(m.group(1))
                    n = seen.get(base, 0)
                    seen[base] = n + 1
                    out.add(base if n == 0 else f"{base}-{n}")
        cache[path] = out
    return cache[path]


def check(root, excludes):
    root = os.path.realpath(root)
    problems, cache = [], {}
    for md in markdown_files(root, excludes):
        rel_md = os.path.relpath(md, root)
        fenced = False
        with open(md, encoding="utf-8") as f:
            lines = f.readlines()
        for n, line in enumerate(lines, 1):
            if line.lstrip().startswith("```"):
                fenced = not fenced
                continue
            if fenced:
                continue
            text = re.sub(r"`[^`]*`", "", line)
            prose = HTML.sub("", INLINE.sub("", text))
            for mention in (m.rstrip(".") for m in OUTSIDE.findall(prose)):
                where = os.path.realpath(os.path.join(os.path.dirname(md), mention))
                if os.path.commonpath([root, where]) != root:
                    problems.append(f"{rel_md}:{n}: names a path outside the repository: {mention}")
            targets = INLINE.findall(text) + HTML.findall(text)
            m = REFDEF.match(text)
            if m:
                targets.append(m.group(1))
            for t in targets:
                if SCHEME.match(t):
                    problems.append(f"{rel_md}:{n}: links outside the repository: {t}")
                    continue
                path, _, frag = t.partition("#")
                if path.startswith("/"):
                    problems.append(f"{rel_md}:{n}: absolute link {t}: link relative to the file")
                    continue
                target = os.path.realpath(os.path.join(os.path.dirname(md), path)) if path else md
                if os.path.commonpath([root, target]) != root:
                    problems.append(f"{rel_md}:{n}: links outside the repository: {t}")
                elif not os.path.exists(target):
                    problems.append(f"{rel_md}:{n}: no such file: {t}")
                elif frag and target.endswith(".md") and frag.lower() not in anchors(target, cache):
                    problems.append(f"{rel_md}:{n}: no heading '#{frag}' in {os.path.relpath(target, root)}")
    return problems


def main(argv):
    if len(argv) < 2:
        print("usage: doc_links.py ROOT [--exclude DIR ...]", file=sys.stderr)
        return 2
    root, excludes = argv[1], set()
    rest = argv[2:]
    while rest:
        if rest[0] != "--exclude" or len(rest) < 2:
            print(f"doc_links.py: unknown argument {rest[0]}", file=sys.stderr)
            return 2
        excludes.add(os.path.normpath(rest[1]))
        rest = rest[2:]
    problems = check(root, excludes)
    for p in problems:
        print(p)
    print(f"doc links: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
