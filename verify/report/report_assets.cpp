#include "report_assets.h"

namespace tetreport {

const char* const kReportStyle = R"CSS(
body { font: 14px/1.4 system-ui, sans-serif; margin: 0 auto; max-width: 1240px; padding: 0 16px 40px; color: #222; }
h1 { font-size: 40px; margin: 0 24px 0 0; letter-spacing: 2px; }
h2 { font-size: 20px; margin: 28px 0 8px; border-bottom: 1px solid #ccc; }
code, .mono { font-family: ui-monospace, monospace; font-size: 12px; }
.verdict { display: flex; align-items: center; padding: 14px 20px; margin-top: 16px; border-radius: 6px; }
.verdict.pass { background: #e3f5e1; border: 2px solid #2e8b2e; }
.verdict.fail { background: #fde4e1; border: 2px solid #c62828; }
.verdict.pass h1 { color: #2e7d32; } .verdict.fail h1 { color: #c62828; }
.facts td { padding: 1px 10px 1px 0; vertical-align: top; }
table.checks { border-collapse: collapse; width: 100%; }
table.checks td.figures { width: 38%; } table.checks td.culprits { width: 44%; }
.note { margin-top: 2px; }
table.checks th, table.checks td { border: 1px solid #ddd; padding: 4px 6px; vertical-align: top; text-align: left; }
table.checks th { background: #f3f3f3; }
tr.fail td.status { background: #c62828; color: #fff; font-weight: bold; }
tr.pass td.status { background: #2e7d32; color: #fff; }
tr.skip td.status { background: #999; color: #fff; }
div.counts, td.culprits { font-family: ui-monospace, monospace; font-size: 12px; }
td.culprits div { margin-bottom: 3px; }
a.tet { color: #b71c1c; cursor: pointer; text-decoration: underline; }
.figure { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
svg.cut { display: block; max-width: 100%; max-height: 820px; border: 1px solid #ccc; background: #fff; }
svg.cut .frame { fill: none; stroke: #999; stroke-dasharray: 4 4; vector-effect: non-scaling-stroke; }
svg.cut .cut-other { fill: #d9dee6; stroke: #6b7686; stroke-width: 0.5px; vector-effect: non-scaling-stroke; }
svg.cut .cut-worst polygon, svg.cut .cut-worst-rest { fill: #f5a623; stroke: #8a5a00; stroke-width: 0.8px; vector-effect: non-scaling-stroke; }
svg.cut .cut-culprit polygon { fill: #e53935; stroke: #7f0000; stroke-width: 1.5px; vector-effect: non-scaling-stroke; }
svg.cut .ring circle { fill: none; stroke: #e53935; stroke-width: 2px; vector-effect: non-scaling-stroke; }
svg.cut polygon.focus { stroke: #000; stroke-width: 4px; }
.legend span.swatch { display: inline-block; width: 14px; height: 14px; vertical-align: -2px; margin: 0 4px 0 12px; border: 1px solid #555; }
.sw-other { background: #d9dee6; } .sw-worst { background: #f5a623; } .sw-culprit { background: #e53935; }
.charts { display: grid; grid-template-columns: repeat(auto-fill, minmax(580px, 1fr)); gap: 12px; }
svg.hist { width: 100%; background: #fff; border: 1px solid #eee; }
svg.hist .bar { fill: #5c7cba; } svg.hist .bar2 { fill: #9ccc65; } svg.hist .bar-alert { fill: #e53935; }
svg.hist .grid { stroke: #eee; } svg.hist .axis { stroke: #555; }
svg.hist text { font-size: 10px; fill: #333; } svg.hist .chart-title { font-size: 13px; font-weight: bold; }
svg.hist .axis-label { font-size: 11px; } svg.hist text.count-in { fill: #fff; }
table.small { border-collapse: collapse; } table.small td, table.small th { border: 1px solid #ddd; padding: 2px 8px; text-align: right; }
#focus-note { color: #b71c1c; min-height: 1.4em; }
.muted { color: #666; }
)CSS";

// Clicking a culprit tet id in the tables outlines its section in the cut (or says that it
// does not cross the plane). The last line marks the page as fully scripted, which the test
// reads back from chromium's DOM.
const char* const kReportScript = R"JS(
(function () {
  var note = document.getElementById('focus-note');
  var links = document.querySelectorAll('a.tet');
  for (var i = 0; i < links.length; ++i) {
    links[i].addEventListener('click', function (ev) {
      ev.preventDefault();
      var id = this.getAttribute('data-tet');
      var old = document.querySelectorAll('svg.cut polygon.focus');
      for (var j = 0; j < old.length; ++j) old[j].classList.remove('focus');
      var hit = document.querySelector('svg.cut polygon[data-tet="' + id + '"]');
      if (hit) {
        hit.classList.add('focus');
        hit.parentNode.appendChild(hit);
        note.textContent = 'tet ' + id + ' outlined in black';
        document.getElementById('cut').scrollIntoView();
      } else {
        note.textContent = 'tet ' + id + ' does not cross this cut (or is not drawn)';
      }
    });
  }
  document.documentElement.setAttribute('data-report', 'ready');
})();
)JS";

}  // namespace tetreport
