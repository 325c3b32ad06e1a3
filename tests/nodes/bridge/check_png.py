#!/usr/bin/python3
"""Checks that a screenshot rendered: a PNG of reasonable size that is not blank.
Usage: check_png.py <file.png>. Prints the measured figures."""
import sys

from PIL import Image

path = sys.argv[1]
with open(path, "rb") as f:
    data = f.read()
if not data.startswith(b"\x89PNG\r\n\x1a\n"):
    sys.exit("FAIL: %s is not a PNG" % path)
img = Image.open(path).convert("RGB")
w, h = img.size
small = img.resize((w // 4, h // 4))
colours = len(set(small.getdata()))
hist = img.convert("L").histogram()
dominant = max(hist) / float(w * h)
print("png %s: %d bytes, %dx%d, %d distinct colours (1/4 scale), dominant grey level covers %.0f%%"
      % (path, len(data), w, h, colours, 100 * dominant))
if len(data) < 20000 or w < 640 or h < 480:
    sys.exit("FAIL: screenshot too small")
if colours < 50 or dominant > 0.95:
    sys.exit("FAIL: screenshot is (nearly) blank")
print("OK")
