"""YAML for protocol files: PyYAML's safe loader, refusing a mapping that repeats a key.

PyYAML keeps the last of two equal keys without a word (YAML 1.2 §3.2.1.1 requires keys to
be unique), so ``{id: a, id: b}`` in a protocol file would silently preregister ``b``.

The parser is libyaml's (``CSafeLoader``) where PyYAML was built with it, else PyYAML's
pure-Python one: the same documents, parsed much faster. Every pipeline process parses
the whole protocol closure (about 90 files); with the pure-Python parser that cost
seconds of CPU per job (docs/pipeline.md, logs and cost).

Two more refusals, both before anything is constructed:

- Anchors and aliases (``&a`` / ``*a``). Protocol files are small and hand-written, so
  nothing needs them, and an alias is expanded wherever the document is walked (hashing
  serialises every reference in full): nine nested aliases of nine make 10^9 nodes from
  a few hundred bytes. They are refused at the event level (:func:`refuse_anchors`), so
  an alias is never resolved, let alone expanded.
- Bytes that are not UTF-8 (:func:`read_text`): the file and the byte offset and line of
  the first bad byte are named; a protocol file's hash is over its parsed text.
"""

from pathlib import Path

import yaml


class DuplicateKeyError(yaml.YAMLError):
    """A mapping repeats a key; ``key`` and the 1-based ``line`` of the repetition."""

    def __init__(self, key, line: int):
        super().__init__(f"duplicate key '{key}' at line {line}")
        self.key, self.line = key, line


class AnchorError(yaml.YAMLError):
    """An anchor or alias (``kind``: ``"anchor"`` / ``"alias"``, its ``name``) at the
    1-based ``line``; ``path`` is the field path of the node that carries it (list of
    keys and indices, as ``schemas.format_path`` takes)."""

    def __init__(self, kind: str, name: str, line: int, path: list):
        sigil = "&" if kind == "anchor" else "*"
        super().__init__(f"{kind} '{sigil}{name}' at line {line}")
        self.kind, self.name, self.line, self.path = kind, name, line, path


class EncodingError(yaml.YAMLError):
    """A file is not UTF-8: ``offset`` is the 0-based byte offset of the first bad byte,
    ``line`` and ``column`` (1-based, column in bytes) its position."""

    def __init__(self, offset: int, line: int, column: int, reason: str):
        super().__init__(f"byte offset {offset} (line {line}, byte {column} of the line): "
                         f"{reason}")
        self.offset, self.line, self.column = offset, line, column


def read_text(path: Path) -> str:
    """The text of a protocol file, decoded as UTF-8; other bytes raise
    :class:`EncodingError` naming the first one's offset and line."""
    data = Path(path).read_bytes()
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        start = data.rfind(b"\n", 0, exc.start) + 1
        raise EncodingError(exc.start, data.count(b"\n", 0, exc.start) + 1,
                            exc.start - start + 1,
                            f"{exc.reason} (0x{data[exc.start]:02x}); protocol files are "
                            "UTF-8") from None


SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _UniqueKeyLoader(SAFE_LOADER):
    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if key in seen:
                raise DuplicateKeyError(key, key_node.start_mark.line + 1)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


class _Frame:
    """An open collection while scanning events: its field path; for a mapping, whether
    the next node is a key and the last key read; for a sequence, the last index."""

    def __init__(self, path: list, mapping: bool):
        self.path, self.mapping = path, mapping
        self.expect_key, self.key, self.index = True, None, -1

    def child_path(self) -> list:
        """The path of the node that starts now (a mapping's key is placed at the
        mapping)."""
        if not self.mapping:
            self.index += 1
            return [*self.path, self.index]
        return list(self.path) if self.expect_key else [*self.path, self.key]

    def completed(self, event) -> None:
        """A child node ended (``event``: the scalar, or None for a collection)."""
        if self.mapping:
            if self.expect_key:
                self.key = event.value if isinstance(event, yaml.ScalarEvent) else "?"
            self.expect_key = not self.expect_key


def refuse_anchors(text: str) -> None:
    """Raise :class:`AnchorError` at the first anchor or alias of ``text``.

    Scans parser events, before any node is composed, so an alias is never resolved.
    Anchors and aliases need the characters ``&`` and ``*`` outside quotes, so a text
    without either is not scanned (most protocol files)."""
    if "&" not in text and "*" not in text:
        return
    stack: list[_Frame] = []
    for event in yaml.parse(text, Loader=SAFE_LOADER):
        if isinstance(event, yaml.NodeEvent):
            path = stack[-1].child_path() if stack else []
            if isinstance(event, yaml.AliasEvent) or event.anchor is not None:
                kind = "alias" if isinstance(event, yaml.AliasEvent) else "anchor"
                raise AnchorError(kind, event.anchor, event.start_mark.line + 1, path)
            if isinstance(event, yaml.CollectionStartEvent):
                stack.append(_Frame(path, isinstance(event, yaml.MappingStartEvent)))
            elif stack:
                stack[-1].completed(event)
        elif isinstance(event, yaml.CollectionEndEvent):
            stack.pop()
            if stack:
                stack[-1].completed(None)


def load(text: str):
    """Parse one YAML document like ``yaml.safe_load``; a repeated key raises
    :class:`DuplicateKeyError`, an anchor or alias :class:`AnchorError` (nothing is
    constructed before the check)."""
    refuse_anchors(text)
    return yaml.load(text, Loader=_UniqueKeyLoader)     # a SafeLoader: no arbitrary objects
