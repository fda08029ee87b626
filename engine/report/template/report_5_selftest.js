// MAST report page script, part 5 of 5: the self-test (make test-browser) and main.
// embed_template.cmake joins the parts in order into one script (one function scope: part 1 opens
// it, part 5 closes it).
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
    var r = {
      stage_rate_points: n(R.chStageRate),
      stage_torque_points: n(R.chStageTorque),
      modes: (R.modes || []).length,
      joint_load_payloads: (D.joint_loads || []).length,
      joint_force_points: n(R.chJlForce),
      joint_torque_points: n(R.chJlTorque),
      scale_bar_m: R.scaleBarM,
      actuator_payloads: (D.actuator_forces || []).length,
      actuator_force_points: n(R.chActForce),
      actuator_peak_n: (D.actuator_forces || []).length ? D.actuator_forces[0].peak_n : null,
      label_overlaps: labelOverlaps()
    };
    r.ok = (!D.stage || r.stage_rate_points > 0 && r.stage_torque_points > 0) &&
        (!r.joint_load_payloads || r.joint_force_points > 0 && r.joint_torque_points > 0) &&
        (!r.actuator_payloads || r.actuator_force_points > 0 && r.actuator_peak_n > 0) &&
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
  // every pair's series has a sample within 5 ms of its reported minimum, of that distance
  // (the page's 6 decimals), and the plot of the selected pair zoomed to "closest approach
  // +-60 s" draws a surface curve there (more than two points), not only the marker
  function pairMinimumCheck() {
    var far = [], r = {pairs: D.pairs.length};
    D.pairs.forEach(function(p) {
      var tm = p.summary.t_min_surface_distance_s, dm = p.summary.min_surface_distance_m,
          best = Infinity;
      for (var k = 0; k < p.t.length; k++)
        if (p.surf[k] !== null && Math.abs(p.surf[k] - dm) <= 1e-6 + 1e-6 * dm)
          best = Math.min(best, Math.abs(p.t[k] - tm));
      if (!(best <= 0.005))
        far.push(
            D.bodies[p.a].name + '/' + D.bodies[p.b].name +
            (isFinite(best) ? ' ' + fmt(best, 3) + ' s off' : ' no sample of the minimum'));
    });
    r.without_minimum = far.slice(0, 12);
    if (D.pairs.length) {
      var keep = R.pair, p = D.pairs[R.pair];
      $('zoom-min').click();
      var tm = p.summary.t_min_surface_distance_s, x = R.chDist.scales.x;
      r.selected = D.bodies[p.a].name + '/' + D.bodies[p.b].name;
      r.zoom_s = [x.min, x.max];
      r.curve_points_in_zoom =
          R.chDist.data.datasets[0]
              .data.filter(function(q) { return q.y !== null && q.x >= tm - 60 && q.x <= tm + 60; })
              .length;
      var near = R.chDist.data.datasets[0].data.filter(function(
          q) { return Math.abs(q.x - tm) <= 0.005; });
      r.curve_at_minimum =
          near.length ? Math.min.apply(null, near.map(function(q) { return q.y; })) : null;
      r.flyby_refined_m = p.summary.flyby_refined_min_distance_m === undefined ?
          null :
          p.summary.flyby_refined_min_distance_m;
      r.summary_min_m = p.summary.min_surface_distance_m;
      $('zoom-all').click();
      selectPair(keep);
      r.ok = far.length === 0 && r.curve_points_in_zoom > 2 && near.length > 0 &&
          (r.flyby_refined_m === null || r.flyby_refined_m >= r.summary_min_m - 1e-9);
    } else {
      r.ok = true;
    }
    return r;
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
        v.checks.pair_minimum = pairMinimumCheck();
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
      var expected = D.kind === 'run' ? (D.pairs.length ? 5 : 2) + (D.stage ? 2 : 0) +
              ((D.joint_loads || []).length ? 2 : 0) + ((D.actuator_forces || []).length ? 1 : 0) :
                                        (D.summary.sensitivity ? 4 : 3);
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
