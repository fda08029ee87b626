// MAST report page: 3D playback (three.js), pair plots and tables (Chart.js) of a run, or the
// histograms and tables of a Monte Carlo campaign. The data is the JSON in #mast-data
// (docs/report.md). Hash options: #t=SECONDS, #camera=NAME, #follow=BODY, #pair=A/B,
// #selftest (runs the checks of `make test-browser` and writes a verdict into the page).
(function () {
  'use strict';

  var D;
  var hash = parseHash();

  function parseHash() {
    var out = {};
    (window.location.hash || '').replace(/^#/, '').split('&').forEach(function (kv) {
      if (!kv) return;
      var i = kv.indexOf('=');
      if (i < 0) out[decodeURIComponent(kv)] = true;
      else out[decodeURIComponent(kv.slice(0, i))] = decodeURIComponent(kv.slice(i + 1));
    });
    return out;
  }

  function $(id) { return document.getElementById(id); }
  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    if (attrs) for (var k in attrs) if (Object.prototype.hasOwnProperty.call(attrs, k)) e.setAttribute(k, attrs[k]);
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }
  function fatal(msg) {
    var f = $('fatal');
    f.hidden = false;
    f.textContent = msg;
    window.MAST_ERRORS.push('fatal: ' + msg);
  }
  function fmt(v, digits) {
    if (v === null || v === undefined || (typeof v === 'number' && !isFinite(v))) return '\u2014';
    if (typeof v !== 'number') return String(v);
    var a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(Math.max(1, (digits || 4) - 1));
    return v.toFixed(digits === undefined ? 4 : digits).replace(/\.?0+$/, function (m) { return m.indexOf('.') >= 0 ? '' : m; });
  }
  function plural(n, noun) { return n + ' ' + noun + (n === 1 ? '' : 's'); }
  function fmtT(t) { return t === null || t === undefined ? '\u2014' : (Math.round(t * 1000) / 1000).toFixed(3); }
  function vecStr(v, d) { return v ? '[' + v.map(function (x) { return fmt(x, d === undefined ? 4 : d); }).join(', ') + ']' : '\u2014'; }
  function table(tbl, headers, rows, rowAttrs) {
    tbl.innerHTML = '';
    var thead = el('thead'), tr = el('tr');
    headers.forEach(function (h) { tr.appendChild(el('th', null, h)); });
    thead.appendChild(tr);
    tbl.appendChild(thead);
    var tbody = el('tbody');
    rows.forEach(function (r, i) {
      var row = el('tr');
      r.forEach(function (c) {
        var td = el('td');
        if (c && typeof c === 'object' && c.node) td.appendChild(c.node);
        else if (c && typeof c === 'object' && 'text' in c) { td.textContent = c.text; if (c.cls) td.className = c.cls; }
        else td.textContent = c === undefined || c === null ? '\u2014' : String(c);
        row.appendChild(td);
      });
      if (rowAttrs) rowAttrs(row, i);
      tbody.appendChild(row);
    });
    tbl.appendChild(tbody);
  }

  // ---------------------------------------------------------------------------------------
  // charts
  var charts = [];
  var cursorTime = null;
  var cursorPlugin = {
    id: 'mastCursor',
    afterDatasetsDraw: function (chart) {
      if (cursorTime === null || !chart.options.mastCursor) return;
      var x = chart.scales.x;
      if (cursorTime < x.min || cursorTime > x.max) return;
      var px = x.getPixelForValue(cursorTime), ctx = chart.ctx, a = chart.chartArea;
      ctx.save();
      ctx.strokeStyle = '#111827';
      ctx.lineWidth = 1;
      ctx.setLineDash([4, 3]);
      ctx.beginPath();
      ctx.moveTo(px, a.top);
      ctx.lineTo(px, a.bottom);
      ctx.stroke();
      ctx.restore();
    }
  };
  function makeChart(canvas, config) {
    config.options = config.options || {};
    config.options.animation = false;
    config.options.responsive = true;
    config.options.maintainAspectRatio = false;
    config.plugins = (config.plugins || []).concat([cursorPlugin]);
    var c = new Chart(canvas.getContext('2d'), config);
    charts.push(c);
    return c;
  }
  function lineOpts(title, yTitle, extra) {
    var o = {
      mastCursor: true,
      parsing: false,
      normalized: true,
      spanGaps: false,
      interaction: { mode: 'nearest', axis: 'x', intersect: false },
      plugins: { title: { display: true, text: title }, legend: { labels: { boxWidth: 12 } } },
      scales: {
        x: { type: 'linear', title: { display: true, text: 't (s)' } },
        y: { title: { display: true, text: yTitle } }
      }
    };
    if (extra) extra(o);
    return o;
  }
  function ds(label, data, color, extra) {
    var d = { label: label, data: data, borderColor: color, backgroundColor: color, borderWidth: 1.5,
              pointRadius: 0, pointHitRadius: 4, fill: false };
    if (extra) for (var k in extra) d[k] = extra[k];
    return d;
  }
  function histogram(values, bins) {
    var v = values.filter(function (x) { return x !== null && isFinite(x); });
    if (!v.length) return { labels: [], counts: [], n: 0 };
    var lo = Math.min.apply(null, v), hi = Math.max.apply(null, v);
    if (hi === lo) { lo -= Math.abs(lo) * 0.05 + 1e-9; hi += Math.abs(hi) * 0.05 + 1e-9; }
    var n = bins || Math.max(5, Math.min(40, Math.ceil(Math.sqrt(v.length)))), w = (hi - lo) / n;
    var counts = new Array(n).fill(0);
    v.forEach(function (x) { counts[Math.min(n - 1, Math.floor((x - lo) / w))]++; });
    var labels = binLabels(lo, w, n);
    return { labels: labels, counts: counts, n: v.length, lo: lo, hi: hi };
  }
  // bin centres with as many decimals as the bin width needs: no two labels alike
  function binLabels(lo, w, n) {
    var a = Math.max(Math.abs(lo), Math.abs(lo + n * w)), out = [];
    var dec = Math.max(0, Math.ceil(-Math.log10(w)) + 1);
    var sig = Math.max(2, Math.ceil(Math.log10(a / w)) + 2);
    for (var i = 0; i < n; i++) {
      var c = lo + (i + 0.5) * w;
      out.push(a >= 1e-3 && a < 1e6 && dec <= 8 ? c.toFixed(dec) : c.toExponential(sig - 1));
    }
    return out;
  }
  function histChart(canvas, title, xTitle, color) {
    return makeChart(canvas, {
      type: 'bar',
      data: { labels: [], datasets: [{ label: 'runs', data: [], backgroundColor: color, barPercentage: 1.0, categoryPercentage: 1.0 }] },
      options: { plugins: { title: { display: true, text: title }, legend: { display: false } },
                 scales: { x: { title: { display: true, text: xTitle } }, y: { title: { display: true, text: 'runs' }, beginAtZero: true } } }
    });
  }
  function setHist(chart, values, title) {
    var h = histogram(values);
    chart.data.labels = h.labels;
    chart.data.datasets[0].data = h.counts;
    chart.options.plugins.title.text = title + ' (' + h.n + ' runs)';
    chart.update();
  }

  // ---------------------------------------------------------------------------------------
  // run page
  var R = {};  // run page state

  function interpTrack(tr, t, pos, quat) {
    var ts = tr.t, n = ts.length, i;
    if (t <= ts[0]) i = 0;
    else if (t >= ts[n - 1]) i = n - 1;
    else {
      var lo = 0, hi = n - 1;
      while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid; else hi = mid; }
      var u = (t - ts[lo]) / (ts[hi] - ts[lo]);
      var p = tr.p, q = tr.q, a = 3 * lo, b = 3 * hi;
      pos.set(p[a] + u * (p[b] - p[a]), p[a + 1] + u * (p[b + 1] - p[a + 1]), p[a + 2] + u * (p[b + 2] - p[a + 2]));
      R.qa.set(q[4 * lo + 1], q[4 * lo + 2], q[4 * lo + 3], q[4 * lo]);
      R.qb.set(q[4 * hi + 1], q[4 * hi + 2], q[4 * hi + 3], q[4 * hi]);
      THREE.Quaternion.slerp(R.qa, R.qb, quat, u);
      return;
    }
    pos.set(tr.p[3 * i], tr.p[3 * i + 1], tr.p[3 * i + 2]);
    quat.set(tr.q[4 * i + 1], tr.q[4 * i + 2], tr.q[4 * i + 3], tr.q[4 * i]);
  }
  function interpQuat(ts, qs, t, out) {
    var n = ts.length;
    if (t <= ts[0] || n === 1) { out.set(qs[1], qs[2], qs[3], qs[0]); return; }
    if (t >= ts[n - 1]) { var k = 4 * (n - 1); out.set(qs[k + 1], qs[k + 2], qs[k + 3], qs[k]); return; }
    var lo = 0, hi = n - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid; else hi = mid; }
    var u = (t - ts[lo]) / (ts[hi] - ts[lo]);
    R.qa.set(qs[4 * lo + 1], qs[4 * lo + 2], qs[4 * lo + 3], qs[4 * lo]);
    R.qb.set(qs[4 * hi + 1], qs[4 * hi + 2], qs[4 * hi + 3], qs[4 * hi]);
    THREE.Quaternion.slerp(R.qa, R.qb, out, u);
  }

  // colours: upper-stage parts by kind, payloads by family
  var PART_COLORS = { core: 0x9aa5b1, adapter: 0x6b7280, hex: 0xcbd5e1, plate: 0xb8c4d2, column: 0xa3b1c2,
                      tower: 0xc7d2fe, dispenser: 0x94a3b8, generic: 0xaab4c0 };
  // orange and red mean a collision-sphere flag and a contact: no family colour is near them
  var FAMILY_COLORS = [0x3b82f6, 0x10b981, 0x8b5cf6, 0x06b6d4, 0x84cc16, 0x6366f1, 0x14b8a6, 0xa855f7];
  function familyOf(name) { return name.replace(/[_\-]?\d+$/, ''); }

  function shapeGeometry(s) {
    var g;
    switch (s.kind) {
      case 'box': g = new THREE.BoxBufferGeometry(s.size_m[0], s.size_m[1], s.size_m[2]); break;
      case 'cylinder': g = new THREE.CylinderBufferGeometry(s.radius_m, s.radius_m, s.height_m, 40); g.rotateX(Math.PI / 2); break;
      case 'hex_prism': g = new THREE.CylinderBufferGeometry(s.radius_m, s.radius_m, s.height_m, 6, 1, false, Math.PI / 2); g.rotateX(Math.PI / 2); break;
      case 'cone_frustum': g = new THREE.CylinderBufferGeometry(s.radius_top_m, s.radius_bottom_m, s.height_m, 40); g.rotateX(Math.PI / 2); break;
      case 'sphere': g = new THREE.SphereBufferGeometry(s.radius_m, 32, 20); break;
      case 'convex_hull': {
        var pts = s.points_m, f = s.hull_faces || [], arr = [];
        f.forEach(function (tri) { tri.forEach(function (k) { arr.push(pts[k][0], pts[k][1], pts[k][2]); }); });
        g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.Float32BufferAttribute(arr, 3));
        g.computeVertexNormals();
        break;
      }
      default: return null;
    }
    return g;
  }

  function buildScene() {
    var canvas = $('view');
    R.renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
    R.renderer.setPixelRatio(window.devicePixelRatio || 1);
    R.renderer.setClearColor(0x0b1020);
    R.scene = new THREE.Scene();
    R.camera = new THREE.PerspectiveCamera(40, 1.5, 0.01, 1e7);
    R.scene.add(new THREE.AmbientLight(0xffffff, 0.45));
    R.sun = new THREE.DirectionalLight(0xffffff, 0.85);
    R.scene.add(R.sun);
    R.scene.add(R.sun.target);
    R.qa = new THREE.Quaternion();
    R.qb = new THREE.Quaternion();
    R.objects = [];
    var fam = {}, famN = 0;
    D.bodies.forEach(function (b, i) {
      var group = new THREE.Group();
      var inner = new THREE.Group();  // shapes about the CoG
      inner.position.set(-b.cog_body_m[0], -b.cog_body_m[1], -b.cog_body_m[2]);
      group.add(inner);
      var color;
      if (i > 0) {
        var f = familyOf(b.name);
        if (!(f in fam)) fam[f] = FAMILY_COLORS[famN++ % FAMILY_COLORS.length];
        color = fam[f];
      }
      var materials = [];
      b.shapes.forEach(function (s) {
        var g = shapeGeometry(s);
        if (!g) return;
        var c = i === 0 ? (PART_COLORS[s.part_kind] || PART_COLORS.generic) : color;
        var m = new THREE.MeshLambertMaterial({ color: c, transparent: i === 0, opacity: i === 0 ? 0.92 : 1.0 });
        m.userData.base = c;
        materials.push(m);
        var mesh = new THREE.Mesh(g, m);
        mesh.position.set(s.pos_m[0], s.pos_m[1], s.pos_m[2]);
        var q = s.quat_wxyz;
        mesh.quaternion.set(q[1], q[2], q[3], q[0]);
        inner.add(mesh);
        var edges = new THREE.LineSegments(new THREE.EdgesGeometry(g, 25), new THREE.LineBasicMaterial({ color: 0x0f172a, transparent: true, opacity: 0.35 }));
        mesh.add(edges);
      });
      // the collision sphere about the CoG (shown on demand)
      var sphere = new THREE.Mesh(new THREE.SphereBufferGeometry(Math.max(b.collision_radius_m, 1e-3), 24, 16),
                                  new THREE.MeshBasicMaterial({ color: 0xf97316, wireframe: true, transparent: true, opacity: 0.35 }));
      sphere.visible = false;
      group.add(sphere);
      R.scene.add(group);
      var label = el('div', null, b.name);
      $('labels').appendChild(label);
      var trail = null;
      if (i > 0) {
        var tg = new THREE.BufferGeometry();
        tg.setAttribute('position', new THREE.Float32BufferAttribute(new Array(3 * 2000).fill(0), 3));
        trail = new THREE.Line(tg, new THREE.LineBasicMaterial({ color: color, transparent: true, opacity: 0.7 }));
        trail.frustumCulled = false;
        trail.visible = false;
        R.scene.add(trail);
      }
      R.objects.push({ body: b, group: group, materials: materials, sphere: sphere, label: label, trail: trail,
                       baseColor: i === 0 ? null : color, pos: new THREE.Vector3(), quat: new THREE.Quaternion() });
    });
    // markers: every body stays visible as a dot when it is far
    var mg = new THREE.BufferGeometry();
    mg.setAttribute('position', new THREE.Float32BufferAttribute(new Array(3 * D.bodies.length).fill(0), 3));
    var colors = [];
    R.objects.forEach(function (o) {
      var c = new THREE.Color(o.baseColor === null ? 0xe5e7eb : o.baseColor);
      colors.push(c.r, c.g, c.b);
    });
    mg.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
    R.markers = new THREE.Points(mg, new THREE.PointsMaterial({ size: 5, sizeAttenuation: false, vertexColors: THREE.VertexColors }));
    R.scene.add(R.markers);
    // the view frame's axes at the upper stage's CoG
    R.axes = new THREE.AxesHelper(1);
    R.scene.add(R.axes);
    // the largest extent of the upper stage, for camera distances
    var us = D.bodies[0];
    R.stageRadius = Math.max(1.0, us.collision_radius_m || 1.0);
  }

  // position of body i at time t in the view frame (trails)
  var trQ = new THREE.Quaternion(), trUs = new THREE.Quaternion(), trView = new THREE.Quaternion(), trL = new THREE.Quaternion();
  function viewPosition(i, t, out) {
    interpQuat(D.frame.t, D.frame.q_us, t, trUs);
    if (R.frameName === 'stage') trView.copy(trUs).inverse();
    else if (R.frameName === 'lvlh') { interpQuat(D.frame.t, D.frame.q_lvlh, t, trL); trView.copy(trL).inverse(); }
    else trView.set(0, 0, 0, 1);
    var tr = D.tracks[i];
    if (tr.attached && (!tr.free || t <= tr.t_switch_s)) {
      interpTrack(tr.attached, t, out, trQ);
      out.applyQuaternion(trUs);
    } else {
      interpTrack(tr.free, t, out, trQ);
    }
    return out.applyQuaternion(trView);
  }
  function updateTrails() {
    var on = $('trails').checked;
    R.objects.forEach(function (o, i) {
      if (!o.trail) return;
      var b = o.body, tr = D.tracks[i];
      var t0 = b.t_command_s === null ? Infinity : (b.t_free_s === 0 ? D.t_start_s : b.t_command_s);
      if (!on || R.t <= t0) { o.trail.visible = false; return; }
      var times = [t0];
      [tr.attached, tr.free].forEach(function (part) {
        if (part) part.t.forEach(function (x) { if (x > t0 && x < R.t) times.push(x); });
      });
      times.sort(function (a, c) { return a - c; });
      times.push(R.t);
      var attr = o.trail.geometry.attributes.position, n = Math.min(times.length, attr.count), v = new THREE.Vector3();
      var step = times.length / n;
      for (var k = 0; k < n; k++) {
        viewPosition(i, times[Math.min(times.length - 1, Math.round(k * step))], v);
        attr.setXYZ(k, v.x, v.y, v.z);
      }
      viewPosition(i, R.t, v);
      attr.setXYZ(n - 1, v.x, v.y, v.z);
      attr.needsUpdate = true;
      o.trail.geometry.setDrawRange(0, n);
      o.trail.geometry.computeBoundingSphere();
      o.trail.visible = true;
    });
  }

  // pose of every body at time t, in the view frame (origin: the upper stage's CoG)
  var tmpQ = new THREE.Quaternion(), tmpView = new THREE.Quaternion(), tmpUs = new THREE.Quaternion(), tmpL = new THREE.Quaternion();
  function poses(t) {
    interpQuat(D.frame.t, D.frame.q_us, t, tmpUs);
    var frame = R.frameName;
    if (frame === 'stage') tmpView.copy(tmpUs).inverse();
    else if (frame === 'lvlh') { interpQuat(D.frame.t, D.frame.q_lvlh, t, tmpL); tmpView.copy(tmpL).inverse(); }
    else tmpView.set(0, 0, 0, 1);
    R.objects.forEach(function (o, i) {
      if (i === 0) {
        o.pos.set(0, 0, 0);
        o.quat.copy(tmpView).multiply(tmpUs);
        return;
      }
      var tr = D.tracks[i];
      if (tr.attached && (!tr.free || t <= tr.t_switch_s)) {
        interpTrack(tr.attached, t, o.pos, tmpQ);
        o.pos.applyQuaternion(tmpUs);
        o.quat.copy(tmpUs).multiply(tmpQ);
      } else {
        interpTrack(tr.free, t, o.pos, o.quat);
      }
      o.pos.applyQuaternion(tmpView);
      o.quat.premultiply(tmpView);
    });
  }

  // the state of each body at t, for the info box: attached / separating / free
  function phaseAt(b, t) {
    if (b.role === 'upper_stage') return 'upper stage';
    if (b.t_free_s === 0) return 'free from the start';
    if (b.t_command_s === null || t < b.t_command_s) return 'attached';
    if (b.t_free_s === null || t < b.t_free_s) return 'separating';
    return 'free';
  }

  // collision highlights: first sphere flag and geometric contact per body
  function highlights() {
    R.hot = D.bodies.map(function () { return { sphere: Infinity, contact: Infinity, with: [] }; });
    (D.pair_table || []).forEach(function (p) {
      var ft = p.first_flag_time_s || {};
      var ia = bodyIndex(p.body_a), ib = bodyIndex(p.body_b);
      if (ia < 0 || ib < 0) return;
      var ts = Math.min(ft.constant_spheres !== undefined ? ft.constant_spheres : Infinity,
                        ft.growing_spheres !== undefined ? ft.growing_spheres : Infinity);
      var tc = ft.geometry !== undefined ? ft.geometry : Infinity;
      [ia, ib].forEach(function (k) {
        R.hot[k].sphere = Math.min(R.hot[k].sphere, ts);
        R.hot[k].contact = Math.min(R.hot[k].contact, tc);
      });
      if (isFinite(ts) || isFinite(tc)) { R.hot[ia].with.push(ib); R.hot[ib].with.push(ia); }
    });
  }
  function bodyIndex(name) {
    for (var i = 0; i < D.bodies.length; i++) if (D.bodies[i].name === name) return i;
    return -1;
  }

  var CAMERAS = [
    { id: 'iso', name: 'Isometric (stage axes)', frame: 'stage', dir: [1, -1.2, 0.9], up: [0, 0, 1] },
    { id: 'front', name: 'Front, -y (stage axes)', frame: 'stage', dir: [0, -1, 0.05], up: [0, 0, 1] },
    { id: 'side', name: 'Side, +x (stage axes)', frame: 'stage', dir: [1, 0, 0.05], up: [0, 0, 1] },
    { id: 'top', name: 'Top, +z (stage axes)', frame: 'stage', dir: [0.02, -0.02, 1], up: [0, 1, 0] },
    { id: 'bottom', name: 'Bottom, -z (stage axes)', frame: 'stage', dir: [0.02, 0.02, -1], up: [0, 1, 0] },
    { id: 'lvlh', name: 'LVLH: orbit plane (x along-track, z nadir)', frame: 'lvlh', dir: [0, -1, 0], up: [0, 0, -1] },
    { id: 'lvlh_track', name: 'LVLH: along-track view', frame: 'lvlh', dir: [-1, 0, -0.25], up: [0, 0, -1] },
    { id: 'lvlh_iso', name: 'LVLH: isometric', frame: 'lvlh', dir: [-1, -1, -0.8], up: [0, 0, -1] },
    { id: 'eci', name: 'ECI axes: isometric', frame: 'eci', dir: [1, 1, 0.8], up: [0, 0, 1] }
  ];

  function setCamera(id, keepDistance) {
    var c = CAMERAS.filter(function (x) { return x.id === id; })[0] || CAMERAS[0];
    R.cam = c;
    R.frameName = c.frame;
    $('camera').value = c.id;
    var d = keepDistance && R.offset ? R.offset.length() : R.stageRadius * 4.5;
    R.offset = new THREE.Vector3(c.dir[0], c.dir[1], c.dir[2]).normalize().multiplyScalar(d);
    R.camera.up.set(c.up[0], c.up[1], c.up[2]);
    if (R.follow < 0) R.target = new THREE.Vector3(0, 0, 0);
    render();
  }

  function fitAll() {
    poses(R.t);
    fitToPoses();
  }

  // the camera distance that shows every body at the poses last computed
  function fitToPoses() {
    var box = new THREE.Box3();
    R.objects.forEach(function (o) {
      var r = Math.max(0.2, o.body.collision_radius_m || 0.2);
      box.expandByPoint(o.pos.clone().addScalar(r));
      box.expandByPoint(o.pos.clone().addScalar(-r));
    });
    var sphere = box.getBoundingSphere(new THREE.Sphere());
    if (R.follow < 0) R.target = sphere.center.clone();
    var radius = Math.max(sphere.radius, 0.5) + (R.follow >= 0 ? R.target.distanceTo(sphere.center) : 0);
    var dist = radius / Math.sin((R.camera.fov * Math.PI / 180) / 2) * 1.05;
    R.offset.setLength(dist);
  }

  function updateView() {
    var t = R.t;
    poses(t);
    var markerPos = R.markers.geometry.attributes.position;
    var hotNames = [];
    R.objects.forEach(function (o, i) {
      o.group.position.copy(o.pos);
      o.group.quaternion.copy(o.quat);
      markerPos.setXYZ(i, o.pos.x, o.pos.y, o.pos.z);
      var h = R.hot[i], hot = false, color = null;
      // within a millisecond (the contact search's shortest step) counts as at the flag
      if (t >= h.contact - 1e-3) { color = 0xef4444; hot = true; }
      else if (t >= h.sphere - 1e-3) { color = 0xfb923c; hot = true; }
      o.materials.forEach(function (m) { m.color.setHex(color === null ? m.userData.base : color); });
      var showSphere = $('show-spheres').checked && (R.pairBodies.indexOf(i) >= 0 || hot);
      o.sphere.visible = showSphere;
      o.sphere.material.color.setHex(t >= h.contact - 1e-3 ? 0xdc2626 : 0xf97316);
      o.label.className = hot ? 'hot' : '';
      if (hot) hotNames.push(o.body.name);
    });
    markerPos.needsUpdate = true;
    if (R.follow >= 0) R.target = R.objects[R.follow].pos.clone();
    if ($('auto-fit').checked) fitToPoses();
    else frameEvents(t);
    updateTrails();
    R.axes.scale.setScalar(R.stageRadius * 1.5);
    R.axes.quaternion.set(0, 0, 0, 1);
    // phases for the info box
    var counts = { attached: 0, separating: 0, free: 0 };
    D.bodies.forEach(function (b) {
      var p = phaseAt(b, t);
      if (p === 'attached') counts.attached++;
      else if (p === 'separating') counts.separating++;
      else if (p !== 'upper stage') counts.free++;
    });
    var lines = ['t = ' + fmtT(t) + ' s   (' + R.cam.name + (R.follow >= 0 ? ', following ' + D.bodies[R.follow].name : '') + ')',
                 'payloads: ' + counts.attached + ' attached, ' + counts.separating + ' separating, ' + counts.free + ' free'];
    var recent = lastEventBefore(t);
    if (recent) lines.push('last event: ' + fmtT(recent.t_s) + ' s  ' + recent.event + '  ' + recent.body + (recent.other && recent.other !== recent.body ? ' / ' + recent.other : ''));
    if (hotNames.length) lines.push('COLLISION FLAG: ' + hotNames.join(', '));
    $('view-info').textContent = lines.join('\n');
    $('time-readout').textContent = 't = ' + fmtT(t) + ' s';
    render();
  }

  function render() {
    if (!R.renderer) return;
    var wrap = $('view-wrap'), w = wrap.clientWidth || 800, h = wrap.clientHeight || 500;
    if (R.w !== w || R.h !== h) {
      R.renderer.setSize(w, h, false);
      R.camera.aspect = w / h;
      R.camera.updateProjectionMatrix();
      R.w = w; R.h = h;
    }
    var dist = R.offset.length();
    R.camera.near = Math.max(1e-3, dist / 2000);
    R.camera.far = dist * 2000 + 1e4;
    R.camera.updateProjectionMatrix();
    R.camera.position.copy(R.target).add(R.offset);
    R.camera.lookAt(R.target);
    R.sun.position.copy(R.camera.position).add(new THREE.Vector3(dist, dist * 0.5, dist * 1.5));
    R.sun.target.position.copy(R.target);
    R.renderer.render(R.scene, R.camera);
    placeLabels(w, h);
    updateScaleBar(h);
  }

  // body labels: the flagged first, then the stage, the separating and the free bodies, the
  // nearest first; a label that would overlap one already placed moves up or down a line, or
  // is left out
  function placeLabels(w, h) {
    var mode = $('show-labels').value, v = new THREE.Vector3(), items = [], placed = [];
    R.objects.forEach(function (o, i) {
      var phase = phaseAt(o.body, R.t), hot = o.label.className === 'hot';
      var show = mode === 'all' || (mode === 'moving' && (i === 0 || phase !== 'attached' || hot));
      o.label.style.display = 'none';
      if (!show) return;
      v.copy(o.pos).project(R.camera);
      if (v.z > 1 || v.z < -1 || Math.abs(v.x) > 1.05 || Math.abs(v.y) > 1.05) return;
      items.push({ o: o, x: (v.x + 1) / 2 * w, y: (1 - v.y) / 2 * h, depth: v.z,
                   rank: hot ? 0 : i === 0 ? 1 : phase === 'separating' ? 2 : 3 });
    });
    items.sort(function (a, b) { return a.rank - b.rank || a.depth - b.depth; });
    var lineH = 14, shifts = [0, -lineH, lineH, -2 * lineH, 2 * lineH, -3 * lineH, 3 * lineH];
    items.forEach(function (it) {
      var lab = it.o.label;
      lab.style.display = '';
      var lw = lab.offsetWidth || 8 * lab.textContent.length;
      for (var k = 0; k < shifts.length; k++) {
        var box = { x0: it.x + 6, x1: it.x + 6 + lw, y0: it.y + shifts[k] - lineH / 2, y1: it.y + shifts[k] + lineH / 2 };
        if (box.x1 > w + 20 || box.y0 < 0 || box.y1 > h) continue;
        var clash = placed.some(function (p) { return box.x0 < p.x1 && p.x0 < box.x1 && box.y0 < p.y1 && p.y0 < box.y1; });
        if (clash) continue;
        placed.push(box);
        lab.style.left = it.x + 'px';
        lab.style.top = (it.y + shifts[k]) + 'px';
        return;
      }
      lab.style.display = 'none';
    });
    R.labelBoxes = placed;
  }

  // a scale bar of a round length (1, 2 or 5 x 10^k m) about 110 px long at the target's depth
  function updateScaleBar(h) {
    var mPerPx = 2 * R.offset.length() * Math.tan(R.camera.fov * Math.PI / 360) / h;
    var want = 110 * mPerPx, p = Math.pow(10, Math.floor(Math.log10(want))), n = want / p;
    var len = (n >= 5 ? 5 : n >= 2 ? 2 : 1) * p;
    var bar = $('scale-bar');
    bar.firstChild.style.width = (len / mPerPx).toFixed(1) + 'px';
    bar.lastChild.textContent = (len >= 1 ? fmt(len, 0) : fmt(len, 3)) + ' m (at the view centre)';
    R.scaleBarM = len;
  }

  // what moves near each event: a separation (the stage and the payload, from 2 s before the
  // command to 40 s after the payload is free), a flag or contact (the pair, +-10 s)
  function buildActions() {
    R.actions = [];
    D.bodies.forEach(function (b, i) {
      if (i === 0 || b.t_command_s === null) return;
      var tf = b.t_free_s !== null ? Math.max(b.t_free_s, b.t_command_s) : b.t_command_s;
      R.actions.push({ t: b.t_command_s, t0: b.t_command_s - 2, t1: tf + 40, bodies: [0, i], what: 'separation of ' + b.name });
    });
    (D.pair_table || []).forEach(function (p) {
      var ia = bodyIndex(p.body_a), ib = bodyIndex(p.body_b), ft = p.first_flag_time_s || {};
      if (ia < 0 || ib < 0) return;
      for (var k in ft)
        if (k !== 'flyby') R.actions.push({ t: ft[k], t0: ft[k] - 10, t1: ft[k] + 10, bodies: [ia, ib], what: k + ' ' + p.body_a + ' / ' + p.body_b });
      if (ft.flyby !== undefined) {
        var tm = p.t_min_surface_distance_s;
        R.actions.push({ t: tm, t0: tm - 10, t1: tm + 10, bodies: [ia, ib], what: 'fly-by ' + p.body_a + ' / ' + p.body_b });
      }
    });
  }
  function actionBodiesAt(t) {
    var set = [];
    R.actions.forEach(function (a) {
      if (t >= a.t0 && t <= a.t1) a.bodies.forEach(function (b) { if (set.indexOf(b) < 0) set.push(b); });
    });
    return set;
  }
  // near an event, the camera keeps its direction and frames the bodies involved
  function frameEvents(t) {
    if (!$('frame-events').checked || R.follow >= 0) return;
    var set = actionBodiesAt(t);
    if (!set.length) return;
    var box = new THREE.Box3();
    set.forEach(function (i) {
      var o = R.objects[i], r = Math.max(0.2, o.body.collision_radius_m || 0.2);
      box.expandByPoint(o.pos.clone().addScalar(r));
      box.expandByPoint(o.pos.clone().addScalar(-r));
    });
    var sphere = box.getBoundingSphere(new THREE.Sphere());
    R.target = sphere.center.clone();
    var aspect = Math.min(1, R.camera.aspect || 1.5);
    R.offset.setLength(Math.max(sphere.radius, 0.5) / Math.sin((R.camera.fov * Math.PI / 180) / 2) / aspect * 1.1);
  }

  function lastEventBefore(t) {
    var best = null;
    D.events.forEach(function (e) { if (e.t_s <= t + 1e-9 && (!best || e.t_s >= best.t_s)) best = e; });
    return best;
  }

  // time and playback
  function setTime(t, fromSlider) {
    R.t = Math.max(D.t_start_s, Math.min(D.t_end_s, t));
    if (!fromSlider) $('time').value = String(Math.round((R.t - D.t_start_s) / (D.t_end_s - D.t_start_s || 1) * 100000));
    cursorTime = R.t;
    updateView();
    var now = Date.now();
    if (!R.lastChartDraw || now - R.lastChartDraw > 120 || !R.playing) {
      R.lastChartDraw = now;
      charts.forEach(function (c) { if (c.options.mastCursor) c.draw(); });
    }
  }
  function play(on) {
    R.playing = on;
    $('play').textContent = on ? 'Pause' : 'Play';
    if (!on) return;
    if (R.t >= D.t_end_s) setTime(D.t_start_s);
    var last = performance.now();
    function frame(now) {
      if (!R.playing) return;
      var dt = (now - last) / 1000;
      last = now;
      var speed = parseFloat($('speed').value);
      // real time around separations, contacts and flags, so that they can be seen
      if ($('slow-events').checked && speed > 1)
        for (var k = 0; k < R.slowTimes.length; k++)
          if (R.t > R.slowTimes[k] - 1 && R.t < R.slowTimes[k] + 5) { speed = 1; break; }
      setTime(R.t + dt * speed);
      if (R.t >= D.t_end_s) { play(false); return; }
      requestAnimationFrame(frame);
    }
    requestAnimationFrame(frame);
  }

  var MARK_KINDS = { separation_command: 'sep', free_flight: 'free', collision: 'col', attitude_mode: 'att',
                     manoeuvre_start: 'burn', manoeuvre_end: 'burn' };
  function buildTimeline() {
    var marks = $('marks'), span = D.t_end_s - D.t_start_s || 1;
    R.jumpTimes = [];
    function mark(t, cls, title) {
      var m = el('span', { 'class': cls, title: title });
      m.style.left = ((t - D.t_start_s) / span * 100) + '%';
      m.addEventListener('click', function () { play(false); setTime(t); });
      marks.appendChild(m);
      R.jumpTimes.push(t);
    }
    D.events.forEach(function (e) {
      var cls = MARK_KINDS[e.event];
      if (!cls) return;
      mark(e.t_s, cls, fmtT(e.t_s) + ' s  ' + e.event + ' ' + e.body + (e.other && e.other !== e.body ? ' / ' + e.other : '') + (e.detail ? ': ' + e.detail : ''));
    });
    (D.pair_table || []).forEach(function (p) {
      var ft = p.first_flag_time_s || {};
      ['constant_spheres', 'growing_spheres'].forEach(function (k) {
        if (ft[k] !== undefined) mark(ft[k], 'sph', fmtT(ft[k]) + ' s  ' + k.replace('_', ' ') + ' flag ' + p.body_a + ' / ' + p.body_b);
      });
    });
    R.jumpTimes.sort(function (a, b) { return a - b; });
    R.slowTimes = [];
    D.events.forEach(function (e) {
      if (['separation_command', 'free_flight', 'rail_exit', 'collision'].indexOf(e.event) >= 0) R.slowTimes.push(e.t_s);
    });
    (D.pair_table || []).forEach(function (p) {
      var ft = p.first_flag_time_s || {};
      for (var k in ft) R.slowTimes.push(ft[k]);
    });
    $('time').addEventListener('input', function () {
      play(false);
      setTime(D.t_start_s + parseFloat(this.value) / 100000 * span, true);
    });
    $('play').addEventListener('click', function () { play(!R.playing); });
    $('prev-event').addEventListener('click', function () {
      play(false);
      var prev = R.jumpTimes.filter(function (t) { return t < R.t - 1e-6; });
      setTime(prev.length ? prev[prev.length - 1] : D.t_start_s);
    });
    $('next-event').addEventListener('click', function () {
      play(false);
      var next = R.jumpTimes.filter(function (t) { return t > R.t + 1e-6; });
      setTime(next.length ? next[0] : D.t_end_s);
    });
    document.addEventListener('keydown', function (e) {
      if (e.target && (e.target.tagName === 'INPUT' && e.target.type !== 'range' || e.target.tagName === 'SELECT')) return;
      if (e.code === 'Space') { e.preventDefault(); play(!R.playing); }
    });
  }

  function buildCameraControls() {
    var cam = $('camera');
    CAMERAS.forEach(function (c) { cam.appendChild(el('option', { value: c.id }, c.name)); });
    cam.addEventListener('change', function () { setCamera(this.value, false); updateView(); });
    var fol = $('follow');
    fol.appendChild(el('option', { value: '-1' }, 'upper stage CoG (none)'));
    D.bodies.forEach(function (b, i) { if (i > 0) fol.appendChild(el('option', { value: String(i) }, b.name)); });
    fol.addEventListener('change', function () {
      R.follow = parseInt(this.value, 10);
      if (R.follow >= 0) {
        var r = Math.max(0.3, D.bodies[R.follow].collision_radius_m || 0.3);
        R.offset.setLength(Math.max(3, r * 12));
      } else {
        R.target = new THREE.Vector3();
      }
      updateView();
    });
    $('fit').addEventListener('click', function () { fitAll(); updateView(); });
    ['show-labels', 'show-spheres', 'auto-fit', 'trails', 'frame-events'].forEach(function (id) { $(id).addEventListener('change', updateView); });
    // mouse: orbit about the target, wheel zoom, shift / right drag pan
    var canvas = $('view'), drag = null;
    canvas.addEventListener('contextmenu', function (e) { e.preventDefault(); });
    canvas.addEventListener('mousedown', function (e) {
      drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey || e.button === 2 };
      canvas.style.cursor = 'grabbing';
    });
    window.addEventListener('mouseup', function () { drag = null; canvas.style.cursor = 'grab'; });
    window.addEventListener('mousemove', function (e) {
      if (!drag) return;
      var dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      drag.x = e.clientX; drag.y = e.clientY;
      var up = R.camera.up.clone().normalize();
      if (drag.pan) {
        var right = new THREE.Vector3().crossVectors(R.offset, up).normalize();
        var camUp = new THREE.Vector3().crossVectors(right, R.offset).normalize();
        var k = R.offset.length() * 0.0015;
        if (R.follow >= 0) { R.follow = -1; $('follow').value = '-1'; }
        R.target.add(right.multiplyScalar(dx * k)).add(camUp.multiplyScalar(dy * k));
      } else {
        R.offset.applyAxisAngle(up, -dx * 0.006);
        var right2 = new THREE.Vector3().crossVectors(up, R.offset).normalize();
        var next = R.offset.clone().applyAxisAngle(right2, dy * 0.006);
        if (Math.abs(next.clone().normalize().dot(up)) < 0.995) R.offset.copy(next);
      }
      render();
    });
    canvas.addEventListener('wheel', function (e) {
      e.preventDefault();
      R.offset.multiplyScalar(Math.pow(1.0015, e.deltaY));
      render();
    }, { passive: false });
    window.addEventListener('resize', render);
  }

  // plots of the selected pair
  var FLAG_LEVELS = ['none', 'fly-by', 'growing spheres', 'constant spheres', 'geometry'];
  function flagLevel(bits) {
    if (bits & 1) return 4;
    if (bits & 2) return 3;
    if (bits & 4) return 2;
    if (bits & 8) return 1;
    return 0;
  }
  function buildPairPlots() {
    var sel = $('pair');
    if (!D.pairs.length) {
      sel.appendChild(el('option', null, 'no pair came within the report distance'));
      $('pair-note').textContent = 'pairs.csv has no pair closer than ' + fmt(D.collision.report_distance_m, 1) + ' m (CoG distance).';
    }
    D.pairs.forEach(function (p, i) {
      var flags = (p.summary.flags || []).join('+');
      sel.appendChild(el('option', { value: String(i) }, D.bodies[p.a].name + ' / ' + D.bodies[p.b].name +
        '  (min ' + fmt(p.summary.min_surface_distance_m, 4) + ' m' + (flags ? ', ' + flags : '') + ')'));
    });
    R.chDist = makeChart($('chart-distance'), {
      type: 'line', data: { datasets: [] },
      options: lineOpts('Distance', 'm', function (o) { o.scales.y.type = 'logarithmic'; })
    });
    R.chVel = makeChart($('chart-velocity'), { type: 'line', data: { datasets: [] }, options: lineOpts('Relative velocity', 'm/s') });
    R.chFlag = makeChart($('chart-flags'), {
      type: 'line', data: { datasets: [] },
      options: lineOpts('Collision flag', '', function (o) {
        o.scales.y.min = -0.2; o.scales.y.max = 4.4;
        o.scales.y.afterBuildTicks = function (axis) { axis.ticks = [0, 1, 2, 3, 4].map(function (v) { return { value: v }; }); };
        o.scales.y.ticks = { callback: function (v) { return FLAG_LEVELS[v] || ''; } };
        o.plugins.legend.display = false;
      })
    });
    charts.forEach(function (c) {
      c.options.onClick = function (evt) {
        var x = c.scales.x.getValueForPixel(evt.x);
        if (isFinite(x)) { play(false); setTime(x); }
      };
    });
    sel.addEventListener('change', function () { selectPair(parseInt(this.value, 10)); });
    $('zoom-all').addEventListener('click', function () { zoomPlots(null, null); });
    $('zoom-min').addEventListener('click', function () {
      var p = D.pairs[R.pair]; if (!p) return;
      var t = p.summary.t_min_surface_distance_s;
      zoomPlots(t - 60, t + 60);
      play(false); setTime(t);
    });
    $('zoom-flag').addEventListener('click', function () {
      var p = D.pairs[R.pair]; if (!p) return;
      var ft = p.summary.first_flag_time_s || {}, t = Infinity;
      for (var k in ft) t = Math.min(t, ft[k]);
      if (!isFinite(t)) t = p.summary.t_min_surface_distance_s;
      zoomPlots(t - 30, t + 30);
      play(false); setTime(t);
    });
  }
  function zoomPlots(lo, hi) {
    [R.chDist, R.chVel, R.chFlag].forEach(function (c) {
      c.options.scales.x.min = lo === null ? undefined : Math.max(D.t_start_s, lo);
      c.options.scales.x.max = hi === null ? undefined : Math.min(D.t_end_s, hi);
      c.update();
    });
  }
  function selectPair(i) {
    var p = D.pairs[i];
    R.pair = i;
    R.pairBodies = p ? [p.a, p.b] : [];
    if (!p) return;
    $('pair').value = String(i);
    var xy = function (arr, map) {
      var out = [];
      for (var k = 0; k < p.t.length; k++) {
        var v = arr[k];
        out.push({ x: p.t[k], y: v === null ? null : (map ? map(v, k) : v) });
      }
      return out;
    };
    var floor = 1e-4;
    var pos = function (v) { return Math.max(v, floor); };
    var tEnd = p.t[p.t.length - 1], tSph = Math.max(p.t_spheres_from_s, p.t[0]);
    var sphereSum = tSph <= tEnd ? [{ x: tSph, y: p.sphere_sum_m }, { x: tEnd, y: p.sphere_sum_m }] : [];
    var thr = D.collision.threshold_m || 1e-3;
    R.chDist.data.datasets = [
      ds('surface distance (dashed: bounding-sphere gap)', xy(p.surf, pos), '#2563eb', {
        segment: { borderDash: function (ctx) { return p.exact[ctx.p0DataIndex] && p.exact[ctx.p1DataIndex] ? undefined : [5, 4]; } }
      }),
      ds('CoG distance', xy(p.cog, pos), '#dc2626'),
      ds('collision spheres: sum of radii', sphereSum, '#111827', { borderWidth: 2 }),
      ds('growing spheres', xy(p.grow, pos), '#6b7280', { borderDash: [6, 3] }),
      ds('contact threshold', [{ x: p.t[0], y: thr }, { x: tEnd, y: thr }], '#9ca3af', { borderDash: [2, 3], borderWidth: 1 })
    ];
    // the clearance monitor's minima (found at its own steps, between the output samples)
    var mins = [{ x: p.summary.t_min_surface_distance_s, y: pos(p.summary.min_surface_distance_m) }];
    if (p.summary.flyby_refined_time_s !== undefined)
      mins.push({ x: p.summary.flyby_refined_time_s, y: pos(p.summary.flyby_refined_min_distance_m) });
    R.chDist.data.datasets.push(ds('minimum surface distance (clearance monitor)', mins, '#1e3a8a',
      { showLine: false, pointRadius: 5, pointStyle: 'triangle', borderColor: '#1e3a8a' }));
    R.chDist.options.plugins.title.text = 'Distance ' + D.bodies[p.a].name + ' / ' + D.bodies[p.b].name;
    R.chDist.options.scales.y.min = floor;
    R.chVel.data.datasets = [
      ds('|relative velocity| of the CoGs', xy(p.dv), '#7c3aed'),
      ds('range rate (d/dt CoG distance)', xy(p.rdot), '#0d9488', { borderDash: [5, 3] })
    ];
    R.chFlag.data.datasets = [ds('collision flag', xy(p.flags, function (v) { return flagLevel(v); }), '#b91c1c', { stepped: true, borderWidth: 2 })];
    [R.chDist, R.chVel, R.chFlag].forEach(function (c) { c.update(); });
    var s = p.summary, ft = s.first_flag_time_s || {}, notes = [];
    notes.push('minimum surface distance ' + fmt(s.min_surface_distance_m, 5) + ' m at ' + fmtT(s.t_min_surface_distance_s) + ' s; minimum CoG distance ' + fmt(s.min_cog_distance_m, 4) + ' m at ' + fmtT(s.t_min_cog_distance_s) + ' s');
    for (var k in ft) notes.push(k.replace(/_/g, ' ') + ' flag at ' + fmtT(ft[k]) + ' s');
    if (s.contact_relative_velocity_mps) notes.push('contact relative velocity ' + vecStr(s.contact_relative_velocity_mps) + ' m/s');
    notes.push('collision spheres (radius about each CoG) ' + fmt(D.bodies[p.a].collision_radius_m, 3) + ' + ' + fmt(D.bodies[p.b].collision_radius_m, 3) + ' m, checked from ' + fmtT(p.t_spheres_from_s) + ' s');
    $('pair-note').textContent = notes.join('; ') + '.';
    updateView();
  }

  // the upper stage: body rates and AOCS torque, with the attitude-mode timeline (a band of
  // the modes in force along the top of both plots) and the burns
  var AXIS_COLORS = ['#2563eb', '#059669', '#7c3aed'];
  function modeIntervals() {
    var out = [], modes = D.events.filter(function (e) { return e.event === 'attitude_mode'; });
    modes.forEach(function (e, k) {
      var name = String(e.detail || e.body).replace(/^attitude mode /, '');
      out.push({ t0: e.t_s, t1: k + 1 < modes.length ? modes[k + 1].t_s : D.t_end_s, name: name, burn: false });
    });
    var start = null;
    D.events.forEach(function (e) {
      if (e.event === 'manoeuvre_start') start = e;
      if (e.event === 'manoeuvre_end' && start) { out.push({ t0: start.t_s, t1: e.t_s, name: 'burn', burn: true }); start = null; }
    });
    return out;
  }
  var modePlugin = {
    id: 'mastModes',
    afterDatasetsDraw: function (chart) {
      if (!chart.options.mastModes) return;
      var x = chart.scales.x, a = chart.chartArea, ctx = chart.ctx;
      ctx.save();
      R.modes.forEach(function (m, k) {
        var x0 = Math.max(a.left, x.getPixelForValue(m.t0)), x1 = Math.min(a.right, x.getPixelForValue(m.t1));
        if (x1 <= x0) return;
        var y = a.top + (m.burn ? 13 : 0);
        ctx.fillStyle = m.burn ? 'rgba(124,58,237,0.35)' : (k % 2 ? 'rgba(100,116,139,0.28)' : 'rgba(100,116,139,0.16)');
        ctx.fillRect(x0, y, x1 - x0, 12);
        ctx.fillStyle = '#1f2937';
        ctx.font = '10px system-ui, sans-serif';
        var label = m.name;
        if (ctx.measureText(label).width < x1 - x0 - 4) ctx.fillText(label, x0 + 2, y + 9);
      });
      ctx.restore();
    }
  };
  function vecSeries(t, flat, k) {
    var out = [];
    for (var n = 0; n < t.length; n++) out.push({ x: t[n], y: flat[3 * n + k] });
    return out;
  }
  function buildStagePlots() {
    var S = D.stage;
    if (!S || !S.t.length) { $('stage-note').textContent = 'trajectory.csv has no body-rate columns.'; return; }
    R.modes = modeIntervals();
    var peak = function (flat) { var m = 0; flat.forEach(function (v) { if (v !== null) m = Math.max(m, Math.abs(v)); }); return m; };
    var modeOpts = function (o) { o.mastModes = true; o.layout = { padding: { top: 4 } }; };
    R.chStageRate = makeChart($('chart-stage-rate'), {
      type: 'line', plugins: [modePlugin],
      data: { datasets: ['x', 'y', 'z'].map(function (c, k) { return ds('rate ' + c + ' (body)', vecSeries(S.t, S.rate_dps, k), AXIS_COLORS[k]); }) },
      options: lineOpts('Upper stage body rate wrt ECI', 'deg/s', modeOpts)
    });
    R.chStageTorque = makeChart($('chart-stage-torque'), {
      type: 'line', plugins: [modePlugin],
      data: { datasets: ['x', 'y', 'z'].map(function (c, k) { return ds('AOCS torque ' + c + ' (body)', vecSeries(S.t, S.torque_nm, k), AXIS_COLORS[k], { stepped: true }); }) },
      options: lineOpts('AOCS control torque', 'N m', modeOpts)
    });
    var names = R.modes.filter(function (m) { return !m.burn; }).map(function (m) { return fmtT(m.t0) + ' s ' + m.name; });
    $('stage-note').textContent = 'Largest rate component ' + fmt(peak(S.rate_dps), 4) + ' deg/s, largest torque component ' +
      fmt(peak(S.torque_nm), 4) + ' N m. ' + (names.length ? 'Attitude modes (band on top; burns violet): ' + names.join(', ') + '.' : 'No AOCS attitude mode in this scenario.');
    [R.chStageRate, R.chStageTorque].forEach(clickToSeek);
  }

  // the fixed joint's force and torque on each payload in its ODE window (paper Fig. 8)
  function buildJointLoadPlots() {
    var J = D.joint_loads || [], sel = $('jl-payload');
    if (!J.length) {
      sel.appendChild(el('option', null, 'none'));
      $('jl-note').textContent = 'joint_loads.csv has no rows (no payload was on an ODE joint).';
      return;
    }
    J.forEach(function (j, i) { sel.appendChild(el('option', { value: String(i) }, j.payload)); });
    R.chJlForce = makeChart($('chart-jl-force'), { type: 'line', data: { datasets: [] }, options: lineOpts('Joint force on the payload (payload axes)', 'N') });
    R.chJlTorque = makeChart($('chart-jl-torque'), { type: 'line', data: { datasets: [] }, options: lineOpts('Joint torque about the interface point (payload axes)', 'N m') });
    [R.chJlForce, R.chJlTorque].forEach(clickToSeek);
    var show = function (i) {
      var j = J[i];
      R.chJlForce.data.datasets = ['x', 'y', 'z'].map(function (c, k) { return ds('F' + c, vecSeries(j.t, j.force_n, k), AXIS_COLORS[k]); });
      R.chJlTorque.data.datasets = ['x', 'y', 'z'].map(function (c, k) { return ds('T' + c, vecSeries(j.t, j.torque_nm, k), AXIS_COLORS[k]); });
      [R.chJlForce, R.chJlTorque].forEach(function (c) { c.update(); });
      var fmax = 0, tmax = 0;
      for (var n = 0; n < j.t.length; n++) {
        fmax = Math.max(fmax, Math.hypot(j.force_n[3 * n], j.force_n[3 * n + 1], j.force_n[3 * n + 2]));
        tmax = Math.max(tmax, Math.hypot(j.torque_nm[3 * n], j.torque_nm[3 * n + 1], j.torque_nm[3 * n + 2]));
      }
      var b = D.bodies[bodyIndex(j.payload)] || {};
      $('jl-note').textContent = j.payload + ': largest |F| ' + fmt(fmax, 4) + ' N, largest |T| ' + fmt(tmax, 4) + ' N m, from ' +
        fmtT(j.t[0]) + ' s to ' + fmtT(j.t[j.t.length - 1]) + ' s; released (joint destroyed) at ' + fmtT(b.t_release_s) + ' s.';
    };
    sel.addEventListener('change', function () { show(parseInt(this.value, 10)); });
    show(0);
  }
  function clickToSeek(c) {
    c.options.onClick = function (evt) {
      var x = c.scales.x.getValueForPixel(evt.x);
      if (isFinite(x)) { play(false); setTime(x); }
    };
  }

  function buildTables() {
    // separations
    var seps = D.separations;
    table($('separations'), ['payload', 'command (s)', 'release (s)', 'free (s)', '|\u0394v| (m/s)', '\u0394v attachment frame (m/s)',
      'tip-off rate, body (deg/s)', 'tip-off rel. to stage (deg/s)', 'attachment drift (m)'],
      seps.map(function (s) {
        return [s.payload, fmtT(s.t_command_s), fmtT(s.t_release_s), fmtT(s.t_free_s), fmt(s.separation_velocity_mps, 4),
                vecStr(s.separation_velocity_attachment_mps), vecStr(s.tip_off_rate_body_dps), vecStr(s.tip_off_rate_relative_body_dps), fmt(s.attachment_drift_m, 3)];
      }), function (row, i) { row.className = 'click'; row.addEventListener('click', function () { play(false); setTime(seps[i].t_command_s); }); });
    var names = seps.map(function (s) { return s.payload; });
    var reqV = reqLimit('min_separation_velocity_mps'), reqT = reqLimit('max_tip_off_rate_dps');
    var bar = function (canvas, title, values, color, limit, limitLabel) {
      var sets = [{ type: 'bar', label: title, data: values, backgroundColor: color }];
      if (limit !== null) sets.push({ type: 'line', label: limitLabel, data: names.map(function () { return limit; }), borderColor: '#b91c1c', borderDash: [5, 3], pointRadius: 0, borderWidth: 1.5 });
      makeChart(canvas, { type: 'bar', data: { labels: names, datasets: sets },
        options: { plugins: { title: { display: true, text: title }, legend: { display: limit !== null } }, scales: { y: { beginAtZero: true } } } });
    };
    bar($('chart-sepvel'), 'Separation velocity (m/s)', seps.map(function (s) { return s.separation_velocity_mps; }), '#3b82f6', reqV, 'required minimum');
    bar($('chart-tipoff'), 'Tip-off rate relative to the stage (deg/s)', seps.map(function (s) {
      var w = s.tip_off_rate_relative_body_dps; return w ? Math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) : null;
    }), '#0d9488', reqT, 'allowed maximum');
    // requirements
    var reqs = D.requirements || [];
    if (!reqs.length) table($('requirements'), ['requirement'], [['none set in the scenario (requirements section)']]);
    else table($('requirements'), ['requirement', 'limit', 'worst value', 'where', 'verdict', 'margin'], reqs.map(function (r) {
      return [r.requirement, fmt(r.limit, 4), fmt(r.worst_value, 5), r.where, { text: r.pass ? 'PASS' : 'FAIL', cls: r.pass ? 'pass' : 'fail' }, fmt(r.margin, 5)];
    }));
    // pairs
    var pt = D.pair_table || [];
    table($('pair-table'), ['pair', 'monitored from (s)', 'min surface distance (m)', 'at (s)', 'min CoG distance (m)', 'at (s)', 'flags', 'first flag (s)'],
      pt.map(function (p) {
        var ft = p.first_flag_time_s || {}, first = Infinity;
        for (var k in ft) first = Math.min(first, ft[k]);
        return [p.body_a + ' / ' + p.body_b, fmtT(p.monitored_from_s), fmt(p.min_surface_distance_m, 5), fmtT(p.t_min_surface_distance_s),
                fmt(p.min_cog_distance_m, 4), fmtT(p.t_min_cog_distance_s), (p.flags || []).join(', ') || 'none', isFinite(first) ? fmtT(first) : '\u2014'];
      }), function (row, i) {
        var p = pt[i], f = p.flags || [];
        row.className = 'click' + (f.indexOf('geometry') >= 0 ? ' col' : (f.indexOf('constant_spheres') >= 0 || f.indexOf('growing_spheres') >= 0) ? ' sph' : '');
        row.addEventListener('click', function () {
          var k = -1;
          D.pairs.forEach(function (q, j) { if (D.bodies[q.a].name === p.body_a && D.bodies[q.b].name === p.body_b) k = j; });
          if (k >= 0) selectPair(k);
          play(false); setTime(p.t_min_surface_distance_s);
        });
      });
    // events
    var drawEvents = function () {
      var all = $('events-all').checked;
      var ev = D.events.filter(function (e) { return all || ['actuator_start', 'actuator_end', 'joint_destroyed'].indexOf(e.event) < 0; });
      table($('events'), ['t (s)', 'event', 'body', 'other', 'detail'], ev.map(function (e) {
        return [fmtT(e.t_s), e.event, e.body, e.other === e.body ? '' : e.other, e.detail];
      }), function (row, i) {
        row.className = 'click' + (ev[i].event === 'collision' ? ' col' : '');
        row.addEventListener('click', function () { play(false); setTime(ev[i].t_s); window.scrollTo({ top: 0, behavior: 'smooth' }); });
      });
    };
    $('events-all').addEventListener('change', drawEvents);
    drawEvents();
  }
  function reqLimit(name) {
    var r = (D.requirements || []).filter(function (x) { return x.requirement === name; })[0];
    return r ? r.limit : null;
  }

  function runPage() {
    $('run-page').hidden = false;
    var status = D.status || 'unknown';
    $('title').textContent = D.scenario;
    var badge = $('status-badge');
    badge.textContent = status === 'collision' ? 'stopped by a collision' : status;
    badge.className = 'badge ' + (status === 'completed' ? 'ok' : status === 'collision' ? 'bad' : 'warn');
    var fc = D.flag_counts || {}, nflag = 0;
    for (var k in fc) nflag += fc[k];
    var dec = D.decimation || {};
    $('headline').textContent = D.bodies.length + ' bodies, ' + D.separations.length + ' separations, ' + D.pairs_monitored +
      ' pairs monitored (' + plural(fc.geometry || 0, 'geometric contact') + ', ' + (fc.constant_spheres || 0) + ' constant-sphere, ' +
      (fc.growing_spheres || 0) + ' growing-sphere and ' + plural(fc.flyby || 0, 'fly-by flag') + '); simulated ' + fmtT(D.t_end_s) + ' of ' +
      fmtT(D.t_end_scenario_s) + ' s in ' + fmt(D.wall_time_s, 2) + ' s; trajectory shown within ' + fmt(dec.pos_tol_m * 100, 2) + ' cm and ' +
      fmt(dec.angle_tol_deg, 2) + ' deg (' + dec.samples_out + ' of ' + dec.samples_in + ' pose samples)' + (D.message ? '; ' + D.message : '');
    // the verdict in one or two lines
    var verdict = $('verdict'), say = function (text, cls) { var d = el('div', cls ? { 'class': cls } : null, text); verdict.appendChild(d); };
    D.events.forEach(function (e) {
      if (e.event === 'collision') say('COLLISION at ' + fmtT(e.t_s) + ' s: ' + e.body + ' / ' + e.other + ' \u2014 ' + e.detail, 'bad');
    });
    (D.pair_table || []).forEach(function (p) {
      var f = p.flags || [], ft = p.first_flag_time_s || {};
      if (f.indexOf('geometry') < 0 && (f.indexOf('constant_spheres') >= 0 || f.indexOf('growing_spheres') >= 0))
        say('Collision-sphere flag: ' + p.body_a + ' / ' + p.body_b + ' from ' + fmtT(Math.min(ft.constant_spheres || Infinity, ft.growing_spheres || Infinity)) +
            ' s (closest surfaces ' + fmt(p.min_surface_distance_m, 4) + ' m)', 'warn');
    });
    var cl = D.closest || {}, parts = [];
    if (cl.payloads) parts.push('between payloads ' + fmt(cl.payloads.min_surface_distance_m, 4) + ' m (' + cl.payloads.body_a + ' / ' + cl.payloads.body_b + ' at ' + fmtT(cl.payloads.t_min_surface_distance_s) + ' s)');
    if (cl.stage) parts.push('to the upper stage ' + fmt(cl.stage.min_surface_distance_m, 4) + ' m (' + (cl.stage.body_a === D.bodies[0].name ? cl.stage.body_b : cl.stage.body_a) + ' at ' + fmtT(cl.stage.t_min_surface_distance_s) + ' s)');
    if (!verdict.childNodes.length) say('No collision. ' + (parts.length ? 'Closest approach ' + parts.join('; ') + '.' : ''));
    else if (parts.length) say('Closest approach ' + parts.join('; ') + '.');
    R.follow = -1;
    R.pairBodies = [];
    R.t = D.t_start_s;
    highlights();
    buildTables();
    buildPairPlots();
    buildStagePlots();
    buildJointLoadPlots();
    try {
      buildScene();
    } catch (e) {
      fatal('The 3D view needs WebGL, which this browser did not provide: ' + e.message);
      return;
    }
    buildTimeline();
    buildActions();
    buildCameraControls();
    setCamera(hash.camera || 'iso', false);
    if (hash.follow) {
      var fi = bodyIndex(hash.follow);
      if (fi > 0) { R.follow = fi; $('follow').value = String(fi); R.offset.setLength(Math.max(3, D.bodies[fi].collision_radius_m * 12)); }
    }
    // the first pair: the one asked for, else the worst
    var pi = 0;
    if (hash.pair) D.pairs.forEach(function (p, j) { if (D.bodies[p.a].name + '/' + D.bodies[p.b].name === hash.pair) pi = j; });
    if (D.pairs.length) selectPair(pi);
    $('view-legend').textContent = 'view-frame axes at the upper stage CoG: x red, y green, z blue\ndots mark every body at any zoom';
    if (hash.zoom === 'min') $('zoom-min').click();
    if (hash.zoom === 'flag') $('zoom-flag').click();
    if (hash.zoom !== 'min' && hash.zoom !== 'flag' || hash.t !== undefined) setTime(hash.t !== undefined ? parseFloat(hash.t) : D.t_start_s);
    if (hash.noframe) $('frame-events').checked = false;
    if (hash.trails) { $('trails').checked = true; updateView(); }
    if (hash.fit) { fitAll(); updateView(); }
  }

  // ---------------------------------------------------------------------------------------
  // Monte Carlo page
  function mcPage() {
    $('mc-page').hidden = false;
    var S = D.summary, runs = S.runs || {};
    $('title').textContent = String(D.scenario).replace(/^.*\//, '').replace(/\.json$/, '') + ' \u2014 Monte Carlo';
    var badge = $('status-badge'), anyc = (S.collision_probability || {}).any_collision || {};
    var reqFail = S.requirements && S.requirements.any_requirement ? S.requirements.any_requirement.fail : 0;
    badge.textContent = (anyc.runs || 0) + ' of ' + (anyc.of || 0) + ' runs collided' +
      (S.requirements && S.requirements.items && S.requirements.items.length ? ', ' + reqFail + ' failed a requirement' : '');
    badge.className = 'badge ' + ((anyc.runs || 0) > 0 || reqFail > 0 ? 'bad' : 'ok');
    $('headline').textContent = (runs.done || 0) + ' runs (' + (runs.first_run) + '..' + (runs.last_run) + '): ' + (runs.ok || 0) + ' ok, ' +
      (runs.stopped_by_collision || 0) + ' stopped by a collision, ' + (runs.failed || 0) + ' failed; seed ' + S.seed + '; ' + D.dir;
    var cp = S.collision_probability || {}, rows = [];
    ['geometry', 'constant_spheres', 'growing_spheres', 'flyby', 'any_collision'].forEach(function (k) {
      var c = cp[k];
      if (!c) return;
      rows.push([k === 'any_collision' ? 'any collision (geometry or spheres)' : k.replace(/_/g, ' '), c.runs, c.of, fmt(c.p, 5),
                 '[' + fmt(c.ci95_lo, 5) + ', ' + fmt(c.ci95_hi, 5) + ']']);
    });
    table($('mc-prob'), ['collision kind', 'runs', 'of', 'p', '95% interval (Clopper-Pearson)'], rows);
    var cl = S.claim || {};
    $('mc-claim').textContent = 'Claim p \u2264 ' + fmt((cl.p_max || 0) * 100, 3) + '% at ' + fmt((cl.confidence || 0) * 100, 1) +
      '% confidence: needs ' + cl.runs_needed_with_zero_collisions + ' runs without a collision \u2014 ' + (cl.met ? 'met.' : 'not met by this campaign.');
    // clearance histograms
    var pairSel = $('mc-pair');
    D.clearance.forEach(function (c, i) { pairSel.appendChild(el('option', { value: String(i) }, c.pair)); });
    var chC = histChart($('chart-mc-clearance'), 'Minimum surface distance', 'm', '#3b82f6');
    var statsFor = function (pair) { return (S.clearance || []).filter(function (c) { return c.pair === pair; })[0]; };
    var showPair = function (i) {
      var c = D.clearance[i];
      if (!c) return;
      setHist(chC, c.min_surface_m, 'Minimum surface distance ' + c.pair);
      var st = statsFor(c.pair), m = st ? st.min_surface_m : {};
      table($('mc-pair-stats'), ['n', 'min', 'p1', 'p5', 'p50', 'mean', 'sigma', 'max', 'run of the min'],
        [[m.n, fmt(m.min, 5), fmt(m.p1, 5), fmt(m.p5, 5), fmt(m.p50, 5), fmt(m.mean, 5), fmt(m.sigma, 5), fmt(m.max, 5), st ? st.run_of_min : '']]);
    };
    pairSel.addEventListener('change', function () { showPair(parseInt(this.value, 10)); });
    showPair(0);
    var plSel = $('mc-payload');
    D.separations.forEach(function (s, i) { plSel.appendChild(el('option', { value: String(i) }, s.payload)); });
    var chV = histChart($('chart-mc-sepvel'), 'Separation velocity', 'm/s', '#10b981');
    var chT = histChart($('chart-mc-tipoff'), 'Tip-off rate relative to the stage', 'deg/s', '#0d9488');
    var showPayload = function (i) {
      var s = D.separations[i];
      if (!s) return;
      setHist(chV, s.sep_vel_mps, 'Separation velocity ' + s.payload);
      setHist(chT, s.tip_off_dps, 'Tip-off rate ' + s.payload);
    };
    plSel.addEventListener('change', function () { showPayload(parseInt(this.value, 10)); });
    showPayload(0);
    table($('mc-worst'), ['run', 'min surface distance (m)', 'pair', 'status', 'replay'], (S.worst_runs || []).map(function (w) {
      var code = el('code', null, w.replay);
      return [w.run, fmt(w.min_surface_m, 5), w.pair, w.status, { node: code }];
    }));
    mcRequirements(S);
    mcTornado(S);
  }

  // ---------------------------------------------------------------------------------------
  // Monte Carlo page: requirements (mc_summary.json "requirements", "close_approaches")
  function mcRequirements(S) {
    var R2 = S.requirements, fly = (S.close_approaches || {}).flyby;
    if (fly) $('mc-flyby').textContent = 'Close fly-bys (a close approach, not a collision): ' + fly.runs + ' of ' + fly.of +
      ' runs, p = ' + fmt(fly.p, 5) + ', 95% [' + fmt(fly.ci95_lo, 5) + ', ' + fmt(fly.ci95_hi, 5) + '].';
    if (!R2) { $('mc-req-panel').hidden = true; return; }
    var v = $('mc-req-verdict');
    v.textContent = R2.verdict;
    v.className = 'req-verdict ' + ((R2.any_requirement || {}).fail > 0 ? 'bad' : (R2.all_met ? 'ok' : 'warn'));
    var items = R2.items || [];
    var pf = function (c) { return { text: c.fail + ' / ' + c.runs, cls: c.fail > 0 ? 'fail' : 'pass' }; };
    table($('mc-req'), ['requirement', 'limit', 'runs failing', 'p_fail', '95% interval', 'margin min', 'margin p1', 'margin p50', 'worst run'],
      items.map(function (it) {
        var w = (it.worst_runs || [])[0], m = it.margin || {};
        return [it.requirement, fmt(it.limit, 5) + ' ' + it.unit, pf(it), fmt(it.p_fail, 5), '[' + fmt(it.ci95_lo, 5) + ', ' + fmt(it.ci95_hi, 5) + ']',
                fmt(m.min, 5), fmt(m.p1, 5), fmt(m.p50, 5), w ? w.run + ' (' + w.where + ')' : '\u2014'];
      }));
    var sel = $('mc-req-select');
    items.forEach(function (it, i) { sel.appendChild(el('option', { value: String(i) }, it.requirement)); });
    var show = function (i) {
      var it = items[i];
      if (!it) return;
      var targets = (it.per_target || []).slice().sort(function (a, b) { return (a.margin.min || 0) - (b.margin.min || 0); });
      table($('mc-req-targets'), [it.requirement.indexOf('clearance') >= 0 ? 'pair' : 'payload', 'runs failing', 'p_fail', '95% interval',
                                  'margin min', 'margin p1', 'margin p50', 'run of the min'],
        targets.map(function (t) {
          return [t.where, pf(t), fmt(t.p_fail, 5), '[' + fmt(t.ci95_lo, 5) + ', ' + fmt(t.ci95_hi, 5) + ']', fmt(t.margin.min, 5),
                  fmt(t.margin.p1, 5), fmt(t.margin.p50, 5), t.run_of_min_margin];
        }));
      table($('mc-req-worst'), ['run', 'value (' + it.unit + ')', 'margin', 'where', 'status', 'replay'], (it.worst_runs || []).map(function (w) {
        return [w.run, fmt(w.value, 5), { text: fmt(w.margin, 5), cls: w.pass ? 'pass' : 'fail' }, w.where, w.status, { node: el('code', null, w.replay) }];
      }));
    };
    sel.addEventListener('change', function () { show(parseInt(this.value, 10)); });
    show(0);
  }

  // ---------------------------------------------------------------------------------------
  // Monte Carlo page: sensitivity tornado (mc_summary.json "sensitivity")
  function mcTornado(S) {
    var metrics = ((S.sensitivity || {}).metrics || []).filter(function (m) { return m.parameters && m.parameters.length; });
    if (!metrics.length) { $('mc-sens-panel').hidden = true; return; }
    var sel = $('mc-sens-select');
    metrics.forEach(function (m, i) { sel.appendChild(el('option', { value: String(i) }, m.metric + ' \u2014 ' + m.target)); });
    var chart = makeChart($('chart-mc-tornado'), {
      type: 'bar',
      data: { labels: [], datasets: [{ label: 'Spearman rho', data: [], backgroundColor: [] }] },
      options: { indexAxis: 'y', plugins: { legend: { display: false }, title: { display: true, text: '' },
                 tooltip: { callbacks: { label: function (ctx) { var p = chart.mastParams[ctx.dataIndex];
                   return 'rho ' + fmt(p.rho, 3) + ', p ' + fmt(p.p, 3) + ' (n ' + p.n + ')'; } } } },
                 scales: { x: { min: -1, max: 1, title: { display: true, text: 'Spearman rank correlation with the metric' } },
                           y: { ticks: { autoSkip: false } } } }
    });
    var show = function (i) {
      var m = metrics[i];
      var ps = m.parameters.slice(0, 15);
      chart.mastParams = ps;
      chart.data.labels = ps.map(function (p) { return p.parameter + (p.significant ? '' : ' (n.s.)'); });
      chart.data.datasets[0].data = ps.map(function (p) { return p.rho; });
      chart.data.datasets[0].backgroundColor = ps.map(function (p) { return !p.significant ? '#cbd5e1' : p.rho > 0 ? '#2563eb' : '#dc2626'; });
      chart.options.plugins.title.text = m.metric + ' (' + m.target + '): the ' + ps.length + ' strongest of ' + (S.sensitivity.parameters || ps.length) + ' drawn values';
      chart.canvas.parentNode.style.height = Math.max(170, 40 + 22 * ps.length) + 'px';
      chart.update();
    };
    sel.addEventListener('change', function () { show(parseInt(this.value, 10)); });
    // first the run-level metric of the first requirement that failed, if any
    var failed = ((S.requirements || {}).items || []).filter(function (it) { return it.fail > 0; })[0], first = 0;
    if (failed) metrics.forEach(function (m, i) { if (!first && m.metric === failed.requirement && m.target === 'worst') first = i; });
    sel.value = String(first);
    show(first);
  }

  // ---------------------------------------------------------------------------------------
  // self-test (make test-browser): the verdict goes into #selftest-verdict as JSON
  function canvasStats() {
    var gl = R.renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    var bg = [0x0b, 0x10, 0x20], n = 0;
    for (var i = 0; i < px.length; i += 4)
      if (Math.abs(px[i] - bg[0]) + Math.abs(px[i + 1] - bg[1]) + Math.abs(px[i + 2] - bg[2]) > 24) n++;
    return { width: w, height: h, non_background: n, fraction: n / (w * h), pixels: px };
  }
  // at each event, in the default (isometric) view, every body involved is inside the canvas
  // (its CoG and its collision sphere's centre projected within the viewport, in front of the
  // camera), and so is each at 20 s into a separation
  function framingCheck() {
    var misses = [], checked = 0, v3 = new THREE.Vector3();
    R.follow = -1;
    R.actions.forEach(function (a) {
      [a.t, Math.min(a.t1 - 1, a.t + 20)].forEach(function (t) {
        setCamera('iso', false);
        setTime(t);
        a.bodies.forEach(function (i) {
          checked++;
          v3.copy(R.objects[i].pos).project(R.camera);
          if (!(Math.abs(v3.x) <= 1 && Math.abs(v3.y) <= 1 && v3.z > -1 && v3.z < 1))
            misses.push(fmtT(t) + ' s ' + D.bodies[i].name + ' (' + a.what + ')');
        });
      });
    });
    return { events: R.actions.length, body_checks: checked, outside: misses.slice(0, 20), ok: misses.length === 0 };
  }
  // the stage and joint-load plots have data, the mode band and the scale bar are drawn
  function runPlotsCheck() {
    var n = function (c) { return c ? c.data.datasets.reduce(function (s, d) { return s + d.data.length; }, 0) : 0; };
    var r = { stage_rate_points: n(R.chStageRate), stage_torque_points: n(R.chStageTorque), modes: (R.modes || []).length,
              joint_load_payloads: (D.joint_loads || []).length, joint_force_points: n(R.chJlForce),
              joint_torque_points: n(R.chJlTorque), scale_bar_m: R.scaleBarM,
              label_overlaps: labelOverlaps() };
    r.ok = (!D.stage || r.stage_rate_points > 0 && r.stage_torque_points > 0) &&
           (!r.joint_load_payloads || r.joint_force_points > 0 && r.joint_torque_points > 0) &&
           r.scale_bar_m > 0 && r.label_overlaps === 0;
    return r;
  }
  function labelOverlaps() {
    var b = R.labelBoxes || [], n = 0;
    for (var i = 0; i < b.length; i++)
      for (var j = i + 1; j < b.length; j++)
        if (b[i].x0 < b[j].x1 && b[j].x0 < b[i].x1 && b[i].y0 < b[j].y1 && b[j].y0 < b[i].y1) n++;
    return n;
  }
  // every histogram's tick labels differ from each other
  function histogramLabelsCheck() {
    var repeats = [];
    charts.forEach(function (c) {
      var l = c.data.labels || [];
      if (c.config.type === 'bar' && l.length && new Set(l).size !== l.length) repeats.push(c.canvas.id);
    });
    return { repeated: repeats, ok: repeats.length === 0 };
  }
  function selftest() {
    var v = { kind: D.kind, checks: {}, errors: [] };
    try {
      if (D.kind === 'run') {
        var t0 = D.t_start_s, t1 = D.t_end_s;
        setCamera('iso', false);
        R.follow = -1;
        setTime(t0);
        var a = canvasStats();
        var p0 = R.objects.map(function (o) { return o.group.position.clone(); });
        // at the end the separated bodies have moved
        setTime(t1);
        fitAll(); updateView();
        var b = canvasStats();
        var p1 = R.objects.map(function (o) { return o.group.position.clone(); });
        var moved = 0, maxMove = 0;
        p0.forEach(function (p, i) { var d = p.distanceTo(p1[i]); maxMove = Math.max(maxMove, d); if (d > 0.05) moved++; });
        var diff = 0;
        for (var i = 0; i < a.pixels.length; i += 4)
          if (Math.abs(a.pixels[i] - b.pixels[i]) + Math.abs(a.pixels[i + 1] - b.pixels[i + 1]) + Math.abs(a.pixels[i + 2] - b.pixels[i + 2]) > 24) diff++;
        v.checks.canvas = { width: a.width, height: a.height, non_background_t0: a.non_background, fraction_t0: a.fraction,
                            non_background_t1: b.non_background, ok: a.fraction > 0.002 && b.non_background > 0 };
        v.checks.timeline_moves_bodies = { bodies_moved: moved, max_move_m: maxMove, pixels_changed: diff, ok: moved > 0 && diff > 100 };
        // the camera presets all draw something
        var blank = [];
        CAMERAS.forEach(function (c) { setCamera(c.id, false); setTime(t0); if (canvasStats().non_background === 0) blank.push(c.id); });
        v.checks.cameras = { presets: CAMERAS.length, blank: blank, ok: blank.length === 0 };
        // trails at the end: one per payload that separated (or flew free)
        $('trails').checked = true;
        setTime(t1);
        var moving = D.bodies.filter(function (b) { return b.role !== 'upper_stage' && b.t_command_s !== null || b.t_free_s === 0; }).length;
        var shown = R.objects.filter(function (o) { return o.trail && o.trail.visible && o.trail.geometry.drawRange.count >= 2; }).length;
        v.checks.trails = { expected: moving, shown: shown, ok: shown === moving };
        $('trails').checked = false;
        v.checks.framing = framingCheck();
        v.checks.run_plots = runPlotsCheck();
        setCamera(hash.camera || 'iso', false);
        setTime(hash.t !== undefined ? parseFloat(hash.t) : t0);
      }
      var empty = [], points = 0;
      charts.forEach(function (c, i) {
        var n = 0;
        c.data.datasets.forEach(function (d) { n += (d.data || []).filter(function (x) { return x !== null && (typeof x !== 'object' || x.y !== null); }).length; });
        points += n;
        if (n === 0) empty.push(c.canvas.id || String(i));
      });
      var expected = D.kind === 'run' ? (D.pairs.length ? 5 : 2) + (D.stage ? 2 : 0) + ((D.joint_loads || []).length ? 2 : 0) : (D.summary.sensitivity ? 4 : 3);
      if (D.kind === 'run' && !D.pairs.length) empty = empty.filter(function (id) { return ['chart-distance', 'chart-velocity', 'chart-flags'].indexOf(id) < 0; });
      v.checks.charts = { charts: charts.length, expected_at_least: expected, points: points, empty: empty, ok: charts.length >= expected && empty.length === 0 };
      if (D.kind === 'campaign' && D.summary.requirements) {
        // the requirements section: the verdict line and one row per requirement
        var items = (D.summary.requirements.items || []).length, reqRows = document.querySelectorAll('#mc-req tbody tr').length;
        v.checks.requirements = { verdict: $('mc-req-verdict').textContent, items: items, rows: reqRows,
                                  ok: $('mc-req-verdict').textContent.length > 0 && reqRows === items };
      }
      if (D.kind === 'campaign') v.checks.histogram_labels = histogramLabelsCheck();
      var rows = document.querySelectorAll('table tbody tr').length;
      v.checks.tables = { rows: rows, ok: rows > 0 };
    } catch (e) {
      v.errors.push('selftest: ' + (e && e.stack || e));
    }
    v.errors = v.errors.concat(window.MAST_ERRORS);
    var ok = v.errors.length === 0;
    for (var k in v.checks) ok = ok && v.checks[k].ok;
    v.ok = ok;
    var out = $('selftest-verdict');
    out.textContent = JSON.stringify(v);
    out.hidden = false;
    document.title = 'selftest ' + (ok ? 'ok' : 'FAILED');
  }

  // ---------------------------------------------------------------------------------------
  function main() {
    if (typeof THREE === 'undefined' || typeof Chart === 'undefined') {
      fatal('three.js or Chart.js did not load (the page inlines them from libjs-three and libjs-chart.js).');
      return;
    }
    try {
      D = JSON.parse($('mast-data').textContent);
    } catch (e) {
      fatal('The report data is not valid JSON: ' + e.message);
      return;
    }
    if (D.kind === 'run') runPage();
    else if (D.kind === 'campaign') mcPage();
    else fatal('Unknown report kind ' + D.kind);
    if (hash.selftest) selftest();
  }
  main();
})();
