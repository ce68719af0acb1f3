#!/usr/bin/env python3
"""A small client for the viewer's control channel (docs/control.md).

  tools/control_client.py unix:/tmp/head.sock say "Hello there."
  tools/control_client.py tcp:127.0.0.1:7070 --token-file F say "Hello" stop quit
  echo '{"id": 1, "op": "say", "text": "Hi"}' | tools/control_client.py unix:/tmp/head.sock -

Each word after the address is a message: `say TEXT`, `say_audio PATH [TRANSCRIPT]`,
`stop`, `emotion NAME[:INTENSITY]`, `camera YAW PITCH`, `quit`; `-` sends the JSON lines
read from standard input as they are. Every event is printed as it comes; a `say` waits
for its line to finish (or be interrupted, or fail) before the next message is sent.
"""
import argparse
import json
import os
import socket
import sys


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
        mid = send(m)
        answer = wait(mid, ("ok", "error"))
        if answer["event"] == "ok" and m["op"] in ("say", "say_audio"):
            wait(mid, ("finished", "interrupted", "error"))


if __name__ == "__main__":
    main()
