#!/usr/bin/env python3
# Writes assets/audio/click_120bpm.wav (see assets/audio/README.md): a click
# on every beat at 120 bpm over a soft pad, 8 s, 22.05 kHz mono, 16-bit.
import math
import struct
import sys
import wave

rate, seconds, bpm = 22050, 8.0, 120.0
notes = [440.0, 330.0, 392.0, 330.0]
frames = bytearray()
for i in range(int(rate * seconds)):
    t = i / rate
    beat = t * bpm / 60.0
    k = int(beat)
    since = (beat - k) * 60.0 / bpm
    f = notes[k % 4] * (2 if k % 4 == 0 else 1)
    click = math.exp(-since * 30.0) * math.sin(2 * math.pi * f * t) * (0.9 if k % 4 == 0 else 0.5)
    pad = 0.12 * math.sin(2 * math.pi * 110.0 * t) * (0.5 + 0.5 * math.sin(2 * math.pi * 0.25 * t))
    frames += struct.pack('<h', int(max(-1.0, min(1.0, click + pad)) * 32000))
out = sys.argv[1] if len(sys.argv) > 1 else 'assets/audio/click_120bpm.wav'
with wave.open(out, 'wb') as w:
    w.setnchannels(1)
    w.setsampwidth(2)
    w.setframerate(rate)
    w.writeframes(bytes(frames))
