#!/usr/bin/env python3
"""A small client for the control channel of facestyler-viewer and facestyler serve (docs/control.md).

  tools/control_client.py unix:/tmp/head.sock say "Hello there."
  tools/control_client.py tcp:127.0.0.1:7070 --token-file F say "Hello" stop quit
  echo '{"id": 1, "op": "say", "text": "Hi"}' | tools/control_client.py unix:/tmp/head.sock -

Each word after the address is a message: `say TEXT`, `stream TEXT` (the text sent three
words at a time, 200 ms apart, as a chatbot streams its answer), `say_audio PATH`, `stop`,
`emotion NAME[:INTENSITY]`, `look YAW PITCH`, `look camera`, `look free`, `fap FILE`,
`camera YAW PITCH`, `quit`; `-` sends the JSON lines read from standard input as they are.
Every event is printed as it comes; a `say` (or `stream`, or `fap`) waits for its line to
finish (or be interrupted, or fail) before the next message is sent.
"""
import argparse
import json
import os
import socket
import sys
import time


def connect(address):
    if address.startswith("unix:"):
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.connect(address[5:])
        return s
    if address.startswith("tcp:"):
        host, _, port = address[4:].rpartition(":")
        return socket.create_connection((host.strip("[]"), int(port)))
    sys.exit(f"control_client: {address}: give unix:PATH or tcp:HOST:PORT")


def messages(words):
    it = iter(words)
    for op in it:
        if op == "say":
            yield {"op": "say", "text": next(it)}
        elif op == "say_audio":
            yield {"op": "say_audio", "path": next(it)}
        elif op == "emotion":
            name, _, level = next(it).partition(":")
            yield {"op": "emotion", "name": name, "intensity": float(level or 1)}
        elif op == "stream":
            words = next(it).split(" ")
            pieces = [" ".join(words[i:i + 3]) + " " for i in range(0, len(words), 3)]
            yield [{"op": "say", "stream": True, "text": p} for p in pieces] + [
                {"op": "say", "stream": True, "end": True}]
        elif op == "look":
            where = next(it)
            if where in ("camera", "free"):
                yield {"op": "look", where: True}
            else:
                yield {"op": "look", "yaw": float(where), "pitch": float(next(it))}
        elif op == "fap":
            with open(next(it), encoding="utf-8") as f:
                yield {"op": "fap", "frames": f.read()}
        elif op == "camera":
            yield {"op": "camera", "yaw": float(next(it)), "pitch": float(next(it))}
        elif op in ("stop", "quit"):
            yield {"op": op}
        elif op == "-":
            for line in sys.stdin:
                if line.strip():
                    yield json.loads(line)
        else:
            sys.exit(f"control_client: unknown message '{op}'")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("address")
    parser.add_argument("--token-file", help="TCP: the token's file (default: the viewer's, by port)")
    parser.add_argument("words", nargs="*")
    a = parser.parse_args()
    s = connect(a.address)
    stream = s.makefile("rw", encoding="utf-8", newline="\n")
    next_id = 1

    def send(message):
        nonlocal next_id
        message.setdefault("id", next_id)
        next_id += 1
        stream.write(json.dumps(message) + "\n")
        stream.flush()
        return message["id"]

    def wait(mid, until):
        for line in stream:
            print(line.rstrip("\n"), flush=True)
            event = json.loads(line)
            if event.get("id") == mid and event.get("event") in until:
                return event
        sys.exit("control_client: the viewer closed the connection")

    if a.address.startswith("tcp:"):
        path = a.token_file or os.path.join(os.environ.get("XDG_RUNTIME_DIR") or "/tmp",
                                            f"facestyler-control-{a.address.rpartition(':')[2]}.token")
        with open(path, encoding="utf-8") as f:
            if wait(send({"op": "auth", "token": f.read().strip()}), ("ok", "error"))["event"] == "error":
                sys.exit(1)
    for m in messages(a.words):
        if isinstance(m, list):  # a stream's pieces, one id
            mid = next_id
            for piece in m:
                piece["id"] = mid
                send(piece)
                time.sleep(0.2)
            next_id = mid + 1
            wait(mid, ("finished", "interrupted", "error"))
            continue
        mid = send(m)
        answer = wait(mid, ("ok", "error"))
        if answer["event"] == "ok" and m["op"] in ("say", "say_audio", "fap"):
            wait(mid, ("finished", "interrupted", "error"))


if __name__ == "__main__":
    main()
