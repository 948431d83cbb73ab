#!/usr/bin/env python3
"""Replaces the text between two marker lines of a doc with new content (the markers stay).

    replace-doc-section.py PATH BEGIN_MARKER END_MARKER CONTENT

Used by the scripts that write their last run's figures into docs/ (fuzz.sh, test-sanitized.sh).
"""
import re
import sys

path, begin, end, content = sys.argv[1:5]
text = open(path).read()
new = begin + "\n" + content + "\n" + end
text = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda m: new, text, flags=re.S)
open(path, "w").write(text)
