#!/usr/bin/env python3
"""Prints the text chunks (tEXt, and uncompressed or zlib-compressed iTXt and zTXt) of
PNG files: `png-text.py FILE...` prints `FILE: KEYWORD=TEXT` for each chunk;
`png-text.py --key KEYWORD FILE` prints that chunk's text alone (empty and exit status 1
when the file has no such chunk). imoabc's pictures say what they draw in the chunks
`imoabc:data` (SHA-256 of the data drawn), `imoabc:summary` and `imoabc:command`;
scripts/pictures.sh --check reads them with this script. Standard library only."""

import struct
import sys
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"


def text_chunks(path):
    """The (keyword, text) pairs of the text chunks of the PNG at `path`, in file order."""
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(SIGNATURE):
        raise ValueError(f"{path} is not a PNG")
    pos = len(SIGNATURE)
    out = []
    while pos + 8 <= len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"tEXt":
            key, _, text = body.partition(b"\0")
            out.append((key.decode("latin-1"), text.decode("latin-1")))
        elif kind == b"zTXt":
            key, _, rest = body.partition(b"\0")
            out.append((key.decode("latin-1"), zlib.decompress(rest[1:]).decode("latin-1")))
        elif kind == b"iTXt":
            key, _, rest = body.partition(b"\0")
            compressed = rest[0] == 1
            _language, _, rest = rest[2:].partition(b"\0")
            _translated, _, text = rest.partition(b"\0")
            if compressed:
                text = zlib.decompress(text)
            out.append((key.decode("latin-1"), text.decode("utf-8")))
        elif kind == b"IEND":
            break
    return out


def main(argv):
    if len(argv) == 3 and argv[0] == "--key":
        chunks = dict(text_chunks(argv[2]))
        if argv[1] not in chunks:
            return 1
        print(chunks[argv[1]])
        return 0
    if not argv or argv[0].startswith("-"):
        print(__doc__, file=sys.stderr)
        return 2
    for path in argv:
        for key, text in text_chunks(path):
            print(f"{path}: {key}={text}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
