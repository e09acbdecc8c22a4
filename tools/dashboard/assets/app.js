// The operator's dashboard page: plain ES module, no build step. It draws each run's road
// network once per step (regions shaded by background volume) and its fleet every animation
// frame (positions interpolated between decision steps), with the step's figures beside it and
// the runs' curves below. ?run=ID shows one run, ?compare=ID,ID two side by side on one clock.

const STATUS_COLOURS = {
  parked: '#7f8c8d', cruising: '#16a085', rebalancing: '#8e44ad', 'to-pickup': '#e67e22', occupied: '#2471a3',
};
// Runs in black and red, apart from the status and duty colours.
const RUN_COLOURS = ['#222222', '#d62728'];
const DUTIES = [
  ['occupied', 'occupied_co2_kg', '#2471a3'], ['to pickup', 'to_pickup_co2_kg', '#e67e22'],
  ['rebalancing', 'rebalancing_co2_kg', '#8e44ad'], ['idle', 'idle_co2_kg', '#16a085'],
];

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);

// What tests and the figures script read: the page's own state, never a second computation.
const dashboard = {
  ready: false, views: [], position: 0, playing: false, fps: 0, error: null,
  frameCount() { return Math.max(0, ...this.views.map((v) => v.frames.length)); },
  setFrame(i) { setPosition(i); },
  play(on = true) { setPlaying(on); },
};
window.starDashboard = dashboard;

function clock(seconds) {
  const s = Math.max(0, Math.round(seconds));
  const pad = (n) => String(n).padStart(2, '0');
  return `${pad(Math.floor(s / 3600) % 24)}:${pad(Math.floor(s / 60) % 60)}:${pad(s % 60)}`;
}

async function getJson(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${await response.text()}`);
  return response.json();
}

class View {
  constructor(run, network, frames, colour) {
    this.run = run;
    this.network = network;
    this.frames = frames;
    this.colour = colour;
    this.shown = -1;
    this.element = $('view-template').content.firstElementChild.cloneNode(true);
    this.element.dataset.run = run.id;
    const h = run.header;
    this.element.querySelector('.run-label').textContent = h
      ? `${h.policy} · fleet ${h.fleet_size} · seed ${h.seed} · idle ${h.idle_mode} · ${run.label}`
      : run.label;
    this.element.querySelector('.run-label').style.borderBottom = `3px solid ${colour}`;
    this.net = this.element.querySelector('canvas.net');
    this.fleet = this.element.querySelector('canvas.fleet');
    this.fields = Object.fromEntries(
      [...this.element.querySelectorAll('[data-field]')].map((e) => [e.dataset.field, e]));
    this.byId = [];
    this.fleet.addEventListener('mousemove', (e) => this.hover(e));
    this.fleet.addEventListener('mouseleave', () => { $('tooltip').hidden = true; this.hovered = null; });
  }

  resize() {
    for (const c of [this.net, this.fleet]) {
      const r = c.getBoundingClientRect();
      c.width = Math.max(1, Math.round(r.width * devicePixelRatio));
      c.height = Math.max(1, Math.round(r.height * devicePixelRatio));
    }
    const [x0, y0, x1, y1] = this.network.bounds;
    const pad = 10 * devicePixelRatio;
    const scale = Math.min((this.net.width - 2 * pad) / (x1 - x0 || 1), (this.net.height - 2 * pad) / (y1 - y0 || 1));
    const ox = (this.net.width - scale * (x1 - x0)) / 2;
    const oy = (this.net.height - scale * (y1 - y0)) / 2;
    // Network y grows north; the canvas's grows down.
    this.toScreen = (x, y) => [ox + (x - x0) * scale, this.net.height - oy - (y - y0) * scale];
    this.shown = -1;
  }

  frameAt(position) {
    return this.frames[Math.min(Math.floor(position), this.frames.length - 1)];
  }

  // The network, regions shaded by the step's background volume (darker: busier).
  drawNetwork(frame) {
    const g = this.net.getContext('2d');
    g.clearRect(0, 0, this.net.width, this.net.height);
    const volumes = !frame ? [] : $('shade').value === 'forecast' ? frame.record.forecast : frame.volumes;
    const top = Math.max(1e-9, ...volumes);
    g.lineWidth = Math.max(1, devicePixelRatio);
    const { edges, edge_regions: regions } = this.network;
    for (let i = 0; i < edges.length; i++) {
      const p = edges[i];
      const v = regions[i] >= 0 && volumes.length ? volumes[regions[i]] / top : 0;
      const grey = Math.round(205 - 150 * v);
      g.strokeStyle = `rgb(${grey},${grey},${Math.min(255, grey + 25)})`;
      g.beginPath();
      let [sx, sy] = this.toScreen(p[0], p[1]);
      g.moveTo(sx, sy);
      for (let k = 2; k < p.length; k += 2) {
        [sx, sy] = this.toScreen(p[k], p[k + 1]);
        g.lineTo(sx, sy);
      }
      g.stroke();
    }
  }

  // The fleet at a fractional position: each vehicle between its places at the two steps.
  drawFleet(position) {
    const i = Math.min(Math.floor(position), this.frames.length - 1);
    const frame = this.frames[i];
    if (!frame) return;
    if (i !== this.shown) {
      this.drawNetwork(frame);
      this.showFigures(frame);
      this.shown = i;
      const next = this.frames[i + 1];
      this.next = next ? new Map(next.vehicles.map((v) => [v.id, v])) : null;
    }
    const t = Math.min(1, Math.max(0, position - i));
    const g = this.fleet.getContext('2d');
    g.clearRect(0, 0, this.fleet.width, this.fleet.height);
    const r = 3 * devicePixelRatio;
    const W = this.run.header ? this.run.header.max_wait_s : 180;
    for (const q of frame.requests) {
      const [x, y] = this.toScreen(q.x, q.y);
      const late = Math.min(1, q.wait_s / W);
      g.strokeStyle = g.fillStyle = `rgb(${Math.round(230 + 25 * late)},${Math.round(190 * (1 - late))},40)`;
      if (q.assigned) g.strokeRect(x - r, y - r, 2 * r, 2 * r); else g.fillRect(x - r, y - r, 2 * r, 2 * r);
    }
    g.strokeStyle = STATUS_COLOURS.rebalancing;
    g.lineWidth = devicePixelRatio;
    for (const m of frame.moves) arrow(g, this.toScreen(...m.from), this.toScreen(...m.to));
    this.byId = [];
    for (const v of frame.vehicles) {
      const n = this.next && this.next.get(v.id);
      const x = n ? v.x + (n.x - v.x) * t : v.x;
      const y = n ? v.y + (n.y - v.y) * t : v.y;
      const [sx, sy] = this.toScreen(x, y);
      this.byId.push([sx, sy, v]);
      g.fillStyle = STATUS_COLOURS[v.status];
      g.beginPath();
      g.arc(sx, sy, r, 0, 2 * Math.PI);
      g.fill();
    }
    if (this.hovered) {
      const v = frame.vehicles.find((u) => u.id === this.hovered);
      if (v && v.stops.length) {
        g.strokeStyle = '#000';
        g.setLineDash([4, 3]);
        g.beginPath();
        g.moveTo(...this.toScreen(v.x, v.y));
        for (const s of v.stops) g.lineTo(...this.toScreen(s[0], s[1]));
        g.stroke();
        g.setLineDash([]);
      }
    }
  }

  showFigures(frame) {
    const rec = frame.record;
    const set = (k, v) => { if (this.fields[k]) this.fields[k].textContent = v; };
    set('clock', clock(frame.time_s));
    set('step', rec.step);
    set('vehicles', frame.vehicles.length);
    for (const [status, count] of Object.entries(frame.status_counts)) set(status, count);
    for (const k of ['requests_received', 'requests_served', 'requests_rejected', 'open_requests', 'rebalancing_moves']) set(k, rec[k]);
    set('fleet_co2_kg', rec.fleet_co2_kg.toFixed(4));
    set('dispatch_ms', rec.dispatch_ms.toFixed(1));
    set('service_rate', rec.requests_received ? (rec.requests_served / rec.requests_received).toFixed(3) : '–');
    set('co2_per_passenger', rec.requests_served ? (rec.fleet_co2_kg / rec.requests_served).toFixed(3) : '–');
    set('policy', frame.model_version ? `${frame.policy} (${frame.model_version})` : frame.policy);
    const fleet = frame.vehicles.length || 1;
    set('distance_per_vehicle', (rec.fleet_distance_km / fleet).toFixed(2));
    set('idle_km_per_vehicle', (rec.idle_km / fleet).toFixed(2));
    set('system_co2_per_request_kg', rec.system_co2_per_request_kg == null ? '–' : rec.system_co2_per_request_kg.toFixed(3));
    set('co2_per_passenger_km_kg', rec.co2_per_passenger_km_kg == null ? '–' : rec.co2_per_passenger_km_kg.toFixed(3));
    set('mean_wait_s', rec.mean_wait_s == null ? '–' : rec.mean_wait_s.toFixed(1));
    set('mean_delay_s', rec.mean_delay_s == null ? '–' : rec.mean_delay_s.toFixed(1));
  }

  hover(e) {
    const rect = this.fleet.getBoundingClientRect();
    const px = (e.clientX - rect.left) * devicePixelRatio;
    const py = (e.clientY - rect.top) * devicePixelRatio;
    let best = null;
    let bestD = (8 * devicePixelRatio) ** 2;
    for (const [x, y, v] of this.byId) {
      const d = (x - px) ** 2 + (y - py) ** 2;
      if (d < bestD) { best = v; bestD = d; }
    }
    const tip = $('tooltip');
    this.hovered = best && best.id;
    if (!best) { tip.hidden = true; return; }
    tip.hidden = false;
    tip.style.left = `${e.clientX + 12}px`;
    tip.style.top = `${e.clientY + 12}px`;
    tip.textContent = `${best.id}\n${best.status}, ${best.onboard} on board\n${best.stops.length} planned stops`;
  }
}

function arrow(g, [x0, y0], [x1, y1]) {
  const a = Math.atan2(y1 - y0, x1 - x0);
  const h = 6 * devicePixelRatio;
  g.beginPath();
  g.moveTo(x0, y0);
  g.lineTo(x1, y1);
  g.lineTo(x1 - h * Math.cos(a - 0.4), y1 - h * Math.sin(a - 0.4));
  g.moveTo(x1, y1);
  g.lineTo(x1 - h * Math.cos(a + 0.4), y1 - h * Math.sin(a + 0.4));
  g.stroke();
}

// A line chart of several series [{colour, points: [[t, v]]}], with the clock's position.
function lineChart(canvas, series, now) {
  const r = canvas.getBoundingClientRect();
  canvas.width = Math.max(1, Math.round(r.width * devicePixelRatio));
  canvas.height = Math.max(1, Math.round(r.height * devicePixelRatio));
  const g = canvas.getContext('2d');
  const points = series.flatMap((s) => s.points).filter(([, v]) => Number.isFinite(v));
  if (!points.length) return;
  const t0 = Math.min(...points.map((p) => p[0]));
  const t1 = Math.max(...points.map((p) => p[0]), t0 + 1);
  const v0 = Math.min(0, ...points.map((p) => p[1]));
  const v1 = Math.max(...points.map((p) => p[1]), v0 + 1e-9);
  const pad = 28 * devicePixelRatio;
  const X = (t) => pad + ((t - t0) / (t1 - t0)) * (canvas.width - pad - 6);
  const Y = (v) => canvas.height - 14 * devicePixelRatio - ((v - v0) / (v1 - v0)) * (canvas.height - 20 * devicePixelRatio);
  g.font = `${10 * devicePixelRatio}px sans-serif`;
  g.fillStyle = '#666';
  g.fillText(v1.toPrecision(3), 2, Y(v1) + 10 * devicePixelRatio);
  g.fillText(v0.toPrecision(3), 2, Y(v0));
  g.fillText(clock(t0), pad, canvas.height - 2);
  g.fillText(clock(t1), canvas.width - 50 * devicePixelRatio, canvas.height - 2);
  for (const s of series) {
    g.strokeStyle = s.colour;
    g.lineWidth = devicePixelRatio * (s.width || 1.5);
    g.beginPath();
    let first = true;
    for (const [t, v] of s.points) {
      if (!Number.isFinite(v)) continue;
      if (first) g.moveTo(X(t), Y(v)); else g.lineTo(X(t), Y(v));
      first = false;
    }
    g.stroke();
  }
  if (Number.isFinite(now)) {
    g.strokeStyle = '#999';
    g.setLineDash([3, 3]);
    g.beginPath();
    g.moveTo(X(now), 0);
    g.lineTo(X(now), canvas.height);
    g.stroke();
    g.setLineDash([]);
  }
}

function drawCharts() {
  const views = dashboard.views;
  const now = views[0] && views[0].frameAt(dashboard.position) ? views[0].frameAt(dashboard.position).time_s : NaN;
  const per = (f) => views.map((v) => ({ colour: v.colour, points: v.frames.map((fr) => [fr.time_s, f(fr.record)]) }));
  lineChart($('chart-service'), per((r) => (r.requests_received ? r.requests_served / r.requests_received : NaN)), now);
  lineChart($('chart-co2'), [
    ...per((r) => (r.requests_served ? r.fleet_co2_kg / r.requests_served : NaN)),
    ...per((r) => r.system_co2_per_request_kg ?? NaN).map((s) => ({ ...s, width: 0.7 })),
  ], now);
  lineChart($('chart-dispatch'), per((r) => r.dispatch_ms), now);
  // CO2 per step by duty: the first run by duty; a compared run's total beside it.
  const duty = [];
  views.forEach((v, n) => {
    const step = (key) => v.frames.map((fr, i) => [fr.time_s, i ? fr.record[key] - v.frames[i - 1].record[key] : fr.record[key]]);
    if (n === 0) for (const [, key, colour] of DUTIES) duty.push({ colour, points: step(key) });
    if (views.length > 1) duty.push({ colour: v.colour, width: 2.5, points: step('fleet_co2_kg') });
  });
  lineChart($('chart-duty'), duty, now);
  const fleetOf = (v) => (v.frames.length ? v.frames[v.frames.length - 1].vehicles.length : 1) || 1;
  const distance = [];
  const wait = [];
  for (const v of views) {
    const n = fleetOf(v);
    distance.push({ colour: v.colour, points: v.frames.map((fr) => [fr.time_s, fr.record.fleet_distance_km / n]) });
    distance.push({ colour: v.colour, width: 0.7, points: v.frames.map((fr) => [fr.time_s, fr.record.idle_km / n]) });
    wait.push({ colour: v.colour, points: v.frames.map((fr) => [fr.time_s, fr.record.mean_wait_s ?? NaN]) });
    wait.push({ colour: v.colour, width: 0.7, points: v.frames.map((fr) => [fr.time_s, fr.record.mean_delay_s ?? NaN]) });
  }
  lineChart($('chart-distance'), distance, now);
  lineChart($('chart-wait'), wait, now);
}

function setPosition(p) {
  const last = Math.max(0, dashboard.frameCount() - 1);
  dashboard.position = Math.min(Math.max(0, p), last);
  $('slider').max = last;
  $('slider').value = Math.floor(dashboard.position);
  const f = dashboard.views[0] && dashboard.views[0].frameAt(dashboard.position);
  $('clock').textContent = f ? `${clock(f.time_s)} · step ${f.record.step}` : '--:--:--';
  chartsDirty = true;
}

function setPlaying(on) {
  dashboard.playing = on;
  $('play').textContent = on ? '⏸' : '▶';
}

let chartsDirty = true;
let lastTick = performance.now();
let fpsCount = 0;
let fpsSince = performance.now();
function tick(now) {
  const dt = (now - lastTick) / 1000;
  lastTick = now;
  const last = dashboard.frameCount() - 1;
  if (dashboard.playing) {
    const p = dashboard.position + dt * Number($('speed').value);
    if (p >= last) { setPosition(last); if (!dashboard.views.some((v) => v.run.live && !v.run.finished)) setPlaying(false); }
    else setPosition(p);
  }
  for (const v of dashboard.views) v.drawFleet(dashboard.position);
  if (chartsDirty && Math.floor(dashboard.position) !== drawCharts.shown) {
    drawCharts();
    drawCharts.shown = Math.floor(dashboard.position);
  }
  chartsDirty = false;
  fpsCount += 1;
  if (now - fpsSince >= 1000) {
    dashboard.fps = (fpsCount * 1000) / (now - fpsSince);
    $('fps').textContent = `${dashboard.fps.toFixed(0)} frames/s`;
    fpsCount = 0;
    fpsSince = now;
  }
  requestAnimationFrame(tick);
}

async function openView(run, colour) {
  const [network, frames] = await Promise.all([
    getJson(`/api/runs/${encodeURIComponent(run.id)}/network`),
    getJson(`/api/runs/${encodeURIComponent(run.id)}/frames`),
  ]);
  const view = new View(run, network, frames, colour);
  if (run.live && !run.finished) {
    const feed = new EventSource(`/api/runs/${encodeURIComponent(run.id)}/live?from=${frames.length}`);
    feed.addEventListener('frame', (e) => {
      view.frames.push(JSON.parse(e.data));
      drawCharts.shown = -1;
      if ($('follow').checked) setPosition(view.frames.length - 1); else setPosition(dashboard.position);
    });
    feed.addEventListener('end', () => { run.finished = true; feed.close(); $('mode').textContent = 'finished'; });
  }
  return view;
}

// A live run's network exists once it has started: wait for it.
async function started(id) {
  for (;;) {
    const runs = await getJson('/api/runs');
    const run = runs.find((r) => r.id === id);
    if (!run) throw new Error(`no run ${id} on this dashboard`);
    if (run.header) return run;
    await new Promise((ok) => setTimeout(ok, 300));
  }
}

async function main() {
  const runs = await getJson('/api/runs');
  if (!runs.length) throw new Error('this dashboard has no runs');
  const ids = params.get('compare') ? params.get('compare').split(',') : [params.get('run') || runs[0].id];
  for (const select of [$('run-select'), $('compare-select')]) {
    for (const r of runs) select.add(new Option(r.label, r.id));
  }
  $('run-select').value = ids[0];
  $('compare-select').value = ids[1] || '';
  const go = () => {
    const a = $('run-select').value;
    const b = $('compare-select').value;
    location.search = b && b !== a ? `?compare=${a},${b}` : `?run=${a}`;
  };
  $('run-select').onchange = go;
  $('compare-select').onchange = go;
  const views = [];
  for (const [n, id] of ids.entries()) views.push(await openView(await started(id), RUN_COLOURS[n % 2]));
  dashboard.views = views;
  for (const v of views) $('views').append(v.element);
  $('legend').innerHTML = Object.entries(STATUS_COLOURS)
    .map(([s, c]) => `<span class="legend-run" style="background:${c}"></span>${s}`).join('');
  $('mode').textContent = views.some((v) => v.run.live && !v.run.finished) ? 'live' : 'replay';
  const resize = () => { for (const v of views) v.resize(); chartsDirty = true; drawCharts.shown = -1; };
  addEventListener('resize', resize);
  resize();
  $('slider').oninput = () => { $('follow').checked = false; setPosition(Number($('slider').value)); };
  $('play').onclick = () => setPlaying(!dashboard.playing);
  $('shade').onchange = () => { for (const v of views) v.shown = -1; };
  setPosition(views.some((v) => v.run.live) ? dashboard.frameCount() - 1 : 0);
  dashboard.ready = true;
  requestAnimationFrame(tick);
}

main().catch((e) => {
  dashboard.error = String(e);
  $('mode').textContent = `error: ${e.message}`;
});
