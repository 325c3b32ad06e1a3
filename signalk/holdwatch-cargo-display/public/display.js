// holdwatch cargo display: reads what holdwatch's bridge node publishes to this Signal K server
// and nothing else, from this server only (same origin):
//   GET  /signalk/v1/api/vessels/self                 the full tree once (and after a reconnect)
//   WS   /signalk/v1/stream?subscribe=none            then environment.cargo.* and notifications.*
//   GET  /signalk/v2/api/notifications                notification ids, when a delta lacks one
//   POST /signalk/v2/api/notifications/<id>/acknowledge | /silence    the buttons
// The bridge (nodes/bridge/signalk_client.hpp lists the paths, units and meanings) publishes
//   per hold k  environment.cargo.hold<k>.liquefiedFraction, .meanSaturation [ratio],
//               .liquefiedFractionP10|P90 [ratio] (over the nowcast's ensemble members),
//               .heelingMoment, .heelingMomentP10|P90 [N m], .liquefiedProbability [ratio],
//               .timeToLiquefiedP10|P50|P90 [s from the forecast's start; null: no crossing]
//   the ship    environment.cargo.ship.listFromCargo [rad], .residualArea [m rad] (at the
//               forecast's start), .predictedHeel|P10|P90 [rad], .predictedResidualArea|P10|P90
//               [m rad], .predictedLiquefiedFraction|P10|P90 [ratio, worst hold] (at the end of
//               the horizon), .forecastHorizon [s], .measuredList [rad] the measured list
//               (mean roll over 60 s, + = starboard down; not navigation.attitude, which is the
//               attitude sensor's instantaneous roll)
// and every alert as notifications.cargo.hold<k>|ship.<alert> with bamState, alertId, alertInstance.
// It watches the server's status of its notifications: a new acknowledgedAt or silenced reaches
// the alert manager as /stability/ack, and the manager's new state comes back as bamState.
// A value the bridge has not sent yet reads "no value yet". The liquefied fraction's forecast
// band is one ship value (the largest over the holds, as the predictor's forecast carries it),
// shown on the ship card, not per hold.
'use strict';
(function () {
  const store = new Map();  // path -> {value, timestamp}
  let selfContext = null;   // "vessels.urn:..." from the stream's hello
  let vesselName = '';
  let ws = null;
  let renderPending = false;
  let lastAlertSignature = '';
  let idRefreshPending = false;

  const PRIORITY = { emergency: 'alarm', alarm: 'alarm', warn: 'warning', alert: 'caution' };
  const RANK = { alarm: 3, warning: 2, caution: 1 };
  const NEEDS_ACK = ['active-unacknowledged', 'active-silenced', 'rectified-unacknowledged'];

  // ---- formatting (the test formats the server's values the same way) ----
  // By the path's last segment; a null value is one the bridge says there is none of.
  const deg = (v) => (v * 180 / Math.PI).toFixed(1) + '°';
  const format = {
    fraction: (v) => (v * 100).toFixed(1) + ' %',
    angle: deg,
    list: (v) => deg(Math.abs(v)) + (v > 0 ? ' to starboard' : v < 0 ? ' to port' : ''),
    moment: (v) => (v / 1e6).toFixed(1) + ' MN·m',
    seconds: (v) => (v === null ? 'none in the horizon' : v.toFixed(0) + ' s'),
    probability: (v) => (v * 100).toFixed(0) + ' %',
    area: (v) => v.toFixed(3) + ' m·rad',
  };
  const FORMAT_OF = {
    liquefiedFraction: format.fraction, meanSaturation: format.fraction, heelingMoment: format.moment,
    liquefiedFractionP10: format.fraction, liquefiedFractionP90: format.fraction,
    liquefiedProbability: format.probability, timeToLiquefiedP10: format.seconds,
    timeToLiquefiedP50: format.seconds, timeToLiquefiedP90: format.seconds,
    listFromCargo: format.angle, predictedHeel: format.angle, predictedHeelP10: format.angle,
    predictedHeelP90: format.angle, residualArea: format.area, predictedResidualArea: format.area,
    predictedResidualAreaP10: format.area, predictedResidualAreaP90: format.area,
    predictedLiquefiedFraction: format.fraction, predictedLiquefiedFractionP10: format.fraction,
    predictedLiquefiedFractionP90: format.fraction, forecastHorizon: format.seconds, measuredList: format.list,
  };

  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === undefined || v === null) continue;
      if (k === 'text') e.textContent = v;
      else if (k === 'class') e.className = v;
      else e.setAttribute(k, String(v));
    }
    for (const c of children || []) if (c) e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
    return e;
  }
  const SVG = 'http://www.w3.org/2000/svg';
  function svg(tag, attrs) {
    const e = document.createElementNS(SVG, tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, String(v));
    return e;
  }

  // ---- data ----
  function keep(path) {
    return path.startsWith('environment.cargo.') || path.startsWith('notifications.');
  }
  function put(path, value, timestamp) {
    store.set(path, { value, timestamp });
  }

  // Leaves of the full tree are objects with a "value" (values, and notifications whose value
  // is the notification object).
  function walk(node, prefix) {
    if (!node || typeof node !== 'object') return;
    if ('value' in node && prefix) {
      if (keep(prefix)) put(prefix, node.value, node.timestamp);
      return;
    }
    for (const [k, v] of Object.entries(node)) {
      if (k === 'meta' || k === 'values' || k === '$source') continue;
      walk(v, prefix ? prefix + '.' + k : k);
    }
  }

  async function readTree() {
    const r = await fetch('/signalk/v1/api/vessels/self', { credentials: 'same-origin', cache: 'no-store' });
    if (!r.ok) throw new Error('GET /signalk/v1/api/vessels/self: HTTP ' + r.status);
    const tree = await r.json();
    vesselName = typeof tree.name === 'string' ? tree.name : '';
    for (const k of [...store.keys()]) store.delete(k);
    walk(tree.environment && tree.environment.cargo, 'environment.cargo');
    walk(tree.notifications, 'notifications');
  }

  // A notification delta need not carry the server's id: take it from the notifications API.
  async function refreshIds() {
    idRefreshPending = false;
    try {
      const r = await fetch('/signalk/v2/api/notifications', { credentials: 'same-origin', cache: 'no-store' });
      if (!r.ok) return;
      const list = await r.json();
      for (const [id, n] of Object.entries(list || {})) {
        if (!n || !n.path || (selfContext && n.context && n.context !== selfContext)) continue;
        const e = store.get(n.path);
        if (e && e.value && typeof e.value === 'object' && !e.value.id) e.value = Object.assign({}, e.value, { id });
      }
      scheduleRender();
    } catch (err) { /* shown through the link state */ }
  }

  function onDelta(msg) {
    if (msg.self && !msg.updates) { selfContext = msg.self; return; }
    if (!Array.isArray(msg.updates)) return;
    if (msg.context && selfContext && msg.context !== selfContext && msg.context !== 'vessels.self') return;
    for (const u of msg.updates) {
      if (!u || !Array.isArray(u.values)) continue;
      for (const v of u.values) {
        if (!v || typeof v.path !== 'string' || !keep(v.path)) continue;
        let value = v.value;
        if (v.path.startsWith('notifications.') && value && typeof value === 'object' && !value.id) {
          const old = store.get(v.path);
          if (old && old.value && old.value.id) value = Object.assign({}, value, { id: old.value.id });
          else if (!idRefreshPending) { idRefreshPending = true; setTimeout(refreshIds, 100); }
        }
        put(v.path, value, u.timestamp);
      }
    }
    scheduleRender();
  }

  function setLink(state, text) {
    const l = document.getElementById('link');
    l.dataset.state = state;
    l.textContent = text;
    document.body.dataset.connected = state === 'open' ? 'true' : 'false';
  }

  function connect() {
    const proto = location.protocol === 'https:' ? 'wss:' : 'ws:';
    ws = new WebSocket(proto + '//' + location.host + '/signalk/v1/stream?subscribe=none');
    ws.onopen = async () => {
      ws.send(JSON.stringify({ context: 'vessels.self', subscribe: [
        { path: 'environment.cargo.*', policy: 'instant' },
        { path: 'notifications.*', policy: 'instant' }] }));
      try {
        await readTree();
        setLink('open', 'connected');
        document.body.dataset.ready = 'true';
      } catch (err) {
        setLink('error', String(err.message || err));
      }
      scheduleRender();
    };
    ws.onmessage = (ev) => {
      try { onDelta(JSON.parse(ev.data)); } catch (err) { /* not a delta */ }
    };
    ws.onclose = () => {
      setLink('closed', 'no connection to the Signal K server, retrying');
      setTimeout(connect, 2000);
    };
  }

  // ---- view pieces ----
  function valueOf(path) {
    const e = store.get(path);
    return e && typeof e.value === 'number' ? e : null;
  }
  // The value at `path` in its format (by the path's last segment), or "no value yet"; a null
  // value (the bridge's "none", e.g. no crossing forecast) in the format's words for null.
  function shown(path, cls) {
    const fmt = FORMAT_OF[path.split('.').pop()];
    const e = store.get(path);
    const known = e && (typeof e.value === 'number' || (e.value === null && fmt === format.seconds));
    if (!known) return el('span', { class: 'value gap', 'data-path': path, 'data-value': '', text: 'no value yet' });
    return el('span', { class: 'value' + (cls ? ' ' + cls : ''), 'data-path': path,
      'data-value': e.value === null ? 'null' : String(e.value), 'data-timestamp': e.timestamp || '', text: fmt(e.value) });
  }
  function note(text) { return el('span', { class: 'note', text }); }
  // "median (p10 … – p90 …)" of a forecast band.
  function band(median, p10, p90) {
    return [shown(median), note(' (p10 '), shown(p10), note(' – p90 '), shown(p90), note(')')];
  }
  function bandOf(base) { return band(base, base + 'P10', base + 'P90'); }
  function row(label, ...content) {
    return el('div', { class: 'row' }, [el('span', { class: 'label', text: label }), el('span', {}, content)]);
  }
  function notification(path) {
    const e = store.get(path);
    return e && e.value && typeof e.value === 'object' ? e.value : null;
  }
  function active(n) { return n && n.state && n.state !== 'normal' && n.state !== 'nominal'; }

  function holdNumbers() {
    const ks = new Set();
    for (const p of store.keys()) {
      const m = /^environment\.cargo\.hold(\d+)\./.exec(p);
      if (m) ks.add(Number(m[1]));
    }
    return [...ks].sort((a, b) => a - b);
  }

  function holdCard(k) {
    const base = 'environment.cargo.hold' + k;
    const lf = valueOf(base + '.liquefiedFraction');
    const bar = el('div', { class: 'bar', title: '0-100 %, line at 50 %' }, [
      el('div', { class: 'fill', style: 'width:' + (lf ? Math.max(0, Math.min(1, lf.value)) * 100 : 0) + '%' }),
      el('div', { class: 'mark' })]);
    const sensorPath = 'notifications.cargo.hold' + k + '.sensorLost';
    const s = notification(sensorPath);
    const sensor = active(s)
      ? el('span', { class: 'sensor value', 'data-sensor': 'lost', 'data-path': sensorPath, text: 'SENSOR LOST (alert 9201)' })
      : el('span', { class: 'sensor value', 'data-sensor': s ? 'normal' : 'no-alert', 'data-path': sensorPath,
        text: s ? 'no sensor alert (9201 normal)' : 'no sensor alert' });
    return el('div', { class: 'hold', 'data-hold': k }, [
      el('h3', { text: 'HOLD ' + k }),
      row('Liquefied fraction', shown(base + '.liquefiedFraction', 'big'), bar),
      row('Nowcast range', note('p10 '), shown(base + '.liquefiedFractionP10'), note(' – p90 '),
        shown(base + '.liquefiedFractionP90'), note(' over the nowcast\'s members')),
      row('Time to 50 %', ...band(base + '.timeToLiquefiedP50', base + '.timeToLiquefiedP10', base + '.timeToLiquefiedP90'),
        note(' from the forecast\'s start')),
      row('Probability in the horizon', shown(base + '.liquefiedProbability')),
      row('Mean saturation', shown(base + '.meanSaturation')),
      row('Sensors', sensor),
      row('Cargo heeling moment', shown(base + '.heelingMoment')),
    ]);
  }

  function shipCard() {
    const ship = 'environment.cargo.ship';
    const horizon = valueOf(ship + '.forecastHorizon');
    const atHorizon = horizon ? ' at the end of the ' + format.seconds(horizon.value) + ' horizon' : ' at the end of the horizon';
    return el('div', { class: 'ship-card' }, [
      row('List, measured', shown(ship + '.measuredList'), note(' mean roll over 60 s')),
      row('List from the cargo', shown(ship + '.listFromCargo'), note(' static heel from the cargo shift, at the forecast\'s start')),
      row('Heel forecast', ...bandOf(ship + '.predictedHeel'), note(atHorizon)),
      row('Liquefied fraction forecast', ...bandOf(ship + '.predictedLiquefiedFraction'), note(' worst hold' + atHorizon)),
      row('Residual area', shown(ship + '.residualArea'), note(' at the forecast\'s start; at its end '), ...bandOf(ship + '.predictedResidualArea'),
        note(' (alert 9106 shows when it is below its limit)')),
      row('Forecast horizon', shown(ship + '.forecastHorizon')),
    ]);
  }

  function bamStateOf(n, priority) {
    if (typeof n.bamState === 'string') return n.bamState;
    const st = n.status || {};
    if (st.acknowledged) return 'active-acknowledged';
    if (st.silenced) return 'active-silenced';
    return priority === 'caution' ? 'active' : 'active-unacknowledged';
  }

  // Alert icons after IEC 62923-1 / IEC 62288: alarm a red circle, warning a yellowish-orange
  // triangle, caution a yellow square; exclamation mark while active, a tick when rectified,
  // a struck-through loudspeaker when silenced; the priority word beside it is the text fallback.
  function icon(priority, bam) {
    const s = svg('svg', { class: 'icon', viewBox: '0 0 24 24', role: 'img', 'aria-label': priority + ' ' + bam });
    if (priority === 'alarm') s.appendChild(svg('circle', { class: 'shape alarm', cx: 12, cy: 12, r: 10.5 }));
    else if (priority === 'warning') s.appendChild(svg('polygon', { class: 'shape warning', points: '12,1.5 23,22 1,22' }));
    else s.appendChild(svg('rect', { class: 'shape caution', x: 2, y: 2, width: 20, height: 20 }));
    const dy = priority === 'warning' ? 3 : 0;
    if (bam === 'rectified-unacknowledged') {
      s.appendChild(svg('polyline', { class: 'glyph', points: `6,${12 + dy} 10,${16 + dy} 18,${8 + dy}` }));
    } else if (bam === 'active-silenced') {
      s.appendChild(svg('polygon', { class: 'glyph-fill', points: `6,${10 + dy} 9,${10 + dy} 13,${6 + dy} 13,${18 + dy} 9,${14 + dy} 6,${14 + dy}` }));
      s.appendChild(svg('line', { class: 'strike', x1: 3, y1: 21, x2: 21, y2: 3 }));
    } else {
      s.appendChild(svg('line', { class: 'glyph', x1: 12, y1: 6 + dy, x2: 12, y2: 13 + dy }));
      s.appendChild(svg('circle', { class: 'glyph-fill', cx: 12, cy: 17 + dy, r: 1.5 }));
    }
    return s;
  }

  function alertEntries() {
    const out = [];
    for (const [path, e] of store) {
      if (!path.startsWith('notifications.')) continue;
      const n = e.value;
      if (!n || typeof n !== 'object' || !active(n)) continue;
      const priority = PRIORITY[n.state] || 'caution';
      out.push({ path, n, priority, bam: bamStateOf(n, priority) });
    }
    out.sort((a, b) => (RANK[b.priority] - RANK[a.priority]) ||
      (NEEDS_ACK.includes(b.bam) - NEEDS_ACK.includes(a.bam)) || a.path.localeCompare(b.path));
    return out;
  }

  function alertRow(a) {
    const n = a.n;
    const st = n.status || {};
    const canAck = !!n.id && st.canAcknowledge !== false && !st.acknowledged && NEEDS_ACK.includes(a.bam);
    const canSilence = !!n.id && st.canSilence !== false && !st.silenced && !st.acknowledged &&
      a.bam === 'active-unacknowledged' && a.priority !== 'caution';
    const flashing = a.priority !== 'caution' && (a.bam === 'active-unacknowledged' || a.bam === 'rectified-unacknowledged');
    let pending = '';
    if (st.acknowledged && NEEDS_ACK.includes(a.bam)) pending = ' · acknowledged on the server, waiting for holdwatch';
    else if (st.silenced && a.bam === 'active-unacknowledged') pending = ' · silenced on the server, waiting for holdwatch';
    const ident = n.alertId !== undefined ? n.alertId + '/' + n.alertInstance : '';
    return el('li', { class: 'alert' + (flashing ? ' flashing' : ''), 'data-path': a.path, 'data-id': n.id || '',
      'data-state': n.state, 'data-bam-state': a.bam, 'data-priority': a.priority,
      'data-acknowledged': String(!!st.acknowledged), 'data-silenced': String(!!st.silenced),
      'data-alert-id': n.alertId, 'data-alert-instance': n.alertInstance, 'data-revision': n.revision }, [
      icon(a.priority, a.bam),
      el('div', { class: 'head' }, [el('span', { class: 'prio', text: a.priority.toUpperCase() }), ' ',
        el('span', { class: 'state', text: a.bam })]),
      el('div', { class: 'actions' }, [
        el('button', { type: 'button', 'data-action': 'acknowledge', disabled: canAck ? null : '' , text: 'ACK' }),
        el('button', { type: 'button', 'data-action': 'silence', disabled: canSilence ? null : '', text: 'SILENCE' })]),
      el('div', { class: 'msg', text: n.message || '' }),
      el('div', { class: 'meta', text: (ident ? 'alert ' + ident + ' · ' : '') + a.path + pending }),
    ]);
  }

  function render() {
    renderPending = false;
    document.getElementById('vessel').textContent = vesselName;
    const ks = holdNumbers();
    const holds = document.getElementById('holds');
    holds.replaceChildren(...(ks.length ? ks.map(holdCard) : [el('p', { class: 'empty', text: 'no hold published yet' })]));
    document.getElementById('ship').replaceChildren(shipCard());
    let latest = '';
    for (const [p, e] of store) if (!p.startsWith('notifications.') && e.timestamp && e.timestamp > latest) latest = e.timestamp;
    document.getElementById('clock').textContent = latest ? latest.replace('T', ' ').replace(/\.\d+Z$/, ' UTC') : '';

    // The list is rebuilt only when it changes, so a button is not replaced under a click.
    const entries = alertEntries();
    const signature = JSON.stringify(entries.map((a) => [a.path, a.n.id, a.n.state, a.bam, a.n.message, a.n.status]));
    if (signature !== lastAlertSignature) {
      lastAlertSignature = signature;
      const list = document.getElementById('alerts');
      list.replaceChildren(...(entries.length ? entries.map(alertRow) : [el('li', { class: 'empty', text: 'no active alert' })]));
      document.getElementById('alert-count').textContent = entries.length ? '(' + entries.length + ')' : '';
    }
  }
  function scheduleRender() {
    if (renderPending) return;
    renderPending = true;
    setTimeout(render, 30);
  }

  // ---- commands ----
  async function command(li, action) {
    const out = document.getElementById('command-result');
    let id = li.dataset.id;
    if (!id) { await refreshIds(); id = (notification(li.dataset.path) || {}).id; }
    out.dataset.action = action;
    out.dataset.path = li.dataset.path;
    if (!id) {
      out.dataset.ok = 'false';
      out.textContent = action + ' ' + li.dataset.path + ': the server gave this notification no id';
      return;
    }
    try {
      const r = await fetch('/signalk/v2/api/notifications/' + encodeURIComponent(id) + '/' + action,
        { method: 'POST', credentials: 'same-origin' });
      let body = {};
      try { body = await r.json(); } catch (err) { /* no body */ }
      out.dataset.ok = String(r.ok);
      if (r.ok) out.textContent = action + ' sent for ' + li.dataset.path;
      else if (r.status === 401 || r.status === 403) out.textContent = action + ' refused: log in to the Signal K server (security is on)';
      else out.textContent = action + ' refused by the server: ' + (body.message || 'HTTP ' + r.status);
    } catch (err) {
      out.dataset.ok = 'false';
      out.textContent = action + ' failed: ' + (err.message || err);
    }
  }

  document.getElementById('alerts').addEventListener('click', (ev) => {
    const b = ev.target.closest('button[data-action]');
    if (!b || b.disabled) return;
    command(b.closest('li.alert'), b.dataset.action);
  });

  // ---- palettes ----
  function setPalette(p, remember) {
    if (!['day', 'dusk', 'night'].includes(p)) p = 'day';
    document.body.dataset.palette = p;
    for (const b of document.querySelectorAll('[data-palette-choice]')) b.setAttribute('aria-pressed', String(b.dataset.paletteChoice === p));
    if (remember) try { localStorage.setItem('holdwatch.palette', p); } catch (err) { /* private mode */ }
  }
  for (const b of document.querySelectorAll('[data-palette-choice]')) b.addEventListener('click', () => setPalette(b.dataset.paletteChoice, true));
  let initial = new URLSearchParams(location.search).get('palette');
  if (!initial) try { initial = localStorage.getItem('holdwatch.palette'); } catch (err) { /* none */ }
  setPalette(initial || 'day', false);

  render();
  connect();
})();
