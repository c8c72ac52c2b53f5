#!/usr/bin/env python3
"""Whether two DQN files (agents/dqn/checkpoint_file.h) hold byte-identical "online" networks.

Their headers may differ (the command, the episode count), so the files themselves are not
compared. Used to check that a retraining reproduced a shipped model exactly.
  scripts/same_weights.py A.avtdqn B.avtdqn   -> exit 0 when identical, 1 when not
"""
import struct
import sys


def sections(path):
    # "AVTDQN1\n" | u64 header length | header | u32 count | (u32 name length, name, u64 length, bytes)...
    data = open(path, "rb").read()
    if data[:8] != b"AVTDQN1\n":
        sys.exit(f"error: {path}: not a DQN checkpoint")
    offset = 16 + struct.unpack_from("<Q", data, 8)[0]
    (count,) = struct.unpack_from("<I", data, offset)
    offset += 4
    found = {}
    for _ in range(count):
        (name_length,) = struct.unpack_from("<I", data, offset)
        name = data[offset + 4:offset + 4 + name_length].decode()
        offset += 4 + name_length
        (length,) = struct.unpack_from("<Q", data, offset)
        found[name] = data[offset + 8:offset + 8 + length]
        offset += 8 + length
    return found


if len(sys.argv) != 3:
    sys.exit(__doc__)
a, b = (sections(p)["online"] for p in sys.argv[1:])
same = a == b
print(f"{sys.argv[1]} vs {sys.argv[2]}: online networks {'byte-identical' if same else 'DIFFER'} ({len(a)} and {len(b)} bytes)")
sys.exit(0 if same else 1)
