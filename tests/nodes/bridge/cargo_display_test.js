// The cargo display (signalk/holdwatch-cargo-display) in headless chromium, driven over the
// DevTools protocol, against a real signalk-server fed by `holdwatch replay --bridge`.
// Run by cargo_display_test.sh (which starts server, replay and chromium and stops them by PID):
//
//   node cargo_display_test.js live  <server port> <devtools port>
//       while the replay runs: the page's numbers and alert list equal the server's at the same
//       moment (a value the server does not have yet reads "no value yet"); ACK clicked on cargoLiquefied (hold 1) and SILENCE on liquefactionForecast reach
//       the alert manager (its bamState comes back through the bridge to the server and page)
//   node cargo_display_test.js final <server port> <devtools port> <replay out dir> <replay stderr>
//       after the replay: every value the display shows (per hold the liquefied fraction and its
//       nowcast p10/p90, mean saturation, heeling moment, time to 50 % p10/p50/p90 and its
//       probability; for the ship the measured list, the list from the cargo, the heel, liquefied fraction and residual
//       area forecast bands, the residual area, the horizon) is on the server and shown equal to
//       it, nothing reads "not published"; the alert list equals the server's
//       notifications and the alert manager's last state (warnings.csv), the bridge counted the
//       commands; palettes, flashing and icon shapes
//
// HOLDWATCH_WS_MODULE: path of the `ws` package (the one under the Signal K install).
'use strict';
const fs = require('fs');
const WebSocket = require(process.env.HOLDWATCH_WS_MODULE || 'ws');

const [mode, skPortArg, cdpPortArg, replayDir, replayStderr] = process.argv.slice(2);
const SK = 'http://127.0.0.1:' + Number(skPortArg);
const CDP = 'http://127.0.0.1:' + Number(cdpPortArg);
const PAGE = SK + '/holdwatch-cargo-display/';
const ACK_PATH = 'notifications.cargo.hold1.cargoLiquefied';
const SILENCE_PATH = 'notifications.cargo.hold1.liquefactionForecast';
// What the display shows per hold (environment.cargo.hold<k>.*) and for the ship.
const HOLD_VALUES = ['liquefiedFraction', 'liquefiedFractionP10', 'liquefiedFractionP90', 'meanSaturation',
  'heelingMoment', 'liquefiedProbability',
  'timeToLiquefiedP10', 'timeToLiquefiedP50', 'timeToLiquefiedP90'];
const SHIP_VALUES = ['measuredList', 'listFromCargo', 'residualArea', 'predictedHeel',
  'predictedHeelP10', 'predictedHeelP90', 'predictedLiquefiedFraction', 'predictedLiquefiedFractionP10',
  'predictedLiquefiedFractionP90', 'predictedResidualArea', 'predictedResidualAreaP10', 'predictedResidualAreaP90',
  'forecastHorizon'].map((q) => 'environment.cargo.ship.' + q);

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
function log(...a) { console.log('cargo_display:', ...a); }
function fail(msg) { console.error('cargo_display: FAIL: ' + msg); process.exit(1); }

// The display's formats (public/display.js), by the path's last segment, applied to the
// server's values (null: the bridge's "no crossing").
const deg = (v) => (v * 180 / Math.PI).toFixed(1) + '°';
const fraction = (v) => (v * 100).toFixed(1) + ' %';
const seconds = (v) => (v === null ? 'none in the horizon' : v.toFixed(0) + ' s');
const angle = deg;
const area = (v) => v.toFixed(3) + ' m·rad';
const FORMAT = {
  liquefiedFraction: fraction, meanSaturation: fraction, heelingMoment: (v) => (v / 1e6).toFixed(1) + ' MN·m',
  liquefiedFractionP10: fraction, liquefiedFractionP90: fraction,
  liquefiedProbability: (v) => (v * 100).toFixed(0) + ' %',
  timeToLiquefiedP10: seconds, timeToLiquefiedP50: seconds, timeToLiquefiedP90: seconds,
  listFromCargo: angle, predictedHeel: angle, predictedHeelP10: angle, predictedHeelP90: angle,
  residualArea: area, predictedResidualArea: area, predictedResidualAreaP10: area, predictedResidualAreaP90: area,
  predictedLiquefiedFraction: fraction, predictedLiquefiedFractionP10: fraction, predictedLiquefiedFractionP90: fraction,
  forecastHorizon: seconds,
  measuredList: (v) => deg(Math.abs(v)) + (v > 0 ? ' to starboard' : v < 0 ? ' to port' : ''),
};
const PRIORITY = { emergency: 'alarm', alarm: 'alarm', warn: 'warning', alert: 'caution' };

// ---- the server ----
async function getJson(url) {
  const r = await fetch(url, { cache: 'no-store' });
  if (!r.ok) throw new Error(url + ': HTTP ' + r.status);
  return r.json();
}
// {values: {path: number|null}, notes: {path: notification value}} of vessels/self.
async function serverSnapshot() {
  const tree = await getJson(SK + '/signalk/v1/api/vessels/self');
  const values = {};
  const notes = {};
  // The replay has no attitude sensor: anything here would be the bridge's, on the sensor's path.
  const attitude = !!((tree.navigation || {}).attitude);
  (function walk(node, prefix) {
    if (!node || typeof node !== 'object') return;
    if ('value' in node) {
      if (prefix.startsWith('notifications.')) notes[prefix] = node.value;
      else if (typeof node.value === 'number' || node.value === null) values[prefix] = node.value;
      return;
    }
    for (const [k, v] of Object.entries(node)) if (k !== 'meta') walk(v, prefix ? prefix + '.' + k : k);
  })({ environment: { cargo: (tree.environment || {}).cargo }, notifications: tree.notifications }, '');
  return { values, notes, attitude };
}
const activeNote = (n) => n && typeof n === 'object' && n.state && n.state !== 'normal' && n.state !== 'nominal';

// ---- DevTools protocol ----
class Cdp {
  constructor(url) {
    this.ws = new WebSocket(url, { perMessageDeflate: false });
    this.next = 1;
    this.pending = new Map();
    this.requests = [];  // every URL the page asked for (Network.requestWillBeSent)
    this.ws.on('message', (d) => {
      const m = JSON.parse(d.toString());
      if (m.method === 'Network.requestWillBeSent') this.requests.push(m.params.request.url);
      const p = m.id && this.pending.get(m.id);
      if (!p) return;
      this.pending.delete(m.id);
      if (m.error) p.reject(new Error(JSON.stringify(m.error)));
      else p.resolve(m.result);
    });
    this.opened = new Promise((res, rej) => { this.ws.once('open', res); this.ws.once('error', rej); });
  }
  send(method, params) {
    const id = this.next++;
    this.ws.send(JSON.stringify({ id, method, params: params || {} }));
    return new Promise((resolve, reject) => this.pending.set(id, { resolve, reject }));
  }
  async eval(expression) {
    const r = await this.send('Runtime.evaluate', { expression, returnByValue: true, awaitPromise: true });
    if (r.exceptionDetails) throw new Error('page: ' + JSON.stringify(r.exceptionDetails));
    return r.result.value;
  }
  close() { this.ws.close(); }
}
async function attachPage() {
  for (let i = 0; i < 100; ++i) {
    try {
      const targets = await getJson(CDP + '/json/list');
      const page = targets.find((t) => t.type === 'page');
      if (page) {
        const c = new Cdp(page.webSocketDebuggerUrl);
        await c.opened;
        return c;
      }
    } catch (err) { /* chromium still starting */ }
    await sleep(200);
  }
  fail('no chromium page on the DevTools port');
}

// Everything the page shows, read from its data attributes.
const PAGE_STATE = `(() => {
  const b = document.body;
  const q = (s, e) => [...(e || document).querySelectorAll(s)];
  return {
    ready: b.dataset.ready, connected: b.dataset.connected, palette: b.dataset.palette,
    background: getComputedStyle(b).backgroundColor,
    holds: q('.hold').map((h) => Number(h.dataset.hold)),
    values: q('[data-path][data-value]').map((e) => ({ path: e.dataset.path, value: e.dataset.value, text: e.textContent })),
    notPublished: document.body.innerText.includes('not published'),
    gaps: q('[data-gap]').map((e) => ({ gap: e.dataset.gap, hold: e.closest('.hold') ? Number(e.closest('.hold').dataset.hold) : 0, text: e.textContent })),
    alerts: q('li.alert').map((e) => ({
      path: e.dataset.path, id: e.dataset.id, state: e.dataset.state, bam: e.dataset.bamState,
      priority: e.dataset.priority, alertId: e.dataset.alertId, instance: e.dataset.alertInstance,
      flashing: e.classList.contains('flashing'),
      animation: getComputedStyle(e.querySelector('.icon .shape')).animationName,
      shape: e.querySelector('.icon .shape').tagName,
      message: e.querySelector('.msg').textContent,
      ack: !e.querySelector('[data-action=acknowledge]').disabled,
      silence: !e.querySelector('[data-action=silence]').disabled })),
    result: (() => { const r = document.getElementById('command-result'); return { ok: r.dataset.ok, action: r.dataset.action, path: r.dataset.path, text: r.textContent }; })(),
  };
})()`;

// Differences between what the page shows and the server's snapshot (empty: equal). `complete`:
// every value the display shows must be on the server (after the replay).
function compare(page, snap, complete) {
  const errs = [];
  if (page.ready !== 'true') errs.push('page not ready');
  const serverHolds = [...new Set(Object.keys(snap.values).map((p) => /^environment\.cargo\.hold(\d+)\./.exec(p))
    .filter(Boolean).map((m) => Number(m[1])))].sort((a, b) => a - b);
  if (!serverHolds.length) errs.push('the server has no environment.cargo.hold<k> values');
  if (JSON.stringify(page.holds) !== JSON.stringify(serverHolds)) errs.push(`holds shown ${page.holds}, published ${serverHolds}`);
  for (const p of Object.keys(snap.values)) {
    if (/^environment\.cargo\.hold\d+\.predictedHeel$/.test(p)) errs.push(`${p}: the heel is a ship value now (environment.cargo.ship)`);
  }
  if (snap.attitude) errs.push('navigation.attitude on the server: the measured list is environment.cargo.ship.measuredList');
  const shown = new Map(page.values.map((v) => [v.path, v]));
  const expected = SHIP_VALUES.concat(...serverHolds.map((k) => HOLD_VALUES.map((q) => `environment.cargo.hold${k}.${q}`)));
  for (const p of expected) {
    if (!shown.has(p)) errs.push(`${p} not on the page`);
    else if (complete && !(p in snap.values)) errs.push(`${p} not published by the bridge`);
  }
  for (const v of page.values) {
    if (!v.path.startsWith('environment.')) continue;
    const q = v.path.split('.').pop();
    if (!(v.path in snap.values)) {
      if (v.value !== '' || v.text !== 'no value yet') errs.push(`${v.path} shown (${v.text}) but not on the server`);
      continue;
    }
    const s = snap.values[v.path];
    if (v.value === '') { errs.push(`${v.path}: the server has ${s}, the page says "${v.text}"`); continue; }
    if (s === null ? v.value !== 'null' : Number(v.value) !== s) errs.push(`${v.path}: page ${v.value}, server ${s}`);
    if (!FORMAT[q]) errs.push(`${v.path}: no format known to the test`);
    else if (v.text !== FORMAT[q](s)) errs.push(`${v.path}: shown "${v.text}", server's value formats as "${FORMAT[q](s)}"`);
  }
  if (page.gaps.length) errs.push(`marked "not published": ${page.gaps.map((g) => g.gap).join(', ')}`);
  if (page.notPublished) errs.push('the page says "not published"');
  const serverAlerts = Object.entries(snap.notes).filter(([, n]) => activeNote(n)).map(([p]) => p).sort();
  const pageAlerts = page.alerts.map((a) => a.path).sort();
  if (JSON.stringify(serverAlerts) !== JSON.stringify(pageAlerts)) errs.push(`alerts shown ${pageAlerts}, on the server ${serverAlerts}`);
  for (const a of page.alerts) {
    const n = snap.notes[a.path];
    if (!n) continue;
    if (a.state !== n.state) errs.push(`${a.path}: state ${a.state}, server ${n.state}`);
    if (a.bam !== n.bamState) errs.push(`${a.path}: bamState ${a.bam}, server ${n.bamState}`);
    if (a.priority !== PRIORITY[n.state]) errs.push(`${a.path}: priority ${a.priority} for state ${n.state}`);
    if (a.message !== n.message) errs.push(`${a.path}: message differs`);
    if (a.id !== n.id) errs.push(`${a.path}: id ${a.id}, server ${n.id}`);
    if (String(n.alertId) !== a.alertId || String(n.alertInstance) !== a.instance) errs.push(`${a.path}: alert ${a.alertId}/${a.instance}`);
    const want = { alarm: 'circle', warning: 'polygon', caution: 'rect' }[a.priority];
    if (a.shape !== want) errs.push(`${a.path}: ${a.priority} drawn as ${a.shape}, want ${want}`);
    const flash = a.priority !== 'caution' && ['active-unacknowledged', 'rectified-unacknowledged'].includes(a.bam);
    if (a.flashing !== flash || (a.animation === 'flash') !== flash) errs.push(`${a.path}: ${a.priority} ${a.bam} flashing ${a.flashing} (${a.animation})`);
  }
  return errs;
}

// The page equals the server at one moment: a server snapshot taken before and after reading
// the page, equal to each other (no delta in between), equal to the page.
async function equalAtOneMoment(cdp, what, tries, complete) {
  let errs = ['never compared'];
  for (let i = 0; i < tries; ++i) {
    const s1 = await serverSnapshot();
    const page = await cdp.eval(PAGE_STATE);
    const s2 = await serverSnapshot();
    if (JSON.stringify(s1) === JSON.stringify(s2)) {
      errs = compare(page, s1, complete);
      if (!errs.length) {
        const vs = page.values.filter((v) => /^environment\./.test(v.path)).map((v) => `${v.path.replace('environment.cargo.', '')}=${v.text}`);
        log(`${what}: page equals the server (try ${i + 1}): ${vs.join(', ')}; alerts ${page.alerts.map((a) => `${a.alertId}/${a.instance} ${a.priority} ${a.bam}`).join(', ')}`);
        return { page, snap: s1 };
      }
    }
    await sleep(250);
  }
  fail(`${what}: the page never equalled the server: ${errs.join('; ')}`);
}

// A real mouse click (DevTools Input events) on an element of the page.
async function click(cdp, selector) {
  const box = await cdp.eval(`(() => { const e = document.querySelector(${JSON.stringify(selector)});
    if (!e) return null; e.scrollIntoView({ block: 'center' }); const r = e.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2, disabled: !!e.disabled }; })()`);
  if (!box) fail('nothing to click at ' + selector);
  if (box.disabled) fail(selector + ' is disabled');
  for (const type of ['mouseMoved', 'mousePressed', 'mouseReleased']) {
    await cdp.send('Input.dispatchMouseEvent', { type, x: box.x, y: box.y, button: 'left', clickCount: 1 });
  }
}

async function waitFor(what, timeoutMs, check) {
  const end = Date.now() + timeoutMs;
  let last = '';
  while (Date.now() < end) {
    const r = await check();
    if (r === true) return;
    last = r || '';
    await sleep(100);
  }
  fail(`${what}: not within ${timeoutMs / 1000} s${last ? ' (' + last + ')' : ''}`);
}

// A command clicked on the page reaches the alert manager: the manager's new state comes back
// as bamState on the server and on the page.
async function commandReachesManager(cdp, path, action, wantBam) {
  const sel = `li.alert[data-path="${path}"] button[data-action="${action}"]`;
  await waitFor(`${action} enabled on ${path}`, 30000, async () => {
    const p = await cdp.eval(PAGE_STATE);
    const a = p.alerts.find((x) => x.path === path);
    return a && a[action === 'acknowledge' ? 'ack' : 'silence'] ? true : (a ? `${a.bam}` : 'not listed');
  });
  const before = (await serverSnapshot()).notes[path];
  await click(cdp, sel);
  let serverSaw = false;
  let pageSaw = false;
  await waitFor(`${action} of ${path} back from the alert manager`, 20000, async () => {
    const n = (await serverSnapshot()).notes[path];
    if (n && n.bamState === wantBam) serverSaw = true;
    const a = (await cdp.eval(PAGE_STATE)).alerts.find((x) => x.path === path);
    if (a && a.bam === wantBam) pageSaw = true;
    return serverSaw && pageSaw ? true : `server ${n && n.bamState}, page ${a && a.bam}`;
  });
  const page = await cdp.eval(PAGE_STATE);
  if (page.result.ok !== 'true' || page.result.action !== action) fail(`${action}: the page says "${page.result.text}"`);
  log(`${action} clicked on ${path}: ${before.bamState} -> ${wantBam} on the server and the page ("${page.result.text}")`);
}

// Security on: an acknowledge clicked on a display nobody has logged in on is refused by the
// server; the page says so and nothing changes on the server or in the alert manager.
async function refusedBeforeLogin(cdp, path) {
  const sel = `li.alert[data-path="${path}"] button[data-action="acknowledge"]`;
  await waitFor(`acknowledge enabled on ${path}`, 30000, async () => {
    const a = (await cdp.eval(PAGE_STATE)).alerts.find((x) => x.path === path);
    return a && a.ack ? true : (a ? `${a.bam}` : 'not listed');
  });
  await click(cdp, sel);
  await waitFor('the page saying the acknowledge was refused', 10000, async () => {
    const r = (await cdp.eval(PAGE_STATE)).result;
    return (r.ok === 'false' && r.text.includes('log in')) || `"${r.text}"`;
  });
  await sleep(2000);
  const n = (await serverSnapshot()).notes[path];
  if (!n || n.bamState !== 'active-unacknowledged') fail(`${path} is ${n && n.bamState} after a refused acknowledge`);
  log(`acknowledge clicked before any login: refused ("${(await cdp.eval(PAGE_STATE)).result.text}"), ${path} still active-unacknowledged`);
}

async function live() {
  // The bag's cargo_liquefied warning (22.3 s) is up and unacknowledged.
  await waitFor('cargoLiquefied active-unacknowledged on the server', 120000, async () => {
    const snap = await serverSnapshot();
    const n = snap.notes[ACK_PATH];
    return (!!n && n.bamState === 'active-unacknowledged') ||
      `notifications ${JSON.stringify(Object.keys(snap.notes))}, ${ACK_PATH} ${n && n.bamState}`;
  });
  const cdp = await attachPage();
  await cdp.send('Page.enable');
  await cdp.send('Runtime.enable');
  await cdp.send('Network.enable');
  await cdp.send('Page.navigate', { url: PAGE });
  await waitFor('the page ready', 30000, async () => (await cdp.eval('document.body && document.body.dataset.ready')) === 'true');
  await equalAtOneMoment(cdp, 'live', 60);
  await refusedBeforeLogin(cdp, ACK_PATH);
  const login = await cdp.eval(`fetch('/signalk/v1/auth/login', { method: 'POST', credentials: 'same-origin',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ username: 'officer', password: 'officer-pass' }) }).then((r) => r.status)`);
  if (login !== 200) fail(`the officer's login on the page: HTTP ${login}`);
  log('the officer logged in on the page (the server\'s session cookie)');
  await commandReachesManager(cdp, ACK_PATH, 'acknowledge', 'active-acknowledged');
  const sil = (await serverSnapshot()).notes[SILENCE_PATH];
  if (!sil || sil.bamState !== 'active-unacknowledged') fail(`${SILENCE_PATH} is ${sil && sil.bamState}, cannot test silence`);
  await commandReachesManager(cdp, SILENCE_PATH, 'silence', 'active-silenced');
  await equalAtOneMoment(cdp, 'live after the commands', 60);
  // The display asks this server only (pages, API, stream).
  const origin = /^(https?|wss?):\/\/127\.0\.0\.1:\d+\//;
  const foreign = cdp.requests.filter((u) => !origin.test(u) || !u.includes(':' + Number(skPortArg) + '/'));
  if (foreign.length) fail('the page asked for something beyond the Signal K server: ' + foreign.join(' '));
  log(`the page's ${cdp.requests.length} requests all went to the Signal K server`);
  cdp.close();
}

// warnings.csv: the alert manager's published changes; the last row per alert is its state.
function managerAlerts(csvFile) {
  const lines = fs.readFileSync(csvFile, 'utf8').trim().split('\n');
  const head = lines.shift().split(',');
  const col = (n) => head.indexOf(n);
  const last = new Map();
  const seen = [];
  for (const line of lines) {
    const f = line.split(',');
    const key = f[col('alert_id')] + '/' + f[col('instance')];
    last.set(key, { priority: f[col('priority')], state: f[col('state')] });
    seen.push(key + ' ' + f[col('state')]);
  }
  return { last, seen };
}

async function final() {
  const cdp = await attachPage();
  await cdp.send('Runtime.enable');
  const { page } = await equalAtOneMoment(cdp, 'final', 20, true);

  const m = managerAlerts(replayDir + '/warnings.csv');
  if (!m.seen.includes('9103/1 active-acknowledged')) fail('warnings.csv: cargo_liquefied 9103/1 never active-acknowledged');
  if (!m.seen.includes('9102/1 active-silenced')) fail('warnings.csv: liquefaction_forecast 9102/1 never active-silenced');
  const manager = [...m.last].filter(([, a]) => a.state !== 'normal').map(([k, a]) => `${k} ${a.priority} ${a.state}`).sort();
  const shown = page.alerts.map((a) => `${a.alertId}/${a.instance} ${a.priority} ${a.bam}`).sort();
  if (JSON.stringify(manager) !== JSON.stringify(shown)) fail(`alert list ${JSON.stringify(shown)}, the alert manager's ${JSON.stringify(manager)}`);
  log(`alert list equals the alert manager's last state: ${shown.join(', ')}`);

  const err = fs.readFileSync(replayStderr, 'utf8');
  const s = /Signal K (\d+) updates, (\d+) commands, (\d+) failures/.exec(err);
  if (!s) fail('no bridge summary in the replay output');
  if (Number(s[2]) < 2) fail(`the bridge counted ${s[2]} Signal K commands, want 2 (acknowledge, silence)`);
  log(`bridge: ${s[0]}`);

  for (const [p, bg] of [['night', 'rgb(0, 0, 0)'], ['dusk', 'rgb(42, 45, 51)'], ['day', 'rgb(242, 242, 240)']]) {
    await click(cdp, `button[data-palette-choice="${p}"]`);
    const st = await cdp.eval(PAGE_STATE);
    if (st.palette !== p || st.background !== bg) fail(`palette ${p}: body ${st.palette} ${st.background}, want ${bg}`);
  }
  log('palettes day, dusk, night selectable');
  cdp.close();
}

(mode === 'live' ? live() : mode === 'final' ? final() : Promise.reject(new Error('mode live|final')))
  .then(() => process.exit(0), (e) => fail(e.stack || String(e)));
