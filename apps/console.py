"""The console command ``pc4novis``: ``apps.cli.main``, then out without the interpreter's teardown.

With torch loaded that teardown takes 0.4-0.7 s of every run after every file is written and closed
(``python -c "import torch"`` 1.83 s, 1.42 s when it leaves by ``os._exit``; issue 59, docs/experiment-log.md).
``main()`` itself, which the tests call in-process, returns as before, and ``python -m pc4novis.apps.cli`` leaves
the normal way; ``python -m pc4novis.apps.console`` is the console command (``bench/bench_whole.py`` times it).
"""

from __future__ import annotations

import os
import sys


def leave(code: int) -> None:
    """Flush the streams and end the process with ``code`` by ``os._exit``; inside a torch.distributed process
    group the normal way (its group's teardown)."""
    dist = sys.modules.get("torch.distributed")
    if dist is not None and dist.is_available() and dist.is_initialized():
        sys.exit(code)
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a reader that left, a closed stream: nothing more to say
            pass
    os._exit(code)


def run() -> None:
    """The console script's entry point."""
    from pc4novis.apps.cli import main

    leave(main())


if __name__ == "__main__":
    run()
