"""`motive run ... --live 0` as a child process, for the live tests
(test_live_run.py, test_live_soil.py, test_live_browser.py) and benches
(bench/live_soil.py, bench/live_browser_pacing.py): its stderr read as it
comes on a thread of its own, the URL it prints at start, and the moment it
prints the end of its loop (`live view: N frames;`), for pacing figures.
"""
import re
import subprocess
import threading
import time

URL = re.compile(r"live view: (http://([^/\s]+)/\?token=([0-9a-f]+))")
LOOP_END = re.compile(r"live view: \d+ frames;$")


class LiveRun:
    """Starts `cmd`; waits up to `timeout` s for the URL.  `url` is None when
    the process ended or the time ran out without printing one (the process
    is then killed); `err` is everything it printed on stderr so far."""

    def __init__(self, cmd, cwd=None, timeout=120):
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
        self.err = ""
        self.loop_ended = None  # time.monotonic() when the end of the loop was printed
        threading.Thread(target=self._drain, daemon=True).start()
        self.url = self.host = self.token = None
        self.port = 0
        self.url_seen = None  # time.monotonic() when the URL was seen
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            m = URL.search(self.err)
            if m:
                self.url_seen = time.monotonic()
                self.url, self.host, self.token = m.group(1), m.group(2), m.group(3)
                self.port = int(self.host.rsplit(":", 1)[1])
                return
            if self.proc.poll() is not None:
                break
            time.sleep(0.01)
        self.proc.kill()

    def _drain(self):
        for c in iter(lambda: self.proc.stderr.read(1), ""):
            self.err += c
            if self.loop_ended is None and c == ";" and LOOP_END.search(self.err):
                self.loop_ended = time.monotonic()

    def websocket_url(self):
        return "ws://%s/ws?token=%s" % (self.host, self.token)
