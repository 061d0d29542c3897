"""The progress line: runs done of all, failed, the rate and the estimated time left.

On a terminal it is one line rewritten in place every second; elsewhere (a log, a CI job) a
line every ten seconds and one at the end."""

import threading
import time


class Progress:
    def __init__(self, total, already_done, stream):
        self.total = total
        self.done = already_done
        self.failed = 0
        self.finished_here = 0
        self.stream = stream
        self.tty = hasattr(stream, "isatty") and stream.isatty()
        self.period = 1.0 if self.tty else 10.0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = None
        self._started = None
        self._shown = False

    def start(self):
        self._started = time.monotonic()
        self._thread = threading.Thread(target=self._loop, daemon=True)
        self._thread.start()

    def _loop(self):
        while not self._stop.wait(self.period):
            self.show()

    def line(self):
        elapsed = time.monotonic() - (self._started or time.monotonic())
        text = "%d/%d runs done, %d failed" % (self.done, self.total, self.failed)
        if self.finished_here and elapsed > 0:
            rate = self.finished_here / elapsed
            left = (self.total - self.done) / rate
            text += ", %.3g runs/s, %s left" % (rate, duration(left))
        elif self.done < self.total:
            text += ", time left not known yet"
        return text

    def show(self):
        with self._lock:
            if self.tty:
                self.stream.write("\r\033[Ksweep: " + self.line())
                self._shown = True
            else:
                self.stream.write("sweep: " + self.line() + "\n")
            self.stream.flush()

    def finished(self, record):
        with self._lock:
            self.done += 1
            self.finished_here += 1
            if record["status"] != "ok":
                self.failed += 1
        if self.tty:
            self.show()

    def message(self, text):
        with self._lock:
            if self.tty and self._shown:
                self.stream.write("\r\033[K")
            self.stream.write(text + "\n")
            self.stream.flush()
        if self.tty:
            self.show()

    def stop(self):
        if self._thread is None:
            return
        self._stop.set()
        self._thread.join()
        self._thread = None
        with self._lock:
            if self.tty:
                self.stream.write("\r\033[Ksweep: " + self.line() + "\n")
            else:
                self.stream.write("sweep: " + self.line() + "\n")
            self.stream.flush()


def duration(seconds):
    if seconds < 90:
        return "%.0f s" % seconds
    if seconds < 5400:
        return "%.0f min" % (seconds / 60)
    return "%.1f h" % (seconds / 3600)
