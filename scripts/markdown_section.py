"""Replaces one generated section of a markdown file (shared by the results_*_to_markdown scripts).

replace_section(path, begin_prefix, end, text): the text between the line starting with
begin_prefix and end (both included) becomes `text`; appended when absent. Written to a
temporary file, then renamed.
"""
import os
import re


def replace_section(path, begin_prefix, end, text):
    try:
        with open(path, encoding="utf-8") as f:
            old = f.read()
    except FileNotFoundError:
        old = ""
    pattern = re.compile(re.escape(begin_prefix) + ".*?" + re.escape(end), re.S)
    new = pattern.sub(lambda _: text, old) if pattern.search(old) else old.rstrip("\n") + "\n\n" + text + "\n"
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(new)
    os.replace(tmp, path)
