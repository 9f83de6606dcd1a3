// The full page: pattern input with live validation, controls, feasibility panel, ladder diagram,
// live plot, share link and embed snippet, around one JugglerRunner. All text goes in by textContent.
import type { SessionEvent, SessionOptions } from '../control/session';
import type { Pattern } from '../siteswap/types';
import { describePattern, unsupportedReason } from '../control/verdict';
import { BallColours } from './ballColours';
import { EXAMPLE_PATTERNS } from './examples';
import { loadLearnedController, type PolicyProgress } from './policyLoader';
import {
  createSession,
  parsePattern,
  referenceController,
  type AppSession,
  type Controller,
} from './jugglerFactory';
import { JugglerRunner, type RunnerFrame } from './jugglerRunner';
import { LadderDiagram } from './ladderDiagram';
import { PatternField } from './patternField';
import { DEFAULT_SETTINGS, parseSettings, serializeSettings, type AppSettings } from './urlState';
import { VelocityPlot } from './velocityPlot';

function byId<T extends HTMLElement>(id: string): T {
  const node = document.getElementById(id);
  if (!node) throw new Error(`page markup lacks #${id}`);
  return node as T;
}

function svgById(id: string): SVGSVGElement {
  const node = document.getElementById(id);
  if (!(node instanceof SVGSVGElement)) throw new Error(`page markup lacks the <svg id="${id}">`);
  return node;
}

/** Seconds between feasibility-panel refreshes (the DOM need not change every frame). */
const PANEL_REFRESH_S = 0.2;

export class CascadeApp {
  private settings: AppSettings;
  private pattern: Pattern | null = null;
  private readonly field: PatternField;
  private readonly runner: JugglerRunner;
  private readonly ladder: LadderDiagram;
  private readonly plot: VelocityPlot;
  private readonly colours = new BallColours();
  private reference: Controller;
  private learned: Controller | null = null;
  private learnedProblem: string | null = null;
  private lastPanelS = -Infinity;
  /** The session currently shown (the runner holds the same one). */
  private session: AppSession | null = null;
  /** True while the ladder's beat 0 is the session's beat 0 (until the first pattern change). */
  private playheadKnown = true;
  private firstDropShown = false;
  /** True until the learned policies have loaded or failed to. */
  private policiesLoading = true;

  constructor() {
    const parsed = parseSettings(location.search);
    this.settings = parsed.settings;
    for (const n of parsed.notices) this.notice(n);

    this.field = new PatternField(byId('pattern-field'));
    this.ladder = new LadderDiagram(svgById('ladder'));
    this.plot = new VelocityPlot(byId('velocity-plot'));
    this.reference = referenceController();
    this.runner = new JugglerRunner(byId('view'), {
      mode: this.settings.view,
      trails: this.settings.trails,
      speed: this.settings.speed,
      colours: (snap) => this.colours.forBalls(snap.ballCount),
      onFrame: (f) => this.onFrame(f),
      onError: (m) => {
        this.notice(m);
        this.syncPlayButton();
      },
    });
    this.bindControls();
    this.field.value = this.settings.pattern;
    if (!this.validate()) {
      // Keep the text (with its issues shown) in the field, and juggle the default meanwhile.
      this.notice(
        `The link’s pattern is not valid notation (see under the input); juggling ${DEFAULT_SETTINGS.pattern} meanwhile.`,
      );
      this.settings.pattern = DEFAULT_SETTINGS.pattern;
    }
    this.restart();
    this.runner.start();
    void this.loadPolicies();
    (globalThis as { cascadeDebug?: unknown }).cascadeDebug = this.debugHandle();
  }

  /** Read-only hooks for the browser tests and the benchmark (state, frame and query timings). */
  private debugHandle(): object {
    return {
      frames: () => this.runner.frames,
      frameWorkMs: () => [...this.runner.frameWorkMs],
      stepMs: () => [...this.runner.stepMs],
      renderMs: () => [...this.runner.renderMs],
      snapshot: () => {
        const s = this.runner.getSession()?.snapshot();
        return s ? { timeS: s.timeS, ballCount: s.ballCount, balls: Array.from(s.balls) } : null;
      },
      stats: () => this.runner.getSession()?.stats() ?? null,
      settings: () => ({ ...this.settings }),
      controller: () => this.activeController().kind,
      /** Median ms of `n` session steps run back to back while the animation is paused. */
      timeSteps: async (n: number) => {
        const session = this.session;
        if (!session) return null;
        const wasPaused = this.runner.isPaused();
        this.runner.setPaused(true);
        const times: number[] = [];
        for (let i = 0; i < n; i++) {
          const t = performance.now();
          await session.step();
          times.push(performance.now() - t);
        }
        this.runner.setPaused(wasPaused);
        times.sort((a, b) => a - b);
        return times[Math.floor(times.length / 2)];
      },
      /** Median ms of one step's worst-case policy work: catch and throw, both arms (batch 2). */
      timePolicyQueries: async (n: number) => {
        const { policies } = this.activeController();
        const catchObs = new Float32Array(2 * policies.catch.obsSize);
        const throwObs = new Float32Array(2 * policies.throw.obsSize);
        const times: number[] = [];
        for (let i = 0; i < n; i++) {
          const t = performance.now();
          await policies.catch.act(catchObs, 2);
          await policies.throw.act(throwObs, 2);
          times.push(performance.now() - t);
        }
        times.sort((a, b) => a - b);
        return times[Math.floor(times.length / 2)];
      },
    };
  }

  private activeController(): Controller {
    return this.settings.controller === 'learned' && this.learned ? this.learned : this.reference;
  }

  private options(): SessionOptions {
    return {
      handPeriodS: this.settings.handPeriodS,
      dwellRatio: this.settings.dwellRatio,
      windMps2: this.settings.windMps2,
    };
  }

  /** Validate the field's text and show its issues; the parsed pattern when valid. */
  private validate(): Pattern | null {
    const text = this.field.value;
    const result = parsePattern(text);
    if (result.ok) {
      this.field.show([]);
      return result.value;
    }
    this.field.show(result.issues);
    return null;
  }

  private showPatternFacts(pattern: Pattern | null): void {
    byId('f-valid').textContent = pattern ? 'valid' : 'not valid';
    byId('f-balls').textContent = pattern ? String(pattern.balls) : '—';
    byId('f-period').textContent = pattern
      ? `${pattern.period} beat${pattern.period === 1 ? '' : 's'}`
      : '—';
    byId('f-kind').textContent = pattern ? pattern.kind : '—';
    byId('f-state').textContent = pattern
      ? `${pattern.ground ? 'ground' : 'excited'} (${pattern.state})`
      : '—';
    byId('f-verdict').textContent = pattern
      ? (unsupportedReason(pattern) ?? describePattern(pattern))
      : '';
    this.ladder.draw(pattern ? pattern.schedule : null);
    this.colours.setSchedule(pattern ? pattern.schedule : null);
  }

  /** Start the current settings from scratch (new session). */
  /** Start the juggled pattern (settings.pattern) from scratch: new period/dwell/controller. */
  private restart(): void {
    const parsed = parsePattern(this.settings.pattern);
    if (!parsed.ok) {
      this.notice(`“${this.settings.pattern}” is not valid notation; nothing to restart.`);
      return;
    }
    const pattern = parsed.value;
    const controller = this.activeController();
    const created = createSession(pattern.input, this.options(), controller);
    if (!created.ok) {
      this.notice(created.message);
      return;
    }
    this.settings.pattern = pattern.input;
    this.pattern = pattern;
    this.showPatternFacts(pattern);
    this.colours.reset();
    this.plot.clear();
    this.firstDropShown = false;
    byId('f-drop').textContent = '';
    this.session = created.session;
    this.runner.setSession(created.session);
    this.playheadKnown = true;
    this.ladder.showPlayhead(true);
    byId('f-change').textContent = '';
    this.updateBadge();
    this.updateLinks();
  }

  /** Switch the running juggler to the field's pattern (transition throws), else restart. */
  private switchPattern(): void {
    const pattern = this.validate();
    if (!pattern) return;
    const session = this.session;
    if (!session) {
      this.restart();
      return;
    }
    const r = session.setPattern(pattern.input);
    if (!r.ok) {
      this.notice(`Cannot switch to “${pattern.input}” while juggling: ${r.message}`);
      return;
    }
    this.followSession();
  }

  /** Show the pattern the director is juggling now (after a switch or an added/removed ball). */
  private followSession(): void {
    if (!this.session) return;
    const now = this.session.currentPattern();
    if (this.pattern && now.normalized === this.pattern.normalized) return;
    this.pattern = now;
    this.settings.pattern = now.input;
    this.showPatternFacts(now);
    // The new pattern starts at a beat the session does not report, so hide the playhead.
    this.playheadKnown = false;
    this.ladder.showPlayhead(false);
    this.updateLinks();
  }

  private bindControls(): void {
    const input = byId<HTMLInputElement>('pattern');
    input.addEventListener('input', () => this.validate());
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.switchPattern();
    });

    const examples = byId<HTMLSelectElement>('examples');
    const placeholder = document.createElement('option');
    placeholder.value = '';
    placeholder.textContent = 'Choose an example…';
    examples.appendChild(placeholder);
    for (const ex of EXAMPLE_PATTERNS) {
      const o = document.createElement('option');
      o.value = ex.pattern;
      o.textContent = `${ex.pattern} — ${ex.name}`;
      examples.appendChild(o);
    }
    examples.addEventListener('change', () => {
      if (!examples.value) return;
      this.field.value = examples.value;
      this.switchPattern();
    });

    const play = byId<HTMLButtonElement>('play');
    play.addEventListener('click', () => {
      this.runner.setPaused(!this.runner.isPaused());
      this.syncPlayButton();
    });
    byId('step').addEventListener('click', () => {
      this.runner.setPaused(true);
      this.syncPlayButton();
      this.runner.stepOnce();
    });

    const slider = (
      id: string,
      get: () => number,
      set: (v: number) => void,
      format: (v: number) => string,
      live: boolean,
    ): void => {
      const el = byId<HTMLInputElement>(id);
      const out = byId(`${id}-out`);
      el.value = String(get());
      out.textContent = format(get());
      el.addEventListener('input', () => {
        set(Number(el.value));
        out.textContent = format(Number(el.value));
        if (live) this.updateLinks();
      });
      // Hand period and dwell change the body's timing: they take effect on a fresh start.
      if (!live) el.addEventListener('change', () => this.restart());
    };
    slider(
      'speed',
      () => this.settings.speed,
      (v) => {
        this.settings.speed = v;
        this.runner.setSpeed(v);
      },
      (v) => `${v.toFixed(1)}×`,
      true,
    );
    slider(
      'period',
      () => this.settings.handPeriodS,
      (v) => (this.settings.handPeriodS = v),
      (v) => `${v.toFixed(2)} s`,
      false,
    );
    slider(
      'dwell',
      () => this.settings.dwellRatio,
      (v) => (this.settings.dwellRatio = v),
      (v) => v.toFixed(2),
      false,
    );
    slider(
      'wind',
      () => this.settings.windMps2,
      (v) => {
        this.settings.windMps2 = v;
        this.session?.setWind(v);
      },
      (v) => `${v.toFixed(1)} m/s²`,
      true,
    );

    for (const radio of document.querySelectorAll<HTMLInputElement>('input[name="view"]')) {
      radio.checked = radio.value === this.settings.view;
      radio.addEventListener('change', () => {
        if (!radio.checked) return;
        this.settings.view = radio.value === '3d' ? '3d' : '2d';
        this.runner.view.setMode(this.settings.view);
        this.updateLinks();
      });
    }
    const trails = byId<HTMLInputElement>('trails');
    trails.checked = this.settings.trails;
    trails.addEventListener('change', () => {
      this.settings.trails = trails.checked;
      this.runner.view.setTrails(trails.checked);
      this.updateLinks();
    });

    byId('add-ball').addEventListener('click', () => this.ballChange('add'));
    byId('remove-ball').addEventListener('click', () => this.ballChange('remove'));
    byId('restart').addEventListener('click', () => this.restart());

    const controller = byId<HTMLSelectElement>('controller');
    controller.value = this.settings.controller;
    controller.addEventListener('change', () => {
      this.settings.controller = controller.value === 'reference' ? 'reference' : 'learned';
      this.restart();
    });

    byId('share').addEventListener('click', () => void this.copy(location.href, 'share-status'));
    byId('copy-embed').addEventListener('click', () => {
      const text = byId<HTMLTextAreaElement>('embed-snippet').value;
      void this.copy(text, 'embed-status');
    });
  }

  private ballChange(kind: 'add' | 'remove'): void {
    const session = this.session;
    if (!session) return;
    const r = kind === 'add' ? session.addBall() : session.removeBall();
    if (!r.ok) this.notice(r.message);
    else {
      this.field.value = session.currentPattern().input;
      this.validate();
      this.followSession();
    }
  }

  private syncPlayButton(): void {
    const play = byId<HTMLButtonElement>('play');
    const paused = this.runner.isPaused();
    play.textContent = paused ? 'Play' : 'Pause';
    play.setAttribute('aria-pressed', paused ? 'false' : 'true');
  }

  private async copy(text: string, statusId: string): Promise<void> {
    const status = byId(statusId);
    try {
      await navigator.clipboard.writeText(text);
      status.textContent = 'Copied.';
    } catch {
      status.textContent = 'Copy failed: select the text and copy it by hand.';
    }
  }

  /** Keep the address bar, the share link and the iframe snippet in step with the settings. */
  private updateLinks(): void {
    const query = serializeSettings(this.settings);
    history.replaceState(null, '', `${location.pathname}${query}`);
    const embedUrl = new URL(`embed.html${query}`, location.href).href;
    const snippet = `<iframe src="${embedUrl.replace(/"/g, '&quot;')}" width="480" height="360" title="Cascade juggler" style="border:0"></iframe>`;
    byId<HTMLTextAreaElement>('embed-snippet').value = snippet;
  }

  private updateBadge(): void {
    const badge = byId('controller-badge');
    const kind = this.activeController().kind;
    badge.dataset.controller = kind;
    if (kind === 'learned') badge.textContent = 'learned policies';
    else if (this.settings.controller === 'learned' && this.learnedProblem)
      badge.textContent = 'reference controller (learned policies unavailable)';
    else if (this.settings.controller === 'learned')
      badge.textContent = 'reference controller (loading learned…)';
    else badge.textContent = 'reference controller';
    badge.title = this.learnedProblem ?? '';
    // Tests wait on this: once false, no policy arrival will restart the juggler.
    badge.dataset.loading = String(this.policiesLoading);
  }

  private async loadPolicies(): Promise<void> {
    const box = byId('policy-loading');
    const bar = byId<HTMLProgressElement>('policy-progress');
    const text = byId('policy-progress-text');
    box.hidden = false;
    const onProgress = (p: PolicyProgress): void => {
      bar.value = p.fraction;
      text.textContent = p.label;
    };
    const result = await loadLearnedController('policies/', onProgress);
    box.hidden = true;
    this.policiesLoading = false;
    if (result.ok) {
      this.learned = result.controller;
      this.learnedProblem = null;
      if (this.settings.controller === 'learned') this.restart();
    } else {
      this.learnedProblem = result.message;
      this.notice(`${result.message} The app keeps working with the reference controller.`);
    }
    this.updateBadge();
  }

  private notice(message: string): void {
    const box = byId('notices');
    const item = document.createElement('p');
    item.className = 'notice';
    item.textContent = message;
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = 'Dismiss';
    close.setAttribute('aria-label', 'Dismiss this message');
    close.addEventListener('click', () => item.remove());
    item.appendChild(close);
    box.appendChild(item);
    while (box.childElementCount > 5) box.firstElementChild?.remove();
  }

  private onFrame(frame: RunnerFrame): void {
    this.colours.observe(frame.events);
    for (const e of frame.events) this.onEvent(e);
    if (this.pattern && this.playheadKnown) {
      // The director puts beat 0 one dwell (dwell ratio × hand period) after the start.
      const beatS = this.settings.handPeriodS / 2;
      const beatZeroS = this.settings.dwellRatio * this.settings.handPeriodS;
      this.ladder.setPlayhead((frame.snapshot.timeS - beatZeroS) / beatS);
    }
    if (
      frame.snapshot.timeS - this.lastPanelS < PANEL_REFRESH_S &&
      frame.snapshot.timeS >= this.lastPanelS
    )
      return;
    this.lastPanelS = frame.snapshot.timeS;
    const s = frame.stats;
    byId('f-time').textContent = `${s.simSeconds.toFixed(1)} s`;
    byId('f-counts').textContent = `${s.throws} / ${s.catches}`;
    byId('f-drops').textContent =
      s.drops === 0 ? '0' : `${s.drops} (first at ${(s.firstDropAt ?? 0).toFixed(2)} s)`;
    byId('f-velerr').textContent =
      s.throws === 0
        ? '—'
        : `mean ${(100 * s.throwVelocityError.mean).toFixed(1)} %, max ${(100 * s.throwVelocityError.max).toFixed(1)} %`;
    this.plot.draw();
  }

  private onEvent(e: SessionEvent): void {
    if (e.kind === 'throw' && e.wanted && e.achieved) this.plot.add(e.wanted, e.achieved);
    if (e.kind === 'drop') {
      const p = byId('f-drop');
      if (!this.firstDropShown) {
        p.textContent = e.message;
        this.firstDropShown = true;
      }
    }
    if (e.kind === 'error') this.notice(e.message);
    if (e.kind === 'pattern' || e.kind === 'ball-added' || e.kind === 'ball-removed') {
      byId('f-change').textContent = `${e.timeS.toFixed(2)} s: ${e.message}`;
      this.followSession();
    }
  }
}
