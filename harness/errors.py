"""The exception types the CLI turns into a clear message and a non-zero exit."""


class HarnessError(Exception):
    """A user-facing failure: the message says what is wrong and how to fix it."""

    exit_code = 1


class UsageError(HarnessError):
    """Flags that do not go together (exit code 2, as argparse's own usage errors)."""

    exit_code = 2
