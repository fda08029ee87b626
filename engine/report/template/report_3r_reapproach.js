// MAST report page script, part 3r: the run page's re-approaches (summary.json
// pairs[].reapproaches, flattened by reapproach_table.cpp): every local minimum of a pair's
// surface distance below the report distance, with its orbit and the clearance check, as a
// table and as timeline marks. (Joined after part 3 into the one function scope.)
  function reapproachTable() {
    var ra = D.reapproaches || [];
    if (!ra.length) { table($('reapproaches'), ['re-approach'], [['none below the report distance']]); return; }
    table($('reapproaches'), ['t (s)', 'pair', 'orbit', 'surface distance (m)', 'exact', 'relative speed (m/s)', 'min clearance'],
      ra.map(function (r) {
        var v = r.min_clearance_pass === undefined ? '\u2014' : { text: r.min_clearance_pass ? 'PASS' : 'FAIL', cls: r.min_clearance_pass ? 'pass' : 'fail' };
        return [fmtT(r.t_s), r.pair, r.orbit, fmt(r.surface_distance_m, 4), r.surface_exact ? 'yes' : 'sphere gap', fmt(r.relative_speed_mps, 4), v];
      }), function (row, i) {
        row.className = 'click' + (ra[i].min_clearance_pass === false ? ' col' : '');
        row.addEventListener('click', function () { play(false); setTime(ra[i].t_s); });
      });
  }
  function reapproachMarks(mark) {
    (D.reapproaches || []).forEach(function (r) {
      mark(r.t_s, 'reap', fmtT(r.t_s) + ' s  re-approach ' + r.pair + ' at ' + fmt(r.surface_distance_m, 3) + ' m (orbit ' + r.orbit + ')');
    });
  }
