"""Test doubles of the field bridge's MAVLink tests (test/field, test/fuzz), shared so that each exists once.

- FrameCapture: the file-like sink of a pymavlink encoder (new_parser(sysid, compid, sink)); keeps every frame
  the encoder writes, as bytes, in `frames`.
- NullConnection: a vehicle connection that never receives anything and swallows what is sent, for feeding a
  MavlinkVehicleLink by hand (link.feed) without a socket.

Import with the test folder's parent on sys.path: `sys.path.insert(0, <test>/common)`."""


class FrameCapture(object):
    def __init__(self):
        self.frames = []

    def write(self, data):
        self.frames.append(bytes(data))


class NullConnection(object):
    def recv(self, n=None):
        return b''

    def write(self, data):
        pass

    def close(self):
        pass
