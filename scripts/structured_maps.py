#!/usr/bin/python3
"""Seeded generators of the two map kinds of issue 15, written in the Moving AI format ('.' free, '@' blocked).

usage: scripts/structured_maps.py rooms|passages SIZE SEED OUT.map   (-h, --help: this text)

  rooms     a SIZE x SIZE grid of 7x7 rooms behind one-cell walls; a random spanning tree of the rooms gets a
            one-cell door in each shared wall, and each other shared wall one with probability 0.3 (so some
            rooms are dead ends behind a single door, others lie on loops)
  passages  open areas (random rectangles, one per cell of a coarse grid of 24x24-cell blocks) joined by
            L-shaped passages 1 to 3 cells wide along a random spanning tree of the areas, plus one passage
            for every fourth other pair of neighbouring areas

Both are connected and depend only on SIZE and SEED (Python's random.Random(SEED), the Mersenne Twister, whose
sequence is fixed across Python versions for random() and randrange()). scripts/bench-offline writes them to
build/bench-offline/maps/ (step b-structured).
"""
import random
import sys

ROOM = 7  # room side [cells]
EXTRA_DOOR = 0.3  # probability of a door in a shared wall off the spanning tree
BLOCK = 24  # side of the coarse grid's blocks of the passage maps [cells]
EXTRA_PASSAGE = 0.25  # probability of a passage between neighbouring areas off the spanning tree


def spanning_tree(nodes, neighbours, rng):
    """Edges of a random spanning tree (randomised depth-first search from the first node)."""
    seen = {nodes[0]}
    stack = [nodes[0]]
    edges = set()
    while stack:
        node = stack[-1]
        options = [n for n in neighbours(node) if n not in seen]
        if not options:
            stack.pop()
            continue
        nxt = options[rng.randrange(len(options))]
        seen.add(nxt)
        edges.add(frozenset((node, nxt)))
        stack.append(nxt)
    return edges


def grid_neighbours(count):
    def neighbours(node):
        r, c = node
        return [(r + dr, c + dc) for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1))
                if 0 <= r + dr < count and 0 <= c + dc < count]
    return neighbours


def rooms_map(size, seed):
    """Free cells as a set of (row, col); size = the map side [cells]."""
    rng = random.Random(seed)
    count = (size - 1) // (ROOM + 1)  # rooms per side, walls of one cell between and around them
    free = set()
    for i in range(count):
        for j in range(count):
            for r in range(ROOM):
                for c in range(ROOM):
                    free.add((1 + i * (ROOM + 1) + r, 1 + j * (ROOM + 1) + c))
    nodes = [(i, j) for i in range(count) for j in range(count)]
    neighbours = grid_neighbours(count)
    tree = spanning_tree(nodes, neighbours, rng)
    for i, j in nodes:
        for ni, nj in ((i + 1, j), (i, j + 1)):
            if ni >= count or nj >= count:
                continue
            on_tree = frozenset(((i, j), (ni, nj))) in tree
            if not on_tree and rng.random() >= EXTRA_DOOR:
                continue
            offset = rng.randrange(ROOM)
            if ni > i:  # wall below room (i, j)
                free.add((1 + i * (ROOM + 1) + ROOM, 1 + j * (ROOM + 1) + offset))
            else:  # wall right of room (i, j)
                free.add((1 + i * (ROOM + 1) + offset, 1 + j * (ROOM + 1) + ROOM))
    return free


def passages_map(size, seed):
    rng = random.Random(seed)
    count = size // BLOCK
    areas = {}
    free = set()
    for i in range(count):
        for j in range(count):
            h = rng.randrange(BLOCK // 3, BLOCK - 3)
            w = rng.randrange(BLOCK // 3, BLOCK - 3)
            r0 = i * BLOCK + 1 + rng.randrange(BLOCK - 2 - h)
            c0 = j * BLOCK + 1 + rng.randrange(BLOCK - 2 - w)
            areas[(i, j)] = (r0, c0, h, w)
            for r in range(r0, r0 + h):
                for c in range(c0, c0 + w):
                    free.add((r, c))
    nodes = sorted(areas)
    tree = spanning_tree(nodes, grid_neighbours(count), rng)

    def centre(node):
        r0, c0, h, w = areas[node]
        return r0 + rng.randrange(h), c0 + rng.randrange(w)

    for i, j in nodes:
        for other in ((i + 1, j), (i, j + 1)):
            if other not in areas:
                continue
            if frozenset(((i, j), other)) not in tree and rng.random() >= EXTRA_PASSAGE:
                continue
            width = 1 + rng.randrange(3)
            (ra, ca), (rb, cb) = centre((i, j)), centre(other)
            # L-shaped: along the row of a to b's column, then along that column to b
            for c in range(min(ca, cb), max(ca, cb) + 1):
                for k in range(width):
                    free.add((ra + k, c))
            for r in range(min(ra, rb), max(ra, rb) + 1):
                for k in range(width):
                    free.add((r, cb + k))
    return {(r, c) for r, c in free if 0 < r < size - 1 and 0 < c < size - 1}


def write_movingai(free, size, path):
    rows = ["".join("." if (r, c) in free else "@" for c in range(size)) for r in range(size)]
    with open(path, "w") as f:
        f.write("type octile\nheight %d\nwidth %d\nmap\n" % (size, size))
        f.write("\n".join(rows) + "\n")


def generate(kind, size, seed, path):
    free = rooms_map(size, seed) if kind == "rooms" else passages_map(size, seed)
    write_movingai(free, size, path)
    return len(free)


def main(argv):
    if len(argv) == 2 and argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    if len(argv) != 5 or argv[1] not in ("rooms", "passages"):
        what = "unknown map kind '%s'" % argv[1] if len(argv) > 1 else "no map kind given"
        if len(argv) > 1 and argv[1].startswith("-"):
            what = "unknown option '%s'" % argv[1]
        elif len(argv) > 1 and argv[1] in ("rooms", "passages"):
            what = "%s takes SIZE SEED OUT.map (%d arguments given)" % (argv[1], len(argv) - 2)
        print("error: %s\n(run %s --help for the usage)" % (what, argv[0]), file=sys.stderr)
        return 2
    try:
        size, seed = int(argv[2]), int(argv[3])
    except ValueError:
        print("error: SIZE and SEED must be integers", file=sys.stderr)
        return 2
    if size < 2 * BLOCK:
        print("error: SIZE must be at least %d" % (2 * BLOCK), file=sys.stderr)
        return 2
    print(generate(argv[1], size, seed, argv[4]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
