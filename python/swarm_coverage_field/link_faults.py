"""Link-fault injection for the emulated vehicle's radio (issue 12): loss, duplication, reordering and delay of
datagrams (each a probability or a time), and a cut of the link from time T (optionally for a while). Seeded:
the same seed and traffic give the same faults."""
import heapq
import itertools
import random


class LinkFaults(object):
    """Fault parameters. Probabilities in [0, 1]; times [s]. cut_at: seconds after the vehicle first armed (None:
    never); cut_for: how long the cut lasts (None: for good)."""

    def __init__(self, loss=0.0, duplicate=0.0, reorder=0.0, delay=0.0, jitter=0.0, cut_at=None, cut_for=None,
                 seed=1):
        for name, p in (('loss', loss), ('duplicate', duplicate), ('reorder', reorder)):
            if not 0.0 <= p <= 1.0:
                raise ValueError('--%s must be a probability in [0, 1], not %r' % (name, p))
        for name, t in (('delay', delay), ('jitter', jitter)):
            if not 0.0 <= t <= 10.0:
                raise ValueError('--%s must be in [0, 10] s, not %r' % (name, t))
        if cut_at is not None and cut_at < 0.0:
            raise ValueError('--cut-at must be >= 0 s, not %r' % cut_at)
        if cut_for is not None and cut_for <= 0.0:
            raise ValueError('--cut-for must be > 0 s, not %r' % cut_for)
        self.loss, self.duplicate, self.reorder = loss, duplicate, reorder
        self.delay, self.jitter = delay, jitter
        self.cut_at, self.cut_for = cut_at, cut_for
        self.seed = seed


class FaultyChannel(object):
    """One direction of the link: offer(datagram, now) and the datagrams due by `now` come out of due(now)."""

    def __init__(self, faults, seed_offset=0):
        self.faults = faults
        self.rng = random.Random(faults.seed * 1000003 + seed_offset)
        self.counts = {'offered': 0, 'passed': 0, 'lost': 0, 'duplicated': 0, 'reordered': 0, 'cut': 0}
        self._queue = []  # (due time, order, datagram)
        self._order = itertools.count()
        self._held = None
        self.cut_origin = None  # the time cut_at counts from (set when the vehicle first arms)

    def is_cut(self, now):
        f = self.faults
        if f.cut_at is None or self.cut_origin is None:
            return False
        start = self.cut_origin + f.cut_at
        return now >= start and (f.cut_for is None or now < start + f.cut_for)

    def _schedule(self, datagram, now):
        due = now + self.faults.delay + (self.rng.uniform(0.0, self.faults.jitter) if self.faults.jitter else 0.0)
        heapq.heappush(self._queue, (due, next(self._order), datagram))

    def offer(self, datagram, now):
        self.counts['offered'] += 1
        if self.is_cut(now):
            self.counts['cut'] += 1
            return
        if self.rng.random() < self.faults.loss:
            self.counts['lost'] += 1
            return
        copies = 2 if self.rng.random() < self.faults.duplicate else 1
        if copies == 2:
            self.counts['duplicated'] += 1
        if self._held is None and self.rng.random() < self.faults.reorder:
            self._held = (datagram, copies)  # goes out after the next datagram
            self.counts['reordered'] += 1
            return
        for _ in range(copies):
            self._schedule(datagram, now)
        if self._held is not None:
            held, held_copies = self._held
            self._held = None
            for _ in range(held_copies):
                self._schedule(held, now)

    def due(self, now):
        out = []
        while self._queue and self._queue[0][0] <= now:
            out.append(heapq.heappop(self._queue)[2])
        if self._held is not None and self.faults.delay == 0.0 and not out:
            pass  # a held datagram waits for the next one
        self.counts['passed'] += len(out)
        return out
