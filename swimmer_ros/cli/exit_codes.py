"""Exit codes of the ``swimmer`` tool (documented in docs/optimization.md), one place."""

OK = 0
USAGE = 2          # bad option, file or address: refused before anything ran
NO_RESULT = 3      # it ran, but no usable result: the gait diverged, no gait reached the speed
CLUSTER = 4        # workers or scheduler lost, or no progress within --timeout; checkpoint kept
INTERRUPTED = 130  # Ctrl-C or SIGTERM; checkpoint kept
BROKEN_PIPE = 141  # stdout closed by the reader (e.g. ``| head``)
