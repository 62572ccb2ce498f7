// Exports: PNG and SVG through the plotting library, CSV and JSON of the curves with the
// parameters and options they were computed for. Files are built client-side (Blob URLs).

import { el } from './util.js';

/**
 * What every export carries besides its figure: the case's name (in the file name) and a
 * caption (parameters and units, in PNG / SVG). main.js sets it; the defaults are neutral.
 */
export const exportInfo = { caseName: () => 'case', caption: () => [], link: () => location.href };

/** Size of the iframe the Embed button's snippet gives (the embedded plot fills it). */
export const EMBED_SIZE = { width: 640, height: 440 };

const attr = (s) => String(s).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * The `<iframe>` that embeds figure `id` on the current state: the link "Copy link" gives
 * (exportInfo.link()) plus `&embed=<id>`.
 */
export function embedSnippet(id, title) {
  const [base, frag = ''] = exportInfo.link().split('#');
  const src = `${base}#${frag ? `${frag}&` : ''}embed=${encodeURIComponent(id)}`;
  return `<iframe src="${attr(src)}" width="${EMBED_SIZE.width}" height="${EMBED_SIZE.height}" title="${attr(title)}" style="border:0" loading="lazy"></iframe>`;
}

/** The Embed button's action: the snippet into the clipboard, and shown (selected) under the buttons. */
async function copyEmbed(card, tools) {
  const snippet = embedSnippet(card.id, card.title);
  let box = tools.nextElementSibling?.classList.contains('embed-snippet') ? tools.nextElementSibling : null;
  if (!box) {
    box = el('div', { class: 'embed-snippet' }, [
      el('label', { text: 'Embed this figure (an iframe on this state):', for: `embed-${card.id}` }),
      el('input', { type: 'text', readonly: true, id: `embed-${card.id}`, class: 'embed-code' }),
      el('span', { class: 'hint', 'aria-live': 'polite' }),
    ]);
    tools.after(box);
  }
  const input = box.querySelector('input');
  input.value = snippet;
  input.select();
  let copied = false;
  try {
    await navigator.clipboard.writeText(snippet);
    copied = true;
  } catch {
    copied = false;
  }
  box.querySelector('.hint').textContent = copied ? ' Copied.' : ' Select and copy it (the clipboard is not available here).';
  return snippet;
}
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
 * The unit of an exported column (model units: Ω, σ, λ, a nondimensional, time unit tc, length
 * unit Lhb, paper §2.3), or '' for indices, flags and text. Columns named `…_m`, `…_kmh`, `…KN`
 * carry their unit in the name.
 */
export function columnUnit(k) {
  if (/_m$/.test(k)) return 'm';
  if (/_kmh$/.test(k)) return 'km/h';
  if (/KN$/.test(k)) return 'kN';
  if (/^(bigOmega|omega[A-Z]\w*|sigma\d?)$/.test(k)) return '1/tc';
  if (/^(p8|a2|b1|c)$/.test(k)) return 'Lhb';
  if (/^(a|am|an|aLow|aHigh|x|psi|lambda|ratio|margin|liftOffMargin|loadRatio|relativeDifference|coefficient|value|maxMultiplier)$/.test(k)) return '–';
  return '';
}

/**
 * Engineering units for the CSV (the toggle "Results: engineering units"): Ω → cable speed Vc
 * [km/h], the P8/A2/B1/C displacements [Lhb] → [mm], λ → load per roller [kN], with the factors
 * `scales` = { omega, length, lambda } (plot.js unitScales). Returns [header, factor] or null.
 */
function engineeringColumn(k, scales) {
  if (!scales) return null;
  if (k === 'bigOmega' && scales.omega > 0) return ['Vc [km/h]', scales.omega];
  if (/^(p8|a2|b1|c)$/.test(k) && scales.length > 0) return [`${k} [mm]`, scales.length];
  if (k === 'lambda' && scales.lambda > 0) return ['F per roller [kN]', scales.lambda];
  return null;
}

/**
 * CSV in long format: one row per point, a `curve` column naming the curve, then the curve's
 * columns, each header with its unit (`bigOmega [1/tc]`; in engineering units `Vc [km/h]`,
 * `p8 [mm]`, …). Leading `#` lines carry the plot id, the library version, the excitation (Ω
 * and Vc, mode, λ, ξ), the unit system, the parameters and the options (JSON).
 * `data` = { id, title, curves: [{ name, columns: { label: number[] } }], parameters, options }.
 */
export function toCSV(data) {
  const meta = exportInfo.meta?.() ?? {};
  const scales = meta.engineering ? meta.scales : null;
  const labels = [];
  for (const c of data.curves) for (const k of Object.keys(c.columns)) if (!labels.includes(k)) labels.push(k);
  const eng = labels.map((k) => engineeringColumn(k, scales));
  const header = labels.map((k, i) => (eng[i] ? eng[i][0] : columnUnit(k) ? `${k} [${columnUnit(k)}]` : k));
  const lines = [
    `# roller-battery ${data.id}: ${data.title}`,
    `# version=${meta.version ?? ''}`,
    `# excitation=${JSON.stringify(meta.excitation ?? null)}`,
    `# units=${scales ? 'engineering (Vc km/h, displacements mm, load per roller kN; the other columns in model units: time tc, length Lhb)' : 'model (nondimensional: time tc, length Lhb, as each header says)'}`,
    `# parameters=${JSON.stringify(data.parameters ?? null)}`,
    `# options=${JSON.stringify(data.options ?? null)}`,
    ['curve', ...header].map(csvCell).join(','),
  ];
  for (const c of data.curves) {
    const n = Math.max(0, ...Object.values(c.columns).map((v) => v.length));
    for (let i = 0; i < n; i++) {
      lines.push([c.name, ...labels.map((k, j) => {
        const v = c.columns[k] ? c.columns[k][i] : null;
        return eng[j] && typeof v === 'number' ? v * eng[j][1] : v;
      })].map(csvCell).join(','));
    }
  }
  return lines.join('\n') + '\n';
}

/** JSON of the figure's data (model units; `units` names each column's), with the version and the excitation. */
export function toJSON(data) {
  const meta = exportInfo.meta?.() ?? {};
  const plain = (v) => (ArrayBuffer.isView(v) ? Array.from(v) : v);
  const units = {};
  const curves = data.curves.map((c) => ({
    name: c.name,
    columns: Object.fromEntries(Object.entries(c.columns).map(([k, v]) => {
      if (columnUnit(k)) units[k] = columnUnit(k);
      return [k, plain(v)];
    })),
  }));
  return JSON.stringify(
    { id: data.id, title: data.title, version: meta.version ?? null, excitation: meta.excitation ?? null, units, parameters: data.parameters ?? null, options: data.options ?? null, curves },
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
    btn('Embed', (e) => copyEmbed(card, e.currentTarget.parentElement), 'Copy an iframe snippet that embeds'),
  ]);
}
