#!/usr/bin/env python3
"""An independent implementation of the noise volume, from chapter 03's definition alone
(docs/03_noise.md: its own Mersenne Twister, the four stages as written), that checks an
exported NRRD file.

    noise_oracle.py FILE.nrrd        exit 0 if every value agrees within 1e-4

The size, seed and zoom are read from the file's header (sizes, noise.seed:=, noise.zoom:=).
Pure Python, no dependencies: meant for small volumes (32^3 takes under a second, 64^3 a few)."""
import struct
import sys


def mt19937(seed):
    """The 32-bit Mersenne Twister (Matsumoto & Nishimura 1998), as std::mt19937."""
    n, m = 624, 397
    state = [0] * n
    state[0] = seed & 0xFFFFFFFF
    for i in range(1, n):
        state[i] = (1812433253 * (state[i - 1] ^ (state[i - 1] >> 30)) + i) & 0xFFFFFFFF
    index = n
    while True:
        if index >= n:
            for i in range(n):
                y = (state[i] & 0x80000000) | (state[(i + 1) % n] & 0x7FFFFFFF)
                state[i] = state[(i + m) % n] ^ (y >> 1) ^ (0x9908B0DF if y & 1 else 0)
            index = 0
        y = state[index]
        index += 1
        y ^= y >> 11
        y ^= (y << 7) & 0x9D2C5680
        y ^= (y << 15) & 0xEFC60000
        y ^= y >> 18
        yield y


def read_nrrd(path):
    with open(path, "rb") as f:
        data = f.read()
    header_end = data.index(b"\n\n")
    lines = data[:header_end].decode("ascii").split("\n")
    if lines[0] != "NRRD0004":
        raise SystemExit(f"{path}: not an NRRD0004 file")
    fields = {}
    for line in lines[1:]:
        if ":=" in line:
            key, value = line.split(":=", 1)
        else:
            key, value = line.split(": ", 1)
        fields[key] = value
    expected = {"type": "float", "dimension": "3", "encoding": "raw", "endian": "little"}
    for key, value in expected.items():
        if fields.get(key) != value:
            raise SystemExit(f"{path}: header field {key} is {fields.get(key)!r}, expected {value!r}")
    w, h, d = (int(v) for v in fields["sizes"].split())
    raw = data[header_end + 2:]
    if len(raw) != 4 * w * h * d:
        raise SystemExit(f"{path}: {len(raw)} bytes of data, expected {4 * w * h * d}")
    values = struct.unpack(f"<{w * h * d}f", raw)
    return w, h, d, int(fields["noise.seed"]), int(fields["noise.zoom"]), values


def turbulence_volume(w, h, d, seed, zoom):
    gen = mt19937(seed)
    r = [(next(gen) >> 8) / 2.0**24 for _ in range(w * h * d)]  # x fastest, then y, then z

    def lattice(x, y, z):
        return r[x + w * (y + h * z)]

    def smooth(x, y, z, s):
        # Per axis: i = floor(p / s) with weight frac, its neighbour i - 1 (wrapping to
        # N/s - 1 inside the level's own lattice) with weight 1 - frac.
        taps = []
        for p, size in ((x, w), (y, h), (z, d)):
            i = p // s
            frac = p / s - i
            taps.append(((i, frac), ((i - 1) % (size // s), 1.0 - frac)))
        total = 0.0
        for ix, wx in taps[0]:
            for iy, wy in taps[1]:
                for iz, wz in taps[2]:
                    total += wx * wy * wz * lattice(ix, iy, iz)
        return total

    levels = []
    s = zoom
    while s >= 1:
        levels.append(s)
        s //= 2
    out = []
    for z in range(d):
        for y in range(h):
            for x in range(w):
                out.append(sum(smooth(x, y, z, s) * s for s in levels) / (2 * zoom))
    return out


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    w, h, d, seed, zoom, values = read_nrrd(sys.argv[1])
    expected = turbulence_volume(w, h, d, seed, zoom)
    worst = max(abs(a - b) for a, b in zip(values, expected))
    print(f"{sys.argv[1]}: {w}x{h}x{d}, seed {seed}, zoom {zoom}: max difference {worst:.3g}")
    sys.exit(0 if worst <= 1e-4 else 1)


if __name__ == "__main__":
    main()
