#!/usr/bin/python3
"""The viewer in a real (virtual) X window: 300 frames of a FAP file on the
demo head over its environment photo, resized every 40 frames, validation on
(any message makes it exit non-zero), and the screenshot it saves at frame 250
checked: the window's size then (640x480, after the resize at frame 239), the
Grace Hopper photograph blurred behind (its corners are the photo's, not the
clear colour), and a head in the middle (skin, unlike the background). Its
pixels are not compared with a golden image: the FAP file plays on the wall
clock and the frame-rate counter is drawn, so frame 250 differs run to run.

  viewer_screenshot.py VIEWER HEAD XFACE_DIR
"""
import os
import subprocess
import sys
import tempfile

from PIL import Image, ImageStat

# A virtual X display of its own (Xvfb picks a free number; tests may run at once).
XVFB_RUN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "xvfb_run.sh")

viewer, head, xface = sys.argv[1:4]
photo = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg"
work = tempfile.mkdtemp(prefix="facestyler_viewer_shot_")
r = subprocess.run([XVFB_RUN, viewer, "--validate", "--frames", "300", "--resize-every", "40",
                    "--screenshot-frame", "250", "--width", "640", "--height", "480", "--head", head,
                    "--fap", os.path.join(xface, "joy.fap"), "--environment", photo],
                   cwd=work, capture_output=True, text=True, timeout=240)
if r.returncode != 0:
    sys.exit(f"FAIL: the viewer exited {r.returncode}: {r.stderr}")
shot = os.path.join(work, "facestyler_screenshot_250.png")
if not os.path.exists(shot):
    sys.exit(f"FAIL: no screenshot: {os.listdir(work)} {r.stdout}")
im = Image.open(shot).convert("RGB")
if im.size != (640, 480):
    sys.exit(f"FAIL: the screenshot is {im.size}, the window 640x480 at frame 250")
clear = (41, 46, 56)  # kSceneBackground (0.16, 0.18, 0.22) in sRGB, about


def mean(box):
    return ImageStat.Stat(im.crop(box)).mean


def far(c, d, limit):
    return sum(abs(a - b) for a, b in zip(c, d)) > limit


corners = [mean((x, y, x + 60, y + 60)) for x, y in ((0, 420), (580, 420), (580, 60))]
if not all(far(c, clear, 30) for c in corners):
    sys.exit(f"FAIL: the corners {corners} look like the clear colour, not the photo behind")
middle = mean((280, 180, 360, 260))
if not (middle[0] > middle[2] + 15 and far(middle, corners[0], 40)):
    sys.exit(f"FAIL: no head in the middle: {middle} (corners {corners})")
print(f"ok: 640x480 at frame 250, corners {[[round(v) for v in c] for c in corners]}, "
      f"middle {[round(v) for v in middle]}")
