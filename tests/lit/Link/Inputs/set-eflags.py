"""Sets e_flags of an ELF32 file (yaml2obj knows no TRaX flag names)."""
import struct
import sys

with open(sys.argv[1], "r+b") as f:
    f.seek(36)
    f.write(struct.pack("<I", int(sys.argv[2], 0)))
