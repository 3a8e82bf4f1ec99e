"""The ``swimmer`` command-line tool: one subcommand per module in this package."""
