"""The code blocks of README.md and of the FMU's documentation page, as tests run them.

Conventions of README.md that this module reads:

- A fenced block whose info string is `python`, `c` or `sh` is code to run as written.
- A fenced block with no info string right after the HTML comment
  `<!-- output of the block above -->` is the exact standard output of the code block
  before it.
- A fenced block right after `<!-- output of: COMMAND -->` is an excerpt of what COMMAND
  prints when run from the repository root; a line `...` in it stands for any number of
  lines.
- A fenced block right after `<!-- excerpt of: PATH -->` is a piece of the repository's file
  PATH, quoted (not run): its lines stand in that file, consecutively (`...` as above).
- A fenced `console` block is a terminal session: each `$ COMMAND` line is run (in one
  scratch directory shared by all console blocks of the file, in order), and the lines that
  follow it, up to the next `$` line, are an excerpt of what it printed (`...` as above).
"""

from __future__ import annotations

import dataclasses
import html
import re

OUTPUT_OF_ABOVE = "<!-- output of the block above -->"
OUTPUT_OF_COMMAND = re.compile(r"<!-- output of: (.+?) -->")
EXCERPT_OF_FILE = re.compile(r"<!-- excerpt of: (.+?) -->")
ELLIPSIS = "..."


@dataclasses.dataclass
class Block:
    """One fenced code block of a Markdown file."""

    lang: str
    text: str
    line: int  # 1-based line of the opening fence
    preceding: str  # the last non-blank line before the fence

    @property
    def id(self) -> str:
        return f"{self.lang or 'text'}@{self.line}"


def fenced_blocks(markdown: str) -> list[Block]:
    """Every fenced block (``` fences, possibly indented inside a list item)."""
    blocks = []
    lines = markdown.splitlines()
    i = 0
    last_text = ""
    while i < len(lines):
        m = re.match(r"^( *)```(\S*)\s*$", lines[i])
        if not m:
            if lines[i].strip():
                last_text = lines[i].strip()
            i += 1
            continue
        indent, lang, start = len(m.group(1)), m.group(2), i
        body = []
        i += 1
        while i < len(lines) and lines[i].strip() != "```":
            body.append(lines[i][indent:] if lines[i][:indent].strip() == "" else lines[i])
            i += 1
        blocks.append(Block(lang, "\n".join(body) + "\n", start + 1, last_text))
        last_text = "```"
        i += 1
    return blocks


def file_excerpts(blocks: list[Block]) -> list[tuple[str, Block]]:
    """(PATH, block) for every `<!-- excerpt of: PATH -->` block."""
    return [(m.group(1), b) for b in blocks if (m := EXCERPT_OF_FILE.fullmatch(b.preceding))]


def code_with_output(blocks: list[Block], lang: str) -> list[tuple[Block, Block | None]]:
    """The blocks of one language that are code to run (not file excerpts), each with its
    exact-output block if one follows."""
    pairs = []
    for k, block in enumerate(blocks):
        if block.lang != lang or EXCERPT_OF_FILE.fullmatch(block.preceding):
            continue
        nxt = blocks[k + 1] if k + 1 < len(blocks) else None
        out = nxt if nxt is not None and nxt.lang == "" and nxt.preceding == OUTPUT_OF_ABOVE else None
        pairs.append((block, out))
    return pairs


def command_excerpts(blocks: list[Block]) -> list[tuple[str, Block]]:
    """(COMMAND, excerpt block) for every `<!-- output of: COMMAND -->` block."""
    found = []
    for block in blocks:
        m = OUTPUT_OF_COMMAND.fullmatch(block.preceding)
        if m and block.lang == "":
            found.append((m.group(1), block))
    return found


def console_steps(block: Block) -> list[tuple[str, list[str]]]:
    """(command, expected excerpt lines) for each `$` line of a console block."""
    steps: list[tuple[str, list[str]]] = []
    for line in block.text.splitlines():
        if line.startswith("$ "):
            steps.append((line[2:], []))
        elif steps:
            steps[-1][1].append(line)
        elif line.strip():
            raise ValueError(f"console block at line {block.line} does not start with `$ `")
    return steps


def excerpt_mismatch(expected: list[str], printed: str) -> str | None:
    """None when the excerpt's lines are printed, in order: the first anywhere, each next one
    on the line right after the previous one unless a `...` line stands between them (then
    anywhere further on); lines match whole, trailing blanks ignored. Otherwise a message
    naming the first line that was not found."""
    out = [line.rstrip() for line in printed.splitlines()]
    pos = 0
    skipping = True  # an excerpt may start anywhere in the output
    for want in (line.rstrip() for line in expected):
        if want == ELLIPSIS:
            skipping = True
            continue
        if skipping:
            try:
                pos = out.index(want, pos) + 1
            except ValueError:
                return f"line not printed (after {pos} lines): {want!r}"
        else:
            if pos >= len(out) or out[pos] != want:
                got = out[pos] if pos < len(out) else "<end of output>"
                return f"line {pos + 1}: expected {want!r}, printed {got!r}"
            pos += 1
        skipping = False
    return None


def html_pre_blocks(page: str) -> list[str]:
    """The text of every <pre> element of an HTML page, unescaped."""
    return [html.unescape(m) for m in re.findall(r"<pre>(.*?)</pre>", page, flags=re.S)]
