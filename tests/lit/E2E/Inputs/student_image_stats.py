#!/usr/bin/env python3
"""Prints what the student-*.cpp tests check of an image trax-sim wrote: its size, how many
distinct colours it has, and the colours of the pixels named on the command line.

  student_image_stats.py IMAGE.ppm [x,y ...]     (row 0 at the top, as in the file)
"""
import sys


def main():
    data = open(sys.argv[1], "rb").read()
    magic, width, height, maximum, pixels = data.split(maxsplit=4)
    if magic != b"P6" or maximum != b"255":
        sys.exit(f"{sys.argv[1]}: not an 8-bit binary PPM")
    width, height = int(width), int(height)
    if len(pixels) != 3 * width * height:
        sys.exit(f"{sys.argv[1]}: {len(pixels)} pixel bytes for {width} x {height}")
    print(f"size {width} {height}")
    print(f"distinct {len({pixels[k:k + 3] for k in range(0, len(pixels), 3)})}")
    for arg in sys.argv[2:]:
        x, y = map(int, arg.split(","))
        k = 3 * (y * width + x)
        print(f"pixel {x} {y}: {pixels[k]} {pixels[k + 1]} {pixels[k + 2]}")


if __name__ == "__main__":
    main()
