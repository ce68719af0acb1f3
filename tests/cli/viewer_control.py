#!/usr/bin/env python3
"""facestyler-viewer --control: other programs drive the head (docs/control.md).

Under Xvfb, with validation on: on a Unix socket (mode 0600) a client says a
line (ok, started, words in order, finished), bad messages are error events
with their ids and the connection stays usable, a second client at once gets
its own replies, stop interrupts a line, a flood is refused in part and the
channel works after it; over TCP a wrong token is refused and the right one
accepted; on standard input the same protocol; quit ends the viewer cleanly.

  viewer_control.py VIEWER HEAD
"""
import json
import os
import socket
import stat
import subprocess
import sys
import tempfile
import time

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
    return subprocess.Popen(["xvfb-run", "-a", viewer, "--validate", "--head", head, "--width", "320", "--height",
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
a = Client(socket.socket(socket.AF_UNIX))
a.sock.connect(sock_path)
b = Client(socket.socket(socket.AF_UNIX))
b.sock.connect(sock_path)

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
print(f"unix: {len(words)} words, {refused} of 400 flood messages refused")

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
