#!/usr/bin/env python3
"""Writes the seed checkpoints of fuzz/corpus/checkpoint/ in the layout of
src/macromd/io/checkpoint_file.hpp, with its own XXH64 (the reference algorithm of
https://github.com/Cyan4973/xxHash/blob/dev/doc/xxhash_spec.md), so that the fuzzer starts from
valid files. tests/io/checkpoint_file_test.cpp reads them back (CheckpointFile.ReadsThePythonSeeds)."""
import struct
import sys

P1, P2, P3, P4, P5 = (0x9E3779B185EBCA87, 0xC2B2AE3D27D4EB4F, 0x165667B19E3779F9,
                      0x85EBCA77C2B2AE63, 0x27D4EB2F165667C5)
M = (1 << 64) - 1


def rotl(x, r):
    return ((x << r) | (x >> (64 - r))) & M


def rnd(acc, lane):
    acc = (acc + lane * P2) & M
    return (rotl(acc, 31) * P1) & M


def merge(acc, v):
    acc ^= rnd(0, v)
    return (acc * P1 + P4) & M


def xxh64(data, seed=0):
    n = len(data)
    i = 0
    if n >= 32:
        v = [(seed + P1 + P2) & M, (seed + P2) & M, seed, (seed - P1) & M]
        while i + 32 <= n:
            for k in range(4):
                v[k] = rnd(v[k], struct.unpack_from('<Q', data, i + 8 * k)[0])
            i += 32
        acc = (rotl(v[0], 1) + rotl(v[1], 7) + rotl(v[2], 12) + rotl(v[3], 18)) & M
        for k in range(4):
            acc = merge(acc, v[k])
    else:
        acc = (seed + P5) & M
    acc = (acc + n) & M
    while i + 8 <= n:
        acc ^= rnd(0, struct.unpack_from('<Q', data, i)[0])
        acc = (rotl(acc, 27) * P1 + P4) & M
        i += 8
    if i + 4 <= n:
        acc ^= (struct.unpack_from('<I', data, i)[0] * P1) & M
        acc = (rotl(acc, 23) * P2 + P3) & M
        i += 4
    while i < n:
        acc ^= (data[i] * P5) & M
        acc = (rotl(acc, 11) * P1) & M
        i += 1
    acc ^= acc >> 33
    acc = (acc * P2) & M
    acc ^= acc >> 29
    acc = (acc * P3) & M
    acc ^= acc >> 32
    return acc


def checkpoint(dimension, scenario_hash, step, sections):
    body = b''.join(struct.pack('<I', len(n)) + n + struct.pack('<Q', len(p)) + p
                    for n, p in sections)
    length = 44 + len(body) + 8
    content = (b'MMDCKPT\n' + struct.pack('<IIQqQI', 1, dimension, scenario_hash, step, length,
                                          len(sections)) + body)
    return content + struct.pack('<Q', xxh64(content))


if __name__ == '__main__':
    out = sys.argv[1]
    seeds = {
        'empty_2d.mdcp': checkpoint(2, 0, 0, []),
        'sections_3d.mdcp': checkpoint(3, xxh64(b'scenario'), 123456,
                                       [(b'particles', bytes(range(256)) * 3),
                                        (b'empty', b''), (b'thermostat', b'counter=17')]),
    }
    for name, data in seeds.items():
        with open(f'{out}/{name}', 'wb') as f:
            f.write(data)
