// Excitation: excited mode, load λ, damping scale ξ, and the frequency Ω, which can be given as
// cable speed V_c [km/h] with interwire distance L_per [m]: Ω = 2π V_c t_c / L_per (paper §2:
// Ω = 2π V_c/L_per in the units of §2.3). Ω is the stored value; V_c follows it.
import { el, parseNumber, fmt, plainMessage, quote } from './util.js';
import { parseQuantity, kmhFromOmega, omegaFromKmh } from './units.js';
import { dangerBox, SERVICE_KMH } from './danger.js';
import { collapsible } from './params.js';
import { textField } from './controls.js';
import { numberInput } from './url-state.js';
import { help } from './glossary.js';

/** Paper values (SPEC §4 / paper §3 and §5.1): not model outputs, they are the case's data. */
export const PAPER = {
  lambda: 8.27e-3, // λ of §5.1
  omegaMultistable: 0.3623, // Ω of Fig. 6e–f
  maxCableSpeedNd: 2.8e-2, // largest nondimensional cable speed (§3)
  maxOmega: 7.5, // the Ω it corresponds to (§3)
};

/**
 * Rope data for the rope-passing excitations (SPEC §9): a 6-strand rope of about 40 mm has a
 * lay length of about 6.5–7 diameters (0.27 m) and a strand pitch of lay/6 (0.045 m): at 4–6
 * m/s these give the 14–22 Hz lay and the 80–130 Hz strand-passing frequencies of Kopanakis
 * (ISR 2012). Put the rope's own values.
 */
export const ROPE = { strandPitch: '0.045', layLength: '0.27' };
/** About the fastest ropeways (detachable gondolas, 12 m/s) [km/h]: beyond it a speed is said to be unusual. */
export const MAX_ROPEWAY_KMH = 43.2;
/** The page's names of the excitation fields (in messages). */
export const LABELS = {
  mode: 'Excited mode m',
  lambda: 'λ (load per roller F/fc)',
  xi: 'ξ (damping scale)',
  vc: 'Vc (cable speed)',
  lper: 'Lper (interwire distance)',
  omega: 'Ω (excitation frequency)',
  vmax: 'Service speeds up to',
  pitch: 'strand pitch',
  lay: 'rope lay length',
};


export class Excitation {
  constructor(form, url, defaults, tc0, onChange) {
    this.tc = tc0;
    this.onChange = onChange;
    // L_per implied by the paper: Ω = 2π V/L_per with V = 2.8e−2 and Ω = 7.5 (nondimensional)
    const lperDefault = ((2 * Math.PI * PAPER.maxCableSpeedNd) / PAPER.maxOmega) * defaults.beamLength;
    this.defaults = { mode: '1', lambda: String(PAPER.lambda), xi: '1', omega: String(PAPER.omegaMultistable), lper: lperDefault.toPrecision(6) };
    // the paper's excitation; a worked case at service conditions replaces it (setCaseDefaults)
    this.paperDefaults = { ...this.defaults };
    const fs = el('fieldset', { class: 'group', 'data-group': 'excitation' }, [el('legend', { text: 'Excitation' })]);
    form.prepend(collapsible(fs, 'Excitation'));
    const edit = () => this.onChange();
    this.mode = textField(fs, { id: 'x-mode', label: 'Excited mode m', unit: '–', value: this.defaults.mode, onInput: edit, size: 4 });
    this.lambda = textField(fs, { id: 'x-lambda', label: 'λ: load per roller F/fc', unit: '–', value: this.defaults.lambda, onInput: edit, hint: help('λ') });
    this.xi = textField(fs, { id: 'x-xi', label: 'ξ: damping scale', unit: '–', value: this.defaults.xi, onInput: edit, hint: help('ξ') });
    this.vc = textField(fs, { id: 'x-vc', label: 'Vc: cable speed', unit: 'km/h', onInput: () => this.fromSpeed() });
    this.lper = textField(fs, { id: 'x-lper', label: 'Lper: interwire distance', unit: 'm', value: this.defaults.lper, onInput: () => this.fromOmega(true) });
    this.omega = textField(fs, { id: 'x-omega', label: 'Ω = 2π Vc tc/Lper', unit: '–', value: this.defaults.omega, onInput: () => this.fromOmega(true), hint: help('Ω') });
    // rope-passing excitations (SPEC §9, Kopanakis): strand passing V/pitch and lay V/lay length
    this.pitch = textField(fs, { id: 'x-pitch', label: 'strand pitch (f = Vc / pitch)', unit: 'm', value: ROPE.strandPitch, onInput: () => this.fromOmega(true) });
    this.lay = textField(fs, { id: 'x-lay', label: 'rope lay length (f = Vc / lay)', unit: 'm', value: ROPE.layLength, onInput: () => this.fromOmega(true) });
    this.speedNote = el('p', { class: 'hint', 'aria-live': 'polite' });
    // the speed conversion's Lper against the load model's params.lPer (issue 14)
    // a cable speed above the service range (or any ropeway's) is said at the field
    this.vcNote = el('p', { class: 'field-note', id: 'x-vc-note', role: 'status', hidden: true });
    this.vc.wrap.appendChild(this.vcNote);
    this.lperNote = el('p', { class: 'hint', id: 'x-lper-note', hidden: true });
    this.lper.wrap.appendChild(this.lperNote);
    fs.appendChild(this.speedNote);
    this.vmax = textField(fs, { id: 'x-vmax', label: 'Service speeds up to', unit: 'km/h', value: String(SERVICE_KMH), onInput: edit });
    this.engNote = el('p', { class: 'hint', id: 'x-eng' });
    this.danger = dangerBox();
    fs.append(this.engNote, this.danger.element);
    // defaults read when asked: a worked case's service excitation moves them (setCaseDefaults)
    const d = (k) => () => this.defaults[k];
    url.add('x.mode', numberInput(this.mode.input, { def: d('mode'), integer: true, min: 1 }));
    url.add('x.lambda', numberInput(this.lambda.input, { def: d('lambda') }));
    url.add('x.xi', numberInput(this.xi.input, { def: d('xi') }));
    url.add('x.lper', numberInput(this.lper.input, { def: d('lper') }));
    url.add('x.pitch', numberInput(this.pitch.input, { def: ROPE.strandPitch }));
    url.add('x.lay', numberInput(this.lay.input, { def: ROPE.layLength }));
    url.add('x.vmax', { get: () => this.vmax.input.value.trim(), set: (v) => (this.vmax.input.value = v), def: () => String(SERVICE_KMH), check: (v) => parseQuantity(v, 'km/h').error ?? null });
    const om = numberInput(this.omega.input, { def: d('omega') });
    url.add('x.omega', { ...om, set: (v) => { this.omega.input.value = v; this.fromOmega(false); } });
    this.fromOmega(false);
  }

  /** Ω or L_per edited (or t_c changed): recompute V_c. */
  fromOmega(notify) {
    const w = parseNumber(this.omega.input.value);
    const l = parseQuantity(this.lper.input.value, 'm').value ?? null;
    if (w !== null && l !== null && l > 0) {
      this.vc.input.value = kmhFromOmega(w, l, this.tc).toPrecision(5);
      const ms = (w * l) / (2 * Math.PI * this.tc);
      const pitch = parseQuantity(this.pitch.input.value, 'm').value ?? null;
      const lay = parseQuantity(this.lay.input.value, 'm').value ?? null;
      const rope = pitch > 0 && lay > 0 ? `; at this speed the strands pass a roller at ${fmt(ms / pitch, 4)} Hz and the rope lay at ${fmt(ms / lay, 4)} Hz` : '';
      this.speedNote.textContent = `Ω = ${fmt(w, 5)} ↔ Vc = ${this.vc.input.value} km/h = ${fmt(ms, 4)} m/s (tc = ${fmt(this.tc * 1e3, 4)} ms)${rope}`;
    }
    if (notify) this.onChange();
  }

  /** V_c edited: recompute Ω. */
  fromSpeed() {
    const v = parseQuantity(this.vc.input.value, 'km/h').value ?? null;
    const l = parseQuantity(this.lper.input.value, 'm').value ?? null;
    if (v !== null && l !== null && l > 0) {
      this.omega.input.value = omegaFromKmh(v, l, this.tc).toPrecision(6);
      this.speedNote.textContent = `Vc = ${fmt(v, 5)} km/h ↔ Ω = ${this.omega.input.value}`;
    }
    this.onChange();
  }

  /**
   * The excitation defaults of a case study: its `service` excitation (caseStudies(): λ of the
   * physical force, Ω of the service speed, L_per, the nearest mode) or the paper's. When they
   * change, the fields are set to them (the user's excitation stays while the case keeps the
   * paper's). Returns true if they changed.
   */
  setCaseDefaults(service) {
    const next = service
      ? { ...this.paperDefaults, mode: String(service.nearestMode), lambda: String(service.lambda), omega: String(service.omega), lper: String(service.lPer) }
      : { ...this.paperDefaults };
    const changed = ['mode', 'lambda', 'omega', 'lper'].some((k) => next[k] !== this.defaults[k]);
    this.defaults = next;
    if (changed) {
      this.mode.input.value = next.mode;
      this.lambda.input.value = next.lambda;
      this.lper.input.value = next.lper;
      this.omega.input.value = next.omega;
      this.fromOmega(false);
    }
    return changed;
  }

  /** Set fields from a loaded case ({ mode, lambda, xi, omega, lper, vmax }, numbers). */
  setValues(x) {
    // a value equal to the default keeps the default's text (so the link stays short)
    const def = { ...this.defaults, vmax: String(SERVICE_KMH), pitch: ROPE.strandPitch, lay: ROPE.layLength };
    const put = (f, k) => x[k] !== undefined && (f.input.value = Number(def[k]) === x[k] ? def[k] : String(x[k]));
    put(this.mode, 'mode');
    put(this.lambda, 'lambda');
    put(this.xi, 'xi');
    put(this.lper, 'lper');
    put(this.omega, 'omega');
    put(this.vmax, 'vmax');
    put(this.pitch, 'pitch');
    put(this.lay, 'lay');
    this.fromOmega(false);
  }

  /**
   * The travelling-wave load of the parameters (lPer > 0) and this field describe the same
   * interwire distance: say so when they differ (by more than 0.1 %), rather than change what
   * the user typed.
   */
  checkLper(params, lper) {
    const lp = params && params.lPer;
    const differ = lp > 0 && lper > 0 && Math.abs(lper - lp) > 1e-3 * lp;
    this.lperNote.hidden = !differ;
    this.lperNote.textContent = differ ? `The roller-load model uses Lper = ${fmt(lp, 4)} m (parameter lPer, travelling-wave load); this conversion uses ${fmt(lper, 4)} m. For one rope both are its interwire distance.` : '';
  }

  setTc(tc) {
    if (tc !== this.tc) {
      this.tc = tc;
      this.fromOmega(false);
    }
  }

  /** Parsed values, or { errors } with each marked at its field. */
  read() {
    const out = {};
    let ok = true;
    const num = (f, name, rule, unit = '') => {
      const r = parseQuantity(f.input.value, unit);
      const v = r.error ? null : r.value;
      const m = r.error ? `${name}: ${r.error}` : rule ? rule(v) : null;
      f.setError(m);
      if (m) ok = false;
      return v;
    };
    out.mode = num(this.mode, LABELS.mode, (v) => (Number.isInteger(v) && v >= 1 ? null : `${LABELS.mode}: must be a mode number ≥ 1`));
    out.lambda = num(this.lambda, LABELS.lambda);
    out.xi = num(this.xi, LABELS.xi);
    out.lper = num(this.lper, LABELS.lper, (v) => (v > 0 ? null : `${LABELS.lper}: must be > 0`), 'm');
    out.omega = num(this.omega, LABELS.omega, (v) => (v > 0 ? null : `${LABELS.omega}: must be > 0`));
    out.pitch = num(this.pitch, LABELS.pitch, (v) => (v > 0 ? null : `${LABELS.pitch}: must be > 0`), 'm');
    out.lay = num(this.lay, LABELS.lay, (v) => (v > 0 ? null : `${LABELS.lay}: must be > 0`), 'm');
    out.vmax = num(this.vmax, LABELS.vmax, (v) => (v > 0 && v <= 1000 ? null : `${LABELS.vmax}: must be in (0, 1000] km/h`), 'km/h');
    // the cable speed follows Ω; text in it that is not a speed is an error, never ignored
    const vcText = this.vc.input.value.trim();
    const vcr = vcText === '' ? { value: null } : parseQuantity(vcText, 'km/h');
    const vcErr = vcr.error ? `${LABELS.vc}: ${vcr.error}` : vcr.value !== null && !(vcr.value > 0) ? `${LABELS.vc}: must be > 0 km/h (got ${quote(vcText, 20)})` : null;
    this.vc.setError(vcErr);
    if (vcErr) ok = false;
    out.vc = ok ? kmhFromOmega(out.omega, out.lper, this.tc) : null;
    const over = ok && out.vc > out.vmax;
    this.vcNote.hidden = !over;
    this.vcNote.textContent = over ? `${fmt(out.vc, 4)} km/h is above the service range (up to ${fmt(out.vmax, 3)} km/h, "Service speeds up to")${out.vc > MAX_ROPEWAY_KMH ? `; ropeways run at most about 12 m/s = ${MAX_ROPEWAY_KMH} km/h` : ''}.` : '';
    return ok ? { exc: out } : { errors: true };
  }

  /** Show a library options error (options.lambda / options.xi / options.mode) at its field. */
  markOption(message) {
    const m = /^options\.(lambda|xi|mode)\b(?:\[\d+\])?:?\s*/.exec(message);
    if (!m) return false;
    ({ lambda: this.lambda, xi: this.xi, mode: this.mode })[m[1]].setError(`${LABELS[m[1]]}: ${plainMessage(message.slice(m[0].length))}`);
    return true;
  }
}
