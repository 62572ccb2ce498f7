// Hover help for the Excitation fields (issue 25): the page's glossary (index.html, #glossary:
// λ, ξ, Ω, ω, σ, a, Γ, folds, saturation, F, δ, load ratio, outside the model, lift-off margin;
// it opens on tap) is the one source; a field's title is its term's entry, so hover and tap say
// the same.

/** The glossary entry of `term` (a <dt> listing it, e.g. "σ" in "σ, σ1, σ2"), or null. */
export function help(term, doc = globalThis.document) {
  if (!doc) return null;
  for (const dt of doc.querySelectorAll('#glossary dt')) {
    if (dt.textContent.split(',').map((t) => t.trim()).includes(term)) {
      const dd = dt.nextElementSibling;
      return dd ? `${dt.textContent}: ${dd.textContent}` : null;
    }
  }
  return null;
}
