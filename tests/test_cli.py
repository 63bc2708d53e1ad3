"""The command line: help, exit codes, one-line errors, an end-to-end render of the bundled examples."""

import os
import re
import subprocess
import sys

import pytest

from conftest import EXAMPLES, ROOT

PROGRESS = re.compile(r"^\[ *\d+\.\d s\] ")  # a single image's stage lines on stderr (not errors)


def run(*args, **kw):
    return subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=300, **kw)


def test_help_lists_subcommands_with_examples():
    r = run("--help")
    assert r.returncode == 0 and "render" in r.stdout and "data" in r.stdout
    r = run("render", "--help")
    assert r.returncode == 0 and "example:" in r.stdout
    r = run("app", "--help")
    assert r.returncode == 0 and "example:" in r.stdout and "127.0.0.1" in r.stdout
    r = run("data", "sweethome3d", "--help")
    assert r.returncode == 0 and "example:" in r.stdout


@pytest.mark.parametrize("args", [(), ("render",), ("render", "a", "b", "--size", "x"), ("nope",),
                                  ("render", "a", "b", "--workers", "0"),
                                  ("train-matte", "a", "-o", "b", "--holes", "1.5"),
                                  ("train-matte", "a", "-o", "b", "--enclosed", "-1"),
                                  ("train-matte", "a", "-o", "b", "--enclosed", "nan"),
                                  ("train-matte", "a", "-o", "b", "--adapters", "192,x"),
                                  ("train-matte", "a", "-o", "b", "--adapters", "30"),
                                  ("train-matte", "a", "-o", "b", "--channels", "16,30"),
                                  ("app", "--port", "0"), ("app", "--max-upload-mb", "nan")])
def test_bad_usage_exits_2(args):
    r = run(*args)
    assert r.returncode == 2 and "usage:" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("args,msg", [
    (("render", "/no/such/dir", "OUT"), "mesh folder not found"),
    (("render", EXAMPLES, "OUT", "--size", "4"), "--size"),
    (("data", "sweethome3d", "OUT", "--deb", "/no/such.deb"), "not found"),
    (("train-matte", EXAMPLES, "-o", "OUT", "--init", "w.safetensors", "--channels", "8,16"), "--channels"),
    (("app", "--weights", "/no/such.safetensors"), "weights not found"),
])
def test_bad_input_one_error_line_exit_1(tmp_path, args, msg):
    args = tuple(str(tmp_path / a) if a == "OUT" else a for a in args)
    r = run(*args)
    assert r.returncode == 1, r.stderr
    lines = [l for l in r.stderr.splitlines() if l.strip() and not PROGRESS.match(l)]
    assert len(lines) == 1 and lines[0].startswith("error: ") and msg in lines[0]


def test_empty_folder_is_an_error(tmp_path):
    r = run("render", str(tmp_path), str(tmp_path / "o"))
    assert r.returncode == 1 and r.stderr.startswith("error: no meshes")


def test_render_examples_end_to_end(tmp_path):
    out = tmp_path / "renders"
    r = run("render", EXAMPLES, str(out), "--size", "32", "--azimuths", "4", "--elevations", "0,20", "--quiet")
    assert r.returncode == 0, r.stderr
    assert "rendered 2 objects (16 views" in r.stdout
    for oid in ("BlendSwap-CC-0__chair", "Scopia__smart-car"):
        files = os.listdir(out / oid)
        assert "cameras.json" in files and sum(f.startswith("rgba_") for f in files) == 8


def test_a_reader_that_leaves_early_stops_the_command_quietly():
    """``pc4novis … | head``: when stdout's reader has gone, the command ends with 141 (128 + SIGPIPE) and says
    nothing, as Unix tools do, instead of an error line about a BrokenPipeError."""
    code = ("import sys\nfrom pc4novis.apps import cli\n"
            "class Args:\n    func = staticmethod(lambda a: print('x' * 200000))\n"  # more than a pipe holds
            "cli.parse = lambda argv: Args()\ncli.prepare = lambda a: None\nsys.exit(cli.main([]))\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    p.stdout.close()  # before the interpreter has started: its first write finds no reader
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 141 and err == "", err


def test_the_console_command_leaves_with_mains_code_and_flushed_streams(monkeypatch, capsys):
    """``pc4novis`` (``apps.console.run``): main's exit code through ``os._exit`` (no interpreter teardown: 0.4-0.7 s
    with torch loaded, issue 59), what main printed flushed first."""
    import pc4novis.apps.cli as cli
    import pc4novis.apps.console as console

    def fake_main():
        print("wrote out/cloud.ply")
        return 3

    left = []
    monkeypatch.setattr(cli, "main", fake_main)
    monkeypatch.setattr(console.os, "_exit", left.append)
    console.run()
    assert left == [3] and capsys.readouterr().out == "wrote out/cloud.ply\n"
