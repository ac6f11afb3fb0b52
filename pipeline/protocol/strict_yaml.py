"""YAML for protocol files: PyYAML's safe loader, refusing a mapping that repeats a key.

PyYAML keeps the last of two equal keys without a word (YAML 1.2 §3.2.1.1 requires keys to
be unique), so ``{id: a, id: b}`` in a protocol file would silently preregister ``b``.

The parser is libyaml's (``CSafeLoader``) where PyYAML was built with it, else PyYAML's
pure-Python one: the same documents, parsed much faster. Every pipeline process parses
the whole protocol closure (about 90 files); with the pure-Python parser that cost
seconds of CPU per job (docs/pipeline.md §5, "Per-job cost").
"""

import yaml


class DuplicateKeyError(yaml.YAMLError):
    """A mapping repeats a key; ``key`` and the 1-based ``line`` of the repetition."""

    def __init__(self, key, line: int):
        super().__init__(f"duplicate key '{key}' at line {line}")
        self.key, self.line = key, line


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


def load(text: str):
    """Parse one YAML document like ``yaml.safe_load``; a repeated key raises
    :class:`DuplicateKeyError`."""
    return yaml.load(text, Loader=_UniqueKeyLoader)     # a SafeLoader: no arbitrary objects
