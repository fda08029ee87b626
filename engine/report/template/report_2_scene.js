// MAST report page script, part 2 of 5: the run page: the 3D scene, trails, camera, labels, event
// framing. embed_template.cmake joins the parts in order into one script (one function scope: part
// 1 opens it, part 5 closes it).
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

