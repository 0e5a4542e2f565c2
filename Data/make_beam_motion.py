# SPDX-License-Identifier: GPL-3.0-or-later
"""Write Data/beam-motion.csv: 10 particles along Data/beam.vtu's axis (ids 100..109, at
x = 0.5, 1.5, ..., 9.5) over 25 frames (25 fps): the beam bends up by 1.5 at its free end
(x = 10) and its right half moves away by 1.2, so that it tears near the middle.

    python3 Data/make_beam_motion.py Data/beam-motion.csv
"""
import sys

FRAMES = 25
FRAME_TIME = 0.04


def main(path):
    with open(path, "w") as out:
        out.write("time,id,x,y,z\n")
        for f in range(FRAMES):
            s = f / (FRAMES - 1)
            for i in range(10):
                x = 0.5 + i
                bend = 1.5 * s * (x / 10.0) ** 2
                pull = 1.2 * s if x > 5 else 0.0
                out.write("%r,%d,%r,%r,%r\n" % (round(f * FRAME_TIME, 10), 100 + i, x + pull, 0.0, bend))


main(sys.argv[1])
