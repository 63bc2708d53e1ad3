"""Command-line and (later) web front-ends."""
