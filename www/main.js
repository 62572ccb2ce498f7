// Modal table of the default case study. ES module, no framework, no CDN; the DOM is built
// with textContent only (never innerHTML with data).

/** Paper Table 1, ω1..ω8 (nondimensional). */
const TABLE1 = [0.376, 0.581, 0.734, 0.96, 1.02, 1.109, 1.163, 1.757];

const $ = (id) => document.getElementById(id);

function cell(row, text, className) {
  const td = document.createElement('td');
  td.textContent = text;
  if (className) td.className = className;
  row.appendChild(td);
  return td;
}

function showError(err) {
  const box = $('error');
  box.textContent = `Error: ${err && err.message ? err.message : String(err)}`;
  box.hidden = false;
  $('status').textContent = '';
}

function render(r) {
  $('tc').textContent = `${r.tc.toPrecision(6)} s`;
  $('length').textContent = `${r.lengthScale.toPrecision(6)} m`;
  $('velocity').textContent = `${(r.lengthScale / r.tc).toPrecision(5)} m/s`;
  $('ndof').textContent = String(r.dofs.length);

  const body = $('modes').tBodies[0];
  body.replaceChildren();
  r.omega.forEach((w, s) => {
    const row = document.createElement('tr');
    cell(row, String(s + 1));
    cell(row, w.toFixed(5), 'num');
    cell(row, r.freqHz[s].toFixed(3), 'num');
    cell(row, r.symmetry[s]);
    const paper = TABLE1[s];
    if (paper === undefined) {
      cell(row, '—', 'num');
      cell(row, '—', 'num');
    } else {
      const rel = (w - paper) / paper;
      cell(row, paper.toString(), 'num');
      cell(row, `${(100 * rel).toFixed(2)} %`, Math.abs(rel) <= 0.01 ? 'num ok' : 'num off');
    }
    body.appendChild(row);
  });
  $('results').hidden = false;
}

async function main() {
  let lib;
  try {
    lib = await import('./pkg/roller_battery.js');
    await lib.default(); // instantiate the wasm module (web target's default export)
    lib.init();
  } catch (err) {
    showError(new Error(`cannot load ./pkg/roller_battery.js (build it with scripts/serve.sh): ${err && err.message ? err.message : err}`));
    return;
  }
  try {
    const params = lib.defaultParams();
    const t0 = performance.now();
    const r = lib.modal(params);
    const ms = performance.now() - t0;
    render(r);
    $('status').textContent = `Default case study: ${r.omega.length} modes computed in ${ms.toFixed(1)} ms.`;
  } catch (err) {
    showError(err);
  }
}

main();
