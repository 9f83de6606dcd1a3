// The juggler with minimal chrome, shared by embed.html and <cascade-juggler>: parse settings,
// start on the reference controller at once, switch to the learned policies when they load.
import type { PolicyRole } from '../control/policy';
import type { SessionOptions } from '../control/session';
import type { Pattern } from '../siteswap/types';
import { BallColours } from '../ui/ballColours';
import {
  createSession,
  parsePattern,
  referenceController,
  unsupportedReason,
  type Controller,
} from '../ui/jugglerFactory';
import { JugglerRunner, type RunnerFrame } from '../ui/jugglerRunner';
import { loadLearnedController } from '../ui/policyLoader';
import { DEFAULT_SETTINGS, type AppSettings } from '../ui/urlState';
import { takeOverRoles } from './elementState';

export interface MiniJugglerHooks {
  /** A sentence for the user (bad pattern, policies unavailable, a stopped simulation). */
  notice: (message: string) => void;
  /**
   * The controller now driving the juggler, why when it is not the one asked for, whether the
   * learned policies are still loading (the juggler restarts on them when they arrive), and the
   * roles whose learned policy failed while juggling (the reference controller does them now).
   */
  controller: (
    kind: Controller['kind'],
    detail: string,
    loading: boolean,
    replaced: readonly PolicyRole[],
  ) => void;
}

export class MiniJuggler {
  readonly runner: JugglerRunner;
  private readonly colours = new BallColours();
  private readonly reference = referenceController();
  private learned: Controller | null = null;
  /** Roles the reference controller took over in the running session. */
  private replaced: PolicyRole[] = [];
  private settings: AppSettings;
  /** The pattern juggled, parsed once (null only if even the default were not valid). */
  private readonly juggled: Pattern | null;

  constructor(
    canvas: HTMLCanvasElement,
    settings: AppSettings,
    private readonly hooks: MiniJugglerHooks,
    /** URL prefix of the policies folder (ending in "/"), or null to stay on the reference. */
    private readonly policiesBase: string | null,
    /** The folder has the app build's manifest.json (not so for a folder copied onto a docs site). */
    private readonly hasManifest = true,
  ) {
    this.settings = { ...settings };
    this.runner = new JugglerRunner(canvas, {
      mode: settings.view,
      trails: settings.trails,
      speed: settings.speed,
      colours: (snap) => this.colours.forBalls(snap.ballCount),
      onFrame: (f) => {
        this.colours.observe(f.events);
        this.takeOver(f.events);
      },
      onError: (m) => hooks.notice(m),
    });
    this.juggled = this.choosePattern();
    this.start();
    this.runner.start();
    if (settings.controller === 'learned' && policiesBase !== null)
      void this.loadLearned(policiesBase);
    else
      hooks.controller(
        'reference',
        settings.controller === 'learned' ? 'no policies location given' : '',
        false,
        [],
      );
  }

  /** The pattern actually juggled (the default when the asked one is not valid). */
  get pattern(): string {
    return this.settings.pattern;
  }

  private options(): SessionOptions {
    const s = this.settings;
    return { handPeriodS: s.handPeriodS, dwellRatio: s.dwellRatio, windMps2: s.windMps2 };
  }

  /** The asked pattern, or the default (with a notice) when it is not valid. */
  private choosePattern(): Pattern | null {
    let parsed = parsePattern(this.settings.pattern);
    if (!parsed.ok) {
      const first = parsed.issues[0];
      this.hooks.notice(
        `“${this.settings.pattern}” is not valid siteswap${first ? `: ${first.message}` : ''}; showing ${DEFAULT_SETTINGS.pattern} instead.`,
      );
      this.settings.pattern = DEFAULT_SETTINGS.pattern;
      parsed = parsePattern(this.settings.pattern);
    } else {
      // Valid notation this body cannot juggle (no balls, multiplex): the default, with one notice.
      const why = unsupportedReason(parsed.value);
      if (why) {
        this.hooks.notice(`${why}; showing ${DEFAULT_SETTINGS.pattern} instead.`);
        this.settings.pattern = DEFAULT_SETTINGS.pattern;
        parsed = parsePattern(this.settings.pattern);
      }
    }
    return parsed.ok ? parsed.value : null;
  }

  private start(): void {
    const pattern = this.juggled;
    if (!pattern) return;
    this.colours.setSchedule(pattern.schedule);
    this.colours.reset();
    const controller = this.learned ?? this.reference;
    const created = createSession(pattern, this.options(), controller);
    if (!created.ok) {
      this.hooks.notice(created.message);
      return;
    }
    this.replaced = [];
    this.runner.setSession(created.session);
  }

  /** A policy failed while juggling (a 'notice' event): say so, and which role the badge. */
  private takeOver(events: RunnerFrame['events']): void {
    const next = takeOverRoles(this.replaced, events);
    if (next.notices.length === 0) return;
    this.replaced = next.roles;
    for (const n of next.notices) this.hooks.notice(n);
    const kind = this.learned && this.replaced.length < 2 ? 'learned' : 'reference';
    this.hooks.controller(kind, next.notices.at(-1) ?? '', false, this.replaced);
  }

  private async loadLearned(base: string): Promise<void> {
    this.hooks.controller('reference', 'loading learned policies…', true, []);
    const result = await loadLearnedController(base, () => {}, this.hasManifest);
    if (result.ok) {
      this.learned = result.controller;
      this.start();
      this.hooks.controller('learned', '', false, []);
    } else {
      this.hooks.controller('reference', result.message, false, []);
    }
  }

  dispose(): void {
    this.runner.dispose();
  }
}
