#!/usr/bin/python3
"""Reads and patches checkpoint.bin files of the one checkpoint format (framework/io/checkpoint.hpp),
written independently of the C++ reader from the layout the header documents: a 28-byte frame
(magic "XEFGCKPT", uint32 version, uint64 payload length, uint64 FNV-1a 64 of the payload),
then the payload: five strings (kind, what, app, scene hash, build id; a uint64 length before
each), a uint64 section count and the sections (a name string, then the bytes as a string).
Native byte order. Commands (offsets are bytes from the start of a section's records):
  header FILE                          prints the header fields, one "name=value" a line
  sections FILE                        prints "name offset size" per section (offset in the file)
  patch FILE SECTION OFFSET FMT VALUE [fix]
                                       packs VALUE (struct FMT) there; "fix" recomputes the checksum
  version FILE N                       sets the format version (the checksum covers the payload only)
  header-field FILE NAME VALUE         rewrites a header string (kind, what, app, scene_hash,
                                       build_id) and recomputes the length and the checksum
  add-section FILE NAME BYTES          appends a section of BYTES zero bytes, fixing the frame
"""
import struct
import sys

FRAME = 28
FIELDS = ("kind", "what", "app", "scene_hash", "build_id")


def fnv1a_64(data):
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def read_string(data, at):
    (n,) = struct.unpack_from("=Q", data, at)
    return data[at + 8 : at + 8 + n], at + 8 + n


def parse(data):
    """The header fields and the sections (name, absolute offset, size) of a checkpoint."""
    assert data[:8] == b"XEFGCKPT", "not a checkpoint of the one format"
    at, header = FRAME, {}
    for field in FIELDS:
        value, at = read_string(data, at)
        header[field] = value.decode()
    (count,) = struct.unpack_from("=Q", data, at)
    at += 8
    sections = []
    for _ in range(count):
        name, at = read_string(data, at)
        (size,) = struct.unpack_from("=Q", data, at)
        sections.append((name.decode(), at + 8, size))
        at += 8 + size
    return header, sections, at


def refresh_frame(data):
    struct.pack_into("=Q", data, 12, len(data) - FRAME)
    struct.pack_into("=Q", data, 20, fnv1a_64(data[FRAME:]))


def section_offset(data, name):
    for section, offset, _ in parse(data)[1]:
        if section == name:
            return offset
    sys.exit(f"no section '{name}'")


def main(argv):
    command, path = argv[1], argv[2]
    data = bytearray(open(path, "rb").read())
    if command == "header":
        for field, value in parse(data)[0].items():
            print(f"{field}={value}")
        return
    if command == "sections":
        for name, offset, size in parse(data)[1]:
            print(name, offset, size)
        return
    if command == "patch":
        section, offset, fmt, value = argv[3], int(argv[4]), argv[5], argv[6]
        value = float(value) if fmt in "dfe" else int(value, 0)
        struct.pack_into("=" + fmt, data, section_offset(data, section) + offset, value)
        if len(argv) > 7 and argv[7] == "fix":
            struct.pack_into("=Q", data, 20, fnv1a_64(data[FRAME:]))
    elif command == "version":
        struct.pack_into("=I", data, 8, int(argv[3]))
    elif command == "header-field":
        header, _, _ = parse(data)
        at = FRAME
        for field in FIELDS:
            (n,) = struct.unpack_from("=Q", data, at)
            if field == argv[3]:
                value = argv[4].encode()
                data[at : at + 8 + n] = struct.pack("=Q", len(value)) + value
                break
            at += 8 + n
        else:
            sys.exit(f"no header field '{argv[3]}'")
        refresh_frame(data)
    elif command == "add-section":
        header, sections, end = parse(data)
        count_at = FRAME + sum(8 + len(v.encode()) for v in header.values())
        struct.pack_into("=Q", data, count_at, len(sections) + 1)
        name = argv[3].encode()
        data += struct.pack("=Q", len(name)) + name + struct.pack("=Q", int(argv[4])) + bytes(int(argv[4]))
        refresh_frame(data)
    else:
        sys.exit(f"unknown command {command}")
    open(path, "wb").write(bytes(data))


if __name__ == "__main__":
    main(sys.argv)
