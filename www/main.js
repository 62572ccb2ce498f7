// The calculator page: parameter editor, views, URL state. ES modules, no framework; the
// asymptotic views call the wasm API on the main thread (a few ms each), the time integrator
// runs in a module worker (sweep.js / worker.js).
import { addDampingFit } from './damping-fit.js';
import { el, $, errorMessage, rafDebounce, cap, fmt } from './util.js';
import { ParamEditor, pageMessage, narrowScreen } from './params.js';
import { UrlState } from './url-state.js';
import { Excitation } from './excitation.js';
import { registry, unitScales } from './plot.js';
import { dangerSummary } from './danger.js';
import { setUnitSystem, engineering } from './units.js';
import { selectInput } from './url-state.js';
import { setExportInfo } from './export.js';
import { createModesView } from './modes.js';
import { createNonlinearityView } from './nonlinearity.js';
import { createPrimaryView } from './primary.js';
import { createInternalView } from './internal.js';
import { createSpeedMapView } from './speedmap.js';
import { createLoadsView } from './loads.js';
import { createCasesView } from './cases.js';
import { setLibrary } from './geometry.js';
import { loadLibrary } from './library.js';
import { buildReport } from './report.js';
import { defaultSigma } from './sigma.js';
import { ClaimsPanel } from './claims.js';

// Test and debugging hook (read-only use, except `inject`): timings of the recomputations,
// readiness, restarts of the wasm instance; `inject.libraryTrap` / `inject.workerTrap` make the
// next library call / sweep fail as a trap would (tests of the recovery).
const rb = (window.__rb = { ready: false, recomputes: [], lastRecompute: null, errors: [], libraryRestarts: 0, inject: { libraryTrap: false, workerTrap: false } });

const PRESETS = [
  ['', 'Case study (default)'],
  ['view=modes', 'Fig. 2–3: modes and frequency ratios'],
  ['view=nonlinearity', 'Fig. 4–5, Table 2: nonlinearity of modes 1–4'],
  ['view=primary', 'Fig. 6: primary resonance of mode 1, λ = 8.27e−3, Ω = 0.3623'],
  ['view=primary&pr.xis=1,0.5', 'Fig. 7: damping scale ξ = 1 and 0.5, fold loci'],
  ['view=loads', 'Roller loads and lift-off along the FRC of mode 1'],
  ['view=speedmap', 'Cable-speed map of the case study'],
];

async function main() {
  let lib;
  let schedule = () => {};
  try {
    // a trap of the instance restarts it (library.js); the page then recomputes everything
    lib = await loadLibrary({
      onBroken: (err) => rb.errors.push(`wasm instance failed: ${errorMessage(err)}`),
      onRestart: (n) => {
        rb.libraryRestarts = n;
        status('The WebAssembly instance was restarted after a failure; recomputing.');
        schedule();
      },
    });
    setLibrary(lib);
  } catch (err) {
    fatal(`Cannot load the WebAssembly package ./pkg/roller_battery.js (build it with scripts/serve.sh): ${errorMessage(err)}`);
    return;
  }
  const defaults = lib.defaultParams();
  const modal0 = lib.modal(defaults);
  const url = new UrlState();
  const form = $('params-form');

  const ctx0 = {};
  let pendingT0 = null;
  // an unexpected exception ends this recomputation with a message, never the page
  const run = rafDebounce(() => recompute().catch((err) => {
    const box = $('fatal');
    box.textContent = `Unexpected error: ${errorMessage(err)}`;
    box.hidden = false;
    $('views').classList.toggle('stale', !!state);
    $('stale').hidden = !state;
    rb.ready = true;
  }));
  schedule = () => {
    if (pendingT0 === null) pendingT0 = performance.now();
    run();
  };

  const editor = new ParamEditor(form, defaults, schedule);
  addDampingFit(form, lib, editor, schedule);
  // case studies (caseStudies() of the library): the selected one is the editor's defaults, so
  // a link holds `case=<id>` and only the fields that differ from it
  const cases = typeof lib.caseStudies === 'function' ? lib.caseStudies() : [{ id: 'joint-fit', name: 'Case study', reproduces: '', givesUp: '', params: defaults }];
  const caseSel = $('case');
  for (const c of cases) caseSel.appendChild(el('option', { value: c.id, text: c.name }));
  const caseInfo = $('case-info');
  $('case-details').open = !narrowScreen();
  const currentCase = () => cases.find((c) => c.id === caseSel.value) ?? cases[0];
  // the case study's natural frequencies: the default σ windows are relative to them (sigma.js)
  const caseOmega = new Map();
  const omegaOfCase = (c) => {
    if (!caseOmega.has(c.id)) caseOmega.set(c.id, Array.from(lib.modal(c.params).omega));
    return caseOmega.get(c.id);
  };
  let excRef = null; // the Excitation group, once built (a worked case sets its defaults)
  function selectCase(id) {
    caseSel.value = cases.some((c) => c.id === id) ? id : cases[0].id;
    const c = currentCase();
    editor.setDefaults(c.params);
    caseInfo.textContent = c.reproduces ? `Reproduces: ${c.reproduces}. Gives up: ${c.givesUp}.` : '';
    if (c.service) {
      const s = c.service;
      caseInfo.textContent += ` Service conditions: F = ${fmt(s.forceKn, 4)} kN per roller (λ = F/fc = ${fmt(s.lambda, 4)}) at ${fmt(s.speedMs, 3)} m/s (${fmt(s.speedKmh, 4)} km/h; with Lper = ${fmt(s.lPer * 1e3, 4)} mm the rollers are excited at ${fmt(s.freqHz, 4)} Hz, Ω = ${fmt(s.omega, 5)}, nearest mode ${s.nearestMode}), set in the Excitation group. Assumed inputs: ${s.assumptions.map((a, i) => `(${i + 1}) ${a}`).join('; ')}.`;
    }
    excRef?.setCaseDefaults(c.service ?? null);
  }
  url.add('case', { first: true, get: () => caseSel.value, set: (v) => selectCase(v), def: () => cases[0].id, check: (v) => (cases.some((c) => c.id === v) ? null : `must be one of ${cases.map((c) => c.id).join(', ')}`) });
  caseSel.addEventListener('change', () => {
    selectCase(caseSel.value);
    editor.reset();
    schedule();
  });
  selectCase(cases[0].id);
  ctx0.caseName = () => `${currentCase().id}${editor.modified() ? '-modified' : ''}`;
  ctx0.caseLabel = () => `${currentCase().name}${editor.modified() ? ' (modified)' : ''}`;
  for (const path of editor.fields.keys()) {
    url.add(`p.${path}`, {
      get: () => editor.text(path),
      set: (t) => editor.setText(path, t),
      def: () => editor.defaultText(path),
      check: (t) => editor.checkText(path, t),
    });
  }
  const exc = new Excitation(form, url, defaults, modal0.tc, schedule);
  excRef = exc;
  exc.setCaseDefaults(currentCase().service ?? null);

  let state = null; // last valid { params, modal, exc, version }
  const ctx = {
    ...ctx0,
    lib,
    rb,
    url,
    schedule,
    defaults,
    params: () => state && state.params,
    state: () => state,
    internalPresets: [],
    // a view whose inputs from another view changed (e.g. the exact overlay or a sweep that
    // the Roller loads view draws) is recomputed when next shown
    invalidate: (id) => {
      const v = views.find((w) => w.id === id);
      if (v) v.version = -1;
    },
  };
  const claims = new ClaimsPanel($('claims'), lib);
  // a loaded case file (cases.js validated it): its case study, parameters and excitation
  ctx.loadCase = (c) => {
    const id = String(c.caseId ?? '').replace(/-modified$/, '');
    if (cases.some((x) => x.id === id)) selectCase(id);
    editor.setAll(c.params);
    exc.setValues(c.excitation);
    schedule();
  };
  const views = [createModesView, createNonlinearityView, createPrimaryView, createInternalView, createLoadsView, createSpeedMapView, createCasesView].map((f) => f(ctx));
  const tabs = $('tabs');
  const panels = $('panels');
  let active = views[0];
  for (const v of views) {
    const tab = el('button', { type: 'button', role: 'tab', id: `tab-${v.id}`, 'aria-controls': v.panel.id, 'aria-selected': 'false', text: v.title, tabindex: '-1' });
    tab.addEventListener('click', () => show(v, true));
    tab.addEventListener('keydown', (e) => {
      const i = views.indexOf(v);
      const j = e.key === 'ArrowRight' ? (i + 1) % views.length : e.key === 'ArrowLeft' ? (i + views.length - 1) % views.length : null;
      if (j !== null) {
        e.preventDefault();
        show(views[j], true);
        $(`tab-${views[j].id}`).focus();
      }
    });
    v.tab = tab;
    tabs.appendChild(tab);
    v.panel.hidden = true;
    panels.appendChild(v.panel);
  }
  url.add('view', {
    get: () => active.id,
    set: (id) => show(views.find((v) => v.id === id) ?? views[0], false),
    def: () => views[0].id,
    check: (id) => (views.some((v) => v.id === id) ? null : `must be one of ${views.map((v) => v.id).join(', ')}`),
  });
  let embedId = '';
  url.add('embed', {
    get: () => embedId,
    set: (v) => (embedId = v),
    def: () => '',
    check: (v) => (v === '' || registry.has(v) ? null : 'is not a plot of this page'),
  });

  function show(v, user) {
    if (active && active !== v && active.stop) active.stop();
    active = v;
    for (const w of views) {
      const on = w === v;
      w.panel.hidden = !on;
      w.tab.setAttribute('aria-selected', String(on));
      w.tab.tabIndex = on ? 0 : -1;
    }
    if (state && !embedId) claims.update(state.params, v.id);
    if (user) {
      writeUrl();
      if (state && v.version !== state.version) schedule();
      requestAnimationFrame(() => v.cards?.forEach((c) => c.resize()));
    }
  }

  // presets: the paper's cases as URL fragments (internal-resonance ones come from the library)
  const presetSel = $('preset');
  const presetList = [...PRESETS, ...(ctx.internalPresets ?? [])];
  for (const [frag, label] of presetList) presetSel.appendChild(el('option', { value: frag, text: label }));
  presetSel.addEventListener('change', () => {
    applyFragment(presetSel.value);
    schedule();
  });
  $('reset').addEventListener('click', () => {
    const keep = active;
    url.resetAll();
    show(keep, false);
    exc.fromOmega(false);
    presetSel.value = '';
    schedule();
  });
  $('copy-link').addEventListener('click', async () => {
    writeUrl();
    try {
      await navigator.clipboard.writeText(location.href);
      status('Link copied.');
    } catch {
      status('The link to this state is the address in the address bar.');
    }
  });

  // printable report of the last valid state: built (preview below the page), then printed
  async function openReport() {
    if (!state) {
      status('No valid parameters yet: fix the marked fields first.');
      return null;
    }
    writeUrl();
    const box = $('report');
    box.hidden = false;
    rb.report = { ready: false };
    try {
      const figures = await buildReport(lib, state, $('report-body'), { caseLabel: ctx.caseLabel(), baseline: ctx.baseline ?? null, extra: computedResults() });
      rb.report = { ready: true, figures };
      return figures;
    } catch (err) {
      rb.report = { ready: true, error: errorMessage(err) };
      $('report-body').textContent = `The report could not be built: ${errorMessage(err)}`;
      return null;
    }
  }
  // the results of the views computed for the current state (2:1, exact overlays, sweep), for
  // the report's key numbers
  function computedResults() {
    const out = [];
    const text = (id) => {
      const e = $(id);
      return e && !e.hidden && e.textContent.trim() ? cap(e.textContent.trim(), 600) : null;
    };
    const fresh = (id) => views.find((v) => v.id === id)?.version === state.version;
    if (fresh('internal') && text('ir-summary')) out.push(['2:1 internal resonance', text('ir-summary')]);
    for (const [id, label] of [['pr-exact-summary', 'Exact FRC (harmonic balance)'], ['ir-exact-summary', 'Exact 2:1 response (harmonic balance)']]) if (text(id)) out.push([label, text(id)]);
    const sweep = text('sweep-status');
    if (sweep && /^Done/.test(sweep)) out.push(['Time-integration sweep', sweep]);
    return out;
  }
  $('print-report').addEventListener('click', async () => {
    if ((await openReport()) !== null) window.print();
  });
  $('report-print').addEventListener('click', () => window.print());
  $('report-close').addEventListener('click', () => {
    $('report').hidden = true;
  });

  function applyFragment(frag) {
    const problems = url.apply(frag);
    exc.fromOmega(false);
    const box = $('url-message');
    // every problem capped, and at most 12 of them: a link can be of any length
    const shown = problems.slice(0, 12).map((p) => cap(p, 300));
    if (problems.length > 12) shown.push(`… and ${problems.length - 12} more`);
    box.textContent = problems.length ? `${shown.join('\n')}\n(The other values of the link were applied.)` : '';
    box.hidden = problems.length === 0;
    return problems;
  }

  let written = '';
  function writeUrl() {
    const frag = url.serialize();
    if (frag !== written) {
      written = frag;
      history.replaceState(null, '', frag ? `#${frag}` : location.pathname + location.search);
    }
  }
  // in-page links (skip link, jump to the parameters, to the cable-speed field) scroll and focus
  // without touching the fragment, which holds the state; a folded group is opened first
  document.addEventListener('click', (e) => {
    const a = e.target.closest?.('a[href^="#"]');
    const target = a && document.getElementById(a.getAttribute('href').slice(1));
    if (!target) return;
    e.preventDefault();
    for (let d = target.closest('details'); d; d = d.parentElement?.closest('details')) d.open = true;
    // a field in the middle of the screen, its label and group above it in view (at the top
    // edge a sub-pixel rounding put it just off screen); a section at the top
    target.scrollIntoView({ block: target.matches('input, select, textarea') ? 'center' : 'start' });
    if (target.matches('input, select, button, textarea')) target.focus({ preventScroll: true });
    else {
      if (!target.hasAttribute('tabindex')) target.setAttribute('tabindex', '-1');
      target.focus({ preventScroll: true });
    }
  });
  window.addEventListener('hashchange', () => {
    if (location.hash.replace(/^#/, '') === written) return;
    applyFragment(location.hash);
    schedule();
  });

  // the unit factors of the figures (before the views draw)
  function setUnitScales(st) {
    const { modal: m, exc: x } = st;
    unitScales.omega = (x.lper * 3.6) / (2 * Math.PI * m.tc);
    unitScales.length = m.lengthScale * 1e3;
    unitScales.lambda = m.forceScale / 1e3;
    unitScales.hz = 1 / (2 * Math.PI * m.tc);
  }

  // no verdict from inputs that are invalid (or results that could not be computed): the danger
  // box and the line above the views say so instead of keeping an older or partial verdict
  function withholdVerdict() {
    const text = 'No verdict: an input is invalid (see the marked field); the danger summary updates when it is fixed.';
    exc.danger.clear(text);
    const top = $('danger-top');
    top.dataset.level = 'stale';
    top.textContent = text;
    top.hidden = false;
    rb.danger = { level: 'stale', lines: [], near: [], band: null, crossed: 0 };
  }

  // the excitation in engineering units and the danger summary of a valid state
  function updateExcitationInfo(st) {
    const { modal: m, exc: x } = st;
    exc.engNote.textContent = `Excitation ${fmt(x.omega / (2 * Math.PI * m.tc), 4)} Hz; load per roller F = λ fc = ${fmt((x.lambda * m.forceScale) / 1e3, 4)} kN (fc = ${fmt(m.forceScale / 1e3, 4)} kN); length unit Lhb = ${fmt(m.lengthScale, 4)} m.`;
    try {
      // the exact overlay's "loses the rope" verdicts (unilateral contact) for the current inputs
      const ex = ctx.primary?.exact?.();
      const d = dangerSummary(lib, st, x.vmax, { lostRope: ex && ex.fresh ? ctx.primary.lostRope(ex.result) : [] });
      exc.danger.show(d);
      // the same verdict in one line above the views (on a phone the Excitation group is below them)
      const top = $('danger-top');
      top.dataset.level = d.level;
      top.textContent = `${{ danger: 'Danger', warn: 'Caution', ok: 'Clear' }[d.level]} at Vc = ${fmt(d.vc, 4)} km/h: ${d.lostRope.length ? 'the battery loses the rope (exact response, unilateral contact); ' : ''}${d.near.length ? d.near.slice(0, 2).map((n) => `mode ${n.mode} ${n.detuning >= 0 ? '+' : '−'}${fmt(Math.abs(100 * n.detuning), 2)} % (${n.dkmh >= 0 ? '+' : '−'}${fmt(Math.abs(n.dkmh), 3)} km/h)`).join(', ') : 'no mode within 10 %'}${d.band ? `; inside the multistable band of mode ${d.band.mode}` : ''}; ${d.crossed.length} resonance(s) crossed up to ${fmt(x.vmax, 3)} km/h (Excitation group).`;
      top.append(' ', el('a', { class: 'jump-field', href: '#x-vc', text: 'Edit the cable speed' }));
      top.hidden = false;
      rb.danger = { level: d.level, lines: d.lines, near: d.near.map((n) => n.mode), band: d.band?.mode ?? null, crossed: d.crossed.length, lostRope: d.lostRope.length };
    } catch (err) {
      exc.danger.clear(`Danger summary unavailable: ${errorMessage(err)}`);
    }
  }

  // the unit toggle of the results: model (nondimensional) or engineering units
  const unitSel = el('select', { id: 'units' }, [el('option', { value: 'model', text: 'Results: model units (nondimensional)' }), el('option', { value: 'eng', text: 'Results: engineering units (km/h, mm, kN, Hz)' })]);
  const unitLabel = el('label', { for: 'units', text: 'Units', class: 'visually-hidden' });
  $('preset').closest('.toolbar').append(el('span', { class: 'tb' }, [unitLabel, unitSel]));
  const uc = selectInput(unitSel, 'model');
  url.add('units', { ...uc, set: (v) => { unitSel.value = v; setUnitSystem(v); } });
  unitSel.addEventListener('change', () => {
    setUnitSystem(unitSel.value);
    for (const v of views) v.version = -1;
    schedule();
  });

  let version = 0;
  async function recompute() {
    const tStart = performance.now();
    const t0 = pendingT0 ?? tStart;
    pendingT0 = null;
    let tModal = tStart;
    editor.clearErrors();
    const general = [];
    const r = editor.read();
    const e = exc.read();
    let ok = !r.errors && !e.errors;
    if (r.errors) for (const er of r.errors) editor.mark(er.path, er.index, er.message);
    let next = null;
    if (ok) {
      try {
        const modal = lib.modal(r.params);
        tModal = performance.now();
        exc.setTc(modal.tc);
        const again = exc.read();
        exc.checkLper(r.params, again.exc && again.exc.lper);
        const ref = omegaOfCase(currentCase());
        // the FRC's default detuning window of mode m, relative to ω_m (sigma.js)
        const sigma = (m) => defaultSigma(modal.omega[m - 1], ref[m - 1]);
        next = { params: r.params, modal, exc: again.exc, sigma, version: ++version };
        setUnitScales(next);
      } catch (err) {
        ok = false;
        const msg = errorMessage(err);
        if (!editor.markMessage(msg)) general.push(pageMessage(msg));
      }
    }
    let viewOk = true;
    if (ok) {
      const target = embedId ? views.find((v) => v.cards?.some((c) => c.id === embedId)) ?? active : active;
      try {
        await target.update(next);
        target.version = next.version;
        state = next;
        updateExcitationInfo(next);
        if (!embedId) claims.update(next.params, active.id);
      } catch (err) {
        viewOk = false;
        const msg = errorMessage(err);
        // a view's own check (err.local) is shown at its field already
        if (!err?.local && !exc.markOption(msg) && !editor.markMessage(msg)) general.push(pageMessage(msg));
      }
    }
    const stale = !ok || !viewOk;
    if (stale) withholdVerdict();
    $('views').classList.toggle('stale', stale && !!state);
    $('stale').hidden = !(stale && state);
    const box = $('fatal');
    box.textContent = general.join('\n');
    box.hidden = general.length === 0;
    writeUrl();
    const ms = performance.now() - t0;
    rb.lastRecompute = { view: active.id, ms, ok: !stale, waitMs: tStart - t0, modalMs: tModal - tStart, viewMs: performance.now() - tModal };
    rb.recomputes.push(rb.lastRecompute);
    if (rb.recomputes.length > 200) rb.recomputes.shift();
    status(stale ? 'Invalid input: see the marked field.' : `${active.title}: updated in ${ms.toFixed(0)} ms.`);
    rb.ready = true;
  }

  // every PNG / SVG export carries the case and its main parameters as a caption
  setExportInfo({
    caseName: () => ctx.caseName?.() ?? 'case-study',
    // what the CSV / JSON files carry besides the figure's data: version, excitation, units
    meta: () => {
      const x = state?.exc;
      const m = state?.modal;
      return {
        version: typeof lib.version === 'function' ? lib.version() : null,
        engineering: engineering(),
        scales: { ...unitScales },
        excitation: x && m ? { mode: x.mode, lambda: x.lambda, xi: x.xi, bigOmega: x.omega, vc_kmh: x.vc, hz: x.omega / (2 * Math.PI * m.tc), lper_m: x.lper, loadPerRoller_kN: (x.lambda * m.forceScale) / 1e3, tc_s: m.tc, lengthScale_m: m.lengthScale } : null,
      };
    },
    // the link "Copy link" gives (the Embed buttons add `&embed=<id>`)
    link: () => {
      writeUrl();
      return location.href;
    },
    caption: () => {
      if (!state) return [];
      const { params: p, modal: m, exc: x } = state;
      return [
        `Case: ${ctx.caseLabel?.() ?? 'case study'}. Roller battery calculator (after Appl. Sci. 2021, 11, 9486); computed ${new Date().toISOString().slice(0, 16)}Z.`,
        `N0 = ${fmt(p.cableTension / 1e3, 5)} kN, ρAc = ${fmt(p.cableMass, 4)} kg/m, L1 = ${fmt(p.spanLeft, 4)} m, L2 = ${fmt(p.spanRight, 4)} m, Lhb = ${fmt(p.beamLength, 4)} m, EIhb = ${fmt(p.beamEi, 4)} N·m², ρAhb = ${fmt(p.beamMass, 4)} kg/m, φR = ${fmt(p.phiR, 4)} rad, K(P1) = ${fmt(p.contactStiffness[0], 4)} N/m, mP(P1) = ${fmt(p.mP[0], 4)} kg, ne = ${p.ne}, Nb = ${p.nb}.`,
        `Excitation: mode ${x.mode}, λ = ${fmt(x.lambda, 4)} (F = ${fmt((x.lambda * m.forceScale) / 1e3, 4)} kN per roller), ξ = ${fmt(x.xi, 3)}, Ω = ${fmt(x.omega, 5)} (Vc = ${fmt(x.vc, 4)} km/h at Lper = ${fmt(x.lper, 4)} m).`,
        engineering()
          ? `Units: engineering (Ω as cable speed Vc [km/h], displacements [mm], λ as the load per roller [kN], as the axis titles say); modal amplitudes nondimensional (tc = ${fmt(m.tc * 1e3, 4)} ms, Lhb = ${fmt(m.lengthScale, 4)} m, fc = ${fmt(m.forceScale, 4)} N).`
          : `Units: Ω, σ, λ and modal amplitudes nondimensional (paper §2.3: time tc = ${fmt(m.tc * 1e3, 4)} ms, length Lhb = ${fmt(m.lengthScale, 4)} m, force fc = ${fmt(m.forceScale, 4)} N); physical quantities as the axis titles say.`,
      ];
    },
  });
  ctx.schedule = schedule;
  // a finished exact overlay may carry a verdict (the battery loses the rope): the danger box again
  // (only when the verdict changed: the summary's primaryResonance calls are not free)
  ctx.exactChanged = () => {
    const ex = ctx.primary?.exact?.();
    const n = ex && ex.fresh ? ctx.primary.lostRope(ex.result).length : 0;
    if (state && n !== (rb.danger?.lostRope ?? 0)) updateExcitationInfo(state);
  };
  ctx.writeUrl = writeUrl;
  const problems = applyFragment(location.hash);
  if (embedId) enterEmbed(embedId);
  await recompute();
  rb.urlProblems = problems;
  window.addEventListener('resize', rafDebounce(() => active.cards?.forEach((c) => c.resize())));
}

/**
 * Embed mode (`#…&embed=<plot id>`): the card alone, moved to the body, filling the viewport
 * (style.css: caption line, then the figure taking the rest; Plotly is responsive to it). The
 * caption links to the calculator on the same state.
 */
function enterEmbed(id) {
  const card = registry.get(id);
  document.body.classList.add('embed');
  card.card.classList.add('embedded');
  document.body.appendChild(card.card);
  for (const c of document.body.children) if (c !== card.card && c instanceof HTMLElement && c.tagName !== 'SCRIPT') c.hidden = true;
  const open = el('a', { class: 'embed-open', target: '_blank', rel: 'noopener', text: 'open in the calculator ↗', title: 'The calculator on this state, with every parameter and figure' });
  const setHref = () => (open.href = location.href.replace(/([#&])embed=[^&]*&?/, '$1').replace(/[#&]$/, ''));
  setHref();
  window.addEventListener('hashchange', setHref);
  card.card.querySelector('figcaption').after(open);
}

function status(text) {
  $('status').textContent = text;
}

function fatal(text) {
  const box = $('fatal');
  box.textContent = text;
  box.hidden = false;
  status('');
}

main().catch((err) => fatal(`Unexpected error: ${errorMessage(err)}`));
