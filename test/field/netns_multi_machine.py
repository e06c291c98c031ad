#!/usr/bin/python3
"""Quads on board, on one machine (issue 12, docs/field.md "Quads on board"): two network namespaces made by this
test stand for the ground computer and the vehicles' companion computers, joined by a veth pair whose addresses
(10.231.K.1 and .2) exist only inside the namespaces. The ground namespace runs the ROS master, kernelNode,
field_bridge and the emulated vehicles (field_emulated.launch quads:=false); the other runs the two quadOffline
nodes (netns_quads.launch) with ROS_IP and ROS_MASTER_URI pointing across the veth. The run must complete and
verify, and the master must list the quads at the second namespace's address. The namespaces are removed at the
end. Where they cannot be made (not root, no `ip`, no CAP_NET_ADMIN) the test says so and exits 77, which ctest
reports as skipped.
usage: netns_multi_machine.py BUILD_DIR"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SKIP = 77
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PID = os.getpid()
K = PID % 250 + 1
GROUND, QUADS = 'swc_g%d' % PID, 'swc_q%d' % PID
VETH_G, VETH_Q = 'swcg%d' % (PID % 100000), 'swcq%d' % (PID % 100000)
IP_G, IP_Q = '10.231.%d.1' % K, '10.231.%d.2' % K


def ip(*args, check=True):
    return subprocess.run(['ip'] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, check=check)


def skip(reason):
    print('SKIPPED netns_multi_machine: %s' % reason)
    sys.stdout.flush()
    sys.exit(SKIP)


def make_namespaces():
    if os.geteuid() != 0:
        skip('needs root (CAP_NET_ADMIN) to create network namespaces')
    if shutil.which('ip') is None:
        skip('no `ip` command (iproute2)')
    made = ip('netns', 'add', GROUND, check=False)
    if made.returncode != 0:
        skip('cannot create a network namespace: %s' % made.stderr.strip())
    ip('netns', 'add', QUADS)
    ip('link', 'add', VETH_G, 'type', 'veth', 'peer', 'name', VETH_Q)
    ip('link', 'set', VETH_G, 'netns', GROUND)
    ip('link', 'set', VETH_Q, 'netns', QUADS)
    for ns, dev, address in ((GROUND, VETH_G, IP_G), (QUADS, VETH_Q, IP_Q)):
        ip('-n', ns, 'addr', 'add', address + '/24', 'dev', dev)
        ip('-n', ns, 'link', 'set', dev, 'up')
        ip('-n', ns, 'link', 'set', 'lo', 'up')


def remove_namespaces():
    for ns in (GROUND, QUADS):
        ip('netns', 'del', ns, check=False)  # its end of the veth pair goes with it


def in_ns(ns, own_ip, command, log, env):
    env = dict(env, ROS_IP=own_ip, ROS_MASTER_URI='http://%s:11311' % IP_G)
    return subprocess.Popen(['ip', 'netns', 'exec', ns] + command, stdout=log, stderr=subprocess.STDOUT, env=env,
                            start_new_session=True)


def stop(process, timeout=20):
    if process.poll() is not None:
        return
    os.killpg(process.pid, signal.SIGINT)
    try:
        process.wait(timeout)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()


def lookup(node, env):
    """The URI the master in GROUND has for `node`, or None."""
    code = ('import rosgraph, sys\ntry:\n    print(rosgraph.Master("/netns_test").lookupNode(sys.argv[1]))\n'
            'except Exception:\n    pass\n')
    out = subprocess.run(['ip', 'netns', 'exec', GROUND, '/usr/bin/python3', '-c', code, node],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, universal_newlines=True,
                         env=dict(env, ROS_IP=IP_G, ROS_MASTER_URI='http://%s:11311' % IP_G), timeout=30)
    return out.stdout.strip() or None


def main():
    if len(sys.argv) != 2:
        print(__doc__.split('usage: ')[1])
        return 2
    build = os.path.abspath(sys.argv[1])
    tmp = tempfile.mkdtemp(prefix='netns_multi_machine_')
    report = os.path.join(tmp, 'report.json')
    env = dict(os.environ, ROS_HOME=os.path.join(tmp, 'ros_home'), MAVLINK20='1',
               PYTHONPATH=os.pathsep.join(p for p in [os.path.join(build, 'pydeps'),
                                                      os.environ.get('PYTHONPATH', '')] if p))
    map_file = os.path.join(SOURCE, 'maps', 'omega2_6x6.txt')
    make_namespaces()
    ground = quads = None
    failures = []
    try:
        listed = ip('-o', 'addr', 'show').stdout
        if IP_G in listed or IP_Q in listed:
            failures.append('the veth addresses are visible outside the namespaces')
        with open(os.path.join(tmp, 'ground.log'), 'w') as glog, open(os.path.join(tmp, 'quads.log'), 'w') as qlog:
            ground = in_ns(GROUND, IP_G, ['roslaunch', 'swarm_coverage', 'field_emulated.launch', 'coverage:=offline',
                                          'robots:=2', 'starts:=0,35', 'quads:=false', 'map:=' + map_file,
                                          'report:=' + report, 'udp_base_port:=14870'], glog, env)
            quads = in_ns(QUADS, IP_Q, ['roslaunch', '--wait', os.path.join(SOURCE, 'test', 'field',
                                                                              'netns_quads.launch'),
                                        'map:=' + map_file], qlog, env)
            uris = {}
            deadline = time.time() + 300
            while time.time() < deadline and ground.poll() is None:
                for node in ('/quad_0_offline', '/quad_1_offline'):
                    if node not in uris:
                        uri = lookup(node, env)
                        if uri:
                            uris[node] = uri
                time.sleep(1.0)
            if ground.poll() is None:
                failures.append('the run did not end within 300 s')
            for node in ('/quad_0_offline', '/quad_1_offline'):
                uri = uris.get(node)
                print('%s registered at %s' % (node, uri))
                if not uri or '//%s:' % IP_Q not in uri:
                    failures.append('%s is not at the quads namespace address %s: %s' % (node, IP_Q, uri))
        if not os.path.exists(report):
            failures.append('no report at %s' % report)
        else:
            with open(report) as f:
                r = json.load(f)
            print('report: complete %s, ended_by %s, max_length %d, field: %d datagrams, %d lost' % (
                r['coverage']['complete'], r['ended_by'], r['metrics']['max_length'],
                r['field']['datagrams_received'], r['field']['vehicles_lost']))
            if not r['coverage']['complete'] or r['ended_by'] != 'coverage' or r['field']['vehicles_lost'] != 0:
                failures.append('the run did not complete cleanly')
            seen = set(v for rb in r['robots'] for v in rb['path'])
            if len(seen) != r['map']['free_cells']:
                failures.append('%d of %d free cells on the paths' % (len(seen), r['map']['free_cells']))
    finally:
        for process in (quads, ground):
            if process is not None:
                stop(process)
        remove_namespaces()
    left = ip('netns', 'list').stdout
    if GROUND in left or QUADS in left:
        failures.append('namespaces left behind: %s' % left)
    for failure in failures:
        print('FAILED: ' + failure)
    if failures:
        print('logs in %s' % tmp)
        return 1
    shutil.rmtree(tmp, ignore_errors=True)
    print('netns_multi_machine: passed')
    return 0


if __name__ == '__main__':
    sys.exit(main())
