// What the page shows about the juggle: the pattern's facts and the director's verdict line, the
// ladder diagram with its playhead, ball colours by orbit, the live counts and throw errors, the
// velocity plot, the first drop's diagnosis and the latest pattern change. The figures, plot and
// first drop are the current pattern's: they start again at each switch (patternStats.ts).
import type { BeatClock } from '../../control/director/clock';
import { noiseWords } from '../../control/executionNoise';
import type { SessionEvent } from '../../control/session';
import { describePattern, unsupportedReason } from '../../control/verdict';
import type { Pattern } from '../../siteswap/types';
import { BallColours } from '../runtime/ballColours';
import { byId, svgById } from '../widgets/dom';
import type { RunnerFrame } from '../runtime/jugglerRunner';
import { LadderDiagram } from '../widgets/ladderDiagram';
import { PatternStats } from './patternStats';
import { VelocityPlot } from './velocityPlot';

/** Seconds between refreshes of the live figures (the DOM need not change every frame). */
const PANEL_REFRESH_S = 0.2;

export class FeasibilityPanel {
  /** Ball colours by orbit, for the renderer too. */
  readonly colours = new BallColours();
  private readonly ladder = new LadderDiagram(svgById('ladder'));
  private readonly plot = new VelocityPlot(byId('velocity-plot'));
  private lastPanelS = -Infinity;
  /** True while the ladder's beat 0 is the session's beat 0 (until the first pattern change). */
  private playheadKnown = true;
  private firstDropShown = false;
  /** The execution noise the session juggles with (the verdict line says it). */
  private noise = { noiseScale: 0, seed: 0 };
  /** The live figures since the latest pattern change. */
  private readonly stats = new PatternStats();

  /** A fresh session on `pattern` with this noise: facts, ladder and playhead, and empty books. */
  started(pattern: Pattern, noise: { noiseScale: number; seed: number }): void {
    this.noise = { noiseScale: noise.noiseScale, seed: noise.seed };
    this.showPattern(pattern);
    this.colours.reset();
    this.newFigures();
    this.playheadKnown = true;
    this.ladder.showPlayhead(true);
    byId('f-change').textContent = '';
  }

  /** The running session now juggles `pattern`: its figures start at zero. */
  followed(pattern: Pattern): void {
    this.showPattern(pattern);
    this.newFigures();
    // The new pattern starts at a beat the session does not report, so hide the playhead.
    this.playheadKnown = false;
    this.ladder.showPlayhead(false);
  }

  /** One session event: throws feed the plot, the first drop and pattern changes are shown. */
  event(e: SessionEvent): void {
    this.stats.event(e);
    if (e.kind === 'throw' && e.wanted && e.achieved) this.plot.add(e.wanted, e.achieved);
    if (e.kind === 'drop' && !this.firstDropShown) {
      byId('f-drop').textContent = e.message;
      this.firstDropShown = true;
    }
    if (e.kind === 'pattern' || e.kind === 'ball-added' || e.kind === 'ball-removed')
      byId('f-change').textContent = `${e.timeS.toFixed(2)} s: ${e.message}`;
  }

  /** After a frame's events: the playhead on the session's `clock`, and the live figures. */
  frame(frame: RunnerFrame, clock: BeatClock | null): void {
    if (clock && this.playheadKnown)
      this.ladder.setPlayhead((frame.snapshot.timeS - clock.beatZeroS) / clock.beatS);
    if (
      frame.snapshot.timeS - this.lastPanelS < PANEL_REFRESH_S &&
      frame.snapshot.timeS >= this.lastPanelS
    )
      return;
    this.lastPanelS = frame.snapshot.timeS;
    byId('f-time').textContent = `${frame.stats.simSeconds.toFixed(1)} s`;
    const s = this.stats.figures();
    byId('f-counts').textContent = `${s.throws} / ${s.catches}`;
    byId('f-drops').textContent =
      s.drops === 0 ? '0' : `${s.drops} (first at ${(s.firstDropAt ?? 0).toFixed(2)} s)`;
    byId('f-velerr').textContent =
      s.throws === 0
        ? '—'
        : `mean ${(100 * s.throwVelocityError.mean).toFixed(1)} %, max ${(100 * s.throwVelocityError.max).toFixed(1)} %`;
    this.plot.draw();
  }

  /** The figures, plot and first drop start again (a fresh session, or a pattern change). */
  private newFigures(): void {
    this.stats.begin();
    this.plot.clear();
    this.firstDropShown = false;
    byId('f-drop').textContent = '';
    // Shown at once, not at the next refresh: no old pattern's figures under the new one.
    this.lastPanelS = -Infinity;
  }

  private showPattern(pattern: Pattern): void {
    byId('f-valid').textContent = 'valid';
    byId('f-balls').textContent = String(pattern.balls);
    byId('f-period').textContent = `${pattern.period} beat${pattern.period === 1 ? '' : 's'}`;
    byId('f-kind').textContent = pattern.kind;
    byId('f-state').textContent = `${pattern.ground ? 'ground' : 'excited'} (${pattern.state})`;
    const { noiseScale, seed } = this.noise;
    const how =
      noiseScale === 0
        ? 'juggled by the perfect machine: no execution noise'
        : `juggled with ${noiseWords(noiseScale, seed)}`;
    byId('f-verdict').textContent =
      unsupportedReason(pattern) ?? `${describePattern(pattern)}; ${how}.`;
    this.ladder.draw(pattern.schedule);
    this.colours.setSchedule(pattern.schedule);
  }
}
