#!/usr/bin/env python3
"""A campaign of malformed inputs, each run as a user would: every run exits 1
with one line on stderr (no note before the error, no crash, no hang), and that
line names the file at fault; a file missing from a project is traced to the
project line that named it. Kinds: feature points reached through a project
(missing, coincident, mirrored, upside down, not numbers), projects, photos
(corrupt, empty, huge, not images, no face), masks, FAP files, a head's files,
recordings, batch files; and the editor opening a project whose points are bad.

Usage: error_campaign.py FACESTYLER [EDITOR]"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

# A virtual X display of its own (Xvfb picks a free number; tests may run at once).
XVFB_RUN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "xvfb_run.sh")

tool = sys.argv[1]
editor = sys.argv[2] if len(sys.argv) > 2 else None
PHOTO = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg"
T = tempfile.mkdtemp(prefix="facestyler-errors.")
env = dict(os.environ)


def run(args, timeout=120):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout, env=env, cwd=T)


def png(path, w, h, rgb=(200, 200, 200), ihdr=None):
    raw = b"".join(b"\0" + bytes(rgb) * w for _ in range(min(h, 64)))
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    head = ihdr or struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", head) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def write(path, data):
    with open(os.path.join(T, path), "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)
    return os.path.join(T, path)


# A project and a head to break, made once.
p = run([tool, "init", PHOTO, "-o", f"{T}/p/p.fsp"])
assert p.returncode == 0, p.stderr
b = run([tool, "bake", f"{T}/p/p.fsp", "-o", f"{T}/head", "--size", "256", "--hair-size", "128", "--no-preview"])
assert b.returncode == 0, b.stderr
fsp = open(f"{T}/p/p.fsp").read()
fdp = open(f"{T}/p/p.fdp").read().split("\n")
fap = run([tool, "say", "Hello there.", "--fap", f"{T}/ok.fap"])
assert fap.returncode == 0, fap.stderr


def project(name, fdp_lines=None, fsp_text=None):
    """p/NAME.fsp (and p/NAME.fdp from fdp_lines), the rest as init wrote it."""
    text = fsp_text if fsp_text is not None else fsp.replace('fdp = "p.fdp"', f'fdp = "{name}.fdp"')
    with open(f"{T}/p/{name}.fsp", "w") as f:
        f.write(text)
    if fdp_lines is not None:
        with open(f"{T}/p/{name}.fdp", "w") as f:
            f.write("\n".join(fdp_lines))
    return f"{T}/p/{name}.fsp"


def points(change):
    out = []
    for line in fdp:
        parts = line.split()
        if parts and parts[0][0].isdigit() and "." in parts[0]:
            parts = change(parts)
            if parts is None:
                continue
            line = " ".join(parts)
        out.append(line)
    return out


def fsp_line_of(key):
    for i, line in enumerate(fsp.split("\n"), 1):
        if line.strip().startswith(key + " ="):
            return i
    raise KeyError(key)


cases = []  # (what, argv, [substrings the one line must hold])


def bake(name, path, must):
    cases.append((name, [tool, "bake", path, "-o", f"{T}/out_{len(cases)}", "--size", "128"], must))


# Feature points through a project (bake): the FDP file named, with the point's line where there is one.
first = next(l.split()[0] for l in fdp if l[:1].isdigit())
bake("points missing", project("miss", points(lambda q: None if q[0] == first else q)), ["miss.fdp", "missing"])
coords = {l.split()[0]: l.split()[1:4] for l in fdp if l[:1].isdigit()}
bake("points coincident", project("coin", points(lambda q: [q[0]] + coords["2.2"] + q[4:] if q[0] == "2.3" else q)),
     ["coin.fdp", "same position"])
bake("points mirrored", project("mirr", points(lambda q: [q[0], str(-float(q[1]))] + q[2:])), ["mirr.fdp"])
bake("points upside down", project("upsd", points(lambda q: [q[0], q[1], str(3.0 - float(q[2]))] + q[3:])),
     ["upsd.fdp"])
bake("point not a number", project("nan", points(lambda q: [q[0], "x1"] + q[2:] if q[0] == "2.2" else q)),
     ["nan.fdp:"])
bake("point infinite", project("inf", points(lambda q: [q[0], "1e999"] + q[2:] if q[0] == "2.2" else q)), ["inf.fdp:"])
bake("FDP file empty", project("empty", [""]), ["empty.fdp"])
bake("FDP file binary", project("bin", None), ["bin.fdp"])
write("p/bin.fdp", bytes(range(256)) * 8)
bake("FDP header only", project("hdr", ["FDP 1.0"]), ["hdr.fdp"])

# Projects: files they name that are missing, traced to the project's line.
for key, missing in (("image", "nowhere.jpg"), ("fdp", "nowhere.fdp"), ("mask", "nowhere_mask.png")):
    text = "\n".join((line.split("=")[0] + f'= "{missing}"') if line.strip().startswith(key + " =") else line
                     for line in fsp.split("\n"))
    bake(f"project names a missing {key}", project(f"lacks_{key}", fsp_text=text),
         [f"lacks_{key}.fsp:{fsp_line_of(key)}", missing])
bake("project syntax", project("syntax", fsp_text=fsp.replace("cameraPos = {", "cameraPos = ", 1)), ["syntax.fsp:"])
bake("project empty", project("void", fsp_text=""), ["void.fsp"])
bake("project binary", project("garbage", fsp_text=""), ["garbage.fsp"])
write("p/garbage.fsp", b"\x00\xff" * 500)
bake("project missing", f"{T}/p/absent.fsp", ["absent.fsp"])

# Photographs named by a project, and given to init.
write("p/trunc.jpg", open(PHOTO, "rb").read()[:2000])
write("p/zero.jpg", b"")
write("p/text.jpg", "this is not a JPEG\n")
png(f"{T}/p/huge.png", 1, 1, ihdr=struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0))
png(f"{T}/p/wall.png", 64, 64)
os.makedirs(f"{T}/p/folder.jpg", exist_ok=True)
for photo in ("trunc.jpg", "zero.jpg", "text.jpg", "huge.png"):
    text = "\n".join((line.split("=")[0] + f'= "{photo}"') if line.strip().startswith("image =") else line
                     for line in fsp.split("\n"))
    bake(f"project's photo {photo}", project("photo_" + photo.replace(".", "_"), fsp_text=text), [photo])
for photo in ("trunc.jpg", "zero.jpg", "text.jpg", "huge.png", "wall.png", "folder.jpg", "absent.jpg"):
    cases.append((f"init on {photo}", [tool, "init", f"{T}/p/{photo}", "-o", f"{T}/i/{photo}.fsp"], [photo]))
    cases.append((f"make on {photo}", [tool, "make", f"{T}/p/{photo}", "-o", f"{T}/m_{photo}"], [photo]))
# A mask that is not an image, or not the photograph's shape.
write("p/badmask.png", "not a PNG")
png(f"{T}/p/tinymask.png", 7, 3)
for mask in ("badmask.png", "tinymask.png"):
    text = "\n".join((line.split("=")[0] + f'= "{mask}"') if line.strip().startswith("mask =") else line
                     for line in fsp.split("\n"))
    bake(f"project's mask {mask}", project("mask_" + mask.replace(".", "_"), fsp_text=text), [mask])

# FAP files played, exported and said.
ok = open(f"{T}/ok.fap").read().split("\n")
mask68 = " ".join(["0", "0", "1"] + ["0"] * 65)
faps = {
    "header.fap": "not a header\n",
    "flags.fap": "2.1 t 25 1\n0 1 0\n0\n",
    "range.fap": f"2.1 t 25 1\n{mask68}\n0 1e300\n",
    "short.fap": f"2.1 t 25 2\n{mask68}\n0 10\n",
    "binary.fap": bytes(range(256)) * 4,
    "empty.fap": "",
    "frames.fap": "2.1 t 25 99999999999\n",
}
for name, data in faps.items():
    write(name, data)
    cases.append((f"play {name}", [tool, "play", f"{T}/{name}", "--head", f"{T}/head", "--frames", "1"], [name]))
    cases.append((f"export --fap {name}", [tool, "export", f"{T}/head", "-o", f"{T}/x.glb", "--fap", f"{T}/{name}"],
                  [name]))
cases.append(("play a missing FAP", [tool, "play", f"{T}/absent.fap", "--head", f"{T}/head"], ["absent.fap"]))

# A head's own files, broken one at a time (a copy of the head each).
def broken_head(name, file, data):
    d = f"{T}/heads/{name}"
    shutil.copytree(os.path.realpath(f"{T}/head/current"), d)
    target = os.path.join(d, file)
    if data is None:
        os.remove(target)
    else:
        write(os.path.relpath(target, T), data)
    return d


fdp_head = open(f"{T}/head/face.fdp").read().split("\n")
coincident = []
seen = None
for line in fdp_head:
    q = line.split()
    if q and q[0] == "2.2":
        seen = q[1:4]
    if q and q[0] == "2.3" and seen:
        line = " ".join([q[0]] + seen + q[4:])
    coincident.append(line)
for name, file, data, must in (
    ("no_fdp", "face.fdp", None, ["face.fdp"]),
    ("bad_fdp", "face.fdp", "FDP 1.0\n2.1 x y z\n", ["face.fdp:"]),
    ("coincident_fdp", "face.fdp", "\n".join(coincident), ["face.fdp", "same position"]),
    ("bad_hair", "hair.wrl", "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [ 1 2 ",
     ["hair.wrl"]),
    ("bad_light", "lighting.txt", "facestyler-lighting 1\nview front delit samples x\n", ["lighting.txt"]),
    ("bad_albedo", "albedo.png", "not a PNG", ["albedo.png"]),
):
    h = broken_head(name, file, data)
    cases.append((f"play on a head with {name}", [tool, "play", f"{T}/ok.fap", "--head", h, "--frames", "1"], must))
# A note the FAP reader gives (a 69-flag file) is not said before a later error.
write("note.fap", "2.1 t 25 1\n" + mask68 + " 0\n0 100\n")
cases.append(("a FAP note, then a head with no face.fdp",
              [tool, "play", f"{T}/note.fap", "--head", f"{T}/heads/no_fdp", "--frames", "1"], ["face.fdp"]))

# Recordings and batch files.
write("noise.wav", b"RIFF\x10\x00\x00\x00WAVEfmt " + b"\x01" * 20)
cases.append(("say --audio a broken WAV", [tool, "say", "Hello.", "--audio", f"{T}/noise.wav", "--fap", f"{T}/o.fap"],
              ["noise.wav"]))
write("jobs.jsonl", '{"name": "a", "kind": "head", "photos": ["nowhere.jpg"]}\n{"name": \n')
cases.append(("batch file malformed", [tool, "batch", f"{T}/jobs.jsonl", "-o", f"{T}/batch"], ["jobs.jsonl:2"]))
write("jobs2.jsonl", '{"name": "a", "kind": "head", "photos": ["nowhere.jpg"]}\n')
cases.append(("batch names a missing photo", [tool, "batch", f"{T}/jobs2.jsonl", "-o", f"{T}/batch2"],
              ["jobs2.jsonl:1", "nowhere.jpg"]))

short = []
for what, argv, must in cases:
    try:
        r = run(argv)
    except subprocess.TimeoutExpired:
        short.append(f"{what}: hung (killed after 120 s)")
        continue
    lines = [l for l in r.stderr.split("\n") if l.strip()]
    problem = None
    # One message: its first line, and (a batch file's list of problems) lines indented under it.
    if r.returncode != 1:
        problem = f"exit code {r.returncode}" + (" (a crash)" if r.returncode < 0 or r.returncode > 128 else "")
    elif not lines or not lines[0].startswith("facestyler: ") or "note:" in lines[0]:
        problem = "the error is not the first line on stderr"
    elif any(not l.startswith("  ") for l in lines[1:]):
        problem = f"{len(lines)} lines on stderr (a note or a second message)"
    else:
        missing = [m for m in must if m not in "\n".join(lines)]
        if missing:
            problem = f"does not name {', '.join(missing)}"
    print(("FAIL " if problem else "ok   ") + f"{what}: " + (lines[-1] if lines else "(nothing on stderr)")
          + (f"  <- {problem}" if problem else ""))
    if problem:
        short.append(f"{what}: {problem}: {r.stderr.strip()[:400]}")

# The editor: a project whose points are bad says so naming its FDP file (in its status line).
editor_cases = 0
if editor and shutil.which("Xvfb"):
    for name, must in (("miss", "miss.fdp"), ("coin", "coin.fdp")):
        r = subprocess.run([XVFB_RUN, editor, f"{T}/p/{name}.fsp", "--frames", "3"], capture_output=True,
                           text=True, timeout=180, env=env)
        status = [l for l in (r.stdout + r.stderr).split("\n") if "feature points" in l]
        ok = bool(status) and all(must in l for l in status)
        print(("ok   " if ok else "FAIL ") + f"editor on {name}.fsp: " + (status[0] if status else "(no status)"))
        if not ok:
            short.append(f"editor on {name}.fsp: the feature-point message does not name {must}: {status}")
        editor_cases += 1

shutil.rmtree(T, ignore_errors=True)
print(f"{len(cases) + editor_cases} malformed inputs, {len(short)} messages fall short")
for s in short:
    print("  " + s)
sys.exit(1 if short else 0)
