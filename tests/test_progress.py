"""Progress off a terminal: a line every 10 s with done/total, elapsed and an estimate (lawnsim.progress)."""

import io

import pytest

from lawnsim.progress import LINE_EVERY_S, ProgressLines, progress_bar


class Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def test_a_line_every_ten_seconds_with_done_elapsed_and_left():
    clock, out = Clock(), io.StringIO()
    lines = ProgressLines(1000, "small_house, 1000 runs", "run", delay=2.0, file=out, clock=clock)
    for _ in range(9):  # 9 s: nothing yet
        clock.now += 1.0
        lines.update(10)
    assert out.getvalue() == ""
    clock.now += 1.0
    lines.update(150)  # 10 s, 240 done
    assert out.getvalue() == "lawnsim: small_house, 1000 runs: 240/1,000 runs (24 %), 10 s elapsed, about 32 s left\n"
    clock.now += 5.0
    lines.update(10)
    assert out.getvalue().count("\n") == 1  # the next one at 20 s
    clock.now += 65.0
    lines.update(500)
    assert out.getvalue().splitlines()[-1] == ("lawnsim: small_house, 1000 runs: 750/1,000 runs (75 %), "
                                               "1 min 20 s elapsed, about 27 s left")
    clock.now += 30.0
    lines.update(250)  # done: no line for the last step
    assert out.getvalue().count("\n") == 2


def test_a_resumed_job_estimates_from_what_this_process_did():
    clock = Clock()
    lines = ProgressLines(100, "sweep", "run", initial=50, file=io.StringIO(), clock=clock)
    clock.now += LINE_EVERY_S
    lines.update(10)
    assert lines.line(clock.now) == "lawnsim: sweep: 60/100 runs (60 %), 10 s elapsed, about 40 s left"


def test_off_a_terminal_lines_on_it_a_bar_and_tqdm_disable_turns_both_off(monkeypatch):
    monkeypatch.delenv("TQDM_DISABLE", raising=False)
    assert isinstance(progress_bar(10, True, "x", "run", file=io.StringIO()), ProgressLines)
    monkeypatch.setenv("TQDM_DISABLE", "1")
    bar = progress_bar(10, True, "x", "run", file=io.StringIO())
    assert not isinstance(bar, ProgressLines) and bar.disable


@pytest.mark.parametrize("command", ["simulate", "compare", "grow", "sweep"])
def test_every_long_command_has_quiet(capsys, command):
    from lawnsim.cli import main

    assert main([command, "--help"]) == 0  # help is printed, not an error
    assert "--quiet" in capsys.readouterr().out
