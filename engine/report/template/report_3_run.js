// MAST report page script, part 3 of 5: the run page: time and playback, plots, tables.
// embed_template.cmake joins the parts in order into one script (one function scope: part 1 opens
// it, part 5 closes it).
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
    reapproachMarks(mark);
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
        segment: {
          borderDash: function(ctx) {
            return p.exact[ctx.p0DataIndex] && p.exact[ctx.p1DataIndex] ? undefined : [5, 4];
          }
        }
      }),
      ds('CoG distance', xy(p.cog, pos), '#dc2626', {spanGaps: true}),
      ds('collision spheres: sum of radii', sphereSum, '#111827', {borderWidth: 2}),
      ds('growing spheres', xy(p.grow, pos), '#6b7280', {borderDash: [6, 3]}),
      ds('contact threshold', [{x: p.t[0], y: thr}, {x: tEnd, y: thr}], '#9ca3af',
         {borderDash: [2, 3], borderWidth: 1})
    ];
    // the clearance monitor's minima (found at its own steps, between the output samples)
    var mins = [{ x: p.summary.t_min_surface_distance_s, y: pos(p.summary.min_surface_distance_m) }];
    if (p.summary.flyby_refined_time_s !== undefined)
      mins.push({ x: p.summary.flyby_refined_time_s, y: pos(p.summary.flyby_refined_min_distance_m) });
    R.chDist.data.datasets.push(ds('minimum surface distance (clearance monitor)', mins, '#1e3a8a',
      { showLine: false, pointRadius: 5, pointStyle: 'triangle', borderColor: '#1e3a8a' }));
    // the monitor's minima between its checks (pair_samples.csv): located (parabola), refined
    // (re-simulated at refine_dt_s), swept (the contact); the surface curve passes through them
    var between = [];
    for (var k = 0; k < p.t.length; k++)
      if (p.kind && p.kind[k]) between.push({x: p.t[k], y: pos(p.surf[k])});
    if (between.length)
      R.chDist.data.datasets.push(
          ds('minima between checks (located, refined, swept)', between, '#0f766e',
             {showLine: false, pointRadius: 3, pointStyle: 'circle'}));
    R.chDist.options.plugins.title.text = 'Distance ' + D.bodies[p.a].name + ' / ' + D.bodies[p.b].name;
    R.chDist.options.scales.y.min = floor;
    R.chVel.data.datasets = [
      ds('|relative velocity| of the CoGs', xy(p.dv), '#7c3aed', {spanGaps: true}),
      ds('range rate (d/dt CoG distance)', xy(p.rdot), '#0d9488',
         {borderDash: [5, 3], spanGaps: true})
    ];
    R.chFlag.data.datasets = [ds('collision flag', xy(p.flags, function (v) { return flagLevel(v); }), '#b91c1c', { stepped: true, borderWidth: 2 })];
    [R.chDist, R.chVel, R.chFlag].forEach(function (c) { c.update(); });
    var s = p.summary, ft = s.first_flag_time_s || {}, notes = [];
    notes.push('minimum surface distance ' + fmt(s.min_surface_distance_m, 5) + ' m at ' + fmtT(s.t_min_surface_distance_s) + ' s; minimum CoG distance ' + fmt(s.min_cog_distance_m, 4) + ' m at ' + fmtT(s.t_min_cog_distance_s) + ' s');
    if (s.flyby_refined_min_distance_m !== undefined)
      notes.push(
          'fly-by refined minimum ' + fmt(s.flyby_refined_min_distance_m, 5) + ' m at ' +
          fmtT(s.flyby_refined_time_s) + ' s');
    notes.push(
        'curves: pairs.csv at the output rate and, within 60 s of each minimum and flag, every check of the clearance monitor (pair_samples.csv)');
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
    reapproachTable();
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
    buildActuatorPlots();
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

