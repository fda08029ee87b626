// MAST report page: 3D playback (three.js), pair plots and tables (Chart.js) of a run, or the
// histograms and tables of a Monte Carlo campaign. The data is the JSON in #mast-data
// (docs/report.md). Hash options: #t=SECONDS, #camera=NAME, #follow=BODY, #pair=A/B,
// #selftest (runs the checks of `make test-browser` and writes a verdict into the page).
// Part 1 of 5 (helpers, tables and charts): embed_template.cmake joins report_1..5_*.js in
// order into one script, whose one function scope this part opens and part 5 closes.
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

