"""The receive path of a vehicle link (issue 12): every datagram from the vehicle goes through ReceiveFilter,
which parses it with pymavlink (no hand-written framing) and keeps only well-formed, new messages from the
vehicle's own system id that are meant for us. Everything else is dropped and counted by cause; nothing here
raises on bad input."""
import collections

from swarm_coverage_field.mavlink import mavlink2, new_parser

#: Why a frame (or a datagram's bad bytes) was dropped.
DROP_CAUSES = ('malformed', 'truncated', 'duplicate', 'out_of_order', 'foreign_sysid', 'other_target')


class ReceiveFilter(object):
    """Parses datagrams from one vehicle and drops, counting per cause:
    - malformed: bytes that are not a MAVLink frame (bad prefix, bad CRC, a message id outside the common
      dialect, whose checksum cannot be checked, bad length, a
      parser error of any kind), one count per bad run of bytes;
    - truncated: a datagram that ends inside a frame (one count per datagram);
    - duplicate: a frame whose sequence number was already accepted recently from the same (sysid, compid);
    - out_of_order: a frame older than the last accepted one of its (sysid, compid) (sequence numbers are 8-bit;
      a frame up to 128 behind is old). After `resync_after` old frames in a row with consecutive sequence numbers
      (a rebooted vehicle restarts its sequence), or `stale_after_s` [s] without an accepted frame, the filter
      follows the new sequence;
    - foreign_sysid: a frame from another system id than the vehicle's;
    - other_target: a frame addressed (target_system) to another system than `own_sysid` (0 is broadcast).
    `gaps` counts the frames missing between accepted sequence numbers (lost on the way)."""

    def __init__(self, vehicle_sysid, own_sysid, resync_after=8, stale_after_s=3.0, window=32):
        self.vehicle_sysid = vehicle_sysid
        self.own_sysid = own_sysid
        self.resync_after = resync_after
        self.stale_after_s = stale_after_s
        self.window = window
        self.datagrams = 0
        self.accepted = 0
        self.gaps = 0
        self.drops = collections.OrderedDict((cause, 0) for cause in DROP_CAUSES)
        self._parser = new_parser()
        self._streams = {}  # (sysid, compid) -> [last seq, last accept time, old-in-a-row, recent seqs deque]

    def dropped(self):
        """Total frames dropped, every cause."""
        return sum(self.drops.values())

    def figures(self):
        """The counters as a plain dict (for the run report and the state topic)."""
        return {'datagrams': self.datagrams, 'accepted': self.accepted, 'gaps': self.gaps,
                'dropped': dict(self.drops)}

    def _reset_parser(self):
        parser = self._parser
        parser.buf = bytearray()
        parser.buf_index = 0
        parser.expected_length = 10 + 2  # HEADER_LEN_V1 + 2: the parser's own start state
        parser.have_prefix_error = False

    def _frames(self, datagram):
        """The messages of one datagram (BAD_DATA included) and whether it ended inside a frame."""
        self._reset_parser()
        messages = []
        try:
            message = self._parser.parse_char(bytearray(datagram))
            while message is not None:
                messages.append(message)
                message = self._parser.parse_char(b'')
        except Exception:  # noqa: B902 - any parser failure is a malformed datagram, never an escape
            messages.append(None)
        truncated = self._parser.buf_len() > 0
        self._reset_parser()
        return messages, truncated

    def accept(self, datagram, now):
        """Parses one datagram received at `now` [s]; returns the messages that passed, in order."""
        self.datagrams += 1
        try:
            messages, truncated = self._frames(datagram)
        except Exception:  # noqa: B902
            self.drops['malformed'] += 1
            return []
        if truncated:
            self.drops['truncated'] += 1
        passed = []
        for message in messages:
            cause = self._check(message, now)
            if cause is None:
                passed.append(message)
                self.accepted += 1
            else:
                self.drops[cause] += 1
        return passed

    def _check(self, message, now):
        """None when `message` passes, else the cause of its drop."""
        try:
            # an unknown message id cannot have its checksum checked (no CRC_EXTRA): malformed too
            if message is None or message.get_type() == 'BAD_DATA' or isinstance(message, mavlink2.MAVLink_unknown):
                return 'malformed'
            sysid, compid, seq = message.get_srcSystem(), message.get_srcComponent(), message.get_seq()
            if sysid != self.vehicle_sysid:
                return 'foreign_sysid'
            target = getattr(message, 'target_system', None)
            if target is not None and target not in (0, self.own_sysid):
                return 'other_target'
        except Exception:  # noqa: B902 - a message object without a sane header
            return 'malformed'
        stream = self._streams.get((sysid, compid))
        if stream is None or now - stream[1] > self.stale_after_s:
            self._streams[(sysid, compid)] = [seq, now, 0, collections.deque([seq], maxlen=self.window), None]
            return None
        last, _, run, recent, run_last = stream
        ahead = (seq - last) % 256
        if ahead == 0 or (ahead > 128 and seq in recent):
            return 'duplicate'
        if ahead > 128:
            # An old frame. A sender that restarted sends old-looking frames in consecutive sequence: after
            # `resync_after` of them in a row, follow it. Replayed or shuffled old frames never form such a run.
            run = run + 1 if run_last is not None and seq == (run_last + 1) % 256 else 1
            stream[2], stream[4] = run, seq
            if run < self.resync_after:
                return 'out_of_order'
        else:
            self.gaps += ahead - 1
        stream[0], stream[1], stream[2], stream[4] = seq, now, 0, None
        recent.append(seq)
        return None
