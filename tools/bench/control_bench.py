#!/usr/bin/env python3
"""The control channel's numbers (docs/control.md), each from its own viewer
run under Xvfb with validation off (a bench measures the program, not the
layers): say -> first sound and first frame (50 lines, espeak-ng), the
silence inserted in lines streamed in pieces 200 ms apart, stop -> the first
frame without the line, and a load of 16 clients x 10 messages a second
(messages lost, reordered or unmatched; frame rate and memory over the run).

  control_bench.py VIEWER HEAD OUT.json [--load-minutes M] [--lines N]   (under Xvfb where there is no DISPLAY)
"""
import argparse
import json
import os
import random
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time

ap = argparse.ArgumentParser()
ap.add_argument("viewer")
ap.add_argument("head")
ap.add_argument("out")
ap.add_argument("--load-minutes", type=float, default=10.0)
ap.add_argument("--lines", type=int, default=50)
args = ap.parse_args()
args.display = [] if os.environ.get("DISPLAY") else ["xvfb-run", "-a", "-s", "-screen 0 640x480x24"]
tmp = tempfile.mkdtemp(prefix="facestyler_control_bench_")
env = dict(os.environ, SDL_AUDIODRIVER=os.environ.get("SDL_AUDIODRIVER", "dummy"), XDG_RUNTIME_DIR=tmp)

SENTENCES = [
    "The museum opens at nine.", "Turn left at the second door.", "Your order is on its way.",
    "It will rain later today.", "Please take a seat and wait.", "The next train leaves at noon.",
    "I can help you with that.", "Let me check the schedule.", "That is a very good question.",
    "The library is on the third floor.", "Welcome back, it is good to see you.", "Here is what I found.",
]
STREAM = ("Well, I think the answer depends on what you need. If you want speed, take the train; it is quick "
          "and it runs every ten minutes. If you would rather see the city, walk along the river, past the old "
          "bridge, and you will be there in half an hour.")


def percentile(v, p):
    v = sorted(v)
    return v[min(len(v) - 1, int(round(p / 100.0 * (len(v) - 1))))] if v else None


class Client:
    def __init__(self, path):
        self.sock = socket.socket(socket.AF_UNIX)
        self.sock.connect(path)
        self.sock.settimeout(120)
        self.buffer = b""
        self.lock = threading.Lock()

    def send(self, m):
        with self.lock:
            self.sock.sendall(json.dumps(m).encode() + b"\n")

    def event(self):
        while b"\n" not in self.buffer:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise RuntimeError("the viewer closed the connection")
            self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        return json.loads(line)

    def until(self, mid, kinds):
        while True:
            e = self.event()
            if e.get("id") == mid and e["event"] in kinds:
                return e


def viewer_pid(parent):
    # The viewer under xvfb-run: the descendant of `parent` named facestyler-view(er).
    for _ in range(100):
        children = {}
        for d in os.listdir("/proc"):
            if d.isdigit():
                try:
                    stat = open(f"/proc/{d}/stat").read()
                    name = stat[stat.index("(") + 1:stat.rindex(")")]
                    ppid = int(stat[stat.rindex(")") + 2:].split()[1])
                    children.setdefault(ppid, []).append((int(d), name))
                except (OSError, ValueError):
                    pass
        todo = [parent]
        while todo:
            p = todo.pop()
            for c, name in children.get(p, []):
                if name.startswith("facestyler-view"):
                    return c
                todo.append(c)
        time.sleep(0.1)
    return None


def rss_kib(pid):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def run(name, session):
    sock = os.path.join(tmp, name + ".sock")
    report = os.path.join(tmp, name + ".json")
    proc = subprocess.Popen(args.display + [args.viewer, "--head", args.head, "--width", "640", "--height", "480",
                                            "--control", "unix:" + sock, "--report-json", report],
                            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    for _ in range(600):
        if os.path.exists(sock):
            break
        time.sleep(0.1)
    else:
        sys.exit(f"{name}: the viewer never listened: {proc.stderr.read()}")
    time.sleep(1.0)  # the window up and drawing
    extra = session(sock, proc)
    c = Client(sock)
    c.send({"id": "quit", "op": "quit"})
    c.until("quit", ("ok",))
    proc.wait(timeout=120)
    if proc.returncode != 0:
        sys.exit(f"{name}: the viewer exited {proc.returncode}: {proc.stderr.read()}")
    r = json.load(open(report))
    r.update(extra or {})
    return r


def latency(sock, proc):
    c = Client(sock)
    for i in range(args.lines):
        c.send({"id": i, "op": "say", "text": SENTENCES[i % len(SENTENCES)], "voice": "en"})
        c.until(i, ("finished", "error"))
        time.sleep(0.3)


def streaming(sock, proc):
    c = Client(sock)
    words = STREAM.split(" ")
    chunks = [" ".join(words[i:i + 3]) + " " for i in range(0, len(words), 3)]  # ~15 tokens a second
    for s in range(10):
        for k, chunk in enumerate(chunks):
            c.send({"id": s, "op": "say", "stream": True, "text": chunk})
            time.sleep(0.2)
        c.send({"id": s, "op": "say", "stream": True, "end": True})
        c.until(s, ("finished", "error"))
        time.sleep(0.5)


def stopping(sock, proc):
    c = Client(sock)
    for i in range(20):
        c.send({"id": i, "op": "say", "text": STREAM})
        c.until(i, ("started",))
        time.sleep(0.3 + 0.05 * (i % 10))
        c.send({"id": f"stop{i}", "op": "stop"})
        c.until(i, ("interrupted", "finished"))
        time.sleep(0.3)


def load(sock, proc):
    pid = viewer_pid(proc.pid)
    seconds = args.load_minutes * 60.0
    clients = [Client(sock) for _ in range(16)]
    sent = [[] for _ in clients]
    answered = [[] for _ in clients]
    failures = []

    def reader(k):
        c = clients[k]
        try:
            while True:
                e = c.event()
                if e["event"] in ("ok", "error"):
                    answered[k].append(e["id"])
                    if e["id"] == "last":
                        return
        except Exception as x:  # noqa: BLE001 - reported below
            failures.append(f"client {k}: {x}")

    def writer(k):
        rnd = random.Random(k)
        c = clients[k]
        start = time.monotonic()
        n = 0
        while time.monotonic() - start < seconds:
            r = rnd.random()
            if r < 0.70:
                m = {"op": "look", "yaw": rnd.uniform(-30, 30), "pitch": rnd.uniform(-10, 10)}
            elif r < 0.90:
                m = {"op": "camera", "yaw": rnd.uniform(-40, 40), "pitch": rnd.uniform(-10, 20)}
            elif r < 0.98:
                m = {"op": "emotion", "name": rnd.choice(["joy", "surprise", "sadness"]), "intensity": 0.5}
            else:
                m = {"op": "say", "text": rnd.choice(SENTENCES), "mode": "interrupt"}
            m["id"] = n
            sent[k].append(n)
            c.send(m)
            n += 1
            time.sleep(max(0.0, start + n * 0.1 - time.monotonic()))  # 10 a second
        sent[k].append("last")
        c.send({"id": "last", "op": "look", "free": True})

    readers = [threading.Thread(target=reader, args=(k,)) for k in range(16)]
    writers = [threading.Thread(target=writer, args=(k,)) for k in range(16)]
    for t in readers + writers:
        t.start()
    rss = []
    t0 = time.monotonic()
    while any(t.is_alive() for t in writers):
        rss.append((round(time.monotonic() - t0), rss_kib(pid) if pid else 0))
        time.sleep(10.0)
    for t in writers + readers:
        t.join(timeout=120)
    lost = sum(len(s) - len(a) for s, a in zip(sent, answered))
    reordered = sum(1 for s, a in zip(sent, answered) if a != s[:len(a)])
    return {"load": {"clients": 16, "seconds": seconds, "messages": sum(len(s) for s in sent), "lost": lost,
                     "clients_reordered": reordered, "failures": failures, "rss_kib": rss}}


results = {}
results["latency"] = run("latency", latency)
results["streaming"] = run("streaming", streaming)
results["stop"] = run("stop", stopping)
if args.load_minutes > 0:
    results["load"] = run("load", load)

lat = results["latency"]["control"]
frame = 1.0 / statistics.median([f for f in results["stop"]["frames_per_second"][1:-1] if f > 0])
summary = {
    "device": results["latency"]["device"],
    "say_to_sound_ms": {"median": 1e3 * statistics.median(lat["say_to_sound_s"]),
                        "p95": 1e3 * percentile(lat["say_to_sound_s"], 95), "lines": len(lat["say_to_sound_s"])},
    "say_to_screen_ms": {"median": 1e3 * statistics.median(lat["say_to_screen_s"]),
                         "p95": 1e3 * percentile(lat["say_to_screen_s"], 95)},
    "stream_silence_inserted_ms": {"total": 1e3 * results["streaming"]["silence_inserted_s"],
                                   "longest": 1e3 * results["streaming"]["longest_silence_s"],
                                   "pieces_joined": results["streaming"]["pieces_joined"]},
    "stop_to_screen_ms": {"median": 1e3 * statistics.median(results["stop"]["control"]["stop_to_screen_s"]),
                          "max": 1e3 * max(results["stop"]["control"]["stop_to_screen_s"]),
                          "frame_ms": 1e3 * frame,
                          "frames_max": max(results["stop"]["control"]["stop_frames"])},
    "stop_to_silence_ms": {"median": 1e3 * statistics.median(results["stop"]["control"]["stop_to_silence_s"]),
                           "max": 1e3 * max(results["stop"]["control"]["stop_to_silence_s"])},
}
if "load" in results:
    L = results["load"]["load"]
    fps = results["load"]["frames_per_second"][2:-2]
    rss = [r for t, r in L["rss_kib"] if t >= 60] or [r for t, r in L["rss_kib"]]
    summary["load"] = {"messages": L["messages"], "lost": L["lost"], "clients_reordered": L["clients_reordered"],
                       "failures": L["failures"], "fps_min": min(fps) if fps else None,
                       "fps_median": statistics.median(fps) if fps else None,
                       "rss_first_mib": rss[0] / 1024 if rss else None, "rss_last_mib": rss[-1] / 1024 if rss else None,
                       "rss_max_mib": max(rss) / 1024 if rss else None, "minutes": L["seconds"] / 60}
results["summary"] = summary
tmp_out = args.out + ".tmp"
with open(tmp_out, "w") as f:
    json.dump(results, f, indent=1)
os.replace(tmp_out, args.out)
print(json.dumps(summary, indent=1))
