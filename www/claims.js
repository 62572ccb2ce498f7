// "Paper claims" panel (issue 14): each claim the paper makes about its own case, the paper's
// statement, ours for the current parameters and whether it holds — computed live by the
// library (paperClaims), never typed in. Shown below the Nonlinearity, Primary and 2:1 views.
// The exact-FRC agreement of Fig. 6 (two harmonic-balance FRCs, a few seconds) is computed on demand.
import { el, errorMessage } from './util.js';

const VIEWS = new Set(['nonlinearity', 'primary', 'internal']);

export class ClaimsPanel {
  constructor(mount, lib) {
    this.lib = lib;
    this.mount = mount;
    this.params = null;
    this.done = null; // params object the table was computed for
    this.body = el('tbody');
    this.summary = el('p', { class: 'hint', 'aria-live': 'polite' });
    this.err = el('p', { class: 'error', role: 'alert', hidden: true });
    this.exactBtn = el('button', { type: 'button', id: 'claims-exact', text: 'Check Fig. 6 against the exact FRC (a few seconds)' });
    this.exactBtn.addEventListener('click', () => this.compute(true));
    const table = el('table', { id: 'claims-table' }, [
      el('thead', {}, [el('tr', {}, ['Figure', 'The paper', 'Ours (current parameters)', 'Holds'].map((t) => el('th', { scope: 'col', text: t })))]),
      this.body,
    ]);
    mount.append(
      el('h2', { text: 'Paper claims' }),
      el('p', { class: 'hint', text: 'What the paper says about its case study, against this model with the parameters on the left (docs/CASE_STUDY.md). Computed by the library at every edit.' }),
      this.summary, this.err, el('div', { class: 'table-wrap' }, [table]), this.exactBtn,
    );
    mount.hidden = true;
  }

  /** After a recomputation: the valid parameters and the active view's id. */
  update(params, viewId) {
    this.params = params;
    this.mount.hidden = !VIEWS.has(viewId);
    if (!this.mount.hidden && this.done !== params) this.compute(false);
  }

  compute(exact) {
    if (!this.params) return;
    let r;
    try {
      r = this.lib.paperClaims(this.params, { exact });
      this.err.hidden = true;
    } catch (e) {
      this.err.textContent = errorMessage(e);
      this.err.hidden = false;
      return;
    }
    this.done = this.params;
    this.body.replaceChildren(
      ...r.claims.map((c) => el('tr', { 'data-claim': c.id, class: c.holds ? 'holds' : 'fails' }, [
        el('td', { text: c.figure }), el('td', { text: c.paper }), el('td', { text: c.ours }),
        el('td', { text: c.holds ? 'yes' : 'no' }),
      ])),
    );
    this.summary.textContent = `${r.holding} of ${r.claims.length} claims hold${exact ? '' : ' (the exact-FRC check: button below)'}.`;
  }
}
