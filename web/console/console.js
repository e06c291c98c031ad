// The ground-station page (issue 14): draws the snapshots the server pushes over /ws and sends the mission
// commands to /api/command with the token in the X-Console-Token header. Plain JS, nothing fetched from outside.
'use strict';

const COLOURS = ['#e31a1c', '#1f78b4', '#33a02c', '#ff7f00', '#6a3d9a', '#00a0a0', '#808080', '#c0407f'];
let grid = null;
let last = null;

function colourOf(id) { return COLOURS[id % COLOURS.length]; }

function heat(value) {  // 0..100 visits scaled (100: min_visits reached)
  if (value <= 0) return '#ffffff';
  const t = value / 100;  // light yellow (one visit short of nothing) -> orange (done)
  const r = Math.round(255 - 20 * t), g = Math.round(240 - 110 * t), b = Math.round(170 - 120 * t);
  return 'rgb(' + r + ',' + g + ',' + b + ')';
}

function draw(snap) {
  const canvas = document.getElementById('map');
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (!grid) { ctx.fillText('waiting for the count map…', 20, 20); return; }
  const w = grid.width, h = grid.height, res = grid.resolution;
  const cell = Math.max(1, Math.floor(Math.min(canvas.width / w, canvas.height / h)));
  const toPx = (x, y) => [(x - grid.origin[0]) / res * cell, (h - (y - grid.origin[1]) / res) * cell];
  for (let row = 0; row < h; ++row) {       // OccupancyGrid row 0 is the bottom
    for (let col = 0; col < w; ++col) {
      const v = grid.cells[row * w + col];
      ctx.fillStyle = v < 0 ? '#3a3a3a' : heat(v);
      ctx.fillRect(col * cell, (h - 1 - row) * cell, cell, cell);
    }
  }
  for (const d of snap.drones) {
    if (d.trail.length > 1) {  // a white casing under each trail keeps it visible on any heat colour
      for (const [style, width] of [['#ffffff', Math.max(3, cell / 4)], [colourOf(d.id), Math.max(1, cell / 8)]]) {
        ctx.strokeStyle = style; ctx.lineWidth = width; ctx.lineJoin = 'round'; ctx.beginPath();
        d.trail.forEach((p, k) => { const [x, y] = toPx(p[0], p[1]); if (k) ctx.lineTo(x, y); else ctx.moveTo(x, y); });
        ctx.stroke();
      }
    }
  }
  for (const d of snap.drones) {
    if (!d.position) continue;
    const [x, y] = toPx(d.position[0], d.position[1]);
    ctx.fillStyle = colourOf(d.id); ctx.beginPath(); ctx.arc(x, y, Math.max(4, cell / 3), 0, 2 * Math.PI); ctx.fill();
    ctx.fillStyle = '#000'; ctx.font = Math.max(10, cell / 2) + 'px sans-serif'; ctx.fillText(String(d.id), Math.min(x + cell / 3, canvas.width - cell / 2), Math.max(y - cell / 3, cell / 2));
  }
}

function text(el, value) { el.textContent = value; }

function render(snap) {
  if (snap.grid) grid = snap.grid;
  last = snap;
  text(document.getElementById('coverage'), (100 * snap.coverage).toFixed(1) + ' %');
  text(document.getElementById('elapsed'), snap.sim_elapsed_s.toFixed(0) + ' s sim / ' + snap.wall_elapsed_s.toFixed(0) + ' s wall');
  const body = document.querySelector('#drones tbody');
  body.replaceChildren();
  for (const d of snap.drones) {
    const tr = document.createElement('tr');
    tr.id = 'drone-' + d.id;
    const cells = [d.id, d.status, d.distance_m.toFixed(1) + ' m',
                   (d.battery === null ? 'n/a' : Math.round(100 * d.battery) + ' %') + (d.voltage === null ? '' : ' ' + d.voltage.toFixed(1) + ' V'),
                   d.position ? d.position[2].toFixed(1) + ' m' : '–'];
    cells.forEach((c, k) => {
      const td = document.createElement('td');
      if (k === 0) { const s = document.createElement('span'); s.className = 'swatch'; s.style.background = colourOf(d.id); td.appendChild(s); }
      td.appendChild(document.createTextNode(String(c)));
      if (k === 1) td.className = 'status-' + d.status.replace(' ', '-');
      tr.appendChild(td);
    });
    body.appendChild(tr);
  }
  const select = document.getElementById('replan-drone');
  if (select.options.length !== snap.robots) {
    select.replaceChildren();
    for (let i = 0; i < snap.robots; ++i) { const o = document.createElement('option'); o.value = i; o.textContent = 'drone ' + i; select.appendChild(o); }
  }
  const commands = document.getElementById('commands');
  commands.replaceChildren();
  for (const c of snap.commands.slice().reverse()) {
    const li = document.createElement('li');
    li.className = 'state-' + c.state;
    li.dataset.command = c.command; li.dataset.state = c.state;
    li.textContent = (c.command === 'replan_without' ? 'replan without drone ' + c.robot : c.command) + ': ' + c.state +
      (c.confirmed_after_s !== undefined ? ' after ' + c.confirmed_after_s + ' s' : '') + (c.message ? ' (' + c.message + ')' : '');
    commands.appendChild(li);
  }
  const events = document.getElementById('events');
  events.replaceChildren();
  for (const e of snap.events.slice().reverse()) {
    const li = document.createElement('li');
    li.textContent = '[' + e.sim_s.toFixed(0) + ' s] ' + e.text;
    events.appendChild(li);
  }
  const downloads = document.getElementById('downloads');
  if (snap.report && !downloads.dataset.done) {
    downloads.dataset.done = '1';
    downloads.replaceChildren();
    const p = document.createElement('p');
    p.textContent = 'run over: ' + snap.report.ended_by + ', coverage ' + (snap.report.complete ? 'complete' : 'incomplete');
    downloads.appendChild(p);
    const ul = document.createElement('ul');
    for (const f of snap.report.files) {
      const li = document.createElement('li'); const a = document.createElement('a');
      a.href = 'api/files/' + encodeURIComponent(f.name); a.textContent = f.name + ' (' + f.size + ' bytes)'; a.download = f.name;
      li.appendChild(a); ul.appendChild(li);
    }
    downloads.appendChild(ul);
  }
  draw(snap);
}

function token() { return document.getElementById('token').value.trim(); }

function connect() {
  const ws = new WebSocket((location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws');
  const link = document.getElementById('link');
  ws.onopen = () => { text(link, 'live'); if (token()) ws.send(JSON.stringify({token: token()})); };
  ws.onmessage = (m) => render(JSON.parse(m.data));
  ws.onclose = () => { text(link, 'reconnecting…'); setTimeout(connect, 1000); };
}

async function send(command) {
  const status = document.getElementById('command-status');
  const robot = Number(document.getElementById('replan-drone').value);
  try {
    const r = await fetch('api/command', {method: 'POST', headers: {'Content-Type': 'application/json', 'X-Console-Token': token()},
                                          body: JSON.stringify(command === 'replan_without' ? {command, robot} : {command})});
    const answer = await r.json();
    status.textContent = command + ': ' + r.status + ' ' + (answer.message || answer.error || '');
    status.dataset.httpStatus = String(r.status);
  } catch (e) {
    status.textContent = command + ': ' + e;
  }
}

document.getElementById('token').value = sessionStorage.getItem('console-token') || '';
document.getElementById('token').addEventListener('change', () => sessionStorage.setItem('console-token', token()));
document.querySelectorAll('button[data-command]').forEach((b) => b.addEventListener('click', () => send(b.dataset.command)));
connect();
