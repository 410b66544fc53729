"""Writes a copy of an MCAP file with one planted defect, for the recording tests.

usage: mcap_damage.py IN OUT KIND
KIND: chunk_byte      one byte of the middle chunk's records flipped (its CRC fails)
      chunk_length    the middle chunk's record length far past the end of the file
      chunk_size      the middle chunk's declared uncompressed size wrong by one
      message_length  a message's length inside the middle chunk past the chunk's end (CRC zeroed)
      summary_byte    one byte of a chunk index in the summary flipped (the footer's CRC fails)
      summary_schema  one byte of the name of the summary's first schema flipped (the summary's
                      copy differs from the data section's)
      summary_offset  the footer's summary start moved by one byte
Prints the byte offset of the damaged record.
"""
import struct
import sys

src, dst, kind = sys.argv[1:4]
data = bytearray(open(src, "rb").read())


def records(buf, start):
    """(offset, opcode, body offset, body length) of each record from `start` to the footer."""
    at = start
    while at + 9 <= len(buf):
        op = buf[at]
        (length,) = struct.unpack_from("<Q", buf, at + 1)
        yield at, op, at + 9, length
        if op == 0x02:
            return
        at += 9 + length


top = list(records(data, 8))
chunks = [r for r in top if r[1] == 0x06]
# A chunk in the middle: the first may hold only the start handshake, the last the final state.
assert len(chunks) >= 4, "the recording needs at least four chunks"
at, _, body, _ = chunks[len(chunks) // 2]
# Chunk body: start, end (u64), uncompressed size (u64), CRC (u32), compression (u32 length + ""), records length (u64).
size_at, crc_at, records_len_at = body + 16, body + 24, body + 32
records_at = body + 40

if kind == "chunk_byte":
    data[records_at + 40] ^= 0xFF
elif kind == "chunk_length":
    struct.pack_into("<Q", data, at + 1, 1 << 62)
elif kind == "chunk_size":
    (size,) = struct.unpack_from("<Q", data, size_at)
    struct.pack_into("<Q", data, size_at, size + 1)
elif kind == "message_length":
    struct.pack_into("<I", data, crc_at, 0)
    inner = next(r for r in records(data, records_at) if r[1] == 0x05)
    struct.pack_into("<Q", data, inner[0] + 1, 1 << 40)
    at = inner[0]
elif kind in ("summary_byte", "summary_schema", "summary_offset"):
    footer = next(r for r in top if r[1] == 0x02)
    (summary_start,) = struct.unpack_from("<Q", data, footer[2])
    if kind == "summary_byte":
        # The start time of the summary's first chunk index, which no reader checks but the CRC.
        index = next(r for r in records(data, summary_start) if r[1] == 0x08)
        at = index[2]
        data[at] ^= 0x01
    elif kind == "summary_schema":
        assert data[summary_start] == 0x03, "the summary starts with a schema"
        at = summary_start + 9 + 2 + 4 + 3  # the 4th character of its name
        data[at] ^= 0x20
    else:
        at = footer[0]
        struct.pack_into("<Q", data, footer[2], summary_start + 1)
else:
    sys.exit(f"unknown kind {kind}")

open(dst, "wb").write(data)
print(at)
