// MAST report page script, part 3s: the separation loads of the run page: the fixed joint's
// force and torque on each payload (joint_loads.csv, paper Fig. 8) and each separation
// actuator's force over its payload's actuation (actuator_forces.csv), with the peak force and
// the payload's separation velocity and tip-off rate against the requirements. (Joined after
// part 3 into the one function scope.)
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
  // the springs' force per actuator for the selected payload during its separation
  function buildActuatorPlots() {
    var A = D.actuator_forces || [], sel = $('act-payload');
    if (!A.length) {
      sel.appendChild(el('option', null, 'none'));
      $('act-note').textContent = 'actuator_forces.csv has no rows (no payload was pushed by a spring).';
      return;
    }
    A.forEach(function (a, i) { sel.appendChild(el('option', { value: String(i) }, a.payload)); });
    R.chActForce = makeChart($('chart-act-force'), { type: 'line', data: { datasets: [] }, options: lineOpts('Actuator force on the payload (along its push direction)', 'N') });
    clickToSeek(R.chActForce);
    var COLORS = ['#2563eb', '#059669', '#7c3aed', '#d97706', '#0891b2', '#be185d', '#4d7c0f', '#475569'];
    var show = function (i) {
      var a = A[i];
      R.chActForce.data.datasets = a.actuators.map(function (s, k) {
        var pts = s.t.map(function (t, n) { return { x: t, y: s.force_n[n] }; });
        // (dashed every second one: matched springs draw one over the other)
        return ds('actuator ' + s.index, pts, COLORS[k % COLORS.length], { pointRadius: 1.5, borderDash: k % 2 ? [6, 4] : undefined });
      });
      R.chActForce.data.datasets.push(ds('peak', [{ x: a.peak_t_s, y: a.peak_n }], '#b91c1c', { showLine: false, pointRadius: 5, pointStyle: 'triangle' }));
      R.chActForce.update();
      var sep = (D.separations || []).filter(function (s) { return s.payload === a.payload; })[0];
      var notes = [a.payload + ': ' + a.actuators.length + (a.actuators.length === 1 ? ' actuator' : ' actuators') +
        ', peak force ' + fmt(a.peak_n, 4) + ' N (actuator ' + a.peak_actuator + ' at ' + fmtT(a.peak_t_s) + ' s)',
        'impulse delivered ' + a.actuators.map(function (s) { return fmt(s.impulse_ns, 4); }).join(', ') + ' N s'];
      if (sep) {
        var reqV = reqLimit('min_separation_velocity_mps'), reqT = reqLimit('max_tip_off_rate_dps');
        var w = sep.tip_off_rate_relative_body_dps, wn = w ? Math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) : null;
        notes.push('separation velocity ' + fmt(sep.separation_velocity_mps, 4) + ' m/s' +
          (reqV !== null ? ' (required >= ' + fmt(reqV, 4) + ': ' + (sep.separation_velocity_mps >= reqV ? 'met' : 'NOT met') + ')' : ''));
        if (wn !== null) notes.push('tip-off rate relative to the stage ' + fmt(wn, 4) + ' deg/s' +
          (reqT !== null ? ' (allowed <= ' + fmt(reqT, 4) + ': ' + (wn <= reqT ? 'met' : 'NOT met') + ')' : ''));
      }
      $('act-note').textContent = notes.join('; ') + '.';
      R.actPayload = i;
    };
    sel.addEventListener('change', function () { show(parseInt(this.value, 10)); });
    var first = 0;
    A.forEach(function (a, i) { if (hash.act === a.payload) first = i; });
    sel.value = String(first);
    show(first);
  }
