// The analysis panel: what src/siteswap/analysis.ts finds in the running pattern (prime or
// composite with its prime cycles, orbits, states visited, excitation, time reversal), written out.
import { analysePattern, type PatternAnalysis } from '../../siteswap/analysis';
import type { Pattern } from '../../siteswap/types';
import { byId } from '../widgets/dom';

function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? '' : 's'}`;
}

function excitationText(a: PatternAnalysis): string {
  const e = a.excitation;
  const unit = a.mode === 'async' ? 'throw' : 'beat';
  if (e.ground) return `ground state`;
  const into = e.fromGround === null ? 'not found' : plural(e.fromGround, unit);
  const back = e.toGround === null ? 'not found' : plural(e.toGround, unit);
  return `excited: ${into} from ${e.groundPattern} into it, ${back} back`;
}

export class AnalysisPanel {
  /** The running pattern changed: analyse it. */
  running(pattern: Pattern): void {
    const r = analysePattern(pattern);
    const message = byId('analysis-message');
    const list = byId('analysis');
    if (!r.ok) {
      list.hidden = true;
      message.textContent = r.message;
      return;
    }
    const a = r.analysis;
    list.hidden = false;
    message.textContent = '';
    byId('a-prime').textContent = a.prime
      ? `prime: its walk visits no state twice`
      : `composite: ${a.cycles.map((c) => c.text).join(' + ')} (${plural(a.cycles.length, 'prime cycle')})`;
    byId('a-orbits').textContent = a.orbits
      .map((o) => `${o.text} (${plural(o.balls, 'ball')})`)
      .join(', ');
    byId('a-states').textContent = `${plural(a.distinctStates, 'state')}: ${a.states.join(' → ')}`;
    byId('a-excitation').textContent = excitationText(a);
    byId('a-reversed').textContent = a.reversed.same
      ? `${a.reversed.text} (the pattern itself, rotated: time-symmetric)`
      : a.reversed.text;
  }
}
