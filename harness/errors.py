"""The exception types the CLI turns into a clear message and a non-zero exit."""


class HarnessError(Exception):
    """A user-facing failure: the message says what is wrong and how to fix it."""

    exit_code = 1


class UsageError(HarnessError):
    """Flags that do not go together (exit code 2, as argparse's own usage errors)."""

    exit_code = 2


class Interrupted(KeyboardInterrupt):
    """SIGTERM or SIGHUP (a KeyboardInterrupt, so every place that stops the solvers on
    Ctrl-C stops them for these too)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum
