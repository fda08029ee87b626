// MAST report page script, part 4 of 5: the Monte Carlo page. embed_template.cmake joins the parts
// in order into one script (one function scope: part 1 opens it, part 5 closes it).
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

