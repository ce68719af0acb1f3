#!/usr/bin/env python3
"""facestyler-viewer --control: other programs drive the head (docs/control.md).

Under Xvfb, with validation on: on a Unix socket (mode 0600) a client says a
line (ok, started, words in order, finished), bad messages are error events
with their ids and the connection stays usable, a second client at once gets
its own replies, stop interrupts a line, a line streamed in pieces 200 ms
apart is one line with its visemes, look and FAP frames are taken, sound sent
in a message plays, a flood is refused in part and the
channel works after it; over TCP a wrong token is refused and the right one
accepted; on standard input the same protocol; quit ends the viewer cleanly.

  viewer_control.py VIEWER HEAD
"""
import base64
import io
import json
import math
import os
import socket
import stat
import subprocess
import sys
import tempfile
import time
import wave

# A virtual X display of its own (Xvfb picks a free number; tests may run at once).
XVFB_RUN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "xvfb_run.sh")

viewer, head = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp(prefix="facestyler_control_")
env = dict(os.environ, SDL_AUDIODRIVER="dummy", XDG_RUNTIME_DIR=tmp)


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


class Client:
    def __init__(self, sock):
        self.sock = sock
        self.sock.settimeout(30)
        self.buffer = b""

    def send(self, message):
        self.sock.sendall((message if isinstance(message, str) else json.dumps(message)).encode() + b"\n")

    def event(self):
        while b"\n" not in self.buffer:
            chunk = self.sock.recv(65536)
            if not chunk:
                fail("the viewer closed the connection")
            self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        return json.loads(line)

    def until(self, mid, kinds):
        seen = []
        while True:
            e = self.event()
            seen.append(e)
            if e.get("id") == mid and e["event"] in kinds:
                return seen


def start(args, **kw):
    return subprocess.Popen([XVFB_RUN, viewer, "--validate", "--head", head, "--width", "320", "--height",
                             "240"] + args, env=env, stderr=subprocess.PIPE, text=True, **kw)


def wait_for(path):
    for _ in range(600):
        if os.path.exists(path):
            return
        time.sleep(0.1)
    fail(f"{path} never appeared")


def finish(proc, what):
    try:
        proc.wait(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        fail(f"{what}: the viewer did not quit")
    err = proc.stderr.read()
    if proc.returncode != 0:
        fail(f"{what}: the viewer exited {proc.returncode}: {err}")
    if "Validation" in err or "VUID" in err:
        fail(f"{what}: validation messages: {err}")
    return err


# --- a Unix socket ---------------------------------------------------------
sock_path = os.path.join(tmp, "head.sock")
proc = start(["--control", "unix:" + sock_path])
wait_for(sock_path)
if stat.S_IMODE(os.stat(sock_path).st_mode) != 0o600:
    fail(f"the socket's mode is {oct(os.stat(sock_path).st_mode)}")
def connect(path):
    try:
        c = Client(socket.socket(socket.AF_UNIX))
        c.sock.connect(path)
        return c
    except OSError as e:
        proc.kill()  # never leave the viewer holding the test's pipes
        fail(f"cannot connect to {path}: {e}")


a = connect(sock_path)
b = connect(sock_path)

a.send({"id": 1, "op": "say", "text": "Hello there, the head speaks when it is asked to."})
b.send({"id": 1, "op": "emotion", "name": "joy", "intensity": 0.5})
events = a.until(1, ("finished",))
kinds = [e["event"] for e in events]
if kinds[0] != "ok" or "started" not in kinds or kinds[-1] != "finished":
    fail(f"a said a line: {kinds}")
words = [e["index"] for e in events if e["event"] == "word"]
if len(words) < 8 or words != sorted(words):
    fail(f"word events {words}")
times = [e["time"] for e in events if e["event"] == "word"]
if times != sorted(times) or times[-1] < 1.0:
    fail(f"word times {times}")
if [e["event"] for e in b.until(1, ("ok", "error"))] != ["ok"]:
    fail("b's emotion was not answered ok")

# Bad messages: each an error with its id (null where it had none), the connection still usable.
a.send('{"id": 2, "op": "dance"}')
a.send("this is not json")
a.send({"id": "x-3", "op": "say"})
a.send({"id": 4, "op": "say", "text": "Hi", "rate": 9000})
a.send({"id": 5, "op": "say", "text": "Hi", "emotion": "glee"})
a.send('{"id": 6, "op": "say", "text": "' + "a" * 70000 + '"}')
a.send([1, 2])
expect = [(2, "unknown op \"dance\""), (None, "not JSON"), ("x-3", "say: \"text\" is missing"),
          (4, "say: \"rate\" must lie in 80..450"), (5, "unknown emotion"), (None, "a line over 65536 bytes"),
          (None, "a message is a JSON object")]
for mid, reason in expect:
    e = a.event()
    if e["event"] != "error" or e["id"] != mid or reason not in e["reason"]:
        fail(f"expected an error for {mid} with '{reason}', got {e}")
a.send({"id": 7, "op": "say_audio", "path": os.path.join(tmp, "missing.wav")})
events = a.until(7, ("error", "finished"))
if events[0]["event"] != "ok" or events[-1]["event"] != "error" or "missing.wav: no such file" not in events[-1]["reason"]:
    fail(f"a missing recording: {events}")

# stop interrupts a long line; a line said with "interrupt" replaces what speaks.
a.send({"id": 8, "op": "say", "text": "This is a long line that will not be allowed to finish, because it is stopped."})
events = a.until(8, ("started",))
a.send({"id": 9, "op": "stop"})
events = a.until(8, ("interrupted", "finished"))
if events[-1]["event"] != "interrupted" or not any(e["event"] == "ok" and e["id"] == 9 for e in events):
    fail(f"stop: {events}")
a.send({"id": 10, "op": "say", "text": "First, a line that is cut short by the next one here."})
a.until(10, ("started",))
a.send({"id": 11, "op": "say", "text": "Second.", "mode": "interrupt"})
events = a.until(11, ("finished",))
if not any(e["event"] == "interrupted" and e["id"] == 10 for e in events):
    fail(f"mode interrupt: {events}")

# A stream: pieces 200 ms apart, as a chatbot's tokens, are one line: an ok each, one started, the
# words in order, viseme events asked for, one finished.
a.send({"id": 20, "op": "say", "stream": True, "text": "Well, I think", "visemes": True})
pieces = [" that the answer", " is forty-two.", " It always", " was, and it", " will be."]
for piece in pieces:
    time.sleep(0.2)
    a.send({"id": 20, "op": "say", "stream": True, "text": piece})
a.send({"id": 20, "op": "say", "stream": True, "end": True})
events = [e for e in a.until(20, ("finished", "error", "interrupted")) if e.get("id") == 20]
kinds = [e["event"] for e in events]
if kinds.count("ok") != len(pieces) + 2 or kinds.count("started") != 1 or kinds[-1] != "finished":
    fail(f"a stream: {kinds}")
words = [e["index"] for e in events if e["event"] == "word"]
if len(words) < 12 or words != list(range(len(words))):
    fail(f"a stream's words: {words}")
visemes = [e for e in events if e["event"] == "viseme"]
if len(visemes) < 15 or not all(isinstance(e["name"], str) and 0 <= e["viseme"] <= 14 for e in visemes):
    fail(f"a stream's visemes: {visemes[:5]}")
stream_words = len(words)
# A stream stopped in the middle is interrupted, once.
a.send({"id": 21, "op": "say", "stream": True, "text": "This stream is cut, and"})
a.until(21, ("started",))
a.send({"id": 22, "op": "stop"})
a.send({"id": 21, "op": "say", "stream": True, "text": " this is a new line."})  # the old one is gone
events = a.until(21, ("interrupted",))
a.send({"id": 21, "op": "say", "stream": True, "end": True})
events = [e for e in a.until(21, ("finished",)) if e.get("id") == 21]
if [e["event"] for e in events].count("started") != 1:
    fail(f"a stream after stop: {events}")

# Gaze and FAP frames: ok; a FAP message's frames finish; bad frames are errors naming the message.
for mid, look in ((30, {"yaw": 25, "pitch": 5}), (31, {"camera": True}), (32, {"free": True})):
    a.send(dict({"id": mid, "op": "look"}, **look))
    if a.event() != {"event": "ok", "id": mid}:
        fail(f"look {look}")
mask = " ".join("1" if i == 2 else "0" for i in range(68))
frames = "".join(f"{mask}\n{i} {300 + 40 * i}\n" for i in range(10))
a.send({"id": 33, "op": "fap", "frames": frames})
events = a.until(33, ("finished", "error"))
if [e["event"] for e in events] != ["ok", "finished"]:
    fail(f"fap frames: {events}")
a.send({"id": 34, "op": "fap", "frames": "1 0 1"})
e = a.event()
if e["event"] != "error" or e["id"] != 34 or "pairs of lines" not in e["reason"]:
    fail(f"bad fap frames: {e}")

# Sound inside the message: a WAV, base64 (lip-synced to its loudness: a German voice, no transcript).
buf = io.BytesIO()
with wave.open(buf, "wb") as w:
    w.setnchannels(1)
    w.setsampwidth(2)
    w.setframerate(16000)
    w.writeframes(b"".join(int(8000 * math.sin(i * 0.07) * (0.5 + 0.5 * math.sin(i / 900))).to_bytes(
        2, "little", signed=True) for i in range(12000)))
a.send({"id": 35, "op": "say_audio", "data": base64.b64encode(buf.getvalue()).decode(), "voice": "de"})
events = a.until(35, ("finished", "error"))
if [e["event"] for e in events if e.get("id") == 35] != ["ok", "started", "finished"]:
    fail(f"sound in the message: {events}")
a.send({"id": 36, "op": "say_audio", "data": base64.b64encode(b"not a sound at all").decode()})
events = a.until(36, ("finished", "error"))
if events[-1]["event"] != "error" or "sound-" not in events[-1]["reason"]:
    fail(f"bad sound in the message: {events}")

# A flood: 400 messages at once; some are refused as too many, every one is answered, and after
# a second the channel answers again.
for k in range(400):
    b.send({"id": 100 + k, "op": "camera", "yaw": k % 90, "pitch": 0})
answers = {}
while len(answers) < 400:
    e = b.event()
    answers[e["id"]] = e
refused = sum(1 for e in answers.values() if e["event"] == "error" and "too many messages" in e["reason"])
if not 0 < refused < 400:
    fail(f"the flood: {refused} of 400 refused")
time.sleep(1.0)
b.send({"id": 600, "op": "camera", "yaw": 0, "pitch": 0})
if b.event() != {"event": "ok", "id": 600}:
    fail("the channel did not recover from the flood")
b.sock.close()  # a client leaving stops nothing else
a.send('{"id": 12, "op": "sto')  # ... nor does a line left half-written by one that leaves
c = Client(socket.socket(socket.AF_UNIX))
c.sock.connect(sock_path)
c.send({"id": 1, "op": "quit"})
if c.event() != {"event": "ok", "id": 1}:
    fail("quit was not answered")
a.sock.close()
err = finish(proc, "unix")
if os.path.exists(sock_path):
    fail("the socket was left behind")
print(f"unix: a line, a stream of {stream_words} words in {len(pieces) + 2} pieces, look, FAP frames, sound "
      f"in a message; {refused} of 400 flood messages refused")

# --- TCP: the token -----------------------------------------------------------
probe = socket.socket()
probe.bind(("127.0.0.1", 0))
port = probe.getsockname()[1]
probe.close()
token_file = os.path.join(tmp, "token")
proc = start(["--control", f"tcp:127.0.0.1:{port}", "--control-token", token_file])
wait_for(token_file)
if stat.S_IMODE(os.stat(token_file).st_mode) != 0o600:
    fail(f"the token file's mode is {oct(os.stat(token_file).st_mode)}")
token = open(token_file).read().strip()
if len(token) < 32:
    fail(f"a short token: {token}")
for _ in range(100):
    try:
        t = Client(socket.create_connection(("127.0.0.1", port)))
        break
    except OSError:
        time.sleep(0.1)
t.send({"id": 1, "op": "say", "text": "Not yet."})
e = t.event()
if e["event"] != "error" or "authenticate first" not in e["reason"]:
    fail(f"a message before auth: {e}")
t.send({"id": 2, "op": "auth", "token": "0" * 32})
e = t.event()
if e != {"event": "error", "id": 2, "reason": "auth: wrong token"}:
    fail(f"a wrong token: {e}")
t.send({"id": 3, "op": "auth", "token": token})
if t.event() != {"event": "ok", "id": 3}:
    fail("the right token was refused")
t.send({"id": 4, "op": "say", "text": "Now I may speak."})
if [e["event"] for e in t.until(4, ("finished",))][0] != "ok":
    fail("say after auth")
t.send({"id": 5, "op": "quit"})
t.until(5, ("ok",))
finish(proc, "tcp")
bad = subprocess.run([viewer, "--head", head, "--control", f"tcp:0.0.0.0:{port}"], env=env, capture_output=True,
                     text=True, timeout=60)
if bad.returncode == 0 or "listens only on a loopback address" not in bad.stderr:
    fail(f"a remote address without --allow-remote: {bad.stderr}")
print("tcp: the token refused and accepted; a remote bind refused")

# --- standard input -----------------------------------------------------------
proc = start(["--control", "stdin"], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
proc.stdin.write(json.dumps({"id": "s1", "op": "say", "text": "From standard input."}) + "\n")
proc.stdin.flush()
seen = []
for line in proc.stdout:
    seen.append(json.loads(line))
    if seen[-1]["event"] == "finished":
        break
proc.stdin.write('{"id": "s2", "op": "quit"}\n')
proc.stdin.close()
rest = [json.loads(line) for line in proc.stdout]
finish(proc, "stdin")
if [e["event"] for e in seen][0] != "ok" or seen[-1] != {"event": "finished", "id": "s1"}:
    fail(f"stdin: {seen}")
if rest != [{"event": "ok", "id": "s2"}]:
    fail(f"stdin after quit: {rest}")
print("stdin: a line said, quit answered; the closing summary went to stderr")
print("ok")
