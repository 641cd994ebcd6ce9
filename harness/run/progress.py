"""The progress display of solvers running at the same time: on a terminal one live bar
per case (rich), otherwise one plain line per case at every tenth of its run (a log file
or CI output gets readable lines, not redraws)."""

from __future__ import annotations

import sys
import threading
from types import TracebackType
from typing import TextIO

from rich.console import Console
from rich.progress import (
    BarColumn,
    TaskID,
    TaskProgressColumn,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)
from rich.progress import Progress as RichProgress

from .runner import Progress

LABEL_WIDTH = 40


def _label(p: Progress) -> str:
    text = p.case
    return text if len(text) <= LABEL_WIDTH else "..." + text[-(LABEL_WIDTH - 3) :]


class ProgressDisplay:
    """Called with each Progress report (from the runner threads); use it as a context
    manager around the runs."""

    def __init__(self, stream: TextIO | None = None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.live = self.stream.isatty()
        self._lock = threading.Lock()
        self._tasks: dict[str, TaskID] = {}
        self._deciles: dict[str, int] = {}
        self._bars = RichProgress(
            TextColumn(f"{{task.description:<{LABEL_WIDTH}}}"),
            BarColumn(),
            TaskProgressColumn(),
            TextColumn("t = {task.fields[sim]}"),
            TimeElapsedColumn(),
            TimeRemainingColumn(),
            console=Console(file=self.stream),
            disable=not self.live,
        )

    def __enter__(self) -> ProgressDisplay:
        self._bars.start()
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        value: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self._bars.stop()

    def line(self, p: Progress) -> str:
        remaining = f"{p.remaining:.0f} s" if p.remaining is not None else "?"
        return (
            f"{_label(p)} {100 * p.fraction:5.1f}%  t = {p.sim_time:.4g}/{p.end_time:g} s"
            f"  elapsed {p.elapsed:.0f} s  remaining {remaining}"
        )

    def __call__(self, p: Progress) -> None:
        with self._lock:
            if self.live:
                sim = f"{p.sim_time:.4g}/{p.end_time:g} s"
                if p.case not in self._tasks:
                    self._tasks[p.case] = self._bars.add_task(_label(p), total=p.end_time, sim=sim)
                self._bars.update(self._tasks[p.case], completed=p.sim_time, sim=sim)
                return
            decile = int(p.fraction * 10)
            if self._deciles.get(p.case) != decile:
                self._deciles[p.case] = decile
                self.stream.write(self.line(p) + "\n")
                self.stream.flush()
