"""Errors a user can fix; the CLI prints them as one ``error: ...`` line and exits 1."""


class UserError(Exception):
    """Bad input (file, option, data) described in one line."""
