// The transition planner panel: from the running pattern to a typed one, the throws the notation
// library's findTransition plans (as notation, in words, and marked on a ladder), applied only
// when Apply is pressed, through the same path as entering a pattern in the pattern field.
import { findTransition } from '../../siteswap';
import type { Pattern } from '../../siteswap/types';
import { byId, svgById } from '../widgets/dom';
import { explainingIssues } from '../runtime/issueFocus';
import { parsePattern } from '../runtime/jugglerFactory';
import { LadderDiagram } from '../widgets/ladderDiagram';
import { transitionLadder } from './transitionLadder';

export interface PlannerHooks {
  /** Juggle this pattern (as if typed into the pattern field and entered). */
  juggle(text: string): void;
}

export class PlannerPanel {
  private readonly input = byId<HTMLInputElement>('planner-to');
  private readonly result = byId('planner-result');
  private readonly notation = byId('planner-notation');
  private readonly apply = byId<HTMLButtonElement>('planner-apply');
  private readonly ladder = new LadderDiagram(svgById('planner-ladder'));
  private from: Pattern | null = null;
  /** The pattern Apply juggles; null while there is no plan. */
  private planned: string | null = null;

  constructor(private readonly hooks: PlannerHooks) {
    this.input.addEventListener('input', () => this.plan());
    this.input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault();
        this.applyPlan();
      }
    });
    this.apply.addEventListener('click', () => this.applyPlan());
    this.plan();
  }

  /** The running pattern changed: plan again from it. */
  running(pattern: Pattern): void {
    this.from = pattern;
    byId('planner-from').textContent = `From the running pattern ${pattern.input}.`;
    this.plan();
  }

  private applyPlan(): void {
    if (this.planned) this.hooks.juggle(this.planned);
  }

  private show(message: string, notation: string): void {
    this.result.textContent = message;
    this.notation.textContent = notation;
  }

  private plan(): void {
    this.planned = null;
    this.apply.disabled = true;
    const text = this.input.value.trim();
    if (!this.from || text === '') {
      this.show('Type a pattern to plan the throws into it.', '—');
      this.drawLadder(null);
      return;
    }
    const to = parsePattern(text);
    if (!to.ok) {
      this.show(`“${text}” is not valid notation: ${explainingIssues(to.issues)[0].message}.`, '—');
      this.drawLadder(null);
      return;
    }
    const t = findTransition(this.from, to.value);
    if (!t.ok) {
      this.show(t.issues[0].message, '—');
      this.drawLadder(null);
      return;
    }
    const tr = t.value;
    this.show(tr.text, tr.beats === 0 ? 'none (same state)' : tr.notation);
    const ladder = transitionLadder(this.from, to.value, tr);
    this.drawLadder(ladder.schedule, ladder.marked);
    svgById('planner-ladder').setAttribute(
      'aria-label',
      `Ladder: ${this.from.input}, then ${tr.beats === 0 ? 'no transition throws' : `the transition ${tr.notation} (marked) from beat ${ladder.startBeat}`}, then ${to.value.input}`,
    );
    this.planned = to.value.input;
    this.apply.disabled = false;
  }

  private drawLadder(
    schedule: Parameters<LadderDiagram['draw']>[0],
    marked?: ReadonlySet<number>,
  ): void {
    this.ladder.draw(schedule, marked);
    this.ladder.showPlayhead(false);
  }
}
