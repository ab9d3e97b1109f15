#!/usr/bin/env python3
"""Flash and RAM footprint of a 32-bit little-endian ELF image (what `size` prints as
text + data and bss), from its section headers: flash holds every allocated section with
contents (code, read-only data, initialized data), RAM the allocated sections without
contents (.bss, .uninit) plus initialized data. Usage: elf_size.py IMAGE [FLASH_BUDGET]
(exit 1 when the flash size exceeds FLASH_BUDGET bytes)."""

import struct
import sys

SHF_ALLOC, SHT_NOBITS = 0x2, 8


def sizes(path: str) -> tuple[int, int]:
    data = open(path, "rb").read()
    assert data[:4] == b"\x7fELF" and data[4] == 1 and data[5] == 1, "not a 32-bit LE ELF"
    shoff, = struct.unpack_from("<I", data, 0x20)
    shentsize, shnum = struct.unpack_from("<HH", data, 0x2E)
    flash = ram = 0
    for k in range(shnum):
        _, typ, flags, addr, _, size = struct.unpack_from("<IIIIII", data, shoff + k * shentsize)
        if not flags & SHF_ALLOC or size == 0:
            continue
        if typ == SHT_NOBITS:
            ram += size
        else:
            flash += size
            if addr >= 0x20000000:  # initialized data: copied to RAM at start
                ram += size
    return flash, ram


def main() -> int:
    flash, ram = sizes(sys.argv[1])
    print(f"flash {flash} bytes, static RAM {ram} bytes")
    if len(sys.argv) > 2 and flash > int(sys.argv[2]):
        print(f"flash size {flash} exceeds the budget of {sys.argv[2]} bytes")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
