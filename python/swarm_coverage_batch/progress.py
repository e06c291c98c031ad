"""The live progress line of a batch: done, running and failed counts and an ETA, rewritten in place on a
terminal and printed as one line per change elsewhere (a log file, CI)."""
import time


def format_duration(seconds):
    seconds = int(round(seconds))
    if seconds >= 3600:
        return "%dh%02dm" % (seconds // 3600, seconds % 3600 // 60)
    if seconds >= 60:
        return "%dm%02ds" % (seconds // 60, seconds % 60)
    return "%ds" % seconds


class Progress:
    """Counts of a batch of `total` runs, `skipped` of which were finished by an earlier invocation."""

    def __init__(self, total, skipped, stream, clock=time.monotonic):
        self.total = total
        self.skipped = skipped
        self.done = 0
        self.failed = 0
        self.running = 0
        self.stream = stream
        self.clock = clock
        self.started = clock()
        self.interactive = hasattr(stream, "isatty") and stream.isatty()
        self.last_line = None

    def eta_s(self):
        """Seconds until the batch ends, from the mean pace of the runs finished by this invocation; None
        before the first one."""
        finished = self.done + self.failed
        remaining = self.total - self.skipped - finished
        if finished == 0:
            return None
        return (self.clock() - self.started) / finished * remaining

    def line(self):
        eta = self.eta_s()
        return "batch: %d/%d done, %d running, %d failed%s, ETA %s" % (
            self.skipped + self.done + self.failed, self.total, self.running, self.failed,
            " (%d from before)" % self.skipped if self.skipped else "",
            "?" if eta is None else format_duration(eta))

    def show(self, note=None):
        line = self.line()
        if note:
            if self.interactive:
                self.stream.write("\r\033[K")
            self.stream.write(note + "\n")
        if self.interactive:
            self.stream.write("\r\033[K" + line)
        elif line != self.last_line:
            self.stream.write(line + "\n")
        self.last_line = line
        self.stream.flush()

    def close(self):
        if self.interactive:
            self.stream.write("\n")
            self.stream.flush()
