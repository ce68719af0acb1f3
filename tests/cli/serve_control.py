#!/usr/bin/env python3
"""facestyler serve: the live head with no display (docs/control.md).

Validation on. On a Unix socket a client says a line (ok, started, words,
finished), streams one in pieces, and quits; the stream written as it spoke
is fragmented MP4 (ftyp, an empty moov, then moof fragments) of the frames
the server reports. Then NUT (raw frames and PCM) to standard output, read
from the pipe as it comes. Bad arguments are refused naming what is wrong.
(The stream decoded back with libavformat, sound and mouth in sync, is
tests/test_live_server.cpp.)

  serve_control.py FACESTYLER HEAD
"""
import json
import os
import re
import socket
import stat
import subprocess
import sys
import tempfile
import threading
import time

facestyler, head = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp(prefix="facestyler_serve_")
env = dict(os.environ, XDG_RUNTIME_DIR=tmp)


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


class Client:
    def __init__(self, path):
        for _ in range(600):
            if os.path.exists(path):
                break
            time.sleep(0.1)
        else:
            fail(f"{path} never appeared")
        self.sock = socket.socket(socket.AF_UNIX)
        self.sock.connect(path)
        self.sock.settimeout(60)
        self.buffer = b""

    def send(self, message):
        self.sock.sendall(json.dumps(message).encode() + b"\n")

    def until(self, mid, kinds):
        seen = []
        while True:
            while b"\n" not in self.buffer:
                chunk = self.sock.recv(65536)
                if not chunk:
                    fail(f"the server closed the connection after {seen}")
                self.buffer += chunk
            line, self.buffer = self.buffer.split(b"\n", 1)
            seen.append(json.loads(line))
            if seen[-1].get("id") == mid and seen[-1]["event"] in kinds:
                return seen


def boxes(data):
    out, at = [], 0
    while at + 8 <= len(data):
        size = int.from_bytes(data[at:at + 4], "big")
        out.append(data[at + 4:at + 8].decode("latin-1"))
        if size < 8:
            break
        at += size
    return out


def serve(args, **kw):
    return subprocess.Popen([facestyler, "--validate", "serve", "--head", head, "--width", "320", "--height", "240"]
                            + args, env=env, stderr=subprocess.PIPE, **kw)


def finish(proc, what):
    try:
        proc.wait(timeout=120)
    except subprocess.TimeoutExpired:
        proc.kill()
        fail(f"{what}: the server did not stop")
    err = proc.stderr.read().decode()
    if proc.returncode != 0 or "Validation" in err or "VUID" in err:
        fail(f"{what}: exit {proc.returncode}: {err}")
    m = re.search(r"facestyler serve: (\d+) frames", err)
    if not m:
        fail(f"{what}: no summary: {err}")
    return int(m.group(1)), err


# --- fragmented MP4 to a file -------------------------------------------------
sock_path = os.path.join(tmp, "serve.sock")
video = os.path.join(tmp, "live.mp4")
proc = serve(["--control", "unix:" + sock_path, "--video-out", video])
c = Client(sock_path)
if stat.S_IMODE(os.stat(sock_path).st_mode) != 0o600:
    fail("the socket is not 0600")
c.send({"id": 1, "op": "say", "text": "Hello from the server, with no window at all."})
events = c.until(1, ("finished", "error"))
kinds = [e["event"] for e in events]
words = [e["index"] for e in events if e["event"] == "word"]
if kinds[0] != "ok" or "started" not in kinds or kinds[-1] != "finished" or words != list(range(len(words))) or \
        len(words) < 7:
    fail(f"say: {kinds}")
c.send({"id": 2, "op": "say", "stream": True, "text": "A line that arrives"})
time.sleep(0.2)
c.send({"id": 2, "op": "say", "stream": True, "text": " in pieces, as it is written."})
c.send({"id": 2, "op": "say", "stream": True, "end": True})
events = [e for e in c.until(2, ("finished", "error")) if e.get("id") == 2]
if [e["event"] for e in events].count("started") != 1 or events[-1]["event"] != "finished":
    fail(f"a stream: {events}")
c.send({"id": 3, "op": "look", "camera": True})
c.send({"id": 4, "op": "quit"})
c.until(4, ("ok",))
frames, err = finish(proc, "fmp4")
data = open(video, "rb").read()
top = boxes(data)
if top[:2] != ["ftyp", "moov"] or "moof" not in top or "mdat" not in top:
    fail(f"not fragmented MP4: {top[:8]}")
if frames < 50:
    fail(f"only {frames} frames")
print(f"fmp4: {frames} frames, {top.count('moof')} fragments, {len(data)} bytes")

# --- NUT to standard output ---------------------------------------------------
proc = serve(["--control", "unix:" + sock_path, "--video-out", "-", "--format", "nut"], stdout=subprocess.PIPE)
chunks = []
reader = threading.Thread(target=lambda: chunks.extend(iter(lambda: proc.stdout.read(65536), b"")))
reader.start()  # read as it comes: a reader that stops holds the server back
c = Client(sock_path)
c.send({"id": 1, "op": "say", "text": "Raw frames for a media server."})
c.until(1, ("finished", "error"))
c.send({"id": 2, "op": "quit"})
reader.join(timeout=120)
stream = b"".join(chunks)
frames, err = finish(proc, "nut")
if not stream.startswith(b"nut/multimedia container\0"):
    fail(f"not NUT: {stream[:32]}")
if len(stream) < frames * 320 * 240 * 3 // 2:  # YUV 4:2:0
    fail(f"{len(stream)} bytes for {frames} raw frames")
print(f"nut: {frames} frames, {len(stream)} bytes on standard output")

# --- refused ------------------------------------------------------------------
for args, reason in ((["--control", "stdin", "--video-out", "-", "--format", "nut"], "standard output"),
                     (["--control", "unix:" + sock_path, "--video-out", video, "--format", "avi"], "fmp4 or nut"),
                     (["--video-out", video], "--control is required")):
    r = subprocess.run([facestyler, "serve", "--head", head] + args, env=env, capture_output=True, text=True,
                       timeout=60)
    if r.returncode == 0 or reason not in r.stderr:
        fail(f"{args}: {r.returncode} {r.stderr}")
print("ok")
