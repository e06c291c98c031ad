#!/usr/bin/python3
"""The ground-station console's web server (src/console/console_server.py), issue 14 item 3, without ROS:
a real tornado server on a free port, requests over real sockets."""

import asyncio
import base64
import http.client
import json
import logging
import os
import shutil
import socket
import sys
import tempfile
import threading
import time
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.join(HERE, '..', '..')
sys.path.insert(0, os.path.join(ROOT, 'src', 'console'))

from console_server import Console, ConsoleOptions, RunFiles, load_report  # noqa: E402
from console_state import ConsoleState  # noqa: E402

TOKEN = 'test-token-0123456789'
logging.getLogger('tornado.access').setLevel(logging.ERROR)  # the 4xx lines are what the tests ask for


class RunningConsole:
    """A Console serving in a thread of its own; command_sink records the commands it relays."""

    def __init__(self, address='127.0.0.1', token=TOKEN, robots=3, files=None, slow_client_timeout=10.0):
        self.state = ConsoleState(robots)
        self.sent = []
        self.options = ConsoleOptions(address=address, port=0, token=token,
                                      web_dir=os.path.join(ROOT, 'web', 'console'),
                                      push_period=0.05, slow_client_timeout=slow_client_timeout)
        self.console = Console(self.state, self.options, self.sink, files or RunFiles([]))
        ready = threading.Event()

        def run():
            asyncio.set_event_loop(asyncio.new_event_loop())
            self.console.listen()
            ready.set()
            import tornado.ioloop
            self.loop = tornado.ioloop.IOLoop.current()
            self.loop.start()

        self.thread = threading.Thread(target=run, daemon=True)
        self.thread.start()
        assert ready.wait(30), 'the console did not start'
        self.port = self.console.port

    def sink(self, command, robot):
        self.sent.append((command, robot))
        return True, 'relayed', 0

    def request(self, method, path, body=None, headers=None, host=None):
        conn = http.client.HTTPConnection('127.0.0.1', self.port, timeout=30)
        all_headers = dict(headers or {})
        if host is not None:
            all_headers['Host'] = host
        conn.request(method, path, body=body, headers=all_headers)
        response = conn.getresponse()
        data = response.read()
        conn.close()
        return response.status, data

    def command(self, payload, token=TOKEN, content_type='application/json', extra=None):
        headers = {'Content-Type': content_type}
        if token is not None:
            headers['X-Console-Token'] = token
        headers.update(extra or {})
        body = payload if isinstance(payload, (bytes, str)) else json.dumps(payload)
        return self.request('POST', '/api/command', body, headers)

    def alive(self):
        status, data = self.request('GET', '/api/state')
        return status == 200 and json.loads(data)['robots'] == self.state.robots

    def stop(self):
        self.loop.add_callback(self.console.stop)
        self.loop.add_callback(self.loop.stop)
        self.thread.join(10)


def websocket_connect(port, read=True):
    """A raw WebSocket client socket after the handshake (RFC 6455), Origin-less like a script."""
    sock = socket.create_connection(('127.0.0.1', port), timeout=30)
    key = base64.b64encode(os.urandom(16)).decode()
    sock.sendall(('GET /ws HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n'
                  'Sec-WebSocket-Key: %s\r\nSec-WebSocket-Version: 13\r\n\r\n' % (port, key)).encode())
    answer = b''
    while b'\r\n\r\n' not in answer:
        chunk = sock.recv(1)
        if not chunk:
            break
        answer += chunk
    assert b' 101 ' in answer.split(b'\r\n')[0], answer
    return sock


def read_frame(sock):
    header = sock.recv(2, socket.MSG_WAITALL)
    length = header[1] & 0x7f
    if length == 126:
        length = int.from_bytes(sock.recv(2, socket.MSG_WAITALL), 'big')
    elif length == 127:
        length = int.from_bytes(sock.recv(8, socket.MSG_WAITALL), 'big')
    data = b''
    while len(data) < length:
        data += sock.recv(length - len(data))
    return header[0] & 0x0f, data


def send_text_frame(sock, text):
    payload = text.encode()
    mask = os.urandom(4)
    assert len(payload) < 126
    sock.sendall(bytes([0x81, 0x80 | len(payload)]) + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload)))


class Binding(unittest.TestCase):
    def test_binds_loopback_by_default(self):
        options = ConsoleOptions()
        self.assertEqual(options.address, '127.0.0.1')
        self.assertTrue(options.loopback)
        console = RunningConsole(address=options.address)
        try:
            self.assertEqual(console.console.server._sockets[next(iter(console.console.server._sockets))]
                             .getsockname()[0], '127.0.0.1')
        finally:
            console.stop()

    def test_other_address_gets_a_token_when_none_is_given(self):
        options = ConsoleOptions(address='0.0.0.0', token='')
        self.assertFalse(options.loopback)
        self.assertGreaterEqual(len(options.token), 24)
        self.assertNotEqual(options.token, ConsoleOptions(address='0.0.0.0', token='').token)

    def test_other_address_needs_the_token_to_read(self):
        console = RunningConsole(address='0.0.0.0')
        try:
            self.assertEqual(console.request('GET', '/api/state')[0], 401)
            self.assertEqual(console.request('GET', '/api/state', headers={'X-Console-Token': 'wrong'})[0], 401)
            self.assertEqual(console.request('GET', '/api/state', headers={'X-Console-Token': TOKEN})[0], 200)
            self.assertEqual(console.request('GET', '/')[0], 200, 'the page itself carries no run data')
            sock = websocket_connect(console.port)  # no data before the token
            send_text_frame(sock, json.dumps({'token': 'wrong'}))
            opcode, _ = read_frame(sock)
            self.assertEqual(opcode, 0x8, 'a wrong token closes the WebSocket')
            sock.close()
            sock = websocket_connect(console.port)
            send_text_frame(sock, json.dumps({'token': TOKEN}))
            opcode, data = read_frame(sock)
            self.assertEqual(opcode, 0x1)
            self.assertEqual(json.loads(data)['robots'], 3)
            sock.close()
        finally:
            console.stop()


class Controls(unittest.TestCase):
    def setUp(self):
        self.console = RunningConsole()

    def tearDown(self):
        self.console.stop()

    def test_reading_is_open_on_loopback(self):
        status, data = self.console.request('GET', '/api/state')
        self.assertEqual(status, 200)
        self.assertEqual(json.loads(data)['robots'], 3)

    def test_control_needs_the_token_in_the_header(self):
        self.assertEqual(self.console.command({'command': 'hold'}, token=None)[0], 401)
        self.assertEqual(self.console.command({'command': 'hold'}, token='wrong')[0], 401)
        self.assertEqual(self.console.command({'command': 'hold'}, token=None,
                                              extra={'Cookie': 'X-Console-Token=' + TOKEN})[0], 401)
        status, _ = self.console.request('POST', '/api/command?token=' + TOKEN, json.dumps({'command': 'hold'}),
                                         {'Content-Type': 'application/json'})
        self.assertEqual(status, 401)
        self.assertEqual(self.console.sent, [], 'no refused request reached the mission node')
        status, data = self.console.command({'command': 'hold'})
        self.assertEqual(status, 202)
        self.assertTrue(json.loads(data)['accepted'])
        self.assertEqual(self.console.sent, [('hold', -1)])

    def test_a_form_post_is_refused(self):
        status, _ = self.console.command('command=hold', content_type='application/x-www-form-urlencoded')
        self.assertEqual(status, 415)
        self.assertEqual(self.console.sent, [])

    def test_replan_without_carries_the_drone(self):
        self.assertEqual(self.console.command({'command': 'replan_without', 'robot': 2})[0], 202)
        self.assertEqual(self.console.sent, [('replan_without', 2)])

    def test_a_refusal_of_the_mission_node_is_409(self):
        self.console.console.command_sink = lambda command, robot: (False, 'the run is over', 0)
        status, data = self.console.command({'command': 'resume'})
        self.assertEqual(status, 409)
        self.assertEqual(json.loads(data)['message'], 'the run is over')

    def test_an_unreachable_mission_node_is_503_and_the_server_stays_up(self):
        def unreachable(command, robot):
            raise RuntimeError('timeout exceeded while waiting for service /mission_command')
        self.console.console.command_sink = unreachable
        self.assertEqual(self.console.command({'command': 'hold'})[0], 503)
        self.assertTrue(self.console.alive())

    def test_foreign_host_header_is_refused_on_loopback(self):
        self.assertEqual(self.console.request('GET', '/api/state', host='attacker.example:%d' %
                                              self.console.port)[0], 403)
        self.assertEqual(self.console.request('GET', '/api/state', host='localhost:%d' % self.console.port)[0], 200)


class BadRequests(unittest.TestCase):
    def setUp(self):
        self.console = RunningConsole()

    def tearDown(self):
        self.console.stop()

    def check(self, status, expected):
        self.assertEqual(status, expected)
        self.assertTrue(self.console.alive(), 'the server stays up')

    def test_unknown_route(self):
        self.check(self.console.request('GET', '/api/nothing')[0], 404)
        self.check(self.console.request('GET', '/etc/passwd')[0], 404)
        self.check(self.console.request('DELETE', '/api/state')[0], 405)

    def test_bad_json(self):
        self.check(self.console.command(b'{"command": "hold"')[0], 400)
        self.check(self.console.command(b'\xff\xfe')[0], 400)
        self.check(self.console.command(b'[1, 2]')[0], 400)

    def test_unknown_command(self):
        self.check(self.console.command({'command': 'self_destruct'})[0], 400)
        self.check(self.console.command({'robot': 1})[0], 400)

    def test_oversized_body(self):
        self.check(self.console.command({'command': 'hold', 'pad': 'x' * 5000})[0], 413)
        self.check(self.console.command({'command': 'hold', 'pad': 'x' * 200000})[0], 413)
        # a Content-Length beyond the server's limit is refused before the body is read
        sock = socket.create_connection(('127.0.0.1', self.console.port), timeout=30)
        sock.sendall(('POST /api/command HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nContent-Type: application/json\r\n'
                      'X-Console-Token: %s\r\nContent-Length: 100000000\r\n\r\n{' % (self.console.port, TOKEN))
                     .encode())
        self.assertTrue(sock.recv(100).startswith(b'HTTP/1.1 400'))
        sock.close()
        self.assertTrue(self.console.alive())
        self.assertEqual(self.console.sent, [])

    def test_bad_drone_id(self):
        for robot in (3, -1, '1', True, 1.5, None):
            with self.subTest(robot=robot):
                self.check(self.console.command({'command': 'replan_without', 'robot': robot})[0], 400)
        self.assertEqual(self.console.sent, [])


class Downloads(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='console_files_')
        self.outside = tempfile.mkdtemp(prefix='console_outside_')
        self.images = os.path.join(self.dir, 'run_images')
        os.makedirs(self.images)
        with open(os.path.join(self.outside, 'secret.txt'), 'w') as f:
            f.write('not of this run')
        with open(os.path.join(self.images, 'top.png'), 'wb') as f:
            f.write(b'\x89PNG top')
        os.symlink(os.path.join(self.outside, 'secret.txt'), os.path.join(self.images, 'escape.png'))
        self.report = os.path.join(self.dir, 'run.json')
        with open(self.report, 'w') as f:
            json.dump({'ended_by': 'coverage', 'coverage': {'complete': True},
                       'images': [os.path.join(self.images, 'top.png'), os.path.join(self.images, 'escape.png'),
                                  os.path.join(self.outside, 'secret.txt'), '/etc/passwd']}, f)
        loaded = load_report(self.report, self.images, time.time() - 60)
        self.assertIsNotNone(loaded)
        self.console = RunningConsole(files=loaded[1])

    def tearDown(self):
        self.console.stop()
        shutil.rmtree(self.dir)
        shutil.rmtree(self.outside)

    def test_serves_the_report_and_its_pictures_only(self):
        listed = [f['name'] for f in self.console.console.files.listing()]
        self.assertEqual(listed, ['report.json', 'top.png'])
        status, data = self.console.request('GET', '/api/files/report.json')
        self.assertEqual(status, 200)
        self.assertEqual(json.loads(data)['ended_by'], 'coverage')
        self.assertEqual(self.console.request('GET', '/api/files/top.png'), (200, b'\x89PNG top'))

    def test_no_path_traversal(self):
        for path in ('/api/files/..%2f..%2f..%2fetc%2fpasswd', '/api/files/../../etc/passwd',
                     '/api/files/%2e%2e', '/api/files/passwd', '/api/files/secret.txt', '/api/files/run.json',
                     '/api/files/', '/api/files/run_images%2ftop.png'):
            with self.subTest(path=path):
                status, data = self.console.request('GET', path)
                self.assertIn(status, (400, 403, 404))
                self.assertNotIn(b'not of this run', data)
                self.assertNotIn(b'root:', data)
        self.assertTrue(self.console.alive())

    def test_no_symlink_escape(self):
        self.assertEqual(self.console.request('GET', '/api/files/escape.png')[0], 404)
        # a listed file swapped for a link after the listing is refused too
        top = os.path.join(self.images, 'top.png')
        os.remove(top)
        os.symlink(os.path.join(self.outside, 'secret.txt'), top)
        status, data = self.console.request('GET', '/api/files/top.png')
        self.assertEqual(status, 404)
        self.assertNotIn(b'not of this run', data)

    def test_a_previous_runs_report_is_not_offered(self):
        self.assertIsNone(load_report(self.report, self.images, time.time() + 60))


class SlowClients(unittest.TestCase):
    def test_a_client_that_never_reads_blocks_neither_the_callbacks_nor_the_others(self):
        console = RunningConsole(robots=6, slow_client_timeout=3.0)
        try:
            # a big grid, so the frames fill the slow client's socket buffers quickly
            console.state.set_grid(256, 256, 1.0, 0.0, 0.0, [50] * (256 * 256))
            stuck = websocket_connect(console.port)
            stuck.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            vanished = websocket_connect(console.port)
            vanished.close()
            done = threading.Event()
            updates = [0]

            def ros_callbacks():  # what the rospy threads do: state updates, as fast as they come
                for k in range(3000):
                    console.state.set_pose(k % 6, 0.01 * k, 0.0, 1.0)
                    console.state.set_grid(256, 256, 1.0, 0.0, 0.0, [k % 100] * (256 * 256)) if k % 100 == 0 \
                        else None
                    updates[0] += 1
                done.set()

            threading.Thread(target=ros_callbacks, daemon=True).start()
            # generous for a loaded machine; a blocked callback would never finish
            self.assertTrue(done.wait(120), 'the callbacks were held up after %d updates' % updates[0])
            self.assertTrue(console.alive())
            live = websocket_connect(console.port)
            opcode, data = read_frame(live)
            self.assertEqual(opcode, 0x1)
            self.assertEqual(json.loads(data)['robots'], 6)
            live.close()
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline and len(console.console.clients) > 0:
                console.state.set_pose(0, time.monotonic(), 0.0, 1.0)
                time.sleep(0.2)
            self.assertEqual(len(console.console.clients), 0, 'the stuck client is dropped after its timeout')
            stuck.close()
        finally:
            console.stop()


if __name__ == '__main__':
    unittest.main()
