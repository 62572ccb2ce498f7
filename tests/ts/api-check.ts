// Type check of the package's TypeScript declarations (scripts/check-dts.sh: tsc --noEmit on
// this file against the built Node package): the API is typed from the Rust structs, so these
// uses compile and the `@ts-expect-error` lines must fail to (they would not if a type were any).
import * as rb from '../../pkg-node/roller_battery.js';
import type { Params, ModalResult, PrimaryResult, InternalResult, CaseStudy, NonlinearityResult, RollerLoadResult, PaperClaimsResult, FitDampingResult } from '../../pkg-node/roller_battery.js';

const p: Params = rb.defaultParams();
const tension: number = p.cableTension;
const masses: number[] = p.mP;
const m: ModalResult = rb.modal({ ...p, cableTension: tension * 1.1 });
const w1: number = m.omega[0];
const shape: Float64Array = m.shapes[0];
const pairs: number = m.ratios.pairs.filter((q) => q.order === 2).length;
const nl: NonlinearityResult = rb.nonlinearity(p, { modes: [1, 2] });
const g: number = nl.modes[0].gammaFull;
const pr: PrimaryResult = rb.primaryResonance(p, { mode: 1, lambda: 8.27e-3, xi: 1 });
const a: Float64Array = pr.branches[0].a;
const peak: number | null = pr.aMax;
const ir: InternalResult = rb.internalResonance(p, { m: 1, n: 3, excited: 'n', sigma1: 0 });
const lstar: number | undefined = ir.saturation?.lambdaStar;
const cases: CaseStudy[] = rb.caseStudies();
const gives: string = cases[0].givesUp;
// issue 25: the line beyond the battery, the damping per mode, the worked case, fitted dashpots
const ends: 'fixed' | 'radiating' = p.cableEnds;
const zetaExact: (number | null)[] = m.dampingRatioExact;
const spanS: number[] = m.spanSensitivity;
const serviceKn: number | undefined = cases[0].service?.forceKn;
const fit: FitDampingResult = rb.fitDamping(p, { ratiosPct: [0.5, 1] });
const fitted: Params = { ...p, damping: fit.damping };
const sweep = rb.timeSweep(p, { omega: [0.3, 0.4], n: 3 }, (pg) => pg.done < pg.total);
const up: number = sweep.up.length;
// roller loads (issue 13): per point and as a summary, with the static loads in the params
const beta: number = p.staticLoads.deflectionAngle;
const firstLiftOff: number | undefined = pr.rollerLoads?.firstLiftOff?.param;
const margins = pr.branches[0].rollers?.margin;
const rl: RollerLoadResult = rb.rollerLoads(p, { xs: [m.shapes[0]] });
const liftsOff: boolean | undefined = rl.stats?.liftsOff;
const sweepMargin: number | undefined = sweep.rollerLoads.summary.minMargin?.value;
// paper claims (issue 14)
const claims: PaperClaimsResult = rb.paperClaims(p, {});
const holds: boolean = claims.claims[0].holds;
// options and callbacks may be omitted
const nl4: NonlinearityResult = rb.nonlinearity(p);
const quiet = rb.timeSweep(p, { omega: [0.3, 0.4], n: 2 });

// @ts-expect-error: modal takes parameters, not a number
rb.modal(42);
// @ts-expect-error: omega is an array of numbers
const wrong: string = m.omega;
// @ts-expect-error: there is no such field in the parameters
const nope = p.cableTensionX;
// @ts-expect-error: excited is "m" or "n"
rb.internalResonance(p, { excited: 'x' });
// @ts-expect-error: shares is "equal" or "pitch"
const badShares: Params = { ...p, staticLoads: { ...p.staticLoads, shares: 'sideways' } };

export const used = [tension, masses, w1, shape, pairs, g, a, peak, lstar, gives, up, nl4, quiet, wrong, nope, beta, firstLiftOff, margins, liftsOff, sweepMargin, holds, badShares];
