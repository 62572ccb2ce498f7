// Exports: PNG and SVG through the plotting library, CSV and JSON of the curves with the
// parameters and options they were computed for. Files are built client-side (Blob URLs).

import { el } from './util.js';

/**
 * What every export carries besides its figure: the case's name (in the file name) and a
 * caption (parameters and units, in PNG / SVG). main.js sets it; the defaults are neutral.
 */
export const exportInfo = { caseName: () => 'case', caption: () => [] };
export function setExportInfo(o) {
  Object.assign(exportInfo, o);
}

/** A file name: roller-battery-<case>-<figure id> (letters, digits and dashes). */
export function exportName(id) {
  const slug = (t) => String(t).replace(/[^a-z0-9]+/gi, '-').replace(/^-|-$/g, '').slice(0, 60) || 'case';
  return `roller-battery-${slug(exportInfo.caseName())}-${slug(id)}`;
}

/** A data: URL (as Plotly.toImage returns) as a Blob, without fetch (the CSP allows none). */
export function dataUrlBlob(url) {
  const comma = url.indexOf(',');
  const head = url.slice(5, comma);
  const mime = head.split(';')[0] || 'application/octet-stream';
  const body = url.slice(comma + 1);
  if (/;base64$/.test(head)) {
    const bin = atob(body);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return new Blob([bytes], { type: mime });
  }
  return new Blob([decodeURIComponent(body)], { type: mime });
}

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
