"""The one error type users see: its text is one line naming the file (or option) and the field."""


class HitmemError(ValueError):
    """Bad input or an unusable machine; the CLI prints ``error: <message>`` and exits with code 2."""
