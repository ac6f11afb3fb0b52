"""The one error type of the pipeline: a protocol or provenance violation."""


class ProtocolError(Exception):
    """A protocol file, a lock or an output that breaks a rule.

    The message always names the file, the field path inside it and the rule
    that was broken, so that the fix needs no debugger.
    """

    def __init__(self, file: str, field: str, rule: str, detail: str = ""):
        self.file = file
        self.field = field
        self.rule = rule
        self.detail = detail
        text = f"{file}: field '{field or '<root>'}': {rule}"
        super().__init__(f"{text}: {detail}" if detail else text)
