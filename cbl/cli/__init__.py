"""Command-line interface: one module per subcommand (textX ``cli/check.py`` style)."""
