// Exports: PNG and SVG through the plotting library, CSV and JSON of the curves with the
// parameters and options they were computed for. Files are built client-side (Blob URLs).

import { el } from './util.js';

export function download(filename, mime, text) {
  const blob = text instanceof Blob ? text : new Blob([text], { type: mime });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.rel = 'noopener';
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

function csvCell(v) {
  if (v === null || v === undefined) return '';
  if (typeof v === 'number') return Number.isFinite(v) ? String(v) : '';
  if (typeof v === 'boolean') return v ? 'true' : 'false';
  const s = String(v);
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/**
 * CSV in long format: one row per point, a `curve` column naming the curve, then the curve's
 * columns. Leading `#` lines carry the plot id, the parameters and the options (JSON).
 * `data` = { id, title, curves: [{ name, columns: { label: number[] } }], parameters, options }.
 */
export function toCSV(data) {
  const labels = [];
  for (const c of data.curves) for (const k of Object.keys(c.columns)) if (!labels.includes(k)) labels.push(k);
  const lines = [
    `# roller-battery ${data.id}: ${data.title}`,
    `# parameters=${JSON.stringify(data.parameters ?? null)}`,
    `# options=${JSON.stringify(data.options ?? null)}`,
    ['curve', ...labels].map(csvCell).join(','),
  ];
  for (const c of data.curves) {
    const n = Math.max(0, ...Object.values(c.columns).map((v) => v.length));
    for (let i = 0; i < n; i++) {
      lines.push([c.name, ...labels.map((k) => (c.columns[k] ? c.columns[k][i] : null))].map(csvCell).join(','));
    }
  }
  return lines.join('\n') + '\n';
}

export function toJSON(data) {
  const plain = (v) => (ArrayBuffer.isView(v) ? Array.from(v) : v);
  const curves = data.curves.map((c) => ({
    name: c.name,
    columns: Object.fromEntries(Object.entries(c.columns).map(([k, v]) => [k, plain(v)])),
  }));
  return JSON.stringify(
    { id: data.id, title: data.title, parameters: data.parameters ?? null, options: data.options ?? null, curves },
    null,
    1,
  );
}

/**
 * The PNG / SVG / CSV / JSON buttons of a figure card; `card` provides exportImage(format) and
 * exportData(format) (Plotly figures and SVG battery drawings alike).
 */
export function exportTools(card, title) {
  const btn = (label, fn, hint) => el('button', { type: 'button', class: 'small', text: label, title: hint, 'aria-label': `${hint}: ${title}`, onclick: fn });
  return el('div', { class: 'plot-tools' }, [
    btn('PNG', () => card.exportImage('png'), 'Download PNG'),
    btn('SVG', () => card.exportImage('svg'), 'Download SVG'),
    btn('CSV', () => card.exportData('csv'), 'Download CSV'),
    btn('JSON', () => card.exportData('json'), 'Download JSON'),
  ]);
}
