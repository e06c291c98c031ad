#!/usr/bin/python3
"""ctest console_browser_test (issue 14 item 5): the ground-station console in a real browser during a kinematic
online run. Debian's chromium, headless, driven by chromium-driver through python3-selenium. If the browser
cannot start, the test FAILS (it never skips).

It launches online.launch (sim:=kinematic, 4 quads on maps/city_20x20.txt, console:=true on a free port) and
checks, on the page:
  - the drones move (distance flown rises) and the coverage figure rises;
  - a control without the token is refused (401) and changes nothing;
  - "hold all" stops them: the page shows the command confirmed within HOLD_STOP_LIMIT s of wall time and the
    distances then stay put; "resume" restarts them (confirmed, distances rise again);
  - the run ends with the report downloadable from the page's link.

usage: browser_test.py --build BUILD_DIR [--screenshot PNG]  (the PNG is kept, e.g. docs/img/console.png)
Environment: SWARM_COVERAGE_CHROMIUM (the browser, default /usr/bin/chromium).
"""

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest
import urllib.request

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = None
SCREENSHOT = None
TOKEN = 'browser-test-token-42'
# Wall-time limits, generous: the machine may be shared by several builds.
START_LIMIT = 240.0      # [s] until the console answers and the drones fly
HOLD_STOP_LIMIT = 30.0   # [s] from the click on "hold all" until the page shows it confirmed (poses still)
RESUME_LIMIT = 30.0      # [s] from the click on "resume" until the page shows it confirmed (a drone moved)
END_LIMIT = 600.0        # [s] until the report is offered


def read_text(path):
    with open(path) as f:
        return f.read()


def wait_for(what, limit, probe, period=0.5):
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline:
        value = probe()
        if value:
            return value
        time.sleep(period)
    raise AssertionError('%s: not within %.0f s' % (what, limit))


class ConsoleInBrowser(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='console_browser_')
        cls.url_file = os.path.join(cls.tmp, 'url.txt')
        cls.report = os.path.join(cls.tmp, 'run.json')
        env = dict(os.environ, SWARM_COVERAGE_BUILD=BUILD, ROS_HOME=os.path.join(cls.tmp, 'ros_home'))
        cls.log = open(os.path.join(cls.tmp, 'launch.log'), 'w')
        cls.launch = subprocess.Popen(
            [os.path.join(SOURCE, 'scripts', 'ros'), '--own-master', 'roslaunch', 'swarm_coverage', 'online.launch',
             'map:=%s' % os.path.join(SOURCE, 'maps', 'city_20x20.txt'), 'robots:=4', 'sim:=kinematic',
             'rate_factor:=2', 'allow_unreachable:=true', 'report:=%s' % cls.report, 'console:=true',
             'console_port:=0', 'console_token:=%s' % TOKEN, 'console_url_file:=%s' % cls.url_file,
             'console_linger:=120', 'timeout:=1200'],
            stdout=cls.log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        cls.driver = None
        try:
            cls.url = wait_for('the console URL file', START_LIMIT,
                               lambda: os.path.exists(cls.url_file) and read_text(cls.url_file).split()[0])
            cls.driver = cls.start_browser()
        except BaseException:
            cls.tearDownClass()
            raise

    @classmethod
    def start_browser(cls):
        # Imported here so that a missing selenium fails this test with its reason, as a browser that cannot
        # start does.
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
        options = webdriver.ChromeOptions()
        options.binary_location = os.environ.get('SWARM_COVERAGE_CHROMIUM', '/usr/bin/chromium')
        for arg in ('--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
                    '--window-size=1400,1000', '--user-data-dir=' + os.path.join(cls.tmp, 'chromium')):
            options.add_argument(arg)
        driver = webdriver.Chrome(service=Service('/usr/bin/chromedriver'), options=options)
        driver.set_page_load_timeout(120)
        driver.set_script_timeout(60)
        return driver

    @classmethod
    def tearDownClass(cls):
        if cls.driver is not None:
            cls.driver.quit()
        if cls.launch.poll() is None:
            os.killpg(cls.launch.pid, signal.SIGINT)
            try:
                cls.launch.wait(60)
            except subprocess.TimeoutExpired:
                os.killpg(cls.launch.pid, signal.SIGKILL)
                cls.launch.wait()
        cls.log.close()
        # the browser profile is large; the launch log and the screenshots stay for a look after a failure
        shutil.rmtree(os.path.join(cls.tmp, 'chromium'), ignore_errors=True)
        print('console_browser_test: launch log and screenshots in %s' % cls.tmp)

    # ---- reading the page ---------------------------------------------------------------------------------
    def page(self):
        """What the page shows: coverage [%], each drone's distance [m] and status, the commands' states. Read
        from the DOM in one script call (the page redraws its tables on every update)."""
        shown = self.driver.execute_script("""
            const rows = [...document.querySelectorAll('#drones tbody tr')].map(
                (tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent));
            const commands = [...document.querySelectorAll('#commands li')].map(
                (li) => [li.dataset.command, li.dataset.state]);
            return {coverage: document.getElementById('coverage').textContent, rows: rows, commands: commands};""")
        drones = [{'status': cells[1], 'distance': float(cells[2].split()[0])} for cells in shown['rows']]
        match = re.match(r'([0-9.]+) %', shown['coverage'])
        return {'coverage': float(match.group(1)) if match else None, 'drones': drones,
                'commands': [tuple(c) for c in shown['commands']]}

    def distances(self):
        return [d['distance'] for d in self.page()['drones']]

    def click(self, command):
        from selenium.webdriver.common.by import By
        self.driver.find_element(By.CSS_SELECTOR, 'button[data-command="%s"]' % command).click()

    def command_state(self, command):
        states = [s for c, s in self.page()['commands'] if c == command]
        return states[0] if states else None  # the newest first

    def set_token(self, token):
        from selenium.webdriver.common.by import By
        field = self.driver.find_element(By.ID, 'token')
        field.clear()
        field.send_keys(token)

    def last_http_status(self):
        from selenium.webdriver.common.by import By
        return self.driver.find_element(By.ID, 'command-status').get_attribute('data-http-status')

    # ---- the test -----------------------------------------------------------------------------------------
    def test_console_during_a_run(self):
        d = self.driver
        d.get(self.url)
        self.assertEqual(d.title, 'swarm_coverage ground station')
        first = wait_for('4 drones with a pose and a coverage figure', START_LIMIT,
                         lambda: (lambda p: p if p['coverage'] is not None and len(p['drones']) == 4 and
                                  all(x['status'] != 'waiting' for x in p['drones']) else None)(self.page()))
        moved = wait_for('the drones move and the coverage rises', START_LIMIT,
                         lambda: (lambda p: p if p['coverage'] > first['coverage'] and
                                  sum(x['distance'] for x in p['drones']) >
                                  sum(x['distance'] for x in first['drones']) + 1.0 else None)(self.page()))
        self.assertTrue(all(x['status'] == 'flying' for x in moved['drones']), moved)

        # a control without the token is refused, and the drones go on
        self.set_token('')
        self.click('hold')
        self.assertEqual(wait_for('the answer to a control without token', 60, self.last_http_status), '401')
        self.assertIsNone(self.command_state('hold'), 'a refused request reaches no mission node')
        before = sum(self.distances())
        wait_for('the drones still move after the refused hold', 60, lambda: sum(self.distances()) > before + 0.5)

        # hold all: confirmed (every pose still) within HOLD_STOP_LIMIT, and the poses then stay put
        self.set_token(TOKEN)
        clicked = time.monotonic()
        self.click('hold')
        wait_for('"hold all" confirmed', HOLD_STOP_LIMIT, lambda: self.command_state('hold') == 'confirmed')
        print('hold all confirmed %.1f s after the click (limit %.0f s)' % (time.monotonic() - clicked,
                                                                          HOLD_STOP_LIMIT))
        self.assertEqual(self.last_http_status(), '202')
        held = self.distances()
        coverage_held = self.page()['coverage']
        time.sleep(3.0)
        still = self.distances()
        for a, b in zip(held, still):
            self.assertLess(b - a, 0.1, 'a drone moved while held: %s -> %s' % (held, still))
        self.assertEqual(self.page()['coverage'], coverage_held)
        self.assertTrue(all(x['status'] == 'holding' for x in self.page()['drones']))

        # resume: confirmed, and the drones fly on
        self.click('resume')
        wait_for('"resume" confirmed', RESUME_LIMIT, lambda: self.command_state('resume') == 'confirmed')
        wait_for('the drones fly again', RESUME_LIMIT, lambda: sum(self.distances()) > sum(still) + 1.0)
        time.sleep(2.0)
        d.save_screenshot(os.path.join(self.tmp, 'console_mid_run.png'))
        if SCREENSHOT:  # mid-run: trails, the heat map filling up, the commands confirmed
            d.save_screenshot(SCREENSHOT)

        # the run ends with the report downloadable from the page
        from selenium.webdriver.common.by import By
        link = wait_for('the report link', END_LIMIT, lambda: [
            a for a in d.find_elements(By.CSS_SELECTOR, '#downloads a') if a.text.startswith('report.json')])
        href = link[0].get_attribute('href')
        with urllib.request.urlopen(href, timeout=60) as response:
            self.assertEqual(response.status, 200)
            report = json.loads(response.read().decode())
        self.assertTrue(report['coverage']['complete'])
        self.assertEqual(report['ended_by'], 'coverage')
        self.assertEqual(len(report['robots']), 4)
        page = self.page()
        self.assertEqual(page['coverage'], 100.0)
        self.assertTrue(all(x['status'] == 'done' for x in page['drones']), page)
        d.save_screenshot(os.path.join(self.tmp, 'console_end.png'))


if __name__ == '__main__':
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--build', required=True, help='the build folder (devel/setup.bash)')
    parser.add_argument('--screenshot', help='keep a screenshot of the page at the end here')
    args, rest = parser.parse_known_args()
    BUILD = os.path.abspath(args.build)
    SCREENSHOT = os.path.abspath(args.screenshot) if args.screenshot else None
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
