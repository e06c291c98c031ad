"""The ground-station console's web server (issue 14): tornado, no ROS.

Routes
  GET  /                    the page (web/console/index.html); /console.js, /console.css
  GET  /api/state           the run's snapshot (ConsoleState.snapshot), JSON
  GET  /ws                  WebSocket: a snapshot whenever the run changed (at most every push_period s)
  POST /api/command         {"command": "hold", "robot": 2}: a mission command, relayed to the mission node
  GET  /api/files/NAME      the run's report JSON and pictures, once the run is over

Secure by default
  - Binds 127.0.0.1 unless told otherwise. Bound to any other address it requires a token.
  - Every POST /api/command needs the token in the X-Console-Token header (never a cookie or the URL) and a
    JSON body: a cross-site form cannot set either, and no CORS header is ever sent, so it is CSRF-proof.
  - Reading (/api/state, /api/files, /ws) is open on loopback only; elsewhere it needs the token too (the
    header, or as the WebSocket's first message {"token": ...}). On loopback the Host header must name the
    loopback address (no DNS rebinding).
  - Files: only the names the run's report lists, resolved without following a symbolic link out of the
    run's folders (see RunFiles).
  - Bad requests get 4xx and the server stays up; a WebSocket client that does not read is skipped (one
    pending frame at most) and closed after slow_client_timeout s; nothing here blocks the ROS callbacks.
"""

import asyncio
import hmac
import ipaddress
import json
import os
import re
import secrets
import stat
import time
from concurrent.futures import ThreadPoolExecutor

import tornado.httpserver
import tornado.ioloop
import tornado.netutil
import tornado.web
import tornado.websocket

from console_state import COMMANDS

TOKEN_HEADER = 'X-Console-Token'
MAX_COMMAND_BODY = 4096  # [bytes]; larger bodies get 413
MAX_HTTP_BODY = 1 << 20  # [bytes]; the HTTP server refuses a larger Content-Length outright (400, closed)
FILE_NAME = re.compile(r'^[A-Za-z0-9][A-Za-z0-9._-]{0,127}$')
STATIC_FILES = {'': ('index.html', 'text/html; charset=utf-8'),
                'console.js': ('console.js', 'application/javascript; charset=utf-8'),
                'console.css': ('console.css', 'text/css; charset=utf-8')}


def is_loopback(address):
    try:
        return ipaddress.ip_address(address).is_loopback
    except ValueError:
        return address == 'localhost'


def new_token():
    return secrets.token_urlsafe(24)


class RunFiles:
    """The files of one run the console may serve: the report and the pictures it lists.

    A listed file is served only when its real path (symbolic links resolved) lies inside one of the allowed
    folders (the report's folder and the images folder) and it is a regular file; it is opened with
    O_NOFOLLOW, so a link swapped in after the check is refused too.
    """

    def __init__(self, allowed_dirs):
        self._dirs = [os.path.realpath(d) for d in allowed_dirs if d]
        self._files = {}  # served name -> path

    def _inside(self, path):
        real = os.path.realpath(path)
        return any(real == os.path.join(d, os.path.basename(real)) or real.startswith(d + os.sep)
                   for d in self._dirs) and os.path.isfile(real)

    def add(self, path, name=None):
        """Lists path under name (default its base name); returns False (not listed) when it is refused."""
        name = name or os.path.basename(path)
        if not FILE_NAME.match(name) or not self._inside(path):
            return False
        self._files[name] = path
        return True

    def listing(self):
        out = []
        for name, path in sorted(self._files.items()):
            try:
                out.append({'name': name, 'size': os.path.getsize(path)})
            except OSError:
                pass
        return out

    def read(self, name):
        """The file's bytes, or None when name is not listed or no longer safe to serve."""
        path = self._files.get(name)
        if path is None or not self._inside(path):
            return None
        try:
            fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW)
        except OSError:
            return None
        with os.fdopen(fd, 'rb') as f:
            if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
                return None
            return f.read()


def load_report(report_path, images_dir, not_before):
    """(report dict, RunFiles) once the run's report exists, is JSON and was written at or after not_before
    [s since the epoch], else None. RunFiles lists the report and the pictures of its "images" that lie in
    images_dir or the report's folder."""
    try:
        if os.path.getmtime(report_path) < not_before:
            return None  # a previous run's
        with open(report_path, 'rb') as f:
            report = json.loads(f.read().decode('utf-8'))
    except (OSError, ValueError, UnicodeDecodeError):
        return None
    if not isinstance(report, dict):
        return None
    files = RunFiles([os.path.dirname(os.path.abspath(report_path)), images_dir])
    files.add(report_path, 'report.json')
    images = report.get('images', [])
    for path in images if isinstance(images, list) else []:
        if isinstance(path, str):
            files.add(path)
    return report, files


class ConsoleOptions:
    def __init__(self, address='127.0.0.1', port=0, token='', web_dir='', push_period=0.25,
                 slow_client_timeout=10.0):
        self.address = address
        self.port = port
        self.loopback = is_loopback(address)
        if not token:
            token = new_token()
        self.token = token
        self.web_dir = web_dir
        self.push_period = push_period
        self.slow_client_timeout = slow_client_timeout


class _Base(tornado.web.RequestHandler):
    def initialize(self, console):
        self.console = console

    def set_default_headers(self):
        self.set_header('X-Content-Type-Options', 'nosniff')
        self.set_header('Cache-Control', 'no-store')
        self.set_header('Referrer-Policy', 'no-referrer')

    def prepare(self):
        if not self.console.host_allowed(self.request.host):
            raise tornado.web.HTTPError(403, reason='Host not allowed')

    def token_ok(self):
        given = self.request.headers.get(TOKEN_HEADER, '')
        return hmac.compare_digest(given.encode(), self.console.options.token.encode())

    def require_read(self):
        if not self.console.options.loopback and not self.token_ok():
            raise tornado.web.HTTPError(401, reason='token needed')

    def write_error(self, status_code, **kwargs):
        self.set_header('Content-Type', 'application/json')
        self.finish(json.dumps({'error': self._reason}))


class StaticHandler(_Base):
    def get(self, name):
        entry = STATIC_FILES.get(name)
        if entry is None:
            raise tornado.web.HTTPError(404)
        with open(os.path.join(self.console.options.web_dir, entry[0]), 'rb') as f:
            body = f.read()
        self.set_header('Content-Type', entry[1])
        self.set_header('Content-Security-Policy',
                        "default-src 'self'; connect-src 'self' ws: wss:; img-src 'self' data:; "
                        "frame-ancestors 'none'")
        self.set_header('X-Frame-Options', 'DENY')
        self.write(body)


class StateHandler(_Base):
    def get(self):
        self.require_read()
        self.set_header('Content-Type', 'application/json')
        self.write(json.dumps(self.console.state.snapshot()))


class FileHandler(_Base):
    def get(self, name):
        self.require_read()
        body = self.console.files.read(name)
        if body is None:
            raise tornado.web.HTTPError(404, reason='no such file of this run')
        content_type = 'application/json' if name.endswith('.json') else \
            'image/png' if name.endswith('.png') else 'application/octet-stream'
        self.set_header('Content-Type', content_type)
        self.set_header('Content-Disposition', 'attachment; filename="%s"' % name)
        self.write(body)


class CommandHandler(_Base):
    async def post(self):
        if not self.token_ok():
            raise tornado.web.HTTPError(401, reason='the %s header with the console token is needed' %
                                        TOKEN_HEADER)
        if len(self.request.body) > MAX_COMMAND_BODY:
            raise tornado.web.HTTPError(413, reason='body over %d bytes' % MAX_COMMAND_BODY)
        if not self.request.headers.get('Content-Type', '').startswith('application/json'):
            raise tornado.web.HTTPError(415, reason='send application/json')
        try:
            request = json.loads(self.request.body.decode('utf-8'))
        except (ValueError, UnicodeDecodeError):
            raise tornado.web.HTTPError(400, reason='the body is not JSON')
        if not isinstance(request, dict):
            raise tornado.web.HTTPError(400, reason='the body must be a JSON object')
        command = request.get('command')
        if command not in COMMANDS:
            raise tornado.web.HTTPError(400, reason='command must be one of: %s' % ', '.join(COMMANDS))
        robot = request.get('robot', -1)
        if command == 'replan_without':
            robots = self.console.state.robots
            if not isinstance(robot, int) or isinstance(robot, bool) or not 0 <= robot < robots:
                raise tornado.web.HTTPError(400, reason='robot must be a drone id 0..%d' % (robots - 1))
        else:
            robot = -1
        if self.console.state.ended:
            raise tornado.web.HTTPError(409, reason='the run is over')
        loop = asyncio.get_running_loop()
        try:
            accepted, message, plan_id = await loop.run_in_executor(
                self.console.executor, self.console.command_sink, command, robot)
        except Exception as e:  # the mission node is gone or does not answer
            raise tornado.web.HTTPError(503, reason='mission node unreachable: %s' % e)
        command_id = self.console.state.command_sent(command, robot, accepted, message, plan_id)
        self.set_status(202 if accepted else 409)
        self.set_header('Content-Type', 'application/json')
        self.write(json.dumps({'id': command_id, 'accepted': accepted, 'message': message}))


class NotFoundHandler(_Base):
    def prepare(self):
        super().prepare()
        raise tornado.web.HTTPError(404, reason='unknown route')


class LiveHandler(tornado.websocket.WebSocketHandler):
    """Pushes snapshots; never more than one frame pending per client."""

    def initialize(self, console):
        self.console = console
        self.authorized = console.options.loopback
        self.pending = None
        self.pending_since = None
        self.sent_grid_version = -1
        self.sent_version = -1

    def prepare(self):
        if not self.console.host_allowed(self.request.host):
            raise tornado.web.HTTPError(403, reason='Host not allowed')

    def open(self):
        self.console.clients.add(self)
        if self.authorized:
            self.console.push_to(self)

    def on_message(self, message):
        if self.authorized:
            return
        try:
            token = json.loads(message).get('token', '')
        except (ValueError, AttributeError):
            token = ''
        if isinstance(token, str) and hmac.compare_digest(token.encode(), self.console.options.token.encode()):
            self.authorized = True
            self.console.push_to(self)
        else:
            self.close(4401, 'token needed')

    def on_close(self):
        self.console.clients.discard(self)


class Console:
    """The tornado application around a ConsoleState; command_sink(command, robot) -> (accepted, msg, plan)."""

    def __init__(self, state, options, command_sink, files):
        self.state = state
        self.options = options
        self.command_sink = command_sink
        self.files = files
        self.clients = set()
        self.executor = ThreadPoolExecutor(max_workers=2)
        self.server = None
        self.port = None
        self.loop = None
        handlers = [
            (r'/api/state', StateHandler, {'console': self}),
            (r'/api/command', CommandHandler, {'console': self}),
            (r'/api/files/([^/]*)', FileHandler, {'console': self}),
            (r'/ws', LiveHandler, {'console': self}),
            (r'/(|console\.js|console\.css)', StaticHandler, {'console': self}),
        ]
        self.app = tornado.web.Application(handlers, default_handler_class=NotFoundHandler,
                                           default_handler_args={'console': self}, websocket_ping_interval=5,
                                           websocket_max_message_size=4096)

    def host_allowed(self, host):
        if not self.options.loopback:
            return True
        name = host.rsplit(':', 1)[0] if not host.endswith(']') else host
        return name in ('127.0.0.1', 'localhost', '[::1]') or name.startswith('127.')

    def listen(self):
        """Binds; returns the port (options.port 0: a free one). Call from the loop's thread."""
        self.server = tornado.httpserver.HTTPServer(self.app, max_body_size=MAX_HTTP_BODY,
                                                    idle_connection_timeout=60, body_timeout=10)
        sockets = tornado.netutil.bind_sockets(self.options.port, self.options.address)
        self.server.add_sockets(sockets)
        self.port = sockets[0].getsockname()[1]
        self.loop = tornado.ioloop.IOLoop.current()
        tornado.ioloop.PeriodicCallback(self.push_all, self.options.push_period * 1000).start()
        tornado.ioloop.PeriodicCallback(self.state.tick, 250).start()
        return self.port

    def url(self):
        host = self.options.address if self.options.address not in ('0.0.0.0', '::') else '127.0.0.1'
        return 'http://%s:%d/' % (host, self.port)

    def push_all(self):
        for client in list(self.clients):
            if client.authorized and client.sent_version != self.state.version:
                self.push_to(client)

    def push_to(self, client):
        now = time.monotonic()
        if client.pending is not None and not client.pending.done():
            if now - client.pending_since > self.options.slow_client_timeout:
                self.clients.discard(client)
                client.close(1008, 'too slow')
            return  # one frame pending at most: a slow client gets fewer frames, nobody waits
        version, grid_version = self.state.version, self.state.grid_version
        snap = self.state.snapshot(with_grid=grid_version != client.sent_grid_version)
        try:
            client.pending = client.write_message(json.dumps(snap))
        except tornado.websocket.WebSocketClosedError:
            self.clients.discard(client)
            return
        client.pending_since = now
        client.sent_version = version
        if 'grid' in snap:
            client.sent_grid_version = grid_version

    def stop(self):
        if self.server is not None:
            self.server.stop()
        for client in list(self.clients):
            client.close()
        self.executor.shutdown(wait=False)
